"""gluBuild2DMipmaps against Mesa's libGLU: every level's size and texels (read back with
glGetTexImage on Mesa, from phong.gl's texture state on phong)."""

import numpy as np
import pytest

from phong.conformance.runner import phong_modules
from phong.reference import mesa

_RNG = np.random.default_rng(3)


def _levels_mesa(w, h, fmt, ncomp, data, dtype):
    GL, GLU, _ = mesa.modules()
    with mesa.MesaSession(8, 8):
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        t = GL.glGenTextures(1)
        GL.glBindTexture(GL.GL_TEXTURE_2D, t)
        gltype = GL.GL_UNSIGNED_BYTE if dtype == np.uint8 else GL.GL_FLOAT
        assert GLU.gluBuild2DMipmaps(GL.GL_TEXTURE_2D, ncomp, w, h, getattr(GL, fmt), gltype,
                                     data) == 0
        out = []
        level = 0
        while True:
            lw = int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, level, GL.GL_TEXTURE_WIDTH))
            lh = int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, level, GL.GL_TEXTURE_HEIGHT))
            if lw == 0:
                break
            px = GL.glGetTexImage(GL.GL_TEXTURE_2D, level, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
            out.append(np.frombuffer(px, np.uint8).reshape(lh, lw, 4))
            level += 1
        return out


def _levels_phong(w, h, fmt, ncomp, data, dtype):
    from phong.gl import _context, _texture

    GL, GLU, _ = phong_modules()
    ctx = _context.make_context(8, 8)
    try:
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        t = GL.glGenTextures(1)
        GL.glBindTexture(GL.GL_TEXTURE_2D, t)
        gltype = GL.GL_UNSIGNED_BYTE if dtype == np.uint8 else GL.GL_FLOAT
        assert GLU.gluBuild2DMipmaps(GL.GL_TEXTURE_2D, ncomp, w, h, getattr(GL, fmt), gltype,
                                     data) == 0
        tex = _texture.state(ctx).current(GL.GL_TEXTURE_2D)
        out, level = [], 0
        while (GL.GL_TEXTURE_2D, level) in tex.images:
            out.append(np.rint(tex.images[(GL.GL_TEXTURE_2D, level)].texels * 255)
                       .astype(np.uint8))
            level += 1
        return out
    finally:
        _context.set_current(None)


@pytest.mark.parametrize("w, h, fmt, ncomp, dtype", [
    (16, 8, "GL_RGB", 3, np.uint8), (32, 32, "GL_RGBA", 4, np.uint8),
    (8, 1, "GL_LUMINANCE", 1, np.uint8), (4, 16, "GL_LUMINANCE_ALPHA", 2, np.uint8),
    (8, 8, "GL_RGBA", 4, np.float32),
])
def test_power_of_two_levels_match_libglu(mesa_ok, w, h, fmt, ncomp, dtype):
    n = {"GL_RGB": 3, "GL_RGBA": 4, "GL_LUMINANCE": 1, "GL_LUMINANCE_ALPHA": 2}[fmt]
    if dtype == np.uint8:
        data = _RNG.integers(0, 256, (h, w, n), dtype=np.uint8)
    else:
        data = _RNG.random((h, w, n)).astype(np.float32)
    ref = _levels_mesa(w, h, fmt, ncomp, data, dtype)
    got = _levels_phong(w, h, fmt, ncomp, data, dtype)
    if fmt.startswith("GL_LUMINANCE"):   # glGetTexImage(GL_RGBA) reads luminance as (L, 0, 0, A)
        for g in got:
            g[..., 1:3] = 0
    assert [r.shape for r in got] == [r.shape for r in ref]
    for level, (g, r) in enumerate(zip(got, ref, strict=True)):
        diff = np.abs(g.astype(int) - r.astype(int))
        # 8-bit levels bit for bit; from float sources each level's 8-bit rounding
        assert diff.max() <= (0 if dtype == np.uint8 else 1), (level, diff.max())


@pytest.mark.parametrize("w, h, fmt, dtype", [
    (12, 10, "GL_RGBA", np.uint8), (5, 7, "GL_RGBA", np.uint8), (24, 6, "GL_RGBA", np.uint8),
    (3, 5, "GL_RGB", np.uint8), (13, 11, "GL_LUMINANCE", np.uint8), (100, 75, "GL_RGBA", np.uint8),
    (1, 3, "GL_LUMINANCE_ALPHA", np.uint8), (7, 6, "GL_RGBA", np.float32),
    (45, 23, "GL_RGB", np.float32),
])
def test_npot_levels_match_libglu(mesa_ok, w, h, fmt, dtype):
    """A size that is not a power of two is first resized to the nearest powers (libGLU's
    nearestPower: 12 → 16, 10 → 8, 5 → 4, 7 → 8, 24 → 32) by scale_internal_<type>:
    every level bit for bit (8-bit sources; float sources within glGetTexImage's 8-bit
    rounding of the same float levels)."""
    n = {"GL_RGB": 3, "GL_RGBA": 4, "GL_LUMINANCE": 1, "GL_LUMINANCE_ALPHA": 2}[fmt]
    if dtype == np.uint8:
        data = _RNG.integers(0, 256, (h, w, n), dtype=np.uint8)
    else:
        data = _RNG.random((h, w, n)).astype(np.float32)
    ref = _levels_mesa(w, h, fmt, n, data, dtype)
    got = _levels_phong(w, h, fmt, n, data, dtype)
    if fmt.startswith("GL_LUMINANCE"):
        for g in got:
            g[..., 1:3] = 0
    assert [r.shape for r in got] == [r.shape for r in ref]
    for level, (g, r) in enumerate(zip(got, ref, strict=True)):
        diff = np.abs(g.astype(int) - r.astype(int))
        assert diff.max() <= (0 if dtype == np.uint8 else 1), (level, diff.max())
