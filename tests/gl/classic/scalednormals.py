"""Scaled normals: GL_NORMALIZE and GL_RESCALE_NORMAL against a plain glScalef.

Three columns, each a square drawn under glScalef(0.5, 0.5, 0.5) with normal
(0, 0, 1) (top row) and a sphere under the same scale (bottom row):
left -- neither enabled: the eye-space normal is 2x too long, diffuse doubles;
middle -- GL_NORMALIZE; right -- GL_RESCALE_NORMAL (exact for a uniform scale).
Light 0 directional (0, 0, 1, 0); material diffuse 0.4, ambient black, global
ambient 0.2. 384x256 (three 128-pixel columns), single-buffered.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def init():
    glClearColor(0.1, 0.1, 0.1, 0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 1.0, 0.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.4, 0.4, 0.4, 1.0])
    glMaterialfv(GL_FRONT, GL_AMBIENT, [0.0, 0.0, 0.0, 1.0])
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)


def column(x, cap):
    if cap is not None:
        glEnable(cap)
    glPushMatrix()
    glTranslatef(x, 0.0, 0.0)
    glScalef(0.5, 0.5, 0.5)
    glBegin(GL_QUADS)
    glNormal3f(0.0, 0.0, 1.0)
    glVertex3f(-1.5, 0.5, 0.0)
    glVertex3f(1.5, 0.5, 0.0)
    glVertex3f(1.5, 3.5, 0.0)
    glVertex3f(-1.5, 3.5, 0.0)
    glEnd()
    glTranslatef(0.0, -2.0, 0.0)
    glutSolidSphere(1.5, 24, 16)
    glPopMatrix()
    if cap is not None:
        glDisable(cap)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    column(-2.0, None)
    column(0.0, GL_NORMALIZE)
    column(2.0, GL_RESCALE_NORMAL)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-3.0, 3.0, -2.0, 2.0, -5.0, 5.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(384, 256)
    glutCreateWindow(b"scaled normals")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutMainLoop()


if __name__ == "__main__":
    main()
