"""Smooth shading of a constant colour (docs/GL-SEMANTICS.md §26), against Mesa.

llvmpipe interpolates a colour through planes set up in float32 (lp_state_setup.c): the
gradients of a colour equal at the three vertices are exactly 0, so under an
orthographic projection (every 1/w = 1) each pixel gets the colour itself and stores
rint(c·255). phong interpolates c0 + b1·(c1 − c0) + b2·(c2 − c0), which for c0 = c1 = c2
is c exactly too. The channels are drawn from the values where an error of one ulp
changes the stored byte (0.5 → 127.5, (k + ½)/255): b0·c + b1·c + b2·c (the form used
before) stored 127 instead of 128 on some pixels of such triangles.

Under a perspective projection llvmpipe premultiplies by each vertex's 1/w and divides
by the 1/w plane, which is not exactly c at a tie; phong stays exactly c there, within 1
of Mesa (measured counts in §26).
"""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from phong.conformance.runner import phong_render

W = H = 64  # the size of the reference fixture
TIES = [0.5, (127 + 0.5) / 255, (0 + 0.5) / 255, (254 + 0.5) / 255, (64 + 0.5) / 255]
channel = st.one_of(st.sampled_from(TIES), st.floats(0.0, 1.0, width=32))
coord = st.floats(-1.0, 1.0, width=32)


def _stored(c: float) -> int:
    """The byte an RGBA8 buffer stores for channel value c (§4): rint(float32(c)·255)."""
    return int(np.rint(np.float32(c) * np.float32(255.0)))


def _draw(colour, corners, perspective):
    def draw(GL, GLU, GLUT):
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        if perspective:
            GL.glFrustum(-1, 1, -1, 1, 1, 10)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        GL.glShadeModel(GL.GL_SMOOTH)
        GL.glBegin(GL.GL_TRIANGLES)
        for x, y, z in corners:
            GL.glColor4f(*colour)   # the same colour at every vertex
            GL.glVertex3f(x, y, z)
        GL.glEnd()
    return draw


def _corners(xy, zs, perspective):
    if perspective:  # in front of the camera, w from 1.5 to 9
        return [(3 * x, 3 * y, -(1.5 + 7.5 * z)) for (x, y), z in zip(xy, zs, strict=True)]
    return [(x, y, 0.9 * (2 * z - 1)) for (x, y), z in zip(xy, zs, strict=True)]


triangle = st.tuples(st.tuples(coord, coord), st.tuples(coord, coord), st.tuples(coord, coord))
depths = st.tuples(*[st.floats(0.0, 1.0, width=32)] * 3)


@settings(max_examples=60, deadline=None, suppress_health_check=list(HealthCheck))
@given(colour=st.tuples(channel, channel, channel, channel), xy=triangle, zs=depths)
def test_orthographic_constant_colour_is_the_colour_in_mesa_and_phong(reference, colour, xy,
                                                                       zs):
    draw = _draw(colour, _corners(xy, zs, False), False)
    mesa_rgba, _ = reference.render(draw)
    phong_rgba, _ = phong_render(draw, W, H)
    want = np.array([_stored(c) for c in colour], np.uint8)
    covered = mesa_rgba[..., 3] > 0 if want[3] > 0 else mesa_rgba.any(-1) | phong_rgba.any(-1)
    if want[3] > 0:
        np.testing.assert_array_equal(covered, phong_rgba[..., 3] > 0)
    np.testing.assert_array_equal(mesa_rgba[covered], np.broadcast_to(want, mesa_rgba[covered].shape))
    np.testing.assert_array_equal(phong_rgba[covered], mesa_rgba[covered])


@settings(max_examples=40, deadline=None, suppress_health_check=list(HealthCheck))
@given(colour=st.tuples(channel, channel, channel, st.just(1.0)), xy=triangle, zs=depths)
def test_perspective_constant_colour_is_the_colour_in_phong_within_1_of_mesa(reference, colour,
                                                                               xy, zs):
    draw = _draw(colour, _corners(xy, zs, True), True)
    mesa_rgba, _ = reference.render(draw)
    phong_rgba, _ = phong_render(draw, W, H)
    covered = mesa_rgba[..., 3] > 0
    np.testing.assert_array_equal(covered, phong_rgba[..., 3] > 0)
    want = np.array([_stored(c) for c in colour], np.uint8)
    np.testing.assert_array_equal(phong_rgba[covered], np.broadcast_to(want, phong_rgba[covered].shape))
    d = np.abs(mesa_rgba[covered].astype(int) - want.astype(int))
    assert d.max(initial=0) <= 1
