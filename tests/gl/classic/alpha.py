"""Transparent lit spheres (Red Book chapter 6 style, alpha3D.c): an opaque sphere,
then two transparent ones in front of it, drawn back to front with
glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) and the depth buffer read-only.
256x256, single-buffered, separate specular so that the highlights stay white.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def init():
    glClearColor(0.15, 0.15, 0.2, 1.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [1.5, 2.0, 3.0, 1.0])
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    # the opaque sphere, behind
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.8, 0.6, 0.1, 1.0])
    glPushMatrix()
    glTranslatef(0.0, 0.3, -1.0)
    glutSolidSphere(0.9, 32, 24)
    glPopMatrix()
    # the transparent ones, back to front, depth tested but not written
    glEnable(GL_BLEND)
    glDepthMask(GL_FALSE)
    for x, z, diffuse in ((0.6, -0.2, [0.1, 0.4, 0.9, 0.4]), (-0.5, 0.4, [0.9, 0.1, 0.3, 0.6])):
        glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse)
        glPushMatrix()
        glTranslatef(x, -0.3, z)
        glutSolidSphere(0.6, 32, 24)
        glPopMatrix()
    glDepthMask(GL_TRUE)
    glDisable(GL_BLEND)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(256, 256)
    glutCreateWindow(b"alpha")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
