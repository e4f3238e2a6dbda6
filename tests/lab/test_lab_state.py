"""The lab's state, its image, and its code, without a browser.

The lab's image must equal ``phong render`` of the same state, and ``phong run`` of the
generated PyOpenGL program, bit for bit: checked here over lights of every kind and the
light-model switches, with the real CLI (in-process) and phong.gl.
"""

import json
import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import assume, event, given, settings
from hypothesis import strategies as st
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


def run_program(session, tmp_path, s: LabState) -> np.ndarray:
    """`phong run` (in-process) of the lab's generated PyOpenGL program for ``s``, as RGBA8."""
    code = session.code(s)
    prog = tmp_path / "lab_program.py"
    prog.write_text(code["program"])
    out = tmp_path / "run.png"
    assert main(["run", str(prog), "-o", str(out)]) == 0
    return png(out)


# The browser test's state (320×256, the default material and camera): with the object-space
# fans the flat program had 2 pixels one level off (GL's arithmetic of centroid and normal).
SPOT_AND_SUN = dict(size=[320, 256], lights=[
    {"kind": "spot", "position": [0.5, 2.5, 2], "direction": [-0.2, -1, -0.8], "cutoff": 30,
     "exponent": 10, "attenuation": [1, 0.02, 0.01]},
    {"kind": "directional", "position": [math.cos(math.radians(10)) * math.sin(math.radians(-50)),
                                         math.sin(math.radians(10)),
                                         math.cos(math.radians(10)) * math.cos(math.radians(-50))]}],
    light_model={"local_viewer": True, "separate_specular": True}, material={}, camera={})


@pytest.mark.parametrize("kw", [
    dict(),
    SPOT_AND_SUN,
    dict(light_model={"local_viewer": True}, mesh={"source": "torus", "detail": 12}),
    dict(cull="back", mesh={"source": "cube"}, camera={"azimuth": 35, "elevation": 30}),
    dict(light_model={"two_side": True}, back_material={"diffuse": [0.1, 0.8, 0.2], "shininess": 10},
         mesh={"source": "cylinder", "detail": 16}, camera={"elevation": 60, "distance": 0.9}),
    dict(cull="front", normals="uniform", material={"alpha": 0.25}, camera={"distance": 0.3},
         mesh={"source": "icosphere", "detail": 2}),
])
def test_flat_program_under_phong_run_equals_lab_image(session, tmp_path, kw):
    s = state(shading="flat", **kw)
    assert session.code(s)["exact"] == {"exact": True, "reasons": []}
    assert np.array_equal(run_program(session, tmp_path, s), session.image(s)["color"])


def test_flat_program_gives_gl_the_cores_centroids_normals_and_clip_coordinates(
        session, tmp_path, monkeypatch):
    """By construction: GL lights each triangle's last vertex with the core's own flat_inputs
    (eye-space centroid and unit face normal, as numbers), and projects the corners to the
    core's own clip coordinates."""
    import phong.gl._context as gl_context
    from phong.gl import _fastdraw
    from phong.lab import codegen
    from phong.pipeline import renderer, vertex

    shaded, projected = [], []
    real_shade, real_homogeneous = gl_context.shade, vertex.homogeneous

    def shade(P, n, *a, **kw):
        shaded.append((np.array(P), np.array(n)))
        return real_shade(P, n, *a, **kw)

    def homogeneous(obj, modelview, projection):
        eye, clip = real_homogeneous(obj, modelview, projection)
        projected.append((obj, modelview, clip))
        return eye, clip

    s = state(shading="flat", **SPOT_AND_SUN)
    program = session.code(s)["program"]
    geo = codegen.flat_geometry(s, s.scene(session.meshes.get(s.mesh)))
    prog, out = tmp_path / "lab_program.py", tmp_path / "run.png"
    prog.write_text(program)
    monkeypatch.setattr(gl_context, "shade", shade)
    monkeypatch.setattr(vertex, "homogeneous", homogeneous)
    # the vertex streams as GL assembles them (phong.gl._fastdraw submits an indexed
    # draw's distinct rows once; tests/gl/test_fastdraw.py checks it draws the same)
    monkeypatch.setattr(_fastdraw, "draw", lambda *a, **k: False)
    assert main(["run", str(prog), "-o", str(out)]) == 0
    img = png(out)
    frame = session.frame(s)
    mesh, mv = frame.info["mesh"], frame.info["modelview"]
    tris = mesh.triangles
    P_eye, clip = renderer.vertex_stage(mesh, mv, frame.info["projection"])
    centroid, normal = renderer.flat_inputs(P_eye, tris)

    assert geo.thin.size == 1 and geo.fans.size == len(tris) - 1  # one triangle edge-on
    assert sorted([*geo.fans, *geo.thin]) == list(range(len(tris)))
    fans = tris[geo.fans]
    (_, mv_fans, fan_clip), (_, mv_thin, thin_clip) = projected  # lit fans, the thin one unlit
    assert np.array_equal(mv_fans, np.eye(4)) and np.array_equal(mv_thin, np.eye(4))
    # GL assembles the 3K fan triangles (a, b, centroid) as 9 vertices per mesh triangle
    fan_clip = fan_clip.reshape(len(fans), 3, 3, 4)
    assert np.array_equal(fan_clip[:, :, 0], clip[fans])          # each corner: the core's clip
    assert np.array_equal(fan_clip[:, :, 1], clip[fans[:, [1, 2, 0]]])
    assert np.array_equal(thin_clip, clip[tris[geo.thin]].reshape(-1, 4))
    (P, n), = shaded  # no two-sided lighting: one shade call, at every lit vertex
    P, n = P.reshape(len(fans), 3, 3, 3), n.reshape(len(fans), 3, 3, 3)
    for k in range(3):  # the provoking (last) vertex of each fan triangle: the core's numbers
        assert np.array_equal(P[:, k, 2], centroid[geo.fans])
        assert np.array_equal(n[:, k, 2], normal[geo.fans])
    assert np.array_equal(img, frame.rgba8)


@pytest.mark.parametrize("size, cull, azimuth", [([512, 512], "none", 0), ([320, 256], "none", 33),
                                                 ([777, 555], "back", 77)])
def test_flat_program_with_triangles_thinner_than_the_grid(session, tmp_path, size, cull, azimuth):
    """Needles (heights 1e-6 to 1e-2 of their length): where a centroid falls outside its
    triangle on the 1/256-pixel grid, the fans would cover other pixels (up to 8 here, by
    up to 199 levels); such triangles are drawn whole and unlit in phong's colour."""
    import trimesh

    rng = np.random.default_rng(0)
    T = 400
    c = rng.uniform(-1, 1, (T, 3)) * (1, 1, 0.2)
    a = rng.normal(size=(T, 3))
    a /= np.linalg.norm(a, axis=1)[:, None]
    b = np.cross(a, rng.normal(size=(T, 3)))
    b /= np.linalg.norm(b, axis=1)[:, None]
    h = 10 ** rng.uniform(-6, -2, (T, 1))
    v = np.stack([c - 0.3 * a, c + 0.3 * a, c + 0.3 * h * b + rng.uniform(-0.3, 0.3, (T, 1)) * a], 1)
    path = tmp_path / "needles.ply"
    trimesh.Trimesh(v.reshape(-1, 3), np.arange(3 * T).reshape(T, 3), process=False).export(path)
    f = session.meshes.add_file(path)
    s = state(shading="flat", size=size, cull=cull, mesh={"source": "file", "file": f.id},
              light_model={"two_side": True}, back_material={"diffuse": [0.1, 0.9, 0.1]},
              lights=[{"kind": "point", "position": [1, 2, 3]}], camera={"azimuth": azimuth, "elevation": 10})
    program = session.code(s)["program"]
    assert "THIN_VERTICES" in program and "glDisable(GL_LIGHTING)" in program
    assert np.array_equal(run_program(session, tmp_path, s), session.image(s)["color"])


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
@pytest.mark.parametrize("mesh", [{"source": "sphere"}, {"source": "torus", "detail": 16}, {"source": "cube"}])
def test_generated_program_runs_with_real_pyopengl_on_mesa(session, tmp_path, shading, mesh):
    """The program is ordinary PyOpenGL + GLUT: run on Mesa llvmpipe (PyOpenGL's GL and
    libGLU, a headless GLUT) it draws the lab's image to within one level per channel
    (Mesa lights in float32; the flat programs were equal in all three meshes, measured)."""
    from phong.conformance.classic import run_program_mesa

    s = LabState.from_dict({"shading": shading, "size": [200, 160], "mesh": mesh, "lights": LIGHTS[:2]})
    prog = tmp_path / "lab_program.py"
    prog.write_text(session.code(s)["program"])
    rgba, depth, _ = run_program_mesa(prog)
    want = session.image(s)["color"]
    assert np.array_equal(depth[::-1] < 1, session.frame(s).mask)  # the same pixels covered
    assert np.abs(rgba[::-1].astype(int) - want).max() <= 1  # (row 0 = top, as the lab's)


MESHES = [{"source": "sphere", "detail": 24}, {"source": "sphere", "detail": 45},
          {"source": "icosphere", "detail": 2}, {"source": "cube"}, {"source": "torus", "detail": 16},
          {"source": "torus", "detail": 54}, {"source": "plane", "detail": 12},
          {"source": "cylinder", "detail": 12}, "capsule.ply"]
unit = st.floats(0, 1)
colour = st.tuples(unit, unit, unit)
coord = st.builds(lambda m, sign: m * sign, st.floats(0.05, 3), st.sampled_from([-1.0, 1.0]))
position = st.tuples(coord, coord, coord)
lab_light = st.fixed_dictionaries({
    "kind": st.sampled_from(["directional", "point", "spot"]), "position": position,
    "direction": position, "ambient": st.tuples(*[st.floats(0, 0.3)] * 3), "diffuse": colour,
    "specular": colour, "attenuation": st.tuples(st.floats(0.2, 1), st.floats(0, 0.3), st.floats(0, 0.1)),
    "cutoff": st.floats(5, 90), "exponent": st.floats(0, 128)})
lab_material = st.fixed_dictionaries({
    "ambient": st.tuples(*[st.floats(0, 0.5)] * 3), "diffuse": colour, "specular": colour,
    "emission": st.tuples(*[st.floats(0, 0.2)] * 3), "alpha": unit,
    "shininess": st.one_of(st.just(0.0), st.floats(0, 128), st.just(128.0))})


@settings(max_examples=400, deadline=None, derandomize=True)
@given(shading=st.sampled_from(["gouraud", "phong", "flat"]), mesh=st.sampled_from(MESHES),
       lights=st.lists(lab_light, max_size=3), material=lab_material,
       back=st.one_of(st.none(), lab_material),
       model=st.fixed_dictionaries({"local_viewer": st.booleans(), "two_side": st.booleans(),
                                    "separate_specular": st.booleans(),
                                    "ambient": st.tuples(*[st.floats(0, 0.5)] * 3)}),
       cull=st.sampled_from(["none", "back", "front"]), normals=st.sampled_from(["uniform", "area", "angle"]),
       camera=st.fixed_dictionaries({"azimuth": st.floats(-180, 180),  # (the plane edge-on: unseen)
                                     "elevation": st.builds(lambda e, sign: e * sign, st.floats(5, 89), st.sampled_from([-1.0, 1.0])),
                                     "distance": st.floats(0.2, 3), "fov": st.floats(15, 100)}),
       size=st.tuples(st.integers(64, 320), st.integers(64, 320)))
def test_programs_under_phong_run_equal_lab_images(any_session, tmp_path_factory, shading, mesh, lights,
                                                   material, back, model, cull, normals, camera, size):
    """Any state, flat, Gouraud or Phong (lights of every kind, two-sided with a back
    material, one side's shininess 0 among them, local viewer, separate specular,
    culling, cameras inside the mesh, primitives and an uploaded mesh): bit for bit."""
    session, capsule = any_session
    m = {"source": "file", "file": capsule} if mesh == "capsule.ply" else mesh
    s = LabState.from_dict({"shading": shading, "mesh": m, "lights": lights, "material": material,
                            "back_material": back, "light_model": model, "cull": cull,
                            "normals": normals, "camera": camera, "size": list(size)})
    assert session.code(s)["exact"]["exact"]
    assume(session.frame(s).mask.any())  # the mesh is in view (not culled, not edge-on)
    event(shading)  # (--hypothesis-show-statistics: how many of each)
    event(f"{shading}, {s.mesh.source}")
    assert np.array_equal(run_program(session, tmp_path_factory.mktemp("prog"), s),
                          session.image(s)["color"])


@pytest.fixture(scope="module")
def any_session(tmp_path_factory):
    import trimesh

    path = tmp_path_factory.mktemp("upload") / "capsule.ply"
    trimesh.creation.capsule(height=1.0, radius=0.5, count=[10, 10]).export(path)
    meshes = MeshStore()
    return Session(meshes), meshes.add_file(path).id


ZERO_SHININESS = json.loads((Path(__file__).parent / "data" / "zero_shininess_states.json").read_text())


@pytest.mark.parametrize("name", sorted(ZERO_SHININESS))
def test_two_sided_lighting_with_one_sides_shininess_zero(session, tmp_path, monkeypatch, name):
    """The two states of the 60-per-shading sweep that were off (a 7-pixel run on a torus,
    Gouraud, up to 26 levels; one Phong pixel 10 levels off): not the depth test (GL's
    depth buffer equals the lab's) but the specular factor. Two-sided, the front
    shininess 0 and the back 128: GL (Mesa, phong.gl) leaves its zero-shininess shortcut
    and takes (n·h)^0 as exp2(0·log2(n·h)), 0 where n·h ≤ 0, where the core's 0^0 = 1; the
    lab lights that side with phong.gl's stand-in exponent (LabState.materials)."""
    from phong.gl import _context as gl_context
    from phong.lab import state as lab_state

    s = LabState.from_dict(ZERO_SHININESS[name])
    front, back = s.materials()
    assert s.material.core().shininess == 0 and back.shininess == 128
    assert front.shininess == gl_context._TINY_SHININESS
    program = session.code(s)["program"]
    assert "glMaterialf(GL_FRONT, GL_SHININESS, 0.0)" in program  # the state's own value
    ran = run_program(session, tmp_path, s)
    assert np.array_equal(ran, session.image(s)["color"])
    assert np.array_equal(gl_context._current.read_depth(), session.frame(s).depth)
    # with the state's own shininess the core differs from GL (the specular factor only)
    monkeypatch.setattr(lab_state.LabState, "materials",
                        lambda self: (self.material.core(), self.back_material.core()))
    raw = session.image(s)["color"]
    differ = (raw != ran).any(axis=-1).sum()
    assert 1 <= differ <= 10
    # both sides 0, or one-sided lighting: GL's shortcut, the core's own 0^0 = 1
    for kw in ({"back_material": {**ZERO_SHININESS[name]["back_material"], "shininess": 0}},
               {"light_model": {**ZERO_SHININESS[name]["light_model"], "two_side": False}}):
        monkeypatch.undo()
        t = LabState.from_dict({**ZERO_SHININESS[name], **kw})
        assert [m.shininess for m in t.materials()] == [t.material.core().shininess,
                                                          t.back_material.core().shininess]
        assert np.array_equal(run_program(session, tmp_path, t), session.image(t)["color"])


FLAT_STATES = json.loads((Path(__file__).parent / "data" / "flat_states.json").read_text())


@pytest.mark.parametrize("name", sorted(FLAT_STATES))
def test_flat_states_the_sweep_found(session, tmp_path, name):
    """Two flat states of labflat's sweep (seeds 6 and 8): a camera inside an uploaded
    annulus (triangles crossing the near plane: clipped fan by fan, one pixel was 29 levels
    off; now drawn whole), and separate specular on a plane (the core summed primary and
    secondary in float64: one pixel a level off; now their float32 sum, as GL)."""
    import trimesh

    d = json.loads(json.dumps(FLAT_STATES[name]))
    if d["mesh"]["source"] == "file":
        path = tmp_path / "annulus.stl"
        trimesh.creation.annulus(r_min=0.3, r_max=0.6, height=0.4, sections=20).export(path)
        d["mesh"]["file"] = session.meshes.add_file(path).id
    from phong.lab import codegen
    from phong.pipeline.renderer import vertex_stage

    s = LabState.from_dict(d)
    mesh = session.meshes.get(s.mesh)
    geo = codegen.flat_geometry(s, s.scene(mesh))
    if name.startswith("annulus"):
        info = session.frame(s).info
        _, clip = vertex_stage(mesh, info["modelview"], info["projection"])
        c = clip[mesh.triangles]
        clipped = np.flatnonzero((np.abs(c[..., :3]) > c[..., 3:4]).any(axis=(1, 2)))
        assert clipped.size > 10 and set(clipped) <= set(geo.thin)  # all drawn whole
    else:
        assert s.light_model.separate_specular and geo.thin.size == 0
    assert np.array_equal(run_program(session, tmp_path, s), session.image(s)["color"])


@pytest.mark.parametrize("shading", ["gouraud", "phong"])
def test_smooth_program_gives_gl_the_cores_positions_normals_lights_and_clip_coordinates(
        session, tmp_path, monkeypatch, shading):
    """By construction: GL gets the core's double-precision eye positions (clip coordinates
    from them: the core's; Gouraud lights them as the core does; GL_PHONG_WIN rounds them to
    the core's float32 P), the core's unit eye normals, and stores the lights' eye-space
    positions and spot directions as the core does (float32)."""
    import phong.gl._context as gl_context
    from phong.pipeline import renderer, vertex

    shaded, pixels, projected = [], [], []
    real_shade, real_homogeneous = gl_context.shade, vertex.homogeneous
    real_transform = gl_context._batched.transform
    real_phong = gl_context.phong_fragment_colors

    def shade(P, n, *a, **kw):
        shaded.append((np.array(P), np.array(n), kw.get("back_facing", False)))
        return real_shade(P, n, *a, **kw)

    def phong_fragment_colors(frags, tris, P, n, *a, **kw):
        pixels.append((np.array(tris), np.array(P), np.array(n)))
        return real_phong(frags, tris, P, n, *a, **kw)

    def homogeneous(obj, modelview, projection):
        eye, clip = real_homogeneous(obj, modelview, projection)
        projected.append((modelview, clip))
        return eye, clip

    def transform(parts, *rest, **kw):  # kept arrays' draws: at flush (phong.gl._batched)
        eye, clip, ne, starts = real_transform(parts, *rest, **kw)
        projected.extend((p[2], clip[a:z]) for p, a, z in zip(parts, starts[:-1], starts[1:], strict=True))
        return eye, clip, ne, starts

    s = state(shading=shading, **{**SPOT_AND_SUN, "light_model": {
        "local_viewer": True, "separate_specular": True, "two_side": True}},
        back_material={"diffuse": [0.1, 0.8, 0.2], "shininess": 10},
        mesh={"source": "torus", "detail": 20})
    monkeypatch.setattr(gl_context, "shade", shade)
    monkeypatch.setattr(gl_context, "phong_fragment_colors", phong_fragment_colors)
    monkeypatch.setattr(vertex, "homogeneous", homogeneous)
    monkeypatch.setattr(gl_context._batched, "transform", transform)
    img = run_program(session, tmp_path, s)
    frame = session.frame(s)
    mesh, mv = frame.info["mesh"], frame.info["modelview"]
    at = mesh.triangles.ravel()  # glDrawElements: GL's vertices, one per index
    P32, clip = renderer.vertex_stage(mesh, mv, frame.info["projection"])
    N = renderer.eye_normals(mesh, mv, s.normals)

    def rows(a):  # GL's vertex rows as a set (one per index, or once per vertex)
        return np.unique(np.asarray(a, np.float64), axis=0)

    (modelview, gl_clip), = projected
    assert np.array_equal(modelview, np.eye(4)) and np.array_equal(rows(gl_clip), rows(clip[at]))
    gl_lights = gl_context._current.enabled_lights()
    assert len(gl_lights) == 2
    for mine, gl in zip(frame.info["eye_lights"], gl_lights, strict=True):
        assert np.array_equal(mine.position, gl.position)
        assert mine.spot_cutoff == gl.spot_cutoff
        if mine.spot_cutoff != 180:  # (a spot's: the others' directions are not used)
            assert np.array_equal(mine.spot_direction, gl.spot_direction)
        assert mine.position.astype(np.float32).astype(np.float64).tolist() == mine.position.tolist()
    PN = np.concatenate([renderer.lit_positions(mesh, mv, at), N[at]], axis=1)
    if shading == "gouraud":
        assert len(shaded) == 2 and not pixels  # front and back colours of every vertex
        for P, n, _ in shaded:
            assert np.array_equal(rows(np.concatenate([P, n], axis=1)), rows(PN))
    else:
        (tris, P, n), = pixels  # as position_normal reads them: P rounded to float32
        got = np.concatenate([P.astype(np.float32), n], axis=1)
        assert np.array_equal(rows(got), rows(np.concatenate([P32[at], N[at]], axis=1)))
    assert np.array_equal(img, frame.rgba8)


def test_program_says_where_gl_differs(session):
    rv = state(light_model={"specular_model": "phong"})
    assert not exactness(rv)["exact"] and "R·V" in exactness(rv)["reasons"][0]
    assert "R·V is not a GL specular model" in session.code(rv)["program"]
    flat_rv = state(shading="flat", light_model={"specular_model": "phong"})
    assert len(exactness(flat_rv)["reasons"]) == 1 and "R·V" in exactness(flat_rv)["reasons"][0]
    flat = session.code(state(shading="flat"))
    assert flat["exact"]["exact"] and "bit for bit\nfor this state." in flat["program"]
    assert "glLoadIdentity()  # the mesh is in eye space" in flat["program"]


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
