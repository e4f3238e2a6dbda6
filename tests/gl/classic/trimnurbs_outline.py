"""Red Book trim.c's trims in GLU_OUTLINE_POLYGON: trimnurbs.py's two trimmed surfaces
(the bicubic hill with trim.c's NURBS + pwl hole at GLU_SAMPLING_TOLERANCE 25, the 4x3-cell
wave with a rectangular and a rational circular hole under GLU_DOMAIN_DISTANCE 14x10)
with GLU_DISPLAY_MODE GLU_OUTLINE_POLYGON: libGLU's fans and strips under
glPolygonMode(GL_LINE) and its grids by glEvalMesh2(GL_LINE). Shared edges of lit and
back-facing slivers make the image depend on the evaluator's float rounding and on the
zero-area triangles' colours (docs/GL-SEMANTICS.md §19.5). Lit, two-sided, depth tested,
384x256.
"""

import math
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

hill = None
wave = None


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


def circle(cx, cy, r):
    """A clockwise circle as a rational quadratic NURBS: 9 points (u·w, v·w, w)."""
    w = math.sqrt(0.5)
    offs = [(1, 0, 1), (1, -1, w), (0, -1, 1), (-1, -1, w), (-1, 0, 1), (-1, 1, w),
            (0, 1, 1), (1, 1, w), (1, 0, 1)]
    pts = [[(cx + r * dx) * ww, (cy + r * dy) * ww, ww] for dx, dy, ww in offs]
    knots = [0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1]
    return knots, pts


def error_cb(code):
    print("nurbs error:", gluErrorString(code), file=sys.stderr)


def init():
    global hill, wave
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, [0.7, 0.7, 0.7, 1.0])
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 100.0)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    hill = gluNewNurbsRenderer()
    gluNurbsProperty(hill, GLU_SAMPLING_TOLERANCE, 25.0)
    gluNurbsProperty(hill, GLU_DISPLAY_MODE, GLU_OUTLINE_POLYGON)
    gluNurbsCallback(hill, GLU_ERROR, error_cb)
    wave = gluNewNurbsRenderer()
    gluNurbsProperty(wave, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE)
    gluNurbsProperty(wave, GLU_U_STEP, 14)
    gluNurbsProperty(wave, GLU_V_STEP, 10)
    gluNurbsCallback(wave, GLU_ERROR, error_cb)
    gluNurbsProperty(wave, GLU_DISPLAY_MODE, GLU_OUTLINE_POLYGON)


def draw_hill():
    knots = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]
    edge = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]]
    curve = [[0.25, 0.5], [0.25, 0.75], [0.75, 0.75], [0.75, 0.5]]
    pwl = [[0.75, 0.5], [0.5, 0.25], [0.25, 0.5]]
    gluBeginSurface(hill)
    gluNurbsSurface(hill, knots, knots, book_points(), GL_MAP2_VERTEX_3)
    gluBeginTrim(hill)
    gluPwlCurve(hill, edge, GLU_MAP1_TRIM_2)
    gluEndTrim(hill)
    gluBeginTrim(hill)
    gluNurbsCurve(hill, knots, curve, GLU_MAP1_TRIM_2)
    gluPwlCurve(hill, pwl, GLU_MAP1_TRIM_2)
    gluEndTrim(hill)
    gluEndSurface(hill)


def draw_wave():
    sk = [0.0, 0.0, 0.0, 0.0, 0.3, 0.5, 0.8, 1.0, 1.0, 1.0, 1.0]
    tk = [0.0, 0.0, 0.0, 0.5, 1.5, 2.0, 2.0, 2.0]
    gluBeginSurface(wave)
    gluNurbsSurface(wave, sk, tk, wave_points(), GL_MAP2_VERTEX_3)
    gluBeginTrim(wave)
    gluPwlCurve(wave, [[0.0, 0.0], [1.0, 0.0], [1.0, 2.0], [0.0, 2.0], [0.0, 0.0]],
                GLU_MAP1_TRIM_2)
    gluEndTrim(wave)
    gluBeginTrim(wave)      # a rectangular hole, clockwise
    gluPwlCurve(wave, [[0.1, 0.3], [0.1, 1.1], [0.4, 1.1], [0.4, 0.3], [0.1, 0.3]],
                GLU_MAP1_TRIM_2)
    gluEndTrim(wave)
    gluBeginTrim(wave)      # a circular hole
    knots, pts = circle(0.7, 1.2, 0.18)
    gluNurbsCurve(wave, knots, pts, GLU_MAP1_TRIM_3)
    gluEndTrim(wave)
    gluEndSurface(wave)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glTranslatef(-2.2, 0.0, 0.0)
    glRotatef(330.0, 1.0, 0.0, 0.0)
    glScalef(0.5, 0.5, 0.5)
    draw_hill()
    glPopMatrix()
    glPushMatrix()
    glTranslatef(2.0, 0.0, 0.0)
    glRotatef(-60.0, 1.0, 0.0, 0.0)
    glRotatef(20.0, 0.0, 0.0, 1.0)
    glScalef(0.55, 0.55, 0.55)
    draw_wave()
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
    glutCreateWindow(b"trimnurbs")
    init()
    glutReshapeFunc(reshape)
    glutDisplayFunc(display)
    glutMainLoop()


if __name__ == "__main__":
    main()
