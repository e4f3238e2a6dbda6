"""GL_REPEAT on textures whose size is not a power of two, against Mesa (docs/GL-SEMANTICS.md
§24). llvmpipe's 8-bit sampler takes the fraction of the coordinate before scaling it by
the size (NEAREST: ⌊min(fract(s), 1 − 2⁻²⁴)·n⌋; LINEAR: rint(fract(s)·n·256) − 128), not
⌊s·n⌋ mod n. A 1×1 glDrawPixels per window pixel takes the current glTexCoord exactly (no
interpolation, §18), so each pixel shows the texel (or the 8.8 lerp) of one coordinate."""

import numpy as np
import pytest

from phong.conformance.runner import phong_modules
from phong.reference import mesa

F = np.float32
W = H = 32


def _coords(n: int, seed: int) -> np.ndarray:
    """Coordinates on and one float32 step around texel boundaries k + i/n, and random
    ones, in [−4, 4] (no denormals: llvmpipe flushes them to zero)."""
    rng = np.random.default_rng(seed)
    base = (rng.integers(-4 * n, 4 * n, W * H) / n).astype(F)
    step = np.where(rng.random(W * H) < 0.5, F(-10), F(10))
    s = np.where(rng.random(W * H) < 0.6, np.nextafter(base, step), base).astype(F)
    s[: W * H // 4] = rng.uniform(-4, 4, W * H // 4).astype(F)
    s[np.abs(s) < F(1e-30)] = F(0)
    return s


def _draw(GL, n: int, linear: bool, wrap_t: bool, S: np.ndarray) -> None:
    GL.glClearColor(0, 0, 0, 0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    tex = np.zeros((3, n, 4), np.uint8)
    tex[..., 0] = (np.arange(n) * 20 + 10)[None, :]
    tex[..., 1] = np.array([40, 120, 200])[:, None]
    tex[..., 3] = 255
    GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
    filt = GL.GL_LINEAR if linear else GL.GL_NEAREST
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, filt)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, filt)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T,
                       GL.GL_REPEAT if wrap_t else GL.GL_CLAMP_TO_EDGE)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, n, 3, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    tex.tobytes())
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    px = bytes([255, 255, 255, 255])
    for k, s in enumerate(S):
        # s wraps along the row; t = s/2 + 0.3 wraps (or clamps) over the 3 rows
        GL.glTexCoord2f(float(s), float(F(s * F(0.5)) + F(0.3)))
        GL.glWindowPos2i(k % W, k // W)
        GL.glDrawPixels(1, 1, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, px)
    GL.glFlush()


def _both(*args):
    gl_m, _glu, _glut = mesa.modules()
    with mesa.MesaSession(W, H) as s:
        _draw(gl_m, *args)
        ref, _ = s.read()
    from phong.gl import _context

    gl_p, _glu, _glut = phong_modules()
    ctx = _context.make_context(W, H, False)
    try:
        _draw(gl_p, *args)
        img = ctx.read_rgba()[::-1]
    finally:
        _context.set_current(None)
    return ref, img


@pytest.mark.parametrize("n", [3, 5, 6, 7, 12])
@pytest.mark.parametrize("linear", [False, True])
def test_npot_repeat_matches_mesa(mesa_ok, n, linear):
    S = _coords(n, n * 2 + linear)
    ref, img = _both(n, linear, True, S)
    assert np.array_equal(ref, img), int((ref != img).any(-1).sum())


def test_npot_repeat_beside_clamp_to_edge(mesa_ok):
    S = _coords(5, 99)
    for linear in (False, True):
        ref, img = _both(5, linear, False, S)
        assert np.array_equal(ref, img), int((ref != img).any(-1).sum())


def test_fract_first_differs_from_multiply_first():
    """The rule matters (by hand, float32, 5 texels): s = −0.6 (−0.60000002): s·5 = −3.0
    exactly after rounding, ⌊⌋ mod 5 = texel 2; fract(s) = 0.39999998, ·5 = 1.9999999 →
    texel 1, llvmpipe's. s = 1.4 (1.39999998): s·5 rounds to 7.0 → texel 2; fract ·5 =
    1.9999999 → texel 1."""
    from phong.pipeline.fragment import _nearest8

    S = _coords(5, 3)
    mult = np.floor((S * F(5)).astype(F)).astype(np.int64) % 5
    fract = np.array([_nearest8(F(s), 5, 0) for s in S])
    assert (mult != fract).sum() > 50
    assert _nearest8(F(-0.6), 5, 0) == 1 and _nearest8(F(1.4), 5, 0) == 1
    assert _nearest8(F(0.99999994), 5, 0) == 4 and _nearest8(F(-1e-8), 5, 0) == 4
