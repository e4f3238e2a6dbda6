"""Clipping, triangle setup and the Numba tiled rasterizer (GL 2.1 §3.6, llvmpipe rules).

    target = RasterTarget(width, height)
    frags = rasterize(target, clip, triangles, viewport=(0, 0, W, H), ...)

See docs/ARCHITECTURE.md, "The raster stage's API", and docs/GL-SEMANTICS.md §4,
"Rasterization and interpolation".
"""

from phong.pipeline.raster.core import DEPTH_FUNCS, Fragments, Visibility, rasterize, visibility
from phong.pipeline.raster.target import RasterTarget

__all__ = ["rasterize", "visibility", "Visibility", "Fragments", "RasterTarget", "DEPTH_FUNCS"]
