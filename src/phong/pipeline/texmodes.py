"""Texture wrap modes and minification filters, numbered as the fragment stage's kernels
read them: shared by :mod:`phong.texture` and :mod:`phong.pipeline.fragment`, so that a
Texture is made and checked without importing the fragment kernels."""

__all__ = ["TEX_WRAPS", "TEX_MIN_FILTERS"]

#: wrap modes (GL 2.1 §3.8.7)
TEX_WRAPS = {"repeat": 0, "clamp": 1, "clamp_to_border": 2, "mirrored_repeat": 3,
             "clamp_to_edge": 4}
#: minification filters: (filter within a level, mip filter 0 none / 1 nearest / 2 linear)
TEX_MIN_FILTERS = {"nearest": (0, 0), "linear": (1, 0),
                   "nearest_mipmap_nearest": (0, 1), "linear_mipmap_nearest": (1, 1),
                   "nearest_mipmap_linear": (0, 2), "linear_mipmap_linear": (1, 2)}
