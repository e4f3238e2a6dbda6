"""The fragment stage's ordered path (depth test, depth mask, colour mask in submission
order): hand-computed cases, and bit-for-bit agreement with the visibility-buffer path
wherever both apply."""

import zlib

import numpy as np
import pytest

from phong.pipeline.fragment import ORDERED, VISIBILITY, FragmentState, choose_path, draw_ordered
from phong.pipeline.raster import DEPTH_FUNCS, RasterTarget, rasterize
from phong.pipeline.raster.core import binned
from phong.pipeline.renderer import resolve_colors

CLEAR = np.array([0.1, 0.2, 0.3, 0.4], np.float32)


def _attr(primary, secondary=None, back_primary=None, back_secondary=None):
    """resolve_colors' per-vertex colours as one array (front rows, then back rows)."""
    cols = primary if secondary is None else np.concatenate([primary, secondary], axis=1)
    if back_primary is None:
        return cols
    back = back_primary if secondary is None else np.concatenate(
        [back_primary, back_secondary if back_secondary is not None else secondary], axis=1)
    return np.concatenate([cols, back])


def _raster(state):
    return dict(depth_test=state.depth_test, depth_func=state.depth_func,
                depth_write=state.depth_mask and state.depth_test)


def visibility_path(W, H, clip, tris, state, colours, flat_vertex=None, cull="none"):
    """One winner per pixel, coloured by resolve_colors, masked channels restored."""
    target = RasterTarget(W, H)
    target.clear_depth(0.75)
    color = np.tile(CLEAR, (W * H, 1))
    frags = rasterize(target, clip, tris, cull=cull, **_raster(state))
    keep = ~np.array(state.color_mask)
    saved = color[frags.pixel][:, keep]
    resolve_colors(color, frags, tris, *colours, flat_vertex=flat_vertex)
    px = color[frags.pixel]
    px[:, keep] = saved
    color[frags.pixel] = px
    return color, target.depth.copy()


def ordered_path(W, H, clip, tris, state, colours, flat_vertex=None, cull="none"):
    target = RasterTarget(W, H)
    target.clear_depth(0.75)
    color = np.tile(CLEAR, (W * H, 1))
    b = binned(target, clip, tris, cull=cull, **_raster(state))
    draw_ordered(b, target.depth, color, tris, _attr(*colours), state,
                 two_sided=len(colours) > 2 and colours[2] is not None, flat_vertex=flat_vertex)
    return color, target.depth.copy()


def _quad(z, color):
    """A square over pixels 2..5 × 2..5 of an 8×8 target at window depth (z + 1) / 2."""
    clip = np.array([[-0.5, -0.5, z, 1], [0.5, -0.5, z, 1], [0.5, 0.5, z, 1], [-0.5, 0.5, z, 1]])
    return clip, np.array([[0, 1, 2], [0, 2, 3]]), np.tile(np.asarray(color, np.float32), (4, 1))


def _two_quads(z_first, z_second):
    c1, t1, p1 = _quad(z_first, (1.0, 0.0, 0.0, 1.0))
    c2, t2, p2 = _quad(z_second, (0.0, 1.0, 0.0, 0.5))
    return np.concatenate([c1, c2]), np.concatenate([t1, t2 + 4]), np.concatenate([p1, p2])


def test_depth_mask_off_the_last_passing_fragment_wins_and_depth_stays():
    # both in front of the cleared 0.75: the later (farther) one wins, depth is not written
    clip, tris, prim = _two_quads(-0.5, 0.0)
    state = FragmentState(depth_func="less", depth_mask=False)
    color, depth = ordered_path(8, 8, clip, tris, state, (prim,))
    inside = np.zeros((8, 8), bool)
    inside[2:6, 2:6] = True
    img = color.reshape(8, 8, 4)
    np.testing.assert_array_equal(img[inside], np.tile([0.0, 1.0, 0.0, 0.5], (16, 1)))
    np.testing.assert_array_equal(img[~inside], np.tile(CLEAR, (48, 1)))
    assert np.all(depth == np.float32(0.75))


def test_depth_mask_on_the_nearer_fragment_wins_and_is_written():
    clip, tris, prim = _two_quads(-0.5, 0.0)  # window z 0.25, then 0.5
    color, depth = ordered_path(8, 8, clip, tris, FragmentState(), (prim,))
    np.testing.assert_array_equal(color.reshape(8, 8, 4)[3, 3], [1.0, 0.0, 0.0, 1.0])
    assert depth[3, 3] == np.float32(0.25) and depth[0, 0] == np.float32(0.75)


def test_colour_mask_writes_only_the_kept_channels():
    clip, tris, prim = _two_quads(-0.5, 0.0)
    state = FragmentState(depth_func="always", depth_mask=False,
                          color_mask=(True, False, False, True))
    assert choose_path(state) == ORDERED
    color, _ = ordered_path(8, 8, clip, tris, state, (prim,))
    # red and alpha of the last fragment (the green quad: 0, -, -, 0.5), green and blue kept
    np.testing.assert_array_equal(color.reshape(8, 8, 4)[4, 4], [0.0, CLEAR[1], CLEAR[2], 0.5])


def test_depth_func_never_writes_nothing():
    clip, tris, prim = _two_quads(-0.5, 0.0)
    color, depth = ordered_path(8, 8, clip, tris, FragmentState(depth_func="never"), (prim,))
    assert np.all(color == CLEAR) and np.all(depth == np.float32(0.75))


def test_choose_path():
    assert choose_path(FragmentState()) == VISIBILITY
    assert choose_path(FragmentState(depth_mask=False, depth_func="always")) == VISIBILITY
    assert choose_path(FragmentState(color_mask=(True, True, True, False))) == ORDERED


def _soup(rng, n, clipped):
    """n random triangles; with ``clipped`` some cross the near plane (w small, z < -w)."""
    V = 3 * n
    xy = rng.uniform(-1.3, 1.3, (V, 2))
    z = rng.uniform(-0.9, 0.9, V)
    w = np.ones(V)
    if clipped:
        k = rng.random(V) < 0.15
        w[k] = rng.uniform(0.2, 0.6, k.sum())
        z[k] = rng.uniform(-1.5, -0.7, k.sum())
    clip = np.column_stack([xy * w[:, None], z * w, w])
    tris = rng.permutation(V).reshape(n, 3)
    return clip, tris


@pytest.mark.parametrize("func", list(DEPTH_FUNCS))
@pytest.mark.parametrize("mask", [True, False])
def test_ordered_path_equals_the_visibility_path(func, mask):
    rng = np.random.default_rng(zlib.crc32(f"{func}-{mask}".encode()))
    for trial in range(6):
        W, H = (70, 45) if trial % 2 else (33, 64)
        clip, tris = _soup(rng, 40, clipped=trial >= 2)
        V = clip.shape[0]
        prim = rng.random((V, 4)).astype(np.float32)
        sec = rng.random((V, 4)).astype(np.float32) * 0.5 if trial % 3 == 1 else None
        back = rng.random((V, 4)).astype(np.float32) if trial % 2 else None
        flat = rng.integers(0, 3, tris.shape[0]) + 3 * np.arange(tris.shape[0]) \
            if trial == 3 else None
        if flat is not None:  # a vertex of each triangle
            flat = tris[np.arange(tris.shape[0]), rng.integers(0, 3, tris.shape[0])]
        cmask = tuple(bool(x) for x in rng.integers(0, 2, 4)) if trial % 2 else (True,) * 4
        state = FragmentState(depth_test=trial != 4, depth_func=func, depth_mask=mask,
                              color_mask=cmask)
        colours = (prim, sec, back, None)
        cull = "back" if trial == 5 else "none"
        want_c, want_d = visibility_path(W, H, clip, tris, state, colours, flat, cull)
        got_c, got_d = ordered_path(W, H, clip, tris, state, colours, flat, cull)
        np.testing.assert_array_equal(got_d, want_d)
        np.testing.assert_array_equal(got_c, want_c)
        if func not in ("never", "equal") and any(cmask):  # (depth 0.75 exactly: none)
            assert (got_c != CLEAR).any()
