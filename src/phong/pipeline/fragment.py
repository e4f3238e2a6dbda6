"""The fragment stage (GL 2.1 §3.8-§4.1): per-fragment operations in submission order.

GL applies, to every fragment a primitive produces and in the order primitives are
submitted: texturing (§3.8), colour sum (§3.9), fog (§3.10), then the per-fragment
operations on the framebuffer: scissor, alpha test, stencil test, depth test (§4.1.2-
§4.1.6), blending, dithering, logic op (§4.1.8-§4.1.10), and the write masks (§4.2.2).

Two paths run it (docs/ARCHITECTURE.md, "The fragment stage"):

- the **visibility-buffer path** (:mod:`phong.pipeline.raster` + :mod:`phong.pipeline.resolve`):
  one winning fragment per pixel, coloured once at the end. Exact whenever what a pixel
  ends up holding depends only on the last fragment that passes the depth test: no
  blending, alpha test, stencil or logic op (texturing, colour sum and fog are functions
  of the fragment alone, and so can run on the winner);
- the **ordered path** (here): every fragment of every bin entry, tile by tile, entries in
  submission order, each through the enabled operations in GL's order against the
  framebuffer: colour sum, fog, scissor, alpha test, stencil, depth test and mask,
  blending (llvmpipe's unorm8 arithmetic) or logic op, colour mask (see
  ``ordered_tiles``; measured semantics in docs/GL-SEMANTICS.md §14), after texturing;
  untextured draws run ``ordered_plain_tiles``, the same operations written out on
  scalars (faster, the same values).

Texturing and fog with none of the operations after them (no scissor, alpha test,
stencil, blending or logic op, every channel written) are a function of the fragment alone:
the GL layer runs them on the visibility path's winners
(:func:`phong.pipeline.texturing.shade_visible`, this module's values bit for bit).

:func:`choose_path` picks the path per draw from its :class:`FragmentState`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from phong.pipeline.pixel import clamp01, lerp3, pixel_weights, swapped_weights
from phong.pipeline.raster._kernels import (
    FIX,
    SMALL,
    _clamp_span,
    _depth_pass,
    _edge,
    _entry_setup,
    _setup,
    _tile_rect,
    _zplane,
    coverage_setup,
    entry_map,
    entry_row,
)
from phong.pipeline.raster.core import DEPTH_FUNCS, TILE, Binned
from phong.pipeline.raster.tables import (
    ENTRY_COLS,
    INV_W,
    TRI,
    V_XW,
    V_YW,
    VMAP,
)
from phong.pipeline.texmodes import TEX_MIN_FILTERS, TEX_WRAPS
from phong.runtime.jit import borrowing, fetch_add, helper, smax, smin
from phong.runtime.layout import Layout
from phong.runtime.prefetch import prefetch1, prefetch2
from phong.runtime.threads import interleave, n_threads, ro, run_parts, run_shared

__all__ = ["FragmentState", "Blend", "Stencil", "StencilFace", "Fog", "Texture2D", "choose_path",
           "draw_ordered", "ORDERED", "VISIBILITY", "BLEND_FACTORS", "BLEND_EQUATIONS",
           "STENCIL_OPS", "LOGIC_OPS", "FOG_MODES", "COMPARE_FUNCS"]

VISIBILITY, ORDERED = "visibility", "ordered"

#: GL's comparison functions (depth, alpha and stencil tests), as bit masks less = 1,
#: equal = 2, greater = 4 (the GL enum minus GL_NEVER): the depth test's table.
COMPARE_FUNCS = DEPTH_FUNCS
#: glBlendFunc's factors (GL 2.1 Table 4.2).
BLEND_FACTORS = {"zero": 0, "one": 1, "src_color": 2, "one_minus_src_color": 3,
                 "dst_color": 4, "one_minus_dst_color": 5, "src_alpha": 6,
                 "one_minus_src_alpha": 7, "dst_alpha": 8, "one_minus_dst_alpha": 9,
                 "constant_color": 10, "one_minus_constant_color": 11, "constant_alpha": 12,
                 "one_minus_constant_alpha": 13, "src_alpha_saturate": 14}
#: glBlendEquation's modes (GL 2.1 Table 4.1).
BLEND_EQUATIONS = {"add": 0, "subtract": 1, "reverse_subtract": 2, "min": 3, "max": 4}
#: glStencilOp's operations (GL 2.1 §4.1.5).
STENCIL_OPS = {"keep": 0, "zero": 1, "replace": 2, "incr": 3, "decr": 4, "invert": 5,
               "incr_wrap": 6, "decr_wrap": 7}
#: glLogicOp's operations (GL 2.1 Table 4.3), numbered as GL's enums minus GL_CLEAR.
LOGIC_OPS = {"clear": 0, "and": 1, "and_reverse": 2, "copy": 3, "and_inverted": 4,
             "noop": 5, "xor": 6, "or": 7, "nor": 8, "equiv": 9, "invert": 10,
             "or_reverse": 11, "copy_inverted": 12, "or_inverted": 13, "nand": 14, "set": 15}
#: glFog's GL_FOG_MODE (GL 2.1 §3.10).
FOG_MODES = {"linear": 1, "exp": 2, "exp2": 3}


def _choice(name: str, value, table) -> int:
    if value not in table:
        raise ValueError(f"{name} must be one of {tuple(table)}; got {value!r}")
    return table[value]


def _unit4(name: str, value) -> tuple[float, float, float, float]:
    v = tuple(float(x) for x in value)
    if len(v) != 4 or not all(np.isfinite(v)):
        raise ValueError(f"{name} must be 4 finite numbers; got {value!r}")
    return v


@dataclass(frozen=True)
class Blend:
    """Blending (GL 2.1 §4.1.8): glBlendFuncSeparate's four factors (BLEND_FACTORS
    names), glBlendEquationSeparate's two modes (BLEND_EQUATIONS), glBlendColor."""

    src_rgb: str = "one"
    dst_rgb: str = "zero"
    src_alpha: str = "one"
    dst_alpha: str = "zero"
    equation_rgb: str = "add"
    equation_alpha: str = "add"
    color: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        for f in ("src_rgb", "dst_rgb", "src_alpha", "dst_alpha"):
            _choice(f, getattr(self, f), BLEND_FACTORS)
        for f in ("equation_rgb", "equation_alpha"):
            _choice(f, getattr(self, f), BLEND_EQUATIONS)
        object.__setattr__(self, "color", _unit4("color", self.color))


@dataclass(frozen=True)
class StencilFace:
    """One face's stencil state (GL 2.1 §4.1.5): glStencilFunc(func, ref, mask),
    glStencilOp(fail, depth_fail, depth_pass) (STENCIL_OPS names), glStencilMask."""

    func: str = "always"
    ref: int = 0
    mask: int = 0xFF
    fail: str = "keep"
    depth_fail: str = "keep"
    depth_pass: str = "keep"
    write_mask: int = 0xFF

    def __post_init__(self) -> None:
        _choice("func", self.func, COMPARE_FUNCS)
        for f in ("fail", "depth_fail", "depth_pass"):
            _choice(f, getattr(self, f), STENCIL_OPS)
        for f in ("ref", "mask", "write_mask"):
            v = getattr(self, f)
            if not isinstance(v, (int, np.integer)) or not 0 <= int(v) <= 0xFF:
                raise ValueError(f"{f} must be an integer in [0, 255] (8 stencil bits); "
                                 f"got {v!r}")


@dataclass(frozen=True)
class Stencil:
    """The stencil test of front- and back-facing fragments (glStencil*Separate)."""

    front: StencilFace = StencilFace()
    back: StencilFace = StencilFace()


@dataclass(frozen=True)
class Fog:
    """Fog (GL 2.1 §3.10): mode (FOG_MODES), start, end, density, colour. The fog
    coordinate per vertex is the draw's (draw_ordered's ``fog``)."""

    mode: str = "exp"
    start: float = 0.0
    end: float = 1.0
    density: float = 1.0
    color: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        _choice("mode", self.mode, FOG_MODES)
        for f in ("start", "end", "density"):
            if not np.isfinite(float(getattr(self, f))):
                raise ValueError(f"{f} must be finite; got {getattr(self, f)!r}")
        if float(self.density) < 0:
            raise ValueError(f"density must be >= 0; got {self.density!r}")
        object.__setattr__(self, "color", _unit4("color", self.color))


@dataclass(frozen=True, eq=False)
class Texture2D:
    """The bound 2D texture and environment of a draw (GL 2.1 §3.8): ``texels`` (h, w, 4)
    uint8, row 0 = bottom, luminance / intensity already spread over r, g, b (and a for
    intensity) as the base format (TEX_BASES name) reads them; wrap modes (TEX_WRAPS),
    one filter (TEX_FILTERS), the environment mode (TEX_ENVS) and colour, the border
    colour. Mipmapping (§3.8.8): ``levels`` the images below ``texels`` (each half the
    last), ``min_filter`` (TEX_MIN_FILTERS; None: ``filter`` for both), the level of
    detail's bias and [min_lod, max_lod] clamp as llvmpipe applies them
    (docs/GL-SEMANTICS.md §14). ``combine`` for env "combine": (rgb function, alpha
    function, rgb sources ×3, alpha sources ×3, rgb operands ×3, alpha operands ×3, rgb
    scale, alpha scale), names of TEX_COMBINE_FUNCS / SOURCES / OPERANDS. ``dim`` 1: a 1D
    texture (one row; t is not used); 3: a 3D texture (``texels`` and ``levels`` (d, h,
    w, 4), ``wrap_r`` for r); 6: a cube map, ``texels`` its +X face and ``faces``
    the −X, +Y, −Y, +Z, −Z ones, ``levels`` the levels below, six faces each in that
    order."""

    texels: np.ndarray
    base: str = "rgba"
    wrap_s: str = "repeat"
    wrap_t: str = "repeat"
    filter: str = "linear"
    env: str = "modulate"
    env_color: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    border: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    levels: tuple = ()
    min_filter: str | None = None
    lod_bias: float = 0.0
    min_lod: float = -1000.0
    max_lod: float = 1000.0
    combine: tuple | None = None
    dim: int = 2
    faces: tuple = ()
    wrap_r: str = "repeat"
    # a texture of more than 8 bits (docs/GL-SEMANTICS.md §27): the bits of each RGBA
    # channel, texels and levels then uint16 stored values v (a channel not stored: v 1
    # or 0 with bits 0), sampled in float as v / (2^b − 1)
    wide: tuple = ()
    # a texture with channels of fewer than 8 bits (RGB5, RGBA4, R3_G3_B2 …): their bits;
    # texels as the 8-bit sampler expands them, the float sampler taking v / (2^b − 1)
    narrow: tuple = ()

    def __post_init__(self) -> None:
        if self.dim not in (1, 2, 3, 6):
            raise ValueError(f"dim must be 1, 2, 3 or 6 (a cube map); got {self.dim!r}")
        _choice("wrap_r", self.wrap_r, TEX_WRAPS)
        if (self.dim == 6) != (len(self.faces) == 5):
            raise ValueError(f"a cube map (dim 6) takes the 5 faces after +X in faces; got "
                             f"dim {self.dim!r} with {len(self.faces)} faces")
        t = np.asarray(self.texels)
        nd = 4 if self.dim == 3 else 3
        kind = np.uint16 if self.wide else np.uint8
        if t.ndim != nd or t.shape[-1] != 4 or t.dtype != kind or 0 in t.shape:
            raise ValueError(f"texels must be a non-empty ({'d, ' if nd == 4 else ''}h, w, 4) "
                             f"{np.dtype(kind)} array; got {t.dtype} {t.shape}")
        _choice("base", self.base, TEX_BASES)
        _choice("wrap_s", self.wrap_s, TEX_WRAPS)
        _choice("wrap_t", self.wrap_t, TEX_WRAPS)
        _choice("filter", self.filter, TEX_FILTERS)
        if self.min_filter is not None:
            _choice("min_filter", self.min_filter, TEX_MIN_FILTERS)
        for k, lv in enumerate(self.levels):
            lv = np.asarray(lv)
            if lv.ndim != nd or lv.shape[-1] != 4 or lv.dtype != kind or 0 in lv.shape:
                raise ValueError(f"levels[{k}] must be a non-empty (h, w, 4) {np.dtype(kind)} "
                                 f"array; "
                                 f"got {lv.dtype} {lv.shape}")
        _choice("env", self.env, TEX_ENVS)
        object.__setattr__(self, "env_color", _unit4("env_color", self.env_color))
        object.__setattr__(self, "border", _unit4("border", self.border))


@dataclass(frozen=True)
class FragmentState:
    """What the fragment stage does to one draw's fragments (GL's state at the draw).

    ``color_mask``: (r, g, b, a) channels written (glColorMask); ``depth_mask``: the depth
    buffer is written where the test passes (glDepthMask); ``depth_test`` / ``depth_func``
    (glDepthFunc's name, see phong.pipeline.raster.DEPTH_FUNCS). The operations below
    are off when None: ``scissor`` (x, y, width, height) window rectangle (§4.1.2);
    ``alpha_test`` (func name, reference in [0, 1]) (§4.1.4); ``stencil`` (§4.1.5, needs
    a stencil buffer); ``blend`` (§4.1.8); ``logic_op`` (a LOGIC_OPS name, §4.1.10; it
    replaces blending); ``fog`` (§3.10); ``texture`` (§3.8: a Texture2D for unit 0, or a
    tuple of Texture2D / None per texture unit, applied in order, §3.8.13;
    draw_ordered's ``texcoord`` per vertex and unit). Any of them makes :func:`choose_path` answer ORDERED.
    """

    depth_test: bool = True
    depth_func: str = "less"
    depth_mask: bool = True
    color_mask: tuple[bool, bool, bool, bool] = (True, True, True, True)
    scissor: tuple[int, int, int, int] | None = None
    alpha_test: tuple[str, float] | None = None
    stencil: Stencil | None = None
    blend: Blend | None = None
    logic_op: str | None = None
    fog: Fog | None = None
    texture: Texture2D | tuple | None = None

    def __post_init__(self) -> None:
        if self.scissor is not None:
            x, y, w, h = (int(v) for v in self.scissor)
            if w < 0 or h < 0:
                raise ValueError(f"scissor width and height must be >= 0; got {self.scissor!r}")
            object.__setattr__(self, "scissor", (x, y, w, h))
        if self.alpha_test is not None:
            func, ref = self.alpha_test
            _choice("alpha_test func", func, COMPARE_FUNCS)
            object.__setattr__(self, "alpha_test", (func, min(max(float(ref), 0.0), 1.0)))
        if self.logic_op is not None:
            _choice("logic_op", self.logic_op, LOGIC_OPS)

    @property
    def masks_all(self) -> bool:
        return all(self.color_mask)

    @property
    def per_fragment_ops(self) -> bool:
        """An operation beyond depth test and masks is on."""
        return any(v is not None for v in (self.scissor, self.alpha_test, self.stencil,
                                           self.blend, self.logic_op, self.fog,
                                           self.texture))


def choose_path(state: FragmentState) -> str:
    """VISIBILITY when the last passing fragment of each pixel decides its value, every
    channel is written and no per-fragment operation beyond the depth test is on; else
    ORDERED. (Per-channel masks are exact on the visibility path too, by restoring the
    masked channels of the pixels written; the ordered path does it per fragment.)
    Scissor and fog would be exact on the visibility path as well; they take the
    ordered path, which implements them, so that opaque geometry without them keeps the
    visibility path's code untouched."""
    return VISIBILITY if state.masks_all and not state.per_fragment_ops else ORDERED


# The operations' state as the kernel reads it: one int64 row and one float64 row.
OPS = Layout("fragment ops", scissor=4, alpha_func=1, alpha_ref=1, stencil=1,
             stencil_front=7, stencil_back=7, blend=1, blend_eq=2, blend_factors=4,
             blend_color=4, logic_op=1, fog=1)
# fog as Mesa's fixed-function fragment code evaluates it (docs/GL-SEMANTICS.md §14):
# linear f = c·scale + bias, exp f = 2^−(c·k_exp), exp2 f = 2^−((c·k_exp2)²), float32
FOG_PARAMS = Layout("fog params", scale=1, bias=1, k_exp=1, k_exp2=1, color=4)
O_SCISSOR, O_ALPHA_FUNC, O_ALPHA_REF, O_STENCIL = OPS.scissor, OPS.alpha_func, OPS.alpha_ref, OPS.stencil
O_ST_FRONT, O_ST_BACK = OPS.stencil_front, OPS.stencil_back
O_BLEND, O_BLEND_EQ, O_BLEND_F, O_BLEND_C = OPS.blend, OPS.blend_eq, OPS.blend_factors, OPS.blend_color
O_LOGIC, O_FOG = OPS.logic_op, OPS.fog
F_SCALE, F_BIAS, F_KEXP, F_KEXP2, F_COLOR = (FOG_PARAMS.scale, FOG_PARAMS.bias,
                                             FOG_PARAMS.k_exp, FOG_PARAMS.k_exp2,
                                             FOG_PARAMS.color)
# the texture (§3.8) as the kernel reads it: an int64 row and a float64 row (environment
# colour, border colour)
TEX = Layout("texture", on=1, w=1, h=1, wrap_s=1, wrap_t=1, filter=1, env=1, base=1,
             lod=1, min_filter=1, mip=1, last=1, lod_adjust=1, lod_equal=1, comb_rgb=1,
             comb_a=1, csrc=6, cop=6, lbase=1, dim=1, wrap_r=1, d=1, wide=1)
T_ON, T_W, T_H, T_WRAP_S, T_WRAP_T, T_FILTER, T_ENV, T_BASE = (
    TEX.on, TEX.w, TEX.h, TEX.wrap_s, TEX.wrap_t, TEX.filter, TEX.env, TEX.base)
T_LOD, T_MINF, T_MIP, T_LAST, T_ADJ, T_EQ = (TEX.lod, TEX.min_filter, TEX.mip, TEX.last,
                                             TEX.lod_adjust, TEX.lod_equal)
T_COMB_RGB, T_COMB_A, T_CSRC, T_COP = TEX.comb_rgb, TEX.comb_a, TEX.csrc, TEX.cop
T_LBASE, T_DIM, T_WRAP_R, T_D, T_WIDE = TEX.lbase, TEX.dim, TEX.wrap_r, TEX.d, TEX.wide
# tenv: env colour 0..3, border 4..7, lod bias, min lod, max lod, RGB and alpha scale;
# E_WIDE: 1 for a texture of more than 8 bits, 2 fewer (Texture2D.wide / narrow), then
# the channel scales 1/(2^b − 1) and (narrow) the shifts 8 − b
E_BIAS, E_MINLOD, E_MAXLOD, E_RGB_SCALE, E_A_SCALE, E_WIDE = 8, 9, 10, 11, 12, 13
TENV_SIZE = 22
#: GL_COMBINE (§3.8.13, Table 3.23-3.25): functions, sources and operands as numbered here
TEX_COMBINE_FUNCS = {"replace": 0, "modulate": 1, "add": 2, "add_signed": 3,
                     "interpolate": 4, "subtract": 5, "dot3_rgb": 6, "dot3_rgba": 7}
TEX_COMBINE_SOURCES = {"texture": 0, "constant": 1, "primary_color": 2, "previous": 3,
                       "zero": 4, "one": 5,
                       **{f"texture{n}": 6 + n for n in range(8)}}   # GL_TEXTUREn
TEX_COMBINE_OPERANDS = {"src_color": 0, "one_minus_src_color": 1, "src_alpha": 2,
                        "one_minus_src_alpha": 3}
#: wrap modes, filters, environment modes and base formats as the kernel numbers them
#: (wrap modes and minification filters: phong.pipeline.texmodes)
TEX_FILTERS = {"nearest": 0, "linear": 1}
TEX_ENVS = {"modulate": 0, "decal": 1, "blend": 2, "replace": 3, "add": 4, "combine": 5}
TEX_BASES = {"alpha": 0, "luminance": 1, "luminance_alpha": 2, "intensity": 3, "rgb": 4,
             "rgba": 5}
# a stencil face's 7 values: func, ref, mask, fail, depth fail, depth pass, write mask
S_FUNC, S_REF, S_MASK, S_FAIL, S_ZFAIL, S_ZPASS, S_WMASK = range(7)


def _u8(v: float) -> int:
    """A [0, 1] value as llvmpipe converts it to unorm8: rint(v·255) in float32."""
    return int(np.rint(np.float32(min(max(v, 0.0), 1.0)) * np.float32(255)))


def fog_params(fog: Fog) -> tuple[float, float, float, float]:
    """(scale, bias, k_exp, k_exp2) of ``fog`` in float32, as Mesa derives them
    (STATE_FOG_PARAMS_OPTIMIZED): scale = −1/(end − start) (1 when end = start), bias =
    end·(−scale), k_exp = density·log2(e), k_exp2 = density/√ln 2."""
    f32 = np.float32
    start, end = f32(fog.start), f32(fog.end)
    scale = f32(1.0) if end == start else f32(f32(-1.0) / f32(end - start))
    bias = f32(end * -scale)
    k_exp = f32(float(f32(fog.density)) * 1.4426950408889634)
    k_exp2 = f32(float(f32(fog.density)) * 1.201122408786449815)
    return float(scale), float(bias), float(k_exp), float(k_exp2)


def _stencil_row(f: StencilFace) -> list[int]:
    return [COMPARE_FUNCS[f.func], f.ref, f.mask, STENCIL_OPS[f.fail],
            STENCIL_OPS[f.depth_fail], STENCIL_OPS[f.depth_pass], f.write_mask]


def pack_ops(state: FragmentState, width: int, height: int,
             has_stencil: bool) -> tuple[np.ndarray, np.ndarray]:
    """``state``'s per-fragment operations as the kernel's (OPS int64, FOG_PARAMS
    float64) rows. The scissor box becomes pixel bounds [x0, x1) × [y0, y1) clipped to
    the framebuffer (the whole of it when the test is off)."""
    ops = np.zeros(OPS.size, np.int64)
    fp = np.zeros(FOG_PARAMS.size, np.float64)
    x0, y0, x1, y1 = 0, 0, width, height
    if state.scissor is not None:
        x, y, w, h = state.scissor
        x0, y0 = max(x, 0), max(y, 0)
        x1, y1 = max(min(x + w, width), x0), max(min(y + h, height), y0)
    ops[O_SCISSOR:O_SCISSOR + 4] = (x0, y0, x1, y1)
    ops[O_ALPHA_FUNC] = -1
    if state.alpha_test is not None:
        ops[O_ALPHA_FUNC] = COMPARE_FUNCS[state.alpha_test[0]]
        ops[O_ALPHA_REF] = _u8(state.alpha_test[1])  # compared in 8 bits (measured)
    if state.stencil is not None and has_stencil:
        ops[O_STENCIL] = 1
        ops[O_ST_FRONT:O_ST_FRONT + 7] = _stencil_row(state.stencil.front)
        ops[O_ST_BACK:O_ST_BACK + 7] = _stencil_row(state.stencil.back)
    ops[O_LOGIC] = -1
    if state.logic_op is not None:
        ops[O_LOGIC] = LOGIC_OPS[state.logic_op]
    elif state.blend is not None:
        b = state.blend
        ops[O_BLEND] = 1
        ops[O_BLEND_EQ:O_BLEND_EQ + 2] = (BLEND_EQUATIONS[b.equation_rgb],
                                          BLEND_EQUATIONS[b.equation_alpha])
        ops[O_BLEND_F:O_BLEND_F + 4] = [BLEND_FACTORS[f] for f in
                                        (b.src_rgb, b.dst_rgb, b.src_alpha, b.dst_alpha)]
        ops[O_BLEND_C:O_BLEND_C + 4] = [_u8(c) for c in b.color]
    if state.fog is not None:
        f = state.fog
        ops[O_FOG] = FOG_MODES[f.mode]
        fp[:F_COLOR] = fog_params(f)
        fp[F_COLOR:F_COLOR + 4] = [min(max(c, 0.0), 1.0) for c in f.color]
    return ops, fp


# -- the operations, per fragment (GL 2.1 §3.10, §4.1) --------------------------------


#: GL's comparison ``a func b`` (func: COMPARE_FUNCS bits): the depth test's own kernel
_compare = _depth_pass


@njit(cache=True, inline="always")
def _mul8(a, b):
    """a·b/255 of two unorm8 values as llvmpipe computes it (lp_build_mul_norm, exact
    for 8 bits: (ab + (ab >> 8) + 128) >> 8; measured bit for bit)."""
    ab = a * b
    return (ab + (ab >> 8) + 128) >> 8


@njit(cache=True, inline="always")
def _factor8(code, s, sa, d, da, c, ca, alpha):
    """A blend factor (BLEND_FACTORS code) in unorm8 for a channel whose source,
    destination and constant values are s, d, c (GL 2.1 Table 4.2); ``alpha``: the alpha
    channel's factor (SRC_ALPHA_SATURATE is 1 there)."""
    if code == 0:
        return 0
    if code == 1:
        return 255
    if code == 2:
        return s
    if code == 3:
        return 255 - s
    if code == 4:
        return d
    if code == 5:
        return 255 - d
    if code == 6:
        return sa
    if code == 7:
        return 255 - sa
    if code == 8:
        return da
    if code == 9:
        return 255 - da
    if code == 10:
        return c
    if code == 11:
        return 255 - c
    if code == 12:
        return ca
    if code == 13:
        return 255 - ca
    if alpha:
        return 255
    return smin(sa, 255 - da)


@njit(cache=True, inline="always")
def _blend8(eq, fs, fd, s, d):
    """One channel's blend equation (GL 2.1 §4.1.8) in unorm8, saturating."""
    if eq == 3:
        return smin(s, d)
    if eq == 4:
        return smax(s, d)
    a = _mul8(s, fs)
    b = _mul8(d, fd)
    if eq == 0:
        return smin(a + b, 255)
    if eq == 1:
        return smax(a - b, 0)
    return smax(b - a, 0)


@njit(cache=True, inline="always")
def _logic8(op, s, d):
    """glLogicOp's operation (LOGIC_OPS code, GL 2.1 Table 4.3) on 8-bit values."""
    if op == 0:
        r = 0
    elif op == 1:
        r = s & d
    elif op == 2:
        r = s & ~d
    elif op == 3:
        r = s
    elif op == 4:
        r = ~s & d
    elif op == 5:
        r = d
    elif op == 6:
        r = s ^ d
    elif op == 7:
        r = s | d
    elif op == 8:
        r = ~(s | d)
    elif op == 9:
        r = ~(s ^ d)
    elif op == 10:
        r = ~d
    elif op == 11:
        r = s | ~d
    elif op == 12:
        r = ~s
    elif op == 13:
        r = ~s | d
    elif op == 14:
        r = ~(s & d)
    else:
        r = 255
    return r & 255


@njit(cache=True, inline="always")
def _stencil_op(op, s, ref):
    """glStencilOp's operation (STENCIL_OPS code) on an 8-bit stencil value."""
    if op == 0:
        return s
    if op == 1:
        return 0
    if op == 2:
        return ref
    if op == 3:
        return smin(s + 1, 255)
    if op == 4:
        return smax(s - 1, 0)
    if op == 5:
        return ~s & 255
    if op == 6:
        return (s + 1) & 255
    return (s - 1) & 255


@njit(cache=True, inline="always")
def _stencil_write(stencil, p, ops, base, op, s):
    """stencil[p] ← the operation's result under the face's write mask."""
    w = ops[base + S_WMASK]
    r = _stencil_op(ops[base + op], s, ops[base + S_REF])
    stencil[p] = np.uint8((s & ~w) | (r & w))


@njit(cache=True, inline="always")
def _fog_factor(mode, c, fp):
    """f of fog coordinate c (GL 2.1 §3.10, eqs. 3.24-3.26) in Mesa's form (fog_params),
    clamped to [0, 1], float32."""
    c = np.float32(c)
    if mode == 1:
        f = c * np.float32(fp[F_SCALE]) + np.float32(fp[F_BIAS])
    elif mode == 2:
        f = np.exp2(-(c * np.float32(fp[F_KEXP])))
    else:
        t = c * np.float32(fp[F_KEXP2])
        f = np.exp2(-(t * t))
    return clamp01(np.float32(f))


@njit(cache=True, inline="always")
def _fragment_color(attr, i0, i1, i2, prov, flat, split, b0, b1, b2, c):
    """Channel c of the fragment's colour, unclamped: the provoking vertex's (flat, GL
    2.1 §2.14.7) or the perspective-correct interpolation of the vertex colours (§3.5.1)
    (c + 4: the secondary colour, interpolated apart)."""
    if flat:
        return attr[prov, c]
    return lerp3(b0, b1, b2, attr[i0, c], attr[i1, c], attr[i2, c])


@njit(cache=True, inline="always")
def _to8(v):
    """A colour channel in [0, 1] as llvmpipe converts it to unorm8 (float32 product,
    rounded to nearest even; measured)."""
    return np.int64(np.rint(np.float32(v) * np.float32(255.0)))


@njit(cache=True, inline="always")
def _wrap(i, n, mode):
    """Texel index i of a row of n under a wrap mode (TEX_WRAPS code); -1: the border.
    (For a power of two n, i % n is i & (n − 1), without the integer division.)"""
    pot = (n & (n - 1)) == 0
    if mode == 0:   # REPEAT
        return i & (n - 1) if pot else i % n
    if mode == 3:   # MIRRORED_REPEAT
        m = i & (2 * n - 1) if pot else i % (2 * n)
        return m if m < n else 2 * n - 1 - m
    if mode == 2 and (i < 0 or i >= n):   # CLAMP_TO_BORDER
        return -1
    return smin(smax(i, 0), n - 1)   # CLAMP_TO_EDGE (and CLAMP's nearest texel)


@njit(cache=True, inline="always")
def _nearest8(x, n, mode):
    """NEAREST's texel index of normalized coordinate x over n texels in llvmpipe's 8-bit
    (AoS) sampler: ⌊x·n⌋ wrapped; REPEAT on a size not a power of two takes the fraction
    of x first, clamped below 1, then ⌊fract(x)·n⌋ (lp_build_sample_wrap_nearest_int:
    fract_safe, then the multiply; docs/GL-SEMANTICS.md §24)."""
    if mode == 0 and (n & (n - 1)) != 0:
        f = smin(np.float32(x - np.float32(np.floor(x))), np.float32(0.99999994))
        return np.int64(np.float32(f * np.float32(n)))
    return _wrap(np.int64(np.floor(x * np.float32(n))), n, mode)


@njit(cache=True, inline="always")
def _coord88(x, n, mode):
    """LINEAR's 8.8 fixed-point coordinate u = rint(x·n·256) − 128 in llvmpipe's 8-bit
    sampler (texel u >> 8, weight u & 255); REPEAT on a size not a power of two wraps the
    fraction of x first (lp_build_coord_repeat_npot_linear_int: rint(fract(x)·n·256) −
    128, the texels then wrapped as usual; docs/GL-SEMANTICS.md §24)."""
    if mode == 0 and (n & (n - 1)) != 0:
        f = np.float32(x - np.float32(np.floor(x)))
        return np.int64(np.rint(np.float32(f * np.float32(n)) * np.float32(256))) - 128
    return np.int64(np.rint(x * np.float32(n * 256))) - 128


@njit(cache=True, inline="always")
def _fetch(tex, tlev, lv, tenv, i, j, c):
    """Texel (i, j) of level lv, channel c, as an 8-bit value; the border colour outside
    (index -1). tex: every level's texels, row after row ((N, 4) uint8), tlev[lv] its
    (offset, width, height)."""
    if i < 0 or j < 0:
        return np.int64(np.rint(np.float32(tenv[4 + c]) * np.float32(255.0)))
    return np.int64(tex[tlev[lv, 0] + j * tlev[lv, 1] + i, c])


@njit(cache=True, inline="always")
def _lerp8(w, a, b):
    """llvmpipe's 8-bit texel lerp with an 8-bit weight: a + ((w·(b − a) + 128) >> 8)."""
    return a + ((w * (b - a) + 128) >> 8)


@njit(cache=True, inline="always")
def _sample(tex, tlev, lv, filt, tops, tenv, s, t, c):
    """Channel c of level lv at (s, t) as an 8-bit value, as llvmpipe filters an RGBA8
    texture (docs/GL-SEMANTICS.md §14): NEAREST (filt 0) the texel floor(s·w); LINEAR in
    8.8 fixed point, u = rint(s·w·256) − 128, weights its low 8 bits, lerped in s then t."""
    tw, th = tlev[lv, 1], tlev[lv, 2]
    ws, wt = tops[T_WRAP_S], tops[T_WRAP_T]
    if filt == 0:
        i, j = _nearest8(s, tw, ws), _nearest8(t, th, wt)
        return _fetch(tex, tlev, lv, tenv, i, j, c)
    if ws == 1:   # CLAMP: the coordinate clamped to [0, 1], the border beyond the edge
        s = smin(smax(s, np.float32(0.0)), np.float32(1.0))
    if wt == 1:
        t = smin(smax(t, np.float32(0.0)), np.float32(1.0))
    u, v = _coord88(s, tw, ws), _coord88(t, th, wt)
    i0, j0, fu, fv = u >> 8, v >> 8, u & 255, v & 255
    wsb = 2 if ws == 1 else ws   # CLAMP's linear filter reaches the border colour
    wtb = 2 if wt == 1 else wt
    ia, ib = _wrap(i0, tw, wsb), _wrap(i0 + 1, tw, wsb)
    ja, jb = _wrap(j0, th, wtb), _wrap(j0 + 1, th, wtb)
    top = _lerp8(fu, _fetch(tex, tlev, lv, tenv, ia, ja, c),
                 _fetch(tex, tlev, lv, tenv, ib, ja, c))
    bot = _lerp8(fu, _fetch(tex, tlev, lv, tenv, ia, jb, c),
                 _fetch(tex, tlev, lv, tenv, ib, jb, c))
    return _lerp8(fv, top, bot)


@njit(cache=True, inline="always")
def _sample3(tex, tlev, lv, filt, tops, tenv, s, t, r, c):
    """Channel c of 3D level lv at (s, t, r) as an 8-bit value: the 2D filter of
    _sample on the slices (rows k·h.. of the level), NEAREST the slice floor(r·d), LINEAR
    lerped between two slices with the same 8.8 weights in r (llvmpipe's lerp_3d)."""
    tw, th, td = tlev[lv, 1], tlev[lv, 2], tlev[lv, 3]
    ws, wt, wr = tops[T_WRAP_S], tops[T_WRAP_T], tops[T_WRAP_R]
    if filt == 0:
        i, j, k = _nearest8(s, tw, ws), _nearest8(t, th, wt), _nearest8(r, td, wr)
        if k < 0:
            j = -1
        return _fetch(tex, tlev, lv, tenv, i, j if j < 0 else k * th + j, c)
    if ws == 1:
        s = smin(smax(s, np.float32(0.0)), np.float32(1.0))
    if wt == 1:
        t = smin(smax(t, np.float32(0.0)), np.float32(1.0))
    if wr == 1:
        r = smin(smax(r, np.float32(0.0)), np.float32(1.0))
    u, v = _coord88(s, tw, ws), _coord88(t, th, wt)
    x = _coord88(r, td, wr)
    i0, j0, k0, fu, fv, fx = u >> 8, v >> 8, x >> 8, u & 255, v & 255, x & 255
    wsb = 2 if ws == 1 else ws
    wtb = 2 if wt == 1 else wt
    wrb = 2 if wr == 1 else wr
    ia, ib = _wrap(i0, tw, wsb), _wrap(i0 + 1, tw, wsb)
    ja, jb = _wrap(j0, th, wtb), _wrap(j0 + 1, th, wtb)
    ka, kb = _wrap(k0, td, wrb), _wrap(k0 + 1, td, wrb)
    out = np.int64(0)
    for n in range(2):
        kk = ka if n == 0 else kb
        # a border slice: every texel of it is the border colour (row -1)
        ra = -1 if kk < 0 or ja < 0 else kk * th + ja
        rb = -1 if kk < 0 or jb < 0 else kk * th + jb
        top = _lerp8(fu, _fetch(tex, tlev, lv, tenv, ia, ra, c),
                     _fetch(tex, tlev, lv, tenv, ib, ra, c))
        bot = _lerp8(fu, _fetch(tex, tlev, lv, tenv, ia, rb, c),
                     _fetch(tex, tlev, lv, tenv, ib, rb, c))
        v2 = _lerp8(fv, top, bot)
        out = v2 if n == 0 else _lerp8(fx, out, v2)
    return out


@njit(cache=True, inline="always")
def _texel(tex, tlev, tops, tenv, s, t, lv0, lv1, wmip, filt, c, r=np.float32(0.0)):
    """Channel c of the filtered texture: level lv0, lerped toward lv1 by the 8-bit
    weight wmip when it is positive (a linear mip filter, §3.8.8); r for a 3D texture."""
    if tops[T_DIM] == 3:
        v = _sample3(tex, tlev, lv0, filt, tops, tenv, s, t, r, c)
        if wmip > 0:
            v = _lerp8(wmip, v, _sample3(tex, tlev, lv1, filt, tops, tenv, s, t, r, c))
        return v
    v = _sample(tex, tlev, lv0, filt, tops, tenv, s, t, c)
    if wmip > 0:
        v = _lerp8(wmip, v, _sample(tex, tlev, lv1, filt, tops, tenv, s, t, c))
    return v


# llvmpipe's float (SoA) sampler: lp_build_sample_soa_code filters in 8.8 fixed point
# (lp_build_sample_aos, _sample above) only when the texture fits unorm8 and every wrap of
# its dimensions is REPEAT or CLAMP_TO_EDGE (lp_is_simple_wrap_mode); otherwise it wraps,
# weighs and lerps in float32 (lp_build_sample_general), docs/GL-SEMANTICS.md §14.


@njit(cache=True, inline="always")
def _aos(tops):
    """Whether llvmpipe filters this unit in 8.8 fixed point (_texel) rather than in float
    (_texel_f): REPEAT or CLAMP_TO_EDGE on every dimension (a cube map's faces always clamp
    to edge; there a minification filter other than the magnification one with mipmaps,
    one λ per pixel, also takes the float path)."""
    if tops[T_WIDE] != 0:   # more than 8 bits: never unorm8 (docs/GL-SEMANTICS.md §27)
        return False
    dim = tops[T_DIM]
    if dim == 6:
        return tops[T_MIP] == 0 or tops[T_MINF] == tops[T_FILTER]
    ws, wt, wr = tops[T_WRAP_S], tops[T_WRAP_T], tops[T_WRAP_R]
    ok = ws == 0 or ws == 4
    if dim != 1:
        ok = ok and (wt == 0 or wt == 4)
    if dim == 3:
        ok = ok and (wr == 0 or wr == 4)
    return ok


@njit(cache=True, inline="always")
def _mirror_f(x):
    """lp_build_coord_mirror: |2·(x/2 − round(x/2))| in float32 (round to nearest even),
    the mirrored repeat of x in [0, 1]."""
    h = x * np.float32(0.5)
    f = h - np.float32(np.rint(h))
    return abs(f + f)


@njit(cache=True, inline="always")
def _floor_fract(c):
    """(⌊c⌋ as an integer, c − ⌊c⌋) in float32 (lp_build_ifloor_fract)."""
    fl = np.float32(np.floor(c))
    return np.int64(fl), np.float32(c - fl)


@njit(cache=True, inline="always")
def _wrap_nearest_f(x, n, mode):
    """NEAREST's texel index of normalized coordinate x over n texels under a wrap mode
    (TEX_WRAPS code), as lp_build_sample_wrap_nearest computes it in float32; -1 the
    border (CLAMP_TO_BORDER outside the image)."""
    fn = np.float32(n)
    if mode == 0:   # REPEAT
        if (n & (n - 1)) == 0:
            return np.int64(np.floor(x * fn)) & (n - 1)
        c = (x - np.float32(np.floor(x))) * fn
        c = c - fn * np.float32(np.floor(c / fn))
        return np.int64(c)
    if mode == 2:   # CLAMP_TO_BORDER
        i = np.int64(np.floor(x * fn))
        return i if 0 <= i < n else -1
    if mode == 3:   # MIRRORED_REPEAT
        return smin(np.int64(_mirror_f(x) * fn), n - 1)
    return smin(smax(np.int64(x * fn), 0), n - 1)   # CLAMP, CLAMP_TO_EDGE (truncated)


@njit(cache=True, inline="always")
def _wrap_linear_f(x, n, mode):
    """LINEAR's two texel indices and the second one's weight for normalized coordinate x
    over n texels, as lp_build_sample_wrap_linear computes them in float32: the
    coordinate x·n − ½ wrapped (REPEAT: of the fraction of x for a size not a power of
    two; CLAMP: x·n clamped to [0, n] first; CLAMP_TO_EDGE: to [0, n − ½]; MIRRORED:
    x mirrored first), its floor and fraction; -1 the border (CLAMP, CLAMP_TO_BORDER)."""
    fn = np.float32(n)
    half = np.float32(0.5)
    if mode == 0:   # REPEAT
        if (n & (n - 1)) == 0:
            i0, w = _floor_fract(x * fn - half)
            return i0 & (n - 1), (i0 + 1) & (n - 1), w
        c = (x - np.float32(np.floor(x))) * fn - half
        i0, w = _floor_fract(c)
        if c < 0:
            i0 = n - 1
        return i0, (i0 + 1 if i0 != n - 1 else 0), w
    if mode == 4:   # CLAMP_TO_EDGE
        i0, w = _floor_fract(smax(smin(x * fn, fn) - half, np.float32(0.0)))
        return i0, smin(i0 + 1, n - 1), w
    if mode == 3:   # MIRRORED_REPEAT
        i0, w = _floor_fract(_mirror_f(x) * fn - half)
        return smax(i0, 0), smin(i0 + 1, n - 1), w
    c = x * fn
    if mode == 1:   # CLAMP: the border beyond the edge texels' centres
        c = smin(smax(c, np.float32(0.0)), fn)
    i0, w = _floor_fract(c - half)
    i1 = i0 + 1
    return (i0 if 0 <= i0 < n else -1), (i1 if 0 <= i1 < n else -1), w


@njit(cache=True, inline="always")
def _fetch_f(tex, tlev, lv, tenv, i, j, c):
    """_fetch as a float32: the unorm8 texel times 1/255 (lp_build_unsigned_norm_to_float),
    the border colour clamped to [0, 1] unquantized outside (index -1). A wide texture
    (tenv[E_WIDE] 1) keeps each texel in two rows, high byte first: v · float32(1/(2^b − 1));
    a narrow one (2: RGB5, RGBA4 …) v = the 8-bit texel >> (8 − b), times the same (§27)."""
    if i < 0 or j < 0:
        return np.float32(min(max(tenv[4 + c], 0.0), 1.0))
    if tenv[E_WIDE] == 1:
        k = tlev[lv, 0] + 2 * (j * tlev[lv, 1] + i)
        v = np.int64(tex[k, c]) * 256 + np.int64(tex[k + 1, c])
        return np.float32(v) * np.float32(tenv[E_WIDE + 1 + c])
    if tenv[E_WIDE] == 2:   # fewer than 8 bits: the stored v (the expansion's top bits)
        v = np.int64(tex[tlev[lv, 0] + j * tlev[lv, 1] + i, c]) >> np.int64(tenv[E_WIDE + 5 + c])
        return np.float32(v) * np.float32(tenv[E_WIDE + 1 + c])
    return np.float32(tex[tlev[lv, 0] + j * tlev[lv, 1] + i, c]) * np.float32(1.0 / 255.0)


@njit(cache=True, inline="always")
def _lerp_f(w, a, b):
    """llvmpipe's float lerp a + w·(b − a) (lp_build_lerp: llvm.fmuladd, one rounding on
    an FMA CPU; the float32 product is exact in float64)."""
    return np.float32(np.float64(w) * np.float64(b - a) + np.float64(a))


@njit(cache=True, inline="always")
def _sample_f(tex, tlev, lv, filt, tops, tenv, s, t, r, c):
    """Channel c of level lv at (s, t, r) in float32 [0, 1], as llvmpipe's float sampler
    (lp_build_sample_image_nearest / _linear): the texel _wrap_nearest_f picks (filt 0),
    or the lerp of two (1D), four (2D, in s then t) or eight (3D, then in r) texels by the
    weights of _wrap_linear_f (filt 1); filt 2: those texels with each weight 1 where it
    is above ½, else 0 (lp_build_sample_mipmap_both's NEAREST pixels)."""
    tw, th, td = tlev[lv, 1], tlev[lv, 2], tlev[lv, 3]
    dim = tops[T_DIM]
    ws, wt, wr = tops[T_WRAP_S], tops[T_WRAP_T], tops[T_WRAP_R]
    if dim == 6:   # cube faces
        ws = wt = 4
    if filt == 0:
        i = _wrap_nearest_f(s, tw, ws)
        j = 0 if dim == 1 else _wrap_nearest_f(t, th, wt)
        if dim == 3:
            k = _wrap_nearest_f(r, td, wr)
            j = -1 if k < 0 or j < 0 else k * th + j
        return _fetch_f(tex, tlev, lv, tenv, i, j, c)
    i0, i1, fs = _wrap_linear_f(s, tw, ws)
    half = np.float32(0.5)
    if filt == 2:   # NEAREST through LINEAR's texels: each weight snapped to 0 or 1
        fs = np.float32(1.0) if fs > half else np.float32(0.0)
    if dim == 1:
        return _lerp_f(fs, _fetch_f(tex, tlev, lv, tenv, i0, 0, c),
                       _fetch_f(tex, tlev, lv, tenv, i1, 0, c))
    j0, j1, ft = _wrap_linear_f(t, th, wt)
    nk = 1
    k0 = k1 = np.int64(0)
    fr = np.float32(0.0)
    if dim == 3:
        k0, k1, fr = _wrap_linear_f(r, td, wr)
        nk = 2
    if filt == 2:
        ft = np.float32(1.0) if ft > half else np.float32(0.0)
        fr = np.float32(1.0) if fr > half else np.float32(0.0)
    out = np.float32(0.0)
    for n in range(nk):
        kk = k0 if n == 0 else k1
        # a border slice: every texel of it is the border colour (row -1)
        ra = -1 if kk < 0 or j0 < 0 else kk * th + j0
        rb = -1 if kk < 0 or j1 < 0 else kk * th + j1
        top = _lerp_f(fs, _fetch_f(tex, tlev, lv, tenv, i0, ra, c),
                      _fetch_f(tex, tlev, lv, tenv, i1, ra, c))
        bot = _lerp_f(fs, _fetch_f(tex, tlev, lv, tenv, i0, rb, c),
                      _fetch_f(tex, tlev, lv, tenv, i1, rb, c))
        v = _lerp_f(ft, top, bot)
        out = v if n == 0 else _lerp_f(fr, out, v)
    return out


@njit(cache=True, inline="always")
def _texel_f(tex, tlev, tops, tenv, s, t, r, lv0, lv1, fpart, filt, c):
    """Channel c of the texture filtered in float (float32 [0, 1]): level lv0, lerped
    toward lv1 by the float λ fraction fpart when it is positive (lp_build_sample_mipmap)."""
    v = _sample_f(tex, tlev, lv0, filt, tops, tenv, s, t, r, c)
    if fpart > 0:
        v = _lerp_f(fpart, v, _sample_f(tex, tlev, lv1, filt, tops, tenv, s, t, r, c))
    return v


# The level samples behind a call (not inlined) for the kernels that take a texel per
# fragment one at a time (the ordered path's _unit_texel, pixel rectangles'
# window_texels): inlined, each sampler's fetch and wrap branches made a cold compile
# take minutes and gigabytes (docs/PERFORMANCE.md, winfrag). Same values as _texel /
# _texel_f, which inline the samplers for the tile kernels.


@njit(cache=True, error_model="numpy")
def _level_sample(tex, tlev, lv, filt, tops, tenv, s, t, r, c):
    """_texel's level sample: _sample3 for a 3D texture, else _sample (8-bit values)."""
    if tops[T_DIM] == 3:
        return _sample3(tex, tlev, lv, filt, tops, tenv, s, t, r, c)
    return _sample(tex, tlev, lv, filt, tops, tenv, s, t, c)


@njit(cache=True, error_model="numpy")
def _level_sample_f(tex, tlev, lv, filt, tops, tenv, s, t, r, c):
    """_texel_f's level sample (_sample_f)."""
    return _sample_f(tex, tlev, lv, filt, tops, tenv, s, t, r, c)


@njit(cache=True, inline="always")
def _level_texel(tex, tlev, tops, tenv, s, t, r, lv0, lv1, wmip, fpart, filt, tcol, u):
    """tcol[u] ← the unit's four channels as _texel_f (the float sampler: level lv0 lerped
    toward lv1 by fpart) or _texel (8-bit: by wmip) compute them, step for step, on the
    level samples behind a call."""
    if not _aos(tops):
        for c in range(4):
            v = _level_sample_f(tex, tlev, lv0, filt, tops, tenv, s, t, r, c)
            if fpart > 0:
                v = _lerp_f(fpart, v, _level_sample_f(tex, tlev, lv1, filt, tops, tenv, s, t,
                                                      r, c))
            tcol[u, c] = v
        return
    kk = np.float32(1.0 / 255.0)
    for c in range(4):
        v8 = _level_sample(tex, tlev, lv0, filt, tops, tenv, s, t, r, c)
        if wmip > 0:
            v8 = _lerp8(wmip, v8, _level_sample(tex, tlev, lv1, filt, tops, tenv, s, t, r, c))
        tcol[u, c] = np.float32(v8) * kk


@njit(cache=True, inline="always")
def _exponent(x):
    """floor(log2(x)) and x / 2^that in [1, 2) of a positive float32 (its IEEE fields)."""
    m, e = math.frexp(np.float64(np.float32(x)))
    return np.int64(e - 1), np.float32(m * 2.0)


@njit(cache=True)
def _lod_levels(tops, tenv, rho2):
    """(level 0, level 1, 8-bit mip weight, filter) for a quad's rho², as llvmpipe's
    lp_build_lod_selector (exact rho, no 'brilinear', docs/GL-SEMANTICS.md §14): without
    bias or lod clamps a nearest mip filter takes (e(rho²) + 1) >> 1 (e the binary
    exponent); otherwise λ = ½·log2(rho²) with log2 the piecewise linear e + (m − 1),
    then bias, clamps, and floor / fraction (linear) or rounding (nearest). λ > 0
    minifies (c = 0), else the magnification filter on the base level."""
    mip, last = tops[T_MIP], tops[T_LAST]
    one = np.float32(1.0)
    fpart = np.float32(0.0)
    if tops[T_EQ] != 0:
        lod = np.float32(tenv[E_MINLOD])
        positive = lod > 0
        ipart = np.int64(np.floor(lod)) if mip == 2 else np.int64(np.rint(lod))
        fpart = lod - np.float32(np.floor(lod))
    elif tops[T_ADJ] == 0 and mip != 2:
        positive = rho2 > one
        ipart = np.int64(-128)
        if rho2 > 0:
            e, m = _exponent(rho2)
            ipart = (e + 1) >> 1
    else:
        lod = np.float32(-128.0)
        if rho2 > 0:
            e, m = _exponent(rho2)
            lod = (np.float32(e) + (m - one)) * np.float32(0.5)
        if tops[T_ADJ] != 0:
            lod = lod + np.float32(tenv[E_BIAS])
            lod = smin(lod, np.float32(tenv[E_MAXLOD]))
            lod = smax(lod, np.float32(tenv[E_MINLOD]))
        positive = lod > 0
        if mip == 2:
            ipart = np.int64(np.floor(lod))
            fpart = lod - np.float32(np.floor(lod))
        else:
            ipart = np.int64(np.rint(lod))
    if not positive:
        return 0, 0, 0, tops[T_FILTER]
    filt = tops[T_MINF]
    if mip == 0:
        return 0, 0, 0, filt
    if mip == 1:
        lv = smin(smax(ipart, 0), last)
        return lv, lv, 0, filt
    if ipart < 0:
        return 0, 0, 0, filt
    if ipart >= last:
        return last, last, 0, filt
    w = np.int64(fpart * np.float32(256.0))   # truncated (FPToSI)
    return ipart, ipart + 1, w, filt


@njit(cache=True)
def _lod_fpart(tops, tenv, rho2):
    """The float sampler's mip weight: λ − ⌊λ⌋ of _lod_levels' λ for a linear mip filter
    between two levels (lp_build_linear_mip_levels zeroes it where λ is clamped to one),
    0 otherwise."""
    lv0, lv1, w, filt = _lod_levels(tops, tenv, rho2)
    if tops[T_MIP] != 2 or lv0 == lv1:
        return np.float32(0.0)
    if tops[T_EQ] != 0:
        lod = np.float32(tenv[E_MINLOD])
    else:
        lod = np.float32(-128.0)
        if rho2 > 0:
            e, m = _exponent(rho2)
            lod = (np.float32(e) + (m - np.float32(1.0))) * np.float32(0.5)
        if tops[T_ADJ] != 0:
            lod = lod + np.float32(tenv[E_BIAS])
            lod = smin(lod, np.float32(tenv[E_MAXLOD]))
            lod = smax(lod, np.float32(tenv[E_MINLOD]))
    return np.float32(lod - np.float32(np.floor(lod)))


@njit(cache=True, inline="always")
def _texenv(mode, base, cf, ct, cc, alpha):
    """One channel of the texture environment (GL 2.1 Table 3.22): fragment value cf,
    texture value ct (luminance or intensity already spread over r, g, b), constant cc;
    ``alpha``: the alpha channel. Returns the clamped result."""
    one = np.float32(1.0)
    has_c = base != 0            # every base but ALPHA has colour
    has_a = base in (0, 2, 3, 5)  # ALPHA, LUMINANCE_ALPHA, INTENSITY, RGBA
    if alpha and not has_a or not alpha and not has_c:
        return cf
    if mode == 0:   # MODULATE
        v = cf * ct
    elif mode == 1:   # DECAL (RGB, RGBA; the other bases leave the fragment)
        if alpha or base not in (4, 5):
            return cf
        return ct   # DECAL of RGB: the texture's colour
    elif mode == 2:   # BLEND
        v = cf * (one - ct) + cc * ct if (not alpha or base == 3) else cf * ct
    elif mode == 3:   # REPLACE
        v = ct
    else:   # ADD
        v = cf + ct if (not alpha or base == 3) else cf * ct
    return clamp01(v)


@njit(cache=True, inline="always")
def v_decal(cf, ct, at):
    """DECAL's colour for RGBA: cf·(1 − a_t) + c_t·a_t (at passed as the constant)."""
    return clamp01(cf * (np.float32(1.0) - at) + ct * at)


@njit(cache=True, inline="always")
def _carg(tops, tenv, k, ch, tr, tg, tb, ta, r, g, b, a, prim, tcol):
    """Argument k (0..2 rgb, 3..5 alpha) of GL_COMBINE, channel ch (3: alpha): its
    source under its operand (§3.8.13): this unit's texel (tr..ta), the constant, the
    primary colour ``prim`` (4,), the previous unit's result (r..a), GL_ZERO / GL_ONE, or
    unit n's texel ``tcol[n]`` (GL_TEXTUREn, ARB_texture_env_crossbar)."""
    src, op = tops[T_CSRC + k], tops[T_COP + k]
    if src == 0:
        c0, c1, c2, c3 = tr, tg, tb, ta
    elif src == 1:
        c0, c1, c2, c3 = (np.float32(tenv[0]), np.float32(tenv[1]), np.float32(tenv[2]),
                          np.float32(tenv[3]))
    elif src == 2:
        c0, c1, c2, c3 = prim[0], prim[1], prim[2], prim[3]
    elif src == 3:
        c0, c1, c2, c3 = r, g, b, a
    elif src >= 6:
        n = src - 6
        c0, c1, c2, c3 = tcol[n, 0], tcol[n, 1], tcol[n, 2], tcol[n, 3]
    else:   # GL_ZERO, GL_ONE
        c0 = c1 = c2 = c3 = np.float32(src - 4)
    if op >= 2:
        v = c3
    else:
        v = c0 if ch == 0 else (c1 if ch == 1 else (c2 if ch == 2 else c3))
    if op == 1 or op == 3:
        v = np.float32(1.0) - v
    return v


@njit(cache=True, inline="always")
def _cfunc(func, x0, x1, x2):
    """A GL_COMBINE function on its arguments (Table 3.24), unscaled (no DOT3)."""
    if func == 0:
        return x0
    if func == 1:
        return x0 * x1
    if func == 2:
        return x0 + x1
    if func == 3:
        return x0 + x1 - np.float32(0.5)
    if func == 4:
        return x0 * x2 + x1 * (np.float32(1.0) - x2)
    return x0 - x1


@njit(cache=True)
def _combine(tops, tenv, tr, tg, tb, ta, r, g, b, a, prim, tcol):
    """GL_COMBINE (§3.8.13) of one fragment in float32: each channel's function of its
    three arguments, times the RGB / alpha scale, clamped to [0, 1]."""
    frgb, fa = tops[T_COMB_RGB], tops[T_COMB_A]
    one, two = np.float32(1.0), np.float32(2.0)
    if frgb >= 6:   # DOT3: 4·Σ (x0 − ½)(x1 − ½) in every channel
        d = np.float32(0.0)
        for ch in range(3):
            x0 = _carg(tops, tenv, 0, ch, tr, tg, tb, ta, r, g, b, a, prim, tcol)
            x1 = _carg(tops, tenv, 1, ch, tr, tg, tb, ta, r, g, b, a, prim, tcol)
            d += (two * x0 - one) * (two * x1 - one)
        o0 = o1 = o2 = d
    else:
        o0 = _cfunc(frgb, _carg(tops, tenv, 0, 0, tr, tg, tb, ta, r, g, b, a, prim, tcol),
                    _carg(tops, tenv, 1, 0, tr, tg, tb, ta, r, g, b, a, prim, tcol),
                    _carg(tops, tenv, 2, 0, tr, tg, tb, ta, r, g, b, a, prim, tcol))
        o1 = _cfunc(frgb, _carg(tops, tenv, 0, 1, tr, tg, tb, ta, r, g, b, a, prim, tcol),
                    _carg(tops, tenv, 1, 1, tr, tg, tb, ta, r, g, b, a, prim, tcol),
                    _carg(tops, tenv, 2, 1, tr, tg, tb, ta, r, g, b, a, prim, tcol))
        o2 = _cfunc(frgb, _carg(tops, tenv, 0, 2, tr, tg, tb, ta, r, g, b, a, prim, tcol),
                    _carg(tops, tenv, 1, 2, tr, tg, tb, ta, r, g, b, a, prim, tcol),
                    _carg(tops, tenv, 2, 2, tr, tg, tb, ta, r, g, b, a, prim, tcol))
    rs, as_ = np.float32(tenv[E_RGB_SCALE]), np.float32(tenv[E_A_SCALE])
    if frgb == 7:   # DOT3_RGBA: the dot in alpha too, times GL_ALPHA_SCALE (measured)
        o3 = o0
    else:
        o3 = _cfunc(fa, _carg(tops, tenv, 3, 3, tr, tg, tb, ta, r, g, b, a, prim, tcol),
                    _carg(tops, tenv, 4, 3, tr, tg, tb, ta, r, g, b, a, prim, tcol),
                    _carg(tops, tenv, 5, 3, tr, tg, tb, ta, r, g, b, a, prim, tcol))
    return clamp01(o0 * rs), clamp01(o1 * rs), clamp01(o2 * rs), clamp01(o3 * as_)


@njit(cache=True, inline="always")
def _texenv_unit(tops, tenv, tcol, u, prim, r, g, b, a):
    """Texture unit u's environment (§3.8.13) on the previous unit's colour (r, g, b, a)
    with its texel tcol[u] (8-bit values / 255); ``prim`` the fragment's primary colour."""
    tr, tg, tb, ta = tcol[u, 0], tcol[u, 1], tcol[u, 2], tcol[u, 3]
    mode, base = tops[T_ENV], tops[T_BASE]
    if mode == 5:
        return _combine(tops, tenv, tr, tg, tb, ta, r, g, b, a, prim, tcol)
    if mode == 1 and base == 5:   # DECAL of RGBA: the texture's alpha blends
        return v_decal(r, tr, ta), v_decal(g, tg, ta), v_decal(b, tb, ta), a
    return (_texenv(mode, base, r, tr, np.float32(tenv[0]), False),
            _texenv(mode, base, g, tg, np.float32(tenv[1]), False),
            _texenv(mode, base, b, tb, np.float32(tenv[2]), False),
            _texenv(mode, base, a, ta, np.float32(tenv[3]), True))


@njit(cache=True, inline="always")
def _fragment_rgba(attr, i0, i1, i2, prov, flat, split, b0, b1, b2, fogc, fogmode, fp,
                   tops, tenv, tcol, prim):
    """The fragment's colour after texturing (§3.8.13: each enabled unit in order, on the
    previous one's result; tcol (units, 4) their filtered texels), colour sum (§3.9) and
    fog (§3.10: the rgb channels become c_f + f·(C − c_f), alpha unchanged), clamped once
    at the end: fog sees the unclamped sum of the (textured) primary and the secondary
    colour, as in Mesa (docs/GL-SEMANTICS.md §14). ``prim``: (4,) scratch."""
    r = _fragment_color(attr, i0, i1, i2, prov, flat, split, b0, b1, b2, 0)
    g = _fragment_color(attr, i0, i1, i2, prov, flat, split, b0, b1, b2, 1)
    b = _fragment_color(attr, i0, i1, i2, prov, flat, split, b0, b1, b2, 2)
    a = _fragment_color(attr, i0, i1, i2, prov, flat, split, b0, b1, b2, 3)
    if tops[0, T_ON] != 0 or tops.shape[0] > 1:
        prim[0], prim[1], prim[2], prim[3] = r, g, b, a
        for u in range(tops.shape[0]):
            if tops[u, T_ON] != 0:
                r, g, b, a = _texenv_unit(tops[u], tenv[u], tcol, u, prim, r, g, b, a)
    if split:
        r = r + _fragment_color(attr, i0, i1, i2, prov, flat, split, b0, b1, b2, 4)
        g = g + _fragment_color(attr, i0, i1, i2, prov, flat, split, b0, b1, b2, 5)
        b = b + _fragment_color(attr, i0, i1, i2, prov, flat, split, b0, b1, b2, 6)
        a = a + _fragment_color(attr, i0, i1, i2, prov, flat, split, b0, b1, b2, 7)
    if fogmode != 0:
        # Mesa's LRP
        f = _fog_factor(fogmode, fogc, fp)
        fr, fg, fb = np.float32(fp[F_COLOR]), np.float32(fp[F_COLOR + 1]), np.float32(fp[F_COLOR + 2])
        r = fr + f * (r - fr)
        g = fg + f * (g - fg)
        b = fb + f * (b - fb)
    return clamp01(r), clamp01(g), clamp01(b), clamp01(a)


#: Columns of a texturing kernel's entry table after the raster entry's (ENTRY_COLS):
#: the float32 window x, y of the setup vertices (TAB_XY + 2r, + 2r + 1), unsnapped.
TAB_XY = ENTRY_COLS
#: then unit 0's level-of-detail planes, set up once per entry (_entry_st_planes): the
#: (dadx, dady, c) of 1/w, s·(1/w), t·(1/w) and q·(1/w) (TAB_PL + 3n ..), and whether q
#: is 1 at every vertex (TAB_PL + 12)
TAB_PL = ENTRY_COLS + 6
TAB_COLS = ENTRY_COLS + 19


@helper
def _entry_xy(s, tris, verts, tab, le):
    """The window positions (x_w, y_w, float32, not snapped to the subpixel grid) of setup
    triangle s's vertices, in setup order, into tab[le, TAB_XY..]: llvmpipe fits its
    interpolation planes to these (docs/GL-SEMANTICS.md §29)."""
    r = _setup(s, tris, verts)
    a, b, c = r[14], r[15], r[16]
    tab[le, TAB_XY], tab[le, TAB_XY + 1] = verts[a, V_XW], verts[a, V_YW]
    tab[le, TAB_XY + 2], tab[le, TAB_XY + 3] = verts[b, V_XW], verts[b, V_YW]
    tab[le, TAB_XY + 4], tab[le, TAB_XY + 5] = verts[c, V_XW], verts[c, V_YW]


@njit(cache=True, inline="always")
def _plane_at(a0, a1, a2, x0, y0, pdy20, pdy01, pdx01, pdx20, fi, fj):
    """llvmpipe's perspective plane of one attribute (values a0..a2 already times 1/w) at
    pixel (fi, fj), float32: da01 = a0 − a1, da20 = a2 − a0, dadx = da01·(dy20/A) −
    da20·(dy01/A), dady = da20·(dx01/A) − da01·(dx20/A), c = a0 − (dadx·(x0 − ½) +
    dady·(y0 − ½)), then fma(dady, j, fma(dadx, i, c)) (lp_state_setup, lp_bld_interp;
    docs/GL-SEMANTICS.md §26)."""
    half = np.float32(0.5)
    da01 = a0 - a1
    da20 = a2 - a0
    dadx = da01 * pdy20 - da20 * pdy01
    dady = da20 * pdx01 - da01 * pdx20
    c = a0 - (dadx * (x0 - half) + dady * (y0 - half))
    ax = np.float32(np.float64(dadx) * fi + np.float64(c))
    return np.float32(np.float64(dady) * fj + np.float64(ax))


@njit(cache=True, inline="always")
def _xy_setup(tab, le):
    """Entry le's setup on its float window positions (tab[le, TAB_XY..]) for the λ
    planes, float32 as lp_state_setup: x0, y0, dy20/A, dy01/A, dx01/A, dx20/A (A the
    doubled signed area) and the vertices' 1/w."""
    f = np.float32
    x0, y0 = f(tab[le, TAB_XY]), f(tab[le, TAB_XY + 1])
    x1, y1 = f(tab[le, TAB_XY + 2]), f(tab[le, TAB_XY + 3])
    x2, y2 = f(tab[le, TAB_XY + 4]), f(tab[le, TAB_XY + 5])
    dx01, dy01, dx20, dy20 = x0 - x1, y0 - y1, x2 - x0, y2 - y0
    ooa = f(1.0) / (dx01 * dy20 - dy01 * dx20)
    pdy20, pdy01, pdx01, pdx20 = dy20 * ooa, dy01 * ooa, dx01 * ooa, dx20 * ooa
    w0, w1, w2 = f(tab[le, INV_W]), f(tab[le, INV_W + 1]), f(tab[le, INV_W + 2])
    return x0, y0, pdy20, pdy01, pdx01, pdx20, w0, w1, w2


@njit(cache=True, inline="always")
def _st_plane(tab, le, tcoord, v0, v1, v2, fi, fj, m00, m01, m02, m10, m11, m12, m20, m21,
              m22, k=0):
    """(s/q, t/q) of entry le at pixel (fi, fj) for the level of detail, as llvmpipe's
    fragment shader has them: planes of s·(1/w), t·(1/w), q·(1/w) and 1/w fitted to the
    setup vertices' float window positions (tab[le, TAB_XY..], not the snapped ones the
    coverage uses: on thin triangles the two give λ a level apart, docs/GL-SEMANTICS.md
    §29), each times 1/(the 1/w plane). k: the unit's first column in tcoord (k + 1 for
    (t/q, r/q)); the setup vertices' coordinates are the map m's mixes of the original
    vertices' (row r: setup vertex r)."""
    f = np.float32
    x0, y0, pdy20, pdy01, pdx01, pdx20, w0, w1, w2 = _xy_setup(tab, le)
    Q = _plane_at(w0, w1, w2, x0, y0, pdy20, pdy01, pdx01, pdx20, fi, fj)
    rq = f(1.0) / Q
    kq = (k >> 2) * 4 + 3   # the unit's q (k + 1: its (t, r))
    out0 = out1 = out2 = f(0.0)
    for n in range(3):
        col = kq if n == 0 else (k if n == 1 else k + 1)
        c0, c1, c2 = f(tcoord[v0, col]), f(tcoord[v1, col]), f(tcoord[v2, col])
        a0 = f(f(m00 * c0) + f(m01 * c1) + f(m02 * c2)) * w0
        a1 = f(f(m10 * c0) + f(m11 * c1) + f(m12 * c2)) * w1
        a2 = f(f(m20 * c0) + f(m21 * c1) + f(m22 * c2)) * w2
        v = _plane_at(a0, a1, a2, x0, y0, pdy20, pdy01, pdx01, pdx20, fi, fj) * rq
        if n == 0:
            out0 = v
        elif n == 1:
            out1 = v
        else:
            out2 = v
    return f(out1 / out0), f(out2 / out0)


@njit(cache=True, inline="always")
def _plane_coef(a0, a1, a2, x0, y0, pdy20, pdy01, pdx01, pdx20):
    """_plane_at's (dadx, dady, c), float32: the plane set up once."""
    half = np.float32(0.5)
    da01 = a0 - a1
    da20 = a2 - a0
    dadx = da01 * pdy20 - da20 * pdy01
    dady = da20 * pdx01 - da01 * pdx20
    c = a0 - (dadx * (x0 - half) + dady * (y0 - half))
    return dadx, dady, c


@njit(cache=True, inline="always")
def _plane_eval(tab, le, col, fi, fj):
    """The plane in tab[le, col..col + 2] at pixel (fi, fj): fma(dady, j, fma(dadx, i, c)),
    as _plane_at."""
    ax = np.float32(tab[le, col] * fi + tab[le, col + 2])
    return np.float32(tab[le, col + 1] * fj + np.float64(ax))


@borrowing
def _entry_st_planes(tab, le, tcoord, v0, v1, v2):
    """Unit 0's level-of-detail planes of entry le (after _entry_setup and _entry_xy) into
    tab[le, TAB_PL..]: what _st_quad sets up, bit for bit, once per entry instead of per
    quad."""
    f = np.float32
    m00, m01, m02 = tab[le, VMAP], tab[le, VMAP + 1], tab[le, VMAP + 2]
    m10, m11, m12 = tab[le, VMAP + 3], tab[le, VMAP + 4], tab[le, VMAP + 5]
    m20, m21, m22 = tab[le, VMAP + 6], tab[le, VMAP + 7], tab[le, VMAP + 8]
    x0, y0, pdy20, pdy01, pdx01, pdx20, w0, w1, w2 = _xy_setup(tab, le)
    dx, dy, c = _plane_coef(w0, w1, w2, x0, y0, pdy20, pdy01, pdx01, pdx20)
    tab[le, TAB_PL], tab[le, TAB_PL + 1], tab[le, TAB_PL + 2] = dx, dy, c
    unit_q = tcoord[v0, 3] == 1.0 and tcoord[v1, 3] == 1.0 and tcoord[v2, 3] == 1.0
    tab[le, TAB_PL + 12] = 1.0 if unit_q else 0.0
    for n in range(1 if unit_q else 0, 3):
        col = 3 if n == 0 else n - 1
        c0, c1, c2 = f(tcoord[v0, col]), f(tcoord[v1, col]), f(tcoord[v2, col])
        a0 = f(f(m00 * c0) + f(m01 * c1) + f(m02 * c2)) * w0
        a1 = f(f(m10 * c0) + f(m11 * c1) + f(m12 * c2)) * w1
        a2 = f(f(m20 * c0) + f(m21 * c1) + f(m22 * c2)) * w2
        dx, dy, c = _plane_coef(a0, a1, a2, x0, y0, pdy20, pdy01, pdx01, pdx20)
        k = TAB_PL + 3 * (n if n > 0 else 3)   # s: +3, t: +6, q: +9
        tab[le, k], tab[le, k + 1], tab[le, k + 2] = dx, dy, c


@njit(cache=True, inline="always")
def _st_quad_planes(tab, le, qx, qy):
    """_st_quad from the planes _entry_st_planes kept: (s0, t0, sx, tx, sy, ty)."""
    f = np.float32
    rq0 = f(1.0) / _plane_eval(tab, le, TAB_PL, qx, qy)
    rqx = f(1.0) / _plane_eval(tab, le, TAB_PL, qx + 1.0, qy)
    rqy = f(1.0) / _plane_eval(tab, le, TAB_PL, qx, qy + 1.0)
    s0 = _plane_eval(tab, le, TAB_PL + 3, qx, qy) * rq0
    sx = _plane_eval(tab, le, TAB_PL + 3, qx + 1.0, qy) * rqx
    sy = _plane_eval(tab, le, TAB_PL + 3, qx, qy + 1.0) * rqy
    t0 = _plane_eval(tab, le, TAB_PL + 6, qx, qy) * rq0
    tx = _plane_eval(tab, le, TAB_PL + 6, qx + 1.0, qy) * rqx
    ty = _plane_eval(tab, le, TAB_PL + 6, qx, qy + 1.0) * rqy
    if tab[le, TAB_PL + 12] == 0.0:
        q0 = _plane_eval(tab, le, TAB_PL + 9, qx, qy) * rq0
        qx0 = _plane_eval(tab, le, TAB_PL + 9, qx + 1.0, qy) * rqx
        qy0 = _plane_eval(tab, le, TAB_PL + 9, qx, qy + 1.0) * rqy
        s0, sx, sy = f(s0 / q0), f(sx / qx0), f(sy / qy0)
        t0, tx, ty = f(t0 / q0), f(tx / qx0), f(ty / qy0)
    return s0, t0, sx, tx, sy, ty


@njit(cache=True, inline="always")
def _st_quad(tab, le, tcoord, v0, v1, v2, qx, qy, m00, m01, m02, m10, m11, m12, m20, m21,
             m22):
    """_st_plane's (s/q, t/q) of unit 0 at a quad's first pixel (qx, qy) and its right and
    upper neighbours, the planes set up once: (s0, t0, sx, tx, sy, ty)."""
    f = np.float32
    x0, y0, pdy20, pdy01, pdx01, pdx20, w0, w1, w2 = _xy_setup(tab, le)
    rq0 = f(1.0) / _plane_at(w0, w1, w2, x0, y0, pdy20, pdy01, pdx01, pdx20, qx, qy)
    rqx = f(1.0) / _plane_at(w0, w1, w2, x0, y0, pdy20, pdy01, pdx01, pdx20, qx + 1.0, qy)
    rqy = f(1.0) / _plane_at(w0, w1, w2, x0, y0, pdy20, pdy01, pdx01, pdx20, qx, qy + 1.0)
    q0 = qx0 = qy0 = s0 = sx = sy = t0 = tx = ty = f(1.0)
    # q = 1 at every vertex (no glTexCoord4 / texgen q): its plane is 1/w's, q ≈ 1 within an
    # ulp, left out
    unit_q = tcoord[v0, 3] == 1.0 and tcoord[v1, 3] == 1.0 and tcoord[v2, 3] == 1.0
    for n in range(1 if unit_q else 0, 3):
        col = 3 if n == 0 else n - 1
        c0, c1, c2 = f(tcoord[v0, col]), f(tcoord[v1, col]), f(tcoord[v2, col])
        a0 = f(f(m00 * c0) + f(m01 * c1) + f(m02 * c2)) * w0
        a1 = f(f(m10 * c0) + f(m11 * c1) + f(m12 * c2)) * w1
        a2 = f(f(m20 * c0) + f(m21 * c1) + f(m22 * c2)) * w2
        p0 = _plane_at(a0, a1, a2, x0, y0, pdy20, pdy01, pdx01, pdx20, qx, qy) * rq0
        px = _plane_at(a0, a1, a2, x0, y0, pdy20, pdy01, pdx01, pdx20, qx + 1.0, qy) * rqx
        py = _plane_at(a0, a1, a2, x0, y0, pdy20, pdy01, pdx01, pdx20, qx, qy + 1.0) * rqy
        if n == 0:
            q0, qx0, qy0 = p0, px, py
        elif n == 1:
            s0, sx, sy = (p0, px, py) if unit_q else (f(p0 / q0), f(px / qx0), f(py / qy0))
        else:
            t0, tx, ty = (p0, px, py) if unit_q else (f(p0 / q0), f(px / qx0), f(py / qy0))
    return s0, t0, sx, tx, sy, ty


@njit(cache=True, inline="always")
def _st_at(tab, tcoord, v0, v1, v2, fi, fj, m00, m01, m02, m10, m11, m12, m20, m21, m22,
           k=0):
    """(s/q, t/q) of the entry in tab's row 0 at pixel (fi, fj), inside its triangle or
    not (the interpolation extended: a quad's helper pixels), for the level of detail
    (_st_plane)."""
    return _st_plane(tab, 0, tcoord, v0, v1, v2, fi, fj, m00, m01, m02, m10, m11, m12,
                     m20, m21, m22, k)


@njit(cache=True, inline="always")
def _cube_face(s, t, r):
    """(face, s_c, t_c) of direction (s, t, r), as llvmpipe's lp_build_cube_lookup
    (GL 2.1 Table 3.21, float32): the z face when |r| ≥ max(|s|, |t|), else x when
    |s| > |t|, else y; the face +1 for a negative major axis m; s_c, t_c =
    (±minor)·(0.5 / |m|) + 0.5 (0.5 / |m| taken as 0 when m = 0)."""
    as_, at, ar = abs(s), abs(t), abs(r)
    half = np.float32(0.5)
    if ar >= smax(as_, at):
        face, ma, sc, tc = 4, r, s, -t
        if r < 0 or (r == 0 and math.copysign(1.0, r) < 0):
            face, sc = 5, -s
    elif as_ > at:
        face, ma, sc, tc = 0, s, -r, -t
        if s < 0 or (s == 0 and math.copysign(1.0, s) < 0):
            face, sc = 1, r
    else:
        face, ma, sc, tc = 2, t, s, r
        if t < 0 or (t == 0 and math.copysign(1.0, t) < 0):
            face, tc = 3, -r
    am = abs(ma)
    ima = np.float32(half / am) if am > 0 else np.float32(0.0)
    return np.int64(face), np.float32(sc * ima + half), np.float32(tc * ima + half)


@njit(cache=True, inline="always")
def _cube_rho2(s, t, r, dsx, dtx, drx, dsy, dty, dry, size):
    """ρ² of a cube map at a pixel from its direction (s, t, r) and the differences
    across its quad in x (·x) and y (·y), as llvmpipe's
    lp_build_cube_lookup derives the face coordinates' derivatives (float32):
    ∂s_c = (∂sc − ∂m·(1/m)·sc)·(0.5/m) with the face's mirrored sc, tc, then the exact
    ρ² = max((∂s_c·size)² + (∂t_c·size)²) over x and y."""
    as_, at, ar = abs(s), abs(t), abs(r)
    if ar >= smax(as_, at):
        ma, sc, tc, msx, ssx, tsx, msy, ssy, tsy = r, s, -t, drx, dsx, -dtx, dry, dsy, -dty
        if math.copysign(1.0, r) < 0:
            sc, ssx, ssy = -s, -dsx, -dsy
    elif as_ > at:
        ma, sc, tc, msx, ssx, tsx, msy, ssy, tsy = s, -r, -t, dsx, -drx, -dtx, dsy, -dry, -dty
        if math.copysign(1.0, s) < 0:
            sc, ssx, ssy = r, drx, dry
    else:
        ma, sc, tc, msx, ssx, tsx, msy, ssy, tsy = t, s, r, dtx, dsx, drx, dty, dsy, dry
        if math.copysign(1.0, t) < 0:
            tc, tsx, tsy = -r, -drx, -dry
    ima = np.float32(np.float32(1.0) / ma)
    imahalf = np.float32(0.5) * ima
    mx, my = msx * ima, msy * ima
    dscx = (ssx - mx * sc) * imahalf
    dtcx = (tsx - mx * tc) * imahalf
    dscy = (ssy - my * sc) * imahalf
    dtcy = (tsy - my * tc) * imahalf
    dscx, dtcx, dscy, dtcy = dscx * size, dtcx * size, dscy * size, dtcy * size
    return np.float32(smax(dscx * dscx + dtcx * dtcx, dscy * dscy + dtcy * dtcy))


@njit(cache=True)
def _unit_texel(tab, fi, fj, b0, b1, b2, m00, m01, m02, m10, m11, m12, m20, m21, m22,
                tex, tlev, tops, tenv, tcoord, v0, v1, v2, k, tcol, u):
    """Unit u's filtered texel at the pixel into tcol[u] (8-bit values / 255): (s/q, t/q)
    from tcoord's columns k.. (t = ½ for a 1D texture), with a level of detail
    (tops[T_LOD]) one per 2×2 quad, as llvmpipe: from the differences of (s, t) across
    the quad's first pixel (x and y even) to its right and upper neighbours. A cube map
    (tops[T_DIM] 6) samples the face (s, t, r) points at (_cube_face), level 0."""
    lv0 = lv1 = wmip = np.int64(0)
    filt = tops[T_FILTER]
    rho2 = np.float32(0.0)
    one_d = tops[T_DIM] == 1
    q = lerp3(b0, b1, b2, tcoord[v0, k + 3], tcoord[v1, k + 3], tcoord[v2, k + 3])
    s = np.float32(lerp3(b0, b1, b2, tcoord[v0, k], tcoord[v1, k], tcoord[v2, k]) / q)
    t = np.float32(lerp3(b0, b1, b2, tcoord[v0, k + 1], tcoord[v1, k + 1],
                         tcoord[v2, k + 1]) / q)
    if one_d:
        t = np.float32(0.5)
    r = np.float32(0.0)
    if tops[T_DIM] >= 3:
        r = np.float32(lerp3(b0, b1, b2, tcoord[v0, k + 2], tcoord[v1, k + 2],
                             tcoord[v2, k + 2]) / q)
    if tops[T_DIM] == 6:
        s_dir, t_dir = s, t
        face, s, t = _cube_face(s, t, r)
        if tops[T_LOD] != 0:
            # with a mip filter one λ per pixel (llvmpipe's cube derivatives are per
            # element): ∂/∂x across the pixel's row of its quad, ∂/∂y across its column
            # (lp_build_ddx / ddy), at its own direction; without one (a minification
            # and a magnification filter only) one per quad, the first pixel's (measured)
            qx = np.float64(np.int64(fi) & ~np.int64(1))
            qy = np.float64(np.int64(fj) & ~np.int64(1))
            px, py = fi, fj
            if tops[T_MIP] == 0:
                px, py = qx, qy
                s_dir, t_dir = _st_at(tab, tcoord, v0, v1, v2, qx, qy, m00, m01, m02, m10,
                                      m11, m12, m20, m21, m22, k)
                _x, r_dir = _st_at(tab, tcoord, v0, v1, v2, qx, qy, m00, m01, m02, m10,
                                   m11, m12, m20, m21, m22, k + 1)
            else:
                r_dir = r
            sa, ta = _st_at(tab, tcoord, v0, v1, v2, qx, py, m00, m01, m02, m10, m11, m12,
                            m20, m21, m22, k)
            sb, tb = _st_at(tab, tcoord, v0, v1, v2, qx + 1.0, py, m00, m01, m02, m10, m11,
                            m12, m20, m21, m22, k)
            sc, tc = _st_at(tab, tcoord, v0, v1, v2, px, qy, m00, m01, m02, m10, m11,
                            m12, m20, m21, m22, k)
            sd, td = _st_at(tab, tcoord, v0, v1, v2, px, qy + 1.0, m00, m01, m02, m10, m11,
                            m12, m20, m21, m22, k)
            _x, ra = _st_at(tab, tcoord, v0, v1, v2, qx, py, m00, m01, m02, m10, m11, m12,
                            m20, m21, m22, k + 1)
            _x, rb = _st_at(tab, tcoord, v0, v1, v2, qx + 1.0, py, m00, m01, m02, m10, m11,
                            m12, m20, m21, m22, k + 1)
            _x, rc = _st_at(tab, tcoord, v0, v1, v2, px, qy, m00, m01, m02, m10, m11,
                            m12, m20, m21, m22, k + 1)
            _x, rd = _st_at(tab, tcoord, v0, v1, v2, px, qy + 1.0, m00, m01, m02, m10, m11,
                            m12, m20, m21, m22, k + 1)
            rho2 = np.float32(_cube_rho2(s_dir, t_dir, r_dir, sb - sa, tb - ta, rb - ra,
                                         sd - sc, td - tc, rd - rc, np.float32(tops[T_W])))
            lv0, lv1, wmip, filt = _lod_levels(tops, tenv, rho2)
        lv0, lv1 = 6 * lv0 + face, 6 * lv1 + face
    elif tops[T_LOD] != 0:
        qx = np.float64(np.int64(fi) & ~np.int64(1))
        qy = np.float64(np.int64(fj) & ~np.int64(1))
        s0, t0 = _st_at(tab, tcoord, v0, v1, v2, qx, qy, m00, m01, m02, m10, m11, m12,
                        m20, m21, m22, k)
        sx, tx = _st_at(tab, tcoord, v0, v1, v2, qx + 1.0, qy, m00, m01, m02, m10, m11,
                        m12, m20, m21, m22, k)
        sy, ty = _st_at(tab, tcoord, v0, v1, v2, qx, qy + 1.0, m00, m01, m02, m10, m11,
                        m12, m20, m21, m22, k)
        fw, fh = np.float32(tops[T_W]), np.float32(tops[T_H])
        if one_d:
            fh = np.float32(0.0)
        dsx, dtx = (sx - s0) * fw, (tx - t0) * fh
        dsy, dty = (sy - s0) * fw, (ty - t0) * fh
        rho2 = np.float32(smax(dsx * dsx + dtx * dtx, dsy * dsy + dty * dty))
        if tops[T_DIM] == 3:   # ρ² with the r derivatives scaled by the depth too
            fd = np.float32(tops[T_D])
            _x, r0 = _st_at(tab, tcoord, v0, v1, v2, qx, qy, m00, m01, m02, m10, m11, m12,
                            m20, m21, m22, k + 1)
            _x, rx = _st_at(tab, tcoord, v0, v1, v2, qx + 1.0, qy, m00, m01, m02, m10, m11,
                            m12, m20, m21, m22, k + 1)
            _x, ry = _st_at(tab, tcoord, v0, v1, v2, qx, qy + 1.0, m00, m01, m02, m10, m11,
                            m12, m20, m21, m22, k + 1)
            drx, dry = (rx - r0) * fd, (ry - r0) * fd
            rho2 = np.float32(smax(dsx * dsx + dtx * dtx + drx * drx,
                                   dsy * dsy + dty * dty + dry * dry))
        lv0, lv1, wmip, filt = _lod_levels(tops, tenv, rho2)
        if tops[T_MINF] != tops[T_FILTER] and filt == 0 and not _aos(tops):
            # llvmpipe's float sampler with a min and a mag filter: one λ per quad, and
            # when a pixel of the 8-wide vector (this quad and the one beside it, x ^ 2)
            # is LINEAR the NEAREST ones take LINEAR's texels with snapped weights
            # (lp_build_sample_general → lp_build_sample_mipmap_both)
            qn = np.float64(np.int64(qx) ^ np.int64(2))
            s0, t0 = _st_at(tab, tcoord, v0, v1, v2, qn, qy, m00, m01, m02, m10, m11, m12,
                            m20, m21, m22, k)
            sx, tx = _st_at(tab, tcoord, v0, v1, v2, qn + 1.0, qy, m00, m01, m02, m10,
                            m11, m12, m20, m21, m22, k)
            sy, ty = _st_at(tab, tcoord, v0, v1, v2, qn, qy + 1.0, m00, m01, m02, m10,
                            m11, m12, m20, m21, m22, k)
            dsx, dtx = (sx - s0) * fw, (tx - t0) * fh
            dsy, dty = (sy - s0) * fw, (ty - t0) * fh
            rn = np.float32(smax(dsx * dsx + dtx * dtx, dsy * dsy + dty * dty))
            if tops[T_DIM] == 3:
                _x, r0 = _st_at(tab, tcoord, v0, v1, v2, qn, qy, m00, m01, m02, m10, m11,
                                m12, m20, m21, m22, k + 1)
                _x, rx = _st_at(tab, tcoord, v0, v1, v2, qn + 1.0, qy, m00, m01, m02, m10,
                                m11, m12, m20, m21, m22, k + 1)
                _x, ry = _st_at(tab, tcoord, v0, v1, v2, qn, qy + 1.0, m00, m01, m02, m10,
                                m11, m12, m20, m21, m22, k + 1)
                drx, dry = (rx - r0) * fd, (ry - r0) * fd
                rn = np.float32(smax(dsx * dsx + dtx * dtx + drx * drx,
                                     dsy * dsy + dty * dty + dry * dry))
            _a, _b, _c, filt_n = _lod_levels(tops, tenv, rn)
            if filt_n == 1:
                filt = 2
    base = tops[T_LBASE]
    fpart = (_lod_fpart(tops, tenv, rho2) if not _aos(tops) and lv0 != lv1
             else np.float32(0.0))
    _level_texel(tex, tlev, tops, tenv, s, t, r, lv0 + base, lv1 + base, wmip, fpart, filt,
                 tcol, u)


@njit(cache=True)
def _shade_at(attr, i0, i1, i2, prov, flat, split, fi, fj, tab, e1r, e2r, a1, a2, fa, w0,
              w1, w2, m00, m01, m02, m10, m11, m12, m20, m21, m22, fc0, fc1, fc2, fogmode,
              fp, tex, tlev, tops, tenv, tcoord, v0, v1, v2, tcol, prim):
    """_fragment_rgba at pixel column fi of an entry row: the perspective-correct
    weights (pixel_weights), the colour, the interpolated fog coordinate and every
    enabled unit's texel (_unit_texel; v0..v2 the triangle's vertex rows in tcoord, 4
    columns per unit)."""
    b0, b1, b2 = pixel_weights(e1r + fi * a1, e2r + fi * a2, fa, w0, w1, w2,
                               m00, m01, m02, m10, m11, m12, m20, m21, m22)
    for u in range(tops.shape[0]):
        if tops[u, T_ON] != 0:
            _unit_texel(tab, fi, fj, b0, b1, b2, m00, m01, m02, m10, m11, m12, m20, m21,
                        m22, tex, tlev, tops[u], tenv[u], tcoord, v0, v1, v2, 4 * u, tcol, u)
    return _fragment_rgba(attr, i0, i1, i2, prov, flat, split, b0, b1, b2,
                          lerp3(b0, b1, b2, fc0, fc1, fc2), fogmode, fp, tops, tenv, tcol,
                          prim)


@njit(cache=True, inline="always")
def _stencil_depth(p, zf, st_on, sbase, ops, func, write, depth, stencil):
    """The stencil test (§4.1.5, when on) and the depth test (§4.1.6) of a fragment at
    pixel p with window depth zf, the stencil updated as their outcome says and the
    depth written when ``write`` (§4.2.2); True if the fragment goes on."""
    if st_on:
        sv = np.int64(stencil[p])
        sm = ops[sbase + S_MASK]
        if not _compare(ops[sbase + S_FUNC], ops[sbase + S_REF] & sm, sv & sm):
            _stencil_write(stencil, p, ops, sbase, S_FAIL, sv)
            return False
        if not _depth_pass(func, zf, depth[p]):
            _stencil_write(stencil, p, ops, sbase, S_ZFAIL, sv)
            return False
        _stencil_write(stencil, p, ops, sbase, S_ZPASS, sv)
    elif not _depth_pass(func, zf, depth[p]):
        return False
    if write:
        depth[p] = zf
    return True


@njit(cache=True, inline="always")
def _write_color(p, r, g, b, a, eight, ops, mask, color):
    """The fragment's colour into pixel p: blended (§4.1.8) or logic-op'd (§4.1.10) on the
    8-bit values the buffer holds when ``eight``, then written under the colour mask."""
    if not eight:
        if mask[0]:
            color[p, 0] = r
        if mask[1]:
            color[p, 1] = g
        if mask[2]:
            color[p, 2] = b
        if mask[3]:
            color[p, 3] = a
        return
    logic = ops[O_LOGIC]
    sr, sg, sb, sa = _to8(r), _to8(g), _to8(b), _to8(a)
    dr, dg = _to8(clamp01(color[p, 0])), _to8(clamp01(color[p, 1]))
    db, da = _to8(clamp01(color[p, 2])), _to8(clamp01(color[p, 3]))
    if logic >= 0:
        orr, og = _logic8(logic, sr, dr), _logic8(logic, sg, dg)
        ob, oa = _logic8(logic, sb, db), _logic8(logic, sa, da)
    else:
        eq_rgb, eq_a = ops[O_BLEND_EQ], ops[O_BLEND_EQ + 1]
        f_srgb, f_drgb = ops[O_BLEND_F], ops[O_BLEND_F + 1]
        f_sa, f_da = ops[O_BLEND_F + 2], ops[O_BLEND_F + 3]
        cr, cg, cb = ops[O_BLEND_C], ops[O_BLEND_C + 1], ops[O_BLEND_C + 2]
        ca = ops[O_BLEND_C + 3]
        orr = _blend8(eq_rgb, _factor8(f_srgb, sr, sa, dr, da, cr, ca, False),
                      _factor8(f_drgb, sr, sa, dr, da, cr, ca, False), sr, dr)
        og = _blend8(eq_rgb, _factor8(f_srgb, sg, sa, dg, da, cg, ca, False),
                     _factor8(f_drgb, sg, sa, dg, da, cg, ca, False), sg, dg)
        ob = _blend8(eq_rgb, _factor8(f_srgb, sb, sa, db, da, cb, ca, False),
                     _factor8(f_drgb, sb, sa, db, da, cb, ca, False), sb, db)
        oa = _blend8(eq_a, _factor8(f_sa, sa, sa, da, da, ca, ca, True),
                     _factor8(f_da, sa, sa, da, da, ca, ca, True), sa, da)
    if mask[0]:
        color[p, 0] = np.float32(orr / 255.0)
    if mask[1]:
        color[p, 1] = np.float32(og / 255.0)
    if mask[2]:
        color[p, 2] = np.float32(ob / 255.0)
    if mask[3]:
        color[p, 3] = np.float32(oa / 255.0)


@njit(cache=True, inline="always")
def _window_texel(tex, tlev, tops, tenv, u, cs, ct, cr, cq, tcol):
    """tcol[u] ← unit u's texel at (s, t, r, q) for a pixel rectangle's fragment: λ = −∞
    (magnified: the base level) unless a min lod / bias moves it (measured, §18). The
    filters are _texel's and _texel_f's, step for step (_level_texel)."""
    q = np.float64(cq)
    s = np.float32(np.float64(cs) / q)
    t = np.float32(np.float64(ct) / q)
    rq = np.float32(np.float64(cr) / q)
    if tops[u, T_DIM] == 1:
        t = np.float32(0.5)
    lv0 = lv1 = wmip = np.int64(0)
    filt = tops[u, T_FILTER]
    if tops[u, T_LOD] != 0:   # ρ = 0: λ = −∞ unless a min lod / bias moves it
        lv0, lv1, wmip, filt = _lod_levels(tops[u], tenv[u], np.float32(0.0))
    if tops[u, T_DIM] == 6:
        face, s, t = _cube_face(s, t, rq)
        lv0, lv1 = 6 * lv0 + face, 6 * lv1 + face
    base = tops[u, T_LBASE]
    # llvmpipe's float sampler (non-simple wraps, §14) lerps levels by the λ fraction
    fpart = (_lod_fpart(tops[u], tenv[u], np.float32(0.0)) if not _aos(tops[u]) and lv0 != lv1
             else np.float32(0.0))
    _level_texel(tex, tlev, tops[u], tenv[u], s, t, rq, lv0 + base, lv1 + base, wmip, fpart,
                 filt, tcol, u)


@njit(cache=True, nogil=True, error_model="numpy")
def window_texels(tex, tlev, tops, tenv, coords, fcoords, n):
    """The texels of a pixel rectangle's n fragments (glBitmap, glDrawPixels,
    glCopyPixels), as llvmpipe samples them (measured, docs/GL-SEMANTICS.md §18): each
    enabled unit's at its coordinates coords[u] = (s, t, r, q), one for all fragments,
    filtered at λ = −∞ (magnified: the base level) — unless fcoords (n, 4) gives unit 0's
    own per fragment (a bitmap under a texture matrix). tex, tlev, tops, tenv the units
    as pack_texture gives them. Returns (tcol, tcol0): tcol (max(units, 8), 4) float32
    every unit's texel (zero for a unit off), tcol0 (n, 4) unit 0's per fragment (or
    empty) — window_fragments' inputs."""
    tcol = np.zeros((smax(tops.shape[0], 8), 4), np.float32)
    per_fragment = (fcoords.shape[0] == n and n > 0 and tops.shape[0] > 0
                    and tops[0, T_ON] != 0)
    tcol0 = np.zeros((n if per_fragment else 0, 4), np.float32)
    for u in range(tops.shape[0]):
        if tops[u, T_ON] == 0:
            continue
        own = per_fragment and u == 0
        for k in range(n if own else 1):
            if own:
                cs, ct, cr, cq = fcoords[k, 0], fcoords[k, 1], fcoords[k, 2], fcoords[k, 3]
            else:
                cs, ct, cr, cq = coords[u, 0], coords[u, 1], coords[u, 2], coords[u, 3]
            _window_texel(tex, tlev, tops, tenv, u, cs, ct, cr, cq, tcol)
            if own:
                for c in range(4):
                    tcol0[k, c] = tcol[0, c]
    return tcol, tcol0


@njit(cache=True, nogil=True, error_model="numpy")
def window_fragments(pix, x, y, rgba, z, ops, fp, func, write, mask, depth, color, stencil,
                     tops, tenv, tcol, tcol0):
    """Window fragments that come with their colour and depth (glBitmap, glDrawPixels,
    glCopyPixels: GL 2.1 §3.6–3.7) through texturing, fog and GL's per-fragment
    operations in order, one after another: texture units → fog → scissor → alpha test
    → stencil → depth → blend or logic op → colour mask (the ordered path's tail; the
    stencil face is the caller's, in the OPS row's front slot). pix (N,) the pixel index,
    x and y its column and row, rgba (N, 4) float32 clamped, z (N,) float32; fp the
    FOG_PARAMS row; tops, tenv the units as pack_texture gives them, tcol and tcol0 their
    texels as window_texels gives them (tcol0 (N, 4) unit 0's per fragment, or empty).
    As llvmpipe draws these rectangles (measured, docs/GL-SEMANTICS.md §18) the fog
    coordinate is 0."""
    tcol = tcol.copy()
    prim = np.zeros(4, np.float32)
    textured = False
    for u in range(tops.shape[0]):
        if tops[u, T_ON] != 0:
            textured = True
    per_fragment = (tcol0.shape[0] == pix.shape[0] and pix.shape[0] > 0
                    and tops.shape[0] > 0 and tops[0, T_ON] != 0)
    fogmode = ops[O_FOG]
    f = np.float32(1.0)
    fr = fg = fb = np.float32(0.0)
    if fogmode != 0:   # the fog coordinate of these fragments is 0 (measured)
        f = _fog_factor(fogmode, np.float32(0.0), fp)
        fr, fg, fb = np.float32(fp[F_COLOR]), np.float32(fp[F_COLOR + 1]), np.float32(fp[F_COLOR + 2])
    sx0, sy0, sx1, sy1 = ops[O_SCISSOR], ops[O_SCISSOR + 1], ops[O_SCISSOR + 2], ops[O_SCISSOR + 3]
    afunc, aref = ops[O_ALPHA_FUNC], ops[O_ALPHA_REF]
    st_on = ops[O_STENCIL] != 0
    eight = ops[O_BLEND] != 0 or ops[O_LOGIC] >= 0
    for k in range(pix.shape[0]):
        if x[k] < sx0 or x[k] >= sx1 or y[k] < sy0 or y[k] >= sy1:
            continue
        r, g, b, a = rgba[k, 0], rgba[k, 1], rgba[k, 2], rgba[k, 3]
        if per_fragment:
            for c in range(4):
                tcol[0, c] = tcol0[k, c]
        if textured:
            prim[0], prim[1], prim[2], prim[3] = r, g, b, a
            for u in range(tops.shape[0]):
                if tops[u, T_ON] != 0:
                    r, g, b, a = _texenv_unit(tops[u], tenv[u], tcol, u, prim, r, g, b, a)
        if fogmode != 0:   # Mesa's LRP, as _fragment_rgba
            r = fr + f * (r - fr)
            g = fg + f * (g - fg)
            b = fb + f * (b - fb)
        r, g, b, a = clamp01(r), clamp01(g), clamp01(b), clamp01(a)
        if afunc >= 0 and not _compare(afunc, _to8(a), aref):
            continue
        p = pix[k]
        if not _stencil_depth(p, z[k], st_on, O_ST_FRONT, ops, func, write, depth, stencil):
            continue
        _write_color(p, r, g, b, a, eight, ops, mask, color)


@helper
def _line_coverage_at(aa, v0, v1, v2, fi, e1r, e2r, a1, a2, fa, w0, w1, w2, m00, m01, m02,
                      m10, m11, m12, m20, m21, m22):
    """GL_LINE_SMOOTH: the aaline stage's coverage sat(w − |s|) · sat(l − |t|) of the
    fragment at column fi, its (s, w, t, l) interpolated with the fragment's weights in
    float64 (raster.lines.smooth_line_coverage on the visibility path, bit for bit)."""
    b0, b1, b2 = pixel_weights(e1r + fi * a1, e2r + fi * a2, fa, w0, w1, w2,
                               m00, m01, m02, m10, m11, m12, m20, m21, m22)
    c = np.float32(1.0)
    for h in range(2):
        d = np.float32(np.float64(aa[v0, 2 * h]) * np.float64(b0)
                       + np.float64(aa[v1, 2 * h]) * np.float64(b1)
                       + np.float64(aa[v2, 2 * h]) * np.float64(b2))
        e = np.float32(np.float64(aa[v0, 2 * h + 1]) * np.float64(b0)
                       + np.float64(aa[v1, 2 * h + 1]) * np.float64(b1)
                       + np.float64(aa[v2, 2 * h + 1]) * np.float64(b2))
        c = c * smin(smax(e - abs(d), np.float32(0.0)), np.float32(1.0))
    return c


@njit(cache=True, inline="always")
def _line_attr(lpl, v, nk, kq, fi, fj, attr, row):
    """attr[row, :nk] ← a line's colours at pixel (fi, fj) from its planes lpl[v]
    (phong.gl._lines.line_planes): each colour · (1/w) plane fma(dady, j, fma(dadx, i, a0))
    times float32 1/(the 1/w plane's), as raster.lines.line_colors."""
    f = np.float32
    qx = f(np.float64(lpl[v, kq + 1]) * fi + np.float64(lpl[v, kq]))
    rw = f(1.0) / f(np.float64(lpl[v, kq + 2]) * fj + np.float64(qx))
    n = kq // 3
    for c in range(nk):
        ax = f(np.float64(lpl[v, n + c]) * fi + np.float64(lpl[v, c]))
        attr[row, c] = f(f(np.float64(lpl[v, 2 * n + c]) * fj + np.float64(ax)) * rw)


@njit(cache=True, nogil=True, error_model="numpy")
def ordered_tiles(T, V, tris, verts, sweight, sorig, tile_start, items, region, ts, ntx, W,
                  zlo, zhi, func, write, max_entries, tiles, otris, front_facing, attr,
                  back_offset, flat_vertex, mask, ops, fp, fog, tex, tlev, tops, tenv,
                  tcoord, aa, depth, color, stencil, lpl, scratch):
    """The ordered path over the listed tiles (one thread's share): per tile, the bin
    entries in submission order; per entry, every covered pixel centre (the coverage of
    raster_tiles: exact integer edge functions, the same spans) inside the scissor box,
    in GL's order:

        colour sum → fog → smooth-line coverage → alpha test → stencil test → depth test → depth write if
        ``write`` → blend or logic op → colour write of the channels ``mask`` keeps

    (texturing, every enabled unit in order, goes before the colour sum). ops (OPS int64) and fp (FOG_PARAMS
    float64): the operations' state (pack_ops). depth (H·W) float32 and color (H·W, 4)
    float32 are the framebuffer (GL order, row 0 = bottom), stencil (H·W) uint8 when
    the stencil test is on; tiles own disjoint pixels, so threads never share one.
    attr: per-vertex colours (4 columns, or 8 = primary | secondary), rows V.. the back
    colours (read by back-facing triangles when back_offset = V); flat_vertex (T,): the
    provoking vertex of each input triangle, or empty for smooth shading; fog (V,): the
    fog coordinate per vertex when fog is on; aa (V, 4): the smooth lines' (s, w, t, l)
    per vertex (raster.lines), or empty; lpl (V, 3K + 3): the aliased smooth-shaded
    lines' colour planes per vertex (phong.gl._lines.line_planes; NaN rows: not a line's),
    or empty: a line's fragment takes its colours from them (llvmpipe's line planes,
    docs/GL-SEMANTICS.md §20.3), written into attr's row ``scratch`` (this thread's own)
    and read from there as a flat colour. Blending and logic ops work on the 8-bit
    values the buffer holds, as llvmpipe does (docs/GL-SEMANTICS.md); otherwise each
    value is the visibility path's bit for bit (same setup, weights, interpolation,
    clamp)."""
    tab = np.empty((1, TAB_COLS))
    # the units' texels of a fragment; a unit that is off reads (0, 0, 0, 0) as
    # GL_TEXTUREn (measured), and n may name any of the 8 units
    tcol = np.zeros((smax(tops.shape[0], 8), 4), np.float32)
    prim = np.zeros(4, np.float32)
    flat = flat_vertex.shape[0] > 0
    split = attr.shape[1] == 8
    sx0, sy0, sx1, sy1 = ops[O_SCISSOR], ops[O_SCISSOR + 1], ops[O_SCISSOR + 2], ops[O_SCISSOR + 3]
    afunc, aref = ops[O_ALPHA_FUNC], ops[O_ALPHA_REF]
    st_on = ops[O_STENCIL] != 0
    fogmode = ops[O_FOG]
    eight = ops[O_BLEND] != 0 or ops[O_LOGIC] >= 0
    smooth = aa.shape[0] > 0
    has_lines = lpl.shape[0] > 0
    nk = smin((lpl.shape[1] - 3) // 3, attr.shape[1]) if has_lines else 0
    kq = 3 * ((lpl.shape[1] - 3) // 3) if has_lines else 0
    for q in range(tiles.shape[0]):
        k = tiles[q]
        x0, x1, y0, y1 = _tile_rect(k, region, ts, ntx)
        # scissor test (§4.1.2): the tile's rectangle cut to the box
        x0, x1, y0, y1 = smax(x0, sx0), smin(x1, sx1), smax(y0, sy0), smin(y1, sy1)
        if x0 >= x1 or y0 >= y1:
            continue
        for e in range(tile_start[k], tile_start[k + 1]):
            s = items[e]
            (A0, B0, C0, A1, B1, C1, A2, B2, C2, za, zx, zy,
             jlo, jhi, ilo, ihi) = coverage_setup(s, tris, verts, x0, x1, y0, y1)
            if jlo > jhi or ilo > ihi:
                continue
            _entry_setup(s, T, V, tris, verts, sweight, sorig, tab, 0)
            _entry_xy(s, tris, verts, tab, 0)
            m00, m01, m02, m10, m11, m12, m20, m21, m22 = entry_map(tab, 0)
            t = np.int64(tab[0, TRI])
            off = back_offset if not front_facing[t] else 0
            sbase = O_ST_FRONT if front_facing[t] else O_ST_BACK
            i0, i1, i2 = otris[t, 0] + off, otris[t, 1] + off, otris[t, 2] + off
            v0i, v1i, v2i = otris[t, 0], otris[t, 1], otris[t, 2]
            prov = (flat_vertex[t] + off) if flat else 0
            lrow = np.int64(-1)
            eflat = flat
            if has_lines and not np.isnan(lpl[otris[t, 0], 0]):
                lrow = otris[t, 0]   # a line's quad: its colours from the planes
                i0 = i1 = i2 = prov = scratch
                eflat = True
            fc0 = fc1 = fc2 = np.float32(0.0)
            if fogmode != 0:
                fc0, fc1, fc2 = fog[otris[t, 0]], fog[otris[t, 1]], fog[otris[t, 2]]
            v0 = 1.0 / np.float64(abs(A0)) if A0 != 0 else 0.0
            v1 = 1.0 / np.float64(abs(A1)) if A1 != 0 else 0.0
            v2 = 1.0 / np.float64(abs(A2)) if A2 != 0 else 0.0
            for j in range(jlo, jhi + 1):
                lo, hi = _clamp_span(A0, v0, B0 * j + C0, ilo, ihi)
                lo, hi = _clamp_span(A1, v1, B1 * j + C1, lo, hi)
                lo, hi = _clamp_span(A2, v2, B2 * j + C2, lo, hi)
                if lo > hi:
                    continue
                fj = np.float64(j)
                zc = za + fj * zy
                e1r, e2r, a1, a2, fa, w0, w1, w2 = entry_row(tab, 0, fj)
                for i in range(lo, hi + 1):
                    fi = np.float64(i)
                    zf = np.float32(smin(smax(zc + fi * zx, zlo), zhi))
                    p = j * W + i
                    r = g = b = a = np.float32(0.0)
                    if lrow >= 0:
                        _line_attr(lpl, lrow, nk, kq, fi, fj, attr, scratch)
                    if afunc >= 0:
                        r, g, b, a = _shade_at(attr, i0, i1, i2, prov, eflat, split, fi, fj,
                                               tab, e1r, e2r, a1, a2, fa, w0, w1, w2, m00,
                                               m01, m02, m10, m11, m12, m20, m21, m22, fc0,
                                               fc1, fc2, fogmode, fp, tex, tlev, tops,
                                               tenv, tcoord, v0i, v1i, v2i, tcol, prim)
                        if smooth:  # the aaline stage, at the end of the fragment shader
                            a = a * _line_coverage_at(aa, v0i, v1i, v2i, fi, e1r, e2r, a1, a2,
                                                      fa, w0, w1, w2, m00, m01, m02, m10, m11,
                                                      m12, m20, m21, m22)
                        # alpha test (§4.1.4), on the 8-bit alpha (measured)
                        if not _compare(afunc, _to8(a), aref):
                            continue
                    if not _stencil_depth(p, zf, st_on, sbase, ops, func, write, depth,
                                          stencil):
                        continue
                    if afunc < 0:  # (the colour of a fragment that passed, computed once)
                        r, g, b, a = _shade_at(attr, i0, i1, i2, prov, eflat, split, fi, fj,
                                               tab, e1r, e2r, a1, a2, fa, w0, w1, w2, m00,
                                               m01, m02, m10, m11, m12, m20, m21, m22, fc0,
                                               fc1, fc2, fogmode, fp, tex, tlev, tops,
                                               tenv, tcoord, v0i, v1i, v2i, tcol, prim)
                        if smooth:  # the aaline stage, at the end of the fragment shader
                            a = a * _line_coverage_at(aa, v0i, v1i, v2i, fi, e1r, e2r, a1, a2,
                                                      fa, w0, w1, w2, m00, m01, m02, m10, m11,
                                                      m12, m20, m21, m22)
                    _write_color(p, r, g, b, a, eight, ops, mask, color)


_NO_FLAT = np.empty(0, np.int64)
_NO_FLAT.flags.writeable = False
_NO_FOG = np.zeros(0, np.float32)
_NO_FOG.flags.writeable = False
_NO_LPL = np.zeros((0, 15), np.float32)
_NO_LPL.flags.writeable = False


def _pack_unit(tex: Texture2D, tops: np.ndarray, tenv: np.ndarray) -> tuple:
    """One unit's TEX row and env row (filled in place) and its levels."""
    tops[T_ON] = 1
    tops[T_D], tops[T_H], tops[T_W] = (tex.texels.shape[:3] if tex.dim == 3
                                       else (1, *tex.texels.shape[:2]))
    tops[T_DIM] = tex.dim
    tops[T_WRAP_R] = TEX_WRAPS[tex.wrap_r]
    tops[T_WRAP_S], tops[T_WRAP_T] = TEX_WRAPS[tex.wrap_s], TEX_WRAPS[tex.wrap_t]
    tops[T_FILTER], tops[T_ENV] = TEX_FILTERS[tex.filter], TEX_ENVS[tex.env]
    tops[T_BASE] = TEX_BASES[tex.base]
    minf, mip = ((tops[T_FILTER], 0) if tex.min_filter is None
                 else TEX_MIN_FILTERS[tex.min_filter])
    levels = (tex.texels, *tex.levels) if mip else (tex.texels,)
    if tex.dim == 6:   # level l, face f at index 6·l + f
        if len(tex.levels) % 6:
            raise ValueError(f"a cube map's levels come 6 faces at a time; got "
                             f"{len(tex.levels)}")
        levels = (tex.texels, *tex.faces, *(tex.levels if mip else ()))
        tops[T_MINF], tops[T_MIP], tops[T_LAST] = minf, mip, len(levels) // 6 - 1
    else:
        tops[T_MINF], tops[T_MIP], tops[T_LAST] = minf, mip, len(levels) - 1
    tops[T_LOD] = int(mip != 0 or minf != tops[T_FILTER])
    # llvmpipe's sampler state (lp_sampler_static_sampler_state): the bias and clamps
    # apply only when they can change the lod; min = max forces that lod
    min_lod, max_lod = max(tex.min_lod, 0.0), tex.max_lod
    if max_lod < min_lod:
        min_lod, max_lod = max_lod, min_lod
    if mip:
        tops[T_EQ] = int(min_lod == max_lod)
        tops[T_ADJ] = int(tex.lod_bias != 0.0 or min_lod > 0.0 or max_lod < 15.0)
    if tex.env == "combine":
        c = tex.combine or ("modulate", "modulate", "texture", "previous", "constant",
                            "texture", "previous", "constant", "src_color", "src_color",
                            "src_alpha", "src_alpha", "src_alpha", "src_alpha", 1.0, 1.0)
        tops[T_COMB_RGB], tops[T_COMB_A] = TEX_COMBINE_FUNCS[c[0]], TEX_COMBINE_FUNCS[c[1]]
        for k in range(6):
            tops[T_CSRC + k] = TEX_COMBINE_SOURCES[c[2 + k]]
            tops[T_COP + k] = TEX_COMBINE_OPERANDS[c[8 + k]]
        tenv[E_RGB_SCALE], tenv[E_A_SCALE] = c[14], c[15]
    tenv[:4], tenv[4:8] = tex.env_color, tex.border
    tenv[E_BIAS], tenv[E_MINLOD] = tex.lod_bias, min_lod
    tenv[E_MAXLOD] = max_lod if max_lod < 15.0 else 1000.0
    if tex.wide:
        if len(tex.wide) != 4:
            raise ValueError(f"wide must give the bits of 4 channels; got {tex.wide!r}")
        tops[T_WIDE] = tenv[E_WIDE] = 1
        for c, b in enumerate(tex.wide):
            tenv[E_WIDE + 1 + c] = np.float32(1.0) / np.float32((1 << b) - 1 if b else 1)
    elif tex.narrow:
        if len(tex.narrow) != 4:
            raise ValueError(f"narrow must give the bits of 4 channels; got {tex.narrow!r}")
        tenv[E_WIDE] = 2
        for c, b in enumerate(tex.narrow):
            b = b if 0 < b < 8 else 8
            tenv[E_WIDE + 1 + c] = np.float32(1.0) / np.float32((1 << b) - 1)
            tenv[E_WIDE + 5 + c] = 8 - b
    return levels


def _rows(lv: np.ndarray, wide: bool) -> np.ndarray:
    """A level's texels as the kernel's rows: (n, 4) uint8, or for a wide texture two rows
    per texel (v >> 8, v & 255)."""
    if not wide:
        return np.ascontiguousarray(lv, np.uint8).reshape(-1, 4)
    v = np.ascontiguousarray(lv, np.uint16).reshape(-1, 4)
    out = np.empty((2 * v.shape[0], 4), np.uint8)
    out[0::2], out[1::2] = v >> 8, v & 255
    return out


def pack_texture(tex) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(texels of every unit's levels (N, 4), level table (L, 4) offset/width/height/depth, TEX
    int64 rows (units, TEX.size), float64 env | border colour | lod rows (units, TENV_SIZE)) for
    the kernel. ``tex``: a Texture2D (unit 0), or one Texture2D or None per unit."""
    units = (tex,) if tex is None or isinstance(tex, Texture2D) else tuple(tex)
    tops = np.zeros((max(len(units), 1), TEX.size), np.int64)
    tenv = np.zeros((max(len(units), 1), TENV_SIZE), np.float64)
    all_levels: list = []
    wide: list = []
    for u, t in enumerate(units):
        if t is None:
            continue
        tops[u, T_LBASE] = len(all_levels)
        levels = _pack_unit(t, tops[u], tenv[u])
        all_levels.extend(levels)
        wide.extend([bool(t.wide)] * len(levels))
    if not all_levels:
        return _NO_TEX, _NO_LEV, tops, tenv
    tlev = np.zeros((len(all_levels), 4), np.int64)
    off = 0
    for k, lv in enumerate(all_levels):
        d, h, w = lv.shape[:3] if lv.ndim == 4 else (1, *lv.shape[:2])
        tlev[k] = off, w, h, d
        off += d * h * w * (2 if wide[k] else 1)
    flat = np.concatenate([_rows(lv, wk) for lv, wk in zip(all_levels, wide, strict=True)])
    return ro(flat), ro(tlev), tops, tenv


_NO_LEV = np.zeros((1, 4), np.int64)
_NO_LEV.flags.writeable = False
_NO_TEX = np.zeros((1, 4), np.uint8)
_NO_TEX.flags.writeable = False
_NO_AA = ro(np.zeros((0, 4), np.float32))
_NO_TC = np.zeros((0, 4), np.float32)
_NO_TC.flags.writeable = False


#: untextured draws without smooth lines run ordered_plain_tiles (the same values as
#: ordered_tiles, which tests compare with it: False runs ordered_tiles for every draw)
PLAIN_KERNEL = True


def draw_ordered(binned: Binned, depth: np.ndarray, color: np.ndarray, triangles: np.ndarray,
                 attr: np.ndarray, state: FragmentState, two_sided: bool = False,
                 flat_vertex: np.ndarray | None = None, fog: np.ndarray | None = None,
                 stencil: np.ndarray | None = None,
                 texcoord: np.ndarray | None = None,
                 line_coverage: np.ndarray | None = None,
                 line_planes: np.ndarray | None = None) -> None:
    """Run the ordered path over one draw's binned triangles into the framebuffer:
    ``depth`` (H, W) float32 and ``color`` (H·W, 4) float32, both GL orientation;
    ``stencil`` (H, W) uint8, or None when the framebuffer has no stencil buffer (the
    stencil test then passes, GL 2.1 §4.1.5).

    ``attr``: per-vertex colours, clamped per vertex, (V, 4) or (V, 8) = primary |
    secondary; with ``two_sided`` rows V..2V−1 are the back colours (what
    phong.pipeline.renderer.resolve_colors takes, as one array). ``fog`` (V,): the fog
    coordinate of each vertex (|z_e| or glFogCoord), needed when ``state.fog`` is set;
    ``texcoord`` (V, 4): (s, t, r, q) of each vertex after the texture matrix, needed when
    ``state.texture`` is set. ``line_coverage`` (V, 4): GL_LINE_SMOOTH's (s, w, t, l) per
    vertex (phong.gl._lines.coverage_inputs), or None. ``line_planes`` (V, 3K + 3): the
    aliased smooth-shaded lines' colour planes (phong.gl._lines.line_planes), or None.
    ``state``'s depth test and masks must be those ``binned`` was made with (func and
    write are read from it)."""
    if binned.empty or binned.items.shape[0] == 0:
        return
    ops, fp = pack_ops(state, binned.width, binned.height, stencil is not None)
    if state.fog is not None:
        if fog is None or np.shape(fog) != (binned.V,):
            raise ValueError(f"fog must be one fog coordinate per vertex, shape ({binned.V},), "
                             f"when state.fog is set; got "
                             f"{None if fog is None else np.shape(fog)}")
        fog = ro(np.ascontiguousarray(fog, dtype=np.float32))
    else:
        fog = _NO_FOG
    if ops[O_STENCIL]:
        if stencil.shape != depth.shape or stencil.dtype != np.uint8:
            raise ValueError(f"stencil must be a uint8 array of shape {depth.shape}; got "
                             f"{stencil.dtype} {stencil.shape}")
        st = stencil.reshape(-1)
    else:
        st = np.zeros(0, np.uint8)
    tex, tlev, tops, tenv = pack_texture(state.texture)
    if state.texture is not None:
        nc = 4 * tops.shape[0]
        if texcoord is None or np.shape(texcoord) != (binned.V, nc):
            raise ValueError(f"texcoord must be (s, t, r, q) per vertex and unit, shape "
                             f"({binned.V}, {nc}), when state.texture is set; got "
                             f"{None if texcoord is None else np.shape(texcoord)}")
        tcoord = ro(np.ascontiguousarray(texcoord, dtype=np.float32))
    else:
        tcoord = _NO_TC
    busy = np.flatnonzero(np.diff(binned.tile_start))
    parts = interleave(busy.astype(np.int64), n_threads() if len(binned.items) >= 64 else 1)
    mask = np.array(state.color_mask, dtype=np.bool_)
    V = binned.V
    args = (binned.T, V, binned.tris, binned.verts, ro(binned.sweight), ro(binned.sorig),
            ro(binned.tile_start), ro(binned.items), ro(binned.region), TILE, binned.ntx,
            binned.width, binned.zlo, binned.zhi, binned.func, binned.write,
            binned.max_entries)
    rest = (ro(np.ascontiguousarray(triangles, dtype=np.int64)),
            ro(np.ascontiguousarray(binned.front_facing, dtype=np.bool_)),
            ro(np.ascontiguousarray(attr, dtype=np.float32)), np.int64(V if two_sided else 0),
            _NO_FLAT if flat_vertex is None else ro(np.ascontiguousarray(flat_vertex,
                                                                         dtype=np.int64)),
            ro(mask), ro(ops), ro(fp), fog, tex, tlev, ro(tops), ro(tenv), tcoord,
            _NO_AA if line_coverage is None else ro(np.ascontiguousarray(line_coverage,
                                                                         dtype=np.float32)),
            depth.reshape(-1), color, st)
    if (PLAIN_KERNEL and line_coverage is None and line_planes is None
            and tops.shape[0] == 1 and tops[0, T_ON] == 0):
        plain = rest[:9] + rest[15:]   # no texture, no line coverage, no line planes
        # the busy tiles taken a few at a time by each thread (tiles own their pixels: any
        # split draws the same image)
        threads = len(parts)
        run_shared(ordered_plain_tiles, args + (busy.astype(np.int64),) + plain
                   + (np.zeros(1 if threads > 1 else 0, np.int64),), threads)
        return
    # a line's colours from its planes go through attr rows of their own, one per thread
    # (the kernel writes there: attr is a writable copy for it)
    a = np.ascontiguousarray(attr, dtype=np.float32)
    wide = np.empty((a.shape[0] + (len(parts) if line_planes is not None else 0),
                     a.shape[1]), np.float32)
    wide[:a.shape[0]] = a
    rest = rest[:2] + (wide,) + rest[3:]
    lpl = (_NO_LPL if line_planes is None
           else ro(np.ascontiguousarray(line_planes, dtype=np.float32)))
    run_parts(ordered_tiles, [args + (p,) + rest + (lpl, np.int64(a.shape[0] + k))
                              for k, p in enumerate(parts)])


def write_masked(color: np.ndarray, pixel: np.ndarray, values: np.ndarray,
                 color_mask) -> None:
    """color[pixel] ← values (P, 4), only in the channels ``color_mask`` keeps (glColorMask,
    §4.2.2): the visibility path's colour write, one value per pixel."""
    if all(color_mask):
        color[pixel] = values
        return
    keep = np.array(color_mask, dtype=bool)
    px = color[pixel]
    px[:, keep] = values[:, keep]
    color[pixel] = px


#: k / 255.0 as float32 for k = 0..255: an 8-bit blend result as the colour buffer stores it
_UNORM8 = (np.arange(256) / 255.0).astype(np.float32)
#: _mul8(a, b) at a·256 + b for a, b = 0..255 (uint8: the products are 0..255)
_MUL8 = ((lambda ab: (ab + (ab >> 8) + 128) >> 8)(
    np.arange(256, dtype=np.int64)[:, None] * np.arange(256, dtype=np.int64)[None, :])
    .astype(np.uint8).reshape(-1))
#: ordered_plain_tiles' prefetch distances (bin entries ahead): triangle rows, vertex rows
_PD1, _PD2 = 8, 4
#: tiles a thread of ordered_plain_tiles takes at a time from the shared list
_GRAB_TILES = 4


@njit(cache=True, inline="always")
def _next_tiles(grab, shared, q, qend, n, nq):
    """The tiles [q, qend) of nq a thread works on at its tile loop's iteration n: the same
    while q < qend, else the next _GRAB_TILES from the shared counter grab, or (not
    shared) all of them from n. q ≥ nq: none left."""
    if q == qend:
        q = fetch_add(grab, _GRAB_TILES) if shared else n
        qend = smin(q + _GRAB_TILES, nq) if shared else nq
    return q, qend


@njit(cache=True, nogil=True, error_model="numpy")
def ordered_plain_tiles(T, V, tris, verts, sweight, sorig, tile_start, items, region, ts, ntx,
                        W, zlo, zhi, func, write, max_entries, tiles, otris, front_facing, attr,
                        back_offset, flat_vertex, mask, ops, fp, fog, depth, color, stencil,
                        grab):
    """``ordered_tiles`` for an untextured draw without smooth lines (the same arguments
    less the texture and line-coverage ones, and ``grab``: int64[1], the next tile of
    ``tiles`` not taken yet, shared by the threads that run this call (threads.run_shared:
    they finish together however the machine schedules them), or empty: every tile of
    ``tiles``), the same operations in the same order with the same values. The
    fragment's colour (_shade_at / _fragment_rgba), the depth test (_stencil_depth without
    stencil) and the colour write (_write_color) are written out on scalars: an inline
    helper that takes arrays binds them to new variables, an atomic reference count update
    each per fragment (docs/PERFORMANCE.md, branch fragspeed).

    Each tile keeps its destination in tile-local buffers for its whole bin list, loaded
    once and written back once (docs/PERFORMANCE.md, blend4): the depth without stencil
    (float32, the same values), the colour under the usual transparency blend as the
    unorm8 values the blend reads (_to8 of the clamped float; a written channel holds
    o / 255.0, whose _to8 is o again), written back to the pixels a fragment wrote. The
    bin list's triangle, vertex and colour rows are prefetched a few entries ahead."""
    flat = flat_vertex.shape[0] > 0
    split = attr.shape[1] == 8
    sx0, sy0, sx1, sy1 = ops[O_SCISSOR], ops[O_SCISSOR + 1], ops[O_SCISSOR + 2], ops[O_SCISSOR + 3]
    afunc, aref = ops[O_ALPHA_FUNC], ops[O_ALPHA_REF]
    st_on = ops[O_STENCIL] != 0
    fogmode = ops[O_FOG]
    eight = ops[O_BLEND] != 0 or ops[O_LOGIC] >= 0
    logic = ops[O_LOGIC]
    eq_rgb, eq_a = ops[O_BLEND_EQ], ops[O_BLEND_EQ + 1]
    f_srgb, f_drgb = ops[O_BLEND_F], ops[O_BLEND_F + 1]
    f_sa, f_da = ops[O_BLEND_F + 2], ops[O_BLEND_F + 3]
    cr, cg, cb, ca = ops[O_BLEND_C], ops[O_BLEND_C + 1], ops[O_BLEND_C + 2], ops[O_BLEND_C + 3]
    # the usual transparency blend, its factors and equation written out
    over = (logic < 0 and eq_rgb == 0 and eq_a == 0 and f_srgb == 6 and f_sa == 6
            and f_drgb == 7 and f_da == 7)
    mr, mg, mb, ma = mask[0], mask[1], mask[2], mask[3]
    fscale, fbias = np.float32(fp[F_SCALE]), np.float32(fp[F_BIAS])
    fkexp, fkexp2 = np.float32(fp[F_KEXP]), np.float32(fp[F_KEXP2])
    fr, fg, fb = np.float32(fp[F_COLOR]), np.float32(fp[F_COLOR + 1]), np.float32(fp[F_COLOR + 2])
    ldepth = not st_on     # the tile's depth in dz (with stencil: _stencil_depth, in place)
    lcolor = eight and over   # the tile's colour as unorm8 in d8, hit: written pixels
    dz = np.empty(ts * ts, np.float32)
    d8 = np.empty(ts * ts * 4, np.uint8)
    hit = np.empty(ts * ts, np.bool_)
    nitems, nq = items.shape[0], tiles.shape[0]
    shared = grab.shape[0] > 0
    q = qend = 0   # the tiles [q, qend) this thread has taken
    for n in range(nq):   # one tile an iteration (this thread takes at most nq)
        q, qend = _next_tiles(grab, shared, q, qend, n, nq)
        if q >= nq:
            break
        k = tiles[q]
        q += 1
        x0, x1, y0, y1 = _tile_rect(k, region, ts, ntx)
        x0, x1, y0, y1 = smax(x0, sx0), smin(x1, sx1), smax(y0, sy0), smin(y1, sy1)
        if x0 >= x1 or y0 >= y1 or tile_start[k] == tile_start[k + 1]:
            continue
        tw = x1 - x0   # the local buffers' row length: pixel (i, j) at (j - y0)·tw + i - x0
        for j in range(y0, y1):
            rb, lb = j * W, (j - y0) * tw - x0
            if ldepth:
                for i in range(x0, x1):   # (unsigned indices: no wraparound, one copy)
                    dz[np.uint64(lb + i)] = depth[np.uint64(rb + i)]
            if lcolor:   # the blend's destination values (& 255: a NaN's integer, as below)
                for i in range(x0, x1):
                    l4, pu = (lb + i) * 4, np.uint64(rb + i)
                    d8[np.uint64(l4)] = np.uint8(_to8(clamp01(color[pu, 0])) & 255)
                    d8[np.uint64(l4 + 1)] = np.uint8(_to8(clamp01(color[pu, 1])) & 255)
                    d8[np.uint64(l4 + 2)] = np.uint8(_to8(clamp01(color[pu, 2])) & 255)
                    d8[np.uint64(l4 + 3)] = np.uint8(_to8(clamp01(color[pu, 3])) & 255)
                    hit[np.uint64(lb + i)] = False
        for e in range(tile_start[k], tile_start[k + 1]):
            # prefetch: the triangle rows _PD1 entries ahead, their vertex rows _PD2 ahead
            if e + _PD1 < nitems:
                s8 = items[e + _PD1]
                prefetch2(tris, s8, 0)
                if s8 < T:
                    prefetch2(otris, s8, 0)
                    prefetch1(front_facing, s8)
            if e + _PD2 < nitems:
                s4 = items[e + _PD2]
                pa, pb, pc = tris[s4, 0], tris[s4, 1], tris[s4, 2]
                # (a row of six float64 can span two cache lines)
                prefetch2(verts, pa, 0)
                prefetch2(verts, pa, 5)
                prefetch2(verts, pb, 0)
                prefetch2(verts, pb, 5)
                prefetch2(verts, pc, 0)
                prefetch2(verts, pc, 5)
                if s4 < T:
                    prefetch2(attr, otris[s4, 0], 0)
                    prefetch2(attr, otris[s4, 1], 0)
                    prefetch2(attr, otris[s4, 2], 0)
            s = items[e]
            # coverage_setup and _entry_setup written out on scalars, the setup once (the
            # two helpers each run it, and the entry table went through memory)
            (swapped, area, X0, Y0, X1, Y1, X2, Y2, z0, z1, z2, w0, w1, w2,
             va, vb, vc) = _setup(s, tris, verts)
            A0, B0, C0, _ = _edge(X1, Y1, X2, Y2)
            A1, B1, C1, g1 = _edge(X2, Y2, X0, Y0)
            A2, B2, C2, g2 = _edge(X0, Y0, X1, Y1)
            jlo = smax(y0, (smin(smin(Y0, Y1), Y2) + FIX - 1) >> 8)
            jhi = smin(y1 - 1, smax(smax(Y0, Y1), Y2) >> 8)
            ilo = smax(x0, (smin(smin(X0, X1), X2) + FIX - 1) >> 8)
            ihi = smin(x1 - 1, smax(smax(X0, X1), X2) >> 8)
            if jlo > jhi or ilo > ihi:
                continue
            za, zx, zy = _zplane(s, tris, verts)
            clipped = s >= T
            m00 = m01 = m02 = m10 = m11 = m12 = m20 = m21 = m22 = 0.0
            if clipped:   # the clipper's weights of the original vertices
                t = sorig[s - T]
                m00, m01, m02 = sweight[va - V, 0], sweight[va - V, 1], sweight[va - V, 2]
                m10, m11, m12 = sweight[vb - V, 0], sweight[vb - V, 1], sweight[vb - V, 2]
                m20, m21, m22 = sweight[vc - V, 0], sweight[vc - V, 1], sweight[vc - V, 2]
            else:
                t = s
            off = back_offset if not front_facing[t] else 0
            sbase = O_ST_FRONT if front_facing[t] else O_ST_BACK
            i0, i1, i2 = otris[t, 0] + off, otris[t, 1] + off, otris[t, 2] + off
            prov = (flat_vertex[t] + off) if flat else 0
            # the vertices' colours in scalars, read once per entry (the colour buffer's
            # stores would make LLVM read them again at every fragment)
            q0, q1, q2 = (prov, prov, prov) if flat else (i0, i1, i2)
            x0r, x0g, x0b, x0a = attr[q0, 0], attr[q0, 1], attr[q0, 2], attr[q0, 3]
            x1r, x1g, x1b, x1a = attr[q1, 0], attr[q1, 1], attr[q1, 2], attr[q1, 3]
            x2r, x2g, x2b, x2a = attr[q2, 0], attr[q2, 1], attr[q2, 2], attr[q2, 3]
            y0r = y0g = y0b = y0a = y1r = y1g = y1b = y1a = np.float32(0.0)
            y2r = y2g = y2b = y2a = np.float32(0.0)
            if split:
                y0r, y0g, y0b, y0a = attr[q0, 4], attr[q0, 5], attr[q0, 6], attr[q0, 7]
                y1r, y1g, y1b, y1a = attr[q1, 4], attr[q1, 5], attr[q1, 6], attr[q1, 7]
                y2r, y2g, y2b, y2a = attr[q2, 4], attr[q2, 5], attr[q2, 6], attr[q2, 7]
            fc0 = fc1 = fc2 = np.float32(0.0)
            if fogmode != 0:
                fc0, fc1, fc2 = fog[otris[t, 0]], fog[otris[t, 1]], fog[otris[t, 2]]
            narrow = ihi - ilo < SMALL
            v0 = v1 = v2 = 0.0
            if not narrow:   # |1/A| for _clamp_span
                v0 = 1.0 / np.float64(abs(A0)) if A0 != 0 else 0.0
                v1 = 1.0 / np.float64(abs(A1)) if A1 != 0 else 0.0
                v2 = 1.0 / np.float64(abs(A2)) if A2 != 0 else 0.0
            # the entry table's values (float64 columns, exact for these integers)
            a1, a2, fa = np.float64(A1), np.float64(A2), np.float64(area)
            e1b, e1c = np.float64(B1), np.float64(C1 + g1)
            e2b, e2c = np.float64(B2), np.float64(C2 + g2)
            for j in range(jlo, jhi + 1):
                r0, r1, r2 = B0 * j + C0, B1 * j + C1, B2 * j + C2
                if narrow:   # the covered run found pixel by pixel (no divisions): the
                    # same columns, {i : A·i + r >= 0 for the three edges} is an interval;
                    # its first and last column, every column tested (no branch on the
                    # edge values: a search loop's exit was mispredicted at every row)
                    lo, hi = ihi + 1, ilo - 1
                    for i in range(ilo, ihi + 1):
                        cov = ((A0 * i + r0) | (A1 * i + r1) | (A2 * i + r2)) >= 0
                        lo = smin(lo, i) if cov else lo
                        hi = i if cov else hi
                else:
                    lo, hi = _clamp_span(A0, v0, r0, ilo, ihi)
                    lo, hi = _clamp_span(A1, v1, r1, lo, hi)
                    lo, hi = _clamp_span(A2, v2, r2, lo, hi)
                if lo > hi:
                    continue
                fj = np.float64(j)
                zc = za + fj * zy
                e1r = e1b * fj + e1c   # raster._kernels.entry_row
                e2r = e2b * fj + e2c
                lrow = (j - y0) * tw - x0
                for i in range(lo, hi + 1):
                    fi = np.float64(i)
                    zf = np.float32(smin(smax(zc + fi * zx, zlo), zhi))
                    p = j * W + i
                    lp = lrow + i   # the pixel in the tile's buffers
                    # alpha test off: the stencil and depth tests, then the colour; on: the
                    # colour and the alpha test before them (straight code: a loop over
                    # the two orders kept LLVM from optimizing the fragment, branch
                    # blendfast, docs/PERFORMANCE.md)
                    if afunc < 0:
                        if st_on:
                            if not _stencil_depth(p, zf, st_on, sbase, ops, func, write, depth,
                                                  stencil):
                                continue
                        else:
                            if not _depth_pass(func, zf, dz[lp]):
                                continue
                            if write:
                                dz[lp] = zf
                    # the fragment's colour: fragment._shade_at without texturing
                    # (an unclipped triangle's map only permutes: swapped_weights is
                    # pixel_weights with it, bit for bit)
                    if clipped:
                        b0, b1, b2 = pixel_weights(e1r + fi * a1, e2r + fi * a2, fa, w0,
                                                   w1, w2, m00, m01, m02, m10, m11, m12,
                                                   m20, m21, m22)
                    else:
                        b0, b1, b2 = swapped_weights(e1r + fi * a1, e2r + fi * a2, fa, w0,
                                                     w1, w2, swapped)
                    if flat:
                        r, g, b, a = x0r, x0g, x0b, x0a
                    else:
                        r = lerp3(b0, b1, b2, x0r, x1r, x2r)
                        g = lerp3(b0, b1, b2, x0g, x1g, x2g)
                        b = lerp3(b0, b1, b2, x0b, x1b, x2b)
                        a = lerp3(b0, b1, b2, x0a, x1a, x2a)
                    if split:
                        if flat:
                            r, g, b, a = r + y0r, g + y0g, b + y0b, a + y0a
                        else:
                            r = r + lerp3(b0, b1, b2, y0r, y1r, y2r)
                            g = g + lerp3(b0, b1, b2, y0g, y1g, y2g)
                            b = b + lerp3(b0, b1, b2, y0b, y1b, y2b)
                            a = a + lerp3(b0, b1, b2, y0a, y1a, y2a)
                    if fogmode != 0:   # _fog_factor and Mesa's LRP
                        fcf = np.float32(lerp3(b0, b1, b2, fc0, fc1, fc2))
                        if fogmode == 1:
                            f = fcf * fscale + fbias
                        elif fogmode == 2:
                            f = np.exp2(-(fcf * fkexp))
                        else:
                            tf = fcf * fkexp2
                            f = np.exp2(-(tf * tf))
                        f = clamp01(np.float32(f))
                        r = fr + f * (r - fr)
                        g = fg + f * (g - fg)
                        b = fb + f * (b - fb)
                    r, g, b, a = clamp01(r), clamp01(g), clamp01(b), clamp01(a)
                    if afunc >= 0:
                        # alpha test (§4.1.4), on the 8-bit alpha (measured)
                        if not _compare(afunc, _to8(a), aref):
                            continue
                        if st_on:
                            if not _stencil_depth(p, zf, st_on, sbase, ops, func, write, depth,
                                                  stencil):
                                continue
                        else:
                            if not _depth_pass(func, zf, dz[lp]):
                                continue
                            if write:
                                dz[lp] = zf
                    # _write_color: blend (§4.1.8) or logic op (§4.1.10) in 8 bits, the mask
                    if not eight:
                        if mr:
                            color[p, 0] = r
                        if mg:
                            color[p, 1] = g
                        if mb:
                            color[p, 2] = b
                        if ma:
                            color[p, 3] = a
                        continue
                    sr, sg, sb, sa = _to8(r), _to8(g), _to8(b), _to8(a)
                    if over:   # _blend8 / _factor8 of (SRC_ALPHA, ONE_MINUS_SRC_ALPHA, ADD)
                        # on the tile's unorm8 destination (lcolor)
                        # (_mul8 from its table: rows a·256, & 255 keeps a NaN's garbage
                        # integer inside it)
                        l4 = lp * 4
                        dr, dg = np.int64(d8[l4]), np.int64(d8[l4 + 1])
                        db, da = np.int64(d8[l4 + 2]), np.int64(d8[l4 + 3])
                        ka, kd = (sa & 255) * 256, (255 - (sa & 255)) * 256
                        orr = smin(np.int64(_MUL8[ka + (sr & 255)])
                                   + np.int64(_MUL8[kd + (dr & 255)]), 255)
                        og = smin(np.int64(_MUL8[ka + (sg & 255)])
                                  + np.int64(_MUL8[kd + (dg & 255)]), 255)
                        ob = smin(np.int64(_MUL8[ka + (sb & 255)])
                                  + np.int64(_MUL8[kd + (db & 255)]), 255)
                        oa = smin(np.int64(_MUL8[ka + (sa & 255)])
                                  + np.int64(_MUL8[kd + (da & 255)]), 255)
                        if mr:
                            d8[l4] = np.uint8(orr)
                        if mg:
                            d8[l4 + 1] = np.uint8(og)
                        if mb:
                            d8[l4 + 2] = np.uint8(ob)
                        if ma:
                            d8[l4 + 3] = np.uint8(oa)
                        hit[lp] = True
                        continue
                    dr, dg = _to8(clamp01(color[p, 0])), _to8(clamp01(color[p, 1]))
                    db, da = _to8(clamp01(color[p, 2])), _to8(clamp01(color[p, 3]))
                    if logic >= 0:
                        orr, og = _logic8(logic, sr, dr), _logic8(logic, sg, dg)
                        ob, oa = _logic8(logic, sb, db), _logic8(logic, sa, da)
                    else:
                        orr = _blend8(eq_rgb, _factor8(f_srgb, sr, sa, dr, da, cr, ca, False),
                                      _factor8(f_drgb, sr, sa, dr, da, cr, ca, False), sr, dr)
                        og = _blend8(eq_rgb, _factor8(f_srgb, sg, sa, dg, da, cg, ca, False),
                                     _factor8(f_drgb, sg, sa, dg, da, cg, ca, False), sg, dg)
                        ob = _blend8(eq_rgb, _factor8(f_srgb, sb, sa, db, da, cb, ca, False),
                                     _factor8(f_drgb, sb, sa, db, da, cb, ca, False), sb, db)
                        oa = _blend8(eq_a, _factor8(f_sa, sa, sa, da, da, ca, ca, True),
                                     _factor8(f_da, sa, sa, da, da, ca, ca, True), sa, da)
                    if mr:
                        color[p, 0] = np.float32(orr / 255.0)
                    if mg:
                        color[p, 1] = np.float32(og / 255.0)
                    if mb:
                        color[p, 2] = np.float32(ob / 255.0)
                    if ma:
                        color[p, 3] = np.float32(oa / 255.0)
        for j in range(y0, y1):   # the tile's buffers written back
            rb, lb = j * W, (j - y0) * tw - x0
            if ldepth and write:
                for i in range(x0, x1):
                    depth[np.uint64(rb + i)] = dz[np.uint64(lb + i)]
            if lcolor:   # (o / 255.0 as float32, from a table)
                for i in range(x0, x1):
                    if hit[lb + i]:
                        l4 = (lb + i) * 4
                        if mr:
                            color[rb + i, 0] = _UNORM8[d8[l4]]
                        if mg:
                            color[rb + i, 1] = _UNORM8[d8[l4 + 1]]
                        if mb:
                            color[rb + i, 2] = _UNORM8[d8[l4 + 2]]
                        if ma:
                            color[rb + i, 3] = _UNORM8[d8[l4 + 3]]
