"""The conformance harness without a renderer: scenes, metrics, report, CLI parsing."""

from __future__ import annotations

import json

import numpy as np
import pytest

from phong.conformance import scenes
from phong.conformance.metrics import TARGETS, compare, drawn_mask
from phong.conformance.report import heatmap, side_by_side, write_report
from phong.conformance.runner import CaseResult


def test_generation_is_deterministic_and_serializable():
    a, b = scenes.generate(3, 17), scenes.generate(3, 17)
    assert a.to_json() == b.to_json()
    again = scenes.Scene.from_dict(json.loads(a.to_json()))
    assert again.to_json() == a.to_json()
    assert scenes.generate(3, 18).to_json() != a.to_json()


def test_corpus_covers_every_feature():
    tags = set()
    for s in scenes.corpus(200, seed=0):
        tags.update(s.features())
    for prim in scenes.PRIMITIVES:
        assert prim in tags
    for tag in ("flat", "smooth", "phong", "normals:normalize", "normals:rescale",
                "normals:none", "local_viewer", "two_side", "separate_specular", "cull:back",
                "cull:front", "cw", "light:directional", "light:point", "light:spot",
                "light:directional_spot", "lights:1", "lights:8", "near_clip_floor",
                "material_in_begin_end", "immediate", "arrays", "elements", "perspective",
                "frustum", "ortho", "sub_viewport", "depth_range", "unlit", "glu_sphere",
                "glu_cylinder", "glu_disk", "glu_partial_disk", "glu_normals:flat",
                "load_matrix", "projection_stack"):
        assert tag in tags, tag
    assert any(t.startswith("color_material:") for t in tags)
    spaces = {op.get("space") for s in scenes.corpus(60, seed=0) for op in s.ops
              if op["op"] == "light"}
    assert {"eye", "world", "model", "between_objects"} <= spaces


def test_parameters_stay_in_gl_ranges():
    for s in scenes.corpus(150, seed=1):
        for op in s.ops:
            if op["op"] == "light":
                assert 0 <= op["index"] < 8
                cutoff = op.get("spot_cutoff")
                assert cutoff is None or 0 <= cutoff <= 90 or cutoff == 180
                exponent = op.get("spot_exponent")
                assert exponent is None or 0 <= exponent <= 128
                for k in ("k0", "k1", "k2"):
                    assert op.get(k) is None or op[k] >= 0
            if op["op"] == "material":
                for mat in op["faces"].values():
                    assert 0 <= mat.get("shininess", 0) <= 128
            if op["op"] == "object":
                n = len(op["positions"])
                assert all(0 <= i < n for run in op["runs"] for i in run)


def _img(h=4, w=5, value=0):
    return np.full((h, w, 4), value, np.uint8), np.full((h, w), 1.0, np.float32)


def test_metrics_by_hand():
    ra, rd = _img()
    ta, td = _img()
    rd[:2] = 0.5
    td[:2] = 0.5            # both drew rows 0-1 (10 px)
    rd[2, 0] = 0.5          # Mesa only
    td[3, 4] = 0.5          # phong only
    ra[0, 0] = (10, 10, 10, 255)
    ta[0, 0] = (12, 10, 9, 255)     # |Δ| 2
    ra[1, 3, 1] = 200
    ta[1, 3, 1] = 195               # |Δ| 5
    ta[0, 1, 2] = 1                 # |Δ| 1
    td[0, 2] = 0.5 + 1e-3
    c = compare(ra, rd, ta, td)
    assert (c.both, c.only_ref, c.only_test, c.coverage_mismatch) == (10, 1, 1, 2)
    assert c.max_abs == 5 and c.max_abs_channel == [2, 5, 1, 0]
    assert c.count_gt1 == 2 and c.share_gt1 == pytest.approx(0.2)
    assert c.worst_pixel == [3, 1]
    assert c.depth_max_abs == pytest.approx(1e-3, rel=1e-3)
    fails = c.failures()
    assert len(fails) == 3 and "coverage" in fails[0] and "max |Δ| 5" in fails[2]


def test_metrics_targets_edges():
    ra, rd = _img(100, 100)
    ta, td = _img(100, 100)
    rd[:] = td[:] = 0.5
    ta[0, :10, 0] = 3        # 10 of 10,000 pixels at |Δ| 3: exactly 0.1 %, max 3
    c = compare(ra, rd, ta, td)
    assert c.count_gt1 == 10 and c.passes(TARGETS), c.failures()
    ta[0, 10, 0] = 2         # 11 pixels: over 0.1 %
    assert "|Δ|>1" in compare(ra, rd, ta, td).failures()[0]
    ta[0, 10, 0] = 0
    ta[0, 0, 0] = 4          # max 4 > 3
    assert "max |Δ| 4" in compare(ra, rd, ta, td).failures()[0]
    ta[0, 0, 0] = 0
    td[5, 5] = 1.0           # one coverage pixel = 0.01 %: allowed
    assert compare(ra, rd, ta, td).passes()
    td[5, 6] = 1.0           # two: not
    assert "coverage" in compare(ra, rd, ta, td).failures()[0]


def test_drawn_by_colour_when_no_depth():
    rgba, depth = _img(2, 2, 7)
    rgba[1, 1] = (0, 0, 0, 0)
    mask = drawn_mask(rgba, depth, clear_rgba=np.array([7, 7, 7, 7], np.uint8))
    assert mask.tolist() == [[False, False], [False, True]]


def test_shape_mismatch_is_an_error():
    a, d = _img(2, 2)
    b, e = _img(3, 2)
    with pytest.raises(ValueError, match="shapes differ"):
        compare(a, d, b, e)


def test_report_files(tmp_path):
    ra, rd = _img(8, 8, 20)
    ta, td = _img(8, 8, 20)
    rd[2:6, 2:6] = td[2:6, 2:6] = 0.5
    ta[3, 3, 0] = 90
    td[6, 6] = 0.2
    heat = heatmap(ra, ta, drawn_mask(ra, rd), drawn_mask(ta, td))
    assert heat[3, 3].tolist()[0] > 100 and heat[6, 6].tolist() == [0, 255, 255]
    panel = side_by_side(ra, ta, rd, td)
    assert panel.shape[1] > 3 * 256 - 1
    c = compare(ra, rd, ta, td)
    results = [CaseResult("s0-0000", ["flat"], c, failures=c.failures()),
               CaseResult("s0-0001", ["smooth"], None, "boom", "phong")]
    page = write_report(results, tmp_path, {"s0-0000": (ra, ta, rd, td, None)},
                        {"mesa": "llvmpipe"}, {"s0-0000": {"x": 1}})
    html = page.read_text()
    assert "s0-0000.png" in html and "boom" in html and "FAIL" in html
    assert (tmp_path / "s0-0000.png").exists()
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["cases"] == 2 and summary["errors"] == 1 and summary["max_abs"] == 70


def test_cli_parser_registers_conformance():
    from phong.cli import build_parser

    args = build_parser().parse_args(["conformance", "--count", "5", "--size", "64x32"])
    assert args.count == 5 and args.size == "64x32" and callable(args.func)
    from phong.cli import UsageError
    from phong.commands.conformance import parse_size

    assert parse_size("64x32") == (64, 32)
    with pytest.raises(UsageError):
        parse_size("64")


def test_unstable_pixels_are_left_out_but_counted():
    from phong.conformance.metrics import unstable_mask

    ra, rd = _img(10, 10)
    ta, td = _img(10, 10)
    rd[:] = td[:] = 0.5
    ta[2, 2, 0] = 90                     # a real deviation
    ta[7, 7, 1] = 200                    # a pixel Mesa itself decides by a hair
    td[8, 8] = 1.0                       # coverage, also unstable
    shifted_rgba, shifted_depth = ra.copy(), rd.copy()
    shifted_rgba[7, 7, 1] = 150
    shifted_depth[8, 8] = 1.0
    unstable = unstable_mask((ra, rd), [(shifted_rgba, shifted_depth)])
    assert unstable.sum() == 2 and unstable[7, 7] and unstable[8, 8]
    c = compare(ra, rd, ta, td, ignore=unstable)
    assert c.ignored == 2 and c.max_abs == 90 and c.coverage_mismatch == 0
    assert c.raw_max_abs == 200 and c.raw_coverage_mismatch == 1 and c.raw_count_gt1 == 2
    assert c.count_gt1 == 1 and c.both == 98


def test_corpus_avoids_the_known_mesa_bugs():
    for s in scenes.corpus(200, seed=2):
        two = s.light_model["two_side"]
        if two and s.color_material:
            assert s.color_material["face"] != "back"
        objects = [op for op in s.ops if op["op"] == "object"]
        if two:
            assert all(op.get("mid_material") is None for op in objects)
        if any(op["op"] == "light" and scenes._attenuated_or_spot(op) for op in s.ops):
            assert s.ops[0].get("why") == "avoid_mesa_bugs"
            for op in s.ops:
                if op["op"] == "material":
                    assert all(m.get("shininess", 1) != 0 for m in op["faces"].values())
    raw = scenes.generate(2, 5, mesa_bugs=True)
    assert not any(op.get("why") for op in raw.ops)
