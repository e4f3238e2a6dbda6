"""phong: the classic fixed-function lighting pipeline, headless and exact.

The lighting equation (``Light``, ``Material``, ``LightModel``, ``shade``) is
imported eagerly; the renderer (``render``, ``Renderer``, ``Camera``) and meshes
(``Mesh``, ``load``) load on first use, so ``import phong`` stays light.
"""

import gc as _gc

# The imports below (NumPy's, Numba's and phong's modules: ~100k long-lived objects, a few
# hundred objects of garbage) run without the cyclic garbage collector, and what they leave
# is frozen (gc.freeze: kept out of every later collection), which would otherwise
# traverse it over and over, the first image's imports and kernel loads included.
_gc_on = _gc.isenabled()
_gc.disable()
try:
    from phong.runtime import cachestamp as _cachestamp

    _cachestamp.check()  # before any kernel loads: stale Numba cache files of changed sources go

    from phong.runtime import cacheload as _cacheload

    _cacheload.install()  # cached kernels load without setting Numba's compiler up

    from phong.pipeline.light import Light, LightModel, Material, Shading, shade
finally:
    if _gc_on:
        _gc.freeze()
        _gc.enable()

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
