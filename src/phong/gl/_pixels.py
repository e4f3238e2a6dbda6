"""glReadPixels for every format/type pair GL 2.1 allows (§4.3.2, Tables 3.5–3.8).

The colour buffer is RGBA8 (what a GLUT window and the Mesa reference have), the
depth buffer float32. The conversions are Mesa 22.3.6's (llvmpipe, measured on every
pair through PyOpenGL; tests/gl/test_pixels.py compares each with Mesa):

- colour components from 8 bits: GL_UNSIGNED_SHORT / _INT replicate the byte
  (c·257, c·0x01010101), the signed types round c/255·(2^(b−1) − 1) to nearest,
  GL_FLOAT is c·float32(1/255); packed types round c/255·(2^b − 1) per field,
  except 10-bit fields, which replicate the byte's top bits;
- GL_LUMINANCE is R + G + B clamped to 1 (§4.3.2), GL_LUMINANCE_ALPHA adds A; to
  GL_FLOAT / _INT / _UNSIGNED_INT in float32 (the sum, then the product truncated).
  One deviation, kept on purpose: a component of exactly 1.0 there gives Mesa 0
  (GL_UNSIGNED_INT) or INT_MIN (GL_INT), its float32 product overflowing; phong gives
  GL's 2^32 − 1 and 2^31 − 1;
- depth (phong's buffer is float32; compared with the reference's
  GL_DEPTH_COMPONENT32F — a real GLUT_DEPTH window has 24 bits, which Mesa would
  quantize first): GL_FLOAT as stored; GL_UNSIGNED_INT and GL_INT truncate d·(2^32 − 1) and
  d·(2^31 − 1) (in double), GL_UNSIGNED_SHORT rounds d·65535, GL_UNSIGNED_BYTE
  truncates d·255, GL_SHORT and GL_BYTE truncate (d·(2^b − 1) − 1)/2 (Mesa's
  FLOAT_TO_SHORT / FLOAT_TO_BYTE), in float32.

Errors (Mesa's codes): GL_BITMAP with a non-index format, or a type GL does not
know, or a format it does not know (GL 2.1's rule: Mesa gives GL_INVALID_OPERATION
there): GL_INVALID_ENUM; a packed type with a format it does not fit, GL_COLOR_INDEX
(no colour-index mode), GL_STENCIL_INDEX without a stencil buffer: GL_INVALID_OPERATION
(with one, GLUT_STENCIL, the 8-bit values in the unsigned, GL_SHORT, GL_INT and GL_FLOAT
types);
negative width or height: GL_INVALID_VALUE.

Results as PyOpenGL returns them: GL_UNSIGNED_BYTE (with ``outputType=bytes``, the
default) the bytes of the rows, bottom row first; otherwise a NumPy array of the
type's dtype shaped (width, height, components), or (width, height) for one
component or a packed type; into ``array`` when one is given. With a
GL_PIXEL_PACK_BUFFER bound, ``array`` is a byte offset into it (None: 0) and
nothing is returned. Pixels outside the window read as 0.
"""

from __future__ import annotations

import numpy as np

from phong.gl import _buffers
from phong.gl import _constants as C
from phong.gl._errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, Fail

# format -> the RGBA8 channels it reads (None: depth; "L": luminance)
FORMATS = {C.GL_RED: (0,), C.GL_GREEN: (1,), C.GL_BLUE: (2,), C.GL_ALPHA: (3,),
           C.GL_RGB: (0, 1, 2), C.GL_RGBA: (0, 1, 2, 3), C.GL_BGR: (2, 1, 0),
           C.GL_BGRA: (2, 1, 0, 3), C.GL_LUMINANCE: ("L",), C.GL_LUMINANCE_ALPHA: ("L", 3),
           C.GL_DEPTH_COMPONENT: None}
_UNAVAILABLE = (C.GL_COLOR_INDEX, C.GL_STENCIL_INDEX)

BASIC_TYPES = {C.GL_UNSIGNED_BYTE: np.uint8, C.GL_BYTE: np.int8,
               C.GL_UNSIGNED_SHORT: np.uint16, C.GL_SHORT: np.int16,
               C.GL_UNSIGNED_INT: np.uint32, C.GL_INT: np.int32, C.GL_FLOAT: np.float32}
# packed type -> (dtype, field widths from the most significant bit down, reversed)
# "reversed": the first component goes in the least significant field (the _REV types).
PACKED = {
    C.GL_UNSIGNED_BYTE_3_3_2: (np.uint8, (3, 3, 2), False),
    C.GL_UNSIGNED_BYTE_2_3_3_REV: (np.uint8, (2, 3, 3), True),
    C.GL_UNSIGNED_SHORT_5_6_5: (np.uint16, (5, 6, 5), False),
    C.GL_UNSIGNED_SHORT_5_6_5_REV: (np.uint16, (5, 6, 5), True),
    C.GL_UNSIGNED_SHORT_4_4_4_4: (np.uint16, (4, 4, 4, 4), False),
    C.GL_UNSIGNED_SHORT_4_4_4_4_REV: (np.uint16, (4, 4, 4, 4), True),
    C.GL_UNSIGNED_SHORT_5_5_5_1: (np.uint16, (5, 5, 5, 1), False),
    C.GL_UNSIGNED_SHORT_1_5_5_5_REV: (np.uint16, (1, 5, 5, 5), True),
    C.GL_UNSIGNED_INT_8_8_8_8: (np.uint32, (8, 8, 8, 8), False),
    C.GL_UNSIGNED_INT_8_8_8_8_REV: (np.uint32, (8, 8, 8, 8), True),
    C.GL_UNSIGNED_INT_10_10_10_2: (np.uint32, (10, 10, 10, 2), False),
    C.GL_UNSIGNED_INT_2_10_10_10_REV: (np.uint32, (2, 10, 10, 10), True),
}
PACKED_NAMES = {t: n for n in dir(C) if n.startswith("GL_UNSIGNED_") for t in [getattr(C, n)]
                if t in PACKED}
# Table 3.8: the formats each packed type takes.
_PACKED_FORMATS = {t: ((C.GL_RGB,) if len(fields) == 3 else (C.GL_RGBA, C.GL_BGRA))
                   for t, (_, fields, _) in PACKED.items()}


def allowed_pairs() -> list[tuple[int, int]]:
    """Every (format, type) GL 2.1 allows glReadPixels on an RGBA8 + depth window."""
    pairs = [(f, t) for f in FORMATS for t in BASIC_TYPES]
    pairs += [(f, t) for t, fs in _PACKED_FORMATS.items() for f in fs]
    return pairs


def _check(fmt, type_) -> tuple[int, int]:
    try:
        f, t = int(fmt), int(type_)
    except (TypeError, ValueError):
        raise Fail(GL_INVALID_ENUM) from None
    if t == C.GL_BITMAP:
        raise Fail(GL_INVALID_OPERATION if f in _UNAVAILABLE else GL_INVALID_ENUM)
    if t not in BASIC_TYPES and t not in PACKED:
        raise Fail(GL_INVALID_ENUM)
    if f in _UNAVAILABLE:
        raise Fail(GL_INVALID_OPERATION)
    if f not in FORMATS:
        raise Fail(GL_INVALID_ENUM)   # GL's rule; Mesa 22.3.6 says GL_INVALID_OPERATION
    if t in PACKED and f not in _PACKED_FORMATS[t]:
        raise Fail(GL_INVALID_OPERATION)
    return f, t


_INV255 = np.float32(1) / np.float32(255)   # Mesa multiplies by the float32 reciprocal


def _from_unorm8(c: np.ndarray, type_: int) -> np.ndarray:
    """8-bit colour components as ``type_`` (Mesa's unorm8 conversions)."""
    c = c.astype(np.uint32)
    if type_ == C.GL_UNSIGNED_BYTE:
        return c.astype(np.uint8)
    if type_ == C.GL_UNSIGNED_SHORT:
        return (c * 257).astype(np.uint16)
    if type_ == C.GL_UNSIGNED_INT:
        return c * np.uint32(0x01010101)
    if type_ == C.GL_FLOAT:
        return c.astype(np.float32) * _INV255
    bits = {C.GL_BYTE: 8, C.GL_SHORT: 16, C.GL_INT: 32}[type_]
    scale = float(2 ** (bits - 1) - 1)
    return np.rint(c / 255.0 * scale).astype(BASIC_TYPES[type_])


def _from_float(f: np.ndarray, type_: int) -> np.ndarray:
    """Float32 components in [0, 1] as GL_FLOAT, GL_UNSIGNED_INT or GL_INT (Mesa's float path,
    which luminance takes): the product in float32, truncated. At 1.0 Mesa's float32 product
    (2^32, 2^31) overflows to 0 / INT_MIN; phong gives GL's 2^32 − 1 / 2^31 − 1."""
    if type_ == C.GL_FLOAT:
        return f.astype(np.float32)
    scale = 4294967295.0 if type_ == C.GL_UNSIGNED_INT else 2147483647.0
    v = np.trunc((f * np.float32(scale)).astype(np.float64))
    return np.minimum(v, scale).astype(BASIC_TYPES[type_])


def _pack(c: np.ndarray, type_: int) -> np.ndarray:
    """(..., n) 8-bit components packed into one integer per pixel.

    Fields narrower than 8 bits round c/255·(2^b − 1); 10-bit fields replicate the
    byte's top bits (c << 2 | c >> 6), as Mesa does."""
    dtype, fields, rev = PACKED[type_]
    comps = list(range(c.shape[-1]))
    if rev:
        comps = comps[::-1]   # the first component in the lowest field
    out = np.zeros(c.shape[:-1], dtype=np.uint64)
    for k, bits in zip(comps, fields, strict=True):
        ck = c[..., k].astype(np.uint64)
        if bits == 10:
            v = (ck << np.uint64(2)) | (ck >> np.uint64(6))
        elif bits == 8:
            v = ck
        else:
            v = np.rint(ck.astype(np.float64) * (2 ** bits - 1) / 255).astype(np.uint64)
        out = (out << np.uint64(bits)) | v
    return out.astype(dtype)


def _from_depth(d: np.ndarray, type_: int) -> np.ndarray:
    """Depth values (float32) as ``type_`` (Mesa's FLOAT_TO_* for a float depth buffer)."""
    f32 = np.float32
    if type_ == C.GL_FLOAT:
        return d.astype(np.float32)
    if type_ == C.GL_UNSIGNED_INT:
        return np.trunc(d.astype(np.float64) * 4294967295.0).astype(np.uint32)
    if type_ == C.GL_INT:
        return np.trunc(d.astype(np.float64) * 2147483647.0).astype(np.int32)
    if type_ == C.GL_UNSIGNED_SHORT:
        return np.rint(d * f32(65535)).astype(np.uint16)
    if type_ == C.GL_UNSIGNED_BYTE:
        return np.trunc(d * f32(255)).astype(np.uint8)
    if type_ == C.GL_SHORT:
        return np.trunc((d * f32(65535) - f32(1)) / f32(2)).astype(np.int16)
    return np.trunc((d * f32(255) - f32(1)) / f32(2)).astype(np.int8)   # GL_BYTE


def convert(rgba8: np.ndarray, depth: np.ndarray, fmt: int, type_: int) -> np.ndarray:
    """(H, W, n) or (H, W) pixels of ``fmt``/``type_`` from RGBA8 (H, W, 4) and depth (H, W)."""
    channels = FORMATS[fmt]
    if channels is None:
        return _from_depth(depth, type_)
    if channels[0] == "L" and type_ in (C.GL_FLOAT, C.GL_UNSIGNED_INT, C.GL_INT):
        # §4.3.2: L = R + G + B clamped to [0, 1], summed in float32 as Mesa does
        f = rgba8.astype(np.float32) * _INV255
        lum = np.minimum(f[..., 0] + f[..., 1] + f[..., 2], np.float32(1))
        out = _from_float(np.stack([lum] + [f[..., 3]] * (len(channels) - 1), -1), type_)
        return out[..., 0] if out.shape[-1] == 1 else out
    parts = []
    for ch in channels:
        if ch == "L":   # §4.3.2: L = R + G + B, clamped to [0, 1]
            parts.append(np.minimum(rgba8[..., :3].astype(np.uint32).sum(-1), 255))
        else:
            parts.append(rgba8[..., ch].astype(np.uint32))
    c = np.stack(parts, axis=-1)
    if type_ in PACKED:
        return _pack(c, type_)
    out = _from_unorm8(c, type_)
    return out[..., 0] if out.shape[-1] == 1 else out


_STENCIL_TYPES = (C.GL_UNSIGNED_BYTE, C.GL_UNSIGNED_SHORT, C.GL_SHORT, C.GL_UNSIGNED_INT,
                  C.GL_INT, C.GL_FLOAT)


def _stencil_read(ctx, format, type) -> bool:
    """GL_STENCIL_INDEX from a framebuffer that has a stencil buffer (GLUT_STENCIL), in a
    type that holds the 8-bit values as they are."""
    try:
        return (int(format) == C.GL_STENCIL_INDEX and ctx.stencil is not None
                and int(type) in _STENCIL_TYPES)
    except (TypeError, ValueError):
        return False


def _read_stencil(ctx, x, y, w, h, type_, array, outputType):
    """The stencil values (GL 2.1 §4.3.2: indices, not normalized), as PyOpenGL returns
    one-component pixels: bytes for GL_UNSIGNED_BYTE, else a (width, height) array."""
    if w < 0 or h < 0:
        raise Fail(GL_INVALID_VALUE)
    ctx.flush()
    out = np.zeros((h, w), dtype=BASIC_TYPES[type_])
    x0, x1 = max(x, 0), min(x + w, ctx.width)
    y0, y1 = max(y, 0), min(y + h, ctx.height)
    if x1 > x0 and y1 > y0:
        out[y0 - y:y1 - y, x0 - x:x1 - x] = ctx.stencil[y0:y1, x0:x1]
    if array is not None:
        target = np.asarray(array)
        target.reshape(-1).view(np.uint8)[: out.nbytes] = out.reshape(-1).view(np.uint8)
        return array
    if type_ == C.GL_UNSIGNED_BYTE and outputType is bytes:
        return out.tobytes()
    return out.reshape(w, h)


def swap_bytes(ctx, data: np.ndarray) -> np.ndarray:
    """GL_PACK_SWAP_BYTES (GL 2.1 §4.3.2): each element of 2 or 4 bytes (a component or a
    packed pixel) byte-reversed."""
    if data.dtype.itemsize > 1 and ctx.misc.get(("pixelstore", C.GL_PACK_SWAP_BYTES), 0):
        return data.byteswap()
    return data


def read_pixels(ctx, x, y, width, height, format, type, array=None, outputType=bytes):
    """glReadPixels on ``ctx`` (see the module docstring)."""
    x, y, w, h = int(x), int(y), int(width), int(height)
    try:
        t = int(type)
        if array is None and t in PACKED and len(PACKED[t][1]) == 3 \
                and int(format) in (C.GL_RGBA, C.GL_BGRA):
            # PyOpenGL sizes its output array first and refuses these before calling GL
            raise ValueError(f"Image type: {PACKED_NAMES[t]} ({PACKED_NAMES[t]}) supports 3 "
                             f"components, format {int(format):#x} has 4")
    except (TypeError, ValueError) as e:
        if isinstance(e, ValueError) and str(e).startswith("Image type"):
            raise
    if _stencil_read(ctx, format, type):
        return _read_stencil(ctx, x, y, w, h, int(type), array, outputType)
    fmt, type_ = _check(format, type)
    if w < 0 or h < 0:
        raise Fail(GL_INVALID_VALUE)
    pack = _buffers.state(ctx).bound(C.GL_PIXEL_PACK_BUFFER)
    offset = None
    if pack is not None:
        offset = _buffers.offset_of(array)
        if offset is None:
            raise ValueError("glReadPixels: a GL_PIXEL_PACK_BUFFER is bound, so the last "
                             "argument is a byte offset into it (None, an int or c_void_p)")
    ctx.flush()
    rgba8 = np.zeros((h, w, 4), dtype=np.uint8)
    depth = np.zeros((h, w), dtype=np.float32)
    x0, x1 = max(x, 0), min(x + w, ctx.width)
    y0, y1 = max(y, 0), min(y + h, ctx.height)
    if x1 > x0 and y1 > y0:
        img = ctx.color.reshape(ctx.height, ctx.width, 4)[y0:y1, x0:x1]
        # stored as RGBA8: round(c·255) (docs/GL-SEMANTICS.md §4); a NaN colour reads as 0
        rgba8[y0 - y:y1 - y, x0 - x:x1 - x] = np.rint(np.clip(np.nan_to_num(img, nan=0.0), 0, 1)
                                                      * 255)
        depth[y0 - y:y1 - y, x0 - x:x1 - x] = ctx.depth[y0:y1, x0:x1]
    if ctx.misc.get(("pixeltransfer", C.GL_MAP_COLOR)):   # GL_MAP_COLOR (phong.gl._pixelmap)
        from phong.gl import _pixelmap

        mapped = _pixelmap.map_color_read(ctx, rgba8.astype(np.float32) / np.float32(255))
        rgba8 = np.rint(mapped * np.float32(255)).astype(np.uint8)
    data = swap_bytes(ctx, np.ascontiguousarray(convert(rgba8, depth, fmt, type_)))
    if pack is not None:
        raw = data.reshape(-1).view(np.uint8)
        if offset < 0 or offset + raw.size > pack.data.size:
            raise Fail(GL_INVALID_OPERATION)
        if pack.mapped:
            raise Fail(GL_INVALID_OPERATION)
        pack.data[offset:offset + raw.size] = raw
        pack.version += 1
        return None
    ncomp = data.shape[2] if data.ndim == 3 else 1
    shaped = data.reshape((w, h, ncomp) if ncomp > 1 else (w, h))
    if array is not None:   # PyOpenGL: the array as the type's array type, filled
        target = np.asarray(array)
        if target.dtype != data.dtype or not target.flags.c_contiguous:
            target = np.array(target, dtype=data.dtype)
            array = target
        if target.nbytes < data.nbytes:
            raise ValueError(f"glReadPixels: array holds {target.nbytes} bytes; "
                             f"{w}x{h} pixels need {data.nbytes}")
        target.reshape(-1).view(np.uint8)[: data.nbytes] = data.reshape(-1).view(np.uint8)
        return array
    if type_ == C.GL_UNSIGNED_BYTE and outputType is bytes:
        return data.tobytes()
    return shaped
