"""Session-wide test set-up.

PyOpenGL fixes its platform at its first import, process-wide: the tests that
compare with Mesa need EGL + llvmpipe, so the environment is set here, before
any test module (in any folder) imports OpenGL.
"""

from phong.reference import mesa

mesa.configure_environment()
