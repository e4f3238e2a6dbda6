"""Lit axes with point markers: GL_LINES, wide lines, glPointSize, lighting on lines.

A lit sphere at the origin; three axes as wide GL_LINES lit with their own normals
(red, green, blue through glColorMaterial), a GL_LINE_STRIP helix around them in
GL_FLAT, and GL_POINTS markers (size 5) every half unit along each axis. Perspective
view, depth test: the sphere hides the axes' far halves. 256x256.
"""

import math
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def init():
    glClearColor(0.1, 0.1, 0.15, 0.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, [2.0, 3.0, 4.0, 0.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.6, 0.6, 0.6, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0)
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE)


def axes():
    glEnable(GL_COLOR_MATERIAL)
    glLineWidth(3.0)
    glBegin(GL_LINES)
    for axis, color in ((0, (1.0, 0.2, 0.2)), (1, (0.2, 1.0, 0.2)), (2, (0.3, 0.4, 1.0))):
        glColor3f(*color)
        a = [0.0, 0.0, 0.0]
        a[axis] = -1.8
        b = [0.0, 0.0, 0.0]
        b[axis] = 1.8
        n = [0.3, 0.5, 0.8]
        glNormal3f(*n)
        glVertex3f(*a)
        glVertex3f(*b)
    glEnd()
    glPointSize(5.0)
    glBegin(GL_POINTS)
    glColor3f(1.0, 1.0, 0.3)
    for axis in range(3):
        for k in range(-3, 4):
            p = [0.0, 0.0, 0.0]
            p[axis] = 0.5 * k
            glNormal3f(0.0, 0.0, 1.0)
            glVertex3f(*p)
    glEnd()
    glLineWidth(1.0)
    glShadeModel(GL_FLAT)
    glBegin(GL_LINE_STRIP)
    for i in range(60):
        t = i / 59.0 * 4.0 * math.pi
        glColor3f(0.5 + 0.5 * math.cos(t), 0.6, 0.5 + 0.5 * math.sin(t))
        glNormal3f(math.cos(t), math.sin(t), 0.3)
        glVertex3f(1.3 * math.cos(t), 1.3 * math.sin(t), -1.2 + 2.4 * i / 59.0)
    glEnd()
    glShadeModel(GL_SMOOTH)
    glDisable(GL_COLOR_MATERIAL)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glRotatef(25.0, 1.0, 0.0, 0.0)
    glRotatef(-35.0, 0.0, 1.0, 0.0)
    glutSolidSphere(0.6, 24, 16)
    axes()
    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(256, 256)
    glutCreateWindow(b"axes")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutMainLoop()


if __name__ == "__main__":
    main()
