"""A seeded random corpus of fixed-function lighting scenes.

Each :class:`Scene` is plain data (JSON-serializable through :meth:`Scene.to_dict`)
plus :meth:`Scene.draw`, which issues the GL calls through whatever ``GL`` /
``GLU`` modules it is handed — PyOpenGL's on Mesa, phong.gl's on phong — so one
description drives both renderers with the very same calls.

:func:`generate` draws every feature of GL 2.1 lighting from the scene's own
random stream (``numpy.random.default_rng([seed, index])``):

- 1–8 lights with any indices of GL_LIGHT0..7: directional, point, spot, and
  directional-with-cone; attenuation, cutoff (0–90 or 180, exactly 90
  sometimes), exponent (0–128), colours (some > 1), homogeneous w ≠ 1, some
  parameters left at their defaults (GL_LIGHT0's white vs the others' black);
  each light set under the identity, the view, or a view × model modelview,
  some re-set between objects;
- front and back materials (or GL_FRONT_AND_BACK), shininess 0–128 with 0 and
  128 included; glMaterial between glBegin and glEnd; glColorMaterial with
  every face and mode;
- light model ambient, local viewer, two-sided, separate specular;
- GL_FLAT / GL_SMOOTH / GL_PHONG_WIN (per-pixel; Mesa runs a GLSL program);
- GL_NORMALIZE, GL_RESCALE_NORMAL, non-unit normals, non-uniform scales and
  sheared glMultMatrix;
- culling (GL_BACK / GL_FRONT / GL_FRONT_AND_BACK), glFrontFace(GL_CW);
- nested glPushMatrix / glPopMatrix, glLoadMatrix, perspective / frustum /
  ortho projections, sub-viewports, glDepthRange, GL_LESS / GL_LEQUAL;
- every triangle primitive: GL_TRIANGLES, _STRIP, _FAN, GL_QUADS, _QUAD_STRIP,
  GL_POLYGON, sent as immediate mode, glDrawArrays or glDrawElements;
- a floor that passes under and behind the eye, so it crosses the near plane;
- GLU quadrics (gluSphere, gluCylinder, gluDisk, gluPartialDisk; smooth / flat
  normals, outside / inside): Mesa's own libGLU against phong.gl.GLU;
- glLoadMatrix for the view, and an inset drawn under its own glOrtho between
  glPushMatrix / glPopMatrix of GL_PROJECTION (the projection stack);
- drawn last (so that the ops before keep their random stream): lit GL_POINTS /
  GL_LINES / GL_LINE_STRIP / GL_LINE_LOOP of widths 1–3 and sizes 1–4.5, some stippled;
  an object in glPolygonMode GL_LINE / GL_POINT / GL_FILL per face; an object cut by a
  user clip plane set under its modelview (some in GL_LINE mode);
- lit lines and points (not under GL_PHONG_WIN), from a random stream of their own so
  that the rest of a scene is as before: GLU quadrics in GLU_LINE / GLU_SILHOUETTE /
  GLU_POINT, freeglut wire spheres, cones, tori and cylinders, GLUT stroke text in
  both fonts (on Mesa the real libglut's), after those;
- last, from a stream of its own (:mod:`phong.conformance.geometry_ops`): buffer
  objects, glInterleavedArrays, glDrawRangeElements, glMultiDrawArrays, glArrayElement,
  glRect, edge flags, polygon offset, evaluators, the GLU tessellator, display lists and
  freeglut's solid shapes, all lit.

- the fragment layer (issue 18; about half the scenes, none under GL_PHONG_WIN), last
  and from a random stream of its own (``[seed, index, FRAG_STREAM]``), so every op
  before it is what the generator made before the layer existed (its ops carry
  ``"layer": "frag"``, a ``stage`` number and feature ``tags``): 1-3 stages, each a
  fragment state, what it draws, and the state reset. Lit objects with per-vertex
  texture (and fog) coordinates under a 2D texture of any base format, 8-bit or float,
  with no mipmaps, gluBuild2DMipmaps, explicit levels or GL_GENERATE_MIPMAP, every
  filter and wrap, the border colour, every environment mode and GL_COMBINE, texgen
  (object / eye linear, sphere map), the texture matrix, separate specular; fog (linear,
  exp, exp2; fragment depth or fog coordinates); blending (every factor, separate
  factors and equations, MIN / MAX, the blend colour); the alpha test; the stencil test
  (a GLUT_STENCIL scene: glClearStencil, an object that only marks the stencil, then
  functions, operations, value and write masks, separate faces); colour and depth
  masks; scissored glClear of colour / depth / stencil (under a colour mask) and
  scissored draws; logic ops (the bitwise ones on exact colours over an exactly
  cleared box); glBitmap and glutBitmapCharacter (all seven fonts) at a lit
  glRasterPos or a glWindowPos; glDrawPixels (4 formats, 8-bit / float, whole and
  fractional zooms).
  Scenes with the layer count a colour off the cleared one as drawn too (depth writes
  may be masked). Images (textures, pixel rectangles) are made at draw time from a
  stored seed (numpy's PCG64 stream); the rest is stored explicitly. Left out, each
  with its reason next to the code and in docs/GL-SEMANTICS.md §22: fog / texturing
  during glBitmap and glDrawPixels, combine scales above 1 and
  DOT3 on the lit colour.

Three Mesa bugs are steered around (:data:`MESA_BUGS`): there Mesa's own image is
wrong, so comparing says nothing about phong. Two by default through
:func:`avoid_mesa_bugs`; the third (a lit raster position) by the generator, which sets
lit raster positions under an identity modelview.

Geometry is stored explicitly (float32-representable values), so a scene does
not depend on the generator's code once made. Everything a scene draws writes
depth (the depth test is always on), which is how "drawn" is defined: depth
below the cleared 1.0.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from phong.conformance import geometry_ops

__all__ = ["Scene", "generate", "corpus", "avoid_mesa_bugs", "MESA_BUGS", "PRIMITIVES",
           "GL_PHONG_WIN"]

GL_PHONG_WIN = 0x80EA

PRIMITIVES = ("triangles", "triangle_strip", "triangle_fan", "quads", "quad_strip", "polygon")
LINE_PRIMITIVES = ("points", "lines", "line_strip", "line_loop")
_PRIM_GL = {
    "triangles": "GL_TRIANGLES", "triangle_strip": "GL_TRIANGLE_STRIP",
    "triangle_fan": "GL_TRIANGLE_FAN", "quads": "GL_QUADS", "quad_strip": "GL_QUAD_STRIP",
    "polygon": "GL_POLYGON", "points": "GL_POINTS", "lines": "GL_LINES",
    "line_strip": "GL_LINE_STRIP", "line_loop": "GL_LINE_LOOP",
}
_FACE_GL = {"front": "GL_FRONT", "back": "GL_BACK", "front_and_back": "GL_FRONT_AND_BACK"}
_CM_MODE_GL = {"ambient": "GL_AMBIENT", "diffuse": "GL_DIFFUSE", "specular": "GL_SPECULAR",
               "emission": "GL_EMISSION", "ambient_and_diffuse": "GL_AMBIENT_AND_DIFFUSE"}
_MATERIAL_PNAMES = (("ambient", "GL_AMBIENT"), ("diffuse", "GL_DIFFUSE"),
                    ("specular", "GL_SPECULAR"), ("emission", "GL_EMISSION"))


def _f32(x: Any) -> Any:
    """Round to float32-representable Python floats (nested lists kept)."""
    return np.asarray(x, np.float32).astype(np.float64).tolist()


# ---------------------------------------------------------------------------
# The description


@dataclass
class Scene:
    """One scene: plain data, drawn by :meth:`draw`.

    ``ops`` is the ordered list of what the scene does after the common setup:
    ``{"op": "light", ...}``, ``{"op": "object", ...}``, ``{"op": "material", ...}``,
    matrix ops (``push``, ``pop``, ``translate``, ``rotate``, ``scale``, ``mult``,
    ``load``), ``{"op": "shade", "model": ...}``.
    """

    seed: int
    index: int
    projection: dict[str, Any]
    view: dict[str, Any]
    light_model: dict[str, Any]
    shade_model: str                      # "flat" | "smooth" | "phong"
    normal_mode: str                      # "none" | "normalize" | "rescale"
    cull: str                             # "none" | "back" | "front" | "front_and_back"
    front_face: str                       # "ccw" | "cw"
    depth_func: str                       # "less" | "lequal"
    viewport: list[float] | None          # fractions (x, y, w, h) of the framebuffer
    depth_range: list[float] | None
    clear_color: list[float]
    color_material: dict[str, str] | None  # {"face": ..., "mode": ...}
    ops: list[dict[str, Any]] = field(default_factory=list)

    @property
    def name(self) -> str:
        return f"s{self.seed}-{self.index:04d}"

    @property
    def stencil(self) -> bool:
        """Whether the scene needs an 8-bit stencil buffer (GLUT_STENCIL)."""
        return any(op.get("stencil_buffer") for op in self.ops)

    @property
    def fragment_layer(self) -> bool:
        """Whether the scene has the fragment layer (whose ops carry ``layer: frag``)."""
        return any(op.get("layer") == "frag" for op in self.ops)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), separators=(",", ":"))

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Scene:
        return cls(**d)

    def features(self) -> list[str]:
        """Short tags of what the scene exercises (for the report)."""
        tags = [self.shade_model, f"normals:{self.normal_mode}"]
        lm = self.light_model
        tags += [k for k in ("local_viewer", "two_side", "separate_specular") if lm.get(k)]
        if self.cull != "none":
            tags.append(f"cull:{self.cull}")
        if self.front_face == "cw":
            tags.append("cw")
        if self.color_material:
            tags.append(f"color_material:{self.color_material['face']}/"
                        f"{self.color_material['mode']}")
        kinds = sorted({op["kind"] for op in self.ops if op["op"] == "light"})
        tags += [f"light:{k}" for k in kinds]
        tags.append(f"lights:{len({op['index'] for op in self.ops if op['op'] == 'light'})}")
        for op in self.ops:
            if op["op"] == "object":
                tags.append(op["prim"])
                tags.append(op["submit"])
                if op.get("floor"):
                    tags.append("near_clip_floor")
                if op.get("mid_material"):
                    tags.append("material_in_begin_end")
                if not op.get("lit", True):
                    tags.append("unlit")
        for op in self.ops:
            if op["op"] == "gl":
                tags += [c[0] if c[0] not in ("glEnable", "glDisable") else c[1]
                         for c in op["calls"]]
            if op["op"] == "quadric":
                tags.append(f"glu_{op['kind']}")
                tags.append(f"glu_normals:{op['normals']}")
                if op.get("style", "fill") != "fill":
                    tags.append(f"glu_style:{op['style']}")
            elif op["op"] == "glut":
                tags.append(op["fn"])
            elif op["op"] == "stroke":
                tags.append(f"stroke_text:{op['font']}")
            elif op["op"] == "projection_push":
                tags.append("projection_stack")
            if op.get("layer") == "frag":
                tags += op.get("tags", [])
            elif op["op"] == "load":
                tags.append("load_matrix")
        tags.append(self.projection["kind"])
        if self.viewport:
            tags.append("sub_viewport")
        if self.depth_range:
            tags.append("depth_range")
        return sorted(set(tags))

    # -- drawing ---------------------------------------------------------------

    def nudges(self) -> list[dict[str, float]]:
        """The hair-width changes under which Mesa's own image shows which pixels it
        decides by a hair beyond the viewport shifts (see :meth:`draw`): the alpha
        reference one 8-bit level up and down when the layer has an alpha test, the
        texture coordinates scaled by 1 ± 2⁻¹⁶ (a level-of-detail tie) when it has a
        texture."""
        out: list[dict[str, float]] = []
        if any(c[0] == "glAlphaFunc" and c[1] != "GL_ALWAYS" for op in self.ops
               if op.get("layer") == "frag" and op["op"] == "gl" for c in op["calls"]):
            out += [{"alpha_ref": 1.0}, {"alpha_ref": -1.0}]
        if any(op["op"] == "texture" for op in self.ops):
            out += [{"tex_scale": 1 + 2.0 ** -16}, {"tex_scale": 1 - 2.0 ** -16}]
        return out

    def draw(self, GL: Any, GLU: Any, GLUT: Any = None, *,
             on_object: Any = None, nudge: dict[str, float] | None = None) -> None:
        """Issue the scene's GL calls (the framebuffer size is read from GL_VIEWPORT).

        ``on_object(GL, k, op)``, when given, is called just before object ``k`` is drawn
        (diagnostics read the matrices there). ``nudge`` (one of :meth:`nudges`) moves
        the alpha reference by ``alpha_ref`` 8-bit levels or scales the texture
        coordinates by ``tex_scale`` (only ever asked of Mesa, to find unstable pixels).
        """
        nudge = nudge or {}
        g = GL
        vp = [int(v) for v in g.glGetIntegerv(g.GL_VIEWPORT)]
        fb_w, fb_h = vp[2], vp[3]
        if self.viewport is not None:
            fx, fy, fw, fh = self.viewport
            w, h = max(1, int(fw * fb_w)), max(1, int(fh * fb_h))
            g.glViewport(int(fx * fb_w), int(fy * fb_h), w, h)
        else:
            w, h = fb_w, fb_h
        if self.depth_range is not None:
            g.glDepthRange(*self.depth_range)
        g.glClearColor(*self.clear_color)
        g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
        g.glEnable(g.GL_DEPTH_TEST)
        g.glDepthFunc(getattr(g, f"GL_{self.depth_func.upper()}"))

        # Projection
        p = self.projection
        g.glMatrixMode(g.GL_PROJECTION)
        g.glLoadIdentity()
        if p["kind"] == "perspective":
            GLU.gluPerspective(p["fovy"], w / h * p["aspect_scale"], p["near"], p["far"])
        elif p["kind"] == "frustum":
            g.glFrustum(*p["box"])
        else:
            g.glOrtho(*p["box"])
        g.glMatrixMode(g.GL_MODELVIEW)
        g.glLoadIdentity()

        # Light model and global state
        lm = self.light_model
        if lm.get("ambient") is not None:
            g.glLightModelfv(g.GL_LIGHT_MODEL_AMBIENT, lm["ambient"])
        if lm.get("local_viewer"):
            g.glLightModeli(g.GL_LIGHT_MODEL_LOCAL_VIEWER, g.GL_TRUE)
        if lm.get("two_side"):
            g.glLightModeli(g.GL_LIGHT_MODEL_TWO_SIDE, g.GL_TRUE)
        if lm.get("separate_specular"):
            g.glLightModeli(g.GL_LIGHT_MODEL_COLOR_CONTROL, g.GL_SEPARATE_SPECULAR_COLOR)
        g.glEnable(g.GL_LIGHTING)
        if self.normal_mode == "normalize":
            g.glEnable(g.GL_NORMALIZE)
        elif self.normal_mode == "rescale":
            g.glEnable(g.GL_RESCALE_NORMAL)
        if self.cull != "none":
            g.glEnable(g.GL_CULL_FACE)
            g.glCullFace(getattr(g, f"GL_{self.cull.upper()}"))
        if self.front_face == "cw":
            g.glFrontFace(g.GL_CW)
        _shade(g, self.shade_model)
        if self.color_material:
            cm = self.color_material
            g.glColorMaterial(getattr(g, _FACE_GL[cm["face"]]), getattr(g, _CM_MODE_GL[cm["mode"]]))
            g.glEnable(g.GL_COLOR_MATERIAL)

        v = self.view
        for k, op in enumerate(self.ops):
            kind = op["op"]
            if kind == "identity":
                g.glLoadIdentity()
            elif kind == "look_at":
                GLU.gluLookAt(*v["eye"], *v["center"], *v["up"])
            elif kind == "push":
                g.glPushMatrix()
            elif kind == "pop":
                g.glPopMatrix()
            elif kind == "translate":
                g.glTranslatef(*op["v"])
            elif kind == "rotate":
                g.glRotatef(op["angle"], *op["axis"])
            elif kind == "scale":
                g.glScalef(*op["v"])
            elif kind == "mult":
                g.glMultMatrixf(op["m"])
            elif kind == "load":
                g.glLoadMatrixf(op["m"])
            elif kind == "light":
                _light(g, op)
            elif kind == "material":
                _material(g, op["faces"])
            elif kind == "shade":
                _shade(g, op["model"])
            elif kind == "object":
                if on_object is not None:
                    on_object(g, k, op)
                _object(g, op)
            elif kind == "quadric":
                _quadric(g, GLU, op)
            elif kind == "glut":
                getattr(GLUT, op["fn"])(*op["args"])
            elif kind == "stroke":
                _stroke(g, GLUT, op)
            elif kind == "geo":
                geometry_ops.draw(g, GLU, op)
            elif kind == "gl":
                for name, *args in op["calls"]:
                    if name == "glAlphaFunc" and "alpha_ref" in nudge:
                        args = [args[0], min(max(args[1] + nudge["alpha_ref"] / 255, 0.0),
                                             1.0)]
                    getattr(g, name)(*(getattr(g, a) if isinstance(a, str) else a
                                       for a in args))
            elif kind == "projection_push":
                g.glMatrixMode(g.GL_PROJECTION)
                g.glPushMatrix()
                g.glLoadIdentity()
                g.glOrtho(*op["box"])
                g.glMatrixMode(g.GL_MODELVIEW)
                g.glPushMatrix()
                g.glLoadIdentity()
            elif kind == "texture":
                _texture(g, GLU, op)
                if "tex_scale" in nudge:   # the texture matrix is the identity here
                    f = nudge["tex_scale"]
                    g.glMatrixMode(g.GL_TEXTURE)
                    g.glLoadIdentity()
                    g.glScalef(f, f, 1.0)
                    g.glMatrixMode(g.GL_MODELVIEW)
            elif kind == "scissor":
                g.glEnable(g.GL_SCISSOR_TEST)
                g.glScissor(*_window_box(op["box"], fb_w, fb_h))
            elif kind == "clear":
                _clear(g, op)
            elif kind == "raster":
                _bitmap(g, GLUT, op, fb_w, fb_h)
            elif kind == "projection_pop":
                g.glMatrixMode(g.GL_PROJECTION)
                g.glPopMatrix()
                g.glMatrixMode(g.GL_MODELVIEW)
                g.glPopMatrix()
            else:
                raise ValueError(f"unknown scene op {kind!r}")


_QUADRIC_FN = {"sphere": "gluSphere", "cylinder": "gluCylinder", "disk": "gluDisk",
               "partial_disk": "gluPartialDisk"}


def _quadric(g: Any, GLU: Any, op: dict[str, Any]) -> None:
    """A GLU quadric: Mesa's libGLU on one side, phong.gl.GLU on the other."""
    q = GLU.gluNewQuadric()
    GLU.gluQuadricNormals(q, GLU.GLU_SMOOTH if op["normals"] == "smooth" else GLU.GLU_FLAT)
    GLU.gluQuadricOrientation(q, GLU.GLU_OUTSIDE if op["orientation"] == "outside"
                              else GLU.GLU_INSIDE)
    if op.get("style", "fill") != "fill":
        GLU.gluQuadricDrawStyle(q, getattr(GLU, f"GLU_{op['style'].upper()}"))
    getattr(GLU, _QUADRIC_FN[op["kind"]])(q, *op["args"])
    GLU.gluDeleteQuadric(q)


def _stroke(g: Any, GLUT: Any, op: dict[str, Any]) -> None:
    """GLUT stroke text (freeglut's fonts; on Mesa the real libglut) under a scale."""
    g.glPushMatrix()
    g.glScalef(*op["scale"])
    g.glNormal3f(*op["normal"])
    font = getattr(GLUT, op["font"])
    if op["per_character"]:
        for c in op["text"].encode():
            GLUT.glutStrokeCharacter(font, c)
    else:
        GLUT.glutStrokeString(font, op["text"].encode())
    g.glPopMatrix()


def _shade(g: Any, model: str) -> None:
    if model == "phong":
        g.glShadeModel(GL_PHONG_WIN)
    else:
        g.glShadeModel(g.GL_FLAT if model == "flat" else g.GL_SMOOTH)


def _light(g: Any, op: dict[str, Any]) -> None:
    light = g.GL_LIGHT0 + op["index"]
    if op.get("enable", True):
        g.glEnable(light)
    for key, pname in (("ambient", "GL_AMBIENT"), ("diffuse", "GL_DIFFUSE"),
                       ("specular", "GL_SPECULAR"), ("position", "GL_POSITION"),
                       ("spot_direction", "GL_SPOT_DIRECTION")):
        if op.get(key) is not None:
            g.glLightfv(light, getattr(g, pname), op[key])
    for key, pname in (("spot_exponent", "GL_SPOT_EXPONENT"), ("spot_cutoff", "GL_SPOT_CUTOFF"),
                       ("k0", "GL_CONSTANT_ATTENUATION"), ("k1", "GL_LINEAR_ATTENUATION"),
                       ("k2", "GL_QUADRATIC_ATTENUATION")):
        if op.get(key) is not None:
            g.glLightf(light, getattr(g, pname), op[key])


def _material(g: Any, faces: dict[str, dict[str, Any]]) -> None:
    for face, mat in faces.items():
        f = getattr(g, _FACE_GL[face])
        for key, pname in _MATERIAL_PNAMES:
            if mat.get(key) is not None:
                g.glMaterialfv(f, getattr(g, pname), mat[key])
        if mat.get("shininess") is not None:
            g.glMaterialf(f, g.GL_SHININESS, mat["shininess"])


def _object(g: Any, op: dict[str, Any]) -> None:
    mode = getattr(g, _PRIM_GL[op["prim"]])
    pos = op["positions"]
    nrm = op["normals"]
    col = op.get("colors")
    lit = op.get("lit", True)
    tc = op.get("texcoords")
    fc = op.get("fogcoords")
    if not lit:
        g.glDisable(g.GL_LIGHTING)
    submit = op["submit"]
    if submit == "immediate":
        mid = op.get("mid_material")
        for run in op["runs"]:
            g.glBegin(mode)
            for k, i in enumerate(run):
                if mid is not None and k == mid["at"]:
                    _material(g, mid["faces"])
                if col is not None:
                    g.glColor4f(*col[i])
                if tc is not None:
                    g.glTexCoord2f(*tc[i])
                if fc is not None:
                    g.glFogCoordf(fc[i])
                g.glNormal3f(*nrm[i])
                g.glVertex3f(*pos[i])
            g.glEnd()
    else:
        vertices = np.asarray(pos, np.float32)
        normals = np.asarray(nrm, np.float32)
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glEnableClientState(g.GL_NORMAL_ARRAY)
        g.glVertexPointer(3, g.GL_FLOAT, 0, vertices)
        g.glNormalPointer(g.GL_FLOAT, 0, normals)
        colors = None
        if col is not None:
            colors = np.asarray(col, np.float32)
            g.glEnableClientState(g.GL_COLOR_ARRAY)
            g.glColorPointer(4, g.GL_FLOAT, 0, colors)
        texcoords = fogcoords = None
        if tc is not None:
            texcoords = np.asarray(tc, np.float32)
            g.glEnableClientState(g.GL_TEXTURE_COORD_ARRAY)
            g.glTexCoordPointer(2, g.GL_FLOAT, 0, texcoords)
        if fc is not None:
            fogcoords = np.asarray(fc, np.float32)
            g.glEnableClientState(g.GL_FOG_COORD_ARRAY)
            g.glFogCoordPointer(g.GL_FLOAT, 0, fogcoords)
        for run in op["runs"]:
            if submit == "arrays":
                g.glDrawArrays(mode, run[0], len(run))
            else:
                idx = np.asarray(run, np.uint32)
                g.glDrawElements(mode, len(idx), g.GL_UNSIGNED_INT, idx)
        g.glDisableClientState(g.GL_VERTEX_ARRAY)
        g.glDisableClientState(g.GL_NORMAL_ARRAY)
        if colors is not None:
            g.glDisableClientState(g.GL_COLOR_ARRAY)
        if texcoords is not None:
            g.glDisableClientState(g.GL_TEXTURE_COORD_ARRAY)
        if fogcoords is not None:
            g.glDisableClientState(g.GL_FOG_COORD_ARRAY)
    if not lit:
        g.glEnable(g.GL_LIGHTING)


# ---------------------------------------------------------------------------
# Geometry: vertex streams in submission order for each primitive type.
# Every builder returns (positions (N,3), normals (N,3), runs: list of index lists).


def _unit(v: np.ndarray) -> np.ndarray:
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return v / np.where(n > 0, n, 1.0)


def _wavy_grid(rng: np.random.Generator, nu: int, nv: int, size: float):
    """A height field z = f(x, y) on [-size, size]²: positions, analytic normals."""
    a, b = rng.uniform(0.5, 2.5, 2)
    amp = rng.uniform(0.0, 0.35) * size
    x = np.linspace(-size, size, nu + 1)
    y = np.linspace(-size, size, nv + 1)
    X, Y = np.meshgrid(x, y, indexing="ij")
    Z = amp * np.sin(a * X / size * 2) * np.cos(b * Y / size * 2)
    dzdx = amp * a * 2 / size * np.cos(a * X / size * 2) * np.cos(b * Y / size * 2)
    dzdy = -amp * b * 2 / size * np.sin(a * X / size * 2) * np.sin(b * Y / size * 2)
    P = np.stack([X, Y, Z], -1)
    N = _unit(np.stack([-dzdx, -dzdy, np.ones_like(Z)], -1))
    return P, N


def _geom_triangles(rng: np.random.Generator):
    if rng.random() < 0.5:
        # a closed blob: UV sphere with bumps, triangle list
        nu, nv = int(rng.integers(6, 14)), int(rng.integers(4, 9))
        th = np.linspace(0, 2 * np.pi, nu + 1)
        ph = np.linspace(0.15, np.pi - 0.15, nv + 1)
        T, PH = np.meshgrid(th, ph, indexing="ij")
        N = np.stack([np.sin(PH) * np.cos(T), np.sin(PH) * np.sin(T), np.cos(PH)], -1)
        r = 1.0 + 0.15 * np.sin(3 * T) * np.sin(2 * PH) * rng.uniform(0, 1)
        P = N * r[..., None]
        P, N = P.reshape(-1, 3), N.reshape(-1, 3)
        idx = np.arange((nu + 1) * (nv + 1)).reshape(nu + 1, nv + 1)
        tris = []
        for i in range(nu):
            for j in range(nv):
                a, b, c, d = idx[i, j], idx[i + 1, j], idx[i + 1, j + 1], idx[i, j + 1]
                tris += [a, b, c, a, c, d]
        return P, N, [tris]
    # a soup of separate triangles with random normals
    k = int(rng.integers(4, 16))
    centres = rng.uniform(-0.9, 0.9, (k, 1, 3))
    P = (centres + rng.uniform(-0.5, 0.5, (k, 3, 3))).reshape(-1, 3)
    N = _unit(rng.normal(size=(k * 3, 3)) + np.array([0, 0, 1.5]))
    return P, N, [list(range(3 * k))]


def _geom_triangle_strip(rng: np.random.Generator):
    nu, nv = int(rng.integers(3, 9)), int(rng.integers(1, 5))
    P, N = _wavy_grid(rng, nu, nv, 1.0)
    idx = np.arange((nu + 1) * (nv + 1)).reshape(nu + 1, nv + 1)
    runs = []
    for j in range(nv):
        run = []
        for i in range(nu + 1):
            run += [int(idx[i, j + 1]), int(idx[i, j])]
        runs.append(run)
    return P.reshape(-1, 3), N.reshape(-1, 3), runs


def _geom_triangle_fan(rng: np.random.Generator):
    n = int(rng.integers(4, 14))
    height = rng.uniform(-0.8, 0.8)
    ang = np.linspace(0, 2 * np.pi, n + 1)  # closed ring (first == last)
    ring = np.stack([np.cos(ang), np.sin(ang), np.zeros_like(ang)], -1)
    P = np.vstack([[0, 0, height], ring])
    # cone normals ∝ (h cos θ, h sin θ, 1), i.e. (cos θ, sin θ, 1/h), |h| kept >= 0.2
    up = (1.0 if height >= 0 else -1.0) / max(abs(height), 0.2)
    Nr = _unit(ring + np.array([0.0, 0.0, up]))
    N = np.vstack([[0, 0, 1], Nr])
    return P, N, [list(range(n + 2))]


def _geom_quads(rng: np.random.Generator):
    nu, nv = int(rng.integers(2, 8)), int(rng.integers(2, 8))
    P, N = _wavy_grid(rng, nu, nv, 1.0)
    idx = np.arange((nu + 1) * (nv + 1)).reshape(nu + 1, nv + 1)
    run = []
    for i in range(nu):
        for j in range(nv):
            run += [int(idx[i, j]), int(idx[i + 1, j]), int(idx[i + 1, j + 1]), int(idx[i, j + 1])]
    return P.reshape(-1, 3), N.reshape(-1, 3), [run]


def _geom_quad_strip(rng: np.random.Generator):
    n = int(rng.integers(4, 16))
    arc = rng.uniform(np.pi, 2 * np.pi)
    ang = np.linspace(0, arc, n + 1)
    r, hgt = rng.uniform(0.5, 1.0), rng.uniform(0.5, 1.5)
    ring = np.stack([np.cos(ang), np.sin(ang), np.zeros_like(ang)], -1)
    P, N, run = [], [], []
    for k in range(n + 1):
        P += [ring[k] * r + [0, 0, hgt / 2], ring[k] * r - [0, 0, hgt / 2]]
        N += [ring[k], ring[k]]
        run += [2 * k, 2 * k + 1]
    return np.array(P), np.array(N), [run]


def _geom_polygon(rng: np.random.Generator):
    n = int(rng.integers(3, 13))
    ang = np.sort(rng.uniform(0, 2 * np.pi, n)) if rng.random() < 0.5 else \
        np.linspace(0, 2 * np.pi, n, endpoint=False)
    # keep it convex: points on an ellipse in angular order
    ax, ay = rng.uniform(0.5, 1.2, 2)
    P = np.stack([ax * np.cos(ang), ay * np.sin(ang), np.zeros(n)], -1)
    # tilt the per-vertex normals outward so Gouraud varies across the polygon
    tilt = rng.uniform(0.0, 1.0)
    N = _unit(np.array([0, 0, 1.0]) + tilt * P)
    return P, N, [list(range(n))]


_BUILDERS = {
    "triangles": _geom_triangles, "triangle_strip": _geom_triangle_strip,
    "triangle_fan": _geom_triangle_fan, "quads": _geom_quads, "quad_strip": _geom_quad_strip,
    "polygon": _geom_polygon,
}


def _floor(rng: np.random.Generator, eye: np.ndarray):
    """A large GL_QUADS grid at y = -0.8..-1.4 extending under and behind the eye."""
    ext = max(6.0, float(np.linalg.norm(eye)) * 2.5)
    n = int(rng.integers(4, 9))
    y = rng.uniform(-1.4, -0.8)
    xs = np.linspace(-ext, ext, n + 1)
    X, Z = np.meshgrid(xs, xs, indexing="ij")
    P = np.stack([X, np.full_like(X, y), Z], -1).reshape(-1, 3)
    N = np.tile([0.0, 1.0, 0.0], (len(P), 1))
    N = _unit(N + rng.normal(scale=0.15, size=N.shape))
    idx = np.arange((n + 1) ** 2).reshape(n + 1, n + 1)
    run = []
    for i in range(n):
        for j in range(n):
            # counter-clockwise seen from above (+y)
            run += [int(idx[i, j]), int(idx[i, j + 1]), int(idx[i + 1, j + 1]), int(idx[i + 1, j])]
    return P, N, [run]


# ---------------------------------------------------------------------------
# Random parameters


def _colour(rng: np.random.Generator, lo: float = 0.0, hi: float = 1.0,
            alpha: float | None = 1.0) -> list[float]:
    c = rng.uniform(lo, hi, 3).tolist()
    a = float(rng.uniform(0.3, 1.0)) if alpha is None else alpha
    return _f32(c + [a])


def _material_params(rng: np.random.Generator) -> dict[str, Any]:
    m: dict[str, Any] = {}
    if rng.random() < 0.85:
        m["ambient"] = _colour(rng, 0.0, 0.8)
    if rng.random() < 0.9:
        m["diffuse"] = _colour(rng, 0.0, 1.0, alpha=None)
    if rng.random() < 0.8:
        m["specular"] = _colour(rng, 0.0, 1.0)
    if rng.random() < 0.25:
        m["emission"] = _colour(rng, 0.0, 0.3)
    u = rng.random()
    if u < 0.1:
        m["shininess"] = 0.0
    elif u < 0.15:
        m["shininess"] = 128.0
    elif u < 0.9:
        m["shininess"] = _f32(rng.uniform(1.0, 100.0) if rng.random() < 0.5
                              else rng.uniform(1.0, 20.0))
    return m


def _light_params(rng: np.random.Generator, index: int, centre: np.ndarray,
                  gain: float = 1.0) -> dict[str, Any]:
    kind = str(rng.choice(["directional", "point", "spot", "directional_spot"],
                          p=[0.3, 0.3, 0.3, 0.1]))
    op: dict[str, Any] = {"op": "light", "index": int(index), "kind": kind}
    # ambient mostly dim, diffuse/specular sometimes above 1 (clamping), some defaults kept
    if rng.random() < 0.7:
        op["ambient"] = _colour(rng, 0.0, 0.3)
    if rng.random() < 0.85 or index != 0:
        op["diffuse"] = _colour(rng, 0.0, (1.3 if rng.random() < 0.2 else 1.0) * gain)
    if rng.random() < 0.8 or index != 0:
        op["specular"] = _colour(rng, 0.0, gain)
    direction = _unit(rng.normal(size=3) + np.array([0.3, 0.6, 1.0]))
    if kind.startswith("directional"):
        w = 0.0
        xyz = direction * rng.uniform(0.5, 3.0)     # directions need not be unit
    else:
        w = float(rng.choice([1.0, 1.0, 1.0, 2.0, 0.5]))
        xyz = (centre + direction * rng.uniform(1.5, 5.0)) * w
    op["position"] = _f32(list(xyz) + [w])
    if kind in ("spot", "directional_spot"):
        to_centre = (centre - xyz / (w if w else 1.0)) if w else -direction
        jitter = rng.normal(scale=0.25, size=3)
        op["spot_direction"] = _f32(_unit(to_centre) + jitter) if rng.random() < 0.9 else None
        u = rng.random()
        op["spot_cutoff"] = 90.0 if u < 0.1 else _f32(rng.uniform(5.0, 89.0))
        op["spot_exponent"] = _f32(0.0 if rng.random() < 0.3 else rng.uniform(0.0, 128.0)
                                   if rng.random() < 0.3 else rng.uniform(0.0, 20.0))
    if w != 0.0 and rng.random() < 0.7:
        op["k0"] = _f32(rng.uniform(0.3, 1.5))
        op["k1"] = _f32(rng.uniform(0.0, 0.5) if rng.random() < 0.7 else 0.0)
        op["k2"] = _f32(rng.uniform(0.0, 0.3) if rng.random() < 0.7 else 0.0)
    return op


def _look_at_matrix(eye: np.ndarray, centre: np.ndarray, up: np.ndarray) -> list[float]:
    """gluLookAt's matrix (column-major, for glLoadMatrixf)."""
    f = _unit(np.asarray(centre, float) - np.asarray(eye, float))
    side = _unit(np.cross(f, up))
    u = np.cross(side, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = side, u, -f
    m[:3, 3] = -m[:3, :3] @ np.asarray(eye, float)
    return _f32(m.T.ravel())


def _quadric_op(rng: np.random.Generator) -> dict[str, Any]:
    kind = str(rng.choice(list(_QUADRIC_FN)))
    slices = int(rng.integers(3, 24))
    if kind == "sphere":
        args = [_f32(rng.uniform(0.3, 1.0)), slices, int(rng.integers(2, 16))]
    elif kind == "cylinder":
        args = [_f32(rng.uniform(0.0, 0.8)), _f32(rng.uniform(0.0, 0.8)),
                _f32(rng.uniform(0.3, 1.5)), slices, int(rng.integers(1, 6))]
    else:
        inner = float(rng.uniform(0.0, 0.5)) if rng.random() < 0.6 else 0.0
        args = [_f32(inner), _f32(inner + rng.uniform(0.3, 1.0)), slices,
                int(rng.integers(1, 5))]
        if kind == "partial_disk":
            args += [_f32(rng.uniform(-180, 180)), _f32(rng.uniform(-360, 360))]
    return {"op": "quadric", "kind": kind, "args": args,
            "normals": str(rng.choice(["smooth", "flat"])),
            "orientation": str(rng.choice(["outside", "outside", "inside"]))}


_WIRE_SHAPES = ("glutWireSphere", "glutWireCone", "glutWireTorus", "glutWireCylinder")
_STROKE_TEXT = "AMWXgjq{}@#%&0123456789 abcxyz"


def _lines_ops(rng: np.random.Generator, normal_mode: str) -> list[dict[str, Any]]:
    """Lit lines and points from the shapes work, drawn from their own random stream:
    a GLU quadric in GLU_LINE / GLU_SILHOUETTE / GLU_POINT, a freeglut wire shape (those
    whose edges are drawn once), GLUT stroke text."""
    ops: list[dict[str, Any]] = []
    if rng.random() < 0.2:
        q = _quadric_op(rng)
        q["style"] = str(rng.choice(["line", "silhouette", "point"]))
        if q["style"] != "line" and q["kind"] in ("sphere", "cylinder"):
            q["normals"] = "smooth"  # libGLU's GLU_FLAT normals are undefined there
        ops += [{"op": "push"}, *_transform_ops(rng, normal_mode), q, {"op": "pop"}]
    if rng.random() < 0.2:
        fn = str(rng.choice(_WIRE_SHAPES))
        r = _f32(rng.uniform(0.3, 0.9))
        n, m = int(rng.integers(3, 20)), int(rng.integers(1, 10))
        args = {"glutWireSphere": [r, n, m + 1], "glutWireTorus": [_f32(r / 3), r, n, m + 2]}
        ops += [{"op": "push"}, *_transform_ops(rng, normal_mode),
                {"op": "glut", "fn": fn, "args": args.get(fn, [r, _f32(2 * r), n, m])},
                {"op": "pop"}]
    if rng.random() < 0.15:
        k = int(rng.integers(3, 12))
        text = "".join(rng.choice(list(_STROKE_TEXT), k).tolist())
        sc = rng.uniform(0.002, 0.006)
        ops += [{"op": "push"}, *_transform_ops(rng, normal_mode),
                {"op": "translate", "v": _f32([-0.8, -0.2, 0.0])},
                {"op": "stroke", "font": str(rng.choice(["GLUT_STROKE_ROMAN",
                                                         "GLUT_STROKE_MONO_ROMAN"])),
                 "text": text, "per_character": bool(rng.random() < 0.5),
                 "scale": _f32([sc, sc, sc]), "normal": _f32(_unit(rng.normal(size=3)))},
                {"op": "pop"}]
    return ops


def _random_matrix(rng: np.random.Generator) -> list[float]:
    """A well-conditioned affine matrix with shear / non-uniform scale, column-major."""
    a = np.eye(3) + rng.uniform(-0.35, 0.35, (3, 3))
    m = np.eye(4)
    m[:3, :3] = a
    m[:3, 3] = rng.uniform(-0.5, 0.5, 3)
    return _f32(m.T.ravel())


def _transform_ops(rng: np.random.Generator, normal_mode: str) -> list[dict[str, Any]]:
    ops: list[dict[str, Any]] = [{"op": "translate", "v": _f32(rng.uniform(-0.7, 0.7, 3))}]
    for _ in range(int(rng.integers(1, 4))):
        u = rng.random()
        if u < 0.55:
            ops.append({"op": "rotate", "angle": _f32(rng.uniform(-180, 180)),
                        "axis": _f32(rng.normal(size=3))})
        elif u < 0.85 or normal_mode == "rescale":
            s = rng.uniform(0.4, 1.3)
            if normal_mode == "rescale" or rng.random() < 0.5:
                ops.append({"op": "scale", "v": _f32([s, s, s])})
            else:
                ops.append({"op": "scale", "v": _f32(rng.uniform(0.4, 1.3, 3))})
        else:
            ops.append({"op": "mult", "m": _random_matrix(rng)})
    return ops


def _object_op(rng: np.random.Generator, prim: str, normal_mode: str, shade: str,
               colours: bool, geometry: tuple | None = None) -> dict[str, Any]:
    P, N, runs = geometry if geometry is not None else _BUILDERS[prim](rng)
    P = np.asarray(P, float)
    N = np.asarray(N, float)
    if normal_mode == "normalize" or rng.random() < 0.15:
        # non-unit normals: fixed function lights them as given unless GL_NORMALIZE
        N = N * rng.uniform(0.3, 2.0, (len(N), 1))
    op: dict[str, Any] = {
        "op": "object", "prim": prim,
        "positions": _f32(P), "normals": _f32(N),
        "runs": [[int(i) for i in r] for r in runs],
        "submit": "immediate", "lit": True,
    }
    # arrays need contiguous runs for glDrawArrays; index runs always work for elements
    u = rng.random()
    if u < 0.25:
        op["submit"] = "elements"
    elif u < 0.4 and all(r == list(range(r[0], r[0] + len(r))) for r in op["runs"]):
        op["submit"] = "arrays"
    if colours:
        op["colors"] = _f32(np.concatenate(
            [rng.uniform(0, 1, (len(P), 3)), rng.uniform(0.4, 1.0, (len(P), 1))], 1))
    if rng.random() < 0.05:
        op["lit"] = False
        if "colors" not in op:
            op["colors"] = _f32(rng.uniform(0, 1, (len(P), 4)))
    if op["submit"] == "immediate" and shade != "phong" and rng.random() < 0.12:
        total = len(op["runs"][0])
        if total > 2:
            op["mid_material"] = {"at": int(rng.integers(1, total)),
                                  "faces": {str(rng.choice(["front", "front_and_back"])):
                                            _material_params(rng)}}
    return op


def _line_ops(rng: np.random.Generator, normal_mode: str, shade: str, colours: bool,
              centre: np.ndarray) -> list[dict[str, Any]]:
    """Points and lines (any width / size, some stippled or smooth), an object drawn in
    polygon mode GL_LINE / GL_POINT, or one cut by a user clip plane (GL 2.1 §2.12,
    §3.4-§3.6), lit like the rest, between glPushMatrix and glPopMatrix."""
    ops: list[dict[str, Any]] = [{"op": "push"}]
    ops += _transform_ops(rng, normal_mode)
    width = float(rng.choice([1.0, 1.0, 2.0, 3.0, 2.5]))
    size = float(rng.choice([1.0, 2.0, 3.0, 4.5]))
    before: list[list[Any]] = [["glLineWidth", width], ["glPointSize", size]]
    after: list[list[Any]] = [["glLineWidth", 1.0], ["glPointSize", 1.0]]
    u = rng.random()
    if u < 0.45:
        prim = str(rng.choice(LINE_PRIMITIVES))
        n = int(rng.integers(6, 40))
        P = centre + rng.uniform(-1.3, 1.3, (n, 3))
        N = rng.normal(size=(n, 3))
        if rng.random() < 0.2:
            before += [["glEnable", "GL_LINE_STIPPLE"],
                       ["glLineStipple", int(rng.integers(1, 4)), int(rng.integers(1, 0xFFFF))]]
            after.append(["glDisable", "GL_LINE_STIPPLE"])
        obj = _object_op(rng, prim, normal_mode, shade, colours,
                         geometry=(P, _unit(N), [list(range(n))]))
        # Mesa splits a line loop at a glMaterial between glBegin and glEnd and leaves
        # segments out (docs/GL-SEMANTICS.md §13): not part of the comparison
        obj.pop("mid_material", None)
    elif u < 0.8:
        prim = str(rng.choice(PRIMITIVES))
        modes = ["GL_LINE", "GL_POINT", "GL_FILL"]
        front, back = (str(m) for m in rng.choice(modes, 2, p=[0.5, 0.3, 0.2]))
        before += [["glPolygonMode", "GL_FRONT", front], ["glPolygonMode", "GL_BACK", back]]
        after.append(["glPolygonMode", "GL_FRONT_AND_BACK", "GL_FILL"])
        obj = _object_op(rng, prim, normal_mode, shade, colours)
    else:
        prim = str(rng.choice(PRIMITIVES))
        plane = f"GL_CLIP_PLANE{int(rng.integers(0, 6))}"
        eq = _f32([*rng.normal(size=3), rng.uniform(-0.3, 0.3)])
        before += [["glClipPlane", plane, eq], ["glEnable", plane]]
        after.append(["glDisable", plane])
        if rng.random() < 0.4:
            before.append(["glPolygonMode", "GL_FRONT_AND_BACK", "GL_LINE"])
            after.append(["glPolygonMode", "GL_FRONT_AND_BACK", "GL_FILL"])
        obj = _object_op(rng, prim, normal_mode, shade, colours)
    ops += [{"op": "gl", "calls": before}, obj, {"op": "gl", "calls": after}, {"op": "pop"}]
    return ops


def _attenuated_or_spot(op: dict[str, Any]) -> bool:
    cutoff = op.get("spot_cutoff")
    if cutoff is not None and cutoff != 180.0:
        return True
    if op["position"][3] == 0.0:
        return False
    k = tuple(op.get(key) for key in ("k0", "k1", "k2"))
    return any(v is not None and v != d for v, d in zip(k, (1.0, 0.0, 0.0), strict=True))


def avoid_mesa_bugs(scene: Scene) -> Scene:
    """Steer clear of two Mesa 22.3.6 fixed-function bugs (see MESA_BUGS); in place.

    - per-vertex back materials under two-sided lighting: glColorMaterial(GL_BACK, ...)
      becomes GL_FRONT_AND_BACK (the back face still tracks the colour) and no
      glMaterial is issued between glBegin and glEnd;
    - shininess 0 on every material side in use with an attenuated or spot light:
      in a scene with such a light, every shininess 0 becomes 0.5 and both faces
      start at shininess 0.5 instead of GL's default 0.
    """
    if scene.light_model.get("two_side"):
        if scene.color_material and scene.color_material["face"] == "back":
            scene.color_material = dict(scene.color_material, face="front_and_back")
        for op in scene.ops:
            if op["op"] == "object" and op.get("mid_material") is not None:
                op["mid_material"] = None
    if any(op["op"] == "light" and _attenuated_or_spot(op) for op in scene.ops):
        for op in scene.ops:
            faces = []
            if op["op"] == "material":
                faces = list(op["faces"].values())
            elif op["op"] == "object" and op.get("mid_material"):
                faces = list(op["mid_material"]["faces"].values())
            for mat in faces:
                if mat.get("shininess") == 0.0:
                    mat["shininess"] = 0.5
        guard = {"op": "material", "why": "avoid_mesa_bugs",
                 "faces": {"front_and_back": {"shininess": 0.5}}}
        if scene.ops and scene.ops[0].get("why") == "avoid_mesa_bugs":
            scene.ops[0] = guard
        else:
            scene.ops.insert(0, guard)
    return scene


#: Mesa 22.3.6 fixed-function bugs the corpus avoids (measured; tests pin them in
#: tests/conformance/test_mesa_reference.py so a Mesa upgrade that fixes them shows).
MESA_BUGS = {
    "back_material_per_vertex": "under GL_LIGHT_MODEL_TWO_SIDE, back-material values that "
    "arrive per vertex reach the back faces with only their red component right: "
    "glColorMaterial(GL_BACK, GL_DIFFUSE | GL_AMBIENT | GL_SPECULAR | GL_AMBIENT_AND_DIFFUSE) "
    "(colour (0.1,0.2,0.3,0.4) tracked as diffuse gives (26,255,255,102)), glMaterial(GL_BACK, "
    "...) between glBegin and glEnd (G, B -> 255), and glMaterial(GL_FRONT, GL_AMBIENT) "
    "between glBegin and glEnd while GL_COLOR_MATERIAL tracks GL_FRONT_AND_BACK diffuse "
    "(back faces: G, B -> 0)",
    "shininess_zero_attenuated": "shininess 0 on every material side in use, light positional "
    "with attenuation != (1,0,0) or with a spot cutoff != 180: the specular factor is "
    "(n·L)^(n·L) instead of 1",
    "raster_pos_object_space": "glRasterPos under GL_LIGHTING with a positional light or a "
    "local viewer: Mesa's shade_rastpos (main/rastpos.c, which st_RasterPos calls for fixed "
    "function) takes the object coordinates as the eye position while the lights are in eye "
    "space, so the raster colour is lit at the wrong point unless the modelview is the "
    "identity (the corpus sets lit raster positions under an identity modelview)",
}


def generate(seed: int, index: int, *, mesa_bugs: bool = False) -> Scene:
    """Scene ``index`` of the corpus with seed ``seed`` (deterministic).

    ``mesa_bugs=True`` keeps the combinations of :data:`MESA_BUGS` (where Mesa's image
    is wrong, so a comparison says nothing about phong).
    """
    scene = _generate(seed, index)
    return scene if mesa_bugs else avoid_mesa_bugs(scene)


def _generate(seed: int, index: int) -> Scene:
    rng = np.random.default_rng([int(seed), int(index)])

    # Camera
    u = rng.random()
    near = float(rng.uniform(0.5, 2.0))
    if u < 0.7:
        projection = {"kind": "perspective", "fovy": _f32(rng.uniform(30, 70)),
                      "aspect_scale": _f32(rng.uniform(0.8, 1.25) if rng.random() < 0.2 else 1.0),
                      "near": _f32(near), "far": _f32(rng.uniform(15, 40))}
    elif u < 0.85:
        half = near * math.tan(math.radians(rng.uniform(15, 35)))
        l, r = -half * rng.uniform(0.6, 1.4), half * rng.uniform(0.6, 1.4)
        b, t = -half * rng.uniform(0.6, 1.4), half * rng.uniform(0.6, 1.4)
        projection = {"kind": "frustum", "box": _f32([l, r, b, t, near, rng.uniform(15, 40)])}
    else:
        half = rng.uniform(1.8, 3.0)
        projection = {"kind": "ortho",
                      "box": _f32([-half, half, -half, half, rng.uniform(-1.0, 1.0),
                                   rng.uniform(12, 30)])}
    dist = rng.uniform(3.0, 5.0)
    eye = _unit(rng.normal(size=3) + np.array([0, 0.5, 1.2])) * dist
    centre = rng.uniform(-0.3, 0.3, 3)
    up = _unit(np.array([0, 1.0, 0]) + rng.normal(scale=0.2, size=3))
    view = {"eye": _f32(eye), "center": _f32(centre), "up": _f32(up)}

    light_model: dict[str, Any] = {
        "ambient": _colour(rng, 0.0, 0.4) if rng.random() < 0.6 else None,
        "local_viewer": bool(rng.random() < 0.5),
        "two_side": bool(rng.random() < 0.4),
        "separate_specular": bool(rng.random() < 0.4),
    }
    shade = str(rng.choice(["flat", "smooth", "phong"], p=[0.3, 0.55, 0.15]))
    normal_mode = str(rng.choice(["none", "normalize", "rescale"], p=[0.4, 0.4, 0.2]))
    cull = str(rng.choice(["none", "back", "front", "front_and_back"], p=[0.6, 0.25, 0.12, 0.03]))
    front_face = "cw" if rng.random() < 0.25 else "ccw"
    depth_func = "lequal" if rng.random() < 0.3 else "less"
    viewport = _f32([rng.uniform(0, 0.2), rng.uniform(0, 0.2), rng.uniform(0.6, 0.8),
                     rng.uniform(0.6, 0.8)]) if rng.random() < 0.1 else None
    depth_range = _f32(sorted(rng.uniform(0, 1, 2))) if rng.random() < 0.1 else None
    clear_color = _f32([*rng.uniform(0, 0.2, 3), 0.0])
    color_material = None
    if rng.random() < 0.25:
        color_material = {"face": str(rng.choice(["front", "back", "front_and_back"])),
                          "mode": str(rng.choice(list(_CM_MODE_GL)))}

    # Lights: 1..8 distinct indices, each set under one of three modelviews.
    n_lights = int(rng.integers(1, 9))
    indices = sorted(rng.choice(8, n_lights, replace=False).tolist())
    gain = min(1.0, 2.5 / n_lights)  # keep most pixels off the clamp, where errors show
    lights = [_light_params(rng, i, centre, gain) for i in indices]
    spaces = [str(rng.choice(["eye", "world", "model"], p=[0.3, 0.5, 0.2])) for _ in lights]

    ops: list[dict[str, Any]] = []
    for light, space in zip(lights, spaces, strict=True):
        if space == "eye":
            light["space"] = "eye"
            ops.append(light)
    if rng.random() < 0.1:
        ops.append({"op": "load", "m": _look_at_matrix(eye, centre, up)})
    else:
        ops.append({"op": "look_at"})
    for light, space in zip(lights, spaces, strict=True):
        if space == "world":
            light["space"] = "world"
            ops.append(light)
        elif space == "model":
            light["space"] = "model"
            ops.append({"op": "push"})
            ops += _transform_ops(rng, "none")
            ops.append(light)
            ops.append({"op": "pop"})

    # Materials: front and back separately, or both at once
    faces: dict[str, Any]
    if light_model["two_side"] or rng.random() < 0.3:
        faces = {"front": _material_params(rng), "back": _material_params(rng)}
    else:
        faces = {str(rng.choice(["front", "front_and_back"])): _material_params(rng)}
    ops.append({"op": "material", "faces": faces})

    # Objects
    n_objects = int(rng.integers(1, 4))
    prims = rng.choice(PRIMITIVES, n_objects).tolist()
    depth = 0
    for k, prim in enumerate(prims):
        if k > 0 and rng.random() < 0.4:
            ops.append({"op": "material", "faces": {
                str(rng.choice(["front", "back", "front_and_back"])): _material_params(rng)}})
        if k > 0 and rng.random() < 0.15:
            # re-set an already-enabled light between objects, under the current modelview
            moved = dict(lights[int(rng.integers(len(lights)))])
            moved["position"] = _light_params(rng, moved["index"], centre)["position"]
            moved["space"] = "between_objects"
            ops.append(moved)
        if k > 0 and rng.random() < 0.1 and shade != "phong":
            ops.append({"op": "shade", "model": str(rng.choice(["flat", "smooth"]))})
        nested = depth > 0 and rng.random() < 0.5
        if not nested:
            while depth > 0:
                ops.append({"op": "pop"})
                depth -= 1
        ops.append({"op": "push"})
        depth += 1
        ops += _transform_ops(rng, normal_mode)
        ops.append(_object_op(rng, prim, normal_mode, shade, color_material is not None))
    while depth > 0:
        ops.append({"op": "pop"})
        depth -= 1
    if rng.random() < 0.3:
        ops.append({"op": "push"})
        ops += _transform_ops(rng, normal_mode)
        ops.append(_quadric_op(rng))
        ops.append({"op": "pop"})
    if rng.random() < 0.1:
        # an inset drawn under its own projection: the GL_PROJECTION stack
        half = float(rng.uniform(2.0, 4.0))
        ops.append({"op": "projection_push", "box": _f32([-half, half, -half, half, -3.0, 3.0])})
        ops += _transform_ops(rng, normal_mode)
        ops.append(_object_op(rng, str(rng.choice(PRIMITIVES)), normal_mode, shade,
                              color_material is not None))
        ops.append({"op": "projection_pop"})
    if rng.random() < 0.25:
        floor = _object_op(rng, "quads", normal_mode, shade, color_material is not None,
                           geometry=_floor(rng, np.asarray(view["eye"])))
        floor["floor"] = True
        ops.append(floor)

    if shade != "phong" and rng.random() < 0.35:
        # drawn last, so that the ops above keep their random stream (issue 17)
        ops += _line_ops(rng, normal_mode, shade, color_material is not None, centre)
    if shade != "phong":
        ops += _lines_ops(np.random.default_rng([int(seed), int(index), 0x11E5]), normal_mode)
    # buffer objects, interleaved arrays, glRect, edge flags, polygon offset, evaluators,
    # the GLU tessellator, display lists, freeglut's solid shapes (issue 17): own stream
    ops += geometry_ops.ops(np.random.default_rng([int(seed), int(index), 0x6E0]), shade)
    if shade != "phong":
        # the fragment layer (issue 18), last and from its own stream (see _frag_layer)
        ops += _frag_ops(np.random.default_rng([int(seed), int(index), FRAG_STREAM]),
                         normal_mode, shade, color_material is not None)

    return Scene(
        seed=int(seed), index=int(index), projection=projection, view=view,
        light_model=light_model, shade_model=shade, normal_mode=normal_mode, cull=cull,
        front_face=front_face, depth_func=depth_func, viewport=viewport,
        depth_range=depth_range, clear_color=clear_color, color_material=color_material,
        ops=ops,
    )


def corpus(count: int, seed: int = 0, *, mesa_bugs: bool = False,
           fragment_every: int = 1) -> list[Scene]:
    """Scenes 0..count-1 of the corpus with ``seed``.

    ``fragment_every`` = k keeps the fragment layer in every k-th scene that has one and
    drops it from the others (0: from all); 1, the default, keeps every layer. A
    layered scene costs Mesa about three times as much (llvmpipe compiles its shaders
    per context), so the test suite samples them.
    """
    if count < 0:
        raise ValueError(f"count must be >= 0; got {count}")
    if fragment_every < 0:
        raise ValueError(f"fragment_every must be >= 0; got {fragment_every}")
    out = [generate(seed, i, mesa_bugs=mesa_bugs) for i in range(count)]
    if fragment_every != 1:
        layered = [s for s in out if s.fragment_layer]
        for k, s in enumerate(layered):
            if fragment_every == 0 or k % fragment_every:
                s.ops = [op for op in s.ops if op.get("layer") != "frag"]
    return out


# ---------------------------------------------------------------------------
# The fragment layer (issue 18): textures, fog, blending, alpha / stencil / depth /
# colour masks, scissor, logic op, bitmaps and pixel rectangles, combined with lighting.
#
# Drawn last, from a random stream of its own (``default_rng([seed, index, 0xF4A6])``),
# so every op before it is exactly what the generator made before the layer existed
# (``tests/conformance/test_corpus_fragments.py`` pins the hashes). Every op of the layer
# carries ``"layer": "frag"`` and a list of feature ``tags``.

FRAG_STREAM = 0xF4A6

TEX_FORMATS = {  # name: (internal format, source format, components)
    "rgba": ("GL_RGBA", "GL_RGBA", 4), "rgb": ("GL_RGB", "GL_RGB", 3),
    "luminance": ("GL_LUMINANCE", "GL_LUMINANCE", 1),
    "luminance_alpha": ("GL_LUMINANCE_ALPHA", "GL_LUMINANCE_ALPHA", 2),
    "intensity": ("GL_INTENSITY", "GL_LUMINANCE", 1), "alpha": ("GL_ALPHA", "GL_ALPHA", 1),
}
TEX_ENVS = ("GL_MODULATE", "GL_DECAL", "GL_REPLACE", "GL_BLEND", "GL_ADD", "GL_COMBINE")
TEX_MAG = ("GL_NEAREST", "GL_LINEAR")
TEX_MIN_MIP = ("GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_NEAREST",
               "GL_NEAREST_MIPMAP_LINEAR", "GL_LINEAR_MIPMAP_LINEAR")
TEX_WRAPS = ("GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE", "GL_CLAMP_TO_BORDER",
             "GL_MIRRORED_REPEAT")
TEX_MIPMAPS = ("none", "glu", "levels", "generate")
TEXGEN_MODES = ("GL_OBJECT_LINEAR", "GL_EYE_LINEAR", "GL_SPHERE_MAP")
COMBINE_RGB = ("GL_REPLACE", "GL_MODULATE", "GL_ADD", "GL_ADD_SIGNED", "GL_INTERPOLATE",
               "GL_SUBTRACT", "GL_DOT3_RGB", "GL_DOT3_RGBA")
COMBINE_ALPHA = ("GL_REPLACE", "GL_MODULATE", "GL_ADD", "GL_ADD_SIGNED", "GL_INTERPOLATE",
                 "GL_SUBTRACT")
COMBINE_SOURCES = ("GL_TEXTURE", "GL_CONSTANT", "GL_PRIMARY_COLOR", "GL_PREVIOUS")
FOG_MODES = ("GL_LINEAR", "GL_EXP", "GL_EXP2")
BLEND_FACTORS = ("GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_DST_COLOR",
                 "GL_ONE_MINUS_DST_COLOR", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA",
                 "GL_DST_ALPHA", "GL_ONE_MINUS_DST_ALPHA", "GL_CONSTANT_COLOR",
                 "GL_ONE_MINUS_CONSTANT_COLOR", "GL_CONSTANT_ALPHA",
                 "GL_ONE_MINUS_CONSTANT_ALPHA", "GL_SRC_ALPHA_SATURATE")
BLEND_EQUATIONS = ("GL_FUNC_ADD", "GL_FUNC_SUBTRACT", "GL_FUNC_REVERSE_SUBTRACT", "GL_MIN",
                   "GL_MAX")
COMPARE_FUNCS = ("GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL",
                 "GL_GEQUAL", "GL_ALWAYS")
STENCIL_OPS = ("GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR", "GL_INVERT",
               "GL_INCR_WRAP", "GL_DECR_WRAP")
#: logic ops that keep a one-level difference of the source or destination one level
#: (copies and complements); the others (AND, OR, XOR, ...) turn it into any difference,
#: so they are drawn with exact colours only (docs/GL-SEMANTICS.md §14).
LOGIC_OPS_LIPSCHITZ = ("GL_CLEAR", "GL_SET", "GL_COPY", "GL_COPY_INVERTED", "GL_NOOP",
                       "GL_INVERT")
LOGIC_OPS_BITWISE = ("GL_AND", "GL_AND_REVERSE", "GL_AND_INVERTED", "GL_XOR", "GL_OR",
                     "GL_NOR", "GL_EQUIV", "GL_OR_REVERSE", "GL_OR_INVERTED", "GL_NAND")
BITMAP_FONTS = ("GLUT_BITMAP_8_BY_13", "GLUT_BITMAP_9_BY_15", "GLUT_BITMAP_TIMES_ROMAN_10",
                "GLUT_BITMAP_TIMES_ROMAN_24", "GLUT_BITMAP_HELVETICA_10",
                "GLUT_BITMAP_HELVETICA_12", "GLUT_BITMAP_HELVETICA_18")
PIXEL_FORMATS = ("GL_RGBA", "GL_RGB", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA")
#: glPixelZoom factors of the layer's glDrawPixels (0.6 and 1/3 are not float32 values).
PIXEL_ZOOMS = (1.0, 2.0, 3.0, -1.0, -2.0, 0.5, 1.5, 2.5, 0.75, 0.6, 1 / 3, -1.5, -0.75)
_PIXEL_COMPONENTS = {"GL_RGBA": 4, "GL_RGB": 3, "GL_LUMINANCE": 1, "GL_LUMINANCE_ALPHA": 2}

#: Every feature tag the layer can give a scene (the generator test checks that a few
#: hundred scenes show each of them).
FRAG_TAGS = (
    *(f"tex_env:{e}" for e in TEX_ENVS), *(f"tex_format:{f}" for f in TEX_FORMATS),
    *(f"tex_mag:{f}" for f in TEX_MAG), *(f"tex_min:{f}" for f in TEX_MAG + TEX_MIN_MIP),
    *(f"tex_wrap:{w}" for w in TEX_WRAPS), *(f"tex_mipmap:{m}" for m in TEX_MIPMAPS),
    *(f"texgen:{m}" for m in TEXGEN_MODES), "texcoords", "tex_matrix", "tex_float",
    *(f"combine_rgb:{c}" for c in COMBINE_RGB), *(f"combine_alpha:{c}" for c in COMBINE_ALPHA),
    *(f"fog:{m}" for m in FOG_MODES), "fog_coord", "fog_depth",
    *(f"blend_src:{f}" for f in BLEND_FACTORS),
    *(f"blend_dst:{f}" for f in BLEND_FACTORS if f != "GL_SRC_ALPHA_SATURATE"),
    *(f"blend_eq:{e}" for e in BLEND_EQUATIONS), "blend_separate", "blend_equation_separate",
    *(f"alpha_func:{f}" for f in COMPARE_FUNCS), *(f"stencil_func:{f}" for f in COMPARE_FUNCS),
    *(f"stencil_op:{o}" for o in STENCIL_OPS), "stencil_separate", "stencil_masks",
    "color_mask", "depth_mask", "scissor", "scissored_clear",
    *(f"logic_op:{o}" for o in LOGIC_OPS_LIPSCHITZ + LOGIC_OPS_BITWISE),
    "bitmap", "bitmap_text", "window_pos", "drawpixels", "pixel_zoom", "drawpixels_float",
    "lit_raster_pos",
)


def _tagged(op: dict[str, Any], tags: list[str]) -> dict[str, Any]:
    op["layer"] = "frag"
    op["tags"] = sorted(set(tags))
    return op


def _frag_gl(calls: list[list[Any]], tags: list[str] | None = None, **extra: Any
             ) -> dict[str, Any]:
    return _tagged({"op": "gl", "calls": calls, **extra}, tags or [])


def _u8_colour(rng: np.random.Generator, n: int = 4, lo: int = 0, hi: int = 256) -> list[float]:
    """A colour of exact 8-bit values k/255 (kept exact through the pipeline)."""
    return _f32(rng.integers(lo, hi, n) / 255.0)


def _frag_object(rng: np.random.Generator, normal_mode: str, shade: str, colours: bool,
                 *, texcoords: bool = False, fogcoords: bool = False,
                 exact_colour: list[float] | None = None) -> dict[str, Any]:
    """A lit object (as the rest of the corpus), optionally with per-vertex texture and
    fog coordinates, or unlit in one exact colour."""
    prim = str(rng.choice(PRIMITIVES))
    op = _object_op(rng, prim, normal_mode, shade, colours or exact_colour is not None)
    P = np.asarray(op["positions"])
    if texcoords:
        A = rng.normal(size=(2, 3)) * rng.uniform(0.4, 1.6)
        st = P @ A.T + rng.uniform(-0.5, 0.5, 2) + 0.5
        op["texcoords"] = _f32(st)
    if fogcoords:
        op["fogcoords"] = _f32(rng.uniform(0.0, 6.0, len(P)) * (1 - 2 * (rng.random() < 0.1)))
    if exact_colour is not None:
        op["lit"] = False
        op["colors"] = [exact_colour] * len(P)
        op.pop("mid_material", None)
    return _tagged(op, ["texcoords"] if texcoords else [])


def _texture_op(rng: np.random.Generator) -> dict[str, Any]:
    fmt = str(rng.choice(list(TEX_FORMATS)))
    mipmap = str(rng.choice(TEX_MIPMAPS, p=[0.35, 0.25, 0.2, 0.2]))
    if mipmap in ("levels", "generate"):
        size = [int(2 ** rng.integers(1, 6)), int(2 ** rng.integers(1, 6))]
    else:
        size = [int(rng.integers(2, 33)), int(rng.integers(2, 33))]
    mag = str(rng.choice(TEX_MAG))
    minf = str(rng.choice(TEX_MIN_MIP if mipmap != "none" and rng.random() < 0.8 else TEX_MAG))
    wraps = [str(w) for w in rng.choice(TEX_WRAPS, 2)]
    env = str(rng.choice(TEX_ENVS))
    if env == "GL_DECAL" and fmt not in ("rgb", "rgba"):
        fmt = str(rng.choice(["rgb", "rgba"]))   # DECAL is undefined on the other formats
    op: dict[str, Any] = {
        "op": "texture", "format": fmt, "size": size, "mipmap": mipmap,
        "pattern": str(rng.choice(["noise", "checker", "stripes"])),
        "image_seed": int(rng.integers(0, 2 ** 31)),
        "float": bool(rng.random() < 0.15 and mipmap != "glu"),
        "mag": mag, "min": minf, "wrap": wraps,
        "border": _f32(rng.uniform(0, 1, 4)), "env": env, "env_color": _f32(rng.uniform(0, 1, 4)),
    }
    tags = [f"tex_format:{fmt}", f"tex_mipmap:{mipmap}", f"tex_mag:{mag}", f"tex_min:{minf}",
            f"tex_env:{env}", *(f"tex_wrap:{w}" for w in wraps)]
    if op["float"]:
        tags.append("tex_float")
    if env == "GL_COMBINE":
        crgb = str(rng.choice(COMBINE_RGB))
        calpha = str(rng.choice(COMBINE_ALPHA))
        nargs = {"GL_REPLACE": 1, "GL_INTERPOLATE": 3}
        comb: dict[str, Any] = {"rgb": crgb, "alpha": calpha,
                                "rgb_scale": float(rng.choice([1.0, 1.0, 1.0, 2.0, 4.0])),
                                "alpha_scale": float(rng.choice([1.0, 1.0, 1.0, 2.0, 4.0])),
                                "sources_rgb": [], "sources_alpha": [],
                                "operands_rgb": [], "operands_alpha": []}
        # a scale above 1 and DOT3 (4·Σ(a − ½)(b − ½)) multiply a one-level difference
        # of the lit colour (up to 4-6 levels): those read exact sources only
        exact = ("GL_TEXTURE", "GL_CONSTANT")
        rgb_sources = exact if crgb.startswith("GL_DOT3") or comb["rgb_scale"] > 1 \
            else COMBINE_SOURCES
        alpha_sources = exact if comb["alpha_scale"] > 1 else COMBINE_SOURCES
        for _ in range(nargs.get(crgb, 2)):
            comb["sources_rgb"].append(str(rng.choice(rgb_sources)))
            comb["operands_rgb"].append(str(rng.choice(
                ["GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_SRC_ALPHA",
                 "GL_ONE_MINUS_SRC_ALPHA"])))
        for _ in range(nargs.get(calpha, 2)):
            comb["sources_alpha"].append(str(rng.choice(alpha_sources)))
            comb["operands_alpha"].append(str(rng.choice(["GL_SRC_ALPHA",
                                                           "GL_ONE_MINUS_SRC_ALPHA"])))
        op["combine"] = comb
        tags += [f"combine_rgb:{crgb}", f"combine_alpha:{calpha}"]
    return _tagged(op, tags)


def _texture_image(op: dict[str, Any], level: int = 0) -> np.ndarray:
    """The texture's (h, w, components) image for ``level`` (its own seeded stream)."""
    w, h = op["size"]
    w, h = max(1, w >> level), max(1, h >> level)
    n = TEX_FORMATS[op["format"]][2]
    r = np.random.default_rng([op["image_seed"], level])
    pattern = op["pattern"]
    if pattern == "noise":
        img = r.integers(0, 256, (h, w, 4))
    else:
        a, b = r.integers(0, 256, 4), r.integers(0, 256, 4)
        yy, xx = np.indices((h, w))
        if pattern == "checker":
            cell = int(r.integers(1, 5))
            sel = ((xx // cell + yy // cell) % 2)[..., None]
        else:
            sel = ((xx + yy * int(r.integers(0, 3))) // int(r.integers(1, 4)) % 2)[..., None]
        img = sel * a + (1 - sel) * b
    img = img.astype(np.uint8)
    if n == 1:
        img = img[..., 3:] if op["format"] == "alpha" else img[..., :1]
    else:
        img = img[..., :n] if n != 2 else img[..., [0, 3]]
    return np.ascontiguousarray(img)


def _texture(g: Any, GLU: Any, op: dict[str, Any]) -> None:
    """Create, fill and configure a GL_TEXTURE_2D object and enable texturing."""
    T = g.GL_TEXTURE_2D
    internal, src, _ = TEX_FORMATS[op["format"]]
    internal, src = getattr(g, internal), getattr(g, src)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    tex = g.glGenTextures(1)
    g.glBindTexture(T, tex)

    def data(level: int) -> tuple[Any, np.ndarray]:
        img = _texture_image(op, level)
        if op["float"]:
            return g.GL_FLOAT, np.ascontiguousarray(img.astype(np.float32) / np.float32(255))
        return g.GL_UNSIGNED_BYTE, img

    w, h = op["size"]
    if op["mipmap"] == "glu":
        kind, img = data(0)
        GLU.gluBuild2DMipmaps(T, internal, w, h, src, kind, img)
    else:
        if op["mipmap"] == "generate":
            g.glTexParameteri(T, g.GL_GENERATE_MIPMAP, g.GL_TRUE)
        levels = 1
        if op["mipmap"] == "levels":
            levels = int(max(w, h)).bit_length()
        for level in range(levels):
            kind, img = data(level)
            g.glTexImage2D(T, level, internal, img.shape[1], img.shape[0], 0, src, kind, img)
    g.glTexParameteri(T, g.GL_TEXTURE_MAG_FILTER, getattr(g, op["mag"]))
    g.glTexParameteri(T, g.GL_TEXTURE_MIN_FILTER, getattr(g, op["min"]))
    g.glTexParameteri(T, g.GL_TEXTURE_WRAP_S, getattr(g, op["wrap"][0]))
    g.glTexParameteri(T, g.GL_TEXTURE_WRAP_T, getattr(g, op["wrap"][1]))
    g.glTexParameterfv(T, g.GL_TEXTURE_BORDER_COLOR, op["border"])
    E = g.GL_TEXTURE_ENV
    g.glTexEnvi(E, g.GL_TEXTURE_ENV_MODE, getattr(g, op["env"]))
    g.glTexEnvfv(E, g.GL_TEXTURE_ENV_COLOR, op["env_color"])
    comb = op.get("combine")
    if comb is not None:
        g.glTexEnvi(E, g.GL_COMBINE_RGB, getattr(g, comb["rgb"]))
        g.glTexEnvi(E, g.GL_COMBINE_ALPHA, getattr(g, comb["alpha"]))
        g.glTexEnvf(E, g.GL_RGB_SCALE, comb["rgb_scale"])
        g.glTexEnvf(E, g.GL_ALPHA_SCALE, comb["alpha_scale"])
        for k, (s, o) in enumerate(zip(comb["sources_rgb"], comb["operands_rgb"], strict=True)):
            g.glTexEnvi(E, getattr(g, f"GL_SOURCE{k}_RGB"), getattr(g, s))
            g.glTexEnvi(E, getattr(g, f"GL_OPERAND{k}_RGB"), getattr(g, o))
        for k, (s, o) in enumerate(zip(comb["sources_alpha"], comb["operands_alpha"],
                                       strict=True)):
            g.glTexEnvi(E, getattr(g, f"GL_SOURCE{k}_ALPHA"), getattr(g, s))
            g.glTexEnvi(E, getattr(g, f"GL_OPERAND{k}_ALPHA"), getattr(g, o))
    g.glEnable(T)


def _window_box(op_box: list[float], fb_w: int, fb_h: int) -> list[int]:
    fx, fy, fw, fh = op_box
    return [int(fx * fb_w), int(fy * fb_h), max(1, int(fw * fb_w)), max(1, int(fh * fb_h))]


def _bitmap(g: Any, GLUT: Any, op: dict[str, Any], fb_w: int, fb_h: int) -> None:
    """glRasterPos (lit under GL_LIGHTING) or glWindowPos (x, y as fractions of the
    framebuffer), then bitmaps / bitmap text / a pixel rectangle at it."""
    rp = op["raster"]
    if rp.get("color") is not None:
        g.glColor4f(*rp["color"])
    g.glNormal3f(*rp["normal"])
    if rp["window"]:
        x, y, z = rp["pos"]
        g.glWindowPos3f(float(np.float32(x * fb_w)), float(np.float32(y * fb_h)), z)
    else:
        g.glPushMatrix()
        g.glLoadIdentity()
        g.glRasterPos3f(*rp["pos"])
        g.glPopMatrix()
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    for item in op["items"]:
        kind = item["kind"]
        if kind == "bitmap":
            bits = np.asarray(item["bits"], np.uint8)
            g.glBitmap(item["w"], item["h"], item["orig"][0], item["orig"][1],
                       item["move"][0], item["move"][1], bits)
        elif kind == "text":
            font = getattr(GLUT, item["font"])
            for c in item["text"].encode():
                GLUT.glutBitmapCharacter(font, c)
        else:   # drawpixels
            w, h = item["size"]
            n = _PIXEL_COMPONENTS[item["format"]]
            img = np.random.default_rng(item["image_seed"]).integers(0, 256, (h, w, n))
            if item["float"]:
                data = np.ascontiguousarray(img.astype(np.float32) / np.float32(255))
                kind_gl = g.GL_FLOAT
            else:
                data = np.ascontiguousarray(img.astype(np.uint8))
                kind_gl = g.GL_UNSIGNED_BYTE
            zoom = item.get("zoom")
            if zoom is not None:
                g.glPixelZoom(*zoom)
            g.glDrawPixels(w, h, getattr(g, item["format"]), kind_gl, data)
            if zoom is not None:
                g.glPixelZoom(1.0, 1.0)


def _blend_calls(rng: np.random.Generator, tags: list[str]) -> tuple[list, list]:
    src_factors = BLEND_FACTORS
    dst_factors = tuple(f for f in BLEND_FACTORS if f != "GL_SRC_ALPHA_SATURATE")
    before: list[list[Any]] = [["glEnable", "GL_BLEND"]]
    after: list[list[Any]] = [["glDisable", "GL_BLEND"],
                              ["glBlendFunc", "GL_ONE", "GL_ZERO"],
                              ["glBlendEquation", "GL_FUNC_ADD"]]
    if rng.random() < 0.7:
        s, d = str(rng.choice(src_factors)), str(rng.choice(dst_factors))
        before.append(["glBlendFunc", s, d])
        tags += [f"blend_src:{s}", f"blend_dst:{d}"]
    else:
        s, d, sa, da = (str(rng.choice(src_factors)), str(rng.choice(dst_factors)),
                        str(rng.choice(src_factors)), str(rng.choice(dst_factors)))
        before.append(["glBlendFuncSeparate", s, d, sa, da])
        tags += [f"blend_src:{s}", f"blend_dst:{d}", f"blend_src:{sa}", f"blend_dst:{da}",
                 "blend_separate"]
    if rng.random() < 0.7:
        e = str(rng.choice(BLEND_EQUATIONS, p=[0.4, 0.15, 0.15, 0.15, 0.15]))
        before.append(["glBlendEquation", e])
        tags.append(f"blend_eq:{e}")
    else:
        e, ea = (str(x) for x in rng.choice(BLEND_EQUATIONS, 2))
        before.append(["glBlendEquationSeparate", e, ea])
        tags += [f"blend_eq:{e}", f"blend_eq:{ea}", "blend_equation_separate"]
    if rng.random() < 0.6:
        before.append(["glBlendColor", *_f32(rng.uniform(0, 1, 4))])
    return before, after


def _stage_state(rng: np.random.Generator, tags: list[str], *, stencil_ok: bool,
                 separate_ok: bool = True) -> tuple[list, list, bool]:
    """Random fragment state for one stage: (calls before, calls after, uses stencil)."""
    before: list[list[Any]] = []
    after: list[list[Any]] = []
    stencil = False
    if rng.random() < 0.35:
        b, a = _blend_calls(rng, tags)
        before += b
        after += a
    if rng.random() < 0.25:
        f = str(rng.choice(COMPARE_FUNCS, p=[0.04, 0.16, 0.04, 0.16, 0.2, 0.12, 0.2, 0.08]))
        before += [["glEnable", "GL_ALPHA_TEST"], ["glAlphaFunc", f, _f32(rng.uniform(0, 1))]]
        after += [["glDisable", "GL_ALPHA_TEST"], ["glAlphaFunc", "GL_ALWAYS", 0.0]]
        tags.append(f"alpha_func:{f}")
    if stencil_ok and rng.random() < 0.3:
        stencil = True
        before.append(["glEnable", "GL_STENCIL_TEST"])
        after += [["glDisable", "GL_STENCIL_TEST"], ["glStencilMask", 0xFF],
                  ["glStencilFunc", "GL_ALWAYS", 0, 0xFF],
                  ["glStencilOp", "GL_KEEP", "GL_KEEP", "GL_KEEP"]]
        masks = rng.random() < 0.4
        faces = [None] if rng.random() < 0.7 or not separate_ok else ["GL_FRONT", "GL_BACK"]
        if faces[0] is not None:
            tags.append("stencil_separate")
        for face in faces:
            f = str(rng.choice(COMPARE_FUNCS))
            ref = int(rng.integers(0, 256)) if rng.random() < 0.5 else int(rng.integers(0, 4))
            vmask = int(rng.integers(0, 256)) if masks else 0xFF
            ops = [str(o) for o in rng.choice(STENCIL_OPS, 3)]
            head = [] if face is None else [face]
            sep = "" if face is None else "Separate"
            before.append([f"glStencilFunc{sep}", *head, f, ref, vmask])
            before.append([f"glStencilOp{sep}", *head, *ops])
            if masks:
                before.append([f"glStencilMask{sep}", *head, int(rng.integers(0, 256))])
            tags += [f"stencil_func:{f}", *(f"stencil_op:{o}" for o in ops)]
        if masks:
            tags.append("stencil_masks")
    if rng.random() < 0.12:
        m = [bool(x) for x in rng.random(4) < 0.6]
        before.append(["glColorMask", *m])
        after.append(["glColorMask", True, True, True, True])
        tags.append("color_mask")
    if rng.random() < 0.15:
        before.append(["glDepthMask", False])
        after.append(["glDepthMask", True])
        tags.append("depth_mask")
    return before, after, stencil


def _frag_layer(rng: np.random.Generator, normal_mode: str, shade: str, colours: bool,
                scene_stencil: bool) -> list[dict[str, Any]]:
    """1-3 stages, each a state set-up, what it draws, and the state reset."""
    ops: list[dict[str, Any]] = []
    for _ in range(int(rng.integers(1, 4))):
        kind = str(rng.choice(["texture", "fog", "fragment", "scissor_clear", "logic",
                               "bitmap", "drawpixels"],
                              p=[0.3, 0.15, 0.15, 0.1, 0.1, 0.12, 0.08]))
        tags: list[str] = []
        before: list[list[Any]] = []
        after: list[list[Any]] = []
        body: list[dict[str, Any]] = []
        raster_stage = kind in ("bitmap", "drawpixels")
        if kind == "scissor_clear" or rng.random() < 0.12:
            box = _f32([rng.uniform(0, 0.6), rng.uniform(0, 0.6), rng.uniform(0.2, 0.7),
                        rng.uniform(0.2, 0.7)])
            body.append(_tagged({"op": "scissor", "box": box}, ["scissor"]))
            after.append(["glDisable", "GL_SCISSOR_TEST"])
            if kind == "scissor_clear":
                bits = ["GL_COLOR_BUFFER_BIT"] + (["GL_DEPTH_BUFFER_BIT"]
                                                  if rng.random() < 0.6 else [])
                clear: dict[str, Any] = {"op": "clear", "color": _u8_colour(rng),
                                         "depth": _f32(rng.uniform(0.5, 1.0)), "bits": bits}
                if scene_stencil and rng.random() < 0.5:
                    clear["stencil"] = int(rng.integers(0, 256))
                    clear["bits"].append("GL_STENCIL_BUFFER_BIT")
                ctags = ["scissored_clear"]
                if rng.random() < 0.3:
                    m = [bool(x) for x in rng.random(4) < 0.6]
                    clear["color_mask"] = m
                    ctags.append("color_mask")
                body.append(_tagged(clear, ctags))
        if kind == "logic":
            bitwise = rng.random() < 0.6
            lop = str(rng.choice(LOGIC_OPS_BITWISE if bitwise else LOGIC_OPS_LIPSCHITZ))
            if bitwise:
                # exact colours on both sides of the op: a scissored clear to an exact
                # colour, then an unlit object of one exact colour inside the box
                box = _f32([rng.uniform(0, 0.5), rng.uniform(0, 0.5), rng.uniform(0.3, 0.5),
                            rng.uniform(0.3, 0.5)])
                body += [_tagged({"op": "scissor", "box": box}, ["scissor"]),
                         _tagged({"op": "clear", "color": _u8_colour(rng), "depth": 1.0,
                                  "bits": ["GL_COLOR_BUFFER_BIT", "GL_DEPTH_BUFFER_BIT"]},
                                 ["scissored_clear"])]
                after.append(["glDisable", "GL_SCISSOR_TEST"])
            before += [["glEnable", "GL_COLOR_LOGIC_OP"], ["glLogicOp", lop]]
            after += [["glDisable", "GL_COLOR_LOGIC_OP"], ["glLogicOp", "GL_COPY"]]
            tags.append(f"logic_op:{lop}")
            obj = _frag_object(rng, normal_mode, shade, colours,
                               exact_colour=_u8_colour(rng) if bitwise else None)
            body += [{"op": "push"}, *_transform_ops(rng, normal_mode), obj, {"op": "pop"}]
        elif kind in ("texture", "fog", "fragment"):
            b, a, stencil = _stage_state(rng, tags, stencil_ok=scene_stencil)
            if stencil and rng.random() < 0.6:
                # a first object that only marks the stencil buffer
                mark = _frag_object(rng, normal_mode, shade, colours)
                body += [_frag_gl([["glEnable", "GL_STENCIL_TEST"],
                                   ["glStencilFunc", "GL_ALWAYS", int(rng.integers(1, 256)),
                                    0xFF],
                                   ["glStencilOp", "GL_KEEP", str(rng.choice(STENCIL_OPS)),
                                    "GL_REPLACE"],
                                   ["glColorMask", False, False, False, False],
                                   ["glDepthMask", False]], ["stencil_func:GL_ALWAYS"]),
                         {"op": "push"}, *_transform_ops(rng, normal_mode), mark, {"op": "pop"},
                         _frag_gl([["glColorMask", True, True, True, True],
                                   ["glDepthMask", True]])]
            before += b
            after = a + after
            texture = kind == "texture" or rng.random() < 0.15
            fog = kind == "fog" or rng.random() < 0.2
            fogcoords = False
            if texture:
                tex = _texture_op(rng)
                body.append(tex)
                after += [["glDisable", "GL_TEXTURE_2D"]]
                if rng.random() < 0.25:
                    body.append(_frag_gl([["glMatrixMode", "GL_TEXTURE"],
                                          ["glTranslatef", *_f32(rng.uniform(-0.5, 0.5, 3))],
                                          ["glRotatef", _f32(rng.uniform(-90, 90)), 0.0, 0.0,
                                           1.0],
                                          ["glScalef", *_f32(rng.uniform(0.5, 2.0, 3))],
                                          ["glMatrixMode", "GL_MODELVIEW"]], ["tex_matrix"]))
                    after += [["glMatrixMode", "GL_TEXTURE"], ["glLoadIdentity"],
                              ["glMatrixMode", "GL_MODELVIEW"]]
                if rng.random() < 0.25:
                    mode = str(rng.choice(TEXGEN_MODES))
                    gen: list[list[Any]] = []
                    for coord in ("GL_S", "GL_T"):
                        gen.append(["glTexGeni", coord, "GL_TEXTURE_GEN_MODE", mode])
                        if mode != "GL_SPHERE_MAP":
                            plane = "GL_OBJECT_PLANE" if mode == "GL_OBJECT_LINEAR" \
                                else "GL_EYE_PLANE"
                            gen.append(["glTexGenfv", coord, plane,
                                        _f32(rng.normal(size=4) * 0.8)])
                        gen.append(["glEnable", f"GL_TEXTURE_GEN_{coord[-1]}"])
                        after.append(["glDisable", f"GL_TEXTURE_GEN_{coord[-1]}"])
                    body.append(_frag_gl(gen, [f"texgen:{mode}"]))
                if rng.random() < 0.3:
                    before.append(["glLightModeli", "GL_LIGHT_MODEL_COLOR_CONTROL",
                                   "GL_SEPARATE_SPECULAR_COLOR"])
                    tags.append("separate_specular")
            if fog:
                mode = str(rng.choice(FOG_MODES))
                fogcoords = rng.random() < 0.3
                before += [["glEnable", "GL_FOG"], ["glFogi", "GL_FOG_MODE", mode],
                           ["glFogfv", "GL_FOG_COLOR", _f32(rng.uniform(0, 1, 4))]]
                if mode == "GL_LINEAR":
                    start = float(rng.uniform(0.0, 4.0))
                    before += [["glFogf", "GL_FOG_START", _f32(start)],
                               ["glFogf", "GL_FOG_END", _f32(start + rng.uniform(0.5, 5.0))]]
                else:
                    before.append(["glFogf", "GL_FOG_DENSITY", _f32(rng.uniform(0.05, 0.6))])
                if fogcoords:
                    before.append(["glFogi", "GL_FOG_COORD_SRC", "GL_FOG_COORD"])
                    after.append(["glFogi", "GL_FOG_COORD_SRC", "GL_FRAGMENT_DEPTH"])
                if rng.random() < 0.3:
                    before.append(["glHint", "GL_FOG_HINT",
                                   str(rng.choice(["GL_NICEST", "GL_FASTEST"]))])
                after.append(["glDisable", "GL_FOG"])
                tags += [f"fog:{mode}", "fog_coord" if fogcoords else "fog_depth"]
            for _ in range(int(rng.integers(1, 3))):
                obj = _frag_object(rng, normal_mode, shade, colours, texcoords=texture,
                                   fogcoords=fogcoords)
                body += [{"op": "push"}, *_transform_ops(rng, normal_mode), obj, {"op": "pop"}]
        elif raster_stage:
            # no fog or texturing of bitmap / pixel fragments yet (they warn: pixfrag);
            # separate stencil faces: a bitmap takes the back face's (§15, pixexact)
            b, a, _ = _stage_state(rng, tags, stencil_ok=scene_stencil, separate_ok=True)
            before += b
            after = a + after
            window = rng.random() < 0.25
            if window:
                pos = _f32([rng.uniform(0.1, 0.7), rng.uniform(0.1, 0.7), rng.uniform(0, 1)])
                tags.append("window_pos")
            else:
                # in eye space, under an identity modelview: Mesa lights a raster position
                # at its object coordinates (MESA_BUGS["raster_pos_object_space"])
                z = float(rng.uniform(2.5, 6.0))
                pos = _f32([*(rng.uniform(-0.2, 0.2, 2) * z), -z])
                tags.append("lit_raster_pos")
            raster = {"pos": pos, "window": window, "normal": _f32(_unit(rng.normal(size=3))),
                      "color": _f32(rng.uniform(0, 1, 4)) if rng.random() < 0.5 else None}
            items: list[dict[str, Any]] = []
            if kind == "bitmap":
                for _ in range(int(rng.integers(1, 4))):
                    if rng.random() < 0.5:
                        w, h = int(rng.integers(1, 33)), int(rng.integers(1, 25))
                        nbytes = (w + 7) // 8 * h
                        items.append({"kind": "bitmap", "w": w, "h": h,
                                      "orig": _f32(rng.uniform(-4, 4, 2)),
                                      "move": _f32(rng.uniform(-2, 14, 2)),
                                      "bits": [int(x) for x in rng.integers(0, 256, nbytes)]})
                        tags.append("bitmap")
                    else:
                        k = int(rng.integers(1, 8))
                        items.append({"kind": "text", "font": str(rng.choice(BITMAP_FONTS)),
                                      "text": "".join(rng.choice(list(_STROKE_TEXT), k))})
                        tags.append("bitmap_text")
            else:
                fmt = str(rng.choice(PIXEL_FORMATS))
                item = {"kind": "drawpixels", "size": [int(rng.integers(1, 24)),
                                                       int(rng.integers(1, 24))],
                        "format": fmt, "float": bool(rng.random() < 0.3),
                        "image_seed": int(rng.integers(0, 2 ** 31))}
                tags.append("drawpixels")
                if item["float"]:
                    tags.append("drawpixels_float")
                if rng.random() < 0.3:
                    # whole and fractional zooms, window-clipped quads included
                    # (llvmpipe's textured quad and draw clipper, docs/GL-SEMANTICS.md §24)
                    item["zoom"] = [float(rng.choice(PIXEL_ZOOMS)), float(rng.choice(PIXEL_ZOOMS))]
                    tags.append("pixel_zoom")
                items.append(item)
            body.append(_tagged({"op": "raster", "raster": raster, "items": items}, []))
            # llvmpipe caches bitmaps and draws them at the next draw / clear / flush
            # under the state of the last glBitmap (docs/GL-SEMANTICS.md §15): flush here
            # so that a later stage's texturing is not enabled when they are drawn
            after.insert(0, ["glFlush"])
        stage = [_frag_gl(before, tags), *body, _frag_gl(after)]
        for op in stage:
            if op.get("layer") != "frag":
                _tagged(op, op.get("tags", []))
            op["stage"] = len({o["stage"] for o in ops})
        ops += stage
    return ops


def _clear(g: Any, op: dict[str, Any]) -> None:
    """glClear of the buffers named (under the current scissor box), with the clear
    values and, when given, a colour mask for the clear only."""
    g.glClearColor(*op["color"])
    g.glClearDepth(op["depth"])
    if op.get("stencil") is not None:
        g.glClearStencil(op["stencil"])
    mask = op.get("color_mask")
    if mask is not None:
        g.glColorMask(*mask)
    bits = 0
    for name in op["bits"]:
        bits |= getattr(g, name)
    g.glClear(bits)
    if mask is not None:
        g.glColorMask(True, True, True, True)


def _frag_ops(rng: np.random.Generator, normal_mode: str, shade: str, colours: bool
              ) -> list[dict[str, Any]]:
    """The fragment layer of about half the scenes (none under GL_PHONG_WIN, where phong
    does not texture yet and Mesa's GLSL program neither fogs nor textures)."""
    if rng.random() >= 0.5:
        return []
    ops: list[dict[str, Any]] = []
    stencil = bool(rng.random() < 0.4)
    if stencil:
        ops.append(_frag_gl([["glClearStencil", int(rng.integers(0, 256))],
                             ["glClear", "GL_STENCIL_BUFFER_BIT"]], [],
                            stencil_buffer=True))
    return ops + _frag_layer(rng, normal_mode, shade, colours, stencil)
