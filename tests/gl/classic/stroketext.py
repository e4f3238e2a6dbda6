"""GLUT stroke text: both stroke fonts, glutStrokeCharacter and glutStrokeString.

A title in GLUT_STROKE_ROMAN drawn character by character (glutStrokeCharacter
advances the modelview by each width), two lines in GLUT_STROKE_MONO_ROMAN through
glutStrokeString (a newline returns to the line start, one glutStrokeHeight down),
centred with glutStrokeLength; and a lit, tilted word in front of a lit solid torus,
the lines lit with the current normal (GL_NORMALIZE: the text is scaled). glOrtho over the 400×200 window for the flat
text (font units scaled by 0.2 and 0.15), gluPerspective for the lit part.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

W, H = 400, 200


def flat_text():
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, W, 0, H, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glColor3f(1.0, 0.85, 0.3)
    glPushMatrix()
    glTranslatef(12.0, 160.0, 0.0)
    glScalef(0.2, 0.2, 1.0)
    for ch in b"Roman 0123 {phong}":
        glutStrokeCharacter(GLUT_STROKE_ROMAN, ch)
    glPopMatrix()
    glColor3f(0.4, 0.9, 1.0)
    text = b"mono roman\nline two: xyz"
    width = glutStrokeLength(GLUT_STROKE_MONO_ROMAN, text)
    glPushMatrix()
    glTranslatef(W / 2 - 0.15 * width / 2, 120.0, 0.0)
    glScalef(0.15, 0.15, 1.0)
    glutStrokeString(GLUT_STROKE_MONO_ROMAN, text)
    glPopMatrix()


def lit_text():
    glEnable(GL_LIGHTING)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_NORMALIZE)  # the text's scale would otherwise lengthen its normal
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, W / H, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, -0.9, -6.0)
    glPushMatrix()
    glRotatef(60.0, 1.0, 0.0, 0.0)
    glutSolidTorus(0.2, 1.0, 12, 24)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(-1.2, 0.3, 0.4)
    glRotatef(-25.0, 0.0, 1.0, 0.0)
    glScalef(0.006, 0.006, 0.006)
    glNormal3f(0.0, 0.0, 1.0)
    glutStrokeString(GLUT_STROKE_ROMAN, b"Lit text")
    glPopMatrix()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    flat_text()
    lit_text()
    glutSwapBuffers()


def init():
    glClearColor(0.1, 0.1, 0.12, 0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 1.0, 2.0, 0.0])
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, [0.9, 0.4, 0.3, 1.0])
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, [0.8, 0.8, 0.8, 1.0])
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0)
    glEnable(GL_LIGHT0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(W, H)
    glutCreateWindow(b"stroketext")
    init()
    glutDisplayFunc(display)
    glutMainLoop()


if __name__ == "__main__":
    main()
