"""Evaluators (GL 2.1 §5.1): Bézier maps evaluated and drawn as Mesa draws them, the state
and its queries, hand-computed curve points, and PyOpenGL's short argument forms."""

import math

import numpy as np
import pytest

import phong.gl
from phong.gl import _eval
from phong.gl.GL import *

W = 64

# Red Book bezsurf.c's control points
CTRL = np.array([
    [[-1.5, -1.5, 4.0], [-0.5, -1.5, 2.0], [0.5, -1.5, -1.0], [1.5, -1.5, 2.0]],
    [[-1.5, -0.5, 1.0], [-0.5, -0.5, 3.0], [0.5, -0.5, 0.0], [1.5, -0.5, -1.0]],
    [[-1.5, 0.5, 4.0], [-0.5, 0.5, 0.0], [0.5, 0.5, 3.0], [1.5, 0.5, 4.0]],
    [[-1.5, 1.5, -2.0], [-0.5, 1.5, -2.0], [0.5, 1.5, 0.0], [1.5, 1.5, -1.0]]], np.float32)


def _setup(GL):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-3, 3, -3, 3, -10, 10)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glRotatef(35.0, 1.0, 1.0, 1.0)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, 1)
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, [0.6, 0.6, 0.6, 1.0])
    GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 30.0)


def _auto_normal(GL):
    _setup(GL)
    GL.glMap2f(GL.GL_MAP2_VERTEX_3, 0, 1, 0, 1, CTRL)
    GL.glEnable(GL.GL_MAP2_VERTEX_3)
    GL.glEnable(GL.GL_AUTO_NORMAL)
    GL.glMapGrid2f(12, 0.0, 1.0, 12, 0.0, 1.0)
    GL.glEvalMesh2(GL.GL_FILL, 0, 12, 0, 12)


def _rational(GL):
    _setup(GL)
    w = np.array([[1, 2, 2, 1], [2, 0.5, 0.5, 2], [2, 0.5, 0.5, 2], [1, 2, 2, 1]], np.float32)
    pts = np.concatenate([CTRL * w[..., None], w[..., None]], axis=2)
    GL.glMap2f(GL.GL_MAP2_VERTEX_4, -1, 1, 0, 2, pts)
    GL.glEnable(GL.GL_MAP2_VERTEX_4)
    GL.glEnable(GL.GL_AUTO_NORMAL)
    GL.glEnable(GL.GL_NORMALIZE)
    GL.glMapGrid2d(10, -1.0, 1.0, 8, 0.0, 2.0)
    GL.glEvalMesh2(GL.GL_FILL, 1, 9, 0, 8)


def _normal_and_colour_maps(GL):
    _setup(GL)
    GL.glEnable(GL.GL_COLOR_MATERIAL)
    GL.glMap2d(GL.GL_MAP2_VERTEX_3, 0, 1, 0, 1, CTRL.astype(np.float64))
    nrm = np.array([[[0, 0, 1], [0.3, 0, 1]], [[0, 0.4, 1], [-0.3, -0.3, 1]]], np.float32)
    col = np.array([[[1, 0, 0, 1], [0, 1, 0, 1]], [[0, 0, 1, 1], [1, 1, 0, 1]]], np.float32)
    GL.glMap2f(GL.GL_MAP2_NORMAL, 0, 1, 0, 1, nrm)
    GL.glMap2f(GL.GL_MAP2_COLOR_4, 0, 1, 0, 1, col)
    for cap in (GL.GL_MAP2_VERTEX_3, GL.GL_MAP2_NORMAL, GL.GL_MAP2_COLOR_4, GL.GL_NORMALIZE):
        GL.glEnable(cap)
    GL.glMapGrid2f(9, 0.0, 1.0, 7, 0.0, 1.0)
    GL.glEvalMesh2(GL.GL_FILL, 0, 9, 0, 7)


def _coords_and_points(GL):
    _setup(GL)
    GL.glMap2f(GL.GL_MAP2_VERTEX_3, 0, 1, 0, 1, CTRL)
    GL.glEnable(GL.GL_MAP2_VERTEX_3)
    GL.glEnable(GL.GL_AUTO_NORMAL)
    for i in range(8):                       # bezmesh.c's own loop with glEvalCoord2f
        GL.glBegin(GL.GL_QUAD_STRIP)
        for j in range(9):
            GL.glEvalCoord2f(j / 8.0, i / 8.0)
            GL.glEvalCoord2fv([j / 8.0, (i + 1) / 8.0])
        GL.glEnd()
    GL.glMapGrid2f(6, 0.0, 1.0, 6, 0.0, 1.0)
    GL.glTranslatef(0.5, 0.5, 0.5)
    GL.glBegin(GL.GL_TRIANGLE_STRIP)
    for i in range(7):
        GL.glEvalPoint2(i, 2)
        GL.glEvalPoint2(i, 3)
    GL.glEnd()


def _curve_fan(GL):
    _setup(GL)
    GL.glDisable(GL.GL_LIGHTING)
    GL.glColor3f(0.2, 0.7, 1.0)
    arc = np.array([[2, 0, 0], [2, 2, 0], [0, 2, 0], [-2, 2, 0]], np.float32)
    GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0.0, 1.0, arc)
    GL.glMap1d(GL.GL_MAP1_COLOR_4, 0.0, 1.0, np.array([[1, 0, 0, 1], [0, 1, 0, 1]], np.float64))
    GL.glEnable(GL.GL_MAP1_VERTEX_3)
    GL.glEnable(GL.GL_MAP1_COLOR_4)
    GL.glShadeModel(GL.GL_FLAT)
    GL.glMapGrid1f(16, 0.0, 1.0)
    GL.glBegin(GL.GL_TRIANGLE_FAN)
    GL.glVertex3f(0, 0, 0)
    for i in range(17):
        GL.glEvalPoint1(i)
    GL.glEnd()
    GL.glBegin(GL.GL_TRIANGLES)   # the current colour is untouched by the evaluations
    GL.glVertex3f(-2.5, -2.5, 0)
    GL.glVertex3f(-1.5, -2.5, 0)
    GL.glEvalCoord1f(0.0)         # ... while an evaluated vertex takes the map's colour
    GL.glEnd()


def _display_list(GL):
    _setup(GL)
    GL.glMap2f(GL.GL_MAP2_VERTEX_3, 0, 1, 0, 1, CTRL)
    GL.glEnable(GL.GL_MAP2_VERTEX_3)
    GL.glEnable(GL.GL_AUTO_NORMAL)
    GL.glNewList(3, GL.GL_COMPILE)
    GL.glMapGrid2f(5, 0.0, 1.0, 5, 0.0, 1.0)
    GL.glEvalMesh2(GL.GL_FILL, 0, 5, 0, 5)
    GL.glEndList()
    GL.glMap2f(GL.GL_MAP2_VERTEX_3, 0, 1, 0, 1, CTRL * np.float32(0.8))  # used at replay
    GL.glCallList(3)


DRAWS = [_auto_normal, _rational, _normal_and_colour_maps, _coords_and_points, _curve_fan,
         _display_list]


@pytest.mark.parametrize("draw", DRAWS, ids=lambda f: f.__name__[1:])
def test_evaluated_surfaces_match_mesa(draw, both):
    ours, theirs = both(draw, W, W)
    drawn_t = (theirs[..., :3] != 0).any(-1)
    drawn_o = (ours[..., :3] != 0).any(-1)
    assert drawn_t.sum() > 400
    diff = np.abs(ours.astype(int) - theirs.astype(int)).max(-1)
    both_drawn = drawn_t & drawn_o
    # the conformance targets: coverage, |Δ| <= 1 on >= 99.9 %, max <= 3
    assert (drawn_t != drawn_o).sum() <= max(1, int(0.0001 * W * W)), \
        f"coverage mismatch {(drawn_t != drawn_o).sum()} px"
    assert (diff[both_drawn] <= 1).mean() >= 0.999, f"|Δ|>1 on {(diff > 1).sum()} px"
    assert diff[both_drawn].max() <= 3


def test_curve_points_are_hand_computed():
    """A quadratic Bézier: p(1/2) = (R0 + 2 R1 + R2)/4, t = (u − u1)/(u2 − u1)."""
    ctx = phong.gl.Context(8, 8)
    glMap1f(GL_MAP1_VERTEX_3, 2.0, 4.0, np.array([[0, 0, 0], [2, 4, 0], [4, 0, 8]], np.float32))
    glEnable(GL_MAP1_VERTEX_3)
    obj, nrm, col, tex = _eval.evaluate(ctx, [2.0, 3.0, 4.0, 2.5])
    assert tex is None   # no texture map: the current coordinates
    np.testing.assert_allclose(obj[:, :3], [[0, 0, 0], [2, 2, 2], [4, 0, 8],
                                            [0.25 * 2 * 2 * 0.75 + 0.0625 * 4, 2 * 0.25 * 0.75 * 4,
                                             0.0625 * 8]], rtol=1e-6)
    assert obj[:, 3].tolist() == [1, 1, 1, 1]
    np.testing.assert_array_equal(nrm, np.tile([0, 0, 1], (4, 1)))   # the current normal


def test_auto_normal_of_a_plane_is_its_normal():
    """A bilinear patch in z = 0, u along x and v along y: n = ∂p/∂u × ∂p/∂v = +z, unit."""
    ctx = phong.gl.Context(8, 8)
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 0, 1,
            np.array([[[0, 0, 0], [0, 3, 0]], [[5, 0, 0], [5, 3, 0]]], np.float32))
    glEnable(GL_MAP2_VERTEX_3)
    glEnable(GL_AUTO_NORMAL)
    obj, nrm, _, _ = _eval.evaluate(ctx, [0.25, 0.5], [0.5, 0.75])
    np.testing.assert_allclose(obj[:, :3], [[1.25, 1.5, 0], [2.5, 2.25, 0]], rtol=1e-6)
    np.testing.assert_allclose(nrm, [[0, 0, 1], [0, 0, 1]], atol=1e-7)


def test_horner_and_de_casteljau_are_bezier():
    """Mesa's float Horner (curves, surfaces) and de Casteljau (point and unscaled
    directions) against the double Bernstein sums p = Σ C(n,i) tⁱ(1−t)ⁿ⁻ⁱ R_i,
    ∂p/∂t = n Σ B_i^{n−1}(t)(R_{i+1} − R_i)."""
    rng = np.random.default_rng(7)

    def bern(order, t):
        n = order - 1
        i = np.arange(order)
        c = np.array([math.comb(n, k) for k in range(order)], float)
        return c * t[:, None] ** i * (1 - t[:, None]) ** (n - i)

    t = rng.uniform(0, 1, 50).astype(np.float32)
    s = rng.uniform(0, 1, 50).astype(np.float32)
    for uo in range(1, 9):
        cp = rng.uniform(-2, 2, (uo, 3)).astype(np.float32)
        np.testing.assert_allclose(_eval._horner_curve(cp, t), bern(uo, t.astype(float)) @ cp,
                                   atol=2e-5)
        for vo in range(1, 9):
            pts = rng.uniform(-2, 2, (uo, vo, 3)).astype(np.float32)
            ref = np.einsum("nu,nv,uvk->nk", bern(uo, t.astype(float)),
                            bern(vo, s.astype(float)), pts)
            np.testing.assert_allclose(_eval._horner_surf(pts, t, s), ref, atol=5e-5)
            if min(uo, vo) < 2:
                continue
            p, du, dv = _eval._de_casteljau_surf(pts, t, s)
            assert p.dtype == du.dtype == dv.dtype == np.float32
            np.testing.assert_allclose(p, ref, atol=5e-5)
            ref_u = np.einsum("nu,nv,uvk->nk", bern(uo - 1, t.astype(float)),
                              bern(vo, s.astype(float)), np.diff(pts, axis=0))
            ref_v = np.einsum("nu,nv,uvk->nk", bern(uo, t.astype(float)),
                              bern(vo - 1, s.astype(float)), np.diff(pts, axis=1))
            np.testing.assert_allclose(du, ref_u, atol=1e-4)
            np.testing.assert_allclose(dv, ref_v, atol=1e-4)


def _map_state(GL):
    out = []

    def err(f):
        try:
            f()
        except Exception as e:
            return int(getattr(e, "err", -1))
        return int(GL.glGetError())

    GL.glMap2f(GL.GL_MAP2_VERTEX_3, 0, 1, 0, 2, np.arange(36, dtype=np.float32).reshape(4, 3, 3))
    GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0.4, 1.6, np.array([[0.2, 1.7, 3.5], [2.5, -1.5, 0.5]],
                                                       np.float32))
    for target in (GL.GL_MAP2_VERTEX_3, GL.GL_MAP1_VERTEX_3, GL.GL_MAP1_COLOR_4,
                   GL.GL_MAP2_VERTEX_4, GL.GL_MAP2_TEXTURE_COORD_2, GL.GL_MAP1_NORMAL):
        for q in (GL.GL_COEFF, GL.GL_ORDER, GL.GL_DOMAIN):
            for fn, dt in (("glGetMapfv", np.float32), ("glGetMapiv", np.int32),
                           ("glGetMapdv", np.float64)):
                v = np.zeros(40, dt)
                out.append(getattr(GL, fn)(target, q, v))
                out.append(v)
    GL.glMapGrid2f(4, 0.0, 1.0, 6, -1.0, 1.0)
    GL.glMapGrid1d(10, 0.5, 1.0)
    out += [GL.glGetFloatv(GL.GL_MAP2_GRID_DOMAIN), GL.glGetIntegerv(GL.GL_MAP2_GRID_SEGMENTS),
            GL.glGetFloatv(GL.GL_MAP1_GRID_DOMAIN), GL.glGetIntegerv(GL.GL_MAP1_GRID_SEGMENTS),
            GL.glGetIntegerv(GL.GL_MAX_EVAL_ORDER), GL.glIsEnabled(GL.GL_AUTO_NORMAL)]
    out += [err(lambda: GL.glMap1f(GL.GL_MAP1_VERTEX_3, 1, 1, np.zeros((2, 3), np.float32))),
            err(lambda: GL.glMap1f(0x1234, 0, 1, np.zeros((2, 3), np.float32))),
            err(lambda: GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0, 1, np.zeros((31, 3), np.float32))),
            err(lambda: GL.glMap2f(GL.GL_MAP2_VERTEX_3, 0, 1, 2, 2, np.zeros((2, 2, 3),
                                                                             np.float32))),
            err(lambda: GL.glMapGrid1f(0, 0, 1)), err(lambda: GL.glMapGrid2f(1, 0, 1, -1, 0, 1)),
            err(lambda: GL.glEvalMesh2(0x1234, 0, 1, 0, 1)),
            err(lambda: GL.glEvalMesh1(GL.GL_FILL, 0, 1)),
            err(lambda: (GL.glBegin(GL.GL_POINTS), GL.glEvalMesh2(GL.GL_FILL, 0, 1, 0, 1),
                         GL.glEnd())),
            err(lambda: GL.glEvalCoord2f(0.5, 0.5))]
    return out


def test_map_state_and_errors_as_mesa():
    from phong.reference import mesa

    ctx = phong.gl.Context(8, 8)
    ours = _map_state(phong.gl.GL)
    with mesa.MesaSession(8, 8):
        gl, _, _ = mesa.modules()
        theirs = _map_state(gl)
        gl.glGetError()
    assert len(ours) == len(theirs)
    for a, b in zip(ours, theirs, strict=True):
        assert type(a) is type(b), (a, b)
        if isinstance(a, np.ndarray):
            assert a.dtype == b.dtype and a.shape == b.shape
            np.testing.assert_array_equal(a, b)
        else:
            assert a == b
    assert ours[-10:-1] == [GL_INVALID_VALUE, GL_INVALID_ENUM, GL_INVALID_VALUE,
                            GL_INVALID_VALUE, GL_INVALID_VALUE, GL_INVALID_VALUE,
                            GL_INVALID_ENUM, GL_INVALID_ENUM, GL_INVALID_OPERATION]
    del ctx


def test_no_vertex_map_draws_nothing():
    ctx = phong.gl.Context(16, 16)
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 0, 1, CTRL)
    glMapGrid2f(4, 0.0, 1.0, 4, 0.0, 1.0)
    glEvalMesh2(GL_FILL, 0, 4, 0, 4)         # GL_MAP2_VERTEX_3 not enabled
    assert not ctx.read_rgba()[..., :3].any()


def test_c_api_argument_forms_equal_pyopengls_short_forms():
    """glMap1/glMap2 with explicit strides and orders (the C API) give the same maps."""
    ctx = phong.gl.Context(8, 8)
    padded = np.zeros((4, 4, 5), np.float64)
    padded[..., :3] = CTRL
    glMap2d(GL_MAP2_VERTEX_3, 0, 1, 20, 4, 0, 1, 5, 4, padded.ravel())   # stride 5 > k
    full = glGetMapfv(GL_MAP2_VERTEX_3, GL_COEFF)
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 0, 1, CTRL)
    np.testing.assert_array_equal(full, glGetMapfv(GL_MAP2_VERTEX_3, GL_COEFF))
    glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 2, np.array([1, 0, 0, 1, 0, 1, 0, 1], np.float32))
    np.testing.assert_array_equal(glGetMapfv(GL_MAP1_COLOR_4, GL_COEFF), [1, 0, 0, 1, 0, 1, 0, 1])
    assert glGetMapiv(GL_MAP1_COLOR_4, GL_ORDER).tolist() == [2]
    del ctx
