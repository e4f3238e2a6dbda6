"""Light mapping with two texture units, lit: a brick-like base texture on unit 0
(GL_MODULATE over the lit colour, GL_LINEAR, GL_REPEAT) times a 32x32 luminance light
map on unit 1 (GL_MODULATE, GL_LINEAR, GL_CLAMP_TO_EDGE), a floor in perspective given
its coordinates with glMultiTexCoord2f, and a back wall drawn from vertex arrays with one
texture-coordinate array per unit (glClientActiveTexture). A third unit's GL_COMBINE
(GL_INTERPOLATE of a constant warm tint and GL_PREVIOUS by the light map's alpha, read
from unit 1 as GL_TEXTURE1) tints the lit spots. GL_SEPARATE_SPECULAR_COLOR adds the
highlight after the three units (the light map does not darken it). 320x240,
single-buffered.
"""

import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

BASE = 64
LIGHT = 32


def make_base_image():
    """Bricks: 16x8 texel bricks with a 2-texel mortar, offset every other row."""
    y, x = np.mgrid[0:BASE, 0:BASE]
    row = y // 8
    x = (x + 8 * (row % 2)) % 16
    mortar = (y % 8 < 2) | (x < 2)
    img = np.empty((BASE, BASE, 4), np.uint8)
    img[...] = (176, 74, 52, 255)
    img[(row + x) % 3 == 0] = (150, 62, 44, 255)
    img[mortar] = (200, 196, 180, 255)
    return np.ascontiguousarray(img)


def make_light_map():
    """Two soft spots: luminance (and alpha) falling off with the distance."""
    y, x = np.mgrid[0:LIGHT, 0:LIGHT] + 0.5
    lum = np.full((LIGHT, LIGHT), 0.25)
    for cx, cy, r in ((9.0, 11.0, 9.0), (23.0, 21.0, 7.0)):
        d = np.hypot(x - cx, y - cy) / r
        lum += 0.85 * np.clip(1.0 - d * d, 0.0, 1.0)
    lum = np.clip(lum, 0.0, 1.0)
    out = np.empty((LIGHT, LIGHT, 2), np.uint8)
    out[..., 0] = np.rint(lum * 255)
    out[..., 1] = np.rint(np.clip(lum - 0.25, 0, 1) * 255)
    return np.ascontiguousarray(out)


def init():
    glClearColor(0.05, 0.05, 0.08, 1.0)
    glEnable(GL_DEPTH_TEST)
    glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 2.0, 1.0, 1.0])
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
    glMaterialfv(GL_FRONT, GL_AMBIENT, [0.4, 0.4, 0.4, 1.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.9, 0.9, 0.85, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.8, 0.8, 0.8, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)

    global tex_names
    tex_names = glGenTextures(2)
    glActiveTexture(GL_TEXTURE0)
    glBindTexture(GL_TEXTURE_2D, tex_names[0])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, BASE, BASE, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 make_base_image())
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glEnable(GL_TEXTURE_2D)

    glActiveTexture(GL_TEXTURE1)
    glBindTexture(GL_TEXTURE_2D, tex_names[1])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, LIGHT, LIGHT, 0, GL_LUMINANCE_ALPHA,
                 GL_UNSIGNED_BYTE, make_light_map())
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glEnable(GL_TEXTURE_2D)

    # unit 2: no texture of its own use, a combiner: mix(previous, tint, light alpha)
    glActiveTexture(GL_TEXTURE2)
    glBindTexture(GL_TEXTURE_2D, tex_names[1])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE)
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE)
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_CONSTANT)
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PREVIOUS)
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_TEXTURE1)
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA)
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE)
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PREVIOUS)
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, [1.0, 0.85, 0.5, 1.0])
    glEnable(GL_TEXTURE_2D)
    glActiveTexture(GL_TEXTURE0)

    global wall_vertices, wall_base, wall_light
    wall_vertices = np.array([[-2.0, -1.0, -3.0], [2.0, -1.0, -3.0], [2.0, 1.4, -3.0],
                              [-2.0, 1.4, -3.0]], np.float32)
    wall_base = np.array([[0, 0], [4, 0], [4, 2.4], [0, 2.4]], np.float32)
    wall_light = np.array([[0.1, 0.0], [0.9, 0.0], [0.9, 1.0], [0.1, 1.0]], np.float32)


def floor():
    glBegin(GL_QUADS)
    glNormal3f(0.0, 1.0, 0.0)
    for x, z in ((-2.0, 1.0), (2.0, 1.0), (2.0, -3.0), (-2.0, -3.0)):
        glMultiTexCoord2f(GL_TEXTURE0, (x + 2.0) * 1.5, (1.0 - z) * 1.5)
        glMultiTexCoord2f(GL_TEXTURE1, (x + 2.0) / 4.0, (1.0 - z) / 4.0)
        glMultiTexCoord2f(GL_TEXTURE2, 0.5, 0.5)
        glVertex3f(x, -1.0, z)
    glEnd()


def wall():
    glNormal3f(0.0, 0.0, 1.0)
    glEnableClientState(GL_VERTEX_ARRAY)
    glVertexPointer(3, GL_FLOAT, 0, wall_vertices)
    for unit, coords in ((GL_TEXTURE0, wall_base), (GL_TEXTURE1, wall_light)):
        glClientActiveTexture(unit)
        glEnableClientState(GL_TEXTURE_COORD_ARRAY)
        glTexCoordPointer(2, GL_FLOAT, 0, coords)
    glDrawArrays(GL_QUADS, 0, 4)
    for unit in (GL_TEXTURE1, GL_TEXTURE0):
        glClientActiveTexture(unit)
        glDisableClientState(GL_TEXTURE_COORD_ARRAY)
    glDisableClientState(GL_VERTEX_ARRAY)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    floor()
    wall()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(55.0, w / h, 0.5, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 0.8, 2.4, 0.0, -0.2, -1.0, 0.0, 1.0, 0.0)


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(320, 240)
    glutCreateWindow(b"lightmap")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
