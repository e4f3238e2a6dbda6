"""Two-sided lighting: front faces blue, back faces gold.

GL_LIGHT_MODEL_TWO_SIDE on. Top: two quads, the left facing the viewer
(counter-clockwise), the right turned away (clockwise on screen) with normal
(0, 0, -1) -- it is lit with the back material and the reversed normal. Bottom:
an open tube (gluCylinder) tipped toward the viewer so its inside (back faces)
shows. Light 0 directional along +z (0, 0, 1, 0), default colours. 256x256.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

quadric = None


def init():
    global quadric
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 1.0, 0.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.2, 0.4, 1.0, 1.0])
    glMaterialfv(GL_BACK, GL_DIFFUSE, [1.0, 0.8, 0.2, 1.0])
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    quadric = gluNewQuadric()
    gluQuadricNormals(quadric, GLU_SMOOTH)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    # front-facing quad (counter-clockwise as seen)
    glBegin(GL_QUADS)
    glNormal3f(0.0, 0.0, 1.0)
    glVertex3f(-1.8, 0.2, 0.0)
    glVertex3f(-0.2, 0.2, 0.0)
    glVertex3f(-0.2, 1.8, 0.0)
    glVertex3f(-1.8, 1.8, 0.0)
    glEnd()
    # back-facing quad (clockwise as seen), its normal pointing away
    glBegin(GL_QUADS)
    glNormal3f(0.0, 0.0, -1.0)
    glVertex3f(0.2, 0.2, 0.0)
    glVertex3f(0.2, 1.8, 0.0)
    glVertex3f(1.8, 1.8, 0.0)
    glVertex3f(1.8, 0.2, 0.0)
    glEnd()
    # an open tube, tipped so the inside is visible
    glPushMatrix()
    glTranslatef(0.0, -1.1, 0.0)
    glRotatef(-60.0, 1.0, 0.0, 0.0)
    glTranslatef(0.0, 0.0, -0.6)
    gluCylinder(quadric, 0.6, 0.6, 1.2, 24, 4)
    glPopMatrix()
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
    glutCreateWindow(b"twoside")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutMainLoop()


if __name__ == "__main__":
    main()
