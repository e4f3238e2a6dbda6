"""`phong render`: the PNG and the per-term images (--terms) are the API's Frame."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from phong import mesh as meshes
from phong.cli import build_parser, main
from phong.commands.render import auto_camera, build_scene
from phong.frame import TERMS
from phong.lighting import Light, LightModel, Material
from phong.pipeline import Renderer

ARGS = ["torus", "--detail", "16", "--size", "64x48", "--shading", "phong",
        "--light", "directional:dir=1,1,1", "--light", "point:pos=0,2,1:att=1,0.2,0:color=1,0.5,0.2",
        "--color", "0.2,0.5,0.9", "--emission", "0.1,0,0", "--shininess", "40"]


def _read(path) -> np.ndarray:
    return np.asarray(Image.open(path))


def test_terms_writes_four_images_beside_the_output(tmp_path, capsys):
    out = tmp_path / "t.png"
    assert main(["render", *ARGS, "-o", str(out), "--terms"]) == 0
    printed = capsys.readouterr().out.split()
    paths = [out] + [tmp_path / f"t_{name}.png" for name in TERMS]
    for p in paths:
        assert p.exists() and str(p) in printed

    frame = build_scene(build_parser().parse_args(["render", *ARGS])).render(terms=True)
    np.testing.assert_array_equal(_read(out), frame.rgba8)
    mask = frame.mask
    for name in TERMS:
        img = _read(tmp_path / f"t_{name}.png")
        np.testing.assert_array_equal(img[mask], frame.term_rgba8(name)[mask], err_msg=name)
        # the same opaque background as the colour image (--background default 0.08,0.08,0.1,1)
        assert np.all(img[~mask] == (20, 20, 26, 255)), name
    # what the term images hold: emission is the constant (0.1, 0, 0) on the mesh
    em = _read(tmp_path / "t_emission.png")
    assert np.all(em[mask][:, :3] == (26, 0, 0)) and np.all(em[:, :, 3] == 255)
    # the terms (unclamped, summed over lights) add up to the colour where nothing saturates
    total = sum(frame.terms[n][..., :3] for n in TERMS)
    ok = mask & np.all(total < 1.0, axis=-1)
    np.testing.assert_allclose(total[ok], frame.color[ok][:, :3], atol=1e-5)


def test_without_terms_writes_one_image(tmp_path, capsys):
    out = tmp_path / "one.png"
    assert main(["render", *ARGS, "-o", str(out)]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["one.png"]


def test_render_equals_the_api_with_the_documented_defaults(tmp_path, capsys):
    """The options map onto Renderer.render as documented (a guard for the shared option code)."""
    out = tmp_path / "s.png"
    assert main(["render", "sphere", "--size", "40x30", "-o", str(out)]) == 0
    mesh = meshes.uv_sphere(slices=48, stacks=24)
    material = Material(ambient=tuple(0.2 * c for c in (0.8, 0.3, 0.2)), diffuse=(0.8, 0.3, 0.2, 1.0),
                        specular=(0.5, 0.5, 0.5), emission=(0, 0, 0), shininess=32.0)
    frame = Renderer(40, 30).render(
        mesh, [Light.directional((1, 1, 2))], material, camera=auto_camera(mesh, 40, 30, 40.0),
        shading="phong", light_model=LightModel(ambient=(0.2, 0.2, 0.2)),
        background=(0.08, 0.08, 0.1, 1), normal_weights="angle", terms=False)
    np.testing.assert_array_equal(_read(out), frame.rgba8)


def test_render_and_explain_share_the_scene_options():
    parser = build_parser()
    sub = parser._subparsers._group_actions[0].choices  # the subcommand parsers

    def options(p):
        return {s for a in p._actions for s in a.option_strings} - {"-h", "--help"}

    render, explain = options(sub["render"]), options(sub["explain"])
    assert render - explain == {"-o", "--output", "--terms", "--transparent", "--save-scene"}
    assert explain - render == {"--pixel", "--json"}


@pytest.mark.parametrize("bad, message", [(["--shininess", "200"], "--shininess"),
                                          (["--size", "0x4"], "--size"),
                                          (["--light", "area:pos=1,1,1"], "--light kind")])
def test_bad_options_are_one_line_errors(bad, message, tmp_path, capsys):
    assert main(["render", "cube", "-o", str(tmp_path / "x.png"), *bad]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1
