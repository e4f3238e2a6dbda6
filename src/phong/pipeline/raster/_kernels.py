"""Triangle setup, tile binning, the tiled visibility pass and fragment resolve (Numba).

Setup triangles are numbered s in [0, T + S): s < T is input triangle s, s >= T is
clipped sub-triangle s - T, whose vertices follow the V input vertices. A vertex row
is [X, Y, z_w, 1/w] with X, Y fixed point (1/256 pixel, pixel centre (i, j) at
(256·i, 256·j)) stored as exact float64 integers.

Edge functions are exact int64. For a counter-clockwise triangle (y up) the edge a -> b
has E(i, j) = (bx-ax)(256j-ay) - (by-ay)(256i-ax) > 0 inside; a centre with E == 0 is
drawn for left edges (by < ay) and bottom edges (by == ay, bx > ax), as llvmpipe does
for GL window coordinates. Each row's covered span is solved exactly by integer
division, so the inner loop has no coverage test.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from phong.pipeline.pixel import pixel_weights
from phong.pipeline.raster.tables import (
    AREA2,
    E1_A,
    E1_B,
    E1_C,
    E2_A,
    E2_B,
    E2_C,
    ENTRY_COLS,
    INV_W,
    KIND,
    KIND_CLIPPED,
    KIND_IDENTITY,
    KIND_SWAPPED,
    TRI,
    V_INV_W,
    V_X,
    V_XW,
    V_Y,
    V_YW,
    V_Z,
    VMAP,
    Z_C,
    Z_X,
    Z_Y,
)
from phong.runtime import warmup
from phong.runtime.jit import empty, fetch_add, helper, kernel, smax, smin

FIX = 256
# bounding boxes narrower than this are rasterized pixel by pixel: up to two blocks of
# LANES a row beat solving the span (three divisions a row)
SMALL = 16
LANES = 8  # pixels per depth-test block: one AVX-512 vector of float64
GRAB = 8  # tiles a thread takes at a time from a shared list (raster_tiles, packed_tiles)
BAND_MAX = 1 << 17  # pixels of a band buffer (a row of tiles): 512 KiB of float32, in L2


@helper
def _edge(ax, ay, bx, by):
    """Edge a -> b of a CCW triangle: E(i,j) = A·i + B·j + C - bias; inside iff >= 0."""
    dx = bx - ax
    dy = by - ay
    bias = 0 if (dy < 0 or (dy == 0 and dx > 0)) else 1
    return -dy * FIX, dx * FIX, dy * ax - dx * ay - bias, bias


@njit(cache=True, inline="always")
def _depth_pass(func, z, d):
    """GL depth test; func is the GL enum minus GL_NEVER, a bit mask less=1 equal=2 greater=4."""
    rel = 1 if z < d else (2 if z == d else 4)
    return (func & rel) != 0


@njit(cache=True, inline="always")
def _depth_mask(lt_ok, eq_ok, gt_ok, z, d):
    """_depth_pass with func's three bits as booleans (lt_ok = func & 1 != 0, ...), taken
    out of the loop: three mask operations a lane instead of selects of 64-bit codes.
    "Greater" is "neither less nor equal", as _depth_pass has it (NaN included)."""
    lt = z < d
    eq = z == d
    return (lt & lt_ok) | (eq & eq_ok) | (~(lt | eq) & gt_ok)


@kernel(cache=True, nogil=True, error_model="numpy", no_cfunc_wrapper=True)
def setup_triangles(tris, verts, outcode, clip, region, cull_front, cull_back, ccw_front,
                    status, front, bbox, widest, start, stop):
    """Classify (T,3) triangles: status (T,) int8 0 = nothing to draw, 1 = rasterize,
    2 = needs clipping; front (T,) bool; bbox (T,4) int32 inclusive pixel bounds
    [i0, i1, j0, j1] clipped to region = (x0, y0, x1, y1) (exclusive upper bounds);
    widest (1,) int64: raised to the largest i1 − i0 of the boxes drawn (what decides
    the tile kernels' ``wide``, see raster_tiles). Processes triangles start..stop-1.
    """
    wmax = widest[0]
    for t in range(np.uint64(start), np.uint64(stop)):
        # unsigned vertex indices (valid ones, checked by the caller): no negative-index
        # wraparound code on each of the dozen lookups below
        i0 = np.uint64(tris[t, 0])
        i1 = np.uint64(tris[t, 1])
        i2 = np.uint64(tris[t, 2])
        o_or = outcode[i0] | outcode[i1] | outcode[i2]
        o_and = outcode[i0] & outcode[i1] & outcode[i2]
        inside = (o_or == 0 and verts[i0, V_INV_W] > 0.0 and verts[i1, V_INV_W] > 0.0
                  and verts[i2, V_INV_W] > 0.0)
        area = 0
        if inside:
            X0 = np.int64(verts[i0, V_X])
            Y0 = np.int64(verts[i0, V_Y])
            X1 = np.int64(verts[i1, V_X])
            Y1 = np.int64(verts[i1, V_Y])
            X2 = np.int64(verts[i2, V_X])
            Y2 = np.int64(verts[i2, V_Y])
            area = (X1 - X0) * (Y2 - Y0) - (X2 - X0) * (Y1 - Y0)
        if area != 0:
            ccw = area > 0
        else:
            # Orientation of the clip-space triangle: sign of det[x y w] (valid for w > 0
            # and for the visible part of a triangle crossing w = 0).
            ax, ay, aw = clip[i0, 0], clip[i0, 1], clip[i0, 3]
            bx, by, bw = clip[i1, 0], clip[i1, 1], clip[i1, 3]
            cx, cy, cw = clip[i2, 0], clip[i2, 1], clip[i2, 3]
            det = ax * (by * cw - bw * cy) - ay * (bx * cw - bw * cx) + aw * (bx * cy - by * cx)
            ccw = det > 0.0
        is_front = ccw == ccw_front
        front[t] = is_front
        if o_and != 0 or (is_front and cull_front) or ((not is_front) and cull_back):
            status[t] = 0
            continue
        if not inside:
            status[t] = 2 if o_or != 0 else 0
            continue
        if area == 0:
            status[t] = 0
            continue
        xmin = smin(smin(X0, X1), X2)
        xmax = smax(smax(X0, X1), X2)
        ymin = smin(smin(Y0, Y1), Y2)
        ymax = smax(smax(Y0, Y1), Y2)
        bx0 = smax((xmin + FIX - 1) >> 8, region[0])
        bx1 = smin(xmax >> 8, region[2] - 1)
        by0 = smax((ymin + FIX - 1) >> 8, region[1])
        by1 = smin(ymax >> 8, region[3] - 1)
        if bx0 > bx1 or by0 > by1:
            status[t] = 0
            continue
        status[t] = 1
        bbox[t, 0] = bx0
        bbox[t, 1] = bx1
        bbox[t, 2] = by0
        bbox[t, 3] = by1
        wmax = smax(wmax, bx1 - bx0)
    widest[0] = wmax


@helper
def _band_span(ty, X0, Y0, X1, Y1, X2, Y2, b0, b1, b2, b3, rx0, ry0, shift):
    """The tile columns [lo, hi] of tile row ty that a triangle with fixed-point vertices
    (X, Y) and pixel box [b0, b1] × [b2, b3] may cover: its own x extent in that band of
    pixel rows, widened by a pixel (lo > hi: none). Scalars only: a helper taking arrays
    costs atomic reference-count updates at every call."""
    # rows of pixel centres in this band, as fixed-point y
    ya = float(smax(ry0 + (ty << shift), b2) * FIX)
    yb = float(smin(ry0 + ((ty + 1) << shift) - 1, b3) * FIX)
    xmin = 1e300
    xmax = -1e300
    for k in range(3):
        if k == 0:
            px, py, qx, qy = X0, Y0, X1, Y1
        elif k == 1:
            px, py, qx, qy = X1, Y1, X2, Y2
        else:
            px, py, qx, qy = X2, Y2, X0, Y0
        if ya <= py <= yb:
            xmin = smin(xmin, px)
            xmax = smax(xmax, px)
        if py != qy:
            for yc in (ya, yb):
                t = (yc - py) / (qy - py)
                if 0.0 <= t <= 1.0:
                    xc = px + t * (qx - px)
                    xmin = smin(xmin, xc)
                    xmax = smax(xmax, xc)
    if xmin > xmax:
        return 1, 0
    i0 = smax(math.floor(xmin / FIX) - 1, b0)  # int64 already: int() would compile an overload
    i1 = smin(math.ceil(xmax / FIX) + 1, b1)
    if i0 > i1:
        return 1, 0
    return (i0 - rx0) >> shift, (i1 - rx0) >> shift


@kernel(cache=True, nogil=True, error_model="numpy", no_cfunc_wrapper=True)
def bin_triangles(status, bbox, sub_start, sub_status, sub_bbox, rx0, ry0, ts, ntx, acc,
                  items, fill, t0, t1, c0, tris, verts, wide):
    """Per-tile lists of setup triangles in submission order, for input triangles t0..t1-1
    (c0 = clipped triangles before t0). fill=False counts per tile into acc (ntiles,);
    fill=True writes items at the cursors acc (advanced). Threads own contiguous triangle
    ranges and cursors that start after all earlier ranges, so order is kept.
    ts must be a power of two.

    Each setup triangle s (an input triangle, or T + j for piece j of a clipped one) goes
    to the tiles its pixel box [b0, b1] × [b2, b3] touches (tiles of 2**shift pixels: box
    offsets from the region corner are >= 0, so a shift is the exact floor division). A
    box at least three tiles wide and high (long thin triangles: the quads of lines) is
    narrowed per row of tiles to the triangle's own x extent in that band (_band_span).
    The body is written out here, not in an inlined helper: a helper taking the tables,
    inlined or not, cost eight atomic reference-count updates a triangle
    (PERFORMANCE.md, Issue 21).

    wide: None when no triangle was clipped and every box is narrower than SMALL pixels
    (setup's widest: so none is narrowed, which needs three tiles), else True. Numba
    prunes the ``wide is not None`` branches before typing, so the None specialization
    has no code for pieces or narrowing: the same bins, less to compile (PERFORMANCE.md,
    cold8)."""
    T = status.shape[0]
    shift = 0
    while (1 << shift) < ts:
        shift += 1
    if (1 << shift) != ts:
        raise ValueError("tile size must be a power of two")
    c = c0
    for t in range(np.uint64(t0), np.uint64(t1)):
        st = status[t]
        if st == 1:  # the triangle itself: one box (j = -1)
            j0, j1 = -1, 0
        elif wide is not None and st == 2:  # its pieces
            j0, j1 = sub_start[c], sub_start[c + 1]
            c += 1
        else:
            continue
        for j in range(j0, j1):
            if j < 0:
                s = np.int64(t)
                b0, b1, b2, b3 = bbox[t, 0], bbox[t, 1], bbox[t, 2], bbox[t, 3]
            elif wide is not None and sub_status[j] == 1:
                s = T + j
                b0, b1, b2, b3 = sub_bbox[j, 0], sub_bbox[j, 1], sub_bbox[j, 2], sub_bbox[j, 3]
            else:
                continue
            tx0 = (b0 - rx0) >> shift
            tx1 = (b1 - rx0) >> shift
            ty0 = (b2 - ry0) >> shift
            ty1 = (b3 - ry0) >> shift
            narrow = tx1 - tx0 >= 2 and ty1 - ty0 >= 2
            X0 = Y0 = X1 = Y1 = X2 = Y2 = 0.0
            if wide is not None and narrow:
                va, vb, vc = tris[s, 0], tris[s, 1], tris[s, 2]
                X0, Y0 = verts[va, V_X], verts[va, V_Y]
                X1, Y1 = verts[vb, V_X], verts[vb, V_Y]
                X2, Y2 = verts[vc, V_X], verts[vc, V_Y]
            for ty in range(ty0, ty1 + 1):
                lo, hi = tx0, tx1
                if wide is not None and narrow:
                    lo, hi = _band_span(ty, X0, Y0, X1, Y1, X2, Y2, b0, b1, b2, b3, rx0, ry0,
                                        shift)
                for tx in range(lo, hi + 1):
                    k = np.uint64(ty * ntx + tx)  # unsigned indices: no wraparound code
                    if fill:
                        items[np.uint64(acc[k])] = s
                    acc[k] += 1


def _w(*shape, dtype=np.float64):
    return warmup.empty(*shape, dtype=dtype, readonly=False)


warmup.example(setup_triangles, lambda: (
    warmup.empty(0, 3, dtype=np.int64), _w(0, 6), _w(0, dtype=np.uint8), warmup.empty(0, 4),
    _w(4, dtype=np.int64), False, False, True, _w(0, dtype=np.int8), _w(0, dtype=np.bool_),
    _w(0, 4, dtype=np.int16), _w(1, dtype=np.int64), 0, 0))
# (as binned() passes them: the region's corner as int64 scalars, no clipped triangle;
# wide as the warm-up helper was told to expect: warmup.front_wide)
warmup.example(bin_triangles, lambda: (
    _w(0, dtype=np.int8), _w(0, 4, dtype=np.int16), _w(1, dtype=np.int64), _w(0, dtype=np.int8),
    _w(0, 4, dtype=np.int16), np.int64(0), np.int64(0), 32, 1, _w(0, dtype=np.int64),
    _w(0, dtype=np.int32), False, 0, 0, 0, warmup.empty(0, 3, dtype=np.int64), _w(0, 6),
    warmup.front_wide()))


@helper
def _zplane(s, tris, verts):
    """Window depth plane of triangle s from its float (unsnapped) window positions, as
    llvmpipe interpolates z: z(i, j) = za + i·zx + j·zy at pixel centre (i+½, j+½)."""
    a, b, c = tris[s, 0], tris[s, 1], tris[s, 2]
    x0, y0, z0 = verts[a, V_XW], verts[a, V_YW], verts[a, V_Z]
    x1, y1, z1 = verts[b, V_XW] - x0, verts[b, V_YW] - y0, verts[b, V_Z] - z0
    x2, y2, z2 = verts[c, V_XW] - x0, verts[c, V_YW] - y0, verts[c, V_Z] - z0
    det = x1 * y2 - x2 * y1
    if det == 0.0:
        return z0, 0.0, 0.0
    zx = (z1 * y2 - z2 * y1) / det
    zy = (x1 * z2 - x2 * z1) / det
    return z0 + (0.5 - x0) * zx + (0.5 - y0) * zy, zx, zy


@helper
def _setup(s, tris, verts):
    """Fixed-point CCW setup of setup triangle s (no arrays returned: that would cost a
    reference count per call).

    Returns (swapped, 2·area in fixed point, X0, Y0, X1, Y1, X2, Y2, z0, z1, z2,
    1/w0, 1/w1, 1/w2, vertex indices a, b, c), vertices 1 and 2 exchanged if the input
    winding is clockwise.
    """
    a, b, c = tris[s, 0], tris[s, 1], tris[s, 2]
    X0, Y0, z0, w0 = verts[a, V_X], verts[a, V_Y], verts[a, V_Z], verts[a, V_INV_W]
    X1, Y1, z1, w1 = verts[b, V_X], verts[b, V_Y], verts[b, V_Z], verts[b, V_INV_W]
    X2, Y2, z2, w2 = verts[c, V_X], verts[c, V_Y], verts[c, V_Z], verts[c, V_INV_W]
    iX0, iY0 = np.int64(X0), np.int64(Y0)
    iX1, iY1 = np.int64(X1), np.int64(Y1)
    iX2, iY2 = np.int64(X2), np.int64(Y2)
    area = (iX1 - iX0) * (iY2 - iY0) - (iX2 - iX0) * (iY1 - iY0)
    swapped = area < 0
    if swapped:
        return (True, -area, iX0, iY0, iX2, iY2, iX1, iY1, z0, z2, z1, w0, w2, w1, a, c, b)
    return (False, area, iX0, iY0, iX1, iY1, iX2, iY2, z0, z1, z2, w0, w1, w2, a, b, c)


@helper
def _clamp_span(A, inv, r, lo, hi):
    """Intersect lo..hi with {i : A·i + r >= 0} (inv = |1/A|), exactly: a float estimate
    of the bound (off by less than one) and one integer correction step either way.

    One compiled function with the arithmetic written out, instead of four (this, a
    lower- and an upper-bound helper, the reciprocal): each costs compile time.
    math.ceil/floor return the same int64 as np.int64(np.ceil()) at less typing cost."""
    if A > 0:  # raise lo to the first i with A·i + r >= 0
        c = math.ceil(-np.float64(r) * inv)
        if c > lo and c <= hi + 1:
            if A * (c - 1) + r >= 0:
                c -= 1
            elif A * c + r < 0:
                c += 1
            return c, hi
        return (lo if c <= lo else hi + 1), hi
    if A < 0:  # lower hi to the last i with A·i + r >= 0
        c = math.floor(np.float64(r) * inv)
        if c < hi and c >= lo - 1:
            if A * (c + 1) + r >= 0:
                c += 1
            elif A * c + r < 0:
                c -= 1
            return lo, c
        return lo, (hi if c >= hi else lo - 1)
    if r < 0:
        return lo, lo - 1
    return lo, hi


@helper
def _tile_rect(k, region, ts, ntx):
    ty = k // ntx
    tx = k - ty * ntx
    x0 = region[0] + tx * ts
    y0 = region[1] + ty * ts
    return x0, smin(x0 + ts, region[2]), y0, smin(y0 + ts, region[3])


@njit(cache=True, inline="always")
def _raster_span(ldepth, lvis, base, x0, lo, hi, zc, zx, zlo, zhi, lt_ok, eq_ok, gt_ok, write,
                 e):
    """Depth-test pixels lo..hi (window x) of one tile row, local row start base; the tile
    buffers are contiguous (a 4 KiB row stride would thrash L1). Winners get entry e.

    The loop runs to a multiple of LANES so LLVM vectorises it with no scalar remainder,
    short spans included; lanes past hi store back what they loaded (buffers are padded).
    A fixed LANES-trip inner loop would not do: it is unrolled first, and the block loop
    is then vectorised across blocks with scatters."""
    p0 = np.uint64(base + lo - x0)  # unsigned: no negative-index wraparound code
    n = np.uint64(hi - lo + 1)
    for u in range((n + np.uint64(LANES - 1)) & ~np.uint64(LANES - 1)):
        z = smin(smax(zc + np.float64(lo + np.int64(u)) * zx, zlo), zhi)
        zf = np.float32(z)
        p = p0 + u
        d = ldepth[p]
        v = lvis[p]  # loaded unconditionally: a select and a masked store, not a branch
        ok = (u < n) & _depth_mask(lt_ok, eq_ok, gt_ok, zf, d)
        lvis[p] = e if ok else v
        ldepth[p] = zf if (ok & write) else d


@njit(cache=True, inline="always")
def coverage_setup(s, tris, verts, x0, x1, y0, y1):
    """What covering setup triangle s in the tile [x0, x1) × [y0, y1) takes: the integer
    edge functions (A, B, C of edges 0, 1, 2; a centre is covered where all three are
    >= 0, the fill rule's bias in C), the depth plane (za, zx, zy) and the pixel rows and
    columns its box spans in the tile (jlo..jhi, ilo..ihi; empty when lo > hi)."""
    (swapped, area, X0, Y0, X1, Y1, X2, Y2, z0, z1, z2, w0, w1, w2,
     a, b, c) = _setup(s, tris, verts)
    A0, B0, C0, _ = _edge(X1, Y1, X2, Y2)
    A1, B1, C1, _ = _edge(X2, Y2, X0, Y0)
    A2, B2, C2, _ = _edge(X0, Y0, X1, Y1)
    za, zx, zy = _zplane(s, tris, verts)
    jlo = smax(y0, (smin(smin(Y0, Y1), Y2) + FIX - 1) >> 8)
    jhi = smin(y1 - 1, smax(smax(Y0, Y1), Y2) >> 8)
    ilo = smax(x0, (smin(smin(X0, X1), X2) + FIX - 1) >> 8)
    ihi = smin(x1 - 1, smax(smax(X0, X1), X2) >> 8)
    return A0, B0, C0, A1, B1, C1, A2, B2, C2, za, zx, zy, jlo, jhi, ilo, ihi


@kernel(cache=True, nogil=True, error_model="numpy", no_cfunc_wrapper=True)
def raster_tiles(tris, verts, tile_start, items, region, ts, ntx, stride,
                 depth, vis, func, write, zlo, zhi, clear, tiles, tile_count, grab, vis_k0,
                 wide):
    """Visibility pass over the tiles listed in tiles: all of them (grab empty: one
    thread's share), or, shared by the threads running it at once, the next GRAB of them
    while any are left (grab (1,) int64: the count taken so far, jit.fetch_add).

    Per tile: triangles in submission order, exact coverage, early depth test. vis is
    tile-major (tile k owns vis[(k − vis_k0)·ts², (k − vis_k0 + 1)·ts²): vis_k0 > 0 for a
    buffer of a few tiles, as lit_bands' band) and gets the bin entry index of the
    last passing fragment (-1 = none); depth (flat H·W, row-major) is updated if write.
    clear >= 0: the depth buffer counts as cleared to that value (np.float32 of it), which
    every listed tile writes, with or without triangles: a separate clear would write the
    buffer once more and this pass read it back. tile_count[k] = pixels written in tile k.
    wide: None when every box is narrower than SMALL pixels (Binned.wide), whose
    specialization has the narrow loop only, the one such boxes take anyway (Numba prunes
    the span loop before typing: PERFORMANCE.md, cold8); else True.
    """
    clearing = clear >= 0.0
    zclear = np.float32(clear)
    lt_ok, eq_ok, gt_ok = (func & 1) != 0, (func & 2) != 0, (func & 4) != 0  # (_depth_mask)
    # LANES of padding: the last block of a span may run past the tile's last pixel
    ldepth = empty(ts * ts + LANES, np.float32)
    lvis = empty(ts * ts + LANES, np.int32)
    nq = tiles.shape[0]
    shared = grab.shape[0] > 0
    # Banded: every tile of full-width rows, depth cleared. A thread takes a band (a row of
    # tiles) at a time and writes its depth into a band buffer (in cache), copied out as
    # one contiguous block: tile by tile, the writes (128 bytes a row, rows 4 KiB apart)
    # ran 3-4x slower than a linear copy (docs/PERFORMANCE.md, fast10k).
    # (whole bands: the listed tiles are ascending and distinct, so a run from a band's
    # first tile of nq tiles, nq a multiple of ntx, is nq / ntx bands)
    banded = (clearing and region[0] == 0 and region[2] == stride and nq > 0
              and tiles[0] % ntx == 0 and nq % ntx == 0 and tiles[nq - 1] - tiles[0] == nq - 1
              and stride * ts <= BAND_MAX)
    step = ntx if banded else GRAB
    band = empty(stride * ts if banded else 0, np.float32)
    dbuf = band if banded else depth  # where tile rows go, row j at (j − row0)·stride
    q0 = fetch_add(grab, step) if shared else 0
    while q0 < nq:
        q1 = smin(q0 + step, nq) if (shared or banded) else nq
        row0 = region[1] + (tiles[q0] // ntx) * ts if banded else 0
        for q in range(q0, q1):
            k = tiles[q]
            e_start = tile_start[k]
            e_end = tile_start[k + 1]
            # _tile_rect written out: the image kernels call it with a read-only region, this
            # kernel with a writable one, so calling it here compiled it twice
            ty = k // ntx
            x0 = region[0] + (k - ty * ntx) * ts
            y0 = region[1] + ty * ts
            x1 = smin(x0 + ts, region[2])
            y1 = smin(y0 + ts, region[3])
            if e_start == e_end:
                tile_count[k] = 0
                if clearing:
                    for j in range(y0, y1):
                        dst = np.uint64((j - row0) * stride + x0)
                        for u in range(np.uint64(x1 - x0)):
                            dbuf[dst + u] = zclear
                continue
            # explicit loops, not slices: slicing costs seconds of compile time
            vbase = (k - vis_k0) * ts * ts
            for p in range(ts * ts):
                lvis[p] = -1
            if clearing:
                for u in range(np.uint64(ts * ts)):
                    ldepth[u] = zclear
            else:
                for j in range(y0, y1):  # unsigned indices: contiguous copies, not gathers
                    src = np.uint64(j * stride + x0)
                    dst = np.uint64((j - y0) * ts)
                    for u in range(np.uint64(x1 - x0)):
                        ldepth[dst + u] = depth[src + u]
            for e in range(e_start, e_end):
                s = items[e]
                (A0, B0, C0, A1, B1, C1, A2, B2, C2, za, zx, zy,
                 jlo, jhi, ilo, ihi) = coverage_setup(s, tris, verts, x0, x1, y0, y1)
                if wide is None or ihi - ilo < SMALL:
                    # narrow box: test every pixel of the row (no divisions), a multiple of
                    # LANES of them as in _raster_span (its lane body written out again: an
                    # inline helper taking the tile buffers made both loops much slower)
                    for j in range(jlo, jhi + 1):
                        r1 = B1 * j + C1
                        r2 = B2 * j + C2
                        zc = za + np.float64(j) * zy
                        e0 = A0 * ilo + B0 * j + C0
                        e1 = A1 * ilo + r1
                        e2 = A2 * ilo + r2
                        p0 = np.uint64((j - y0) * ts + ilo - x0)
                        w = np.uint64(smax(ihi - ilo + 1, 0))
                        for u in range((w + np.uint64(LANES - 1)) & ~np.uint64(LANES - 1)):
                            du = np.int64(u)
                            z = smin(smax(zc + np.float64(ilo + du) * zx, zlo), zhi)
                            zf = np.float32(z)
                            p = p0 + u
                            d = ldepth[p]
                            v = lvis[p]
                            inside = ((e0 + A0 * du) | (e1 + A1 * du) | (e2 + A2 * du)) >= 0
                            ok = (u < w) & inside & _depth_mask(lt_ok, eq_ok, gt_ok, zf, d)
                            lvis[p] = e if ok else v
                            ldepth[p] = zf if (ok & write) else d
                    continue
                # |1/A| for the span estimates (0 when A == 0: that edge needs none), written
                # out rather than a helper: one compiled function less
                v0 = 1.0 / np.float64(abs(A0)) if A0 != 0 else 0.0
                v1 = 1.0 / np.float64(abs(A1)) if A1 != 0 else 0.0
                v2 = 1.0 / np.float64(abs(A2)) if A2 != 0 else 0.0
                for j in range(jlo, jhi + 1):
                    r0 = B0 * j + C0
                    r1 = B1 * j + C1
                    r2 = B2 * j + C2
                    lo, hi = _clamp_span(A0, v0, r0, ilo, ihi)
                    lo, hi = _clamp_span(A1, v1, r1, lo, hi)
                    lo, hi = _clamp_span(A2, v2, r2, lo, hi)
                    if lo > hi:
                        continue
                    zc = za + np.float64(j) * zy
                    _raster_span(ldepth, lvis, (j - y0) * ts, x0, lo, hi, zc, zx, zlo, zhi,
                                 lt_ok, eq_ok, gt_ok, write, e)
            if write or clearing:
                for j in range(y0, y1):
                    src = np.uint64((j - y0) * ts)
                    dst = np.uint64((j - row0) * stride + x0)
                    for u in range(np.uint64(x1 - x0)):
                        dbuf[dst + u] = ldepth[src + u]
            n = 0
            for u in range(np.uint64(ts * ts)):
                e = lvis[u]
                vis[np.uint64(vbase) + u] = e
                n += e >= 0
            tile_count[k] = n
        if banded:  # the band's rows, one contiguous block of the depth buffer
            dst = np.uint64(row0 * stride)
            for u in range(np.uint64((smin(row0 + ts, region[3]) - row0) * stride)):
                depth[dst + u] = band[u]
        q0 = fetch_add(grab, step) if shared else q1


@helper
def _entry_edges(s, tris, verts, tab, le):
    """The columns of tab[le] (see _entry_setup) an image of setup triangle s reads: edge
    terms of edges 1 and 2, 2·area, 1/w per vertex, s itself in column 14 and, in column
    9, 1.0 if setup swapped vertices 1 and 2 else 0.0. Returns the setup's vertex indices."""
    (swapped, area, X0, Y0, X1, Y1, X2, Y2, z0, z1, z2, w0, w1, w2,
     a, b, c) = _setup(s, tris, verts)
    A1, B1, C1, g1 = _edge(X2, Y2, X0, Y0)
    A2, B2, C2, g2 = _edge(X0, Y0, X1, Y1)
    tab[le, E1_A] = A1
    tab[le, E1_B] = B1
    tab[le, E1_C] = C1 + g1
    tab[le, E2_A] = A2
    tab[le, E2_B] = B2
    tab[le, E2_C] = C2 + g2
    tab[le, AREA2] = np.float64(area)
    tab[le, KIND] = KIND_SWAPPED if swapped else KIND_IDENTITY
    tab[le, INV_W] = w0
    tab[le, INV_W + 1] = w1
    tab[le, INV_W + 2] = w2
    tab[le, TRI] = s
    return a, b, c


@helper
def _entry_setup(s, T, V, tris, verts, sweight, sorig, tab, le):
    """Resolve-time constants of setup triangle s into tab[le] (24 float64): edge terms of
    edges 1 and 2, 2·area, depth plane, 1/w per vertex, original triangle, and the
    (3,3) matrix mapping setup-vertex weights to original-vertex weights."""
    a, b, c = _entry_edges(s, tris, verts, tab, le)
    za, zx, zy = _zplane(s, tris, verts)
    tab[le, Z_C] = za
    tab[le, Z_Y] = zy
    tab[le, Z_X] = zx
    _entry_vmap(s, T, V, sweight, sorig, tab, le, a, b, c)


@njit(cache=True, inline="always")
def _entry_vmap(s, T, V, sweight, sorig, tab, le, a, b, c):
    """Entry le's vertex map (tab[le, VMAP:VMAP + 9], see _entry_setup) after _entry_edges
    returned setup vertices a, b, c: the identity or vertices 1 and 2 exchanged for input
    triangle s < T, else clipped sub-triangle s - T's weights (and its TRI and KIND)."""
    if s < T:
        # column 9, the vertex map's kind: 0 identity, 1 swaps vertices 1 and 2, 2 general
        swapped = tab[le, KIND] != KIND_IDENTITY
        for q in range(VMAP, VMAP + 9):
            tab[le, q] = 0.0
        tab[le, VMAP] = 1.0
        if swapped:
            tab[le, VMAP + 5] = 1.0  # setup vertex 1 is original vertex 2
            tab[le, VMAP + 7] = 1.0  # setup vertex 2 is original vertex 1
        else:
            tab[le, VMAP + 4] = 1.0
            tab[le, VMAP + 8] = 1.0
    else:
        tab[le, TRI] = sorig[s - T]
        tab[le, KIND] = KIND_CLIPPED
        for q in range(3):
            tab[le, VMAP + q] = sweight[a - V, q]
            tab[le, VMAP + 3 + q] = sweight[b - V, q]
            tab[le, VMAP + 6 + q] = sweight[c - V, q]


@njit(cache=True, inline="always")
def entry_row(tab, le, fj):
    """Entry le's edge values e1, e2 at x = 0 of row fj and their steps per pixel, 2·area
    and 1/w per setup vertex: what every per-pixel weight of the row needs."""
    return (tab[le, E1_B] * fj + tab[le, E1_C], tab[le, E2_B] * fj + tab[le, E2_C],
            tab[le, E1_A], tab[le, E2_A], tab[le, AREA2],
            tab[le, INV_W], tab[le, INV_W + 1], tab[le, INV_W + 2])


@njit(cache=True, inline="always")
def entry_map(tab, le):
    """Entry le's 3×3 map from setup-vertex weights to original-vertex weights, row-major."""
    return (tab[le, VMAP], tab[le, VMAP + 1], tab[le, VMAP + 2],
            tab[le, VMAP + 3], tab[le, VMAP + 4], tab[le, VMAP + 5],
            tab[le, VMAP + 6], tab[le, VMAP + 7], tab[le, VMAP + 8])


@njit(cache=True, inline="always")
def _resolve_run(tab, le, j, i0, i1, o, pix0, zlo, zhi, out_pixel, out_tri, out_bary, out_depth):
    """Fragments for pixels i0..i1-1 of row j won by the triangle whose constants are tab;
    written from output index o on. Integer edge values are exact in float64 (< 2^53) and
    the depth is computed exactly as in raster_tiles."""
    fj = np.float64(j)
    e1r, e2r, a1, a2, fa, w0, w1, w2 = entry_row(tab, le, fj)
    zc = tab[le, Z_C] + fj * tab[le, Z_Y]
    zx = tab[le, Z_X]
    orig = np.int64(tab[le, TRI])
    m00, m01, m02, m10, m11, m12, m20, m21, m22 = entry_map(tab, le)
    for i in range(i0, i1):
        fi = np.float64(i)
        q = np.uint64(o + i - i0)
        out_pixel[q] = pix0 + i
        out_tri[q] = orig
        out_bary[q, 0], out_bary[q, 1], out_bary[q, 2] = pixel_weights(
            e1r + fi * a1, e2r + fi * a2, fa, w0, w1, w2, m00, m01, m02, m10, m11, m12,
            m20, m21, m22)
        out_depth[q] = smin(smax(zc + fi * zx, zlo), zhi)


@kernel(cache=True, nogil=True, error_model="numpy", no_cfunc_wrapper=True)
def resolve_tiles(T, V, tris, verts, sweight, sorig, tile_start, items, region,
                  ts, ntx, stride, vis, zlo, zhi, tiles, tile_count, tile_offset, max_entries,
                  out_pixel, out_tri, out_bary, out_depth):
    """Compaction of the tiles listed in tiles: for every pixel with a winner, its original
    triangle, perspective-correct barycentrics (P,3) float32 of the original vertices and
    window depth, written from tile_offset[k] on, tile by tile, row by row. Triangle
    constants are computed once per (tile, bin entry) and reused along runs and rows.
    """
    tab = empty((max_entries, ENTRY_COLS), np.float64)
    done = np.zeros(max_entries, np.bool_)
    for q in range(tiles.shape[0]):
        k = tiles[q]
        if tile_count[k] == 0:
            continue
        x0, x1, y0, y1 = _tile_rect(k, region, ts, ntx)
        e_start = tile_start[k]
        ne = tile_start[k + 1] - e_start
        for le in range(ne):
            done[le] = False
        vbase = k * ts * ts
        o = tile_offset[k]
        for j in range(y0, y1):
            base = (j - y0) * ts - x0
            i = x0
            while i < x1:
                e = vis[vbase + base + i]
                if e < 0:
                    i += 1
                    continue
                i_end = i + 1  # a run of pixels won by the same triangle
                while i_end < x1 and vis[vbase + base + i_end] == e:
                    i_end += 1
                le = e - e_start
                if not done[le]:
                    _entry_setup(items[e], T, V, tris, verts, sweight, sorig, tab, le)
                    done[le] = True
                _resolve_run(tab, le, j, i, i_end, o, j * stride, zlo, zhi, out_pixel, out_tri,
                             out_bary, out_depth)
                o += i_end - i
                i = i_end


def _resolve_tiles_example():
    """resolve_tiles' arguments as Visibility.fragments() passes them (the triangles
    read-only, the rest writeable)."""
    i64, i32, f32 = np.int64, np.int32, np.float32

    def e(*shape, dtype=np.float64):
        return warmup.empty(*shape, dtype=dtype, readonly=False)

    return (0, 0, warmup.empty(0, 3, dtype=i64), e(0, 6), e(0, 3), e(0, dtype=i64), e(1, dtype=i64),
            e(0, dtype=i32), e(4, dtype=i64), 32, 1, 1, e(0, dtype=i32), 0.0, 1.0,
            e(0, dtype=i64), e(0, dtype=i64), e(0, dtype=i64), 0, e(0, dtype=i64),
            e(0, dtype=i64), e(0, 3, dtype=f32), e(0, dtype=f32))


warmup.example(resolve_tiles, _resolve_tiles_example)


