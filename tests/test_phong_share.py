"""The Phong share's pixel helpers (renderer._pixel_helpers) are the very specializations
lit_tiles calls, so that the warm-up helper's lit_tiles compiles none of them again."""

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
