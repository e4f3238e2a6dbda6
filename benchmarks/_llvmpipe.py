"""The llvmpipe side of the bench: one scene drawn by Mesa's fixed-function GL.

The context and FBO come from :class:`phong.reference.mesa.MesaSession` (EGL
surfaceless, compatibility profile, RGBA8 colour renderbuffer; the bench asks for
a 24-bit depth renderbuffer, as a window would have). Geometry lives in VBOs:
interleaved float32 positions + normals on GL_ARRAY_BUFFER (glVertexPointer /
glNormalPointer with offsets), uint32 indices on GL_ELEMENT_ARRAY_BUFFER, one
glDrawElements per frame. The phong rows bind the GLSL 1.20 program of
:mod:`phong.reference.glsl` (the same lighting equation, per fragment), or with
``glsl="specialized"`` the program of :mod:`_glsl` written for these scenes only.

``LP_NUM_THREADS`` must be in the environment before the first context is made;
:func:`init` does it, so call it before anything else here.
"""

from __future__ import annotations

import ctypes
import os

import numpy as np
from _scenes import ATTENUATION, BACKGROUND, MATERIAL, Scene, setup, sphere

_GL = None


def init(threads: int) -> str:
    """Set LP_NUM_THREADS and force EGL + llvmpipe; return GL_RENDERER + version, or raise."""
    os.environ["LP_NUM_THREADS"] = str(int(threads))
    from phong.reference import mesa

    mesa.configure_environment()
    ok, why = mesa.available()
    if not ok:
        raise RuntimeError(why)
    global _GL
    from OpenGL import GL

    _GL = GL
    return why


class LlvmpipeScene:
    """A fresh context + FBO with ``scene`` uploaded and all state set; :meth:`frame` draws it."""

    def __init__(self, scene: Scene, glsl: str = "reference") -> None:
        from phong.reference.mesa import MesaSession

        GL = _GL
        if GL is None:
            raise RuntimeError("call _llvmpipe.init() first")
        self.scene = scene
        self.session = MesaSession(scene.size, scene.size, depth_format="24")
        self.program = None
        mesh = sphere(scene.tris)
        s = setup(scene)
        w = h = scene.size

        vn = np.ascontiguousarray(np.hstack([mesh.vertices, mesh.normals]), dtype=np.float32)
        idx = np.ascontiguousarray(mesh.triangles, dtype=np.uint32)
        self.count = int(idx.size)
        self.buffers = GL.glGenBuffers(2)
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, self.buffers[0])
        GL.glBufferData(GL.GL_ARRAY_BUFFER, vn.nbytes, vn, GL.GL_STATIC_DRAW)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
        GL.glVertexPointer(3, GL.GL_FLOAT, 24, ctypes.c_void_p(0))
        GL.glNormalPointer(GL.GL_FLOAT, 24, ctypes.c_void_p(12))
        GL.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, self.buffers[1])
        GL.glBufferData(GL.GL_ELEMENT_ARRAY_BUFFER, idx.nbytes, idx, GL.GL_STATIC_DRAW)

        GL.glViewport(0, 0, w, h)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadMatrixd(np.ascontiguousarray(s.projection.T))
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()   # lights are given in eye space
        for i in range(8):
            GL.glDisable(GL.GL_LIGHT0 + i)
        for i, (pos, col) in enumerate(zip(s.light_eye, s.light_color, strict=True)):
            L = GL.GL_LIGHT0 + i
            rgba = (*col, 1.0)
            GL.glLightfv(L, GL.GL_POSITION, tuple(pos))
            GL.glLightfv(L, GL.GL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
            GL.glLightfv(L, GL.GL_DIFFUSE, rgba)
            GL.glLightfv(L, GL.GL_SPECULAR, rgba)
            GL.glLightf(L, GL.GL_CONSTANT_ATTENUATION, ATTENUATION[0])
            GL.glLightf(L, GL.GL_LINEAR_ATTENUATION, ATTENUATION[1])
            GL.glLightf(L, GL.GL_QUADRATIC_ATTENUATION, ATTENUATION[2])
            GL.glEnable(L)
        GL.glLoadMatrixd(np.ascontiguousarray(s.view.T))
        face = GL.GL_FRONT_AND_BACK
        GL.glMaterialfv(face, GL.GL_AMBIENT, MATERIAL["ambient"])
        GL.glMaterialfv(face, GL.GL_DIFFUSE, MATERIAL["diffuse"])
        GL.glMaterialfv(face, GL.GL_SPECULAR, MATERIAL["specular"])
        GL.glMaterialf(face, GL.GL_SHININESS, MATERIAL["shininess"])
        GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0.2, 0.2, 0.2, 1.0))
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthFunc(GL.GL_LESS)
        if scene.cull == "back":
            GL.glEnable(GL.GL_CULL_FACE)
            GL.glCullFace(GL.GL_BACK)
        else:
            GL.glDisable(GL.GL_CULL_FACE)
        GL.glShadeModel(GL.GL_FLAT if scene.shading == "flat" else GL.GL_SMOOTH)
        if scene.shading == "phong" and glsl == "specialized":
            import _glsl

            self.program = _glsl.program(GL, scene.lights)
            GL.glUseProgram(self.program)
        elif scene.shading == "phong":
            from phong.reference.glsl import PhongProgram

            self.program = PhongProgram(GL)
            GL.glUseProgram(self.program.program)
            self.program.refresh()
        GL.glClearColor(*BACKGROUND)
        GL.glClearDepth(1.0)
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        self.out = np.empty((h, w, 4), np.uint8)
        err = GL.glGetError()
        if err != GL.GL_NO_ERROR:
            raise RuntimeError(f"GL error {err:#x} after setting up {scene.label}")

    def frame(self) -> np.ndarray:
        """One timed frame: clear + draw + glFinish + glReadPixels (RGBA8, row 0 = bottom)."""
        GL = _GL
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glDrawElements(GL.GL_TRIANGLES, self.count, GL.GL_UNSIGNED_INT, ctypes.c_void_p(0))
        GL.glFinish()
        GL.glReadPixels(0, 0, self.scene.size, self.scene.size, GL.GL_RGBA,
                        GL.GL_UNSIGNED_BYTE, self.out)
        return self.out

    def close(self) -> None:
        GL = _GL
        if self.session is None:
            return
        try:
            GL.glUseProgram(0)
            GL.glBindBuffer(GL.GL_ARRAY_BUFFER, 0)
            GL.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, 0)
            GL.glDeleteBuffers(2, self.buffers)
        finally:
            self.session.close()
            self.session = None
