"""rasterize(): clip-space triangles -> the fragments that won each pixel.

Stages (all Numba, no Python loop per triangle or pixel); all but 3 run on disjoint
shares of the work in parallel threads (vertex / triangle ranges, interleaved tiles:
no two threads write the same pixel):

1. ``transform_vertices`` — outcodes against near/far and the viewport's x/y planes,
   viewport transform and 1/256-pixel snapping.
2. ``setup_triangles`` — facing, culling, trivial reject, bounding boxes; a triangle
   entirely inside takes this fast path and is never touched by the clipper.
3. ``clip_triangles`` — only triangles that cross a plane; sub-triangles carry the
   weights of the original vertices so clipping stays invisible to the caller.
4. ``bin_triangles`` — per-tile lists in submission order.
5. ``raster_tiles`` — visibility pass, per tile: exact int64 edge functions, early
   depth test, the winning bin entry per pixel.
6. ``resolve_tiles`` — perspective-correct barycentrics for the winners only,
   compacted to (P,) arrays.

:func:`visibility` runs stages 1-5 and returns the :class:`Visibility` buffer: the
renderer resolves it straight into the image (``phong._image``), tile by tile, and
turns it into :class:`Fragments` (stage 6) only when asked. :func:`rasterize` is both.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from phong.pipeline.raster._clip import clip_triangles, transform_vertices
from phong.pipeline.raster._kernels import (
    SMALL,
    bin_triangles,
    raster_tiles,
    resolve_tiles,
    setup_triangles,
)
from phong.pipeline.raster.tables import V_XW, V_YW, V_Z
from phong.pipeline.raster.target import RasterTarget
from phong.runtime import warmup as _warmup
from phong.runtime.threads import interleave, n_threads, ranges, ro, run_parts, run_shared

__all__ = ["rasterize", "visibility", "visibility_pass", "binned", "window_vertices", "Binned",
           "Visibility", "Fragments", "DEPTH_FUNCS", "CULL_MODES", "FRONT_FACES", "TILE"]

DEPTH_FUNCS = {
    "never": 0, "less": 1, "equal": 2, "lequal": 3,
    "greater": 4, "notequal": 5, "gequal": 6, "always": 7,
}
CULL_MODES = {"none": (False, False), "back": (False, True), "front": (True, False),
              "front_and_back": (True, True)}
FRONT_FACES = ("ccw", "cw")
TILE = 32          # tile edge in pixels
# Pixels beyond the viewport before x/y clipping. llvmpipe clips at the viewport itself:
# with a guard band, edges leaving the viewport cover slightly different pixels.
GUARD_BAND = 0
MIN_SHARE = 16384  # vertices / triangles per thread below which one thread does it all
# what binned() passes on when no triangle crosses a plane, shared by every frame (left
# writeable, as the arrays they stand for: the kernels' specializations stay the same;
# they are empty, and no kernel writes sub_start)
_NO_WEIGHTS = np.empty((0, 3))
_NO_ORIG = np.empty(0, np.int64)
_NO_SUB = np.zeros(1, np.int64)
_NO_STATUS = np.empty(0, np.int8)
_NO_BBOX = np.empty((0, 4), np.int16)


@dataclass(frozen=True)
class Fragments:
    """The pixels one rasterize() call wrote, one per pixel (the last winner).

    pixel (P,) int64 flat index into H*W (row 0 = bottom); tri (P,) int64 original
    triangle; bary (P,3) float32 perspective-correct weights of its vertices;
    depth (P,) float32 window z; front_facing (T,) bool per input triangle.
    """

    pixel: np.ndarray
    tri: np.ndarray
    bary: np.ndarray
    depth: np.ndarray
    front_facing: np.ndarray

    def __len__(self) -> int:
        return int(self.pixel.shape[0])


@dataclass(frozen=True, eq=False)
class Visibility:
    """The visibility buffer of one rasterize pass: per 32×32 tile, the bin entry that won
    each pixel (``vis``, tile-major, −1 = none), and what resolving an entry needs.

    Setup triangles s < T are input triangles, s >= T clipped sub-triangles (their vertex
    weights in ``sweight``, original triangle in ``sorig``). Arrays are the target's
    reusable buffers: they stay valid while this object lives (the target allocates new
    ones for the next pass meanwhile).
    """

    T: int
    V: int
    tris: np.ndarray          # (T + S, 3) setup triangles
    verts: np.ndarray         # (V + S', 6) window vertices
    sweight: np.ndarray
    sorig: np.ndarray
    tile_start: np.ndarray    # (ntiles + 1,) bin entries of tile k: tile_start[k]..[k+1]
    items: np.ndarray         # bin entries → setup triangle
    region: np.ndarray        # (x0, y0, x1, y1) pixels the tiles cover
    ntx: int
    width: int
    height: int
    vis: np.ndarray
    tile_count: np.ndarray    # pixels won per tile
    parts: list               # the tiles each thread owns
    zlo: float
    zhi: float
    front_facing: np.ndarray  # (T,) bool
    status: np.ndarray        # (T,) int8 setup status: 0 = culled or outside, else drawn

    @property
    def count(self) -> int:
        """Pixels covered (fragments that won)."""
        return int(self.tile_count.sum())

    @cached_property
    def max_entries(self) -> int:
        """The most bin entries of one tile (computed once: every image kernel asks)."""
        return int(np.diff(self.tile_start).max()) if len(self.tile_start) > 1 else 0

    def fragments(self, pool: RasterTarget | None = None) -> Fragments:
        """Stage 6: the winners as compact (P,) arrays, tile by tile, row by row
        (into ``pool``'s reusable buffers if given)."""
        ntiles = self.tile_count.shape[0]
        tile_offset = np.zeros(ntiles, np.int64)
        np.cumsum(self.tile_count[:-1], out=tile_offset[1:])
        P = int(tile_offset[-1] + self.tile_count[-1]) if ntiles else 0

        def buf(name, shape, dtype):
            return np.empty(shape, dtype) if pool is None else pool.reuse(name, shape, dtype)

        pixel = buf("pixel", (P,), np.int64)
        tri = buf("tri", (P,), np.int64)
        bary = buf("bary", (P, 3), np.float32)
        fdepth = buf("fdepth", (P,), np.float32)
        if P:
            run_parts(resolve_tiles, [(self.T, self.V, self.tris, self.verts, self.sweight,
                                       self.sorig, self.tile_start, self.items, self.region,
                                       TILE, self.ntx, self.width, self.vis, self.zlo,
                                       self.zhi, p, self.tile_count, tile_offset,
                                       self.max_entries, pixel, tri, bary, fdepth)
                                      for p in self.parts])
        return Fragments(pixel, tri, bary, fdepth, self.front_facing)


def _check_choice(name: str, value: object, allowed: Sequence[str]) -> str:
    if not isinstance(value, str) or value.lower() not in allowed:
        raise ValueError(f"{name} must be one of {', '.join(allowed)}; got {value!r}")
    return value.lower()


def _check_inputs(target, clip, triangles, viewport, depth_range, check_indices=True):
    if not isinstance(target, RasterTarget):
        raise ValueError(f"target must be a RasterTarget, got {type(target).__name__}")
    d = target.depth
    if (not isinstance(d, np.ndarray) or d.dtype != np.float32 or not d.flags.c_contiguous
            or d.shape != (target.height, target.width)):
        raise ValueError("target.depth must be a C-contiguous (height, width) float32 array")
    if not (type(clip) is np.ndarray and clip.dtype == np.float64 and clip.ndim == 2
            and clip.flags.c_contiguous):  # (the Renderer's own clip array skips these)
        clip = _clip_array(clip)
    elif clip.shape[1] != 4:
        raise ValueError(f"clip must have shape (V, 4), got {clip.shape}")
    # a sum is finite when every term is (cheaper than an elementwise test; an overflow
    # of the sum alone falls through to the exact test)
    if not np.isfinite(clip.sum()) and not np.isfinite(clip).all():
        bad = int(np.flatnonzero(~np.isfinite(clip).all(axis=1))[0])
        raise ValueError(f"clip must be finite; vertex {bad} is {clip[bad].tolist()}")
    if not (type(triangles) is np.ndarray and triangles.dtype == np.int64
            and triangles.ndim == 2 and triangles.shape[1] == 3
            and triangles.flags.c_contiguous):
        tris = _triangle_array(triangles)
    else:
        tris = triangles
    if tris.size and check_indices:
        lo, hi = int(tris.min()), int(tris.max())
        if lo < 0 or hi >= clip.shape[0]:
            raise ValueError(f"triangles must index vertices 0..{clip.shape[0] - 1}, "
                             f"got range {lo}..{hi}")
    if viewport.__class__ is tuple and len(viewport) == 4 and all(
            v.__class__ is int for v in viewport):
        vx, vy, vw, vh = viewport
    else:
        try:
            vx, vy, vw, vh = (int(v) for v in viewport)
            if any(int(v) != v for v in viewport):
                raise TypeError
        except (TypeError, ValueError):
            raise ValueError(
                f"viewport must be 4 integers (x, y, width, height), got {viewport!r}") from None
    if vw <= 0 or vh <= 0:
        raise ValueError(f"viewport width and height must be > 0, got {viewport!r}")
    try:
        n, f = (float(v) for v in depth_range)
    except (TypeError, ValueError):
        raise ValueError(
            f"depth_range must be 2 numbers (near, far), got {depth_range!r}") from None
    if not (0.0 <= n <= 1.0 and 0.0 <= f <= 1.0):
        raise ValueError(f"depth_range values must be in [0, 1], got {depth_range!r}")
    return clip, tris, (vx, vy, vw, vh), (n, f)


def _clip_array(clip) -> np.ndarray:
    """clip as a C-contiguous (V, 4) float64 array, or a ValueError naming it."""
    clip = np.asarray(clip)
    if clip.ndim != 2 or clip.shape[1] != 4:
        raise ValueError(f"clip must have shape (V, 4), got {clip.shape}")
    if not np.issubdtype(clip.dtype, np.number) or np.iscomplexobj(clip):
        raise ValueError(f"clip must be a real array, got dtype {clip.dtype}")
    return np.ascontiguousarray(clip, dtype=np.float64)


def _triangle_array(triangles) -> np.ndarray:
    """triangles as a C-contiguous (T, 3) int64 array, or a ValueError naming them."""
    tris = np.asarray(triangles)
    if tris.ndim != 2 or tris.shape[1] != 3:
        raise ValueError(f"triangles must have shape (T, 3), got {tris.shape}")
    if tris.size and not np.issubdtype(tris.dtype, np.integer):
        raise ValueError(f"triangles must be an integer array, got dtype {tris.dtype}")
    return np.ascontiguousarray(tris, dtype=np.int64)


def _window_transform(viewport, depth_range,
                      guard_band: float = GUARD_BAND) -> tuple[np.ndarray, float, float]:
    """transform_vertices' viewport parameters and clip-plane factors (x/y planes at the
    viewport plus ``guard_band`` pixels)."""
    (vx, vy, vw, vh), (zn, zf) = viewport, depth_range
    vp = np.array([vw / 2, vx + vw / 2, vh / 2, vy + vh / 2, (zf - zn) / 2, (zn + zf) / 2])
    return vp, 1.0 + 2.0 * guard_band / vw, 1.0 + 2.0 * guard_band / vh


def window_vertices(clip: np.ndarray, viewport: Sequence[int],
                    depth_range: Sequence[float] = (0.0, 1.0)) -> tuple[np.ndarray, np.ndarray]:
    """Stage 1 alone, as :func:`binned` runs it: window vertices (V, VERT.size) float64 (X, Y
    in fixed point, 1/256 pixel, exact integers; see tables.VERT) and outcodes (V,) uint8 of
    clip coordinates (V, 4) float64 (a vertex outside the view volume has outcode != 0 and
    X = Y = 0)."""
    clip = ro(np.ascontiguousarray(clip, dtype=np.float64))
    vp, kx, ky = _window_transform(tuple(int(v) for v in viewport), tuple(float(v) for v in depth_range))
    verts = np.empty((clip.shape[0], 6), np.float64)
    outcode = np.empty(clip.shape[0], np.uint8)
    if clip.shape[0]:
        transform_vertices(clip, verts, outcode, vp, kx, ky, False, 0, clip.shape[0])
    return verts, outcode


def rasterize(
    target: RasterTarget,
    clip: np.ndarray,
    triangles: np.ndarray,
    viewport: Sequence[int] | None = None,
    depth_range: Sequence[float] = (0.0, 1.0),
    cull: str = "none",
    front_face: str = "ccw",
    depth_test: bool = True,
    depth_func: str = "less",
    depth_write: bool = True,
    *,
    guard_band: float = GUARD_BAND,
    depth_frame: np.ndarray | None = None,
) -> Fragments:
    """Rasterize (T,3) triangles of (V,4) clip-space vertices into target, in submission
    order, as GL does; returns the Fragments written (see the raster/ contract).
    ``guard_band``: pixels beyond the viewport before x/y clipping (the quads of points
    and lines, already clipped as lines, are not clipped again); with one, the pixels
    drawn are the framebuffer's, not only the viewport's (llvmpipe draws a wide point or
    line whole: measured). ``depth_frame`` (V, 3): see :func:`binned`.
    """
    _warmup.start("fragments")  # cold cache: a helper process compiles the later kernels
    return visibility(target, clip, triangles, viewport, depth_range, cull, front_face,
                      depth_test, depth_func, depth_write, guard_band=guard_band,
                      depth_frame=depth_frame).fragments(target)


def binned(
    target: RasterTarget,
    clip: np.ndarray,
    triangles: np.ndarray,
    viewport: Sequence[int] | None = None,
    depth_range: Sequence[float] = (0.0, 1.0),
    cull: str = "none",
    front_face: str = "ccw",
    depth_test: bool = True,
    depth_func: str = "less",
    depth_write: bool = True,
    *,
    indices_checked: bool = False,
    clear_depth: float | None = None,
    guard_band: float = GUARD_BAND,
    depth_frame: np.ndarray | None = None,
) -> Binned:
    """Stages 1-4 of :func:`rasterize` (same arguments): vertices, setup and culling,
    clipping, binning into tiles in submission order; what the visibility pass (stage 5)
    or the ordered fragment path (phong.pipeline.fragment) runs over.
    ``indices_checked``: the caller guarantees 0 <= triangles < V (a phong Mesh does).
    ``clear_depth``: clear the depth buffer to this value first, as
    ``target.clear_depth`` does (when the viewport is the whole target, within the
    visibility pass itself: the buffer is written once, not cleared then read).
    ``depth_frame`` (V, 3): per vertex, the (z, x, y) the triangles' depth planes are
    fitted through instead of its window z and position, where finite (the quads of points
    and lines carry llvmpipe's own line coefficients this way: raster.lines.depth_frame)."""
    if viewport is None and isinstance(target, RasterTarget):
        viewport = (0, 0, target.width, target.height)
    clip, tris, (vx, vy, vw, vh), (zn, zf) = _check_inputs(
        target, clip, triangles, viewport, depth_range, not indices_checked)
    cull_front, cull_back = CULL_MODES[_check_choice("cull", cull, tuple(CULL_MODES))]
    ccw_front = _check_choice("front_face", front_face, FRONT_FACES) == "ccw"
    func = DEPTH_FUNCS[_check_choice("depth_func", depth_func, tuple(DEPTH_FUNCS))]
    write = bool(depth_write)
    if not depth_test:  # GL: no test and no depth write when the test is disabled
        func, write = DEPTH_FUNCS["always"], False

    # read-only views: one compiled specialization whatever the caller's flags
    clip, tris = ro(clip), ro(tris)
    V, T = clip.shape[0], tris.shape[0]
    W, H = target.width, target.height
    if guard_band > 0:  # primitives drawn whole beyond the viewport: the framebuffer's pixels
        bounds = (0, 0, W, H)
    else:
        bounds = (max(vx, 0), max(vy, 0), min(vx + vw, W), min(vy + vh, H))
    region = np.array(bounds, np.int64)
    vp, kx, ky = _window_transform((vx, vy, vw, vh), (zn, zf), guard_band)
    zlo, zhi = min(zn, zf), max(zn, zf)
    clear = -1.0  # the visibility pass clears the depth buffer (>= 0) or reads it (< 0)
    if clear_depth is not None:
        if bounds == (0, 0, W, H) and T > 0:
            clear = target.checked_clear(clear_depth)
        else:
            target.clear_depth(clear_depth)

    # 1-2. vertices, then triangle classification / setup
    # room for clipped vertices after the input ones (grown when a frame needs more)
    verts_all = target.reuse("verts", (V + target._clip_reserve, 6), np.float64)
    verts = verts_all[:V]
    outcode = target.scratch("outcode", (V,), np.uint8)
    threads = n_threads()
    t_shares = ranges(T, min(threads, T // MIN_SHARE + 1))  # (setup's and binning's)
    run_parts(transform_vertices, [(clip, verts, outcode, vp, kx, ky, False, a, b)
                                   for a, b in ranges(V, min(threads, V // MIN_SHARE + 1))])
    if depth_frame is not None:
        rows = np.flatnonzero(np.isfinite(depth_frame[:, 0]))
        verts[rows, V_Z] = depth_frame[rows, 0]
        verts[rows, V_XW] = depth_frame[rows, 1]
        verts[rows, V_YW] = depth_frame[rows, 2]
    status = target.reuse("status", (T,), np.int8)  # kept by the Visibility
    front = target.reuse("front", (T,), np.bool_)
    bbox = target.scratch("bbox", (T, 4), np.int16)  # pixel bounds < 16384
    widest = np.zeros((len(t_shares), 1), np.int64)  # each share's widest box drawn
    run_parts(setup_triangles, [(tris, verts, outcode, clip, region, cull_front, cull_back,
                                 ccw_front, status, front, bbox, widest[r], a, b)
                                for r, (a, b) in enumerate(t_shares)])
    ntx = max(-(-(int(region[2] - region[0])) // TILE), 0)
    nty = max(-(-(int(region[3] - region[1])) // TILE), 0)
    ntiles = ntx * nty
    if T == 0 or ntiles == 0:
        return Binned(T, V, tris, verts, np.empty((0, 3)), np.empty(0, np.int64),
                      np.zeros(ntiles + 1, np.int64), np.empty(0, np.int32), region, ntx,
                      W, H, zlo, zhi, front, status, func, write, clear, True, None)

    # 3. clipping, only for triangles that cross a plane
    ids = np.flatnonzero(status == 2)
    n = ids.shape[0]
    nsv = nst = 0
    if n:
        sclip = np.empty((n * 9, 4))
        sweight = np.empty((n * 9, 3))
        stris = np.empty((n * 7, 3), np.int64)
        sorig = np.empty(n * 7, np.int64)
        sub_start = np.zeros(n + 1, np.int64)
        nsv, nst = clip_triangles(clip, tris, ids, kx, ky, sclip, sweight, stris, sorig,
                                  sub_start)
    else:  # (the common case: nothing crosses a plane) no clipper arrays
        sweight, sorig, sub_start = _NO_WEIGHTS, _NO_ORIG, _NO_SUB
    if nsv > target._clip_reserve:  # rare: grow the reserve, keep the transformed vertices
        target._clip_reserve = 2 * nsv
        verts_all = target.reuse("verts", (V + target._clip_reserve, 6), np.float64)
        verts_all[:V] = verts
    verts_all = verts_all[:V + nsv]
    if nst:
        sverts = verts_all[V:]
        s_out = np.empty(nsv, np.uint8)
        s_status = np.empty(nst, np.int8)
        s_bbox = np.empty((nst, 4), np.int16)
        sclip, sweight, stris = ro(sclip[:nsv]), sweight[:nsv], ro(stris[:nst])
        transform_vertices(sclip, sverts, s_out, vp, kx, ky, True, 0, nsv)
        s_out[:] = 0
        setup_triangles(stris, sverts, s_out, sclip, region, False, False, True,
                        s_status, np.empty(nst, np.bool_), s_bbox, np.zeros(1, np.int64), 0,
                        nst)
        # one triangle list for the tile kernels: sub-triangles index the appended vertices
        tris_all = ro(np.concatenate([tris, stris + V]))
    else:
        tris_all = tris
        s_status, s_bbox = _NO_STATUS, _NO_BBOX

    # 4. binning in submission order (contiguous triangle ranges per thread); the tile
    # kernels' narrow specialization (wide None) when nothing was clipped and every box
    # drawn is narrower than SMALL pixels: it has only the code such boxes take
    wide = None if n == 0 and int(widest.max()) < SMALL else True
    shares = t_shares
    counts = np.zeros((len(shares), ntiles), np.int64)
    dummy = np.empty(0, np.int32)
    args = [(status, bbox, sub_start, s_status, s_bbox, region[0], region[1], TILE, ntx)
            for _ in shares]
    # each share's first clipped triangle (its sub-triangles' place in sub_start)
    first_ids = [int(np.searchsorted(ids, t0)) if n else 0 for t0, _ in shares]
    run_parts(bin_triangles, [a + (counts[r], dummy, False, t0, t1, first_ids[r],
                                   tris_all, verts_all, wide)
                              for r, (a, (t0, t1)) in enumerate(zip(args, shares, strict=True))])
    tile_start = np.zeros(ntiles + 1, np.int64)
    per_tile = counts[0] if len(shares) == 1 else counts.sum(axis=0)  # bin entries per tile
    np.cumsum(per_tile, out=tile_start[1:])
    if len(shares) == 1:  # (one share, the common case: its cursors are the tile starts)
        cursors = tile_start[None, :-1].copy()
    else:
        cursors = tile_start[:-1] + np.cumsum(counts, axis=0) - counts
    items = target.reuse("items", (int(tile_start[-1]),), np.int32)
    run_parts(bin_triangles, [a + (cursors[r], items, True, t0, t1, first_ids[r],
                                   tris_all, verts_all, wide)
                              for r, (a, (t0, t1)) in enumerate(zip(args, shares, strict=True))])

    b = Binned(T, V, tris_all, verts_all, sweight, sorig, tile_start, items, region,
               ntx, W, H, zlo, zhi, front, status, func, write, clear, False, wide)
    # what the image stages ask of the tile counts, from those at hand (cached properties)
    b.__dict__["max_entries"] = int(per_tile.max())
    b.__dict__["busy_tiles"] = int(np.count_nonzero(per_tile))
    return b


@dataclass(frozen=True, eq=False)
class Binned:
    """Setup triangles binned into 32×32 tiles in submission order (stages 1-4): the
    input of the visibility pass and of the ordered fragment path. Fields as Visibility's,
    plus the depth state (func: DEPTH_FUNCS value, write) and ``clear`` (>= 0: the pass
    clears the depth buffer to it); ``empty``: no triangle or no tile; ``wide``: the
    tile kernels' argument, None when nothing was clipped and every box drawn is
    narrower than SMALL pixels (their narrow specialization, PERFORMANCE.md cold8), else
    True."""

    T: int
    V: int
    tris: np.ndarray
    verts: np.ndarray
    sweight: np.ndarray
    sorig: np.ndarray
    tile_start: np.ndarray
    items: np.ndarray
    region: np.ndarray
    ntx: int
    width: int
    height: int
    zlo: float
    zhi: float
    front_facing: np.ndarray
    status: np.ndarray
    func: int
    write: bool
    clear: float
    empty: bool
    wide: bool | None

    @property
    def ntiles(self) -> int:
        return int(self.tile_start.shape[0] - 1)

    @cached_property
    def max_entries(self) -> int:
        return int(np.diff(self.tile_start).max()) if len(self.tile_start) > 1 else 0

    @cached_property
    def busy_tiles(self) -> int:
        """Tiles with at least one bin entry."""
        return int(np.count_nonzero(np.diff(self.tile_start)))


def visibility(
    target: RasterTarget,
    clip: np.ndarray,
    triangles: np.ndarray,
    viewport: Sequence[int] | None = None,
    depth_range: Sequence[float] = (0.0, 1.0),
    cull: str = "none",
    front_face: str = "ccw",
    depth_test: bool = True,
    depth_func: str = "less",
    depth_write: bool = True,
    *,
    indices_checked: bool = False,
    clear_depth: float | None = None,
    guard_band: float = GUARD_BAND,
    depth_frame: np.ndarray | None = None,
    during: Callable[[Binned], None] | None = None,
    vis_room: np.ndarray | None = None,
) -> Visibility:
    """Stages 1-5 of :func:`rasterize` (same arguments): the depth buffer is updated and
    the winner of every pixel recorded; resolving them is left to the caller.
    ``indices_checked``: the caller guarantees 0 <= triangles < V (a phong Mesh does).
    ``clear_depth``: clear the depth buffer to this value first, as
    ``target.clear_depth`` does (when the viewport is the whole target, within the
    visibility pass itself: the buffer is written once, not cleared then read).
    ``during(binned)``: work of the caller's that needs stages 1-4 only (the setup status:
    Gouraud's vertex lighting), done on the calling thread while the other threads
    start the visibility pass, before it joins them.
    ``vis_room``: a 1-D int32 C-contiguous buffer of the caller's, free from stage 5 on, to
    record the winners in when it is large enough (else the target's "vis" buffer)."""
    b = binned(target, clip, triangles, viewport, depth_range, cull, front_face, depth_test,
               depth_func, depth_write, indices_checked=indices_checked,
               clear_depth=clear_depth, guard_band=guard_band, depth_frame=depth_frame)
    return visibility_pass(target, b, target.depth, during, vis_room)


def visibility_pass(target: RasterTarget, b: Binned, depth: np.ndarray,
                    during: Callable[[Binned], None] | None = None,
                    vis_room: np.ndarray | None = None) -> Visibility:
    """Stage 5 over Binned ``b``: the visibility buffer (in ``target``'s reusable
    buffers), ``depth`` (H, W) float32 tested and updated as b's depth state says (cleared
    in the pass when b.clear >= 0). ``during``: as in :func:`visibility`. The same b gives
    the same buffer and depth every time (a Frame shaded forward runs it when asked for
    fragments)."""
    T, V, W, H, ntx, region, zlo, zhi = b.T, b.V, b.width, b.height, b.ntx, b.region, b.zlo, b.zhi
    ntiles = b.ntiles
    first = None if during is None else (lambda: during(b))
    if b.empty:
        if first is not None:
            first()
        return Visibility(T, V, b.tris, b.verts, b.sweight, b.sorig, b.tile_start, b.items,
                          region, ntx, W, H, np.full(ntiles * TILE * TILE, -1, np.int32),
                          np.zeros(ntiles, np.int64), [], zlo, zhi, b.front_facing, b.status)
    tris_all, verts_all, sweight, sorig = b.tris, b.verts, b.sweight, b.sorig
    tile_start, items, front, status = b.tile_start, b.items, b.front_facing, b.status
    func, write, clear, threads = b.func, b.write, b.clear, n_threads()

    # 5. visibility pass
    depth = depth.reshape(-1)
    n_vis = ntiles * TILE * TILE
    vis = (vis_room[:n_vis] if vis_room is not None and vis_room.shape[0] >= n_vis
           else target.reuse("vis", (n_vis,), np.int32))
    tile_count = np.zeros(ntiles, np.int64)
    # the tiles with triangles (and, when clearing, the others)
    busy = (np.arange(ntiles, dtype=np.int64) if clear >= 0.0
            else np.flatnonzero(np.diff(tile_start)))
    work = len(items) + (ntiles if clear >= 0.0 else 0)
    used = threads if work >= 64 else 1
    parts = interleave(busy, used)  # each thread's tiles, for the passes after this one
    # the threads take the tiles GRAB at a time from one list (an even split waits for the
    # later thread: the one woken, or the one that did ``during`` first)
    run_shared(raster_tiles, (tris_all, verts_all, tile_start, items, region, TILE, ntx, W,
                              depth, vis, func, write, zlo, zhi, clear, busy, tile_count,
                              np.zeros(1, np.int64), 0, b.wide), used, first)

    out = Visibility(T, V, tris_all, verts_all, sweight, sorig, tile_start, items, region,
                     ntx, W, H, vis, tile_count, parts, zlo, zhi, front, status)
    out.__dict__["max_entries"] = b.max_entries  # (the same tile lists)
    return out
