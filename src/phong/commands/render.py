"""`phong render`: a primitive or a mesh file, lit and shaded, to a PNG."""

from __future__ import annotations

import argparse
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from phong.cli import UsageError, parse_size

PRIMITIVES = ("sphere", "icosphere", "cube", "torus", "plane", "cylinder")

EXAMPLES = """\
examples:
  phong render sphere --shading phong --shininess 60 -o sphere.png
  phong render torus --shading flat --light directional:dir=1,1,1 -o torus.png
  phong render bunny.obj --light point:pos=2,2,2:att=1,0.1,0.02:color=1,0.9,0.8 \\
      --light spot:pos=0,3,0:dir=0,-1,0:cutoff=25:exponent=8 --terms -o bunny.png

light specs (repeat --light; KIND then :key=value fields, vectors comma-separated):
  directional:dir=X,Y,Z          light at infinity in direction (toward the light)
  point:pos=X,Y,Z:att=K0,K1,K2   point light with attenuation 1/(k0 + k1 d + k2 d^2)
  spot:pos=..:dir=..:cutoff=DEG:exponent=E[:att=..]   spot light (cutoff in [0,90])
  fields for every kind: color=R,G,B (diffuse and specular), ambient=R,G,B,
  diffuse=R,G,B, specular=R,G,B; positions are in world space (y up).
"""


def _floats(text: str, n: int | None, what: str) -> tuple[float, ...]:
    try:
        vals = tuple(float(x) for x in text.split(","))
    except ValueError:
        raise UsageError(f"{what} must be comma-separated numbers; got {text!r}") from None
    if n is not None and len(vals) != n:
        raise UsageError(f"{what} needs {n} numbers; got {text!r}")
    if not all(math.isfinite(v) for v in vals):
        raise UsageError(f"{what} must be finite; got {text!r}")
    return vals


def parse_light(spec: str):
    """Parse one --light spec (see EXAMPLES) into a phong.Light in world space."""
    from phong.lighting import Light

    kind, *fields = spec.split(":")
    kinds = ("directional", "point", "spot")
    if kind not in kinds:
        raise UsageError(f"--light kind must be one of {', '.join(kinds)}; got {kind!r} in {spec!r}")
    allowed = {"directional": {"dir"}, "point": {"pos", "att"},
               "spot": {"pos", "dir", "att", "cutoff", "exponent"}}[kind]
    allowed |= {"color", "ambient", "diffuse", "specular"}
    kv: dict[str, str] = {}
    for f in fields:
        key, sep, val = f.partition("=")
        if not sep or key not in allowed:
            raise UsageError(
                f"--light {kind} field must be one of {', '.join(sorted(allowed))} as key=value; "
                f"got {f!r}")
        kv[key] = val
    color = _floats(kv["color"], 3, "--light color") if "color" in kv else (1.0, 1.0, 1.0)
    kw = {}
    for k in ("ambient", "diffuse", "specular"):
        if k in kv:
            kw[k] = _floats(kv[k], 3, f"--light {k}")
    try:
        if kind == "directional":
            d = _floats(kv.get("dir", "1,1,1"), 3, "--light dir")
            return Light.directional(d, color, **kw)
        pos = _floats(kv.get("pos", "2,2,2"), 3, "--light pos")
        att = _floats(kv.get("att", "1,0,0"), 3, "--light att")
        if kind == "point":
            return Light.point(pos, color, att, **kw)
        d = _floats(kv.get("dir", ",".join(str(-p) for p in pos)), 3, "--light dir")
        cutoff = _floats(kv.get("cutoff", "30"), 1, "--light cutoff")[0]
        exponent = _floats(kv.get("exponent", "0"), 1, "--light exponent")[0]
        return Light.spot(pos, d, cutoff, exponent, color, att, **kw)
    except ValueError as e:
        raise UsageError(f"--light {spec!r}: {e}") from None


def load_mesh(name: str, detail: int | None = None):
    """A named primitive or a mesh file."""
    from phong import mesh as m

    if name in PRIMITIVES:
        if name == "sphere":
            return m.uv_sphere(slices=detail or 48, stacks=(detail or 48) // 2)
        if name == "icosphere":
            return m.icosphere(subdivisions=detail if detail is not None else 3)
        if name == "torus":
            return m.torus(rings=detail or 48, sides=(detail or 48) // 2)
        if name == "cylinder":
            return m.cylinder(slices=detail or 48)
        if name == "plane":
            return m.plane(divisions=detail or 16)
        return m.cube()
    path = Path(name)
    if not path.exists():
        raise UsageError(
            f"mesh must be one of {', '.join(PRIMITIVES)} or an existing mesh file; got {name!r}")
    return m.load(path)


def auto_camera(mesh, width: int, height: int, fovy: float, eye=None, target=None, up=(0, 1, 0)):
    """A camera framing the mesh's bounding sphere from the front, slightly above."""
    from phong.pipeline import Camera

    lo, hi = mesh.bounds
    centre = (lo + hi) / 2
    radius = max(float(np.linalg.norm(hi - lo)) / 2, 1e-6)
    target = np.asarray(target if target is not None else centre, float)
    if eye is None:
        half = math.radians(fovy) / 2 * min(1.0, width / height)
        dist = radius / math.sin(half) * 1.05
        direction = np.array([0.0, 0.35, 1.0]) / np.linalg.norm([0.0, 0.35, 1.0])
        eye = target + direction * dist
    eye = np.asarray(eye, float)
    dist = float(np.linalg.norm(eye - target))
    return Camera.look_at(eye, target, up, fovy=fovy, near=max(dist - 2 * radius, dist * 1e-3),
                          far=dist + 2 * radius)


def add_render_options(p: argparse.ArgumentParser) -> None:
    """Add the scene options `phong render` and `phong explain` share (mesh to --background)."""
    p.add_argument("mesh", help=f"a primitive ({', '.join(PRIMITIVES)}) or a mesh file trimesh reads")
    p.add_argument("--shading", choices=("flat", "gouraud", "phong"), default="phong",
                   help="where lighting is evaluated: per triangle, per vertex, per pixel")
    p.add_argument("--light", action="append", default=[], metavar="SPEC",
                   help="a light (repeatable); see 'light specs' below; default directional:dir=1,1,2")
    p.add_argument("--color", default=None, help="material diffuse R,G,B[,A] (k_d)")
    p.add_argument("--ambient", default=None, help="material ambient R,G,B (k_a; default 0.2 x color)")
    p.add_argument("--specular", default="0.5,0.5,0.5", help="material specular R,G,B (k_s)")
    p.add_argument("--emission", default="0,0,0", help="material emission R,G,B (e_m)")
    p.add_argument("--shininess", type=float, default=32.0, help="specular exponent m in [0, 128]")
    p.add_argument("--specular-model", choices=("blinn", "phong"), default="blinn",
                   help="Blinn half-vector N.H (GL) or textbook Phong R.V")
    p.add_argument("--global-ambient", default="0.2,0.2,0.2", help="light model ambient R,G,B")
    p.add_argument("--local-viewer", action="store_true", help="V toward the eye per point")
    p.add_argument("--two-side", action="store_true", help="light back faces with -N")
    p.add_argument("--separate-specular", action="store_true", help="add specular after interpolation")
    p.add_argument("--normals", choices=("uniform", "area", "angle"), default="angle",
                   help="vertex-normal weights when the mesh has none")
    p.add_argument("--detail", type=int, default=None, help="tessellation of a primitive")
    p.add_argument("--size", default="512x512", help="image size WxH (default 512x512)")
    p.add_argument("--eye", default=None, help="camera position X,Y,Z (default: framing the mesh)")
    p.add_argument("--target", default=None, help="camera target X,Y,Z (default: mesh centre)")
    p.add_argument("--fov", type=float, default=40.0, help="vertical field of view in degrees")
    p.add_argument("--cull", choices=("none", "back", "front"), default="none", help="face culling")
    p.add_argument("--background", default="0.08,0.08,0.1,1", help="background R,G,B,A")


def add_parser(sub) -> None:
    p = sub.add_parser(
        "render", help="render a primitive or a mesh file to a PNG",
        description="Render a lit mesh with flat, Gouraud or Phong shading (GL 2.1 lighting).",
        epilog=EXAMPLES, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("-o", "--output", default="render.png", help="output PNG (default render.png)")
    add_render_options(p)
    p.add_argument("--terms", action="store_true",
                   help="also write OUT_ambient/diffuse/specular/emission.png beside OUT")
    p.set_defaults(func=run)


@dataclass(frozen=True)
class Scene:
    """Everything the render options describe: what Renderer(width, height).render() takes."""

    width: int
    height: int
    mesh: object
    lights: tuple
    material: object
    light_model: object
    camera: object
    shading: str
    background: tuple[float, ...]
    cull: str
    normal_weights: str

    def render(self, terms: bool = False):
        """Render the scene to a phong Frame."""
        from phong.pipeline import Renderer

        return Renderer(self.width, self.height).render(
            self.mesh, self.lights, self.material, camera=self.camera, shading=self.shading,
            light_model=self.light_model, background=self.background, cull=self.cull,
            normal_weights=self.normal_weights, terms=terms)


def build_scene(args) -> Scene:
    """The Scene of parsed render options (see add_render_options); UsageError on bad values."""
    from phong.lighting import Light, LightModel, Material

    width, height = parse_size(args.size, square_ok=True)
    mesh = load_mesh(args.mesh, args.detail)
    lights = [parse_light(s) for s in args.light] or [Light.directional((1, 1, 2))]
    try:
        if args.color is None and mesh.material is not None:
            material = mesh.material
        else:
            color = _floats(args.color or "0.8,0.3,0.2", None, "--color")
            if len(color) not in (3, 4):
                raise UsageError(f"--color needs 3 or 4 numbers; got {args.color!r}")
            rgba = (*color[:3], color[3] if len(color) == 4 else 1.0)
            ambient = (_floats(args.ambient, 3, "--ambient") if args.ambient
                       else tuple(0.2 * c for c in color[:3]))
            material = Material(ambient=ambient, diffuse=rgba,
                                specular=_floats(args.specular, 3, "--specular"),
                                emission=_floats(args.emission, 3, "--emission"),
                                shininess=args.shininess)
        model = LightModel(ambient=_floats(args.global_ambient, 3, "--global-ambient"),
                           local_viewer=args.local_viewer, two_side=args.two_side,
                           separate_specular=args.separate_specular,
                           specular_model=args.specular_model)
    except ValueError as e:
        raise UsageError(str(e).replace("shininess", "--shininess", 1)) from None
    eye = _floats(args.eye, 3, "--eye") if args.eye else None
    target = _floats(args.target, 3, "--target") if args.target else None
    if not 1.0 <= args.fov <= 170.0:
        raise UsageError(f"--fov must be in [1, 170] degrees; got {args.fov!r}")
    camera = auto_camera(mesh, width, height, args.fov, eye, target)
    background = _floats(args.background, 4, "--background")
    return Scene(width, height, mesh, tuple(lights), material, model, camera, args.shading,
                 background, args.cull, args.normals)


def run(args) -> int:
    frame = build_scene(args).render(terms=args.terms)
    for path in frame.save(args.output, terms=args.terms):
        print(f"wrote {path}")
    return 0
