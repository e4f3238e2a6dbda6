"""The fragment stage (GL 2.1 §3.8-§4.1): per-fragment operations in submission order.

GL applies, to every fragment a primitive produces and in the order primitives are
submitted: texturing (§3.8), colour sum (§3.9), fog (§3.10), then the per-fragment
operations on the framebuffer: scissor, alpha test, stencil test, depth test (§4.1.2-
§4.1.6), blending, dithering, logic op (§4.1.8-§4.1.10), and the write masks (§4.2.2).

Two paths run it (docs/ARCHITECTURE.md, "The fragment stage"):

- the **visibility-buffer path** (:mod:`phong.pipeline.raster` + :mod:`phong.pipeline.resolve`):
  one winning fragment per pixel, coloured once at the end. Exact whenever what a pixel
  ends up holding depends only on the last fragment that passes the depth test: no
  blending, alpha test, stencil or logic op (texturing, colour sum and fog are functions
  of the fragment alone, and so can run on the winner);
- the **ordered path** (here): every fragment of every bin entry, tile by tile, entries in
  submission order, each through the enabled operations in GL's order against the
  framebuffer. Implemented so far: depth test, depth mask, colour mask; the other
  operations plug in between them (see ``ordered_tiles``).

:func:`choose_path` picks the path per draw from its :class:`FragmentState`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from phong.pipeline.pixel import clamp01, lerp3, pixel_weights
from phong.pipeline.raster._kernels import (
    _clamp_span,
    _depth_pass,
    _entry_setup,
    _tile_rect,
    coverage_setup,
    entry_map,
    entry_row,
)
from phong.pipeline.raster.core import TILE, Binned
from phong.pipeline.raster.tables import ENTRY_COLS, TRI
from phong.runtime.jit import smax, smin
from phong.runtime.threads import interleave, n_threads, ro, run_parts

__all__ = ["FragmentState", "choose_path", "draw_ordered", "ORDERED", "VISIBILITY"]

VISIBILITY, ORDERED = "visibility", "ordered"


@dataclass(frozen=True)
class FragmentState:
    """What the fragment stage does to one draw's fragments (GL's state at the draw).

    ``color_mask``: (r, g, b, a) channels written (glColorMask); ``depth_mask``: the depth
    buffer is written where the test passes (glDepthMask); ``depth_test`` / ``depth_func``
    (glDepthFunc's name, see phong.pipeline.raster.DEPTH_FUNCS). The operations still to
    come (texture, fog, alpha test, stencil, blend, logic op) become fields here; any of
    them enabled makes :func:`choose_path` answer ORDERED.
    """

    depth_test: bool = True
    depth_func: str = "less"
    depth_mask: bool = True
    color_mask: tuple[bool, bool, bool, bool] = (True, True, True, True)

    @property
    def masks_all(self) -> bool:
        return all(self.color_mask)


def choose_path(state: FragmentState) -> str:
    """VISIBILITY when the last passing fragment of each pixel decides its value and every
    channel is written; else ORDERED. (Per-channel masks are exact on the visibility path
    too, by restoring the masked channels of the pixels written; the ordered path does
    it per fragment, and is where blending and stencil will need it.)"""
    return VISIBILITY if state.masks_all else ORDERED


@njit(cache=True, inline="always")
def _fragment_color(attr, i0, i1, i2, prov, flat, split, b0, b1, b2, c):
    """Channel c of the fragment's colour, unclamped: the provoking vertex's (flat, GL
    2.1 §2.14.7) or the perspective-correct interpolation of the vertex colours (§3.5.1),
    plus the secondary colour interpolated apart when ``split`` (colour sum, §3.9)."""
    if flat:
        v = attr[prov, c]
        if split:
            v = v + attr[prov, c + 4]
        return v
    v = lerp3(b0, b1, b2, attr[i0, c], attr[i1, c], attr[i2, c])
    if split:
        v = v + lerp3(b0, b1, b2, attr[i0, c + 4], attr[i1, c + 4], attr[i2, c + 4])
    return v


@njit(cache=True, nogil=True, error_model="numpy")
def ordered_tiles(T, V, tris, verts, sweight, sorig, tile_start, items, region, ts, ntx, W,
                  zlo, zhi, func, write, max_entries, tiles, otris, front_facing, attr,
                  back_offset, flat_vertex, mask, depth, color):
    """The ordered path over the listed tiles (one thread's share): per tile, the bin
    entries in submission order; per entry, every covered pixel centre (the coverage of
    raster_tiles: exact integer edge functions, the same spans), in GL's order:

        [texture → colour sum → fog → alpha test → stencil]   (to come)
        depth test (func against depth[p]) → depth write if ``write``
        [blend → logic op]                                     (to come)
        colour write of the channels ``mask`` keeps

    depth (H·W) float32 and color (H·W, 4) float32 are the framebuffer (GL order, row 0 =
    bottom); tiles own disjoint pixels, so threads never share one. attr: per-vertex
    colours (4 columns, or 8 = primary | secondary), rows V.. the back colours (read by
    back-facing triangles when back_offset = V); flat_vertex (T,): the provoking vertex
    of each input triangle, or empty for smooth shading. Each value is the visibility
    path's bit for bit (same setup, weights, interpolation, clamp)."""
    tab = np.empty((1, ENTRY_COLS))
    flat = flat_vertex.shape[0] > 0
    split = attr.shape[1] == 8
    for q in range(tiles.shape[0]):
        k = tiles[q]
        x0, x1, y0, y1 = _tile_rect(k, region, ts, ntx)
        for e in range(tile_start[k], tile_start[k + 1]):
            s = items[e]
            (A0, B0, C0, A1, B1, C1, A2, B2, C2, za, zx, zy,
             jlo, jhi, ilo, ihi) = coverage_setup(s, tris, verts, x0, x1, y0, y1)
            if jlo > jhi or ilo > ihi:
                continue
            _entry_setup(s, T, V, tris, verts, sweight, sorig, tab, 0)
            m00, m01, m02, m10, m11, m12, m20, m21, m22 = entry_map(tab, 0)
            t = np.int64(tab[0, TRI])
            off = back_offset if not front_facing[t] else 0
            i0, i1, i2 = otris[t, 0] + off, otris[t, 1] + off, otris[t, 2] + off
            prov = (flat_vertex[t] + off) if flat else 0
            v0 = 1.0 / np.float64(abs(A0)) if A0 != 0 else 0.0
            v1 = 1.0 / np.float64(abs(A1)) if A1 != 0 else 0.0
            v2 = 1.0 / np.float64(abs(A2)) if A2 != 0 else 0.0
            for j in range(jlo, jhi + 1):
                lo, hi = _clamp_span(A0, v0, B0 * j + C0, ilo, ihi)
                lo, hi = _clamp_span(A1, v1, B1 * j + C1, lo, hi)
                lo, hi = _clamp_span(A2, v2, B2 * j + C2, lo, hi)
                if lo > hi:
                    continue
                fj = np.float64(j)
                zc = za + fj * zy
                e1r, e2r, a1, a2, fa, w0, w1, w2 = entry_row(tab, 0, fj)
                for i in range(lo, hi + 1):
                    fi = np.float64(i)
                    zf = np.float32(smin(smax(zc + fi * zx, zlo), zhi))
                    p = j * W + i
                    # depth test (§4.1.6) and depth mask (§4.2.2)
                    if not _depth_pass(func, zf, depth[p]):
                        continue
                    if write:
                        depth[p] = zf
                    b0, b1, b2 = pixel_weights(e1r + fi * a1, e2r + fi * a2, fa, w0, w1, w2,
                                               m00, m01, m02, m10, m11, m12, m20, m21, m22)
                    # colour write under the colour mask (§4.2.2)
                    for ch in range(4):
                        if mask[ch]:
                            color[p, ch] = clamp01(_fragment_color(
                                attr, i0, i1, i2, prov, flat, split, b0, b1, b2, ch))


_NO_FLAT = np.empty(0, np.int64)
_NO_FLAT.flags.writeable = False


def draw_ordered(binned: Binned, depth: np.ndarray, color: np.ndarray, triangles: np.ndarray,
                 attr: np.ndarray, state: FragmentState, two_sided: bool = False,
                 flat_vertex: np.ndarray | None = None) -> None:
    """Run the ordered path over one draw's binned triangles into the framebuffer:
    ``depth`` (H, W) float32 and ``color`` (H·W, 4) float32, both GL orientation.

    ``attr``: per-vertex colours, clamped per vertex, (V, 4) or (V, 8) = primary |
    secondary; with ``two_sided`` rows V..2V−1 are the back colours (what
    phong.pipeline.renderer.resolve_colors takes, as one array). ``state``'s depth test and
    masks must be those ``binned`` was made with (func and write are read from it)."""
    if binned.empty or binned.items.shape[0] == 0:
        return
    busy = np.flatnonzero(np.diff(binned.tile_start))
    parts = interleave(busy.astype(np.int64), n_threads() if len(binned.items) >= 64 else 1)
    mask = np.array(state.color_mask, dtype=np.bool_)
    V = binned.V
    args = (binned.T, V, binned.tris, binned.verts, ro(binned.sweight), ro(binned.sorig),
            ro(binned.tile_start), ro(binned.items), ro(binned.region), TILE, binned.ntx,
            binned.width, binned.zlo, binned.zhi, binned.func, binned.write,
            binned.max_entries)
    rest = (ro(np.ascontiguousarray(triangles, dtype=np.int64)),
            ro(np.ascontiguousarray(binned.front_facing, dtype=np.bool_)),
            ro(np.ascontiguousarray(attr, dtype=np.float32)), np.int64(V if two_sided else 0),
            _NO_FLAT if flat_vertex is None else ro(np.ascontiguousarray(flat_vertex,
                                                                         dtype=np.int64)),
            ro(mask), depth.reshape(-1), color)
    run_parts(ordered_tiles, [args + (p,) + rest for p in parts])


def write_masked(color: np.ndarray, pixel: np.ndarray, values: np.ndarray,
                 color_mask) -> None:
    """color[pixel] ← values (P, 4), only in the channels ``color_mask`` keeps (glColorMask,
    §4.2.2): the visibility path's colour write, one value per pixel."""
    if all(color_mask):
        color[pixel] = values
        return
    keep = np.array(color_mask, dtype=bool)
    px = color[pixel]
    px[:, keep] = values[:, keep]
    color[pixel] = px
