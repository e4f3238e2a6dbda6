"""Context.read_rgba's one-pass kernel (phong.pipeline.framebuffer.rgba8)
stores every float32 value as the NumPy expression it replaced does: NaN → 0, clamp, rint(float32(c) · 255f), rows
flipped."""

from __future__ import annotations

import numpy as np

from phong.pipeline.framebuffer import rgba8


def _numpy(color, h, w):
    c = np.nan_to_num(color, nan=0.0)
    rgba = np.rint(np.clip(c, 0.0, 1.0).astype(np.float32) * np.float32(255.0)).astype(np.uint8)
    return rgba.reshape(h, w, 4)[::-1].copy()


def test_every_tie_and_its_neighbours():
    """All 8-bit ties k/255 + 1/510 with their float32 neighbours, and a dense sweep of
    [-0.01, 1.01] with its neighbours."""
    ties = ((np.arange(256) + 0.5) / 255).astype(np.float32)
    v = np.concatenate([ties, np.nextafter(ties, np.float32(2)), np.nextafter(ties, np.float32(-2)),
                        np.linspace(-0.01, 1.01, 400_000, dtype=np.float32)])
    v = np.concatenate([v, np.nextafter(v, np.float32(2)), np.nextafter(v, np.float32(-2))])
    v = v[: (v.size // 400) * 400]
    c = v.reshape(-1, 4)
    h, w = c.shape[0] // 100, 100
    np.testing.assert_array_equal(rgba8(c, h, w), _numpy(c, h, w))


def test_special_values():
    c = np.array([[np.nan, np.inf, -np.inf, -0.0], [2.0, -1.0, 0.5 / 255, 1.0],
                  [np.float32(1e-30), 0.999, 254.5 / 255, np.nan]], np.float32)
    c = np.vstack([c, c[::-1]])
    assert np.array_equal(rgba8(c, 2, 3), _numpy(c, 2, 3))
    assert rgba8(c, 2, 3)[1, 0].tolist() == [0, 255, 0, 0]   # row 0 of GL is the bottom
