"""The result of a render: colour, depth, coverage and the per-term images."""

from __future__ import annotations

import io
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np

TERMS = ("ambient", "diffuse", "specular", "emission")


def to_rgba8(color: np.ndarray) -> np.ndarray:
    """Float RGBA in [0,1] → uint8 as GL stores it: round(c·255) (GL-LIGHTING §4)."""
    return np.rint(np.clip(color, 0.0, 1.0) * 255.0).astype(np.uint8)


@dataclass(frozen=True)
class Frame:
    """One rendered image, in image orientation (row 0 = top).

    ``color``: (H, W, 4) float32 in [0, 1]; ``depth``: (H, W) float32 window z
    (the clear value where nothing was drawn); ``terms``: ambient / diffuse /
    specular / emission (H, W, 4) float32, unclamped, summed over lights
    (present when the render asked for them). ``fragments``: the visible
    fragments as compact arrays (pixel, tri, bary), GL orientation (row 0 =
    bottom); ``mask``, ``triangle`` and ``bary`` images are built from them on
    first use.
    """

    color: np.ndarray
    depth: np.ndarray
    fragments: tuple[np.ndarray, np.ndarray, np.ndarray]
    terms: dict[str, np.ndarray] = field(default_factory=dict)
    info: dict = field(default_factory=dict, repr=False, compare=False)
    # Where rgba8 may be written: a callable returning an (H, W, 4) uint8 C-contiguous
    # buffer (the renderer's reusable ones), or None for a fresh array.
    rgba8_buffer: object = field(default=None, repr=False, compare=False)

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

    @property
    def width(self) -> int:
        return int(self.color.shape[1])

    @property
    def height(self) -> int:
        return int(self.color.shape[0])

    @cached_property
    def rgba8(self) -> np.ndarray:
        """(H, W, 4) uint8, round(c·255)."""
        from phong._resolve import rgba8

        out = None if self.rgba8_buffer is None else self.rgba8_buffer()
        return rgba8(self.color[::-1], out=out)

    def term_rgba8(self, name: str) -> np.ndarray:
        """One term as an opaque (H, W, 4) uint8 image (clamped for display)."""
        if name not in self.terms:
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
