"""Red Book example 11-1, quadric.c, filled: GLU quadrics lit, smooth and flat normals.

Top left gluSphere (GLU_SMOOTH), top right gluCylinder (a cone: base 0.5, top
0.3, GLU_FLAT), bottom left gluDisk with a hole (GLU_SMOOTH), bottom right
gluPartialDisk (start 10, sweep 270). The book draws the disks as lines and
points; phong rasterizes no lines, so here every quadric is GLU_FILL. Light 0
directional at (1, 1, 1, 0), white specular material, shininess 50;
ambient material 0.5, diffuse (0.6, 0.6, 0.6). 256x256, single-buffered.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

quadric = None


def init():
    global quadric
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glMaterialfv(GL_FRONT, GL_AMBIENT, [0.5, 0.5, 0.5, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialfv(GL_FRONT, GL_SHININESS, [50.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.6, 0.6, 0.6, 1.0])
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 1.0, 0.0])
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.5, 0.5, 0.5, 1.0])
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)

    quadric = gluNewQuadric()  # (PyOpenGL 3.1.10's gluQuadricCallback fails on it)
    gluQuadricDrawStyle(quadric, GLU_FILL)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()

    glEnable(GL_LIGHTING)
    glShadeModel(GL_SMOOTH)
    glPushMatrix()
    glTranslatef(-1.0, 1.0, 0.0)
    gluQuadricNormals(quadric, GLU_SMOOTH)
    gluSphere(quadric, 0.75, 15, 10)
    glPopMatrix()

    glShadeModel(GL_FLAT)
    glPushMatrix()
    glTranslatef(1.0, 0.6, 0.0)
    glRotatef(300.0, 1.0, 0.0, 0.0)
    gluQuadricNormals(quadric, GLU_FLAT)
    gluCylinder(quadric, 0.5, 0.3, 1.0, 15, 5)
    glPopMatrix()

    glShadeModel(GL_SMOOTH)
    glPushMatrix()
    glTranslatef(-1.0, -1.0, 0.0)
    gluQuadricNormals(quadric, GLU_SMOOTH)
    gluDisk(quadric, 0.25, 0.75, 20, 4)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(1.0, -1.0, 0.0)
    gluPartialDisk(quadric, 0.0, 0.75, 20, 4, 10.0, 270.0)
    glPopMatrix()

    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(-2.0, 2.0, -2.0 * h / w, 2.0 * h / w, -10.0, 10.0)
    else:
        glOrtho(-2.0 * w / h, 2.0 * w / h, -2.0, 2.0, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(256, 256)
    glutCreateWindow(b"quadrics")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutMainLoop()


if __name__ == "__main__":
    main()
