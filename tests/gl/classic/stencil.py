"""Red Book stencil.c, lit: a diamond written into the stencil buffer masks the
scene; inside it a sphere, outside it a torus. The window's lower left is first
cleared dark red through a scissor box. 256x256, GLUT_STENCIL.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def init():
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 64.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 1.0, 0.0])
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    glClearStencil(0x0)
    glEnable(GL_STENCIL_TEST)


def display():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glEnable(GL_SCISSOR_TEST)
    glScissor(0, 0, 96, 80)
    glClearColor(0.4, 0.0, 0.0, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glDisable(GL_SCISSOR_TEST)

    # the diamond, into the stencil buffer only
    glStencilFunc(GL_ALWAYS, 0x1, 0x1)
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    glDepthMask(GL_FALSE)
    glDisable(GL_LIGHTING)
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    gluOrtho2D(-3.0, 3.0, -3.0, 3.0)
    glMatrixMode(GL_MODELVIEW)
    glPushMatrix()
    glLoadIdentity()
    glBegin(GL_QUADS)
    glVertex2f(-1.0, 0.0)
    glVertex2f(0.0, 1.0)
    glVertex2f(1.0, 0.0)
    glVertex2f(0.0, -1.0)
    glEnd()
    glPopMatrix()
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glMatrixMode(GL_MODELVIEW)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glDepthMask(GL_TRUE)
    glEnable(GL_LIGHTING)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)

    # inside the diamond: a yellow sphere
    glStencilFunc(GL_EQUAL, 0x1, 0x1)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.7, 0.7, 0.0, 1.0])
    glutSolidSphere(0.5, 24, 16)

    # outside: a blue torus
    glStencilFunc(GL_NOTEQUAL, 0x1, 0x1)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.15, 0.15, 0.7, 1.0])
    glPushMatrix()
    glRotatef(45.0, 0.0, 0.0, 1.0)
    glRotatef(45.0, 0.0, 1.0, 0.0)
    glutSolidTorus(0.275, 0.85, 16, 24)
    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / h, 3.0, 7.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL)
    glutInitWindowSize(256, 256)
    glutCreateWindow(b"stencil")
    init()
    glutReshapeFunc(reshape)
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
