"""GLU NURBS (libGLU 9.0.2's libnurbs) as far as phong reproduces it.

What is exact (tests/gl/test_nurbs.py, the classic nurbs.py against Mesa):

- the API state machine, properties (gluNurbsProperty / gluGetNurbsProperty with
  libGLU's float storage and its quirks) and the GLU_NURBS_ERROR1..37 errors that
  libGLU reports for bad knots, orders, strides, types and nesting;
- the NURBS → Bézier conversion (tobezier.cc: knot insertion in float, the same
  operations in the same order, so the same control points);
- an untrimmed surface with GLU_SAMPLING_METHOD GLU_DOMAIN_DISTANCE (the path libGLU
  calls OPTIMIZE_UNTRIMED_CASE, subdivider.cc): per Bézier patch, the same GL calls —
  glMap2f of every map, glEnable, glMapGrid2d(nu, u0, u1, nv, v1, v0) with
  nu = (int)(u_rate · Δu), glEvalMesh2 — inside glPushAttrib(GL_EVAL_BIT) and with the
  polygon mode set and restored as glsurfeval.cc does;
- curves (curvesub.cc / curve.cc / curvelist.cc): per Bézier segment glMap1f, then the
  sampling split and glMapGrid1f(1 + (long)(Δu / step)) + glEvalMesh1(GL_LINE) per
  piece, for every sampling method, or GLU_LINE_STRIPs to the callbacks
  (incurveeval.cc) in GLU_NURBS_TESSELLATOR mode.

- GLU_NURBS_MODE = GLU_NURBS_TESSELLATOR for those surfaces: the GLU_NURBS_BEGIN /
  VERTEX / NORMAL / COLOR / TEXTURE_COORD / END callbacks receive what libGLU's
  internal evaluator (insurfeval.cc's evaluation machines, float) computes: the same
  quad strips, the same float values, patches in libGLU's (reversed) order.

- an untrimmed GLU_FILL surface with GLU_PATH_LENGTH (libGLU's default) or
  GLU_OBJECT_PATH_LENGTH or GLU_PARAMETRIC_ERROR sampling: the subdivider's path (patch.cc step sizes from the
  control net in sampling space, arctess.cc boundary tessellation, samplingSplit's
  subdivision with splitarcs.cc / intersect.cc's arc splits and their zero-area seam
  triangles, slicer.cc's rectangle triangulation: boundary fans + an evaluated interior
  grid), in both modes, in float as libnurbs, down to the order of the seam triangles
  (the bins' order after the knot splits, partition / classify / join / adopt).

- GLU_OUTLINE_POLYGON (GL mode, every sampling method): the same subdivision drawn with
  glPolygonMode(GL_LINE) for the boundary fans and strips and glEvalMesh2(GL_LINE) for
  the interior grids (libGLU 9.0.2's backend.cc surfmesh as Mesa's libGLU.so.1 behaves:
  wireframe quads are evaluated grid lines, not zig-zag strips — measured, the images
  are equal to Mesa's); GLU_OUTLINE_PATCH: the cells' tessellated boundary arcs as line
  strips (subdivider.cc outline / slicer.cc outline: from the bin's first arc around the
  loop by prev, each arc from head to tail), no sampling subdivision.

Trimmed surfaces (gl/_nurbs_trim.py, gl/_nurbs_mono.py): the trim loops, the trimmed
region and, with holes, libnurbs' monotone pieces and nurbtess' triangles are libGLU's
(docs/GL-SEMANTICS.md §19); what is still approximated is named by a NoEffectWarning.

- GLU_OUTLINE_POLYGON / GLU_OUTLINE_PATCH in GLU_NURBS_TESSELLATOR mode: the callbacks
  receive what they receive for GLU_FILL (fans and quad strips; the outline mode is a
  polygon mode libGLU never applies there), resp. the cells' boundary line strips.

What is approximated, with a NoEffectWarning saying why: patches of different maps with
different knots: phong draws a uniform grid per Bézier patch.
"""

from __future__ import annotations

import math

import numpy as np

from phong.gl import _constants as C

#: phong.gl._nurbs_trim (trimmed surfaces), which builds on this module: installed by
#: phong.gl.GLU when it imports both, so that this module does not import it back.
TRIM = None


def _trim():
    if TRIM is None:
        raise RuntimeError("phong.gl._nurbs: trimmed surfaces need phong.gl._nurbs_trim, "
                           "which phong.gl.GLU installs (gluNewNurbsRenderer)")
    return TRIM


_F = np.float32
TOLERANCE = 1.0e-5   # knotvector.h
MAXORDER = 24        # defines.h
GLU_NURBS_ERROR1 = 100251

# nurbsconsts.h
N_PIXEL_TOLERANCE, N_CULLING, N_S_STEPS, N_T_STEPS, N_SAMPLINGMETHOD = 1, 2, 5, 6, 10
N_ERROR_TOLERANCE = 20
N_NOCULLING, N_CULLINGON = 0.0, 1.0
N_FILL, N_OUTLINE_POLY, N_OUTLINE_PATCH = 1.0, 2.0, 5.0
N_PATHLENGTH, N_PARAMETRICDISTANCE, N_DOMAINDISTANCE = 5.0, 6.0, 2.0
N_OBJECTSPACE_PARA, N_OBJECTSPACE_PATH = 8.0, 9.0

# map type -> (rational, ncoords), glrenderer.cc defineMap
MAPS = {
    C.GL_MAP2_NORMAL: (0, 3), C.GL_MAP1_NORMAL: (0, 3),
    C.GL_MAP2_TEXTURE_COORD_1: (0, 1), C.GL_MAP1_TEXTURE_COORD_1: (0, 1),
    C.GL_MAP2_TEXTURE_COORD_2: (0, 2), C.GL_MAP1_TEXTURE_COORD_2: (0, 2),
    C.GL_MAP2_TEXTURE_COORD_3: (0, 3), C.GL_MAP1_TEXTURE_COORD_3: (0, 3),
    C.GL_MAP2_TEXTURE_COORD_4: (1, 4), C.GL_MAP1_TEXTURE_COORD_4: (1, 4),
    C.GL_MAP2_VERTEX_4: (1, 4), C.GL_MAP1_VERTEX_4: (1, 4),
    C.GL_MAP2_VERTEX_3: (0, 3), C.GL_MAP1_VERTEX_3: (0, 3),
    C.GL_MAP2_COLOR_4: (0, 4), C.GL_MAP1_COLOR_4: (0, 4),
    C.GL_MAP2_INDEX: (0, 1), C.GL_MAP1_INDEX: (0, 1),
}
SAMPLED = (C.GL_MAP1_VERTEX_3, C.GL_MAP1_VERTEX_4, C.GL_MAP2_VERTEX_3, C.GL_MAP2_VERTEX_4)


def _identical(x, y) -> bool:
    return float(_F(x) - _F(y)) < TOLERANCE


class NurbsError(Exception):
    """A libnurbs error number (1..37): reported as GLU_NURBS_ERROR1 + n - 1."""

    def __init__(self, n: int) -> None:
        super().__init__(n)
        self.n = n


# --- knotvector.cc ------------------------------------------------------------------------


def validate_knots(knots: list, order: int) -> int:
    """Knotvector::validate: 0, or the error number (1..5)."""
    count = len(knots)
    kindex = count - 1
    if order < 1 or order > MAXORDER:
        return 1
    if count < 2 * order:
        return 2
    if _identical(knots[kindex - (order - 1)], knots[order - 1]):
        return 3
    for i in range(kindex):
        if knots[i] > knots[i + 1]:
            return 4
    multi = 1
    while kindex >= 1:
        if float(_F(knots[kindex]) - _F(knots[kindex - 1])) < TOLERANCE:
            multi += 1
            kindex -= 1
            continue
        if multi > order:
            return 5
        multi = 1
        kindex -= 1
    if multi > order:
        return 5
    return 0


# --- tobezier.cc: NURBS -> Bézier by knot insertion, in float ------------------------------


class _Breakpt:
    __slots__ = ("value", "multi", "def_")

    def __init__(self) -> None:
        self.value = _F(0)
        self.multi = 0
        self.def_ = 0


class _Knotspec:
    """One parameter direction; pointers into the knot lists become indices."""

    def __init__(self, knots, prestride: int, order: int) -> None:
        self.kin = [_F(k) for k in knots]
        self.prestride = prestride
        self.order = order
        self.next: _Knotspec | None = None
        self.kspectotrans: _Knotspec | None = None
        self.istransformed = False

    def preselect(self) -> None:
        kin, order, inkend = self.kin, self.order, len(self.kin)
        klast = inkend - order
        kval = kin[klast]
        while klast != inkend:
            if not _identical(kin[klast], kval):
                break
            klast += 1
        kfirst = order - 1
        kval = kin[kfirst]
        while kfirst != inkend:
            if not _identical(kin[kfirst], kval):
                break
            kfirst += 1
        k = kfirst - 1
        while k >= 0:
            if not _identical(kval, kin[k]):
                break
            k -= 1
        k += 1
        self.bpts = [_Breakpt() for _ in range(klast - kfirst + 1)]
        self.bpts[0].multi = kfirst - k
        self.bpts[0].value = kval
        self.bend = 0
        self.klast, self.kfirst = klast, kfirst
        self.kleft = self.kright = kfirst

    def select(self) -> None:
        self._breakpoints()
        self._knots()
        self._factors()
        self.preoffset = self.kleft - self.order
        self.postwidth = self.bend * self.order
        self.prewidth = len(self.kout) - self.order
        d = self.bpts[0].def_
        self.postoffset = d - 1 if d > 1 else 0

    def _breakpoints(self) -> None:
        b, order, kin = self.bpts, self.order, self.kin
        u = 0
        b[u].value = b[self.bend].value
        b[u].multi = b[self.bend].multi
        self.kleft = self.kright
        nfactors = 0
        while self.kright != self.klast:
            if _identical(kin[self.kright], b[u].value):
                b[u].multi += 1
            else:
                b[u].def_ = order - b[u].multi
                nfactors += (b[u].def_ * (b[u].def_ - 1)) // 2
                u += 1
                b[u].value = kin[self.kright]
                b[u].multi = 1
            self.kright += 1
        b[u].def_ = order - b[u].multi
        nfactors += (b[u].def_ * (b[u].def_ - 1)) // 2
        self.bend = u
        self.factors = [_F(0)] * nfactors

    def _knots(self) -> None:
        start = self.kleft - self.order
        end = self.kright + self.bpts[self.bend].def_
        self.kout = list(self.kin[start:end])

    def _factors(self) -> None:
        kout, order, b = self.kout, self.order, self.bpts
        mid = (len(kout) - 1) - order + b[self.bend].multi
        f = 0
        for i in range(self.bend, -1, -1):
            mid -= b[i].multi
            d = b[i].def_ - 1
            if d <= 0:
                continue
            kv = b[i].value
            kf = (mid - d) + (order - 1)
            kl = kf + d
            while kl != kf:
                kt, kh = kl, mid
                while kt != kf:
                    self.factors[f] = _F((kv - kout[kh]) / (kout[kt] - kout[kh]))
                    f += 1
                    kh -= 1
                    kt -= 1
                kout[kl] = kv
                kl -= 1

    def copy(self, inp, inpos: int, out, outpos: int) -> None:
        inpos += self.preoffset
        lpt = outpos + self.prewidth
        while outpos != lpt:
            if self.next is not None:
                self.next.copy(inp, inpos, out, outpos)
            else:
                out[outpos:outpos + self.ncoords] = inp[inpos:inpos + self.ncoords]
            inpos += self.prestride
            outpos += self.poststride

    def transform(self, p, pos: int) -> None:
        if self.next is not None:
            if self is self.kspectotrans:
                self.next.transform(p, pos)
            elif self.istransformed:
                pos += self.postoffset
                for q in range(pos, pos + self.postwidth, self.poststride):
                    self.next.transform(p, q)
            else:
                for q in range(pos, pos + self.prewidth, self.poststride):
                    self.next.transform(p, q)
        else:
            if self is self.kspectotrans:
                self.insert(p, pos)
            elif self.istransformed:
                pos += self.postoffset
                for q in range(pos, pos + self.postwidth, self.poststride):
                    self.kspectotrans.insert(p, q)
            else:
                for q in range(pos, pos + self.prewidth, self.poststride):
                    self.kspectotrans.insert(p, q)

    def insert(self, p, pos: int) -> None:
        nc, ps, fac = self.ncoords, self.poststride, self.factors
        f = 0
        src = pos + self.prewidth - ps
        dst = pos + self.postwidth + self.postoffset - ps
        b = self.bpts
        one = 1.0

        def sum_(p1, p2, a):
            bb = _F(one - float(a))
            p[p1:p1 + nc] = a * p[p1:p1 + nc] + bb * p[p2:p2 + nc]

        i = self.bend
        pend = src - ps * b[i].def_
        while src != pend:
            p1, p2 = src, src - ps
            while p2 != pend:
                sum_(p1, p2, fac[f])
                f += 1
                p1, p2 = p2, p2 - ps
            pend += ps
        for i in range(self.bend - 1, -1, -1):
            for _ in range(b[i].multi):
                p[dst:dst + nc] = p[src:src + nc]
                dst -= ps
                src -= ps
            pend = src - ps * b[i].def_
            while src != pend:
                p[dst:dst + nc] = p[src:src + nc]
                p1, p2 = src, src - ps
                while p2 != pend:
                    sum_(p1, p2, fac[f])
                    f += 1
                    p1, p2 = p2, p2 - ps
                pend += ps
                dst -= ps


class QuiltSpec:
    __slots__ = ("stride", "width", "order", "offset", "index", "breakpoints")


class Quilt:
    """One gluNurbsSurface / gluNurbsCurve as Bézier pieces (quilt.h)."""

    def __init__(self, type_: int, ncoords: int, specs: list[_Knotspec], ctl) -> None:
        self.type = type_
        self.ncoords = ncoords
        for a, b in zip(specs[:-1], specs[1:], strict=True):
            a.next = b
        for ks in specs:
            ks.preselect()
            ks.select()
        stride = ncoords
        for ks in specs:           # Splinespec::layout
            ks.poststride = stride
            stride *= ks.bend * ks.order + ks.postoffset
            ks.preoffset *= ks.prestride
            ks.prewidth *= ks.poststride
            ks.postwidth *= ks.poststride
            ks.postoffset *= ks.poststride
            ks.ncoords = ncoords
        self.cpts = np.zeros(stride, dtype=_F)
        self.qspec = []
        for ks in specs:           # Splinespec::setupquilt
            q = QuiltSpec()
            q.stride, q.width, q.order = ks.poststride, ks.bend, ks.order
            q.offset, q.index = ks.postoffset, 0
            q.breakpoints = [ks.bpts[i].value for i in range(ks.bend + 1)]
            self.qspec.append(q)
        specs[0].copy(ctl, 0, self.cpts, 0)
        for ks in specs:           # Splinespec::transform
            ks.istransformed = False
        for ks in specs:
            for k2 in specs:
                k2.kspectotrans = ks
            specs[0].transform(self.cpts, 0)
            ks.istransformed = True

    def select(self, pta, ptb) -> None:
        for i, q in enumerate(self.qspec):
            j = q.width - 1
            while j >= 0:
                if q.breakpoints[j] <= pta[i] and ptb[i] <= q.breakpoints[j + 1]:
                    break
                j -= 1
            q.index = max(j, 0)

    def segment(self):
        """(first index into cpts, per-direction (stride, order, lo, hi)) of the selection."""
        ps = sum(q.offset for q in self.qspec)
        ps += sum(q.index * q.order * q.stride for q in self.qspec)
        return ps, [(q.stride, q.order, q.breakpoints[q.index], q.breakpoints[q.index + 1])
                    for q in self.qspec]


def get_range(quilts: list[Quilt], i: int):
    """Quilt::getRange: the common range and the sorted distinct breakpoints inside it."""
    lo = quilts[0].qspec[i].breakpoints[0]
    hi = quilts[0].qspec[i].breakpoints[quilts[0].qspec[i].width]
    pts = []
    for q in quilts:
        s = q.qspec[i]
        if s.breakpoints[0] > lo:
            lo = s.breakpoints[0]
        if s.breakpoints[s.width] < hi:
            hi = s.breakpoints[s.width]
        pts.extend(s.breakpoints)
    pts = sorted(set(float(p) for p in pts))
    pts = [_F(p) for p in pts]
    start = 0
    while pts[start] != lo:
        start += 1
    end = len(pts)
    while pts[end - 1] != hi:
        end -= 1
    return lo, hi, pts[start:end]


def read_controls(ctl, count_needed: int) -> np.ndarray:
    """The control array as float32 (INREAL), flat."""
    a = np.asarray(ctl, dtype=np.float64).reshape(-1).astype(_F)
    if a.size < count_needed:
        raise ValueError(f"the control points need {count_needed} values; got {a.size}")
    return a


def make_surface(sknots, tknots, s_stride: int, t_stride: int, ctl, sorder: int,
                 torder: int, type_: int) -> Quilt:
    rational, ncoords = MAPS[type_]
    ns, nt = len(sknots) - sorder, len(tknots) - torder
    need = (ns - 1) * s_stride + (nt - 1) * t_stride + ncoords
    pts = read_controls(ctl, need)
    return Quilt(type_, ncoords, [_Knotspec(sknots, s_stride, sorder),
                                  _Knotspec(tknots, t_stride, torder)], pts)


def make_curve(knots, stride: int, ctl, order: int, type_: int) -> Quilt:
    rational, ncoords = MAPS[type_]
    n = len(knots) - order
    pts = read_controls(ctl, (n - 1) * stride + ncoords)
    return Quilt(type_, ncoords, [_Knotspec(knots, stride, order)], pts)


# --- mapdesc.cc: sampling (curves' path length, the approximated surfaces) ---------------


def sampling_matrix(gl):
    """glrenderer.cc loadGLMatrices: modelview · projection (float), scaled to pixels."""
    m1 = np.asarray(gl.glGetFloatv(C.GL_MODELVIEW_MATRIX), _F).reshape(4, 4)
    m2 = np.asarray(gl.glGetFloatv(C.GL_PROJECTION_MATRIX), _F).reshape(4, 4)
    vp = [int(v) for v in np.asarray(gl.glGetIntegerv(C.GL_VIEWPORT)).reshape(-1)[:4]]
    vmat = (m1.astype(np.float64) @ m2.astype(np.float64)).astype(_F)  # row vectors
    xs, ys = _F(0.5 * vp[2]), _F(0.5 * vp[3])
    smat = np.zeros((4, 4), _F)
    smat[:, 0] = vmat[:, 0] * xs
    smat[:, 1] = vmat[:, 1] * ys
    smat[:, 3] = vmat[:, 3]
    return vmat, smat


def _project(points: np.ndarray, rational: bool, ncoords: int, smat) -> np.ndarray | None:
    """xformSampling then project (x/w, y/w) of control points; None if w crosses 0."""
    p = points.astype(np.float64)
    if ncoords == 3 or (ncoords == 4 and rational):
        h = p[:, :4] if rational else np.hstack([p[:, :3], np.ones((len(p), 1))])
    else:
        h = np.hstack([p[:, :min(ncoords, 3)], np.zeros((len(p), 3 - min(ncoords, 3))),
                       np.ones((len(p), 1))])
    s = (h @ smat.astype(np.float64)).astype(_F)
    w = s[:, 3]
    if np.any(w <= 0) and np.any(w >= 0) and not np.all(w > 0):
        if not (np.all(w > 0) or np.all(w < 0)):
            return None
    return (s[:, :2] / w[:, None]).astype(_F)


def partial_velocity(proj: np.ndarray, order: int, part: int, range_: float) -> float:
    """Mapdesc::calcPartialVelocity for a 1-D control polygon: the bound on |d^part p|."""
    p = proj.astype(np.float64)
    for k in range(part):
        p = (order - 1 - k) * (p[1:] - p[:-1])
    mag = float(np.sqrt((p * p).sum(axis=1)).max()) if len(p) else 0.0
    return mag / (range_ ** part) if range_ else 0.0


def path_length_steps(quilt: Quilt, smat, pixel_tolerance: float, maxrate: float,
                      axis: int, lo: float, hi: float) -> int:
    """An approximation of libGLU's path-length step count along one direction."""
    ps, dirs = quilt.segment()
    (s0, o0, a0, b0) = dirs[0]
    rational = MAPS[quilt.type][0] == 1
    if len(dirs) == 1:
        rows = [quilt.cpts[ps + np.arange(o0)[:, None] * s0 + np.arange(quilt.ncoords)]]
    else:
        (s1, o1, _, _) = dirs[1]
        grid = quilt.cpts[ps + np.arange(o0)[:, None, None] * s0
                          + np.arange(o1)[None, :, None] * s1 + np.arange(quilt.ncoords)]
        rows = [grid[:, j] for j in range(o1)] if axis == 0 else [grid[i] for i in range(o0)]
    rng = hi - lo
    best = 0.0
    for r in rows:
        pr = _project(r, rational, quilt.ncoords, smat)
        if pr is None:
            return max(int(maxrate), 1)
        best = max(best, partial_velocity(pr, len(r), 1, rng))
    if best <= 0:
        return 1
    step = pixel_tolerance / best
    n = 1 + int(rng / step)
    return max(1, min(n, int(maxrate) if maxrate > 0 else n))


def cull_reject(quilts: list[Quilt], cmat) -> bool:
    """Mapdesc::xformAndCullCheck: every control point outside one clip plane."""
    for q in quilts:
        if q.type not in SAMPLED:
            continue
        rational = MAPS[q.type][0] == 1
        pts = q.cpts.reshape(-1, q.ncoords).astype(np.float64)
        h = pts[:, :4] if rational else np.hstack([pts[:, :3], np.ones((len(pts), 1))])
        c = h @ cmat.astype(np.float64)
        w = c[:, 3:4]
        out = np.concatenate([c[:, :3] > w, c[:, :3] < -w], axis=1)
        if out.all(axis=0).any():
            return True
    return False


def steps_domain(rate: float, span) -> int:
    """subdivider.cc: (int)(domain_distance_rate * (ptb - pta)), at least 1 (float)."""
    n = int(_F(_F(rate) * _F(span)))
    return n if n > 0 else 1


# --- the renderer: nurbstess.cc's state machine, glrenderer.cc's properties ------------

GLU_INVALID_ENUM, GLU_INVALID_VALUE = 100900, 100901
GLU_AUTO_LOAD_MATRIX, GLU_CULLING, GLU_PARAMETRIC_TOLERANCE = 100200, 100201, 100202
GLU_SAMPLING_TOLERANCE, GLU_DISPLAY_MODE, GLU_SAMPLING_METHOD = 100203, 100204, 100205
GLU_U_STEP, GLU_V_STEP, GLU_NURBS_MODE = 100206, 100207, 100160
GLU_PATH_LENGTH, GLU_PARAMETRIC_ERROR, GLU_DOMAIN_DISTANCE = 100215, 100216, 100217
GLU_OBJECT_PARAMETRIC_ERROR, GLU_OBJECT_PATH_LENGTH = 100208, 100209
GLU_FILL, GLU_OUTLINE_POLYGON, GLU_OUTLINE_PATCH = 100012, 100240, 100241
GLU_NURBS_RENDERER, GLU_NURBS_TESSELLATOR = 100162, 100161
_METHODS = {GLU_PATH_LENGTH: N_PATHLENGTH, GLU_PARAMETRIC_ERROR: N_PARAMETRICDISTANCE,
            GLU_DOMAIN_DISTANCE: N_DOMAINDISTANCE, GLU_OBJECT_PARAMETRIC_ERROR: N_OBJECTSPACE_PARA,
            GLU_OBJECT_PATH_LENGTH: N_OBJECTSPACE_PATH}
_DISPLAY = {GLU_FILL: N_FILL, GLU_OUTLINE_POLYGON: N_OUTLINE_POLY,
            GLU_OUTLINE_PATCH: N_OUTLINE_PATCH}


def _warn(what: str) -> None:
    """A NoEffectWarning once per program: what phong does not reproduce exactly."""
    import warnings

    from phong.gl import _missing

    if what in _missing._warned:
        return
    _missing._warned.add(what)
    warnings.warn(f"phong.gl: {what}", _missing.NoEffectWarning,
                  stacklevel=_missing._caller_level())


def _polygon_modes(gl):
    """(front, back) GL_POLYGON_MODE if this phong.gl models it (a query, no GL error)."""
    from phong.gl import _context
    from phong.gl._errors import Fail

    try:
        values, _ = gl._state_value(_context.current(), C.GL_POLYGON_MODE)
    except (Fail, AttributeError, TypeError):   # not modelled (or not phong.gl.GL)
        return None
    v = [int(x) for x in np.asarray(values).reshape(-1)]
    return (v[0], v[1] if len(v) > 1 else v[0])


class Renderer:
    """One GLUnurbs: properties, the surface / curve / trim state, the drawing."""

    def __init__(self) -> None:
        self.pixel_tolerance = _F(50.0)
        self.error_tolerance = _F(0.5)
        self.culling = _F(N_NOCULLING)
        self.s_steps = _F(100.0)
        self.t_steps = _F(100.0)
        self.sampling_method = _F(N_PATHLENGTH)
        self.display = _F(N_FILL)
        self.u_rate = _F(100.0)
        self.v_rate = _F(100.0)
        self.domain_distance = False
        self.autoload = True
        self.callback_mode = False
        self.error_callback = None
        # GLU_NURBS_TESSELLATOR's callbacks, libGLU's C semantics: name -> fn(values...)
        self.tess_callbacks: dict = {}
        self.loaded = None          # (cmat, smat) from gluLoadSamplingMatrices
        self.loaded_raw = None      # (model, projection, viewport) as given
        self.in_surface = 0
        self.in_curve = 0
        self.in_trim = 0
        self.valid = True
        self.surfaces: list[Quilt] = []
        self.curves: list[Quilt] = []
        self.curve_kind = None
        self.trims = 0
        self.trim_curves = 0
        self.trim_list: list[list] = []   # per gluBeginTrim: its pieces (pwl / nurbs)

    # --- errors (glrenderer.h postError, errorHandler)
    def post(self, code: int) -> None:
        if self.error_callback is not None:
            self.error_callback(code)

    def nurbs_error(self, n: int) -> None:
        self.post(GLU_NURBS_ERROR1 + n - 1)

    # --- properties (glinterface.cc)
    def set_property(self, prop: int, value: float) -> None:
        v = _F(value)
        if prop == GLU_AUTO_LOAD_MATRIX:
            self.autoload = bool(v != 0)
        elif prop == GLU_CULLING:
            self.culling = _F(N_CULLINGON if v != 0.0 else N_NOCULLING)
        elif prop == GLU_SAMPLING_METHOD:
            m = _METHODS.get(float(v)) if float(v) == int(v) else None
            if m is None:
                self.post(GLU_INVALID_VALUE)
                return
            if m == N_DOMAINDISTANCE:
                self.domain_distance = True   # never reset (glinterface.cc)
            if m in (N_OBJECTSPACE_PARA, N_OBJECTSPACE_PATH):
                self.autoload = False
                self.loaded = (None, np.eye(4, dtype=_F))
                self.loaded_raw = "identity"
            self.sampling_method = _F(m)
        elif prop == GLU_SAMPLING_TOLERANCE:
            self.pixel_tolerance = v
        elif prop == GLU_PARAMETRIC_TOLERANCE:
            self.error_tolerance = v
        elif prop == GLU_DISPLAY_MODE:
            d = _DISPLAY.get(float(v)) if float(v) == int(v) else None
            if d is None:
                self.post(GLU_INVALID_VALUE)
                return
            self.display = _F(d)
        elif prop == GLU_U_STEP:
            self.s_steps = _F(0.0) if v < 0 else v
            self.u_rate = v
        elif prop == GLU_V_STEP:
            self.t_steps = _F(0.0) if v < 0 else v
            self.v_rate = v
        elif prop == GLU_NURBS_MODE:
            if float(v) == GLU_NURBS_RENDERER:
                self.callback_mode = False
            elif float(v) == GLU_NURBS_TESSELLATOR:
                self.callback_mode = True
            else:
                self.post(GLU_INVALID_ENUM)
        else:
            self.post(GLU_INVALID_ENUM)

    def get_property(self, prop: int):
        if prop == GLU_AUTO_LOAD_MATRIX:
            return 1.0 if self.autoload else 0.0
        if prop == GLU_CULLING:
            return 1.0 if self.culling == N_CULLINGON else 0.0
        if prop == GLU_SAMPLING_METHOD:
            back = {v: k for k, v in _METHODS.items()}
            return float(back.get(float(self.sampling_method), float(self.sampling_method)))
        if prop == GLU_SAMPLING_TOLERANCE:
            return float(self.pixel_tolerance)
        if prop == GLU_PARAMETRIC_TOLERANCE:
            return float(self.error_tolerance)
        if prop == GLU_U_STEP:
            return float(self.s_steps)
        if prop == GLU_V_STEP:
            return float(self.t_steps)
        if prop == GLU_DISPLAY_MODE:
            if self.display == N_FILL:
                return float(GLU_FILL)
            if self.display == N_OUTLINE_POLY:
                return float(GLU_OUTLINE_POLYGON)
            return float(GLU_OUTLINE_PATCH)
        if prop == GLU_NURBS_MODE:
            return float(GLU_NURBS_TESSELLATOR if self.callback_mode else GLU_NURBS_RENDERER)
        self.post(GLU_INVALID_ENUM)
        return None

    def load_sampling_matrices(self, model, proj, viewport) -> None:
        self.loaded_raw = (np.asarray(model, _F).reshape(-1)[:16],
                           np.asarray(proj, _F).reshape(-1)[:16],
                           [int(x) for x in np.asarray(viewport).reshape(-1)[:4]])
        m1 = np.asarray(model, _F).reshape(4, 4)
        m2 = np.asarray(proj, _F).reshape(4, 4)
        vmat = (m1.astype(np.float64) @ m2.astype(np.float64)).astype(_F)
        vp = [int(x) for x in np.asarray(viewport).reshape(-1)[:4]]
        xs, ys = _F(0.5 * vp[2]), _F(0.5 * vp[3])
        smat = np.zeros((4, 4), _F)
        smat[:, 0] = vmat[:, 0] * xs
        smat[:, 1] = vmat[:, 1] * ys
        smat[:, 3] = vmat[:, 3]
        self.loaded = (vmat, smat)

    def _smat(self, gl):
        """The float sampling matrix libGLU samples with (glrenderer.cc)."""
        if self.loaded_raw == "identity":
            return [[_F(1.0 if i == j else 0.0) for j in range(4)] for i in range(4)]
        if self.autoload or self.loaded_raw is None:
            m1 = np.asarray(gl.glGetFloatv(C.GL_MODELVIEW_MATRIX), _F).reshape(-1)
            m2 = np.asarray(gl.glGetFloatv(C.GL_PROJECTION_MATRIX), _F).reshape(-1)
            vp = [int(v) for v in np.asarray(gl.glGetIntegerv(C.GL_VIEWPORT)).reshape(-1)[:4]]
            return gl_sampling_matrix(m1, m2, vp)[1]
        return gl_sampling_matrix(*self.loaded_raw)[1]

    def _matrices(self, gl):
        if self.autoload or self.loaded is None:
            vmat, smat = sampling_matrix(gl)
            if self.autoload:
                return vmat, smat
            return vmat, smat
        return self.loaded

    # --- nurbstess.cc's state machine
    def begin_surface(self, gl) -> None:
        if self.in_surface:
            self.nurbs_error(27)
            self.end_surface(gl)
        self.in_surface = 1
        self.valid = True
        self.surfaces = []
        self.trims = 0
        self.trim_list = []

    def end_surface(self, gl) -> None:
        if self.in_trim:
            self.nurbs_error(12)
            self.end_trim()
        if not self.in_surface:
            self.nurbs_error(13)
            return
        self.in_surface = 0
        surfaces, self.surfaces = self.surfaces, []
        if not self.valid or not surfaces:
            return
        try:
            self._draw_surfaces(gl, surfaces[::-1])   # addQuilt prepends
        except NurbsError as e:
            self.nurbs_error(e.n)

    def surface(self, gl, sknots, tknots, s_stride, t_stride, ctl, sorder, torder, type_):
        if type_ not in MAPS:
            self.nurbs_error(35)
            self.valid = False
            return
        if s_stride < 0 or t_stride < 0:
            self.nurbs_error(34)
            self.valid = False
            return
        for knots, order in ((sknots, sorder), (tknots, torder)):
            status = validate_knots([_F(k) for k in knots], order)
            if status:
                self.nurbs_error(status)
                return
        quilt = make_surface(sknots, tknots, s_stride, t_stride, ctl, sorder, torder, type_)
        auto = not self.in_surface
        if auto:
            self.begin_surface(gl)
            self.in_surface = 2
        self.surfaces.append(quilt)
        if auto:
            self.end_surface(gl)

    def begin_curve(self, gl) -> None:
        if self.in_curve:
            self.nurbs_error(6)
            self.end_curve(gl)
        self.in_curve = 1
        self.curve_kind = None
        if not self.in_trim:
            self.valid = True
            self.curves = []

    def end_curve(self, gl) -> None:
        if not self.in_curve:
            self.nurbs_error(7)
            return
        self.in_curve = 0
        if self.in_trim:
            self.trim_curves += 1
            return
        curves, self.curves = self.curves, []
        if not self.valid:
            return
        if self.curve_kind != "nurbs":   # nurbstess.cc: only NURBS curves are drawn
            self.nurbs_error(9)
            return
        if curves:
            self._draw_curves(gl, curves[::-1])

    def curve(self, gl, knots, stride, ctl, order, type_) -> None:
        if type_ not in MAPS and type_ not in (100210, 100211):
            self.nurbs_error(35)
            self.valid = False
            return
        if stride < 0:
            self.nurbs_error(34)
            self.valid = False
            return
        status = validate_knots([_F(k) for k in knots], order)
        if status:
            self.nurbs_error(status)
            return
        auto = not self.in_curve
        if auto:
            self.begin_curve(gl)
            self.in_curve = 2
        if self.curve_kind is None:
            self.curve_kind = "nurbs"
        elif self.curve_kind != "nurbs":
            self.nurbs_error(24)
            self.valid = False
            return
        if not self.in_trim:
            self.curves.append(make_curve(knots, stride, ctl, order, type_))
        elif type_ in (100210, 100211) and self.trim_list:
            nc = 2 if type_ == 100210 else 3
            n = len(knots) - order
            pts = read_controls(ctl, (n - 1) * stride + nc)
            q = Quilt(type_, nc, [_Knotspec(knots, stride, order)], pts)
            self.trim_list[-1].append(("nurbs", q, nc == 3))
        if auto:
            self.end_curve(gl)

    def pwl_curve(self, gl, count: int, stride: int, type_: int, data=None) -> None:
        if type_ not in (100210, 100211):
            self.nurbs_error(22)
            self.valid = False
            return
        if count < 0:
            self.nurbs_error(33)
            self.valid = False
            return
        if stride < 0:
            self.nurbs_error(34)
            self.valid = False
            return
        if not self.in_trim:
            self.nurbs_error(19)
            return
        auto = not self.in_curve
        if auto:
            self.begin_curve(gl)
            self.in_curve = 2
        if self.curve_kind is None:
            self.curve_kind = "pwl"
        elif self.curve_kind != "pwl":
            self.nurbs_error(21)
            self.valid = False
            return
        if data is not None and self.trim_list:
            nc = 2 if type_ == 100210 else 3
            a = np.asarray(data, np.float64).reshape(-1).astype(_F)
            idx = np.arange(count)[:, None] * stride + np.arange(nc)
            pts = a[idx]
            if nc == 3:
                pts = (pts[:, :2] / pts[:, 2:3]).astype(_F)
            self.trim_list[-1].append(("pwl", pts))
        if auto:
            self.end_curve(gl)

    def begin_trim(self, gl) -> None:
        if not self.in_surface:
            self.nurbs_error(15)
            self.begin_surface(gl)
            self.in_surface = 2
        if self.in_trim:
            self.nurbs_error(16)
            self.end_trim()
        self.in_trim = 1
        self.trim_curves = 0
        self.trim_list.append([])

    def end_trim(self) -> None:
        if not self.in_trim:
            self.nurbs_error(17)
            return
        self.in_trim = 0
        if self.trim_curves == 0:
            self.nurbs_error(18)
            self.valid = False
        self.trims += 1

    # --- drawing
    def _draw_surfaces(self, gl, quilts: list[Quilt]) -> None:
        vmat, smat = self._matrices(gl)
        if self.culling == N_CULLINGON and vmat is not None and cull_reject(quilts, vmat):
            return
        slo, shi, spts = get_range(quilts, 0)
        tlo, thi, tpts = get_range(quilts, 1)
        optimize = self.domain_distance and self.display != N_OUTLINE_PATCH
        if self.trims:
            if not _trim().draw_trimmed(self, gl, quilts, spts, tpts, self._smat(gl)):
                why = "; ".join(sorted(getattr(self, "trim_approx", ()) or
                                       {"the trim could not be followed"}))
                _warn("a trimmed gluNurbsSurface is approximated (" + why + "): phong "
                      "keeps libGLU's trim tessellation and trimmed region, the "
                      "triangles there may differ (docs/GL-SEMANTICS.md §19)")
            return
        outline_ok = True
        if (not optimize and not self.trims and outline_ok
                and self._path_length_exact(gl, quilts, spts, tpts)):
            return
        if not optimize:
            why = ("trimmed" if self.trims else "an outline display mode"
                   if self.display != N_FILL else getattr(self, "unsupported", "?"))
            _warn(f"this gluNurbsSurface is approximated ({why}): phong draws a uniform "
                  "grid per Bézier patch where libGLU subdivides; its triangles differ")
        if self.callback_mode:
            self._callback_surfaces(gl, quilts, spts, tpts, optimize, smat)
            return
        wire = self.display != N_FILL
        gl.glPushAttrib(C.GL_EVAL_BIT)
        modes = _polygon_modes(gl)      # glsurfeval.cc saves GL_POLYGON_MODE, sets, restores
        if modes is not None or wire:
            gl.glPolygonMode(C.GL_FRONT_AND_BACK, C.GL_LINE if wire else C.GL_FILL)
        vertex = next((q for q in quilts if q.type in SAMPLED), quilts[0])
        for i in range(len(spts) - 1):
            for j in range(len(tpts) - 1):
                pta, ptb = (spts[i], tpts[j]), (spts[i + 1], tpts[j + 1])
                for q in quilts:
                    q.select(pta, ptb)
                    ps, ((us, uo, u0, u1), (vs, vo, v0, v1)) = q.segment()
                    gl.glMap2f(q.type, float(u0), float(u1), us, uo, float(v0), float(v1),
                               vs, vo, q.cpts[ps:])
                    gl.glEnable(q.type)
                if optimize:
                    nu = steps_domain(self.u_rate, ptb[0] - pta[0])
                    nv = steps_domain(self.v_rate, ptb[1] - pta[1])
                else:
                    nu = path_length_steps(vertex, smat, float(self.pixel_tolerance),
                                           float(self.s_steps), 0, float(pta[0]), float(ptb[0]))
                    nv = path_length_steps(vertex, smat, float(self.pixel_tolerance),
                                           float(self.t_steps), 1, float(pta[1]), float(ptb[1]))
                gl.glMapGrid2d(nu, float(pta[0]), float(ptb[0]), nv, float(ptb[1]), float(pta[1]))
                if wire:
                    gl.glEvalMesh2(C.GL_LINE, 0, nu, 0, nv)
                else:
                    gl.glEvalMesh2(C.GL_FILL, 0, nu, 0, nv)
        gl.glPopAttrib()
        if modes is not None or wire:
            front, back = modes if modes is not None else (C.GL_FILL, C.GL_FILL)
            gl.glPolygonMode(C.GL_FRONT, front)
            gl.glPolygonMode(C.GL_BACK, back)

    def _draw_curves(self, gl, quilts: list[Quilt]) -> None:
        """curvesub.cc drawCurves: per Bézier segment the maps, then samplingSplit."""
        _draw_curves(self, gl, quilts)


# --- GLU_NURBS_TESSELLATOR: glsurfeval.cc's output_triangles path and insurfeval.cc's
# evaluation machines (float arithmetic, the same order of operations) --------------------

_KIND = {C.GL_MAP2_VERTEX_3: 0, C.GL_MAP2_VERTEX_4: 0, C.GL_MAP2_NORMAL: 1,
         C.GL_MAP2_COLOR_4: 2, C.GL_MAP2_INDEX: 2}
MYZERO, MYDELTA = 0.000001, 0.001


def pre_evaluate(order: int, vprime):
    """inPreEvaluate: the Bernstein values C[n, j](v'), float."""
    if order == 1:
        return [_F(1.0)]
    one_minus = _F(1) - vprime
    coeff = [one_minus, vprime] + [_F(0)] * (order - 2)
    for i in range(2, order):
        oldval = _F(coeff[0] * vprime)
        coeff[0] = _F(one_minus * coeff[0])
        for j in range(1, i):
            temp = oldval
            oldval = _F(coeff[j] * vprime)
            coeff[j] = _F(temp + _F(one_minus * coeff[j]))
        coeff[i] = oldval
    return coeff


def pre_evaluate_with_deriv(order: int, vprime):
    """inPreEvaluateWithDeriv: values and (unscaled) derivatives, float."""
    one_minus = _F(1) - vprime
    if order == 1:
        return [_F(1.0)], [_F(0.0)]
    if order == 2:
        return [one_minus, vprime], [_F(-1.0), _F(1.0)]
    coeff = [one_minus, vprime] + [_F(0)] * (order - 2)
    deriv = [_F(0)] * order
    i = 2
    while i < order - 1:
        oldval = _F(coeff[0] * vprime)
        coeff[0] = _F(one_minus * coeff[0])
        for j in range(1, i):
            temp = oldval
            oldval = _F(coeff[j] * vprime)
            coeff[j] = _F(temp + _F(one_minus * coeff[j]))
        coeff[i] = oldval
        i += 1
    deriv[0] = -coeff[0]
    j = 1
    while True:
        deriv[j] = _F(coeff[j - 1] - coeff[j])
        j += 1
        if not j < order - 1:
            break
    deriv[j] = coeff[j - 1]
    oldval = _F(coeff[0] * vprime)
    coeff[0] = _F(one_minus * coeff[0])
    for j in range(1, i):
        temp = oldval
        oldval = _F(coeff[j] * vprime)
        coeff[j] = _F(temp + _F(one_minus * coeff[j]))
    coeff[i] = oldval
    return coeff, deriv


class _EvalMachine:
    """insurfeval.cc's surfEvalMachine: one map, with the cached coefficients."""

    def __init__(self) -> None:
        self.uprime = self.vprime = _F(-1.0)
        self.k = 0

    def load(self, k, u1, u2, uorder, v1, v2, vorder, pts) -> None:
        self.uprime = self.vprime = _F(-1.0)
        self.k, self.u1, self.u2, self.uorder = k, _F(u1), _F(u2), uorder
        self.v1, self.v2, self.vorder = _F(v1), _F(v2), vorder
        self.pts = pts   # (uorder, vorder, k) float32
        # the coefficient arrays persist between calls, as the C struct's (values-only
        # evaluations leave the derivatives as they were)
        self.ucoeff = [_F(0)] * uorder
        self.uderiv = [_F(0)] * uorder
        self.vcoeff = [_F(0)] * vorder
        self.vderiv = [_F(0)] * vorder

    def _primes(self, u, v):
        return (_F(_F(u - self.u1) / _F(self.u2 - self.u1)),
                _F(_F(v - self.v1) / _F(self.v2 - self.v1)))

    def domain(self, u, v):
        """inDoDomain2EM: the point."""
        if self.u2 == self.u1 or self.v2 == self.v1:
            return [_F(0)] * self.k
        up, vp = self._primes(u, v)
        if self.uprime != up:
            self.ucoeff = pre_evaluate(self.uorder, up)
            self.uprime = up
        if self.vprime != vp:
            self.vcoeff = pre_evaluate(self.vorder, vp)
            self.vprime = vp
        out = []
        for j in range(self.k):
            r = _F(0)
            for row in range(self.uorder):
                p = _F(self.vcoeff[0] * self.pts[row, 0, j])
                for col in range(1, self.vorder):
                    p = _F(p + _F(self.vcoeff[col] * self.pts[row, col, j]))
                r = _F(r + _F(self.ucoeff[row] * p))
            out.append(r)
        return out

    def domain_derivs(self, u, v):
        """inDoDomain2WithDerivsEM: point, ∂/∂u, ∂/∂v (unscaled)."""
        if self.u2 == self.u1 or self.v2 == self.v1:
            z = [_F(0)] * self.k
            return z, list(z), list(z)
        up, vp = self._primes(u, v)
        if self.uprime != up:
            self.ucoeff, self.uderiv = pre_evaluate_with_deriv(self.uorder, up)
            self.uprime = up
        if self.vprime != vp:
            self.vcoeff, self.vderiv = pre_evaluate_with_deriv(self.vorder, vp)
            self.vprime = vp
        pt, du, dv = [], [], []
        for j in range(self.k):
            r = a = b = _F(0)
            for row in range(self.uorder):
                d = self.pts[row, 0, j]
                p = _F(self.vcoeff[0] * d)
                pdv = _F(self.vderiv[0] * d)
                for col in range(1, self.vorder):
                    d = self.pts[row, col, j]
                    p = _F(p + _F(self.vcoeff[col] * d))
                    pdv = _F(pdv + _F(self.vderiv[col] * d))
                r = _F(r + _F(self.ucoeff[row] * p))
                a = _F(a + _F(self.uderiv[row] * p))
                b = _F(b + _F(self.ucoeff[row] * pdv))
            pt.append(r)
            du.append(a)
            dv.append(b)
        return pt, du, dv


def _first_partials(p, pu, pv) -> None:
    for i in range(3):
        pu[i] = _F(_F(pu[i] * p[3]) - _F(pu[3] * p[i]))
    for i in range(3):
        pv[i] = _F(_F(pv[i] * p[3]) - _F(pv[3] * p[i]))


def _normal2(pu, pv):
    n0 = _F(_F(pu[1] * pv[2]) - _F(pu[2] * pv[1]))
    n1 = _F(_F(pu[2] * pv[0]) - _F(pu[0] * pv[2]))
    n2 = _F(_F(pu[0] * pv[1]) - _F(pu[1] * pv[0]))
    mag = _F(math.sqrt(float(_F(_F(_F(n0 * n0) + _F(n1 * n1)) + _F(n2 * n2)))))
    if mag == 0:
        return [n0, n1, n2]
    return [_F(n0 / mag), _F(n1 / mag), _F(n2 / mag)]


def _small(d) -> bool:
    return all(abs(float(x)) <= MYZERO for x in d[:3])


class _CallbackEvaluator:
    """The output_triangles evaluator: patches (bezierPatchMesh) then their strips."""

    def __init__(self, r: Renderer) -> None:
        self.r = r
        cb = r.tess_callbacks
        self.auto_normal = "normal" in cb
        self.flags = {0: False, 1: False, 2: False, 3: False}
        self.em = {0: _EvalMachine(), 1: _EvalMachine(), 2: _EvalMachine(), 3: _EvalMachine()}

    def call(self, name, *args) -> None:
        fn = self.r.tess_callbacks.get(name)
        if fn is not None:
            fn(*args)

    def evaluate(self, bpm) -> None:
        for kind, (k, u1, u2, uo, v1, v2, vo, pts) in sorted(bpm["patches"].items()):
            self.em[kind].load(k, u1, u2, uo, v1, v2, vo, pts)
            self.flags[kind] = True
        for type_, uvs in bpm["strips"]:
            self.call("begin", type_)
            for u, v in uvs:
                self.coord(u, v)
            self.call("end")

    def coord(self, u, v) -> None:
        """inDoEvalCoord2EM."""
        em, flags = self.em, self.flags
        if flags[3]:
            self.call("texcoord", em[3].domain(u, v))
        if flags[2]:
            self.call("color", em[2].domain(u, v))
        vx = em[0]
        if flags[1]:
            self.call("normal", em[1].domain(u, v))
            if flags[0]:
                p = vx.domain(u, v)
                self.call("vertex", self._vertex(p, u, v))
        elif self.auto_normal:
            p, du, dv = vx.domain_derivs(u, v)
            if vx.k == 4:
                _first_partials(p, du, dv)
            if _small(dv):
                span = float(vx.u2 - vx.u1)
                u = _F(u + MYDELTA * span) if u - MYDELTA * span < vx.u1 else \
                    _F(u - MYDELTA * span)
                _, _, dv = vx.domain_derivs(u, v)
                if vx.k == 4:
                    _first_partials(p, du, dv)
            elif _small(du):
                span = float(vx.v2 - vx.v1)
                v = _F(v + MYDELTA * span) if v - MYDELTA * span < vx.v1 else \
                    _F(v - MYDELTA * span)
                _, du, _ = vx.domain_derivs(u, v)
                if vx.k == 4:
                    _first_partials(p, du, dv)
            n = _normal2(du, dv)
            self.call("normal", n)
            self.call("vertex", self._vertex(p, u, v))
        elif flags[0]:
            p = vx.domain(u, v)
            self.call("vertex", self._vertex(p, u, v))

    @staticmethod
    def _vertex(p, u, v):
        out = list(p[:3]) if len(p) >= 3 else list(p) + [_F(0)] * (3 - len(p))
        if len(p) == 4:
            out = [_F(p[0] / p[3]), _F(p[1] / p[3]), _F(p[2] / p[3])]
        return out + [_F(u), _F(v)]


def _mesh_strips(nu, u0, u1, nv, v0, v1):
    """glsurfeval.cc mapmesh2f with output_triangles: quad strips of (u, v)."""
    u0, u1, v0, v1 = _F(u0), _F(u1), _F(v0), _F(v1)
    du = _F(_F(u1 - u0) / _F(nu))
    dv = _F(_F(v1 - v0) / _F(nv))
    strips = []
    if nu >= nv:
        for i in range(nu):
            a = u1 if i == nu else _F(u0 + _F(_F(i) * du))
            b = u1 if i + 1 == nu else _F(u0 + _F(_F(i + 1) * du))
            uvs = []
            for j in range(nv, -1, -1):
                vv = v1 if j == nv else _F(v0 + _F(_F(j) * dv))
                uvs += [(a, vv), (b, vv)]
            strips.append((C.GL_QUAD_STRIP, uvs))
    else:
        for i in range(nv):
            a = v1 if i == nv else _F(v0 + _F(_F(i) * dv))
            b = v1 if i + 1 == nv else _F(v0 + _F(_F(i + 1) * dv))
            uvs = []
            for j in range(nu, -1, -1):
                uu = u1 if j == nu else _F(u0 + _F(_F(j) * du))
                uvs += [(uu, b), (uu, a)]
            strips.append((C.GL_QUAD_STRIP, uvs))
    return strips


def _callback_surfaces(self, gl, quilts, spts, tpts, optimize, smat) -> None:
    """GLU_NURBS_TESSELLATOR: the primitives go to the GLU_NURBS_* callbacks."""
    bpms: list[dict] = []   # bezierPatchMeshListInsert prepends: evaluated last first
    vertex = next((q for q in quilts if q.type in SAMPLED), quilts[0])
    for i in range(len(spts) - 1):
        for j in range(len(tpts) - 1):
            pta, ptb = (spts[i], tpts[j]), (spts[i + 1], tpts[j + 1])
            for q in quilts:
                q.select(pta, ptb)
                ps, ((us, uo, u0, u1), (vs, vo, v0, v1)) = q.segment()
                kind = _KIND.get(q.type, 3)
                if not bpms or kind in bpms[-1]["patches"]:
                    bpms.append({"patches": {}, "strips": []})
                k = q.ncoords
                idx = ps + np.arange(uo)[:, None, None] * us + np.arange(vo)[None, :, None] * vs \
                    + np.arange(k)
                bpms[-1]["patches"][kind] = (k, u0, u1, uo, v0, v1, vo, q.cpts[idx])
                gl.glEnable(q.type)       # glsurfeval.cc enable() calls GL in this mode too
            if optimize:
                nu = steps_domain(self.u_rate, ptb[0] - pta[0])
                nv = steps_domain(self.v_rate, ptb[1] - pta[1])
            else:
                nu = path_length_steps(vertex, smat, float(self.pixel_tolerance),
                                       float(self.s_steps), 0, float(pta[0]), float(ptb[0]))
                nv = path_length_steps(vertex, smat, float(self.pixel_tolerance),
                                       float(self.t_steps), 1, float(pta[1]), float(ptb[1]))
            bpms[-1]["strips"] += _mesh_strips(nu, pta[0], ptb[0], nv, ptb[1], pta[1])
    ev = _CallbackEvaluator(self)
    for bpm in reversed(bpms):
        ev.evaluate(bpm)


Renderer._callback_surfaces = _callback_surfaces


# --- GLU_PATH_LENGTH on an untrimmed surface: the subdivider's path for rectangular cells
# (patch.cc getstepsize, arctess.cc pwl_*, slicer.cc slice_new / triangulateRect*,
# glsurfeval.cc evalUStrip / evalVStrip), float arithmetic as libnurbs -------------------


class _Unsupported(Exception):
    """A case this port does not follow (sampling subdivision, ...): approximate it."""


def gl_sampling_matrix(m1, m2, viewport):
    """glrenderer.cc multmatrix4d + loadSamplingMatrix, in float: smat[4][4]."""
    m1 = [[_F(x) for x in m1[4 * i:4 * i + 4]] for i in range(4)]
    m2 = [[_F(x) for x in m2[4 * i:4 * i + 4]] for i in range(4)]
    vmat = [[_F(0)] * 4 for _ in range(4)]
    for i in range(4):
        b = m1[i]
        for j in range(4):
            acc = _F(b[0] * m2[0][j])
            acc = _F(acc + _F(b[1] * m2[1][j]))
            acc = _F(acc + _F(b[2] * m2[2][j]))
            vmat[i][j] = _F(acc + _F(b[3] * m2[3][j]))
    xs, ys = _F(0.5 * _F(viewport[2])), _F(0.5 * _F(viewport[3]))
    smat = [[_F(0)] * 4 for _ in range(4)]
    for i in range(4):
        smat[i][0] = _F(vmat[i][0] * xs)
        smat[i][1] = _F(vmat[i][1] * ys)
        smat[i][3] = vmat[i][3]
    return vmat, smat


def _homogeneous_sampling(q: Quilt, pts, smat):
    """Mapdesc::xformSampling: control points (uorder, vorder, k) -> homogeneous
    sampling-space points (uorder, vorder, inhcoords + 1), float."""
    rational = MAPS[q.type][0] == 1
    uo, vo, k = pts.shape
    inh = k - 1 if rational else k
    out = np.zeros((uo, vo, inh + 1), _F)
    for i in range(uo):
        for j in range(vo):
            sp = pts[i, j]
            for c in range(inh + 1):
                acc = _F(sp[0] * smat[0][c])
                if rational:
                    for rr in range(1, k):
                        acc = _F(acc + _F(sp[rr] * smat[rr][c]))
                else:
                    for rr in range(1, inh):
                        acc = _F(acc + _F(sp[rr] * smat[rr][c]))
                    acc = _F(acc + smat[inh][c])
                out[i, j, c] = acc
    return out


def _project_sampling(h):
    """Mapdesc::project: x/w (per inhomogeneous coordinate), None if w changes sign."""
    uo, vo, hc = h.shape
    inh = hc - 1
    out = np.zeros((uo, vo, inh), _F)
    w0 = h[0, 0, inh]
    s0 = 1 if w0 > 0 else (-1 if w0 < 0 else 0)
    for i in range(uo):
        for j in range(vo):
            w = h[i, j, inh]
            sg = 1 if w > 0 else (-1 if w < 0 else 0)
            if sg != s0:
                return None
            for c in range(inh):
                out[i, j, c] = _F(h[i, j, c] / w)
    return out


def _xform_sampling(q: Quilt, pts, smat):
    return _project_sampling(_homogeneous_sampling(q, pts, smat))


def _subdivide(spts, param: int, d):
    """Mapdesc::subdivide (de Casteljau in float) along param at d: (lower, upper)."""
    v = _F(d)
    mv = _F(1.0 - float(v))
    src = spts.copy() if param == 0 else spts.transpose(1, 0, 2).copy()
    dst = np.zeros_like(src)
    n = src.shape[0]
    for row in range(src.shape[1]):
        col = src[:, row]
        out = dst[:, row]
        for lvl in range(n):
            out[lvl] = col[0]
            for q in range(n - 1 - lvl):
                col[q] = (col[q] * mv + col[q + 1] * v).astype(_F)
        src[:, row] = col
    if param == 1:
        return dst.transpose(1, 0, 2).copy(), src.transpose(1, 0, 2).copy()
    return dst, src


def _partial_velocity2(tmp, spartial: int, tpartial: int, srange, trange, side: int):
    """Mapdesc::calcPartialVelocity (2-D): max |partial|, and the first / last rows or
    columns' maxima (side 0: columns, 1: rows)."""
    t = tmp.astype(_F).copy()
    nrows, ncols, inh = t.shape
    for p in range(spartial):
        for i in range(nrows - 1 - p):
            t[i] = (t[i + 1] - t[i]).astype(_F)
    nr = nrows - spartial
    for p in range(tpartial):
        for j in range(ncols - 1 - p):
            t[:nr, j] = (t[:nr, j + 1] - t[:nr, j]).astype(_F)
    nc = ncols - tpartial
    mag = np.zeros((nr, nc), _F)
    mx = _F(0)
    for i in range(nr):
        for j in range(nc):
            m = _F(0)
            for kk in range(inh):
                m = _F(m + _F(t[i, j, kk] * t[i, j, kk]))
            mag[i, j] = m
            if m > mx:
                mx = m
    fac = _F(1.0)
    invs, invt = _F(1.0 / float(srange)), _F(1.0 / float(trange))
    for s in range(nrows - 1, nrows - 1 - spartial, -1):
        fac = _F(fac * _F(_F(s) * invs))
    for s in range(ncols - 1, ncols - 1 - tpartial, -1):
        fac = _F(fac * _F(_F(s) * invt))
    dist = [_F(0), _F(0)]
    if side == 0:
        for i in range(nr):
            if mag[i, 0] > dist[0]:
                dist[0] = mag[i, 0]
            if mag[i, nc - 1] > dist[1]:
                dist[1] = mag[i, nc - 1]
    else:
        for j in range(nc):
            if mag[0, j] > dist[0]:
                dist[0] = mag[0, j]
            if mag[nr - 1, j] > dist[1]:
                dist[1] = mag[nr - 1, j]
    dist = [_F(fac * _F(math.sqrt(float(d)))) for d in dist]
    return _F(fac * _F(math.sqrt(float(mx)))), dist


class _Spec:
    __slots__ = ("range", "stepsize", "sidestep", "minstepsize", "needs")

    def __init__(self, lo, hi) -> None:
        self.range = (_F(lo), _F(hi), _F(_F(hi) - _F(lo)))
        self.stepsize = self.range[2]
        self.sidestep = [self.range[2], self.range[2]]
        self.minstepsize = _F(0)
        self.needs = False

    def single(self) -> None:
        a = _F(abs(self.range[2]))
        self.stepsize, self.sidestep = a, [a, a]

    def fixed(self, mx) -> None:
        st = _F(self.range[2] / _F(mx)) if mx >= 1.0 else self.range[2]
        st = _F(-st) if st < 0 else st
        self.stepsize, self.sidestep, self.minstepsize = st, [st, st], st


def _patch_steps(r: Renderer, patch: dict):
    """Patch::getstepsize for one quilt's patch (its sampling-space points): specs."""
    q = patch["q"]
    s0, s1 = _Spec(patch["range"][0], patch["range"][1]), \
        _Spec(patch["range"][2], patch["range"][3])
    method = float(r.sampling_method)
    sampled = q.type in SAMPLED
    maxs, maxt = r.s_steps, r.t_steps
    if not sampled:
        s0.single()
        s1.single()
        return s0, s1
    if method == N_DOMAINDISTANCE:
        s0.fixed(_F(maxs * s0.range[2]))
        s1.fixed(_F(maxt * s1.range[2]))
        return s0, s1
    if method not in (N_PATHLENGTH, N_OBJECTSPACE_PATH, N_PARAMETRICDISTANCE,
                      N_OBJECTSPACE_PARA):
        raise _Unsupported("sampling method")
    tmp = _project_sampling(patch["spts"])
    if tmp is None:
        s0.fixed(maxs)
        s1.fixed(maxt)
        return s0, s1
    t1 = r.pixel_tolerance
    s0.minstepsize = _F(s0.range[2] / maxs) if maxs > 0.0 else _F(0)
    s1.minstepsize = _F(s1.range[2] / maxt) if maxt > 0.0 else _F(0)
    if method in (N_PARAMETRICDISTANCE, N_OBJECTSPACE_PARA):
        _parametric_steps(r, tmp, s0, s1)
    else:
        _path_steps(t1, tmp, s0, s1)
    if s0.stepsize < s0.minstepsize:
        s0.needs = True
    if s1.stepsize < s1.minstepsize:
        s1.needs = True
    return s0, s1


def _parametric_steps(r: Renderer, tmp, s0: _Spec, s1: _Spec) -> None:
    """patch.cc, GLU_PARAMETRIC_ERROR: steps bounding the distance to the tessellant."""
    t2 = r.error_tolerance
    r0, r1 = s0.range[2], s1.range[2]
    ss, ssv = _partial_velocity2(tmp, 2, 0, r0, r1, 0)
    st, _ = _partial_velocity2(tmp, 1, 1, r0, r1, -1)
    tt, ttv = _partial_velocity2(tmp, 0, 2, r0, r1, 1)
    ss, st, tt = (_F(-x) if x < 0 else x for x in (ss, st, tt))

    def sq(x) -> np.float32:
        return _F(math.sqrt(float(_F(x))))

    def sidesteps(v, rng):
        cutoff = _F(2.0 * float(t2) / float(_F(rng * rng)))
        return [sq(2.0 * float(t2) / float(x)) if x > cutoff else rng for x in v]

    if ss != 0.0 and tt != 0.0:
        ttq, ssq = sq(ss), sq(tt)
        ds = sq(_F(_F(_F(_F(4) * t2) * ttq) / _F(_F(ss * ttq) + _F(st * ssq))))
        dt = sq(_F(_F(_F(_F(4) * t2) * ssq) / _F(_F(tt * ssq) + _F(st * ttq))))
        s0.stepsize = ds if ds < r0 else r0
        s0.sidestep = sidesteps(ssv, r0)
        s1.stepsize = dt if dt < r1 else r1
        s1.sidestep = sidesteps(ttv, r1)
    elif ss != 0.0:
        x = _F(r1 * st)
        ds = _F(_F(sq(float(_F(x * x)) + 8.0 * float(t2) * float(ss)) - x) / ss)
        s0.stepsize = ds if ds < r0 else r0
        s0.sidestep = sidesteps(ssv, r0)
        s1.single()
    elif tt != 0.0:
        x = _F(r0 * st)
        dt = _F(_F(sq(float(_F(x * x)) + 8.0 * float(t2) * float(tt)) - x) / tt)
        s0.single()
        s1.stepsize = dt if dt < r1 else r1
        s1.sidestep = sidesteps(ttv, r1)
    else:
        if 4.0 * float(t2) > float(_F(_F(st * r0) * r1)):
            s0.single()
            s1.single()
        else:
            area = _F(4.0 * float(t2) / float(st))
            ds = sq(_F(_F(area * r0) / r1))
            dt = sq(_F(_F(area * r1) / r0))
            s0.stepsize = ds if ds < r0 else r0
            s0.sidestep = [r0, r0]
            s1.stepsize = dt if dt < r1 else r1
            s1.sidestep = [r1, r1]


def _path_steps(t1, tmp, s0: _Spec, s1: _Spec) -> None:
    """patch.cc, GLU_PATH_LENGTH: t / (2 max |∂p|) in each direction, side steps."""
    ms, msv = _partial_velocity2(tmp, 1, 0, s0.range[2], s1.range[2], 0)
    mt, mtv = _partial_velocity2(tmp, 0, 1, s0.range[2], s1.range[2], 1)
    r0, r1 = s0.range[2], s1.range[2]
    if ms != 0.0:
        if mt != 0.0:
            ds = _F(float(t1) / (2.0 * float(ms)))
            dt = _F(float(t1) / (2.0 * float(mt)))
            s0.stepsize = ds if ds < r0 else r0
            s0.sidestep = [_F(_F(_F(1.0) * t1) / msv[0]) if _F(msv[0] * r0) > t1 else r0,
                           _F(_F(_F(1.0) * t1) / msv[1]) if _F(msv[1] * r0) > t1 else r0]
            s1.stepsize = dt if dt < r1 else r1
            s1.sidestep = [_F(_F(_F(1.0) * t1) / mtv[0]) if _F(mtv[0] * r1) > t1 else r1,
                           _F(_F(_F(1.0) * t1) / mtv[1]) if _F(mtv[1] * r1) > t1 else r1]
        else:
            s0.stepsize = _F(t1 / ms) if t1 < _F(ms * r0) else r0
            s0.sidestep = [_F(t1 / msv[0]) if _F(msv[0] * r0) > t1 else r0,
                           _F(t1 / msv[1]) if _F(msv[1] * r0) > t1 else r0]
            s1.single()
    else:
        if mt != 0.0:
            s0.single()
            s1.stepsize = _F(t1 / mt) if t1 < _F(mt * r1) else r1
            s1.sidestep = [_F(t1 / mtv[0]) if _F(mtv[0] * r1) > t1 else r1,
                           _F(t1 / mtv[1]) if _F(mtv[1] * r1) > t1 else r1]
        else:
            s0.single()
            s1.single()


def _steps(large, small, rate) -> int:
    """arctess.cc steps_function."""
    return max(1, 1 + int(_F(_F(large - small) / rate)))


def _pwl_increasing(fixed, a, b, rate, vertical):
    """pwl_right / pwl_bottom: a < b, points from a to b."""
    n = _steps(b, a, rate)
    st = _F(_F(b - a) / _F(n))
    pts, x = [], a
    for _ in range(n):
        pts.append((fixed, x) if vertical else (x, fixed))
        x = _F(x + st)
    pts.append((fixed, b) if vertical else (b, fixed))
    return pts


def _pwl_decreasing(fixed, a, b, rate, vertical):
    """pwl_left / pwl_top: a > b, points from a down to b (filled from the end)."""
    n = _steps(a, b, rate)
    st = _F(_F(a - b) / _F(n))
    pts = [None] * (n + 1)
    x = b
    for i in range(n, 0, -1):
        pts[i] = (fixed, x) if vertical else (x, fixed)
        x = _F(x + st)
    pts[0] = (fixed, a) if vertical else (a, fixed)
    return pts


def _eval_ustrip(sink, n_upper, v_upper, upper, n_lower, v_lower, lower) -> None:
    """glsurfeval.cc evalUStrip (the GL version: fans of coord2f)."""
    if upper[0] <= lower[0]:
        i, j, left = 1, 0, (upper[0], v_upper)
    else:
        i, j, left = 0, 1, (lower[0], v_lower)
    while True:
        if i >= n_upper:
            if j < n_lower - 1:
                sink.begin(C.GL_TRIANGLE_FAN)
                sink.coord(*left)
                while j < n_lower:
                    sink.coord(lower[j], v_lower)
                    j += 1
                sink.end()
            break
        if j >= n_lower:
            if i < n_upper - 1:
                sink.begin(C.GL_TRIANGLE_FAN)
                sink.coord(*left)
                for k in range(n_upper - 1, i - 1, -1):
                    sink.coord(upper[k], v_upper)
                sink.end()
            break
        if upper[i] <= lower[j]:
            sink.begin(C.GL_TRIANGLE_FAN)
            sink.coord(lower[j], v_lower)
            k = i
            while k < n_upper:
                if upper[k] > lower[j]:
                    break
                k += 1
            k -= 1
            for ll in range(k, i - 1, -1):
                sink.coord(upper[ll], v_upper)
            sink.coord(*left)
            sink.end()
            i = k + 1
            left = (upper[k], v_upper)
        else:
            sink.begin(C.GL_TRIANGLE_FAN)
            sink.coord(upper[i], v_upper)
            sink.coord(*left)
            k = j
            while k < n_lower:
                if lower[k] >= upper[i]:
                    break
                sink.coord(lower[k], v_lower)
                k += 1
            sink.end()
            j = k
            left = (lower[j - 1], v_lower)


def _eval_vstrip(sink, n_left, u_left, leftv, n_right, u_right, rightv) -> None:
    """glsurfeval.cc evalVStrip."""
    if leftv[0] <= rightv[0]:
        i, j, bot = 1, 0, (u_left, leftv[0])
    else:
        i, j, bot = 0, 1, (u_right, rightv[0])
    while True:
        if i >= n_left:
            if j < n_right - 1:
                sink.begin(C.GL_TRIANGLE_FAN)
                sink.coord(*bot)
                while j < n_right:
                    sink.coord(u_right, rightv[j])
                    j += 1
                sink.end()
            break
        if j >= n_right:
            if i < n_left - 1:
                sink.begin(C.GL_TRIANGLE_FAN)
                sink.coord(*bot)
                for k in range(n_left - 1, i - 1, -1):
                    sink.coord(u_left, leftv[k])
                sink.end()
            break
        if leftv[i] <= rightv[j]:
            sink.begin(C.GL_TRIANGLE_FAN)
            sink.coord(u_right, rightv[j])
            k = i
            while k < n_left:
                if leftv[k] > rightv[j]:
                    break
                k += 1
            k -= 1
            for ll in range(k, i - 1, -1):
                sink.coord(u_left, leftv[ll])
            sink.coord(*bot)
            sink.end()
            i = k + 1
            bot = (u_left, leftv[k])
        else:
            sink.begin(C.GL_TRIANGLE_FAN)
            sink.coord(u_left, leftv[i])
            sink.coord(*bot)
            k = j
            while k < n_right:
                if rightv[k] >= leftv[i]:
                    break
                sink.coord(u_right, rightv[k])
                k += 1
            sink.end()
            j = k
            bot = (u_right, rightv[j - 1])


def _rect_aux(sink, top, bot, left, right) -> None:
    """slicer.cc triangulateRectAux (pwl arcs as lists of (u, v))."""
    def out(p):
        sink.coord(*p)

    d = len(left) // 2
    nt, nb, nl, nr = len(top), len(bot), len(left), len(right)
    if nt == 2:
        sink.begin(C.GL_TRIANGLE_FAN)
        out(top[0])
        for p in left:
            out(p)
        for i in range(1, nb - 1):
            out(bot[i])
        sink.end()
        sink.begin(C.GL_TRIANGLE_FAN)
        out(bot[nb - 2])
        for p in right:
            out(p)
        sink.end()
        return
    if nb == 2:
        sink.begin(C.GL_TRIANGLE_FAN)
        out(bot[0])
        for p in right:
            out(p)
        for i in range(1, nt - 1):
            out(top[i])
        sink.end()
        sink.begin(C.GL_TRIANGLE_FAN)
        out(top[nt - 2])
        for p in left:
            out(p)
        sink.end()
        return
    sink.begin(C.GL_TRIANGLE_FAN)
    out(top[nt - 2])
    for i in range(d + 1):
        out(left[i])
    sink.end()
    sink.begin(C.GL_TRIANGLE_FAN)
    out(bot[1])
    out(top[nt - 2])
    for i in range(d, nl):
        out(left[i])
    sink.end()
    d = nr // 2
    if d < nr - 1:
        sink.begin(C.GL_TRIANGLE_FAN)
        out(top[1])
        for i in range(d, nr):
            out(right[i])
        sink.end()
    sink.begin(C.GL_TRIANGLE_FAN)
    out(bot[nb - 2])
    for i in range(d + 1):
        out(right[i])
    out(top[1])
    sink.end()
    topd_left, topd_right = nt - 2, 1
    botd_left, botd_right = 1, nb - 2
    if nt < nb:
        delta = nb - nt
        u = delta // 2
        botd_left = 1 + u
        botd_right = nb - 2 - (delta - u)
        if botd_left > 1:
            sink.begin(C.GL_TRIANGLE_FAN)
            out(top[nt - 2])
            for i in range(1, botd_left + 1):
                out(bot[i])
            sink.end()
        if botd_right < nb - 2:
            sink.begin(C.GL_TRIANGLE_FAN)
            out(top[1])
            for i in range(botd_right, nb - 1):
                out(bot[i])
            sink.end()
    elif nt > nb:
        delta = nt - nb
        u = delta // 2
        topd_left = nt - 2 - u
        topd_right = 1 + delta - u
        if topd_left < nt - 2:
            sink.begin(C.GL_TRIANGLE_FAN)
            out(bot[1])
            for i in range(topd_left, nt - 1):
                out(top[i])
            sink.end()
        if topd_right > 1:
            sink.begin(C.GL_TRIANGLE_FAN)
            out(bot[nb - 2])
            for i in range(1, topd_right + 1):
                out(top[i])
            sink.end()
    if topd_left <= topd_right:
        return
    sink.begin(C.GL_QUAD_STRIP)
    j = botd_left
    for i in range(topd_left, topd_right - 1, -1):
        out(top[i])
        out(bot[j])
        j += 1
    sink.end()


def _slice_rect(sink, arcs, du, dv, ulinear: bool, vlinear: bool) -> None:
    """slicer.cc slice_new for a rectangle: arcs = (bottom, right, top, left) point lists
    (each from its tail to its head, counterclockwise)."""
    bottom, right, top, left = arcs
    tails = [a[0] for a in arcs]
    umin = min(p[0] for p in tails)
    umax = max(p[0] for p in tails)
    vmin = min(p[1] for p in tails)
    vmax = max(p[1] for p in tails)
    if umax == umin:
        return
    mydu = _F(-du) if du < 0 else du
    mydv = _F(-dv) if dv < 0 else dv
    nul = 2 if mydu > _F(umax - umin) else 3 + int(_F(_F(umax - umin) / mydu))
    nvl = 2 if mydv >= _F(vmax - vmin) else 2 + int(_F(_F(vmax - vmin) / mydv))
    if nul <= 2 or nvl <= 2:
        if vlinear:
            _rect_aux(sink, top, bottom, left, right)
        elif ulinear:
            _rect_aux(sink, left, right, bottom, top)
        else:
            if len(top) + len(bottom) < len(left) + len(right):
                _rect_aux(sink, left, right, bottom, top)
            else:
                _rect_aux(sink, top, bottom, left, right)
        return
    n_u, n_v = nul - 2, nvl - 2
    ust = _F(_F(right[0][0] - left[0][0]) / _F(_F(n_u) + _F(1)))
    vst = _F(_F(top[0][1] - bottom[0][1]) / _F(_F(n_v) + _F(1)))
    u_val, temp = [], _F(left[0][0] + ust)
    for _ in range(n_u):
        u_val.append(temp)
        temp = _F(temp + ust)
    v_val, temp = [], _F(bottom[0][1] + vst)
    for _ in range(n_v):
        v_val.append(temp)
        temp = _F(temp + vst)
    # triangulateRectTopGen for top (dir 1), bottom (0), left (1), right (0)
    _eval_ustrip(sink, len(top), top[0][1], [p[0] for p in top[::-1]], n_u, v_val[-1], u_val)
    _eval_ustrip(sink, n_u, v_val[0], u_val, len(bottom), bottom[0][1], [p[0] for p in bottom])
    _eval_vstrip(sink, len(left), left[0][0], [p[1] for p in left[::-1]], n_v, u_val[0], v_val)
    _eval_vstrip(sink, n_v, u_val[-1], v_val, len(right), right[0][0], [p[1] for p in right])
    if n_u > 1 and n_v > 1:
        sink.surfgrid(u_val[0], u_val[-1], n_u - 1, v_val[-1], v_val[0], n_v - 1)
        sink.surfmesh(n_u - 1, n_v - 1)


def _split_arc(pts, param: int, value, sink=None):
    """intersect.cc arc_split of an axis-aligned pwl arc crossing value: (tail piece,
    head piece), sharing the crossing vertex (an existing one, or an interpolated one;
    then with showingDegenerate the zero-area triangle (v[i], new, v[j]) is drawn)."""
    vals = [q[param] for q in pts]
    for k in range(1, len(pts) - 1):
        if vals[k] == value:
            return pts[:k + 1], pts[k:]
    increasing = vals[0] < vals[-1]
    for k in range(len(pts) - 1):
        lo_, hi_ = (vals[k], vals[k + 1]) if increasing else (vals[k + 1], vals[k])
        if lo_ < value < hi_:
            other = pts[k][1 - param]
            new = (value, other) if param == 0 else (other, value)
            if sink is not None:
                sink.begin(C.GL_TRIANGLE_FAN)      # backend.cc triangle()
                for q in (pts[k + 1], new, pts[k]):
                    sink.coord(*q)
                sink.end()
            return pts[:k + 1] + [new], [new] + pts[k + 1:]
    raise _Unsupported("arc split")


def _tessellate_cell(arcs, s_spec, t_spec) -> None:
    """Subdivider::tessellate: the cell's bezier (2-point) sides become pwl arcs."""
    rates = {"right": t_spec.sidestep[1], "top": s_spec.sidestep[1],
             "left": t_spec.sidestep[0], "bottom": s_spec.sidestep[0]}
    for arc in arcs:
        if not arc["bez"]:
            continue
        side = arc["side"]
        (s1, t1), (s2, t2) = arc["pts"][0], arc["pts"][-1]
        rate = rates[side]
        if side == "right":
            arc["pts"] = _pwl_increasing(s1, t1, t2, rate, vertical=True)
        elif side == "left":
            arc["pts"] = _pwl_decreasing(s1, t1, t2, rate, vertical=True)
        elif side == "bottom":
            arc["pts"] = _pwl_increasing(t1, s1, s2, rate, vertical=False)
        else:
            arc["pts"] = _pwl_decreasing(t1, s1, s2, rate, vertical=False)
        arc["bez"] = False


def _split_cell(arcs, param: int, mid, sink):
    """Subdivider::split of a rectangular cell's bin (a stack, top last) at s (param 0)
    or t = mid: partition in pop order (drawing the degenerate triangles), classify,
    join, as splitarcs.cc / intersect.cc do for a rectangle: (low bin, high bin)."""
    low, high = [], []
    headonleft, tailonleft, headonright, tailonright = [], [], [], []
    for arc in reversed(arcs):
        t, h = arc["pts"][0][param], arc["pts"][-1][param]
        if t > mid and h > mid:
            high.append(arc)
        elif t < mid and h < mid:
            low.append(arc)
        else:
            tail, head = _split_arc(arc["pts"], param, mid, sink)
            a = {"side": arc["side"], "pts": tail, "bez": arc["bez"]}
            b = {"side": arc["side"], "pts": head, "bez": arc["bez"]}
            if t > mid:
                tailonright.append(a)
                headonleft.append(b)
            else:
                tailonleft.append(a)
                headonright.append(b)
    low += headonleft                  # classify_headonleft: -> out (the low bin)
    high += headonright                # classify_headonright: -> out (the high bin)
    inter = tailonleft + tailonright   # the two arcs leaving through the line
    if param == 0:
        s_ = mid
        t1 = min(q["pts"][-1][1] for q in inter)
        t2 = max(q["pts"][-1][1] for q in inter)
        low.append({"side": "right", "pts": [(s_, t1), (s_, t2)], "bez": True})
        high.append({"side": "left", "pts": [(s_, t2), (s_, t1)], "bez": True})
        inter.sort(key=lambda q: q["pts"][-1][1])          # increasing t
    else:
        t_ = mid
        s1 = max(q["pts"][-1][0] for q in inter)
        s2 = min(q["pts"][-1][0] for q in inter)
        low.append({"side": "top", "pts": [(s1, t_), (s2, t_)], "bez": True})
        high.append({"side": "bottom", "pts": [(s2, t_), (s1, t_)], "bez": True})
        inter.sort(key=lambda q: -q["pts"][-1][0])         # decreasing s
    for q in inter:
        if q["pts"][0][param] <= mid and q["pts"][-1][param] <= mid:
            low.append(q)
        else:
            high.append(q)
    return low, high


def _split_patches(patches, param: int, value):
    """Patchlist(upper, param, value): the lower patches; the upper ones in place."""
    lower = []
    for p in patches:
        rng = p["range"]
        a, b = (rng[0], rng[1]) if param == 0 else (rng[2], rng[3])
        d = _F(_F(value - a) / _F(b - a))
        if p["q"].type in SAMPLED:
            lo_pts, hi_pts = _subdivide(p["spts"], param, d)
        else:
            lo_pts = hi_pts = p["spts"]
        lo = dict(p, spts=lo_pts, range=list(rng))
        if param == 0:
            lo["range"][1] = value
            p["range"][0] = value
        else:
            lo["range"][3] = value
            p["range"][2] = value
        p["spts"] = hi_pts
        lower.append(lo)
    return lower


def _sampling_split(r, sink, arcs, patches, orders, subdivisions: int, param: int) -> None:
    """Subdivider::samplingSplit (no culling, GLU_FILL): step sizes, boundary
    tessellation, then either a split in two or the slicer."""
    rng = patches[0]["range"]
    s_spec, t_spec = _Spec(rng[0], rng[1]), _Spec(rng[2], rng[3])
    needs = False
    for p in patches:            # Patchlist::getstepsize (minima) + needsSamplingSubdivision
        a, b = _patch_steps(r, p)
        s_spec.stepsize = a.stepsize if a.stepsize < s_spec.stepsize else s_spec.stepsize
        s_spec.sidestep = [x if x < y else y for x, y in zip(a.sidestep, s_spec.sidestep,
                                                             strict=True)]
        t_spec.stepsize = b.stepsize if b.stepsize < t_spec.stepsize else t_spec.stepsize
        t_spec.sidestep = [x if x < y else y for x, y in zip(b.sidestep, t_spec.sidestep,
                                                             strict=True)]
        needs = needs or a.needs      # patchlist.cc reads pspec[0] for both directions
    _tessellate_cell(arcs, s_spec, t_spec)
    if r.display == N_OUTLINE_PATCH:
        _outline_cell(sink, arcs)
        return
    if needs and subdivisions > 0:
        param = 1 - param
        lo_, hi_ = (s_spec.range[0], s_spec.range[1]) if param == 0 else \
            (t_spec.range[0], t_spec.range[1])
        mid = _F(float(_F(lo_ + hi_)) * 0.5)
        ext = [q[param] for a in arcs for q in a["pts"]]
        # a trimmed piece on one side: partition still moves every arc (popped from the
        # bin's head, pushed on the other's: the stack reversed), the other bin is empty
        if max(ext) <= mid:
            low_arcs, high_arcs = arcs[::-1], []
        elif min(ext) >= mid:
            low_arcs, high_arcs = [], arcs[::-1]
        else:
            low_arcs, high_arcs = _split_cell(arcs, param, mid, sink)
        lower = _split_patches(patches, param, mid)
        if low_arcs:
            _sampling_split(r, sink, low_arcs, lower, orders, subdivisions - 1, param)
        if high_arcs:
            _sampling_split(r, sink, high_arcs, patches, orders, subdivisions - 1, param)
        return
    by = {a["side"]: a["pts"] for a in arcs}
    pts = (by["bottom"], by["right"], by["top"], by["left"])
    _slice_rect(sink, pts, s_spec.stepsize, t_spec.stepsize, orders[0] == 2, orders[1] == 2)


def _outline_cell(sink, arcs) -> None:
    """Subdivider::outline + Slicer::outline (GLU_OUTLINE_PATCH): from the bin's first arc
    (the stack's top) around the loop by prev, each pwl arc a line strip from its head to
    its tail (backend bgnoutline / linevert: glEvalCoord2f)."""
    cycle = ["bottom", "right", "top", "left"]    # a cell's loop, each arc's next
    by = {a["side"]: a["pts"] for a in arcs}
    k = cycle.index(arcs[-1]["side"])
    for step in range(4):
        pts = by[cycle[(k - step) % 4]]
        if len(pts) >= 2:
            sink.begin(C.GL_LINE_STRIP)
            for q in pts[::-1]:
                sink.coord(*q)
            sink.end()


class _KnotSplitFailed(Exception):
    """The bin-order emulation met a case it does not follow (then the default order)."""


def _bin_split(stack, param: int, value):
    """Subdivider::split of a bin of 2-point arcs (no seam triangles: setNonDegenerate)
    at a breakpoint, emulating partition / classify / join / adopt for the resulting
    bin order: (low stack, high stack), top last. Arcs: dicts with side, pts, next, prev."""
    low, high, unknown = [], [], []
    hol, tol, hor, tor = [], [], [], []
    for arc in list(reversed(stack)):
        t, h = arc["pts"][0][param] - value, arc["pts"][-1][param] - value
        if t > 0:
            if h > 0:
                high.append(arc)
            elif h == 0:
                tor.append(arc)
            else:
                a, b = _split_pieces(arc, param, value)
                tor.append(a)
                hol.append(b)
        elif t == 0:
            if h > 0:
                hor.append(arc)
            elif h == 0:
                unknown.append(arc)
            else:
                hol.append(arc)
        else:
            if h > 0:
                a, b = _split_pieces(arc, param, value)
                tol.append(a)
                hor.append(b)
            elif h == 0:
                tol.append(arc)
            else:
                low.append(arc)
    other = 1 - param
    inter = []

    # classify, in classify_* order: headonleft, tailonleft, headonright, tailonright
    for j in reversed(hol):
        j["itail"] = True
        d = j["prev"]["pts"][0][param] - value
        if d > 0:
            low.append(j)
        elif d < 0:
            raise _KnotSplitFailed("ccwTurn")
        else:
            big = j["prev"]["pts"][0][other] > j["prev"]["pts"][-1][other]
            go_in = big if param == 0 else not big
            (inter if go_in else low).append(j)
    for j in reversed(tol):
        j["itail"] = False
        d = j["next"]["pts"][-1][param] - value
        if d > 0:
            inter.append(j)
        elif d < 0:
            raise _KnotSplitFailed("ccwTurn")
        else:
            big = j["next"]["pts"][0][other] > j["next"]["pts"][-1][other]
            go_in = big if param == 0 else not big
            (inter if go_in else low).append(j)
    for j in reversed(hor):
        j["itail"] = True
        d = j["prev"]["pts"][0][param] - value
        if d > 0:
            raise _KnotSplitFailed("ccwTurn")
        elif d < 0:
            high.append(j)
        else:
            big = j["prev"]["pts"][0][other] > j["prev"]["pts"][-1][other]
            go_out = big if param == 0 else not big
            (high if go_out else inter).append(j)
    for j in reversed(tor):
        j["itail"] = False
        d = j["next"]["pts"][-1][param] - value
        if d > 0:
            raise _KnotSplitFailed("ccwTurn")
        elif d < 0:
            inter.append(j)
        else:
            big = j["next"]["pts"][0][other] > j["next"]["pts"][-1][other]
            go_out = big if param == 0 else not big
            (high if go_out else inter).append(j)
    if len(inter) % 2:
        raise _KnotSplitFailed("odd intersections")
    if inter:
        if len(inter) != 2:
            raise _KnotSplitFailed("more than one crossing pair")
        inter = list(reversed(inter))     # removearc order, then the sorter
        if param == 0:
            inter.sort(key=lambda q: q["pts"][-1][1])
        else:
            inter.sort(key=lambda q: -q["pts"][-1][0])
        j1, j2 = inter
        a1 = j1 if j1.get("itail") else j1["next"]
        a2 = j2 if j2.get("itail") else j2["next"]
        if param == 0:
            s_, t1, t2 = a1["pts"][0][0], a1["pts"][0][1], a2["pts"][0][1]
            if t1 != t2:
                low.append({"side": "right", "pts": [(s_, t1), (s_, t2)], "bez": True})
                high.append({"side": "left", "pts": [(s_, t2), (s_, t1)], "bez": True})
        else:
            s1, s2, t_ = a1["pts"][0][0], a2["pts"][0][0], a1["pts"][0][1]
            if s1 != s2:
                low.append({"side": "top", "pts": [(s1, t_), (s2, t_)], "bez": True})
                high.append({"side": "bottom", "pts": [(s2, t_), (s1, t_)], "bez": True})
        for q in inter:
            if q["pts"][-1][param] <= value and q["pts"][0][param] <= value:
                low.append(q)
            else:
                high.append(q)
    marked = {id(x) for x in unknown}
    for orphan in reversed(unknown):      # Bin::adopt: after the next unmarked arc
        parent = orphan["next"]
        while parent is not orphan and id(parent) in marked:
            parent = parent["next"]
        marked.discard(id(orphan))
        for b in (low, high):
            if any(x is parent for x in b):
                k = next(i for i, x in enumerate(b) if x is parent)
                b.insert(k, orphan)      # after the parent in head-first order
                break
        else:
            raise _KnotSplitFailed("orphan")
    for b in (low, high):                 # relink each resulting loop geometrically
        for x in b:
            for y in b:
                if y is not x and y["pts"][0] == x["pts"][-1]:
                    x["next"], y["prev"] = y, x
    return low, high


def _split_pieces(arc, param: int, value):
    a_pts, b_pts = _split_arc(arc["pts"], param, value)
    a = {"side": arc["side"], "pts": a_pts, "bez": arc["bez"]}
    b = {"side": arc["side"], "pts": b_pts, "bez": arc["bez"]}
    a["prev"], a["next"], b["prev"], b["next"] = arc["prev"], b, a, arc["next"]
    arc["prev"]["next"], arc["next"]["prev"] = a, b
    return a, b


def _cell_orders(spts, tpts):
    """The bins splitInS / splitInT leave for each Bézier cell: {(i, j): stack}."""
    smin, smax, tmin, tmax = spts[0], spts[-1], tpts[0], tpts[-1]
    arcs = [{"side": "bottom", "pts": [(smin, tmin), (smax, tmin)], "bez": True},
            {"side": "right", "pts": [(smax, tmin), (smax, tmax)], "bez": True},
            {"side": "top", "pts": [(smax, tmax), (smin, tmax)], "bez": True},
            {"side": "left", "pts": [(smin, tmax), (smin, tmin)], "bez": True}]
    for k in range(4):
        arcs[k]["next"], arcs[k]["prev"] = arcs[(k + 1) % 4], arcs[k - 1]
    out = {}
    ns, nt = len(spts), len(tpts)

    def split_s(b, start, end):
        if not b:
            return
        if start != end:
            i = start + (end - start) // 2
            lo, hi = _bin_split(b, 0, spts[i])
            split_s(lo, start, i)
            split_s(hi, i + 1, end)
        elif start not in (0, ns):
            split_t(b, 0, nt, start)

    def split_t(b, start, end, si):
        if not b:
            return
        if start != end:
            i = start + (end - start) // 2
            lo, hi = _bin_split(b, 1, tpts[i])
            split_t(lo, start, i, si)
            split_t(hi, i + 1, end, si)
        elif start not in (0, nt):
            out[(si - 1, start - 1)] = b

    split_s(arcs, 0, ns)
    return out


def subdivide_surfaces(r: Renderer, gl, quilts, spts, tpts, smat, sink_for_cell) -> None:
    """subdivider.cc for an untrimmed surface: per Bézier cell (s-major, as splitInS /
    splitInT visit them) the maps, then
    samplingSplit (step sizes, boundary tessellation, sampling subdivision, slicer)."""
    try:
        orders = _cell_orders(spts, tpts)
    except (_KnotSplitFailed, _Unsupported, KeyError):
        orders = None
    for i in range(len(spts) - 1):
        for j in range(len(tpts) - 1):
            pta, ptb = (spts[i], tpts[j]), (spts[i + 1], tpts[j + 1])
            cell_orders = None
            cell_quilts, patches = [], []
            for q in quilts:
                q.select(pta, ptb)
                ps, ((us, uo, u0, u1), (vs, vo, v0, v1)) = q.segment()
                if (u0, u1, v0, v1) != (pta[0], ptb[0], pta[1], ptb[1]):
                    raise _Unsupported("a patch larger than the cell")
                idx = ps + np.arange(uo)[:, None, None] * us \
                    + np.arange(vo)[None, :, None] * vs + np.arange(q.ncoords)
                pts = q.cpts[idx]
                cell_quilts.append((q, pts))
                patches.append({"q": q, "range": [pta[0], ptb[0], pta[1], ptb[1]],
                                "spts": _homogeneous_sampling(q, pts, smat)
                                if q.type in SAMPLED else pts})
                if cell_orders is None:
                    cell_orders = (uo, vo)
            smin, smax, tmin, tmax = pta[0], ptb[0], pta[1], ptb[1]
            rect = getattr(r, "trim_rect", None)
            if rect is not None:     # the piece of the cell a rectangle trim leaves
                smin, smax = max(smin, rect[0]), min(smax, rect[1])
                tmin, tmax = max(tmin, rect[2]), min(tmax, rect[3])
                if smin >= smax or tmin >= tmax:
                    continue
            sink = sink_for_cell(cell_quilts, pta, ptb)
            # makeBorderTrim adds bottom, right, top, left (a stack, left on top); the
            # splits at the breakpoints reorder it (only the seam triangles' order shows)
            arcs = [{"side": "bottom", "pts": [(smin, tmin), (smax, tmin)], "bez": True},
                    {"side": "right", "pts": [(smax, tmin), (smax, tmax)], "bez": True},
                    {"side": "top", "pts": [(smax, tmax), (smin, tmax)], "bez": True},
                    {"side": "left", "pts": [(smin, tmax), (smin, tmin)], "bez": True}]
            ordered = orders.get((i, j)) if orders and rect is None else None
            if ordered is not None and len(ordered) == 4:
                arcs = [{"side": a["side"], "pts": list(a["pts"]), "bez": True}
                        for a in ordered]
            border = getattr(r, "pwl_border", None)
            if border is not None:
                _pwl_sides(arcs, border, rect if rect is not None else
                           (spts[0], spts[-1], tpts[0], tpts[-1]))
            _sampling_split(r, sink, arcs, patches, cell_orders, 6, 0)


def _pwl_sides(arcs, border, domain) -> None:
    """A cell piece's sides on a rectangle gluPwlCurve trim (the domain's or one inside it): pwl
    arcs (the trim's own points, never retessellated), as libGLU's split pieces of it."""
    s0, s1, t0, t1 = domain
    for arc in arcs:
        (a, b), (c, d) = arc["pts"][0], arc["pts"][-1]
        if a == c and a in (s0, s1):
            axis, fixed = 0, a
        elif b == d and b in (t0, t1):
            axis, fixed = 1, b
        else:
            continue
        lo_, hi_ = (b, d) if axis == 0 else (a, c)
        inner = sorted({p[1 - axis] for p in border
                        if p[axis] == fixed and min(lo_, hi_) < p[1 - axis] < max(lo_, hi_)})
        if hi_ < lo_:
            inner = inner[::-1]
        mids = [(fixed, x) if axis == 0 else (x, fixed) for x in inner]
        arc["pts"] = [arc["pts"][0]] + mids + [arc["pts"][-1]]
        arc["bez"] = False


class _RecordSink:
    """Collects one cell's backend calls: ("strip", type, uvs), ("grid", nu, u0, u1, nv,
    v0, v1), ("mesh", nu, nv)."""

    def __init__(self, maps, rng) -> None:
        self.maps, self.range, self.ops = maps, rng, []

    def begin(self, type_) -> None:
        self.ops.append(["strip", type_, []])

    def coord(self, u, v) -> None:
        self.ops[-1][2].append((_F(u), _F(v)))

    def end(self) -> None:
        pass

    def surfgrid(self, u0, u1, nu, v0, v1, nv) -> None:
        self.ops.append(["grid", nu, _F(u0), _F(u1), nv, _F(v0), _F(v1)])

    def surfmesh(self, nu, nv) -> None:
        self.ops.append(["mesh", nu, nv])


def _path_length_exact(self, gl, quilts, spts, tpts) -> bool:
    """Follow libGLU's subdivider for this surface if this port can (else False)."""
    if self.loaded_raw == "identity":
        smat = [[_F(1.0 if i == j else 0.0) for j in range(4)] for i in range(4)]
    elif self.autoload or self.loaded_raw is None:
        m1 = np.asarray(gl.glGetFloatv(C.GL_MODELVIEW_MATRIX), _F).reshape(-1)
        m2 = np.asarray(gl.glGetFloatv(C.GL_PROJECTION_MATRIX), _F).reshape(-1)
        vp = [int(v) for v in np.asarray(gl.glGetIntegerv(C.GL_VIEWPORT)).reshape(-1)[:4]]
        smat = gl_sampling_matrix(m1, m2, vp)[1]
    else:
        smat = gl_sampling_matrix(*self.loaded_raw)[1]
    cells: list[_RecordSink] = []

    def sink_for_cell(quilt_pts, pta, ptb):
        cells.append(_RecordSink(quilt_pts, (pta[0], ptb[0], pta[1], ptb[1])))
        return cells[-1]

    try:
        subdivide_surfaces(self, gl, quilts, spts, tpts, smat, sink_for_cell)
    except _Unsupported as e:
        self.unsupported = str(e)
        return False
    if self.callback_mode:
        bpms: list[dict] = []
        for cell in cells:
            u0, u1, v0, v1 = cell.range
            for q, pts in cell.maps:
                kind = _KIND.get(q.type, 3)
                if not bpms or kind in bpms[-1]["patches"]:
                    bpms.append({"patches": {}, "strips": []})
                bpms[-1]["patches"][kind] = (q.ncoords, u0, u1, pts.shape[0], v0, v1,
                                             pts.shape[1], pts)
                gl.glEnable(q.type)
            grid = None
            for op in cell.ops:
                if op[0] == "strip":
                    bpms[-1]["strips"].append((op[1], op[2]))
                elif op[0] == "grid":
                    grid = op[1:]
                else:
                    bpms[-1]["strips"] += _mesh_strips(*grid)
        ev = _CallbackEvaluator(self)
        for bpm in reversed(bpms):
            ev.evaluate(bpm)
        return True
    gl.glPushAttrib(C.GL_EVAL_BIT)
    modes = _polygon_modes(gl)
    wire = self.display == N_OUTLINE_POLY   # glsurfeval polymode(N_MESHLINE): GL_LINE
    if modes is not None or wire:
        gl.glPolygonMode(C.GL_FRONT_AND_BACK, C.GL_LINE if wire else C.GL_FILL)
    trim = _trim()
    prim = trim._prim_command(gl) if trim.FAST else None
    for cell in cells:
        u0, u1, v0, v1 = cell.range
        for q, pts in cell.maps:
            uo, vo, k = pts.shape
            gl.glMap2f(q.type, float(u0), float(u1), k * vo, uo, float(v0), float(v1), k, vo,
                       pts.reshape(-1))
            gl.glEnable(q.type)
        for op in cell.ops:
            if op[0] == "strip" and prim is not None:   # glBegin, glEvalCoord2f…, glEnd
                prim(op[1], np.asarray(op[2], _F))
            elif op[0] == "strip":
                gl.glBegin(op[1])
                for u, v in op[2]:
                    gl.glEvalCoord2f(float(u), float(v))
                gl.glEnd()
            elif op[0] == "grid":
                nu, a, b, nv, c, d = op[1:]
                gl.glMapGrid2d(nu, float(a), float(b), nv, float(c), float(d))
            else:   # backend.cc surfmesh: wireframe quads are glEvalMesh2(GL_LINE)
                gl.glEvalMesh2(C.GL_LINE if wire else C.GL_FILL, 0, op[1], 0, op[2])
    gl.glPopAttrib()
    if modes is not None or wire:
        front, back = modes if modes is not None else (C.GL_FILL, C.GL_FILL)
        gl.glPolygonMode(C.GL_FRONT, front)
        gl.glPolygonMode(C.GL_BACK, back)
    return True


Renderer._path_length_exact = _path_length_exact



# --- curves: curvesub.cc / curve.cc / curvelist.cc, glcurveval.cc / incurveeval.cc ------

_KIND1 = {C.GL_MAP1_VERTEX_3: 0, C.GL_MAP1_VERTEX_4: 0, C.GL_MAP1_NORMAL: 1,
          C.GL_MAP1_COLOR_4: 2, C.GL_MAP1_INDEX: 2}


def _partial_velocity1(tmp, partial: int, rng):
    """Mapdesc::calcPartialVelocity (1-D)."""
    t = tmp.astype(_F).copy()
    n, inh = t.shape
    for p in range(partial):
        for j in range(n - p - 1):
            t[j] = (t[j + 1] - t[j]).astype(_F)
    mx = _F(0)
    for j in range(n - partial):
        m = _F(0)
        for k in range(inh):
            m = _F(m + _F(t[j, k] * t[j, k]))
        if m > mx:
            mx = m
    fac = _F(1)
    invt = _F(1.0 / float(rng))
    for s in range(n - 1, n - 1 - partial, -1):
        fac = _F(fac * _F(_F(s) * invt))
    return _F(fac * _F(math.sqrt(float(mx))))


def _curve_step(r: Renderer, curve: dict):
    """Curve::getstepsize + clamp: (stepsize, needs subdivision)."""
    rng = curve["range"][2]
    method = float(r.sampling_method)
    maxrate = r.s_steps

    def setstep(mx):
        st = _F(rng / _F(mx)) if mx >= 1.0 else rng
        return st, st

    if curve["q"].type not in SAMPLED:
        step, minstep = rng, _F(0)       # the map is not sampled: one step
        step, minstep = setstep(_F(0))
    elif method == N_DOMAINDISTANCE:
        step, minstep = setstep(_F(maxrate * rng))
    elif method in (N_PATHLENGTH, N_OBJECTSPACE_PATH, N_PARAMETRICDISTANCE,
                    N_OBJECTSPACE_PARA):
        tmp = _project_sampling(curve["spts"][:, None, :])
        if tmp is None:
            step, minstep = setstep(maxrate)
        else:
            tmp = tmp[:, 0, :]
            tol = r.pixel_tolerance
            if method in (N_PARAMETRICDISTANCE, N_OBJECTSPACE_PARA):
                d = _partial_velocity1(tmp, 2, rng)
                step = _F(math.sqrt(float(_F(8.0 * float(tol) / float(d))))) if d > 0.0 \
                    else rng
            else:
                d = _partial_velocity1(tmp, 1, rng)
                step = _F(tol / d) if d > 0.0 else rng
            minstep = _F(rng / maxrate) if maxrate > 0.0 else _F(0)
    else:
        step, minstep = setstep(maxrate)
    if step < minstep:                   # Curve::clamp with N_NOCLAMPING (0)
        step = _F(0.0 * float(minstep))
    return step, step < minstep


def _curve_split(r: Renderer, curves, subdivisions: int, out) -> None:
    """curvesub.cc samplingSplit: the grids (u0, u1, nu) of the pieces, in order."""
    rng = curves[0]["range"]
    stepsize, needs = rng[2], False
    for c in curves:                     # Curvelist::getstepsize
        st, nd = _curve_step(r, c)
        stepsize = st if st < stepsize else stepsize
        if nd:
            needs = True
            break
    if needs and subdivisions > 0:
        mid = _F(float(_F(rng[0] + rng[1])) * 0.5)
        lower = []
        for c in curves:
            a, b, span = c["range"]
            d = _F(_F(mid - a) / span)
            if c["q"].type in SAMPLED:
                lo_pts, hi_pts = _subdivide(c["spts"][:, None, :], 0, d)
                lo_pts, hi_pts = lo_pts[:, 0, :], hi_pts[:, 0, :]
            else:
                lo_pts = hi_pts = c["spts"]
            lower.append(dict(c, spts=lo_pts, range=(a, mid, _F(mid - a))))
            c["spts"], c["range"] = hi_pts, (mid, b, _F(b - mid))
        _curve_split(r, lower, subdivisions - 1, out)
        _curve_split(r, curves, subdivisions - 1, out)
        return
    nu = 1 + int(_F(rng[2] / stepsize)) if stepsize > 0 else 1 << 30
    out.append((rng[0], rng[1], nu))


def _draw_curves(r: Renderer, gl, quilts) -> None:
    if r.loaded_raw == "identity":
        smat = [[_F(1.0 if i == j else 0.0) for j in range(4)] for i in range(4)]
    elif r.autoload or r.loaded_raw is None:
        m1 = np.asarray(gl.glGetFloatv(C.GL_MODELVIEW_MATRIX), _F).reshape(-1)
        m2 = np.asarray(gl.glGetFloatv(C.GL_PROJECTION_MATRIX), _F).reshape(-1)
        vp = [int(v) for v in np.asarray(gl.glGetIntegerv(C.GL_VIEWPORT)).reshape(-1)[:4]]
        smat = gl_sampling_matrix(m1, m2, vp)[1]
    else:
        smat = gl_sampling_matrix(*r.loaded_raw)[1]
    lo, hi, pts = get_range(quilts, 0)
    segments = []
    for i in range(len(pts) - 1):
        maps, curves = [], []
        for q in quilts:
            q.select((pts[i],), (pts[i + 1],))
            ps, ((st, order, u0, u1),) = q.segment()
            if (u0, u1) != (pts[i], pts[i + 1]):
                _warn("gluNurbsCurve with maps of different knots is approximated")
            cp = q.cpts[ps + np.arange(order)[:, None] * st + np.arange(q.ncoords)]
            maps.append((q, u0, u1, cp))
            curves.append({"q": q, "range": (u0, u1, _F(u1 - u0)),
                           "spts": _homogeneous_sampling(q, cp[:, None, :], smat)[:, 0, :]
                           if q.type in SAMPLED else cp})
        grids: list = []
        _curve_split(r, curves, 6, grids)
        segments.append((maps, grids))
    if r.callback_mode:
        _callback_curves(r, gl, segments)
        return
    gl.glPushAttrib(C.GL_EVAL_BIT)
    for maps, grids in segments:
        for q, u0, u1, cp in maps:
            gl.glMap1f(q.type, float(u0), float(u1), q.ncoords, cp.shape[0], cp.reshape(-1))
            gl.glEnable(q.type)
        for u0, u1, nu in grids:
            gl.glMapGrid1f(nu, float(u0), float(u1))
            gl.glEvalMesh1(C.GL_LINE, 0, nu)
    gl.glPopAttrib()


def _callback_curves(r: Renderer, gl, segments) -> None:
    """glcurveval.cc's output_triangles path: line strips evaluated by incurveeval.cc."""
    machines = {k: _EvalMachine() for k in range(4)}
    flags = {k: False for k in range(4)}
    cb = r.tess_callbacks

    def call(name, *a):
        f = cb.get(name)
        if f is not None:
            f(*a)

    for maps, grids in segments:
        for q, u0, u1, cp in maps:
            kind = _KIND1.get(q.type, 3)
            machines[kind].load(q.ncoords, u0, u1, cp.shape[0], 0.0, 1.0, 1, cp[:, None, :])
            flags[kind] = True
            gl.glEnable(q.type)
        for g0, g1, nu in grids:
            g0, g1 = _F(g0), _F(g1)
            du = _F(_F(g1 - g0) / _F(nu))
            call("begin", C.GL_LINE_STRIP)
            for i in range(nu + 1):
                u = g1 if i == nu else _F(g0 + _F(_F(i) * du))
                if flags[3]:
                    call("texcoord", machines[3].domain1(u))
                if flags[2]:
                    call("color", machines[2].domain1(u))
                if flags[1]:
                    call("normal", machines[1].domain1(u))
                if flags[0]:
                    p = machines[0].domain1(u)
                    if machines[0].k == 4:
                        p = [_F(p[0] / p[3]), _F(p[1] / p[3]), _F(p[2] / p[3]), p[3]]
                    call("vertex", p)
            call("end")


def _domain1(self, u):
    """incurveeval.cc inDoDomain1."""
    if self.u2 == self.u1:
        return [_F(0)] * self.k
    up = _F(_F(u - self.u1) / _F(self.u2 - self.u1))
    if self.uprime != up:
        self.ucoeff = pre_evaluate(self.uorder, up)
        self.uprime = up
    out = []
    for j in range(self.k):
        acc = _F(0)
        for row in range(self.uorder):
            acc = _F(acc + _F(self.ucoeff[row] * self.pts[row, 0, j]))
        out.append(acc)
    return out


_EvalMachine.domain1 = _domain1
