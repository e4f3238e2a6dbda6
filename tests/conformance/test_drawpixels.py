"""glDrawPixels against Mesa (GL 2.1 §3.6.4): formats and types, unpack rules, glPixelZoom,
glPixelTransfer scale / bias, the raster position's z through the depth test, scissor
and masks; the image, the depth buffer, errors and the queries after each call."""

import numpy as np
import pytest

from phong.conformance.runner import phong_modules
from phong.reference import mesa

RNG = np.random.default_rng(11)
U8 = RNG.integers(0, 256, 4 * 24 * 20, dtype=np.uint8)
F32 = RNG.random(4 * 24 * 20).astype(np.float32) * 1.2 - 0.1
U16 = RNG.integers(0, 65536, 4 * 24 * 20, dtype=np.uint16)
DEPTH = RNG.random(24 * 20).astype(np.float32)

_ORTHO = [("glMatrixMode", "GL_PROJECTION"), ("glLoadIdentity",),
          ("glOrtho", 0.0, 64.0, 0.0, 48.0, -1.0, 1.0), ("glMatrixMode", "GL_MODELVIEW"),
          ("glClearColor", 0.1, 0.2, 0.3, 1.0), ("glClear", "GL_COLOR_BUFFER_BIT")]


def _dp(w, h, fmt, type_, data):
    return ("glDrawPixels", w, h, fmt, type_, data)


CASES = {
    "rgba_ubyte": _ORTHO + [("glRasterPos2f", 3.0, 4.0), _dp(24, 20, "GL_RGBA", "GL_UNSIGNED_BYTE", U8)],
    "rgb_ubyte_align": _ORTHO + [("glRasterPos2f", 3.0, 4.0), _dp(23, 13, "GL_RGB", "GL_UNSIGNED_BYTE", U8)],
    "formats": _ORTHO + [("glRasterPos2f", 1.0, 1.0), _dp(10, 10, "GL_LUMINANCE", "GL_UNSIGNED_BYTE", U8),
                         ("glRasterPos2f", 12.0, 1.0), _dp(10, 10, "GL_LUMINANCE_ALPHA", "GL_UNSIGNED_BYTE", U8),
                         ("glRasterPos2f", 24.0, 1.0), _dp(10, 10, "GL_BGRA", "GL_UNSIGNED_BYTE", U8),
                         ("glRasterPos2f", 36.0, 1.0), _dp(10, 10, "GL_GREEN", "GL_UNSIGNED_BYTE", U8),
                         ("glRasterPos2f", 48.0, 1.0), _dp(10, 10, "GL_BGR", "GL_UNSIGNED_BYTE", U8),
                         ("glRasterPos2f", 1.0, 20.0), _dp(10, 10, "GL_ALPHA", "GL_UNSIGNED_BYTE", U8)],
    "types": _ORTHO + [("glRasterPos2f", 1.0, 1.0), _dp(12, 10, "GL_RGBA", "GL_FLOAT", F32),
                       ("glRasterPos2f", 20.0, 1.0), _dp(12, 10, "GL_RGBA", "GL_UNSIGNED_SHORT", U16),
                       ("glRasterPos2f", 40.0, 1.0), _dp(12, 10, "GL_RGB", "GL_BYTE", U8),
                       ("glRasterPos2f", 1.0, 20.0), _dp(12, 10, "GL_RGB", "GL_SHORT", U16)],
    "unpack": _ORTHO + [("glPixelStorei", "GL_UNPACK_ALIGNMENT", 1),
                        ("glPixelStorei", "GL_UNPACK_ROW_LENGTH", 24),
                        ("glPixelStorei", "GL_UNPACK_SKIP_PIXELS", 3),
                        ("glPixelStorei", "GL_UNPACK_SKIP_ROWS", 2),
                        ("glRasterPos2f", 4.0, 4.0), _dp(15, 9, "GL_RGB", "GL_UNSIGNED_BYTE", U8)],
    "fractional": _ORTHO + [("glRasterPos2f", 3.5, 4.49), _dp(8, 8, "GL_RGBA", "GL_UNSIGNED_BYTE", U8),
                            ("glRasterPos2f", 20.51, 4.5), _dp(8, 8, "GL_RGBA", "GL_UNSIGNED_BYTE", U8)],
    "zoom": _ORTHO + [("glPixelZoom", 2.0, 3.0), ("glRasterPos2f", 2.0, 2.0),
                      _dp(8, 6, "GL_RGBA", "GL_UNSIGNED_BYTE", U8),
                      ("glPixelZoom", 1.5, 0.5), ("glRasterPos2f", 30.0, 2.0),
                      _dp(8, 6, "GL_RGBA", "GL_UNSIGNED_BYTE", U8),
                      ("glPixelZoom", -1.0, 1.0), ("glRasterPos2f", 60.0, 30.0),
                      _dp(8, 6, "GL_RGBA", "GL_UNSIGNED_BYTE", U8)],
    "transfer": _ORTHO + [("glPixelTransferf", "GL_RED_SCALE", 0.5), ("glPixelTransferf", "GL_GREEN_BIAS", 0.25),
                          ("glPixelTransferf", "GL_BLUE_SCALE", 2.0), ("glPixelTransferi", "GL_ALPHA_BIAS", 1),
                          ("glRasterPos2f", 3.0, 4.0), _dp(24, 20, "GL_RGBA", "GL_UNSIGNED_BYTE", U8),
                          ("glGetFloatv", "GL_RED_SCALE"), ("glPixelTransferf", "GL_RED_SCALE", 1.0),
                          ("glPixelTransferf", "GL_GREEN_BIAS", 0.0),
                          ("glPixelTransferf", "GL_BLUE_SCALE", 1.0),   # reading back applies
                          ("glPixelTransferf", "GL_ALPHA_BIAS", 0.0)],  # them too (§4.3.2)
    "depth_test": _ORTHO + [("glClear", "GL_DEPTH_BUFFER_BIT"), ("glEnable", "GL_DEPTH_TEST"),
                            ("glRasterPos3f", 2.0, 2.0, 0.3), _dp(24, 20, "GL_RGBA", "GL_UNSIGNED_BYTE", U8),
                            ("glRasterPos3f", 10.0, 10.0, 0.0), _dp(24, 20, "GL_RGB", "GL_FLOAT", F32),
                            ("glDepthFunc", "GL_GREATER"), ("glRasterPos3f", 20.0, 5.0, -0.5),
                            _dp(24, 20, "GL_LUMINANCE", "GL_UNSIGNED_BYTE", U8)],
    "depth_component": _ORTHO + [("glClear", "GL_DEPTH_BUFFER_BIT"), ("glEnable", "GL_DEPTH_TEST"),
                                 ("glDepthFunc", "GL_ALWAYS"), ("glColor3f", 0.9, 0.4, 0.1),
                                 ("glRasterPos2f", 5.0, 5.0),
                                 _dp(24, 20, "GL_DEPTH_COMPONENT", "GL_FLOAT", DEPTH)],
    "scissor_mask": _ORTHO + [("glEnable", "GL_SCISSOR_TEST"), ("glScissor", 6, 6, 10, 8),
                              ("glColorMask", 1, 0, 1, 1), ("glRasterPos2f", 2.0, 2.0),
                              _dp(24, 20, "GL_RGBA", "GL_UNSIGNED_BYTE", U8)],
    "edges_invalid": _ORTHO + [("glRasterPos2f", 50.0, 40.0), _dp(24, 20, "GL_RGBA", "GL_UNSIGNED_BYTE", U8),
                               ("glRasterPos2f", 80.0, 4.0), _dp(24, 20, "GL_RGBA", "GL_UNSIGNED_BYTE", U8),
                               ("glWindowPos2i", -5, -3), _dp(24, 20, "GL_RGBA", "GL_UNSIGNED_BYTE", U8)],
    "copy": _ORTHO + [("glRasterPos2f", 3.0, 4.0), _dp(24, 20, "GL_RGBA", "GL_UNSIGNED_BYTE", U8),
                      ("glRasterPos2f", 20.4, 15.6), ("glCopyPixels", 0, 0, 30, 28, "GL_COLOR"),
                      ("glPixelZoom", 1.5, 2.0), ("glRasterPos2f", 40.0, 22.0),
                      ("glCopyPixels", 5, 5, 10, 10, "GL_COLOR"), ("glPixelZoom", 1.0, 1.0),
                      ("glRasterPos2f", 50.0, 2.0), ("glCopyPixels", -5, -5, 12, 12, "GL_COLOR"),
                      ("glCopyPixels", 0, 0, 4, 4, "GL_STENCIL"), ("glCopyPixels", 0, 0, 4, 4, "GL_RGBA"),
                      ("glCopyPixels", 0, 0, -4, 4, "GL_COLOR")],
    "copy_depth": _ORTHO + [("glClear", "GL_DEPTH_BUFFER_BIT"), ("glEnable", "GL_DEPTH_TEST"),
                            ("glDepthFunc", "GL_ALWAYS"), ("glRasterPos2f", 5.0, 5.0),
                            _dp(24, 20, "GL_DEPTH_COMPONENT", "GL_FLOAT", DEPTH),
                            ("glRasterPos2f", 30.0, 20.0), ("glCopyPixels", 5, 5, 24, 20, "GL_DEPTH")],
    "errors": _ORTHO + [("glRasterPos2f", 2.0, 2.0), _dp(-1, 2, "GL_RGBA", "GL_UNSIGNED_BYTE", U8),
                        _dp(2, 2, "GL_RGBA", "GL_DOUBLE", U8), _dp(2, 2, "GL_DEPTH", "GL_UNSIGNED_BYTE", U8),
                        _dp(2, 2, "GL_RGB", "GL_UNSIGNED_SHORT_4_4_4_4", U8),
                        _dp(2, 2, "GL_RGBA", "GL_BITMAP", U8), _dp(0, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", U8),
                        ("glPixelTransferf", "GL_RED", 1.0)],
    # blending, logic op and the stencil test on the rectangle's fragments (§4.1)
    "blend": _ORTHO + [("glEnable", "GL_BLEND"), ("glBlendFunc", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA"),
                       ("glRasterPos2f", 3.0, 4.0), _dp(24, 20, "GL_RGBA", "GL_UNSIGNED_BYTE", U8),
                       ("glBlendEquation", "GL_MAX"), ("glRasterPos2f", 30.0, 10.0), _dp(24, 20, "GL_RGBA", "GL_UNSIGNED_BYTE", U8),
                       ("glBlendEquation", "GL_FUNC_ADD"), ("glBlendColor", 0.2, 0.4, 0.6, 0.8),
                       ("glBlendFuncSeparate", "GL_CONSTANT_COLOR", "GL_ONE", "GL_ONE", "GL_ZERO"),
                       ("glRasterPos2f", 20.0, 24.0), _dp(24, 20, "GL_RGBA", "GL_UNSIGNED_BYTE", U8)],
    "logic_op": _ORTHO + [("glEnable", "GL_COLOR_LOGIC_OP"), ("glLogicOp", "GL_XOR"),
                          ("glRasterPos2f", 3.0, 4.0), _dp(24, 20, "GL_RGBA", "GL_UNSIGNED_BYTE", U8),
                          ("glLogicOp", "GL_AND_REVERSE"), ("glRasterPos2f", 12.0, 9.0), _dp(24, 20, "GL_RGBA", "GL_UNSIGNED_BYTE", U8)],
    "stencil": _ORTHO + [("glClearStencil", 0), ("glClear", "GL_STENCIL_BUFFER_BIT"),
                         ("glEnable", "GL_STENCIL_TEST"), ("glStencilFunc", "GL_ALWAYS", 1, 255),
                         ("glStencilOp", "GL_KEEP", "GL_KEEP", "GL_INCR"),
                         ("glRasterPos2f", 3.0, 4.0), _dp(24, 20, "GL_RGBA", "GL_UNSIGNED_BYTE", U8),
                         ("glStencilFunc", "GL_EQUAL", 1, 255), ("glColorMask", 1, 0, 1, 1),
                         ("glRasterPos2f", 12.0, 9.0), _dp(24, 20, "GL_RGBA", "GL_UNSIGNED_BYTE", U8),
                         ("glStencilFunc", "GL_NOTEQUAL", 0, 255), ("glStencilOp", "GL_ZERO", "GL_KEEP", "GL_INVERT"),
                         ("glRasterPos2f", 8.0, 2.0), _dp(24, 20, "GL_RGBA", "GL_UNSIGNED_BYTE", U8)],
}
QUERIES = ["GL_ZOOM_X", "GL_ZOOM_Y", "GL_RED_SCALE", "GL_GREEN_BIAS", "GL_ALPHA_BIAS",
           "GL_CURRENT_RASTER_POSITION"]


def _resolve(GL, arg):
    if isinstance(arg, str):
        return int(getattr(GL, arg))
    return arg


def _run(GL, calls):
    out = []
    for name, *args in calls:
        try:
            getattr(GL, name)(*[_resolve(GL, a) for a in args])
            err = 0
        except Exception as e:
            err = int(getattr(e, "err", -1))
        out.append((name, err))
    q = {name: np.asarray(GL.glGetFloatv(getattr(GL, name))).tolist() for name in QUERIES}
    return out, q


@pytest.mark.parametrize("case", list(CASES))
def test_drawpixels_matches_mesa(mesa_ok, case):
    calls = CASES[case]
    gl_m, _glu, _glut = mesa.modules()
    with mesa.MesaSession(64, 48, stencil=case == "stencil") as s:
        ref = _run(gl_m, calls)
        ref_img, ref_depth = s.read()
    from phong.gl import _context

    gl_p, _glu, _glut = phong_modules()
    ctx = _context.make_context(64, 48, case == "stencil")
    try:
        got = _run(gl_p, calls)
        img = ctx.read_rgba()[::-1]
        depth = ctx.read_depth()[::-1]
    finally:
        _context.set_current(None)
    assert got[0] == ref[0], "errors differ"
    assert got[1] == ref[1], "queries differ"
    diff = np.abs(img.astype(int) - ref_img.astype(int)).max(-1)
    assert diff.max() == 0, f"{int((diff > 0).sum())} px differ (max {diff.max()})"
    assert np.array_equal(depth, ref_depth), f"{int((depth != ref_depth).sum())} depths differ"
