"""The phong.gl geometry rows of ``make bench`` (issue 17): the same GL calls drawn through
phong.gl and through Mesa llvmpipe (phong.reference.mesa), in one process.

- wireframe: the edges of a 100k-triangle sphere as 100k GL_LINES segments (width 1, lit
  with the vertex normals) from client vertex arrays, glDrawArrays;
- points: 100k GL_POINTS (size 1, lit) on the same sphere, glDrawArrays;
- vbo sphere: the 100k-triangle sphere from buffer objects (interleaved position + normal,
  glDrawElements with GL_UNSIGNED_INT indices), lit, Gouraud.
- many draws: ``prims`` spheres drawn as freeglut's glutSolidSphere(0.5, 24, 16) draws one
  (its client arrays, one glDrawElements(GL_TRIANGLE_STRIP) per stack: 16 draws), each
  under its own glTranslatef, glScalef (GL_NORMALIZE on) and glMaterialfv(GL_DIFFUSE), on a
  grid where they do not touch: the per-draw cost.
- textured sphere: the 100k-triangle sphere from buffer objects with texture coordinates
  (interleaved position + normal + (s, t)), a 256² RGBA checkerboard with all its mipmap
  levels (box-filtered here, uploaded level by level: the same texels on both sides),
  GL_LINEAR_MIPMAP_LINEAR / GL_LINEAR, GL_MODULATE, GL_SEPARATE_SPECULAR_COLOR (issue 18);
- fogged sphere: the vbo sphere under GL_FOG GL_EXP2 (density 0.35, grey fog colour);
- blended spheres: ``prims`` freeglut glutSolidSphere(0.5, 24, 16) (as in many draws: 16
  glDrawElements strips each), overlapping, at different depths, drawn back to front
  with GL_BLEND (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA), diffuse alpha 0.5 and the depth
  test on with the depth mask OFF (glDepthMask(GL_FALSE): the usual transparent pass),
  a glMaterialfv(GL_DIFFUSE) per sphere.

Timed per frame, on both sides: glClear(COLOR | DEPTH) + the draw + glFinish +
glReadPixels(RGBA, UNSIGNED_BYTE) (phong: Context.read_rgba, which rasterizes what is
queued). Same camera, light and material as the core rows (_scenes.setup).
"""

from __future__ import annotations

import ctypes
import dataclasses

import numpy as np
from _scenes import MATERIAL, Scene, setup, sphere

TIMED = ("phong.gl and llvmpipe alike: glClear + one draw call + glFinish + "
         "glReadPixels(RGBA8); alternating A B per frame after warm-up; median of N frames.")


KINDS = ("wireframe", "points", "vbo sphere", "many draws", "textured sphere",
         "fogged sphere", "blended spheres")


@dataclasses.dataclass(frozen=True)
class GLRow:
    kind: str  # "wireframe" | "points" | "vbo sphere" | "many draws" | "textured sphere" |
    #            "fogged sphere" | "blended spheres"
    prims: int = 100_000
    size: int = 1024

    def __post_init__(self) -> None:
        if self.kind not in KINDS:  # (a misspelt kind would otherwise draw the wireframe)
            raise ValueError(f"GLRow kind must be one of {', '.join(map(repr, KINDS))}; "
                             f"got {self.kind!r}")

    @property
    def label(self) -> str:
        if self.kind == "many draws":
            return f"gl many draws: {self.prims} spheres × 16 glDrawElements {self.size}²"
        if self.kind == "blended spheres":
            return (f"gl blended spheres: {self.prims} lit, back to front, depth mask off "
                    f"{self.size}²")
        n = f"{self.prims // 1000}k"
        if self.kind == "textured sphere":
            return (f"gl textured sphere {n} triangles, mipmapped LINEAR_MIPMAP_LINEAR, "
                    f"modulate + separate specular {self.size}²")
        if self.kind == "fogged sphere":
            return f"gl fogged sphere {n} triangles, GL_EXP2 {self.size}²"
        unit = {"wireframe": "segments", "points": "points", "vbo sphere": "triangles"}[self.kind]
        return f"gl {self.kind} {n} {unit} {self.size}²"


def default_rows() -> list[GLRow]:
    return [GLRow("wireframe"), GLRow("points"), GLRow("vbo sphere"), GLRow("many draws", 200),
            GLRow("textured sphere"), GLRow("fogged sphere"), GLRow("blended spheres", 200)]


def quick_rows(size: int = 256) -> list[GLRow]:
    return [GLRow("wireframe", 10_000, size), GLRow("points", 10_000, size),
            GLRow("vbo sphere", 10_000, size), GLRow("many draws", 50, size),
            GLRow("textured sphere", 10_000, size), GLRow("fogged sphere", 10_000, size),
            GLRow("blended spheres", 50, size)]


def _checker_levels(n: int = 256, cells: int = 16) -> list[np.ndarray]:
    """A (n, n, 4) uint8 RGBA checkerboard and its mipmap levels down to 1×1, each the 2×2
    box average of the one above (rounded), uploaded as given on both sides."""
    ij = np.indices((n, n)) // (n // cells)
    odd = (ij[0] + ij[1]) % 2
    lv = np.stack([np.where(odd, 230, 40), np.where(odd, 200, 90), np.where(odd, 60, 220),
                   np.full((n, n), 255)], -1).astype(np.uint8)
    out = [lv]
    while lv.shape[0] > 1:
        a = lv.astype(np.uint16)
        lv = ((a[0::2, 0::2] + a[1::2, 0::2] + a[0::2, 1::2] + a[1::2, 1::2] + 2) // 4
              ).astype(np.uint8)
        out.append(lv)
    return out


def _geometry(row: GLRow):
    """(interleaved position + normal (N, 6) float32, indices (M,) uint32 or None, mode
    name, count) of a row."""
    if row.kind == "many draws":   # freeglut's sphere: (N, 6) rows, one index array per stack
        from phong.gl import shapes

        sph = shapes.sphere(0.5, 24, 16, False)
        vn = np.ascontiguousarray(np.hstack([sph.vertices, sph.normals]), np.float32)
        return vn, [d.indices for d in sph.draws], "GL_TRIANGLE_STRIP", 0
    if row.kind == "points":
        mesh = sphere(2 * row.prims)
        vn = np.hstack([mesh.vertices, mesh.normals])[: row.prims]
        return np.ascontiguousarray(vn, np.float32), None, "GL_POINTS", vn.shape[0]
    if row.kind == "blended spheres":
        return _geometry(GLRow("many draws", row.prims, row.size))
    mesh = sphere(row.prims)
    vn = np.hstack([mesh.vertices, mesh.normals])
    if row.kind == "textured sphere":   # (s, t) = longitude, latitude
        v = mesh.vertices
        st = np.stack([np.arctan2(v[:, 0], v[:, 2]) / (2 * np.pi) + 0.5,
                       np.arccos(np.clip(v[:, 1], -1.0, 1.0)) / np.pi], -1)
        vn = np.hstack([vn, st])
    if row.kind in ("vbo sphere", "textured sphere", "fogged sphere"):
        idx = np.ascontiguousarray(mesh.triangles.reshape(-1), np.uint32)
        return np.ascontiguousarray(vn, np.float32), idx, "GL_TRIANGLES", idx.size
    t = mesh.triangles
    edges = np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])
    edges = np.unique(np.sort(edges, axis=1), axis=0)[: row.prims]
    lines = np.ascontiguousarray(vn[edges.reshape(-1)], np.float32)
    return lines, None, "GL_LINES", lines.shape[0]


class GLScene:
    """``row`` set up on the current context of ``GL`` (phong.gl.GL or PyOpenGL's);
    :meth:`draw` issues one frame's calls."""

    def __init__(self, GL, row: GLRow) -> None:
        self.GL, self.row = GL, row
        s = setup(Scene(row.prims, size=row.size))
        self.data, self.idx, mode, self.count = _geometry(row)
        self.mode = getattr(GL, mode)
        GL.glViewport(0, 0, row.size, row.size)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadMatrixd(np.ascontiguousarray(s.projection.T))
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        pos, col = s.light_eye[0], s.light_color[0]
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, tuple(float(v) for v in pos))
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (*map(float, col), 1.0))
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (*map(float, col), 1.0))
        GL.glEnable(GL.GL_LIGHT0)
        GL.glLoadMatrixd(np.ascontiguousarray(s.view.T))
        face = GL.GL_FRONT_AND_BACK
        GL.glMaterialfv(face, GL.GL_AMBIENT, MATERIAL["ambient"])
        GL.glMaterialfv(face, GL.GL_DIFFUSE, MATERIAL["diffuse"])
        GL.glMaterialfv(face, GL.GL_SPECULAR, MATERIAL["specular"])
        GL.glMaterialf(face, GL.GL_SHININESS, MATERIAL["shininess"])
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
        self.buffers = None
        self.texture = None
        if row.kind == "fogged sphere":
            GL.glEnable(GL.GL_FOG)
            GL.glFogi(GL.GL_FOG_MODE, GL.GL_EXP2)
            GL.glFogf(GL.GL_FOG_DENSITY, 0.35)
            GL.glFogfv(GL.GL_FOG_COLOR, (0.5, 0.5, 0.55, 1.0))
        if row.kind == "textured sphere":
            GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
            self.texture = GL.glGenTextures(1)
            GL.glBindTexture(GL.GL_TEXTURE_2D, self.texture)
            GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
            for level, img in enumerate(_checker_levels()):
                GL.glTexImage2D(GL.GL_TEXTURE_2D, level, GL.GL_RGBA, img.shape[1], img.shape[0],
                                0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
            GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER,
                               GL.GL_LINEAR_MIPMAP_LINEAR)
            GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR)
            GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
            GL.glEnable(GL.GL_TEXTURE_2D)
            GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        if row.kind == "blended spheres":
            GL.glEnable(GL.GL_BLEND)
            GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
            GL.glDepthMask(GL.GL_FALSE)
        if row.kind in ("many draws", "blended spheres"):   # client arrays, read-only
            # (as phong's GLUT shapes)
            GL.glEnable(GL.GL_NORMALIZE)   # the spheres are scaled
            self.pos = np.ascontiguousarray(self.data[:, :3])
            self.nrm = np.ascontiguousarray(self.data[:, 3:])
            for a in (self.pos, self.nrm, *self.idx):
                while isinstance(a, np.ndarray):   # and the arrays they view
                    a.flags.writeable = False
                    a = a.base
            GL.glVertexPointer(3, GL.GL_FLOAT, 0, self.pos)
            GL.glNormalPointer(GL.GL_FLOAT, 0, self.nrm)
        elif self.idx is not None:   # buffer objects
            self.buffers = GL.glGenBuffers(2)
            GL.glBindBuffer(GL.GL_ARRAY_BUFFER, self.buffers[0])
            GL.glBufferData(GL.GL_ARRAY_BUFFER, self.data.nbytes, self.data, GL.GL_STATIC_DRAW)
            stride = self.data.shape[1] * 4
            GL.glVertexPointer(3, GL.GL_FLOAT, stride, ctypes.c_void_p(0))
            GL.glNormalPointer(GL.GL_FLOAT, stride, ctypes.c_void_p(12))
            if row.kind == "textured sphere":
                GL.glTexCoordPointer(2, GL.GL_FLOAT, stride, ctypes.c_void_p(24))
            GL.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, self.buffers[1])
            GL.glBufferData(GL.GL_ELEMENT_ARRAY_BUFFER, self.idx.nbytes, self.idx,
                            GL.GL_STATIC_DRAW)
        else:                      # client arrays (kept alive by self.data)
            self.pos = np.ascontiguousarray(self.data[:, :3])
            self.nrm = np.ascontiguousarray(self.data[:, 3:])
            GL.glVertexPointer(3, GL.GL_FLOAT, 0, self.pos)
            GL.glNormalPointer(GL.GL_FLOAT, 0, self.nrm)
        GL.glClearColor(0.0, 0.0, 0.0, 1.0)
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        self.out = np.empty((row.size, row.size, 4), np.uint8)

    def draw(self) -> None:
        GL = self.GL
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        if self.row.kind == "blended spheres":
            self._blended()
        elif self.row.kind == "many draws":
            k = int(np.ceil(np.sqrt(self.row.prims)))
            step = 4.0 / k
            for i in range(self.row.prims):
                GL.glPushMatrix()
                GL.glTranslatef((i % k) * step - 2.0 + step / 2, (i // k) * step - 2.0 + step / 2,
                                0.0)
                GL.glScalef(step, step, step)   # radius step / 2: spheres apart
                GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE,
                                (0.2 + (i % 7) / 10, 0.5, 0.8, 1.0))
                for strip in self.idx:
                    GL.glDrawElements(self.mode, strip.size, GL.GL_UNSIGNED_SHORT, strip)
                GL.glPopMatrix()
        elif self.idx is not None:
            GL.glDrawElements(self.mode, self.count, GL.GL_UNSIGNED_INT, ctypes.c_void_p(0))
        else:
            GL.glDrawArrays(self.mode, 0, self.count)

    def _blended(self) -> None:
        """The spheres on a k×k grid, overlapping their neighbours (radius 0.6 steps), each
        grid cell at its own depth, drawn in decreasing distance from the eye."""
        GL = self.GL
        n = self.row.prims
        k = int(np.ceil(np.sqrt(n)))
        step = 2.0 / k
        cells = [(i % k, i // k) for i in range(n)]
        zs = [-0.8 + 1.6 * (((3 * x + 5 * y) % k) / max(k - 1, 1)) for x, y in cells]
        for i in sorted(range(n), key=lambda i: zs[i]):   # eye at +z: far (low z) first
            x, y = cells[i]
            GL.glPushMatrix()
            GL.glTranslatef(x * step - 1.0 + step / 2, y * step - 1.0 + step / 2, zs[i])
            GL.glScalef(1.2 * step, 1.2 * step, 1.2 * step)
            GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE,
                            (0.2 + (i % 7) / 10, 0.5, 0.8, 0.5))
            for strip in self.idx:
                GL.glDrawElements(self.mode, strip.size, GL.GL_UNSIGNED_SHORT, strip)
            GL.glPopMatrix()


class PhongGL:
    """The row drawn by phong.gl into its own Context."""

    def __init__(self, row: GLRow) -> None:
        from phong.gl import GL, Context

        self.ctx = Context(row.size, row.size)
        self.scene = GLScene(GL, row)

    def frame(self) -> np.ndarray:
        self.scene.draw()
        return self.ctx.read_rgba()

    def close(self) -> None:
        pass


class MesaGL:
    """The row drawn by Mesa llvmpipe (a MesaSession: EGL context + RGBA8/DEPTH24 FBO)."""

    def __init__(self, row: GLRow) -> None:
        from OpenGL import GL

        from phong.reference.mesa import MesaSession

        self.GL = GL
        self.session = MesaSession(row.size, row.size, depth_format="24")
        self.scene = GLScene(GL, row)
        err = GL.glGetError()
        if err != GL.GL_NO_ERROR:
            raise RuntimeError(f"GL error {err:#x} after setting up {row.label}")

    def frame(self) -> np.ndarray:
        GL = self.GL
        self.scene.draw()
        GL.glFinish()
        GL.glReadPixels(0, 0, self.scene.row.size, self.scene.row.size, GL.GL_RGBA,
                        GL.GL_UNSIGNED_BYTE, self.scene.out)
        return self.scene.out[::-1]

    def close(self) -> None:
        if self.session is not None:
            if self.scene.buffers is not None:
                self.GL.glDeleteBuffers(2, self.scene.buffers)
            if self.scene.texture is not None:
                self.GL.glDeleteTextures([self.scene.texture])
            self.session.close()
            self.session = None
