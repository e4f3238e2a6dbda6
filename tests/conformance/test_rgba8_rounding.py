"""RGBA8 storage of a float colour channel, at the rounding ties, against Mesa llvmpipe.

llvmpipe stores c as rint(float32(c) · 255f), the product in float32 (ties to even). A
float32 c whose float64 product c·255 lies just below or above k + ½ rounds to k + ½ in
float32: a float64 product gives the other byte. Measured here on float32 colours within
3 ulps of every tie (k + ½)/255, drawn unlit on GL_FLAT quads with glColor4f, against
phong's three conversions (the image kernels, the fragment path, Frame / to_rgba8) and
phong.gl's framebuffer.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from phong.conformance.runner import phong_render
from phong.frame import to_rgba8
from phong.pipeline.pixel import to_u8
from phong.pipeline.resolve import image as _image
from phong.reference import mesa


def near_ties() -> np.ndarray:
    """float32 values within 3 ulps of (k + ½)/255, k = 0..254, (1785,)."""
    out = []
    for k in range(255):
        t = np.float32((k + 0.5) / 255)
        down, up = [t], [t]
        for _ in range(3):
            down.append(np.nextafter(down[-1], np.float32(-1)))
            up.append(np.nextafter(up[-1], np.float32(2)))
        out += down[:0:-1] + up
    return np.array(out, np.float32)


def quads(vals: np.ndarray):
    def draw(GL, GLU, GLUT):
        GL.glShadeModel(GL.GL_FLAT)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        GL.glOrtho(0, len(vals), 0, 1, -1, 1)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        GL.glBegin(GL.GL_QUADS)
        for i, v in enumerate(vals.tolist()):
            GL.glColor4f(v, v, v, 1.0)
            GL.glVertex2f(i, 0)
            GL.glVertex2f(i + 1, 0)
            GL.glVertex2f(i + 1, 1)
            GL.glVertex2f(i, 1)
        GL.glEnd()
    return draw


@njit(cache=True)
def _kernel_bytes(vals, out_u8, out_bits):
    for i in range(vals.shape[0]):
        out_u8[i] = to_u8(vals[i])
        out_bits[i] = _image._u8_bits(vals[i])


def test_rgba8_rounds_the_float32_product_as_llvmpipe():
    vals = near_ties()
    assert vals.size == 1785 and np.unique(vals).size == 1785
    rgba, _ = mesa.MesaReference(vals.size, 1).render(quads(vals))
    want = rgba[0, :, 0]
    f64 = np.rint(vals.astype(np.float64) * 255.0).astype(np.uint8)
    assert (want != f64).sum() == 128  # the float64 product is one level off at these
    assert np.array_equal(want, np.rint(vals * np.float32(255)).astype(np.uint8))

    u8, bits = np.empty(vals.size, np.uint8), np.empty(vals.size, np.uint32)
    _kernel_bytes(vals, u8, bits)
    assert np.array_equal(u8, want)                      # pixel.to_u8 (fragment path)
    assert np.array_equal(bits & 0xFF, want)             # resolve.image._u8_bits (image path)
    assert np.array_equal(to_rgba8(vals), want)          # Frame.rgba8 / phong.output
    gl_rgba, _ = phong_render(quads(vals), vals.size, 1)
    assert np.array_equal(gl_rgba[0, :, 0], want)        # phong.gl's framebuffer
