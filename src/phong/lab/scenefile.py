"""The lab's state as a phong scene file (docs/SCENE.md) and back.

:func:`to_scene` writes every rendered quantity of a :class:`LabState` into a
:class:`phong.scene.Scene` that ``phong render scene.toml`` draws bit for bit as the lab
does: the lab's numbers as given (``gl_rules = true`` makes the scene round them to
float32 as GL, and the lab, do), the camera's ``eye`` exactly as the lab computed it
(with the lab's orbit beside it: ``azimuth``, ``elevation``, ``distance_factor``), the
back material, and ``default_lights = false`` for a state without lights.
:func:`from_scene` reads a scene back: a scene the lab wrote gives the same state (up to
the fields a light's kind does not use: :func:`canonical`); what a scene holds that the
lab cannot show is an error (several objects, an image larger than the lab's) or a
warning naming the key (transforms, textures, an orthographic camera, ...), never
dropped silently.
"""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Callable
from pathlib import Path

from phong.lab.state import (
    LabCamera,
    LabLight,
    LabLightModel,
    LabMaterial,
    LabMesh,
    LabState,
    StateError,
)

MAX_SCENE_BYTES = 1 << 20  # a scene file is text: 1 MiB is far more than 8 lights need


def canonical(state: LabState) -> LabState:
    """``state`` with the light fields its kind does not use at their defaults (a scene's
    light has no such fields): what :func:`from_scene` of :func:`to_scene` gives back."""
    d = LabLight()
    lights = []
    for lt in state.lights:
        kw = {}
        if lt.kind == "directional":
            kw = dict(direction=d.direction, attenuation=d.attenuation, cutoff=d.cutoff,
                      exponent=d.exponent)
        elif lt.kind == "point":
            kw = dict(direction=d.direction, cutoff=d.cutoff, exponent=d.exponent)
        lights.append(dataclasses.replace(lt, **kw))
    return dataclasses.replace(state, lights=tuple(lights))


def _material(m: LabMaterial):
    from phong.scene import MaterialSpec

    return MaterialSpec(ambient=m.ambient, diffuse=(*m.diffuse, m.alpha), specular=m.specular,
                        emission=m.emission, shininess=m.shininess)


def _light(lt: LabLight):
    from phong.scene import LightSpec

    colours = dict(ambient=lt.ambient, diffuse=lt.diffuse, specular=lt.specular)
    if lt.kind == "directional":
        return LightSpec("directional", direction=lt.position, **colours)
    if lt.kind == "point":
        return LightSpec("point", position=lt.position, attenuation=lt.attenuation, **colours)
    return LightSpec("spot", position=lt.position, direction=lt.direction,
                     attenuation=lt.attenuation, cutoff=lt.cutoff, exponent=lt.exponent, **colours)


def to_scene(state: LabState, mesh, mesh_ref: str):
    """The phong Scene of ``state`` drawn on ``mesh`` (the phong Mesh the lab renders);
    ``mesh_ref``: what the file names as the object's mesh (the primitive, or the mesh
    file's path relative to where the scene file goes)."""
    from phong.scene import CameraSpec, LightModelSpec, Object, Scene

    cam = state.camera
    obj = Object(mesh=mesh_ref, detail=state.mesh.detail, material=_material(state.material),
                 back_material=None if state.back_material is None else _material(state.back_material))
    lm = state.light_model
    return Scene(
        objects=[obj], lights=[_light(lt) for lt in state.lights],
        light_model=LightModelSpec(ambient=(*lm.ambient, 1.0), local_viewer=lm.local_viewer,
                                   two_side=lm.two_side, separate_specular=lm.separate_specular,
                                   specular_model=lm.specular_model),
        camera=CameraSpec(fov=cam.fov, eye=state.eye(mesh), azimuth=cam.azimuth,
                          elevation=cam.elevation, distance_factor=cam.distance),
        shading=state.shading, width=state.size[0], height=state.size[1],
        background=(*state.background, 1.0), cull=state.cull, normals=state.normals,
        default_lights=bool(state.lights), gl_rules=True)


def scene_text(scene, suffix: str = ".toml") -> str:
    """The scene file's text (TOML, or JSON for ``.json``), as Scene.save writes it."""
    d = scene.to_dict()
    if suffix == ".json":
        return json.dumps(d, indent=2) + "\n"
    import tomli_w

    return tomli_w.dumps(d)


def mesh_file_name(name: str) -> str:
    """The file name a saved scene gives an uploaded mesh: its own name, made safe."""
    keep = "".join(c if c.isalnum() or c in "._-" else "_" for c in Path(name).name)
    return keep.lstrip(".") or "mesh.obj"


def parse_scene_text(data: bytes, name: str):
    """A validated Scene from a scene file's bytes (TOML, or JSON for ``name`` ending .json);
    SceneError naming ``name``, the line (syntax) or the key path (schema)."""
    from phong.scene import Scene, SceneError

    try:
        text = data.decode("utf-8")
        if name.lower().endswith(".json"):
            d = json.loads(text)
        else:
            try:
                import tomllib
            except ModuleNotFoundError:  # Python 3.10
                import tomli as tomllib
            d = tomllib.loads(text)
    except (ValueError, UnicodeDecodeError) as e:
        kind = "JSON" if name.lower().endswith(".json") else "TOML"
        raise SceneError(f"{name}: not valid {kind}: {e}") from None
    if not isinstance(d, dict):
        raise SceneError(f"{name}: a scene file is a table of keys; got {type(d).__name__}")
    if "objects" not in d and isinstance(d.get("mesh"), dict):
        raise SceneError(f"{name}: this is a saved lab state (JSON), not a scene file: load it "
                         "with Load state")
    return Scene.from_dict(d, name)


def from_scene(scene, find_mesh: Callable[[str], tuple[str, object]], source: str = "scene"):
    """(LabState, warnings) of a Scene. ``find_mesh(path)`` gives (file id, phong Mesh) of
    the object's mesh file (resolved by the caller: relative to the scene file, or among
    the uploads) or raises StateError. SceneError for what the lab cannot show at all."""
    from phong.scene import PRIMITIVES, SceneError

    warnings: list[str] = []

    def fail(where: str, msg: str):
        raise SceneError(f"{source}: {where}: {msg}")

    def named(e: StateError, where_from: str | None = None, where_to: str | None = None):
        """The lab's own error (it names the key already) as the file's SceneError."""
        msg = str(e) if where_from is None else str(e).replace(where_from, where_to, 1)
        raise SceneError(f"{source}: {msg}") from None

    if len(scene.objects) != 1:
        fail("objects", f"the lab shows one object; the file has {len(scene.objects)} "
                        "(render it with phong render)")
    obj = scene.objects[0]
    o = "objects[0]"
    # -- the mesh
    if obj.mesh in PRIMITIVES:
        try:
            lab_mesh = LabMesh.from_dict({"source": obj.mesh, "detail": obj.detail}, "mesh")
        except StateError as e:
            named(e, "mesh", o)
        from phong.scene import primitive

        mesh = primitive(lab_mesh.source, lab_mesh.detail)
        file_material = None
    else:
        try:
            file_id, mesh = find_mesh(obj.mesh)
        except StateError as e:
            fail(f"{o}.mesh", str(e))
        lab_mesh = LabMesh("file", None, file_id)
        file_material = mesh.material
        if obj.detail is not None:
            warnings.append(f"{o}.detail: a mesh file has no detail; ignored")
    for key in ("translate", "rotate", "scale", "matrix"):
        if getattr(obj, key) is not None:
            warnings.append(f"{o}.{key}: the lab draws the mesh untransformed; ignored")
    if obj.weld or obj.crease is not None:
        warnings.append(f"{o}.weld/crease: the lab draws the mesh's own vertices; ignored")
    if isinstance(obj.texture, str):
        warnings.append(f"{o}.texture: the lab draws the mesh's own texture only; {obj.texture!r} ignored")
    # -- materials (the precedence rule of the scene file)
    front = obj.material.apply(file_material)

    def lab_material(m, where):
        try:
            return LabMaterial.from_dict({
                "ambient": [float(x) for x in m.ambient[:3]],
                "diffuse": [float(x) for x in m.diffuse[:3]], "alpha": float(m.diffuse[3]),
                "specular": [float(x) for x in m.specular[:3]],
                "emission": [float(x) for x in m.emission[:3]], "shininess": float(m.shininess)},
                where)
        except StateError as e:
            named(e)

    material = lab_material(front, f"{o}.material")
    back = None if obj.back_material is None else lab_material(obj.back_material.apply(front),
                                                                 f"{o}.back_material")
    # -- lights
    if len(scene.lights) > 8:
        fail("lights", f"the lab (GL) has 8 lights; the file has {len(scene.lights)}")
    lights = []
    for i, lt in enumerate(scene.lights):
        c3 = None if lt.color is None else lt.color[:3]
        d = {"kind": lt.type, "ambient": (lt.ambient or (0.0, 0.0, 0.0))[:3],
             "diffuse": (lt.diffuse or c3 or (1.0, 1.0, 1.0))[:3],
             "specular": (lt.specular or c3 or (1.0, 1.0, 1.0))[:3]}
        if lt.type == "directional":
            d["position"] = lt.direction or (1.0, 1.0, 2.0)
        else:
            d["position"] = lt.position or (2.0, 2.0, 2.0)
            d["attenuation"] = lt.attenuation or (1.0, 0.0, 0.0)
        if lt.type == "spot":
            d["direction"] = lt.direction or tuple(-p for p in d["position"])
            d["cutoff"] = 30.0 if lt.cutoff is None else lt.cutoff
            d["exponent"] = lt.exponent or 0.0
        try:
            lab = LabLight.from_dict(d, f"lights[{i}]")
        except StateError as e:
            if lt.type == "directional":
                named(e, f"lights[{i}].position", f"lights[{i}].direction")
            named(e)
        lights.append(lab)
    if not scene.lights and scene.default_lights:
        path = scene.resolve(obj.mesh)
        if path.lower().endswith((".gltf", ".glb")):
            warnings.append("lights: the lab does not read a glTF's lights; it shows phong "
                            "render's default light, directional from (1, 1, 2)")
        lights.append(LabLight())
    # -- the light model
    lm = scene.light_model
    try:
        model = LabLightModel.from_dict({
            "ambient": [float(x) for x in lm.ambient[:3]], "local_viewer": lm.local_viewer,
            "two_side": lm.two_side, "separate_specular": lm.separate_specular,
            "specular_model": lm.specular_model}, "light_model")
    except StateError as e:
        named(e)
    # -- image
    w, h = scene.width, scene.height
    if not (16 <= w <= 1024 and 16 <= h <= 1024):
        fail("size", f"the lab shows images of 16 to 1024 pixels a side; the file has [{w}, {h}]")
    if scene.antialias != 1:
        warnings.append(f"antialias: the lab draws without antialiasing; {scene.antialias} ignored")
    if scene.transparent:
        warnings.append("transparent: the lab shows an opaque image; ignored")
    base = LabState(mesh=lab_mesh, lights=tuple(lights), material=material, back_material=back,
                    light_model=model, shading=scene.shading, normals=scene.normals,
                    cull=scene.cull, size=(w, h), background=tuple(scene.background[:3]))
    camera, exact = _camera(scene, base, mesh, warnings)
    state = dataclasses.replace(base, camera=camera)
    if not scene.gl_rules or not exact:
        why = "gl_rules is not true" if not scene.gl_rules else "the camera is not the lab's orbit"
        warnings.append(f"{why}: the lab's image can differ from phong render's of this file in "
                        "the last bits (a scene saved from the lab renders the same bit for bit)")
    return state, warnings


def _camera(scene, base: LabState, mesh, warnings: list[str]):
    """The lab's orbit camera of the scene's camera, and whether it gives the same eye."""
    import numpy as np

    from phong.camera import fit_view

    c = scene.camera
    if c.projection != "perspective":
        warnings.append("camera.projection: the lab shows a perspective view; orthographic ignored")
    if tuple(c.up) != (0.0, 1.0, 0.0):
        warnings.append("camera.up: the lab's up is +y; ignored")
    lo, hi = mesh.bounds
    centre = (lo + hi) / 2
    if c.target is not None and not np.array_equal(np.asarray(c.target, dtype=np.float64), centre):
        warnings.append("camera.target: the lab orbits the mesh's centre; ignored")
    fov = c.fov
    if c.eye is not None:
        # the lab's own orbit, written beside the eye: taken when it gives the same eye
        try:
            lab = LabCamera.from_dict({"azimuth": c.azimuth, "elevation": c.elevation,
                                       "distance": c.distance_factor or 1.0, "fov": fov})
            if dataclasses.replace(base, camera=lab).eye(mesh) == tuple(float(x) for x in c.eye):
                return lab, True
        except StateError:
            pass
        eye = np.asarray(c.eye, dtype=np.float64)
    else:
        view = fit_view(mesh, width=base.size[0], height=base.size[1], fovy=fov,
                        azimuth=c.azimuth, elevation=c.elevation, distance=c.distance,
                        target=c.target, up=c.up, margin=1.05 * (c.distance_factor or 1.0))
        eye = np.linalg.inv(view["view"])[:3, 3]
    d = eye - centre
    dist = float(np.linalg.norm(d))
    if dist == 0.0:
        from phong.scene import SceneError

        raise SceneError("camera.eye: the eye is at the mesh's centre; the lab orbits it")
    az = math.degrees(math.atan2(d[0], d[2]))
    el = math.degrees(math.asin(max(-1.0, min(1.0, d[1] / dist))))
    if abs(el) > 89.0:
        warnings.append(f"camera.elevation: the lab's is within ±89°; {el:g} shown as ±89")
        el = math.copysign(89.0, el)
    unit = dataclasses.replace(base, camera=LabCamera(az, el, 1.0, fov)).eye(mesh)
    fitted = float(np.linalg.norm(np.asarray(unit) - centre))
    factor = dist / fitted
    if not 0.2 <= factor <= 10.0:
        warnings.append(f"camera: the eye is {factor:g} × the lab's framing distance away; the "
                        "lab's zoom is 0.2 to 10: clamped")
        factor = min(10.0, max(0.2, factor))
    return LabCamera(az, el, factor, fov), False


def load_scene_file(path: str | Path, add_mesh: Callable[[Path], tuple[str, object]]):
    """(LabState, warnings) of a scene file on disk; its mesh files (relative to it) are
    registered with ``add_mesh(path) -> (id, mesh)``."""
    from phong.scene import Scene

    scene = Scene.load(path)

    def find(name: str):
        p = Path(scene.resolve(name))
        if not p.is_file():
            raise StateError(f"mesh file {str(p)!r} not found")
        return add_mesh(p)

    return from_scene(scene, find, str(path))
