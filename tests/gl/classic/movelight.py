"""Red Book example 5-6, movelight.c: a light moved by the modelview matrix.

The light's position (0, 0, 1.5, 1) is given under glRotated(spin, 1, 0, 0), so
it is carried around the x axis; the torus stays put. In the book a mouse click
adds 30 degrees; here a timer does it every 250 ms as well (``phong run
--frames N`` shows frame k with spin = 30k). The book marks the light with a wire
cube; this version draws a small solid one (unlit, cyan). Single-buffered, 256x256.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

spin = 0


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_SMOOTH)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)


def display():
    position = [0.0, 0.0, 1.5, 1.0]

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)

    glPushMatrix()
    glRotated(spin, 1.0, 0.0, 0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, position)

    glTranslated(0.0, 0.0, 1.5)
    glDisable(GL_LIGHTING)
    glColor3f(0.0, 1.0, 1.0)
    glutSolidCube(0.1)
    glEnable(GL_LIGHTING)
    glPopMatrix()

    glutSolidTorus(0.275, 0.85, 8, 15)
    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def step():
    global spin
    spin = (spin + 30) % 360
    glutPostRedisplay()


def mouse(button, state, x, y):
    if button == GLUT_LEFT_BUTTON and state == GLUT_DOWN:
        step()


def timer(value):
    step()
    glutTimerFunc(250, timer, 0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(256, 256)
    glutInitWindowPosition(100, 100)
    glutCreateWindow(b"movelight")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutMouseFunc(mouse)
    glutTimerFunc(250, timer, 0)
    glutMainLoop()


if __name__ == "__main__":
    main()
