"""User clip planes (GL 2.1 §2.12): glClipPlane, glGetClipPlane, and the enabled planes in
clip space for the draw path.

glClipPlane stores the plane in eye space, multiplied by the inverse of the modelview
current at the call (p_eye = p · M⁻¹, a row vector). At a draw the enabled planes are
taken to clip space with the inverse projection (p_clip = p_eye · P⁻¹), in float32 as
Mesa keeps them (``_ClipUserPlane``), so that a vertex is inside where p_clip · c ≥ 0
— the same float32 dot product Mesa's draw clipper computes (docs/GL-SEMANTICS.md §13).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from phong.gl import _constants as C
from phong.gl import _convert as cv
from phong.gl import _state
from phong.gl._errors import enum_arg

MAX_CLIP_PLANES = 8  # Mesa 22.3.6 llvmpipe: GL_MAX_CLIP_PLANES (GL 2.1 asks for 6)
PLANES = tuple(C.GL_CLIP_PLANE0 + i for i in range(MAX_CLIP_PLANES))
_F32 = np.float32
_KEY = "clip_planes"


def _index(plane) -> int:
    return enum_arg(plane, PLANES) - C.GL_CLIP_PLANE0


def eye_planes(ctx) -> dict[int, np.ndarray]:
    """Plane index -> its eye-space equation (4,) float32 (only planes that were set)."""
    return ctx.misc.get(_KEY) or {}


def clip_space(ctx) -> np.ndarray | None:
    """The enabled planes in clip space (P, 4) float32, in plane order, or None."""
    on = [i for i in range(MAX_CLIP_PLANES) if ctx.caps.get(C.GL_CLIP_PLANE0 + i)]
    if not on:
        return None
    eye = eye_planes(ctx)
    E = np.array([eye.get(i, np.zeros(4, _F32)) for i in on], dtype=_F32)
    inv = np.linalg.inv(ctx.projection).astype(_F32)
    return (E @ inv).astype(_F32)


def glClipPlane(ctx, plane, equation):
    """§2.12: plane GL_CLIP_PLANEi (i < GL_MAX_CLIP_PLANES) to the eye-space equation
    ``equation`` · M⁻¹, M the current modelview."""
    p = _index(plane)
    eq = cv.as_array(equation, np.float64)
    if eq.size < 4:
        raise ValueError(f"glClipPlane needs 4 values; got {eq.size}: {equation!r}")
    inv = np.linalg.inv(ctx.modelview).astype(_F32)
    planes = dict(eye_planes(ctx))
    planes[p] = (eq[:4].astype(_F32) @ inv).astype(_F32)
    ctx.misc[_KEY] = planes


def glGetClipPlane(ctx, plane):
    """The eye-space equation of plane GL_CLIP_PLANEi as four doubles ((0, 0, 0, 0) until set)."""
    p = _index(plane)
    return eye_planes(ctx).get(p, np.zeros(4, _F32)).astype(np.float64)


def install(ns: dict) -> None:
    """Register glClipPlane and glGetClipPlane in GL.py's namespace ``ns``."""
    command = ns["_command"]
    ns["glClipPlane"] = command()(glClipPlane)
    ns["glGetClipPlane"] = command(compiled=False)(glGetClipPlane)


# ---------------------------------------------------------------------------
# Triangles against the user planes (the view volume is the raster stage's).


@dataclass(frozen=True)
class Mix:
    """Vertex values of a clipped batch: new vertex i is Σ_k w[i, k] · value[src[i, k]] of
    the batch's own vertices (the lit colours interpolate linearly in clip space at the
    clipper's new vertices, as Mesa's draw clipper interpolates them)."""

    src: np.ndarray   # (V', 3) int64
    w: np.ndarray     # (V', 3) float64

    def apply(self, values):
        v = np.asarray(values)
        if v.ndim == 0:
            return v
        if v.shape[0] == 1 and self.src.shape[0] != 1:
            return v
        if v.ndim == 1:
            return (v[self.src] * self.w).sum(1)
        return (v[self.src] * self.w[..., None]).sum(1)

    def finish(self, batch) -> None:
        """After lighting: every colour array of the batch at the clipped vertices."""
        for name in ("primary", "secondary", "back_primary", "back_secondary"):
            val = getattr(batch, name)
            if val is not None:
                setattr(batch, name, self.apply(val))
        batch.expand = None


def plane_distances(c32: np.ndarray, planes: np.ndarray) -> np.ndarray:
    """float32 x·a + y·b + z·c + w·d of clip-space points (..., 4) to each plane (P, 4):
    (..., P), summed left to right as Mesa's dot4."""
    x, y, z, w = (c32[..., k, None] for k in range(4))
    a, b, c, d = (planes[:, k] for k in range(4))
    return ((x * a + y * b) + z * c) + w * d


def outside(clip: np.ndarray, planes: np.ndarray | None) -> np.ndarray:
    """(N,) a vertex lies outside an enabled plane."""
    if planes is None:
        return np.zeros(clip.shape[0], bool)
    with np.errstate(invalid="ignore", over="ignore"):
        return (plane_distances(clip.astype(_F32), planes) < 0).any(axis=1)


def clip_batch(batch) -> None:
    """Clip a triangle batch against ``batch.planes`` (§2.12), in place.

    Triangles wholly outside a plane are dropped; those crossing one are cut by
    Sutherland-Hodgman in the planes' order (float32 distances; each new vertex
    interpolated from the edge's end nearer the plane, as Mesa's clipper) into a fan
    (j, j + 1, 0) that takes the triangle's place in submission order and keeps its
    provoking vertex. The new vertices' colours are mixed after lighting (:class:`Mix`).
    """
    planes, batch.planes = batch.planes, None
    clip, tris = batch.clip, batch.tris
    if tris.shape[0] == 0:
        return
    with np.errstate(invalid="ignore", over="ignore"):
        d = plane_distances(clip.astype(_F32), planes)            # (V, P)
    dt = d[tris] < 0                                          # (T, 3, P)
    gone = dt.all(axis=1).any(axis=1)
    cross = dt.any(axis=(1, 2)) & ~gone
    if not gone.any() and not cross.any():
        return
    V = clip.shape[0]
    k_idx = np.flatnonzero(cross)
    K = k_idx.shape[0]
    M = 3 + planes.shape[0]
    pc = np.zeros((K, M, 4), _F32)
    pw = np.zeros((K, M, 3))
    pc[:, :3] = clip[tris[k_idx]].astype(_F32)
    pw[:, :3] = np.eye(3)
    cnt = np.full(K, 3, np.int64)
    rows = np.arange(K)
    for p in range(planes.shape[0]):
        with np.errstate(invalid="ignore", over="ignore"):
            dd = plane_distances(pc, planes[p:p + 1])[..., 0]     # (K, M)
        oc = np.zeros_like(pc)
        ow = np.zeros_like(pw)
        ocnt = np.zeros(K, np.int64)
        for i in range(M - 1):
            valid = i < cnt
            j = np.where(i + 1 < cnt, i + 1, 0)
            d0, d1 = dd[:, i], dd[rows, j]
            c0, c1 = pc[:, i], pc[rows, j]
            w0, w1 = pw[:, i], pw[rows, j]
            keep = valid & (d0 >= 0)
            r = np.flatnonzero(keep)
            oc[r, ocnt[r]] = c0[r]
            ow[r, ocnt[r]] = w0[r]
            ocnt[r] += 1
            r = np.flatnonzero(valid & ((d0 >= 0) != (d1 >= 0)))
            if r.shape[0]:
                # from the end nearer the plane: out + t·(in − out) with t = d_a / (d_a − d_b)
                from1 = np.abs(d1[r]) < np.abs(d0[r])
                da = np.where(from1, d1[r], d0[r])
                db = np.where(from1, d0[r], d1[r])
                t = (da / (da - db)).astype(_F32)
                ca = np.where(from1[:, None], c1[r], c0[r])
                cb = np.where(from1[:, None], c0[r], c1[r])
                wa = np.where(from1[:, None], w1[r], w0[r])
                wb = np.where(from1[:, None], w0[r], w1[r])
                oc[r, ocnt[r]] = ca + t[:, None] * (cb - ca)
                ow[r, ocnt[r]] = wa + t.astype(np.float64)[:, None] * (wb - wa)
                ocnt[r] += 1
        pc, pw, cnt = oc, ow, ocnt
    # output: each triangle in order, replaced by its fan (or dropped)
    n_out = np.where(gone, 0, 1)
    n_out[k_idx] = np.maximum(cnt - 2, 0)
    starts = np.concatenate([[0], np.cumsum(n_out)[:-1]])
    T_out = int(n_out.sum())
    new_tris = np.zeros((T_out, 3), np.int64)
    new_prov = np.zeros(T_out, np.int64)
    plain = np.flatnonzero(~gone & ~cross)
    new_tris[starts[plain]] = tris[plain]
    new_prov[starts[plain]] = batch.prov[plain]
    # the polygons' vertices follow the batch's
    base = V + np.concatenate([[0], np.cumsum(cnt)[:-1]])
    for j in range(1, M - 1):
        r = np.flatnonzero(j + 1 < cnt)
        at = starts[k_idx[r]] + (j - 1)
        new_tris[at] = np.stack([base[r] + j, base[r] + j + 1, base[r]], 1)
        new_prov[at] = batch.prov[k_idx[r]]
    sel = np.arange(M)[None, :] < cnt[:, None]
    new_c = pc[sel].astype(np.float64)
    new_src = np.repeat(tris[k_idx], cnt, axis=0)
    new_w = pw[sel]
    src = np.concatenate([np.stack([np.arange(V)] * 3, 1), new_src])
    w = np.concatenate([np.tile([1.0, 0.0, 0.0], (V, 1)), new_w])
    batch.tris, batch.prov = new_tris, new_prov
    remap(batch, src, w, np.concatenate([clip, new_c]))


def _mix_inputs(inputs: dict, mix: Mix, V: int) -> dict:
    """GL_PHONG_WIN's per-vertex P, n and materials at the clipped vertices."""
    out = dict(inputs, P=mix.apply(inputs["P"]), n=mix.apply(inputs["n"]))
    for side in ("front", "back"):
        m = inputs[side]
        fields = {f: getattr(m, f) for f in ("ambient", "diffuse", "specular", "emission",
                                              "shininess")}
        if any(np.ndim(v) and np.shape(v)[0] == V for v in fields.values()):
            out[side] = _state.material(**{f: mix.apply(v) if np.ndim(v) and np.shape(v)[0] == V
                                           else v for f, v in fields.items()})
    return out


def remap(batch, src: np.ndarray, w: np.ndarray, clip: np.ndarray) -> None:
    """Give ``batch`` the vertices ``clip`` (V', 4), vertex i mixing the batch's current
    vertices src[i, k] with weights w[i, k]; the triangles are the caller's to set."""
    V = batch.clip.shape[0]
    mix = Mix(src, w)
    old = batch.expand
    batch.clip = clip
    if isinstance(old, Mix):   # compose: the current vertices are mixes already
        s = old.src[src]                                  # (V', 3, 3)
        ww = old.w[src] * w[..., None]
        batch.expand = Mix(s.reshape(s.shape[0], -1), ww.reshape(ww.shape[0], -1))
        return
    if batch.primary is not None:
        batch.primary = mix.apply(batch.primary)
    if batch.phong is not None:
        batch.phong = _mix_inputs(batch.phong, mix, V)
    if batch.lit is not None or batch.primary is None:
        batch.expand = mix
