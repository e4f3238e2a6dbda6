"""The lab's state: every quantity of the lecture as one JSON-serialisable value.

:class:`LabState` is plain data (frozen dataclasses of numbers, strings and tuples)
so that it round-trips through JSON, a URL and the scene file (phong.lab.scenefile). It maps onto
phong's core objects in one place (:meth:`LabState.scene`) with the same
constructors and the same camera framing as ``phong render``, and onto the
``phong render`` command line (:meth:`LabState.render_argv`) with every float
written exactly (``repr``): the lab's image is ``phong render``'s by construction.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field, replace

PRIMITIVES = ("sphere", "icosphere", "cube", "torus", "plane", "cylinder")
LIGHT_KINDS = ("directional", "point", "spot")
SHADINGS = ("flat", "gouraud", "phong")
NORMALS = ("uniform", "area", "angle")
CULLS = ("none", "back", "front")
SPECULAR_MODELS = ("blinn", "phong")
MAX_LIGHTS = 8  # GL_MAX_LIGHTS
MAX_SIZE = 1024
DETAIL_RANGE = {"sphere": (3, 256), "icosphere": (0, 6), "torus": (3, 256),
                "cylinder": (3, 256), "plane": (1, 256), "cube": (0, 0)}


def f32(x):
    """``x`` (a number or a tuple) rounded to float32, as float(s): GL stores lights and
    materials in float, so the lab hands the core float32 values and GL's storage of them
    changes nothing (the generated program then gives the lab's image)."""
    import numpy as np

    if isinstance(x, (tuple, list)):
        return tuple(float(np.float32(v)) for v in x)
    return float(np.float32(x))


@functools.lru_cache(maxsize=256)
def _core(part):
    """A frozen lab part's core object, built once (a drag changes one part at a time)."""
    return part._core()


class StateError(ValueError):
    """A malformed state: names the field, the allowed range and the value given."""


def _number(path: str, v, lo: float = -math.inf, hi: float = math.inf) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise StateError(f"{path} must be a number in [{lo:g}, {hi:g}]; got {v!r}")
    x = float(v)
    if not math.isfinite(x) or not lo <= x <= hi:
        raise StateError(f"{path} must be a finite number in [{lo:g}, {hi:g}]; got {v!r}")
    return x


def _vec(path: str, v, n: int, lo: float = -math.inf, hi: float = math.inf) -> tuple[float, ...]:
    if not isinstance(v, (list, tuple)) or len(v) != n:
        raise StateError(f"{path} must be a list of {n} numbers in [{lo:g}, {hi:g}]; got {v!r}")
    return tuple(_number(f"{path}[{i}]", x, lo, hi) for i, x in enumerate(v))


def _choice(path: str, v, choices: tuple[str, ...]) -> str:
    if v not in choices:
        raise StateError(f"{path} must be one of {', '.join(choices)}; got {v!r}")
    return v


def _flag(path: str, v) -> bool:
    if not isinstance(v, bool):
        raise StateError(f"{path} must be true or false; got {v!r}")
    return v


def _int(path: str, v, lo: int, hi: int) -> int:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or float(v) != int(v) \
            or not lo <= int(v) <= hi:
        raise StateError(f"{path} must be an integer in [{lo}, {hi}]; got {v!r}")
    return int(v)


def _fields(path: str, d, allowed: set[str]) -> Mapping:
    if not isinstance(d, Mapping):
        raise StateError(f"{path} must be an object; got {d!r}")
    extra = sorted(set(d) - allowed)
    if extra:
        raise StateError(f"{path} has unknown field {extra[0]!r}; allowed: {', '.join(sorted(allowed))}")
    return d


@dataclass(frozen=True)
class LabLight:
    """One light as the lecture names it, in world space (y up).

    ``position`` is the point light's or spot's position, or for a directional light
    the direction toward the light; ``direction`` is the spot's axis.
    """

    kind: str = "directional"
    position: tuple[float, float, float] = (1.0, 1.0, 2.0)
    direction: tuple[float, float, float] = (0.0, 0.0, -1.0)
    ambient: tuple[float, float, float] = (0.0, 0.0, 0.0)
    diffuse: tuple[float, float, float] = (1.0, 1.0, 1.0)
    specular: tuple[float, float, float] = (1.0, 1.0, 1.0)
    attenuation: tuple[float, float, float] = (1.0, 0.0, 0.0)   # k0, k1, k2
    cutoff: float = 30.0
    exponent: float = 0.0

    @classmethod
    def from_dict(cls, d, path: str = "light") -> LabLight:
        d = _fields(path, d, set(cls.__dataclass_fields__))
        kw = {}
        if "kind" in d:
            kw["kind"] = _choice(f"{path}.kind", d["kind"], LIGHT_KINDS)
        for k in ("position", "direction"):
            if k in d:
                kw[k] = _vec(f"{path}.{k}", d[k], 3, -1e4, 1e4)
        for k in ("ambient", "diffuse", "specular"):
            if k in d:
                kw[k] = _vec(f"{path}.{k}", d[k], 3, 0.0, 1.0)
        if "attenuation" in d:
            kw["attenuation"] = _vec(f"{path}.attenuation", d["attenuation"], 3, 0.0, 1e4)
        if "cutoff" in d:
            kw["cutoff"] = _number(f"{path}.cutoff", d["cutoff"], 0.0, 90.0)
        if "exponent" in d:
            kw["exponent"] = _number(f"{path}.exponent", d["exponent"], 0.0, 128.0)
        light = cls(**kw)
        if light.kind == "directional" and not any(f32(light.position)):
            raise StateError(f"{path}.position (toward the light) must not be (0, 0, 0)")
        if light.kind == "spot" and not any(f32(light.direction)):
            raise StateError(f"{path}.direction (the spot's axis) must not be (0, 0, 0)")
        if light.kind != "directional" and not any(light.attenuation):
            raise StateError(f"{path}.attenuation (k0, k1, k2) must not all be 0 for a {light.kind} light")
        return light

    def core(self):
        """The phong.Light, built as ``phong render --light`` builds it (commands.render.parse_light)."""
        return _core(self)

    def _core(self):
        from phong.lighting import Light

        kw = dict(ambient=f32(self.ambient), diffuse=f32(self.diffuse), specular=f32(self.specular))
        if self.kind == "directional":
            return Light.directional(f32(self.position), (1.0, 1.0, 1.0), **kw)
        if self.kind == "point":
            return Light.point(f32(self.position), (1.0, 1.0, 1.0), f32(self.attenuation), **kw)
        return Light.spot(f32(self.position), f32(self.direction), f32(self.cutoff), f32(self.exponent),
                          (1.0, 1.0, 1.0), f32(self.attenuation), **kw)

    def spec(self) -> str:
        """This light as a ``phong render --light`` spec, every number exact."""
        def v(t):
            return ",".join(repr(float(x)) for x in t)

        colours = (f":ambient={v(f32(self.ambient))}:diffuse={v(f32(self.diffuse))}"
                   f":specular={v(f32(self.specular))}")
        if self.kind == "directional":
            return f"directional:dir={v(f32(self.position))}{colours}"
        s = f"{self.kind}:pos={v(f32(self.position))}:att={v(f32(self.attenuation))}"
        if self.kind == "spot":
            s += f":dir={v(f32(self.direction))}:cutoff={f32(self.cutoff)!r}:exponent={f32(self.exponent)!r}"
        return s + colours


@dataclass(frozen=True)
class LabMaterial:
    """glMaterial's k_a, k_d (with alpha), k_s, e_m and shininess m."""

    ambient: tuple[float, float, float] = (0.16000000000000003, 0.06, 0.04000000000000001)
    diffuse: tuple[float, float, float] = (0.8, 0.3, 0.2)
    alpha: float = 1.0
    specular: tuple[float, float, float] = (0.5, 0.5, 0.5)
    emission: tuple[float, float, float] = (0.0, 0.0, 0.0)
    shininess: float = 32.0

    @classmethod
    def from_dict(cls, d, path: str = "material") -> LabMaterial:
        d = _fields(path, d, set(cls.__dataclass_fields__))
        kw = {k: _vec(f"{path}.{k}", d[k], 3, 0.0, 1.0)
              for k in ("ambient", "diffuse", "specular", "emission") if k in d}
        if "alpha" in d:
            kw["alpha"] = _number(f"{path}.alpha", d["alpha"], 0.0, 1.0)
        if "shininess" in d:
            kw["shininess"] = _number(f"{path}.shininess", d["shininess"], 0.0, 128.0)
        return cls(**kw)

    def core(self):
        """The phong.Material, as ``phong render`` builds it from --color/--ambient/..."""
        return _core(self)

    def _core(self):
        from phong.lighting import Material

        return Material(ambient=f32(self.ambient), diffuse=f32((*self.diffuse, self.alpha)),
                        specular=f32(self.specular), emission=f32(self.emission),
                        shininess=f32(self.shininess))


@dataclass(frozen=True)
class LabLightModel:
    """glLightModel: global ambient, local viewer, two-sided, separate specular; Blinn or Phong R·V."""

    ambient: tuple[float, float, float] = (0.2, 0.2, 0.2)
    local_viewer: bool = False
    two_side: bool = False
    separate_specular: bool = False
    specular_model: str = "blinn"

    @classmethod
    def from_dict(cls, d, path: str = "light_model") -> LabLightModel:
        d = _fields(path, d, set(cls.__dataclass_fields__))
        kw = {}
        if "ambient" in d:
            kw["ambient"] = _vec(f"{path}.ambient", d["ambient"], 3, 0.0, 1.0)
        for k in ("local_viewer", "two_side", "separate_specular"):
            if k in d:
                kw[k] = _flag(f"{path}.{k}", d[k])
        if "specular_model" in d:
            kw["specular_model"] = _choice(f"{path}.specular_model", d["specular_model"], SPECULAR_MODELS)
        return cls(**kw)

    def core(self):
        """The phong.LightModel."""
        return _core(self)

    def _core(self):
        from phong.lighting import LightModel

        return LightModel(ambient=f32(self.ambient), local_viewer=self.local_viewer, two_side=self.two_side,
                          separate_specular=self.separate_specular, specular_model=self.specular_model)


@dataclass(frozen=True)
class LabCamera:
    """An orbit around the mesh's centre: azimuth about +y from +z toward +x, elevation, and
    distance as a multiple of the framing distance ``phong render`` chooses; fov vertical."""

    azimuth: float = 0.0
    elevation: float = 19.290046219188735   # atan(0.35): phong render's framing direction
    distance: float = 1.0
    fov: float = 40.0

    @classmethod
    def from_dict(cls, d, path: str = "camera") -> LabCamera:
        d = _fields(path, d, set(cls.__dataclass_fields__))
        kw = {}
        if "azimuth" in d:
            kw["azimuth"] = _number(f"{path}.azimuth", d["azimuth"], -360.0, 360.0)
        if "elevation" in d:
            kw["elevation"] = _number(f"{path}.elevation", d["elevation"], -89.0, 89.0)
        if "distance" in d:
            kw["distance"] = _number(f"{path}.distance", d["distance"], 0.2, 10.0)
        if "fov" in d:
            kw["fov"] = _number(f"{path}.fov", d["fov"], 1.0, 170.0)
        return cls(**kw)


@dataclass(frozen=True)
class LabMesh:
    """A primitive with its detail, or a mesh file (``source="file"``, ``file`` its id)."""

    source: str = "sphere"
    detail: int | None = None
    file: str | None = None

    @classmethod
    def from_dict(cls, d, path: str = "mesh") -> LabMesh:
        d = _fields(path, d, {"source", "detail", "file"})
        source = _choice(f"{path}.source", d.get("source", "sphere"), (*PRIMITIVES, "file"))
        if source == "file":
            f = d.get("file")
            if not isinstance(f, str) or not f:
                raise StateError(f"{path}.file must name an uploaded or given mesh; got {f!r}")
            return cls("file", None, f)
        detail = d.get("detail")
        if detail is not None:
            lo, hi = DETAIL_RANGE[source]
            detail = _int(f"{path}.detail", detail, lo, hi)
            if source == "cube":
                detail = None
        return cls(source, detail, None)


@dataclass(frozen=True)
class LabState:
    """Everything the lab shows. JSON: :meth:`to_dict` / :meth:`from_dict` (errors name the field)."""

    mesh: LabMesh = field(default_factory=LabMesh)
    lights: tuple[LabLight, ...] = (LabLight(),)
    material: LabMaterial = field(default_factory=LabMaterial)
    back_material: LabMaterial | None = None
    light_model: LabLightModel = field(default_factory=LabLightModel)
    shading: str = "phong"
    normals: str = "angle"
    cull: str = "none"
    camera: LabCamera = field(default_factory=LabCamera)
    size: tuple[int, int] = (512, 512)
    background: tuple[float, float, float] = (0.08, 0.08, 0.1)

    @classmethod
    def from_dict(cls, d) -> LabState:
        d = _fields("state", d, set(cls.__dataclass_fields__) | {"version"})
        kw = {}
        if "mesh" in d:
            kw["mesh"] = LabMesh.from_dict(d["mesh"])
        if "lights" in d:
            lights = d["lights"]
            if not isinstance(lights, (list, tuple)) or len(lights) > MAX_LIGHTS:
                raise StateError(f"lights must be a list of 0 to {MAX_LIGHTS} lights; got "
                                 f"{len(lights) if isinstance(lights, (list, tuple)) else lights!r}")
            kw["lights"] = tuple(LabLight.from_dict(x, f"lights[{i}]") for i, x in enumerate(lights))
        if "material" in d:
            kw["material"] = LabMaterial.from_dict(d["material"])
        if d.get("back_material") is not None:
            kw["back_material"] = LabMaterial.from_dict(d["back_material"], "back_material")
        if "light_model" in d:
            kw["light_model"] = LabLightModel.from_dict(d["light_model"])
        if "shading" in d:
            kw["shading"] = _choice("shading", d["shading"], SHADINGS)
        if "normals" in d:
            kw["normals"] = _choice("normals", d["normals"], NORMALS)
        if "cull" in d:
            kw["cull"] = _choice("cull", d["cull"], CULLS)
        if "camera" in d:
            kw["camera"] = LabCamera.from_dict(d["camera"])
        if "size" in d:
            s = d["size"]
            if not isinstance(s, (list, tuple)) or len(s) != 2:
                raise StateError(f"size must be [width, height], each in [16, {MAX_SIZE}]; got {s!r}")
            kw["size"] = (_int("size[0]", s[0], 16, MAX_SIZE), _int("size[1]", s[1], 16, MAX_SIZE))
        if "background" in d:
            kw["background"] = _vec("background", d["background"], 3, 0.0, 1.0)
        return cls(**kw)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["version"] = 1

        def lists(x):
            if isinstance(x, dict):
                return {k: lists(v) for k, v in x.items()}
            if isinstance(x, (list, tuple)):
                return [lists(v) for v in x]
            return x

        return lists(d)

    def replace(self, **kw) -> LabState:
        return replace(self, **kw)

    # -- onto the core ---------------------------------------------------------

    def eye(self, mesh) -> tuple[float, float, float]:
        """The camera position: the orbit around the mesh's bounding-box centre, at ``distance``
        times ``phong render``'s framing distance."""
        import numpy as np

        lo, hi = mesh.bounds
        centre = (lo + hi) / 2
        radius = max(float(np.linalg.norm(hi - lo)) / 2, 1e-6)
        w, h = self.size
        half = math.radians(self.camera.fov) / 2 * min(1.0, w / h)
        dist = radius / math.sin(half) * 1.05 * self.camera.distance
        az, el = math.radians(self.camera.azimuth), math.radians(self.camera.elevation)
        d = (math.cos(el) * math.sin(az), math.sin(el), math.cos(el) * math.cos(az))
        return tuple(float(centre[i] + dist * d[i]) for i in range(3))

    def camera_for(self, mesh):
        """The phong Camera: ``phong render``'s framing (auto_camera) from this state's eye."""
        from phong.scene import auto_camera

        w, h = self.size
        return auto_camera(mesh, w, h, self.camera.fov, self.eye(mesh), None)

    def materials(self):
        """The front and back phong Materials the lab lights with (back None without a back
        material): the states' own, except under two-sided lighting with one side's
        shininess 0 and the other's not. There GL (Mesa, and phong.gl after it: its
        ``_mesa_shininess``) leaves its zero-shininess shortcut and evaluates that side's
        (n·h)^0 as exp2(0·log2(n·h)), 0 where n·h ≤ 0, where the core's 0^0 is 1
        (docs/GL-SEMANTICS.md §1, §6); the lab lights that side with the tiny exponent
        phong.gl stands in for it, which gives GL's numbers (docs/LAB.md)."""
        front = self.material.core()
        if self.back_material is None:
            return front, None
        back = self.back_material.core()
        if self.light_model.two_side and (front.shininess == 0) != (back.shininess == 0):
            from phong.gl._context import _TINY_SHININESS
            from phong.lighting import Material

            def general(m):
                if m.shininess != 0:
                    return m
                return Material(ambient=m.ambient, diffuse=m.diffuse, specular=m.specular,
                                emission=m.emission, shininess=_TINY_SHININESS)

            front, back = general(front), general(back)
        return front, back

    def scene(self, mesh, camera=None):
        """The ``phong render`` scene of this state for ``mesh`` (phong.scene.MeshScene);
        ``camera``: this state's :meth:`camera_for` ``mesh``, if already made. Its
        material is the front one of :meth:`materials`."""
        from phong.scene import MeshScene

        w, h = self.size
        camera = self.camera_for(mesh) if camera is None else camera
        return MeshScene(w, h, mesh, tuple(lt.core() for lt in self.lights), self.materials()[0],
                     self.light_model.core(), camera, self.shading, (*self.background, 1.0),
                     self.cull, self.normals)

    def render_argv(self, mesh, mesh_arg: str) -> list[str]:
        """``phong render`` arguments giving this state's image (``mesh_arg``: the primitive or
        file). A back material has no ``phong render`` option: the state must have none."""
        if self.back_material is not None:
            raise StateError("back_material has no phong render option; set it to null")

        def v(t):
            return ",".join(repr(float(x)) for x in t)

        m, lm, w = self.material.core(), self.light_model, self.size
        argv = [mesh_arg, "--shading", self.shading, "--size", f"{w[0]}x{w[1]}",
                "--color", v(m.diffuse), "--ambient", v(m.ambient[:3]),
                "--specular", v(m.specular[:3]), "--emission", v(m.emission[:3]),
                "--shininess", repr(m.shininess), "--specular-model", lm.specular_model,
                "--global-ambient", v(f32(lm.ambient)), "--normals", self.normals, "--cull", self.cull,
                "--eye", v(self.eye(mesh)), "--fov", repr(self.camera.fov),
                "--background", v((*self.background, 1.0))]
        if self.mesh.detail is not None:
            argv += ["--detail", str(self.mesh.detail)]
        for flag, on in (("--local-viewer", lm.local_viewer), ("--two-side", lm.two_side),
                         ("--separate-specular", lm.separate_specular)):
            if on:
                argv.append(flag)
        for lt in self.lights:
            argv += ["--light", lt.spec()]
        if not self.lights:  # phong render's default light would be added: one that adds +0.0
            argv += ["--light", "directional:dir=0,0,1:ambient=0,0,0:diffuse=0,0,0:specular=0,0,0"]
        return argv


def defaults() -> dict:
    """What the front end fills a partial state in with: the default state, light and material."""
    return {"state": LabState().to_dict(), "light": asdict(LabLight()),
            "material": asdict(LabMaterial())}
