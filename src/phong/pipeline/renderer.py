"""The rendering pipeline: transform → rasterize → light → resolve.

Flat, Gouraud and Phong shading differ only in *where* the lighting equation
(:func:`phong.lighting.shade_lanes`) is evaluated: once per triangle (face normal at
the centroid), once per vertex (colours clamped, then interpolated perspective-
correctly, GL 2.1 §3.5.1), or once per visible pixel (eye position and normal
interpolated, n renormalized). The rasterizer resolves visibility first (a visibility
buffer), so each visible pixel is shaded exactly once; the image is then written
straight from it (:mod:`phong._image`), and the per-fragment arrays and per-term
images are made only when a Frame is asked for them. A Gouraud or flat RGBA8 image with
a facing culled is drawn forward-shaded instead, rasterized and coloured in one pass
(:mod:`phong.pipeline.resolve.forward`), when it is the first thing read.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from phong import transforms
from phong.frame import TERMS, Frame
from phong.mesh import Mesh
from phong.pipeline import framebuffer as _framebuffer
from phong.pipeline import vertex as _vertex
from phong.pipeline.light import (
    MAX_SHININESS,
    PIXEL_PRECISION,
    Light,
    LightModel,
    Material,
    Shading,
    shade,
    uniform_tables,
)
from phong.pipeline.light import lanes as _lanes
from phong.pipeline.raster import Fragments, RasterTarget, _clip
from phong.pipeline.raster import _kernels as _raster_kernels
from phong.pipeline.raster.core import binned, visibility_pass
from phong.pipeline.resolve import forward as _forward
from phong.pipeline.resolve import fragments as _resolve
from phong.pipeline.resolve import image as _image
from phong.pipeline.resolve import winners as _winners
from phong.runtime import warmup as _warmup
from phong.runtime.threads import fill
from phong.texture import Texture

Shading_ = Literal["flat", "gouraud", "phong"]
SHADINGS = ("flat", "gouraud", "phong")

__all__ = ["Camera", "Renderer", "render", "interpolate", "resolve_colors", "SHADINGS",
           "vertex_color_table", "material_at_fragments", "phong_fragment_colors"]


# ---------------------------------------------------------------------------
# Resolve: what the GL layer and the core renderer share.


def interpolate(frags: Fragments, triangles: np.ndarray, attr: np.ndarray) -> np.ndarray:
    """Per-vertex attributes (V, k) at each fragment, (P, k) float32, perspective-correct.

    ``frags.bary`` already holds the perspective-correct weights of the original
    triangle's vertices (GL 2.1 §3.5.1, eq. 3.9), so this is a weighted gather.
    """
    return _resolve.interpolate(frags.tri, frags.bary, triangles, attr)


def vertex_color_table(primary: np.ndarray, secondary: np.ndarray | None = None,
                       back_primary: np.ndarray | None = None,
                       back_secondary: np.ndarray | None = None) -> np.ndarray:
    """One attribute array of per-vertex colours: [primary | secondary] for the front
    vertices, then (with back colours) the same for the back ones (vertex i → V + i)."""
    cols = [primary] if secondary is None else [primary, secondary]
    attr = np.concatenate(cols, axis=1) if len(cols) > 1 else primary
    if back_primary is not None:
        back_cols = [back_primary] if secondary is None else [
            back_primary, back_secondary if back_secondary is not None else secondary]
        attr = np.concatenate([attr, np.concatenate(back_cols, axis=1)], axis=0)
    return attr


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
    specular) colour is interpolated on its own and added per fragment (§3.9);
    with ``flat_vertex`` (T,) each triangle takes its provoking vertex's colour
    uninterpolated (GL_FLAT, §2.14.7).
    """
    if frags.pixel.size == 0:
        return
    triangles = np.asarray(triangles, dtype=np.int64)
    V = primary.shape[0]
    attr = vertex_color_table(primary, secondary, back_primary, back_secondary)
    # back-facing triangles index the back copy (vertex i → V + i)
    offset = None if back_primary is None else np.where(frags.front_facing, 0, V).astype(np.int64)
    if flat_vertex is not None:
        provoking = np.asarray(flat_vertex, dtype=np.int64)
        if offset is not None:
            provoking = provoking + offset
        c = _resolve.gather(provoking[frags.tri], attr)
    else:
        tris = triangles if offset is None else triangles + offset[:, None]
        c = _resolve.interpolate(frags.tri, frags.bary, tris, attr)
    if secondary is not None:
        c = c[:, :4] + c[:, 4:]
    _resolve.scatter(frags.pixel, c, color_buffer)


def prepare_winners() -> None:
    """Before the first :func:`resolve_winners` of a process (the GL layer's opaque flush):
    on a cold cache, a helper process compiles the vertex lighting, ``winner_tiles`` and
    the RGBA8 read-back (framebuffer.rgba8) while this one compiles the deferred transform
    and the visibility pass (runtime.warmup)."""
    _warmup.start("winners")


def resolve_winners(
    color_buffer: np.ndarray,
    vis,
    triangles: np.ndarray,
    primary: np.ndarray,
    secondary: np.ndarray | None = None,
    back_primary: np.ndarray | None = None,
    back_secondary: np.ndarray | None = None,
    flat_vertex: np.ndarray | None = None,
) -> None:
    """:func:`resolve_colors` of the winners of a raster.core.Visibility ``vis``, written
    straight from the visibility buffer (phong.pipeline.resolve.winners): the same bits,
    without the Fragments arrays; pixels nobody won keep their colour."""
    attr = vertex_color_table(primary, secondary, back_primary, back_secondary)
    _winners.write_colors(color_buffer, vis, triangles, attr, primary.shape[0],
                          back_primary is not None, flat_vertex)


_MATERIAL_COLORS = ("ambient", "diffuse", "specular", "emission")


def material_at_fragments(frags: Fragments, triangles: np.ndarray, m: Material,
                          build=Material) -> Material:
    """A material given per vertex (colours (V, 4), shininess (V,)) at the fragments,
    interpolated perspective-correctly (uniform parts stay uniform; shininess clamped to
    GL's range). ``build`` makes the Material (the GL layer's accepts non-finite values)."""
    kw = {}
    for f in _MATERIAL_COLORS:
        v = np.asarray(getattr(m, f))
        kw[f] = interpolate(frags, triangles, v) if v.ndim == 2 else v
    s = np.asarray(m.shininess)
    kw["shininess"] = (np.clip(interpolate(frags, triangles, s[:, None])[:, 0], 0, MAX_SHININESS)
                       if s.ndim == 1 else float(s))
    return build(**kw)


def phong_fragment_colors(frags: Fragments, triangles: np.ndarray, P: np.ndarray, n: np.ndarray,
                          lights, front: Material, back: Material, model: LightModel,
                          build=Material, terms: bool = False):
    """Per-pixel (Phong) lighting of a GL draw's fragments, clamped colours (F, 4): eye
    position, normal and material per vertex interpolated, n renormalised, lit in
    PIXEL_PRECISION as the core renderer's Phong pixels (GL_PHONG_WIN); ``build`` as in
    :func:`material_at_fragments`. ``terms``: (primary, secondary or None) clamped apart
    instead, for texturing between them (the colour sum, GL 2.1 §3.9)."""
    Pf, nf = _resolve.position_normal(frags.tri, frags.bary, triangles, P, n)
    front = material_at_fragments(frags, triangles, front, build)
    back_facing = None
    back_m = None
    if model.two_side:
        back_facing = ~frags.front_facing[frags.tri]
        back_m = material_at_fragments(frags, triangles, back, build)
    sh = shade(Pf, nf, lights, front, model, back_material=back_m, back_facing=back_facing,
               precision=PIXEL_PRECISION)
    if terms:
        if model.separate_specular:
            return np.clip(sh.primary, 0.0, 1.0), np.clip(sh.secondary, 0.0, 1.0)
        return np.clip(sh.color, 0.0, 1.0), None
    c = sh.primary + sh.secondary if model.separate_specular else sh.color
    return np.clip(c, 0.0, 1.0)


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

    @classmethod
    def fit(cls, mesh, **kw) -> Camera:
        """A camera framing ``mesh`` (or bounds (2, 3)) whole: orbit angles, up, ortho, size
        (see :func:`phong.camera.fit_view`)."""
        from phong.camera import fit_view

        return cls(**fit_view(mesh, **kw))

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


def _texturing():
    """phong.pipeline.texturing, imported when a frame is textured: it and the fragment
    stage it samples with define ~75 kernels an untextured first image does not need."""
    from phong.pipeline import texturing

    return texturing


def _texture_of(mesh: Mesh, texture) -> Texture | None:
    """The texture a render applies: the mesh's (None), none (False) or the one given."""
    if texture is None:
        return mesh.texture
    if texture is False:
        return None
    if not isinstance(texture, Texture):
        raise ValueError(f"texture must be a phong.Texture, None (the mesh's) or False (none); "
                         f"got {type(texture).__name__}")
    if mesh.uv is None:
        raise ValueError("texture needs texture coordinates: the mesh has no uv (give "
                         "Mesh(..., uv=(N, 2) array))")
    return texture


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


class Renderer:
    """Renders meshes at a fixed size, reusing its buffers from frame to frame."""

    def __init__(self, width: int = 512, height: int = 512) -> None:
        self.width, self.height = _check_size(width, height)
        self.target = RasterTarget(self.width, self.height)
        self._last = _LastInputs()
        self._depth_taken = False  # the last frame kept the target's depth buffer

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
        texture: Texture | bool | None = None,
    ) -> Frame:
        """Render ``mesh`` (a Mesh, a trimesh.Trimesh or (vertices, triangles)) to a Frame.

        Lights are given in world space unless ``lights_in_eye_space``: moved to eye
        space by the camera's view matrix as ``glLightfv`` under it moves them, the
        position and spot direction stored as float32 (GL 2.1 §2.14.1; Mesa and phong.gl
        store them so). The material defaults to the
        mesh's own (e.g. from an OBJ's MTL), else GL's default material.
        ``texture``: None uses the mesh's (``mesh.texture``, e.g. an MTL ``map_Kd``), False
        draws without it, a :class:`phong.Texture` replaces it (sampled at ``mesh.uv``); the
        lit colour is modulated by the texel (GL_MODULATE) before the secondary colour is
        added (GL_SEPARATE_SPECULAR_COLOR keeps highlights white). ``terms`` are the
        lighting terms before texturing.
        """
        if shading not in SHADINGS:
            raise ValueError(f"shading must be one of {', '.join(SHADINGS)}; got {shading!r}")
        mesh = as_mesh(mesh)
        if mesh.colors is not None:  # said, not silently dropped
            import warnings

            warnings.warn("the mesh has vertex colours, which Renderer.render does not apply "
                          "(one material); phong.compose.render_parts and phong.Scene apply "
                          "them as GL's colour material", stacklevel=2)
        lights = _lights(lights)
        tex = _texture_of(mesh, texture)
        if material is None:
            material = mesh.material if mesh.material is not None else Material()
        if not isinstance(material, Material):
            raise ValueError(f"material must be a phong.Material; got {type(material).__name__}")
        camera = camera if camera is not None else Camera.look_at()
        bg = self._last.background(background)
        if self._depth_taken:  # a free depth buffer, taken now rather than when the last
            # frame took its own: that one again if the frame was dropped (RasterTarget.reuse)
            self.target.depth = None
            self.target.depth = self.target.reuse("depth", (self.height, self.width),
                                                  np.float32)
            self._depth_taken = False

        if model_matrix is None:
            M = _EYE4
        else:
            M = np.asarray(model_matrix, dtype=np.float64)
            if M.shape != (4, 4) or not np.all(np.isfinite(M)):
                raise ValueError("model_matrix must be a finite 4×4 matrix")
        modelview = camera.view @ M
        projection = camera.projection_for(self.width, self.height)
        # cold cache: a helper process compiles the later kernels (a forward-shaded image's
        # when it will most likely be one: see _forward_pays), the lighting kernels' plain
        # specialization unless this frame has a spot cone or a fractional shininess (and
        # GL's default light model's unless it has another), the tile kernels' narrow one
        # unless this frame likely needs the wide one
        _warmup.start(f"{shading}_forward" if shading != "phong" and tex is None
                      and str(cull).lower() != "none" else shading,
                      general=lambda: _general_lighting(lights, material, back_material),
                      model=lambda: _lanes.model(_lanes.model_flags(light_model)) is not None,
                      wide=lambda: _wide_boxes(mesh, modelview, projection, self.width,
                                               self.height))
        eye_lights = lights if lights_in_eye_space else self._last.eye_lights(lights, camera.view)

        # Phong reads every vertex's eye position and normal; flat and Gouraud compute
        # them when needed (_EyeSpace), Gouraud only at the vertices it lights
        eye = _EyeSpace(mesh, modelview, normal_weights)
        vis_room = None
        if shading == "phong":  # into the target's buffers: the next frame reuses them
            # instead of allocating its own beside the freed ones; N (V, 3) float32 and
            # the visibility buffer, if it fits, go where the clip coordinates were (dead
            # once binned: 12 + 20 of their 32 bytes a vertex)
            V = mesh.vertices.shape[0]
            clip = self.target.reuse("clip_N", (V, 4), np.float64)
            room = clip.reshape(-1).view(np.float32)
            eye.n_out = room[:3 * V].reshape(V, 3)
            vis_room = room[3 * V:].view(np.int32)
            eye.P, clip = vertex_stage(mesh, modelview, projection, out=(
                self.target.reuse("eye_P", (V, 3), np.float32), clip))
        else:  # eye=False; Gouraud's placeholder float64 as _EyeSpace.lit's eye positions,
            # so that a first image compiles one specialization of the vertex kernel, not two
            clip = _vertex.positions(mesh.vertices, modelview, projection, eye=False,
                                     eye_dtype=np.float64 if shading == "gouraud"
                                     else np.float32)[1]
        tris = mesh.triangles

        scene = _Scene(eye, eye_lights, material, light_model, back_material, self.target,
                       self._last)
        early: list = []

        def light_vertices(b) -> None:
            """Gouraud's vertex lighting when it needs only setup's status (the vertices
            of triangles drawn): on this thread while the others start rasterizing."""
            if _light_all_vertices(eye.V, _image.covered_bound(b)):
                early.append(scene.image_inputs(shading, mesh, b, bg, light_all=True))

        b = binned(self.target, clip, tris, viewport=(0, 0, self.width, self.height),
                   cull=cull, indices_checked=True,  # a Mesh checks its indices
                   clear_depth=1.0)
        del clip  # (V, 4) float64: not needed past the rasterizer, freed before lighting
        H, W = self.height, self.width
        target = self.target
        # The frame keeps the depth buffer itself (no copy); the next frame takes a free
        # one, which it clears first (see RasterTarget.reuse).
        depth = target.depth
        self._depth_taken = True
        # Forward-shaded (an opaque Gouraud or flat RGBA8 image, _forward_pays): nothing
        # per pixel is computed here. The RGBA8 image, read first, is drawn in one pass
        # with the depth buffer and no visibility buffer (resolve.forward); read first,
        # anything else runs the visibility pass, as the two-pass path does, and the image
        # then comes from it. Either way the bits are the same (a pixel's colour is a
        # function of its winning triangle and position).
        state: dict = {}
        forward = (shading != "phong" and tex is None and _forward_pays(b, cull)
                   and (shading == "flat" or not light_model.separate_specular)
                   and scene.tables() is not None)
        # Phong's RGBA8 image, read first: rasterized and lit band by band, the visibility
        # buffer never in memory (image.draw_bands); anything else read first, the two
        # passes, as when the cache is cold and the warm-up helper has not yet compiled
        # lit_bands (its last kernel: a cold first image takes the two passes' kernels)
        banded = (shading == "phong" and tex is None and _BANDS is not False
                  and _image.bands_fit(b) and scene.tables() is not None
                  and _warmup.ready(_image.lit_bands))
        if not (forward or banded):
            state["vis"] = visibility_pass(
                target, b, depth,
                during=light_vertices if shading == "gouraud" and tex is None else None,
                vis_room=vis_room)
            if early:
                state["inputs"] = early[0]
            else:
                state["inputs"] = scene.image_inputs(shading, mesh, state["vis"], bg) \
                    if tex is None else None

        def get_vis():
            """The visibility buffer, its pass run now if it was not (a forward frame's
            late one writes a scratch depth buffer: the frame's holds the same values)."""
            if "vis" not in state:
                d = (target.scratch("late_depth", (H, W), np.float32) if "drawn" in state
                     else depth)
                state["vis"] = visibility_pass(target, b, d, vis_room=vis_room)
            return state["vis"]

        def get_inputs():
            if "inputs" not in state:
                state["inputs"] = scene.image_inputs(shading, mesh, get_vis(), bg)
            return state["inputs"]

        def get_depth():
            if "drawn" not in state:
                get_vis()
            return depth[::-1]

        def img(a, k):  # GL orientation (row 0 = bottom) → image orientation, a view
            return a.reshape((H, W, k))[::-1]

        frags_cache: list[Fragments] = []

        def fragments() -> Fragments:
            if not frags_cache:
                frags_cache.append(get_vis().fragments(target))
            return frags_cache[0]

        texel_cache: list[np.ndarray] = []

        def texel_buffer() -> np.ndarray:
            """(H·W, 4) float32, GL order: the texel at each covered pixel (texturing)."""
            if not texel_cache:
                texcoord = np.zeros((mesh.uv.shape[0], 4), np.float32)
                texcoord[:, :2], texcoord[:, 3] = mesh.uv, 1.0
                texel_cache.append(_texturing().texels(get_vis(), tris, texcoord, tex.stage))
            return texel_cache[0]

        def per_fragment(want) -> dict[str, np.ndarray]:
            frags = fragments()
            if shading == "flat":
                return scene.flat(mesh, frags, want)
            method = scene.gouraud if shading == "gouraud" else scene.phong
            return method(tris, frags, want)

        def color():
            buf = target.reuse("color", (H * W, 4), np.float32)
            inputs = get_inputs()
            if inputs is not None:
                _image.draw(get_vis(), inputs, out_color=buf)
            elif tex is not None:  # texturing (§3.8) of the winners, then the colour sum
                frags = fragments()
                vals = per_fragment(("primary", "secondary"))
                texel = texel_buffer()[frags.pixel]
                _fill_rgba(buf, bg)
                _resolve.scatter(frags.pixel, _texturing().modulate(
                    vals["primary"], vals["secondary"], texel, tex.stage), buf)
            else:  # per-point materials: through the fragments
                _fill_rgba(buf, bg)
                _resolve.scatter(fragments().pixel, per_fragment(("color",))["color"], buf)
            return img(buf, 4)

        def rgba8(frame: Frame) -> np.ndarray:
            out = target.reuse("rgba8", (H, W, 4), np.uint8)
            if "vis" not in state and banded:  # Phong: every vertex lit per pixel anyway
                state["inputs"] = scene.image_inputs(shading, mesh, b, bg)
                _image.draw_bands(b, state["inputs"], depth, out)
                state["drawn"] = True
                return out
            if "vis" not in state:  # forward: lit first (what setup drew), then one pass
                state["inputs"] = scene.image_inputs(shading, mesh, b, bg, light_all=True)
                _forward.draw(b, state["inputs"], depth, out)
                state["drawn"] = True
                return out
            inputs = get_inputs()
            if inputs is None:
                return _resolve.rgba8(frame.color[::-1], out=out)
            _image.draw(get_vis(), inputs, out_rgba8=out)
            return out

        def term_images() -> dict[str, np.ndarray]:
            out = per_fragment(TERMS)
            images = {}
            for name in TERMS:
                buf = target.reuse("term_" + name, (H * W, 4), np.float32)
                fill(buf, np.float32(0.0))
                _resolve.scatter(fragments().pixel, out[name], buf, clamp=False)
                images[name] = img(buf, 4)
            return images

        def fragment_arrays():
            f = fragments()
            return f.pixel, f.tri, f.bary

        return Frame(
            width=W, height=H,
            color=color,
            depth=depth[::-1] if "vis" in state else get_depth,
            fragments=fragment_arrays,
            terms=term_images if terms else {},
            info=dict(shading=shading, modelview=modelview, projection=projection,
                      eye_lights=eye_lights, material=material, light_model=light_model,
                      back_material=back_material, mesh=mesh, normal_weights=normal_weights,
                      front_facing=b.front_facing, texture=tex,
                      texels=None if tex is None else (lambda: img(texel_buffer(), 4))),
            rgba8=rgba8,
        )


def _fill_rgba(buf: np.ndarray, rgba: np.ndarray) -> None:
    """buf (N, 4) float32 C-contiguous ← the colour rgba (4,) float32 in every row, bit for bit.

    Filled as 16-byte complex128 scalars: a plain copy, much faster than NumPy's
    broadcast assignment of a (4,) row (the pair of float32 halves of a finite colour
    is a finite float64, so nothing is canonicalised).
    """
    row = np.ascontiguousarray(rgba, dtype=np.float32)
    fill(buf.view(np.complex128), row.view(np.complex128)[0])


_LIGHT_CHUNK = 1 << 16  # vertices lit per shade() call
_EYE4 = np.eye(4)  # the model matrix when none is given (read-only)
_EYE4.setflags(write=False)


def _forward_pays(b, cull: str) -> bool:
    """Whether a Gouraud or flat RGBA8 image of Binned ``b`` is drawn forward-shaded
    (resolve.forward) rather than in two passes: with a facing culled (a pixel shaded
    and then overwritten costs the forward pass its colour: with no culling, a closed
    mesh's back faces were measured to make it 1.2-1.3x the two passes), and only with
    tiles and no clipped triangle (forward_tiles draws input triangles only).
    docs/PERFORMANCE.md, fwd10k."""
    if b.empty or b.tris.shape[0] != b.T:
        return False
    return str(cull).lower() != "none" if _FORWARD is None else _FORWARD


# tests force one path or the other (None: the rule above)
_FORWARD: bool | None = None
# per-pixel Phong's RGBA8 image read first: band by band (None, True) or two passes (False)
_BANDS: bool | None = None


def _light_all_vertices(V: int, covered: int) -> bool:
    """Gouraud with few vertices per covered pixel: do not look for the vertices of
    visible triangles (a pass over the fragments or tiles), light all of them (the
    Fragments path) or those of every triangle setup drew (the image path, one pass over
    the triangles). Each vertex is lit on its own, so a used vertex gets the same colour
    whichever set is lit."""
    return 4 * V <= covered


def color_sum(sh: Shading) -> np.ndarray:
    """With separate specular, the colour a fragment gets from its primary and secondary
    colours (GL 2.1 §3.9): their float32 sum, clamped, as Gouraud sums the interpolated
    two and phong.gl (Mesa) a flat triangle's provoking vertex's (the float64 sum rounded
    once, Shading.color, can be a level apart at a tie)."""
    return np.clip(np.asarray(sh.primary, np.float32) + np.asarray(sh.secondary, np.float32),
                   np.float32(0.0), np.float32(1.0))


def _columns(sh: Shading, want) -> np.ndarray:
    if len(want) == 1:
        return getattr(sh, want[0])  # float32 already
    return np.concatenate([getattr(sh, k) for k in want], axis=1).astype(np.float32)


def _split(cols: np.ndarray, want) -> dict[str, np.ndarray]:
    return {k: cols[:, 4 * i: 4 * i + 4] for i, k in enumerate(want)}


class _LastInputs:
    """What a Renderer derived from the previous frame's lights, view and materials, reused
    when the next frame passes the same ones (Lights, Materials and LightModels are frozen,
    their arrays read-only): an animation's frames skip recomputing them. One entry each;
    the objects themselves are kept so that their ids stay theirs."""

    def __init__(self) -> None:
        self._eye: tuple | None = None
        self._tables: tuple | None = None
        self._bg: tuple | None = None

    def background(self, background) -> np.ndarray:
        """The background colour as a checked (4,) float32 array (read-only), the last one
        kept for the same tuple of Python numbers (immutable: nothing can change it)."""
        last = self._bg
        if last is not None and last[0] is background:
            return last[1]
        bg = np.asarray(background, dtype=np.float32)
        if bg.shape != (4,) or not np.all(np.isfinite(bg)):
            raise ValueError(f"background must be an RGBA colour of 4 finite values; got {background!r}")
        if type(background) is tuple and all(type(v) in (float, int) for v in background):
            bg.setflags(write=False)
            self._bg = (background, bg)
        return bg

    def eye_lights(self, lights: tuple[Light, ...], view: np.ndarray) -> tuple[Light, ...]:
        """The lights moved to eye space by ``view`` as glLightfv stores them (float32)."""
        key = view.tobytes()
        e = self._eye
        if e is not None and e[1] == key and len(e[0]) == len(lights) and all(
                a is b for a, b in zip(e[0], lights, strict=True)):
            return e[2]
        out = tuple(lt.transformed(view, stored=np.float32) for lt in lights)
        self._eye = (lights, key, out)
        return out

    def uniform_tables(self, lights, material, model, back_material):
        """phong.lighting.uniform_tables of these, read-only (shared between frames)."""
        objs = (*lights, material, model, back_material)
        t = self._tables
        if t is not None and len(t[0]) == len(objs) and all(
                a is b for a, b in zip(t[0], objs, strict=True)):
            return t[1]
        tables = uniform_tables(lights, material, model, back_material)
        if tables is not None:
            for a in tables:
                a.setflags(write=False)
        self._tables = (objs, tables)
        return tables


_NORMAL_MATRIX: list = [None, None]  # the last modelview's bytes and its normal matrix


def _normal_matrix(modelview: np.ndarray) -> np.ndarray:
    """transforms.normal_matrix, the last one kept (read-only): Gouraud asks for it once per
    chunk of vertices, frame after frame of a still camera."""
    key = np.ascontiguousarray(modelview, dtype=np.float64).tobytes()
    if _NORMAL_MATRIX[0] != key:
        m = transforms.normal_matrix(modelview)
        m.setflags(write=False)
        _NORMAL_MATRIX[:] = [key, m]
    return _NORMAL_MATRIX[1]


class _EyeSpace:
    """A mesh's vertices in eye space (GL 2.1 §2.11): positions ``P`` and unit normals
    ``N`` (V, 3) float32, computed on first use; :meth:`lit` gives the rows Gouraud
    shading lights (of visible triangles, or of those setup drew), a row the same values
    whichever rows are asked for."""

    def __init__(self, mesh: Mesh, modelview: np.ndarray, normal_weights: str = "angle") -> None:
        self.mesh, self.modelview, self.normal_weights = mesh, modelview, normal_weights
        self._P: np.ndarray | None = None
        self._N: np.ndarray | None = None
        self.n_out: np.ndarray | None = None  # where N is computed into, if set

    @property
    def V(self) -> int:
        return int(self.mesh.vertices.shape[0])

    @property
    def P(self) -> np.ndarray:
        if self._P is None:
            self._P = _vertex.eye_positions(self.mesh.vertices, self.modelview)
        return self._P

    @P.setter
    def P(self, value: np.ndarray) -> None:
        self._P = value

    @property
    def N(self) -> np.ndarray:
        if self._N is None:
            self._N = eye_normals(self.mesh, self.modelview, self.normal_weights,
                                  out=self.n_out)
        return self._N

    def lit(self, rows: np.ndarray | slice) -> tuple[np.ndarray, np.ndarray]:
        """Where vertex lighting (Gouraud) lights vertex rows ``rows`` (an index array or a
        slice): the eye positions (K, 3) float64, M·v before P's rounding to float32 (the
        numbers the clip coordinates come from, and those phong.gl lights a vertex at), and
        the unit normals N (K, 3) float32 (taken from N if computed, else transformed from
        the mesh's rows alone)."""
        mesh, mv = self.mesh, self.modelview

        def take(a):
            return a[rows] if isinstance(rows, slice) else np.take(a, rows, axis=0)

        P = _vertex.positions(take(mesh.vertices), mv, np.eye(4), clip=False,
                              eye_dtype=np.float64)[0]
        if self._N is not None or mesh.normals is None:
            N = take(self.N)
        else:
            N = _vertex.unit_normals(take(mesh.normals), _normal_matrix(mv))
        return P, N


@dataclass(frozen=True)
class _Scene:
    """What the three shading methods share: eye-space vertices, lights, materials."""

    eye: _EyeSpace
    lights: tuple[Light, ...]
    material: Material
    model: LightModel
    back_material: Material | None
    pool: RasterTarget | None = None  # reusable buffers for per-fragment temporaries
    last: _LastInputs | None = None  # the previous frame's derived inputs, reused if equal

    def _out(self, name: str, rows: int, k: int, dtype=np.float32) -> np.ndarray | None:
        return None if self.pool is None else self.pool.reuse(name, (rows, k), dtype)

    def _shade(self, P, n, want, back_facing=None, out=None,
               precision=np.float64) -> Shading:
        return shade(P, n, self.lights, self.material, self.model,
                     back_material=self.back_material, back_facing=back_facing,
                     terms=any(k in TERMS for k in want), out=out, precision=precision)

    def triangle_colors(self, tris: np.ndarray, seen: np.ndarray, front_facing: np.ndarray,
                        want) -> tuple[np.ndarray, np.ndarray]:
        """Textbook flat shading of the K triangles where ``seen`` (T,) holds: their indices
        (K,) and colours (K, 4·len(want)), face normal at the centroid."""
        visible = np.flatnonzero(seen)
        centroid, n = flat_inputs(self.eye.P, np.take(tris, visible, axis=0))
        sh = self._shade(centroid, n, want, back_facing=~front_facing[visible])
        cols = _columns(sh, want)
        if self.model.separate_specular and "color" in want:
            i = 4 * list(want).index("color")
            cols = np.array(cols, copy=True)
            cols[:, i:i + 4] = color_sum(sh)
        return visible, cols

    def flat(self, mesh: Mesh, frags: Fragments, want) -> dict[str, np.ndarray]:
        """Flat shading at the fragments: once per visible triangle (triangle_colors)."""
        seen = np.zeros(mesh.triangles.shape[0], dtype=bool)
        seen[frags.tri] = True
        visible, cols = self.triangle_colors(mesh.triangles, seen, frags.front_facing, want)
        remap = np.full(seen.shape[0], -1, dtype=np.int64)  # triangle → row of cols
        remap[visible] = np.arange(visible.size)
        return _split(_resolve.gather(remap[frags.tri], cols), want)

    def vertex_colors(self, used: np.ndarray | None, cols_of) -> np.ndarray:
        """Lit vertex colours (sides·V, 4·len(cols_of)) float32, clamped per vertex.

        ``used`` (V,) bool: the vertices to light (None = all); other rows stay unset and
        are never read (cheaper than renumbering T·3). Each vertex is lit on its own, so
        a vertex gets the same colour whichever subset is lit. With two-sided lighting,
        rows V..2V−1 are the back colours (back material, −n).
        """
        V = self.eye.V
        idx = None if used is None else np.flatnonzero(used)
        n_lit = V if idx is None else idx.shape[0]
        sides = 2 if self.model.two_side else 1
        attr = np.empty((sides * V, 4 * len(cols_of)), dtype=np.float32)
        # in chunks: the float64 inputs and outputs of shade() stay a few MiB
        for a in range(0, n_lit, _LIGHT_CHUNK):
            b = min(a + _LIGHT_CHUNK, n_lit)
            rows = slice(a, b) if idx is None else idx[a:b]
            P, n = self.eye.lit(rows)
            for side in range(sides):
                lit = _columns(self._shade(P, n, cols_of, back_facing=side == 1), cols_of)
                out = attr[side * V:(side + 1) * V]
                if idx is None:
                    out[a:b] = lit
                else:  # rows of the used vertices, on the threads
                    _resolve.scatter(rows, lit, out, clamp=False)
        return attr

    def gouraud(self, tris, frags, want) -> dict[str, np.ndarray]:
        """Lighting at the vertices, clamped there, interpolated (GL's smooth shading).

        Only vertices of visible triangles are lit (all of them when there are few
        vertices per fragment: same colours, cheaper). With two-sided lighting the
        back faces index the back copy of the vertex colours.
        """
        V = self.eye.V
        tris = np.asarray(tris)
        used = None
        if not _light_all_vertices(V, len(frags)):
            seen = np.zeros(tris.shape[0], dtype=bool)
            seen[frags.tri] = True
            used = np.zeros(V, dtype=bool)
            used[np.take(tris, np.flatnonzero(seen), axis=0).ravel()] = True
        # With separate specular, primary and secondary are interpolated apart and
        # summed per fragment (GL 2.1 §3.9); otherwise color = primary.
        split = self.model.separate_specular and "color" in want
        cols_of = tuple(k for k in want if k != "color") + (("primary", "secondary") if split else ())
        if not split and "color" in want:
            cols_of = ("color",) + cols_of
        attr = self.vertex_colors(used, cols_of)
        if self.model.two_side:
            tris = tris + np.where(frags.front_facing, 0, V)[:, None]  # back faces: copy 2
        vals = _resolve.interpolate(frags.tri, frags.bary, tris, attr,
                                    out=self._out("interp", len(frags), attr.shape[1]))
        out = _split(vals, cols_of)
        if split:
            out["color"] = np.clip(out["primary"] + out["secondary"], 0.0, 1.0)
        return out

    def tables(self):
        """The uniform lighting tables (None when the material varies per point)."""
        if self.last is None:
            return uniform_tables(self.lights, self.material, self.model, self.back_material)
        return self.last.uniform_tables(self.lights, self.material, self.model,
                                        self.back_material)

    def image_inputs(self, shading: str, mesh: Mesh, vis, background: np.ndarray,
                     light_all: bool | None = None) -> _image.ImageInputs | None:
        """What phong._image needs to draw ``vis`` (a Visibility) in this shading, computing
        the vertex (Gouraud) or triangle (flat) colours of the visible triangles; None when
        the material varies per point (then the image is resolved through Fragments).
        ``light_all``: Gouraud lights the vertices of every triangle drawn (True: ``vis``
        may be the Binned of stages 1-4, before the visibility pass) or of the visible ones
        only (False); None: decided by the pixels covered. Flat with ``light_all``: the
        colours of every triangle drawn (``vis`` may be the Binned)."""
        tables = self.tables()
        if tables is None:
            return None
        tris = mesh.triangles
        T, V = tris.shape[0], self.eye.V
        none4 = np.empty((0, 4), np.float32)
        none3 = np.empty((0, 3), np.float32)
        if shading == "phong":
            return _image.ImageInputs(_image.LIGHT, tris, vis.front_facing, none4, self.eye.P,
                                      self.eye.N, *tables, background)
        if shading == "gouraud":
            if light_all is None:
                light_all = _light_all_vertices(V, vis.count)
            if not light_all:
                used = _image.visible(vis, tris, V)[1]
            else:  # vertices of triangles not culled (back faces culled: about half)
                used = _image.drawn(vis, tris, V)
                if used.sum() > 0.75 * V:
                    used = None  # nearly all: lighting them all costs less than selecting
            split = self.model.separate_specular
            attr = self.vertex_colors(used, ("primary", "secondary") if split else ("color",))
            return _image.ImageInputs(_image.INTERPOLATE, tris, vis.front_facing, attr, none3,
                                      none3, *tables, background)
        seen = (np.asarray(vis.status) != 0) if light_all else _image.visible(vis, tris, 0)[0]
        visible, cols = self.triangle_colors(tris, seen, vis.front_facing, ("color",))
        attr = np.empty((T, 4), np.float32)  # rows of hidden triangles are never read
        attr[visible] = cols
        return _image.ImageInputs(_image.PER_TRIANGLE, tris, vis.front_facing, attr, none3,
                                  none3, *tables, background)

    def phong(self, tris, frags, want) -> dict[str, np.ndarray]:
        """Eye position and normal interpolated, n renormalized, lit per pixel."""
        F = len(frags)
        pn = None if self.pool is None else (self._out("pos", F, 3, np.float64),
                                             self._out("nrm", F, 3, np.float64))
        P, n = _resolve.position_normal(frags.tri, frags.bary, tris, self.eye.P, self.eye.N,
                                        out=pn)
        back = self._out("back", F, 1, np.bool_)
        back = np.take(~frags.front_facing, frags.tri, out=None if back is None else back[:, 0])
        terms = any(k in TERMS for k in want)
        out = None if self.pool is None else self.pool.reuse(
            "shade", (7 if terms else 3, F, 4), np.float32)
        sh = self._shade(P, n, want, back_facing=back, out=out, precision=PIXEL_PRECISION)
        return {k: getattr(sh, k) for k in want}


def render(mesh, lights: Sequence[Light] | Light = (Light(),), material: Material | None = None,
           *, width: int = 512, height: int = 512, **kw) -> Frame:
    """Render ``mesh`` once; see :meth:`Renderer.render` for the options."""
    return Renderer(width, height).render(mesh, lights, material, **kw)


# ---------------------------------------------------------------------------
# The stages render() runs, public so that phong.explain recomputes, for chosen
# pixels of a Frame, exactly what the renderer computed there (same code path;
# tests/test_explain.py checks that the result equals the pixels written).


def vertex_stage(mesh: Mesh, modelview: np.ndarray, projection: np.ndarray,
                 out: tuple[np.ndarray, np.ndarray] | None = None,
                 ) -> tuple[np.ndarray, np.ndarray]:
    """Eye-space positions (V, 3) float32 and clip coordinates (V, 4) float64 (GL 2.1 §2.11),
    written into ``out`` (two such arrays) if given."""
    return _vertex.positions(mesh.vertices, modelview, projection, out=out)


def lit_positions(mesh: Mesh, modelview: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """Where Gouraud shading lights vertex rows ``rows`` (K,): their eye positions (K, 3)
    float64, M·v before the float32 rounding of :func:`vertex_stage`'s (as phong.gl lights
    a vertex, at its double-precision eye position)."""
    return _EyeSpace(mesh, modelview).lit(np.asarray(rows, np.int64))[0]


def eye_normals(mesh: Mesh, modelview: np.ndarray, weights: str = "angle",
                out: np.ndarray | None = None) -> np.ndarray:
    """Unit eye-space vertex normals (V, 3) float32: through the inverse-transpose (§2.11.3)
    (into ``out``, a (V, 3) float32 array, if given)."""
    n = mesh.normals if mesh.normals is not None else mesh.vertex_normals(weights)
    return _vertex.unit_normals(n, transforms.normal_matrix(modelview), out=out)


def flat_inputs(P_eye: np.ndarray, triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Where flat shading lights each triangle (K, 3): its eye-space centroid and unit face normal."""
    from phong.normals import centroids_and_normals

    return centroids_and_normals(P_eye, triangles)


def frame_fragments(frame: Frame, xy: np.ndarray) -> Fragments:
    """The fragments a Frame holds at image pixels ``xy`` (K, 2) as (x, y), row 0 = top.

    Pixels must be covered (``frame.mask``). Triangle ids, barycentrics and
    ``front_facing`` (T,) are the rasterizer's own, kept by the Frame.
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
    front = frame.info["front_facing"]
    pixel = (H - 1 - y) * W + x  # GL window orientation, row 0 = bottom
    return Fragments(pixel=pixel, tri=tri.astype(np.int64), bary=frame.bary[y, x],
                     depth=frame.depth[y, x], front_facing=front)


def shade_fragments(frame: Frame, frags: Fragments) -> Shading:
    """The Shading (P rows) render() computed for ``frags`` of ``frame``, by the same code path."""
    info = frame.info
    mesh, modelview = info["mesh"], info["modelview"]
    eye = _EyeSpace(mesh, modelview, info["normal_weights"])
    scene = _Scene(eye, info["eye_lights"], info["material"], info["light_model"],
                   info["back_material"])
    want = tuple(Shading.__dataclass_fields__)
    if info["shading"] == "flat":
        out = scene.flat(mesh, frags, want)
    else:
        method = scene.gouraud if info["shading"] == "gouraud" else scene.phong
        out = method(mesh.triangles, frags, want)
    return Shading(**{k: out[k] for k in want})


def phong_inputs(P_eye: np.ndarray, N_eye: np.ndarray, triangles: np.ndarray,
                 frags: Fragments) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Phong shading's per-fragment inputs (P, 3): position, Σ b·n, and n renormalized (as _Scene.phong)."""
    P, n = _resolve.position_normal(frags.tri, frags.bary, triangles, P_eye, N_eye)
    n_sum = _resolve.interpolate(frags.tri, frags.bary, triangles, N_eye)  # before renormalizing
    return P, n_sum, n


# ---------------------------------------------------------------------------
def _general_lighting(lights, *materials) -> bool:
    """True when a frame of these lights and materials takes the lighting kernels'
    general specialization (a spot cone or a fractional shininess: lanes.plain)."""
    if any(lt.spot_cutoff != 180.0 for lt in lights):
        return True
    for m in materials:
        if m is not None:
            s = np.asarray(m.shininess, dtype=np.float64)
            if not np.all(s == np.trunc(s)):
                return True
    return False


def _wide_boxes(mesh: Mesh, modelview: np.ndarray, projection: np.ndarray, width: int,
                height: int) -> bool:
    """A cold first frame's guess of raster.core.Binned.wide, for the warm-up helper
    (computed only on a cold cache): True when some vertex lies outside the view volume
    (a triangle may be clipped) or some triangle's window x extent is SMALL pixels or
    more (less a margin for the snapping to 1/256 pixel; setup's box, between pixel
    centres, is narrower). A wrong guess costs the other specialization's compile, never
    a different image."""
    v, tris = mesh.vertices, mesh.triangles
    m = projection @ modelview
    # row by row, not a matrix product: no BLAS threads beside the helper's compile
    x, y, z, w = (m[r, 0] * v[:, 0] + m[r, 1] * v[:, 1] + m[r, 2] * v[:, 2] + m[r, 3]
                  for r in range(4))
    if not (np.all(w > 0.0) and np.all(np.abs(x) <= w) and np.all(np.abs(y) <= w)
            and np.all(np.abs(z) <= w)):
        return True
    if tris.shape[0] == 0:
        return False
    xw = x / w * (0.5 * width)  # window x, less the viewport's offset
    a, b, c = xw[tris[:, 0]], xw[tris[:, 1]], xw[tris[:, 2]]
    spread = np.maximum(np.maximum(a, b), c) - np.minimum(np.minimum(a, b), c)
    return bool(spread.max() >= _raster_kernels.SMALL - 1 / 64)


# What the cold-compile helper (phong.runtime.warmup) compiles for each kind of work, in
# the order the work first calls it: the back half (lighting, image stage) while this
# process compiles the raster front end. (mark_visible and image_tiles, needed only
# when vertices outnumber pixels, for clipped tiles or a float image, and scatter_rows
# compile here when needed: this process would otherwise wait for the helper's last one.)

# (phong: this process the raster pass first, image.bands_share, and, with the narrow
# tile kernels, the vertex normals; the helper first raster_tiles' depth plane
# (image.raster_first), then the lighting; lit_bands later, after the first image's
# kernels: until it is cached, Phong images take the two passes; PERFORMANCE.md, cold8,
# cold15)
def _pixel_helpers() -> list:
    """(helper, signature) of small pixel helpers lit_tiles calls in a plain RGBA8 image
    (empty tiles' fill, weights, interpolation, packing), with the argument types it
    passes them (tests/test_phong_share.py): what this process compiled first for the
    helper's lit_tiles while its half was the shorter (cold10), and may again (_phong_own)."""
    from numba import types as t

    from phong.pipeline import pixel as _pixel

    f32, f64, i64 = t.float32, t.float64, t.int64
    return [(_image._fill_rows, (t.uint32[:, ::1], i64, i64, i64, i64, i64, t.uint32)),
            (_pixel.screen_weights, (f64,) * 6),
            (_pixel.swapped_weights, (f64,) * 6 + (t.boolean,)), (_pixel.lerp3, (f32,) * 6),
            (_pixel.unit3, (f32,) * 3), (_image._u8_bits, (f32,)), (_image._pack_unit, (f32,) * 4)]


def _phong_own() -> list:
    """This process's share of a cold Phong image: image.bands_share (lit_tiles' per-entry
    edges, then raster_tiles). lit_tiles' pixel helpers (_pixel_helpers) the helper now
    compiles itself: with the default light model's smaller lit_tiles this half was the
    longer one (PERFORMANCE.md, cold15)."""
    return _image.bands_share()


_warmup.share("phong", __name__, [_lanes.shade_lanes, _image.lit_tiles],
              own=_phong_own, later=[_image.lit_bands], first=_image.raster_first)
# Gouraud's helper also compiles the vertex normals, which this process needed last but
# one: with one vertex kernel here, not two, the halves balance (PERFORMANCE.md, cold4)
_warmup.share("gouraud", __name__, [_vertex._normals, _lanes._shade_kernel,
                                    _image.packed_tiles])
_warmup.share("flat", __name__, [_lanes._shade_kernel, _image.packed_tiles])
# A forward-shaded image (resolve.forward) calls no raster_tiles or packed_tiles: this
# process compiles forward_tiles (its share), the helper meanwhile the raster front end
# (but for the vertex transform, this process's since forward_tiles' setup went to the
# helper: PERFORMANCE.md, cold14) and the vertex lighting, in the order the render calls
# them (PERFORMANCE.md, fwd10k)
_front = [_raster_kernels.setup_triangles, _raster_kernels.bin_triangles]
# (Gouraud's: this process, besides forward_tiles, the drawn-vertex marks and the scatter
# of the lit vertices' colours, its last kernel, compiled first:
# with the narrow forward_tiles and fewer collections here, the halves balance so,
# PERFORMANCE.md, cold8)


def _forward_own() -> list:
    """This process's share of a cold forward-shaded flat image: the vertex transform with
    its example's types, then forward_tiles, which by then finds the helper's first share
    (forward.helper_share) in the cache."""
    transform = (_clip.transform_vertices, _warmup.example_types(_clip.transform_vertices))
    return [transform] + _forward.own_share()


def _gouraud_forward_own() -> list:
    """This process's share of a cold forward-shaded Gouraud image: scatter_rows with the
    argument types vertex_colors gives it (its example's), then _forward_own's."""
    scatter = (_resolve.scatter_rows, _warmup.example_types(_resolve.scatter_rows))
    return [scatter] + _forward_own()


# (the helper also the vertex normals, which this process called last: with the default
# light model's smaller _shade_kernel, the helper's half had become the shorter,
# PERFORMANCE.md, cold12; and first forward_tiles' per-entry setup, cold13, cold14)
_warmup.share("gouraud_forward", __name__, _front + [_vertex._normals, _lanes._shade_kernel],
              own=_gouraud_forward_own, first=_forward.helper_share)
_warmup.share("flat_forward", __name__, _front + [_lanes._shade_kernel], own=_forward_own,
              first=_forward.helper_share)
# the GL layer's opaque smooth / flat flush (prepare_winners): this process the deferred
# transform, the raster front end and raster_tiles; the helper what it calls after them
_warmup.share("winners", __name__, [_lanes._shade_kernel, _winners.winner_tiles,
                                    _framebuffer._to_rgba8])
# rasterize()'s callers (the GL layer's other paths): fragments, then interpolate / scatter / RGBA8
_warmup.share("fragments", __name__, [
    _raster_kernels.resolve_tiles, _lanes._shade_kernel, _resolve.interpolate_rows,
    _resolve.scatter_rows, _resolve.to_rgba8_flipped, _resolve.interpolate_position_normal,
    _resolve.gather_rows])
