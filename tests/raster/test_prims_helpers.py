"""phong.pipeline.raster.prims' scalar shortcuts against what they replace: the exponent
from float32 bits against math.frexp, the depth frame's side against math.ldexp, and the
four-lane colour store against the scalar planes (_at) and clamp01, bit for bit."""

from __future__ import annotations

import math

import numpy as np
import pytest
from numba import njit

from phong.pipeline.pixel import clamp01
from phong.pipeline.raster import prims


@njit(cache=False)
def _exponents(v):
    out = np.empty(v.shape[0], np.int64)
    for k in range(v.shape[0]):
        out[k] = prims._exponent(v[k])
    return out


@njit(cache=False)
def _frexp_exponents(v):
    out = np.empty(v.shape[0], np.int64)
    for k in range(v.shape[0]):
        out[k] = math.frexp(v[k])[1]
    return out


@njit(cache=False)
def _frames(a0, g):
    out = np.empty(a0.shape[0])
    for k in range(a0.shape[0]):
        out[k] = prims._frame(a0[k], g[k], 0.0)
    return out


@njit(cache=False)
def _store(color, pl, fi, fj, rw, nsec):
    for p in range(color.shape[0]):
        prims._planes4_store(color, p, pl[p], fi[p], fj[p], rw[p], nsec)


@njit(cache=False)
def _scalar_colour(pl, fi, fj, rw, nsec, out):
    """_line_color's arithmetic before: channel by channel, clamp01."""
    for p in range(pl.shape[0]):
        for c in range(4):
            v = np.float32(prims._at(pl[p, c], pl[p, 4 + c], pl[p, 8 + c], fi[p], fj[p]) * rw[p])
            if nsec:
                v = np.float32(v + np.float32(prims._at(pl[p, 12 + c], pl[p, 16 + c],
                                                        pl[p, 20 + c], fi[p], fj[p]) * rw[p]))
            out[p, c] = clamp01(v)


def _float32_values(rng, n: int) -> np.ndarray:
    """Random float32 bit patterns (normal, subnormal, inf, NaN) as float64, no zeros."""
    bits = rng.integers(1, 2**32, size=n, dtype=np.uint64).astype(np.uint32)
    with np.errstate(invalid="ignore"):   # (signalling NaNs become quiet ones)
        v = bits.view(np.float32).astype(np.float64)
    return v[v != 0.0]


def test_exponent_is_frexps():
    rng = np.random.default_rng(1)
    v = np.concatenate([_float32_values(rng, 20000), [1.0, 0.5, -0.75, 2.0**-126, 2.0**-149,
                                                      np.inf, -np.inf, np.nan,
                                                      np.nextafter(1.0, 0.0),   # not float32
                                                      1.0 + 2.0**-40, 3.0e-300, 1e300]])
    assert _exponents(v).tolist() == _frexp_exponents(v).tolist()   # (the code it replaces)
    fin = np.isfinite(v)
    assert _exponents(v[fin]).tolist() == [math.frexp(x)[1] for x in v[fin]]


def test_frame_is_ldexp_of_the_exponent_difference():
    rng = np.random.default_rng(2)
    a0 = _float32_values(rng, 5000)
    g = _float32_values(rng, a0.size)[: a0.size]
    a0 = a0[: g.size]
    fin = np.isfinite(a0) & np.isfinite(g)
    a0, g = a0[fin], g[fin]
    want = [math.ldexp(1.0, min(max(math.frexp(a)[1] - math.frexp(b)[1], -40), 40))
            for a, b in zip(a0, g, strict=True)]
    assert _frames(a0, g).tolist() == want


@pytest.mark.parametrize("nsec", [0, 1])
def test_planes4_store_is_the_scalar_colour(nsec):
    rng = np.random.default_rng(3 + nsec)
    n = 4000
    pl = rng.normal(scale=rng.choice([0.01, 1.0, 100.0], size=(n, 1)), size=(n, 24))
    pl = pl.astype(np.float32)
    special = np.array([np.nan, np.inf, -np.inf, -0.0, 0.0, 1e-40, 3e38], np.float32)
    hit = rng.random(pl.shape) < 0.03
    pl[hit] = rng.choice(special, size=hit.sum())
    fi = rng.integers(-5, 4100, size=n).astype(np.float32)
    fj = rng.integers(-5, 4100, size=n).astype(np.float32)
    rw = rng.choice([np.float32(1.0), np.float32(0.37), np.float32(-2.0), np.float32(np.nan),
                     np.float32(1e-30)], size=n).astype(np.float32)
    got = np.full((n, 4), 7.0, np.float32)
    _store(got, pl, fi, fj, rw, nsec)
    want = np.empty((n, 4), np.float32)
    _scalar_colour(pl, fi, fj, rw, nsec, want)
    assert got.tobytes() == want.tobytes()


@njit(cache=False)
def _setup4(attr, ends, t, q, g, pl):
    for r in range(ends.shape[0]):
        for c in range(0, attr.shape[1], 4):
            prims._planes4_setup(attr, ends[r, 0], ends[r, 1], c, t[r, 0], t[r, 1], q[r, 0],
                                 q[r, 1], g[r, 0], g[r, 1], g[r, 2], g[r, 3], g[r, 4], pl[r])


@njit(cache=False)
def _scalar_setup(attr, ends, t, q, g, pl):
    """draw_band's plane setup before: channel by channel, _coef."""
    for r in range(ends.shape[0]):
        a, b = ends[r, 0], ends[r, 1]
        for c in range(attr.shape[1]):
            A, B = attr[a, c], attr[b, c]
            e1 = np.float32(A + np.float32(t[r, 0] * np.float32(B - A)))
            e2 = np.float32(B + np.float32(t[r, 1] * np.float32(A - B)))
            k = 12 * (c >> 2) + (c & 3)
            pl[r, k], pl[r, k + 4], pl[r, k + 8] = prims._coef(
                np.float32(e1 * q[r, 0]), np.float32(e2 * q[r, 1]), g[r, 0], g[r, 1], g[r, 2],
                g[r, 3], g[r, 4])


@pytest.mark.parametrize("channels", [4, 8])
def test_planes4_setup_is_the_scalar_planes(channels):
    rng = np.random.default_rng(10 + channels)
    V, n = 300, 3000
    attr = rng.uniform(-0.5, 1.5, size=(V, channels)).astype(np.float32)
    attr[rng.random(attr.shape) < 0.02] = np.float32(np.nan)
    ends = rng.integers(0, V, size=(n, 2))
    t = np.where(rng.random((n, 2)) < 0.7, 0.0, rng.random((n, 2))).astype(np.float32)
    q = rng.uniform(0.01, 5.0, size=(n, 2)).astype(np.float32)
    g = rng.normal(scale=50.0, size=(n, 5)).astype(np.float32)
    xmajor = rng.random(n) < 0.5   # (ddy = 0 on an x-major line, ddx = 0 on the others)
    g[xmajor, 1] = 0.0
    g[~xmajor, 0] = 0.0
    got = np.zeros((n, 24), np.float32)
    want = np.zeros((n, 24), np.float32)
    _setup4(attr, ends, t, q, g, got)
    _scalar_setup(attr, ends, t, q, g, want)
    assert got.tobytes() == want.tobytes()
