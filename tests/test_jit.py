"""phong._jit: the kernels' scalar min / max are the builtins', bit for bit."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from numba import njit

from phong._jit import smax, smin


@njit(cache=False)
def _both(a, b):
    return smin(a, b), min(a, b), smax(a, b), max(a, b)


_SPECIAL = [0.0, -0.0, 1.0, -1.0, math.nan, math.inf, -math.inf]


def _same(x, y) -> bool:
    return type(x) is type(y) and np.array(x).tobytes() == np.array(y).tobytes()


@settings(deadline=None)  # the first example compiles
@given(st.one_of(st.sampled_from(_SPECIAL), st.floats()),
       st.one_of(st.sampled_from(_SPECIAL), st.floats()))
def test_float_min_max_are_the_builtins_nans_and_signed_zeros_included(a, b):
    lo, lo_ref, hi, hi_ref = _both(a, b)
    assert _same(lo, lo_ref) and _same(hi, hi_ref), (a, b, lo, lo_ref, hi, hi_ref)


@settings(deadline=None)
@given(st.integers(-2**63, 2**63 - 1), st.integers(-2**63, 2**63 - 1))
def test_integer_min_max_are_the_builtins(a, b):
    lo, lo_ref, hi, hi_ref = _both(a, b)
    assert (lo, hi) == (lo_ref, hi_ref) == (min(a, b), max(a, b))


@settings(deadline=None)
@given(st.integers(-2**31, 2**31 - 1), st.floats(allow_nan=True))
def test_mixed_types_unify_as_the_builtins_do(i, x):
    for a, b in ((np.int32(i), x), (x, np.int64(i)), (np.uint64(abs(i)), np.int64(i))):
        lo, lo_ref, hi, hi_ref = _both(a, b)
        assert _same(lo, lo_ref) and _same(hi, hi_ref), (a, b, lo, lo_ref, hi, hi_ref)
