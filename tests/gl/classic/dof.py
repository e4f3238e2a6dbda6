"""Red Book dof.c: depth of field with the accumulation buffer (accpersp.c's jittered
frustum).

Five lit teapots (ruby, gold, silver, emerald, cyan plastic; glutSolidTeapot in a
display list, glFrontFace(GL_CW), GL_NORMALIZE) at depths 4.5 to 6.5, drawn eight
times through accPerspective: each time the eye moves by 0.33 × a jitter.h sample in
its image plane while the frustum is sheared to keep the plane z = −5 fixed, so the
gold teapot stays sharp and the others blur. glAccum(GL_ACCUM, 1/8) per frame,
glAccum(GL_RETURN, 1.0). GLUT_ACCUM window, 400x400.
"""

import math
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

JITTER = [(-0.334818, 0.435331), (0.286438, -0.393495), (0.459462, 0.141540),
          (-0.414498, -0.192829), (-0.183790, 0.082102), (-0.079263, -0.317383),
          (0.102254, 0.299133), (0.164216, -0.054399)]
teapot_list = 0


def acc_frustum(left, right, bottom, top, near, far, pixdx, pixdy, eyedx, eyedy, focus):
    """glFrustum shifted by (pixdx, pixdy) pixels, the eye moved by (eyedx, eyedy) with the
    plane at distance ``focus`` kept in place (Red Book accpersp.c)."""
    viewport = glGetIntegerv(GL_VIEWPORT)
    dx = -(pixdx * (right - left) / viewport[2] + eyedx * near / focus)
    dy = -(pixdy * (top - bottom) / viewport[3] + eyedy * near / focus)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(left + dx, right + dx, bottom + dy, top + dy, near, far)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(-eyedx, -eyedy, 0.0)


def acc_perspective(fovy, aspect, near, far, pixdx, pixdy, eyedx, eyedy, focus):
    fov2 = math.radians(fovy) / 2.0
    top = near / (math.cos(fov2) / math.sin(fov2))
    right = top * aspect
    acc_frustum(-right, right, -top, top, near, far, pixdx, pixdy, eyedx, eyedy, focus)


def init():
    global teapot_list
    glLightfv(GL_LIGHT0, GL_AMBIENT, [0.0, 0.0, 0.0, 1.0])
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 3.0, 3.0, 0.0])
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.2, 0.2, 0.2, 1.0])
    glLightModelfv(GL_LIGHT_MODEL_LOCAL_VIEWER, [0.0])
    glFrontFace(GL_CW)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    glEnable(GL_DEPTH_TEST)
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClearAccum(0.0, 0.0, 0.0, 0.0)
    teapot_list = glGenLists(1)
    glNewList(teapot_list, GL_COMPILE)
    glutSolidTeapot(0.5)
    glEndList()


def render_teapot(x, y, z, ambient, diffuse, specular, shine):
    glPushMatrix()
    glTranslatef(x, y, z)
    glMaterialfv(GL_FRONT, GL_AMBIENT, [*ambient, 1.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [*diffuse, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [*specular, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, shine * 128.0)
    glCallList(teapot_list)
    glPopMatrix()


def display():
    viewport = glGetIntegerv(GL_VIEWPORT)
    glClear(GL_ACCUM_BUFFER_BIT)
    for jx, jy in JITTER:
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        acc_perspective(45.0, viewport[2] / viewport[3], 1.0, 15.0, 0.0, 0.0,
                        0.33 * jx, 0.33 * jy, 5.0)
        render_teapot(-1.1, -0.5, -4.5, (0.1745, 0.01175, 0.01175),
                      (0.61424, 0.04136, 0.04136), (0.727811, 0.626959, 0.626959), 0.6)
        render_teapot(-0.5, -0.5, -5.0, (0.24725, 0.1995, 0.0745),
                      (0.75164, 0.60648, 0.22648), (0.628281, 0.555802, 0.366065), 0.4)
        render_teapot(0.2, -0.5, -5.5, (0.19225, 0.19225, 0.19225),
                      (0.50754, 0.50754, 0.50754), (0.508273, 0.508273, 0.508273), 0.4)
        render_teapot(1.0, -0.5, -6.0, (0.0215, 0.1745, 0.0215),
                      (0.07568, 0.61424, 0.07568), (0.633, 0.727811, 0.633), 0.6)
        render_teapot(1.8, -0.5, -6.5, (0.0, 0.1, 0.06),
                      (0.0, 0.50980392, 0.50980392), (0.50196078, 0.50196078, 0.50196078), 0.25)
        glAccum(GL_ACCUM, 0.125)
    glAccum(GL_RETURN, 1.0)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_ACCUM | GLUT_DEPTH)
    glutInitWindowSize(400, 400)
    glutInitWindowPosition(100, 100)
    glutCreateWindow(b"dof")
    init()
    glutReshapeFunc(reshape)
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
