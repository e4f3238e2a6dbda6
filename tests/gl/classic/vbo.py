"""Buffer objects, the PyOpenGL way: a lit sphere and a coloured ring drawn from VBOs.

Left: a UV sphere (32 slices, 16 stacks) in one interleaved GL_ARRAY_BUFFER
(position, normal: stride 24, offsets as ctypes.c_void_p) with its triangle
indices in a GL_ELEMENT_ARRAY_BUFFER, drawn with glDrawElements(..., None).
Right: a ring of quads in a second buffer as GL_C4F_N3F_V3F through
glInterleavedArrays, glColorMaterial tracking the colours, drawn with
glMultiDrawArrays in two halves; its upper half is refreshed with glBufferSubData
every frame (an idle callback turns the colours, ``phong run --frames N``).
Light 0 directional from the upper right, white specular, shininess 40; light 1
a dim blue point light; depth test; double-buffered 320x192, gluPerspective(40).
"""

import ctypes
import math
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

phase = 0.0
sphere_vbo = sphere_ibo = ring_vbo = 0
sphere_count = 0
RING_QUADS = 24


def sphere(slices=32, stacks=16, r=1.0):
    """Interleaved (position, normal) float32 vertices and uint32 triangle indices."""
    theta = np.linspace(0, np.pi, stacks + 1)
    phi = np.linspace(0, 2 * np.pi, slices + 1)
    t, p = np.meshgrid(theta, phi, indexing="ij")
    n = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], -1).reshape(-1, 3)
    verts = np.concatenate([r * n, n], 1).astype(np.float32)
    i, j = np.meshgrid(np.arange(stacks), np.arange(slices), indexing="ij")
    a = (i * (slices + 1) + j).ravel()
    b, c, d = a + slices + 1, a + 1, a + slices + 2
    tris = np.stack([np.stack([a, b, c], 1), np.stack([c, b, d], 1)], 1).reshape(-1, 3)
    return verts, tris.astype(np.uint32).ravel()


def ring(phase):
    """GL_C4F_N3F_V3F records of RING_QUADS quads (as 4 vertices each) around the z axis."""
    recs = []
    for q in range(RING_QUADS):
        a0, a1 = 2 * math.pi * q / RING_QUADS, 2 * math.pi * (q + 1) / RING_QUADS
        hue = (q / RING_QUADS + phase) % 1.0
        col = [0.5 + 0.5 * math.cos(2 * math.pi * (hue + k / 3)) for k in range(3)] + [1.0]
        for a, rad in ((a0, 0.55), (a0, 1.0), (a1, 1.0), (a1, 0.55)):
            nrm = [0.35 * math.cos(a), 0.35 * math.sin(a), 1.0]
            recs.append(col + nrm + [rad * math.cos(a), rad * math.sin(a), 0.0])
    return np.array(recs, dtype=np.float32)


def init():
    global sphere_vbo, sphere_ibo, ring_vbo, sphere_count
    glClearColor(0.1, 0.1, 0.15, 0.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_LIGHT1)
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 1.0, 0.0])
    glLightfv(GL_LIGHT1, GL_POSITION, [-2.0, -1.0, 2.0, 1.0])
    glLightfv(GL_LIGHT1, GL_DIFFUSE, [0.1, 0.2, 0.6, 1.0])
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.2)
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0)
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE)

    verts, indices = sphere()
    sphere_count = indices.size
    sphere_vbo, sphere_ibo, ring_vbo = glGenBuffers(3)
    glBindBuffer(GL_ARRAY_BUFFER, sphere_vbo)
    glBufferData(GL_ARRAY_BUFFER, verts, GL_STATIC_DRAW)
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, sphere_ibo)
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, indices, GL_STATIC_DRAW)
    glBindBuffer(GL_ARRAY_BUFFER, ring_vbo)
    glBufferData(GL_ARRAY_BUFFER, ring(0.0), GL_DYNAMIC_DRAW)
    glBindBuffer(GL_ARRAY_BUFFER, 0)
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0)


def draw_sphere():
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, [0.8, 0.5, 0.2, 1.0])
    glBindBuffer(GL_ARRAY_BUFFER, sphere_vbo)
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, sphere_ibo)
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_NORMAL_ARRAY)
    glVertexPointer(3, GL_FLOAT, 24, None)
    glNormalPointer(GL_FLOAT, 24, ctypes.c_void_p(12))
    glDrawElements(GL_TRIANGLES, sphere_count, GL_UNSIGNED_INT, None)
    glDisableClientState(GL_VERTEX_ARRAY)
    glDisableClientState(GL_NORMAL_ARRAY)
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0)
    glBindBuffer(GL_ARRAY_BUFFER, 0)


def draw_ring():
    glEnable(GL_COLOR_MATERIAL)
    glBindBuffer(GL_ARRAY_BUFFER, ring_vbo)
    upper = ring(phase)[: 4 * RING_QUADS // 2]
    glBufferSubData(GL_ARRAY_BUFFER, 0, upper)
    glInterleavedArrays(GL_C4F_N3F_V3F, 0, None)
    half = 4 * RING_QUADS // 2
    glMultiDrawArrays(GL_QUADS, np.array([0, half], np.int32),
                      np.array([half, half], np.int32), 2)
    glDisableClientState(GL_VERTEX_ARRAY)
    glDisableClientState(GL_NORMAL_ARRAY)
    glDisableClientState(GL_COLOR_ARRAY)
    glBindBuffer(GL_ARRAY_BUFFER, 0)
    glDisable(GL_COLOR_MATERIAL)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glPushMatrix()
    glTranslatef(-1.3, 0.0, 0.0)
    glRotatef(-70.0, 1.0, 0.0, 0.0)
    draw_sphere()
    glPopMatrix()
    glPushMatrix()
    glTranslatef(1.3, 0.0, 0.0)
    glRotatef(-25.0, 1.0, 0.2, 0.0)
    draw_ring()
    glPopMatrix()
    glutSwapBuffers()


def idle():
    global phase
    phase = (phase + 0.05) % 1.0
    glutPostRedisplay()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(320, 192)
    glutCreateWindow(b"vbo")
    init()
    glutDisplayFunc(display)
    glutIdleFunc(idle)
    glutReshapeFunc(reshape)
    glutMainLoop()


if __name__ == "__main__":
    main()
