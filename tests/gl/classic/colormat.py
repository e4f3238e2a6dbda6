"""Red Book example 5-9, colormat.c: glColorMaterial tracking the diffuse colour.

glColorMaterial(GL_FRONT, GL_DIFFUSE) + GL_COLOR_MATERIAL: the current colour
(glColor4fv) becomes the front diffuse material. In the book mouse buttons step
the red, green and blue components; here the colour is set to the state after
some clicks, (0.8, 0.2, 0.2), each display. White specular, shininess 25, light 0
directional at (1, 1, 1, 0). 256x256, single-buffered.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

diffuse_material = [0.8, 0.2, 0.2, 1.0]


def init():
    mat_specular = [1.0, 1.0, 1.0, 1.0]
    light_position = [1.0, 1.0, 1.0, 0.0]

    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_SMOOTH)
    glEnable(GL_DEPTH_TEST)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.5, 0.5, 0.5, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular)
    glMaterialf(GL_FRONT, GL_SHININESS, 25.0)
    glLightfv(GL_LIGHT0, GL_POSITION, light_position)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)

    glColorMaterial(GL_FRONT, GL_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glColor4fv(diffuse_material)
    glutSolidSphere(1.0, 20, 16)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(-1.5, 1.5, -1.5 * h / w, 1.5 * h / w, -10.0, 10.0)
    else:
        glOrtho(-1.5 * w / h, 1.5 * w / h, -1.5, 1.5, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def mouse(button, state, x, y):
    if state != GLUT_DOWN:
        return
    channel = {GLUT_LEFT_BUTTON: 0, GLUT_MIDDLE_BUTTON: 1, GLUT_RIGHT_BUTTON: 2}[button]
    diffuse_material[channel] = (diffuse_material[channel] + 0.1) % 1.0
    glColor4fv(diffuse_material)
    glutPostRedisplay()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(256, 256)
    glutInitWindowPosition(100, 100)
    glutCreateWindow(b"colormat")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutMouseFunc(mouse)
    glutMainLoop()


if __name__ == "__main__":
    main()
