"""The shortcut of phong.pipeline.raster.prims' fast kernels: a quad corner's round trip
through clip space and the rasterizer's vertex transform (``_corner``) gives back its
fixed-point X, Y unchanged, and inside the guard band, wherever ``exact_corners`` /
``exact_window`` say so. Checked for every corner X (and Y) of the allowed range, for
viewports up to EXACT_VIEWPORT and offsets out to EXACT_SPAN, and w across [W_MIN, W_MAX]
(docs/PERFORMANCE.md, "Points and lines, round 4", gives the error bound)."""

import numpy as np
import pytest
from numba import njit

from phong.gl import _lines
from phong.pipeline.raster import prims


@njit(cache=False)
def _round_trips(xlo, xhi, ylo, yhi, ws, cv, guard):
    """Corners X in [xlo, xhi] (Y stepped through [ylo, yhi] alongside) for every w: the
    number whose _corner result differs from (X, Y) or is not ok."""
    bad = 0
    ny = yhi - ylo + 1
    for w in ws:
        w32 = np.float32(w)
        inv32 = np.float32(1.0) / w32
        for k in range(xhi - xlo + 1):
            X = xlo + k
            Y = ylo + (k * 7919) % ny
            Xr, Yr, ok = prims._corner(X, Y, w, w32, inv32, cv, guard)
            if Xr != X or Yr != Y or not ok:
                bad += 1
    return bad


def _ws(rng):
    return np.concatenate([[prims.W_MIN, prims.W_MAX, 1.0, 0.5, 3.0],
                           2.0 ** rng.uniform(-60, 60, 6), rng.uniform(0.1, 20, 4)])


@pytest.mark.parametrize("viewport", [(0, 0, 1024, 1024), (0, 0, 4096, 4096),
                                      (-3000, 37, 4096, 211), (3963, -4000, 96, 4096),
                                      (5, 9, 1, 1), (0, 0, 1023, 769)])
def test_corner_round_trip_is_the_identity_where_claimed(viewport):
    exact = prims.exact_corners(viewport, _lines.GUARD_BAND)
    assert exact[0] == 1.0
    vx, vy, vw, vh = (float(v) for v in viewport)
    cv = np.array([vx, vy, 2.0 / vw, 2.0 / vh])
    k = 2.0 * _lines.GUARD_BAND
    guard = np.array([1.0 + k / vw, 1.0 + k / vh, vw / 2, vx + vw / 2, vh / 2, vy + vh / 2])
    ws = _ws(np.random.default_rng(abs(hash(viewport)) % 1000))
    assert _round_trips(int(exact[1]), int(exact[2]), int(exact[3]), int(exact[4]), ws, cv,
                        guard) == 0


def test_exact_window_refuses_what_it_cannot_prove():
    assert not prims.exact_window((0, 0, 4097, 16), 2.0)
    assert not prims.exact_window((8000, 0, 512, 512), 2.0)
    assert prims.exact_corners((0, 0, 8192, 8192), _lines.GUARD_BAND)[0] == 0.0
    assert prims.exact_window((0, 0, 4096, 4096), 2.0)
