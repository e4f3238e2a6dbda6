"""The helper's first share of a cold forward-shaded image (forward.helper_share) is the
very specialization forward_tiles calls, so that this process's forward_tiles compiles
none of it again."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap

_CHILD = textwrap.dedent("""
    import os
    os.environ["PHONG_WARMUP"] = "0"
    from numba.core import event
    from phong.pipeline import renderer  # declares the shares
    from phong.pipeline.resolve import forward
    from phong.runtime import warmup

    first = warmup._first_share("gouraud_forward")
    assert first
    for fn, sig in first:
        fn.compile(sig)
    compiled = []

    class Listener(event.Listener):
        def on_start(self, e):
            pass

        def on_end(self, e):
            compiled.append(e.data["dispatcher"].py_func)

    event.register("numba:compile", Listener())
    forward.forward_tiles(*warmup.example_args(forward.forward_tiles))
    again = sorted({fn.py_func.__name__ for fn, _ in first} & {f.__name__ for f in compiled})
    assert forward.forward_tiles.py_func in compiled
    assert not again, again
""")


def test_helper_share_is_what_forward_tiles_calls(tmp_path):
    """In a fresh cache: after the helper's first share compiles, forward_tiles (its
    example, the narrow default-model specialization) compiles none of it again."""
    src = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "src")
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path), PHONG_WARMUP="0",
               PYTHONPATH=src + os.pathsep + os.environ.get("PYTHONPATH", ""))
    out = subprocess.run([sys.executable, "-c", _CHILD], env=env, capture_output=True,
                         text=True, timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
