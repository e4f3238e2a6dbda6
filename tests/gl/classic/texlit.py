"""Red Book checker.c, lit: a 64x64 checkerboard texture generated in the program,
GL_MODULATE over two lit quads in perspective (left GL_NEAREST, right GL_LINEAR with
GL_REPEAT over two periods), with GL_SEPARATE_SPECULAR_COLOR so that the highlight
stays white on the dark squares. 320x240, single-buffered.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

SIZE = 64


def make_check_image():
    data = bytearray()
    for i in range(SIZE):
        for j in range(SIZE):
            c = 255 if ((i & 0x8) == 0) ^ ((j & 0x8) == 0) else 40
            data += bytes((c, c, c if c == 255 else 90, 255))
    return bytes(data)


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_SMOOTH)
    glEnable(GL_DEPTH_TEST)
    glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 1.5, 1.0, 1.0])
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.9, 0.8, 0.7, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)

    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    global tex_names
    tex_names = glGenTextures(2)
    image = make_check_image()
    for name, filt in zip(tex_names, (GL_NEAREST, GL_LINEAR), strict=True):
        glBindTexture(GL_TEXTURE_2D, name)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filt)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filt)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, SIZE, SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, image)
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)


def quad(x0, x1, reps):
    glBegin(GL_QUADS)
    glNormal3f(0.0, 0.0, 1.0)
    for (x, y, z), (s, t) in (((x0, -1.0, 0.0), (0.0, 0.0)), ((x1, -1.0, -1.5), (reps, 0.0)),
                              ((x1, 1.0, -1.5), (reps, reps)), ((x0, 1.0, 0.0), (0.0, reps))):
        glTexCoord2f(s, t)
        glVertex3f(x, y, z)
    glEnd()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    glBindTexture(GL_TEXTURE_2D, tex_names[0])
    quad(-2.2, -0.2, 1.0)
    glBindTexture(GL_TEXTURE_2D, tex_names[1])
    quad(0.2, 2.2, 2.0)
    glDisable(GL_TEXTURE_2D)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, w / h, 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -3.6)


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(320, 240)
    glutCreateWindow(b"texlit")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
