"""The conformance report: a summary table and, for the worst cases, Mesa's
image, phong's image and a diff heatmap side by side (PNG per case + one HTML page).

Heatmap colours (per pixel, largest channel |Δ| in 8-bit units, RGBA):

==========  ===============================
black       drawn by both, |Δ| = 0
dark blue   |Δ| = 1
green       |Δ| = 2
yellow      |Δ| = 3
red         |Δ| > 3 (brighter = larger, saturating at 32)
magenta     drawn by Mesa only
cyan        drawn by phong only
white       unstable in Mesa (left out of the targets)
dark grey   drawn by neither
==========  ===============================

Images are shown top row first with alpha forced opaque (alpha is compared in
the metrics, not shown).
"""

from __future__ import annotations

import html
import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from phong.conformance.metrics import TARGETS, Targets, abs_diff, drawn_mask
from phong.conformance.runner import CaseResult

__all__ = ["heatmap", "side_by_side", "summarize", "write_report"]


def heatmap(ref_rgba: np.ndarray, test_rgba: np.ndarray, ref_drawn: np.ndarray,
            test_drawn: np.ndarray, unstable: np.ndarray | None = None) -> np.ndarray:
    """(H,W,3) uint8 heatmap, same orientation as the inputs."""
    d = abs_diff(ref_rgba, test_rgba).max(axis=-1)
    out = np.full(d.shape + (3,), 40, np.uint8)
    both = ref_drawn & test_drawn
    palette = {0: (0, 0, 0), 1: (30, 60, 200), 2: (40, 200, 40), 3: (240, 230, 30)}
    for value, colour in palette.items():
        out[both & (d == value)] = colour
    big = both & (d > 3)
    level = np.clip(d, 4, 32).astype(np.float64)
    red = (140 + (level - 4) / 28 * 115).astype(np.uint8)
    out[big] = np.stack([red, np.zeros_like(red), np.zeros_like(red)], -1)[big]
    out[ref_drawn & ~test_drawn] = (255, 0, 255)
    out[test_drawn & ~ref_drawn] = (0, 255, 255)
    if unstable is not None:
        out[unstable] = (255, 255, 255)
    return out


def side_by_side(ref_rgba: np.ndarray, test_rgba: np.ndarray, ref_depth: np.ndarray,
                 test_depth: np.ndarray, clear_rgba: np.ndarray | None = None,
                 min_width: int = 256, unstable: np.ndarray | None = None) -> np.ndarray:
    """(H', 3W'+gaps, 3) uint8: Mesa | phong | heatmap, top row first, upscaled if small."""
    dr = drawn_mask(ref_rgba, ref_depth, clear_rgba=clear_rgba)
    dt = drawn_mask(test_rgba, test_depth, clear_rgba=clear_rgba)
    panels = [ref_rgba[..., :3], test_rgba[..., :3],
              heatmap(ref_rgba, test_rgba, dr, dt, unstable)]
    panels = [np.ascontiguousarray(p[::-1]) for p in panels]
    scale = max(1, int(np.ceil(min_width / panels[0].shape[1])))
    if scale > 1:
        panels = [p.repeat(scale, 0).repeat(scale, 1) for p in panels]
    gap = np.full((panels[0].shape[0], 4, 3), 255, np.uint8)
    return np.concatenate([panels[0], gap, panels[1], gap, panels[2]], axis=1)


def summarize(results: Sequence[CaseResult], targets: Targets = TARGETS) -> dict[str, Any]:
    """Aggregate figures over all cases (errors counted apart)."""
    ok = [r for r in results if r.comparison is not None]
    comps = [r.comparison for r in ok]
    pixels = sum(c.pixels for c in comps)
    both = sum(c.both for c in comps)
    worst = max(ok, key=lambda r: r.score(), default=None)
    return {
        "cases": len(results),
        "compared": len(ok),
        "errors": sum(1 for r in results if r.error is not None),
        "failing": sum(1 for r in results if not r.passes),
        "failing_explained_by_quad_split": sum(1 for r in results if not r.passes
                                               and r.diagnosis and "GL_QUADS" in r.diagnosis),
        "passing": sum(1 for r in results if r.passes),
        "max_abs": max((c.max_abs for c in comps), default=0),
        "worst_p999": max((c.p999_abs for c in comps), default=0.0),
        "coverage_mismatch_px": sum(c.coverage_mismatch for c in comps),
        "coverage_mismatch_fraction": (sum(c.coverage_mismatch for c in comps) / pixels
                                       if pixels else 0.0),
        "worst_scene_coverage_fraction": max((c.coverage_fraction for c in comps), default=0.0),
        "share_gt1_overall": sum(c.count_gt1 for c in comps) / both if both else 0.0,
        "worst_scene_share_gt1": max((c.share_gt1 for c in comps), default=0.0),
        "depth_max_abs": max((c.depth_max_abs for c in comps), default=0.0),
        "unstable_px_ignored": sum(c.ignored for c in comps),
        "unstable_fraction": sum(c.ignored for c in comps) / pixels if pixels else 0.0,
        "raw_max_abs": max((c.raw_max_abs for c in comps), default=0),
        "raw_count_gt1": sum(c.raw_count_gt1 for c in comps),
        "count_eq1": sum(c.count_eq1 for c in comps),
        "raw_count_eq1": sum(c.raw_count_eq1 for c in comps),
        "both_px": both,
        "raw_coverage_mismatch_px": sum(c.raw_coverage_mismatch for c in comps),
        "seconds_mesa": sum(r.seconds_mesa for r in results),
        "seconds_phong": sum(r.seconds_phong for r in results),
        "worst_case": worst.name if worst is not None else None,
        "targets": {"coverage_mismatch_fraction": targets.coverage_mismatch_fraction,
                    "share_within_1": targets.share_within_1,
                    "max_abs_diff": targets.max_abs_diff},
    }


def _row(r: CaseResult) -> str:
    c = r.comparison
    status = "ERROR" if r.error else ("FAIL" if r.failures else "ok")
    if c is None:
        figures = f'<td colspan="7">{html.escape(r.error_side or "")}: ' \
                  f'{html.escape(r.error or "")}</td>'
    else:
        figures = (f"<td>{c.max_abs}</td><td>{c.p999_abs:.1f}</td>"
                   f"<td>{100 * c.share_gt1:.3f}</td><td>{c.coverage_mismatch}</td>"
                   f"<td>{c.only_ref}/{c.only_test}</td><td>{c.depth_max_abs:.2e}</td>"
                   f"<td>{c.both}</td>")
    notes = html.escape("; ".join(r.failures))
    if r.diagnosis:
        notes += f"<br><b>explained:</b> {html.escape(r.diagnosis)}"
    return (f'<tr class="{status.lower()}"><td><a href="#{r.name}">{html.escape(r.name)}</a>'
            f"</td><td>{status}</td>{figures}<td>{notes}</td>"
            f'<td class="f">{html.escape(" ".join(r.features))}</td></tr>')


_CSS = """
body{font-family:system-ui,sans-serif;margin:1.5em;max-width:1400px}
table{border-collapse:collapse;font-size:12px}td,th{border:1px solid #ccc;padding:2px 5px}
tr.fail td:nth-child(2),tr.error td:nth-child(2){color:#b00;font-weight:bold}
td.f{color:#555;max-width:420px}img{image-rendering:pixelated;border:1px solid #999}
.legend span{display:inline-block;width:12px;height:12px;margin:0 3px 0 10px;
vertical-align:middle}pre{font-size:11px;max-height:10em;overflow:auto;background:#f5f5f5}
"""


def write_report(results: Sequence[CaseResult], directory: str | Path,
                 worst_images: dict[str, tuple],
                 meta: dict[str, Any], descriptions: dict[str, Any] | None = None,
                 targets: Targets = TARGETS) -> Path:
    """Write ``index.html``, ``summary.json``, ``results.json`` and one PNG per worst case.

    ``worst_images``: name -> (mesa rgba, phong rgba, mesa depth, phong depth, clear_rgba
    [, unstable mask]) for the cases to show, in display order.
    """
    from PIL import Image

    out = Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    summary = summarize(results, targets)
    summary.update(meta)
    (out / "summary.json").write_text(json.dumps(summary, indent=2))
    rows = [{"name": r.name, "features": r.features, "error": r.error,
             "diagnosis": r.diagnosis,
             "error_side": r.error_side, "failures": r.failures,
             "seconds_mesa": r.seconds_mesa, "seconds_phong": r.seconds_phong,
             **(r.comparison.to_dict() if r.comparison else {})} for r in results]
    (out / "results.json").write_text(json.dumps(rows, indent=1))

    ordered = sorted(results, key=lambda r: r.score(), reverse=True)
    parts = [f"<!doctype html><meta charset=utf-8><title>phong conformance</title>"
             f"<style>{_CSS}</style><h1>phong vs Mesa: conformance</h1>"]
    s = summary
    verdict = "PASS" if s["failing"] == 0 and s["cases"] else "FAIL"
    parts.append(
        f"<p><b>{verdict}</b>: {s['passing']} of {s['cases']} cases meet every target "
        f"({s['errors']} could not be compared). Reference: {html.escape(str(meta.get('mesa')))}."
        f"<br>Targets per case: coverage mismatch ≤ "
        f"{100 * targets.coverage_mismatch_fraction:.2f}% of pixels; |Δ| ≤ 1 on ≥ "
        f"{100 * targets.share_within_1:.1f}% of both-drawn pixels; max |Δ| ≤ "
        f"{targets.max_abs_diff}.</p>")
    parts.append("<table><tr><th>figure</th><th>value</th></tr>" + "".join(
        f"<tr><td>{html.escape(k)}</td><td>{html.escape(_fmt(v))}</td></tr>"
        for k, v in s.items() if k != "targets") + "</table>")
    parts.append('<p class="legend">Heatmap: <span style="background:#000"></span>0'
                 '<span style="background:#1e3cc8"></span>1<span style="background:#28c828">'
                 '</span>2<span style="background:#f0e61e"></span>3'
                 '<span style="background:#d00"></span>&gt;3'
                 '<span style="background:#f0f"></span>Mesa only'
                 '<span style="background:#0ff"></span>phong only'
                 '<span style="background:#fff;border:1px solid #999"></span>unstable in Mesa'
                 '<span style="background:#282828"></span>neither</p>')
    from phong.conformance.scenes import MESA_BUGS

    kept = meta.get("mesa_bugs_kept")
    parts.append("<h2>Known Mesa 22.3.6 bugs</h2><p>Where Mesa's own image is wrong a "
                 "comparison says nothing about phong, so the random scenes are steered "
                 "around these (" + ("<b>kept in this run</b>: --keep-mesa-bugs" if kept else
                                     "rerun with --keep-mesa-bugs to see them") +
                 "):</p><ul>" + "".join(f"<li><b>{html.escape(k)}</b>: {html.escape(v)}</li>"
                                          for k, v in MESA_BUGS.items()) + "</ul>"
                 + "<p>" + html.escape(MESA_NOT_REPRODUCIBLE) + "</p>")
    parts.append("<h2>Worst cases</h2>")
    for name, images in worst_images.items():
        ra, ta, rd, td, clear = images[:5]
        unstable = images[5] if len(images) > 5 else None
        png = f"{name}.png"
        Image.fromarray(side_by_side(ra, ta, rd, td, clear, unstable=unstable)).save(out / png)
        r = next((x for x in results if x.name == name), None)
        failing = html.escape("; ".join(r.failures)) if r else ""
        desc = ""
        if descriptions and name in descriptions:
            desc = f"<pre>{html.escape(json.dumps(descriptions[name])[:4000])}</pre>"
        parts.append(f'<h3 id="{html.escape(name)}">{html.escape(name)}</h3>'
                     f"<p>Mesa | phong | heatmap. {failing}</p>"
                     f'<img src="{png}"><p class="f">'
                     f'{html.escape(" ".join(r.features) if r else "")}</p>{desc}')
    parts.append("<h2>All cases (worst first)</h2><table><tr><th>case</th><th>status</th>"
                 "<th>max |Δ|</th><th>p99.9</th><th>% &gt;1</th><th>coverage px</th>"
                 "<th>Mesa/phong only</th><th>max |Δz|</th><th>both px</th>"
                 "<th>failures</th><th>features</th></tr>")
    parts += [_row(r) for r in ordered]
    parts.append("</table>")
    page = out / "index.html"
    page.write_text("\n".join(parts))
    return page


MESA_NOT_REPRODUCIBLE = (
    "Not reproducible in Mesa (measured): a few scenes that draw a gluSphere after another "
    "object give a different Mesa image from one process to the next (seed 0: s0-0265 "
    "and s0-0508; s0-0508 gave 4 different Mesa images in 6 processes, phong the same "
    "image every time, matching one of Mesa's). Such a case fails in some runs only; its "
    "deviation is Mesa's, not phong's. The cause inside Mesa was not found.")


def _fmt(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)
