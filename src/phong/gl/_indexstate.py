"""State-only entry points (docs/GL-SEMANTICS.md §25.4): colour-index state in an RGBA
window (GL 2.1 §2.7: the current index and the index write mask are state; nothing is
drawn with them, in GL as in phong), glSampleCoverage (no multisample buffers in a GLUT
window without GLUT_MULTISAMPLE: GL_SAMPLE_BUFFERS 0, so no effect in GL either),
glIndexPointer*, glGetPolygonStipple, and PyOpenGL's glInitGl*VERSION / glInitImagingARB, answered as
on Mesa 22.3 (GL 4.5 compatibility: every version True; GL_ARB_imaging is not exposed:
False, and its entry points are NullFunctions there as here)."""

from __future__ import annotations

import numpy as np

from phong.gl import _constants as C
from phong.gl import _convert as cv

_F32 = np.float32


def _index(ctx, value) -> None:
    ctx.misc["current_index"] = float(_F32(float(value)))


def _vec(values) -> float:
    return float(cv.raw_array(values, np.float64).reshape(-1)[0]) \
        if not isinstance(values, (list, tuple)) else float(values[0])


def glIndexMask(ctx, mask):
    ctx.misc["index_mask"] = int(np.uint32(int(mask) & 0xFFFFFFFF).view(np.int32))


def glSampleCoverage(ctx, value, invert):
    v = float(_F32(float(value)))
    ctx.misc["sample_coverage"] = (min(max(v, 0.0), 1.0) if v == v else v, bool(invert))


def glGetPolygonStipple(ctx, mask=None):
    saved = ctx.misc.get("polygon_stipple")
    if saved is None:
        return np.full(128, 255, np.uint8)
    return np.frombuffer(cv.raw_array(saved[0], np.uint8).tobytes()[:128].ljust(128, b"\0"),
                         np.uint8).copy()


INDEX_TYPES = (C.GL_UNSIGNED_BYTE, C.GL_SHORT, C.GL_INT, C.GL_FLOAT, C.GL_DOUBLE)


def glIndexPointer(ctx, type, stride, pointer):   # noqa: A002 - GL's name
    """The colour index array (GL 2.1 §2.8): client state; nothing reads it in RGBA mode."""
    from phong.gl import _arrays

    return _arrays._set_pointer(ctx, C.GL_INDEX_ARRAY, 1, type, stride, pointer)


def state_value(ctx, pname: int):
    if pname == C.GL_CURRENT_INDEX:
        return [ctx.misc.get("current_index", 1.0)], "float"
    if pname == C.GL_INDEX_WRITEMASK:
        return [ctx.misc.get("index_mask", -1)], "int"
    if pname == C.GL_SAMPLE_COVERAGE_VALUE:
        return [ctx.misc.get("sample_coverage", (1.0, False))[0]], "float"
    if pname == C.GL_SAMPLE_COVERAGE_INVERT:
        return [ctx.misc.get("sample_coverage", (1.0, False))[1]], "bool"
    if pname in (C.GL_SAMPLE_BUFFERS, C.GL_SAMPLES):
        return [0], "int"
    return None


def install(ns: dict) -> None:
    command = ns["_command"]
    for suffix, conv in (("d", float), ("f", float), ("i", int), ("s", int), ("ub", int)):
        def scalar(ctx, c, conv=conv):
            _index(ctx, conv(c))

        def vector(ctx, v, conv=conv):
            _index(ctx, conv(_vec(v)))

        scalar.__name__ = f"glIndex{suffix}"
        vector.__name__ = f"glIndex{suffix}v"
        ns[scalar.__name__] = command(begin_ok=True)(scalar)
        ns[vector.__name__] = command(begin_ok=True)(vector)
    ns["glIndexMask"] = command()(glIndexMask)
    from phong.gl import _arrays

    _arrays._TYPES[C.GL_INDEX_ARRAY] = INDEX_TYPES
    _arrays._SIZES[C.GL_INDEX_ARRAY] = (1,)
    _arrays._ARRAY_QUERIES[C.GL_INDEX_ARRAY_TYPE] = (C.GL_INDEX_ARRAY, 1)
    _arrays._ARRAY_QUERIES[C.GL_INDEX_ARRAY_STRIDE] = (C.GL_INDEX_ARRAY, 2)
    ns["glIndexPointer"] = command(begin_ok=True, compiled=False)(glIndexPointer)
    # PyOpenGL's typed forms (pointers.py): glIndexPointerb widens to GL_INT
    for suffix, t in (("b", C.GL_INT), ("d", C.GL_DOUBLE), ("f", C.GL_FLOAT), ("i", C.GL_INT),
                      ("s", C.GL_SHORT), ("ub", C.GL_UNSIGNED_BYTE)):
        name = f"glIndexPointer{suffix}"
        ns[name] = command(begin_ok=True, compiled=False)(
            _arrays._typed_pointer(name, C.GL_INDEX_ARRAY, t, 1))
    ns["glSampleCoverage"] = command()(glSampleCoverage)
    ns["glGetPolygonStipple"] = command(compiled=False)(glGetPolygonStipple)
    for v in ("10", "11", "12", "13", "14", "15", "20", "21"):
        def init(v=v) -> bool:
            return True
        init.__name__ = f"glInitGl{v}VERSION"
        init.__doc__ = "True: Mesa 22.3 llvmpipe's compatibility context is GL 4.5."
        ns[init.__name__] = init

    def glInitImagingARB() -> bool:
        """False: Mesa 22.3 does not expose GL_ARB_imaging."""
        return False

    ns["glInitImagingARB"] = glInitImagingARB
