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
