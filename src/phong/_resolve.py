"""Numba kernels of the resolve stage: per-fragment gathers, interpolation and writes.

These move data only (no lighting): the weighted gather of per-vertex attributes
at the fragments of a visibility buffer, and the scatter of fragment values into
an image. Each kernel is serial and releases the GIL over a [start, stop) range;
the wrappers split the rows over threads (each row owns its output).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from phong._jit import helper, like
from phong._threads import ro, run_parts, shares

_PARALLEL_MIN = 32768  # rows below which one thread is faster


# Per-fragment arithmetic every resolve path shares (these rows and phong._image's
# tiles), so that an image and its fragments agree bit for bit. Compiled as _jit.helper
# (error_model="numpy": their guarded divisions must not keep a loop from vectorising).


@helper
def screen_weights(e1, e2, fa, w0, w1, w2):
    """Perspective-correct weights of a setup triangle's vertices at a pixel with edge
    values e1, e2 (GL 2.1 §3.5.1, eq. 3.9: screen weights divided by w, renormalized)."""
    p0 = (fa - e1 - e2) * w0
    p1 = e1 * w1
    p2 = e2 * w2
    inv = 1.0 / (p0 + p1 + p2)
    return p0 * inv, p1 * inv, p2 * inv


@helper
def pixel_weights(e1, e2, fa, w0, w1, w2, m00, m01, m02, m10, m11, m12, m20, m21, m22):
    """float32 weights of the original vertices: screen_weights mapped through the setup →
    original vertex matrix m (see raster._kernels._entry_setup). When m is the identity
    or swaps vertices 1 and 2 (a triangle the clipper did not touch) this equals taking
    the screen weights in that order, bit for bit (x·1 + y·0 + z·0 = x)."""
    p0, p1, p2 = screen_weights(e1, e2, fa, w0, w1, w2)
    return (np.float32(p0 * m00 + p1 * m10 + p2 * m20),
            np.float32(p0 * m01 + p1 * m11 + p2 * m21),
            np.float32(p0 * m02 + p1 * m12 + p2 * m22))


@helper
def swapped_weights(e1, e2, fa, w0, w1, w2, swapped):
    """float32 weights of the original vertices of an unclipped triangle: its screen
    weights, vertices 1 and 2 exchanged if setup swapped them. Bit for bit pixel_weights
    with a map that only permutes (x·1 + y·0 + z·0 = x)."""
    p0, p1, p2 = screen_weights(e1, e2, fa, w0, w1, w2)
    b1 = np.float32(p2) if swapped else np.float32(p1)
    b2 = np.float32(p1) if swapped else np.float32(p2)
    return np.float32(p0), b1, b2


@helper
def lerp3(b0, b1, b2, x0, x1, x2):
    """b0·x0 + b1·x1 + b2·x2 in float32 (weights and attributes are float32)."""
    return b0 * x0 + b1 * x1 + b2 * x2


@helper
def unit_lerp3(b0, b1, b2, x0, y0, z0, x1, y1, z1, x2, y2, z2):
    """normalize(b0·n0 + b1·n1 + b2·n2) in float32 (a zero sum stays zero): Phong
    shading's per-pixel normal. Scalars only: an array argument to a helper called per
    pixel can cost a Numba reference-count update per call."""
    x = lerp3(b0, b1, b2, x0, x1, x2)
    y = lerp3(b0, b1, b2, y0, y1, y2)
    z = lerp3(b0, b1, b2, z0, z1, z2)
    r = np.sqrt(x * x + y * y + z * z)
    if r > 0.0:
        x, y, z = x / r, y / r, z / r
    return x, y, z


@helper
def clamp01(v):
    zero, one = like(v, 0.0), like(v, 1.0)
    return zero if v < zero else (one if v > one else v)


@helper
def to_u8(v):
    """A colour channel as GL stores it in an 8-bit buffer: round(clamp(v)·255)."""
    return unit_to_u8(clamp01(v))


@helper
def unit_to_u8(v):
    """to_u8 of a value already in [0, 1]."""
    return np.uint8(np.rint(v * 255.0))


@njit(cache=True, nogil=True)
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


@njit(cache=True, nogil=True)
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


@njit(cache=True, nogil=True)
def gather_rows(index, values, out, start, stop):
    """out[p] = values[index[p]]."""
    k = values.shape[1]
    for p in range(start, stop):
        i = index[p]
        for c in range(k):
            out[p, c] = values[i, c]


@njit(cache=True, nogil=True)
def scatter_rows(pixel, values, out, clamp, start, stop):
    """out[pixel[p]] = values[p], clamped to [0, 1] if ``clamp``."""
    k = values.shape[1]
    for p in range(start, stop):
        q = pixel[p]
        for c in range(k):
            v = values[p, c]
            out[q, c] = clamp01(v) if clamp else v


@njit(cache=True, nogil=True)
def to_rgba8_flipped(color, out, start, stop):
    """(H, W, 4) float in GL orientation → (H, W, 4) uint8 top row first, round(c·255)."""
    H, W = color.shape[0], color.shape[1]
    for y in range(start, stop):
        src = H - 1 - y
        for x in range(W):
            for c in range(4):
                out[y, x, c] = to_u8(color[src, x, c])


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
