"""The image stage: from the visibility buffer straight to pixels, tile by tile (Numba).

For every 32×32 tile, each pixel's winning bin entry names its triangle; the pixel's
perspective-correct weights (``phong._resolve.pixel_weights``), then its colour, are
computed and written into the RGBA8 image and/or the float image in one pass,
background included, without per-fragment arrays. Where the colour comes from:

- ``INTERPOLATE`` (Gouraud): per-vertex colours, clamped at the vertices, interpolated
  (GL 2.1 §3.5.1); with 8 columns (primary | secondary, separate specular) the two are
  interpolated apart and summed per pixel (§3.9). Two-sided lighting: back-facing
  triangles read the back copy of the vertex colours (rows V..2V−1).
- ``PER_TRIANGLE`` (flat): one colour per triangle.
- ``LIGHT`` (Phong): eye position and normal interpolated, n renormalized, lit per pixel
  by :func:`phong.lighting.shade_lanes` (four tile rows at a time), the function every
  lighting path calls, in float32 lanes (``phong.lighting.PIXEL_PRECISION``).

Every value is the one the Fragments path (``phong._resolve`` rows and
:func:`phong.lighting.shade`) gives, bit for bit: both use the same functions.

An RGBA8 image of flat or Gouraud colours (the common case) is drawn by its own kernel,
``packed_tiles``, in packed 32-bit pixels, each run's loop run to a multiple of ``LANES``
pixels so that LLVM vectorises it however short the run; tiles with a clipped winner and
the float image go run by run (``image_tiles``), through per-run arrays of weights and
colours. Phong has its own kernel, ``lit_tiles``: four tile rows' P and n into the lanes of
one lighting batch, lit in one call, then clamped and packed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit
from numba.cpython.unsafe.numbers import trailing_zeros

from phong.pipeline.light.lanes import (
    _A_ALPHA,
    _A_AMB,
    _A_DIF,
    _A_EMI,
    _A_SPE,
    _LANE_ROWS,
    _MAT,
    _MAT_COLS,
    _N,
    _P,
    LANE_MAX,
    PIXEL_PRECISION,
    at,
    color_channel,
    model,
    orient_lanes,
    plain,
    shade_lanes,
)
from phong.pipeline.light.lanes import _LIGHT_COLS as LIGHT_COLS
from phong.pipeline.light.lanes import _MAT_COLS as MAT_COLS
from phong.pipeline.pixel import (
    clamp01,
    lerp3,
    pixel_weights,
    swapped_weights,
    to_u8,
    unit3,
    unit_to_u8,
)
from phong.pipeline.raster._kernels import (
    GRAB,
    _entry_edges,
    _entry_setup,
    _tile_rect,
    _zplane,
    entry_map,
    entry_row,
    raster_tiles,
)
from phong.pipeline.raster.core import TILE, Visibility
from phong.pipeline.raster.tables import (
    ENTRY_COLS,
    KIND,
    KIND_CLIPPED,
    KIND_IDENTITY,
    TRI,
)
from phong.runtime import warmup
from phong.runtime.jit import empty, fetch_add, helper, kernel, like, smax, smin
from phong.runtime.threads import interleave, n_threads, ro, run_parts, run_shared, shares

__all__ = ["INTERPOLATE", "PER_TRIANGLE", "LIGHT", "ImageInputs", "draw", "visible", "drawn"]

INTERPOLATE, PER_TRIANGLE, LIGHT = 0, 1, 2


@kernel(cache=True, nogil=True, error_model="numpy", no_cfunc_wrapper=True)
def mark_visible(T, tile_start, items, sorig, vis, ts, tiles, tile_count, tris, seen, used):
    """seen[t] = True for every input triangle that won a pixel in the listed tiles, and
    used[v] = True for its vertices (when ``used`` is not empty). Threads may mark the
    same flag: they only ever write True."""
    mark_used = used.shape[0] > 0
    for q in range(tiles.shape[0]):
        k = tiles[q]
        if tile_count[k] == 0:
            continue
        vbase = k * ts * ts
        last = -1
        for p in range(ts * ts):
            e = vis[vbase + p]
            if e < 0 or e == last:
                continue
            last = e
            s = items[e]
            t = s if s < T else sorig[s - T]
            if not seen[t]:
                seen[t] = True
                if mark_used:
                    used[tris[t, 0]] = True
                    used[tris[t, 1]] = True
                    used[tris[t, 2]] = True


@kernel(cache=True, nogil=True, no_cfunc_wrapper=True)
def mark_drawn(status, tris, used, start, stop):
    """used[v] = True for the vertices of triangles start..stop-1 that setup did not cull
    (threads may mark the same flag: they only ever write True)."""
    for t in range(start, stop):
        if status[t] != 0:
            used[tris[t, 0]] = True
            used[tris[t, 1]] = True
            used[tris[t, 2]] = True


warmup.example(mark_drawn, lambda: (
    warmup.empty(0, dtype=np.int8), warmup.empty(0, 3, dtype=np.int64),
    warmup.empty(0, dtype=np.bool_, readonly=False), 0, 0))


@helper
def _lerp_color(b0, b1, b2, p0, p1, p2, s0, s1, s2, split):
    """Interpolated primary (+ secondary, interpolated apart: GL 2.1 §3.9), clamped."""
    v = lerp3(b0, b1, b2, p0, p1, p2)
    if split:
        v = v + lerp3(b0, b1, b2, s0, s1, s2)
    return np.float32(clamp01(v))


@njit(cache=True, inline="always")
def _colors_given(sh, n_run, wb, rowf, t, back, i0, i1, i2):
    """A run's colours from vertex colours (INTERPOLATE) or a triangle colour (PER_TRIANGLE)."""
    mode, attr = sh[0], sh[1]
    if mode == PER_TRIANGLE:
        r, g, b, a = attr[t, 0], attr[t, 1], attr[t, 2], attr[t, 3]
        for u in range(n_run):
            rowf[u, 0], rowf[u, 1], rowf[u, 2], rowf[u, 3] = r, g, b, a
        return
    split = attr.shape[1] == 8
    sc = 4 if split else 0
    p0 = _rgba(attr, i0, 0)
    p1 = _rgba(attr, i1, 0)
    p2 = _rgba(attr, i2, 0)
    q0 = _rgba(attr, i0, sc)
    q1 = _rgba(attr, i1, sc)
    q2 = _rgba(attr, i2, sc)
    for u in range(n_run):
        b0, b1, b2 = wb[0, u], wb[1, u], wb[2, u]
        for c in range(4):
            rowf[u, c] = _lerp_color(b0, b1, b2, p0[c], p1[c], p2[c], q0[c], q1[c], q2[c], split)


LANES = 8  # packed_tiles' run loops run to a multiple of this: one AVX-512 vector of float64
KEEP_ENTRIES = 64  # packed_tiles keeps entries' colour constants in tiles with this many or fewer
# lit_tiles' run loops store float32 lanes (PIXEL_PRECISION), which LLVM vectorises 8 wide:
# a run to a multiple of 4 would never reach the vector body (PERFORMANCE.md, lit_tiles)
LIT_LANES = 8
# lit_tiles batches tile rows (as many as fit) and a run's overrun in one lane buffer
assert TILE + LIT_LANES <= LANE_MAX, "phong.lighting.LANE_MAX is too small for a tile row"


@helper
def _lerp_d(b1, b2, x0, d1, d2):
    """lerp3(b0, b1, b2, x0, x1, x2) given d1 = x1 − x0 and d2 = x2 − x0 (float32, computed
    once per entry): x0 + b1·d1 + b2·d2, the same operations in the same order."""
    return x0 + b1 * d1 + b2 * d2


@helper
def _u8_bits(v):
    """unit_to_u8(v) for v in [0, 1] (and within rounding of it) as the low byte of a uint32:
    to uint8 and back would cost a vector loop three instructions a channel."""
    return np.uint32(np.int32(np.rint(np.float32(v) * np.float32(255.0)))) & np.uint32(0xFF)


@helper
def _pack_unit(r, g, b, a):
    """_pack of four channels in [0, 1], each as unit_to_u8 rounds it."""
    return (_u8_bits(r) | (_u8_bits(g) << np.uint32(8)) | (_u8_bits(b) << np.uint32(16))
            | (_u8_bits(a) << np.uint32(24)))


@helper
def _pack(r, g, b, a):
    """Four 8-bit channels as one little-endian uint32 pixel of an (H, W, 4) uint8 image."""
    return np.uint32(np.uint64(r) | (np.uint64(g) << np.uint64(8)) | (np.uint64(b) << np.uint64(16))
                     | (np.uint64(a) << np.uint64(24)))


@njit(cache=True, inline="always")
def _run_starts(vis, rb, nx):
    """Bit u set where a run of one winner starts in the tile row vis[rb : rb + nx] (u >= 1),
    and bit nx (<= TILE < 64) past the last: one vectorised pass over the row, after
    which runs are found by counting zeros (see _run_end), not by a scan loop whose exit
    mispredicts once a run."""
    starts = np.uint64(1) << nx
    for u in range(np.uint64(1), nx):
        starts |= np.uint64(vis[rb + u] != vis[rb + u - np.uint64(1)]) << u
    return starts


@helper
def _run_end(starts, lo):
    """The end (exclusive) of the run that starts at row pixel lo (see _run_starts)."""
    return lo + np.uint64(1) + np.uint64(trailing_zeros(starts >> (lo + np.uint64(1))))


@helper
def _fill_rows(out32, x0, x1, y0, y1, H, px):
    """Pixels [x0, x1) × [y0, y1) (GL rows) of the packed image ← px."""
    for j in range(y0, y1):
        row8 = np.uint64(H - 1 - j)
        for u in range(np.uint64(x0), np.uint64(x1)):
            out32[row8, u] = px


@helper
def _fill_rows_f(out_color, x0, x1, y0, y1, W, c0, c1, c2, c3):
    """Pixels [x0, x1) × [y0, y1) of the float image (GL order) ← (c0, c1, c2, c3)."""
    for j in range(y0, y1):
        for i in range(j * W + x0, j * W + x1):
            out_color[i, 0], out_color[i, 1], out_color[i, 2], out_color[i, 3] = c0, c1, c2, c3


@njit(cache=True, inline="always")
def _rgba(a, row, col):
    """a[row, col:col+4] as a tuple: the run's constants, loaded once."""
    return a[row, col], a[row, col + 1], a[row, col + 2], a[row, col + 3]


@njit(cache=True, inline="always")
def _tile_begin(k, tile_start, region, ts, ntx, done):
    """What every tile kernel starts a tile with: its pixel rectangle, first bin entry and
    entry count (0: vis was not written for this tile), where its visibility rows start,
    its width; its entries marked not yet set up (done)."""
    x0, x1, y0, y1 = _tile_rect(k, region, ts, ntx)
    e_start = tile_start[k]
    ne = tile_start[k + 1] - e_start
    for le in range(ne):
        done[le] = False
    return x0, x1, y0, y1, e_start, ne, k * ts * ts, np.uint64(x1 - x0)


@njit(cache=True, inline="always")
def _tiles(colors, sh, weights, two_side_offset, T, V, stris, verts, sweight, sorig,
           tile_start, items, region, ts, ntx, W, H, vis, max_entries, tiles, tris, front_facing,
           bg, out_color, out32):
    """Every pixel of the listed tiles: its winner's colour, or ``bg`` where nothing was
    drawn, into out_color (H·W, 4) float32 (GL order, row 0 = bottom) and/or out32 (H, W)
    uint32, RGBA8 packed (row 0 = top); an output with no rows is skipped. Colours come run
    by run from colors(sh, ...). weights: colors() reads the run's weights (a colour per
    triangle does not); two_side_offset: back faces read vertex rows + V."""
    write_f = out_color.shape[0] > 0
    write_8 = out32.shape[0] > 0
    tab = empty((smax(max_entries, 1), ENTRY_COLS), np.float64)
    done = empty(smax(max_entries, 1), np.bool_)
    wb = empty((3, ts), np.float32)  # one run's weights
    rowf = empty((ts, 4), np.float32)  # and colours
    bg0, bg1, bg2, bg3 = np.float32(bg[0]), np.float32(bg[1]), np.float32(bg[2]), np.float32(bg[3])
    bg32 = _pack(to_u8(bg[0]), to_u8(bg[1]), to_u8(bg[2]), to_u8(bg[3]))
    for q in range(tiles.shape[0]):
        k = tiles[q]
        x0, x1, y0, y1, e_start, ne, vbase, nx = _tile_begin(k, tile_start, region, ts, ntx, done)
        if ne == 0:
            if write_8:
                _fill_rows(out32, x0, x1, y0, y1, H, bg32)
            if write_f:
                _fill_rows_f(out_color, x0, x1, y0, y1, W, bg0, bg1, bg2, bg3)
            continue
        for j in range(y0, y1):
            row8 = H - 1 - j
            base = vbase + (j - y0) * ts - x0
            fj = np.float64(j)
            starts = _run_starts(vis, np.uint64(vbase + (j - y0) * ts), nx)
            i_end = x0
            while i_end < x1:
                # a run of pixels won by the same entry (or by none: e = -1)
                i = i_end
                i_end = x0 + np.int64(_run_end(starts, np.uint64(i - x0)))
                e = np.int64(vis[base + i])
                n_run = i_end - i
                if e < 0:
                    for u in range(n_run):
                        rowf[u, 0], rowf[u, 1], rowf[u, 2], rowf[u, 3] = bg0, bg1, bg2, bg3
                else:
                    # the run's constants (columns: see _entry_setup), then its weights;
                    # an entry's are computed when it first wins a pixel (at 1M triangles
                    # many entries cover no pixel centre)
                    le = e - e_start
                    if not done[le]:  # (see lit_tiles)
                        s = items[e]
                        if s < T:
                            _entry_edges(s, stris, verts, tab, le)
                        else:
                            _entry_setup(s, T, V, stris, verts, sweight, sorig, tab, le)
                        done[le] = True
                    e1r, e2r, a1, a2, fa, w0, w1, w2 = entry_row(tab, le, fj)
                    kind = tab[le, KIND]
                    if not weights:  # a colour per triangle needs none
                        pass
                    elif kind == KIND_CLIPPED:  # clipped: weights of the original vertices
                        m00, m01, m02, m10, m11, m12, m20, m21, m22 = entry_map(tab, le)
                        for u in range(n_run):
                            fi = np.float64(i + u)
                            wb[0, u], wb[1, u], wb[2, u] = pixel_weights(
                                e1r + fi * a1, e2r + fi * a2, fa, w0, w1, w2,
                                m00, m01, m02, m10, m11, m12, m20, m21, m22)
                    else:  # the same, for a map that only permutes
                        swapped = kind != KIND_IDENTITY
                        for u in range(n_run):
                            fi = np.float64(i + u)
                            wb[0, u], wb[1, u], wb[2, u] = swapped_weights(
                                e1r + fi * a1, e2r + fi * a2, fa, w0, w1, w2, swapped)
                    t = np.int64(tab[le, TRI])
                    back = not front_facing[t]
                    off = V if (two_side_offset and back) else 0
                    colors(sh, n_run, wb, rowf, t, back, tris[t, 0] + off, tris[t, 1] + off,
                           tris[t, 2] + off)
                q0 = j * W + i
                if write_f:
                    for u in range(n_run):
                        for c in range(4):
                            out_color[q0 + u, c] = rowf[u, c]
                if write_8 and e < 0:
                    for u in range(n_run):
                        out32[row8, i + u] = bg32
                elif write_8:  # colours are clamped already
                    for u in range(n_run):
                        out32[row8, i + u] = _pack(unit_to_u8(rowf[u, 0]), unit_to_u8(rowf[u, 1]),
                                                   unit_to_u8(rowf[u, 2]), unit_to_u8(rowf[u, 3]))


@kernel(cache=True, nogil=True, error_model="numpy", no_cfunc_wrapper=True)
def image_tiles(T, V, stris, verts, sweight, sorig, tile_start, items, region, ts, ntx, W, H,
                vis, max_entries, tiles, mode, tris, front_facing, attr, flags, bg, out_color,
                out32):
    """Flat and Gouraud images (mode INTERPOLATE or PER_TRIANGLE; see _tiles). flags[1]:
    two-sided lighting (back faces read the back copy of the vertex colours)."""
    _tiles(_colors_given, (mode, attr), mode != PER_TRIANGLE,
           mode == INTERPOLATE and flags[1], T, V, stris, verts,
           sweight, sorig, tile_start, items, region, ts, ntx, W, H, vis, max_entries, tiles,
           tris, front_facing, bg, out_color, out32)


@kernel(cache=True, nogil=True, error_model="numpy", no_cfunc_wrapper=True)
def packed_tiles(T, V, stris, verts, sweight, sorig, tile_start, items, region, ts, ntx, W, H,
                 vis, max_entries, tiles, mode, tris, front_facing, attr, flags, bg, out32, left,
                 grab):
    """The RGBA8 image of flat or Gouraud colours (one colour set) of the listed tiles, as
    packed 32-bit pixels, each value the run path's bit for bit; left[k] = True for a tile
    it leaves to image_tiles (it has a clipped winner). grab: as raster_tiles' (empty: all
    the listed tiles; (1,) int64: the threads share them, GRAB at a time).

    Per run of pixels won by one entry, the Gouraud loop runs to a multiple of LANES: the
    lanes past the run's end write pixels of rowbuf that later runs overwrite, and in
    exchange LLVM vectorises the loop with no scalar remainder, for the short runs that
    dominate (3 pixels a run at 100k triangles). A row is assembled in rowbuf, then copied
    out. A kernel of its own: of the image kernels, a first Gouraud or flat image
    compiles only this one. flags: as lit_tiles' (None: GL's default light model, one-sided).
    """
    tab = empty((smax(max_entries, 1), ENTRY_COLS), np.float64)
    done = empty(smax(max_entries, 1), np.bool_)
    cc = empty((smax(max_entries, 1), 12), np.float32)  # entries' colour constants
    rowbuf = empty(ts + LANES, np.uint32)  # a row of packed pixels, and a run's overrun
    bg32 = _pack(to_u8(bg[0]), to_u8(bg[1]), to_u8(bg[2]), to_u8(bg[3]))
    two_side = flags is not None and mode == INTERPOLATE and flags[1]
    nq = tiles.shape[0]
    shared = grab.shape[0] > 0
    q0 = fetch_add(grab, GRAB) if shared else 0
    while q0 < nq:
        q1 = smin(q0 + GRAB, nq) if shared else nq
        for q in range(q0, q1):
            k = tiles[q]
            x0, x1, y0, y1, e_start, ne, vbase, nx = _tile_begin(k, tile_start, region, ts, ntx, done)
            if ne == 0:
                _fill_rows(out32, x0, x1, y0, y1, H, bg32)
                continue
            # few entries (each wins many runs, 10k triangles: ~25 a tile): their colour
            # constants kept a tile; with many (1M: ~1 run each) recomputing is cheaper
            keep = ne <= KEEP_ENTRIES
            for j in range(y0, y1):
                fj = np.float64(j)
                rb = np.uint64(vbase + (j - y0) * ts)  # the row in vis
                starts = _run_starts(vis, rb, nx)
                hi = np.uint64(0)
                while hi < nx:  # the run [lo, hi) of row pixels
                    lo = hi
                    hi = _run_end(starts, lo)
                    e = np.int64(vis[rb + lo])
                    if e < 0:
                        for u in range(lo, hi):
                            rowbuf[u] = bg32
                        continue
                    st = items[e]  # unclipped: setup triangle st is input triangle st
                    if st >= T:
                        left[k] = True
                        break
                    t = np.int64(st)
                    if mode == PER_TRIANGLE:
                        px = _pack(unit_to_u8(attr[t, 0]), unit_to_u8(attr[t, 1]),
                                   unit_to_u8(attr[t, 2]), unit_to_u8(attr[t, 3]))
                        for u in range(lo, hi):
                            rowbuf[u] = px
                        continue
                    le = e - e_start
                    first_use = not done[le]
                    if first_use:
                        _entry_edges(st, stris, verts, tab, le)  # as lit_tiles calls it
                        done[le] = True
                    if first_use or not keep:
                        # each channel's x0 and the differences x1 − x0, x2 − x0 lerp3
                        # takes (float32, the same values it computes)
                        off = V if (two_side and not front_facing[t]) else 0
                        i0, i1, i2 = tris[t, 0] + off, tris[t, 1] + off, tris[t, 2] + off
                        r0, g0, c0, d0 = attr[i0, 0], attr[i0, 1], attr[i0, 2], attr[i0, 3]
                        r1, g1, c1, d1 = (attr[i1, 0] - r0, attr[i1, 1] - g0, attr[i1, 2] - c0,
                                          attr[i1, 3] - d0)
                        r2, g2, c2, d2 = (attr[i2, 0] - r0, attr[i2, 1] - g0, attr[i2, 2] - c0,
                                          attr[i2, 3] - d0)
                        if keep:  # kept for the entry's later runs in this tile
                            cc[le, 0], cc[le, 1], cc[le, 2] = r0, r1, r2
                            cc[le, 3], cc[le, 4], cc[le, 5] = g0, g1, g2
                            cc[le, 6], cc[le, 7], cc[le, 8] = c0, c1, c2
                            cc[le, 9], cc[le, 10], cc[le, 11] = d0, d1, d2
                    else:  # one row of the table instead of vertex ids then colours
                        r0, r1, r2 = cc[le, 0], cc[le, 1], cc[le, 2]
                        g0, g1, g2 = cc[le, 3], cc[le, 4], cc[le, 5]
                        c0, c1, c2 = cc[le, 6], cc[le, 7], cc[le, 8]
                        d0, d1, d2 = cc[le, 9], cc[le, 10], cc[le, 11]
                    e1r, e2r, a1, a2, fa, w0, w1, w2 = entry_row(tab, le, fj)
                    swapped = tab[le, KIND] != KIND_IDENTITY
                    for u in range(lo, lo + ((hi - lo + np.uint64(LANES - 1)) & ~np.uint64(LANES - 1))):
                        fi = np.float64(u) + np.float64(x0)
                        b0, b1, b2 = swapped_weights(e1r + fi * a1, e2r + fi * a2, fa, w0, w1, w2,
                                                     swapped)
                        # no clamp: weights >= 0 summing to 1 (within float32 rounding) of vertex
                        # colours clamped to [0, 1] round to 0..255 as their clamped value does
                        rowbuf[u] = _pack_unit(_lerp_d(b1, b2, r0, r1, r2),
                                               _lerp_d(b1, b2, g0, g1, g2),
                                               _lerp_d(b1, b2, c0, c1, c2),
                                               _lerp_d(b1, b2, d0, d1, d2))
                if left[k]:
                    break
                row8 = np.uint64(H - 1 - j)
                for u in range(np.uint64(x1 - x0)):
                    out32[row8, np.uint64(x0) + u] = rowbuf[u]
        q0 = fetch_add(grab, GRAB) if shared else nq


def _vis_example():
    """The visibility buffer's arguments as draw() passes them to the tile kernels."""
    i64, i32, r = np.int64, np.int32, warmup.empty
    return (0, 0, r(0, 3, dtype=i64), warmup.empty(0, 6, readonly=False), r(0, 3),
            r(0, dtype=i64), r(1, dtype=i64), r(0, dtype=i32), r(4, dtype=i64), 32, 1, 1, 1,
            r(0, dtype=i32), 0, warmup.empty(0, dtype=i64, readonly=False))


def _mesh_example():
    return warmup.empty(0, 3, dtype=np.int64), warmup.empty(0, dtype=np.bool_)


def _packed_example():
    """An RGBA8 output as draw() passes it: (H, W) uint32 packed pixels, writeable."""
    return warmup.empty(0, 0, dtype=np.uint32, readonly=False)


warmup.example(packed_tiles, lambda: (
    *_vis_example(), np.int64(0), *_mesh_example(), warmup.empty(0, 4, dtype=np.float32),
    warmup.lighting_flags(), warmup.empty(4, dtype=np.float32), _packed_example(),
    warmup.empty(0, dtype=np.bool_, readonly=False), warmup.empty(1, dtype=np.int64, readonly=False)))


@kernel(cache=True, nogil=True, error_model="numpy", no_cfunc_wrapper=True)
def lit_tiles(T, V, stris, verts, sweight, sorig, tile_start, items, region, ts, ntx, W, H,
              vis, max_entries, tiles, tris, front_facing, P_eye, N_eye, lights, front_mat,
              back_mat, a_s, flags, general, bg, out_color, out32, vis_k0):
    """Phong images, lit per pixel, into out_color and/or out32 (as _tiles writes them;
    None for an output not wanted: Numba prunes its branches before typing, so the RGBA8
    image a first render asks for compiles without the float one). vis: as raster_tiles
    writes it (tile k's pixels from (k − vis_k0)·ts² on: see lit_bands).

    Four tile rows at a time (as many as LANE_MAX holds): each run of pixels won by one
    entry writes its pixels' P and interpolated n into the lanes of a batch (the Gouraud
    loop's overrun trick: an unclipped run's loop runs to a multiple of LIT_LANES, later
    runs overwrite the excess), one pass renormalizes n, then one call of
    :func:`phong.lighting.shade_lanes` lights the batch, the lights in the outer loop, and
    a last pass per row clamps and packs. Lanes of background pixels are lit too (garbage
    in; the pack reads vis, not the lanes, to tell them). flags: local_viewer, two_side,
    separate, blinn, or None for GL's default light model (lanes.model: that
    specialization has no code for the others). general: None for a plain image
    (:func:`plain`: no clipped triangle, no spot cone, integral shininess), whose
    specialization has no code for those (PERFORMANCE.md, cold7); else True.
    """
    two_side = flags is not None and flags[1]
    separate = flags is not None and flags[2]
    tab = empty((smax(max_entries, 1), ENTRY_COLS), np.float64)
    done = empty(smax(max_entries, 1), np.bool_)
    # rows of LANE_MAX lanes: tile rows and a run's overrun (lane_buffer's, written out
    # here as the other small helpers below: each inlined call is compiled again)
    B = empty(_LANE_ROWS * LANE_MAX, lights.dtype)
    rowbuf = empty(ts, np.uint32)
    # the material table orient_lanes reads: row 0 front, row 1 back (row int(back))
    mats = empty((2, _MAT_COLS), B.dtype)
    for c in range(_MAT_COLS):  # (an array assignment would compile numba's error strings)
        mats[0, c], mats[1, c] = front_mat[c], back_mat[c]
    for u in range(LANE_MAX):  # one-sided: every lane keeps the front material (orient_lanes')
        for c in range(_MAT_COLS):
            B[at(_MAT + c, u)] = mats[0, c]
    bg0, bg1, bg2, bg3 = np.float32(bg[0]), np.float32(bg[1]), np.float32(bg[2]), np.float32(bg[3])
    # to_u8 of each channel, packed: as forward_tiles packs its background (clamp01's
    # selects, then _pack_unit), so that this constant compiles no helper of its own
    zero, one = np.float32(0.0), np.float32(1.0)
    bg32 = np.uint32(_pack_unit(smin(smax(bg[0], zero), one), smin(smax(bg[1], zero), one),
                                smin(smax(bg[2], zero), one), smin(smax(bg[3], zero), one)))
    # tile rows lit in one shade_lanes call, row r of a batch in lanes r·ts .. r·ts + ts − 1
    rows = np.int64(smax((LANE_MAX - LIT_LANES) // ts, 1))
    for q in range(tiles.shape[0]):
        k = tiles[q]
        x0, x1, y0, y1, e_start, ne, vbase, nx = _tile_begin(k, tile_start, region, ts, ntx, done)
        vbase -= vis_k0 * ts * ts
        if ne == 0:
            if out32 is not None:
                _fill_rows(out32, x0, x1, y0, y1, H, bg32)
            if out_color is not None:
                _fill_rows_f(out_color, x0, x1, y0, y1, W, bg0, bg1, bg2, bg3)
            continue
        for jb in range(y0, y1, rows):
            jb_end = smin(jb + rows, y1)
            k_end = np.uint64(0)  # past the batch's last drawn pixel: the lanes to light
            for j in range(jb, jb_end):
                fj = np.float64(j)
                rb = np.uint64(vbase + (j - y0) * ts)  # the row in vis
                lane0 = np.uint64((j - jb) * ts)  # its first lane (runs overrun into the next
                # row's lanes, which that row's runs then overwrite)
                starts = _run_starts(vis, rb, nx)
                hi = np.uint64(0)
                while hi < nx:  # the run [lo, hi) of row pixels
                    lo = hi
                    hi = _run_end(starts, lo)
                    e = np.int64(vis[rb + lo])
                    if e < 0:
                        continue
                    k_end = lane0 + hi
                    le = e - e_start
                    # the entry's row: its edges, or everything for a clipped one (written
                    # out: a helper taking the tables cost ten atomic reference-count
                    # updates a call)
                    if not done[le]:
                        s = items[e]
                        if general is None:  # no clipped triangle
                            _entry_edges(s, stris, verts, tab, le)
                        elif s < T:
                            _entry_edges(s, stris, verts, tab, le)
                        else:
                            _entry_setup(s, T, V, stris, verts, sweight, sorig, tab, le)
                        done[le] = True
                    e1r, e2r, a1, a2, fa, w0, w1, w2 = entry_row(tab, le, fj)
                    t = np.int64(tab[le, TRI])
                    i0, i1, i2 = tris[t, 0], tris[t, 1], tris[t, 2]
                    P0 = P_eye[i0, 0], P_eye[i0, 1], P_eye[i0, 2]
                    P1 = P_eye[i1, 0], P_eye[i1, 1], P_eye[i1, 2]
                    P2 = P_eye[i2, 0], P_eye[i2, 1], P_eye[i2, 2]
                    n0 = N_eye[i0, 0], N_eye[i0, 1], N_eye[i0, 2]
                    n1 = N_eye[i1, 0], N_eye[i1, 1], N_eye[i1, 2]
                    n2 = N_eye[i2, 0], N_eye[i2, 1], N_eye[i2, 2]
                    # (the unclipped loop below repeats this body on purpose: one loop for
                    # both, through pixel_weights with a permutation matrix, was slower)
                    if general is not None and tab[le, KIND] == KIND_CLIPPED:  # clipped:
                        # weights of the original vertices
                        m00, m01, m02, m10, m11, m12, m20, m21, m22 = entry_map(tab, le)
                        for u in range(lo, hi):
                            fi = np.float64(u) + np.float64(x0)
                            b0, b1, b2 = pixel_weights(e1r + fi * a1, e2r + fi * a2, fa,
                                                       w0, w1, w2, m00, m01, m02, m10, m11, m12,
                                                       m20, m21, m22)
                            v = lane0 + u
                            B[at(_P, v)] = lerp3(b0, b1, b2, P0[0], P1[0], P2[0])
                            B[at(_P + 1, v)] = lerp3(b0, b1, b2, P0[1], P1[1], P2[1])
                            B[at(_P + 2, v)] = lerp3(b0, b1, b2, P0[2], P1[2], P2[2])
                            B[at(_N, v)] = lerp3(b0, b1, b2, n0[0], n1[0], n2[0])  # (normalized below)
                            B[at(_N + 1, v)] = lerp3(b0, b1, b2, n0[1], n1[1], n2[1])
                            B[at(_N + 2, v)] = lerp3(b0, b1, b2, n0[2], n1[2], n2[2])
                    else:
                        swapped = tab[le, KIND] != KIND_IDENTITY
                        for u in range(lo, lo + ((hi - lo + np.uint64(LIT_LANES - 1))
                                                 & ~np.uint64(LIT_LANES - 1))):
                            fi = np.float64(u) + np.float64(x0)
                            b0, b1, b2 = swapped_weights(e1r + fi * a1, e2r + fi * a2, fa,
                                                         w0, w1, w2, swapped)
                            v = lane0 + u
                            B[at(_P, v)] = lerp3(b0, b1, b2, P0[0], P1[0], P2[0])
                            B[at(_P + 1, v)] = lerp3(b0, b1, b2, P0[1], P1[1], P2[1])
                            B[at(_P + 2, v)] = lerp3(b0, b1, b2, P0[2], P1[2], P2[2])
                            B[at(_N, v)] = lerp3(b0, b1, b2, n0[0], n1[0], n2[0])  # (normalized below)
                            B[at(_N + 1, v)] = lerp3(b0, b1, b2, n0[1], n1[1], n2[1])
                            B[at(_N + 2, v)] = lerp3(b0, b1, b2, n0[2], n1[2], n2[2])
                    if flags is not None and two_side:
                        back = not front_facing[t]
                        for u in range(lo, hi):
                            orient_lanes(B, lane0 + u, back, mats, mats, np.int64(back))
            if k_end > 0:
                # n renormalized (unit_lerp3's), the batch at once: in a run's loop the
                # square root and divisions made a chain of latencies per run
                for u in range(k_end):
                    B[at(_N, u)], B[at(_N + 1, u)], B[at(_N + 2, u)] = unit3(
                        B[at(_N, u)], B[at(_N + 1, u)], B[at(_N + 2, u)])
                shade_lanes(B, k_end, lights, a_s, flags, general)
            for j in range(jb, jb_end):
                rb = np.uint64(vbase + (j - y0) * ts)
                lane0 = np.uint64((j - jb) * ts)
                if out32 is not None:
                    zl, ol = like(B, 0.0), like(B, 1.0)
                    for u in range(nx):
                        v = lane0 + u
                        if flags is None:
                            # one colour: color_channel's sum clamped once, clamp01 as its
                            # selects, written out (no helper compiled for the default model)
                            r = smin(smax(B[at(_A_EMI, v)] + B[at(_A_AMB, v)] + B[at(_A_DIF, v)]
                                          + B[at(_A_SPE, v)], zl), ol)
                            g = smin(smax(B[at(_A_EMI + 1, v)] + B[at(_A_AMB + 1, v)]
                                          + B[at(_A_DIF + 1, v)] + B[at(_A_SPE + 1, v)], zl), ol)
                            b = smin(smax(B[at(_A_EMI + 2, v)] + B[at(_A_AMB + 2, v)]
                                          + B[at(_A_DIF + 2, v)] + B[at(_A_SPE + 2, v)], zl), ol)
                            a = smin(smax(B[at(_A_ALPHA, v)], zl), ol)
                        else:
                            r = color_channel(B[at(_A_AMB, v)], B[at(_A_DIF, v)], B[at(_A_SPE, v)],
                                              B[at(_A_EMI, v)], separate)[0]
                            g = color_channel(B[at(_A_AMB + 1, v)], B[at(_A_DIF + 1, v)],
                                              B[at(_A_SPE + 1, v)], B[at(_A_EMI + 1, v)], separate)[0]
                            b = color_channel(B[at(_A_AMB + 2, v)], B[at(_A_DIF + 2, v)],
                                              B[at(_A_SPE + 2, v)], B[at(_A_EMI + 2, v)], separate)[0]
                            a = clamp01(B[at(_A_ALPHA, v)])
                        px = _pack_unit(np.float32(r), np.float32(g), np.float32(b), np.float32(a))
                        rowbuf[u] = px if vis[rb + u] >= 0 else bg32
                    row8 = np.uint64(H - 1 - j)
                    for u in range(nx):
                        out32[row8, np.uint64(x0) + u] = rowbuf[u]
                if out_color is not None:
                    q0 = j * W + x0
                    for u in range(nx):
                        v = lane0 + u
                        r = color_channel(B[at(_A_AMB, v)], B[at(_A_DIF, v)], B[at(_A_SPE, v)],
                                          B[at(_A_EMI, v)], separate)[0]
                        g = color_channel(B[at(_A_AMB + 1, v)], B[at(_A_DIF + 1, v)],
                                          B[at(_A_SPE + 1, v)], B[at(_A_EMI + 1, v)], separate)[0]
                        b = color_channel(B[at(_A_AMB + 2, v)], B[at(_A_DIF + 2, v)],
                                          B[at(_A_SPE + 2, v)], B[at(_A_EMI + 2, v)], separate)[0]
                        a = clamp01(B[at(_A_ALPHA, v)])
                        drawn = vis[rb + u] >= 0
                        out_color[q0 + u, 0] = np.float32(r) if drawn else bg0
                        out_color[q0 + u, 1] = np.float32(g) if drawn else bg1
                        out_color[q0 + u, 2] = np.float32(b) if drawn else bg2
                        out_color[q0 + u, 3] = np.float32(a) if drawn else bg3


@kernel(cache=True, nogil=True, error_model="numpy", no_cfunc_wrapper=True)
def lit_bands(stris, verts, sweight, sorig, tile_start, items, region, ts, ntx, W, H, depth,
              func, write, zlo, zhi, clear, tiles, tile_count, T, V, max_entries, tris,
              front_facing, P_eye, N_eye, lights, front_mat, back_mat, a_s, flags, general, bg,
              out32, grab, wide):
    """A Phong RGBA8 image with no visibility buffer in memory: the threads running it
    at once take a band of tiles (a row of them, ntx, from tiles = every tile of the
    image) at a time, rasterize it (raster_tiles: depth tested and written, each
    pixel's winner into this call's band buffer, ntx·ts² int32, which stays in cache)
    and light it from there (lit_tiles). The same kernels as the two passes over the
    same tiles, so the same bits; separately compiled (not inlined) so that a cold
    image compiles them in two processes (runtime.warmup). wide: raster_tiles'."""
    vis = np.empty(ntx * ts * ts, np.int32)
    whole = np.empty(0, np.int64)  # raster_tiles' grab: all the tiles it is given
    nq = tiles.shape[0]
    q0 = fetch_add(grab, ntx)
    while q0 < nq:
        band = tiles[q0:smin(q0 + ntx, nq)]
        k0 = tiles[q0]
        raster_tiles(stris, verts, tile_start, items, region, ts, ntx, W, depth, vis, func,
                     write, zlo, zhi, clear, band, tile_count, whole, k0, wide)
        lit_tiles(T, V, stris, verts, sweight, sorig, tile_start, items, region, ts, ntx, W, H,
                  vis, max_entries, band, tris, front_facing, P_eye, N_eye, lights, front_mat,
                  back_mat, a_s, flags, general, bg, None, out32, k0)
        q0 = fetch_add(grab, ntx)


def _lit_vis_example():
    """The visibility buffer's arguments as lit_tiles gets them (draw() and lit_bands:
    the binning's arrays as the raster pass takes them, writeable)."""
    i64, i32, r = np.int64, np.int32, warmup.empty

    def w(*shape, dtype=np.float64):
        return warmup.empty(*shape, dtype=dtype, readonly=False)

    return (0, 0, r(0, 3, dtype=i64), w(0, 6), r(0, 3), r(0, dtype=i64), w(1, dtype=i64),
            w(0, dtype=i32), w(4, dtype=i64), 32, 1, 1, 1, w(0, dtype=i32), 0, w(0, dtype=i64))


def _lit_tables_example():
    """The lighting inputs after the mesh's: P, N, lights, materials, a_s, flags, general
    (a plain image's None unless the helper was told otherwise), bg."""
    lit, f32, r = PIXEL_PRECISION, np.float32, warmup.empty
    return (r(0, 3, dtype=f32), r(0, 3, dtype=f32), r(0, LIGHT_COLS, dtype=lit),
            r(MAT_COLS, dtype=lit), r(MAT_COLS, dtype=lit), r(4, dtype=lit),
            warmup.lighting_flags(), warmup.lighting_general(), r(4, dtype=f32))


def _lit_tiles_example():
    """lit_tiles' arguments for a first RGBA8 image (no float output: None)."""
    return (*_lit_vis_example(), *_mesh_example(), *_lit_tables_example(), None,
            _packed_example(), 0)


warmup.example(lit_tiles, _lit_tiles_example)


def _lit_bands_example():
    """lit_bands' arguments as draw_bands passes them."""
    (T, V, stris, verts, sweight, sorig, tile_start, items, region, ts, ntx, W, H, _, me,
     tiles) = _lit_vis_example()
    w = warmup.empty(0, dtype=np.int64, readonly=False)
    return (stris, verts, sweight, sorig, tile_start, items, region, ts, ntx, W, H,
            warmup.empty(0, dtype=np.float32, readonly=False), 1, True, 0.0, 1.0, 1.0, tiles,
            w, T, V, me, *_mesh_example(), *_lit_tables_example(), _packed_example(),
            warmup.empty(1, dtype=np.int64, readonly=False), warmup.front_wide())


warmup.example(lit_bands, _lit_bands_example)


def _entry_share(general: bool) -> list:
    """lit_tiles' per-entry setup with the argument types lit_tiles gives it: _entry_edges,
    and for the general specialization (which calls both) _entry_setup too; this
    process's share beside raster_tiles."""
    from numba import types

    (T, V, stris, verts, sweight, sorig, _, items, *_) = warmup.example_types(lit_tiles)
    tab = types.float64[:, ::1]
    edges = [(_entry_edges, (items.dtype, stris, verts, tab, types.int64))]
    if not general:
        return edges
    return edges + [(_entry_setup, (items.dtype, T, V, stris, verts, sweight, sorig, tab,
                                    types.int64))]


def bands_share() -> list:
    """For a cold Phong image, what this process compiles first while the helper compiles
    shade_lanes, lit_tiles and later lit_bands: lit_tiles' per-entry edges (which the
    helper's lit_tiles then finds cached; for a helper compiling the general lighting
    kernels, the per-entry setup too: _entry_share), then raster_tiles with the argument
    types lit_bands gives it (the two passes' visibility pass gives the same: the first
    image's), which the helper then finds cached when it compiles lit_bands (the split
    that balances the two processes with the plain lighting and narrow tile kernels:
    PERFORMANCE.md, cold7 and cold8)."""
    from numba import types

    a = warmup.example_types(lit_bands)
    i64 = types.int64
    (stris, verts, _, _, tile_start, items, region, ts, ntx, W, _, depth, func, write, zlo,
     zhi, clear, tiles, tile_count) = a[:19]
    vis = types.int32[::1]
    entries = _entry_share(warmup.lighting_general() is not None)
    return entries + [(raster_tiles, (
        stris, verts, tile_start, items, region, ts, ntx, W, depth, vis, func, write, zlo,
        zhi, clear, tiles, tile_count, tiles, i64, a[-1]))]


def raster_first() -> list:
    """What the helper compiles first for a cold Phong image, for this process's
    raster_tiles (bands_share) to load from the cache: its depth plane, with the argument
    types raster_tiles passes it (tests/test_phong_share.py)."""
    stris, verts, _, _, _, items, *_ = warmup.example_types(lit_bands)
    return [(_zplane, (items.dtype, stris, verts))]


@dataclass(frozen=True, eq=False)
class ImageInputs:
    """What :func:`draw` shades with: ``mode`` and its inputs (unused ones may be empty).

    tris (T, 3) int64 and front_facing (T,) of the mesh; attr: (V or 2V, 4 or 8) vertex
    colours (INTERPOLATE) or (T, 4) triangle colours (PER_TRIANGLE), float32; P_eye,
    N_eye (V, 3) float32 (LIGHT); lights / front_mat / back_mat / a_s / flags: the
    lighting tables of phong.lighting (flags: local_viewer, two_side, separate, blinn).
    """

    mode: int
    tris: np.ndarray
    front_facing: np.ndarray
    attr: np.ndarray
    P_eye: np.ndarray
    N_eye: np.ndarray
    lights: np.ndarray
    front_mat: np.ndarray
    back_mat: np.ndarray
    a_s: np.ndarray
    flags: np.ndarray
    background: np.ndarray


_NO_COLOR = np.empty((0, 4), np.float32)
_NO_PACKED = np.empty((0, 0), np.uint32)  # no RGBA8 output (packed: see _packed)
_PARALLEL_PIXELS = 1 << 13  # image pixels from which draw() splits the tiles over threads


def _f32(a, cols):
    return ro(np.ascontiguousarray(a, dtype=np.float32).reshape(-1, cols))


def _lit(table, copy=False):
    """A lighting table in the precision per-pixel lighting runs in (a new array: copy)."""
    return ro(np.array(table, dtype=PIXEL_PRECISION, order="C", copy=True) if copy
              else np.ascontiguousarray(table, dtype=PIXEL_PRECISION))


def _packed(rgba8: np.ndarray) -> np.ndarray:
    """(H, W) uint32 view of an (H, W, 4) uint8 image: a pixel is one 32-bit store."""
    if rgba8.dtype != np.uint8 or rgba8.ndim != 3 or rgba8.shape[2] != 4 \
            or not rgba8.flags.c_contiguous:
        raise ValueError(f"out_rgba8 must be a C-contiguous (H, W, 4) uint8 array; got "
                         f"{rgba8.dtype} {rgba8.shape}")
    return rgba8.view(np.uint32).reshape(rgba8.shape[:2])


_TILE_LISTS: dict[int, np.ndarray] = {}


def _all_tiles(ntiles: int) -> np.ndarray:
    """0..ntiles-1 (int64), kept per count: the tile list of a whole image (writeable, as
    the kernels' specializations take it; none writes it)."""
    a = _TILE_LISTS.get(ntiles)
    if a is None:
        if len(_TILE_LISTS) > 8:
            _TILE_LISTS.clear()
        a = _TILE_LISTS[ntiles] = np.arange(ntiles, dtype=np.int64)
    return a


def draw(vis: Visibility, inputs: ImageInputs, out_color: np.ndarray | None = None,
         out_rgba8: np.ndarray | None = None) -> None:
    """Write the whole image of ``vis`` (its region must be the image): into out_color
    (H·W, 4) float32 (GL order) and/or out_rgba8 (H, W, 4) uint8 (top row first)."""
    W, H = vis.width, vis.height
    if tuple(int(v) for v in vis.region) != (0, 0, W, H):
        raise ValueError("draw() needs a visibility buffer covering the whole image")
    ntiles = vis.tile_count.shape[0]
    # a small image is quicker on one thread than waking another (PERFORMANCE.md, draw)
    threads = max(1, min(n_threads() if W * H >= _PARALLEL_PIXELS else 1, ntiles))
    ip = inputs
    args = (vis.T, vis.V, vis.tris, vis.verts, ro(vis.sweight), ro(vis.sorig), ro(vis.tile_start),
            ro(vis.items), ro(vis.region), TILE, vis.ntx, W, H, ro(vis.vis), vis.max_entries)
    mesh = (ro(np.ascontiguousarray(ip.tris, dtype=np.int64)),
            ro(np.ascontiguousarray(ip.front_facing, dtype=np.bool_)))
    outs = (ro(np.asarray(ip.background, np.float32)),
            _NO_COLOR if out_color is None else out_color,
            _NO_PACKED if out_rgba8 is None else _packed(out_rgba8))
    if out_color is None and out_rgba8 is not None and ip.mode != LIGHT and (
            ip.mode == PER_TRIANGLE or ip.attr.shape[1] == 4):
        colours = (np.int64(ip.mode),) + mesh + (
            ro(np.ascontiguousarray(ip.attr, dtype=np.float32)), model(ip.flags), outs[0], outs[2])
        left = np.zeros(ntiles, np.bool_)
        # the threads take the tiles GRAB at a time from one list (see raster_tiles)
        run_shared(packed_tiles, args + (_all_tiles(ntiles),) + colours
                   + (left, np.zeros(1, np.int64)), threads)
        if not left.any():
            return
        parts = interleave(np.flatnonzero(left), threads)
    else:
        parts = interleave(np.arange(ntiles, dtype=np.int64), threads)
    if ip.mode == LIGHT:
        P_eye, N_eye = _f32(ip.P_eye, 3), _f32(ip.N_eye, 3)
        front, back = _lit(ip.front_mat), _lit(ip.back_mat)
        general = True if vis.tris.shape[0] > vis.T else plain(ip.lights, front, back)
        # each thread its own copy of the tables shade_lanes takes: Numba updates their
        # reference counts at every call, an atomic that on a count shared by both cores
        # bounces its cache line between them (PERFORMANCE.md, Issue 21)
        # (the binning's arrays as the raster pass takes them, as lit_bands passes them:
        # one specialization for both)
        largs = args[:6] + (vis.tile_start, vis.items, vis.region) + args[9:13] + (
            vis.vis, vis.max_entries)
        run_parts(lit_tiles, [largs + (p,) + mesh + (
            P_eye, N_eye, _lit(ip.lights, copy=True), front, back, _lit(ip.a_s, copy=True),
            model(ip.flags), general, outs[0], out_color, None if out_rgba8 is None else outs[2],
            0)
            for p in parts])
        return
    rest = (np.int64(ip.mode),) + mesh + (
        ro(np.ascontiguousarray(ip.attr, dtype=np.float32)), ro(ip.flags)) + outs
    run_parts(image_tiles, [args + (p,) + rest for p in parts])


def bands_fit(b) -> bool:
    """True when :func:`draw_bands` can draw Binned ``b``: its region is the whole image."""
    return not b.empty and tuple(int(v) for v in b.region) == (0, 0, b.width, b.height)


def draw_bands(b, inputs: ImageInputs, depth: np.ndarray, out_rgba8: np.ndarray) -> None:
    """Rasterize and light Binned ``b`` (see bands_fit) band by band (lit_bands): ``depth``
    (H, W) float32 tested and updated as b's depth state says, the Phong image (inputs of
    mode LIGHT) into ``out_rgba8`` (H, W, 4) uint8, top row first; the same depth and image
    as the visibility pass then :func:`draw`, with no visibility buffer kept."""
    if not bands_fit(b):
        raise ValueError("draw_bands needs a binning covering the whole image")
    ip = inputs
    ntiles = b.ntiles
    threads = n_threads() if len(b.items) + ntiles >= 64 else 1
    front, back = _lit(ip.front_mat), _lit(ip.back_mat)
    general = True if b.tris.shape[0] > b.T else plain(ip.lights, front, back)
    run_shared(lit_bands, (
        b.tris, b.verts, ro(b.sweight), ro(b.sorig), b.tile_start, b.items, b.region, TILE,
        b.ntx, b.width, b.height, depth.reshape(-1), b.func, b.write, b.zlo, b.zhi, b.clear,
        _all_tiles(ntiles), np.empty(ntiles, np.int64), b.T, b.V, b.max_entries,
        ro(np.ascontiguousarray(ip.tris, dtype=np.int64)),
        ro(np.ascontiguousarray(ip.front_facing, dtype=np.bool_)),
        _f32(ip.P_eye, 3), _f32(ip.N_eye, 3), _lit(ip.lights), front, back, _lit(ip.a_s),
        model(ip.flags), general, ro(np.asarray(ip.background, np.float32)),
        _packed(out_rgba8), np.zeros(1, np.int64), b.wide), threads)


def covered_bound(b) -> int:
    """An upper bound of the pixels a visibility pass over Binned ``b`` covers: those of
    the tiles with a bin entry, known before the pass (Gouraud chooses from it which
    vertices to light while the pass runs; too many lit costs time, not colours)."""
    return b.busy_tiles * TILE * TILE


def drawn(vis, tris: np.ndarray, V: int) -> np.ndarray:
    """(V,) bool: the vertices of triangles setup did not cull (a superset of those of
    :func:`visible` triangles, found in one pass over the triangles, not the pixels);
    ``vis``: a Visibility or the Binned before it (only its setup status is read)."""
    used = np.zeros(V, np.bool_)
    T = tris.shape[0]
    run_parts(mark_drawn, [(ro(vis.status), ro(np.ascontiguousarray(tris, dtype=np.int64)),
                            used) + r for r in shares(T, 65536)])
    return used


def visible(vis: Visibility, tris: np.ndarray, V: int) -> tuple[np.ndarray, np.ndarray]:
    """(T,) bool: the input triangles that won a pixel; (V,) bool: their vertices (V = 0:
    not wanted, an empty array)."""
    seen = np.zeros(vis.T, np.bool_)
    used = np.zeros(V, np.bool_)
    run_parts(mark_visible, [(vis.T, ro(vis.tile_start), ro(vis.items), ro(vis.sorig),
                              ro(vis.vis), TILE, p, ro(vis.tile_count),
                              ro(np.ascontiguousarray(tris, dtype=np.int64)), seen, used)
                             for p in vis.parts])
    return seen, used
