"""Texturing of the visibility path's winners (GL 2.1 §3.8): the core renderer's textures.

The visibility path keeps one winning fragment per pixel; texturing is a function of the
fragment alone, so it runs on the winner. For every pixel whose winner's triangle has
texture coordinates, :func:`texels` computes (s/q, t/q) from the winning bin entry's
constants exactly as the ordered path does (``phong.pipeline.fragment``: the same
perspective-correct weights, the level of detail once per 2×2 quad from the entry's own
interpolation at the quad's first pixel and its right and upper neighbours) and filters
the texture with the ordered path's sampler (``fragment._lod_levels`` and the arithmetic
of ``fragment._texel``: llvmpipe's NEAREST, 8.8 fixed-point LINEAR, mipmaps, wraps; its
float sampler ``fragment._texel_f`` under CLAMP / CLAMP_TO_BORDER / MIRRORED_REPEAT),
four channels at once (``_texel4``: fragment's ``_wrap`` / ``_fetch`` / ``_lerp8`` on
indices and weights computed once; tests/test_texture.py checks it equals ``_texel``
channel by channel). :func:`modulate` then applies the environment
(GL_MODULATE by default, ``fragment._texenv``) to the primary colour and adds the
secondary one (the colour sum, §3.9): with GL_SEPARATE_SPECULAR_COLOR highlights stay
white.

The GL layer (phong.gl) does the same for a draw whose only fragment operations are
texturing and fog (:func:`visible_ok`): :func:`shade_visible` gives each winner the
colour the ordered path would (``fragment._shade_at``: texturing with any number of
units, colour sum, fog), so the draw is rasterized once by the visibility pass and each
pixel coloured once. Other draws take the ordered path.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from phong.pipeline.fragment import (
    E_BIAS,
    E_MAXLOD,
    E_MINLOD,
    F_BIAS,
    F_COLOR,
    F_KEXP,
    F_KEXP2,
    F_SCALE,
    O_FOG,
    T_ADJ,
    T_BASE,
    T_DIM,
    T_ENV,
    T_EQ,
    T_FILTER,
    T_H,
    T_LAST,
    T_LBASE,
    T_LOD,
    T_MINF,
    T_MIP,
    T_ON,
    T_W,
    T_WIDE,
    T_WRAP_S,
    T_WRAP_T,
    TAB_COLS,
    TAB_PL,
    TAB_XY,
    FragmentState,
    Texture2D,
    _aos,
    _combine,
    _coord88,
    _entry_st_planes,
    _entry_xy,
    _exponent,
    _fetch,
    _lerp8,
    _lod_fpart,
    _lod_levels,
    _nearest8,
    _next_tiles,
    _shade_at,
    _st_quad_planes,
    _texel,
    _texel_f,
    _texenv,
    _wrap,
    pack_ops,
    pack_texture,
    v_decal,
)
from phong.pipeline.pixel import clamp01, lerp3, pixel_weights
from phong.pipeline.raster._kernels import (
    _entry_edges,
    _entry_setup,
    _entry_vmap,
    _tile_rect,
    entry_map,
    entry_row,
)
from phong.pipeline.raster.core import TILE, Visibility
from phong.pipeline.raster.tables import (
    AREA2,
    E1_A,
    E1_B,
    E1_C,
    E2_A,
    E2_B,
    E2_C,
    INV_W,
    TRI,
    V_XW,
    V_YW,
    VMAP,
)
from phong.runtime.jit import borrowing, f32_bits, f32_of_bits, smax, smin
from phong.runtime.threads import interleave, n_threads, ro, run_parts, run_shared

__all__ = ["texels", "modulate", "halve_linear", "visible_ok", "shade_visible"]


@njit(cache=True, inline="always")
def _st(tab, le, tcoord, v0, v1, v2, fi, fj, m00, m01, m02, m10, m11, m12, m20, m21, m22):
    """(s/q, t/q) float32 of the entry in tab[le] at pixel (fi, fj), inside the triangle or
    not (its interpolation extended: a quad's helper pixels), as the ordered path."""
    e1r, e2r, a1, a2, fa, w0, w1, w2 = entry_row(tab, le, fj)
    b0, b1, b2 = pixel_weights(e1r + fi * a1, e2r + fi * a2, fa, w0, w1, w2,
                               m00, m01, m02, m10, m11, m12, m20, m21, m22)
    q = lerp3(b0, b1, b2, tcoord[v0, 3], tcoord[v1, 3], tcoord[v2, 3])
    s = lerp3(b0, b1, b2, tcoord[v0, 0], tcoord[v1, 0], tcoord[v2, 0]) / q
    t = lerp3(b0, b1, b2, tcoord[v0, 1], tcoord[v1, 1], tcoord[v2, 1]) / q
    return np.float32(s), np.float32(t)


@njit(cache=True, inline="always")
def _bilerp(tex, tlev, lv, tenv, ia, ib, ja, jb, fu, fv, c):
    """fragment._sample's LINEAR of channel c from its four texel indices and weights."""
    top = _lerp8(fu, _fetch(tex, tlev, lv, tenv, ia, ja, c), _fetch(tex, tlev, lv, tenv, ib, ja, c))
    bot = _lerp8(fu, _fetch(tex, tlev, lv, tenv, ia, jb, c), _fetch(tex, tlev, lv, tenv, ib, jb, c))
    return _lerp8(fv, top, bot)


@njit(cache=True, inline="always")
def _sample4(tex, tlev, lv, filt, tops, tenv, s, t):
    """fragment._sample of channels 0..3 at (s, t), level lv, as 8-bit values: the same
    arithmetic (fragment's _wrap, _fetch, _lerp8 on the same texel indices and 8.8
    weights), with the coordinates and wraps computed once for the four channels
    (tests/test_texture.py checks it equals _sample channel by channel)."""
    tw, th = tlev[lv, 1], tlev[lv, 2]
    ws, wt = tops[T_WRAP_S], tops[T_WRAP_T]
    if filt == 0:
        i, j = _nearest8(s, tw, ws), _nearest8(t, th, wt)
        return (_fetch(tex, tlev, lv, tenv, i, j, 0), _fetch(tex, tlev, lv, tenv, i, j, 1),
                _fetch(tex, tlev, lv, tenv, i, j, 2), _fetch(tex, tlev, lv, tenv, i, j, 3))
    if ws == 1:   # CLAMP: the coordinate clamped to [0, 1], the border beyond the edge
        s = min(max(s, np.float32(0.0)), np.float32(1.0))
    if wt == 1:
        t = min(max(t, np.float32(0.0)), np.float32(1.0))
    u, v = _coord88(s, tw, ws), _coord88(t, th, wt)
    i0, j0, fu, fv = u >> 8, v >> 8, u & 255, v & 255
    wsb = 2 if ws == 1 else ws
    wtb = 2 if wt == 1 else wt
    ia, ib = _wrap(i0, tw, wsb), _wrap(i0 + 1, tw, wsb)
    ja, jb = _wrap(j0, th, wtb), _wrap(j0 + 1, th, wtb)
    return (_bilerp(tex, tlev, lv, tenv, ia, ib, ja, jb, fu, fv, 0),
            _bilerp(tex, tlev, lv, tenv, ia, ib, ja, jb, fu, fv, 1),
            _bilerp(tex, tlev, lv, tenv, ia, ib, ja, jb, fu, fv, 2),
            _bilerp(tex, tlev, lv, tenv, ia, ib, ja, jb, fu, fv, 3))


@njit(cache=True, inline="always")
def _texel4(tex, tlev, tops, tenv, s, t, lv0, lv1, wmip, filt):
    """fragment._texel of channels 0..3 (level lv0, lerped toward lv1 by wmip > 0)."""
    r, g, b, a = _sample4(tex, tlev, lv0, filt, tops, tenv, s, t)
    if wmip > 0:
        r1, g1, b1, a1 = _sample4(tex, tlev, lv1, filt, tops, tenv, s, t)
        r, g, b, a = (_lerp8(wmip, r, r1), _lerp8(wmip, g, g1), _lerp8(wmip, b, b1),
                      _lerp8(wmip, a, a1))
    return r, g, b, a


@njit(cache=True, nogil=True, error_model="numpy")
def texel_rows(tex, tlev, tops, tenv, st, lv0, lv1, wmip, filt, out):
    """_texel4 at each (s, t) row of st (N, 2) float32 into out (N, 4) int64 (for tests)."""
    for p in range(st.shape[0]):
        out[p, 0], out[p, 1], out[p, 2], out[p, 3] = _texel4(
            tex, tlev, tops, tenv, st[p, 0], st[p, 1], lv0, lv1, wmip, filt)


@njit(cache=True, nogil=True, error_model="numpy")
def texel_rows_by_channel(tex, tlev, tops, tenv, st, lv0, lv1, wmip, filt, out):
    """fragment._texel channel by channel, as texel_rows (for tests)."""
    for p in range(st.shape[0]):
        for c in range(4):
            out[p, c] = _texel(tex, tlev, tops, tenv, st[p, 0], st[p, 1], lv0, lv1, wmip,
                               filt, c)


@njit(cache=True, nogil=True, error_model="numpy")
def texel_rows_f(tex, tlev, tops, tenv, st, lv0, lv1, fpart, filt, out):
    """fragment._texel_f (llvmpipe's float sampler) at each (s, t) row of st into out
    (N, 4) float32 (for tests)."""
    for p in range(st.shape[0]):
        for c in range(4):
            out[p, c] = _texel_f(tex, tlev, tops, tenv, st[p, 0], st[p, 1], np.float32(0.0),
                                 lv0, lv1, np.float32(fpart), filt, c)


@njit(cache=True, nogil=True, error_model="numpy")
def texel_tiles(T, V, stris, verts, sweight, sorig, tile_start, items, region, ts, ntx, W,
                vis, max_entries, tiles, tris, tcoord, tex, tlev, tops, tenv, out):
    """out[p] ← the filtered texel (r, g, b, a) in [0, 1] float32 (8-bit value / 255, as the
    ordered path's texture environment reads it) at every pixel p of the listed tiles that
    a triangle won (GL order, row 0 = bottom); other pixels are left as they are.
    tcoord (V, 4): (s, t, r, q) per vertex."""
    tab = np.empty((max(max_entries, 1), TAB_COLS))
    done = np.empty(max(max_entries, 1), np.bool_)
    k255 = np.float32(1.0 / 255.0)
    lod = tops[T_LOD] != 0
    aos = _aos(tops)
    minmag = not aos and tops[T_MINF] != tops[T_FILTER]
    fw, fh = np.float32(tops[T_W]), np.float32(tops[T_H])
    for q in range(tiles.shape[0]):
        k = tiles[q]
        x0, x1, y0, y1 = _tile_rect(k, region, ts, ntx)
        e_start = tile_start[k]
        ne = tile_start[k + 1] - e_start
        if ne == 0:
            continue
        for le in range(ne):
            done[le] = False
        vbase = k * ts * ts
        cur = -1
        le = 0
        m00 = m01 = m02 = m10 = m11 = m12 = m20 = m21 = m22 = 0.0
        v0 = v1 = v2 = np.int64(0)
        for j in range(y0, y1):
            fj = np.float64(j)
            rb = vbase + (j - y0) * ts - x0
            for i in range(x0, x1):
                e = np.int64(vis[rb + i])
                if e < 0:
                    continue
                if e != cur:  # the entry's constants, set up when it first wins a pixel
                    le = e - e_start
                    if not done[le]:
                        _entry_setup(items[e], T, V, stris, verts, sweight, sorig, tab, le)
                        _entry_xy(items[e], stris, verts, tab, le)
                        if lod:
                            t = np.int64(tab[le, TRI])
                            _entry_st_planes(tab, le, tcoord, tris[t, 0], tris[t, 1],
                                             tris[t, 2])
                        done[le] = True
                    m00, m01, m02, m10, m11, m12, m20, m21, m22 = entry_map(tab, le)
                    t = np.int64(tab[le, TRI])
                    v0, v1, v2 = tris[t, 0], tris[t, 1], tris[t, 2]
                    cur = e
                fi = np.float64(i)
                s, tt = _st(tab, le, tcoord, v0, v1, v2, fi, fj, m00, m01, m02, m10, m11, m12,
                            m20, m21, m22)
                lv0 = lv1 = wmip = np.int64(0)
                filt = tops[T_FILTER]
                rho2 = 0.0
                if lod:  # λ once per 2×2 quad (see phong.pipeline.fragment._shade_at)
                    qx = np.float64(i & ~1)
                    qy = np.float64(j & ~1)
                    s0, t0, sx, tx, sy, ty = _st_quad_planes(tab, le, qx, qy)
                    dsx, dtx = (sx - s0) * fw, (tx - t0) * fh
                    dsy, dty = (sy - s0) * fw, (ty - t0) * fh
                    rho2 = max(dsx * dsx + dtx * dtx, dsy * dsy + dty * dty)
                    lv0, lv1, wmip, filt = _lod_levels(tops, tenv, np.float32(rho2))
                    if minmag and filt == 0:   # fragment._unit_texel: the quad beside
                        qn = np.float64((i & ~1) ^ 2)
                        s0, t0, sx, tx, sy, ty = _st_quad_planes(tab, le, qn, qy)
                        dsx, dtx = (sx - s0) * fw, (tx - t0) * fh
                        dsy, dty = (sy - s0) * fw, (ty - t0) * fh
                        rn = max(dsx * dsx + dtx * dtx, dsy * dsy + dty * dty)
                        if _lod_levels(tops, tenv, np.float32(rn))[3] == 1:
                            filt = 2   # NEAREST through LINEAR's texels (fragment._sample_f)
                p = j * W + i
                if not aos:  # llvmpipe's float sampler (fragment._texel_f)
                    fpart = (_lod_fpart(tops, tenv, np.float32(rho2)) if lv0 != lv1
                             else np.float32(0.0))
                    for c in range(4):
                        out[p, c] = _texel_f(tex, tlev, tops, tenv, s, tt, np.float32(0.0),
                                             lv0, lv1, fpart, filt, c)
                    continue
                if wmip > 0:  # a linear mip filter: two levels
                    r, g, b, a = _texel4(tex, tlev, tops, tenv, s, tt, lv0, lv1, wmip, filt)
                else:  # one level (_texel4 without the mip weight)
                    r, g, b, a = _sample4(tex, tlev, lv0, filt, tops, tenv, s, tt)
                out[p, 0], out[p, 1] = np.float32(r) * k255, np.float32(g) * k255
                out[p, 2], out[p, 3] = np.float32(b) * k255, np.float32(a) * k255


@njit(cache=True, nogil=True, error_model="numpy")
def modulate_rows(primary, secondary, tex, tops, tenv, out):
    """out[f] ← the texture environment (tops' mode and base) of primary[f] with tex[f],
    plus secondary[f] (the colour sum, §3.9), clamped: the ordered path's arithmetic
    (``fragment._fragment_rgba`` without fog)."""
    mode, base = tops[T_ENV], tops[T_BASE]
    for f in range(primary.shape[0]):
        for c in range(4):
            v = _texenv(mode, base, np.float32(primary[f, c]), tex[f, c],
                        np.float32(tenv[c]), c == 3)
            out[f, c] = clamp01(v + np.float32(secondary[f, c]))


@njit(cache=True, inline="always")
def _plane_s(dx, dy, c, fi, fj):
    """fragment._plane_eval on the plane's three coefficients (scalars)."""
    ax = np.float32(dx * fi + c)
    return np.float32(dy * fj + np.float64(ax))


@njit(cache=True, inline="always")
def _exponent_s(x):
    """fragment._exponent of a positive float32 from its bit fields (no call): a normal
    x = 1.f·2^(E − 127) gives (E − 127, 1.f); others (subnormal, inf, NaN) go to it."""
    u = f32_bits(x)
    be = (u >> 23) & 255
    if be == 0 or be == 255:
        return _exponent(x)
    return be - 127, f32_of_bits((u & 0x7FFFFF) | 0x3F800000)


@njit(cache=True, inline="always")
def _lod_s(mip, last, eq, adj, magf, minf, minlod, bias, maxlod, rho2):
    """fragment._lod_levels on scalars (tops' T_MIP, T_LAST, T_EQ, T_ADJ, T_FILTER, T_MINF,
    tenv's E_MINLOD, E_BIAS, E_MAXLOD as float32): the same arithmetic, no array argument
    (tests/test_texture.py checks it equals _lod_levels)."""
    one = np.float32(1.0)
    fpart = np.float32(0.0)
    if eq != 0:
        lod = minlod
        positive = lod > 0
        ipart = np.int64(np.floor(lod)) if mip == 2 else np.int64(np.rint(lod))
        fpart = lod - np.float32(np.floor(lod))
    elif adj == 0 and mip != 2:
        positive = rho2 > one
        ipart = np.int64(-128)
        if rho2 > 0:
            e, m = _exponent_s(rho2)
            ipart = (e + 1) >> 1
    else:
        lod = np.float32(-128.0)
        if rho2 > 0:
            e, m = _exponent_s(rho2)
            lod = (np.float32(e) + (m - one)) * np.float32(0.5)
        if adj != 0:
            lod = lod + bias
            lod = smin(lod, maxlod)
            lod = smax(lod, minlod)
        positive = lod > 0
        if mip == 2:
            ipart = np.int64(np.floor(lod))
            fpart = lod - np.float32(np.floor(lod))
        else:
            ipart = np.int64(np.rint(lod))
    if not positive:
        return np.int64(0), np.int64(0), np.int64(0), magf
    if mip == 0:
        return np.int64(0), np.int64(0), np.int64(0), minf
    if mip == 1:
        lv = smin(smax(ipart, np.int64(0)), last)
        return lv, lv, np.int64(0), minf
    if ipart < 0:
        return np.int64(0), np.int64(0), np.int64(0), minf
    if ipart >= last:
        return last, last, np.int64(0), minf
    w = np.int64(fpart * np.float32(256.0))   # truncated (FPToSI)
    return ipart, ipart + 1, w, minf


@njit(cache=True, inline="always")
def _spread4(v):
    """An RGBA8 texel (uint32, channel c in bits 8c..8c+7) as four 16-bit lanes of a
    uint64 (channel c in bits 16c..16c+15)."""
    x = np.uint64(v)
    x = (x | (x << np.uint64(16))) & np.uint64(0x0000FFFF0000FFFF)
    return (x | (x << np.uint64(8))) & np.uint64(0x00FF00FF00FF00FF)


@njit(cache=True, inline="always")
def _lerp4(w, a, b):
    """fragment._lerp8 of the four lanes of a and b (_spread4) with one weight w < 256:
    a + ((w·(b − a) + 128) >> 8) = (a·(256 − w) + b·w + 128) >> 8 (a·256 is a multiple
    of 256, so the floor is the same), every lane's sum below 2^16: no carry between
    lanes, and the same integers as the per-channel lerp."""
    t = a * (np.uint64(256) - w) + b * w + np.uint64(0x0080008000800080)
    return (t >> np.uint64(8)) & np.uint64(0x00FF00FF00FF00FF)


@njit(cache=True, inline="always")
def _st_quad_s(pq0, pq1, pq2, ps0, ps1, ps2, pt0, pt1, pt2, pw0, pw1, pw2, unit_q, qx, qy):
    """fragment._st_quad_planes on the entry's planes as scalars (1/w, s, t, q planes'
    (dadx, dady, c)): (s0, t0, sx, tx, sy, ty), bit for bit."""
    f = np.float32
    qx1, qy1 = qx + 1.0, qy + 1.0
    rq0 = f(1.0) / _plane_s(pq0, pq1, pq2, qx, qy)
    rqx = f(1.0) / _plane_s(pq0, pq1, pq2, qx1, qy)
    rqy = f(1.0) / _plane_s(pq0, pq1, pq2, qx, qy1)
    s0 = _plane_s(ps0, ps1, ps2, qx, qy) * rq0
    sx = _plane_s(ps0, ps1, ps2, qx1, qy) * rqx
    sy = _plane_s(ps0, ps1, ps2, qx, qy1) * rqy
    t0 = _plane_s(pt0, pt1, pt2, qx, qy) * rq0
    tx = _plane_s(pt0, pt1, pt2, qx1, qy) * rqx
    ty = _plane_s(pt0, pt1, pt2, qx, qy1) * rqy
    if not unit_q:
        q0 = _plane_s(pw0, pw1, pw2, qx, qy) * rq0
        qx0 = _plane_s(pw0, pw1, pw2, qx1, qy) * rqx
        qy0 = _plane_s(pw0, pw1, pw2, qx, qy1) * rqy
        s0, sx, sy = f(s0 / q0), f(sx / qx0), f(sy / qy0)
        t0, tx, ty = f(t0 / q0), f(tx / qx0), f(ty / qy0)
    return s0, t0, sx, tx, sy, ty


@borrowing
def _entry_tex(s, T, V, tris, verts, sweight, sorig, tab, le):
    """The columns of tab[le] :func:`visible_tiles` reads that raster._kernels._entry_setup
    and fragment._entry_xy write, the same values: one fixed-point setup (_entry_xy
    repeats it) and no depth plane (a texturing pass after the depth test reads none)."""
    a, b, c = _entry_edges(s, tris, verts, tab, le)
    tab[le, TAB_XY], tab[le, TAB_XY + 1] = verts[a, V_XW], verts[a, V_YW]
    tab[le, TAB_XY + 2], tab[le, TAB_XY + 3] = verts[b, V_XW], verts[b, V_YW]
    tab[le, TAB_XY + 4], tab[le, TAB_XY + 5] = verts[c, V_XW], verts[c, V_YW]
    _entry_vmap(s, T, V, sweight, sorig, tab, le, a, b, c)


@njit(cache=True, nogil=True, error_model="numpy")
def visible_tiles(T, V, stris, verts, sweight, sorig, tile_start, items, region, ts, ntx, W,
                  vis, max_entries, tiles, otris, front_facing, attr, back_offset, flat_vertex,
                  fogmode, fp, fog, tex, tlev, tops, tenv, tcoord, color, grab):
    """color[p] ← the ordered path's colour of the fragment that won pixel p (texturing,
    colour sum, fog: ``fragment._shade_at``'s values bit for bit), for every won pixel of
    the listed tiles. Arguments as ``fragment.ordered_tiles`` (fogmode = ops[O_FOG]),
    for one 2D texture unit or none, wrapped REPEAT or CLAMP_TO_EDGE (no border texel;
    :func:`visible_shade_tiles` takes the others).

    Done here: ``fragment._unit_texel``, ``_sample`` / ``_texel``, ``_texenv_unit`` and
    ``_fragment_rgba`` written out on scalars, one tile row in two passes: the first
    interpolates each won pixel's colours, (s, t) and fog factor from the entry's
    constants (attribute differences taken once per entry, as ``lerp3`` forms them) and
    finds its levels (one λ per 2×2 quad and entry, the quad's first pixel's, kept for
    the quad's second row: :func:`_st_quad_s`, :func:`_lod_s`); the second filters,
    applies the environment, colour sum and fog and stores. The four channels of a texel
    are filtered together in 16-bit lanes of one integer (:func:`_spread4`,
    :func:`_lerp4`). Numba's inlining of a helper that takes arrays binds them to new
    variables, an atomic reference count update each (docs/PERFORMANCE.md): in the
    per-pixel loop only scalars go into helpers."""
    tab = np.empty((max(max_entries, 1), TAB_COLS))
    done = np.empty(max(max_entries, 1), np.bool_)
    tcol = np.zeros((smax(tops.shape[0], 8), 4), np.float32)
    prim = np.zeros(4, np.float32)
    tex32 = tex.reshape(-1).view(np.uint32)   # a texel's four channels as one load
    flat = flat_vertex.shape[0] > 0
    split = attr.shape[1] == 8
    kk = np.float32(1.0 / 255.0)
    tex_on = tops[0, T_ON] != 0
    top = tops[0]
    tv = tenv[0]
    lod = tex_on and top[T_LOD] != 0
    fw, fh = np.float32(top[T_W]), np.float32(top[T_H])
    lbase = top[T_LBASE]
    ws, wt = top[T_WRAP_S], top[T_WRAP_T]
    mode, base = top[T_ENV], top[T_BASE]
    ec0, ec1 = np.float32(tv[0]), np.float32(tv[1])
    ec2, ec3 = np.float32(tv[2]), np.float32(tv[3])
    fscale, fbias = np.float32(fp[F_SCALE]), np.float32(fp[F_BIAS])
    fkexp, fkexp2 = np.float32(fp[F_KEXP]), np.float32(fp[F_KEXP2])
    fr, fg, fb = np.float32(fp[F_COLOR]), np.float32(fp[F_COLOR + 1]), np.float32(fp[F_COLOR + 2])
    l_mip, l_last, l_eq, l_adj = top[T_MIP], top[T_LAST], top[T_EQ], top[T_ADJ]
    l_mag, l_min = top[T_FILTER], top[T_MINF]
    l_minlod, l_bias = np.float32(tv[E_MINLOD]), np.float32(tv[E_BIAS])
    l_maxlod = np.float32(tv[E_MAXLOD])
    # λ of the quads of the current pair of rows, by quad column: (entry, quad row, levels)
    nq = ts // 2 + 2
    lam_e = np.empty(nq, np.int64)
    lam_y = np.empty(nq, np.int64)
    lam = np.empty((nq, 4), np.int64)
    # one tile row's won pixels: x, interpolated values (phase 1), then coloured (phase 2)
    rx = np.empty(ts, np.int64)
    rv = np.empty((11, ts), np.float32)   # r g b a, secondary r g b a, s t, fog factor
    rl = np.empty((4, ts), np.int64)      # level 0, level 1, mip weight, filter
    nt = tiles.shape[0]
    shared = grab.shape[0] > 0
    q = qend = 0   # the tiles [q, qend) this thread has taken
    for it in range(nt):   # one tile an iteration (this thread takes at most nt)
        q, qend = _next_tiles(grab, shared, q, qend, it, nt)
        if q >= nt:
            break
        k = tiles[q]
        q += 1
        x0, x1, y0, y1 = _tile_rect(k, region, ts, ntx)
        e_start = tile_start[k]
        ne = tile_start[k + 1] - e_start
        if ne == 0:
            continue
        for le in range(ne):
            done[le] = False
        vbase = k * ts * ts
        cur = -1
        xb = x0 & ~np.int64(1)
        for c in range(nq):
            lam_e[c] = -1
        m00 = m01 = m02 = m10 = m11 = m12 = m20 = m21 = m22 = 0.0
        i0 = i1 = i2 = v0i = v1i = v2i = prov = np.int64(0)
        fc0 = fc1 = fc2 = np.float32(0.0)
        e1r = e2r = a1 = a2 = fa = w0 = w1 = w2 = 0.0
        pq0 = pq1 = pq2 = ps0 = ps1 = ps2 = pt0 = pt1 = pt2 = pw0 = pw1 = pw2 = 0.0
        unit_q = True
        q1 = True
        z = np.float32(0.0)
        cr0 = cr1 = cr2 = cg0 = cg1 = cg2 = cb0 = cb1 = cb2 = ca0 = ca1 = ca2 = z
        sr0 = sr1 = sr2 = sg0 = sg1 = sg2 = sb0 = sb1 = sb2 = sa0 = sa1 = sa2 = z
        tq0 = tq1 = tq2 = ts0 = ts1 = ts2 = tt0 = tt1 = tt2 = z
        le = np.int64(0)
        rowj = -1
        lv0 = lv1 = wmip = np.int64(0)
        filt = top[T_FILTER]
        for j in range(y0, y1):
            fj = np.float64(j)
            rb = vbase + (j - y0) * ts - x0
            n = 0
            for i in range(x0, x1):
                e = np.int64(vis[rb + i])
                if e < 0:
                    continue
                if e != cur:  # the entry's constants, set up when it first wins a pixel
                    le = e - e_start
                    if not done[le]:
                        _entry_tex(items[e], T, V, stris, verts, sweight, sorig, tab, le)
                        if lod:
                            t = np.int64(tab[le, TRI])
                            _entry_st_planes(tab, le, tcoord, otris[t, 0], otris[t, 1],
                                             otris[t, 2])
                        done[le] = True
                    m00, m01, m02, m10, m11, m12, m20, m21, m22 = (
                        tab[le, VMAP], tab[le, VMAP + 1], tab[le, VMAP + 2], tab[le, VMAP + 3],
                        tab[le, VMAP + 4], tab[le, VMAP + 5], tab[le, VMAP + 6],
                        tab[le, VMAP + 7], tab[le, VMAP + 8])
                    t = np.int64(tab[le, TRI])
                    off = back_offset if not front_facing[t] else 0
                    i0, i1, i2 = otris[t, 0] + off, otris[t, 1] + off, otris[t, 2] + off
                    v0i, v1i, v2i = otris[t, 0], otris[t, 1], otris[t, 2]
                    prov = (flat_vertex[t] + off) if flat else 0
                    if fogmode != 0:
                        fc0, fc1, fc2 = fog[v0i], fog[v1i], fog[v2i]
                    # lerp3's differences x1 − x0, x2 − x0 of the entry's attributes
                    cr0, cr1, cr2 = attr[i0, 0], attr[i1, 0] - attr[i0, 0], attr[i2, 0] - attr[i0, 0]
                    cg0, cg1, cg2 = attr[i0, 1], attr[i1, 1] - attr[i0, 1], attr[i2, 1] - attr[i0, 1]
                    cb0, cb1, cb2 = attr[i0, 2], attr[i1, 2] - attr[i0, 2], attr[i2, 2] - attr[i0, 2]
                    ca0, ca1, ca2 = attr[i0, 3], attr[i1, 3] - attr[i0, 3], attr[i2, 3] - attr[i0, 3]
                    if split:
                        sr0, sr1, sr2 = (attr[i0, 4], attr[i1, 4] - attr[i0, 4],
                                         attr[i2, 4] - attr[i0, 4])
                        sg0, sg1, sg2 = (attr[i0, 5], attr[i1, 5] - attr[i0, 5],
                                         attr[i2, 5] - attr[i0, 5])
                        sb0, sb1, sb2 = (attr[i0, 6], attr[i1, 6] - attr[i0, 6],
                                         attr[i2, 6] - attr[i0, 6])
                        sa0, sa1, sa2 = (attr[i0, 7], attr[i1, 7] - attr[i0, 7],
                                         attr[i2, 7] - attr[i0, 7])
                    if tex_on:
                        tq0 = tcoord[v0i, 3]
                        tq1, tq2 = tcoord[v1i, 3] - tq0, tcoord[v2i, 3] - tq0
                        ts0 = tcoord[v0i, 0]
                        ts1, ts2 = tcoord[v1i, 0] - ts0, tcoord[v2i, 0] - ts0
                        tt0 = tcoord[v0i, 1]
                        tt1, tt2 = tcoord[v1i, 1] - tt0, tcoord[v2i, 1] - tt0
                        q1 = tq0 == 1.0 and tcoord[v1i, 3] == 1.0 and tcoord[v2i, 3] == 1.0
                    if lod:
                        pq0, pq1, pq2 = tab[le, TAB_PL], tab[le, TAB_PL + 1], tab[le, TAB_PL + 2]
                        ps0, ps1, ps2 = (tab[le, TAB_PL + 3], tab[le, TAB_PL + 4],
                                         tab[le, TAB_PL + 5])
                        pt0, pt1, pt2 = (tab[le, TAB_PL + 6], tab[le, TAB_PL + 7],
                                         tab[le, TAB_PL + 8])
                        pw0, pw1, pw2 = (tab[le, TAB_PL + 9], tab[le, TAB_PL + 10],
                                         tab[le, TAB_PL + 11])
                        unit_q = tab[le, TAB_PL + 12] != 0.0
                    cur = e
                    rowj = -1
                if rowj != j:   # raster._kernels.entry_row
                    e1r = tab[le, E1_B] * fj + tab[le, E1_C]
                    e2r = tab[le, E2_B] * fj + tab[le, E2_C]
                    a1, a2, fa = tab[le, E1_A], tab[le, E2_A], tab[le, AREA2]
                    w0, w1, w2 = tab[le, INV_W], tab[le, INV_W + 1], tab[le, INV_W + 2]
                    rowj = j
                fi = np.float64(i)
                b0, b1, b2 = pixel_weights(e1r + fi * a1, e2r + fi * a2, fa, w0, w1, w2,
                                           m00, m01, m02, m10, m11, m12, m20, m21, m22)
                rx[n] = i
                # fragment._fragment_color, channels 0..3
                if flat:
                    rv[0, n], rv[1, n] = attr[prov, 0], attr[prov, 1]
                    rv[2, n], rv[3, n] = attr[prov, 2], attr[prov, 3]
                else:
                    rv[0, n] = cr0 + b1 * cr1 + b2 * cr2   # pixel.lerp3
                    rv[1, n] = cg0 + b1 * cg1 + b2 * cg2
                    rv[2, n] = cb0 + b1 * cb1 + b2 * cb2
                    rv[3, n] = ca0 + b1 * ca1 + b2 * ca2
                if split:   # the colour sum's secondary colour (§3.9)
                    if flat:
                        rv[4, n], rv[5, n] = attr[prov, 4], attr[prov, 5]
                        rv[6, n], rv[7, n] = attr[prov, 6], attr[prov, 7]
                    else:
                        rv[4, n] = sr0 + b1 * sr1 + b2 * sr2
                        rv[5, n] = sg0 + b1 * sg1 + b2 * sg2
                        rv[6, n] = sb0 + b1 * sb1 + b2 * sb2
                        rv[7, n] = sa0 + b1 * sa1 + b2 * sa2
                if tex_on:  # fragment._unit_texel of one 2D unit: (s, t) and λ
                    if q1:   # q = 1 at every vertex: q is 1 at the pixel, s/1 = s
                        rv[8, n] = ts0 + b1 * ts1 + b2 * ts2
                        rv[9, n] = tt0 + b1 * tt1 + b2 * tt2
                    else:
                        qw = tq0 + b1 * tq1 + b2 * tq2
                        rv[8, n] = np.float32((ts0 + b1 * ts1 + b2 * ts2) / qw)
                        rv[9, n] = np.float32((tt0 + b1 * tt1 + b2 * tt2) / qw)
                    if lod:   # λ once per quad and entry (its first pixel's)
                        qxi = np.int64(i) & ~np.int64(1)
                        qyi = np.int64(j) & ~np.int64(1)
                        slot = (qxi - xb) >> 1
                        if lam_e[slot] == e and lam_y[slot] == qyi:
                            lv0, lv1 = lam[slot, 0], lam[slot, 1]
                            wmip, filt = lam[slot, 2], lam[slot, 3]
                        else:
                            qx, qy = np.float64(qxi), np.float64(qyi)
                            s0, t0, sx, tx, sy, ty = _st_quad_s(pq0, pq1, pq2, ps0, ps1, ps2,
                                                                pt0, pt1, pt2, pw0, pw1, pw2,
                                                                unit_q, qx, qy)
                            dsx, dtx = (sx - s0) * fw, (tx - t0) * fh
                            dsy, dty = (sy - s0) * fw, (ty - t0) * fh
                            rho2 = smax(dsx * dsx + dtx * dtx, dsy * dsy + dty * dty)
                            lv0, lv1, wmip, filt = _lod_s(l_mip, l_last, l_eq, l_adj, l_mag,
                                                          l_min, l_minlod, l_bias, l_maxlod,
                                                          np.float32(rho2))
                            lam_e[slot], lam_y[slot] = e, qyi
                            lam[slot, 0], lam[slot, 1] = lv0, lv1
                            lam[slot, 2], lam[slot, 3] = wmip, filt
                    rl[0, n], rl[1, n], rl[2, n], rl[3, n] = lv0, lv1, wmip, filt
                if fogmode != 0:   # fragment._fog_factor
                    fcf = np.float32(lerp3(b0, b1, b2, fc0, fc1, fc2))
                    if fogmode == 1:
                        f = fcf * fscale + fbias
                    elif fogmode == 2:
                        f = np.exp2(-(fcf * fkexp))
                    else:
                        tf = fcf * fkexp2
                        f = np.exp2(-(tf * tf))
                    rv[10, n] = clamp01(np.float32(f))
                n += 1
            # phase 2: each won pixel of the row textured, colour-summed, fogged, stored
            pj = j * W
            for m in range(n):
                r, g, b, a = rv[0, m], rv[1, m], rv[2, m], rv[3, m]
                if tex_on:
                    s, tt = rv[8, m], rv[9, m]
                    mv0, mv1, mw, mf = rl[0, m], rl[1, m], rl[2, m], rl[3, m]
                    # fragment._texel: level mv0, lerped toward mv1 by mw > 0; the four
                    # channels in 16-bit lanes of one uint64 (_spread4, _lerp4)
                    g0 = g1 = np.uint64(0)
                    for nl in range(2 if mw > 0 else 1):
                        lv = (mv0 if nl == 0 else mv1) + lbase
                        loff, tw, th = tlev[lv, 0], tlev[lv, 1], tlev[lv, 2]
                        if mf == 0:   # fragment._sample's NEAREST
                            ii, jj = _nearest8(s, tw, ws), _nearest8(tt, th, wt)
                            gx = _spread4(tex32[loff + jj * tw + ii])
                        else:   # fragment._sample's 8.8 fixed-point LINEAR
                            u, v = _coord88(s, tw, ws), _coord88(tt, th, wt)
                            iu, jv = u >> 8, v >> 8
                            fu, fv = np.uint64(u & 255), np.uint64(v & 255)
                            ia, ib = _wrap(iu, tw, ws), _wrap(iu + 1, tw, ws)
                            ra = loff + _wrap(jv, th, wt) * tw
                            rb2 = loff + _wrap(jv + 1, th, wt) * tw
                            gx = _lerp4(fv, _lerp4(fu, _spread4(tex32[ra + ia]),
                                                   _spread4(tex32[ra + ib])),
                                        _lerp4(fu, _spread4(tex32[rb2 + ia]),
                                               _spread4(tex32[rb2 + ib])))
                        if nl == 0:
                            g0 = gx
                        else:
                            g1 = gx
                    if mw > 0:
                        g0 = _lerp4(np.uint64(mw), g0, g1)
                    tr = np.float32(np.int64(g0 & np.uint64(255))) * kk
                    tg = np.float32(np.int64((g0 >> np.uint64(16)) & np.uint64(255))) * kk
                    tb = np.float32(np.int64((g0 >> np.uint64(32)) & np.uint64(255))) * kk
                    ta = np.float32(np.int64(g0 >> np.uint64(48))) * kk
                    # fragment._texenv_unit of unit 0
                    if mode == 5:
                        tcol[0, 0], tcol[0, 1], tcol[0, 2], tcol[0, 3] = tr, tg, tb, ta
                        prim[0], prim[1], prim[2], prim[3] = r, g, b, a
                        r, g, b, a = _combine(top, tv, tr, tg, tb, ta, r, g, b, a, prim, tcol)
                    elif mode == 1 and base == 5:
                        r, g, b = v_decal(r, tr, ta), v_decal(g, tg, ta), v_decal(b, tb, ta)
                    else:
                        r, g, b, a = (_texenv(mode, base, r, tr, ec0, False),
                                      _texenv(mode, base, g, tg, ec1, False),
                                      _texenv(mode, base, b, tb, ec2, False),
                                      _texenv(mode, base, a, ta, ec3, True))
                if split:   # the colour sum (§3.9)
                    r = r + rv[4, m]
                    g = g + rv[5, m]
                    b = b + rv[6, m]
                    a = a + rv[7, m]
                if fogmode != 0:   # Mesa's LRP toward the fog colour
                    f = rv[10, m]
                    r = fr + f * (r - fr)
                    g = fg + f * (g - fg)
                    b = fb + f * (b - fb)
                p = pj + rx[m]
                color[p, 0], color[p, 1] = clamp01(r), clamp01(g)
                color[p, 2], color[p, 3] = clamp01(b), clamp01(a)


@njit(cache=True, nogil=True, error_model="numpy")
def visible_shade_tiles(T, V, stris, verts, sweight, sorig, tile_start, items, region, ts,
                        ntx, W, vis, max_entries, tiles, otris, front_facing, attr, back_offset,
                        flat_vertex, fogmode, fp, fog, tex, tlev, tops, tenv, tcoord, color):
    """:func:`visible_tiles` for any texture setup (several units, 1D, 3D, cube maps):
    ``fragment._shade_at`` itself at each won pixel (a kernel of its own, compiled only
    when such a draw comes: _shade_at and its samplers take long to compile)."""
    tab = np.empty((max(max_entries, 1), TAB_COLS))
    done = np.empty(max(max_entries, 1), np.bool_)
    tab0 = np.empty((1, TAB_COLS))
    tcol = np.zeros((smax(tops.shape[0], 8), 4), np.float32)
    prim = np.zeros(4, np.float32)
    flat = flat_vertex.shape[0] > 0
    split = attr.shape[1] == 8
    for q in range(tiles.shape[0]):
        k = tiles[q]
        x0, x1, y0, y1 = _tile_rect(k, region, ts, ntx)
        e_start = tile_start[k]
        ne = tile_start[k + 1] - e_start
        if ne == 0:
            continue
        for le in range(ne):
            done[le] = False
        vbase = k * ts * ts
        cur = -1
        m00 = m01 = m02 = m10 = m11 = m12 = m20 = m21 = m22 = 0.0
        i0 = i1 = i2 = v0i = v1i = v2i = prov = np.int64(0)
        fc0 = fc1 = fc2 = np.float32(0.0)
        for j in range(y0, y1):
            fj = np.float64(j)
            rb = vbase + (j - y0) * ts - x0
            for i in range(x0, x1):
                e = np.int64(vis[rb + i])
                if e < 0:
                    continue
                if e != cur:
                    le = e - e_start
                    if not done[le]:
                        _entry_setup(items[e], T, V, stris, verts, sweight, sorig, tab, le)
                        _entry_xy(items[e], stris, verts, tab, le)
                        done[le] = True
                    for c in range(TAB_COLS):
                        tab0[0, c] = tab[le, c]
                    m00, m01, m02, m10, m11, m12, m20, m21, m22 = entry_map(tab0, 0)
                    t = np.int64(tab0[0, TRI])
                    off = back_offset if not front_facing[t] else 0
                    i0, i1, i2 = otris[t, 0] + off, otris[t, 1] + off, otris[t, 2] + off
                    v0i, v1i, v2i = otris[t, 0], otris[t, 1], otris[t, 2]
                    prov = (flat_vertex[t] + off) if flat else 0
                    if fogmode != 0:
                        fc0, fc1, fc2 = fog[v0i], fog[v1i], fog[v2i]
                    cur = e
                e1r, e2r, a1, a2, fa, w0, w1, w2 = entry_row(tab0, 0, fj)
                r, g, b, a = _shade_at(attr, i0, i1, i2, prov, flat, split, np.float64(i), fj,
                                       tab0, e1r, e2r, a1, a2, fa, w0, w1, w2, m00, m01, m02,
                                       m10, m11, m12, m20, m21, m22, fc0, fc1, fc2, fogmode,
                                       fp, tex, tlev, tops, tenv, tcoord, v0i, v1i, v2i, tcol,
                                       prim)
                p = j * W + i
                color[p, 0], color[p, 1], color[p, 2], color[p, 3] = r, g, b, a


def visible_ok(state: FragmentState) -> bool:
    """True when texturing and fog (the only operations on) can run on the visibility
    path's winners and give the ordered path's framebuffer bit for bit: every channel
    written and no scissor, alpha test, stencil, blending or logic op, so what a pixel
    holds is the colour of the last fragment that passed the depth test, and that
    fragment's depth test does not depend on its colour."""
    return (state.masks_all and state.scissor is None and state.alpha_test is None
            and state.stencil is None and state.blend is None and state.logic_op is None
            and (state.fog is not None or state.texture is not None))


def shade_visible(vis: Visibility, color: np.ndarray, triangles: np.ndarray, attr: np.ndarray,
                  state: FragmentState, two_sided: bool = False,
                  flat_vertex: np.ndarray | None = None, fog: np.ndarray | None = None,
                  texcoord: np.ndarray | None = None) -> None:
    """The winners of ``vis`` textured, colour-summed and fogged into ``color`` (H·W, 4)
    float32 as ``fragment.draw_ordered`` would draw them (arguments as there), for a
    state :func:`visible_ok` accepts."""
    if not visible_ok(state):
        raise ValueError("shade_visible needs fog or texturing alone (visible_ok)")
    W = vis.width
    ops, fp = pack_ops(state, W, vis.height, False)
    V = vis.V
    if state.fog is not None:
        if fog is None or np.shape(fog) != (V,):
            raise ValueError(f"fog must be one fog coordinate per vertex, shape ({V},), "
                             f"when state.fog is set; got {None if fog is None else np.shape(fog)}")
        fog = ro(np.ascontiguousarray(fog, dtype=np.float32))
    else:
        fog = _NO_FOG
    tex, tlev, tops, tenv = pack_texture(state.texture)
    if state.texture is not None:
        nc = 4 * tops.shape[0]
        if texcoord is None or np.shape(texcoord) != (V, nc):
            raise ValueError(f"texcoord must be (s, t, r, q) per vertex and unit, shape "
                             f"({V}, {nc}), when state.texture is set; got "
                             f"{None if texcoord is None else np.shape(texcoord)}")
        tcoord = ro(np.ascontiguousarray(texcoord, dtype=np.float32))
    else:
        tcoord = _NO_TC
    busy = np.flatnonzero(vis.tile_count).astype(np.int64)
    if busy.size == 0:
        return
    parts = interleave(busy, n_threads() if vis.count >= 1 << 13 else 1)
    args = (vis.T, V, vis.tris, vis.verts, ro(vis.sweight), ro(vis.sorig),
            ro(vis.tile_start), ro(vis.items), ro(vis.region), TILE, vis.ntx, W, ro(vis.vis),
            vis.max_entries)
    rest = (ro(np.ascontiguousarray(triangles, dtype=np.int64)),
            ro(np.ascontiguousarray(vis.front_facing, dtype=np.bool_)),
            ro(np.ascontiguousarray(attr, dtype=np.float32)), np.int64(V if two_sided else 0),
            _NO_FLAT if flat_vertex is None else ro(np.ascontiguousarray(flat_vertex,
                                                                         dtype=np.int64)),
            np.int64(ops[O_FOG]), ro(fp), fog, tex, tlev, ro(tops), ro(tenv), tcoord, color)
    # visible_tiles: one 2D unit filtered in 8.8 fixed point (REPEAT / CLAMP_TO_EDGE wraps;
    # llvmpipe filters the other wraps in float: fragment._texel_f, in _shade_at)
    one = tops.shape[0] == 1 and (tops[0, T_ON] == 0 or (
        tops[0, T_DIM] == 2 and tops[0, T_WRAP_S] in (0, 4) and tops[0, T_WRAP_T] in (0, 4)
        and tops[0, T_WIDE] == 0))   # (a wide texture is filtered in float: §27)
    if one:   # the busy tiles taken a few at a time by each thread (threads.run_shared)
        run_shared(visible_tiles, args + (busy,) + rest
                   + (np.zeros(1 if len(parts) > 1 else 0, np.int64),), len(parts))
    else:
        run_parts(visible_shade_tiles, [args + (p,) + rest for p in parts])


_NO_FLAT = ro(np.empty(0, np.int64))
_NO_FOG = ro(np.zeros(0, np.float32))
_NO_TC = ro(np.zeros((0, 4), np.float32))


def packed(texture: Texture2D) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """fragment.pack_texture of one 2D texture as one unit's rows (tops, tenv 1-D) — with
    per-unit tables (multitexture) the first unit's."""
    tex, tlev, tops, tenv = pack_texture(texture)
    if tops.ndim == 2:
        tops, tenv = tops[0], tenv[0]
    return tex, tlev, ro(np.ascontiguousarray(tops)), ro(np.ascontiguousarray(tenv))


def texels(vis: Visibility, triangles: np.ndarray, texcoord: np.ndarray,
           texture: Texture2D) -> np.ndarray:
    """(H·W, 4) float32: the texel of ``texture`` at each pixel a triangle of ``vis`` won
    (zeros elsewhere), GL orientation; ``texcoord`` (V, 4) (s, t, r, q) per vertex of the
    mesh whose ``triangles`` were rasterized."""
    W, H = vis.width, vis.height
    out = np.zeros((H * W, 4), np.float32)
    tc = np.ascontiguousarray(texcoord, dtype=np.float32)
    if tc.shape != (vis.V, 4):
        raise ValueError(f"texcoord must have shape ({vis.V}, 4); got {tc.shape}")
    tex, tlev, tops, tenv = packed(texture)
    ntiles = len(vis.tile_start) - 1
    busy = np.flatnonzero(np.diff(vis.tile_start)).astype(np.int64)
    if ntiles == 0 or busy.size == 0:
        return out
    parts = interleave(busy, n_threads() if W * H >= 1 << 13 else 1)
    args = (vis.T, vis.V, vis.tris, vis.verts, ro(vis.sweight), ro(vis.sorig),
            ro(vis.tile_start), ro(vis.items), ro(vis.region), TILE, vis.ntx, W, ro(vis.vis),
            vis.max_entries)
    rest = (ro(np.ascontiguousarray(triangles, dtype=np.int64)), ro(tc), tex, tlev, ro(tops),
            ro(tenv), out)
    run_parts(texel_tiles, [args + (p,) + rest for p in parts])
    return out


def modulate(primary: np.ndarray, secondary: np.ndarray, tex: np.ndarray,
             texture: Texture2D) -> np.ndarray:
    """(F, 4) float32: primary (F, 4) combined with the texels tex (F, 4) under
    ``texture``'s environment (modulate: c_p · c_t, clamped), plus secondary, clamped."""
    _, _, tops, tenv = packed(texture)
    out = np.empty((primary.shape[0], 4), np.float32)
    if primary.shape[0]:
        modulate_rows(ro(np.ascontiguousarray(primary, np.float32)),
                      ro(np.ascontiguousarray(secondary, np.float32)),
                      ro(np.ascontiguousarray(tex, np.float32)), ro(tops), ro(tenv), out)
    return out


def halve_linear(t8: np.ndarray, wd: int, hd: int) -> np.ndarray:
    """One mipmap level (hd, wd, 4) uint8 made from the one above (8-bit (h, w, 4)) as
    llvmpipe's GL_GENERATE_MIPMAP blit samples it: GL_LINEAR at each destination texel
    centre, the 8.8 fixed-point filter of the fragment stage, clamped to the edge
    (docs/GL-SEMANTICS.md §14)."""
    hs, ws = t8.shape[:2]

    def taps(nd, ns):
        c = (np.arange(nd, dtype=np.float32) + np.float32(0.5)) / np.float32(nd)
        u = np.rint(c * np.float32(ns * 256)).astype(np.int64) - 128
        i0 = u >> 8
        return np.clip(i0, 0, ns - 1), np.clip(i0 + 1, 0, ns - 1), u & 255

    ia, ib, fu = taps(wd, ws)
    ja, jb, fv = taps(hd, hs)
    a = t8.astype(np.int64)

    def lerp(w, x, y):
        return x + ((w * (y - x) + 128) >> 8)

    top = lerp(fu[None, :, None], a[ja][:, ia], a[ja][:, ib])
    bot = lerp(fu[None, :, None], a[jb][:, ia], a[jb][:, ib])
    return lerp(fv[:, None, None], top, bot).astype(np.uint8)


def mipmaps(t8: np.ndarray) -> tuple[np.ndarray, ...]:
    """The levels below ``t8`` (h, w, 4) uint8 down to 1×1, each from the one above
    (:func:`halve_linear`, GL_GENERATE_MIPMAP as llvmpipe)."""
    out = []
    h, w = t8.shape[:2]
    while w > 1 or h > 1:
        w, h = max(w // 2, 1), max(h // 2, 1)
        t8 = halve_linear(t8, w, h)
        out.append(t8)
    return tuple(out)
