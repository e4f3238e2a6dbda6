"""A GL context: all GL state, the default framebuffer, and the draw path.

The draw path (GL 2.1 §2.6–§3.6, docs/GL-SEMANTICS.md §1–§4):

1. glEnd / glDrawArrays / glDrawElements hand :meth:`Context.submit` the
   vertices of one primitive batch: object positions (N, 4), the normal and
   colour current at each vertex, and any glMaterial calls made between
   glBegin and glEnd.
2. ``submit`` assembles triangles with GL's provoking vertex
   (:func:`triangulate`), transforms to eye and clip space, and — lighting on —
   calls :func:`phong.lighting.shade` once for all N vertices (front colours,
   and back colours with the back material and −n under two-sided lighting).
   Colours are clamped per vertex there, before interpolation.
3. The batch is queued. Consecutive batches with the same raster state
   (viewport, depth, culling, shade model, colour mask) are rasterized
   together, lazily — at glClear, glReadPixels, glFinish/glFlush, a raster
   state change, or :meth:`Context.read_rgba` — with
   :func:`phong.raster.rasterize` and written with
   :func:`phong.pipeline.resolve_colors`.

GL_PHONG_WIN (GL_WIN_phong_shading) instead keeps eye position, normal and
material per vertex, interpolates them per fragment and calls ``shade`` per
fragment.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from phong.gl import (
    _accum,
    _batched,
    _bitmaps,
    _clipplanes,
    _eyenormals,
    _fastdraw,
    _feedback,
    _fragment,
    _lines,
    _mesa_matrix,
    _missing,
    _multitex,
    _offset,
    _phong_tex,
    _points,
    _prims,
    _queries,
    _raster_pos,
    _select,
    _state,
    _texture,
)
from phong.gl import _constants as C
from phong.gl._state import LightState, MaterialState
from phong.pipeline import fragment, framebuffer, vertex
from phong.pipeline import texturing as _texturing
from phong.pipeline.light import LightModel, Material, per_point_material, shade
from phong.pipeline.raster import core as raster_core
from phong.pipeline.renderer import (
    phong_fragment_colors,
    prepare_winners,
    resolve_colors,
    resolve_winners,
    vertex_color_table,
)

# ---------------------------------------------------------------------------
# Capabilities (glEnable / glIsEnabled) and their initial values.

LIGHTS = tuple(C.GL_LIGHT0 + i for i in range(8))
MAX_LIGHTS = 8
STACK_DEPTHS = {C.GL_MODELVIEW: 32, C.GL_PROJECTION: 32, C.GL_TEXTURE: 10}  # Mesa 22.3.6
MAX_LIST_NESTING = 64
#: texturing and fog with no other fragment operation run on the depth test's winners
#: (pipeline.texturing.shade_visible, the ordered path's values bit for bit); False: the
#: ordered path (tests compare the two)
VISIBLE_TEXTURING = True
#: opaque smooth and flat draws write their winners' colours from the visibility buffer
#: (pipeline.resolve.winners, the Fragments path's values bit for bit); False: through
#: Fragments and resolve_colors (tests compare the two)
WINNERS = True

_CAPS_FALSE = (
    C.GL_LIGHTING, *LIGHTS, C.GL_DEPTH_TEST, C.GL_CULL_FACE, C.GL_NORMALIZE,
    C.GL_RESCALE_NORMAL, C.GL_COLOR_MATERIAL,
    # accepted and recorded, no effect on rendering:
    C.GL_ALPHA_TEST, C.GL_AUTO_NORMAL, C.GL_BLEND, C.GL_COLOR_LOGIC_OP, C.GL_COLOR_SUM,
    C.GL_FOG, C.GL_INDEX_LOGIC_OP, C.GL_LINE_SMOOTH, C.GL_LINE_STIPPLE, C.GL_POINT_SMOOTH,
    C.GL_POINT_SPRITE, C.GL_POLYGON_OFFSET_FILL, C.GL_POLYGON_OFFSET_LINE,
    C.GL_POLYGON_OFFSET_POINT, C.GL_POLYGON_SMOOTH, C.GL_POLYGON_STIPPLE,
    C.GL_SAMPLE_ALPHA_TO_COVERAGE, C.GL_SAMPLE_ALPHA_TO_ONE, C.GL_SAMPLE_COVERAGE,
    C.GL_SCISSOR_TEST, C.GL_STENCIL_TEST, C.GL_TEXTURE_1D, C.GL_TEXTURE_2D, C.GL_TEXTURE_3D,
    C.GL_TEXTURE_CUBE_MAP, C.GL_TEXTURE_GEN_S, C.GL_TEXTURE_GEN_T, C.GL_TEXTURE_GEN_R,
    C.GL_TEXTURE_GEN_Q, C.GL_VERTEX_PROGRAM_POINT_SIZE, C.GL_VERTEX_PROGRAM_TWO_SIDE,
    C.GL_MAP1_COLOR_4, C.GL_MAP1_INDEX, C.GL_MAP1_NORMAL, C.GL_MAP1_TEXTURE_COORD_1,
    C.GL_MAP1_TEXTURE_COORD_2, C.GL_MAP1_TEXTURE_COORD_3, C.GL_MAP1_TEXTURE_COORD_4,
    C.GL_MAP1_VERTEX_3, C.GL_MAP1_VERTEX_4, C.GL_MAP2_COLOR_4, C.GL_MAP2_INDEX,
    C.GL_MAP2_NORMAL, C.GL_MAP2_TEXTURE_COORD_1, C.GL_MAP2_TEXTURE_COORD_2,
    C.GL_MAP2_TEXTURE_COORD_3, C.GL_MAP2_TEXTURE_COORD_4, C.GL_MAP2_VERTEX_3,
    C.GL_MAP2_VERTEX_4, *(C.GL_CLIP_PLANE0 + i for i in range(8)),
)
_CAPS_TRUE = (C.GL_DITHER, C.GL_MULTISAMPLE)
CLIENT_CAPS = (C.GL_VERTEX_ARRAY, C.GL_NORMAL_ARRAY, C.GL_COLOR_ARRAY, C.GL_INDEX_ARRAY,
               C.GL_TEXTURE_COORD_ARRAY, C.GL_EDGE_FLAG_ARRAY, C.GL_SECONDARY_COLOR_ARRAY,
               C.GL_FOG_COORD_ARRAY)

_CLIP_PLANES = tuple(C.GL_CLIP_PLANE0 + i for i in range(8))
_CULL_NAMES = {C.GL_BACK: "back", C.GL_FRONT: "front", C.GL_FRONT_AND_BACK: "front_and_back"}

TRIANGLE_MODES = (C.GL_TRIANGLES, C.GL_TRIANGLE_STRIP, C.GL_TRIANGLE_FAN, C.GL_QUADS,
                  C.GL_QUAD_STRIP, C.GL_POLYGON)
PRIMITIVE_MODES = (C.GL_POINTS, C.GL_LINES, C.GL_LINE_LOOP, C.GL_LINE_STRIP) + TRIANGLE_MODES


# ---------------------------------------------------------------------------
# Primitive assembly.


_TRIANGULATED: dict[tuple[int, int], tuple[np.ndarray, np.ndarray]] = {}


def triangulate(mode: int, n: int) -> tuple[np.ndarray, np.ndarray]:
    """:func:`_triangulate`, remembered per (mode, n) (a draw loop repeats the same few):
    read-only arrays, shared by the batches that use them."""
    key = (int(mode), int(n))
    got = _TRIANGULATED.get(key)
    if got is None:
        if len(_TRIANGULATED) >= 512:
            _TRIANGULATED.clear()
        got = _triangulate(*key)
        for a in got:
            a.flags.writeable = False
        _TRIANGULATED[key] = got
    return got


def _triangulate(mode: int, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Triangles (T, 3) and provoking vertex (T,) of a GL primitive of n vertices.

    Splits as llvmpipe does (measured): a quad (0,1,2,3) → (0,1,2), (0,2,3);
    quad-strip quad i (2i, 2i+1, 2i+3, 2i+2) → (2i, 2i+1, 2i+3), (2i, 2i+3, 2i+2);
    a polygon is a fan around vertex 0. Provoking vertex (GL 2.1 Table 2.2): the
    last vertex of each triangle; i+2 for strips and fans; the 4th vertex of a
    quad (2i+3 in a quad strip); vertex 0 for GL_POLYGON. Odd strip triangles
    are (i+1, i, i+2) so all keep the strip's winding. Points and lines give
    no triangles. Incomplete trailing primitives are dropped, as GL does.
    """
    i64 = np.int64
    if mode == C.GL_TRIANGLES:
        t = n // 3
        tris = np.arange(3 * t, dtype=i64).reshape(t, 3)
        return tris, tris[:, 2].copy()
    if mode == C.GL_TRIANGLE_STRIP:
        i = np.arange(max(n - 2, 0), dtype=i64)
        odd = (i & 1).astype(bool)
        tris = np.stack([np.where(odd, i + 1, i), np.where(odd, i, i + 1), i + 2], axis=1)
        return tris, i + 2
    if mode == C.GL_TRIANGLE_FAN or mode == C.GL_POLYGON:
        i = np.arange(max(n - 2, 0), dtype=i64)
        tris = np.stack([np.zeros_like(i), i + 1, i + 2], axis=1)
        prov = np.zeros_like(i) if mode == C.GL_POLYGON else i + 2
        return tris, prov
    if mode == C.GL_QUADS:
        q = np.arange(n // 4, dtype=i64) * 4
        tris = np.stack([np.stack([q, q + 1, q + 2], 1), np.stack([q, q + 2, q + 3], 1)],
                        axis=1).reshape(-1, 3)
        return tris, np.repeat(q + 3, 2)
    if mode == C.GL_QUAD_STRIP:
        q = np.arange(max((n - 2) // 2, 0), dtype=i64) * 2
        tris = np.stack([np.stack([q, q + 1, q + 3], 1), np.stack([q, q + 3, q + 2], 1)],
                        axis=1).reshape(-1, 3)
        return tris, np.repeat(q + 3, 2)
    return np.zeros((0, 3), dtype=i64), np.zeros(0, dtype=i64)


_TINY_SHININESS = 1e-30  # stands for Mesa's exp2(0 · log2(x)) shininess-0 evaluation


@dataclass
class _Batch:
    """One submitted primitive batch, ready to rasterize."""

    clip: np.ndarray                 # (V, 4)
    tris: np.ndarray                 # (T, 3)
    prov: np.ndarray                 # (T,)
    primary: np.ndarray              # (V, 4)
    secondary: np.ndarray | None = None
    back_primary: np.ndarray | None = None
    back_secondary: np.ndarray | None = None
    phong: dict | None = None        # GL_PHONG_WIN: per-vertex P, n, materials, lights, model
    lit: dict | None = None          # lighting inputs, shaded at flush time
    quad_run: np.ndarray | None = None   # GL_QUADS: (Q,) the Mesa draw each quad belongs to
    quad_flag: np.ndarray | None = None  # (Q,) the quad sends its draw down llvmpipe's pipeline
    fog: np.ndarray | None = None    # (V,) fog coordinates, when fog is on
    texcoord: np.ndarray | None = None   # (V, 4) texture coordinates, when texturing
    expand: object | None = None     # _lines.Expand / _clipplanes.Mix: colours -> drawn vertices
    culled: bool = False             # faces already culled (glPolygonMode's filled faces)
    planes: np.ndarray | None = None  # enabled user clip planes, clip space (clipped at flush)
    offset: tuple | None = None      # polygon offset of filled faces (applied at flush)
    defer: tuple | None = None       # (obj, normals, modelview, projection, normal mode):
    #                                  transformed at flush (phong.gl._batched), clip None
    line_ends: np.ndarray | None = None  # (V, 2, 4|8) aliased lines' end colours (_lines.Expand)
    line_const: bool = False         # the lines' colour is one unlit colour (uninterpolated)


def _interpolated(expand, values: np.ndarray) -> np.ndarray:
    """``values`` per batch vertex at the drawn vertices of ``expand`` (a _lines.Expand or a
    _clipplanes.Mix): Σ_k w[:, k] · values[src[:, k]], never the provoking vertex's."""
    v = np.asarray(values)
    out = (v[expand.src] * (expand.w[..., None] if v.ndim == 2 else expand.w)).sum(axis=1)
    return out.astype(v.dtype)


def _pass_kind(batch: _Batch) -> int:
    """Batches of different kinds are rasterized in passes of their own: triangles (0),
    the quads of points and lines (1), direct points and lines (2)."""
    if batch.expand is None:
        return 0
    return 2 if isinstance(batch.expand, _prims.Direct) else 1


class _Rows:
    """The arrays of one pass of deferred transforms (Context._transform_deferred): batches
    whose rows follow each other in them are read as one slice, not concatenated."""

    __slots__ = ("P", "clip", "n")

    def __init__(self, P, clip, n) -> None:
        self.P, self.clip, self.n = P, clip, n


def _run_of(lits: list[dict]):
    """(rows, start, stop) when the lighting inputs ``lits`` are consecutive rows of one
    deferred pass, else None."""
    first = lits[0].get("rows")
    if first is None:
        return None
    whole, a, z = first
    for lit in lits[1:]:
        r = lit.get("rows")
        if r is None or r[0] is not whole or r[1] != z:
            return None
        z = r[2]
    return whole, a, z


def _same(a: tuple, b: tuple) -> bool:
    return len(a) == len(b) and all(x is y for x, y in zip(a, b, strict=True))


def _merge_materials(materials: list[Material], sizes: list[int]) -> Material:
    """One Material for concatenated batches (per-vertex arrays where they differ)."""
    if all(m is materials[0] for m in materials):
        return materials[0]
    # runs of batches sharing one Material object (a draw loop's, between glMaterial calls)
    starts = [0] + [k for k in range(1, len(materials)) if materials[k] is not materials[k - 1]]
    runs = [materials[k] for k in starts]
    if all(np.ndim(m.shininess) == 0 and all(np.ndim(getattr(m, f)) == 1
                                             for f in MaterialState.COLORS) for m in runs):
        counts = np.add.reduceat(np.asarray(sizes, np.int64), starts)
        return per_point_material(runs, counts)   # (the lighting table built once)
    kw = {}
    for f in MaterialState.COLORS:
        kw[f] = np.concatenate([np.broadcast_to(np.asarray(getattr(m, f)), (n, 4))
                                for m, n in zip(materials, sizes, strict=True)])
    kw["shininess"] = np.concatenate([np.broadcast_to(np.asarray(m.shininess), (n,))
                                      for m, n in zip(materials, sizes, strict=True)])
    return _unchecked_rows(kw)


def _unchecked_rows(kw: dict) -> Material:
    """The per-vertex Material of rows taken from Materials already built (checked, or
    unchecked as GL 2.1 §2.1.1 wants): float64 (N, 4) colours with alpha and (N,)
    shininess, so Material's checks and copies (≈ 4 ms for 80k vertices) are not repeated."""
    for v in kw.values():
        v.setflags(write=False)
    return _state.unchecked(Material, kw)


class Context:
    """A GL context with a default framebuffer of ``width`` × ``height`` (RGBA8 + depth,
    an 8-bit stencil buffer with ``stencil=True``, as GLUT_STENCIL asks, and a 16-bit
    accumulation buffer with ``accum=True``, as GLUT_ACCUM asks).

    Creating one makes it current (``make_current=False`` to not). Buffers are
    in GL window orientation internally (row 0 = bottom); :meth:`read_rgba` and
    :meth:`read_depth` return image orientation (row 0 = top).
    """

    def __init__(self, width: int = 300, height: int = 300, make_current: bool = True,
                 stencil: bool = False, accum: bool = False) -> None:
        width, height = int(width), int(height)
        if width <= 0 or height <= 0:
            raise ValueError(f"width and height must be positive; got {width}×{height}")
        self.width, self.height = width, height
        self.stencil_bits = _fragment.STENCIL_BITS if stencil else 0
        self.accum_bits = _accum.ACCUM_BITS if accum else 0
        self.double_buffered = False  # what glGetBooleanv(GL_DOUBLEBUFFER) reports
        self._target = None
        self._alloc()
        self._init_state()
        if make_current:
            set_current(self)

    # -- framebuffer -----------------------------------------------------------------

    def _alloc(self) -> None:
        self.color = np.zeros((self.height * self.width, 4), dtype=np.float32)
        self._depth_fallback = np.ones((self.height, self.width), dtype=np.float32)
        self._target = None
        self.stencil = (np.zeros((self.height, self.width), dtype=np.uint8)
                        if self.stencil_bits else None)   # (H, W), row 0 = bottom
        self.accum = _accum.alloc(self)   # (H, W, 4) int16 or None (phong.gl._accum)

    def set_stencil_bits(self, bits: int) -> None:
        """Give the framebuffer an 8-bit stencil buffer (bits 8) or none (0), cleared."""
        if bits not in (0, _fragment.STENCIL_BITS):
            raise ValueError(f"stencil bits must be 0 or {_fragment.STENCIL_BITS}; got {bits!r}")
        self.flush()
        self.stencil_bits = bits
        self.stencil = np.zeros((self.height, self.width), np.uint8) if bits else None

    def _raster_target(self):
        if self._target is None:
            from phong.pipeline.raster import RasterTarget

            self._target = RasterTarget(self.width, self.height)
            self._target.depth[...] = self._depth_fallback
        return self._target

    @property
    def depth(self) -> np.ndarray:
        """(H, W) float32 depth buffer, row 0 = bottom."""
        if self._target is None:
            return self._depth_fallback
        return self._target.depth

    def resize(self, width: int, height: int) -> None:
        """Reallocate (and clear) the buffers, keeping all GL state (a window reshape)."""
        self.flush()
        width, height = int(width), int(height)
        if width <= 0 or height <= 0:
            raise ValueError(f"width and height must be positive; got {width}×{height}")
        self.width, self.height = width, height
        self._alloc()

    def read_rgba(self) -> np.ndarray:
        """(H, W, 4) uint8, top row first, stored as round(c·255)."""
        self.flush()
        # an unlit NaN colour is stored as 0 (measured); phong.pipeline.framebuffer
        return framebuffer.rgba8(self.color, self.height, self.width)

    def read_depth(self) -> np.ndarray:
        """(H, W) float32 window z, top row first."""
        self.flush()
        return np.array(self.depth[::-1], dtype=np.float32)

    def finish(self) -> None:
        self.flush()

    # -- state -------------------------------------------------------------------

    def _init_state(self) -> None:
        self.error = 0
        self.caps = dict.fromkeys(_CAPS_FALSE, False)
        self.caps.update(dict.fromkeys(_CAPS_TRUE, True))
        self.client_caps = dict.fromkeys(CLIENT_CAPS, False)
        self.lights = [LightState(i) for i in range(MAX_LIGHTS)]
        self.front = MaterialState()
        self.back = MaterialState()
        self.lm_ambient = np.array([0.2, 0.2, 0.2, 1.0], dtype=np.float32)
        self.lm_local_viewer = False
        self.lm_two_side = False
        self.lm_color_control = C.GL_SINGLE_COLOR
        self.cm_face = C.GL_FRONT_AND_BACK
        self.cm_mode = C.GL_AMBIENT_AND_DIFFUSE
        self.shade_model = C.GL_SMOOTH
        self.front_face = C.GL_CCW
        self.cull_face_mode = C.GL_BACK
        self.depth_func = C.GL_LESS
        self.depth_mask = True
        self.color_mask = (True, True, True, True)
        self.clear_color = np.zeros(4, dtype=np.float32)
        self.clear_depth = 1.0
        self.viewport = (0, 0, self.width, self.height)
        self.depth_range = (0.0, 1.0)
        _fragment.init_state(self)   # fog, scissor, alpha, stencil, blend, logic op
        _accum.init_state(self)      # glClearAccum's value
        self.raster_pos = _raster_pos.INITIAL   # glRasterPos (phong.gl._raster_pos)
        self.bitmap_cache = None   # glBitmap's pending fragments (phong.gl._bitmaps)
        self.render_mode = C.GL_RENDER   # glRenderMode (phong.gl._select)
        self.matrix_mode = C.GL_MODELVIEW
        self.stacks = {m: [np.eye(4)] for m in STACK_DEPTHS}
        self.stacks32 = _mesa_matrix.new_stacks(STACK_DEPTHS)   # Mesa's float32 bits
        self.current_color = (1.0, 1.0, 1.0, 1.0)
        self.current_normal = (0.0, 0.0, 1.0)
        self.misc: dict[int, object] = {}      # other recorded state (point size, ...)
        # glBegin / glEnd
        self.begin_mode: int | None = None
        self.check_suspended = False           # PyOpenGL: no glGetError inside begin/end
        self._v: list = []
        self._n: list = []
        self._c: list = []
        self._t: list | None = None            # texture coordinates (a unit textures)
        self._tm: list | None = None           # units 1..7's, when one of them textures
        self._fc: list | None = None           # fog coordinates (GL_FOG_COORD source)
        self._mat_events: list = []
        self._mat_at_begin = None
        # display lists
        self.lists: dict[int, list] = {}
        self.list_base = 0
        self.list_compiling: int | None = None
        self.list_mode = 0
        self.list_buffer: list = []
        self.list_depth = 0
        # client arrays: kind -> (size, type, stride, data)
        self.arrays: dict[int, tuple] = {}
        # pending rasterization
        self._pending: list[_Batch] = []
        self._pending_key = None
        self._material_cache = None
        self.material_version = 0      # counts materials_changed (phong.gl._fastdraw)
        self._model_cache = None
        self._inverse_cache = None
        self._shininess_cache = None
        self.draw_epoch = 0            # bumped by every state-changing GL call (Mesa's flush)
        self._quad_runs = 0
        self._last_quad_key = None
        self._quad_splits: list[int] = []
        self._active_attrs: set = set()   # material attributes in Mesa's vertex format
        self._active_epoch = -1

    def activate_attributes(self, attrs: set) -> bool:
        """Add material attributes to Mesa's immediate-mode vertex format (reset by a flush).

        True when one of them is new — between glBegin and glEnd after a vertex, that
        makes Mesa flush the vertices so far as a separate draw.
        """
        if self._active_epoch != self.draw_epoch:
            self._active_attrs, self._active_epoch = set(), self.draw_epoch
        new = not attrs <= self._active_attrs
        self._active_attrs |= attrs
        return new

    @property
    def texture_attrib(self):
        """glPushAttrib(GL_TEXTURE_BIT)'s share of the texture state (phong.gl._texture)."""
        return _texture.get_attrib(self)

    @texture_attrib.setter
    def texture_attrib(self, saved) -> None:
        _texture.set_attrib(self, saved)

    @property
    def in_begin_end(self) -> bool:
        return self.begin_mode is not None

    def mesa_matrices(self) -> tuple[np.ndarray, np.ndarray]:
        """(modelview, projection) as Mesa's float32 matrix code built them
        (phong.gl._mesa_matrix): points and lines are transformed with them."""
        return (_mesa_matrix.top(self, C.GL_MODELVIEW), _mesa_matrix.top(self, C.GL_PROJECTION))

    @property
    def modelview(self) -> np.ndarray:
        return self.stacks[C.GL_MODELVIEW][-1]

    @property
    def projection(self) -> np.ndarray:
        return self.stacks[C.GL_PROJECTION][-1]

    def set_error(self, code: int) -> None:
        if self.error == 0:
            self.error = code

    def materials_changed(self) -> None:
        self._material_cache = None
        self.material_version += 1

    # -- materials per vertex ------------------------------------------------------

    def _tracked(self) -> tuple[tuple[str, ...], tuple[MaterialState, ...]]:
        """Material fields and faces glColorMaterial tracks (empty when disabled)."""
        if not self.caps[C.GL_COLOR_MATERIAL]:
            return (), ()
        fields = {C.GL_AMBIENT: ("ambient",), C.GL_DIFFUSE: ("diffuse",),
                  C.GL_SPECULAR: ("specular",), C.GL_EMISSION: ("emission",),
                  C.GL_AMBIENT_AND_DIFFUSE: ("ambient", "diffuse")}[self.cm_mode]
        faces = {C.GL_FRONT: (self.front,), C.GL_BACK: (self.back,),
                 C.GL_FRONT_AND_BACK: (self.front, self.back)}[self.cm_face]
        return fields, faces

    def apply_color_material(self, color) -> None:
        """The current colour overwrites the tracked material fields (GL 2.1 §2.14.3)."""
        fields, faces = self._tracked()
        if fields:
            c = np.asarray(color, dtype=np.float32)
            for face in faces:
                for f in fields:
                    setattr(face, f, c.copy())
            self.materials_changed()

    def _vertex_materials(self, n: int, colors: np.ndarray, events, begin_state):
        """Front and back :class:`Material` for n vertices (per-vertex arrays if they vary)."""
        fields, faces = self._tracked()
        if not events and not fields:
            if self._material_cache is None:
                self._material_cache = (self._material_of(self.front),
                                        self._material_of(self.back))
            return self._material_cache
        out = []
        for which in ("front", "back"):
            start = begin_state[which] if begin_state is not None else getattr(self, which)
            arr = {f: np.repeat(getattr(start, f)[None].astype(np.float64), n, axis=0)
                   for f in MaterialState.COLORS}
            shin = np.full(n, float(start.shininess))
            for k, face_states, _ in events:
                st = face_states[which]
                for f in MaterialState.COLORS:
                    arr[f][k:] = getattr(st, f)
                shin[k:] = float(st.shininess)
            face_obj = getattr(self, which)
            if any(face_obj is f for f in faces):
                for f in fields:
                    arr[f] = np.asarray(colors, dtype=np.float64)
            out.append(_state.material(shininess=shin, **arr))
        return out[0], out[1]

    def _material_of(self, st: MaterialState) -> Material:
        """``st.material()``, one object per set of values (a draw loop cycling through a
        few materials, one glMaterial per object, builds each once)."""
        key = (st.ambient.tobytes(), st.diffuse.tobytes(), st.specular.tobytes(),
               st.emission.tobytes(), st.shininess.tobytes())
        cache = self.__dict__.setdefault("_materials_by_value", {})
        got = cache.get(key)
        if got is None:
            if len(cache) >= 64:
                cache.clear()
            got = cache[key] = st.material()
        return got

    def _mesa_shininess(self, front: Material, back: Material, events):
        """Shininess as Mesa's fixed-function vertex program uses it (measured, Mesa 22.3.6).

        Mesa keeps a "shininess is zero" shortcut only while the front shininess
        (and, with two-sided lighting, the back one) is exactly 0 and not set per
        vertex; then the specular factor is 1 wherever n·L > 0 (the 0^0 = 1 of
        docs/GL-SEMANTICS.md §1, §6). Otherwise it evaluates max(n·h, 0)^s as exp2(s·log2(x)),
        so a zero exponent gives 1 where n·h > 0 and 0 where n·h ≤ 0. Passing the
        smallest positive exponent for 0 gives exactly that from :func:`shade`
        (x^1e-30 = 1 for x > 0, 0^1e-30 = 0).
        """
        cache = self._shininess_cache
        two_side = bool(self.lm_two_side)
        if cache is not None and cache[0] is front and cache[1] is back and cache[4] == two_side:
            return cache[2], cache[3]   # the same Material objects: the same answer
        if (not events and type(front.shininess) is float and type(back.shininess) is float
                and front.shininess != 0 and back.shininess != 0):
            # (what the general case below gives for two nonzero scalar exponents, without
            # its NumPy calls: a draw loop changing glMaterial per object comes here per draw)
            self._shininess_cache = (front, back, front, back, two_side)
            return front, back
        varying = {name for _, _, faces in events for name in faces}
        sides = [("front", front)] + ([("back", back)] if self.lm_two_side else [])
        if not any(name in varying or np.any(np.asarray(m.shininess) != 0) for name, m in sides):
            # Mesa's zero-shininess path: shade's 0^0 = 1 is what it does
            self._shininess_cache = (front, back, front, back, two_side)
            return front, back

        def general(m: Material) -> Material:
            s = np.asarray(m.shininess, dtype=np.float64)
            if not np.any(s == 0):
                return m
            s = np.where(s == 0, _TINY_SHININESS, s)
            return _state.material(ambient=m.ambient, diffuse=m.diffuse, specular=m.specular,
                                   emission=m.emission, shininess=s if s.ndim else float(s))

        out = (general(front), general(back))
        self._shininess_cache = (front, back, *out, two_side)
        return out

    def light_model(self) -> LightModel:
        key = (tuple(self.lm_ambient.tolist()), self.lm_local_viewer, self.lm_two_side,
               int(self.lm_color_control))
        if self._model_cache is None or self._model_cache[0] != key:
            model = _state.light_model(
                ambient=self.lm_ambient.astype(np.float64), local_viewer=self.lm_local_viewer,
                two_side=self.lm_two_side,
                separate_specular=key[3] == C.GL_SEPARATE_SPECULAR_COLOR)
            self._model_cache = (key, model)
        return self._model_cache[1]

    def enabled_lights(self) -> tuple:
        """The enabled lights as :class:`phong.lighting.Light` (eye space), in index order."""
        return tuple(ls.light() for i, ls in enumerate(self.lights) if self.caps[LIGHTS[i]])

    def _normal_inverse(self) -> np.ndarray:
        mv = self.modelview
        if self._inverse_cache is None or self._inverse_cache[0] is not mv:
            m3 = mv[:3, :3]
            try:
                inv = np.linalg.inv(m3)
            except np.linalg.LinAlgError:
                inv = np.linalg.pinv(m3)
            self._inverse_cache = (mv, inv)
        return self._inverse_cache[1]

    def _eye_normals(self, normals: np.ndarray) -> np.ndarray:
        """Normals through the inverse-transpose of the modelview's 3×3 (GL 2.1 §2.11.3).

        Not renormalized unless GL_NORMALIZE; GL_RESCALE_NORMAL divides by the length
        of the third row of M⁻¹ (exact for uniform scale).
        """
        if self.caps[C.GL_NORMALIZE]:   # the same values in one compiled pass
            return _eyenormals.normalized(normals, self._normal_inverse())
        return vertex.gl_normals(normals, self._normal_inverse(), False,
                                 self.caps[C.GL_RESCALE_NORMAL])

    # -- submission ----------------------------------------------------------------

    def _quad_runs_for(self, nq: int, immediate: bool, splits) -> np.ndarray:
        """The Mesa draw each of nq quads of a GL_QUADS batch belongs to, (nq,) int.

        Mesa's vbo merges consecutive glBegin(GL_QUADS)/glEnd blocks into one
        draw until a state change flushes it (``draw_epoch``, counted by the GL
        entry points); each glDrawArrays/glDrawElements is its own. A material
        attribute first set between glBegin and glEnd after some vertices (vertex
        index k in ``splits``) makes the vbo flush what it has: the quads before
        k // 4 end the current draw and the rest start a new one (measured).
        """
        key = (self.draw_epoch, "immediate") if immediate else None
        if key is None or key != self._last_quad_key:
            self._quad_runs += 1
        runs = np.full(nq, self._quad_runs, dtype=np.int64)
        for q in sorted({k // 4 for k in splits if k > 0 and k // 4 < nq}):
            self._quad_runs += 1
            runs[q:] = self._quad_runs
        self._last_quad_key = key
        return runs

    def _split_quads(self, batches: list[_Batch]) -> None:
        """Re-split quads as llvmpipe does for primitives that need clipping (measured).

        llvmpipe draws a quad (0,1,2,3) of glBegin/glEnd or glDrawArrays as
        (0,1,2), (0,2,3) — unless its (merged) primitive goes through the draw
        module's pipeline, which decomposes every quad of it as (0,1,3), (1,2,3):
        when any vertex lies outside the view volume, or under flat shading when
        lighting is on or the colours vary per vertex. glDrawElements and every
        display-list draw (Mesa compiles lists to indexed draws) always give
        (0,1,3), (1,2,3). All measured on Mesa 22.3.6; flat unlit with one
        colour, smooth lit and two-sided smooth keep the first split, and quad
        strips and polygons are split the same way on every path. The provoking vertex (3) is the same either way.
        """
        flagged = [b.quad_run[b.quad_flag] for b in batches if b.quad_run is not None]
        if not flagged:
            return
        runs = np.unique(np.concatenate(flagged))
        for b in batches:
            if b.quad_run is None:
                continue
            sel = np.isin(b.quad_run, runs)
            if not sel.any():
                continue
            q = b.tris[0::2, 0][sel]
            t = b.tris.reshape(-1, 2, 3).copy()
            t[sel, 0] = np.stack([q, q + 1, q + 3], 1)
            t[sel, 1] = np.stack([q + 1, q + 2, q + 3], 1)
            b.tris = t.reshape(-1, 3)

    def submit(self, mode: int, obj: np.ndarray, normals: np.ndarray, colors: np.ndarray,
               events=(), begin_state=None, immediate: bool = True,
               indexed: bool = False, splits=(), per_vertex_colors: bool = False,
               texcoords=None, fogcoords=None, edges: np.ndarray | None = None,
               assembled: tuple | None = None, defer: bool = False) -> None:
        """Queue one primitive batch: obj (N,4), normals (N,3), colours (N,4) per vertex
        (edges (N,) bool: the edge flags, all set when None; texcoords (N, ≤4) and
        fogcoords (N,) when given per vertex; ``assembled``: the (triangles, provoking
        vertices) of a filled triangle primitive already assembled onto obj's rows, from
        phong.gl._fastdraw; ``defer``: its transforms may wait for the flush, see
        :meth:`_deferred`).

        ``per_vertex_colors``: the colours came from a colour array or a glColor between
        glBegin and glEnd, not from the current colour alone (Mesa treats NaN apart).

        Everything lighting depends on is captured now (eye-space P and n, the
        materials, the enabled lights, the light model); ``shade`` itself runs at
        flush time over all consecutive batches sharing lights and light model.
        """
        if self.render_mode == C.GL_FEEDBACK:   # records, nothing drawn (phong.gl._feedback)
            _feedback.submit(self, mode, obj, self._feedback_colors(obj, normals, colors,
                                                                   events, begin_state),
                             _feedback_texcoords(self, texcoords, obj, normals), edges)
            return
        if self.render_mode != C.GL_RENDER:   # GL_SELECT: hits, nothing drawn
            _select.submit(self, mode, obj, triangulate)
            return
        n = obj.shape[0]
        if mode in _lines.MODES:  # quads of the triangle rasterizer (phong.gl._lines)
            eye, clip = vertex.eye_and_mesa_clip(obj, self.modelview, *self.mesa_matrices())
            flat = self.shade_model == C.GL_FLAT
            sizes = (_points.vertex_sizes(self, obj, self.mesa_matrices()[0],
                                          _lines.point_size(self))
                     if mode == C.GL_POINTS and _points.attenuated(self) else None)
            geo = (_prims.geometry(self, mode, clip, flat)
                   if sizes is None and _prims.eligible(self, mode)
                   else _lines.geometry(self, mode, clip, flat, sizes))
            if geo is None:
                return
            batch = _Batch(clip=geo[0], tris=geo[1], prov=geo[2], primary=None, expand=geo[3],
                           fog=_fragment.fog_coordinates(self, eye, fogcoords),
                           texcoord=_texture.texcoords(self, texcoords, n, obj, eye, normals))
            self._light_or_color(batch, n, eye, normals, colors, events, begin_state,
                                 per_vertex_colors)
            return
        if _lines.unfilled(self) and mode in _lines.POLYGON_MODES:  # glPolygonMode
            eye, _ = vertex.homogeneous(obj, self.modelview, self.projection)
            clip = vertex.mesa_clip(obj, *self.mesa_matrices())
            sizes = (_points.vertex_sizes(self, obj, self.mesa_matrices()[0],
                                          _lines.point_size(self))
                     if _points.attenuated(self) else None)
            fill, geo = _lines.outline(self, mode, clip, self.shade_model == C.GL_FLAT, edges,
                                       sizes)
            if fill is not None:  # faces already culled: the batch is not culled again
                batch = _Batch(clip=clip, tris=fill[0], prov=fill[1], primary=None, culled=True,
                               planes=_clipplanes.clip_space(self), offset=self._fill_offset(),
                               fog=_fragment.fog_coordinates(self, eye, fogcoords),
                               texcoord=_texture.texcoords(self, texcoords, n, obj, eye, normals))
                self._light_or_color(batch, n, eye, normals, colors, events, begin_state,
                                     per_vertex_colors)
            if geo is not None:
                batch = _Batch(clip=geo[0], tris=geo[1], prov=geo[2], primary=None,
                               expand=geo[3],
                               fog=_fragment.fog_coordinates(self, eye, fogcoords),
                               texcoord=_texture.texcoords(self, texcoords, n, obj, eye, normals))
                self._light_or_color(batch, n, eye, normals, colors, events, begin_state,
                                     per_vertex_colors)
            return
        tris, prov = triangulate(mode, n) if assembled is None else assembled
        if tris.shape[0] == 0:
            return
        if defer and assembled is not None and self._deferred(tris, prov, obj, normals, colors):
            return
        eye, clip = vertex.homogeneous(obj, self.modelview, self.projection)
        batch = _Batch(clip=clip, tris=tris, prov=prov, primary=None,
                       planes=_clipplanes.clip_space(self), offset=self._fill_offset(),
                       fog=_fragment.fog_coordinates(self, eye, fogcoords),
                       texcoord=_texture.texcoords(self, texcoords, n, obj, eye, normals))
        if mode == C.GL_QUADS:
            nq = tris.shape[0] // 2
            batch.quad_run = self._quad_runs_for(nq, immediate, splits)
            w = clip[:, 3:4]
            # (a non-finite vertex counts as outside: llvmpipe clips it, measured)
            outside = np.any(~(np.abs(clip[:, :3]) <= w), axis=1) | _clipplanes.outside(
                clip, batch.planes)
            outside = outside[: 4 * nq].reshape(nq, 4).any(1)
            # Flat shading of colours that vary per vertex (lit, or glColor / colour
            # arrays per vertex) goes through llvmpipe's draw pipeline too (measured).
            flat_varying = self.shade_model == C.GL_FLAT and (
                self.caps[C.GL_LIGHTING] or bool(np.ptp(colors[: 4 * nq], axis=0).any()))
            always = bool(indexed or self.list_depth > 0 or flat_varying)
            batch.quad_flag = outside | always
        elif mode == C.GL_QUAD_STRIP and not ((np.abs(clip[:, :3]) <= clip[:, 3:4]).all()
                                             and not _clipplanes.outside(clip, batch.planes).any()):
            # A quad strip with a vertex outside the view volume goes down llvmpipe's
            # clipping pipeline, which emits each quad's two triangles in the other order
            # (same diagonal; it shows where a non-planar quad overlaps itself): measured.
            tris = tris.reshape(-1, 2, 3)[:, ::-1].reshape(-1, 3).copy()
            batch.tris = tris
        self._light_or_color(batch, n, eye, normals, colors, events, begin_state,
                             per_vertex_colors)

    def _deferred(self, tris, prov, obj, normals, colors) -> bool:
        """Queue an assembled lit triangle batch with its transforms left to the flush
        (phong.gl._batched, one pass over every such batch), when nothing else needs its
        eye coordinates now: no fog, texturing, clip planes, polygon offset, GL_PHONG_WIN
        nor GL_RESCALE_NORMAL alone. What is captured is what ``submit`` captures: the
        modelview and projection of the draw (replaced, never written, by the matrix
        calls), materials, lights and light model. False: not deferred, nothing done."""
        caps = self.caps
        if (not caps[C.GL_LIGHTING] or self.shade_model == C.GL_PHONG_WIN or caps[C.GL_FOG]
                or (caps[C.GL_RESCALE_NORMAL] and not caps[C.GL_NORMALIZE])
                or _multitex.enabled_units(self) or _offset.active(self, C.GL_FILL) is not None
                or any(map(caps.get, _CLIP_PLANES))):
            return False
        n = obj.shape[0]
        front, back = self._vertex_materials(n, colors, (), None)
        front, back = self._mesa_shininess(front, back, ())
        batch = _Batch(clip=None, tris=tris, prov=prov, primary=None)
        batch.lit = dict(P=None, n=None, front=front, back=back, lights=self.enabled_lights(),
                         model=self.light_model())
        batch.defer = (obj, normals, self.modelview, self.projection,
                       _batched.NORMALIZE if caps[C.GL_NORMALIZE] else _batched.PLAIN)
        self._queue(batch)
        return True

    def _transform_deferred(self, batches: list[_Batch]) -> None:
        """The deferred batches' clip coordinates and lighting P and n, in one pass."""
        todo = [b for b in batches if b.defer is not None]
        if not todo:
            return
        # (into the raster target's buffers: the next flush reuses them, no fresh pages)
        P, clip, ne, starts = _batched.transform([b.defer for b in todo],
                                                 self._raster_target().reuse)
        for arr in (P, clip, ne):
            arr.flags.writeable = False   # read as the batches' own arrays: never written
        whole = _Rows(P, clip, ne)
        for k, b in enumerate(todo):
            a, z = int(starts[k]), int(starts[k + 1])
            b.clip = clip[a:z]
            b.lit["P"] = P[a:z]
            b.lit["n"] = ne[a:z]
            b.lit["rows"] = (whole, a, z)
            b.defer = None

    def _fill_offset(self):
        """(factor, units, viewport, depth range) when filled polygons are offset, else None."""
        fu = _offset.active(self, C.GL_FILL)
        return None if fu is None else (*fu, tuple(self.viewport), tuple(self.depth_range))

    def _light_or_color(self, batch: _Batch, n: int, eye, normals, colors, events,
                        begin_state, per_vertex_colors: bool = False) -> None:
        """Capture the batch's lighting inputs per vertex (or its clamped colours), queue it.

        ``per_vertex_colors``: the colours came from a colour array or a glColor between
        glBegin and glEnd, not from the current colour alone (Mesa treats NaN apart)."""
        if self.caps[C.GL_LIGHTING]:
            P = vertex.eye_points(eye)
            front, back = self._vertex_materials(n, colors, events, begin_state)
            front, back = self._mesa_shininess(front, back, events)
            lit = dict(P=P, n=self._eye_normals(normals), front=front, back=back,
                       lights=self.enabled_lights(), model=self.light_model())
            if self.shade_model == C.GL_PHONG_WIN and batch.expand is None:
                batch.phong = lit
                batch.primary = np.zeros((n, 4))
            else:
                batch.lit = lit
        else:
            if per_vertex_colors and np.isnan(colors).any():
                # A per-vertex unlit NaN channel is clamped to 1 at its vertex, a NaN
                # current colour is stored as 0 (measured; docs/GL-SEMANTICS.md §10)
                colors = np.where(np.isnan(colors), 1.0, colors)
            batch.primary = np.clip(colors, 0.0, 1.0)
            # points and lines of the current colour alone: Mesa's fragments get it
            # exactly, uninterpolated (docs/GL-SEMANTICS.md §20.1)
            batch.line_const = batch.expand is not None and not per_vertex_colors
        self._queue(batch)

    def _feedback_colors(self, obj, normals, colors, events, begin_state):
        """(front, back or None) clamped colours per vertex for feedback: lit as drawing
        lights them (back with two-sided lighting), else the vertex colours."""
        if not self.caps[C.GL_LIGHTING]:
            return np.clip(np.nan_to_num(colors, nan=1.0), 0.0, 1.0), None
        eye, _ = vertex.homogeneous(obj, self.modelview, self.projection)
        P = vertex.eye_points(eye)
        front, back = self._vertex_materials(obj.shape[0], colors, events, begin_state)
        front, back = self._mesa_shininess(front, back, events)
        model, lights, nrm = self.light_model(), self.enabled_lights(), self._eye_normals(normals)
        f = shade(P, nrm, lights, front, model).primary
        b = (shade(P, nrm, lights, front, model, back_material=back, back_facing=True).primary
             if model.two_side else None)
        return tuple(None if c is None else np.clip(np.where(np.isnan(c), 1.0, c), 0.0, 1.0)
                     for c in (f, b))

    def _light_batches(self, batches: list[_Batch]) -> None:
        """Evaluate ``shade`` for queued lit batches, one call per run sharing lights and model."""
        i = 0
        while i < len(batches):
            if batches[i].lit is None:
                i += 1
                continue
            first = batches[i].lit
            j = i + 1
            while (j < len(batches) and batches[j].lit is not None
                   and batches[j].lit["model"] is first["model"]
                   and _same(batches[j].lit["lights"], first["lights"])):
                j += 1
            group = batches[i:j]
            lits = [b.lit for b in group]
            sizes = [lit["P"].shape[0] for lit in lits]
            run = _run_of(lits)
            if run is not None:   # one slice of a deferred pass
                P, nrm = run[0].P[run[1]:run[2]], run[0].n[run[1]:run[2]]
            elif len(lits) == 1:   # (shade reads them as they are: no concatenated copy)
                P, nrm = lits[0]["P"], lits[0]["n"]
            else:
                P = np.concatenate([lit["P"] for lit in lits])
                nrm = np.concatenate([lit["n"] for lit in lits])
            front = _merge_materials([lit["front"] for lit in lits], sizes)
            model, lights = first["model"], first["lights"]
            f = shade(P, nrm, lights, front, model, terms=False)   # colours only
            split = np.cumsum(sizes)[:-1]
            parts = {"primary": f.primary,
                     "secondary": f.secondary if model.separate_specular else None}
            if model.two_side:
                back = _merge_materials([lit["back"] for lit in lits], sizes)
                b = shade(P, nrm, lights, front, model, back_material=back, back_facing=True,
                          terms=False)
                parts["back_primary"] = b.primary
                parts["back_secondary"] = b.secondary if model.separate_specular else None
            for name, arr in parts.items():
                if arr is None:
                    continue
                if np.isnan(arr).any():  # Mesa's clamp of a lit colour takes NaN to 1 (measured)
                    arr = np.where(np.isnan(arr), 1.0, arr)
                for batch, piece in zip(group, np.split(arr, split), strict=True):
                    setattr(batch, name, piece)
            for batch in group:
                batch.lit = None
            i = j
        for batch in batches:
            if batch.expand is not None:  # per-vertex colours -> the drawn vertices
                e = batch.expand
                batch.expand.finish(batch)
                # fog and texture coordinates interpolate as smooth colours do, flat or not
                for name in ("fog", "texcoord"):
                    val = getattr(batch, name)
                    if val is not None:
                        setattr(batch, name, _interpolated(e, val))

    def _raster_key(self):
        kind = {C.GL_FLAT: "flat", C.GL_SMOOTH: "smooth"}.get(self.shade_model, "phong")
        if not self.caps[C.GL_LIGHTING] and kind == "phong":
            kind = "smooth"
        return (tuple(self.viewport), tuple(self.depth_range),
                _CULL_NAMES[self.cull_face_mode] if self.caps[C.GL_CULL_FACE] else "none",
                "ccw" if self.front_face == C.GL_CCW else "cw",
                bool(self.caps[C.GL_DEPTH_TEST]), _fragment.FUNCS[self.depth_func],
                bool(self.depth_mask), kind, self.color_mask, _fragment.key(self))

    def _queue(self, batch: _Batch) -> None:
        if self.bitmap_cache is not None:   # glBitmap's pending fragments first
            _bitmaps.flush_cache(self)
        key = self._raster_key()
        if batch.expand is not None:  # points and lines: never culled, lit per vertex
            key = (*key[:2], "none", *key[3:7], "smooth" if key[7] == "phong" else key[7], *key[8:])
        elif batch.culled:
            key = (*key[:2], "none", *key[3:])
        if self._pending:
            last = self._pending[-1].phong
            # points and lines are rasterized apart (with a guard band: see flush)
            quads = _pass_kind(self._pending[-1]) != _pass_kind(batch)
            if key != self._pending_key or quads or (last is None) != (batch.phong is None) or (
                    last is not None and (last["model"] is not batch.phong["model"]
                                          or not _same(last["lights"], batch.phong["lights"]))):
                self.flush()
        self._pending_key = key
        self._pending.append(batch)

    # -- rasterization -------------------------------------------------------------

    def flush(self) -> None:
        """Rasterize everything queued: through the pipeline's fragment stage, on the path
        it chooses for this state (phong.pipeline.fragment.choose_path)."""
        if self.bitmap_cache is not None:   # glBitmap's pending fragments (phong.gl._bitmaps)
            _bitmaps.flush_cache(self)
        if not self._pending:
            return
        _fastdraw.seal(self)   # the last fast draw's batch, complete
        if _queries.ACTIVE in self.misc:   # an occlusion query counts first (phong.gl._queries)
            _queries.count_flush(self)
        batches, key = self._pending, self._pending_key
        self._pending, self._pending_key = [], None
        if isinstance(batches[0].expand, _prims.Direct) and _prims.draw(self, batches, key):
            return   # plain points and lines, set up and drawn directly (phong.gl._prims)
        viewport, depth_range, cull, front_face, depth_test, func, mask, kind, cmask, ops = key
        state = fragment.FragmentState(depth_test=depth_test, depth_func=func,
                                       depth_mask=bool(mask), color_mask=tuple(cmask),
                                       **_fragment.fragment_state(ops))
        # the quads of points and lines, clipped as lines already, are not clipped again
        guard = {"guard_band": _lines.GUARD_BAND} if batches[0].expand is not None else {}
        ordered = fragment.choose_path(state) == fragment.ORDERED
        # opaque smooth or flat colours, every channel: the winners path (below)
        winners = WINNERS and kind != "phong" and not guard and not ordered
        if winners:
            prepare_winners()   # cold cache: the helper process compiles the later kernels
        self._transform_deferred(batches)
        self._split_quads(batches)
        for b in batches:
            if b.planes is not None:  # §2.12: user clip planes, before the view volume's
                _clipplanes.clip_batch(b)
            if b.offset is not None:  # §3.6.5: polygon offset of filled faces
                _offset.apply_fill(b)
        if viewport[2] == 0 or viewport[3] == 0:
            return
        offs = np.cumsum([0] + [b.clip.shape[0] for b in batches])
        run = _run_of([b.lit for b in batches]) if batches[0].lit is not None and all(
            b.lit is not None for b in batches) else None
        clip = (run[0].clip[run[1]:run[2]] if run is not None
                else np.concatenate([b.clip for b in batches]))
        tris = np.concatenate([b.tris + o for b, o in zip(batches, offs[:-1], strict=True)],
                              out=self._raster_target().reuse(
                                  "flush_tris", (sum(b.tris.shape[0] for b in batches), 3),
                                  np.int64))
        finite = None
        if not np.isfinite(clip).all():
            # A vertex that is not finite (GL 2.1 §2.1.1: no interruption): llvmpipe draws
            # none of the triangles that use it, and the rest as usual (measured).
            finite = np.isfinite(clip).all(axis=1)[tris].all(axis=1)
            clip = np.where(np.isfinite(clip), clip, 0.0)
            tris = tris[finite]
        phong_tex = None   # GL_PHONG_WIN's one 2D texture (phong.gl._phong_tex)
        if kind == "phong" and state.per_fragment_ops:
            if _phong_tex.supported(state.texture) and not replace(
                    state, texture=None).per_fragment_ops:
                phong_tex = state.texture
            else:
                _missing.warn_once("GL_PHONG_WIN with fog, scissor, alpha test, stencil, "
                                   "blending, logic op, GL_COMBINE or textures other than "
                                   "one 2D unit", "per-pixel lighting takes the visibility "
                                   "path, without them")
        if guard:  # llvmpipe's own depth planes of the points' and lines' quads
            guard["depth_frame"] = _lines.depth_frame(batches)
        raster = dict(viewport=viewport, depth_range=depth_range, cull=cull,
                      front_face=front_face, depth_test=depth_test, depth_func=func,
                      depth_write=bool(mask and depth_test), **guard)
        if kind != "phong" and ordered:
            # texturing and fog alone: on the depth test's winners (pipeline.texturing)
            visible = VISIBLE_TEXTURING and not guard and _texturing.visible_ok(state)
            if visible:
                binned = raster_core.visibility(self._raster_target(), clip, tris, **raster)
                if binned.count == 0:
                    return
            else:
                binned = raster_core.binned(self._raster_target(), clip, tris, **raster)
                if binned.empty or binned.items.shape[0] == 0:
                    return
            aa = _lines.coverage_inputs(batches) if guard else None   # before expansion
            cframe = _lines.color_frames(batches) if guard else None
            self._light_batches(batches)
            colours = self._colors(batches, offs, kind == "flat", finite)
            # llvmpipe's line planes on this path too (docs/GL-SEMANTICS.md §20.3)
            lpl = _lines.line_planes(cframe, batches) if cframe is not None else None
            fog = None
            if state.fog is not None:
                fog = np.concatenate([b.fog if b.fog is not None else np.zeros(b.clip.shape[0],
                                                                              np.float32)
                                      for b in batches])
            texcoord = None
            if state.texture is not None:
                nc = max((b.texcoord.shape[1] for b in batches if b.texcoord is not None), default=4)
                texcoord = np.concatenate([b.texcoord if b.texcoord is not None else
                                           np.zeros((b.clip.shape[0], nc), np.float32)
                                           for b in batches])
            if visible:
                _texturing.shade_visible(binned, self.color, tris,
                                         vertex_color_table(*colours[:4]), state,
                                         two_sided=colours[2] is not None,
                                         flat_vertex=colours[4], fog=fog, texcoord=texcoord)
                return
            fragment.draw_ordered(binned, self._raster_target().depth, self.color, tris,
                                  vertex_color_table(*colours[:4]), state,
                                  two_sided=colours[2] is not None, flat_vertex=colours[4],
                                  fog=fog, stencil=self.stencil, texcoord=texcoord,
                                  line_coverage=aa, line_planes=lpl)
            return
        if winners:
            # from the visibility buffer straight into the colour buffer
            # (pipeline.renderer.resolve_winners)
            colours = []

            def light(_binned) -> None:   # on this thread while the others start the
                self._light_batches(batches)   # visibility pass (it needs no colour)
                colours.extend(self._colors(batches, offs, kind == "flat", finite))

            vis = raster_core.visibility(self._raster_target(), clip, tris, during=light,
                                         **raster)
            if vis.count == 0:
                return
            resolve_winners(self.color, vis, tris, *colours)
            return
        if phong_tex is not None:
            vis = raster_core.visibility(self._raster_target(), clip, tris, **raster)
            frags = vis.fragments(self._raster_target())
        else:
            frags = raster_core.rasterize(self._raster_target(), clip, tris, **raster)
        if frags.pixel.size == 0:
            return
        aa = _lines.coverage_inputs(batches) if guard else None
        cframe = _lines.color_frames(batches) if guard else None
        self._light_batches(batches)
        if phong_tex is not None:
            primary, secondary = self._phong_colors(batches, frags, tris, terms=True)
            tc = np.concatenate([b.texcoord[:, :4] if b.texcoord is not None else
                                 np.tile(np.float32([0, 0, 0, 1]), (b.clip.shape[0], 1))
                                 for b in batches])
            if finite is not None:
                tc = np.where(np.isfinite(tc), tc, 0)
            fragment.write_masked(self.color, frags.pixel, _phong_tex.textured(
                vis, tris, tc, phong_tex, frags.pixel, primary, secondary), state.color_mask)
        elif kind == "phong":
            fragment.write_masked(self.color, frags.pixel, self._phong_colors(batches, frags, tris),
                                  state.color_mask)
        else:  # every channel written (else the ordered path, above)
            resolve_colors(self.color, frags, tris, *self._colors(batches, offs, kind == "flat", finite))
            if cframe is not None:   # llvmpipe's line planes (docs/GL-SEMANTICS.md §20)
                _lines.apply_line_colors(self.color, self.width, frags, tris, cframe, batches)
        if aa is not None:  # GL_LINE_SMOOTH's coverage in the alpha (phong.gl._lines)
            _lines.apply_coverage(self.color, frags, tris, aa)

    def _colors(self, batches, offs, flat: bool, finite=None):
        """The batches' lit colours as resolve_colors takes them: (primary, secondary,
        back_primary, back_secondary, flat_vertex), None where absent."""

        def cat(name, fallback):
            vals = [getattr(b, name) for b in batches]
            if all(v is None for v in vals):
                return None
            return np.concatenate([v if v is not None else getattr(b, fallback)
                                   if fallback else np.zeros_like(b.primary)
                                   for v, b in zip(vals, batches, strict=True)])

        primary = np.concatenate([b.primary for b in batches])
        secondary = cat("secondary", None)
        back_primary = cat("back_primary", "primary")
        back_secondary = None
        if back_primary is not None and secondary is not None:
            back_secondary = np.concatenate([
                b.back_secondary if b.back_secondary is not None
                else (b.secondary if b.secondary is not None else np.zeros_like(b.primary))
                for b in batches])
        flat_vertex = None
        if flat:
            flat_vertex = np.concatenate([b.prov + o for b, o in zip(batches, offs[:-1], strict=True)])
            if finite is not None:
                flat_vertex = flat_vertex[finite]
        return primary, secondary, back_primary, back_secondary, flat_vertex

    def _phong_colors(self, batches: list[_Batch], frags, tris, terms: bool = False):
        """GL_PHONG_WIN: the batches' per-vertex P, n and materials, lit per fragment by the
        pipeline (they share lights and light model, see :meth:`_queue`)."""
        phs = [b.phong for b in batches]
        sizes = [p["P"].shape[0] for p in phs]
        P = np.concatenate([p["P"] for p in phs])
        n = np.concatenate([p["n"] for p in phs])
        front = _merge_materials([p["front"] for p in phs], sizes)
        back = _merge_materials([p["back"] for p in phs], sizes)
        return phong_fragment_colors(frags, tris, P, n, phs[0]["lights"], front, back,
                                     phs[0]["model"], build=_state.material, terms=terms)

    def clear(self, color: bool, depth: bool, stencil: bool = False, accum: bool = False
              ) -> None:
        """glClear (GL 2.1 §4.2.3): the buffers asked for, inside the scissor box when the
        scissor test is on, under the colour, depth and stencil write masks."""
        self.flush()
        x0, y0, x1, y1 = _fragment.scissor_rect(self)
        whole = (x0, y0, x1, y1) == (0, 0, self.width, self.height)
        if color:
            cc = np.clip(self.clear_color, 0.0, 1.0)
            if all(self.color_mask) and whole:
                framebuffer.fill_color(self.color, cc)
            else:
                img = self.color.reshape(self.height, self.width, 4)
                for i, m in enumerate(self.color_mask):
                    if m:
                        img[y0:y1, x0:x1, i] = cc[i]
        if depth and self.depth_mask:
            d = float(np.clip(self.clear_depth, 0.0, 1.0))
            if whole and self._target is not None:
                self._target.clear_depth(d)
            else:
                self.depth[y0:y1, x0:x1] = d
        if stencil and self.stencil is not None:
            low = (1 << self.stencil_bits) - 1
            s, w = self.clear_stencil & low, self.stencil_writemask[0] & low
            region = self.stencil[y0:y1, x0:x1]
            region[...] = (region & np.uint8(~w & low)) | np.uint8(s & w)
        if accum:
            _accum.clear(self, x0, y0, x1, y1)


# ---------------------------------------------------------------------------
# The current context.

_current: Context | None = None


def _feedback_texcoords(ctx: Context, given, obj, normals) -> np.ndarray:
    """(N, 4) texture coordinates for feedback: after texgen and the texture matrix when
    texturing, else the vertices' own (or the current one) — llvmpipe reports them either
    way, through unit 0's texture matrix only while unit 0 textures (Mesa's _TexMatEnabled;
    measured, docs/GL-SEMANTICS.md §28.1)."""
    from phong.gl import _arrays, _multitex

    n = obj.shape[0]
    units = _multitex.enabled_units(ctx)
    if units:   # unit 0's, after its texgen and matrix
        eye, _ = vertex.homogeneous(obj, ctx.modelview, ctx.projection)
        tc = _texture.texcoords(ctx, given, n, obj, eye, normals, mesa=True)
        if tc is not None:
            return np.asarray(tc[:, :4], np.float64)
    if isinstance(given, list):   # per unit (phong.gl._multitex): unit 0's
        given = given[0] if given else None
    tc = np.broadcast_to(_arrays.state(ctx).texcoord.astype(np.float64), (n, 4)).copy()
    if given is not None:
        g = np.asarray(given, np.float64).reshape(n, -1)
        tc = np.tile([0.0, 0.0, 0.0, 1.0], (n, 1))
        tc[:, :g.shape[1]] = g
    if 0 not in units:
        return tc
    return _texture.mesa_matrix_product(tc, _multitex.mesa_matrix(ctx, 0)).astype(np.float64)


def current() -> Context:
    """The current context, created (300×300, GLUT's default window size) on first use."""
    global _current
    if _current is None:
        _current = Context(300, 300, make_current=False)
    return _current


def set_current(ctx: Context | None) -> None:
    global _current
    _current = ctx


def make_context(width: int, height: int, stencil: bool = False, accum: bool = False
                 ) -> Context:
    """A new context of width × height (with an 8-bit stencil buffer and a 16-bit
    accumulation buffer if asked), made current."""
    return Context(width, height, make_current=True, stencil=stencil, accum=accum)
