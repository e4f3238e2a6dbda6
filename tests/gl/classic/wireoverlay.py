"""A filled lit model with a polygon-offset wireframe overlay (the hidden-line idiom).

A lit torus (glutSolidTorus) drawn filled with glPolygonOffset(1, 1) under
GL_POLYGON_OFFSET_FILL, then drawn again with glPolygonMode(GL_FRONT_AND_BACK,
GL_LINE), lighting off, in black: the wire shows on the visible faces only. A
second torus in GL_POINT mode beside it. 320x240.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def init():
    glClearColor(0.9, 0.9, 0.9, 0.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 2.0, 0.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.3, 0.6, 0.9, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.5, 0.5, 0.5, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glTranslatef(-0.9, 0.0, 0.0)
    glRotatef(60.0, 1.0, 0.0, 0.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_POLYGON_OFFSET_FILL)
    glPolygonOffset(1.0, 1.0)
    glutSolidTorus(0.25, 0.6, 12, 20)
    glDisable(GL_POLYGON_OFFSET_FILL)
    glDisable(GL_LIGHTING)
    glColor3f(0.0, 0.0, 0.0)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glutSolidTorus(0.25, 0.6, 12, 20)
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(1.0, 0.0, 0.0)
    glRotatef(-50.0, 1.0, 0.3, 0.0)
    glEnable(GL_LIGHTING)
    glPointSize(2.0)
    glPolygonMode(GL_FRONT, GL_POINT)
    glutSolidTorus(0.25, 0.6, 12, 20)
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(35.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(320, 240)
    glutCreateWindow(b"wireoverlay")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutMainLoop()


if __name__ == "__main__":
    main()
