"""The README's Python examples run as written and give what the text says."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

README = Path(__file__).resolve().parents[1] / "README.md"


def _blocks():
    return re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)


def test_readme_examples_run(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    blocks = _blocks()
    assert len(blocks) >= 2
    ns: dict = {}
    exec(compile(blocks[0], "README-1", "exec"), ns)
    assert ns["frame"].rgba8.shape == (256, 256, 4)
    for name in ("sphere.png", "sphere_ambient.png", "sphere_diffuse.png", "sphere_specular.png",
                 "sphere_emission.png"):
        assert (tmp_path / name).exists()
    ns = {}
    exec(compile(blocks[1], "README-2", "exec"), ns)
    rgba = ns["rgba"]
    assert rgba.shape == (256, 256, 4) and rgba.dtype == np.uint8
    # The teapot is drawn and lit in the middle; the corner is the clear colour (black).
    assert rgba[128, 128, :3].max() > 30 and not rgba[0, 0, :3].any()


def test_readme_scene_file_renders_and_round_trips(tmp_path):
    """The README's scene file is valid, renders, and round-trips through save/load."""
    from phong.scene import Scene

    (toml,) = re.findall(r"```toml\n(.*?)```", README.read_text(), flags=re.S)
    p = tmp_path / "scene.toml"
    p.write_text(toml)
    s = Scene.load(p)
    assert (s.width, s.height, s.antialias, len(s.objects), len(s.lights)) == (400, 300, 3, 2, 2)
    s.width, s.height = 80, 60  # the same scene, smaller, to keep the suite fast
    img = s.image()
    assert img.shape == (60, 80, 4) and (img[..., 3] == 255).all()
    again = Scene.load(s.save(tmp_path / "again.json"))
    np.testing.assert_array_equal(again.image(), img)


def test_readme_gltf_example_has_its_lights_and_camera():
    from phong.gltf import load

    asset = load(README.parent / "docs" / "examples" / "lights.gltf")
    assert len(asset.parts) == 2 and len(asset.cameras) == 1
    assert sorted(("directional", "point", "spot")[
        0 if lt.position[3] == 0 else 2 if lt.spot_cutoff != 180 else 1] for lt in asset.lights) == [
        "directional", "point", "spot"]
    for name in ("scene_file.png", "gltf_lights.png", "turntable.gif"):
        assert (README.parent / "docs" / "images" / name).exists()


def test_readme_texture_example(tmp_path, monkeypatch):
    """The Textures section's example: a checkerboard floor, its highlight white across red
    and white squares (separate specular)."""
    monkeypatch.chdir(tmp_path)
    (block,) = [b for b in _blocks() if "with_texture" in b]
    ns: dict = {}
    exec(compile(block, "README-texture", "exec"), ns)
    rgba = ns["frame"].rgba8.astype(int)
    assert (tmp_path / "floor.png").exists()
    red = (rgba[..., 0] > rgba[..., 1] + 60)
    white = rgba[..., :3].min(axis=2) >= 250
    assert red.sum() > 5000 and white.sum() > 200
