"""Plain points and lines on the direct path (phong.pipeline.raster.prims): a batch keeps
its vertices and segments, and the flush sets up and rasterizes them in Numba kernels —
the same pixels, depths and colours as the quads of :mod:`phong.gl._lines` drawn by the
triangle rasterizer, without building them (docs/PERFORMANCE.md, GL geometry).

Taken for GL_POINTS / GL_LINES / GL_LINE_STRIP / GL_LINE_LOOP when nothing but the depth
test acts on their fragments (the visibility path: no texturing, fog, blending, scissor,
alpha or stencil test, logic op, colour mask) and they are aliased, unstippled and not
cut by user clip planes; the rest goes the general way.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from phong.gl import _clipplanes, _fragment, _lines, _points
from phong.gl import _constants as C
from phong.pipeline.raster import core as raster_core
from phong.pipeline.raster import lines as raster_lines
from phong.pipeline.raster import prims

_NO_OPS = (None,) * 7
_NO_TRIS = np.zeros((0, 3), np.int64)
_NO_PROV = np.zeros(0, np.int64)
_NO_TRIS.flags.writeable = False
_NO_PROV.flags.writeable = False
_NO_SEC = np.zeros((1, 4))
_SCRATCH_MAX = 32 << 20   # bytes of one kept work array (_scratch)
_UNIT: list = []   # raster.prims.setup_points1's constants (unit_point), made at first use
#: what the lighting of a batch sets (_context's _light_batches, Direct.finish)
_LIT_FIELDS = ("lit", "primary", "secondary", "back_primary", "back_secondary", "fog",
               "texcoord")


@dataclass
class Direct:
    """A point or line batch for the direct path: ``seg`` (L, 2) and provoking vertex
    ``prov`` (L,) of its segments (None for points), the drawn width or size, the
    viewport and depth range at submission, GL_FLAT."""

    mode: int
    seg: np.ndarray | None
    prov: np.ndarray | None
    size: float
    viewport: tuple
    depth_range: tuple
    flat: bool

    def finish(self, batch) -> None:
        """After lighting: the colours stay per vertex (the kernel mixes them per corner);
        front colours only (§2.14.1), no fog or texture coordinates on this path."""
        batch.back_primary = None
        batch.back_secondary = None
        batch.fog = None
        batch.texcoord = None


def eligible(ctx, mode: int) -> bool:
    """The batch can take the direct path (see the module docstring)."""
    if mode == C.GL_POINTS:
        if ctx.caps[C.GL_POINT_SMOOTH]:
            return False
    elif ctx.caps[C.GL_LINE_SMOOTH] or ctx.caps[C.GL_LINE_STIPPLE]:
        return False
    return (all(ctx.color_mask) and _fragment.key(ctx) == _NO_OPS
            and _clipplanes.clip_space(ctx) is None)


def geometry(ctx, mode: int, clip: np.ndarray, flat: bool):
    """(clip, triangles, provoking vertex, Direct) of a point or line batch, or None when
    the viewport is empty."""
    vp = tuple(ctx.viewport)
    if vp[2] == 0 or vp[3] == 0:
        return None
    if mode == C.GL_POINTS:
        size = _points.drawn_size(ctx, _lines.point_size(ctx))
        d = Direct(mode, None, None, _lines._drawn(size, *_lines.POINT_SIZE_RANGE),
                   vp, tuple(ctx.depth_range), flat)
    else:
        seg, prov = _lines.segments(mode, clip.shape[0])
        d = Direct(mode, seg, prov, _lines._drawn(_lines.line_width(ctx), *_lines.LINE_WIDTH_RANGE),
                   vp, tuple(ctx.depth_range), flat)
    return clip, _NO_TRIS, _NO_PROV, d


def _constants(d: Direct):
    """The kernels' viewport constants: window_positions' (wv), corners_to_clip's (cv) and
    transform_vertices' with the guard band (guard)."""
    vx, vy, vw, vh = (float(v) for v in d.viewport)
    zn, zf = (float(v) for v in d.depth_range)
    f32 = np.float32
    sz, tz = raster_lines._depth_transform(d.depth_range)
    wv = np.array([f32(0.5 * vw), f32(f32(0.5 * vw) + f32(vx)), f32(0.5 * vh),
                   f32(f32(0.5 * vh) + f32(vy)), sz, tz], np.float64)
    cv = np.array([vx, vy, 2.0 / vw, 2.0 / vh])
    # raster.core's viewport transform with the quads' guard band (its _window_transform)
    k = 2.0 * _lines.GUARD_BAND
    g = np.array([1.0 + k / vw, 1.0 + k / vh, vw / 2, vx + vw / 2, vh / 2, vy + vh / 2])
    return wv, cv, g


def _exact(d: Direct) -> np.ndarray:
    """raster.prims.exact_corners of the batch's viewport (its guard band)."""
    return prims.exact_corners(d.viewport, _lines.GUARD_BAND)


def _scratch(ctx, key, n: int, cols: int | None, dtype) -> np.ndarray:
    """An (n, cols) (or (n,)) work array of the context, kept between flushes (``key``
    names it):
    the setup records never leave a flush, and a fresh 10 MB a frame costs its page
    faults each time."""
    store = ctx.__dict__.setdefault("_prims_scratch", {})
    a = store.get(key)
    if a is None or a.shape[0] < n:
        a = np.empty((max(n, 1024),) if cols is None else (max(n, 1024), cols), dtype)
        if a.nbytes <= _SCRATCH_MAX:   # a huge batch's records are not kept
            store[key] = a
    return a[:n]


def _setup(ctx, batch, i: int = 0, first=None):
    """Run the setup kernel of a Direct batch (the pass's i-th): (status, qi, qf)
    (raster.prims); a line batch's calls ``first()`` on this thread meanwhile (the
    others set up), a point batch's before."""
    d = batch.expand
    wv, cv, guard = _constants(d)
    clip = np.ascontiguousarray(batch.clip, np.float64)
    n = clip.shape[0] if d.seg is None else d.seg.shape[0]
    out = (_scratch(ctx, ("status", i), n, None, np.int8),
           _scratch(ctx, ("qi", i), n, prims.QI_COLS, np.int32),
           _scratch(ctx, ("qf", i), n, prims.QF_COLS, np.float64))
    H = ctx.height
    if d.seg is None:
        if first is not None:
            first()
        prims.run_setup(prims.setup_points, n, (clip, d.size, wv, cv, guard, H, *out))
    else:
        prims.run_setup_lines(n, (clip, np.ascontiguousarray(d.seg), d.size, wv, cv, guard,
                                  _exact(d), H, *out), first)
    return out


def _unit_points(ctx, batch) -> bool:
    """A point batch for raster.prims.setup_points1: size 1, corners exact (exact_window;
    no w in (0, W_MIN) or above W_MAX)."""
    d = batch.expand
    if d.seg is not None or not prims.exact_window(d.viewport, 2.0):
        return False
    f32 = np.float32
    snap = int(f32(f32(prims.FIX) * f32(d.size)) + f32(0.5))   # setup_points' _snap (size ≥ 1)
    if max(prims.FIX, (snap + prims.FIX // 2 - 1) & ~(prims.FIX - 1)) != prims.FIX:
        return False
    w = batch.clip[:, 3]
    return not ((w > 0.0) & ((w < prims.W_MIN) | (w > prims.W_MAX))).any()


def _colors(b):
    """The batch's per-vertex primary and secondary colours (float64), nsec."""
    n = b.clip.shape[0]
    prim = np.asarray(b.primary, np.float64)
    if prim.shape[0] != n:
        prim = np.broadcast_to(prim.reshape(1, -1), (n, prim.shape[-1]))
    if b.secondary is None:
        return np.ascontiguousarray(prim), _NO_SEC, 0
    sec = np.asarray(b.secondary, np.float64)
    if sec.shape[0] != n:
        sec = np.broadcast_to(sec.reshape(1, -1), prim.shape)
    return np.ascontiguousarray(prim), np.ascontiguousarray(sec), 1


def _draw_unit_points(ctx, b, f, write, zlo, zhi, depth) -> None:
    """A _unit_points batch: fragments in parallel (setup_points1), written in order."""
    d = b.expand
    wv, _, _ = _constants(d)
    clip = np.ascontiguousarray(b.clip, np.float64)
    n = clip.shape[0]
    prim, sec, nsec = _colors(b)
    if not _UNIT:
        _UNIT.extend(prims.unit_point())
    t, e1, e2, fa, swapped = _UNIT
    pix = _scratch(ctx, "pix", n, None, np.int64)
    zs = _scratch(ctx, "zs", n, None, np.float32)
    rgba = _scratch(ctx, "rgba", n, 4, np.float32)
    prims.run_setup(prims.setup_points1, n, (clip, wv, ctx.width, ctx.height, prim, sec, nsec,
                                             d.flat, zlo, zhi, e1, e2, fa, swapped, pix, zs,
                                             rgba))
    prims.write_fragments(pix, zs, rgba, depth, ctx.color, f, write)


def _fallback(ctx, batch) -> None:
    """Turn a Direct batch into the quads of phong.gl._lines (before lighting)."""
    d = batch.expand
    clip = batch.clip
    if d.seg is None:
        idx = np.arange(clip.shape[0], dtype=np.int64)
        idx = idx[np.isfinite(clip).all(axis=1)]
        q = raster_lines.points(clip, idx, d.viewport, d.depth_range, d.size)
        a, aw = _lines._plain(idx[q.prim])
        part = _lines._Part(q, a, aw, a, aw, idx[q.prim])
    else:
        seg, prov = d.seg, d.prov
        ok = np.isfinite(clip).all(axis=1)[seg].all(axis=1)
        seg, prov = seg[ok], prov[ok]
        q = raster_lines.lines(clip, seg, d.viewport, d.depth_range, d.size)
        (a, aw), (b, bw) = _lines._plain(seg[q.prim, 0]), _lines._plain(seg[q.prim, 1])
        part = _lines._Part(q, a, aw, b, bw, prov[q.prim])
    geo = _lines._assemble([part], d.flat)
    if geo is None:   # nothing drawn: an empty quad batch
        geo = (np.zeros((0, 4)), _NO_TRIS, _NO_PROV,
               _lines.Expand(np.zeros((0, 1), np.int64), np.zeros((0, 1)), _NO_PROV, d.flat,
                             zframe=np.zeros((0, 3))))
    batch.clip, batch.tris, batch.prov, batch.expand = geo


def draw(ctx, batches, key) -> bool:
    """Rasterize a pass of Direct batches into the context's buffers (lighting them
    first); False, with the batches turned into quads, when a quad would need the
    rasterizer's clipper (never for finite input: the guard band holds the widest)."""
    viewport, depth_range, cull, front_face, depth_test, func, mask, kind, cmask, ops = key
    # the lighting of the pass's vertices runs on this thread while the others set up the
    # first line batch (independent work); undone if the pass goes the general way
    kept = [{k: getattr(b, k) for k in _LIT_FIELDS} for b in batches]
    lit = []

    def light() -> None:
        lit.append(True)
        ctx._light_batches(batches)

    setups = []
    for i, b in enumerate(batches):
        if _unit_points(ctx, b):
            setups.append(None)
        else:
            setups.append(_setup(ctx, b, i, None if lit or b.expand.seg is None else light))
    if any(s is not None and (s[0] == prims.UNSUPPORTED).any() for s in setups):
        for b, fields in zip(batches, kept, strict=True):
            for k, v in fields.items():
                setattr(b, k, v)
            _fallback(ctx, b)
        return False
    if not lit:
        ctx._light_batches(batches)
    f = raster_core.DEPTH_FUNCS[func]
    write = bool(mask and depth_test)
    if not depth_test:
        f, write = raster_core.DEPTH_FUNCS["always"], False
    zlo, zhi = min(depth_range), max(depth_range)
    depth = ctx._raster_target().depth.reshape(-1)
    for b, setup in zip(batches, setups, strict=True):
        if setup is None:
            _draw_unit_points(ctx, b, f, write, float(zlo), float(zhi), depth)
            continue
        status, qi, qf = setup
        d = b.expand
        if d.seg is None:
            va = vb = pv = np.arange(b.clip.shape[0], dtype=np.int64)
        else:
            va, vb = np.ascontiguousarray(d.seg[:, 0]), np.ascontiguousarray(d.seg[:, 1])
            pv = np.ascontiguousarray(d.prov, np.int64)
        # float32, as the kernel takes each colour (NumPy's cast rounds as its own does):
        # a lit colour already is one, and the kernel reads half the bytes
        prim = np.asarray(b.primary, np.float32)
        # the current colour alone (glColor outside glBegin / glEnd, unlit): Mesa's
        # fragments get it exactly, uninterpolated (measured: docs/GL-SEMANTICS.md §20.1)
        const = bool(getattr(b, "line_const", False)) and d.seg is not None
        if prim.shape[0] != b.clip.shape[0]:
            prim = np.broadcast_to(prim.reshape(1, -1), (b.clip.shape[0], prim.shape[-1]))
        nsec = 0
        if b.secondary is not None:
            sec = np.asarray(b.secondary, np.float32)
            if sec.shape[0] != prim.shape[0]:
                sec = np.broadcast_to(sec.reshape(1, -1), prim.shape)
            prim = np.concatenate([prim, sec], axis=1)
            nsec = 1
        attr = np.ascontiguousarray(prim, np.float32)
        prims.run_draw((status, qi, qf, va, vb, pv, attr, nsec, kind == "flat" or const,
                        d.seg is None,
                        ctx.width, ctx.height),
                       (depth, ctx.color, f, write, float(zlo), float(zhi)), ctx.height,
                       status, qi)
    return True
