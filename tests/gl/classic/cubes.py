"""NeHe-style lit cubes: vertex arrays compiled into a display list, back-face culling.

The cube's 24 vertices and normals are client arrays (glVertexPointer /
glNormalPointer) drawn with glDrawElements(GL_QUADS) inside glNewList(GL_COMPILE);
the list is called four times. No depth test: GL_CULL_FACE (back) alone keeps the
far faces out -- they are drawn after the near ones. The cube at the top-left is
unrotated, its front face toward the viewer. Light 0 directional (0, 0, 1, 0);
material diffuse (0.9, 0.6, 0.2). An idle callback turns the other three
(``phong run --frames N``). Double-buffered, 256x256, gluPerspective(45).
"""

import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

angle = 0.0
cube_list = 0

# front (+z) first, back (-z) last: without culling the back face would win
VERTICES = np.array([
    [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1],        # front
    [1, -1, 1], [1, -1, -1], [1, 1, -1], [1, 1, 1],        # right
    [-1, 1, 1], [1, 1, 1], [1, 1, -1], [-1, 1, -1],        # top
    [-1, -1, -1], [-1, -1, 1], [-1, 1, 1], [-1, 1, -1],    # left
    [-1, -1, -1], [1, -1, -1], [1, -1, 1], [-1, -1, 1],    # bottom
    [1, -1, -1], [-1, -1, -1], [-1, 1, -1], [1, 1, -1],    # back
], dtype=np.float32) * 0.5
NORMALS = np.repeat(np.array([
    [0, 0, 1], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0], [0, 0, -1],
], dtype=np.float32), 4, axis=0)
INDICES = np.arange(24, dtype=np.uint16)


def init():
    global cube_list
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_SMOOTH)
    glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 1.0, 0.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.9, 0.6, 0.2, 1.0])
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_CULL_FACE)
    glCullFace(GL_BACK)

    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_NORMAL_ARRAY)
    glVertexPointer(3, GL_FLOAT, 0, VERTICES)
    glNormalPointer(GL_FLOAT, 0, NORMALS)
    cube_list = glGenLists(1)
    glNewList(cube_list, GL_COMPILE)
    glDrawElements(GL_QUADS, 24, GL_UNSIGNED_SHORT, INDICES)
    glEndList()
    glDisableClientState(GL_VERTEX_ARRAY)
    glDisableClientState(GL_NORMAL_ARRAY)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -6.0)
    for i, (x, y) in enumerate(((-1.2, 1.2), (1.2, 1.2), (-1.2, -1.2), (1.2, -1.2))):
        glPushMatrix()
        glTranslatef(x, y, 0.0)
        if i:
            glRotatef(angle + 30.0 * i, 1.0, 1.0, 0.0)
        glCallList(cube_list)
        glPopMatrix()
    glutSwapBuffers()


def idle():
    global angle
    angle = (angle + 3.0) % 360.0
    glutPostRedisplay()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / h, 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    if key in (b"\x1b", b"q"):
        glutLeaveMainLoop()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(256, 256)
    glutInitWindowPosition(0, 0)
    glutCreateWindow(b"cubes")
    init()
    glutDisplayFunc(display)
    glutIdleFunc(idle)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
