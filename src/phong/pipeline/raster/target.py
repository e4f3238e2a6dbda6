"""RasterTarget: the depth buffer and the scratch buffers one rasterize() call reuses."""

from __future__ import annotations

import math
import sys

import numpy as np

from phong.runtime.threads import fill

__all__ = ["RasterTarget", "MAX_SIZE"]

MAX_SIZE = 16384  # pixels per side: triangle bounds are kept as int16


class RasterTarget:
    """A width x height render target: ``depth`` (H, W) float32, row 0 = bottom (GL window
    orientation), cleared to 1.0, plus scratch buffers kept across frames.
    """

    POOL_DEPTH = 3  # buffers kept per name by reuse()

    def __init__(self, width: int, height: int) -> None:
        for name, v in (("width", width), ("height", height)):
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not 0 < v <= MAX_SIZE:
                raise ValueError(f"{name} must be an integer in [1, {MAX_SIZE}], got {v!r}")
        self.width = int(width)
        self.height = int(height)
        self._scratch: dict[str, np.ndarray] = {}
        self._pool: dict[str, list[np.ndarray]] = {}
        # one of the "depth" buffers a renderer swaps in (reuse), so that this first one is
        # taken again once the frame it went to is dropped
        self.depth = self.reuse("depth", (self.height, self.width), np.float32)
        fill(self.depth, np.float32(1.0))
        self._clip_reserve = 1024  # vertex rows kept free for clipper output

    def clear_depth(self, value: float = 1.0) -> None:
        """Fill the depth buffer with value (GL clamps the clear depth to [0, 1])."""
        fill(self.depth, np.float32(self.checked_clear(value)))

    @staticmethod
    def checked_clear(value: float) -> float:
        """A clear depth as GL takes it: finite, clamped to [0, 1]."""
        v = float(value)
        if not np.isfinite(v):
            raise ValueError(f"clear depth must be finite, got {value!r}")
        return min(max(v, 0.0), 1.0)

    def scratch(self, name: str, shape: tuple[int, ...], dtype: type) -> np.ndarray:
        """An uninitialised C-contiguous array of shape, reusing a buffer of that name."""
        n = math.prod(int(d) for d in shape)  # (not np.prod: its overhead per call)
        buf = self._scratch.get(name)
        if buf is None or buf.dtype != dtype or buf.size < n:
            buf = np.empty(max(n, 16) + n // 4, dtype=dtype)
            self._scratch[name] = buf
        return buf[:n].reshape(shape)

    def reuse(self, name: str, shape: tuple[int, ...], dtype: type) -> np.ndarray:
        """An uninitialised C-contiguous array for results handed to the caller.

        A buffer of that name is reused only when nothing outside this pool still
        references it (every view of it holds a reference to it, so a Frame or
        Fragments still alive keeps its arrays); otherwise a fresh one is allocated.
        Up to ``POOL_DEPTH`` buffers per name are kept, so a caller holding the last
        frame or two while rendering the next still gets reused memory. Reuse saves
        the page faults of fresh multi-megabyte allocations every frame.
        """
        n = math.prod(int(d) for d in shape)  # (not np.prod: its overhead per call)
        bufs = self._pool.setdefault(name, [])
        for buf in bufs:
            # references: the list's, ``buf`` and getrefcount's argument
            if buf.dtype == dtype and buf.size >= n and sys.getrefcount(buf) <= 3:
                return buf[:n].reshape(shape)
        buf = np.empty(max(n, 16) + n // 4, dtype=dtype)
        bufs.insert(0, buf)
        del bufs[self.POOL_DEPTH:]
        return buf[:n].reshape(shape)

    def __repr__(self) -> str:
        return f"RasterTarget({self.width}, {self.height})"
