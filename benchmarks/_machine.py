"""What the bench says about the machine: CPU model, the SIMD width Numba's code uses, and
the memory bandwidth each row's floor is computed from (``bench.py``'s header)."""

from __future__ import annotations

import re
import statistics
import time

import numpy as np

_SIMD_FEATURES = ("avx512f", "avx512bw", "avx512vl", "avx2", "fma", "sse4.2")


def cpu() -> str:
    """'model name (family F model M stepping S)' from /proc/cpuinfo, else the platform's."""
    info: dict[str, str] = {}
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if not line.strip():
                    break  # the first processor is enough
                key, _, value = line.partition(":")
                info[key.strip()] = value.strip()
    except OSError:
        import platform

        return platform.processor() or platform.machine()
    return (f"{info.get('model name', '?')} (vendor {info.get('vendor_id', '?')}, family "
            f"{info.get('cpu family', '?')} model {info.get('model', '?')} stepping "
            f"{info.get('stepping', '?')})")


def _probe(a, b, out):
    """A float32 loop as the pixel kernels' (multiply-add, square root): what LLVM makes of
    one tells the vector registers it uses for them."""
    for i in range(out.shape[0]):
        x = a[i] * b[i] + np.float32(1.0)
        out[i] = np.sqrt(x * x + a[i])


def simd() -> str:
    """LLVM's target CPU and SIMD features (what Numba compiles for) and the widest vector
    registers LLVM used in a float32 loop compiled here (not cached: the probe's assembly
    is read back, which Numba cannot do for cached code)."""
    import llvmlite.binding as llvm
    from numba import njit

    features = llvm.get_host_cpu_features()
    have = [f for f in _SIMD_FEATURES if features.get(f)]
    probe = njit(error_model="numpy")(_probe)
    a = np.ones(64, np.float32)
    probe(a, a, np.empty_like(a))
    asm = probe.inspect_asm(probe.signatures[0])
    counts = {r: len(re.findall(rf"%{r}\d+", asm)) for r in ("zmm", "ymm", "xmm")}
    bits = 512 if counts["zmm"] else 256 if counts["ymm"] else 128
    return (f"LLVM target {llvm.get_host_cpu_name()} ({' '.join(have) or 'no AVX'}); "
            f"a float32 loop compiles to {bits}-bit vectors ({bits // 32} float32 / "
            f"{bits // 64} float64 lanes; zmm/ymm/xmm operands {counts['zmm']}/"
            f"{counts['ymm']}/{counts['xmm']})")


def bandwidth(mib: int = 256, repeats: int = 5) -> tuple[float, float]:
    """Memory bandwidth in bytes/s, (median, best) of ``repeats`` NumPy copies of a ``mib``
    MiB array (one thread), counting what a copy moves, the bytes read plus the bytes
    written. The median is the floor's; the best shows how much a loaded host lowered it."""
    src = np.ones(mib << 17)  # float64: mib MiB
    dst = np.empty_like(src)
    np.copyto(dst, src)  # fault the pages in, untimed
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        np.copyto(dst, src)
        times.append(time.perf_counter() - t0)
    return 2 * src.nbytes / statistics.median(times), 2 * src.nbytes / min(times)


def floor_bytes(width: int, height: int, mesh) -> int:
    """The bytes a frame must touch at least: the RGBA8 image written and a 32-bit depth
    buffer cleared (8 B a pixel; llvmpipe's DEPTH24 is 32 bits a pixel too), and the mesh
    read once as phong.mesh stores it (float64 vertices and normals, int64 triangles)."""
    mesh_bytes = sum(a.nbytes for a in (mesh.vertices, mesh.normals, mesh.triangles)
                     if a is not None)
    return width * height * 8 + mesh_bytes


#: glibc mallopt parameters (malloc.h)
_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3
MMAP_THRESHOLD, TRIM_THRESHOLD = 64 << 20, 256 << 20


def keep_freed_heap() -> str:
    """Keep freed heap in the process (glibc: blocks below 64 MiB from the heap, trimmed
    above 256 MiB free), for both renderers of the one bench process, and say so.

    Why: phong and llvmpipe share the process, and with Mesa's context alive glibc returns
    phong's freed frame temporaries to the OS, so every phong.gl frame page-faults them
    anew (3.1–3.7 k minor faults per wireframe frame; none in a phong-only process, which
    is how programs run). Fixed thresholds stop that for both sides alike."""
    try:
        import ctypes

        libc = ctypes.CDLL("libc.so.6")
        ok = libc.mallopt(_M_MMAP_THRESHOLD, MMAP_THRESHOLD) == 1 and \
            libc.mallopt(_M_TRIM_THRESHOLD, TRIM_THRESHOLD) == 1
    except (OSError, AttributeError):
        ok = False
    if not ok:
        return "glibc mallopt unavailable: malloc defaults"
    return (f"glibc mallopt M_MMAP_THRESHOLD {MMAP_THRESHOLD >> 20} MiB, M_TRIM_THRESHOLD "
            f"{TRIM_THRESHOLD >> 20} MiB for the whole process (both renderers): with Mesa in "
            "the process glibc would return phong's freed frame buffers to the OS and each "
            "frame would page-fault them again")
