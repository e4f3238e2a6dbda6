"""The GL layer's per-draw overhead: classic programs, phong.gl against llvmpipe.

    python benchmarks/gl_overhead.py [--profile NAME] [--rounds N] [--size S]

Each scene is a drawing function ``draw(GL, GLU, GLUT)``; phong renders it with
``phong_render`` and Mesa with ``MesaReference.render`` (both a fresh context, the
image read back), alternating, ``--rounds`` times; the medians are printed with the
load average. ``--profile NAME`` runs cProfile over phong's frames of one scene.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

from phong.reference import mesa

mesa.configure_environment()


def _setup(GL, GLU, lit=True, size=256):
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GLU.gluPerspective(40.0, 1.0, 1.0, 50.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glTranslatef(0.0, 0.0, -12.0)
    if lit:
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
        GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 30.0)


def blended_spheres(GL, GLU, GLUT):
    """200 blended lit glutSolidSphere(0.5, 24, 16), depth mask off (issue 18's row)."""
    _setup(GL, GLU)
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    GL.glDepthMask(GL.GL_FALSE)
    for i in range(200):
        GL.glPushMatrix()
        GL.glTranslatef((i % 20) * 0.5 - 4.75, (i // 20) * 0.9 - 4.0, 0.0)
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.2 + (i % 7) / 10, 0.5, 0.8, 0.5))
        GLUT.glutSolidSphere(0.5, 24, 16)
        GL.glPopMatrix()


def opaque_spheres(GL, GLU, GLUT):
    """The same 200 spheres opaque (visibility path)."""
    _setup(GL, GLU)
    for i in range(200):
        GL.glPushMatrix()
        GL.glTranslatef((i % 20) * 0.5 - 4.75, (i // 20) * 0.9 - 4.0, 0.0)
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.2 + (i % 7) / 10, 0.5, 0.8, 1.0))
        GLUT.glutSolidSphere(0.5, 24, 16)
        GL.glPopMatrix()


def textured_glu_sphere(GL, GLU, GLUT):
    """A textured lit gluSphere(1.5, 200, 250) (~100k triangles), GL_LINEAR (issue 18's row)."""
    import numpy as np

    _setup(GL, GLU)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
    tex = (np.indices((64, 64)).sum(0) % 2 * 255).astype(np.uint8)
    img = np.stack([tex, 255 - tex, tex, np.full_like(tex, 255)], -1)
    name = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, name)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 64, 64, 0, GL.GL_RGBA,
                    GL.GL_UNSIGNED_BYTE, img)
    GL.glEnable(GL.GL_TEXTURE_2D)
    q = GLU.gluNewQuadric()
    GLU.gluQuadricTexture(q, GL.GL_TRUE)
    GLU.gluSphere(q, 4.0, 200, 250)


def glu_quadrics(GL, GLU, GLUT):
    """gluSphere / gluCylinder / gluDisk, 40 of each, smooth normals, lit."""
    _setup(GL, GLU)
    q = GLU.gluNewQuadric()
    for i in range(40):
        GL.glPushMatrix()
        GL.glTranslatef((i % 8) - 3.5, (i // 8) - 2.0, 0.0)
        GLU.gluSphere(q, 0.3, 20, 16)
        GLU.gluCylinder(q, 0.2, 0.1, 0.5, 16, 4)
        GLU.gluDisk(q, 0.1, 0.3, 16, 3)
        GL.glPopMatrix()


def immediate_mesh(GL, GLU, GLUT):
    """A 100×100 immediate-mode lit grid (glBegin(GL_QUADS), glNormal3f + glVertex3f)."""
    import math

    _setup(GL, GLU)
    n = 100
    GL.glBegin(GL.GL_QUADS)
    for j in range(n):
        for i in range(n):
            for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                x, y = (i + di) / n * 8 - 4, (j + dj) / n * 8 - 4
                z = 0.3 * math.sin(x) * math.cos(y)
                GL.glNormal3f(-0.3 * math.cos(x) * math.cos(y), 0.3 * math.sin(x) * math.sin(y), 1.0)
                GL.glVertex3f(x, y, z)
    GL.glEnd()


def small_draws(GL, GLU, GLUT):
    """2 000 small glBegin(GL_TRIANGLES) draws of 2 triangles each, a glColor and a
    glTranslate between (flat colours, no lighting)."""
    _setup(GL, GLU, lit=False)
    for i in range(2000):
        GL.glPushMatrix()
        GL.glTranslatef((i % 50) * 0.16 - 4.0, (i // 50) * 0.2 - 4.0, 0.0)
        GL.glColor3f((i % 5) / 5, (i % 3) / 3, 0.5)
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glVertex3f(0.0, 0.0, 0.0)
        GL.glVertex3f(0.14, 0.0, 0.0)
        GL.glVertex3f(0.0, 0.18, 0.0)
        GL.glVertex3f(0.14, 0.0, 0.0)
        GL.glVertex3f(0.14, 0.18, 0.0)
        GL.glVertex3f(0.0, 0.18, 0.0)
        GL.glEnd()
        GL.glPopMatrix()


SCENES = {f.__name__: f for f in (blended_spheres, opaque_spheres, textured_glu_sphere,
                                  glu_quadrics, immediate_mesh, small_draws)}


def main() -> None:
    from phong.conformance.runner import phong_render

    ap = argparse.ArgumentParser()
    ap.add_argument("--profile")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--only", nargs="*")
    a = ap.parse_args()
    s = a.size
    if a.profile:
        import cProfile
        import pstats

        draw = SCENES[a.profile]
        phong_render(draw, s, s)
        pr = cProfile.Profile()
        pr.enable()
        phong_render(draw, s, s)
        pr.disable()
        pstats.Stats(pr).sort_stats("tottime").print_stats(25)
        pstats.Stats(pr).sort_stats("cumtime").print_stats(30)
        return
    ref = mesa.MesaReference(s, s)
    print(f"{s}x{s}, {a.rounds} alternating rounds, load {os.getloadavg()}")
    for name, draw in SCENES.items():
        if a.only and name not in a.only:
            continue
        phong_render(draw, s, s)
        ref.render(draw)
        tp, tm = [], []
        for _ in range(a.rounds):
            t0 = time.perf_counter()
            phong_render(draw, s, s)
            tp.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            ref.render(draw)
            tm.append(time.perf_counter() - t0)
        p, m = statistics.median(tp), statistics.median(tm)
        print(f"{name:22s} phong {p * 1e3:8.1f} ms  llvmpipe {m * 1e3:8.1f} ms  "
              f"ratio {p / m:5.2f}  (load {os.getloadavg()[0]:.1f})", flush=True)


if __name__ == "__main__":
    main()
