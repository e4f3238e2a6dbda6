"""Points and lines (GL 2.1 §3.4-§3.5): assembly, glPointSize / glLineWidth, and the
colours of the quads the raster stage draws them with.

``geometry`` turns a GL_POINTS / GL_LINES / GL_LINE_STRIP / GL_LINE_LOOP batch into the
quads of :mod:`phong.pipeline.raster.lines` (two triangles each, llvmpipe's rules) and an
:class:`Expand` map: lighting runs on the batch's own vertices (per vertex, with their
normals, §2.14), then :func:`expand` gives each quad corner its colour — the segment's
two vertex colours mixed by the corner's weight, or under flat shading the provoking
vertex's (Table 2.2: the second vertex of each segment, vertex 0 for a loop's closing
one). Points and lines use front colours only (two-sided lighting is for polygons) and
are never culled.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from phong.gl import _constants as C
from phong.gl._errors import Fail
from phong.pipeline.raster import lines as raster_lines

MODES = (C.GL_POINTS, C.GL_LINES, C.GL_LINE_STRIP, C.GL_LINE_LOOP)
LINE_MODES = (C.GL_LINES, C.GL_LINE_STRIP, C.GL_LINE_LOOP)
# Mesa 22.3.6 llvmpipe (glGetFloatv, measured)
ALIASED_LINE_WIDTH_RANGE = (1.0, 255.0)
ALIASED_POINT_SIZE_RANGE = (1.0, 255.0)


@dataclass(frozen=True)
class Expand:
    """Per quad corner (4Q,): the segment's first and second vertex, the second's weight,
    and the provoking vertex; ``flat``: corners take the provoking vertex's colour."""

    a: np.ndarray
    b: np.ndarray
    weight: np.ndarray
    pv: np.ndarray
    flat: bool

    def apply(self, values: np.ndarray) -> np.ndarray:
        values = np.asarray(values)
        if values.ndim == 1 or values.shape[0] == 1:
            return np.broadcast_to(values.reshape(1, -1), (self.a.shape[0], values.shape[-1]))
        if self.flat:
            return values[self.pv]
        w = self.weight[:, None]
        return values[self.a] * (1.0 - w) + values[self.b] * w


def segments(mode: int, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Segments (L, 2) and provoking vertex (L,) of a line primitive of n vertices."""
    i64 = np.int64
    if mode == C.GL_LINES:
        a = np.arange(n // 2, dtype=i64) * 2
        return np.stack([a, a + 1], 1), a + 1
    i = np.arange(max(n - 1, 0), dtype=i64)
    seg = np.stack([i, i + 1], 1)
    if mode == C.GL_LINE_LOOP and n >= 2:
        seg = np.concatenate([seg, np.array([[n - 1, 0]], dtype=i64)])
    return seg, seg[:, 1].copy()


def line_width(ctx) -> float:
    return float(ctx.misc.get(C.GL_LINE_WIDTH, 1.0))


def point_size(ctx) -> float:
    return float(ctx.misc.get(C.GL_POINT_SIZE, 1.0))


def clip_planes(ctx) -> np.ndarray | None:
    """The enabled user clip planes in clip space (P, 4), or None (set by phong.gl._clipplane)."""
    fn = ctx.misc.get("clip_planes_fn")
    return fn(ctx) if fn is not None else None


def geometry(ctx, mode: int, clip: np.ndarray, flat: bool):
    """(quad clip coordinates, triangles, provoking corner per triangle, Expand) for a
    point or line batch of clip-space vertices, or None when nothing is left to draw."""
    n = clip.shape[0]
    finite = np.isfinite(clip).all(axis=1)
    vp, dr = ctx.viewport, ctx.depth_range
    if vp[2] == 0 or vp[3] == 0:
        return None
    planes = clip_planes(ctx)
    if mode == C.GL_POINTS:
        idx = np.flatnonzero(finite)
        q = raster_lines.points(clip, idx, vp, dr, point_size(ctx), planes)
        a = np.repeat(idx[q.prim], 4)
        b, pv = a, a
    else:
        seg, prov = segments(mode, n)
        ok = finite[seg].all(axis=1)
        seg, prov = seg[ok], prov[ok]
        q = raster_lines.lines(clip, seg, vp, dr, line_width(ctx), planes)
        a = np.repeat(seg[q.prim, 0], 4)
        b = np.repeat(seg[q.prim, 1], 4)
        pv = np.repeat(prov[q.prim], 4)
    if q.prim.shape[0] == 0:
        return None
    tri_prov = np.repeat(np.arange(q.prim.shape[0], dtype=np.int64) * 4, 2)
    return q.clip, q.tris, tri_prov, Expand(a, b, q.weight, pv, flat)


def expand(batch) -> None:
    """Per-vertex colours of a point / line batch -> per quad corner (after lighting)."""
    e = batch.expand
    batch.primary = e.apply(batch.primary)
    if batch.secondary is not None:
        batch.secondary = e.apply(batch.secondary)
    batch.back_primary = None     # front colours only (§2.14.1: two-sided is for polygons)
    batch.back_secondary = None
    batch.expand = None


# ---------------------------------------------------------------------------
# Entry points (wrapped by GL.py's _command through install()).


def glLineWidth(ctx, width):
    """§3.5: the width of aliased lines, rounded to a whole number of pixels (≥ 1) when
    drawn; GL_INVALID_VALUE unless width > 0."""
    w = float(width)
    if not w > 0:
        raise Fail(C.GL_INVALID_VALUE)
    ctx.misc[C.GL_LINE_WIDTH] = min(w, ALIASED_LINE_WIDTH_RANGE[1])


def glPointSize(ctx, size):
    """§3.4: the size of aliased points, rounded to a whole number of pixels (≥ 1) when
    drawn; GL_INVALID_VALUE unless size > 0."""
    s = float(size)
    if not s > 0:
        raise Fail(C.GL_INVALID_VALUE)
    ctx.misc[C.GL_POINT_SIZE] = min(s, ALIASED_POINT_SIZE_RANGE[1])


def state_value(ctx, pname: int):
    """glGet* values of point and line state, or None."""
    if pname == C.GL_LINE_WIDTH:
        return [line_width(ctx)], "float"
    if pname == C.GL_POINT_SIZE:
        return [point_size(ctx)], "float"
    if pname == C.GL_ALIASED_LINE_WIDTH_RANGE:
        return list(ALIASED_LINE_WIDTH_RANGE), "float"
    if pname == C.GL_ALIASED_POINT_SIZE_RANGE:
        return list(ALIASED_POINT_SIZE_RANGE), "float"
    return None


def install(ns: dict) -> None:
    """Register glLineWidth and glPointSize in GL.py's namespace ``ns``."""
    command = ns["_command"]
    for impl in (glLineWidth, glPointSize):
        ns[impl.__name__] = command()(impl)
