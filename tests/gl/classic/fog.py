"""Red Book fog.c: a row of lit spheres receding into grey fog, one band of the
window per fog mode (top GL_LINEAR, middle GL_EXP, bottom GL_EXP2), the fog
distance being the eye-space depth of each fragment. 384x384, single-buffered.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

FOG_COLOR = [0.5, 0.5, 0.5, 1.0]
W = H = 384


def init():
    glEnable(GL_DEPTH_TEST)
    glLightfv(GL_LIGHT0, GL_POSITION, [0.5, 0.5, 3.0, 0.0])
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glMaterialfv(GL_FRONT, GL_AMBIENT, [0.1745, 0.01175, 0.01175, 1.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.61424, 0.04136, 0.04136, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.727811, 0.626959, 0.626959, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 0.6 * 128.0)
    glEnable(GL_FOG)
    glFogfv(GL_FOG_COLOR, FOG_COLOR)
    glFogf(GL_FOG_DENSITY, 0.35)
    glHint(GL_FOG_HINT, GL_DONT_CARE)
    glFogf(GL_FOG_START, 1.0)
    glFogf(GL_FOG_END, 5.0)
    glClearColor(*FOG_COLOR)


def render_sphere(x, y, z):
    glPushMatrix()
    glTranslatef(x, y, z)
    glutSolidSphere(0.4, 24, 16)
    glPopMatrix()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    band = H // 3
    for i, mode in enumerate((GL_EXP2, GL_EXP, GL_LINEAR)):   # bottom to top
        glViewport(0, i * band, W, band)
        glFogi(GL_FOG_MODE, mode)
        for k, (x, z) in enumerate(((-2.0, -2.5), (-1.0, -3.0), (0.0, -3.5), (1.0, -4.0),
                                    (2.0, -4.5))):
            render_sphere(x, -0.1 * k, z)
    glFlush()


def reshape(w, h):
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-2.5, 2.5, -0.8, 0.8, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(W, H)
    glutCreateWindow(b"fog")
    init()
    glutReshapeFunc(reshape)
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
