"""Pixel maps (GL 2.1 §3.6.3, Table 3.3): glPixelMapfv/uiv/usv and glGetPixelMapfv/uiv/usv
as Mesa 22.3 stores and returns them (docs/GL-SEMANTICS.md §25.3).

Every map is float32: the colour maps (all but GL_PIXEL_MAP_I_TO_I and S_TO_S) hold
values clamped to [0, 1] (glPixelMapuiv / usv normalize: c / (2^32 − 1), c / 65535);
the index maps hold the numbers given. The I_TO_* and S_TO_S maps need a power-of-two
size. Read back: uiv gives (GLuint)(int64)(v · 4294967295.0) for every map but S_TO_S,
whose float32 bits Mesa copies out; usv gives round(v · 65535) for colour maps, the
truncated value clamped to [0, 65535] for index maps. GL_MAP_COLOR applies the colour
maps to glDrawPixels / glCopyPixels (:func:`map_color`, after scale and bias);
GL_MAP_STENCIL is state only (glPixelTransfer warns, phong.gl._drawpixels).
"""

from __future__ import annotations

import numpy as np

from phong.gl import _constants as C
from phong.gl import _convert as cv
from phong.gl._errors import GL_INVALID_ENUM, GL_INVALID_VALUE, Fail

MAPS = tuple(range(int(C.GL_PIXEL_MAP_I_TO_I), int(C.GL_PIXEL_MAP_A_TO_A) + 1))
SIZES = {int(C.GL_PIXEL_MAP_I_TO_I_SIZE) + i: m for i, m in enumerate(MAPS)}
INDEX_MAPS = (int(C.GL_PIXEL_MAP_I_TO_I), int(C.GL_PIXEL_MAP_S_TO_S))
POW2_MAPS = tuple(range(int(C.GL_PIXEL_MAP_I_TO_I), int(C.GL_PIXEL_MAP_I_TO_A) + 1))
MAX_TABLE = 256   # llvmpipe's GL_MAX_PIXEL_MAP_TABLE
_KEY = "pixel_maps"


def maps(ctx) -> dict:
    """map -> float32 array (each map starts as one 0)."""
    return ctx.misc.setdefault(_KEY, {m: np.zeros(1, np.float32) for m in MAPS})


def _map(value) -> int:
    try:
        m = int(value)
    except (TypeError, ValueError):
        raise Fail(GL_INVALID_ENUM) from None
    if m not in MAPS:
        raise Fail(GL_INVALID_ENUM)
    return m


def _store(ctx, map_, mapsize, values, scale: float | None) -> None:
    m = _map(map_)
    n = int(mapsize)
    if not 1 <= n <= MAX_TABLE or (m in POW2_MAPS and n & (n - 1)):
        raise Fail(GL_INVALID_VALUE)
    v = np.asarray(cv.raw_array(values, np.float64) if not isinstance(values, (list, tuple))
                   else np.asarray(values, np.float64)).reshape(-1)[:n]
    if v.size < n:
        v = np.concatenate([v, np.zeros(n - v.size)])
    if m in INDEX_MAPS:
        out = v.astype(np.float32)
    elif scale is None:
        out = np.clip(v.astype(np.float32), np.float32(0), np.float32(1))
    else:
        out = (v.astype(np.float32) * np.float32(scale)).astype(np.float32)
    maps(ctx)[m] = out


def glPixelMapfv(ctx, map, mapsize, values):
    _store(ctx, map, mapsize, values, None)


def glPixelMapuiv(ctx, map, mapsize, values):
    v = np.asarray(values, np.uint64) if isinstance(values, (list, tuple)) else \
        cv.raw_array(values, np.uint32)
    _store(ctx, map, mapsize, np.asarray(v, np.float64), 1.0 / 4294967295.0)


def glPixelMapusv(ctx, map, mapsize, values):
    v = np.asarray(values, np.uint16) if isinstance(values, (list, tuple)) else \
        cv.raw_array(values, np.uint16)
    _store(ctx, map, mapsize, np.asarray(v, np.float64), 1.0 / 65535.0)


def glGetPixelMapfv(ctx, map, values=None):
    return cv.result(maps(ctx)[_map(map)].copy())


def glGetPixelMapuiv(ctx, map, values=None):
    m = _map(map)
    v = maps(ctx)[m]
    if m == C.GL_PIXEL_MAP_S_TO_S:
        return cv.result(v.view(np.uint32).copy())
    big = np.trunc(v.astype(np.float64) * 4294967295.0)
    return cv.result((big.astype(np.int64) & 0xFFFFFFFF).astype(np.uint32))


def glGetPixelMapusv(ctx, map, values=None):
    m = _map(map)
    v = maps(ctx)[m]
    if m in INDEX_MAPS:
        return cv.result(np.clip(np.trunc(v), 0, 65535).astype(np.uint16))
    return cv.result(np.floor(v * np.float32(65535) + np.float32(0.5)).astype(np.uint16))


_RGBA_MAPS = (C.GL_PIXEL_MAP_R_TO_R, C.GL_PIXEL_MAP_G_TO_G, C.GL_PIXEL_MAP_B_TO_B,
              C.GL_PIXEL_MAP_A_TO_A)


def map_color(ctx, c: np.ndarray, image: np.ndarray) -> np.ndarray:
    """GL_MAP_COLOR on glDrawPixels / glCopyPixels as llvmpipe draws it (measured, §25.3).

    Mesa's state tracker looks the scaled and biased colour ``c`` (h, w, 4) float32 up in
    a 256 × 256 RGBA8 pixel-map texture with two nearest lookups (nir_lower_drawpixels):
    R and G at (s, t) = (R, G): R_TO_R[⌊x · size / 256⌋] and G_TO_G[⌊y · size / 256⌋],
    x, y = clamp(⌊c · 256⌋, 0, 255), rounded to 8 bits. The second lookup (B, A) carries
    no texture of its own in Mesa 22.3 and samples texture 0 — the image being drawn,
    ``image`` (h, w, 4) as unpacked, before scale and bias — at (s, t) = (B, A): B gets
    that texel's R and A its G. Reproduced as measured."""
    out = np.empty(c.shape, dtype=np.float32)
    m = maps(ctx)
    f32 = np.float32
    for k, name in ((0, C.GL_PIXEL_MAP_R_TO_R), (1, C.GL_PIXEL_MAP_G_TO_G)):
        table = np.rint(m[int(name)] * f32(255)) / f32(255)   # the texture is RGBA8
        t = np.clip(np.floor(c[..., k].astype(f32) * f32(256)), 0, 255).astype(np.int64)
        out[..., k] = table[(t * table.size) // 256]
    h, w = image.shape[:2]
    x = np.clip(np.floor(c[..., 2].astype(f32) * f32(w)), 0, w - 1).astype(np.int64)
    y = np.clip(np.floor(c[..., 3].astype(f32) * f32(h)), 0, h - 1).astype(np.int64)
    out[..., 2] = image[y, x, 0]
    out[..., 3] = image[y, x, 1]
    return out


def map_color_read(ctx, c: np.ndarray) -> np.ndarray:
    """GL_MAP_COLOR on glReadPixels (Mesa's _mesa_map_rgba on the CPU): map[round(clamp(c,
    0, 1) · (size − 1))], the index rounded half to even. (..., 4) float in and out."""
    out = np.empty(c.shape, dtype=np.float32)
    m = maps(ctx)
    for k, name in enumerate(_RGBA_MAPS):
        table = m[int(name)]
        x = np.clip(c[..., k].astype(np.float32), np.float32(0), np.float32(1))
        out[..., k] = table[np.rint(x * np.float32(table.size - 1)).astype(np.int64)]
    return out


def state_value(ctx, pname: int):
    """(values, kind) of GL_PIXEL_MAP_*_SIZE and GL_MAX_PIXEL_MAP_TABLE, or None."""
    if pname in SIZES:
        return [int(maps(ctx)[SIZES[pname]].size) if _KEY in ctx.misc else 1], "int"
    if pname == C.GL_MAX_PIXEL_MAP_TABLE:
        return [MAX_TABLE], "int"
    if pname in (C.GL_MAP_COLOR, C.GL_MAP_STENCIL):
        return [int(bool(ctx.misc.get(("pixeltransfer", pname), 0)))], "bool"
    if pname in (C.GL_INDEX_SHIFT, C.GL_INDEX_OFFSET):
        return [int(ctx.misc.get(("pixeltransfer", pname), 0))], "int"
    return None


def install(ns: dict) -> None:
    command = ns["_command"]
    for impl in (glPixelMapfv, glPixelMapuiv, glPixelMapusv):
        ns[impl.__name__] = command()(impl)
    for impl in (glGetPixelMapfv, glGetPixelMapuiv, glGetPixelMapusv):
        ns[impl.__name__] = command(compiled=False)(impl)
