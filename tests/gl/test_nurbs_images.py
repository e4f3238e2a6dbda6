"""NURBS drawn in GL mode, as images: phong.gl.GLU into phong vs PyOpenGL's GLU (libGLU
9.0.2) into Mesa llvmpipe, the same program — outline display modes and curves, now that
lines rasterize as llvmpipe does."""

import numpy as np
import pytest

from phong.gl import GLU

PROGRAM = """
def draw(GL, GLU):
    GL.glViewport(0, 0, 96, 96)
    GL.glMatrixMode(GL.GL_PROJECTION); GL.glLoadIdentity()
    GLU.gluPerspective(45.0, 1.0, 3.0, 8.0)
    GL.glMatrixMode(GL.GL_MODELVIEW); GL.glLoadIdentity()
    GL.glTranslatef(0.0, 0.0, -5.0); GL.glRotatef(330.0, 1.0, 0.0, 0.0)
    GL.glScalef(0.5, 0.5, 0.5)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glColor3f(1.0, 0.8, 0.2)
    n = GLU.gluNewNurbsRenderer()
    for prop, value in PROPS:
        GLU.gluNurbsProperty(n, getattr(GLU, prop), value if not isinstance(value, str)
                             else getattr(GLU, value))
    if KIND == "surface":
        pts = [[[2.0 * (u - 1.5), 2.0 * (v - 1.5),
                 3.0 if (u in (1, 2) and v in (1, 2)) else -3.0] for v in range(4)]
               for u in range(4)]
        k = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]
        GLU.gluBeginSurface(n)
        GLU.gluNurbsSurface(n, k, k, pts, GL.GL_MAP2_VERTEX_3)
        GLU.gluEndSurface(n)
    elif KIND == "cells":     # interior knots: 2 × 3 Bézier cells
        pts = [[[1.5 * (u - 2.0), 2.0 * (v - 1.5) + 0.3 * u, 2.5 if (u + v) % 2 else -2.0]
                for v in range(4)] for u in range(5)]
        sk = [0.0, 0.0, 0.0, 0.0, 0.4, 1.0, 1.0, 1.0, 1.0]
        tk = [0.0, 0.0, 0.0, 0.3, 0.7, 1.0, 1.0, 1.0]
        GLU.gluBeginSurface(n)
        GLU.gluNurbsSurface(n, sk, tk, pts, GL.GL_MAP2_VERTEX_3)
        GLU.gluEndSurface(n)
    else:
        ctl = [[-3.0, -3.0, 0.0], [-2.0, 3.0, 1.0], [0.0, -2.0, -1.0], [1.0, 3.0, 0.0],
               [3.0, -1.0, 1.0], [2.0, 2.0, 0.5]]
        k = [0.0, 0.0, 0.0, 0.0, 0.3, 0.7, 1.0, 1.0, 1.0, 1.0]
        GLU.gluBeginCurve(n)
        GLU.gluNurbsCurve(n, k, ctl, GL.GL_MAP1_VERTEX_3)
        GLU.gluEndCurve(n)
"""

CASES = {
    "outline_polygon_domain": ("surface", [("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"),
                                           ("GLU_U_STEP", 8), ("GLU_V_STEP", 6),
                                           ("GLU_DISPLAY_MODE", "GLU_OUTLINE_POLYGON")]),
    "outline_patch_domain": ("surface", [("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"),
                                         ("GLU_U_STEP", 8), ("GLU_V_STEP", 6),
                                         ("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH")]),
    "outline_polygon_path": ("surface", [("GLU_DISPLAY_MODE", "GLU_OUTLINE_POLYGON")]),
    "outline_polygon_path_10": ("surface", [("GLU_DISPLAY_MODE", "GLU_OUTLINE_POLYGON"),
                                            ("GLU_SAMPLING_TOLERANCE", 10.0)]),
    "outline_polygon_subdivided": ("surface", [("GLU_DISPLAY_MODE", "GLU_OUTLINE_POLYGON"),
                                               ("GLU_SAMPLING_TOLERANCE", 6.0),
                                               ("GLU_U_STEP", 3), ("GLU_V_STEP", 3)]),
    "outline_polygon_parametric": ("surface", [("GLU_DISPLAY_MODE", "GLU_OUTLINE_POLYGON"),
                                               ("GLU_SAMPLING_METHOD", "GLU_PARAMETRIC_ERROR"),
                                               ("GLU_PARAMETRIC_TOLERANCE", 0.05)]),
    "outline_patch_path": ("surface", [("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH")]),
    "outline_patch_cells": ("cells", [("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH"),
                                      ("GLU_SAMPLING_TOLERANCE", 20.0)]),
    "outline_polygon_cells": ("cells", [("GLU_DISPLAY_MODE", "GLU_OUTLINE_POLYGON"),
                                        ("GLU_SAMPLING_TOLERANCE", 20.0)]),
    "outline_polygon_cells_domain": ("cells", [("GLU_DISPLAY_MODE", "GLU_OUTLINE_POLYGON"),
                                               ("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"),
                                               ("GLU_U_STEP", 9), ("GLU_V_STEP", 7)]),
    "outline_patch_cells_domain": ("cells", [("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH"),
                                             ("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"),
                                             ("GLU_U_STEP", 9), ("GLU_V_STEP", 7)]),
    "curve_path": ("curve", []),
    "curve_path_10": ("curve", [("GLU_SAMPLING_TOLERANCE", 10.0)]),
    "curve_domain": ("curve", [("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"),
                               ("GLU_U_STEP", 20)]),
    "curve_parametric": ("curve", [("GLU_SAMPLING_METHOD", "GLU_PARAMETRIC_ERROR"),
                                   ("GLU_PARAMETRIC_TOLERANCE", 0.1)]),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_nurbs_image_matches_mesa(name):
    import warnings

    from phong.gl import GL as G
    from phong.gl import Context
    from phong.reference import mesa

    kind, props = CASES[name]
    ns: dict = {"KIND": kind, "PROPS": props}
    exec(PROGRAM, ns)
    ok, why = mesa.available()
    assert ok, why
    ctx = Context(96, 96)
    with warnings.catch_warnings():
        warnings.simplefilter("error")           # no "approximated" NoEffectWarning
        ns["draw"](G, GLU)
    ours = ctx.read_rgba()[::-1]
    theirs, _ = mesa.MesaReference(96, 96).render(lambda GL, GLU_, GLUT: ns["draw"](GL, GLU_))
    theirs = np.asarray(theirs)
    assert (theirs[..., :3].sum(-1) > 0).sum() > 100
    diff = np.abs(ours.astype(int) - theirs.astype(int))
    assert diff.max() <= 1, f"max |Δ| {diff.max()} on {(diff > 1).any(-1).sum()} px"
