"""A spotlight over a tessellated plane (Red Book chapter 5 style).

A 32x32 grid of quads in z = 0 (normal +z, GL_QUAD_STRIP rows), seen from
above with glOrtho(-2, 2, -2, 2). Light 0 is a positional spotlight at
(0, 0, 2, 1) pointing down (0, 0, -1), cutoff 30 degrees, exponent 2, white
diffuse; material diffuse 0.8, ambient 0.2, light-model ambient 0.2. The lit disc
has radius 2 tan 30 = 1.155; outside it only the global ambient (0.04) remains.
256x256, single-buffered.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

N = 32  # quads per side


def init():
    glClearColor(0.0, 0.0, 0.3, 0.0)
    glShadeModel(GL_SMOOTH)
    glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 2.0, 1.0])
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, [0.0, 0.0, -1.0])
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0)
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [0.0, 0.0, 0.0, 1.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.8, 0.8, 0.8, 1.0])
    glMaterialfv(GL_FRONT, GL_AMBIENT, [0.2, 0.2, 0.2, 1.0])
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)


def plane():
    step = 4.0 / N
    glNormal3f(0.0, 0.0, 1.0)
    for j in range(N):
        y0, y1 = -2.0 + j * step, -2.0 + (j + 1) * step
        glBegin(GL_QUAD_STRIP)
        for i in range(N + 1):
            x = -2.0 + i * step
            glVertex3f(x, y0, 0.0)
            glVertex3f(x, y1, 0.0)
        glEnd()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    plane()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-2.0, 2.0, -2.0, 2.0, -5.0, 5.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(256, 256)
    glutCreateWindow(b"spotlight")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutMainLoop()


if __name__ == "__main__":
    main()
