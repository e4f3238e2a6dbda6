"""Red Book example 5-8, material.c: twelve spheres, a grid of material variations.

Rows (top to bottom): no ambient; grey ambient; yellowish ambient.
Columns (left to right): diffuse only; + specular, low shininess (5);
+ specular, high shininess (100); + emission (0.3, 0.2, 0.2).
Light 0 directional at (0, 3, 2, 0); light-model ambient 0.4. 512x384
(the Red Book's 600x450 aspect), double-buffered.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def init():
    ambient = [0.0, 0.0, 0.0, 1.0]
    diffuse = [1.0, 1.0, 1.0, 1.0]
    position = [0.0, 3.0, 2.0, 0.0]
    lmodel_ambient = [0.4, 0.4, 0.4, 1.0]
    local_view = [0.0]

    glClearColor(0.0, 0.1, 0.1, 0.0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)

    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse)
    glLightfv(GL_LIGHT0, GL_POSITION, position)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lmodel_ambient)
    glLightModelfv(GL_LIGHT_MODEL_LOCAL_VIEWER, local_view)

    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)


NO_MAT = [0.0, 0.0, 0.0, 1.0]
MAT_AMBIENT = [0.7, 0.7, 0.7, 1.0]
MAT_AMBIENT_COLOR = [0.8, 0.8, 0.2, 1.0]
MAT_DIFFUSE = [0.1, 0.5, 0.8, 1.0]
MAT_SPECULAR = [1.0, 1.0, 1.0, 1.0]
NO_SHININESS = [0.0]
LOW_SHININESS = [5.0]
HIGH_SHININESS = [100.0]
MAT_EMISSION = [0.3, 0.2, 0.2, 0.0]


def sphere(x, y, ambient, specular, shininess, emission):
    glPushMatrix()
    glTranslatef(x, y, 0.0)
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, MAT_DIFFUSE)
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular)
    glMaterialfv(GL_FRONT, GL_SHININESS, shininess)
    glMaterialfv(GL_FRONT, GL_EMISSION, emission)
    glutSolidSphere(1.0, 16, 16)
    glPopMatrix()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    for y, ambient in ((3.0, NO_MAT), (0.0, MAT_AMBIENT), (-3.0, MAT_AMBIENT_COLOR)):
        sphere(-3.75, y, ambient, NO_MAT, NO_SHININESS, NO_MAT)
        sphere(-1.25, y, ambient, MAT_SPECULAR, LOW_SHININESS, NO_MAT)
        sphere(1.25, y, ambient, MAT_SPECULAR, HIGH_SHININESS, NO_MAT)
        sphere(3.75, y, ambient, NO_MAT, NO_SHININESS, MAT_EMISSION)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h * 2:
        glOrtho(-6.0, 6.0, -3.0 * (h * 2) / w, 3.0 * (h * 2) / w, -10.0, 10.0)
    else:
        glOrtho(-6.0 * w / (h * 2), 6.0 * w / (h * 2), -3.0, 3.0, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(512, 384)
    glutCreateWindow(b"material")
    init()
    glutReshapeFunc(reshape)
    glutDisplayFunc(display)
    glutMainLoop()


if __name__ == "__main__":
    main()
