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


def run_libglu(contours, *, winding=None, boundary=None, normal=None, edge_flag=False,
               combine=True, tolerance=None, api="tess"):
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
    try:
        for which, cb in zip((GLU_TESS_BEGIN, GLU_TESS_VERTEX, GLU_TESS_END, GLU_TESS_ERROR),
                             keep, strict=False):
            lib.gluTessCallback(tess, which, ctypes.cast(cb, ctypes.c_void_p))
        if edge_flag:
            lib.gluTessCallback(tess, GLU_TESS_EDGE_FLAG, ctypes.cast(keep[4], ctypes.c_void_p))
        if combine:
            lib.gluTessCallback(tess, GLU_TESS_COMBINE, ctypes.cast(keep[5], ctypes.c_void_p))
        if winding is not None:
            lib.gluTessProperty(tess, _tess.TESS_WINDING_RULE, float(winding))
        if boundary is not None:
            lib.gluTessProperty(tess, _tess.TESS_BOUNDARY_ONLY, float(boundary))
        if tolerance is not None:
            lib.gluTessProperty(tess, _tess.TESS_TOLERANCE, float(tolerance))
        if normal is not None:
            lib.gluTessNormal(tess, *map(float, normal))
        coords_keep = []
        n = 0
        lib.gluTessBeginPolygon(tess, None)
        for contour in contours:
            lib.gluTessBeginContour(tess)
            for p in contour:
                n += 1
                c = (ctypes.c_double * 3)(*map(float, p))
                coords_keep.append(c)
                lib.gluTessVertex(tess, c, ctypes.c_void_p(n))
            lib.gluTessEndContour(tess)
        lib.gluTessEndPolygon(tess)
    finally:
        lib.gluDeleteTess(tess)
    return events


def run_phong(contours, *, winding=None, boundary=None, normal=None, edge_flag=False,
              combine=True, tolerance=None, api="tess"):
    events: list = []
    counter = [1_000_000]
    t = _tess.Tessellator()
    t.cb_begin = lambda ty: events.append(("begin", int(ty)))
    t.cb_vertex = lambda d: events.append(("vertex", d))
    t.cb_end = lambda: events.append(("end",))
    t.cb_error = lambda c: events.append(("error", int(c)))
    if edge_flag:
        t.cb_edge_flag = lambda f: events.append(("edge", int(f)))
    if combine:
        def on_combine(coords, data, weights):
            new = counter[0]
            counter[0] += 1
            events.append(("combine", tuple(float(c) for c in coords), tuple(data),
                           tuple(_f32(w) for w in weights), new))
            return True, new
        t.cb_combine = on_combine
    if winding is not None:
        t.set_property(_tess.TESS_WINDING_RULE, float(winding))
    if boundary is not None:
        t.set_property(_tess.TESS_BOUNDARY_ONLY, float(boundary))
    if tolerance is not None:
        t.set_property(_tess.TESS_TOLERANCE, float(tolerance))
    if normal is not None:
        t.normal = [float(x) for x in normal]
    n = 0
    t.begin_polygon()
    for contour in contours:
        t.begin_contour()
        for p in contour:
            n += 1
            t.vertex(tuple(map(float, p)), n)
        t.end_contour()
    t.end_polygon()
    t.delete()
    return events
