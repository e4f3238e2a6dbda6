"""Per-scene comparison of two renders (Mesa = reference, phong = candidate).

A pixel is *drawn* by a renderer when its depth is below the cleared depth
(every conformance scene writes depth) or, for programs that may draw without
depth, when its colour differs from the cleared colour. On pixels both drew:
per-channel |Δ| in 8-bit units over RGBA. Targets (issue 4, piglit's
tolerance for the maximum):

- coverage mismatch (drawn by exactly one renderer) ≤ 0.01 % of all pixels;
- |Δ| ≤ 1 on ≥ 99.9 % of the both-drawn pixels (a pixel counts once, by its
  largest channel);
- max |Δ| ≤ 3.

*Unstable* pixels — where Mesa's own image changes (|Δ| > 1 or coverage) when
the whole image is shifted by one 1/256-pixel snapping step, or simply
rendered again, or (scenes with a fragment layer: ``Scene.nudges``) when the alpha
test's reference moves by one 8-bit level or the texture coordinates are scaled by
1 ± 2⁻¹⁶ (:func:`unstable_mask`) — are decided by a hair inside Mesa (a pixel centre
on a shared edge, two surfaces at the same depth, an alpha on the reference, a level
of detail on a level boundary) or not reproducibly at all: float32-vs-float64
rounding decides them, not a GL rule.
They are counted and reported apart (``ignored``) and the raw figures over all
pixels are kept (``raw_*``); the targets are checked on the stable pixels.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

__all__ = ["Targets", "Comparison", "compare", "drawn_mask", "unstable_mask", "TARGETS"]


@dataclass(frozen=True)
class Targets:
    coverage_mismatch_fraction: float = 1e-4   # 0.01 %
    share_within_1: float = 0.999
    max_abs_diff: int = 3


TARGETS = Targets()


@dataclass
class Comparison:
    """Figures for one scene; images are not kept here (see the report)."""

    pixels: int
    drawn_ref: int
    drawn_test: int
    both: int
    coverage_mismatch: int         # pixels drawn by one renderer only
    only_ref: int                  # drawn by Mesa only
    only_test: int                 # drawn by phong only
    max_abs: int                   # max per-channel |Δ| on both-drawn pixels
    p999_abs: float                # 99.9th percentile of the per-pixel max-channel |Δ|
    share_gt1: float               # share of both-drawn pixels with |Δ| > 1
    count_gt1: int
    max_abs_channel: list[int]     # max |Δ| per channel R, G, B, A
    depth_max_abs: float           # max |Δdepth| on both-drawn pixels
    worst_pixel: list[int] | None  # (x, y) with y up (GL window coordinates)
    ignored: int = 0               # unstable pixels left out of the figures above
    raw_max_abs: int = 0           # the same figures over all pixels, unstable included
    raw_count_gt1: int = 0
    raw_coverage_mismatch: int = 0
    count_eq1: int = 0             # both-drawn pixels whose max-channel |Δ| is exactly 1
    raw_count_eq1: int = 0

    @property
    def coverage_fraction(self) -> float:
        return self.coverage_mismatch / self.pixels if self.pixels else 0.0

    def failures(self, targets: Targets = TARGETS) -> list[str]:
        """Human-readable list of the targets this scene misses (empty = passes)."""
        out = []
        if self.coverage_fraction > targets.coverage_mismatch_fraction:
            out.append(f"coverage mismatch {self.coverage_mismatch} px "
                       f"({100 * self.coverage_fraction:.4f}% > "
                       f"{100 * targets.coverage_mismatch_fraction:.2f}%; "
                       f"Mesa only {self.only_ref}, phong only {self.only_test})")
        if self.count_gt1 > (1.0 - targets.share_within_1) * self.both * (1 + 1e-12):
            out.append(f"|Δ|>1 on {100 * self.share_gt1:.3f}% of both-drawn pixels "
                       f"({self.count_gt1} px; allowed "
                       f"{100 * (1 - targets.share_within_1):.1f}%)")
        if self.max_abs > targets.max_abs_diff:
            out.append(f"max |Δ| {self.max_abs} > {targets.max_abs_diff} "
                       f"at {self.worst_pixel} (RGBA max {self.max_abs_channel})")
        return out

    def passes(self, targets: Targets = TARGETS) -> bool:
        return not self.failures(targets)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["coverage_fraction"] = self.coverage_fraction
        return d


def drawn_mask(rgba: np.ndarray, depth: np.ndarray, clear_depth: float = 1.0,
               clear_rgba: np.ndarray | None = None) -> np.ndarray:
    """(H,W) bool: pixels whose depth moved off ``clear_depth`` (or colour off ``clear_rgba``)."""
    mask = depth != np.float32(clear_depth)
    if clear_rgba is not None:
        mask |= np.any(rgba != np.asarray(clear_rgba, np.uint8), axis=-1)
    return mask


def abs_diff(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(H,W,4) int16 per-channel |a − b| of two uint8 images."""
    return np.abs(a.astype(np.int16) - b.astype(np.int16))


def unstable_mask(base: tuple[np.ndarray, np.ndarray],
                  shifted: list[tuple[np.ndarray, np.ndarray]], clear_depth: float = 1.0,
                  clear_rgba: np.ndarray | None = None) -> np.ndarray:
    """(H,W) bool: pixels where a shifted Mesa render differs from ``base`` (|Δ| > 1 or
    drawn / not drawn). ``base`` and each of ``shifted`` are (rgba, depth)."""
    d0 = drawn_mask(base[0], base[1], clear_depth, clear_rgba)
    out = np.zeros(d0.shape, bool)
    for rgba, depth in shifted:
        d1 = drawn_mask(rgba, depth, clear_depth, clear_rgba)
        out |= (d0 != d1) | ((abs_diff(base[0], rgba).max(axis=-1) > 1) & d0 & d1)
    return out


def compare(ref_rgba: np.ndarray, ref_depth: np.ndarray, test_rgba: np.ndarray,
            test_depth: np.ndarray, *, clear_depth: float = 1.0,
            clear_rgba: np.ndarray | None = None,
            ignore: np.ndarray | None = None) -> Comparison:
    """Compare two renders of the same size, both with row 0 = bottom.

    ``ref_*``: Mesa; ``test_*``: phong. rgba (H,W,4) uint8, depth (H,W) float32.
    ``ignore``: (H,W) bool pixels left out of the figures (see :func:`unstable_mask`);
    the ``raw_*`` fields count over every pixel.
    """
    if ignore is not None and ignore.any():
        raw = compare(ref_rgba, ref_depth, test_rgba, test_depth, clear_depth=clear_depth,
                      clear_rgba=clear_rgba)
        keep = ~ignore
        c = _compare(ref_rgba, ref_depth, test_rgba, test_depth, clear_depth, clear_rgba, keep)
        c.ignored = int(ignore.sum())
        c.raw_max_abs, c.raw_count_gt1 = raw.max_abs, raw.count_gt1
        c.raw_coverage_mismatch, c.raw_count_eq1 = raw.coverage_mismatch, raw.count_eq1
        return c
    c = _compare(ref_rgba, ref_depth, test_rgba, test_depth, clear_depth, clear_rgba, None)
    c.raw_max_abs, c.raw_count_gt1 = c.max_abs, c.count_gt1
    c.raw_coverage_mismatch, c.raw_count_eq1 = c.coverage_mismatch, c.count_eq1
    return c


def _compare(ref_rgba, ref_depth, test_rgba, test_depth, clear_depth, clear_rgba,
             keep) -> Comparison:
    if ref_rgba.shape != test_rgba.shape or ref_depth.shape != test_depth.shape:
        raise ValueError(f"image shapes differ: Mesa {ref_rgba.shape} / {ref_depth.shape}, "
                         f"phong {test_rgba.shape} / {test_depth.shape}")
    dref = drawn_mask(ref_rgba, ref_depth, clear_depth, clear_rgba)
    dtest = drawn_mask(test_rgba, test_depth, clear_depth, clear_rgba)
    if keep is not None:
        dref, dtest = dref & keep, dtest & keep
    both = dref & dtest
    diff = abs_diff(ref_rgba, test_rgba)
    per_pixel = diff.max(axis=-1)
    vals = per_pixel[both]
    n_both = int(both.sum())
    if n_both:
        max_abs = int(vals.max())
        p999 = float(np.percentile(vals, 99.9))
        count_gt1 = int((vals > 1).sum())
        per_channel = [int(c) for c in diff[both].max(axis=0)]
        masked = np.where(both, per_pixel, -1)
        y, x = np.unravel_index(int(np.argmax(masked)), masked.shape)
        worst = [int(x), int(y)]
        dd = np.abs(ref_depth.astype(np.float64) - test_depth.astype(np.float64))[both]
        depth_max = float(dd.max())
    else:
        max_abs, p999, count_gt1, per_channel, worst, depth_max = 0, 0.0, 0, [0] * 4, None, 0.0
    only_ref = int((dref & ~dtest).sum())
    only_test = int((dtest & ~dref).sum())
    return Comparison(
        pixels=int(dref.size), drawn_ref=int(dref.sum()), drawn_test=int(dtest.sum()),
        both=n_both, coverage_mismatch=only_ref + only_test, only_ref=only_ref,
        only_test=only_test, max_abs=max_abs, p999_abs=p999,
        share_gt1=count_gt1 / n_both if n_both else 0.0, count_gt1=count_gt1,
        max_abs_channel=per_channel, depth_max_abs=depth_max, worst_pixel=worst,
        count_eq1=int((vals == 1).sum()) if n_both else 0,
    )
