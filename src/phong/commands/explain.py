"""`phong explain`: why one pixel of a render has its colour, term by term."""

from __future__ import annotations

import argparse

from phong.cli import UsageError
from phong.commands.render import EXAMPLES as RENDER_EXAMPLES
from phong.commands.render import add_render_options, build_scene

EXAMPLES = """\
examples:
  phong explain sphere --pixel 256,200
  phong explain torus --shading gouraud --detail 12 --size 128x128 --pixel 64,74 --json
  phong explain plane --detail 4 --shading gouraud --size 256x256 --pixel 149,135 \\
      --light spot:pos=0.125,2,0.125:dir=0,-1,0:cutoff=3    # why the spot vanishes

The pixel is in image coordinates (x to the right, y down, row 0 = top), as in
the PNG `phong render` writes with the same options. The scene options are
those of `phong render`.

""" + RENDER_EXAMPLES.split("\n\n", 1)[1]


def parse_pixel(text: str) -> tuple[int, int]:
    """Parse --pixel X,Y into two integers."""
    parts = text.split(",")
    try:
        x, y = (int(p) for p in parts)
    except ValueError:
        raise UsageError(f"--pixel must be two integers X,Y (image coordinates); got {text!r}") from None
    return x, y


def add_parser(sub) -> None:
    p = sub.add_parser(
        "explain", help="explain one pixel of a render: inputs and every term of the equation",
        description="Render a scene as `phong render` would and explain one pixel: the triangle, "
                    "the interpolated position and normal, and per light L, H (or R), N.L, N.H "
                    "(or R.V), attenuation, spot factor and each term's RGBA, then the sum before "
                    "and after clamping.",
        epilog=EXAMPLES, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--pixel", required=True, metavar="X,Y",
                   help="the pixel, image coordinates (row 0 = top)")
    p.add_argument("--json", action="store_true", help="print JSON instead of the table")
    add_render_options(p)
    p.set_defaults(func=run)


def run(args) -> int:
    from phong.explain import explain

    x, y = parse_pixel(args.pixel)
    scene = build_scene(args)
    if not (0 <= x < scene.width and 0 <= y < scene.height):
        raise UsageError(f"--pixel must lie in [0, {scene.width - 1}] x [0, {scene.height - 1}] "
                         f"for --size {scene.width}x{scene.height}; got {args.pixel!r}")
    if scene.antialias != 1:
        raise UsageError("--antialias cannot be used with explain (a pixel is then many samples)")
    frame = scene.render(terms=True)
    if "parts" in frame.info or frame.info.get("colors"):
        raise UsageError("explain supports one material without vertex colours; this scene has "
                         "several parts or vertex colours (render it with phong render)")
    if not frame.mask[y, x]:
        raise UsageError(f"--pixel {x},{y} is background: no triangle covers it "
                         f"(try a pixel nearer the image centre)")
    e = explain(frame, x, y)
    print(e.to_json() if args.json else e.table())
    return 0
