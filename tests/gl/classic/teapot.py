"""Red Book teapots.c style: a gold teapot, culled with glFrontFace(GL_CW).

freeglut's teapot winds clockwise seen from outside and glutSolidTeapot does
not call glFrontFace, so a program that culls back faces sets GL_CW around it.
Run with the argument ``nocull`` to draw it without culling (the image must not
change: a closed surface with the depth test on). Gold material (Red Book
teapots.c), light 0 at (0, 3, 3, 0), light-model ambient 0.2, ambient light
0. gluPerspective(30) from (0, 2, 8). 256x256, double-buffered.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

CULL = "nocull" not in sys.argv[1:]


def init():
    glClearColor(0.2, 0.2, 0.25, 0.0)
    glLightfv(GL_LIGHT0, GL_AMBIENT, [0.0, 0.0, 0.0, 1.0])
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 3.0, 3.0, 0.0])
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.2, 0.2, 0.2, 1.0])
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_NORMALIZE)
    glMaterialfv(GL_FRONT, GL_AMBIENT, [0.24725, 0.1995, 0.0745, 1.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.75164, 0.60648, 0.22648, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.628281, 0.555802, 0.366065, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 0.4 * 128.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    gluLookAt(0.0, 2.0, 8.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    if CULL:
        glEnable(GL_CULL_FACE)
        glFrontFace(GL_CW)
    glutSolidTeapot(1.0)
    if CULL:
        glFrontFace(GL_CCW)
        glDisable(GL_CULL_FACE)
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(30.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(256, 256)
    glutCreateWindow(b"teapot")
    init()
    glutReshapeFunc(reshape)
    glutDisplayFunc(display)
    glutMainLoop()


if __name__ == "__main__":
    main()
