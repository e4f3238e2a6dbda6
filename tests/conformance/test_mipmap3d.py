"""GL_GENERATE_MIPMAP on 3D textures against Mesa (GL 2.1 §3.8.8; docs/GL-SEMANTICS.md
§18): every generated level, read back with glGetTexImage, equals llvmpipe's byte for
byte (its mipmap blit: 2D GL_LINEAR per slice, then the 8.8 lerp between slices), after
glTexImage3D, glTexSubImage3D and glCopyTexSubImage3D, with GL_TEXTURE_MAX_LEVEL; and a
textured draw through the generated levels is equal too."""

import numpy as np
import pytest

from phong.conformance.runner import phong_modules
from phong.reference import mesa

SIZES = [(8, 8, 8), (8, 4, 16), (5, 7, 3), (16, 2, 1), (1, 1, 9), (32, 16, 8)]


def _levels(GL, w, h, d, texels, how):
    t = int(np.ravel(GL.glGenTextures(1))[0])
    GL.glBindTexture(GL.GL_TEXTURE_3D, t)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    if how == "max_level":
        GL.glTexParameteri(GL.GL_TEXTURE_3D, GL.GL_TEXTURE_MAX_LEVEL, 1)
    if how in ("image", "max_level"):
        GL.glTexParameteri(GL.GL_TEXTURE_3D, GL.GL_GENERATE_MIPMAP, 1)
    GL.glTexImage3D(GL.GL_TEXTURE_3D, 0, GL.GL_RGBA, w, h, d, 0, GL.GL_RGBA,
                    GL.GL_UNSIGNED_BYTE, texels)
    if how == "sub":
        GL.glTexParameteri(GL.GL_TEXTURE_3D, GL.GL_GENERATE_MIPMAP, 1)
        GL.glTexSubImage3D(GL.GL_TEXTURE_3D, 0, 0, 0, 0, w, h, 1, GL.GL_RGBA,
                           GL.GL_UNSIGNED_BYTE, texels[::-1].copy())
    if how == "copy":
        GL.glClearColor(0.9, 0.3, 0.6, 0.2)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        GL.glTexParameteri(GL.GL_TEXTURE_3D, GL.GL_GENERATE_MIPMAP, 1)
        GL.glCopyTexSubImage3D(GL.GL_TEXTURE_3D, 0, 0, 0, d - 1, 0, 0, w, h)
    out = []
    for level in range(1, 8):
        lw = int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_3D, level, GL.GL_TEXTURE_WIDTH))
        if not lw:
            break
        dims = tuple(int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_3D, level, p))
                     for p in (GL.GL_TEXTURE_WIDTH, GL.GL_TEXTURE_HEIGHT, GL.GL_TEXTURE_DEPTH))
        out.append((dims, bytes(GL.glGetTexImage(GL.GL_TEXTURE_3D, level, GL.GL_RGBA,
                                                 GL.GL_UNSIGNED_BYTE))))
    GL.glDeleteTextures([t])
    return out


@pytest.mark.parametrize("how", ["image", "sub", "copy", "max_level"])
@pytest.mark.parametrize("size", SIZES)
def test_generated_3d_levels_match_mesa(mesa_ok, size, how):
    w, h, d = size
    texels = np.random.default_rng(w * 100 + h * 10 + d).integers(
        0, 256, (d, h, w, 4), dtype=np.uint8)
    gl_m, _glu, _glut = mesa.modules()
    with mesa.MesaSession(32, 32):
        ref = _levels(gl_m, w, h, d, texels, how)
    from phong.gl import _context

    gl_p, _glu, _glut = phong_modules()
    _context.make_context(32, 32, False)
    try:
        got = _levels(gl_p, w, h, d, texels, how)
    finally:
        _context.set_current(None)
    assert [g[0] for g in got] == [r[0] for r in ref], "level sizes differ"
    for (dims, a), (_d, b) in zip(got, ref, strict=True):
        a8, b8 = np.frombuffer(a, np.uint8), np.frombuffer(b, np.uint8)
        assert np.array_equal(a8, b8), f"level {dims}: {int((a8 != b8).sum())} bytes differ"


def _draw(GL, texels):
    t = int(np.ravel(GL.glGenTextures(1))[0])
    GL.glBindTexture(GL.GL_TEXTURE_3D, t)
    GL.glTexParameteri(GL.GL_TEXTURE_3D, GL.GL_GENERATE_MIPMAP, 1)
    GL.glTexParameteri(GL.GL_TEXTURE_3D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST_MIPMAP_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_3D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glTexImage3D(GL.GL_TEXTURE_3D, 0, GL.GL_RGBA, 32, 32, 8, 0, GL.GL_RGBA,
                    GL.GL_UNSIGNED_BYTE, texels)
    GL.glEnable(GL.GL_TEXTURE_3D)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-1, 1, -1, 1, 1, 20)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glBegin(GL.GL_QUADS)
    for s, t_, x, y, z in ((0, 0, -1, -1, -1.2), (4, 0, 1, -1, -1.2), (4, 4, 1, 1, -12),
                           (0, 4, -1, 1, -12)):
        GL.glTexCoord3f(s, t_, 0.3 + 0.1 * s)
        GL.glVertex3f(x * abs(z), y * abs(z), z)
    GL.glEnd()


def test_generated_3d_levels_draw_as_mesa(mesa_ok):
    texels = np.random.default_rng(3).integers(0, 256, (8, 32, 32, 4), dtype=np.uint8)
    gl_m, _glu, _glut = mesa.modules()
    with mesa.MesaSession(64, 64) as s:
        _draw(gl_m, texels)
        ref, _ = s.read()
    from phong.gl import _context

    gl_p, _glu, _glut = phong_modules()
    ctx = _context.make_context(64, 64, False)
    try:
        _draw(gl_p, texels)
        img = ctx.read_rgba()[::-1]
    finally:
        _context.set_current(None)
    diff = np.abs(img.astype(int) - ref.astype(int)).max(-1)
    assert diff.max() == 0, f"{int((diff > 0).sum())} px differ (max {diff.max()})"
