"""`phong conformance`: render the corpus with Mesa and with phong, compare, report."""

from __future__ import annotations

import argparse
import sys

from phong.cli import UsageError, parse_size

EXAMPLES = """\
examples:
  phong conformance                               200 scenes at 128x128 + classic programs
  phong conformance --count 1000 --size 256x256 --report report
  phong conformance --count 20 --seed 7 --no-classic

Exit status: 0 when every case meets the targets (coverage mismatch <= 0.01% of
pixels, |delta| <= 1 on >= 99.9% of both-drawn pixels, max |delta| <= 3),
1 when one does not, 2 when the Mesa reference or phong.gl is not usable.
The reference is Mesa llvmpipe through EGL surfaceless (packages libegl1
libegl-mesa0 libgl1-mesa-dri libopengl0 libglu1-mesa; PyOpenGL).
"""


def add_parser(sub) -> None:
    p = sub.add_parser(
        "conformance", help="compare phong with real OpenGL (Mesa llvmpipe) pixel by pixel",
        description="Render a seeded random corpus of lighting scenes (and the classic GLUT "
                    "programs) with Mesa llvmpipe and with phong.gl, compare pixels, print a "
                    "summary and optionally write an HTML report.",
        epilog=EXAMPLES, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--count", type=int, default=200, help="random scenes (default 200)")
    p.add_argument("--seed", type=int, default=0, help="corpus seed (default 0)")
    p.add_argument("--size", default="128x128", metavar="WxH",
                   help="framebuffer of the random scenes (default 128x128)")
    p.add_argument("--report", metavar="DIR", help="write index.html, PNGs and JSON here")
    p.add_argument("--worst", type=int, default=12,
                   help="how many worst cases the report shows (default 12)")
    p.add_argument("--no-classic", action="store_true", help="skip the classic programs")
    p.add_argument("--keep-mesa-bugs", action="store_true",
                   help="do not steer the scenes around known Mesa bugs (see the report)")
    p.add_argument("--quiet", action="store_true", help="no per-case progress")
    p.set_defaults(func=run)


def run(args) -> int:
    from phong.conformance import run as run_corpus
    from phong.conformance.runner import phong_available
    from phong.reference import mesa

    if args.count < 0:
        raise UsageError(f"--count must be >= 0; got {args.count}")
    if args.worst < 0:
        raise UsageError(f"--worst must be >= 0; got {args.worst}")
    size = parse_size(args.size, maximum=4096)
    ok, why = mesa.available()
    if not ok:
        print(f"phong conformance: Mesa reference unavailable: {why}", file=sys.stderr)
        return 2
    ok_p, why_p = phong_available()
    if not ok_p:
        print(f"phong conformance: {why_p}", file=sys.stderr)
        return 2
    print(f"reference: {why}")

    def progress(k: int, n: int, r) -> None:
        if args.quiet:
            return
        if r.error:
            line = f"ERROR ({r.error_side}): {r.error}"
        else:
            c = r.comparison
            line = (f"max|d| {c.max_abs:3d}  >1 {100 * c.share_gt1:7.3f}%  "
                    f"coverage {c.coverage_mismatch:5d} px  "
                    + ("ok" if not r.failures else "FAIL"))
        print(f"[{k + 1:4d}/{n}] {r.name:<28} {line}", flush=True)

    result = run_corpus(count=args.count, seed=args.seed, size=size, report=args.report,
                        classic=not args.no_classic, worst=args.worst, progress=progress,
                        mesa_bugs=args.keep_mesa_bugs)
    s = result.summary
    print()
    print(f"cases {s['cases']}: {s['passing']} pass, {s['failing']} fail "
          f"({s['errors']} errors)")
    print(f"max |delta| {s['max_abs']}; worst p99.9 {s['worst_p999']:.1f}; "
          f"share |delta|>1 overall {100 * s['share_gt1_overall']:.4f}% "
          f"(worst case {100 * s['worst_scene_share_gt1']:.3f}%)")
    print(f"coverage mismatch {s['coverage_mismatch_px']} px overall "
          f"({100 * s['coverage_mismatch_fraction']:.5f}%; worst case "
          f"{100 * s['worst_scene_coverage_fraction']:.4f}%); max |delta depth| "
          f"{s['depth_max_abs']:.3g}")
    print(f"unstable pixels (Mesa changes under a 1/256-px shift; left out of the targets): "
          f"{s['unstable_px_ignored']} ({100 * s['unstable_fraction']:.4f}%); over all pixels: "
          f"max |delta| {s['raw_max_abs']}, {s['raw_count_gt1']} px |delta|>1, "
          f"{s['raw_coverage_mismatch_px']} px coverage mismatch")
    print(f"worst case: {s['worst_case']}; time Mesa {s['seconds_mesa']:.1f} s, "
          f"phong {s['seconds_phong']:.1f} s")
    failing = [r for r in result.results if not r.passes]
    for r in sorted(failing, key=lambda r: r.score(), reverse=True)[:20]:
        why_fail = r.error or "; ".join(r.failures)
        print(f"  {r.name}: {why_fail}")
        if r.diagnosis:
            print(f"      explained: {r.diagnosis}")
    if result.report is not None:
        print(f"report: {result.report}")
    return 0 if result.passed else 1
