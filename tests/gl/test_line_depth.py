"""Depth ties of points and lines against Mesa llvmpipe (docs/GL-SEMANTICS.md §13).

llvmpipe sets a line's depth up from its first vertex (lp_setup_line.c's coefficients,
float32), so a segment drawn a→b and again b→a — every edge of a freeglut wire polyhedron,
every shared edge of a polygon drawn with glPolygonMode(GL_LINE) — wins or loses the depth
tie pixel by pixel as Mesa's last bit decides; these scenes check that phong's winner is
Mesa's on every pixel.
"""

import numpy as np
import pytest

from phong.pipeline.raster import lines as raster_lines

W = 64


def _exact(ours, theirs, min_drawn):
    drawn = theirs[..., :3].any(-1)
    assert drawn.sum() >= min_drawn
    np.testing.assert_array_equal(ours[..., :3].any(-1), drawn)
    assert np.abs(ours.astype(int) - theirs.astype(int)).max() <= 1


def _reversed_pairs(GL, width=1.0):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-1, 1, -1, 1, 1, 10)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glLineWidth(width)
    rng = np.random.default_rng(1)
    for _ in range(40):
        a = rng.uniform(-1, 1, 3) * [1.5, 1.5, 1] + [0, 0, -3]
        b = rng.uniform(-1, 1, 3) * [1.5, 1.5, 1] + [0, 0, -3]
        GL.glBegin(GL.GL_LINES)
        GL.glColor3f(1, 0, 0)
        GL.glVertex3f(*a)
        GL.glVertex3f(*b)
        GL.glColor3f(0, 1, 0)
        GL.glVertex3f(*b)
        GL.glVertex3f(*a)
        GL.glEnd()


@pytest.mark.parametrize("width", [1, 3])
def test_reversed_segments_tie_as_mesa(both, width):
    """40 segments drawn a→b in red, then b→a in green under GL_LESS: the green copy wins
    exactly where Mesa's depth of b→a is below its depth of a→b (on 40 of 498 px at
    width 1)."""
    ours, theirs = both(lambda GL: _reversed_pairs(GL, width), W, W)
    _exact(ours, theirs, 300)
    assert (theirs[..., 1] > 0).sum() > 10          # both copies win somewhere
    assert (theirs[..., 0] > 0).sum() > 100


@pytest.mark.parametrize("stipple", [False, True])
def test_outlined_mesh_shared_edges_tie_as_mesa(both, stipple):
    """A lit height field of quad strips as GL_LINE polygons (every inner edge drawn by
    two triangles in opposite directions), flat-shaded, depth-tested; optionally stippled
    (each piece's depth set up from its own first vertex)."""
    def draw(GL):
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        GL.glFrustum(-0.6, 0.6, -0.6, 0.6, 1, 10)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        GL.glTranslatef(0, 0, -3)
        GL.glRotatef(35, 1, 0.2, 0)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glShadeModel(GL.GL_FLAT)
        GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE)
        if stipple:
            GL.glEnable(GL.GL_LINE_STIPPLE)
            GL.glLineStipple(2, 0x3F3F)
        n = 9
        u = np.linspace(-1.2, 1.2, n)
        for i in range(n - 1):
            GL.glBegin(GL.GL_QUAD_STRIP)
            for j in range(n):
                for x in (u[i], u[i + 1]):
                    GL.glNormal3f(-0.6 * x, 0.4 * u[j], 1)
                    GL.glVertex3f(x, u[j], 0.3 * (x * x - u[j] * u[j]))
            GL.glEnd()
    _exact(*both(draw, W, W), 400)


def test_line_depth_planes_hand_worked():
    """lp_setup_line.c with the wide-lines formula: an x-major line (0.5, 0.5, z=0) →
    (4.5, 1.5, z=1): d = v1 − v2 = (−4, −1), dadx = (0 − 1)·(−4)(1 + 1/16)/17 = 0.25,
    dady = 0, a0 = 0 − 0.25·(0.5 − 0.5) = 0; drawn the other way, a0 = 1 − 0.25·4 = 0."""
    a0, gx, gy = raster_lines.line_depth_planes(0.5, 0.5, 0.0, 4.5, 1.5, 1.0)
    assert (float(a0), float(gx), float(gy)) == (0.0, 0.25, 0.0)
    a0, gx, gy = raster_lines.line_depth_planes(4.5, 1.5, 1.0, 0.5, 0.5, 0.0)
    assert (float(a0), float(gx), float(gy)) == (0.0, 0.25, 0.0)
    # y-major: the gradient along y only
    a0, gx, gy = raster_lines.line_depth_planes(0.5, 0.5, 0.0, 1.5, 4.5, 1.0)
    assert (float(gx), float(gy)) == (0.0, 0.25)


def test_depth_frame_is_exact():
    """The triangle rasterizer's plane fit through depth_frame's corners gives back the
    float32 coefficients bit for bit (any exponent gap between a0 and the gradient)."""
    rng = np.random.default_rng(0)
    a0 = rng.uniform(-2, 2, 200).astype(np.float32)
    g = (rng.uniform(-1, 1, 200) * 10.0 ** rng.uniform(-9, 2, 200)).astype(np.float32)
    for gx, gy in ((g, np.zeros_like(g)), (np.zeros_like(g), g)):
        f = raster_lines.depth_frame(a0, gx, gy)
        for tri in ([0, 2, 1], [0, 3, 2]):
            p = f[:, tri]                     # (Q, 3, (z, x, y))
            x1, y1, z1 = (p[:, 1, k] - p[:, 0, k] for k in (1, 2, 0))
            x2, y2, z2 = (p[:, 2, k] - p[:, 0, k] for k in (1, 2, 0))
            det = x1 * y2 - x2 * y1
            zx = (z1 * y2 - z2 * y1) / det
            zy = (x1 * z2 - x2 * z1) / det
            za = p[:, 0, 0] + (0.5 - p[:, 0, 1]) * zx + (0.5 - p[:, 0, 2]) * zy
            np.testing.assert_array_equal(za, a0.astype(np.float64))
            np.testing.assert_array_equal(zx, gx.astype(np.float64))
            np.testing.assert_array_equal(zy, gy.astype(np.float64))


def test_mesa_clip_is_float32_mvp_times_v():
    """vertex.mesa_clip: MVP = P·M in float32 (left-to-right sums), then x·c₀ + y·c₁ +
    z·c₂ + w·c₃ in float32 — worked for one vertex with exact float32 values."""
    from phong.pipeline import vertex
    M = np.eye(4)
    M[:3, 3] = (0.5, -0.25, -3.0)
    P = np.diag([2.0, 2.0, -1.5, 0.0])
    P[2, 3], P[3, 2] = -2.5, -1.0
    obj = np.array([[1.0, 2.0, 0.5, 1.0]])
    clip = vertex.mesa_clip(obj, M, P)
    eye = np.array([1.5, 1.75, -2.5, 1.0])
    np.testing.assert_array_equal(clip[0], P @ eye)   # exact here: all values dyadic
