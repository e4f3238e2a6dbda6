"""The image stage (phong._image): an RGBA8 image drawn in packed blocks equals, bit for bit,
the float image drawn run by run, rounded as GL stores 8 bits."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from phong.lighting import Light, LightModel, Material
from phong.mesh import Mesh, uv_sphere
from phong.pipeline import Camera, Renderer
from phong.pipeline.raster.core import TILE
from phong.pipeline.resolve import image as _image


def _u8(color):
    return np.rint(color.astype(np.float32) * np.float32(255)).astype(np.uint8)


def _draw_calls(monkeypatch):
    """Record the (vis, inputs) of every _image.draw call."""
    calls = []
    real = _image.draw

    def spy(vis, inputs, out_color=None, out_rgba8=None):
        calls.append((vis, inputs))
        return real(vis, inputs, out_color=out_color, out_rgba8=out_rgba8)

    monkeypatch.setattr(_image, "draw", spy)
    return calls


def _tiles_with_clipped_winners(vis):
    """Per tile with winners: does one of them come from a clipped sub-triangle?"""
    out = []
    for k in range(vis.tile_count.shape[0]):
        if vis.tile_count[k] == 0:
            continue
        e = vis.vis[k * TILE * TILE:(k + 1) * TILE * TILE]
        e = e[e >= 0]
        out.append(bool((vis.items[e] >= vis.T).any()))
    return np.array(out)


@pytest.mark.parametrize("shading", ["flat", "gouraud"])
@pytest.mark.parametrize("two_side", [False, True])
def test_packed_rgba8_equals_the_float_image_with_clipped_tiles(monkeypatch, shading, two_side):
    """The near plane cuts the sphere: tiles holding a clipped winner are drawn run by run,
    the others in packed blocks (back faces through the hole: the back colours)."""
    calls = _draw_calls(monkeypatch)
    mesh = uv_sphere(1.0, 40, 28)
    cam = Camera.look_at((0.2, 0.3, 1.9), (0, 0, 0), fovy=75, near=1.2, far=5)
    lights = [Light.point((1.5, 2.0, 2.5), attenuation=(1, 0.1, 0.02)),
              Light.directional((-0.3, 0.2, 1.0), color=(0.3, 0.6, 1.0))]
    mat = Material(diffuse=(0.8, 0.4, 0.3, 0.8), specular=(0.9, 0.9, 0.9, 1), shininess=20)
    back = Material(diffuse=(0.1, 0.9, 0.2, 0.5))
    frame = Renderer(203, 157).render(
        mesh, lights, mat, camera=cam, shading=shading, cull="none", background=(0.1, 0.2, 0.3, 0.5),
        light_model=LightModel(two_side=two_side), back_material=back if two_side else None)
    rgba8 = frame.rgba8.copy()
    np.testing.assert_array_equal(rgba8, _u8(frame.color))
    clipped = _tiles_with_clipped_winners(calls[0][0])
    assert clipped.any() and not clipped.all()
    assert not frame.info["front_facing"].all()


# saturating: red and green clamp to 1 at many vertices, blue is 0 wherever the highlight
# is not, alpha is 1 everywhere (packed_tiles does not clamp what it interpolates)
_SATURATING = Material(ambient=(0, 0, 0, 1), diffuse=(1, 1, 0, 1), specular=(1, 1, 1, 1),
                       emission=(0.5, 0.5, 0, 1), shininess=7)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), shading=st.sampled_from(["flat", "gouraud"]),
       size=st.tuples(st.integers(1, 90), st.integers(1, 90)), saturating=st.booleans())
def test_packed_rgba8_equals_the_float_image_for_triangle_soups(seed, shading, size, saturating):
    """Random overlapping triangles of every size (runs of 1 to 32+ pixels, cut at tile
    edges), front and back facing, one crossing the near plane or none, at any image size,
    with vertex colours inside [0, 1] or clamped to its ends."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 60))
    verts = rng.uniform(-1.5, 1.0, (3 * n, 3))
    if seed & 2:
        verts[0, 2] = 1.8  # in front of the near plane (z = 1.3): the first triangle is clipped
    normals = rng.normal(size=(3 * n, 3))
    mesh = Mesh(verts, np.arange(3 * n).reshape(n, 3), normals=normals)
    cam = Camera.look_at((0, 0, 2.2), (0, 0, 0), fovy=60, near=0.9, far=6)
    mat = _SATURATING if saturating else Material(shininess=7)
    frame = Renderer(*size).render(mesh, [Light.point((1, 2, 3))], mat,
                                   camera=cam, shading=shading, cull="none",
                                   light_model=LightModel(two_side=bool(seed & 1)))
    rgba8 = frame.rgba8.copy()
    np.testing.assert_array_equal(rgba8, _u8(frame.color))
