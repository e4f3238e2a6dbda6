"""Red Book tess.c, lit: GLU-tessellated polygons compiled into display lists.

Left: a rectangle with a triangular hole (two contours, GLU_TESS_WINDING_ODD, the
GLU callbacks glBegin / glVertex3dv / glEnd themselves). Right: the book's
self-intersecting star with GLU_TESS_WINDING_POSITIVE, per-vertex colours
(x, y, z, r, g, b) through GL_COLOR_MATERIAL, and a combine callback that makes
the intersection vertices and interpolates their colours with the weights libGLU
gives. Top middle: a square with a square hole through the GLU 1.1 interface
(gluBeginPolygon / gluNextContour / gluEndPolygon). One directional light with a
white specular term; normal (0, 0, 1); gluOrtho2D over the 448x256 window.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

RECT = [[50.0, 50.0, 0.0], [200.0, 50.0, 0.0], [200.0, 200.0, 0.0], [50.0, 200.0, 0.0]]
HOLE = [[75.0, 75.0, 0.0], [125.0, 175.0, 0.0], [175.0, 75.0, 0.0]]
STAR = [[250.0, 50.0, 0.0, 1.0, 0.0, 1.0], [325.0, 200.0, 0.0, 1.0, 1.0, 0.0],
        [400.0, 50.0, 0.0, 0.0, 1.0, 1.0], [250.0, 150.0, 0.0, 1.0, 0.0, 0.0],
        [400.0, 150.0, 0.0, 0.0, 1.0, 0.0]]
SQUARE = [[200.0, 210.0, 0.0], [240.0, 210.0, 0.0], [240.0, 250.0, 0.0], [200.0, 250.0, 0.0]]
SQUARE_HOLE = [[210.0, 220.0, 0.0], [210.0, 240.0, 0.0], [230.0, 240.0, 0.0],
               [230.0, 220.0, 0.0]]

lists = []


def begin_cb(which):
    glBegin(which)


def vertex_cb(vertex):
    glColor3dv(vertex[3:6])
    glVertex3dv(vertex[0:3])


def end_cb():
    glEnd()


def error_cb(code):
    print("tessellation error:", gluErrorString(code), file=sys.stderr)


def combine_cb(coords, vertex_data, weight):
    vertex = [coords[0], coords[1], coords[2]]
    for i in range(3, 6):
        vertex.append(sum(weight[k] * vertex_data[k][i] for k in range(4)
                          if vertex_data[k] is not None))
    return vertex


def init():
    glClearColor(0.1, 0.1, 0.2, 0.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, [0.3, 0.4, 1.0, 0.0])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.5, 0.5, 0.5, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0)
    glNormal3f(0.0, 0.0, 1.0)

    tobj = gluNewTess()
    gluTessCallback(tobj, GLU_TESS_VERTEX, glVertex3dv)
    gluTessCallback(tobj, GLU_TESS_BEGIN, glBegin)
    gluTessCallback(tobj, GLU_TESS_END, glEnd)
    gluTessCallback(tobj, GLU_TESS_ERROR, error_cb)

    base = glGenLists(3)
    lists.extend([base, base + 1, base + 2])
    glNewList(lists[0], GL_COMPILE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.8, 0.2, 0.2, 1.0])
    gluTessBeginPolygon(tobj, None)
    gluTessBeginContour(tobj)
    for v in RECT:
        gluTessVertex(tobj, v, v)
    gluTessEndContour(tobj)
    gluTessBeginContour(tobj)
    for v in HOLE:
        gluTessVertex(tobj, v, v)
    gluTessEndContour(tobj)
    gluTessEndPolygon(tobj)
    glEndList()

    gluTessCallback(tobj, GLU_TESS_VERTEX, vertex_cb)
    gluTessCallback(tobj, GLU_TESS_BEGIN, begin_cb)
    gluTessCallback(tobj, GLU_TESS_END, end_cb)
    gluTessCallback(tobj, GLU_TESS_COMBINE, combine_cb)
    glNewList(lists[1], GL_COMPILE)
    glColorMaterial(GL_FRONT, GL_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)
    gluTessProperty(tobj, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE)
    gluTessBeginPolygon(tobj, None)
    gluTessBeginContour(tobj)
    for v in STAR:
        gluTessVertex(tobj, v[0:3], v)
    gluTessEndContour(tobj)
    gluTessEndPolygon(tobj)
    glDisable(GL_COLOR_MATERIAL)
    glEndList()

    gluTessCallback(tobj, GLU_TESS_VERTEX, glVertex3dv)
    gluTessCallback(tobj, GLU_TESS_BEGIN, glBegin)
    gluTessCallback(tobj, GLU_TESS_END, glEnd)
    gluTessProperty(tobj, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD)
    glNewList(lists[2], GL_COMPILE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.2, 0.7, 0.3, 1.0])
    gluBeginPolygon(tobj)
    for v in SQUARE:
        gluTessVertex(tobj, v, v)
    gluNextContour(tobj, GLU_INTERIOR)
    for v in SQUARE_HOLE:
        gluTessVertex(tobj, v, v)
    gluEndPolygon(tobj)
    glEndList()
    gluDeleteTess(tobj)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    for name in lists:
        glCallList(name)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, float(w), 0.0, float(h))
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
    glutInitWindowSize(448, 256)
    glutCreateWindow(b"tess")
    init()
    glutReshapeFunc(reshape)
    glutDisplayFunc(display)
    glutMainLoop()


if __name__ == "__main__":
    main()
