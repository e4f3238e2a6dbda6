"""Red Book quadric.c in its other draw styles: GLU_LINE, GLU_SILHOUETTE, GLU_POINT, lit.

Four quadrics in a 2×2 grid, lit by one white directional light: gluSphere (GLU_LINE,
GLU_FLAT normals), gluCylinder (GLU_SILHOUETTE, GLU_SMOOTH), gluDisk (GLU_LINE, no
normals: the current normal), gluPartialDisk (GLU_POINT, points of size 2). The lines
and points are lit with libGLU's normals, so their colours show the normals GLU sends.
(Not GLU_FLAT with GLU_SILHOUETTE or GLU_POINT on a sphere or cylinder: libGLU's normals
are uninitialised memory there, docs/GL-SEMANTICS.md §7.)
glOrtho(-2.5, 2.5) with aspect, 320×320, double-buffered.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

quads = {}


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 1.0, 0.0])
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.5, 0.5, 0.5, 1.0])
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, [0.5, 0.5, 0.5, 1.0])
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 50.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    for name, style, normals in (("sphere", GLU_LINE, GLU_FLAT),
                                 ("cylinder", GLU_SILHOUETTE, GLU_SMOOTH),
                                 ("disk", GLU_LINE, GLU_NONE),
                                 ("partial", GLU_POINT, GLU_SMOOTH)):
        q = gluNewQuadric()
        gluQuadricDrawStyle(q, style)
        gluQuadricNormals(q, normals)
        quads[name] = q


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glRotatef(20.0, 1.0, 0.0, 0.0)

    glPushMatrix()
    glTranslatef(-1.2, 1.2, 0.0)
    gluSphere(quads["sphere"], 0.9, 15, 10)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(1.2, 0.6, 0.0)
    glRotatef(300.0, 1.0, 0.0, 0.0)
    gluCylinder(quads["cylinder"], 0.5, 0.3, 1.2, 15, 5)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(-1.2, -1.2, 0.0)
    glNormal3f(0.0, 0.6, 0.8)
    gluDisk(quads["disk"], 0.3, 0.9, 20, 4)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(1.2, -1.2, 0.0)
    glPointSize(2.0)
    gluPartialDisk(quads["partial"], 0.0, 0.9, 20, 4, 10.0, 225.0)
    glPointSize(1.0)
    glPopMatrix()

    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    a = w / h
    glOrtho(-2.5 * a, 2.5 * a, -2.5, 2.5, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(320, 320)
    glutCreateWindow(b"quadlines")
    init()
    glutReshapeFunc(reshape)
    glutDisplayFunc(display)
    glutMainLoop()


if __name__ == "__main__":
    main()
