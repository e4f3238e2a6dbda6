"""Picking with the selection buffer (Red Book picksquare.c / select.c style), lit.

A 3×3 grid of lit spheres named by glLoadName. display() first picks at a fixed window
point with gluPickMatrix in GL_SELECT mode, prints the hit records (names, near, far),
then draws the scene in GL_RENDER mode with the nearest picked sphere in red: the image
shows which sphere the selection found. A glRasterPos3f marker in select mode is a hit
too (name 99).
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

W, H = 256, 256
PICK_AT = (180, 100)   # window coordinates (y up), over the lower-right sphere


def projection(pick=None):
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if pick is not None:
        gluPickMatrix(pick[0], pick[1], 6.0, 6.0, glGetIntegerv(GL_VIEWPORT))
    gluPerspective(40.0, W / H, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def spheres(highlight=None):
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -8.0)
    glRotatef(20.0, 1.0, 0.0, 0.0)
    for i in range(3):
        for j in range(3):
            name = 3 * i + j
            glLoadName(name)
            color = [0.9, 0.15, 0.1, 1.0] if name == highlight else [0.3, 0.5, 0.8, 1.0]
            glMaterialfv(GL_FRONT, GL_DIFFUSE, color)
            glPushMatrix()
            glTranslatef(-1.6 + 1.6 * j, -1.6 + 1.6 * i, -0.8 * j)
            glutSolidSphere(0.6, 20, 12)
            glPopMatrix()
    glLoadName(99)
    glRasterPos3f(0.4, 0.2, 0.0)


def pick():
    glSelectBuffer(256)
    glRenderMode(GL_SELECT)
    glInitNames()
    glPushName(0)
    projection(PICK_AT)
    spheres()
    hits = glRenderMode(GL_RENDER)
    nearest = None
    for rec in hits:
        print(f"hit: names {[int(n) for n in rec.names]} near {rec.near:.6f} far {rec.far:.6f}")
        if list(rec.names) != [99] and (nearest is None or rec.near < nearest[0]):
            nearest = (rec.near, rec.names[-1])
    return None if nearest is None else int(nearest[1])


def display():
    picked = pick()
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    projection()
    spheres(picked)
    glutSwapBuffers()


def init():
    glClearColor(0.1, 0.1, 0.1, 0.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 1.0, 0.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.6, 0.6, 0.6, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(W, H)
    glutCreateWindow(b"pick")
    init()
    glutDisplayFunc(display)
    glutMainLoop()


if __name__ == "__main__":
    main()
