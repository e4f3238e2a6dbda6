"""The GLU tessellator against the real libGLU 9.0.2, callback for callback.

libGLU's output is deterministic: the same calls give the same begin / vertex / end /
edge-flag / combine / error sequence. tess_ref.py drives libGLU.so.1 through ctypes and
phong.gl._tess with the same calls and records both the same way; every test here
compares the two sequences exactly (combine coordinates and float32 weights
included), on hand-made cases (each also checked against a hand-computed expectation
where it is short), on the API's error paths, on hypothesis-generated polygons with
holes, coincident vertices and self-intersections, and on a 2 600-vertex polygon.
The PyOpenGL-facing layer (phong.gl.GLU) is compared with PyOpenGL's own OpenGL.GLU
on the same program in a subprocess.
"""

import json
import math
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from phong.gl import GLU

sys.path.insert(0, os.path.dirname(__file__))
from tess_ref import (  # noqa: E402
    polygon_ops,
    run_libglu,
    run_phong,
    script_libglu,
    script_phong,
)

ODD, NONZERO, POSITIVE, NEGATIVE, ABS_GEQ_TWO = 100130, 100131, 100132, 100133, 100134
WINDING, BOUNDARY, TOLERANCE = 100140, 100141, 100142
TRIANGLES, STRIP, FAN, LOOP = 4, 5, 6, 2


def same(contours, **kw):
    ours = run_phong(contours, **kw)
    theirs = run_libglu(contours, **kw)
    assert ours == theirs
    return ours


def square(x0, y0, x1, y1, ccw=True):
    pts = [(x0, y0, 0), (x1, y0, 0), (x1, y1, 0), (x0, y1, 0)]
    return pts if ccw else pts[::-1]


STAR = [(250, 50, 0), (325, 200, 0), (400, 50, 0), (250, 150, 0), (400, 150, 0)]


# --- hand-computed cases ----------------------------------------------------------------


def test_convex_single_contour_is_one_fan():
    # render.c's fast path: a convex contour of <= 100 vertices is one GL_TRIANGLE_FAN
    # from the first vertex, in the given order when it is CCW about the computed normal
    assert same([square(0, 0, 1, 1)]) == [("begin", FAN), ("vertex", 1), ("vertex", 2),
                                          ("vertex", 3), ("vertex", 4), ("end",)]


def test_triangle_is_gl_triangles_and_cw_is_reversed_about_the_given_normal():
    assert same([[(0, 0, 0), (1, 0, 0), (0, 1, 0)]]) == [
        ("begin", TRIANGLES), ("vertex", 1), ("vertex", 2), ("vertex", 3), ("end",)]
    # with the normal +z given, a CW square is emitted reversed (v0, then vn-1 ... v1)
    assert same([square(0, 0, 1, 1, ccw=False)], normal=(0, 0, 1)) == [
        ("begin", FAN), ("vertex", 1), ("vertex", 4), ("vertex", 3), ("vertex", 2), ("end",)]


def test_winding_positive_drops_a_cw_contour_about_a_given_normal():
    assert same([square(0, 0, 1, 1, ccw=False)], normal=(0, 0, 1), winding=POSITIVE) == []
    assert same([square(0, 0, 1, 1, ccw=False)], normal=(0, 0, 1), winding=NEGATIVE) != []
    assert same([square(0, 0, 1, 1)], winding=ABS_GEQ_TWO) == []


def triangles(ev) -> int:
    """Triangles drawn: fans and strips give n - 2, GL_TRIANGLES n / 3."""
    tris, run, kind = 0, [], None
    for e in ev:
        if e[0] == "begin":
            kind, run = e[1], []
        elif e[0] == "vertex":
            run.append(e[1])
        elif e[0] == "end":
            tris += len(run) // 3 if kind == TRIANGLES else len(run) - 2
    return tris


def test_square_with_a_hole_covers_the_ring_with_8_triangles():
    ev = same([square(0, 0, 4, 4), square(1, 1, 3, 3, ccw=False)])
    verts = [e[1] for e in ev if e[0] == "vertex"]
    assert set(verts) == set(range(1, 9))            # no new vertices, the hole kept
    assert triangles(ev) == 8                        # n + 2h - 2 = 8 + 2 - 2


def test_star_with_positive_winding_combines_its_five_intersections():
    ev = same([STAR], winding=POSITIVE)
    combines = [e for e in ev if e[0] == "combine"]
    assert len(combines) == 5
    # edges (250,50)-(325,200) and (400,50)-(250,150) cross at (287.5, 125) exactly;
    # every combine's float32 weights sum to 1
    for _, coords, _data, weights, _new in combines:
        assert abs(sum(weights) - 1) < 1e-6 and coords[2] == 0.0
    assert any(abs(c[1][0] - 287.5) < 1e-9 and abs(c[1][1] - 125.0) < 1e-9 for c in combines)


def test_boundary_only_gives_line_loops():
    ev = same([square(0, 0, 4, 4), square(1, 1, 3, 3, ccw=False)], boundary=1)
    assert [e for e in ev if e[0] == "begin"] == [("begin", LOOP)] * 2


def test_edge_flags_force_separate_triangles():
    ev = same([square(0, 0, 4, 4)], edge_flag=True)
    assert {e[1] for e in ev if e[0] == "begin"} == {TRIANGLES}
    assert ("edge", 1) in ev and ("edge", 0) in ev   # the diagonal is not a boundary edge


# --- more shapes, compared only -----------------------------------------------------------


def circle(n, r=1.0, cx=0.0, cy=0.0, ccw=True, z=0.0):
    s = 1 if ccw else -1
    return [(cx + r * math.cos(s * 2 * math.pi * i / n), cy + r * math.sin(s * 2 * math.pi * i / n),
             z) for i in range(n)]


CASES = {
    "concave_single": [[(0, 0, 0), (4, 0, 0), (4, 4, 0), (2, 1, 0), (0, 4, 0)]],
    "bowtie": [[(0, 0, 0), (2, 2, 0), (2, 0, 0), (0, 2, 0)]],
    "nested_three": [square(0, 0, 6, 6), square(1, 1, 5, 5), square(2, 2, 4, 4)],
    "overlapping": [square(0, 0, 4, 4), square(2, 2, 6, 6)],
    "shared_edge": [square(0, 0, 2, 2), square(2, 0, 4, 2)],
    "duplicate_points": [[(0, 0, 0), (0, 0, 0), (2, 0, 0), (2, 2, 0), (2, 2, 0), (0, 2, 0)]],
    "collinear": [[(0, 0, 0), (1, 0, 0), (2, 0, 0), (3, 0, 0)]],
    "all_same_point": [[(1, 1, 1)] * 5],
    "two_vertices": [[(0, 0, 0), (1, 1, 0)]],
    "one_and_empty": [square(0, 0, 1, 1), []],
    "circle_101": [circle(101)],        # past the 100-vertex cache: the sweep
    "circle_100": [circle(100)],
    "yz_plane": [[(0, 0, 0), (0, 1, 0), (0, 1, 1), (0, 0, 1)]],
    "tilted": [[(0, 0, 0), (1, 0, 1), (1, 1, 2), (0, 1, 1)]],
    "nonplanar": [[(0, 0, 0), (1, 0, 0.3), (1, 1, -0.2), (0, 1, 0.5), (0.5, 0.5, 2)]],
    "spiral_holes": [circle(40), circle(12, 0.3, -0.4), circle(12, 0.3, 0.4, ccw=False),
                     circle(7, 0.2, 0, 0.5)],
    "comb": [[(0, 0, 0), (10, 0, 0), (10, 5, 0)] + [(x, 1 + (x % 2) * 4, 0)
                                                    for x in range(9, 0, -1)] + [(0, 5, 0)]],
}


@pytest.mark.parametrize("name", sorted(CASES))
@pytest.mark.parametrize("kw", [{}, {"winding": NONZERO}, {"winding": POSITIVE},
                                {"winding": NEGATIVE}, {"winding": ABS_GEQ_TWO},
                                {"boundary": 1}, {"edge_flag": True},
                                {"normal": (0, 0, -1)}, {"combine": False}],
                         ids=lambda kw: ",".join(f"{k}={v}" for k, v in kw.items()) or "default")
def test_cases_match_libglu(name, kw):
    same(CASES[name], **kw)


def test_missing_combine_callback_is_an_error_and_no_output():
    ev = same([STAR], combine=False)
    assert ev == [("error", GLU.GLU_TESS_NEED_COMBINE_CALLBACK)]


def test_coincident_vertices_without_combine_keep_the_first_data():
    ev = same([[(0, 0, 0), (2, 0, 0), (2, 2, 0), (0, 2, 0)], [(2, 2, 0), (3, 2, 0), (3, 3, 0)]],
              combine=False)
    assert not any(e[0] == "error" for e in ev)


def test_coordinates_too_large_are_clamped_with_an_error():
    ev = same([[(0, 0, 0), (1e200, 0, 0), (0, 1, 0)]])
    assert ev[0] == ("error", GLU.GLU_TESS_COORD_TOO_LARGE)


def test_nan_in_the_sweep_is_a_clear_error():
    nan = float("nan")
    # a small single contour takes the fast path, as libGLU (which prints the NaN vertex)
    assert same([[(0, 0, 0), (1, 0, 0), (nan, 1, 0)]]) != []
    # the sweep: libGLU crashes (SIGSEGV); phong names the vertex
    with pytest.raises(ValueError, match="NaN"):
        run_phong([square(0, 0, 4, 4), [(1, 1, 0), (nan, 2, 0), (2, 1, 0)]])


# --- the API's state machine and properties -------------------------------------------


V = [("vertex", 0.0, 0.0, 0.0), ("vertex", 1.0, 0.0, 0.0), ("vertex", 0.0, 1.0, 0.0)]
SCRIPTS = {
    "vertex_without_begins": V + [("end_contour",), ("end_polygon",)],
    "contour_without_polygon": [("begin_contour",)] + V + [("end_contour",), ("end_polygon",)],
    "end_polygon_in_contour": [("begin_polygon",), ("begin_contour",)] + V + [("end_polygon",)],
    "begin_polygon_twice": [("begin_polygon",), ("begin_contour",)] + V
    + [("begin_polygon",), ("end_polygon",)],
    "end_contour_alone": [("end_contour",)],
    "end_polygon_alone": [("end_polygon",)],
    "delete_while_open": [("begin_polygon",), ("begin_contour",)] + V,
    "second_contour_empty": [("begin_polygon",), ("begin_contour",)] + V
    + [("end_contour",), ("begin_contour",), ("end_contour",), ("end_polygon",)],
    "properties": [("get", WINDING), ("get", BOUNDARY), ("get", TOLERANCE), ("get", 12345),
                   ("property", TOLERANCE, 0.5), ("property", TOLERANCE, -0.1),
                   ("property", TOLERANCE, 1.5), ("property", WINDING, ABS_GEQ_TWO),
                   ("property", WINDING, 100130.5), ("property", WINDING, -1.0),
                   ("property", 12345, 1.0), ("property", BOUNDARY, 2.0),
                   ("get", WINDING), ("get", BOUNDARY), ("get", TOLERANCE),
                   ("property", BOUNDARY, 0.0), ("property", WINDING, 100135.0),
                   ("get", WINDING), ("get", BOUNDARY)],
    "edge_flag_toggled": [("callback", 100104, True)] + polygon_ops([square(0, 0, 1, 1)])
    + [("callback", 100104, False)] + polygon_ops([square(0, 0, 1, 1)]),
    "two_polygons": polygon_ops([square(0, 0, 1, 1)]) + polygon_ops([STAR], winding=NONZERO),
}


@pytest.mark.parametrize("name", sorted(SCRIPTS))
def test_api_scripts_match_libglu(name):
    ops = SCRIPTS[name]
    assert script_phong(ops) == script_libglu(ops)


def test_missing_begins_report_errors_in_libglus_order():
    ev = script_phong(SCRIPTS["vertex_without_begins"])
    assert ev[:2] == [("error", GLU.GLU_TESS_MISSING_BEGIN_POLYGON),
                      ("error", GLU.GLU_TESS_MISSING_BEGIN_CONTOUR)]


def test_integer_non_rule_winding_sets_boundary_only_as_libglu():
    # tess.c falls through from GLU_TESS_WINDING_RULE into GLU_TESS_BOUNDARY_ONLY
    ev = script_phong([("property", WINDING, 100135.0), ("get", BOUNDARY), ("get", WINDING)])
    assert ev == [("value", 1.0), ("value", float(ODD))]


# --- hypothesis: random polygons ------------------------------------------------------


def _contours(coord):
    point = st.tuples(coord, coord, st.sampled_from([0.0, 0.0, 0.0, 1.0]))
    return st.lists(st.lists(point, min_size=0, max_size=14), min_size=1, max_size=4)


GRID = st.integers(0, 6).map(float)
FLOATS = st.floats(-10, 10, allow_nan=False).map(lambda x: round(x, 3))
PROPS = st.fixed_dictionaries({}, optional={
    "winding": st.sampled_from([ODD, NONZERO, POSITIVE, NEGATIVE, ABS_GEQ_TWO]),
    "boundary": st.just(1),
    "edge_flag": st.just(True),
    "normal": st.sampled_from([(0, 0, 1), (0, 0, -1), (0.2, -0.1, 1.0)]),
    "combine": st.just(False),
})


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_contours(GRID), PROPS)
def test_hypothesis_grid_polygons_match_libglu(contours, props):
    # integer grids: coincident vertices, overlapping collinear edges, crossings at vertices
    same(contours, **props)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_contours(FLOATS), PROPS)
def test_hypothesis_float_polygons_match_libglu(contours, props):
    same(contours, **props)


def _wavy_with_holes(n: int) -> list:
    """An n-vertex star-shaped outline with 17 lobes, and three holes of n / 10 vertices."""
    outer = [(math.cos(2 * math.pi * i / n) * (1 + 0.3 * math.sin(34 * math.pi * i / n)),
              math.sin(2 * math.pi * i / n) * (1 + 0.3 * math.sin(34 * math.pi * i / n)), 0.0)
             for i in range(n)]
    return [outer] + [circle(n // 10, 0.2, cx, cy, ccw=False)
                      for cx, cy in [(-0.3, 0), (0.3, 0), (0, 0.4)]]


def _python_calls(contours) -> tuple[int, list]:
    """Python function calls made while phong tessellates ``contours`` (a count, not a
    time: the same on any host), and the recorded output."""
    count = [0]

    def profile(frame, event, arg):
        if event == "call":
            count[0] += 1

    sys.setprofile(profile)
    try:
        out = run_phong(contours)
    finally:
        sys.setprofile(None)
    return count[0], out


def test_large_polygon_with_holes_matches_and_scales():
    contours = _wavy_with_holes(2000)
    ours = run_phong(contours)
    assert ours == run_libglu(contours)
    assert triangles(ours) == 2600 + 2 * 3 - 2       # n + 2h - 2: every vertex used
    # doubling the vertices: n log n work gives at most 2 · log(2600) / log(1300) ≈ 2.2 times
    # the calls, quadratic work 4 times
    calls_half, _ = _python_calls(_wavy_with_holes(1000))
    calls_full, out = _python_calls(contours)
    assert out == ours
    assert calls_full / calls_half < 2.2, (calls_half, calls_full)


# --- phong.gl.GLU: PyOpenGL's conventions --------------------------------------------------

_PROGRAM = textwrap.dedent('''
    def program(G):
        out = []
        t = G.gluNewTess()
        G.gluTessCallback(t, G.GLU_TESS_BEGIN_DATA, lambda ty, d: out.append(["begin", ty, d]))
        G.gluTessCallback(t, G.GLU_TESS_VERTEX_DATA,
                          lambda *a: out.append(["vertex"] + [repr(x) for x in a]))
        G.gluTessCallback(t, G.GLU_TESS_END_DATA, lambda d: out.append(["end", d]))
        G.gluTessCallback(t, G.GLU_TESS_ERROR_DATA, lambda c, d: out.append(["error", c, d]))

        def combine(coords, data, weight, poly):
            out.append(["combine", [float(c) for c in coords], [repr(d) for d in data],
                        [float(w) for w in weight], poly, type(coords).__name__,
                        str(coords.dtype), str(weight.dtype)])
            return ("new", round(float(coords[0]), 6), round(float(coords[1]), 6))
        G.gluTessCallback(t, G.GLU_TESS_COMBINE_DATA, combine)
        G.gluTessProperty(t, G.GLU_TESS_WINDING_RULE, G.GLU_TESS_WINDING_POSITIVE)
        out.append(["prop", G.gluGetTessProperty(t, G.GLU_TESS_WINDING_RULE)])
        star = [(250, 50, 0), (325, 200, 0), (400, 50, 0), (250, 150, 0), (400, 150, 0)]
        G.gluTessBeginPolygon(t, "poly")
        G.gluTessBeginContour(t)
        for i, p in enumerate(star):
            G.gluTessVertex(t, p, ("v", i))
        G.gluTessEndContour(t)
        G.gluTessEndPolygon(t)
        # the GLU 1.1 interface: polygon data is NULL, so VERTEX_DATA gets one argument
        G.gluBeginPolygon(t)
        for p in [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]:
            G.gluTessVertex(t, p, list(p))
        G.gluNextContour(t, G.GLU_INTERIOR)
        G.gluEndPolygon(t)
        G.gluTessBeginPolygon(t, None)
        G.gluTessVertex(t, [0.0, 0.0, 0.0], None)   # missing BeginContour: an error
        G.gluTessEndPolygon(t)
        G.gluTessCallback(t, G.GLU_TESS_BEGIN_DATA, None)
        G.gluTessCallback(t, G.GLU_TESS_BEGIN, lambda ty: out.append(["plain_begin", ty]))
        G.gluTessBeginPolygon(t, 7)
        G.gluTessBeginContour(t)
        for p in [(0, 0, 0), (1, 0, 0), (0, 1, 0)]:
            G.gluTessVertex(t, p)
        G.gluTessEndContour(t)
        G.gluTessEndPolygon(t)
        for bad in ([1.0, 2.0], 12345):
            try:
                if bad == 12345:
                    G.gluTessCallback(t, bad, lambda: None)
                else:
                    G.gluTessVertex(t, bad, None)
            except Exception as e:
                out.append(["raised", type(e).__name__])
        G.gluDeleteTess(t)
        out.append(["strings"] + [G.gluErrorString(c).decode() for c in
                                  range(100151, 100157)])
        return out
''')


def test_glu_layer_matches_pyopengl():
    script = _PROGRAM + textwrap.dedent('''
        import json
        from OpenGL import GLU
        print(json.dumps(program(GLU)))
    ''')
    env = dict(os.environ, PYOPENGL_PLATFORM="egl")
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         timeout=120, env=env)
    assert run.returncode == 0, run.stderr[-2000:]
    theirs = json.loads(run.stdout)
    ns: dict = {}
    exec(_PROGRAM, ns)
    ours = json.loads(json.dumps(ns["program"](GLU)))
    assert ours == theirs


def test_glu_tess_callbacks_draw_through_phong_gl():
    from phong.gl import GL

    GL.glViewport(0, 0, 32, 32)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluOrtho2D(0, 32, 0, 32)
    GL.glClearColor(0, 0, 0, 0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glColor3f(1, 1, 1)
    t = GLU.gluNewTess()
    GLU.gluTessCallback(t, GLU.GLU_TESS_BEGIN, GL.glBegin)
    GLU.gluTessCallback(t, GLU.GLU_TESS_VERTEX, GL.glVertex3dv)
    GLU.gluTessCallback(t, GLU.GLU_TESS_END, GL.glEnd)
    GLU.gluTessBeginPolygon(t, None)
    for contour in (square(4, 4, 28, 28), square(12, 12, 20, 20, ccw=False)):
        GLU.gluTessBeginContour(t)
        for p in contour:
            GLU.gluTessVertex(t, p, p)
        GLU.gluTessEndContour(t)
    GLU.gluTessEndPolygon(t)
    GLU.gluDeleteTess(t)
    img = np.frombuffer(GL.glReadPixels(0, 0, 32, 32, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE),
                        np.uint8).reshape(32, 32, 4)
    assert img[8, 8, 0] == 255 and img[16, 16, 0] == 0 and img[2, 2, 0] == 0
