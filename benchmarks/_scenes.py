"""The benchmark scenes, shared by the phong side and the llvmpipe side.

A scene is a UV sphere of radius 1 (``phong.mesh.uv_sphere_with_triangles``, exact
per-vertex normals) seen by a gluPerspective camera (fovy 45°) from a distance
chosen so that its silhouette covers ``FILL`` of the image, lit by 1, 3 or 8
point lights with attenuation, with a plastic material (diffuse + Blinn
specular, shininess 32). Everything the two renderers need is derived here
once, in world space and as the GL matrices.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

FILL = 0.60          # fraction of the image the sphere's disc covers
FOVY = 45.0          # degrees
NEAR, FAR = 0.5, 10.0
ATTENUATION = (1.0, 0.05, 0.01)   # k0, k1, k2 of every light
BACKGROUND = (0.0, 0.0, 0.0, 1.0)
SHADINGS = ("flat", "gouraud", "phong")


@dataclass(frozen=True)
class Scene:
    tris: int                 # requested triangle count (the sphere has the nearest one)
    size: int = 1024          # square image, pixels
    lights: int = 1
    shading: str = "gouraud"  # flat | gouraud | phong
    cull: str = "back"        # none | back

    def __post_init__(self) -> None:
        if self.shading not in SHADINGS:
            raise ValueError(f"shading must be one of {SHADINGS}; got {self.shading!r}")
        if self.cull not in ("none", "back"):
            raise ValueError(f"cull must be 'none' or 'back'; got {self.cull!r}")
        if not 1 <= self.lights <= 8:
            raise ValueError(f"lights must be in [1, 8]; got {self.lights!r}")

    @property
    def label(self) -> str:
        n = self.tris
        tri = f"{n // 1_000_000}M" if n >= 1_000_000 and n % 1_000_000 == 0 else (
            f"{n // 1000}k" if n >= 1000 and n % 1000 == 0 else str(n))
        light = "light" if self.lights == 1 else "lights"
        cull = "cull back" if self.cull == "back" else "cull off"
        return f"sphere {tri} · {self.size}² · {self.shading} · {self.lights} {light} · {cull}"


def default_rows() -> list[Scene]:
    """The rows of the full bench."""
    rows = [Scene(n) for n in (10_000, 100_000, 1_000_000)]                # gouraud, 1 light
    rows += [Scene(100_000, lights=k) for k in (3, 8)]                      # light count
    rows += [Scene(n, shading="flat") for n in (100_000,)]
    rows += [Scene(n, shading="phong") for n in (10_000, 100_000, 1_000_000)]
    rows += [Scene(100_000, shading="phong", lights=8)]
    rows += [Scene(n, cull="none") for n in (100_000, 1_000_000)]           # culling off
    rows += [Scene(1_000_000, size=4096)]
    return rows


def quick_rows(size: int = 256) -> list[Scene]:
    """A smoke-test subset: every shading, both cull modes, 1 and 3 lights."""
    return [
        Scene(10_000, size=size),
        Scene(10_000, size=size, shading="flat", lights=3),
        Scene(10_000, size=size, shading="phong"),
        Scene(100_000, size=size, cull="none"),
    ]


def camera_distance(fill: float = FILL, fovy: float = FOVY) -> float:
    """Distance from which a unit sphere's disc covers ``fill`` of a square image.

    The disc's radius in NDC is tan(asin(1/d)) / tan(fovy/2) = 2·sqrt(fill/π).
    """
    r_ndc = 2.0 * math.sqrt(fill / math.pi)
    t = r_ndc * math.tan(math.radians(fovy) / 2.0)   # = 1 / sqrt(d² − 1)
    return math.sqrt(1.0 + 1.0 / (t * t))


@lru_cache(maxsize=4)
def sphere(tris: int):
    """The phong Mesh for ``tris`` (cached: the 1M sphere takes a moment to build)."""
    from phong.mesh import uv_sphere_with_triangles

    return uv_sphere_with_triangles(tris)


def light_positions(k: int) -> np.ndarray:
    """World positions of k point lights: a ring in front of the sphere, k = 1 top right."""
    out = []
    for i in range(k):
        a = math.radians(45.0 + 360.0 * i / k)
        out.append((2.5 * math.cos(a), 2.5 * math.sin(a), 2.5))
    return np.array(out)


def light_colors(k: int) -> np.ndarray:
    """Distinct light colours whose sum stays about white (so few pixels saturate)."""
    base = np.array([[1.0, 1.0, 1.0], [1.0, 0.6, 0.6], [0.6, 1.0, 0.6], [0.6, 0.6, 1.0],
                     [1.0, 1.0, 0.6], [0.6, 1.0, 1.0], [1.0, 0.6, 1.0], [0.8, 0.8, 0.8]])
    return base[:k] * (1.5 / k if k > 1 else 1.0)


MATERIAL = dict(ambient=(0.16, 0.06, 0.04, 1.0), diffuse=(0.8, 0.3, 0.2, 1.0),
                specular=(0.5, 0.5, 0.5, 1.0), shininess=32.0)


@dataclass(frozen=True)
class Setup:
    """What both renderers draw: matrices (row-major, GL maps them column-major) and lights."""

    view: np.ndarray          # world → eye
    projection: np.ndarray    # eye → clip
    light_world: np.ndarray   # (k, 3)
    light_eye: np.ndarray     # (k, 4) homogeneous, w = 1
    light_color: np.ndarray   # (k, 3)


def setup(scene: Scene) -> Setup:
    from phong import transforms

    d = camera_distance()
    view = transforms.look_at((0.0, 0.0, d), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0))
    proj = transforms.perspective(FOVY, 1.0, NEAR, FAR)
    pw = light_positions(scene.lights)
    pe = (np.c_[pw, np.ones(len(pw))] @ np.asarray(view).T)
    return Setup(np.asarray(view, np.float64), np.asarray(proj, np.float64), pw, pe,
                 light_colors(scene.lights))


def phong_args(scene: Scene):
    """(mesh, lights, material, camera, kwargs) for ``phong.pipeline.Renderer.render``."""
    from phong.lighting import Light, Material
    from phong.pipeline import Camera

    s = setup(scene)
    lights = [Light.point(tuple(p), color=tuple(c), attenuation=ATTENUATION)
              for p, c in zip(s.light_world, s.light_color, strict=True)]
    camera = Camera(view=s.view, projection=s.projection)
    kw = dict(camera=camera, shading=scene.shading, cull=scene.cull, terms=False,
              background=BACKGROUND)
    return sphere(scene.tris), lights, Material(**MATERIAL), kw
