"""A HUD with GLUT bitmap text over a lit scene.

A lit sphere and torus (depth-tested), a label placed at the sphere in 3D with
glRasterPos3f (a lit raster position: the label takes the sphere's lit colour at that
point, and the raster position's depth: it hides behind the torus), then an
orthographic overlay without depth test or lighting: a title in GLUT_BITMAP_TIMES_ROMAN_24,
two lines in GLUT_BITMAP_9_BY_15 through glutBitmapString (a newline goes back to the
line's start), a status line right-aligned with glutBitmapLength, every font once, and
a glWindowPos2i corner mark (glBitmap under GL_UNPACK_ALIGNMENT 1). Depth test and lighting come back on after the text, as a
program drawing its next frame would.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

W, H = 400, 300
FONTS = [GLUT_BITMAP_8_BY_13, GLUT_BITMAP_9_BY_15, GLUT_BITMAP_TIMES_ROMAN_10,
         GLUT_BITMAP_TIMES_ROMAN_24, GLUT_BITMAP_HELVETICA_10, GLUT_BITMAP_HELVETICA_12,
         GLUT_BITMAP_HELVETICA_18]


def scene():
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, W / H, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -6.0)
    glPushMatrix()
    glTranslatef(-0.8, 0.1, 0.0)
    glutSolidSphere(0.9, 32, 16)
    # a label at the sphere's front, lit like a vertex there (the current normal)
    glNormal3f(0.3, 0.4, 0.866)
    glRasterPos3f(0.0, 0.0, 0.95)
    glutBitmapString(GLUT_BITMAP_HELVETICA_18, b"sphere")
    glPopMatrix()
    glPushMatrix()
    glTranslatef(1.0, -0.2, 0.8)
    glRotatef(70.0, 1.0, 0.0, 0.0)
    glutSolidTorus(0.25, 0.8, 16, 32)
    glPopMatrix()
    glNormal3f(0.0, 0.0, 1.0)
    glRasterPos3f(1.0, 1.2, 0.0)          # behind the torus: depth-tested per pixel
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, b"torus (hidden in part)")


def hud():
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, W, 0, H)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glColor3f(1.0, 0.9, 0.3)
    glRasterPos2i(10, H - 30)
    for ch in b"phong HUD":
        glutBitmapCharacter(GLUT_BITMAP_TIMES_ROMAN_24, ch)
    glColor3f(0.6, 1.0, 0.7)
    glRasterPos2f(10.5, H - 50.25)
    glutBitmapString(GLUT_BITMAP_9_BY_15, b"fps: 60.0\nframe: 1")
    status = b"status: ok"
    glColor3f(0.9, 0.9, 0.9)
    glRasterPos2i(W - 10 - glutBitmapLength(GLUT_BITMAP_8_BY_13, status), 10)
    glutBitmapString(GLUT_BITMAP_8_BY_13, status)
    y = 120
    for font in FONTS:
        glColor3f(0.5 + 0.07 * (y % 7), 0.7, 1.0)
        glRasterPos2i(10, y)
        glutBitmapString(font, b"Quick fox 0123")
        y -= glutBitmapHeight(font)
    glColor3f(1.0, 0.3, 0.3)
    glWindowPos2i(W - 20, H - 20)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)   # one byte a row, as the Red Book's bitmaps
    glBitmap(8, 8, 0.0, 0.0, 0.0, 0.0, bytes([0xFF, 0x81, 0x81, 0x81, 0x81, 0x81, 0x81, 0xFF]))
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    scene()
    hud()
    glutSwapBuffers()


def init():
    glClearColor(0.05, 0.07, 0.12, 0.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 2.0, 0.0])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.3, 0.5, 0.9, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.7, 0.7, 0.7, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(W, H)
    glutCreateWindow(b"hud")
    init()
    glutDisplayFunc(display)
    glutMainLoop()


if __name__ == "__main__":
    main()
