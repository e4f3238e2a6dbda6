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

import copy

import numpy as np

from phong.gl import _arrays, _fragment, _missing, _raster_pos
from phong.gl import _constants as C
from phong.gl import _convert as cv
from phong.gl._errors import GL_INVALID_VALUE, Fail
from phong.pipeline import fragment
from phong.pipeline.raster.core import DEPTH_FUNCS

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


#: what a rectangle's fragments are: a bitmap's (the raster colour), a glDrawPixels
#: colour image's, a glCopyPixels colour copy's (fogged, not textured in llvmpipe), or
#: depth values (GL_DEPTH_COMPONENT / GL_DEPTH: neither textured nor fogged; measured)
BITMAP, PIXELS, COPY, DEPTH = "bitmap", "pixels", "copy", "depth"
_NO_COORDS = np.zeros((1, 4), _F32)
_NO_FRAGMENT_COORDS = np.zeros((0, 4), _F32)


def _unit_coords(ctx, units: int, kind: str) -> np.ndarray:
    """(units, 4) float32: the texture coordinates a rectangle's fragments take in
    llvmpipe (measured, docs/GL-SEMANTICS.md §18): unit 0 the *current* texture
    coordinates (glTexCoord, not the raster position's, no texture matrix); the other
    units their current ones for a bitmap, (0, 0, 0, 1) for glDrawPixels / glCopyPixels."""
    st = _arrays.state(ctx)
    out = np.zeros((max(units, 1), 4), _F32)
    out[:, 3] = 1
    for u in range(units):
        if u == 0 or kind == BITMAP:
            out[u] = st.pixel_texcoord(u)
    return out


def _texture_matrix_units(ctx) -> list[int]:
    """The enabled units whose texture matrix is not the identity."""
    from phong.gl import _multitex

    return [u for u in _multitex.enabled_units(ctx)
            if not np.array_equal(_multitex.unit_view(ctx, u).matrix, np.eye(4))]


def _bitmap_coords(ctx) -> bool:
    """Whether a bitmap's unit-0 texture coordinates are the bitmap texture's own, as
    llvmpipe then samples (measured, docs/GL-SEMANTICS.md §18): unit 0's texture matrix
    is not the identity. Another unit's matrix: not modelled (warns)."""
    units = _texture_matrix_units(ctx)
    if any(u != 0 for u in units):
        _missing.warn_once("texturing of glBitmap fragments under a texture matrix",
                           "of a unit other than 0: llvmpipe then reads other coordinates "
                           "(not modelled); phong takes the current texture coordinates")
    return 0 in units


class _State:
    """The per-fragment state pixel rectangles use, as of one moment."""

    __slots__ = ("scissor", "alpha", "depth_test", "depth_func", "depth_mask", "color_mask",
                 "ops", "fp", "texture", "own_coords")

    def __init__(self, ctx, kind: str = PIXELS) -> None:
        self.scissor = _fragment.scissor_rect(ctx)
        self.alpha = ctx.alpha_func if ctx.caps[C.GL_ALPHA_TEST] else None
        self.depth_test = bool(ctx.caps[C.GL_DEPTH_TEST])
        self.depth_func, self.depth_mask = ctx.depth_func, bool(ctx.depth_mask)
        self.color_mask = tuple(bool(m) for m in ctx.color_mask)
        # with stencil, blending, a logic op, fog or texturing: the packed OPS row, the fog
        # parameters and the units (fragment.window_fragments)
        self.ops = self.fp = self.texture = None
        self.own_coords = False   # unit 0 samples at the bitmap texture's coordinates
        k = _fragment.key(ctx)
        shade = kind != DEPTH and (k[5] is not None or k[6] is not None)
        if shade or any(part is not None for part in k[2:5]):
            # glCopyPixels unzoomed without fragment operations is Mesa's blit, untextured
            blit = kind == COPY and not (k[1] is not None or k[2] is not None or k[3] is not None
                                         or k[4] is not None or k[5] is not None
                                         or self.depth_test
                                         or getattr(ctx, "pixel_zoom", (1.0, 1.0)) != (1.0, 1.0))
            fog, tex = (k[5], None if blit else k[6]) if shade else (None, None)
            state = fragment.FragmentState(
                depth_test=self.depth_test, depth_func=_fragment.FUNCS[self.depth_func],
                depth_mask=self.depth_mask, color_mask=self.color_mask,
                **_fragment.fragment_state(k[:5] + (fog, None)))
            self.ops, self.fp = fragment.pack_ops(state, ctx.width, ctx.height,
                                                  ctx.stencil_bits > 0)
            zx, zy = getattr(ctx, "pixel_zoom", (1.0, 1.0))
            if kind == BITMAP or (zx < 0) != (zy < 0):
                # llvmpipe draws the rectangle as a quad whose facing glFrontFace does not
                # change: a bitmap's is back-facing, a zoomed image's back-facing when one
                # zoom is negative; then the back face's stencil state (measured, §15)
                f, b = fragment.O_ST_FRONT, fragment.O_ST_BACK
                self.ops[f:f + 7] = self.ops[b:b + 7]
            if kind == BITMAP and tex is not None:
                self.own_coords = _bitmap_coords(ctx)
            packed = fragment.pack_texture(tex)
            self.texture = (*packed, _unit_coords(ctx, packed[2].shape[0], kind)
                            if tex is not None else _NO_COORDS)


def write_fragments(ctx, x: np.ndarray, y: np.ndarray, rgba: np.ndarray, z,
                    state: _State | None = None, kind: str = PIXELS,
                    box: tuple[int, int, int, int] | None = None) -> None:
    """Window fragments (x, y int arrays; rgba (N, 4) or (4,) float; z scalar or (N,)
    float32) through the per-fragment operations GL 2.1 §4.1 gives them: pixel
    ownership, scissor, alpha test, depth test (and depth write), colour write mask —
    under ``state`` (the current state for fragments of ``kind`` when None); with
    texturing, fog, stencil, blending or a logic op, fragment.window_fragments. ``box``
    (x0, y0, w, h): the window rectangle a bitmap's texture covers (llvmpipe's quad)."""
    st = _State(ctx, kind) if state is None else state
    W, H = ctx.width, ctx.height
    if st.ops is not None:   # the ordered path's tail, fragment by fragment (§4.1)
        _ordered_fragments(ctx, st, x, y, rgba, z, box)
        return
    x0, y0, x1, y1 = st.scissor
    keep = (x >= x0) & (x < x1) & (y >= y0) & (y < y1) & (x >= 0) & (y >= 0) & (x < W) & (y < H)
    rgba = np.broadcast_to(np.asarray(rgba, dtype=_F32), (x.shape[0], 4))
    z = np.broadcast_to(np.asarray(z, dtype=_F32), x.shape)
    if st.alpha is not None:   # in 8 bits, as llvmpipe (docs/GL-SEMANTICS.md §14)
        func, ref = st.alpha
        a8 = np.rint(np.clip(rgba[:, 3], 0, 1) * _F32(255))
        r8 = np.rint(_F32(ref) * _F32(255))
        keep &= _DEPTH_FUNCS[func](a8, np.full(a8.shape, r8))
    x, y, rgba, z = x[keep], y[keep], rgba[keep], z[keep]
    if x.size == 0:
        return
    ctx.flush()
    depth = ctx.depth
    if st.depth_test:
        passed = _DEPTH_FUNCS[st.depth_func](z, depth[y, x])
        x, y, rgba, z = x[passed], y[passed], rgba[passed], z[passed]
        if st.depth_mask:
            depth[y, x] = z
    pix = y * W + x
    mask = np.asarray(st.color_mask, bool)
    if mask.all():
        ctx.color[pix] = np.clip(rgba, 0, 1)
    else:
        cols = np.flatnonzero(mask)
        ctx.color[pix[:, None], cols[None, :]] = np.clip(rgba, 0, 1)[:, cols]


def _ordered_fragments(ctx, st: _State, x: np.ndarray, y: np.ndarray, rgba, z,
                       box: tuple[int, int, int, int] | None = None) -> None:
    """write_fragments with texturing, fog, stencil, blending or a logic op:
    phong.pipeline.fragment's window_fragments (units, fog, scissor, alpha, stencil,
    depth, blend / logic op, masks)."""
    inside = (x >= 0) & (y >= 0) & (x < ctx.width) & (y < ctx.height)   # pixel ownership
    x, y = x[inside].astype(np.int64), y[inside].astype(np.int64)
    if x.size == 0:
        return
    rgba = np.ascontiguousarray(np.clip(np.broadcast_to(np.asarray(rgba, dtype=_F32),
                                                        (inside.shape[0], 4))[inside], 0, 1),
                                dtype=_F32)
    z = np.ascontiguousarray(np.broadcast_to(np.asarray(z, dtype=_F32), inside.shape)[inside])
    ctx.flush()
    func, write = DEPTH_FUNCS[_fragment.FUNCS[st.depth_func]], st.depth_mask
    if not st.depth_test:
        func, write = DEPTH_FUNCS["always"], False
    stencil = ctx.stencil.reshape(-1) if st.ops[fragment.O_STENCIL] else np.zeros(0, np.uint8)
    tex, tlev, tops, tenv, coords = st.texture
    fcoords = _NO_FRAGMENT_COORDS
    if st.own_coords and box is not None:
        # the bitmap texture's (s, t) at the pixel centre: (x − x0 + ½)/w, (y − y0 + ½)/h
        fcoords = np.zeros((x.shape[0], 4), _F32)
        fcoords[:, 0] = (x - box[0]).astype(_F32) + _F32(0.5)
        fcoords[:, 0] /= _F32(box[2])
        fcoords[:, 1] = (y - box[1]).astype(_F32) + _F32(0.5)
        fcoords[:, 1] /= _F32(box[3])
        fcoords[:, 3] = 1
    tcol, tcol0 = fragment.window_texels(tex, tlev, tops, tenv, coords, fcoords, x.shape[0])
    fragment.window_fragments(y * ctx.width + x, x, y, rgba, z, st.ops, st.fp, func, write,
                              np.array(st.color_mask, np.bool_), ctx.depth.reshape(-1),
                              ctx.color, stencil, tops, tenv, tcol, tcol0)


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
    if ctx.render_mode == C.GL_SELECT:   # a hit at the raster z, nothing drawn (§5.2)
        from phong.gl import _select

        _select.hit(ctx, rp.position[2])
    elif ctx.render_mode == C.GL_FEEDBACK:   # a token and the raster position (§5.3)
        from phong.gl import _feedback

        _feedback.raster(ctx, C.GL_BITMAP_TOKEN, rp)
    elif w and h and bitmap is not None:
        bits = (bitmap if isinstance(bitmap, np.ndarray) and bitmap.dtype == bool
                else unpack_bitmap(ctx, w, h, bitmap))
        xr, yr = rp.position[0], rp.position[1]
        # Mesa's origin: floor(x_r + 0.0001 − x_o) ("to satisfy conformance tests")
        bx = int(np.floor(_F32(xr) + _F32(0.0001) - _F32(xorig)))
        by = int(np.floor(_F32(yr) + _F32(0.0001) - _F32(yorig)))
        _accumulate(ctx, bx, by, bits, rp)
    _raster_pos.advance(ctx, float(xmove), float(ymove))


# llvmpipe (Mesa's state tracker) gathers consecutive bitmaps of one colour and z into a
# 512×32 cache and draws them as one quad later: at a glBitmap that does not fit (under
# the depth, alpha and mask state of that call, the scissor of the cached ones), or at the next draw, clear, pixel read or glFlush / glFinish
# (under the state of the last glBitmap call, the last one Mesa validated): measured,
# docs/GL-SEMANTICS.md §15.
CACHE_WIDTH, CACHE_HEIGHT = 512, 32
_Z_EPSILON = 1e-6


class _Cache:
    __slots__ = ("xpos", "ypos", "z", "color", "xs", "ys", "state")

    def __init__(self, xpos: int, ypos: int, z: float, color: tuple) -> None:
        self.xpos, self.ypos, self.z, self.color = xpos, ypos, z, color
        self.state: _State | None = None
        self.xs: list[np.ndarray] = []
        self.ys: list[np.ndarray] = []


def _accumulate(ctx, x: int, y: int, bits: np.ndarray, rp) -> None:
    h, w = bits.shape
    cache = getattr(ctx, "bitmap_cache", None)
    state = _State(ctx, BITMAP)   # Mesa validates the state at each glBitmap
    if w > CACHE_WIDTH or h > CACHE_HEIGHT:
        flush_cache(ctx, state)
        jj, ii = np.nonzero(bits)
        write_fragments(ctx, ii + x, jj + y, np.array(rp.color, _F32), bitmap_z(rp.position[2]),
                        state, box=(x, y, w, h))
        return
    z = float(_F32(rp.position[2]))
    if cache is not None:
        px, py = x - cache.xpos, y - cache.ypos
        if (px < 0 or px + w > CACHE_WIDTH or py < 0 or py + h > CACHE_HEIGHT
                or cache.color != rp.color or abs(_F32(z) - _F32(cache.z)) > _Z_EPSILON):
            flush_cache(ctx, state)
            cache = None
    if cache is None:
        cache = ctx.bitmap_cache = _Cache(x, y - (CACHE_HEIGHT - h) // 2, z, rp.color)
    jj, ii = np.nonzero(bits)
    cache.xs.append(ii + x)
    cache.ys.append(jj + y)
    cache.state = state


def flush_cache(ctx, state: _State | None = None) -> None:
    """Draw the bitmaps gathered so far (the Context calls this before any draw, clear or
    read), under ``state`` or else the state of the last glBitmap call."""
    cache = getattr(ctx, "bitmap_cache", None)
    if cache is None:
        return
    ctx.bitmap_cache = None
    if state is not None and cache.state is not None:
        # flushed by a glBitmap: its depth / alpha / mask state, the cached bitmaps'
        # scissor (measured)
        state = copy.copy(state)
        state.scissor = cache.state.scissor
    if not cache.xs:
        return
    xs, ys = np.concatenate(cache.xs), np.concatenate(cache.ys)
    # the cache is one bitmap: a pixel set by two glyphs is one fragment
    key = np.unique((ys - cache.ypos).astype(np.int64) * CACHE_WIDTH + (xs - cache.xpos))
    write_fragments(ctx, key % CACHE_WIDTH + cache.xpos, key // CACHE_WIDTH + cache.ypos,
                    np.array(cache.color, _F32), bitmap_z(cache.z),
                    cache.state if state is None else state,
                    box=(cache.xpos, cache.ypos, CACHE_WIDTH, CACHE_HEIGHT))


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
