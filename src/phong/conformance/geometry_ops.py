"""The corpus's GL geometry layer (issue 17): the ways classic programs submit lit geometry
beyond immediate mode and plain client arrays, drawn from a random stream of their own.

:func:`ops` returns scene ops (``{"op": "geo", "kind": ...}``) that :func:`draw` issues
through whatever GL / GLU modules it is handed (PyOpenGL's on Mesa, phong.gl's on phong):

- ``vbo``: interleaved position + normal in a GL_ARRAY_BUFFER, indices in a
  GL_ELEMENT_ARRAY_BUFFER (8-, 16- or 32-bit), gl*Pointer offsets as ctypes.c_void_p,
  glDrawElements or glDrawRangeElements; the buffers deleted afterwards;
- ``interleaved``: glInterleavedArrays in the formats with a normal (GL_N3F_V3F,
  GL_C4F_N3F_V3F, GL_T2F_N3F_V3F, GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F), drawn by
  glDrawArrays, glMultiDrawArrays or glArrayElement between glBegin / glEnd;
- ``rect``: glRectf under the current normal;
- ``edges``: immediate-mode triangles in glPolygonMode(GL_LINE) with glEdgeFlag;
- ``overlay``: a filled grid pushed back by glPolygonOffset with its wireframe on top;
- ``eval``: a bicubic Bézier patch (glMap2f, GL_AUTO_NORMAL, glMapGrid2f,
  glEvalMesh2 in GL_FILL / GL_LINE / GL_POINT) or a lit Bézier curve (glMap1f,
  glEvalMesh1);
- ``tess``: a GLU-tessellated polygon with a hole (libGLU on Mesa), one normal;
- ``list``: any of the above compiled into a display list and called;
- ``glut`` ops for freeglut's solid shapes (teapot, teacup, teaspoon, torus, cone,
  cylinder, cube, the platonic solids, rhombic dodecahedron, Sierpinski sponge).

Every value is float32-representable and stored in the op, so a scene does not depend on
this code once made. Everything drawn writes depth.
"""

from __future__ import annotations

import ctypes
from typing import Any

import numpy as np

__all__ = ["ops", "draw", "KINDS", "SOLID_SHAPES"]

KINDS = ("vbo", "interleaved", "rect", "edges", "overlay", "eval", "tess", "list")

SOLID_SHAPES = ("glutSolidTeapot", "glutSolidTeacup", "glutSolidTeaspoon", "glutSolidTorus",
                "glutSolidCone", "glutSolidCylinder", "glutSolidCube", "glutSolidTetrahedron",
                "glutSolidOctahedron", "glutSolidDodecahedron", "glutSolidIcosahedron",
                "glutSolidRhombicDodecahedron", "glutSolidSierpinskiSponge")

_FORMATS = ("GL_N3F_V3F", "GL_C4F_N3F_V3F", "GL_T2F_N3F_V3F", "GL_T2F_C4F_N3F_V3F",
            "GL_T4F_C4F_N3F_V4F")
# (texture, colour, position) components of each format before / around the N3F
_LAYOUT = {"GL_N3F_V3F": (0, 0, 3), "GL_C4F_N3F_V3F": (0, 4, 3), "GL_T2F_N3F_V3F": (2, 0, 3),
           "GL_T2F_C4F_N3F_V3F": (2, 4, 3), "GL_T4F_C4F_N3F_V4F": (4, 4, 4)}
_INDEX_TYPES = {"GL_UNSIGNED_BYTE": np.uint8, "GL_UNSIGNED_SHORT": np.uint16,
                "GL_UNSIGNED_INT": np.uint32}


def _f32(a) -> Any:
    a = np.asarray(a, dtype=np.float32).astype(np.float64)
    return a.tolist() if a.ndim else float(a)


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def _grid(rng: np.random.Generator, n: int, m: int) -> tuple[np.ndarray, np.ndarray]:
    """A bumpy (n+1)×(m+1) grid in [-1, 1]² with tilted normals: positions, normals."""
    u, v = np.meshgrid(np.linspace(-1, 1, n + 1), np.linspace(-1, 1, m + 1), indexing="ij")
    a, b = rng.uniform(0.1, 0.4, 2)
    z = a * np.sin(2.5 * u + rng.uniform(0, 3)) * np.cos(2.0 * v) + b * u * v
    pos = np.stack([u, v, z], -1).reshape(-1, 3)
    nrm = _unit(np.stack([-a * 2.5 * np.cos(2.5 * u) * np.cos(2.0 * v) - b * v,
                          a * 2.0 * np.sin(2.5 * u) * np.sin(2.0 * v) - b * u,
                          np.ones_like(u)], -1).reshape(-1, 3) + rng.normal(0, 0.2, (1, 3)))
    return pos, nrm


def _grid_triangles(n: int, m: int) -> np.ndarray:
    i, j = np.meshgrid(np.arange(n), np.arange(m), indexing="ij")
    a = (i * (m + 1) + j).reshape(-1)
    b, c, d = a + m + 1, a + 1, a + m + 2
    return np.stack([np.stack([a, b, d], -1), np.stack([a, d, c], -1)], 1).reshape(-1, 3)


def _transform(rng: np.random.Generator) -> list[dict[str, Any]]:
    """Place an object inside the scene's view volume (about the origin, radius ~1)."""
    out = [{"op": "translate", "v": _f32(rng.uniform(-0.6, 0.6, 3))},
           {"op": "rotate", "angle": _f32(rng.uniform(0, 360)),
            "axis": _f32(_unit(rng.normal(size=3)))}]
    s = float(rng.uniform(0.5, 0.9))
    out.append({"op": "scale", "v": _f32([s, s, s])})
    return out


def _vbo(rng: np.random.Generator) -> dict[str, Any]:
    n, m = (int(k) for k in rng.integers(3, 9, 2))
    pos, nrm = _grid(rng, n, m)
    tris = _grid_triangles(n, m)
    itype = str(rng.choice(list(_INDEX_TYPES)))
    return {"op": "geo", "kind": "vbo", "vn": _f32(np.hstack([pos, nrm])),
            "idx": tris.reshape(-1).tolist(), "index_type": itype,
            "range": bool(rng.random() < 0.5), "stride_pad": int(rng.choice([0, 8]))}


def _interleaved(rng: np.random.Generator, formats: tuple = _FORMATS) -> dict[str, Any]:
    fmt = str(rng.choice(formats))
    n, m = (int(k) for k in rng.integers(2, 6, 2))
    pos, nrm = _grid(rng, n, m)
    tris = _grid_triangles(n, m).reshape(-1)
    t, c, p = _LAYOUT[fmt]
    k = tris.size
    cols = [rng.uniform(0, 1, (k, t)), rng.uniform(0.2, 1, (k, c)), nrm[tris], pos[tris]]
    if p == 4:
        w = rng.uniform(0.7, 1.3, (k, 1))
        cols[3] = np.hstack([pos[tris] * w, w])
    data = np.hstack(cols)
    how = str(rng.choice(["arrays", "multi", "array_element"]))
    firsts, counts = [0], [k]
    if how == "multi":
        cut = 3 * int(rng.integers(1, k // 3))
        firsts, counts = [cut, 0], [k - cut, cut]
    return {"op": "geo", "kind": "interleaved", "format": fmt, "data": _f32(data),
            "draw": how, "firsts": firsts, "counts": counts}


def _rect(rng: np.random.Generator) -> dict[str, Any]:
    x0, y0 = rng.uniform(-1.0, 0.0, 2)
    x1, y1 = rng.uniform(0.1, 1.0, 2)
    if rng.random() < 0.3:
        x0, x1 = x1, x0   # clockwise: the back face
    return {"op": "geo", "kind": "rect", "rect": _f32([x0, y0, x1, y1]),
            "normal": _f32(_unit(rng.normal(size=3) + [0, 0, 1.5]))}


def _edges(rng: np.random.Generator) -> dict[str, Any]:
    n, m = (int(k) for k in rng.integers(2, 5, 2))
    pos, nrm = _grid(rng, n, m)
    tris = _grid_triangles(n, m).reshape(-1)
    flags = (rng.random(tris.size) < 0.6).tolist()
    return {"op": "geo", "kind": "edges", "pos": _f32(pos[tris]), "nrm": _f32(nrm[tris]),
            "flags": flags, "face": str(rng.choice(["GL_FRONT_AND_BACK", "GL_FRONT"]))}


def _overlay(rng: np.random.Generator) -> dict[str, Any]:
    n, m = (int(k) for k in rng.integers(3, 7, 2))
    pos, nrm = _grid(rng, n, m)
    tris = _grid_triangles(n, m).reshape(-1)
    return {"op": "geo", "kind": "overlay", "pos": _f32(pos[tris]), "nrm": _f32(nrm[tris]),
            "factor": _f32(rng.choice([0.5, 1.0, 2.0])), "units": _f32(rng.choice([1.0, 2.0, 4.0])),
            "line_color": _f32(rng.uniform(0, 1, 4))}


def _eval(rng: np.random.Generator) -> dict[str, Any]:
    if rng.random() < 0.25:   # a lit Bézier curve: glMap1f + glEvalMesh1
        pts = np.column_stack([np.linspace(-1, 1, 4), rng.uniform(-1, 1, 4), rng.uniform(-0.5, 0.5, 4)])
        return {"op": "geo", "kind": "eval", "dim": 1, "ctrl": _f32(pts),
                "grid": [int(rng.integers(4, 30))], "mode": str(rng.choice(["GL_LINE", "GL_POINT"])),
                "normal": _f32(_unit(rng.normal(size=3) + [0, 0, 1.5]))}
    u, v = np.meshgrid(np.linspace(-1, 1, 4), np.linspace(-1, 1, 4), indexing="ij")
    z = rng.uniform(-0.8, 0.8, (4, 4))
    ctrl = np.stack([u, v, z], -1)
    mode = str(rng.choice(["GL_FILL", "GL_FILL", "GL_LINE", "GL_POINT"]))
    return {"op": "geo", "kind": "eval", "dim": 2, "ctrl": _f32(ctrl),
            "grid": [int(rng.integers(3, 16)), int(rng.integers(3, 16))], "mode": mode,
            "auto_normal": bool(rng.random() < 0.8),
            "normal": _f32(_unit(rng.normal(size=3) + [0, 0, 1.5]))}


def _tess(rng: np.random.Generator) -> dict[str, Any]:
    k = int(rng.integers(5, 10))
    a = np.sort(rng.uniform(0, 2 * np.pi, k))
    r = rng.uniform(0.7, 1.0, k)
    outer = np.column_stack([r * np.cos(a), r * np.sin(a), np.zeros(k)])
    h = int(rng.integers(3, 6))
    b = np.sort(rng.uniform(0, 2 * np.pi, h))[::-1]   # clockwise: a hole
    hole = np.column_stack([0.3 * np.cos(b) + 0.05, 0.3 * np.sin(b), np.zeros(h)])
    return {"op": "geo", "kind": "tess", "contours": [_f32(outer), _f32(hole)],
            "winding": str(rng.choice(["GLU_TESS_WINDING_ODD", "GLU_TESS_WINDING_NONZERO",
                                       "GLU_TESS_WINDING_POSITIVE"])),
            "normal": _f32(_unit(rng.normal(size=3) + [0, 0, 1.5]))}


_MAKERS = {"vbo": _vbo, "interleaved": _interleaved, "rect": _rect, "edges": _edges,
           "overlay": _overlay, "eval": _eval, "tess": _tess}


def _solid(rng: np.random.Generator) -> dict[str, Any]:
    fn = str(rng.choice(SOLID_SHAPES))
    r = _f32(rng.uniform(0.3, 0.8))
    n, m = int(rng.integers(4, 16)), int(rng.integers(2, 10))
    args = {"glutSolidTeapot": [r], "glutSolidTeacup": [r], "glutSolidTeaspoon": [r],
            "glutSolidTorus": [_f32(r / 3), r, n, m + 1], "glutSolidCone": [r, _f32(2 * r), n, m],
            "glutSolidCylinder": [r, _f32(2 * r), n, m], "glutSolidCube": [r],
            "glutSolidSierpinskiSponge": [int(rng.integers(0, 3)), _f32([0.0, 0.0, 0.0]), r]}
    return {"op": "glut", "fn": fn, "args": args.get(fn, [])}


def ops(rng: np.random.Generator, shade: str) -> list[dict[str, Any]]:
    """This layer's ops for one scene (often none), each inside glPushMatrix / glPopMatrix.
    Under GL_PHONG_WIN (``shade`` "phong") only filled geometry: Mesa's reference is a
    GLSL program there (phong.reference.glsl), and the corpus draws no lines or points
    under it."""
    out: list[dict[str, Any]] = []
    kinds = [k for k in _MAKERS if shade != "phong" or k not in ("edges", "overlay")]
    for _ in range(int(rng.choice([0, 0, 1, 1, 2]))):
        u = rng.random()
        if u < 0.15:
            op = _solid(rng)
        else:
            kind = str(rng.choice(kinds))
            op = _MAKERS[kind](rng)
            if kind == "eval" and shade == "phong":
                op["mode"] = "GL_FILL"
                op["dim"] = 2 if op["dim"] == 2 else op["dim"]
                if op["dim"] == 1:
                    op = _MAKERS["rect"](rng)
            if rng.random() < 0.15:
                op = {"op": "geo", "kind": "list", "inner": op}
        out += [{"op": "push"}, *_transform(rng), op, {"op": "pop"}]
    for op in out:
        op["layer"] = "geo"   # what tests strip to compare with scenes made before the layer
    return out


def _c(g, name: str):
    return getattr(g, name)


def draw(g: Any, GLU: Any, op: dict[str, Any]) -> None:
    """Issue one ``geo`` op's GL calls (``g``: a GL module, PyOpenGL's or phong.gl's)."""
    kind = op["kind"]
    if kind == "list":
        n = g.glGenLists(1)
        g.glNewList(n, g.GL_COMPILE)
        draw(g, GLU, op["inner"])
        g.glEndList()
        g.glCallList(n)
        g.glDeleteLists(n, 1)
    elif kind == "vbo":
        vn = np.asarray(op["vn"], np.float32)
        pad = op["stride_pad"] // 4
        data = np.ascontiguousarray(np.hstack([vn, np.zeros((vn.shape[0], pad), np.float32)]))
        stride = data.shape[1] * 4
        idx = np.asarray(op["idx"], _INDEX_TYPES[op["index_type"]])
        bufs = g.glGenBuffers(2)
        g.glBindBuffer(g.GL_ARRAY_BUFFER, bufs[0])
        g.glBufferData(g.GL_ARRAY_BUFFER, data.nbytes, data, g.GL_STATIC_DRAW)
        g.glBindBuffer(g.GL_ELEMENT_ARRAY_BUFFER, bufs[1])
        g.glBufferData(g.GL_ELEMENT_ARRAY_BUFFER, idx.nbytes, idx, g.GL_STATIC_DRAW)
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glEnableClientState(g.GL_NORMAL_ARRAY)
        g.glVertexPointer(3, g.GL_FLOAT, stride, ctypes.c_void_p(0))
        g.glNormalPointer(g.GL_FLOAT, stride, ctypes.c_void_p(12))
        itype = _c(g, op["index_type"])
        if op["range"]:
            g.glDrawRangeElements(g.GL_TRIANGLES, int(idx.min()), int(idx.max()), idx.size,
                                  itype, ctypes.c_void_p(0))
        else:
            g.glDrawElements(g.GL_TRIANGLES, idx.size, itype, ctypes.c_void_p(0))
        g.glDisableClientState(g.GL_VERTEX_ARRAY)
        g.glDisableClientState(g.GL_NORMAL_ARRAY)
        g.glBindBuffer(g.GL_ARRAY_BUFFER, 0)
        g.glBindBuffer(g.GL_ELEMENT_ARRAY_BUFFER, 0)
        g.glDeleteBuffers(2, bufs)
    elif kind == "interleaved":
        data = np.ascontiguousarray(op["data"], np.float32)
        g.glInterleavedArrays(_c(g, op["format"]), 0, data)
        if op["draw"] == "arrays":
            g.glDrawArrays(g.GL_TRIANGLES, 0, op["counts"][0])
        elif op["draw"] == "multi":
            g.glMultiDrawArrays(g.GL_TRIANGLES, np.asarray(op["firsts"], np.int32),
                                np.asarray(op["counts"], np.int32), len(op["counts"]))
        else:
            g.glBegin(g.GL_TRIANGLES)
            for i in range(op["counts"][0]):
                g.glArrayElement(i)
            g.glEnd()
        for cap in ("GL_VERTEX_ARRAY", "GL_NORMAL_ARRAY", "GL_COLOR_ARRAY",
                    "GL_TEXTURE_COORD_ARRAY"):
            g.glDisableClientState(_c(g, cap))
    elif kind == "rect":
        g.glNormal3f(*op["normal"])
        g.glRectf(*op["rect"])
    elif kind == "edges":
        g.glPolygonMode(_c(g, op["face"]), g.GL_LINE)
        g.glBegin(g.GL_TRIANGLES)
        for p, n, f in zip(op["pos"], op["nrm"], op["flags"], strict=True):
            g.glEdgeFlag(g.GL_TRUE if f else g.GL_FALSE)
            g.glNormal3f(*n)
            g.glVertex3f(*p)
        g.glEnd()
        g.glEdgeFlag(g.GL_TRUE)
        g.glPolygonMode(g.GL_FRONT_AND_BACK, g.GL_FILL)
    elif kind == "overlay":
        def tris():
            g.glBegin(g.GL_TRIANGLES)
            for p, n in zip(op["pos"], op["nrm"], strict=True):
                g.glNormal3f(*n)
                g.glVertex3f(*p)
            g.glEnd()
        g.glEnable(g.GL_POLYGON_OFFSET_FILL)
        g.glPolygonOffset(op["factor"], op["units"])
        tris()
        g.glDisable(g.GL_POLYGON_OFFSET_FILL)
        g.glMaterialfv(g.GL_FRONT_AND_BACK, g.GL_EMISSION, op["line_color"])
        g.glPolygonMode(g.GL_FRONT_AND_BACK, g.GL_LINE)
        tris()
        g.glPolygonMode(g.GL_FRONT_AND_BACK, g.GL_FILL)
        g.glMaterialfv(g.GL_FRONT_AND_BACK, g.GL_EMISSION, (0.0, 0.0, 0.0, 1.0))
    elif kind == "eval":
        g.glNormal3f(*op["normal"])
        ctrl = np.asarray(op["ctrl"], np.float32)
        mode = _c(g, op["mode"])
        if op["dim"] == 1:
            g.glMap1f(g.GL_MAP1_VERTEX_3, 0.0, 1.0, ctrl)
            g.glEnable(g.GL_MAP1_VERTEX_3)
            g.glMapGrid1f(op["grid"][0], 0.0, 1.0)
            g.glEvalMesh1(mode, 0, op["grid"][0])
            g.glDisable(g.GL_MAP1_VERTEX_3)
        else:
            g.glMap2f(g.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, ctrl)
            g.glEnable(g.GL_MAP2_VERTEX_3)
            if op["auto_normal"]:
                g.glEnable(g.GL_AUTO_NORMAL)
            nu, nv = op["grid"]
            g.glMapGrid2f(nu, 0.0, 1.0, nv, 0.0, 1.0)
            g.glEvalMesh2(mode, 0, nu, 0, nv)
            g.glDisable(g.GL_MAP2_VERTEX_3)
            g.glDisable(g.GL_AUTO_NORMAL)
    elif kind == "tess":
        g.glNormal3f(*op["normal"])
        tobj = GLU.gluNewTess()
        GLU.gluTessCallback(tobj, GLU.GLU_TESS_BEGIN, g.glBegin)
        GLU.gluTessCallback(tobj, GLU.GLU_TESS_VERTEX, g.glVertex3dv)
        GLU.gluTessCallback(tobj, GLU.GLU_TESS_END, g.glEnd)
        GLU.gluTessProperty(tobj, GLU.GLU_TESS_WINDING_RULE, _c(GLU, op["winding"]))
        GLU.gluTessNormal(tobj, 0.0, 0.0, 1.0)
        GLU.gluTessBeginPolygon(tobj, None)
        for contour in op["contours"]:
            GLU.gluTessBeginContour(tobj)
            for v in contour:
                GLU.gluTessVertex(tobj, v, v)
            GLU.gluTessEndContour(tobj)
        GLU.gluTessEndPolygon(tobj)
        GLU.gluDeleteTess(tobj)
    else:
        raise ValueError(f"unknown geometry op kind {kind!r}")
