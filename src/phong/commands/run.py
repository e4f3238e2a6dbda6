"""`phong run`: an unmodified PyOpenGL + GLUT program, headless, to PNG frames."""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from phong.cli import UsageError, parse_size

EXAMPLES = """\
examples:
  phong run light.py                       # first frame -> light.png
  phong run light.py -o lit.png --size 512x512
  phong run spin.py --frames 30 -o spin.png   # spin_0000.png ... spin_0029.png
  phong run spin.py --frames 30 -o out/       # out/spin_0000.png ...
  phong run stuck.py --timeout 20             # stop it after 20 s (exit status 124)

The program's `from OpenGL.GL import *`, OpenGL.GLU and OpenGL.GLUT are served by
phong.gl. A frame is written at each glutSwapBuffers (single-buffered programs: at
the end of each display callback), as it is produced; with --frames N, glutMainLoop
runs N displays and the idle and timer callbacks between them. A program that never
calls glutMainLoop still gives a frame (its display callback, or what it drew).
Arguments right after the program go to it (`phong run prog.py a b -o out.png`, or
`phong run -o out.png prog.py -- -x`).

Exit status: 0; 1 if the program raised (its traceback is printed; frames made
before are kept); 2 for bad options; 124 on --timeout; 130 on Ctrl-C (frames so far
kept); the program's own status for sys.exit(n).
"""

OUTPUT_EXTENSIONS = (".png",)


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


def _timeout(text: str) -> float:
    try:
        t = float(text)
    except ValueError:
        t = float("nan")
    if not (t > 0 and t < float("inf")):
        raise argparse.ArgumentTypeError(f"--timeout must be a positive number of seconds; "
                                         f"got {text!r}")
    return t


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
                        "current directory); a directory (DIR/ or an existing one): the "
                        "program's name inside it; with --frames N: OUT_0000.png ...")
    p.add_argument("--size", type=_size, metavar="WxH",
                   help="window size, overriding the program's glutInitWindowSize")
    p.add_argument("--frames", type=_frames, default=1, metavar="N",
                   help="number of frames to produce (default 1)")
    p.add_argument("--timeout", type=_timeout, metavar="SECONDS",
                   help="stop the program after this many seconds (exit status 124)")
    p.add_argument("args", nargs="*", metavar="ARG",
                   help="arguments for the program (its sys.argv[1:]): right after the "
                        "program, or after -- when the options come first")
    p.set_defaults(func=run)
    return p


def output_paths(output: str | None, program: str, n: int) -> list[Path]:
    """out.png for one frame; out_0000.png, out_0001.png, ... for several.

    A directory (``DIR/``, or one that exists) gets the program's name inside it;
    a name without an extension gets .png; any other extension is refused
    (UsageError), before the program runs.
    """
    stem = Path(program).stem + ".png"
    if output is None:
        out = Path(stem)
    elif output.endswith(("/", os.sep)) or Path(output).is_dir():
        out = Path(output) / stem
    else:
        out = Path(output)
        if out.suffix == "":
            out = out.with_name(out.name + ".png")
        elif out.suffix.lower() not in OUTPUT_EXTENSIONS:
            raise UsageError(f"-o {output}: unsupported output extension {out.suffix!r}; "
                             f"phong run writes PNG ({', '.join(OUTPUT_EXTENSIONS)})")
    if n == 1:
        return [out]
    return [out.with_name(f"{out.stem}_{i:04d}{out.suffix}") for i in range(n)]


class _Writer:
    """Writes each frame as it comes (to a temporary name, then renamed: no half files)."""

    def __init__(self, paths: list[Path]) -> None:
        self.paths, self.written = paths, 0

    def __call__(self, rgba) -> None:
        from PIL import Image

        path = self.paths[min(self.written, len(self.paths) - 1)]
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.name + ".part")
        Image.fromarray(rgba, "RGBA").save(tmp, format="PNG")
        os.replace(tmp, path)
        self.written += 1

    def summary(self) -> str:
        if self.written == 0:
            return "no frame written"
        if self.written == 1:
            return f"wrote {self.paths[0]}"
        return f"wrote {self.written} frames: {self.paths[0]} ... {self.paths[self.written - 1]}"


def run(args) -> int:
    from phong.gl._run import RunTimeout, format_program_error, run_program

    program = Path(args.program)
    if not program.is_file():
        raise FileNotFoundError(f"no such program: {args.program}")
    paths = output_paths(args.output, args.program, args.frames)
    writer = _Writer(paths)
    try:
        run_program(program, size=args.size, frames=args.frames, argv=args.args,
                    on_frame=writer, timeout=args.timeout, keep_frames=False)
    except KeyboardInterrupt:
        print(f"phong run: interrupted; {writer.summary()}", file=sys.stderr)
        return 130
    except RunTimeout as e:
        print(f"phong run: {program}: stopped after --timeout {e.seconds:g} s "
              f"(the program did not finish); {writer.summary()}", file=sys.stderr)
        return 124
    except SystemExit as e:
        if isinstance(e.code, int):
            print(f"phong run: {program} exited with status {e.code}; {writer.summary()}",
                  file=sys.stderr)
            return e.code or 1
        print(e.code, file=sys.stderr)
        return 1
    except BaseException as e:  # the program crashed: its traceback, exit 1
        sys.stderr.write(format_program_error(e, program))
        print(f"phong run: {program} raised {type(e).__name__}; {writer.summary()}",
              file=sys.stderr)
        return 1
    if writer.written == 0:
        print(f"phong run: {program} produced no frame (no window, no drawing)",
              file=sys.stderr)
        return 1
    if writer.written < args.frames:
        print(f"phong run: warning: {program} produced {writer.written} of {args.frames} "
              "frames", file=sys.stderr)
    print(paths[0] if writer.written == 1 else f"{paths[0]} ... {paths[writer.written - 1]}")
    return 0
