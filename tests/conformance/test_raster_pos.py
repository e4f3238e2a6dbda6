"""The current raster position against Mesa (GL 2.1 §2.13): glRasterPos* / glWindowPos*
call by call — the error each call raises and every raster query after it (position,
distance, colours, texture coordinates, valid bit) as glGetFloatv / glGetIntegerv /
glGetBooleanv return them."""

import numpy as np
import pytest

from phong.conformance.runner import phong_modules
from phong.reference import mesa

QUERIES = ["GL_CURRENT_RASTER_POSITION", "GL_CURRENT_RASTER_DISTANCE",
           "GL_CURRENT_RASTER_COLOR",
           "GL_CURRENT_RASTER_TEXTURE_COORDS", "GL_CURRENT_RASTER_POSITION_VALID"]

_PERSP = [("glMatrixMode", "GL_PROJECTION"), ("glLoadIdentity",),
          ("glFrustum", -1.0, 1.0, -0.75, 0.75, 1.5, 20.0), ("glMatrixMode", "GL_MODELVIEW"),
          ("glLoadIdentity",), ("glTranslatef", 0.3, -0.2, -5.0), ("glRotatef", 30.0, 1.0, 2.0, 0.5)]
_LIT = [("glEnable", "GL_LIGHTING"), ("glEnable", "GL_LIGHT0"),
        ("glLightfv", "GL_LIGHT0", "GL_POSITION", (1.0, 2.0, 3.0, 0.0)),
        ("glMaterialfv", "GL_FRONT", "GL_DIFFUSE", (0.8, 0.3, 0.2, 0.7)),
        ("glMaterialfv", "GL_FRONT", "GL_SPECULAR", (0.5, 0.5, 0.5, 1.0)),
        ("glMaterialf", "GL_FRONT", "GL_SHININESS", 20.0), ("glNormal3f", 0.2, 0.3, 0.9)]

CASES = {
    "defaults": [],
    "ortho2": [("glMatrixMode", "GL_PROJECTION"), ("glLoadIdentity",),
               ("gluOrtho2D", 0.0, 64.0, 0.0, 48.0), ("glColor3f", 0.2, 0.4, 0.6),
               ("glRasterPos2i", 10, 20), ("glRasterPos2f", 3.3, 7.7)],
    "persp": _PERSP + [("glColor4f", 0.1, 0.9, 0.5, 0.25), ("glRasterPos3f", 0.1, 0.2, 0.3)],
    "persp4": _PERSP + [("glRasterPos4d", 0.1, 0.2, 0.3, 2.0)],
    "vectors": _PERSP + [("glRasterPos3fv", (0.5, -0.25, 0.125)), ("glRasterPos2sv", (0, 0)),
                         ("glRasterPos4iv", (1, 0, 0, 3))],
    "clipped": _PERSP + [("glColor3f", 0.5, 0.5, 0.5), ("glRasterPos3f", 30.0, 0.0, 0.0)],
    "clipped_then_valid": _PERSP + [("glRasterPos3f", 30.0, 0.0, 0.0),
                                    ("glRasterPos3f", 0.0, 0.0, 0.0)],
    "behind": _PERSP + [("glRasterPos3f", 0.0, 0.0, 10.0)],
    "clip_plane": [("glClipPlane", "GL_CLIP_PLANE0", (1.0, 0.0, 0.0, 0.0)),
                   ("glEnable", "GL_CLIP_PLANE0"), ("glRasterPos2f", -0.5, 0.0)],
    "lit": _PERSP + _LIT + [("glRasterPos3f", 0.2, 0.1, 0.0)],
    "lit_separate": _PERSP + _LIT + [
        ("glLightModeli", "GL_LIGHT_MODEL_COLOR_CONTROL", "GL_SEPARATE_SPECULAR_COLOR"),
        ("glRasterPos3f", 0.2, 0.1, 0.0)],
    "colormat": _PERSP + _LIT + [("glEnable", "GL_COLOR_MATERIAL"), ("glColor3f", 0.0, 1.0, 0.2),
                                 ("glRasterPos3f", -0.2, 0.1, 0.3)],
    "texcoord": [("glTexCoord4f", 0.5, 0.25, 2.0, 1.0), ("glMatrixMode", "GL_TEXTURE"),
                 ("glScalef", 2.0, 3.0, 1.0), ("glRasterPos2f", 0.0, 0.0)],
    "viewport_range": [("glViewport", 4, 8, 40, 20), ("glDepthRange", 0.25, 0.75),
                       ("glRasterPos3f", 0.5, -0.5, 0.5)],
    "window_pos": [("glColor3f", 2.0, -1.0, 0.5), ("glWindowPos2i", 5, 7),
                   ("glWindowPos3f", 1.5, 2.25, 0.4)],
    "window_pos_range": [("glDepthRange", 0.2, 0.6), ("glWindowPos3f", -3.0, 100.0, 1.5),
                         ("glWindowPos3dv", (1.0, 2.0, -0.5))],
    "window_pos_lit": _LIT + [("glWindowPos2f", 3.0, 4.0)],
    "fog_coord": [("glEnable", "GL_FOG"), ("glFogi", "GL_FOG_COORD_SRC", "GL_FOG_COORD"),
                  ("glFogCoordf", -2.5), ("glRasterPos2f", 0.0, 0.0),
                  ("glWindowPos2f", 1.0, 1.0)],
    "attrib": [("glRasterPos2f", 0.5, 0.5), ("glPushAttrib", "GL_CURRENT_BIT"),
               ("glRasterPos2f", -0.5, 0.25), ("glPopAttrib",)],
    "in_begin": [("glBegin", "GL_TRIANGLES"), ("glRasterPos2f", 0.0, 0.0), ("glEnd",)],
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


def _run(GL, GLU, calls):
    out = []
    for name, *args in calls:
        mod = GLU if name.startswith("glu") else GL
        try:
            getattr(mod, name)(*[_resolve(GL, a) for a in args])
            out.append((name, 0))
        except Exception as e:   # GLError from either side
            out.append((name, int(getattr(e, "err", -1))))
    values = {}
    for q in QUERIES:
        pname = int(getattr(GL, q))
        for kind in ("glGetFloatv", "glGetIntegerv", "glGetBooleanv"):
            try:
                v = np.asarray(getattr(GL, kind)(pname))
                values[(q, kind)] = (str(v.dtype), v.tolist())
            except Exception as e:
                values[(q, kind)] = ("error", int(getattr(e, "err", -1)))
    return out, values


def _lit_close(key, got, ref) -> bool:
    """A lit raster colour: phong lights in float64, Mesa's vertex program in float32, so
    the values agree to a few float32 ulps (and to the 8-bit value a fragment gets), not
    bit for bit (docs/GL-SEMANTICS.md §15)."""
    if key[0] != "GL_CURRENT_RASTER_COLOR" or got is None or got[0] != ref[0]:
        return False
    g, r = np.asarray(got[1], np.float64), np.asarray(ref[1], np.float64)
    if key[1] == "glGetIntegerv":
        g, r = g / 2147483647.0, r / 2147483647.0
    if key[1] == "glGetBooleanv":
        return False
    return bool(np.all(np.abs(g - r) <= 4e-7)
                and np.array_equal(np.rint(np.float32(g) * np.float32(255)),
                                   np.rint(np.float32(r) * np.float32(255))))


def run_both(calls, size=(64, 48)):
    gl_m, glu_m, _glut = mesa.modules()
    with mesa.MesaSession(*size):
        ref = _run(gl_m, glu_m, calls)
    from phong.gl import _context

    gl_p, glu_p, _glut = phong_modules()
    _context.make_context(*size)
    try:
        got = _run(gl_p, glu_p, calls)
    finally:
        _context.set_current(None)
    return got, ref


@pytest.mark.parametrize("case", list(CASES))
def test_raster_pos_matches_mesa(mesa_ok, case):
    got, ref = run_both(CASES[case])
    assert got[0] == ref[0], "errors differ"
    bad = {k: (got[1][k], ref[1][k]) for k in ref[1]
           if got[1].get(k) != ref[1][k] and not _lit_close(k, got[1].get(k), ref[1][k])}
    assert not bad, "queries differ (phong, Mesa):\n" + "\n".join(f"{k}: {v}" for k, v in bad.items())
