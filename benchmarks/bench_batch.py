#!/usr/bin/env python
"""`phong batch` on Dask: 256² turntable frames per second with 1 and 2 local worker
processes, and the per-frame overhead beyond the render (``make bench`` runs this after
bench.py).

Timed: ``phong.batch.run(turntable_jobs(scene, N), out, client=...)`` from submit to the
manifest written (scheduling, the scene from its dict, the render, PNG encoding, the
atomic write, the record back to the client), on a cluster whose workers have already
rendered one frame each (``client.run``: cluster start and kernel loading are not timed;
a worker pays them once per batch). The overhead row is (1-worker seconds per frame) − (the same
frame rendered in this process: Scene.render + Scene.image, median), i.e. what batch
adds per frame: Dask, PNG encoding, writing, the manifest; the next row is the part of it
inside the worker's task (its recorded seconds, median, minus the same render).
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--frames", type=int, default=480, help="turntable frames per timed run")
    p.add_argument("--repeat", type=int, default=3, help="timed runs per cluster size (median)")
    p.add_argument("--size", type=int, default=256)
    p.add_argument("--out", type=Path, default=Path("out/bench"))
    args = p.parse_args(argv)
    os.environ["PHONG_THREADS"] = "1"
    from dask.distributed import Client, LocalCluster

    from phong import batch
    from phong.scene import Object, Scene

    scene = Scene(objects=[Object("sphere")], width=args.size, height=args.size)
    jobs = batch.turntable_jobs(scene, args.frames)
    # in-process render of the same frames: what a frame costs without batch
    from phong.pipeline import Renderer

    r = Renderer(args.size, args.size)
    one = [Scene.from_dict(j.scene) for j in jobs[:16]]
    for s in one[:3]:
        s.image(s.render(renderer=r))
    render_ms = []
    for s in one:
        t0 = time.perf_counter()
        s.image(s.render(renderer=r))
        render_ms.append((time.perf_counter() - t0) * 1e3)
    render = statistics.median(render_ms)
    fps, worker_ms = {}, {}
    for workers in (1, 2):
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None, env={"PHONG_THREADS": "1"})
        client = Client(cluster)
        try:
            with tempfile.TemporaryDirectory() as tmp:
                # every worker renders a frame first (kernels loaded, mesh cached)
                client.run(batch.render_job, jobs[0], str(Path(tmp) / "warm"))
                runs = []
                for k in range(args.repeat):
                    t0 = time.perf_counter()
                    res = batch.run(jobs, Path(tmp) / f"run{k}", client=client, progress=False,
                                    sheet=False)
                    runs.append(time.perf_counter() - t0)
                    assert res.ok and res.rendered == args.frames
                    worker_ms.setdefault(workers, []).extend(
                        1e3 * r["seconds"] for r in res.records)
            fps[workers] = args.frames / statistics.median(runs)
            print(f"  {workers} worker(s): {fps[workers]:.1f} frames/s "
                  f"(runs {', '.join(f'{x:.2f}' for x in runs)} s)", file=sys.stderr)
        finally:
            client.close()
            cluster.close()
    overhead = 1e3 / fps[1] - render
    on_worker = statistics.median(worker_ms[1]) - render
    cpu = next((ln.split(":", 1)[1].strip() for ln in open("/proc/cpuinfo")
                if ln.startswith("model name")), "?")
    text = "\n".join([
        f"# phong batch — {time.strftime('%Y-%m-%d %H:%M:%S %Z')}",
        "",
        f"- machine: {cpu}, {os.cpu_count()} CPUs; load average at start: "
        f"{' '.join(f'{x:.2f}' for x in os.getloadavg())}",
        f"- scene: the CLI's default sphere (48×24), Phong shading, {args.size}², "
        f"{args.frames}-frame turntable; median of {args.repeat} runs",
        "",
        "| row | value |",
        "|---|---:|",
        f"| turntable {args.size}², 1 worker | {fps[1]:.1f} frames/s |",
        f"| turntable {args.size}², 2 workers | {fps[2]:.1f} frames/s |",
        f"| 2 workers / 1 worker | {fps[2] / fps[1]:.2f}× |",
        f"| one frame in-process (Scene.render + image) | {render:.1f} ms |",
        f"| per-frame overhead beyond the render (1 worker, end to end) | {overhead:.1f} ms |",
        f"| of which in the worker's task (scene from dict, PNG encode, write) | {on_worker:.1f} ms |",
        "",
    ])
    print(text)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "bench_batch.md").write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
