"""Triangle meshes: the :class:`Mesh` container, conversion from trimesh, welding, and
primitives (files are read by :mod:`phong.assets`).

Winding: every triangle is counter-clockwise seen from outside (GL's default
front face), so its face normal (v1 − v0) × (v2 − v0) points outward.

Orientation of the primitives: **y is up** by default (the renderer's demo
world), i.e. the poles of :func:`uv_sphere`, the axes of :func:`cylinder` and
:func:`torus` and the normal of :func:`plane` are +y. Pass ``axis="z"`` for
GLUT's orientation (glutSolidSphere: slices around +z, stacks from the +z pole
down; glutSolidTorus: ring in the xy plane). The shapes are GLUT-like, not
vertex-for-vertex copies of freeglut's arrays.

Materials from OBJ/MTL files (through trimesh's parser) map onto
:class:`phong.lighting.Material`:

    Ka → ambient    Kd → diffuse    Ks → specular    Ke → emission
    Ns → shininess: the same Phong exponent, clamped to GL's maximum of 128
         (MTL allows 0..1000; rescaling would change every highlight, clamping
         only those sharper than GL can express)
    d  → alpha of the diffuse colour (GL's alpha); else Tr → alpha = 1 − Tr
    anything the file does not give keeps GL's default (glMaterial, GL 2.1 Table 2.11)
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Literal

import numpy as np

from phong import normals as _normals
from phong.lighting import MAX_SHININESS, Material
from phong.texture import Texture
from phong.transforms import normal_matrix

__all__ = [
    "Mesh",
    "MeshFileError",
    "weld",
    "concatenate",
    "uv_sphere",
    "uv_sphere_with_triangles",
    "icosphere",
    "cube",
    "torus",
    "plane",
    "cylinder",
]

Axis = Literal["x", "y", "z"]

# Rotations (det +1, so windings survive) taking the z-up construction frame to each axis.
_FROM_Z = {
    "z": np.eye(3),
    "y": np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]]),  # z → y
    "x": np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]),  # z → x
}


def _readonly(a: np.ndarray) -> np.ndarray:
    a.setflags(write=False)
    return a


@dataclass(frozen=True, eq=False)
class Mesh:
    """An indexed triangle mesh: vertices (N, 3) float64, triangles (T, 3) int64.

    ``normals`` (N, 3) are per-vertex normals (from a file or a primitive's exact
    ones) or None; ``material`` is the file's material, if any; ``colors`` (N, 4)
    float in [0, 1] are per-vertex colours (PLY, glTF COLOR_0) or None, applied as GL's
    colour material (glColorMaterial's default GL_AMBIENT_AND_DIFFUSE, see
    :mod:`phong.compose`). ``uv`` (N, 2) are per-vertex texture coordinates (s, t) and
    ``texture`` a :class:`phong.texture.Texture` the renderer modulates the lit colour with
    (GL_MODULATE; it needs ``uv``). Arrays are validated, converted and made read-only on
    construction.
    """

    vertices: np.ndarray
    triangles: np.ndarray
    normals: np.ndarray | None = None
    material: Material | None = None
    name: str = ""
    colors: np.ndarray | None = None
    uv: np.ndarray | None = None
    texture: Texture | None = None

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        v = np.array(self.vertices, dtype=np.float64)
        if v.ndim != 2 or v.shape[1] != 3:
            raise ValueError(f"vertices must have shape (N, 3); got {v.shape}")
        if len(v) == 0:
            raise ValueError("vertices must not be empty; got 0 vertices")
        if not np.all(np.isfinite(v)):
            bad = int(np.flatnonzero(~np.all(np.isfinite(v), axis=1))[0])
            raise ValueError(f"vertices must be finite; got {v[bad].tolist()} at vertex {bad}")
        t = np.array(self.triangles)
        if t.ndim != 2 or t.shape[1] != 3:
            raise ValueError(f"triangles must have shape (T, 3); got {t.shape}")
        if len(t) == 0:
            raise ValueError("triangles must not be empty; got 0 triangles")
        if not np.issubdtype(t.dtype, np.integer):
            raise ValueError(f"triangles must hold integer vertex indices; got dtype {t.dtype}")
        t = t.astype(np.int64)
        if t.min() < 0 or t.max() >= len(v):
            raise ValueError(
                f"triangles must index vertices in [0, {len(v) - 1}]; "
                f"got indices in [{t.min()}, {t.max()}]"
            )
        set_(self, "vertices", _readonly(v))
        set_(self, "triangles", _readonly(t))
        if self.normals is not None:
            n = np.array(self.normals, dtype=np.float64)
            if n.shape != v.shape:
                raise ValueError(f"normals must have shape {v.shape} (one per vertex); "
                                 f"got {n.shape}")
            if not np.all(np.isfinite(n)):
                raise ValueError("normals must be finite; got NaN or inf")
            set_(self, "normals", _readonly(n))
        if self.material is not None and not isinstance(self.material, Material):
            raise ValueError(f"material must be a phong.lighting.Material or None; "
                             f"got {type(self.material).__name__}")
        set_(self, "name", str(self.name))
        if self.colors is not None:
            c = np.array(self.colors, dtype=np.float64)
            if c.ndim == 2 and c.shape[1] == 3:
                c = np.concatenate([c, np.ones((len(c), 1))], axis=1)
            if c.shape != (len(v), 4):
                raise ValueError(f"colors must have shape ({len(v)}, 3) or ({len(v)}, 4) "
                                 f"(one per vertex); got {c.shape}")
            if not np.all(np.isfinite(c)) or c.min() < 0.0 or c.max() > 1.0:
                raise ValueError("colors must be finite values in [0, 1]")
            set_(self, "colors", _readonly(c))
        if self.uv is not None:
            uv = np.array(self.uv, dtype=np.float64)
            if uv.shape != (len(v), 2):
                raise ValueError(f"uv must have shape ({len(v)}, 2) (one (s, t) per vertex); "
                                 f"got {uv.shape}")
            if not np.all(np.isfinite(uv)):
                raise ValueError("uv must be finite; got NaN or inf")
            set_(self, "uv", _readonly(uv))
        if self.texture is not None:
            if not isinstance(self.texture, Texture):
                raise ValueError(f"texture must be a phong.Texture or None; "
                                 f"got {type(self.texture).__name__}")
            if self.uv is None:
                raise ValueError("uv must be given (one (s, t) per vertex) when texture is set; "
                                 "got uv=None")

    def __repr__(self) -> str:
        return (f"Mesh(name={self.name!r}, vertices={len(self.vertices)}, "
                f"triangles={len(self.triangles)}, normals={self.normals is not None}, "
                f"material={self.material is not None}, colors={self.colors is not None}"
                + (f", uv=True, texture={self.texture!r}" if self.uv is not None else "") + ")")

    # -- constructors -----------------------------------------------------------

    @classmethod
    def from_arrays(cls, vertices, triangles, normals=None, material: Material | None = None,
                    name: str = "") -> Mesh:
        """A mesh from array-likes: vertices (N, 3), triangles (T, 3), normals (N, 3) or None."""
        return cls(vertices, triangles, normals, material, name)

    @classmethod
    def from_trimesh(cls, tm, name: str | None = None) -> Mesh:
        """A mesh from a trimesh.Trimesh or trimesh.Scene (its meshes concatenated).

        A scene's node transforms are applied. Normals the file gave (OBJ ``vn``,
        PLY nx/ny/nz) are kept, normalized (OBJ allows non-unit ``vn``); parts without
        any get angle-weighted normals when other parts have them, else ``normals`` is
        None. The material is that of the first part that has an MTL-style material;
        vertex colours are kept when every part has them. :func:`parts_from_trimesh`
        keeps each part with its own material instead.
        """
        parts = parts_from_trimesh(tm)
        default_name = str((getattr(tm, "metadata", None) or {}).get("name", ""))
        return concatenate(parts, name if name is not None else default_name)

    # -- derived data -----------------------------------------------------------

    def face_normals(self) -> np.ndarray:
        """Unit face normals (T, 3); zero for degenerate triangles."""
        return _normals.face_normals(self.vertices, self.triangles)

    def vertex_normals(self, weights: _normals.Weighting = "uniform") -> np.ndarray:
        """Vertex normals (N, 3) computed from the faces (see :func:`phong.normals.vertex_normals`)."""
        return _normals.vertex_normals(self.vertices, self.triangles, weights)

    def with_normals(self, weights: _normals.Weighting = "uniform") -> Mesh:
        """This mesh with ``normals`` replaced by :meth:`vertex_normals` (``weights``)."""
        return dataclasses.replace(self, normals=self.vertex_normals(weights))

    def with_texture(self, texture, uv=None, **kw) -> Mesh:
        """This mesh with a diffuse ``texture`` — a :class:`phong.Texture`, an image array
        (row 0 = top) or an image file path (``kw``: the Texture's options) — sampled at
        ``uv`` (N, 2) (default: the mesh's own texture coordinates)."""
        if not isinstance(texture, Texture):
            texture = (Texture(texture, **kw) if isinstance(texture, np.ndarray)
                       else Texture.open(texture, **kw))
        return dataclasses.replace(self, uv=self.uv if uv is None else uv, texture=texture)

    @property
    def bounds(self) -> np.ndarray:
        """Axis-aligned bounding box [[min x, y, z], [max x, y, z]] (2, 3)."""
        return np.stack([self.vertices.min(axis=0), self.vertices.max(axis=0)])

    def transformed(self, M: np.ndarray) -> Mesh:
        """This mesh under the affine 4×4 ``M``: vertices by M, normals by its normal matrix.

        Normals are renormalized (this edits the model; it is not GL's pipeline).
        A mirroring M (det < 0) also reverses the windings, keeping faces CCW outward.
        """
        m = np.asarray(M, dtype=np.float64)
        if m.shape != (4, 4) or not np.all(np.isfinite(m)):
            raise ValueError(f"M must be a finite 4×4 matrix; got shape {m.shape}")
        if not np.array_equal(m[3], [0.0, 0.0, 0.0, 1.0]):
            raise ValueError(f"M must be affine (last row 0, 0, 0, 1); got {m[3].tolist()}")
        v = self.vertices @ m[:3, :3].T + m[:3, 3]
        n = None  # (colours are per vertex: unchanged)
        if self.normals is not None:
            n = _unit_rows(self.normals @ normal_matrix(m).T)
        t = self.triangles[:, ::-1] if np.linalg.det(m[:3, :3]) < 0.0 else self.triangles
        return dataclasses.replace(self, vertices=v, triangles=t, normals=n)


def _triangle_parts(tm) -> list:
    """[(node transform (4, 4), trimesh.Trimesh with faces)] of a Trimesh or a Scene."""
    import trimesh

    if isinstance(tm, trimesh.Trimesh):
        return [(np.eye(4), tm, "")] if len(tm.faces) else []
    if not isinstance(tm, trimesh.Scene):
        raise ValueError(f"tm must be a trimesh.Trimesh or trimesh.Scene; "
                         f"got {type(tm).__name__}")
    parts = []
    for node in tm.graph.nodes_geometry:
        transform, geometry_name = tm.graph[node]
        geometry = tm.geometry[geometry_name]
        if isinstance(geometry, trimesh.Trimesh) and len(geometry.faces):
            parts.append((np.asarray(transform, dtype=np.float64), geometry, geometry_name))
    return parts


def parts_from_trimesh(tm) -> list[Mesh]:
    """One Mesh per triangle geometry of a trimesh.Trimesh or Scene, each with its own
    material (OBJ ``usemtl`` groups are separate geometries in trimesh) and vertex colours.

    Node transforms are applied; normals the file gave are kept, normalized.
    """
    parts = _triangle_parts(tm)
    if not parts:
        raise ValueError("tm must contain at least one triangle; found none "
                         "(only points, lines or nothing)")
    out = []
    for transform, g, gname in parts:
        v = np.asarray(g.vertices, dtype=np.float64) @ transform[:3, :3].T + transform[:3, 3]
        f = np.asarray(g.faces, dtype=np.int64)
        if np.linalg.det(transform[:3, :3]) < 0.0:
            f = f[:, ::-1]  # a mirroring node transform would turn the faces inside out
        # trimesh's own test for normals that came with the data (its OBJ exporter uses
        # it); reading g.vertex_normals otherwise would compute them.
        n = None
        if "vertex_normals" in g._cache.cache:
            n = np.asarray(g.vertex_normals, dtype=np.float64)
            n = _unit_rows(n @ normal_matrix(transform, singular="identity").T)
        colors = None
        if getattr(g.visual, "kind", None) == "vertex":
            colors = np.asarray(g.visual.vertex_colors, dtype=np.float64)[:, :4] / 255.0
        uv, texture = _texture_from_trimesh(g.visual, len(v), str(gname))
        out.append(Mesh(v, f, n, _material_from_trimesh(g.visual), str(gname), colors,
                        uv, texture))
    return out


def _texture_from_trimesh(visual, n: int, name: str) -> tuple[np.ndarray | None, Texture | None]:
    """A part's texture coordinates (OBJ ``vt``: t up) and diffuse texture (MTL ``map_Kd``,
    the image trimesh read), or None for what it lacks. OBJ's textures repeat and are
    filtered linearly between mipmap levels (GL_LINEAR_MIPMAP_LINEAR)."""
    if getattr(visual, "kind", None) != "texture":
        return None, None
    uv = getattr(visual, "uv", None)
    if uv is None or len(uv) != n:
        return None, None
    uv = np.asarray(uv, dtype=np.float64)[:, :2]
    mat = getattr(visual, "material", None)
    image = getattr(mat, "image", None)
    if image is None:
        image = getattr(mat, "baseColorTexture", None)
    if image is None:
        return uv, None
    data = np.asarray(image.convert("RGBA"), dtype=np.uint8)
    return uv, Texture(data, min_filter="linear_mipmap_linear", origin="bottom",
                       name=str(getattr(mat, "name", "") or name))


def concatenate(parts: list[Mesh], name: str = "") -> Mesh:
    """The parts as one Mesh: the first part's material (if any part has one); normals
    when any part has them (the others get angle-weighted ones); colours when all have them."""
    if not parts:
        raise ValueError("parts must hold at least one Mesh; got none")
    offsets = np.cumsum([0] + [len(p.vertices) for p in parts])
    normals = None
    if any(p.normals is not None for p in parts):
        normals = np.concatenate([p.normals if p.normals is not None else p.vertex_normals("angle")
                                  for p in parts])
    colors = None
    if all(p.colors is not None for p in parts):
        colors = np.concatenate([p.colors for p in parts])
    material = next((p.material for p in parts if p.material is not None), None)
    uv = None
    if all(p.uv is not None for p in parts):
        uv = np.concatenate([p.uv for p in parts])
    textures = [p.texture for p in parts if p.texture is not None]
    texture = textures[0] if textures and uv is not None else None
    if any(t is not texture for t in textures):
        import warnings

        warnings.warn("the parts have different textures (or some lack texture coordinates): "
                      "one Mesh keeps at most the first; phong.compose.render_parts (and "
                      "phong render) draw each part with its own", stacklevel=2)
    return Mesh(np.concatenate([p.vertices for p in parts]),
                np.concatenate([p.triangles + o for p, o in zip(parts, offsets[:-1], strict=True)]),
                normals, material, name, colors, uv, texture)


def _unit_rows(a: np.ndarray) -> np.ndarray:
    """Rows of ``a`` (N, 3) normalised; a row of length 0 (or NaN) becomes zero. Also
    phong.compose's (the GL layer's GL_NORMALIZE is phong.pipeline.vertex.unit_rows)."""
    length = np.linalg.norm(a, axis=1, keepdims=True)
    return np.divide(a, length, out=np.zeros_like(a), where=length > 0.0)


class MeshFileError(ValueError):
    """A mesh file that cannot be read: one line, ``FILE:LINE: problem`` (1-based line) or
    ``FILE: element: problem`` (binary formats, glTF), never a traceback from a parser."""


def weld(mesh: Mesh, crease: float | None = None, tolerance: float = 1e-8) -> Mesh:
    """Merge vertices at the same position (within ``tolerance`` of the mesh's size) and give
    them angle-weighted normals; with ``crease`` (degrees), an edge whose faces meet at more
    than that angle stays sharp (its vertices are split, each side its own normal).

    For STL and CAD meshes, whose triangles share no vertices. Triangle order is kept;
    vertex colours of merged vertices are averaged.
    """
    if crease is not None and not (isinstance(crease, (int, float)) and 0.0 <= crease <= 180.0):
        raise ValueError(f"crease must be an angle in [0, 180] degrees; got {crease!r}")
    size = float(np.linalg.norm(mesh.bounds[1] - mesh.bounds[0])) or 1.0
    key = np.round(mesh.vertices / (tolerance * size)).astype(np.int64)
    if mesh.uv is not None:  # a texture seam keeps its two vertices
        key = np.concatenate([key, np.round(mesh.uv / tolerance).astype(np.int64)], axis=1)
    _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
    inverse = inverse.reshape(-1)
    v = mesh.vertices[first]
    uv = None if mesh.uv is None else mesh.uv[first]
    f = inverse[mesh.triangles]
    colors = None
    if mesh.colors is not None:
        colors = np.zeros((len(v), 4))
        np.add.at(colors, inverse, mesh.colors)
        colors /= np.bincount(inverse, minlength=len(v))[:, None]
    if crease is None or crease >= 180.0:
        n = _normals.vertex_normals(v, f, "angle")
        return dataclasses.replace(mesh, vertices=v, triangles=f, normals=n, colors=colors,
                                   uv=uv)
    sv, sf, src = _split_creases(v, f, math.cos(math.radians(crease)))
    n = _normals.vertex_normals(sv, sf, "angle")
    return dataclasses.replace(mesh, vertices=sv, triangles=sf, normals=n,
                               colors=None if colors is None else colors[src],
                               uv=None if uv is None else uv[src])


def _split_creases(v: np.ndarray, f: np.ndarray, cos_crease: float):
    """Split each vertex into one copy per smooth fan around it: the corners of a vertex
    whose faces' normals are within the crease angle (cos ≥ cos_crease) of each other,
    transitively through the pairwise test of each corner against the others.

    Returns (vertices, triangles, source vertex of each new vertex). Vectorised over the
    Σ valence² corner pairs (no loop per vertex).
    """
    fn = _normals.face_normals(v, f)
    T = len(f)
    vid = f.reshape(-1)
    face = np.repeat(np.arange(T), 3)
    order = np.argsort(vid, kind="stable")
    sorted_vid = vid[order]
    starts = np.flatnonzero(np.r_[True, sorted_vid[1:] != sorted_vid[:-1]])
    sizes = np.diff(np.r_[starts, len(vid)])
    group = np.repeat(np.arange(len(starts)), sizes)  # group of each sorted corner
    k = sizes[group]
    i = np.repeat(np.arange(len(vid)), k)  # sorted corner i paired with each j of its group
    block = np.repeat(np.cumsum(k) - k, k)
    j = starts[group[i]] + (np.arange(len(i)) - block)
    ci, cj = order[i], order[j]
    smooth = np.einsum("ij,ij->i", fn[face[ci]], fn[face[cj]]) >= cos_crease - 1e-12
    # a corner's fan: the smallest corner id it is smooth with (min over a symmetric test;
    # fans of a cone-like vertex whose faces are pairwise smooth merge into one)
    label = np.arange(len(vid))
    for _ in range(64):  # propagate minimum labels along smooth pairs until stable
        new = label.copy()
        np.minimum.at(new, ci[smooth], label[cj[smooth]])
        if np.array_equal(new, label):
            break
        label = new
    keys, new_index = np.unique(np.stack([vid, label], axis=1), axis=0, return_inverse=True)
    return v[keys[:, 0]], new_index.reshape(-1, 3), keys[:, 0]


def _floats(value) -> list[float] | None:
    """MTL values as trimesh keeps them (floats, strings, or lists of either) -> floats."""
    items = value if isinstance(value, (list, tuple, np.ndarray)) else [value]
    try:
        out = [float(x) for x in items]
    except (TypeError, ValueError):
        return None  # e.g. "Ka spectral file.rfl": not representable, keep GL's default
    return out if all(math.isfinite(x) for x in out) else None


def _mtl_color(kw: dict, key: str) -> tuple[float, float, float] | None:
    vals = _floats(kw[key]) if key in kw else None
    if vals is None or len(vals) not in (1, 3):
        return None
    return (vals[0],) * 3 if len(vals) == 1 else tuple(vals)


def _material_from_trimesh(visual) -> Material | None:
    """The MTL statements trimesh kept (material.kwargs) as a Material; None if there are none.

    trimesh also stores ambient/diffuse/specular as uint8 and fills in its own
    defaults for absent keys, so only the file's own values in ``kwargs`` are used.
    """
    mat = getattr(visual, "material", None)
    kw = {str(k).lower(): v for k, v in (getattr(mat, "kwargs", None) or {}).items()}
    keys = {"ka", "kd", "ks", "ke", "ns", "d", "tr"}
    if not keys & kw.keys():
        return None
    default = Material()
    fields = {}
    for key, field in (("ka", "ambient"), ("kd", "diffuse"), ("ks", "specular"),
                       ("ke", "emission")):
        rgb = _mtl_color(kw, key)
        fields[field] = (*rgb, 1.0) if rgb is not None else tuple(getattr(default, field))
    ns = _floats(kw["ns"]) if "ns" in kw else None
    if ns:
        fields["shininess"] = min(max(ns[0], 0.0), MAX_SHININESS)
    d = _floats(kw["d"]) if "d" in kw else None
    tr = _floats(kw["tr"]) if "tr" in kw else None
    alpha = d[0] if d else (1.0 - tr[0] if tr else None)
    if alpha is not None:
        fields["diffuse"] = (*fields["diffuse"][:3], min(max(alpha, 0.0), 1.0))
    return Material(**fields)


# ---------------------------------------------------------------------------
# Primitives. Each is built z-up, then rotated (det +1) onto ``axis``.


def _positive(name: str, value) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number > 0; got {value!r}") from None
    if not (v > 0.0 and math.isfinite(v)):
        raise ValueError(f"{name} must be a finite number > 0; got {value!r}")
    return v


def _count(name: str, value, minimum: int) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum}; got {value!r}")
    return int(value)


def _oriented(v: np.ndarray, t: np.ndarray, n: np.ndarray, axis: Axis, name: str) -> Mesh:
    if axis not in _FROM_Z:
        raise ValueError(f"axis must be 'x', 'y' or 'z'; got {axis!r}")
    R = _FROM_Z[axis]
    return Mesh(v @ R.T, t, n @ R.T, None, name)


def _grid_quads(rows: int, cols: int, wrap_cols: bool) -> np.ndarray:
    """Two CCW triangles per cell of a rows×cols vertex grid (index r*cols + c) (Q*2, 3).

    Quad (r, c), (r+1, c), (r+1, c+1), (r, c+1) is split (a, b, c), (a, c, d); it is CCW
    seen from the side of ∂P/∂r × ∂P/∂c.
    """
    r, c = np.meshgrid(np.arange(rows - 1), np.arange(cols if wrap_cols else cols - 1),
                       indexing="ij")
    c1 = (c + 1) % cols
    a, b, cc, d = r * cols + c, (r + 1) * cols + c, (r + 1) * cols + c1, r * cols + c1
    quads = np.stack([a, b, cc, d], axis=-1).reshape(-1, 4)
    return np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]]).astype(np.int64)


def uv_sphere(radius: float = 1.0, slices: int = 32, stacks: int = 16,
              axis: Axis = "y") -> Mesh:
    """A latitude-longitude sphere: ``slices`` around the axis, ``stacks`` pole to pole.

    One vertex per pole, no duplicated seam (closed, watertight): 2 + (stacks − 1)·slices
    vertices and 2·slices·(stacks − 1) triangles. Normals are exact: position / radius.
    """
    r = _positive("radius", radius)
    slices, stacks = _count("slices", slices, 3), _count("stacks", stacks, 2)
    theta = np.pi * np.arange(1, stacks) / stacks  # polar angle from the +axis pole
    phi = 2.0 * np.pi * np.arange(slices) / slices  # azimuth, CCW seen from +axis
    st, ct = np.sin(theta)[:, None], np.cos(theta)[:, None]
    ring = np.stack(np.broadcast_arrays(st * np.cos(phi), st * np.sin(phi), ct), axis=-1)
    n = np.concatenate([[[0.0, 0.0, 1.0]], ring.reshape(-1, 3), [[0.0, 0.0, -1.0]]])
    north, south = 0, len(n) - 1
    # Rings 1..stacks-1 occupy indices 1 + i*slices + j; ∂P/∂θ × ∂P/∂φ points outward.
    body = _grid_quads(stacks - 1, slices, wrap_cols=True) + 1
    j = np.arange(slices)
    j1 = (j + 1) % slices
    last = 1 + (stacks - 2) * slices
    caps = np.concatenate([
        np.stack([np.full(slices, north), 1 + j, 1 + j1], axis=1),
        np.stack([last + j, np.full(slices, south), last + j1], axis=1),
    ])
    return _oriented(r * n, np.concatenate([caps[:slices], body, caps[slices:]]), n, axis,
                     "uv_sphere")


def uv_sphere_with_triangles(n_triangles: int, radius: float = 1.0, axis: Axis = "y") -> Mesh:
    """The uv_sphere with slices = 2·stacks whose 4·stacks·(stacks − 1) triangles are nearest n.

    E.g. 10 000 → stacks 50 (9 800), 100 000 → 159 (100 488), 1 000 000 → 500 (998 000).
    """
    n = _count("n_triangles", n_triangles, 8)
    k = max(2, round((1.0 + math.sqrt(1.0 + n)) / 2.0))
    k = min((k - 1, k, k + 1), key=lambda s: (abs(4 * s * (s - 1) - n), s) if s >= 2 else (n, s))
    return uv_sphere(radius, 2 * k, k, axis)


# Icosahedron on the golden-ratio rectangles; faces CCW seen from outside.
_T = (1.0 + math.sqrt(5.0)) / 2.0
_ICOSA_V = np.array([
    (-1, _T, 0), (1, _T, 0), (-1, -_T, 0), (1, -_T, 0),
    (0, -1, _T), (0, 1, _T), (0, -1, -_T), (0, 1, -_T),
    (_T, 0, -1), (_T, 0, 1), (-_T, 0, -1), (-_T, 0, 1),
], dtype=np.float64)
_ICOSA_F = np.array([
    (0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11),
    (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6), (7, 1, 8),
    (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9),
    (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1),
], dtype=np.int64)


def icosphere(subdivisions: int = 2, radius: float = 1.0) -> Mesh:
    """An icosahedron split ``subdivisions`` times (each triangle into 4), projected to the sphere.

    10·4^k + 2 vertices, 20·4^k triangles; normals exact (position / radius).
    """
    k = _count("subdivisions", subdivisions, 0)
    r = _positive("radius", radius)
    v = _ICOSA_V / np.linalg.norm(_ICOSA_V, axis=1, keepdims=True)
    f = _ICOSA_F
    for _ in range(k):
        # One midpoint per undirected edge: unique sorted pairs, indexed after the old vertices.
        edges = np.sort(np.stack([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]], axis=1), axis=2)
        unique, inverse = np.unique(edges.reshape(-1, 2), axis=0, return_inverse=True)
        mid = (v[unique[:, 0]] + v[unique[:, 1]])
        mid /= np.linalg.norm(mid, axis=1, keepdims=True)
        m = len(v) + inverse.reshape(-1, 3)  # midpoints of edges 01, 12, 20 per face
        a, b, c = f[:, 0], f[:, 1], f[:, 2]
        m01, m12, m20 = m[:, 0], m[:, 1], m[:, 2]
        f = np.concatenate([np.stack(t, axis=1) for t in (
            (a, m01, m20), (b, m12, m01), (c, m20, m12), (m01, m12, m20))])
        v = np.concatenate([v, mid])
    return Mesh(r * v, f, v, None, "icosphere")


def cube(size: float = 1.0) -> Mesh:
    """An axis-aligned cube of edge ``size`` centred at the origin, as glutSolidCube.

    Flat shading needs per-face normals, so each face has its own 4 vertices
    (24 vertices, 12 triangles, quad split (0, 1, 2), (0, 2, 3)).
    """
    h = _positive("size", size) / 2.0
    # Per face: outward normal n and in-plane u, v with u × v = n (so the quad is CCW).
    frames = np.array([
        ((1, 0, 0), (0, 1, 0), (0, 0, 1)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
        ((0, 1, 0), (0, 0, 1), (1, 0, 0)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
        ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (0, 1, 0), (1, 0, 0)),
    ], dtype=np.float64)
    n, u, w = frames[:, 0], frames[:, 1], frames[:, 2]
    corners = np.array([(-1, -1), (1, -1), (1, 1), (-1, 1)], dtype=np.float64)
    v = h * (n[:, None] + corners[None, :, :1] * u[:, None] + corners[None, :, 1:] * w[:, None])
    base = 4 * np.arange(6)[:, None]
    t = np.concatenate([base + [0, 1, 2], base + [0, 2, 3]])
    t = t.reshape(2, 6, 3).transpose(1, 0, 2).reshape(-1, 3)  # face by face
    return Mesh(v.reshape(-1, 3), t, np.repeat(n, 4, axis=0), None, "cube")


def torus(major: float = 1.0, minor: float = 0.25, rings: int = 32, sides: int = 16,
          axis: Axis = "y") -> Mesh:
    """A ring torus around ``axis``: tube radius ``minor`` at distance ``major`` from the axis.

    (glutSolidTorus(inner, outer, nsides, rings) is minor = inner, major = outer.)
    rings·sides vertices, 2·rings·sides triangles, watertight; normals exact.
    """
    R, r = _positive("major", major), _positive("minor", minor)
    if r >= R:
        raise ValueError(f"minor must be < major (else the torus self-intersects); "
                         f"got minor = {minor!r}, major = {major!r}")
    rings, sides = _count("rings", rings, 3), _count("sides", sides, 3)
    u = 2.0 * np.pi * np.arange(rings)[:, None] / rings  # around the axis
    w = 2.0 * np.pi * np.arange(sides)[None, :] / sides  # around the tube
    n = np.stack(np.broadcast_arrays(np.cos(w) * np.cos(u), np.cos(w) * np.sin(u), np.sin(w)),
                 axis=-1).reshape(-1, 3)
    centre = np.stack(np.broadcast_arrays(R * np.cos(u), R * np.sin(u), 0.0 * u),
                      axis=-1)
    v = (np.broadcast_to(centre, (rings, sides, 3)).reshape(-1, 3) + r * n)
    # Grid rows = rings (wrapping too), cols = sides; ∂P/∂u × ∂P/∂w points outward.
    t = _grid_quads(rings + 1, sides, wrap_cols=True) % (rings * sides)
    return _oriented(v, t, n, axis, "torus")


def plane(size: float = 1.0, divisions: int = 1, axis: Axis = "y") -> Mesh:
    """A square of side ``size`` centred at the origin, facing +``axis`` (default +y: a floor).

    ``divisions`` quads per side (Gouraud needs a fine grid for highlights and spots):
    (d + 1)² vertices, 2·d² triangles. Not closed.
    """
    s = _positive("size", size)
    d = _count("divisions", divisions, 1)
    g = s * (np.arange(d + 1) / d - 0.5)
    x, y = np.meshgrid(g, g, indexing="ij")  # grid rows along x, cols along y: x × y = +z
    v = np.stack([x, y, np.zeros_like(x)], axis=-1).reshape(-1, 3)
    n = np.broadcast_to([0.0, 0.0, 1.0], v.shape)
    m = _oriented(v, _grid_quads(d + 1, d + 1, wrap_cols=False), n, axis, "plane")
    # texture coordinates (s, t) in [0, 1]² across the square (s along x, t along y of
    # the z-up construction frame)
    return dataclasses.replace(m, uv=v[:, :2] / s + 0.5)


def cylinder(radius: float = 1.0, height: float = 2.0, slices: int = 32, caps: bool = True,
             stacks: int = 1, axis: Axis = "y") -> Mesh:
    """A cylinder around ``axis`` from −height/2 to +height/2 (centred, unlike gluCylinder).

    Side normals are radial (smooth); with ``caps`` the two discs get their own
    vertices with flat normals ±axis. Closed (after merging coincident vertices) with caps.
    """
    r, h = _positive("radius", radius), _positive("height", height)
    slices, stacks = _count("slices", slices, 3), _count("stacks", stacks, 1)
    phi = 2.0 * np.pi * np.arange(slices) / slices
    radial = np.stack([np.cos(phi), np.sin(phi), np.zeros(slices)], axis=1)
    z = h * (np.arange(stacks + 1) / stacks - 0.5)
    # Grid rows = heights (bottom to top), cols = azimuth: ∂P/∂z × ∂P/∂φ points inward,
    # so swap two corners of every triangle.
    side_v = (r * radial[None, :, :] + z[:, None, None] * np.array([0.0, 0.0, 1.0]))
    v = [side_v.reshape(-1, 3)]
    n = [np.tile(radial, (stacks + 1, 1))]
    t = [_grid_quads(stacks + 1, slices, wrap_cols=True)[:, [0, 2, 1]]]
    if caps:
        j = np.arange(slices)
        j1 = (j + 1) % slices
        for sign in (-1.0, 1.0):
            base = sum(len(a) for a in v)
            centre = np.array([[0.0, 0.0, sign * h / 2]])
            ring = r * radial + centre
            v.append(np.concatenate([centre, ring]))
            n.append(np.broadcast_to([0.0, 0.0, sign], (slices + 1, 3)))
            tri = np.stack([np.zeros(slices, np.int64), 1 + j, 1 + j1], axis=1)
            t.append(base + (tri if sign > 0 else tri[:, [0, 2, 1]]))
    return _oriented(np.concatenate(v), np.concatenate(t), np.concatenate(n), axis, "cylinder")

