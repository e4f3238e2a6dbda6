"""`phong render`: a primitive, a mesh file or a scene file, lit and shaded, to an image."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from phong.cli import UsageError, parse_size
from phong.frame import TERMS
from phong.scene import auto_camera  # noqa: F401  (re-exported)

PRIMITIVES = ("sphere", "icosphere", "cube", "torus", "plane", "cylinder")

EXAMPLES = """\
examples:
  phong render sphere --shading phong --shininess 60 -o sphere.png
  phong render scene.toml -o scene.png            # a scene file (TOML or JSON; docs/SCENE.md)
  phong render model.stl --weld --crease 40 --up 0,0,1 --azimuth 30 --antialias 3 -o m.png
  phong render model.glb -o - > model.png         # glTF: its lights and camera when it has them
  phong render torus --shading flat --light directional:dir=1,1,1 -o torus.png
  phong render crate.obj --separate-specular -o crate.png  # MTL map_Kd texture (--no-texture: off)
  phong render plane --texture checker.png -o floor.png   # an image on the mesh's uv
  phong render bunny.obj --light point:pos=2,2,2:att=1,0.1,0.02:color=1,0.9,0.8 \\
      --light spot:pos=0,3,0:dir=0,-1,0:cutoff=25:exponent=8 --terms -o bunny.png

light specs (repeat --light; KIND then :key=value fields, vectors comma-separated):
  directional:dir=X,Y,Z          light at infinity in direction (toward the light)
  point:pos=X,Y,Z:att=K0,K1,K2   point light with attenuation 1/(k0 + k1 d + k2 d^2)
  spot:pos=..:dir=..:cutoff=DEG:exponent=E[:att=..]   spot light (cutoff in [0,90])
  fields for every kind: color=R,G,B (diffuse and specular), ambient=R,G,B,
  diffuse=R,G,B, specular=R,G,B; positions are in world space (y up).

material precedence: an option given here (--color, --ambient, --specular, --emission,
  --shininess) replaces that field of every part's material; a field not given keeps the
  mesh file's material (MTL, glTF), else the default (--color 0.8,0.3,0.2, ambient 0.2 x
  color, --specular 0.5,0.5,0.5, --emission 0,0,0, --shininess 32). Vertex colours (PLY,
  glTF COLOR_0) replace ambient and diffuse (GL's colour material) unless --color is given.

camera: auto-fit to the bounding sphere from --azimuth/--elevation (around --up) unless
  --eye is given; --distance overrides the fitted distance; --ortho: parallel projection.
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
    """Parse one --light spec (see EXAMPLES) into a phong.scene.LightSpec (world space)."""
    from phong.scene import LightSpec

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
    kw: dict = {}
    if "color" in kv:
        kw["color"] = _floats(kv["color"], 3, "--light color")
    for k in ("ambient", "diffuse", "specular"):
        if k in kv:
            kw[k] = _floats(kv[k], 3, f"--light {k}")
    if kind == "directional":
        kw["direction"] = _floats(kv.get("dir", "1,1,1"), 3, "--light dir")
    else:
        pos = _floats(kv.get("pos", "2,2,2"), 3, "--light pos")
        kw["position"] = pos
        kw["attenuation"] = _floats(kv.get("att", "1,0,0"), 3, "--light att")
        if kind == "spot":
            kw["direction"] = _floats(kv.get("dir", ",".join(str(-p) for p in pos)), 3, "--light dir")
            kw["cutoff"] = _floats(kv.get("cutoff", "30"), 1, "--light cutoff")[0]
            kw["exponent"] = _floats(kv.get("exponent", "0"), 1, "--light exponent")[0]
    spec_ = LightSpec(kind, **kw)
    try:
        spec_.to_light()
    except ValueError as e:
        raise UsageError(f"--light {spec!r}: {e}") from None
    return spec_


def load_mesh(name: str, detail: int | None = None):
    """A named primitive or a mesh file, as one Mesh."""
    from phong.assets import load
    from phong.scene import primitive

    if name in PRIMITIVES:
        return primitive(name, detail)
    path = Path(name)
    if not path.exists():
        raise UsageError(
            f"mesh must be one of {', '.join(PRIMITIVES)} or an existing mesh file; got {name!r}")
    return load(path)


# Scene options: (flags, kwargs, default shown in --help). Their argparse default is None,
# so that a scene file can refuse options that would be silently ignored, and the
# material precedence can tell a given option from its default.
DEFAULTS = dict(shading="phong", color="0.8,0.3,0.2", specular="0.5,0.5,0.5", emission="0,0,0",
                shininess=32.0, specular_model="blinn", global_ambient="0.2,0.2,0.2",
                normals="angle", size="512x512", fov=40.0, cull="none",
                background="0.08,0.08,0.1,1", up="0,1,0", azimuth=0.0, elevation=19.29,
                antialias=1)


def _default(args, name):
    v = getattr(args, name, None)
    return DEFAULTS[name] if v is None else v


def add_render_options(p: argparse.ArgumentParser) -> None:
    """Add the scene options `phong render` and `phong explain` share (mesh to --background)."""
    p.add_argument("mesh", help=f"a primitive ({', '.join(PRIMITIVES)}), a mesh file trimesh reads "
                                "(OBJ+MTL, PLY, STL, OFF, glTF/GLB), or a scene file (.toml, .json)")
    p.add_argument("--shading", choices=("flat", "gouraud", "phong"), default=None,
                   help="where lighting is evaluated: per triangle, per vertex, per pixel "
                        "(default: phong)")
    p.add_argument("--light", action="append", default=None, metavar="SPEC",
                   help="a light (repeatable); see 'light specs' below "
                        "(default: the glTF's lights, else directional:dir=1,1,2)")
    p.add_argument("--color", default=None, help="material diffuse R,G,B[,A] (k_d) "
                                                  "(default: the file's, else 0.8,0.3,0.2)")
    p.add_argument("--ambient", default=None, help="material ambient R,G,B (k_a) "
                                                    "(default: 0.2 x --color, else the file's)")
    p.add_argument("--specular", default=None, help="material specular R,G,B (k_s) "
                                                     "(default: the file's, else 0.5,0.5,0.5)")
    p.add_argument("--emission", default=None, help="material emission R,G,B (e_m) "
                                                     "(default: the file's, else 0,0,0)")
    p.add_argument("--shininess", type=float, default=None,
                   help="specular exponent m in [0, 128] (default: the file's, else 32)")
    p.add_argument("--specular-model", choices=("blinn", "phong"), default=None,
                   help="Blinn half-vector N.H (GL) or textbook Phong R.V (default: blinn)")
    p.add_argument("--global-ambient", default=None,
                   help="light model ambient R,G,B (default: 0.2,0.2,0.2)")
    p.add_argument("--local-viewer", action="store_true", default=None,
                   help="V toward the eye per point (default: off)")
    p.add_argument("--two-side", action="store_true", default=None,
                   help="light back faces with -N (default: off)")
    p.add_argument("--separate-specular", action="store_true", default=None,
                   help="add specular after interpolation (default: off)")
    p.add_argument("--normals", choices=("uniform", "area", "angle"), default=None,
                   help="vertex-normal weights when the mesh has none (default: angle)")
    p.add_argument("--detail", type=int, default=None,
                   help="tessellation of a primitive (default: 48 slices; icosphere 3)")
    p.add_argument("--weld", action="store_true", default=None,
                   help="merge coincident vertices and smooth the normals (STL, CAD) (default: off)")
    p.add_argument("--crease", type=float, default=None, metavar="DEG",
                   help="with welding, keep edges sharper than DEG degrees (implies --weld) "
                        "(default: none, smooth everywhere)")
    p.add_argument("--texture", default=None, metavar="IMAGE",
                   help="an image file modulating the lit colour at the mesh's texture "
                        "coordinates (GL_MODULATE; default: the mesh file's own diffuse "
                        "texture, MTL map_Kd or glTF baseColorTexture, if any)")
    p.add_argument("--no-texture", dest="no_texture", action="store_true", default=None,
                   help="draw without textures (also for a scene file)")
    p.add_argument("--size", default=None, help="image size WxH (default: 512x512)")
    p.add_argument("--eye", default=None,
                   help="camera position X,Y,Z (default: fitted, from --azimuth/--elevation)")
    p.add_argument("--target", default=None, help="camera target X,Y,Z (default: mesh centre)")
    p.add_argument("--up", default=None, help="camera up vector X,Y,Z (default: 0,1,0)")
    p.add_argument("--azimuth", type=float, default=None,
                   help="camera angle around --up in degrees, 0 = front (+z), 90 = right (+x) "
                        "(default: 0)")
    p.add_argument("--elevation", type=float, default=None,
                   help="camera angle above the horizon in degrees, in [-90, 90] (default: 19.29)")
    p.add_argument("--distance", type=float, default=None,
                   help="camera distance from the target (default: fitted to the mesh)")
    p.add_argument("--ortho", action="store_true", default=None,
                   help="orthographic (parallel) projection (default: perspective)")
    p.add_argument("--fov", type=float, default=None,
                   help="vertical field of view in degrees (default: 40)")
    p.add_argument("--cull", choices=("none", "back", "front"), default=None,
                   help="face culling (default: none)")
    p.add_argument("--background", default=None, help="background R,G,B,A (default: 0.08,0.08,0.1,1)")
    p.add_argument("--antialias", type=int, default=None, metavar="N",
                   help="N x N supersampling, box filter, N in [1, 8] (default: 1)")


SCENE_FILE_OPTIONS = {"size", "antialias", "no_texture"}  # options a scene file takes from the CLI


def add_parser(sub) -> None:
    p = sub.add_parser(
        "render", help="render a primitive, a mesh file or a scene file to an image",
        description="Render a lit mesh with flat, Gouraud or Phong shading (GL 2.1 lighting).",
        epilog=EXAMPLES, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("-o", "--output", default="render.png",
                   help="output image: .png, .jpg (alpha dropped), .webp, .tif; '-' = PNG on "
                        "standard output (default: render.png)")
    add_render_options(p)
    p.add_argument("--terms", action="store_true",
                   help="also write OUT_ambient/diffuse/specular/emission beside OUT (default: off)")
    p.add_argument("--transparent", action="store_true",
                   help="background alpha 0 and the material's alpha kept (default: opaque)")
    p.add_argument("--save-scene", default=None, metavar="FILE",
                   help="also write the scene these options describe (.toml or .json)")
    p.set_defaults(func=run)


def _is_scene_file(name: str) -> bool:
    return name.lower().endswith((".toml", ".json"))


def _given(args, names) -> list[str]:
    return [n for n in names if getattr(args, n, None) not in (None, [])]


def build_scene(args):
    """The phong.scene.Scene of parsed render options (see add_render_options); UsageError
    on bad values."""
    from phong.scene import CameraSpec, MaterialSpec, Object, Scene

    scene_opts = [a for a in vars(args) if a in DEFAULTS or a in (
        "light", "ambient", "local_viewer", "two_side", "separate_specular", "detail", "weld",
        "crease", "eye", "target", "distance", "ortho", "texture", "no_texture")]
    if _is_scene_file(args.mesh):
        bad = [n for n in _given(args, scene_opts) if n not in SCENE_FILE_OPTIONS]
        if bad:
            raise UsageError(
                f"--{bad[0].replace('_', '-')} cannot be used with a scene file (set it in "
                f"{args.mesh}); only --size and --antialias override a scene file")
        scene = Scene.load(args.mesh)
        if args.size is not None:
            scene.width, scene.height = parse_size(args.size, square_ok=True)
        if args.antialias is not None:
            scene.antialias = _antialias(args.antialias)
        if getattr(args, "no_texture", None):
            scene.textures = False
        return scene

    from phong.scene import LightModelSpec

    width, height = parse_size(_default(args, "size"), square_ok=True)
    if args.mesh not in PRIMITIVES and not Path(args.mesh).exists():
        raise UsageError(f"mesh must be one of {', '.join(PRIMITIVES)}, an existing mesh file or "
                         f"a scene file (.toml, .json); got {args.mesh!r}")
    lights = [parse_light(s) for s in (args.light or [])]
    if args.shininess is not None and not 0.0 <= args.shininess <= 128.0:
        raise UsageError(f"--shininess must be in [0, 128]; got {args.shininess!r}")
    color = None
    if args.color is not None:
        color = _floats(args.color, None, "--color")
        if len(color) not in (3, 4):
            raise UsageError(f"--color needs 3 or 4 numbers; got {args.color!r}")
    try:
        material = MaterialSpec(
            color=color,
            ambient=_floats(args.ambient, 3, "--ambient") if args.ambient else None,
            specular=_floats(args.specular, 3, "--specular") if args.specular else None,
            emission=_floats(args.emission, 3, "--emission") if args.emission else None,
            shininess=args.shininess)
        ambient = _floats(_default(args, "global_ambient"), 3, "--global-ambient")
        model = LightModelSpec(ambient=(*ambient, 1.0),
                               local_viewer=bool(args.local_viewer), two_side=bool(args.two_side),
                               separate_specular=bool(args.separate_specular),
                               specular_model=_default(args, "specular_model"))
        model.to_light_model()  # checks the ranges
    except ValueError as e:
        raise UsageError(str(e)) from None
    fov = _default(args, "fov")
    if not 1.0 <= fov <= 170.0:
        raise UsageError(f"--fov must be in [1, 170] degrees; got {fov!r}")
    elevation = _default(args, "elevation")
    if not -90.0 <= elevation <= 90.0:
        raise UsageError(f"--elevation must be in [-90, 90] degrees; got {elevation!r}")
    if args.distance is not None and not (args.distance > 0 and math.isfinite(args.distance)):
        raise UsageError(f"--distance must be a finite number > 0; got {args.distance!r}")
    if args.crease is not None and not 0.0 <= args.crease <= 180.0:
        raise UsageError(f"--crease must be in [0, 180] degrees; got {args.crease!r}")
    up = _floats(_default(args, "up"), 3, "--up")
    if not any(up):
        raise UsageError("--up must be a non-zero vector; got 0,0,0")
    camera = CameraSpec(
        projection="orthographic" if args.ortho else "perspective", fov=fov,
        eye=_floats(args.eye, 3, "--eye") if args.eye else None,
        target=_floats(args.target, 3, "--target") if args.target else None,
        up=up, azimuth=_default(args, "azimuth"), elevation=elevation, distance=args.distance)
    background = _floats(_default(args, "background"), 4, "--background")
    if not all(0.0 <= c <= 1.0 for c in background):
        raise UsageError(f"--background must hold 4 numbers in [0, 1]; got {args.background!r}")
    texture = getattr(args, "texture", None)
    if texture is not None and getattr(args, "no_texture", None):
        raise UsageError("--texture and --no-texture cannot be used together")
    if texture is not None and not Path(texture).is_file():
        raise UsageError(f"--texture must be an image file; {texture!r} not found")
    obj = Object(mesh=args.mesh, detail=args.detail, weld=True if (args.weld or args.crease is not None)
                 else None, crease=args.crease, material=material,
                 texture=str(Path(texture).resolve()) if texture is not None else None)
    scene = Scene(objects=[obj], lights=lights, light_model=model, camera=camera,
                  shading=_default(args, "shading"), width=width, height=height,
                  background=tuple(background), transparent=bool(getattr(args, "transparent", False)),
                  antialias=_antialias(_default(args, "antialias")), cull=_default(args, "cull"),
                  normals=_default(args, "normals"),
                  textures=not getattr(args, "no_texture", None))
    camera_opts = ("eye", "target", "up", "azimuth", "elevation", "distance", "ortho", "fov")
    if args.mesh.lower().endswith((".gltf", ".glb")) and not _given(args, camera_opts):
        scene.camera = gltf_camera(args.mesh, scene.camera)
    return scene


def gltf_camera(path: str, default):
    """The glTF's first camera as a CameraSpec (``default`` when the file has none)."""
    from phong import gltf
    from phong.scene import CameraSpec

    cams = gltf.load_cached(path).cameras
    if not cams:
        return default
    c = cams[0]
    target = tuple(float(e + f) for e, f in zip(c.eye, c.forward, strict=True))
    return CameraSpec(projection=c.projection, fov=c.fovy, eye=c.eye, target=target, up=c.up,
                      ortho_height=c.ymag)


def _antialias(n: int) -> int:
    if not 1 <= n <= 8:
        raise UsageError(f"--antialias must be an integer in [1, 8]; got {n!r}")
    return n


def run(args) -> int:
    import sys

    from phong.output import check_output, term_rgba8, write_image

    fmt = check_output(args.output)  # before the render
    if args.terms and args.output == "-":
        raise UsageError("--terms needs a file --output (the term images are written beside it)")
    scene = build_scene(args)
    if args.transparent:
        scene.transparent = True
    frame = scene.render(terms=args.terms)
    say = (lambda m: print(m, file=sys.stderr)) if args.output == "-" else print
    for obj in scene.objects:  # what GL's fixed function cannot express, said once
        path = scene.resolve(obj.mesh)
        if path.lower().endswith((".gltf", ".glb")):
            from phong import gltf

            for note in gltf.load_cached(path).notes:
                print(f"phong render: warning: {path}: {note}", file=sys.stderr)
    if not frame.mask.any():
        print("phong render: warning: the image is empty: no triangle covers a pixel (is the "
              "camera facing away, is everything culled, or are all triangles degenerate?)",
              file=sys.stderr)
    written = [write_image(scene.image(frame), args.output)]
    if args.terms:
        out = Path(args.output)
        for name in TERMS:
            p = out.with_name(f"{out.stem}_{name}{out.suffix}")
            written.append(write_image(term_rgba8(frame, name, scene.background, scene.transparent),
                                       str(p), fmt))
    if args.save_scene:
        scene.save(args.save_scene)
        written.append(args.save_scene)
    for path in written:
        if path != "-":
            say(f"wrote {path}")
    return 0
