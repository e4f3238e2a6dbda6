"""phong.raster: fill rule, watertightness, depth, perspective-correct barycentrics,
clipping, culling, and input validation. Expectations are derived in each test."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from phong.pipeline.raster import Fragments, RasterTarget, rasterize


def win_to_clip(xy, size, z=0.0, w=1.0):
    """(N,2) window positions in a size x size viewport -> (N,4) clip coordinates."""
    xy = np.asarray(xy, float)
    n = len(xy)
    z = np.broadcast_to(np.asarray(z, float), (n,))
    w = np.broadcast_to(np.asarray(w, float), (n,))
    ndc = xy / size * 2.0 - 1.0
    return np.c_[ndc[:, 0] * w, ndc[:, 1] * w, z * w, w]


def coverage(frags: Fragments, w: int, h: int) -> np.ndarray:
    """(H,W) count of fragments per pixel, row 0 = bottom."""
    img = np.zeros(w * h, int)
    np.add.at(img, frags.pixel, 1)
    return img.reshape(h, w)


def winners(frags: Fragments, w: int, h: int) -> np.ndarray:
    img = np.full(w * h, -1)
    img[frags.pixel] = frags.tri
    return img.reshape(h, w)


SQUARE = [[2.5, 2.5], [8.5, 2.5], [8.5, 8.5], [2.5, 8.5]]


# -- fill rule -------------------------------------------------------------------------

@pytest.mark.parametrize("tris", [[[0, 1, 2], [0, 2, 3]], [[0, 2, 1], [0, 3, 2]],
                                  [[1, 2, 3], [1, 3, 0]]])
def test_fill_rule_square(tris):
    t = RasterTarget(16, 16)
    f = rasterize(t, win_to_clip(SQUARE, 16), np.array(tris))
    cov = coverage(f, 16, 16)
    expected = np.zeros((16, 16), int)
    expected[2:8, 2:8] = 1  # rows 2..7 (y up), cols 2..7: left/bottom edges drawn
    np.testing.assert_array_equal(cov, expected)


def test_fill_rule_left_and_bottom_edges_only():
    # a right triangle with legs on pixel centres: x = 2.5 (left), y = 2.5 (bottom),
    # hypotenuse x + y = 12 through centres (upper-right edge, not drawn)
    t = RasterTarget(16, 16)
    f = rasterize(t, win_to_clip([[2.5, 2.5], [9.5, 2.5], [2.5, 9.5]], 16), np.array([[0, 1, 2]]))
    cov = coverage(f, 16, 16)
    jj, ii = np.mgrid[0:16, 0:16]
    cx, cy = ii + 0.5, jj + 0.5
    expected = (cx >= 2.5) & (cy >= 2.5) & (cx + cy < 12.0)
    np.testing.assert_array_equal(cov, expected.astype(int))


def test_row_zero_is_bottom():
    t = RasterTarget(8, 8)
    f = rasterize(t, win_to_clip([[0, 0], [8, 0], [0, 1]], 8), np.array([[0, 1, 2]]))
    rows = np.unique(f.pixel // 8)
    assert rows.tolist() == [0]


# -- watertightness --------------------------------------------------------------------

def test_shared_edge_drawn_once():
    rng = np.random.default_rng(1)
    size = 64
    for _ in range(20):
        q = rng.uniform(-5, size + 5, (4, 2))
        t = RasterTarget(size, size)
        # quad split along the diagonal 0-2; make it convex-ish by ordering around centre
        c = q.mean(0)
        q = q[np.argsort(np.arctan2(q[:, 1] - c[1], q[:, 0] - c[0]))]
        f = rasterize(t, win_to_clip(q, size), np.array([[0, 1, 2], [2, 3, 0]]),
                      depth_func="always")
        cov = coverage(f, size, size)
        assert cov.max() <= 1
        # every centre strictly inside the quad is covered (and none outside)
        jj, ii = np.mgrid[0:size, 0:size]
        p = np.stack([ii + 0.5, jj + 0.5], -1)
        inside = np.ones((size, size), bool)
        for k in range(4):
            a, b = q[k], q[(k + 1) % 4]
            e = (b[0] - a[0]) * (p[..., 1] - a[1]) - (b[1] - a[1]) * (p[..., 0] - a[0])
            inside &= e > 1e-2
        assert np.all(cov[inside] == 1)


def test_fan_covers_every_pixel_once():
    size = 48
    k = 37
    ang = np.linspace(0, 2 * np.pi, k, endpoint=False) + 0.1
    ring = np.stack([24.3 + 60 * np.cos(ang), 23.7 + 60 * np.sin(ang)], 1)
    pts = np.vstack([[24.3, 23.7], ring])
    tris = np.stack([np.zeros(k, int), 1 + np.arange(k), 1 + (np.arange(k) + 1) % k], 1)
    tris[::2] = tris[::2, ::-1]  # both windings
    f = rasterize(RasterTarget(size, size), win_to_clip(pts, size), tris, depth_func="always")
    np.testing.assert_array_equal(coverage(f, size, size), np.ones((size, size), int))


def test_jittered_grid_watertight():
    rng = np.random.default_rng(7)
    size, g = 64, 9
    jj, ii = np.meshgrid(np.arange(g + 1), np.arange(g + 1), indexing="ij")
    p = np.stack([ii, jj], -1).reshape(-1, 2) * (size / (g - 1)) - 4.0
    inner = (ii > 0) & (ii < g) & (jj > 0) & (jj < g)
    p[inner.reshape(-1)] += rng.uniform(-2.5, 2.5, (int(inner.sum()), 2))
    q = (jj[:-1, :-1] * (g + 1) + ii[:-1, :-1]).reshape(-1)
    tris = np.concatenate([np.stack([q, q + 1, q + g + 2], 1), np.stack([q, q + g + 2, q + g + 1], 1)])
    f = rasterize(RasterTarget(size, size), win_to_clip(p, size), tris, depth_func="always")
    np.testing.assert_array_equal(coverage(f, size, size), np.ones((size, size), int))


# -- depth -----------------------------------------------------------------------------

BIG = [[-1, -1], [20, -1], [-1, 20]]


def two_layers(z_first, z_second, **kw):
    t = RasterTarget(8, 8)
    clip = np.vstack([win_to_clip(BIG, 8, z=z_first), win_to_clip(BIG, 8, z=z_second)])
    f = rasterize(t, clip, np.array([[0, 1, 2], [3, 4, 5]]), **kw)
    return t, f


@pytest.mark.parametrize("func, near_first, far_first", [
    ("less", 1, 0), ("lequal", 1, 0), ("greater", 0, 1), ("gequal", 0, 1),
    ("always", 1, 1), ("notequal", 1, 1)])
def test_depth_func_winner(func, near_first, far_first):
    # first triangle at z_ndc -0.5 (window 0.25), second at 0.5 (0.75), and the reverse;
    # expected winner index = 1 if the second triangle passes against the first
    t = RasterTarget(8, 8)
    for zs, second_wins in (((-0.5, 0.5), far_first), ((0.5, -0.5), near_first)):
        t.clear_depth(1.0 if func in ("less", "lequal", "always", "notequal") else 0.0)
        clip = np.vstack([win_to_clip(BIG, 8, z=zs[0]), win_to_clip(BIG, 8, z=zs[1])])
        f = rasterize(t, clip, np.array([[0, 1, 2], [3, 4, 5]]), depth_func=func)
        assert len(f) == 64
        assert np.all(f.tri == (1 if second_wins else 0)), (func, zs)


def test_depth_equal_and_never():
    t, f = two_layers(0.2, 0.2, depth_func="lequal")
    assert np.all(f.tri == 1)
    t = RasterTarget(8, 8)
    t.depth.fill(0.6)  # window z of z_ndc 0.2
    clip = win_to_clip(BIG, 8, z=0.2)
    f = rasterize(t, clip, np.array([[0, 1, 2]]), depth_func="equal")
    assert len(f) == 64
    assert len(rasterize(t, clip, np.array([[0, 1, 2]]), depth_func="never")) == 0


def test_depth_write_and_test_flags():
    t = RasterTarget(8, 8)
    clip = win_to_clip(BIG, 8, z=0.0)
    f = rasterize(t, clip, np.array([[0, 1, 2]]), depth_write=False)
    assert len(f) == 64 and np.all(t.depth == 1.0)
    # depth_test=False: everything passes and nothing is written
    t.depth.fill(0.1)
    f = rasterize(t, clip, np.array([[0, 1, 2]]), depth_test=False)
    assert len(f) == 64 and np.all(t.depth == np.float32(0.1))
    # submission order within one call with depth_write=False: last passing wins
    t.depth.fill(1.0)
    two = np.vstack([clip, win_to_clip(BIG, 8, z=0.5)])
    f = rasterize(t, two, np.array([[0, 1, 2], [3, 4, 5]]), depth_write=False)
    assert np.all(f.tri == 1)


def test_depth_hidden_triangle_behind():
    t = RasterTarget(16, 16)
    front = win_to_clip([[0, 0], [16, 0], [0, 16]], 16, z=-0.2)
    back = win_to_clip([[0, 0], [16, 0], [16, 16]], 16, z=0.4)
    f = rasterize(t, np.vstack([front, back]), np.array([[0, 1, 2], [3, 4, 5]]))
    w = winners(f, 16, 16)
    jj, ii = np.mgrid[0:16, 0:16]
    # pixel centres below the diagonal x + y < 16 belong to the front triangle
    assert np.all(w[(ii + jj + 1) < 16] == 0)
    assert np.all(w[(ii + 0.5) > (jj + 0.5)][(ii + jj + 1)[(ii + 0.5) > (jj + 0.5)] > 16] == 1)


def test_depth_values_linear_in_window_space():
    # z_ndc = -1 at x=0 ... +1 at x=16 with perspective w (1 and 3): window z is linear in
    # window x regardless of w; depth_range (0.2, 0.6)
    size = 16
    xy = [[0, 0], [16, 0], [0, 16], [16, 16]]
    z = np.array([-1.0, 1.0, -1.0, 1.0])
    w = np.array([1.0, 3.0, 1.0, 3.0])
    t = RasterTarget(size, size)
    f = rasterize(t, win_to_clip(xy, size, z=z, w=w), np.array([[0, 1, 3], [0, 3, 2]]),
                  depth_range=(0.2, 0.6))
    x = f.pixel % size + 0.5
    expected = 0.2 + 0.4 * x / 16.0
    np.testing.assert_allclose(f.depth, expected, atol=2e-6)
    np.testing.assert_array_equal(t.depth.reshape(-1)[f.pixel], f.depth)
    assert f.depth.dtype == np.float32
    # extending past the viewport: clipped at it; depth planes then come from vertices
    # snapped to 1/256 pixel, so z may be off by slope/512 = 0.025/512 ~ 5e-5
    xy = [[0, -2], [16, -2], [0, 40], [16, 40]]
    t.clear_depth()
    f = rasterize(t, win_to_clip(xy, size, z=z, w=w), np.array([[0, 1, 3], [0, 3, 2]]),
                  depth_range=(0.2, 0.6))
    assert len(f) == 256
    np.testing.assert_allclose(f.depth, 0.2 + 0.4 * (f.pixel % size + 0.5) / 16.0, atol=6e-5)


# -- perspective-correct barycentrics ----------------------------------------------------

def test_perspective_correct_midpoint():
    # quad receding from w = 2 (bottom) to w = 6 (top), attribute 0 -> 1 bottom to top
    size = 128
    w = np.array([2.0, 2.0, 6.0, 6.0])
    ndc = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], float)
    clip = np.c_[ndc * w[:, None], np.zeros(4), w]
    tris = np.array([[0, 1, 2], [0, 2, 3]])
    f = rasterize(RasterTarget(size, size), clip, tris)
    attr = np.array([0.0, 0.0, 1.0, 1.0])
    value = (f.bary * attr[tris[f.tri]]).sum(1)
    row = f.pixel // size
    # by hand: screen t=(y+0.5)/64, perspective t' = (t/6) / ((1-t)/2 + t/6)
    ts = (row + 0.5) / size
    np.testing.assert_allclose(value, (ts / 6) / ((1 - ts) / 2 + ts / 6), atol=2e-6)
    # docs/GL-SEMANTICS.md §4: midpoint colour 0.25294 (t = 64.5/128 -> 129/510); screen-linear
    # interpolation would give 0.504
    np.testing.assert_allclose(value[row == 64], 0.25294, atol=5e-5)


def test_bary_reproduces_vertex_attribute_linear_in_clip_space():
    rng = np.random.default_rng(3)
    clip = np.c_[rng.uniform(-1, 1, (3, 2)) * 2, rng.uniform(-1, 1, 3), [2.0, 3.0, 5.0]]
    clip[:, :2] = np.array([[-1.5, -1.5], [2.5, -1.8], [0.1, 4.5]])
    f = rasterize(RasterTarget(32, 32), clip, np.array([[0, 1, 2]]))
    assert len(f) > 100
    # the clip-space point given by bary projects back onto the pixel centre
    p = f.bary.astype(np.float64) @ clip
    px = (p[:, 0] / p[:, 3] + 1) * 16
    py = (p[:, 1] / p[:, 3] + 1) * 16
    np.testing.assert_allclose(px, f.pixel % 32 + 0.5, atol=0.02)
    np.testing.assert_allclose(py, f.pixel // 32 + 0.5, atol=0.02)


# -- clipping --------------------------------------------------------------------------

def perspective(fovy_tan=1.0, near=0.5, far=20.0):
    return np.array([[1 / fovy_tan, 0, 0, 0], [0, 1 / fovy_tan, 0, 0],
                     [0, 0, -(far + near) / (far - near), -2 * far * near / (far - near)],
                     [0, 0, -1, 0]])


def test_mesh_crossing_near_plane_no_holes():
    # a plane z = -0.2 .. seen edge-on? No: a floor grid from behind the eye to far away,
    # crossing the near plane; it must cover exactly the screen region below the horizon
    g = 30
    xs = np.linspace(-40, 40, g + 1)
    zs = np.linspace(5, -60, g + 1)  # from behind the eye to in front
    X, Z = np.meshgrid(xs, zs)
    eye = np.c_[X.reshape(-1), np.full(X.size, -1.0), Z.reshape(-1), np.ones(X.size)]
    clip = eye @ perspective().T
    q = (np.arange(g)[:, None] * (g + 1) + np.arange(g)[None, :]).reshape(-1)
    tris = np.concatenate([np.stack([q, q + 1, q + g + 2], 1), np.stack([q, q + g + 2, q + g + 1], 1)])
    size = 64
    f = rasterize(RasterTarget(size, size), clip, tris, depth_func="always")
    cov = coverage(f, size, size)
    assert cov.max() == 1
    assert np.all(np.isfinite(f.bary)) and np.allclose(f.bary.sum(1), 1, atol=1e-5)
    assert f.bary.min() >= -1e-6
    # floor y = -1: a pixel at ndc y < 0 is covered iff its ray hits the floor before the
    # far plane; rows well below the horizon (ndc y < -0.1) must all be covered
    rows = (np.arange(size) + 0.5) / size * 2 - 1
    must = rows < -0.1
    assert np.all(cov[must] == 1)
    assert np.all(cov[rows > 0] == 0)


def test_clipped_bary_are_original_weights():
    # one triangle with a vertex behind the eye: bary must interpolate clip positions of
    # the original vertices to a point that projects onto the pixel centre
    clip = np.array([[-1.0, -1.0, 0.0, 1.0], [1.0, -1.0, 0.0, 1.0], [0.0, 3.0, -3.0, -2.0]])
    f = rasterize(RasterTarget(32, 32), clip, np.array([[0, 1, 2]]))
    assert len(f) > 10 and np.all(f.tri == 0)
    p = f.bary.astype(np.float64) @ clip
    assert np.all(p[:, 3] > 0) and np.all(p[:, 2] >= -p[:, 3] - 1e-6)
    np.testing.assert_allclose((p[:, 0] / p[:, 3] + 1) * 16, f.pixel % 32 + 0.5, atol=0.02)
    np.testing.assert_allclose((p[:, 1] / p[:, 3] + 1) * 16, f.pixel // 32 + 0.5, atol=0.02)


def test_far_plane_and_fully_outside():
    t = RasterTarget(8, 8)
    far = win_to_clip(BIG, 8, z=1.5)
    assert len(rasterize(t, far, np.array([[0, 1, 2]]))) == 0
    left = win_to_clip([[-30, 0], [-10, 0], [-20, 8]], 8)
    assert len(rasterize(t, left, np.array([[0, 1, 2]]))) == 0


def test_huge_coordinates():
    size = 16
    clip = np.array([[-1e7, -1e7, 0, 1], [1e7, -1e7, 0, 1], [0, 1e7, 0, 1]], float)
    f = rasterize(RasterTarget(size, size), clip, np.array([[0, 1, 2]]))
    assert len(f) == size * size
    assert np.all(np.isfinite(f.bary)) and np.allclose(f.bary.sum(1), 1, atol=1e-5)


# -- culling and facing ----------------------------------------------------------------

CCW = [[1, 1], [7, 1], [1, 7]]


@pytest.mark.parametrize("front_face, cull, order, drawn, facing", [
    ("ccw", "none", [0, 1, 2], True, True), ("ccw", "back", [0, 1, 2], True, True),
    ("ccw", "back", [0, 2, 1], False, False), ("ccw", "front", [0, 1, 2], False, True),
    ("ccw", "front", [0, 2, 1], True, False), ("cw", "back", [0, 1, 2], False, False),
    ("cw", "back", [0, 2, 1], True, True), ("ccw", "front_and_back", [0, 1, 2], False, True),
])
def test_cull_and_front_face(front_face, cull, order, drawn, facing):
    f = rasterize(RasterTarget(8, 8), win_to_clip(CCW, 8), np.array([order]),
                  cull=cull, front_face=front_face)
    assert (len(f) > 0) == drawn
    assert f.front_facing.tolist() == [facing]


def test_facing_of_clipped_triangle():
    # CCW on screen, one vertex behind the near plane
    clip = np.array([[-1.0, -1.0, 0.0, 1.0], [1.0, -1.0, 0.0, 1.0], [0.0, 3.0, -3.0, -2.0]])
    f = rasterize(RasterTarget(16, 16), clip, np.array([[0, 1, 2], [0, 2, 1]]), cull="back")
    assert f.front_facing.tolist() == [True, False]
    assert len(f) > 0 and np.all(f.tri == 0)


# -- properties ------------------------------------------------------------------------

coord = st.floats(-3.0, 3.0, allow_nan=False)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(coord, coord, st.floats(-1.5, 1.5), st.floats(-1.0, 4.0)),
                min_size=3, max_size=9))
@example([(0.0, 0.0, 0.0, 1.0), (0.0, 0.0, 0.0, 1.3480932221688713e-241), (0.0, 1.0, 0.0, 1.0)])
def test_bary_property(vs):
    clip = np.array(vs, float)
    n = len(clip) // 3
    tris = np.arange(3 * n).reshape(n, 3)
    f = rasterize(RasterTarget(24, 20), clip, tris, depth_func="always")
    assert not np.isnan(f.bary).any() and not np.isnan(f.depth).any()
    eps = 1e-6
    assert f.bary.min(initial=0) >= -eps and f.bary.max(initial=1) <= 1 + eps
    np.testing.assert_allclose(f.bary.sum(1), 1, atol=1e-5)
    assert np.all((f.depth >= 0) & (f.depth <= 1))
    assert len(np.unique(f.pixel)) == len(f)
    assert np.all((f.tri >= 0) & (f.tri < n))


@pytest.mark.parametrize("w", [1.3480932221688713e-241, 1e-39, 0.0, -0.0])
def test_vertex_whose_float32_reciprocal_overflows_is_not_drawn(w):
    """A vertex with w below 1/FLT_MAX (float32 w 0 or subnormal: llvmpipe's 1/w is not
    finite) inside the view volume: its triangle is not drawn, never NaN depths (the
    bary property found w = 1.35e-241)."""
    clip = np.array([[0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, w], [0.0, 1.0, 0.0, 1.0],
                     [-1, -1, 0, 1], [1, -1, 0, 1], [-1, 1, 0, 1]])
    f = rasterize(RasterTarget(24, 20), clip, np.array([[0, 1, 2], [3, 4, 5]]),
                  depth_func="always", cull="none")
    assert len(f) > 0 and np.all(f.tri == 1)
    assert not np.isnan(f.depth).any() and not np.isnan(f.bary).any()


def test_buffers_reused_across_frames():
    rng = np.random.default_rng(5)
    t = RasterTarget(40, 30)
    for n in (50, 5, 200):
        clip = win_to_clip(rng.uniform(-5, 45, (3 * n, 2)), 40, z=rng.uniform(-1, 1, 3 * n))
        tris = np.arange(3 * n).reshape(n, 3)
        t.clear_depth()
        a = rasterize(t, clip, tris)
        t2 = RasterTarget(40, 30)
        b = rasterize(t2, clip, tris)
        np.testing.assert_array_equal(a.pixel, b.pixel)
        np.testing.assert_array_equal(a.tri, b.tri)


def test_viewport_offset():
    t = RasterTarget(20, 20)
    clip = np.array([[-1, -1, 0, 1], [3, -1, 0, 1], [-1, 3, 0, 1]], float)  # covers viewport
    f = rasterize(t, clip, np.array([[0, 1, 2]]), viewport=(5, 3, 10, 8))
    x, y = f.pixel % 20, f.pixel // 20
    assert len(f) == 80 and x.min() == 5 and x.max() == 14 and y.min() == 3 and y.max() == 10


# -- malformed input -------------------------------------------------------------------

GOOD = win_to_clip(CCW, 8)
TRI = np.array([[0, 1, 2]])


@pytest.mark.parametrize("kwargs, word", [
    (dict(clip=np.array([[0.0, 0, 0, np.nan]] * 3)), "clip"),
    (dict(clip=np.array([[0.0, 0, 0, np.inf]] * 3)), "clip"),
    (dict(clip=np.zeros((3, 3))), "clip"),
    (dict(triangles=np.array([[0, 1, 3]])), "triangles"),
    (dict(triangles=np.array([[0, -1, 2]])), "triangles"),
    (dict(triangles=np.array([0, 1, 2])), "triangles"),
    (dict(triangles=np.array([[0.0, 1.0, 2.0]])), "triangles"),
    (dict(cull="sideways"), "cull"),
    (dict(front_face="up"), "front_face"),
    (dict(depth_func="lessish"), "depth_func"),
    (dict(viewport=(0, 0, 0, 8)), "viewport"),
    (dict(viewport=(0, 0, 8)), "viewport"),
    (dict(depth_range=(0.0, 2.0)), "depth_range"),
])
def test_malformed_input(kwargs, word):
    args = dict(clip=GOOD, triangles=TRI)
    args.update(kwargs)
    with pytest.raises(ValueError, match=word):
        rasterize(RasterTarget(8, 8), **args)


@pytest.mark.parametrize("w, h", [(0, 8), (8, -1), (2.5, 8)])
def test_bad_target_size(w, h):
    with pytest.raises(ValueError, match="width|height"):
        RasterTarget(w, h)


def test_threads_give_identical_results(monkeypatch):
    # enough triangles for several thread shares, some crossing the near plane
    rng = np.random.default_rng(11)
    n = 40000
    c = np.stack([rng.uniform(-3, 3, n), rng.uniform(-3, 3, n), rng.uniform(-8, 0.5, n)], 1)
    eye = (c[:, None] + rng.normal(0, 0.3, (n, 3, 3))).reshape(-1, 3)
    clip = np.c_[eye, np.ones(len(eye))] @ perspective().T
    tris = np.arange(3 * n).reshape(n, 3)
    out = []
    for threads in ("1", "2", "3"):
        monkeypatch.setenv("PHONG_THREADS", threads)
        t = RasterTarget(96, 80)
        f = rasterize(t, clip, tris)
        out.append((f, t.depth.copy()))
    for f, d in out[1:]:
        np.testing.assert_array_equal(np.sort(f.pixel), np.sort(out[0][0].pixel))
        o0 = np.argsort(out[0][0].pixel)
        o1 = np.argsort(f.pixel)
        np.testing.assert_array_equal(f.tri[o1], out[0][0].tri[o0])
        np.testing.assert_array_equal(f.bary[o1], out[0][0].bary[o0])
        np.testing.assert_array_equal(d, out[0][1])
    assert len(out[0][0]) > 1000


@pytest.mark.parametrize("w, h", [(0, 8), (8, -1), (16385, 8), (8, 20000), (2.5, 8), (True, 8)])
def test_raster_target_size_is_checked(w, h):
    # triangle bounds are kept as int16: sides up to 16384 pixels
    with pytest.raises(ValueError, match=r"\[1, 16384\]"):
        RasterTarget(w, h)


def test_visibility_then_fragments_equals_rasterize():
    from phong.pipeline.raster import visibility

    rng = np.random.default_rng(7)
    clip = np.c_[rng.uniform(-1.2, 1.2, (60, 2)), rng.uniform(-0.9, 0.9, 60), np.ones(60)]
    tris = rng.integers(0, 60, (40, 3))
    a = rasterize(RasterTarget(50, 40), clip, tris)
    v = visibility(RasterTarget(50, 40), clip, tris)
    b = v.fragments()
    assert v.count == len(a) == len(b) > 0
    for x, y in zip((a.pixel, a.tri, a.bary, a.depth), (b.pixel, b.tri, b.bary, b.depth), strict=True):
        np.testing.assert_array_equal(x, y)


@pytest.mark.parametrize("write", [True, False])
@pytest.mark.parametrize("viewport", [None, (7, 5, 70, 50)])
@pytest.mark.parametrize("value", [1.0, 0.6, -3.0])
def test_visibility_clear_depth_equals_clearing_first(write, viewport, value):
    """clear_depth= (done inside the visibility pass when the viewport is the whole target)
    gives the depth and winners of target.clear_depth() then visibility(), tiles without
    triangles included; the buffer held something else before."""
    from phong.pipeline.raster import visibility

    rng = np.random.default_rng(5)
    n = 30  # small triangles in the left part: many tiles get none
    c = np.c_[rng.uniform(-1, 0, (n, 2)), rng.uniform(-0.9, 0.9, n)]
    clip = np.c_[(c[:, None] + rng.normal(0, 0.15, (n, 3, 3))).reshape(-1, 3), np.ones(3 * n)]
    tris = np.arange(3 * n).reshape(n, 3)
    out = []
    for fused in (False, True):
        t = RasterTarget(100, 70)
        t.depth[...] = np.linspace(0, 0.5, t.depth.size, dtype=np.float32).reshape(t.depth.shape)
        if fused:
            v = visibility(t, clip, tris, viewport, depth_write=write, clear_depth=value)
        else:
            t.clear_depth(value)
            v = visibility(t, clip, tris, viewport, depth_write=write)
        out.append((t.depth.copy(), v.fragments()))
    (d0, f0), (d1, f1) = out
    np.testing.assert_array_equal(d1, d0)
    assert (len(f0) > 0) == (value > 0)  # a clear depth of 0 (clamped) hides everything
    assert (d0 != np.float32(min(max(value, 0), 1))).any() == (write and len(f0) > 0)
    for x, y in zip((f0.pixel, f0.tri, f0.bary, f0.depth), (f1.pixel, f1.tri, f1.bary, f1.depth),
                    strict=True):
        np.testing.assert_array_equal(x, y)
    with pytest.raises(ValueError, match="finite"):
        visibility(RasterTarget(8, 8), clip, tris, clear_depth=float("nan"))
