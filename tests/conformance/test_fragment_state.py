"""The per-fragment operations' GL state against Mesa: defaults, what each call stores,
what glGet* / glIsEnabled return, and the GL errors (GL 2.1 §4.1, §3.10, Tables 6.8-6.21).

Each case is a list of calls; both sides run it in a fresh context and must agree on the
error each call raises and on every query below (values and types)."""

import numpy as np
import pytest

from phong.conformance.runner import phong_modules
from phong.reference import mesa

QUERIES = [
    "GL_ALPHA_TEST", "GL_ALPHA_TEST_FUNC", "GL_ALPHA_TEST_REF", "GL_BLEND", "GL_BLEND_SRC",
    "GL_BLEND_DST", "GL_BLEND_SRC_RGB", "GL_BLEND_DST_RGB", "GL_BLEND_SRC_ALPHA",
    "GL_BLEND_DST_ALPHA", "GL_BLEND_EQUATION_RGB", "GL_BLEND_EQUATION_ALPHA",
    "GL_BLEND_COLOR", "GL_COLOR_LOGIC_OP", "GL_LOGIC_OP_MODE", "GL_SCISSOR_TEST",
    "GL_SCISSOR_BOX", "GL_STENCIL_TEST", "GL_STENCIL_FUNC", "GL_STENCIL_REF",
    "GL_STENCIL_VALUE_MASK", "GL_STENCIL_FAIL", "GL_STENCIL_PASS_DEPTH_FAIL",
    "GL_STENCIL_PASS_DEPTH_PASS", "GL_STENCIL_WRITEMASK", "GL_STENCIL_BACK_FUNC",
    "GL_STENCIL_BACK_REF", "GL_STENCIL_BACK_VALUE_MASK", "GL_STENCIL_BACK_FAIL",
    "GL_STENCIL_BACK_PASS_DEPTH_FAIL", "GL_STENCIL_BACK_PASS_DEPTH_PASS",
    "GL_STENCIL_BACK_WRITEMASK", "GL_STENCIL_CLEAR_VALUE", "GL_STENCIL_BITS", "GL_FOG",
    "GL_FOG_MODE", "GL_FOG_DENSITY", "GL_FOG_START", "GL_FOG_END", "GL_FOG_COLOR",
    "GL_FOG_INDEX", "GL_FOG_COORD_SRC", "GL_FOG_HINT", "GL_PERSPECTIVE_CORRECTION_HINT",
    "GL_COLOR_WRITEMASK", "GL_DEPTH_WRITEMASK",
]

CASES = {
    "defaults": [],
    "blend": [("glEnable", "GL_BLEND"), ("glBlendFunc", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA"),
              ("glBlendEquation", "GL_FUNC_REVERSE_SUBTRACT"), ("glBlendColor", 0.25, 1.5, -0.5, 0.75)],
    "blend_separate": [("glBlendFuncSeparate", "GL_ONE", "GL_DST_COLOR", "GL_ZERO",
                        "GL_SRC_ALPHA_SATURATE"),
                       ("glBlendEquationSeparate", "GL_MIN", "GL_MAX")],
    "blend_errors": [("glBlendFunc", "GL_SRC_ALPHA", "GL_LESS"), ("glBlendEquation", "GL_ONE"),
                     ("glBlendFuncSeparate", "GL_ONE", "GL_ONE", "GL_ONE", 7),
                     ("glBlendEquationSeparate", "GL_FUNC_ADD", "GL_ZERO")],
    "alpha": [("glEnable", "GL_ALPHA_TEST"), ("glAlphaFunc", "GL_GEQUAL", 0.3),
              ("glAlphaFunc", "GL_ALWAYS", 1.7), ("glAlphaFunc", "GL_BLEND", 0.5)],
    "alpha_negative": [("glAlphaFunc", "GL_LESS", -2.0)],
    "logic": [("glEnable", "GL_COLOR_LOGIC_OP"), ("glLogicOp", "GL_NAND"), ("glLogicOp", "GL_ONE")],
    "scissor": [("glEnable", "GL_SCISSOR_TEST"), ("glScissor", -4, 5, 30, 100),
                ("glScissor", 1, 2, -3, 4), ("glScissor", 1, 2, 3, -4)],
    "stencil": [("glEnable", "GL_STENCIL_TEST"), ("glStencilFunc", "GL_LEQUAL", 300, 0x1F3),
                ("glStencilOp", "GL_INCR_WRAP", "GL_DECR", "GL_INVERT"), ("glStencilMask", 0x3C),
                ("glClearStencil", 0x1234)],
    "stencil_negative_ref": [("glStencilFunc", "GL_NEVER", -5, 0xFFFFFFFF)],
    "stencil_separate": [("glStencilFuncSeparate", "GL_BACK", "GL_GREATER", 7, 0x0F),
                         ("glStencilOpSeparate", "GL_FRONT", "GL_ZERO", "GL_REPLACE", "GL_KEEP"),
                         ("glStencilMaskSeparate", "GL_BACK", 0xAA),
                         ("glStencilFuncSeparate", "GL_FRONT_AND_BACK", "GL_EQUAL", 2, 0xFF)],
    "stencil_errors": [("glStencilFunc", "GL_ZERO", 0, 0), ("glStencilOp", "GL_KEEP", "GL_ONE", "GL_KEEP"),
                       ("glStencilFuncSeparate", "GL_LEFT", "GL_LESS", 0, 0),
                       ("glStencilMaskSeparate", "GL_FRONT_LEFT", 0),
                       ("glStencilOpSeparate", "GL_NONE", "GL_KEEP", "GL_KEEP", "GL_KEEP")],
    "fog": [("glEnable", "GL_FOG"), ("glFogi", "GL_FOG_MODE", "GL_LINEAR"),
            ("glFogf", "GL_FOG_START", -2.5), ("glFogf", "GL_FOG_END", 40.0),
            ("glFogf", "GL_FOG_DENSITY", 0.3), ("glFogfv", "GL_FOG_COLOR", (0.2, 1.5, -0.3, 0.5)),
            ("glFogi", "GL_FOG_COORD_SRC", "GL_FOG_COORD"), ("glFogf", "GL_FOG_INDEX", 3.0),
            ("glHint", "GL_FOG_HINT", "GL_NICEST")],
    "fog_iv": [("glFogiv", "GL_FOG_COLOR", (2**30, 2**31 - 1, 0, -2**31)),
               ("glFogiv", "GL_FOG_MODE", ("GL_EXP2",)), ("glFogi", "GL_FOG_DENSITY", 2)],
    "fog_errors": [("glFogf", "GL_FOG_DENSITY", -1.0), ("glFogi", "GL_FOG_MODE", "GL_ONE"),
                   ("glFogi", "GL_FOG_COORD_SRC", "GL_LINEAR"), ("glFogf", "GL_FOG_HINT", 1.0),
                   ("glHint", "GL_FOG_HINT", "GL_ONE"), ("glHint", "GL_FOG", "GL_NICEST")],
    "masks": [("glColorMask", 1, 0, 1, 0), ("glDepthMask", 0)],
    "attrib": [("glEnable", "GL_FOG"), ("glPushAttrib", "GL_FOG_BIT|GL_STENCIL_BUFFER_BIT"),
               ("glFogf", "GL_FOG_START", 3.0), ("glDisable", "GL_FOG"),
               ("glStencilFunc", "GL_LESS", 3, 3), ("glPopAttrib",),
               ("glPushAttrib", "GL_COLOR_BUFFER_BIT|GL_SCISSOR_BIT|GL_HINT_BIT"),
               ("glBlendFunc", "GL_ONE", "GL_ONE"), ("glEnable", "GL_ALPHA_TEST"),
               ("glScissor", 1, 1, 1, 1), ("glHint", "GL_FOG_HINT", "GL_FASTEST"),
               ("glPopAttrib",)],
    "in_begin": [("glBegin", "GL_TRIANGLES"), ("glBlendFunc", "GL_ONE", "GL_ONE"), ("glEnd",)],
}


def _resolve(GL, arg):
    if isinstance(arg, str):
        v = 0
        for part in arg.split("|"):
            v |= int(getattr(GL, part))
        return v
    if isinstance(arg, tuple):
        return tuple(_resolve(GL, a) for a in arg)
    return arg


def _run(GL, calls, stencil_bits):
    out = []
    for name, *args in calls:
        try:
            getattr(GL, name)(*[_resolve(GL, a) for a in args])
            out.append((name, 0))
        except Exception as e:   # GLError from either side
            out.append((name, int(getattr(e, "err", -1))))
    values = {}
    for q in QUERIES:
        pname = int(getattr(GL, q))
        for kind in ("glGetIntegerv", "glGetFloatv", "glGetBooleanv"):
            try:
                v = np.asarray(getattr(GL, kind)(pname))
                values[(q, kind)] = (str(v.dtype), v.tolist())
            except Exception as e:
                values[(q, kind)] = ("error", int(getattr(e, "err", -1)))
        if q in ("GL_ALPHA_TEST", "GL_BLEND", "GL_COLOR_LOGIC_OP", "GL_SCISSOR_TEST",
                 "GL_STENCIL_TEST", "GL_FOG"):
            values[(q, "glIsEnabled")] = bool(GL.glIsEnabled(pname))
    return out, values


@pytest.mark.parametrize("stencil", [True, False], ids=["stencil8", "nostencil"])
@pytest.mark.parametrize("case", list(CASES))
def test_state_matches_mesa(mesa_ok, case, stencil):
    calls = CASES[case]
    gl_m, _glu, _glut = mesa.modules()
    with mesa.MesaSession(16, 16, stencil=stencil):
        ref = _run(gl_m, calls, 8 if stencil else 0)
    from phong.gl import _context

    gl_p, _glu, _glut = phong_modules()
    _context.make_context(16, 16, stencil)
    try:
        got = _run(gl_p, calls, 8 if stencil else 0)
    finally:
        _context.set_current(None)
    assert got[0] == ref[0], "errors differ"
    bad = {k: (got[1][k], ref[1][k]) for k in ref[1] if got[1].get(k) != ref[1][k]}
    assert not bad, "queries differ (phong, Mesa):\n" + "\n".join(f"{k}: {v}" for k, v in bad.items())
