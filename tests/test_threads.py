"""phong._threads: the worker pool every parallel stage runs on."""

from __future__ import annotations

import threading
import time

import numpy as np
import pytest
from numba import njit

from phong.runtime.jit import fetch_add
from phong.runtime.threads import interleave, ranges, run_parts, run_shared


def _fill(out, value, start, stop):
    out[start:stop] = value


def test_every_part_runs_once():
    out = np.zeros(1000, np.int64)
    parts = [(out, k + 1, a, b) for k, (a, b) in enumerate(ranges(1000, 4))]
    run_parts(_fill, parts)
    np.testing.assert_array_equal(out, np.repeat([1, 2, 3, 4], 250))


def _fail_on(bad, seen, k):
    seen.append(k)
    if k == bad:
        raise ValueError(f"part {k}")


@pytest.mark.parametrize("bad", [0, 1, 2])
def test_an_error_in_any_part_reaches_the_caller_and_the_pool_still_works(bad):
    seen: list[int] = []
    with pytest.raises(ValueError, match=f"part {bad}"):
        run_parts(_fail_on, [(bad, seen, k) for k in range(3)])
    assert sorted(seen) == [0, 1, 2]  # the other parts still ran to the end
    test_every_part_runs_once()


def test_concurrent_callers_each_get_all_their_parts():
    outs = [np.zeros(600, np.int64) for _ in range(4)]
    barrier = threading.Barrier(len(outs))

    def caller(i):
        barrier.wait()
        for _ in range(50):
            run_parts(_fill, [(outs[i], i + 1, a, b) for a, b in ranges(600, 2)])

    threads = [threading.Thread(target=caller, args=(i,)) for i in range(len(outs))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for i, out in enumerate(outs):
        assert (out == i + 1).all()


def test_ranges_and_interleave_cover_everything_once():
    for n, k in [(0, 2), (1, 3), (10, 3), (1001, 7)]:
        r = ranges(n, k)
        assert r[0][0] == 0 and r[-1][1] == n
        assert all(a <= b for a, b in r) and all(r[i][1] == r[i + 1][0] for i in range(len(r) - 1))
    items = np.arange(11)
    parts = interleave(items, 3)
    np.testing.assert_array_equal(np.sort(np.concatenate(parts)), items)


@njit(nogil=True, cache=True)
def _take_all(counter, done, step):
    """Count items step at a time from the shared counter until none are left."""
    n = done.shape[0]
    q = fetch_add(counter, step)
    while q < n:
        for i in range(q, min(q + step, n)):
            done[i] += 1
        q = fetch_add(counter, step)


@pytest.mark.parametrize("step", [1, 7])
def test_run_shared_hands_every_item_to_exactly_one_thread(step):
    """fetch_add is atomic: with two threads taking items 1 or 7 at a time from one
    counter, every item is taken once; ``first`` runs on the calling thread before it
    joins in, and the other thread takes items meanwhile."""
    done = np.zeros(200_000, np.int64)
    counter = np.zeros(1, np.int64)
    ran = []

    def first():  # wait (up to 10 s) for the worker to take items meanwhile
        t0 = time.monotonic()
        while counter[0] == 0 and time.monotonic() - t0 < 10.0:
            time.sleep(0.001)
        ran.append((threading.get_ident(), int(counter[0])))

    _take_all(np.zeros(1, np.int64), np.zeros(1, np.int64), step)  # compiled before
    run_shared(_take_all, (counter, done, step), 2, first)
    np.testing.assert_array_equal(done, 1)
    assert counter[0] >= done.shape[0]
    (ident, taken_meanwhile), = ran
    assert ident == threading.get_ident()
    assert taken_meanwhile > 0


def test_run_shared_on_one_thread_runs_first_then_the_kernel():
    done = np.zeros(100, np.int64)
    order = []
    run_shared(lambda c, d: (order.append("kernel"), d.__iadd__(1)), (np.zeros(1), done), 1,
               lambda: order.append("first"))
    assert order == ["first", "kernel"]
    np.testing.assert_array_equal(done, 1)


def test_workers_keep_no_reference_to_the_arrays_of_a_finished_run():
    """A worker's last task is not kept alive until its next one: the arrays a run was
    given are freed when the caller drops them (a renderer's frame-sized inputs would
    otherwise live on beside the next frame's: docs/PERFORMANCE.md, rss1m)."""
    import gc
    import weakref

    outs = [np.zeros(100, np.int64) for _ in range(4)]
    refs = [weakref.ref(o) for o in outs]
    run_parts(_fill, [(o, 1, 0, 100) for o in outs])
    assert all(int(o.sum()) == 100 for o in outs)
    del outs
    gc.collect()
    assert [r() is None for r in refs] == [True] * 4
