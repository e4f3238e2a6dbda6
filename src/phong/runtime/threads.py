"""A small pool of Python threads running nogil Numba kernels on disjoint shares of work.

Numba's parallel=True (prange) would do the same job, but each parfor kernel costs
seconds of extra compile time on a cold cache and the OpenMP layer stalls between
back-to-back regions on some VMs; serial nogil kernels on threads avoid both.
"""

from __future__ import annotations

import os
import threading
from collections.abc import Callable, Sequence

import numpy as np

__all__ = ["n_threads", "run_parts", "run_shared", "ranges", "shares", "interleave", "ro",
           "fill", "before_run", "idle_workers"]

_FILL_MIN = 1 << 21  # bytes below which one thread fills


class _Worker:
    """A persistent thread that runs one task at a time, handed over through two locks: a
    round trip costs less than a ThreadPoolExecutor's (Future, queue and semaphore per
    task; PERFORMANCE.md, threads)."""

    def __init__(self) -> None:
        self._go = threading.Lock()
        self._go.acquire()
        self._done = threading.Lock()
        self._done.acquire()
        self._task: tuple | None = None
        self._error: BaseException | None = None
        self.thread = threading.Thread(target=self._loop, name="phong-worker", daemon=True)
        self.thread.start()

    def _loop(self) -> None:
        while True:
            self._go.acquire()
            kernel, args = self._task
            try:
                kernel(*args)
            except BaseException as e:  # handed to the caller by join()
                self._error = e
            finally:
                # the task's arrays are not kept alive (until the next task) by this frame
                self._task = kernel = args = None
                self._done.release()

    def start(self, kernel: Callable, args: tuple) -> None:
        self._task = (kernel, args)
        self._go.release()

    def join(self) -> BaseException | None:
        self._done.acquire()
        error, self._error = self._error, None
        return error


class _Pool:
    """Workers for run_parts, used by one caller at a time (a second concurrent caller
    runs its parts itself); made again in a forked child, where the threads are gone."""

    def __init__(self) -> None:
        self.pid = os.getpid()
        self.busy = threading.Lock()
        self.workers: list[_Worker] = []

    def run(self, kernel: Callable, parts: Sequence[tuple], first: Callable | None = None) -> bool:
        if not self.busy.acquire(blocking=False):
            return False
        try:
            while len(self.workers) < len(parts) - 1:
                self.workers.append(_Worker())
            used = self.workers[:len(parts) - 1]
            for w, p in zip(used, parts[1:], strict=True):
                w.start(kernel, p)
            try:
                if first is not None:
                    first()
                kernel(*parts[0])
            finally:
                errors = [w.join() for w in used]
            for e in errors:
                if e is not None:
                    raise e
        finally:
            self.busy.release()
        return True


_POOL: _Pool | None = None


def idle_workers() -> list[threading.Thread] | None:
    """This process's worker threads if none is running a task, else None.

    An idle worker waits for its next task and holds no lock another thread could need
    (a run joins all its workers before it ends), so phong.runtime.warmup may fork beside
    it: the child has no worker threads and makes its own pool if it ever needs one."""
    pool = _POOL
    if pool is None or pool.pid != os.getpid():
        return []
    if pool.busy.locked():
        return None
    return [w.thread for w in pool.workers]


def ro(a: np.ndarray) -> np.ndarray:
    """A read-only view of a (no copy), for kernel inputs.

    Numba specializes a kernel on each argument's writeable flag, and every
    specialization costs its full compile time on a cold cache. Callers pass
    their inputs through ro() so that a kernel compiles once, whether an input
    came from a read-only Mesh array or from a fresh buffer. An array already
    read-only is returned itself (no view made per frame).
    """
    if not a.flags.writeable:
        return a
    v = a.view()
    v.flags.writeable = False
    return v


def n_threads() -> int:
    """Worker count: $PHONG_THREADS, else the CPUs this process may run on."""
    env = os.environ.get("PHONG_THREADS")
    if env:
        return max(1, int(env))
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not Linux
        return max(1, os.cpu_count() or 1)


_BEFORE_RUN: list[Callable] = []


def before_run(hook: Callable) -> None:
    """Call hook(kernel) before every run_parts(kernel, ...): phong.runtime.warmup waits
    there for a kernel its helper process may be compiling."""
    _BEFORE_RUN.append(hook)


def run_parts(kernel: Callable, parts: Sequence[tuple], first: Callable | None = None) -> None:
    """kernel(*p) for every p in parts, concurrently; the calling thread takes parts[0]
    (after calling ``first()``, if given, while the other threads already run theirs)."""
    global _POOL
    for hook in _BEFORE_RUN:
        hook(kernel)
    if len(parts) == 1:
        if first is not None:
            first()
        kernel(*parts[0])
        return
    if _POOL is None or _POOL.pid != os.getpid():
        _POOL = _Pool()
    if not _POOL.run(kernel, parts, first):  # another thread is using the workers
        if first is not None:
            first()
        for p in parts:
            kernel(*p)


def run_shared(kernel: Callable, args: tuple, threads: int,
               first: Callable | None = None) -> None:
    """kernel(*args) on ``threads`` threads at once, for a kernel whose calls share their
    work through a counter in args (jit.fetch_add): each takes the next items until none
    are left, so the threads finish together however the machine schedules them (a
    static split waits for the slowest). ``first()``: work of the calling thread's own,
    done before it joins in (the others start meanwhile)."""
    run_parts(kernel, [args] * max(1, threads), first)


def ranges(n: int, parts: int) -> list[tuple[int, int]]:
    """Split 0..n-1 into at most parts contiguous (start, stop) ranges."""
    parts = max(1, min(parts, n))
    bounds = [n * k // parts for k in range(parts + 1)]  # (not np.linspace: its overhead per call)
    return list(zip(bounds[:-1], bounds[1:], strict=True))


def shares(n: int, min_work: int, work: int | None = None) -> list[tuple[int, int]]:
    """0..n-1 as a contiguous range per thread, or as one range when the work (n unless
    given) is below min_work, where one thread is faster than waking the others."""
    return ranges(n, n_threads() if (n if work is None else work) >= min_work else 1)


def interleave(items: np.ndarray, parts: int) -> list[np.ndarray]:
    """items[r::parts] for each r: neighbouring tiles carry similar work, so striding
    balances the threads without measuring anything."""
    parts = max(1, min(parts, len(items)))
    return [np.ascontiguousarray(items[r::parts]) for r in range(parts)]


def _fill_part(buf: np.ndarray, value) -> None:
    buf.fill(value)


def fill(buf: np.ndarray, value) -> None:
    """buf.fill(value), split by rows over the threads for large buffers (NumPy releases
    the GIL while filling), so a full-frame clear runs on every core."""
    parts = n_threads() if buf.nbytes >= _FILL_MIN and buf.ndim >= 1 else 1
    run_parts(_fill_part, [(buf[a:b], value) for a, b in ranges(buf.shape[0], parts)]
              if buf.shape[0] else [(buf, value)])
