"""The winners' colours straight from a visibility buffer into a float framebuffer (Numba).

An opaque GL draw (phong.gl.Context.flush, smooth or flat colours) writes the pixels a
triangle won and leaves every other pixel as it was (GL 2.1 §4.1). The values are the
Fragments path's bit for bit — ``Visibility.fragments`` (weights), then
``resolve.fragments.interpolate`` or ``gather``, the secondary colour added (§3.9) and
``scatter``'s clamp — with the same helpers in the same order: the weights of
``raster._kernels._entry_setup`` and ``pixel.pixel_weights`` rounded to float32, the
float32 ``lerp3``, a float32 sum, ``clamp01``. Only the (P,) fragment arrays between
them are gone.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from phong.pipeline.pixel import clamp01, lerp3, pixel_weights
from phong.pipeline.raster._kernels import (
    GRAB,
    _entry_edges,
    _entry_setup,
    _tile_rect,
    entry_map,
    entry_row,
)
from phong.pipeline.raster.core import TILE, Visibility
from phong.pipeline.raster.tables import ENTRY_COLS, KIND, KIND_CLIPPED, KIND_IDENTITY, TRI
from phong.runtime import warmup
from phong.runtime.jit import empty, fetch_add, kernel, smin
from phong.runtime.threads import n_threads, ro, run_shared

__all__ = ["write_colors"]

LANES = 8  # a run's loop runs to a multiple of this: one AVX-512 vector of float64


@kernel(cache=True, nogil=True, error_model="numpy", no_cfunc_wrapper=True)
def winner_tiles(T, V, stris, verts, sweight, sorig, tile_start, items, region, ts, ntx, stride,
                 vis, max_entries, tiles, tris, flat, front_facing, two_side, nv, attr, out,
                 grab):
    """out[pixel] = the clamped colour of the pixel's winner, for every won pixel of the
    listed tiles (threads share them through ``grab``, GRAB at a time). ``tris`` (T, 3):
    the input triangles' colour rows; ``flat`` (T,): each triangle's provoking vertex
    (empty: interpolated); ``two_side``: back faces read rows + ``nv``; ``attr`` (R, 4 or
    8) float32 colours (primary | secondary)."""
    tab = empty((max_entries + 1, ENTRY_COLS), np.float64)
    done = np.zeros(max_entries + 1, np.bool_)
    split = attr.shape[1] == 8
    is_flat = flat.shape[0] > 0
    sc = 4 if split else 0
    rb = empty((4, ts + LANES), np.float32)  # a run's colours, channel by channel
    nq = tiles.shape[0]
    q0 = fetch_add(grab, GRAB)
    while q0 < nq:
        for q in range(q0, smin(q0 + GRAB, nq)):
            k = tiles[q]
            x0, x1, y0, y1 = _tile_rect(k, region, ts, ntx)
            e_start = tile_start[k]
            ne = tile_start[k + 1] - e_start
            for le in range(ne):
                done[le] = False
            vbase = k * ts * ts
            for j in range(y0, y1):
                base = vbase + (j - y0) * ts - x0
                fj = np.float64(j)
                i = x0
                while i < x1:
                    e = vis[base + i]
                    if e < 0:
                        i += 1
                        continue
                    i_end = i + 1  # a run of pixels won by the same entry
                    while i_end < x1 and vis[base + i_end] == e:
                        i_end += 1
                    le = e - e_start
                    if not done[le]:  # (an unclipped triangle's map only permutes: its
                        # edges alone, without the depth plane no colour needs)
                        st = items[e]
                        if st < T:
                            _entry_edges(st, stris, verts, tab, le)
                        else:
                            _entry_setup(st, T, V, stris, verts, sweight, sorig, tab, le)
                        done[le] = True
                    t = np.int64(tab[le, TRI])
                    off = nv if (two_side and not front_facing[t]) else 0
                    row = np.uint64(j * stride)
                    if is_flat:
                        r = flat[t] + off
                        v0, v1, v2, v3 = _rgba(attr, r, 0)
                        if split:
                            s0, s1, s2, s3 = _rgba(attr, r, 4)
                            v0, v1, v2, v3 = v0 + s0, v1 + s1, v2 + s2, v3 + s3
                        v0, v1, v2, v3 = clamp01(v0), clamp01(v1), clamp01(v2), clamp01(v3)
                        for u in range(np.uint64(i), np.uint64(i_end)):
                            q = row + u
                            out[q, 0], out[q, 1], out[q, 2], out[q, 3] = v0, v1, v2, v3
                        i = i_end
                        continue
                    e1r, e2r, a1, a2, fa, w0, w1, w2 = entry_row(tab, le, fj)
                    kind = tab[le, KIND]
                    if kind == KIND_CLIPPED:
                        m00, m01, m02, m10, m11, m12, m20, m21, m22 = entry_map(tab, le)
                    else:  # the map _entry_setup writes for an unclipped triangle
                        sw = kind != KIND_IDENTITY
                        m00, m01, m02 = 1.0, 0.0, 0.0
                        m10, m11, m12 = 0.0, 0.0 if sw else 1.0, 1.0 if sw else 0.0
                        m20, m21, m22 = 0.0, 1.0 if sw else 0.0, 0.0 if sw else 1.0
                    i0, i1, i2 = tris[t, 0] + off, tris[t, 1] + off, tris[t, 2] + off
                    # the run to a multiple of LANES in rb (the lanes past its end are
                    # never copied out): a loop LLVM vectorises without a remainder
                    lo = np.uint64(i - x0)
                    n = np.uint64(i_end - i)
                    hi = lo + (n + np.uint64(LANES - 1)) // np.uint64(LANES) * np.uint64(LANES)
                    fx0 = np.float64(x0)
                    pr0, pg0, pb0, pa0 = _rgba(attr, i0, 0)
                    pr1, pg1, pb1, pa1 = _rgba(attr, i1, 0)
                    pr2, pg2, pb2, pa2 = _rgba(attr, i2, 0)
                    sr0, sg0, sb0, sa0 = _rgba(attr, i0, sc)
                    sr1, sg1, sb1, sa1 = _rgba(attr, i1, sc)
                    sr2, sg2, sb2, sa2 = _rgba(attr, i2, sc)
                    for u in range(lo, hi):
                        fi = fx0 + np.float64(u)
                        b0, b1, b2 = pixel_weights(e1r + fi * a1, e2r + fi * a2, fa, w0, w1, w2,
                                                   m00, m01, m02, m10, m11, m12, m20, m21, m22)
                        rb[0, u] = _channel(b0, b1, b2, pr0, pr1, pr2, sr0, sr1, sr2, split)
                        rb[1, u] = _channel(b0, b1, b2, pg0, pg1, pg2, sg0, sg1, sg2, split)
                        rb[2, u] = _channel(b0, b1, b2, pb0, pb1, pb2, sb0, sb1, sb2, split)
                        rb[3, u] = _channel(b0, b1, b2, pa0, pa1, pa2, sa0, sa1, sa2, split)
                    for u in range(lo, lo + n):
                        q = row + np.uint64(x0) + u
                        out[q, 0], out[q, 1], out[q, 2], out[q, 3] = (rb[0, u], rb[1, u],
                                                                      rb[2, u], rb[3, u])
                    i = i_end
        q0 = fetch_add(grab, GRAB)


@njit(cache=True, inline="always")
def _channel(b0, b1, b2, p0, p1, p2, s0, s1, s2, split):
    """One clamped channel: primary interpolated (+ secondary, interpolated apart, added in
    float32: GL 2.1 §3.9), as interpolate_rows, the sum and scatter_rows form it."""
    v = lerp3(b0, b1, b2, p0, p1, p2)
    if split:
        v = v + lerp3(b0, b1, b2, s0, s1, s2)
    return clamp01(v)


@njit(cache=True, inline="always")
def _rgba(a, row, col):
    """a[row, col:col+4] as a tuple: a run's constants, loaded once."""
    return a[row, col], a[row, col + 1], a[row, col + 2], a[row, col + 3]


_NO_FLAT = ro(np.empty(0, np.int64))


def write_colors(color: np.ndarray, vis: Visibility, triangles: np.ndarray, attr: np.ndarray,
                 nv: int, two_side: bool, flat_vertex: np.ndarray | None = None) -> None:
    """Write the winners of ``vis`` into ``color`` (H·W, 4) float32: per-vertex colours
    ``attr`` (R, 4 | 8) interpolated over ``triangles`` (T, 3) (or, with ``flat_vertex``
    (T,), the provoking vertex's), back faces reading rows + ``nv`` when ``two_side``."""
    tiles = np.flatnonzero(vis.tile_count)
    if tiles.shape[0] == 0:
        return
    attr = ro(np.ascontiguousarray(attr, dtype=np.float32))
    tris = ro(np.ascontiguousarray(triangles, dtype=np.int64))
    flat = _NO_FLAT if flat_vertex is None else ro(np.ascontiguousarray(flat_vertex, np.int64))
    used = n_threads() if tiles.shape[0] >= 4 else 1
    run_shared(winner_tiles, (vis.T, vis.V, vis.tris, vis.verts, vis.sweight, vis.sorig,
                              vis.tile_start, vis.items, vis.region, TILE, vis.ntx, vis.width,
                              vis.vis, vis.max_entries, tiles, tris, flat,
                              vis.front_facing, bool(two_side), int(nv), attr, color,
                              np.zeros(1, np.int64)), used)


def _winner_tiles_example():
    """winner_tiles' arguments as write_colors passes them (the triangles, the provoking
    vertices and the colour table read-only, the visibility buffer's arrays writeable)."""
    i64, i32, f32 = np.int64, np.int32, np.float32

    def e(*shape, dtype=np.float64):
        return warmup.empty(*shape, dtype=dtype, readonly=False)

    return (0, 0, warmup.empty(0, 3, dtype=i64), e(0, 6), e(0, 3), e(0, dtype=i64),
            e(1, dtype=i64), e(0, dtype=i32), e(4, dtype=i64), TILE, 1, 1, e(0, dtype=i32), 0,
            e(0, dtype=i64), warmup.empty(0, 3, dtype=i64), _NO_FLAT, e(0, dtype=np.bool_),
            False, 0, warmup.empty(0, 4, dtype=f32), e(0, 4, dtype=f32), e(1, dtype=i64))


warmup.example(winner_tiles, _winner_tiles_example)
