"""The scene file: schema, validation errors with key paths, round trips, phong render."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from phong.cli import main
from phong.lighting import Light
from phong.scene import SCHEMA, CameraSpec, LightSpec, MaterialSpec, Object, Scene, SceneError

DOCS = Path(__file__).resolve().parents[1] / "docs"

SCENE = """\
shading = "phong"
size = [64, 48]
background = [0.1, 0.1, 0.15, 1]

[camera]
azimuth = 30
elevation = 25

[light_model]
ambient = [0.1, 0.1, 0.1]

[[lights]]
type = "directional"
direction = [1, 1, 2]

[[lights]]
type = "spot"
position = [0, 3, 1]
direction = [0, -1, 0]
cutoff = 30
exponent = 4
color = [1, 0.8, 0.6]

[[objects]]
mesh = "sphere"
detail = 24
translate = [-1.2, 0, 0]
material = { color = [0.2, 0.4, 0.9], shininess = 60 }

[[objects]]
mesh = "tri.obj"
translate = [0.5, -0.5, 0]
rotate = [0, 30, 0]

[[objects]]
mesh = "plane"
scale = 5
translate = [0, -1, 0]
"""


@pytest.fixture
def scene_file(tmp_path):
    (tmp_path / "tri.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    p = tmp_path / "scene.toml"
    p.write_text(SCENE)
    return p


def test_docs_schema_is_the_one_validated_against():
    assert json.loads((DOCS / "scene.schema.json").read_text()) == SCHEMA


def test_load_gives_the_dataclasses(scene_file):
    s = Scene.load(scene_file)
    assert (s.width, s.height, s.shading) == (64, 48, "phong")
    assert s.camera == CameraSpec(azimuth=30.0, elevation=25.0)
    assert s.lights[1] == LightSpec("spot", position=(0, 3, 1), direction=(0, -1, 0), cutoff=30.0,
                                    exponent=4.0, color=(1, 0.8, 0.6))
    assert s.objects[0] == Object("sphere", detail=24, translate=(-1.2, 0, 0),
                                  material=MaterialSpec(color=(0.2, 0.4, 0.9), shininess=60.0))
    assert len(s.parts()) == 3


@pytest.mark.parametrize("suffix", [".toml", ".json"])
def test_save_load_round_trips_to_the_same_image(scene_file, tmp_path, suffix):
    s = Scene.load(scene_file)
    out = s.save(tmp_path / f"again{suffix}")
    back = Scene.load(out)
    assert back == s and back.to_dict() == s.to_dict()
    np.testing.assert_array_equal(back.image(), s.image())
    # and through from_dict/to_dict
    assert Scene.from_dict(s.to_dict(), base_dir=tmp_path) == s


def test_save_elsewhere_keeps_relative_mesh_paths_valid(scene_file, tmp_path):
    s = Scene.load(scene_file)
    (tmp_path / "sub").mkdir()
    back = Scene.load(s.save(tmp_path / "sub" / "s.json"))
    assert back.objects[1].mesh == "../tri.obj"
    np.testing.assert_array_equal(back.image(), s.image())


def test_light_specs_round_trip_through_light():
    for light in (Light.directional((1, 2, 3), color=(0.5, 0.5, 1)),
                  Light.point((1, 2, 3), attenuation=(1, 0.1, 0.01)),
                  Light.spot((0, 3, 0), (0, -1, 0), 25, 8)):
        again = LightSpec.from_dict(LightSpec.from_light(light).to_dict()).to_light()
        for f in ("position", "diffuse", "specular", "ambient", "spot_direction"):
            np.testing.assert_allclose(getattr(again, f), getattr(light, f))
        assert again.spot_cutoff == light.spot_cutoff


@pytest.mark.parametrize("edit, message", [
    (lambda d: d["objects"][0]["material"].update(shininess=200),
     "objects[0].material.shininess: 200 is greater than the maximum of 128"),
    (lambda d: d.update(shading="toon"), "shading: 'toon' is not one of ['flat', 'gouraud', 'phong']"),
    (lambda d: d["lights"][1].update(cutoff=100), "lights[1].cutoff: 100 is greater than the maximum of 90"),
    (lambda d: d["camera"].update(zoom=2), "camera: Additional properties are not allowed ('zoom' was "
                                           "unexpected); allowed keys: azimuth, distance, distance_factor, elevation"),
    (lambda d: d.update(size=[0, 4]), "size[0]: 0 is less than the minimum of 1"),
    (lambda d: d["objects"][1].pop("mesh"), "objects[1]: 'mesh' is a required property"),
    (lambda d: d["lights"][0].update(type="area"), "lights[0].type: 'area' is not one of"),
])
def test_validation_errors_name_the_key_path(scene_file, edit, message, tmp_path, capsys):
    import tomllib

    d = tomllib.loads(scene_file.read_text())
    edit(d)
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(d))
    with pytest.raises(SceneError) as info:
        Scene.load(bad)
    assert str(info.value).startswith(f"{bad}: ") and message in str(info.value)
    assert main(["render", str(bad), "-o", str(tmp_path / "o.png")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err


def test_a_toml_syntax_error_is_one_line(tmp_path, capsys):
    bad = tmp_path / "s.toml"
    bad.write_text("objects = [\n")
    assert main(["render", str(bad), "-o", str(tmp_path / "o.png")]) == 2
    assert "not valid TOML" in capsys.readouterr().err


def test_phong_render_scene_file(scene_file, tmp_path, capsys):
    out = tmp_path / "s.png"
    assert main(["render", str(scene_file), "-o", str(out)]) == 0
    np.testing.assert_array_equal(np.asarray(Image.open(out)), Scene.load(scene_file).image())
    # --size may override; an option the scene file sets is refused, not ignored
    assert main(["render", str(scene_file), "--size", "32x24", "-o", str(out)]) == 0
    assert Image.open(out).size == (32, 24)
    assert main(["render", str(scene_file), "--shininess", "3", "-o", str(out)]) == 2
    assert "--shininess cannot be used with a scene file" in capsys.readouterr().err


def test_cli_options_save_as_a_scene_that_renders_the_same(tmp_path, capsys):
    out, saved = tmp_path / "a.png", tmp_path / "a.toml"
    assert main(["render", "torus", "--detail", "16", "--size", "40x30", "--light", "point:pos=-2,2,1",
                 "--color", "0.2,0.8,0.3", "--azimuth", "-40", "--ortho", "-o", str(out),
                 "--save-scene", str(saved)]) == 0
    again = tmp_path / "b.png"
    assert main(["render", str(saved), "-o", str(again)]) == 0
    np.testing.assert_array_equal(np.asarray(Image.open(out)), np.asarray(Image.open(again)))


def test_with_values_sets_dotted_keys(scene_file):
    s = Scene.load(scene_file).with_values({"objects.0.material.shininess": 5, "camera.azimuth": 90})
    assert s.objects[0].material.shininess == 5 and s.camera.azimuth == 90
    with pytest.raises(SceneError, match="is not an index"):
        Scene.load(scene_file).with_values({"objects.9.mesh": "cube"})


def test_phong_scene_is_the_scene_class(scene_file):
    import phong

    assert phong.Scene is Scene and phong.Scene.load(scene_file).width == 64


# ---------------------------------------------------------------------------
# Keys the lab writes (docs/SCENE.md): back_material, default_lights, gl_rules,
# camera.distance_factor; an icosphere's detail 0.

def _render_core(scene: Scene, mesh, lights, front, back, camera, light_model):
    """The core renderer's frame of one mesh, as an independent reference for the scene."""
    from phong.pipeline import Renderer

    return Renderer(scene.width, scene.height).render(
        mesh, lights, front, camera=camera, shading=scene.shading, light_model=light_model,
        back_material=back, background=scene.background, cull=scene.cull,
        normal_weights=scene.normals)


TWO_SIDED = """\
shading = "gouraud"
size = [48, 40]

[camera]
eye = [0.3, -2.5, 0.4]

[light_model]
two_side = true

[[lights]]
type = "point"
position = [0.2, -2.0, 0.3]

[[objects]]
mesh = "plane"
detail = 4
material = { diffuse = [0.9, 0.2, 0.1, 1.0], shininess = 40 }
back_material = { diffuse = [0.1, 0.3, 0.9], specular = [0, 0, 0] }
"""


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_back_material_lights_back_faces_and_round_trips(tmp_path, shading):
    from phong.scene import DEFAULT_MATERIAL, primitive

    p = tmp_path / "two.toml"
    p.write_text(TWO_SIDED.replace('"gouraud"', f'"{shading}"'))
    s = Scene.load(p)
    obj = s.objects[0]
    assert obj.back_material == MaterialSpec(diffuse=(0.1, 0.3, 0.9), specular=(0.0, 0.0, 0.0))
    s.save(tmp_path / "again.toml")
    assert Scene.load(tmp_path / "again.toml") == s
    (part,) = s.parts()
    front = dataclasses_replace(DEFAULT_MATERIAL, diffuse=(0.9, 0.2, 0.1, 1.0), shininess=40.0)
    back = dataclasses_replace(front, diffuse=(0.1, 0.3, 0.9), specular=(0.0, 0.0, 0.0))  # unset: the front's
    assert same_material(part.material, front) and same_material(part.back_material, back)
    mesh = primitive("plane", 4)
    want = _render_core(s, mesh, s.light_objects(), front, back, s.camera.camera(mesh.bounds, 48, 40),
                        s.light_model.to_light_model())
    got = s.render()
    np.testing.assert_array_equal(got.rgba8, want.rgba8)
    # the eye is below the plane: its back faces show, lit with the back material
    assert not np.array_equal(Scene.from_dict({**s.to_dict(), "objects": [
        {k: v for k, v in s.to_dict()["objects"][0].items() if k != "back_material"}]}).render().rgba8, got.rgba8)
    out = tmp_path / "o.png"
    assert main(["render", str(p), "-o", str(out)]) == 0
    np.testing.assert_array_equal(np.asarray(Image.open(out))[..., :3], got.rgba8[..., :3])


def same_material(a, b) -> bool:
    return all(np.array_equal(getattr(a, k), getattr(b, k))
               for k in ("ambient", "diffuse", "specular", "emission", "shininess"))


def dataclasses_replace(m, **kw):
    import dataclasses

    return dataclasses.replace(m, **kw)


def test_back_material_errors_name_the_key(tmp_path):
    with pytest.raises(SceneError, match=r"objects\[0\]\.back_material\.shininess: 200 is greater"):
        Scene.from_dict({"objects": [{"mesh": "cube", "back_material": {"shininess": 200}}]})
    # color is the same shorthand as the front's: diffuse, and ambient 0.2 × color
    (part,) = Scene.from_dict({"objects": [{"mesh": "cube", "back_material": {"color": [1, 0.5, 0]}}]}).parts()
    assert np.array_equal(part.back_material.diffuse, [1, 0.5, 0, 1])
    assert np.array_equal(part.back_material.ambient, [0.2, 0.1, 0, 1])
    with pytest.raises(SceneError, match=r"objects\[0\]\.back_material: Additional properties.*'glow'"):
        Scene.from_dict({"objects": [{"mesh": "cube", "back_material": {"glow": 1}}]})


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_back_material_with_vertex_colours_is_gls_colour_material_on_both_sides(tmp_path, shading):
    """glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE): the vertex colour c is
    both sides' ambient and diffuse; the back's emission and specular stay its own. A quad
    (normal +y) seen and lit from below, two-sided: N = -y faces the light, N·L = 1, so
    the back colour is e_back + c · 1 (no ambient, no specular)."""
    ply = tmp_path / "quad.ply"
    ply.write_text("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                   "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
                   "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
                   "0 0 0 128 64 0\n0 0 1 128 64 0\n1 0 1 128 64 0\n1 0 0 128 64 0\n3 0 1 2\n3 0 2 3\n")
    d = {"shading": shading, "size": [32, 32], "objects": [{
        "mesh": str(ply), "material": {"emission": [0.3, 0.0, 0.0], "specular": [0, 0, 0]},
        "back_material": {"emission": [0.0, 0.0, 0.5]}}],
         "light_model": {"ambient": [0, 0, 0], "two_side": True},
         "lights": [{"type": "directional", "direction": [0, -1, 0], "ambient": [0, 0, 0]}],
         "camera": {"eye": [0.5, -2.0, 0.6]}}
    frame = Scene.from_dict(d).render()
    got = frame.rgba8[frame.mask][:, :3].astype(int)
    want = np.rint(np.float32([128 / 255, 64 / 255, 0.5]) * 255)
    assert frame.mask.sum() > 50 and np.abs(got - want).max() <= 1
    # one-sided: the front material (e_front + c · max(N·L, 0) = e_front: N = +y faces away)
    d["light_model"]["two_side"] = False
    frame = Scene.from_dict(d).render()
    assert np.abs(frame.rgba8[frame.mask][:, :3].astype(int) - [round(0.3 * 255), 0, 0]).max() <= 1


def test_default_lights_false_is_no_light(tmp_path):
    d = {"objects": [{"mesh": "sphere", "detail": 12, "material": {"emission": [0.2, 0.1, 0.0]}}],
         "size": [24, 24], "light_model": {"ambient": [0, 0, 0]}}
    lit = Scene.from_dict(d)
    dark = Scene.from_dict({**d, "default_lights": False})
    assert len(lit.light_objects()) == 1 and dark.light_objects() == []
    assert dark.to_dict()["default_lights"] is False and "default_lights" not in lit.to_dict()
    img = dark.render()
    covered = img.mask
    # no light, no global ambient: emission only (0.2, 0.1, 0) on every covered pixel
    assert covered.any()
    assert set(map(tuple, img.rgba8[covered][:, :3].tolist())) == {(51, 26, 0)}
    # given lights are used whatever default_lights says
    assert len(Scene.from_dict({**d, "default_lights": False, "lights": [{"type": "point"}]}).light_objects()) == 1


def test_gl_rules_store_the_numbers_in_float32_as_gl_does():
    import dataclasses

    d = {"objects": [{"mesh": "torus", "detail": 16,
                      "material": {"diffuse": [0.7, 0.3, 0.1], "specular": [0.3, 0.3, 0.3], "shininess": 33.3},
                      "back_material": {"shininess": 0}}],
         "light_model": {"ambient": [0.1, 0.1, 0.1], "two_side": True},
         "lights": [{"type": "spot", "position": [0.3, 2, 1.1], "direction": [0, -1, -0.4], "cutoff": 33.3,
                     "exponent": 2.2, "attenuation": [1, 0.1, 0.01]}]}
    plain, gl = Scene.from_dict(d), Scene.from_dict({**d, "gl_rules": True})
    assert gl.to_dict()["gl_rules"] is True and "gl_rules" not in plain.to_dict()
    (p,), (g,) = plain.parts(), gl.parts()
    assert p.material.diffuse[0] == 0.7 and g.material.diffuse[0] == float(np.float32(0.7))
    assert g.material.shininess == float(np.float32(33.3))
    # two-sided, one side's shininess 0: GL's (n·h)^0 = exp2(0·log2(n·h)), i.e. the tiny exponent
    from phong.gl._context import _TINY_SHININESS

    assert p.back_material.shininess == 0.0 and g.back_material.shininess == _TINY_SHININESS
    (lt,) = gl.light_objects()
    assert lt.spot_cutoff == float(np.float32(33.3)) and lt.linear_attenuation == float(np.float32(0.1))
    assert gl.light_model_object().ambient[0] == float(np.float32(0.1))
    one_sided = dataclasses.replace(gl, light_model=dataclasses.replace(gl.light_model, two_side=False))
    assert one_sided.parts()[0].back_material.shininess == 0.0


def test_distance_factor_scales_the_fitted_distance():
    from phong.camera import fit_view

    base = {"objects": [{"mesh": "sphere"}], "camera": {"azimuth": 10, "elevation": 5}}
    near = Scene.from_dict({**base, "camera": {**base["camera"], "distance_factor": 0.5}})
    b = near.bounds()
    eye = np.linalg.inv(near.camera.camera(b, 512, 512).view)[:3, 3]
    eye1 = np.linalg.inv(Scene.from_dict(base).camera.camera(b, 512, 512).view)[:3, 3]
    centre = b.mean(axis=0)
    np.testing.assert_allclose(np.linalg.norm(eye - centre), 0.5 * np.linalg.norm(eye1 - centre), rtol=1e-12)
    assert fit_view(b, margin=1.05)["far"] > 0
    with pytest.raises(SceneError, match=r"camera\.distance_factor: 0 is less than or equal to the minimum of 0"):
        Scene.from_dict({**base, "camera": {"distance_factor": 0}})


def test_detail_zero_is_only_an_icosphere_s():
    assert len(Scene.from_dict({"objects": [{"mesh": "icosphere", "detail": 0}]}).parts()[0].mesh.triangles) == 20
    with pytest.raises(SceneError, match=r"objects\[0\]\.detail: 0 is only an icosphere's detail; a sphere's must be >= 1"):
        Scene.from_dict({"objects": [{"mesh": "sphere", "detail": 0}]})
