"""Conformance: phong against real OpenGL (Mesa llvmpipe), pixel by pixel.

- :mod:`~phong.conformance.scenes`: the seeded random scene corpus; one
  description, one ``draw(GL, GLU, GLUT)`` for both renderers.
- :mod:`~phong.conformance.classic`: the classic GLUT programs on both sides.
- :mod:`~phong.conformance.metrics`: coverage mismatch, per-channel |Δ|,
  depth difference, and the targets.
- :mod:`~phong.conformance.runner`: render a case on both sides and compare.
- :mod:`~phong.conformance.report`: summary table, worst cases side by side
  with a diff heatmap, one HTML page.

:func:`run` ties them together (``phong conformance`` and the tests call it).
The Mesa side needs PyOpenGL and Mesa's EGL (:func:`phong.reference.mesa.available`);
nothing here imports PyOpenGL before a render asks for it.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from phong.conformance.metrics import TARGETS, Comparison, Targets, compare
from phong.conformance.runner import CaseResult, SceneCase, run_case
from phong.conformance.scenes import Scene, corpus, generate

__all__ = ["Scene", "generate", "corpus", "compare", "Comparison", "Targets", "TARGETS",
           "CaseResult", "SceneCase", "run_case", "Run", "run", "cases"]


@dataclass
class Run:
    results: list[CaseResult]
    summary: dict[str, Any]
    report: Path | None = None
    cases: dict[str, Any] = field(default_factory=dict)

    @property
    def passed(self) -> bool:
        return bool(self.results) and all(r.passes for r in self.results)


def cases(count: int, seed: int, size: tuple[int, int],
          classic: bool | Sequence[str | Path] = True, mesa_bugs: bool = False,
          fragment_every: int = 1) -> list[Any]:
    """The random scenes (``count`` at ``size``) followed by the classic programs.

    ``mesa_bugs=True`` keeps the scenes' combinations that hit known Mesa bugs
    (:data:`phong.conformance.scenes.MESA_BUGS`); by default they are steered around.
    """
    from phong.conformance.classic import ClassicCase, discover

    w, h = size
    out: list[Any] = [SceneCase(s, w, h) for s in corpus(count, seed, mesa_bugs=mesa_bugs,
                                                         fragment_every=fragment_every)]
    if classic is True:
        out += [ClassicCase(p) for p in discover()]
    elif classic:
        out += [ClassicCase(Path(p)) for p in classic]
    return out


def run(count: int = 200, seed: int = 0, size: tuple[int, int] = (128, 128),
        report: str | Path | None = None, classic: bool | Sequence[str | Path] = True,
        worst: int = 12, targets: Targets = TARGETS,
        progress: Callable[[int, int, CaseResult], None] | None = None,
        mesa_bugs: bool = False, fragment_every: int = 1) -> Run:
    """Run the corpus on both renderers; write the report to ``report`` when given
    (``fragment_every``: see :func:`phong.conformance.scenes.corpus`)."""
    import time

    from phong.reference import mesa

    todo = cases(count, seed, size, classic, mesa_bugs, fragment_every)
    by_name = {c.name: c for c in todo}
    t0 = time.perf_counter()
    results = []
    for k, case in enumerate(todo):
        r = run_case(case, targets)
        results.append(r)
        if progress is not None:
            progress(k, len(todo), r)
    from phong.conformance.diagnose import explain_failure
    from phong.conformance.report import summarize

    for r in results:
        case = by_name[r.name]
        if r.error is None and r.failures and isinstance(case, SceneCase):
            try:
                r.diagnosis = explain_failure(case.scene, (case.width, case.height), targets)
            except Exception as e:  # a diagnosis must never hide the failure itself
                r.diagnosis = f"(diagnosis failed: {type(e).__name__}: {e})"
    summary = summarize(results, targets)
    summary.update(count=count, seed=seed, size=f"{size[0]}x{size[1]}",
                   seconds=time.perf_counter() - t0, mesa_bugs_kept=mesa_bugs)
    ok, why = mesa.available()
    summary["mesa"] = why
    out = Run(results, summary, None, by_name)
    if report is not None:
        out.report = write(out, report, worst, targets)
    return out


def write(run_: Run, directory: str | Path, worst: int = 12, targets: Targets = TARGETS) -> Path:
    """Re-render the ``worst`` cases (images are not kept during the run) and write the report."""
    from phong.conformance.report import write_report

    ordered = sorted((r for r in run_.results if r.comparison is not None),
                     key=lambda r: r.score(), reverse=True)
    images = {}
    for r in ordered[:worst]:
        case = run_.cases[r.name]
        again = run_case(case, targets, keep_images=True)
        if again.images is None:
            continue
        images[r.name] = (again.images[0], again.images[1], again.depths[0], again.depths[1],
                          getattr(case, "clear_rgba", None), again.unstable)
    descriptions = {name: c.describe() for name, c in run_.cases.items() if name in images}
    return write_report(run_.results, directory, images, dict(run_.summary), descriptions,
                        targets)
