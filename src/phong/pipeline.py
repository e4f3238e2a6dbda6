"""The rendering pipeline: transform → rasterize → light → resolve.

Flat, Gouraud and Phong shading differ only in *where* :func:`phong.lighting.shade`
is called: once per triangle (face normal at the centroid), once per vertex
(colours clamped, then interpolated perspective-correctly, GL 2.1 §3.5.1), or
once per visible pixel (eye position and normal interpolated, n renormalized).
The rasterizer resolves visibility first (a visibility buffer), so each visible
pixel is shaded exactly once and the per-term images come for free.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from phong import transforms
from phong.frame import TERMS, Frame
from phong.lighting import Light, LightModel, Material, Shading, shade
from phong.mesh import Mesh
from phong.raster import Fragments, RasterTarget, rasterize

Shading_ = Literal["flat", "gouraud", "phong"]
SHADINGS = ("flat", "gouraud", "phong")

__all__ = ["Camera", "Renderer", "render", "interpolate", "resolve_colors", "SHADINGS"]


# ---------------------------------------------------------------------------
# Resolve: what the GL layer and the core renderer share.


def interpolate(frags: Fragments, triangles: np.ndarray, attr: np.ndarray) -> np.ndarray:
    """Per-vertex attributes (V, k) at each fragment (P, k), perspective-correct.

    ``frags.bary`` already holds the perspective-correct weights of the original
    triangle's vertices (GL 2.1 §3.5.1, eq. 3.9), so this is a weighted gather.
    """
    idx = np.asarray(triangles)[frags.tri]  # (P, 3)
    b = frags.bary.astype(attr.dtype, copy=False)
    return (b[:, 0:1] * attr[idx[:, 0]] + b[:, 1:2] * attr[idx[:, 1]]
            + b[:, 2:3] * attr[idx[:, 2]])


def _at_fragments(frags, triangles, values, flat_vertex):
    if values is None:
        return None
    if flat_vertex is not None:
        # GL_FLAT: the provoking vertex's colour, uninterpolated (GL 2.1 §2.14.7).
        return values[np.asarray(flat_vertex)[frags.tri]]
    return interpolate(frags, triangles, values)


def resolve_colors(
    color_buffer: np.ndarray,
    frags: Fragments,
    triangles: np.ndarray,
    primary: np.ndarray,
    secondary: np.ndarray | None = None,
    back_primary: np.ndarray | None = None,
    back_secondary: np.ndarray | None = None,
    flat_vertex: np.ndarray | None = None,
) -> None:
    """Write per-vertex colours (already clamped per vertex) for one rasterize() call.

    ``color_buffer``: (H·W, 4) float32, row 0 = bottom. Back colours are used
    where the fragment's triangle is not front facing; the secondary (separate
    specular) colour is interpolated on its own and added per fragment (§3.9).
    """
    if frags.pixel.size == 0:
        return
    c = _at_fragments(frags, triangles, primary, flat_vertex)
    s = _at_fragments(frags, triangles, secondary, flat_vertex)
    if back_primary is not None:
        back = ~frags.front_facing[frags.tri]
        if np.any(back):
            bf = back[:, None]
            c = np.where(bf, _at_fragments(frags, triangles, back_primary, flat_vertex), c)
            if s is not None and back_secondary is not None:
                s = np.where(bf, _at_fragments(frags, triangles, back_secondary, flat_vertex), s)
    if s is not None:
        c = c + s
    color_buffer[frags.pixel] = np.clip(c, 0.0, 1.0)


# ---------------------------------------------------------------------------
# The core renderer.


@dataclass(frozen=True)
class Camera:
    """A view matrix (world → eye) and a projection (eye → clip), GL conventions."""

    view: np.ndarray = field(default_factory=lambda: np.eye(4))
    projection: np.ndarray | None = None  # None: perspective(fovy, aspect of the image)
    fovy: float = 45.0
    near: float = 0.1
    far: float = 100.0

    def __post_init__(self) -> None:
        v = np.asarray(self.view, dtype=np.float64)
        if v.shape != (4, 4) or not np.all(np.isfinite(v)):
            raise ValueError(f"view must be a finite 4×4 matrix; got shape {v.shape}")
        object.__setattr__(self, "view", v)
        if self.projection is not None:
            p = np.asarray(self.projection, dtype=np.float64)
            if p.shape != (4, 4) or not np.all(np.isfinite(p)):
                raise ValueError(f"projection must be a finite 4×4 matrix; got shape {p.shape}")
            object.__setattr__(self, "projection", p)
        if not 0.0 < self.fovy < 180.0:
            raise ValueError(f"fovy must be in (0, 180) degrees; got {self.fovy!r}")
        if not 0.0 < self.near < self.far:
            raise ValueError(f"near and far must satisfy 0 < near < far; got {self.near!r}, {self.far!r}")

    @classmethod
    def look_at(cls, eye=(0.0, 0.0, 3.0), target=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0),
                fovy: float = 45.0, near: float = 0.1, far: float = 100.0) -> Camera:
        """A perspective camera at ``eye`` looking at ``target`` (gluLookAt + gluPerspective)."""
        return cls(view=transforms.look_at(eye, target, up), fovy=fovy, near=near, far=far)

    def projection_for(self, width: int, height: int) -> np.ndarray:
        if self.projection is not None:
            return self.projection
        return transforms.perspective(self.fovy, width / height, self.near, self.far)


def as_mesh(obj) -> Mesh:
    """A Mesh from a Mesh, a trimesh.Trimesh or a (vertices, triangles[, normals]) tuple."""
    if isinstance(obj, Mesh):
        return obj
    if isinstance(obj, (tuple, list)) and len(obj) in (2, 3):
        return Mesh.from_arrays(*obj)
    try:
        import trimesh
    except ImportError:  # pragma: no cover - trimesh is a dependency
        trimesh = None
    if trimesh is not None and isinstance(obj, trimesh.Trimesh):
        return Mesh.from_trimesh(obj)
    raise ValueError(
        "mesh must be a phong Mesh, a trimesh.Trimesh or a (vertices, triangles) tuple; "
        f"got {type(obj).__name__}"
    )


def _check_size(width, height) -> tuple[int, int]:
    for name, v in (("width", width), ("height", height)):
        if not isinstance(v, (int, np.integer)) or isinstance(v, bool) or not 1 <= v <= 16384:
            raise ValueError(f"{name} must be an integer in [1, 16384]; got {v!r}")
    return int(width), int(height)


def _lights(lights) -> tuple[Light, ...]:
    if isinstance(lights, Light):
        return (lights,)
    lights = tuple(lights)
    for i, lt in enumerate(lights):
        if not isinstance(lt, Light):
            raise ValueError(f"lights[{i}] must be a phong.Light; got {type(lt).__name__}")
    return lights


def _unit(v: np.ndarray) -> np.ndarray:
    n = np.sqrt(np.sum(v * v, axis=-1, keepdims=True))
    return v / np.maximum(n, 1e-30)


class Renderer:
    """Renders meshes at a fixed size, reusing its buffers from frame to frame."""

    def __init__(self, width: int = 512, height: int = 512) -> None:
        self.width, self.height = _check_size(width, height)
        self.target = RasterTarget(self.width, self.height)

    def render(
        self,
        mesh,
        lights: Sequence[Light] | Light = (Light(),),
        material: Material | None = None,
        *,
        camera: Camera | None = None,
        model_matrix: np.ndarray | None = None,
        shading: Shading_ = "phong",
        light_model: LightModel = LightModel(),
        back_material: Material | None = None,
        background: Sequence[float] = (0.0, 0.0, 0.0, 1.0),
        cull: str = "none",
        lights_in_eye_space: bool = False,
        normal_weights: str = "angle",
        terms: bool = True,
    ) -> Frame:
        """Render ``mesh`` (a Mesh, a trimesh.Trimesh or (vertices, triangles)) to a Frame.

        Lights are given in world space (moved to eye space by the camera's view
        matrix) unless ``lights_in_eye_space``. The material defaults to the
        mesh's own (e.g. from an OBJ's MTL), else GL's default material.
        """
        if shading not in SHADINGS:
            raise ValueError(f"shading must be one of {', '.join(SHADINGS)}; got {shading!r}")
        mesh = as_mesh(mesh)
        lights = _lights(lights)
        if material is None:
            material = mesh.material if mesh.material is not None else Material()
        if not isinstance(material, Material):
            raise ValueError(f"material must be a phong.Material; got {type(material).__name__}")
        camera = camera if camera is not None else Camera.look_at()
        bg = np.asarray(background, dtype=np.float32)
        if bg.shape != (4,) or not np.all(np.isfinite(bg)):
            raise ValueError(f"background must be an RGBA colour of 4 finite values; got {background!r}")

        M = np.eye(4) if model_matrix is None else np.asarray(model_matrix, dtype=np.float64)
        if M.shape != (4, 4) or not np.all(np.isfinite(M)):
            raise ValueError("model_matrix must be a finite 4×4 matrix")
        modelview = camera.view @ M
        projection = camera.projection_for(self.width, self.height)
        eye_lights = lights if lights_in_eye_space else tuple(
            lt.transformed(camera.view) for lt in lights)

        # Vertex stage (GL 2.1 §2.11): eye positions, normals by the inverse-transpose.
        V = mesh.vertices
        P4 = V @ modelview[:3, :3].T + modelview[:3, 3]
        P_eye = P4.astype(np.float32)
        clip = (P4 @ projection[:3, :3].T + projection[:3, 3]).astype(np.float64)
        clip = np.concatenate(
            [clip, (P4 @ projection[3, :3] + projection[3, 3])[:, None]], axis=1)
        tris = mesh.triangles

        self.target.clear_depth(1.0)
        frags = rasterize(self.target, clip, tris, viewport=(0, 0, self.width, self.height),
                          cull=cull)

        n_pix = self.width * self.height
        color = np.empty((n_pix, 4), dtype=np.float32)
        color[:] = bg
        term_bufs = {name: np.zeros((n_pix, 4), dtype=np.float32) for name in TERMS} if terms else {}

        back_facing = ~frags.front_facing[frags.tri]
        ctx = dict(P_eye=P_eye, lights=eye_lights, material=material, model=light_model,
                   back_material=back_material)

        if shading == "flat":
            sh, _ = self._shade_flat(mesh, P_eye, modelview, frags, back_facing, ctx)
        elif shading == "gouraud":
            N_eye = self._eye_normals(mesh, modelview, normal_weights)
            sh = self._shade_gouraud(P_eye, N_eye, tris, frags, ctx)
        else:
            N_eye = self._eye_normals(mesh, modelview, normal_weights)
            P = interpolate(frags, tris, P_eye)
            n = _unit(interpolate(frags, tris, N_eye))
            sh = shade(P, n, eye_lights, material, light_model, back_material=back_material,
                       back_facing=back_facing)

        color[frags.pixel] = sh.color
        for name in term_bufs:
            term_bufs[name][frags.pixel] = getattr(sh, name)

        depth = self.target.depth.copy()
        tri_img = np.full(n_pix, -1, dtype=np.int64)
        tri_img[frags.pixel] = frags.tri
        bary_img = np.zeros((n_pix, 3), dtype=np.float32)
        bary_img[frags.pixel] = frags.bary
        H, W = self.height, self.width

        def img(a, k=None):  # GL orientation (row 0 = bottom) → image orientation
            a = a.reshape((H, W) if k is None else (H, W, k))
            return np.ascontiguousarray(a[::-1])

        return Frame(
            color=img(color, 4),
            depth=img(depth.reshape(-1)),
            mask=img(tri_img >= 0),
            triangle=img(tri_img),
            bary=img(bary_img, 3),
            terms={name: img(b, 4) for name, b in term_bufs.items()},
            info=dict(shading=shading, modelview=modelview, projection=projection,
                      eye_lights=eye_lights, material=material, light_model=light_model,
                      back_material=back_material, mesh=mesh, normal_weights=normal_weights),
        )

    # -- the three shading methods ---------------------------------------------

    @staticmethod
    def _eye_normals(mesh: Mesh, modelview: np.ndarray, weights: str) -> np.ndarray:
        n = mesh.normals if mesh.normals is not None else mesh.vertex_normals(weights)
        return _unit(n @ transforms.normal_matrix(modelview).T).astype(np.float32)

    @staticmethod
    def _shade_flat(mesh, P_eye, modelview, frags, back_facing, ctx):
        """Textbook flat shading: one evaluation per visible triangle, face normal at the centroid."""
        from phong.normals import face_normals

        visible, inverse = np.unique(frags.tri, return_inverse=True)
        tri = mesh.triangles[visible]
        centroid = P_eye[tri].mean(axis=1)
        n = face_normals(P_eye.astype(np.float64), tri).astype(np.float32)
        bf = np.zeros(len(visible), dtype=bool)
        bf[inverse] = back_facing
        sh = shade(centroid, n, ctx["lights"], ctx["material"], ctx["model"],
                   back_material=ctx["back_material"], back_facing=bf)
        return _gather(sh, inverse), visible

    @staticmethod
    def _shade_gouraud(P_eye, N_eye, tris, frags, ctx):
        """Lighting at the vertices, clamped there, interpolated (GL's smooth shading)."""
        model = ctx["model"]
        front = shade(P_eye, N_eye, ctx["lights"], ctx["material"], model)
        sh = _interp_shading(front, frags, tris)
        if model.two_side:
            back_v = shade(P_eye, N_eye, ctx["lights"], ctx["material"], model,
                           back_material=ctx["back_material"], back_facing=True)
            back = _interp_shading(back_v, frags, tris)
            sel = (~frags.front_facing[frags.tri])[:, None]
            sh = Shading(**{k: np.where(sel, getattr(back, k), getattr(sh, k))
                            for k in Shading.__dataclass_fields__})
        return sh


def _gather(sh: Shading, index: np.ndarray) -> Shading:
    return Shading(**{k: getattr(sh, k)[index] for k in Shading.__dataclass_fields__})


def _interp_shading(sh: Shading, frags: Fragments, tris: np.ndarray) -> Shading:
    out = {k: interpolate(frags, tris, getattr(sh, k)) for k in Shading.__dataclass_fields__
           if k not in ("color", "primary")}
    primary = interpolate(frags, tris, sh.primary)
    out["primary"] = primary
    out["color"] = np.clip(primary + out["secondary"], 0.0, 1.0)
    return Shading(**out)


def render(mesh, lights: Sequence[Light] | Light = (Light(),), material: Material | None = None,
           *, width: int = 512, height: int = 512, **kw) -> Frame:
    """Render ``mesh`` once; see :meth:`Renderer.render` for the options."""
    return Renderer(width, height).render(mesh, lights, material, **kw)


# ---------------------------------------------------------------------------
# Per-fragment inputs of a rendered Frame (used by phong.explain).
#
# These recompute, for chosen pixels of a Frame, exactly what Renderer.render
# computed there: same vertex stage on the full vertex arrays (a BLAS product
# of a subset could round differently), same shading path. Added for `phong
# explain`; they mirror render()'s vertex stage line for line, and
# tests/test_explain.py checks that the result equals the pixels written.


def vertex_stage(mesh: Mesh, modelview: np.ndarray,
                 projection: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eye-space positions (V, 3) float32 and clip coordinates (V, 4) float64, as render() makes them."""
    V = mesh.vertices
    P4 = V @ modelview[:3, :3].T + modelview[:3, 3]
    clip = (P4 @ projection[:3, :3].T + projection[:3, 3]).astype(np.float64)
    clip = np.concatenate([clip, (P4 @ projection[3, :3] + projection[3, 3])[:, None]], axis=1)
    return P4.astype(np.float32), clip


def eye_normals(mesh: Mesh, modelview: np.ndarray, weights: str = "angle") -> np.ndarray:
    """Unit eye-space vertex normals (V, 3) float32 as Gouraud and Phong shading use them."""
    return Renderer._eye_normals(mesh, modelview, weights)


def flat_inputs(P_eye: np.ndarray, triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Where flat shading lights each triangle (K, 3): its eye-space centroid and unit face normal."""
    from phong.normals import face_normals

    tri = np.asarray(triangles)
    centroid = P_eye[tri].mean(axis=1)
    n = face_normals(P_eye.astype(np.float64), tri).astype(np.float32)
    return centroid, n


def frame_fragments(frame: Frame, xy: np.ndarray) -> Fragments:
    """The fragments a Frame holds at image pixels ``xy`` (K, 2) as (x, y), row 0 = top.

    Pixels must be covered (``frame.mask``). Triangle ids and barycentrics come
    from the Frame; ``front_facing`` (T,) is the rasterizer's own, recomputed by
    rasterizing just those triangles (facing is decided per input triangle), and
    True for the others.
    """
    xy = np.atleast_2d(np.asarray(xy, dtype=np.int64))
    H, W = frame.height, frame.width
    if xy.ndim != 2 or xy.shape[1] != 2:
        raise ValueError(f"xy must be (K, 2) pixel coordinates (x, y); got shape {xy.shape}")
    x, y = xy[:, 0], xy[:, 1]
    if np.any((x < 0) | (x >= W) | (y < 0) | (y >= H)):
        raise ValueError(f"pixels must lie in x in [0, {W - 1}], y in [0, {H - 1}]; got {xy.tolist()}")
    tri = frame.triangle[y, x]
    if np.any(tri < 0):
        bad = xy[np.flatnonzero(tri < 0)[0]].tolist()
        raise ValueError(f"pixel {tuple(bad)} is background: no triangle covers it")
    mesh = frame.info["mesh"]
    _, clip = vertex_stage(mesh, frame.info["modelview"], frame.info["projection"])
    visible = np.unique(tri)
    target = RasterTarget(W, H)
    sub = rasterize(target, clip, mesh.triangles[visible], viewport=(0, 0, W, H))
    front = np.ones(len(mesh.triangles), dtype=bool)
    front[visible] = sub.front_facing
    pixel = (H - 1 - y) * W + x  # GL window orientation, row 0 = bottom
    return Fragments(pixel=pixel, tri=tri.astype(np.int64), bary=frame.bary[y, x],
                     depth=frame.depth[y, x], front_facing=front)


def shade_fragments(frame: Frame, frags: Fragments) -> Shading:
    """The Shading (P rows) render() computed for ``frags`` of ``frame``, by the same code path."""
    info = frame.info
    mesh, modelview = info["mesh"], info["modelview"]
    P_eye, _ = vertex_stage(mesh, modelview, info["projection"])
    tris = mesh.triangles
    back_facing = ~frags.front_facing[frags.tri]
    ctx = dict(P_eye=P_eye, lights=info["eye_lights"], material=info["material"],
               model=info["light_model"], back_material=info["back_material"])
    shading = info["shading"]
    if shading == "flat":
        sh, _ = Renderer._shade_flat(mesh, P_eye, modelview, frags, back_facing, ctx)
        return sh
    N_eye = eye_normals(mesh, modelview, info["normal_weights"])
    if shading == "gouraud":
        return Renderer._shade_gouraud(P_eye, N_eye, tris, frags, ctx)
    P = interpolate(frags, tris, P_eye)
    n = _unit(interpolate(frags, tris, N_eye))
    return shade(P, n, ctx["lights"], ctx["material"], ctx["model"],
                 back_material=ctx["back_material"], back_facing=back_facing)
