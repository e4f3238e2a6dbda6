"""OpenGL 2.1 fixed-function API with PyOpenGL's names: ``from phong.gl.GL import *``.

Every entry point runs on the current :class:`phong.gl.Context`. Semantics:
GL 2.1 and ``docs/GL-SEMANTICS.md`` (measured on Mesa 22.3.6 llvmpipe); where
Mesa departs from the spec, phong follows Mesa (noted at the function).

Errors: a failing call sets the GL error flag and changes no state. With
``phong.gl.ERROR_CHECKING`` on (the default), the flag is read after every call
as PyOpenGL does — except between glBegin and glEnd, where PyOpenGL suspends
checking, so an error there is raised by glEnd — and :class:`GLError` is raised.

Not drawn: points and lines (accepted, recorded, nothing rasterized), textures (objects,
images, parameters and environment are state: phong.gl._texture). Fog, scissor, alpha test, stencil, blending and
logic ops: phong.gl._fragment (state) and the fragment stage's ordered path.

Mesa 22.3.6 llvmpipe behaviours reproduced (each measured against PyOpenGL + EGL):

- NaN passes the range checks of glLight / glMaterial (stored, drawn as Mesa draws it);
  non-finite values never interrupt the GL (GL 2.1 §2.1.1).
- Failing queries return PyOpenGL's values (0, or a zeroed array of the pname's size).
- Integer queries: colours as (GLint)(2147483647·f); light positions, directions
  and cutoffs truncated; shininess and colour indexes rounded.
- GL_MAX_PROJECTION_STACK_DEPTH is 32 (GL's minimum is 2).
- GL_QUADS split (0,1,2), (0,2,3) — but (0,1,3), (1,2,3) for a primitive with a
  vertex outside the view volume (llvmpipe's clipping path); see Context._split_quads.
- Shininess 0: factor 1 wherever n·L > 0 only in Mesa's all-shininess-zero case,
  else max(n·h, 0)^0 with 0^0 = 0; see Context._mesa_shininess.

Where Mesa departs from the spec and phong does not (docs/GL-SEMANTICS.md §9, "Where
phong deliberately differs from Mesa"): glLightf/i, glLightModelf/i and glMaterialf/i
with a vector pname are GL_INVALID_ENUM (§2.14.2), among others.
"""

from __future__ import annotations

import ctypes
import math
import struct
import weakref
from collections.abc import Callable

import numpy as np

import phong.gl as _pkg
from phong.gl import (
    _accum,
    _arrays,
    _bitmaps,
    _buffers,
    _clipplanes,
    _compressed,
    _context,
    _drawpixels,
    _eval,
    _fastdraw,
    _feedback,
    _fragment,
    _lines,
    _missing,
    _multitex,
    _nullfns,
    _offset,
    _pixels,
    _points,
    _raster_pos,
    _select,
    _texture,
)
from phong.gl import _convert as cv
from phong.gl import _mesa_matrix as _mm
from phong.gl._constants import *
from phong.gl._constants import Constant  # noqa: F401  (re-exported)
from phong.gl._context import LIGHTS, MAX_LIGHTS, MAX_LIST_NESTING, PRIMITIVE_MODES, STACK_DEPTHS
from phong.gl._errors import (  # noqa: F401  (Error, GLerror re-exported)
    GL_INVALID_ENUM,
    GL_INVALID_OPERATION,
    GL_INVALID_VALUE,
    GL_STACK_OVERFLOW,
    GL_STACK_UNDERFLOW,
    Error,
    Fail,
    GLError,
    GLerror,
    NullFunctionError,
    enum_arg,
)

# ctypes types under PyOpenGL's names (programs build parameter arrays with them).
GLboolean = ctypes.c_ubyte
GLenum = ctypes.c_uint
GLbitfield = ctypes.c_uint
GLbyte = ctypes.c_byte
GLubyte = ctypes.c_ubyte
GLshort = ctypes.c_short
GLushort = ctypes.c_ushort
GLint = ctypes.c_int
GLuint = ctypes.c_uint
GLsizei = ctypes.c_int
GLfloat = ctypes.c_float
GLclampf = ctypes.c_float
GLdouble = ctypes.c_double
GLclampd = ctypes.c_double
GLvoid = None
GLfloat_2, GLfloat_3, GLfloat_4 = GLfloat * 2, GLfloat * 3, GLfloat * 4
GLdouble_2, GLdouble_3, GLdouble_4 = GLdouble * 2, GLdouble * 3, GLdouble * 4
GLint_2, GLint_3, GLint_4 = GLint * 2, GLint * 3, GLint * 4

_F32 = np.float32

# ---------------------------------------------------------------------------
# Dispatch: every entry point goes through _command.


def _ctx() -> _context.Context:
    c = _context._current
    return c if c is not None else _context.current()


def _snapshot(a):
    """Arguments as a display list keeps them (arrays copied at compile time)."""
    if isinstance(a, (int, float, str, bytes, type(None))):
        return a
    if isinstance(a, np.ndarray):
        return a.copy()
    if isinstance(a, ctypes.Array):
        return np.ctypeslib.as_array(a).copy()
    if isinstance(a, (list, tuple)):
        try:
            return np.array(a)
        except (ValueError, TypeError):
            return tuple(_snapshot(x) for x in a)
    return a


def _run(ctx, impl, begin_ok: bool, args, kwargs=None):
    """Execute one command: GL_INVALID_OPERATION between glBegin/glEnd unless allowed.

    A failing command returns what PyOpenGL returns for it (``_ON_FAIL``: 0 for
    glIsEnabled, a zeroed array of the pname's size for the glGet* queries), else None.
    """
    try:
        if ctx.begin_mode is not None and not begin_ok:
            raise Fail(GL_INVALID_OPERATION)
        if impl not in _NO_FLUSH:
            _arrays.flush_vertices(ctx)
            ctx.draw_epoch += 1  # Mesa flushes its immediate-mode primitive here
        if impl in _FLUSH_CURRENT:
            _arrays.flush_current(ctx)
        return impl(ctx, *args, **(kwargs or {}))
    except Fail as e:
        ctx.set_error(e.code)
        on_fail = _ON_FAIL.get(impl)
        return None if on_fail is None else on_fail(ctx, *args)


def _check(ctx, api, args, result):
    if ctx.error and not ctx.check_suspended and _pkg.ERROR_CHECKING:
        err, ctx.error = ctx.error, 0
        # GLError.result is the C function's return value: glIsEnabled's GLboolean, and
        # None for the queries whose value PyOpenGL returns through an output array.
        c_result = result if api.__wrapped_impl__ in _SCALAR_RESULT else None
        raise GLError(err, c_result, cArguments=args, baseOperation=api, pyArgs=args,
                      cArgs=args)
    return result


# impl -> the value a failing call returns (filled in beside the queries below).
_ON_FAIL: dict = {}
# impl -> a check of the arguments' Python types, run first (PyOpenGL's conversion).
_PRE: dict = {}
_SCALAR_RESULT: set = set()


def _command(begin_ok: bool = False, compiled: bool = True,
             record: Callable | None = None) -> Callable:
    """Make ``impl(ctx, *args)`` the GL entry point ``name(*args)``.

    ``begin_ok``: legal between glBegin and glEnd. ``compiled``: recorded into a
    display list under glNewList (else executed immediately, as GL does for
    queries and client state). ``record(ctx, *args)`` builds the recorded
    (impl, begin_ok, args) — glDrawArrays dereferences its arrays there.
    """

    def deco(impl):
        def api(*args, **kwargs):
            ctx = _context._current or _context.current()
            pre = _PRE.get(impl)
            if pre is not None:
                pre(*args)  # PyOpenGL converts the arguments before any GL rule applies
            if compiled and ctx.list_compiling is not None:
                try:
                    rec = record(ctx, *args) if record else (impl, begin_ok,
                                                             tuple(_snapshot(a) for a in args))
                except Fail as e:
                    ctx.set_error(e.code)
                    return _check(ctx, api, args, None)
                if rec is not None:
                    ctx.list_buffer.append(rec)
                if ctx.list_mode == GL_COMPILE:
                    return _check(ctx, api, args, None)
                if rec is not None:
                    impl_, ok_, args_ = rec
                    return _check(ctx, api, args, _run(ctx, impl_, ok_, args_))
            return _check(ctx, api, args, _run(ctx, impl, begin_ok, args, kwargs))

        api.__name__ = api.__qualname__ = impl.__name__
        api.__doc__ = impl.__doc__
        api.__wrapped_impl__ = impl
        return api

    return deco


_enum = enum_arg  # phong.gl._errors


def _vals(params, n: int) -> np.ndarray:
    a = cv.as_array(params, np.float64)
    if a.size < n:
        raise ValueError(f"expected at least {n} values; got {a.size}: {params!r}")
    return a[:n]


def _ivals(params, n: int) -> np.ndarray:
    a = cv.as_array(params, np.float64)
    if a.size < n:
        raise ValueError(f"expected at least {n} values; got {a.size}: {params!r}")
    return a[:n]


# ---------------------------------------------------------------------------
# Errors and strings.


@_command(begin_ok=True, compiled=False)
def glGetError(ctx):
    """Return and clear the error flag. Between glBegin and glEnd: GL_INVALID_OPERATION, returns 0."""
    if ctx.begin_mode is not None:
        ctx.set_error(GL_INVALID_OPERATION)
        return 0
    err, ctx.error = ctx.error, 0
    return int(err)  # PyOpenGL returns a plain int

_STRINGS = {
    GL_VENDOR: b"phong",
    GL_RENDERER: b"phong fixed-function (headless, NumPy/Numba)",
    GL_VERSION: b"2.1 phong 0.1.0",
    GL_EXTENSIONS: b"GL_WIN_phong_shading GL_EXT_separate_specular_color GL_EXT_rescale_normal",
    GL_SHADING_LANGUAGE_VERSION: b"",
}


@_command(compiled=False)
def glGetString(ctx, name):
    """GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS as bytes (as PyOpenGL returns)."""
    return _STRINGS[_enum(name, _STRINGS)]


# ---------------------------------------------------------------------------
# Capabilities.


def _set_cap(ctx, cap, value: bool) -> None:
    try:
        cap = int(cap)
    except (TypeError, ValueError):
        raise Fail(GL_INVALID_ENUM) from None
    if cap in ctx.caps:
        if cap in _multitex.UNIT_CAPS and not _multitex.cap_allowed(ctx, cap):
            return   # a texture target on a unit beyond the fixed-function ones (Mesa)
        was = ctx.caps[cap]
        ctx.caps[cap] = value
        if value:
            _missing.enabled(cap)  # warns once if phong does not apply it
        if cap == GL_COLOR_MATERIAL and value and not was:
            ctx.apply_color_material(ctx.current_color)
        if cap == GL_LIGHTING or cap in LIGHTS:
            pass  # lighting is evaluated at submission; nothing queued depends on it
        return
    if cap in ctx.client_caps:  # Mesa's compatibility profile accepts these here too
        ctx.client_caps[cap] = value
        return
    raise Fail(GL_INVALID_ENUM)


@_command()
def glEnable(ctx, cap):
    _set_cap(ctx, cap, True)


@_command()
def glDisable(ctx, cap):
    _set_cap(ctx, cap, False)


@_command(compiled=False)
def glIsEnabled(ctx, cap):
    """1 or 0 (PyOpenGL returns a GLboolean as int)."""
    try:
        cap = int(cap)
    except (TypeError, ValueError):
        raise Fail(GL_INVALID_ENUM) from None
    if cap in ctx.caps:
        _multitex.check_query(ctx, cap)
        return int(ctx.caps[cap])
    if cap in ctx.client_caps:
        return int(ctx.client_caps[cap])
    raise Fail(GL_INVALID_ENUM)


_ON_FAIL[glIsEnabled.__wrapped_impl__] = lambda ctx, *args: 0  # PyOpenGL: GL_FALSE
_SCALAR_RESULT.add(glIsEnabled.__wrapped_impl__)


@_command(begin_ok=True, compiled=False)
def glEnableClientState(ctx, cap):
    ctx.client_caps[_enum(cap, ctx.client_caps)] = True


@_command(begin_ok=True, compiled=False)
def glDisableClientState(ctx, cap):
    ctx.client_caps[_enum(cap, ctx.client_caps)] = False


# ---------------------------------------------------------------------------
# Lights (GL 2.1 §2.14.1, Table 2.10).

_LIGHT_COLORS = {GL_AMBIENT: "ambient", GL_DIFFUSE: "diffuse", GL_SPECULAR: "specular"}
_LIGHT_SCALARS = {GL_SPOT_EXPONENT: "spot_exponent", GL_SPOT_CUTOFF: "spot_cutoff",
                  GL_CONSTANT_ATTENUATION: "constant", GL_LINEAR_ATTENUATION: "linear",
                  GL_QUADRATIC_ATTENUATION: "quadratic"}
_LIGHT_PNAMES = {**dict.fromkeys(_LIGHT_COLORS, 4), GL_POSITION: 4, GL_SPOT_DIRECTION: 3,
                 **dict.fromkeys(_LIGHT_SCALARS, 1)}


def _light_index(light) -> int:
    try:
        i = int(light) - GL_LIGHT0
    except (TypeError, ValueError):
        raise Fail(GL_INVALID_ENUM) from None
    if not 0 <= i < MAX_LIGHTS:
        raise Fail(GL_INVALID_ENUM)
    return i


def _light(ctx, light, pname, v: np.ndarray, integer: bool) -> None:
    """Set one light parameter from values v (already at least the pname's count)."""
    ls = ctx.lights[_light_index(light)]
    pname = _enum(pname, _LIGHT_PNAMES)
    if pname in _LIGHT_COLORS:
        c = cv.signed_to_float(v[:4], 32) if integer else v[:4]
        setattr(ls, _LIGHT_COLORS[pname], np.asarray(c, dtype=_F32))
    elif pname == GL_POSITION:
        # Captured in eye space at the call: the full modelview (docs/GL-SEMANTICS.md §3).
        # Non-finite input gives NaN / inf as Mesa's product does (§2.1.1: no error).
        with np.errstate(invalid="ignore", over="ignore"):
            ls.position = (ctx.modelview @ v[:4]).astype(_F32)
    elif pname == GL_SPOT_DIRECTION:
        with np.errstate(invalid="ignore", over="ignore"):
            ls.spot_direction = (ctx.modelview[:3, :3] @ v[:3]).astype(_F32)
    else:
        x = float(_F32(v[0]))
        # Mesa's range checks, written as comparisons that a NaN passes: NaN is stored
        # (the spec leaves it undefined; docs/GL-SEMANTICS.md §10).
        if pname == GL_SPOT_EXPONENT and (x < 0.0 or x > 128.0):
            raise Fail(GL_INVALID_VALUE)
        if pname == GL_SPOT_CUTOFF and (x < 0.0 or x > 90.0) and x != 180.0:
            raise Fail(GL_INVALID_VALUE)
        if pname in (GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION,
                     GL_QUADRATIC_ATTENUATION) and x < 0.0:
            raise Fail(GL_INVALID_VALUE)
        setattr(ls, _LIGHT_SCALARS[pname], _F32(x))
    ls._light = None


def _scalar(param, position: int, pname, counts: dict) -> np.ndarray:
    """The one value of a non-vector form (glLightf, glMaterialf, glLightModelf ...).

    GL 2.1 §2.14.2: these forms take single-valued pnames only, so a vector pname
    is GL_INVALID_ENUM (Mesa's glLightf / glLightModelf accept it as (param, 0, 0, 0)
    and its glMaterialf reads three uninitialised values: docs/GL-SEMANTICS.md §9).
    """
    x = cv.number(param, position)
    try:
        n = counts.get(int(pname))
    except (TypeError, ValueError):
        n = None
    if n is not None and n > 1:
        raise Fail(GL_INVALID_ENUM)
    return np.array([x])


@_command()
def glLightf(ctx, light, pname, param):
    _light(ctx, light, pname, _scalar(param, 3, pname, _LIGHT_PNAMES), False)


@_command()
def glLighti(ctx, light, pname, param):
    _light(ctx, light, pname, _scalar(cv.integer(param, 3), 3, pname, _LIGHT_PNAMES), True)


@_command()
def glLightfv(ctx, light, pname, params):
    _light(ctx, light, pname, _light_params(light, pname, params), False)


@_command()
def glLightiv(ctx, light, pname, params):
    _light(ctx, light, pname, _light_params(light, pname, params), True)


def _light_params(light, pname, params) -> np.ndarray:
    cv.check_elements(params) if isinstance(params, (list, tuple)) else None  # PyOpenGL converts first
    _light_index(light)
    n = _LIGHT_PNAMES.get(int(pname) if isinstance(pname, (int, np.integer)) else -1)
    if n is None:
        raise Fail(GL_INVALID_ENUM)
    return _vals(params, n)


glLight = glLightfv


def _get_light(ctx, light, pname, integer: bool):
    ls = ctx.lights[_light_index(light)]
    pname = _enum(pname, _LIGHT_PNAMES)
    if pname in _LIGHT_COLORS:
        v = getattr(ls, _LIGHT_COLORS[pname])
        return cv.float_to_int(v) if integer else v.copy()
    if pname == GL_POSITION:
        v = ls.position
    elif pname == GL_SPOT_DIRECTION:
        v = ls.spot_direction
    else:
        v = np.array([getattr(ls, _LIGHT_SCALARS[pname])], dtype=_F32)
    return cv.result(cv.trunc_int(v) if integer else v.copy())


# The size PyOpenGL gives the output array of a lighting pname (its glGet size table):
# what a failing glGetLight / glGetMaterial / glGet returns, zeroed.
_PNAME_SIZES = {GL_AMBIENT: 4, GL_DIFFUSE: 4, GL_SPECULAR: 4, GL_EMISSION: 4, GL_POSITION: 4,
                GL_AMBIENT_AND_DIFFUSE: 4, GL_SPOT_DIRECTION: 3, GL_COLOR_INDEXES: 3,
                GL_SPOT_EXPONENT: 1, GL_SPOT_CUTOFF: 1, GL_CONSTANT_ATTENUATION: 1,
                GL_LINEAR_ATTENUATION: 1, GL_QUADRATIC_ATTENUATION: 1, GL_SHININESS: 1}


def _zeros(size, dtype):
    """PyOpenGL's output array for a failed query, zeroed; None for a pname it has no size for."""
    if size is None:
        return None
    return cv.result(np.zeros(size, dtype=dtype))


def _pname_size(pname):
    try:
        return _PNAME_SIZES.get(int(pname))
    except (TypeError, ValueError):
        return None


@_command(compiled=False)
def glGetLightfv(ctx, light, pname, params=None):
    """The light's value (eye space for position and spot direction), float32."""
    return _get_light(ctx, light, pname, False)


@_command(compiled=False)
def glGetLightiv(ctx, light, pname, params=None):
    """Colours mapped to the int range (Mesa's FLOAT_TO_INT); others truncated (measured)."""
    return _get_light(ctx, light, pname, True)


_ON_FAIL[glGetLightfv.__wrapped_impl__] = lambda ctx, light, pname, params=None: _zeros(
    _pname_size(pname), np.float32)
_ON_FAIL[glGetLightiv.__wrapped_impl__] = lambda ctx, light, pname, params=None: _zeros(
    _pname_size(pname), np.int32)


# ---------------------------------------------------------------------------
# Materials (GL 2.1 §2.14.2, Table 2.11).

_FACES = {GL_FRONT: ("front",), GL_BACK: ("back",), GL_FRONT_AND_BACK: ("front", "back")}
_MAT_COLORS = {GL_AMBIENT: ("ambient",), GL_DIFFUSE: ("diffuse",),
               GL_SPECULAR: ("specular",), GL_EMISSION: ("emission",),
               GL_AMBIENT_AND_DIFFUSE: ("ambient", "diffuse")}
_MAT_PNAMES = {**dict.fromkeys(_MAT_COLORS, 4), GL_SHININESS: 1, GL_COLOR_INDEXES: 3}
_CM_BITS = {GL_AMBIENT: ("ambient",), GL_DIFFUSE: ("diffuse",), GL_SPECULAR: ("specular",),
            GL_EMISSION: ("emission",), GL_AMBIENT_AND_DIFFUSE: ("ambient", "diffuse")}


def _material(ctx, face, pname, v: np.ndarray, integer: bool) -> None:
    faces = _FACES[_enum(face, _FACES)]
    pname = _enum(pname, _MAT_PNAMES)
    if v.size < _MAT_PNAMES[pname]:
        raise Fail(GL_INVALID_ENUM)  # a vector pname through the scalar entry point
    s = float(_F32(v[0]))
    if pname == GL_SHININESS and (s < 0.0 or s > 128.0):  # Mesa's check: NaN is stored
        raise Fail(GL_INVALID_VALUE)
    tracked_fields, tracked_faces = ctx._tracked()
    begin = ctx.begin_mode is not None
    fields = _MAT_COLORS.get(pname, ("shininess" if pname == GL_SHININESS else "indexes",))
    attrs = {(name, f) for name in faces for f in fields
             if not (f in tracked_fields and any(getattr(ctx, name) is t for t in tracked_faces))}
    # Mesa's vbo: a material attribute new to the vertex format flushes the vertices
    # so far (mid-primitive: splits the draw; outside glBegin/glEnd: ends the draw).
    if ctx.activate_attributes(attrs):
        if begin and ctx._v:
            ctx._quad_splits.append(len(ctx._v))
        elif not begin:
            ctx.draw_epoch += 1
            ctx.activate_attributes(attrs)
    if begin and ctx._mat_at_begin is None:
        ctx._mat_at_begin = {"front": ctx.front.copy(), "back": ctx.back.copy()}
    for name in faces:
        st = getattr(ctx, name)
        if pname in _MAT_COLORS:
            c = np.asarray(cv.signed_to_float(v[:4], 32) if integer else v[:4], dtype=_F32)
            for f in _MAT_COLORS[pname]:
                # Mesa ignores glMaterial for parameters glColorMaterial tracks.
                if f in tracked_fields and any(st is t for t in tracked_faces):
                    continue
                setattr(st, f, c.copy())
        elif pname == GL_SHININESS:
            st.shininess = _F32(v[0])
        else:
            st.color_indexes = np.asarray(v[:3], dtype=_F32)
    ctx.materials_changed()
    if begin:
        ctx._mat_events.append((len(ctx._v), {"front": ctx.front.copy(),
                                              "back": ctx.back.copy()},
                                pname == GL_SHININESS and faces or ()))


@_command(begin_ok=True)
def glMaterialf(ctx, face, pname, param):
    _material(ctx, face, pname, _scalar(param, 3, pname, _MAT_PNAMES), False)


@_command(begin_ok=True)
def glMateriali(ctx, face, pname, param):
    _material(ctx, face, pname, _scalar(cv.integer(param, 3), 3, pname, _MAT_PNAMES), True)


@_command(begin_ok=True)
def glMaterialfv(ctx, face, pname, params):
    _material(ctx, face, pname, _mat_params(pname, params), False)


@_command(begin_ok=True)
def glMaterialiv(ctx, face, pname, params):
    _material(ctx, face, pname, _mat_params(pname, params), True)


def _mat_params(pname, params) -> np.ndarray:
    cv.check_elements(params) if isinstance(params, (list, tuple)) else None  # PyOpenGL converts first
    n = _MAT_PNAMES.get(int(pname) if isinstance(pname, (int, np.integer)) else -1)
    if n is None:
        raise Fail(GL_INVALID_ENUM)
    return _vals(params, n)


def glMaterial(face, pname, *args):
    """PyOpenGL's dispatcher: one argument → glMaterialfv, else glMaterialf."""
    if len(args) == 1 and not isinstance(args[0], (int, float, np.number)):
        return glMaterialfv(face, pname, args[0])
    return glMaterialf(face, pname, *args)


def _get_material(ctx, face, pname, integer: bool):
    face = _enum(face, (GL_FRONT, GL_BACK))
    pname = _enum(pname, (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS,
                          GL_COLOR_INDEXES))
    st = ctx.front if face == GL_FRONT else ctx.back
    if pname == GL_SHININESS:
        v = np.array([st.shininess], dtype=_F32)
        return cv.result(cv.iround(v) if integer else v)
    if pname == GL_COLOR_INDEXES:
        return cv.iround(st.color_indexes) if integer else st.color_indexes.copy()
    v = getattr(st, _MAT_COLORS[pname][0])
    return cv.float_to_int(v) if integer else v.copy()


@_command(compiled=False)
def glGetMaterialfv(ctx, face, pname, params=None):
    return _get_material(ctx, face, pname, False)


@_command(compiled=False)
def glGetMaterialiv(ctx, face, pname, params=None):
    return _get_material(ctx, face, pname, True)


_ON_FAIL[glGetMaterialfv.__wrapped_impl__] = lambda ctx, face, pname, params=None: _zeros(
    _pname_size(pname), np.float32)
_ON_FAIL[glGetMaterialiv.__wrapped_impl__] = lambda ctx, face, pname, params=None: _zeros(
    _pname_size(pname), np.int32)


@_command()
def glColorMaterial(ctx, face, mode):
    face = _enum(face, _FACES)
    mode = _enum(mode, _CM_BITS)
    ctx.cm_face, ctx.cm_mode = face, mode
    if ctx.caps[GL_COLOR_MATERIAL]:
        ctx.apply_color_material(ctx.current_color)


# ---------------------------------------------------------------------------
# Light model.

_LM_PNAMES = {GL_LIGHT_MODEL_AMBIENT: 4, GL_LIGHT_MODEL_LOCAL_VIEWER: 1,
              GL_LIGHT_MODEL_TWO_SIDE: 1, GL_LIGHT_MODEL_COLOR_CONTROL: 1}


def _light_model(ctx, pname, v: np.ndarray, integer: bool) -> None:
    pname = _enum(pname, _LM_PNAMES)
    if pname == GL_LIGHT_MODEL_AMBIENT:
        c = cv.signed_to_float(v[:4], 32) if integer else v[:4]
        ctx.lm_ambient = np.asarray(c, dtype=_F32)
    elif pname == GL_LIGHT_MODEL_LOCAL_VIEWER:
        ctx.lm_local_viewer = bool(v[0] != 0)
    elif pname == GL_LIGHT_MODEL_TWO_SIDE:
        ctx.lm_two_side = bool(v[0] != 0)
    else:
        mode = _enum(int(v[0]), (GL_SINGLE_COLOR, GL_SEPARATE_SPECULAR_COLOR))
        ctx.lm_color_control = GL_SINGLE_COLOR if mode == GL_SINGLE_COLOR \
            else GL_SEPARATE_SPECULAR_COLOR


def _lm_params(pname, params) -> np.ndarray:
    cv.check_elements(params) if isinstance(params, (list, tuple)) else None  # PyOpenGL converts first
    n = _LM_PNAMES.get(int(pname) if isinstance(pname, (int, np.integer)) else -1)
    if n is None:
        raise Fail(GL_INVALID_ENUM)
    return _vals(params, n)


@_command()
def glLightModelf(ctx, pname, param):
    _light_model(ctx, pname, _scalar(param, 2, pname, _LM_PNAMES), False)


@_command()
def glLightModeli(ctx, pname, param):
    _light_model(ctx, pname, _scalar(cv.integer(param, 2), 2, pname, _LM_PNAMES), True)


@_command()
def glLightModelfv(ctx, pname, params):
    _light_model(ctx, pname, _lm_params(pname, params), False)


@_command()
def glLightModeliv(ctx, pname, params):
    _light_model(ctx, pname, _lm_params(pname, params), True)


def _pre_scalar(position: int, integer: bool = False):
    def check(*args):
        if len(args) >= position:
            (cv.integer if integer else cv.number)(args[position - 1], position)
    return check


def _pre_vector(integer: bool):
    def check(*args):
        params = args[-1] if args else None
        if isinstance(params, (list, tuple)):
            cv.check_elements(params, integer)
    return check


for _api, _pre in ((glLightf, _pre_scalar(3)), (glLighti, _pre_scalar(3, True)),
                   (glMaterialf, _pre_scalar(3)), (glMateriali, _pre_scalar(3, True)),
                   (glLightModelf, _pre_scalar(2)), (glLightModeli, _pre_scalar(2, True)),
                   (glLightfv, _pre_vector(False)), (glLightiv, _pre_vector(True)),
                   (glMaterialfv, _pre_vector(False)), (glMaterialiv, _pre_vector(True)),
                   (glLightModelfv, _pre_vector(False)), (glLightModeliv, _pre_vector(True))):
    _PRE[_api.__wrapped_impl__] = _pre


# ---------------------------------------------------------------------------
# Shading, facing, culling, depth, colour state.


@_command()
def glShadeModel(ctx, mode):
    """GL_FLAT, GL_SMOOTH, or GL_PHONG_WIN (GL_WIN_phong_shading: per-pixel lighting)."""
    ctx.shade_model = _enum(mode, (GL_FLAT, GL_SMOOTH, GL_PHONG_WIN))


@_command()
def glFrontFace(ctx, mode):
    ctx.front_face = _enum(mode, (GL_CW, GL_CCW))


@_command()
def glCullFace(ctx, mode):
    ctx.cull_face_mode = _enum(mode, (GL_FRONT, GL_BACK, GL_FRONT_AND_BACK))


@_command()
def glDepthFunc(ctx, func):
    ctx.depth_func = _enum(func, range(GL_NEVER, GL_ALWAYS + 1))


@_command()
def glDepthMask(ctx, flag):
    ctx.depth_mask = bool(flag)


@_command()
def glColorMask(ctx, red, green, blue, alpha):
    ctx.color_mask = (bool(red), bool(green), bool(blue), bool(alpha))


@_command()
def glClearColor(ctx, red, green, blue, alpha):
    ctx.clear_color = np.array([red, green, blue, alpha], dtype=_F32)


@_command()
def glClearDepth(ctx, depth):
    ctx.clear_depth = min(max(float(depth), 0.0), 1.0)


glClearDepthf = glClearDepth

_CLEAR_BITS = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT


@_command()
def glClear(ctx, mask):
    mask = int(mask)
    if mask & ~_CLEAR_BITS:
        raise Fail(GL_INVALID_VALUE)
    ctx.clear(bool(mask & GL_COLOR_BUFFER_BIT), bool(mask & GL_DEPTH_BUFFER_BIT),
              bool(mask & GL_STENCIL_BUFFER_BIT), bool(mask & GL_ACCUM_BUFFER_BIT))


@_command()
def glViewport(ctx, x, y, width, height):
    x, y, w, h = int(x), int(y), int(width), int(height)
    if w < 0 or h < 0:
        raise Fail(GL_INVALID_VALUE)
    ctx.viewport = (x, y, min(w, 16384), min(h, 16384))


@_command()
def glDepthRange(ctx, near, far):
    ctx.depth_range = (min(max(float(near), 0.0), 1.0), min(max(float(far), 0.0), 1.0))


glDepthRangef = glDepthRange


@_command(compiled=False)
def glFlush(ctx):
    ctx.flush()


@_command(compiled=False)
def glFinish(ctx):
    ctx.flush()


# Recorded state with no effect on phong's output.
def _recorder(name: str, key, nargs: int | None = None):
    def impl(ctx, *args):
        ctx.misc[key] = args
    impl.__name__ = name
    impl.__doc__ = f"{name}: accepted and recorded; no effect on phong's rendering."
    return _command()(impl)


glClearIndex = _recorder("glClearIndex", "clear_index")
glPolygonStipple = _recorder("glPolygonStipple", "polygon_stipple")
glDrawBuffer = _recorder("glDrawBuffer", GL_DRAW_BUFFER)
glReadBuffer = _recorder("glReadBuffer", GL_READ_BUFFER)


@_command(compiled=False)
def glPixelStorei(ctx, pname, param):
    """Recorded; glReadPixels always packs tightly, as PyOpenGL sets GL_PACK_ALIGNMENT 1."""
    ctx.misc[("pixelstore", int(pname))] = param


glPixelStoref = glPixelStorei


# ---------------------------------------------------------------------------
# Matrices (GL 2.1 §2.11.2). Stored in math convention (column vectors) as float64;
# the API takes and returns GL's column-major 16-value layout.

_MATRIX_MODES = tuple(STACK_DEPTHS)


def _top(ctx) -> np.ndarray:
    return ctx.stacks[ctx.matrix_mode][-1]


def _set_top(ctx, m: np.ndarray) -> None:
    ctx.stacks[ctx.matrix_mode][-1] = m


def _gl_matrix(m) -> np.ndarray:
    """16 values in GL's column-major order (or a 4×4 array of that memory) → math matrix."""
    a = cv.as_array(m, np.float64)
    if a.size != 16:
        raise ValueError(f"a matrix needs 16 values; got {a.size}")
    return a.reshape(4, 4).T.copy()


@_command()
def glMatrixMode(ctx, mode):
    ctx.matrix_mode = _enum(mode, _MATRIX_MODES)


@_command()
def glLoadIdentity(ctx):
    _set_top(ctx, np.eye(4))
    _mm.load(ctx, np.eye(4))


@_command()
def glLoadMatrixd(ctx, m):
    _set_top(ctx, _gl_matrix(m))
    _mm.load(ctx, _top(ctx))


@_command()
def glLoadMatrixf(ctx, m):
    _set_top(ctx, _gl_matrix(cv.as_array(m, np.float32)))
    _mm.load(ctx, _top(ctx))


@_command()
def glMultMatrixd(ctx, m):
    _set_top(ctx, _top(ctx) @ _gl_matrix(m))
    _mm.mult(ctx, _gl_matrix(m))


@_command()
def glMultMatrixf(ctx, m):
    _set_top(ctx, _top(ctx) @ _gl_matrix(cv.as_array(m, np.float32)))
    _mm.mult(ctx, _gl_matrix(cv.as_array(m, np.float32)))


@_command()
def glLoadTransposeMatrixd(ctx, m):
    _set_top(ctx, _gl_matrix(m).T.copy())
    _mm.load(ctx, _top(ctx))


@_command()
def glLoadTransposeMatrixf(ctx, m):
    _set_top(ctx, _gl_matrix(cv.as_array(m, np.float32)).T.copy())
    _mm.load(ctx, _top(ctx))


@_command()
def glMultTransposeMatrixd(ctx, m):
    _set_top(ctx, _top(ctx) @ _gl_matrix(m).T)
    _mm.mult(ctx, _gl_matrix(m).T)


@_command()
def glMultTransposeMatrixf(ctx, m):
    _set_top(ctx, _top(ctx) @ _gl_matrix(cv.as_array(m, np.float32)).T)
    _mm.mult(ctx, _gl_matrix(cv.as_array(m, np.float32)).T)


def _mult_impl(ctx, m):
    _set_top(ctx, _top(ctx) @ np.asarray(m, dtype=np.float64).reshape(4, 4))
    _mm.mult(ctx, np.asarray(m, dtype=np.float64).reshape(4, 4))


_mult_impl.__name__ = "_mult_matrix"
_mult_matrix = _command()(_mult_impl)
_mult_matrix.__doc__ = """Multiply the current matrix by a 4×4 math-convention matrix (for GLU)."""


@_command()
def glPushMatrix(ctx):
    stack = ctx.stacks[ctx.matrix_mode]
    if len(stack) >= STACK_DEPTHS[ctx.matrix_mode]:
        raise Fail(GL_STACK_OVERFLOW)
    stack.append(stack[-1].copy())
    _mm.push(ctx)


@_command()
def glPopMatrix(ctx):
    stack = ctx.stacks[ctx.matrix_mode]
    if len(stack) <= 1:
        raise Fail(GL_STACK_UNDERFLOW)
    stack.pop()
    _mm.pop(ctx)


_EYE4 = np.eye(4)


def _translate(ctx, x, y, z):
    t = _EYE4.copy()
    t[0, 3], t[1, 3], t[2, 3] = float(x), float(y), float(z)
    _set_top(ctx, _top(ctx) @ t)
    _mm.translate(ctx, x, y, z)


def _scale(ctx, x, y, z):
    d = _EYE4.copy()   # diag(x, y, z, 1)
    d[0, 0], d[1, 1], d[2, 2] = float(x), float(y), float(z)
    _set_top(ctx, _top(ctx) @ d)
    _mm.scale(ctx, x, y, z)


def _rotate(ctx, angle, x, y, z):
    _mm.rotate(ctx, angle, x, y, z)
    axis = np.array([x, y, z], dtype=np.float64)
    norm = math.sqrt(float(axis @ axis))
    if norm == 0.0:
        return  # Mesa: a zero axis leaves the matrix unchanged
    x, y, z = axis / norm
    a = math.radians(float(angle))
    c, s = math.cos(a), math.sin(a)
    r = np.eye(4)
    r[:3, :3] = [[x * x * (1 - c) + c, x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
                 [y * x * (1 - c) + z * s, y * y * (1 - c) + c, y * z * (1 - c) - x * s],
                 [x * z * (1 - c) - y * s, y * z * (1 - c) + x * s, z * z * (1 - c) + c]]
    _set_top(ctx, _top(ctx) @ r)


@_command()
def glTranslated(ctx, x, y, z):
    _translate(ctx, x, y, z)


@_command()
def glTranslatef(ctx, x, y, z):
    _translate(ctx, _F32(x), _F32(y), _F32(z))


@_command()
def glScaled(ctx, x, y, z):
    _scale(ctx, x, y, z)


@_command()
def glScalef(ctx, x, y, z):
    _scale(ctx, _F32(x), _F32(y), _F32(z))


@_command()
def glRotated(ctx, angle, x, y, z):
    _rotate(ctx, angle, x, y, z)


@_command()
def glRotatef(ctx, angle, x, y, z):
    _rotate(ctx, _F32(angle), _F32(x), _F32(y), _F32(z))


glTranslate = glTranslated
glScale = glScaled
glRotate = glRotated


@_command()
def glOrtho(ctx, left, right, bottom, top, near, far):
    l, r, b, t, n, f = (float(v) for v in (left, right, bottom, top, near, far))
    if l == r or b == t or n == f:
        raise Fail(GL_INVALID_VALUE)
    m = np.array([[2 / (r - l), 0, 0, -(r + l) / (r - l)],
                  [0, 2 / (t - b), 0, -(t + b) / (t - b)],
                  [0, 0, -2 / (f - n), -(f + n) / (f - n)],
                  [0, 0, 0, 1]])
    _set_top(ctx, _top(ctx) @ m)
    _mm.ortho(ctx, l, r, b, t, n, f)


@_command()
def glFrustum(ctx, left, right, bottom, top, near, far):
    l, r, b, t, n, f = (float(v) for v in (left, right, bottom, top, near, far))
    if n <= 0 or f <= 0 or l == r or b == t or n == f:
        raise Fail(GL_INVALID_VALUE)
    m = np.array([[2 * n / (r - l), 0, (r + l) / (r - l), 0],
                  [0, 2 * n / (t - b), (t + b) / (t - b), 0],
                  [0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)],
                  [0, 0, -1, 0]])
    _set_top(ctx, _top(ctx) @ m)
    _mm.frustum(ctx, l, r, b, t, n, f)


# ---------------------------------------------------------------------------
# glBegin / glEnd and the per-vertex calls (kept cheap: append to lists).


@_command(begin_ok=True)
def glBegin(ctx, mode):
    ctx.check_suspended = True  # PyOpenGL's onBegin, whatever glBegin's fate
    if ctx.begin_mode is not None:
        raise Fail(GL_INVALID_OPERATION)
    ctx.begin_mode = _enum(mode, PRIMITIVE_MODES)
    ctx._v, ctx._n, ctx._c, ctx._quad_splits = [], [], [], []
    units = _multitex.enabled_units(ctx)
    # texture coordinates per vertex (unit 0; feedback reports them, texturing or not)
    ctx._t = [] if units or ctx.render_mode == GL_FEEDBACK else None
    ctx._tm = [] if units and units[-1] > 0 else None   # units 1..7 (glMultiTexCoord)
    ctx._fc = [] if _fragment.per_vertex_fog(ctx) else None   # fog coordinates per vertex
    ctx._mat_events, ctx._mat_at_begin = [], None
    ctx._edge_events, ctx._edge_at_begin = [], _arrays.state(ctx).edge_flag
    ctx._color_at_begin = ctx.current_color  # a glColor inside replaces it (glEnd)


def _begin_compile_hook(ctx, mode):
    ctx.check_suspended = True
    return (glBegin.__wrapped_impl__, True, (mode,))


@_command(begin_ok=True)
def glEnd(ctx):
    ctx.check_suspended = False  # PyOpenGL's onEnd
    if ctx.begin_mode is None:
        raise Fail(GL_INVALID_OPERATION)
    mode, ctx.begin_mode = ctx.begin_mode, None
    if not ctx._v:
        return
    obj = np.array(ctx._v, dtype=np.float64)
    nrm = np.array(ctx._n, dtype=np.float64)
    col = np.array(ctx._c, dtype=np.float64)
    events, begin_state = ctx._mat_events, ctx._mat_at_begin
    tc = np.array(ctx._t, dtype=np.float64) if ctx._t else None
    if ctx._tm and tc is not None:   # one (7, 4) row per vertex: units 1..7
        tm = np.array(ctx._tm, dtype=np.float64)
        tc = [tc, *(tm[:, u] for u in range(tm.shape[1]))]
    fc = np.array(ctx._fc, dtype=np.float32) if ctx._fc else None
    ctx._v, ctx._n, ctx._c, ctx._mat_events, ctx._mat_at_begin = [], [], [], [], None
    edges = _arrays.edge_flags(obj.shape[0], ctx._edge_at_begin, ctx._edge_events)
    ctx.submit(mode, obj, nrm, col, events, begin_state, splits=ctx._quad_splits,
               per_vertex_colors=ctx.current_color is not ctx._color_at_begin,
               texcoords=tc, fogcoords=fc, edges=edges)


def _end_compile_hook(ctx):
    ctx.check_suspended = False
    return (glEnd.__wrapped_impl__, True, ())


# PyOpenGL's glBegin/glEnd toggle error checking even while compiling a list.
glBegin = _command(begin_ok=True, record=_begin_compile_hook)(glBegin.__wrapped_impl__)
glEnd = _command(begin_ok=True, record=_end_compile_hook)(glEnd.__wrapped_impl__)


class _Rows(np.ndarray):
    """Per-vertex rows handed to glEnd in place of its lists (true when not empty)."""

    def __bool__(self) -> bool:
        return self.shape[0] > 0


def primitive_arrays(mode, vertices: np.ndarray, normals: np.ndarray,
                     texcoords: np.ndarray | None = None) -> bool:
    """``glBegin(mode)``, then per vertex i ``glNormal3f(*normals[i])``,
    ``glTexCoord4f(*texcoords[i])`` (when given) and ``glVertex3f(*vertices[i])``, then
    ``glEnd()``, in one step: the same batch reaches ``Context.submit`` and the same
    current normal / texture coordinates remain, without a Python call per vertex (GLU's
    quadrics). vertices, normals (N, 3) and texcoords (N, 4) are float32. Returns False
    without doing anything where the per-call path must run (no current context, a
    pending error, glNewList, inside glBegin/glEnd, an invalid mode)."""
    ctx = _context._current
    if (ctx is None or ctx.error or ctx.list_compiling is not None
            or ctx.begin_mode is not None or int(mode) not in PRIMITIVE_MODES):
        return False
    glBegin(mode)
    n = vertices.shape[0]
    if n:
        v = np.empty((n, 4))
        v[:, :3] = vertices
        v[:, 3] = 1.0
        ctx._v = v.view(_Rows)
        ctx._n = normals.astype(np.float64).view(_Rows)
        ctx._c = np.broadcast_to(np.asarray(ctx.current_color, np.float64), (n, 4)).view(_Rows)
        vin = _arrays.state(ctx)
        if ctx._t is not None:
            t = np.broadcast_to(vin.texcoord, (n, 4)) if texcoords is None else texcoords
            ctx._t = np.asarray(t, np.float32).view(_Rows)
            if ctx._tm is not None:
                ctx._tm = np.broadcast_to(np.array(vin.multi, np.float32),
                                          (n, 7, 4)).view(_Rows)
        if ctx._fc is not None:
            ctx._fc = np.full(n, vin.fog_coord, np.float32).view(_Rows)
        ctx.current_normal = tuple(float(x) for x in normals[-1])
        if texcoords is not None:
            vin.texcoord = np.array(texcoords[-1], np.float32)
    glEnd()
    return True


def _vertex(ctx, x, y, z, w):
    if ctx.begin_mode is not None:
        ctx._v.append((x, y, z, w))
        ctx._n.append(ctx.current_normal)
        ctx._c.append(ctx.current_color)
        if ctx._t is not None:
            ctx._t.append(_arrays.state(ctx).texcoord)
            if ctx._tm is not None:
                ctx._tm.append(_arrays.state(ctx).multi)
        if ctx._fc is not None:
            ctx._fc.append(_arrays.state(ctx).fog_coord)


def _make_vertex(name: str, n: int, conv, vector: bool):
    if vector:
        def impl(ctx, v):
            a = cv.as_array(v, np.float64)
            if a.size < n:
                raise ValueError(f"{name} needs {n} values; got {a.size}")
            vals = [float(t) for t in a[:n]]
            _vertex(ctx, *(vals + [0.0, 1.0][n - 2:] if n < 4 else vals))
    elif n == 2:
        def impl(ctx, x, y):
            cv.numbers((x, y))
            _vertex(ctx, conv(x), conv(y), 0.0, 1.0)
    elif n == 3:
        def impl(ctx, x, y, z):
            cv.numbers((x, y, z))
            _vertex(ctx, conv(x), conv(y), conv(z), 1.0)
    else:
        def impl(ctx, x, y, z, w):
            cv.numbers((x, y, z, w))
            _vertex(ctx, conv(x), conv(y), conv(z), conv(w))
    impl.__name__ = name
    return _command(begin_ok=True)(impl)


def _f32(x):
    return float(_F32(x))


_VERTEX_TYPES = {"d": float, "f": _f32, "i": int, "s": int}
for _n in (2, 3, 4):
    for _t, _conv in _VERTEX_TYPES.items():
        globals()[f"glVertex{_n}{_t}"] = _make_vertex(f"glVertex{_n}{_t}", _n, _conv, False)
        globals()[f"glVertex{_n}{_t}v"] = _make_vertex(f"glVertex{_n}{_t}v", _n, _conv, True)


def glVertex(*args):
    """PyOpenGL's dispatcher on the number of values (2, 3 or 4), as doubles."""
    if len(args) == 1:
        args = tuple(cv.as_array(args[0], np.float64))
    return {2: glVertex2d, 3: glVertex3d, 4: glVertex4d}[len(args)](*args)


# Integer component mapping for colours and normals (GL 2.1 Table 2.9).
_INT_MAPS = {
    "b": lambda a: cv.signed_to_float(a, 8), "s": lambda a: cv.signed_to_float(a, 16),
    "i": lambda a: cv.signed_to_float(a, 32), "ub": lambda a: cv.unsigned_to_float(a, 8),
    "us": lambda a: cv.unsigned_to_float(a, 16), "ui": lambda a: cv.unsigned_to_float(a, 32),
    "f": lambda a: np.asarray(a, dtype=np.float32).astype(np.float64),
    "d": lambda a: np.asarray(a, dtype=np.float64),
}


def _set_color(ctx, rgba) -> None:
    ctx.current_color = rgba
    if ctx.caps[GL_COLOR_MATERIAL]:
        ctx.apply_color_material(rgba)


def _make_color(name: str, n: int, t: str, vector: bool):
    conv = _INT_MAPS[t]

    def impl(ctx, *args):
        vals = cv.as_array(args[0], np.float64) if vector else np.array(cv.numbers(args),
                                                                        dtype=np.float64)
        if vals.size < n:
            raise ValueError(f"{name} needs {n} values; got {vals.size}")
        c = [float(x) for x in conv(vals[:n])]
        _set_color(ctx, tuple(c) + ((1.0,) if n == 3 else ()))

    impl.__name__ = name
    return _command(begin_ok=True)(impl)


for _n in (3, 4):
    for _t in _INT_MAPS:
        globals()[f"glColor{_n}{_t}"] = _make_color(f"glColor{_n}{_t}", _n, _t, False)
        globals()[f"glColor{_n}{_t}v"] = _make_color(f"glColor{_n}{_t}v", _n, _t, True)


def glColor(*args):
    """PyOpenGL's dispatcher: glColor(r, g, b[, a]) or glColor(sequence of 3 or 4), floats."""
    if len(args) == 1:
        a = cv.as_array(args[0], np.float32)
        return {3: glColor3fv, 4: glColor4fv}[a.size](a)
    return {3: glColor3d, 4: glColor4d}[len(args)](*args)


def _make_normal(name: str, t: str, vector: bool):
    conv = _INT_MAPS[t]

    def impl(ctx, *args):
        vals = cv.as_array(args[0], np.float64) if vector else np.array(cv.numbers(args),
                                                                        dtype=np.float64)
        if vals.size < 3:
            raise ValueError(f"{name} needs 3 values; got {vals.size}")
        ctx.current_normal = tuple(float(x) for x in conv(vals[:3]))

    impl.__name__ = name
    return _command(begin_ok=True)(impl)


for _t in ("b", "s", "i", "f", "d"):
    globals()[f"glNormal3{_t}"] = _make_normal(f"glNormal3{_t}", _t, False)
    globals()[f"glNormal3{_t}v"] = _make_normal(f"glNormal3{_t}v", _t, True)
glNormal = glNormal3d


# Fast paths for the calls immediate mode makes per vertex: no per-call NumPy, float32
# rounding of the f forms with struct (as GL stores them). The general entry point
# (display-list compilation, a pending error, integer forms) is the _command above.

_P2, _P3, _P4 = struct.Struct("2f"), struct.Struct("3f"), struct.Struct("4f")


def _fast(name: str, impl) -> None:
    slow = globals()[name]

    def api(*args):
        ctx = _context._current
        if ctx is None or ctx.error or ctx.list_compiling is not None:
            return slow(*args)
        try:
            impl(ctx, *args)
        except (struct.error, OverflowError, TypeError, ValueError, IndexError):
            return slow(*args)  # a value the fast path cannot pack: the checked path says why

    api.__name__ = api.__qualname__ = name
    api.__doc__ = slow.__doc__
    api.__wrapped_impl__ = slow.__wrapped_impl__
    globals()[name] = api


def _emit(ctx, v):
    if ctx.begin_mode is not None:
        ctx._v.append(v)
        ctx._n.append(ctx.current_normal)
        ctx._c.append(ctx.current_color)
        if ctx._t is not None:
            ctx._t.append(_arrays.state(ctx).texcoord)
            if ctx._tm is not None:
                ctx._tm.append(_arrays.state(ctx).multi)
        if ctx._fc is not None:
            ctx._fc.append(_arrays.state(ctx).fog_coord)


def _fast_color(ctx, c):
    ctx.current_color = c
    if ctx.caps[GL_COLOR_MATERIAL]:
        ctx.apply_color_material(c)


_fast("glVertex2f", lambda ctx, x, y: _emit(ctx, (*_P2.unpack(_P2.pack(x, y)), 0.0, 1.0)))
_fast("glVertex3f", lambda ctx, x, y, z: _emit(ctx, (*_P3.unpack(_P3.pack(x, y, z)), 1.0)))
_fast("glVertex4f", lambda ctx, x, y, z, w: _emit(ctx, _P4.unpack(_P4.pack(x, y, z, w))))
_fast("glVertex2d", lambda ctx, x, y: _emit(ctx, (float(x), float(y), 0.0, 1.0)))
_fast("glVertex3d", lambda ctx, x, y, z: _emit(ctx, (float(x), float(y), float(z), 1.0)))
_fast("glVertex4d", lambda ctx, x, y, z, w: _emit(ctx, (float(x), float(y), float(z), float(w))))
_fast("glVertex2fv", lambda ctx, v: _emit(ctx, (*_P2.unpack(_P2.pack(*v[:2])), 0.0, 1.0)))
_fast("glVertex3fv", lambda ctx, v: _emit(ctx, (*_P3.unpack(_P3.pack(*v[:3])), 1.0)))
_fast("glVertex3dv", lambda ctx, v: _emit(ctx, (float(v[0]), float(v[1]), float(v[2]), 1.0)))


def _normal_f(ctx, x, y, z):
    ctx.current_normal = _P3.unpack(_P3.pack(x, y, z))


def _normal_d(ctx, x, y, z):
    ctx.current_normal = (float(x), float(y), float(z))


_fast("glNormal3f", _normal_f)
_fast("glNormal3d", _normal_d)
_fast("glNormal3fv", lambda ctx, v: _normal_f(ctx, *v[:3]))
_fast("glNormal3dv", lambda ctx, v: _normal_d(ctx, *v[:3]))
glNormal = glNormal3d
_fast("glColor3f", lambda ctx, r, g, b: _fast_color(ctx, (*_P3.unpack(_P3.pack(r, g, b)), 1.0)))
_fast("glColor4f", lambda ctx, r, g, b, a: _fast_color(ctx, _P4.unpack(_P4.pack(r, g, b, a))))
_fast("glColor3fv", lambda ctx, v: _fast_color(ctx, (*_P3.unpack(_P3.pack(*v[:3])), 1.0)))
_fast("glColor4fv", lambda ctx, v: _fast_color(ctx, _P4.unpack(_P4.pack(*v[:4]))))
_fast("glColor3d", lambda ctx, r, g, b: _fast_color(ctx, (float(r), float(g), float(b), 1.0)))
_fast("glColor4d", lambda ctx, r, g, b, a: _fast_color(ctx, (float(r), float(g), float(b),
                                                             float(a))))
_fast("glColor3ub", lambda ctx, r, g, b: _fast_color(ctx, (r / 255, g / 255, b / 255, 1.0)))
_fast("glColor4ub", lambda ctx, r, g, b, a: _fast_color(ctx, (r / 255, g / 255, b / 255,
                                                              a / 255)))


# Per-vertex calls phong accepts and ignores (no colour index). glTexCoord*,
# glEdgeFlag*, glSecondaryColor*, glFogCoord*: phong.gl._arrays (current state).
def _ignored(name: str):
    def impl(ctx, *args):
        return None
    impl.__name__ = name
    impl.__doc__ = f"{name}: accepted (legal between glBegin/glEnd); no effect in phong."
    return _command(begin_ok=True)(impl)


glIndexi = _ignored("glIndexi")
glIndexf = _ignored("glIndexf")


def _rect(ctx, x1, y1, x2, y2):
    """glRect: (x1,y1), (x2,y1), (x2,y2), (x1,y2) in z = 0, drawn as Mesa draws it, a
    glBegin(GL_QUADS) of four glVertex2 (GL 2.1 §2.10 allows GL_POLYGON; the quad's last
    vertex is what GL_FLAT shading takes, measured: GL-SEMANTICS §10)."""
    begin, vertex, end = (f.__wrapped_impl__ for f in (glBegin, glVertex4d, glEnd))
    begin(ctx, GL_QUADS)
    x1, y1, x2, y2 = (float(_F32(v)) for v in (x1, y1, x2, y2))   # Mesa: glRectf's floats
    for x, y in ((x1, y1), (x2, y1), (x2, y2), (x1, y2)):
        vertex(ctx, x, y, 0.0, 1.0)
    end(ctx)


for _t in ("d", "f", "i", "s"):
    globals()[f"glRect{_t}"] = _command()(
        type(_rect)(_rect.__code__, globals(), f"glRect{_t}"))


# ---------------------------------------------------------------------------
# Vertex arrays (client state; dereferenced at draw time, or at compile time in a list).

_ARRAY_TYPES = {
    GL_VERTEX_ARRAY: (GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE),
    GL_NORMAL_ARRAY: (GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE),
    GL_COLOR_ARRAY: (GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT,
                     GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE),
}
_ARRAY_SIZES = {GL_VERTEX_ARRAY: (2, 3, 4), GL_NORMAL_ARRAY: (3,), GL_COLOR_ARRAY: (3, 4)}


def _pointer(ctx, kind, size, type_, stride, pointer):
    if int(size) not in _ARRAY_SIZES[kind]:
        raise Fail(GL_INVALID_VALUE)
    type_ = _enum(type_, _ARRAY_TYPES[kind])
    if int(stride) < 0:
        raise Fail(GL_INVALID_VALUE)
    data = _buffers.pointer_source(ctx, pointer, cv.DTYPES[type_], _arrays.POINTER_NAMES[kind])
    if data is None:
        data = cv.raw_array(pointer, cv.DTYPES[type_])
    ctx.arrays[kind] = (int(size), type_, int(stride), data)
    return _arrays.pointer_result(pointer)


@_command(begin_ok=True, compiled=False)
def glVertexPointer(ctx, size, type, stride, pointer):
    return _pointer(ctx, GL_VERTEX_ARRAY, size, type, stride, pointer)


@_command(begin_ok=True, compiled=False)
def glNormalPointer(ctx, type, stride, pointer):
    return _pointer(ctx, GL_NORMAL_ARRAY, 3, type, stride, pointer)


@_command(begin_ok=True, compiled=False)
def glColorPointer(ctx, size, type, stride, pointer):
    return _pointer(ctx, GL_COLOR_ARRAY, size, type, stride, pointer)


def _typed_pointer(name: str, kind: int, gltype: int, default_size: int | None):
    def impl(ctx, array):
        a = cv.raw_array(array, cv.DTYPES[gltype])
        size = default_size if kind == GL_NORMAL_ARRAY else (a.shape[-1] if a.ndim > 1
                                                             else default_size)
        # a VBO (OpenGL.arrays.vbo) stands for its offset into the bound buffer
        return _pointer(ctx, kind, size, gltype, 0,
                        array if _buffers.offset_of(array) is not None else a)
    impl.__name__ = name
    return _command(begin_ok=True, compiled=False)(impl)


for _t, _gt in (("b", GL_BYTE), ("d", GL_DOUBLE), ("f", GL_FLOAT), ("i", GL_INT),
                ("s", GL_SHORT), ("ub", GL_UNSIGNED_BYTE), ("ui", GL_UNSIGNED_INT),
                ("us", GL_UNSIGNED_SHORT)):
    globals()[f"glColorPointer{_t}"] = _typed_pointer(f"glColorPointer{_t}", GL_COLOR_ARRAY,
                                                      _gt, 3)
    if _t in ("b", "d", "f", "i", "s"):
        globals()[f"glNormalPointer{_t}"] = _typed_pointer(f"glNormalPointer{_t}",
                                                           GL_NORMAL_ARRAY, _gt, 3)
    if _t in ("d", "f", "i", "s"):
        globals()[f"glVertexPointer{_t}"] = _typed_pointer(f"glVertexPointer{_t}",
                                                           GL_VERTEX_ARRAY, _gt, 3)


def _fetch(ctx, kind, index: np.ndarray, convert: bool = True) -> np.ndarray | None:
    """Elements ``index`` of an enabled client array as float64 (n, size) (a vertex array's
    rows of their own type, possibly a view, when not ``convert``)."""
    if not ctx.client_caps[kind] or kind not in ctx.arrays:
        return None
    size, type_, stride, data = ctx.arrays[kind]
    data = _buffers.resolve(data, _arrays.POINTER_NAMES[kind])
    item = np.dtype(cv.DTYPES[type_]).itemsize
    flat = np.ascontiguousarray(data).reshape(-1)
    if stride in (0, size * item):
        rows = flat[: (flat.size // size) * size].reshape(-1, size)
    else:
        raw = flat.view(np.uint8)
        n = (raw.size - size * item) // stride + 1
        rows = np.lib.stride_tricks.as_strided(raw, shape=(n, size * item),
                                               strides=(stride, 1))
        rows = np.ascontiguousarray(rows).view(flat.dtype).reshape(n, size)
    span = _RANGE.get(id(index))
    if span is not None and span[0]() is index:   # glDrawArrays' first .. first + count - 1
        lo, n = span[1], index.shape[0]
        if n and (lo + n > rows.shape[0] or lo < 0):
            raise IndexError(f"array element {lo + n - 1} is beyond the "
                             f"{rows.shape[0]} elements of the client array")
        out = rows[lo:lo + n]
    else:
        if index.size and (index.max() >= rows.shape[0] or index.min() < 0):
            raise IndexError(f"array element {int(index.max())} is beyond the "
                             f"{rows.shape[0]} elements of the client array")
        out = rows[index]
    if kind in (GL_VERTEX_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_FOG_COORD_ARRAY):
        return out.astype(np.float64) if convert else out
    return cv.normalize_int_array(out)


def _gather(ctx, index: np.ndarray):
    """(obj (n,4), normals (n,3), colours (n,4)) for the array elements ``index``, or None."""
    v = _fetch(ctx, GL_VERTEX_ARRAY, index, convert=False)
    if v is None:
        return None
    n = v.shape[0]
    obj = np.empty((n, 4))
    obj[:, : v.shape[1]] = v   # to float64 as astype converts
    if v.shape[1] < 4:
        obj[:, v.shape[1]:3] = 0.0
        obj[:, 3] = 1.0
    # the current normal / colour for every vertex: a read-only broadcast, not n copies
    nrm = _fetch(ctx, GL_NORMAL_ARRAY, index)
    if nrm is None:
        nrm = np.broadcast_to(np.array(ctx.current_normal, np.float64), (n, 3))
    col = _fetch(ctx, GL_COLOR_ARRAY, index)
    if col is None:
        col = np.broadcast_to(np.array(ctx.current_color, np.float64), (n, 4))
    elif col.shape[1] == 3:
        col = np.concatenate([col, np.ones((n, 1))], axis=1)
    return obj, nrm, col


def _edge_flags(ctx, index: np.ndarray) -> np.ndarray | None:
    """Edge flags (n,) of the array elements ``index``: the edge flag array's, else the
    current edge flag for all (GL 2.1 §2.6.2); None when every flag is set."""
    e = _fetch(ctx, GL_EDGE_FLAG_ARRAY, index)
    if e is None:
        return None if _arrays.state(ctx).edge_flag else np.zeros(index.shape[0], bool)
    out = e[:, 0] != 0
    return None if out.all() else out


def _draw_gathered(ctx, mode, obj, nrm, col, indexed=False, per_vertex_colors=False,
                   edges=None, texcoords=None):
    ctx.submit(mode, obj, nrm, col, immediate=False, indexed=indexed,
               per_vertex_colors=per_vertex_colors, edges=edges, texcoords=texcoords)


# the index array of the last glDrawArrays (id -> (weak reference, first)): _fetch takes
# its rows as one slice, not a gather (the array is internal and read-only)
_RANGE: dict = {}


def _draw_arrays_index(ctx, mode, first, count):
    mode = _enum(mode, PRIMITIVE_MODES)
    if int(count) < 0:
        raise Fail(GL_INVALID_VALUE)
    index = np.arange(int(first), int(first) + int(count), dtype=np.int64)
    index.flags.writeable = False
    _RANGE.clear()
    _RANGE[id(index)] = (weakref.ref(index), int(first))
    return mode, index


_NO_CACHE: dict = {}
_INDEX_TYPES = {GL_UNSIGNED_BYTE: np.uint8, GL_UNSIGNED_SHORT: np.uint16,
                GL_UNSIGNED_INT: np.uint32}


def _elements_index(ctx, mode, count, type_, indices):
    if type(indices) is np.ndarray and _fastdraw.frozen(indices):
        got = ctx.__dict__.get("_index_cache", _NO_CACHE).get((id(indices), type_, count, mode))
        if (got is not None and got[0] is indices
                and not _buffers.state(ctx).bindings[GL_ELEMENT_ARRAY_BUFFER]):
            return got[2], got[1]
    key = (id(indices), type_, count, mode)
    mode = _enum(mode, PRIMITIVE_MODES)
    type_ = _enum(type_, _INDEX_TYPES)
    if int(count) < 0:
        raise Fail(GL_INVALID_VALUE)
    idx = _buffers.element_indices(ctx, indices, _INDEX_TYPES[type_], int(count))
    if idx is not None:
        return mode, idx.astype(np.int64)
    if isinstance(indices, np.ndarray) and _fastdraw.frozen(indices):
        # read-only client indices (freeglut's strips): checked and converted once
        cache = ctx.__dict__.setdefault("_index_cache", {})
        idx = cv.raw_array(indices, _INDEX_TYPES[type_]).reshape(-1)[: int(count)]
        idx = idx.astype(np.int64)
        idx.flags.writeable = False
        if len(cache) >= 256:
            cache.clear()
        cache[key] = (indices, idx, mode)
        return mode, idx
    idx = cv.raw_array(indices, _INDEX_TYPES[type_]).reshape(-1)[: int(count)]
    return mode, idx.astype(np.int64)


def _draw_index(ctx, mode, index, indexed=False):
    if _fastdraw.draw(ctx, mode, index, _context.triangulate):
        return
    g = _gather(ctx, index)
    if g is not None:
        tc = _multitex.array_texcoords(ctx, index, _fetch)   # per unit, or None
        if tc is None and ctx.render_mode == GL_FEEDBACK:   # reported, texturing or not
            tc = _multitex.array_texcoords(ctx, index, _fetch, every=True)
        fc = (_fetch(ctx, GL_FOG_COORD_ARRAY, index)[:, 0]
              if _fragment.per_vertex_fog(ctx) and ctx.client_caps[GL_FOG_COORD_ARRAY]
              and GL_FOG_COORD_ARRAY in ctx.arrays else None)
        ctx.submit(mode, *g, immediate=False, indexed=indexed, texcoords=tc, fogcoords=fc,
                   per_vertex_colors=bool(ctx.client_caps[GL_COLOR_ARRAY]),
                   edges=_edge_flags(ctx, index))


def _record_draw(index_fn, indexed: bool):
    def record(ctx, *args):
        mode, index = index_fn(ctx, *args)
        g = _gather(ctx, index)
        return None if g is None else (_draw_gathered, False,
                                       (mode, *g, indexed, bool(ctx.client_caps[GL_COLOR_ARRAY]),
                                        _edge_flags(ctx, index),
                                        _multitex.array_texcoords(ctx, index, _fetch,
                                                                  every=True)))
    return record


def _draw_arrays_impl(ctx, mode, first, count):
    _draw_index(ctx, *_draw_arrays_index(ctx, mode, first, count))


def _draw_elements_impl(ctx, mode, count, type, indices):
    _draw_index(ctx, *_elements_index(ctx, mode, count, type, indices), indexed=True)


_draw_arrays_impl.__name__ = "glDrawArrays"
_draw_elements_impl.__name__ = "glDrawElements"
glDrawArrays = _command(record=_record_draw(_draw_arrays_index, False))(_draw_arrays_impl)
glDrawElements = _command(record=_record_draw(_elements_index, True))(_draw_elements_impl)
_draw_elements_api = glDrawElements


def glDrawElements(mode, count, type, indices):
    # a draw that only adds its triangles to the queued batch (phong.gl._fastdraw), else
    # the general entry point
    ctx = _context._current
    if ctx is not None and _fastdraw.append_elements(ctx, mode, count, type, indices,
                                                     _context.triangulate):
        return None
    return _draw_elements_api(mode, count, type, indices)


glDrawElements.__doc__ = _draw_elements_api.__doc__
glDrawElements.__wrapped_impl__ = _draw_elements_api.__wrapped_impl__


def _typed_elements(name: str, gltype: int):
    def glDrawElementsT(mode, indices):
        a = cv.raw_array(indices, _INDEX_TYPES[gltype]).reshape(-1)
        return glDrawElements(mode, a.size, gltype, a)
    glDrawElementsT.__name__ = name
    return glDrawElementsT


glDrawElementsub = _typed_elements("glDrawElementsub", GL_UNSIGNED_BYTE)
glDrawElementsus = _typed_elements("glDrawElementsus", GL_UNSIGNED_SHORT)
glDrawElementsui = _typed_elements("glDrawElementsui", GL_UNSIGNED_INT)


def _array_element(ctx, i) -> dict | None:
    """The values glArrayElement(i) sends (GL 2.1 §2.8): element i of every enabled array,
    the vertex last; None without a vertex array."""
    index = np.array([int(i)])
    g = _gather(ctx, index)
    if g is None:
        return None
    obj, nrm, col = g
    caps = ctx.client_caps
    out: dict = {"vertex": tuple(float(x) for x in obj[0])}
    if caps[GL_NORMAL_ARRAY] and GL_NORMAL_ARRAY in ctx.arrays:
        out["normal"] = tuple(float(x) for x in nrm[0])
    if caps[GL_COLOR_ARRAY] and GL_COLOR_ARRAY in ctx.arrays:
        out["color"] = tuple(float(x) for x in col[0])
    tc = _multitex.array_texcoords(ctx, index, _fetch, every=True)
    out["texcoords"] = [(u, tuple(float(x) for x in t[0])) for u, t in enumerate(tc or ())
                        if t is not None]
    for kind, key in ((GL_SECONDARY_COLOR_ARRAY, "secondary"), (GL_FOG_COORD_ARRAY, "fog"),
                      (GL_EDGE_FLAG_ARRAY, "edge")):
        if caps[kind] and kind in ctx.arrays:
            v = _fetch(ctx, kind, index)
            if v is not None:
                out[key] = tuple(float(x) for x in v[0])
    return out


def _send_array_element(ctx, values) -> None:
    """Issue the per-vertex state and the vertex of :func:`_array_element`."""
    if values is None:
        return
    st = _arrays.state(ctx)
    if "normal" in values:
        ctx.current_normal = values["normal"]
    if "color" in values:
        _set_color(ctx, values["color"])
    for u, t in values["texcoords"]:
        st.set_texcoord(u, t)
    if "secondary" in values:
        st.secondary = np.array([*values["secondary"][:3], 1.0], dtype=np.float32)
    if "fog" in values:
        st.fog_coord = np.float32(values["fog"][0])
    if "edge" in values:
        _arrays._set_edge_flag(ctx, values["edge"][0] != 0)
    if ctx.begin_mode is not None:
        _vertex(ctx, *values["vertex"])


_send_array_element.__name__ = "glArrayElement"


def _record_array_element(ctx, i):
    # in a display list the arrays are read at compile time (GL 2.1 §5.4)
    return _send_array_element, True, (_array_element(ctx, i),)


@_command(begin_ok=True, record=_record_array_element)
def glArrayElement(ctx, i):
    """One vertex from the enabled arrays (between glBegin and glEnd): the element of each
    enabled array (normal, colour, texture coordinates of every unit, secondary colour, fog
    coordinate, edge flag), then the vertex."""
    _send_array_element(ctx, _array_element(ctx, i))


# ---------------------------------------------------------------------------
# Display lists (GL 2.1 §5.4).


@_command(compiled=False)
def glGenLists(ctx, range):
    """The first of ``range`` consecutive unused list names (0 if range is 0)."""
    n = int(range)
    if n < 0:
        raise Fail(GL_INVALID_VALUE)
    if n == 0:
        return 0
    first = 1
    used = sorted(ctx.lists)
    for name in used:  # first gap of n free names
        if name >= first + n:
            break
        if name >= first:
            first = name + 1
    for k in builtins_range(first, first + n):
        ctx.lists[k] = []
    return first


builtins_range = range


@_command(compiled=False)
def glNewList(ctx, list, mode):
    name = int(list)
    if name == 0:
        raise Fail(GL_INVALID_VALUE)
    mode = _enum(mode, (GL_COMPILE, GL_COMPILE_AND_EXECUTE))
    if ctx.list_compiling is not None:
        raise Fail(GL_INVALID_OPERATION)
    ctx.list_compiling, ctx.list_mode, ctx.list_buffer = name, mode, []


@_command(compiled=False)
def glEndList(ctx):
    if ctx.list_compiling is None:
        raise Fail(GL_INVALID_OPERATION)
    ctx.lists[ctx.list_compiling] = ctx.list_buffer
    ctx.list_compiling, ctx.list_mode, ctx.list_buffer = None, 0, []


def _execute_list(ctx, name: int) -> None:
    commands = ctx.lists.get(int(name))
    if not commands or ctx.list_depth >= MAX_LIST_NESTING:
        return
    ctx.list_depth += 1
    try:
        for impl, begin_ok, args in commands:
            _run(ctx, impl, begin_ok, args)
    finally:
        ctx.list_depth -= 1


@_command(begin_ok=True)
def glCallList(ctx, list):
    _execute_list(ctx, list)


_LIST_TYPES = {GL_BYTE: np.int8, GL_UNSIGNED_BYTE: np.uint8, GL_SHORT: np.int16,
               GL_UNSIGNED_SHORT: np.uint16, GL_INT: np.int32, GL_UNSIGNED_INT: np.uint32,
               GL_FLOAT: np.float32}


def _call_lists_impl(ctx, *args):
    if len(args) == 1:
        lists = args[0]
        if isinstance(lists, (bytes, bytearray)):
            names = np.frombuffer(bytes(lists), dtype=np.uint8).astype(np.int64)
        else:
            names = cv.as_array(lists, np.float64).astype(np.int64)
    else:
        n, type_, lists = args
        if int(n) < 0:
            raise Fail(GL_INVALID_VALUE)
        type_ = _enum(type_, _LIST_TYPES)
        if isinstance(lists, (bytes, bytearray)):
            names = np.frombuffer(bytes(lists), dtype=_LIST_TYPES[type_])
        else:
            names = cv.raw_array(lists, _LIST_TYPES[type_]).reshape(-1)
        names = names[: int(n)].astype(np.int64)
    for name in names:
        _execute_list(ctx, ctx.list_base + int(name))


_call_lists_impl.__name__ = "glCallLists"
glCallLists = _command(begin_ok=True)(_call_lists_impl)


@_command()
def glListBase(ctx, base):
    ctx.list_base = int(base)


@_command(compiled=False)
def glDeleteLists(ctx, list, range):
    if int(range) < 0:
        raise Fail(GL_INVALID_VALUE)
    for k in builtins_range(int(list), int(list) + int(range)):
        ctx.lists.pop(k, None)


@_command(compiled=False)
def glIsList(ctx, list):
    return int(int(list) in ctx.lists)


# ---------------------------------------------------------------------------
# glPushAttrib / glPopAttrib for the groups phong models.

_ATTRIB_GROUPS = {
    GL_CURRENT_BIT: ("current_color", "current_normal", "raster_pos"),
    GL_LIGHTING_BIT: ("lights", "front", "back", "lm_ambient", "lm_local_viewer",
                      "lm_two_side", "lm_color_control", "cm_face", "cm_mode", "shade_model"),
    GL_POLYGON_BIT: ("front_face", "cull_face_mode"),
    GL_DEPTH_BUFFER_BIT: ("depth_func", "depth_mask", "clear_depth"),
    GL_COLOR_BUFFER_BIT: ("clear_color", "color_mask"),
    GL_VIEWPORT_BIT: ("viewport", "depth_range"),
    GL_TRANSFORM_BIT: ("matrix_mode",),
}
# state kept in ctx.misc by phong.gl._lines (and the recorders), saved by key
_ATTRIB_MISC = {
    GL_LINE_BIT: (GL_LINE_WIDTH, "line_stipple"),
    GL_POINT_BIT: (GL_POINT_SIZE, _points.KEY),   # + glPointParameter's (§6.2)
    GL_POLYGON_BIT: (GL_POLYGON_MODE, "polygon_offset"),
    GL_TRANSFORM_BIT: ("clip_planes",),
}
_ATTRIB_CAPS = {
    GL_LIGHTING_BIT: (GL_LIGHTING, GL_COLOR_MATERIAL, *LIGHTS),
    GL_POLYGON_BIT: (GL_CULL_FACE, GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE,
                     GL_POLYGON_OFFSET_POINT, GL_POLYGON_SMOOTH, GL_POLYGON_STIPPLE),
    GL_LINE_BIT: (GL_LINE_SMOOTH, GL_LINE_STIPPLE),
    GL_POINT_BIT: (GL_POINT_SMOOTH, GL_POINT_SPRITE),
    GL_DEPTH_BUFFER_BIT: (GL_DEPTH_TEST,),
    GL_COLOR_BUFFER_BIT: (GL_BLEND, GL_DITHER, GL_ALPHA_TEST, GL_COLOR_LOGIC_OP),
    GL_TRANSFORM_BIT: (GL_NORMALIZE, GL_RESCALE_NORMAL,
                       *(GL_CLIP_PLANE0 + i for i in range(6))),
    GL_EVAL_BIT: (GL_AUTO_NORMAL, *_eval.MAP1, *_eval.MAP2),
}
for _bit, _names in (*_fragment.ATTRIB_GROUPS.items(),    # fog, scissor, stencil, blend ...
                     *_accum.ATTRIB_GROUPS.items()):     # the accumulation clear value
    _ATTRIB_GROUPS[_bit] = _ATTRIB_GROUPS.get(_bit, ()) + _names
for _bit, _cs in _fragment.ATTRIB_CAPS.items():
    _ATTRIB_CAPS[_bit] = _ATTRIB_CAPS.get(_bit, ()) + _cs


def _copy_state(v):
    if isinstance(v, list):
        return [x.copy() for x in v]
    return v.copy() if hasattr(v, "copy") else v


@_command()
def glPushAttrib(ctx, mask):
    stack = ctx.misc.setdefault("attrib_stack", [])
    if len(stack) >= 16:
        raise Fail(GL_STACK_OVERFLOW)
    mask = int(mask)
    saved = {}
    for bit, names in _ATTRIB_GROUPS.items():
        if mask & bit:
            for name in names:
                saved[name] = _copy_state(getattr(ctx, name))
    misc = {}
    for bit, keys in _ATTRIB_MISC.items():
        if mask & bit:
            misc.update({k: _copy_state(ctx.misc.get(k)) for k in keys})
    caps = {}
    for bit, cs in _ATTRIB_CAPS.items():
        if mask & bit:
            caps.update({c: ctx.caps.get(c, False) for c in cs})
    if mask & GL_ENABLE_BIT:
        caps.update(ctx.caps)
    if mask & GL_EVAL_BIT:  # the enables above and the grids (not the maps), GL 2.1 §6.1.14
        st = _eval.state(ctx)
        saved["_eval_grids"] = (st.grid1, st.grid2)
    stack.append((saved, caps, misc))


@_command()
def glPopAttrib(ctx):
    stack = ctx.misc.setdefault("attrib_stack", [])
    if not stack:
        raise Fail(GL_STACK_UNDERFLOW)
    saved, caps, misc = stack.pop()
    grids = saved.pop("_eval_grids", None)
    if grids is not None:
        st = _eval.state(ctx)
        st.grid1, st.grid2 = grids
    for name, v in saved.items():
        setattr(ctx, name, v)
    for k, v in misc.items():
        if v is None:
            ctx.misc.pop(k, None)
        else:
            ctx.misc[k] = v
    ctx.caps.update(caps)
    ctx.materials_changed()


# ---------------------------------------------------------------------------
# Queries: glGet{Boolean,Integer,Float,Double}v (GL 2.1 §6, the state phong models).
# Each pname gives (values, kind); kind decides the integer conversion as Mesa does:
# "color" → FLOAT_TO_INT, "float" → round, "uint" → clamped to 2^31 − 1,
# "int"/"enum"/"bool" → as is.


def _matrix_values(m: np.ndarray) -> np.ndarray:
    return m.T.astype(np.float32).reshape(-1)  # column-major, stored as float32 by GL


def _state_value(ctx, pname: int):
    _multitex.check_query(ctx, pname)
    caps = ctx.caps
    if pname in caps:
        return [caps[pname]], "bool"
    if pname in ctx.client_caps:
        return [ctx.client_caps[pname]], "bool"
    table = {
        GL_MAX_LIGHTS: lambda: ([MAX_LIGHTS], "int"),
        GL_LIGHT_MODEL_AMBIENT: lambda: (ctx.lm_ambient, "color"),
        GL_LIGHT_MODEL_LOCAL_VIEWER: lambda: ([ctx.lm_local_viewer], "bool"),
        GL_LIGHT_MODEL_TWO_SIDE: lambda: ([ctx.lm_two_side], "bool"),
        GL_LIGHT_MODEL_COLOR_CONTROL: lambda: ([ctx.lm_color_control], "enum"),
        GL_COLOR_MATERIAL_FACE: lambda: ([ctx.cm_face], "enum"),
        GL_COLOR_MATERIAL_PARAMETER: lambda: ([ctx.cm_mode], "enum"),
        GL_SHADE_MODEL: lambda: ([ctx.shade_model], "enum"),
        GL_FRONT_FACE: lambda: ([ctx.front_face], "enum"),
        GL_CULL_FACE_MODE: lambda: ([ctx.cull_face_mode], "enum"),
        GL_DEPTH_FUNC: lambda: ([ctx.depth_func], "enum"),
        GL_DEPTH_WRITEMASK: lambda: ([ctx.depth_mask], "bool"),
        GL_COLOR_WRITEMASK: lambda: (list(ctx.color_mask), "bool"),
        GL_DEPTH_CLEAR_VALUE: lambda: ([ctx.clear_depth], "color"),
        GL_COLOR_CLEAR_VALUE: lambda: (ctx.clear_color, "color"),
        GL_DEPTH_RANGE: lambda: (list(ctx.depth_range), "color"),
        GL_VIEWPORT: lambda: (list(ctx.viewport), "int"),
        GL_MAX_VIEWPORT_DIMS: lambda: ([16384, 16384], "int"),
        GL_MATRIX_MODE: lambda: ([ctx.matrix_mode], "enum"),
        GL_MODELVIEW_MATRIX: lambda: (_matrix_values(ctx.stacks[GL_MODELVIEW][-1]), "matrix"),
        GL_PROJECTION_MATRIX: lambda: (_matrix_values(ctx.stacks[GL_PROJECTION][-1]), "matrix"),
        GL_TEXTURE_MATRIX: lambda: (_matrix_values(ctx.stacks[GL_TEXTURE][-1]), "matrix"),
        GL_TRANSPOSE_MODELVIEW_MATRIX:
            lambda: (_matrix_values(ctx.stacks[GL_MODELVIEW][-1].T), "matrix"),
        GL_TRANSPOSE_PROJECTION_MATRIX:
            lambda: (_matrix_values(ctx.stacks[GL_PROJECTION][-1].T), "matrix"),
        GL_MODELVIEW_STACK_DEPTH: lambda: ([len(ctx.stacks[GL_MODELVIEW])], "int"),
        GL_PROJECTION_STACK_DEPTH: lambda: ([len(ctx.stacks[GL_PROJECTION])], "int"),
        GL_TEXTURE_STACK_DEPTH: lambda: ([len(ctx.stacks[GL_TEXTURE])], "int"),
        GL_MAX_MODELVIEW_STACK_DEPTH: lambda: ([STACK_DEPTHS[GL_MODELVIEW]], "int"),
        GL_MAX_PROJECTION_STACK_DEPTH: lambda: ([STACK_DEPTHS[GL_PROJECTION]], "int"),
        GL_MAX_TEXTURE_STACK_DEPTH: lambda: ([STACK_DEPTHS[GL_TEXTURE]], "int"),
        GL_MAX_ATTRIB_STACK_DEPTH: lambda: ([16], "int"),
        GL_MAX_LIST_NESTING: lambda: ([MAX_LIST_NESTING], "int"),
        GL_MAX_CLIP_PLANES: lambda: ([8], "int"),
        GL_MAX_TEXTURE_SIZE: lambda: ([16384], "int"),
        GL_CURRENT_COLOR: lambda: (np.array(ctx.current_color, dtype=_F32), "color"),
        GL_CURRENT_NORMAL: lambda: (np.array(ctx.current_normal, dtype=_F32), "color"),
        GL_LIST_INDEX: lambda: ([ctx.list_compiling or 0], "int"),
        GL_LIST_MODE: lambda: ([ctx.list_mode], "enum"),
        GL_LIST_BASE: lambda: ([ctx.list_base], "int"),
        GL_RED_BITS: lambda: ([8], "int"), GL_GREEN_BITS: lambda: ([8], "int"),
        GL_BLUE_BITS: lambda: ([8], "int"), GL_ALPHA_BITS: lambda: ([8], "int"),
        GL_DEPTH_BITS: lambda: ([24], "int"),
        GL_SUBPIXEL_BITS: lambda: ([8], "int"),
        GL_DOUBLEBUFFER: lambda: ([ctx.double_buffered], "bool"),
        GL_RGBA_MODE: lambda: ([True], "bool"),
        GL_VERTEX_ARRAY_SIZE: lambda: ([ctx.arrays.get(GL_VERTEX_ARRAY, (4,))[0]], "int"),
        GL_VERTEX_ARRAY_TYPE: lambda: ([ctx.arrays.get(GL_VERTEX_ARRAY, (0, GL_FLOAT))[1]],
                                       "enum"),
        GL_VERTEX_ARRAY_STRIDE: lambda: ([ctx.arrays.get(GL_VERTEX_ARRAY, (0, 0, 0))[2]], "int"),
        GL_NORMAL_ARRAY_TYPE: lambda: ([ctx.arrays.get(GL_NORMAL_ARRAY, (0, GL_FLOAT))[1]],
                                       "enum"),
        GL_NORMAL_ARRAY_STRIDE: lambda: ([ctx.arrays.get(GL_NORMAL_ARRAY, (0, 0, 0))[2]], "int"),
        GL_COLOR_ARRAY_SIZE: lambda: ([ctx.arrays.get(GL_COLOR_ARRAY, (4,))[0]], "int"),
        GL_COLOR_ARRAY_TYPE: lambda: ([ctx.arrays.get(GL_COLOR_ARRAY, (0, GL_FLOAT))[1]],
                                      "enum"),
        GL_COLOR_ARRAY_STRIDE: lambda: ([ctx.arrays.get(GL_COLOR_ARRAY, (0, 0, 0))[2]], "int"),
    }
    getter = table.get(pname)
    if getter is None:
        found = (_buffers.state_value(ctx, pname) or _arrays.state_value(ctx, pname)
                 or _eval.state_value(ctx, pname) or _fragment.state_value(ctx, pname)
                 or _texture.state_value(ctx, pname) or _lines.state_value(ctx, pname)
                 or _offset.state_value(ctx, pname) or _raster_pos.state_value(ctx, pname)
                 or _select.state_value(ctx, pname) or _drawpixels.state_value(ctx, pname)
                 or _accum.state_value(ctx, pname) or _feedback.state_value(ctx, pname)
                 or _multitex.state_value(ctx, pname) or _nullfns.state_value(ctx, pname))
        if found is None:
            raise Fail(GL_INVALID_ENUM)
        return found
    return getter()


def _get(ctx, pname, kind_out: str):
    try:
        pname = int(pname)
    except (TypeError, ValueError):
        raise Fail(GL_INVALID_ENUM) from None
    values, kind = _state_value(ctx, pname)
    v = np.asarray(values, dtype=np.float64 if kind in ("color", "matrix", "float") else None)
    if kind_out == "bool":
        out = (np.asarray(values, dtype=np.float64) != 0).astype(np.uint8)
    elif kind_out == "int":
        if kind in ("color", "matrix"):
            out = cv.float_to_int(v)
        elif kind == "float":
            out = cv.iround(v)
        elif kind == "uint":   # a GLuint (the stencil masks): Mesa clamps it to 2^31 − 1
            out = np.asarray([min(int(x), 0x7FFFFFFF) for x in values], dtype=np.int32)
        else:
            out = np.asarray([int(x) for x in values], dtype=np.int32)
    elif kind_out == "float":
        out = np.asarray(values, dtype=np.float64).astype(np.float32)
    else:
        out = np.asarray(values, dtype=np.float32 if kind in ("color", "matrix") else np.float64
                         ).astype(np.float64)
    if kind == "matrix":
        return out.reshape(4, 4)
    return cv.result(out)


@_command(compiled=False)
def glGetBooleanv(ctx, pname, params=None):
    return _get(ctx, pname, "bool")


@_command(compiled=False)
def glGetIntegerv(ctx, pname, params=None):
    return _get(ctx, pname, "int")


@_command(compiled=False)
def glGetFloatv(ctx, pname, params=None):
    return _get(ctx, pname, "float")


@_command(compiled=False)
def glGetDoublev(ctx, pname, params=None):
    return _get(ctx, pname, "double")


_GET_DTYPES = {"bool": np.uint8, "int": np.int32, "float": np.float32, "double": np.float64}


def _get_on_fail(kind_out: str):
    def on_fail(ctx, pname, params=None):
        try:
            values, kind = _state_value(ctx, int(pname))
        except (Fail, TypeError, ValueError):
            return _zeros(_pname_size(pname), _GET_DTYPES[kind_out])
        size = (4, 4) if kind == "matrix" else np.asarray(values).size
        return _zeros(size, _GET_DTYPES[kind_out])
    return on_fail


for _api, _kind_out in ((glGetBooleanv, "bool"), (glGetIntegerv, "int"), (glGetFloatv, "float"),
                        (glGetDoublev, "double")):
    _ON_FAIL[_api.__wrapped_impl__] = _get_on_fail(_kind_out)

glGetBoolean = glGetBooleanv
glGetInteger = glGetIntegerv
glGetFloat = glGetFloatv
glGetDouble = glGetDoublev


# ---------------------------------------------------------------------------
# glReadPixels: every GL 2.1 format/type pair, as PyOpenGL returns it (phong.gl._pixels).


@_command(compiled=False)
def glReadPixels(ctx, x, y, width, height, format, type, array=None, outputType=bytes):
    """Pixels of the window (bottom row first) as PyOpenGL returns them: see phong.gl._pixels."""
    return _pixels.read_pixels(ctx, x, y, width, height, format, type, array, outputType)


def _typed_read(suffix: str, gltype: int):
    def read(x, y, width, height, format, type=gltype, array=None, outputType=bytes):
        return glReadPixels(x, y, width, height, format, type, array, outputType)
    read.__name__ = read.__qualname__ = f"glReadPixels{suffix}"
    read.__doc__ = f"glReadPixels with type {gltype!r} by default (PyOpenGL's typed form)."
    return read


for _s, _gt in (("b", GL_BYTE), ("d", GL_DOUBLE), ("f", GL_FLOAT), ("i", GL_INT),
                ("s", GL_SHORT), ("ub", GL_UNSIGNED_BYTE), ("ui", GL_UNSIGNED_INT),
                ("us", GL_UNSIGNED_SHORT)):
    globals()[f"glReadPixels{_s}"] = _typed_read(_s, _gt)


# ---------------------------------------------------------------------------
# Buffer objects (phong.gl._buffers), the rest of vertex input (phong.gl._arrays),
# evaluators (phong.gl._eval).

for _name, _impl, _begin_ok, _compiled in _buffers.COMMANDS:
    globals()[_name] = _command(begin_ok=_begin_ok, compiled=_compiled)(_impl)
_arrays.install(globals())
_eval.install(globals())   # evaluators (phong.gl._eval)
_fragment.install(globals())   # fog, scissor, alpha test, stencil, blend, logic op
_texture.install(globals())    # texture objects, images, parameters, environment (state)
_compressed.install(globals())  # glCompressedTex*, glGetCompressedTexImage (phong.gl._compressed)
_multitex.install(globals())   # glActiveTexture, glClientActiveTexture, glMultiTexCoord*
_lines.install(globals())      # glLineWidth, glPointSize, glLineStipple, glPolygonMode (phong.gl._lines)
_clipplanes.install(globals())  # glClipPlane, glGetClipPlane (phong.gl._clipplanes)
_offset.install(globals())     # glPolygonOffset (phong.gl._offset)
_raster_pos.install(globals())  # glRasterPos*, glWindowPos* (phong.gl._raster_pos)
_bitmaps.install(globals())     # glBitmap (phong.gl._bitmaps)
_select.install(globals())      # glRenderMode, glSelectBuffer, the name stack (phong.gl._select)
_drawpixels.install(globals())  # glDrawPixels, glPixelZoom, glPixelTransfer (phong.gl._drawpixels)
_accum.install(globals())       # glAccum, glClearAccum (phong.gl._accum)
_nullfns.install(globals())     # issue 18: typed images, point parameters, queries ... (phong.gl._nullfns)


# Calls that do not end Mesa's current immediate-mode primitive (per-vertex state,
# queries, display-list calls); every other entry point does (see Context._quad_run).
_NO_FLUSH = frozenset(
    getattr(v, "__wrapped_impl__", None) for n, v in list(globals().items())
    if callable(v) and (n.startswith(("glVertex", "glNormal", "glColor", "glMaterial",
                                      "glTexCoord", "glEdgeFlag", "glIndex", "glGet", "glIs",
                                      "glSecondaryColor", "glFogCoord"))
                        and "Pointer" not in n
                        or n in ("glArrayElement", "glBegin", "glEnd", "glCallList",
                                 "glCallLists", "glGetError", "glGetString"))
) - {None}


# Calls that make the pending current vertex attributes current (Mesa's FLUSH_CURRENT):
# what glBitmap / glDrawPixels texture with (_arrays.flush_current, GL-SEMANTICS §24).
_FLUSH_CURRENT = frozenset(
    getattr(v, "__wrapped_impl__", None) for n, v in list(globals().items())
    if callable(v) and n.startswith(("glRasterPos", "glWindowPos", "glGet"))
    and n != "glGetError"
) - {None}


# ---------------------------------------------------------------------------
# The GL 1.0-2.1 names PyOpenGL exports that phong does not implement: NullFunctions,
# which raise NullFunctionError when called (as PyOpenGL's for an entry point the
# driver lacks), so programs fail loudly rather than silently; the constants phong
# lacked. Calls accepted without effect warn once (phong.gl._missing).

_missing.install(globals(), "GL")


def __getattr__(name: str):
    if name.startswith("gl") and name[2:3].isupper():  # beyond GL 2.1 (or not GL at all)
        return _missing.NullFunction(name, "GL")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = sorted(
    n for n, v in list(globals().items())
    if (n.startswith("gl") and (callable(v) or isinstance(v, _missing.NullFunction)))
    or n.startswith("GL_")
    or n.startswith("GLfloat") or n.startswith("GLdouble") or n.startswith("GLint")
    or n in ("GLboolean", "GLenum", "GLbitfield", "GLbyte", "GLubyte", "GLshort",
             "GLushort", "GLuint", "GLsizei", "GLclampf", "GLclampd", "GLvoid",
             "GLError", "GLerror", "Error", "NullFunctionError", "Constant")
)
