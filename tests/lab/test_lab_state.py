"""The lab's state, its image, and its code, without a browser.

The lab's image must equal ``phong render`` of the same state, and ``phong run`` of the
generated PyOpenGL program, bit for bit: checked here over lights of every kind and the
light-model switches, with the real CLI (in-process) and phong.gl.
"""

import json

import numpy as np
import pytest
from PIL import Image

from phong.cli import main
from phong.lab.codegen import exactness
from phong.lab.session import MeshStore, Session
from phong.lab.state import LabState, StateError

LIGHTS = [
    {"kind": "point", "position": [2, 2, 2], "attenuation": [1, 0.1, 0.02], "diffuse": [1, 0.9, 0.8]},
    {"kind": "spot", "position": [0, 3, 1], "direction": [0, -1, -0.3], "cutoff": 25, "exponent": 8},
    {"kind": "directional", "position": [-1, 0.5, 1], "diffuse": [0.2, 0.3, 0.9],
     "ambient": [0.1, 0.05, 0.0], "specular": [0.7, 0.7, 1.0]},
]
BASE = {"lights": LIGHTS, "size": [96, 80], "material": {"shininess": 50, "emission": [0.05, 0, 0.1]},
        "camera": {"azimuth": 30, "elevation": 25, "distance": 1.2}}


@pytest.fixture(scope="module")
def session():
    return Session(MeshStore())


def state(**kw) -> LabState:
    d = json.loads(json.dumps(BASE))
    d.update(kw)
    return LabState.from_dict(d)


def png(path) -> np.ndarray:
    return np.asarray(Image.open(path).convert("RGBA"))


def test_state_round_trips_through_json():
    s = state(shading="gouraud", back_material={"diffuse": [0.1, 0.9, 0.1]},
              light_model={"two_side": True, "local_viewer": True})
    text = json.dumps(s.to_dict())
    assert LabState.from_dict(json.loads(text)) == s
    assert LabState.from_dict({}) == LabState()


@pytest.mark.parametrize("bad, field, allowed", [
    ({"material": {"shininess": 200}}, "material.shininess", "[0, 128]"),
    ({"lights": [{"kind": "spot", "cutoff": 95}]}, "lights[0].cutoff", "[0, 90]"),
    ({"lights": [{"kind": "laser"}]}, "lights[0].kind", "directional, point, spot"),
    ({"lights": [{}] * 9}, "lights", "0 to 8"),
    ({"shading": "toon"}, "shading", "flat, gouraud, phong"),
    ({"size": [4096, 10]}, "size[0]", "[16, 1024]"),
    ({"camera": {"distance": "far"}}, "camera.distance", "[0.2, 10]"),
    ({"mesh": {"source": "sphere", "detail": 1}}, "mesh.detail", "[3, 256]"),
    ({"lights": [{"kind": "point", "attenuation": [0, 0, 0]}]}, "lights[0].attenuation", "must not all be 0"),
    ({"colour": 1}, "unknown field 'colour'", "allowed"),
])
def test_bad_state_names_the_field_and_range(bad, field, allowed):
    with pytest.raises(StateError) as e:
        LabState.from_dict(bad)
    assert field in str(e.value) and allowed in str(e.value)


@pytest.mark.parametrize("kw", [
    dict(shading="phong"), dict(shading="gouraud"), dict(shading="flat"),
    dict(shading="gouraud", light_model={"local_viewer": True, "separate_specular": True,
                                         "specular_model": "phong", "ambient": [0.3, 0.1, 0.1]}),
    dict(shading="phong", cull="back", normals="area", mesh={"source": "torus", "detail": 20}),
    dict(shading="phong", lights=[]),
])
def test_lab_image_equals_phong_render(session, tmp_path, kw):
    s = state(**kw)
    mine = session.image(s)["color"]
    out = tmp_path / "r.png"
    assert main(["render", *s.render_argv(session.meshes.get(s.mesh), s.mesh.source), "-o", str(out)]) == 0
    assert np.array_equal(png(out), mine)
    assert (mine != mine[0, 0]).any(axis=-1).mean() > 0.05  # the mesh is in view


def test_uploaded_mesh_renders_as_phong_render_of_the_file(session, tmp_path):
    import trimesh

    path = tmp_path / "capsule.ply"
    trimesh.creation.capsule(height=1.0, radius=0.5, count=[12, 12]).export(path)
    f = session.meshes.add_file(path)
    s = state(mesh={"source": "file", "file": f.id}, shading="gouraud")
    out = tmp_path / "r.png"
    argv = s.render_argv(session.meshes.get(s.mesh), session.meshes.mesh_arg(s.mesh))
    assert main(["render", *argv, "-o", str(out)]) == 0
    assert np.array_equal(png(out), session.image(s)["color"])


@pytest.mark.parametrize("kw", [
    dict(shading="phong"),
    dict(shading="gouraud"),
    dict(shading="gouraud", light_model={"local_viewer": True, "separate_specular": True}),
    dict(shading="phong", light_model={"two_side": True}, cull="none", back_material={
        "diffuse": [0.1, 0.8, 0.2], "specular": [1, 1, 1], "shininess": 10},
        mesh={"source": "cylinder", "detail": 16}, camera={"elevation": 60, "distance": 0.9}),
    dict(shading="gouraud", cull="back", mesh={"source": "icosphere", "detail": 2},
         material={"diffuse": [0.2, 0.4, 0.9], "alpha": 0.5, "shininess": 128, "specular": [1, 1, 1]}),
])
def test_generated_program_under_phong_run_equals_lab_image(session, tmp_path, kw):
    s = state(**kw)
    code = session.code(s)
    assert code["exact"] == {"exact": True, "reasons": []}
    prog = tmp_path / "lab_program.py"
    prog.write_text(code["program"])
    out = tmp_path / "run.png"
    assert main(["run", str(prog), "-o", str(out)]) == 0
    assert np.array_equal(png(out), session.image(s)["color"])


@pytest.mark.parametrize("kw", [
    dict(),
    dict(light_model={"local_viewer": True}, mesh={"source": "torus", "detail": 12}),
    dict(cull="back", mesh={"source": "cube"}, camera={"azimuth": 35, "elevation": 30}),
])
def test_flat_program_lights_each_triangle_at_its_centroid_as_the_lab(session, tmp_path, kw):
    """GL_FLAT takes a triangle's last vertex: the program's fans around the centroid give
    phong's flat shading (these states: bit for bit; in general within one level, rarely)."""
    s = state(shading="flat", **kw)
    assert not session.code(s)["exact"]["exact"]
    prog = tmp_path / "lab_program.py"
    prog.write_text(session.code(s)["program"])
    out = tmp_path / "run.png"
    assert main(["run", str(prog), "-o", str(out)]) == 0
    assert np.array_equal(png(out), session.image(s)["color"])


def test_program_says_where_gl_differs(session):
    rv = state(light_model={"specular_model": "phong"})
    assert not exactness(rv)["exact"] and "R·V" in exactness(rv)["reasons"][0]
    assert "R·V is not a GL specular model" in session.code(rv)["program"]


def test_snippet_runs_and_gives_the_lab_image(session, tmp_path, monkeypatch):
    s = state(shading="phong", back_material={"diffuse": [0.1, 0.9, 0.1]}, light_model={"two_side": True})
    monkeypatch.chdir(tmp_path)
    exec(compile(session.code(s)["snippet"], "snippet.py", "exec"), {})
    assert np.array_equal(png(tmp_path / "lab.png"), session.image(s)["color"])


def test_explain_matches_phong_explain(session, capsys):
    s = state(shading="gouraud")
    got = session.explain(s, 48, 40)
    capsys.readouterr()
    argv = s.render_argv(session.meshes.get(s.mesh), "sphere")
    assert main(["explain", *argv, "--pixel", "48,40", "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == json.loads(json.dumps(got["explanation"]))
    assert session.explain(s, 0, 0)["background"] is True
    with pytest.raises(StateError, match=r"x must be an integer pixel in \[0, 95\]"):
        session.explain(s, 96, 0)
