"""GLU NURBS trims against the real libGLU 9.0.2 (ctypes, GLU_NURBS_TESSELLATOR mode).

libGLU's callbacks give every triangle's (u, v) (the vertex callback's array carries
x, y, z, u, v). The trimmed region phong draws — the trim loops as libGLU tessellates
them (gluPwlCurve, gluNurbsCurve through arctess.cc), outer loops counterclockwise,
holes clockwise — has libGLU's area to float precision; with holes, libnurbs' monotone
decomposition and nurbtess' sampleMonoPoly (gl/_nurbs_mono.py, docs/GL-SEMANTICS.md
§19.8) give libGLU's primitives, call for call where the bins' order is followed.
"""

import ctypes
import math
import os
import sys
import warnings

import numpy as np
import pytest

from phong.gl import GLU, _nurbs
from phong.gl import _nurbs_trim as TR

sys.path.insert(0, os.path.dirname(__file__))
from test_nurbs import _BEGIN, _END, _VEC, K4, MODEL, PROJ, V3, VIEWPORT, _book, _floats, _lib, _NoGL, _wave  # noqa: E402

TRIM2, TRIM3 = 100210, 100211
EDGE = [(0, 0), (1, 0), (1, 1), (0, 1), (0, 0)]
CURVE = ([0, 0, 0, 0, 1, 1, 1, 1], [(0.25, 0.5), (0.25, 0.75), (0.75, 0.75), (0.75, 0.5)])
PWL = [(0.75, 0.5), (0.5, 0.25), (0.25, 0.5)]
BOOK_TRIMS = [[("pwl", EDGE)], [("nurbs", CURVE), ("pwl", PWL)]]   # Red Book trim.c


def _circle(cx, cy, r):
    w = math.sqrt(0.5)
    offs = [(1, 0, 1), (1, -1, w), (0, -1, 1), (-1, -1, w), (-1, 0, 1), (-1, 1, w),
            (0, 1, 1), (1, 1, w), (1, 0, 1)]
    return ([0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1],
            [((cx + r * dx) * ww, (cy + r * dy) * ww, ww) for dx, dy, ww in offs])


WAVE = ([0, 0, 0, 0, 0.3, 0.5, 0.8, 1, 1, 1, 1], [0, 0, 0, 0.5, 1.5, 2, 2, 2], 15, 3, _wave(),
        4, 3, V3)
WAVE_TRIMS = [[("pwl", [(0, 0), (1, 0), (1, 2), (0, 2), (0, 0)])],
              [("pwl", [(0.1, 0.3), (0.1, 1.1), (0.4, 1.1), (0.4, 0.3), (0.1, 0.3)])],
              [("nurbs3", _circle(0.7, 1.2, 0.18))]]
BOOK = (K4, K4, 12, 3, _book(), 4, 4, V3)
TOL, METHOD = GLU.GLU_SAMPLING_TOLERANCE, GLU.GLU_SAMPLING_METHOD
DOMAIN = [(METHOD, GLU.GLU_DOMAIN_DISTANCE), (GLU.GLU_U_STEP, 10), (GLU.GLU_V_STEP, 10)]


def trimmed_libglu(args, trims, props):
    lib = _lib()
    lib.gluLoadSamplingMatrices.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_float),
                                            ctypes.POINTER(ctypes.c_float),
                                            ctypes.POINTER(ctypes.c_int)]
    ev: list = []
    cbs = [_BEGIN(lambda t: ev.append(("begin", int(t)))),
           _VEC(lambda p: ev.append(("vertex",) + tuple(np.float32(p[i]) for i in range(5)))),
           _END(lambda: ev.append(("end",)))]
    n = lib.gluNewNurbsRenderer()
    lib.gluNurbsProperty(n, GLU.GLU_NURBS_MODE, GLU.GLU_NURBS_TESSELLATOR)
    lib.gluNurbsProperty(n, GLU.GLU_AUTO_LOAD_MATRIX, 0)
    for p, v in props:
        lib.gluNurbsProperty(n, p, v)
    lib.gluLoadSamplingMatrices(n, (ctypes.c_float * 16)(*MODEL), (ctypes.c_float * 16)(*PROJ),
                                (ctypes.c_int * 4)(*VIEWPORT))
    for which, cb in zip((GLU.GLU_NURBS_BEGIN, GLU.GLU_NURBS_VERTEX, GLU.GLU_NURBS_END), cbs,
                         strict=True):
        lib.gluNurbsCallback(n, which, ctypes.cast(cb, ctypes.c_void_p))
    sk, tk, ss, ts, ctl, so, to, ty = args
    keep = [_floats(sk), _floats(tk), _floats(ctl)]
    lib.gluBeginSurface(n)
    lib.gluNurbsSurface(n, len(sk), keep[0], len(tk), keep[1], ss, ts, keep[2], so, to, ty)
    for loop in trims:
        lib.gluBeginTrim(n)
        for kind, data in loop:
            if kind == "pwl":
                a = _floats([c for p in data for c in p])
                keep.append(a)
                lib.gluPwlCurve(n, len(data), a, 2, TRIM2)
            else:
                knots, pts = data
                nc = 3 if kind == "nurbs3" else 2
                k, c = _floats(knots), _floats([x for p in pts for x in p])
                keep += [k, c]
                lib.gluNurbsCurve(n, len(knots), k, nc, c, len(knots) - len(pts),
                                  TRIM3 if nc == 3 else TRIM2)
        lib.gluEndTrim(n)
    lib.gluEndSurface(n)
    lib.gluDeleteNurbsRenderer(n)
    return ev


def trimmed_phong(args, trims, props):
    ev: list = []
    r = _nurbs.Renderer()
    r.set_property(GLU.GLU_NURBS_MODE, GLU.GLU_NURBS_TESSELLATOR)
    r.set_property(GLU.GLU_AUTO_LOAD_MATRIX, 0)
    for p, v in props:
        r.set_property(p, v)
    r.load_sampling_matrices(MODEL, PROJ, VIEWPORT)
    r.tess_callbacks = {
        "begin": lambda t: ev.append(("begin", int(t))),
        "vertex": lambda p: ev.append(("vertex",) + tuple(np.float32(x) for x in p)),
        "end": lambda: ev.append(("end",))}
    gl = _NoGL()
    sk, tk, ss, ts, ctl, so, to, ty = args
    r.begin_surface(gl)
    r.surface(gl, sk, tk, ss, ts, np.asarray(ctl, np.float32), so, to, ty)
    for loop in trims:
        r.begin_trim(gl)
        for kind, data in loop:
            if kind == "pwl":
                r.pwl_curve(gl, len(data), 2, TRIM2, np.asarray(data, np.float32).reshape(-1))
            else:
                knots, pts = data
                nc = 3 if kind == "nurbs3" else 2
                r.curve(gl, knots, nc, np.asarray(pts, np.float32).reshape(-1),
                        len(knots) - len(pts), TRIM3 if nc == 3 else TRIM2)
        r.end_trim()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        r.end_surface(gl)
    return ev


def triangles(ev) -> np.ndarray:
    """The (u, v) triangles of fans, strips, quad strips and triangle lists."""
    out: list = []
    cur: list = []
    typ = None
    for e in ev:
        if e[0] == "begin":
            cur, typ = [], e[1]
        elif e[0] == "vertex":
            cur.append((float(e[4]), float(e[5])))
        elif e[0] == "end":
            if typ == 4:
                out += [cur[k:k + 3] for k in range(0, len(cur) - 2, 3)]
            elif typ == 6:
                out += [[cur[0], cur[k], cur[k + 1]] for k in range(1, len(cur) - 1)]
            elif typ == 8:
                for k in range(0, len(cur) - 3, 2):
                    out += [[cur[k], cur[k + 1], cur[k + 2]], [cur[k + 2], cur[k + 1], cur[k + 3]]]
            elif typ == 5:
                out += [[cur[k], cur[k + 1], cur[k + 2]] if k % 2 == 0 else
                        [cur[k + 1], cur[k], cur[k + 2]] for k in range(len(cur) - 2)]
    return np.array(out, np.float64).reshape(-1, 3, 2)


def signed_areas(t: np.ndarray) -> np.ndarray:
    return 0.5 * ((t[:, 1, 0] - t[:, 0, 0]) * (t[:, 2, 1] - t[:, 0, 1])
                  - (t[:, 2, 0] - t[:, 0, 0]) * (t[:, 1, 1] - t[:, 0, 1]))


CASES = {
    "trim_c_default": (BOOK, BOOK_TRIMS, []),
    "trim_c_tol25": (BOOK, BOOK_TRIMS, [(TOL, 25.0)]),
    "trim_c_tol8": (BOOK, BOOK_TRIMS, [(TOL, 8.0)]),
    "trim_c_domain": (BOOK, BOOK_TRIMS, DOMAIN),
    "wave_rect_circle_holes": (WAVE, WAVE_TRIMS, [(TOL, 20.0)]),
    "wave_domain": (WAVE, WAVE_TRIMS, DOMAIN),
    # a triangular hole as one order-2 gluNurbsCurve (arctess.cc tessellateLinear)
    "book_linear_nurbs_hole": (BOOK, [[("pwl", EDGE)],
                                      [("nurbs", ([0, 0, 1, 2, 3, 3],
                                                  [(0.3, 0.3), (0.5, 0.8), (0.7, 0.3),
                                                   (0.3, 0.3)]))]], [(TOL, 20.0)]),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_trimmed_region_is_libglus(name):
    # the same trim tessellation (nurbs trims: arctess.cc with Quilt::findRates' step)
    # gives the same region: the (u, v) areas agree to float rounding, and every
    # triangle is counterclockwise (front facing) as libGLU's
    args, trims, props = CASES[name]
    ours = signed_areas(triangles(trimmed_phong(args, trims, props)))
    theirs = signed_areas(triangles(trimmed_libglu(args, trims, props)))
    assert ours.sum() == pytest.approx(theirs.sum(), abs=2e-6)
    assert (ours > -1e-9).all()
    assert theirs.sum() < 0.95 * (2.0 if args is WAVE else 1.0)   # the holes are cut


def test_trim_tessellation_follows_arctess():
    # tessellateNonlinear: nsteps = (int)(bbox size / (geo · 1/velocity)), the first and
    # last points exact, points closer than geo_stepsize merged
    q = _nurbs.Quilt(TRIM2, 2, [_nurbs._Knotspec(CURVE[0], 2, 4)],
                     np.asarray(CURVE[1], np.float32).reshape(-1))
    (cp,) = TR.bezier_arcs(q)
    pts = TR.tessellate_arc(cp, False, np.float32(0.05))
    # velocity 3 · 0.5 = 1.5: step 0.05 · (1 / 1.5) in float, size 0.5 → (int) 14.99… = 14
    # steps, 15 points (no two consecutive steps together below 0.05)
    step = np.float32(np.float32(0.05) * np.float32(np.float32(1.0) / np.float32(1.5)))
    assert len(pts) == int(np.float32(np.float32(0.5) / step)) + 1 == 15
    assert tuple(pts[0]) == (0.25, 0.5) and tuple(pts[-1]) == (0.75, 0.5)
    coarse = TR.tessellate_arc(cp, False, np.float32(0.3))
    assert len(coarse) < 4 and tuple(coarse[-1]) == (0.75, 0.5)


def test_winding_keeps_outer_and_cuts_holes():
    loops = [np.array([(0, 0), (1, 0), (1, 1), (0, 1)], np.float32),
             np.array([(0.4, 0.4), (0.4, 0.6), (0.6, 0.6), (0.6, 0.4)], np.float32)]
    w = TR.winding(loops, np.array([0.2, 0.5, 1.5]), np.array([0.2, 0.5, 0.5]))
    assert list(w) == [1, 0, 0]


def test_gl_mode_draws_the_trimmed_surface_through_evaluators():
    # GL mode: per cell the maps, glMapGrid2d + glEvalMesh2 runs for the inside quads,
    # GL_TRIANGLES of glEvalCoord2f next to the trim
    calls: list = []

    class GL(_NoGL):
        def __getattr__(self, name):
            if name.startswith("gl"):
                return lambda *a: calls.append((name,) + a)
            raise AttributeError(name)

    r = _nurbs.Renderer()
    r.set_property(GLU.GLU_AUTO_LOAD_MATRIX, 0)
    r.load_sampling_matrices(MODEL, PROJ, VIEWPORT)
    gl = GL()
    r.begin_surface(gl)
    r.surface(gl, K4, K4, 12, 3, np.asarray(_book(), np.float32), 4, 4, V3)
    for loop in BOOK_TRIMS:
        r.begin_trim(gl)
        for kind, data in loop:
            if kind == "pwl":
                r.pwl_curve(gl, len(data), 2, TRIM2, np.asarray(data, np.float32).reshape(-1))
            else:
                r.curve(gl, data[0], 2, np.asarray(data[1], np.float32).reshape(-1), 4, TRIM2)
        r.end_trim()
    with warnings.catch_warnings():
        warnings.simplefilter("error")       # libGLU's triangles: no NoEffectWarning
        r.end_surface(gl)
    names = [c[0] for c in calls]
    assert "glMap2f" in names and "glMapGrid2d" in names and "glEvalMesh2" in names
    assert ("glBegin", 6) in calls                       # GL_TRIANGLE_FAN
    assert names.count("glBegin") == names.count("glEnd")


SQUARE_CASES = {
    "book_default": (BOOK, [[("pwl", EDGE)]], []),
    "book_tol25": (BOOK, [[("pwl", EDGE)]], [(TOL, 25.0)]),
    "book_domain": (BOOK, [[("pwl", EDGE)]], DOMAIN),
    "book_edge_points": (BOOK, [[("pwl", [(0, 0), (0.5, 0), (1, 0), (1, 0.3), (1, 1),
                                          (0, 1), (0, 0.5), (0, 0)])]], [(TOL, 20.0)]),
    "wave_cells": (WAVE, [WAVE_TRIMS[0]], [(TOL, 20.0)]),
    "wave_domain": (WAVE, [WAVE_TRIMS[0]], DOMAIN),
    "book_subdivided": (BOOK, [[("pwl", EDGE)]], [(TOL, 10.0), (GLU.GLU_U_STEP, 5),
                                                  (GLU.GLU_V_STEP, 5)]),
    "book_subdivided_deep": (BOOK, [[("pwl", EDGE)]], [(TOL, 6.0), (GLU.GLU_U_STEP, 3),
                                                       (GLU.GLU_V_STEP, 3)]),
    "wave_subdivided": (WAVE, [WAVE_TRIMS[0]], [(TOL, 10.0), (GLU.GLU_U_STEP, 8),
                                                (GLU.GLU_V_STEP, 8)]),
}


@pytest.mark.parametrize("name", sorted(SQUARE_CASES))
def test_domain_rectangle_trim_is_libglus_call_for_call(name):
    # one counterclockwise gluPwlCurve around the domain: every cell a rectangle with
    # 2-point pwl sides on the border, sliced as triangulateRect(Gen) — libGLU's output
    # value for value
    args, trims, props = SQUARE_CASES[name]
    ours = trimmed_phong(args, trims, props)
    assert ours == trimmed_libglu(args, trims, props)


@pytest.mark.parametrize("display", [GLU.GLU_OUTLINE_POLYGON, GLU.GLU_OUTLINE_PATCH],
                         ids=["outline_polygon", "outline_patch"])
@pytest.mark.parametrize("name", ["book_tol25", "wave_cells", "wave_domain"])
def test_domain_rectangle_trim_outlines_are_libglus(name, display):
    # in GLU_NURBS_TESSELLATOR mode GLU_OUTLINE_POLYGON sends GLU_FILL's primitives,
    # GLU_OUTLINE_PATCH every cell's boundary as GL_LINE_STRIPs
    args, trims, props = SQUARE_CASES[name]
    props = props + [(GLU.GLU_DISPLAY_MODE, display)]
    ours = trimmed_phong(args, trims, props)
    assert ours == trimmed_libglu(args, trims, props)
    kinds = {e[1] for e in ours if e[0] == "begin"}
    assert kinds == ({3} if display == GLU.GLU_OUTLINE_PATCH else {6, 8})


DOMAIN6 = [(METHOD, GLU.GLU_DOMAIN_DISTANCE), (GLU.GLU_U_STEP, 6), (GLU.GLU_V_STEP, 5)]


@pytest.mark.parametrize("display", [GLU.GLU_OUTLINE_POLYGON, GLU.GLU_OUTLINE_PATCH],
                         ids=["outline_polygon", "outline_patch"])
@pytest.mark.parametrize("props", [[(TOL, 25.0)], [(TOL, 10.0), (GLU.GLU_U_STEP, 5),
                                                   (GLU.GLU_V_STEP, 5)], DOMAIN6],
                         ids=["path", "subdivided", "domain"])
@pytest.mark.parametrize("args", [BOOK, WAVE], ids=["book", "wave"])
def test_untrimmed_outlines_in_tessellator_mode_are_libglus(args, props, display):
    ours = trimmed_phong(args, [], props + [(GLU.GLU_DISPLAY_MODE, display)])
    assert ours == trimmed_libglu(args, [], props + [(GLU.GLU_DISPLAY_MODE, display)])
    assert ours


_PROGRAM = """
def draw(GL, GLU):
    GL.glViewport(0, 0, 96, 96)
    GL.glMatrixMode(GL.GL_PROJECTION); GL.glLoadIdentity()
    GLU.gluPerspective(45.0, 1.0, 3.0, 8.0)
    GL.glMatrixMode(GL.GL_MODELVIEW); GL.glLoadIdentity()
    GL.glTranslatef(0.0, 0.0, -5.0); GL.glRotatef(330.0, 1.0, 0.0, 0.0)
    GL.glScalef(0.5, 0.5, 0.5)
    GL.glEnable(GL.GL_LIGHTING); GL.glEnable(GL.GL_LIGHT0); GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_AUTO_NORMAL); GL.glEnable(GL.GL_NORMALIZE)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_TRUE)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    n = GLU.gluNewNurbsRenderer()
    GLU.gluNurbsProperty(n, GLU.GLU_SAMPLING_TOLERANCE, 25.0)
    GLU.gluNurbsProperty(n, GLU.GLU_DISPLAY_MODE, MODE_VALUE)
    pts = [[[2.0 * (u - 1.5), 2.0 * (v - 1.5), 3.0 if (u in (1, 2) and v in (1, 2)) else -3.0]
            for v in range(4)] for u in range(4)]
    k = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]
    GLU.gluBeginSurface(n)
    GLU.gluNurbsSurface(n, k, k, pts, GL.GL_MAP2_VERTEX_3)
    GLU.gluBeginTrim(n)
    GLU.gluPwlCurve(n, TRIM_POINTS, GLU.GLU_MAP1_TRIM_2)
    GLU.gluEndTrim(n)
    GLU.gluEndSurface(n)
"""


@pytest.mark.parametrize("trim", ["domain", "inside"])
@pytest.mark.parametrize("display", ["GLU_FILL", "GLU_OUTLINE_POLYGON"])
def test_rectangle_trim_draws_like_mesa_and_libglu(display, trim):
    """GL mode: phong.gl.GLU on phong against PyOpenGL's GLU (libGLU) on Mesa."""
    from phong.gl import GL as G
    from phong.gl import Context
    from phong.reference import mesa

    ok, why = mesa.available()
    assert ok, why
    ns: dict = {}
    pts = EDGE if trim == "domain" else SUB[0][1]
    exec(_PROGRAM.replace("MODE_VALUE", f"GLU.{display}").replace(
        "TRIM_POINTS", repr([list(map(float, p)) for p in pts])), ns)
    ctx = Context(96, 96)
    with warnings.catch_warnings():
        warnings.simplefilter("error")       # exact: no NoEffectWarning
        ns["draw"](G, GLU)
    ours = ctx.read_rgba()[::-1]
    theirs, _ = mesa.MesaReference(96, 96).render(lambda GL, GLU_, GLUT: ns["draw"](GL, GLU_))
    assert (ours[..., :3].sum(-1) > 0).sum() > 300
    diff = np.abs(ours.astype(int) - np.asarray(theirs).astype(int)).max(-1)
    if display == "GLU_FILL":
        assert diff.max() <= 1, f"max |Δ| {diff.max()} on {(diff > 1).sum()} px"
    else:
        # the same GL calls; 6 of ~2000 line pixels differ where glPolygonMode(GL_LINE)
        # draws a fan edge shared by two triangles (the untrimmed surface: 2 px) — a
        # line-rasterization tie of the GL layer, not GLU's
        assert (diff > 1).sum() <= 8, f"max |Δ| {diff.max()} on {(diff > 1).sum()} px"


def _classic_frame(name, fast, listed=False):
    from pathlib import Path

    from phong.conformance.classic import ClassicCase

    TR.FAST = fast
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            img, _ = ClassicCase(Path(__file__).parent / "classic" / name).render_phong()
    finally:
        TR.FAST = True
    return np.asarray(img)


@pytest.mark.parametrize("name", ["trimnurbs.py", "surface.py", "nurbsoutline.py"])
def test_batched_evaluation_draws_what_eval_coord_draws(name):
    # one evaluated primitive per fan / triangle list = glBegin + glEvalCoord2f per vertex
    # + glEnd, bit for bit
    assert np.array_equal(_classic_frame(name, True), _classic_frame(name, False))


def test_trimmed_surface_in_a_display_list():
    # the batched primitive is a GL command: recorded by glNewList, evaluated by glCallList
    from phong.gl import GL as G
    from phong.gl import Context

    def draw(listed):
        ctx = Context(64, 64)
        G.glMatrixMode(G.GL_PROJECTION)
        GLU.gluPerspective(45.0, 1.0, 3.0, 8.0)
        G.glMatrixMode(G.GL_MODELVIEW)
        G.glTranslatef(0.0, 0.0, -5.0)
        G.glRotatef(330.0, 1.0, 0.0, 0.0)
        G.glScalef(0.5, 0.5, 0.5)
        G.glEnable(G.GL_LIGHTING)
        G.glEnable(G.GL_LIGHT0)
        G.glEnable(G.GL_DEPTH_TEST)
        G.glEnable(G.GL_AUTO_NORMAL)
        n = GLU.gluNewNurbsRenderer()
        if listed:
            G.glNewList(1, G.GL_COMPILE)
        GLU.gluBeginSurface(n)
        GLU.gluNurbsSurface(n, K4, K4, np.asarray(_book(), np.float32).reshape(4, 4, 3),
                            G.GL_MAP2_VERTEX_3)
        for loop in BOOK_TRIMS:
            GLU.gluBeginTrim(n)
            for kind, data in loop:
                if kind == "pwl":
                    GLU.gluPwlCurve(n, data, GLU.GLU_MAP1_TRIM_2)
                else:
                    GLU.gluNurbsCurve(n, data[0], data[1], GLU.GLU_MAP1_TRIM_2)
            GLU.gluEndTrim(n)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            GLU.gluEndSurface(n)
        if listed:
            G.glEndList()
            assert ctx.read_rgba()[..., :3].max() == 0     # GL_COMPILE draws nothing
            G.glCallList(1)
        return ctx.read_rgba()

    direct = draw(False)
    assert (direct[..., :3].sum(-1) > 0).sum() > 300
    assert np.array_equal(draw(True), direct)


SUB = [("pwl", [(0.2, 0.3), (0.8, 0.3), (0.8, 0.9), (0.2, 0.9), (0.2, 0.3)])]
SUB_WAVE = [("pwl", [(0.1, 0.2), (0.65, 0.2), (0.65, 1.7), (0.1, 1.7), (0.1, 0.2)])]
SUB_CASES = {
    "book_default": (BOOK, [SUB], []),
    "book_tol25": (BOOK, [SUB], [(TOL, 25.0)]),
    "book_domain": (BOOK, [SUB], DOMAIN),
    "book_subdivided": (BOOK, [SUB], [(TOL, 10.0), (GLU.GLU_U_STEP, 5), (GLU.GLU_V_STEP, 5)]),
    "wave_tol20": (WAVE, [SUB_WAVE], [(TOL, 20.0)]),
    "wave_domain": (WAVE, [SUB_WAVE], DOMAIN),
    "wave_subdivided": (WAVE, [SUB_WAVE], [(TOL, 10.0), (GLU.GLU_U_STEP, 8),
                                           (GLU.GLU_V_STEP, 8)]),
    "book_subdivided_deep": (BOOK, [SUB], [(TOL, 6.0), (GLU.GLU_U_STEP, 3),
                                           (GLU.GLU_V_STEP, 3)]),
    "book_outline_polygon": (BOOK, [SUB], [(TOL, 25.0),
                                           (GLU.GLU_DISPLAY_MODE, GLU.GLU_OUTLINE_POLYGON)]),
    "book_outline_patch": (BOOK, [SUB], [(TOL, 25.0),
                                         (GLU.GLU_DISPLAY_MODE, GLU.GLU_OUTLINE_PATCH)]),
}


@pytest.mark.parametrize("name", sorted(SUB_CASES))
def test_rectangle_trim_inside_the_domain_is_libglus(name):
    # one counterclockwise axis-aligned rectangle: the pieces it leaves of the cells are
    # rectangles (its sides pwl, the knot lines split arcs), sliced as triangulateRect(Gen)
    args, trims, props = SUB_CASES[name]
    ours = trimmed_phong(args, trims, props)
    theirs = trimmed_libglu(args, trims, props)
    assert ours == theirs


def test_outline_patch_with_a_hole_draws_like_mesa_and_libglu():
    # GLU_OUTLINE_PATCH draws the tessellated trim loops, one strip per monotone arc
    # (Red Book trim.c's trims)
    from phong.gl import GL as G
    from phong.gl import Context
    from phong.reference import mesa

    ok, why = mesa.available()
    assert ok, why
    hole = ("    GLU.gluBeginTrim(n)\n"
            "    GLU.gluNurbsCurve(n, k, [[0.25, 0.5], [0.25, 0.75], [0.75, 0.75], "
            "[0.75, 0.5]], GLU.GLU_MAP1_TRIM_2)\n"
            "    GLU.gluPwlCurve(n, [[0.75, 0.5], [0.5, 0.25], [0.25, 0.5]], "
            "GLU.GLU_MAP1_TRIM_2)\n"
            "    GLU.gluEndTrim(n)\n")
    src = _PROGRAM.replace("MODE_VALUE", "GLU.GLU_OUTLINE_PATCH").replace(
        "TRIM_POINTS", repr([list(map(float, p)) for p in EDGE]))
    src = src.replace("    GLU.gluEndSurface(n)", hole + "    GLU.gluEndSurface(n)")
    ns: dict = {}
    exec(src, ns)
    ctx = Context(96, 96)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ns["draw"](G, GLU)
    ours = ctx.read_rgba()[::-1]
    theirs, _ = mesa.MesaReference(96, 96).render(lambda GL, GLU_, GLUT: ns["draw"](GL, GLU_))
    theirs = np.asarray(theirs)
    assert (theirs[..., :3].sum(-1) > 0).sum() > 150
    diff = np.abs(ours.astype(int) - theirs.astype(int)).max(-1)
    assert ((ours[..., :3].sum(-1) > 0) == (theirs[..., :3].sum(-1) > 0)).all()   # coverage
    # one strip per monotone arc, as libGLU (§19.6): the same lines, the same pixels
    assert diff.max() <= 1, (diff.max(), (diff > 1).sum())


# --- holes: libnurbs' monotone pieces + nurbtess' sampleMonoPoly (gl/_nurbs_mono.py) ----


def _rect(x0, y0, x1, y1, cw=True):
    p = [(x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0)]
    return p[::-1] if cw else p


H1, H2, H3 = _rect(0.15, 0.2, 0.35, 0.45), _rect(0.6, 0.55, 0.85, 0.8), _rect(0.55, 0.1, 0.8, 0.3)
BIG, ISLAND = _rect(0.2, 0.2, 0.8, 0.8), _rect(0.4, 0.4, 0.6, 0.6, cw=False)
CIRCLE = ("nurbs3", _circle(0.5, 0.5, 0.25))
PARAM = [(METHOD, GLU.GLU_PARAMETRIC_ERROR), (GLU.GLU_PARAMETRIC_TOLERANCE, 0.5)]
OBJPARAM = [(METHOD, GLU.GLU_OBJECT_PARAMETRIC_ERROR), (GLU.GLU_PARAMETRIC_TOLERANCE, 0.1)]
CLASSIC = [(METHOD, GLU.GLU_DOMAIN_DISTANCE), (GLU.GLU_U_STEP, 14), (GLU.GLU_V_STEP, 10)]
LINEAR_HOLE = CASES["book_linear_nurbs_hole"][1]

# identical to libGLU call for call (every callback, every float)
EXACT_HOLES = {
    "trim_c_default": (BOOK, BOOK_TRIMS, []),
    "trim_c_tol25": (BOOK, BOOK_TRIMS, [(TOL, 25.0)]),
    "trim_c_tol8": (BOOK, BOOK_TRIMS, [(TOL, 8.0)]),     # one interior u cusp: diagonal
    "trim_c_domain": (BOOK, BOOK_TRIMS, DOMAIN),
    "trim_c_parametric": (BOOK, BOOK_TRIMS, PARAM),
    "trim_c_object_parametric": (BOOK, BOOK_TRIMS, OBJPARAM),
    "linear_nurbs_hole": (BOOK, LINEAR_HOLE, [(TOL, 20.0)]),
    "rect_hole_domain": (BOOK, [[("pwl", EDGE)], [("pwl", _rect(0.3, 0.3, 0.6, 0.6))]],
                         DOMAIN),
    "rect_hole_tol": (BOOK, [[("pwl", EDGE)], [("pwl", _rect(0.3, 0.3, 0.6, 0.6))]],
                      [(TOL, 20.0)]),
    "two_holes_domain": (BOOK, [[("pwl", EDGE)], [("pwl", H1)], [("pwl", H2)]], DOMAIN),
    "rational_circle_domain": (BOOK, [[("pwl", EDGE)], [CIRCLE]], DOMAIN),
    "rational_circle_tol": (BOOK, [[("pwl", EDGE)], [CIRCLE]], [(TOL, 20.0)]),
    "wave_domain": (WAVE, WAVE_TRIMS, DOMAIN),
    "wave_classic": (WAVE, WAVE_TRIMS, CLASSIC),
    "wave_parametric": (WAVE, WAVE_TRIMS, PARAM),
    "wave_tol20": (WAVE, WAVE_TRIMS, [(TOL, 20.0)]),       # one-row pieces: convex
    "wave_tol30": (WAVE, WAVE_TRIMS, [(TOL, 30.0)]),
}
# the same primitives, another order (the bins' order of several loops is not followed)
SAME_PRIMITIVES = {
    "three_holes_tol": (BOOK, [[("pwl", EDGE)], [("pwl", H1)], [("pwl", H2)], [("pwl", H3)]],
                        [(TOL, 20.0)]),
    "island_in_hole": (BOOK, [[("pwl", EDGE)], [("pwl", BIG)], [("pwl", ISLAND)]], DOMAIN),
    "inner_outer_loop": (BOOK, [[("pwl", _rect(0.1, 0.1, 0.9, 0.9, cw=False))],
                                [("pwl", H1)]], DOMAIN),
    # samplingSplit of the trimmed cell (seam triangles, per level side steps)
    "trim_c_subdivided": (BOOK, BOOK_TRIMS, [(TOL, 10.0), (GLU.GLU_U_STEP, 5),
                                             (GLU.GLU_V_STEP, 5)]),
    "trim_c_subdivided_deep": (BOOK, BOOK_TRIMS, [(TOL, 6.0), (GLU.GLU_U_STEP, 3),
                                                  (GLU.GLU_V_STEP, 3)]),
}
# still approximated, and saying so
APPROXIMATED = {
    "outline_patch_cells": (WAVE, WAVE_TRIMS, DOMAIN + [(GLU.GLU_DISPLAY_MODE,
                                                        GLU.GLU_OUTLINE_PATCH)],
                            "GLU_OUTLINE_PATCH over several cells"),
}


def _primitives(ev) -> list:
    out, cur = [], None
    for e in ev:
        if e[0] == "begin":
            cur = [e[1]]
        elif e[0] == "vertex":
            cur.append(tuple(float(x) for x in e[1:]))
        else:
            out.append(tuple(cur))
    return out


def _phong_exact(args, trims, props):
    """phong's callbacks, failing on any NoEffectWarning (what is exact does not warn)."""
    from phong.gl import _nurbs as N

    said: list = []
    orig = N._warn
    N._warn = said.append
    try:
        ev = trimmed_phong(args, trims, props)
    finally:
        N._warn = orig
    return ev, said


@pytest.mark.parametrize("name", sorted(EXACT_HOLES))
def test_holes_are_libglus_call_for_call(name):
    # decompose / monotonize, findIrregularS/T + monosplitInS/T (with the arc-split
    # triangles), slice_new: triangulateRectGen or sampleMonoPoly (corners, necks,
    # sampleCompLeft/Right/Top/Bot, monoTriangulation, evalRBArray)
    args, trims, props = EXACT_HOLES[name]
    ours, said = _phong_exact(args, trims, props)
    assert said == []
    assert _primitives(ours) == _primitives(trimmed_libglu(args, trims, props))


@pytest.mark.parametrize("name", sorted(SAME_PRIMITIVES))
def test_holes_are_libglus_primitives(name):
    args, trims, props = SAME_PRIMITIVES[name]
    ours, said = _phong_exact(args, trims, props)
    assert said == []
    a, b = _primitives(ours), _primitives(trimmed_libglu(args, trims, props))
    assert sorted(a) == sorted(b)


@pytest.mark.parametrize("name", sorted(APPROXIMATED))
def test_unported_cases_warn_by_name(name):
    args, trims, props, why = APPROXIMATED[name]
    _ours, said = _phong_exact(args, trims, props)
    assert len(said) == 1 and why in said[0]


def test_monotone_pieces_of_a_rectangular_hole():
    # findIrregularS: the hole's corners turn clockwise → cuts at s = 0.3 and 0.6 (the
    # middle breakpoint first, 0.6, then 0.3 in the low bin); the cut arcs are pwl at
    # the cell's t step (0.1 → the run 0 → 0.3 in 1 + (int)(0.3 / 0.1) = 3 steps... as
    # arctess.cc pwl_right: 4 points), the hole's left side stays with the left piece
    from phong.gl import _nurbs_mono as M

    loops = M.junction_loops([[("pwl", EDGE)], [("pwl", _rect(0.3, 0.3, 0.6, 0.6))]], 0.01)
    assert M.irregular(loops, 0) == [pytest.approx(0.3), pytest.approx(0.6)]
    out = M.monotone_pieces(loops, np.float32(0.06), np.float32(0.1))
    kinds = [k for k, _ in out]
    assert kinds == ["degenerate"] * 4 + ["piece"] * 4
    first = out[0][1]
    assert [tuple(map(float, p)) for p in first] == [(1.0, 0.0), pytest.approx((0.6, 0.0)),
                                                   (0.0, 0.0)]
    pieces = [p for k, p in out if k == "piece"]
    left = pieces[0]
    xs = sorted({round(float(q[1]), 4) for q in left if q[0] == np.float32(0.3)})
    assert xs == [0.0, 0.075, 0.15, 0.225, 0.3, 0.6, 0.7, 0.8, 0.9, 1.0]


def test_reflex_chain_fans_as_monotriangulation():
    # monoTriangulationRec of a diamond: top (0.5, 1), left chain [(0, 0.5)], right
    # chain [(1, 0.5)], bottom (0.5, 0). compV2InY puts (0, 0.5) below (1, 0.5), so the
    # decreasing chain's (1, 0.5) joins the reflex chain after the top and the left
    # vertex closes the fan (0, .5), (1, .5), (.5, 1); then the bottom against the
    # increasing chain [(1, .5), (0, .5)]: area > 0, convex, one fan (hand-traced)
    from phong.gl import _nurbs_mono as M

    fans: list = []
    M.mono_triangulation([(0.5, 1.0), (0.0, 0.5), (0.5, 0.0), (1.0, 0.5)], fans)
    assert fans == [[(0.0, 0.5), (1.0, 0.5), (0.5, 1.0)], [(0.5, 0.0), (1.0, 0.5), (0.0, 0.5)]]


from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402


@st.composite
def _holes(draw):
    """1–2 clockwise axis-aligned rectangles inside the unit square, apart."""
    n = draw(st.integers(1, 2))
    grid = [round(0.05 * k, 2) for k in range(1, 20)]
    holes = []
    for k in range(n):
        lo_s, hi_s = (0, 9) if n == 2 and k == 0 else (10, 18) if n == 2 else (0, 18)
        a = draw(st.integers(lo_s, hi_s - 1))
        b = draw(st.integers(a + 1, hi_s))
        c = draw(st.integers(0, 17))
        d = draw(st.integers(c + 1, 18))
        holes.append(_rect(grid[a], grid[c], grid[b], grid[d]))
    return holes


@settings(max_examples=25, deadline=None)
@given(holes=_holes(), method=st.sampled_from(["domain", "path"]),
       step=st.integers(3, 12), tol=st.sampled_from([15.0, 25.0, 40.0]))
def test_random_rectangular_holes_are_libglus(holes, method, step, tol):
    # what phong does not warn about is libGLU's: the same primitives (float for float)
    trims = [[("pwl", EDGE)]] + [[("pwl", h)] for h in holes]
    props = ([(METHOD, GLU.GLU_DOMAIN_DISTANCE), (GLU.GLU_U_STEP, step),
              (GLU.GLU_V_STEP, step + 1)] if method == "domain" else [(TOL, tol)])
    ours, said = _phong_exact(BOOK, trims, props)
    theirs = trimmed_libglu(BOOK, trims, props)
    if said:
        a = signed_areas(triangles(ours)).sum()
        assert a == pytest.approx(signed_areas(triangles(theirs)).sum(), abs=2e-6)
    else:
        assert sorted(_primitives(ours)) == sorted(_primitives(theirs))


@pytest.mark.parametrize("surface", ["wave", "hill"])
def test_outline_polygon_with_holes_gl_calls_are_libglus(surface):
    """GLU_OUTLINE_POLYGON with holes in GL mode (§19.5): trimnurbs.py's surfaces under
    GL_FEEDBACK give Mesa + libGLU's records (tokens, order, vertices and colours to
    10⁻³; the hill's zero-area slivers with the front colours); the image is Mesa's too
    (classic trimnurbs_outline.py)."""
    import runpy
    from pathlib import Path

    from phong.reference import mesa

    ok, why = mesa.available()
    if not ok:
        pytest.fail(f"Mesa reference unavailable: {why}")
    mesa.configure_environment()
    ns = runpy.run_path(str(Path(__file__).parent / "classic" / "trimnurbs.py"),
                        run_name="trimnurbs")

    def draw(gl, glu, out):
        g = ns["draw_wave"].__globals__
        g.update({k: getattr(gl, k) for k in dir(gl) if k.startswith(("gl", "GL"))})
        g.update({k: getattr(glu, k) for k in dir(glu) if k.startswith(("glu", "GLU"))})
        ns["init"]()
        ns["reshape"](384, 256)
        glu.gluNurbsProperty(g[surface], glu.GLU_DISPLAY_MODE, glu.GLU_OUTLINE_POLYGON)
        gl.glFeedbackBuffer(400000, gl.GL_3D_COLOR)
        gl.glRenderMode(gl.GL_FEEDBACK)
        if surface == "wave":
            gl.glTranslatef(2.0, 0.0, 0.0)
            gl.glRotatef(-60.0, 1.0, 0.0, 0.0)
            gl.glRotatef(20.0, 0.0, 0.0, 1.0)
            gl.glScalef(0.55, 0.55, 0.55)
        else:
            gl.glTranslatef(-2.2, 0.0, 0.0)
            gl.glRotatef(330.0, 1.0, 0.0, 0.0)
            gl.glScalef(0.5, 0.5, 0.5)
        ns["draw_" + surface]()
        out += [(int(r[0]), np.round([np.r_[v.vertex, v.color] for v in r[1:]], 3).tolist())
                for r in gl.glRenderMode(gl.GL_RENDER)]

    theirs: list = []
    mesa.MesaReference(384, 256).render(lambda GL, GLU_, GLUT: draw(GL, GLU_, theirs))
    from phong.gl import GL as G
    from phong.gl import Context

    Context(384, 256)
    ours: list = []
    with warnings.catch_warnings():
        warnings.simplefilter("error")       # exact: no NoEffectWarning
        draw(G, GLU, ours)
    assert len(theirs) > 1000
    assert ours == theirs


ONE_CELL = {k: v for k, v in {**EXACT_HOLES, **SAME_PRIMITIVES}.items() if v[0] is BOOK}


@pytest.mark.parametrize("name", sorted(ONE_CELL))
def test_outline_patch_with_holes_is_libglus_call_for_call(name):
    # GLU_OUTLINE_PATCH of one cell (§19.6): per loop from the arc ending at its last
    # curve's start, around by prev, every monotone arc one line strip head to tail
    args, trims, props = ONE_CELL[name]
    props = props + [(GLU.GLU_DISPLAY_MODE, GLU.GLU_OUTLINE_PATCH)]
    ours, said = _phong_exact(args, trims, props)
    assert not said
    assert ours == trimmed_libglu(args, trims, props)
    assert {e[1] for e in ours if e[0] == "begin"} == {3}


# --- surfaces of order 2 (GL-SEMANTICS §19.7): slicer.cc's ulinear / vlinear branches and
# arctess.cc tessellateLinear's sides


def _grid_surface(so, to, ns, nt):
    sk = [0.0] * so + [float(x) for x in np.linspace(0, 1, ns - so + 2)[1:-1]] + [1.0] * so
    tk = [0.0] * to + [float(x) for x in np.linspace(0, 1, nt - to + 2)[1:-1]] + [1.0] * to
    ctl = []
    for u in range(ns):
        for v in range(nt):
            x, y = -3.0 + 6 * u / (ns - 1), -2.0 + 4 * v / (nt - 1)
            ctl += [x, y, 1.2 * float(np.sin(0.9 * x) * np.cos(0.7 * y))]
    return (sk, tk, 3 * nt, 3, ctl, so, to, V3)


LINEAR_SURFACES = {"2x2": (2, 2, 2, 2), "2x4": (2, 4, 3, 4), "4x2": (4, 2, 4, 3),
                   "2x2cells": (2, 2, 4, 3), "2x3": (2, 3, 5, 4), "3x2": (3, 2, 4, 5)}
LINEAR_TRIMS = {"book": BOOK_TRIMS, "rect": [[("pwl", EDGE)], [("pwl", _rect(0.3, 0.3, 0.6, 0.6))]],
                "circle": [[("pwl", EDGE)], [CIRCLE]],
                "two": [[("pwl", EDGE)], [("pwl", H1)], [("pwl", H2)]], "linear": LINEAR_HOLE}
LINEAR_PROPS = {"default": [], "tol20": [(TOL, 20.0)], "tol8": [(TOL, 8.0)], "domain": DOMAIN,
                "param": PARAM}
# the same primitives in another order: several loops in one bin (§19.3), as for cubics
LINEAR_SAME = {f"{s}/{t}/{p}" for s, t in (("4x2", "two"), ("4x2", "linear"),
                                           ("2x2cells", "two"), ("2x2cells", "linear"),
                                           ("2x3", "two")) for p in LINEAR_PROPS}
# triangles next to a knot line (not order 2's: cubic multi-cell surfaces show the same,
# §19.7): the region only
LINEAR_REGION = {"2x2cells/circle/tol20"}


@pytest.mark.parametrize("name", [f"{s}/{t}/{p}" for s in LINEAR_SURFACES
                                  for t in LINEAR_TRIMS for p in LINEAR_PROPS])
def test_order_two_trimmed_surfaces_are_libglus(name):
    s, t, p = name.split("/")
    args = _grid_surface(*LINEAR_SURFACES[s])
    ours, said = _phong_exact(args, LINEAR_TRIMS[t], LINEAR_PROPS[p])
    assert said == []
    theirs = trimmed_libglu(args, LINEAR_TRIMS[t], LINEAR_PROPS[p])
    a, b = _primitives(ours), _primitives(theirs)
    if name in LINEAR_REGION:
        assert signed_areas(triangles(ours)).sum() == pytest.approx(
            signed_areas(triangles(theirs)).sum(), abs=2e-6)
    elif name in LINEAR_SAME:
        assert sorted(a) == sorted(b)
    else:
        assert a == b


_LINEAR_PROGRAM = """
def draw(GL, GLU):
    GL.glViewport(0, 0, 96, 96)
    GL.glMatrixMode(GL.GL_PROJECTION); GL.glLoadIdentity()
    GLU.gluPerspective(45.0, 1.0, 3.0, 8.0)
    GL.glMatrixMode(GL.GL_MODELVIEW); GL.glLoadIdentity()
    GL.glTranslatef(0.0, 0.0, -5.0); GL.glRotatef(330.0, 1.0, 0.0, 0.0)
    GL.glScalef(0.55, 0.55, 0.55)
    GL.glEnable(GL.GL_LIGHTING); GL.glEnable(GL.GL_LIGHT0); GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_AUTO_NORMAL); GL.glEnable(GL.GL_NORMALIZE)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_TRUE)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    n = GLU.gluNewNurbsRenderer()
    GLU.gluNurbsProperty(n, GLU.GLU_SAMPLING_TOLERANCE, 20.0)
    GLU.gluNurbsProperty(n, GLU.GLU_DISPLAY_MODE, MODE_VALUE)
    GLU.gluBeginSurface(n)
    GLU.gluNurbsSurface(n, SK, TK, PTS, GL.GL_MAP2_VERTEX_3)
    GLU.gluBeginTrim(n)
    GLU.gluPwlCurve(n, [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]],
                    GLU.GLU_MAP1_TRIM_2)
    GLU.gluEndTrim(n)
    GLU.gluBeginTrim(n)
    GLU.gluNurbsCurve(n, [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0],
                      [[0.25, 0.5], [0.25, 0.75], [0.75, 0.75], [0.75, 0.5]], GLU.GLU_MAP1_TRIM_2)
    GLU.gluPwlCurve(n, [[0.75, 0.5], [0.5, 0.25], [0.25, 0.5]], GLU.GLU_MAP1_TRIM_2)
    GLU.gluEndTrim(n)
    GLU.gluBeginTrim(n)
    GLU.gluNurbsCurve(n, [0.0, 0.0, 1.0, 1.0], [[0.8, 0.1], [0.8, 0.2]], GLU.GLU_MAP1_TRIM_2)
    GLU.gluPwlCurve(n, [[0.8, 0.2], [0.9, 0.2], [0.9, 0.1], [0.8, 0.1]], GLU.GLU_MAP1_TRIM_2)
    GLU.gluEndTrim(n)
    GLU.gluEndSurface(n)
"""


@pytest.mark.parametrize("display", ["GLU_FILL", "GLU_OUTLINE_POLYGON"])
@pytest.mark.parametrize("surface", ["2x4", "3x2", "2x2cells"])
def test_order_two_trimmed_surface_draws_like_mesa_and_libglu(surface, display):
    """GL mode, holes on a surface of order 2: phong.gl.GLU on phong against PyOpenGL's
    GLU (libGLU 9.0.2) on Mesa, no NoEffectWarning."""
    from phong.gl import GL as G
    from phong.gl import Context
    from phong.reference import mesa

    ok, why = mesa.available()
    assert ok, why
    sk, tk, _, _, ctl, _, _, _ = _grid_surface(*LINEAR_SURFACES[surface])
    pts = np.array(ctl, np.float32).reshape(len(sk) - LINEAR_SURFACES[surface][0],
                                            len(tk) - LINEAR_SURFACES[surface][1], 3)
    ns: dict = {}
    exec(_LINEAR_PROGRAM.replace("MODE_VALUE", f"GLU.{display}").replace("SK", repr(sk))
         .replace("TK", repr(tk)).replace("PTS", repr(pts.tolist())), ns)
    ctx = Context(96, 96)
    with warnings.catch_warnings():
        warnings.simplefilter("error")       # exact: no NoEffectWarning
        ns["draw"](G, GLU)
    ours = ctx.read_rgba()[::-1]
    theirs, _ = mesa.MesaReference(96, 96).render(lambda GL, GLU_, GLUT: ns["draw"](GL, GLU_))
    assert (ours[..., :3].sum(-1) > 0).sum() > 300
    diff = np.abs(ours.astype(int) - np.asarray(theirs).astype(int)).max(-1)
    assert diff.max() <= 1, f"max |Δ| {diff.max()} on {(diff > 1).sum()} px"


@pytest.mark.parametrize("name", ["book/default", "book/tol20", "book/domain", "book/param",
                                  "circle/default", "circle/tol20", "circle/domain",
                                  "circle/param"])
def test_a_hole_touching_a_knot_line_cuts_the_next_cells_side(name):
    """trim.c's hole touches the knot lines s = 0.25 and 0.75 of an order-3 surface with 4
    cells in s at its u extremes: splitInS ends the other cell's side arc at the touching
    vertex too (two Bézier arcs, each tessellated: that cell is no rectangle). Before,
    97 primitives against libGLU's 119 (book/default); now the same primitives (call for
    call at the default tolerance; elsewhere their order differs: several loops per bin,
    §19.3)."""
    t, p = name.split("/")
    args = _grid_surface(3, 4, 6, 4)
    ours, said = _phong_exact(args, LINEAR_TRIMS[t], LINEAR_PROPS[p])
    assert said == []
    a = _primitives(ours)
    b = _primitives(trimmed_libglu(args, LINEAR_TRIMS[t], LINEAR_PROPS[p]))
    assert (a == b) if name == "book/default" else (sorted(a) == sorted(b))


def test_intersect_chain_skips_the_chains_last_edge():
    """DBG_intersectChain loops i = start … end − 2: the chain's last edge is not tested.
    findDownCorners then takes the bottom vertex as the right corner where a segment
    crosses only that edge (2×3 surface, trim.c's hole, tolerance 8: libGLU's triangles)."""
    from phong.gl import _nurbs_mono as M

    chain = [(0.0, 1.0), (0.0, 0.5), (0.5, 0.4), (1.0, 0.0)]
    assert not M._hits(chain, (0.6, 0.0), (0.9, 0.3))       # crosses the last edge only
    assert M._hits(chain, (0.1, 0.3), (0.3, 0.6))           # crosses the middle edge
    args = _grid_surface(*LINEAR_SURFACES["2x3"])
    ours, said = _phong_exact(args, BOOK_TRIMS, [(TOL, 8.0)])
    assert said == [] and _primitives(ours) == _primitives(
        trimmed_libglu(args, BOOK_TRIMS, [(TOL, 8.0)]))


def _star_hole(seed):
    rng = np.random.default_rng(seed)
    k = int(rng.integers(8, 24))
    ang = np.sort(rng.uniform(0, 2 * np.pi, k))[::-1]     # clockwise
    r = rng.uniform(0.08, 0.3, k)
    cx, cy = rng.uniform(0.35, 0.65, 2)
    pts = [(float(np.float32(cx + rr * math.cos(a))), float(np.float32(cy + rr * math.sin(a))))
           for a, rr in zip(ang, r, strict=True)]
    props = [[(TOL, float(rng.choice([8.0, 15.0, 25.0, 50.0])))], DOMAIN][int(rng.integers(0, 2))]
    return [[("pwl", EDGE)], [("pwl", pts + pts[:1])]], props


@pytest.mark.parametrize("seed", [29, 99, 334])
def test_pieces_with_several_interior_u_cusps_are_libglus(seed):
    """Random star-shaped holes whose pieces reach monoTriangulationRecGenOpt with two or
    more interior u cusps (seeds found among 400): monoPolyPart's u-monotone parts, each
    by the u sweep, give libGLU's triangles (the v sweep before: other triangles, and a
    warning); their order differs where a bin holds several pieces (§19.3)."""
    from phong.gl import _nurbs_mono as M

    trims, props = _star_hole(seed)
    cut: list = []
    orig = M.mono_poly_part
    M.mono_poly_part = lambda p: cut.append(len(orig(p))) or orig(p)
    try:
        ours, said = _phong_exact(BOOK, trims, props)
    finally:
        M.mono_poly_part = orig
    assert said == [] and max(cut) > 1
    assert sorted(_primitives(ours)) == sorted(_primitives(trimmed_libglu(BOOK, trims, props)))


def test_mono_poly_part_cuts_a_v_monotone_polygon_into_u_monotone_ones():
    # a v-monotone comb: its right side has two reflex u minima (interior cusps)
    from phong.gl import _nurbs_mono as M

    poly = [(0.5, 1.0), (0.0, 0.5), (0.5, 0.0), (1.0, 0.1), (0.6, 0.3), (1.0, 0.5),
            (0.62, 0.7), (1.0, 0.9)]
    assert len(M._cusps_x(poly)) == 2
    parts = M.mono_poly_part(poly)
    assert len(parts) == 3
    area = lambda p: 0.5 * sum(a[0] * b[1] - b[0] * a[1]   # noqa: E731
                               for a, b in zip(p, p[1:] + p[:1], strict=True))
    assert sum(area(p) for p in parts) == pytest.approx(area(poly))
    assert all(area(p) > 0 and not M._cusps_x(p) for p in parts)
