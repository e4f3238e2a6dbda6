"""A GL context's colour buffer ((H·W, 4) float32, GL orientation) as RGBA8
(phong.gl's Context.read_rgba) and its colour clear, in one pass over the buffer each
(they are a fixed cost of every GL frame).

read: an unlit NaN stored as 0 (measured), clamped to [0, 1], round(float32(c)·255) as
llvmpipe stores it (docs/GL-SEMANTICS.md §4), rows flipped to image orientation.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from phong.runtime import warmup
from phong.runtime.threads import fill, n_threads, ranges, ro, run_parts

__all__ = ["rgba8", "fill_color"]


@njit(cache=True, nogil=True, error_model="numpy")
def _to_rgba8(color, H, W, out, y0, y1):
    """color (H·W, 4) float32, GL orientation -> out (H, W, 4) uint8, top row first
    (output rows y0..y1-1). Each row a contiguous run with an unsigned index and the
    clamp as selects, so that LLVM vectorizes it (signed indices make it gather)."""
    src = color.reshape(-1)
    dst = out.reshape(-1)
    zero = np.float32(0.0)
    one = np.float32(1.0)
    k = np.float32(255.0)
    n = W * 4
    for y in range(y0, y1):
        srow = src[(H - 1 - y) * n:(H - y) * n]
        drow = dst[y * n:(y + 1) * n]
        for x in range(np.uint64(n)):
            v = srow[x]
            v = v if v > zero else zero    # NaN -> 0
            v = one if v > one else v
            drow[x] = np.uint8(np.int32(np.rint(v * k)))


warmup.example(_to_rgba8, lambda: (
    warmup.empty(0, 4, dtype=np.float32), 0, 0, warmup.empty(0, 0, 4, dtype=np.uint8, readonly=False),
    0, 0))


def rgba8(color: np.ndarray, height: int, width: int) -> np.ndarray:
    """(H, W, 4) uint8 image (row 0 = top) of the (H·W, 4) float32 colour buffer."""
    out = np.empty((height, width, 4), np.uint8)
    color = ro(np.ascontiguousarray(color, np.float32))
    parts = min(n_threads(), max(height * width // 65536, 1))
    run_parts(_to_rgba8, [(color, height, width, out, a, b) for a, b in ranges(height, parts)])
    return out


def fill_color(color: np.ndarray, value: np.ndarray) -> None:
    """Every pixel of the (N, 4) float32 buffer set to the 4 float32 ``value``: one
    16-byte element per pixel (a broadcast assignment of 4 floats runs ~30x slower)."""
    v = np.ascontiguousarray(value, np.float32)
    if color.flags.c_contiguous and color.dtype == np.float32 and color.shape[1:] == (4,):
        fill(color.view(np.complex128).reshape(-1), v.view(np.complex128)[0])   # on every core
    else:
        color[:] = v
