"""GLU NURBS trimming (gluBeginTrim / gluPwlCurve / gluNurbsCurve / gluEndTrim).

What follows libGLU 9.0.2 (libnurbs):

- the trim loops: gluPwlCurve points as given (float); gluNurbsCurve trims converted to
  Bézier arcs (the same knot insertion as every quilt) and tessellated as
  arctess.cc tessellateNonlinear / tessellateLinear (order 2: geo_stepsize alone, the
  axis-aligned sides by pwl_right / left / bottom / top) do, in float: geo_stepsize = the
  smallest of Quilt::findRates' rates (patch step / min(|edge|, 1), starting at
  DEF_PATCH_STEPSIZE · range), arc_stepsize = 1 / max(1, calcVelocity) of the arc,
  nsteps = (int)(bbox size / (geo · arc)), power-basis evaluation and libnurbs' removal
  of points closer than geo_stepsize (NOELIMINATION unset);
- the cell grid: per Bézier cell, libGLU's step sizes (Patch::getstepsize for every
  sampling method) and slicer.cc's line counts for the cell's bounding box
  (3 + (int)(Δu / du) u lines, 2 + (int)(Δv / dv) v lines, uniformly spaced);
- the region: the loops with their orientation (outer counterclockwise, holes
  clockwise), a point is kept where the loops' winding number is positive.

Exact (call for call): a surface trimmed by one counterclockwise axis-aligned rectangle
(a gluPwlCurve; the domain's or one inside it): the untrimmed subdivider (gl/_nurbs.py)
over the pieces of the cells it leaves, their sides on the trim as pwl arcs.

Holes and general trims (MONO, the default): per cell libnurbs' monotone pieces and
nurbtess' sampleMonoPoly (gl/_nurbs_mono.py, docs/GL-SEMANTICS.md §19.1–19.3): libGLU's
primitives (surfaces of order 2 with slicer.cc's ulinear / vlinear branches, pieces with
several interior u cusps through monoPolyPart, §19.7); what is not ported (GLU_OUTLINE_PATCH
over several cells, a one-row piece with an interior u cusp) is named by the
NoEffectWarning.

The older approximation (MONO = False, and a trim the monotone cut cannot follow): in a
cell bounded by the domain-rectangle trim with its holes inside the inner grid, the
boundary ring is drawn as slicer.cc triangulateRectGen draws a rectangle, the inner grid's
quads as glEvalMesh2 runs and the quads a hole crosses are clipped to the region
(Sutherland–Hodgman) and triangulated by phong's GLU tessellator; other cells use the
cell's own grid the same way.
BAND / PER_QUAD select the variants measured and rejected (one tessellation per ring /
per cell: nearer libGLU's coverage, farther in shade).
"""

from __future__ import annotations

import numpy as np

from phong.gl import _constants as C

_F = np.float32
DEF_PATCH_STEPSIZE = _F(0.4)     # defines.h
GLU_MAP1_TRIM_2, GLU_MAP1_TRIM_3 = 100210, 100211
BAND = False      # holes in a ring cell: one tessellation of the crossed quads (True)
FAST = True       # one evaluated primitive per op (False: glEvalCoord2f per vertex)
PER_QUAD = True     # crossed quads clipped one by one (True) or one band per cell (False)
BATCH_FANS = True   # GL mode: a cell's consecutive fans as one GL_TRIANGLES command
MONO = True         # libnurbs' monotone pieces per cell (gl/_nurbs_mono.py) instead


# --- the trim loops --------------------------------------------------------------------


def bezier_arcs(quilt) -> list[np.ndarray]:
    """A gluNurbsCurve trim's Bézier arcs (order, ncoords) in knot order."""
    spec = quilt.qspec[0]
    arcs = []
    for i in range(spec.width):
        a, b = spec.breakpoints[i], spec.breakpoints[i + 1]
        quilt.select((a,), (b,))
        ps, ((st, order, _u0, _u1),) = quilt.segment()
        idx = ps + np.arange(order)[:, None] * st + np.arange(quilt.ncoords)
        arcs.append(quilt.cpts[idx].astype(_F))
    return arcs


_BERNSTEIN: dict[int, np.ndarray] = {}


def _bernstein(order: int) -> np.ndarray:
    """arctess.cc gl_Bernstein[order-1]: power-basis rows, highest power first."""
    if order not in _BERNSTEIN:
        from math import comb

        n = order - 1
        m = np.zeros((order, order))
        for row in range(order):        # coefficient of p^(n-row)
            k = n - row
            for i in range(order):
                if i <= k:
                    m[row, i] = comb(n, k) * comb(k, i) * (-1) ** (k - i)
        _BERNSTEIN[order] = m.astype(_F)
    return _BERNSTEIN[order]


def _power_coeffs(cp: np.ndarray, coord: int) -> list:
    """trim_power_coeffs: s += m · point, in float, in the column order."""
    m = _bernstein(cp.shape[0])
    out = []
    for row in m:
        s = _F(0.0)
        for mv, pv in zip(row, cp[:, coord], strict=True):
            s = _F(s + _F(mv * pv))
        out.append(s)
    return out


def _velocity(cp: np.ndarray, rational: bool) -> np.float32:
    """Mapdesc::calcVelocity(Non)rational: calcPartialVelocity(..., 1, 1.0)."""
    p = cp.astype(_F)
    if rational:
        p = (p[:, :2] / p[:, 2:3]).astype(_F)
    n = p.shape[0]
    d = (p[1:] - p[:-1]).astype(_F) * _F(n - 1)
    mags = np.sqrt((d.astype(_F) * d).sum(axis=1, dtype=_F)).astype(_F)
    return _F(mags.max()) if mags.size else _F(0.0)


def _pwl_side(s1, t1, s2, t2, rate) -> np.ndarray:
    """arctess.cc pwl_right / pwl_left (s1 == s2) and pwl_bottom / pwl_top (t1 == t2)."""
    from phong.gl import _nurbs as N

    vertical = s1 == s2
    fixed, a, b = (s1, t1, t2) if vertical else (t1, s1, s2)
    run = (N._pwl_increasing if a < b else N._pwl_decreasing)(fixed, a, b, rate, vertical)
    return np.array(run, _F)


def tessellate_arc(cp: np.ndarray, rational: bool, geo_stepsize) -> np.ndarray:
    """Subdivider::tessellate + ArcTessellator::tessellateNonlinear / tessellateLinear."""
    geo = _F(geo_stepsize)
    vmax = _velocity(cp, rational)
    arc_step = _F(_F(1.0) / vmax) if vmax > 1.0 else _F(1.0)
    stepsize = _F(geo * arc_step)
    order = cp.shape[0]

    def point(k):
        b = cp[k]
        if rational:
            return (_F(b[0] / b[2]), _F(b[1] / b[2]))
        return (_F(b[0]), _F(b[1]))

    if order == 2:   # tessellateLinear: the step is geo_stepsize alone (libGLU bug 517641)
        (s1, t1), (s2, t2) = point(0), point(1)
        if s1 == s2 or t1 == t2:
            return _pwl_side(s1, t1, s2, t2, geo)
        sn = 1 + int(_F(abs(_F(s2 - s1)) / geo))
        tn = 1 + int(_F(abs(_F(t2 - t1)) / geo))
        n = max(1, max(sn, tn))
        ss, ts = _F(_F(s2 - s1) / _F(n)), _F(_F(t2 - t1) / _F(n))
        pts = [(s1, t1)]
        s, t = s1, t1
        for _ in range(1, n):
            s, t = _F(s + ss), _F(t + ts)
            pts.append((s, t))
        pts.append((s2, t2))
        return np.array(pts, _F)
    lo, hi = cp[:, :2].min(axis=0), cp[:, :2].max(axis=0)
    size = _F(hi[0] - lo[0])
    if size < _F(hi[1] - lo[1]):
        size = _F(hi[1] - lo[1])
    nsteps = int(_F(size / stepsize))
    if nsteps <= 0:
        nsteps = 1
    dp = _F(_F(1.0) / _F(nsteps))
    pu, pv = _power_coeffs(cp, 0), _power_coeffs(cp, 1)
    pw = _power_coeffs(cp, 2) if rational else None
    verts = [point(0)]
    ocanremove, ods, odt = False, _F(0), _F(0)
    for step in range(1, nsteps):
        p = _F(dp * _F(step))
        u, v = pu[0], pv[0]
        w = pw[0] if rational else None
        for i in range(1, order):
            u = _F(_F(u * p) + pu[i])
            v = _F(_F(v * p) + pv[i])
            if rational:
                w = _F(_F(w * p) + pw[i])
        cur = (_F(u / w), _F(v / w)) if rational else (u, v)
        prev = verts[-1]
        ds, dt = _F(abs(_F(cur[0] - prev[0]))), _F(abs(_F(cur[1] - prev[1])))
        canremove = ds < geo and dt < geo
        if ocanremove and canremove:
            nds, ndt = _F(ds + ods), _F(dt + odt)
            if nds < geo and ndt < geo:
                verts[-1] = cur          # the previous point is dropped
                ods, odt, ocanremove = nds, ndt, True
                continue
        ocanremove, ods, odt = canremove, ds, dt
        verts.append(cur)
    verts.append(point(order - 1))
    return np.array(verts, _F)


def curve_arcs(quilt, rational: bool, geo_stepsize) -> list[np.ndarray]:
    """A gluNurbsCurve trim's Bézier arcs, each tessellated (for _nurbs_mono)."""
    return [tessellate_arc(cp, rational, geo_stepsize) for cp in bezier_arcs(quilt)]


def find_rate(r, quilts, spts, tpts, smat) -> np.float32:
    """Quilt::findRates → min(rate[0], rate[1]): the trims' geo_stepsize."""
    from phong.gl import _nurbs as N

    rate = [None, None]
    for q in quilts:
        qrate = [_F(DEF_PATCH_STEPSIZE * _F(q.qspec[k].breakpoints[q.qspec[k].width]
                                            - q.qspec[k].breakpoints[0])) for k in (0, 1)]
        for i in range(len(spts) - 1):
            for j in range(len(tpts) - 1):
                pta, ptb = (spts[i], tpts[j]), (spts[i + 1], tpts[j + 1])
                s_spec, t_spec = cell_specs(r, quilts, pta, ptb, smat)
                for k, spec in ((0, s_spec), (1, t_spec)):
                    edge = _F(min(abs(float(ptb[k] - pta[k])), 1.0))
                    x = _F(spec.stepsize / edge)
                    if x < qrate[k]:
                        qrate[k] = x
        _ = N
        for k in (0, 1):
            if rate[k] is None or qrate[k] < rate[k]:
                rate[k] = qrate[k]
    return rate[0] if rate[0] < rate[1] else rate[1]


def cell_specs(r, quilts, pta, ptb, smat):
    """Patchlist::getstepsize for one cell: the minimum step over its quilts' patches."""
    from phong.gl import _nurbs as N

    s_spec, t_spec = N._Spec(pta[0], ptb[0]), N._Spec(pta[1], ptb[1])
    for q in quilts:
        q.select(pta, ptb)
        ps, ((us, uo, _u0, _u1), (vs, vo, _v0, _v1)) = q.segment()
        idx = ps + np.arange(uo)[:, None, None] * us \
            + np.arange(vo)[None, :, None] * vs + np.arange(q.ncoords)
        pts = q.cpts[idx]
        patch = {"q": q, "range": [pta[0], ptb[0], pta[1], ptb[1]],
                 "spts": N._homogeneous_sampling(q, pts, smat) if q.type in N.SAMPLED
                 else pts}
        a, b = N._patch_steps(r, patch)
        # patchlist.cc needsSamplingSubdivision reads pspec[0] for both directions
        s_spec.needs = s_spec.needs or a.needs
        for mine, theirs in ((s_spec, a), (t_spec, b)):
            if theirs.stepsize < mine.stepsize:
                mine.stepsize = theirs.stepsize
            mine.sidestep = [x if x < y else y for x, y in zip(theirs.sidestep, mine.sidestep,
                                                               strict=True)]
    return s_spec, t_spec


def cell_patches(r, quilts, pta, ptb, smat) -> list:
    """The cell's Bézier patches as Patchlist holds them (sampling-space points)."""
    from phong.gl import _nurbs as N

    out = []
    for q in quilts:
        q.select(pta, ptb)
        ps, ((us, uo, _u0, _u1), (vs, vo, _v0, _v1)) = q.segment()
        idx = ps + np.arange(uo)[:, None, None] * us \
            + np.arange(vo)[None, :, None] * vs + np.arange(q.ncoords)
        pts = q.cpts[idx]
        out.append({"q": q, "range": [pta[0], ptb[0], pta[1], ptb[1]],
                    "spts": N._homogeneous_sampling(q, pts, smat) if q.type in N.SAMPLED
                    else pts})
    return out


def build_loops(trims, geo_stepsize) -> list[np.ndarray]:
    """Each trim (a list of ("pwl", (n, 2)) / ("nurbs", quilt, rational)) as one closed
    polyline (n, 2) float32, the closing point not repeated."""
    loops = []
    for pieces in trims:
        pts: list = []
        for piece in pieces:
            if piece[0] == "pwl":
                seg = np.asarray(piece[1], _F).reshape(-1, 2)
                segs = [seg]
            else:
                segs = [tessellate_arc(cp, piece[2], geo_stepsize)
                        for cp in bezier_arcs(piece[1])]
            for seg in segs:
                for p in seg:
                    q = (_F(p[0]), _F(p[1]))
                    if not pts or pts[-1] != q:
                        pts.append(q)
        if len(pts) > 1 and pts[0] == pts[-1]:
            pts.pop()
        if len(pts) >= 3:
            loops.append(np.array(pts, _F))
    return loops


# --- the region ------------------------------------------------------------------------


def winding(loops, u, v) -> np.ndarray:
    """The loops' winding number at the points (u, v) (arrays of one shape)."""
    w = np.zeros(np.shape(u), np.int32)
    pu, pv = np.asarray(u, np.float64), np.asarray(v, np.float64)
    for loop in loops:
        a = loop.astype(np.float64)
        b = np.roll(a, -1, axis=0)
        for (ax, ay), (bx, by) in zip(a, b, strict=True):
            up = (ay <= pv) & (by > pv)
            down = (ay > pv) & (by <= pv)
            if not (up.any() or down.any()):
                continue
            side = (bx - ax) * (pv - ay) - (pu - ax) * (by - ay)
            w += (up & (side > 0)).astype(np.int32)
            w -= (down & (side < 0)).astype(np.int32)
    return w


def _clip(poly, axis: int, value: float, keep_greater: bool):
    """Sutherland–Hodgman against one axis-aligned half plane (keeps winding numbers)."""
    out = []
    n = len(poly)
    for k in range(n):
        a, b = poly[k - 1], poly[k]
        ina = a[axis] >= value if keep_greater else a[axis] <= value
        inb = b[axis] >= value if keep_greater else b[axis] <= value
        if inb:
            if not ina:
                out.append(_cross(a, b, axis, value))
            out.append(b)
        elif ina:
            out.append(_cross(a, b, axis, value))
    return out


def _cross(a, b, axis, value):
    t = (value - a[axis]) / (b[axis] - a[axis])
    other = a[1 - axis] + t * (b[1 - axis] - a[1 - axis])
    return (value, other) if axis == 0 else (other, value)


def clip_to_box(loops, u0, u1, v0, v1) -> list[list]:
    out = []
    for loop in loops:
        lo, hi = loop.min(axis=0), loop.max(axis=0)
        if hi[0] < u0 or lo[0] > u1 or hi[1] < v0 or lo[1] > v1:
            continue
        poly = [(float(x), float(y)) for x, y in loop]
        for axis, value, greater in ((0, u0, True), (0, u1, False), (1, v0, True),
                                     (1, v1, False)):
            poly = _clip(poly, axis, value, greater)
            if not poly:
                break
        if len(poly) >= 3:
            out.append(poly)
    return out


def _triangulate(contours) -> list:
    """Triangles (u, v) of the contours' positive-winding region: phong's GLU tessellator
    (libGLU's sweep, phong.gl._tess), GL_TRIANGLES only (an edge-flag callback),
    counterclockwise about +z."""
    from phong.gl import _tess

    tris: list = []
    t = _tess.Tessellator()
    t.windingRule = _tess.WINDING_POSITIVE
    t.normal = [0.0, 0.0, 1.0]
    t.cb_begin = lambda _type: None
    t.cb_edge_flag = lambda _flag: None
    t.cb_vertex = tris.append
    t.cb_end = lambda: None
    t.cb_combine = lambda coords, _data, _weights: (True, (coords[0], coords[1]))
    t.begin_polygon()
    for poly in contours:
        t.begin_contour()
        for p in poly:
            t.vertex((p[0], p[1], 0.0), (p[0], p[1]))
        t.end_contour()
    t.end_polygon()
    t.delete()
    return tris


def cell_grid(lo, hi, du, dv):
    """slicer.cc slice_new's line counts for a box: (n_u intervals, n_v intervals)."""
    du, dv = _F(abs(du)), _F(abs(dv))
    wu, wv = _F(hi[0] - lo[0]), _F(hi[1] - lo[1])
    nul = 2 if du > wu else 3 + int(_F(wu / du))
    nvl = 2 if dv >= wv else 2 + int(_F(wv / dv))
    return nul - 1, nvl - 1


def _densify(poly, sides, us, vs):
    """Grid vertices on the polygon's runs along the cell sides at interior knots (where
    libGLU's split arcs are tessellated at the cell's step)."""
    out = []
    n = len(poly)
    for k in range(n):
        a, b = poly[k], poly[(k + 1) % n]
        out.append(a)
        for axis, value in sides:
            if a[axis] == value and b[axis] == value:
                grid = (vs if axis == 0 else us).astype(np.float64)
                lo, hi = sorted((a[1 - axis], b[1 - axis]))
                mids = grid[(grid > lo) & (grid < hi)]
                mids = np.sort(mids) if b[1 - axis] > a[1 - axis] else np.sort(mids)[::-1]
                out += [(value, float(m)) if axis == 0 else (float(m), value) for m in mids]
                break
    return out


def _classify(loops, us, vs, base: int):
    """Per grid quad: wholly inside (full) / crossed by a trim edge; base = the winding
    outside every loop given."""
    nu, nv = len(us) - 1, len(vs) - 1
    # a quad no trim edge crosses is wholly inside or outside: its centre decides
    uc = 0.5 * (us[:-1].astype(np.float64) + us[1:])
    vc = 0.5 * (vs[:-1].astype(np.float64) + vs[1:])
    uu, vv = np.meshgrid(uc, vc, indexing="ij")
    full = winding(loops, uu, vv) + base > 0               # (nu, nv)
    crossed = np.zeros((nu, nv), bool)
    for loop in loops:
        a = loop.astype(np.float64)
        b = np.roll(a, -1, axis=0)
        lo_u, hi_u = np.minimum(a[:, 0], b[:, 0]), np.maximum(a[:, 0], b[:, 0])
        lo_v, hi_v = np.minimum(a[:, 1], b[:, 1]), np.maximum(a[:, 1], b[:, 1])
        i0 = np.searchsorted(us, lo_u, side="right") - 1
        i1 = np.searchsorted(us, hi_u, side="left")
        # vs decreases: index of v is counted from v1
        j0 = np.searchsorted(-vs, -hi_v, side="right") - 1
        j1 = np.searchsorted(-vs, -lo_v, side="left")
        for a0, a1, b0, b1 in zip(i0, i1, j0, j1, strict=True):
            a0, b0 = min(max(a0, 0), nu - 1), min(max(b0, 0), nv - 1)
            a1, b1 = min(max(a1, a0 + 1), nu), min(max(b1, b0 + 1), nv)
            crossed[a0:a1, b0:b1] = True
    full &= ~crossed
    return full, crossed


def _run_ops(full):
    ops = []
    if full.any():
        nu, nv = full.shape
        for j in range(nv):
            row = full[:, j]
            if not row.any():
                continue
            edges = np.flatnonzero(np.diff(np.concatenate(([0], row.astype(np.int8), [0]))))
            for a, b in zip(edges[::2], edges[1::2], strict=True):
                ops.append(("meshrun", int(a), int(b), j))
    return ops


def trim_cell(loops, u0, u1, v0, v1, du, dv, inner_sides=()):
    """One cell's drawing: [("grid", nu, u0, u1, nv, v1, v0), ("meshrun", i0, i1, j),
    ("tris", [(u, v), ...])] — grid index j counts from v1 down (libGLU's reversed v)."""
    u0, u1, v0, v1 = _F(u0), _F(u1), _F(v0), _F(v1)
    nu, nv = cell_grid((u0, v0), (u1, v1), du, dv)
    ops: list = []
    # Mesa's evaluator grid: u = u1' + i · du', du' = (u2' − u1') / n in float
    gdu = _F(_F(u1 - u0) / _F(nu))
    gdv = _F(_F(v0 - v1) / _F(nv))
    us = np.array([u0 + _F(_F(i) * gdu) for i in range(nu + 1)], _F)
    vs = np.array([v1 + _F(_F(j) * gdv) for j in range(nv + 1)], _F)
    us[-1], vs[-1] = u1, v0
    full, crossed = _classify(loops, us, vs, 0)
    if full.any():
        ops.append(("grid", nu, u0, u1, nv, v1, v0))
        ops += _run_ops(full)
    if PER_QUAD:
        tris = []
        for i, j in zip(*np.nonzero(crossed), strict=True):
            box = (float(us[i]), float(us[i + 1]), float(vs[j + 1]), float(vs[j]))
            cs = clip_to_box(loops, *box)
            if cs:
                tris += _triangulate(cs)
        if tris:
            ops.append(("tris", tris))
        return ops
    # the band between the trim and the inside quads: trim vertices joined to the grid
    # vertices around the inside quads (the loops, each inside row run as a hole)
    contours = clip_to_box(loops, float(u0), float(u1), float(v0), float(v1))
    if inner_sides:
        contours = [_densify(c, inner_sides, us, vs) for c in contours]
    for op in ops:
        if op[0] == "meshrun":
            _, a, b, j = op
            top = [(float(us[i]), float(vs[j])) for i in range(a, b + 1)]
            bot = [(float(us[i]), float(vs[j + 1])) for i in range(b, a - 1, -1)]
            contours.append(top + bot)
    tris = _triangulate(contours) if contours else []
    if tris:
        ops.append(("tris", tris))
    return ops


def _union_loops(mask) -> list:
    """The outline of a set of grid quads (mask[i, j]) as counterclockwise loops of grid
    indices (i, j): each quad's edges, minus the edges two quads share, chained."""
    edges = {}
    for i, j in zip(*np.nonzero(mask), strict=True):
        # j counts from v1 down: counterclockwise in (u, v) is (i, j+1) → (i+1, j+1) → ...
        c = [(i, j + 1), (i + 1, j + 1), (i + 1, j), (i, j)]
        for k in range(4):
            a, b = c[k], c[(k + 1) % 4]
            if (b, a) in edges:
                del edges[(b, a)]
            else:
                edges[(a, b)] = True
    nxt: dict = {}
    for a, b in edges:
        nxt.setdefault(a, []).append(b)
    loops = []
    while nxt:
        start = next(iter(nxt))
        loop, cur = [start], start
        while True:
            b = nxt[cur].pop()
            if not nxt[cur]:
                del nxt[cur]
            if b == start:
                break
            loop.append(b)
            cur = b
            if cur not in nxt:
                break
        loops.append(loop)
    return loops


def _band_tris(crossed, us, vs, holes) -> list:
    """The crossed quads' union minus the holes in one tessellation: the holes' own
    vertices joined to the grid vertices, no vertex added on a trim edge."""
    contours = [[(float(us[i]), float(vs[j])) for i, j in lp] for lp in _union_loops(crossed)]
    contours += [[(float(x), float(y)) for x, y in h] for h in holes]
    return _triangulate(contours)


class _Recorder:
    """A backend for glsurfeval's evalUStrip / evalVStrip: ("prim", type, uvs) ops."""

    def __init__(self) -> None:
        self.ops: list = []

    def begin(self, type_) -> None:
        self.ops.append(("prim", type_, []))

    def coord(self, u, v) -> None:
        self.ops[-1][2].append((float(u), float(v)))

    def end(self) -> None:
        pass


def trim_cell_ring(border, holes, u0, u1, v0, v1, du, dv, inner=None):
    """A cell bounded by the outer pwl trim on all four sides, its holes inside the inner
    grid: the boundary ring as triangulateRectGen draws it (evalUStrip / evalVStrip fans
    between the trim's own side points and the first inner grid lines), the inner grid's
    quads as glEvalMesh2 runs, the quads the holes cross clipped. None if not so."""
    from phong.gl import _nurbs as N

    u0, u1, v0, v1 = _F(u0), _F(u1), _F(v0), _F(v1)
    nu_i, nv_i = cell_grid((u0, v0), (u1, v1), du, dv)
    n_u, n_v = nu_i - 1, nv_i - 1          # inner lines (slicer.cc nul − 2, nvl − 2)
    if n_u < 2 or n_v < 2:
        return None

    def side(axis, fixed, increasing):
        pts = sorted({p[1 - axis] for p in border if p[axis] == fixed})
        pts = pts if increasing else pts[::-1]
        return [(fixed, x) if axis == 0 else (x, fixed) for x in pts]

    def cut(pts, axis, lo_, hi_, increasing):
        inside = [p for p in pts if lo_ < p[1 - axis] < hi_]
        a = (u0, v0) if axis == 1 and increasing else (u1, v0) if axis == 0 and increasing \
            else (u1, v1) if axis == 1 else (u0, v1)
        b = (u1, v0) if axis == 1 and increasing else (u1, v1) if axis == 0 and increasing \
            else (u0, v1) if axis == 1 else (u0, v0)
        return [a] + inside + [b]

    # each side: the trim's own points on the domain border, or (inner[k] = rate) the
    # split arc tessellated as arctess.cc pwl_* at the cell's side step
    inner = inner or {}
    sides = []
    for k, (axis, fixed, inc) in enumerate(((1, v0, True), (0, u1, True), (1, v1, False),
                                            (0, u0, False))):
        lo_, hi_ = (u0, u1) if axis == 1 else (v0, v1)
        if k in inner:
            if axis == 0:
                pts = (N._pwl_increasing(fixed, v0, v1, inner[k], vertical=True) if inc
                       else N._pwl_decreasing(fixed, v1, v0, inner[k], vertical=True))
            else:
                pts = (N._pwl_increasing(fixed, u0, u1, inner[k], vertical=False) if inc
                       else N._pwl_decreasing(fixed, u1, u0, inner[k], vertical=False))
        else:
            pts = cut(side(axis, fixed, inc), axis, lo_, hi_, inc)
        sides.append(pts)
    bottom, right, top, left = sides
    ust = _F(_F(right[0][0] - left[0][0]) / _F(_F(n_u) + _F(1)))
    vst = _F(_F(top[0][1] - bottom[0][1]) / _F(_F(n_v) + _F(1)))
    u_val, t = [], _F(left[0][0] + ust)
    for _ in range(n_u):
        u_val.append(t)
        t = _F(t + ust)
    v_val, t = [], _F(bottom[0][1] + vst)
    for _ in range(n_v):
        v_val.append(t)
        t = _F(t + vst)
    if holes:
        lo, hi = np.vstack(holes).min(axis=0), np.vstack(holes).max(axis=0)
        if not (lo[0] > u_val[0] and hi[0] < u_val[-1] and lo[1] > v_val[0]
                and hi[1] < v_val[-1]):
            return None
    rec = _Recorder()
    N._eval_ustrip(rec, len(top), top[0][1], [p[0] for p in top[::-1]], n_u, v_val[-1], u_val)
    N._eval_ustrip(rec, n_u, v_val[0], u_val, len(bottom), bottom[0][1],
                   [p[0] for p in bottom])
    N._eval_vstrip(rec, len(left), left[0][0], [p[1] for p in left[::-1]], n_v, u_val[0],
                   v_val)
    N._eval_vstrip(rec, n_v, u_val[-1], v_val, len(right), right[0][0], [p[1] for p in right])
    ops = list(rec.ops)
    gu, gv = n_u - 1, n_v - 1
    a, b, c, d = u_val[0], u_val[-1], v_val[-1], v_val[0]
    gdu, gdv = _F(_F(b - a) / _F(gu)), _F(_F(d - c) / _F(gv))
    us = np.array([a + _F(_F(i) * gdu) for i in range(gu + 1)], _F)
    vs = np.array([c + _F(_F(j) * gdv) for j in range(gv + 1)], _F)
    us[-1], vs[-1] = b, d
    full, crossed = _classify(holes, us, vs, 1) if holes else \
        (np.ones((gu, gv), bool), np.zeros((gu, gv), bool))
    ops.append(("grid", gu, a, b, gv, c, d))
    ops += _run_ops(full)
    if BAND:
        tris = _band_tris(crossed, us, vs, holes)
    else:
        tris = []
        for i, j in zip(*np.nonzero(crossed), strict=True):
            box = (float(us[i]), float(us[i + 1]), float(vs[j + 1]), float(vs[j]))
            cs = clip_to_box(holes, *box)
            cs.append([(box[0], box[2]), (box[1], box[2]), (box[1], box[3]),
                       (box[0], box[3])])
            tris += _triangulate(cs)
    if tris:
        ops.append(("tris", tris))
    return ops


def outline_loops(loops) -> list:
    """GLU_OUTLINE_PATCH: each loop's tessellated boundary as a closed line strip."""
    return [[(float(p[0]), float(p[1])) for p in np.vstack([lp, lp[:1]])] for lp in loops]


__all__ = ["GLU_MAP1_TRIM_2", "GLU_MAP1_TRIM_3", "C", "build_loops", "cell_specs",
           "find_rate", "outline_loops", "trim_cell", "winding"]


# --- drawing ---------------------------------------------------------------------------


def domain_border(loops, spts, tpts):
    """The loop's points if the trim is one counterclockwise loop around the domain's
    rectangle (points on its sides only, all four corners), else None."""
    if len(loops) != 1:
        return None
    lp = loops[0]
    s0, s1, t0, t1 = spts[0], spts[-1], tpts[0], tpts[-1]
    on = (lp[:, 0] == s0) | (lp[:, 0] == s1) | (lp[:, 1] == t0) | (lp[:, 1] == t1)
    pts = {(p[0], p[1]) for p in lp}
    corners = {(s0, t0), (s1, t0), (s1, t1), (s0, t1)}
    x, y = lp[:, 0].astype(np.float64), lp[:, 1].astype(np.float64)
    area = 0.5 * (x * np.roll(y, -1) - np.roll(x, -1) * y).sum()
    if not on.all() or not corners <= pts or area <= 0:
        return None
    return [(p[0], p[1]) for p in lp]


def rect_border(loops, spts, tpts):
    """(points, (s0, s1, t0, t1)) if the trim is one counterclockwise axis-aligned
    rectangle (points on its sides only, all four corners) inside the domain."""
    if len(loops) != 1:
        return None
    lp = loops[0]
    (s0, t0), (s1, t1) = lp.min(axis=0), lp.max(axis=0)
    if s0 < spts[0] or s1 > spts[-1] or t0 < tpts[0] or t1 > tpts[-1] or s0 == s1 \
            or t0 == t1:
        return None
    inner = domain_border(loops, [s0, s1], [t0, t1])
    if inner is None:
        return None
    return inner, (_F(s0), _F(s1), _F(t0), _F(t1))


def _cell_maps(quilts, pta, ptb):
    """Each quilt's Bézier patch over the cell: [(quilt, pts (uorder, vorder, k))]."""
    out = []
    for q in quilts:
        q.select(pta, ptb)
        ps, ((us, uo, _u0, _u1), (vs, vo, _v0, _v1)) = q.segment()
        idx = ps + np.arange(uo)[:, None, None] * us \
            + np.arange(vo)[None, :, None] * vs + np.arange(q.ncoords)
        out.append((q, q.cpts[idx]))
    return out


def _outline_strips(loops, u0, u1, v0, v1, single: bool) -> list:
    """The loops' segments whose midpoint lies in the cell, as runs of line strips."""
    strips = []
    for loop in loops:
        closed = np.vstack([loop, loop[:1]]).astype(np.float64)
        if single:
            strips.append([(float(a), float(b)) for a, b in closed])
            continue
        mid = 0.5 * (closed[1:] + closed[:-1])
        ok = (mid[:, 0] >= u0) & (mid[:, 0] <= u1) & (mid[:, 1] >= v0) & (mid[:, 1] <= v1)
        k = 0
        while k < len(ok):
            if not ok[k]:
                k += 1
                continue
            e = k
            while e < len(ok) and ok[e]:
                e += 1
            strips.append([(float(a), float(b)) for a, b in closed[k:e + 1]])
            k = e
    return strips


_PRIM_COMMANDS: dict = {}


def _prim_command(gl):
    """phong.gl.GL's own command for one primitive of evaluated vertices: what glBegin +
    glEvalCoord2f per vertex + glEnd draw, evaluated in one NumPy pass (recorded into a
    display list like any command, evaluated when executed); None for another gl."""
    cmd, draw = getattr(gl, "_command", None), getattr(gl, "_draw_gathered", None)
    if cmd is None or draw is None:
        return None
    if id(gl) not in _PRIM_COMMANDS:
        from phong.gl import _eval

        def gluNurbsEvalPrimitive(ctx, mode, uv):
            uv = np.asarray(uv, _F).reshape(-1, 2)
            g = _eval.evaluate(ctx, uv[:, 0], uv[:, 1])
            if g is not None and g[0].shape[0]:
                draw(ctx, mode, *g[:3], texcoords=g[3])

        _PRIM_COMMANDS[id(gl)] = cmd()(gluNurbsEvalPrimitive)
    return _PRIM_COMMANDS[id(gl)]


def draw_trimmed(r, gl, quilts, spts, tpts, smat) -> bool:
    """A trimmed gluNurbsSurface: per Bézier cell (s-major) the maps, then the trimmed
    region on the cell's grid, through GL or to the GLU_NURBS_* callbacks. True if drawn
    as libGLU draws it (the domain's rectangle as the only trim)."""
    from phong.gl import _nurbs as N

    geo = find_rate(r, quilts, spts, tpts, smat)
    loops = build_loops(r.trim_list, geo)
    if not loops:
        return False
    border = domain_border(loops, spts, tpts)
    rect = rect_border(loops, spts, tpts) if border is None else None
    if rect is not None:
        # one axis-aligned rectangle inside the domain: the pieces it leaves of the cells
        # are rectangles too, sliced as triangulateRect(Gen) (its sides pwl, the knot
        # lines split arcs)
        r.pwl_border, r.trim_rect = rect
        try:
            if r._path_length_exact(gl, quilts, spts, tpts):
                return True
        finally:
            r.pwl_border, r.trim_rect = None, None
    if border is not None:
        # only the domain's rectangle: every cell is a rectangle, sliced by slicer.cc's
        # triangulateRect(Gen) as the untrimmed path, with the trim's pwl sides
        r.pwl_border = border
        try:
            if r._path_length_exact(gl, quilts, spts, tpts):
                return True
        finally:
            r.pwl_border = None
    lo, hi = np.vstack(loops).min(axis=0), np.vstack(loops).max(axis=0)
    cells = []
    single = len(spts) == 2 and len(tpts) == 2
    outer = domain_border(loops[:1], spts, tpts) if len(loops) > 1 else None
    jloops = None
    approx: set = set()
    if not MONO:
        approx.add("MONO off")
    if r.display == N.N_OUTLINE_PATCH and not single:
        approx.add("GLU_OUTLINE_PATCH over several cells (each cell's loops: not ported)")
    # Subdivider::tessellation: slicer.set_ulinear / set_vlinear (the first patch's orders)
    linear = (quilts[0].qspec[0].order == 2, quilts[0].qspec[1].order == 2)
    r.trim_approx = approx
    for i in range(len(spts) - 1):
        for j in range(len(tpts) - 1):
            pta, ptb = (spts[i], tpts[j]), (spts[i + 1], tpts[j + 1])
            if hi[0] <= pta[0] or lo[0] >= ptb[0] or hi[1] <= pta[1] or lo[1] >= ptb[1]:
                continue
            maps = _cell_maps(quilts, pta, ptb)
            if r.display == N.N_OUTLINE_PATCH:
                if single:   # one cell: the loops' monotone arcs (GL-SEMANTICS §19.6)
                    from phong.gl import _nurbs_mono

                    strips = _nurbs_mono.outline_strips(r.trim_list, geo, curve_arcs)
                else:
                    strips = _outline_strips(loops, float(pta[0]), float(ptb[0]),
                                             float(pta[1]), float(ptb[1]), single)
                ops = [("lines", s) for s in strips]
            else:
                s_spec, t_spec = cell_specs(r, quilts, pta, ptb, smat)
                ops = None
                if MONO:
                    # libnurbs' monotone pieces (gl/_nurbs_mono.py, §19.1–19.2)
                    from phong.gl import _nurbs_mono

                    if jloops is None:
                        jloops = _nurbs_mono.junction_loops(r.trim_list, geo, curve=curve_arcs)
                        _nurbs_mono.APPROX.clear()

                    inner = {k: True for k, c in ((0, j > 0), (1, i < len(spts) - 2),
                                                  (2, j < len(tpts) - 2), (3, i > 0)) if c}
                    try:
                        ops = _nurbs_mono.cell_ops(jloops, pta[0], ptb[0], pta[1], ptb[1],
                                                   s_spec, t_spec, inner, r,
                                                   cell_patches(r, quilts, pta, ptb, smat),
                                                   linear=linear)
                    except ValueError:
                        ops = None
                        approx.add("a trim this port cannot cut into monotone pieces "
                                   "(grid quads clipped instead)")
                    if ops is not None:
                        if ops:
                            cells.append((pta, ptb, maps, ops))
                        continue
                if outer is not None:
                    # sides at interior knots: right / left take the t side steps,
                    # bottom / top the s ones (Subdivider::tessellate)
                    inner = {}
                    if j > 0:
                        inner[0] = s_spec.sidestep[0]
                    if i < len(spts) - 2:
                        inner[1] = t_spec.sidestep[1]
                    if j < len(tpts) - 2:
                        inner[2] = s_spec.sidestep[1]
                    if i > 0:
                        inner[3] = t_spec.sidestep[0]
                    here = [h for h in loops[1:] if not (
                        h[:, 0].max() <= pta[0] or h[:, 0].min() >= ptb[0]
                        or h[:, 1].max() <= pta[1] or h[:, 1].min() >= ptb[1])]
                    ops = trim_cell_ring(outer, here, pta[0], ptb[0], pta[1], ptb[1],
                                         s_spec.stepsize, t_spec.stepsize, inner)
                if ops is not None:
                    cells.append((pta, ptb, maps, ops))
                    continue
                sides = [(0, float(pta[0]))] if i > 0 else []
                sides += [(0, float(ptb[0]))] if i < len(spts) - 2 else []
                sides += [(1, float(pta[1]))] if j > 0 else []
                sides += [(1, float(ptb[1]))] if j < len(tpts) - 2 else []
                ops = trim_cell(loops, pta[0], ptb[0], pta[1], ptb[1],
                                s_spec.stepsize, t_spec.stepsize, sides)
            if ops:
                cells.append((pta, ptb, maps, ops))
    if jloops is not None:
        from phong.gl import _nurbs_mono

        approx |= _nurbs_mono.APPROX
    if r.callback_mode:
        _callback_cells(r, gl, cells)
        return not approx
    gl.glPushAttrib(C.GL_EVAL_BIT)
    modes = N._polygon_modes(gl)
    wire = r.display == N.N_OUTLINE_POLY
    if modes is not None or wire:
        gl.glPolygonMode(C.GL_FRONT_AND_BACK, C.GL_LINE if wire else C.GL_FILL)
    mesh_mode = C.GL_LINE if wire else C.GL_FILL
    prim = _prim_command(gl) if FAST else None

    def primitive(type_, uvs):
        if prim is not None:
            prim(type_, np.asarray(uvs, _F))
            return
        gl.glBegin(type_)
        for u, v in uvs:
            gl.glEvalCoord2f(u, v)
        gl.glEnd()

    for pta, ptb, maps, ops in cells:
        for q, pts in maps:
            uo, vo, k = pts.shape
            gl.glMap2f(q.type, float(pta[0]), float(ptb[0]), k * vo, uo, float(pta[1]),
                       float(ptb[1]), k, vo, pts.reshape(-1))
            gl.glEnable(q.type)
        fans: list = []
        for op in ops:
            if op[0] == "prim" and op[1] == C.GL_TRIANGLE_FAN and prim is not None \
                    and BATCH_FANS:
                # consecutive fans as one GL_TRIANGLES command: the fan's triangles
                # (v0, vk, vk+1) in order, the same provoking vertex
                f = op[2]
                fans += [p for k in range(1, len(f) - 1) for p in (f[0], f[k], f[k + 1])]
                continue
            if fans:
                primitive(C.GL_TRIANGLES, fans)
                fans = []
            if op[0] == "grid":
                nu, a, b, nv, c, d = op[1:]
                gl.glMapGrid2d(nu, float(a), float(b), nv, float(c), float(d))
            elif op[0] == "meshrun":
                gl.glEvalMesh2(mesh_mode, op[1], op[2], op[3], op[3] + 1)
            elif op[0] == "mesh":
                gl.glEvalMesh2(mesh_mode, op[1], op[2], op[3], op[4])
            elif op[0] == "prim":
                primitive(op[1], op[2])
            elif op[0] == "tris":
                primitive(C.GL_TRIANGLES, op[1])
            else:
                primitive(C.GL_LINE_STRIP, op[1])
        if fans:
            primitive(C.GL_TRIANGLES, fans)
    gl.glPopAttrib()
    if modes is not None or wire:
        front, back = modes if modes is not None else (C.GL_FILL, C.GL_FILL)
        gl.glPolygonMode(C.GL_FRONT, front)
        gl.glPolygonMode(C.GL_BACK, back)
    return not approx


def mesh_strips(grid, umin, umax, vmin, vmax) -> list:
    """insurfeval.cc mapmesh2f(umin, umax, vmin, vmax) with output_triangles on the
    grid (nu, u0, u1, nv, v0, v1): quad strips of (u, v)."""
    nu, u0, u1, nv, v0, v1 = grid
    u0, u1, v0, v1 = _F(u0), _F(u1), _F(v0), _F(v1)
    du = _F(_F(u1 - u0) / _F(nu))
    dv = _F(_F(v1 - v0) / _F(nv))

    def uat(i):
        return u1 if i == nu else _F(u0 + _F(_F(i) * du))

    def vat(j):
        return v1 if j == nv else _F(v0 + _F(_F(j) * dv))

    strips = []
    if nu >= nv:
        for i in range(umin, umax):
            uvs = []
            for j in range(vmax, vmin - 1, -1):
                uvs += [(uat(i), vat(j)), (uat(i + 1), vat(j))]
            strips.append((C.GL_QUAD_STRIP, uvs))
    else:
        for i in range(vmin, vmax):
            uvs = []
            for j in range(umax, umin - 1, -1):
                uvs += [(uat(j), vat(i + 1)), (uat(j), vat(i))]
            strips.append((C.GL_QUAD_STRIP, uvs))
    return strips


def _callback_cells(r, gl, cells) -> None:
    """GLU_NURBS_TESSELLATOR: the same primitives evaluated by insurfeval.cc's machines."""
    from phong.gl import _nurbs as N

    bpms: list[dict] = []
    for pta, ptb, maps, ops in cells:
        for q, pts in maps:
            kind = N._KIND.get(q.type, 3)
            if not bpms or kind in bpms[-1]["patches"]:
                bpms.append({"patches": {}, "strips": []})
            bpms[-1]["patches"][kind] = (q.ncoords, pta[0], ptb[0], pts.shape[0], pta[1],
                                         ptb[1], pts.shape[1], pts)
            gl.glEnable(q.type)
        grid = None
        for op in ops:
            if op[0] == "grid":
                nu, a, b, nv, c, d = op[1:]
                du, dv = _F(_F(b - a) / _F(nu)), _F(_F(d - c) / _F(nv))
                grid = (a, du, c, dv)
                raw = op[1:]
            elif op[0] == "mesh":
                bpms[-1]["strips"] += mesh_strips(raw, *op[1:])
            elif op[0] == "meshrun":
                a, du, c, dv = grid
                v_top, v_bot = _F(c + _F(_F(op[3]) * dv)), _F(c + _F(_F(op[3] + 1) * dv))
                uvs = []
                for i in range(op[1], op[2] + 1):
                    u = _F(a + _F(_F(i) * du))
                    uvs += [(u, v_top), (u, v_bot)]
                bpms[-1]["strips"].append((C.GL_QUAD_STRIP, uvs))
            elif op[0] == "prim":
                bpms[-1]["strips"].append((op[1], [(_F(u), _F(v)) for u, v in op[2]]))
            elif op[0] == "tris":
                bpms[-1]["strips"].append((C.GL_TRIANGLES, [(_F(u), _F(v)) for u, v in op[1]]))
            else:
                bpms[-1]["strips"].append((C.GL_LINE_STRIP,
                                           [(_F(u), _F(v)) for u, v in op[1]]))
    ev = N._CallbackEvaluator(r)
    for bpm in reversed(bpms):
        ev.evaluate(bpm)


def _install() -> None:
    """Make this module phong.gl._nurbs's trimming (it builds on _nurbs, which does not
    import it back: see _nurbs.TRIM)."""
    import sys

    from phong.gl import _nurbs

    _nurbs.TRIM = sys.modules[__name__]


_install()
