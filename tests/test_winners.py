"""pipeline.resolve.winners writes, bit for bit, what the Fragments path writes
(Visibility.fragments, then renderer.resolve_colors), and leaves the pixels nobody won."""

from __future__ import annotations

import numpy as np
import pytest

from phong.pipeline.raster import RasterTarget
from phong.pipeline.raster import core as raster_core
from phong.pipeline.renderer import resolve_colors, vertex_color_table
from phong.pipeline.resolve import winners


def _scene(seed: int, n: int = 120):
    """n random triangles in clip space: some behind the eye or across the near plane
    (clipped), some off screen, colours outside [0, 1], a few NaN and −0 channels."""
    rng = np.random.default_rng(seed)
    V = 3 * n
    w = rng.uniform(0.3, 3.0, V)
    clip = np.empty((V, 4))
    clip[:, :2] = rng.uniform(-1.6, 1.6, (V, 2)) * w[:, None]
    clip[:, 2] = rng.uniform(-1.4, 1.2, V) * w
    clip[:, 3] = w
    tris = rng.permutation(V).reshape(n, 3).astype(np.int64)
    cols = [rng.uniform(-0.3, 1.3, (V, 4)) for _ in range(4)]
    for c in cols:
        c[rng.random(c.shape) < 0.02] = np.nan
        c[rng.random(c.shape) < 0.02] = -0.0
    return clip, tris, cols


def _both(W, H, clip, tris, cols, secondary, two_side, flat, viewport, **raster):
    primary, sec, bp, bs = cols
    sec = sec if secondary else None
    bp = bp if two_side else None
    bs = bs if (two_side and secondary) else None
    flat_vertex = tris[:, 2].copy() if flat else None
    attr = vertex_color_table(primary, sec, bp, bs)
    bg = np.random.default_rng(7).uniform(0, 1, (H * W, 4)).astype(np.float32)
    out = []
    for new in (False, True):
        target = RasterTarget(W, H)
        color = bg.copy()
        vis = raster_core.visibility(target, clip, tris, viewport, **raster)
        if new:
            winners.write_colors(color, vis, tris, attr, primary.shape[0], bp is not None,
                                 flat_vertex)
        else:
            resolve_colors(color, vis.fragments(target), tris, primary, sec, bp, bs, flat_vertex)
        out.append((color, target.depth.copy(), vis.count, vis.tris.shape[0] - vis.T))
    return out, bg


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("secondary", [False, True])
@pytest.mark.parametrize("two_side", [False, True])
@pytest.mark.parametrize("flat", [False, True])
def test_winners_equal_the_fragments_path(seed, secondary, two_side, flat):
    W, H = 77, 45   # partial tiles
    clip, tris, cols = _scene(seed)
    viewport = (3, 2, 70, 40) if seed % 2 else (0, 0, W, H)
    (a, b), bg = _both(W, H, clip, tris, cols, secondary, two_side, flat, viewport,
                       cull="none")
    assert a[2] == b[2] > 50
    assert b[3] > 0   # sub-triangles of the clipper among them
    # the same bits, −0 and NaN payloads included, and the depth buffers alike
    assert a[0].tobytes() == b[0].tobytes()
    assert a[1].tobytes() == b[1].tobytes()
    assert (b[0] != bg).any(axis=1).sum() > 0   # it drew


def test_unwon_pixels_keep_their_colour():
    """One small triangle: every pixel but the ones it wins keeps its bits."""
    clip = np.array([[-0.5, -0.5, 0.0, 1.0], [0.5, -0.5, 0.0, 1.0], [0.0, 0.5, 0.0, 1.0]])
    tris = np.array([[0, 1, 2]], np.int64)
    W = H = 40
    target = RasterTarget(W, H)
    color = np.full((H * W, 4), -0.0, np.float32)
    color[::3] = np.nan
    before = color.copy()
    vis = raster_core.visibility(target, clip, tris)
    attr = np.tile(np.float32([0.25, 0.5, 2.0, -1.0]), (3, 1))
    winners.write_colors(color, vis, tris, attr, 3, False)
    won = np.zeros(H * W, bool)
    f = vis.fragments(target)
    won[f.pixel] = True
    assert won.sum() == vis.count > 0
    assert color[~won].tobytes() == before[~won].tobytes()
    np.testing.assert_array_equal(color[won], np.tile(np.float32([0.25, 0.5, 1.0, 0.0]),
                                                      (won.sum(), 1)))
