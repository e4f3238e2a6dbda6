"""The stencil face pixel rectangles use, against Mesa (GL 2.1 §4.1.5, docs/GL-SEMANTICS.md
§15): llvmpipe draws a glBitmap as a back-facing quad, so its fragments take the BACK
face's stencil function, reference, value mask, operations and write mask (under either
glFrontFace); glDrawPixels and glCopyPixels fragments take the front face's, the back
face's when exactly one glPixelZoom factor is negative (their quad mirrored). The image
and the stencil buffer read back must be equal, under hypothesis-drawn face states."""

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from phong.conformance.runner import phong_modules
from phong.reference import mesa

W, H = 48, 40
BITS = bytes(np.random.default_rng(11).integers(0, 256, 1024, dtype=np.uint8))
FUNCS = ["GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL",
         "GL_GEQUAL", "GL_ALWAYS"]
OPS = ["GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR", "GL_INVERT",
       "GL_INCR_WRAP", "GL_DECR_WRAP"]
# the stencil buffer's starting pattern: a quad drawn with REPLACE 5 over part of it, and
# a depth quad at z 0 there so that some fragments fail the depth test (z-fail ops)
PREP = [("glClearStencil", 2), ("glClear", "GL_STENCIL_BUFFER_BIT|GL_COLOR_BUFFER_BIT|"
                                           "GL_DEPTH_BUFFER_BIT"),
        ("glEnable", "GL_STENCIL_TEST"), ("glEnable", "GL_DEPTH_TEST"),
        ("glStencilFunc", "GL_ALWAYS", 5, 255), ("glStencilOp", "GL_KEEP", "GL_KEEP", "GL_REPLACE"),
        ("glColor3ub", 51, 77, 102), ("glRectf", -0.2, -1.0, 1.0, 0.3),
        ("glStencilFunc", "GL_ALWAYS", 0, 255), ("glStencilOp", "GL_KEEP", "GL_KEEP", "GL_KEEP"),
        ("glRectf", -1.0, 0.1, 0.4, 1.0), ("glPixelStorei", "GL_UNPACK_ALIGNMENT", 1),
        ("glColor3f", 1.0, 0.5, 0.25)]
DRAWS = {
    "bitmap": [("glWindowPos3f", 3.0, 4.0, 0.5), ("glBitmap", 32, 28, 0.0, 0.0, 2.0, 1.0, BITS),
               ("glBitmap", 32, 28, 0.0, 0.0, 0.0, 0.0, BITS[7:])],   # cached: one quad
    "bitmap_big": [("glWindowPos3f", 1.0, 2.0, 0.5), ("glBitmap", 40, 36, 0.0, 0.0, 0.0, 0.0, BITS),
                   ("glBitmap", 40, 36, 0.0, 0.0, 0.0, 0.0, BITS[3:])],   # beyond the cache
    "drawpixels": [("glWindowPos3f", 3.0, 4.0, 0.5),
                   ("glDrawPixels", 20, 16, "GL_RGB", "GL_UNSIGNED_BYTE", BITS[:960])],
    "copypixels": [("glWindowPos3f", 3.0, 4.0, 0.5),
                   ("glDrawPixels", 20, 16, "GL_RGB", "GL_UNSIGNED_BYTE", BITS[:960]),
                   ("glWindowPos3f", 20.0, 18.0, 0.5), ("glCopyPixels", 0, 0, 24, 20, "GL_COLOR")],
}


def _resolve(GL, arg):
    if isinstance(arg, str):
        v = 0
        for part in arg.split("|"):
            v |= int(getattr(GL, part))
        return v
    return arg


def _run(GL, calls) -> np.ndarray:
    for name, *args in calls:
        getattr(GL, name)(*[_resolve(GL, a) for a in args])
    s = GL.glReadPixels(0, 0, W, H, GL.GL_STENCIL_INDEX, GL.GL_UNSIGNED_BYTE)
    raw = bytes(s) if isinstance(s, (bytes, bytearray)) else np.asarray(s, np.uint8).tobytes()
    return np.frombuffer(raw, np.uint8).reshape(H, W)


def _both(calls):
    gl_m, _glu, _glut = mesa.modules()
    with mesa.MesaSession(W, H, stencil=True) as s:
        ref_st = _run(gl_m, calls)
        ref_img, _ = s.read()
    from phong.gl import _context

    gl_p, _glu, _glut = phong_modules()
    ctx = _context.make_context(W, H, True)
    try:
        got_st = _run(gl_p, calls)
        img = ctx.read_rgba()[::-1]
    finally:
        _context.set_current(None)
    return ref_img, img, ref_st, got_st


face = st.tuples(st.sampled_from(FUNCS), st.integers(0, 7), st.sampled_from([255, 7, 3, 6]),
                 st.tuples(*[st.sampled_from(OPS)] * 3), st.sampled_from([255, 0x0F, 0xF0, 3]))


@settings(max_examples=200, deadline=None, suppress_health_check=list(HealthCheck))
@given(kind=st.sampled_from(sorted(DRAWS)), front=face, back=face, cw=st.booleans(),
       zoom=st.sampled_from([None, (2.0, 1.0), (-1.0, 2.0), (1.0, -1.5), (-1.0, -1.0)]))
def test_pixel_rectangle_stencil_faces_match_mesa(mesa_ok, kind, front, back, cw, zoom):
    calls = list(PREP) + ([("glFrontFace", "GL_CW")] if cw else [])
    for name, (func, ref, vmask, ops, wmask) in (("GL_FRONT", front), ("GL_BACK", back)):
        calls += [("glStencilFuncSeparate", name, func, ref, vmask),
                  ("glStencilOpSeparate", name, *ops), ("glStencilMaskSeparate", name, wmask)]
    if zoom is not None and kind in ("copypixels", "drawpixels"):
        calls.append(("glPixelZoom", *zoom))
    calls += DRAWS[kind] + [("glFlush",)]
    ref_img, img, ref_st, got_st = _both(calls)
    diff = np.abs(img.astype(int) - ref_img.astype(int)).max(-1)
    assert diff.max() == 0, f"{int((diff > 0).sum())} px differ"
    assert np.array_equal(got_st, ref_st), f"{int((got_st != ref_st).sum())} stencil px differ"


def test_bitmap_takes_the_back_face_hand_checked(mesa_ok):
    """front ALWAYS / back NEVER: not drawn; front NEVER / back ALWAYS: drawn (either
    glFrontFace); glDrawPixels the other way round."""
    for cw in (False, True):
        for front, back in (("GL_ALWAYS", "GL_NEVER"), ("GL_NEVER", "GL_ALWAYS")):
            for kind in ("bitmap", "drawpixels"):
                calls = [("glClear", "GL_COLOR_BUFFER_BIT"), ("glEnable", "GL_STENCIL_TEST"),
                         *([("glFrontFace", "GL_CW")] if cw else []),
                         ("glStencilFuncSeparate", "GL_FRONT", front, 0, 255),
                         ("glStencilFuncSeparate", "GL_BACK", back, 0, 255),
                         ("glColor3f", 1.0, 1.0, 1.0), ("glPixelStorei", "GL_UNPACK_ALIGNMENT", 1),
                         ("glWindowPos2i", 2, 2)]
                calls.append(("glBitmap", 8, 4, 0.0, 0.0, 0.0, 0.0, b"\xff" * 4)
                             if kind == "bitmap" else
                             ("glDrawPixels", 4, 4, "GL_RGB", "GL_UNSIGNED_BYTE", b"\xff" * 48))
                ref_img, img, _, _ = _both(calls + [("glFlush",)])
                drawn = (back if kind == "bitmap" else front) == "GL_ALWAYS"
                assert np.array_equal(img, ref_img)
                assert (img[3, 3, :3] == 255).all() == drawn, (cw, front, back, kind)
