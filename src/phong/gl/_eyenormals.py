"""GL_NORMALIZE's eye normals in one compiled pass (GL 2.1 §2.11.3).

``phong.pipeline.vertex.gl_normals`` with ``normalize=True`` in about ten NumPy calls per
batch: a draw loop of small batches (a sphere per glDrawElements run) pays for the calls,
not the arithmetic. :func:`normalized` does the same operations in the same order on
scalars, so the normals are bit for bit those of gl_normals (tests/gl/test_eye_normals.py):

- n_e = n·M⁻¹ per row (``vertex._row_times``: x·M[0, c] + y·M[1, c] + z·M[2, c]);
- s = (x² + y²) + z², NumPy's sum of three (left to right);
- zero where s exceeds the float32 maximum (Mesa normalizes in float32), else n_e / √s,
  a zero length dividing by 1;
- zero for a row with a NaN (Mesa's LIT takes max(NaN, 0) to 0).
"""

from __future__ import annotations

import numpy as np
from numba import njit

_F32_MAX = float(np.finfo(np.float32).max)


@njit(inline="always", nogil=True, error_model="numpy")
def eye_normal(x, y, z, M, normalize, fmax):
    """One row's n·M⁻¹ (``M`` = M⁻¹), normalized if asked, zero for a NaN (module docstring)."""
    ex = x * M[0, 0] + y * M[1, 0] + z * M[2, 0]
    ey = x * M[0, 1] + y * M[1, 1] + z * M[2, 1]
    ez = x * M[0, 2] + y * M[1, 2] + z * M[2, 2]
    if normalize:
        s = (ex * ex + ey * ey) + ez * ez
        if s > fmax:
            return 0.0, 0.0, 0.0
        r = np.sqrt(s)
        d = r if r > 0 else 1.0
        ex, ey, ez = ex / d, ey / d, ez / d
    if np.isnan(ex) or np.isnan(ey) or np.isnan(ez):
        return 0.0, 0.0, 0.0
    return ex, ey, ez


@njit(cache=True, nogil=True, error_model="numpy")
def _normalized(n, M, out, fmax):
    for v in range(n.shape[0]):
        out[v, 0], out[v, 1], out[v, 2] = eye_normal(n[v, 0], n[v, 1], n[v, 2], M, True, fmax)


def normalized(normals: np.ndarray, inverse3: np.ndarray) -> np.ndarray:
    """(N, 3) float64 unit eye normals of object normals (N, 3) given the inverse of the
    modelview's 3×3: ``vertex.gl_normals(normals, inverse3, True, False)``."""
    normals = np.ascontiguousarray(normals, dtype=np.float64)
    out = np.empty_like(normals)
    _normalized(normals, np.ascontiguousarray(inverse3, np.float64), out, _F32_MAX)
    return out
