"""GL state records: one light, one material face, with GL's initial values.

Values are stored as float32, as GL implementations (Mesa) store them, so that
glGet* returns what Mesa returns (e.g. glGetLightiv of 0.2 → 429496735).
Tables: GL 2.1 Table 6.10–6.11 (lighting state); docs/GL-SEMANTICS.md §2.
"""

from __future__ import annotations

import math

import numpy as np

from phong.lighting import MAX_SHININESS, Light, LightModel, Material, _unit

_F = np.float32


def _v(*xs: float) -> np.ndarray:
    return np.array(xs, dtype=_F)


class LightState:
    """GL_LIGHTi state; position and spot direction already in eye space."""

    __slots__ = ("ambient", "diffuse", "specular", "position", "spot_direction",
                 "spot_exponent", "spot_cutoff", "constant", "linear", "quadratic", "_light")

    def __init__(self, index: int) -> None:
        white = index == 0
        self.ambient = _v(0, 0, 0, 1)
        self.diffuse = _v(1, 1, 1, 1) if white else _v(0, 0, 0, 1)
        self.specular = _v(1, 1, 1, 1) if white else _v(0, 0, 0, 1)
        self.position = _v(0, 0, 1, 0)
        self.spot_direction = _v(0, 0, -1)
        self.spot_exponent = _F(0)
        self.spot_cutoff = _F(180)
        self.constant = _F(1)
        self.linear = _F(0)
        self.quadratic = _F(0)
        self._light: Light | None = None

    def copy(self) -> LightState:
        new = LightState.__new__(LightState)
        for name in self.__slots__:
            v = getattr(self, name)
            setattr(new, name, v.copy() if isinstance(v, np.ndarray) else v)
        return new

    def light(self) -> Light:
        """This state as a :class:`phong.lighting.Light` (eye space), cached until changed."""
        if self._light is None:
            k0, k1, k2 = float(self.constant), float(self.linear), float(self.quadratic)
            if self.position[3] != 0 and k0 == k1 == k2 == 0.0:
                # GL divides by zero here (infinite attenuation factor); the core
                # refuses the light, so stand in the smallest positive constant.
                k0 = float(np.finfo(np.float32).tiny)
            fields = dict(
                ambient=self.ambient.astype(np.float64),
                diffuse=self.diffuse.astype(np.float64),
                specular=self.specular.astype(np.float64),
                position=self.position.astype(np.float64),
                spot_direction=self.spot_direction.astype(np.float64),
                spot_exponent=float(self.spot_exponent),
                spot_cutoff=float(self.spot_cutoff),
                constant_attenuation=k0, linear_attenuation=k1, quadratic_attenuation=k2,
            )
            try:
                self._light = Light(**fields)
            except ValueError:
                self._light = _unchecked_light(fields)
        return self._light


class MaterialState:
    """One face's glMaterial state."""

    __slots__ = ("ambient", "diffuse", "specular", "emission", "shininess", "color_indexes")

    COLORS = ("ambient", "diffuse", "specular", "emission")

    def __init__(self) -> None:
        self.ambient = _v(0.2, 0.2, 0.2, 1)
        self.diffuse = _v(0.8, 0.8, 0.8, 1)
        self.specular = _v(0, 0, 0, 1)
        self.emission = _v(0, 0, 0, 1)
        self.shininess = _F(0)
        self.color_indexes = _v(0, 1, 1)

    def copy(self) -> MaterialState:
        new = MaterialState.__new__(MaterialState)
        for name in self.__slots__:
            v = getattr(self, name)
            setattr(new, name, v.copy() if isinstance(v, np.ndarray) else v)
        return new

    def material(self) -> Material:
        colors = np.array([self.ambient, self.diffuse, self.specular, self.emission],
                          dtype=np.float64)
        shininess = float(self.shininess)
        if np.isfinite(colors).all() and 0.0 <= shininess <= MAX_SHININESS:
            # what Material's own checks would pass, built without them (a draw loop
            # changing glMaterial per object makes one per draw)
            fields = dict(zip(self.COLORS, colors, strict=True))
            colors.setflags(write=False)
            return unchecked(Material, {**fields, "shininess": shininess})
        fields = dict(zip(self.COLORS, colors.copy(), strict=True))
        return material(**fields, shininess=shininess)


# GL 2.1 §2.1.1: a value that is not a finite number (and the NaN that Mesa's range
# checks let through, docs/GL-SEMANTICS.md §10) must not interrupt the GL. The core refuses
# such lights and materials; the GL layer builds them unchecked and the arithmetic
# runs on IEEE values, as Mesa's does.


def unchecked(cls, fields: dict):
    """An instance of the frozen dataclass ``cls`` with ``fields``, without validation."""
    obj = object.__new__(cls)
    for name, value in fields.items():
        object.__setattr__(obj, name, value)
    return obj


def material(**fields) -> Material:
    """A :class:`Material`, built unchecked when a value is not finite (§2.1.1).

    A NaN shininess lights as 128: Mesa's vertex program raises max(n·h, 0) to the
    shininess clamped to [−128, 128] (the LIT instruction), and the clamp takes NaN
    to 128 (measured: NaN and 128 give the same image).
    """
    try:
        return Material(**fields)
    except ValueError:
        pass
    s = np.asarray(fields["shininess"], dtype=np.float64)
    s = np.where(np.isnan(s), 128.0, s)
    fields["shininess"] = float(s) if s.ndim == 0 else s
    try:
        return Material(**fields)
    except ValueError:
        fields = {k: (np.asarray(v, dtype=np.float64) if k != "shininess" else v)
                  for k, v in fields.items()}
        return unchecked(Material, fields)


def light_model(**fields) -> LightModel:
    """A :class:`LightModel`, built unchecked when the ambient is not finite (§2.1.1)."""
    try:
        return LightModel(**fields)
    except ValueError:
        fields.setdefault("specular_model", "blinn")
        return unchecked(LightModel, fields)


def _unchecked_light(fields: dict) -> Light:
    light = unchecked(Light, fields)
    with np.errstate(invalid="ignore", over="ignore"):
        axis = _unit(fields["spot_direction"])
    cutoff = fields["spot_cutoff"]
    cos_cutoff = -1.0 if cutoff == 180.0 else math.cos(math.radians(cutoff))
    if cutoff != 180.0 and (math.isnan(cutoff) or not np.all(np.isfinite(axis))):
        # Mesa's cone test (−L·ŝ ≥ cos cutoff) is false for a NaN cutoff or axis: no point
        # is inside the cone (measured); +inf (and a finite axis) makes phong's false too.
        cos_cutoff = math.inf
        axis = np.zeros(3)
    object.__setattr__(light, "spot_axis", axis)
    object.__setattr__(light, "cos_cutoff", cos_cutoff)
    return light
