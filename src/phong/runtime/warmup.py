"""Cold-cache compilation on two cores: a helper process compiles half the kernels.

On a fresh install every kernel of the first render compiles (seconds of CPU each).
Numba compiles under one process-wide lock, so threads cannot share that work, but a
second process can. :func:`start` (called by ``Renderer.render()``, ``rasterize()`` and
the GL layer's opaque flush, ``renderer.prepare_winners()``)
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

What the helper compiles is declared by the stages, not here: each kernel's example
arguments beside the kernel (:func:`example`), each kind of work's share where the
kernels of that work come together (:func:`share`, in :mod:`phong.pipeline.renderer`).
This module imports no stage; the helper imports the declaring modules by name.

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
import warnings

import numpy as np

from phong.runtime import threads

__all__ = ["start", "wait_for", "ready", "compile_helper_kernels", "example", "example_args",
           "example_types", "share",
           "empty", "lighting_general", "lighting_flags", "front_wide"]

_started = False
# the helper's reports (one kernel name a line), unbuffered: wait_for selects on the pipe
# before each readline, and a buffered reader would hold later lines where select cannot
# see them (a wait for a kernel reported, then stuck until the helper's next report)
_reports = None
_stop = None  # kills the helper
_CHILD = "_PHONG_WARMUP_CHILD"  # set in the helper
_GENERAL_ENV = "_PHONG_WARMUP_GENERAL"  # "1": a spawned helper's start(general=True)
_general = False  # the lighting kernels' examples take their general specialization
_MODEL_ENV = "_PHONG_WARMUP_MODEL"  # "1": a spawned helper's start(model=True)
_model = False  # the per-pixel lighting kernels' examples take a light model's flags
_WIDE_ENV = "_PHONG_WARMUP_WIDE"  # "1": a spawned helper's start(wide=True)
_wide = False  # the tile kernels' examples take their wide specialization
_pending: set[str] = set()  # helper kernels not reported compiled yet
_lock = threading.Lock()
_TIMEOUT = 60.0  # seconds without news from the helper before compiling here
# this process's garbage collector thresholds while the helper runs (see _pause_gc)
_GC_COLD = (10_000, 50, 100_000)


def _name(kernel) -> str:
    f = getattr(kernel, "py_func", kernel)
    return f"{getattr(f, '__module__', '')}.{getattr(f, '__name__', '')}"


# (*_forward: a Gouraud or flat RGBA8 image drawn forward-shaded, phong.pipeline.resolve.forward;
# winners: an opaque GL draw's colours from the visibility buffer, phong.pipeline.resolve.winners)
WORKS = ("gouraud", "flat", "phong", "fragments", "gouraud_forward", "flat_forward", "winners")

_examples: dict[str, tuple] = {}  # kernel name -> (kernel, example-arguments factory)
# work -> (declaring module, [kernels], own-share factory, helper's first-share factory)
_shares: dict[str, tuple] = {}
_later: set[str] = set()  # kernels no first image waits for (share's later)


def example(kernel, make_args):
    """Declare ``kernel``'s example arguments: make_args() gives empty inputs of exactly the
    types its callers pass (read-only ones through ``threads.ro``), so that compiling it on
    them compiles the very specialization a render uses. Returns the kernel."""
    _examples[_name(kernel)] = (kernel, make_args)
    return kernel


def lighting_general():
    """The lighting kernels' ``general`` argument in their examples: None (the plain
    specialization a common first frame uses), or True when :func:`start` was told the
    first frame is not plain."""
    return True if _general else None


def lighting_flags():
    """The per-pixel lighting kernels' ``flags`` argument in their examples: None (GL's
    default light model, phong.pipeline.light.lanes.model), or read-only (4,) bool flags
    when :func:`start` was told the first frame's light model is another."""
    return empty(4, dtype=np.bool_) if _model else None


def front_wide():
    """The tile kernels' ``wide`` argument in their examples (raster.core.Binned.wide):
    None (the narrow specialization: nothing clipped, every box narrower than SMALL
    pixels), or True when :func:`start` was told the first frame is likely not so."""
    return True if _wide else None


def example_args(kernel) -> tuple:
    """The example arguments declared for ``kernel`` (see :func:`example`)."""
    try:
        return _examples[_name(kernel)][1]()
    except KeyError:
        raise ValueError(f"no example arguments are declared for {_name(kernel)}") from None


def example_types(kernel) -> tuple:
    """The Numba types of ``kernel``'s example arguments: the signature a share's
    (function, signature) pair compiles it with, as a render calls it."""
    from numba import typeof

    return tuple(typeof(a) for a in example_args(kernel))


def share(work: str, module: str, kernels, own=None, later=(), first=None) -> None:
    """Declare the helper's share of ``work`` (one of WORKS): ``kernels`` in the order the
    render first calls them, by the module ``module`` that imports them all (the helper of
    a new interpreter imports it by name); own(): (function, signature) pairs this process
    compiles first, meanwhile (see _own_share); ``later``: kernels the first image does
    not wait for (the render asks :func:`ready`), compiled after the others at the lowest
    priority, so that they take no CPU the first image could use; first(): (function,
    signature) pairs the helper compiles before its kernels, for a kernel of this
    process's share to find in the cache (see _first_share)."""
    if work not in WORKS:
        raise ValueError(f"work must be one of {', '.join(WORKS)}; got {work!r}")
    _shares[work] = (module, list(kernels) + list(later), own, first)
    _later.update(_name(k) for k in later)


def empty(*shape, dtype=np.float64, readonly: bool = True) -> np.ndarray:
    """An empty example array (read-only unless said otherwise, as kernels' inputs are)."""
    a = np.empty(shape, dtype)
    if readonly:
        a.flags.writeable = False
    return a


def _helper_kernels(work: str = "gouraud"):
    """The helper's share for a kind of work, in the order it is first called (declared
    with :func:`share`; empty when nothing declared it)."""
    return list(_shares[work][1]) if work in _shares else []


def _own_share(work: str) -> list:
    """(function, signature) pairs this process compiles first, while the helper compiles
    its first kernel (declared with the work's share)."""
    own = _shares[work][2] if work in _shares else None
    return [] if own is None else list(own())


def _first_share(work: str) -> list:
    """(function, signature) pairs the helper compiles before its kernels: callees of a
    kernel of this process's share, which that kernel then loads from the cache (declared
    with the work's share)."""
    first = _shares[work][3] if work in _shares else None
    return [] if first is None else list(first())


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


def start(work: str = "fragments", general=None, wide=None, model=None) -> None:
    """Launch the helper process (once per process) for ``work`` (one of WORKS) if its
    kernels are not cached. general(): called only then, True when the first frame is
    not plain (a spot cone, a fractional shininess: phong.pipeline.light.lanes.plain),
    so that the helper compiles the lighting kernels' general specialization (see
    :func:`lighting_general`). wide(): likewise, True when the first frame likely has a
    clipped triangle or a box SMALL pixels wide (the tile kernels' wide specialization,
    :func:`front_wide`); without it, the narrow one is expected. model(): likewise, True
    when the first frame's light model is not GL's default (:func:`lighting_flags`)."""
    global _started, _reports, _stop, _general, _wide, _model
    if _started:
        return
    _started = True
    if os.environ.get("PHONG_WARMUP", "1") == "0" or os.environ.get(_CHILD):
        return
    if threads.n_threads() < 2:
        return
    try:
        kernels = _helper_kernels(work)
        if not kernels or not _cold(kernels):
            return
        _general = bool(general is not None and general())
        _wide = bool(wide is not None and wide())
        _model = bool(model is not None and model())
        # fork when no other thread could hold a lock the child needs: the child starts
        # compiling at once, NumPy, Numba and phong imported and Numba's CPU target set up,
        # sooner than a new interpreter would (PERFORMANCE.md, warmup)
        _pause_gc()  # (before the reaper thread can start)
        _reports, _stop = _fork(work) if _forkable() else _spawn(work)
        _pending.update(_name(k) for k in kernels)
    except Exception:  # pragma: no cover - warming up is an optimisation only
        _pending.clear()
        _general = _wide = _model = False
        _restore_gc()
        return
    try:  # this process's share matches the helper's (then examples are plain again here)
        own = _own_share(work)
    finally:
        _general = _wide = _model = False
    for fn, sig in own:
        fn.compile(sig)


def _forkable() -> bool:
    """True on Linux when no other Python thread runs but phong's idle workers (which
    hold no lock: threads.idle_workers): another could hold a lock the child needs
    (Numba's compiler lock, the import lock, logging's). Native threads (a BLAS pool,
    Mesa's) hold none of these. (macOS: system frameworks are not fork-safe.) Building a
    large mesh starts the workers, so without them a first render would rarely fork."""
    if not sys.platform.startswith("linux"):
        return False
    idle = threads.idle_workers()
    if idle is None:
        return False
    me = threading.current_thread()
    return all(t is me or any(t is w for w in idle) for t in threading.enumerate())


def _fork(work: str):
    """The helper as a forked copy of this process: (its reports, a kill function)."""
    from numba.core.registry import cpu_target

    # set Numba's CPU target up here, which this process needs anyway, so that
    # the child inherits it ready
    cpu_target.typing_context.refresh()
    cpu_target.target_context.refresh()
    r, w = os.pipe()
    with warnings.catch_warnings():  # Python >= 3.12 warns of any other thread: see _forkable
        warnings.simplefilter("ignore", DeprecationWarning)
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
    threading.Thread(target=_reap, args=(lambda: os.waitpid(pid, 0),), name="phong-warmup-reaper",
                     daemon=True).start()
    return _report_reader(r), lambda: os.kill(pid, signal.SIGKILL)


_gc_saved = None  # the thresholds _pause_gc replaced


def _pause_gc() -> None:
    """While the helper runs (a cold cache), collect this process's garbage less often:
    Numba's compiler makes ~200k cyclic objects a kernel, and the collections of the
    oldest generation, each traversing every long-lived object, took ~10 % of the compile
    CPU (PERFORMANCE.md, cold8). Young garbage is still collected; _reap restores the
    thresholds when the helper exits."""
    global _gc_saved
    if _gc_saved is None:
        _gc_saved = gc.get_threshold()
        gc.set_threshold(*_cold_thresholds(_gc_saved))


def _restore_gc() -> None:
    """The thresholds _pause_gc replaced, unless something has set others since."""
    global _gc_saved
    saved, _gc_saved = _gc_saved, None
    if saved is not None and gc.get_threshold() == _cold_thresholds(saved):
        gc.set_threshold(*saved)


def _cold_thresholds(saved) -> tuple:
    return tuple(max(a, b) for a, b in zip(_GC_COLD, saved, strict=False))


def _reap(wait) -> None:
    """The reaper thread: wait() for the helper's exit, then restore the thresholds."""
    try:
        wait()
    finally:
        _restore_gc()


def _report_reader(fd: int):
    """The helper's reports pipe (read end fd) as wait_for reads it: unbuffered (above)."""
    return os.fdopen(fd, "rb", buffering=0)


def _spawn(work: str):
    """The helper as a new interpreter running :func:`main`: (its stdout, its kill)."""
    env = dict(os.environ, **{_CHILD: "1", _GENERAL_ENV: "1" if _general else "0",
                              _MODEL_ENV: "1" if _model else "0",
                              _WIDE_ENV: "1" if _wide else "0"})
    # this very phong package (and so the same cache entries), wherever it lives
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    code = (f"import sys; sys.path.insert(0, {root!r}); from phong.runtime.warmup import main; "
            f"main({work!r}, {_shares[work][0]!r})")
    proc = subprocess.Popen([sys.executable, "-c", code], env=env, stdin=subprocess.DEVNULL,
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, close_fds=True,
                            bufsize=0)  # unbuffered, as _report_reader
    threading.Thread(target=_reap, args=(proc.wait,), name="phong-warmup-reaper",
                     daemon=True).start()
    return proc.stdout, proc.kill


def wait_for(kernel=None) -> None:
    """Block until the helper has cached ``kernel`` if it is one of the helper's (None:
    every kernel of its share, those it compiles after the first image included)."""
    if not _pending:
        return
    name = None if kernel is None else _name(kernel)
    with _lock:
        while name in _pending if name is not None else _pending:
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


def ready(kernel) -> bool:
    """False while the helper has not yet cached ``kernel`` (one of its share), reading
    the reports that have come in without waiting: a caller with another way to do the
    work does it that way meanwhile (a cold Phong image: the two passes, until lit_bands)."""
    if not _pending:
        return True
    name = _name(kernel)
    with _lock:
        while name in _pending:
            try:
                ready_, _, _ = select.select([_reports], [], [], 0)
                if not ready_:
                    return False
                line = _reports.readline()
            except (OSError, ValueError):  # pragma: no cover
                line = b""
            if not line:  # helper gone: compile here when needed
                _pending.clear()
                break
            _pending.discard(line.decode().strip())
    return True


def compile_helper_kernels(report=lambda kernel: None, work: str = "fragments") -> None:
    """Compile (or load) the helper's kernels for ``work`` in order on empty inputs, calling
    report(kernel) after each (the work's first share before them, unreported)."""
    for fn, sig in _first_share(work):
        fn.compile(sig)
    niced = False
    for kernel in _helper_kernels(work):
        if not niced and _name(kernel) in _later and os.environ.get(_CHILD):
            os.nice(19)  # (the helper only: the renderer's first image goes on meanwhile)
            niced = True
        kernel(*example_args(kernel))
        report(kernel)


threads.before_run(wait_for)  # cold cache: the helper process may be compiling it


def _write_report(out, kernel) -> None:
    try:
        out.write(_name(kernel) + "\n")
        out.flush()
    except (OSError, ValueError):  # the renderer has exited: keep filling the cache
        pass


def main(work: str = "fragments", module: str = "phong.pipeline.renderer") -> None:
    """The helper process (see :func:`start`): imports ``module``, which declares the share."""
    import importlib

    # Numba's compiler makes ~200k short-lived cyclic objects; in a process that exits
    # when done, collecting them (mostly generation 2) is wasted work
    gc.disable()
    global _general, _wide, _model
    _general = os.environ.get(_GENERAL_ENV) == "1"
    _model = os.environ.get(_MODEL_ENV) == "1"
    _wide = os.environ.get(_WIDE_ENV) == "1"
    importlib.import_module(module)
    compile_helper_kernels(lambda k: _write_report(sys.stdout, k), work)
