"""Attribute a failing scene to a known cause by re-running it with the cause removed.

The one cause checked here is Mesa's GL_QUADS split (measured, Mesa 22.3.6):

- glDrawElements, and GL_FLAT quads whose colour varies per vertex (lighting on,
  or a glColor per vertex / a colour array — every corpus object has one or the
  other): always (v0,v1,v3)+(v1,v2,v3) (both triangles end on the quad's
  provoking vertex v3). Flat, unlit, one constant colour: as smooth;
- otherwise glDrawArrays, and immediate mode (Mesa merges consecutive
  glBegin/glEnd pairs into one draw until a call that changes state):
  (v0,v1,v2)+(v0,v2,v3) when every vertex of the draw lies inside the view
  volume, (v0,v1,v3)+(v1,v2,v3) when any lies outside (ndc |x|, |y|, |z| > 1,
  no guard band, or w <= 0). A glMaterial between glBegin and glEnd also ends
  the draw (the quad in progress starts the next one); that case is not modelled.

:func:`quads_as_mesa_splits` rewrites a scene's GL_QUADS objects as
GL_TRIANGLES with the split Mesa chose, and :func:`explain_failure` tells
whether phong passes once the quads are sent that way, i.e. whether the split
explains the whole deviation.
"""

from __future__ import annotations

import copy
from typing import Any

import numpy as np

from phong.conformance.metrics import TARGETS, Targets
from phong.conformance.runner import SceneCase, phong_render, run_case
from phong.conformance.scenes import Scene

__all__ = ["quads_as_mesa_splits", "explain_failure", "QUAD_SPLIT"]

QUAD_SPLIT = ("GL_QUADS split: Mesa uses (v0,v1,v3)+(v1,v2,v3) for glDrawElements, GL_FLAT "
              "and a draw with a vertex outside the view volume, (v0,v1,v2)+(v0,v2,v3) "
              "otherwise")


def _outside(clip: np.ndarray) -> np.ndarray:
    w = clip[:, 3:4]
    return np.any(np.abs(clip[:, :3]) > w, axis=1) | (clip[:, 3] <= 0)


def quads_as_mesa_splits(scene: Scene, size: tuple[int, int]) -> Scene:
    """A copy of ``scene`` whose GL_QUADS objects are triangles split as Mesa does."""
    from phong.reference.mesa import MesaReference

    info: dict[int, tuple[np.ndarray, bool]] = {}

    def capture(GL: Any, k: int, op: dict[str, Any]) -> None:
        if op["prim"] != "quads":
            return
        mv = np.array(GL.glGetDoublev(GL.GL_MODELVIEW_MATRIX), float).reshape(4, 4).T
        pr = np.array(GL.glGetDoublev(GL.GL_PROJECTION_MATRIX), float).reshape(4, 4).T
        flat = int(GL.glGetIntegerv(GL.GL_SHADE_MODEL)) == int(GL.GL_FLAT)
        p = np.asarray(op["positions"], float)
        clip = (pr @ mv @ np.c_[p, np.ones(len(p))].T).T
        info[k] = (_outside(clip), flat)

    MesaReference(*size).render(
        lambda GL, GLU, GLUT: scene.draw(GL, GLU, GLUT, on_object=capture))
    out = copy.deepcopy(scene)
    for k, (outside, flat) in info.items():
        op = out.ops[k]
        runs = op["runs"]
        if flat or op["submit"] == "elements":
            clipped = [True] * len(runs)
        elif op["submit"] == "immediate":
            clipped = [bool(any(outside[i] for r in runs for i in r))] * len(runs)
        else:
            clipped = [bool(any(outside[i] for i in r)) for r in runs]
        order = {False: (0, 1, 2, 0, 2, 3), True: (0, 1, 3, 1, 2, 3)}
        op["runs"] = [[q[j] for a in range(0, len(r) - 3, 4) for q in [r[a:a + 4]]
                       for j in order[c]] for r, c in zip(runs, clipped, strict=True)]
        op["prim"] = "triangles"
        if op["submit"] == "arrays":
            op["submit"] = "elements"
        op.pop("mid_material", None)   # its vertex position moves with the new order
    return out


def explain_failure(scene: Scene, size: tuple[int, int],
                    targets: Targets = TARGETS) -> str | None:
    """:data:`QUAD_SPLIT` if Mesa(scene) vs phong(scene with Mesa's splits) meets the
    targets; None when the quad split does not explain the failure."""
    if not any(op["op"] == "object" and op["prim"] == "quads" for op in scene.ops):
        return None
    variant = quads_as_mesa_splits(scene, size)
    if any(op["op"] == "object" and op["prim"] == "quads" and op.get("mid_material")
           for op in scene.ops):
        return None   # the rewrite had to drop a glMaterial: not the same scene any more
    case = SceneCase(scene, *size)

    class _Mixed(SceneCase):
        def render_phong(self) -> tuple[np.ndarray, np.ndarray]:
            return phong_render(variant.draw, self.width, self.height)

    r = run_case(_Mixed(case.scene, *size), targets)
    return QUAD_SPLIT if r.passes else None
