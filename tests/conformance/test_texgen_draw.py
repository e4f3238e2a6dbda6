"""glTexGen against Mesa (GL 2.1 §2.11.4, docs/GL-SEMANTICS.md §14): a lit textured sphere
and quad under each generation mode, with the texture matrix mixing r into s and t; the
state and errors call by call."""

import numpy as np
import pytest

from phong.conformance.metrics import TARGETS, compare, unstable_mask
from phong.conformance.runner import JITTERS, phong_render
from phong.reference import mesa

W = H = 96
_RNG = np.random.default_rng(5)
TEX = _RNG.integers(0, 256, (16, 16, 4), dtype=np.uint8)


def _match(draw):
    clear = np.array([26, 26, 38, 255], np.uint8)
    ref, ref_d = mesa.MesaReference(W, H).render(draw)
    shifted = [mesa.MesaReference(W, H).render(draw, jitter=j) for j in JITTERS]
    unstable = unstable_mask((ref, ref_d), shifted, clear_rgba=clear)
    got, got_d = phong_render(draw, W, H)
    c = compare(ref, ref_d, got, got_d, clear_rgba=clear, ignore=unstable)
    print(f"max |Δ| {c.max_abs}, |Δ|>1 {c.count_gt1} px, coverage {c.coverage_mismatch} px; "
          f"ignored {c.ignored} unstable px (raw max |Δ| {c.raw_max_abs}, raw |Δ|>1 "
          f"{c.raw_count_gt1} px)")
    assert c.failures(TARGETS) == [], c
    assert c.both > 1500
    return c


def _scene(GL, GLU, GLUT, mode, coords="ST", matrix=False, normalize=True):
    GL.glClearColor(0.1, 0.1, 0.15, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(45, 1, 0.5, 20)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(0.3, 0.8, 3.2, 0, 0, 0, 0, 1, 0)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.5, 2, 1.5, 1))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (1, 1, 1, 1))
    GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 20)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
    if normalize:
        GL.glEnable(GL.GL_NORMALIZE)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 16, 16, 0, GL.GL_RGBA,
                    GL.GL_UNSIGNED_BYTE, TEX)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR)
    planes = {"S": (0.8, 0.1, 0.3, 0.2), "T": (-0.2, 0.7, 0.4, 0.1), "R": (0.3, 0.3, 0.9, 0),
              "Q": (0.05, 0.02, 0.1, 1.0)}
    for c in coords:
        coord = getattr(GL, f"GL_{c}")
        GL.glTexGeni(coord, GL.GL_TEXTURE_GEN_MODE, getattr(GL, mode))
        GL.glTexGenfv(coord, GL.GL_OBJECT_PLANE, planes[c])
        GL.glTexGenfv(coord, GL.GL_EYE_PLANE, planes[c])
        GL.glEnable(getattr(GL, f"GL_TEXTURE_GEN_{c}"))
    if matrix:
        GL.glMatrixMode(GL.GL_TEXTURE)
        GL.glLoadMatrixf([0.7, 0.3, 0, 0, -0.2, 0.8, 0, 0, 0.5, 0.4, 1, 0, 0.5, 0.5, 0, 1])
        GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glPushMatrix()
    GL.glRotatef(25, 0.3, 1, 0)
    GL.glScalef(1.2, 1.2, 1.2)   # the eye normals are rescaled (GL_NORMALIZE) or not
    GLUT.glutSolidSphere(0.8, 24, 16)
    GL.glPopMatrix()
    GL.glBegin(GL.GL_QUADS)
    for x, z in ((-1.5, 1), (1.5, 1), (1.5, -1.5), (-1.5, -1.5)):
        GL.glNormal3f(0.1, 1, 0.2)
        GL.glVertex3f(x, -0.9, z)
    GL.glEnd()


@pytest.mark.parametrize("mode", ["GL_OBJECT_LINEAR", "GL_EYE_LINEAR"])
def test_linear_modes(mesa_ok, mode):
    _match(lambda GL, GLU, GLUT: _scene(GL, GLU, GLUT, mode, coords="STQ"))


@pytest.mark.parametrize("normalize", [True, False])
def test_sphere_map(mesa_ok, normalize):
    _match(lambda GL, GLU, GLUT: _scene(GL, GLU, GLUT, "GL_SPHERE_MAP", normalize=normalize))


@pytest.mark.parametrize("mode", ["GL_NORMAL_MAP", "GL_REFLECTION_MAP"])
def test_cube_map_modes_through_the_texture_matrix(mesa_ok, mode):
    _match(lambda GL, GLU, GLUT: _scene(GL, GLU, GLUT, mode, coords="STR", matrix=True))
