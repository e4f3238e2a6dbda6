"""Selection against Mesa (GL 2.1 §5.2): the hit records glRenderMode(GL_RENDER) returns
(names, min / max depth as stored), the raw selection buffer, errors and queries — for
triangles, quads, strips, lines, points, clipped and culled primitives, raster
positions, bitmaps, gluPickMatrix picking, the name stack's edges and overflow."""

import numpy as np
import pytest

from phong.conformance.runner import phong_modules
from phong.reference import mesa

QUERIES = ["GL_RENDER_MODE", "GL_NAME_STACK_DEPTH", "GL_SELECTION_BUFFER_SIZE",
           "GL_MAX_NAME_STACK_DEPTH"]


def _tri(GL, z=(0.25, -0.5, 0.9), dx=0.0):
    GL.glBegin(GL.GL_TRIANGLES)
    for (x, y), zz in zip(((-0.5, -0.5), (0.5, -0.5), (0.0, 0.5)), z, strict=True):
        GL.glVertex3f(x + dx, y, zz)
    GL.glEnd()


def basic(GL, GLU, GLUT):
    GL.glInitNames()
    GL.glPushName(7)
    _tri(GL)
    GL.glLoadName(8)
    _tri(GL, (-1.0, -1.0, 1.0))              # max z 1.0: stored as 0 (Mesa's wrap)
    GL.glLoadName(9)
    _tri(GL, (-2.0, 0.0, 0.5))               # clipped at the near plane
    GL.glLoadName(10)
    GL.glBegin(GL.GL_POINTS)
    GL.glVertex3f(0.2, 0.2, 0.3)
    GL.glEnd()
    GL.glLoadName(11)
    _tri(GL, dx=5.0)                          # outside: no hit
    GL.glPushName(12)
    GL.glBegin(GL.GL_LINES)
    GL.glVertex3f(-2.0, 0.0, -0.3)
    GL.glVertex3f(0.0, 0.0, 0.7)
    GL.glEnd()
    GL.glPopName()
    GL.glPopName()


def persp(GL, GLU, GLUT):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GLU.gluPerspective(45.0, 1.0, 1.0, 20.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GLU.gluLookAt(0.5, 1.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    GL.glInitNames()
    GL.glPushName(0)
    for i in range(5):
        GL.glLoadName(100 + i)
        GL.glPushMatrix()
        GL.glTranslatef(-2.0 + i, 0.3 * i, -1.5 * i)
        GL.glRotatef(20.0 * i, 1.0, 1.0, 0.0)
        GLUT.glutSolidCube(0.8)
        GL.glPopMatrix()
    GL.glLoadName(200)
    GL.glBegin(GL.GL_QUAD_STRIP)
    for k in range(6):
        GL.glVertex3f(-3.0 + k, -1.0, -2.0 + 3 * k)
        GL.glVertex3f(-3.0 + k, 0.0, -2.0 + 3 * k)
    GL.glEnd()


def culled(GL, GLU, GLUT):
    GL.glEnable(GL.GL_CULL_FACE)
    GL.glInitNames()
    GL.glPushName(1)
    _tri(GL)                                  # counter-clockwise: front, kept
    GL.glLoadName(2)
    GL.glBegin(GL.GL_TRIANGLES)               # clockwise: culled
    GL.glVertex3f(-0.5, -0.5, 0.1)
    GL.glVertex3f(0.0, 0.5, 0.1)
    GL.glVertex3f(0.5, -0.5, 0.1)
    GL.glEnd()
    GL.glCullFace(GL.GL_FRONT)
    GL.glLoadName(3)
    _tri(GL)
    GL.glDisable(GL.GL_CULL_FACE)
    GL.glLoadName(4)
    GL.glDepthRange(0.2, 0.7)
    _tri(GL)


def raster(GL, GLU, GLUT):
    GL.glInitNames()
    GL.glPushName(5)
    GL.glRasterPos3f(0.1, 0.1, 0.4)
    GL.glLoadName(6)
    GL.glRasterPos3f(3.0, 0.1, 0.4)           # invalid: no hit
    GL.glLoadName(7)
    GL.glWindowPos3f(3.0, 4.0, 0.6)
    GL.glBitmap(8, 8, 0.0, 0.0, 1.0, 0.0, bytes(8))


def pick(GL, GLU, GLUT):
    """The Red Book picking pattern: gluPickMatrix around a pixel over the scene."""
    vp = GL.glGetIntegerv(GL.GL_VIEWPORT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPickMatrix(20.0, 40.0, 5.0, 5.0, vp)
    GLU.gluPerspective(45.0, 1.0, 1.0, 20.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glTranslatef(0.0, 0.0, -6.0)
    GL.glInitNames()
    GL.glPushName(0)
    for i in range(4):
        for j in range(4):
            GL.glLoadName(10 * i + j)
            GL.glPushMatrix()
            GL.glTranslatef(-1.5 + i, -1.5 + j, 0.2 * (i - j))
            GLUT.glutSolidSphere(0.4, 12, 8)
            GL.glPopMatrix()


def stack_errors(GL, GLU, GLUT):
    GL.glInitNames()
    GL.glLoadName(3)                          # empty stack: GL_INVALID_OPERATION
    GL.glPopName()                            # GL_STACK_UNDERFLOW
    for i in range(65):                       # the 65th: GL_STACK_OVERFLOW
        GL.glPushName(i)
    _tri(GL)


SCENES = {"basic": (basic, 64), "persp": (persp, 256), "culled": (culled, 64),
          "raster": (raster, 64), "pick": (pick, 256), "stack_errors": (stack_errors, 64)}


def _call(calls, fn, *args):
    try:
        out = fn(*args)
        calls.append((fn.__name__, 0))
        return out
    except Exception as e:
        calls.append((fn.__name__, int(getattr(e, "err", -1))))
        return None


class _Checked:
    """GL with every call's error recorded (both sides raise GLError)."""

    def __init__(self, GL, calls):
        self._GL, self._calls = GL, calls

    def __getattr__(self, name):
        v = getattr(self._GL, name)
        if name.startswith("gl") and callable(v):
            return lambda *a: _call(self._calls, v, *a)
        return v


def _run(GL, GLU, GLUT, scene, size):
    calls = []
    buf = GL.glSelectBuffer(size)
    GL.glRenderMode(GL.GL_SELECT)
    scene(_Checked(GL, calls), GLU, GLUT)
    depth = int(GL.glGetIntegerv(GL.GL_NAME_STACK_DEPTH))
    try:
        recs = GL.glRenderMode(GL.GL_RENDER)
        result = [(r.near, r.far, [int(n) for n in r.names]) for r in recs]
    except Exception as e:
        result = ("error", int(getattr(e, "err", -1)))
    q = {name: np.asarray(GL.glGetIntegerv(getattr(GL, name))).tolist() for name in QUERIES}
    return calls, depth, result, [int(v) for v in np.asarray(buf)[:size]], q


@pytest.mark.parametrize("scene", list(SCENES))
def test_select_matches_mesa(mesa_ok, scene):
    fn, size = SCENES[scene]
    gl_m, glu_m, glut_m = mesa.modules()
    with mesa.MesaSession(64, 64):
        ref = _run(gl_m, glu_m, glut_m, fn, size)
    from phong.gl import _context

    gl_p, glu_p, glut_p = phong_modules()
    _context.make_context(64, 64)
    try:
        got = _run(gl_p, glu_p, glut_p, fn, size)
    finally:
        _context.set_current(None)
    assert got[0] == ref[0], "errors differ"
    assert got[1] == ref[1], "name stack depth differs"
    assert got[4] == ref[4], "queries differ"
    if scene in ULP_SCENES:
        # glRotate / gluLookAt matrices: phong's stacks are float64, Mesa's float32, so
        # a depth can differ by a float32 ulp (2^-24 · 2^32 = 256 in the stored word);
        # counts and names exact
        assert [r[2] for r in got[2]] == [r[2] for r in ref[2]]
        g, r = np.array(got[3], np.int64), np.array(ref[3], np.int64)
        assert np.abs(g - r).max() <= 256, f"hit records differ:\nphong {got[2]}\nMesa  {ref[2]}"
        assert len(got[2]) > 0
        return
    assert got[2] == ref[2], f"hit records differ:\nphong {got[2]}\nMesa  {ref[2]}"
    assert got[3] == ref[3], "selection buffers differ"


ULP_SCENES = ("persp", "pick")


def test_overflow_matches_mesa(mesa_ok):
    """A buffer too small: glRenderMode gives −1, PyOpenGL raises GL_STACK_OVERFLOW; the
    words that fit are written."""
    test = (basic, 6)
    gl_m, glu_m, glut_m = mesa.modules()
    with mesa.MesaSession(64, 64):
        ref = _run(gl_m, glu_m, glut_m, *test)
    from phong.gl import _context

    gl_p, glu_p, glut_p = phong_modules()
    _context.make_context(64, 64)
    try:
        got = _run(gl_p, glu_p, glut_p, *test)
    finally:
        _context.set_current(None)
    assert got == ref
