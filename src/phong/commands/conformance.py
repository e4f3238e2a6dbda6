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
  phong conformance --fuzz 2000 --seed 1 --report fuzz-report
                                                  random GL call sequences vs Mesa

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
    p.add_argument("--fuzz", type=int, metavar="N",
                   help="instead of the scene corpus: N random GL call sequences through "
                        "phong.gl and Mesa, call by call (errors, return values, final "
                        "state, image); mismatches grouped by class, each shrunk")
    p.add_argument("--fuzz-size", default="32x32", metavar="WxH",
                   help="with --fuzz: framebuffer of each sequence (default 32x32)")
    p.add_argument("--shrink-budget", type=int, default=300, metavar="RUNS",
                   help="with --fuzz: re-runs allowed to shrink each class (default 300)")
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
    if args.fuzz is not None:
        return run_fuzz(args)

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
    print(f"unstable pixels (Mesa changes under a 1/256-px shift, a re-render, or for the "
          f"fragment layer an alpha reference 1 level off / texcoords x(1+-2^-16); left out "
          f"of the targets): "
          f"{s['unstable_px_ignored']} ({100 * s['unstable_fraction']:.4f}%); over all pixels: "
          f"max |delta| {s['raw_max_abs']}, {s['raw_count_gt1']} px |delta|>1, "
          f"{s['raw_coverage_mismatch_px']} px coverage mismatch")
    print(f"|delta| = 1 on {s['count_eq1']} of {s['both_px']} both-drawn px "
          f"({s['raw_count_eq1']} over all pixels)")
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


def run_fuzz(args) -> int:
    """``--fuzz N``: the differential fuzzer (phong.conformance.fuzz); 0 when nothing
    outside the documented deviations (docs/GL-SEMANTICS.md §9) disagrees."""
    import json
    from pathlib import Path

    from phong.conformance import fuzz

    if args.fuzz < 1:
        raise UsageError(f"--fuzz must be >= 1; got {args.fuzz}")
    if args.shrink_budget < 0:
        raise UsageError(f"--shrink-budget must be >= 0; got {args.shrink_budget}")
    w, h = parse_size(args.fuzz_size, maximum=512)
    step = max(args.fuzz // 20, 1)

    def progress(k: int, n: int, t, ms) -> None:
        if not args.quiet and (k % step == 0 or k == n):
            print(f"[{k:5d}/{n}] {t.calls:3d} calls, {len(ms)} mismatches", flush=True)

    result = fuzz.run_fuzz(args.fuzz, seed=args.seed, width=w, height=h,
                           shrink_budget=args.shrink_budget, progress=progress)
    s = result.totals.summary()
    text = [_fuzz_summary(s), ""]
    if result.deviation_mismatches:
        text.append("image mismatches under a documented deviation: " + ", ".join(
            f"{k} {v}" for k, v in sorted(result.deviation_mismatches.items())))
    if not result.classes:
        text.append("no mismatch outside the documented deviations")
    for cls, e in sorted(result.classes.items(), key=lambda kv: -kv[1]["count"]):
        m = e["example"]
        text += [f"[{e['count']}x] {cls}", f"    call:  {m.call}", f"    phong: {m.phong}",
                 f"    Mesa:  {m.mesa}",
                 f"    shrunk reproduction ({e['shrunk_calls']} calls):",
                 *("        " + line for line in e["reproduction"].splitlines()), ""]
    print("\n".join(text))
    if args.report:
        out = Path(args.report)
        out.mkdir(parents=True, exist_ok=True)
        (out / "fuzz.txt").write_text("\n".join(text) + "\n")
        classes = {cls: {"count": e["count"], "call": e["example"].call,
                         "phong": e["example"].phong, "mesa": e["example"].mesa,
                         "reproduction": e["reproduction"]} for cls, e in result.classes.items()}
        (out / "fuzz.json").write_text(json.dumps(
            {"summary": s, "seed": args.seed, "size": f"{w}x{h}", "classes": classes,
             "deviation_mismatches": dict(result.deviation_mismatches),
             "deviations": {k: vars(d) for k, d in fuzz.DEVIATIONS.items()}}, indent=1))
        print(f"report: {out / 'fuzz.txt'}")
    return 0 if result.passed() else 1


def _fuzz_summary(s: dict) -> str:
    skipped = ", ".join(f"{k} {v}" for k, v in sorted(s["calls_skipped_by_deviation"].items()))
    return "\n".join([
        f"sequences {s['sequences']}, calls {s['calls']} (skipped by deviation: "
        f"{skipped or 'none'}); {s['seconds']:.1f} s",
        f"error codes agree on {s['error_codes_agree']}/{s['error_codes_compared']} calls "
        f"({s['error_code_agreement_pct']:.3f} %)",
        f"non-GL exceptions: {s['exceptions_agree']}/{s['exceptions_compared']} of the same "
        f"class as PyOpenGL's; raised by phong alone or of another class: "
        f"{s['non_gl_exceptions']}",
        f"queries: {s['query_type_agree']}/{s['queries']} of PyOpenGL's type and shape "
        f"({s['query_type_agreement_pct']:.3f} %), {s['query_value_agree']} of its value "
        f"({s['query_value_agreement_pct']:.3f} %)",
        f"final state: {s['state_agree']}/{s['state_values']} query values agree "
        f"({s['state_agreement_pct']:.3f} %)",
        f"images: {s['images_agree']}/{s['images']} within the conformance tolerance "
        f"({s['image_agreement_all_pct']:.2f} %; {s['image_agreement_pct']:.2f} % outside "
        f"the deviations); Mesa re-rendered shifted for {s['unstable_rerenders']}",
    ])
