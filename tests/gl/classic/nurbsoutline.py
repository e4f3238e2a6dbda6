"""NURBS outlines and curves, GL mode: what lines now draw as llvmpipe does.

Left: a 7x5 B-spline surface with interior knots in GLU_OUTLINE_POLYGON (libGLU's
default GLU_PATH_LENGTH sampling, tolerance 20): the subdivider's boundary fans as
polygon-mode lines and its interior grids as glEvalMesh2(GL_LINE). Right: the Red Book
surface.c patch in GLU_OUTLINE_PATCH (its boundary, tessellated) and, across the
window, a cubic NURBS curve with interior knots through gluNurbsCurve. Unlit, depth
tested, 384x256.
"""

import math
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

nurb = None


def book_points():
    return [[[2.0 * (u - 1.5), 2.0 * (v - 1.5), 3.0 if (u in (1, 2) and v in (1, 2)) else -3.0]
             for v in range(4)] for u in range(4)]


def wave_points():
    pts = []
    for u in range(7):
        row = []
        for v in range(5):
            x, y = -3.0 + u, -2.0 + v
            row.append([x, y, 1.2 * math.sin(0.9 * x) * math.cos(0.7 * y)])
        pts.append(row)
    return pts


def init():
    global nurb
    glClearColor(0.05, 0.05, 0.1, 0.0)
    glEnable(GL_DEPTH_TEST)
    nurb = gluNewNurbsRenderer()
    gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 20.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glTranslatef(-1.9, 0.0, 0.0)
    glRotatef(-60.0, 1.0, 0.0, 0.0)
    glRotatef(20.0, 0.0, 0.0, 1.0)
    glScalef(0.5, 0.5, 0.5)
    glColor3f(0.3, 0.9, 0.4)
    gluNurbsProperty(nurb, GLU_DISPLAY_MODE, GLU_OUTLINE_POLYGON)
    gluBeginSurface(nurb)
    gluNurbsSurface(nurb, [0.0, 0.0, 0.0, 0.0, 0.3, 0.5, 0.8, 1.0, 1.0, 1.0, 1.0],
                    [0.0, 0.0, 0.0, 0.5, 1.5, 2.0, 2.0, 2.0], wave_points(), GL_MAP2_VERTEX_3)
    gluEndSurface(nurb)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(2.0, 0.2, 0.0)
    glRotatef(330.0, 1.0, 0.0, 0.0)
    glScalef(0.45, 0.45, 0.45)
    glColor3f(1.0, 0.8, 0.2)
    gluNurbsProperty(nurb, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH)
    gluBeginSurface(nurb)
    gluNurbsSurface(nurb, [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0],
                    [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0], book_points(), GL_MAP2_VERTEX_3)
    gluEndSurface(nurb)
    glPopMatrix()
    glColor3f(0.9, 0.3, 0.9)
    ctl = [[-3.2, -1.4, 0.5], [-2.0, 1.6, 0.0], [-0.5, -1.8, 0.5], [0.8, 1.5, -0.5],
           [2.2, -1.2, 0.5], [3.2, 1.2, 0.0]]
    gluBeginCurve(nurb)
    gluNurbsCurve(nurb, [0.0, 0.0, 0.0, 0.0, 0.3, 0.7, 1.0, 1.0, 1.0, 1.0], ctl,
                  GL_MAP1_VERTEX_3)
    gluEndCurve(nurb)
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
    glutCreateWindow(b"nurbsoutline")
    init()
    glutReshapeFunc(reshape)
    glutDisplayFunc(display)
    glutMainLoop()


if __name__ == "__main__":
    main()
