"""Differential fuzzing of phong.gl against Mesa: random GL call sequences, call by call.

Each sequence starts from fresh contexts on both sides (phong.gl's
:class:`~phong.gl.Context` and a Mesa llvmpipe context through PyOpenGL,
:class:`~phong.reference.mesa.MesaSession`, both W×H) and sends every call to
both. Compared, as a PyOpenGL program sees them:

- the GL error code each call raises (``GLError.err``; between glBegin and
  glEnd PyOpenGL does not check, so an error there is raised by glEnd);
- any other exception's class (PyOpenGL's TypeError / ctypes.ArgumentError);
- every return value: Python type, NumPy dtype and shape, and value;
- at the end a state dump (:func:`state_dump`: all 8 lights, both materials,
  the light model, colour material, shade model, the three matrices and stack
  depths, the enables, current colour and normal), then the final image with
  the conformance tolerance (:data:`phong.conformance.metrics.TARGETS`; on a
  mismatch, Mesa renders the sequence again shifted by
  :data:`phong.conformance.runner.JITTERS` and the pixels it decides by a hair
  are left out, as for the scene corpus).

Where phong deliberately differs from Mesa (docs/GL-SEMANTICS.md §9, "Where phong
deliberately differs from Mesa"), the fuzzer skips by name (:data:`DEVIATIONS`):
a call phong refuses and Mesa accepts is not sent to Mesa (phong must give the
documented error and change nothing, which is checked); a sequence whose image
a deviation changes has its image compared but a mismatch counted under the
deviation's name.

The vocabulary (:func:`bursts`) is a hypothesis strategy: the suite drives it
from a ``RuleBasedStateMachine`` (tests/gl/test_fuzz.py) and ``phong
conformance --fuzz N`` from :func:`run_fuzz`, which groups mismatches by class
and shrinks one sequence per class (:func:`shrink`).
"""

from __future__ import annotations

import math
import time
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from hypothesis import strategies as st

from phong.gl import _constants as C

__all__ = ["Call", "Burst", "DEVIATIONS", "Deviation", "bursts", "sequences", "Pair",
           "Mismatch", "Totals", "run_sequence", "run_fuzz", "shrink", "state_dump",
           "program"]

# ---------------------------------------------------------------------------
# Calls


@dataclass(frozen=True)
class Call:
    """One GL call by PyOpenGL name, with its arguments (enums as phong's named Constants)."""

    name: str
    args: tuple = ()

    def source(self) -> str:
        return f"{self.name}({', '.join(_src(a) for a in self.args)})"

    def __repr__(self) -> str:
        return self.source()


Burst = tuple[Call, ...]


def _src(a: Any) -> str:
    if isinstance(a, C.Constant):
        return a.name
    if isinstance(a, float):
        if math.isnan(a):
            return "float('nan')"
        if math.isinf(a):
            return "float('inf')" if a > 0 else "float('-inf')"
        return repr(a)
    if isinstance(a, (list, tuple)):
        inner = ", ".join(_src(x) for x in a)
        return f"[{inner}]" if isinstance(a, list) else f"({inner}{',' if len(a) == 1 else ''})"
    return repr(a)


def program(calls: Sequence[Call]) -> str:
    """A runnable PyOpenGL program of ``calls`` (the shrunk reproduction of a report)."""
    lines = ["from OpenGL.GL import *", ""]
    depth = 0
    for c in calls:
        if c.name == "glEnd":
            depth = max(depth - 1, 0)
        lines.append("    " * depth + c.source())
        if c.name == "glBegin":
            depth = 1
    return "\n".join(lines)


# ---------------------------------------------------------------------------
# The vocabulary. About four calls in five are valid; the rest are bad enums,
# values out of range, NaN / infinity, strings where numbers go, calls between
# glBegin and glEnd that are illegal there, and stack over/underflow.

INF, NAN = float("inf"), float("nan")

LIGHTS = tuple(getattr(C, f"GL_LIGHT{i}") for i in range(8))
BAD_ENUMS = (C.Constant("0", 0), C.Constant("0x1234", 0x1234), C.GL_FRONT_LEFT, C.GL_SHININESS)
CAPS = (C.GL_LIGHTING, *LIGHTS, C.GL_COLOR_MATERIAL, C.GL_NORMALIZE, C.GL_RESCALE_NORMAL,
        C.GL_CULL_FACE, C.GL_DEPTH_TEST)
LIGHT_COLORS = (C.GL_AMBIENT, C.GL_DIFFUSE, C.GL_SPECULAR)
LIGHT_SCALARS = (C.GL_SPOT_EXPONENT, C.GL_SPOT_CUTOFF, C.GL_CONSTANT_ATTENUATION,
                 C.GL_LINEAR_ATTENUATION, C.GL_QUADRATIC_ATTENUATION)
LIGHT_PNAMES = (*LIGHT_COLORS, C.GL_POSITION, C.GL_SPOT_DIRECTION, *LIGHT_SCALARS)
FACES = (C.GL_FRONT, C.GL_BACK, C.GL_FRONT_AND_BACK)
MAT_COLORS = (C.GL_AMBIENT, C.GL_DIFFUSE, C.GL_SPECULAR, C.GL_EMISSION, C.GL_AMBIENT_AND_DIFFUSE)
MAT_PNAMES = (*MAT_COLORS, C.GL_SHININESS, C.GL_COLOR_INDEXES)
LM_SCALARS = (C.GL_LIGHT_MODEL_LOCAL_VIEWER, C.GL_LIGHT_MODEL_TWO_SIDE,
              C.GL_LIGHT_MODEL_COLOR_CONTROL)
PRIMITIVES = (C.GL_TRIANGLES, C.GL_TRIANGLE_STRIP, C.GL_TRIANGLE_FAN, C.GL_QUADS,
              C.GL_QUAD_STRIP, C.GL_POLYGON)
VECTOR_COUNT = {C.GL_AMBIENT: 4, C.GL_DIFFUSE: 4, C.GL_SPECULAR: 4, C.GL_EMISSION: 4,
                C.GL_AMBIENT_AND_DIFFUSE: 4, C.GL_POSITION: 4, C.GL_SPOT_DIRECTION: 3,
                C.GL_COLOR_INDEXES: 3, C.GL_LIGHT_MODEL_AMBIENT: 4}

#: glGet* pnames of the state phong models (a few are also glIsEnabled caps).
GET_PNAMES = (
    C.GL_LIGHTING, C.GL_LIGHT0, C.GL_LIGHT5, C.GL_COLOR_MATERIAL, C.GL_NORMALIZE,
    C.GL_CURRENT_COLOR, C.GL_CURRENT_NORMAL, C.GL_LIGHT_MODEL_AMBIENT,
    C.GL_LIGHT_MODEL_LOCAL_VIEWER, C.GL_LIGHT_MODEL_TWO_SIDE, C.GL_LIGHT_MODEL_COLOR_CONTROL,
    C.GL_COLOR_MATERIAL_FACE, C.GL_COLOR_MATERIAL_PARAMETER, C.GL_SHADE_MODEL,
    C.GL_MATRIX_MODE, C.GL_MODELVIEW_MATRIX, C.GL_PROJECTION_MATRIX, C.GL_TEXTURE_MATRIX,
    C.GL_MODELVIEW_STACK_DEPTH, C.GL_PROJECTION_STACK_DEPTH, C.GL_TEXTURE_STACK_DEPTH,
    C.GL_MAX_LIGHTS, C.GL_MAX_MODELVIEW_STACK_DEPTH, C.GL_MAX_PROJECTION_STACK_DEPTH,
    C.GL_MAX_TEXTURE_STACK_DEPTH, C.GL_CULL_FACE, C.GL_DEPTH_TEST,
)
#: Query values computed by arithmetic (matrix products): compared with a float tolerance.
DERIVED = (C.GL_MODELVIEW_MATRIX, C.GL_PROJECTION_MATRIX, C.GL_TEXTURE_MATRIX,
           C.GL_POSITION, C.GL_SPOT_DIRECTION)


def _f(lo: float, hi: float) -> st.SearchStrategy:
    """float32 values in [lo, hi] (as Python floats)."""
    return st.floats(float(np.float32(lo)), float(np.float32(hi)), width=32)


def _mostly(common: st.SearchStrategy, rare: st.SearchStrategy, percent_rare: int) -> st.SearchStrategy:
    """``common``, or ``rare`` about ``percent_rare`` % of the time."""
    return st.integers(0, 99).flatmap(lambda k: rare if k < percent_rare else common)


def _enum(valid: Sequence, percent_bad: int = 6, bad: Sequence = BAD_ENUMS) -> st.SearchStrategy:
    return _mostly(st.sampled_from(tuple(valid)), st.sampled_from(tuple(bad)), percent_bad)


#: Bad primitive modes: not 0, which is GL_POINTS (phong.gl does not draw points and lines
#: yet; they join the vocabulary when it does).
BAD_MODES = tuple(e for e in BAD_ENUMS if int(e) != 0)


_NONFINITE = st.sampled_from((INF, -INF, NAN))
_STRING = st.just("Infinity")


def _float(lo: float, hi: float, nonfinite: int = 2) -> st.SearchStrategy:
    simple = st.sampled_from(tuple(x for x in (0.0, 0.5, 1.0, -1.0, 2.0) if lo <= x <= hi))
    finite = st.one_of(simple, _f(lo, hi))
    return _mostly(finite, _NONFINITE, nonfinite)


def _vector(n: int, lo: float, hi: float, w: st.SearchStrategy | None = None,
            nonfinite: int = 2, strings: int = 1) -> st.SearchStrategy:
    """A list of n floats; w (if given) is the strategy of the last one; rarely a string in it."""
    head = [_float(lo, hi, nonfinite) for _ in range(n - (w is not None))]
    parts = st.tuples(*head, *((w,) if w is not None else ()))
    with_string = st.tuples(st.integers(0, n - 1), parts).map(
        lambda t: [*t[1][:t[0]], "Infinity", *t[1][t[0] + 1:]])
    return _mostly(parts.map(list), with_string, strings)


_INT32 = st.one_of(st.integers(-2**31, 2**31 - 1), st.sampled_from((0, 2**31 - 1, -2**31, 1)))
_W = st.one_of(st.sampled_from((0.0, 1.0, 1.0, 2.0, 0.5)), _f(-2, 2))


def _light_scalar_value(pname) -> st.SearchStrategy:
    if pname == C.GL_SPOT_EXPONENT:
        valid, bad = _f(0, 128), st.sampled_from((-0.5, 128.5, 1000.0))
    elif pname == C.GL_SPOT_CUTOFF:
        valid = st.one_of(_f(0, 90), st.sampled_from((180.0, 0.0, 90.0, 45.0)))
        bad = st.sampled_from((-1.0, 90.5, 179.0, 181.0))
    elif pname in LIGHT_SCALARS:
        valid, bad = _f(0, 2), st.sampled_from((-0.1, -2.0))
    else:
        valid, bad = _f(-2, 2), _f(-2, 2)
    return _mostly(valid, st.one_of(bad, st.just(NAN), _NONFINITE), 12)


def _light_call() -> st.SearchStrategy:
    vector = st.tuples(
        st.sampled_from(("glLightfv", "glLightiv")), _enum(LIGHTS),
        _enum(LIGHT_PNAMES)).flatmap(lambda t: st.tuples(
            st.just(t[0]), st.just(t[1]), st.just(t[2]), _light_vector(t[0], t[2])))

    def scalar_value(name: str, pname) -> st.SearchStrategy:
        v = _light_scalar_value(pname)
        return v if name == "glLighti" else _mostly(v, _STRING, 1)

    scalar = st.tuples(
        st.sampled_from(("glLightf", "glLighti")), _enum(LIGHTS),
        _mostly(st.sampled_from(LIGHT_SCALARS), st.sampled_from((*LIGHT_COLORS, C.GL_POSITION)),
                5)).flatmap(lambda t: st.tuples(st.just(t[0]), st.just(t[1]), st.just(t[2]),
                                                scalar_value(t[0], t[2])))
    return st.one_of(vector, scalar).map(_fix_int).map(lambda t: (Call(t[0], tuple(t[1:])),))


def _as_int(x) -> int:
    """An int argument for a glLighti-style call (NaN and infinity, which no int holds, as 0)."""
    return int(x) if math.isfinite(x) else 0


def _fix_int(t: tuple) -> tuple:
    """glLighti / glMateriali of NaN or infinity: an int argument cannot hold one."""
    if t[0].endswith("i") and isinstance(t[-1], float):
        return (*t[:-1], _as_int(t[-1]))
    return t


def _light_vector(name: str, pname) -> st.SearchStrategy:
    n = VECTOR_COUNT.get(pname, 1 if pname in LIGHT_SCALARS else 4)
    if name == "glLightiv":
        if pname in LIGHT_COLORS:
            return st.lists(_INT32, min_size=n, max_size=n)
        return st.lists(st.integers(-200, 200), min_size=n, max_size=n)
    if pname == C.GL_POSITION:
        return _vector(4, -5, 5, w=_W)
    if pname in LIGHT_SCALARS:
        return _light_scalar_value(pname).map(lambda x: [x])
    return _vector(n, -1.5, 2.0)


def _material_call() -> st.SearchStrategy:
    def value(name: str, pname):
        n = VECTOR_COUNT.get(pname, 1)
        if name == "glMaterialiv":
            if pname == C.GL_SHININESS or pname == C.GL_COLOR_INDEXES:
                return st.lists(st.integers(-10, 140), min_size=n, max_size=n)
            return st.lists(_INT32, min_size=n, max_size=n)
        if pname == C.GL_SHININESS:
            s = _mostly(_f(0, 128),
                        st.sampled_from((-1.0, 128.5, 300.0, NAN, INF)), 12)
            return s.map(lambda x: [x]) if name == "glMaterialfv" else _mostly(s, _STRING, 1)
        if name in ("glMaterialf", "glMateriali"):
            return _float(-1, 2)
        return _vector(n, -1.0, 2.0)

    vector = st.tuples(st.sampled_from(("glMaterialfv", "glMaterialiv")), _enum(FACES),
                       _enum(MAT_PNAMES, 4))
    scalar = st.tuples(st.sampled_from(("glMaterialf", "glMateriali")), _enum(FACES),
                       _mostly(st.just(C.GL_SHININESS), st.sampled_from(MAT_COLORS), 5))
    return st.one_of(vector, scalar).flatmap(lambda t: st.tuples(
        st.just(t[0]), st.just(t[1]), st.just(t[2]), value(t[0], t[2]))).map(_fix_int).map(
            lambda t: (Call(t[0], tuple(t[1:])),))


def _light_model_call() -> st.SearchStrategy:
    bools = st.sampled_from((0, 1, 0.0, 1.0, 2, -1))
    control = _mostly(st.sampled_from((C.GL_SINGLE_COLOR, C.GL_SEPARATE_SPECULAR_COLOR)),
                      st.sampled_from(BAD_ENUMS), 10)

    def scalar_value(name: str, pname):
        if pname == C.GL_LIGHT_MODEL_COLOR_CONTROL:
            return control.map(_as_int if name.endswith("i") else float)
        return bools.map(_as_int if name.endswith("i") else float)

    def call(name: str, pname):
        if name.endswith("v"):
            if pname == C.GL_LIGHT_MODEL_AMBIENT:
                v = (st.lists(_INT32, min_size=4, max_size=4) if name.endswith("iv")
                     else _vector(4, -1, 2))
            elif pname in LM_SCALARS:
                v = scalar_value(name[:-1], pname).map(lambda x: [x])
            else:
                v = _vector(4, -1, 2)
        elif pname == C.GL_LIGHT_MODEL_AMBIENT:
            v = _float(-1, 2).map(_as_int if name.endswith("i") else float)
        else:
            v = scalar_value(name, pname)
        return v.map(lambda x: (Call(name, (pname, x)),))

    names = st.sampled_from(("glLightModelf", "glLightModeli", "glLightModelfv",
                             "glLightModeliv"))
    pnames = _mostly(st.sampled_from((C.GL_LIGHT_MODEL_AMBIENT, *LM_SCALARS)),
                     st.sampled_from(BAD_ENUMS), 6)
    return st.tuples(names, pnames).flatmap(lambda t: call(*t))


def _matrix_call() -> st.SearchStrategy:
    small = _f(-2, 2)
    angle = _f(-360, 360)

    def matrix(name):
        near_identity = st.lists(_f(-0.3, 0.3), min_size=16, max_size=16).map(
            lambda v: [x + (1.0 if i % 5 == 0 else 0.0) for i, x in enumerate(v)])
        return near_identity.map(lambda m: (Call(name, (m,)),))

    def one(name, *args):
        return st.tuples(*args).map(lambda a: (Call(name, tuple(a)),))

    push_many = st.integers(2, 34).map(lambda k: tuple(Call("glPushMatrix") for _ in range(k)))
    pop_many = st.integers(2, 12).map(lambda k: tuple(Call("glPopMatrix") for _ in range(k)))
    return st.one_of(
        one("glMatrixMode", _enum((C.GL_MODELVIEW, C.GL_PROJECTION, C.GL_TEXTURE))),
        st.just((Call("glLoadIdentity"),)), st.just((Call("glPushMatrix"),)),
        st.just((Call("glPopMatrix"),)), push_many, pop_many,
        one("glTranslatef", small, small, small),
        one("glTranslated", small, small, small),
        one("glScalef", _f(-2, 2), _f(-2, 2),
            _f(-2, 2)),
        one("glRotatef", angle, small, small, small),
        one("glRotated", angle, small, small, small),
        matrix("glMultMatrixf"), matrix("glMultMatrixd"), matrix("glLoadMatrixf"),
        one("glOrtho", st.sampled_from((-1.0, -2.0)), st.sampled_from((1.0, 2.0, -1.0)),
            st.sampled_from((-1.0, -2.0)), st.sampled_from((1.0, 2.0)),
            st.sampled_from((-1.0, -3.0)), st.sampled_from((1.0, 3.0, -1.0))),
        one("glFrustum", st.sampled_from((-0.5, -1.0)), st.sampled_from((0.5, 1.0)),
            st.sampled_from((-0.5, -1.0)), st.sampled_from((0.5, 1.0)),
            st.sampled_from((0.5, 1.0, 0.0, -1.0)), st.sampled_from((3.0, 10.0))),
    )


_COLOR_FORMS = ("glColor3f", "glColor4f", "glColor3fv", "glColor4fv", "glColor3d",
                "glColor3ub", "glColor4ub")
_NORMAL_FORMS = ("glNormal3f", "glNormal3fv", "glNormal3d", "glNormal3b", "glNormal3s",
                 "glNormal3i")


def _color_call() -> st.SearchStrategy:
    def call(name):
        n = int(name[7])
        if name.endswith("ub"):
            return st.tuples(*[st.integers(0, 255)] * n).map(lambda a: Call(name, a))
        if name.endswith("v"):
            return _vector(n, -0.2, 1.2, nonfinite=1).map(lambda v: Call(name, (v,)))
        return st.tuples(*[_float(-0.2, 1.2, 1)] * n).map(lambda a: Call(name, a))
    return st.sampled_from(_COLOR_FORMS).flatmap(call)


def _normal_call() -> st.SearchStrategy:
    def call(name):
        if name.endswith("b"):
            return st.tuples(*[st.integers(-128, 127)] * 3).map(lambda a: Call(name, a))
        if name.endswith("s"):
            return st.tuples(*[st.integers(-32768, 32767)] * 3).map(lambda a: Call(name, a))
        if name.endswith("i"):
            return st.tuples(*[_INT32] * 3).map(lambda a: Call(name, a))
        if name.endswith("v"):
            return _vector(3, -1, 1, nonfinite=1).map(lambda v: Call(name, (v,)))
        return st.tuples(*[_float(-1, 1, 1)] * 3).map(lambda a: Call(name, a))
    return st.sampled_from(_NORMAL_FORMS).flatmap(call)


def _vertex_call() -> st.SearchStrategy:
    xy = _f(-1.2, 1.2)
    w = _mostly(st.just(1.0), st.one_of(_f(0.5, 2.0), st.sampled_from((0.0, -1.0))),
                15)
    odd = _mostly(xy, _NONFINITE, 2)
    return st.one_of(
        st.tuples(xy, xy, xy).map(lambda a: Call("glVertex3f", a)),
        st.tuples(odd, odd, xy).map(lambda a: Call("glVertex3f", a)),
        st.tuples(xy, xy).map(lambda a: Call("glVertex2f", a)),
        st.tuples(xy, xy, xy).map(lambda a: Call("glVertex3fv", (list(a),))),
        st.tuples(xy, xy, xy).map(lambda a: Call("glVertex3d", a)),
        st.tuples(xy, xy, xy, w).map(lambda a: Call("glVertex4f", (a[0] * a[3], a[1] * a[3],
                                                                   a[2] * a[3], a[3]))),
    )


def _primitive() -> st.SearchStrategy:
    """glBegin, 3–8 vertices each maybe after a colour, normal or glMaterial, glEnd."""
    extra = st.one_of(_color_call().map(lambda c: (c,)), _normal_call().map(lambda c: (c,)),
                      _material_call().filter(lambda b: b[0].name.endswith("v")))
    vertex = st.tuples(st.lists(extra, max_size=2), _vertex_call()).map(
        lambda t: (*[c for b in t[0] for c in b], t[1]))
    return st.tuples(_enum(PRIMITIVES, 3, BAD_MODES), st.lists(vertex, min_size=3, max_size=8)).map(
        lambda t: (Call("glBegin", (t[0],)), *[c for v in t[1] for c in v], Call("glEnd")))


def _query_call() -> st.SearchStrategy:
    get = st.tuples(st.sampled_from(("glGetFloatv", "glGetIntegerv", "glGetBooleanv",
                                     "glGetDoublev")),
                    _mostly(st.sampled_from(GET_PNAMES), st.just(C.GL_AMBIENT), 5))
    light = st.tuples(st.sampled_from(("glGetLightfv", "glGetLightiv")), _enum(LIGHTS, 4),
                      _mostly(st.sampled_from(LIGHT_PNAMES), st.just(C.GL_SHININESS), 4))
    material = st.tuples(st.sampled_from(("glGetMaterialfv", "glGetMaterialiv")),
                         _mostly(st.sampled_from((C.GL_FRONT, C.GL_BACK)),
                                 st.just(C.GL_FRONT_AND_BACK), 5),
                         _mostly(st.sampled_from((*MAT_COLORS[:4], C.GL_SHININESS,
                                                  C.GL_COLOR_INDEXES)),
                                 st.sampled_from((C.GL_POSITION, C.GL_AMBIENT_AND_DIFFUSE)), 5))
    enabled = st.tuples(st.just("glIsEnabled"), _enum(CAPS, 8))
    return st.one_of(get, light, material, enabled, st.just(("glGetError",))).map(
        lambda t: (Call(t[0], tuple(t[1:])),))


def _state_call() -> st.SearchStrategy:
    def one(name, *args):
        return st.tuples(*args).map(lambda a: (Call(name, tuple(a)),))
    return st.one_of(
        st.tuples(st.sampled_from(("glEnable", "glDisable")), _enum(CAPS, 5)).map(
            lambda t: (Call(t[0], (t[1],)),)),
        one("glColorMaterial", _enum(FACES), _enum(MAT_COLORS)),
        one("glShadeModel", _enum((C.GL_FLAT, C.GL_SMOOTH), 8)),
        one("glFrontFace", _enum((C.GL_CW, C.GL_CCW))),
        one("glCullFace", _enum(FACES)),
        st.just((Call("glClear", (C.GL_COLOR_BUFFER_BIT | C.GL_DEPTH_BUFFER_BIT,)),)),
    )


def bursts() -> st.SearchStrategy:
    """One step of a sequence: a call, or a few that belong together (a whole primitive,
    a run of glPushMatrix). Lone glBegin / glEnd / vertex calls put the rest of the
    vocabulary between glBegin and glEnd, where most of it is illegal."""
    lone = st.one_of(
        _enum(PRIMITIVES, 10, BAD_MODES).map(lambda m: (Call("glBegin", (m,)),)),
        st.just((Call("glEnd"),)),
        _vertex_call().map(lambda c: (c,)), _color_call().map(lambda c: (c,)),
        _normal_call().map(lambda c: (c,)),
    )
    return st.one_of(_state_call(), _light_call(), _light_call(), _material_call(),
                     _light_model_call(), _matrix_call(), _primitive(), _primitive(),
                     _query_call(), _query_call(), lone)


def sequences(max_bursts: int = 40) -> st.SearchStrategy:
    """A whole sequence (a flat list of calls) of 8 to ``max_bursts`` bursts."""
    return st.lists(bursts(), min_size=min(8, max_bursts), max_size=max_bursts).map(
        lambda bs: [c for b in bs for c in b])


# ---------------------------------------------------------------------------
# Deviations: where phong deliberately differs from Mesa (docs/GL-SEMANTICS.md §9).


@dataclass(frozen=True)
class Deviation:
    name: str
    rule: str          # the spec rule phong follows
    mesa: str          # what Mesa does instead
    skip: str          # how the fuzzer skips it


DEVIATIONS: dict[str, Deviation] = {d.name: d for d in (
    Deviation("scalar-form-vector-pname",
              "GL 2.1 §2.14.2: glLight{if}, glLightModel{if} and glMaterial{if} take only "
              "single-valued pnames; a vector pname through them is GL_INVALID_ENUM",
              "glLightf/i and glLightModelf/i store (param, 0, 0, 0); glMaterialf/i reads "
              "three uninitialised values after param",
              "the call is not sent to Mesa; phong must raise GL_INVALID_ENUM"),
    Deviation("two-side-back-material-in-begin",
              "GL 2.1 §2.14.1: f_i = 0 when n·L_i ≤ 0, for the back colour too (computed "
              "with −n)",
              "a back-face glMaterial between glBegin and glEnd under two-sided lighting "
              "draws a highlight at n·L = −1",
              "the sequence's image mismatch is counted under this name"),
    Deviation("color3-after-color4-in-begin",
              "GL 2.1 §2.7: glColor3 sets alpha to 1 for the vertices that follow it only",
              "when the colour current at glBegin has alpha ≠ 1 (a glColor4 before glBegin), "
              "a glColor3 after a vertex makes alpha 1 on every vertex of the primitive",
              "the sequence's image mismatch is counted under this name"),
    Deviation("color-material-enable-keeps-material",
              "GL 2.1 §2.14.3: while COLOR_MATERIAL is enabled the parameters glColorMaterial "
              "names track the current colour; glEnable(GL_COLOR_MATERIAL) sets them to it",
              "a glMaterial value set just before glEnable(GL_COLOR_MATERIAL), with no call "
              "between that flushes Mesa's vbo current values (_flushes_current), survives "
              "the enable",
              "glGetMaterial values and the image after such an enable are counted under this "
              "name"),
    Deviation("spot-cutoff-zero",
              "GL 2.1 §2.14.1: spot_i = (−L·ŝ)^e when −L·ŝ ≥ cos(cutoff); at cutoff 0 a "
              "point on the axis has −L·ŝ = 1 = cos 0 and is lit",
              "a spot cutoff of 0 leaves every point unlit, the axis included",
              "the sequence's image mismatch is counted under this name"),
)}


_CURRENT_QUERIES = frozenset((C.GL_CURRENT_COLOR, C.GL_CURRENT_SECONDARY_COLOR,
                              C.GL_CURRENT_NORMAL, C.GL_CURRENT_TEXTURE_COORDS,
                              C.GL_CURRENT_INDEX, C.GL_CURRENT_FOG_COORD, C.GL_EDGE_FLAG))
_FLUSHING_CALLS = ("glGetMaterial", "glBegin", "glEnd", "glRasterPos", "glWindowPos",
                   "glNewList", "glEndList", "glCallList", "glDrawArrays", "glDrawElements",
                   "glDrawRangeElements", "glMultiDraw")


def _flushes_current(name: str, args: Sequence[Any]) -> bool:
    """Whether Mesa flushes its vbo's current values (FLUSH_CURRENT) at this call, which
    ends a glMaterial's pending value (measured on Mesa 22.3: glGetMaterial*, glGet* of a
    GL_CURRENT_* value, glPushAttrib of GL_LIGHTING_BIT or GL_CURRENT_BIT, glBegin / glEnd,
    draws, glRasterPos and glWindowPos, display lists; not glArrayElement outside glBegin,
    glGetError, glIsEnabled, glGetLight*, other
    glGet* values, glEnable, glFinish, glClear or glReadPixels, even when they succeed)."""
    if name.startswith(_FLUSHING_CALLS):
        return True
    if name in ("glGetFloatv", "glGetIntegerv", "glGetBooleanv", "glGetDoublev") and args:
        return int(args[0]) in _CURRENT_QUERIES
    if name == "glPushAttrib" and args:
        return bool(int(args[0]) & (C.GL_LIGHTING_BIT | C.GL_CURRENT_BIT))
    return False


# ---------------------------------------------------------------------------
# Running calls on both sides.

ERROR_NAMES = {0: "no error", 0x500: "GL_INVALID_ENUM", 0x501: "GL_INVALID_VALUE",
               0x502: "GL_INVALID_OPERATION", 0x503: "GL_STACK_OVERFLOW",
               0x504: "GL_STACK_UNDERFLOW"}


@dataclass
class Outcome:
    """What one call did as a PyOpenGL program sees it."""

    error: int = 0                   # GLError.err (0: none raised)
    exception: str | None = None     # class of another exception
    message: str = ""
    value: Any = None                # the return value, or GLError.result

    def __repr__(self) -> str:
        if self.exception:
            return f"{self.exception}({self.message})"
        if self.error:
            return f"{ERROR_NAMES.get(self.error, hex(self.error))} (result {self.value!r})"
        return repr(self.value)


def _invoke(module, call: Call) -> Outcome:
    fn = getattr(module, call.name)
    try:
        return Outcome(value=fn(*call.args))
    except Exception as e:
        err = getattr(e, "err", None)
        if type(e).__name__ == "GLError" and err is not None:
            return Outcome(error=int(err), value=getattr(e, "result", None))
        return Outcome(exception=type(e).__name__, message=str(e).splitlines()[0][:120]
                       if str(e) else "")


def _kind(v: Any) -> tuple:
    if isinstance(v, np.ndarray):
        return ("ndarray", str(v.dtype), v.shape)
    if isinstance(v, np.generic):
        return (type(v).__name__, str(v.dtype), ())
    return (type(v).__name__, None, None)


def _values_agree(a: Any, b: Any, derived: bool) -> bool:
    if a is None or b is None or isinstance(a, (str, bytes)):
        return a == b
    x = np.asarray(a, dtype=np.float64)
    y = np.asarray(b, dtype=np.float64)
    if x.shape != y.shape:
        return False
    same = (x == y) | (np.isnan(x) & np.isnan(y))
    if same.all():
        return True
    if not derived:
        return False
    scale = float(np.nanmax(np.abs(np.where(np.isfinite(y), y, 0)))) if y.size else 0.0
    if np.asarray(b).dtype.kind in "iu":
        tol = 1.0 + 1e-5 * max(scale, 1.0)
    else:
        tol = 1e-5 * max(scale, 1.0)
    close = np.abs(x - y) <= tol
    return bool(np.all(same | close))


@dataclass
class Mismatch:
    """One disagreement. ``cls`` groups them (the report's classes)."""

    cls: str
    index: int            # the call's position in the sequence (-1: final state / image)
    call: str
    phong: str
    mesa: str
    deviation: str | None = None


@dataclass
class Totals:
    """Counts over one or more sequences (the figures of the issue's targets)."""

    sequences: int = 0
    calls: int = 0
    calls_skipped: Counter = field(default_factory=Counter)    # by deviation
    error_compared: int = 0
    error_agree: int = 0
    exception_compared: int = 0     # calls where either side raised a non-GL exception
    exception_agree: int = 0
    non_gl_exceptions: int = 0      # phong raised a non-GL exception Mesa did not
    queries: int = 0
    query_type_agree: int = 0       # Python type, dtype and shape as PyOpenGL's
    query_value_agree: int = 0
    state_values: int = 0
    state_agree: int = 0
    images: int = 0
    images_agree: int = 0
    images_deviation: Counter = field(default_factory=Counter)  # mismatches under a deviation
    values_deviation: Counter = field(default_factory=Counter)  # query / state values too
    unstable_rerenders: int = 0
    seconds: float = 0.0

    def add(self, other: Totals) -> None:
        for name, v in vars(other).items():
            if isinstance(v, Counter):
                getattr(self, name).update(v)
            else:
                setattr(self, name, getattr(self, name) + v)

    def summary(self) -> dict[str, Any]:
        def pct(a: int, b: int) -> float:
            return 100.0 * a / b if b else 100.0
        return {
            "sequences": self.sequences, "calls": self.calls,
            "calls_skipped_by_deviation": dict(self.calls_skipped),
            "error_codes_compared": self.error_compared,
            "error_codes_agree": self.error_agree,
            "error_code_agreement_pct": pct(self.error_agree, self.error_compared),
            "exceptions_compared": self.exception_compared,
            "exceptions_agree": self.exception_agree,
            "non_gl_exceptions": self.non_gl_exceptions,
            "queries": self.queries, "query_type_agree": self.query_type_agree,
            "query_value_agree": self.query_value_agree,
            "query_type_agreement_pct": pct(self.query_type_agree, self.queries),
            "query_value_agreement_pct": pct(self.query_value_agree, self.queries),
            "values_under_deviation": dict(self.values_deviation),
            "state_values": self.state_values, "state_agree": self.state_agree,
            "state_agreement_pct": pct(self.state_agree, self.state_values),
            "images": self.images, "images_agree": self.images_agree,
            "images_under_deviation": dict(self.images_deviation),
            "image_agreement_pct": pct(self.images_agree,
                                       self.images - sum(self.images_deviation.values())),
            "image_agreement_all_pct": pct(self.images_agree, self.images),
            "unstable_rerenders": self.unstable_rerenders, "seconds": self.seconds,
        }


_QUERY_PREFIXES = ("glGet", "glIs")


def _query_key(call: Call) -> str:
    return " ".join([call.name, *(_src(a) for a in call.args if isinstance(a, C.Constant))])


def _derived(call: Call) -> bool:
    return any(isinstance(a, C.Constant) and a in DERIVED for a in call.args)


def state_dump() -> list[Call]:
    """The queries of the final state: every light and material parameter, the light model,
    colour material, shade model, matrices and stack depths, enables, current colour and
    normal."""
    out = []
    for light in LIGHTS:
        out += [Call("glGetLightfv", (light, p)) for p in LIGHT_PNAMES]
    for face in (C.GL_FRONT, C.GL_BACK):
        out += [Call("glGetMaterialfv", (face, p)) for p in (*MAT_COLORS[:4], C.GL_SHININESS,
                                                             C.GL_COLOR_INDEXES)]
    out += [Call("glGetFloatv", (p,)) for p in (
        C.GL_LIGHT_MODEL_AMBIENT, C.GL_LIGHT_MODEL_LOCAL_VIEWER, C.GL_LIGHT_MODEL_TWO_SIDE,
        C.GL_CURRENT_COLOR, C.GL_CURRENT_NORMAL, C.GL_MODELVIEW_MATRIX, C.GL_PROJECTION_MATRIX,
        C.GL_TEXTURE_MATRIX)]
    out += [Call("glGetIntegerv", (p,)) for p in (
        C.GL_LIGHT_MODEL_COLOR_CONTROL, C.GL_COLOR_MATERIAL_FACE, C.GL_COLOR_MATERIAL_PARAMETER,
        C.GL_SHADE_MODEL, C.GL_MATRIX_MODE, C.GL_MODELVIEW_STACK_DEPTH,
        C.GL_PROJECTION_STACK_DEPTH, C.GL_TEXTURE_STACK_DEPTH, C.GL_FRONT_FACE,
        C.GL_CULL_FACE_MODE)]
    out += [Call("glIsEnabled", (cap,)) for cap in CAPS]
    return out


class _Watch:
    """Conditions of the image deviations, read off phong's context as calls run (the
    state dump checks that phong's state is Mesa's)."""

    def __init__(self) -> None:
        self.image: set[str] = set()
        self.material: set[str] = set()   # deviations glGetMaterial values are under
        self._alpha_at_begin = False
        self._vertices = 0
        self._material_pending = False

    def before(self, ctx, call: Call) -> str | None:
        """The deviation a call falls under (not sent to Mesa), or None."""
        name = call.name
        if name in ("glLightf", "glLighti", "glMaterialf", "glMateriali", "glLightModelf",
                    "glLightModeli") and len(call.args) >= 2 and \
                int(call.args[-2]) in VECTOR_COUNT and isinstance(call.args[-1], (int, float)):
            if ctx.begin_mode is None or name.startswith("glMaterial"):
                return "scalar-form-vector-pname"
        return None

    def after(self, ctx, call: Call, cm_was: bool = False) -> None:
        name = call.name
        inside = ctx.begin_mode is not None
        if name.startswith("glMaterial") and not inside:
            self._material_pending = True
        elif _flushes_current(name, call.args):
            self._material_pending = False  # Mesa's vbo flushes its current values here
        if name == "glEnable" and ctx.caps[C.GL_COLOR_MATERIAL] and not cm_was and \
                self._material_pending:
            dev = "color-material-enable-keeps-material"
            self.material.add(dev)
            self.image.add(dev)
        if name == "glBegin" and inside:
            self._vertices = 0
            self._alpha_at_begin = ctx.current_color[3] != 1.0
        if inside and name.startswith("glVertex"):
            self._vertices += 1
        if inside and name.startswith("glMaterial") and ctx.lm_two_side and \
                int(call.args[0]) in (C.GL_BACK, C.GL_FRONT_AND_BACK):
            self.image.add("two-side-back-material-in-begin")
        if inside and name.startswith("glColor3") and self._vertices and self._alpha_at_begin:
            self.image.add("color3-after-color4-in-begin")
        if name == "glEnd" and ctx.caps[C.GL_LIGHTING]:
            for i, ls in enumerate(ctx.lights):
                if ctx.caps[LIGHTS[i]] and float(ls.spot_cutoff) == 0.0:
                    self.image.add("spot-cutoff-zero")


class Pair:
    """phong.gl and Mesa side by side, each a fresh W×H context."""

    def __init__(self, width: int = 32, height: int = 32,
                 jitter: tuple[float, float] = (0.0, 0.0), phong_side: bool = True) -> None:
        import phong.gl
        from phong.gl import GL as pgl
        from phong.reference import mesa

        self.width, self.height = width, height
        self.mesa_gl = mesa.modules()[0]
        self.session = mesa.MesaSession(width, height, jitter=jitter)
        self.phong_gl = pgl
        self._saved_checking = phong.gl.ERROR_CHECKING
        phong.gl.ERROR_CHECKING = True
        self.ctx = phong.gl.Context(width, height) if phong_side else None
        self.watch = _Watch()
        self.totals = Totals(sequences=1)
        self.mismatches: list[Mismatch] = []
        self.sent: list[Call] = []        # what Mesa was sent (for a jittered replay)
        self.index = 0

    # -- one call -------------------------------------------------------------------

    def step(self, call: Call) -> list[Mismatch]:
        """Send ``call`` to both sides; return the disagreements it made."""
        t = self.totals
        t.calls += 1
        k, self.index = self.index, self.index + 1
        dev = self.watch.before(self.ctx, call)
        out: list[Mismatch] = []
        if dev is not None and (self.ctx.begin_mode is not None or self.session.in_begin_end):
            # between glBegin and glEnd (PyOpenGL's: after any glBegin, even one GL refused)
            # the error is raised at glEnd: sent to neither
            t.calls_skipped[dev] += 1
            return out
        if dev is not None:
            p = _invoke(self.phong_gl, call)
            t.calls_skipped[dev] += 1
            if p.error != 0x500 or p.exception:
                out.append(Mismatch(f"deviation {dev}: phong must raise GL_INVALID_ENUM",
                                    k, call.source(), repr(p), "(not sent)"))
            self.mismatches += out
            return out
        cm_was = self.ctx.caps[C.GL_COLOR_MATERIAL]
        p = _invoke(self.phong_gl, call)
        m = _invoke(self.mesa_gl, call)
        self.sent.append(call)
        self.watch.after(self.ctx, call, cm_was)
        out += self._compare(k, call, p, m, "call")
        self.mismatches += out
        return out

    def _compare(self, k: int, call: Call, p: Outcome, m: Outcome, where: str) -> list[Mismatch]:
        t = self.totals
        out = []
        src = call.source()
        if p.exception or m.exception:
            t.exception_compared += 1
            if p.exception == m.exception:
                t.exception_agree += 1
            else:
                if p.exception:
                    t.non_gl_exceptions += 1
                out.append(Mismatch(f"exception {call.name}: phong {p.exception} / Mesa "
                                    f"{m.exception}", k, src, repr(p), repr(m)))
            return out
        if where == "call":
            t.error_compared += 1
            t.error_agree += p.error == m.error
        if p.error != m.error:
            out.append(Mismatch(f"error {call.name}: phong {ERROR_NAMES.get(p.error, p.error)}"
                                f" / Mesa {ERROR_NAMES.get(m.error, m.error)}", k, src,
                                repr(p), repr(m)))
        if call.name.startswith(_QUERY_PREFIXES) or call.name == "glGetError":
            key = _query_key(call)
            state = where == "state"
            if state:
                t.state_values += 1
            else:
                t.queries += 1
            type_ok = _kind(p.value) == _kind(m.value)
            value_ok = type_ok and _values_agree(p.value, m.value, _derived(call))
            if not state:
                t.query_type_agree += type_ok
                t.query_value_agree += value_ok
            elif value_ok:
                t.state_agree += 1
            if not type_ok:
                out.append(Mismatch(f"{where} type {key}: phong {_kind(p.value)} / Mesa "
                                    f"{_kind(m.value)}", k, src, repr(p), repr(m)))
            elif not value_ok:
                dev = (sorted(self.watch.material)[0] if self.watch.material
                       and call.name.startswith("glGetMaterial") else None)
                if dev is not None:
                    t.values_deviation[dev] += 1
                out.append(Mismatch(f"{where} value {key}", k, src, repr(p), repr(m), dev))
        return out

    # -- the end of a sequence --------------------------------------------------------

    def finish(self, image: bool = True) -> list[Mismatch]:
        """Close any open glBegin, compare the state dump and the image."""
        out: list[Mismatch] = []
        if self.ctx.begin_mode is not None or self.session.in_begin_end:
            self.totals.calls += 1
            out += self._both(Call("glEnd"), "call")
        for q in state_dump():
            out += self._both(q, "state")
        if image:
            out += self._image()
        self.mismatches += out
        return out

    def _both(self, call: Call, where: str) -> list[Mismatch]:
        p = _invoke(self.phong_gl, call)
        m = _invoke(self.mesa_gl, call)
        self.sent.append(call)
        return self._compare(-1, call, p, m, where)

    def _image(self) -> list[Mismatch]:
        from phong.conformance.metrics import TARGETS, compare, unstable_mask

        t = self.totals
        t.images += 1
        ref = self.session.read()
        test = (np.ascontiguousarray(self.ctx.read_rgba()[::-1]),
                np.ascontiguousarray(self.ctx.read_depth()[::-1]))
        clear = np.zeros(4, np.uint8)
        c = compare(ref[0], ref[1], test[0], test[1], clear_rgba=clear)
        ignore = None
        if not c.passes(TARGETS):
            # Mesa again, shifted by a snapping step: leave out what it decides by a hair.
            t.unstable_rerenders += 1
            shifted = [replay_mesa(self.sent, self.width, self.height, j) for j in _jitters()]
            ignore = unstable_mask(ref, shifted, clear_rgba=clear)
            c = compare(ref[0], ref[1], test[0], test[1], clear_rgba=clear, ignore=ignore)
        if c.passes(TARGETS):
            t.images_agree += 1
            return []
        devs = sorted(self.watch.image)
        if devs:
            t.images_deviation[devs[0]] += 1
        where = _differing_pixels(ref, test, ignore)
        return [Mismatch("image", -1, "(final image)",
                         f"{'; '.join(c.failures(TARGETS))}; {where[0]}", where[1],
                         deviation=devs[0] if devs else None)]

    def close(self) -> None:
        from OpenGL import error as gl_error

        import phong.gl

        try:
            if self.session.in_begin_end:
                self.mesa_gl.glEnd()
        except Exception:
            pass
        checker = gl_error._desktop_checker()
        if checker is not None and getattr(checker, "suspended", False):
            checker.onEnd()
        self.session.close()
        phong.gl.ERROR_CHECKING = self._saved_checking
        phong.gl.set_current(None)


def _differing_pixels(ref, test, ignore, limit: int = 6) -> tuple[str, str]:
    """The first pixels (x, y from the bottom) whose RGBA differ by more than 1 or whose
    depth differs, left out the unstable ones: phong's values, then Mesa's."""
    d = np.abs(ref[0].astype(np.int64) - test[0].astype(np.int64)).max(axis=-1)
    bad = (d > 1) | (ref[1] != test[1])
    if ignore is not None:
        bad &= ~ignore
    ys, xs = np.nonzero(bad)
    pts = list(zip(xs.tolist(), ys.tolist(), strict=True))[:limit]
    more = f" (+{len(xs) - limit} more)" if len(xs) > limit else ""

    def fmt(img) -> str:
        return ", ".join(f"({x},{y}) rgba {img[0][y, x].tolist()} z {float(img[1][y, x]):.9g}"
                         for x, y in pts) + more

    return f"{len(xs)} px differ: {fmt(test)}", fmt(ref)


def _jitters():
    from phong.conformance.runner import JITTERS

    return JITTERS


def replay_mesa(calls: Sequence[Call], width: int, height: int,
                jitter: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
    """Mesa's image of ``calls`` (as sent) in a fresh context with viewports shifted by ``jitter``."""
    from OpenGL import error as gl_error

    from phong.reference import mesa

    gl = mesa.modules()[0]
    with mesa.MesaSession(width, height, jitter=jitter) as s:
        for c in calls:
            _invoke(gl, c)
        if s.in_begin_end:
            _invoke(gl, Call("glEnd"))
        checker = gl_error._desktop_checker()
        if checker is not None and getattr(checker, "suspended", False):
            checker.onEnd()
        return s.read()


def run_sequence(calls: Sequence[Call], width: int = 32, height: int = 32,
                 image: bool = True) -> tuple[Totals, list[Mismatch]]:
    """Run one sequence on both sides; its totals and mismatches."""
    t0 = time.perf_counter()
    pair = Pair(width, height)
    try:
        for c in calls:
            pair.step(c)
        pair.finish(image=image)
    finally:
        pair.close()
    pair.totals.seconds = time.perf_counter() - t0
    return pair.totals, pair.mismatches


def _counted(m: Mismatch) -> bool:
    """A mismatch that counts against phong (not one a deviation explains)."""
    return m.deviation is None


def shrink(calls: list[Call], cls: str, width: int = 32, height: int = 32,
           budget: int = 300) -> list[Call]:
    """The shortest sub-sequence found (greedy delta debugging) that still shows a mismatch
    of class ``cls``; at most ``budget`` re-runs."""
    image = cls == "image"

    def shows(seq: list[Call]) -> bool:
        _, ms = run_sequence(seq, width, height, image=image)
        return any(m.cls == cls and _counted(m) for m in ms)

    runs = 0
    chunk = max(len(calls) // 2, 1)
    while chunk >= 1 and runs < budget:
        i, changed = 0, False
        while i < len(calls) and runs < budget:
            cand = calls[:i] + calls[i + chunk:]
            runs += 1
            if cand and shows(cand):
                calls, changed = cand, True
            else:
                i += chunk
        if not changed:
            chunk //= 2
    return calls


@dataclass
class FuzzRun:
    totals: Totals
    classes: dict[str, dict[str, Any]]      # mismatch class -> count, example, reproduction
    deviation_mismatches: Counter

    def passed(self) -> bool:
        return not self.classes


def run_fuzz(count: int, seed: int = 0, width: int = 32, height: int = 32,
             max_bursts: int = 40, shrink_budget: int = 300,
             progress: Callable[[int, int, Totals, list[Mismatch]], None] | None = None
             ) -> FuzzRun:
    """``count`` seeded random sequences through both sides; mismatches grouped by class,
    one example per class shrunk to a short reproduction."""
    from hypothesis import HealthCheck, Phase, given, settings
    from hypothesis import seed as hseed

    totals = Totals(sequences=0)
    classes: dict[str, dict[str, Any]] = {}
    explained: Counter = Counter()
    done = [0]

    @hseed(seed)
    @settings(max_examples=count, database=None, deadline=None, phases=[Phase.generate],
              suppress_health_check=list(HealthCheck))
    @given(sequences(max_bursts))
    def one(calls):
        if done[0] >= count:
            return
        t, ms = run_sequence(calls, width, height)
        totals.add(t)
        done[0] += 1
        for m in ms:
            if not _counted(m):
                explained[m.deviation] += 1
                continue
            entry = classes.setdefault(m.cls, {"count": 0, "example": m, "calls": list(calls)})
            entry["count"] += 1
        if progress is not None:
            progress(done[0], count, t, ms)

    one()
    for cls, entry in classes.items():
        small = shrink(entry["calls"], cls, width, height, shrink_budget)
        _, ms = run_sequence(small, width, height, image=cls == "image")
        hit = next((m for m in ms if m.cls == cls), entry["example"])
        entry.update(reproduction=program(small), shrunk_calls=len(small), example=hit)
        del entry["calls"]
    return FuzzRun(totals, classes, explained)

