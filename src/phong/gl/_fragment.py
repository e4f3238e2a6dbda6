"""Per-fragment operation state (GL 2.1 §3.10, §4.1): fog, scissor, alpha test, stencil,
blending, logic op; the stencil buffer's clear.

The state lives on the Context as plain attributes (immutable tuples, so that
glPushAttrib can save them as they are); :func:`key` reads it at each draw, and
:func:`fragment_state` turns a key into the pipeline's
:class:`phong.pipeline.fragment.FragmentState` fields. The operations run in the
fragment stage's ordered path (docs/ARCHITECTURE.md, "The fragment stage").

GL's error rules as Mesa 22.3.6 applies them: an unknown enum is GL_INVALID_ENUM; a
negative scissor size or fog density GL_INVALID_VALUE; the alpha reference and the blend
and fog colours are clamped to [0, 1]; the stencil reference is clamped to [0, 2^s − 1]
when used (and when queried), its masks keep their low s bits in the test.
"""

from __future__ import annotations

import numpy as np

from phong.gl import _arrays, _texture
from phong.gl import _constants as C
from phong.gl import _convert as cv
from phong.gl._errors import GL_INVALID_VALUE, Fail, enum_arg
from phong.pipeline.fragment import Blend, Fog, Stencil, StencilFace

_F32 = np.float32

STENCIL_BITS = 8

FUNCS = {C.GL_NEVER: "never", C.GL_LESS: "less", C.GL_EQUAL: "equal", C.GL_LEQUAL: "lequal",
          C.GL_GREATER: "greater", C.GL_NOTEQUAL: "notequal", C.GL_GEQUAL: "gequal",
          C.GL_ALWAYS: "always"}
_FACTORS = {C.GL_ZERO: "zero", C.GL_ONE: "one", C.GL_SRC_COLOR: "src_color",
            C.GL_ONE_MINUS_SRC_COLOR: "one_minus_src_color", C.GL_DST_COLOR: "dst_color",
            C.GL_ONE_MINUS_DST_COLOR: "one_minus_dst_color", C.GL_SRC_ALPHA: "src_alpha",
            C.GL_ONE_MINUS_SRC_ALPHA: "one_minus_src_alpha", C.GL_DST_ALPHA: "dst_alpha",
            C.GL_ONE_MINUS_DST_ALPHA: "one_minus_dst_alpha",
            C.GL_CONSTANT_COLOR: "constant_color",
            C.GL_ONE_MINUS_CONSTANT_COLOR: "one_minus_constant_color",
            C.GL_CONSTANT_ALPHA: "constant_alpha",
            C.GL_ONE_MINUS_CONSTANT_ALPHA: "one_minus_constant_alpha",
            C.GL_SRC_ALPHA_SATURATE: "src_alpha_saturate"}
_EQUATIONS = {C.GL_FUNC_ADD: "add", C.GL_FUNC_SUBTRACT: "subtract",
              C.GL_FUNC_REVERSE_SUBTRACT: "reverse_subtract", C.GL_MIN: "min", C.GL_MAX: "max"}
_STENCIL_OPS = {C.GL_KEEP: "keep", C.GL_ZERO: "zero", C.GL_REPLACE: "replace",
                C.GL_INCR: "incr", C.GL_DECR: "decr", C.GL_INVERT: "invert",
                C.GL_INCR_WRAP: "incr_wrap", C.GL_DECR_WRAP: "decr_wrap"}
_LOGIC_OPS = {C.GL_CLEAR: "clear", C.GL_AND: "and", C.GL_AND_REVERSE: "and_reverse",
              C.GL_COPY: "copy", C.GL_AND_INVERTED: "and_inverted", C.GL_NOOP: "noop",
              C.GL_XOR: "xor", C.GL_OR: "or", C.GL_NOR: "nor", C.GL_EQUIV: "equiv",
              C.GL_INVERT: "invert", C.GL_OR_REVERSE: "or_reverse",
              C.GL_COPY_INVERTED: "copy_inverted", C.GL_OR_INVERTED: "or_inverted",
              C.GL_NAND: "nand", C.GL_SET: "set"}
_FOG_MODES = {C.GL_LINEAR: "linear", C.GL_EXP: "exp", C.GL_EXP2: "exp2"}
_FOG_SOURCES = (C.GL_FRAGMENT_DEPTH, C.GL_FOG_COORD)
_FACES = {C.GL_FRONT: (0,), C.GL_BACK: (1,), C.GL_FRONT_AND_BACK: (0, 1)}

#: Context attributes each glPushAttrib group saves (GL 2.1 Table 6.x), and their caps.
ATTRIB_GROUPS = {
    C.GL_COLOR_BUFFER_BIT: ("alpha_func", "blend_func", "blend_equation", "blend_color",
                            "logic_op"),
    C.GL_FOG_BIT: ("fog_mode", "fog_density", "fog_start", "fog_end", "fog_color",
                   "fog_index", "fog_coord_src"),
    C.GL_SCISSOR_BIT: ("scissor_box",),
    C.GL_STENCIL_BUFFER_BIT: ("stencil_func", "stencil_op", "stencil_writemask",
                              "clear_stencil"),
    C.GL_HINT_BIT: ("hints",),
    C.GL_TEXTURE_BIT: ("texture_attrib",),
}
ATTRIB_CAPS = {C.GL_FOG_BIT: (C.GL_FOG,), C.GL_SCISSOR_BIT: (C.GL_SCISSOR_TEST,),
               C.GL_STENCIL_BUFFER_BIT: (C.GL_STENCIL_TEST,),
               C.GL_TEXTURE_BIT: (C.GL_TEXTURE_1D, C.GL_TEXTURE_2D, C.GL_TEXTURE_3D,
                                  C.GL_TEXTURE_CUBE_MAP, C.GL_TEXTURE_GEN_S,
                                  C.GL_TEXTURE_GEN_T, C.GL_TEXTURE_GEN_R,
                                  C.GL_TEXTURE_GEN_Q)}

#: glHint's targets (GL 2.1 §5.6) and modes.
HINT_TARGETS = (C.GL_PERSPECTIVE_CORRECTION_HINT, C.GL_POINT_SMOOTH_HINT,
                C.GL_LINE_SMOOTH_HINT, C.GL_POLYGON_SMOOTH_HINT, C.GL_FOG_HINT,
                C.GL_GENERATE_MIPMAP_HINT, C.GL_TEXTURE_COMPRESSION_HINT,
                C.GL_FRAGMENT_SHADER_DERIVATIVE_HINT)
_HINT_MODES = (C.GL_FASTEST, C.GL_NICEST, C.GL_DONT_CARE)


def init_state(ctx) -> None:
    """GL's initial values (GL 2.1 Tables 6.8-6.21)."""
    ctx.alpha_func = (C.GL_ALWAYS, 0.0)
    ctx.blend_func = (C.GL_ONE, C.GL_ZERO, C.GL_ONE, C.GL_ZERO)   # src/dst rgb, src/dst alpha
    ctx.blend_equation = (C.GL_FUNC_ADD, C.GL_FUNC_ADD)
    ctx.blend_color = (0.0, 0.0, 0.0, 0.0)
    ctx.logic_op = C.GL_COPY
    ctx.scissor_box = (0, 0, ctx.width, ctx.height)
    # front, back; the masks start as 0xFF, Mesa's value (GL: all ones)
    ctx.stencil_func = ((C.GL_ALWAYS, 0, 0xFF), (C.GL_ALWAYS, 0, 0xFF))
    ctx.stencil_op = ((C.GL_KEEP,) * 3, (C.GL_KEEP,) * 3)
    ctx.stencil_writemask = (0xFF, 0xFF)
    ctx.clear_stencil = 0
    ctx.fog_mode = C.GL_EXP
    ctx.fog_density = 1.0
    ctx.fog_start = 0.0
    ctx.fog_end = 1.0
    ctx.fog_color = (0.0, 0.0, 0.0, 0.0)
    ctx.fog_index = 0.0
    ctx.fog_coord_src = C.GL_FRAGMENT_DEPTH
    ctx.hints = dict.fromkeys(HINT_TARGETS, C.GL_DONT_CARE)


_enum = enum_arg  # phong.gl._errors


def _clamp01(v) -> float:
    return min(max(float(v), 0.0), 1.0)


# ---------------------------------------------------------------------------
# The entry points (impl(ctx, ...); GL.py wraps them with _command).


def glBlendFunc(ctx, sfactor, dfactor):
    s, d = _enum(sfactor, _FACTORS), _enum(dfactor, _FACTORS)
    ctx.blend_func = (s, d, s, d)


def glBlendFuncSeparate(ctx, srcRGB, dstRGB, srcAlpha, dstAlpha):
    ctx.blend_func = tuple(_enum(f, _FACTORS) for f in (srcRGB, dstRGB, srcAlpha, dstAlpha))


def glBlendEquation(ctx, mode):
    m = _enum(mode, _EQUATIONS)
    ctx.blend_equation = (m, m)


def glBlendEquationSeparate(ctx, modeRGB, modeAlpha):
    ctx.blend_equation = (_enum(modeRGB, _EQUATIONS), _enum(modeAlpha, _EQUATIONS))


def glBlendColor(ctx, red, green, blue, alpha):
    ctx.blend_color = tuple(_clamp01(v) for v in (red, green, blue, alpha))


def glAlphaFunc(ctx, func, ref):
    ctx.alpha_func = (_enum(func, FUNCS), _clamp01(ref))


def glLogicOp(ctx, opcode):
    ctx.logic_op = _enum(opcode, _LOGIC_OPS)


def glScissor(ctx, x, y, width, height):
    x, y, w, h = int(x), int(y), int(width), int(height)
    if w < 0 or h < 0:
        raise Fail(GL_INVALID_VALUE)
    ctx.scissor_box = (x, y, w, h)


def _set_faces(old: tuple, faces, value) -> tuple:
    return tuple(value if i in faces else old[i] for i in range(2))


def glStencilFuncSeparate(ctx, face, func, ref, mask):
    faces = _FACES[_enum(face, _FACES)]
    ctx.stencil_func = _set_faces(ctx.stencil_func, faces,
                                  (_enum(func, FUNCS), int(ref), int(mask) & 0xFFFFFFFF))


def glStencilFunc(ctx, func, ref, mask):
    glStencilFuncSeparate(ctx, C.GL_FRONT_AND_BACK, func, ref, mask)


def glStencilOpSeparate(ctx, face, sfail, dpfail, dppass):
    faces = _FACES[_enum(face, _FACES)]
    ops = tuple(_enum(o, _STENCIL_OPS) for o in (sfail, dpfail, dppass))
    ctx.stencil_op = _set_faces(ctx.stencil_op, faces, ops)


def glStencilOp(ctx, fail, zfail, zpass):
    glStencilOpSeparate(ctx, C.GL_FRONT_AND_BACK, fail, zfail, zpass)


def glStencilMaskSeparate(ctx, face, mask):
    faces = _FACES[_enum(face, _FACES)]
    ctx.stencil_writemask = _set_faces(ctx.stencil_writemask, faces, int(mask) & 0xFFFFFFFF)


def glStencilMask(ctx, mask):
    glStencilMaskSeparate(ctx, C.GL_FRONT_AND_BACK, mask)


def glClearStencil(ctx, s):
    ctx.clear_stencil = int(s)


def glHint(ctx, target, mode):
    """Hints are state only: llvmpipe draws the same under each (GL_FOG_HINT measured,
    docs/GL-SEMANTICS.md §14)."""
    t, m = _enum(target, HINT_TARGETS), _enum(mode, _HINT_MODES)
    ctx.hints = {**ctx.hints, t: m}


_FOG_PNAMES = {C.GL_FOG_MODE: 1, C.GL_FOG_DENSITY: 1, C.GL_FOG_START: 1, C.GL_FOG_END: 1,
               C.GL_FOG_INDEX: 1, C.GL_FOG_COLOR: 4, C.GL_FOG_COORD_SRC: 1}


def _fog(ctx, pname, v: np.ndarray, integer: bool) -> None:
    pname = _enum(pname, _FOG_PNAMES)
    if pname == C.GL_FOG_MODE:
        ctx.fog_mode = _enum(v[0], _FOG_MODES)
    elif pname == C.GL_FOG_COORD_SRC:
        ctx.fog_coord_src = _enum(v[0], _FOG_SOURCES)
    elif pname == C.GL_FOG_DENSITY:
        if not float(v[0]) >= 0.0:
            raise Fail(GL_INVALID_VALUE)
        ctx.fog_density = float(_F32(v[0]))
    elif pname == C.GL_FOG_START:
        ctx.fog_start = float(_F32(v[0]))
    elif pname == C.GL_FOG_END:
        ctx.fog_end = float(_F32(v[0]))
    elif pname == C.GL_FOG_INDEX:
        ctx.fog_index = float(v[0])
    else:  # GL_FOG_COLOR: integers normalized (Table 2.9), then clamped
        c = cv.signed_to_float(v[:4], 32) if integer else v[:4]
        ctx.fog_color = tuple(_clamp01(x) for x in c)


def _fog_values(pname, params, vector: bool) -> np.ndarray:
    if not vector:
        # glFogf / glFogi: one value; Mesa passes (param, 0, 0, 0) on to glFogfv
        return np.array([float(params), 0.0, 0.0, 0.0])
    a = cv.as_array(params, np.float64).reshape(-1)
    n = _FOG_PNAMES.get(int(pname) if isinstance(pname, (int, np.integer)) else -1, 1)
    if a.size < n:
        raise ValueError(f"glFog{{f,i}}v({pname!r}) needs {n} values; got {a.size}")
    return a


def glFogf(ctx, pname, param):
    _fog(ctx, pname, _fog_values(pname, param, False), False)


def glFogi(ctx, pname, param):
    _fog(ctx, pname, _fog_values(pname, param, False), False)


def glFogfv(ctx, pname, params):
    _fog(ctx, pname, _fog_values(pname, params, True), False)


def glFogiv(ctx, pname, params):
    _fog(ctx, pname, _fog_values(pname, params, True), True)


COMMANDS = (glBlendFunc, glBlendFuncSeparate, glBlendEquation, glBlendEquationSeparate,
            glBlendColor, glAlphaFunc, glLogicOp, glScissor, glStencilFunc,
            glStencilFuncSeparate, glStencilOp, glStencilOpSeparate, glStencilMask,
            glStencilMaskSeparate, glClearStencil, glHint, glFogf, glFogi, glFogfv, glFogiv)


def install(ns: dict) -> None:
    """Wrap the entry points with GL.py's ``_command`` (display lists compile them) and
    add them to ``ns``."""
    command = ns["_command"]
    for impl in COMMANDS:
        ns[impl.__name__] = command()(impl)


# ---------------------------------------------------------------------------
# At a draw: what the fragment stage does.


def key(ctx) -> tuple:
    """The per-fragment operation state of the next draw (None for what is off), cheap
    to build and compare: the Context queues draws with equal keys together. The
    texture is the pipeline's Texture2D (cached per texture object and version)."""
    caps = ctx.caps
    if not (caps[C.GL_SCISSOR_TEST] or caps[C.GL_ALPHA_TEST] or caps[C.GL_STENCIL_TEST]
            or caps[C.GL_BLEND] or caps[C.GL_COLOR_LOGIC_OP] or caps[C.GL_FOG]
            or caps[C.GL_TEXTURE_2D] or caps[C.GL_TEXTURE_1D] or caps[C.GL_TEXTURE_CUBE_MAP]
            or caps[C.GL_TEXTURE_3D] or _other_units(ctx)):
        return _ALL_OFF   # plain geometry: one shared key, nothing built
    return (ctx.scissor_box if caps[C.GL_SCISSOR_TEST] else None,
            ctx.alpha_func if caps[C.GL_ALPHA_TEST] else None,
            (ctx.stencil_func, ctx.stencil_op, ctx.stencil_writemask)
            if caps[C.GL_STENCIL_TEST] and ctx.stencil_bits else None,
            (ctx.blend_func, ctx.blend_equation, ctx.blend_color)
            if caps[C.GL_BLEND] else None,
            ctx.logic_op if caps[C.GL_COLOR_LOGIC_OP] else None,
            (ctx.fog_mode, ctx.fog_start, ctx.fog_end, ctx.fog_density, ctx.fog_color,
             ctx.fog_coord_src) if caps[C.GL_FOG] else None,
            _texture.draw_texture(ctx))


_ALL_OFF = (None,) * 7


def _other_units(ctx) -> bool:
    """A texture unit other than the active one may texture (phong.gl._multitex)."""
    st = getattr(ctx, "_multitex", None)
    return st is not None and st.any_beyond_0


def _stencil_ref(ref: int) -> int:
    return min(max(int(ref), 0), (1 << STENCIL_BITS) - 1)


def _face(func, ops, wmask) -> StencilFace:
    low = (1 << STENCIL_BITS) - 1
    return StencilFace(func=FUNCS[func[0]], ref=_stencil_ref(func[1]), mask=func[2] & low,
                       fail=_STENCIL_OPS[ops[0]], depth_fail=_STENCIL_OPS[ops[1]],
                       depth_pass=_STENCIL_OPS[ops[2]], write_mask=wmask & low)


def fragment_state(k: tuple) -> dict:
    """:func:`key`'s value as FragmentState keyword arguments."""
    scissor, alpha, stencil, blend, logic, fog, texture = k
    out = {"scissor": scissor, "texture": texture,
           "alpha_test": None if alpha is None else (FUNCS[alpha[0]], alpha[1]),
           "logic_op": None if logic is None else _LOGIC_OPS[logic]}
    if stencil is not None:
        funcs, ops, wmasks = stencil
        out["stencil"] = Stencil(front=_face(funcs[0], ops[0], wmasks[0]),
                                 back=_face(funcs[1], ops[1], wmasks[1]))
    if blend is not None:
        f, eq, color = blend
        out["blend"] = Blend(src_rgb=_FACTORS[f[0]], dst_rgb=_FACTORS[f[1]],
                             src_alpha=_FACTORS[f[2]], dst_alpha=_FACTORS[f[3]],
                             equation_rgb=_EQUATIONS[eq[0]], equation_alpha=_EQUATIONS[eq[1]],
                             color=color)
    if fog is not None:
        mode, start, end, density, color, _src = fog
        out["fog"] = Fog(mode=_FOG_MODES[mode], start=start, end=end, density=density,
                         color=color)
    return out


def per_vertex_fog(ctx) -> bool:
    """Fog on with GL_FOG_COORD as the source: the draw keeps a fog coordinate per vertex."""
    return bool(ctx.caps[C.GL_FOG]) and ctx.fog_coord_src == C.GL_FOG_COORD


def fog_coordinates(ctx, eye: np.ndarray, given=None) -> np.ndarray | None:
    """The fog coordinate of each vertex of a draw when fog is on (GL 2.1 §3.10), else
    None: with GL_FRAGMENT_DEPTH the eye-space |z_e| of each vertex (z of the eye
    position, not divided by w, as Mesa's fixed-function vertex program takes it; the
    fragment interpolates it); with GL_FOG_COORD |c| of each vertex's fog coordinate
    (``given``: per vertex, from glFogCoord between glBegin and glEnd or the fog
    coordinate array; else the current one), as Mesa's vertex program takes it
    (docs/GL-SEMANTICS.md §14)."""
    if not ctx.caps[C.GL_FOG]:
        return None
    if ctx.fog_coord_src == C.GL_FOG_COORD:
        if given is not None and len(given) == eye.shape[0]:
            return np.abs(np.asarray(given, dtype=np.float32))
        return np.full(eye.shape[0], abs(_F32(_arrays.state(ctx).fog_coord)), dtype=np.float32)
    return np.abs(eye[:, 2]).astype(np.float32)


def scissor_rect(ctx) -> tuple[int, int, int, int]:
    """The pixels a clear writes: (x0, y0, x1, y1), the scissor box when the test is on,
    clipped to the framebuffer (GL 2.1 §4.2.3)."""
    W, H = ctx.width, ctx.height
    if not ctx.caps[C.GL_SCISSOR_TEST]:
        return 0, 0, W, H
    x, y, w, h = ctx.scissor_box
    x0, y0 = min(max(x, 0), W), min(max(y, 0), H)
    return x0, y0, max(min(x + w, W), x0), max(min(y + h, H), y0)


# ---------------------------------------------------------------------------
# Queries (glGet*): (values, kind) as GL.py's _state_value returns them.


def state_value(ctx, pname: int):
    low = (1 << STENCIL_BITS) - 1 if ctx.stencil_bits else 0
    sf, so, sw = ctx.stencil_func, ctx.stencil_op, ctx.stencil_writemask

    def ref(r: int) -> int:   # the reference as queried: clamped to [0, 2^s − 1]
        return min(max(r, 0), low)

    table = {
        C.GL_ALPHA_TEST_FUNC: lambda: ([ctx.alpha_func[0]], "enum"),
        C.GL_ALPHA_TEST_REF: lambda: ([ctx.alpha_func[1]], "color"),
        C.GL_BLEND_SRC: lambda: ([ctx.blend_func[0]], "enum"),
        C.GL_BLEND_DST: lambda: ([ctx.blend_func[1]], "enum"),
        C.GL_BLEND_SRC_RGB: lambda: ([ctx.blend_func[0]], "enum"),
        C.GL_BLEND_DST_RGB: lambda: ([ctx.blend_func[1]], "enum"),
        C.GL_BLEND_SRC_ALPHA: lambda: ([ctx.blend_func[2]], "enum"),
        C.GL_BLEND_DST_ALPHA: lambda: ([ctx.blend_func[3]], "enum"),
        C.GL_BLEND_EQUATION_RGB: lambda: ([ctx.blend_equation[0]], "enum"),
        C.GL_BLEND_EQUATION_ALPHA: lambda: ([ctx.blend_equation[1]], "enum"),
        C.GL_BLEND_COLOR: lambda: (np.array(ctx.blend_color, dtype=_F32), "color"),
        C.GL_LOGIC_OP_MODE: lambda: ([ctx.logic_op], "enum"),
        C.GL_SCISSOR_BOX: lambda: (list(ctx.scissor_box), "int"),
        C.GL_STENCIL_FUNC: lambda: ([sf[0][0]], "enum"),
        C.GL_STENCIL_REF: lambda: ([ref(sf[0][1])], "int"),
        C.GL_STENCIL_VALUE_MASK: lambda: ([sf[0][2]], "uint"),
        C.GL_STENCIL_FAIL: lambda: ([so[0][0]], "enum"),
        C.GL_STENCIL_PASS_DEPTH_FAIL: lambda: ([so[0][1]], "enum"),
        C.GL_STENCIL_PASS_DEPTH_PASS: lambda: ([so[0][2]], "enum"),
        C.GL_STENCIL_WRITEMASK: lambda: ([sw[0]], "uint"),
        C.GL_STENCIL_BACK_FUNC: lambda: ([sf[1][0]], "enum"),
        C.GL_STENCIL_BACK_REF: lambda: ([ref(sf[1][1])], "int"),
        C.GL_STENCIL_BACK_VALUE_MASK: lambda: ([sf[1][2]], "uint"),
        C.GL_STENCIL_BACK_FAIL: lambda: ([so[1][0]], "enum"),
        C.GL_STENCIL_BACK_PASS_DEPTH_FAIL: lambda: ([so[1][1]], "enum"),
        C.GL_STENCIL_BACK_PASS_DEPTH_PASS: lambda: ([so[1][2]], "enum"),
        C.GL_STENCIL_BACK_WRITEMASK: lambda: ([sw[1]], "uint"),
        C.GL_STENCIL_CLEAR_VALUE: lambda: ([ctx.clear_stencil], "int"),
        C.GL_STENCIL_BITS: lambda: ([ctx.stencil_bits], "int"),
        C.GL_FOG_MODE: lambda: ([ctx.fog_mode], "enum"),
        C.GL_FOG_DENSITY: lambda: ([ctx.fog_density], "float"),
        C.GL_FOG_START: lambda: ([ctx.fog_start], "float"),
        C.GL_FOG_END: lambda: ([ctx.fog_end], "float"),
        C.GL_FOG_INDEX: lambda: ([ctx.fog_index], "float"),
        C.GL_FOG_COLOR: lambda: (np.array(ctx.fog_color, dtype=_F32), "color"),
        C.GL_FOG_COORD_SRC: lambda: ([ctx.fog_coord_src], "enum"),
        **{t: (lambda t=t: ([ctx.hints[t]], "enum")) for t in HINT_TARGETS},
    }
    getter = table.get(pname)
    return None if getter is None else getter()

