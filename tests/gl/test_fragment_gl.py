"""phong.gl's per-fragment operations with hand-computed values (GL 2.1 §3.10, §4.1;
docs/GL-SEMANTICS.md §14), and the fast path kept for plain opaque geometry."""

import numpy as np
import pytest

from phong.gl import GL, GLUT, Context
from phong.pipeline import fragment


def _full_quad(color, z=0.0):
    GL.glColor4f(*color)
    GL.glBegin(GL.GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        GL.glVertex3f(x, y, z)
    GL.glEnd()


def _pixel(x=4, y=4):
    return list(np.frombuffer(GL.glReadPixels(x, y, 1, 1, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE),
                              np.uint8))


def test_plain_lit_scene_keeps_the_visibility_path(monkeypatch):
    """Opaque lit geometry without these operations never enters the ordered path, even
    with their state set (disabled)."""
    def fail(*a, **k):
        raise AssertionError("the ordered path ran for a plain lit scene")

    monkeypatch.setattr(fragment, "draw_ordered", fail)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glHint(GL.GL_FOG_HINT, GL.GL_NICEST)
    GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    GL.glFogi(GL.GL_FOG_MODE, GL.GL_LINEAR)
    GL.glStencilFunc(GL.GL_EQUAL, 1, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GLUT.glutSolidSphere(0.8, 16, 12)
    assert _pixel(16, 16)[0] > 0


def test_alpha_blend_in_unorm8():
    """(255, 0, 0, 128) over (0, 0, 255, 255) with SRC_ALPHA / ONE_MINUS_SRC_ALPHA:
    each term a·b/255 as llvmpipe rounds it, (ab + (ab >> 8) + 128) >> 8."""
    GL.glClearColor(0, 0, 1, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    _full_quad((1.0, 0.0, 0.0, 128 / 255))
    # red 255·128 → 128; blue 255·127 → 127; alpha 128·128 → 64, + 255·127 → 127: 191
    assert _pixel() == [128, 0, 127, 191]


def test_blend_equations_saturate():
    GL.glClearColor(0.6, 0.2, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_ONE, GL.GL_ONE)
    _full_quad((0.6, 0.1, 0.0, 1.0))
    assert _pixel() == [255, 77, 0, 255]          # 153 + 153 saturates; 51 + 26
    GL.glBlendEquation(GL.GL_FUNC_SUBTRACT)
    _full_quad((0.2, 0.6, 0.0, 1.0))
    assert _pixel() == [0, 76, 0, 0]              # src − dst: 51 − 255 → 0, 153 − 77


def test_logic_op_xor_twice_restores():
    GL.glClearColor(0.2, 0.4, 0.6, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    before = _pixel()
    GL.glEnable(GL.GL_COLOR_LOGIC_OP)
    GL.glLogicOp(GL.GL_XOR)
    _full_quad((0.7, 0.1, 0.9, 0.5))
    assert _pixel() != before
    _full_quad((0.7, 0.1, 0.9, 0.5))
    assert _pixel() == before


def test_alpha_test_discards_before_depth():
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_ALPHA_TEST)
    GL.glAlphaFunc(GL.GL_GREATER, 0.5)
    _full_quad((1, 0, 0, 0.25), z=-0.5)           # discarded: no colour, no depth
    GL.glDisable(GL.GL_ALPHA_TEST)
    _full_quad((0, 1, 0, 1), z=0.0)               # behind where the first would have been
    assert _pixel() == [0, 255, 0, 255]


def test_stencil_counts_and_masks(ctx):
    c = Context(16, 16, stencil=True)
    assert GL.glGetIntegerv(GL.GL_STENCIL_BITS) == 8
    GL.glClearStencil(3)
    GL.glClear(GL.GL_STENCIL_BUFFER_BIT)
    GL.glEnable(GL.GL_STENCIL_TEST)
    GL.glStencilFunc(GL.GL_ALWAYS, 0, 0xFF)
    GL.glStencilOp(GL.GL_KEEP, GL.GL_KEEP, GL.GL_INCR)
    for _ in range(4):
        _full_quad((1, 1, 1, 1))
    c.flush()
    assert (c.stencil == 7).all()
    GL.glStencilOp(GL.GL_KEEP, GL.GL_KEEP, GL.GL_INVERT)
    GL.glStencilMask(0x0F)
    _full_quad((1, 1, 1, 1))
    c.flush()
    assert (c.stencil == 0x08).all()              # ~7 = 0xF8, only the low 4 bits written
    GL.glStencilFunc(GL.GL_EQUAL, 0x18, 0x0F)     # compares 8 & 0xF with 0x18 & 0xF
    GL.glStencilOp(GL.GL_KEEP, GL.GL_KEEP, GL.GL_KEEP)
    GL.glClearColor(0, 0, 0, 0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    _full_quad((0, 0, 1, 1))
    assert _pixel() == [0, 0, 255, 255]


def test_scissored_clear():
    GL.glClearColor(1, 0, 0, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glEnable(GL.GL_SCISSOR_TEST)
    GL.glScissor(2, 3, 4, 5)
    GL.glClearColor(0, 1, 0, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    img = np.frombuffer(GL.glReadPixels(0, 0, 32, 32, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE),
                        np.uint8).reshape(32, 32, 4)
    green = img[..., 1] == 255
    assert green[3:8, 2:6].all() and green.sum() == 20


@pytest.mark.parametrize("mode, expect", [
    # fog coordinate |z_e| = 5 at the quad; f from §3.10 in float32; C = c_f + f(c − c_f)
    ("GL_LINEAR", lambda c: (10 - c) / (10 - 2)),
    ("GL_EXP", lambda c: np.exp(-0.2 * c)),
    ("GL_EXP2", lambda c: np.exp(-(0.2 * c) ** 2)),
])
def test_fog_factor(mode, expect):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-1, 1, -1, 1, 0, 20)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glEnable(GL.GL_FOG)
    GL.glFogi(GL.GL_FOG_MODE, getattr(GL, mode))
    GL.glFogf(GL.GL_FOG_START, 2)
    GL.glFogf(GL.GL_FOG_END, 10)
    GL.glFogf(GL.GL_FOG_DENSITY, 0.2)
    GL.glFogfv(GL.GL_FOG_COLOR, (0, 0, 1, 1))
    _full_quad((1, 0, 0, 1), z=-5)
    f = expect(5.0)
    assert np.abs(np.array(_pixel()[:3]) - np.rint(np.array([f, 0, 1 - f]) * 255)).max() <= 1


def _textured_quad(texels, env, color=(1, 1, 1, 1), filt=None):
    filt = GL.GL_NEAREST if filt is None else filt
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    t = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, t)
    h, w = texels.shape[:2]
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, w, h, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    np.ascontiguousarray(texels))
    for p in (GL.GL_TEXTURE_MIN_FILTER, GL.GL_TEXTURE_MAG_FILTER):
        GL.glTexParameteri(GL.GL_TEXTURE_2D, p, filt)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, env)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glColor4f(*color)
    GL.glBegin(GL.GL_QUADS)
    for (x, y) in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        GL.glTexCoord2f((x + 1) / 2, (y + 1) / 2)
        GL.glVertex2f(x, y)
    GL.glEnd()
    return np.frombuffer(GL.glReadPixels(0, 0, 32, 32, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE),
                         np.uint8).reshape(32, 32, 4)


TEXELS = np.array([[[200, 10, 30, 255], [0, 255, 0, 128]],
                   [[40, 80, 120, 64], [255, 255, 255, 0]]], np.uint8)   # row 0 = bottom


def test_texture_replace_nearest_shows_the_texels():
    img = _textured_quad(TEXELS, GL.GL_REPLACE)
    # each texel covers a 16×16 quarter of the 32×32 window (GL order: row 0 = bottom)
    for (j, i) in ((0, 0), (0, 1), (1, 0), (1, 1)):
        block = img[16 * j:16 * j + 16, 16 * i:16 * i + 16].reshape(-1, 4)
        assert (block == TEXELS[j, i]).all()


def test_texture_modulate_multiplies_in_float():
    img = _textured_quad(TEXELS, GL.GL_MODULATE, color=(0.5, 1.0, 0.25, 0.5))
    # 200/255 · 0.5 · 255 = 100; 10 · 1 = 10; 30 · 0.25 = 7.5 → 8 (rounded); 255 · 0.5 → 128
    assert img[4, 4].tolist() == [100, 10, 8, 128]


def test_texture_linear_blends_in_8_bits():
    """Between two texels LINEAR mixes them with an 8-bit weight (llvmpipe's filter):
    at the window's centre column both texels weigh 128/256."""
    row = np.array([[[0, 0, 0, 255], [255, 255, 255, 255]]], np.uint8)
    img = _textured_quad(row, GL.GL_REPLACE, filt=GL.GL_LINEAR)
    # pixel 15 of 32: s = 15.5/32, u = rint(s·2·256) − 128 = 120, weight 120:
    # 0 + ((120·255 + 128) >> 8) = 120
    assert img[5, 15, 0] == 120 and img[5, 16, 0] == 135
