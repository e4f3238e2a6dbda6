"""Points and lines drawn directly: llvmpipe's quads (raster.lines) set up and rasterized
by Numba kernels, with no per-primitive NumPy arrays and no tiles (GL 2.1 §3.4-§3.5).

The result is, bit for bit, what :func:`phong.pipeline.raster.lines.lines` /
:func:`~phong.pipeline.raster.lines.points` followed by the triangle rasterizer
(:func:`phong.pipeline.raster.core.rasterize` with their guard band and depth frames) and
the visibility path's colour resolve give: the same float32 / float64 operations in the
same order, per primitive (the quad's corners taken through clip space and the vertex
transform as the rasterizer takes them, the same edge functions, depth planes and
perspective-correct weights). Written for plain aliased points and lines (no stipple, no
smoothing, no user clip planes, no polygon offset) on the visibility path: the caller
(phong.gl) sends everything else the general way.

Two stages: :func:`setup_lines` / :func:`setup_points` (independent per primitive, split
over threads) write each primitive's quad — fixed-point corners, 1/w, the share of the
second vertex, the depth coefficients — or mark it dropped (or UNSUPPORTED: a corner the
rasterizer would clip, which the caller then draws the general way); :func:`draw_quads`
then sets up the quads' triangles and rasterizes them in submission order into the depth
and colour buffers, split over threads by bands of rows (each thread owns its pixels and
meets each pixel's fragments in submission order).
"""

from __future__ import annotations

import math

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.core import cgutils
from numba.extending import intrinsic

from phong.pipeline.pixel import clamp01, lerp3, pixel_weights
from phong.pipeline.raster._kernels import _clamp_span, _depth_mask, _depth_pass, _edge
from phong.runtime.jit import f32_bits, f32_of_bits, fetch_add, helper, smax, smin
from phong.runtime.prefetch import prefetch1, prefetch2
from phong.runtime.threads import n_threads, ranges, run_parts, run_shared

__all__ = ["setup_lines", "setup_points", "draw_quads", "run_setup", "run_draw",
           "setup_points1", "write_fragments", "unit_point", "exact_window", "bin_bands",
           "draw_band", "setup_lines_shared", "run_setup_lines",
           "QI_COLS", "QF_COLS", "DRAWN", "DROPPED", "UNSUPPORTED"]

FIX = 256
SMALL = 16                # boxes narrower than this: every pixel tested (raster_tiles' rule)
# status of a primitive after setup
DROPPED, DRAWN, UNSUPPORTED = 0, 1, 2


@helper
def _iround(f):
    """Mesa's util_iround of a float32 (halves away from zero), as int64."""
    half = np.float32(0.5)
    if f >= np.float32(0.0):
        return np.int64(np.float32(f + half))
    return np.int64(np.float32(f - half))


@helper
def _snap(v):
    """llvmpipe's subpixel_snap: util_iround(256·v) in float32."""
    return _iround(np.float32(np.float32(FIX) * v))


@helper
def _frac_half(v):
    """v − floor(v) − ½ in float32 (v float32)."""
    return np.float32(np.float32(v - np.floor(v)) - np.float32(0.5))


@helper
def _fma32(a, b, c):
    """float32 a·b + c rounded once (raster.lines._fma32)."""
    return np.float32(np.float64(a) * np.float64(b) + np.float64(c))


@helper
def _window(x, y, z, w, sx, tx, sy, ty, sz, tz, clipper):
    """raster.lines.window_positions of one clip-space point (float32 x, y, z, w values):
    float32 window x, y, z, 1/w (float64 of the float32 w) and the float32 1/w."""
    inv = np.float32(1.0) / w
    nx = np.float32(x * inv)
    ny = np.float32(y * inv)
    nz = np.float32(z * inv)
    if clipper:
        return (np.float32(np.float32(nx * sx) + tx), np.float32(np.float32(ny * sy) + ty),
                np.float32(np.float32(nz * sz) + tz), 1.0 / np.float64(w), inv)
    return (_fma32(nx, sx, tx), _fma32(ny, sy, ty), _fma32(nz, sz, tz), 1.0 / np.float64(w),
            inv)


@helper
def _corner(X, Y, w, w32, inv32, cv, guard):
    """A quad corner taken as the triangle rasterizer takes it: raster.lines.corners_to_clip
    (fixed-point X, Y; w = 1/q of its 1/w q, w32 = float32(w), inv32 = 1/w32) then
    transform_vertices. Returns (X, Y, ok): ok False where the rasterizer would clip it
    (outside its guard band, or w ≤ 0). The corner's clip z, z_c·w with |z_c| ≤ 1, is
    inside the near and far planes in float32 too (and its window z is the depth
    frame's): not computed."""
    vx, vy, kx, ky = cv[0], cv[1], cv[2], cv[3]
    xn = (np.float64(X) * (1.0 / FIX) + 0.5 - vx) * kx - 1.0
    yn = (np.float64(Y) * (1.0 / FIX) + 0.5 - vy) * ky - 1.0
    # transform_vertices (phong.pipeline.raster._clip), with the guard band's planes
    x32, y32 = np.float32(xn * w), np.float32(yn * w)
    kxw = np.float32(guard[0]) * w32
    kyw = np.float32(guard[1]) * w32
    ok = not (kxw - x32 < 0.0 or x32 + kxw < 0.0 or kyw - y32 < 0.0 or y32 + kyw < 0.0
              or w <= 0.0)
    sx, tx, sy, ty = np.float32(guard[2]), np.float32(guard[3]), np.float32(guard[4]), np.float32(guard[5])
    xw = np.float32(np.float32(x32 * inv32) * sx) + tx
    yw = np.float32(np.float32(y32 * inv32) * sy) + ty
    Xr = np.rint(np.float32(np.float32(xw - np.float32(0.5)) * np.float32(FIX)))
    Yr = np.rint(np.float32(np.float32(yw - np.float32(0.5)) * np.float32(FIX)))
    return np.int64(Xr), np.int64(Yr), ok


@helper
def _coef(a1, a2, ddx, ddy, ooa, x1h, y1h):
    """lp_setup_line.c's linear_coef of one attribute (float32): the plane a0 + dadx·i +
    dady·j through a1 at v1 (x1h = x1 − ½, y1h = y1 − ½), its gradient along the major axis
    only (raster.lines.line_color_planes)."""
    da = np.float32(a1 - a2)
    dadx = np.float32(np.float32(da * ddx) * ooa)
    dady = np.float32(np.float32(da * ddy) * ooa)
    a0 = np.float32(a1 - np.float32(np.float32(dadx * x1h) + np.float32(dady * y1h)))
    return a0, dadx, dady


@helper
def _at(a0, dadx, dady, fi, fj):
    """A plane at pixel (i, j) (float32 values): fma(dady, j, fma(dadx, i, a0)) in float32
    (the fragment shader's fmuladd chain, raster.lines.plane_at)."""
    return _fma32(dady, fj, _fma32(dadx, fi, a0))


@njit(cache=True, inline="always")
def _store(l, cX, cY, a0, gx, gy, H, qi, qf):
    """Quad l's corners and depth coefficients into its records (qi: X, Y, the rows its
    box spans; qf: 1/w and weights are written by the caller); False when the box misses
    the framebuffer's rows."""
    ymin = smin(smin(cY[0], cY[1]), smin(cY[2], cY[3]))
    ymax = smax(smax(cY[0], cY[1]), smax(cY[2], cY[3]))
    ylo = smax((ymin + FIX - 1) >> 8, 0)
    yhi = smin(ymax >> 8, H - 1)
    for k in range(4):
        qi[l, k] = cX[k]
        qi[l, 4 + k] = cY[k]
    qi[l, 8] = ylo
    qi[l, 9] = yhi
    qf[l, 8] = a0
    qf[l, 9] = gx
    qf[l, 10] = gy
    return ylo <= yhi


@helper
def _sign(v):
    return v >= np.float32(0.0)


@njit(cache=True, nogil=True, error_model="numpy")
def setup_lines(clip, seg, width, wv, cv, guard, exact, H, status, qi, qf, start, stop):
    """Segments seg[start:stop] (L, 2) of clip-space vertices clip (N, 4) (float32 values)
    as raster.lines.lines(…, planes=None, stipple=None, smooth=False) sets them up:
    status (L,) DROPPED / DRAWN / UNSUPPORTED, and the quad records qi (L, QI_COLS) int32
    (corners X, Y fixed point, rows spanned) and qf (L, QF_COLS) float64 (corners' 1/w and
    share of the second vertex, llvmpipe's depth coefficients a0, dadx, dady). wv:
    window_positions' float32 (sx, tx, sy, ty, sz, tz); cv, guard: _corner's; exact:
    [flag, X, Y bounds] of the corners that keep their coordinates through _corner
    (exact_corners), or flag 0."""
    fast = exact[0] != 0.0
    xlo, xhi, ylo, yhi = exact[1], exact[2], exact[3], exact[4]
    half = np.float32(0.5)
    zero32 = np.float32(0.0)
    one32 = np.float32(1.0)
    fw = _iround(np.float32(max(1.0, width))) * FIX
    h = fw // 2
    sx, tx, sy, ty = np.float32(wv[0]), np.float32(wv[1]), np.float32(wv[2]), np.float32(wv[3])
    sz, tz = np.float32(wv[4]), np.float32(wv[5])
    cX = np.empty(4, np.int64)
    cY = np.empty(4, np.int64)
    for l in range(start, stop):
        status[l] = DROPPED
        ia, ib = seg[l, 0], seg[l, 1]
        finite = True
        for c in range(4):
            if not (math.isfinite(clip[ia, c]) and math.isfinite(clip[ib, c])):
                finite = False
        if not finite:
            continue
        # clip_segments: the view volume's planes, float32 distances
        a0_, a1_, a2_, a3_ = (np.float32(clip[ia, 0]), np.float32(clip[ia, 1]),
                              np.float32(clip[ia, 2]), np.float32(clip[ia, 3]))
        b0_, b1_, b2_, b3_ = (np.float32(clip[ib, 0]), np.float32(clip[ib, 1]),
                              np.float32(clip[ib, 2]), np.float32(clip[ib, 3]))
        t0 = zero32
        t1 = zero32
        out_a = False
        out_b = False
        both_out = False
        for k in range(6):
            if k == 0:
                da, db = a3_ - a0_, b3_ - b0_
            elif k == 1:
                da, db = a0_ + a3_, b0_ + b3_
            elif k == 2:
                da, db = a3_ - a1_, b3_ - b1_
            elif k == 3:
                da, db = a1_ + a3_, b1_ + b3_
            elif k == 4:
                da, db = a2_ + a3_, b2_ + b3_
            else:
                da, db = a3_ - a2_, b3_ - b2_
            if da < zero32 and db < zero32:
                both_out = True   # the clipmasks share a plane: rejected (draw_pipe_clip)
            if da < zero32:
                out_a = True
                v = np.float32(da / np.float32(da - db))
                if not math.isnan(t0) and (v > t0 or math.isnan(v)):
                    t0 = v
            if db < zero32:
                out_b = True
                v = np.float32(db / np.float32(db - da))
                if not math.isnan(t1) and (v > t1 or math.isnan(v)):
                    t1 = v
        if (both_out or np.float32(t0 + t1) >= one32 or not math.isfinite(t0)
                or not math.isfinite(t1)):
            continue
        if out_a:
            ca0 = np.float32(a0_ + np.float32(t0 * np.float32(b0_ - a0_)))
            ca1 = np.float32(a1_ + np.float32(t0 * np.float32(b1_ - a1_)))
            ca2 = np.float32(a2_ + np.float32(t0 * np.float32(b2_ - a2_)))
            ca3 = np.float32(a3_ + np.float32(t0 * np.float32(b3_ - a3_)))
        else:
            ca0, ca1, ca2, ca3 = a0_, a1_, a2_, a3_
        if out_b:
            cb0 = np.float32(b0_ + np.float32(t1 * np.float32(a0_ - b0_)))
            cb1 = np.float32(b1_ + np.float32(t1 * np.float32(a1_ - b1_)))
            cb2 = np.float32(b2_ + np.float32(t1 * np.float32(a2_ - b2_)))
            cb3 = np.float32(b3_ + np.float32(t1 * np.float32(a3_ - b3_)))
        else:
            cb0, cb1, cb2, cb3 = b0_, b1_, b2_, b3_
        x1, y1, z1, q1, inv1 = _window(ca0, ca1, ca2, ca3, sx, tx, sy, ty, sz, tz, out_a)
        x2, y2, z2, q2, inv2 = _window(cb0, cb1, cb2, cb3, sx, tx, sy, ty, sz, tz, out_b)
        # line_quads
        dx = np.float32(x1 - x2)
        dy = np.float32(y1 - y2)
        if np.float32(np.float32(dx * dx) + np.float32(dy * dy)) == zero32:
            continue
        x1d, y1d = _frac_half(x1), _frac_half(y1)
        x2d, y2d = _frac_half(x2), _frac_half(y2)
        xmaj = abs(dx) >= abs(dy)
        # the slope along the major axis only (the other is not used)
        dydx = np.float32(dy / dx) if xmaj and dx != zero32 else zero32
        dxdy = np.float32(dx / dy) if not xmaj and dy != zero32 else zero32
        if xmaj:
            y2dx = half if (y2d == -half and dy < zero32) else y2d
            i1 = np.float32(np.float32(y1 - np.floor(y1)) + np.float32(x1d * dydx))
            i2 = np.float32(np.float32(y2 - np.floor(y2)) + np.float32(x2d * dydx))
            if np.float32(abs(x1d) + abs(y1d)) < half:
                start_ = True
            elif _sign(x1d) == _sign(-dx):
                start_ = False
            elif _sign(-y1d) != _sign(dy):
                start_ = True
            else:
                start_ = (i1 < one32) and (i1 > zero32)
            if np.float32(abs(x2d) + abs(y2dx)) < half:
                end_ = False
            elif _sign(x2d) != _sign(-dx):
                end_ = False
            elif _sign(-y2dx) == _sign(dy):
                end_ = True
            else:
                end_ = (i2 < one32) and (i2 > zero32)
        else:
            x2dy = half if (x2d == -half and dx < zero32) else x2d
            i1 = np.float32(np.float32(x1 - np.floor(x1)) + np.float32(y1d * dxdy))
            i2 = np.float32(np.float32(x2 - np.floor(x2)) + np.float32(y2d * dxdy))
            if np.float32(abs(x1d) + abs(y1d)) < half:
                start_ = True
            elif _sign(-y1d) == _sign(dy):
                start_ = False
            elif _sign(x1d) != _sign(-dx):
                start_ = True
            else:
                start_ = (i1 < one32) and (i1 > zero32)
            if np.float32(abs(x2dy) + abs(y2d)) < half:
                end_ = False
            elif _sign(-y2d) != _sign(dy):
                end_ = False
            elif _sign(x2dy) == _sign(-dx):
                end_ = True
            else:
                end_ = (i2 < one32) and (i2 >= zero32)
        if xmaj:
            sw = dx < zero32
            wds = _sign(-x1d) != _sign(dx)
            wde = (_sign(x2d) == _sign(-dx)) or (x2d == zero32)
            fix_s, fix_e = wds != start_, wde != end_
            xo_s = np.float32(-x1d - half) if sw else np.float32(-x1d + half)
            xo_e = np.float32(-x2d - half) if sw else np.float32(-x2d + half)
            if sw:
                off_a = xo_e if fix_e else zero32
                off_b = xo_s if fix_s else zero32
            else:
                off_a = xo_s if fix_s else zero32
                off_b = xo_e if fix_e else zero32
            off_ax, off_ay = off_a, np.float32(off_a * dydx)
            off_bx, off_by = off_b, np.float32(off_b * dydx)
        else:
            sw = dy > zero32
            wds = _sign(y1d) == _sign(dy)
            wde = (_sign(-y2d) == _sign(dy)) or (y2d == zero32)
            fix_s, fix_e = wds != start_, wde != end_
            yo_s = np.float32(-y1d + half) if sw else np.float32(-y1d - half)
            yo_e = np.float32(-y2d + half) if sw else np.float32(-y2d - half)
            if sw:
                off_a = yo_e if fix_e else zero32
                off_b = yo_s if fix_s else zero32
            else:
                off_a = yo_s if fix_s else zero32
                off_b = yo_e if fix_e else zero32
            off_ax, off_ay = np.float32(off_a * dxdy), off_a
            off_bx, off_by = np.float32(off_b * dxdy), off_b
        if sw:
            ax, ay, bx, by = x2, y2, x1, y1
        else:
            ax, ay, bx, by = x1, y1, x2, y2
        Xa = _snap(np.float32(np.float32(ax + off_ax) - half))
        Ya = _snap(np.float32(np.float32(ay + off_ay) - half))
        Xb = _snap(np.float32(np.float32(bx + off_bx) - half))
        Yb = _snap(np.float32(np.float32(by + off_by) - half))
        if not (Xa > Xb if xmaj else Ya < Yb):
            continue
        hx = 0 if xmaj else h
        hy = h if xmaj else 0
        # line_depth_planes (the depth coefficients, float32)
        ooa = np.float32(one32 / np.float32(np.float32(dx * dx) + np.float32(dy * dy)))
        if xmaj:
            ddx = np.float32(dx * np.float32(one32 + np.float32(dydx * dydx)))
            ddy = zero32
        else:
            ddx = zero32
            ddy = np.float32(dy * np.float32(one32 + np.float32(dxdy * dxdy)))
        dz = np.float32(z1 - z2)
        dadx = np.float32(np.float32(dz * ddx) * ooa)
        dady = np.float32(np.float32(dz * ddy) * ooa)
        a0 = np.float32(z1 - np.float32(np.float32(dadx * np.float32(x1 - half))
                                        + np.float32(dady * np.float32(y1 - half))))
        fx1, fy1 = np.float64(x1), np.float64(y1)
        ddx64 = np.float64(np.float32(x2 - x1))
        ddy64 = np.float64(np.float32(y2 - y1))
        # corners 0, 3 lie across the line from end a, 1, 2 from end b: the same share
        # of the second vertex and 1/w (u runs along the major axis only)
        if xmaj:
            ua = (np.float64(Xa) / FIX + 0.5 - fx1) / ddx64
            ub = (np.float64(Xb) / FIX + 0.5 - fx1) / ddx64
        else:
            ua = (np.float64(Ya) / FIX + 0.5 - fy1) / ddy64
            ub = (np.float64(Yb) / FIX + 0.5 - fy1) / ddy64
        qa = q1 + ua * (q2 - q1)
        qb = q1 + ub * (q2 - q1)
        # the colour planes' inputs (line_color_planes): v1's window x, y, the gradient
        # factors, the float32 1/w of both ends, the clipper's t of each end (0: kept)
        qf[l, 0] = x1
        qf[l, 1] = y1
        qf[l, 2] = ddx
        qf[l, 3] = ddy
        qf[l, 4] = ooa
        qf[l, 5] = inv1   # one32 / ca3, one32 / cb3 (_window's)
        qf[l, 6] = inv2
        qf[l, 7] = t0 if out_a else zero32
        qf[l, 11] = t1 if out_b else zero32
        ok = True
        for k in range(4):
            if k == 0:
                X, Y = Xa - hx, Ya - hy
            elif k == 1:
                X, Y = Xb - hx, Yb - hy
            elif k == 2:
                X, Y = Xb + hx, Yb + hy
            else:
                X, Y = Xa + hx, Ya + hy
            end_a = k == 0 or k == 3
            q = qa if end_a else qb   # the corner's 1/w; its w is 1 / q
            # (a q in [1 / Q_MAX, Q_MAX] has its w in [W_MIN, W_MAX]: no division needed)
            if (fast and X >= xlo and X <= xhi and Y >= ylo and Y <= yhi
                    and ((q >= 1.0 / Q_MAX and q <= Q_MAX)
                         or (1.0 / q >= W_MIN and 1.0 / q <= W_MAX))):
                Xr, Yr = X, Y   # _corner's round trip is the identity here
            else:
                w = 1.0 / q
                w32 = np.float32(w)
                Xr, Yr, good = _corner(X, Y, w, w32, np.float32(1.0) / w32, cv, guard)
                ok = ok and good
            cX[k] = Xr
            cY[k] = Yr
        if not ok:
            status[l] = UNSUPPORTED
            continue
        status[l] = DRAWN if _store(l, cX, cY, np.float64(a0), np.float64(dadx),
                                    np.float64(dady), H, qi, qf) else DROPPED


@njit(cache=True, nogil=True, error_model="numpy")
def setup_points(clip, size, wv, cv, guard, H, status, qi, qf, start, stop):
    """Points at clip[start:stop] as raster.lines.points(…, planes=None, smooth=False)
    sets them up (setup_lines' outputs; dadx = dady = 0)."""
    fw = max(FIX, (_snap(np.float32(size)) + FIX // 2 - 1) & ~(FIX - 1))
    iw = fw // FIX
    sx, tx, sy, ty = np.float32(wv[0]), np.float32(wv[1]), np.float32(wv[2]), np.float32(wv[3])
    sz, tz = np.float32(wv[4]), np.float32(wv[5])
    zero32 = np.float32(0.0)
    cX = np.empty(4, np.int64)
    cY = np.empty(4, np.int64)
    for p in range(start, stop):
        status[p] = DROPPED
        finite = True
        for c in range(4):
            if not math.isfinite(clip[p, c]):
                finite = False
        if not finite:
            continue
        x_, y_, z_, w_ = (np.float32(clip[p, 0]), np.float32(clip[p, 1]),
                          np.float32(clip[p, 2]), np.float32(clip[p, 3]))
        if (w_ - x_ < zero32 or x_ + w_ < zero32 or w_ - y_ < zero32 or y_ + w_ < zero32
                or z_ + w_ < zero32 or w_ - z_ < zero32):
            continue
        x, y, z, q, _ = _window(x_, y_, z_, w_, sx, tx, sy, ty, sz, tz, False)
        x0, y0 = _snap(x), _snap(y)
        if iw == 1:
            bx, by = x0 >> 8, y0 >> 8
        elif iw & 1:
            bx, by = (x0 >> 8) - (iw - 1) // 2, (y0 >> 8) - (iw - 1) // 2
        else:
            bx, by = ((x0 + 128) >> 8) - iw // 2, ((y0 + 128) >> 8) - iw // 2
        lo_x, hi_x = bx * FIX - 128, (bx + iw) * FIX - 128
        lo_y, hi_y = by * FIX - 128, (by + iw) * FIX - 128
        ok = True
        w = 1.0 / q          # the four corners share 1/w
        w32 = np.float32(w)
        inv32 = np.float32(1.0) / w32
        iwq = 1.0 / w
        for k in range(4):
            X = lo_x if (k == 0 or k == 3) else hi_x
            Y = lo_y if k < 2 else hi_y
            Xr, Yr, good = _corner(X, Y, w, w32, inv32, cv, guard)
            ok = ok and good
            cX[k] = Xr
            cY[k] = Yr
            qf[p, k] = iwq
            qf[p, 4 + k] = 0.0
        if not ok:
            status[p] = UNSUPPORTED
            continue
        status[p] = DRAWN if _store(p, cX, cY, np.float64(z), 0.0, 0.0, H, qi, qf) else DROPPED


# The round trip of a corner through clip space (_corner) returns its fixed-point X, Y
# unchanged when every window coordinate is within ±EXACT_SPAN, the viewport at most
# EXACT_VIEWPORT wide and high, and the corner's w in [W_MIN, W_MAX] (docs/PERFORMANCE.md,
# "Points and lines, round 4": its float32 error stays below ½ of a 1/256 pixel, so rint
# recovers the integer): the fast kernels skip it there.
EXACT_SPAN, EXACT_VIEWPORT = 8192.0, 4096
W_MIN, W_MAX = 2.0 ** -60, 2.0 ** 60
Q_MAX = 2.0 ** 59   # 1 / q of a q in [2^-59, 2^59] is in [W_MIN, W_MAX] (rounding is monotone)


def exact_window(viewport, reach: float) -> bool:
    """Corners up to ``reach`` pixels beyond the viewport keep their X, Y through _corner."""
    vx, vy, vw, vh = (float(v) for v in viewport)
    return (vw <= EXACT_VIEWPORT and vh <= EXACT_VIEWPORT
            and max(abs(vx), abs(vx + vw)) + reach <= EXACT_SPAN
            and max(abs(vy), abs(vy + vh)) + reach <= EXACT_SPAN)


def exact_corners(viewport, guard_band: float) -> np.ndarray:
    """setup_lines' ``exact``: [1, X lo, X hi, Y lo, Y hi] (fixed point, window − ½) of the
    corners at least a pixel inside the guard band (so _corner would keep them: inside,
    and their x, y in clip space far from its planes), when the whole band is within
    exact_window; else [0, …]."""
    vx, vy, vw, vh = (float(v) for v in viewport)
    if not exact_window(viewport, guard_band + 1.0):
        return np.zeros(5)
    g = guard_band - 1.0
    return np.array([1.0, math.ceil((vx - g - 0.5) * FIX), math.floor((vx + vw + g - 0.5) * FIX),
                     math.ceil((vy - g - 0.5) * FIX), math.floor((vy + vh + g - 0.5) * FIX)])


@njit(cache=True, nogil=True, error_model="numpy")
def unit_point():
    """The triangle of a size-1 point's quad that covers its pixel, as draw_quads finds it:
    (t, e1, e2, 2·area, swapped) at the pixel. The quad is the pixel's square of side 256
    around its centre for every point; edge values at the centre are translation
    invariant (integers), so these are the same for all points."""
    X = np.array([-128, 128, 128, -128], np.int64)
    Y = np.array([-128, -128, 128, 128], np.int64)
    for t in range(2):
        c1 = 2 if t == 0 else 3
        c2 = 1 if t == 0 else 2
        (drawn, bx0, bx1, by0, by1, A0, B0, C0, A1, B1, C1, g1, A2, B2, C2, g2,
         za, zx, zy, w0, w1, w2, swapped, fa) = _tri(
            t, X[0], Y[0], X[c1], Y[c1], X[c2], Y[c2], 1.0, 1.0, 1.0, 0.5, 0.0, 0.0, 1.0, 1, 1)
        if drawn and C0 >= 0 and C1 >= 0 and C2 >= 0:
            return t, np.float64(C1 + g1), np.float64(C2 + g2), fa, swapped
    return -1, 0.0, 0.0, 0.0, False


@njit(cache=True, nogil=True, error_model="numpy")
def setup_points1(clip, wv, W, H, prim, sec, nsec, flat, zlo, zhi, e1, e2, fa, swapped,
                  pix, zs, rgba, start, stop):
    """Size-1 points clip[start:stop] whose corners keep their coordinates (exact_window;
    the caller checked): each one's pixel pix (−1: none), depth zs and colour rgba as
    setup_points + draw_quads compute them, without the quad. The caller checked that no
    point's w is in (0, W_MIN) or above W_MAX (points_exact)."""
    sx, tx, sy, ty = np.float32(wv[0]), np.float32(wv[1]), np.float32(wv[2]), np.float32(wv[3])
    sz, tz = np.float32(wv[4]), np.float32(wv[5])
    zero32 = np.float32(0.0)
    m12 = 1.0 if swapped else 0.0
    m11 = 0.0 if swapped else 1.0
    for p in range(start, stop):
        pix[p] = -1
        finite = True
        for c in range(4):
            if not math.isfinite(clip[p, c]):
                finite = False
        if not finite:
            continue
        x_, y_, z_, w_ = (np.float32(clip[p, 0]), np.float32(clip[p, 1]),
                          np.float32(clip[p, 2]), np.float32(clip[p, 3]))
        if (w_ - x_ < zero32 or x_ + w_ < zero32 or w_ - y_ < zero32 or y_ + w_ < zero32
                or z_ + w_ < zero32 or w_ - z_ < zero32):
            continue
        x, y, z, q, _ = _window(x_, y_, z_, w_, sx, tx, sy, ty, sz, tz, False)
        bx, by = _snap(x) >> 8, _snap(y) >> 8
        if bx < 0 or bx >= W or by < 0 or by >= H:
            continue
        # draw_quads' depth: the constant plane za = a0, zx = zy = −0.0
        zc = np.float64(z) + np.float64(by) * -0.0
        zs[p] = np.float32(smin(smax(zc + np.float64(bx) * -0.0, zlo), zhi))
        pix[p] = by * W + bx
        if flat:
            for c in range(4):
                v = np.float32(prim[p, c])
                if nsec:
                    v = np.float32(v + np.float32(sec[p, c]))
                rgba[p, c] = clamp01(v)
            continue
        iwq = 1.0 / (1.0 / q)   # the corners' 1/w as setup_points stores it
        b0, b1, b2 = pixel_weights(e1, e2, fa, iwq, iwq, iwq, 1.0, 0.0, 0.0, 0.0, m11, m12,
                                   0.0, m12, m11)
        for c in range(4):
            a = np.float32(prim[p, c])
            v = lerp3(b0, b1, b2, a, a, a)
            if nsec:
                a = np.float32(sec[p, c])
                v = np.float32(v + lerp3(b0, b1, b2, a, a, a))
            rgba[p, c] = clamp01(v)


@njit(cache=True, nogil=True, error_model="numpy")
def write_fragments(pix, zs, rgba, depth, color, func, write):
    """The fragments (pixel, depth, colour) in order through the depth test into depth
    (H·W,) and color (H·W, 4); a pixel −1 is none."""
    for f in range(pix.shape[0]):
        p = pix[f]
        if p < 0:
            continue
        zf = zs[f]
        if not _depth_pass(func, zf, depth[p]):
            continue
        if write:
            depth[p] = zf
        for c in range(4):
            color[p, c] = rgba[f, c]


MIN_SHARE = 16384   # primitives per thread below which one thread sets them all up
SETUP_CHUNK = 4096  # segments setup_lines_shared's threads take at a time


def run_setup(kernel, n: int, args: tuple) -> None:
    """kernel(*args, start, stop) over 0..n-1, split over the raster's threads."""
    run_parts(kernel, [(*args, a, b) for a, b in ranges(n, min(n_threads(), n // MIN_SHARE + 1))])


@njit(cache=True, nogil=True, error_model="numpy")
def setup_lines_shared(clip, seg, width, wv, cv, guard, exact, H, status, qi, qf, grab, chunk):
    """setup_lines over all segments, SETUP_CHUNK at a time, by the threads running this
    kernel together (grab (1,) int64, jit.fetch_add): one that is ahead, or whose partner
    is busy elsewhere, takes more."""
    n = seg.shape[0]
    while True:
        start = fetch_add(grab, chunk)
        if start >= n:
            return
        setup_lines(clip, seg, width, wv, cv, guard, exact, H, status, qi, qf, start,
                    smin(start + chunk, n))


def run_setup_lines(n: int, args: tuple, first=None) -> None:
    """setup_lines_shared(*args) on the raster's threads (one below MIN_SHARE segments
    each); ``first()``: the calling thread's own work, done before it joins in while the
    others already set up (phong.gl._prims: the lighting of the line ends)."""
    grab = np.zeros(1, np.int64)
    run_shared(setup_lines_shared, (*args, grab, SETUP_CHUNK),
               min(n_threads(), n // MIN_SHARE + 1), first)


@helper
def _exponent(v):
    """math.frexp(v)[1] of a nonzero float64 v: from the float32 bits when v is a normal
    float32 value (the setup's a0, gx, gy: v = m·2^e, ½ ≤ |m| < 1, has biased exponent
    e + 126), without a call; math.frexp for any other v."""
    v32 = np.float32(v)
    b = (f32_bits(v32) >> 23) & 0xFF
    if b == 0 or b == 0xFF or np.float64(v32) != v:
        return np.int64(math.frexp(v)[1])
    return b - 126


@helper
def _frame(a0, gx, gy):
    """raster.lines.depth_frame of one quad: s (the square's side); corner k's (z, x, y) is
    (a0 + zx·[k∈{1,2}] + zy·[k∈{2,3}], ½ + s·[k∈{1,2}], ½ + s·[k∈{2,3}])."""
    if gx == 0.0 and gy == 0.0:   # a point's (k = 0)
        return 1.0
    g = gx if gx != 0.0 else gy
    k = 0
    if g != 0.0 and a0 != 0.0:
        k = _exponent(a0) - _exponent(g)
    # 2^k for |k| ≤ 40: math.ldexp(1.0, k) exactly, from the float32 bits
    return np.float64(f32_of_bits((smin(smax(k, -40), 40) + 127) << 23))


@helper
def _zplane(x0, y0, z0, x1, y1, z1, x2, y2, z2):
    """raster._kernels._zplane of three (x, y, z) vertices."""
    x1 = x1 - x0
    y1 = y1 - y0
    z1 = z1 - z0
    x2 = x2 - x0
    y2 = y2 - y0
    z2 = z2 - z0
    det = x1 * y2 - x2 * y1
    if det == 0.0:
        return z0, 0.0, 0.0
    zx = (z1 * y2 - z2 * y1) / det
    zy = (x1 * z2 - x2 * z1) / det
    return z0 + (0.5 - x0) * zx + (0.5 - y0) * zy, zx, zy


# a quad's records: qi int32 [X0..X3, Y0..Y3, first row, last row], qf float64: a
# point's [1/w of the corners (4), 0 (4), a0, gx, gy], a line's [x1, y1, ddx, ddy,
# 1/area, 1/w1, 1/w2, t of end 1, a0, gx, gy, t of end 2] (setup_lines)
QI_COLS, QF_COLS = 10, 12


@njit(cache=True, inline="always")
def _tri(t, X0, Y0, Xc1, Yc1, Xc2, Yc2, w0, wc1, wc2, a0, zx_, zy_, s, W, H):
    """Triangle t of a quad ((0, 2, 1) or (0, 3, 2): corners 0, c1, c2 given) as
    setup_triangles / coverage_setup / _entry_edges set it up (region: the W × H
    framebuffer), its depth plane through the quad's depth frame (raster.lines.
    depth_frame, _zplane in the input order). Returns (drawn, box, edges (fill-rule bias
    in C, and the biases g1, g2 of edges 1, 2), depth plane, 1/w and the original corner
    of setup vertices 1 and 2, whether setup swapped them, 2·area)."""
    area = (Xc1 - X0) * (Yc2 - Y0) - (Xc2 - X0) * (Yc1 - Y0)
    bx0 = smax((smin(smin(X0, Xc1), Xc2) + FIX - 1) >> 8, 0)
    bx1 = smin(smax(smax(X0, Xc1), Xc2) >> 8, W - 1)
    by0 = smax((smin(smin(Y0, Yc1), Yc2) + FIX - 1) >> 8, 0)
    by1 = smin(smax(smax(Y0, Yc1), Yc2) >> 8, H - 1)
    drawn = area != 0 and bx0 <= bx1 and by0 <= by1
    if zx_ == 0.0 and zy_ == 0.0 and math.isfinite(a0):
        # a constant depth (points, level lines): _zplane's result worked out — the
        # corners' z differences are +0, det = −1, so zx = zy = −0.0 and za = a0
        za, zx, zy = a0, -0.0, -0.0
    elif t == 0:
        za, zx, zy = _zplane(0.5, 0.5, a0, 0.5 + s, 0.5 + s, a0 + zx_ + zy_,
                             0.5 + s, 0.5, a0 + zx_)
    else:
        za, zx, zy = _zplane(0.5, 0.5, a0, 0.5, 0.5 + s, a0 + zy_,
                             0.5 + s, 0.5 + s, a0 + zx_ + zy_)
    X1, Y1, X2, Y2, w1, w2 = Xc1, Yc1, Xc2, Yc2, wc1, wc2
    swapped = area < 0
    if swapped:   # counter-clockwise setup: vertices 1 and 2 swapped
        X1, Y1, X2, Y2 = Xc2, Yc2, Xc1, Yc1
        w1, w2 = wc2, wc1
        area = -area
    A0, B0, C0, _g0 = _edge(X1, Y1, X2, Y2)
    A1, B1, C1, g1 = _edge(X2, Y2, X0, Y0)
    A2, B2, C2, g2 = _edge(X0, Y0, X1, Y1)
    return (drawn, bx0, bx1, by0, by1, A0, B0, C0, A1, B1, C1, g1, A2, B2, C2, g2,
            za, zx, zy, w0, w1, w2, swapped, np.float64(area))


def _splat4(builder, x):
    """<4 x T> of scalar x in every lane."""
    v = builder.insert_element(ir.Constant(ir.VectorType(x.type, 4), ir.Undefined), x,
                               ir.Constant(ir.IntType(32), 0))
    return builder.shuffle_vector(v, v, ir.Constant(ir.VectorType(ir.IntType(32), 4), [0] * 4))


@intrinsic
def _planes4_store(typingctx, color, p, pl, fi, fj, rw, nsec):
    """color[p, 0:4] = the four channels of a smooth line at pixel (fi, fj), computed four
    lanes at once (LLVM's vector operations, lane by lane the scalar ones, so the same
    bits): v = _at(a0, dadx, dady, fi, fj)·rw of the planes pl[0:4] (a0), pl[4:8] (dadx),
    pl[8:12] (dady); with nsec, plus the secondary colour's pl[12:24] the same way;
    clamped as smin(smax(v, 0), 1). pl (24,) float32, color (N, 4) float32 C."""
    f32 = types.float32
    if not (isinstance(color, types.Array) and color.dtype == f32 and color.ndim == 2
            and color.layout == "C" and isinstance(pl, types.Array) and pl.dtype == f32
            and pl.ndim == 1 and pl.layout == "C" and fi == f32 and fj == f32 and rw == f32
            and isinstance(p, types.Integer) and isinstance(nsec, types.Integer)):
        return None

    def codegen(context, builder, sig, args):
        colv, pv, plv, fiv, fjv, rwv, nsv = args
        flt, dbl = ir.FloatType(), ir.DoubleType()
        v4f, v4d = ir.VectorType(flt, 4), ir.VectorType(dbl, 4)
        plary = context.make_array(sig.args[2])(context, builder, plv)
        fid = _splat4(builder, builder.fpext(fiv, dbl))
        fjd = _splat4(builder, builder.fpext(fjv, dbl))
        rw4 = _splat4(builder, rwv)

        def channels(k):   # the planes at pl[k:k + 12], times rw
            def load(off):
                ptr = builder.gep(plary.data, [ir.Constant(ir.IntType(64), k + off)])
                return builder.load(builder.bitcast(ptr, v4f.as_pointer()), typ=v4f, align=4)
            a0, dx, dy = load(0), load(4), load(8)
            t = builder.fptrunc(builder.fadd(builder.fmul(builder.fpext(dx, v4d), fid),
                                             builder.fpext(a0, v4d)), v4f)
            t = builder.fptrunc(builder.fadd(builder.fmul(builder.fpext(dy, v4d), fjd),
                                             builder.fpext(t, v4d)), v4f)
            return builder.fmul(t, rw4)

        v = channels(0)
        entry = builder.block
        with builder.if_then(builder.icmp_signed("!=", nsv, ir.Constant(nsv.type, 0))):
            with_sec = builder.fadd(v, channels(12))
            sec_block = builder.block
        phi = builder.phi(v4f)
        phi.add_incoming(v, entry)
        phi.add_incoming(with_sec, sec_block)
        zero = ir.Constant(v4f, [0.0] * 4)
        one = ir.Constant(v4f, [1.0] * 4)
        v = builder.select(builder.fcmp_ordered(">", zero, phi), zero, phi)   # smax(v, 0)
        v = builder.select(builder.fcmp_ordered("<", one, v), one, v)        # smin(v, 1)
        cary = context.make_array(sig.args[0])(context, builder, colv)
        idx = [context.cast(builder, pv, sig.args[1], types.intp),
               ir.Constant(ir.IntType(64), 0)]
        ptr = cgutils.get_item_pointer(context, builder, sig.args[0], cary, idx)
        builder.store(v, builder.bitcast(ptr, v4f.as_pointer()), align=4)
        return context.get_dummy_value()

    return types.void(color, p, pl, fi, fj, rw, nsec), codegen


@intrinsic
def _planes4_setup(typingctx, attr, a, b, k, ta, tb, q1, q2, ddx, ddy, ooa, x1h, y1h, pl):
    """pl[3k:3k + 12] = the colour planes (_planes4_store's layout) of channels k..k+3 of a
    smooth line from ends a and b of the per-vertex table attr (V, K) float32, four lanes
    at once, each lane the scalar float32 operations: the clipper's mix of each end
    (e1 = A + ta·(B − A), e2 = B + tb·(A − B)) times its 1/w (q1, q2), then _coef."""
    f32 = types.float32
    if not (isinstance(attr, types.Array) and attr.dtype == f32 and attr.ndim == 2
            and attr.layout == "C" and isinstance(pl, types.Array) and pl.dtype == f32
            and pl.ndim == 1 and pl.layout == "C"
            and all(isinstance(v, types.Integer) for v in (a, b, k))
            and all(v == f32 for v in (ta, tb, q1, q2, ddx, ddy, ooa, x1h, y1h))):
        return None

    def codegen(context, builder, sig, args):
        attrv, av, bv, kv, *scal, plv = args
        v4f = ir.VectorType(ir.FloatType(), 4)
        ta4, tb4, q14, q24, ddx4, ddy4, ooa4, x1h4, y1h4 = (_splat4(builder, v) for v in scal)
        ary = context.make_array(sig.args[0])(context, builder, attrv)
        k64 = context.cast(builder, kv, sig.args[3], types.intp)

        def row(v, ty):
            ptr = cgutils.get_item_pointer(context, builder, sig.args[0], ary,
                                           [context.cast(builder, v, ty, types.intp), k64])
            return builder.load(builder.bitcast(ptr, v4f.as_pointer()), typ=v4f, align=4)

        A, B = row(av, sig.args[1]), row(bv, sig.args[2])
        e1 = builder.fadd(A, builder.fmul(ta4, builder.fsub(B, A)))
        e2 = builder.fadd(B, builder.fmul(tb4, builder.fsub(A, B)))
        a1, a2 = builder.fmul(e1, q14), builder.fmul(e2, q24)
        da = builder.fsub(a1, a2)   # _coef
        dadx = builder.fmul(builder.fmul(da, ddx4), ooa4)
        dady = builder.fmul(builder.fmul(da, ddy4), ooa4)
        a0 = builder.fsub(a1, builder.fadd(builder.fmul(dadx, x1h4), builder.fmul(dady, y1h4)))
        plary = context.make_array(sig.args[13])(context, builder, plv)
        base = builder.mul(k64, ir.Constant(ir.IntType(64), 3))
        for off, v in ((0, a0), (4, dadx), (8, dady)):
            ptr = builder.gep(plary.data, [builder.add(base, ir.Constant(ir.IntType(64), off))])
            builder.store(v, builder.bitcast(ptr, v4f.as_pointer()), align=4)
        return context.get_dummy_value()

    return types.void(attr, a, b, k, ta, tb, q1, q2, ddx, ddy, ooa, x1h, y1h, pl), codegen


@njit(cache=True, inline="always")
def _line_color(color, p, i, j, pl, qa0, qdx, qdy, nsec):
    """A smooth line's colour at pixel (i, j) into color[p]: each colour plane (pl, see
    _planes4_store) times the reciprocal of the 1/w plane there, the secondary colour
    added, clamped (docs/GL-SEMANTICS.md §20)."""
    fi = np.float32(i)
    fj = np.float32(j)
    rw = np.float32(np.float32(1.0) / _at(qa0, qdx, qdy, fi, fj))
    _planes4_store(color, p, pl, fi, fj, rw, nsec)


#: how many quads ahead draw_quads prefetches (its loads of depth and colour wait on
#: cache misses: the quads of a wireframe cross the buffers row after row)
PREFETCH_AHEAD = 10


@njit(cache=True, nogil=True, error_model="numpy")
def bin_bands(status, qi, rows, nb):
    """The DRAWN quads of each band of ``rows`` rows (nb bands), in submission order: (starts
    (nb + 1,), order) with band b's quads order[starts[b]:starts[b + 1]] (a quad whose rows
    span several bands is in each)."""
    starts = np.zeros(nb + 1, np.int64)
    n = status.shape[0]
    first = np.empty(n, np.int32)   # each quad's bands, from the first pass (1, 0: none)
    last = np.empty(n, np.int32)
    for l in range(n):
        b0, b1 = 1, 0
        if status[l] == DRAWN:
            b0 = smax(qi[l, 8] // rows, 0)
            b1 = smin(qi[l, 9] // rows, nb - 1)
            for b in range(b0, b1 + 1):
                starts[b + 1] += 1
        first[l] = b0
        last[l] = b1
    for b in range(nb):
        starts[b + 1] += starts[b]
    order = np.empty(starts[nb], np.int64)
    at = starts[:nb].copy()
    for l in range(n):
        for b in range(first[l], last[l] + 1):
            order[at[b]] = l
            at[b] += 1
    return starts, order


@njit(cache=True, nogil=True, error_model="numpy")
def draw_quads(status, qi, qf, va, vb, pv, attr, nsec, flat, point, W, H, order, starts, edges,
               sched, grab, depth, color, func, write, zlo, zhi):
    """The bands of rows edges[b] ≤ j < edges[b + 1], each with its quads
    order[starts[b]:starts[b + 1]] (bin_bands), taken in the order ``sched`` by the threads
    running this kernel together (grab (1,) int64, jit.fetch_add: the one that finishes a
    band first takes the next, whatever the machine's load): draw_band of each."""
    while True:
        t = fetch_add(grab, 1)
        if t >= sched.shape[0]:
            return
        b = sched[t]
        draw_band(status, qi, qf, va, vb, pv, attr, nsec, flat, point, W, H,
                  order[starts[b]:starts[b + 1]], edges[b], edges[b + 1], depth, color, func,
                  write, zlo, zhi)


@njit(cache=True, nogil=True, error_model="numpy")
def draw_band(status, qi, qf, va, vb, pv, attr, nsec, flat, point, W, H, order, band0, band1,
              depth, color, func, write, zlo, zhi):
    """Rasterize the DRAWN quads ``order`` (indices, in submission order; their triangles
    (0, 2, 1), (0, 3, 2), the triangle rasterizer's coverage) in the rows band0 ≤ j < band1
    of depth (H·W,) float32 and color (H·W, 4) float32: the depth test, then the colour of
    each passing fragment — a smooth line's from llvmpipe's colour planes of its ends (the
    per-vertex table attr (V, 4 + nsec·4) float32 at va and vb, _line_color), a point's
    (vertex va) interpolated with the resolve's perspective-correct weights, vertex pv's
    when ``flat``; the secondary colour added, clamped. Bands are drawn by one thread
    each: it owns their pixels, and sees the fragments of each in order."""
    K = attr.shape[1]
    ca = np.empty((4, 8), np.float32)   # corner colours (points, flat lines)
    pl = np.zeros(24, np.float32)       # a smooth line's colour planes (× 1/w)
    half = np.float32(0.5)
    line = not (flat or point)
    lt_ok, eq_ok, gt_ok = (func & 1) != 0, (func & 2) != 0, (func & 4) != 0  # (_depth_mask)
    qa0 = qdx = qdy = np.float32(0.0)
    nl = order.shape[0]
    for k in range(nl):
        l = order[k]
        if k + PREFETCH_AHEAD < nl:   # the depth and colour lines of a quad drawn soon:
            # its first corner, the opposite one and the middle (a hint: no value changes)
            lp = order[k + PREFETCH_AHEAD]
            pa = (qi[lp, 4] >> 8) * W + (qi[lp, 0] >> 8)
            pb = (qi[lp, 5] >> 8) * W + (qi[lp, 1] >> 8)
            pm = ((qi[lp, 4] + qi[lp, 5]) >> 9) * W + ((qi[lp, 0] + qi[lp, 1]) >> 9)
            prefetch1(depth, pa)
            prefetch1(depth, pb)
            prefetch1(depth, pm)
            prefetch2(color, pa, 0)
            prefetch2(color, pb, 0)
            prefetch2(color, pm, 0)
        if status[l] != DRAWN or qi[l, 8] >= band1 or qi[l, 9] < band0:
            continue
        a = va[l]
        b = vb[l]
        if flat or point:
            src = pv[l] if flat else a
            for c in range(K):
                ca[0, c] = np.float32(attr[src, c])
        else:
            # lp_setup_line's perspective_coef (raster.lines.line_color_planes): the ends'
            # colours (the clipper's mix at a clipped end) times their 1/w, planes from v1
            x1h = np.float32(np.float32(qf[l, 0]) - half)
            y1h = np.float32(np.float32(qf[l, 1]) - half)
            ddx, ddy, ooa = np.float32(qf[l, 2]), np.float32(qf[l, 3]), np.float32(qf[l, 4])
            q1, q2 = np.float32(qf[l, 5]), np.float32(qf[l, 6])
            ta, tb = np.float32(qf[l, 7]), np.float32(qf[l, 11])
            for c in range(0, K, 4):   # (K: 4, or 8 with the secondary colour)
                _planes4_setup(attr, a, b, c, ta, tb, q1, q2, ddx, ddy, ooa, x1h, y1h, pl)
            qa0, qdx, qdy = _coef(q1, q2, ddx, ddy, ooa, x1h, y1h)
        if point:
            for k in range(1, 4):
                for c in range(K):
                    ca[k, c] = ca[0, c]
        a0, gx, gy = qf[l, 8], qf[l, 9], qf[l, 10]
        s = _frame(a0, gx, gy)
        zx_, zy_ = gx * s, gy * s
        X0, Y0, w0 = np.int64(qi[l, 0]), np.int64(qi[l, 4]), qf[l, 0]
        X1, Y1 = np.int64(qi[l, 1]), np.int64(qi[l, 5])
        X2, Y2 = np.int64(qi[l, 2]), np.int64(qi[l, 6])
        X3, Y3 = np.int64(qi[l, 3]), np.int64(qi[l, 7])
        xmajor = X3 == X0 and X2 == X1 and Y3 - Y0 == Y2 - Y1 and abs(Y3 - Y0) == FIX
        ymajor = Y3 == Y0 and Y2 == Y1 and X3 - X0 == X2 - X1 and abs(X3 - X0) == FIX
        if (xmajor and X1 != X0) or (ymajor and Y1 != Y0):
            # a width-1 line quad whose corners kept their coordinates: corners 0, 3 and
            # 1, 2 a pixel apart across the major axis, so each column (x-major) or row
            # of pixel centres meets the strip between its long edges 0-1 and 3-2 (one
            # inclusive, one not: they run opposite ways) at exactly one pixel — found
            # from the strip's centre line, then tested exactly against both triangles
            # (each pixel once; the diagonal 0-2 sends it to one of them)
            (d0, _bx0, _bx1, _by0, _by1, P0A0, P0B0, P0C0, P0A1, P0B1, P0C1, P0g1, P0A2,
             P0B2, P0C2, P0g2, P0za, P0zx, P0zy, P0w0, P0w1, P0w2, P0sw, P0fa) = _tri(
                0, X0, Y0, X2, Y2, X1, Y1, w0, qf[l, 2], qf[l, 1], a0, zx_, zy_, s, W, H)
            (d1, _cx0, _cx1, _cy0, _cy1, P1A0, P1B0, P1C0, P1A1, P1B1, P1C1, P1g1, P1A2,
             P1B2, P1C2, P1g2, P1za, P1zx, P1zy, P1w0, P1w1, P1w2, P1sw, P1fa) = _tri(
                1, X0, Y0, X3, Y3, X2, Y2, w0, qf[l, 3], qf[l, 2], a0, zx_, zy_, s, W, H)
            if not (d0 or d1):
                continue
            # a covered pixel lies in its triangle's box; the boxes were clipped to the
            # framebuffer, and the band's rows apply
            j_lo, j_hi = smax(band0, 0), smin(band1, H) - 1
            if xmajor:
                m0 = smax((smin(X0, X1) + FIX - 1) >> 8, 0)
                m1 = smin(smax(X0, X1) >> 8, W - 1)
                slope = np.float64(Y1 - Y0) / np.float64(X1 - X0)
                base = 0.5 * np.float64(Y0 + Y3)
                org = np.float64(X0)
            else:
                m0 = smax((smin(Y0, Y1) + FIX - 1) >> 8, j_lo)
                m1 = smin(smax(Y0, Y1) >> 8, j_hi)
                slope = np.float64(X1 - X0) / np.float64(Y1 - Y0)
                base = 0.5 * np.float64(X0 + X3)
                org = np.float64(Y0)
            if line:   # a smooth line's pixels: the depth plane of their triangle alone
                for m in range(m0, m1 + 1):
                    nc = np.int64(math.floor((base + (np.float64(m * FIX) - org) * slope)
                                             * (1.0 / FIX) + 0.5))
                    # the centre line's pixel in both triangles at once, tri 0 first
                    i, j = (m, nc) if xmajor else (nc, m)
                    in0 = d0 & (((P0A0 * i + P0B0 * j + P0C0) | (P0A1 * i + P0B1 * j + P0C1)
                                 | (P0A2 * i + P0B2 * j + P0C2)) >= 0)
                    in1 = d1 & (((P1A0 * i + P1B0 * j + P1C0) | (P1A1 * i + P1B1 * j + P1C1)
                                 | (P1A2 * i + P1B2 * j + P1C2)) >= 0)
                    tri = 0 if in0 else (1 if in1 else -1)
                    if tri < 0:   # a tie: the pixel beside, below then above
                        for k in range(1, 3):
                            n = nc - 1 if k == 1 else nc + 1
                            i, j = (m, n) if xmajor else (n, m)
                            if d0 and ((P0A0 * i + P0B0 * j + P0C0) | (P0A1 * i + P0B1 * j
                                                                       + P0C1)
                                       | (P0A2 * i + P0B2 * j + P0C2)) >= 0:
                                tri = 0
                                break
                            if d1 and ((P1A0 * i + P1B0 * j + P1C0) | (P1A1 * i + P1B1 * j
                                                                       + P1C1)
                                       | (P1A2 * i + P1B2 * j + P1C2)) >= 0:
                                tri = 1
                                break
                    if tri < 0 or i < 0 or i >= W or j < j_lo or j > j_hi:
                        continue
                    za = P0za if tri == 0 else P1za
                    zx = P0zx if tri == 0 else P1zx
                    zy = P0zy if tri == 0 else P1zy
                    zc = za + np.float64(j) * zy
                    zf = np.float32(smin(smax(zc + np.float64(i) * zx, zlo), zhi))
                    p = j * W + i
                    if not _depth_mask(lt_ok, eq_ok, gt_ok, zf, depth[p]):
                        continue
                    if write:
                        depth[p] = zf
                    _line_color(color, p, i, j, pl, qa0, qdx, qdy, nsec)
                continue
            for m in range(m0, m1 + 1):
                nc = np.int64(math.floor((base + (np.float64(m * FIX) - org) * slope)
                                         * (1.0 / FIX) + 0.5))
                tri = -1
                i = j = 0
                for k in range(3):   # the centre line's pixel, else (a tie) one beside
                    n = nc if k == 0 else (nc - 1 if k == 1 else nc + 1)
                    i, j = (m, n) if xmajor else (n, m)
                    if d0 and ((P0A0 * i + P0B0 * j + P0C0) | (P0A1 * i + P0B1 * j + P0C1)
                               | (P0A2 * i + P0B2 * j + P0C2)) >= 0:
                        tri = 0
                        break
                    if d1 and ((P1A0 * i + P1B0 * j + P1C0) | (P1A1 * i + P1B1 * j + P1C1)
                               | (P1A2 * i + P1B2 * j + P1C2)) >= 0:
                        tri = 1
                        break
                if tri < 0 or i < 0 or i >= W or j < j_lo or j > j_hi:
                    continue
                if tri == 0:
                    c1, c2 = 2, 1
                    (A1, B1, C1, g1, A2, B2, C2, g2, za, zx, zy, tw0, w1, w2, swapped,
                     fa) = (P0A1, P0B1, P0C1, P0g1, P0A2, P0B2, P0C2, P0g2, P0za, P0zx,
                            P0zy, P0w0, P0w1, P0w2, P0sw, P0fa)
                else:
                    c1, c2 = 3, 2
                    (A1, B1, C1, g1, A2, B2, C2, g2, za, zx, zy, tw0, w1, w2, swapped,
                     fa) = (P1A1, P1B1, P1C1, P1g1, P1A2, P1B2, P1C2, P1g2, P1za, P1zx,
                            P1zy, P1w0, P1w1, P1w2, P1sw, P1fa)
                fi = np.float64(i)
                fj = np.float64(j)
                zc = za + fj * zy
                zf = np.float32(smin(smax(zc + fi * zx, zlo), zhi))
                p = j * W + i
                if not _depth_pass(func, zf, depth[p]):
                    continue
                if write:
                    depth[p] = zf
                if flat:
                    for c in range(4):
                        v = ca[0, c]
                        if nsec:
                            v = np.float32(v + ca[0, 4 + c])
                        color[p, c] = clamp01(v)
                    continue
                if line:
                    _line_color(color, p, i, j, pl, qa0, qdx, qdy, nsec)
                    continue
                m12 = 1.0 if swapped else 0.0
                m11 = 0.0 if swapped else 1.0
                e1r = np.float64(B1) * fj + np.float64(C1 + g1)
                e2r = np.float64(B2) * fj + np.float64(C2 + g2)
                b0, b1, b2 = pixel_weights(e1r + fi * np.float64(A1),
                                           e2r + fi * np.float64(A2), fa, tw0, w1, w2,
                                           1.0, 0.0, 0.0, 0.0, m11, m12, 0.0, m12, m11)
                for c in range(4):
                    v = lerp3(b0, b1, b2, ca[0, c], ca[c1, c], ca[c2, c])
                    if nsec:
                        v = np.float32(v + lerp3(b0, b1, b2, ca[0, 4 + c], ca[c1, 4 + c],
                                                 ca[c2, 4 + c]))
                    color[p, c] = clamp01(v)
            continue
        for t in range(2):
            c1 = 2 if t == 0 else 3
            c2 = 1 if t == 0 else 2
            (drawn, bx0, bx1, by0, by1, A0, B0, C0, A1, B1, C1, g1, A2, B2, C2, g2,
             za, zx, zy, w0, w1, w2, swapped, fa) = _tri(
                t, X0, Y0, np.int64(qi[l, c1]), np.int64(qi[l, 4 + c1]), np.int64(qi[l, c2]),
                np.int64(qi[l, 4 + c2]), w0, qf[l, c1], qf[l, c2], a0, zx_, zy_, s, W, H)
            if not drawn:
                continue
            by0 = smax(by0, band0)
            by1 = smin(by1, band1 - 1)
            m12 = 1.0 if swapped else 0.0   # the resolve's setup -> original vertex map
            m11 = 0.0 if swapped else 1.0
            narrow = bx1 - bx0 < SMALL
            v0 = v1 = v2 = 0.0
            if not narrow:
                v0 = 1.0 / np.float64(abs(A0)) if A0 != 0 else 0.0
                v1 = 1.0 / np.float64(abs(A1)) if A1 != 0 else 0.0
                v2 = 1.0 / np.float64(abs(A2)) if A2 != 0 else 0.0
            for j in range(by0, by1 + 1):
                r0 = B0 * j + C0
                r1 = B1 * j + C1
                r2 = B2 * j + C2
                if narrow:
                    lo, hi = bx0, bx1
                else:
                    lo, hi = _clamp_span(A0, v0, r0, bx0, bx1)
                    lo, hi = _clamp_span(A1, v1, r1, lo, hi)
                    lo, hi = _clamp_span(A2, v2, r2, lo, hi)
                zc = za + np.float64(j) * zy
                fj = np.float64(j)
                e1r = np.float64(B1) * fj + np.float64(C1 + g1)
                e2r = np.float64(B2) * fj + np.float64(C2 + g2)
                row = j * W
                for i in range(lo, hi + 1):
                    if narrow and ((A0 * i + r0) | (A1 * i + r1) | (A2 * i + r2)) < 0:
                        continue
                    zf = np.float32(smin(smax(zc + np.float64(i) * zx, zlo), zhi))
                    p = row + i
                    if not _depth_pass(func, zf, depth[p]):
                        continue
                    if write:
                        depth[p] = zf
                    if flat:
                        for c in range(4):
                            v = ca[0, c]
                            if nsec:
                                v = np.float32(v + ca[0, 4 + c])
                            color[p, c] = clamp01(v)
                        continue
                    if line:
                        _line_color(color, p, i, j, pl, qa0, qdx, qdy, nsec)
                        continue
                    fi = np.float64(i)
                    b0, b1, b2 = pixel_weights(e1r + fi * np.float64(A1),
                                               e2r + fi * np.float64(A2), fa, w0, w1, w2,
                                               1.0, 0.0, 0.0, 0.0, m11, m12, 0.0, m12, m11)
                    for c in range(4):
                        v = lerp3(b0, b1, b2, ca[0, c], ca[c1, c], ca[c2, c])
                        if nsec:
                            v = np.float32(v + lerp3(b0, b1, b2, ca[0, 4 + c], ca[c1, 4 + c],
                                                     ca[c2, 4 + c]))
                        color[p, c] = clamp01(v)


#: rows per band of draw_quads at least (a band's quads are binned once per frame; more
#: bands than threads let a thread that runs ahead take more of them)
BAND_ROWS = 32
BANDS_PER_THREAD = 4


def run_draw(args_before_band: tuple, args_after_band: tuple, H: int, status: np.ndarray,
             qi: np.ndarray) -> None:
    """draw_quads over horizontal bands of the H rows: one band when one thread draws,
    else BANDS_PER_THREAD per thread (at least BAND_ROWS rows each), the threads taking
    them busiest first (most quads) until none is left."""
    n = status.shape[0]
    threads = min(n_threads(), n // MIN_SHARE + 1, max(H // BAND_ROWS, 1))
    nb = 1 if threads <= 1 else min(threads * BANDS_PER_THREAD, max(H // BAND_ROWS, 1))
    rows = -(-H // nb)
    nb = -(-H // rows)
    starts, order = bin_bands(status, qi, rows, nb)
    edges = np.minimum(np.arange(nb + 1, dtype=np.int64) * rows, H)
    sched = np.argsort(-np.diff(starts), kind="stable")
    grab = np.zeros(1, np.int64)
    args = (*args_before_band, order, starts, edges, sched, grab, *args_after_band)
    run_shared(draw_quads, args, threads if nb > 1 else 1)
