"""`phong demo`: the lecture at a glance in one image.

Top row: a sphere by shininess (the highlight tightens as m grows). Bottom row:
one low-poly torus under flat, Gouraud and Phong shading.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import tempfile
from pathlib import Path

import numpy as np

SHININESS = (1, 5, 10, 50, 100, 128)


def demo_image(cell: int = 200):
    """The demo as a (H, W, 4) uint8 image, with labels."""
    from PIL import Image, ImageDraw

    from phong import mesh as m
    from phong.lighting import Light, LightModel, Material
    from phong.pipeline import Camera, Renderer

    light = Light.directional((-1.0, 1.2, 1.5))
    model = LightModel(ambient=(0.15, 0.15, 0.15, 1))
    bg = (0.1, 0.1, 0.12, 1.0)
    label_h = 22
    cols = len(SHININESS)
    width = cell * cols
    big = width // 3
    canvas = Image.new("RGBA", (width, cell + label_h + big + label_h), (25, 25, 30, 255))
    draw = ImageDraw.Draw(canvas)

    sphere = m.uv_sphere(slices=64, stacks=32)
    cam = Camera.look_at((0, 0, 3.2), (0, 0, 0), (0, 1, 0), fovy=40, near=1, far=6)
    r = Renderer(cell, cell)
    for i, s in enumerate(SHININESS):
        mat = Material(ambient=(0.25, 0.06, 0.05, 1), diffuse=(0.75, 0.2, 0.15, 1),
                       specular=(0.6, 0.6, 0.6, 1), shininess=s)
        f = r.render(sphere, [light], mat, camera=cam, shading="phong", light_model=model,
                     background=bg, terms=False)
        canvas.paste(Image.fromarray(f.rgba8), (i * cell, label_h))
        draw.text((i * cell + 8, 5), f"shininess m = {s}", fill=(230, 230, 230, 255))

    torus = m.torus(rings=18, sides=10)
    cam = Camera.look_at((0, 2.2, 2.6), (0, 0, 0), (0, 1, 0), fovy=45, near=0.5, far=10)
    r = Renderer(big, big)
    mat = Material(ambient=(0.05, 0.1, 0.25, 1), diffuse=(0.2, 0.4, 0.85, 1),
                   specular=(1, 1, 1, 1), shininess=40)
    y0 = cell + label_h
    for i, (shading, name) in enumerate((("flat", "flat: one colour per triangle"),
                                         ("gouraud", "Gouraud: lit per vertex, interpolated"),
                                         ("phong", "Phong: N interpolated, lit per pixel"))):
        f = r.render(torus, [light], mat, camera=cam, shading=shading, light_model=model,
                     background=bg, terms=False)
        canvas.paste(Image.fromarray(f.rgba8), (i * big, y0 + label_h))
        draw.text((i * big + 8, y0 + 5), name, fill=(230, 230, 230, 255))
    return np.asarray(canvas)


def compile_examples(size: int = 24) -> None:
    """Render, tiny, what the README's and the tutorial's examples draw beyond the demo
    image, so that `make demo` leaves every kernel they use compiled in the on-disk cache
    (a first example then loads them: PERFORMANCE.md, first image): each shading with its
    terms (Renderer.render's default) and float image, point, directional and spot lights,
    a local viewer with textbook Phong, two-sided lighting, `phong explain`, a
    supersampled scene file, and the GL layer's teapot."""
    from phong import mesh as m
    from phong.explain import explain
    from phong.gl import GL as gl
    from phong.gl import Context
    from phong.gl.GLUT import glutSolidTeapot
    from phong.lighting import Light, LightModel, Material
    from phong.pipeline import Camera, Renderer
    from phong.scene import Scene

    sphere = m.uv_sphere(slices=12, stacks=6)
    lights = [Light.directional((1, 1, 1)), Light.point((-2, 1, 2), attenuation=(1, 0.2, 0.05)),
              Light.spot((0, 3, 1), (0, -1, -0.3), cutoff=30, exponent=8)]
    gold = Material.plastic((0.9, 0.6, 0.2), shininess=60)
    cam = Camera.look_at(eye=(0, 0, 3))
    r = Renderer(size, size)
    c = size // 2
    for shading in ("flat", "gouraud", "phong"):
        # with a spot light and without: the general and the plain specializations of the
        # lighting kernels (phong.pipeline.light.lanes.plain)
        for lts in (lights, lights[:2]):
            for model in (LightModel(), LightModel(local_viewer=True, specular_model="phong"),
                          LightModel(two_side=True)):
                f = r.render(sphere, lts, gold, camera=cam, shading=shading, light_model=model,
                             back_material=gold)
                f.rgba8, f.color, f.terms  # noqa: B018 - computed when first read
        explain(r.render(sphere, lights, gold, camera=cam, shading=shading), c, c)
    Scene.from_dict({"size": [size, size], "antialias": 2, "shading": "phong",
                     "objects": [{"mesh": "sphere"}]}).render()

    ctx = Context(size, size)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(-1, 1, -1, 1, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    for cap in (gl.GL_LIGHTING, gl.GL_LIGHT0, gl.GL_DEPTH_TEST):
        gl.glEnable(cap)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    glutSolidTeapot(0.5)
    ctx.read_rgba()
    example = Path(__file__).resolve().parents[3] / "docs" / "examples" / "lights.gltf"
    if example.is_file():  # the README's glTF example (a source checkout)
        from phong.cli import build_parser

        with tempfile.TemporaryDirectory() as tmp:
            args = build_parser().parse_args(["render", str(example), "--size", f"{size}x{size}",
                                              "--antialias", "2", "-o", f"{tmp}/gltf.png"])
            with contextlib.redirect_stdout(io.StringIO()):
                args.func(args)


def add_parser(sub) -> None:
    p = sub.add_parser("demo", help="render the demo image (shininess row; flat/Gouraud/Phong)",
                       description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("-o", "--output", default="demo.png", help="output PNG (default demo.png)")
    p.add_argument("--compile-examples", action="store_true",
                   help="also compile the kernels the README's and the tutorial's examples use "
                        "(what `make demo` does), so that the first of them starts at once")
    p.set_defaults(func=run)


def run(args) -> int:
    from PIL import Image

    Image.fromarray(demo_image()).save(args.output)
    print(f"wrote {args.output}")
    if args.compile_examples:
        compile_examples()
        print("compiled the kernels of the README's and the tutorial's examples")
    return 0
