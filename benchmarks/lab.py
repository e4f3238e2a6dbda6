#!/usr/bin/env python
"""The lab's frame rate and latency, measured in the browser, and its memory over many renders.

1. A real ``phong lab`` (subprocess) and Debian's Chromium (Playwright). In the page, a
   slider is dragged: at every animation frame (60 Hz) the light's azimuth slider gets a
   new value and an ``input`` event, as a mouse drag gives it. The page counts what it
   displays: frames per second (images put on the canvas, per 1 s window) and latency
   (from the state's send to its image on the canvas: render, encode, transfer, display).
   512x512, for each shading mode, ``--seconds`` each.
2. Memory: ``--renders`` states over one websocket, each waiting for its image; the
   server's RSS (``/proc/PID/status``) after the first 500 and at the end.

Prints a Markdown table; the host (2 shared cores) is noisy: quote medians.
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

CHROMIUM = "/usr/bin/chromium"
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]

DRAG = """async ([seconds]) => {
  const lab = window.phongLab;
  const range = document.querySelector('[data-path="lights.0.azimuth"] input[type=range]');
  const t0 = performance.now(), shown0 = lab.stats.frames, lat0 = lab.stats.latencies.length;
  const perSecond = [];
  let v = Number(range.value), dir = 1, last = t0, lastFrames = shown0, sent = 0;
  await new Promise((done) => {
    const step = (now) => {
      v += dir * 1.5; if (v > 170 || v < -170) dir = -dir;
      range.value = v; range.dispatchEvent(new Event("input", { bubbles: true })); sent++;
      if (now - last >= 1000) { perSecond.push((lab.stats.frames - lastFrames) * 1000 / (now - last));
                                last = now; lastFrames = lab.stats.frames; }
      if (now - t0 < seconds * 1000) requestAnimationFrame(step); else done();
    };
    requestAnimationFrame(step);
  });
  const n = lab.stats.frames - shown0;
  const lat = lab.stats.latencies.slice(Math.max(0, lab.stats.latencies.length - n));
  return { perSecond, latencies: lat, frames: lab.stats.frames - shown0, inputs: sent,
           elapsed: (performance.now() - t0) / 1000 };
}"""


def cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def rss_mb(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return float("nan")


def q(xs: list[float], p: float) -> float:
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(p * len(xs)))] if xs else float("nan")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=6.0, help="drag time per shading mode")
    ap.add_argument("--renders", type=int, default=10_000, help="renders for the memory check (0: skip)")
    ap.add_argument("--size", type=int, default=512)
    args = ap.parse_args(argv)

    from playwright.sync_api import sync_playwright
    from websockets.sync.client import connect

    phong = str(Path(sys.executable).with_name("phong"))
    proc = subprocess.Popen([phong, "lab", "sphere", "--no-browser"], stdout=subprocess.PIPE, text=True)
    url = proc.stdout.readline().split(": ", 1)[1].strip()
    port, token = int(url.split(":")[2].split("/")[0]), url.split("token=")[1]
    rows = []
    try:
        with sync_playwright() as pw:
            ctx = pw.chromium.launch_persistent_context(tempfile.mkdtemp(), executable_path=CHROMIUM,
                                                        headless=True, args=ARGS,
                                                        viewport={"width": 1280, "height": 1000})
            page = ctx.new_page()
            page.goto(url)
            page.wait_for_function("window.phongLab && window.phongLab.stats.frames > 0", timeout=120_000)
            for shading in ("phong", "gouraud", "flat"):
                page.evaluate("([s, n]) => window.phongLab.setState({...window.phongLab.getState(),"
                              " shading: s, size: [n, n]})", [shading, args.size])
                page.wait_for_function("window.phongLab.idle()", timeout=120_000)
                page.evaluate(DRAG, [1.0])  # warm-up
                r = page.evaluate(DRAG, [args.seconds])
                rows.append((shading, r))
            ctx.close()
        mem = None
        if args.renders:
            with connect(f"ws://127.0.0.1:{port}/ws?token={token}", max_size=None) as ws:
                rss = []
                first = min(500, max(1, args.renders // 2))   # the sample the last is compared to
                for i in range(1, args.renders + 1):
                    state = {"size": [128, 128], "material": {"shininess": float(i % 128)},
                             "camera": {"azimuth": float(i % 360 - 180)}}
                    ws.send(json.dumps({"type": "state", "seq": i, "state": state}))
                    ws.recv(timeout=60)
                    if i == first:
                        rss.append(rss_mb(proc.pid))
                    if i == args.renders:
                        rss.append(rss_mb(proc.pid))
                mem = (first, *rss)
    finally:
        proc.terminate()
        proc.wait(10)

    print(f"phong lab, {args.size}x{args.size} UV sphere (48x24), a light's azimuth slider dragged at 60 Hz "
          f"in Chromium; CPU: {cpu_model()}, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}")
    print()
    print("| shading | frames/s (median of 1 s windows) | min | latency median ms | p95 ms "
          "| frames | inputs |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for shading, r in rows:
        fps = r["perSecond"] or [r["frames"] / r["elapsed"]]
        print(f"| {shading} | {statistics.median(fps):.1f} | {min(fps):.1f} | {q(r['latencies'], 0.5):.1f} "
              f"| {q(r['latencies'], 0.95):.1f} | {r['frames']} | {r['inputs']} |")
    if mem:
        print()
        first, a, b = mem
        print(f"server RSS after {first} renders: {a:.1f} MB; after {args.renders}: {b:.1f} MB "
              f"({b - a:+.1f} MB)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
