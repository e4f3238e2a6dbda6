"""The share tests' fresh-cache child processes: what a kernel compiles after a share.

``LISTEN`` is the child code's preamble: the helper process off, and ``listen()``, after
which ``compiled`` collects the Python function of every Numba compile that ends.
"""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap

_SRC = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "src")

LISTEN = textwrap.dedent("""
    import os
    os.environ["PHONG_WARMUP"] = "0"
    from numba.core import event
    compiled = []


    class _Listener(event.Listener):
        def on_start(self, e):
            pass

        def on_end(self, e):
            compiled.append(e.data["dispatcher"].py_func)


    def listen():
        event.register("numba:compile", _Listener())
""")


def run_child(code: str, cache_dir, **env: str) -> None:
    """Run LISTEN + ``code`` (dedented) in a fresh interpreter with an empty compile cache
    ``cache_dir`` and this checkout's phong; it must exit 0."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(cache_dir), PHONG_WARMUP="0", **env,
               PYTHONPATH=_SRC + os.pathsep + os.environ.get("PYTHONPATH", ""))
    out = subprocess.run([sys.executable, "-c", LISTEN + textwrap.dedent(code)], env=env,
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
