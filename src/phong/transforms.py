"""The matrices of GL's vertex transformation (GL 2.1 §2.11, GLU 1.3 §4.2).

Conventions are GL's: eye space is right-handed with the viewer at the origin
looking down −z, clip space is homogeneous and NDC spans [−1, 1]³. Every matrix
is a 4×4 float64 array acting on **column** vectors, p' = M @ p, and composes
as in GL: ``translate(...) @ rotate(...)`` is glTranslate followed by glRotate.
GL stores matrices column-major, so ``glGetDoublev(GL_MODELVIEW_MATRIX)``
reshaped to (4, 4) is ``M.T``.

    object --modelview--> eye --projection--> clip --/w--> NDC --viewport--> window

Normals go through the inverse-transpose of the modelview's upper 3×3 (§2.11.3)
and are not renormalized (GL_NORMALIZE is a separate switch).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Literal

import numpy as np

__all__ = [
    "look_at",
    "perspective",
    "frustum",
    "ortho",
    "translate",
    "scale",
    "rotate",
    "viewport",
    "normal_matrix",
    "transform_points",
    "transform_normals",
]

_PARALLEL_EPS = 1e-12  # |f × up| below this fraction of |up|: up is parallel to the view
_SINGULAR_EPS = 1e-12  # |det| below this fraction of Hadamard's bound: singular


def _finite(name: str, value) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a finite number; got {value!r}") from None
    if not math.isfinite(v):
        raise ValueError(f"{name} must be a finite number; got {value!r}")
    return v


def _vec3(name: str, value) -> np.ndarray:
    a = np.array(value, dtype=np.float64)
    if a.shape != (3,):
        raise ValueError(f"{name} must have 3 components; got {value!r}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite; got {value!r}")
    return a


def _xyz(name: str, x, y, z) -> np.ndarray:
    """(x, y, z) from three scalars or from one 3-vector passed as x."""
    if y is None and z is None:
        return _vec3(name, x)
    if y is None or z is None:
        raise ValueError(f"{name} needs x, y and z (or one 3-vector); got {(x, y, z)!r}")
    return _vec3(name, (x, y, z))


def _distinct(name_a: str, a: float, name_b: str, b: float) -> None:
    if a == b:
        raise ValueError(f"{name_a} and {name_b} must differ; got {name_a} = {name_b} = {a!r}")


def _matrix4(name: str, m) -> np.ndarray:
    a = np.asarray(m, dtype=np.float64)
    if a.shape != (4, 4):
        raise ValueError(f"{name} must be a 4×4 matrix; got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite; got {m!r}")
    return a


# ---------------------------------------------------------------------------
# Modelling transforms (glTranslate, glScale, glRotate).


def translate(x: float | Sequence[float], y: float | None = None,
              z: float | None = None) -> np.ndarray:
    """glTranslate: T(x, y, z) (4, 4); takes three scalars or one 3-vector."""
    m = np.eye(4)
    m[:3, 3] = _xyz("translation", x, y, z)
    return m


def scale(x: float | Sequence[float], y: float | None = None,
          z: float | None = None) -> np.ndarray:
    """glScale: diag(x, y, z, 1) (4, 4); one scalar scales uniformly, or give a 3-vector."""
    if y is None and z is None and np.ndim(x) == 0:
        s = _finite("scale", x)
        x, y, z = s, s, s
    m = np.eye(4)
    m[:3, :3] = np.diag(_xyz("scale", x, y, z))
    return m


def rotate(angle_deg: float, x: float | Sequence[float], y: float | None = None,
           z: float | None = None) -> np.ndarray:
    """glRotate: rotation by ``angle_deg`` counter-clockwise about the axis (x, y, z) (4, 4).

    The axis is normalized (as glRotate does); a zero axis is a ValueError (GL
    leaves that case undefined).
    """
    theta = math.radians(_finite("angle_deg", angle_deg))
    a = _xyz("axis", x, y, z)
    length = float(np.linalg.norm(a))
    if length == 0.0:
        raise ValueError(f"axis must be a non-zero vector; got {tuple(a.tolist())}")
    ux, uy, uz = a / length
    c, s = math.cos(theta), math.sin(theta)
    k = 1.0 - c
    # The matrix of the glRotate reference page (Rodrigues' formula).
    m = np.eye(4)
    m[:3, :3] = [
        [ux * ux * k + c, ux * uy * k - uz * s, ux * uz * k + uy * s],
        [uy * ux * k + uz * s, uy * uy * k + c, uy * uz * k - ux * s],
        [ux * uz * k - uy * s, uy * uz * k + ux * s, uz * uz * k + c],
    ]
    return m


# ---------------------------------------------------------------------------
# Viewing and projection (gluLookAt, glFrustum, gluPerspective, glOrtho).


def look_at(eye: Sequence[float], target: Sequence[float],
            up: Sequence[float] = (0.0, 1.0, 0.0)) -> np.ndarray:
    """gluLookAt: the view matrix (4, 4) putting ``eye`` at the origin looking at ``target``.

    With f = normalize(target − eye), s = normalize(f × up), u = s × f, the rotation
    has rows s, u, −f, followed by translate(−eye). ``up`` must not be zero or ∥ f.
    """
    e = _vec3("eye", eye)
    t = _vec3("target", target)
    up_ = _vec3("up", up)
    f = t - e
    if not np.any(f):
        raise ValueError(f"eye and target must differ; got both {tuple(e.tolist())}")
    f = f / np.linalg.norm(f)
    up_len = float(np.linalg.norm(up_))
    if up_len == 0.0:
        raise ValueError("up must be a non-zero vector; got (0, 0, 0)")
    s = np.cross(f, up_)
    s_len = float(np.linalg.norm(s))
    if s_len <= _PARALLEL_EPS * up_len:
        raise ValueError(
            f"up must not be parallel to the view direction; got up = {tuple(up_.tolist())}, "
            f"view direction = {tuple(f.tolist())}"
        )
    s = s / s_len
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    m[:3, 3] = -m[:3, :3] @ e
    return m


def _near_far(near: float, far: float) -> tuple[float, float]:
    """near and far as floats, each finite and > 0 (a perspective projection's planes)."""
    n, f = _finite("near", near), _finite("far", far)
    if n <= 0.0:
        raise ValueError(f"near must be > 0; got {near!r}")
    if f <= 0.0:
        raise ValueError(f"far must be > 0; got {far!r}")
    return n, f


def frustum(left: float, right: float, bottom: float, top: float,
            near: float, far: float) -> np.ndarray:
    """glFrustum: the perspective projection (4, 4) of the frustum [l, r]×[b, t] at z = −near.

    As GL: near and far must be > 0 and differ, l ≠ r, b ≠ t (else GL_INVALID_VALUE).
    """
    l, r, b, t = (_finite(k, v) for k, v in
                  (("left", left), ("right", right), ("bottom", bottom), ("top", top)))
    n, f = _near_far(near, far)
    _distinct("left", l, "right", r)
    _distinct("bottom", b, "top", t)
    _distinct("near", n, "far", f)
    return np.array([
        [2 * n / (r - l), 0.0, (r + l) / (r - l), 0.0],
        [0.0, 2 * n / (t - b), (t + b) / (t - b), 0.0],
        [0.0, 0.0, -(f + n) / (f - n), -2 * f * n / (f - n)],
        [0.0, 0.0, -1.0, 0.0],
    ])


def perspective(fovy_deg: float, aspect: float, near: float, far: float) -> np.ndarray:
    """gluPerspective: a symmetric frustum (4, 4) with vertical field of view ``fovy_deg``.

    fovy in (0, 180) degrees, aspect = width / height > 0, near and far > 0 and distinct.
    """
    fovy = _finite("fovy_deg", fovy_deg)
    if not 0.0 < fovy < 180.0:
        raise ValueError(f"fovy_deg must be in (0, 180); got {fovy_deg!r}")
    a = _finite("aspect", aspect)
    if a <= 0.0:
        raise ValueError(f"aspect must be > 0; got {aspect!r}")
    n, f = _near_far(near, far)
    _distinct("near", n, "far", f)
    cot = 1.0 / math.tan(math.radians(fovy) / 2.0)
    return np.array([
        [cot / a, 0.0, 0.0, 0.0],
        [0.0, cot, 0.0, 0.0],
        [0.0, 0.0, (f + n) / (n - f), 2 * f * n / (n - f)],
        [0.0, 0.0, -1.0, 0.0],
    ])


def ortho(left: float, right: float, bottom: float, top: float,
          near: float, far: float) -> np.ndarray:
    """glOrtho: the parallel projection (4, 4) of the box [l, r]×[b, t]×[−near, −far].

    l ≠ r, b ≠ t, near ≠ far (else GL_INVALID_VALUE); near may be ≤ 0.
    """
    l, r, b, t = (_finite(k, v) for k, v in
                  (("left", left), ("right", right), ("bottom", bottom), ("top", top)))
    n, f = _finite("near", near), _finite("far", far)
    _distinct("left", l, "right", r)
    _distinct("bottom", b, "top", t)
    _distinct("near", n, "far", f)
    return np.array([
        [2 / (r - l), 0.0, 0.0, -(r + l) / (r - l)],
        [0.0, 2 / (t - b), 0.0, -(t + b) / (t - b)],
        [0.0, 0.0, -2 / (f - n), -(f + n) / (f - n)],
        [0.0, 0.0, 0.0, 1.0],
    ])


def viewport(x: float, y: float, width: float, height: float,
             near: float = 0.0, far: float = 1.0) -> np.ndarray:
    """glViewport + glDepthRange as a matrix (4, 4) taking NDC to window coordinates.

    x_w = (x_ndc + 1)·w/2 + x, y_w = (y_ndc + 1)·h/2 + y, z_w = (f − n)/2·z_ndc + (n + f)/2
    (GL 2.1 §2.11.1). width, height ≥ 0; near, far in [0, 1] (GL clamps; we reject).
    """
    x0, y0 = _finite("x", x), _finite("y", y)
    w, h = _finite("width", width), _finite("height", height)
    if w < 0.0:
        raise ValueError(f"width must be >= 0; got {width!r}")
    if h < 0.0:
        raise ValueError(f"height must be >= 0; got {height!r}")
    n, f = _finite("near", near), _finite("far", far)
    for name, v in (("near", n), ("far", f)):
        if not 0.0 <= v <= 1.0:
            raise ValueError(f"{name} must be in [0, 1]; got {v!r}")
    return np.array([
        [w / 2, 0.0, 0.0, x0 + w / 2],
        [0.0, h / 2, 0.0, y0 + h / 2],
        [0.0, 0.0, (f - n) / 2, (n + f) / 2],
        [0.0, 0.0, 0.0, 1.0],
    ])


# ---------------------------------------------------------------------------
# Applying matrices.


def normal_matrix(modelview: np.ndarray,
                  singular: Literal["raise", "identity"] = "raise") -> np.ndarray:
    """The normal matrix (M₃⁻¹)ᵀ (3, 3) of a modelview (4, 4) (GL 2.1 §2.11.3).

    A singular upper 3×3 (e.g. glScale(1, 1, 0)) has no inverse: ``singular="raise"``
    raises ValueError; ``"identity"`` returns I, which is what Mesa does (its matrix
    inverse falls back to the identity when the matrix is singular).
    """
    if singular not in ("raise", "identity"):
        raise ValueError(f"singular must be 'raise' or 'identity'; got {singular!r}")
    m3 = _matrix4("modelview", modelview)[:3, :3]
    det = float(np.linalg.det(m3))
    bound = float(np.prod(np.linalg.norm(m3, axis=0)))  # Hadamard: |det| <= Π |column|
    if abs(det) <= _SINGULAR_EPS * bound or bound == 0.0:
        if singular == "identity":
            return np.eye(3)
        raise ValueError(
            f"modelview's upper 3×3 must be invertible to transform normals; got det = {det:g}"
        )
    return np.linalg.inv(m3).T


def transform_points(M: np.ndarray, P: np.ndarray) -> np.ndarray:
    """Homogeneous M @ p for points P (N, 3) (w = 1 implied) or (N, 4) -> (N, 4); no divide."""
    m = _matrix4("M", M)
    p = np.asarray(P, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] not in (3, 4):
        raise ValueError(f"P must have shape (N, 3) or (N, 4); got {p.shape}")
    if p.shape[1] == 3:
        return p @ m[:, :3].T + m[:, 3]
    return p @ m.T


def transform_normals(modelview: np.ndarray, normals: np.ndarray,
                      normalize: bool = False) -> np.ndarray:
    """Normals (N, 3) to eye space by the normal matrix of ``modelview`` (4, 4) -> (N, 3).

    Not renormalized unless ``normalize`` (GL_NORMALIZE); zero normals stay zero.
    """
    n = np.asarray(normals, dtype=np.float64)
    if n.ndim != 2 or n.shape[1] != 3:
        raise ValueError(f"normals must have shape (N, 3); got {n.shape}")
    out = n @ normal_matrix(modelview).T
    if normalize:
        length = np.linalg.norm(out, axis=1, keepdims=True)
        out = np.divide(out, length, out=np.zeros_like(out), where=length > 0.0)
    return out
