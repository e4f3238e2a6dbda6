"""The GLU polygon tessellator, as libGLU 9.0.2 computes it (libtess, Eric Veach 1994).

libGLU's output — which primitives, which vertices, in which order, which combine
calls with which weights — is a deterministic function of its algorithm: a sweep line
over a half-edge mesh (mesh.c), events in a priority queue that is a randomized
quicksort with a fixed seed plus a binary heap (priorityq.c), an edge dictionary kept as
a sorted list (dict.c), the monotone-region triangulation (tessmono.c), the fan / strip
grouping of render.c, and the single-contour fast path (render.c ``__gl_renderCache``)
for polygons of at most 100 vertices. Everything here follows those files step by
step, in the same double arithmetic, with the same names, so that the callback sequence
is identical (tests/gl/test_tess.py compares it with the real libGLU through ctypes).

:class:`Tessellator` speaks libGLU's C semantics: callbacks receive the vertex data
objects given to :meth:`Tessellator.vertex`; ``combine(coords, data, weights)`` returns
``(True, value)`` or ``(False, None)`` when there is no combine callback. The PyOpenGL
conventions (object return, the _DATA variants' argument rules) are in ``GLU.py``.
"""

from __future__ import annotations

import struct
from collections.abc import Callable

_F32 = struct.Struct("f")

# glu.h values
GLU_INVALID_ENUM = 100900
GLU_INVALID_VALUE = 100901
GLU_OUT_OF_MEMORY = 100902
TESS_MISSING_BEGIN_POLYGON = 100151
TESS_MISSING_BEGIN_CONTOUR = 100152
TESS_MISSING_END_POLYGON = 100153
TESS_MISSING_END_CONTOUR = 100154
TESS_COORD_TOO_LARGE = 100155
TESS_NEED_COMBINE_CALLBACK = 100156
WINDING_ODD, WINDING_NONZERO, WINDING_POSITIVE, WINDING_NEGATIVE, WINDING_ABS_GEQ_TWO = (
    100130, 100131, 100132, 100133, 100134)
TESS_WINDING_RULE, TESS_BOUNDARY_ONLY, TESS_TOLERANCE = 100140, 100141, 100142
GL_LINE_LOOP, GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN = 2, 4, 5, 6

MAX_COORD = 1.0e150          # GLU_TESS_MAX_COORD
SENTINEL_COORD = 4 * MAX_COORD
MAX_CACHE = 100              # TESS_MAX_CACHE
T_DORMANT, T_IN_POLYGON, T_IN_CONTOUR = 0, 1, 2
_MASK64 = (1 << 64) - 1      # unsigned long on LP64


# --- mesh.c: the half-edge mesh ---------------------------------------------------------


class Vertex:
    __slots__ = ("next", "prev", "anEdge", "data", "coords", "s", "t", "pqHandle")

    def __init__(self) -> None:
        self.next = self.prev = self
        self.anEdge = None
        self.data = None
        self.coords = (0.0, 0.0, 0.0)
        self.s = self.t = 0.0
        self.pqHandle = 0


class Face:
    __slots__ = ("next", "prev", "anEdge", "trail", "marked", "inside")

    def __init__(self) -> None:
        self.next = self.prev = self
        self.anEdge = None
        self.trail = None
        self.marked = False
        self.inside = False


class HalfEdge:
    """``first`` is the lower address of libGLU's EdgePair (its ``e->Sym < e`` tests)."""

    __slots__ = ("next", "Sym", "Onext", "Lnext", "Org", "Lface", "activeRegion",
                 "winding", "first")

    def __init__(self, first: bool) -> None:
        self.next = self.Sym = self.Onext = self.Lnext = None
        self.Org = None
        self.Lface = None
        self.activeRegion = None
        self.winding = 0
        self.first = first

    # mesh.h's derived pointers
    @property
    def Dst(self):
        return self.Sym.Org

    @property
    def Rface(self):
        return self.Sym.Lface

    @property
    def Oprev(self):
        return self.Sym.Lnext

    @property
    def Lprev(self):
        return self.Onext.Sym

    @property
    def Dprev(self):
        return self.Lnext.Sym

    @property
    def Rprev(self):
        return self.Sym.Onext

    @property
    def Dnext(self):
        return self.Sym.Onext.Sym

    @property
    def Rnext(self):
        return self.Sym.Lnext.Sym


class Mesh:
    def __init__(self) -> None:
        self.vHead = Vertex()
        self.fHead = Face()
        e, es = HalfEdge(True), HalfEdge(False)
        e.next, e.Sym = e, es
        es.next, es.Sym = es, e
        self.eHead = e


def _make_edge(eNext: HalfEdge) -> HalfEdge:
    e, eSym = HalfEdge(True), HalfEdge(False)
    if not eNext.first:
        eNext = eNext.Sym
    ePrev = eNext.Sym.next
    eSym.next = ePrev
    ePrev.Sym.next = e
    e.next = eNext
    eNext.Sym.next = eSym
    e.Sym, e.Onext, e.Lnext = eSym, e, eSym
    eSym.Sym, eSym.Onext, eSym.Lnext = e, eSym, e
    return e


def _splice(a: HalfEdge, b: HalfEdge) -> None:
    aOnext, bOnext = a.Onext, b.Onext
    aOnext.Sym.Lnext = b
    bOnext.Sym.Lnext = a
    a.Onext = bOnext
    b.Onext = aOnext


def _make_vertex(vNew: Vertex, eOrig: HalfEdge, vNext: Vertex) -> None:
    vPrev = vNext.prev
    vNew.prev = vPrev
    vPrev.next = vNew
    vNew.next = vNext
    vNext.prev = vNew
    vNew.anEdge = eOrig
    vNew.data = None
    e = eOrig
    while True:
        e.Org = vNew
        e = e.Onext
        if e is eOrig:
            break


def _make_face(fNew: Face, eOrig: HalfEdge, fNext: Face) -> None:
    fPrev = fNext.prev
    fNew.prev = fPrev
    fPrev.next = fNew
    fNew.next = fNext
    fNext.prev = fNew
    fNew.anEdge = eOrig
    fNew.trail = None
    fNew.marked = False
    fNew.inside = fNext.inside
    e = eOrig
    while True:
        e.Lface = fNew
        e = e.Lnext
        if e is eOrig:
            break


def _kill_edge(eDel: HalfEdge) -> None:
    if not eDel.first:
        eDel = eDel.Sym
    eNext = eDel.next
    ePrev = eDel.Sym.next
    eNext.Sym.next = ePrev
    ePrev.Sym.next = eNext


def _kill_vertex(vDel: Vertex, newOrg) -> None:
    eStart = e = vDel.anEdge
    while True:
        e.Org = newOrg
        e = e.Onext
        if e is eStart:
            break
    vPrev, vNext = vDel.prev, vDel.next
    vNext.prev = vPrev
    vPrev.next = vNext


def _kill_face(fDel: Face, newLface) -> None:
    eStart = e = fDel.anEdge
    while True:
        e.Lface = newLface
        e = e.Lnext
        if e is eStart:
            break
    fPrev, fNext = fDel.prev, fDel.next
    fNext.prev = fPrev
    fPrev.next = fNext


def mesh_make_edge(mesh: Mesh) -> HalfEdge:
    v1, v2, f = Vertex(), Vertex(), Face()
    e = _make_edge(mesh.eHead)
    _make_vertex(v1, e, mesh.vHead)
    _make_vertex(v2, e.Sym, mesh.vHead)
    _make_face(f, e, mesh.fHead)
    return e


def mesh_splice(eOrg: HalfEdge, eDst: HalfEdge) -> None:
    if eOrg is eDst:
        return
    joiningVertices = joiningLoops = False
    if eDst.Org is not eOrg.Org:
        joiningVertices = True
        _kill_vertex(eDst.Org, eOrg.Org)
    if eDst.Lface is not eOrg.Lface:
        joiningLoops = True
        _kill_face(eDst.Lface, eOrg.Lface)
    _splice(eDst, eOrg)
    if not joiningVertices:
        _make_vertex(Vertex(), eDst, eOrg.Org)
        eOrg.Org.anEdge = eOrg
    if not joiningLoops:
        _make_face(Face(), eDst, eOrg.Lface)
        eOrg.Lface.anEdge = eOrg


def mesh_delete(eDel: HalfEdge) -> None:
    eDelSym = eDel.Sym
    joiningLoops = False
    if eDel.Lface is not eDel.Sym.Lface:
        joiningLoops = True
        _kill_face(eDel.Lface, eDel.Sym.Lface)
    if eDel.Onext is eDel:
        _kill_vertex(eDel.Org, None)
    else:
        eDel.Sym.Lface.anEdge = eDel.Sym.Lnext
        eDel.Org.anEdge = eDel.Onext
        _splice(eDel, eDel.Sym.Lnext)
        if not joiningLoops:
            _make_face(Face(), eDel, eDel.Lface)
    if eDelSym.Onext is eDelSym:
        _kill_vertex(eDelSym.Org, None)
        _kill_face(eDelSym.Lface, None)
    else:
        eDel.Lface.anEdge = eDelSym.Sym.Lnext
        eDelSym.Org.anEdge = eDelSym.Onext
        _splice(eDelSym, eDelSym.Sym.Lnext)
    _kill_edge(eDel)


def mesh_add_edge_vertex(eOrg: HalfEdge) -> HalfEdge:
    eNew = _make_edge(eOrg)
    eNewSym = eNew.Sym
    _splice(eNew, eOrg.Lnext)
    eNew.Org = eOrg.Sym.Org
    _make_vertex(Vertex(), eNewSym, eNew.Org)
    eNew.Lface = eNewSym.Lface = eOrg.Lface
    return eNew


def mesh_split_edge(eOrg: HalfEdge) -> HalfEdge:
    eNew = mesh_add_edge_vertex(eOrg).Sym
    _splice(eOrg.Sym, eOrg.Sym.Sym.Lnext)
    _splice(eOrg.Sym, eNew)
    eOrg.Sym.Org = eNew.Org
    eNew.Sym.Org.anEdge = eNew.Sym
    eNew.Sym.Lface = eOrg.Sym.Lface
    eNew.winding = eOrg.winding
    eNew.Sym.winding = eOrg.Sym.winding
    return eNew


def mesh_connect(eOrg: HalfEdge, eDst: HalfEdge) -> HalfEdge:
    joiningLoops = False
    eNew = _make_edge(eOrg)
    eNewSym = eNew.Sym
    if eDst.Lface is not eOrg.Lface:
        joiningLoops = True
        _kill_face(eDst.Lface, eOrg.Lface)
    _splice(eNew, eOrg.Lnext)
    _splice(eNewSym, eDst)
    eNew.Org = eOrg.Sym.Org
    eNewSym.Org = eDst.Org
    eNew.Lface = eNewSym.Lface = eOrg.Lface
    eOrg.Lface.anEdge = eNewSym
    if not joiningLoops:
        _make_face(Face(), eNew, eOrg.Lface)
    return eNew


def mesh_zap_face(fZap: Face) -> None:
    eStart = fZap.anEdge
    eNext = eStart.Lnext
    while True:
        e = eNext
        eNext = e.Lnext
        e.Lface = None
        if e.Sym.Lface is None:
            if e.Onext is e:
                _kill_vertex(e.Org, None)
            else:
                e.Org.anEdge = e.Onext
                _splice(e, e.Sym.Lnext)
            eSym = e.Sym
            if eSym.Onext is eSym:
                _kill_vertex(eSym.Org, None)
            else:
                eSym.Org.anEdge = eSym.Onext
                _splice(eSym, eSym.Sym.Lnext)
            _kill_edge(e)
        if e is eStart:
            break
    fPrev, fNext = fZap.prev, fZap.next
    fNext.prev = fPrev
    fPrev.next = fNext


# --- geom.c -------------------------------------------------------------------------------


def vert_eq(u, v) -> bool:
    return u.s == v.s and u.t == v.t


def vert_leq(u, v) -> bool:
    return u.s < v.s or (u.s == v.s and u.t <= v.t)


def trans_leq(u, v) -> bool:
    return u.t < v.t or (u.t == v.t and u.s <= v.s)


def edge_eval(u, v, w) -> float:
    gapL = v.s - u.s
    gapR = w.s - v.s
    if gapL + gapR > 0:
        if gapL < gapR:
            return (v.t - u.t) + (u.t - w.t) * (gapL / (gapL + gapR))
        return (v.t - w.t) + (w.t - u.t) * (gapR / (gapL + gapR))
    return 0.0


def edge_sign(u, v, w) -> float:
    gapL = v.s - u.s
    gapR = w.s - v.s
    if gapL + gapR > 0:
        return (v.t - w.t) * gapL + (v.t - u.t) * gapR
    return 0.0


def trans_eval(u, v, w) -> float:
    gapL = v.t - u.t
    gapR = w.t - v.t
    if gapL + gapR > 0:
        if gapL < gapR:
            return (v.s - u.s) + (u.s - w.s) * (gapL / (gapL + gapR))
        return (v.s - w.s) + (w.s - u.s) * (gapR / (gapL + gapR))
    return 0.0


def trans_sign(u, v, w) -> float:
    gapL = v.t - u.t
    gapR = w.t - v.t
    if gapL + gapR > 0:
        return (v.s - w.s) * gapL + (v.s - u.s) * gapR
    return 0.0


def edge_goes_left(e) -> bool:
    return vert_leq(e.Sym.Org, e.Org)


def edge_goes_right(e) -> bool:
    return vert_leq(e.Org, e.Sym.Org)


def _interpolate(a: float, x: float, b: float, y: float) -> float:
    a = 0.0 if a < 0 else a
    b = 0.0 if b < 0 else b
    if a <= b:
        if b == 0:
            return (x + y) / 2
        return x + (y - x) * (a / (a + b))
    return y + (x - y) * (b / (a + b))


class _Point:
    __slots__ = ("s", "t")

    def __init__(self, s: float = 0.0, t: float = 0.0) -> None:
        self.s, self.t = s, t


def edge_intersect(o1, d1, o2, d2, v) -> None:
    """geom.c __gl_edgeIntersect: s from the VertLeq order, t from the TransLeq order."""
    if not vert_leq(o1, d1):
        o1, d1 = d1, o1
    if not vert_leq(o2, d2):
        o2, d2 = d2, o2
    if not vert_leq(o1, o2):
        o1, o2 = o2, o1
        d1, d2 = d2, d1
    if not vert_leq(o2, d1):
        v.s = (o2.s + d1.s) / 2
    elif vert_leq(d1, d2):
        z1 = edge_eval(o1, o2, d1)
        z2 = edge_eval(o2, d1, d2)
        if z1 + z2 < 0:
            z1, z2 = -z1, -z2
        v.s = _interpolate(z1, o2.s, z2, d1.s)
    else:
        z1 = edge_sign(o1, o2, d1)
        z2 = -edge_sign(o1, d2, d1)
        if z1 + z2 < 0:
            z1, z2 = -z1, -z2
        v.s = _interpolate(z1, o2.s, z2, d2.s)

    if not trans_leq(o1, d1):
        o1, d1 = d1, o1
    if not trans_leq(o2, d2):
        o2, d2 = d2, o2
    if not trans_leq(o1, o2):
        o1, o2 = o2, o1
        d1, d2 = d2, d1
    if not trans_leq(o2, d1):
        v.t = (o2.t + d1.t) / 2
    elif trans_leq(d1, d2):
        z1 = trans_eval(o1, o2, d1)
        z2 = trans_eval(o2, d1, d2)
        if z1 + z2 < 0:
            z1, z2 = -z1, -z2
        v.t = _interpolate(z1, o2.t, z2, d1.t)
    else:
        z1 = trans_sign(o1, o2, d1)
        z2 = -trans_sign(o1, d2, d1)
        if z1 + z2 < 0:
            z1, z2 = -z1, -z2
        v.t = _interpolate(z1, o2.t, z2, d2.t)


# --- priorityq-heap.c and priorityq.c ---------------------------------------------------


class _Heap:
    """The binary heap with handles (priorityq-heap.c); handle 0 is never used."""

    def __init__(self) -> None:
        self.nodes = [0, 1]      # nodes[i] = handle at heap position i
        self.keys = [None, None]  # handles' keys
        self.pos = [0, 0]         # handles' node positions (or the free list)
        self.size = 0
        self.freeList = 0
        self.initialized = False

    def _float_down(self, curr: int) -> None:
        n, k, h = self.nodes, self.keys, self.pos
        hCurr = n[curr]
        size = self.size
        while True:
            child = curr << 1
            if child < size and vert_leq(k[n[child + 1]], k[n[child]]):
                child += 1
            if child > size or vert_leq(k[hCurr], k[n[child]]):
                n[curr] = hCurr
                h[hCurr] = curr
                break
            hChild = n[child]
            n[curr] = hChild
            h[hChild] = curr
            curr = child

    def _float_up(self, curr: int) -> None:
        n, k, h = self.nodes, self.keys, self.pos
        hCurr = n[curr]
        while True:
            parent = curr >> 1
            hParent = n[parent]
            if parent == 0 or vert_leq(k[hParent], k[hCurr]):
                n[curr] = hCurr
                h[hCurr] = curr
                break
            n[curr] = hParent
            h[hParent] = curr
            curr = parent

    def init(self) -> None:
        for i in range(self.size, 0, -1):
            self._float_down(i)
        self.initialized = True

    def insert(self, key) -> int:
        self.size += 1
        curr = self.size
        while len(self.nodes) <= curr + 1:
            self.nodes.append(0)
        if self.freeList == 0:
            free = curr
            while len(self.keys) <= free:
                self.keys.append(None)
                self.pos.append(0)
        else:
            free = self.freeList
            self.freeList = self.pos[free]
        self.nodes[curr] = free
        self.pos[free] = curr
        self.keys[free] = key
        if self.initialized:
            self._float_up(curr)
        return free

    def minimum(self):
        return self.keys[self.nodes[1]]

    def is_empty(self) -> bool:
        return self.size == 0

    def extract_min(self):
        n, k, h = self.nodes, self.keys, self.pos
        hMin = n[1]
        key = k[hMin]
        if self.size > 0:
            n[1] = n[self.size]
            h[n[1]] = 1
            k[hMin] = None
            h[hMin] = self.freeList
            self.freeList = hMin
            self.size -= 1
            if self.size > 0:
                self._float_down(1)
        return key

    def delete(self, hCurr: int) -> None:
        n, k, h = self.nodes, self.keys, self.pos
        curr = h[hCurr]
        n[curr] = n[self.size]
        h[n[curr]] = curr
        self.size -= 1
        if curr <= self.size:
            if curr <= 1 or vert_leq(k[n[curr >> 1]], k[n[curr]]):
                self._float_down(curr)
            else:
                self._float_up(curr)
        k[hCurr] = None
        h[hCurr] = self.freeList
        self.freeList = hCurr


class PriorityQ:
    """priorityq.c: the initial vertices sorted once (randomized quicksort, seed
    2016473283), later ones in the heap; negative handles index the sorted array."""

    def __init__(self) -> None:
        self.heap = _Heap()
        self.keys: list = []
        self.order: list[int] = []
        self.size = 0
        self.initialized = False

    def init(self) -> None:
        keys = self.keys
        order = list(range(self.size))
        seed = 2016473283
        stack = [(0, self.size - 1)]
        while stack:
            p, r = stack.pop()
            while r > p + 10:
                seed = (seed * 1539415821 + 1) & _MASK64
                i = p + seed % (r - p + 1)
                piv = order[i]
                order[i] = order[p]
                order[p] = piv
                kp = keys[piv]
                i, j = p - 1, r + 1
                while True:
                    i += 1
                    while not vert_leq(keys[order[i]], kp):   # GT(**i, *piv)
                        i += 1
                    j -= 1
                    while not vert_leq(kp, keys[order[j]]):   # LT(**j, *piv)
                        j -= 1
                    order[i], order[j] = order[j], order[i]
                    if not i < j:
                        break
                order[i], order[j] = order[j], order[i]       # undo the last swap
                if i - p < r - j:
                    stack.append((j + 1, r))
                    r = i - 1
                else:
                    stack.append((p, i - 1))
                    p = j + 1
            for i in range(p + 1, r + 1):                     # insertion sort
                piv = order[i]
                kp = keys[piv]
                j = i
                while j > p and not vert_leq(kp, keys[order[j - 1]]):
                    order[j] = order[j - 1]
                    j -= 1
                order[j] = piv
        self.order = order
        self.initialized = True
        self.heap.init()

    def insert(self, key) -> int:
        if self.initialized:
            return self.heap.insert(key)
        curr = self.size
        self.size += 1
        self.keys.append(key)
        return -(curr + 1)

    def extract_min(self):
        if self.size == 0:
            return self.heap.extract_min()
        keys, order = self.keys, self.order
        sortMin = keys[order[self.size - 1]]
        if not self.heap.is_empty():
            heapMin = self.heap.minimum()
            if vert_leq(heapMin, sortMin):
                return self.heap.extract_min()
        while True:
            self.size -= 1
            if not (self.size > 0 and keys[order[self.size - 1]] is None):
                break
        return sortMin

    def minimum(self):
        if self.size == 0:
            return self.heap.minimum()
        sortMin = self.keys[self.order[self.size - 1]]
        if not self.heap.is_empty():
            heapMin = self.heap.minimum()
            if vert_leq(heapMin, sortMin):
                return heapMin
        return sortMin

    def delete(self, curr: int) -> None:
        if curr >= 0:
            self.heap.delete(curr)
            return
        curr = -(curr + 1)
        self.keys[curr] = None
        while self.size > 0 and self.keys[self.order[self.size - 1]] is None:
            self.size -= 1


# --- dict.c: the edge dictionary, a sorted doubly-linked list ---------------------------


class DictNode:
    __slots__ = ("key", "next", "prev")

    def __init__(self, key=None) -> None:
        self.key = key
        self.next = self.prev = self


class ActiveRegion:
    __slots__ = ("eUp", "nodeUp", "windingNumber", "inside", "sentinel", "dirty",
                 "fixUpperEdge")

    def __init__(self, eUp) -> None:
        self.eUp = eUp
        self.nodeUp = None
        self.windingNumber = 0
        self.inside = False
        self.sentinel = False
        self.dirty = False
        self.fixUpperEdge = False


def _below(r: ActiveRegion) -> ActiveRegion:
    return r.nodeUp.prev.key


def _above(r: ActiveRegion):
    return r.nodeUp.next.key


def _dict_delete(node: DictNode) -> None:
    node.next.prev = node.prev
    node.prev.next = node.next


def _add_winding(eDst, eSrc) -> None:
    eDst.winding += eSrc.winding
    eDst.Sym.winding += eSrc.Sym.winding


class _Cached:
    __slots__ = ("coords", "data")

    def __init__(self, coords, data) -> None:
        self.coords, self.data = coords, data


def _long_axis(v) -> int:
    i = 0
    if abs(v[1]) > abs(v[0]):
        i = 1
    if abs(v[2]) > abs(v[i]):
        i = 2
    return i


class Tessellator:
    """One GLUtesselator (tess.c): properties, callbacks, state machine, and the sweep."""

    def __init__(self) -> None:
        self.state = T_DORMANT
        self.normal = [0.0, 0.0, 0.0]
        self.relTolerance = 0.0
        self.windingRule = WINDING_ODD
        self.boundaryOnly = False
        # callbacks in libGLU's C semantics (None = the no-op default)
        self.cb_begin: Callable | None = None
        self.cb_edge_flag: Callable | None = None
        self.cb_vertex: Callable | None = None
        self.cb_end: Callable | None = None
        self.cb_error: Callable | None = None
        self.cb_combine: Callable | None = None
        self.mesh: Mesh | None = None
        self.lastEdge = None
        self.cache: list[_Cached] = []
        self.emptyCache = False
        self.fatalError = False
        self.event = None
        self.dict_head: DictNode | None = None
        self.pq: PriorityQ | None = None
        self.lonelyTriList = None
        self.sUnit = [0.0, 0.0, 0.0]
        self.tUnit = [0.0, 0.0, 0.0]

    @property
    def flagBoundary(self) -> bool:
        return self.cb_edge_flag is not None

    # --- the CALL_* macros
    def _begin(self, type_: int) -> None:
        if self.cb_begin is not None:
            self.cb_begin(type_)

    def _vertex(self, data) -> None:
        if self.cb_vertex is not None:
            self.cb_vertex(data)

    def _end(self) -> None:
        if self.cb_end is not None:
            self.cb_end()

    def _edge_flag(self, flag: bool) -> None:
        if self.cb_edge_flag is not None:
            self.cb_edge_flag(flag)

    def error(self, code: int) -> None:
        if self.cb_error is not None:
            self.cb_error(code)

    # --- tess.c: the API state machine
    def _make_dormant(self) -> None:
        self.state = T_DORMANT
        self.lastEdge = None
        self.mesh = None

    def _require(self, new_state: int) -> None:
        while self.state != new_state:
            if self.state < new_state:
                if self.state == T_DORMANT:
                    self.error(TESS_MISSING_BEGIN_POLYGON)
                    self.begin_polygon()
                elif self.state == T_IN_POLYGON:
                    self.error(TESS_MISSING_BEGIN_CONTOUR)
                    self.begin_contour()
            else:
                if self.state == T_IN_CONTOUR:
                    self.error(TESS_MISSING_END_CONTOUR)
                    self.end_contour()
                elif self.state == T_IN_POLYGON:
                    self.error(TESS_MISSING_END_POLYGON)
                    self._make_dormant()

    def delete(self) -> None:
        self._require(T_DORMANT)

    def set_property(self, which: int, value: float) -> None:
        if which == TESS_TOLERANCE:
            if value < 0.0 or value > 1.0:
                self.error(GLU_INVALID_VALUE)
                return
            self.relTolerance = value
            return
        if which == TESS_WINDING_RULE:
            # (GLenum) value: a non-integer (or out of range) is GLU_INVALID_VALUE; an
            # integer that is no winding rule falls through to GLU_TESS_BOUNDARY_ONLY
            # (tess.c has no break there), as libGLU 9.0.2 does.
            if not (value == value and 0 <= value < 2**32 and float(int(value)) == value):
                self.error(GLU_INVALID_VALUE)
                return
            rule = int(value)
            if rule in (WINDING_ODD, WINDING_NONZERO, WINDING_POSITIVE, WINDING_NEGATIVE,
                        WINDING_ABS_GEQ_TWO):
                self.windingRule = rule
                return
            self.boundaryOnly = value != 0
            return
        if which == TESS_BOUNDARY_ONLY:
            self.boundaryOnly = value != 0
            return
        self.error(GLU_INVALID_ENUM)

    def get_property(self, which: int) -> float:
        if which == TESS_TOLERANCE:
            return float(self.relTolerance)
        if which == TESS_WINDING_RULE:
            return float(self.windingRule)
        if which == TESS_BOUNDARY_ONLY:
            return float(self.boundaryOnly)
        self.error(GLU_INVALID_ENUM)
        return 0.0

    def _add_vertex(self, coords, data) -> None:
        e = self.lastEdge
        if e is None:
            e = mesh_make_edge(self.mesh)
            mesh_splice(e, e.Sym)
        else:
            mesh_split_edge(e)
            e = e.Lnext
        e.Org.data = data
        e.Org.coords = coords
        e.winding = 1
        e.Sym.winding = -1
        self.lastEdge = e

    def _empty_cache(self) -> None:
        self.mesh = Mesh()
        for v in self.cache:
            self._add_vertex(v.coords, v.data)
        self.cache = []
        self.emptyCache = False

    def vertex(self, coords, data) -> None:
        self._require(T_IN_CONTOUR)
        if self.emptyCache:
            self._empty_cache()
            self.lastEdge = None
        too_large = False
        clamped = []
        for x in coords:
            x = float(x)
            if x < -MAX_COORD:
                x = -MAX_COORD
                too_large = True
            if x > MAX_COORD:
                x = MAX_COORD
                too_large = True
            clamped.append(x)
        if too_large:
            self.error(TESS_COORD_TOO_LARGE)
        clamped = tuple(clamped)
        if self.mesh is None:
            if len(self.cache) < MAX_CACHE:
                self.cache.append(_Cached(clamped, data))
                return
            self._empty_cache()
        self._add_vertex(clamped, data)

    def begin_polygon(self) -> None:
        self._require(T_DORMANT)
        self.state = T_IN_POLYGON
        self.cache = []
        self.emptyCache = False
        self.mesh = None

    def begin_contour(self) -> None:
        self._require(T_IN_POLYGON)
        self.state = T_IN_CONTOUR
        self.lastEdge = None
        if len(self.cache) > 0:
            self.emptyCache = True

    def end_contour(self) -> None:
        self._require(T_IN_CONTOUR)
        self.state = T_IN_POLYGON

    def end_polygon(self) -> None:
        self._require(T_IN_POLYGON)
        self.state = T_DORMANT
        if self.mesh is None:
            if not self.flagBoundary and self._render_cache():
                return
            self._empty_cache()
        vHead = self.mesh.vHead
        v = vHead.next
        while v is not vHead:
            if any(c != c for c in v.coords):
                self.mesh = None
                raise ValueError(f"gluTessVertex: location {list(v.coords)} has a NaN "
                                 "coordinate (libGLU's sweep crashes on it)")
            v = v.next
        self._project_polygon()
        self._compute_interior()
        mesh = self.mesh
        if not self.fatalError:
            if self.boundaryOnly:
                self._set_winding_number(1, True)
            else:
                self._tessellate_interior()
            if (self.cb_begin or self.cb_end or self.cb_vertex or self.cb_edge_flag):
                if self.boundaryOnly:
                    self._render_boundary(mesh)
                else:
                    self._render_mesh(mesh)
        self.mesh = None

    # --- normal.c
    def _compute_normal(self) -> list[float]:
        vHead = self.mesh.vHead
        maxVal = [-2 * MAX_COORD] * 3
        minVal = [2 * MAX_COORD] * 3
        maxVert: list = [None] * 3
        minVert: list = [None] * 3
        v = vHead.next
        while v is not vHead:
            for i in range(3):
                c = v.coords[i]
                if c < minVal[i]:
                    minVal[i] = c
                    minVert[i] = v
                if c > maxVal[i]:
                    maxVal[i] = c
                    maxVert[i] = v
            v = v.next
        i = 0
        if maxVal[1] - minVal[1] > maxVal[0] - minVal[0]:
            i = 1
        if maxVal[2] - minVal[2] > maxVal[i] - minVal[i]:
            i = 2
        if minVal[i] >= maxVal[i]:
            return [0.0, 0.0, 1.0]
        norm = [0.0, 0.0, 0.0]
        maxLen2 = 0.0
        v1, v2 = minVert[i], maxVert[i]
        d1 = [v1.coords[k] - v2.coords[k] for k in range(3)]
        v = vHead.next
        while v is not vHead:
            d2 = [v.coords[k] - v2.coords[k] for k in range(3)]
            t0 = d1[1] * d2[2] - d1[2] * d2[1]
            t1 = d1[2] * d2[0] - d1[0] * d2[2]
            t2 = d1[0] * d2[1] - d1[1] * d2[0]
            tLen2 = t0 * t0 + t1 * t1 + t2 * t2
            if tLen2 > maxLen2:
                maxLen2 = tLen2
                norm = [t0, t1, t2]
            v = v.next
        if maxLen2 <= 0:
            norm = [0.0, 0.0, 0.0]
            norm[_long_axis(d1)] = 1.0
        return norm

    def _check_orientation(self) -> None:
        area = 0.0
        fHead, vHead = self.mesh.fHead, self.mesh.vHead
        f = fHead.next
        while f is not fHead:
            e = f.anEdge
            if e.winding > 0:
                while True:
                    area += (e.Org.s - e.Sym.Org.s) * (e.Org.t + e.Sym.Org.t)
                    e = e.Lnext
                    if e is f.anEdge:
                        break
            f = f.next
        if area < 0:
            v = vHead.next
            while v is not vHead:
                v.t = -v.t
                v = v.next
            self.tUnit = [-x for x in self.tUnit]

    def _project_polygon(self) -> None:
        norm = list(self.normal)
        computed = False
        if norm[0] == 0 and norm[1] == 0 and norm[2] == 0:
            norm = self._compute_normal()
            computed = True
        i = _long_axis(norm)
        s = [0.0, 0.0, 0.0]
        t = [0.0, 0.0, 0.0]
        s[(i + 1) % 3] = 1.0
        s[(i + 2) % 3] = 0.0
        t[(i + 1) % 3] = -0.0 if norm[i] > 0 else 0.0
        t[(i + 2) % 3] = 1.0 if norm[i] > 0 else -1.0
        self.sUnit, self.tUnit = s, t
        vHead = self.mesh.vHead
        v = vHead.next
        while v is not vHead:
            c = v.coords
            v.s = c[0] * s[0] + c[1] * s[1] + c[2] * s[2]
            v.t = c[0] * t[0] + c[1] * t[1] + c[2] * t[2]
            v = v.next
        if computed:
            self._check_orientation()

    # --- sweep.c
    def _edge_leq(self, reg1: ActiveRegion, reg2: ActiveRegion) -> bool:
        event = self.event
        e1, e2 = reg1.eUp, reg2.eUp
        e1Dst, e2Dst = e1.Sym.Org, e2.Sym.Org
        if e1Dst is event:
            if e2Dst is event:
                if vert_leq(e1.Org, e2.Org):
                    return edge_sign(e2Dst, e1.Org, e2.Org) <= 0
                return edge_sign(e1Dst, e2.Org, e1.Org) >= 0
            return edge_sign(e2Dst, event, e2.Org) <= 0
        if e2Dst is event:
            return edge_sign(e1Dst, event, e1.Org) >= 0
        t1 = edge_eval(e1Dst, event, e1.Org)
        t2 = edge_eval(e2Dst, event, e2.Org)
        return t1 >= t2

    def _delete_region(self, reg: ActiveRegion) -> None:
        reg.eUp.activeRegion = None
        _dict_delete(reg.nodeUp)

    def _fix_upper_edge(self, reg: ActiveRegion, newEdge) -> None:
        mesh_delete(reg.eUp)
        reg.fixUpperEdge = False
        reg.eUp = newEdge
        newEdge.activeRegion = reg

    def _top_left_region(self, reg: ActiveRegion) -> ActiveRegion:
        org = reg.eUp.Org
        while True:
            reg = _above(reg)
            if reg.eUp.Org is not org:
                break
        if reg.fixUpperEdge:
            e = mesh_connect(_below(reg).eUp.Sym, reg.eUp.Lnext)
            self._fix_upper_edge(reg, e)
            reg = _above(reg)
        return reg

    def _top_right_region(self, reg: ActiveRegion) -> ActiveRegion:
        dst = reg.eUp.Sym.Org
        while True:
            reg = _above(reg)
            if reg.eUp.Sym.Org is not dst:
                break
        return reg

    def _dict_insert_before(self, node: DictNode, key) -> DictNode:
        while True:
            node = node.prev
            if node.key is None or self._edge_leq(node.key, key):
                break
        new = DictNode(key)
        new.next = node.next
        node.next.prev = new
        new.prev = node
        node.next = new
        return new

    def _add_region_below(self, regAbove: ActiveRegion, eNewUp) -> ActiveRegion:
        regNew = ActiveRegion(eNewUp)
        regNew.nodeUp = self._dict_insert_before(regAbove.nodeUp, regNew)
        eNewUp.activeRegion = regNew
        return regNew

    def _is_winding_inside(self, n: int) -> bool:
        rule = self.windingRule
        if rule == WINDING_ODD:
            return (n & 1) != 0
        if rule == WINDING_NONZERO:
            return n != 0
        if rule == WINDING_POSITIVE:
            return n > 0
        if rule == WINDING_NEGATIVE:
            return n < 0
        return n >= 2 or n <= -2

    def _compute_winding(self, reg: ActiveRegion) -> None:
        reg.windingNumber = _above(reg).windingNumber + reg.eUp.winding
        reg.inside = self._is_winding_inside(reg.windingNumber)

    def _finish_region(self, reg: ActiveRegion) -> None:
        e = reg.eUp
        f = e.Lface
        f.inside = reg.inside
        f.anEdge = e
        self._delete_region(reg)

    def _finish_left_regions(self, regFirst: ActiveRegion, regLast):
        regPrev = regFirst
        ePrev = regFirst.eUp
        while regPrev is not regLast:
            regPrev.fixUpperEdge = False
            reg = _below(regPrev)
            e = reg.eUp
            if e.Org is not ePrev.Org:
                if not reg.fixUpperEdge:
                    self._finish_region(regPrev)
                    break
                e = mesh_connect(ePrev.Onext.Sym, e.Sym)  # ePrev->Lprev
                self._fix_upper_edge(reg, e)
            if ePrev.Onext is not e:
                mesh_splice(e.Sym.Lnext, e)
                mesh_splice(ePrev, e)
            self._finish_region(regPrev)
            ePrev = reg.eUp
            regPrev = reg
        return ePrev

    def _add_right_edges(self, regUp, eFirst, eLast, eTopLeft, cleanUp: bool) -> None:
        e = eFirst
        while True:
            self._add_region_below(regUp, e.Sym)
            e = e.Onext
            if e is eLast:
                break
        if eTopLeft is None:
            eTopLeft = _below(regUp).eUp.Sym.Onext  # Rprev
        regPrev = regUp
        ePrev = eTopLeft
        firstTime = True
        while True:
            reg = _below(regPrev)
            e = reg.eUp.Sym
            if e.Org is not ePrev.Org:
                break
            if e.Onext is not ePrev:
                mesh_splice(e.Sym.Lnext, e)
                mesh_splice(ePrev.Sym.Lnext, e)
            reg.windingNumber = regPrev.windingNumber - e.winding
            reg.inside = self._is_winding_inside(reg.windingNumber)
            regPrev.dirty = True
            if not firstTime and self._check_for_right_splice(regPrev):
                _add_winding(e, ePrev)
                self._delete_region(regPrev)
                mesh_delete(ePrev)
            firstTime = False
            regPrev = reg
            ePrev = e
        regPrev.dirty = True
        if cleanUp:
            self._walk_dirty_regions(regPrev)

    def _call_combine(self, isect, data, weights, needed: bool) -> None:
        coords = tuple(isect.coords)
        isect.data = None
        ok, value = False, None
        if self.cb_combine is not None:
            ok, value = self.cb_combine(coords, data, weights)
        if ok:
            isect.data = value
        else:
            if not needed:
                isect.data = data[0]
            elif not self.fatalError:
                self.error(TESS_NEED_COMBINE_CALLBACK)
                self.fatalError = True

    def _splice_merge_vertices(self, e1, e2) -> None:
        data = [e1.Org.data, e2.Org.data, None, None]
        weights = [0.5, 0.5, 0.0, 0.0]
        self._call_combine(e1.Org, data, weights, False)
        mesh_splice(e1, e2)

    @staticmethod
    def _vertex_weights(isect, org, dst, weights, k: int, acc: list) -> None:
        t1 = abs(org.s - isect.s) + abs(org.t - isect.t)
        t2 = abs(dst.s - isect.s) + abs(dst.t - isect.t)
        w0 = _f32(0.5 * t2 / (t1 + t2))
        w1 = _f32(0.5 * t1 / (t1 + t2))
        weights[k], weights[k + 1] = w0, w1
        for i in range(3):
            acc[i] += w0 * org.coords[i] + w1 * dst.coords[i]

    def _get_intersect_data(self, isect, orgUp, dstUp, orgLo, dstLo) -> None:
        data = [orgUp.data, dstUp.data, orgLo.data, dstLo.data]
        weights = [0.0] * 4
        acc = [0.0, 0.0, 0.0]
        self._vertex_weights(isect, orgUp, dstUp, weights, 0, acc)
        self._vertex_weights(isect, orgLo, dstLo, weights, 2, acc)
        isect.coords = tuple(acc)
        self._call_combine(isect, data, weights, True)

    def _check_for_right_splice(self, regUp: ActiveRegion) -> bool:
        regLo = _below(regUp)
        eUp, eLo = regUp.eUp, regLo.eUp
        if vert_leq(eUp.Org, eLo.Org):
            if edge_sign(eLo.Sym.Org, eUp.Org, eLo.Org) > 0:
                return False
            if not vert_eq(eUp.Org, eLo.Org):
                mesh_split_edge(eLo.Sym)
                mesh_splice(eUp, eLo.Sym.Lnext)
                regUp.dirty = regLo.dirty = True
            elif eUp.Org is not eLo.Org:
                self.pq.delete(eUp.Org.pqHandle)
                self._splice_merge_vertices(eLo.Sym.Lnext, eUp)
        else:
            if edge_sign(eUp.Sym.Org, eLo.Org, eUp.Org) < 0:
                return False
            regUp.dirty = True
            above = _above(regUp)
            if above is not None:
                above.dirty = True
            mesh_split_edge(eUp.Sym)
            mesh_splice(eLo.Sym.Lnext, eUp)
        return True

    def _check_for_left_splice(self, regUp: ActiveRegion) -> bool:
        regLo = _below(regUp)
        eUp, eLo = regUp.eUp, regLo.eUp
        if vert_leq(eUp.Sym.Org, eLo.Sym.Org):
            if edge_sign(eUp.Sym.Org, eLo.Sym.Org, eUp.Org) < 0:
                return False
            regUp.dirty = True
            above = _above(regUp)
            if above is not None:
                above.dirty = True
            e = mesh_split_edge(eUp)
            mesh_splice(eLo.Sym, e)
            e.Lface.inside = regUp.inside
        else:
            if edge_sign(eLo.Sym.Org, eUp.Sym.Org, eLo.Org) > 0:
                return False
            regUp.dirty = regLo.dirty = True
            e = mesh_split_edge(eLo)
            mesh_splice(eUp.Lnext, eLo.Sym)
            e.Sym.Lface.inside = regUp.inside
        return True

    def _check_for_intersect(self, regUp: ActiveRegion) -> bool:
        regLo = _below(regUp)
        eUp, eLo = regUp.eUp, regLo.eUp
        orgUp, orgLo = eUp.Org, eLo.Org
        dstUp, dstLo = eUp.Sym.Org, eLo.Sym.Org
        event = self.event
        if orgUp is orgLo:
            return False
        tMinUp = orgUp.t if orgUp.t <= dstUp.t else dstUp.t
        tMaxLo = orgLo.t if orgLo.t >= dstLo.t else dstLo.t
        if tMinUp > tMaxLo:
            return False
        if vert_leq(orgUp, orgLo):
            if edge_sign(dstLo, orgUp, orgLo) > 0:
                return False
        else:
            if edge_sign(dstUp, orgLo, orgUp) < 0:
                return False
        isect = _Point()
        edge_intersect(dstUp, orgUp, dstLo, orgLo, isect)
        if vert_leq(isect, event):
            isect.s, isect.t = event.s, event.t
        orgMin = orgUp if vert_leq(orgUp, orgLo) else orgLo
        if vert_leq(orgMin, isect):
            isect.s, isect.t = orgMin.s, orgMin.t
        if vert_eq(isect, orgUp) or vert_eq(isect, orgLo):
            self._check_for_right_splice(regUp)
            return False
        if ((not vert_eq(dstUp, event) and edge_sign(dstUp, event, isect) >= 0)
                or (not vert_eq(dstLo, event) and edge_sign(dstLo, event, isect) <= 0)):
            if dstLo is event:
                mesh_split_edge(eUp.Sym)
                mesh_splice(eLo.Sym, eUp)
                regUp = self._top_left_region(regUp)
                eUp = _below(regUp).eUp
                self._finish_left_regions(_below(regUp), regLo)
                self._add_right_edges(regUp, eUp.Sym.Lnext, eUp, eUp, True)
                return True
            if dstUp is event:
                mesh_split_edge(eLo.Sym)
                mesh_splice(eUp.Lnext, eLo.Sym.Lnext)
                regLo = regUp
                regUp = self._top_right_region(regUp)
                e = _below(regUp).eUp.Sym.Onext
                regLo.eUp = eLo.Sym.Lnext
                eLo = self._finish_left_regions(regLo, None)
                self._add_right_edges(regUp, eLo.Onext, eUp.Sym.Onext, e, True)
                return True
            if edge_sign(dstUp, event, isect) >= 0:
                _above(regUp).dirty = regUp.dirty = True
                mesh_split_edge(eUp.Sym)
                eUp.Org.s, eUp.Org.t = event.s, event.t
            if edge_sign(dstLo, event, isect) <= 0:
                regUp.dirty = regLo.dirty = True
                mesh_split_edge(eLo.Sym)
                eLo.Org.s, eLo.Org.t = event.s, event.t
            return False
        mesh_split_edge(eUp.Sym)
        mesh_split_edge(eLo.Sym)
        mesh_splice(eLo.Sym.Lnext, eUp)
        eUp.Org.s, eUp.Org.t = isect.s, isect.t
        eUp.Org.pqHandle = self.pq.insert(eUp.Org)
        self._get_intersect_data(eUp.Org, orgUp, dstUp, orgLo, dstLo)
        _above(regUp).dirty = regUp.dirty = regLo.dirty = True
        return False

    def _walk_dirty_regions(self, regUp: ActiveRegion) -> None:
        regLo = _below(regUp)
        while True:
            while regLo.dirty:
                regUp = regLo
                regLo = _below(regLo)
            if not regUp.dirty:
                regLo = regUp
                regUp = _above(regUp)
                if regUp is None or not regUp.dirty:
                    return
            regUp.dirty = False
            eUp, eLo = regUp.eUp, regLo.eUp
            if eUp.Sym.Org is not eLo.Sym.Org:
                if self._check_for_left_splice(regUp):
                    if regLo.fixUpperEdge:
                        self._delete_region(regLo)
                        mesh_delete(eLo)
                        regLo = _below(regUp)
                        eLo = regLo.eUp
                    elif regUp.fixUpperEdge:
                        self._delete_region(regUp)
                        mesh_delete(eUp)
                        regUp = _above(regLo)
                        eUp = regUp.eUp
            if eUp.Org is not eLo.Org:
                if (eUp.Sym.Org is not eLo.Sym.Org and not regUp.fixUpperEdge
                        and not regLo.fixUpperEdge
                        and (eUp.Sym.Org is self.event or eLo.Sym.Org is self.event)):
                    if self._check_for_intersect(regUp):
                        return
                else:
                    self._check_for_right_splice(regUp)
            if eUp.Org is eLo.Org and eUp.Sym.Org is eLo.Sym.Org:
                _add_winding(eLo, eUp)
                self._delete_region(regUp)
                mesh_delete(eUp)
                regUp = _above(regLo)

    def _connect_right_vertex(self, regUp: ActiveRegion, eBottomLeft) -> None:
        eTopLeft = eBottomLeft.Onext
        regLo = _below(regUp)
        eUp, eLo = regUp.eUp, regLo.eUp
        degenerate = False
        if eUp.Sym.Org is not eLo.Sym.Org:
            self._check_for_intersect(regUp)
        if vert_eq(eUp.Org, self.event):
            mesh_splice(eTopLeft.Sym.Lnext, eUp)
            regUp = self._top_left_region(regUp)
            eTopLeft = _below(regUp).eUp
            self._finish_left_regions(_below(regUp), regLo)
            degenerate = True
        if vert_eq(eLo.Org, self.event):
            mesh_splice(eBottomLeft, eLo.Sym.Lnext)
            eBottomLeft = self._finish_left_regions(regLo, None)
            degenerate = True
        if degenerate:
            self._add_right_edges(regUp, eBottomLeft.Onext, eTopLeft, eTopLeft, True)
            return
        eNew = eLo.Sym.Lnext if vert_leq(eLo.Org, eUp.Org) else eUp
        eNew = mesh_connect(eBottomLeft.Onext.Sym, eNew)  # eBottomLeft->Lprev
        self._add_right_edges(regUp, eNew, eNew.Onext, eNew.Onext, False)
        eNew.Sym.activeRegion.fixUpperEdge = True
        self._walk_dirty_regions(regUp)

    def _connect_left_degenerate(self, regUp: ActiveRegion, vEvent) -> None:
        e = regUp.eUp
        if vert_eq(e.Org, vEvent):
            self._splice_merge_vertices(e, vEvent.anEdge)
            return
        if not vert_eq(e.Sym.Org, vEvent):
            mesh_split_edge(e.Sym)
            if regUp.fixUpperEdge:
                mesh_delete(e.Onext)
                regUp.fixUpperEdge = False
            mesh_splice(vEvent.anEdge, e)
            self._sweep_event(vEvent)
            return
        regUp = self._top_right_region(regUp)
        reg = _below(regUp)
        eTopRight = reg.eUp.Sym
        eTopLeft = eLast = eTopRight.Onext
        if reg.fixUpperEdge:
            self._delete_region(reg)
            mesh_delete(eTopRight)
            eTopRight = eTopLeft.Sym.Lnext
        mesh_splice(vEvent.anEdge, eTopRight)
        if not edge_goes_left(eTopLeft):
            eTopLeft = None
        self._add_right_edges(regUp, eTopRight.Onext, eLast, eTopLeft, True)

    def _connect_left_vertex(self, vEvent) -> None:
        tmp = ActiveRegion(vEvent.anEdge.Sym)
        node = self.dict_head
        while True:  # dictSearch
            node = node.next
            if node.key is None or self._edge_leq(tmp, node.key):
                break
        regUp = node.key
        regLo = _below(regUp)
        eUp, eLo = regUp.eUp, regLo.eUp
        if edge_sign(eUp.Sym.Org, vEvent, eUp.Org) == 0:
            self._connect_left_degenerate(regUp, vEvent)
            return
        reg = regUp if vert_leq(eLo.Sym.Org, eUp.Sym.Org) else regLo
        if regUp.inside or reg.fixUpperEdge:
            if reg is regUp:
                eNew = mesh_connect(vEvent.anEdge.Sym, eUp.Lnext)
            else:
                eNew = mesh_connect(eLo.Sym.Onext.Sym, vEvent.anEdge).Sym  # eLo->Dnext
            if reg.fixUpperEdge:
                self._fix_upper_edge(reg, eNew)
            else:
                self._compute_winding(self._add_region_below(regUp, eNew))
            self._sweep_event(vEvent)
        else:
            self._add_right_edges(regUp, vEvent.anEdge, vEvent.anEdge, None, True)

    def _sweep_event(self, vEvent) -> None:
        self.event = vEvent
        e = vEvent.anEdge
        while e.activeRegion is None:
            e = e.Onext
            if e is vEvent.anEdge:
                self._connect_left_vertex(vEvent)
                return
        regUp = self._top_left_region(e.activeRegion)
        reg = _below(regUp)
        eTopLeft = reg.eUp
        eBottomLeft = self._finish_left_regions(reg, None)
        if eBottomLeft.Onext is eTopLeft:
            self._connect_right_vertex(regUp, eBottomLeft)
        else:
            self._add_right_edges(regUp, eBottomLeft.Onext, eTopLeft, eTopLeft, True)

    def _add_sentinel(self, t: float) -> None:
        e = mesh_make_edge(self.mesh)
        e.Org.s, e.Org.t = SENTINEL_COORD, t
        e.Sym.Org.s, e.Sym.Org.t = -SENTINEL_COORD, t
        self.event = e.Sym.Org
        reg = ActiveRegion(e)
        reg.sentinel = True
        reg.nodeUp = self._dict_insert_before(self.dict_head, reg)

    def _remove_degenerate_edges(self) -> None:
        eHead = self.mesh.eHead
        e = eHead.next
        while e is not eHead:
            eNext = e.next
            eLnext = e.Lnext
            if vert_eq(e.Org, e.Sym.Org) and e.Lnext.Lnext is not e:
                self._splice_merge_vertices(eLnext, e)
                mesh_delete(e)
                e = eLnext
                eLnext = e.Lnext
            if eLnext.Lnext is e:
                if eLnext is not e:
                    if eLnext is eNext or eLnext is eNext.Sym:
                        eNext = eNext.next
                    mesh_delete(eLnext)
                if e is eNext or e is eNext.Sym:
                    eNext = eNext.next
                mesh_delete(e)
            e = eNext

    def _remove_degenerate_faces(self) -> None:
        fHead = self.mesh.fHead
        f = fHead.next
        while f is not fHead:
            fNext = f.next
            e = f.anEdge
            if e.Lnext.Lnext is e:
                _add_winding(e.Onext, e)
                mesh_delete(e)
            f = fNext

    def _compute_interior(self) -> None:
        self.fatalError = False
        self._remove_degenerate_edges()
        pq = self.pq = PriorityQ()
        vHead = self.mesh.vHead
        v = vHead.next
        while v is not vHead:
            v.pqHandle = pq.insert(v)
            v = v.next
        pq.init()
        self.dict_head = DictNode()
        self._add_sentinel(-SENTINEL_COORD)
        self._add_sentinel(SENTINEL_COORD)
        while True:
            v = pq.extract_min()
            if v is None:
                break
            while True:
                vNext = pq.minimum()
                if vNext is None or not vert_eq(vNext, v):
                    break
                vNext = pq.extract_min()
                self._splice_merge_vertices(v.anEdge, vNext.anEdge)
            self._sweep_event(v)
        # DoneEdgeDict
        head = self.dict_head
        self.event = head.next.key.eUp.Org
        while head.next.key is not None:
            self._delete_region(head.next.key)
        self.dict_head = None
        self.pq = None
        self._remove_degenerate_faces()

    # --- tessmono.c
    def _tessellate_interior(self) -> None:
        fHead = self.mesh.fHead
        f = fHead.next
        while f is not fHead:
            nxt = f.next
            if f.inside:
                _tessellate_mono_region(f)
            f = nxt

    def _set_winding_number(self, value: int, keep_only_boundary: bool) -> None:
        eHead = self.mesh.eHead
        e = eHead.next
        while e is not eHead:
            eNext = e.next
            if e.Sym.Lface.inside != e.Lface.inside:
                e.winding = value if e.Lface.inside else -value
            elif not keep_only_boundary:
                e.winding = 0
            else:
                mesh_delete(e)
            e = eNext

    # --- render.c
    def _render_mesh(self, mesh: Mesh) -> None:
        self.lonelyTriList = None
        fHead = mesh.fHead
        f = fHead.next
        while f is not fHead:
            f.marked = False
            f = f.next
        f = fHead.next
        while f is not fHead:
            if f.inside and not f.marked:
                self._render_maximum_face_group(f)
            f = f.next
        if self.lonelyTriList is not None:
            self._render_lonely_triangles(self.lonelyTriList)
            self.lonelyTriList = None

    def _render_maximum_face_group(self, fOrig: Face) -> None:
        e = fOrig.anEdge
        best = (1, e, "tri")
        if not self.flagBoundary:
            for cand in (_maximum_fan(e), _maximum_fan(e.Lnext), _maximum_fan(e.Onext.Sym),
                         _maximum_strip(e), _maximum_strip(e.Lnext),
                         _maximum_strip(e.Onext.Sym)):
                if cand[0] > best[0]:
                    best = cand
        size, eStart, kind = best
        if kind == "tri":
            f = eStart.Lface
            f.trail = self.lonelyTriList
            self.lonelyTriList = f
            f.marked = True
        elif kind == "fan":
            self._render_fan(eStart, size)
        else:
            self._render_strip(eStart, size)

    def _render_lonely_triangles(self, f) -> None:
        edgeState = -1
        self._begin(GL_TRIANGLES)
        while f is not None:
            e = f.anEdge
            while True:
                if self.flagBoundary:
                    newState = 0 if e.Sym.Lface.inside else 1
                    if edgeState != newState:
                        edgeState = newState
                        self._edge_flag(edgeState)
                self._vertex(e.Org.data)
                e = e.Lnext
                if e is f.anEdge:
                    break
            f = f.trail
        self._end()

    def _render_fan(self, e, size: int) -> None:
        self._begin(GL_TRIANGLE_FAN)
        self._vertex(e.Org.data)
        self._vertex(e.Sym.Org.data)
        while not _marked(e.Lface):
            e.Lface.marked = True
            e = e.Onext
            self._vertex(e.Sym.Org.data)
        self._end()

    def _render_strip(self, e, size: int) -> None:
        self._begin(GL_TRIANGLE_STRIP)
        self._vertex(e.Org.data)
        self._vertex(e.Sym.Org.data)
        while not _marked(e.Lface):
            e.Lface.marked = True
            e = e.Lnext.Sym  # Dprev
            self._vertex(e.Org.data)
            if _marked(e.Lface):
                break
            e.Lface.marked = True
            e = e.Onext
            self._vertex(e.Sym.Org.data)
        self._end()

    def _render_boundary(self, mesh: Mesh) -> None:
        fHead = mesh.fHead
        f = fHead.next
        while f is not fHead:
            if f.inside:
                self._begin(GL_LINE_LOOP)
                e = f.anEdge
                while True:
                    self._vertex(e.Org.data)
                    e = e.Lnext
                    if e is f.anEdge:
                        break
                self._end()
            f = f.next

    def _cache_normal(self, norm: list[float], check: bool) -> int:
        """render.c ComputeNormal: the fan's normal (check False) or its orientation."""
        cache = self.cache
        v0 = cache[0].coords
        if not check:
            norm[0] = norm[1] = norm[2] = 0.0
        sign = 0
        c = cache[1].coords
        xc, yc, zc = c[0] - v0[0], c[1] - v0[1], c[2] - v0[2]
        for k in range(2, len(cache)):
            xp, yp, zp = xc, yc, zc
            c = cache[k].coords
            xc, yc, zc = c[0] - v0[0], c[1] - v0[1], c[2] - v0[2]
            n0 = yp * zc - zp * yc
            n1 = zp * xc - xp * zc
            n2 = xp * yc - yp * xc
            dot = n0 * norm[0] + n1 * norm[1] + n2 * norm[2]
            if not check:
                if dot >= 0:
                    norm[0] += n0
                    norm[1] += n1
                    norm[2] += n2
                else:
                    norm[0] -= n0
                    norm[1] -= n1
                    norm[2] -= n2
            elif dot != 0:
                if dot > 0:
                    if sign < 0:
                        return 2
                    sign = 1
                else:
                    if sign > 0:
                        return 2
                    sign = -1
        return sign

    def _render_cache(self) -> bool:
        cache = self.cache
        if len(cache) < 3:
            return True
        norm = list(self.normal)
        if norm[0] == 0 and norm[1] == 0 and norm[2] == 0:
            self._cache_normal(norm, False)
        sign = self._cache_normal(norm, True)
        if sign == 2:
            return False
        if sign == 0:
            return True
        rule = self.windingRule
        if rule == WINDING_POSITIVE and sign < 0:
            return True
        if rule == WINDING_NEGATIVE and sign > 0:
            return True
        if rule == WINDING_ABS_GEQ_TWO:
            return True
        self._begin(GL_LINE_LOOP if self.boundaryOnly
                    else GL_TRIANGLE_FAN if len(cache) > 3 else GL_TRIANGLES)
        self._vertex(cache[0].data)
        if sign > 0:
            for v in cache[1:]:
                self._vertex(v.data)
        else:
            for v in cache[:0:-1]:
                self._vertex(v.data)
        self._end()
        return True


def _f32(x: float) -> float:
    """GLfloat weights[4] (sweep.c VertexWeights stores into floats)."""
    return _F32.unpack(_F32.pack(x))[0]


def _tessellate_mono_region(face: Face) -> None:
    up = face.anEdge
    while vert_leq(up.Sym.Org, up.Org):
        up = up.Onext.Sym  # Lprev
    while vert_leq(up.Org, up.Sym.Org):
        up = up.Lnext
    lo = up.Onext.Sym
    while up.Lnext is not lo:
        if vert_leq(up.Sym.Org, lo.Org):
            while lo.Lnext is not up and (edge_goes_left(lo.Lnext)
                                          or edge_sign(lo.Org, lo.Sym.Org,
                                                       lo.Lnext.Sym.Org) <= 0):
                lo = mesh_connect(lo.Lnext, lo).Sym
            lo = lo.Onext.Sym
        else:
            while lo.Lnext is not up and (edge_goes_right(up.Onext.Sym)
                                          or edge_sign(up.Sym.Org, up.Org,
                                                       up.Onext.Sym.Org) >= 0):
                up = mesh_connect(up, up.Onext.Sym).Sym
            up = up.Lnext
    while lo.Lnext.Lnext is not up:
        lo = mesh_connect(lo.Lnext, lo).Sym


def _marked(f) -> bool:
    return (not f.inside) or f.marked


def _maximum_fan(eOrig):
    size = 0
    trail = None
    e = eOrig
    while not _marked(e.Lface):
        f = e.Lface
        f.trail, trail, f.marked = trail, f, True
        size += 1
        e = e.Onext
    e = eOrig
    while not _marked(e.Sym.Lface):
        f = e.Sym.Lface
        f.trail, trail, f.marked = trail, f, True
        size += 1
        e = e.Sym.Lnext  # Oprev
    while trail is not None:
        trail.marked = False
        trail = trail.trail
    return (size, e, "fan")


def _maximum_strip(eOrig):
    headSize = tailSize = 0
    trail = None
    e = eOrig
    while not _marked(e.Lface):
        f = e.Lface
        f.trail, trail, f.marked = trail, f, True
        tailSize += 1
        e = e.Lnext.Sym  # Dprev
        if _marked(e.Lface):
            break
        f = e.Lface
        f.trail, trail, f.marked = trail, f, True
        tailSize += 1
        e = e.Onext
    eTail = e
    e = eOrig
    while not _marked(e.Sym.Lface):
        f = e.Sym.Lface
        f.trail, trail, f.marked = trail, f, True
        headSize += 1
        e = e.Sym.Lnext  # Oprev
        if _marked(e.Sym.Lface):
            break
        f = e.Sym.Lface
        f.trail, trail, f.marked = trail, f, True
        headSize += 1
        e = e.Sym.Onext.Sym  # Dnext
    eHead = e
    size = tailSize + headSize
    if tailSize % 2 == 0:
        eStart = eTail.Sym
    elif headSize % 2 == 0:
        eStart = eHead
    else:
        size -= 1
        eStart = eHead.Onext
    while trail is not None:
        trail.marked = False
        trail = trail.trail
    return (size, eStart, "strip")
