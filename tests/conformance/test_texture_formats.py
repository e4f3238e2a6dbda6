"""Internal formats of other than 8 bits per channel against Mesa (docs/GL-SEMANTICS.md
§27): the format llvmpipe picks (glGetTexLevelParameter sizes, for every internal format
× client format × type), the values it stores (glGetTexImage as GL_FLOAT,
GL_UNSIGNED_SHORT and GL_UNSIGNED_BYTE after uploads of random unsigned bytes, shorts,
floats and packed pixels), and textured quads drawn from them."""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from phong.conformance.runner import phong_modules
from phong.reference import mesa

WIDE = ("GL_RGB10_A2 GL_RGBA12 GL_RGBA16 GL_RGB16 GL_LUMINANCE16 GL_LUMINANCE16_ALPHA16 "
        "GL_ALPHA16 GL_INTENSITY16 GL_RGB10 GL_RGB12 GL_R3_G3_B2 GL_RGB4 GL_RGB5 GL_RGBA4 "
        "GL_RGB5_A1 GL_RGBA2 GL_ALPHA12 GL_LUMINANCE12 GL_INTENSITY12 GL_LUMINANCE4_ALPHA4 "
        "GL_LUMINANCE12_ALPHA4 GL_LUMINANCE12_ALPHA12 GL_ALPHA4 GL_LUMINANCE6_ALPHA2 "
        "GL_RGB8 GL_RGBA8").split()
UNSIZED = "GL_RGB GL_RGBA GL_ALPHA GL_LUMINANCE GL_LUMINANCE_ALPHA GL_INTENSITY".split()
CLIENT = "GL_RGBA GL_BGRA GL_RGB GL_ALPHA GL_LUMINANCE GL_LUMINANCE_ALPHA".split()
TYPES = ("GL_UNSIGNED_BYTE GL_UNSIGNED_SHORT GL_SHORT GL_FLOAT GL_UNSIGNED_BYTE_3_3_2 "
         "GL_UNSIGNED_SHORT_5_6_5 GL_UNSIGNED_SHORT_5_6_5_REV GL_UNSIGNED_SHORT_4_4_4_4 "
         "GL_UNSIGNED_SHORT_4_4_4_4_REV GL_UNSIGNED_SHORT_5_5_5_1 "
         "GL_UNSIGNED_SHORT_1_5_5_5_REV GL_UNSIGNED_INT_10_10_10_2 "
         "GL_UNSIGNED_INT_2_10_10_10_REV").split()
SIZES = ("GL_TEXTURE_RED_SIZE GL_TEXTURE_GREEN_SIZE GL_TEXTURE_BLUE_SIZE GL_TEXTURE_ALPHA_SIZE "
         "GL_TEXTURE_LUMINANCE_SIZE GL_TEXTURE_INTENSITY_SIZE").split()
NCOMP = {"GL_RGBA": 4, "GL_BGRA": 4, "GL_RGB": 3, "GL_ALPHA": 1, "GL_LUMINANCE": 1,
         "GL_LUMINANCE_ALPHA": 2}
DTYPE = {"GL_UNSIGNED_BYTE": np.uint8, "GL_UNSIGNED_SHORT": np.uint16, "GL_SHORT": np.int16,
         "GL_FLOAT": np.float32}


def _in_phong(fn, w=16, h=16):
    from phong.gl import _context

    gl_p, glu_p, _glut = phong_modules()
    ctx = _context.make_context(w, h, False)
    try:
        return fn(gl_p, glu_p, ctx)
    finally:
        _context.set_current(None)


def _in_mesa(fn, w=16, h=16):
    gl_m, glu_m, _glut = mesa.modules()
    with mesa.MesaSession(w, h) as s:
        return fn(gl_m, glu_m, s)


def _data(fmt: str, type_: str, n: int, seed: int):
    rng = np.random.default_rng(seed)
    if type_ in DTYPE:
        dt = DTYPE[type_]
        if dt == np.float32:
            # values on and beside the 10/16-bit levels, and outside [0, 1]
            v = rng.integers(-200, 65535 + 200, n * NCOMP[fmt]) / 65535.0
            return v.astype(np.float32)
        info = np.iinfo(dt)
        return rng.integers(info.min, info.max, n * NCOMP[fmt], endpoint=True).astype(dt)
    big = "INT" in type_
    return rng.integers(0, 2 ** (32 if big else 16) - 1 if "BYTE" not in type_ else 255, n,
                        endpoint=True).astype(np.uint32 if big else
                                             (np.uint8 if "BYTE" in type_ else np.uint16))


def _upload_and_query(GL, internal, fmt, type_, data, w, h):
    t = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, t)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    iv = int(internal) if internal.isdigit() else getattr(GL, internal)
    try:
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, iv, w, h, 0, getattr(GL, fmt), getattr(GL, type_),
                        data)
    except Exception as e:   # GLError: its code
        return ("error", int(getattr(e, "err", -1)))
    sizes = tuple(int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, 0, getattr(GL, p)))
                  for p in SIZES)
    reads = {}
    for rf in ("GL_RGBA", "GL_LUMINANCE_ALPHA", "GL_ALPHA"):
        for rt in ("GL_FLOAT", "GL_UNSIGNED_SHORT", "GL_UNSIGNED_BYTE"):
            out = GL.glGetTexImage(GL.GL_TEXTURE_2D, 0, getattr(GL, rf), getattr(GL, rt))
            reads[rf, rt] = (np.frombuffer(out, np.uint8) if isinstance(out, bytes)
                             else np.asarray(out).ravel())
    GL.glDeleteTextures([t])
    return sizes, reads


def _compare(internal, fmt, type_, seed=0, w=7, h=3):
    data = _data(fmt, type_, w * h, seed)
    ref = _in_mesa(lambda GL, _u, _s: _upload_and_query(GL, internal, fmt, type_, data, w, h))
    got = _in_phong(lambda GL, _u, _c: _upload_and_query(GL, internal, fmt, type_, data, w, h))
    if ref[0] == "error":
        assert got == ref
        return
    assert got[0] == ref[0], f"sizes {got[0]} != Mesa {ref[0]}"
    for key, r in ref[1].items():
        g = got[1][key]
        assert g.dtype == r.dtype and g.shape == r.shape, key
        bad = np.flatnonzero(g != r)
        assert bad.size == 0, (f"{key}: {bad.size} of {r.size} differ, e.g. phong "
                               f"{g[bad[:4]]} Mesa {r[bad[:4]]}")


@pytest.mark.parametrize("type_", ["GL_UNSIGNED_BYTE", "GL_UNSIGNED_SHORT", "GL_FLOAT"])
@pytest.mark.parametrize("internal", WIDE)
def test_wide_formats_store_as_mesa(mesa_ok, internal, type_):
    _compare(internal, "GL_RGBA", type_)


@pytest.mark.parametrize("type_", TYPES)
@pytest.mark.parametrize("fmt", CLIENT)
@pytest.mark.parametrize("internal", UNSIZED)
def test_unsized_formats_pick_as_mesa(mesa_ok, internal, fmt, type_):
    _compare(internal, fmt, type_, seed=1)


def _draw(GL, internal, fmt, type_, data, w, h, filt, env, wrap="GL_REPEAT"):
    t = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, t)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    iv = getattr(GL, internal)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, iv, w, h, 0, getattr(GL, fmt), getattr(GL, type_), data)
    f = getattr(GL, filt)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, f)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, f)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, getattr(GL, env))
    for p in (GL.GL_TEXTURE_WRAP_S, GL.GL_TEXTURE_WRAP_T):
        GL.glTexParameteri(GL.GL_TEXTURE_2D, p, getattr(GL, wrap))
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-1, 1, -1, 1, 1, 20)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glColor4f(0.9, 0.7, 0.5, 0.8)
    GL.glBegin(GL.GL_QUADS)
    for s, t_, x, y, z in ((0, 0, -1, -1, -1.2), (1, 0, 1, -1, -1.2), (1, 1, 1, 1, -3),
                           (0, 1, -1, 1, -3)):
        GL.glTexCoord2f(s, t_)
        GL.glVertex3f(x * abs(z), y * abs(z), z)
    GL.glEnd()


def draw_diff(internal, fmt, type_, filt, env, seed=0, w=8, h=8, size=48, wrap="GL_REPEAT"):
    """(pixels differing, max |Δ|) of the textured quad, phong against Mesa."""
    data = _data(fmt, type_, w * h, seed)

    def mesa_side(GL, _u, s):
        _draw(GL, internal, fmt, type_, data, w, h, filt, env, wrap)
        return s.read()[0]

    def phong_side(GL, _u, ctx):
        _draw(GL, internal, fmt, type_, data, w, h, filt, env, wrap)
        return ctx.read_rgba()[::-1]

    ref = _in_mesa(mesa_side, size, size)
    img = _in_phong(phong_side, size, size)
    d = np.abs(img.astype(int) - ref.astype(int)).max(-1)
    return int((d > 0).sum()), int(d.max())


@pytest.mark.parametrize("env", ["GL_REPLACE", "GL_MODULATE"])
@pytest.mark.parametrize("internal", WIDE)
def test_nearest_draws_as_mesa(mesa_ok, internal, env):
    """NEAREST: 10/12/16-bit textures sampled in float from their stored values, the
    narrower ones through the 8-bit sampler's expansion: every pixel equal."""
    assert draw_diff(internal, "GL_RGBA", "GL_UNSIGNED_SHORT", "GL_NEAREST", env) == (0, 0)


@pytest.mark.parametrize("wrap", ["GL_REPEAT", "GL_CLAMP"])
@pytest.mark.parametrize("env", ["GL_REPLACE", "GL_MODULATE"])
@pytest.mark.parametrize("internal", WIDE)
def test_linear_draws_as_mesa(mesa_ok, internal, env, wrap):
    """LINEAR: through the 8-bit sampler (REPEAT, at most 8 bits) every pixel equal;
    through the float one (wide formats, or GL_CLAMP) at most 8 of 2 304 pixels one level
    off (max |Δ| 1) — the float sampler's own ties at texel boundaries, which an RGBA8
    texture under GL_MIRRORED_REPEAT shows on this quad too (docs/GL-SEMANTICS.md §27)."""
    n, worst = draw_diff(internal, "GL_RGBA", "GL_UNSIGNED_SHORT", "GL_LINEAR", env,
                         wrap=wrap)
    from phong.gl import _constants as C
    from phong.gl import _texture

    wide = any(b > 8 for b in _texture.storage_bits(int(getattr(C, internal))))
    floats = wide or wrap != "GL_REPEAT"   # llvmpipe's float sampler
    assert (n, worst) == (0, 0) or (floats and n <= 8 and worst == 1), (n, worst)


PACKED = [t for t in TYPES if t not in DTYPE]


@settings(max_examples=150, deadline=None, suppress_health_check=list(HealthCheck))
@given(internal=st.sampled_from(WIDE + UNSIZED), type_=st.sampled_from(TYPES),
       seed=st.integers(0, 2 ** 32 - 1), w=st.integers(1, 9), h=st.integers(1, 5))
def test_random_texels_store_as_mesa(mesa_ok, internal, type_, seed, w, h):
    fmt = ("GL_RGB" if type_ in ("GL_UNSIGNED_BYTE_3_3_2", "GL_UNSIGNED_SHORT_5_6_5",
                                 "GL_UNSIGNED_SHORT_5_6_5_REV")
           else "GL_RGBA" if type_ in PACKED else
           ["GL_RGBA", "GL_RGB", "GL_LUMINANCE_ALPHA", "GL_LUMINANCE", "GL_ALPHA"][seed % 5])
    _compare(internal, fmt, type_, seed=seed, w=w, h=h)


def _sub(GL, internal, data, part):
    t = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, t)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, getattr(GL, internal), 6, 4, 0, GL.GL_RGBA,
                    GL.GL_UNSIGNED_SHORT, data)
    GL.glTexSubImage2D(GL.GL_TEXTURE_2D, 0, 1, 1, 3, 2, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, part)
    return np.asarray(GL.glGetTexImage(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA,
                                       GL.GL_UNSIGNED_SHORT)).ravel()


@pytest.mark.parametrize("internal", ["GL_RGBA16", "GL_RGB10_A2", "GL_RGB5", "GL_LUMINANCE16"])
def test_sub_image_keeps_the_format(mesa_ok, internal):
    data = _data("GL_RGBA", "GL_UNSIGNED_SHORT", 24, 5)
    part = _data("GL_RGBA", "GL_UNSIGNED_BYTE", 6, 6)
    ref = _in_mesa(lambda GL, _u, _s: _sub(GL, internal, data, part))
    got = _in_phong(lambda GL, _u, _c: _sub(GL, internal, data, part))
    assert np.array_equal(got, ref)
