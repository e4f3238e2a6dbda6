"""GLU's image functions against Mesa's libGLU 9.0.2 (PyOpenGL on libGLU.so.1 in a Mesa
context): gluScaleImage's output bytes, gluBuild1DMipmaps / gluBuild1DMipmapLevels /
gluBuild2DMipmapLevels' levels, gluCheckExtension, gluUnProject4 — bit for bit."""

import ctypes

import numpy as np
import pytest

from phong.conformance.runner import phong_modules
from phong.reference import mesa

_RNG = np.random.default_rng(17)
_NCOMP = {"GL_RGB": 3, "GL_RGBA": 4, "GL_LUMINANCE": 1, "GL_LUMINANCE_ALPHA": 2,
          "GL_ALPHA": 1, "GL_BGRA": 4}
_TYPES = {"GL_UNSIGNED_BYTE": np.uint8, "GL_BYTE": np.int8, "GL_UNSIGNED_SHORT": np.uint16,
          "GL_SHORT": np.int16, "GL_UNSIGNED_INT": np.uint32, "GL_INT": np.int32,
          "GL_FLOAT": np.float32}


def _data(shape, dtype):
    dtype = np.dtype(dtype)
    if dtype.kind == "f":
        return _RNG.random(shape).astype(dtype)
    info = np.iinfo(dtype)
    return _RNG.integers(info.min, info.max, shape, dtype=dtype, endpoint=True)


def _scale(GL, GLU, fmt, win, hin, tin, data, wout, hout, tout, pack_alignment):
    n = _NCOMP[fmt]
    size = np.dtype(_TYPES[tout]).itemsize
    row = -(-wout * n * size // pack_alignment) * pack_alignment
    out = (ctypes.c_ubyte * (row * hout + 16))()
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, pack_alignment)
    rc = GLU.gluScaleImage(getattr(GL, fmt), win, hin, getattr(GL, tin), data, wout, hout,
                           getattr(GL, tout), out)
    return rc, bytes(out)


@pytest.mark.parametrize("fmt, win, hin, tin, wout, hout, tout, align", [
    ("GL_RGBA", 13, 7, "GL_UNSIGNED_BYTE", 16, 8, "GL_UNSIGNED_BYTE", 1),
    ("GL_RGB", 20, 9, "GL_UNSIGNED_BYTE", 7, 5, "GL_UNSIGNED_BYTE", 4),
    ("GL_LUMINANCE", 5, 3, "GL_UNSIGNED_BYTE", 17, 11, "GL_UNSIGNED_BYTE", 4),
    ("GL_RGBA", 8, 8, "GL_UNSIGNED_BYTE", 4, 4, "GL_UNSIGNED_BYTE", 1),
    ("GL_LUMINANCE_ALPHA", 9, 6, "GL_FLOAT", 4, 13, "GL_FLOAT", 4),
    ("GL_RGB", 6, 6, "GL_FLOAT", 9, 4, "GL_UNSIGNED_BYTE", 2),
    ("GL_ALPHA", 11, 3, "GL_UNSIGNED_SHORT", 3, 7, "GL_SHORT", 8),
    ("GL_BGRA", 7, 5, "GL_SHORT", 10, 10, "GL_INT", 4),
    ("GL_RGBA", 4, 9, "GL_UNSIGNED_INT", 5, 5, "GL_UNSIGNED_INT", 4),
    ("GL_RGB", 10, 3, "GL_INT", 3, 2, "GL_BYTE", 1),
    ("GL_LUMINANCE", 9, 9, "GL_BYTE", 12, 12, "GL_UNSIGNED_SHORT", 4),
])
def test_scale_image_matches_libglu(mesa_ok, fmt, win, hin, tin, wout, hout, tout, align):
    data = _data((hin, win, _NCOMP[fmt]), _TYPES[tin])
    if tin == "GL_FLOAT":
        data[0, 0, 0] = 1.0                       # the top of the range too
    GL, GLU, _ = mesa.modules()
    with mesa.MesaSession(8, 8):
        ref = _scale(GL, GLU, fmt, win, hin, tin, data, wout, hout, tout, align)
    from phong.gl import _context

    pGL, pGLU, _ = phong_modules()
    _context.make_context(8, 8)
    try:
        got = _scale(pGL, pGLU, fmt, win, hin, tin, data, wout, hout, tout, align)
    finally:
        _context.set_current(None)
    assert got[0] == ref[0] == 0
    assert got[1] == ref[1]


def test_scale_image_errors_match_libglu(mesa_ok):
    GL, GLU, _ = mesa.modules()
    pGL, pGLU, _ = phong_modules()
    out = (ctypes.c_ubyte * 64)()
    data = np.zeros(16, np.uint8)
    cases = [(GL.GL_RGBA, -1, 2, GL.GL_UNSIGNED_BYTE, 2, 2, GL.GL_UNSIGNED_BYTE),
             (GL.GL_RGBA, 0, 2, 0x1234, 2, 2, GL.GL_UNSIGNED_BYTE),
             (0x1234, 2, 2, GL.GL_UNSIGNED_BYTE, 2, 2, GL.GL_UNSIGNED_BYTE),
             (GL.GL_RGBA, 2, 2, GL.GL_UNSIGNED_BYTE, 2, 2, 0x1234)]
    with mesa.MesaSession(8, 8):
        ref = [GLU.gluScaleImage(*c[:4], data, *c[4:], out) for c in cases]
    from phong.gl import _context

    _context.make_context(8, 8)
    try:
        got = [pGLU.gluScaleImage(*c[:4], data, *c[4:], out) for c in cases]
    finally:
        _context.set_current(None)
    assert got == ref == [100901, 0, 100900, 100900]


def _levels_1d(GL, GLU, build, image_of):
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    t = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_1D, t)
    rc = build(GL, GLU)
    return rc, image_of(GL)


def _mesa_images(target):
    def read(GL):
        out, level = {}, 0
        for level in range(12):
            w = int(GL.glGetTexLevelParameteriv(target, level, GL.GL_TEXTURE_WIDTH))
            if w == 0:
                continue
            h = int(GL.glGetTexLevelParameteriv(target, level, GL.GL_TEXTURE_HEIGHT))
            px = GL.glGetTexImage(target, level, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
            out[level] = np.frombuffer(px, np.uint8).reshape(h, w, 4)
        return out
    return read


def _phong_images(target):
    def read(GL):
        from phong.gl import _context, _texture

        tex = _texture.state(_context.current()).current(target)
        return {lv: np.rint(img.texels * 255).astype(np.uint8)
                for (tg, lv), img in sorted(tex.images.items()) if tg == target}
    return read


def _compare(build, target):
    GL, GLU, _ = mesa.modules()
    with mesa.MesaSession(8, 8):
        ref = _levels_1d(GL, GLU, build, _mesa_images(target))
    from phong.gl import _context

    pGL, pGLU, _ = phong_modules()
    _context.make_context(8, 8)
    try:
        got = _levels_1d(pGL, pGLU, build, _phong_images(target))
    finally:
        _context.set_current(None)
    assert got[0] == ref[0]
    assert sorted(got[1]) == sorted(ref[1])
    for level in ref[1]:
        g, r = got[1][level], ref[1][level]
        assert g.shape == r.shape, level
        assert np.array_equal(g, r), (level, np.abs(g.astype(int) - r.astype(int)).max())
    return ref


@pytest.mark.parametrize("w, fmt, tname", [(13, "GL_RGBA", "GL_UNSIGNED_BYTE"),
                                           (6, "GL_RGB", "GL_UNSIGNED_BYTE"),
                                           (16, "GL_RGBA", "GL_UNSIGNED_BYTE"),
                                           (9, "GL_RGBA", "GL_FLOAT"),
                                           (5, "GL_RGBA", "GL_UNSIGNED_SHORT")])
def test_build1d_mipmaps_match_libglu(mesa_ok, w, fmt, tname):
    data = _data((1, w, _NCOMP[fmt]), _TYPES[tname])

    def build(GL, GLU):
        return GLU.gluBuild1DMipmaps(GL.GL_TEXTURE_1D, _NCOMP[fmt], w, getattr(GL, fmt),
                                     getattr(GL, tname), data)
    ref = _compare(build, 0x0DE0)
    assert ref[0] == 0 and len(ref[1]) > 1


@pytest.mark.parametrize("w, level, base, mx", [(16, 0, 0, 4), (16, 1, 2, 3), (8, 0, 1, 1),
                                                (12, 0, 0, 2), (16, 0, 3, 2), (16, 2, 1, 3),
                                                (16, 0, 0, 9)])
def test_build1d_mipmap_levels_match_libglu(mesa_ok, w, level, base, mx):
    data = _data((1, w, 4), np.uint8)

    def build(GL, GLU):
        return GLU.gluBuild1DMipmapLevels(GL.GL_TEXTURE_1D, 4, w, GL.GL_RGBA,
                                          GL.GL_UNSIGNED_BYTE, level, base, mx, data)
    _compare(build, 0x0DE0)


@pytest.mark.parametrize("w, h, level, base, mx", [(16, 8, 0, 0, 4), (8, 8, 1, 2, 3),
                                                   (4, 16, 0, 1, 1), (12, 8, 0, 0, 2),
                                                   (8, 4, 0, 2, 1)])
def test_build2d_mipmap_levels_match_libglu(mesa_ok, w, h, level, base, mx):
    data = _data((h, w, 3), np.uint8)

    def build(GL, GLU):
        return GLU.gluBuild2DMipmapLevels(GL.GL_TEXTURE_2D, 3, w, h, GL.GL_RGB,
                                          GL.GL_UNSIGNED_BYTE, level, base, mx, data)
    _compare(build, 0x0DE1)


@pytest.mark.parametrize("name, ext, expect", [
    (b"GL_ARB_foo", b"GL_ARB_bar GL_ARB_foo GL_EXT_x", 1), (b"GL_ARB_fo", b"GL_ARB_foo", 0),
    (b"GL_ARB_foo", b"  GL_ARB_foo  ", 1), (b"GL_ARB_foo", b"", 0), (b"", b"a b", 0),
    (b"GL_ARB_foo", b"GL_ARB_foobar", 0), (b"a\tb", b"a\tb c", 1)])
def test_check_extension_matches_libglu(mesa_ok, name, ext, expect):
    _, GLU, _ = mesa.modules()
    _, pGLU, _ = phong_modules()
    ref = int(GLU.gluCheckExtension(name, ext))
    assert int(pGLU.gluCheckExtension(name, ext)) == ref == expect


def test_unproject4_matches_libglu(mesa_ok):
    _, GLU, _ = mesa.modules()
    _, pGLU, _ = phong_modules()
    for _ in range(200):
        model = _RNG.normal(size=16)
        proj = _RNG.normal(size=16)
        view = np.array([int(v) for v in _RNG.integers(-50, 400, 4)], np.int32)
        view[2:] = np.abs(view[2:]) + 1
        win = _RNG.normal(size=4) * 100
        near, far = float(_RNG.random()), float(_RNG.random() + 1)
        ref = GLU.gluUnProject4(*win, model, proj, view, near, far)
        got = pGLU.gluUnProject4(*win, model, proj, view, near, far)
        assert got == ref
    singular = np.zeros(16)
    with pytest.raises(ValueError):
        pGLU.gluUnProject4(1.0, 2.0, 0.5, 1.0, singular, np.eye(4).ravel(), [0, 0, 8, 8])
    with pytest.raises(ValueError):
        GLU.gluUnProject4(1.0, 2.0, 0.5, 1.0, singular, np.eye(4).ravel(),
                          np.array([0, 0, 8, 8], np.int32))


def test_project_unproject_match_libglu(mesa_ok):
    _, GLU, _ = mesa.modules()
    _, pGLU, _ = phong_modules()
    for _ in range(200):
        model, proj = _RNG.normal(size=16), _RNG.normal(size=16)
        view = np.array([int(v) for v in _RNG.integers(-50, 400, 4)], np.int32)
        view[2:] = np.abs(view[2:]) + 1
        obj = _RNG.normal(size=3) * 10
        assert pGLU.gluProject(*obj, model, proj, view) == GLU.gluProject(*obj, model, proj,
                                                                          view)
        win = _RNG.normal(size=3) * 100
        assert pGLU.gluUnProject(*win, model, proj, view) == GLU.gluUnProject(
            *win, model, proj, view)


def test_scale_image_random_sizes_match_libglu(mesa_ok):
    """60 random sizes, formats and types (enlarging, shrinking, mixed)."""
    rng = np.random.default_rng(5)
    fmts, types = list(_NCOMP), list(_TYPES)
    GL, GLU, _ = mesa.modules()
    pGL, pGLU, _ = phong_modules()
    from phong.gl import _context

    for _ in range(60):
        fmt = fmts[rng.integers(len(fmts))]
        tin, tout = types[rng.integers(len(types))], types[rng.integers(len(types))]
        win, hin, wout, hout = (int(x) for x in rng.integers(1, 40, 4))
        data = _data((hin, win, _NCOMP[fmt]), _TYPES[tin])
        align = int(rng.choice([1, 2, 4, 8]))
        with mesa.MesaSession(8, 8):
            ref = _scale(GL, GLU, fmt, win, hin, tin, data, wout, hout, tout, align)
        _context.make_context(8, 8)
        try:
            got = _scale(pGL, pGLU, fmt, win, hin, tin, data, wout, hout, tout, align)
        finally:
            _context.set_current(None)
        assert got == ref, (fmt, win, hin, tin, wout, hout, tout, align)


def test_build2d_random_npot_sizes_match_libglu(mesa_ok):
    """gluBuild2DMipmaps of 25 random sizes up to 70 × 70 (8-bit RGBA, BGRA, RGB; Mesa's
    glGetTexImage reads luminance as (L, 0, 0, A): test_mipmaps.py covers it)."""
    rng = np.random.default_rng(9)
    for _ in range(25):
        w, h = (int(x) for x in rng.integers(1, 71, 2))
        fmt = ["GL_RGBA", "GL_BGRA", "GL_RGB"][int(rng.integers(3))]
        n = _NCOMP[fmt]
        data = _data((h, w, n), np.uint8)

        def build(GL, GLU, w=w, h=h, fmt=fmt, n=n, data=data):
            return GLU.gluBuild2DMipmaps(GL.GL_TEXTURE_2D, n, w, h, getattr(GL, fmt),
                                         GL.GL_UNSIGNED_BYTE, data)
        _compare(build, 0x0DE1)
