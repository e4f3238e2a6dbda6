"""The bench must not rot: its scene builders and a tiny `bench.py --quick` run.

No timing assertions here — speed lives in `make bench`.
"""

from __future__ import annotations

import importlib
import importlib.util
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

BENCH = Path(__file__).resolve().parents[1] / "benchmarks"


@pytest.fixture(scope="module")
def scenes():
    sys.path.insert(0, str(BENCH))
    try:
        yield importlib.import_module("_scenes")
    finally:
        sys.path.remove(str(BENCH))


def test_rows_cover_the_issue(scenes):
    rows = scenes.default_rows()
    assert {r.tris for r in rows} >= {10_000, 100_000, 1_000_000}
    assert {r.lights for r in rows} >= {1, 3, 8}
    assert {r.shading for r in rows} == {"flat", "gouraud", "phong"}
    assert {r.cull for r in rows} == {"none", "back"}
    assert 4096 in {r.size for r in rows}
    assert len({r.label for r in rows}) == len(rows)


def test_scene_fills_about_sixty_percent(scenes):
    from phong.pipeline import Renderer

    scene = scenes.Scene(2_000, size=96)
    mesh, lights, material, kw = scenes.phong_args(scene)
    assert abs(len(mesh.triangles) - 2_000) < 200
    frame = Renderer(96, 96).render(mesh, lights, material, **kw)
    assert frame.rgba8.shape == (96, 96, 4)
    assert 0.55 < frame.mask.mean() < 0.65
    s = scenes.setup(scenes.Scene(10, lights=8))
    assert s.light_eye.shape == (8, 4) and np.all(s.light_eye[:, 2] < 0)  # in front of the eye


def test_quick_bench_runs(tmp_path):
    out = tmp_path / "bench"
    p = subprocess.run(
        [sys.executable, str(BENCH / "bench.py"), "--quick", "--size", "48", "--frames", "1",
         "--warmup", "1", "--out", str(out)],
        capture_output=True, text=True, timeout=600,
    )
    assert p.returncode == 0, p.stderr[-3000:]
    assert "| scene | ms/frame phong | ms/frame llvmpipe | ratio phong/llvmpipe |" in p.stdout
    md = (out / "bench.md").read_text()
    data = json.loads((out / "bench.json").read_text())
    assert len(data["rows"]) == 4
    for row in data["rows"]:
        assert row["scene"]["label"] in md
        assert len(row["phong_ms"]) == 1 and row["phong_median_ms"] > 0
    (cross,) = data["cross_rows"]   # per-pixel phong against llvmpipe's gouraud, one row
    assert cross["scene"]["shading"] == "phong" and cross["gl_median_ms"] > 0
    assert abs(cross["coverage_phong"] - cross["coverage_gl"]) < 0.01   # the same sphere
    assert "Per-pixel Phong against llvmpipe's Gouraud" in md
    gl_labels = " ".join(r["label"] for r in data["gl_rows"])
    for kind in ("textured sphere", "fogged sphere", "blended spheres"):   # issue 18's rows
        assert f"gl {kind}" in gl_labels
    for row in data["gl_rows"]:
        assert row["phong_median_ms"] > 0 and row["coverage_mismatch"] == 0, row
    assert data["startup"] and data["startup"][0]["spawn_to_image_s"] > 0
    if importlib.util.find_spec("matplotlib") is not None:
        assert (out / "bench.png").stat().st_size > 0


@pytest.fixture()
def bench(scenes):
    sys.path.insert(0, str(BENCH))
    try:
        yield importlib.import_module("bench")
    finally:
        sys.path.remove(str(BENCH))


class _Clock:
    """A fake perf_counter that each fake frame advances by its own duration."""

    def __init__(self) -> None:
        self.t = 0.0

    def __call__(self) -> float:
        return self.t

    def frame(self, seconds: float):
        def run():
            self.t += seconds
            return seconds
        return run


@pytest.mark.parametrize("a_s, b_s, expect", [   # (durations exact in binary)
    (2**-9, 2**-8, 256),     # short frames: until the faster side has 0.5 s (256 × 1/512 s)
    (2**-3, 2**-3, 7),       # long frames: the minimum count (7 × 125 ms > 0.5 s)
    (2**-3, 2**-4, 8),       # each side: llvmpipe's 62.5 ms frames need 8
    (2**-6, None, 32),       # phong alone: its own time decides
    (2**-16, 2**-16, 1000),  # capped at max_frames
])
def test_rows_take_frames_until_each_side_has_its_time(bench, monkeypatch, a_s, b_s, expect):
    clock = _Clock()
    monkeypatch.setattr(bench.time, "perf_counter", clock)
    budget = bench.Budget(frames=7, min_time=0.5, max_frames=1000)
    tp, tg, out_a, out_b = bench._alternate(
        clock.frame(a_s), None if b_s is None else clock.frame(b_s), budget)
    assert len(tp) == expect and len(tg) == (0 if b_s is None else expect)
    assert out_a == a_s and out_b == b_s
    assert tp == pytest.approx([a_s * 1e3] * expect)


def test_a_bare_frame_count_is_a_budget_without_a_time(bench):
    assert bench._budget(5) == bench.Budget(5, 0.0, 1000)
    assert not bench.Budget(5).more(5, 0.0, 0.0) and bench.Budget(5).more(4, 1e9)


@pytest.mark.parametrize("argv, message", [
    (["--min-time", "-1"], "--min-time must be in [0, 600]"),
    (["--frames", "9", "--max-frames", "8"], "--max-frames must be >= --frames (9)"),
])
def test_bad_budgets_are_refused(bench, capsys, argv, message):
    with pytest.raises(SystemExit):
        bench.parse_args(argv)
    assert message in capsys.readouterr().err
