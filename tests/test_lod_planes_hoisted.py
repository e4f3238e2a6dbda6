"""fragment._entry_st_planes + _st_quad_planes (the level-of-detail planes set up once per
entry) give _st_quad's per-quad values bit for bit."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from numba import njit

from phong.pipeline import fragment as F
from phong.pipeline.raster.tables import INV_W, VMAP


@njit(cache=False, error_model="numpy")
def _both(tab, tcoord, qx, qy):
    m = tab[0, VMAP:VMAP + 9]
    a = F._st_quad(tab, 0, tcoord, 0, 1, 2, qx, qy, m[0], m[1], m[2], m[3], m[4], m[5],
                   m[6], m[7], m[8])
    F._entry_st_planes(tab, 0, tcoord, 0, 1, 2)
    b = F._st_quad_planes(tab, 0, qx, qy)
    return np.array(a), np.array(b)


_f = st.floats(-50, 50, width=32)


@settings(max_examples=300, deadline=None)
@given(xy=st.lists(st.floats(0, 128, width=32), min_size=6, max_size=6),
       w=st.lists(st.floats(0.0625, 4, width=32), min_size=3, max_size=3),
       tc=st.lists(_f, min_size=12, max_size=12), unit_q=st.booleans(),
       perm=st.permutations([0, 1, 2]), q=st.tuples(st.integers(0, 64), st.integers(0, 64)))
def test_hoisted_planes_equal_the_per_quad_setup(xy, w, tc, unit_q, perm, q):
    tab = np.zeros((1, F.TAB_COLS))
    tab[0, F.TAB_XY:F.TAB_XY + 6] = xy
    tab[0, INV_W:INV_W + 3] = w
    m = np.zeros((3, 3))
    m[np.arange(3), perm] = 1.0     # a setup-order permutation, as _entry_setup writes
    tab[0, VMAP:VMAP + 9] = m.ravel()
    tcoord = np.array(tc, np.float32).reshape(3, 4)
    if unit_q:
        tcoord[:, 3] = 1.0
    qx, qy = np.float64(q[0] * 2), np.float64(q[1] * 2)
    a, b = _both(tab, tcoord, qx, qy)
    assert np.array_equal(a, b, equal_nan=True)
