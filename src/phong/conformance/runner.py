"""Render one description with both renderers and compare.

A *case* is anything with a ``name`` and a way to render on each side:

- :class:`SceneCase` wraps a random :class:`~phong.conformance.scenes.Scene`;
  its ``draw(GL, GLU, GLUT)`` is called once with the Mesa modules
  (:func:`phong.reference.mesa.modules`) and once with phong.gl's, each in a
  fresh context of the requested size.
- :class:`~phong.conformance.classic.ClassicCase` runs a GLUT program once on
  each side (see that module).

Both sides return ``(rgba (H,W,4) uint8, depth (H,W) float32)`` with row 0 at
the bottom (glReadPixels order).
"""

from __future__ import annotations

import time
import traceback
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from phong.conformance.metrics import TARGETS, Comparison, Targets, compare, unstable_mask
from phong.conformance.scenes import Scene

__all__ = ["Case", "SceneCase", "CaseResult", "run_case", "run_cases", "phong_render",
           "phong_modules", "phong_available"]

Image = tuple[np.ndarray, np.ndarray]


class Case(Protocol):
    name: str
    clear_rgba: np.ndarray | None    # also count colour != clear as drawn (None: depth only)

    def render_mesa(self) -> Image: ...
    def render_phong(self) -> Image: ...
    def features(self) -> list[str]: ...
    def describe(self) -> dict[str, Any]: ...


# ---------------------------------------------------------------------------
# phong.gl side


def phong_available() -> tuple[bool, str]:
    """(True, "") when phong.gl can render (its GL, GLU, GLUT modules import)."""
    try:
        phong_modules()
    except Exception as e:  # ImportError while phong.gl is being written, or a bug
        return False, f"phong.gl cannot render: {type(e).__name__}: {e}"
    return True, ""


def phong_modules() -> tuple[Any, Any, Any]:
    """phong.gl's (GL, GLU, GLUT) modules (GLUT None while phong.gl.GLUT does not import)."""
    from phong.gl import GL, GLU

    try:
        from phong.gl import GLUT
    except ImportError:
        GLUT = None
    return GL, GLU, GLUT


def phong_render(draw: Callable[[Any, Any, Any], Any], width: int, height: int,
                 stencil: bool = False) -> Image:
    """``draw(GL, GLU, GLUT)`` with phong.gl in a fresh W×H context (with an 8-bit
    stencil buffer if asked); row 0 = bottom."""
    from phong.gl import _context

    gl, glu, glut = phong_modules()
    ctx = _context.make_context(width, height, stencil)   # fresh state, made current
    try:
        draw(gl, glu, glut)
        # read_rgba / read_depth are top row first (image orientation)
        rgba = np.ascontiguousarray(np.asarray(ctx.read_rgba(), np.uint8)[::-1])
        depth = np.ascontiguousarray(np.asarray(ctx.read_depth(), np.float32)[::-1])
    finally:
        _context.set_current(None)
    return rgba, depth


# ---------------------------------------------------------------------------


@dataclass
class SceneCase:
    scene: Scene
    width: int
    height: int
    clear_rgba: np.ndarray | None = None   # every scene writes depth ...

    def __post_init__(self) -> None:
        # ... except where the fragment layer masks depth writes, clears under a scissor
        # box or draws pixels: there a colour off the cleared one counts as drawn too
        if self.clear_rgba is None and self.scene.fragment_layer:
            c = np.asarray(self.scene.clear_color, np.float32)
            self.clear_rgba = np.rint(c * np.float32(255)).astype(np.uint8)

    @property
    def name(self) -> str:
        return self.scene.name

    def render_mesa(self, jitter: tuple[float, float] = (0.0, 0.0),
                    nudge: dict[str, float] | None = None) -> Image:
        from phong.reference.mesa import MesaReference

        def draw(GL: Any, GLU: Any, GLUT: Any) -> None:
            self.scene.draw(GL, GLU, GLUT, nudge=nudge)
        return MesaReference(self.width, self.height, stencil=self.scene.stencil).render(
            draw, jitter=jitter)

    def nudges(self) -> list[dict[str, float]]:
        return self.scene.nudges()

    def render_phong(self) -> Image:
        return phong_render(self.scene.draw, self.width, self.height, self.scene.stencil)

    def features(self) -> list[str]:
        return self.scene.features()

    def describe(self) -> dict[str, Any]:
        return self.scene.to_dict()


@dataclass
class CaseResult:
    name: str
    features: list[str]
    comparison: Comparison | None
    error: str | None = None           # a side failed to render: the traceback's last line
    error_side: str | None = None      # "mesa" | "phong"
    seconds_mesa: float = 0.0
    seconds_phong: float = 0.0
    failures: list[str] = field(default_factory=list)
    images: Image | None = None        # (mesa, phong) rgba when kept
    depths: Image | None = None
    unstable: np.ndarray | None = None  # (H,W) bool pixels Mesa decides by a hair
    diagnosis: str | None = None       # a known cause that explains the whole failure

    @property
    def passes(self) -> bool:
        return self.error is None and not self.failures

    def score(self) -> tuple:
        """Sort key, worst first: errors, then failures, then max |Δ|, then coverage."""
        c = self.comparison
        if c is None:
            return (2, 0, 0, 0)
        return (1 if self.failures else 0, c.max_abs, c.coverage_mismatch, c.share_gt1)


def _last_line(exc: BaseException) -> str:
    lines = traceback.format_exception_only(type(exc), exc)
    return lines[-1].strip()


#: The shifts (in pixels) of the extra Mesa renders that find unstable pixels: one
#: 1/256-pixel snapping step along both axes, in the four diagonal directions, so a
#: pixel centre within 1/256 px of an edge of any orientation is moved across it by
#: at least one of them.
JITTERS = ((1 / 256, 1 / 256), (-1 / 256, -1 / 256), (1 / 256, -1 / 256), (-1 / 256, 1 / 256),
           # and one unshifted re-render: pixels Mesa does not reproduce from one render
           # to the next (seen with GLU quadrics after other objects, s0-0265 at 256²)
           (0.0, 0.0))


def run_case(case: Case, targets: Targets = TARGETS, keep_images: bool = False,
             stability: bool = True) -> CaseResult:
    """Render ``case`` on both sides and compare; never raises for a render failure.

    With ``stability`` (and a case whose ``render_mesa`` takes ``jitter``), Mesa also
    renders the case shifted by :data:`JITTERS` and the pixels that change are left
    out of the targets (:func:`phong.conformance.metrics.unstable_mask`).
    """
    t0 = time.perf_counter()
    unstable = None
    try:
        ref = case.render_mesa()
        if stability and _takes_jitter(case):
            shifted = [case.render_mesa(jitter=j) for j in JITTERS]
            # and the scene's own hair-width changes (an alpha reference one level off,
            # texture coordinates scaled by 1 ± 2⁻¹⁶: Scene.nudges)
            shifted += [case.render_mesa(nudge=n) for n in getattr(case, "nudges",
                                                                   lambda: [])()]
            unstable = unstable_mask(ref, shifted, clear_rgba=case.clear_rgba)
    except Exception as e:
        return CaseResult(case.name, case.features(), None, _last_line(e), "mesa",
                          time.perf_counter() - t0)
    t1 = time.perf_counter()
    try:
        test = case.render_phong()
    except Exception as e:
        return CaseResult(case.name, case.features(), None, _last_line(e), "phong",
                          t1 - t0, time.perf_counter() - t1)
    t2 = time.perf_counter()
    try:
        comp = compare(ref[0], ref[1], test[0], test[1], clear_rgba=case.clear_rgba,
                       ignore=unstable)
    except ValueError as e:
        return CaseResult(case.name, case.features(), None, str(e), "phong", t1 - t0, t2 - t1)
    result = CaseResult(case.name, case.features(), comp, None, None, t1 - t0, t2 - t1,
                        comp.failures(targets))
    if keep_images:
        result.images = (ref[0], test[0])
        result.depths = (ref[1], test[1])
        result.unstable = unstable
    return result


def _takes_jitter(case: Case) -> bool:
    import inspect

    return "jitter" in inspect.signature(case.render_mesa).parameters


def run_cases(cases: Iterable[Case], targets: Targets = TARGETS,
              progress: Callable[[int, CaseResult], None] | None = None) -> list[CaseResult]:
    out = []
    for k, case in enumerate(cases):
        r = run_case(case, targets)
        out.append(r)
        if progress is not None:
            progress(k, r)
    return out
