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
Gouraud and per-pixel Phong shading and the GL layer all call :func:`shade`.
Everything is vectorized over N points; lights, materials and the light model
are frozen dataclasses with GL's defaults (GL 2.1, Tables 2.10–2.11).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

__all__ = [
    "Light",
    "Material",
    "LightModel",
    "Shading",
    "LightSample",
    "shade",
    "sample_light",
    "attenuation",
    "spot_factor",
    "half_vector",
    "reflect",
    "MAX_SHININESS",
    "MAX_SPOT_EXPONENT",
]

MAX_SHININESS = 128.0
MAX_SPOT_EXPONENT = 128.0

_EPS = 1e-30  # guards 0/0 in normalisations; a zero vector stays zero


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


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.sum(a * b, axis=-1)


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

    def transformed(self, modelview: np.ndarray) -> Light:
        """This light with position and spot direction taken to eye space by ``modelview``.

        As glLight does (GL 2.1 §2.14.1): the position by the full 4×4 matrix,
        the spot direction by its upper 3×3 (not the inverse-transpose).
        """
        m = np.asarray(modelview, dtype=np.float64)
        if m.shape != (4, 4):
            raise ValueError(f"modelview must be a 4×4 matrix; got shape {m.shape}")
        import dataclasses

        return dataclasses.replace(
            self,
            position=m @ self.position,
            spot_direction=m[:3, :3] @ self.spot_direction,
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
# The terms, each a small function of arrays (shapes in docstrings).


def attenuation(d: np.ndarray, k0: float, k1: float, k2: float) -> np.ndarray:
    """att = 1 / (k0 + k1·d + k2·d²) for distances d (N,)."""
    return 1.0 / (k0 + k1 * d + k2 * d * d)


def spot_factor(L: np.ndarray, light: Light) -> np.ndarray:
    """spot = (−L ⊙ ŝ)^exponent inside the cone, 0 outside, 1 without a cone. L: (N, 3) unit."""
    if light.spot_cutoff == 180.0:
        return np.ones(L.shape[:-1], dtype=L.dtype)
    cos_angle = -_dot(L, light.spot_axis.astype(L.dtype))
    inside = cos_angle >= light.cos_cutoff
    return np.where(inside, np.maximum(cos_angle, 0.0) ** light.spot_exponent, 0.0)


def half_vector(L: np.ndarray, V: np.ndarray) -> np.ndarray:
    """H = normalize(L + V) (Blinn). L: (N, 3), V: (N, 3) or (3,)."""
    return _unit(L + V)


def reflect(L: np.ndarray, n: np.ndarray) -> np.ndarray:
    """R = 2(n·L)n − L, the mirror direction of L about n (textbook Phong)."""
    return 2.0 * _dot(n, L)[..., None] * n - L


@dataclass(frozen=True)
class LightSample:
    """What one light delivers at N points: unit L (N, 3), distance, attenuation, spot factor."""

    L: np.ndarray
    distance: np.ndarray
    attenuation: np.ndarray
    spot: np.ndarray


def sample_light(light: Light, P: np.ndarray) -> LightSample:
    """L, d, att and spot of ``light`` at eye-space points P (N, 3)."""
    dtype = P.dtype
    pos = light.position
    if pos[3] == 0.0:
        L = np.broadcast_to(_unit(pos[:3]).astype(dtype), P.shape)
        d = np.full(P.shape[:-1], np.inf, dtype=dtype)
        att = np.ones(P.shape[:-1], dtype=dtype)
    else:
        # Homogeneous position: (x, y, z, w) is the point (x, y, z) / w (measured, §3).
        to_light = (pos[:3] / pos[3]).astype(dtype) - P
        d = np.sqrt(_dot(to_light, to_light))
        L = to_light / np.maximum(d, _EPS)[..., None]
        att = attenuation(d, light.constant_attenuation, light.linear_attenuation,
                          light.quadratic_attenuation).astype(dtype)
    return LightSample(L=L, distance=d, attenuation=att, spot=spot_factor(L, light).astype(dtype))


@dataclass(frozen=True)
class Shading:
    """The result of :func:`shade` for N points, all (N, 4).

    ``color`` is the clamped sum (GL's single colour, alpha = d_m alpha).
    ``primary`` / ``secondary`` are GL's two colours: with separate specular,
    the clamped non-specular sum and the clamped specular sum; otherwise
    ``primary`` = ``color`` and ``secondary`` = 0. ``ambient`` (global +
    per-light), ``diffuse``, ``specular`` and ``emission`` are the unclamped
    terms, summed over lights, with alpha = d_m alpha.
    """

    color: np.ndarray
    primary: np.ndarray
    secondary: np.ndarray
    ambient: np.ndarray
    diffuse: np.ndarray
    specular: np.ndarray
    emission: np.ndarray


def shade(
    P: np.ndarray,
    n: np.ndarray,
    lights: Sequence[Light],
    material: Material = Material(),
    model: LightModel = LightModel(),
    *,
    back_material: Material | None = None,
    back_facing: np.ndarray | bool | None = None,
) -> Shading:
    """Evaluate GL 2.1 §2.14.1 at eye-space points P (N, 3) with normals n (N, 3).

    Lights are in eye space. Normals are used as given (GL does not renormalize
    unless GL_NORMALIZE is on; callers normalize where they mean to). With
    ``model.two_side``, points where ``back_facing`` is true use
    ``back_material`` (default: ``material``) and −n (§2.14.1, two-sided
    lighting); without it they are lit like front faces.
    """
    P = np.asarray(P)
    dtype = np.result_type(P.dtype, np.float32)
    P = P.astype(dtype, copy=False)
    n = np.asarray(n, dtype=dtype)
    if P.ndim != 2 or P.shape[1] != 3 or n.shape != P.shape:
        raise ValueError(f"P and n must both be (N, 3); got {P.shape} and {n.shape}")
    N = P.shape[0]

    def arr(a):
        return np.broadcast_to(np.asarray(a, dtype=dtype), (N, 4))

    k_a, k_d, k_s, e_m = (arr(material.ambient), arr(material.diffuse), arr(material.specular),
                          arr(material.emission))
    m = np.broadcast_to(np.asarray(material.shininess, dtype=dtype), (N,))

    if model.two_side and back_facing is not None and np.any(back_facing):
        back = back_material if back_material is not None else material
        bf = np.broadcast_to(np.asarray(back_facing, dtype=bool), (N,))
        sel = bf[:, None]
        k_a = np.where(sel, arr(back.ambient), k_a)
        k_d = np.where(sel, arr(back.diffuse), k_d)
        k_s = np.where(sel, arr(back.specular), k_s)
        e_m = np.where(sel, arr(back.emission), e_m)
        m = np.where(bf, np.broadcast_to(np.asarray(back.shininess, dtype=dtype), (N,)), m)
        n = np.where(sel, -n, n)

    if model.local_viewer:
        V = _unit(-P)  # toward the eye at the origin
    else:
        V = np.array([0.0, 0.0, 1.0], dtype=dtype)  # infinite viewer, +z in eye space

    ambient = k_a * model.ambient.astype(dtype)  # a_m * a_s
    diffuse = np.zeros((N, 4), dtype=dtype)
    specular = np.zeros((N, 4), dtype=dtype)

    for light in lights:
        s = sample_light(light, P)
        scale = (s.attenuation * s.spot)[:, None]
        n_dot_L = _dot(n, s.L)
        lambert = np.maximum(n_dot_L, 0.0)
        if model.specular_model == "blinn":
            cos_spec = np.maximum(_dot(n, half_vector(s.L, V)), 0.0)
        else:
            cos_spec = np.maximum(_dot(reflect(s.L, n), np.broadcast_to(V, P.shape)), 0.0)
        # f_i gate; 0^0 = 1 (numpy's power agrees), so shininess 0 lights every n·L > 0.
        spec = np.where(n_dot_L > 0.0, cos_spec**m, 0.0)
        ambient += scale * (k_a * light.ambient.astype(dtype))
        diffuse += scale * (lambert[:, None] * (k_d * light.diffuse.astype(dtype)))
        specular += scale * (spec[:, None] * (k_s * light.specular.astype(dtype)))

    alpha = k_d[:, 3]
    for term in (ambient, diffuse, specular):
        term[:, 3] = alpha
    emission = np.array(e_m, dtype=dtype, copy=True)
    emission[:, 3] = alpha

    if model.separate_specular:
        # GL_SEPARATE_SPECULAR_COLOR: each colour clamped on its own, summed per fragment.
        primary = np.clip(emission + ambient + diffuse, 0.0, 1.0)
        secondary = np.clip(specular, 0.0, 1.0)
        secondary[:, 3] = 0.0
        color = np.clip(primary + secondary, 0.0, 1.0)
    else:
        color = np.clip(emission + ambient + diffuse + specular, 0.0, 1.0)
        primary = color
        secondary = np.zeros_like(color)
    primary[:, 3] = np.clip(alpha, 0.0, 1.0)
    color[:, 3] = primary[:, 3]
    return Shading(color=color, primary=primary, secondary=secondary, ambient=ambient,
                   diffuse=diffuse, specular=specular, emission=emission)
