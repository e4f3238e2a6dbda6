"""The Phong image's background pixels are to_u8 of the background colour (GL 2.1 §4.2.3
clear, then the 8-bit conversion of docs/GL-SEMANTICS.md §4), whichever specialization of
lit_tiles draws them: lit_tiles packs it with clamp01's selects and _pack_unit."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from phong.lighting import Light, LightModel, Material
from phong.mesh import uv_sphere
from phong.pipeline import Camera, Renderer

_SPHERE = uv_sphere(1.0, 12, 8)
_channel = st.one_of(st.floats(-2.0, 3.0, width=32), st.sampled_from(
    [0.0, -0.0, 1.0, 0.5 / 255, 1.5 / 255, 254.5 / 255, np.nextafter(np.float32(1), 2)]))


def _to_u8(bg):
    v = np.clip(np.asarray(bg, dtype=np.float32), np.float32(0), np.float32(1))
    return np.rint(v * np.float32(255.0)).astype(np.uint8)


@settings(max_examples=40, deadline=None)
@given(bg=st.tuples(_channel, _channel, _channel, _channel),
       model=st.sampled_from([LightModel(), LightModel(two_side=True)]))
def test_background_pixels_are_to_u8_of_the_background(bg, model):
    frame = Renderer(24, 20).render(
        _SPHERE, [Light.point((1.0, 1.0, 3.0))], Material(), shading="phong",
        camera=Camera.look_at(eye=(0.0, 0.0, 6.0)), background=tuple(float(c) for c in bg),
        light_model=model)
    rgba8 = np.asarray(frame.rgba8)
    for y, x in ((0, 0), (0, 23), (19, 0), (19, 23)):  # corners: outside the sphere
        np.testing.assert_array_equal(rgba8[y, x], _to_u8(bg))
