"""The raster stage's public API (its home is :mod:`phong.pipeline.raster`)."""

from phong.pipeline.raster import DEPTH_FUNCS, Fragments, RasterTarget, Visibility, rasterize, visibility

__all__ = ["rasterize", "visibility", "Visibility", "Fragments", "RasterTarget", "DEPTH_FUNCS"]
