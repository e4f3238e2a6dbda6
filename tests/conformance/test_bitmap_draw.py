"""glBitmap against Mesa (GL 2.1 §3.7): the image, the raster position after each call
and the errors, under the unpack modes and the per-fragment operations that apply."""

import numpy as np
import pytest

from phong.conformance.runner import phong_modules
from phong.reference import mesa

RNG = np.random.default_rng(7)
BITS = bytes(RNG.integers(0, 256, 512, dtype=np.uint8))

_ORTHO = [("glMatrixMode", "GL_PROJECTION"), ("glLoadIdentity",),
          ("glOrtho", 0.0, 64.0, 0.0, 48.0, -1.0, 1.0), ("glMatrixMode", "GL_MODELVIEW"),
          ("glClearColor", 0.1, 0.2, 0.3, 1.0), ("glClear", "GL_COLOR_BUFFER_BIT")]
_QUAD = [("glEnable", "GL_DEPTH_TEST"), ("glColor3f", 0.31, 0.61, 0.21), ("glBegin", "GL_QUADS"),
         ("glVertex3f", 20.0, 0.0, 0.1), ("glVertex3f", 44.0, 0.0, 0.1),
         ("glVertex3f", 44.0, 48.0, 0.1), ("glVertex3f", 20.0, 48.0, 0.1), ("glEnd",)]


def _bm(w, h, xo, yo, xm, ym, data=BITS):
    return ("glBitmap", w, h, xo, yo, xm, ym, data)


CASES = {
    "simple": _ORTHO + [("glColor3f", 1.0, 0.5, 0.25), ("glRasterPos2f", 5.0, 6.0),
                        _bm(16, 12, 0.0, 0.0, 17.0, 0.0), _bm(11, 9, 2.5, -1.5, 3.25, 4.75),
                        _bm(7, 20, 0.0, 0.0, 0.0, 0.0)],
    "fractions": _ORTHO + [("glRasterPos2f", 10.49, 10.51), _bm(9, 9, 0.5, 0.5, 0.4, 0.6),
                           _bm(9, 9, 0.5, 0.5, 0.4, 0.6), _bm(9, 9, -0.01, 0.99, 1.0, 1.0)],
    "color_after": _ORTHO + [("glRasterPos2f", 3.0, 3.0), ("glColor3f", 1.0, 0.0, 0.0),
                             _bm(8, 8, 0.0, 0.0, 10.0, 0.0)],
    "alignment": _ORTHO + [("glPixelStorei", "GL_UNPACK_ALIGNMENT", 1),
                           ("glRasterPos2f", 2.0, 2.0), _bm(13, 10, 0.0, 0.0, 20.0, 0.0),
                           ("glPixelStorei", "GL_UNPACK_ALIGNMENT", 8),
                           _bm(13, 5, 0.0, 0.0, 20.0, 0.0)],
    "unpack": _ORTHO + [("glPixelStorei", "GL_UNPACK_LSB_FIRST", 1),
                        ("glPixelStorei", "GL_UNPACK_ROW_LENGTH", 24),
                        ("glPixelStorei", "GL_UNPACK_SKIP_PIXELS", 3),
                        ("glPixelStorei", "GL_UNPACK_SKIP_ROWS", 2),
                        ("glRasterPos2f", 4.0, 4.0), _bm(12, 8, 0.0, 0.0, 0.0, 0.0)],
    "edges": _ORTHO + [("glRasterPos2f", 60.0, 40.0), _bm(16, 16, 0.0, 0.0, 0.0, 0.0),
                       ("glRasterPos2f", 1.0, 1.0), _bm(16, 16, 5.0, 5.0, 0.0, 0.0)],
    "invalid": _ORTHO + [("glRasterPos2f", 100.0, 5.0), _bm(8, 8, 0.0, 0.0, -50.0, 0.0),
                         _bm(8, 8, 0.0, 0.0, -50.0, 0.0)],
    "window_pos": _ORTHO + [("glWindowPos2f", 70.0, 5.0), _bm(8, 8, 0.0, 0.0, -20.0, 0.0),
                            _bm(8, 8, 0.0, 0.0, -20.0, 0.0), ("glWindowPos2f", -3.0, -3.0),
                            _bm(8, 8, 0.0, 0.0, 0.0, 0.0)],
    "errors": _ORTHO + [_bm(-1, 8, 0.0, 0.0, 1.0, 0.0), _bm(8, -1, 0.0, 0.0, 1.0, 0.0),
                        ("glBegin", "GL_POINTS"), _bm(8, 8, 0.0, 0.0, 1.0, 0.0), ("glEnd",),
                        _bm(0, 0, 0.0, 0.0, 2.5, 3.5)],
    "depth": _ORTHO + [("glClear", "GL_DEPTH_BUFFER_BIT")] + _QUAD + [
        ("glColor3f", 1.0, 1.0, 0.0), ("glRasterPos3f", 14.0, 5.0, 0.0),
        _bm(16, 16, 0.0, 0.0, 0.0, 18.0), ("glRasterPos3f", 14.0, 23.0, -0.3),
        _bm(16, 16, 0.0, 0.0, 0.0, 0.0), ("glDepthFunc", "GL_GREATER"),
        ("glRasterPos3f", 30.0, 5.0, 0.1), _bm(16, 16, 0.0, 0.0, 0.0, 0.0)],
    "depth_equal": _ORTHO + [("glClear", "GL_DEPTH_BUFFER_BIT")] + _QUAD + [
        ("glDepthFunc", "GL_EQUAL"), ("glColor3f", 1.0, 1.0, 1.0),
        ("glRasterPos3f", 18.0, 5.0, 0.1), _bm(16, 16, 0.0, 0.0, 0.0, 0.0)],
    "depth_mask": _ORTHO + [("glClear", "GL_DEPTH_BUFFER_BIT"), ("glEnable", "GL_DEPTH_TEST"),
                            ("glDepthMask", 0), ("glRasterPos3f", 4.0, 4.0, 0.5),
                            _bm(16, 16, 0.0, 0.0, 0.0, 0.0), ("glDepthMask", 1),
                            ("glRasterPos3f", 8.0, 8.0, 0.7), _bm(16, 16, 0.0, 0.0, 0.0, 0.0)],
    "scissor_mask": _ORTHO + [("glEnable", "GL_SCISSOR_TEST"), ("glScissor", 6, 6, 10, 8),
                              ("glColorMask", 1, 0, 1, 1), ("glColor3f", 1.0, 1.0, 1.0),
                              ("glRasterPos2f", 2.0, 2.0), _bm(20, 20, 0.0, 0.0, 0.0, 0.0)],
    "alpha_test": _ORTHO + [("glEnable", "GL_ALPHA_TEST"), ("glAlphaFunc", "GL_GREATER", 0.5),
                            ("glColor4f", 1.0, 1.0, 1.0, 0.4), ("glRasterPos2f", 2.0, 2.0),
                            _bm(16, 16, 0.0, 0.0, 0.0, 0.0), ("glColor4f", 1.0, 0.0, 1.0, 0.6),
                            ("glRasterPos2f", 22.0, 2.0), _bm(16, 16, 0.0, 0.0, 0.0, 0.0)],
    "persp_lit": [("glMatrixMode", "GL_PROJECTION"), ("glFrustum", -1.0, 1.0, -0.75, 0.75, 1.0, 10.0),
                  ("glMatrixMode", "GL_MODELVIEW"), ("glTranslatef", 0.0, 0.0, -3.0),
                  ("glEnable", "GL_LIGHTING"), ("glEnable", "GL_LIGHT0"),
                  ("glNormal3f", 0.0, 0.6, 0.8), ("glRasterPos3f", -0.5, -0.2, 0.3),
                  _bm(24, 16, 0.0, 0.0, 0.0, 0.0)],
    # llvmpipe draws cached bitmaps under the state of the next draw / clear / read:
    "hud_cache": _ORTHO + [("glClear", "GL_DEPTH_BUFFER_BIT")] + _QUAD + [
        ("glDisable", "GL_DEPTH_TEST"), ("glColor3f", 1.0, 1.0, 1.0),
        ("glRasterPos3f", 10.0, 10.0, 0.5), _bm(16, 16, 0.0, 0.0, 16.0, 0.0),
        _bm(16, 16, 0.0, 0.0, 16.0, 0.0), ("glEnable", "GL_DEPTH_TEST"),
        ("glColorMask", 1, 1, 0, 1)],
    "cache_breaks": _ORTHO + [("glRasterPos2f", 2.0, 2.0), _bm(16, 16, 0.0, 0.0, 500.0, 0.0),
                              _bm(16, 16, 0.0, 0.0, -490.0, 20.0),
                              ("glEnable", "GL_SCISSOR_TEST"), ("glScissor", 0, 0, 20, 48),
                              _bm(16, 40, 0.0, 0.0, 20.0, 0.0),
                              ("glRasterPos2f", 40.0, 2.0), ("glColor3f", 0.0, 1.0, 0.0),
                              _bm(16, 16, 0.0, 0.0, 0.0, 0.0), ("glDisable", "GL_SCISSOR_TEST"),
                              ("glRasterPos2f", 40.0, 20.0), ("glColor3f", 1.0, 1.0, 0.0),
                              _bm(16, 16, 0.0, 0.0, 0.0, 0.0), ("glFlush",),
                              ("glEnable", "GL_SCISSOR_TEST")],
    "display_list": _ORTHO + [("glNewList", 1, "GL_COMPILE"),
                              ("glPixelStorei", "GL_UNPACK_ALIGNMENT", 1),
                              _bm(13, 10, 0.0, 0.0, 15.0, 0.0),
                              ("glPixelStorei", "GL_UNPACK_ALIGNMENT", 4), ("glEndList",),
                              ("glRasterPos2f", 2.0, 2.0), ("glCallList", 1), ("glCallList", 1)],
    # blending, logic op and the stencil test on the rectangle's fragments (§4.1)
    "blend": _ORTHO + [("glEnable", "GL_BLEND"), ("glBlendFunc", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA"),
                       ("glColor4f", 0.9, 0.5, 0.2, 0.6), ("glRasterPos2f", 3.0, 4.0), _bm(16, 16, 0.0, 0.0, 0.0, 0.0),
                       ("glBlendEquation", "GL_MAX"), ("glRasterPos2f", 30.0, 10.0), _bm(16, 16, 0.0, 0.0, 0.0, 0.0),
                       ("glBlendEquation", "GL_FUNC_ADD"), ("glBlendColor", 0.2, 0.4, 0.6, 0.8),
                       ("glBlendFuncSeparate", "GL_CONSTANT_COLOR", "GL_ONE", "GL_ONE", "GL_ZERO"),
                       ("glRasterPos2f", 20.0, 24.0), _bm(16, 16, 0.0, 0.0, 0.0, 0.0)],
    "logic_op": _ORTHO + [("glEnable", "GL_COLOR_LOGIC_OP"), ("glLogicOp", "GL_XOR"),
                          ("glColor4f", 0.9, 0.5, 0.2, 0.6), ("glRasterPos2f", 3.0, 4.0), _bm(16, 16, 0.0, 0.0, 0.0, 0.0),
                          ("glLogicOp", "GL_AND_REVERSE"), ("glRasterPos2f", 12.0, 9.0), _bm(16, 16, 0.0, 0.0, 0.0, 0.0)],
    "stencil": _ORTHO + [("glClearStencil", 0), ("glClear", "GL_STENCIL_BUFFER_BIT"),
                         ("glEnable", "GL_STENCIL_TEST"), ("glStencilFunc", "GL_ALWAYS", 1, 255),
                         ("glStencilOp", "GL_KEEP", "GL_KEEP", "GL_INCR"), ("glColor4f", 0.9, 0.5, 0.2, 0.6),
                         ("glRasterPos2f", 3.0, 4.0), _bm(16, 16, 0.0, 0.0, 0.0, 0.0),
                         ("glStencilFunc", "GL_EQUAL", 1, 255), ("glColorMask", 1, 0, 1, 1),
                         ("glRasterPos2f", 12.0, 9.0), _bm(16, 16, 0.0, 0.0, 0.0, 0.0),
                         ("glStencilFunc", "GL_NOTEQUAL", 0, 255), ("glStencilOp", "GL_ZERO", "GL_KEEP", "GL_INVERT"),
                         ("glRasterPos2f", 8.0, 2.0), _bm(16, 16, 0.0, 0.0, 0.0, 0.0)],
}


def _resolve(GL, arg):
    if isinstance(arg, str):
        v = 0
        for part in arg.split("|"):
            v |= int(getattr(GL, part))
        return v
    return arg


def _run(GL, calls):
    out = []
    for name, *args in calls:
        try:
            getattr(GL, name)(*[_resolve(GL, a) for a in args])
            err = 0
        except Exception as e:
            err = int(getattr(e, "err", -1))
        pos = np.asarray(GL.glGetFloatv(GL.GL_CURRENT_RASTER_POSITION)).tolist() \
            if name != "glBegin" and name != "glVertex3f" else None
        out.append((name, err, pos))
    return out


@pytest.mark.parametrize("case", list(CASES))
def test_bitmap_matches_mesa(mesa_ok, case):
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
        depth = ctx.read_depth()[::-1] if ctx.read_depth().shape == ref_depth.shape else None
    finally:
        _context.set_current(None)
    assert [g[:2] for g in got] == [r[:2] for r in ref], "errors differ"
    assert [g[2] for g in got] == [r[2] for r in ref], "raster positions differ"
    diff = np.abs(img.astype(int) - ref_img.astype(int)).max(-1)
    assert diff.max() == 0, f"{int((diff > 0).sum())} px differ (max {diff.max()})"
    if depth is not None:
        assert np.array_equal(depth, ref_depth)
