"""The lab's state as a scene file (phong.lab.scenefile; docs/LAB.md "Scene files"): saved
from the page and rendered by `phong render` bit for bit, loaded in the page and by
`phong lab scene.toml`, round trips, and clear errors for what the lab cannot show."""

from __future__ import annotations

import json
import time

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from labtools import MAX_UPLOAD, png, start_lab, stop_lab
from test_lab_state import MESHES, lab_light, lab_material

from phong.cli import main
from phong.lab.scenefile import canonical, from_scene, parse_scene_text, scene_text, to_scene
from phong.lab.session import MeshStore, Session
from phong.lab.state import LabState, StateError
from phong.scene import Scene, SceneError

STORE = MeshStore()

STATE = {
    "mesh": {"source": "torus", "detail": 20}, "size": [160, 128],
    "lights": [{"kind": "point", "position": [2, 1.5, 2.5], "attenuation": [1, 0.05, 0.02]},
               {"kind": "spot", "position": [-1, 3, 1], "direction": [0.3, -1, -0.3], "cutoff": 20,
                "exponent": 4, "diffuse": [0.3, 0.5, 1.0]},
               {"kind": "directional", "position": [-1, 0.2, 0.4], "ambient": [0.1, 0.1, 0.05]}],
    "material": {"shininess": 41.3, "emission": [0.03, 0.0, 0.07], "specular": [0.7, 0.6, 0.5]},
    "back_material": {"diffuse": [0.1, 0.7, 0.3], "shininess": 0},
    "light_model": {"two_side": True, "separate_specular": True, "local_viewer": True,
                    "ambient": [0.13, 0.2, 0.3]},
    "camera": {"azimuth": 33.3, "elevation": 21.7, "distance": 0.9, "fov": 37.5},
    "background": [0.2, 0.1, 0.05], "cull": "none", "normals": "area"}


def lab_state(d: dict) -> LabState:
    return LabState.from_dict(d)


def render_file(path, tmp_path) -> np.ndarray:
    out = tmp_path / f"{path.stem}.png"
    assert main(["render", str(path), "-o", str(out)]) == 0
    return png(out)


def session_scene(state: LabState, store: MeshStore = STORE) -> Scene:
    return parse_scene_text(Session(store).scene(state)["text"].encode(), "s.toml")


# ---------------------------------------------------------------------------
# Without a browser: the mapping.

lab_state_dicts = st.fixed_dictionaries({
    "shading": st.sampled_from(["flat", "gouraud", "phong"]),
    "mesh": st.sampled_from([m for m in MESHES if isinstance(m, dict)]),
    "lights": st.lists(lab_light, max_size=8), "material": lab_material,
    "back_material": st.one_of(st.none(), lab_material),
    "light_model": st.fixed_dictionaries({
        "local_viewer": st.booleans(), "two_side": st.booleans(), "separate_specular": st.booleans(),
        "specular_model": st.sampled_from(["blinn", "phong"]),
        "ambient": st.tuples(*[st.floats(0, 1)] * 3)}),
    "cull": st.sampled_from(["none", "back", "front"]),
    "normals": st.sampled_from(["uniform", "area", "angle"]),
    "camera": st.fixed_dictionaries({"azimuth": st.floats(-360, 360), "elevation": st.floats(-89, 89),
                                     "distance": st.floats(0.2, 10), "fov": st.floats(1, 170)}),
    "size": st.tuples(st.integers(16, 1024), st.integers(16, 1024)),
    "background": st.tuples(*[st.floats(0, 1)] * 3)})


@settings(max_examples=300, deadline=None, derandomize=True)
@given(d=lab_state_dicts, suffix=st.sampled_from([".toml", ".json"]))
def test_state_to_scene_file_to_state_is_the_identity(d, suffix):
    """LabState → scene file text (TOML or JSON, validated) → LabState is the state (the
    fields a light's kind does not use aside: canonical), with no warning; and the
    scene read back writes the same file again."""
    state = lab_state(d)
    text = Session(STORE).scene(state, suffix)["text"]
    scene = parse_scene_text(text.encode(), "s" + suffix)
    back, warnings = from_scene(scene, lambda ref: pytest.fail(f"no mesh file: {ref}"))
    assert warnings == []
    assert back == canonical(state)
    assert canonical(back) == back
    assert scene_text(to_scene(back, STORE.get(back.mesh), scene.objects[0].mesh), suffix) == text


@settings(max_examples=60, deadline=None, derandomize=True)
@given(d=lab_state_dicts.map(lambda d: {**d, "size": (96, 80)}))
def test_scene_of_any_state_renders_the_lab_image(d):
    """phong.scene's render of the saved file = the lab's frame, bit for bit, for any state
    (float32 numbers and two-sided zero shininess through gl_rules, the eye as written)."""
    state = lab_state(d)
    ours = Session(STORE).image(state)["color"]
    theirs = session_scene(state).image()
    assert np.array_equal(theirs[..., :3], ours[..., :3])


def test_a_state_without_lights_saves_no_default_light(tmp_path):
    state = lab_state({**STATE, "lights": []})
    scene = session_scene(state)
    assert scene.lights == [] and scene.default_lights is False
    assert scene.light_objects() == []
    assert np.array_equal(scene.image()[..., :3], Session(STORE).image(state)["color"][..., :3])


def test_an_uploaded_mesh_is_referenced_by_its_name_beside_the_scene(tmp_path):
    import trimesh

    src = tmp_path / "upload" / "my capsule.ply"
    src.parent.mkdir()
    trimesh.creation.capsule(height=1.0, radius=0.5, count=[10, 10]).export(src)
    store = MeshStore()
    f = store.add_file(src)
    state = lab_state({**STATE, "mesh": {"source": "file", "file": f.id}})
    saved = Session(store).scene(state)
    assert saved["mesh"] == {"id": f.id, "name": "my_capsule.ply"}
    out = tmp_path / "saved"
    out.mkdir()
    (out / "scene.toml").write_text(saved["text"])
    (out / "my_capsule.ply").write_bytes(src.read_bytes())
    assert np.array_equal(render_file(out / "scene.toml", tmp_path), Session(store).image(state)["color"])


@pytest.mark.parametrize("edit, message", [
    (lambda d: d["objects"].append({"mesh": "cube"}), "s.toml: objects: the lab shows one object; the file has 2"),
    (lambda d: d.update(size=[2048, 64]), "s.toml: size: the lab shows images of 16 to 1024 pixels"),
    (lambda d: d["objects"][0].update(detail=999), "s.toml: objects[0].detail must be an integer in [3, 256]"),
    (lambda d: d["objects"][0].update(detail=0), "s.toml: objects[0].detail: 0 is only an icosphere's"),
    (lambda d: d["objects"][0].update(mesh="bunny.obj"), "s.toml: objects[0].mesh: 'bunny.obj' is not a mesh loaded"),
    (lambda d: d["lights"][0].update(position=[0, 0, 2e4]), "s.toml: lights[0].position[2] must be a finite number in [-10000, 10000]"),
    (lambda d: d["objects"][0]["material"].update(shininess=300),
     "s.toml: objects[0].material.shininess: 300 is greater than the maximum of 128"),
    (lambda d: d["objects"][0]["back_material"].update(emission=[2, 0, 0]),
     "s.toml: objects[0].back_material.emission[0]: 2 is greater than the maximum of 1"),
])
def test_what_the_lab_cannot_show_is_an_error_naming_the_key(edit, message):
    d = Session(STORE).scene(lab_state(STATE))["text"]
    import tomli_w
    import tomllib

    data = tomllib.loads(d)
    edit(data)
    with pytest.raises((SceneError, StateError)) as e:
        Session(STORE).load_scene(tomli_w.dumps(data).encode(), "s.toml")
    assert str(e.value).startswith(message), str(e.value)


def test_a_toml_syntax_error_names_the_line():
    with pytest.raises(SceneError, match=r"^s\.toml: not valid TOML: .*line 2"):
        Session(STORE).load_scene(b'shading = "flat"\nsize = [1,, 2]\n', "s.toml")


def test_what_the_lab_draws_differently_is_a_warning_naming_the_key():
    d = Scene.from_dict({"objects": [{"mesh": "sphere", "rotate": [10, 0, 0], "texture": "wood.png"}],
                         "antialias": 2, "camera": {"projection": "orthographic", "azimuth": 20}}).to_dict()
    r = Session(STORE).load_scene(json.dumps(d).encode(), "s.json")
    text = "\n".join(r["warnings"])
    for key in ("objects[0].rotate", "objects[0].texture", "antialias", "camera.projection", "gl_rules"):
        assert key in text, key
    state = lab_state(r["state"])
    assert abs(state.camera.azimuth - 20) < 1e-9 and state.lights == (lab_state({}).lights[0],)


# ---------------------------------------------------------------------------
# In the browser.

@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_a_scene_saved_from_the_page_renders_the_displayed_frame(open_page, tmp_path, shading):
    page = open_page()
    page.set_state({**STATE, "shading": shading})
    with page.page.expect_download() as dl:
        page.page.get_by_role("button", name="Save scene (TOML)").click()
    assert dl.value.suggested_filename == "phong-lab-scene.toml"
    path = tmp_path / "scene.toml"
    dl.value.save_as(path)
    shown = page.pixels()
    assert np.array_equal(render_file(path, tmp_path), shown)
    assert np.array_equal(shown, Session(STORE).image(lab_state(page.state()))["color"])


def test_a_scene_with_an_uploaded_mesh_saves_the_mesh_beside_it(open_page, tmp_path):
    import trimesh

    page = open_page()
    src = tmp_path / "capsule.ply"
    trimesh.creation.capsule(height=1.0, radius=0.5, count=[10, 10]).export(src)
    page.page.locator('input[type=file][accept^=".obj"]').set_input_files(str(src))
    page.page.wait_for_function("window.phongLab.getState().mesh.source === 'file'")
    page.wait_idle()
    page.set_state({**STATE, "mesh": page.state()["mesh"], "shading": "gouraud"})
    downloads = []
    page.page.on("download", downloads.append)
    page.page.get_by_role("button", name="Save scene (TOML)").click()
    deadline = time.monotonic() + 30
    while len(downloads) < 2 and time.monotonic() < deadline:
        page.page.wait_for_timeout(100)
    names = sorted(d.suggested_filename for d in downloads)
    assert names == ["capsule.ply", "phong-lab-scene.toml"]
    out = tmp_path / "downloads"
    out.mkdir()
    for d in downloads:
        d.save_as(out / d.suggested_filename)
    assert (out / "capsule.ply").read_bytes() == src.read_bytes()
    assert 'mesh = "capsule.ply"' in (out / "phong-lab-scene.toml").read_text()
    assert np.array_equal(render_file(out / "phong-lab-scene.toml", tmp_path), page.pixels())


def test_loading_a_scene_file_in_the_page_shows_its_render(open_page, tmp_path):
    import trimesh

    # a scene as the lab writes it, on a mesh file chosen together with it
    mesh = tmp_path / "ring.stl"
    trimesh.creation.annulus(r_min=0.3, r_max=0.8, height=0.4).export(mesh)
    store = MeshStore()
    f = store.add_file(mesh)
    want = lab_state({**STATE, "mesh": {"source": "file", "file": f.id}, "shading": "phong",
                      "cull": "back", "size": [200, 150]})
    path = tmp_path / "ring.toml"
    path.write_text(Session(store).scene(want)["text"])
    page = open_page()
    page.page.locator('input[type=file][accept^=".toml"]').set_input_files([str(path), str(mesh)])
    page.page.wait_for_function("window.phongLab.getState().size[0] === 200")
    page.wait_idle()
    got = lab_state(page.state())
    assert got.mesh.source == "file"
    assert got == canonical(want).replace(mesh=got.mesh)
    assert page.page.locator(".lab-warnings li").count() == 0
    assert np.array_equal(page.pixels(), render_file(path, tmp_path))


def test_a_malformed_scene_upload_gets_a_4xx_naming_the_field_and_the_page_stays_usable(open_page, lab, tmp_path):
    import urllib.error
    import urllib.request

    page = open_page(allow=("Failed to load resource",))  # Chromium logs the 422 answer
    bad = tmp_path / "bad.toml"
    good = Session(STORE).scene(lab_state(STATE))["text"]
    bad.write_text(good.replace("shininess = 41.3", "shininess = 400.0"))
    before = page.state()
    page.page.locator('input[type=file][accept^=".toml"]').set_input_files(str(bad))
    page.page.wait_for_function("document.querySelector('.lab-alert').textContent !== ''")
    alert = page.page.locator(".lab-alert").inner_text()
    assert alert.startswith("bad.toml: objects[0].material.shininess: 400.0 is greater than the maximum of 128")
    assert page.state() == before
    # the same over HTTP: 422 with the message; a TOML syntax error names the line
    for body, text in ((bad.read_bytes(), "objects[0].material.shininess"),
                       (b'shading = "flat"\nsize = [1,, 2]\n', "bad.toml: not valid TOML: Invalid value (at line 2")):
        req = urllib.request.Request(f"{lab.base}/api/scene?name=bad.toml&token={lab.token}", data=body,
                                     method="POST")
        with pytest.raises(urllib.error.HTTPError) as e:
            urllib.request.urlopen(req, timeout=30)
        assert e.value.code == 422
        assert text in json.loads(e.value.read())["error"]
    # without the token: refused, as every request
    for url, data in ((f"{lab.base}/api/scene?name=bad.toml", bad.read_bytes()), (f"{lab.base}/api/mesh/x", None)):
        with pytest.raises(urllib.error.HTTPError) as e:
            urllib.request.urlopen(urllib.request.Request(url, data=data), timeout=30)
        assert e.value.code == 403
    # too big: 413 (from the page: the server answers before the body is all sent)
    status, error = page.page.evaluate("""async (n) => {
        const r = await fetch('/api/scene?name=big.toml', { method: 'POST', body: '#'.repeat(n) });
        return [r.status, (await r.json()).error]; }""", MAX_UPLOAD + 1)
    assert status == 413 and f"the limit is {MAX_UPLOAD} bytes" in error
    # still usable: a control renders the lab's image
    num = page.page.locator('[data-path="material.shininess"] input[type=number]')
    num.fill("90")
    num.press("Enter")
    page.wait_idle()
    assert page.state()["material"]["shininess"] == 90
    assert np.array_equal(page.pixels(), Session(STORE).image(lab_state(page.state()))["color"])


def test_phong_lab_scene_toml_starts_with_that_state(browser, tmp_path):
    from labtools import Page

    want = lab_state({**STATE, "shading": "flat", "mesh": {"source": "icosphere", "detail": 2}})
    path = tmp_path / "start.toml"
    path.write_text(Session(STORE).scene(want)["text"])
    server = start_lab(str(path))
    try:
        page = Page(browser.new_page()).open(server.url)
        assert lab_state(page.state()) == canonical(want)
        assert np.array_equal(page.pixels(), render_file(path, tmp_path))
        assert page.page.locator(".lab-warnings li").count() == 0
        assert page.errors == []
        page.page.close()
    finally:
        stop_lab(server)
    # a scene the lab draws differently: the warning on stderr and on the page
    other = tmp_path / "other.toml"
    other.write_text('antialias = 3\n[[objects]]\nmesh = "cube"\nrotate = [0, 30, 0]\n')
    server = start_lab(str(other))
    try:
        page = Page(browser.new_page()).open(server.url)
        notes = page.page.locator(".lab-warnings").inner_text()
        assert "objects[0].rotate" in notes and "antialias" in notes
        page.page.close()
    finally:
        stop_lab(server)
        err = server.proc.stderr.read()
    assert "phong lab: warning: objects[0].rotate" in err


def test_phong_lab_refuses_a_scene_it_cannot_show(tmp_path, capsys):
    path = tmp_path / "two.toml"
    path.write_text('[[objects]]\nmesh = "cube"\n[[objects]]\nmesh = "sphere"\n')
    assert main(["lab", str(path), "--no-browser"]) == 2
    err = capsys.readouterr().err
    assert f"{path}: objects: the lab shows one object; the file has 2" in err


def test_the_widget_saves_and_loads_scene_files(tmp_path):
    import trimesh

    from phong.lab.widget import LabWidget

    src = tmp_path / "capsule.ply"
    trimesh.creation.capsule(height=1.0, radius=0.5, count=[8, 8]).export(src)
    w = LabWidget.create(str(src), size=[96, 80], shading="phong", lights=STATE["lights"])
    out = tmp_path / "nb"
    out.mkdir()
    written = w.save_scene(out / "scene.toml")
    assert [p.name for p in written] == ["scene.toml", "capsule.ply"]
    assert np.array_equal(render_file(out / "scene.toml", tmp_path), w.frame().rgba8)
    w.state = {**w.state, "shading": "flat"}
    assert w.load_scene(out / "scene.toml") == []
    assert w.lab_state.shading == "phong" and w.lab_state.mesh.source == "file"
    # the front end's messages: the scene's text, and a scene file's bytes loaded
    sent = []
    w.send = lambda content, buffers=None: sent.append(content)
    w._on_msg(w, {"type": "scene", "id": 1, "state": w.state}, [])
    assert sent[-1]["type"] == "scene" and 'mesh = "capsule.ply"' in sent[-1]["result"]["text"]
    w._on_msg(w, {"type": "load_scene", "id": 2, "name": "scene.toml"}, [(out / "scene.toml").read_bytes()])
    assert sent[-1]["type"] == "load_scene" and lab_state(sent[-1]["result"]["state"]) == w.lab_state.replace(
        mesh=lab_state(sent[-1]["result"]["state"]).mesh)
    w._on_msg(w, {"type": "load_scene", "id": 3, "name": "bad.toml"}, [b"size = [1,, 2]\n"])
    assert sent[-1] == {"type": "error", "id": 3, "seq": None,
                        "error": "bad.toml: not valid TOML: Invalid value (at line 1, column 11)"}


@pytest.mark.parametrize("suffix", [".toml", ".json"])
def test_phong_lab_reads_a_scene_file_with_a_mesh_file_relative_to_it(tmp_path, suffix):
    import trimesh

    from phong.commands.lab import initial_state

    folder = tmp_path / "scene"
    folder.mkdir()
    trimesh.creation.capsule(height=1.0, radius=0.5, count=[8, 8]).export(folder / "cap.ply")
    store = MeshStore()
    f = store.add_file(folder / "cap.ply")
    want = lab_state({**STATE, "mesh": {"source": "file", "file": f.id}, "shading": "gouraud"})
    path = folder / f"s{suffix}"
    path.write_text(Session(store).scene(want, suffix)["text"])
    meshes = MeshStore()
    state, warnings = initial_state(str(path), meshes)
    assert warnings == [] and state.mesh.source == "file"
    assert meshes.file(state.mesh.file).path == folder / "cap.ply"
    assert state == canonical(want).replace(mesh=state.mesh)
    assert np.array_equal(Session(meshes).image(state)["color"], render_file(path, tmp_path))
