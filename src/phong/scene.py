"""The scene file: meshes with transforms and materials, lights, light model, shading,
camera, background, size and antialiasing, as TOML (or JSON), validated against a
published JSON Schema (docs/scene.schema.json, :data:`SCHEMA`).

``Scene.load(path)`` / ``scene.save(path)`` / ``to_dict()`` / ``from_dict()`` round-trip:
a saved scene loads to an equal Scene, which renders the same image. Relative mesh
paths are relative to the scene file.

Material precedence (the same in the CLI and the scene file): a field given explicitly
(an object's ``material`` table, a ``--color``/``--specular``/... option) wins; a field
not given keeps the mesh file's own material (MTL, glTF) where the file has one, else
phong's default material (:data:`DEFAULT_MATERIAL`). ``color`` sets the diffuse colour and,
unless ``ambient`` is given too, ambient = 0.2 × color.

Textures: a mesh file's diffuse texture (MTL ``map_Kd``, glTF ``baseColorTexture``)
modulates the lit colour (phong.texture); an object's ``texture`` names an image file
(relative to the scene file) to use instead, on the mesh's texture coordinates, or is
``false`` to draw the object untextured; ``textures = false`` turns them all off.
"""

from __future__ import annotations

import copy
import dataclasses
import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from phong import transforms
from phong.lighting import MAX_SHININESS, Light, LightModel, Material

__all__ = ["Scene", "Object", "MaterialSpec", "LightSpec", "LightModelSpec", "CameraSpec", "SCHEMA",
           "SceneError", "DEFAULT_MATERIAL", "PRIMITIVES", "load_object_parts"]

PRIMITIVES = ("sphere", "icosphere", "cube", "torus", "plane", "cylinder")
SHADINGS = ("flat", "gouraud", "phong")

DEFAULT_MATERIAL = Material(ambient=(0.16, 0.06, 0.04), diffuse=(0.8, 0.3, 0.2, 1.0),
                            specular=(0.5, 0.5, 0.5), emission=(0.0, 0.0, 0.0), shininess=32.0)


class SceneError(ValueError):
    """A scene that does not validate: one line naming the file, the key path and the problem."""


# ---------------------------------------------------------------------------
# JSON Schema (draft 2020-12). docs/scene.schema.json is this, written by
# `phong scene-schema` and checked equal in the tests.

def _vec(n: int, lo: float | None = None, hi: float | None = None) -> dict:
    item: dict[str, Any] = {"type": "number"}
    if lo is not None:
        item["minimum"] = lo
    if hi is not None:
        item["maximum"] = hi
    return {"type": "array", "items": item, "minItems": n, "maxItems": n}


_RGB = {"type": "array", "items": {"type": "number", "minimum": 0, "maximum": 1},
        "minItems": 3, "maxItems": 4, "description": "R, G, B[, A] in [0, 1]"}

SCHEMA: dict[str, Any] = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "$id": "https://phong.invalid/scene.schema.json",
    "title": "phong scene",
    "type": "object",
    "additionalProperties": False,
    "properties": {
        "version": {"const": 1},
        "size": {"type": "array", "items": {"type": "integer", "minimum": 1, "maximum": 16384},
                 "minItems": 2, "maxItems": 2, "description": "[width, height] in pixels"},
        "shading": {"enum": list(SHADINGS)},
        "background": _vec(4, 0, 1),
        "transparent": {"type": "boolean"},
        "antialias": {"type": "integer", "minimum": 1, "maximum": 8,
                      "description": "N: N×N supersampling, box filter"},
        "cull": {"enum": ["none", "back", "front"]},
        "normals": {"enum": ["uniform", "area", "angle"],
                    "description": "vertex-normal weights for meshes without normals"},
        "textures": {"type": "boolean",
                     "description": "apply the meshes' diffuse textures (default true)"},
        "default_lights": {"type": "boolean",
                           "description": "without lights: the glTF files' lights, else one "
                                          "directional light from (1, 1, 2) (true, the default); "
                                          "false: no light at all"},
        "gl_rules": {"type": "boolean",
                     "description": "numbers as GL stores them: material, light and light-model "
                                    "values rounded to float32, and GL's (n.h)^0 under two-sided "
                                    "lighting with one side's shininess 0 (default false; the "
                                    "lab writes true)"},
        "objects": {"type": "array", "minItems": 1, "items": {"$ref": "#/$defs/object"}},
        "lights": {"type": "array", "items": {"$ref": "#/$defs/light"}},
        "light_model": {"$ref": "#/$defs/light_model"},
        "camera": {"$ref": "#/$defs/camera"},
    },
    "required": ["objects"],
    "$defs": {
        "material": {
            "type": "object", "additionalProperties": False,
            "properties": {"color": _RGB, "ambient": _RGB, "diffuse": _RGB, "specular": _RGB,
                           "emission": _RGB,
                           "shininess": {"type": "number", "minimum": 0, "maximum": MAX_SHININESS}},
        },
        "object": {
            "type": "object", "additionalProperties": False, "required": ["mesh"],
            "properties": {
                "mesh": {"type": "string", "minLength": 1,
                         "description": "a primitive (" + ", ".join(PRIMITIVES) + ") or a mesh "
                                        "file, relative to the scene file"},
                "name": {"type": "string"},
                "detail": {"type": "integer", "minimum": 0,
                           "description": "a primitive's tessellation (0: icosphere only)"},
                "weld": {"type": "boolean"},
                "crease": {"type": "number", "minimum": 0, "maximum": 180},
                "translate": _vec(3),
                "rotate": _vec(3),
                "scale": {"oneOf": [{"type": "number", "exclusiveMinimum": 0},
                                    _vec(3)]},
                "matrix": {"type": "array", "items": _vec(4), "minItems": 4, "maxItems": 4},
                "material": {"$ref": "#/$defs/material"},
                "back_material": {"$ref": "#/$defs/material",
                                  "description": "the material of back faces under two-sided "
                                                 "lighting (GL_BACK); a field not given is the "
                                                 "front material's"},
                "texture": {"oneOf": [{"type": "string", "minLength": 1}, {"type": "boolean"}],
                            "description": "an image file (relative to the scene file) "
                                           "modulating the lit colour at the mesh's texture "
                                           "coordinates, or false: no texture"},
            },
        },
        "light": {
            "type": "object", "additionalProperties": False, "required": ["type"],
            "properties": {
                "type": {"enum": ["directional", "point", "spot"]},
                "direction": _vec(3), "position": _vec(3),
                "color": _RGB, "ambient": _RGB, "diffuse": _RGB, "specular": _RGB,
                "attenuation": _vec(3, 0),
                "cutoff": {"type": "number", "minimum": 0, "maximum": 90},
                "exponent": {"type": "number", "minimum": 0, "maximum": 128},
            },
        },
        "light_model": {
            "type": "object", "additionalProperties": False,
            "properties": {"ambient": _RGB, "local_viewer": {"type": "boolean"},
                           "two_side": {"type": "boolean"},
                           "separate_specular": {"type": "boolean"},
                           "specular_model": {"enum": ["blinn", "phong"]}},
        },
        "camera": {
            "type": "object", "additionalProperties": False,
            "properties": {
                "projection": {"enum": ["perspective", "orthographic"]},
                "fov": {"type": "number", "minimum": 1, "maximum": 170},
                "eye": _vec(3), "target": _vec(3), "up": _vec(3),
                "azimuth": {"type": "number"},
                "elevation": {"type": "number", "minimum": -90, "maximum": 90},
                "distance": {"type": "number", "exclusiveMinimum": 0},
                "distance_factor": {"type": "number", "exclusiveMinimum": 0,
                                    "description": "without eye and distance: the fitted "
                                                   "distance (and orthographic height) times this"},
                "ortho_height": {"type": "number", "exclusiveMinimum": 0,
                                 "description": "half-height of an orthographic view"},
            },
        },
    },
}


def _path_text(path: Sequence) -> str:
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out or "(top level)"


def validate(data: Any, source: str = "scene") -> None:
    """Check ``data`` against :data:`SCHEMA`; SceneError naming the key path and the allowed values."""
    import jsonschema

    validator = jsonschema.Draft202012Validator(SCHEMA)
    errors = sorted(validator.iter_errors(data), key=lambda e: (len(e.absolute_path), e.path))
    if not errors:
        return
    err = jsonschema.exceptions.best_match(errors)
    where = _path_text(list(err.absolute_path))
    msg = err.message
    if err.validator == "additionalProperties":
        allowed = sorted(err.schema.get("properties", {}))
        msg += f"; allowed keys: {', '.join(allowed)}"
    elif err.validator == "oneOf" and err.context:
        msg = f"{err.instance!r} must be one of: " + "; ".join(
            sorted({c.message for c in err.context}))
    raise SceneError(f"{source}: {where}: {msg}")


# ---------------------------------------------------------------------------
# The dataclasses.

Color = tuple[float, ...]


def _tup(v) -> tuple | None:
    return None if v is None else tuple(float(x) for x in v)


def _clean(d: dict) -> dict:
    """Drop None values (TOML has no null) and turn tuples into lists."""
    out = {}
    for k, v in d.items():
        if v is None:
            continue
        if isinstance(v, tuple):
            v = [list(x) if isinstance(x, tuple) else x for x in v]
        out[k] = v
    return out


@dataclass(frozen=True)
class MaterialSpec:
    """Material fields given explicitly; the others come from the mesh file, else the default."""

    color: Color | None = None
    ambient: Color | None = None
    diffuse: Color | None = None
    specular: Color | None = None
    emission: Color | None = None
    shininess: float | None = None

    def apply(self, base: Material | None) -> Material:
        """This spec over ``base`` (the file's material; None: :data:`DEFAULT_MATERIAL`)."""
        m = base if base is not None else DEFAULT_MATERIAL
        kw: dict[str, Any] = {}
        if self.color is not None:
            c = self.color
            kw["diffuse"] = (*c[:3], c[3] if len(c) == 4 else 1.0)
            kw["ambient"] = tuple(0.2 * x for x in c[:3])
        for name in ("ambient", "diffuse", "specular", "emission"):
            v = getattr(self, name)
            if v is not None:
                kw[name] = v
        if self.shininess is not None:
            kw["shininess"] = self.shininess
        return dataclasses.replace(m, **kw) if kw else m

    def to_dict(self) -> dict:
        return _clean({f.name: getattr(self, f.name) for f in dataclasses.fields(self)})

    @classmethod
    def from_dict(cls, d: Mapping) -> MaterialSpec:
        return cls(**{k: (_tup(v) if k != "shininess" else float(v)) for k, v in d.items()})

    def is_empty(self) -> bool:
        return all(getattr(self, f.name) is None for f in dataclasses.fields(self))


@dataclass(frozen=True)
class LightSpec:
    """One light, in world space, as the scene file writes it."""

    type: str = "directional"
    direction: tuple[float, float, float] | None = None
    position: tuple[float, float, float] | None = None
    color: Color | None = None
    ambient: Color | None = None
    diffuse: Color | None = None
    specular: Color | None = None
    attenuation: tuple[float, float, float] | None = None
    cutoff: float | None = None
    exponent: float | None = None

    def to_light(self) -> Light:
        """The phong Light (world space); ValueError from Light names the bad field."""
        color = self.color[:3] if self.color is not None else (1.0, 1.0, 1.0)
        kw = {k: getattr(self, k) for k in ("ambient", "diffuse", "specular")
              if getattr(self, k) is not None}
        att = self.attenuation or (1.0, 0.0, 0.0)
        if self.type == "directional":
            return Light.directional(self.direction or (1.0, 1.0, 2.0), color, **kw)
        pos = self.position or (2.0, 2.0, 2.0)
        if self.type == "point":
            return Light.point(pos, color, att, **kw)
        direction = self.direction or tuple(-p for p in pos)
        return Light.spot(pos, direction, 30.0 if self.cutoff is None else self.cutoff,
                          self.exponent or 0.0, color, att, **kw)

    @classmethod
    def from_light(cls, light: Light) -> LightSpec:
        """The spec of a world-space Light (directional, point or spot)."""
        p = np.asarray(light.position, dtype=np.float64)
        common = dict(ambient=_tup(light.ambient), diffuse=_tup(light.diffuse),
                      specular=_tup(light.specular))
        if p[3] == 0.0:
            return cls("directional", direction=_tup(p[:3]), **common)
        att = (light.constant_attenuation, light.linear_attenuation, light.quadratic_attenuation)
        if light.spot_cutoff == 180.0:
            return cls("point", position=_tup(p[:3] / p[3]), attenuation=_tup(att), **common)
        return cls("spot", position=_tup(p[:3] / p[3]), direction=_tup(light.spot_direction),
                   attenuation=_tup(att), cutoff=float(light.spot_cutoff),
                   exponent=float(light.spot_exponent), **common)

    def to_dict(self) -> dict:
        return _clean({f.name: getattr(self, f.name) for f in dataclasses.fields(self)})

    @classmethod
    def from_dict(cls, d: Mapping) -> LightSpec:
        return cls(**{k: (v if k == "type" else float(v) if k in ("cutoff", "exponent")
                          else _tup(v)) for k, v in d.items()})


@dataclass(frozen=True)
class LightModelSpec:
    """glLightModel's state (GL 2.1 §2.14.1) plus the specular model, as the file writes it."""

    ambient: Color = (0.2, 0.2, 0.2, 1.0)
    local_viewer: bool = False
    two_side: bool = False
    separate_specular: bool = False
    specular_model: str = "blinn"

    def to_light_model(self) -> LightModel:
        return LightModel(ambient=self.ambient, local_viewer=self.local_viewer,
                          two_side=self.two_side, separate_specular=self.separate_specular,
                          specular_model=self.specular_model)

    def to_dict(self) -> dict:
        return _clean({f.name: getattr(self, f.name) for f in dataclasses.fields(self)})

    @classmethod
    def from_dict(cls, d: Mapping) -> LightModelSpec:
        kw = dict(d)
        if "ambient" in kw:
            a = _tup(kw["ambient"])
            kw["ambient"] = a if len(a) == 4 else (*a, 1.0)
        return cls(**kw)


@dataclass(frozen=True)
class CameraSpec:
    """Perspective or orthographic; look-at (eye, target, up) or orbit angles; auto-fit.

    Without ``eye``, the eye is at ``distance`` (default: fitted to the scene's bounding
    sphere, × ``distance_factor``) from ``target`` (default: the scene's centre) at
    ``azimuth``/``elevation`` degrees (see :func:`phong.camera.orbit_direction`). With
    ``eye``, the orbit fields do not move the camera (the lab keeps its orbit there)."""

    projection: str = "perspective"
    fov: float = 40.0
    eye: tuple[float, float, float] | None = None
    target: tuple[float, float, float] | None = None
    up: tuple[float, float, float] = (0.0, 1.0, 0.0)
    azimuth: float = 0.0
    elevation: float = 19.29
    distance: float | None = None
    ortho_height: float | None = None  # half-height of an orthographic view (default: fitted)
    distance_factor: float | None = None  # × the fitted distance (and orthographic height)

    def camera(self, bounds, width: int, height: int):
        """The phong.pipeline.Camera for a scene with these bounds, at this image size."""
        from phong.pipeline import Camera

        margin = 1.05 if self.distance_factor is None else 1.05 * self.distance_factor
        return Camera.fit(bounds, width=width, height=height, fovy=self.fov, azimuth=self.azimuth,
                   elevation=self.elevation, distance=self.distance, eye=self.eye,
                   target=self.target, up=self.up, ortho=self.projection == "orthographic",
                   ortho_height=self.ortho_height, margin=margin)

    def to_dict(self) -> dict:
        return _clean({f.name: getattr(self, f.name) for f in dataclasses.fields(self)})

    @classmethod
    def from_dict(cls, d: Mapping) -> CameraSpec:
        return cls(**{k: (v if k == "projection" else _tup(v) if isinstance(v, (list, tuple))
                          else float(v)) for k, v in d.items()})


@dataclass(frozen=True)
class Object:
    """One mesh in the scene: a primitive or a file, its transform and its material."""

    mesh: str
    name: str | None = None
    detail: int | None = None
    weld: bool | None = None
    crease: float | None = None
    translate: tuple[float, float, float] | None = None
    rotate: tuple[float, float, float] | None = None  # degrees about x, then y, then z
    scale: float | tuple[float, float, float] | None = None
    matrix: tuple[tuple[float, ...], ...] | None = None
    material: MaterialSpec = field(default_factory=MaterialSpec)
    texture: str | bool | None = None
    back_material: MaterialSpec | None = None  # GL_BACK's; unset fields: the front's

    def model_matrix(self) -> np.ndarray:
        """M = matrix · T · Rz · Ry · Rx · S (scale first, then rotations x, y, z, then translate)."""
        M = np.eye(4) if self.matrix is None else np.asarray(self.matrix, dtype=np.float64)
        if self.translate is not None:
            M = M @ transforms.translate(self.translate)
        if self.rotate is not None:
            rx, ry, rz = self.rotate
            M = M @ transforms.rotate(rz, 0, 0, 1) @ transforms.rotate(ry, 0, 1, 0) \
                @ transforms.rotate(rx, 1, 0, 0)
        if self.scale is not None:
            M = M @ transforms.scale(self.scale)
        return M

    def to_dict(self) -> dict:
        d = {f.name: getattr(self, f.name) for f in dataclasses.fields(self)
             if f.name not in ("material", "back_material")}
        d = _clean(d)
        if not self.material.is_empty():
            d["material"] = self.material.to_dict()
        if self.back_material is not None:
            d["back_material"] = self.back_material.to_dict()
        return d

    @classmethod
    def from_dict(cls, d: Mapping) -> Object:
        kw: dict[str, Any] = {}
        for k, v in d.items():
            if k in ("material", "back_material"):
                kw[k] = MaterialSpec.from_dict(v)
            elif k in ("translate", "rotate"):
                kw[k] = _tup(v)
            elif k == "scale":
                kw[k] = float(v) if isinstance(v, (int, float)) else _tup(v)
            elif k == "matrix":
                kw[k] = tuple(_tup(r) for r in v)
            elif k == "crease":
                kw[k] = float(v)
            else:
                kw[k] = v
        return cls(**kw)


@dataclass
class Scene:
    """A whole scene (see the module doc); ``render()`` gives a Frame."""

    objects: list[Object]
    lights: list[LightSpec] = field(default_factory=list)
    light_model: LightModelSpec = field(default_factory=LightModelSpec)
    camera: CameraSpec = field(default_factory=CameraSpec)
    shading: str = "phong"
    width: int = 512
    height: int = 512
    background: tuple[float, float, float, float] = (0.08, 0.08, 0.1, 1.0)
    transparent: bool = False
    antialias: int = 1
    cull: str = "none"
    normals: str = "angle"
    textures: bool = True
    default_lights: bool = True  # no lights given: the glTF's or one directional light
    gl_rules: bool = False       # GL's float32 storage and two-sided (n·h)^0 (gl_material/gl_light)
    base_dir: Path | None = field(default=None, compare=False, repr=False)

    # -- serialisation -------------------------------------------------------

    def to_dict(self) -> dict:
        """The scene as the file holds it (validates against :data:`SCHEMA`)."""
        d: dict[str, Any] = {
            "version": 1,
            "size": [self.width, self.height],
            "shading": self.shading,
            "background": list(self.background),
            "transparent": self.transparent,
            "antialias": self.antialias,
            "cull": self.cull,
            "normals": self.normals,
            "camera": self.camera.to_dict(),
            "light_model": self.light_model.to_dict(),
            "lights": [lt.to_dict() for lt in self.lights],
            "objects": [o.to_dict() for o in self.objects],
        }
        if not self.textures:
            d["textures"] = False
        if not self.default_lights:
            d["default_lights"] = False
        if self.gl_rules:
            d["gl_rules"] = True
        return d

    @classmethod
    def from_dict(cls, data: Mapping, source: str = "scene", base_dir: Path | None = None,
                  *, check: bool = True) -> Scene:
        """A Scene from its dict form, validated first (SceneError names the key path);
        ``check=False`` skips the schema (for dicts validated before, as batch jobs are)."""
        if check:
            validate(data, source)
        d = dict(data)
        kw: dict[str, Any] = {"base_dir": base_dir}
        if "size" in d:
            kw["width"], kw["height"] = (int(x) for x in d["size"])
        for k in ("shading", "transparent", "antialias", "cull", "normals", "textures",
                  "default_lights", "gl_rules"):
            if k in d:
                kw[k] = d[k]
        if "background" in d:
            kw["background"] = _tup(d["background"])
        if "camera" in d:
            kw["camera"] = CameraSpec.from_dict(d["camera"])
        if "light_model" in d:
            kw["light_model"] = LightModelSpec.from_dict(d["light_model"])
        kw["lights"] = [LightSpec.from_dict(x) for x in d.get("lights", [])]
        kw["objects"] = [Object.from_dict(x) for x in d["objects"]]
        scene = cls(**kw)
        for i, obj in enumerate(scene.objects):
            if obj.detail == 0 and obj.mesh in PRIMITIVES and obj.mesh not in ("icosphere", "cube"):
                raise SceneError(f"{source}: objects[{i}].detail: 0 is only an icosphere's detail; "
                                 f"a {obj.mesh}'s must be >= 1")
        for i, lt in enumerate(scene.lights):  # ranges the schema does not express
            try:
                lt.to_light()
            except ValueError as e:
                raise SceneError(f"{source}: lights[{i}]: {e}") from None
        return scene

    @classmethod
    def load(cls, path: str | Path) -> Scene:
        """Read a scene file: ``.toml`` or ``.json``."""
        p = Path(path)
        if not p.is_file():
            raise FileNotFoundError(2, "scene file not found", str(p))
        text = p.read_bytes()
        try:
            if p.suffix.lower() == ".json":
                data = json.loads(text)
            else:
                try:
                    import tomllib
                except ModuleNotFoundError:  # Python 3.10
                    import tomli as tomllib
                data = tomllib.loads(text.decode("utf-8"))
        except (ValueError, UnicodeDecodeError) as e:  # JSONDecodeError, TOMLDecodeError
            raise SceneError(f"{p}: not valid {p.suffix.lstrip('.').upper() or 'TOML'}: {e}") from None
        return cls.from_dict(data, str(p), p.parent)

    def save(self, path: str | Path) -> Path:
        """Write the scene as TOML (``.toml``) or JSON (``.json``), atomically."""
        import os

        p = Path(path)
        d = self.to_dict()
        for obj in d["objects"]:  # relative mesh paths stay valid from the new file's folder
            if obj["mesh"] not in PRIMITIVES and not Path(obj["mesh"]).is_absolute():
                target = Path(self.resolve(obj["mesh"])).resolve()
                obj["mesh"] = os.path.relpath(target, p.resolve().parent)
            tex = obj.get("texture")
            if isinstance(tex, str) and not Path(tex).is_absolute():
                target = Path(self.resolve(tex)).resolve()
                obj["texture"] = os.path.relpath(target, p.resolve().parent)
        if p.suffix.lower() == ".json":
            text = json.dumps(d, indent=2) + "\n"
        else:
            import tomli_w

            text = tomli_w.dumps(d)
        tmp = p.with_name(f".{p.name}.tmp")
        tmp.write_text(text)
        tmp.replace(p)
        return p

    # -- rendering ------------------------------------------------------------

    def resolve(self, path: str) -> str:
        if path in PRIMITIVES:
            return path
        p = Path(path)
        if not p.is_absolute() and self.base_dir is not None:
            p = self.base_dir / p
        return str(p)

    def parts(self):
        """[compose.Part] of every object: loaded (cached per process), transformed, materials
        resolved by the precedence rule."""
        from phong.compose import Part

        out = []
        for i, obj in enumerate(self.objects):
            M = obj.model_matrix()
            use = self.textures and obj.texture is not False
            tex = None
            if use and isinstance(obj.texture, str):
                tex = load_texture(self.resolve(obj.texture), f"objects[{i}].texture")
            for mesh in load_object_parts(self.resolve(obj.mesh), obj.detail, bool(obj.weld),
                                          obj.crease, textures=use and tex is None):
                if tex is not None:
                    if mesh.uv is None:
                        raise SceneError(f"objects[{i}].texture: mesh {obj.mesh!r} has no texture "
                                         "coordinates (uv) to sample the image at")
                    mesh = dataclasses.replace(mesh, texture=tex)
                m = mesh if np.array_equal(M, np.eye(4)) else mesh.transformed(M)
                if m.colors is not None and (obj.material.color is not None
                                             or obj.material.diffuse is not None):
                    m = dataclasses.replace(m, colors=None)  # an explicit colour wins
                front = obj.material.apply(mesh.material)
                back = None if obj.back_material is None else obj.back_material.apply(front)
                if self.gl_rules:
                    front = gl_material(front)
                    back = None if back is None else gl_material(back)
                    if back is not None and self.light_model.two_side:
                        front, back = gl_two_sided(front, back)
                out.append(Part(m, front, back))
        return out

    def light_objects(self) -> list[Light]:
        """The lights (world space); a scene without lights gets the CLI's default light,
        or the lights of its glTF files when they have some."""
        if self.lights:
            return [(gl_light(lt) if self.gl_rules else lt).to_light() for lt in self.lights]
        if not self.default_lights:
            return []
        found = []
        for obj in self.objects:
            path = self.resolve(obj.mesh)
            if path.lower().endswith((".gltf", ".glb")):
                from phong import gltf

                asset = gltf.load_cached(path)
                M = obj.model_matrix()
                found += [lt.transformed(M) for lt in asset.lights]
        return found or [Light.directional((1.0, 1.0, 2.0))]

    def bounds(self, parts=None) -> np.ndarray:
        parts = self.parts() if parts is None else parts
        b = np.stack([p.mesh.bounds for p in parts])
        return np.stack([b[:, 0].min(axis=0), b[:, 1].max(axis=0)])

    def render(self, terms: bool = False, antialias: int | None = None, renderer=None):
        """Render to a phong Frame (antialiased frames: see phong.compose.downsample)."""
        from phong.compose import render_parts

        parts = self.parts()
        camera = self.camera.camera(self.bounds(parts), self.width, self.height)
        return render_parts(parts, self.light_objects(), camera=camera, width=self.width,
                            height=self.height, shading=self.shading,
                            light_model=self.light_model_object(),
                            background=self.background, cull=self.cull, normal_weights=self.normals,
                            terms=terms, antialias=self.antialias if antialias is None else antialias,
                            renderer=renderer)

    def light_model_object(self) -> LightModel:
        """The phong LightModel (its ambient float32 under ``gl_rules``, as glLightModelfv)."""
        lm = self.light_model
        if self.gl_rules:
            lm = dataclasses.replace(lm, ambient=_f32(lm.ambient))
        return lm.to_light_model()

    def image(self, frame=None):
        """The RGBA8 image as written: opaque unless ``transparent`` (see phong.output)."""
        from phong.output import final_rgba8

        frame = self.render() if frame is None else frame
        return final_rgba8(frame, self.background, self.transparent)

    # -- edits (batch sweeps) ------------------------------------------------------

    def with_values(self, assignments: Mapping[str, Any]) -> Scene:
        """A copy with dotted keys set in the dict form (``camera.azimuth``,
        ``objects.0.material.shininess``, ``size``), validated again."""
        d = copy.deepcopy(self.to_dict())
        for key, value in assignments.items():
            set_path(d, key, value)
        return Scene.from_dict(d, "scene", self.base_dir)


def _f32(v):
    """``v`` (a number or a sequence) rounded to float32, as float(s) (GL's storage)."""
    if v is None:
        return None
    if isinstance(v, (tuple, list)):
        return tuple(float(np.float32(x)) for x in v)
    return float(np.float32(v))


def gl_material(m: Material) -> Material:
    """``m`` as glMaterialfv stores it: every colour and the shininess in float32."""
    return Material(ambient=np.float32(m.ambient).astype(np.float64),
                    diffuse=np.float32(m.diffuse).astype(np.float64),
                    specular=np.float32(m.specular).astype(np.float64),
                    emission=np.float32(m.emission).astype(np.float64),
                    shininess=_f32(m.shininess))


def gl_light(spec: LightSpec) -> LightSpec:
    """``spec`` with every number in float32, as glLightfv stores it."""
    return dataclasses.replace(spec, **{f.name: _f32(getattr(spec, f.name))
                                        for f in dataclasses.fields(spec) if f.name != "type"})


def gl_two_sided(front: Material, back: Material) -> tuple[Material, Material]:
    """The front and back materials two-sided lighting lights with, as GL does: with one
    side's shininess 0 and the other's not, GL (Mesa, and phong.gl after it) leaves its
    zero-shininess shortcut and evaluates that side's (n·h)^0 as exp2(0·log2(n·h)), 0 where
    n·h <= 0, where the core's 0^0 is 1 (docs/GL-SEMANTICS.md §1, §6): that side gets the
    tiny exponent phong.gl stands in for it, which gives GL's numbers."""
    if (front.shininess == 0) == (back.shininess == 0):
        return front, back
    from phong.gl._context import _TINY_SHININESS

    def general(m: Material) -> Material:
        return m if m.shininess != 0 else dataclasses.replace(m, shininess=_TINY_SHININESS)

    return general(front), general(back)


def set_path(d: dict, key: str, value: Any) -> None:
    """Set ``d[a][b][0]...`` for the dotted ``key`` ``a.b.0``; list indices are integers."""
    parts = key.split(".")
    node: Any = d
    for i, part in enumerate(parts):
        last = i == len(parts) - 1
        if isinstance(node, list):
            try:
                idx = int(part)
                node[idx]  # noqa: B018 - raises IndexError
            except (ValueError, IndexError):
                raise SceneError(f"--set {key}: {'.'.join(parts[:i]) or 'scene'} is a list of "
                                 f"{len(node)}; {part!r} is not an index in 0..{len(node) - 1}") from None
            if last:
                node[idx] = value
            else:
                node = node[idx]
        elif isinstance(node, dict):
            if last:
                node[part] = value
            else:
                node = node.setdefault(part, {})
        else:
            raise SceneError(f"--set {key}: {'.'.join(parts[:i])} is a value, not a table")


# ---------------------------------------------------------------------------
# Mesh loading, cached per process (a batch worker loads each mesh once).

_CACHE: dict[tuple, list] = {}


def load_texture(path: str, what: str = "texture"):
    """A phong.Texture read from an image file (cached per process like the meshes); a
    missing or unreadable file is a SceneError naming ``what``."""
    from phong.texture import Texture

    p = Path(path)
    if not p.is_file():
        raise SceneError(f"{what}: texture image {str(p)!r} not found")
    st = p.stat()
    key: tuple = ("texture", str(p.resolve()), st.st_mtime_ns, st.st_size)
    if key not in _CACHE:
        try:
            _CACHE[key] = [Texture.open(p, min_filter="linear_mipmap_linear")]
        except ValueError as e:
            raise SceneError(f"{what}: {e}") from None
    return _CACHE[key][0]


def load_object_parts(name: str, detail: int | None = None, weld: bool = False,
                      crease: float | None = None, textures: bool = True) -> list:
    """The parts (Mesh list) of a primitive or a mesh file, cached by path, mtime and size;
    ``textures``: keep the file's diffuse textures."""
    from phong import mesh as m

    if name in PRIMITIVES:
        key: tuple = (name, detail)  # (primitives carry no texture)
    else:
        p = Path(name)
        if not p.exists():
            raise FileNotFoundError(2, "mesh file not found (expected a primitive: "
                                    + ", ".join(PRIMITIVES) + ", or a mesh file)", str(p))
        st = p.stat()
        key = (str(p.resolve()), st.st_mtime_ns, st.st_size, weld, crease, textures)
    if key not in _CACHE:
        if name in PRIMITIVES:
            parts = [primitive(name, detail)]
            if weld or crease is not None:
                parts = [m.weld(x, crease) for x in parts]
        else:
            from phong.assets import load_parts

            parts = load_parts(name, weld=weld, crease=crease, textures=textures)
        if len(_CACHE) > 64:
            _CACHE.clear()
        _CACHE[key] = parts
    return _CACHE[key]


def primitive(name: str, detail: int | None = None):
    """A named primitive at the CLI's tessellation (``detail``)."""
    from phong import mesh as m

    if name == "sphere":
        return m.uv_sphere(slices=detail or 48, stacks=max(2, (detail or 48) // 2))
    if name == "icosphere":
        return m.icosphere(subdivisions=detail if detail is not None else 3)
    if name == "torus":
        return m.torus(rings=detail or 48, sides=max(3, (detail or 48) // 2))
    if name == "cylinder":
        return m.cylinder(slices=detail or 48)
    if name == "plane":
        return m.plane(divisions=detail or 16)
    if name == "cube":
        return m.cube()
    raise ValueError(f"mesh must be one of {', '.join(PRIMITIVES)} or a mesh file; got {name!r}")


@dataclass(frozen=True)
class MeshScene:
    """One mesh, one material, one Renderer call: the lab's scene (the CLI builds a
    :class:`Scene`, which holds several objects)."""

    width: int
    height: int
    mesh: object
    lights: tuple
    material: object
    light_model: object
    camera: object
    shading: str
    background: tuple[float, ...]
    cull: str
    normal_weights: str

    def render(self, terms: bool = False):
        """Render the scene to a phong Frame."""
        from phong.pipeline import Renderer

        return Renderer(self.width, self.height).render(
            self.mesh, self.lights, self.material, camera=self.camera, shading=self.shading,
            light_model=self.light_model, background=self.background, cull=self.cull,
            normal_weights=self.normal_weights, terms=terms)


def auto_camera(mesh, width: int, height: int, fovy: float, eye=None, target=None, up=(0, 1, 0)):
    """A camera framing the mesh's bounding sphere from the front, slightly above
    (Camera.fit at azimuth 0, elevation 19.29°: the direction (0, 0.35, 1))."""
    from phong.pipeline import Camera

    return Camera.fit(mesh, width=width, height=height, fovy=fovy, eye=eye, target=target, up=up,
               elevation=math.degrees(math.atan(0.35)))
