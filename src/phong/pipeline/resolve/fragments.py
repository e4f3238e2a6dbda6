"""Numba kernels of the resolve stage: per-fragment gathers, interpolation and writes.

These move data only (no lighting): the weighted gather of per-vertex attributes
at the fragments of a visibility buffer, and the scatter of fragment values into
an image. Each kernel is serial and releases the GIL over a [start, stop) range;
the wrappers split the rows over threads (each row owns its output).
"""

from __future__ import annotations

import numpy as np

from phong.pipeline.pixel import clamp01, lerp3, to_u8, unit_lerp3
from phong.runtime import warmup
from phong.runtime.jit import kernel
from phong.runtime.threads import ro, run_parts, shares

_PARALLEL_MIN = 32768  # rows below which one thread is faster
_i64, _f32 = np.int64, np.float32
_r, _w = warmup.empty, lambda *shape, dtype=np.float64: warmup.empty(*shape, dtype=dtype,
                                                                       readonly=False)


@kernel(cache=True, nogil=True)
def interpolate_rows(tri, bary, triangles, attr, out, pixel, start, stop):
    """out[p] = Σ_j bary[p, j] · attr[triangles[tri[p], j]] (perspective-correct weights).

    With a non-empty ``pixel``, the value goes clamped to [0, 1] into out[pixel[p]]
    instead: interpolate and scatter in one pass, bit for bit the same."""
    k = attr.shape[1]
    direct = pixel.shape[0] > 0
    for p in range(start, stop):
        t = tri[p]
        i0, i1, i2 = triangles[t, 0], triangles[t, 1], triangles[t, 2]
        b0, b1, b2 = bary[p, 0], bary[p, 1], bary[p, 2]
        if direct:
            q = pixel[p]
            for c in range(k):
                out[q, c] = clamp01(lerp3(b0, b1, b2, attr[i0, c], attr[i1, c], attr[i2, c]))
        else:
            for c in range(k):
                out[p, c] = lerp3(b0, b1, b2, attr[i0, c], attr[i1, c], attr[i2, c])


warmup.example(interpolate_rows, lambda: (
    _r(0, dtype=_i64), _r(0, 3, dtype=_f32), _r(0, 3, dtype=_i64), _r(0, 4, dtype=_f32),
    _w(0, 4, dtype=_f32), _r(0, dtype=_i64), 0, 0))


@kernel(cache=True, nogil=True)
def interpolate_position_normal(tri, bary, triangles, P, n, out_P, out_n, start, stop):
    """out_P[p], out_n[p] = P, normalize(n) interpolated: Phong shading's per-pixel inputs
    (two (F, 3) arrays, contiguous as shade() takes them)."""
    for p in range(start, stop):
        t = tri[p]
        i0, i1, i2 = triangles[t, 0], triangles[t, 1], triangles[t, 2]
        b0, b1, b2 = bary[p, 0], bary[p, 1], bary[p, 2]
        for c in range(3):
            out_P[p, c] = lerp3(b0, b1, b2, P[i0, c], P[i1, c], P[i2, c])
        out_n[p, 0], out_n[p, 1], out_n[p, 2] = unit_lerp3(
            b0, b1, b2, n[i0, 0], n[i0, 1], n[i0, 2], n[i1, 0], n[i1, 1], n[i1, 2],
            n[i2, 0], n[i2, 1], n[i2, 2])


warmup.example(interpolate_position_normal, lambda: (
    _r(0, dtype=_i64), _r(0, 3, dtype=_f32), _r(0, 3, dtype=_i64), _r(0, 3, dtype=_f32),
    _r(0, 3, dtype=_f32), _w(0, 3), _w(0, 3), 0, 0))


@kernel(cache=True, nogil=True)
def gather_rows(index, values, out, start, stop):
    """out[p] = values[index[p]]."""
    k = values.shape[1]
    for p in range(start, stop):
        i = index[p]
        for c in range(k):
            out[p, c] = values[i, c]


warmup.example(gather_rows, lambda: (
    _r(0, dtype=_i64), _r(0, 4, dtype=_f32), _w(0, 4, dtype=_f32), 0, 0))


@kernel(cache=True, nogil=True)
def scatter_rows(pixel, values, out, clamp, start, stop):
    """out[pixel[p]] = values[p], clamped to [0, 1] if ``clamp``."""
    k = values.shape[1]
    for p in range(start, stop):
        q = pixel[p]
        for c in range(k):
            v = values[p, c]
            out[q, c] = clamp01(v) if clamp else v


warmup.example(scatter_rows, lambda: (
    _r(0, dtype=_i64), _r(0, 4, dtype=_f32), _w(0, 4, dtype=_f32), True, 0, 0))


@kernel(cache=True, nogil=True)
def to_rgba8_flipped(color, out, start, stop):
    """(H, W, 4) float in GL orientation → (H, W, 4) uint8 top row first, round(c·255)
    (pixel.to_u8: the product in float32)."""
    H, W = color.shape[0], color.shape[1]
    for y in range(start, stop):
        src = H - 1 - y
        for x in range(W):
            for c in range(4):
                out[y, x, c] = to_u8(color[src, x, c])


warmup.example(to_rgba8_flipped, lambda: (
    _r(0, 0, 4, dtype=_f32), _w(0, 0, 4, dtype=np.uint8), 0, 0))


def _run(kernel, n: int, work: int, *args) -> None:
    """kernel(*args, start, stop) over rows 0..n-1, split over threads when ``work`` is large."""
    parts = shares(n, _PARALLEL_MIN, work)
    run_parts(kernel, [args + r for r in parts])


_NO_PIXEL = np.empty(0, np.int64)
_NO_PIXEL.flags.writeable = False


def _in(a: np.ndarray, dtype) -> np.ndarray:
    """A kernel input: C-contiguous, of dtype, read-only (one specialization per kernel)."""
    return ro(np.ascontiguousarray(a, dtype=dtype))


def rgba8(color_gl: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """(H, W, 4) float in GL orientation (row 0 = bottom) → uint8 image, row 0 = top
    (into ``out``, an (H, W, 4) uint8 C-contiguous array, if given)."""
    color_gl = np.ascontiguousarray(color_gl, dtype=np.float32)
    if out is None:
        out = np.empty(color_gl.shape, dtype=np.uint8)
    H, W = color_gl.shape[:2]
    _run(to_rgba8_flipped, H, H * W, ro(color_gl), out)
    return out


def interpolate(tri: np.ndarray, bary: np.ndarray, triangles: np.ndarray,
                attr: np.ndarray, out: np.ndarray | None = None,
                pixel: np.ndarray | None = None) -> np.ndarray:
    """(P, k) float32 attributes at fragments from per-vertex (V, k) ones (into ``out``
    (P, k) float32 C-contiguous if given). With ``pixel`` (P,), the values are written
    clamped to [0, 1] into rows ``pixel`` of ``out`` (N, k) instead, as scatter() does."""
    attr = np.ascontiguousarray(attr, dtype=np.float32)
    if out is None:
        out = np.empty((tri.shape[0], attr.shape[1]), dtype=np.float32)
    pixel = _NO_PIXEL if pixel is None else _in(pixel, np.int64)
    _run(interpolate_rows, tri.shape[0], tri.shape[0], _in(tri, np.int64), _in(bary, np.float32),
         _in(triangles, np.int64), ro(attr), out, pixel)
    return out


def position_normal(tri: np.ndarray, bary: np.ndarray, triangles: np.ndarray, P: np.ndarray,
                    n: np.ndarray, out: tuple[np.ndarray, np.ndarray] | None = None
                    ) -> tuple[np.ndarray, np.ndarray]:
    """Two (F, 3) float64 arrays: interpolated eye position and renormalized normal at each
    fragment (into ``out``, two C-contiguous (F, 3) float64 arrays, if given)."""
    if out is None:
        out = (np.empty((tri.shape[0], 3), dtype=np.float64),
               np.empty((tri.shape[0], 3), dtype=np.float64))
    _run(interpolate_position_normal, tri.shape[0], tri.shape[0], _in(tri, np.int64),
         _in(bary, np.float32), _in(triangles, np.int64), _in(P, np.float32),
         _in(n, np.float32), out[0], out[1])
    return out


def gather(index: np.ndarray, values: np.ndarray) -> np.ndarray:
    """(P, k) float32 rows of ``values`` (V, k) picked by ``index`` (P,)."""
    values = np.ascontiguousarray(values, dtype=np.float32)
    out = np.empty((index.shape[0], values.shape[1]), dtype=np.float32)
    _run(gather_rows, index.shape[0], index.shape[0], _in(index, np.int64), ro(values), out)
    return out


def scatter(pixel: np.ndarray, values: np.ndarray, out: np.ndarray, clamp: bool = True) -> None:
    """Write (P, k) ``values`` (clamped to [0, 1] by default) into rows ``pixel`` of ``out``."""
    _run(scatter_rows, pixel.shape[0], pixel.shape[0], _in(pixel, np.int64),
         _in(values, np.float32), out, bool(clamp))
