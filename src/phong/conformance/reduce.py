"""Shrink a failing scene to a minimal one that still fails (greedy delta debugging).

Tries, one at a time and keeping every change after which the scene still
misses a target: dropping ops (lights, objects, materials, matrix ops), turning
light-model options and global state back to their defaults, dropping light
and material parameters, and cutting object geometry down to its first
primitive. What is left names the feature that deviates.
"""

from __future__ import annotations

import copy
from collections.abc import Callable, Iterator
from typing import Any

from phong.conformance.metrics import TARGETS, Targets
from phong.conformance.runner import SceneCase, run_case
from phong.conformance.scenes import Scene, avoid_mesa_bugs

__all__ = ["reduce_scene", "still_fails"]

_DEFAULTS = {
    "shade_model": "smooth", "normal_mode": "none", "cull": "none", "front_face": "ccw",
    "depth_func": "less", "viewport": None, "depth_range": None, "color_material": None,
}
_LIGHT_MODEL_DEFAULTS = {"ambient": None, "local_viewer": False, "two_side": False,
                         "separate_specular": False}


def bad_pixels(scene: Scene, size: tuple[int, int], targets: Targets = TARGETS,
               mesa_bugs: bool = False) -> int:
    """Pixels off target (|Δ| > 1 or drawn by one side only); 0 when the scene passes.

    Unless ``mesa_bugs``, the scene is first steered clear of known Mesa bugs, so a
    reduction cannot wander into one.
    """
    if not mesa_bugs:
        scene = avoid_mesa_bugs(copy.deepcopy(scene))
    r = run_case(SceneCase(scene, *size), targets)
    if r.error is not None or not r.failures:
        return 0
    return r.comparison.count_gt1 + r.comparison.coverage_mismatch


def still_fails(scene: Scene, size: tuple[int, int], targets: Targets = TARGETS) -> bool:
    return bad_pixels(scene, size, targets) > 0


def _balanced(ops: list[dict[str, Any]]) -> bool:
    depth = 0
    for op in ops:
        depth += {"push": 1, "pop": -1}.get(op["op"], 0)
        if depth < 0:
            return False
    return depth == 0


def _candidates(s: Scene) -> Iterator[Scene]:
    # 0. drop whole stages of the fragment layer (a state, what it draws, the reset)
    for k in sorted({op["stage"] for op in s.ops if "stage" in op}, reverse=True):
        t = copy.deepcopy(s)
        t.ops = [op for op in t.ops if op.get("stage") != k]
        yield t
    # 1. drop single ops (and push/pop pairs stay balanced)
    for i in range(len(s.ops) - 1, -1, -1):
        if s.ops[i]["op"] in ("push", "pop", "look_at") or s.ops[i].get("why"):
            continue
        t = copy.deepcopy(s)
        del t.ops[i]
        if sum(op["op"] == "object" for op in t.ops) == 0:
            continue
        yield t
    for i, op in enumerate(s.ops):
        if op["op"] == "push":
            depth = 0
            for j in range(i, len(s.ops)):
                depth += {"push": 1, "pop": -1}.get(s.ops[j]["op"], 0)
                if depth == 0:
                    break
            t = copy.deepcopy(s)
            del t.ops[j]
            del t.ops[i]
            if _balanced(t.ops):
                yield t
    # 2. global state back to defaults
    for key, value in _DEFAULTS.items():
        if getattr(s, key) != value:
            t = copy.deepcopy(s)
            setattr(t, key, value)
            if key == "shade_model":
                t.ops = [op for op in t.ops if op["op"] != "shade"]
            yield t
    for key, value in _LIGHT_MODEL_DEFAULTS.items():
        if s.light_model.get(key) != value:
            t = copy.deepcopy(s)
            t.light_model[key] = value
            yield t
    # 3. parameters of lights and materials
    for i, op in enumerate(s.ops):
        if op["op"] == "light":
            for key in ("ambient", "diffuse", "specular", "spot_direction", "spot_exponent",
                        "spot_cutoff", "k0", "k1", "k2"):
                if op.get(key) is not None:
                    t = copy.deepcopy(s)
                    t.ops[i][key] = None
                    yield t
        if op["op"] == "material":
            for face in list(op["faces"]):
                for key in list(op["faces"][face]):
                    t = copy.deepcopy(s)
                    del t.ops[i]["faces"][face][key]
                    yield t
        if op["op"] == "object":
            if op.get("mid_material") is not None:
                t = copy.deepcopy(s)
                t.ops[i]["mid_material"] = None
                yield t
            if op["submit"] != "immediate":
                t = copy.deepcopy(s)
                t.ops[i]["submit"] = "immediate"
                yield t
            if len(op["runs"]) > 1:
                for keep in range(len(op["runs"])):
                    t = copy.deepcopy(s)
                    t.ops[i]["runs"] = [op["runs"][keep]]
                    yield t
            run = op["runs"][0]
            per = {"triangles": 3, "quads": 4}.get(op["prim"])
            if per and len(run) > per:
                half = (len(run) // per // 2) * per
                for part in (run[:half], run[half:]):
                    if part:
                        t = copy.deepcopy(s)
                        t.ops[i]["runs"] = [part] + op["runs"][1:]
                        t.ops[i]["submit"] = "immediate" if op["submit"] == "arrays" \
                            else op["submit"]
                        yield t


def reduce_scene(scene: Scene, size: tuple[int, int] = (128, 128), targets: Targets = TARGETS,
                 log: Callable[[str], None] | None = None, max_rounds: int = 60,
                 keep_pixels: int = 20) -> Scene:
    """A smaller scene that still misses a target (the input itself if nothing goes).

    A reduction is kept only while at least ``min(keep_pixels, original)`` pixels stay
    off target, so a scene with a large deviation is not reduced to an unrelated
    one-pixel edge tie.
    """
    original = bad_pixels(scene, size, targets)
    if not original:
        return scene
    need = min(keep_pixels, original)
    current = copy.deepcopy(scene)
    for _ in range(max_rounds):
        for candidate in _candidates(current):
            if bad_pixels(candidate, size, targets) >= need:
                current = candidate
                if log is not None:
                    log(f"kept: {len(current.ops)} ops, {current.features()}")
                break
        else:
            break
    return avoid_mesa_bugs(current)
