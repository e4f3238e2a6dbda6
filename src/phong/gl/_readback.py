"""The RGBA8 read-back of a context's colour buffer in one pass (Context.read_rgba).

Each channel is stored as llvmpipe stores it (docs/GL-SEMANTICS.md §4): a NaN as 0, then
rint(float32(clamp(c, 0, 1)) · 255f), round half to even in float32; rows flipped to image
order (row 0 = top). The same arithmetic as the NumPy expression it replaces, per value.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, nogil=True)
def _rgba8(color, height, width, out):
    k = np.float32(255.0)
    for y in range(height):
        src = y * width
        row = height - 1 - y
        for x in range(width):
            for c in range(4):
                v = color[src + x, c]
                if v != v:
                    v = np.float32(0.0)
                elif v < 0.0:
                    v = np.float32(0.0)
                elif v > 1.0:
                    v = np.float32(1.0)
                out[row, x, c] = np.uint8(np.rint(v * k))


def rgba8(color: np.ndarray, height: int, width: int) -> np.ndarray:
    """(H, W, 4) uint8, top row first, of ``color`` (H·W, 4) float32 in GL row order."""
    out = np.empty((height, width, 4), np.uint8)
    _rgba8(np.ascontiguousarray(color, np.float32), height, width, out)
    return out
