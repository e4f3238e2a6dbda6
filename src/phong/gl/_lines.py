"""Points and lines (GL 2.1 §3.4-§3.5): assembly, glPointSize / glLineWidth, and the
colours of the quads the raster stage draws them with.

``geometry`` turns a GL_POINTS / GL_LINES / GL_LINE_STRIP / GL_LINE_LOOP batch into the
quads of :mod:`phong.pipeline.raster.lines` (two triangles each, llvmpipe's rules) and an
:class:`Expand` map: lighting runs on the batch's own vertices (per vertex, with their
normals, §2.14), then :func:`expand` gives each quad corner its colour — the segment's
two vertex colours mixed by the corner's weight, or under flat shading the provoking
vertex's (Table 2.2: the second vertex of each segment, vertex 0 for a loop's closing
one). Smooth-shaded aliased lines then take llvmpipe's own line planes at the pixels they
win (:func:`apply_line_colors`, docs/GL-SEMANTICS.md §20.1). Points and lines use front
colours only (two-sided lighting is for polygons) and are never culled.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from phong.gl import _clipplanes, _offset, _points
from phong.gl import _constants as C
from phong.gl._errors import Fail, enum_arg
from phong.pipeline.raster import lines as raster_lines

MODES = (C.GL_POINTS, C.GL_LINES, C.GL_LINE_STRIP, C.GL_LINE_LOOP)
LINE_MODES = (C.GL_LINES, C.GL_LINE_STRIP, C.GL_LINE_LOOP)
# Mesa 22.3.6 llvmpipe (glGetFloatv, measured): the aliased ranges and what is drawn
LINE_WIDTH_RANGE = (1.0, 255.0)
POINT_SIZE_RANGE = (1.0, 255.0)
# pixels beyond the viewport the quads may reach (half the widest line or point, plus
# the half pixel of an end's diamond-exit move): they are never clipped by the rasterizer
GUARD_BAND = 132


@dataclass(frozen=True)
class Expand:
    """Per quad corner (4Q,): its colour is Σ_k w[:, k] · colour[src[:, k]] of the batch's
    vertices (a segment's two ends, each possibly a clipper's mix of a triangle's
    vertices); pv the provoking vertex; ``flat``: corners take the provoking vertex's
    colour; ``back``: the edges and vertices of back-facing polygons drawn as lines or
    points take the back colours (two-sided lighting)."""

    src: np.ndarray
    w: np.ndarray
    pv: np.ndarray
    flat: bool
    back: np.ndarray | None = None   # (4Q,) the corner takes back colours (polygon modes)
    aa: np.ndarray | None = None     # (4Q, 4) smooth lines' coverage inputs (raster.lines)
    zframe: np.ndarray | None = None  # (4Q, 3) llvmpipe's depth planes (raster.lines.depth_frame)
    cframe: np.ndarray | None = None  # (4Q, 11) aliased lines' colour planes (raster.lines.CFRAME)
    ends: tuple | None = None         # (src (4Q, 2, k), w): the vertices of each corner's line's ends
    _single: bool | None = None

    def apply(self, values: np.ndarray) -> np.ndarray:
        values = np.asarray(values)
        if values.ndim == 1 or values.shape[0] == 1:
            return np.broadcast_to(values.reshape(1, -1), (self.pv.shape[0], values.shape[-1]))
        if self.flat:
            return values[self.pv]
        if self.single:   # every corner one vertex's (points, unclipped lines' ends)
            return values[self.src[:, 0]]
        return (values[self.src] * self.w[..., None]).sum(axis=1)

    @property
    def single(self) -> bool:
        """Each corner takes one vertex's values whole (weights 1, 0, ...)."""
        if self._single is None:
            w = self.w
            one = (w[:, 0] == 1.0).all() and (w.shape[1] == 1 or not w[:, 1:].any())
            object.__setattr__(self, "_single", bool(one))
        return self._single

    def finish(self, batch) -> None:
        """Per-vertex colours of a point / line batch -> per quad corner (after lighting).

        Points and lines take front colours (two-sided lighting is for polygons, §2.14.1);
        the outlines of back-facing polygons (glPolygonMode) take the back ones."""
        e = self
        back = e.back if e.back is not None and batch.back_primary is not None else None

        def pick(front, back_values):
            out = e.apply(front)
            if back is not None:
                alt = e.apply(back_values if back_values is not None else front)
                out = np.where(back[:, None], alt, out)
            return out

        if e.cframe is not None and not e.flat:   # the lines' end colours (line_colors)
            src, w = e.ends

            def at_ends(front, back_values):
                v = np.asarray(front, np.float64)
                if v.shape[0] == 1 or v.ndim == 1:
                    v = np.broadcast_to(v.reshape(1, -1), (max(int(src.max(initial=0)) + 1, 1),
                                                           v.shape[-1]))
                out = (v[src] * w[..., None]).sum(axis=2)
                if back is not None:
                    bv = back_values if back_values is not None else front
                    bv = np.asarray(bv, np.float64)
                    if bv.shape[0] == 1 or bv.ndim == 1:
                        bv = np.broadcast_to(bv.reshape(1, -1), v.shape)
                    out = np.where(back[:, None, None], (bv[src] * w[..., None]).sum(axis=2), out)
                return out.astype(np.float32)

            ends = [at_ends(batch.primary, batch.back_primary)]
            if batch.secondary is not None:
                ends.append(at_ends(batch.secondary, batch.back_secondary))
            batch.line_ends = np.concatenate(ends, axis=2)   # (4Q, 2, 4 or 8)
        primary = pick(batch.primary, batch.back_primary)
        if batch.secondary is not None:
            batch.secondary = pick(batch.secondary, batch.back_secondary)
        batch.primary = primary
        batch.back_primary = None
        batch.back_secondary = None
        batch.expand = None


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
    """The line width as glLineWidth set it (unclamped, as glGet returns it)."""
    return float(ctx.misc.get(C.GL_LINE_WIDTH, 1.0))


def point_size(ctx) -> float:
    """The point size as glPointSize set it (unclamped, as glGet returns it)."""
    return float(ctx.misc.get(C.GL_POINT_SIZE, 1.0))


def _drawn(value: float, lo: float, hi: float) -> float:
    """The width or size the rasterizer gets: clamped to the implementation's range (Mesa's
    st_atom_rasterizer; a NaN is drawn as the smallest)."""
    return lo if not value >= lo else min(value, hi)


def clip_planes(ctx) -> np.ndarray | None:
    """The enabled user clip planes in clip space (P, 4) float32, or None (§2.12)."""
    return _clipplanes.clip_space(ctx)


@dataclass
class _Part:
    """Quads of one kind of primitive and, per primitive, the vertices its colours come from."""

    q: raster_lines.Quads
    a: np.ndarray      # (Q, k) first end: the k ≤ 3 vertices it mixes ...
    aw: np.ndarray     # (Q, k) ... with these weights
    b: np.ndarray      # (Q, k) second end (= a for points)
    bw: np.ndarray     # (Q, k)
    pv: np.ndarray     # (Q,) provoking vertex
    back: np.ndarray | None = None   # (Q,) bool: back colours
    key: np.ndarray | None = None    # (Q,) order among the parts' primitives (submission)
    csrc: np.ndarray | None = None   # (corners, j) per-corner sources (filled triangles) ...
    cw: np.ndarray | None = None     # ... and weights, instead of a / b


def stipple(ctx) -> tuple[int, int]:
    """(factor, pattern) of glLineStipple."""
    return ctx.misc.get("line_stipple", (1, 0xFFFF))


def _plain(idx: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Vertices idx (Q,) as (Q, 1) mixes: the vertex itself with weight 1."""
    return idx[:, None], np.ones((idx.shape[0], 1))


def _line_part(ctx, clip, seg, prov, back=None, zoff=None, group=None, mix=None,
               key=None) -> _Part:
    """Segments seg (L, 2) of clip-space vertices as llvmpipe's lines of the current width
    (zoff (L,): a polygon offset added to both ends' window z, clamped to [0, 1]; group
    (L,): the stipple counter restarts with each group, default one per segment)."""
    finite = np.isfinite(clip).all(axis=1)
    ok = finite[seg].all(axis=1)
    st = None
    if ctx.caps[C.GL_LINE_STIPPLE]:
        g = np.arange(seg.shape[0]) if group is None else group
        st = (*stipple(ctx), g[ok])
    seg, prov = seg[ok], prov[ok]
    back = back[ok] if back is not None else None
    planes = clip_planes(ctx) if mix is None else None   # mixes come clipped by them
    q = raster_lines.lines(clip, seg, ctx.viewport, ctx.depth_range,
                           _drawn(line_width(ctx), *LINE_WIDTH_RANGE), planes, st,
                           smooth=bool(ctx.caps[C.GL_LINE_SMOOTH]), clipped=mix is not None,
                           zoff=None if zoff is None else zoff[ok])
    if mix is None:
        (a, aw), (b, bw) = _plain(seg[q.prim, 0]), _plain(seg[q.prim, 1])
    else:
        src, w = mix[0][ok][q.prim], mix[1][ok][q.prim]
        a, aw, b, bw = src[:, 0], w[:, 0], src[:, 1], w[:, 1]
    return _Part(q, a, aw, b, bw, prov[q.prim], back[q.prim] if back is not None else None,
                 key[ok][q.prim] if key is not None else None)


def _point_part(ctx, clip, idx, pv=None, back=None, zoff=None, mix=None, key=None,
                sizes=None) -> _Part:
    """Points at the clip-space vertices idx (P,) as llvmpipe's points of the current size
    or of their vertex's derived size ``sizes`` (N,) (zoff (P,): a polygon offset added to
    the window z, clamped to [0, 1])."""
    finite = np.isfinite(clip[idx]).all(axis=1)
    idx = idx[finite]
    if sizes is None:
        size = _drawn(_points.drawn_size(ctx, point_size(ctx)), *POINT_SIZE_RANGE)
    else:   # _drawn per point (a NaN is drawn as the smallest)
        lo, hi = (np.float32(v) for v in POINT_SIZE_RANGE)
        s = sizes[idx]
        size = np.where(s >= lo, np.minimum(s, hi), lo).astype(np.float32)
    pv = idx if pv is None else pv[finite]
    back = back[finite] if back is not None else None
    planes = clip_planes(ctx) if mix is None else None
    q = raster_lines.points(clip, idx, ctx.viewport, ctx.depth_range, size, planes,
                            smooth=bool(ctx.caps[C.GL_POINT_SMOOTH]), clipped=mix is not None,
                            zoff=None if zoff is None else zoff[finite],
                            per_vertex=sizes is not None)
    if mix is None:
        a, aw = _plain(idx[q.prim])
    else:
        a, aw = mix[0][finite][q.prim], mix[1][finite][q.prim]
    return _Part(q, a, aw, a, aw, pv[q.prim], back[q.prim] if back is not None else None,
                 key[finite][q.prim] if key is not None else None)


def _ranges(start: np.ndarray, count: np.ndarray) -> np.ndarray:
    """The indices start[i] .. start[i] + count[i] - 1 of every i, in order."""
    total = int(count.sum())
    first = np.repeat(start - (np.cumsum(count) - count), count)
    return first + np.arange(total)


def _assemble(parts: list[_Part], flat: bool):
    """(clip coordinates, triangles, provoking corner per triangle, Expand) of the parts'
    primitives (quads: 4 corners, 2 triangles; a filled triangle: 3 corners, 1), in the
    order of their ``key`` where the parts have one (else part by part), or None when
    nothing is left to draw."""
    parts = [p for p in parts if p.q.prim.shape[0]]
    if not parts:
        return None
    Qs = [p.q.prim.shape[0] for p in parts]
    cpp = [p.q.clip.shape[0] // q for p, q in zip(parts, Qs, strict=True)]
    tpp = [p.q.tris.shape[0] // q for p, q in zip(parts, Qs, strict=True)]
    clip = np.concatenate([p.q.clip for p in parts])
    C0 = np.cumsum([0] + [p.q.clip.shape[0] for p in parts])
    tris = np.concatenate([p.q.tris + o for p, o in zip(parts, C0[:-1], strict=True)])

    def per_corner(vals):
        return np.concatenate([np.repeat(v, c, axis=0) for v, c in zip(vals, cpp, strict=True)])

    back = None
    if any(p.back is not None for p in parts):
        back = per_corner([p.back if p.back is not None else np.zeros(q, bool)
                           for p, q in zip(parts, Qs, strict=True)])
    srcs, ws = [], []
    for p, c in zip(parts, cpp, strict=True):
        if p.csrc is not None:
            srcs.append(p.csrc)
            ws.append(p.cw)
            continue
        wt = p.q.weight[:, None]
        srcs.append(np.concatenate([np.repeat(p.a, c, 0), np.repeat(p.b, c, 0)], 1))
        ws.append(np.concatenate([np.repeat(p.aw, c, 0) * (1.0 - wt),
                                  np.repeat(p.bw, c, 0) * wt], 1))
    k = max(v.shape[1] for v in srcs)   # padded to k columns (weight 0)
    src = np.concatenate([np.pad(v, ((0, 0), (0, k - v.shape[1]))) for v in srcs])
    w = np.concatenate([np.pad(v, ((0, 0), (0, k - v.shape[1]))) for v in ws])
    pv = per_corner([p.pv for p in parts])
    aa = None
    if any(p.q.aa is not None for p in parts):
        full = np.array([0, _NO_AA, 0, _NO_AA], np.float32)
        aa = np.concatenate([p.q.aa if p.q.aa is not None
                             else np.tile(full, (p.q.clip.shape[0], 1)) for p in parts])
    cframe = ends = None
    if any(p.q.cframe is not None for p in parts):
        cframe = np.concatenate([p.q.cframe if p.q.cframe is not None
                                 else np.full((p.q.clip.shape[0], 11), np.nan, np.float32)
                                 for p in parts])
        ke = max(p.a.shape[1] for p in parts if p.q.cframe is not None)
        es, ew = [], []
        for p, c in zip(parts, cpp, strict=True):
            n = p.q.clip.shape[0]
            if p.q.cframe is None:
                es.append(np.zeros((n, 2, ke), np.int64))
                ew.append(np.zeros((n, 2, ke)))
                continue
            pad = ((0, 0), (0, ke - p.a.shape[1]))
            es.append(np.stack([np.repeat(np.pad(p.a, pad), c, 0),
                                np.repeat(np.pad(p.b, pad), c, 0)], 1))
            ew.append(np.stack([np.repeat(np.pad(p.aw, pad), c, 0),
                                np.repeat(np.pad(p.bw, pad), c, 0)], 1))
        ends = (np.concatenate(es), np.concatenate(ew))
    zframe = None
    if any(p.q.zframe is not None for p in parts):
        zframe = np.concatenate([p.q.zframe if p.q.zframe is not None
                                 else np.full((p.q.clip.shape[0], 3), np.nan) for p in parts])
    # the first corner of each triangle's primitive provokes it
    prim_corner = np.concatenate([o + c * np.arange(q) for o, c, q in
                                  zip(C0[:-1], cpp, Qs, strict=True)])
    tri_prov = np.repeat(prim_corner, np.repeat(tpp, Qs))
    if any(p.key is not None for p in parts):   # primitives in submission order
        key = np.concatenate([p.key for p in parts])
        order = np.argsort(key, kind="stable")
        nc = np.repeat(cpp, Qs)
        nt = np.repeat(tpp, Qs)
        corner_old = _ranges(prim_corner[order], nc[order])
        tri_start = np.cumsum(nt) - nt
        tri_old = _ranges(tri_start[order], nt[order])
        new_pos = np.empty_like(corner_old)
        new_pos[corner_old] = np.arange(corner_old.shape[0])
        clip = clip[corner_old]
        src, w, pv = src[corner_old], w[corner_old], pv[corner_old]
        back = back[corner_old] if back is not None else None
        aa = aa[corner_old] if aa is not None else None
        zframe = zframe[corner_old] if zframe is not None else None
        if cframe is not None:
            cframe = cframe[corner_old]
            ends = (ends[0][corner_old], ends[1][corner_old])
        tris = new_pos[tris[tri_old]]
        tri_prov = new_pos[tri_prov[tri_old]]
    return clip, tris, tri_prov, Expand(src, w, pv, flat, back, aa, zframe, cframe, ends)


_NO_AA = 1e30   # (s, w, t, l) of corners that are not smooth lines: coverage 1


def depth_frame(batches) -> np.ndarray | None:
    """The quads' depth frames (raster.lines.depth_frame) per vertex of a pass's batches
    (before their colours are expanded), NaN where a vertex has none; None if no batch
    has one."""
    if not any(getattr(b.expand, "zframe", None) is not None for b in batches):
        return None
    return np.concatenate([b.expand.zframe if getattr(b.expand, "zframe", None) is not None
                           else np.full((b.clip.shape[0], 3), np.nan) for b in batches])


def color_frames(batches) -> np.ndarray | None:
    """The aliased lines' colour-plane inputs (raster.lines.CFRAME) per vertex of a pass's
    batches (before their colours are expanded), NaN where a vertex has none; None if no
    batch has smooth-shaded aliased lines."""
    def cf(b):
        e = b.expand
        return getattr(e, "cframe", None) if not getattr(e, "flat", True) else None
    if not any(cf(b) is not None for b in batches):
        return None
    return np.concatenate([cf(b) if cf(b) is not None
                           else np.full((b.clip.shape[0], 11), np.nan, np.float32)
                           for b in batches])


def apply_line_colors(color: np.ndarray, width: int, frags, tris: np.ndarray,
                      cframe: np.ndarray, batches) -> None:
    """Overwrite the colours of the pixels aliased smooth-shaded lines won with llvmpipe's
    line planes (raster.lines.line_colors; their quads' triangles only carry the depth and
    coverage): the end colours Expand.finish stored, the secondary colour added, clamped."""
    corner = tris[frags.tri, 0]
    cf = cframe[corner]
    sel = np.flatnonzero(~np.isnan(cf[:, 0]))
    if sel.shape[0] == 0:
        return
    K = max(b.line_ends.shape[2] for b in batches if getattr(b, "line_ends", None) is not None)
    ends = np.concatenate([
        b.line_ends if getattr(b, "line_ends", None) is not None and b.line_ends.shape[2] == K
        else np.pad(b.line_ends, ((0, 0), (0, 0), (0, K - b.line_ends.shape[2])))
        if getattr(b, "line_ends", None) is not None
        else np.zeros((b.clip.shape[0], 2, K), np.float32) for b in batches])
    const = np.concatenate([np.full(b.clip.shape[0], bool(getattr(b, "line_const", False)))
                            for b in batches])
    cf, c = cf[sel], corner[sel]
    e1, e2 = raster_lines.line_end_colors(ends[c, 0], ends[c, 1], cf)
    pix = frags.pixel[sel]
    v = raster_lines.line_colors(cf, e1, e2, pix % width, pix // width)
    v = np.where(const[c][:, None], ends[c, 0], v)
    if K == 8:
        v = (v[:, :4] + v[:, 4:]).astype(np.float32)
    color[pix] = np.clip(v, 0.0, 1.0)


def line_planes(cframe: np.ndarray | None, batches) -> np.ndarray | None:
    """The ordered path's line planes per vertex (V, 3K + 3) float32 (K = 4 colour
    channels, or 8 with the secondary colour): the (a0, dadx, dady) of each end
    colour · (1/w) plane (a0 of the K channels, then their dadx, their dady) and of the
    1/w plane (the last three), as :func:`apply_line_colors` evaluates them at a pixel
    (raster.lines.line_colors, docs/GL-SEMANTICS.md §20.3); NaN rows for vertices that are
    not a smooth-shaded aliased line's. A current colour alone (line_const) is the plane
    of that colour with a 1/w plane of 1 (the fragments get it exactly). None if no
    vertex has one."""
    if cframe is None:
        return None
    sel = np.flatnonzero(~np.isnan(cframe[:, 0]))
    if sel.shape[0] == 0:
        return None
    K = max(b.line_ends.shape[2] for b in batches if getattr(b, "line_ends", None) is not None)
    ends = np.concatenate([
        b.line_ends if getattr(b, "line_ends", None) is not None and b.line_ends.shape[2] == K
        else np.pad(b.line_ends, ((0, 0), (0, 0), (0, K - b.line_ends.shape[2])))
        if getattr(b, "line_ends", None) is not None
        else np.zeros((b.clip.shape[0], 2, K), np.float32) for b in batches])
    const = np.concatenate([np.full(b.clip.shape[0], bool(getattr(b, "line_const", False)))
                            for b in batches])[sel]
    cf = cframe[sel]
    e1, e2 = raster_lines.line_end_colors(ends[sel, 0], ends[sel, 1], cf)
    x1, y1, ddx, ddy, ooa, q1, q2 = (cf[:, k, None].astype(np.float32) for k in range(7))
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        pc = raster_lines.plane_coefficients(e1 * q1, e2 * q2, ddx, ddy, ooa, x1, y1)
        pq = raster_lines.plane_coefficients(q1, q2, ddx, ddy, ooa, x1, y1)
    out = np.full((cframe.shape[0], 3 * K + 3), np.nan, np.float32)
    rows = np.concatenate([pc[0], pc[1], pc[2], pq[0], pq[1], pq[2]], axis=1)
    c = ends[sel, 0]
    z, one = np.zeros_like(c), np.ones((c.shape[0], 1), np.float32)
    rows = np.where(const[:, None], np.concatenate(
        [c, z, z, one, 0 * one, 0 * one], axis=1), rows)
    out[sel] = rows
    return out


def coverage_inputs(batches) -> np.ndarray | None:
    """The smooth lines' (s, w, t, l) per vertex of a pass's batches (before their colours
    are expanded), or None when no batch has smooth lines."""
    if not any(b.expand is not None and getattr(b.expand, "aa", None) is not None
               for b in batches):
        return None
    full = np.array([0, _NO_AA, 0, _NO_AA], np.float32)
    return np.concatenate([b.expand.aa if getattr(b.expand, "aa", None) is not None
                           else np.tile(full, (b.clip.shape[0], 1)) for b in batches])


def apply_coverage(color: np.ndarray, frags, tris: np.ndarray, aa: np.ndarray) -> None:
    """GL_LINE_SMOOTH: multiply the alpha of the pixels a pass wrote by the coverage of the
    fragment that won them (its (s, w, t, l) interpolated like its colours)."""
    if frags.pixel.size == 0:
        return
    v = tris[frags.tri]                                     # (P, 3)
    at = (aa[v].astype(np.float64) * frags.bary[..., None]).sum(1)
    cov = raster_lines.smooth_line_coverage(at)
    color[frags.pixel, 3] = color[frags.pixel, 3] * cov


def geometry(ctx, mode: int, clip: np.ndarray, flat: bool, sizes: np.ndarray | None = None):
    """(quad clip coordinates, triangles, provoking corner per triangle, Expand) for a
    point or line batch of clip-space vertices, or None when nothing is left to draw
    (``sizes`` (N,): the points' derived sizes when attenuated, phong.gl._points)."""
    vp = ctx.viewport
    if vp[2] == 0 or vp[3] == 0:
        return None
    if mode == C.GL_POINTS:
        part = _point_part(ctx, clip, np.arange(clip.shape[0], dtype=np.int64), sizes=sizes)
    else:
        seg, prov = segments(mode, clip.shape[0])
        group = None if mode == C.GL_LINES else np.zeros(seg.shape[0], np.int64)
        part = _line_part(ctx, clip, seg, prov, group=group)
    return _assemble([part], flat)


# ---------------------------------------------------------------------------
# Polygon modes (§3.6.4): GL_LINE and GL_POINT, as Mesa's draw module does them.

POLYGON_MODES = (C.GL_TRIANGLES, C.GL_TRIANGLE_STRIP, C.GL_TRIANGLE_FAN, C.GL_QUADS,
                 C.GL_QUAD_STRIP, C.GL_POLYGON)
_FILL_MODES = (C.GL_POINT, C.GL_LINE, C.GL_FILL)
_E0, _E1, _E2 = 1, 2, 4   # edge v0→v1, v1→v2, v2→v0 of a decomposed triangle


def polygon_mode(ctx) -> tuple[int, int]:
    """(front, back) polygon modes."""
    return ctx.misc.get(C.GL_POLYGON_MODE, (C.GL_FILL, C.GL_FILL))


def drawn_modes(ctx) -> tuple[int, int]:
    """The (front, back) modes polygons are drawn with: Mesa gives a culled side the other
    side's mode (st_atom_rasterizer.c; measured: with GL_BACK culled, front GL_FILL and
    back GL_LINE draw as GL_FILL, quads split as plain filled ones)."""
    front, back = polygon_mode(ctx)
    if ctx.caps[C.GL_CULL_FACE]:
        if ctx.cull_face_mode in (C.GL_FRONT, C.GL_FRONT_AND_BACK):
            front = back
        if ctx.cull_face_mode in (C.GL_BACK, C.GL_FRONT_AND_BACK):
            back = front
    return front, back


def unfilled(ctx) -> bool:
    return drawn_modes(ctx) != (C.GL_FILL, C.GL_FILL)


def pipeline_triangles(mode: int, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Triangles (T, 3) and their boundary-edge bits (T,) as Mesa's draw module decomposes a
    primitive of n vertices for its pipeline (draw_decompose_tmp.h, last vertex provoking:
    the provoking vertex is each triangle's third). Bits: _E0 edge v0→v1, _E1 v1→v2, _E2
    v2→v0 — the edges of the GL primitive, not the diagonals the split adds."""
    i64 = np.int64
    if mode == C.GL_TRIANGLES:
        t = np.arange(n // 3, dtype=i64) * 3
        return np.stack([t, t + 1, t + 2], 1), np.full(t.shape[0], 7, np.uint8)
    if mode == C.GL_TRIANGLE_STRIP:
        i = np.arange(max(n - 2, 0), dtype=i64)
        odd = (i & 1).astype(bool)
        tris = np.stack([np.where(odd, i + 1, i), np.where(odd, i, i + 1), i + 2], axis=1)
        return tris, np.full(i.shape[0], 7, np.uint8)
    if mode == C.GL_TRIANGLE_FAN:
        i = np.arange(max(n - 2, 0), dtype=i64)
        return np.stack([np.zeros_like(i), i + 1, i + 2], 1), np.full(i.shape[0], 7, np.uint8)
    if mode == C.GL_POLYGON:
        i = np.arange(max(n - 2, 0), dtype=i64)
        flags = np.full(i.shape[0], _E0, np.uint8)
        if i.shape[0]:
            flags[0] |= _E2
            flags[-1] |= _E1
        return np.stack([i + 1, i + 2, np.zeros_like(i)], 1), flags
    if mode == C.GL_QUADS:
        q = np.arange(n // 4, dtype=i64) * 4
        tris = np.stack([np.stack([q, q + 1, q + 3], 1), np.stack([q + 1, q + 2, q + 3], 1)],
                        1).reshape(-1, 3)
        return tris, np.tile(np.array([_E0 | _E2, _E0 | _E1], np.uint8), q.shape[0])
    if mode == C.GL_QUAD_STRIP:
        q = np.arange(max((n - 2) // 2, 0), dtype=i64) * 2
        tris = np.stack([np.stack([q + 2, q, q + 3], 1), np.stack([q, q + 1, q + 3], 1)],
                        1).reshape(-1, 3)
        return tris, np.tile(np.array([_E0 | _E2, _E0 | _E1], np.uint8), q.shape[0])
    return np.zeros((0, 3), i64), np.zeros(0, np.uint8)


def _facing(ctx, clip: np.ndarray, tris: np.ndarray, zero_area: bool = False):
    """(front (T,), drawn (T,)): the facing of each triangle from its window-space
    determinant (Mesa's cull stage: e = v0 − v2, f = v1 − v2 in float32, det = e×f), and
    whether it survives: det ≠ 0, not culled, finite. A triangle with a vertex behind the
    eye takes the orientation of its visible part (the sign of det(x, y, w)).
    ``zero_area`` (polygon modes GL_LINE / GL_POINT; also returns the det = 0 mask):
    det = 0 survives unless back faces
    are culled (draw_pipe_cull.c) and takes the front colours (draw_pipe_twoside.c:
    back only for det·sign < 0) — docs/GL-SEMANTICS.md §19.5."""
    c = clip[tris]                                  # (T, 3, 4)
    finite = np.isfinite(c).all(axis=(1, 2))
    c = np.where(np.isfinite(c), c, 0.0)
    xw, yw, _, _ = raster_lines.window_positions(
        np.where(c[..., 3:4] > 0, c, 1.0).reshape(-1, 4), ctx.viewport, ctx.depth_range)
    xw, yw = xw.reshape(-1, 3), yw.reshape(-1, 3)
    ex, ey = xw[:, 0] - xw[:, 2], yw[:, 0] - yw[:, 2]
    fx, fy = xw[:, 1] - xw[:, 2], yw[:, 1] - yw[:, 2]
    det = (ex * fy - ey * fx).astype(np.float64)
    behind = (c[..., 3] <= 0).any(axis=1)
    det = np.where(behind, np.linalg.det(c[..., [0, 1, 3]]), det)
    front = det > 0 if ctx.front_face == C.GL_CCW else det < 0
    drawn = finite & (det != 0)
    cull_front = cull_back = False
    if ctx.caps[C.GL_CULL_FACE]:
        m = ctx.cull_face_mode
        cull_front = m in (C.GL_FRONT, C.GL_FRONT_AND_BACK)
        cull_back = m in (C.GL_BACK, C.GL_FRONT_AND_BACK)
        drawn &= ~np.where(front, cull_front, cull_back)
    if zero_area:
        zero = finite & (det == 0)
        front = front | zero
        return front, drawn | (zero & (not cull_back)), zero
    return front, drawn


# the view volume's planes in clip space, in the draw clipper's order
VIEW_PLANES = np.array([[-1, 0, 0, 1], [1, 0, 0, 1], [0, -1, 0, 1], [0, 1, 0, 1],
                        [0, 0, 1, 1], [0, 0, -1, 1]], np.float32)


def _clip_polygons(clip: np.ndarray, t: np.ndarray, bits: np.ndarray, edges: np.ndarray,
                   planes: np.ndarray, user: np.ndarray, attrs: np.ndarray | None = None):
    """Triangles t (K, 3) cut by ``planes`` (the view volume's, then the user planes:
    ``user`` (P,) bool) as Mesa's draw clipper cuts them, keeping its edge flags: a vertex
    made going out of a user plane starts an edge along it (drawn, and flagged as a
    vertex), going out of a view plane an edge that is not drawn (not flagged); one made
    coming back in continues the cut edge (its flags, and its start vertex's flag); each
    new vertex is interpolated from the edge's end nearer the plane. Returns the polygons'
    clip coordinates (K, M, 4), their mixes of t's vertices (src (K, M, 3), w), vertex
    flags (K, M), edge flags (K, M: the edge from vertex k to k + 1) and counts. With
    ``attrs`` (N, A) per-vertex attributes, also their polygons' values (K, M, A) and which
    vertices the clipper made (K, M): each new one draw_pipe_clip's interp_attr in float32,
    out + t·(in − out) from the current (already cut) pair, plane by plane (§28.1)."""
    K, P = t.shape[0], planes.shape[0]
    M = 3 + P
    rows = np.arange(K)
    pc = np.zeros((K, M, 4), np.float32)
    pw = np.zeros((K, M, 3))
    vf = np.zeros((K, M), bool)
    ef = np.zeros((K, M), bool)
    pc[:, :3] = clip[t].astype(np.float32)
    pw[:, :3] = np.eye(3)
    vf[:, :3] = edges[t]
    ef[:, :3] = (bits[:, None] & np.array([_E0, _E1, _E2], np.uint8)) != 0
    cnt = np.full(K, 3, np.int64)
    pa = None if attrs is None else np.zeros((K, M, attrs.shape[1]), np.float32)
    made = np.zeros((K, M), bool)
    if pa is not None:
        pa[:, :3] = attrs[t].astype(np.float32)
    for p in range(P):
        with np.errstate(invalid="ignore", over="ignore"):
            dd = _clipplanes.plane_distances(pc, planes[p:p + 1])[..., 0]
        oc, ow = np.zeros_like(pc), np.zeros_like(pw)
        ov, oe = np.zeros_like(vf), np.zeros_like(ef)
        oa = None if pa is None else np.zeros_like(pa)
        om = np.zeros_like(made)
        ocnt = np.zeros(K, np.int64)

        def put(r, c_, w_, v_, e_, a_, m_, oc=oc, ow=ow, ov=ov, oe=oe, oa=oa, om=om,
                ocnt=ocnt):
            oc[r, ocnt[r]], ow[r, ocnt[r]], ov[r, ocnt[r]], oe[r, ocnt[r]] = c_, w_, v_, e_
            om[r, ocnt[r]] = m_
            if oa is not None:
                oa[r, ocnt[r]] = a_
            ocnt[r] += 1

        for i in range(M - 1):
            valid = i < cnt
            j = np.where(i + 1 < cnt, i + 1, 0)
            d0, d1 = dd[:, i], dd[rows, j]
            r = np.flatnonzero(valid & (d0 >= 0))
            put(r, pc[r, i], pw[r, i], vf[r, i], ef[r, i],
                None if pa is None else pa[r, i], made[r, i])
            r = np.flatnonzero(valid & ((d0 >= 0) != (d1 >= 0)))
            if r.shape[0]:
                out = d1[r] < 0                      # going out of the plane
                a0, a1 = np.abs(d0[r]), np.abs(d1[r])
                from1 = np.where(out, a1 < a0, ~(a0 < a1))
                da = np.where(from1, d1[r], d0[r])
                db = np.where(from1, d0[r], d1[r])
                tt = (da / (da - db)).astype(np.float32)
                c0, c1 = pc[r, i], pc[r, j[r]]
                w0, w1 = pw[r, i], pw[r, j[r]]
                ca = np.where(from1[:, None], c1, c0)
                cb = np.where(from1[:, None], c0, c1)
                wa = np.where(from1[:, None], w1, w0)
                wb = np.where(from1[:, None], w0, w1)
                na = None
                if pa is not None:
                    aa = np.where(from1[:, None], pa[r, j[r]], pa[r, i])
                    ab = np.where(from1[:, None], pa[r, i], pa[r, j[r]])
                    na = aa + tt[:, None] * (ab - aa)
                put(r, ca + tt[:, None] * (cb - ca), wa + tt.astype(np.float64)[:, None] * (wb - wa),
                    np.where(out, bool(user[p]), vf[r, i]),
                    np.where(out & bool(user[p]), True, ef[r, i]), na, True)
        pc, pw, vf, ef, cnt, pa, made = oc, ow, ov, oe, ocnt, oa, om
    if attrs is None:
        return pc, pw, vf, ef, cnt
    return pc, pw, vf, ef, cnt, pa, made


def _clipped_outline(ctx, clip, t, bits, edges, planes, back, offs, groups, pmode, cut,
                     ids, sizes=None):
    """The lines (GL_LINE) or points (GL_POINT) of triangles t under user planes, drawn
    from their clipped polygons: edge k → k + 1, or vertex k, where both its vertex and
    edge flags are set, in the draw module's order — for a triangle the clipper cut
    (``cut``) its emit_poly fan's (edges 0→1, 1→2, …; vertices 1, 0, 2, 3, … or 1, 2, 0),
    for one it passed whole the unfilled stage's (edges 2→0, 0→1, 1→2; vertices 0, 1, 2)."""
    pc, pw, vf, ef, cnt = _clip_polygons(clip, t, bits, edges, *planes)
    K, M = vf.shape
    on = ef & vf & (np.arange(M)[None, :] < cnt[:, None]) & (cnt[:, None] >= 3)
    pos = pc.reshape(-1, 4).astype(np.float64)
    src = np.repeat(t[:, None, :], M, 1)                       # (K, M, 3)
    rank = np.broadcast_to(np.arange(M, dtype=np.int64), (K, M)).copy()
    whole = ~cut
    if pmode == C.GL_LINE:
        rank[whole, :3] = [1, 2, 0]                            # 2→0 first
    else:
        three = cut & (cnt == 3)
        rank[three, :3] = [2, 0, 1]                            # vertices 1, 2, 0
        more = cut & (cnt > 3)
        rank[more, :2] = [1, 0]                                # vertices 1, 0, 2, 3, …
    k, m = np.nonzero(on)
    order = np.lexsort((rank[k, m], k))
    k, m = k[order], m[order]
    key = ids[k] * _KEY_STRIDE + rank[k, m]
    prov = t[k, 2]
    zoff = offs[k] if offs is not None else None
    if pmode == C.GL_POINT:
        psize = None
        if sizes is not None:   # the clipper interpolates the size output like the rest
            psize = np.zeros(K * M, np.float32)
            psize[k * M + m] = (pw[k, m] * sizes[src[k, m]].astype(np.float64)).sum(1)
        return _point_part(ctx, pos, k * M + m, prov, back[k], zoff,
                           mix=(src[k, m], pw[k, m]), key=key, sizes=psize)
    m2 = np.where(m + 1 < cnt[k], m + 1, 0)
    seg = np.stack([k * M + m, k * M + m2], 1)
    mix = (np.stack([src[k, m], src[k, m2]], 1), np.stack([pw[k, m], pw[k, m2]], 1))
    return _line_part(ctx, pos, seg, prov, back[k], zoff, groups[k], mix=mix, key=key)


_KEY_STRIDE = 64   # primitive order key: triangle · 64 + its edge / vertex rank


def _inside_xy(clip: np.ndarray) -> np.ndarray:
    """(N,) the vertex is inside the view volume's x and y planes (the rasterizer's float32
    test): a triangle of such vertices is not clipped at the viewport."""
    c = clip.astype(np.float32)
    w = c[:, 3]
    with np.errstate(invalid="ignore"):
        return (w - c[:, 0] >= 0) & (c[:, 0] + w >= 0) & (w - c[:, 1] >= 0) & (c[:, 1] + w >= 0)


def _fill_part(ctx, clip, t, back, key) -> _Part:
    """Filled triangles t (F, 3) as primitives of an outline pass: their own three
    corners, each its vertex's colours (moved in depth by the fill's polygon offset)."""
    F = t.shape[0]
    corners = clip[t.reshape(-1)]
    fu = _offset.active(ctx, C.GL_FILL)
    if fu is not None:
        off = _offset.triangle_offsets(clip, t, ctx.viewport, ctx.depth_range, *fu, setup=True)
        corners = _offset.shift_z(corners, np.repeat(off, 3), ctx.depth_range)
    q = raster_lines.Quads(clip=corners, tris=np.arange(3 * F, dtype=np.int64).reshape(F, 3),
                           prim=np.arange(F, dtype=np.int64), weight=np.zeros(3 * F))
    one = np.ones((F, 1))
    part = _Part(q, t[:, :1], one, t[:, :1], one, t[:, 2].copy(), back, key,
                 csrc=t.reshape(-1, 1), cw=np.ones((3 * F, 1)))
    return part


def outline(ctx, mode: int, clip: np.ndarray, flat: bool, edges: np.ndarray | None,
            sizes: np.ndarray | None = None):
    """A polygon batch under glPolygonMode: (fill, geometry).

    fill: (triangles (F, 3), provoking vertex (F,)) of the faces whose mode is GL_FILL
    (Mesa's pipeline split; culling already applied), or None. geometry: the lines and
    points of the others as :func:`geometry` returns them, or None. Each kept triangle
    draws its boundary edges v2→v0, v0→v1, v1→v2 (draw_pipe_unfilled.c) whose start
    vertex has its edge flag set, or its vertices v0, v1, v2 as points; the colours are
    the triangle's: its provoking vertex's under GL_FLAT, the back colours of a back face.
    """
    tris, bits = pipeline_triangles(mode, clip.shape[0])
    if tris.shape[0] == 0 or ctx.viewport[2] == 0 or ctx.viewport[3] == 0:
        return None, None
    front, drawn, zero = _facing(ctx, clip, tris, zero_area=True)
    # the stipple counter restarts at each triangle the decomposition flags (each quad's
    # first, a polygon's first): draw_decompose_tmp.h's DRAW_PIPE_RESET_STIPPLE
    step = {C.GL_QUADS: 2, C.GL_QUAD_STRIP: 2, C.GL_POLYGON: tris.shape[0]}.get(mode, 1)
    resets = np.arange(tris.shape[0]) // max(step, 1)
    fmode, bmode = drawn_modes(ctx)
    tmode = np.where(front, fmode, bmode)
    fill = None
    parts = []
    ids = np.arange(tris.shape[0], dtype=np.int64)
    sel = drawn & ~zero & (tmode == C.GL_FILL)     # a zero-area fill covers nothing
    if (sel.any() and (fmode == C.GL_FILL) != (bmode == C.GL_FILL)
            and clip_planes(ctx) is None and ctx.shade_model != C.GL_PHONG_WIN):
        # filled and outlined faces mixed: the filled ones the rasterizer would not clip
        # at the viewport are drawn in the outlines' pass, triangle by triangle with them
        # (as Mesa draws them); the others before them (docs/GL-SEMANTICS.md §13)
        inpass = sel & _inside_xy(clip)[tris].all(axis=1)
        if inpass.any():
            parts.append(_fill_part(ctx, clip, tris[inpass], ~front[inpass],
                                    ids[inpass] * _KEY_STRIDE))
        sel = sel & ~inpass
    if sel.any():
        fill = (tris[sel], tris[sel, 2].copy())
    if edges is None:
        edges = np.ones(clip.shape[0], bool)

    def per_item(values, on):
        return np.broadcast_to(values[:, None], on.shape)[on]

    def offsets(t, pmode, on):
        fu = _offset.active(ctx, pmode)
        if fu is None:
            return None
        off = _offset.triangle_offsets(clip, t, ctx.viewport, ctx.depth_range, *fu,
                                       setup=False)
        return per_item(off, on)

    user = clip_planes(ctx)
    allp = VIEW_PLANES if user is None else np.concatenate([VIEW_PLANES, user])
    is_user = np.arange(allp.shape[0]) >= VIEW_PLANES.shape[0]
    with np.errstate(invalid="ignore", over="ignore"):
        dist = _clipplanes.plane_distances(clip.astype(np.float32), allp)[tris] < 0
    gone = dist.all(axis=1).any(axis=1)
    cross = dist.any(axis=(1, 2)) & ~gone
    planes = (allp, is_user)
    if user is not None or cross.any():
        # triangles the clipper cuts draw their clipped polygons' edges and vertices
        for pmode in (C.GL_LINE, C.GL_POINT):
            # every outlined triangle, cut or whole, in submission order
            sel = drawn & (tmode == pmode) & ~gone
            if sel.any():
                fu = _offset.active(ctx, pmode)
                offs = None if fu is None else _offset.triangle_offsets(
                    clip, tris[sel], ctx.viewport, ctx.depth_range, *fu, setup=False)
                parts.append(_clipped_outline(ctx, clip, tris[sel], bits[sel], edges, planes,
                                              ~front[sel], offs, resets[sel], pmode,
                                              cross[sel], ids[sel], sizes))
        drawn = drawn & (tmode == C.GL_FILL)
    sel = drawn & (tmode == C.GL_LINE)
    if sel.any():
        t, b, back = tris[sel], bits[sel], ~front[sel]
        start = t[:, [2, 0, 1]]
        end = t[:, [0, 1, 2]]
        on = (b[:, None] & np.array([_E2, _E0, _E1], np.uint8)) != 0
        on &= edges[start]
        seg = np.stack([start[on], end[on]], 1)
        key = per_item(ids[sel] * _KEY_STRIDE, on) + np.broadcast_to(np.arange(3), on.shape)[on]
        parts.append(_line_part(ctx, clip, seg, per_item(t[:, 2], on), per_item(back, on),
                                offsets(t, C.GL_LINE, on), per_item(resets[sel], on),
                                key=key))
    sel = drawn & (tmode == C.GL_POINT)
    if sel.any():
        t, b, back = tris[sel], bits[sel], ~front[sel]
        on = (b[:, None] & np.array([_E0, _E1, _E2], np.uint8)) != 0
        on &= edges[t]
        key = per_item(ids[sel] * _KEY_STRIDE, on) + np.broadcast_to(np.arange(3), on.shape)[on]
        parts.append(_point_part(ctx, clip, t[on], per_item(t[:, 2], on), per_item(back, on),
                                 offsets(t, C.GL_POINT, on), key=key, sizes=sizes))
    return fill, _assemble(parts, flat)


# ---------------------------------------------------------------------------
# Entry points (wrapped by GL.py's _command through install()).


def glLineWidth(ctx, width):
    """§3.5: the width of aliased lines, drawn rounded to a whole number of pixels ≥ 1;
    GL_INVALID_VALUE for width ≤ 0 (Mesa's test: a NaN is stored)."""
    w = float(width)
    if w <= 0:
        raise Fail(C.GL_INVALID_VALUE)
    ctx.misc[C.GL_LINE_WIDTH] = w


def glPointSize(ctx, size):
    """§3.4: the size of aliased points, drawn rounded to a whole number of pixels ≥ 1;
    GL_INVALID_VALUE for size ≤ 0 (Mesa's test: a NaN is stored)."""
    s = float(size)
    if s <= 0:
        raise Fail(C.GL_INVALID_VALUE)
    ctx.misc[C.GL_POINT_SIZE] = s


def glLineStipple(ctx, factor, pattern):
    """§3.5.2: the stipple pattern (16 bits, the low bit first) and its repeat factor,
    clamped to [1, 256] as Mesa does."""
    f = min(max(int(factor), 1), 256)
    ctx.misc["line_stipple"] = (f, int(pattern) & 0xFFFF)


def glPolygonMode(ctx, face, mode):
    """§3.6.4: how front and / or back faces are drawn: GL_POINT, GL_LINE or GL_FILL."""
    face = enum_arg(face, (C.GL_FRONT, C.GL_BACK, C.GL_FRONT_AND_BACK))
    mode = enum_arg(mode, _FILL_MODES)
    front, back = polygon_mode(ctx)
    if face != C.GL_BACK:
        front = mode
    if face != C.GL_FRONT:
        back = mode
    ctx.misc[C.GL_POLYGON_MODE] = (front, back)


def state_value(ctx, pname: int):
    """glGet* values of point and line state, or None."""
    if pname == C.GL_LINE_WIDTH:
        return [line_width(ctx)], "float"
    if pname == C.GL_POINT_SIZE:
        return [point_size(ctx)], "float"
    if pname == C.GL_POLYGON_MODE:
        return list(polygon_mode(ctx)), "enum"
    if pname == C.GL_LINE_STIPPLE_REPEAT:
        return [stipple(ctx)[0]], "int"
    if pname == C.GL_LINE_STIPPLE_PATTERN:
        return [stipple(ctx)[1]], "int"
    if pname == C.GL_ALIASED_LINE_WIDTH_RANGE:
        return list(LINE_WIDTH_RANGE), "float"
    if pname == C.GL_ALIASED_POINT_SIZE_RANGE:
        return list(POINT_SIZE_RANGE), "float"
    return None


def install(ns: dict) -> None:
    """Register glLineWidth and glPointSize in GL.py's namespace ``ns``."""
    command = ns["_command"]
    for impl in (glLineWidth, glPointSize, glPolygonMode, glLineStipple):
        ns[impl.__name__] = command()(impl)
