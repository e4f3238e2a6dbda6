"""phong explain: its numbers are the renderer's own, and the total is the pixel written."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from phong import mesh as meshes
from phong.cli import main
from phong.explain import explain
from phong.lighting import Light, LightModel, Material
from phong.mesh import Mesh
from phong.pipeline import Camera, Renderer
from phong.transforms import look_at

SHADINGS = ("flat", "gouraud", "phong")


# ---------------------------------------------------------------------------
# Random scenes: meshes with and without normals, open surfaces (back faces),
# every light type, every light-model switch.


def _box_without_normals() -> Mesh:
    v = np.array([[x, y, z] for x in (-1, 1) for y in (-0.5, 0.5) for z in (-0.3, 0.3)], float)
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    return Mesh(v, [t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))])


MESHES = {
    "sphere": lambda: meshes.uv_sphere(slices=10, stacks=6),
    "torus": lambda: meshes.torus(rings=12, sides=6),
    "open_cylinder": lambda: meshes.cylinder(slices=9, caps=False),
    "plane": lambda: meshes.plane(size=2.0, divisions=3),
    "box": _box_without_normals,
}


def _color(rng, lo=0.0, hi=1.0):
    return tuple(rng.uniform(lo, hi, 3))


def _random_light(rng) -> Light:
    kind = rng.choice(["directional", "point", "spot", "directional_spot"])
    kw = dict(ambient=_color(rng, 0, 0.3), diffuse=_color(rng, 0.2, 1.2),
              specular=_color(rng, 0.2, 1.2))
    pos = tuple(rng.uniform(-3, 3, 3))
    if kind == "directional":
        return Light.directional(pos, **kw)
    att = (rng.uniform(0.2, 1.5), rng.uniform(0, 0.5), rng.uniform(0, 0.3))
    if kind == "point":
        return Light.point(pos, attenuation=att, **kw)
    if kind == "spot":
        return Light.spot(pos, tuple(-np.asarray(pos) + rng.normal(0, 0.5, 3)),
                          cutoff=rng.uniform(10, 90), exponent=rng.uniform(0, 30), attenuation=att,
                          **kw)
    # a cone on a directional light (docs/GL-SEMANTICS.md §1: the cone applies to w = 0 too)
    return Light(position=(*pos, 0.0), spot_direction=tuple(rng.normal(0, 1, 3)),
                 spot_cutoff=rng.uniform(30, 90), spot_exponent=rng.uniform(0, 5), **kw)


def _random_material(rng) -> Material:
    return Material(ambient=(*_color(rng, 0, 0.5), 1.0), diffuse=(*_color(rng), rng.uniform(0.3, 1)),
                    specular=(*_color(rng), 1.0), emission=(*_color(rng, 0, 0.2), 1.0),
                    shininess=float(rng.choice([0.0, 1.0, rng.uniform(1, 128)])))


def random_scene(seed: int, shading: str):
    rng = np.random.default_rng(seed)
    name = list(MESHES)[seed % len(MESHES)]
    model = LightModel(ambient=(*_color(rng, 0, 0.4), 1.0), local_viewer=bool(rng.integers(2)),
                       two_side=bool(rng.integers(2)), separate_specular=bool(rng.integers(2)),
                       specular_model=str(rng.choice(["blinn", "phong"])))
    lights = [_random_light(rng) for _ in range(int(rng.integers(1, 4)))]
    eye = rng.normal(0, 1, 3)
    eye = 3.2 * eye / np.linalg.norm(eye) + np.array([0, 0.3, 0])
    camera = Camera.look_at(tuple(eye), (0, 0, 0), fovy=50, near=0.5, far=10)
    frame = Renderer(48, 40).render(MESHES[name](), lights, _random_material(rng), camera=camera,
                                    shading=shading, light_model=model,
                                    back_material=_random_material(rng) if rng.integers(2) else None)
    return frame, rng


@pytest.mark.parametrize("shading", SHADINGS)
@pytest.mark.parametrize("seed", range(12))
def test_total_equals_rendered_pixel(seed, shading):
    frame, rng = random_scene(seed, shading)
    ys, xs = np.nonzero(frame.mask)
    assert len(xs) > 20
    for i in rng.choice(len(xs), size=12, replace=False):
        x, y = int(xs[i]), int(ys[i])
        e = explain(frame, x, y)
        assert e.matches, (x, y, e.color, frame.color[y, x])
        np.testing.assert_array_equal(e.color, frame.color[y, x])
        for name, img in frame.terms.items():
            np.testing.assert_array_equal(e.terms[name], img[y, x], err_msg=name)
        assert e.rgba8 == tuple(frame.rgba8[y, x])
        assert e.triangle == frame.triangle[y, x]
        np.testing.assert_array_equal(e.bary, frame.bary[y, x])


@pytest.mark.parametrize("shading", SHADINGS)
@pytest.mark.parametrize("options", [
    dict(cull="back"), dict(cull="front", light_model=LightModel(two_side=True)),
    dict(lights_in_eye_space=True), dict(model_matrix=np.diag([1.5, 0.5, 1.0, 1.0])),
    dict(terms=False)], ids=["cull_back", "cull_front", "eye_lights", "nonuniform_scale", "no_terms"])
def test_total_equals_pixel_with_render_options(options, shading):
    torus = meshes.torus(rings=12, sides=8)
    lights = [Light.point((1, 1, 2)), Light.spot((0, 2, 1), (0, -1, -0.5), cutoff=40)]
    frame = Renderer(48, 48).render(torus, lights, Material.plastic((0.5, 0.7, 0.2)), shading=shading,
                                    camera=Camera.look_at((0, 1.5, 2.5)), **options)
    ys, xs = np.nonzero(frame.mask)
    for i in range(0, len(xs), max(1, len(xs) // 25)):
        assert explain(frame, int(xs[i]), int(ys[i])).matches


@pytest.mark.parametrize("shading", SHADINGS)
@pytest.mark.parametrize("seed", range(6))
def test_per_light_terms_add_up(seed, shading):
    """Global ambient + each light's terms = the point's totals; before_clamp clamps to color."""
    frame, rng = random_scene(100 + seed, shading)
    ys, xs = np.nonzero(frame.mask)
    for i in rng.choice(len(xs), size=5, replace=False):
        e = explain(frame, int(xs[i]), int(ys[i]))
        for p in e.points:
            amb = p.global_ambient[:3] + sum(lt.ambient[:3] for lt in p.lights)
            np.testing.assert_allclose(amb, p.ambient[:3], rtol=1e-5, atol=1e-6)
            for term in ("diffuse", "specular"):
                s = sum(getattr(lt, term)[:3] for lt in p.lights)
                np.testing.assert_allclose(s, getattr(p, term)[:3], rtol=1e-5, atol=1e-6)
            np.testing.assert_allclose(p.unclamped[:3], (p.emission + p.ambient + p.diffuse
                                                          + p.specular)[:3], rtol=1e-6, atol=1e-7)
            for lt in p.lights:
                assert 0.0 <= lt.spot <= 1.0 and lt.attenuation > 0.0
                if lt.n_dot_l <= 0:
                    assert not np.any(lt.diffuse[:3]) and not np.any(lt.specular[:3])
        # the sum of the stored (float32) terms: the clamped colour to float32 rounding
        np.testing.assert_allclose(np.clip(e.before_clamp[:3], 0, 1), e.color[:3], atol=3e-7)
        assert sum(e.weights) == pytest.approx(1.0, abs=1e-6)


# ---------------------------------------------------------------------------
# Hand-computed cases.


def _facing_plane(shading="phong", **kw):
    """A plane in z = 0 facing a camera at (0, 0, 3): eye space = world space shifted by −3 in z."""
    plane = meshes.plane(size=2.0, divisions=2, axis="z")
    cam = Camera.look_at((0, 0, 3), (0, 0, 0), fovy=40, near=1, far=10)
    return Renderer(32, 32).render(plane, camera=cam, shading=shading, **kw)


def test_worked_value_of_the_reference():
    """docs/GL-SEMANTICS.md §5: light (1,1,1,0), shininess 50, n = (0,0,1): N·L 0.57735, N·H 0.88807, 0.5045."""
    frame = _facing_plane(lights=[Light(position=(1, 1, 1, 0))],
                          material=Material(specular=(1, 1, 1, 1), shininess=50))
    e = explain(frame, 16, 16)
    (p,) = e.points
    (lt,) = p.lights
    assert lt.kind == "directional" and lt.S_name == "H"
    np.testing.assert_allclose(lt.L, np.ones(3) / math.sqrt(3), atol=1e-6)
    assert lt.n_dot_l == pytest.approx(0.57735, abs=1e-5)
    assert lt.n_dot_s == pytest.approx(0.88807, abs=1e-5)
    assert lt.attenuation == 1.0 and lt.spot == 1.0 and lt.distance == math.inf
    np.testing.assert_allclose(e.color[:3], 0.5045, atol=1e-4)
    np.testing.assert_allclose(p.global_ambient[:3], 0.04, atol=1e-7)
    np.testing.assert_allclose(lt.diffuse[:3], 0.8 * 0.57735, atol=1e-5)
    np.testing.assert_allclose(lt.specular[:3], 0.88807 ** 50, rtol=1e-3)


def test_textbook_phong_reports_R_and_R_dot_V():
    frame = _facing_plane(lights=[Light.directional((0, 1, 1))],
                          material=Material(specular=(1, 1, 1, 1), shininess=10),
                          light_model=LightModel(specular_model="phong"))
    (lt,) = explain(frame, 16, 16).points[0].lights
    assert lt.S_name == "R"
    s = 1 / math.sqrt(2)
    np.testing.assert_allclose(lt.S, [0, -s, s], atol=1e-6)  # R = 2(n·L)n − L
    assert lt.n_dot_s == pytest.approx(s, abs=1e-6)  # R·V with V = (0, 0, 1)


def test_point_light_attenuation_and_spot_by_hand():
    """A spot 2 above the plane's centre, aimed down: d = 2 at the centre, spot 1; 0 outside."""
    k = (0.5, 0.25, 0.125)
    light = Light.spot((0, 0, 2), (0, 0, -1), cutoff=10, exponent=3, attenuation=k)
    frame = _facing_plane(lights=[light], light_model=LightModel(local_viewer=True))
    e = explain(frame, 16, 16)
    (lt,) = e.points[0].lights
    d = np.linalg.norm(np.array([0, 0, -1.0]) - e.position)  # light at eye (0, 0, −1)
    assert lt.distance == pytest.approx(d, rel=1e-5)
    assert lt.attenuation == pytest.approx(1 / (k[0] + k[1] * d + k[2] * d * d), rel=1e-5)
    assert lt.spot == pytest.approx(float(-lt.L @ np.array([0, 0, -1.0])) ** 3, rel=1e-4)
    corner = explain(frame, 2, 2)
    (lc,) = corner.points[0].lights
    assert lc.spot == 0.0 and not np.any(lc.diffuse[:3])
    np.testing.assert_allclose(corner.points[0].V, -corner.position / np.linalg.norm(corner.position),
                               atol=1e-6)


def test_flat_uses_centroid_and_face_normal():
    sphere = meshes.uv_sphere(slices=8, stacks=4)
    cam = Camera.look_at((0.3, 0.5, 3), (0, 0, 0), fovy=40, near=1, far=10)
    frame = Renderer(40, 40).render(sphere, camera=cam, shading="flat")
    e = explain(frame, 20, 18)
    mv = look_at((0.3, 0.5, 3), (0, 0, 0))
    corners = sphere.vertices[sphere.triangles[e.triangle]] @ mv[:3, :3].T + mv[:3, 3]
    np.testing.assert_allclose(e.position, corners.mean(axis=0), atol=1e-5)
    n = np.cross(corners[1] - corners[0], corners[2] - corners[0])
    np.testing.assert_allclose(e.normal, n / np.linalg.norm(n), atol=1e-5)
    assert len(e.points) == 1 and e.points[0].label == "centroid"


def test_gouraud_lights_the_three_vertices_and_interpolates():
    torus = meshes.torus(rings=10, sides=6)
    frame = Renderer(40, 40).render(torus, shading="gouraud",
                                    material=Material.plastic((0.9, 0.2, 0.1), shininess=8),
                                    light_model=LightModel(separate_specular=True))
    ys, xs = np.nonzero(frame.mask)
    e = explain(frame, int(xs[len(xs) // 2]), int(ys[len(ys) // 2]))
    assert [p.label for p in e.points] == [f"vertex {v}" for v in e.vertices]
    np.testing.assert_array_equal(e.weights, e.bary)
    prim = sum(b * p.primary for b, p in zip(e.bary, e.points, strict=True))
    sec = sum(b * p.secondary for b, p in zip(e.bary, e.points, strict=True))
    np.testing.assert_allclose(e.primary, prim, atol=1e-6)
    np.testing.assert_allclose(e.secondary, sec, atol=1e-6)
    np.testing.assert_allclose(np.clip(prim + sec, 0, 1), e.color, atol=1e-6)


def test_phong_renormalizes_the_interpolated_normal():
    sphere = meshes.uv_sphere(slices=6, stacks=4)
    frame = Renderer(40, 40).render(sphere, shading="phong")
    ys, xs = np.nonzero(frame.mask)
    e = explain(frame, int(xs[len(xs) // 3]), int(ys[len(ys) // 3]))
    assert np.linalg.norm(e.normal_interpolated) < 1.0  # the chord of a coarse sphere
    assert np.linalg.norm(e.normal) == pytest.approx(1.0, abs=1e-6)
    np.testing.assert_allclose(e.normal, e.normal_interpolated / np.linalg.norm(e.normal_interpolated),
                               atol=1e-6)
    np.testing.assert_allclose(e.points[0].n, e.normal, atol=0)


@pytest.mark.parametrize("shading", SHADINGS)
def test_two_sided_back_face_uses_minus_n_and_back_material(shading):
    cyl = meshes.cylinder(radius=0.8, height=1.6, slices=24, caps=False)
    cam = Camera.look_at((0, 2.6, 2.6), (0, 0, 0), fovy=40, near=0.5, far=10)
    back = Material(ambient=(0, 0, 0.2, 1), diffuse=(0, 0, 1, 1))
    frame = Renderer(64, 64).render(cyl, [Light.directional((0.4, 1, 0.8))], camera=cam,
                                    shading=shading, light_model=LightModel(two_side=True),
                                    back_material=back)
    e = explain(frame, 32, 22)  # inside the far wall, seen through the opening
    assert not e.front_facing
    for p in e.points:
        assert p.back
        np.testing.assert_array_equal(p.n_used, -p.n)
    assert e.matches and e.color[2] > e.color[0]


# ---------------------------------------------------------------------------
# Output formats and the CLI.


def test_json_and_table():
    frame = _facing_plane(lights=[Light.directional((0, 0, 1)), Light.point((0, 1, 2))])
    e = explain(frame, 10, 12)
    d = json.loads(e.to_json())
    assert d["matches"] is True and d["x"] == 10 and d["y"] == 12
    assert d["points"][0]["lights"][0]["distance"] is None  # directional: infinite
    assert d["points"][0]["lights"][1]["distance"] > 0
    assert len(d["color"]) == 4 and d["rgba8"] == list(e.rgba8)
    text = e.table()
    for word in ("triangle", "light 0 (directional)", "light 1 (point)", "N.L", "N.H", "att",
                 "spot", "sum before", "(matches)"):
        assert word in text


def test_explain_rejects_background_and_outside_pixels():
    frame = _facing_plane()
    with pytest.raises(ValueError, match="background"):
        explain(frame, 0, 0)
    with pytest.raises(ValueError, match="pixels must lie"):
        explain(frame, 32, 5)


SCENE = ["sphere", "--detail", "12", "--size", "64x48", "--shading", "gouraud",
         "--light", "point:pos=2,2,2:att=1,0.1,0", "--light", "spot:pos=0,3,1:cutoff=40:exponent=2",
         "--two-side", "--separate-specular", "--shininess", "20"]


def test_cli_json_matches_the_png_phong_render_writes(tmp_path, capsys):
    from PIL import Image

    out = tmp_path / "r.png"
    assert main(["render", *SCENE, "-o", str(out)]) == 0
    png = np.asarray(Image.open(out))
    capsys.readouterr()
    for x, y in ((32, 24), (28, 20), (40, 30)):
        assert main(["explain", *SCENE, "--pixel", f"{x},{y}", "--json"]) == 0
        d = json.loads(capsys.readouterr().out)
        assert d["matches"] and d["shading"] == "gouraud"
        assert tuple(d["rgba8"]) == tuple(png[y, x])


def test_cli_table(capsys):
    assert main(["explain", *SCENE, "--pixel", "32,24"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("pixel (32, 24)") and "(matches)" in out and "vertex" in out


@pytest.mark.parametrize("pixel, message", [("0,0", "background"), ("64,10", "must lie"),
                                             ("3", "two integers"), ("a,b", "two integers")])
def test_cli_errors(pixel, message, capsys):
    assert main(["explain", *SCENE, "--pixel", pixel]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1


def _examples(text: str) -> list[list[str]]:
    """The `phong explain ...` command lines of a help text or a Markdown sh block."""
    import shlex

    joined = text.replace("\\\n", " ")
    return [shlex.split(line.strip(), comments=True)[1:] for line in joined.splitlines()
            if line.strip().startswith("phong explain")]


def test_cli_help_and_tutorial_examples_run(capsys):
    from pathlib import Path

    from phong.commands.explain import EXAMPLES

    tutorial = (Path(__file__).resolve().parents[1] / "docs" / "tutorial.md").read_text()
    examples = _examples(EXAMPLES) + _examples(tutorial)
    assert len(examples) >= 5
    for args in examples:
        assert main(args) == 0, args
        out = capsys.readouterr().out
        assert json.loads(out)["matches"] if "--json" in args else "(matches)" in out
        if "cutoff=3" in " ".join(args):  # the vanishing spot: zero at all three vertices
            assert out.count("spot = 0.0000") == 3 and "Gouraud" in out
