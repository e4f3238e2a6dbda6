"""Texture-coordinate generation (GL 2.1 §2.11.4): glTexGen's modes and planes per
coordinate, and the coordinates they generate for a draw's vertices.

OBJECT_LINEAR p·v_obj, EYE_LINEAR p_eye·v_eye (the plane taken through M⁻¹ of the
modelview current at glTexGen), SPHERE_MAP from the reflection r = u − 2n(n·u) of the unit
eye position u about the eye normal n, REFLECTION_MAP r, NORMAL_MAP n (n as lighting gets
it: not renormalized unless GL_NORMALIZE, as Mesa's fixed-function vertex program).
Errors as Mesa 22.3: SPHERE_MAP for R or Q, the map modes for Q, an unknown coordinate or
name are GL_INVALID_ENUM.
"""

from __future__ import annotations

import numpy as np

from phong.gl import _constants as C
from phong.gl import _convert as cv
from phong.gl._errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, Fail, enum_arg

COORDS = (C.GL_S, C.GL_T, C.GL_R, C.GL_Q)
ENABLES = (C.GL_TEXTURE_GEN_S, C.GL_TEXTURE_GEN_T, C.GL_TEXTURE_GEN_R, C.GL_TEXTURE_GEN_Q)
_MODES = {C.GL_S: (C.GL_OBJECT_LINEAR, C.GL_EYE_LINEAR, C.GL_SPHERE_MAP, C.GL_NORMAL_MAP,
                   C.GL_REFLECTION_MAP),
          C.GL_T: (C.GL_OBJECT_LINEAR, C.GL_EYE_LINEAR, C.GL_SPHERE_MAP, C.GL_NORMAL_MAP,
                   C.GL_REFLECTION_MAP),
          C.GL_R: (C.GL_OBJECT_LINEAR, C.GL_EYE_LINEAR, C.GL_NORMAL_MAP, C.GL_REFLECTION_MAP),
          C.GL_Q: (C.GL_OBJECT_LINEAR, C.GL_EYE_LINEAR)}


class TexGenState:
    """Per coordinate (s, t, r, q): the mode and the object and eye planes (Table 6.16)."""

    def __init__(self) -> None:
        self.mode = dict.fromkeys(COORDS, C.GL_EYE_LINEAR)
        unit = {C.GL_S: (1.0, 0.0, 0.0, 0.0), C.GL_T: (0.0, 1.0, 0.0, 0.0),
                C.GL_R: (0.0, 0.0, 0.0, 0.0), C.GL_Q: (0.0, 0.0, 0.0, 0.0)}
        self.object_plane = {c: np.array(p, np.float32) for c, p in unit.items()}
        self.eye_plane = {c: np.array(p, np.float32) for c, p in unit.items()}


def state(ctx) -> TexGenState:
    st = getattr(ctx, "_texgen", None)
    if st is None:
        st = ctx._texgen = TexGenState()
    return st


def _coord_unit(ctx) -> None:
    from phong.gl import _multitex

    if not _multitex.coord_unit(ctx):   # no texgen beyond the coordinate units (Mesa)
        raise Fail(GL_INVALID_OPERATION)


def _tex_gen(ctx, coord, pname, values: np.ndarray) -> None:
    _coord_unit(ctx)
    coord = enum_arg(coord, COORDS)
    pname = enum_arg(pname, (C.GL_TEXTURE_GEN_MODE, C.GL_OBJECT_PLANE, C.GL_EYE_PLANE))
    st = state(ctx)
    if pname == C.GL_TEXTURE_GEN_MODE:
        st.mode[coord] = enum_arg(values[0], _MODES[coord])
    elif pname == C.GL_OBJECT_PLANE:
        st.object_plane[coord] = np.asarray(values[:4], np.float32)
    else:   # the eye plane through M⁻¹ of the current modelview (§2.11.4)
        m = ctx.stacks[C.GL_MODELVIEW][-1]
        with np.errstate(all="ignore"):
            try:
                inv = np.linalg.inv(m)
            except np.linalg.LinAlgError:
                inv = np.zeros((4, 4))
        st.eye_plane[coord] = (np.asarray(values[:4], np.float64) @ inv).astype(np.float32)


def _scalar(param) -> np.ndarray:
    return np.array([float(param), 0.0, 0.0, 0.0])


def _vector(params) -> np.ndarray:
    a = cv.as_array(params, np.float64).reshape(-1)
    return a if a.size >= 4 else np.concatenate([a, np.zeros(4 - a.size)])


def glTexGeni(ctx, coord, pname, param):
    if int(pname) != C.GL_TEXTURE_GEN_MODE:
        raise Fail(GL_INVALID_ENUM)
    _tex_gen(ctx, coord, pname, _scalar(param))


def _renamed(impl, name: str):
    def f(ctx, *args):
        return impl(ctx, *args)
    f.__name__ = f.__qualname__ = name
    return f


glTexGenf = _renamed(glTexGeni, "glTexGenf")
glTexGend = _renamed(glTexGeni, "glTexGend")


def glTexGeniv(ctx, coord, pname, params):
    _tex_gen(ctx, coord, pname, _vector(params))


def glTexGenfv(ctx, coord, pname, params):
    _tex_gen(ctx, coord, pname, _vector(params))


glTexGendv = _renamed(glTexGenfv, "glTexGendv")


def _get(ctx, coord, pname):
    _coord_unit(ctx)
    coord = enum_arg(coord, COORDS)
    pname = enum_arg(pname, (C.GL_TEXTURE_GEN_MODE, C.GL_OBJECT_PLANE, C.GL_EYE_PLANE))
    st = state(ctx)
    if pname == C.GL_TEXTURE_GEN_MODE:
        return np.array([st.mode[coord]], np.float64)
    return (st.object_plane if pname == C.GL_OBJECT_PLANE else st.eye_plane)[coord]


def glGetTexGenfv(ctx, coord, pname, params=None):
    v = np.asarray(_get(ctx, coord, pname), np.float32)
    return v[0] if v.size == 1 else v


def glGetTexGendv(ctx, coord, pname, params=None):
    v = np.asarray(_get(ctx, coord, pname), np.float64)
    return v[0] if v.size == 1 else v


def glGetTexGeniv(ctx, coord, pname, params=None):
    v = np.trunc(np.asarray(_get(ctx, coord, pname), np.float64)).astype(np.int32)  # (GLint)
    return v[0] if v.size == 1 else v


COMMANDS = (glTexGeni, glTexGeniv, glTexGenfv, glGetTexGenfv, glGetTexGendv, glGetTexGeniv)
NAMES = {"glTexGeni": glTexGeni, "glTexGenf": glTexGenf, "glTexGend": glTexGend,
         "glTexGeniv": glTexGeniv, "glTexGenfv": glTexGenfv, "glTexGendv": glTexGendv,
         "glGetTexGenfv": glGetTexGenfv, "glGetTexGendv": glGetTexGendv,
         "glGetTexGeniv": glGetTexGeniv}


def enabled(ctx, view=None) -> bool:
    """Some coordinate is generated (on the active unit, or the unit of ``view``, a
    phong.gl._multitex.UnitView)."""
    caps = ctx.caps if view is None else view.caps
    return any(caps[e] for e in ENABLES)


def generate(ctx, tc: np.ndarray, obj, eye, normals, view=None) -> np.ndarray:
    """tc (N, 4) with every enabled coordinate replaced by its generated value (before
    the texture matrix, §2.11.4); obj / eye (N, 4) positions, normals (N, 3) object
    normals; ``view``: the unit's enables and planes (else the active unit's)."""
    st = state(ctx) if view is None else (view.texgen or TexGenState())
    caps = ctx.caps if view is None else view.caps
    tc = np.array(tc, np.float64)
    n_eye = r = None
    for k, (coord, cap) in enumerate(zip(COORDS, ENABLES, strict=True)):
        if not caps[cap]:
            continue
        mode = st.mode[coord]
        if mode == C.GL_OBJECT_LINEAR:
            tc[:, k] = np.asarray(obj, np.float64) @ st.object_plane[coord].astype(np.float64)
            continue
        if mode == C.GL_EYE_LINEAR:
            tc[:, k] = np.asarray(eye, np.float64) @ st.eye_plane[coord].astype(np.float64)
            continue
        if n_eye is None:
            n_eye = np.asarray(ctx._eye_normals(np.asarray(normals, np.float64)), np.float64)
            u = np.asarray(eye, np.float64)[:, :3]
            ul = np.sqrt(np.sum(u * u, axis=1, keepdims=True))
            u = u / np.where(ul > 0, ul, 1.0)
            r = u - 2.0 * n_eye * np.sum(n_eye * u, axis=1, keepdims=True)
        if mode == C.GL_NORMAL_MAP:
            tc[:, k] = n_eye[:, k]
        elif mode == C.GL_REFLECTION_MAP:
            tc[:, k] = r[:, k]
        else:   # SPHERE_MAP: r / m + 1/2, m = 2·|(r_x, r_y, r_z + 1)|
            m = 2.0 * np.sqrt(r[:, 0] ** 2 + r[:, 1] ** 2 + (r[:, 2] + 1.0) ** 2)
            with np.errstate(all="ignore"):
                tc[:, k] = r[:, k] / m + 0.5
    return tc
