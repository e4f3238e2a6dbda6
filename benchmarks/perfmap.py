#!/usr/bin/env python
"""Profile phong's Numba kernels with ``perf record`` (docs/PERFORMANCE.md, Issue 21).

    mkfifo /tmp/ctl; PERF_CTL=/tmp/ctl perf record -F 4999 -D -1 --control=fifo:/tmp/ctl \
        -o /tmp/p.data -- python benchmarks/perfmap.py phong:100000 200
    perf report -i /tmp/p.data --no-children --sort sym

Renders the scene (shading:tris[:size[:lights]]) the given number of times, then writes
/tmp/perf-PID.map naming every compiled function of every loaded Numba dispatcher (JIT
code has no symbols otherwise) and, with --dump DIR, each function's machine code as a
raw file plus its address, for ``objdump -D -b binary -m i386:x86-64 --adjust-vma=ADDR``.
With an empty NUMBA_CACHE_DIR every kernel compiles in the process and the map names
its callees too (shade_lanes, _entry_edges, NRT_incref...); cached code lists only the
entry points.

    python benchmarks/perfmap.py phong:100000 1 --nrt

counts, with gdb, the atomic reference-count updates of one frame by calling kernel.
"""

from __future__ import annotations

import argparse
import ctypes
import json
import os
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))


def _short(mangled: str) -> str:
    """A Numba-mangled function name's readable part (module path and function)."""
    import re

    m = re.findall(r"\d+([A-Za-z_][A-Za-z_0-9]*)", mangled.split("$")[0])
    return ".".join(m[-2:]) if m else mangled[:60]


def _functions():
    """(address, name) of the entry point of every compiled overload of every Numba
    dispatcher in phong's modules (cached code keeps no LLVM module to list)."""
    from numba.core.registry import CPUDispatcher

    out = {}
    for mod in list(sys.modules.values()):
        if not getattr(mod, "__name__", "").startswith("phong"):
            continue
        for obj in list(vars(mod).values()):
            if not isinstance(obj, CPUDispatcher):
                continue
            for k, cres in enumerate(obj.overloads.values()):
                try:
                    addr = cres.library.get_pointer_to_function(cres.fndesc.llvm_func_name)
                except Exception:
                    continue
                if addr:
                    out[addr] = f"{obj.__name__}#{k}"
                mod_ = getattr(cres.library, "_final_module", None)  # compiled, not cached
                for f in (mod_.functions if mod_ is not None else ()):
                    if f.is_declaration or f.name == cres.fndesc.llvm_func_name:
                        continue
                    try:
                        a2 = cres.library.get_pointer_to_function(f.name)
                    except Exception:
                        continue
                    if a2 and a2 not in out:
                        out[a2] = f"{obj.__name__}>{_short(f.name)}"
    return sorted(out.items())


_GDB = """
import collections, gdb, json
calls = collections.Counter()
class Count(gdb.Breakpoint):
    def stop(self):
        rsp = int(gdb.parse_and_eval("$rsp"))
        calls[int(gdb.parse_and_eval("*(unsigned long*)%d" % rsp))] += 1  # the return address
        return False
for a in ADDRS:
    Count("*%d" % a)
def report(ev):
    json.dump(list(calls.items()), open(OUT, "w"))
gdb.events.exited.connect(report)
"""


def _count_nrt(spec: str) -> None:
    """Atomic reference-count updates (NRT_incref / NRT_decref calls) in one frame, by the
    kernel they return to: a gdb breakpoint on both, counting return addresses (leaf
    functions: the address is at the stack pointer). Slow (~20k calls a second)."""
    import bisect
    import collections
    import tempfile

    env = dict(os.environ, PHONG_WARMUP="0")
    p = subprocess.Popen([sys.executable, __file__, spec, "1", "--wait"], stdin=subprocess.PIPE,
                         stdout=subprocess.PIPE, text=True, env=env)
    info = json.loads(p.stdout.readline())
    with tempfile.TemporaryDirectory() as d:
        script, out = Path(d) / "count.py", Path(d) / "calls.json"
        script.write_text(f"ADDRS = {info['nrt']}\nOUT = {str(out)!r}\n" + _GDB)
        gdb = subprocess.Popen(["gdb", "-p", str(info["pid"]), "-batch", "-x", str(script),
                                "-ex", "continue"], stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL)
        time.sleep(5)  # gdb attached and the breakpoints set
        p.stdin.write("go\n")
        p.stdin.flush()
        p.wait()
        gdb.wait()
        calls = json.loads(out.read_text())
    funcs = info["functions"]
    starts = [a for a, _ in funcs]
    by = collections.Counter()
    for ret, n in calls:
        k = bisect.bisect_right(starts, ret) - 1
        by[funcs[k][1].split("#")[0].split(">")[0] if k >= 0 else hex(ret)] += n
    for name, n in by.most_common():
        print(f"{n:9d}  {name}")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("scene")
    ap.add_argument("frames", type=int)
    ap.add_argument("--dump", default=None)
    ap.add_argument("--nrt", action="store_true",
                    help="count NRT_incref/decref calls by calling kernel (gdb), frames=1")
    ap.add_argument("--wait", action="store_true", help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.nrt:
        return _count_nrt(a.scene)
    import _scenes
    from ab import _scene

    from phong.pipeline import Renderer

    scene = _scene(a.scene)
    mesh, lights, material, kw = _scenes.phong_args(scene)
    r = Renderer(scene.size, scene.size)
    for _ in range(3):
        _ = r.render(mesh, lights, material, **kw).rgba8
    if a.wait:  # --nrt's target: the map and NRT's addresses, then one frame on request
        from numba.core.registry import cpu_target

        engine = cpu_target.target_context.codegen()._engine
        print(json.dumps({"pid": os.getpid(), "functions": _functions(), "nrt": [
            engine.get_function_address(n) for n in ("NRT_incref", "NRT_decref")]}), flush=True)
        sys.stdin.readline()
        _ = r.render(mesh, lights, material, **kw).rgba8
        return
    ctl = os.environ.get("PERF_CTL")  # perf record --control=fifo:CTL -D -1: frames only
    if ctl:
        with open(ctl, "w") as fh:
            fh.write("enable\n")
    t0 = time.perf_counter()
    for _ in range(a.frames):
        _ = r.render(mesh, lights, material, **kw).rgba8
    dt = (time.perf_counter() - t0) / a.frames * 1e3
    if ctl:
        with open(ctl, "w") as fh:
            fh.write("disable\n")
    funcs = _functions()
    with open(f"/tmp/perf-{os.getpid()}.map", "w") as fh:
        for k, (addr, name) in enumerate(funcs):
            size = (funcs[k + 1][0] - addr) if k + 1 < len(funcs) else 4096
            size = min(size, 1 << 20)
            fh.write(f"{addr:x} {size:x} {name}\n")
            if a.dump:
                Path(a.dump).mkdir(parents=True, exist_ok=True)
                short = name.split("#")[0]
                if short in ("lit_tiles", "packed_tiles", "raster_tiles", "shade_lanes"):
                    buf = ctypes.string_at(addr, min(size, 1 << 18))
                    (Path(a.dump) / f"{short}_{addr:x}.bin").write_bytes(buf)
    print(f"{dt:.2f} ms a frame; {len(funcs)} functions mapped", file=sys.stderr)


if __name__ == "__main__":
    main()
