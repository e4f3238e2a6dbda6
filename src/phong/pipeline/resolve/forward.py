"""Forward-shaded RGBA8 tiles: rasterize, depth-test and colour in one pass (Numba).

For a Gouraud or flat RGBA8 image (one colour set, no clipped triangle) the two passes
``raster_tiles`` (depth + visibility buffer) and ``packed_tiles`` (visibility buffer →
colours) are one: per tile, each bin entry's spans are depth-tested as ``raster_tiles``
tests them, and every passing pixel gets at once the packed colour ``packed_tiles``
computes for that triangle at that pixel (the same values: ``_entry_edges``'s
constants, ``swapped_weights``, ``_lerp_d``, ``_pack_unit``). A pixel's colour is a
function of its winning triangle and its position only, so the image is bit for bit
the two-pass one; a pixel overwritten by a later entry was shaded for nothing (the
cost that decides when this pays: docs/PERFORMANCE.md, fwd10k). No visibility buffer
is written: a Frame that needs one later runs the visibility pass then.
"""

from __future__ import annotations

import numpy as np

from phong.pipeline.light.lanes import model
from phong.pipeline.pixel import swapped_weights
from phong.pipeline.raster._kernels import (
    BAND_MAX,
    FIX,
    LANES,
    SMALL,
    _clamp_span,
    _depth_mask,
    _edge,
    _setup,
    _zplane,
)
from phong.pipeline.raster.core import TILE, Binned
from phong.pipeline.resolve.image import (
    PER_TRIANGLE,
    ImageInputs,
    _all_tiles,
    _lerp_d,
    _pack_unit,
    _packed,
)
from phong.runtime import warmup
from phong.runtime.jit import always_inline, borrowing, empty, fetch_add, kernel, smax, smin
from phong.runtime.threads import n_threads, ro, run_shared

__all__ = ["forward_tiles", "draw"]


@borrowing
def _forward_setup(s, tris, verts, x0, x1, y0, y1):
    """raster._kernels.coverage_setup's values for setup triangle s in the tile, and what
    _entry_edges stores for its weights (the biases of edges 1 and 2, 2·area as float64,
    whether setup swapped vertices 1 and 2, 1/w per setup vertex), from one _setup.
    Compiled once (the helper's first share), its code in place in forward_tiles."""
    always_inline()
    (swapped, area, X0, Y0, X1, Y1, X2, Y2, z0, z1, z2, w0, w1, w2,
     a, b, c) = _setup(s, tris, verts)
    A0, B0, C0, _ = _edge(X1, Y1, X2, Y2)
    A1, B1, C1, g1 = _edge(X2, Y2, X0, Y0)
    A2, B2, C2, g2 = _edge(X0, Y0, X1, Y1)
    za, zx, zy = _zplane(s, tris, verts)
    jlo = smax(y0, (smin(smin(Y0, Y1), Y2) + FIX - 1) >> 8)
    jhi = smin(y1 - 1, smax(smax(Y0, Y1), Y2) >> 8)
    ilo = smax(x0, (smin(smin(X0, X1), X2) + FIX - 1) >> 8)
    ihi = smin(x1 - 1, smax(smax(X0, X1), X2) >> 8)
    return (A0, B0, C0, A1, B1, C1, A2, B2, C2, g1, g2, np.float64(area), swapped, w0, w1, w2,
            za, zx, zy, jlo, jhi, ilo, ihi)


@kernel(cache=True, nogil=True, error_model="numpy", no_cfunc_wrapper=True)
def forward_tiles(tris, verts, tile_start, items, region, ts, ntx, stride, H, depth, func,
                  write, zlo, zhi, clear, tiles, mode, front_facing, attr, flags, bg, out32,
                  grab, wide):
    """The RGBA8 image (out32 (H, W) packed, row 0 = top) and depth buffer of the listed
    tiles (grab and banding as raster_tiles'), setup triangles = input triangles (none
    clipped). mode INTERPOLATE: attr (V or 2V, 4) clamped vertex colours (flags[1]: back
    faces read rows + V; None: GL's default light model, one-sided, lanes.model);
    PER_TRIANGLE: attr (T, 4) triangle colours, drawn as constant colour differences of
    zero (x0 + b1·0 + b2·0 = x0 exactly: one loop for both).
    wide: as raster_tiles' (None: the narrow loop only, Binned.wide)."""
    clearing = clear >= 0.0
    zclear = np.float32(clear)
    lt_ok, eq_ok, gt_ok = (func & 1) != 0, (func & 2) != 0, (func & 4) != 0
    flat = mode == PER_TRIANGLE
    two_side = flags is not None and (not flat) and flags[1]
    V = np.int64(attr.shape[0] // 2) if two_side else np.int64(0)
    # to_u8 of each channel, packed (pixel.to_u8, image._pack): the clamp as smax / smin
    # (clamp01's selects, NaN kept) and _pack_unit, which the lanes compile anyway, so
    # that this constant compiles no helper of its own (PERFORMANCE.md, cold10)
    zero, one = np.float32(0.0), np.float32(1.0)
    bg32 = _pack_unit(smin(smax(bg[0], zero), one), smin(smax(bg[1], zero), one),
                      smin(smax(bg[2], zero), one), smin(smax(bg[3], zero), one))
    # LANES of padding: the last block of a span may run past the tile's last pixel
    ldepth = empty(ts * ts + LANES, np.float32)
    lrgba = empty(ts * ts + LANES, np.uint32)
    nq = tiles.shape[0]
    shared = grab.shape[0] > 0
    banded = (shared and clearing and region[0] == 0 and region[2] == stride
              and nq == tile_start.shape[0] - 1 and nq > 0 and tiles[0] == 0
              and tiles[nq - 1] == nq - 1 and stride * ts <= BAND_MAX)
    step = ntx if banded else 8
    band = empty(stride * ts if banded else 0, np.float32)
    dbuf = band if banded else depth
    q0 = fetch_add(grab, step) if shared else 0
    while q0 < nq:
        q1 = smin(q0 + step, nq) if shared else nq
        row0 = region[1] + (q0 // ntx) * ts if banded else 0
        for q in range(q0, q1):
            k = tiles[q]
            e_start = tile_start[k]
            e_end = tile_start[k + 1]
            ty = k // ntx
            x0 = region[0] + (k - ty * ntx) * ts
            y0 = region[1] + ty * ts
            x1 = smin(x0 + ts, region[2])
            y1 = smin(y0 + ts, region[3])
            if e_start == e_end:
                if clearing:
                    for j in range(y0, y1):
                        dst = np.uint64((j - row0) * stride + x0)
                        for u in range(np.uint64(x1 - x0)):
                            dbuf[dst + u] = zclear
                # (image._fill_rows written out: a Gouraud renderer then compiles no
                # helper for it, PERFORMANCE.md, cold10)
                for j in range(y0, y1):
                    row8 = np.uint64(H - 1 - j)
                    for u in range(np.uint64(x0), np.uint64(x1)):
                        out32[row8, u] = bg32
                continue
            for p in range(ts * ts):
                lrgba[p] = bg32
            if clearing:
                for u in range(np.uint64(ts * ts)):
                    ldepth[u] = zclear
            else:
                for j in range(y0, y1):
                    src = np.uint64(j * stride + x0)
                    dst = np.uint64((j - y0) * ts)
                    for u in range(np.uint64(x1 - x0)):
                        ldepth[dst + u] = depth[src + u]
            for e in range(e_start, e_end):
                s = items[e]
                (A0, B0, C0, A1, B1, C1, A2, B2, C2, g1, g2, fa, swapped, w0, w1, w2, za, zx,
                 zy, jlo, jhi, ilo, ihi) = _forward_setup(s, tris, verts, x0, x1, y0, y1)
                if jlo > jhi or ilo > ihi:
                    continue
                # the weights' edge terms as _entry_edges stores them (C without the fill
                # rule's bias; exact integers in float64) and the colour constants
                # packed_tiles takes for this entry (float32)
                a1, a2 = np.float64(A1), np.float64(A2)
                fb1, fc1 = np.float64(B1), np.float64(C1 + g1)
                fb2, fc2 = np.float64(B2), np.float64(C2 + g2)
                t = np.int64(s)
                if flat:
                    r0, g0, c0, d0 = attr[t, 0], attr[t, 1], attr[t, 2], attr[t, 3]
                    r1 = g1 = c1 = d1 = r2 = g2 = c2 = d2 = np.float32(0.0)
                else:
                    off = V if (two_side and not front_facing[t]) else 0
                    i0, i1, i2 = tris[t, 0] + off, tris[t, 1] + off, tris[t, 2] + off
                    r0, g0, c0, d0 = attr[i0, 0], attr[i0, 1], attr[i0, 2], attr[i0, 3]
                    r1, g1, c1, d1 = (attr[i1, 0] - r0, attr[i1, 1] - g0, attr[i1, 2] - c0,
                                      attr[i1, 3] - d0)
                    r2, g2, c2, d2 = (attr[i2, 0] - r0, attr[i2, 1] - g0, attr[i2, 2] - c0,
                                      attr[i2, 3] - d0)
                if wide is None or ihi - ilo < SMALL:
                    # narrow box: every pixel of the row tested (raster_tiles' narrow loop)
                    for j in range(jlo, jhi + 1):
                        e1r, e2r = fb1 * np.float64(j) + fc1, fb2 * np.float64(j) + fc2
                        r1j = B1 * j + C1
                        r2j = B2 * j + C2
                        zc = za + np.float64(j) * zy
                        e0 = A0 * ilo + B0 * j + C0
                        e1 = A1 * ilo + r1j
                        e2 = A2 * ilo + r2j
                        p0 = np.uint64((j - y0) * ts + ilo - x0)
                        w = np.uint64(smax(ihi - ilo + 1, 0))
                        for u in range((w + np.uint64(LANES - 1)) & ~np.uint64(LANES - 1)):
                            du = np.int64(u)
                            fi = np.float64(ilo + du)
                            z = smin(smax(zc + fi * zx, zlo), zhi)
                            zf = np.float32(z)
                            p = p0 + u
                            d = ldepth[p]
                            old = lrgba[p]
                            inside = ((e0 + A0 * du) | (e1 + A1 * du) | (e2 + A2 * du)) >= 0
                            ok = (u < w) & inside & _depth_mask(lt_ok, eq_ok, gt_ok, zf, d)
                            b0, b1, b2 = swapped_weights(e1r + fi * a1, e2r + fi * a2, fa,
                                                         w0, w1, w2, swapped)
                            px = _pack_unit(_lerp_d(b1, b2, r0, r1, r2),
                                            _lerp_d(b1, b2, g0, g1, g2),
                                            _lerp_d(b1, b2, c0, c1, c2),
                                            _lerp_d(b1, b2, d0, d1, d2))
                            lrgba[p] = px if ok else old
                            ldepth[p] = zf if (ok & write) else d
                    continue
                v0 = 1.0 / np.float64(abs(A0)) if A0 != 0 else 0.0
                v1 = 1.0 / np.float64(abs(A1)) if A1 != 0 else 0.0
                v2 = 1.0 / np.float64(abs(A2)) if A2 != 0 else 0.0
                for j in range(jlo, jhi + 1):
                    lo, hi = _clamp_span(A0, v0, B0 * j + C0, ilo, ihi)
                    lo, hi = _clamp_span(A1, v1, B1 * j + C1, lo, hi)
                    lo, hi = _clamp_span(A2, v2, B2 * j + C2, lo, hi)
                    if lo > hi:
                        continue
                    e1r, e2r = fb1 * np.float64(j) + fc1, fb2 * np.float64(j) + fc2
                    zc = za + np.float64(j) * zy
                    p0 = np.uint64((j - y0) * ts + lo - x0)
                    n = np.uint64(hi - lo + 1)
                    for u in range((n + np.uint64(LANES - 1)) & ~np.uint64(LANES - 1)):
                        fi = np.float64(lo + np.int64(u))
                        z = smin(smax(zc + fi * zx, zlo), zhi)
                        zf = np.float32(z)
                        p = p0 + u
                        d = ldepth[p]
                        old = lrgba[p]
                        ok = (u < n) & _depth_mask(lt_ok, eq_ok, gt_ok, zf, d)
                        b0, b1, b2 = swapped_weights(e1r + fi * a1, e2r + fi * a2, fa,
                                                     w0, w1, w2, swapped)
                        px = _pack_unit(_lerp_d(b1, b2, r0, r1, r2),
                                        _lerp_d(b1, b2, g0, g1, g2),
                                        _lerp_d(b1, b2, c0, c1, c2),
                                        _lerp_d(b1, b2, d0, d1, d2))
                        lrgba[p] = px if ok else old
                        ldepth[p] = zf if (ok & write) else d
            if write or clearing:
                for j in range(y0, y1):
                    src = np.uint64((j - y0) * ts)
                    dst = np.uint64((j - row0) * stride + x0)
                    for u in range(np.uint64(x1 - x0)):
                        dbuf[dst + u] = ldepth[src + u]
            for j in range(y0, y1):
                src = np.uint64((j - y0) * ts)
                row8 = np.uint64(H - 1 - j)
                for u in range(np.uint64(x1 - x0)):
                    out32[row8, np.uint64(x0) + u] = lrgba[src + u]
        if banded:
            dst = np.uint64(row0 * stride)
            for u in range(np.uint64((smin(row0 + ts, region[3]) - row0) * stride)):
                depth[dst + u] = band[u]
        q0 = fetch_add(grab, step) if shared else nq


def _forward_example():
    """forward_tiles' arguments as the Renderer passes them (see renderer._forward)."""
    i64, i32, f32, r = np.int64, np.int32, np.float32, warmup.empty

    def w(*shape, dtype=np.float64):
        return warmup.empty(*shape, dtype=dtype, readonly=False)

    return (r(0, 3, dtype=i64), w(0, 6), w(1, dtype=i64), w(0, dtype=i32), w(4, dtype=i64),
            32, 1, 1, 1, w(0, dtype=f32), 1, True, 0.0, 1.0, 1.0, w(0, dtype=i64),
            np.int64(0), w(0, dtype=np.bool_), r(0, 4, dtype=f32), warmup.lighting_flags(),
            r(4, dtype=f32), w(0, 0, dtype=np.uint32), w(1, dtype=i64), warmup.front_wide())


warmup.example(forward_tiles, _forward_example)


def draw(b: Binned, inputs: ImageInputs, depth: np.ndarray, out_rgba8: np.ndarray) -> None:
    """Forward-shade Binned ``b`` (region the whole image, no clipped triangle; inputs of
    mode INTERPOLATE with 4 colour columns or PER_TRIANGLE) into ``depth`` (H, W) float32
    and ``out_rgba8`` (H, W, 4) uint8, top row first, on the threads (a shared tile list)."""
    W, H = b.width, b.height
    if tuple(int(v) for v in b.region) != (0, 0, W, H) or b.tris.shape[0] != b.T:
        raise ValueError("forward draw needs the whole image and no clipped triangle")
    ntiles = b.ntiles
    used = n_threads() if len(b.items) + ntiles >= 64 else 1
    ip = inputs
    run_shared(forward_tiles, (
        b.tris, b.verts, b.tile_start, b.items, b.region, TILE, b.ntx, W, H, depth.reshape(-1),
        b.func, b.write, b.zlo, b.zhi, b.clear, _all_tiles(ntiles), np.int64(ip.mode),
        b.front_facing, ro(np.ascontiguousarray(ip.attr, dtype=np.float32)), model(ip.flags),
        ro(np.asarray(ip.background, np.float32)), _packed(out_rgba8), np.zeros(1, np.int64),
        b.wide), used)


def own_share() -> list:
    """For a cold forward-shaded image, what this process compiles first while the helper
    compiles the raster front end and the vertex lighting: forward_tiles itself, with
    the argument types draw() gives it (docs/PERFORMANCE.md, fwd10k; ``wide`` as the
    helper was told to expect, warmup.front_wide)."""
    return [(forward_tiles, warmup.example_types(forward_tiles))]


def helper_share() -> list:
    """What the helper compiles first for a cold forward-shaded image, and forward_tiles
    then loads from the cache: its per-entry setup (with the depth plane, _setup and the
    edges it calls), with the argument types forward_tiles passes it
    (tests/test_forward_share.py; the split that balances the two processes:
    docs/PERFORMANCE.md, cold13, cold14)."""
    from numba import types

    tris, verts, _, items, *_ = warmup.example_types(forward_tiles)
    i64 = types.int64
    return [(_zplane, (items.dtype, tris, verts)),
            (_forward_setup, (items.dtype, tris, verts, i64, i64, i64, i64))]
