"""glPointParameter* (phong.gl._points) against Mesa llvmpipe: state, queries and errors
of a sequence of calls, and the points drawn under GL_POINT_SIZE_MIN / MAX and a constant
distance attenuation (docs/GL-SEMANTICS.md §25.2)."""

import numpy as np
import pytest

from phong.gl.GL import *

PNAMES = ["GL_POINT_SIZE_MIN", "GL_POINT_SIZE_MAX", "GL_POINT_FADE_THRESHOLD_SIZE",
          "GL_POINT_DISTANCE_ATTENUATION", "GL_POINT_SPRITE_COORD_ORIGIN"]


def calls(GL):
    P = {n: getattr(GL, n) for n in PNAMES}
    return [
        ("f", P["GL_POINT_SIZE_MIN"], 2.5), ("f", P["GL_POINT_SIZE_MIN"], -1.0),
        ("i", P["GL_POINT_SIZE_MAX"], 40), ("f", P["GL_POINT_SIZE_MAX"], -0.5),
        ("f", P["GL_POINT_FADE_THRESHOLD_SIZE"], 3.25),
        ("f", P["GL_POINT_FADE_THRESHOLD_SIZE"], -2.0),
        ("fv", P["GL_POINT_DISTANCE_ATTENUATION"], [0.5, 0.0, 0.0]),
        ("iv", P["GL_POINT_DISTANCE_ATTENUATION"], [2, 0, 0]),
        ("f", P["GL_POINT_DISTANCE_ATTENUATION"], 4.0),
        ("i", P["GL_POINT_SPRITE_COORD_ORIGIN"], int(GL.GL_LOWER_LEFT)),
        ("i", P["GL_POINT_SPRITE_COORD_ORIGIN"], int(GL.GL_FLOAT)),
        ("iv", P["GL_POINT_SPRITE_COORD_ORIGIN"], [int(GL.GL_UPPER_LEFT)]),
        ("f", GL.GL_POINT_SIZE, 3.0), ("fv", GL.GL_LINE_WIDTH, [1.0]),
        ("fv", P["GL_POINT_SIZE_MAX"], [1e9]), ("f", P["GL_POINT_SIZE_MIN"], 0.0),
    ]


def program(GL):
    out = []
    for kind, pname, v in calls(GL):
        try:
            getattr(GL, "glPointParameter" + kind)(pname, v)
            err = int(GL.glGetError())
        except Exception as e:
            GL.glGetError()
            err = int(getattr(e, "err", -1))
        state = [np.asarray(GL.glGetFloatv(getattr(GL, n))).tolist() for n in PNAMES]
        state.append(int(GL.glGetIntegerv(GL.GL_POINT_SPRITE_COORD_ORIGIN)))
        out.append((kind, int(pname), v, err, state))
    return out


def test_state_and_errors_as_mesa(on_both):
    ours, theirs = on_both(program)
    assert ours == theirs


def pushed(GL):
    """glPushAttrib(GL_POINT_BIT) saves the point parameters; glPopAttrib restores them."""
    out = []
    for mask in ("GL_POINT_BIT", "GL_LINE_BIT"):
        GL.glPointParameterf(GL.GL_POINT_SIZE_MIN, 1.5)
        GL.glPushAttrib(getattr(GL, mask))
        GL.glPointParameterf(GL.GL_POINT_SIZE_MIN, 4.0)
        GL.glPointParameterfv(GL.GL_POINT_DISTANCE_ATTENUATION, [0.5, 0.25, 0.125])
        GL.glPointParameteri(GL.GL_POINT_SPRITE_COORD_ORIGIN, int(GL.GL_LOWER_LEFT))
        GL.glPopAttrib()
        out.append([np.asarray(GL.glGetFloatv(getattr(GL, n))).tolist() for n in PNAMES])
    return out


def test_push_attrib_point_bit_as_mesa(on_both):
    ours, theirs = on_both(pushed)
    assert ours == theirs
    assert ours[0][0] == 1.5 and ours[1][0] == 4.0   # restored / kept


def points(size, setup):
    def draw(GL):
        GL.glPointSize(size)
        setup(GL)
        GL.glBegin(GL.GL_POINTS)
        for i, (x, y) in enumerate(((-0.6, -0.6), (0.3, -0.5), (-0.4, 0.45), (0.5, 0.5))):
            GL.glColor3ub(255, 60 * i, 100)   # (0.5 is a tie llvmpipe rounds per pixel)
            GL.glVertex3f(x, y, -0.5)
        GL.glEnd()
    return draw


SETUPS = {
    "max": lambda GL: GL.glPointParameterf(GL.GL_POINT_SIZE_MAX, 3.0),
    "min": lambda GL: GL.glPointParameterf(GL.GL_POINT_SIZE_MIN, 12.0),
    "min>max": lambda GL: (GL.glPointParameterf(GL.GL_POINT_SIZE_MIN, 7.0),
                           GL.glPointParameterf(GL.GL_POINT_SIZE_MAX, 2.0)),
    "att a": lambda GL: GL.glPointParameterfv(GL.GL_POINT_DISTANCE_ATTENUATION,
                                              [0.3, 0.0, 0.0]),
    "att a max": lambda GL: (GL.glPointParameterfv(GL.GL_POINT_DISTANCE_ATTENUATION,
                                                   [0.04, 0.0, 0.0]),
                             GL.glPointParameteri(GL.GL_POINT_SIZE_MAX, 20)),
    "min>max att": lambda GL: (GL.glPointParameterf(GL.GL_POINT_SIZE_MIN, 7.0),
                               GL.glPointParameterf(GL.GL_POINT_SIZE_MAX, 2.0),
                               GL.glPointParameterf(GL.GL_POINT_DISTANCE_ATTENUATION, 0.5)),
    "fade": lambda GL: GL.glPointParameterf(GL.GL_POINT_FADE_THRESHOLD_SIZE, 30.0),
    "smooth max": lambda GL: (GL.glEnable(GL.GL_POINT_SMOOTH),
                              GL.glPointParameterf(GL.GL_POINT_SIZE_MAX, 5.5)),
}


@pytest.mark.parametrize("size", [1.0, 4.0, 9.0])
@pytest.mark.parametrize("name", list(SETUPS))
def test_points_drawn_as_mesa(both, name, size):
    ours, theirs = both(points(size, SETUPS[name]), 40, 40)
    assert np.array_equal(ours, theirs)


def attenuated(seed: int, **over):
    """A random scene of 60 points at random eye depths under a perspective (or ortho)
    projection, random size, attenuation (a, b, c), GL_POINT_SIZE_MIN/MAX, lit or not,
    aliased or smooth, immediate or glDrawArrays."""
    rng = np.random.default_rng(seed)
    n = 60
    pos = np.c_[rng.uniform(-1.2, 1.2, (n, 2)), rng.uniform(-9.0, -1.5, n)].astype(np.float32)
    if seed % 5 == 4:
        pos = np.c_[pos, rng.uniform(0.5, 2.0, n).astype(np.float32)]   # w ≠ 1
    col = rng.integers(0, 256, (n, 3)).astype(np.uint8)
    nrm = rng.normal(size=(n, 3)).astype(np.float32)
    size = float(np.float32(rng.uniform(1.0, 30.0)))
    abc = [float(np.float32(v)) for v in (rng.uniform(0.0, 1.0), rng.uniform(0.0, 0.6),
                                          rng.uniform(0.0, 0.3))]
    if seed % 3 == 0:
        abc[1] = 0.0
    lo, hi = (float(np.float32(v)) for v in sorted(rng.uniform(0.0, 20.0, 2)))
    lit, smooth, arrays, ortho = seed % 2 == 1, seed % 4 >= 2, seed % 3 == 1, seed % 7 == 6
    abc, lit, smooth, arrays, lo, hi, size = (
        over.get(k, v) for k, v in (("abc", abc), ("lit", lit), ("smooth", smooth),
                                    ("arrays", arrays), ("lo", lo), ("hi", hi), ("size", size)))

    def draw(GL):
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        if ortho:
            GL.glOrtho(-1.5, 1.5, -1.5, 1.5, 1.0, 10.0)
        else:
            GL.glFrustum(-0.4, 0.4, -0.4, 0.4, 1.0, 10.0)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        GL.glRotatef(float(seed * 7 % 20), 0.3, 1.0, 0.2)
        GL.glPointSize(size)
        GL.glPointParameterfv(GL.GL_POINT_DISTANCE_ATTENUATION, abc)
        GL.glPointParameterf(GL.GL_POINT_SIZE_MIN, lo)
        GL.glPointParameterf(GL.GL_POINT_SIZE_MAX, hi)
        if smooth:
            GL.glEnable(GL.GL_POINT_SMOOTH)
        if lit:
            GL.glEnable(GL.GL_LIGHTING)
            GL.glEnable(GL.GL_LIGHT0)
            GL.glEnable(GL.GL_COLOR_MATERIAL)
        if arrays:
            GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
            GL.glEnableClientState(GL.GL_COLOR_ARRAY)
            GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
            GL.glVertexPointer(pos.shape[1], GL.GL_FLOAT, 0, pos)
            GL.glColorPointer(3, GL.GL_UNSIGNED_BYTE, 0, col)
            GL.glNormalPointer(GL.GL_FLOAT, 0, nrm)
            GL.glDrawArrays(GL.GL_POINTS, 0, n)
            for a in (GL.GL_VERTEX_ARRAY, GL.GL_COLOR_ARRAY, GL.GL_NORMAL_ARRAY):
                GL.glDisableClientState(a)
        else:
            GL.glBegin(GL.GL_POINTS)
            for p, c, m in zip(pos, col, nrm, strict=True):
                GL.glColor3ub(*(int(v) for v in c))
                GL.glNormal3f(*(float(v) for v in m))
                if p.shape[0] == 4:
                    GL.glVertex4f(*(float(v) for v in p))
                else:
                    GL.glVertex3f(*(float(v) for v in p))
            GL.glEnd()
    return draw


@pytest.mark.parametrize("seed", range(24))
def test_distance_attenuation_as_mesa(both, seed):
    """Every point at its own size clamp(size·√(1/(a + b·d + c·d²)), min, max), d = |z_eye|."""
    ours, theirs = both(attenuated(seed), 64, 64)
    assert np.array_equal(ours, theirs), int((ours != theirs).any(-1).sum())


@pytest.mark.parametrize("smooth", [True, False])
@pytest.mark.parametrize("abc", [[4.0, 0.5, 0.3], [20.0, 1.0, 0.5], [0.5, 0.2, 0.1]])
def test_small_and_huge_attenuated_sizes_as_mesa(both, smooth, abc):
    """Derived sizes below 1 (drawn as 1; smooth ones of radius size / 2, not the uniform
    size's r = 1 below 2) and above 255 (GL_POINT_SIZE_MAX 300)."""
    for size in (3.0, 600.0):
        ours, theirs = both(attenuated(3, abc=abc, smooth=smooth, lo=0.0, hi=300.0,
                                       size=size), 64, 64)
        assert np.array_equal(ours, theirs), int((ours != theirs).any(-1).sum())


def test_vertex_sizes_hand_computed(ctx):
    """d = |z_eye| (not the eye distance): (0, 0, −4) and (3, 0, −4) get the same size."""
    from phong.gl import _points

    glPointSize(10.0)
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, [1.0, 0.0, 0.25])
    glPointParameterf(GL_POINT_SIZE_MAX, 100.0)
    obj = np.array([[0, 0, -4, 1], [3, 0, -4, 1], [0, 0, 2, 1]], np.float64)
    s = _points.vertex_sizes(ctx, obj, ctx.mesa_matrices()[0], 10.0)
    assert s.tolist() == [np.float32(10 / np.sqrt(np.float32(5)))] * 2 + [
        np.float32(10 / np.sqrt(np.float32(2)))]


def polygon_points(planes: bool):
    """glPolygonMode(GL_POINT) triangles crossing the view volume (and a user clip plane)
    under distance attenuation: the clipped polygons' vertices at interpolated sizes."""
    rng = np.random.default_rng(5)
    tri = np.c_[rng.uniform(-2.0, 2.0, (18, 2)), rng.uniform(-9.5, -0.5, 18)]

    def draw(GL):
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glFrustum(-0.4, 0.4, -0.4, 0.4, 1.0, 10.0)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        if planes:
            GL.glClipPlane(GL.GL_CLIP_PLANE0, [1.0, 0.3, 0.0, 0.2])
            GL.glEnable(GL.GL_CLIP_PLANE0)
        GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_POINT)
        GL.glPointSize(14.0)
        GL.glPointParameterfv(GL.GL_POINT_DISTANCE_ATTENUATION, [0.2, 0.3, 0.05])
        GL.glBegin(GL.GL_TRIANGLES)
        for i, p in enumerate(tri):
            GL.glColor3ub(255, 40 * (i % 6), 90)
            GL.glVertex3f(*(float(v) for v in p))
        GL.glEnd()
    return draw


@pytest.mark.parametrize("planes", [False, True])
def test_polygon_mode_points_attenuated_as_mesa(both, planes):
    ours, theirs = both(polygon_points(planes), 64, 64)
    assert np.array_equal(ours, theirs), int((ours != theirs).any(-1).sum())
