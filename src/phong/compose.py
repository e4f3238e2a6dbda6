"""Several parts, each with its own material, drawn into one frame with one depth buffer;
per-vertex colours through GL's colour material; N×N supersampling.

The core renderer draws one mesh with one material. A multi-material asset (OBJ
``usemtl`` groups, glTF primitives, a scene's objects) is drawn part by part with the
same camera, and the parts are merged by window depth with GL's ``GL_LESS`` test in
drawing order (an earlier part keeps a pixel on a tie, as one depth buffer would), so
the result is the frame one shared depth buffer gives.

Colour material (GL 2.1 §2.14.3, glColorMaterial's default mode
``GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE``): a part with vertex colours c has its
material's (and its back material's) ambient and diffuse replaced by c, per point lit:
Gouraud lights each vertex with its colour; Phong interpolates c with P and n and lights
each pixel; flat lights the centroid with the mean of the three vertex colours (the
colour at the centroid).
Specular, emission and shininess stay the material's. A texture (``Mesh.texture``)
modulates the colour-material lit primary colour as in the core renderer (GL_MODULATE,
then the secondary colour added).

Antialiasing (:func:`downsample`): the image is rendered at N·W × N·H and each output
pixel is the mean of its N×N samples (a box filter over the pixel's square; the samples
at the sub-pixel centres ((i + ½)/N, (j + ½)/N)). For a straight edge the coverage it
gives differs from the pixel's exact area coverage by at most 1/N (each of the N sample
rows is off by less than one sample in N).
"""

from __future__ import annotations

import dataclasses
import warnings
from collections.abc import Sequence

import numpy as np

from phong.frame import TERMS, Frame, to_rgba8
from phong.lighting import PIXEL_PRECISION, Light, LightModel, Material, shade
from phong.mesh import Mesh, _unit_rows
from phong.transforms import normal_matrix

__all__ = ["Part", "render_parts", "downsample", "MAX_ANTIALIAS"]

MAX_ANTIALIAS = 8


@dataclasses.dataclass(frozen=True)
class Part:
    """One mesh to draw with its material (None: the mesh's own, else GL's default) and
    its back material (None: the front one) for two-sided lighting."""

    mesh: Mesh
    material: Material | None = None
    back_material: Material | None = None


def _gather(attr: np.ndarray, tris: np.ndarray, tri: np.ndarray, bary: np.ndarray) -> np.ndarray:
    """Σ_k bary_k · attr[tris[tri, k]]: per-vertex attributes at fragments (perspective-correct
    weights from the rasterizer)."""
    idx = tris[tri]
    return np.einsum("fk,fkc->fc", bary.astype(np.float64), attr[idx])


def _color_material(frame: Frame, mesh: Mesh, material: Material, shading: str,
                    normal_weights: str, background: np.ndarray, terms: bool,
                    back_material: Material | None = None) -> Frame:
    """``frame`` re-lit with the mesh's vertex colours as ambient and diffuse of the front
    and back materials (glColorMaterial's default GL_FRONT_AND_BACK; see module doc)."""
    info = frame.info
    lights: Sequence[Light] = info["eye_lights"]
    model: LightModel = info["light_model"]
    MV = info["modelview"]
    front_facing = info["front_facing"]
    pixel, tri, bary = frame.fragments
    H, W = frame.height, frame.width
    tris = mesh.triangles
    P_eye = mesh.vertices @ MV[:3, :3].T + MV[:3, 3]
    n = mesh.normals if mesh.normals is not None else mesh.vertex_normals(normal_weights)
    N_eye = _unit_rows(n @ normal_matrix(MV).T)
    c = mesh.colors

    def mat(colors, m=material):
        return dataclasses.replace(m, ambient=colors, diffuse=colors)

    def back_mat(colors):
        return None if back_material is None else mat(colors, back_material)

    back = ~front_facing[tri]
    want_terms = terms
    texture = info.get("texture")

    def result(sh):
        col = sh.primary + sh.secondary if model.separate_specular else sh.color
        out = {"color": np.clip(col, 0.0, 1.0)}
        if texture is not None:  # textured: GL_MODULATE of the primary, then + secondary
            out["primary"], out["secondary"] = sh.primary, sh.secondary
        if want_terms:
            out.update({k: getattr(sh, k) for k in TERMS})
        return out

    if shading == "gouraud":
        front = result(shade(P_eye, N_eye, lights, mat(c), model))
        per_vertex = {k: v.astype(np.float64) for k, v in front.items()}
        vals = {k: _gather(v, tris, tri, bary) for k, v in per_vertex.items()}
        if model.two_side and back.any():
            bk = result(shade(P_eye, N_eye, lights, mat(c), model, back_material=back_mat(c),
                              back_facing=True))
            for k in vals:
                vals[k][back] = _gather(bk[k].astype(np.float64), tris, tri[back], bary[back])
    elif shading == "phong":
        P = _gather(P_eye, tris, tri, bary)
        nf = _unit_rows(_gather(N_eye, tris, tri, bary))
        cf = np.clip(_gather(c, tris, tri, bary), 0.0, 1.0)
        vals = result(shade(P, nf, lights, mat(cf), model, back_material=back_mat(cf),
                            back_facing=back, precision=PIXEL_PRECISION))
    else:  # flat: the centroid, its face normal, the colour there
        seen, inverse = np.unique(tri, return_inverse=True)
        corners = P_eye[tris[seen]]
        centroid = corners.mean(axis=1)
        fn = _unit_rows(np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]))
        ct = c[tris[seen]].mean(axis=1)
        per_tri = result(shade(centroid, fn, lights, mat(ct), model, back_material=back_mat(ct),
                               back_facing=~front_facing[seen]))
        vals = {k: v[inverse] for k, v in per_tri.items()}

    if texture is not None:
        from phong.pipeline.texturing import modulate

        texel = info["texels"]()[::-1].reshape(-1, 4)[pixel]  # GL order, as ``pixel``
        vals["color"] = modulate(vals["primary"], vals["secondary"], texel, texture.stage)

    def image(values, fill):
        img = np.empty((H * W, 4), np.float32)
        img[:] = fill
        img[pixel] = values
        return img.reshape(H, W, 4)[::-1]

    color = image(vals["color"], background)
    term_images = {k: image(vals[k], 0.0) for k in TERMS} if terms else {}
    return Frame(color=color, depth=frame.depth, fragments=frame.fragments,
                 terms=term_images, info=dict(info, colors=True), width=W, height=H)


def render_parts(parts: Sequence[Part | Mesh], lights: Sequence[Light] | Light, *, camera,
                 width: int, height: int, shading: str = "phong",
                 light_model: LightModel = LightModel(), background=(0.0, 0.0, 0.0, 1.0),
                 cull: str = "none", normal_weights: str = "angle", terms: bool = False,
                 antialias: int = 1, renderer=None, textures: bool = True) -> Frame:
    """Draw ``parts`` in order into one frame sharing one depth buffer (see module doc).

    One part without vertex colours is the core renderer's own frame. ``antialias`` N:
    N×N supersampling (box filter); the frame then has ``info["coverage"]`` and no
    fragments. Each part's texture (``Mesh.texture``) is applied unless ``textures`` is
    False.
    """
    from phong.pipeline import Renderer

    if isinstance(antialias, bool) or not isinstance(antialias, (int, np.integer)) or \
            not 1 <= antialias <= MAX_ANTIALIAS:
        raise ValueError(f"antialias must be an integer in [1, {MAX_ANTIALIAS}]; got {antialias!r}")
    parts = [p if isinstance(p, Part) else Part(p) for p in parts]
    if not parts:
        raise ValueError("parts must hold at least one mesh; got none")
    bg = np.asarray(background, dtype=np.float32)
    if antialias > 1:
        big = render_parts(parts, lights, camera=camera, width=width * antialias,
                           height=height * antialias, shading=shading, light_model=light_model,
                           background=background, cull=cull, normal_weights=normal_weights,
                           terms=terms, antialias=1, textures=textures)
        return downsample(big, antialias)
    if renderer is None or (renderer.width, renderer.height) != (width, height):
        renderer = Renderer(width, height)
    frames = []
    for part in parts:
        material = part.material if part.material is not None else (
            part.mesh.material if part.mesh.material is not None else Material())
        with warnings.catch_warnings():  # the colours are applied below
            warnings.filterwarnings("ignore", "the mesh has vertex colours")
            f = renderer.render(part.mesh, lights, material, camera=camera, shading=shading,
                                light_model=light_model, back_material=part.back_material,
                                background=background, cull=cull,
                                normal_weights=normal_weights, terms=terms,
                                texture=None if textures else False)
        if part.mesh.colors is not None:
            f = _color_material(f, part.mesh, material, shading, normal_weights, bg, terms,
                                part.back_material)
        if len(parts) == 1:
            return f
        frames.append(f)
    return _merge(frames, [len(p.mesh.triangles) for p in parts], bg, terms)


def _merge(frames: list[Frame], tri_counts: list[int], bg: np.ndarray, terms: bool) -> Frame:
    """The frames' pixels merged by depth (GL_LESS in order: earlier frames win ties)."""
    H, W = frames[0].height, frames[0].width
    zbuf = np.full((H, W), np.inf, np.float32)
    color = np.empty((H, W, 4), np.float32)
    color[:] = bg
    tri = np.full((H, W), -1, np.int64)
    bary = np.zeros((H, W, 3), np.float32)
    term_images = {k: np.zeros((H, W, 4), np.float32) for k in TERMS} if terms else {}
    offset = 0
    for f, count in zip(frames, tri_counts, strict=True):
        win = f.mask & (f.depth < zbuf)
        color[win] = f.color[win]
        zbuf[win] = f.depth[win]
        tri[win] = f.triangle[win] + offset
        bary[win] = f.bary[win]
        for k in term_images:
            term_images[k][win] = f.terms[k][win]
        offset += count
    drawn = tri >= 0
    depth = np.where(drawn, zbuf, np.float32(1.0)).astype(np.float32)
    gl = drawn[::-1].reshape(-1)  # GL orientation: row 0 = bottom
    pixel = np.flatnonzero(gl)
    fragments = (pixel, tri[::-1].reshape(-1)[pixel], bary[::-1].reshape(-1, 3)[pixel])
    info = dict(frames[0].info, parts=len(frames))
    return Frame(color=color, depth=depth, fragments=fragments, terms=term_images, info=info,
                 rgba8=lambda fr: to_rgba8(fr.color), width=W, height=H)


def downsample(frame: Frame, n: int) -> Frame:
    """The box-filtered frame: each pixel the mean of its n×n samples (colour, terms, depth
    min); ``info["coverage"]`` (H, W) is the fraction of samples a triangle covers."""
    H, W = frame.height // n, frame.width // n

    def box(a):
        return a.reshape(H, n, W, n, *a.shape[2:]).mean(axis=(1, 3), dtype=np.float64)

    color = box(frame.color).astype(np.float32)
    coverage = box(frame.mask.astype(np.float64))
    depth = frame.depth.reshape(H, n, W, n).min(axis=(1, 3))
    term_images = {k: box(v).astype(np.float32) for k, v in frame.terms.items()}
    info = dict(frame.info, coverage=coverage, antialias=n)

    def no_fragments():
        raise ValueError("an antialiased frame has no single fragment per pixel "
                         "(render with antialias=1 for fragments, mask or explain)")

    out = Frame(color=color, depth=depth, fragments=no_fragments, terms=term_images, info=info,
                rgba8=lambda fr: to_rgba8(fr.color), width=W, height=H)
    out.__dict__["mask"] = coverage > 0.0
    return out
