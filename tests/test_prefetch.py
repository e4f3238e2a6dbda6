"""phong.runtime.prefetch: a hint that compiles to a prefetch instruction and changes no
value, for the array kinds the ordered kernel prefetches (int32 / int64 / float32 /
float64 / bool rows, read-only or not), at indices inside and past the end."""

import numpy as np
import pytest
from numba import njit

from phong.runtime.prefetch import prefetch1, prefetch2


@njit(cache=False)
def _sum_rows(a2, a1, ahead):
    s = 0.0
    for i in range(a2.shape[0]):
        prefetch2(a2, i + ahead, 0)     # past the end too: a hint cannot fault
        prefetch2(a2, i + ahead, a2.shape[1] - 1)
        prefetch1(a1, i + ahead)
        s += a2[i, 0] + a2[i, a2.shape[1] - 1] + a1[i]
    return s


@njit(cache=False)
def _sum_plain(a2, a1):
    s = 0.0
    for i in range(a2.shape[0]):
        s += a2[i, 0] + a2[i, a2.shape[1] - 1] + a1[i]
    return s


@pytest.mark.parametrize("dtype", [np.int32, np.int64, np.float32, np.float64, np.bool_])
@pytest.mark.parametrize("readonly", [False, True])
def test_prefetch_changes_no_value(dtype, readonly):
    rng = np.random.default_rng(3)
    a2 = (rng.random((1000, 6)) * 100).astype(dtype)
    a1 = (rng.random(1000) * 100).astype(dtype)
    if readonly:
        a2.flags.writeable = a1.flags.writeable = False
    before = (a2.copy(), a1.copy())
    want = _sum_plain(a2, a1)   # the same sums in the same order, without the hints
    assert want == pytest.approx(float(a2[:, 0].sum(dtype=np.float64)
                                       + a2[:, -1].sum(dtype=np.float64)
                                       + a1.sum(dtype=np.float64)), rel=1e-5)
    for ahead in (0, 4, 8, 5000):
        assert _sum_rows(a2, a1, ahead) == want
    assert np.array_equal(a2, before[0]) and np.array_equal(a1, before[1])


def test_prefetch_emits_a_prefetch_instruction():
    a2, a1 = np.zeros((8, 6)), np.zeros(8)
    _sum_rows(a2, a1, 4)
    asm = _sum_rows.inspect_asm(_sum_rows.signatures[-1])
    assert "prefetch" in asm or "prfm" in asm   # x86-64 / AArch64
