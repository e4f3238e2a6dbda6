"""Opaque GL draws through pipeline.resolve.winners (Context.WINNERS) leave the colour and
depth buffers bit for bit as the Fragments path (resolve_colors) does."""

from __future__ import annotations

import numpy as np
import pytest

from phong.gl import GL, GLU, GLUT, _context
from phong.gl import _constants as C
from phong.gl._context import Context


def _scene(flat: bool, two_side: bool, separate: bool, lit: bool):
    GL.glClearColor(0.2, 0.3, 0.4, 0.5)
    GL.glClear(C.GL_COLOR_BUFFER_BIT | C.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(C.GL_DEPTH_TEST)
    GL.glMatrixMode(C.GL_PROJECTION)
    GLU.gluPerspective(50.0, 77 / 45, 1.0, 20.0)
    GL.glMatrixMode(C.GL_MODELVIEW)
    GL.glTranslatef(0.1, -0.2, -3.0)
    GL.glRotatef(35.0, 1.0, 0.4, 0.2)
    if flat:
        GL.glShadeModel(C.GL_FLAT)
    if lit:
        GL.glEnable(C.GL_LIGHTING)
        GL.glEnable(C.GL_LIGHT0)
        GL.glEnable(C.GL_NORMALIZE)
        GL.glLightfv(C.GL_LIGHT0, C.GL_POSITION, (1.0, 2.0, 3.0, 1.0))
        GL.glMaterialfv(C.GL_FRONT_AND_BACK, C.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
        GL.glMaterialf(C.GL_FRONT_AND_BACK, C.GL_SHININESS, 20.0)
        GL.glMaterialfv(C.GL_BACK, C.GL_DIFFUSE, (0.1, 0.9, 0.2, 1.0))
        if two_side:
            GL.glLightModeli(C.GL_LIGHT_MODEL_TWO_SIDE, 1)
        if separate:
            GL.glLightModeli(C.GL_LIGHT_MODEL_COLOR_CONTROL, C.GL_SEPARATE_SPECULAR_COLOR)
    q = GLU.gluNewQuadric()
    for k in range(3):   # open cylinders (back faces seen), the near plane cuts the last
        GL.glPushMatrix()
        GL.glTranslatef(-1.0 + k, 0.0, 0.9 * k)
        GL.glScalef(0.6, 0.6, 0.6)
        GLUT.glutSolidSphere(0.6, 18, 12)
        GLU.gluCylinder(q, 0.5, 0.3, 1.2, 16, 3)
        GL.glPopMatrix()
    GL.glDisable(C.GL_LIGHTING)
    GL.glBegin(C.GL_TRIANGLES)   # unlit colours outside [0, 1]
    for x, c in ((-0.8, (1.5, -0.2, 0.5)), (0.8, (0.2, 2.0, -1.0))):
        GL.glColor3f(*c)
        GL.glVertex3f(x, -1.0, 0.2)
        GL.glColor3f(0.3, 0.4, 0.9)
        GL.glVertex3f(x + 0.6, -1.0, 0.2)
        GL.glVertex3f(x + 0.3, 0.0, -0.2)
    GL.glEnd()


@pytest.mark.parametrize("flat", [False, True])
@pytest.mark.parametrize("two_side", [False, True])
@pytest.mark.parametrize("separate", [False, True])
def test_winners_path_equals_fragments_path(monkeypatch, flat, two_side, separate):
    out = []
    for winners in (True, False):
        monkeypatch.setattr(_context, "WINNERS", winners)
        ctx = Context(77, 45)
        _scene(flat, two_side, separate, True)
        ctx.flush()
        out.append((ctx.color.tobytes(), ctx.read_depth().tobytes(), ctx.read_rgba()))
    assert out[0][0] == out[1][0]
    assert out[0][1] == out[1][1]
    assert (out[0][2][..., :3] != np.uint8([51, 76, 102])).any(-1).sum() > 300
