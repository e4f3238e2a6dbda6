"""Point parameters (GL 1.4, GL 2.1 §3.4): glPointParameterf/fv/i/iv, their queries and
the size llvmpipe draws points at (docs/GL-SEMANTICS.md §25.2).

derived size = clamp(size · 1/√(a + b·d + c·d²), GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX)
with (a, b, c) = GL_POINT_DISTANCE_ATTENUATION, in float32 as Mesa's fixed-function
vertex program computes it (max with the minimum, then min with the maximum); without
attenuation ((1, 0, 0)) Mesa's CLAMP(size, min, max), where a minimum above the maximum
wins. The clamp applies to every point (measured: size 9 with
GL_POINT_SIZE_MAX 3 draws 3 × 3). With b or c non-zero every vertex of a GL_POINTS
vertex gets its own size (:func:`vertex_sizes`), d = |z_eye| as Mesa's
build_atten_pointsize takes it (GL_POINTS and glPolygonMode(GL_POINT) vertices; a vertex
made by clipping a polygon gets its sources' sizes interpolated, as the draw clipper).
GL_POINT_FADE_THRESHOLD_SIZE fades only multisampled points: no effect on a GLUT window
without GLUT_MULTISAMPLE (measured). GL_POINT_SPRITE_COORD_ORIGIN matters only to point
sprites (not drawn by phong: glEnable(GL_POINT_SPRITE) warns).
"""

from __future__ import annotations

import numpy as np

from phong.gl import _constants as C
from phong.gl._errors import GL_INVALID_ENUM, GL_INVALID_VALUE, Fail

_F32 = np.float32
KEY = "point_parameters"   # ctx.misc; glPushAttrib(GL_POINT_BIT) saves it
DEFAULTS = {C.GL_POINT_SIZE_MIN: (0.0,), C.GL_POINT_SIZE_MAX: (255.0,),
            C.GL_POINT_FADE_THRESHOLD_SIZE: (1.0,),
            C.GL_POINT_DISTANCE_ATTENUATION: (1.0, 0.0, 0.0),
            C.GL_POINT_SPRITE_COORD_ORIGIN: (float(C.GL_UPPER_LEFT),)}


def params(ctx) -> dict:
    """pname -> tuple of float32 values (GL's initial values until set)."""
    return ctx.misc.setdefault(KEY, dict(DEFAULTS))


def _set(ctx, pname, values) -> None:
    try:
        pname = int(pname)
    except (TypeError, ValueError):
        raise Fail(GL_INVALID_ENUM) from None
    if pname not in DEFAULTS:
        raise Fail(GL_INVALID_ENUM)
    v = [float(_F32(x)) for x in values]
    if pname == C.GL_POINT_DISTANCE_ATTENUATION:
        v = (v + [0.0, 0.0, 0.0])[:3]   # glPointParameterf: (param, 0, 0), as Mesa
    elif pname == C.GL_POINT_SPRITE_COORD_ORIGIN:
        if int(v[0]) not in (C.GL_LOWER_LEFT, C.GL_UPPER_LEFT):
            raise Fail(GL_INVALID_VALUE)
        v = v[:1]
    else:
        if not v[0] >= 0:
            raise Fail(GL_INVALID_VALUE)
        v = v[:1]
    params(ctx)[pname] = tuple(v)


def _vector(values) -> list[float]:
    a = np.asarray(values if not hasattr(values, "_type_") else np.ctypeslib.as_array(values),
                   np.float64).ravel()
    return [float(x) for x in a]


def glPointParameterf(ctx, pname, param):
    _set(ctx, pname, [float(param)])


def glPointParameteri(ctx, pname, param):
    _set(ctx, pname, [int(param)])


def glPointParameterfv(ctx, pname, params):
    _set(ctx, pname, _vector(params))


def glPointParameteriv(ctx, pname, params):
    _set(ctx, pname, [int(x) for x in _vector(params)])


def drawn_size(ctx, size: float) -> float:
    """The derived point size of unattenuated points (b = c = 0; before the rasterizer's
    [1, 255] range): size · 1/√a clamped to [GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX], in float32."""
    p = ctx.misc.get(KEY)
    if p is None:
        return size
    a, b, c = (_F32(v) for v in p[C.GL_POINT_DISTANCE_ATTENUATION])
    s = _F32(size)
    lo, hi = _F32(p[C.GL_POINT_SIZE_MIN][0]), _F32(p[C.GL_POINT_SIZE_MAX][0])
    if a == 1 and b == 0 and c == 0:   # not attenuated: Mesa's CLAMP(size, min, max) (min wins)
        return float(lo if s < lo else (hi if s > hi else s))
    with np.errstate(divide="ignore", invalid="ignore"):   # the vertex program: MAX, then MIN
        s = _F32(s * (_F32(1) / np.sqrt(a)))
    return float(min(max(s, lo), hi)) if s == s else float(s)


def attenuated(ctx) -> bool:
    """Whether the point size depends on the eye distance (b or c ≠ 0)."""
    p = ctx.misc.get(KEY)
    return p is not None and any(v != 0 for v in p[C.GL_POINT_DISTANCE_ATTENUATION][1:])


def vertex_sizes(ctx, obj: np.ndarray, mesa_modelview: np.ndarray, size: float) -> np.ndarray:
    """The derived size of every vertex obj (N, 4) (before the rasterizer's range), (N,)
    float32, as Mesa's fixed-function vertex program (ffvertex_prog.c build_atten_pointsize)
    computes it: d = |z_eye| with z_eye = DP4(obj, modelview row 2) (not the distance to
    the eye, not divided by w), f = d·(d·c + b) + a (two MADs), size · RSQ(f) (llvmpipe:
    1 / sqrt), then MAX with GL_POINT_SIZE_MIN and MIN with GL_POINT_SIZE_MAX."""
    p = params(ctx)
    a, b, c = (_F32(v) for v in p[C.GL_POINT_DISTANCE_ATTENUATION])
    lo, hi = _F32(p[C.GL_POINT_SIZE_MIN][0]), _F32(p[C.GL_POINT_SIZE_MAX][0])
    o = np.asarray(obj, _F32).reshape(-1, 4)
    m = np.asarray(mesa_modelview, _F32)[2]
    with np.errstate(all="ignore"):
        z = o[:, 0] * m[0]
        z = z + o[:, 1] * m[1]
        z = z + o[:, 2] * m[2]
        z = z + o[:, 3] * m[3]
        d = np.abs(z)
        f = d * c + b
        f = d * f + a
        s = (_F32(1) / np.sqrt(f)) * _F32(size)
        s = np.minimum(np.maximum(s, lo), hi)   # (a NaN stays NaN, as the drawn-size rule)
    return s.astype(_F32)


def state_value(ctx, pname: int):
    """(values, kind) of the point parameters, or None."""
    if pname in DEFAULTS:
        kind = "enum" if pname == C.GL_POINT_SPRITE_COORD_ORIGIN else "float"
        vals = params(ctx)[pname] if KEY in ctx.misc else DEFAULTS[pname]
        return [int(v) for v in vals] if kind == "enum" else list(vals), kind
    return None


def install(ns: dict) -> None:
    command = ns["_command"]
    for impl in (glPointParameterf, glPointParameteri, glPointParameterfv, glPointParameteriv):
        ns[impl.__name__] = command()(impl)
