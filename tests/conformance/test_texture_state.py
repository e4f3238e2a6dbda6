"""Texture objects and state against Mesa (GL 2.1 §3.8; phong.gl._texture): each case is
a list of calls, run on both sides in a fresh context; every call's result (value and
type) or error must agree (GLError code, or the exception class PyOpenGL raises)."""

import numpy as np
import pytest

from phong.conformance.runner import phong_modules
from phong.reference import mesa

RGB_2x2 = np.arange(12, dtype=np.uint8)
RGBA_F = np.linspace(0, 1, 3 * 5 * 4, dtype=np.float32)

_LEVEL_Q = [("glGetTexLevelParameteriv", "GL_TEXTURE_2D", lv, q) for lv in (0, 1)
            for q in ("GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_BORDER",
                      "GL_TEXTURE_INTERNAL_FORMAT", "GL_TEXTURE_RED_SIZE",
                      "GL_TEXTURE_ALPHA_SIZE", "GL_TEXTURE_LUMINANCE_SIZE",
                      "GL_TEXTURE_INTENSITY_SIZE")]
_PARAM_Q = [(f, "GL_TEXTURE_2D", q) for f in ("glGetTexParameteriv", "glGetTexParameterfv")
            for q in ("GL_TEXTURE_WRAP_S", "GL_TEXTURE_WRAP_T", "GL_TEXTURE_MIN_FILTER",
                      "GL_TEXTURE_MAG_FILTER", "GL_TEXTURE_BORDER_COLOR",
                      "GL_TEXTURE_PRIORITY", "GL_TEXTURE_MIN_LOD", "GL_TEXTURE_MAX_LOD",
                      "GL_TEXTURE_BASE_LEVEL", "GL_TEXTURE_MAX_LEVEL", "GL_GENERATE_MIPMAP")]
_ENV_Q = [(f, "GL_TEXTURE_ENV", q) for f in ("glGetTexEnviv", "glGetTexEnvfv")
          for q in ("GL_TEXTURE_ENV_MODE", "GL_TEXTURE_ENV_COLOR")]
_BIND_Q = [("glGetIntegerv", q) for q in ("GL_TEXTURE_BINDING_1D", "GL_TEXTURE_BINDING_2D",
                                          "GL_TEXTURE_BINDING_3D",
                                          "GL_TEXTURE_BINDING_CUBE_MAP",
                                          "GL_MAX_TEXTURE_SIZE")] + [
    ("glIsEnabled", "GL_TEXTURE_2D")]

_COMBINE_Q = ("GL_TEXTURE_ENV_MODE", "GL_COMBINE_RGB", "GL_COMBINE_ALPHA", "GL_SOURCE0_RGB",
              "GL_SOURCE1_RGB", "GL_SOURCE2_RGB", "GL_SOURCE0_ALPHA", "GL_SOURCE1_ALPHA",
              "GL_SOURCE2_ALPHA", "GL_OPERAND0_RGB", "GL_OPERAND1_RGB", "GL_OPERAND2_RGB",
              "GL_OPERAND0_ALPHA", "GL_OPERAND1_ALPHA", "GL_OPERAND2_ALPHA", "GL_RGB_SCALE",
              "GL_ALPHA_SCALE")

CASES = {
    "names": [("glGenTextures", 1), ("glGenTextures", 3), ("glGenTextures", 0),
              ("glGenTextures", -1), ("glIsTexture", 1), ("glBindTexture", "GL_TEXTURE_2D", 1),
              ("glIsTexture", 1), ("glIsTexture", 77), ("glBindTexture", "GL_TEXTURE_2D", 77),
              ("glIsTexture", 77), ("glBindTexture", "GL_TEXTURE_1D", 1),
              ("glBindTexture", "GL_LIGHT0", 2), ("glDeleteTextures", [77]),
              ("glGenTextures", 2), ("glDeleteTextures", 2), ("glIsTexture", 2)] + _BIND_Q,
    "defaults": _PARAM_Q + _ENV_Q + _LEVEL_Q + _BIND_Q,
    "images": [("glBindTexture", "GL_TEXTURE_2D", 3),
               ("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 2, 2, 0, "GL_RGB",
                "GL_UNSIGNED_BYTE", RGB_2x2),
               ("glTexImage2D", "GL_TEXTURE_2D", 1, 4, 3, 5, 0, "GL_RGBA", "GL_FLOAT", RGBA_F)]
              + _LEVEL_Q
              + [("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_LUMINANCE8", 2, 2, 0, "GL_RGB",
                  "GL_UNSIGNED_BYTE", RGB_2x2)] + _LEVEL_Q
              + [("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_INTENSITY", 4, 4, 1, "GL_LUMINANCE",
                  "GL_UNSIGNED_BYTE", np.zeros(36, np.uint8))] + _LEVEL_Q
              + [("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_ALPHA", 2, 2, 0, "GL_ALPHA",
                  "GL_UNSIGNED_BYTE", None)] + _LEVEL_Q,
    "image_errors": [("glTexImage2D", "GL_TEXTURE_2D", 0, 12345, 2, 2, 0, "GL_RGB",
                      "GL_UNSIGNED_BYTE", RGB_2x2),
                     ("glTexImage2D", "GL_LIGHT0", 0, "GL_RGB", 2, 2, 0, "GL_RGB",
                      "GL_UNSIGNED_BYTE", RGB_2x2),
                     ("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 2, 2, 0, "GL_LIGHT0",
                      "GL_UNSIGNED_BYTE", RGB_2x2),
                     ("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 2, 2, 0, "GL_RGB",
                      "GL_LIGHT0", RGB_2x2),
                     ("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 2, 2, 2, "GL_RGB",
                      "GL_UNSIGNED_BYTE", RGB_2x2),
                     ("glTexImage2D", "GL_TEXTURE_2D", -1, "GL_RGB", 2, 2, 0, "GL_RGB",
                      "GL_UNSIGNED_BYTE", RGB_2x2),
                     ("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", -1, 2, 0, "GL_RGB",
                      "GL_UNSIGNED_BYTE", RGB_2x2),
                     ("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 20000, 4, 0, "GL_RGB",
                      "GL_UNSIGNED_BYTE", None),
                     ("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 4, 4, 0, "GL_RGBA",
                      "GL_UNSIGNED_SHORT_5_6_5", None),
                     ("glTexSubImage2D", "GL_TEXTURE_2D", 0, 0, 0, 1, 1, "GL_RGB",
                      "GL_UNSIGNED_BYTE", RGB_2x2),
                     ("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 2, 2, 0, "GL_RGB",
                      "GL_UNSIGNED_BYTE", RGB_2x2),
                     ("glTexSubImage2D", "GL_TEXTURE_2D", 0, 1, 1, 1, 1, "GL_RGB",
                      "GL_UNSIGNED_BYTE", RGB_2x2),
                     ("glTexSubImage2D", "GL_TEXTURE_2D", 0, 1, 1, 2, 1, "GL_RGB",
                      "GL_UNSIGNED_BYTE", RGB_2x2)] + _LEVEL_Q,
    "parameters": [("glBindTexture", "GL_TEXTURE_2D", 4),
                   ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_WRAP_S", "GL_CLAMP"),
                   ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_WRAP_T",
                    "GL_MIRRORED_REPEAT"),
                   ("glTexParameterf", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", "GL_LINEAR"),
                   ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MAG_FILTER", "GL_NEAREST"),
                   ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_WRAP_S", "GL_LINEAR"),
                   ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MAG_FILTER",
                    "GL_LINEAR_MIPMAP_LINEAR"),
                   ("glTexParameteri", "GL_TEXTURE_2D", "GL_LIGHT0", 0),
                   ("glTexParameteri", "GL_LIGHT0", "GL_TEXTURE_WRAP_S", "GL_CLAMP"),
                   ("glTexParameterfv", "GL_TEXTURE_2D", "GL_TEXTURE_BORDER_COLOR",
                    (2.0, -1.0, 0.5, 1.0)),
                   ("glTexParameterf", "GL_TEXTURE_2D", "GL_TEXTURE_PRIORITY", 0.25),
                   ("glTexParameterf", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_LOD", -2.5),
                   ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MAX_LEVEL", 5),
                   ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_BASE_LEVEL", -1),
                   ("glTexParameteri", "GL_TEXTURE_2D", "GL_GENERATE_MIPMAP", 1)] + _PARAM_Q,
    "environment": [("glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_DECAL")] + _ENV_Q
                   + [("glTexEnvf", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_ADD"),
                      ("glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_LINEAR"),
                      ("glTexEnvfv", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_COLOR",
                       (2.0, -1.0, 0.5, 0.25)),
                      ("glTexEnvi", "GL_LIGHT0", "GL_TEXTURE_ENV_MODE", "GL_ADD"),
                      ("glTexEnvi", "GL_TEXTURE_ENV", "GL_LIGHT0", 0)] + _ENV_Q,
    "enable": [("glEnable", "GL_TEXTURE_2D")] + _BIND_Q,
    "attrib": [("glBindTexture", "GL_TEXTURE_2D", 5),
               ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MAG_FILTER", "GL_NEAREST"),
               ("glPushAttrib", "GL_TEXTURE_BIT"), ("glEnable", "GL_TEXTURE_2D"),
               ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MAG_FILTER", "GL_LINEAR"),
               ("glBindTexture", "GL_TEXTURE_2D", 6),
               ("glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_REPLACE"),
               ("glPopAttrib",)] + _BIND_Q + _ENV_Q + _PARAM_Q,
    "get_image": [("glBindTexture", "GL_TEXTURE_2D", 8),
                  ("glPixelStorei", "GL_UNPACK_ALIGNMENT", 1),
                  ("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_LUMINANCE_ALPHA", 3, 2, 0,
                   "GL_LUMINANCE_ALPHA", "GL_UNSIGNED_BYTE", np.arange(12, dtype=np.uint8) * 20),
                  ("glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGBA", "GL_UNSIGNED_BYTE"),
                  ("glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGB", "GL_FLOAT"),
                  ("glGetTexImage", "GL_TEXTURE_2D", 0, "GL_LUMINANCE", "GL_UNSIGNED_BYTE"),
                  ("glTexImage2D", "GL_TEXTURE_2D", 1, "GL_RGB", 1, 1, 0, "GL_RGB",
                   "GL_FLOAT", np.array([0.2, 0.5, 0.9], np.float32)),
                  ("glGetTexImage", "GL_TEXTURE_2D", 1, "GL_BGRA", "GL_UNSIGNED_BYTE"),
                  ("glGetTexImage", "GL_TEXTURE_2D", 1, "GL_RGBA", "GL_UNSIGNED_SHORT"),
                  ("glGetTexImage", "GL_TEXTURE_2D", 0, "GL_LIGHT0", "GL_UNSIGNED_BYTE")],
    "copy": [("glBindTexture", "GL_TEXTURE_2D", 7),
             ("glCopyTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 2, 3, 8, 4, 0),
             ("glCopyTexSubImage2D", "GL_TEXTURE_2D", 0, 1, 1, 0, 0, 4, 2),
             ("glCopyTexSubImage2D", "GL_TEXTURE_2D", 0, 6, 1, 0, 0, 4, 2),
             ("glCopyTexImage2D", "GL_TEXTURE_2D", 0, 12345, 0, 0, 4, 4, 0),
             ("glCopyTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 0, 0, -4, 4, 0)] + _LEVEL_Q,
    # glTexGen (§2.11.4): modes per coordinate, planes (the eye plane through M⁻¹), errors
    "texgen": [(f, c, q) for f in ("glGetTexGeniv", "glGetTexGenfv", "glGetTexGendv")
               for c in ("GL_S", "GL_T", "GL_R", "GL_Q")
               for q in ("GL_TEXTURE_GEN_MODE", "GL_OBJECT_PLANE", "GL_EYE_PLANE")]
              + [("glTexGeni", c, "GL_TEXTURE_GEN_MODE", m) for c in ("GL_S", "GL_R", "GL_Q")
                 for m in ("GL_OBJECT_LINEAR", "GL_SPHERE_MAP", "GL_NORMAL_MAP",
                           "GL_REFLECTION_MAP", "GL_EYE_LINEAR", "GL_LIGHT0")]
              + [("glTexGeni", "GL_LIGHT0", "GL_TEXTURE_GEN_MODE", "GL_EYE_LINEAR"),
                 ("glTexGeni", "GL_S", "GL_LIGHT0", "GL_EYE_LINEAR"),
                 ("glTexGenfv", "GL_T", "GL_OBJECT_PLANE", (1.5, -2, 3, 0.25)),
                 ("glTranslatef", 1, 2, 3), ("glScalef", 2, 2, 2),
                 ("glTexGenfv", "GL_T", "GL_EYE_PLANE", (1.5, -2, 3, 0.25)),
                 ("glTexGendv", "GL_Q", "GL_EYE_PLANE", (0.5, 0, 1, 2)),
                 ("glTexGenf", "GL_T", "GL_TEXTURE_GEN_MODE", "GL_SPHERE_MAP"),
                 ("glEnable", "GL_TEXTURE_GEN_S"), ("glIsEnabled", "GL_TEXTURE_GEN_S"),
                 ("glIsEnabled", "GL_TEXTURE_GEN_Q")]
              + [(f, c, q) for f in ("glGetTexGeniv", "glGetTexGenfv")
                 for c in ("GL_S", "GL_T", "GL_Q")
                 for q in ("GL_TEXTURE_GEN_MODE", "GL_OBJECT_PLANE", "GL_EYE_PLANE")],
    # level of detail parameters and GL_GENERATE_MIPMAP (§3.8.4, §3.8.8)
    "lod": [("glBindTexture", "GL_TEXTURE_2D", 4),
            ("glTexParameterf", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_LOD", -2.5),
            ("glTexParameterf", "GL_TEXTURE_2D", "GL_TEXTURE_MAX_LOD", 3.7),
            ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_BASE_LEVEL", 2),
            ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MAX_LEVEL", 5),
            ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_BASE_LEVEL", -1),
            ("glTexParameteri", "GL_TEXTURE_2D", "GL_GENERATE_MIPMAP", 1),
            ("glTexEnvf", "GL_TEXTURE_FILTER_CONTROL", "GL_TEXTURE_LOD_BIAS", 1.25),
            ("glGetTexEnvfv", "GL_TEXTURE_FILTER_CONTROL", "GL_TEXTURE_LOD_BIAS"),
            ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_BASE_LEVEL", 0),
            ("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 4, 2, 0, "GL_RGBA", "GL_FLOAT",
             RGBA_F[:32])] + _PARAM_Q + _LEVEL_Q
           + [("glGetTexLevelParameteriv", "GL_TEXTURE_2D", 2, "GL_TEXTURE_WIDTH"),
              ("glGetTexLevelParameteriv", "GL_TEXTURE_2D", 2, "GL_TEXTURE_HEIGHT"),
              ("glGetTexLevelParameteriv", "GL_TEXTURE_2D", 3, "GL_TEXTURE_WIDTH")],
    # GL_COMBINE (§3.8.13): defaults, every parameter, Mesa's errors
    "combine": [(f, "GL_TEXTURE_ENV", q) for f in ("glGetTexEnviv", "glGetTexEnvfv")
                for q in _COMBINE_Q]
               + [("glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_COMBINE"),
                  ("glTexEnvi", "GL_TEXTURE_ENV", "GL_COMBINE_RGB", "GL_DOT3_RGBA"),
                  ("glTexEnvi", "GL_TEXTURE_ENV", "GL_COMBINE_ALPHA", "GL_DOT3_RGB"),
                  ("glTexEnvi", "GL_TEXTURE_ENV", "GL_COMBINE_ALPHA", "GL_INTERPOLATE"),
                  ("glTexEnvi", "GL_TEXTURE_ENV", "GL_COMBINE_RGB", "GL_LIGHT0"),
                  ("glTexEnvi", "GL_TEXTURE_ENV", "GL_SOURCE1_RGB", "GL_CONSTANT"),
                  ("glTexEnvi", "GL_TEXTURE_ENV", "GL_SOURCE2_ALPHA", "GL_TEXTURE1"),
                  ("glTexEnvi", "GL_TEXTURE_ENV", "GL_SOURCE0_RGB", "GL_ZERO"),
                  ("glTexEnvi", "GL_TEXTURE_ENV", "GL_SOURCE0_RGB", "GL_LIGHT0"),
                  ("glTexEnvi", "GL_TEXTURE_ENV", "GL_OPERAND2_RGB", "GL_ONE_MINUS_SRC_COLOR"),
                  ("glTexEnvi", "GL_TEXTURE_ENV", "GL_OPERAND1_ALPHA", "GL_SRC_COLOR"),
                  ("glTexEnvi", "GL_TEXTURE_ENV", "GL_OPERAND1_ALPHA", "GL_ONE_MINUS_SRC_ALPHA"),
                  ("glTexEnvf", "GL_TEXTURE_ENV", "GL_RGB_SCALE", 2.0),
                  ("glTexEnvf", "GL_TEXTURE_ENV", "GL_RGB_SCALE", 3.0),
                  ("glTexEnvf", "GL_TEXTURE_ENV", "GL_ALPHA_SCALE", 4.0)]
               + [(f, "GL_TEXTURE_ENV", q) for f in ("glGetTexEnviv", "glGetTexEnvfv")
                  for q in _COMBINE_Q],
}


def _resolve(GL, arg):
    if isinstance(arg, str):
        return int(getattr(GL, arg))
    return arg


def _run(GL, calls):
    out = []
    for name, *args in calls:
        try:
            r = getattr(GL, name)(*[_resolve(GL, a) for a in args])
            if r is None:
                out.append((name, "ok"))
            else:
                a = np.asarray(r)
                out.append((name, type(r).__name__, str(a.dtype), a.tolist()))
        except Exception as e:
            err = getattr(e, "err", None)
            out.append((name, "GLError", int(err)) if isinstance(err, int) else
                       (name, type(e).__name__))
    return out


@pytest.mark.parametrize("case", list(CASES))
def test_texture_state_matches_mesa(mesa_ok, case):
    import warnings

    calls = CASES[case]
    gl_m, _glu, _glut = mesa.modules()
    with mesa.MesaSession(16, 16):
        ref = _run(gl_m, calls)
    from phong.gl import _context

    gl_p, _glu, _glut = phong_modules()
    _context.make_context(16, 16)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            got = _run(gl_p, calls)
    finally:
        _context.set_current(None)
    bad = [(c, g, r) for c, g, r in zip(calls, got, ref, strict=True) if g != r]
    assert not bad, "\n".join(f"{c[0]}{tuple(c[1:])[:4]}: phong {g}, Mesa {r}"
                              for c, g, r in bad)
