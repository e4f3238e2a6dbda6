"""Loading phong's kernels from Numba's on-disk cache without initialising the compiler.

Numba's ``Cache.load_overload`` refreshes the target context before every load. The
first refresh imports ~40 of Numba's implementation modules (unicode, linalg, random,
typed containers...) and installs every typing and lowering registry: the compiler's
set-up, which a machine-code load never uses. What a load needs is the CPU target's code
generator and the NRT (Numba's runtime, whose symbols the cached code links against),
both made here. A kernel not in the cache compiles as before: Numba's compile_extra
refreshes both contexts itself before typing anything. Only the caches of phong's own
kernels (functions of phong's modules) load this way; others are untouched.
"""

from __future__ import annotations

from numba.core import caching
from numba.core.runtime import nrt

__all__ = ["install"]

_numba_load = caching.Cache.load_overload


def _load_overload(self, sig, target_context):
    """Cache.load_overload for phong's kernels: the NRT instead of a full refresh."""
    module = getattr(getattr(self, "_py_func", None), "__module__", None) or ""
    if module.partition(".")[0] != "phong":
        return _numba_load(self, sig, target_context)
    nrt.rtsys.initialize(target_context)
    with self._guard_against_spurious_io_errors():
        return self._load_overload(sig, target_context)


def install() -> None:
    """Route Numba's cache loads through :func:`_load_overload` (idempotent)."""
    if all(hasattr(caching.Cache, a) for a in ("_load_overload",
                                                "_guard_against_spurious_io_errors")):
        caching.Cache.load_overload = _load_overload
