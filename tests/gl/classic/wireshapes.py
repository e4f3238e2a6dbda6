"""Every freeglut wire shape in one lit scene, with a solid sphere inside the wire one.

A 4×3 grid: glutWireSphere, glutWireCube, glutWireCone, glutWireTorus,
glutWireTeapot, glutWireCylinder, glutWireDodecahedron (scaled), glutWireIcosahedron,
glutWireOctahedron, glutWireTetrahedron, glutWireRhombicDodecahedron,
glutWireSierpinskiSponge; a glutSolidSphere inside the wire sphere hides the lines behind
it. Lit lines use freeglut's normals (one white directional light, a blue-grey material
with white specular); GL_NORMALIZE for the scaled shapes. Everything is depth-tested:
freeglut draws each edge of the polyhedra, cube, teapot and sponge twice (once per face,
in opposite directions, lit with each face's normal), and which copy wins the depth tie
is decided by llvmpipe's last bit (its line depth is set up from each line's first
vertex: docs/GL-SEMANTICS.md §13). gluPerspective(35) from (0, 0, 11), each shape turned
30° about x and y. 320×240, double-buffered.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def init():
    glClearColor(0.05, 0.05, 0.08, 0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 2.0, 3.0, 0.0])
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.25, 0.25, 0.25, 1.0])
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, [0.3, 0.35, 0.5, 1.0])
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, [0.5, 0.6, 0.9, 1.0])
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_NORMALIZE)


SHAPES = [
    lambda: glutWireSphere(0.9, 12, 8),
    lambda: glutWireCube(1.2),
    lambda: glutWireCone(0.7, 1.4, 10, 4),
    lambda: glutWireTorus(0.25, 0.6, 8, 16),
    lambda: glutWireTeapot(0.6),
    lambda: glutWireCylinder(0.6, 1.2, 10, 3),
    lambda: (glScalef(0.5, 0.5, 0.5), glutWireDodecahedron()),
    lambda: glutWireIcosahedron(),
    lambda: glutWireOctahedron(),
    lambda: glutWireTetrahedron(),
    lambda: glutWireRhombicDodecahedron(),
    lambda: glutWireSierpinskiSponge(2, (0.0, 0.0, 0.0), 1.0),
]


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    for k, draw in enumerate(SHAPES):
        col, row = k % 4, k // 4
        glPushMatrix()
        glTranslatef(-3.6 + 2.4 * col, 2.3 - 2.3 * row, 0.0)
        glRotatef(30.0, 1.0, 0.0, 0.0)
        glRotatef(30.0, 0.0, 1.0, 0.0)
        draw()
        glPopMatrix()
    glPushMatrix()
    glTranslatef(-3.6, 2.3, 0.0)
    glutSolidSphere(0.6, 16, 12)
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(35.0, w / h, 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -11.0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(320, 240)
    glutCreateWindow(b"wireshapes")
    init()
    glutReshapeFunc(reshape)
    glutDisplayFunc(display)
    glutMainLoop()


if __name__ == "__main__":
    main()
