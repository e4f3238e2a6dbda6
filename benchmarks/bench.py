#!/usr/bin/env python
"""phong vs Mesa llvmpipe, side by side, in one process: ``make bench``.

What is timed, per frame (time.perf_counter around exactly this, nothing else):

- phong: ``Renderer.render(mesh, lights, material, camera=..., shading=..., cull=...,
  terms=False).rgba8`` — the whole render (vertex transform, lighting, clipping,
  setup, binning, rasterization, resolve, shading, the Frame's buffers) plus the
  conversion to an (H, W, 4) uint8 RGBA image. The Renderer (and so its depth and
  scratch buffers) is reused across frames, as an application would.
- llvmpipe: ``glClear(COLOR|DEPTH)`` + one ``glDrawElements`` of the mesh from VBOs
  + ``glFinish`` + ``glReadPixels(RGBA, UNSIGNED_BYTE)`` into a preallocated array,
  in a compatibility context on an EGL surfaceless display, drawing into an
  RGBA8 + DEPTH24 FBO; fixed-function lighting (GL_SMOOTH / GL_FLAT), or for the
  phong rows the GLSL 1.20 per-fragment program of ``phong.reference.glsl``.

Not timed: building the mesh, uploading it, setting GL state, the warm-up frames.
The two renderers alternate frame by frame (A B A B ...) after the warm-up, so a
burst of machine noise hits both; each row reports the median of at least ``--frames``
frames, and of more where a frame is short: the row goes on until each side has spent
``--min-time`` seconds in timed frames (at most ``--max-frames``), so that a 2 ms row's
median is not that of 7 samples of the scheduler. LP_NUM_THREADS is set to phong's
thread count (numba.get_num_threads(), and the raster's thread pool where it has one)
before Mesa starts, so both renderers get the same number of threads.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import _glrows  # noqa: E402
import _machine  # noqa: E402
import _scenes  # noqa: E402
from _scenes import Scene  # noqa: E402

TIMED = (
    "phong: Renderer.render(..., terms=False).rgba8 (full render + RGBA8 image); "
    "llvmpipe: glClear + glDrawElements (VBOs) + glFinish + glReadPixels(RGBA8). "
    "Alternating A B per frame after warm-up; median of N frames (N: see 'frames per row')."
)


# ---------------------------------------------------------------------------
# One row


@dataclasses.dataclass
class Row:
    scene: Scene
    triangles: int
    phong_ms: list[float]
    gl_ms: list[float] | None
    coverage_phong: float
    coverage_gl: float | None
    mean_abs_diff: float | None   # RGB, 0..255, over pixels either renderer covered
    frac_diff_gt2: float | None   # fraction of those pixels with a channel off by > 2
    floor_bytes: int = 0          # what a frame must touch at least (_machine.floor_bytes)

    @property
    def phong(self) -> float:
        return statistics.median(self.phong_ms)

    @property
    def gl(self) -> float | None:
        return statistics.median(self.gl_ms) if self.gl_ms else None

    @property
    def ratio(self) -> float | None:
        return self.phong / self.gl if self.gl else None

    def as_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["scene"] = dataclasses.asdict(self.scene) | {"label": self.scene.label}
        d.update(phong_median_ms=self.phong, gl_median_ms=self.gl, ratio=self.ratio)
        return d


_renderers: dict[int, object] = {}


def _renderer(size: int):
    from phong.pipeline import Renderer

    if size not in _renderers:
        _renderers.clear()  # one size at a time: the 4096² buffers are large
        _renderers[size] = Renderer(size, size)
    return _renderers[size]


def _compare(a, b) -> tuple[float, float | None, float | None, float | None]:
    """Coverage of a, coverage of b, mean |a-b| and fraction off by > 2 (over the union)."""
    import numpy as np

    ca = a[..., :3].max(axis=-1) > 0
    if b is None:
        return float(ca.mean()), None, None, None
    cb = b[..., :3].max(axis=-1) > 0
    union = ca | cb
    d = np.abs(a[..., :3].astype(np.int16) - b[..., :3].astype(np.int16))[union]
    return (float(ca.mean()), float(cb.mean()), float(d.mean()) if d.size else 0.0,
            float((d.max(axis=-1) > 2).mean()) if d.size else 0.0)


@dataclasses.dataclass(frozen=True)
class Budget:
    """How many timed frames a row takes: at least ``frames``, and more until each side has
    spent ``min_time`` seconds in timed frames, at most ``max_frames``."""
    frames: int = 7
    min_time: float = 0.0
    max_frames: int = 1000

    def more(self, n: int, *spent_ms: float) -> bool:
        if n < self.frames:
            return True
        return n < self.max_frames and min(spent_ms) < self.min_time * 1e3


def _alternate(a, b, budget: Budget) -> tuple[list[float], list[float], object, object]:
    """Time ``a()`` and ``b()`` (b may be None) alternately, frame by frame, as ``budget``
    says; the frame times (ms) and the last result of each."""
    tp: list[float] = []
    tg: list[float] = []
    clock = time.perf_counter
    out_a = out_b = None
    while budget.more(len(tp), sum(tp), *((sum(tg),) if b is not None else ())):
        t0 = clock()
        out_a = a()
        tp.append((clock() - t0) * 1e3)
        if b is not None:
            t0 = clock()
            out_b = b()
            tg.append((clock() - t0) * 1e3)
    return tp, tg, out_a, out_b


def bench_row(scene: Scene, frames: Budget | int, warmup: int, use_gl: bool,
              glsl: str = "reference", gl_scene: Scene | None = None) -> Row:
    """phong draws ``scene``, llvmpipe ``gl_scene`` (default the same), alternating."""
    mesh, lights, material, kw = _scenes.phong_args(scene)
    renderer = _renderer(scene.size)

    def phong_frame():
        return renderer.render(mesh, lights, material, **kw).rgba8

    gl = None
    if use_gl:
        import _llvmpipe

        gl = _llvmpipe.LlvmpipeScene(gl_scene or scene, glsl)
    try:
        for _ in range(warmup):
            phong_frame()
            if gl is not None:
                gl.frame()
        tp, tg, img_p, img_g = _alternate(phong_frame, gl.frame if gl is not None else None,
                                          _budget(frames))
        if img_g is not None:
            img_g = img_g[::-1]  # glReadPixels rows are bottom-up; Frame's are top-down
        cov_p, cov_g, mad, frac = _compare(img_p, img_g)
    finally:
        if gl is not None:
            gl.close()
    return Row(scene, int(len(mesh.triangles)), tp, tg or None, cov_p, cov_g, mad, frac,
               _machine.floor_bytes(scene.size, scene.size, mesh))


@dataclasses.dataclass
class GLRowResult:
    row: _glrows.GLRow
    phong_ms: list[float]
    gl_ms: list[float] | None
    coverage_mismatch: int | None   # pixels drawn on one side only
    max_abs_diff: int | None        # RGB, 0..255

    @property
    def phong(self) -> float:
        return statistics.median(self.phong_ms)

    @property
    def gl(self) -> float | None:
        return statistics.median(self.gl_ms) if self.gl_ms else None

    @property
    def ratio(self) -> float | None:
        return self.phong / self.gl if self.gl else None

    def as_dict(self) -> dict:
        return dict(label=self.row.label, phong_ms=self.phong_ms, gl_ms=self.gl_ms,
                    phong_median_ms=self.phong, gl_median_ms=self.gl, ratio=self.ratio,
                    coverage_mismatch=self.coverage_mismatch, max_abs_diff=self.max_abs_diff)


def bench_gl_row(row: _glrows.GLRow, frames: Budget | int, warmup: int,
                 use_gl: bool) -> GLRowResult:
    """One phong.gl geometry row: the same GL calls through phong.gl and llvmpipe,
    alternating frame by frame after the warm-up (see benchmarks/_glrows.py)."""
    import numpy as np

    ours = _glrows.PhongGL(row)
    gl = _glrows.MesaGL(row) if use_gl else None
    try:
        for _ in range(warmup):
            ours.frame()
            if gl is not None:
                gl.frame()
        tp, tg, img_p, img_g = _alternate(ours.frame, gl.frame if gl is not None else None,
                                          _budget(frames))
        cov = mad = None
        if img_g is not None:
            cov = int((img_p[..., :3].any(-1) != img_g[..., :3].any(-1)).sum())
            mad = int(np.abs(img_p[..., :3].astype(np.int16) - img_g[..., :3]).max())
    finally:
        if gl is not None:
            gl.close()
    return GLRowResult(row, tp, tg or None, cov, mad)


def _budget(frames: Budget | int) -> Budget:
    return frames if isinstance(frames, Budget) else Budget(frames)


def gl_table(rows: list[GLRowResult]) -> str:
    lines = ["| row | ms/frame phong.gl | ms/frame llvmpipe | ratio phong/llvmpipe "
             "| coverage mismatch px | max abs diff | timed frames |",
             "|---|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r.row.label} | {_fmt(r.phong)} | {_fmt(r.gl)} | "
                     f"{_fmt(r.ratio, '.2f')}{'×' if r.ratio else ''} | "
                     f"{'n/a' if r.coverage_mismatch is None else r.coverage_mismatch} | "
                     f"{'n/a' if r.max_abs_diff is None else r.max_abs_diff} | "
                     f"{len(r.phong_ms)} |")
    return "\n".join(lines)


# ---------------------------------------------------------------------------
# Fresh processes: first image and peak RSS


def _child(args: list[str], env: dict[str, str] | None = None) -> tuple[dict, float]:
    t0 = time.time()
    p = subprocess.run([sys.executable, str(HERE / "_child.py"), *args], capture_output=True,
                       text=True, env=env, timeout=900)
    if p.returncode != 0:
        raise RuntimeError(f"_child.py {' '.join(args)} failed:\n{p.stderr[-4000:]}")
    return json.loads(p.stdout.strip().splitlines()[-1]), t0


def _python_bytecode() -> None:
    """Python's bytecode of phong and of these scripts, as an install leaves it (pip
    compiles it): with PYTHONDONTWRITEBYTECODE set (as on the bench host) every fresh
    process would otherwise compile the source of ~35 phong modules again, ~0.1 s of CPU
    before the helper process can start, which is no part of a cold *Numba* cache
    (docs/PERFORMANCE.md, cold4). Files already compiled are only checked."""
    import compileall
    import importlib.util

    spec = importlib.util.find_spec("phong")
    for d in list(spec.submodule_search_locations or []) + [str(HERE)]:
        compileall.compile_dir(d, quiet=1, maxlevels=0 if d == str(HERE) else 10)


def first_image(scene: Scene, cold: bool) -> list[dict]:
    """[cold?, warm] time-to-first-image records in fresh processes.

    cold: NUMBA_CACHE_DIR = a new empty directory, then the warm run reuses it.
    Otherwise both runs use the environment's cache (the first one fills it if needed).
    Python's own bytecode cache is made first (_python_bytecode).
    """
    _python_bytecode()
    args = ["first", "--tris", str(scene.tris), "--size", str(scene.size),
            "--shading", scene.shading]
    tmp = tempfile.mkdtemp(prefix="phong-numba-cache-") if cold else None
    env = dict(os.environ)
    if tmp:
        env["NUMBA_CACHE_DIR"] = tmp
    out = []
    try:
        for kind in (("cold", "warm") if cold else ("prime", "warm")):
            rec, t0 = _child(args, env)
            rec.update(kind=kind, scene=scene.label, spawn_to_image_s=rec["t_image"] - t0,
                       python_start_s=rec["t_start"] - t0)
            if kind != "prime":
                out.append(rec)
    finally:
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)
    return out


def peak_rss(scene: Scene, renderer: str) -> dict:
    rec, _ = _child(["rss", "--tris", str(scene.tris), "--size", str(scene.size),
                     "--shading", scene.shading, "--renderer", renderer])
    rec["scene"] = scene.label
    return rec


# ---------------------------------------------------------------------------
# Output


def _fmt(v: float | None, spec: str = ".1f") -> str:
    return "n/a" if v is None else format(v, spec)


def _pct(v: float | None, spec: str) -> str:
    return "n/a" if v is None else format(v, spec)


def table(rows: list[Row], bandwidth: float) -> str:
    """The timed rows, each with its memory floor: the bytes a frame must touch at least
    (RGBA8 image written, depth cleared, mesh read once) at the measured bandwidth."""
    lines = ["| scene | ms/frame phong | ms/frame llvmpipe | ratio phong/llvmpipe "
             "| floor MB | floor ms | phong × floor | llvmpipe × floor |",
             "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        floor = r.floor_bytes / bandwidth * 1e3
        gl_x = f"{r.gl / floor:.0f}×" if r.gl else "n/a"
        lines.append(f"| {r.scene.label} | {_fmt(r.phong)} | {_fmt(r.gl)} | "
                     f"{_fmt(r.ratio, '.2f')}{'×' if r.ratio else ''} | "
                     f"{r.floor_bytes / 1e6:.1f} | {floor:.2f} | {r.phong / floor:.0f}× | "
                     f"{gl_x} |")
    return "\n".join(lines)


def cross_rows(quick: bool = False) -> list[Scene]:
    """Per-pixel Phong rows whose target is llvmpipe's Gouraud on the same mesh."""
    if quick:
        return [Scene(10_000, size=256, shading="phong")]
    return [Scene(n, shading="phong") for n in (100_000, 1_000_000)]


def cross_table(rows: list[Row]) -> str:
    """phong's per-pixel Phong against llvmpipe's Gouraud, timed alternately in one row."""
    lines = ["| mesh | ms/frame phong (per-pixel phong) | ms/frame llvmpipe (gouraud) "
             "| ratio |", "|---|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| sphere {r.triangles:,} tris · {r.scene.size}² | {_fmt(r.phong)} | "
                     f"{_fmt(r.gl)} | {_fmt(r.ratio, '.2f')}{'×' if r.ratio else ''} |")
    return "\n".join(lines)


FLAT_NOTE = ("The flat rows differ by design: phong's flat shading lights each triangle once, "
             "at its eye-space centroid with its unit face normal (docs/LAB.md); GL_FLAT takes "
             "the colour its provoking (last) vertex got with that vertex's normal.")


def check_table(rows: list[Row]) -> str:
    lines = ["| scene | triangles | coverage phong | coverage llvmpipe | mean abs diff (0-255) "
             "| px off by > 2 | timed frames | phong min–max ms | llvmpipe min–max ms |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        gl_span = f"{min(r.gl_ms):.1f}–{max(r.gl_ms):.1f}" if r.gl_ms else "n/a"
        lines.append(
            f"| {r.scene.label} | {r.triangles} | {r.coverage_phong:.1%} | "
            f"{_pct(r.coverage_gl, '.1%')} | {_fmt(r.mean_abs_diff, '.2f')} | "
            f"{_pct(r.frac_diff_gt2, '.2%')} | {len(r.phong_ms)} | "
            f"{min(r.phong_ms):.1f}–{max(r.phong_ms):.1f} | {gl_span} |")
    return "\n".join(lines)


def startup_table(recs: list[dict]) -> str:
    lines = ["| scene | compile cache | spawn → first image (s) | import phong (s) "
             "| build mesh (s) | first render (s) | second render (s) |",
             "|---|---|---:|---:|---:|---:|---:|"]
    for r in recs:
        lines.append(f"| {r['scene']} | {r['kind']} | {r['spawn_to_image_s']:.2f} | "
                     f"{r['import_s']:.2f} | {r['mesh_s']:.2f} | {r['first_render_s']:.2f} | "
                     f"{r['second_render_s']:.3f} |")
    return "\n".join(lines)


def rss_table(recs: list[dict]) -> str:
    mb = 1 / 2**20
    lines = ["| renderer | scene | mesh (MiB) | framebuffers (MiB) | baseline peak RSS (MiB) "
             "| mesh build peak (MiB) | render peak RSS (MiB) | peak / (mesh+fb) "
             "| (peak − baseline) / (mesh+fb) |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|"]
    for r in recs:
        data = r["mesh_bytes"] + r["fb_bytes"]
        lines.append(
            f"| {r['renderer']} | {r['scene']} | {r['mesh_bytes'] * mb:.0f} | "
            f"{r['fb_bytes'] * mb:.0f} | {r['baseline_peak'] * mb:.0f} | "
            f"{r.get('mesh_build_peak', 0) * mb:.0f} | {r['peak'] * mb:.0f} | "
            f"{r['peak'] / data:.2f}× | {(r['peak'] - r['baseline_peak']) / data:.2f}× |")
    return "\n".join(lines)


def plot(rows: list[Row], path: Path, title: str) -> bool:
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not installed: no plot", file=sys.stderr)
        return False
    series: dict[tuple[str, int, str, int], list[Row]] = {}
    for r in rows:
        s = r.scene
        series.setdefault((s.shading, s.lights, s.cull, s.size), []).append(r)
    fig, ax = plt.subplots(figsize=(7, 5), dpi=120)
    colors = {("flat", "back"): "tab:green", ("gouraud", "back"): "tab:blue",
              ("phong", "back"): "tab:red", ("flat", "none"): "tab:olive",
              ("gouraud", "none"): "tab:cyan", ("phong", "none"): "tab:orange"}
    others: list[Row] = []
    for (shading, lights, cull, size), rs in sorted(series.items()):
        if len(rs) < 2:  # single rows: grey markers, not a line
            others += rs
            continue
        rs = sorted(rs, key=lambda r: r.triangles)
        x = [r.triangles for r in rs]
        tag = f"{shading}, {lights} light{'s' if lights > 1 else ''}, cull {cull}, {size}²"
        c = colors.get((shading, cull), "k")
        ax.plot(x, [r.phong for r in rs], "o-", color=c, label=f"phong — {tag}")
        if all(r.gl for r in rs):
            ax.plot(x, [r.gl for r in rs], "s--", color=c, label=f"llvmpipe — {tag}")
    if others:
        ax.plot([r.triangles for r in others], [r.phong for r in others], "o", color="0.6",
                label="other rows, phong")
        gl = [r for r in others if r.gl]
        if gl:
            ax.plot([r.triangles for r in gl], [r.gl for r in gl], "s", mfc="none", color="0.6",
                    label="other rows, llvmpipe")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("triangles")
    ax.set_ylabel("ms / frame (median)")
    ax.set_title(title, fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return True


def _load() -> str:
    try:
        return ", ".join(f"{v:.2f}" for v in os.getloadavg())
    except OSError:
        return "n/a"


# ---------------------------------------------------------------------------


def phong_threads() -> int:
    """The threads phong renders with: Numba's count, and the raster's pool if it has one."""
    import numba

    n = numba.get_num_threads()
    try:
        from phong.runtime import threads as _threads
    except ImportError:
        return n
    pool = _threads.n_threads()
    if pool != n:
        print(f"warning: Numba uses {n} threads, phong's raster pool {pool}; "
              f"LP_NUM_THREADS = {max(n, pool)}", file=sys.stderr)
    return max(n, pool)


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog=TIMED)
    p.add_argument("--quick", action="store_true",
                   help="a few small rows, 3 frames, warm-cache startup only (smoke test)")
    p.add_argument("--out", type=Path, default=None,
                   help="directory for bench.md, bench.json and bench.png (default: out/bench)")
    p.add_argument("--frames", type=int, default=None,
                   help="at least this many timed frames per row (default 7; quick: 3)")
    p.add_argument("--min-time", type=float, default=None,
                   help="and more frames until each side has spent this many seconds in "
                        "timed frames (default 0.5; quick: 0)")
    p.add_argument("--max-frames", type=int, default=1000,
                   help="at most this many timed frames per row (default 1000)")
    p.add_argument("--warmup", type=int, default=2, help="untimed frames per row and renderer")
    p.add_argument("--size", type=int, default=None, help="override every row's image size")
    p.add_argument("--only", default=None,
                   help="keep rows whose label contains this text (e.g. '100k', 'phong')")
    p.add_argument("--threads", type=int, default=None,
                   help="NUMBA_NUM_THREADS = PHONG_THREADS = LP_NUM_THREADS "
                        "(default: phong's default, the CPUs available)")
    p.add_argument("--no-llvmpipe", action="store_true", help="phong only")
    p.add_argument("--malloc-defaults", action="store_true",
                   help="leave glibc's malloc thresholds as they are (see _machine."
                        "keep_freed_heap)")
    p.add_argument("--glsl", choices=("reference", "specialized"), default="reference",
                   help="llvmpipe's program for the phong rows: phong.reference.glsl's "
                        "general one (default) or benchmarks/_glsl.py's, written for these "
                        "scenes only (what an application would ship)")
    p.add_argument("--startup", choices=("full", "warm", "none"), default=None,
                   help="first-image / RSS measurements: full (cold + warm cache, RSS), "
                        "warm (warm cache only, no RSS), none; default full, quick: warm")
    args = p.parse_args(argv)
    if args.frames is None:
        args.frames = 3 if args.quick else 7
    if args.startup is None:
        args.startup = "warm" if args.quick else "full"
    if args.min_time is None:
        args.min_time = 0.0 if args.quick else 0.5
    if args.frames < 1 or args.warmup < 0:
        p.error("--frames must be >= 1 and --warmup >= 0")
    if not 0.0 <= args.min_time <= 600.0:
        p.error(f"--min-time must be in [0, 600] seconds; got {args.min_time}")
    if args.max_frames < args.frames:
        p.error(f"--max-frames must be >= --frames ({args.frames}); got {args.max_frames}")
    if args.out is None:
        args.out = Path("out") / "bench"
    return args


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    malloc = _machine.keep_freed_heap() if not args.malloc_defaults else "malloc defaults"
    if args.threads:
        os.environ["NUMBA_NUM_THREADS"] = str(args.threads)
        os.environ["PHONG_THREADS"] = str(args.threads)
    import numba

    threads = phong_threads()
    gl_info = None
    if not args.no_llvmpipe:
        try:
            import _llvmpipe

            gl_info = _llvmpipe.init(threads)   # sets LP_NUM_THREADS before Mesa starts
        except Exception as e:  # report it and carry on with phong alone
            print(f"llvmpipe unavailable ({e}); phong only", file=sys.stderr)

    rows = _scenes.quick_rows() if args.quick else _scenes.default_rows()
    if args.size:
        rows = [dataclasses.replace(r, size=args.size) for r in rows]
    if args.only:
        rows = [r for r in rows if args.only in r.label]
    uname = os.uname()
    load_start = _load()
    bandwidth, best = _machine.bandwidth()
    header = [
        f"# phong vs llvmpipe — {time.strftime('%Y-%m-%d %H:%M:%S %Z')}",
        "",
        f"- machine: {uname.nodename} {uname.machine}, {os.cpu_count()} CPUs; "
        f"load average at start: {load_start}",
        f"- CPU: {_machine.cpu()}",
        f"- SIMD: {_machine.simd()}",
        f"- memory bandwidth: {bandwidth / 1e9:.1f} GB/s (median of 5 NumPy copies of a "
        f"256 MiB array, one thread, bytes read + written; best {best / 1e9:.1f}); "
        f"a row's floor = the bytes a frame must touch (RGBA8 image written + 32-bit depth "
        f"cleared, 8 B/px, + the mesh read once: float64 vertices and normals, int64 "
        f"triangles) at the median bandwidth",
        f"- threads: phong {threads} (numba.get_num_threads(), phong.raster pool) = "
        f"LP_NUM_THREADS; Numba {numba.__version__}",
        f"- llvmpipe: {gl_info or 'not available'}",
        f"- memory: {malloc}",
        f"- timed: {TIMED}",
        f"- frames per row: at least {args.frames}, and more until each side has spent "
        f"{args.min_time:g} s in timed frames, at most {args.max_frames} (after "
        f"{args.warmup} warm-up frames each; the count of each row is in the scene check); "
        f"llvmpipe's phong rows: {args.glsl} GLSL program",
        "",
    ]
    print("\n".join(header), flush=True)

    budget = Budget(args.frames, args.min_time, args.max_frames)
    results: list[Row] = []
    for scene in rows:
        r = bench_row(scene, budget, args.warmup, gl_info is not None, args.glsl)
        results.append(r)
        print(f"  {scene.label}: phong {r.phong:.1f} ms, llvmpipe {_fmt(r.gl)} ms, "
              f"ratio {_fmt(r.ratio, '.2f')}", file=sys.stderr, flush=True)
    cross: list[Row] = []
    if gl_info is not None:
        for scene in cross_rows(args.quick):
            if args.size:
                scene = dataclasses.replace(scene, size=args.size)
            if args.only and args.only not in scene.label:
                continue
            r = bench_row(scene, budget, args.warmup, True, args.glsl,
                          gl_scene=dataclasses.replace(scene, shading="gouraud"))
            cross.append(r)
            print(f"  {scene.label} vs llvmpipe's gouraud: phong {r.phong:.1f} ms, "
                  f"llvmpipe {_fmt(r.gl)} ms, ratio {_fmt(r.ratio, '.2f')}",
                  file=sys.stderr, flush=True)
    gl_rows = _glrows.quick_rows(args.size or 256) if args.quick else _glrows.default_rows()
    if args.size:
        gl_rows = [dataclasses.replace(r, size=args.size) for r in gl_rows]
    if args.only:
        gl_rows = [r for r in gl_rows if args.only in r.label]
    gl_results = []
    for row in gl_rows:
        r = bench_gl_row(row, budget, args.warmup, gl_info is not None)
        gl_results.append(r)
        print(f"  {row.label}: phong.gl {r.phong:.1f} ms, llvmpipe {_fmt(r.gl)} ms, "
              f"ratio {_fmt(r.ratio, '.2f')}", file=sys.stderr, flush=True)
    load_after = _load()

    sections = [table(results, bandwidth), "", f"load average after the timed rows: {load_after}", "",
                "## Scene check (same picture on both sides?)", "", check_table(results), "",
                FLAT_NOTE, ""]
    if cross:
        sections += ["## Per-pixel Phong against llvmpipe's Gouraud (same mesh)", "",
                     "phong renders per-pixel Phong, llvmpipe fixed-function Gouraud of the "
                     "same sphere, camera and light, alternating frame by frame in one row "
                     "(the target of issue 21: ratio <= 1.0).", "", cross_table(cross), ""]
    if gl_results:
        sections += ["## phong.gl geometry (points, lines, buffer objects)", "",
                     f"timed: {_glrows.TIMED}", "", gl_table(gl_results), ""]

    startup: list[dict] = []
    rss: list[dict] = []
    # the timed table first, so a failure below still leaves it on disk
    _write(args.out, header, sections, results, startup, rss, threads, gl_info, args, load_after,
           gl_results, cross)
    if args.startup != "none":
        first = Scene(100_000) if not args.quick else Scene(10_000, size=args.size or 256)
        try:
            startup = first_image(first, cold=args.startup == "full")
            if args.startup == "full":
                startup += first_image(Scene(100_000, shading="phong"), cold=True)
            text = startup_table(startup)
        except Exception as e:  # report, keep the rest
            text = f"failed: {e}"
        sections += ["## Time to first image (fresh process)", "",
                     "spawn → first image: wall clock from subprocess start to the RGBA8 "
                     "image in hand (includes interpreter start, imports, mesh build, "
                     "Numba compile or cache load, the render). cold = NUMBA_CACHE_DIR "
                     "pointed at a new empty directory.", "", text, ""]
    if args.startup == "full":
        targets = [Scene(1_000_000), Scene(1_000_000, shading="phong"),
                   Scene(1_000_000, size=4096)]
        try:
            for sc in targets:
                rss.append(peak_rss(sc, "phong"))
                if gl_info is not None:
                    rss.append(peak_rss(sc, "llvmpipe"))
            text = rss_table(rss)
        except Exception as e:
            text = (rss_table(rss) + "\n\n" if rss else "") + f"failed: {e}"
        sections += ["## Peak RSS (fresh process, VmHWM)", "",
                     "mesh = vertices + triangles + normals as phong.mesh stores them "
                     "(float64 / int64); framebuffers = float32 RGBA colour + float32 depth "
                     "+ the RGBA8 image (24 B/px). Peak = /proc/self/status VmHWM of the child "
                     "(its getrusage ru_maxrss is not used: Linux carries it across execve, "
                     "so it would start at the bench's own RSS). baseline = peak after "
                     "importing and a "
                     "16×16 render of the same pipeline (interpreter, NumPy, Numba/LLVM or "
                     "Mesa). Building the sphere (phong.mesh.uv_sphere_with_triangles) "
                     "peaks above any render by itself (its temporaries: 'mesh build peak'), "
                     "so its freed memory is returned (malloc_trim) and the high-water mark "
                     "reset after it (/proc/self/clear_refs), for both renderers; "
                     "'render peak' is the peak while rendering twice, mesh resident.",
                     "", text, ""]

    print("\n".join(sections))
    _write(args.out, header, sections, results, startup, rss, threads, gl_info, args, load_after,
           gl_results, cross)
    title = (f"phong vs llvmpipe, {threads} threads, median of >= {args.frames} frames "
             f"(>= {args.min_time:g} s a side)")
    if plot(results, args.out / "bench.png", title):
        print(f"\nwrote {args.out / 'bench.md'}, {args.out / 'bench.png'}, "
              f"{args.out / 'bench.json'}")
    return 0


def _write(out: Path, header, sections, results, startup, rss, threads, gl_info, args,
           load_after, gl_results=(), cross=()) -> None:
    out.mkdir(parents=True, exist_ok=True)
    (out / "bench.md").write_text("\n".join(header) + "\n" + "\n".join(sections) + "\n")
    (out / "bench.json").write_text(json.dumps(dict(
        threads=threads, llvmpipe=gl_info, frames=args.frames, min_time=args.min_time,
        max_frames=args.max_frames, warmup=args.warmup,
        load_start=header[2], cpu=header[3], simd=header[4], bandwidth=header[5],
        load_after=load_after, rows=[r.as_dict() for r in results],
        gl_rows=[r.as_dict() for r in gl_results],
        cross_rows=[r.as_dict() for r in cross],
        startup=startup, rss=rss), indent=1))


if __name__ == "__main__":
    sys.exit(main())
