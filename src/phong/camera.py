"""Cameras that frame a mesh: orbit angles (azimuth, elevation, distance), an up vector,
perspective or orthographic, auto-fit to the bounding sphere (:func:`fit`)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from phong import transforms

__all__ = ["fit_view", "orbit_direction", "bounding_sphere"]


def bounding_sphere(bounds) -> tuple[np.ndarray, float]:
    """Centre and radius of the sphere around an axis-aligned box [[min], [max]] (2, 3)."""
    lo, hi = np.asarray(bounds, dtype=np.float64)
    return (lo + hi) / 2.0, max(float(np.linalg.norm(hi - lo)) / 2.0, 1e-6)


def _unit(name: str, v) -> np.ndarray:
    a = np.asarray(v, dtype=np.float64)
    if a.shape != (3,) or not np.all(np.isfinite(a)) or not np.any(a):
        raise ValueError(f"{name} must be a non-zero finite 3-vector; got {v!r}")
    return a / np.linalg.norm(a)


def _frame(up: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(front, right) ⟂ up: front is +z projected off ``up`` (−y when up is ±z), right = up × front."""
    for ref in ((0.0, 0.0, 1.0), (0.0, -1.0, 0.0)):
        f = np.asarray(ref) - np.dot(ref, up) * up
        if np.linalg.norm(f) > 1e-6:
            f /= np.linalg.norm(f)
            return f, np.cross(up, f)
    raise AssertionError("unreachable: +z and -y cannot both be parallel to up")


def orbit_direction(azimuth: float, elevation: float, up=(0.0, 1.0, 0.0)) -> np.ndarray:
    """Unit vector from the target to the eye: ``azimuth`` degrees around ``up`` (0 = front,
    +z for y-up; 90 = the right, +x), ``elevation`` degrees above the plane ⟂ up."""
    u = _unit("up", up)
    front, right = _frame(u)
    az, el = math.radians(azimuth), math.radians(elevation)
    return math.cos(el) * (math.cos(az) * front + math.sin(az) * right) + math.sin(el) * u


def fit_view(mesh_or_bounds, *, width: int = 1, height: int = 1, fovy: float = 40.0,
        azimuth: float = 0.0, elevation: float = 19.29, distance: float | None = None,
        eye: Sequence[float] | None = None, target: Sequence[float] | None = None,
        up: Sequence[float] = (0.0, 1.0, 0.0), ortho: bool = False, margin: float = 1.05,
        ortho_height: float | None = None) -> dict:
    """The Camera fields (view, projection, fovy, near, far) that frame a mesh (or bounds
    (2, 3)) whole: ``Camera.fit`` is ``Camera(**fit_view(...))`` (this module does not
    import the pipeline).

    The eye is at ``eye``, else at ``distance`` (default: the bounding sphere fills the
    narrower side of the image, × ``margin``) from ``target`` (default: the box centre)
    along :func:`orbit_direction` (azimuth, elevation, up). ``ortho``: a parallel
    projection (glOrtho) whose view volume holds the sphere; it needs ``width``/``height``
    for its aspect. When the view direction is parallel to ``up`` (a top view with the
    default up), the image's up becomes the orbit's horizontal front direction, reversed.
    """
    bounds = getattr(mesh_or_bounds, "bounds", mesh_or_bounds)
    centre, radius = bounding_sphere(bounds)
    if not 1.0 <= fovy <= 170.0:
        raise ValueError(f"fovy must be in [1, 170] degrees; got {fovy!r}")
    for name, v in (("width", width), ("height", height)):
        if not isinstance(v, (int, np.integer)) or v < 1:
            raise ValueError(f"{name} must be an integer >= 1; got {v!r}")
    tgt = np.asarray(target if target is not None else centre, dtype=np.float64)
    u = _unit("up", up)
    aspect = width / height
    if eye is not None:
        e = np.asarray(eye, dtype=np.float64)
        if e.shape != (3,) or not np.all(np.isfinite(e)):
            raise ValueError(f"eye must be a finite 3-vector; got {eye!r}")
        direction = e - tgt
        if not np.any(direction):
            raise ValueError(f"eye and target must differ; got both {tuple(e.tolist())}")
        dist = float(np.linalg.norm(direction))
        direction = direction / dist
    else:
        direction = orbit_direction(azimuth, elevation, u)
        if distance is not None:
            if not (distance > 0 and math.isfinite(distance)):
                raise ValueError(f"distance must be a finite number > 0; got {distance!r}")
            dist = float(distance)
        elif ortho:
            dist = 3.0 * radius
        else:
            half = math.atan(math.tan(math.radians(fovy) / 2.0) * min(1.0, aspect))
            dist = radius / math.sin(half) * margin
        e = tgt + direction * dist
    look_up = u
    if abs(float(np.dot(direction, u))) > 1.0 - 1e-9:  # looking along up: pick the front
        front, right = _frame(u)
        az = math.radians(azimuth)
        look_up = -(math.cos(az) * front + math.sin(az) * right) * np.sign(np.dot(direction, u))
    # near/far: the bounding sphere (around the target's distance), never behind the eye
    reach = radius + float(np.linalg.norm(tgt - centre))
    near = max(dist - 2.0 * reach, dist * 1e-3)
    far = dist + 2.0 * reach
    view = transforms.look_at(e, tgt, look_up)
    if not ortho:
        return dict(view=view, projection=None, fovy=fovy, near=near, far=far)
    hh = ortho_height if ortho_height is not None else radius * margin * max(1.0, 1.0 / aspect)
    hw = hh * aspect
    return dict(view=view, projection=transforms.ortho(-hw, hw, -hh, hh, near, far),
                fovy=fovy, near=near, far=far)
