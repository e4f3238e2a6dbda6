"""The vertex transforms of many queued batches in one compiled pass (GL 2.1 §2.11, §2.11.3).

A draw loop with a matrix change per object (glPushMatrix, glTranslate, glDrawElements …,
glPopMatrix per sphere) queues one batch per object. ``Context.submit`` transforms each
with its own NumPy calls and ``np.linalg.inv``; for fast-path draws (phong.gl._fastdraw)
it queues them *deferred* instead, with their object rows and the modelview and projection
of the draw, and the flush transforms every deferred batch here at once:

- eye = MV·v, clip = PR·eye per row, the arithmetic of ``vertex._homogeneous``;
- the eye normals n·M⁻¹ with GL_NORMALIZE as ``_eyenormals.normalized``, without it (and
  without GL_RESCALE_NORMAL) as ``vertex.gl_normals``: ``_row_times``, a row with a NaN
  set to zero;
- M⁻¹ of the modelview's 3×3 as ``Context._normal_inverse`` takes it (``np.linalg.inv``,
  ``np.linalg.pinv`` for a singular one), all the batches' matrices in one stacked call
  (LAPACK's per-matrix solve: the same bits as one matrix at a time).

Each output row is the same function of its input row and matrices as the per-batch code,
in the same operation order, so the values are bit for bit those of ``submit``'s own
transforms (tests/gl/test_batched.py).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from phong.gl._eyenormals import _F32_MAX, eye_normal

NORMALIZE, PLAIN = 1, 0   # the normal modes a deferred batch can have


@njit(cache=True, nogil=True, error_model="numpy")
def _transform(obj, nrm, starts, src, MV, PR, INV, modes, eye, clip, ne, fmax):
    for k in range(starts.shape[0] - 1):
        M, P, Q, mode = MV[k], PR[k], INV[k], modes[k]
        d = src[k] - starts[k]   # output row v reads input row v + d
        for v in range(starts[k], starts[k + 1]):
            x, y, z, w = obj[v + d, 0], obj[v + d, 1], obj[v + d, 2], obj[v + d, 3]
            ex = M[0, 0] * x + M[0, 1] * y + M[0, 2] * z + M[0, 3] * w
            ey = M[1, 0] * x + M[1, 1] * y + M[1, 2] * z + M[1, 3] * w
            ez = M[2, 0] * x + M[2, 1] * y + M[2, 2] * z + M[2, 3] * w
            ew = M[3, 0] * x + M[3, 1] * y + M[3, 2] * z + M[3, 3] * w
            eye[v, 0], eye[v, 1], eye[v, 2] = ex, ey, ez   # what lighting takes (P_eye)
            for r in range(4):
                clip[v, r] = P[r, 0] * ex + P[r, 1] * ey + P[r, 2] * ez + P[r, 3] * ew
            ne[v, 0], ne[v, 1], ne[v, 2] = eye_normal(nrm[v + d, 0], nrm[v + d, 1],
                                                      nrm[v + d, 2], Q, mode == 1, fmax)


def inverse3(mv: np.ndarray) -> np.ndarray:
    """M⁻¹ of one modelview's 3×3, as ``Context._normal_inverse``."""
    m3 = mv[:3, :3]
    try:
        return np.linalg.inv(m3)
    except np.linalg.LinAlgError:
        return np.linalg.pinv(m3)


def inverses3(mvs: list[np.ndarray]) -> np.ndarray:
    """(K, 3, 3) :func:`inverse3` of K modelviews (one stacked LAPACK call unless one of
    them is singular)."""
    m3 = np.array([m[:3, :3] for m in mvs], dtype=np.float64)
    try:
        return np.linalg.inv(m3)
    except np.linalg.LinAlgError:
        return np.array([inverse3(m) for m in mvs])


def transform(parts: list[tuple], alloc=None) -> tuple[np.ndarray, np.ndarray, np.ndarray,
                                                     np.ndarray]:
    """``parts``: per batch (obj (V, 4), object normals (V, 3), modelview, projection,
    normal mode). Returns (eye positions xyz (ΣV, 3) — ``vertex.eye_points``' P, clip
    (ΣV, 4), eye normals (ΣV, 3), row starts (K + 1,)), float64, the batches' rows in
    order. ``alloc(name, shape, dtype)``: where the three results go (default: new arrays;
    the GL context passes its raster target's reusable buffers, RasterTarget.reuse)."""
    sizes = [p[0].shape[0] for p in parts]
    starts = np.zeros(len(parts) + 1, np.int64)
    np.cumsum(sizes, out=starts[1:])
    obj, nrm = parts[0][0], parts[0][1]
    if all(p[0] is obj and p[1] is nrm for p in parts):
        # the same rows for every batch (a draw loop over one shape, phong.gl._fastdraw's
        # kept arrays): read in place, not copied once per batch
        src = np.zeros(len(parts), np.int64)
    else:
        src = starts[:-1]
        if len(parts) > 1:
            obj = np.concatenate([p[0] for p in parts])
            nrm = np.concatenate([p[1] for p in parts])
    obj = np.ascontiguousarray(obj, np.float64)
    nrm = np.ascontiguousarray(nrm, np.float64)
    mvs = [p[2] for p in parts]
    MV = np.array(mvs, dtype=np.float64)
    PR = np.array([p[3] for p in parts], dtype=np.float64)
    INV = inverses3(mvs)
    modes = np.array([p[4] for p in parts], np.int64)
    V = int(starts[-1])
    if alloc is None:
        eye, clip, ne = np.empty((V, 3)), np.empty((V, 4)), np.empty((V, 3))
    else:
        eye, clip, ne = (alloc("deferred_eye", (V, 3), np.float64),
                         alloc("deferred_clip", (V, 4), np.float64),
                         alloc("deferred_normal", (V, 3), np.float64))
    _transform(obj, nrm, starts, src, MV, PR, INV, modes, eye, clip, ne, _F32_MAX)
    return eye, clip, ne, starts
