"""`phong run`: an unmodified PyOpenGL + GLUT program, headless, to PNG frames."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from phong.cli import UsageError, parse_size

EXAMPLES = """\
examples:
  phong run light.py                       # first frame -> light.png
  phong run light.py -o lit.png --size 512x512
  phong run spin.py --frames 30 -o spin.png   # spin_0000.png ... spin_0029.png

The program's `from OpenGL.GL import *`, OpenGL.GLU and OpenGL.GLUT are served by
phong.gl. A frame is written at each glutSwapBuffers (single-buffered programs: at
the end of each display callback); with --frames N, glutMainLoop runs N displays and
the idle and timer callbacks between them. Arguments right after the program go to
it (`phong run prog.py a b -o out.png`, or `phong run -o out.png prog.py -- -x`).
"""


def _size(text: str) -> tuple[int, int]:
    try:
        return parse_size(text)
    except UsageError as e:
        raise argparse.ArgumentTypeError(str(e)) from None


def _frames(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        n = 0
    if n < 1:
        raise argparse.ArgumentTypeError(f"--frames must be a positive integer; got {text!r}")
    return n


def add_parser(subparsers) -> argparse.ArgumentParser:
    p = subparsers.add_parser(
        "run",
        help="run a PyOpenGL/GLUT program headless, write its frames as PNG",
        description=__doc__.splitlines()[0].replace("`", ""),
        epilog=EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("program", help="the Python program to run (as `python program.py`)")
    p.add_argument("-o", "--output", metavar="OUT.png",
                   help="output PNG (default: the program's name with .png, in the "
                        "current directory); with --frames N: OUT_0000.png ...")
    p.add_argument("--size", type=_size, metavar="WxH",
                   help="window size, overriding the program's glutInitWindowSize")
    p.add_argument("--frames", type=_frames, default=1, metavar="N",
                   help="number of frames to produce (default 1)")
    p.add_argument("args", nargs="*", metavar="ARG",
                   help="arguments for the program (its sys.argv[1:]): right after the "
                        "program, or after -- when the options come first")
    p.set_defaults(func=run)
    return p


def output_paths(output: str | None, program: str, n: int) -> list[Path]:
    """out.png for one frame; out_0000.png, out_0001.png, ... for several."""
    out = Path(output) if output else Path(Path(program).stem + ".png")
    if out.suffix.lower() != ".png":
        out = out.with_name(out.name + ".png")
    if n == 1:
        return [out]
    return [out.with_name(f"{out.stem}_{i:04d}{out.suffix}") for i in range(n)]


def run(args) -> int:
    from PIL import Image

    from phong.gl._run import format_program_error, run_program

    program = Path(args.program)
    if not program.is_file():
        raise FileNotFoundError(f"no such program: {args.program}")
    try:
        frames = run_program(program, size=args.size, frames=args.frames, argv=args.args)
    except KeyboardInterrupt:
        raise
    except SystemExit as e:
        if isinstance(e.code, int):
            print(f"phong run: {program} exited with status {e.code}", file=sys.stderr)
            return e.code or 1
        print(e.code, file=sys.stderr)
        return 1
    except BaseException as e:  # the program crashed: its traceback, exit 1
        sys.stderr.write(format_program_error(e, program))
        return 1
    if not frames:
        print(f"phong run: {program} produced no frame (no window, no drawing)",
              file=sys.stderr)
        return 1
    paths = output_paths(args.output, args.program, args.frames)
    for img, path in zip(frames, paths, strict=False):
        path.parent.mkdir(parents=True, exist_ok=True)
        Image.fromarray(img, "RGBA").save(path)
    if len(frames) < args.frames:
        print(f"phong run: warning: {program} produced {len(frames)} of {args.frames} frames",
              file=sys.stderr)
    print(paths[0] if len(frames) == 1 else f"{paths[0]} ... {paths[len(frames) - 1]}")
    return 0
