"""Compressed textures against Mesa (GL 2.1 §3.8.3; docs/GL-SEMANTICS.md §27): S3TC
DXT1 RGB / RGBA, DXT3, DXT5, RGTC1 / RGTC2 and LATC1 / LATC2 blocks decoded as llvmpipe
decodes them (glGetTexImage), sampled as it samples them (textured quads, NEAREST and
LINEAR), replaced by glCompressedTexSubImage2D, returned by glGetCompressedTexImage byte
for byte, and every error Mesa raises for the measured misuses."""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from phong.conformance.runner import phong_modules
from phong.reference import mesa

FORMATS = {0x83F0: 8, 0x83F1: 8, 0x83F2: 16, 0x83F3: 16, 0x8DBB: 8, 0x8DBD: 16, 0x8C70: 8,
           0x8C72: 16}
SIZES = ("GL_TEXTURE_RED_SIZE GL_TEXTURE_GREEN_SIZE GL_TEXTURE_BLUE_SIZE GL_TEXTURE_ALPHA_SIZE "
         "GL_TEXTURE_LUMINANCE_SIZE GL_TEXTURE_INTENSITY_SIZE GL_TEXTURE_INTERNAL_FORMAT "
         "GL_TEXTURE_COMPRESSED GL_TEXTURE_COMPRESSED_IMAGE_SIZE").split()


def _in_phong(fn, w=16, h=16):
    from phong.gl import _context

    gl_p, glu_p, _glut = phong_modules()
    ctx = _context.make_context(w, h, False)
    try:
        return fn(gl_p, ctx)
    finally:
        _context.set_current(None)


def _in_mesa(fn, w=16, h=16):
    gl_m, _glu, _glut = mesa.modules()
    with mesa.MesaSession(w, h) as s:
        return fn(gl_m, s)


def _blocks(fmt, w, h, seed):
    """Random blocks, half of them with the end points swapped so both orders of c0 / c1
    (and of a0 / a1) occur."""
    n = FORMATS[fmt]
    nb = ((w + 3) // 4) * ((h + 3) // 4)
    rng = np.random.default_rng(seed)
    b = rng.integers(0, 256, (nb, n), dtype=np.uint8)
    flip = rng.random(nb) < 0.5
    for off in range(0, n, 8):
        lo = off if (fmt in (0x83F0, 0x83F1) or off == 8) else off
        if fmt in (0x83F0, 0x83F1) or (fmt in (0x83F2, 0x83F3) and off == 8):
            b[flip, lo:lo + 4] = b[flip][:, [lo + 2, lo + 3, lo, lo + 1]]
        else:
            b[flip, lo:lo + 2] = b[flip][:, [lo + 1, lo]]
    return b.reshape(-1)


def _upload(GL, fmt, w, h, data):
    t = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, t)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    GL.glCompressedTexImage2D(GL.GL_TEXTURE_2D, 0, fmt, w, h, 0, data)
    q = tuple(int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, 0, getattr(GL, p)))
              for p in SIZES)
    back = np.zeros(data.size, np.uint8)
    GL.glGetCompressedTexImage(GL.GL_TEXTURE_2D, 0, back)
    texels = np.frombuffer(GL.glGetTexImage(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA,
                                            GL.GL_UNSIGNED_BYTE), np.uint8)
    return q, back, texels


@settings(max_examples=60, deadline=None, suppress_health_check=list(HealthCheck))
@given(fmt=st.sampled_from(sorted(FORMATS)), w=st.integers(1, 13), h=st.integers(1, 13),
       seed=st.integers(0, 2 ** 32 - 1))
def test_blocks_decode_as_mesa(mesa_ok, fmt, w, h, seed):
    data = _blocks(fmt, w, h, seed)
    ref = _in_mesa(lambda GL, _s: _upload(GL, fmt, w, h, data))
    got = _in_phong(lambda GL, _c: _upload(GL, fmt, w, h, data))
    assert got[0] == ref[0], "level parameters"
    assert np.array_equal(got[1], data) and np.array_equal(ref[1], data), "round trip"
    bad = np.flatnonzero(got[2] != ref[2])
    assert bad.size == 0, f"{bad.size} bytes differ: phong {got[2][bad[:8]]} Mesa {ref[2][bad[:8]]}"


def _quad(GL, min_filter, mag_filter, env, far=-3):
    """The bound 2D texture on a quad in perspective, from z = −1.2 to ``far``."""
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, getattr(GL, min_filter))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, getattr(GL, mag_filter))
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, getattr(GL, env))
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-1, 1, -1, 1, 1, 20)
    GL.glColor4f(0.9, 0.7, 0.5, 0.8)
    GL.glBegin(GL.GL_QUADS)
    for s, t_, x, y, z in ((0, 0, -1, -1, -1.2), (1, 0, 1, -1, -1.2), (1, 1, 1, 1, far),
                           (0, 1, -1, 1, far)):
        GL.glTexCoord2f(s, t_)
        GL.glVertex3f(x * abs(z), y * abs(z), z)
    GL.glEnd()


def _draw(GL, fmt, w, h, data, filt, env):
    t = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, t)
    GL.glCompressedTexImage2D(GL.GL_TEXTURE_2D, 0, fmt, w, h, 0, data)
    _quad(GL, filt, filt, env)


@pytest.mark.parametrize("env", ["GL_REPLACE", "GL_MODULATE"])
@pytest.mark.parametrize("filt", ["GL_NEAREST", "GL_LINEAR"])
@pytest.mark.parametrize("fmt", sorted(FORMATS))
def test_compressed_textures_draw_as_mesa(mesa_ok, fmt, filt, env):
    data = _blocks(fmt, 8, 8, fmt)

    def mesa_side(GL, s):
        _draw(GL, fmt, 8, 8, data, filt, env)
        return s.read()[0]

    def phong_side(GL, ctx):
        _draw(GL, fmt, 8, 8, data, filt, env)
        return ctx.read_rgba()[::-1]

    ref = _in_mesa(mesa_side, 48, 48)
    img = _in_phong(phong_side, 48, 48)
    d = np.abs(img.astype(int) - ref.astype(int)).max(-1)
    assert d.max() == 0, f"{int((d > 0).sum())} px differ (max {d.max()})"


def _sub(GL, fmt, data, part, x, y, w, h):
    t = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, t)
    GL.glCompressedTexImage2D(GL.GL_TEXTURE_2D, 0, fmt, 10, 9, 0, data)
    GL.glCompressedTexSubImage2D(GL.GL_TEXTURE_2D, 0, x, y, w, h, fmt, part)
    back = np.zeros(data.size, np.uint8)
    GL.glGetCompressedTexImage(GL.GL_TEXTURE_2D, 0, back)
    return back, np.frombuffer(GL.glGetTexImage(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA,
                                                GL.GL_UNSIGNED_BYTE), np.uint8)


@pytest.mark.parametrize("rect", [(0, 0, 4, 4), (4, 4, 6, 5), (8, 0, 2, 9), (0, 8, 10, 1)])
@pytest.mark.parametrize("fmt", [0x83F0, 0x83F3, 0x8DBD])
def test_sub_images_replace_blocks_as_mesa(mesa_ok, fmt, rect):
    x, y, w, h = rect
    data = _blocks(fmt, 10, 9, 1)
    part = _blocks(fmt, w, h, 2)
    ref = _in_mesa(lambda GL, _s: _sub(GL, fmt, data, part, x, y, w, h))
    got = _in_phong(lambda GL, _c: _sub(GL, fmt, data, part, x, y, w, h))
    assert np.array_equal(got[0], ref[0]) and np.array_equal(got[1], ref[1])


def _errors(GL):
    from OpenGL import error as oe

    from phong.gl._errors import GLError

    def code(f, *a):
        try:
            f(*a)
        except (oe.GLError, GLError) as e:
            return int(e.err)
        return 0

    d = np.zeros(64, np.uint8)
    t2, f = GL.GL_TEXTURE_2D, 0x83F0
    out = {
        "size mismatch": code(GL.glCompressedTexImage2D, t2, 0, f, 8, 8, 0, d[:31]),
        "uncompressed format": code(GL.glCompressedTexImage2D, t2, 0, GL.GL_RGBA, 8, 8, 0, d[:32]),
        "generic format": code(GL.glCompressedTexImage2D, t2, 0, GL.GL_COMPRESSED_RGB, 8, 8, 0,
                               d[:32]),
        "unknown format": code(GL.glCompressedTexImage2D, t2, 0, 0x1234, 8, 8, 0, d[:32]),
        "border": code(GL.glCompressedTexImage2D, t2, 0, f, 8, 8, 1, d[:32]),
        "negative width": code(GL.glCompressedTexImage2D, t2, 0, f, -8, 8, 0, d[:32]),
        "1D target": code(GL.glCompressedTexImage2D, GL.GL_TEXTURE_1D, 0, f, 8, 8, 0, d[:32]),
        "npot": code(GL.glCompressedTexImage2D, t2, 0, f, 6, 5, 0, d[:32]),
        "1x1": code(GL.glCompressedTexImage2D, t2, 0, f, 1, 1, 0, d[:8]),
        "1D": code(GL.glCompressedTexImage1D, GL.GL_TEXTURE_1D, 0, f, 8, 0, d[:16]),
        "3D": code(GL.glCompressedTexImage3D, GL.GL_TEXTURE_3D, 0, f, 8, 8, 1, 0, d[:32]),
        "3D rgtc": code(GL.glCompressedTexImage3D, GL.GL_TEXTURE_3D, 0, 0x8DBB, 8, 8, 1, 0,
                        d[:32]),
        "cube face": code(GL.glCompressedTexImage2D, GL.GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, f, 8,
                          8, 0, d[:32]),
        "level -1": code(GL.glCompressedTexImage2D, t2, -1, f, 8, 8, 0, d[:32]),
    }
    GL.glCompressedTexImage2D(t2, 0, f, 8, 8, 0, d[:32])
    sub = GL.glCompressedTexSubImage2D
    out.update({
        "sub": code(sub, t2, 0, 4, 4, 4, 4, f, d[:8]),
        "sub offset 2": code(sub, t2, 0, 2, 0, 4, 4, f, d[:8]),
        "sub width 3": code(sub, t2, 0, 0, 0, 3, 4, f, d[:8]),
        "sub other format": code(sub, t2, 0, 0, 0, 4, 4, 0x83F3, d[:16]),
        "sub size mismatch": code(sub, t2, 0, 0, 0, 4, 4, f, d[:9]),
        "sub outside": code(sub, t2, 0, 8, 0, 4, 4, f, d[:8]),
        "sub undefined level": code(sub, t2, 1, 0, 0, 4, 4, f, d[:8]),
        "sub 1D": code(GL.glCompressedTexSubImage1D, GL.GL_TEXTURE_1D, 0, 0, 4, f, d[:8]),
    })
    GL.glTexImage2D(t2, 0, GL.GL_RGBA, 8, 8, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, d)
    out["sub into uncompressed"] = code(sub, t2, 0, 0, 0, 4, 4, f, d[:8])
    out["get of uncompressed"] = code(GL.glGetCompressedTexImage, t2, 0, d)
    out["image size of uncompressed"] = code(GL.glGetTexLevelParameteriv, t2, 0,
                                             GL.GL_TEXTURE_COMPRESSED_IMAGE_SIZE)
    out["compressed of uncompressed"] = int(GL.glGetTexLevelParameteriv(
        t2, 0, GL.GL_TEXTURE_COMPRESSED))
    return out


def test_errors_as_mesa(mesa_ok):
    ref = _in_mesa(lambda GL, _s: _errors(GL))
    got = _in_phong(lambda GL, _c: _errors(GL))
    assert got == ref


def test_listed_formats_are_mesa_s_that_phong_decodes(mesa_ok):
    def listed(GL, _x):
        n = int(GL.glGetIntegerv(GL.GL_NUM_COMPRESSED_TEXTURE_FORMATS))
        return n, [int(v) for v in np.ravel(GL.glGetIntegerv(GL.GL_COMPRESSED_TEXTURE_FORMATS))]

    n_m, ref = _in_mesa(listed)
    n_p, got = _in_phong(listed)
    assert n_m == len(ref) and n_p == len(got) == 3
    assert got == [f for f in ref if f in FORMATS]


# --- images Mesa compresses itself (phong.gl._compressed_pack) ----------------------------

GENERIC = {"GL_COMPRESSED_RGB": ("GL_RGB", 3), "GL_COMPRESSED_RGBA": ("GL_RGBA", 4),
           "GL_COMPRESSED_LUMINANCE": ("GL_LUMINANCE", 1),
           "GL_COMPRESSED_LUMINANCE_ALPHA": ("GL_LUMINANCE_ALPHA", 2),
           "GL_COMPRESSED_ALPHA": ("GL_ALPHA", 1), "GL_COMPRESSED_INTENSITY": ("GL_LUMINANCE", 1)}
# a block's single-channel halves (DXT5's alpha, RGTC / LATC channels), by block size
CHANNEL_HALVES = {0x83F3: (16, [0]), 0x8DBB: (8, [0]), 0x8DBD: (16, [0, 8]),
                  0x8C70: (8, [0]), 0x8C72: (16, [0, 8])}


def _image(kind, w, h, n, seed):
    """Texels of four kinds: uniform noise, a gradient, a few values (0 and 255
    included), narrow noise (end points close together)."""
    rng = np.random.default_rng(seed)
    if kind == 0:
        return rng.integers(0, 256, (h, w, n), dtype=np.uint8)
    if kind == 1:
        yy, xx = np.mgrid[0:h, 0:w]
        ramp = rng.integers(0, 256, n) + (xx + yy)[..., None] * rng.integers(-12, 13, n)
        return np.clip(ramp, 0, 255).astype(np.uint8)
    if kind == 2:
        values = np.array([0, 1, 2, 127, 128, 250, 254, 255], np.uint8)
        return rng.choice(values, (h, w, n))
    return np.clip(rng.normal(128, 6, (h, w, n)), 0, 255).astype(np.uint8)


def _defined(fmt, blocks, w, h, unset):
    """The bytes of ``blocks`` Mesa's encoders define: not byte 1 of a channel half its
    encoder wrote as one value (left as the memory was), nor a channel half's codes in a
    block partly outside the image or holding an ``unset`` texel ((h, w) bool: see
    _unset), nor DXT3's alphas in a block partly outside (read from beyond the image)."""
    ok = np.ones(blocks.size, bool)
    bx, by = (w + 3) // 4, (h + 3) // 4
    partial = np.zeros((by * 4, bx * 4), bool)
    partial[:h, :w] = unset
    partial[h:, :] = partial[:, w:] = True
    partial = partial.reshape(by, 4, bx, 4).any((1, 3)).reshape(-1)
    if fmt == 0x83F2:
        ok.reshape(-1, 16)[partial, :8] = False
    if fmt not in CHANNEL_HALVES:
        return ok
    size, halves = CHANNEL_HALVES[fmt]
    b = blocks.reshape(-1, size)
    m = ok.reshape(-1, size)
    for o in halves:
        m[(b[:, o + 2:o + 8] == 0).all(1), o + 1] = False
        m[partial, o + 2:o + 8] = False
    return ok


def _unset(fmt, w, h, region):
    """(h, w) bool: the texels Mesa's encoders leave without their code when it encodes
    ``region`` (x, y, width, height) of an image of format ``fmt``: a region of fewer
    than 4 columns and more than one row, in a format with channel halves (DXT5's alpha,
    RGTC, LATC), gets no codes for its odd rows (measured; docs/GL-SEMANTICS.md §27)."""
    x, y, rw, rh = region
    out = np.zeros((h, w), bool)
    if fmt in CHANNEL_HALVES and rw < 4 and rh > 1:
        out[y + 1:y + rh:2, x:x + rw] = True
    return out


def _upload_generic(GL, ifmt, w, h, data, mipmaps=False):
    t = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, t)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    if mipmaps:
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_GENERATE_MIPMAP, GL.GL_TRUE)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, getattr(GL, ifmt), w, h, 0,
                    getattr(GL, GENERIC[ifmt][0]), GL.GL_UNSIGNED_BYTE, data)
    return _levels(GL, 1 + int(np.log2(max(w, h))) if mipmaps else 1)


def _levels(GL, n):
    """Each level's parameters, blocks (None: uncompressed) and glGetTexImage texels."""
    out = []
    for lv in range(n):
        def q(p, lv=lv):
            return int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, lv, getattr(GL, p)))

        params = tuple(q(p) for p in SIZES[:-1])
        blocks = None
        if params[-1]:
            blocks = np.zeros(q("GL_TEXTURE_COMPRESSED_IMAGE_SIZE"), np.uint8)
            GL.glGetCompressedTexImage(GL.GL_TEXTURE_2D, lv, blocks)
        texels = np.frombuffer(GL.glGetTexImage(GL.GL_TEXTURE_2D, lv, GL.GL_RGBA,
                                                GL.GL_UNSIGNED_BYTE), np.uint8)
        out.append((params, blocks, texels))
    return out


def _same_levels(got, ref, w, h, region=None):
    """Levels equal: parameters, the blocks' defined bytes, the texels but those _unset
    when level 0's ``region`` (None: the whole image) and the levels below it were
    encoded."""
    region = region or (0, 0, w, h)
    for lv, ((gp, gb, gt), (rp, rb, rt)) in enumerate(zip(got, ref, strict=True)):
        assert gp == rp, f"level {lv} parameters"
        unset = _unset(gp[6], w, h, region if lv == 0 else (0, 0, w, h))
        shown = ~unset
        bad = np.flatnonzero(gt.reshape(h, w, 4)[shown] != rt.reshape(h, w, 4)[shown])
        assert bad.size == 0, f"level {lv}: {bad.size} texel bytes differ"
        assert (gb is None) == (rb is None), f"level {lv} compressed"
        if gb is not None:
            keep = _defined(gp[6], gb, w, h, unset)
            assert np.array_equal(gb[keep], rb[keep]), f"level {lv} blocks"
        w, h = max(w // 2, 1), max(h // 2, 1)


@settings(max_examples=48, deadline=None, suppress_health_check=list(HealthCheck))
@given(ifmt=st.sampled_from(sorted(GENERIC)), w=st.integers(1, 13), h=st.integers(1, 13),
       kind=st.integers(0, 3), seed=st.integers(0, 2 ** 32 - 1))
def test_generic_formats_are_compressed_as_mesa_compresses_them(mesa_ok, ifmt, w, h, kind,
                                                                  seed):
    """GL_COMPRESSED_RGB / RGBA / LUMINANCE / LUMINANCE_ALPHA become DXT1 / DXT5 / LATC1 /
    LATC2 blocks, the very ones Mesa's encoders make (GL_COMPRESSED_ALPHA and INTENSITY
    stay uncompressed, as in Mesa): the internal format and sizes it reports, the blocks
    and the texels they decode to."""
    data = _image(kind, w, h, GENERIC[ifmt][1], seed)
    ref = _in_mesa(lambda GL, _s: _upload_generic(GL, ifmt, w, h, data))
    got = _in_phong(lambda GL, _c: _upload_generic(GL, ifmt, w, h, data))
    _same_levels(got, ref, w, h)


@pytest.mark.parametrize("size", [(16, 16), (13, 7), (4, 13)])
@pytest.mark.parametrize("ifmt", ["GL_COMPRESSED_RGB", "GL_COMPRESSED_RGBA",
                                  "GL_COMPRESSED_LUMINANCE_ALPHA"])
def test_generated_mipmaps_of_a_compressed_image_are_mesa_s(mesa_ok, ifmt, size):
    """GL_GENERATE_MIPMAP below a compressed level: Mesa decodes it, halves it with its
    software box filter (truncating) and encodes every level again."""
    w, h = size
    data = _image(0, w, h, GENERIC[ifmt][1], w * h)
    ref = _in_mesa(lambda GL, _s: _upload_generic(GL, ifmt, w, h, data, mipmaps=True))
    got = _in_phong(lambda GL, _c: _upload_generic(GL, ifmt, w, h, data, mipmaps=True))
    _same_levels(got, ref, w, h)


def _sub_encode(GL, fmt, data, part, rect):
    from OpenGL import error as oe

    from phong.gl._errors import GLError

    t = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, t)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    GL.glCompressedTexImage2D(GL.GL_TEXTURE_2D, 0, fmt, 10, 9, 0, data)
    x, y, w, h = rect
    try:
        GL.glTexSubImage2D(GL.GL_TEXTURE_2D, 0, x, y, w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, part)
        err = 0
    except (oe.GLError, GLError) as e:
        err = int(e.err)
    return err, _levels(GL, 1)


@pytest.mark.parametrize("rect", [(0, 0, 4, 4), (4, 4, 6, 5), (8, 0, 2, 9), (0, 0, 10, 9),
                                  (2, 0, 4, 4), (0, 0, 3, 4)])
@pytest.mark.parametrize("fmt", sorted(FORMATS))
def test_sub_images_into_compressed_textures_are_encoded_as_mesa(mesa_ok, fmt, rect):
    """glTexSubImage2D into a compressed texture: Mesa encodes the region (whole blocks:
    offsets multiples of 4, sizes too unless reaching the edge; else
    GL_INVALID_OPERATION) and replaces those blocks."""
    data = _blocks(fmt, 10, 9, 3)
    part = _image(rect[0] % 4, rect[2], rect[3], 4, fmt)
    ref = _in_mesa(lambda GL, _s: _sub_encode(GL, fmt, data, part, rect))
    got = _in_phong(lambda GL, _c: _sub_encode(GL, fmt, data, part, rect))
    assert got[0] == ref[0], "error"
    _same_levels(got[1], ref[1], 10, 9, region=rect if not got[0] else None)


def _copy_compressed(GL, ifmt):
    GL.glClearColor(0.2, 0.4, 0.6, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glBegin(GL.GL_TRIANGLES)
    for c, v in (((1, 0, 0, 1), (-1, -1)), ((0, 1, 0, 0.5), (1, -1)), ((0, 0, 1, 0), (0, 1))):
        GL.glColor4f(*c)
        GL.glVertex2f(*v)
    GL.glEnd()
    t = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, t)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    GL.glCopyTexImage2D(GL.GL_TEXTURE_2D, 0, getattr(GL, ifmt), 0, 0, 14, 11, 0)
    first = _levels(GL, 1)
    GL.glCopyTexSubImage2D(GL.GL_TEXTURE_2D, 0, 4, 4, 2, 3, 8, 4)
    return first, _levels(GL, 1)


@pytest.mark.parametrize("ifmt", ["GL_COMPRESSED_RGB", "GL_COMPRESSED_RGBA",
                                  "GL_COMPRESSED_LUMINANCE"])
def test_copies_into_compressed_images_are_encoded_as_mesa(mesa_ok, ifmt):
    """glCopyTexImage2D with a generic compressed format and glCopyTexSubImage2D into the
    result encode the framebuffer's pixels as glTexImage2D / glTexSubImage2D would."""
    ref = _in_mesa(lambda GL, _s: _copy_compressed(GL, ifmt), 16, 16)
    got = _in_phong(lambda GL, _c: _copy_compressed(GL, ifmt), 16, 16)
    for g, r in zip(got, ref, strict=True):
        _same_levels(g, r, 14, 11)


def _draw_generic(GL, ifmt, data):
    _upload_generic(GL, ifmt, 16, 16, data, mipmaps=True)
    _quad(GL, "GL_LINEAR_MIPMAP_LINEAR", "GL_LINEAR", "GL_MODULATE", far=-9)


@pytest.mark.parametrize("ifmt", ["GL_COMPRESSED_RGB", "GL_COMPRESSED_RGBA"])
def test_generic_compressed_textures_draw_as_mesa(mesa_ok, ifmt):
    """A mipmapped quad in perspective (every level sampled, LINEAR_MIPMAP_LINEAR) with a
    texture given as GL_COMPRESSED_RGB / RGBA: the same pixels as llvmpipe's."""
    data = _image(1, 16, 16, GENERIC[ifmt][1], 7)

    def mesa_side(GL, s):
        _draw_generic(GL, ifmt, data)
        return s.read()[0]

    def phong_side(GL, ctx):
        _draw_generic(GL, ifmt, data)
        return ctx.read_rgba()[::-1]

    ref = _in_mesa(mesa_side, 48, 48)
    img = _in_phong(phong_side, 48, 48)
    d = np.abs(img.astype(int) - ref.astype(int)).max(-1)
    assert d.max() == 0, f"{int((d > 0).sum())} px differ (max {d.max()})"


@pytest.mark.parametrize("base, step", [((159, 62, 193), (-2, 1, 1)), ((13, 46, 54), (-1, 0, -1))])
def test_dxt1_end_points_pushed_apart_as_libtxc_dxtn_does(mesa_ok, base, step):
    """Two gradients whose end points come out too close for 5:6:5: libtxc_dxtn pushes
    them apart choosing the red end by comparing one end's red with the other's green;
    comparing red with red gives other blocks for these two (found by a search over 3000
    blocks, docs/GL-SEMANTICS.md §27). Mesa's blocks and phong's are the same."""
    yy, xx = np.mgrid[0:4, 0:4]
    rgb = np.clip(np.array(base) + (xx + yy)[..., None] * np.array(step), 0, 255).astype(np.uint8)
    ref = _in_mesa(lambda GL, _s: _upload_generic(GL, "GL_COMPRESSED_RGB", 4, 4, rgb))
    got = _in_phong(lambda GL, _c: _upload_generic(GL, "GL_COMPRESSED_RGB", 4, 4, rgb))
    assert np.array_equal(got[0][1], ref[0][1])
