"""How the project's Numba helpers are compiled: one place for the options."""

from __future__ import annotations

from numba import njit

__all__ = ["helper"]


def helper(fn):
    """njit for a function only other Numba functions call (never Python).

    Without the CPython and cfunc wrappers each helper compiles about 45 ms faster on a
    cold cache (12 small helpers: 1.6 → 1.07 s CPU), which adds up over the dozens a
    first render compiles. error_model="numpy", as every kernel: with Numba's default
    ("python") each division carries a ZeroDivisionError test, an early exit that keeps
    LLVM from vectorising a loop the helper is inlined into (a guarded x / r in
    _resolve.unit_lerp3 cost Phong's run loop 9 ms a frame at 100k triangles).
    """
    return njit(cache=True, no_cpython_wrapper=True, no_cfunc_wrapper=True,
                error_model="numpy")(fn)
