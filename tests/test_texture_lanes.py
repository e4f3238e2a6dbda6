"""The scalar helpers of texturing.visible_tiles equal the fragment stage's array helpers
they stand in for: the four-channel lane lerp (_spread4 / _lerp4) = fragment._lerp8 per
channel, _lod_s = fragment._lod_levels, _st_quad_s = fragment._st_quad_planes, bit for
bit. (Whole images: tests/gl/test_visible_texturing.py against the ordered path.)"""

from __future__ import annotations

import numpy as np
import pytest
from numba import njit

from phong.pipeline import fragment as fr
from phong.pipeline import texturing as tx

RNG = np.random.default_rng(2112)


@njit(cache=False)
def _lanes(a, b, w, out):
    for k in range(a.shape[0]):
        x = tx._lerp4(np.uint64(w[k]), tx._spread4(a[k]), tx._spread4(b[k]))
        for c in range(4):
            out[k, c] = np.int64((x >> np.uint64(16 * c)) & np.uint64(0xFFFF))


@njit(cache=False)
def _channels(a, b, w, out):
    for k in range(a.shape[0]):
        for c in range(4):
            ac = np.int64((a[k] >> np.uint32(8 * c)) & np.uint32(255))
            bc = np.int64((b[k] >> np.uint32(8 * c)) & np.uint32(255))
            out[k, c] = fr._lerp8(np.int64(w[k]), ac, bc)


def test_lane_lerp_is_lerp8_of_each_channel():
    """Every weight 0..255 with the extreme texels (each channel 0 or 255, the largest
    lane sums) and 400k random texel pairs and weights: the lanes hold _lerp8's value of
    each channel, nothing carried into the next lane."""
    ext = np.array([0, 255, 0xFF00, 0xFF0000, 0xFF000000, 0xFFFFFFFF, 0x00FF00FF, 0xFF00FF00,
                    0x01020304, 0xFEFDFCFB], np.uint32)
    a, b, w = np.meshgrid(ext, ext, np.arange(256), indexing="ij")
    a = np.concatenate([a.ravel(), RNG.integers(0, 1 << 32, 400_000, dtype=np.uint32)])
    b = np.concatenate([b.ravel(), RNG.integers(0, 1 << 32, 400_000, dtype=np.uint32)])
    w = np.concatenate([w.ravel(), RNG.integers(0, 256, 400_000)]).astype(np.int64)
    got = np.empty((a.size, 4), np.int64)
    want = np.empty((a.size, 4), np.int64)
    _lanes(a.astype(np.uint32), b.astype(np.uint32), w, got)
    _channels(a.astype(np.uint32), b.astype(np.uint32), w, want)
    np.testing.assert_array_equal(got, want)


@njit(cache=False)
def _exponents(x, out_e, out_m):
    for k in range(x.shape[0]):
        e, m = tx._exponent_s(x[k])
        e0, m0 = fr._exponent(x[k])
        out_e[k, 0], out_e[k, 1] = e, e0
        out_m[k, 0], out_m[k, 1] = m, m0


def test_exponent_from_bits_is_frexps():
    """_exponent_s (the float32's bit fields) gives fragment._exponent's (math.frexp)
    exponent and mantissa for every exponent field, subnormals and the largest finite."""
    be = np.repeat(np.arange(0, 255, dtype=np.uint32), 200)
    mant = RNG.integers(0, 1 << 23, be.size, dtype=np.uint32)
    mant[::200] = 0
    mant[1::200] = (1 << 23) - 1
    bits = np.concatenate([(be << 23) | mant, np.uint32([1, 2, 3, 0x7F7FFFFF])])
    x = bits.view(np.float32)
    x = x[x > 0]
    e = np.empty((x.size, 2), np.int64)
    m = np.empty((x.size, 2), np.float32)
    _exponents(x, e, m)
    np.testing.assert_array_equal(e[:, 0], e[:, 1])
    np.testing.assert_array_equal(m[:, 0].view(np.uint32), m[:, 1].view(np.uint32))


@njit(cache=False)
def _lod_both(tops, tenv, rho2, out):
    mip, last, eq, adj = tops[fr.T_MIP], tops[fr.T_LAST], tops[fr.T_EQ], tops[fr.T_ADJ]
    magf, minf = tops[fr.T_FILTER], tops[fr.T_MINF]
    minlod, bias = np.float32(tenv[fr.E_MINLOD]), np.float32(tenv[fr.E_BIAS])
    maxlod = np.float32(tenv[fr.E_MAXLOD])
    for k in range(rho2.shape[0]):
        r = tx._lod_s(mip, last, eq, adj, magf, minf, minlod, bias, maxlod, rho2[k])
        g = fr._lod_levels(tops, tenv, rho2[k])
        for c in range(4):
            out[k, c] = r[c]
            out[k, 4 + c] = g[c]


def _rho2():
    e = RNG.uniform(-30, 30, 3000)
    x = (2.0 ** e).astype(np.float32)
    pow2 = (2.0 ** np.arange(-20, 21)).astype(np.float32)
    near = np.concatenate([np.nextafter(pow2, np.float32(0)), np.nextafter(pow2, np.float32(1e30))])
    return np.concatenate([x, pow2, near, np.float32([0.0, 1e-45, 1e-40, 1.0, 4.0])]).astype(np.float32)


@pytest.mark.parametrize("mip", [0, 1, 2])
@pytest.mark.parametrize("lodstate", ["plain", "bias", "clamps", "equal"])
def test_scalar_lod_is_lod_levels(mip, lodstate):
    """_lod_s returns _lod_levels' (level 0, level 1, weight, filter) for each mip filter
    (none, nearest, linear), with and without bias / lod clamps / min = max lod, over
    rho² across 2^±30, at and beside the powers of two, zero and denormals."""
    tops = np.zeros(fr.TEX.size, np.int64)
    tenv = np.zeros(fr.TENV_SIZE, np.float64)
    tops[fr.T_MIP], tops[fr.T_LAST], tops[fr.T_FILTER], tops[fr.T_MINF] = mip, 8, 1, 0
    tenv[fr.E_MINLOD], tenv[fr.E_MAXLOD] = -1000.0, 1000.0
    if lodstate == "bias":
        tops[fr.T_ADJ], tenv[fr.E_BIAS] = 1, 0.7
    elif lodstate == "clamps":
        tops[fr.T_ADJ], tenv[fr.E_MINLOD], tenv[fr.E_MAXLOD] = 1, 1.25, 5.5
    elif lodstate == "equal":
        tops[fr.T_EQ], tenv[fr.E_MINLOD], tenv[fr.E_MAXLOD] = 1, 2.6, 2.6
    rho2 = _rho2()
    out = np.empty((rho2.size, 8), np.int64)
    for t in (tops, ):
        _lod_both(t, tenv, rho2, out)
        np.testing.assert_array_equal(out[:, :4], out[:, 4:])
    if lodstate == "equal":   # λ below zero: the magnification filter
        tenv[fr.E_MINLOD] = tenv[fr.E_MAXLOD] = -0.4
        _lod_both(tops, tenv, rho2, out)
        np.testing.assert_array_equal(out[:, :4], out[:, 4:])


@njit(cache=False)
def _quad_both(tab, q, out):
    b = fr.TAB_PL
    for k in range(q.shape[0]):
        qx, qy = q[k, 0], q[k, 1]
        r = tx._st_quad_s(tab[k, b], tab[k, b + 1], tab[k, b + 2], tab[k, b + 3],
                          tab[k, b + 4], tab[k, b + 5], tab[k, b + 6], tab[k, b + 7],
                          tab[k, b + 8], tab[k, b + 9], tab[k, b + 10], tab[k, b + 11],
                          tab[k, b + 12] != 0.0, qx, qy)
        g = fr._st_quad_planes(tab, k, qx, qy)
        for c in range(6):
            out[k, c] = r[c]
            out[k, 6 + c] = g[c]


@pytest.mark.parametrize("unit_q", [True, False])
def test_scalar_quad_planes_are_st_quad_planes(unit_q):
    """(s0, t0, sx, tx, sy, ty) of random float32 planes at random quads of a 4096² window,
    q = 1 or not: _st_quad_s = _st_quad_planes bit for bit."""
    n = 20_000
    tab = np.zeros((n, fr.TAB_COLS))
    pl = RNG.normal(0, 1, (n, 12)) * 10.0 ** RNG.uniform(-6, 1, (n, 12))
    pl[:, 2] += 2.0                    # the 1/w plane's constant: away from zero
    pl[:, 11] += 1.0
    tab[:, fr.TAB_PL:fr.TAB_PL + 12] = pl.astype(np.float32)
    tab[:, fr.TAB_PL + 12] = 1.0 if unit_q else 0.0
    q = (RNG.integers(0, 2048, (n, 2)) * 2).astype(np.float64)
    out = np.empty((n, 12), np.float32)
    _quad_both(tab, q, out)
    np.testing.assert_array_equal(out[:, :6].view(np.uint32), out[:, 6:].view(np.uint32))
