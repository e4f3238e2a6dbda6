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
    F_BIAS,
    F_COLOR,
    F_KEXP,
    F_KEXP2,
    F_SCALE,
    O_FOG,
    T_BASE,
    T_DIM,
    T_ENV,
    T_FILTER,
    T_H,
    T_LBASE,
    T_LOD,
    T_MINF,
    T_ON,
    T_W,
    T_WIDE,
    T_WRAP_S,
    T_WRAP_T,
    TAB_COLS,
    FragmentState,
    Texture2D,
    _aos,
    _combine,
    _coord88,
    _entry_st_planes,
    _entry_xy,
    _fetch,
    _lerp8,
    _lod_fpart,
    _lod_levels,
    _nearest8,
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
from phong.pipeline.raster._kernels import _entry_setup, _tile_rect, entry_map, entry_row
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
    VMAP,
)
from phong.runtime.jit import smax, smin
from phong.runtime.threads import interleave, n_threads, ro, run_parts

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


#: fragment._lod_levels inlined into visible_tiles (a call passes two arrays: reference
#: counts on every quad)
_lod_levels_inline = njit(cache=True, inline="always")(_lod_levels.py_func)


@njit(cache=True, nogil=True, error_model="numpy")
def visible_tiles(T, V, stris, verts, sweight, sorig, tile_start, items, region, ts, ntx, W,
                  vis, max_entries, tiles, otris, front_facing, attr, back_offset, flat_vertex,
                  fogmode, fp, fog, tex, tlev, tops, tenv, tcoord, color):
    """color[p] ← the ordered path's colour of the fragment that won pixel p (texturing,
    colour sum, fog: ``fragment._shade_at``'s values bit for bit), for every won pixel of
    the listed tiles. Arguments as ``fragment.ordered_tiles`` (fogmode = ops[O_FOG]),
    for one 2D texture unit or none (:func:`visible_shade_tiles` takes the others).

    Done here: ``fragment._unit_texel``, ``_sample`` /
    ``_texel`` (four channels at once, as ``_texel4``), ``_texenv_unit`` and
    ``_fragment_rgba`` written out on scalars, with one λ per 2×2 quad and entry (the
    quad's first pixel's, kept for the quad's second row). Numba's inlining of a helper
    that takes arrays binds them to new variables, an atomic reference count update each
    (docs/PERFORMANCE.md): in the per-pixel loop only scalars go into helpers."""
    tab = np.empty((max(max_entries, 1), TAB_COLS))
    done = np.empty(max(max_entries, 1), np.bool_)
    tab0 = np.empty((1, TAB_COLS))   # the current entry (_st_at / _shade_at read row 0)
    tcol = np.zeros((smax(tops.shape[0], 8), 4), np.float32)
    prim = np.zeros(4, np.float32)
    texel = np.zeros((2, 4), np.int64)      # the filtered texel of each of two levels
    corner = np.zeros((4, 4), np.int64)     # the four texels of a LINEAR footprint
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
    wsb = 2 if ws == 1 else ws   # CLAMP's linear filter reaches the border colour
    wtb = 2 if wt == 1 else wt
    mode, base = top[T_ENV], top[T_BASE]
    border = np.zeros(4, np.int64)   # fragment._fetch's border texel
    for c in range(4):
        border[c] = np.int64(np.rint(np.float32(tv[4 + c]) * np.float32(255.0)))
    ec0, ec1 = np.float32(tv[0]), np.float32(tv[1])
    ec2, ec3 = np.float32(tv[2]), np.float32(tv[3])
    fscale, fbias = np.float32(fp[F_SCALE]), np.float32(fp[F_BIAS])
    fkexp, fkexp2 = np.float32(fp[F_KEXP]), np.float32(fp[F_KEXP2])
    fr, fg, fb = np.float32(fp[F_COLOR]), np.float32(fp[F_COLOR + 1]), np.float32(fp[F_COLOR + 2])
    # λ of the quads of the current pair of rows, by quad column: (entry, quad row, levels)
    nq = ts // 2 + 2
    lam_e = np.empty(nq, np.int64)
    lam_y = np.empty(nq, np.int64)
    lam = np.empty((nq, 4), np.int64)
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
        xb = x0 & ~np.int64(1)
        for c in range(nq):
            lam_e[c] = -1
        m00 = m01 = m02 = m10 = m11 = m12 = m20 = m21 = m22 = 0.0
        i0 = i1 = i2 = v0i = v1i = v2i = prov = np.int64(0)
        fc0 = fc1 = fc2 = np.float32(0.0)
        e1r = e2r = a1 = a2 = fa = w0 = w1 = w2 = 0.0
        rowj = -1
        lv0 = lv1 = wmip = np.int64(0)
        filt = top[T_FILTER]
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
                            _entry_st_planes(tab, le, tcoord, otris[t, 0], otris[t, 1],
                                             otris[t, 2])
                        done[le] = True
                    for c in range(TAB_COLS):
                        tab0[0, c] = tab[le, c]
                    m00, m01, m02, m10, m11, m12, m20, m21, m22 = (
                        tab0[0, VMAP], tab0[0, VMAP + 1], tab0[0, VMAP + 2], tab0[0, VMAP + 3],
                        tab0[0, VMAP + 4], tab0[0, VMAP + 5], tab0[0, VMAP + 6],
                        tab0[0, VMAP + 7], tab0[0, VMAP + 8])
                    t = np.int64(tab0[0, TRI])
                    off = back_offset if not front_facing[t] else 0
                    i0, i1, i2 = otris[t, 0] + off, otris[t, 1] + off, otris[t, 2] + off
                    v0i, v1i, v2i = otris[t, 0], otris[t, 1], otris[t, 2]
                    prov = (flat_vertex[t] + off) if flat else 0
                    if fogmode != 0:
                        fc0, fc1, fc2 = fog[v0i], fog[v1i], fog[v2i]
                    cur = e
                    rowj = -1
                if rowj != j:   # raster._kernels.entry_row
                    e1r = tab0[0, E1_B] * fj + tab0[0, E1_C]
                    e2r = tab0[0, E2_B] * fj + tab0[0, E2_C]
                    a1, a2, fa = tab0[0, E1_A], tab0[0, E2_A], tab0[0, AREA2]
                    w0, w1, w2 = tab0[0, INV_W], tab0[0, INV_W + 1], tab0[0, INV_W + 2]
                    rowj = j
                fi = np.float64(i)
                p = j * W + i
                b0, b1, b2 = pixel_weights(e1r + fi * a1, e2r + fi * a2, fa, w0, w1, w2,
                                           m00, m01, m02, m10, m11, m12, m20, m21, m22)
                # fragment._fragment_color, channels 0..3
                if flat:
                    r, g, b, a = attr[prov, 0], attr[prov, 1], attr[prov, 2], attr[prov, 3]
                else:
                    r = lerp3(b0, b1, b2, attr[i0, 0], attr[i1, 0], attr[i2, 0])
                    g = lerp3(b0, b1, b2, attr[i0, 1], attr[i1, 1], attr[i2, 1])
                    b = lerp3(b0, b1, b2, attr[i0, 2], attr[i1, 2], attr[i2, 2])
                    a = lerp3(b0, b1, b2, attr[i0, 3], attr[i1, 3], attr[i2, 3])
                if tex_on:  # fragment._unit_texel of one 2D unit
                    qw = lerp3(b0, b1, b2, tcoord[v0i, 3], tcoord[v1i, 3], tcoord[v2i, 3])
                    s = np.float32(lerp3(b0, b1, b2, tcoord[v0i, 0], tcoord[v1i, 0],
                                         tcoord[v2i, 0]) / qw)
                    tt = np.float32(lerp3(b0, b1, b2, tcoord[v0i, 1], tcoord[v1i, 1],
                                          tcoord[v2i, 1]) / qw)
                    if lod:   # λ once per quad and entry (its first pixel's)
                        qxi = np.int64(i) & ~np.int64(1)
                        qyi = np.int64(j) & ~np.int64(1)
                        slot = (qxi - xb) >> 1
                        if lam_e[slot] == e and lam_y[slot] == qyi:
                            lv0, lv1 = lam[slot, 0], lam[slot, 1]
                            wmip, filt = lam[slot, 2], lam[slot, 3]
                        else:
                            qx, qy = np.float64(qxi), np.float64(qyi)
                            s0, t0, sx, tx, sy, ty = _st_quad_planes(tab0, 0, qx, qy)
                            dsx, dtx = (sx - s0) * fw, (tx - t0) * fh
                            dsy, dty = (sy - s0) * fw, (ty - t0) * fh
                            rho2 = smax(dsx * dsx + dtx * dtx, dsy * dsy + dty * dty)
                            lv0, lv1, wmip, filt = _lod_levels_inline(top, tv,
                                                                      np.float32(rho2))
                            lam_e[slot], lam_y[slot] = e, qyi
                            lam[slot, 0], lam[slot, 1] = lv0, lv1
                            lam[slot, 2], lam[slot, 3] = wmip, filt
                    # fragment._texel: level lv0, lerped toward lv1 by wmip > 0
                    for n in range(2 if wmip > 0 else 1):
                        lv = (lv0 if n == 0 else lv1) + lbase
                        loff, tw, th = tlev[lv, 0], tlev[lv, 1], tlev[lv, 2]
                        if filt == 0:   # fragment._sample's NEAREST
                            ii, jj = _nearest8(s, tw, ws), _nearest8(tt, th, wt)
                            for c in range(4):
                                texel[n, c] = (border[c] if ii < 0 or jj < 0
                                               else np.int64(tex[loff + jj * tw + ii, c]))
                            continue
                        sc, tc = s, tt   # fragment._sample's 8.8 fixed-point LINEAR
                        if ws == 1:
                            sc = smin(smax(sc, np.float32(0.0)), np.float32(1.0))
                        if wt == 1:
                            tc = smin(smax(tc, np.float32(0.0)), np.float32(1.0))
                        u, v = _coord88(sc, tw, ws), _coord88(tc, th, wt)
                        iu, jv, fu, fv = u >> 8, v >> 8, u & 255, v & 255
                        ia, ib = _wrap(iu, tw, wsb), _wrap(iu + 1, tw, wsb)
                        ja, jb = _wrap(jv, th, wtb), _wrap(jv + 1, th, wtb)
                        for m in range(4):
                            ci = ia if m == 0 or m == 2 else ib
                            cj = ja if m < 2 else jb
                            if ci < 0 or cj < 0:
                                for c in range(4):
                                    corner[m, c] = border[c]
                            else:
                                o = loff + cj * tw + ci
                                for c in range(4):
                                    corner[m, c] = np.int64(tex[o, c])
                        for c in range(4):
                            ttop = _lerp8(fu, corner[0, c], corner[1, c])
                            tbot = _lerp8(fu, corner[2, c], corner[3, c])
                            texel[n, c] = _lerp8(fv, ttop, tbot)
                    if wmip > 0:
                        for c in range(4):
                            texel[0, c] = _lerp8(wmip, texel[0, c], texel[1, c])
                    tr, tg = np.float32(texel[0, 0]) * kk, np.float32(texel[0, 1]) * kk
                    tb, ta = np.float32(texel[0, 2]) * kk, np.float32(texel[0, 3]) * kk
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
                    if flat:
                        r = r + attr[prov, 4]
                        g = g + attr[prov, 5]
                        b = b + attr[prov, 6]
                        a = a + attr[prov, 7]
                    else:
                        r = r + lerp3(b0, b1, b2, attr[i0, 4], attr[i1, 4], attr[i2, 4])
                        g = g + lerp3(b0, b1, b2, attr[i0, 5], attr[i1, 5], attr[i2, 5])
                        b = b + lerp3(b0, b1, b2, attr[i0, 6], attr[i1, 6], attr[i2, 6])
                        a = a + lerp3(b0, b1, b2, attr[i0, 7], attr[i1, 7], attr[i2, 7])
                if fogmode != 0:   # fragment._fog_factor and Mesa's LRP
                    fcf = np.float32(lerp3(b0, b1, b2, fc0, fc1, fc2))
                    if fogmode == 1:
                        f = fcf * fscale + fbias
                    elif fogmode == 2:
                        f = np.exp2(-(fcf * fkexp))
                    else:
                        tf = fcf * fkexp2
                        f = np.exp2(-(tf * tf))
                    f = clamp01(np.float32(f))
                    r = fr + f * (r - fr)
                    g = fg + f * (g - fg)
                    b = fb + f * (b - fb)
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
    run_parts(visible_tiles if one else visible_shade_tiles, [args + (p,) + rest for p in parts])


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
