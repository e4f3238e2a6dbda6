"""A GL program's cold first opaque frame: the helper's "winners" share is the very
specializations that frame calls, and Context.flush keeps its largest per-frame arrays
in the raster target's reusable buffers."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap

import numpy as np

from phong.gl import GL, GLU, GLUT
from phong.gl import _constants as C
from phong.gl._context import Context

_CHILD = textwrap.dedent("""
    import os
    os.environ["PHONG_WARMUP"] = "0"
    from phong.gl import GL, GLU, GLUT
    from phong.gl import _constants as C
    from phong.gl._context import Context
    from phong.pipeline import renderer  # declares the shares
    from phong.runtime import threads, warmup

    share = warmup._helper_kernels("winners")
    assert share
    warmup.compile_helper_kernels(work="winners")   # as the helper does
    before = {warmup._name(k): list(k.signatures) for k in share}
    assert all(len(s) == 1 for s in before.values()), before
    called = set()
    threads.before_run(lambda kernel: called.add(warmup._name(kernel)))
    ctx = Context(96, 64)
    GL.glEnable(C.GL_DEPTH_TEST)
    GL.glEnable(C.GL_LIGHTING)
    GL.glEnable(C.GL_LIGHT0)
    GL.glMatrixMode(C.GL_PROJECTION)
    GLU.gluPerspective(45.0, 1.5, 1.0, 10.0)
    GL.glMatrixMode(C.GL_MODELVIEW)
    GL.glTranslatef(0.0, 0.0, -3.0)
    GLUT.glutSolidSphere(0.8, 24, 16)   # client arrays, glDrawElements strips
    ctx.read_rgba()
    assert warmup._started   # the flush asked for the helper (PHONG_WARMUP=0: none runs)
    missing = sorted(set(before) - called)
    assert not missing, missing   # every kernel of the share is one the frame calls
    again = {n: list(k.signatures) for n, k in ((warmup._name(k), k) for k in share)
             if list(k.signatures) != before[n]}
    assert not again, again   # and none needed another specialization
""")


def test_winners_share_is_what_the_first_gl_frame_calls():
    """The helper's share compiled first (its examples), a lit glutSolidSphere frame calls
    every kernel of it and compiles no other specialization of any."""
    src = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                       "src")
    env = dict(os.environ, PHONG_WARMUP="0",
               PYTHONPATH=src + os.pathsep + os.environ.get("PYTHONPATH", ""))
    out = subprocess.run([sys.executable, "-c", _CHILD], env=env, capture_output=True,
                         text=True, timeout=900)
    assert out.returncode == 0, out.stdout + out.stderr


def _spheres(n: int) -> None:
    GL.glClear(C.GL_COLOR_BUFFER_BIT | C.GL_DEPTH_BUFFER_BIT)
    GL.glLoadIdentity()
    GL.glTranslatef(0.0, 0.0, -4.0)
    for k in range(n):   # freeglut's strips, one deferred batch each (phong.gl._fastdraw)
        GL.glPushMatrix()
        GL.glTranslatef(-1.5 + k, 0.0, 0.0)
        GLUT.glutSolidSphere(0.4, 12, 8)
        GL.glPopMatrix()


_POOLED = ("deferred_eye", "deferred_clip", "deferred_normal", "flush_tris")


def test_flush_reuses_its_buffers_frame_after_frame():
    """The deferred transform's rows and the flush's triangle list go to the raster
    target's buffers: after the first frame, later frames allocate none of them anew,
    and draw the same image."""
    ctx = Context(64, 48)
    GL.glEnable(C.GL_DEPTH_TEST)
    GL.glEnable(C.GL_LIGHTING)
    GL.glEnable(C.GL_LIGHT0)
    GL.glEnable(C.GL_NORMALIZE)
    GL.glMatrixMode(C.GL_PROJECTION)
    GLU.gluPerspective(50.0, 64 / 48, 1.0, 10.0)
    GL.glMatrixMode(C.GL_MODELVIEW)
    images, pools = [], []
    for _ in range(3):
        _spheres(4)
        images.append(ctx.read_rgba())
        pool = ctx._raster_target()._pool
        pools.append({name: [id(b) for b in pool[name]] for name in _POOLED})
    assert all(len(ids) == 1 for ids in pools[0].values()), pools[0]
    assert pools[0] == pools[1] == pools[2]
    assert np.array_equal(images[0], images[1]) and np.array_equal(images[0], images[2])
    assert (images[0][..., :3] != 0).any(-1).sum() > 200
