#!/usr/bin/env python
"""Profile phong's Numba kernels with ``perf record`` (docs/PERFORMANCE.md, Issue 21).

    mkfifo /tmp/ctl; PERF_CTL=/tmp/ctl perf record -F 4999 -D -1 --control=fifo:/tmp/ctl \
        -o /tmp/p.data -- python benchmarks/perfmap.py phong:100000 200
    perf report -i /tmp/p.data --no-children --sort sym

Renders the scene (shading:tris[:size[:lights]]) the given number of times, then writes
/tmp/perf-PID.map naming every compiled function of every loaded Numba dispatcher (JIT
code has no symbols otherwise) and, with --dump DIR, each function's machine code as a
raw file plus its address, for ``objdump -D -b binary -m i386:x86-64 --adjust-vma=ADDR``.
"""

from __future__ import annotations

import argparse
import ctypes
import os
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


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("scene")
    ap.add_argument("frames", type=int)
    ap.add_argument("--dump", default=None)
    a = ap.parse_args()
    import _scenes
    from ab import _scene

    from phong.pipeline import Renderer

    scene = _scene(a.scene)
    mesh, lights, material, kw = _scenes.phong_args(scene)
    r = Renderer(scene.size, scene.size)
    for _ in range(3):
        _ = r.render(mesh, lights, material, **kw).rgba8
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
