"""libnurbs' monotone decomposition of a trimmed cell (subdivider.cc nonSamplingSplit →
findIrregularS / monosplitInS → findIrregularT / monosplitInT → render → slicer.cc
slice_new), docs/GL-SEMANTICS.md §19.1–19.2.

What follows libGLU 9.0.2:

- the trim loops' arcs: each gluPwlCurve / Bézier arc of a gluNurbsCurve its own arc,
  cut where its (s, t) direction changes (monotonizer.cc monotonize); arc ends are the
  loop's "junctions";
- the cut lines: s breakpoints at the junctions where t turns with the region on the
  reflex side (findIrregularS: a local t extremum with area(a, b, c) < 0, a and c the
  neighbouring arcs' far ends), the pieces left to right, then per piece the t
  breakpoints (findIrregularT, the same with s), bottom to top; the new arcs along a cut
  tessellated as arctess.cc pwl_right / pwl_left / pwl_top / pwl_bottom at the cell's
  step (Subdivider::tessellation's stepsizes), an edge on the cut line kept by the piece
  its interior faces;
- each piece's grid (slice_new: 3 + (int)(Δu / du) u lines, 2 + (int)(Δv / dv) v lines
  over the piece's bounding box, gridWrap's accumulated values) and what is drawn for a
  rectangle of four arcs (triangulateRectGen, exact);
- for other pieces, sampleMonoPoly's grid interval per v line (findLeftGridIndices /
  findRightGridIndices) and the inner blocks drawn as evalRBArray draws them
  (surfgrid(u_min, u_max, n_u − 1, v_max, v_min, n_v − 1), one surfmesh row each).

Approximated (sampleMonoPolyRec's boundary triangulation — sampleCompLeft / Right /
Top / Bot, monoTriangulationRec — is not ported): the band between a piece's boundary
and its inner blocks is triangulated by phong's GLU tessellator, with every grid vertex
of the blocks' outline on it (no T-junctions).
"""

from __future__ import annotations

import numpy as np

from phong.gl import _constants as C

_F = np.float32
APPROX: set = set()     # what the last cells drew approximately (the warning names it)


# --- the loops' arcs -------------------------------------------------------------------


def _direction(a, b):
    ds, dt = b[0] - a[0], b[1] - a[1]
    return (0 if ds == 0 else (1 if ds > 0 else -1), 0 if dt == 0 else (1 if dt > 0 else -1))


def junction_loops(trims, geo_stepsize, starts: list | None = None,
                   curve=None) -> list[list[list]]:
    """The trim loops as [[u, v, junction], ...] (float32 values, the closing point not
    repeated): junction = an arc end (a piece's start, a monotonize cut). ``starts``
    gets each loop's index of its last piece's first point. ``curve(quilt, rational,
    geo_stepsize)`` gives a gluNurbsCurve piece's tessellated Bézier arcs (_nurbs_trim's,
    passed in so that this module does not import it back)."""
    loops = []
    for pieces in trims:
        pts: list = []
        last = 0
        for piece in pieces:
            head = True
            if piece[0] == "pwl":
                segs = [np.asarray(piece[1], _F).reshape(-1, 2)]
            else:
                segs = curve(piece[1], piece[2], geo_stepsize)
            for seg in segs:
                for k, p in enumerate(seg):
                    q = [_F(p[0]), _F(p[1]), k == 0]
                    same = bool(pts) and pts[-1][0] == q[0] and pts[-1][1] == q[1]
                    if head:
                        last, head = len(pts) - 1 if same else len(pts), False
                    if same:
                        pts[-1][2] = pts[-1][2] or q[2]
                        continue
                    pts.append(q)
        if len(pts) > 1 and pts[0][0] == pts[-1][0] and pts[0][1] == pts[-1][1]:
            pts[0][2] = True
            pts.pop()
        if len(pts) >= 3:
            loops.append(_monotone_junctions(pts))
            if starts is not None:
                starts.append(last % len(pts))
    return loops


def outline_strips(trims, geo_stepsize, curve=None) -> list:
    """GLU_OUTLINE_PATCH of one cell (subdivider.cc outline, slicer.cc outline): per loop
    from the arc that ends where its last gluPwlCurve / gluNurbsCurve starts, around by
    prev, each monotone arc a line strip from its head to its tail — as [(u, v), ...]."""
    starts: list = []
    strips = []
    for pts, s in zip(junction_loops(trims, geo_stepsize, starts, curve), starts, strict=True):
        n = len(pts)
        k = s
        while True:
            strip = [(float(pts[k][0]), float(pts[k][1]))]
            k = (k - 1) % n
            strip.append((float(pts[k][0]), float(pts[k][1])))
            while not pts[k][2]:
                k = (k - 1) % n
                strip.append((float(pts[k][0]), float(pts[k][1])))
            strips.append(strip)
            if k == s:
                break
    return strips


def _monotone_junctions(pts):
    """Every vertex where the (s, t) direction pair changes is an arc end."""
    n = len(pts)
    for k in range(n):
        a, b, c = pts[k - 1], pts[k], pts[(k + 1) % n]
        if _direction(a, b) != _direction(b, c):
            b[2] = True
    return pts


# --- cutting a region along a line -----------------------------------------------------


def _side(p, axis, value):
    return 0 if p[axis] == value else (1 if p[axis] > value else -1)


def _cut_point(a, b, axis, value):
    """intersect.cc: the crossing vertex of segment a→b with the line, in float."""
    other = 1 - axis
    ratio = _F(_F(value - a[axis]) / _F(b[axis] - a[axis]))
    x = _F(a[other] + _F(ratio * _F(b[other] - a[other])))
    q = [None, None, True]
    q[axis], q[other] = _F(value), x
    return q


def split_region(loops, axis: int, value, rate_low, rate_high, degenerate=None):
    """Subdivider::split of a region (CCW outer loops, CW holes) at s (axis 0) or t = value:
    (low loops, high loops). The new arcs along the line: pwl at the given rates. With a
    list for degenerate (showingDegenerate), intersect.cc's triangle (v[j], new, v[i])
    of each edge cut between its ends goes there."""
    from phong.gl import _nurbs as N

    value = _F(value)
    chains = {-1: [], 1: []}
    whole = {-1: [], 1: []}
    touches: dict = {-1: [], 1: []}
    for loop in loops:
        pts: list = []
        n = len(loop)
        for k in range(n):
            a, b = loop[k], loop[(k + 1) % n]
            pts.append(list(a))
            sa, sb = _side(a, axis, value), _side(b, axis, value)
            if sa * sb < 0:
                pts.append(_cut_point(a, b, axis, value))
                if len(a) > 3 and a[3]:
                    pts[-1].append(True)              # still the Bézier arc's edge
                if degenerate is not None:
                    degenerate.append([(b[0], b[1]), (pts[-1][0], pts[-1][1]),
                                       (a[0], a[1])])
        m = len(pts)
        sides = []
        for k in range(m):
            a, b = pts[k], pts[(k + 1) % m]
            sa, sb = _side(a, axis, value), _side(b, axis, value)
            if sa < 0 or sb < 0:
                sides.append(-1)
            elif sa > 0 or sb > 0:
                sides.append(1)
            else:
                # on the line: the interior is on the edge's left
                d = b[1 - axis] - a[1 - axis]
                up = d > 0
                sides.append(-1 if (up if axis == 0 else not up) else 1)
        # a vertex on the line with both neighbours off it on one side touches the line:
        # its arcs end there (partition's tailon / headon bins), the loop is cut there
        touch = {k for k in range(m) if _side(pts[k], axis, value) == 0
                 and sides[k - 1] == sides[k]
                 and _side(pts[k - 1], axis, value) == _side(pts[(k + 1) % m], axis, value)
                 != 0}
        for k in touch:
            touches[-sides[k]].append(pts[k][1 - axis])
        breaks = [k for k in range(m) if sides[k] != sides[k - 1] or k in touch]
        if not breaks:
            whole[sides[0]].append(pts)
            continue
        for b0, b1 in zip(breaks, breaks[1:] + [breaks[0] + m], strict=True):
            chain = [pts[k % m] for k in range(b0, b1 + 1)]
            for q in (chain[0], chain[-1]):
                q[2] = True
            chains[sides[b0]].append(chain)
    out = {}
    other = 1 - axis
    for s in (-1, 1):
        res = [list(map(list, lp)) for lp in whole[s]]
        cs = chains[s]
        if cs:
            # closing runs along the line: low side (s < v / t < v) runs upward in t for
            # an s cut (its right side), downward in s for a t cut (its top)
            increasing = (s == -1) if axis == 0 else (s == 1)
            ends = sorted(range(len(cs)), key=lambda i: cs[i][-1][other],
                          reverse=not increasing)
            starts = sorted(range(len(cs)), key=lambda i: cs[i][0][other],
                            reverse=not increasing)
            nxt = {}
            used = set()
            for i in ends:
                e = cs[i][-1][other]
                best = None
                for j in starts:
                    if j in used:
                        continue
                    v = cs[j][0][other]
                    if (v >= e) if increasing else (v <= e):
                        best = j
                        break
                if best is None:
                    raise ValueError("unpaired cut")
                used.add(best)
                nxt[i] = best
            seen = set()
            for i0 in range(len(cs)):
                if i0 in seen:
                    continue
                lp: list = []
                i = i0
                while i not in seen:
                    seen.add(i)
                    lp += [list(q) for q in cs[i][:-1]]
                    a, b = cs[i][-1][other], cs[nxt[i]][0][other]
                    if a != b and rate_low is None:      # a Bézier arc: its ends only
                        q = list(cs[i][-1])[:3] + [True]  # the edge from q is Bézier
                        lp.append(q)
                        # one arc per stretch between the intersection points: a loop
                        # touching the line from the other side ends one there too
                        for x1 in sorted({t for t in touches[s] if min(a, b) < t < max(a, b)},
                                         reverse=not increasing):
                            q = [None, None, True, True]
                            q[axis], q[1 - axis] = value, _F(x1)
                            lp.append(q)
                    elif a != b:
                        rate = rate_low if s == -1 else rate_high
                        fixed = value
                        lp.append(list(cs[i][-1]))
                        # one arc per stretch between the intersection points (a loop
                        # touching the line from the other side ends one there)
                        cuts = sorted({t for t in touches[s] if min(a, b) < t < max(a, b)},
                                      reverse=not increasing)
                        ends_ = [a] + cuts + [b]
                        for x0, x1 in zip(ends_, ends_[1:], strict=False):
                            if increasing:
                                run = N._pwl_increasing(fixed, x0, x1, rate,
                                                        vertical=axis == 0)
                            else:
                                run = N._pwl_decreasing(fixed, x0, x1, rate,
                                                        vertical=axis == 0)
                            lp += [[_F(p[0]), _F(p[1]), False] for p in run[1:-1]]
                            if x1 != b:
                                q = [None, None, True]
                                q[axis], q[1 - axis] = value, _F(x1)
                                lp.append(q)
                    else:
                        lp.append(list(cs[i][-1]))
                        lp.pop()
                    i = nxt[i]
                # drop repeated points
                clean = []
                for q in lp:
                    if clean and clean[-1][0] == q[0] and clean[-1][1] == q[1]:
                        clean[-1][2] = clean[-1][2] or q[2]
                        continue
                    clean.append(q)
                if len(clean) > 1 and clean[0][:2] == clean[-1][:2]:
                    clean[0][2] = clean[0][2] or clean[-1][2]
                    clean.pop()
                if len(clean) >= 3:
                    res.append(clean)
        out[s] = res
    return out[-1], out[1]


def _area2(a, b, c):
    return (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])


def irregular(loops, axis: int) -> list:
    """findIrregularS (axis 0: the s of each t extremum turning clockwise, area(a, b, c)
    < 0 with a, c the neighbouring arcs' far ends) / findIrregularT (axis 1: the t of
    each s extremum next to an arc parallel to s, not a ccw turn)."""
    out = set()
    for lp in loops:
        js = [k for k, q in enumerate(lp) if q[2]]
        if len(js) < 2:
            continue
        n = len(lp)
        for m, k in enumerate(js):
            a, b, c = lp[js[m - 1]], lp[k], lp[js[(m + 1) % len(js)]]
            if axis == 0:
                if b[1] == a[1] and b[1] == c[1]:
                    continue
                if (b[1] <= a[1] and b[1] <= c[1]) or (b[1] >= a[1] and b[1] >= c[1]):
                    if a[0] == c[0] and a[1] == c[1]:
                        c = lp[(k + 1) % n]
                    if _area2(a, b, c) < 0:
                        out.add(float(b[0]))
            else:
                if b[0] == a[0] and b[0] == c[0]:
                    continue
                if (b[0] <= a[0] and b[0] <= c[0]) or (b[0] >= a[0] and b[0] >= c[0]):
                    if a[1] != b[1] and b[1] != c[1]:
                        continue
                    if _area2(lp[k - 1], b, lp[(k + 1) % n]) < 0:
                        out.add(float(b[1]))
    return sorted(out)


def monotone_pieces(loops, s_rate, t_rate) -> list:
    """monosplitInS then (per s piece) monosplitInT, both recursive on the middle
    breakpoint as subdivider.cc runs them: [("degenerate", triangle) | ("piece", loop)]
    in libGLU's order. A split's degenerate triangles come in the order of their
    crossings along the line, reversed in a bin that is the high side of a split (the
    bins are stacks: measured, docs/GL-SEMANTICS.md §19.1–19.2)."""
    out: list = []

    def split(region, axis, pts, start, end, rev):
        if not region:
            return
        if start != end:
            i = start + (end - start) // 2
            deg: list = []
            rate = t_rate if axis == 0 else s_rate
            low, high = split_region(region, axis, pts[i], rate, rate, deg)
            deg.sort(key=lambda d: d[1][1 - axis], reverse=rev)
            out.extend(("degenerate", d) for d in deg)
            split(low, axis, pts, start, i, rev)
            split(high, axis, pts, i + 1, end, not rev)
        elif axis == 0:
            tp = irregular(region, 1)
            split(region, 1, tp, 0, len(tp), rev)
        else:
            for lp in sorted(region, key=lambda lp: -min(q[1] for q in lp)):
                out.append(("piece", lp))

    sp = irregular(loops, 0)
    split(loops, 0, sp, 0, len(sp), False)
    return out


# --- one piece -------------------------------------------------------------------------


class _OpsSink:
    """_nurbs._slice_rect's backend calls as _nurbs_trim drawing ops."""

    def __init__(self) -> None:
        self.ops: list = []

    def begin(self, type_) -> None:
        self.ops.append(["prim", type_, []])

    def coord(self, u, v) -> None:
        self.ops[-1][2].append((_F(u), _F(v)))

    def end(self) -> None:
        pass

    def surfgrid(self, u0, u1, nu, v0, v1, nv) -> None:
        self.ops.append(("grid", nu, _F(u0), _F(u1), nv, _F(v0), _F(v1)))

    def surfmesh(self, nu, nv) -> None:
        self.ops.append(("mesh", 0, nu, 0, nv))


def _rect_sides(lp):
    """(bottom, right, top, left) point lists if the loop is 4 axis-aligned arcs."""
    js = [k for k, q in enumerate(lp) if q[2]]
    if len(js) != 4:
        return None
    arcs = []
    n = len(lp)
    for i, k in enumerate(js):
        e = js[(i + 1) % 4]
        seg = [lp[k]]
        m = k
        while m != e:
            m = (m + 1) % n
            seg.append(lp[m])
        arcs.append([(q[0], q[1]) for q in seg])
    for a in arcs:
        if not (a[0][0] == a[-1][0] or a[0][1] == a[-1][1]):
            return None
    # the bottom: horizontal, lowest t, going +s
    for r in range(4):
        b = arcs[r]
        if b[0][1] == b[-1][1] and b[-1][0] > b[0][0]:
            arcs = arcs[r:] + arcs[:r]
            break
    else:
        return None
    bottom, right, top, left = arcs
    if not (right[0][0] == right[-1][0] and top[0][1] == top[-1][1]
            and left[0][0] == left[-1][0]):
        return None
    if not (all(p[1] == bottom[0][1] for p in bottom) and all(p[0] == right[0][0] for p in right)
            and all(p[1] == top[0][1] for p in top) and all(p[0] == left[0][0] for p in left)):
        return None
    return bottom, right, top, left


def _grid_values(n, lo, hi):
    """gridWrap: lo + accumulated (hi − lo) / (n − 1), the last one hi."""
    d = _F(_F(hi - lo) / _F(n - 1))
    vals, x = [], _F(lo)
    for _ in range(n):
        vals.append(x)
        x = _F(x + d)
    vals[-1] = _F(hi)
    return vals


def piece_ops(lp, du, dv, ulinear=False, vlinear=False) -> list:
    """slicer.cc slice_new for one piece: drawing ops (see _nurbs_trim.trim_cell)."""
    from phong.gl import _nurbs as N

    js = [q for q in lp if q[2]] or lp[:1]
    umin = min(q[0] for q in js)
    umax = max(q[0] for q in js)
    vmin = min(q[1] for q in js)
    vmax = max(q[1] for q in js)
    if umax == umin:
        return []
    mydu, mydv = _F(abs(du)), _F(abs(dv))
    nul = 2 if mydu > _F(umax - umin) else 3 + int(_F(_F(umax - umin) / mydu))
    nvl = 2 if mydv >= _F(vmax - vmin) else 2 + int(_F(_F(vmax - vmin) / mydv))
    sides = _rect_sides(lp)
    if sides is not None:
        sink = _OpsSink()
        N._slice_rect(sink, sides, du, dv, ulinear, vlinear)
        return [tuple(o) if o[0] != "prim" else ("prim", o[1], o[2]) for o in sink.ops]
    poly = [(q[0], q[1]) for q in lp]
    ops: list = []
    fans: list = []
    if (nul <= 2 or nvl <= 2) and ulinear:
        mono_triangulation(poly, fans)        # monoTriangulationFunBackend, compV2InY
        return [("prim", C.GL_TRIANGLE_FAN, f) for f in fans]
    if not ulinear and not vlinear and nul == 2 and nvl > 2:
        mono_triangulation(poly, fans)
        return [("prim", C.GL_TRIANGLE_FAN, f) for f in fans]
    if nul > 2 and nvl > 2:
        uvals = _grid_values(nul, umin, umax)
        vvals = _grid_values(nvl, vmin, vmax)
        lines = _grid_lines(lp, uvals, vvals, umin, umax, vmin, vmax)
        rows: list = []
        _mono_poly(poly, lines, uvals, vvals, fans, rows)
        ops = [("prim", C.GL_TRIANGLE_FAN, f) for f in fans]
        if rows:
            ops.append(("grid", nul - 1, _F(umin), _F(umax), nvl - 1, _F(vmax), _F(vmin)))
            ops += [("mesh", lo_, hi_, nvl - 1 - i, nvl - i) for i, lo_, hi_ in rows
                    if hi_ >= lo_]
        return ops
    if not one_row(lp, fans, ulinear, vlinear):
        mono_gen_opt(poly, fans)              # the general path: no line inside
    return [("prim", C.GL_TRIANGLE_FAN, f) for f in fans]


# --- monoTriangulation.cc: the reflex chain and the two-chain sweep ---------------------


def _area(a, b, c):
    """polyUtil.cc area(A, B, C) in float."""
    bx, by = _F(b[0] - a[0]), _F(b[1] - a[1])
    cx, cy = _F(c[0] - a[0]), _F(c[1] - a[1])
    return _F(_F(bx * cy) - _F(cx * by))


def _cmp_y(a, b) -> int:
    """directedLine.cc compV2InY: v first, then u."""
    if a[1] < b[1] or (a[1] == b[1] and a[0] < b[0]):
        return -1
    if a[1] == b[1] and a[0] == b[0]:
        return 0
    return 1


class _Reflex:
    """monoTriangulation.cc reflexChain: the queue of reflex vertices, fans out."""

    def __init__(self, increasing: bool, out: list) -> None:
        self.q: list = []
        self.inc = increasing
        self.out = out

    def process(self, v) -> None:
        q = self.q
        if len(q) <= 1:
            q.append(v)
            return
        j = len(q) - 1
        i = j
        while i >= 1:
            if (_area(q[i - 1], q[i], v) if self.inc else _area(v, q[i], q[i - 1])) <= 0:
                break
            i -= 1
        if i < j:
            self.out.append([v] + (q[i:j + 1] if self.inc else q[i:j + 1][::-1]))
        del q[i + 1:]
        q.append(v)

    def fan(self, v) -> None:
        self.out.append([v] + (self.q if self.inc else self.q[::-1]))


def _cmp_x(a, b) -> int:
    """directedLine.cc compV2InX: u first, then v."""
    if a[0] < b[0] or (a[0] == b[0] and a[1] < b[1]):
        return -1
    if a[0] == b[0] and a[1] == b[1]:
        return 0
    return 1


def mono_rec(top, bot, inc, dec, out: list, cmp=None) -> None:
    """monoTriangulationRec(Fun): top / bottom vertex, the increasing chain (the loop's
    next order) and the decreasing one (prev order), both top to bottom in the order of
    cmp (compV2InY by default); fans into out."""
    _cmp_y = cmp or globals()["_cmp_y"]
    ic = dc = 0
    while True:
        if ic >= len(inc) or dc >= len(dec):
            r = _Reflex(dc >= len(dec), out)
            r.process(top)
            for x in (inc[ic:] if dc >= len(dec) else dec[dc:]):
                r.process(x)
            r.process(bot)
            return
        if _cmp_y(inc[ic], dec[dc]) <= 0:
            r = _Reflex(False, out)
            r.process(top)
            i = dc
            while i < len(dec) and _cmp_y(inc[ic], dec[i]) <= 0:
                r.process(dec[i])
                i += 1
            r.fan(inc[ic])
            top, dc = dec[i - 1], i
        else:
            r = _Reflex(True, out)
            r.process(top)
            i = ic
            while i < len(inc) and _cmp_y(inc[i], dec[dc]) > 0:
                r.process(inc[i])
                i += 1
            r.fan(dec[dc])
            top, ic = inc[i - 1], i


def _cusps_x(poly) -> list:
    """partitionX.cc findInteriorCuspsX: isCuspX (the vertex ≥ or ≤ both neighbours in
    compV2InX) and isReflexX (10·(B − A) × 10·(C − A) < −1e-6 in float)."""
    n, out = len(poly), []
    for k in range(n):
        p, t, q = poly[k - 1], poly[k], poly[(k + 1) % n]
        a, b = _cmp_x(t, p), _cmp_x(t, q)
        if not ((a != -1 and b != -1) or (a != 1 and b != 1)):
            continue
        bx, by = _F(10 * _F(t[0] - p[0])), _F(10 * _F(t[1] - p[1]))
        cx, cy = _F(10 * _F(q[0] - p[0])), _F(10 * _F(q[1] - p[1]))
        if _F(_F(bx * cy) - _F(cx * by)) < _F(-1.0e-6):
            out.append(k)
    return out


def mono_gen_opt(poly, out: list, opt: bool = False) -> None:
    """monoTriangulationRecGenOpt (opt: monoTriangulationOpt) of a counterclockwise
    polygon: no interior u cusp: the u sweep (monoTriangulationFun, compV2InX); one: the
    diagonal to the first vertex past it in u (findDiagonal_singleCuspX,
    connectDiagonal_2slines), both halves by the u sweep; more: monoTriangulationOpt's v
    sweep, monoTriangulationRecGenOpt's monoPolyPart pieces each by the u sweep."""
    clean: list = []
    for p in poly:
        if not clean or clean[-1] != p:
            clean.append(p)
    while len(clean) > 1 and clean[0] == clean[-1]:
        clean.pop()
    n = len(clean)
    if n < 3:
        return
    cusps = _cusps_x(clean)
    if not cusps:
        mono_triangulation(clean, out, _cmp_x)
        return
    if len(cusps) == 1:
        k = cusps[0]
        t = clean[k]
        want = 1 if _cmp_x(t, clean[(k + 1) % n]) == -1 else -1
        m = next((j % n for j in range(k + 1, k + n) if _cmp_x(t, clean[j % n]) == want),
                 None)
        if m is None:
            mono_triangulation(clean, out, _cmp_x)
            return
        p1 = [clean[m]] + [clean[j % n] for j in range(k, k + (m - k) % n)]
        p2 = [clean[k]] + [clean[j % n] for j in range(m, m + (k - m) % n)]
        mono_triangulation(p1, out, _cmp_x)
        mono_triangulation(p2, out, _cmp_x)
        return
    if opt:   # monoTriangulationOpt: the v sweep
        mono_triangulation(clean, out, _cmp_y)
        return
    for part in mono_poly_part(clean):   # monoTriangulationRecGenOpt
        mono_triangulation(part, out, _cmp_x)


def mono_poly_part(poly) -> list:
    """monoPolyPart.cc (Zicheng Liu's linear partition): a v-monotone counterclockwise
    polygon (vertex list from its head) cut by diagonals into u-monotone ones, in libGLU's
    list order (each cut-off upper part prepended, the last remainder first). The
    directedLines are nodes of a doubly linked ring; connectDiagonal_2slines(v1, v2) adds
    dec (v2 → v1, before v1) and inc (v1 → v2, before v2) and returns (dec, inc)."""
    n = len(poly)
    if n <= 3:
        return [poly]
    pt = list(poly)
    nxt = [(i + 1) % n for i in range(n)]
    prv = [(i - 1) % n for i in range(n)]

    def cmp_y(a, b):
        return _cmp_y(pt[a], pt[b])

    def u_max(v):
        return _cmp_x(pt[prv[v]], pt[v]) == -1 and _cmp_x(pt[nxt[v]], pt[v]) == -1

    def u_min(v):
        return _cmp_x(pt[prv[v]], pt[v]) == 1 and _cmp_x(pt[nxt[v]], pt[v]) == 1

    def connect(v1, v2):
        dec, inc = len(pt), len(pt) + 1
        pt.extend([pt[v2], pt[v1]])
        p1, p2 = prv[v1], prv[v2]
        nxt.extend([v1, v2])
        prv.extend([p2, p1])
        nxt[p2], prv[v1] = dec, dec
        nxt[p1], prv[v2] = inc, inc
        return dec, inc

    def ring(v):
        out, k = [pt[v]], nxt[v]
        while k != v:
            out.append(pt[k])
            k = nxt[k]
        return out

    top = bot = 0
    k = nxt[0]
    while k != 0:
        if cmp_y(top, k) < 0:
            top = k
        if cmp_y(bot, k) > 0:
            bot = k
        k = nxt[k]
    a, c = None, top
    k = nxt[top]
    while k != bot:
        if pt[k][0] < pt[c][0]:
            c = k
        if u_max(k):
            a = k
            break
        k = nxt[k]
    if a is None:
        a = bot
        if pt[a][0] < pt[c][0]:
            c = a
    b, d = None, top
    k = prv[top]
    while k != bot:
        if pt[k][0] > pt[d][0]:
            d = k
        if u_min(k):
            b = k
            break
        k = prv[k]
    if b is None:
        b = bot
        if pt[b][0] > pt[d][0]:
            d = b
    if pt[c][0] >= pt[d][0]:
        return [poly]
    k = top
    while cmp_y(k, b) == 1:
        k = nxt[k]
    g = prv[k]
    k = top
    while cmp_y(k, a) == 1:
        k = prv[k]
    h = nxt[k]
    ret: list = []
    current = 0
    for _ in range(4 * n):
        if a == bot and b == bot:
            return [ring(current)] + ret
        if cmp_y(a, b) == 1:   # A above B: connect A to E, output the part ECA
            e, k = None, c
            while k != d:
                if pt[k][0] >= pt[a][0]:
                    e = k
                    break
                k = prv[k]
            if e is None:
                e = d
            if pt[e][0] > pt[h][0]:
                e = h
            p1, p2 = connect(a, e)
            ret.insert(0, ring(p2))
            current = p1
            if e == d:
                d = p1
            if e == h:
                h = p1
            if pt[g][1] >= pt[a][1]:
                g = a
            c, k = a, nxt[a]
            while k != bot:
                if pt[k][0] < pt[c][0]:
                    c = k
                if u_max(k):
                    a = k
                    break
                k = nxt[k]
            if k == bot:
                a = bot
                if pt[bot][0] < pt[c][0]:
                    c = bot
            if a == bot:
                h = bot
            else:
                k = h
                while cmp_y(k, a) == 1:
                    k = prv[k]
                h = nxt[k]
        else:                  # A below B: connect F to B
            f, k = None, d
            while k != c:
                if pt[k][0] <= pt[b][0]:
                    f = k
                    break
                k = nxt[k]
            if f is None:
                f = c
            if pt[f][0] < pt[g][0]:
                f = g
            p1, p2 = connect(f, b)
            ret.insert(0, ring(p2))
            current = p1
            b = p1
            if pt[h][1] >= pt[b][1]:
                h = p1
            d, k = b, prv[b]
            while k != bot:
                if pt[k][0] > pt[d][0]:
                    d = k
                if u_min(k):
                    b = k
                    break
                k = prv[k]
            if k == bot:
                b = bot
                if pt[bot][0] > pt[d][0]:
                    d = bot
            if b == bot:
                g = bot
            else:
                k = g
                while cmp_y(k, b) == 1:
                    k = nxt[k]
                g = prv[k]
    raise ValueError("monoPolyPart did not finish")


def mono_triangulation(poly, out: list, cmp=None) -> None:
    """monoTriangulation(Fun) of a counterclockwise polygon monotone in cmp's order."""
    cmp = cmp or _cmp_y
    clean: list = []
    for p in poly:
        if not clean or clean[-1] != p:
            clean.append(p)
    while len(clean) > 1 and clean[0] == clean[-1]:
        clean.pop()
    n = len(clean)
    if n < 3:
        return
    top = bot = 0
    for k in range(1, n):
        if cmp(clean[top], clean[k]) < 0:
            top = k
        if cmp(clean[bot], clean[k]) > 0:
            bot = k
    inc = [clean[(top + k) % n] for k in range(1, (bot - top) % n)]
    dec = [clean[(top - k) % n] for k in range(1, (top - bot) % n)]
    if inc or dec:
        mono_rec(clean[top], clean[bot], inc, dec, out, cmp)


def _ccw(fan):
    """A fan of this port's own making, counterclockwise (libGLU's are)."""
    if len(fan) >= 3 and _area(fan[0], fan[1], fan[2]) < 0:
        return [fan[0]] + fan[1:][::-1]
    return fan


def _mono2(top, bot, chain, increasing: bool, out: list) -> None:
    """monoTriangulation2: one chain (top to bottom) between two vertices."""
    if not chain:
        return
    if len(chain) == 1:
        out.append([chain[0], bot, top] if increasing else [chain[0], top, bot])
        return
    if increasing and bot[1] == chain[-1][1]:
        out.append([bot, chain[-2], chain[-1]])
        _mono2(top, bot, chain[:-1], increasing, out)
        return
    if not increasing and top[1] == chain[0][1]:
        out.append([top, chain[1], chain[0]])
        _mono2(top, bot, chain[1:], increasing, out)
        return
    r = _Reflex(increasing, out)
    r.process(top)
    for x in chain:
        r.process(x)
    r.process(bot)


def _fan_with_point(uvals, vvals, i, lo_, hi_, vert, out: list) -> None:
    """gridWrap::outputFanWithPoint: vert and the grid points lo_..hi_ of line i."""
    if lo_ >= hi_:
        return
    js = range(lo_, hi_ + 1) if vert[1] > vvals[i] else range(hi_, lo_ - 1, -1)
    out.append([vert] + [(uvals[j], vvals[i]) for j in js])


def _seg_cross(a, b, c, d) -> bool:
    """DBG_edgesIntersectGen: area(A, B, C)·area(A, B, D) < 0 and area(C, D, A)·area(C, D,
    B) < 0, polyUtil's area and the products in float."""
    return (_F(_area(a, b, c) * _area(a, b, d)) < 0
            and _F(_area(c, d, a) * _area(c, d, b)) < 0)


def _hits(chain, a, b) -> bool:
    """DBG_intersectChain: the segment a–b crosses an edge of the chain — its loop runs
    i = start … end − 2, so the chain's last edge is never tested (libGLU's, measured)."""
    return any(_seg_cross(p, q, a, b) for p, q in zip(chain, chain[1:-1], strict=False))


def _up_corners(top, L, R, v, uleft, uright):
    """findUpCorners: (left where, index, right where, index); 0 left chain, 1 the top,
    2 right chain."""
    def first_above_equal(ch):
        if not ch or ch[0][1] < v:
            return -1
        for i, p in enumerate(ch):
            if p[1] <= v:
                return i if p[1] == v else i - 1
        return len(ch) - 1

    i1, i2 = first_above_equal(L), first_above_equal(R)
    if i2 >= 0 and R[i2][1] == v:
        while i2 + 1 < len(R) and R[i2 + 1][1] == v:
            i2 += 1
    gl, gr = (uleft, v), (uright, v)
    if i1 < 0 and i2 < 0:
        return 1, 0, 1, 0
    if i1 < 0:
        t = min(range(i2 + 1), key=lambda k: (R[k][0], -k))
        if _hits(R, gl, top):
            return 2, i2, 2, i2
        return (1, 0, 2, i2) if top[0] < R[t][0] else (2, t, 2, i2)
    if i2 < 0:
        t = max(range(i1 + 1), key=lambda k: (L[k][0], -k))
        if _hits(L, gr, top):
            return 0, i1, 0, i1
        return (0, i1, 1, 0) if top[0] > L[t][0] else (0, i1, 0, t)
    if L[i1][1] <= R[i2][1]:
        t = i1
        for k in range(i1 - 1, -1, -1):
            if L[k][1] > R[i2][1]:
                break
            if L[k][0] > L[t][0]:
                t = k
        if _hits(L, gr, R[i2]):
            return 0, i1, 0, i1
        if L[t][0] >= R[i2][0] or L[t][0] >= uright:
            return 0, i1, 0, t
        return 0, i1, 2, i2
    t = i2
    for k in range(i2 - 1, -1, -1):
        if R[k][1] > L[i1][1]:
            break
        if R[k][0] < R[t][0]:
            t = k
    if _hits(R, gl, L[i1]):
        return 2, i2, 2, i2
    if R[t][0] <= L[i1][0] or R[t][0] <= uleft:
        return 2, t, 2, i2
    return 0, i1, 2, i2


def _down_corners(bot, L, R, v, uleft, uright):
    """findDownCorners (the same encoding, 1 = the bottom vertex)."""
    def below(ch):
        if not ch or ch[-1][1] > v:
            return len(ch)
        i = len(ch) - 1
        while i >= 0 and ch[i][1] <= v:
            i -= 1
        return i + 1

    i1, i2 = below(L), below(R)
    if i2 < len(R) and R[i2][1] == v:
        while i2 + 1 < len(R) and R[i2 + 1][1] == v:
            i2 += 1
    gl, gr = (uleft, v), (uright, v)
    nl, nr = len(L), len(R)
    if i1 >= nl and i2 >= nr:
        return 1, 0, 1, 0
    if i1 >= nl:
        t = i2
        for k in range(i2 + 1, nr):
            if R[k][0] < R[t][0]:
                t = k
        if _hits(R, gl, bot):
            return 2, i2, 2, i2
        return (1, 0, 2, i2) if bot[0] < R[t][0] else (2, t, 2, i2)
    if i2 >= nr:
        t = next((k for k in range(i1, nl) if L[k][1] < v), None)
        if t is None:
            return 0, i1, 1, 0
        for k in range(t, nl):
            if L[k][0] > L[t][0]:
                t = k
        if _hits(L, gr, bot):
            return 0, i1, 0, i1
        return (0, i1, 1, 0) if bot[0] > L[t][0] else (0, i1, 0, t)
    if L[i1][1] >= R[i2][1]:
        t = i1
        for k in range(i1 + 1, nl):
            if L[k][1] < R[i2][1]:
                break
            if L[k][0] > L[t][0]:
                t = k
        if _hits(L, gr, R[i2]):
            return 0, i1, 0, i1
        if L[t][0] >= R[i2][0] or L[t][0] >= uright:
            return 0, i1, 0, t
        return 0, i1, 2, i2
    t = i2
    for k in range(i2 + 1, nr):
        if R[k][1] < L[i1][1]:
            break
        if R[k][0] < R[t][0]:
            t = k
    if _hits(R, gl, L[i1]):
        return 2, i2, 2, i2
    if R[t][0] <= L[i1][0] or R[t][0] <= uleft:
        return 2, t, 2, i2
    return 0, i1, 2, i2


class _Chain:
    """gridBoundaryChain over the grid lines i1 (k = 0) down to i2: per line the left or
    right grid point (ulineIndices), the inner index, its vertex."""

    def __init__(self, lines, side: int, i1: int, i2: int, uvals, vvals) -> None:
        self.first = i1
        self.n = i1 - i2 + 1
        self.uvals, self.vvals = uvals, vvals
        self.ul = [lines[i1 - k][side] for k in range(self.n)]
        self.inner = [lines[i1 - k][2 + side] for k in range(self.n)]

    def v(self, k):
        return self.vvals[self.first - k]

    def vert(self, k):
        return (self.uvals[self.ul[k]], self.v(k))

    def lookfor(self, v, i1, i2) -> int:
        while i1 < i2 - 1:
            mid = (i1 + i2) // 2
            if v > self.v(mid):
                i2 = mid
            else:
                i1 = mid
        return i1

    def left_end_fan(self, k, out) -> None:
        a, b = self.ul[k], self.ul[k - 1]
        if a < b:
            out.append([self.vert(k - 1)] + [(self.uvals[j], self.v(k))
                                              for j in range(a, b + 1)])
        elif a > b:
            out.append([self.vert(k)] + [(self.uvals[j], self.v(k - 1))
                                          for j in range(a, b - 1, -1)])

    def right_end_fan(self, k, out) -> None:
        a, b = self.ul[k], self.ul[k - 1]
        if a > b:
            out.append([self.vert(k - 1)] + [(self.uvals[j], self.v(k))
                                              for j in range(b, a + 1)])
        elif a < b:
            out.append([self.vert(k)] + [(self.uvals[j], self.v(k - 1))
                                          for j in range(b, a - 1, -1)])


def _below_gen(ch, v, start, end) -> int:
    """vertexArray::findIndexBelowGen."""
    if start > end or ch[end][1] > v:
        return end + 1
    i = end - 1
    while i >= start and not ch[i][1] > v:
        i -= 1
    return i + 1


def _above_gen(ch, v, start, end) -> int:
    """vertexArray::findIndexAboveGen."""
    if start > end or ch[start][1] < v:
        return start - 1
    i = start + 1
    while i <= end and not ch[i][1] < v:
        i += 1
    return i - 1


def _mid(ch, begin, end, vup, vbelow) -> bool:
    """checkMiddle: a chain vertex strictly between the two grid lines."""
    return any(vbelow < ch[i][1] < vup for i in range(begin, end + 1))


def _left_region_gen(top, bot, L, la, lb, g: _Chain, k1, k2, R, ru0, ru1, rd0, rd1, out):
    """sampleLeftSingleTrimEdgeRegionGen."""
    arr = [R[i] for i in range(ru0, ru1 + 1)] + [g.vert(k1)]
    for k in range(k1 + 1, k2 + 1):
        arr.append(g.vert(k))
        g.left_end_fan(k, out)
    arr += [R[i] for i in range(rd0, rd1 + 1)]
    mono_rec(top, bot, L[la:lb + 1] if lb >= la else [], arr, out)


def _right_region_gen(top, bot, R, ra, rb, g: _Chain, k1, k2, L, lu0, lu1, ld0, ld1, out):
    """sampleRightSingleTrimEdgeRegionGen."""
    arr = [L[i] for i in range(lu0, lu1 + 1)] + [g.vert(k1)]
    for k in range(k1 + 1, k2 + 1):
        arr.append(g.vert(k))
        g.right_end_fan(k, out)
    arr += [L[i] for i in range(ld0, ld1 + 1)]
    mono_rec(top, bot, arr, R[ra:rb + 1] if rb >= ra else [], out)


def _left_one_step(L, b, e, g: _Chain, k, out) -> None:
    """sampleLeftOneGridStep (the middle case by monoTriangulationOpt)."""
    if not _mid(L, b, e, g.v(k), g.v(k + 1)):
        g.left_end_fan(k + 1, out)
        _mono2(g.vert(k), g.vert(k + 1), L[b:e + 1], True, out)
        return
    uv = g.uvals
    inner, upper, lower = g.inner[k + 1], g.ul[k], g.ul[k + 1]
    uv_, lv = g.v(k), g.v(k + 1)
    poly = [(uv[i], uv_) for i in range(inner, upper - 1, -1)]
    poly += L[b:e + 1]
    poly += [(uv[i], lv) for i in range(lower, inner + 1)]
    mono_gen_opt(poly, out, opt=True)


def _right_one_step(R, b, e, g: _Chain, k, out) -> None:
    """sampleRightOneGridStep."""
    if not _mid(R, b, e, g.v(k), g.v(k + 1)):
        g.right_end_fan(k + 1, out)
        _mono2(g.vert(k), g.vert(k + 1), R[b:e + 1], False, out)
        return
    uv = g.uvals
    inner, upper, lower = g.inner[k + 1], g.ul[k], g.ul[k + 1]
    uv_, lv = g.v(k), g.v(k + 1)
    poly = [(uv[i], uv_) for i in range(upper, inner - 1, -1)]
    poly += [(uv[i], lv) for i in range(inner, lower + 1)]
    poly += R[b:e + 1][::-1]
    mono_gen_opt(poly, out, opt=True)


def _left_edge_region(upper, lower, g: _Chain, k1, k2, out) -> None:
    """sampleLeftSingleTrimEdgeRegion."""
    arr = [g.vert(k1)]
    for k in range(k1 + 1, k2 + 1):
        arr.append(g.vert(k))
        g.left_end_fan(k, out)
    _mono2(upper, lower, arr, False, out)


def _right_edge_region(upper, lower, g: _Chain, k1, k2, out) -> None:
    """sampleRightSingleTrimEdgeRegion."""
    arr = [g.vert(k1)]
    for k in range(k1 + 1, k2 + 1):
        arr.append(g.vert(k))
        g.right_end_fan(k, out)
    _mono2(upper, lower, arr, True, out)


def _left_strip_f(L, top, bot, g: _Chain, k1, k2, out) -> None:
    """sampleLeftStripRecF."""
    while top <= bot and k1 < k2:
        second = g.v(k1 + 1)
        i = top
        while i <= bot and L[i][1] > second:
            i += 1
        if i > bot or L[i][1] < second:
            i -= 1
        _left_one_step(L, top, i, g, k1, out)
        if L[i][1] == second:
            top, k1 = i, k1 + 1
            continue
        if i >= bot:
            return
        up, lo = L[i], L[i + 1]
        k = k1 + 1
        while k <= k2 and g.v(k) >= lo[1]:
            k += 1
        k -= 1
        _left_edge_region(up, lo, g, k1 + 1, k, out)
        top, k1 = i + 1, k


def _right_strip_f(R, top, bot, g: _Chain, k1, k2, out) -> None:
    """sampleRightStripRecF."""
    while top <= bot and k1 < k2:
        second = g.v(k1 + 1)
        i = top
        while i <= bot and R[i][1] >= second:
            i += 1
        i -= 1
        _right_one_step(R, top, i, g, k1, out)
        if R[i][1] == second:
            top, k1 = i, k1 + 1
            continue
        if i >= bot:
            return
        up, lo = R[i], R[i + 1]
        k = k1 + 1
        while k <= k2 and g.v(k) > lo[1]:
            k += 1
        k -= 1
        _right_edge_region(up, lo, g, k1 + 1, k, out)
        top, k1 = i + 1, k


def _comp_left(T, B, L, R, gl: _Chain, k2, corners, out) -> None:
    """sampleCompLeft."""
    ulw, uli, _, _, dlw, dli, _, _ = corners
    le, re = len(L) - 1, len(R) - 1
    m1 = _below_gen(L, gl.v(0), 0, le)
    m2 = -1
    if m1 <= le and k2 > 0 and L[m1][1] >= gl.v(k2):
        m2 = _above_gen(L, gl.v(k2), m1, le)
        g1 = gl.lookfor(L[m1][1], 0, k2)
        g2 = 1 + gl.lookfor(L[m2][1], g1, k2)
    if ulw == 0:
        ctop, cls, cru = L[uli], uli + 1, -1
    elif ulw == 1:
        ctop, cls, cru = T, 0, -1
    else:
        ctop, cls, cru = T, 0, uli
    if dlw == 0:
        cbot, cle, crd = L[dli], dli - 1, re + 1
    elif dlw == 1:
        cbot, cle, crd = B, le, re + 1
    else:
        cbot, cle, crd = B, le, dli
    if m2 >= 0:
        _left_region_gen(ctop, L[m1], L, cls, m1 - 1, gl, 0, g1, R, 0, cru, 0, -1, out)
        _left_region_gen(L[m2], cbot, L, m2 + 1, cle, gl, g2, k2, R, 0, -1, crd, re, out)
        _left_strip_f(L, m1, m2, gl, g1, g2, out)
    else:
        _left_region_gen(ctop, cbot, L, cls, cle, gl, 0, k2, R, 0, cru, crd, re, out)


def _comp_right(T, B, L, R, gr: _Chain, k2, corners, out) -> None:
    """sampleCompRight."""
    _, _, urw, uri, _, _, drw, dri = corners
    le, re = len(L) - 1, len(R) - 1
    m1 = _below_gen(R, gr.v(0), 0, re)
    m2 = -1
    if m1 <= re and k2 > 0 and R[m1][1] >= gr.v(k2):
        m2 = _above_gen(R, gr.v(k2), m1, re)
        t = R[m1][1]
        if gr.v(0) == t:
            g1 = 0
        else:
            g1 = 0
            while gr.v(g1) > t:
                g1 += 1
            g1 -= 1
        t = R[m2][1]
        g2 = g1 + 1
        while g2 <= k2 and not gr.v(g2) <= t:
            g2 += 1
    if urw == 2:
        ctop, crs, clu = R[uri], uri + 1, -1
    elif urw == 1:
        ctop, crs, clu = T, 0, -1
    else:
        ctop, crs, clu = T, 0, uri
    if drw == 2:
        cbot, cre, cld = R[dri], dri - 1, le + 1
    elif drw == 1:
        cbot, cre, cld = B, re, le + 1
    else:
        cbot, cre, cld = B, re, dri
    if m2 >= 0:
        _right_region_gen(ctop, R[m1], R, crs, m1 - 1, gr, 0, g1, L, 0, clu, 0, -1, out)
        _right_region_gen(R[m2], cbot, R, m2 + 1, cre, gr, g2, k2, L, 0, -1, cld, le, out)
        _right_strip_f(R, m1, m2, gr, g1, g2, out)
    else:
        _right_region_gen(ctop, cbot, R, crs, cre, gr, 0, k2, L, 0, clu, cld, le, out)


def _band_ops(T, B, L, R, lines, index1, index2, uvals, vvals):
    """sampleConnectedComp: sampleCompLeft, sampleCompRight, sampleCompTop,
    sampleCompBot (the strip-of-fans cases of sampleTop/Bot…WithGridLine by their
    Simple case: not ported), then the block."""
    gl = _Chain(lines, 0, index1, index2, uvals, vvals)
    gr = _Chain(lines, 1, index1, index2, uvals, vvals)
    k2 = index1 - index2

    def g(j, i):
        return (uvals[j], vvals[i])

    v1, v2 = vvals[index1], vvals[index2]
    ulw, uli, urw, uri = _up_corners(T, L, R, v1, uvals[gl.ul[0]], uvals[gr.ul[0]])
    dlw, dli, drw, dri = _down_corners(B, L, R, v2, uvals[gl.ul[k2]], uvals[gr.ul[k2]])
    corners = (ulw, uli, urw, uri, dlw, dli, drw, dri)
    fans: list = []
    _comp_left(T, B, L, R, gl, k2, corners, fans)
    _comp_right(T, B, L, R, gr, k2, corners, fans)
    # sampleCompTop
    lu1, ru1 = gl.ul[0], gr.ul[0]
    if ulw == 1 and urw == 1:
        _fan_with_point(uvals, vvals, index1, lu1, ru1, T, fans)
    elif ulw != 0:
        top, start = (T, 0) if ulw == 1 else (R[uli], uli + 1)
        _top_right_with_line(top, R, start, uri, uvals, vvals, index1, lu1, ru1, fans)
    else:
        _comp_top_simple(T, L, R, corners, uvals, vvals, index1, lu1, ru1, fans)
    # sampleCompBot
    lu2, ru2 = gl.ul[k2], gr.ul[k2]
    if dlw == 1 and drw == 1:
        _fan_with_point(uvals, vvals, index2, lu2, ru2, B, fans)
    elif dlw != 0:
        bot, end = (B, len(R) - 1) if dlw == 1 else (R[dli], dli - 1)
        _bot_right_with_line(bot, R, end, dri, uvals, vvals, index2, lu2, ru2, fans)
    elif drw != 2:
        bot, end = (B, len(L) - 1) if drw == 1 else (L[dri], dri - 1)
        _bot_left_with_line(bot, L, end, dli, uvals, vvals, index2, lu2, ru2, fans)
    else:
        _comp_bot_simple(B, L, R, corners, uvals, vvals, index2, lu2, ru2, fans)
    rows = [(index1 - k, gl.inner[k + 1], gr.inner[k + 1]) for k in range(k2)]
    return fans, rows


def _gen_opt(top, bot, inc, dec, out) -> None:
    """monoTriangulationRecGenOpt(top, bot, inc, dec)."""
    mono_gen_opt([top] + list(inc) + [bot] + list(dec)[::-1], out)


def _xy_mono(upper, lower, out) -> None:
    """triangulateXYMono: two u-monotone chains (left to right) as fans."""
    nu, nl = len(upper), len(lower)
    if upper[0][0] <= lower[0][0]:
        i, j, left = 1, 0, upper[0]
    else:
        i, j, left = 0, 1, lower[0]
    while True:
        if i >= nu:
            if j < nl - 1:
                out.append([left] + lower[j:])
            return
        if j >= nl:
            if i < nu - 1:
                out.append([left] + upper[i:][::-1])
            return
        if upper[i][0] <= lower[j][0]:
            k = i
            while k < nu and not upper[k][0] > lower[j][0]:
                k += 1
            k -= 1
            out.append([lower[j]] + upper[i:k + 1][::-1] + [left])
            i, left = k + 1, upper[k]
        else:
            fan = [upper[i], left]
            k = j
            while k < nl and not lower[k][0] >= upper[i][0]:
                fan.append(lower[k])
                k += 1
            out.append(fan)
            j, left = k, lower[k - 1]


def _strip_of_fan(chain, large, small, uvals, vvals, vline, us, ul_, grid_up, left, out):
    """stripOfFanLeft / stripOfFanRight."""
    forward = grid_up if left else not grid_up
    trim = chain[small:large + 1] if forward else chain[small:large + 1][::-1]
    grid = [(uvals[i], vvals[vline]) for i in range(us, ul_ + 1)]
    if grid_up:
        _xy_mono(grid, trim, out)
    else:
        _xy_mono(trim, grid, out)


def _top_right_with_line(top, R, rs, re, uvals, vvals, gv, lu, ru, out) -> None:
    """sampleTopRightWithGridLine(Post)."""
    if re < rs:
        _fan_with_point(uvals, vvals, gv, lu, ru, top, out)
        return
    u = uvals[ru]
    large = re
    while large >= rs and not R[large][0] <= u:
        large -= 1
    small = large
    if large >= rs:
        small = large
        while small > rs and not R[small - 1][0] >= R[small][0]:
            small -= 1
    if large < re:
        ttop = R[large] if large >= rs else top
        _gen_opt(ttop, (uvals[ru], vvals[gv]), [], R[large + 1:re + 1], out)
    if large >= rs:
        _strip_of_fan(R, large, small, uvals, vvals, gv, lu, ru, False, False, out)
        _mono2(top, (uvals[lu], vvals[gv]), R[rs:small + 1], False, out)
    else:
        _fan_with_point(uvals, vvals, gv, lu, ru, top, out)


def _bot_right_with_line(bot, R, re, corner, uvals, vvals, gv, lu, ru, out) -> None:
    """sampleBotRightWithGridLine(Post)."""
    if re < corner:
        _fan_with_point(uvals, vvals, gv, lu, ru, bot, out)
        return
    u = uvals[ru]
    pas = corner
    while pas <= re and not R[pas][0] <= u:
        pas += 1
    mono = pas
    if pas <= re:
        mono = pas
        while mono < re and not R[mono + 1][0] >= R[mono][0]:
            mono += 1
    if pas > corner:
        tbot = R[pas] if pas <= re else bot
        _mono2((uvals[ru], vvals[gv]), tbot, R[corner:pas], False, out)
    if pas <= re:
        opt = not bot[0] <= uvals[lu] and not any(R[i][0] <= bot[0]
                                                  for i in range(mono, re + 1))
        if opt:
            mid = lu
            while uvals[mid] <= bot[0]:
                mid += 1
                if mid > ru:
                    break
            mid -= 1
            _fan_with_point(uvals, vvals, gv, lu, mid, bot, out)
            _strip_of_fan(R, mono, pas, uvals, vvals, gv, mid, ru, True, False, out)
            _mono2((uvals[mid], vvals[gv]), bot, R[mono:re + 1], False, out)
        else:
            _strip_of_fan(R, mono, pas, uvals, vvals, gv, lu, ru, True, False, out)
            _mono2((uvals[lu], vvals[gv]), bot, R[mono:re + 1], False, out)
    else:
        _fan_with_point(uvals, vvals, gv, lu, ru, bot, out)


def _bot_left_with_line(bot, L, le, corner, uvals, vvals, gv, lu, ru, out) -> None:
    """sampleBotLeftWithGridLine(Post)."""
    if le < corner:
        _fan_with_point(uvals, vvals, gv, lu, ru, bot, out)
        return
    u = uvals[lu]
    pas = corner
    while pas <= le and not L[pas][0] >= u:
        pas += 1
    mono = pas
    if pas <= le:
        mono = pas
        while mono < le and not L[mono + 1][0] <= L[mono][0]:
            mono += 1
    if pas > corner:
        tbot = L[pas] if pas <= le else bot
        _mono2((uvals[lu], vvals[gv]), tbot, L[corner:pas], True, out)
    if pas <= le:
        _strip_of_fan(L, mono, pas, uvals, vvals, gv, lu, ru, True, True, out)
        _mono2((uvals[ru], vvals[gv]), bot, L[mono:le + 1], True, out)
    else:
        _fan_with_point(uvals, vvals, gv, lu, ru, bot, out)


def _top_simple_opt(vvals, gv, top, bot, inc, dec, out) -> None:
    """sampleCompTopSimpleOpt: up the skipped grid lines above the component."""
    while True:
        if gv <= 0 or not dec or not inc or gv + 1 >= len(vvals) or \
                vvals[gv + 1] >= top[1]:
            _gen_opt(top, bot, inc, dec, out)
            return
        cur = vvals[gv + 1]
        if inc[-1][1] <= cur and dec[-1][1] < cur:
            i = len(inc) - 1
            while i >= 0 and not inc[i][1] > cur:
                i -= 1
            i += 1
            j = len(dec) - 1
            while j >= 0 and not dec[j][1] >= cur:
                j -= 1
            j += 1
            if inc[i][1] <= dec[j][1]:
                k = j
                while k < len(dec) and not dec[k][1] < inc[i][1]:
                    k += 1
                t = j
                best = abs(float(inc[i][0]) - float(dec[j][0]))
                for m in range(j + 1, k):
                    d = abs(float(inc[i][0]) - float(dec[m][0]))
                    if d <= best:
                        best, t = d, m
                _gen_opt(dec[t], bot, inc[i:], dec[t + 1:], out)
                gv, bot, inc, dec = gv + 1, inc[i], inc[:i], dec[:t + 1]
            else:
                k = i
                while k < len(inc) and not inc[k][1] <= dec[j][1]:
                    k += 1
                t = i
                best = abs(float(inc[i][0]) - float(dec[j][0]))
                for m in range(i + 1, k):
                    d = abs(float(inc[m][0]) - float(dec[j][0]))
                    if d <= best:
                        best, t = d, m
                _gen_opt(inc[t], bot, inc[t + 1:], dec[j:], out)
                gv, bot, inc, dec = gv + 1, dec[j], inc[:t + 1], dec[:j]
        else:
            gv += 1


def _comp_top_simple(T, L, R, corners, uvals, vvals, gv, lu, ru, out) -> None:
    """sampleCompTopSimple."""
    ulw, uli, urw, uri = corners[:4]
    grid = [(uvals[j], vvals[gv]) for j in range(ru, lu - 1, -1)]
    ars = uli + 1 if ulw == 2 else 0
    are = uri if urw == 2 else -1
    right = R[ars:are + 1] + grid
    ale = uli if ulw == 0 else -1
    als = uri + 1 if urw == 0 else 0
    if ulw == 0:
        top = L[uri] if urw == 0 else T
    elif ulw == 1:
        top = T
    else:
        top = R[uli]
    bot = grid[-1]
    if ale >= 0 and L[ale][1] == bot[1]:
        _top_simple_opt(vvals, gv, top, L[ale], L[als:ale], right, out)
    else:
        _top_simple_opt(vvals, gv, top, bot, L[als:ale + 1], right[:-1], out)


def _comp_bot_simple(B, L, R, corners, uvals, vvals, gv, lu, ru, out) -> None:
    """sampleCompBotSimple."""
    dlw, dli, drw, dri = corners[4:]
    grid = [(uvals[j], vvals[gv]) for j in range(ru, lu - 1, -1)]
    le, re = len(L) - 1, len(R) - 1
    ale = le if drw != 0 else dri - 1
    als = le + 1 if dlw != 0 else dli
    left = grid + L[als:ale + 1]
    ars = re + 1 if drw != 2 else dri
    are = re if dlw != 2 else dli - 1
    if drw == 2:
        bot = R[dli] if dlw == 2 else B
    elif drw == 1:
        bot = B
    else:
        bot = L[dri]
    top = grid[0]
    if ars <= re and R[ars][1] == top[1]:
        _gen_opt(R[ars], bot, left, R[ars + 1:are + 1], out)
    else:
        _gen_opt(top, bot, left[1:], R[ars:are + 1], out)


def _mono_poly(poly, lines, uvals, vvals, fans, rows) -> None:
    """sampleMonoPoly / sampleMonoPolyRec: component by component (necks: findNeckF),
    each by sampleConnectedComp (_band_ops; _band_ops_approx where that is not ported),
    a part without inner grid points by monoTriangulationRecGenOpt / monoTriangulationRec."""
    n = len(poly)
    top = bot = 0
    for k in range(1, n):
        if _cmp_y(poly[top], poly[k]) < 0:
            top = k
        if _cmp_y(poly[bot], poly[k]) > 0:
            bot = k
    L = [poly[(top + k) % n] for k in range(1, (bot - top) % n)]     # top → bot, inner
    R = [poly[(top - k) % n] for k in range(1, (top - bot) % n)]
    order = sorted(lines, reverse=True)                  # the grid chain, top to bottom
    T, B = poly[top], poly[bot]
    ls = rs = k0 = 0
    while T[1] > B[1]:
        k = k0
        while k < len(order) and not vvals[order[k]] < T[1]:
            k += 1
        skipped = 0
        while k < len(order) and lines[order[k]][0] > lines[order[k]][1]:
            skipped += 1
            k += 1
        if k >= len(order):
            if skipped < 2:
                mono_gen_opt([T] + L[ls:] + [B] + R[rs:][::-1], fans)
            else:
                mono_rec(T, B, L[ls:], R[rs:], fans)
            return
        k2 = k + 1
        while k2 < len(order) and lines[order[k2]][2] <= lines[order[k2]][3]:
            k2 += 1
        k2 -= 1
        i1, i2 = order[k], order[k2]
        v2 = vvals[i2]
        bl = next((j for j in range(len(L) - 1, ls - 2, -1) if j < ls or L[j][1] >= v2),
                  ls - 1) + 1
        br = next((j for j in range(len(R) - 1, rs - 2, -1) if j < rs or R[j][1] >= v2),
                  rs - 1) + 1
        neck = _neck(L, bl, R, br, lines, order, k2, vvals)
        if neck is None:
            tb, nt = B, B
            le, re = len(L) - 1, len(R) - 1
            nls, nrs = ls, rs
        else:
            nl, nr = neck
            if L[nl][1] <= R[nr][1]:
                tb, le, re, nt, nls, nrs = L[nl], nl - 1, nr, R[nr], nl, nr + 1
            else:
                tb, le, re, nt, nls, nrs = R[nr], nl, nr - 1, L[nl], nl + 1, nr
        Lc, Rc = L[ls:le + 1], R[rs:re + 1]
        band = _band_ops(T, tb, Lc, Rc, lines, i1, i2, uvals, vvals)
        fans += band[0]
        rows += band[1]
        T, ls, rs, k0 = nt, nls, nrs, k2 + 1


def _neck(L, bl, R, br, lines, order, k2, vvals):
    """findNeckF: the neck below grid line order[k2] (left, right chain indices)."""
    if bl >= len(L) or br >= len(R):
        return None
    v = min(L[bl][1], R[br][1])
    k = next((k for k in range(k2, len(order)) if vvals[order[k]] <= v
              and lines[order[k]][0] <= lines[order[k]][1]), None)
    if k is None:
        return None
    vg = vvals[order[k]]

    def first_above_equal(ch, start):
        if start > len(ch) - 1 or ch[start][1] < vg:
            return start - 1
        for i in range(start, len(ch)):
            if ch[i][1] <= vg:
                return i if ch[i][1] == vg else i - 1
        return len(ch) - 1

    bl2 = max(first_above_equal(L, bl) - 1, bl)
    br2 = max(first_above_equal(R, br) - 1, br)
    nl = bl
    for i in range(bl + 1, bl2 + 1):
        if L[i][0] > L[nl][0]:
            nl = i
    nr = br
    for i in range(br + 1, br2 + 1):
        if R[i][0] < R[nr][0]:
            nr = i
    return nl, nr


def _grid_lines(lp, uvals, vvals, umin, umax, vmin, vmax) -> dict:
    """sampleMonoPoly's grid chains: per v line i below the top, (left, right, inner left,
    inner right) grid indices (findLeftGridIndices / findRightGridIndices)."""
    n_u, n_v = len(uvals), len(vvals)
    pts = [(q[0], q[1]) for q in lp]
    n = len(pts)
    top = max(range(n), key=lambda k: (pts[k][1], -pts[k][0]))
    bot = min(range(n), key=lambda k: (pts[k][1], -pts[k][0]))
    first = int(_F(_F(_F(pts[top][1] - vmin) / _F(vmax - vmin)) * _F(n_v - 1)))
    last = int(_F(_F(_F(pts[bot][1] - vmin) / _F(vmax - vmin)) * _F(n_v - 1))) + 1
    # the left chain runs from the top forward (CCW: decreasing v on the left), the right
    # chain from the top backward
    left_chain = [pts[(top + k) % n] for k in range((bot - top) % n + 1)]
    right_chain = [pts[(top - k) % n] for k in range((top - bot) % n + 1)]

    def interc(chain, v):
        for a, b in zip(chain, chain[1:], strict=False):
            if (a[1] >= v >= b[1]) and a[1] != b[1]:
                r = _F(_F(b[0] - a[0]) / _F(b[1] - a[1]))
                return _F(_F(r * _F(v - a[1])) + a[0])
        return None

    def extent(chain, v_hi, v_lo, fn):
        vals = [p[0] for p in chain if v_lo < p[1] < v_hi]
        return fn(vals) if vals else None

    span = _F(umax - umin)
    lines = {}
    prev_l = prev_r = None
    for i in range(first, last - 1, -1):
        v = vvals[i]
        if not v < pts[top][1]:      # sampleMonoPolyRec: lines strictly below the top
            continue
        ul, ur = interc(left_chain, v), interc(right_chain, v)
        if ul is None or ur is None:
            prev_l = prev_r = None
            continue
        li = n_u - 1 if ul == umax else int(_F(_F(_F(ul - umin) / span) * _F(n_u - 1))) + 1
        li = min(li, n_u - 1)
        import math

        ri = 0 if ur == umin else math.ceil(float(_F(_F(_F(ur - umin) / span)
                                                      * _F(n_u - 1)))) - 1
        # inner: also clear of the chain between this line and the one above
        mx = ul if prev_l is None else max(ul, prev_l)
        e = extent(left_chain, vvals[i + 1] if i + 1 < n_v else v, v, max)
        if e is not None:
            mx = max(mx, e)
        mn = ur if prev_r is None else min(ur, prev_r)
        e = extent(right_chain, vvals[i + 1] if i + 1 < n_v else v, v, min)
        if e is not None:
            mn = min(mn, e)
        lin = int(_F(_F(_F(mx - umin) / span) * _F(n_u - 1))) + 1
        rin = math.ceil(float(_F(_F(_F(mn - umin) / span) * _F(n_u - 1)))) - 1
        lines[i] = (li, ri, lin, rin)
        prev_l, prev_r = ul, ur
    return lines


def _tessellate_bezier(lp, s_spec, t_spec):
    """Subdivider::tessellation: the loop's Bézier edges (the cuts' arcs, flagged) as
    arctess.cc pwl_right / pwl_left (t's sidestep[1] / [0]) and pwl_bottom / pwl_top
    (s's sidestep[0] / [1]); the tessellated edges are pwl from then on."""
    from phong.gl import _nurbs as N

    out: list = []
    n = len(lp)
    for k in range(n):
        a, b = lp[k], lp[(k + 1) % n]
        if not (len(a) > 3 and a[3]):
            out.append(a)
            continue
        out.append(a[:3])
        if a[0] == b[0] and b[1] > a[1]:
            run = N._pwl_increasing(a[0], a[1], b[1], t_spec.sidestep[1], vertical=True)
        elif a[0] == b[0]:
            run = N._pwl_decreasing(a[0], a[1], b[1], t_spec.sidestep[0], vertical=True)
        elif b[0] > a[0]:
            run = N._pwl_increasing(a[1], a[0], b[0], s_spec.sidestep[0], vertical=False)
        else:
            run = N._pwl_decreasing(a[1], a[0], b[0], s_spec.sidestep[1], vertical=False)
        out += [[_F(p[0]), _F(p[1]), False] for p in run[1:-1]]
    return out


def _steps(r, patches):
    """Patchlist::getstepsize over the cell's (sub)patches: the minima, and
    needsSamplingSubdivision (patchlist.cc reads pspec[0] for both directions)."""
    from phong.gl import _nurbs as N

    rng = patches[0]["range"]
    s_spec, t_spec = N._Spec(rng[0], rng[1]), N._Spec(rng[2], rng[3])
    needs = False
    for p in patches:
        a, b = N._patch_steps(r, p)
        for mine, theirs in ((s_spec, a), (t_spec, b)):
            if theirs.stepsize < mine.stepsize:
                mine.stepsize = theirs.stepsize
            mine.sidestep = [x if x < y else y for x, y in zip(theirs.sidestep, mine.sidestep,
                                                               strict=True)]
        needs = needs or a.needs
    return s_spec, t_spec, needs


def _dlines(lp) -> list:
    """arcLoopToDLineLoop: per arc (junction to junction) one directedLine with all its
    points when it is linear (2 points, or area(p0, p1, p_last) == 0), else one per
    segment."""
    n = len(lp)
    js = [k for k, q in enumerate(lp) if q[2]] or [0]
    out = []
    for i, k in enumerate(js):
        e = js[(i + 1) % len(js)]
        m = (e - k) % n or n
        pts = [(lp[(k + j) % n][0], lp[(k + j) % n][1]) for j in range(m + 1)]
        if len(pts) == 2 or _area(pts[0], pts[1], pts[-1]) == 0:
            out.append(pts)
        else:
            out += [[pts[j], pts[j + 1]] for j in range(len(pts) - 1)]
    return out


def _xy_mono_tb(left, right, out) -> None:
    """triangulateXYMonoTB: two v-monotone chains, top to bottom."""
    nl, nr = len(left), len(right)
    if left[0][1] >= right[0][1]:
        i, j, top = 1, 0, left[0]
    else:
        i, j, top = 0, 1, right[0]
    while True:
        if i >= nl:
            if j < nr - 1:
                out.append([top] + [right[j]] * (nr - j))
            return
        if j >= nr:
            if i < nl - 1:
                out.append([top] + left[i:])
            return
        if left[i][1] >= right[j][1]:
            k = i
            while k < nl and not left[k][1] < right[j][1]:
                k += 1
            k -= 1
            out.append([right[j], top] + left[i:k + 1])
            i, top = k + 1, left[k]
        else:
            k = j
            while k < nr and not right[k][1] <= left[i][1]:
                k += 1
            k -= 1
            out.append([left[i]] + right[j:k + 1][::-1] + [top])
            j, top = k + 1, right[k]


def one_row(lp, out, ulinear: bool = False, vlinear: bool = False) -> bool:
    """sampleMonoPoly's branch for a grid of two u or two v lines: DBG_isConvex and ≥ 4
    edges → triangulateConvexPoly (Horiz if vlinear, Vertical if ulinear, else by
    DBG_is_U_direction); else vlinear or the u direction with no interior cusp →
    monoTriangulationFun(compV2InX); True if handled."""
    d = _dlines(lp)
    n = len(d)
    convex = all(_area(d[k][0], d[k][-1], d[(k + 1) % n][-1]) >= 0 for k in range(n))
    u_dir = sum(len(x) for x in d if abs(x[0][0] - x[-1][0]) > abs(x[0][1] - x[-1][1])) > \
        sum(len(x) for x in d if not abs(x[0][0] - x[-1][0]) > abs(x[0][1] - x[-1][1]))
    if convex and n >= 4:
        top = bot = 0
        for k in range(1, n):
            if _cmp_y(d[top][0], d[k][0]) < 0:
                top = k
            if _cmp_y(d[bot][0], d[k][0]) > 0:
                bot = k
        if vlinear or (u_dir and not ulinear):
            lv = top
            while lv != bot and not d[lv][-1][0] >= d[lv][0][0]:
                lv = (lv + 1) % n
            rv = bot
            while rv != top and not d[rv][-1][0] <= d[rv][0][0]:
                rv = (rv + 1) % n
            lower, k = [], lv
            while k != rv:
                lower += d[k]
                k = (k + 1) % n
            upper, k = [], (lv - 1) % n
            while k != (rv - 1) % n:
                upper += d[k][::-1]
                k = (k - 1) % n
            _xy_mono(upper, lower, out)
        else:
            left, k = [], top
            while k != bot:
                left += d[k][1:]
                k = (k + 1) % n
            right, k = [], (top - 1) % n
            while k != (bot - 1) % n:
                right += d[k][1:][::-1]
                k = (k - 1) % n
            _xy_mono_tb(left, right, out)
        return True
    if vlinear or u_dir:
        heads = [x[0] for x in d]
        cusps = _cusps_x(heads)
        if not cusps:
            mono_triangulation([p for x in d for p in x[:-1]], out, _cmp_x)
            return True
        if len(cusps) == 1:
            APPROX.add("a one-row trimmed piece with an interior u cusp")
            mono_gen_opt([p for x in d for p in x[:-1]], out, opt=True)
            return True
    return False


def cell_ops(loops, u0, u1, v0, v1, s_spec, t_spec, inner, r=None, patches=None,
             subdivisions: int = 6, linear: tuple = (False, False)) -> list:
    """One Bézier cell: the region inside it (cut along the cell's sides: Bézier arcs),
    Subdivider::samplingSplit (tessellation at each level's side steps, the split at the
    middle of the range while the patches need it, showing the seam triangles), then at
    each leaf the monotone pieces, each sliced."""
    region = [[list(q) for q in lp] for lp in loops]
    # splitInS / splitInT: the cuts along the knot lines are Bézier arcs (their ends
    # only), tessellated per cell
    region = split_region(region, 0, u0, None, None)[1]
    region = split_region(region, 0, u1, None, None)[0]
    region = split_region(region, 1, v0, None, None)[1]
    region = split_region(region, 1, v1, None, None)[0]
    if not region:
        return []
    ops: list = []

    def leaf(region, s_spec, t_spec):
        for kind, item in monotone_pieces(region, s_spec.stepsize, t_spec.stepsize):
            if kind == "degenerate":
                ops.append(("prim", C.GL_TRIANGLE_FAN, item))
            else:
                ops.extend(piece_ops(item, s_spec.stepsize, t_spec.stepsize, *linear))

    def sampling(region, patches, subdivisions, param, rev):
        from phong.gl import _nurbs as N

        s_spec, t_spec, needs = _steps(r, patches)
        region = [_tessellate_bezier(lp, s_spec, t_spec) for lp in region]
        if not (needs and subdivisions > 0):
            leaf(region, s_spec, t_spec)
            return
        param = 1 - param
        spec = s_spec if param == 0 else t_spec
        mid = _F(float(_F(spec.range[0] + spec.range[1])) * 0.5)
        deg: list = []
        low, high = split_region(region, param, mid, None, None, deg)
        deg.sort(key=lambda d: d[1][1 - param], reverse=rev)
        ops.extend(("prim", C.GL_TRIANGLE_FAN, d) for d in deg)
        lower = N._split_patches(patches, param, mid)
        if low:
            sampling(low, lower, subdivisions - 1, param, rev)
        if high:
            sampling(high, patches, subdivisions - 1, param, not rev)

    if patches is None:
        leaf([_tessellate_bezier(lp, s_spec, t_spec) for lp in region], s_spec, t_spec)
    else:
        sampling(region, patches, subdivisions, 0, False)
    return ops


__all__ = ["C", "cell_ops", "irregular", "junction_loops", "monotone_pieces", "piece_ops",
           "split_region"]
