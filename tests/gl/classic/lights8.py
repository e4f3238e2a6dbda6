"""Eight coloured point lights over a tessellated plane.

GL_LIGHT0 .. GL_LIGHT7 (GL_MAX_LIGHTS = 8) sit on a circle of radius 1.5 at
height 0.5 above a 40x40 grid in z = 0, one every 45 degrees starting on +x,
each with its own diffuse colour at a quarter intensity; no specular, constant
attenuation. Material diffuse 0.8, ambient 0.2 (global ambient 0.2). Seen from
above, glOrtho(-2, 2, -2, 2). 256x256, double-buffered.
"""

import math
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

COLOURS = [
    (1.0, 0.0, 0.0), (1.0, 1.0, 0.0), (0.0, 1.0, 0.0), (0.0, 1.0, 1.0),
    (0.0, 0.0, 1.0), (1.0, 0.0, 1.0), (1.0, 1.0, 1.0), (1.0, 0.5, 0.0),
]
N = 40


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_SMOOTH)
    assert glGetIntegerv(GL_MAX_LIGHTS) >= 8
    for i, (r, g, b) in enumerate(COLOURS):
        light = GL_LIGHT0 + i
        a = math.radians(45.0 * i)
        glLightfv(light, GL_POSITION, [1.5 * math.cos(a), 1.5 * math.sin(a), 0.5, 1.0])
        glLightfv(light, GL_DIFFUSE, [0.25 * r, 0.25 * g, 0.25 * b, 1.0])
        glLightfv(light, GL_SPECULAR, [0.0, 0.0, 0.0, 1.0])
        glEnable(light)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.8, 0.8, 0.8, 1.0])
    glEnable(GL_LIGHTING)
    glEnable(GL_DEPTH_TEST)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    step = 4.0 / N
    glNormal3f(0.0, 0.0, 1.0)
    for j in range(N):
        glBegin(GL_TRIANGLE_STRIP)
        for i in range(N + 1):
            x = -2.0 + i * step
            glVertex3f(x, -2.0 + (j + 1) * step, 0.0)
            glVertex3f(x, -2.0 + j * step, 0.0)
        glEnd()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-2.0, 2.0, -2.0, 2.0, -5.0, 5.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(256, 256)
    glutCreateWindow(b"eight lights")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutMainLoop()


if __name__ == "__main__":
    main()
