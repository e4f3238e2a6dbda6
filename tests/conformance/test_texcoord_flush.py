"""Which texture coordinates glDrawPixels / glBitmap texture with after a glTexCoord,
against Mesa (docs/GL-SEMANTICS.md §24): Mesa's vbo puts a glTexCoord into ctx->Current
at once only while no state-changing call has happened since the last glRasterPos /
glWindowPos / glGet (FLUSH_CURRENT); after one (glLoadIdentity, glEnable, glClear,
glFlush, glDrawPixels …) the coordinates wait for the next FLUSH_CURRENT, and a
rectangle drawn before it takes the older ones. glColor does not count as a change."""

import numpy as np
import pytest

from phong.conformance.runner import phong_modules
from phong.reference import mesa

TEX = np.zeros((4, 4, 4), np.uint8)
TEX[..., 0] = (np.arange(4) * 60 + 30)[None, :]
TEX[..., 1] = (np.arange(4) * 60 + 30)[:, None]
TEX[..., 3] = 255
T0, T1, T2, T3 = (("tc", v) for v in (0.125, 0.375, 0.625, 0.875))   # texels 0 … 3

#: (ops, the texel Mesa draws with: measured)
CASES = [
    ([T0, ("rp",), T2, ("draw",)], 2),
    ([T0, ("rp",), T2, ("bitmap",)], 2),
    ([("tmat",), T0, ("rp",), ("tident",), T2, ("draw",)], 0),
    ([("tmat",), T0, ("rp",), T2, ("tident",), ("draw",)], 2),
    ([("tmat",), T0, ("rp",), ("tident",), T2, ("bitmap",)], 0),
    ([T0, ("rp",), ("tident",), T2, ("draw",)], 0),
    ([("tmat",), T0, ("tident",), T2, ("rp",), ("draw",)], 2),
    ([("tmat",), T0, ("rp",), ("color",), T2, ("draw",)], 2),
    ([("tmat",), T0, ("rp",), ("tident",), T2, ("get",), ("draw",)], 2),
    ([("tmat",), T0, ("rp",), ("tident",), T2, ("wp",), ("draw",)], 2),
    ([T0, ("rp",), ("mvident",), T2, ("draw",)], 0),
    ([T0, ("rp",), ("enable",), T2, ("draw",)], 0),
    ([T0, ("rp",), ("flush",), T2, ("draw",)], 0),
    ([T0, ("rp",), ("clear",), T2, ("draw",)], 0),
    ([T0, ("rp",), T2, ("mvident",), T3, ("draw",)], 2),
    ([T1, ("rp",), ("enable",), T3, ("mvident",), T2, ("draw",)], 1),
    ([T1, ("rp",), ("enable",), T3, ("draw",)], 1),
    ([T1, ("rp",), ("enable",), T3, ("get",), ("draw",)], 3),
    ([T1, ("rp",), ("enable",), T3, ("draw",), T2, ("draw",)], 1),
    ([T1, ("rp",), ("enable",), T3, ("bitmap",)], 1),
]


def _run(GL, ops):
    GL.glClearColor(0, 0, 0, 0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA8, 4, 4, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    TEX.tobytes())
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    for op in ops:
        k = op[0]
        if k == "tc":
            GL.glTexCoord2f(op[1], op[1])
        elif k == "rp":
            GL.glRasterPos2f(0.0, 0.0)
        elif k == "wp":
            GL.glWindowPos2f(3.0, 3.0)
        elif k in ("tmat", "tident"):
            GL.glMatrixMode(GL.GL_TEXTURE)
            GL.glLoadIdentity()
            if k == "tmat":
                GL.glTranslatef(0.25, 0.25, 0)
            GL.glMatrixMode(GL.GL_MODELVIEW)
        elif k == "mvident":
            GL.glLoadIdentity()
        elif k == "color":
            GL.glColor4f(0.5, 1, 1, 1)
        elif k == "enable":
            GL.glEnable(GL.GL_BLEND)
        elif k == "flush":
            GL.glFlush()
        elif k == "clear":
            GL.glClear(GL.GL_DEPTH_BUFFER_BIT)
        elif k == "get":
            GL.glGetFloatv(GL.GL_CURRENT_TEXTURE_COORDS)
        elif k == "draw":
            GL.glDrawPixels(1, 1, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, bytes([255] * 4))
        elif k == "bitmap":
            GL.glBitmap(1, 1, 0, 0, 0, 0, bytes([0x80, 0, 0, 0]))
    GL.glFlush()


def _both(ops, W=16, H=16):
    gl_m, _glu, _glut = mesa.modules()
    with mesa.MesaSession(W, H) as s:
        _run(gl_m, ops)
        ref, _ = s.read()
    from phong.gl import _context

    gl_p, _glu, _glut = phong_modules()
    ctx = _context.make_context(W, H, False)
    try:
        _run(gl_p, ops)
        img = ctx.read_rgba()[::-1]
    finally:
        _context.set_current(None)
    return ref, img


@pytest.mark.parametrize("ops,texel", CASES, ids=[str(i) for i in range(len(CASES))])
def test_rectangle_texcoords_follow_mesas_flush_order(mesa_ok, ops, texel):
    ref, img = _both(ops)
    drawn = ref.reshape(-1, 4)[ref.reshape(-1, 4)[:, 3] > 0]
    assert len(drawn) and drawn[-1, 0] == 30 + 60 * texel   # the measured texel, in Mesa
    assert np.array_equal(ref, img)
