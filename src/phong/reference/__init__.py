"""Reference renderers phong is compared against (tests, conformance, benchmarks).

:mod:`phong.reference.mesa` drives headless Mesa llvmpipe through PyOpenGL, a
test / bench dependency only: nothing here is imported by phong's core, and
importing this package does not import PyOpenGL (which fixes its platform for
the whole process at its first import).
"""
