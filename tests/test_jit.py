"""phong._jit: the kernels' scalar min / max are the builtins', bit for bit; like and tiny
give constants in a kernel's own precision."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numba import njit

from phong.runtime.jit import always_inline, empty, f32_bits, f32_of_bits, helper, like, smax, smin, tiny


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


@njit(cache=False)
def _constants(a, x, i):
    return like(a, 0.1), like(x, 2), like(i, 1.5), tiny(a), tiny(x), like(a, x)


def test_like_and_tiny_take_the_reference_float_type():
    """A float32 array or scalar gives float32 constants, float64 gives float64, anything
    else float64; the values are the constant rounded once, and the smallest normals."""
    for a, x in ((np.zeros(2, np.float32), 0.25), (np.float32(1.0), np.float64(0.25)),
                 (np.zeros(2), np.float32(0.25))):
        values = _constants(a, x, np.int64(3))
        ret = _constants.nopython_signatures[-1].return_type
        fa = "float32" if a.dtype == np.float32 else "float64"
        fx = "float32" if np.asarray(x).dtype == np.float32 else "float64"
        assert [str(t) for t in ret] == [fa, fx, "float64", fa, fx, fa]
        t_a = np.float32 if fa == "float32" else np.float64
        t_x = np.float32 if fx == "float32" else np.float64
        assert values[0] == t_a(0.1) and values[1] == 2.0 and values[2] == 1.5
        assert values[3] == np.finfo(t_a).tiny and values[4] == np.finfo(t_x).tiny
        assert values[5] == t_a(x)


@njit(cache=False)
def _empties(n, ref):
    return (empty(n, np.float32), empty((n, 3), np.bool_), empty((2, 17), ref.dtype),
            empty(np.int32(n), np.uint32), empty((n, np.int64(2)), np.float64))


@njit(cache=False)
def _numpy_empties(n, ref):
    return (np.empty(n, np.float32), np.empty((n, 3), np.bool_), np.empty((2, 17), ref.dtype),
            np.empty(np.int32(n), np.uint32), np.empty((n, np.int64(2)), np.float64))


def test_empty_gives_the_arrays_np_empty_gives():
    """jit.empty (an intrinsic) makes the array Numba's np.empty makes: type, shape,
    C order, writeable; a negative size raises np.empty's ValueError."""
    for n in (0, 1, 5):
        ours, theirs = _empties(n, np.zeros(1, np.float32)), _numpy_empties(n, np.zeros(1, np.float32))
        assert [_empties.nopython_signatures[0].return_type[k] for k in range(5)] == \
            [_numpy_empties.nopython_signatures[0].return_type[k] for k in range(5)]
        for a, b in zip(ours, theirs, strict=True):
            assert (a.dtype, a.shape, a.strides) == (b.dtype, b.shape, b.strides)
            assert a.flags.c_contiguous and a.flags.writeable
            assert (a.flags.owndata, a.base is None) == (b.flags.owndata, b.base is None)
            a[...] = 1
    for n in (-1, -5):
        for f in (_empties, _numpy_empties):
            with pytest.raises(ValueError, match="negative dimensions not allowed"):
                f(n, np.zeros(1))


def _array_exprs(a, b):
    return a * 2.0 + np.sqrt(b) - a


def _const_array(n):
    return np.array([1.0, 2.0, 3.0]) * n


def _closure(a):
    k = 3

    def add(v):
        return v + k

    return add(a) + sum([i for i in range(4)])


def _loop(a, out):
    for i in range(a.shape[0]):
        out[i] = a[i] * 0.5 if a[i] > 0 else -a[i]


def test_lean_pipeline_gives_njits_results():
    """jit.kernel (the lean pipeline) where the passes it leaves out would act (array
    expressions, ufuncs on arrays, arrays of constants) and where they would not (a loop),
    and njit's own pipeline for code with closures or comprehensions."""
    from numba import njit

    from phong.runtime.jit import kernel, lean

    a, b = np.arange(-3.0, 5.0), np.arange(8.0)
    assert np.array_equal(kernel()(_array_exprs)(a, b), njit(_array_exprs)(a, b))
    assert np.array_equal(kernel()(_const_array)(2.0), njit(_const_array)(2.0))
    assert lean(_closure) is None and kernel()(_closure)(1.0) == njit(_closure)(1.0)
    assert lean(_loop) is not None
    o1, o2 = np.empty_like(a), np.empty_like(a)
    kernel()(_loop)(a, o1)
    njit(_loop)(a, o2)
    assert np.array_equal(o1, o2)


def _grown_list(n):
    out = []
    for i in range(n):
        out.append(i * 0.5)
    return np.array(out)


def test_lean_pipeline_keeps_njits_for_arrays_of_grown_lists():
    """A list grown in a loop then made an array is what InlineClosureLikes rewrites:
    such code keeps Numba's own pipeline, with njit's result."""
    from numba import njit

    from phong.runtime.jit import kernel, lean

    assert lean(_grown_list) is None
    assert np.array_equal(kernel()(_grown_list)(5), njit(_grown_list)(5))


@njit(cache=False)
def _bits(x, u, back):
    for k in range(x.shape[0]):
        u[k] = f32_bits(x[k])
        back[k] = f32_of_bits(u[k])


def test_f32_bits_are_the_ieee_fields():
    """f32_bits is the float32's bit pattern as a non-negative int64 (NumPy's view) and
    f32_of_bits gives the float back, NaN payloads and signed zeros included."""
    u32 = np.concatenate([np.uint32([0, 0x80000000, 0x7F800000, 0xFF800000, 0x7FC00001,
                                     0xFFFFFFFF, 1, 0x3F800000]),
                          np.random.default_rng(5).integers(0, 1 << 32, 5000, dtype=np.uint32)])
    x = u32.view(np.float32)
    u = np.empty(x.size, np.int64)
    back = np.empty(x.size, np.float32)
    _bits(x, u, back)
    np.testing.assert_array_equal(u, u32.astype(np.int64))
    np.testing.assert_array_equal(back.view(np.uint32), u32)


def _rows(tab, src, le, i):
    if i < 0:
        tab[le, 0] = -1.0
        return 0.0
    tab[le, 0], tab[le, 1] = src[i], src[i + 1] - src[i]
    return tab[le, 1]


def test_borrowing_helper_writes_what_the_helper_does_without_reference_counts():
    """jit.borrowing (no NRT): the same stores and result as jit.helper's, called from a
    kernel with arrays, and no reference count update in its code."""
    from phong.runtime.jit import borrowing, helper

    b, h = borrowing(_rows), helper(_rows)

    @njit(cache=False)
    def run(fn, tab, src):
        s = 0.0
        for le in range(tab.shape[0]):
            s += fn(tab, src, le, le - 1)
        return s

    src = np.array([1.0, 4.0, 9.0, 16.0])
    t1, t2 = np.zeros((3, 2)), np.zeros((3, 2))
    assert run(b, t1, src) == run(h, t2, src) == 3.0 + 5.0
    assert np.array_equal(t1, t2) and t1[0, 0] == -1.0
    ir_b = next(iter(b.inspect_llvm().values()))
    assert "NRT_incref" not in ir_b and "NRT_decref" not in ir_b


def _poly(a, i):
    """A helper too large for LLVM's inliner to take by its own cost model."""
    s = t = u = 0.0
    for k in range(i):
        x = a[k]
        for m in range(4):
            y = a[(k + m) % a.size]
            s += x * y + math.sqrt(abs(y)) - math.sin(x) * math.cos(t + m)
            t += math.exp(-abs(y)) / (1.0 + s * s) + math.atan2(u, 2.0 + abs(y))
            u += math.log1p(abs(y) + abs(t)) * math.tanh(s) - math.hypot(y, u)
            s, t, u = t * 0.5 + y, u * 0.25 - x, s * 0.125 + m
    return s, t, u


_poly_body = njit(cache=False, inline="always")(_poly)


def _poly_inlined(a, i):
    """_poly, marked (its body in place, as Numba inlines it)."""
    always_inline()
    return _poly_body(a, i)


def test_always_inline_puts_the_helpers_code_in_the_kernel():
    """jit.always_inline: a kernel calling the helper three times has no call of it in its
    optimized code and gets its results; the same helper without it stays a call."""
    plain = helper(_poly)
    inlined = helper(_poly_inlined)

    def caller(fn):
        @njit(cache=False, error_model="numpy")
        def run(a):
            s1, t1, u1 = fn(a, a.size)
            s2, t2, u2 = fn(a, a.size - 1)
            s3, t3, u3 = fn(a, a.size - 2)
            return s1 + t2 + u3, t1 + u2 + s3, u1 + s2 + t3
        return run

    a = np.linspace(-2.0, 3.0, 37)
    r_plain, r_inl = caller(plain), caller(inlined)
    assert r_plain(a) == r_inl(a)
    calls = {}
    for name, run, fn in (("plain", r_plain, plain), ("inlined", r_inl, inlined)):
        ir_run = next(iter(run.inspect_llvm().values()))
        symbol = fn.overloads[fn.signatures[0]].fndesc.mangled_name
        calls[name] = sum(1 for line in ir_run.splitlines() if "call" in line and symbol in line)
    assert calls == {"plain": 3, "inlined": 0}, calls
