"""The gallery: each figure shows what its caption says, checked numerically on its frames."""

from __future__ import annotations

import colorsys
import re
from pathlib import Path

import numpy as np
import pytest

from phong import figures
from phong.cli import main
from phong.explain import explain

ROOT = Path(__file__).resolve().parents[1]
_CACHE: dict[str, figures.Figure] = {}


def fig(name: str) -> figures.Figure:
    if name not in _CACHE:
        _CACHE[name] = figures.build(name)
    return _CACHE[name]


def on(frame, term=None, channel=slice(0, 3)):
    """Values of the frame's colour (or a term) at covered pixels, (P, k)."""
    img = frame.color if term is None else frame.terms[term]
    return img[frame.mask][:, channel]


def test_lecture_order_and_every_topic():
    assert list(figures.FIGURES) == [
        "terms", "light_angles", "shininess", "phong_blinn", "light_types", "attenuation", "spot",
        "shading_modes", "spot_gouraud", "normal_weights", "rgba", "two_sided", "eight_lights"]


def test_terms_sum_to_the_pixel():
    f = fig("terms").data["frame"]
    total = sum(on(f, t) for t in ("emission", "ambient", "diffuse", "specular"))
    np.testing.assert_allclose(np.clip(total, 0, 1), on(f), atol=1e-6)
    for constant in ("emission", "ambient"):
        assert np.ptp(on(f, constant), axis=0).max() == 0.0
    assert on(f, "diffuse").min() == 0.0 and on(f, "diffuse").max() > 0.5  # N·L from 0 up
    spec = on(f, "specular")[:, 0]
    assert spec.max() > 0.9 and np.mean(spec > 0.1) < 0.3  # a highlight, not a wash
    np.testing.assert_allclose(on(f, "emission")[0], [0.05, 0.05, 0.2], atol=1e-7)


def test_light_angles_lit_part_shrinks_and_moves_toward_the_light():
    panels = fig("light_angles").panels
    lit = [np.mean(on(p.frame, "diffuse")[:, 0] > 0) for p in panels]
    assert all(a > b for a, b in zip(lit, lit[1:], strict=False)), lit
    assert lit[0] > 0.99 and lit[-1] == 0.0  # from the eye: all lit; from behind: none
    xs = []
    for p in panels[:3]:  # 0°, 45°, 90°: the diffuse centroid moves right
        d = p.frame.terms["diffuse"][..., 0]
        xs.append(float((d * np.arange(d.shape[1])).sum() / d.sum()))
    assert xs[0] < xs[1] < xs[2]


def test_highlight_area_shrinks_monotonically_with_shininess():
    f = fig("shininess")
    areas = [int(np.sum(on(p.frame, "specular")[:, 0] > 0.2)) for p in f.panels]
    assert f.data["shininess"] == (1, 5, 10, 50, 100, 128)
    assert all(a > b for a, b in zip(areas, areas[1:], strict=False)), areas
    assert areas[-1] > 0
    peaks = [on(p.frame, "specular")[:, 0].max() for p in f.panels]
    np.testing.assert_allclose(peaks, 0.8, atol=0.01)  # the peak stays k_s·s_l


def _extent(spec: np.ndarray, t: float = 0.5) -> tuple[int, int]:
    ys, xs = np.nonzero(spec > t)
    return int(np.ptp(xs)) + 1, int(np.ptp(ys)) + 1


def test_phong_and_blinn_agree_near_the_viewer_and_differ_at_grazing_angles():
    frames = fig("phong_blinn").data["frames"]

    def spec(model, k):
        return frames[(model, k)].terms["specular"][..., 0]

    diff = [np.abs(spec("phong", k) - spec("blinn", k)).mean() for k in range(3)]
    assert diff[0] < 0.002 and diff[1] > 5 * diff[0] and diff[2] > 50 * diff[0], diff
    # sphere, light 120° off: Phong's highlight stretches along the limb (taller than Blinn's)
    assert _extent(spec("phong", 1))[1] > 1.5 * _extent(spec("blinn", 1))[1]
    # floor at a grazing angle: Blinn's highlight is a narrow streak, Phong's a wide patch
    assert _extent(spec("blinn", 2))[0] < 0.5 * _extent(spec("phong", 2))[0]


def test_light_types_on_the_floor():
    f = fig("light_types")
    n_floor = f.data["floor_triangles"]
    floor = {}
    for kind, fr in f.data["frames"].items():
        sel = fr.mask & (fr.triangle < n_floor)
        floor[kind] = fr.terms["diffuse"][sel][:, 0]
    assert np.ptp(floor["directional"]) < 1e-6  # one L, one N: evenly lit
    assert np.ptp(floor["point"]) > 0.2 and floor["point"].min() > 0  # varies, never zero
    dark = np.mean(floor["spot"] == 0)
    assert 0.3 < dark < 0.95  # a lit disc in a dark floor
    spot = figures.LIGHT_TYPES["spot"]
    fr = f.data["frames"]["spot"]
    ys, xs = np.nonzero(fr.mask & (fr.terms["diffuse"][..., 0] > 0))
    for i in np.linspace(0, len(xs) - 1, 12).astype(int):
        (lt,) = explain(fr, int(xs[i]), int(ys[i])).points[0].lights
        assert lt.spot > 0 and np.degrees(np.arccos(lt.spot ** (1 / spot.spot_exponent))) <= 25.0 + 1e-3


def test_attenuation_follows_the_formula():
    f = fig("attenuation")
    frames = f.data["frames"]
    none = frames[(1.0, 0.0, 0.0)]
    means = {k: on(fr)[:, 0].mean() for k, fr in frames.items()}
    assert means[(1.0, 0.0, 0.0)] > means[(1.0, 0.7, 0.0)] > means[(1.0, 0.0, 0.7)]
    assert frames[(0.25, 0.25, 0.2)].color[..., 0].max() == 1.0  # k0 < 1: saturates
    ys, xs = np.nonzero(none.mask)
    for i in np.linspace(0, len(xs) - 1, 8).astype(int):
        x, y = int(xs[i]), int(ys[i])
        for k, fr in frames.items():
            (lt,) = explain(fr, x, y).points[0].lights
            d = lt.distance
            assert lt.attenuation == pytest.approx(1 / (k[0] + k[1] * d + k[2] * d * d), rel=1e-5)
            ratio = fr.terms["diffuse"][y, x, 0] / none.terms["diffuse"][y, x, 0]
            assert ratio == pytest.approx(lt.attenuation, rel=1e-4)


def test_spot_cutoff_sets_the_cone_and_exponent_only_fades_it():
    data = fig("spot").data
    lit = [int(np.sum(on(fr, "diffuse")[:, 0] > 0)) for fr in data["cutoff_frames"].values()]
    assert lit[0] < lit[1] < lit[2]
    exp_frames = list(data["exponent_frames"].values())
    cones = [fr.terms["diffuse"][..., 0] > 0 for fr in exp_frames]
    assert all(np.array_equal(cones[0], c) for c in cones[1:])  # the cone stays the same
    assert np.array_equal(cones[0], data["cutoff_frames"][35.0].terms["diffuse"][..., 0] > 0)
    # off-axis brightness falls as the exponent grows
    ys, xs = np.nonzero(cones[0])
    far = np.argmax(np.hypot(xs - xs.mean(), ys - ys.mean()))
    vals = [fr.terms["diffuse"][ys[far], xs[far], 0] for fr in exp_frames]
    assert vals[0] > vals[1] > vals[2] > 0
    # the edge is hard with exponent 0: inside the cone the spot factor is 1
    fr = exp_frames[0]
    e = explain(fr, int(xs[far]), int(ys[far]))
    assert e.points[0].lights[0].spot == 1.0


def test_flat_is_constant_per_triangle_and_gouraud_differs_from_phong():
    frames = fig("shading_modes").data["frames"]
    flat = frames["flat"]
    tri = flat.triangle[flat.mask]
    col = on(flat)
    for t in np.unique(tri):
        assert np.ptp(col[tri == t], axis=0).max() == 0.0
    assert len(np.unique(tri)) > 50
    g, p = frames["gouraud"], frames["phong"]
    assert np.array_equal(g.mask, p.mask)
    d = np.abs(on(g) - on(p)).max(axis=1)
    assert np.mean(d > 0.1) > 0.01  # the highlight moves and changes shape
    for fr in (g, p):
        tri = fr.triangle[fr.mask]
        t = np.bincount(tri).argmax()
        assert np.ptp(on(fr)[tri == t], axis=0).max() > 0  # smooth: varies inside a triangle


def test_gouraud_spot_edge_differs_from_phong_where_the_tessellation_is_coarse():
    frames = fig("spot_gouraud").data["frames"]
    for spot in figures.SPOTS_ON_PLANE:
        coarse = frames[(spot, "Gouraud, 4×4 quads")].terms["diffuse"][..., 0]
        phong = frames[(spot, "Phong, 4×4 quads")].terms["diffuse"][..., 0]
        fine = frames[(spot, "Gouraud, 64×64 quads")].terms["diffuse"][..., 0]
        lit = phong > 0
        assert lit.sum() > 100
        # Phong's edge is the cone: zero outside; Gouraud's smears across whole triangles
        err_coarse = np.abs(coarse - phong).mean()
        err_fine = np.abs(fine - phong).mean()
        assert err_coarse > 3 * err_fine, (spot, err_coarse, err_fine)
        assert np.mean((coarse > 0) != lit) > 0.02
    between = frames[("spot between vertices", "Gouraud, 4×4 quads")].terms["diffuse"]
    assert not np.any(between[..., :3])  # no vertex inside the cone: the spot vanishes


def test_normal_weightings_differ_on_the_box():
    data = fig("normal_weights").data
    n = data["normals"]
    np.testing.assert_allclose(np.abs(n["angle"]), 1 / np.sqrt(3), atol=1e-12)
    for a, b in (("uniform", "area"), ("uniform", "angle"), ("area", "angle")):
        cos = np.clip(np.sum(n[a] * n[b], axis=1), -1, 1)
        assert np.degrees(np.arccos(cos)).max() > 15, (a, b)
        diff = np.abs(data["frames"][a].color - data["frames"][b].color).max()
        assert diff > 0.1, (a, b)


def test_rgba_is_component_wise_white_on_red_gives_1_0_0_1():
    frames = fig("rgba").data["frames"]
    red = frames["white light, red object"]
    px = red.color[red.mask]
    assert not np.any(px[:, 1:3]) and np.all(px[:, 3] == 1.0)
    y, x = np.unravel_index(np.argmax(red.color[..., 0]), red.mask.shape)
    np.testing.assert_allclose(red.color[y, x], [1, 0, 0, 1], atol=1e-3)
    assert tuple(red.rgba8[y, x]) == (255, 0, 0, 255)
    for name in ("red light, white object", "yellow light, magenta object"):
        np.testing.assert_array_equal(frames[name].color, red.color)  # the same products
    black = frames["green light, red object"]
    assert not np.any(black.color[black.mask][:, :3])


def test_two_sided_lighting_changes_only_back_faces():
    frames = fig("two_sided").data["frames"]
    one, same, blue = (frames[k] for k in ("one-sided", "two-sided, same material",
                                           "two-sided, blue back material"))
    back = one.mask & ~one.info["front_facing"][np.maximum(one.triangle, 0)]
    front = one.mask & ~back
    assert back.sum() > 500
    for fr in (same, blue):
        np.testing.assert_array_equal(fr.color[front], one.color[front])
    d_one = one.terms["diffuse"][back][:, :3].mean()
    d_same = same.terms["diffuse"][back][:, :3].mean()
    assert d_one < 0.2 * d_same  # one-sided: the inside is lit with the outward normal
    assert np.all(blue.color[back][:, 2] > blue.color[back][:, 0])
    assert np.all(same.color[back][:, 0] >= same.color[back][:, 2])


def test_eight_lights_add_up_and_each_shows_its_colour():
    data = fig("eight_lights").data
    lights, single = data["lights"], data["single"]
    assert len(lights) == 8
    all8 = data["frames"]["8 lights on a sphere"]
    for term in ("diffuse", "specular", "ambient"):
        if term == "ambient":
            continue  # light ambient is 0; the global ambient is counted once
        total = sum(s.terms[term][..., :3] for s in single)
        np.testing.assert_allclose(total, all8.terms[term][..., :3], atol=1e-5)
    for i, s in enumerate(single):
        d = s.terms["diffuse"][..., :3].sum(-1) + s.terms["specular"][..., :3].sum(-1)
        y, x = np.unravel_index(np.argmax(d), d.shape)
        hue = colorsys.rgb_to_hsv(*all8.color[y, x, :3])[0]
        dist = min(abs(hue - i / 8), 1 - abs(hue - i / 8))
        assert dist < 0.07, (i, hue)


# ---------------------------------------------------------------------------
# The gallery on disk, and the tutorial.


def test_generate_writes_every_png_and_an_index(tmp_path, capsys):
    assert main(["figures", "--out", str(tmp_path)]) == 0
    from PIL import Image

    index = (tmp_path / "index.html").read_text()
    for name in figures.FIGURES:
        png = tmp_path / f"{name}.png"
        assert png.stat().st_size < 150_000
        w, h = Image.open(png).size
        assert 300 < w <= 1100 and 200 < h <= 800
        assert f'src="{name}.png"' in index
    assert index.count("<figcaption>") == len(figures.FIGURES)
    assert len(capsys.readouterr().out.splitlines()) == len(figures.FIGURES)


def test_list_names_every_figure(capsys):
    assert main(["figures", "--list"]) == 0
    names = [line.split()[0] for line in capsys.readouterr().out.splitlines()]
    assert names == list(figures.FIGURES)


def test_only_and_unknown_names(tmp_path, capsys):
    assert main(["figures", "--out", str(tmp_path), "--only", "rgba"]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["index.html", "rgba.png"]
    assert main(["figures", "--out", str(tmp_path), "--only", "nope"]) == 2
    assert "nope" in capsys.readouterr().err


TUTORIAL = ROOT / "docs" / "tutorial.md"


def test_tutorial_shows_every_committed_figure():
    text = TUTORIAL.read_text()
    shown = re.findall(r"\]\(figures/([a-z_]+)\.png\)", text)
    assert shown == list(figures.FIGURES)  # every figure, in the lecture's order
    for name in shown:
        png = ROOT / "docs" / "figures" / f"{name}.png"
        assert png.exists() and png.stat().st_size < 150_000


def test_tutorial_code_runs(tmp_path, monkeypatch):
    """Every ```python block of the tutorial runs, in order, in one namespace."""
    import matplotlib

    matplotlib.use("Agg")
    monkeypatch.chdir(tmp_path)
    blocks = re.findall(r"```python\n(.*?)```", TUTORIAL.read_text(), flags=re.S)
    assert len(blocks) >= len(figures.FIGURES)
    namespace: dict = {}
    for code in blocks:
        exec(compile(code, str(TUTORIAL), "exec"), namespace)
