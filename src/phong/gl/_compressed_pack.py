"""Mesa's block encoders, for the images Mesa compresses itself: glTexImage2D of a generic
format (GL_COMPRESSED_RGB → DXT1, RGBA → DXT5, LUMINANCE → LATC1, LUMINANCE_ALPHA →
LATC2), glTexSubImage2D into a compressed texture, the levels GL_GENERATE_MIPMAP makes
below one (docs/GL-SEMANTICS.md §27). Ports of libtxc_dxtn's encoder (Mesa's
util/format/texcompress_s3tc_tmp.h: tx_compress_dxt1 / dxt3 / dxt5) and of u_format_rgtc's
encode_rgtc_ubyte, their integer arithmetic and choices kept, slips included: the blocks
are Mesa's byte for byte. phong.gl._compressed_formats.decode reads them back.

Per 4×4 block (a partial one at the right or top edge holds only the image's texels):
- colour (DXT1, DXT3, DXT5): the two end points start as the block's darkest and
  brightest texel by the weighted square norm 4 r² + 16 g² + b²; ``fancybasecolorsearch``
  moves each by the mean signed error of the texels its side of the palette encodes
  (weights 3 / 2 / 1) and pushes apart two that would round to one 5:6:5 colour;
  ``storedxtencodedblock`` gives each texel its nearest palette entry in the same
  metric: DXT1 tries the 4-colour and the 3-colour palette and keeps the smaller total
  error (DXT1 RGBA: the 3-colour one whenever a texel's alpha is at most 127, which
  becomes transparent black), DXT3 / DXT5 use 4 colours only;
- a channel (DXT5's alpha, each RGTC / LATC channel): the best of three encodings by
  summed squared error: the 8-value ramp between the block's extreme values (0 and 255
  included when present), the 6-value ramp between the extremes other than 0 and 255
  (which take codes 6 and 7), and that ramp refitted by the mean errors; a block of one
  extreme and at most one other value (RGTC / LATC also: of one value) is written as its
  first texel's value;
- DXT3's alpha: each texel's top 4 bits.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from phong.gl import _compressed_formats as F

__all__ = ["pack", "KIND", "DXT1", "DXT1_RGBA", "DXT3", "DXT5", "RGTC1", "RGTC2", "LATC1", "LATC2"]

_RW, _GW, _BW = 4, 16, 1  # REDWEIGHT, GREENWEIGHT, BLUEWEIGHT


# the kinds of _pack: the block formats Mesa encodes (glTexImage2D of a generic format,
# glTexSubImage2D into a compressed texture)
DXT1, DXT5, RGTC1, RGTC2, LATC1, LATC2, DXT1_RGBA, DXT3 = 0, 1, 2, 3, 4, 5, 6, 7
# _colour_block's palettes: DXT1 RGB's 4- or 3-colour, DXT3 / DXT5's 4-colour, DXT1 RGBA's
# with its transparent texels (alpha <= ALPHACUT)
_RGB, _FOUR, _CUT = 0, 1, 2
_ALPHACUT = 127
# the GL formats Mesa encodes (phong.gl._texture: generic images, sub-images, mipmaps)
KIND = {F.DXT1_RGB: DXT1, F.DXT1_RGBA: DXT1_RGBA, F.DXT3: DXT3, F.DXT5: DXT5,
        F.RGTC1: RGTC1, F.RGTC2: RGTC2, F.LATC1: LATC1, F.LATC2: LATC2}


@njit(cache=True, nogil=True, error_model="numpy")
def _pack(rgba, kind, out):
    """Blocks of rgba (H, W, 4) uint8, rows in memory order, into out (8 or 16 bytes a
    block, blocks row by row), as ``kind``: DXT1 (RGB), DXT5, RGTC1 (red), RGTC2 (red,
    green), LATC1 (luminance, in red) or LATC2 (luminance, alpha)."""
    H, W = rgba.shape[0], rgba.shape[1]
    bsize = 8 if kind == DXT1 or kind == DXT1_RGBA or kind == RGTC1 or kind == LATC1 else 16
    px = np.zeros((4, 4, 4), np.int64)
    cv = np.zeros((4, 3), np.int64)
    tc = np.zeros((2, 3), np.int64)    # testcolor
    bc = np.zeros((2, 3), np.int64)    # bestcolor
    err = np.zeros((2, 3), np.int64)   # blockerrlin
    nr = np.zeros(2, np.int64)         # nrcolor
    best_err = np.zeros(3, np.int64)   # pixerrorcolorbest
    enc1 = np.zeros(16, np.int64)
    enc2 = np.zeros(16, np.int64)
    enc3 = np.zeros(16, np.int64)
    cut = np.zeros(7, np.int64)
    nbx = (W + 3) // 4
    for by in range(0, H, 4):
        ny = min(4, H - by)
        for bx in range(0, W, 4):
            nx = min(4, W - bx)
            o = ((by // 4) * nbx + bx // 4) * bsize
            for j in range(ny):
                for i in range(nx):
                    for c in range(4):
                        px[j, i, c] = rgba[by + j, bx + i, c]
            if kind == DXT1 or kind == DXT1_RGBA or kind == DXT3 or kind == DXT5:
                if kind == DXT5:
                    _channel_block(px, 3, nx, ny, False, out, o, enc1, enc2, enc3, cut)
                    o += 8
                elif kind == DXT3:  # 4-bit alphas, two a byte (texels past the image: 0)
                    for q in range(8):
                        j, i = q // 2, 2 * (q % 2)
                        lo = px[j, i, 3] if (j < ny and i < nx) else 0
                        hi = px[j, i + 1, 3] if (j < ny and i + 1 < nx) else 0
                        out[o + q] = (lo >> 4) | (hi & 0xF0)
                    o += 8
                mode = _RGB if kind == DXT1 else (_CUT if kind == DXT1_RGBA else _FOUR)
                _colour_block(px, nx, ny, mode, out, o, cv, tc, bc, err, nr, best_err)
            else:
                _channel_block(px, 0, nx, ny, True, out, o, enc1, enc2, enc3, cut)
                if kind == RGTC2 or kind == LATC2:
                    _channel_block(px, 1 if kind == RGTC2 else 3, nx, ny, True, out, o + 8,
                                   enc1, enc2, enc3, cut)


@njit(cache=True, nogil=True, error_model="numpy")
def _cdiv(a, b):
    """C's integer division (truncation toward zero)."""
    q = abs(a) // abs(b)
    return q if (a >= 0) == (b > 0) else -q


@njit(cache=True, nogil=True, error_model="numpy")
def _rgb565_key(r, g, b):
    return ((r & 0xF8) << 8) | ((g & 0xFC) << 3) | (b >> 3)


@njit(cache=True, nogil=True, error_model="numpy")
def _norm(r, g, b):
    """libtxc_dxtn's luminance-weighted square norm, 4 r² + 16 g² + b²."""
    return r * r * _RW + g * g * _GW + b * b * _BW


@njit(cache=True, nogil=True, error_model="numpy")
def _nearest(px, j, i, cv, n):
    """The entry of palette cv's first n nearest texel (j, i) by _norm (the first of
    equals), its error, and the texel's signed difference from it (r, g, b)."""
    best, kb, br, bg, bb = 0xFFFFFFFF, 0, 0, 0, 0
    for k in range(n):
        dr, dg, db = px[j, i, 0] - cv[k, 0], px[j, i, 1] - cv[k, 1], px[j, i, 2] - cv[k, 2]
        e = _norm(dr, dg, db)
        if e < best:
            best, kb, br, bg, bb = e, k, dr, dg, db
    return kb, best, br, bg, bb


@njit(cache=True, nogil=True, error_model="numpy")
def _palette4(cv, ends):
    """The 4-colour palette of end points ends[0], ends[1]: both, then the two at
    thirds (rounded down)."""
    for c in range(3):
        cv[0, c], cv[1, c] = ends[0, c], ends[1, c]
        cv[2, c] = (ends[0, c] * 2 + ends[1, c]) // 3
        cv[3, c] = (ends[0, c] + ends[1, c] * 2) // 3


@njit(cache=True, nogil=True, error_model="numpy")
def _ramp6_cuts(cut, lo, hi):
    """The 6-value ramp's 5 cuts between lo and hi (rounded toward zero, stored as a byte)."""
    for k in range(5):
        cut[k] = _cdiv(lo * (10 - (2 * k + 1)) + hi * (2 * k + 1), 10) & 0xFF


@njit(cache=True, nogil=True, error_model="numpy")
def _ramp6_step(a, cut):
    """The first cut value ``a`` does not exceed (5: none): step 0 is lo, 5 is hi."""
    k = 0
    while k < 5 and not (a <= cut[k]):
        k += 1
    return k


@njit(cache=True, nogil=True, error_model="numpy")
def _ramp6_value(lo, hi, k):
    """The 6-value ramp's value at step k of 0..5."""
    return _cdiv(lo * (5 - k) + hi * k, 5)


@njit(cache=True, nogil=True, error_model="numpy")
def _colour_block(px, nx, ny, mode, out, o, cv, tc, bc, err, nr, best_err):
    """encodedxtcolorblockfaster + fancybasecolorsearch + storedxtencodedblock, with
    palette ``mode`` (_RGB, _FOUR or _CUT)."""
    # the darkest and brightest texel (the first of each kept on ties; _CUT: of the
    # opaque ones, the search starting from texel 0 whatever its alpha)
    low = high = _norm(px[0, 0, 0], px[0, 0, 1], px[0, 0, 2])
    lo_j = lo_i = hi_j = hi_i = 0
    transparent = False
    for j in range(ny):
        for i in range(nx):
            if mode == _CUT and px[j, i, 3] <= _ALPHACUT:
                transparent = True
                continue
            t = _norm(px[j, i, 0], px[j, i, 1], px[j, i, 2])
            if t > high:
                high, hi_j, hi_i = t, j, i
            elif t < low:
                low, lo_j, lo_i = t, j, i
    for c in range(3):
        bc[0, c] = px[lo_j, lo_i, c]
        bc[1, c] = px[hi_j, hi_i, c]
    # fancybasecolorsearch: testcolor[0] the end point with the smaller 5:6:5 key
    a = 0 if (_rgb565_key(bc[0, 0], bc[0, 1], bc[0, 2])
              < _rgb565_key(bc[1, 0], bc[1, 1], bc[1, 2])) else 1
    for c in range(3):
        tc[0, c], tc[1, c] = bc[a, c], bc[1 - a, c]
        err[0, c] = err[1, c] = 0
    _palette4(cv, tc)
    nr[0] = nr[1] = 0
    for j in range(ny):
        for i in range(nx):
            enc, _e, best_err[0], best_err[1], best_err[2] = _nearest(px, j, i, cv, 4)
            # palette entry enc's weight on end point 0 and on end point 1
            w0 = 3 if enc == 0 else (2 if enc == 2 else (1 if enc == 3 else 0))
            w1 = 3 - w0
            for c in range(3):
                err[0, c] += w0 * best_err[c]
                err[1, c] += w1 * best_err[c]
            nr[0] += w0
            nr[1] += w1
    for e in range(2):
        if nr[e] == 0:
            nr[e] = 1
        for c in range(3):
            tc[e, c] = min(max(tc[e, c] + _cdiv(err[e, c], nr[e]), 0), 255)
    if (abs(tc[0, 0] - tc[1, 0]) < 8 and abs(tc[0, 1] - tc[1, 1]) < 4
            and abs(tc[0, 2] - tc[1, 2]) < 8):
        # so close they could round to one 16-bit colour: pushed apart
        dred = abs(tc[0, 0] - tc[1, 0])
        dgreen = 2 * abs(tc[0, 1] - tc[1, 1])
        dblue = abs(tc[0, 2] - tc[1, 2])
        dmax = max(dred, dgreen, dblue)
        if dmax > 0:
            factor = 2 if dmax > 4 else (3 if dmax > 2 else 4)
            i1, i0 = (1, 0) if tc[1, 1] >= tc[0, 1] else (0, 1)
            tc[i1, 1] = min(tc[i1, 1] + factor * dgreen, 255)
            # (libtxc_dxtn compares end point i1's red with end point i0's green here)
            r = i1 if tc[i1, 0] - tc[i0, 1] > 0 else i0
            tc[r, 0] = min(tc[r, 0] + factor * dred, 255)
            b = i1 if tc[i1, 2] - tc[i0, 2] > 0 else i0
            tc[b, 2] = min(tc[b, 2] + factor * dblue, 255)
    # (libtxc_dxtn shifts the whole of end point 1's key right by 3 in this test; kept,
    # though it cannot change a block: storedxtencodedblock orders the end points again)
    key1 = (((tc[1, 0] & 0xF8) << 8) | ((tc[1, 1] & 0xFC) << 3) | tc[1, 2]) >> 3
    a = 0 if _rgb565_key(tc[0, 0], tc[0, 1], tc[0, 2]) < key1 else 1
    for c in range(3):
        bc[0, c], bc[1, c] = tc[a, c], tc[1 - a, c]
    # storedxtencodedblock
    for c in range(3):
        bc[0, c] &= 0xFC if c == 1 else 0xF8
        bc[1, c] &= 0xFC if c == 1 else 0xF8
    c0 = (bc[0, 0] << 8) | (bc[0, 1] << 3) | (bc[0, 2] >> 3)
    c1 = (bc[1, 0] << 8) | (bc[1, 1] << 3) | (bc[1, 2] >> 3)
    if c0 < c1:
        c0, c1 = c1, c0
        for c in range(3):
            bc[0, c], bc[1, c] = bc[1, c], bc[0, c]
    _palette4(cv, bc)
    error4 = 0
    bits4 = 0
    for j in range(ny):
        for i in range(nx):
            enc, best, _r, _g, _b = _nearest(px, j, i, cv, 4)
            error4 += best
            bits4 |= enc << (2 * (j * 4 + i))
    error3 = 0xFFFFFFFF
    bits3 = 0
    if mode != _FOUR:  # the 3-colour palette, end points exchanged
        error3 = 0
        for c in range(3):
            cv[2, c] = (bc[0, c] + bc[1, c]) // 2
        for j in range(ny):
            for i in range(nx):
                if mode == _CUT and px[j, i, 3] <= _ALPHACUT:  # transparent: no error
                    bits3 |= 3 << (2 * (j * 4 + i))
                    continue
                k, best, _r, _g, _b = _nearest(px, j, i, cv, 3)
                enc = k if k > 1 else k ^ 1  # (this palette's end points are exchanged)
                error3 += best
                bits3 |= enc << (2 * (j * 4 + i))
    if error4 > error3 or transparent:
        first, second, bits = c1, c0, bits3
    else:
        first, second, bits = c0, c1, bits4
    out[o] = first & 0xFF
    out[o + 1] = first >> 8
    out[o + 2] = second & 0xFF
    out[o + 3] = second >> 8
    for q in range(4):
        out[o + 4 + q] = (bits >> (8 * q)) & 0xFF


@njit(cache=True, nogil=True, error_model="numpy")
def _channel_block(px, ch, nx, ny, rgtc, out, o, enc1, enc2, enc3, cut):
    """encodedxt5alpha (rgtc False: DXT5's alpha half) or u_format_rgtc's
    encode_rgtc_ubyte (rgtc True: an RGTC / LATC channel, the same encoder with one more
    shortcut): channel ``ch`` of the block into 8 bytes at out[o]."""
    base0, base1 = 255, 0
    has0 = has255 = False
    for j in range(ny):
        for i in range(nx):
            a = px[j, i, ch]
            if a == 0:
                has0 = True
            elif a == 255:
                has255 = True
            else:
                base1 = max(base1, a)
                base0 = min(base0, a)
    if (base0 > base1 and not (has0 and has255)) or (
            rgtc and base0 == base1 and not has0 and not has255):
        # one value: the first texel's (the encoder leaves byte 1 as it was)
        out[o] = px[0, 0, ch]
        for q in range(1, 8):
            out[o + q] = 0
        return
    for q in range(16):
        enc1[q] = enc2[q] = enc3[q] = 0
    # 1: the 8-value ramp from use0 (0 when present) to use1 (255 when present)
    use0 = 0 if has0 else base0
    use1 = 255 if has255 else base1
    for k in range(7):
        cut[k] = ((use0 * (2 * k + 1) + use1 * (14 - (2 * k + 1))) // 14) & 0xFF
    error1 = 0
    for j in range(ny):
        for i in range(nx):
            a = px[j, i, ch]
            k = 0
            while k < 7 and not (a > cut[k]):
                k += 1
            if k == 0:
                code, d = 0, a - use1
            elif k == 7:
                code, d = 1, a - use0
            else:
                code, d = k + 1, a - (use1 * (7 - k) + use0 * k) // 7
            enc1[4 * j + i] = code
            error1 += d * d
    error2 = error3 = 0xFFFFFFFF
    t0 = t1 = 0
    if error1 >= 32:
        # 2: the 6-value ramp from base0 to base1, 0 and 255 as codes 6 and 7
        error2 = 0
        _ramp6_cuts(cut, base0, base1)
        for j in range(ny):
            for i in range(nx):
                a = px[j, i, ch]
                if a == 0:
                    code, d = 6, 0
                elif a == 255:
                    code, d = 7, 0
                else:
                    k = _ramp6_step(a, cut)
                    code = 0 if k == 0 else (1 if k == 5 else k + 1)
                    d = a - _ramp6_value(base0, base1, k)
                enc2[4 * j + i] = code
                error2 += d * d
        if error2 > 96 and error1 > 96:
            # 3: the 6-value ramp refitted: end points near 0 / 255 left to codes 6 / 7
            lin0 = lin1 = 0
            n0 = n1 = 0
            t0, t1 = 0xFF, 0
            span = _cdiv(base1 - base0, 28)
            for j in range(ny):
                for i in range(nx):
                    a = px[j, i, ch]
                    if a > t1 and a < 255 - span:
                        t1 = a
                    if a < t0 and a > span:
                        t0 = a
            if t1 <= t0:
                t0, t1 = 1, 254
            _ramp6_cuts(cut, t0, t1)
            for j in range(ny):
                for i in range(nx):
                    a = px[j, i, ch]
                    if a <= t0 // 2 or a > (255 + t1) // 2:
                        continue
                    k = _ramp6_step(a, cut)
                    d = a - _ramp6_value(t0, t1, k)
                    if k < 5:  # steps 0..4 move the low end, 1..5 the high one
                        lin0 += d
                        n0 += 1
                    if k > 0:
                        lin1 += d
                        n1 += 1
            t0 = max(t0 + _cdiv(lin0, max(n0, 1)), 0)
            t1 = min(t1 + _cdiv(lin1, max(n1, 1)), 255)
            error3 = 0
            _ramp6_cuts(cut, t0, t1)
            for j in range(ny):
                for i in range(nx):
                    a = px[j, i, ch]
                    if a <= t0 // 2:
                        code, d = 6, a
                    elif a > _cdiv(255 + t1, 2):
                        code, d = 7, 255 - a
                    else:
                        k = _ramp6_step(a, cut)
                        code = 0 if k == 0 else (1 if k == 5 else k + 1)
                        d = a - _ramp6_value(t0, t1, k)
                    enc3[4 * j + i] = code
                    error3 += d * d
    if error1 <= error2 and error1 <= error3:
        _write_alpha(out, o, use1, use0, enc1)
    elif error2 <= error3:
        _write_alpha(out, o, base0, base1, enc2)
    else:
        _write_alpha(out, o, t0 & 0xFF, t1 & 0xFF, enc3)


@njit(cache=True, nogil=True, error_model="numpy")
def _write_alpha(out, o, a0, a1, enc):
    """writedxt5encodedalphablock: the two alphas, then 16 3-bit codes, little-endian."""
    out[o] = a0
    out[o + 1] = a1
    bits = 0
    for q in range(16):
        bits |= (enc[q] & 7) << (3 * q)
    for q in range(6):
        out[o + 2 + q] = (bits >> (8 * q)) & 0xFF


def pack(rgba: np.ndarray, kind: int) -> np.ndarray:
    """The blocks of format ``kind`` (DXT1 … LATC2) Mesa makes of ``rgba`` (H, W, 4)
    uint8 (rows as given to glTexImage2D), as a flat uint8 array."""
    h, w = rgba.shape[:2]
    size = 8 if kind in (DXT1, DXT1_RGBA, RGTC1, LATC1) else 16
    out = np.zeros(((w + 3) // 4) * ((h + 3) // 4) * size, np.uint8)
    if out.size:
        _pack(np.ascontiguousarray(rgba, dtype=np.uint8), np.int64(kind), out)
    return out
