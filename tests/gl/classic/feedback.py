"""Red Book feedback.c: feedback mode, lit.

A lit GL_LINE_STRIP and two points (one outside the view volume) drawn once in GL_RENDER
and once in GL_FEEDBACK mode (GL_3D_COLOR, glPassThrough markers between them); the
records are printed as the Red Book prints them, and every vertex the feedback returned
is drawn back as a 5-pixel point in its reported colour plus blue, at its reported window
position (glWindowPos3f + a 5x5 glBitmap), so the image shows Mesa's and phong's feedback.
100x100, single-buffered.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

DOT = bytes([0xF8] * 5)   # a 5x5 bitmap


def init():
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)


def draw_geometry(mode):
    glBegin(GL_LINE_STRIP)
    glNormal3f(0.0, 0.0, 1.0)
    glVertex3f(30.0, 30.0, 0.0)
    glVertex3f(50.0, 60.0, 0.0)
    glVertex3f(70.0, 40.0, 0.0)
    glEnd()
    if mode == GL_FEEDBACK:
        glPassThrough(1.0)
    glBegin(GL_POINTS)
    glVertex3f(-100.0, -100.0, -100.0)   # outside: no record
    glEnd()
    if mode == GL_FEEDBACK:
        glPassThrough(2.0)
    glBegin(GL_POINTS)
    glNormal3f(0.0, 0.0, 1.0)
    glVertex3f(50.0, 50.0, 0.0)
    glEnd()
    glFlush()


def print_records(records):
    names = {int(GL_LINE_TOKEN): "GL_LINE_TOKEN", int(GL_LINE_RESET_TOKEN): "GL_LINE_RESET_TOKEN",
             int(GL_POINT_TOKEN): "GL_POINT_TOKEN", int(GL_POLYGON_TOKEN): "GL_POLYGON_TOKEN",
             int(GL_PASS_THROUGH_TOKEN): "GL_PASS_THROUGH_TOKEN"}
    vertices = []
    for rec in records:
        token = int(rec[0])
        print(names.get(token, token))
        if token == int(GL_PASS_THROUGH_TOKEN):
            print(f"  {float(rec[1]):4.2f}")
            continue
        for v in rec[1:]:
            xyz = [float(c) for c in v.vertex]
            rgba = [float(c) for c in v.color]
            print("  " + " ".join(f"{c:4.2f}" for c in xyz + rgba))
            vertices.append((xyz, rgba))
    return vertices


def display():
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0.0, 100.0, 0.0, 100.0, 0.0, 1.0)
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClear(GL_COLOR_BUFFER_BIT)
    draw_geometry(GL_RENDER)

    glFeedbackBuffer(1024, GL_3D_COLOR)
    glRenderMode(GL_FEEDBACK)
    draw_geometry(GL_FEEDBACK)
    records = glRenderMode(GL_RENDER)
    vertices = print_records(records)

    glDisable(GL_LIGHTING)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    for (x, y, z), (r, g, _b, _a) in vertices:
        glColor3f(r, g, 1.0)
        glWindowPos3f(x, y, z)
        glBitmap(5, 5, 2.0, 2.0, 0.0, 0.0, DOT)
    glEnable(GL_LIGHTING)
    glFlush()


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
    glutInitWindowSize(100, 100)
    glutInitWindowPosition(100, 100)
    glutCreateWindow(b"feedback")
    init()
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
