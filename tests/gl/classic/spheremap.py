"""A sphere-mapped teapot: glTexGen(GL_SPHERE_MAP) on s and t with a generated
"environment" image (sky gradient over a dark ground with a bright sun spot),
GL_MODULATE over the lit colour with GL_SEPARATE_SPECULAR_COLOR, GL_LINEAR_MIPMAP_LINEAR
from gluBuild2DMipmaps; beside it an EYE_LINEAR striped sphere. 320x240.
"""

import math
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

SIZE = 64


def environment():
    data = bytearray()
    for i in range(SIZE):
        for j in range(SIZE):
            x, y = (j + 0.5) / SIZE - 0.5, (i + 0.5) / SIZE - 0.5
            if y > 0:
                r, g, b = 90 + int(300 * y), 140 + int(200 * y), 255
            else:
                r, g, b = 60, 40 + int(-80 * y), 20
            if math.hypot(x - 0.2, y - 0.25) < 0.08:
                r = g = b = 255
            data += bytes((min(r, 255), min(g, 255), min(b, 255), 255))
    return bytes(data)


def stripes():
    data = bytearray()
    for i in range(16):
        c = (230, 60, 40) if i % 4 < 2 else (240, 230, 200)
        data += bytes((*c, 255))
    return bytes(data) * 16


def init():
    global env_tex, stripe_tex
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_NORMALIZE)
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 2.0, 3.0, 0.0])
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.9, 0.9, 0.9, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    env_tex, stripe_tex = glGenTextures(2)
    glBindTexture(GL_TEXTURE_2D, env_tex)
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, SIZE, SIZE, GL_RGBA, GL_UNSIGNED_BYTE,
                      environment())
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glBindTexture(GL_TEXTURE_2D, stripe_tex)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, stripes())
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    glBindTexture(GL_TEXTURE_2D, env_tex)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    glPushMatrix()
    glTranslatef(-0.7, 0.0, 0.0)
    glRotatef(30.0, 0.3, 1.0, 0.0)
    glutSolidTeapot(0.6)
    glPopMatrix()
    glBindTexture(GL_TEXTURE_2D, stripe_tex)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR)
    glTexGenfv(GL_S, GL_EYE_PLANE, [0.0, 1.2, 0.4, 0.0])
    glDisable(GL_TEXTURE_GEN_T)
    glPushMatrix()
    glTranslatef(1.2, 0.0, 0.0)
    glutSolidSphere(0.5, 32, 24)
    glPopMatrix()
    glDisable(GL_TEXTURE_GEN_S)
    glDisable(GL_TEXTURE_2D)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -4.5)


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(320, 240)
    glutCreateWindow(b"spheremap")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
