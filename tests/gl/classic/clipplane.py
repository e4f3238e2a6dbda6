"""Red Book clip.c, lit and solid: a sphere cut by two user clip planes.

glClipPlane(GL_CLIP_PLANE0, y > 0 removed: the near half) and glClipPlane(GL_CLIP_PLANE1, x < 0
removed), both set under the modelview of the sphere (eye space at the call), so a
quarter of the sphere remains; two-sided lighting shows its inside in red. 256x256.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_SMOOTH)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 1.0, 0.0])
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.8, 0.8, 0.6, 1.0])
    glMaterialfv(GL_BACK, GL_DIFFUSE, [0.8, 0.1, 0.1, 1.0])


def display():
    eqn = [0.0, -1.0, 0.0, 0.0]
    eqn2 = [1.0, 0.0, 0.0, 0.0]
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glTranslatef(0.0, 0.0, -5.0)
    glRotatef(90.0, 1.0, 0.0, 0.0)
    glRotatef(30.0, 0.0, 0.0, 1.0)
    glClipPlane(GL_CLIP_PLANE0, eqn)
    glEnable(GL_CLIP_PLANE0)
    glClipPlane(GL_CLIP_PLANE1, eqn2)
    glEnable(GL_CLIP_PLANE1)
    glRotatef(90.0, 1.0, 0.0, 0.0)
    glutSolidSphere(1.0, 20, 16)
    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(256, 256)
    glutCreateWindow(b"clipplane")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutMainLoop()


if __name__ == "__main__":
    main()
