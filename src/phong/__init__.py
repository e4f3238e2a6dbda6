"""phong: the classic fixed-function lighting pipeline, headless and exact.

The lighting equation (``Light``, ``Material``, ``LightModel``, ``shade``) is
imported eagerly; the renderer (``render``, ``Renderer``, ``Camera``) and meshes
(``Mesh``, ``load``) load on first use, so ``import phong`` stays light.
"""

from phong.runtime import cachestamp as _cachestamp

_cachestamp.check()  # before any kernel loads: stale Numba cache files of changed sources go

from phong.pipeline.light import Light, LightModel, Material, Shading, shade  # noqa: E402

__all__ = ["Light", "LightModel", "Material", "Shading", "shade",
           "render", "Renderer", "Camera", "Frame", "Mesh", "Texture", "load"]
__version__ = "0.1.0"

_LAZY = {"render": "phong.pipeline.renderer", "Renderer": "phong.pipeline.renderer",
         "Camera": "phong.pipeline.renderer",
         "Frame": "phong.frame", "Mesh": "phong.mesh", "load": "phong.assets",
         "Texture": "phong.texture"}


def __getattr__(name: str):
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'phong' has no attribute {name!r}")


# The scene file (phong.scene): phong.Scene.load("scene.toml").render()
_LAZY["Scene"] = "phong.scene"
__all__.append("Scene")
