"""Rendering for the lab: the meshes it knows, and one client's renderer.

A :class:`Session` renders a :class:`~phong.lab.state.LabState` through the core
renderer exactly as ``phong render`` does (``LabState.scene``), explains a pixel with
:func:`phong.explain.explain`, and writes the state as code (:mod:`phong.lab.codegen`).
It is used by the web server (one per websocket) and by the Jupyter widget.
"""

from __future__ import annotations

import threading
import uuid
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from phong.frame import TERMS
from phong.lab.state import LabMesh, LabState, StateError

MESH_SUFFIXES = (".obj", ".ply", ".stl", ".glb", ".gltf", ".off")


@dataclass(frozen=True)
class MeshFile:
    """A mesh file the lab may render: its id, its path on disk and its display name."""

    id: str
    path: Path
    name: str


class MeshStore:
    """Primitives (built on first use) and mesh files (given on the command line or uploaded),
    shared read-only by every client; at most ``max_files`` files are kept (oldest dropped)."""

    def __init__(self, max_files: int = 16) -> None:
        self._lock = threading.Lock()
        self._primitives: dict[tuple, object] = {}
        self._files: OrderedDict[str, tuple[MeshFile, object]] = OrderedDict()
        self.max_files = max_files

    def add_file(self, path: str | Path, name: str | None = None, mesh=None) -> MeshFile:
        """Load (unless ``mesh`` is given) and register a mesh file; ValueError if unreadable."""
        from phong.assets import load

        path = Path(path)
        mesh = load(path) if mesh is None else mesh
        f = MeshFile(uuid.uuid4().hex[:12], path, name or path.name)
        with self._lock:
            self._files[f.id] = (f, mesh)
            while len(self._files) > self.max_files:
                self._files.popitem(last=False)
        return f

    def file(self, file_id: str) -> MeshFile:
        with self._lock:
            if file_id not in self._files:
                raise StateError(f"mesh.file must be the id of a given or uploaded mesh; got {file_id!r}")
            return self._files[file_id][0]

    def get(self, m: LabMesh):
        """The phong Mesh of a state's mesh (StateError for an unknown file id)."""
        if m.source == "file":
            self.file(m.file)
            with self._lock:
                return self._files[m.file][1]
        key = (m.source, m.detail)
        with self._lock:
            mesh = self._primitives.get(key)
        if mesh is None:
            from phong.scene import primitive

            mesh = primitive(m.source, m.detail)
            with self._lock:
                self._primitives[key] = mesh
        return mesh

    def find(self, name: str) -> MeshFile:
        """The latest given or uploaded mesh file a scene names (by its file name)."""
        from phong.lab.scenefile import mesh_file_name

        want = mesh_file_name(Path(name).name)
        with self._lock:
            found = [f for f, _ in self._files.values() if mesh_file_name(f.name) == want]
        if not found:
            raise StateError(f"{name!r} is not a mesh loaded in the lab: upload it (Mesh, or with "
                             "the scene in Load scene), then load the scene again")
        return found[-1]

    def mesh_arg(self, m: LabMesh) -> str:
        """What ``phong render`` takes for this mesh: the primitive's name or the file's path."""
        return str(self.file(m.file).path) if m.source == "file" else m.source


def companion_notes(path: Path, name: str) -> list[str]:
    """What a saved scene's mesh file needs beside it that the lab does not save: an OBJ's
    MTL (and its textures), a .gltf's buffers and images."""
    suffix = path.suffix.lower()
    try:
        head = path.read_bytes()[:1 << 20] if suffix in (".obj", ".gltf") else b""
    except OSError:
        return []
    if suffix == ".obj" and b"mtllib" in head:
        return [f"{name} names an MTL file (mtllib): copy it and its textures beside the scene "
                "for phong render to use them (the lab draws with its own material)"]
    if suffix == ".gltf" and b'"uri"' in head:
        return [f"{name} refers to other files (buffers, images): copy them beside the scene"]
    return []


class Session:
    """One client's renderer: renders, explains and writes code for states, reusing buffers."""

    def __init__(self, meshes: MeshStore) -> None:
        self.meshes = meshes
        self._renderers: dict[tuple[int, int], object] = {}
        self._camera: tuple | None = None  # (mesh, size, camera state) -> Camera, the last one

    def frame(self, state: LabState, terms: bool = False):
        """The phong Frame of ``state`` (the same call as ``phong render``'s, plus a back material)."""
        from phong.pipeline import Renderer

        mesh = self.meshes.get(state.mesh)
        key = (state.mesh, state.size, state.camera)
        if self._camera is None or self._camera[0] != key or self._camera[1] is not mesh:
            self._camera = (key, mesh, state.camera_for(mesh))
        s = state.scene(mesh, self._camera[2])
        r = self._renderers.get(state.size)
        if r is None:
            self._renderers.clear()  # one size at a time per client
            r = self._renderers[state.size] = Renderer(s.width, s.height)
        back = state.materials()[1]
        return r.render(s.mesh, s.lights, s.material, camera=s.camera, shading=s.shading,
                        light_model=s.light_model, back_material=back, background=s.background,
                        cull=s.cull, normal_weights=s.normal_weights, terms=terms)

    def image(self, state: LabState, terms: bool = False) -> dict[str, np.ndarray]:
        """RGBA8 images (H, W, 4) of ``state``: "color", and with ``terms`` one per term."""
        f = self.frame(state, terms=terms)
        out = {"color": np.ascontiguousarray(f.rgba8)}
        if terms:
            for name in TERMS:
                out[name] = np.ascontiguousarray(f.term_rgba8(name))
        return out

    def explain(self, state: LabState, x: int, y: int) -> dict:
        """``phong explain``'s breakdown of pixel (x, y) (image coordinates): its dict and table."""
        from phong.explain import explain

        w, h = state.size
        for name, v, n in (("x", x, w), ("y", y, h)):
            if isinstance(v, bool) or not isinstance(v, int) or not 0 <= v < n:
                raise StateError(f"{name} must be an integer pixel in [0, {n - 1}]; got {v!r}")
        f = self.frame(state, terms=True)
        if not f.mask[y, x]:
            return {"x": x, "y": y, "background": True,
                    "table": f"pixel {x},{y} is background: no triangle covers it"}
        e = explain(f, x, y)
        return {"x": x, "y": y, "background": False, "explanation": e.to_dict(), "table": e.table()}

    def scene(self, state: LabState, suffix: str = ".toml") -> dict:
        """The state as a scene file (phong.lab.scenefile): its text, and the mesh file it
        names beside itself when the mesh is a file ({"id", "name"}, else None)."""
        from phong.lab.scenefile import mesh_file_name, scene_text, to_scene

        mesh = self.meshes.get(state.mesh)
        ref, extra, notes = state.mesh.source, None, []
        if state.mesh.source == "file":
            f = self.meshes.file(state.mesh.file)
            ref = mesh_file_name(f.name)
            extra = {"id": f.id, "name": ref}
            notes = companion_notes(f.path, ref)
        return {"text": scene_text(to_scene(state, mesh, ref), suffix),
                "filename": "phong-lab-scene" + suffix, "mesh": extra, "notes": notes}

    def load_scene(self, data: bytes, name: str) -> dict:
        """A scene file's bytes (uploaded) as {"state", "warnings"}; its mesh file must be
        loaded in the lab already (SceneError naming the file and key otherwise)."""
        from phong.lab.scenefile import from_scene, parse_scene_text

        scene = parse_scene_text(data, name)

        def find(ref: str):
            f = self.meshes.find(ref)
            return f.id, self.meshes.get(LabMesh("file", None, f.id))

        state, warnings = from_scene(scene, find, name)
        return {"state": state.to_dict(), "warnings": warnings}

    def code(self, state: LabState) -> dict:
        """The state as a PyOpenGL + GLUT program and as a phong snippet (phong.lab.codegen)."""
        from phong.lab import codegen

        mesh = self.meshes.get(state.mesh)
        return {"program": codegen.pyopengl_program(state, mesh),
                "snippet": codegen.phong_snippet(state, mesh, self.meshes.mesh_arg(state.mesh)),
                "exact": codegen.exactness(state),
                "render_argv": state.render_argv(mesh, self.meshes.mesh_arg(state.mesh))
                if state.back_material is None else None}
