"""Red Book accanti.c: scene antialiasing with the accumulation buffer.

A flat-lit torus, cube, sphere and octahedron under glOrtho, drawn eight times, each
time shifted by a sub-pixel jitter (the Red Book's jitter.h 8-sample pattern, scaled
by 4.5 / viewport — one pixel in these ortho units), each frame added with
glAccum(GL_ACCUM, 1/8) and the average returned with glAccum(GL_RETURN, 1.0).
GLUT_ACCUM window, 250x250, single-buffered. On Mesa the accumulation buffer takes
the colour buffer through sRGB (docs/GL-SEMANTICS.md §16), so the edges are blended
in linear light.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

ACSIZE = 8
# jitter.h j8: sample offsets in pixels, within the unit pixel around its centre
JITTER = [(-0.334818, 0.435331), (0.286438, -0.393495), (0.459462, 0.141540),
          (-0.414498, -0.192829), (-0.183790, 0.082102), (-0.079263, -0.317383),
          (0.102254, 0.299133), (0.164216, -0.054399)]


def init():
    glMaterialfv(GL_FRONT, GL_AMBIENT, [1.0, 1.0, 1.0, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 10.0, 1.0])
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.2, 0.2, 0.2, 1.0])
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_FLAT)
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClearAccum(0.0, 0.0, 0.0, 0.0)


def display_objects():
    torus_diffuse = [0.7, 0.7, 0.0, 1.0]
    cube_diffuse = [0.0, 0.7, 0.7, 1.0]
    sphere_diffuse = [0.7, 0.0, 0.7, 1.0]
    octa_diffuse = [0.7, 0.4, 0.4, 1.0]

    glPushMatrix()
    glTranslatef(0.0, 0.0, -5.0)
    glRotatef(30.0, 1.0, 0.0, 0.0)

    glPushMatrix()
    glTranslatef(-0.80, 0.35, 0.0)
    glRotatef(100.0, 1.0, 0.0, 0.0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, torus_diffuse)
    glutSolidTorus(0.275, 0.85, 16, 16)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(-0.75, -0.50, 0.0)
    glRotatef(45.0, 0.0, 0.0, 1.0)
    glRotatef(45.0, 1.0, 0.0, 0.0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, cube_diffuse)
    glutSolidCube(1.5)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(0.75, 0.60, 0.0)
    glRotatef(30.0, 1.0, 0.0, 0.0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, sphere_diffuse)
    glutSolidSphere(1.0, 16, 16)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(0.70, -0.90, 0.25)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, octa_diffuse)
    glutSolidOctahedron()
    glPopMatrix()

    glPopMatrix()


def display():
    viewport = glGetIntegerv(GL_VIEWPORT)
    glClear(GL_ACCUM_BUFFER_BIT)
    for dx, dy in JITTER:
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glPushMatrix()
        # 4.5 ortho units span the viewport: this shifts by (dx, dy) pixels
        glTranslatef(dx * 4.5 / viewport[2], dy * 4.5 / viewport[3], 0.0)
        display_objects()
        glPopMatrix()
        glAccum(GL_ACCUM, 1.0 / ACSIZE)
    glAccum(GL_RETURN, 1.0)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(-2.25, 2.25, -2.25 * h / w, 2.25 * h / w, -10.0, 10.0)
    else:
        glOrtho(-2.25 * w / h, 2.25 * w / h, -2.25, 2.25, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_ACCUM | GLUT_DEPTH)
    glutInitWindowSize(250, 250)
    glutInitWindowPosition(100, 100)
    glutCreateWindow(b"accanti")
    init()
    glutReshapeFunc(reshape)
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
