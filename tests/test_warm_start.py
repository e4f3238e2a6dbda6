"""A warm first image (phong.runtime.cacheload, lazy texturing): cached kernels load
without Numba's compiler set-up, other libraries' cached functions load as Numba does,
and an untextured render imports no fragment-stage kernels. Each run is a fresh process."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src"

RUN = textwrap.dedent("""
    import hashlib, json, sys
    sys.path.insert(0, sys.argv[1])
    import phong
    from phong.mesh import uv_sphere_with_triangles
    from phong.pipeline import Renderer

    frame = Renderer(64, 48).render(uv_sphere_with_triangles(2000),
                                    [phong.Light(position=(2.0, 2.0, 2.0, 1.0))],
                                    phong.Material(), shading=sys.argv[2])
    out = dict(md5=hashlib.md5(frame.rgba8.tobytes()).hexdigest(),
               depth=hashlib.md5(frame.depth.tobytes()).hexdigest())
    # a full refresh of Numba's target context imports numba.np.linalg, among ~40 others
    out["compiler_set_up"] = "numba.np.linalg" in sys.modules
    out["fragment"] = "phong.pipeline.fragment" in sys.modules
    out["texturing"] = "phong.pipeline.texturing" in sys.modules
    from phong.runtime import warmup
    warmup.wait_for()  # a cold run: the helper's kernels, lit_bands after the image
    import other  # a cached function of another package: Numba's own load
    other.twice(3.0)
    out["after_other"] = "numba.np.linalg" in sys.modules
    print(json.dumps(out))
""")

OTHER = textwrap.dedent("""
    from numba import njit

    @njit(cache=True)
    def twice(x):
        return 2.0 * x
""")


def _run(tmp_path: Path, shading: str) -> dict:
    env = dict(os.environ, PYTHONPATH=f"{SRC}{os.pathsep}{tmp_path}")
    p = subprocess.run([sys.executable, "-c", RUN, str(SRC), shading], env=env,
                       capture_output=True, text=True, timeout=900, cwd=tmp_path)
    assert p.returncode == 0, p.stderr[-3000:]
    return json.loads(p.stdout.strip().splitlines()[-1])


def test_warm_image_loads_without_the_compiler(tmp_path):
    (tmp_path / "other.py").write_text(OTHER)
    for shading in ("gouraud", "phong"):
        first = _run(tmp_path, shading)  # fills the caches if they are cold
        warm = _run(tmp_path, shading)
        assert (warm["md5"], warm["depth"]) == (first["md5"], first["depth"])
        assert not warm["compiler_set_up"]  # every kernel came from the cache, as it is
        assert not warm["fragment"] and not warm["texturing"]
        assert warm["after_other"]  # another package's cache load refreshes as before
