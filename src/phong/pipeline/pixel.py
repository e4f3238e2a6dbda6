"""Per-pixel arithmetic shared by several stages (raster, light, resolve): weights, lerp,
clamp, round to 8 bits. Every stage that computes one of these calls the function here,
so that an image and its fragments agree bit for bit. Imports no stage: only the
compile options of :mod:`phong.runtime.jit`.
"""

from __future__ import annotations

import numpy as np

from phong.runtime.jit import helper, like

__all__ = ["screen_weights", "pixel_weights", "swapped_weights", "lerp3", "unit_lerp3",
           "unit3", "clamp01", "to_u8", "unit_to_u8"]

# Compiled as runtime.jit.helper (error_model="numpy": their guarded divisions must not
# keep a loop from vectorising).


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
    """The attribute x at weights (b0, b1, b2) in float32 (weights and attributes are
    float32), as x0 + b1·(x1 − x0) + b2·(x2 − x0): exactly x0 when the three are equal, as
    llvmpipe's plane equations give a constant attribute (docs/GL-SEMANTICS.md §26; b0 is
    1 − b1 − b2 within rounding). Per run the differences are constants."""
    return x0 + b1 * (x1 - x0) + b2 * (x2 - x0)


@helper
def unit_lerp3(b0, b1, b2, x0, y0, z0, x1, y1, z1, x2, y2, z2):
    """normalize(b0·n0 + b1·n1 + b2·n2) in float32 (a zero sum stays zero): Phong
    shading's per-pixel normal. Scalars only: an array argument to a helper called per
    pixel can cost a Numba reference-count update per call."""
    return unit3(lerp3(b0, b1, b2, x0, x1, x2), lerp3(b0, b1, b2, y0, y1, y2),
                 lerp3(b0, b1, b2, z0, z1, z2))


@helper
def unit3(x, y, z):
    """(x, y, z) / |(x, y, z)|, a zero vector staying zero: unit_lerp3's normalization, for
    a kernel that interpolates first and normalizes a batch later. −(x, y, z) normalizes to
    exactly −unit3(x, y, z) (the same length, IEEE division's sign rule)."""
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
    """A colour channel as GL stores it in an 8-bit buffer: round(clamp(v)·255), the product
    in float32 as llvmpipe forms it (docs/GL-SEMANTICS.md §4)."""
    return unit_to_u8(clamp01(v))


@helper
def unit_to_u8(v):
    """to_u8 of a value already in [0, 1]."""
    return np.uint8(np.rint(np.float32(v) * np.float32(255.0)))
