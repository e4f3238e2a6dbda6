"""`phong demo`: the lecture at a glance in one image.

Top row: a sphere by shininess (the highlight tightens as m grows). Bottom row:
one low-poly torus under flat, Gouraud and Phong shading.
"""

from __future__ import annotations

import argparse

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


def add_parser(sub) -> None:
    p = sub.add_parser("demo", help="render the demo image (shininess row; flat/Gouraud/Phong)",
                       description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("-o", "--output", default="demo.png", help="output PNG (default demo.png)")
    p.set_defaults(func=run)


def run(args) -> int:
    from PIL import Image

    Image.fromarray(demo_image()).save(args.output)
    print(f"wrote {args.output}")
    return 0
