"""Former NullFunctions that are state (phong.gl._pixelmap, phong.gl._indexstate) against
PyOpenGL on Mesa llvmpipe: the same calls on both, compared result for result (values,
dtypes, error codes; docs/GL-SEMANTICS.md §25.3–25.4)."""

import numpy as np
import pytest

import phong.gl
from phong.gl.GL import *


def calls(GL):
    M = {n: getattr(GL, f"GL_PIXEL_MAP_{n}") for n in
         ("I_TO_I", "S_TO_S", "I_TO_R", "I_TO_G", "I_TO_B", "I_TO_A", "R_TO_R", "G_TO_G",
          "B_TO_B", "A_TO_A")}
    out = [("glGetIntegerv", GL.GL_MAX_PIXEL_MAP_TABLE)]
    for m in M.values():
        out += [("glGetPixelMapfv", m), ("glGetPixelMapuiv", m), ("glGetPixelMapusv", m),
                ("glGetIntegerv", int(m) + 0x40)]
    sets = [("glPixelMapfv", M["R_TO_R"], 3, [0.0, 0.5, 1.5]),
            ("glPixelMapfv", M["I_TO_R"], 3, [0.0, 0.5, 1.0]),
            ("glPixelMapfv", M["I_TO_R"], 4, [0.0, -0.5, 1.0, 0.25]),
            ("glPixelMapfv", M["I_TO_I"], 2, [1.5, 300.7]),
            ("glPixelMapuiv", M["S_TO_S"], 2, [5, 4000000000]),
            ("glPixelMapuiv", M["G_TO_G"], 2, [5, 4000000000]),
            ("glPixelMapusv", M["B_TO_B"], 2, [5, 65535]),
            ("glPixelMapusv", M["I_TO_A"], 2, [5, 65535]),
            ("glPixelMapfv", M["A_TO_A"], 0, []),
            ("glPixelMapfv", M["A_TO_A"], 257, [0.25] * 257),
            ("glPixelMapfv", M["A_TO_A"], 256, list(np.linspace(-1, 2, 256))),
            ("glPixelMapfv", M["I_TO_G"], 8, list(np.linspace(0, 1, 8))),
            ("glPixelMapusv", M["S_TO_S"], 4, [1, 2, 3, 65535]),
            ("glPixelMapfv", GL.GL_TEXTURE_2D, 2, [0.0, 0.0]),
            ("glGetPixelMapfv", GL.GL_TEXTURE_2D)]
    for s in sets:
        out.append(s)
        if s[0].startswith("glPixelMap") and int(s[1]) in [int(v) for v in M.values()]:
            out += [("glGetPixelMapfv", s[1]), ("glGetPixelMapuiv", s[1]),
                    ("glGetPixelMapusv", s[1]), ("glGetIntegerv", int(s[1]) + 0x40)]
    out += [("glGetIntegerv", GL.GL_CURRENT_INDEX), ("glGetFloatv", GL.GL_CURRENT_INDEX)]
    for f, v in (("glIndexf", 3.5), ("glIndexf", 2.5), ("glIndexub", 200), ("glIndexdv", [9.25]),
                 ("glIndexi", -3), ("glIndexs", 7), ("glIndexd", 1e6), ("glIndexfv", [0.75]),
                 ("glIndexiv", [12]), ("glIndexsv", [-2]), ("glIndexubv", [255])):
        out += [(f, v), ("glGetIntegerv", GL.GL_CURRENT_INDEX),
                ("glGetFloatv", GL.GL_CURRENT_INDEX)]
    out += [("glGetIntegerv", GL.GL_INDEX_WRITEMASK), ("glIndexMask", 5),
            ("glGetIntegerv", GL.GL_INDEX_WRITEMASK), ("glIndexMask", 0xFFFFFFFF),
            ("glGetIntegerv", GL.GL_INDEX_WRITEMASK), ("glGetFloatv", GL.GL_INDEX_WRITEMASK)]
    out += [("glGetFloatv", GL.GL_SAMPLE_COVERAGE_VALUE),
            ("glGetBooleanv", GL.GL_SAMPLE_COVERAGE_INVERT),
            ("glSampleCoverage", 0.3, GL.GL_TRUE), ("glGetFloatv", GL.GL_SAMPLE_COVERAGE_VALUE),
            ("glGetBooleanv", GL.GL_SAMPLE_COVERAGE_INVERT),
            ("glSampleCoverage", 1.5, GL.GL_FALSE), ("glGetFloatv", GL.GL_SAMPLE_COVERAGE_VALUE),
            ("glSampleCoverage", -0.5, GL.GL_TRUE), ("glGetFloatv", GL.GL_SAMPLE_COVERAGE_VALUE),
            ("glGetIntegerv", GL.GL_SAMPLE_BUFFERS), ("glGetIntegerv", GL.GL_SAMPLES)]
    ia = np.arange(6, dtype=np.float32)
    out += [("glGetIntegerv", GL.GL_INDEX_ARRAY_TYPE), ("glGetIntegerv", GL.GL_INDEX_ARRAY_STRIDE),
            ("glIndexPointer", GL.GL_FLOAT, 8, ia), ("glGetIntegerv", GL.GL_INDEX_ARRAY_TYPE),
            ("glGetIntegerv", GL.GL_INDEX_ARRAY_STRIDE), ("glIndexPointer", GL.GL_BYTE, 0, ia),
            ("glIndexPointer", GL.GL_SHORT, -1, ia), ("glIndexPointerub", ia.astype(np.uint8)),
            ("glGetIntegerv", GL.GL_INDEX_ARRAY_TYPE), ("glIndexPointerb", ia.astype(np.int8)),
            ("glGetIntegerv", GL.GL_INDEX_ARRAY_TYPE), ("glIndexPointerd", ia),
            ("glGetIntegerv", GL.GL_INDEX_ARRAY_TYPE), ("glEnableClientState", GL.GL_INDEX_ARRAY),
            ("glIsEnabled", GL.GL_INDEX_ARRAY), ("glDisableClientState", GL.GL_INDEX_ARRAY)]
    out += [("glGetPolygonStipple",), ("glPolygonStipple", bytes(range(128))),
            ("glGetPolygonStipple",)]
    out += [(f"glInitGl{v}VERSION",) for v in ("10", "11", "12", "13", "14", "15", "20", "21")]
    out += [("glInitImagingARB",)]
    return out


def program(GL):
    res = []
    for name, *args in calls(GL):
        try:
            r = getattr(GL, name)(*args)
            err = int(GL.glGetError())
        except Exception as e:
            GL.glGetError()
            r, err = None, int(getattr(e, "err", -1))
        if r is not None:
            a = np.asarray(r)
            r = (str(a.dtype), a.tolist())
        res.append((name, err, r))
    return res


def test_state_as_pyopengl_on_mesa(on_both):
    ours, theirs = on_both(program)
    bad = [(i, o, t) for i, (o, t) in enumerate(zip(ours, theirs, strict=True)) if o != t]
    assert not bad, bad[:4]


def test_imaging_entry_points_are_null_as_on_mesa():
    # Mesa 22.3's libGL has no ARB_imaging entry points: PyOpenGL raises NullFunctionError
    for f in (glColorTable, glConvolutionFilter2D, glHistogram, glMinmax, glSeparableFilter2D):
        assert not bool(f)
        with pytest.raises(phong.gl.NullFunctionError):
            f()


def test_enabled_index_array_draws_as_mesa(both):
    def draw(GL):
        v = np.array([[-0.8, -0.8], [0.8, -0.7], [0.1, 0.9]], np.float32)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glEnableClientState(GL.GL_INDEX_ARRAY)
        GL.glVertexPointer(2, GL.GL_FLOAT, 0, v)
        GL.glIndexPointer(GL.GL_FLOAT, 0, np.array([1, 2, 3], np.float32))
        GL.glColor3ub(51, 153, 200)   # (0.9 would be a 229.5 tie)
        GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3)
        GL.glDisableClientState(GL.GL_INDEX_ARRAY)
        GL.glDisableClientState(GL.GL_VERTEX_ARRAY)

    ours, theirs = both(draw, 24, 24)
    assert np.array_equal(ours, theirs)
