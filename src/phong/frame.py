"""The result of a render: colour, depth, coverage and the per-term images."""

from __future__ import annotations

import io
from functools import cached_property
from pathlib import Path

import numpy as np

TERMS = ("ambient", "diffuse", "specular", "emission")


def to_rgba8(color: np.ndarray) -> np.ndarray:
    """Float RGBA in [0,1] → uint8 as GL stores it: round(c·255), the product in float32 as
    llvmpipe forms it (docs/GL-SEMANTICS.md §4)."""
    return np.rint(np.clip(color, 0.0, 1.0).astype(np.float32) * np.float32(255.0)).astype(np.uint8)


class Frame:
    """One rendered image, in image orientation (row 0 = top).

    ``color``: (H, W, 4) float32 in [0, 1]; ``rgba8``: (H, W, 4) uint8; ``depth``: (H, W)
    float32 window z (the clear value where nothing was drawn); ``terms``: ambient /
    diffuse / specular / emission (H, W, 4) float32, unclamped, summed over lights
    (present when the render asked for them). ``fragments``: the visible fragments as
    compact arrays (pixel, tri, bary), GL orientation (row 0 = bottom); ``mask``,
    ``triangle`` and ``bary`` images are built from them.

    The renderer passes zero-argument callables for color, fragments and terms (and depth,
    with width and height given), and a one-argument one (taking the frame) for rgba8:
    each is computed on first use, so a frame costs only what is read from it.
    """

    def __init__(self, color, depth: np.ndarray, fragments, terms=None, info: dict | None = None,
                 rgba8=None, *, width: int | None = None, height: int | None = None) -> None:
        self._sources = dict(color=color, fragments=fragments,
                             terms={} if terms is None else terms, rgba8=rgba8, depth=depth)
        if not callable(depth):
            self.depth = depth
        self.info = {} if info is None else info
        self.height, self.width = (int(depth.shape[0]), int(depth.shape[1])) if width is None \
            else (int(height), int(width))

    def _get(self, name: str):
        v = self._sources[name]
        return v() if callable(v) else v

    def __repr__(self) -> str:
        return f"Frame({self.width}x{self.height}, shading={self.info.get('shading')!r})"

    @cached_property
    def depth(self) -> np.ndarray:
        """(H, W) float32 window z (given at construction, or computed on first use)."""
        return self._get("depth")

    @cached_property
    def color(self) -> np.ndarray:
        """(H, W, 4) float32 in [0, 1]."""
        return self._get("color")

    @cached_property
    def fragments(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(pixel, tri, bary) of the visible fragments, GL orientation (row 0 = bottom)."""
        return self._get("fragments")

    @cached_property
    def terms(self) -> dict[str, np.ndarray]:
        """The per-term images (empty when the render did not ask for them)."""
        return self._get("terms")

    def _image(self, values: np.ndarray, fill, dtype) -> np.ndarray:
        pixel = self.fragments[0]
        shape = (self.height * self.width,) + values.shape[1:]
        img = np.full(shape, fill, dtype=dtype)
        img[pixel] = values
        return img.reshape((self.height, self.width) + values.shape[1:])[::-1]

    @cached_property
    def mask(self) -> np.ndarray:
        """(H, W) bool: pixels a triangle covers."""
        return self._image(np.ones(len(self.fragments[0]), dtype=bool), False, bool)

    @cached_property
    def triangle(self) -> np.ndarray:
        """(H, W) int64 index of the visible triangle, −1 where none."""
        return self._image(self.fragments[1], -1, np.int64)

    @cached_property
    def bary(self) -> np.ndarray:
        """(H, W, 3) float32 perspective-correct barycentric weights of that triangle."""
        return self._image(self.fragments[2], 0.0, np.float32)

    @cached_property
    def rgba8(self) -> np.ndarray:
        """(H, W, 4) uint8, round(c·255)."""
        src = self._sources["rgba8"]
        if src is not None:
            return src(self) if callable(src) else src
        from phong.pipeline.resolve.fragments import rgba8

        return rgba8(self.color[::-1])

    def term_rgba8(self, name: str) -> np.ndarray:
        """One term as an opaque (H, W, 4) uint8 image (clamped for display)."""
        if name not in TERMS or not self._sources["terms"]:
            raise ValueError(
                f"term must be one of {sorted(self.terms) or list(TERMS)} "
                f"(render with terms=True); got {name!r}"
            )
        img = to_rgba8(self.terms[name])
        img[..., 3] = np.where(self.mask, 255, 0)
        return img

    def save(self, path: str | Path, *, terms: bool = False) -> list[Path]:
        """Write the colour image as PNG; with ``terms``, also ``<stem>_<term>.png`` beside it."""
        from PIL import Image

        path = Path(path)
        Image.fromarray(self.rgba8, "RGBA").save(path)
        written = [path]
        if terms:
            for name in TERMS:
                p = path.with_name(f"{path.stem}_{name}{path.suffix or '.png'}")
                Image.fromarray(self.term_rgba8(name), "RGBA").save(p)
                written.append(p)
        return written

    def _repr_png_(self) -> bytes:
        from PIL import Image

        buf = io.BytesIO()
        Image.fromarray(self.rgba8, "RGBA").save(buf, format="PNG")
        return buf.getvalue()
