"""phong.gl against Mesa under random call sequences (phong.conformance.fuzz).

A hypothesis ``RuleBasedStateMachine`` sends random GL calls (lighting state, matrix
stacks, glBegin/glEnd with illegal calls inside, queries) to phong.gl and to Mesa
llvmpipe through PyOpenGL, and checks every call's error code, exception class and
return value (type, dtype, shape, value), then the final state dump and image.
Mismatches a documented deviation explains (docs/GL-SEMANTICS.md §9) are skipped by
name. ``PHONG_FUZZ_SEQUENCES`` sets the number of sequences (default 200);
``phong conformance --fuzz N`` runs more and groups what it finds.
"""

from __future__ import annotations

import math
import os
import re

import numpy as np
import pytest
from hypothesis import HealthCheck, settings
from hypothesis.stateful import RuleBasedStateMachine, rule

from phong.conformance import fuzz
from phong.gl import _constants as C
from phong.reference import mesa

SEQUENCES = int(os.environ.get("PHONG_FUZZ_SEQUENCES", "200"))


@pytest.fixture(scope="module", autouse=True)
def mesa_reference():
    ok, why = mesa.available()
    if not ok:
        pytest.fail(f"Mesa llvmpipe reference unavailable: {why} (the comparison must run "
                    "for real; `make test` installs Mesa)", pytrace=False)


def _counted(ms: list[fuzz.Mismatch]) -> list[fuzz.Mismatch]:
    return [m for m in ms if m.deviation is None]


def _describe(ms: list[fuzz.Mismatch]) -> str:
    return "\n".join(f"{m.cls}\n    {m.call}\n    phong: {m.phong}\n    Mesa:  {m.mesa}"
                     for m in ms)


def _report(ms: list[fuzz.Mismatch], calls: list[fuzz.Call]) -> str:
    """The mismatches, the program that shows them (after shrinking: the shrunk one) and
    whether a fresh run of that program in this process shows them again."""
    _, again = fuzz.run_sequence(calls, 32, 32)
    again = {m.cls for m in _counted(again)}
    rerun = ("a fresh run of it here shows them again" if {m.cls for m in ms} <= again
             else f"a fresh run of it here does NOT show them (shows: {sorted(again)})")
    return (f"{_describe(ms)}\n--- the program ({len(calls)} calls; {rerun}):\n"
            f"{fuzz.program(calls)}")


class GLFuzz(RuleBasedStateMachine):
    """One sequence: fresh phong and Mesa contexts, then random bursts of calls."""

    def __init__(self) -> None:
        super().__init__()
        self.pair = fuzz.Pair(32, 32)
        self.calls: list[fuzz.Call] = []

    @rule(burst=fuzz.bursts())
    def send(self, burst):
        for call in burst:
            self.calls.append(call)
            bad = _counted(self.pair.step(call))
            if bad:
                self.pair.close()
                self.pair = None
                raise AssertionError(_report(bad, self.calls))

    def teardown(self) -> None:
        if self.pair is None:   # closed by a failing step
            return
        try:
            bad = _counted(self.pair.finish())
        finally:
            self.pair.close()
        if bad:
            raise AssertionError(_report(bad, self.calls))


GLFuzz.TestCase.settings = settings(
    max_examples=SEQUENCES, stateful_step_count=25, derandomize=True, database=None,
    deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                          HealthCheck.filter_too_much])
TestGLFuzz = GLFuzz.TestCase


# ---------------------------------------------------------------------------
# The findings, each as a fixed sequence through both sides.


def _run(calls) -> tuple[fuzz.Totals, list[fuzz.Mismatch]]:
    return fuzz.run_sequence([fuzz.Call(n, tuple(a)) for n, *a in calls], 32, 32)


TRIANGLE = [("glBegin", C.GL_TRIANGLES), ("glNormal3f", 0.0, 0.0, 1.0),
            ("glVertex3f", -1.0, -1.0, 0.0), ("glVertex3f", 1.0, -1.0, 0.0),
            ("glVertex3f", 0.0, 1.0, 0.0), ("glEnd",)]


@pytest.mark.parametrize("value", [math.inf, -math.inf, math.nan])
@pytest.mark.parametrize("name, pname", [
    ("glMaterialfv", C.GL_SPECULAR), ("glMaterialfv", C.GL_DIFFUSE),
    ("glLightfv", C.GL_POSITION), ("glLightfv", C.GL_SPOT_DIRECTION),
    ("glLightfv", C.GL_AMBIENT)])
def test_non_finite_values_do_not_wedge_the_context(name, pname, value):
    """GL 2.1 §2.1.1: no error, no exception, glEnd ends the primitive, later draws draw."""
    target = C.GL_FRONT if name == "glMaterialfv" else C.GL_LIGHT0
    n = 3 if pname == C.GL_SPOT_DIRECTION else 4
    v = [0.5] * n
    v[1] = value
    totals, ms = _run([("glEnable", C.GL_LIGHTING), ("glEnable", C.GL_LIGHT0),
                       ("glLightf", C.GL_LIGHT0, C.GL_SPOT_CUTOFF, 60.0),
                       (name, target, pname, v), ("glMaterialf", C.GL_FRONT, C.GL_SHININESS, 8.0),
                       *TRIANGLE, ("glDisable", C.GL_LIGHTING), ("glColor3f", 0.0, 1.0, 0.0),
                       ("glBegin", C.GL_TRIANGLES), ("glVertex2f", -1.0, 0.5),
                       ("glVertex2f", -0.5, 0.5), ("glVertex2f", -1.0, 1.0), ("glEnd",),
                       ("glIsEnabled", C.GL_LIGHTING)])
    assert totals.non_gl_exceptions == 0
    assert not ms, _describe(ms)    # the image too: drawn as Mesa draws


@pytest.mark.parametrize("pname, cutoff", [
    (C.GL_SPOT_CUTOFF, 180.0), *((p, c) for p in (C.GL_SPOT_EXPONENT, C.GL_CONSTANT_ATTENUATION,
                                                   C.GL_LINEAR_ATTENUATION,
                                                   C.GL_QUADRATIC_ATTENUATION)
                                 for c in (180.0, 60.0))])
def test_nan_in_ranged_light_parameters_is_stored_and_drawn_as_mesa_does(pname, cutoff):
    """Mesa's range checks let NaN through: stored, returned, and drawn (a NaN lit colour is
    white, a NaN cutoff leaves the cone empty, a NaN exponent makes the cone's colour NaN)."""
    totals, ms = _run([("glEnable", C.GL_LIGHTING), ("glEnable", C.GL_LIGHT0),
                       ("glLightfv", C.GL_LIGHT0, C.GL_POSITION, [0.0, 0.0, 2.0, 1.0]),
                       ("glLightfv", C.GL_LIGHT0, C.GL_DIFFUSE, [0.3, 0.3, 0.3, 1.0]),
                       ("glLightf", C.GL_LIGHT0, C.GL_SPOT_CUTOFF, cutoff),
                       ("glLightf", C.GL_LIGHT0, pname, math.nan),
                       ("glGetLightfv", C.GL_LIGHT0, pname), *TRIANGLE])
    assert totals.error_agree == totals.error_compared
    assert totals.images == totals.images_agree == 1
    assert not ms, _describe(ms)


def test_nan_shininess_is_stored_and_drawn_as_128():
    totals, ms = _run([("glEnable", C.GL_LIGHTING), ("glEnable", C.GL_LIGHT0),
                       ("glLightfv", C.GL_LIGHT0, C.GL_POSITION, [0.0, 0.0, 2.0, 1.0]),
                       ("glMaterialfv", C.GL_FRONT, C.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0]),
                       ("glMaterialf", C.GL_FRONT, C.GL_SHININESS, math.nan),
                       ("glGetMaterialfv", C.GL_FRONT, C.GL_SHININESS), *TRIANGLE])
    assert totals.images == totals.images_agree == 1
    assert not ms, _describe(ms)


@pytest.mark.parametrize("query", [
    ("glIsEnabled", C.GL_LIGHTING), ("glGetFloatv", C.GL_CURRENT_COLOR),
    ("glGetDoublev", C.GL_MODELVIEW_MATRIX), ("glGetIntegerv", C.GL_SHADE_MODEL),
    ("glGetBooleanv", C.GL_LIGHT_MODEL_TWO_SIDE), ("glGetFloatv", C.GL_AMBIENT),
    ("glGetLightfv", C.GL_LIGHT0, C.GL_POSITION), ("glGetLightiv", C.GL_LIGHT1, C.GL_SHININESS),
    ("glGetMaterialiv", C.GL_FRONT, C.GL_SHININESS),
    ("glGetMaterialfv", C.GL_BACK, C.GL_COLOR_INDEXES), ("glGetError",)])
def test_queries_between_begin_and_end_return_what_pyopengl_returns(query):
    """0 or a zeroed array of PyOpenGL's type and shape; GL_INVALID_OPERATION at glEnd."""
    totals, ms = _run([("glBegin", C.GL_TRIANGLES), query, ("glVertex2f", 0.0, 0.0), ("glEnd",)])
    assert totals.queries == 1 and totals.query_type_agree == totals.query_value_agree == 1
    assert not ms, _describe(ms)


def test_failing_query_results_outside_begin_end():
    """PyOpenGL's GLError.result: 0 for glIsEnabled, None for the array queries."""
    import phong.gl
    from phong.gl.GL import GLError, glGetLightfv, glIsEnabled

    with pytest.raises(GLError) as e:
        glIsEnabled(C.GL_AMBIENT)
    assert e.value.err == C.GL_INVALID_ENUM and e.value.result == 0
    assert type(e.value.result) is int
    with pytest.raises(GLError) as e:
        glGetLightfv(C.GL_LIGHT0 + 9, C.GL_AMBIENT)
    assert e.value.result is None
    phong.gl.ERROR_CHECKING = False
    try:
        out = glGetLightfv(C.GL_LIGHT0 + 9, C.GL_AMBIENT)
    finally:
        phong.gl.ERROR_CHECKING = True
    assert out.dtype == np.float32 and out.shape == (4,) and not out.any()
    _, ms = _run([("glIsEnabled", C.GL_AMBIENT), ("glGetLightfv", C.GL_LIGHT0 + 9, C.GL_AMBIENT),
                  ("glGetMaterialfv", C.GL_FRONT_AND_BACK, C.GL_AMBIENT)])
    assert not ms, _describe(ms)


@pytest.mark.parametrize("call", [
    ("glMaterialfv", C.GL_FRONT, C.GL_SPECULAR, [1.0, 1.0, "Infinity", 1.0]),
    ("glLightfv", C.GL_LIGHT0 + 9, C.GL_AMBIENT, ["Infinity", 0.0, 0.0, 1.0]),
    ("glMaterialf", C.GL_FRONT, C.GL_SHININESS, "Infinity"),
    ("glLightf", C.GL_LIGHT0, C.GL_SPOT_CUTOFF, "Infinity"),
    ("glLightModelf", C.GL_LIGHT_MODEL_TWO_SIDE, "1"),
    ("glColor3f", 1.0, "Infinity", 1.0), ("glNormal3fv", [0.0, "Infinity", 1.0]),
    ("glVertex3f", 1.0, 2.0, "Infinity")])
def test_strings_are_not_numbers(call):
    """PyOpenGL raises TypeError (sequence element) or ctypes.ArgumentError (scalar)."""
    totals, ms = _run([call, ("glGetMaterialfv", C.GL_FRONT, C.GL_SPECULAR)])
    assert totals.exception_compared == 1 and totals.exception_agree == 1
    assert not ms, _describe(ms)


@pytest.mark.parametrize("name, args", [
    ("glLightf", (C.GL_LIGHT0, C.GL_AMBIENT, 0.5)),
    ("glLighti", (C.GL_LIGHT2, C.GL_SPOT_DIRECTION, 1)),
    ("glMaterialf", (C.GL_FRONT, C.GL_DIFFUSE, 0.5)),
    ("glLightModelf", (C.GL_LIGHT_MODEL_AMBIENT, 0.5))])
def test_scalar_form_with_vector_pname_is_the_named_deviation(name, args):
    totals, ms = _run([(name, *args)])
    assert totals.calls_skipped == {"scalar-form-vector-pname": 1}
    assert not ms, _describe(ms)


@pytest.mark.parametrize("between, flushes", [
    (("glGetLightfv", C.Constant("0", 0), C.GL_SHININESS), False),   # found by the fuzzer
    (("glGetLightfv", C.GL_LIGHT0, C.GL_AMBIENT), False), (("glGetError",), False),
    (("glIsEnabled", C.GL_LIGHTING), False), (("glFinish",), False),
    (("glGetFloatv", C.GL_CURRENT_COLOR), True), (("glGetMaterialfv", C.GL_BACK, C.GL_DIFFUSE), True),
    (("glPushAttrib", C.GL_LIGHTING_BIT), True), (("glRasterPos2f", 0.0, 0.0), True)])
def test_color_material_enable_deviation_follows_mesas_flushes(between, flushes):
    """color-material-enable-keeps-material: a glMaterial value pending in Mesa's vbo
    survives glEnable(GL_COLOR_MATERIAL) unless a call between flushes it. Either way no
    mismatch counts against phong; the deviation is named exactly when Mesa keeps it."""
    totals, ms = _run([("glMaterialfv", C.GL_FRONT, C.GL_AMBIENT, [0.3, 0.3, 0.3, 1.0]), between,
                       ("glEnable", C.GL_COLOR_MATERIAL),
                       ("glGetMaterialfv", C.GL_FRONT, C.GL_AMBIENT)])
    assert not [m for m in ms if m.deviation is None], _describe(ms)
    assert fuzz._flushes_current(between[0], between[1:]) == flushes
    named = {m.deviation for m in ms if m.deviation is not None}
    assert named == (set() if flushes else {"color-material-enable-keeps-material"})


def test_every_skipped_deviation_is_documented():
    from pathlib import Path

    doc = (Path(__file__).resolve().parents[2] / "docs" / "GL-SEMANTICS.md").read_text()
    heading = re.search(r"^## (\d+\. )?Where phong deliberately differs from Mesa$", doc, re.M)
    assert heading, "GL-SEMANTICS.md has no deviations section"
    section = doc[heading.end():]
    for name in fuzz.DEVIATIONS:
        assert f"`{name}`" in section, name


def test_the_fuzzer_sees_a_planted_difference(monkeypatch):
    """Mutation check: a glGetError returning a Constant (the issue's type mismatch) and a
    light ambient stored off by one float32 ulp are both reported."""
    from phong.gl import GL as pgl
    from phong.gl import _state

    real = pgl.glGetError
    monkeypatch.setattr(pgl, "glGetError", lambda: C.GL_NO_ERROR if real() == 0 else 1)
    _, ms = _run([("glGetError",)])
    assert [m.cls for m in ms] == ["call type glGetError: phong ('Constant', None, None) / "
                                   "Mesa ('int', None, None)"]
    monkeypatch.undo()
    init = _state.LightState.__init__

    def off(self, index):
        init(self, index)
        self.ambient = np.nextafter(self.ambient, np.float32(2))

    monkeypatch.setattr(_state.LightState, "__init__", off)
    _, ms = _run([])
    assert any(m.cls == "state value glGetLightfv GL_LIGHT0 GL_AMBIENT" for m in ms)


@pytest.mark.parametrize("w, mult, local", [
    (2.0, None, False), (0.5, None, True), (-1.0, None, False),
    (1.0, [1, 0, 0, 0.1, 0, 1, 0, 0.05, 0, 0, 1, 0.2, 0, 0, 0, 1], False)])
def test_lighting_uses_the_undivided_eye_position_as_mesa(w, mult, local):
    """Issue 22 item 5: a positional light and vertices with w ≠ 1 (or a modelview whose
    last row is not (0, 0, 0, 1)): Mesa lights with the eye position's xyz, not xyz / w.
    Before the fix these images differed by 12–78 levels."""
    calls = [("glEnable", C.GL_LIGHTING), ("glEnable", C.GL_LIGHT0),
             ("glLightfv", C.GL_LIGHT0, C.GL_POSITION, [0.3, 0.2, 1.5, 1.0]),
             ("glLightf", C.GL_LIGHT0, C.GL_LINEAR_ATTENUATION, 0.7),
             ("glMaterialfv", C.GL_FRONT, C.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0]),
             ("glMaterialf", C.GL_FRONT, C.GL_SHININESS, 10.0)]
    if local:
        calls.append(("glLightModeli", C.GL_LIGHT_MODEL_LOCAL_VIEWER, 1))
    if mult:
        calls.append(("glMultMatrixf", [float(x) for x in mult]))
    calls += [("glBegin", C.GL_TRIANGLES), ("glNormal3f", 0.0, 0.0, 1.0),
              ("glVertex4f", -w, -w, 0.0, w), ("glVertex4f", w, -w, 0.0, w),
              ("glVertex4f", 0.0, w, 0.0, w), ("glEnd",)]
    totals, ms = fuzz.run_sequence([fuzz.Call(n, tuple(a)) for n, *a in calls], 64, 64)
    assert totals.images == totals.images_agree == 1, _describe(ms)


V3 = [("glVertex3f", -1.0, -1.0, 0.0), ("glVertex3f", 1.0, -1.0, 0.0), ("glVertex3f", 0.0, 1.0, 0.0)]
DEVIATION_CASES = {
    "two-side-back-material-in-begin": [
        ("glEnable", C.GL_LIGHTING), ("glEnable", C.GL_LIGHT0),
        ("glLightModeli", C.GL_LIGHT_MODEL_TWO_SIDE, 1), ("glBegin", C.GL_TRIANGLES),
        ("glMaterialfv", C.GL_BACK, C.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0]),
        ("glNormal3f", 0.0, 0.0, 1.0), V3[0], V3[2], V3[1], ("glEnd",)],
    "color3-after-color4-in-begin": [
        ("glColor4f", 1.0, 0.0, 0.0, 0.5), ("glBegin", C.GL_TRIANGLES), V3[0],
        ("glColor3f", 0.0, 1.0, 0.0), V3[1], V3[2], ("glEnd",)],
    "spot-cutoff-zero": [
        ("glEnable", C.GL_LIGHTING), ("glEnable", C.GL_LIGHT0),
        ("glLightfv", C.GL_LIGHT0, C.GL_POSITION, [0.0, 0.0, 2.0, 1.0]),
        ("glLightf", C.GL_LIGHT0, C.GL_SPOT_CUTOFF, 0.0), ("glBegin", C.GL_TRIANGLES),
        ("glNormal3f", 0.0, 0.0, 1.0), ("glVertex3f", 0.0, 0.0, 0.0),
        ("glVertex3f", 1.0, 0.0, 0.0), ("glVertex3f", 0.0, 1.0, 0.0), ("glEnd",)],
}


@pytest.mark.parametrize("name", sorted(DEVIATION_CASES))
def test_each_image_deviation_is_measured_and_counted_under_its_name(name):
    """Mesa really draws these differently (so the skip is needed), and the fuzzer names it."""
    totals, ms = _run(DEVIATION_CASES[name])
    assert [(m.cls, m.deviation) for m in ms] == [("image", name)]
    assert totals.images_deviation == {name: 1}


def test_the_deviation_conditions_are_narrow():
    """Near misses of the image deviations draw as Mesa draws and are not attributed."""
    for calls in ([("glBegin", C.GL_TRIANGLES), ("glColor4f", 1.0, 0.0, 0.0, 0.5), V3[0],
                   ("glColor3f", 0.0, 1.0, 0.0), V3[1], V3[2], ("glEnd",)],
                  [("glColor4f", 1.0, 0.0, 0.0, 0.5), ("glBegin", C.GL_TRIANGLES),
                   ("glColor3f", 0.0, 1.0, 0.0), *V3, ("glEnd",)],
                  DEVIATION_CASES["spot-cutoff-zero"][:3] + DEVIATION_CASES["spot-cutoff-zero"][4:]):
        totals, ms = _run(calls)
        assert not ms and not totals.images_deviation, _describe(ms)


@pytest.mark.parametrize("bad", [[math.nan, 0.0, 0.0], [math.inf, 0.0, 0.0], [0.5, 0.5, -math.inf]])
@pytest.mark.parametrize("mode", [C.GL_TRIANGLES, C.GL_QUADS])
def test_a_non_finite_vertex_drops_its_triangles_only(bad, mode):
    """llvmpipe draws none of the triangles that use the vertex, the others as usual."""
    quad = [("glVertex3f", -1.0, -1.0, 0.0), ("glVertex3f", 1.0, -1.0, 0.0),
            ("glVertex3f", 1.0, 1.0, 0.0), ("glVertex3f", -1.0, 1.0, 0.0)]
    verts = quad[:3] + [("glVertex3fv", bad)] + quad[1:3] if mode == C.GL_TRIANGLES \
        else [("glVertex3fv", bad)] + quad[1:]
    for lit in (False, True):
        totals, ms = _run([*([("glEnable", C.GL_LIGHTING), ("glEnable", C.GL_LIGHT0)] if lit else []),
                           ("glBegin", mode), *verts, ("glEnd",)])
        assert totals.images == totals.images_agree == 1, _describe(ms)
        assert not ms, _describe(ms)


@pytest.mark.parametrize("normal", [[math.nan, 0.0, 1.0], [math.inf, 0.0, 1.0], [1e30, 0.0, 1.0]])
@pytest.mark.parametrize("normalize", [False, True])
def test_non_finite_normals_light_as_mesa(normal, normalize):
    """A NaN in the eye normal lights as the zero normal (LIT's max(NaN, 0) = 0); under
    GL_NORMALIZE a squared length past float32's range normalizes to zero."""
    totals, ms = _run([("glEnable", C.GL_LIGHTING), ("glEnable", C.GL_LIGHT0),
                       *([("glEnable", C.GL_NORMALIZE)] if normalize else []),
                       ("glLightfv", C.GL_LIGHT0, C.GL_POSITION, [0.0, 0.0, 2.0, 1.0]),
                       ("glMaterialfv", C.GL_FRONT, C.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0]),
                       ("glMaterialf", C.GL_FRONT, C.GL_SHININESS, 8.0),
                       ("glNormal3fv", normal), *[c for c in TRIANGLE if c[0] != "glNormal3f"]])
    assert totals.images == totals.images_agree == 1, _describe(ms)
    assert not ms, _describe(ms)


@pytest.mark.parametrize("y", [-0.9, -1.064])
def test_a_clipped_quad_strip_overlaps_itself_as_in_llvmpipe(y):
    """Found by the fuzzer: a non-planar quad-strip quad whose triangles overlap. With a
    vertex outside the view volume llvmpipe's clipping pipeline draws the quad's two
    triangles in the other order, so the other one wins where they overlap."""
    totals, ms = _run([("glBegin", C.GL_QUAD_STRIP), ("glVertex3f", 0.6188, -0.513, 0.0945),
                       ("glColor3f", 0.0, 0.0, 0.0), ("glVertex3f", 0.8595, 0.0, 0.0),
                       ("glVertex3f", 0.0, 0.0, 0.0), ("glVertex3f", 0.0, y, 0.0), ("glEnd",)])
    assert totals.images == totals.images_agree == 1, _describe(ms)


def test_color_material_enable_after_material_is_the_named_deviation():
    """Found by the fuzzer: Mesa keeps a glMaterial value set just before the enable."""
    calls = [("glMaterialfv", C.GL_FRONT, C.GL_AMBIENT, [0.5, 0.25, 0.0, 1.0]),
             ("glColor3f", 0.1, 0.1, 0.1), ("glEnable", C.GL_COLOR_MATERIAL),
             ("glGetMaterialfv", C.GL_FRONT, C.GL_AMBIENT)]
    totals, ms = _run(calls)
    assert ms and all(m.deviation == "color-material-enable-keeps-material" for m in ms)
    assert ms[0].index == 3 and "0.1" in ms[0].phong and "0.5" in ms[0].mesa
    # a query between (a flush of Mesa's vbo) and the two agree
    totals, ms = _run(calls[:1] + [("glGetFloatv", C.GL_CURRENT_COLOR)] + calls[1:])
    assert not ms, _describe(ms)


_V3 = [(0.66, -0.69, 0.72), (0.9, -0.35, -0.40), (0.0, 0.5, 0.0)]


@pytest.mark.parametrize("nan_at", [(), (0,), (1, 2), (0, 1, 2)])
def test_an_unlit_nan_colour_per_vertex_is_1_and_a_nan_current_colour_0(nan_at):
    """Found by the fuzzer: a NaN channel given per vertex (glColor inside glBegin/glEnd)
    is clamped to 1 at its vertex; a NaN current colour from before glBegin reads as 0."""
    inside = [("glBegin", C.GL_TRIANGLES)]
    for i, v in enumerate(_V3):
        inside += [("glColor3f", 0.2, 0.4, math.nan if i in nan_at else 0.6), ("glVertex3f", *v)]
    before = [("glColor3f", 0.2, math.nan, 0.6), ("glBegin", C.GL_TRIANGLES),
              *[("glVertex3f", *v) for v in _V3]]
    for calls in (inside + [("glEnd",)], before + [("glEnd",)]):
        totals, ms = _run(calls)
        assert totals.images == totals.images_agree == 1, _describe(ms)


def test_an_unlit_nan_in_a_colour_array_is_1_at_its_vertex():
    v = np.array(_V3, np.float32)
    c = np.array([[0.2, 0.4, math.nan], [0.2, 0.4, 0.6], [0.2, math.nan, 0.6]], np.float32)
    totals, ms = _run([("glEnableClientState", C.GL_VERTEX_ARRAY),
                       ("glEnableClientState", C.GL_COLOR_ARRAY),
                       ("glVertexPointer", 3, C.GL_FLOAT, 0, v),
                       ("glColorPointer", 3, C.GL_FLOAT, 0, c),
                       ("glDrawArrays", C.GL_TRIANGLES, 0, 3)])
    assert totals.images == totals.images_agree == 1, _describe(ms)


def test_a_failing_sequence_reports_its_program(monkeypatch):
    """Mutation check of the report: a pixel planted in phong's image fails the machine,
    and the error carries the (shrunk) sequence as a runnable program and the pixel."""
    from hypothesis.stateful import run_state_machine_as_test

    from phong.gl._context import Context

    real = Context.read_rgba

    def planted(self):
        img = real(self).copy()
        img[31 - 3, 4] = (img[31 - 3, 4].astype(int) + 60) % 256
        return img

    monkeypatch.setattr(Context, "read_rgba", planted)
    with pytest.raises(AssertionError) as e:
        run_state_machine_as_test(GLFuzz, settings=settings(
            max_examples=3, stateful_step_count=2, derandomize=True, database=None,
            deadline=None, suppress_health_check=list(HealthCheck)))
    text = str(e.value)
    assert "image" in text and "--- the program" in text and "from OpenGL.GL import *" in text
    assert "a fresh run of it here shows them again" in text and "(4,3) rgba" in text
