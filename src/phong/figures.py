"""The lecture's figures: each idea of fixed-function lighting as a small labelled image.

Every figure is built in two steps: a *builder* renders the panels with phong
(no plotting; tests/test_figures.py checks each figure's key property on these
frames), then :func:`save_figure` lays them out with matplotlib (Agg) and
writes a PNG. :func:`generate` writes the whole gallery and an ``index.html``.
The builders follow the lecture's order; docs/tutorial.md shows the code behind
each one.

    terms            ambient, diffuse, specular, emission and their sum
    light_angles     a sphere lit from different directions
    shininess        the highlight by shininess 1, 5, 10, 50, 100, 128
    phong_blinn      textbook Phong (R·V) vs Blinn (N·H), incl. a grazing angle
    light_types      directional vs point vs spot light
    attenuation      1 / (k0 + k1·d + k2·d²)
    spot             spot cutoff and spot exponent
    shading_modes    flat / Gouraud / Phong on one low-poly model
    spot_gouraud     a spotlight on a coarse plane: Gouraud misses it, Phong does not
    normal_weights   vertex normals weighted uniformly, by area, by angle
    rgba             colours multiply component-wise: white light on red is red
    two_sided        two-sided lighting: the inside of an open cylinder
    eight_lights     GL's eight lights, in eight colours
"""

from __future__ import annotations

import html
import io
import textwrap
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from phong import mesh as meshes
from phong.frame import Frame, to_rgba8
from phong.lighting import Light, LightModel, Material
from phong.mesh import Mesh
from phong.pipeline import Camera, Renderer

__all__ = ["Panel", "Figure", "FIGURES", "build", "save_figure", "generate", "combine"]

SIZE = 150  # pixels per panel: small images, a fast gallery
BACKGROUND = (0.12, 0.12, 0.14, 1.0)
DARK = LightModel(ambient=(0.0, 0.0, 0.0, 1.0))  # no global ambient: only the lights


@dataclass
class Panel:
    """One image of a figure: a rendered Frame (or a term of it) with a title.

    ``term`` shows one of the Frame's per-term images instead of its colour;
    ``segments`` are line segments (x0, y0, x1, y1) in image pixels drawn on top.
    """

    title: str
    frame: Frame
    term: str | None = None
    segments: np.ndarray | None = None

    def image(self) -> np.ndarray:
        """The panel's pixels, (H, W, 3) uint8."""
        if self.term is None:
            img = self.frame.rgba8[..., :3]
        else:
            img = to_rgba8(self.frame.terms[self.term])[..., :3]
        bg = to_rgba8(np.asarray(BACKGROUND))[:3]
        return np.where(self.frame.mask[..., None], img, bg)


@dataclass
class Figure:
    """A figure of the gallery: panels on a grid of ``cols`` columns, a title and a one-line caption.

    ``data`` holds the numbers the figure is about (the parameters varied and
    any extra frames), for the tests and the tutorial.
    """

    name: str
    title: str
    caption: str
    panels: list[Panel]
    cols: int
    data: dict = field(default_factory=dict)


FIGURES: dict[str, Callable[[], Figure]] = {}


def _figure(fn: Callable[[], Figure]) -> Callable[[], Figure]:
    FIGURES[fn.__name__.removeprefix("fig_")] = fn
    return fn


def build(name: str) -> Figure:
    """Render the panels of figure ``name`` (one of FIGURES)."""
    if name not in FIGURES:
        raise ValueError(f"figure must be one of {', '.join(FIGURES)}; got {name!r}")
    return FIGURES[name]()


# ---------------------------------------------------------------------------
# Scene helpers shared by the figures.


def combine(*parts: Mesh) -> Mesh:
    """One mesh made of several (vertices, triangles and normals concatenated)."""
    offsets = np.cumsum([0] + [len(p.vertices) for p in parts])[:-1]
    normals = None
    if all(p.normals is not None for p in parts):
        normals = np.concatenate([p.normals for p in parts])
    return Mesh(np.concatenate([p.vertices for p in parts]),
                np.concatenate([p.triangles + o for p, o in zip(parts, offsets, strict=True)]),
                normals, None, "+".join(p.name for p in parts))


def _translate(m: Mesh, offset: Sequence[float]) -> Mesh:
    t = np.eye(4)
    t[:3, 3] = offset
    return m.transformed(t)


SPHERE = meshes.uv_sphere(slices=64, stacks=32)
FRONT = Camera.look_at((0.0, 0.0, 3.4), (0.0, 0.0, 0.0), fovy=40.0, near=1.0, far=10.0)
ABOVE = Camera.look_at((0.0, 3.2, 3.6), (0.0, -0.2, 0.0), fovy=45.0, near=0.5, far=20.0)
RED_PLASTIC = Material(ambient=(0.2, 0.05, 0.04, 1), diffuse=(0.8, 0.2, 0.15, 1),
                       specular=(0.9, 0.9, 0.9, 1), shininess=40)
GREY = Material(ambient=(0.2, 0.2, 0.2, 1), diffuse=(0.75, 0.75, 0.75, 1),
                specular=(0.0, 0.0, 0.0, 1))


def _renderer(width: int = SIZE, height: int = SIZE) -> Renderer:
    return Renderer(width, height)


def _render(mesh, lights, material, camera=FRONT, **kw) -> Frame:
    kw.setdefault("background", BACKGROUND)
    return _renderer().render(mesh, lights, material, camera=camera, **kw)


# ---------------------------------------------------------------------------
# The figures, in the lecture's order.


@_figure
def fig_terms() -> Figure:
    """Emission, ambient, diffuse and specular terms of one render, and their clamped sum."""
    material = Material(ambient=(0.5, 0.2, 0.15, 1), diffuse=(0.8, 0.3, 0.2, 1),
                        specular=(1.0, 1.0, 1.0, 1), emission=(0.05, 0.05, 0.2, 1), shininess=30)
    light = Light.directional((-1.0, 1.0, 1.5), ambient=(0.2, 0.2, 0.2))
    f = _render(SPHERE, [light], material, light_model=LightModel(ambient=(0.2, 0.2, 0.2, 1)))
    panels = [Panel("emission e_m", f, "emission"),
              Panel("ambient a_m·(a_s + a_l)", f, "ambient"),
              Panel("diffuse (N·L) d_m·d_l", f, "diffuse"),
              Panel("specular (N·H)^m s_m·s_l", f, "specular"),
              Panel("sum, clamped", f)]
    return Figure("terms", "The terms of the lighting equation",
                  "Emission and ambient are constant; diffuse follows N·L; specular is the "
                  "highlight; the pixel is their sum, clamped to [0, 1].", panels, 5,
                  {"frame": f, "material": material})


LIGHT_ANGLES = (0, 45, 90, 135, 180)


@_figure
def fig_light_angles() -> Figure:
    """A sphere lit by a directional light moving from the viewer's side around to behind it."""
    panels = []
    for a in LIGHT_ANGLES:
        t = np.radians(a)
        light = Light.directional((np.sin(t), 0.0, np.cos(t)))
        f = _render(SPHERE, [light], RED_PLASTIC, light_model=DARK)
        panels.append(Panel(f"light at {a}° from the eye", f))
    return Figure("light_angles", "A sphere lit from different angles",
                  "A directional light swings from the viewer's side (0°) to the right (90°) "
                  "and behind the sphere (180°): the lit part is where N·L > 0.", panels, 5,
                  {"angles": LIGHT_ANGLES})


SHININESS = (1, 5, 10, 50, 100, 128)


@_figure
def fig_shininess() -> Figure:
    """The same sphere at shininess 1, 5, 10, 50, 100 and 128: the highlight tightens."""
    light = Light.directional((-1.0, 1.0, 1.5))
    panels = []
    for m in SHININESS:
        material = Material(ambient=(0.2, 0.05, 0.04, 1), diffuse=(0.7, 0.15, 0.1, 1),
                            specular=(0.8, 0.8, 0.8, 1), shininess=m)
        f = _render(SPHERE, [light], material)
        panels.append(Panel(f"shininess m = {m}", f))
    return Figure("shininess", "Shininess: the specular exponent m",
                  "(N·H)^m: the larger m, the smaller and sharper the highlight (GL allows "
                  "0 to 128).", panels, 6, {"shininess": SHININESS})


# Phong's R·V lobe matches Blinn's N·H lobe with 4× the exponent near normal incidence.
PHONG_M = 12
BLINN_M = 4 * PHONG_M
FLOOR_CAMERA = Camera.look_at((0.0, 0.35, 3.0), (0.0, 0.0, -2.0), fovy=40.0, near=0.1, far=30.0)


@_figure
def fig_phong_blinn() -> Figure:
    """Textbook Phong (R·V)^m vs Blinn (N·H)^4m: alike near the viewer, different at grazing angles."""
    # A local viewer (V toward the eye per point): with GL's infinite viewer V is
    # constant, and a flat floor would have one N·H everywhere.
    white = Material(ambient=(0, 0, 0, 1), diffuse=(0.25, 0.25, 0.3, 1),
                     specular=(1, 1, 1, 1))
    floor = meshes.plane(size=12.0, divisions=1)
    cases = [
        ("sphere, light 30° off", SPHERE, FRONT,
         Light.directional((np.sin(np.radians(30)), 0.0, np.cos(np.radians(30))))),
        ("sphere, light 120° off", SPHERE, FRONT,
         Light.directional((np.sin(np.radians(120)), 0.0, np.cos(np.radians(120))))),
        ("floor at a grazing angle", floor, FLOOR_CAMERA, Light.directional((0.0, 0.1, -1.0))),
    ]
    panels = []
    frames: dict[tuple[str, int], Frame] = {}
    for model, m in (("phong", PHONG_M), ("blinn", BLINN_M)):
        material = Material(ambient=white.ambient, diffuse=white.diffuse, specular=white.specular,
                            shininess=m)
        for k, (label, mesh, cam, light) in enumerate(cases):
            f = _render(mesh, [light], material, camera=cam, light_model=LightModel(
                ambient=(0.1, 0.1, 0.1, 1), specular_model=model, local_viewer=True))
            frames[(model, k)] = f
            name = f"Phong (R·V)^{m}" if model == "phong" else f"Blinn (N·H)^{m}"
            panels.append(Panel(f"{name}\n{label}", f))
    return Figure("phong_blinn", "Phong vs Blinn highlights",
                  f"Top: textbook Phong (R·V)^{PHONG_M}; bottom: Blinn (N·H)^{BLINN_M}. Alike when "
                  "L is near V; at grazing angles they differ: on the sphere Phong's highlight "
                  "stretches along the limb, on the floor Blinn's stretches toward the viewer.", panels, 3,
                  {"frames": frames, "cases": [c[0] for c in cases]})


def _floor_scene() -> tuple[Mesh, int]:
    floor = meshes.plane(size=6.0, divisions=1)
    ball = _translate(meshes.uv_sphere(radius=0.6, slices=48, stacks=24), (0.0, 0.6, 0.0))
    return combine(floor, ball), len(floor.triangles)


LIGHT_TYPES = {
    "directional": Light.directional((0.3, 1.0, 0.4)),
    "point": Light.point((0.8, 1.4, 0.8), attenuation=(0.3, 0.2, 0.2)),
    "spot": Light.spot((0.0, 3.0, 0.0), (0.0, -1.0, 0.0), cutoff=25.0, exponent=2.0),
}


@_figure
def fig_light_types() -> Figure:
    """The three light types over a floor with a ball: directional, point, spot."""
    scene, n_floor = _floor_scene()
    panels = []
    frames = {}
    for kind, light in LIGHT_TYPES.items():
        f = _render(scene, [light], GREY, camera=ABOVE, light_model=DARK)
        frames[kind] = f
        panels.append(Panel(f"{kind} light", f))
    return Figure("light_types", "Directional, point and spot lights",
                  "Directional: one L everywhere (the floor is evenly lit). Point: L and distance "
                  "vary. Spot: a point light limited to a cone.", panels, 3,
                  {"frames": frames, "floor_triangles": n_floor})


ATTENUATION = ((1.0, 0.0, 0.0), (1.0, 0.7, 0.0), (1.0, 0.0, 0.7), (0.25, 0.25, 0.2))
ATT_LIGHT_POS = (0.0, 1.0, 0.0)


@_figure
def fig_attenuation() -> Figure:
    """A point light 1 above a floor, with different attenuation coefficients (k0, k1, k2)."""
    floor = meshes.plane(size=6.0, divisions=1)
    panels = []
    frames = {}
    for k in ATTENUATION:
        light = Light.point(ATT_LIGHT_POS, attenuation=k)
        f = _render(floor, [light], GREY, camera=ABOVE, light_model=DARK)
        frames[k] = f
        panels.append(Panel(f"k0={k[0]:g}  k1={k[1]:g}  k2={k[2]:g}", f))
    return Figure("attenuation", "Attenuation 1 / (k0 + k1·d + k2·d²)",
                  "A point light one unit above the floor. No attenuation (k0 = 1), linear, "
                  "quadratic, and a mix with k0 < 1 that saturates under the light.", panels, 4,
                  {"frames": frames, "light": ATT_LIGHT_POS})


SPOT_CUTOFFS = (10.0, 20.0, 35.0)
SPOT_EXPONENTS = (0.0, 20.0, 100.0)


@_figure
def fig_spot() -> Figure:
    """A spotlight straight down onto a floor: cutoff 10/20/35° (exponent 0), exponent 0/20/100."""
    floor = meshes.plane(size=6.0, divisions=1)
    panels = []
    cut_frames, exp_frames = {}, {}
    for c in SPOT_CUTOFFS:
        light = Light.spot((0.0, 3.0, 0.0), (0.0, -1.0, 0.0), cutoff=c, exponent=0.0)
        f = _render(floor, [light], GREY, camera=ABOVE, light_model=DARK)
        cut_frames[c] = f
        panels.append(Panel(f"cutoff {c:g}°, exponent 0", f))
    for e in SPOT_EXPONENTS:
        light = Light.spot((0.0, 3.0, 0.0), (0.0, -1.0, 0.0), cutoff=35.0, exponent=e)
        f = _render(floor, [light], GREY, camera=ABOVE, light_model=DARK)
        exp_frames[e] = f
        panels.append(Panel(f"cutoff 35°, exponent {e:g}", f))
    return Figure("spot", "Spot cutoff and exponent",
                  "Top: the cutoff sets the cone's half-angle (a hard edge). Bottom: the exponent "
                  "(−L·ŝ)^e fades the light toward the edge; the cone stays the same.", panels, 3,
                  {"cutoff_frames": cut_frames, "exponent_frames": exp_frames})


LOW_POLY = meshes.torus(rings=14, sides=8)
LOW_POLY_CAMERA = Camera.look_at((0.0, 2.0, 2.4), (0.0, 0.0, 0.0), fovy=45.0, near=0.5, far=10.0)


@_figure
def fig_shading_modes() -> Figure:
    """One low-poly torus (224 triangles) under flat, Gouraud and Phong shading."""
    material = Material(ambient=(0.05, 0.1, 0.25, 1), diffuse=(0.2, 0.4, 0.85, 1),
                        specular=(1, 1, 1, 1), shininess=40)
    light = Light.directional((-1.0, 1.2, 1.5))
    panels = []
    frames = {}
    for mode, label in (("flat", "flat: one colour per triangle"),
                        ("gouraud", "Gouraud: lit per vertex"),
                        ("phong", "Phong: lit per pixel")):
        f = _render(LOW_POLY, [light], material, camera=LOW_POLY_CAMERA, shading=mode)
        frames[mode] = f
        panels.append(Panel(label, f))
    return Figure("shading_modes", "Flat, Gouraud and Phong shading",
                  "Flat lights each triangle once; Gouraud lights the vertices and interpolates "
                  "colours (the highlight smears); Phong interpolates N and lights every pixel.",
                  panels, 3, {"frames": frames})


# Two spots on a plane of 4×4 quads (vertices every 0.75): one covering four vertices,
# one falling between them.
SPOTS_ON_PLANE = {
    "spot over 4 vertices": Light.spot((0.35, 2.0, 0.3), (0.0, -1.0, 0.0), cutoff=18.0,
                                       exponent=1.0),
    "spot between vertices": Light.spot((0.375, 2.0, 0.375), (0.0, -1.0, 0.0), cutoff=9.0,
                                        exponent=1.0),
}
PLANE_CAMERA = Camera.look_at((0.0, 4.2, 3.0), (0.0, 0.0, 0.1), fovy=40.0, near=0.5, far=20.0)


@_figure
def fig_spot_gouraud() -> Figure:
    """Spotlights on a plane of 4×4 quads under Gouraud and Phong, and Gouraud on 64×64 quads."""
    coarse = meshes.plane(size=3.0, divisions=4)
    fine = meshes.plane(size=3.0, divisions=64)
    cases = (("Gouraud, 4×4 quads", coarse, "gouraud"), ("Phong, 4×4 quads", coarse, "phong"),
             ("Gouraud, 64×64 quads", fine, "gouraud"))
    panels = []
    frames = {}
    for spot_name, spot in SPOTS_ON_PLANE.items():
        for label, mesh, mode in cases:
            f = _render(mesh, [spot], GREY, camera=PLANE_CAMERA, shading=mode,
                        light_model=LightModel(ambient=(0.15, 0.15, 0.15, 1)))
            frames[(spot_name, label)] = f
            edges = _edges(f, mesh) if mesh is coarse else None
            panels.append(Panel(f"{label}\n{spot_name}", f, segments=edges))
    return Figure("spot_gouraud", "A spotlight under Gouraud and Phong shading",
                  "Gouraud samples the cone only at the vertices: on a coarse plane the spot "
                  "smears over the triangles around the lit vertices, or vanishes between them; "
                  "Phong draws the circle at any tessellation (fine Gouraud approaches it).",
                  panels, 3, {"frames": frames, "spots": SPOTS_ON_PLANE})


def _box_shared(size=(2.0, 1.0, 0.5)) -> Mesh:
    """A box with 8 shared corner vertices and no normals: 12 triangles, each face split once."""
    sx, sy, sz = (s / 2 for s in size)
    v = np.array([[x, y, z] for x in (-sx, sx) for y in (-sy, sy) for z in (-sz, sz)])
    # corner index = 4·(x>0) + 2·(y>0) + (z>0); each quad CCW from outside, split (0,1,2), (0,2,3)
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    t = [tri for a, b, c, d in quads for tri in ((a, b, c), (a, c, d))]
    return Mesh(v, np.array(t), None, None, "box")


BOX = _box_shared()
BOX_CAMERA = Camera.look_at((2.2, 1.8, 3.0), (0.0, 0.0, 0.0), fovy=40.0, near=0.5, far=20.0)
WEIGHTS = ("uniform", "area", "angle")


@_figure
def fig_normal_weights() -> Figure:
    """A box with shared corners, its vertex normals weighted uniformly, by area and by angle."""
    from phong.normals import vertex_normals

    material = Material(ambient=(0.15, 0.12, 0.05, 1), diffuse=(0.85, 0.7, 0.3, 1),
                        specular=(0.6, 0.6, 0.6, 1), shininess=20)
    light = Light.directional((0.2, 1.0, 0.9))
    panels = []
    frames = {}
    normals = {}
    for w in WEIGHTS:
        f = _render(BOX, [light], material, camera=BOX_CAMERA, shading="gouraud",
                    normal_weights=w)
        n = vertex_normals(BOX.vertices, BOX.triangles, w)
        frames[w] = f
        normals[w] = n
        seg = _project_segments(f, BOX.vertices, BOX.vertices + 0.35 * n)
        panels.append(Panel(f"{w} weights", f, segments=seg))
    return Figure("normal_weights", "Vertex normals: uniform, area and angle weights",
                  "One box (8 shared corners, 12 triangles) under Gouraud shading; arrows are "
                  "the vertex normals. Only angle weights give every corner the diagonal "
                  "(±1, ±1, ±1)/√3.", panels, 3, {"frames": frames, "normals": normals})


RGBA_CASES = (
    ("white light, red object", (1.0, 1.0, 1.0), (1.0, 0.0, 0.0)),
    ("red light, white object", (1.0, 0.0, 0.0), (1.0, 1.0, 1.0)),
    ("yellow light, magenta object", (1.0, 1.0, 0.0), (1.0, 0.0, 1.0)),
    ("green light, red object", (0.0, 1.0, 0.0), (1.0, 0.0, 0.0)),
)


@_figure
def fig_rgba() -> Figure:
    """Colours multiply component-wise: light (r, g, b) on material (R, G, B) gives (rR, gG, bB)."""
    panels = []
    frames = {}
    for label, light_rgb, mat_rgb in RGBA_CASES:
        light = Light.directional((0.0, 0.0, 1.0), color=light_rgb)
        material = Material(ambient=(0, 0, 0, 1), diffuse=(*mat_rgb, 1.0), specular=(0, 0, 0, 1))
        f = _render(SPHERE, [light], material, light_model=DARK)
        frames[label] = f
        product = tuple(a * b for a, b in zip(light_rgb, mat_rgb, strict=True))
        panels.append(Panel(f"{label}\n= ({product[0]:g}, {product[1]:g}, {product[2]:g})", f))
    return Figure("rgba", "RGBA is component-wise",
                  "d_l * d_m per channel, light from the eye: at the centre (N·L = 1) white "
                  "light on red is (1, 0, 0, 1); green light on red is black.", panels, 4,
                  {"frames": frames, "cases": RGBA_CASES})


OPEN_CYLINDER = meshes.cylinder(radius=0.8, height=1.6, slices=48, caps=False)
CYLINDER_CAMERA = Camera.look_at((0.0, 2.6, 2.6), (0.0, 0.0, 0.0), fovy=40.0, near=0.5, far=10.0)


@_figure
def fig_two_sided() -> Figure:
    """An open cylinder seen from above: one-sided vs two-sided lighting with a back material."""
    outside = Material(ambient=(0.2, 0.1, 0.02, 1), diffuse=(0.9, 0.5, 0.1, 1),
                       specular=(0.5, 0.5, 0.5, 1), shininess=30)
    inside = Material(ambient=(0.02, 0.06, 0.2, 1), diffuse=(0.2, 0.45, 0.95, 1),
                      specular=(0.5, 0.5, 0.5, 1), shininess=30)
    light = Light.directional((0.4, 1.0, 0.8))
    frames = {}
    cases = (("one-sided", LightModel(), None),
             ("two-sided, same material", LightModel(two_side=True), None),
             ("two-sided, blue back material", LightModel(two_side=True), inside))
    panels = []
    for label, model, back in cases:
        f = _render(OPEN_CYLINDER, [light], outside, camera=CYLINDER_CAMERA, light_model=model,
                    back_material=back)
        frames[label] = f
        panels.append(Panel(label, f))
    return Figure("two_sided", "Two-sided lighting",
                  "One-sided: the inside (back faces) is lit with the outward normal, so it is "
                  "dark where it faces the light. Two-sided: back faces use −N and the back "
                  "material.", panels, 3, {"frames": frames, "back_material": inside})


def eight_lights() -> list[Light]:
    """Eight point lights on a ring in front of the scene, hues 45° apart (GL_LIGHT0..7)."""
    import colorsys

    lights = []
    for i in range(8):
        a = 2 * np.pi * i / 8
        rgb = tuple(0.75 * c for c in colorsys.hsv_to_rgb(i / 8, 1.0, 1.0))
        pos = (2.5 * np.cos(a), 2.5 * np.sin(a), 1.5)
        lights.append(Light.point(pos, color=rgb, attenuation=(0.5, 0.0, 0.1)))
    return lights


@_figure
def fig_eight_lights() -> Figure:
    """A sphere and a torus lit by eight coloured point lights, and the sphere by light 0 alone."""
    material = Material(ambient=(0.1, 0.1, 0.1, 1), diffuse=(0.5, 0.5, 0.5, 1),
                        specular=(1.0, 1.0, 1.0, 1), shininess=60)
    lights = eight_lights()
    torus = meshes.torus(major=0.9, minor=0.35, rings=64, sides=32, axis="z")
    panels = []
    frames = {}
    for label, mesh in (("8 lights on a sphere", SPHERE), ("8 lights on a torus", torus)):
        f = _render(mesh, lights, material, light_model=DARK)
        frames[label] = f
        panels.append(Panel(label, f))
    single = [_render(SPHERE, [lt], material, light_model=DARK) for lt in lights]
    panels.append(Panel("light 0 alone (red)", single[0]))
    return Figure("eight_lights", "Eight coloured lights",
                  "GL has (at least) eight lights and their terms add up: each light colours the "
                  "side facing it and leaves its own highlight; neighbours blend.", panels, 3,
                  {"frames": frames, "single": single, "lights": lights, "material": material})


# ---------------------------------------------------------------------------
# Overlays: project eye-space data into the image.


def _project(frame: Frame, world: np.ndarray) -> np.ndarray:
    """World points (N, 3) → image pixel coordinates (N, 2) (x right, y down, pixel centres at .0)."""
    M = frame.info["projection"] @ frame.info["modelview"]
    h = np.c_[world, np.ones(len(world))] @ M.T
    ndc = h[:, :2] / h[:, 3:4]
    x = (ndc[:, 0] + 1) / 2 * frame.width - 0.5
    y = (1 - ndc[:, 1]) / 2 * frame.height - 0.5
    return np.stack([x, y], axis=1)


def _project_segments(frame: Frame, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.concatenate([_project(frame, a), _project(frame, b)], axis=1)


def _edges(frame: Frame, mesh: Mesh) -> np.ndarray:
    t = mesh.triangles
    e = np.unique(np.sort(np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]]), axis=1), axis=0)
    return _project_segments(frame, mesh.vertices[e[:, 0]], mesh.vertices[e[:, 1]])


# ---------------------------------------------------------------------------
# Layout and the gallery.


def save_figure(fig: Figure, path: str | Path, dpi: int = 100) -> Path:
    """Lay ``fig`` out with matplotlib (Agg) and write it as a PNG."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.figure import Figure as MplFigure

    path = Path(path)
    rows = -(-len(fig.panels) // fig.cols)
    h, w = fig.panels[0].frame.height, fig.panels[0].frame.width
    pw, ph = w / dpi, h / dpi
    width = fig.cols * pw + (fig.cols + 1) * 0.1
    caption = textwrap.wrap(fig.caption, width=max(40, int(width * dpi / 5.4)))
    title_h, row_title_h, caption_h = 0.38, 0.34, 0.12 + 0.13 * len(caption)
    height = title_h + rows * (ph + row_title_h) + caption_h
    mf = MplFigure(figsize=(width, height), dpi=dpi, facecolor="white")
    mf.text(0.5, 1 - 0.22 / height, fig.title, ha="center", va="center", fontsize=11,
            weight="bold")
    for i, panel in enumerate(fig.panels):
        r, c = divmod(i, fig.cols)
        x0 = (0.1 + c * (pw + 0.1)) / width
        y0 = 1 - (title_h + r * (ph + row_title_h) + row_title_h + ph) / height
        ax = mf.add_axes((x0, y0, pw / width, ph / height))
        ax.imshow(panel.image(), interpolation="nearest")
        if panel.segments is not None and len(panel.segments):
            s = panel.segments
            ax.plot(np.stack([s[:, 0], s[:, 2]]), np.stack([s[:, 1], s[:, 3]]),
                    color="white", lw=0.7, alpha=0.8)
            ax.plot(s[:, 2], s[:, 3], "o", color="white", ms=1.5)
        ax.set_xlim(-0.5, w - 0.5)
        ax.set_ylim(h - 0.5, -0.5)
        ax.set_axis_off()
        ax.set_title(panel.title, fontsize=7, pad=2, linespacing=1.1)
    mf.text(0.5, 0.5 * caption_h / height, "\n".join(caption), ha="center", va="center",
            fontsize=7, style="italic", linespacing=1.3)
    buf = io.BytesIO()
    mf.savefig(buf, format="png", dpi=dpi, facecolor="white")
    from PIL import Image

    Image.open(buf).convert("RGB").save(path, optimize=True)  # opaque: smaller than RGBA
    return path


def generate(out: str | Path = "figures", names: Sequence[str] | None = None,
             log: Callable[[str], None] | None = None) -> list[Path]:
    """Build and save every figure (or ``names``) into ``out``, plus out/index.html."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    names = list(FIGURES) if names is None else list(names)
    written, entries = [], []
    for name in names:
        start = time.perf_counter()
        fig = build(name)
        path = save_figure(fig, out / f"{name}.png")
        written.append(path)
        entries.append(fig)
        if log is not None:
            log(f"wrote {path} ({time.perf_counter() - start:.2f} s)")
    index = out / "index.html"
    index.write_text(_index_html(entries), encoding="utf-8")
    written.append(index)
    return written


def _index_html(figs: Sequence[Figure]) -> str:
    items = "\n".join(
        f'<figure id="{f.name}"><img src="{f.name}.png" alt="{html.escape(f.title)}">'
        f"<figcaption><b>{html.escape(f.title)}.</b> {html.escape(f.caption)}</figcaption></figure>"
        for f in figs)
    return f"""<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>phong: the lecture's figures</title>
<style>
body {{ font-family: sans-serif; max-width: 1000px; margin: 2em auto; color: #222; }}
figure {{ margin: 2em 0; }} img {{ max-width: 100%; }} figcaption {{ font-size: 0.95em; }}
</style></head><body>
<h1>phong: fixed-function lighting, figure by figure</h1>
<p>Regenerate with <code>phong figures --out DIR</code>. Each image is rendered by phong
(OpenGL 2.1 lighting); see docs/tutorial.md for the code behind each figure.</p>
{items}
</body></html>
"""
