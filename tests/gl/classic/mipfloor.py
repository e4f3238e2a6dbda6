"""Red Book mipmap.c, lit, as a floor in perspective: six levels of distinct colours
given with glTexImage2D (32x32 yellow ... 1x1 white) under GL_NEAREST_MIPMAP_NEAREST on
the left and a checkerboard through gluBuild2DMipmaps under GL_LINEAR_MIPMAP_LINEAR with
GL_TEXTURE_LOD_BIAS 0.5 on the right, receding to the horizon. 320x240, single-buffered.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

COLOURS = ((255, 255, 0), (255, 0, 255), (255, 0, 0), (0, 255, 0), (0, 0, 255),
           (255, 255, 255))


def solid(size, rgb):
    return bytes((*rgb, 255)) * (size * size)


def checker(size):
    data = bytearray()
    for i in range(size):
        for j in range(size):
            c = 230 if ((i & 0x4) == 0) ^ ((j & 0x4) == 0) else 30
            data += bytes((c, c, 60 if c == 30 else c, 255))
    return bytes(data)


def init():
    global tex_names
    glClearColor(0.1, 0.1, 0.2, 0.0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 2.0, -2.0, 1.0])
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.6, 0.6, 0.6, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    tex_names = glGenTextures(2)
    glBindTexture(GL_TEXTURE_2D, tex_names[0])
    for level, rgb in enumerate(COLOURS):
        size = 32 >> level
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, solid(size, rgb))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST)
    glBindTexture(GL_TEXTURE_2D, tex_names[1])
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, checker(64))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)


def floor(x0, x1, bias):
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, bias)
    glBegin(GL_QUADS)
    glNormal3f(0.0, 1.0, 0.0)
    for (x, z), (s, t) in (((x0, 1.0), (0.0, 0.0)), ((x1, 1.0), (4.0, 0.0)),
                           ((x1, -40.0), (4.0, 80.0)), ((x0, -40.0), (0.0, 80.0))):
        glTexCoord2f(s, t)
        glVertex3f(x, -1.0, z)
    glEnd()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    glBindTexture(GL_TEXTURE_2D, tex_names[0])
    floor(-4.0, -0.1, 0.0)
    glBindTexture(GL_TEXTURE_2D, tex_names[1])
    floor(0.1, 4.0, 0.5)
    glDisable(GL_TEXTURE_2D)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, w / h, 0.5, 60.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 0.5, 2.5, 0.0, 0.0, -10.0, 0.0, 1.0, 0.0)


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(320, 240)
    glutCreateWindow(b"mipfloor")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
