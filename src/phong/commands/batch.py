"""`phong batch`: turntables, parameter sweeps and folders of meshes on Dask distributed."""

from __future__ import annotations

import argparse
import json
import sys

from phong.cli import UsageError

EXAMPLES = """\
examples:
  phong batch turntable bunny.obj --frames 36 --out spin --video spin.gif --video spin.mp4
  phong batch turntable scene.toml --frames 120 --size 256x256 --out spin --scheduler tcp://host:8786
  phong batch sweep scene.toml --set objects.0.material.shininess=1,8,32,128 \\
      --set shading=flat,gouraud,phong --out sweep             # 12 frames: the product
  phong batch meshes 'models/*.stl' more.obj --scene template.toml --out sheet

output: DIR/frames/*.png, DIR/manifest.jsonl (one record per frame: output, params,
status, error, sha256, seconds), DIR/sheet.png (a contact sheet). Rerunning the same
command renders only frames that are missing or changed. Exit code 1 when a frame failed
(the failures are listed), 2 for bad usage.

--set values: comma-separated; a vector in brackets: --set lights.0.direction=[1,0,0],[0,1,0];
numbers, true/false and strings are recognised (JSON, else the text itself).
"""


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", required=True, metavar="DIR", help="output folder (created)")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="an existing Dask scheduler, tcp://HOST:PORT (default: a local cluster "
                        "of worker processes, one per core)")
    p.add_argument("--workers", type=int, default=None,
                   help="local cluster size (default: one per core)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar (default: shown)")


def add_parser(sub) -> None:
    p = sub.add_parser("batch", help="render many frames on Dask: turntable, sweep, meshes",
                       description="Batch rendering on Dask distributed (a local cluster by default).",
                       epilog=EXAMPLES, formatter_class=argparse.RawDescriptionHelpFormatter)
    kinds = p.add_subparsers(dest="kind", metavar="KIND", parser_class=type(p))
    kinds.required = True

    from phong.commands.render import add_render_options

    t = kinds.add_parser("turntable", help="frames around the scene's up axis",
                         epilog=EXAMPLES, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_render_options(t)  # MESH_OR_SCENE and the scene options of phong render
    t.add_argument("--frames", type=int, default=36, help="number of frames (default: 36)")
    t.add_argument("--video", action="append", default=[], metavar="FILE",
                   help="also write the frames as FILE.mp4 or FILE.gif (repeatable)")
    t.add_argument("--fps", type=float, default=24.0, help="video frame rate (default: 24)")
    _common(t)

    s = kinds.add_parser("sweep", help="the product of --set values over a scene file",
                         epilog=EXAMPLES, formatter_class=argparse.RawDescriptionHelpFormatter)
    s.add_argument("scene", help="a scene file (.toml, .json)")
    s.add_argument("--set", action="append", default=[], metavar="KEY=V1,V2,...", dest="sets",
                   help="a scene key (dotted path) and its values (repeatable: the product)")
    s.add_argument("--size", default=None, help="image size WxH (default: the scene's)")
    _common(s)

    m = kinds.add_parser("meshes", help="one frame per mesh file, in a template scene",
                         epilog=EXAMPLES, formatter_class=argparse.RawDescriptionHelpFormatter)
    m.add_argument("files", nargs="+", metavar="FILE_OR_GLOB", help="mesh files or globs")
    m.add_argument("--scene", default=None, metavar="TEMPLATE",
                   help="a scene file whose first object is replaced by each mesh "
                        "(default: the defaults of phong render)")
    m.add_argument("--size", default=None, help="image size WxH (default: the scene's)")
    _common(m)
    p.set_defaults(func=run)


def _split_values(text: str) -> list[str]:
    """Split on commas outside brackets."""
    out, depth, cur = [], 0, ""
    for ch in text:
        if ch in "[{":
            depth += 1
        elif ch in "]}":
            depth -= 1
        if ch == "," and depth == 0:
            out.append(cur)
            cur = ""
        else:
            cur += ch
    out.append(cur)
    return out


def parse_set(text: str) -> tuple[str, list]:
    key, sep, values = text.partition("=")
    if not sep or not key or not values:
        raise UsageError(f"--set must be KEY=V1,V2,...; got {text!r}")
    vals = []
    for v in _split_values(values):
        try:
            vals.append(json.loads(v))
        except ValueError:
            vals.append(v)
    return key, vals


def run(args) -> int:
    from phong import batch
    from phong.cli import parse_size
    from phong.scene import Scene

    if args.kind == "turntable":
        from phong.commands.render import build_scene

        args.transparent = False
        scene = build_scene(args)
        if args.frames < 1:
            raise UsageError(f"--frames must be an integer >= 1; got {args.frames!r}")
        for v in args.video:
            if not v.lower().endswith((".mp4", ".gif")):
                raise UsageError(f"--video must end in .mp4 or .gif; got {v!r}")
        jobs = batch.turntable_jobs(scene, args.frames)
    elif args.kind == "sweep":
        scene = Scene.load(args.scene)
        if args.size:
            scene.width, scene.height = parse_size(args.size, square_ok=True)
        if not args.sets:
            raise UsageError("sweep needs at least one --set KEY=V1,V2,...")
        jobs = batch.sweep_jobs(scene, dict(parse_set(s) for s in args.sets))
    else:
        if args.scene:
            scene = Scene.load(args.scene)
        else:
            from phong.scene import Object

            scene = Scene(objects=[Object(mesh="sphere")])
        if args.size:
            scene.width, scene.height = parse_size(args.size, square_ok=True)
        jobs = batch.mesh_jobs(args.files, scene)
    if args.workers is not None and args.workers < 1:
        raise UsageError(f"--workers must be >= 1; got {args.workers!r}")
    result = batch.run(jobs, args.out, scheduler=args.scheduler, workers=args.workers,
                       progress=not args.no_progress)
    if args.kind == "turntable":
        for v in args.video:
            print(f"wrote {batch.write_video(result.out, result.records, v, args.fps)}")
    print(f"phong batch: {len(result.records) - len(result.failures)} of {len(result.records)} "
          f"frames ok ({result.rendered} rendered, {result.skipped} already done) in {result.out}; "
          f"{result.seconds:.1f} s")
    if result.failures:
        print(f"phong batch: {len(result.failures)} frame(s) failed:", file=sys.stderr)
        for r in result.failures:
            print(f"  {r['output']}: {r['error']}", file=sys.stderr)
        return 1
    return 0
