"""Smooth-shaded aliased lines take llvmpipe's own colour planes (docs/GL-SEMANTICS.md §20):
every pixel of random lines equal to Mesa's, bit for bit, on the direct path (plain lines
of any width) and on the quad path (stipple, user clip planes, polygon outlines), clipped
by the window and the near / far planes, lit and unlit, orthographic and perspective; and
smooth (GL_LINE_SMOOTH) lines shorter than a pixel — the last pieces of stippled strips —
covered as Mesa 22.3 covers them."""

import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from phong.gl import GL as PG
from phong.pipeline.raster import lines as raster_lines

W = 96
f32 = np.float32


def _lines(kind: str, seed: int, n: int = 60):
    """A draw of n random vertices as lines of ``kind`` (words: persp, wide, stipple,
    plane, strip, loop, poly, lit, sep, flat)."""
    rng = np.random.default_rng(seed)
    persp = "persp" in kind
    if persp:
        P = np.c_[rng.uniform(-3, 3, (n, 2)), -rng.uniform(0.5, 12, n)]   # near/far cut
    else:
        P = np.c_[rng.uniform(-6, W + 6, (n, 2)), rng.uniform(-1.2, 1.2, n)]
    C = rng.uniform(0, 1, (n, 4))
    N = rng.normal(size=(n, 3))
    mode = (PG.GL_LINE_STRIP if "strip" in kind else PG.GL_LINE_LOOP if "loop" in kind
            else PG.GL_TRIANGLES if "poly" in kind else PG.GL_LINES)

    def draw(GL):
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        if persp:
            GL.glFrustum(-1, 1, -1, 1, 1, 10)
        else:
            GL.glOrtho(0, W, 0, W, -1, 1)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        GL.glShadeModel(GL.GL_FLAT if "flat" in kind else GL.GL_SMOOTH)
        GL.glLineWidth(3 if "wide" in kind else 1)
        if "stipple" in kind:
            GL.glEnable(GL.GL_LINE_STIPPLE)
            GL.glLineStipple(2, 0x1C47)
        if "plane" in kind:
            GL.glClipPlane(GL.GL_CLIP_PLANE0, (1, 0.3, 0, 0.2) if persp else (0.6, 0.8, 0, -50))
            GL.glEnable(GL.GL_CLIP_PLANE0)
        if "poly" in kind:
            GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE)
        if "lit" in kind:
            GL.glEnable(GL.GL_LIGHTING)
            GL.glEnable(GL.GL_LIGHT0)
            GL.glEnable(GL.GL_NORMALIZE)
            GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1, 2, 3, 0))
            GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, (1, 1, 1, 1))
            GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 20)
            if "sep" in kind:
                GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL,
                                 GL.GL_SEPARATE_SPECULAR_COLOR)
        GL.glBegin(mode)
        for p, c, nn in zip(P, C, N, strict=True):
            GL.glColor4f(*c)
            GL.glNormal3f(*nn)
            GL.glVertex3f(*p)
        GL.glEnd()
    return draw


KINDS = ["plain", "persp", "wide", "wide persp", "strip", "loop persp", "stipple",
         "stipple persp", "strip stipple persp", "plane", "plane persp", "poly",
         "poly persp", "lit persp", "lit sep persp", "lit wide", "lit stipple persp",
         "flat persp"]


@pytest.mark.parametrize("kind", KINDS)
def test_line_colours_equal_mesa(both, kind):
    """Every pixel (RGBA, alpha included) of 3 × 60 random lines of each kind equals
    Mesa's."""
    drawn = 0
    for seed in range(3):
        ours, theirs = both(_lines(kind, seed), W, W)
        np.testing.assert_array_equal(ours, theirs, err_msg=f"{kind}, seed {seed}")
        drawn += int(theirs.any(-1).sum())
    assert drawn > 600


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.floats(-2.5, 2.5, width=32), min_size=4, max_size=4),
       st.lists(st.floats(0.5, 9.5, width=32), min_size=2, max_size=2),
       st.lists(st.floats(0, 1, width=32), min_size=8, max_size=8),
       st.sampled_from([1, 2, 4]))
@example(xy=[0.125, 1, 0, 0.25], depth=[5.75, 2], rgba=[0, 0, 0, 0, 0, 0, 0, 1], width=1)
def test_single_perspective_lines_equal_mesa(both, xy, depth, rgba, width):
    """One perspective line at a time (any w, the near plane cutting some or all of it):
    equal. (Found: a line whose ends are equally far outside one plane — in front of the
    near plane at one depth — was drawn whole: t = 0 / 0; Mesa rejects a line whose ends'
    clip masks share a plane. And: a short steep line, (24.52, 28.17) → (24, 27), whose 1/w
    extrapolated to its quad's corner past v1 is < 0, was drawn 3 px away, clipped.)"""
    def draw(GL):
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        GL.glFrustum(-1, 1, -1, 1, 1, 10)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        GL.glLineWidth(width)
        GL.glBegin(GL.GL_LINES)
        GL.glColor4f(*rgba[:4])
        GL.glVertex3f(xy[0], xy[1], -depth[0])
        GL.glColor4f(*rgba[4:])
        GL.glVertex3f(xy[2], xy[3], -depth[1])
        GL.glEnd()
    ours, theirs = both(draw, 48, 48)
    np.testing.assert_array_equal(ours, theirs)


def test_line_planes_by_hand():
    """A level line v1 = (2.5, 3.5) → v2 = (12.5, 3.5), colour 0 → 1, w = 1: the plane runs
    along x through v1's centre, (i + ½ − 2.5)/10 at pixel i; anchored at v1, so the line
    drawn the other way rounds on its own (its a0 from v2)."""
    i = np.arange(2, 13)
    j = np.full_like(i, 3)

    def colours(x1, x2, c1, c2):
        ddx, ddy, ooa = raster_lines.line_gradient(x1, 3.5, x2, 3.5)
        cf = np.tile(np.array([x1, 3.5, ddx, ddy, ooa, 1, 1, 0, 0, 0, 1], f32), (i.size, 1))
        e1 = np.full((i.size, 1), c1, f32)
        e2 = np.full((i.size, 1), c2, f32)
        return raster_lines.line_colors(cf, e1, e2, i, j)[:, 0]

    ddx, ddy, ooa = raster_lines.line_gradient(2.5, 3.5, 12.5, 3.5)
    assert (float(ddx), float(ddy), float(ooa)) == (-10.0, 0.0, float(f32(1) / f32(100)))
    fwd = colours(2.5, 12.5, 0.0, 1.0)
    np.testing.assert_allclose(fwd, (i + 0.5 - 2.5) / 10, atol=1e-6)
    assert fwd[0] == f32(0.0) - f32(f32(0.1) * f32(2.0)) + f32(f32(0.1) * f32(2.0))
    back = colours(12.5, 2.5, 1.0, 0.0)
    np.testing.assert_allclose(back, fwd, atol=1e-6)
    # a y-major line has no gradient along x
    ddx, ddy, _ = raster_lines.line_gradient(3.5, 2.5, 4.5, 12.5)
    assert float(ddx) == 0.0 and float(ddy) == float(f32(-10) * f32(1 + f32(0.1) ** 2))


def test_steep_short_line_corners_in_front():
    """The falsifying line (24.52, 28.17) → (24, 27) at w = 5.75 → 2: its quad's corners
    past v1 (y = 29) are where the extrapolated 1/w is < 0; they are given w = 1 (and the
    affine share of v2), so no corner is behind the eye and each lands on its own
    fixed-point position (the rasterizer kept none of it before, and drew 3 px away)."""
    clip = np.array([[0.125, 1, 11 / 9 * 5.75 - 20 / 9, 5.75], [0, 0.25, 2 / 9, 2]])
    q = raster_lines.lines(clip, np.array([[0, 1]]), (0, 0, 48, 48), (0, 1), 1.0)
    x, y, _, _ = raster_lines.window_positions(clip, (0, 0, 48, 48), (0, 1))
    _, X, Y, u = raster_lines.line_quads(x[:1], y[:1], x[1:], y[1:], 1.0)
    assert (u[0] < -0.5).sum() == 2    # two corners beyond v1: 1/w < 0 there
    assert (q.clip[:, 3] > 0).all()
    np.testing.assert_allclose(q.clip[:, 3], 1.0)
    np.testing.assert_allclose((q.clip[:, 0] / q.clip[:, 3] + 1) * 24 - 0.5, X[0] / 256)
    np.testing.assert_allclose((q.clip[:, 1] / q.clip[:, 3] + 1) * 24 - 0.5, Y[0] / 256)
    np.testing.assert_allclose(q.weight, u[0])


def test_line_end_colours_clip_then_stipple():
    """The clipper's mix at a clipped end (c + t·(other − c)), then the stipple piece's
    (c₁ + t·(c₂ − c₁)), in float32; t = 0 / 1 keep the vertex colour itself."""
    ea = np.array([[0.2, 0.4]], f32)
    eb = np.array([[1.0, 0.0]], f32)
    cf = np.zeros((1, 11), f32)
    cf[0, 7:] = [0.25, 0.5, 0.0, 1.0]          # tA, tB, ts0, ts1
    p1, p2 = raster_lines.line_end_colors(ea, eb, cf)
    np.testing.assert_array_equal(p1, [[f32(0.4), f32(0.3)]])   # 0.2 + 0.25·0.8, 0.4 − 0.1
    np.testing.assert_array_equal(p2, [[f32(0.6), f32(0.2)]])   # 1 + 0.5·(0.2 − 1), 0 + 0.2
    cf[0, 9:] = [0.5, 0.75]
    q1, q2 = raster_lines.line_end_colors(ea, eb, cf)
    np.testing.assert_allclose(q1, p1 + 0.5 * (p2 - p1), atol=1e-7)
    np.testing.assert_allclose(q2, p1 + 0.75 * (p2 - p1), atol=1e-7)


@pytest.mark.parametrize("mode", [PG.GL_LINE_STRIP, PG.GL_LINE_LOOP])
@pytest.mark.parametrize("factor,pattern", [(1, 0x0F0F), (3, 0xAAAA), (2, 0x1C47)])
def test_smooth_stippled_strips_match_mesa(both, mode, factor, pattern):
    """GL_LINE_SMOOTH + glLineStipple on strips: the pieces where a strip's segments end
    (their last, shorter than a pixel) are covered as Mesa covers them — alphas within 1
    (they were up to 39 apart), the same pixels."""
    rng = np.random.default_rng(21)   # test_lines._random_prims(mode, 16, 1, 21)
    P = rng.uniform(-4, 68, (16, 2))
    C = rng.uniform(0.2, 1, (16, 3))

    def draw(GL):
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        GL.glOrtho(0, 64, 0, 64, -1, 1)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        GL.glEnable(GL.GL_LINE_SMOOTH)
        GL.glEnable(GL.GL_LINE_STIPPLE)
        GL.glLineStipple(factor, pattern)
        GL.glBegin(mode)
        for p, c in zip(P, C, strict=True):
            GL.glColor3f(*c)
            GL.glVertex2f(*p)
        GL.glEnd()
    ours, theirs = both(draw, 64, 64)
    np.testing.assert_array_equal(ours[..., :3].any(-1), theirs[..., :3].any(-1))
    assert theirs[..., :3].any(-1).sum() > 300
    assert np.abs(ours.astype(int) - theirs.astype(int)).max() <= 1


@pytest.mark.parametrize("length", [0.1, 0.2, 0.35, 0.5, 0.65, 0.8, 0.95, 1.3])
@pytest.mark.parametrize("stippled", [False, True])
def test_short_smooth_lines_match_mesa(both, length, stippled):
    """A smooth line (or the last piece of a stippled one) shorter than a pixel: Mesa's
    coverage along it is (l − |t|)·ℓ/l (at ℓ = 0.2, 38 of 255 where the plain rule gives
    115); a piece of 1.3 px is covered by the plain rule."""
    x0 = 10.3 if stippled else 19.3
    x1 = 19.3 + length

    def draw(GL):
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        GL.glOrtho(0, 32, 0, 32, -1, 1)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        GL.glEnable(GL.GL_LINE_SMOOTH)
        if stippled:   # only the last, partial step (bit 9) on
            GL.glEnable(GL.GL_LINE_STIPPLE)
            GL.glLineStipple(1, 1 << 9)
        GL.glBegin(GL.GL_LINES)
        GL.glColor3f(1, 1, 1)
        GL.glVertex2f(x0, 20.4)
        GL.glVertex2f(x1, 20.4)
        GL.glEnd()
    ours, theirs = both(draw, 32, 32)
    np.testing.assert_array_equal(ours[..., 3] > 0, theirs[..., 3] > 0)
    assert theirs[..., 3].any()
    assert np.abs(ours.astype(int) - theirs.astype(int)).max() <= 1


@pytest.mark.parametrize("stipple", [False, True])
@pytest.mark.parametrize("per_vertex", [False, True])
def test_tie_colours_equal_mesa(both, stipple, per_vertex):
    """Colours on rounding ties (0.3, 0.5, 0.6, 0.9 · 255 are k + ½ to within an ulp), where
    an ulp of interpolation decides the byte: the planes are evaluated with fused
    multiply-adds and multiplied by the reciprocal of the 1/w plane (166 of 461 px differed
    with separately rounded steps and a division); the current colour alone (glColor outside
    glBegin / glEnd) reaches the fragments uninterpolated."""
    ties = np.array([0.3, 0.6, 0.9, 0.5, 0.1, 0.7])

    def draw(GL):
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        GL.glFrustum(-1, 1, -1, 1, 1, 10)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        if stipple:
            GL.glEnable(GL.GL_LINE_STIPPLE)
            GL.glLineStipple(1, 0x3F3F)
        r = np.random.default_rng(3)
        GL.glColor4f(0.3, 0.6, 0.9, 0.5)
        GL.glBegin(GL.GL_LINES)
        for _ in range(40):
            c = r.choice(ties, 4)
            for _end in range(2):
                if per_vertex:
                    GL.glColor4f(*c)
                GL.glVertex3f(*r.uniform(-2, 2, 2), -r.uniform(1.5, 9))
        GL.glEnd()
    ours, theirs = both(draw, 64, 64)
    assert theirs.any(-1).sum() > 250
    np.testing.assert_array_equal(ours, theirs)
