"""The cold-cache helper compiles exactly the kernel specializations a render uses."""

import os
import subprocess
import sys

import numpy as np
import pytest

from phong.lighting import Light, Material
from phong.mesh import uv_sphere_with_triangles
from phong.pipeline import Camera, Renderer
from phong.pipeline.light import lanes as lighting
from phong.pipeline.raster import RasterTarget, rasterize
from phong.pipeline.resolve import image as _image
from phong.runtime import warmup as _warmup


def _render(work):
    # 500 triangles at 32x24: fewer covered pixels than 4 vertices each, so Gouraud finds
    # the vertices of triangles that won a pixel (mark_visible); at 96x96 it lights those
    # of every drawn triangle (mark_drawn). Forward-shaded (*_forward): an RGBA8 image
    # with back faces culled; the two-pass works: without culling.
    shading, _, forward = work.partition("_")
    if shading == "phong":  # a helper an earlier test started may still be compiling its
        _warmup.wait_for(_image.lit_bands)  # last kernel: until then Phong takes two passes
    cam = Camera.look_at((0, 0, 3.2), (0, 0, 0), fovy=40, near=1, far=10)
    for w, h in ((32, 24), (96, 96)):
        frame = Renderer(w, h).render(uv_sphere_with_triangles(500), [Light.point((2, 2, 2))],
                                      Material(), camera=cam, shading=shading, terms=False,
                                      cull="back" if forward or shading == "phong" else "none")
        assert frame.rgba8.shape == (h, w, 4)
        assert frame.color.shape == (h, w, 4)
    if shading == "phong":  # and an RGBA8 image of the two passes: a cold first image's
        frame = Renderer(w, h).render(uv_sphere_with_triangles(500), [Light.point((2, 2, 2))],
                                      Material(), camera=cam, shading=shading, cull="back")
        assert frame.depth.shape == (h, w) and frame.rgba8.shape == (h, w, 4)


@pytest.mark.parametrize("work", ["gouraud", "flat", "phong", "gouraud_forward", "flat_forward"])
def test_helper_kernels_match_the_render_specializations(work):
    _render(work)
    if work.endswith("_forward"):  # this process's share (forward_tiles): the render's
        for fn, sig in _warmup._own_share(work):
            assert sig in fn.signatures, (fn, sig, fn.signatures)
    # the kernels the render calls (shade_lanes, which lit_tiles calls, is loaded with it
    # from the cache: test_phong_shares_are_what_lit_tiles_calls checks its signature)
    kernels = [k for k in _warmup._helper_kernels(work) if k is not lighting.shade_lanes]
    before = [len(k.signatures) for k in kernels]
    assert all(before), [k.py_func.__name__ for k, n in zip(kernels, before, strict=True) if not n]
    _warmup.compile_helper_kernels(work=work)  # must find every signature already compiled
    assert [len(k.signatures) for k in kernels] == before


def test_fragment_kernels_match_what_the_resolve_uses():
    """rasterize() and a Frame's terms / fragments use the "fragments" share."""
    from phong.pipeline.resolve import fragments as _resolve

    frags = rasterize(RasterTarget(8, 8), np.array([[-1, -1, 0, 1], [1, -1, 0, 1], [0, 1, 0, 1.0]]),
                      np.array([[0, 1, 2]]))
    assert len(frags) > 0
    r = Renderer(32, 24)
    cam = Camera.look_at((0, 0, 3.2), (0, 0, 0), fovy=40, near=1, far=10)
    for shading in ("gouraud", "phong", "flat"):
        frame = r.render(uv_sphere_with_triangles(500), [Light.point((2, 2, 2))], Material(),
                         camera=cam, shading=shading, cull="back")
        assert frame.terms["diffuse"].shape == (24, 32, 4) and frame.triangle.max() >= 0
    _resolve.rgba8(np.zeros((2, 2, 4), np.float32))
    kernels = _warmup._helper_kernels("fragments")
    before = [len(k.signatures) for k in kernels]
    assert all(before), [k.py_func.__name__ for k, n in zip(kernels, before, strict=True) if not n]
    _warmup.compile_helper_kernels(work="fragments")
    assert [len(k.signatures) for k in kernels] == before


_SHARES_RUN = """
from numba.core import event
import phong.pipeline.renderer  # declares the shares
from phong.runtime import warmup as _warmup
compiled = []

class Compiles(event.Listener):
    def on_start(self, ev):
        f = ev.data["dispatcher"].py_func
        compiled.append(f"{f.__module__}.{f.__name__}")

    def on_end(self, ev):
        pass

event.register("numba:compile", Compiles())
own = _warmup._own_share("phong")
assert own
for fn, sig in own:  # this process's share
    fn.compile(sig)
shade, lit, bands = _warmup._helper_kernels("phong")
shade(*_warmup.example_args(shade))  # the helper's first kernel
shares = {n for n in compiled if n.startswith("phong.")}
del compiled[:]
lit(*_warmup.example_args(lit))
again = shares & set(compiled)
assert not again and "phong.pipeline.resolve.image.lit_tiles" in compiled, (again, compiled)
del compiled[:]
bands(*_warmup.example_args(bands))  # its last: raster_tiles and lit_tiles as compiled
assert [n for n in compiled if n.startswith("phong.")] == ["phong.pipeline.resolve.image.lit_bands"], compiled
print("ok")
"""


def test_phong_shares_are_what_lit_tiles_calls(tmp_path):
    """A cold Phong image: with this process's share and the helper's shade_lanes in the
    cache, lit_tiles compiles none of their functions again (the share's signatures are
    the ones lit_tiles uses), and lit_bands, the helper's last, neither raster_tiles (this
    process's) nor lit_tiles."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path), PHONG_WARMUP="0")
    _python(_SHARES_RUN, env=env)


def test_wait_for_without_helper_returns():
    _warmup.wait_for(_warmup._helper_kernels()[0])
    _warmup.wait_for(np.sum)  # not a kernel at all


def _python(code: str, *args: str, env: dict | None = None) -> None:
    """Run code in a fresh interpreter; it must print "ok"."""
    p = subprocess.run([sys.executable, "-c", code, *args], env=env, capture_output=True,
                       text=True, timeout=300)
    assert p.returncode == 0 and p.stdout.strip() == "ok", p.stderr[-3000:]


_HELPER_RUN = """
import sys
import phong.pipeline.renderer  # declares the shares
from phong.pipeline.light import lanes as lighting
from phong.runtime import warmup as _warmup
if sys.argv[1] == "spawn":
    _warmup._forkable = lambda: False
import gc, threading
before = gc.get_threshold()
_warmup.start("gouraud")
assert _warmup._reports is not None, "no helper was started on an empty cache"
assert gc.get_threshold() == (10_000, 50, 100_000), gc.get_threshold()  # while it runs
from phong.pipeline.resolve import image
for kernel in (lighting._shade_kernel, image.packed_tiles):  # the helper's share, in order
    _warmup.wait_for(kernel)
    # the helper compiled it into the shared cache: this process did not
    assert kernel.signatures == [], kernel.signatures
    assert not _warmup._cold([kernel]), "no cache index was written"
reaper, = [t for t in threading.enumerate() if t.name == "phong-warmup-reaper"]
reaper.join(120)  # the helper exits after its last kernel: the thresholds are restored
assert not reaper.is_alive() and gc.get_threshold() == before, gc.get_threshold()
print("ok")
"""


@pytest.mark.parametrize("how", ["fork", "spawn"])
def test_the_helper_process_compiles_into_the_shared_cache(how, tmp_path):
    """On an empty cache start() launches the helper (forked, or a new interpreter when
    this process has threads); wait_for() returns when it has cached the kernel. While
    the helper runs, this process collects garbage less often (warmup._pause_gc)."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path), PHONG_THREADS="2")  # any CPU count
    env.pop("PHONG_WARMUP", None)
    _python(_HELPER_RUN, how, env=env)


def test_only_a_single_threaded_process_forks():
    _python("""
import threading
from phong.runtime import warmup as _warmup
assert _warmup._forkable()
go = threading.Event()
t = threading.Thread(target=go.wait)
t.start()
assert not _warmup._forkable()
go.set()
t.join()
assert _warmup._forkable()
print("ok")
""")


def test_a_process_whose_only_other_threads_are_idle_phong_workers_forks():
    """Building a large mesh starts phong's workers before the first render: idle, they
    hold no lock, so the helper is still forked (not a new interpreter, which starts
    compiling ~0.5 s later); never while a worker runs a task."""
    _python("""
import threading
import numpy as np
from numba import njit
from phong.runtime import threads, warmup as _warmup
@njit(nogil=True)
def k(a, i):
    a[i] += 1.0
a = np.zeros(2)
threads.run_parts(k, [(a, 0), (a, 1)])
assert a.tolist() == [1.0, 1.0]
assert threading.active_count() == 2 and threads.idle_workers(), threading.enumerate()
assert _warmup._forkable()
seen = []
def during():
    seen.append(_warmup._forkable())
threads.run_parts(k, [(a, 0), (a, 1)], first=during)  # the worker runs its part meanwhile
assert seen == [False], seen
assert _warmup._forkable()
go = threading.Event()
t = threading.Thread(target=go.wait)
t.start()
assert not _warmup._forkable()  # any other thread: no fork
go.set()
t.join()
print("ok")
""")


def test_a_silent_helper_is_given_up_and_killed(monkeypatch):
    """wait_for() stops waiting after _TIMEOUT without news, kills the helper, and leaves
    the kernel to be compiled here; a helper that exits (EOF) is not killed."""
    for silent in (True, False):
        r, w = os.pipe()
        killed = []
        monkeypatch.setattr(_warmup, "_TIMEOUT", 0.2)
        monkeypatch.setattr(_warmup, "_reports", os.fdopen(r, "rb"))
        monkeypatch.setattr(_warmup, "_stop", lambda killed=killed: killed.append(True))
        _warmup._pending.update({_warmup._name(lighting._shade_kernel), "phong.x.y"})
        if not silent:
            os.close(w)  # the helper exited
        _warmup.wait_for(lighting._shade_kernel)
        assert not _warmup._pending
        assert killed == ([True] if silent else [])
        if silent:
            os.close(w)
        _warmup._reports.close()


def test_reports_that_arrive_together_are_each_seen(monkeypatch):
    """Two reports in the pipe at once (the helper ran ahead): waiting for the first, then
    the second, returns at once for both; a buffered reader would hold the second line
    where select() cannot see it and wait for the helper's next report (or time out)."""
    r, w = os.pipe()
    killed = []
    monkeypatch.setattr(_warmup, "_TIMEOUT", 5.0)
    monkeypatch.setattr(_warmup, "_stop", lambda: killed.append(True))
    first, second = lighting._shade_kernel, _image.packed_tiles
    try:
        monkeypatch.setattr(_warmup, "_reports", _warmup._report_reader(r))
        _warmup._pending.update({_warmup._name(first), _warmup._name(second)})
        os.write(w, (_warmup._name(first) + "\n" + _warmup._name(second) + "\n").encode())
        _warmup.wait_for(first)
        _warmup.wait_for(second)
        # a wait that did not see the second line would have timed out and killed the helper
        assert not _warmup._pending and not killed
    finally:
        _warmup._pending.clear()
        os.close(w)
        _warmup._reports.close()


_ONCE_RUN = """
import collections
from numba.core import event
counts = collections.Counter()

class Compiles(event.Listener):
    def on_start(self, ev):
        f = ev.data["dispatcher"].py_func
        counts[f"{f.__module__}.{f.__qualname__}"] += 1

    def on_end(self, ev):
        pass

event.register("numba:compile", Compiles())
from phong.lighting import Light, Material
from phong.mesh import uv_sphere_with_triangles
from phong.pipeline import Camera, Renderer
cam = Camera.look_at((0, 0, 3.2), (0, 0, 0), fovy=40, near=1, far=10)
Renderer(96, 96).render(uv_sphere_with_triangles(500), [Light.point((2, 2, 2))], Material(),
                        camera=cam, shading="gouraud", terms=False).rgba8
assert counts["phong.pipeline.vertex._positions"] == 1, counts
minmax = [n for n in counts if n.startswith(("numba.cpython.builtins.ol_min",
                                              "numba.cpython.builtins.ol_max"))]
assert not minmax, minmax
print("ok")
"""


def test_a_cold_gouraud_image_compiles_the_vertex_kernel_once(tmp_path):
    """A first Gouraud image on an empty cache compiles one specialization of the vertex
    kernel (the clip-only call and _EyeSpace.lit pass the same types) and none of Numba's
    builtin min / max overloads (the kernels use jit.smin / smax): each was ~0.2 s of the
    renderer's half of a cold first image (PERFORMANCE.md, cold4)."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path), PHONG_WARMUP="0")
    _python(_ONCE_RUN, env=env)
