"""llvmpipe's smooth triangle colours, measured (docs/GL-SEMANTICS.md §26): a model of
lp_state_setup.c's planes and lp_bld_interp.c's evaluation, written here in float32
NumPy, reproduces every covered pixel of Mesa's image for random smooth triangles
(orthographic and perspective) and for orthographic triangles of one colour, whose
gradients are exactly 0. (Perspective triangles of one colour at a rounding tie are not
modelled exactly: §26.) phong interpolates through its own perspective weights instead,
within 1 of these values."""

import numpy as np

from phong.gl import GL as PG
from phong.gl import Context
from phong.pipeline import vertex

f32 = np.float32
W = H = 64


def _fma(a, b, c):
    """fma in float32: the float64 product of two float32 values is exact."""
    return f32(np.float64(a) * np.float64(b) + np.float64(c))


def _setup(GL, perspective):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    if perspective:
        GL.glFrustum(-1, 1, -1, 1, 1, 10)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glClearColor(0, 0, 0, 0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)


def _window(ctx, P):
    """Window x, y and 1/w of a vertex as Mesa's vertex pipeline gives them (float32 clip
    coordinates, fused viewport transform; as tests/gl/test_line_colour_model.py)."""
    clip = vertex.mesa_clip(np.array([[*P, 1.0]]), *ctx.mesa_matrices())[0].astype(f32)
    inv = f32(f32(1.0) / clip[3])
    s = np.float64(f32(W / 2))
    return (f32(np.float64(f32(clip[0] * inv)) * s + s),
            f32(np.float64(f32(clip[1] * inv)) * s + s), inv)


def _plane(v, a):
    """calc_coef4 for one channel: a0 (at the origin, half pixel folded in), dadx, dady."""
    (x0, y0), (x1, y1), (x2, y2) = v
    dx01, dy01 = f32(x0 - x1), f32(y0 - y1)
    dx20, dy20 = f32(x2 - x0), f32(y2 - y0)
    ooa = f32(f32(1.0) / f32(f32(dx01 * dy20) - f32(dy01 * dx20)))
    dx01, dy01, dx20, dy20 = f32(dx01 * ooa), f32(dy01 * ooa), f32(dx20 * ooa), f32(dy20 * ooa)
    da01, da20 = f32(a[0] - a[1]), f32(a[2] - a[0])
    dadx = f32(f32(da01 * dy20) - f32(da20 * dy01))
    dady = f32(f32(da20 * dx01) - f32(da01 * dx20))
    a0 = f32(a[0] - f32(f32(dadx * f32(x0 - f32(0.5))) + f32(dady * f32(y0 - f32(0.5)))))
    return a0, dadx, dady


def _at(p, i, j):
    a0, dadx, dady = p
    return _fma(dady, f32(j), _fma(dadx, f32(i), a0))


def _check(perspective, constant, seed):
    from phong.reference import mesa

    ctx = Context(W, H)
    _setup(PG, perspective)
    rng = np.random.default_rng(seed)
    pixels = 0
    for _ in range(12):
        if perspective:
            P = [(*rng.uniform(-3, 3, 2), -float(rng.uniform(1.5, 9))) for _ in range(3)]
        else:
            P = [(*rng.uniform(-1, 1, 2), float(rng.uniform(-0.9, 0.9))) for _ in range(3)]
        if constant:  # channels at rounding ties: one ulp off changes the byte
            c = [0.5, float(rng.uniform(0, 1)), (int(rng.integers(0, 255)) + 0.5) / 255, 1.0]
            cols = [c] * 3
        else:
            cols = [[*rng.uniform(0, 1, 3).tolist(), 1.0] for _ in range(3)]

        def draw(GL, GLU, GLUT, P=P, cols=cols):
            _setup(GL, perspective)
            GL.glBegin(GL.GL_TRIANGLES)
            for p, c in zip(P, cols, strict=True):
                GL.glColor4f(*c)
                GL.glVertex3f(*p)
            GL.glEnd()

        img, _ = mesa.MesaReference(W, H).render(draw)   # row 0 = bottom
        win = [_window(ctx, p) for p in P]
        v = [(x, y) for x, y, _ in win]
        # perspective_coef: each colour times its vertex's 1/w; the 1/w plane beside them
        planes = [_plane(v, [f32(cols[k][ch]) * win[k][2] for k in range(3)]) for ch in range(4)]
        q = _plane(v, [win[k][2] for k in range(3)])
        for j, i in zip(*np.nonzero(img[..., 3] > 0), strict=True):
            oow = f32(f32(1.0) / _at(q, i, j))
            c = np.array([f32(_at(p, i, j) * oow) for p in planes], f32)
            u8 = np.rint(np.clip(c, 0, 1).astype(f32) * f32(255)).astype(np.uint8)
            np.testing.assert_array_equal(u8, img[j, i], err_msg=f"pixel {i}, {j}")
            pixels += 1
    assert pixels > 500


def test_orthographic_smooth_triangles_follow_the_plane_model():
    _check(False, False, 3)


def test_perspective_smooth_triangles_follow_the_plane_model():
    _check(True, False, 4)


def test_orthographic_constant_colour_triangles_follow_the_plane_model():
    _check(False, True, 5)
