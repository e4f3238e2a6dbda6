"""The fragment stage's masks against Mesa: glColorMask and glDepthMask between draws
(the ordered path for a partial colour mask, the visibility path otherwise)."""

import numpy as np
import pytest

from phong.conformance.metrics import TARGETS, compare
from phong.conformance.runner import phong_render
from phong.reference import mesa

W = H = 64


def _scene(GL, GLU, GLUT, color_mask, depth_mask, shade):
    GL.glClearColor(0.2, 0.4, 0.6, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glShadeModel(shade)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(40, 1, 1, 10)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(0, 0.5, 4, 0, 0, 0, 0, 1, 0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (2, 2, 2, 1))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.8, 0.6, 0.3, 1))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (0.5, 0.5, 0.5, 1))
    GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 20)
    GLUT.glutSolidSphere(0.8, 32, 24)  # everything written
    # the masked draw: a torus through the sphere
    GL.glColorMask(*color_mask)
    GL.glDepthMask(depth_mask)
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.2, 0.7, 0.9, 1))
    GL.glPushMatrix()
    GL.glRotatef(60, 1, 0, 0)
    GLUT.glutSolidTorus(0.25, 0.9, 24, 32)
    GL.glPopMatrix()
    # and after it, all channels again: where depth was not written, this cube shows
    GL.glColorMask(GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE)
    GL.glDepthMask(GL.GL_TRUE)
    GL.glTranslatef(0.0, 0.0, -0.6)
    GLUT.glutSolidCube(1.2)


@pytest.mark.parametrize("color_mask, depth_mask", [
    ((True, False, True, True), True),
    ((False, True, False, True), False),
    ((True, True, True, True), False),
    ((False, False, False, False), True),
])
@pytest.mark.parametrize("shade", ["smooth", "flat"])
def test_masks_match_mesa(mesa_ok, color_mask, depth_mask, shade):
    def draw(GL, GLU, GLUT):
        model = GL.GL_SMOOTH if shade == "smooth" else GL.GL_FLAT
        _scene(GL, GLU, GLUT, tuple(GL.GL_TRUE if m else GL.GL_FALSE for m in color_mask),
               GL.GL_TRUE if depth_mask else GL.GL_FALSE, model)

    ref_rgba, ref_depth = mesa.MesaReference(W, H).render(draw)
    rgba, depth = phong_render(draw, W, H)
    clear = np.array([51, 102, 153, 255], np.uint8)  # glClearColor in 8 bits
    c = compare(ref_rgba, ref_depth, rgba, depth, clear_rgba=clear)
    assert c.failures(TARGETS) == [], c
    assert c.both > 500  # something was drawn and compared
