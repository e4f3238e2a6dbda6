"""Run one tessellation on the real libGLU (ctypes on libGLU.so.1) and on phong's
port, recording the callback sequence of each in the same form.

A polygon is a list of contours, a contour a list of (x, y, z). Vertex data are the
integers 1, 2, ... in submission order (void* on the libGLU side); a combine callback,
if present, returns the next integer from 1_000_000 and records its arguments.
Events: ("begin", type), ("vertex", id), ("end",), ("edge", flag),
("combine", coords, ids, weights), ("error", code).
"""

from __future__ import annotations

import ctypes
import ctypes.util

import numpy as np

from phong.gl import _tess

GLU_TESS_BEGIN, GLU_TESS_VERTEX, GLU_TESS_END = 100100, 100101, 100102
GLU_TESS_ERROR, GLU_TESS_EDGE_FLAG, GLU_TESS_COMBINE = 100103, 100104, 100105

_lib = None


def libglu():
    """libGLU.so.1, or an AssertionError saying why not (tests fail, never skip)."""
    global _lib
    if _lib is None:
        name = ctypes.util.find_library("GLU") or "libGLU.so.1"
        lib = ctypes.CDLL(name)
        lib.gluNewTess.restype = ctypes.c_void_p
        lib.gluDeleteTess.argtypes = [ctypes.c_void_p]
        lib.gluTessCallback.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_void_p]
        lib.gluTessProperty.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_double]
        lib.gluGetTessProperty.argtypes = [ctypes.c_void_p, ctypes.c_uint,
                                           ctypes.POINTER(ctypes.c_double)]
        lib.gluTessNormal.argtypes = [ctypes.c_void_p] + [ctypes.c_double] * 3
        lib.gluTessBeginPolygon.argtypes = [ctypes.c_void_p, ctypes.c_void_p]
        lib.gluTessBeginContour.argtypes = [ctypes.c_void_p]
        lib.gluTessEndContour.argtypes = [ctypes.c_void_p]
        lib.gluTessEndPolygon.argtypes = [ctypes.c_void_p]
        lib.gluTessVertex.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_double),
                                      ctypes.c_void_p]
        _lib = lib
    return _lib


_BEGIN = ctypes.CFUNCTYPE(None, ctypes.c_uint)
_VERTEX = ctypes.CFUNCTYPE(None, ctypes.c_void_p)
_END = ctypes.CFUNCTYPE(None)
_ERROR = ctypes.CFUNCTYPE(None, ctypes.c_uint)
_EDGE = ctypes.CFUNCTYPE(None, ctypes.c_ubyte)
_COMBINE = ctypes.CFUNCTYPE(None, ctypes.POINTER(ctypes.c_double),
                            ctypes.POINTER(ctypes.c_void_p), ctypes.POINTER(ctypes.c_float),
                            ctypes.POINTER(ctypes.c_void_p))


def _f32(x) -> float:
    return float(np.float32(x))


def polygon_ops(contours, *, winding=None, boundary=None, normal=None, tolerance=None):
    """The API calls that tessellate ``contours`` with the given properties."""
    ops: list = []
    if winding is not None:
        ops.append(("property", 100140, float(winding)))
    if boundary is not None:
        ops.append(("property", 100141, float(boundary)))
    if tolerance is not None:
        ops.append(("property", 100142, float(tolerance)))
    if normal is not None:
        ops.append(("normal", *map(float, normal)))
    ops.append(("begin_polygon",))
    for contour in contours:
        ops.append(("begin_contour",))
        ops.extend(("vertex", *map(float, p)) for p in contour)
        ops.append(("end_contour",))
    ops.append(("end_polygon",))
    return ops


def script_libglu(ops, *, edge_flag=False, combine=True):
    """Apply ``ops`` to one libGLU tessellator (then gluDeleteTess); the events."""
    lib = libglu()
    events: list = []
    counter = [1_000_000]

    def on_begin(t):
        events.append(("begin", int(t)))

    def on_vertex(p):
        events.append(("vertex", int(p) if p else None))

    def on_end():
        events.append(("end",))

    def on_error(c):
        events.append(("error", int(c)))

    def on_edge(f):
        events.append(("edge", int(f)))

    def on_combine(coords, data, weights, out):
        ids = tuple(int(data[i]) if data[i] else None for i in range(4))
        new = counter[0]
        counter[0] += 1
        events.append(("combine", tuple(float(coords[i]) for i in range(3)), ids,
                       tuple(_f32(weights[i]) for i in range(4)), new))
        out[0] = new

    keep = [_BEGIN(on_begin), _VERTEX(on_vertex), _END(on_end), _ERROR(on_error),
            _EDGE(on_edge), _COMBINE(on_combine)]
    tess = lib.gluNewTess()
    coords_keep = []
    n = 0
    try:
        for which, cb in zip((GLU_TESS_BEGIN, GLU_TESS_VERTEX, GLU_TESS_END, GLU_TESS_ERROR),
                             keep, strict=False):
            lib.gluTessCallback(tess, which, ctypes.cast(cb, ctypes.c_void_p))
        if edge_flag:
            lib.gluTessCallback(tess, GLU_TESS_EDGE_FLAG, ctypes.cast(keep[4], ctypes.c_void_p))
        if combine:
            lib.gluTessCallback(tess, GLU_TESS_COMBINE, ctypes.cast(keep[5], ctypes.c_void_p))
        for op, *args in ops:
            if op == "property":
                lib.gluTessProperty(tess, args[0], args[1])
            elif op == "get":
                v = ctypes.c_double(-1.0)
                lib.gluGetTessProperty(tess, args[0], ctypes.byref(v))
                events.append(("value", v.value))
            elif op == "normal":
                lib.gluTessNormal(tess, *args)
            elif op == "begin_polygon":
                lib.gluTessBeginPolygon(tess, None)
            elif op == "begin_contour":
                lib.gluTessBeginContour(tess)
            elif op == "vertex":
                n += 1
                c = (ctypes.c_double * 3)(*args)
                coords_keep.append(c)
                lib.gluTessVertex(tess, c, ctypes.c_void_p(n))
            elif op == "end_contour":
                lib.gluTessEndContour(tess)
            elif op == "end_polygon":
                lib.gluTessEndPolygon(tess)
            elif op == "callback":   # re-register (or with None unset) one callback
                which, on = args
                cb = {GLU_TESS_EDGE_FLAG: keep[4], GLU_TESS_COMBINE: keep[5]}[which]
                lib.gluTessCallback(tess, which, ctypes.cast(cb, ctypes.c_void_p) if on else None)
            else:
                raise ValueError(op)
    finally:
        lib.gluDeleteTess(tess)
    return events


def script_phong(ops, *, edge_flag=False, combine=True):
    """The same on phong.gl._tess.Tessellator."""
    events: list = []
    counter = [1_000_000]
    t = _tess.Tessellator()
    t.cb_begin = lambda ty: events.append(("begin", int(ty)))
    t.cb_vertex = lambda d: events.append(("vertex", d))
    t.cb_end = lambda: events.append(("end",))
    t.cb_error = lambda c: events.append(("error", int(c)))

    def on_edge(f):
        events.append(("edge", int(f)))

    def on_combine(coords, data, weights):
        new = counter[0]
        counter[0] += 1
        events.append(("combine", tuple(float(c) for c in coords), tuple(data),
                       tuple(_f32(w) for w in weights), new))
        return True, new

    if edge_flag:
        t.cb_edge_flag = on_edge
    if combine:
        t.cb_combine = on_combine
    n = 0
    for op, *args in ops:
        if op == "property":
            t.set_property(args[0], args[1])
        elif op == "get":
            events.append(("value", t.get_property(args[0])))
        elif op == "normal":
            t.normal = list(args)
        elif op == "begin_polygon":
            t.begin_polygon()
        elif op == "begin_contour":
            t.begin_contour()
        elif op == "vertex":
            n += 1
            t.vertex(tuple(args), n)
        elif op == "end_contour":
            t.end_contour()
        elif op == "end_polygon":
            t.end_polygon()
        elif op == "callback":
            which, on = args
            if which == GLU_TESS_EDGE_FLAG:
                t.cb_edge_flag = on_edge if on else None
            else:
                t.cb_combine = on_combine if on else None
        else:
            raise ValueError(op)
    t.delete()
    return events


def run_libglu(contours, *, edge_flag=False, combine=True, **props):
    return script_libglu(polygon_ops(contours, **props), edge_flag=edge_flag, combine=combine)


def run_phong(contours, *, edge_flag=False, combine=True, **props):
    return script_phong(polygon_ops(contours, **props), edge_flag=edge_flag, combine=combine)
