"""The lab as a Jupyter widget: an anywidget on the page's own front-end code (static/lab.js).

The front end sends the same messages as over the page's websocket (state, explain, code,
upload) through the widget's comm; images come back as binary buffers. ``state`` is a
synced trait: read it to see what the controls show, assign it to move them.
"""

from __future__ import annotations

import tempfile
import zlib
from pathlib import Path

import anywidget
import traitlets

from phong.lab.session import MESH_SUFFIXES, MeshStore, Session
from phong.lab.state import PRIMITIVES, LabMesh, LabState, StateError, defaults

_STATIC = Path(__file__).with_name("static")


def _as_dict(x):
    """A state part given as a lab dataclass, a core Light/Material or a dict, as a dict."""
    from dataclasses import asdict, is_dataclass

    from phong.lighting import Light, Material

    if isinstance(x, Material):
        return {"ambient": list(x.ambient[:3]), "diffuse": list(x.diffuse[:3]), "alpha": float(x.diffuse[3]),
                "specular": list(x.specular[:3]), "emission": list(x.emission[:3]),
                "shininess": float(x.shininess)}
    if isinstance(x, Light):
        kind = "directional" if x.is_directional else ("point" if x.spot_cutoff == 180.0 else "spot")
        p = x.position[:3] if x.is_directional else x.position[:3] / x.position[3]
        return {"kind": kind, "position": [float(v) for v in p],
                "direction": [float(v) for v in x.spot_direction],
                "ambient": list(map(float, x.ambient[:3])), "diffuse": list(map(float, x.diffuse[:3])),
                "specular": list(map(float, x.specular[:3])),
                "attenuation": [x.constant_attenuation, x.linear_attenuation, x.quadratic_attenuation],
                "cutoff": min(x.spot_cutoff, 90.0), "exponent": x.spot_exponent}
    if is_dataclass(x):
        return asdict(x)
    return x


class LabWidget(anywidget.AnyWidget):
    """The lighting lab in a notebook. ``state`` (dict, synced) is the lab's LabState as JSON."""

    _esm = _STATIC / "lab.js"
    _css = _STATIC / "lab.css"
    state = traitlets.Dict().tag(sync=True)
    meshes = traitlets.List().tag(sync=True)
    defaults = traitlets.Dict(defaults()).tag(sync=True)

    def __init__(self, state: LabState | None = None, meshes: MeshStore | None = None, **kw) -> None:
        self._store = meshes or MeshStore()
        self._session = Session(self._store)
        self._dir = Path(tempfile.mkdtemp(prefix="phong-lab-widget-"))
        super().__init__(state=(state or LabState()).to_dict(), meshes=self._mesh_list(), **kw)
        self.on_msg(self._on_msg)

    @classmethod
    def create(cls, mesh=None, lights=None, material=None, **fields) -> LabWidget:
        """A widget on ``mesh`` (a primitive name, a mesh file path or a phong Mesh)."""
        store = MeshStore()
        d = {k: _as_dict(v) for k, v in fields.items()}
        if mesh is None or isinstance(mesh, str) and mesh in PRIMITIVES:
            d["mesh"] = {"source": mesh or "sphere"}
        else:
            from phong.mesh import Mesh

            if isinstance(mesh, Mesh):
                f = store.add_file(Path(mesh.name or "mesh"), mesh.name or "mesh", mesh)
            else:
                f = store.add_file(mesh)
            d["mesh"] = {"source": "file", "file": f.id}
        if lights is not None:
            d["lights"] = [_as_dict(lt) for lt in lights]
        if material is not None:
            d["material"] = _as_dict(material)
        return cls(LabState.from_dict(d), store)

    def _mesh_list(self) -> list[dict]:
        with self._store._lock:
            return [{"id": f.id, "name": f.name} for f, _ in self._store._files.values()]

    @traitlets.validate("state")
    def _valid(self, proposal):
        return LabState.from_dict(proposal["value"]).to_dict()

    @property
    def lab_state(self) -> LabState:
        return LabState.from_dict(self.state)

    def frame(self, terms: bool = False):
        """The phong Frame of the current state (what the widget shows)."""
        return self._session.frame(self.lab_state, terms=terms)

    def explain(self, x: int, y: int) -> dict:
        """``phong explain`` of pixel (x, y) of the current state (dict and table)."""
        return self._session.explain(self.lab_state, x, y)

    def code(self) -> dict:
        """The current state as a PyOpenGL program and a phong snippet."""
        return self._session.code(self.lab_state)

    def save_scene(self, path) -> list[Path]:
        """Write the current state as a scene file (.toml or .json; docs/LAB.md) and, when
        the mesh is a file, a copy of it beside the scene under the name the scene gives it;
        returns the paths written."""
        import shutil

        path = Path(path)
        saved = self._session.scene(self.lab_state, path.suffix.lower() if path.suffix.lower() == ".json"
                                    else ".toml")
        path.write_text(saved["text"])
        written = [path]
        if saved["mesh"] is not None:
            src = self._store.file(saved["mesh"]["id"]).path
            dst = path.with_name(saved["mesh"]["name"])
            if not src.is_file():
                raise ValueError(f"the mesh {saved['mesh']['name']!r} was given as a phong Mesh, not a "
                                 f"file: save it as {dst} yourself")
            if src.resolve() != dst.resolve():
                shutil.copyfile(src, dst)
            written.append(dst)
        return written

    def load_scene(self, path) -> list[str]:
        """Show a scene file (its mesh files relative to it); returns the warnings about what
        the lab cannot show (SceneError for what it cannot show at all)."""
        from phong.lab.scenefile import load_scene_file

        def add(p: Path):
            f = self._store.add_file(p)
            return f.id, self._store.get(LabMesh("file", None, f.id))

        state, warnings = load_scene_file(path, add)
        self.meshes = self._mesh_list()
        self.state = state.to_dict()
        return warnings

    def _on_msg(self, _widget, msg: dict, buffers) -> None:
        kind, rid = msg.get("type"), msg.get("id")
        try:
            if kind == "state":
                state = LabState.from_dict(msg.get("state"))
                images = self._session.image(state, bool(msg.get("terms")))
                for name in ("ambient", "diffuse", "specular", "emission", "color"):
                    if name in images:
                        img = images[name]
                        self.send({"type": "image", "kind": name, "seq": msg.get("seq", 0),
                                   "width": img.shape[1], "height": img.shape[0], "zlib": True},
                                  [zlib.compress(img.tobytes(), 1)])
                return
            if kind == "upload":
                name = Path(str(msg.get("name", ""))).name
                if Path(name).suffix.lower() not in MESH_SUFFIXES:
                    raise StateError(f"name must be a mesh file ending in {', '.join(MESH_SUFFIXES)}; "
                                     f"got {name!r}")
                path = self._dir / name
                path.write_bytes(bytes(buffers[0]))
                f = self._store.add_file(path, name)
                self.meshes = self._mesh_list()
                result = {"id": f.id, "name": f.name}
            elif kind == "load_scene":
                from phong.lab.scenefile import MAX_SCENE_BYTES

                name = Path(str(msg.get("name", ""))).name
                data = bytes(buffers[0]) if buffers else b""
                if len(data) > MAX_SCENE_BYTES:
                    raise StateError(f"the scene file is {len(data)} bytes; the limit is {MAX_SCENE_BYTES}")
                result = self._session.load_scene(data, name)
                result["meshes"] = self._mesh_list()
            else:
                state = LabState.from_dict(msg.get("state"))
                if kind == "explain":
                    result = self._session.explain(state, msg.get("x"), msg.get("y"))
                elif kind == "code":
                    result = self._session.code(state)
                elif kind == "scene":
                    result = self._session.scene(state)
                else:
                    raise StateError("type must be one of state, explain, code, scene, upload, "
                                     f"load_scene; got {kind!r}")
        except (StateError, ValueError) as e:
            self.send({"type": "error", "id": rid, "seq": msg.get("seq"), "error": str(e)})
            return
        self.send({"type": kind, "id": rid, "result": result})


__all__ = ["LabWidget", "LabMesh"]
