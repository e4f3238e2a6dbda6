"""Cold-cache compilation on two cores: a helper process compiles half the kernels.

On a fresh install every kernel of the first render compiles (seconds of CPU each).
Numba compiles under one process-wide lock, so threads cannot share that work, but a
second process can. :func:`start` (called by ``Renderer.render()`` and ``rasterize()``)
launches a helper process when the on-disk cache lacks its kernels (a fork of this
one when it runs a single thread, else a new interpreter): the helper compiles the back
half of that kind of work (for a core render, the image stage of its shading and the
lighting kernels it calls; for rasterize()'s callers such as the GL layer, the fragment
resolve, lighting, interpolate / scatter / rgba8 kernels) into the
shared cache, reporting each on a pipe, while this process compiles the raster front
end it needs first (for Phong, after a piece of lit_tiles the helper then finds cached:
:func:`_own_share`). Before its first call of a helper kernel, :func:`wait_for` (called by
``phong._threads.run_parts``) blocks until the helper reports it; Numba then loads it
from the cache (it looks there before compiling a new signature). The two halves cost
about the same, so the first image's wall time roughly halves on an idle 2-core
machine; results cannot change (Numba validates cache entries itself).

Nothing happens when the cache is warm (one ``os.path.exists`` per kernel), with
``PHONG_WARMUP=0``, with one CPU, or in the helper itself. If the helper dies or
stalls, :func:`wait_for` gives up and this process compiles as it would have. Each
kernel is called on empty inputs of exactly the types the wrappers pass (read-only
inputs, see ``phong._threads.ro``), so the helper compiles the very specializations
a render uses.
"""

from __future__ import annotations

import gc
import os
import select
import signal
import subprocess
import sys
import threading

import numpy as np

__all__ = ["start", "wait_for", "compile_helper_kernels"]

_started = False
_reports = None  # the helper's reports (a binary file: one kernel name a line)
_stop = None  # kills the helper
_CHILD = "_PHONG_WARMUP_CHILD"  # set in the helper
_pending: set[str] = set()  # helper kernels not reported compiled yet
_lock = threading.Lock()
_TIMEOUT = 60.0  # seconds without news from the helper before compiling here


def _name(kernel) -> str:
    f = getattr(kernel, "py_func", kernel)
    return f"{getattr(f, '__module__', '')}.{getattr(f, '__name__', '')}"


WORKS = ("gouraud", "flat", "phong", "fragments")


def _helper_kernels(work: str = "gouraud"):
    """The helper's share for a kind of work, in the order it is first called: a core
    render in one shading (the image stage and the lighting it needs), or rasterize()'s
    callers (the GL layer: fragments, then interpolate / scatter / RGBA8)."""
    from phong import _image, _resolve, lighting
    from phong.raster import _kernels

    if work == "phong":
        # shade_lanes alone first: lit_tiles' other callees are this process's (_own_share)
        return [lighting.shade_lanes, _image.lit_tiles]
    if work in ("gouraud", "flat"):
        # (mark_visible, needed only when vertices outnumber pixels, and image_tiles, only
        # for clipped tiles or a float image, compile here when needed; so does
        # scatter_rows: this process would otherwise wait for the helper's last kernel)
        return [lighting._shade_kernel, _image.packed_tiles]
    return [_kernels.resolve_tiles, lighting._shade_kernel, _resolve.interpolate_rows,
            _resolve.scatter_rows, _resolve.to_rgba8_flipped,
            _resolve.interpolate_position_normal, _resolve.gather_rows]


def _own_share(work: str) -> list:
    """(function, signature) pairs this process compiles first, while the helper compiles
    its first kernel. For Phong: lit_tiles' per-entry setup (_image_entry, with the
    argument types lit_tiles gives it), ~0.4 s here and 0.45-0.7 s of lit_tiles' compile
    in the helper, which starts on lit_tiles ~1.7 s later (after shade_lanes) and finds it
    cached. Of lit_tiles' callees this share balanced the two processes best (interleaved
    cold runs, medians: none 6.3 s, this 5.9, this + the weights' helpers 5.9, all 6.2)."""
    if work != "phong":
        return []
    from numba import typeof, types

    from phong import _image

    (T, V, stris, verts, sweight, sorig, _, items, *_) = (
        typeof(a) for a in _empty_args(_image.lit_tiles))
    return [(_image._image_entry, (items.dtype, T, V, stris, verts, sweight, sorig,
                                   types.float64[:, ::1], types.int64))]


def _cold(kernels) -> bool:
    """True when some kernel has no on-disk cache index yet."""
    for k in kernels:
        cache = getattr(k, "_cache", None)
        path = getattr(getattr(cache, "_cache_file", None), "_index_path", None)
        if path is None:
            return False  # caching unavailable: a helper could not share anything
        if not os.path.exists(path):
            return True
    return False


def start(work: str = "fragments") -> None:
    """Launch the helper process (once per process) for ``work`` (one of WORKS) if its
    kernels are not cached."""
    global _started, _reports, _stop
    if _started:
        return
    _started = True
    if os.environ.get("PHONG_WARMUP", "1") == "0" or os.environ.get(_CHILD):
        return
    from phong._threads import n_threads

    if n_threads() < 2:
        return
    try:
        kernels = _helper_kernels(work)
        if not _cold(kernels):
            return
        # fork when no other thread could hold a lock the child needs: the child starts
        # compiling at once, NumPy, Numba and phong imported and Numba's CPU target set up,
        # ~0.8 s sooner than a new interpreter would
        _reports, _stop = _fork(work) if _forkable() else _spawn(work)
        _pending.update(_name(k) for k in kernels)
    except Exception:  # pragma: no cover - warming up is an optimisation only
        _pending.clear()
        return
    for fn, sig in _own_share(work):
        fn.compile(sig)


def _forkable() -> bool:
    """True on Linux when no other Python thread runs: one could hold a lock the child
    needs (Numba's compiler lock, the import lock, logging's). Native threads (a BLAS
    pool, Mesa's) hold none of these. (macOS: system frameworks are not fork-safe.)"""
    return sys.platform.startswith("linux") and threading.active_count() == 1


def _fork(work: str):
    """The helper as a forked copy of this process: (its reports, a kill function)."""
    from numba.core.registry import cpu_target

    # set Numba's CPU target up here (~0.2 s), which this process needs anyway, so that
    # the child inherits it ready
    cpu_target.typing_context.refresh()
    cpu_target.target_context.refresh()
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:  # the helper: report on w, never return into the caller's code
        code = 1
        try:
            gc.disable()  # see main()
            os.close(r)
            os.environ[_CHILD] = "1"
            null = os.open(os.devnull, os.O_RDWR)
            for fd in (0, 1, 2):  # Numba's warnings are not the renderer's output
                os.dup2(null, fd)
            with os.fdopen(w, "w") as out:
                compile_helper_kernels(lambda k: _write_report(out, k), work)
            code = 0
        finally:
            os._exit(code)
    os.close(w)
    threading.Thread(target=os.waitpid, args=(pid, 0), name="phong-warmup-reaper",
                     daemon=True).start()
    return os.fdopen(r, "rb"), lambda: os.kill(pid, signal.SIGKILL)


def _spawn(work: str):
    """The helper as a new interpreter running :func:`main`: (its stdout, its kill)."""
    env = dict(os.environ, **{_CHILD: "1"})
    # this very phong package (and so the same cache entries), wherever it lives
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    code = (f"import sys; sys.path.insert(0, {root!r}); from phong._warmup import main; "
            f"main({work!r})")
    proc = subprocess.Popen([sys.executable, "-c", code], env=env, stdin=subprocess.DEVNULL,
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, close_fds=True)
    threading.Thread(target=proc.wait, name="phong-warmup-reaper", daemon=True).start()
    return proc.stdout, proc.kill


def wait_for(kernel) -> None:
    """Block until the helper has cached ``kernel`` if it is one of the helper's."""
    if not _pending:
        return
    name = _name(kernel)
    with _lock:
        while name in _pending:
            line, silent = b"", False
            try:
                ready, _, _ = select.select([_reports], [], [], _TIMEOUT)
                silent = not ready
                if ready:
                    line = _reports.readline()
            except (OSError, ValueError):  # pragma: no cover
                pass
            if not line:  # helper gone or silent: compile here instead
                _pending.clear()
                if silent:  # its pipe still open: alive (so not reaped), and stuck
                    try:
                        _stop()
                    except OSError:  # pragma: no cover
                        pass
                break
            _pending.discard(line.decode().strip())


def _ro(a: np.ndarray) -> np.ndarray:
    from phong._threads import ro

    return ro(a)


def _empty_args(kernel) -> tuple:
    """Empty inputs of exactly the types the render passes ``kernel``."""
    from phong import _image, _resolve, lighting
    from phong.raster import _kernels

    i64, i32, f32, f64, b1, u8 = np.int64, np.int32, np.float32, np.float64, np.bool_, np.uint8

    def e(*shape, dtype=f64):
        return np.empty(shape, dtype)

    def r(*shape, dtype=f64):
        return _ro(np.empty(shape, dtype))

    tris, verts = r(0, 3, dtype=i64), e(0, 6)
    # the visibility buffer as phong._image.draw passes it
    vis_args = (0, 0, tris, verts, r(0, 3), r(0, dtype=i64), r(1, dtype=i64), r(0, dtype=i32),
                r(4, dtype=i64), 32, 1, 1, 1, r(0, dtype=i32), 0, e(0, dtype=i64))
    outs = (r(4, dtype=f32), e(0, 4, dtype=f32), e(0, 0, dtype=np.uint32))  # RGBA8 packed
    mesh = (r(0, 3, dtype=i64), r(0, dtype=b1))
    lit = lighting.PIXEL_PRECISION  # lit_tiles' lighting tables
    if kernel is _image.lit_tiles:
        return (*vis_args, *mesh, r(0, 3, dtype=f32), r(0, 3, dtype=f32),
                r(0, lighting._LIGHT_COLS, dtype=lit), r(lighting._MAT_COLS, dtype=lit),
                r(lighting._MAT_COLS, dtype=lit), r(4, dtype=lit), r(4, dtype=b1), outs[0], None,
                outs[2])  # RGBA8 only
    if kernel is lighting.shade_lanes:  # as lit_tiles calls it
        table = r(0, lighting._LIGHT_COLS, dtype=lit)
        return (lighting.lane_buffer.py_func(table), np.uint64(0), table, r(4, dtype=lit),
                False, False)
    if kernel is _image.packed_tiles:
        return (*vis_args, i64(0), *mesh, r(0, 4, dtype=f32), r(4, dtype=b1), outs[0],
                outs[2], e(0, dtype=b1))
    if kernel is _kernels.resolve_tiles:
        return (0, 0, tris, verts, e(0, 3), e(0, dtype=i64), e(1, dtype=i64),
                e(0, dtype=i32), e(4, dtype=i64), 32, 1, 1, e(0, dtype=i32), 0.0, 1.0,
                e(0, dtype=i64), e(0, dtype=i64), e(0, dtype=i64), 0, e(0, dtype=i64),
                e(0, dtype=i64), e(0, 3, dtype=f32), e(0, dtype=f32))
    if kernel is lighting._shade_kernel:
        return (r(0, 3), r(0, 3), r(0, lighting._LIGHT_COLS), r(1, lighting._MAT_COLS),
                r(1, lighting._MAT_COLS), i64(0), r(0, dtype=b1), r(4), r(4, dtype=b1),
                e(3, 0, 4, dtype=f32), 0, 0)
    if kernel is _resolve.interpolate_rows:
        return (r(0, dtype=i64), r(0, 3, dtype=f32), r(0, 3, dtype=i64), r(0, 4, dtype=f32),
                e(0, 4, dtype=f32), r(0, dtype=i64), 0, 0)
    if kernel is _resolve.scatter_rows:
        return (r(0, dtype=i64), r(0, 4, dtype=f32), e(0, 4, dtype=f32), True, 0, 0)
    if kernel is _resolve.to_rgba8_flipped:
        return (r(0, 0, 4, dtype=f32), e(0, 0, 4, dtype=u8), 0, 0)
    if kernel is _resolve.interpolate_position_normal:
        return (r(0, dtype=i64), r(0, 3, dtype=f32), r(0, 3, dtype=i64), r(0, 3, dtype=f32),
                r(0, 3, dtype=f32), e(0, 3), e(0, 3), 0, 0)
    if kernel is _resolve.gather_rows:
        return (r(0, dtype=i64), r(0, 4, dtype=f32), e(0, 4, dtype=f32), 0, 0)
    raise ValueError(f"no empty inputs for {_name(kernel)}")


def compile_helper_kernels(report=lambda kernel: None, work: str = "fragments") -> None:
    """Compile (or load) the helper's kernels for ``work`` in order on empty inputs, calling
    report(kernel) after each."""
    for kernel in _helper_kernels(work):
        kernel(*_empty_args(kernel))
        report(kernel)


def _write_report(out, kernel) -> None:
    try:
        out.write(_name(kernel) + "\n")
        out.flush()
    except (OSError, ValueError):  # the renderer has exited: keep filling the cache
        pass


def main(work: str = "fragments") -> None:
    """The helper process (see :func:`start`)."""
    # Numba's compiler makes ~200k short-lived cyclic objects; in a process that exits
    # when done, collecting them (~5 % of its time, mostly generation 2) is wasted work
    gc.disable()
    compile_helper_kernels(lambda k: _write_report(sys.stdout, k), work)
