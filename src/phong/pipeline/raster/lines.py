"""Points and lines as quads of the triangle rasterizer (GL 2.1 §3.4-§3.5, llvmpipe's rules).

llvmpipe rasterizes a line as a four-plane quad and a point as a square, with the same
fixed-point edge functions as its triangles (Mesa 22.3's lp_setup_line.c /
lp_setup_point.c and the draw module's stipple, aaline and aapoint stages;
docs/GL-SEMANTICS.md §13 has the rules and what was measured). A convex quad split along
a diagonal into two triangles covers exactly the pixel centres the quad covers (the fill
rule gives each centre on the diagonal to one of the two), so this module computes each
primitive's quad corners on the 1/256-pixel grid and hands the triangle rasterizer two
triangles per primitive: depth test, submission order and every fragment operation then
apply to points and lines as to triangles.

Attributes: llvmpipe interpolates a line's attributes along its major axis only (the
"preferred wide-lines formula": for an x-major line a(x) = a₁ + (a₂ − a₁)(x − x₁)/(x₂ − x₁),
z linear, colours perspective-correct through 1/w), a point's are constant. A corner is
given the values of that function at its own position (``weight``, the share of the
segment's second vertex in its colour, its window z and its 1/w), so the triangles'
interpolation reproduces it to rounding; aliased lines also carry ``cframe``, the inputs
of llvmpipe's own float32 colour planes (:func:`line_colors`, docs/GL-SEMANTICS.md §20),
which phong.gl evaluates at the pixels they win, and ``zframe``, the depth plane.

Everything here is NumPy over all primitives at once, in float32 where llvmpipe computes
in float32 (window positions, the diamond-exit tests, the offsets).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Quads", "clip_segments", "line_quads", "point_quads", "window_positions",
           "line_depth_planes", "depth_frame", "QUAD_TRIANGLES"]

FIXED_ONE = 256                  # llvmpipe's FIXED_ORDER 8: 1/256-pixel grid
QUAD_TRIANGLES = np.array([[0, 2, 1], [0, 3, 2]], dtype=np.int64)
_f32 = np.float32


@dataclass(frozen=True)
class Quads:
    """Q quads ready for the triangle rasterizer.

    clip (4Q, 4) float64 clip coordinates of the corners (they land on the corners'
    window positions), tris (2Q, 3) int64 into them, prim (Q,) the input primitive each
    quad draws, weight (4Q,) the share of the primitive's second vertex in a corner's
    attributes (0 for points).
    """

    clip: np.ndarray
    tris: np.ndarray
    prim: np.ndarray
    weight: np.ndarray
    aa: np.ndarray | None = None      # (4Q, 4) smooth lines: (s, w, t, l) per corner, see
                                      # _smooth_line_quads
    zframe: np.ndarray | None = None  # (4Q, 3) llvmpipe's depth plane per quad, as the
                                      # corners' (z, x, y) of :func:`depth_frame`
    cframe: np.ndarray | None = None  # (4Q, 11) aliased lines: the colour planes' inputs
                                      # per quad (:data:`CFRAME`), repeated per corner


def _iround(v) -> np.ndarray:
    """Mesa's util_iround on x86-64: (int)(f + 0.5f) for f ≥ 0, (int)(f − 0.5f) below, in
    float32 (halves away from zero; the triangle setup's SSE conversion rounds them to
    even instead)."""
    f = np.asarray(v, _f32)
    half = _f32(0.5)
    return np.trunc(np.where(f >= 0, f + half, f - half)).astype(np.int64)


def _snap(v) -> np.ndarray:
    """llvmpipe's subpixel_snap of lines and points: util_iround(256·v), as int64."""
    return _iround(_f32(FIXED_ONE) * np.asarray(v, _f32))


def _viewport_constants(viewport, depth_range):
    vx, vy, vw, vh = (float(v) for v in viewport)
    zn, zf = (float(v) for v in depth_range)
    return vx, vy, vw, vh, zn, zf


def _depth_transform(depth_range):
    """Mesa's viewport scale and translate for z (float32): glDepthRange stores near and
    far as float32, and 0.5·(f − n), 0.5·(n + f) are computed from them in double."""
    n, f = (float(_f32(v)) for v in depth_range)
    return _f32(0.5 * (f - n)), _f32(0.5 * (n + f))


def _fma32(a, b, c):
    """float32 a·b + c rounded once (llvmpipe's fused multiply-add; the float64 product of
    two float32 values is exact)."""
    return (np.asarray(a, np.float64) * np.float64(b) + np.float64(c)).astype(_f32)


def window_positions(clip: np.ndarray, viewport, depth_range, clipper=None):
    """Window x, y, z (float32 values; z as float64) and 1/w (float64) of clip-space points
    (N, 4), as Mesa's draw module computes them: v·(1/w) then a fused multiply-add with the
    viewport's scale and translate (its LLVM vertex path, measured), or, for the vertices
    ``clipper`` (N,) bool its clipper made, v·(1/w)·scale + translate in separate float32
    steps (its C code)."""
    vx, vy, vw, vh, zn, zf = _viewport_constants(viewport, depth_range)
    c32 = clip.astype(_f32)
    inv = _f32(1.0) / c32[:, 3]
    sx, tx = _f32(0.5 * vw), _f32(_f32(0.5 * vw) + _f32(vx))
    sy, ty = _f32(0.5 * vh), _f32(_f32(0.5 * vh) + _f32(vy))
    sz, tz = _depth_transform(depth_range)
    nx, ny, nz = c32[:, 0] * inv, c32[:, 1] * inv, c32[:, 2] * inv
    xw, yw, zw = _fma32(nx, sx, tx), _fma32(ny, sy, ty), _fma32(nz, sz, tz)
    if clipper is not None and np.any(clipper):
        xw = np.where(clipper, nx * sx + tx, xw)
        yw = np.where(clipper, ny * sy + ty, yw)
        zw = np.where(clipper, nz * sz + tz, zw)
    return xw, yw, zw.astype(np.float64), 1.0 / clip[:, 3]


# the columns of Quads.cframe: the line's (piece's) first vertex x1, y1 in window
# coordinates, line_gradient's ddx, ddy, 1/area, the float32 1/w of its ends, the
# clipper's t of the segment's ends (0: not clipped) and the stipple piece's t0, t1 along
# the clipped segment (0, 1: the whole segment) — float32 values
CFRAME = ("x1", "y1", "ddx", "ddy", "ooa", "q1", "q2", "tA", "tB", "ts0", "ts1")


def line_gradient(x1, y1, x2, y2):
    """lp_setup_line.c's "preferred wide-lines formula" (float32): d = v1 − v2, 1/area =
    1/(dx² + dy²) and the gradient factors (ddx, ddy) along the major axis only — x-major
    (dx·(1 + (dy/dx)²), 0), y-major (0, dy·(1 + (dx/dy)²)). Returns (ddx, ddy, ooa)."""
    x1, y1, x2, y2 = (np.asarray(v, _f32) for v in (x1, y1, x2, y2))
    dx, dy = x1 - x2, y1 - y2
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        ooa = _f32(1) / (dx * dx + dy * dy)
        xmaj = np.abs(dx) >= np.abs(dy)
        dydx = dy / dx
        dxdy = dx / dy
        one = _f32(1)
        ddx = np.where(xmaj, dx * (one + dydx * dydx), _f32(0)).astype(_f32)
        ddy = np.where(xmaj, _f32(0), dy * (one + dxdy * dxdy)).astype(_f32)
    return ddx, ddy, ooa.astype(_f32)


def plane_coefficients(a1, a2, ddx, ddy, ooa, x1, y1):
    """lp_setup_line.c's linear_coef (float32, broadcasting): da = a1 − a2, dadx =
    (da·ddx)·ooa, dady = (da·ddy)·ooa, a0 = a1 − (dadx·(x1 − ½) + dady·(y1 − ½)): the
    plane a0 + dadx·i + dady·j at pixel (i, j), through a1 at the first vertex."""
    a1, a2 = np.asarray(a1, _f32), np.asarray(a2, _f32)
    half = _f32(0.5)
    with np.errstate(invalid="ignore", over="ignore"):
        da = a1 - a2
        dadx = (da * ddx * ooa).astype(_f32)
        dady = (da * ddy * ooa).astype(_f32)
        a0 = (a1 - (dadx * (np.asarray(x1, _f32) - half)
                    + dady * (np.asarray(y1, _f32) - half))).astype(_f32)
    return a0, dadx, dady


def plane_at(a0, dadx, dady, i, j):
    """fma(dady, j, fma(dadx, i, a0)) at integer pixel (i, j) in float32 (lp_bld_interp's
    fmuladd chain; measured: rounding each step instead is an ulp off on 166 of 461 pixels
    of lines whose colours sit on a rounding tie)."""
    fi, fj = np.asarray(i, np.float64), np.asarray(j, np.float64)
    ax = (np.asarray(dadx, np.float64) * fi + np.asarray(a0, np.float64)).astype(_f32)
    return (np.asarray(dady, np.float64) * fj + ax.astype(np.float64)).astype(_f32)


def _lerp32(a, b, t):
    """a + t·(b − a) in float32 (the draw module's interp_attr / screen_interp)."""
    return (a + (t * (b - a)).astype(_f32)).astype(_f32)


def line_end_colors(ea, eb, cf):
    """The colours llvmpipe's line setup sees at a piece's two ends (float32 (N, K)),
    from the segment's vertex colours ea, eb (N, K) and the corners' cframe rows (N, 11):
    the clipper's mix at a clipped end (c + t·(other − c)), then the stipple stage's at a
    piece's cut ends (c₁ + t·(c₂ − c₁))."""
    ea, eb = np.asarray(ea, _f32), np.asarray(eb, _f32)
    ta, tb, s0, s1 = (cf[:, k, None].astype(_f32) for k in (7, 8, 9, 10))
    with np.errstate(invalid="ignore", over="ignore"):
        c1 = np.where(ta != 0, _lerp32(ea, eb, ta), ea)
        c2 = np.where(tb != 0, _lerp32(eb, ea, tb), eb)
        p1 = np.where(s0 > 0, _lerp32(c1, c2, s0), c1)
        p2 = np.where(s1 < 1, _lerp32(c1, c2, s1), c2)
    return p1, p2


def line_colors(cf, e1, e2, i, j):
    """llvmpipe's smooth colours of aliased lines at pixels (i, j) (lp_setup_line.c's
    perspective_coef, docs/GL-SEMANTICS.md §20): the planes of e·(1/w) from the piece's
    end colours e1, e2 (N, K) and of 1/w itself, each evaluated at the pixel, the first
    times the reciprocal of the second (lp_bld_interp: a · rcp(1/w))."""
    x1, y1, ddx, ddy, ooa, q1, q2 = (cf[:, k, None].astype(_f32) for k in range(7))
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        pc = plane_coefficients(e1 * q1, e2 * q2, ddx, ddy, ooa, x1, y1)
        pq = plane_coefficients(q1, q2, ddx, ddy, ooa, x1, y1)
        i, j = np.asarray(i)[:, None], np.asarray(j)[:, None]
        rw = (_f32(1) / plane_at(*pq, i, j)).astype(_f32)
        return (plane_at(*pc, i, j) * rw).astype(_f32)


def line_depth_planes(x1, y1, z1, x2, y2, z2):
    """llvmpipe 22.3's depth of lines v1 → v2 (window, float32): lp_setup_line.c's
    linear_coef with "the preferred wide-lines formula" — z(x, y) = a0 + dadx·x + dady·y at
    the pixel (x, y) (centre x + ½, y + ½), for an x-major line dadx = (z1 − z2)·dx·(1 +
    (dy/dx)²)/(dx² + dy²), dady = 0 (y-major: the other way round), d = v1 − v2, and a0 =
    z1 − (dadx·(x1 − ½) + dady·(y1 − ½)), all in float32 from the line's FIRST vertex: a
    line drawn the other way rounds differently (docs/GL-SEMANTICS.md §13).
    Returns (a0, dadx, dady) float32."""
    x1, y1, z1, x2, y2, z2 = (np.asarray(v, _f32) for v in (x1, y1, z1, x2, y2, z2))
    dx, dy = x1 - x2, y1 - y2
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        ooa = _f32(1) / (dx * dx + dy * dy)
        xmaj = np.abs(dx) >= np.abs(dy)
        dydx = dy / dx
        dxdy = dx / dy
        one = _f32(1)
        ddx = np.where(xmaj, dx * (one + dydx * dydx), _f32(0))
        ddy = np.where(xmaj, _f32(0), dy * (one + dxdy * dxdy))
        da = z1 - z2
        dadx = (da * ddx * ooa).astype(_f32)
        dady = (da * ddy * ooa).astype(_f32)
        half = _f32(0.5)
        a0 = (z1 - (dadx * (x1 - half) + dady * (y1 - half))).astype(_f32)
    return a0, dadx, dady


def depth_frame(a0, gx, gy) -> np.ndarray:
    """(Q, 4, 3) corner values (z, x, y) whose plane, as the triangle rasterizer fits it
    through any three corners of a quad split (0, 2, 1) + (0, 3, 2), is exactly z = a0 +
    gx·i + gy·j at pixel (i, j) — llvmpipe's line and point coefficients, bit for bit.

    The corners sit on a square of side s = 2ᵏ from (½, ½), s chosen so that g·s has a0's
    exponent: with one of gx, gy zero (a line's; both for a point) every step of the fit
    (a0 + g·s, the differences, the 2×2 solve by s²) is then exact in float64."""
    a0, gx, gy = (np.asarray(v, np.float64) for v in (a0, gx, gy))
    g = np.where(gx != 0, gx, gy)
    with np.errstate(divide="ignore"):
        k = np.where((g != 0) & (a0 != 0), np.frexp(a0)[1] - np.frexp(g)[1], 0)
    s = np.ldexp(1.0, np.clip(k, -40, 40))
    zx, zy = gx * s, gy * s
    out = np.empty(a0.shape + (4, 3))
    half = 0.5
    out[..., 0, :] = np.stack([a0, np.full_like(a0, half), np.full_like(a0, half)], -1)
    out[..., 1, :] = np.stack([a0 + zx, half + s, np.full_like(a0, half)], -1)
    out[..., 2, :] = np.stack([a0 + zx + zy, half + s, half + s], -1)
    out[..., 3, :] = np.stack([a0 + zy, np.full_like(a0, half), half + s], -1)
    return out


def _distances(c32: np.ndarray, planes: np.ndarray | None) -> np.ndarray:
    """float32 distances (..., 6 + P) of clip-space points to the view volume's planes
    (Mesa's draw order: x ≤ w, x ≥ −w, y ≤ w, y ≥ −w, z ≥ −w, z ≤ w), then user planes
    given in clip space (P, 4); ≥ 0 inside."""
    x, y, z, w = c32[..., 0], c32[..., 1], c32[..., 2], c32[..., 3]
    d = [w - x, x + w, w - y, y + w, z + w, w - z]
    if planes is not None:
        for p in planes.astype(_f32):
            d.append(x * p[0] + y * p[1] + z * p[2] + w * p[3])
    return np.stack(d, axis=-1)


def clip_segments(a: np.ndarray, b: np.ndarray, planes: np.ndarray | None = None):
    """Clip segments a→b (L, 4) against the view volume (and user planes, clip space) as
    Mesa's draw clipper does: float32 distances, t0 from a and t1 from b, the segment
    discarded once t0 + t1 ≥ 1. Returns keep (L,) bool, the clipped endpoints (L, 4)
    float64, the weight of b in each endpoint (L,), (L,) and whether the clipper moved
    each endpoint (L,), (L,) bool."""
    a32, b32 = a.astype(_f32), b.astype(_f32)
    da, db = _distances(a32, planes), _distances(b32, planes)
    with np.errstate(divide="ignore", invalid="ignore"):
        t0 = np.where(da < 0, da / (da - db), _f32(0)).max(axis=1, initial=_f32(0))
        t1 = np.where(db < 0, db / (db - da), _f32(0)).max(axis=1, initial=_f32(0))
    out_a, out_b = (da < 0).any(axis=1), (db < 0).any(axis=1)
    # both ends outside one plane: the clipmasks intersect, the line is rejected whole
    # (also when their distances are equal and t would be 0 / 0)
    keep = ~(t0 + t1 >= 1) & np.isfinite(t0) & np.isfinite(t1) & ~((da < 0) & (db < 0)).any(axis=1)
    # Mesa discards as soon as the running t0 + t1 reaches 1; with maxima that is the end.
    ca = np.where(out_a[:, None], a32 + t0[:, None] * (b32 - a32), a32).astype(np.float64)
    cb = np.where(out_b[:, None], b32 + t1[:, None] * (a32 - b32), b32).astype(np.float64)
    wa = np.where(out_a, t0, 0).astype(np.float64)
    wb = np.where(out_b, 1.0 - t1.astype(np.float64), 1.0)
    return keep, ca, cb, wa, wb, out_a, out_b


def _sign(v):
    return v >= 0


def _diamond_x(x1d, y1d, x2d, y2d, y1, y2, dx, dy, dydx):
    """draw_start, draw_end of an x-major line's diamond-exit tests (lp_setup_line.c):
    xNd/yNd the endpoints' offsets from their pixel centre, d = v1 − v2."""
    i1 = (y1 - np.floor(y1)) + x1d * dydx
    i2 = (y2 - np.floor(y2)) + x2d * dydx
    start = np.where(np.abs(x1d) + np.abs(y1d) < 0.5, True,
                     np.where(_sign(x1d) == _sign(-dx), False,
                              np.where(_sign(-y1d) != _sign(dy), True, (i1 < 1) & (i1 > 0))))
    end = np.where(np.abs(x2d) + np.abs(y2d) < 0.5, False,
                   np.where(_sign(x2d) != _sign(-dx), False,
                            np.where(_sign(-y2d) == _sign(dy), True, (i2 < 1) & (i2 > 0))))
    return start, end


def _diamond_y(x1d, y1d, x2d, y2d, x1, x2, dx, dy, dxdy):
    """The y-major line's tests (their own sign pattern, and ≥ 0 at the end's crossing)."""
    i1 = (x1 - np.floor(x1)) + y1d * dxdy
    i2 = (x2 - np.floor(x2)) + y2d * dxdy
    start = np.where(np.abs(x1d) + np.abs(y1d) < 0.5, True,
                     np.where(_sign(-y1d) == _sign(dy), False,
                              np.where(_sign(x1d) != _sign(-dx), True, (i1 < 1) & (i1 > 0))))
    end = np.where(np.abs(x2d) + np.abs(y2d) < 0.5, False,
                   np.where(_sign(-y2d) != _sign(dy), False,
                            np.where(_sign(x2d) == _sign(-dx), True, (i2 < 1) & (i2 >= 0))))
    return start, end


def line_quads(x1, y1, x2, y2, width: float):
    """The quad llvmpipe rasterizes for each line (x1, y1) → (x2, y2) (window, float32).

    Non-rectangular (aliased) lines: the diamond-exit tests decide whether each end's
    pixel is drawn, the quad's ends move by half a pixel along the major axis where the
    plain quad would decide otherwise, and its sides sit round(width)/2 pixels either side
    along the minor axis. Returns keep (L,) (a zero-length line draws nothing), the corners'
    fixed-point X, Y (L, 4) int64 (pixel centre i at 256·i) and u (L, 4) float64, the
    corner's parameter along the line's major axis from v1 (0) to v2 (1).
    """
    x1, y1, x2, y2 = (np.asarray(v, _f32) for v in (x1, y1, x2, y2))
    dx, dy = x1 - x2, y1 - y2
    keep = (dx * dx + dy * dy) != 0
    half = _f32(0.5)
    x1d = x1 - np.floor(x1) - half
    y1d = y1 - np.floor(y1) - half
    x2d = x2 - np.floor(x2) - half
    y2d = y2 - np.floor(y2) - half
    fw = int(_iround(max(1.0, float(width)))) * FIXED_ONE  # the width as a whole number
    xmaj = np.abs(dx) >= np.abs(dy)
    with np.errstate(divide="ignore", invalid="ignore"):
        dydx = np.where(dx != 0, dy / dx, _f32(0)).astype(_f32)
        dxdy = np.where(dy != 0, dx / dy, _f32(0)).astype(_f32)

    # x-major
    y2dx = np.where((y2d == -0.5) & (dy < 0), half, y2d)
    s_x, e_x = _diamond_x(x1d, y1d, x2d, y2dx, y1, y2, dx, dy, dydx)
    x2dy = np.where((x2d == -0.5) & (dx < 0), half, x2d)
    s_y, e_y = _diamond_y(x1d, y1d, x2dy, y2d, x1, x2, dx, dy, dxdy)
    start = np.where(xmaj, s_x, s_y)
    end = np.where(xmaj, e_x, e_y)

    zero = np.zeros_like(x1)
    # Are the ends drawn already? (Mesa 22.3's tests: sign(v) is v >= 0)
    # x-major (llvmpipe swaps so that v1 is the right end when dx < 0)
    sw_x = dx < 0
    wds = _sign(-x1d) != _sign(dx)
    wde = (_sign(x2d) == _sign(-dx)) | (x2d == 0)
    fix_s, fix_e = wds != start, wde != end
    xo_s = np.where(sw_x, -x1d - half, -x1d + half)  # the start's correction
    xo_e = np.where(sw_x, -x2d - half, -x2d + half)
    # the start (orig v1) is the quad's first end unless swapped
    xoff_a = np.where(sw_x, np.where(fix_e, xo_e, zero), np.where(fix_s, xo_s, zero))
    xoff_b = np.where(sw_x, np.where(fix_s, xo_s, zero), np.where(fix_e, xo_e, zero))
    # y-major (swap so that v1 is the lower end when dy > 0)
    sw_y = dy > 0
    wds_y = _sign(y1d) == _sign(dy)
    wde_y = (_sign(-y2d) == _sign(dy)) | (y2d == 0)
    fix_sy, fix_ey = wds_y != start, wde_y != end
    yo_s = np.where(sw_y, -y1d + half, -y1d - half)
    yo_e = np.where(sw_y, -y2d + half, -y2d - half)
    yoff_a = np.where(sw_y, np.where(fix_ey, yo_e, zero), np.where(fix_sy, yo_s, zero))
    yoff_b = np.where(sw_y, np.where(fix_sy, yo_s, zero), np.where(fix_ey, yo_e, zero))

    swap = np.where(xmaj, sw_x, sw_y)
    ax, ay = np.where(swap, x2, x1), np.where(swap, y2, y1)
    bx, by = np.where(swap, x1, x2), np.where(swap, y1, y2)
    # major offsets and the minor ones that follow them along the line
    off_ax = np.where(xmaj, xoff_a, yoff_a * dxdy)
    off_ay = np.where(xmaj, xoff_a * dydx, yoff_a)
    off_bx = np.where(xmaj, xoff_b, yoff_b * dxdy)
    off_by = np.where(xmaj, xoff_b * dydx, yoff_b)
    Xa, Ya = _snap(ax + off_ax - half), _snap(ay + off_ay - half)
    Xb, Yb = _snap(bx + off_bx - half), _snap(by + off_by - half)
    # After the swap the quad runs from the right end (x-major) or the lower end (y-major)
    # in llvmpipe's fixed orientation; end offsets that cross over leave it inside out,
    # which covers nothing there (the triangle rasterizer would draw it reversed).
    keep = keep & np.where(xmaj, Xa > Xb, Ya < Yb)
    h = fw // 2
    hx = np.where(xmaj, 0, h)
    hy = np.where(xmaj, h, 0)
    X = np.stack([Xa - hx, Xb - hx, Xb + hx, Xa + hx], axis=1)
    Y = np.stack([Ya - hy, Yb - hy, Yb + hy, Ya + hy], axis=1)
    # corner parameter along the major axis, from the original v1 to v2
    with np.errstate(divide="ignore", invalid="ignore"):
        cx = X / FIXED_ONE + 0.5
        cy = Y / FIXED_ONE + 0.5
        ux = (cx - x1.astype(np.float64)[:, None]) / (x2 - x1).astype(np.float64)[:, None]
        uy = (cy - y1.astype(np.float64)[:, None]) / (y2 - y1).astype(np.float64)[:, None]
    u = np.where(xmaj[:, None], ux, uy)
    u = np.where(keep[:, None], u, 0.0)
    return keep, X, Y, u


def point_quads(x, y, size: float):
    """The pixel squares llvmpipe draws for non-sprite points of ``size`` at window (x, y)
    (float32): GL 2.1 §3.4's rule for aliased points, as llvmpipe's legacy points do it.

    ``size``: one for all points or one per point (P,). The size is rounded to a whole
    number w ≥ 1 (halves down); an odd w is centred on
    the pixel holding the point, an even one on the nearest pixel corner. Returns the
    squares' fixed-point corners X, Y (P, 4) int64 (pixel centre i at 256·i), pixel
    edges half a pixel outside the centres they cover.
    """
    x, y = np.asarray(x, _f32), np.asarray(y, _f32)
    fw = np.maximum(FIXED_ONE, (_snap(size) + FIXED_ONE // 2 - 1) & ~(FIXED_ONE - 1))
    iw = fw // FIXED_ONE
    x0, y0 = _snap(x), _snap(y)
    odd = (iw & 1) == 1   # (w = 1 included: (x0 >> 8) − 0)
    bx = np.where(odd, (x0 >> 8) - (iw - 1) // 2, ((x0 + 128) >> 8) - iw // 2)
    by = np.where(odd, (y0 >> 8) - (iw - 1) // 2, ((y0 + 128) >> 8) - iw // 2)
    lo_x, hi_x = bx * FIXED_ONE - 128, (bx + iw) * FIXED_ONE - 128
    lo_y, hi_y = by * FIXED_ONE - 128, (by + iw) * FIXED_ONE - 128
    X = np.stack([lo_x, hi_x, hi_x, lo_x], axis=1)
    Y = np.stack([lo_y, lo_y, hi_y, hi_y], axis=1)
    return X, Y


def corners_to_clip(X, Y, zw, q, viewport, depth_range) -> np.ndarray:
    """Clip coordinates (4Q, 4) whose window positions are the fixed-point corners X, Y
    (Q, 4), with window depth zw and 1/w q per corner (Q, 4)."""
    vx, vy, vw, vh, zn, zf = _viewport_constants(viewport, depth_range)
    w = 1.0 / q
    xw = X / FIXED_ONE + 0.5
    yw = Y / FIXED_ONE + 0.5
    xn = (xw - vx) * (2.0 / vw) - 1.0
    yn = (yw - vy) * (2.0 / vh) - 1.0
    zn_ = np.clip((zw - (zn + zf) / 2) / ((zf - zn) / 2), -1.0, 1.0) if zf != zn else np.zeros_like(zw)
    out = np.stack([xn * w, yn * w, zn_ * w, w], axis=-1)
    return out.reshape(-1, 4)


def _tris(Q: int) -> np.ndarray:
    return (QUAD_TRIANGLES[None] + 4 * np.arange(Q, dtype=np.int64)[:, None, None]).reshape(-1, 3)


def _group_counters(length: np.ndarray, group: np.ndarray) -> np.ndarray:
    """The stipple counter at the start of each segment: the float32 running sum of
    ``length`` over the segments before it in its group (groups contiguous, in order)."""
    counter = np.zeros_like(length)
    starts = np.flatnonzero(np.r_[True, group[1:] != group[:-1]])
    sizes = np.diff(np.r_[starts, group.shape[0]])
    big = sizes > 4
    for s0, n in zip(starts[big], sizes[big], strict=True):   # a strip: one sequential sum
        counter[s0 + 1:s0 + n] = np.cumsum(length[s0:s0 + n - 1], dtype=_f32)
    small = starts[~big]
    run = np.zeros_like(length[small])
    for k in range(1, 5):                                      # short groups, side by side
        m = sizes[~big] > k
        run = np.where(m, run + np.where(m, length[np.minimum(small + k - 1, length.shape[0] - 1)],
                                         _f32(0)), run)
        counter[small[m] + k] = run[m]
    return counter


def stipple_segments(x1, y1, x2, y2, group, factor: int, pattern: int,
                     euclidean: bool = False):
    """The "on" pieces of stippled lines (the draw module's stipple stage, §3.5.2).

    A line of window length ℓ = max(|dx|, |dy|) covers ⌈ℓ⌉ pattern steps from the group's
    counter c (the steps of the lines before it in its strip, reset by each GL_LINES
    segment); step i is on when bit ((c + i) / factor) mod 16 of the pattern is set. Each run of on steps
    [i₀, i₁) is a line of its own from t = i₀/ℓ to i₁/ℓ (1 for a run reaching the end).
    Returns (source line (S,), t0 (S,), t1 (S,)) float32.
    """
    x1, y1, x2, y2 = (np.asarray(v, _f32) for v in (x1, y1, x2, y2))
    if euclidean:   # smooth (rectangular) lines: the stage measures them by their length
        dx, dy = x2 - x1, y2 - y1
        length = np.sqrt(dx * dx + dy * dy).astype(_f32)
    else:
        length = np.maximum(np.abs(x1 - x2), np.abs(y1 - y2)).astype(_f32)
    fin = np.isfinite(length)
    steps = np.where(fin, np.ceil(np.where(fin, length, 0)), 0).astype(np.int64)
    # Mesa 22.3 counts whole steps: the counter advances by ⌈ℓ⌉ per line (measured)
    counter = _group_counters(steps.astype(_f32), np.asarray(group))
    line = np.repeat(np.arange(length.shape[0]), steps)
    first = np.repeat(np.cumsum(steps) - steps, steps)
    i = np.arange(line.shape[0]) - first
    bit = ((np.trunc(counter).astype(np.int64)[line] + i) // int(factor)) & 15
    on = ((int(pattern) >> bit) & 1).astype(bool)
    prev_on = np.r_[False, on[:-1]] & (i > 0)
    next_on = np.r_[on[1:], False] & (i < steps[line] - 1)
    begin = np.flatnonzero(on & ~prev_on)
    end = np.flatnonzero(on & ~next_on)
    src = line[begin]
    ell = length[src]
    t0 = (i[begin].astype(_f32) / ell).astype(_f32)
    last = i[end] == steps[src] - 1
    t1 = np.where(last, _f32(1), ((i[end] + 1).astype(_f32) / ell)).astype(_f32)
    return src, t0, t1


def _smooth_line_quads(x1, y1, z1, q1, wa, x2, y2, z2, q2, wb, idx, width, viewport,
                       depth_range) -> Quads:
    """Antialiased lines (the draw module's aaline stage): a rectangle half a pixel longer
    than the line at each end and half-width 1 (width ≤ 1) or width/2 + ½ across it, in
    float32 window coordinates, drawn as the two triangles (2, 1, 0), (3, 1, 2) by the
    triangle rasterizer; corners 0, 1 carry v1's attributes, 2, 3 v2's. Each corner also
    carries (s, w, t, l): its distance across (∓w) and along (∓l) the rectangle from its
    centre, w the half-width and l = ℓ/2 + ½; :func:`smooth_line_coverage` of their
    perspective-correct interpolation multiplies the fragment's alpha (measured)."""
    dx, dy = (x2 - x1).astype(_f32), (y2 - y1).astype(_f32)
    length = np.sqrt(dx * dx + dy * dy).astype(_f32)
    ok = length > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        c, s = (dx / length).astype(_f32), (dy / length).astype(_f32)
    tw = _f32(1.0) if width <= 1.0 else _f32(0.5) * _f32(width) + _f32(0.5)
    tl = _f32(0.5)
    px = np.stack([x1 + (-tl * c - tw * s), x1 + (-tl * c + tw * s),
                   x2 + (tl * c - tw * s), x2 + (tl * c + tw * s)], 1).astype(_f32)
    py = np.stack([y1 + (-tl * s + tw * c), y1 + (-tl * s - tw * c),
                   y2 + (tl * s + tw * c), y2 + (tl * s - tw * c)], 1).astype(_f32)
    sel = np.flatnonzero(ok)
    px, py = px[sel], py[sel]
    pair = np.array([0, 0, 1, 1])
    zw = np.stack([z1, z2], 1)[sel][:, pair]
    q = np.stack([q1, q2], 1)[sel][:, pair]
    weight = np.stack([wa, wb], 1)[sel][:, pair]
    vx, vy, vw, vh, zn, zf = _viewport_constants(viewport, depth_range)
    w = 1.0 / q
    xn = (px.astype(np.float64) - vx) * (2.0 / vw) - 1.0
    yn = (py.astype(np.float64) - vy) * (2.0 / vh) - 1.0
    zc = np.clip((zw - (zn + zf) / 2) / ((zf - zn) / 2), -1, 1) if zf != zn else np.zeros_like(zw)
    clip = np.stack([xn * w, yn * w, zc * w, w], -1).reshape(-1, 4)
    base = 4 * np.arange(sel.shape[0], dtype=np.int64)[:, None, None]
    tris = (np.array([[[2, 1, 0], [3, 1, 2]]], np.int64) + base).reshape(-1, 3)
    hw = np.float32(tw)
    hl = (_f32(0.5) * length[sel] + _f32(0.5)).astype(_f32)
    # a line (or stipple piece) shorter than a pixel: Mesa 22.3's coverage along it is
    # (l − |t|)·ℓ/l, as if its texcoord ran to ±ℓ (measured, docs/GL-SEMANTICS.md §20)
    hl = np.where(length[sel] < 1, length[sel], hl).astype(_f32)
    aa = np.zeros((sel.shape[0], 4, 4), _f32)
    aa[:, :, 0] = np.array([-1, 1, -1, 1], _f32) * hw
    aa[:, :, 1] = hw
    aa[:, :, 2] = np.array([-1, -1, 1, 1], _f32)[None, :] * hl[:, None]
    aa[:, :, 3] = hl[:, None]
    return Quads(clip=clip, tris=tris, prim=idx[sel], weight=weight.reshape(-1),
                 aa=aa.reshape(-1, 4))


def smooth_line_coverage(aa_at: np.ndarray) -> np.ndarray:
    """The aaline fragment shader's coverage from the interpolated (s, w, t, l):
    sat(w − |s|) · sat(l − |t|), float32 (the fragment's alpha is multiplied by it)."""
    a = aa_at.astype(_f32)
    one, zero = _f32(1), _f32(0)
    c1 = np.clip(a[:, 1] - np.abs(a[:, 0]), zero, one)
    c2 = np.clip(a[:, 3] - np.abs(a[:, 2]), zero, one)
    return (c1 * c2).astype(_f32)


def lines(clip: np.ndarray, seg: np.ndarray, viewport, depth_range, width: float,
          planes: np.ndarray | None = None, stipple=None, smooth: bool = False,
          clipped: bool = False, zoff: np.ndarray | None = None) -> Quads:
    """Quads for segments seg (L, 2) into clip-space vertices clip (N, 4): clipped, set up
    as llvmpipe's aliased lines of ``width``; ``stipple`` = (factor, pattern, group (L,)):
    cut into the pattern's pieces first (:func:`stipple_segments`); ``smooth``: as the
    antialiased lines of :func:`_smooth_line_quads`; ``clipped``: the segments come
    clipped already (the edges of clipped polygons), none is clipped again; ``zoff`` (L,):
    a polygon offset added to both ends' float32 window z, clamped to [0, 1] (the draw
    module's offset stage)."""
    a, b = clip[seg[:, 0]], clip[seg[:, 1]]
    if clipped:
        keep, ca, cb = np.ones(a.shape[0], bool), a, b
        wa, wb = np.zeros(a.shape[0]), np.ones(a.shape[0])
        out_a = out_b = None
    else:
        keep, ca, cb, wa, wb, out_a, out_b = clip_segments(a, b, planes)
    idx = np.flatnonzero(keep)
    ca, cb, wa, wb = ca[idx], cb[idx], wa[idx], wb[idx]
    x1, y1, z1, q1 = window_positions(ca, viewport, depth_range,
                                      None if out_a is None else out_a[idx])
    x2, y2, z2, q2 = window_positions(cb, viewport, depth_range,
                                      None if out_b is None else out_b[idx])
    # the colour planes' inputs: float32 1/w of the ends, the clipper's t per end
    with np.errstate(divide="ignore"):
        r1, r2 = _f32(1) / ca[:, 3].astype(_f32), _f32(1) / cb[:, 3].astype(_f32)
    ta = (np.where(out_a[idx], wa, 0) if out_a is not None else wa).astype(_f32)
    tb = (np.where(out_b[idx], 1.0 - wb, 0) if out_b is not None else 1.0 - wb).astype(_f32)
    s0, s1 = np.zeros(idx.shape[0], _f32), np.ones(idx.shape[0], _f32)
    z1, z2 = z1.astype(_f32), z2.astype(_f32)
    if zoff is not None:
        o = np.asarray(zoff, _f32)[idx]
        z1 = np.clip(z1 + o, _f32(0), _f32(1)).astype(_f32)
        z2 = np.clip(z2 + o, _f32(0), _f32(1)).astype(_f32)
    if stipple is not None:
        factor, pattern, group = stipple
        src, t0, t1 = stipple_segments(x1, y1, x2, y2, group[idx], factor, pattern, smooth)
        dx, dy = (x2 - x1)[src], (y2 - y1)[src]
        x1s = np.where(t0 > 0, x1[src] + t0 * dx, x1[src])
        y1s = np.where(t0 > 0, y1[src] + t0 * dy, y1[src])
        x2s = np.where(t1 < 1, x1[src] + t1 * dx, x2[src])
        y2s = np.where(t1 < 1, y1[src] + t1 * dy, y2[src])
        dz = (z2 - z1)[src]    # the stage's screen_interp, float32
        z1s = np.where(t0 > 0, z1[src] + t0 * dz, z1[src]).astype(_f32)
        z2s = np.where(t1 < 1, z1[src] + t1 * dz, z2[src]).astype(_f32)
        t0d, t1d = t0.astype(np.float64), t1.astype(np.float64)

        def lerp(v1, v2, t):
            return v1[src] + t * (v2[src] - v1[src])
        q1, q2 = lerp(q1, q2, t0d), lerp(q1, q2, t1d)
        wa, wb = lerp(wa, wb, t0d), lerp(wa, wb, t1d)
        r1s = np.where(t0 > 0, _lerp32(r1[src], r2[src], t0), r1[src])
        r2s = np.where(t1 < 1, _lerp32(r1[src], r2[src], t1), r2[src])
        r1, r2, ta, tb, s0, s1 = r1s, r2s, ta[src], tb[src], t0, t1
        x1, y1, x2, y2, z1, z2, idx = x1s, y1s, x2s, y2s, z1s, z2s, idx[src]
    if smooth:
        return _smooth_line_quads(x1, y1, z1.astype(np.float64), q1, wa, x2, y2,
                                  z2.astype(np.float64), q2, wb, idx, width, viewport,
                                  depth_range)
    ok, X, Y, u = line_quads(x1, y1, x2, y2, width)
    a0, gx, gy = line_depth_planes(x1[ok], y1[ok], z1[ok], x2[ok], y2[ok], z2[ok])
    cf = np.stack([x1[ok], y1[ok], *line_gradient(x1[ok], y1[ok], x2[ok], y2[ok]), r1[ok],
                   r2[ok], ta[ok], tb[ok], s0[ok], s1[ok]], 1).astype(_f32)
    idx, X, Y, u = idx[ok], X[ok], Y[ok], u[ok]
    z1, z2 = z1.astype(np.float64), z2.astype(np.float64)
    z1, z2, q1, q2, wa, wb = (v[ok][:, None] for v in (z1, z2, q1, q2, wa, wb))
    q = q1 + u * (q2 - q1)
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(q != 0, u * q2 / q, u)      # perspective-correct share of v2
    weight = wa + s * (wb - wa)
    # A short, steep line whose 1/w, extrapolated to a corner beyond an end (the quad's
    # ends move up to a pixel past the vertices), reaches 0 has no clip-space corner the
    # rasterizer would keep (w ≤ 0 is clipped away): such a quad is given w = 1 at all
    # corners and the affine share of v2. Its coverage is unchanged, and its colours and
    # depth come from llvmpipe's planes (cframe, zframe) at the pixels, not the corners.
    bad = ~(q > 0).all(axis=1)
    if bad.any():
        q = np.where(bad[:, None], 1.0, q)
        weight = np.where(bad[:, None], wa + u * (wb - wa), weight)
    zw = z1 + u * (z2 - z1)
    return Quads(clip=corners_to_clip(X, Y, zw, q, viewport, depth_range),
                 tris=_tris(idx.shape[0]), prim=idx, weight=weight.reshape(-1),
                 zframe=depth_frame(a0, gx, gy).reshape(-1, 3), cframe=np.repeat(cf, 4, 0))


def smooth_point_fragments(x, y, size, per_vertex: bool = False):
    """The fragments of antialiased points at window (x, y) (the draw module's aapoint
    stage; ``size`` one for all or one per point): a square of half-side r = 1 (size ≤ 2)
    or size / 2 around the point (``per_vertex``: the vertices' own sizes, always size / 2,
    as aapoint_point takes them), drawn as
    two triangles (vertices snapped to even, the triangle fill rule), and per fragment
    d = s² + t² with (s, t) = (centre − point) / r: killed where d > 1, coverage 1 where
    d ≤ k = (1 − 1/r)², (1 − d) / (1 − k) between (the stage's alpha factor, which Mesa
    22.3's image does not show: measured).

    Returns (point (F,), pixel column (F,), row (F,), coverage (F,) float32).
    """
    x, y = np.asarray(x, _f32), np.asarray(y, _f32)
    size = np.broadcast_to(np.asarray(size, _f32), x.shape)
    r = np.where((size <= 2.0) & (not per_vertex), _f32(1.0), _f32(0.5) * size).astype(_f32)
    inv = (_f32(1) / r).astype(_f32)
    k = (_f32(1) - _f32(2) * inv + inv * inv).astype(_f32)
    half = _f32(0.5)

    def snap(v):
        return np.rint((v - half) * _f32(FIXED_ONE)).astype(np.int64)

    X0, X1, Y0, Y1 = snap(x - r), snap(x + r), snap(y - r), snap(y + r)
    i0, i1 = -(-X0 // FIXED_ONE), -(-X1 // FIXED_ONE)     # left / bottom edges inclusive
    j0, j1 = -(-Y0 // FIXED_ONE), -(-Y1 // FIXED_ONE)
    nx, ny = np.maximum(i1 - i0, 0), np.maximum(j1 - j0, 0)
    n = nx * ny
    pt = np.repeat(np.arange(x.shape[0]), n)
    f = np.arange(pt.shape[0]) - np.repeat(np.cumsum(n) - n, n)
    col = i0[pt] + f % np.maximum(nx[pt], 1)
    row = j0[pt] + f // np.maximum(nx[pt], 1)
    inv, k = inv[pt], k[pt]
    s = ((col.astype(_f32) + half) - x[pt]) * inv
    t = ((row.astype(_f32) + half) - y[pt]) * inv
    d = s * s + t * t
    with np.errstate(divide="ignore", invalid="ignore"):   # (k = 1 where r = 1: d ≤ k wins)
        cov = np.where(d <= k, _f32(1), (_f32(1) - d) * (_f32(1) / (_f32(1) - k))).astype(_f32)
    keep = ~(d > 1)
    return pt[keep], col[keep], row[keep], cov[keep]


def points(clip: np.ndarray, idx: np.ndarray, viewport, depth_range, size,
           planes: np.ndarray | None = None, smooth: bool = False,
           clipped: bool = False, zoff: np.ndarray | None = None,
           per_vertex: bool = False) -> Quads:
    """Squares for the points clip[idx] (a point outside the view volume or a user plane
    is discarded, §2.12); ``smooth``: one pixel square per fragment of the antialiased
    point, with its coverage (:func:`smooth_point_fragments`). A point's depth is its
    vertex's float32 window z (``zoff`` (P,): plus a polygon offset, clamped to [0, 1]);
    ``size``: one for all points or one per point (P,) (distance attenuation, §25.2)."""
    p = clip[idx]
    inside = np.isfinite(p).all(axis=1)
    if not clipped:   # (the vertices of clipped polygons are not clipped again)
        inside &= (_distances(p.astype(_f32), planes) >= 0).all(axis=1)
    sel = np.flatnonzero(inside)
    p = p[sel]
    if np.ndim(size):
        size = np.asarray(size, _f32)[sel]
    x, y, zw, q = window_positions(p, viewport, depth_range)
    if zoff is not None:
        zw = np.clip(zw.astype(_f32) + np.asarray(zoff, _f32)[sel], _f32(0),
                     _f32(1)).astype(np.float64)
    if smooth:
        pt, col, row, cov = smooth_point_fragments(x, y, size, per_vertex)
        lo, hi = col * FIXED_ONE - 128, col * FIXED_ONE + 128
        bo, to = row * FIXED_ONE - 128, row * FIXED_ONE + 128
        X = np.stack([lo, hi, hi, lo], axis=1)
        Y = np.stack([bo, bo, to, to], axis=1)
        zero = np.zeros(pt.shape[0])
        return Quads(clip=corners_to_clip(X, Y, np.repeat(zw[pt, None], 4, 1),
                                          np.repeat(q[pt, None], 4, 1), viewport, depth_range),
                     tris=_tris(pt.shape[0]), prim=sel[pt], weight=np.zeros(4 * pt.shape[0]),
                     zframe=depth_frame(zw[pt], zero, zero).reshape(-1, 3))
    X, Y = point_quads(x, y, size)
    zero = np.zeros(sel.shape[0])
    return Quads(clip=corners_to_clip(X, Y, np.repeat(zw[:, None], 4, 1),
                                      np.repeat(q[:, None], 4, 1), viewport, depth_range),
                 tris=_tris(sel.shape[0]), prim=sel, weight=np.zeros(4 * sel.shape[0]),
                 zframe=depth_frame(zw, zero, zero).reshape(-1, 3))
