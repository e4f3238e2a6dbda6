"""`phong figures`: regenerate the lecture's gallery (labelled PNGs and an index.html)."""

from __future__ import annotations

from phong.cli import UsageError


def add_parser(sub) -> None:
    p = sub.add_parser(
        "figures", help="regenerate the gallery of lecture figures (PNGs + index.html)",
        description="Render every figure of the lecture (terms, shininess, light types, shading "
                    "modes, ...) as a labelled PNG, and an index.html with one-line captions.")
    p.add_argument("--out", default="figures", help="output directory (default figures)")
    p.add_argument("--only", action="append", default=None, metavar="NAME",
                   help="only this figure (repeatable); --list shows the names")
    p.add_argument("--list", action="store_true", help="list the figures and their titles, then exit")
    p.set_defaults(func=run)


def run(args) -> int:
    from phong.figures import FIGURES, generate

    if args.list:
        for name, fn in FIGURES.items():
            print(f"{name:<16} {fn.__doc__.splitlines()[0]}")
        return 0
    names = args.only
    if names:
        unknown = [n for n in names if n not in FIGURES]
        if unknown:
            raise UsageError(f"--only must name figures among {', '.join(FIGURES)}; got {unknown[0]!r}")
    generate(args.out, names, log=print)
    return 0
