"""The fixed-function lighting equation of OpenGL 2.1, §2.14.1.

For a point with eye-space position P and normal n, material m, lights i and
the light model s::

    c = e_m + a_m*a_s                                     emission + global ambient
      + Σ_i att_i · spot_i · [ a_m*a_i                     light ambient
                             + (n ⊙ L_i) d_m*d_i           diffuse (Lambert)
                             + f_i (n ⊙ H_i)^s_m s_m*s_i ] specular (Blinn)
    alpha = alpha of d_m

with ``x ⊙ y = max(x·y, 0)``, ``*`` the component-wise product of RGBA colours,
f_i = 1 where n·L_i > 0 (else 0) and 0^0 = 1. The sum is clamped to [0, 1]
once, at the end. The textbook Phong variant replaces (n ⊙ H) by (R ⊙ V) with
R = 2(n·L)n − L.

This module is the only implementation of that equation in phong: flat,
Gouraud and per-pixel Phong shading and the GL layer all evaluate it through
:func:`shade_lanes`, which lights a batch of points in SIMD lanes (the per-pixel
kernel directly, everything else through :func:`shade`). Lights, materials and
the light model are frozen dataclasses with GL's defaults (GL 2.1, Tables 2.10–2.11).

The kernels compute in the precision of the light table they get: float64 for vertices,
triangles and :func:`shade`, float32 (:data:`PIXEL_PRECISION`) for Phong's pixels.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.extending import intrinsic

from phong.pipeline.pixel import clamp01
from phong.runtime import warmup
from phong.runtime.jit import empty, helper, kernel, like, smax, smin, tiny
from phong.runtime.layout import Layout
from phong.runtime.threads import ro, run_parts, shares

__all__ = [
    "Light",
    "Material",
    "LightModel",
    "Shading",
    "LightSample",
    "shade",
    "sample_light",
    "attenuation",
    "half_vector",
    "reflect",
    "MAX_SHININESS",
    "MAX_SPOT_EXPONENT",
    "PIXEL_PRECISION",
]

MAX_SHININESS = 128.0
MAX_SPOT_EXPONENT = 128.0
# Per-pixel (Phong) lighting runs in float32 lanes, as a GPU's fragment shader does: twice
# the lanes per SIMD instruction of float64 and a divider several times as fast; vertices,
# triangles and shade() light in float64
PIXEL_PRECISION = np.float32

_EPS = 1e-30  # guards 0/0 in normalisations; a zero vector stays zero
_PARALLEL_MIN = 16384  # points below which one thread is faster than several


# ---------------------------------------------------------------------------
# Validation helpers: a ValueError names the parameter, the value and the range.


def _rgba(name: str, value, allow_per_point: bool = False) -> np.ndarray:
    """An RGBA colour as float64 (4,), or (N, 4) when per-point values are allowed.

    RGB inputs get alpha 1. Colours are not clamped (GL does not clamp them on input).
    """
    a = np.array(value, dtype=np.float64)
    if a.ndim == 0 or a.shape[-1] not in (3, 4) or a.ndim > (2 if allow_per_point else 1):
        shape = "(3,), (4,)" + (", (N, 3) or (N, 4)" if allow_per_point else "")
        raise ValueError(f"{name} must be an RGB or RGBA colour of shape {shape}; got {value!r}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite; got {value!r}")
    if a.shape[-1] == 3:
        a = np.concatenate([a, np.ones(a.shape[:-1] + (1,))], axis=-1)
    a.setflags(write=False)
    return a


def _vec(name: str, value, n: int) -> np.ndarray:
    a = np.array(value, dtype=np.float64)
    if a.shape != (n,):
        raise ValueError(f"{name} must have {n} components; got {value!r}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite; got {value!r}")
    a.setflags(write=False)
    return a


def _in_range(name: str, value, lo: float, hi: float) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number in [{lo:g}, {hi:g}]; got {value!r}") from None
    if not (lo <= v <= hi):
        raise ValueError(f"{name} must be in [{lo:g}, {hi:g}]; got {value!r}")
    return v


def _unit(v: np.ndarray) -> np.ndarray:
    """Normalize along the last axis; zero vectors stay zero (never NaN)."""
    n = np.sqrt(np.sum(v * v, axis=-1, keepdims=True))
    return v / np.maximum(n, _EPS)




# ---------------------------------------------------------------------------
# Lights, materials, light model (GL 2.1 Table 2.10 / glLight, glMaterial, glLightModel).


@dataclass(frozen=True)
class Light:
    """One light source, in eye coordinates (as GL stores it after glLight).

    ``position`` is homogeneous: w = 0 is a directional light shining *from*
    ``position.xyz`` (toward the origin); w ≠ 0 is a point light at xyz / w.
    A spot cone (``spot_cutoff`` ≠ 180) applies to either. The defaults are
    those of GL_LIGHT0; :meth:`gl_default` gives GL's defaults for light i.
    """

    ambient: Sequence[float] = (0.0, 0.0, 0.0, 1.0)
    diffuse: Sequence[float] = (1.0, 1.0, 1.0, 1.0)
    specular: Sequence[float] = (1.0, 1.0, 1.0, 1.0)
    position: Sequence[float] = (0.0, 0.0, 1.0, 0.0)
    spot_direction: Sequence[float] = (0.0, 0.0, -1.0)
    spot_exponent: float = 0.0
    spot_cutoff: float = 180.0
    constant_attenuation: float = 1.0
    linear_attenuation: float = 0.0
    quadratic_attenuation: float = 0.0
    # Derived once here, never per point (GL 2.1 §2.14.1: ŝ is normalized).
    spot_axis: np.ndarray = field(init=False, repr=False, compare=False)
    cos_cutoff: float = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        set_(self, "ambient", _rgba("ambient", self.ambient))
        set_(self, "diffuse", _rgba("diffuse", self.diffuse))
        set_(self, "specular", _rgba("specular", self.specular))
        set_(self, "position", _vec("position", self.position, 4))
        set_(self, "spot_direction", _vec("spot_direction", self.spot_direction, 3))
        set_(self, "spot_exponent",
             _in_range("spot_exponent", self.spot_exponent, 0.0, MAX_SPOT_EXPONENT))
        cutoff = float(self.spot_cutoff) if np.isscalar(self.spot_cutoff) else math.nan
        if not (0.0 <= cutoff <= 90.0 or cutoff == 180.0):
            raise ValueError(f"spot_cutoff must be in [0, 90] or exactly 180; got {self.spot_cutoff!r}")
        set_(self, "spot_cutoff", cutoff)
        for name in ("constant_attenuation", "linear_attenuation", "quadratic_attenuation"):
            set_(self, name, _in_range(name, getattr(self, name), 0.0, math.inf))
        if self.position[3] != 0.0 and (
            self.constant_attenuation == 0.0
            and self.linear_attenuation == 0.0
            and self.quadratic_attenuation == 0.0
        ):
            raise ValueError(
                "attenuation factors (constant, linear, quadratic) must not all be 0 "
                "for a positional light; got (0, 0, 0)"
            )
        set_(self, "spot_axis", _unit(self.spot_direction))
        set_(self, "cos_cutoff", math.cos(math.radians(cutoff)) if cutoff != 180.0 else -1.0)

    # -- constructors named after the lecture's three light types ---------------

    @classmethod
    def gl_default(cls, i: int) -> Light:
        """GL's initial state of GL_LIGHTi: white diffuse/specular for light 0 only."""
        if not 0 <= i < 8:
            raise ValueError(f"light index must be in [0, 7]; got {i!r}")
        if i == 0:
            return cls()
        black = (0.0, 0.0, 0.0, 1.0)
        return cls(diffuse=black, specular=black)

    @classmethod
    def directional(cls, toward: Sequence[float], color=(1.0, 1.0, 1.0), **kw) -> Light:
        """A light at infinity in the direction ``toward`` (from the scene to the light)."""
        t = _vec("toward", toward, 3)
        if not np.any(t):
            raise ValueError("toward must be a non-zero direction; got (0, 0, 0)")
        kw.setdefault("diffuse", color)
        kw.setdefault("specular", color)
        return cls(position=(*t, 0.0), **kw)

    @classmethod
    def point(cls, position: Sequence[float], color=(1.0, 1.0, 1.0),
              attenuation: Sequence[float] = (1.0, 0.0, 0.0), **kw) -> Light:
        """A point light at ``position`` with attenuation 1/(k0 + k1·d + k2·d²)."""
        p = _vec("position", position, 3)
        k = _vec("attenuation", attenuation, 3)
        kw.setdefault("diffuse", color)
        kw.setdefault("specular", color)
        return cls(position=(*p, 1.0), constant_attenuation=k[0], linear_attenuation=k[1],
                   quadratic_attenuation=k[2], **kw)

    @classmethod
    def spot(cls, position: Sequence[float], direction: Sequence[float], cutoff: float = 30.0,
             exponent: float = 0.0, color=(1.0, 1.0, 1.0),
             attenuation: Sequence[float] = (1.0, 0.0, 0.0), **kw) -> Light:
        """A spot light at ``position`` aimed along ``direction`` with a cone of ``cutoff`` degrees."""
        return cls.point(position, color, attenuation, spot_direction=direction,
                         spot_cutoff=cutoff, spot_exponent=exponent, **kw)

    @property
    def is_directional(self) -> bool:
        return bool(self.position[3] == 0.0)

    def transformed(self, modelview: np.ndarray, stored: type = np.float64) -> Light:
        """This light with position and spot direction taken to eye space by ``modelview``.

        As glLight does (GL 2.1 §2.14.1): the position by the full 4×4 matrix,
        the spot direction by its upper 3×3 (not the inverse-transpose), products in
        double; ``stored=np.float32`` rounds the two to float32 as GL stores them
        (phong.gl's glLightfv computes and stores them so).
        """
        m = np.asarray(modelview, dtype=np.float64)
        if m.shape != (4, 4):
            raise ValueError(f"modelview must be a 4×4 matrix; got shape {m.shape}")
        if stored not in (np.float32, np.float64):
            raise ValueError(f"stored must be numpy.float32 or numpy.float64; got {stored!r}")
        import dataclasses

        return dataclasses.replace(
            self,
            position=(m @ self.position).astype(stored).astype(np.float64),
            spot_direction=(m[:3, :3] @ self.spot_direction).astype(stored).astype(np.float64),
        )


@dataclass(frozen=True)
class Material:
    """Surface reflectances k_a, k_d, k_s, emission e_m and shininess m (glMaterial).

    Each colour may be one RGBA (4,) or per point (N, 4) — the GL layer uses the
    latter for glColorMaterial and glMaterial between glBegin and glEnd;
    ``shininess`` likewise a scalar or (N,).
    """

    ambient: Sequence[float] = (0.2, 0.2, 0.2, 1.0)
    diffuse: Sequence[float] = (0.8, 0.8, 0.8, 1.0)
    specular: Sequence[float] = (0.0, 0.0, 0.0, 1.0)
    emission: Sequence[float] = (0.0, 0.0, 0.0, 1.0)
    shininess: float = 0.0

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        for name in ("ambient", "diffuse", "specular", "emission"):
            set_(self, name, _rgba(name, getattr(self, name), allow_per_point=True))
        s = np.array(self.shininess, dtype=np.float64)
        if s.ndim > 1 or not np.all(np.isfinite(s)) or np.any((s < 0) | (s > MAX_SHININESS)):
            raise ValueError(f"shininess must be in [0, {MAX_SHININESS:g}]; got {self.shininess!r}")
        s.setflags(write=False)
        set_(self, "shininess", float(s) if s.ndim == 0 else s)

    @classmethod
    def plastic(cls, color: Sequence[float], shininess: float = 32.0,
                specular: Sequence[float] = (0.5, 0.5, 0.5, 1.0), ambient: float = 0.2) -> Material:
        """A coloured material with a white highlight: k_d = colour, k_a = ambient·colour."""
        c = _rgba("color", color)
        return cls(ambient=(*(ambient * c[:3]), c[3]), diffuse=c, specular=specular,
                   shininess=shininess)


SpecularModel = Literal["blinn", "phong"]


@dataclass(frozen=True)
class LightModel:
    """glLightModel state, plus the choice of specular model (Blinn as GL, or textbook Phong).

    ``separate_specular`` is GL_SEPARATE_SPECULAR_COLOR: the specular sum is
    returned apart (secondary colour) and added after interpolation.
    """

    ambient: Sequence[float] = (0.2, 0.2, 0.2, 1.0)
    local_viewer: bool = False
    two_side: bool = False
    separate_specular: bool = False
    specular_model: SpecularModel = "blinn"

    def __post_init__(self) -> None:
        object.__setattr__(self, "ambient", _rgba("ambient", self.ambient))
        if self.specular_model not in ("blinn", "phong"):
            raise ValueError(
                f"specular_model must be 'blinn' or 'phong'; got {self.specular_model!r}"
            )


# ---------------------------------------------------------------------------
# The terms. Each is one small scalar function, compiled by Numba and called
# per point by the kernels below: the only place each term's math is written.
# The array functions further down (sample_light, half_vector, reflect, shade)
# loop over points with these same functions.


@helper
def attenuation(d: float, k0: float, k1: float, k2: float) -> float:
    """att = 1 / (k0 + k1·d + k2·d²) (GL 2.1 §2.14.1)."""
    return like(d, 1.0) / (k0 + k1 * d + k2 * d * d)


@helper
def power_k(x: float, k: int) -> float:
    """x^k for integral 0 <= k <= 255 by repeated squaring, the bits of k from low to high
    in a fixed chain (no loop, so that a loop over points around it vectorises).

    Subnormal numbers cost a microcode assist of ~100 cycles at every use, and in float32
    x^128 is subnormal for any x below 0.5: so the chain runs in float64 whatever x's
    type, a square that no higher bit of k needs squares 1, not x, and a result below the
    smallest normal number of x's type is 0 (x^32 < 2^-126 when x < 0.065)."""
    x0 = x
    x = np.float64(x)
    one = 1.0
    r = x if k & 1 else one
    x = x if k >= 2 else one
    x *= x
    r = r * x if k & 2 else r
    x = x if k >= 4 else one
    x *= x
    r = r * x if k & 4 else r
    x = x if k >= 8 else one
    x *= x
    r = r * x if k & 8 else r
    x = x if k >= 16 else one
    x *= x
    r = r * x if k & 16 else r
    x = x if k >= 32 else one
    x *= x
    r = r * x if k & 32 else r
    x = x if k >= 64 else one
    x *= x
    r = r * x if k & 64 else r
    x = x if k >= 128 else one
    x *= x
    r = r * x if k & 128 else r
    return like(x0, r) if r >= tiny(x0) else like(x0, 0.0)


@helper
def power(x: float, m: float) -> float:
    """x^m for x ≥ 0 with 0^0 = 1; integral m (the usual shininess) by repeated squaring.
    As power_k, a result below the smallest normal number of x's type is 0."""
    k = np.int64(m)
    if k != m:
        p = x**m
        return like(x, 0.0) if p < tiny(x) else p  # a NaN exponent gives NaN, as in GL
    return power_k(x, k)


@helper
def _divide3(x: float, y: float, z: float, r: float):
    """(x, y, z) / r for its length r; a zero (or unrepresentable) vector stays zero, never NaN."""
    zero = like(r, 0.0)
    if not (r > zero and r < like(r, math.inf)):
        return zero, zero, zero
    return x / r, y / r, z / r


@helper
def _normalize3(x: float, y: float, z: float):
    return _divide3(x, y, z, math.sqrt(x * x + y * y + z * z))


# The light table: one row per light, what a Light derives once (_light_row), in the
# spec's names: P_pli (homogeneous), a_cli, d_cli, s_cli, the unit spot axis ŝ_dli, s_rli,
# cos(c_rli), cone (1 unless c_rli = 180), k = (k_0i, k_1i, k_2i); VP_pli: P_pli / w for a
# positional light, or the unit direction toward a directional one; has_att: 1 when the
# attenuation is not identically 1 (positional and k ≠ (1, 0, 0)).
LIGHT = Layout("light table", P_pli=4, a_cli=4, d_cli=4, s_cli=4, s_dli=3, s_rli=1,
               cos_c_rli=1, cone=1, k=3, VP_pli=3, has_att=1)
_POS, _AMB, _DIF, _SPE = LIGHT.P_pli, LIGHT.a_cli, LIGHT.d_cli, LIGHT.s_cli
_AXIS, _EXP, _COS, _CONE, _K = LIGHT.s_dli, LIGHT.s_rli, LIGHT.cos_c_rli, LIGHT.cone, LIGHT.k
_VP, _ATT = LIGHT.VP_pli, LIGHT.has_att
_LIGHT_COLS = LIGHT.size
# The material table: a_cm, d_cm, s_cm, e_cm (RGBA each), shininess s_rm.
MATERIAL = Layout("material table", a_cm=4, d_cm=4, s_cm=4, e_cm=4, s_rm=1)
_KA, _KD, _KS, _KE, _M = MATERIAL.a_cm, MATERIAL.d_cm, MATERIAL.s_cm, MATERIAL.e_cm, MATERIAL.s_rm
_MAT_COLS = MATERIAL.size

# The lighting kernels work on batches of points ("lanes", one a point) so that LLVM
# evaluates the equation for several points per SIMD instruction, the lights in the
# outer loop. A batch lives in one flat buffer of rows of LANE_MAX lanes (row r, lane u
# at [r * LANE_MAX + u]): one array with rows a constant distance apart is what lets
# LLVM prove that the loops' loads and stores never overlap (rows of separate or 2-D
# arrays would need run-time overlap checks, too many of them, and stay scalar). Rows,
# each with one meaning:
#   inputs: V (the point, P, 3 rows) and n (3 rows, already −n where a back face is lit
#     two-sided); mat (the point's material, the material table's columns);
#   sums (the output): the unclamped RGB sums of ambient (incl. a_cm*a_cs), diffuse and
#     specular, then e_cm and d_cm's alpha;
#   per light (scratch): VP_e, VP_pli, att·spot, n·VP_pli, n ⊙ ĥ_i (or R ⊙ VP_e), the
#     specular factor att·spot·f_i·(n ⊙ ĥ_i)^s_rm, ||VP_pli||, att_i, spot_i.
# 136 lanes: four 32-pixel tile rows and a run's overrun, what the Phong image kernel lights
# in one call (resolve.image.lit_tiles); 27 KB of float32 rows, within a core's L1 cache
LANE_MAX = 136
ROWS = Layout("lane rows", P=3, n=3, mat=MATERIAL.size,
              amb=3, dif=3, spe=3, emi=3, alpha=1,
              VP_e=3, VP_pli=3, scale=1, n_dot_VP=1, n_dot_h=1, d=1, att=1, spot=1, spec=1)
_P, _N, _MAT = ROWS.P, ROWS.n, ROWS.mat
_A_AMB, _A_DIF, _A_SPE, _A_EMI, _A_ALPHA = ROWS.amb, ROWS.dif, ROWS.spe, ROWS.emi, ROWS.alpha
_T_V, _T_L, _T_SCALE, _T_NL = ROWS.VP_e, ROWS.VP_pli, ROWS.scale, ROWS.n_dot_VP
_T_NH, _T_SPEC = ROWS.n_dot_h, ROWS.spec
_T_D, _T_ATT, _T_SPOT = ROWS.d, ROWS.att, ROWS.spot
_LANE_ROWS = ROWS.size


@njit(cache=True, inline="always")
def lane_buffer(lights):
    """An empty batch buffer (see above), in the precision of the light table ``lights``."""
    return empty(_LANE_ROWS * LANE_MAX, lights.dtype)


@intrinsic
def at(typingctx, r, u):
    """Index of row r, lane u in a batch buffer: r·LANE_MAX + u, unsigned (no wraparound
    test). An intrinsic, not a jitted helper: a helper compiled again for every literal
    row number (19 times), this emits the two instructions."""
    sig = types.uint64(types.uint64, types.uint64)

    def codegen(context, builder, signature, args):
        row, lane = args
        return builder.add(builder.mul(row, ir.Constant(row.type, LANE_MAX)), lane)

    return sig, codegen


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def light_lanes(B, K, lights, j):
    """L (unit, toward the light), d, att, spot and att·spot of light j at the K points of
    batch B, into its tmp rows (GL 2.1 §2.14.1)."""
    _point_rows(B, K, lights, j)
    _cone_rows(B, K, lights, j)


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _point_rows(B, K, lights, j):
    """light_lanes without a spot cone: L, d, att, spot = 1 and att into the scale row."""
    K = np.uint64(K)
    # directional: L (the unit direction _VP) is the same at every point, d = ∞, att = 1;
    # positional: L = (P_pli − P) / d. One loop for both (a select), not two: less to compile
    directional = lights[j, _POS + 3] == 0.0
    vx, vy, vz = lights[j, _VP], lights[j, _VP + 1], lights[j, _VP + 2]
    k0, k1, k2 = lights[j, _K], lights[j, _K + 1], lights[j, _K + 2]
    has_att = lights[j, _ATT] != 0.0
    zero, one, inf = like(B, 0.0), like(B, 1.0), like(B, math.inf)
    for u in range(K):  # reference: VP_pli, ||VP_pli|| (d) and att_i
        qx, qy, qz = vx - B[at(_P, u)], vy - B[at(_P + 1, u)], vz - B[at(_P + 2, u)]
        dq = math.sqrt(qx * qx + qy * qy + qz * qz)
        ok = (dq > zero) & (dq < inf)  # as _divide3: a zero vector stays zero
        Lx = vx if directional else (qx / dq if ok else zero)
        Ly = vy if directional else (qy / dq if ok else zero)
        Lz = vz if directional else (qz / dq if ok else zero)
        d = inf if directional else dq
        att = attenuation(d, k0, k1, k2) if has_att else one
        B[at(_T_L, u)], B[at(_T_L + 1, u)], B[at(_T_L + 2, u)] = Lx, Ly, Lz
        B[at(_T_D, u)], B[at(_T_ATT, u)], B[at(_T_SPOT, u)] = d, att, 1.0
        B[at(_T_SCALE, u)] = att  # × spot, below, for a cone


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _cone_rows(B, K, lights, j):
    """light_lanes' spot cone (after _point_rows): nothing for a light without one."""
    if lights[j, _CONE] == 0.0:
        return
    K = np.uint64(K)
    ax, ay, az = lights[j, _AXIS], lights[j, _AXIS + 1], lights[j, _AXIS + 2]
    cos_cutoff, exponent = lights[j, _COS], lights[j, _EXP]
    # spot_i = (P_pliV ⊙ ŝ_dli)^s_rli inside the cone (P_pliV · ŝ_dli ≥ cos c_rli), else 0;
    # the exponent is the light's, so the choice of power is too
    k = np.int64(exponent)
    if k == exponent:  # power_k, which vectorises
        _spot_rows(B, K, ax, ay, az, cos_cutoff, power_k, k)
    else:  # libm's pow, point by point
        _spot_rows(B, K, ax, ay, az, cos_cutoff, power, exponent)


@njit(cache=True, inline="always")
def _spot_rows(B, K, ax, ay, az, cos_cutoff, pw, exponent):
    """reference: spot_i, and att_i·spot_i into the scale row, with x^s_rli as pw computes it."""
    zero = like(B, 0.0)
    for u in range(K):
        c = -(B[at(_T_L, u)] * ax + B[at(_T_L + 1, u)] * ay + B[at(_T_L + 2, u)] * az)
        spot = zero if c < cos_cutoff else pw(smax(c, zero), exponent)
        B[at(_T_SPOT, u)] = spot
        B[at(_T_SCALE, u)] = B[at(_T_ATT, u)] * spot


@njit(cache=True, inline="always")
def _power_int(x, m):
    """x^m for an integral m held as a float (power_k)."""
    return power_k(x, np.int64(m))


_FLT_MAX = float(np.finfo(np.float32).max)


@njit(cache=True, inline="always")
def _specular_rows(B, K, pw):
    """reference: att_i·spot_i·f_i·(n ⊙ ĥ_i)^s_rm into the spec row (f_i: no highlight on
    faces turned from the light; 0^0 = 1), with x^s_rm as pw computes it."""
    zero, inf, f32_max = like(B, 0.0), like(B, math.inf), like(B, _FLT_MAX)
    for u in range(K):
        s = B[at(_T_SCALE, u)]
        p = pw(B[at(_T_NH, u)], B[at(_MAT + _M, u)])
        p = inf if p > f32_max else p   # GL-SEMANTICS §10: the power overflows as in float32
        f = s * p                        # ... and 0 · inf is NaN outside a spot cone
        B[at(_T_SPEC, u)] = f if B[at(_T_NL, u)] > zero else zero


@kernel(cache=True, nogil=True, error_model="numpy", no_cfunc_wrapper=True)
def shade_lanes(B, K, lights, a_s, flags, general):
    """GL 2.1 §2.14.1 at the K points of batch B (P, n, material rows; see above): the
    unclamped sums into its acc rows. Every kernel that lights anything (per vertex, per
    triangle, per pixel) calls this.

    lights: the (L, _LIGHT_COLS) table; a_s: the global ambient; flags: model_flags'
    (flags[0], local viewer: V = −P/|P|, else (0, 0, 1); flags[3], Blinn: n ⊙ H, else
    textbook Phong's R ⊙ V), or None for GL's default light model (:func:`model`: the
    specialization without the local viewer and R ⊙ V). general: None when no light has
    a spot cone and every shininess is integral (:func:`plain`), which Numba's branch
    pruning turns into a specialization without cones and libm's pow (a common first
    image compiles less: PERFORMANCE.md, cold7); else True.
    """
    K = np.uint64(K)
    zero, inf = like(B, 0.0), like(B, math.inf)
    blinn = flags is None or flags[3]
    if flags is not None and flags[0]:  # reference: VP_e = unit(−V), or (0, 0, 1)
        for u in range(K):
            B[at(_T_V, u)], B[at(_T_V + 1, u)], B[at(_T_V + 2, u)] = _normalize3(
                -B[at(_P, u)], -B[at(_P + 1, u)], -B[at(_P + 2, u)])
    else:  # infinite viewer
        for u in range(K):
            B[at(_T_V, u)], B[at(_T_V + 1, u)], B[at(_T_V + 2, u)] = 0.0, 0.0, 1.0
    # e_m, a_m * a_s, d_m's alpha; then the sums over lights
    a_s_r, a_s_g, a_s_b = a_s[0], a_s[1], a_s[2]
    integral = True  # every m integral: x^m by power_k, which vectorises
    for u in range(K):  # reference: e_cm, a_cm * a_cs, alpha = d_cm's
        B[at(_A_AMB, u)] = B[at(_MAT + _KA, u)] * a_s_r
        B[at(_A_AMB + 1, u)] = B[at(_MAT + _KA + 1, u)] * a_s_g
        B[at(_A_AMB + 2, u)] = B[at(_MAT + _KA + 2, u)] * a_s_b
        for c in range(_A_DIF, _A_EMI):
            B[at(c, u)] = 0.0
        for c in range(3):
            B[at(_A_EMI + c, u)] = B[at(_MAT + _KE + c, u)]
        B[at(_A_ALPHA, u)] = B[at(_MAT + _KD + 3, u)]
        if general is not None:
            m = B[at(_MAT + _M, u)]
            integral &= m == np.float64(np.int64(m))
    for j in range(lights.shape[0]):
        _point_rows(B, K, lights, j)
        if general is not None:
            _cone_rows(B, K, lights, j)
        for u in range(K):  # reference: n · VP_pli and n ⊙ ĥ_i (h_i = VP_pli + VP_e), or R ⊙ VP_e
            nx, ny, nz = B[at(_N, u)], B[at(_N + 1, u)], B[at(_N + 2, u)]
            Lx, Ly, Lz = B[at(_T_L, u)], B[at(_T_L + 1, u)], B[at(_T_L + 2, u)]
            Vx, Vy, Vz = B[at(_T_V, u)], B[at(_T_V + 1, u)], B[at(_T_V + 2, u)]
            n_dot_L = nx * Lx + ny * Ly + nz * Lz
            # Blinn: n ⊙ H with H = (L + V) / |L + V|, one division, not three
            Hx, Hy, Hz = Lx + Vx, Ly + Vy, Lz + Vz
            h = math.sqrt(Hx * Hx + Hy * Hy + Hz * Hz)
            n_dot_H = smax(nx * Hx + ny * Hy + nz * Hz, zero)
            blinn_s = n_dot_H / h if (h > zero) & (h < inf) else zero
            B[at(_T_NL, u)] = n_dot_L
            if flags is None:  # (Blinn)
                B[at(_T_NH, u)] = blinn_s
            else:  # textbook Phong: R ⊙ V with R = 2(n·L)n − L
                Rx, Ry, Rz = _specular_vector(Lx, Ly, Lz, nx, ny, nz, Vx, Vy, Vz, False)
                phong_s = smax(Rx * Vx + Ry * Vy + Rz * Vz, zero)
                B[at(_T_NH, u)] = blinn_s if blinn else phong_s
        if general is None:  # integral (plain)
            _specular_rows(B, K, _power_int)
        elif integral:  # power_k, which vectorises
            _specular_rows(B, K, _power_int)
        else:
            _specular_rows(B, K, power)
        Ar, Ag, Ab = lights[j, _AMB], lights[j, _AMB + 1], lights[j, _AMB + 2]
        Dr, Dg, Db = lights[j, _DIF], lights[j, _DIF + 1], lights[j, _DIF + 2]
        Sr, Sg, Sb = lights[j, _SPE], lights[j, _SPE + 1], lights[j, _SPE + 2]
        # reference: the sums += att_i spot_i [a_cm*a_cli + (n ⊙ VP_pli) d_cm*d_cli]
        # + (the spec row) s_cm*s_cli
        for u in range(K):
            scale = B[at(_T_SCALE, u)]
            lambert = scale * smax(B[at(_T_NL, u)], zero)
            f = B[at(_T_SPEC, u)]
            B[at(_A_AMB, u)] += scale * B[at(_MAT + _KA, u)] * Ar
            B[at(_A_AMB + 1, u)] += scale * B[at(_MAT + _KA + 1, u)] * Ag
            B[at(_A_AMB + 2, u)] += scale * B[at(_MAT + _KA + 2, u)] * Ab
            B[at(_A_DIF, u)] += lambert * B[at(_MAT + _KD, u)] * Dr
            B[at(_A_DIF + 1, u)] += lambert * B[at(_MAT + _KD + 1, u)] * Dg
            B[at(_A_DIF + 2, u)] += lambert * B[at(_MAT + _KD + 2, u)] * Db
            B[at(_A_SPE, u)] += f * B[at(_MAT + _KS, u)] * Sr
            B[at(_A_SPE + 1, u)] += f * B[at(_MAT + _KS + 1, u)] * Sg
            B[at(_A_SPE + 2, u)] += f * B[at(_MAT + _KS + 2, u)] * Sb


def _shade_lanes_example():
    """shade_lanes' arguments as lit_tiles calls it: float32 tables, a uint64 batch size."""
    table = warmup.empty(0, _LIGHT_COLS, dtype=PIXEL_PRECISION)
    return (np.empty(_LANE_ROWS * LANE_MAX, table.dtype), np.uint64(0), table,
            warmup.empty(4, dtype=PIXEL_PRECISION), warmup.lighting_flags(),
            warmup.lighting_general())


def plain(lights, *materials):
    """shade_lanes' general argument for a light table and material tables (rows of
    _MAT_COLS, or one row): None when no light has a spot cone and every shininess is
    integral (the plain specialization gives the same bits there), else True."""
    if np.any(np.asarray(lights)[:, _CONE] != 0.0):
        return True
    for m in materials:
        s = np.asarray(m, dtype=np.float64)[..., _M]
        if not np.all(s == np.trunc(s)):
            return True
    return None


warmup.example(shade_lanes, _shade_lanes_example)


@helper
def _specular_vector(Lx, Ly, Lz, nx, ny, nz, Vx, Vy, Vz, blinn: bool):
    """H = normalize(L + V) (Blinn), or R = 2(n·L)n − L (textbook Phong)."""
    if blinn:
        return _normalize3(Lx + Vx, Ly + Vy, Lz + Vz)
    k = like(nx, 2.0) * (nx * Lx + ny * Ly + nz * Lz)
    return k * nx - Lx, k * ny - Ly, k * nz - Lz


@njit(cache=True, inline="always")
def orient_lanes(B, u, back, front_mat, back_mat, row):
    """Lane u's material: row ``row`` of the back table and −n where back is true (GL 2.1
    §2.14.1, two-sided lighting), else of the front table. Tables, not row views: a view
    per point would cost Numba reference-count updates."""
    if back:
        for c in range(_N, _N + 3):
            B[at(c, u)] = -B[at(c, u)]
    for c in range(_MAT_COLS):
        B[at(_MAT + c, u)] = back_mat[row, c] if back else front_mat[row, c]


@helper
def color_channel(a, d, s, e, separate):
    """One channel's (colour, primary, secondary): GL clamps the sum once, at the end;
    with GL_SEPARATE_SPECULAR_COLOR primary and secondary are clamped apart, then summed."""
    if separate:
        p = clamp01(e + a + d)
        q = clamp01(s)
        return smin(p + q, like(p, 1.0)), p, q
    t = clamp01(e + a + d + s)
    return t, t, like(t, 0.0)


@kernel(cache=True, nogil=True, error_model="numpy", no_cfunc_wrapper=True)
def _shade_kernel(P, n, lights, front, back, mat_stride, back_facing, a_s, flags, general, out,
                  start, stop):
    """shade_lanes at points start..stop-1, LANE_MAX at a time. out: (7, N, 4) color, primary,
    secondary, ambient, diffuse, specular, emission — or (3, N, 4) without the terms.
    flags: local_viewer, two_side, separate, blinn, or None for GL's default light model
    (see model: that specialization has no code for the others); general: shade_lanes'
    (see plain)."""
    two_side = flags is not None and flags[1]
    separate = flags is not None and flags[2]
    terms = out.shape[0] == 7
    B = lane_buffer(lights)
    for i0 in range(start, stop, LANE_MAX):
        K = smin(LANE_MAX, stop - i0)
        for u in range(K):
            i = i0 + u
            B[at(_P, u)], B[at(_P + 1, u)], B[at(_P + 2, u)] = P[i, 0], P[i, 1], P[i, 2]
            B[at(_N, u)], B[at(_N + 1, u)], B[at(_N + 2, u)] = n[i, 0], n[i, 1], n[i, 2]
            # per-point materials: row i; uniform: row 0
            if flags is None:  # one-sided: orient_lanes' front row, written out
                for c in range(_MAT_COLS):
                    B[at(_MAT + c, u)] = front[i * mat_stride, c]
            else:
                orient_lanes(B, u, two_side and back_facing[i], front, back, i * mat_stride)
        shade_lanes(B, np.uint64(K), lights, a_s, flags, general)
        for u in range(K):
            i = i0 + u
            for c in range(3):
                a, d, s = B[at(_A_AMB + c, u)], B[at(_A_DIF + c, u)], B[at(_A_SPE + c, u)]
                e = B[at(_A_EMI + c, u)]
                if terms:
                    out[3, i, c], out[4, i, c], out[5, i, c], out[6, i, c] = a, d, s, e
                if flags is None:  # one colour: color_channel's sum, clamped once
                    t = clamp01(e + a + d + s)
                    out[0, i, c] = out[1, i, c] = t
                    out[2, i, c] = 0.0
                else:
                    out[0, i, c], out[1, i, c], out[2, i, c] = color_channel(a, d, s, e, separate)
            alpha = B[at(_A_ALPHA, u)]
            if terms:
                for k in range(3, 7):
                    out[k, i, 3] = alpha
            out[0, i, 3] = out[1, i, 3] = clamp01(alpha)
            out[2, i, 3] = 0.0


warmup.example(_shade_kernel, lambda: (
    warmup.empty(0, 3), warmup.empty(0, 3), warmup.empty(0, _LIGHT_COLS),
    warmup.empty(1, _MAT_COLS), warmup.empty(1, _MAT_COLS), np.int64(0),
    warmup.empty(0, dtype=np.bool_), warmup.empty(4), warmup.lighting_flags(),
    warmup.lighting_general(),
    warmup.empty(3, 0, 4, dtype=np.float32, readonly=False), 0, 0))


@njit(cache=True)
def _sample_kernel(lights, P, out):
    B = lane_buffer(lights)
    for i0 in range(0, P.shape[0], LANE_MAX):
        K = smin(LANE_MAX, P.shape[0] - i0)
        for u in range(K):
            for c in range(3):
                B[at(_P + c, u)] = P[i0 + u, c]
        light_lanes(B, np.uint64(K), lights, 0)
        for u in range(K):
            for c in range(3):
                out[i0 + u, c] = B[at(_T_L + c, u)]
            out[i0 + u, 3], out[i0 + u, 4] = B[at(_T_D, u)], B[at(_T_ATT, u)]
            out[i0 + u, 5] = B[at(_T_SPOT, u)]


@njit(cache=True)
def _specular_vector_kernel(L, n, V, blinn, out):
    for i in range(L.shape[0]):
        Sx, Sy, Sz = _specular_vector(L[i, 0], L[i, 1], L[i, 2], n[i, 0], n[i, 1], n[i, 2],
                                      V[i, 0], V[i, 1], V[i, 2], blinn)
        out[i, 0], out[i, 1], out[i, 2] = Sx, Sy, Sz


def _light_row(light: Light) -> np.ndarray:
    """The light's row of light_table (read-only), built once per Light: a Light is frozen,
    its arrays read-only, so the row is kept beside its fields."""
    row = light.__dict__.get("_row")
    if row is None:
        row = _build_light_row(light)
        row.setflags(write=False)
        light.__dict__["_row"] = row  # (not a field: equality and repr ignore it)
    return row


def _build_light_row(light: Light) -> np.ndarray:
    row = np.empty(_LIGHT_COLS)
    row[_POS:_POS + 4] = light.position
    row[_AMB:_AMB + 4] = light.ambient
    row[_DIF:_DIF + 4] = light.diffuse
    row[_SPE:_SPE + 4] = light.specular
    row[_AXIS:_AXIS + 3] = light.spot_axis
    row[_EXP] = light.spot_exponent
    row[_COS] = light.cos_cutoff
    row[_CONE] = 0.0 if light.spot_cutoff == 180.0 else 1.0
    k = (light.constant_attenuation, light.linear_attenuation, light.quadratic_attenuation)
    row[_K:_K + 3] = k
    x, y, z, w = (float(c) for c in light.position)
    if w == 0.0:  # as _normalize3 would compute it per point, to the last bit
        r = math.sqrt(x * x + y * y + z * z)
        row[_VP:_VP + 3] = (x / r, y / r, z / r) if 0.0 < r < math.inf else 0.0
    else:  # homogeneous position: (x, y, z, w) is the point (x, y, z) / w (measured, §3)
        row[_VP:_VP + 3] = (x / w, y / w, z / w)
    row[_ATT] = 0.0 if w == 0.0 or k == (1.0, 0.0, 0.0) else 1.0
    return row


def _material_table(mat: Material, n: int) -> np.ndarray:
    """(1, 17) for a uniform material, (N, 17) for per-point colours or shininess (the one
    :func:`per_point_material` built, as is)."""
    built = mat.__dict__.get("_table")
    if built is not None and built.shape[0] == n:
        return built
    uniform = mat.__dict__.get("_table1")  # a uniform material's (1, 17), built once
    if uniform is not None:
        return uniform
    cols = (mat.ambient, mat.diffuse, mat.specular, mat.emission)
    rows = max([np.ndim(c) == 2 and len(c) for c in cols] + [np.ndim(mat.shininess) == 1 and n])
    rows = n if rows else 1
    table = np.empty((rows, _MAT_COLS))
    for k, c in zip((_KA, _KD, _KS, _KE), cols, strict=True):
        c = np.asarray(c)
        if c.ndim == 2 and len(c) != n:
            raise ValueError(f"per-point material colours must have N = {n} rows; got {len(c)}")
        table[:, k:k + 4] = c
    table[:, _M] = mat.shininess
    if built is None and not any(np.ndim(c) == 2 for c in cols) and np.ndim(mat.shininess) == 0:
        # uniform (whatever n): kept read-only beside the frozen fields
        table.setflags(write=False)
        mat.__dict__["_table1"] = table
    return table


def per_point_material(runs: Sequence[Material], counts: Sequence[int]) -> Material:
    """The per-point Material of consecutive runs of points, run k lit with the uniform
    Material ``runs[k]`` at ``counts[k]`` points (a draw loop's batches, one glMaterial
    each): its (N, 17) table is the runs' rows repeated once, the values
    :func:`_material_table` builds from repeated fields; the fields are views of it. Built
    without Material's checks (the runs passed them, or were built unchecked on purpose)."""
    rows = np.empty((len(runs), _MAT_COLS))
    for k, f in zip((_KA, _KD, _KS, _KE), ("ambient", "diffuse", "specular", "emission"),
                    strict=True):
        rows[:, k:k + 4] = np.array([getattr(m, f) for m in runs], dtype=np.float64)
    rows[:, _M] = [m.shininess for m in runs]
    table = np.repeat(rows, np.asarray(counts, np.int64), axis=0)
    table.setflags(write=False)
    mat = object.__new__(Material)
    for k, f in zip((_KA, _KD, _KS, _KE), ("ambient", "diffuse", "specular", "emission"),
                    strict=True):
        object.__setattr__(mat, f, table[:, k:k + 4])
    object.__setattr__(mat, "shininess", table[:, _M])
    object.__setattr__(mat, "_table", table)
    return mat


@dataclass(frozen=True)
class LightSample:
    """What one light delivers at N points: unit L (N, 3), distance, attenuation, spot factor."""

    L: np.ndarray
    distance: np.ndarray
    attenuation: np.ndarray
    spot: np.ndarray


def _points(P) -> np.ndarray:
    return np.ascontiguousarray(P, dtype=np.float64)


def sample_light(light: Light, P: np.ndarray) -> LightSample:
    """L, d, att and spot of ``light`` at eye-space points P (N, 3), as shade() computes them."""
    P = _points(P)
    out = np.empty((P.shape[0], 6), dtype=P.dtype)
    _sample_kernel(ro(_light_row(light)[None]), ro(P), out)
    return LightSample(L=out[:, :3], distance=out[:, 3], attenuation=out[:, 4], spot=out[:, 5])


def half_vector(L: np.ndarray, V: np.ndarray) -> np.ndarray:
    """H = normalize(L + V) (Blinn) for L (N, 3) and V (N, 3) or (3,)."""
    L = _points(L)
    V = np.ascontiguousarray(np.broadcast_to(V, L.shape), dtype=L.dtype)
    out = np.empty_like(L)
    _specular_vector_kernel(ro(L), ro(L), ro(V), True, out)
    return out


def reflect(L: np.ndarray, n: np.ndarray) -> np.ndarray:
    """R = 2(n·L)n − L, the mirror direction of L about n (textbook Phong). (N, 3)."""
    L = _points(L)
    n = np.ascontiguousarray(np.broadcast_to(n, L.shape), dtype=L.dtype)
    out = np.empty_like(L)
    _specular_vector_kernel(ro(L), ro(n), ro(n), False, out)
    return out


@dataclass(frozen=True)
class Shading:
    """The result of :func:`shade` for N points, all (N, 4).

    ``color`` is the clamped sum (GL's single colour, alpha = d_m alpha).
    ``primary`` / ``secondary`` are GL's two colours: with separate specular,
    the clamped non-specular sum and the clamped specular sum (``color`` is
    then their clamped sum); otherwise ``primary`` = ``color`` and
    ``secondary`` = 0. ``ambient`` (global + per-light), ``diffuse``,
    ``specular`` and ``emission`` are the unclamped terms, summed over lights,
    with alpha = d_m alpha (None when shade() was asked for no terms).
    """

    color: np.ndarray
    primary: np.ndarray
    secondary: np.ndarray
    ambient: np.ndarray | None = None
    diffuse: np.ndarray | None = None
    specular: np.ndarray | None = None
    emission: np.ndarray | None = None


_LAST_LIGHTS: list = [(), None]  # the last lights and their table


def light_table(lights: Sequence[Light]) -> np.ndarray:
    """(L, _LIGHT_COLS) float64, read-only: each light as the kernels read it (see
    _light_row); the last table is kept for the same Light objects (every shade() call of
    a frame, frame after frame of the same lights)."""
    lights = tuple(lights)
    last, table = _LAST_LIGHTS
    if len(last) == len(lights) and all(a is b for a, b in zip(last, lights, strict=True)) \
            and table is not None:
        return table
    table = np.stack([_light_row(lt) for lt in lights]) if lights else np.zeros((0, _LIGHT_COLS))
    table.setflags(write=False)
    _LAST_LIGHTS[:] = [lights, table]
    return table


def model_flags(model: LightModel) -> np.ndarray:
    """(4,) bool: local_viewer, two_side, separate specular, Blinn (else textbook Phong)."""
    return np.array([model.local_viewer, model.two_side, model.separate_specular,
                     model.specular_model == "blinn"], dtype=np.bool_)


_DEFAULT_FLAGS = (False, False, False, True)  # GL's initial light model, Blinn


def model(flags):
    """shade_lanes' and lit_tiles' flags argument for model_flags' ``flags``: None for
    GL's default light model (infinite viewer, one-sided, one colour, Blinn), whose
    specialization Numba's branch pruning compiles without the other models' code;
    else ``flags`` read-only (the same bits either way)."""
    if tuple(bool(f) for f in flags) == _DEFAULT_FLAGS:
        return None
    return ro(np.ascontiguousarray(flags, dtype=np.bool_))


_model = model  # (for shade(), whose ``model`` argument hides the function)


def uniform_tables(lights: Sequence[Light], material: Material, model: LightModel,
                   back_material: Material | None = None):
    """What shade_lanes takes for one material everywhere: (light table, front and back
    material rows (17,), a_s (4,), model flags), or None when a material varies per point."""
    mats = (material,) if back_material is None else (material, back_material)
    for m in mats:
        if any(np.ndim(c) == 2 for c in (m.ambient, m.diffuse, m.specular, m.emission)) or \
                np.ndim(m.shininess) != 0:
            return None
    back = back_material if back_material is not None else material
    return (light_table(lights), _material_table(material, 1)[0], _material_table(back, 1)[0],
            np.ascontiguousarray(model.ambient, dtype=np.float64), model_flags(model))


def shade(
    P: np.ndarray,
    n: np.ndarray,
    lights: Sequence[Light],
    material: Material = Material(),
    model: LightModel = LightModel(),
    *,
    back_material: Material | None = None,
    back_facing: np.ndarray | bool | None = None,
    terms: bool = True,
    out: np.ndarray | None = None,
    precision: type = np.float64,
) -> Shading:
    """Evaluate GL 2.1 §2.14.1 at eye-space points P (N, 3) with normals n (N, 3).

    Lights are in eye space. Normals are used as given (GL does not renormalize
    unless GL_NORMALIZE is on; callers normalize where they mean to). With
    ``model.two_side``, points where ``back_facing`` is true use
    ``back_material`` (default: ``material``) and −n (§2.14.1, two-sided
    lighting); without it they are lit like front faces. Arithmetic in ``precision``:
    float64, or float32 (:data:`PIXEL_PRECISION`, what Phong images are lit in); results
    stored as float32 (N, 4) arrays; ``terms=False`` skips the per-term ones.
    ``out``: an optional C-contiguous float32 (7, N, 4) buffer ((3, N, 4) without terms)
    the results are written to (the Shading's arrays are views of it).
    """
    P = _points(P)
    n = _points(n)
    if P.ndim != 2 or P.shape[1] != 3 or n.shape != P.shape:
        raise ValueError(f"P and n must both be (N, 3); got {P.shape} and {n.shape}")
    N = P.shape[0]
    if precision not in (np.float64, np.float32):
        raise ValueError(f"precision must be numpy.float64 or numpy.float32; got {precision!r}")
    # (float64 tables are used as built: no copy)
    table = light_table(lights).astype(precision, copy=False)
    front = _material_table(material, N).astype(precision, copy=False)
    back = front if back_material is None or back_material is material else \
        _material_table(back_material, N).astype(precision, copy=False)
    if front.shape[0] != back.shape[0]:
        rows = max(front.shape[0], back.shape[0])
        front = np.ascontiguousarray(np.broadcast_to(front, (rows, _MAT_COLS)))
        back = np.ascontiguousarray(np.broadcast_to(back, (rows, _MAT_COLS)))
    bf = np.zeros(N, dtype=np.bool_) if back_facing is None else np.ascontiguousarray(
        np.broadcast_to(np.asarray(back_facing, dtype=np.bool_), (N,)))
    flags = model_flags(model)
    shape = (7 if terms else 3, N, 4)
    if out is None:
        out = np.empty(shape, dtype=np.float32)
    elif (out.shape != shape or out.dtype != np.float32 or not out.flags.c_contiguous
          or not out.flags.writeable):
        raise ValueError(f"out must be a writeable C-contiguous float32 {shape} array")
    # inputs as read-only views: one compiled specialization of the kernel
    args = (ro(P), ro(n), ro(table), ro(front), ro(back), np.int64(front.shape[0] > 1), ro(bf),
            ro(np.ascontiguousarray(model.ambient, dtype=precision)), _model(flags),
            plain(table, front, back), out)
    # Points are independent: split them over threads (the kernel releases the GIL).
    parts = shares(N, _PARALLEL_MIN)
    run_parts(_shade_kernel, [args + r for r in parts])
    return Shading(*out)
