"""Face and vertex normals of triangle meshes.

A triangle (v0, v1, v2) faces the side from which it is seen counter-clockwise
(GL's default front face, glFrontFace(GL_CCW)); its normal is

    n_f = (v1 − v0) × (v2 − v0),        |n_f| = 2 · area

A vertex normal is the normalized weighted sum of the unit normals of the faces
around the vertex, n_v = normalize(Σ_f w_f n̂_f), with the three weightings of
the literature:

    uniform   w_f = 1             (Gouraud 1971: the plain mean)
    area      w_f = area_f        (the sum of the raw cross products)
    angle     w_f = α_f(v)        (Thürmer & Wüthrich 1998: the interior angle at v)

Only angle weighting is independent of how a flat region is triangulated
(docs/GL-SEMANTICS.md §5, "Worked values": the corner of a triangulated cube).

Degenerate triangles — zero area, or an area that is rounding noise relative
to their edge lengths — have a zero normal, and vertices whose faces cancel or
that belong to no face get a zero normal; nothing here returns NaN.
"""

from __future__ import annotations

import math
from typing import Literal

import numpy as np
from numba import njit

from phong.runtime.jit import helper
from phong.runtime.threads import ro, run_parts, shares

__all__ = ["face_normals", "face_areas", "vertex_normals", "corner_angles",
           "centroids_and_normals", "Weighting"]

Weighting = Literal["uniform", "area", "angle"]

# |(v1 − v0) × (v2 − v0)| below this fraction of the summed squared edge
# lengths is rounding noise (its direction is meaningless): the triangle is
# degenerate. For a sliver, the ratio is about sin of its smallest angle / 3.
_DEGENERATE_EPS = 1e-12
# A weighted normal sum shorter than this fraction of the summed weights has
# cancelled out (e.g. two coincident faces of opposite winding): zero, not noise.
_CANCEL_EPS = 1e-12
_PARALLEL_MIN = 32768  # triangles below which one thread is faster


def _check(vertices, triangles) -> tuple[np.ndarray, np.ndarray]:
    """Validated float64 (N, 3) vertices and int64 (T, 3) triangles."""
    v = np.asarray(vertices, dtype=np.float64)
    if v.ndim != 2 or v.shape[1] != 3:
        raise ValueError(f"vertices must have shape (N, 3); got {v.shape}")
    t = np.asarray(triangles)
    if t.size == 0:
        t = t.reshape(0, 3)
    if t.ndim != 2 or t.shape[1] != 3:
        raise ValueError(f"triangles must have shape (T, 3); got {t.shape}")
    if t.size and not np.issubdtype(t.dtype, np.integer):
        raise ValueError(f"triangles must hold integer vertex indices; got dtype {t.dtype}")
    t = t.astype(np.int64, copy=False)
    if t.size and (t.min() < 0 or t.max() >= len(v)):
        raise ValueError(
            f"triangles must index vertices in [0, {len(v) - 1}]; "
            f"got indices in [{t.min()}, {t.max()}]"
        )
    return v, t


@helper
def face_normal(x0, y0, z0, x1, y1, z1, x2, y2, z2, normalize):
    """(v1 − v0) × (v2 − v0) of one triangle, unit if ``normalize``, and whether it is
    degenerate (its normal is then (0, 0, 0) when normalized): the only place the face
    normal is computed. Operations in NumPy's order (np.cross, np.linalg.norm, np.sum);
    the division by the length is guarded (_jit.helper: error_model="numpy")."""
    ax, ay, az = x1 - x0, y1 - y0, z1 - z0  # e01
    bx, by, bz = x2 - x0, y2 - y0, z2 - z0  # e02
    dx, dy, dz = x2 - x1, y2 - y1, z2 - z1  # e12
    cx = ay * bz - az * by
    cy = az * bx - ax * bz
    cz = ax * by - ay * bx
    twice_area = math.sqrt(cx * cx + cy * cy + cz * cz)
    scale = ((ax * ax + bx * bx + dx * dx) + (ay * ay + by * by + dy * dy)
             + (az * az + bz * bz + dz * dz))
    degenerate = twice_area <= _DEGENERATE_EPS * scale  # also catches 0 <= 0
    if normalize:
        if degenerate or not twice_area > 0.0:
            return 0.0, 0.0, 0.0, degenerate
        return cx / twice_area, cy / twice_area, cz / twice_area, degenerate
    return cx, cy, cz, degenerate


@njit(cache=True, nogil=True)
def _face_rows(v, t, normalize, out, degenerate, start, stop):
    for i in range(start, stop):
        a, b, c = t[i, 0], t[i, 1], t[i, 2]
        out[i, 0], out[i, 1], out[i, 2], degenerate[i] = face_normal(
            v[a, 0], v[a, 1], v[a, 2], v[b, 0], v[b, 1], v[b, 2], v[c, 0], v[c, 1], v[c, 2],
            normalize)


@njit(cache=True, nogil=True)
def _centroid_rows(v, t, centroid, normal, start, stop):
    for i in range(start, stop):
        a, b, c = t[i, 0], t[i, 1], t[i, 2]
        x0, y0, z0 = np.float64(v[a, 0]), np.float64(v[a, 1]), np.float64(v[a, 2])
        x1, y1, z1 = np.float64(v[b, 0]), np.float64(v[b, 1]), np.float64(v[b, 2])
        x2, y2, z2 = np.float64(v[c, 0]), np.float64(v[c, 1]), np.float64(v[c, 2])
        centroid[i, 0] = (x0 + x1 + x2) / 3.0
        centroid[i, 1] = (y0 + y1 + y2) / 3.0
        centroid[i, 2] = (z0 + z1 + z2) / 3.0
        normal[i, 0], normal[i, 1], normal[i, 2], _ = face_normal(
            x0, y0, z0, x1, y1, z1, x2, y2, z2, True)


def _cross_products(v: np.ndarray, t: np.ndarray,
                    normalize: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Normals (v1 − v0) × (v2 − v0) (T, 3) (unit with ``normalize``, degenerate ones zero)
    and a (T,) mask of degenerate triangles."""
    c = np.empty((t.shape[0], 3))
    degenerate = np.empty(t.shape[0], np.bool_)
    if t.shape[0]:
        v, t = ro(np.ascontiguousarray(v)), ro(np.ascontiguousarray(t))
        run_parts(_face_rows, [(v, t, normalize, c, degenerate) + r
                               for r in shares(len(t), _PARALLEL_MIN)])
    return c, degenerate


def centroids_and_normals(vertices: np.ndarray,
                          triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Centroid and unit face normal (K, 3) float64 of each triangle (K, 3) over vertices
    (N, 3) float32 or float64 (indices not checked): where flat shading lights it."""
    t = ro(np.ascontiguousarray(triangles, dtype=np.int64))
    v = ro(np.ascontiguousarray(vertices))
    centroid = np.empty((t.shape[0], 3))
    normal = np.empty((t.shape[0], 3))
    if t.shape[0]:
        run_parts(_centroid_rows, [(v, t, centroid, normal) + r
                                   for r in shares(len(t), _PARALLEL_MIN)])
    return centroid, normal


def face_normals(vertices: np.ndarray, triangles: np.ndarray,
                 normalize: bool = True) -> np.ndarray:
    """Face normals (v1 − v0) × (v2 − v0) of triangles (T, 3) over vertices (N, 3) -> (T, 3).

    Unit length with ``normalize`` (else length 2·area); degenerate triangles give (0, 0, 0).
    """
    v, t = _check(vertices, triangles)
    return _face_normals(v, t, normalize)


def _face_normals(v: np.ndarray, t: np.ndarray, normalize: bool = True) -> np.ndarray:
    c, degenerate = _cross_products(v, t, normalize)
    c[degenerate] = 0.0
    return c


def face_areas(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Triangle areas ½|(v1 − v0) × (v2 − v0)| (T,) float64."""
    v, t = _check(vertices, triangles)
    c, _ = _cross_products(v, t)
    return 0.5 * np.linalg.norm(c, axis=1)


def corner_angles(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Interior angles (radians) at the three corners of each triangle -> (T, 3).

    α = atan2(|a × b|, a · b) for the two edges a, b leaving the corner: accurate
    near 0 and π (unlike acos), and 0 for a zero-length edge.
    """
    v, t = _check(vertices, triangles)
    return _corner_angles(v, t)


def _corner_angles(v: np.ndarray, t: np.ndarray) -> np.ndarray:
    p = v[t]  # (T, 3 corners, 3)
    a = np.roll(p, -1, axis=1) - p  # edge to the next corner
    b = np.roll(p, 1, axis=1) - p  # edge to the previous corner
    return np.arctan2(np.linalg.norm(np.cross(a, b), axis=2), np.sum(a * b, axis=2))


def vertex_normals(vertices: np.ndarray, triangles: np.ndarray,
                   weights: Weighting = "uniform") -> np.ndarray:
    """Unit vertex normals (N, 3): normalize(Σ_f w_f n̂_f) over the faces around each vertex.

    ``weights``: "uniform" (w = 1), "area" (w = area) or "angle" (w = interior angle
    at the vertex). Vertices in no face, or whose face normals cancel, get (0, 0, 0).
    """
    if weights not in ("uniform", "area", "angle"):
        raise ValueError(f"weights must be 'uniform', 'area' or 'angle'; got {weights!r}")
    v, t = _check(vertices, triangles)
    c, degenerate = _cross_products(v, t)
    twice_area = np.linalg.norm(c, axis=1)
    n_f = np.divide(c, twice_area[:, None], out=np.zeros_like(c),
                    where=~degenerate[:, None])  # (T, 3) unit, or zero if degenerate
    if weights == "uniform":
        w = np.ones(t.shape)
    elif weights == "area":
        w = np.repeat(0.5 * twice_area[:, None], 3, axis=1)
    else:
        w = _corner_angles(v, t)
    w[degenerate] = 0.0  # degenerate faces weigh nothing

    # Scatter each corner's weighted face normal onto its vertex: one bincount per axis.
    idx = t.ravel()
    contrib = (w[:, :, None] * n_f[:, None, :]).reshape(-1, 3)  # (3T, 3)
    N = len(v)
    total = np.stack([np.bincount(idx, contrib[:, k], minlength=N) for k in range(3)],
                     axis=1).astype(np.float64)  # (an empty bincount is int64)
    weight_sum = np.bincount(idx, w.ravel(), minlength=N).astype(np.float64)

    length = np.linalg.norm(total, axis=1, keepdims=True)
    keep = length[:, 0] > _CANCEL_EPS * weight_sum
    return np.divide(total, length, out=np.zeros_like(total), where=keep[:, None])
