"""Fresh-process measurements for the bench (run as a subprocess, prints one JSON line).

    python _child.py first --tris N --size S --shading gouraud
        time to the first image: import phong, build the mesh, one render + RGBA8 readback.
        Run with NUMBA_CACHE_DIR pointing at an empty directory for a cold compile cache.
    python _child.py rss --tris N --size S --shading gouraud [--renderer phong|llvmpipe]
        peak RSS (VmHWM, else getrusage ru_maxrss; see _maxrss): after the libraries are
        loaded and a 16x16 render of the same pipeline (the baseline), then after building
        the mesh and rendering the scene twice.
"""

from __future__ import annotations

import time

T_START = time.time()  # noqa: E402 - taken before the imports on purpose

import argparse  # noqa: E402
import json  # noqa: E402
import os  # noqa: E402
import resource  # noqa: E402
import sys  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))


def _maxrss() -> int:
    """Peak RSS of this process in bytes.

    VmHWM (the high-water mark of this address space) where /proc has it: ru_maxrss
    survives execve on Linux, so a child of a large parent (the bench, holding 4096²
    buffers) would report at least the parent's RSS at fork time.
    """
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024  # Linux: KiB


def _reset_peak() -> bool:
    """Return freed heap to the OS (glibc malloc_trim: the mesh build's temporaries) and
    reset VmHWM to the current RSS (Linux >= 4.0: write 5 to /proc/self/clear_refs)."""
    try:
        import ctypes

        ctypes.CDLL("libc.so.6").malloc_trim(0)
    except (OSError, AttributeError):
        pass
    try:
        with open("/proc/self/clear_refs", "w") as f:
            f.write("5")
        return True
    except OSError:
        return False


def _rss_now() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def first(args) -> dict:
    t0 = time.perf_counter()
    import _scenes

    from phong.pipeline import Renderer

    t1 = time.perf_counter()
    scene = _scenes.Scene(args.tris, size=args.size, shading=args.shading)
    mesh, lights, material, kw = _scenes.phong_args(scene)
    t2 = time.perf_counter()
    img = Renderer(scene.size, scene.size).render(mesh, lights, material, **kw).rgba8
    t3 = time.perf_counter()
    t_end = time.time()
    assert img.shape == (scene.size, scene.size, 4)
    t4 = time.perf_counter()
    again = Renderer(scene.size, scene.size).render(mesh, lights, material, **kw).rgba8
    t5 = time.perf_counter()
    assert again.shape == img.shape
    # untimed: a cold run's warm-up helper compiles lit_bands after the image (at nice 19);
    # waiting for all of its kernels leaves the cache whole, so the warm run that follows
    # is warm and shares the CPUs with no helper still compiling
    from phong.runtime import warmup

    warmup.wait_for()
    return dict(t_start=T_START, t_image=t_end, import_s=t1 - t0, mesh_s=t2 - t1,
                first_render_s=t3 - t2, second_render_s=t5 - t4)


def rss(args) -> dict:
    import _scenes
    import numpy as np

    scene = _scenes.Scene(args.tris, size=args.size, shading=args.shading)
    tiny = _scenes.Scene(1000, size=16, shading=args.shading)
    if args.renderer == "phong":
        from phong.pipeline import Renderer

        def run(sc, n):
            mesh, lights, material, kw = _scenes.phong_args(sc)
            r = Renderer(sc.size, sc.size)
            for _ in range(n):
                img = r.render(mesh, lights, material, **kw).rgba8
            return img
    else:
        import _llvmpipe
        import numba

        _llvmpipe.init(numba.get_num_threads())

        def run(sc, n):
            g = _llvmpipe.LlvmpipeScene(sc)
            for _ in range(n):
                img = g.frame().copy()
            g.close()
            return img

    run(tiny, 2)
    base_peak, base_now = _maxrss(), _rss_now()
    mesh = _scenes.sphere(scene.tris)
    mesh_bytes = sum(a.nbytes for a in (mesh.vertices, mesh.triangles, mesh.normals)
                     if a is not None)
    after_mesh = _rss_now()
    mesh_peak = _maxrss()
    # Building the 1M-triangle sphere itself peaks above any render (its temporaries):
    # reset the high-water mark so that the peak below is the renderer's.
    reset = _reset_peak()
    img = run(scene, args.frames)
    assert img.shape == (scene.size, scene.size, 4) and img.dtype == np.uint8
    n_px = scene.size * scene.size
    return dict(renderer=args.renderer, baseline_peak=base_peak, baseline_rss=base_now,
                after_mesh_rss=after_mesh, mesh_build_peak=mesh_peak, peak_reset=reset,
                peak=_maxrss(),
                ru_maxrss=resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024,
                mesh_bytes=mesh_bytes,
                fb_bytes=n_px * (16 + 4 + 4), fb_rgba8_d24_bytes=n_px * 8,
                triangles=int(len(mesh.triangles)), vertices=int(len(mesh.vertices)))


def main() -> int:
    p = argparse.ArgumentParser()
    p.add_argument("mode", choices=("first", "rss"))
    p.add_argument("--tris", type=int, default=100_000)
    p.add_argument("--size", type=int, default=1024)
    p.add_argument("--shading", default="gouraud")
    p.add_argument("--frames", type=int, default=2)
    p.add_argument("--renderer", choices=("phong", "llvmpipe"), default="phong")
    args = p.parse_args()
    out = first(args) if args.mode == "first" else rss(args)
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
