"""Numba kernel of the vertex stage (GL 2.1 §2.11): eye positions, clip coordinates, normals.

One pass over the vertices instead of NumPy matrix products: BLAS's own thread pool
would otherwise keep spinning on the cores the rasterizer's threads need.
"""

from __future__ import annotations

import math

import numpy as np

from phong.runtime import warmup
from phong.runtime.jit import kernel
from phong.runtime.threads import ro, run_parts, shares

_PARALLEL_MIN = 32768


@kernel(cache=True, nogil=True, no_cfunc_wrapper=True)
def _positions(V, MV, PR, eye, clip, start, stop):
    """eye = (MV·v).xyz as float32 (w = 1 for an affine modelview), clip = PR·(MV·v); an
    output with no rows is not written."""
    write_eye, write_clip = eye.shape[0] > 0, clip.shape[0] > 0
    for i in range(start, stop):
        x, y, z = V[i, 0], V[i, 1], V[i, 2]
        ex = MV[0, 0] * x + MV[0, 1] * y + MV[0, 2] * z + MV[0, 3]
        ey = MV[1, 0] * x + MV[1, 1] * y + MV[1, 2] * z + MV[1, 3]
        ez = MV[2, 0] * x + MV[2, 1] * y + MV[2, 2] * z + MV[2, 3]
        if write_eye:
            eye[i, 0], eye[i, 1], eye[i, 2] = ex, ey, ez
        if write_clip:
            for r in range(4):
                clip[i, r] = PR[r, 0] * ex + PR[r, 1] * ey + PR[r, 2] * ez + PR[r, 3]


@kernel(cache=True, nogil=True, no_cfunc_wrapper=True)
def _normals(n, NM, out, start, stop):
    """out = normalize(NM·n) as float32 (a zero normal stays zero)."""
    for i in range(start, stop):
        x, y, z = n[i, 0], n[i, 1], n[i, 2]
        a = NM[0, 0] * x + NM[0, 1] * y + NM[0, 2] * z
        b = NM[1, 0] * x + NM[1, 1] * y + NM[1, 2] * z
        c = NM[2, 0] * x + NM[2, 1] * y + NM[2, 2] * z
        r = np.sqrt(a * a + b * b + c * c)
        if r > 0.0:
            a, b, c = a / r, b / r, c / r
        out[i, 0], out[i, 1], out[i, 2] = a, b, c


warmup.example(_normals, lambda: (warmup.empty(0, 3), warmup.empty(3, 3),
                                  warmup.empty(0, 3, dtype=np.float32, readonly=False), 0, 0))


def positions(V: np.ndarray, modelview: np.ndarray, projection: np.ndarray, *,
              eye: bool = True, clip: bool = True,
              eye_dtype: type = np.float32,
              out: tuple[np.ndarray, np.ndarray] | None = None,
              ) -> tuple[np.ndarray | None, np.ndarray | None]:
    """Eye positions (N, 3) float32 and clip coordinates (N, 4) float64 of vertices V (N, 3)
    (None for one not asked for). ``eye_dtype=np.float64``: the eye positions as the clip
    coordinates were computed from, before their rounding to float32 (the lab's flat
    programs give GL these, phong.lab.codegen). ``out``: (eye, clip) C-contiguous arrays
    of those shapes and dtypes to write them into (a renderer's reused buffers)."""
    if eye_dtype not in (np.float32, np.float64):
        raise ValueError(f"eye_dtype must be numpy.float32 or numpy.float64; got {eye_dtype!r}")
    V = ro(np.ascontiguousarray(V, dtype=np.float64))
    MV = ro(np.ascontiguousarray(modelview, dtype=np.float64))
    PR = ro(np.ascontiguousarray(projection, dtype=np.float64))
    if out is None:
        out_eye = np.empty((V.shape[0] if eye else 0, 3), dtype=eye_dtype)
        out_clip = np.empty((V.shape[0] if clip else 0, 4), dtype=np.float64)
    else:
        out_eye, out_clip = out
        _check_out("out[0]", out_eye, (V.shape[0] if eye else 0, 3), eye_dtype)
        _check_out("out[1]", out_clip, (V.shape[0] if clip else 0, 4), np.float64)
    run_parts(_positions, [(V, MV, PR, out_eye, out_clip) + r for r in shares(V.shape[0], _PARALLEL_MIN)])
    return (out_eye if eye else None), (out_clip if clip else None)


def _check_out(name: str, a: np.ndarray, shape: tuple[int, int], dtype: type) -> None:
    if not (isinstance(a, np.ndarray) and a.shape == shape and a.dtype == dtype
            and a.flags.c_contiguous and a.flags.writeable):
        raise ValueError(f"{name} must be a writeable C-contiguous {np.dtype(dtype).name} "
                         f"array of shape {shape}")


def eye_positions(V: np.ndarray, modelview: np.ndarray) -> np.ndarray:
    """Eye positions (N, 3) float32 of vertices V (N, 3), as :func:`positions` computes them."""
    return positions(V, modelview, _EYE4, clip=False)[0]


_EYE4 = np.eye(4)  # eye_positions' projection (unused: clip=False), not rebuilt per call
_EYE4.setflags(write=False)


def unit_normals(n: np.ndarray, normal_matrix: np.ndarray,
                 out: np.ndarray | None = None) -> np.ndarray:
    """normalize(normal_matrix · n) for normals n (N, 3), as float32 (into ``out``, an
    (N, 3) float32 C-contiguous array, if given)."""
    n = ro(np.ascontiguousarray(n, dtype=np.float64))
    NM = ro(np.ascontiguousarray(normal_matrix, dtype=np.float64))
    if out is None:
        out = np.empty((n.shape[0], 3), dtype=np.float32)
    else:
        _check_out("out", out, (n.shape[0], 3), np.float32)
    run_parts(_normals, [(n, NM, out) + r for r in shares(n.shape[0], _PARALLEL_MIN)])
    return out


# ---------------------------------------------------------------------------
# Homogeneous vertices, as GL submits them (glVertex4, vertex arrays of 2-4 components):
# the GL layer's entry into this stage. In float64 NumPy: a GL batch is small, and its
# eye positions stay float64 (as llvmpipe's vertex shader keeps them in float32 lanes of
# its own; the conformance metrics bound the difference).


@kernel(cache=True, nogil=True, error_model="numpy", no_cfunc_wrapper=True)
def _homogeneous(obj, MV, PR, eye, clip):
    """eye = MV·v, clip = PR·eye per row (float64; one pass, no BLAS threads)."""
    for v in range(obj.shape[0]):
        x, y, z, w = obj[v, 0], obj[v, 1], obj[v, 2], obj[v, 3]
        for r in range(4):
            eye[v, r] = MV[r, 0] * x + MV[r, 1] * y + MV[r, 2] * z + MV[r, 3] * w
        ex, ey, ez, ew = eye[v, 0], eye[v, 1], eye[v, 2], eye[v, 3]
        for r in range(4):
            clip[v, r] = PR[r, 0] * ex + PR[r, 1] * ey + PR[r, 2] * ez + PR[r, 3] * ew


@kernel(cache=True, nogil=True, error_model="numpy", no_cfunc_wrapper=True)
def _row_times(n, M, out):
    """out = n·M per row for (N, 3) rows and a 3×3 M (float64; no BLAS threads)."""
    for v in range(n.shape[0]):
        x, y, z = n[v, 0], n[v, 1], n[v, 2]
        for c in range(3):
            out[v, c] = x * M[0, c] + y * M[1, c] + z * M[2, c]


def homogeneous(obj: np.ndarray, modelview: np.ndarray,
                projection: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(eye (N, 4), clip (N, 4)) of object positions obj (N, 4) (GL 2.1 §2.11: eye = M·v,
    clip = P·eye), float64 (§2.1.1: non-finite input goes on)."""
    obj = np.ascontiguousarray(obj, dtype=np.float64)
    eye = np.empty_like(obj)
    clip = np.empty_like(obj)
    _homogeneous(obj, np.ascontiguousarray(modelview, np.float64),
                 np.ascontiguousarray(projection, np.float64), eye, clip)
    return eye, clip


def mesa_mvp(modelview: np.ndarray, projection: np.ndarray) -> np.ndarray:
    """The float32 product P·M as Mesa's matrix multiply forms it (each entry a left-to-
    right sum of float32 products): the matrix its fixed-function vertex program uses."""
    a, b = projection.astype(np.float32), modelview.astype(np.float32)
    out = a[:, 0:1] * b[0:1, :]
    for k in range(1, 4):
        out = out + a[:, k:k + 1] * b[k:k + 1, :]
    return out.astype(np.float32)


def mesa_clip(obj: np.ndarray, modelview: np.ndarray, projection: np.ndarray) -> np.ndarray:
    """Clip coordinates (N, 4) float64 holding float32 values of object positions obj (N, 4)
    as llvmpipe's fixed-function vertex program computes them: MVP = P·M (:func:`mesa_mvp`),
    then pos = x·col₀ + y·col₁ + z·col₂ + w·col₃, left to right, each product and sum
    rounded to float32 (not fused; measured: the window depths of lines equal Mesa's to the
    bit, where fused multiply-adds leave 48 of 683 px of a rotated mesh's outlines a step
    off). Points and lines, whose depth ties depend on that last bit, use it
    (docs/GL-SEMANTICS.md §13)."""
    m = mesa_mvp(modelview, projection)
    obj = np.ascontiguousarray(obj)
    if obj.dtype not in (np.float32, np.float64) or obj.ndim != 2 or obj.shape[1] != 4:
        obj = np.ascontiguousarray(obj, np.float64).reshape(-1, 4)
    out = np.empty((obj.shape[0], 4), np.float64)
    _mesa_clip(ro(obj), ro(np.ascontiguousarray(m)), out)
    return out


@kernel(cache=True, nogil=True, error_model="numpy", no_cfunc_wrapper=True)
def _mesa_clip(obj, m, out):
    """mesa_clip's float32 arithmetic per row (one pass, no temporaries)."""
    for v in range(obj.shape[0]):
        x = np.float32(obj[v, 0])
        y = np.float32(obj[v, 1])
        z = np.float32(obj[v, 2])
        w = np.float32(obj[v, 3])
        for r in range(4):
            acc = np.float32(x * m[r, 0])
            acc = np.float32(acc + np.float32(y * m[r, 1]))
            acc = np.float32(acc + np.float32(z * m[r, 2]))
            acc = np.float32(acc + np.float32(w * m[r, 3]))
            out[v, r] = acc


def eye_and_mesa_clip(obj: np.ndarray, modelview: np.ndarray, mesa_modelview: np.ndarray,
                      mesa_projection: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(eye (N, 4) as :func:`homogeneous` gives it, clip (N, 4) as :func:`mesa_clip` with
    Mesa's matrices gives it) in one pass over obj: what points and lines need."""
    obj = np.ascontiguousarray(obj, dtype=np.float64)
    if obj.ndim != 2 or obj.shape[1] != 4:
        obj = obj.reshape(-1, 4)
    m = np.ascontiguousarray(mesa_mvp(mesa_modelview, mesa_projection))
    eye = np.empty_like(obj)
    clip = np.empty_like(obj)
    args = (ro(obj), ro(np.ascontiguousarray(modelview, np.float64)), ro(m), eye, clip)
    run_parts(_eye_mesa_clip, [(*args, a, b) for a, b in shares(obj.shape[0], 32768)])
    return eye, clip


@kernel(cache=True, nogil=True, error_model="numpy", no_cfunc_wrapper=True)
def _eye_mesa_clip(obj, MV, m, eye, out, start, stop):
    """_homogeneous' eye rows and _mesa_clip's rows, per vertex (rows start..stop-1)."""
    for v in range(start, stop):
        x, y, z, w = obj[v, 0], obj[v, 1], obj[v, 2], obj[v, 3]
        for r in range(4):
            eye[v, r] = MV[r, 0] * x + MV[r, 1] * y + MV[r, 2] * z + MV[r, 3] * w
        x32, y32, z32, w32 = np.float32(x), np.float32(y), np.float32(z), np.float32(w)
        for r in range(4):
            acc = np.float32(x32 * m[r, 0])
            acc = np.float32(acc + np.float32(y32 * m[r, 1]))
            acc = np.float32(acc + np.float32(z32 * m[r, 2]))
            acc = np.float32(acc + np.float32(w32 * m[r, 3]))
            out[v, r] = acc


def eye_points(eye: np.ndarray) -> np.ndarray:
    """(N, 3) positions P_eye that lighting uses: the eye position's xyz as the modelview
    gives it, not divided by its w. Mesa's fixed-function vertex program does so
    (VP_pli = P_pli - P_eye.xyz; the light's own position is divided by its w):
    measured, docs/GL-SEMANTICS.md §11."""
    return eye[:, :3]


def unit_rows(v: np.ndarray) -> np.ndarray:
    """Rows of v normalised; a zero row stays zero (GL_NORMALIZE)."""
    n = np.sqrt(np.sum(v * v, axis=-1, keepdims=True))
    return v / np.where(n > 0, n, 1.0)


def gl_normals(normals: np.ndarray, inverse3: np.ndarray, normalize: bool,
               rescale: bool) -> np.ndarray:
    """Eye normals through the inverse-transpose of the modelview's 3×3 (GL 2.1 §2.11.3):
    n^T M^-1 for row vectors, given M^-1 (``inverse3``). Not renormalised unless
    ``normalize`` (GL_NORMALIZE); ``rescale`` (GL_RESCALE_NORMAL) divides by the length of
    the third row of M^-1 (exact for a uniform scale)."""
    normals = np.ascontiguousarray(normals, dtype=np.float64)
    ne = np.empty_like(normals)
    m = np.ascontiguousarray(inverse3, np.float64)
    # rows are independent: a contiguous share of them per thread (row slices keep the
    # arrays' types, so the one compiled specialization serves)
    run_parts(_row_times, [(normals[a:b], m, ne[a:b]) for a, b in shares(normals.shape[0], 32768)])
    if normalize:
        # Mesa normalizes in float32: a squared length that overflows gives 1/sqrt(inf) = 0
        with np.errstate(invalid="ignore", over="ignore"):
            big = np.sum(ne * ne, axis=-1, keepdims=True) > float(np.finfo(np.float32).max)
            ne = np.where(big, 0.0, unit_rows(ne))
    elif rescale:
        s = math.sqrt(float(inverse3[2] @ inverse3[2]))
        if s > 0:
            ne = ne / s
    if np.isnan(ne).any():
        # A NaN in n (a non-finite glNormal: inf*0 in the transform) makes n.L and n.h NaN,
        # and Mesa's LIT takes max(NaN, 0) to 0: lit as the zero normal (measured).
        ne = np.where(np.isnan(ne).any(axis=-1, keepdims=True), 0.0, ne)
    return ne
