"""Homogeneous clipping and the per-vertex viewport transform (Numba kernels).

A vertex is inside when all six plane distances are >= 0, in Mesa's draw-module
order: x <= kx·w, x >= -kx·w, y <= ky·w, y >= -ky·w, near z >= -w, far z <= w.
kx = ky = 1 clips at the viewport as llvmpipe does (measured: its coverage of edges
leaving the viewport matches only when clipped there); the planes keep window
coordinates, and so the fixed-point edge functions, bounded and imply w >= 0, so
clipped geometry never reaches the eye plane. Distances and intersections are
float32, as in Mesa's clipper, so new vertices snap to the same fixed-point grid.

Vertices are snapped the way llvmpipe does it: the viewport transform in float32
(x·(1/w)·scale + translate), minus the 0.5 pixel-centre offset, times 256,
rounded to nearest even. Pixel centre (i, j) is then at (256·i, 256·j).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from phong.pipeline.raster.tables import V_INV_W, V_X, V_XW, V_Y, V_YW, V_Z
from phong.runtime import warmup
from phong.runtime.jit import empty, kernel

SUBPIXEL = 256  # 1/256-pixel vertex grid, as llvmpipe (FIXED_ORDER 8)
MAX_POLY = 12  # a triangle clipped by 6 planes has at most 9 vertices


@njit(cache=True)
def _plane_distance(x, y, z, w, plane, kx, ky):
    """float32 signed distance of a clip-space point to plane 0..5 (>= 0 inside)."""
    x = np.float32(x)
    y = np.float32(y)
    z = np.float32(z)
    w = np.float32(w)
    if plane == 0:
        return np.float32(kx) * w - x
    if plane == 1:
        return x + np.float32(kx) * w
    if plane == 2:
        return np.float32(ky) * w - y
    if plane == 3:
        return y + np.float32(ky) * w
    if plane == 4:
        return z + w
    return w - z


#: the smallest w whose float32 reciprocal is finite (1 / FLT_MAX, rounded up)
_W_MIN = float(np.nextafter(np.float32(1.0) / np.finfo(np.float32).max, np.float32(1.0)))


@kernel(cache=True, nogil=True, error_model="numpy", no_cfunc_wrapper=True)
def transform_vertices(clip, out, outcode, vp, kx, ky, force, start, stop):
    """Clip (N,4) float64 -> out (N,6) float64 [X, Y fixed point as exact floats, z_w, 1/w,
    x_w, y_w float32 window position]
    and outcode (N,) uint8 (bit k set when outside plane k). vp = (sx, tx, sy, ty, sz, tz).
    With force, every vertex is transformed (clipper output); a vertex with w <= 0 gets 1/w = -1.
    Processes vertices start..stop-1 (one thread's share).
    """
    sx = np.float32(vp[0])
    tx = np.float32(vp[1])
    sy = np.float32(vp[2])
    ty = np.float32(vp[3])
    half = np.float32(0.5)
    grid = np.float32(SUBPIXEL)
    one = np.float32(1.0)
    kx32 = np.float32(kx)
    ky32 = np.float32(ky)
    w_min = np.float32(_W_MIN)
    # unsigned: no negative-index wraparound code on the dozen lookups per vertex
    for v in range(np.uint64(start), np.uint64(stop)):
        x = clip[v, 0]
        y = clip[v, 1]
        z = clip[v, 2]
        w = clip[v, 3]
        # the six _plane_distance tests written out (the same float32 operations): a
        # frame without clipping then never compiles that helper
        x32 = np.float32(x)
        y32 = np.float32(y)
        z32 = np.float32(z)
        w32 = np.float32(w)
        kxw = kx32 * w32
        kyw = ky32 * w32
        code = 0
        if kxw - x32 < 0.0:
            code |= 1
        if x32 + kxw < 0.0:
            code |= 2
        if kyw - y32 < 0.0:
            code |= 4
        if y32 + kyw < 0.0:
            code |= 8
        if z32 + w32 < 0.0:
            code |= 16
        if w32 - z32 < 0.0:
            code |= 32
        outcode[v] = code
        if code != 0 and not force:
            out[v, V_X] = 0.0
            out[v, V_Y] = 0.0
            out[v, V_Z] = 0.0
            out[v, V_INV_W] = -1.0
            continue
        if not w32 >= w_min:   # w ≤ 0, or 1/w beyond float32 (llvmpipe's w is float32)
            out[v, V_X] = 0.0
            out[v, V_Y] = 0.0
            out[v, V_Z] = 0.0
            out[v, V_INV_W] = -1.0
            continue
        inv32 = one / np.float32(w)
        xw = np.float32(np.float32(x) * inv32) * sx + tx
        yw = np.float32(np.float32(y) * inv32) * sy + ty
        out[v, V_X] = np.rint(np.float32(xw - half) * grid)
        out[v, V_Y] = np.rint(np.float32(yw - half) * grid)
        out[v, V_XW] = xw
        out[v, V_YW] = yw
        out[v, V_Z] = (z / w) * vp[4] + vp[5]
        out[v, V_INV_W] = 1.0 / w


def _transform_example():
    """transform_vertices' arguments as binned() passes them (the clip array read-only)."""
    def w(*shape, dtype=np.float64):
        return warmup.empty(*shape, dtype=dtype, readonly=False)

    return (warmup.empty(0, 4), w(0, 6), w(0, dtype=np.uint8), w(6), 1.0, 1.0, False, 0, 0)


warmup.example(transform_vertices, _transform_example)


@kernel(cache=True, nogil=True, error_model="numpy", no_cfunc_wrapper=True)
def clip_triangles(clip, tris, ids, kx, ky, out_clip, out_weight, out_tris, out_orig, sub_start):
    """Sutherland-Hodgman against the six planes for triangles ids (n,) ascending.

    Writes clipped vertices out_clip (n·9,4) with weights out_weight (n·9,3) of the
    original triangle's vertices, fan triangles out_tris (n·7,3) into those vertices,
    out_orig (n·7,) original triangle index, and sub_start (n+1,) CSR offsets.
    Returns (vertex count, triangle count). Intersections are computed from the
    inside vertex toward the outside one, so a shared edge clips identically in
    both of its triangles (no cracks).
    """
    poly = empty((2, MAX_POLY, 7), np.float64)
    nv_out = 0
    nt_out = 0
    for c in range(ids.shape[0]):
        t = ids[c]
        sub_start[c] = nt_out
        mask = 0
        for k in range(3):
            v = tris[t, k]
            for q in range(4):
                poly[0, k, q] = np.float32(clip[v, q])
            for q in range(3):
                poly[0, k, 4 + q] = 1.0 if q == k else 0.0
            for plane in range(6):
                if _plane_distance(clip[v, 0], clip[v, 1], clip[v, 2], clip[v, 3], plane,
                                   kx, ky) < 0:
                    mask |= 1 << plane
        cur = 0
        nv = 3
        for plane in range(6):
            if not (mask >> plane) & 1:
                continue  # as Mesa: only planes some original vertex is outside of
            nxt = 1 - cur
            m = 0
            for k in range(nv):
                k2 = k + 1 if k + 1 < nv else 0
                da = _plane_distance(poly[cur, k, 0], poly[cur, k, 1], poly[cur, k, 2],
                                     poly[cur, k, 3], plane, kx, ky)
                db = _plane_distance(poly[cur, k2, 0], poly[cur, k2, 1], poly[cur, k2, 2],
                                     poly[cur, k2, 3], plane, kx, ky)
                if da >= 0:
                    for q in range(7):
                        poly[nxt, m, q] = poly[cur, k, q]
                    m += 1
                if (da >= 0) != (db >= 0):
                    # new = out + t·(in - out), t = d_out / (d_out - d_in), float32 positions
                    if da >= 0:
                        ki, ko, di, do = k, k2, da, db
                    else:
                        ki, ko, di, do = k2, k, db, da
                    tt = do / (do - di)
                    for q in range(4):
                        a = np.float32(poly[cur, ko, q])
                        poly[nxt, m, q] = a + tt * (np.float32(poly[cur, ki, q]) - a)
                    for q in range(4, 7):
                        a = poly[cur, ko, q]
                        poly[nxt, m, q] = a + np.float64(tt) * (poly[cur, ki, q] - a)
                    m += 1
            cur = nxt
            nv = m
            if nv < 3:
                break
        if nv < 3:
            continue
        base = nv_out
        for k in range(nv):
            for q in range(4):
                out_clip[nv_out, q] = poly[cur, k, q]
            for q in range(3):
                out_weight[nv_out, q] = poly[cur, k, 4 + q]
            nv_out += 1
        for k in range(1, nv - 1):
            out_tris[nt_out, 0] = base
            out_tris[nt_out, 1] = base + k
            out_tris[nt_out, 2] = base + k + 1
            out_orig[nt_out] = t
            nt_out += 1
    sub_start[ids.shape[0]] = nt_out
    return nv_out, nt_out
