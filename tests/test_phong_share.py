"""The Phong share's pieces are the very specializations its kernels call: the pixel
helpers (renderer._pixel_helpers) lit_tiles', the helper's first share (raster_tiles'
depth plane) raster_tiles', so that neither compiles them again."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap

_CHILD = textwrap.dedent("""
    import os
    os.environ["PHONG_WARMUP"] = "0"
    from numba.core import event
    from phong.pipeline import renderer
    from phong.pipeline.resolve import image
    from phong.runtime import warmup

    helpers = renderer._pixel_helpers()
    for fn, sig in helpers:
        fn.compile(sig)
    compiled = []

    class Listener(event.Listener):
        def on_start(self, e):
            pass

        def on_end(self, e):
            compiled.append(e.data["dispatcher"].py_func)

    event.register("numba:compile", Listener())
    image.lit_tiles(*warmup.example_args(image.lit_tiles))
    again = sorted({fn.py_func.__name__ for fn, _ in helpers} & {f.__name__ for f in compiled})
    print("again", again)
    assert image.lit_tiles.py_func in compiled
    assert not again, again
""")


def test_pixel_helpers_are_the_ones_lit_tiles_calls(tmp_path):
    """In a fresh cache: after the share's helpers compile, lit_tiles (its example, the
    plain RGBA8 image) compiles none of them with other argument types."""
    src = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "src")
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path), PHONG_WARMUP="0",
               PYTHONPATH=src + os.pathsep + os.environ.get("PYTHONPATH", ""))
    out = subprocess.run([sys.executable, "-c", _CHILD], env=env, capture_output=True,
                         text=True, timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr


_FIRST = textwrap.dedent("""
    import os
    os.environ["PHONG_WARMUP"] = "0"
    from numba.core import event
    from phong.pipeline import renderer  # declares the shares
    from phong.pipeline.resolve import image
    from phong.runtime import warmup

    first = warmup._first_share("phong")
    assert [fn.py_func.__name__ for fn, _ in first] == ["_zplane"], first
    for fn, sig in first:
        fn.compile(sig)
    compiled = []

    class Listener(event.Listener):
        def on_start(self, e):
            pass

        def on_end(self, e):
            compiled.append(e.data["dispatcher"].py_func.__name__)

    event.register("numba:compile", Listener())
    for fn, sig in warmup._own_share("phong"):  # this process: the edges, raster_tiles
        fn.compile(sig)
    assert "raster_tiles" in compiled, compiled
    assert "_zplane" not in compiled, compiled
    del compiled[:]
    image.lit_tiles(*warmup.example_args(image.lit_tiles))
    assert "lit_tiles" in compiled, compiled
    colour = {"to_u8", "unit_to_u8", "_pack", "clamp01", "color_channel"} & set(compiled)
    assert not colour, colour
""")


def test_the_helpers_first_share_is_what_raster_tiles_calls(tmp_path):
    """In a fresh cache: after the helper's first share (image.raster_first) compiles,
    this process's share (bands_share: raster_tiles) compiles none of it again; and the
    default-model RGBA8 lit_tiles compiles no colour helper of its own (its background
    and colour sums are clamped and packed in place)."""
    src = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "src")
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path), PHONG_WARMUP="0",
               PYTHONPATH=src + os.pathsep + os.environ.get("PYTHONPATH", ""))
    out = subprocess.run([sys.executable, "-c", _FIRST], env=env, capture_output=True,
                         text=True, timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
