#!/usr/bin/env python
"""A/B timing of two source trees (and llvmpipe) in the same minutes, frame by frame.

    python benchmarks/ab.py --tree old=/path/to/other/src --tree new=src \\
        --scene phong:100000 --gl gouraud:100000 --frames 31 --threads 2
    python benchmarks/ab.py --tree old=/tmp/old/src --tree new=src --glrow points \\
        --frames 15     # a phong.gl row of benchmarks/_glrows.py, llvmpipe drawing it too

Each ``--tree`` is a worker process importing phong from that ``src`` directory
(PYTHONPATH); ``--gl`` adds an llvmpipe worker drawing that scene (benchmarks/_llvmpipe).
After the warm-up the controller asks every worker for one frame in turn, rotating the
order each round, so that a burst of machine noise hits all of them. Printed: the
median frame of each, the median time of each kernel run through run_parts (summed per
frame), the fastest frame, the ratios to the first worker and the load average before and after. Every
worker's RGBA8 md5 is printed too: two trees that should be bit-identical must agree.
Not a test: timings are machine-dependent (docs/PERFORMANCE.md quotes them with the load).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent


def _scene(spec: str):
    import _scenes

    shading, _, rest = spec.partition(":")
    parts = rest.split(":")
    tris = int(parts[0])
    size = int(parts[1]) if len(parts) > 1 else 1024
    lights = int(parts[2]) if len(parts) > 2 else 1
    cull = parts[3] if len(parts) > 3 else "back"
    return _scenes.Scene(tris, size=size, shading=shading, lights=lights, cull=cull)


def _timed_kernels() -> dict[str, float]:
    """Patch every phong module's run_parts to add each kernel's wall time (ms) to the
    returned dict."""
    import phong.runtime.threads as th

    times: dict[str, float] = {}
    original = th.run_parts

    def timed(kernel, parts, first=None):  # (first: the caller's work meanwhile, counted too)
        t0 = time.perf_counter()
        original(kernel, parts, *(() if first is None else (first,)))
        name = getattr(kernel, "__name__", str(kernel))
        times[name] = times.get(name, 0.0) + (time.perf_counter() - t0) * 1e3

    th.run_parts = timed
    import phong  # noqa: F401  (every stage module, so that their run_parts get patched)
    import phong.gl  # noqa: F401
    import phong.gl._prims  # noqa: F401

    for mod in list(sys.modules.values()):
        if getattr(mod, "__name__", "").startswith("phong") and getattr(mod, "run_parts", None) is original:
            mod.run_parts = timed
    return times


def _phong_worker(spec: str) -> None:
    import _scenes

    times = _timed_kernels()
    from phong.pipeline import Renderer

    scene = _scene(spec)
    mesh, lights, material, kw = _scenes.phong_args(scene)
    r = Renderer(scene.size, scene.size)

    def frame():
        times.clear()
        t0 = time.perf_counter()
        img = r.render(mesh, lights, material, **kw).rgba8
        return (time.perf_counter() - t0) * 1e3, dict(times), img

    _serve(frame)


def _gl_worker(spec: str, threads: int) -> None:
    import _llvmpipe

    _llvmpipe.init(threads)
    s = _llvmpipe.LlvmpipeScene(_scene(spec))

    def frame():
        t0 = time.perf_counter()
        img = s.frame()
        return (time.perf_counter() - t0) * 1e3, {}, img[::-1]

    _serve(frame)


def _glrow(spec: str):
    import _glrows

    kind, _, rest = spec.partition(":")
    parts = [int(v) for v in rest.split(":") if v]
    return _glrows.GLRow(kind, *parts)


def _glrow_worker(spec: str, mesa: bool, threads: int) -> None:
    import _glrows
    import _machine

    _machine.keep_freed_heap()   # as make bench's GL rows (bench.py): no per-frame page faults
    if mesa:
        import _llvmpipe

        _llvmpipe.init(threads)
        r = _glrows.MesaGL(_glrow(spec))
    else:
        times = _timed_kernels()
        r = _glrows.PhongGL(_glrow(spec))

    def frame():
        if not mesa:
            times.clear()
        t0 = time.perf_counter()
        img = r.frame()
        return (time.perf_counter() - t0) * 1e3, {} if mesa else dict(times), img

    _serve(frame)


def _serve(frame) -> None:
    for _ in range(3):
        frame()
    print("ready", flush=True)
    for line in sys.stdin:
        c0 = time.process_time()
        ms, kernels, img = frame()
        kernels = dict(kernels, cpu=(time.process_time() - c0) * 1e3)
        md5 = hashlib.md5(img.tobytes()).hexdigest() if line.strip() == "md5" else ""
        print(json.dumps({"ms": ms, "k": kernels, "md5": md5}), flush=True)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--tree", action="append", default=[], help="name=path/to/src")
    ap.add_argument("--scene", default="phong:100000", help="shading:tris[:size[:lights[:cull]]]")
    ap.add_argument("--gl", default=None, help="an llvmpipe scene, shading:tris[:size[:lights[:cull]]]")
    ap.add_argument("--glrow", default=None,
                    help="a phong.gl row instead of --scene: kind[:prims[:size]] "
                         "(_glrows.KINDS: wireframe, points, vbo sphere, many draws, textured "
                         "sphere, fogged sphere, blended spheres); llvmpipe draws it too")
    ap.add_argument("--frames", type=int, default=31)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--worker", default=None, help=argparse.SUPPRESS)
    a = ap.parse_args()
    sys.path.insert(0, str(HERE))
    if a.worker == "phong":
        return _phong_worker(a.scene)
    if a.worker == "gl":
        return _gl_worker(a.gl, a.threads)
    if a.worker in ("glrow", "glrow-mesa"):
        return _glrow_worker(a.glrow, a.worker == "glrow-mesa", a.threads)
    if a.glrow:
        try:
            _glrow(a.glrow)
        except ValueError as e:
            ap.error(f"--glrow: {e}")
    env = dict(os.environ, PHONG_THREADS=str(a.threads), PHONG_WARMUP="0")
    procs = {}
    for t in a.tree:
        name, _, src = t.partition("=")
        e = dict(env, PYTHONPATH=str(Path(src).resolve()))
        argv = (["--worker", "glrow", "--glrow", a.glrow] if a.glrow
                else ["--worker", "phong", "--scene", a.scene])
        procs[name] = subprocess.Popen([sys.executable, __file__, *argv],
                                       stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, env=e)
    if a.glrow:
        procs["llvmpipe"] = subprocess.Popen(
            [sys.executable, __file__, "--worker", "glrow-mesa", "--glrow", a.glrow, "--threads",
             str(a.threads)], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, env=env)
    elif a.gl:
        procs["llvmpipe"] = subprocess.Popen(
            [sys.executable, __file__, "--worker", "gl", "--gl", a.gl, "--threads",
             str(a.threads)], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, env=env)
    for p in procs.values():
        assert p.stdout.readline().strip() == "ready"
    load0 = os.getloadavg()
    names = list(procs)
    res: dict[str, list] = {n: [] for n in names}
    md5 = {}
    for i in range(a.frames + 1):
        order = names[i % len(names):] + names[:i % len(names)]
        for n in order:
            procs[n].stdin.write("md5\n" if i == 0 else "f\n")
            procs[n].stdin.flush()
            r = json.loads(procs[n].stdout.readline())
            if i == 0:
                md5[n] = r["md5"]
            else:
                res[n].append(r)
    load1 = os.getloadavg()
    for p in procs.values():
        p.stdin.close()
        p.wait()
    print(f"scene {a.glrow or a.scene}, gl {a.gl}, {a.frames} frames, {a.threads} threads, "
          f"load {load0[0]:.2f} -> {load1[0]:.2f}")
    base = statistics.median(x["ms"] for x in res[names[0]])
    for n in names:
        med = statistics.median(x["ms"] for x in res[n])
        ks = sorted({k for x in res[n] for k in x["k"]})
        kern = ", ".join(f"{k} {statistics.median(x['k'].get(k, 0.0) for x in res[n]):.2f}"
                         for k in ks if statistics.median(x['k'].get(k, 0.0) for x in res[n]) > 0.05)
        lo = min(x["ms"] for x in res[n])
        if "llvmpipe" in res and n != "llvmpipe":
            gl = statistics.median(x["ms"] for x in res["llvmpipe"])
            glc = statistics.median(x["k"]["cpu"] for x in res["llvmpipe"])
            cpu = statistics.median(x["k"]["cpu"] for x in res[n])
            kern += f"; {med / gl:.2f}× llvmpipe wall, {cpu / glc:.2f}× CPU"
        print(f"  {n:10s} {med:8.2f} ms  ({med / base:.3f}× {names[0]}; min {lo:.2f})  "
              f"md5 {md5[n][:10]}  [{kern}]")


if __name__ == "__main__":
    main()
