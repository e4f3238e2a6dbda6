"""Red Book surface.c, with GLU_DOMAIN_DISTANCE sampling: lit NURBS surfaces.

Left: the book's bicubic 4x4 surface (knots 0,0,0,0,1,1,1,1: one Bézier patch, the
middle control points raised to z = 3), rotated 330° about x. Right: a B-spline
surface of 7x5 control points, cubic in u and quadratic in v with interior knots
(libGLU converts it to 4x3 Bézier patches by knot insertion). Both through
gluNurbsSurface with GLU_SAMPLING_METHOD = GLU_DOMAIN_DISTANCE, GLU_U_STEP /
GLU_V_STEP and GLU_DISPLAY_MODE = GLU_FILL, lit with GL_AUTO_NORMAL + GL_NORMALIZE,
material diffuse 0.7, white specular, shininess 100; depth tested, 384x256.
"""

import math
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

nurb = None


def book_points():
    pts = []
    for u in range(4):
        row = []
        for v in range(4):
            z = 3.0 if (u in (1, 2) and v in (1, 2)) else -3.0
            row.append([2.0 * (u - 1.5), 2.0 * (v - 1.5), z])
        pts.append(row)
    return pts


def wave_points():
    pts = []
    for u in range(7):
        row = []
        for v in range(5):
            x, y = -3.0 + u, -2.0 + v
            row.append([x, y, 1.2 * math.sin(0.9 * x) * math.cos(0.7 * y)])
        pts.append(row)
    return pts


def error_cb(code):
    print("nurbs error:", gluErrorString(code), file=sys.stderr)


def init():
    global nurb
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.7, 0.7, 0.7, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 100.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    nurb = gluNewNurbsRenderer()
    gluNurbsProperty(nurb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE)
    gluNurbsProperty(nurb, GLU_U_STEP, 14)
    gluNurbsProperty(nurb, GLU_V_STEP, 10)
    gluNurbsProperty(nurb, GLU_DISPLAY_MODE, GLU_FILL)
    gluNurbsCallback(nurb, GLU_ERROR, error_cb)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glTranslatef(-2.2, 0.0, 0.0)
    glRotatef(330.0, 1.0, 0.0, 0.0)
    glScalef(0.5, 0.5, 0.5)
    gluBeginSurface(nurb)
    gluNurbsSurface(nurb, [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0],
                    [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0], book_points(), GL_MAP2_VERTEX_3)
    gluEndSurface(nurb)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(2.0, 0.0, 0.0)
    glRotatef(-60.0, 1.0, 0.0, 0.0)
    glRotatef(20.0, 0.0, 0.0, 1.0)
    glScalef(0.55, 0.55, 0.55)
    gluBeginSurface(nurb)
    gluNurbsSurface(nurb, [0.0, 0.0, 0.0, 0.0, 0.3, 0.5, 0.8, 1.0, 1.0, 1.0, 1.0],
                    [0.0, 0.0, 0.0, 0.5, 1.5, 2.0, 2.0, 2.0], wave_points(), GL_MAP2_VERTEX_3)
    gluEndSurface(nurb)
    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / h, 3.0, 8.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(384, 256)
    glutCreateWindow(b"nurbs")
    init()
    glutReshapeFunc(reshape)
    glutDisplayFunc(display)
    glutMainLoop()


if __name__ == "__main__":
    main()
