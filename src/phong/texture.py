"""A diffuse texture for the core renderer (GL 2.1 §3.8 with GL_MODULATE).

A :class:`Texture` is an RGBA image and how GL samples it (wrap modes, filters); a mesh
carries one with its per-vertex texture coordinates (``Mesh.texture``, ``Mesh.uv``), from
an OBJ's ``map_Kd`` or a glTF ``baseColorTexture``, or given in Python. The renderer
modulates the lit colour by the texel as GL's GL_MODULATE environment, before the colour
sum: with GL_SEPARATE_SPECULAR_COLOR the specular highlight is added after texturing and
stays white. Sampling is the GL layer's (``phong.pipeline.fragment``: llvmpipe's NEAREST,
8.8 fixed-point LINEAR, mipmaps with its level of detail, every wrap mode; LINEAR in
float under CLAMP / CLAMP_TO_BORDER / MIRRORED_REPEAT as llvmpipe), run on the
visibility path's winners by ``phong.pipeline.texturing``.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from phong.pipeline.texmodes import TEX_MIN_FILTERS, TEX_WRAPS

if TYPE_CHECKING:
    from phong.pipeline.fragment import Texture2D

__all__ = ["Texture", "WRAPS", "MAG_FILTERS", "MIN_FILTERS", "ORIGINS"]

WRAPS = tuple(TEX_WRAPS)
MAG_FILTERS = ("nearest", "linear")
MIN_FILTERS = tuple(TEX_MIN_FILTERS)
ORIGINS = ("bottom", "top")


def _choice(name: str, value, allowed) -> str:
    if value not in allowed:
        raise ValueError(f"{name} must be one of {', '.join(allowed)}; got {value!r}")
    return value


def _rgba8(image, name: str) -> np.ndarray:
    """(h, w, 4) uint8 from an (h, w), (h, w, 1..4) uint8 array or float array in [0, 1]
    (grey: luminance; 2 channels: luminance + alpha; 3: RGB with alpha 1)."""
    a = np.asarray(image)
    if a.ndim == 2:
        a = a[:, :, None]
    if a.ndim != 3 or a.shape[2] not in (1, 2, 3, 4) or a.shape[0] == 0 or a.shape[1] == 0:
        raise ValueError(f"{name} must be an image array of shape (h, w), (h, w, 3) or "
                         f"(h, w, 4) (1 to 4 channels, h, w >= 1); got shape {a.shape}")
    if a.dtype == np.uint8:
        u = a
    elif np.issubdtype(a.dtype, np.floating):
        if not np.all(np.isfinite(a)) or a.min() < 0.0 or a.max() > 1.0:
            raise ValueError(f"{name} as floats must hold finite values in [0, 1]")
        u = np.rint(a.astype(np.float32) * np.float32(255.0)).astype(np.uint8)
    else:
        raise ValueError(f"{name} must be uint8 or float in [0, 1]; got dtype {a.dtype}")
    k = u.shape[2]
    if k == 1:
        u = np.concatenate([u, u, u, np.full_like(u, 255)], axis=2)
    elif k == 2:
        u = np.concatenate([u[..., :1]] * 3 + [u[..., 1:]], axis=2)
    elif k == 3:
        u = np.concatenate([u, np.full_like(u[..., :1], 255)], axis=2)
    return np.ascontiguousarray(u)


@dataclass(frozen=True, eq=False)
class Texture:
    """A 2D texture: ``image`` (h, w, 4) uint8 as given (row 0 = the image's top row, as
    Pillow or imageio read a file; grey, grey + alpha, RGB or float [0, 1] images are
    converted), sampled GL's way.

    ``origin``: where texture coordinate t = 0 lies — "bottom" (OBJ's ``vt`` and GL's
    convention: v points up the image) or "top" (glTF's TEXCOORD: v points down).
    ``wrap_s`` / ``wrap_t``: repeat, clamp, clamp_to_border, mirrored_repeat or
    clamp_to_edge (GL_TEXTURE_WRAP_*); ``mag_filter`` nearest or linear; ``min_filter``
    one of GL's six (the four mipmap ones build the levels as GL_GENERATE_MIPMAP does on
    llvmpipe); ``border`` the border colour (clamp_to_border). Environment: GL_MODULATE.
    """

    image: np.ndarray
    wrap_s: str = "repeat"
    wrap_t: str = "repeat"
    mag_filter: str = "linear"
    min_filter: str = "linear"
    origin: str = "bottom"
    border: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    name: str = ""

    def __post_init__(self) -> None:
        object.__setattr__(self, "image", _rgba8(self.image, "image"))
        self.image.setflags(write=False)
        _choice("wrap_s", self.wrap_s, WRAPS)
        _choice("wrap_t", self.wrap_t, WRAPS)
        _choice("mag_filter", self.mag_filter, MAG_FILTERS)
        _choice("min_filter", self.min_filter, MIN_FILTERS)
        _choice("origin", self.origin, ORIGINS)
        b = tuple(float(v) for v in np.asarray(self.border, dtype=np.float64).reshape(-1))
        if len(b) != 4 or not all(0.0 <= v <= 1.0 for v in b):
            raise ValueError(f"border must be an RGBA colour of 4 values in [0, 1]; "
                             f"got {self.border!r}")
        object.__setattr__(self, "border", b)

    def __repr__(self) -> str:
        h, w = self.image.shape[:2]
        return (f"Texture({self.name or 'image'} {w}×{h}, wrap=({self.wrap_s}, {self.wrap_t}), "
                f"filters=({self.min_filter}, {self.mag_filter}), origin={self.origin})")

    @classmethod
    def open(cls, path: str | Path, **kw) -> Texture:
        """The texture of an image file (PNG, JPEG, ... through Pillow)."""
        p = Path(path)
        if not p.is_file():
            raise ValueError(f"texture path {str(p)!r} does not exist (or is not a file)")
        from PIL import Image

        try:
            with Image.open(p) as im:
                im = im.convert("RGBA")
                data = np.asarray(im, dtype=np.uint8)
        except OSError as e:
            raise ValueError(f"texture path {str(p)!r} is not an image Pillow can read: {e}") \
                from None
        return cls(data, name=kw.pop("name", p.name), **kw)

    @property
    def texels(self) -> np.ndarray:
        """(h, w, 4) uint8 in GL's order: row 0 is t = 0 (glTexImage2D's first row)."""
        return self.image[::-1] if self.origin == "bottom" else self.image

    @functools.cached_property
    def stage(self) -> Texture2D:
        """The fragment stage's Texture2D (GL_MODULATE, mipmaps built when filtered with)."""
        from phong.pipeline.fragment import Texture2D
        from phong.pipeline.texturing import mipmaps

        t8 = np.ascontiguousarray(self.texels)
        levels = mipmaps(t8) if TEX_MIN_FILTERS[self.min_filter][1] else ()
        return Texture2D(texels=t8, base="rgba", wrap_s=self.wrap_s, wrap_t=self.wrap_t,
                         filter=self.mag_filter, env="modulate", border=self.border,
                         levels=levels, min_filter=self.min_filter)
