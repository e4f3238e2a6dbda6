"""Polygon offset (GL 2.1 §3.6.5): glPolygonOffset and the depth offset of each polygon.

o = m · factor + r · units with m = max(|∂z_w/∂x_w|, |∂z_w/∂y_w|) of the polygon in window
space, computed as llvmpipe does it in float32 (docs/GL-SEMANTICS.md §13): filled
polygons in its triangle setup (from v0 − v1 and v2 − v0), the outlines and vertices of
GL_LINE / GL_POINT polygons in the draw module's offset stage (from v0 − v2 and v1 − v2,
added to the vertices' z and clamped to [0, 1]). r · units is ``units · 2 · mrd`` with
mrd = 1 / (2²⁴ − 1), the minimum resolvable difference of the 24-bit depth buffer of a
GLUT_DEPTH window (the factor 2 is llvmpipe's).
"""

from __future__ import annotations

import numpy as np

from phong.gl import _clipplanes
from phong.gl import _constants as C
from phong.pipeline.raster import lines as raster_lines

MRD = 1.0 / ((1 << 24) - 1)
_F32 = np.float32
_KEY = "polygon_offset"
CAPS = {C.GL_FILL: C.GL_POLYGON_OFFSET_FILL, C.GL_LINE: C.GL_POLYGON_OFFSET_LINE,
        C.GL_POINT: C.GL_POLYGON_OFFSET_POINT}


def params(ctx) -> tuple[float, float]:
    """(factor, units) as glPolygonOffset stored them (float32)."""
    return ctx.misc.get(_KEY, (0.0, 0.0))


def active(ctx, polygon_mode: int) -> tuple[float, float] | None:
    """(factor, units) when offset applies to polygons drawn in ``polygon_mode``."""
    if not ctx.caps[CAPS[polygon_mode]]:
        return None
    factor, units = params(ctx)
    return None if factor == 0 and units == 0 else (factor, units)


def triangle_offsets(clip: np.ndarray, tris: np.ndarray, viewport, depth_range,
                     factor: float, units: float, setup: bool) -> np.ndarray:
    """(T,) float32 offset of each triangle. ``setup``: llvmpipe's triangle setup (filled
    polygons), else the draw module's offset stage (polygon modes GL_LINE / GL_POINT).
    A triangle with a vertex behind the eye gets the offset of its window-space
    projection where it has one, else 0."""
    c = clip[tris].reshape(-1, 4)
    ok = (c[:, 3] > 0).reshape(-1, 3).all(axis=1)
    c = np.where(c[:, 3:4] > 0, c, 1.0)
    x, y, z, _ = raster_lines.window_positions(c, viewport, depth_range)
    x, y, z = (v.reshape(-1, 3).astype(_F32) for v in (x, y, z))
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        if setup:
            dx01, dy01, dz01 = x[:, 0] - x[:, 1], y[:, 0] - y[:, 1], z[:, 0] - z[:, 1]
            dx20, dy20, dz20 = x[:, 2] - x[:, 0], y[:, 2] - y[:, 0], z[:, 2] - z[:, 0]
            ooa = _F32(1) / (dx01 * dy20 - dy01 * dx20)
            dzdx = np.abs((dz20 * dy01 - dy20 * dz01) * ooa)
            dzdy = np.abs((dx20 * dz01 - dz20 * dx01) * ooa)
        else:
            ex, ey, ez = x[:, 0] - x[:, 2], y[:, 0] - y[:, 2], z[:, 0] - z[:, 2]
            fx, fy, fz = x[:, 1] - x[:, 2], y[:, 1] - y[:, 2], z[:, 1] - z[:, 2]
            inv = _F32(1) / (ex * fy - ey * fx)
            dzdx = np.abs((ey * fz - ez * fy) * inv)
            dzdy = np.abs((ez * fx - ex * fz) * inv)
        m = np.where(dzdx > dzdy, dzdx, dzdy)
        off = _F32(units * MRD * 2) + m * _F32(factor)
    return np.where(ok & np.isfinite(off), off, _F32(0)).astype(_F32)


def shift_z(clip: np.ndarray, off: np.ndarray, depth_range) -> np.ndarray:
    """Clip coordinates whose window z is moved by ``off`` (per row)."""
    n, f = (float(v) for v in depth_range)
    if f == n:
        return clip
    out = clip.copy()
    out[:, 2] = clip[:, 2] + (2.0 * off.astype(np.float64) / (f - n)) * clip[:, 3]
    return out


def shift_z_saturated(clip: np.ndarray, off: np.ndarray, depth_range) -> np.ndarray:
    """Clip coordinates whose window z is z_w + off clamped to [0, 1] (the draw module's
    offset stage, per vertex)."""
    n, f = (float(v) for v in depth_range)
    if f == n:
        return clip
    w = clip[:, 3]
    zw = (clip[:, 2] / w) * ((f - n) / 2) + (n + f) / 2
    zw = np.clip(zw + off.astype(np.float64), 0.0, 1.0)
    out = clip.copy()
    out[:, 2] = ((zw - (n + f) / 2) / ((f - n) / 2)) * w
    return out


def glPolygonOffset(ctx, factor, units):
    """§3.6.5: the factor and units of the depth offset (stored as float32, as GL does)."""
    ctx.misc[_KEY] = (float(_F32(float(factor))), float(_F32(float(units))))


def state_value(ctx, pname: int):
    """glGet* values of polygon offset state, or None."""
    if pname == C.GL_POLYGON_OFFSET_FACTOR:
        return [params(ctx)[0]], "float"
    if pname == C.GL_POLYGON_OFFSET_UNITS:
        return [params(ctx)[1]], "float"
    return None


def install(ns: dict) -> None:
    """Register glPolygonOffset in GL.py's namespace ``ns``."""
    ns["glPolygonOffset"] = ns["_command"]()(glPolygonOffset)


def apply_fill(batch) -> None:
    """Offset the filled triangles of ``batch`` (``batch.offset`` = factor, units, viewport,
    depth range), in place: each triangle gets its own three vertices, moved in depth by
    its offset (the triangles' colours and provoking vertices are unchanged)."""
    factor, units, viewport, depth_range = batch.offset
    batch.offset = None
    tris = batch.tris
    if tris.shape[0] == 0:
        return
    off = triangle_offsets(batch.clip, tris, viewport, depth_range, factor, units, setup=True)
    V, T = batch.clip.shape[0], tris.shape[0]
    flat = tris.reshape(-1)
    clip = np.concatenate([batch.clip, shift_z(batch.clip[flat], np.repeat(off, 3), depth_range)])
    sel = np.concatenate([np.arange(V), flat])
    w = np.zeros((sel.shape[0], 1))
    w[:, 0] = 1.0
    _clipplanes.remap(batch, sel[:, None], w, clip)
    batch.tris = V + np.arange(3 * T, dtype=np.int64).reshape(T, 3)
