"""The rendering pipeline, one module per stage, in the order data flows:

    vertex   eye-space positions, normals and clip coordinates   (GL 2.1 §2.11)
    raster   clipping, setup, binning, per-tile coverage + depth   (§2.12-§3.6)
    light    the lighting equation §2.14.1: reference + SIMD lanes
    fragment per-fragment operations in submission order        (§3.8-§4.1)
    resolve  visibility buffer / fragments → colours → RGBA8       (§3.5.1, §4.3)
    renderer the driver: Camera, Renderer, render()

``pixel`` holds the per-pixel arithmetic several stages share. The public names of
the driver (``Camera``, ``Renderer``, ``render``, ``resolve_colors``, …) load on first
use, so that importing a stage does not import the driver.
"""

from __future__ import annotations

import importlib

__all__ = ["Camera", "Renderer", "render", "interpolate", "resolve_colors", "SHADINGS"]

_RENDER = {"Camera", "Renderer", "render", "interpolate", "resolve_colors", "SHADINGS",
           "as_mesh", "vertex_stage", "eye_normals", "flat_inputs", "frame_fragments",
           "shade_fragments", "phong_inputs"}


def __getattr__(name: str):
    if name in _RENDER:
        return getattr(importlib.import_module("phong.pipeline.renderer"), name)
    raise AttributeError(f"module 'phong.pipeline' has no attribute {name!r}")
