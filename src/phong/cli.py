"""phong: headless fixed-function lighting — render, demo, run, explain, figures, conformance, lab."""

from __future__ import annotations

import argparse
import importlib
import re
import sys

# Each module phong.commands.<name> defines add_parser(subparsers) and run(args) -> int.
COMMANDS = ("render", "batch", "demo", "run", "explain", "figures", "conformance", "lab")

# A value that starts with a minus and a digit or a point is a (vector of) number(s), not an
# option: `--eye -3,2,5`, `--light-dir -1,-1,0` (argparse alone accepts only `-3` or `-.5`).
_NEGATIVE = re.compile(r"^-\.?\d[\d.,eE+\-]*$")


class _Parser(argparse.ArgumentParser):
    """argparse with GL-style clarity: one line on stderr and exit code 2 for bad usage."""

    def __init__(self, *a, **kw) -> None:
        super().__init__(*a, **kw)
        self._negative_number_matcher = _NEGATIVE

    def error(self, message: str) -> None:  # noqa: D102
        self.exit(2, f"{self.prog}: error: {message}\n")


class UsageError(Exception):
    """A bad option value found after parsing: printed as one line, exit code 2."""


def parse_size(text: str, maximum: int = 16384, square_ok: bool = False) -> tuple[int, int]:
    """A --size value WxH (or, with ``square_ok``, one number N for NxN) as (width, height)."""
    w, sep, h = text.strip().lower().partition("x")
    try:
        size = (int(w), int(h)) if sep else (int(w), int(w)) if square_ok else None
    except ValueError:
        size = None
    if size is None:
        raise UsageError(f"--size must be WxH (e.g. 512x512); got {text!r}")
    if not all(1 <= v <= maximum for v in size):
        raise UsageError(f"--size must have width and height in [1, {maximum}]; got {text!r}")
    return size


def _version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("phong")
    except PackageNotFoundError:  # pragma: no cover - running from a source tree
        return "unknown"


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="phong", description=__doc__.splitlines()[0].replace("`", ""))
    parser.add_argument("--version", action="version", version=f"phong {_version()}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for name in COMMANDS:
        try:
            mod = importlib.import_module(f"phong.commands.{name}")
        except ModuleNotFoundError as e:
            if e.name == f"phong.commands.{name}":
                continue  # not built yet
            raise
        mod.add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except (UsageError, ValueError, FileNotFoundError) as e:
        print(f"phong {args.command}: error: {e}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # e.g. `phong explain ... | head`
        sys.stderr.close()
        return 0


if __name__ == "__main__":
    sys.exit(main())
