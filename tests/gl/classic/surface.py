"""Red Book surface.c: a lit bicubic NURBS surface with libGLU's default sampling.

The book's 4x4 control points (the middle four raised to z = 3), knots
0,0,0,0,1,1,1,1, GLU_SAMPLING_TOLERANCE 25 with the default GLU_PATH_LENGTH sampling
(libGLU's subdivider: step sizes from the control net's pixel-space derivatives,
boundary fans and an evaluated interior grid), GLU_DISPLAY_MODE GLU_FILL;
GL_AUTO_NORMAL, GL_NORMALIZE, material diffuse 0.7, white specular, shininess 100,
rotated 330° about x; 320x320.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

ctlpoints = [[[2.0 * (u - 1.5), 2.0 * (v - 1.5),
               3.0 if (u in (1, 2) and v in (1, 2)) else -3.0] for v in range(4)]
             for u in range(4)]
nurb = None


def init():
    global nurb
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.7, 0.7, 0.7, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 100.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glDepthFunc(GL_LESS)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    nurb = gluNewNurbsRenderer()
    gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 25.0)
    gluNurbsProperty(nurb, GLU_DISPLAY_MODE, GLU_FILL)


def display():
    knots = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glRotatef(330.0, 1.0, 0.0, 0.0)
    glScalef(0.5, 0.5, 0.5)
    gluBeginSurface(nurb)
    gluNurbsSurface(nurb, knots, knots, ctlpoints, GL_MAP2_VERTEX_3)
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
    glutInitWindowSize(320, 320)
    glutCreateWindow(b"surface")
    init()
    glutReshapeFunc(reshape)
    glutDisplayFunc(display)
    glutMainLoop()


if __name__ == "__main__":
    main()
