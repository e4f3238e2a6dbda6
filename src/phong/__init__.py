"""phong: the classic fixed-function lighting pipeline, headless and exact."""

from phong.lighting import Light, LightModel, Material, Shading, shade

__all__ = ["Light", "LightModel", "Material", "Shading", "shade"]
__version__ = "0.1.0"
