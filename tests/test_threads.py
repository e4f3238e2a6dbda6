"""phong._threads: the worker pool every parallel stage runs on."""

from __future__ import annotations

import threading

import numpy as np
import pytest

from phong.runtime.threads import interleave, ranges, run_parts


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
