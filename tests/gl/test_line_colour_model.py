"""llvmpipe's smooth line colours, measured (docs/GL-SEMANTICS.md §20): a model of
lp_setup_line.c's interpolation written here in float32 NumPy reproduces every covered
pixel of Mesa's image, orthographic and perspective. phong.gl's lines interpolate
through their quads' triangles instead and stay within 1 of these values (issue 17):
this is the measured target for making them exact."""

import numpy as np

from phong.gl import GL as PG
from phong.gl import Context
from phong.pipeline import vertex

f32 = np.float32
W = H = 64


def _plane(v1, v2, a1, a2):
    """linear_coef with the 'wide-lines formula': the gradient only along the major axis,
    dadx = (a1 − a2)·dx·(1 + (dy/dx)²) / (dx² + dy²) (x-major), anchored at the first
    vertex with the half-pixel offset: a0 = a1 − (dadx·(x1 − ½) + dady·(y1 − ½))."""
    (x1, y1), (x2, y2) = v1, v2
    dx, dy = f32(x1 - x2), f32(y1 - y2)
    ooa = f32(f32(1.0) / f32(f32(dx * dx) + f32(dy * dy)))
    if abs(dx) >= abs(dy):
        dydx = f32(dy / dx)
        dx, dy = f32(dx * f32(f32(1.0) + f32(dydx * dydx))), f32(0.0)
    else:
        dxdy = f32(dx / dy)
        dx, dy = f32(0.0), f32(dy * f32(f32(1.0) + f32(dxdy * dxdy)))
    a1, a2 = np.asarray(a1, f32), np.asarray(a2, f32)
    da = (a1 - a2).astype(f32)
    dadx = ((da * dx).astype(f32) * ooa).astype(f32)
    dady = ((da * dy).astype(f32) * ooa).astype(f32)
    a0 = (a1 - ((dadx * f32(x1 - f32(0.5))).astype(f32)
                + (dady * f32(y1 - f32(0.5))).astype(f32)).astype(f32)).astype(f32)
    return a0, dadx, dady


def _at(p, i, j):
    """fma(dady, j, fma(dadx, i, a0)) in float32 (lp_bld_interp's fmuladd chain; the
    rounded-step form this test first used agrees on random colours, not on ties:
    tests/gl/test_line_planes.py)."""
    a0, dadx, dady = p
    ax = (dadx.astype(np.float64) * i + a0.astype(np.float64)).astype(f32)
    return (dady.astype(np.float64) * j + ax.astype(np.float64)).astype(f32)


def _setup(GL, perspective):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    if perspective:
        GL.glFrustum(-1, 1, -1, 1, 1, 10)
    else:
        GL.glOrtho(0, W, 0, H, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glClearColor(0, 0, 0, 0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)


def _window(ctx, P):
    """Window x, y and 1/w of a vertex as Mesa's vertex pipeline gives them (float32
    clip coordinates, fused viewport transform: phong.pipeline.raster.prims._window)."""
    clip = vertex.mesa_clip(np.array([[*P, 1.0]]), *ctx.mesa_matrices())[0].astype(f32)
    inv = f32(f32(1.0) / clip[3])
    s = np.float64(f32(W / 2))
    return (f32(np.float64(f32(clip[0] * inv)) * s + s),
            f32(np.float64(f32(clip[1] * inv)) * s + s), inv)


def _check(perspective, seed):
    from phong.reference import mesa

    ctx = Context(W, H)
    _setup(PG, perspective)
    rng = np.random.default_rng(seed)
    pixels = 0
    for _ in range(12):
        if perspective:
            P1 = (*rng.uniform(-2, 2, 2), -float(rng.uniform(2, 8)))
            P2 = (*rng.uniform(-2, 2, 2), -float(rng.uniform(2, 8)))
        else:
            P1 = (*(rng.integers(4, 60, 2) + rng.integers(0, 8, 2) / 8), 0.0)
            P2 = (*(rng.integers(4, 60, 2) + rng.integers(0, 8, 2) / 8), 0.0)
        c1, c2 = rng.uniform(0, 1, 4).tolist(), rng.uniform(0, 1, 4).tolist()

        def draw(GL, GLU, GLUT, P1=P1, P2=P2, c1=c1, c2=c2):
            _setup(GL, perspective)
            GL.glBegin(GL.GL_LINES)
            GL.glColor4f(*c1)
            GL.glVertex3f(*P1)
            GL.glColor4f(*c2)
            GL.glVertex3f(*P2)
            GL.glEnd()

        img, _ = mesa.MesaReference(W, H).render(draw)   # row 0 = bottom
        x1, y1, q1 = _window(ctx, P1)
        x2, y2, q2 = _window(ctx, P2)
        # perspective_coef: the colour times 1/w, then divided by the 1/w plane
        pc = _plane((x1, y1), (x2, y2), np.asarray(c1, f32) * q1, np.asarray(c2, f32) * q2)
        pq = _plane((x1, y1), (x2, y2), [q1], [q2])
        for j, i in zip(*np.nonzero(img[..., 3] > 0), strict=True):
            c = (_at(pc, i, j) * (f32(1) / _at(pq, i, j)[0])).astype(f32)
            u8 = np.rint(np.clip(c, 0, 1).astype(f32) * f32(255)).astype(np.uint8)
            np.testing.assert_array_equal(u8, img[j, i], err_msg=f"pixel {i}, {j}")
            pixels += 1
    assert pixels > 150


def test_orthographic_line_colours_follow_the_line_plane_model():
    _check(False, 5)


def test_perspective_line_colours_follow_the_line_plane_model():
    _check(True, 7)
