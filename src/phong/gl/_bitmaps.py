"""glBitmap (GL 2.1 §3.7) and the fragments of pixel rectangles.

A bitmap is drawn at the current raster position when it is valid: the bit (i, j) of
the unpacked bitmap (GL_UNPACK_* rules for GL_BITMAP: rows padded to the alignment,
GL_UNPACK_LSB_FIRST, ROW_LENGTH, SKIP_PIXELS / ROWS) makes a fragment at window
(⌊x_r − x_o⌋ + i, ⌊y_r − y_o⌋ + j) with the raster position's colour and z; then the
raster position moves by (x_move, y_move), valid or not drawn. The fragments go through
the per-fragment operations (:func:`write_fragments`). Measured details in
docs/GL-SEMANTICS.md §15.
"""

from __future__ import annotations

import numpy as np

from phong.gl import _constants as C
from phong.gl import _convert as cv
from phong.gl import _fragment, _missing, _raster_pos
from phong.gl._errors import GL_INVALID_VALUE, Fail

_F32 = np.float32

_DEPTH_FUNCS = {
    C.GL_NEVER: lambda z, d: np.zeros(z.shape, bool), C.GL_LESS: np.less,
    C.GL_EQUAL: np.equal, C.GL_LEQUAL: np.less_equal, C.GL_GREATER: np.greater,
    C.GL_NOTEQUAL: np.not_equal, C.GL_GEQUAL: np.greater_equal,
    C.GL_ALWAYS: lambda z, d: np.ones(z.shape, bool),
}


def _pixelstore(ctx, pname: int, default: int) -> int:
    return int(ctx.misc.get(("pixelstore", pname), default))


def unpack_bitmap(ctx, width: int, height: int, data) -> np.ndarray:
    """(height, width) bool: the client's bitmap under the unpack rules (GL 2.1 §3.6.4,
    GL_BITMAP: 8 bits a byte, MSB first unless GL_UNPACK_LSB_FIRST)."""
    if width == 0 or height == 0 or data is None:
        return np.zeros((height, width), bool)
    align = _pixelstore(ctx, C.GL_UNPACK_ALIGNMENT, 4)
    row_len = _pixelstore(ctx, C.GL_UNPACK_ROW_LENGTH, 0) or width
    skip_px = _pixelstore(ctx, C.GL_UNPACK_SKIP_PIXELS, 0)
    skip_rows = _pixelstore(ctx, C.GL_UNPACK_SKIP_ROWS, 0)
    lsb = bool(_pixelstore(ctx, C.GL_UNPACK_LSB_FIRST, 0))
    row_bytes = (row_len + 7) // 8
    stride = (row_bytes + align - 1) // align * align
    raw = (np.frombuffer(bytes(data), np.uint8) if isinstance(data, (bytes, bytearray))
           else np.frombuffer(cv.raw_array(data, np.uint8).tobytes(), np.uint8))
    need = (skip_rows + height) * stride
    if raw.size < need:   # reading past the client's array: the missing bytes read as 0
        raw = np.concatenate([raw, np.zeros(need - raw.size, np.uint8)])
    rows = raw[skip_rows * stride:(skip_rows + height) * stride].reshape(height, stride)
    bits = np.unpackbits(rows, axis=1, bitorder="little" if lsb else "big")
    return bits[:, skip_px:skip_px + width].astype(bool)


def _warn_unmodelled(ctx) -> None:
    for cap, what in ((C.GL_BLEND, "blending"), (C.GL_COLOR_LOGIC_OP, "logic op"),
                      (C.GL_STENCIL_TEST, "the stencil test"), (C.GL_FOG, "fog"),
                      (C.GL_TEXTURE_2D, "texturing")):
        if ctx.caps.get(cap):
            _missing.warn_once(f"{what} on glBitmap / glDrawPixels fragments",
                               "phong applies the scissor, alpha and depth tests and the "
                               "write masks to pixel rectangles, not this operation")


def write_fragments(ctx, x: np.ndarray, y: np.ndarray, rgba: np.ndarray, z) -> None:
    """Window fragments (x, y int arrays; rgba (N, 4) or (4,) float; z scalar or (N,)
    float32) through the per-fragment operations GL 2.1 §4.1 gives them: pixel
    ownership, scissor, alpha test, depth test (and depth write), colour write mask."""
    _warn_unmodelled(ctx)
    W, H = ctx.width, ctx.height
    x0, y0, x1, y1 = _fragment.scissor_rect(ctx)
    keep = (x >= x0) & (x < x1) & (y >= y0) & (y < y1) & (x >= 0) & (y >= 0) & (x < W) & (y < H)
    rgba = np.broadcast_to(np.asarray(rgba, dtype=_F32), (x.shape[0], 4))
    z = np.broadcast_to(np.asarray(z, dtype=_F32), x.shape)
    if ctx.caps[C.GL_ALPHA_TEST]:   # in 8 bits, as llvmpipe (docs/GL-SEMANTICS.md §14)
        func, ref = ctx.alpha_func
        a8 = np.rint(np.clip(rgba[:, 3], 0, 1) * _F32(255))
        r8 = np.rint(_F32(ref) * _F32(255))
        keep &= _DEPTH_FUNCS[func](a8, np.full(a8.shape, r8))
    x, y, rgba, z = x[keep], y[keep], rgba[keep], z[keep]
    if x.size == 0:
        return
    ctx.flush()
    depth = ctx.depth
    if ctx.caps[C.GL_DEPTH_TEST]:
        passed = _DEPTH_FUNCS[ctx.depth_func](z, depth[y, x])
        x, y, rgba, z = x[passed], y[passed], rgba[passed], z[passed]
        if ctx.depth_mask:
            depth[y, x] = z
    pix = y * W + x
    mask = np.asarray(ctx.color_mask, bool)
    if mask.all():
        ctx.color[pix] = np.clip(rgba, 0, 1)
    else:
        cols = np.flatnonzero(mask)
        ctx.color[pix[:, None], cols[None, :]] = np.clip(rgba, 0, 1)[:, cols]


def bitmap_z(zw: float) -> np.float32:
    """The window z a bitmap's fragments get: llvmpipe draws the bitmap as a quad at
    z_ndc = 2·z_r − 1 through a [0, 1] viewport (float32; docs/GL-SEMANTICS.md §15)."""
    z_ndc = _F32(zw) * _F32(2) - _F32(1)
    return z_ndc * _F32(0.5) + _F32(0.5)


def glBitmap(ctx, width, height, xorig, yorig, xmove, ymove, bitmap):
    w, h = int(width), int(height)
    if w < 0 or h < 0:
        raise Fail(GL_INVALID_VALUE)
    rp = _raster_pos.get(ctx)
    if not rp.valid:
        return
    if w and h and bitmap is not None:
        bits = (bitmap if isinstance(bitmap, np.ndarray) and bitmap.dtype == bool
                else unpack_bitmap(ctx, w, h, bitmap))
        jj, ii = np.nonzero(bits)
        if jj.size:
            xr, yr = rp.position[0], rp.position[1]
            bx = int(np.floor(_F32(xr) - _F32(xorig)))
            by = int(np.floor(_F32(yr) - _F32(yorig)))
            write_fragments(ctx, ii + bx, jj + by, np.array(rp.color, _F32),
                            bitmap_z(rp.position[2]))
    _raster_pos.advance(ctx, float(xmove), float(ymove))


def _record_bitmap(ctx, width, height, xorig, yorig, xmove, ymove, bitmap):
    """Compiled into a display list: unpacked now, under the pixel store of the
    glNewList time (GL 2.1 §5.4)."""
    w, h = int(width), int(height)
    if w < 0 or h < 0:
        raise Fail(GL_INVALID_VALUE)
    bits = unpack_bitmap(ctx, w, h, bitmap) if w and h and bitmap is not None else None
    return (glBitmap, False, (w, h, float(xorig), float(yorig), float(xmove), float(ymove),
                              bits))


def install(ns: dict) -> None:
    """Wrap the entry points with GL.py's ``_command`` and add them to ``ns``."""
    ns["glBitmap"] = ns["_command"](record=_record_bitmap)(glBitmap)
