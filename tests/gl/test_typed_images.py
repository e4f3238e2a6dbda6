"""PyOpenGL's typed conveniences (phong.gl._typed) against PyOpenGL 4.0 on Mesa llvmpipe:
the same calls on both, compared result for result (texture sizes from the array's
shape, the texels read back, the pack state PyOpenGL sets, error codes, images)."""

import numpy as np
import pytest

import phong.gl
from phong.gl import _typed
from phong.gl.GL import *

SUF = [s for s, _ in _typed.SUFFIXES]
RNG = np.random.default_rng(18)


def _pixels(suffix, shape):
    dt = np.dtype(_typed.DTYPES[dict(_typed.SUFFIXES)[suffix]])
    if dt.kind == "f":
        return RNG.uniform(-0.2, 1.2, shape).astype(dt)
    info = np.iinfo(dt)
    return RNG.integers(info.min, int(info.max) + 1, shape, dtype=np.int64).astype(dt)


CASES = {s: {"1d": _pixels(s, (5, 4)), "2d": _pixels(s, (3, 5, 4)),
             "2dl": _pixels(s, (4, 2)), "3d": _pixels(s, (2, 3, 4, 4)),
             "sub2": _pixels(s, (2, 2, 3)), "sub1": _pixels(s, (2, 4)),
             "sub3": _pixels(s, (1, 2, 1, 4)), "draw": _pixels(s, (6, 5, 4))} for s in SUF}


def err(GL, f, *a):
    try:
        f(*a)
        return int(GL.glGetError())
    except Exception as e:   # GLError from either
        GL.glGetError()
        return int(getattr(e, "err", -1))


def program(GL):
    """Every typed call; what each leaves (sizes, texels, pack state, errors)."""
    out = []
    T2, T1, T3 = GL.GL_TEXTURE_2D, GL.GL_TEXTURE_1D, GL.GL_TEXTURE_3D
    lvl = GL.glGetTexLevelParameteriv
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)   # tight RGB rows (GL would read past them)
    for s in SUF:
        c = CASES[s]
        # unsized formats from 16-bit data: Mesa stores 16 bits, phong 8 (§25); sized here
        rgba, lum = ((GL.GL_RGBA8, GL.GL_LUMINANCE8) if s == "us" else
                     (GL.GL_RGBA, GL.GL_LUMINANCE))
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 4)
        GL.glPixelStorei(GL.GL_PACK_ROW_LENGTH, 3)
        getattr(GL, f"glTexImage2D{s}")(T2, 0, rgba, 0, GL.GL_RGBA, c["2d"])
        out.append((s, "pack", int(GL.glGetIntegerv(GL.GL_PACK_ALIGNMENT)),
                    int(GL.glGetIntegerv(GL.GL_PACK_ROW_LENGTH)),
                    int(GL.glGetIntegerv(GL.GL_UNPACK_ALIGNMENT))))
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 4)
        GL.glPixelStorei(GL.GL_PACK_ROW_LENGTH, 0)   # (phong packs glGetTexImage tightly)
        out.append((s, "2d", int(lvl(T2, 0, GL.GL_TEXTURE_WIDTH)),
                    int(lvl(T2, 0, GL.GL_TEXTURE_HEIGHT))))
        out.append((s, "2d texels", np.asarray(GL.glGetTexImagef(T2, 0, GL.GL_RGBA))))
        getattr(GL, f"glTexSubImage2D{s}")(T2, 0, 1, 2, GL.GL_RGB, c["sub2"])
        out.append((s, "sub2", np.asarray(GL.glGetTexImageub(T2, 0, GL.GL_RGBA,
                                                               outputType=None))))
        getattr(GL, f"glTexImage2D{s}")(T2, 0, lum, 0, GL.GL_LUMINANCE, c["2dl"])
        out.append((s, "2dl", np.asarray(GL.glGetTexImageus(T2, 0, GL.GL_LUMINANCE))))
        getattr(GL, f"glTexImage1D{s}")(T1, 0, rgba, 0, GL.GL_RGBA, c["1d"])
        GL.glPixelStorei(GL.GL_PACK_ROW_LENGTH, 3)
        getattr(GL, f"glTexImage1D{s}")(T1, 0, rgba, 0, GL.GL_RGBA, c["1d"])
        out.append((s, "1d", int(lvl(T1, 0, GL.GL_TEXTURE_WIDTH)),
                    int(GL.glGetIntegerv(GL.GL_PACK_ROW_LENGTH))))
        getattr(GL, f"glTexSubImage1D{s}")(T1, 0, 2, GL.GL_RGBA, c["sub1"])
        out.append((s, "1d texels", np.asarray(GL.glGetTexImagei(T1, 0, GL.GL_RGBA))))
        getattr(GL, f"glTexImage3D{s}")(T3, 0, rgba, 0, GL.GL_RGBA, c["3d"])
        out.append((s, "3d", int(lvl(T3, 0, GL.GL_TEXTURE_WIDTH)),
                    int(lvl(T3, 0, GL.GL_TEXTURE_HEIGHT)), int(lvl(T3, 0, GL.GL_TEXTURE_DEPTH))))
        getattr(GL, f"glTexSubImage3D{s}")(T3, 0, 1, 0, 1, GL.GL_RGBA, c["sub3"])
        out.append((s, "3d texels", np.asarray(GL.glGetTexImages(T3, 0, GL.GL_RGBA))))
        out.append((s, "3d bytes", GL.glGetTexImageub(T3, 0, GL.GL_BGRA)))
        out.append((s, "err sub oob", err(GL, getattr(GL, f"glTexSubImage2D{s}"), T2, 0, 3, 0,
                                          GL.GL_LUMINANCE, c["sub2"][..., 0])))
        out.append((s, "err level", err(GL, getattr(GL, f"glTexImage2D{s}"), T2, -1, GL.GL_RGBA,
                                        0, GL.GL_RGBA, c["2d"])))
    out.append(("getd", err(GL, GL.glGetTexImaged, T2, 0, GL.GL_RGBA)))
    out.append(("getb", np.asarray(GL.glGetTexImageb(T2, 0, GL.GL_RGBA))))
    # (a luminance texture's alpha 1 as GL_UNSIGNED_INT: Mesa gives 0, phong 2^32 − 1; §25)
    out.append(("getui", np.asarray(GL.glGetTexImageui(T2, 0, GL.GL_RGB))))
    GL.glTexImage2Dub(T2, 0, GL.GL_RGBA8, 0, GL.GL_RGBA, CASES["ub"]["2d"])
    out.append(("getla", np.asarray(GL.glGetTexImageus(T2, 0, GL.GL_LUMINANCE_ALPHA)),
                np.asarray(GL.glGetTexImagef(T2, 0, GL.GL_LUMINANCE))))
    for pname, v in ((GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST), (GL.GL_TEXTURE_MAX_LOD, 3.5),
                     (GL.GL_TEXTURE_BORDER_COLOR, [0.25, 0.5, 2.0, -1.0])):
        GL.glTexParameter(T2, pname, v)
    out.append(("param", np.asarray(GL.glGetTexParameterfv(T2, GL.GL_TEXTURE_MIN_FILTER)),
                np.asarray(GL.glGetTexParameterfv(T2, GL.GL_TEXTURE_MAX_LOD)),
                np.asarray(GL.glGetTexParameterfv(T2, GL.GL_TEXTURE_BORDER_COLOR))))
    out.append(("param err", err(GL, GL.glTexParameter, T2, GL.GL_TEXTURE_WRAP_S, 7)))
    return out


def draw_pixels(s):
    def draw(GL):
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        GL.glRasterPos2f(-0.9, -0.9)
        getattr(GL, f"glDrawPixels{s}")(GL.GL_RGBA, CASES[s]["draw"])
        GL.glRasterPos2f(0.1, -0.2)
        getattr(GL, f"glDrawPixels{s}")(GL.GL_LUMINANCE, CASES[s]["draw"][..., 1])
    return draw


def _same(a, b):
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a, b = np.asarray(a), np.asarray(b)
        return a.dtype == b.dtype and a.shape == b.shape and np.array_equal(a, b)
    return a == b


@pytest.fixture(scope="module")
def results():
    from phong.reference import mesa

    ok, why = mesa.available()
    if not ok:
        pytest.fail(f"Mesa llvmpipe reference unavailable: {why}", pytrace=False)
    with mesa.MesaSession(8, 8):
        gl, _, _ = mesa.modules()
        theirs = program(gl)
    phong.gl.Context(8, 8)
    ours = program(phong.gl.GL)
    phong.gl.set_current(None)
    return ours, theirs


def test_typed_calls_as_pyopengl_on_mesa(results):
    ours, theirs = results
    assert len(ours) == len(theirs)
    bad = [(o[:2], o, t) for o, t in zip(ours, theirs, strict=True)
           if len(o) != len(t) or not all(_same(x, y) for x, y in zip(o, t, strict=False))]
    assert not bad, bad[:3]


@pytest.mark.parametrize("s", SUF)
def test_draw_pixels_typed_as_mesa(both, s):
    ours, theirs = both(draw_pixels(s), 24, 24)
    assert np.array_equal(ours, theirs)


def test_typed_pointers_widen_bytes(ctx):
    v = np.array([[1, 2, 3], [-4, 5, -6]], np.int8)
    glVertexPointerb(v)
    assert glGetIntegerv(GL_VERTEX_ARRAY_TYPE) == GL_INT
    assert glGetIntegerv(GL_VERTEX_ARRAY_SIZE) == 3
    glTexCoordPointerb(np.array([[1, 2, 3, 4]], np.int8))
    assert glGetIntegerv(GL_TEXTURE_COORD_ARRAY_TYPE) == GL_INT
    assert glGetIntegerv(GL_TEXTURE_COORD_ARRAY_SIZE) == 4
