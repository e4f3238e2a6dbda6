"""phong against Mesa llvmpipe, pixel by pixel: the random corpus and the classic programs.

Targets (issue 4): coverage mismatch ≤ 0.01 % of the pixels, |Δ| ≤ 1 on ≥ 99.9 % of
the pixels both drew, max |Δ| ≤ 3 — for every case. On a failure the report
(worst cases side by side with a heatmap) is written to $PHONG_CONFORMANCE_REPORT
or a pytest temporary directory, and its path is in the message.

$PHONG_CONFORMANCE_COUNT overrides the number of random scenes (default 200, 128²);
$PHONG_CONFORMANCE_FRAGMENT_EVERY the share of them that keep their fragment layer
(default 5: every fifth layered scene, about 20 of 200; 1 keeps all of them; see
scenes.corpus).
"""

from __future__ import annotations

import os
import time

import pytest

import phong.conformance as conformance
from phong.conformance.classic import ClassicCase, discover
from phong.conformance.runner import run_case

COUNT = int(os.environ.get("PHONG_CONFORMANCE_COUNT", "200"))
SIZE = (128, 128)
SEED = 0
FRAGMENT_EVERY = int(os.environ.get("PHONG_CONFORMANCE_FRAGMENT_EVERY", "5"))


def _describe_failures(results, limit: int = 25) -> str:
    failing = sorted((r for r in results if not r.passes), key=lambda r: r.score(), reverse=True)
    lines = []
    for r in failing[:limit]:
        why = f"{r.error_side} error: {r.error}" if r.error else "; ".join(r.failures)
        lines.append(f"  {r.name} [{' '.join(r.features)}]: {why}")
        if r.diagnosis:
            lines.append(f"      explained: {r.diagnosis}")
    if len(failing) > limit:
        lines.append(f"  ... and {len(failing) - limit} more")
    return "\n".join(lines)


@pytest.fixture(scope="module")
def corpus_run(phong_ok, tmp_path_factory):
    t0 = time.perf_counter()
    run = conformance.run(count=COUNT, seed=SEED, size=SIZE, classic=False,
                          fragment_every=FRAGMENT_EVERY)
    elapsed = time.perf_counter() - t0
    s = run.summary
    print(f"\nconformance: {COUNT} scenes at {SIZE[0]}x{SIZE[1]} in {elapsed:.1f} s "
          f"(Mesa {s['seconds_mesa']:.1f} s, phong {s['seconds_phong']:.1f} s); "
          f"{s['passing']} pass, {s['failing']} fail; max |Δ| {s['max_abs']}, "
          f"coverage mismatch {s['coverage_mismatch_px']} px")
    if not run.passed:
        directory = os.environ.get("PHONG_CONFORMANCE_REPORT") or \
            tmp_path_factory.mktemp("conformance-report")
        run.report = conformance.write(run, directory)
    return run


def test_random_corpus_samples_the_fragment_layer(corpus_run):
    layered = [c for c in corpus_run.cases.values()
               if getattr(c, "scene", None) is not None and c.scene.fragment_layer]
    assert len(layered) >= min(10, COUNT // 20), len(layered)


def test_random_corpus_renders_on_both_sides(corpus_run):
    errors = [r for r in corpus_run.results if r.error is not None]
    if errors:
        pytest.fail(f"{len(errors)} scenes failed to render:\n" + _describe_failures(errors),
                    pytrace=False)


def test_random_corpus_meets_targets(corpus_run):
    compared = [r for r in corpus_run.results if r.error is None]
    failing = [r for r in compared if not r.passes]
    if failing:
        pytest.fail(f"{len(failing)} of {len(compared)} scenes miss the targets "
                    f"(report: {corpus_run.report}):\n" + _describe_failures(failing),
                    pytrace=False)


_PROGRAMS = discover()


def test_classic_programs_exist():
    assert len(_PROGRAMS) >= 5, "tests/gl/classic holds the classic programs compared with Mesa"


# Classic programs whose comparison is known to miss the targets, with the reason. Strict:
# the day one passes, the test fails until it is taken off this list.
KNOWN_MISSES: dict[str, str] = {}


@pytest.mark.parametrize("path", [
    pytest.param(p, marks=pytest.mark.xfail(reason=KNOWN_MISSES[p.stem], strict=True))
    if p.stem in KNOWN_MISSES else p for p in _PROGRAMS], ids=[p.stem for p in _PROGRAMS])
def test_classic_program_matches_mesa(phong_ok, path):
    r = run_case(ClassicCase(path))
    assert r.error is None, f"{r.error_side} could not run {path.name}: {r.error}"
    c = r.comparison
    print(f"{path.name}: {c.pixels} px, max |Δ| {c.max_abs}, |Δ|>1 {c.count_gt1} px, "
          f"coverage mismatch {c.coverage_mismatch} px ({r.seconds_mesa:.2f} s Mesa, "
          f"{r.seconds_phong:.2f} s phong)")
    assert r.passes, f"{path.name}: " + "; ".join(r.failures)
