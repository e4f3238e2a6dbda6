"""GLU quadric draw styles GLU_POINT, GLU_LINE, GLU_SILHOUETTE (and GLU_FILL) against the
real libGLU.

Debian's libGLU 9.0.2 (PyOpenGL's OpenGL.GLU) draws each quadric into a Mesa context
whose transform feedback records every point, line segment or triangle it assembled: position,
current normal and texture coordinate per vertex, float32 (phong.reference.capture).
phong.gl.GLU's call stream for the same quadric, assembled the same way, must be equal
bit for bit, for every normals mode, orientation and texture setting.

One exception, from quad.c itself: with GLU_FLAT normals, gluSphere and gluCylinder in
the GLU_POINT and GLU_SILHOUETTE styles read normal caches they never filled (stack
garbage), so for those combinations only positions and texture coordinates are compared
(docs/GL-SEMANTICS.md §7).
"""

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from phong.gl import GLU
from phong.reference import capture as cap
from phong.reference import mesa

# Load Mesa now, at collection: PyOpenGL fixes its platform at its first import, and a
# test that imports OpenGL first (test_run.py) would leave no EGL reference for these.
MESA = mesa.available()

S, F, N = GLU.GLU_SMOOTH, GLU.GLU_FLAT, GLU.GLU_NONE
OUT, IN = GLU.GLU_OUTSIDE, GLU.GLU_INSIDE
POINT, LINE, SIL, FILL = GLU.GLU_POINT, GLU.GLU_LINE, GLU.GLU_SILHOUETTE, GLU.GLU_FILL
NORMAL0 = (0.5, -0.25, 0.125)
TEX0 = (0.75, 0.625, 0.0, 1.0)

SHAPES = [
    ("gluSphere", (1.0, 8, 5)), ("gluSphere", (0.75, 3, 2)), ("gluSphere", (1.3, 17, 1)),
    ("gluCylinder", (1.0, 0.3, 2.0, 7, 3)), ("gluCylinder", (0.0, 0.5, 1.0, 2, 1)),
    ("gluCylinder", (0.4, 0.4, 0.6, 250, 2)),   # slices capped at 239, as quad.c
    ("gluDisk", (0.0, 1.5, 9, 3)), ("gluDisk", (0.5, 1.5, 6, 2)), ("gluDisk", (0.7, 0.7, 5, 2)),
    ("gluPartialDisk", (0.25, 1.0, 7, 2, 30.0, -100.0)),
    ("gluPartialDisk", (0.0, 1.0, 5, 1, 10.0, 360.0)),
    ("gluPartialDisk", (0.5, 0.5, 4, 3, -45.0, 90.0)),
    ("gluPartialDisk", (0.2, 0.9, 3, 2, 0.0, 400.0)),
]
STYLES = [POINT, LINE, SIL, FILL]
CASES = [(fn, args, style, normals, orient, tex)
         for (fn, args), style, normals, orient, tex
         in itertools.product(SHAPES, STYLES, (S, F, N), (OUT, IN), (False, True))]


def _id(c):
    fn, args, style, normals, orient, tex = c
    return (f"{fn}{args}-{ {POINT: 'point', LINE: 'line', SIL: 'sil', FILL: 'fill'}[style]}-"
            f"{ {S: 'smooth', F: 'flat', N: 'none'}[normals]}-{'out' if orient == OUT else 'in'}"
            f"{'-tex' if tex else ''}")


@pytest.fixture(scope="module")
def session():
    from phong.reference import mesa

    ok, why = mesa.available()
    if not ok:
        pytest.fail(f"Mesa llvmpipe reference unavailable: {why}", pytrace=False)
    with mesa.MesaSession(8, 8) as s:
        yield s


def _setup(glu, normals, orient, style, tex):
    q = glu.gluNewQuadric()
    glu.gluQuadricNormals(q, normals)
    glu.gluQuadricOrientation(q, orient)
    glu.gluQuadricDrawStyle(q, style)
    glu.gluQuadricTexture(q, tex)
    return q


def same(a, b) -> bool:
    a, b = np.asarray(a, np.float32), np.asarray(b, np.float32)
    return a.shape == b.shape and bool((a.view(np.uint32) == b.view(np.uint32)).all())


@pytest.mark.parametrize("fn,args,style,normals,orient,tex", CASES, ids=[_id(c) for c in CASES])
def test_equal_to_libglu(session, fn, args, style, normals, orient, tex):
    from OpenGL import GL
    from OpenGL import GLU as RealGLU

    kind = {POINT: cap.POINTS, FILL: cap.TRIANGLES}.get(style, cap.LINES)
    q = _setup(RealGLU, normals, orient, style, tex)

    def draw():
        GL.glNormal3f(*NORMAL0)
        GL.glTexCoord4f(*TEX0)
        getattr(RealGLU, fn)(q, *args)

    theirs = cap.capture(draw, kind)
    RealGLU.gluDeleteQuadric(q)
    rec = GLU.Recorder()
    getattr(GLU, fn)(_setup(GLU, normals, orient, style, tex), *args, _out=rec)
    ours = cap.primitives(rec.calls, kind, normal=NORMAL0, tex=TEX0)
    assert len(theirs) > 0
    assert len(ours) == len(theirs)
    assert same(ours.obj, theirs.obj), "positions"
    assert same(ours.tex, theirs.tex), "texture coordinates"
    garbage = normals == F and style in (POINT, SIL) and fn in ("gluSphere", "gluCylinder")
    if not garbage:
        assert same(ours.normal, theirs.normal), "normals"


_len = st.floats(0.0, 2.0, width=32)


@settings(max_examples=120, deadline=None)
@given(fn=st.sampled_from(["gluSphere", "gluCylinder", "gluPartialDisk"]),
       style=st.sampled_from(STYLES), normals=st.sampled_from([S, F, N]),
       orient=st.sampled_from([OUT, IN]), tex=st.booleans(), a=_len, b=_len, c=_len,
       slices=st.integers(0, 260), stacks=st.integers(0, 12),
       start=st.floats(-400, 400, width=32), sweep=st.floats(-420, 420, width=32))
def test_random_quadrics_equal_libglu(session, fn, style, normals, orient, tex, a, b, c,
                                      slices, stacks, start, sweep):
    args = {"gluSphere": (a, slices, stacks), "gluCylinder": (a, b, c, slices, stacks),
            "gluPartialDisk": (min(a, b), max(a, b), slices, stacks, start, sweep)}[fn]
    from OpenGL import GL
    from OpenGL import GLU as RealGLU

    kind = {POINT: cap.POINTS, FILL: cap.TRIANGLES}.get(style, cap.LINES)
    q = _setup(RealGLU, normals, orient, style, tex)

    def draw():
        GL.glNormal3f(*NORMAL0)
        GL.glTexCoord4f(*TEX0)
        getattr(RealGLU, fn)(q, *args)

    theirs = cap.capture(draw, kind)
    RealGLU.gluDeleteQuadric(q)
    rec = GLU.Recorder()
    getattr(GLU, fn)(_setup(GLU, normals, orient, style, tex), *args, _out=rec)
    ours = cap.primitives(rec.calls, kind, normal=NORMAL0, tex=TEX0)
    assert len(ours) == len(theirs)
    assert same(ours.obj, theirs.obj) and same(ours.tex, theirs.tex)
    if fn == "gluSphere" and a == 0.0:
        # libGLU's normals of a zero-radius sphere are not its own from one call to the
        # next (measured: two different arrays in 20 identical GLU_FILL calls, and memory
        # garbage such as 1.35e-10 and -9.6e-36 under GLU_POINT / GLU_FLAT): not compared
        pass
    elif not (normals == F and style in (POINT, SIL) and fn != "gluPartialDisk"):
        assert same(ours.normal, theirs.normal)


def test_capture_assembles_primitives_as_mesa(session):
    """capture.primitives splits every mode into the triangles, lines and points Mesa's
    transform feedback writes, in its order (quads and polygons measured)."""
    from OpenGL import GL

    for mode, n in ((0, 3), (1, 6), (2, 5), (3, 5), (4, 7), (5, 6), (6, 6), (7, 9), (8, 7),
                    (9, 6)):
        kind = cap.POINTS if mode == 0 else cap.LINES if mode < 4 else cap.TRIANGLES

        def draw(mode=mode, n=n):
            GL.glBegin(mode)
            for i in range(n):
                GL.glVertex3f(float(i), float(i * i), 0.5)
            GL.glEnd()

        theirs = cap.capture(draw, kind)
        calls = [("begin", mode)] + [("vertex", float(i), float(i * i), 0.5)
                                     for i in range(n)] + [("end",)]
        ours = cap.primitives(calls, kind)
        assert ours.obj.tolist() == theirs.obj.tolist(), mode
