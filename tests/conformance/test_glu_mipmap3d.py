"""gluBuild3DMipmaps and gluBuild3DMipmapLevels against libGLU 9.0.2 on Mesa
(docs/GL-SEMANTICS.md §27): every level's size and texels (glGetTexImage) equal to those
real libGLU gives llvmpipe — its halveImage3D / halveImageSlice box filter (the 2×2×2
mean, truncated for integer types) while the depth is above 1, halveImage_<type> after."""

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from phong.conformance.runner import phong_modules
from phong.reference import mesa

TYPES = {"GL_UNSIGNED_BYTE": np.uint8, "GL_UNSIGNED_SHORT": np.uint16, "GL_BYTE": np.int8,
         "GL_SHORT": np.int16, "GL_FLOAT": np.float32}
FORMATS = {"GL_RGBA": 4, "GL_RGB": 3, "GL_LUMINANCE": 1, "GL_LUMINANCE_ALPHA": 2}


def _levels(GL, GLU, call, w, h, d, fmt, type_, data, extra=()):
    t = int(np.ravel(GL.glGenTextures(1))[0])
    GL.glBindTexture(GL.GL_TEXTURE_3D, t)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    f = getattr(GLU, call)
    rc = int(f(GL.GL_TEXTURE_3D, GL.GL_RGBA, w, h, d, getattr(GL, fmt), getattr(GL, type_),
               *extra, data))
    out = []
    for level in range(0, 12):
        dims = tuple(int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_3D, level, p))
                     for p in (GL.GL_TEXTURE_WIDTH, GL.GL_TEXTURE_HEIGHT, GL.GL_TEXTURE_DEPTH))
        if not dims[0]:
            out.append((level, None))
            continue
        texels = GL.glGetTexImage(GL.GL_TEXTURE_3D, level, GL.GL_RGBA, GL.GL_FLOAT)
        out.append((level, dims, np.asarray(texels, np.float32).ravel()))
    GL.glDeleteTextures([t])
    return rc, out


def _compare(call, w, h, d, fmt, type_, seed, extra=()):
    rng = np.random.default_rng(seed)
    dt = TYPES[type_]
    n = w * h * d * FORMATS[fmt]
    if dt == np.float32:
        data = rng.random(n).astype(np.float32)
    else:
        info = np.iinfo(dt)
        data = rng.integers(max(info.min, -info.max), info.max, n, endpoint=True).astype(dt)
    gl_m, glu_m, _glut = mesa.modules()
    with mesa.MesaSession(8, 8):
        ref = _levels(gl_m, glu_m, call, w, h, d, fmt, type_, data, extra)
    from phong.gl import _context

    gl_p, glu_p, _glut = phong_modules()
    _context.make_context(8, 8, False)
    try:
        got = _levels(gl_p, glu_p, call, w, h, d, fmt, type_, data, extra)
    finally:
        _context.set_current(None)
    assert got[0] == ref[0], "return code"
    for g, r in zip(got[1], ref[1], strict=True):
        assert g[:2] == r[:2], f"level {r[0]}: size {g[1]} != libGLU's {r[1]}"
        if r[1] is not None:
            bad = np.flatnonzero(g[2] != r[2])
            assert bad.size == 0, (f"level {r[0]} {r[1]}: {bad.size} of {r[2].size} differ, "
                                   f"e.g. phong {g[2][bad[:4]]} libGLU {r[2][bad[:4]]}")


def reads_past_its_image(w: int, h: int, d: int, scaled: bool = False) -> bool:
    """Whether libGLU 9.0.2 reads outside its level buffer for this power-of-two volume:
    gluBuild3DMipmapLevelsCore's loop recomputes imageSize only while the height halves,
    so once the height is 1 a halving of the width leaves it stale (twice the image), and
    a later halveImageSlice with the depth still above 1 takes its second image from
    beyond the buffer — uninitialized memory, not reproducible (docs/GL-SEMANTICS.md §27).
    A power-of-two image's level 1 is made before that loop; a ``scaled`` one's in it."""
    if not scaled:
        w, h, d = max(w // 2, 1), max(h // 2, 1), max(d // 2, 1)   # level 1: sizes exact
    stale = False
    while (w, h, d) != (1, 1, 1):
        if d > 1 and h == 1 and stale:
            return True
        if w > 1:
            if h == 1:
                stale = True
            w //= 2
        if h > 1:
            h //= 2
            stale = False
        if d > 1:
            d //= 2
    return False


SIZES = [(8, 8, 8), (4, 16, 2), (16, 1, 4), (1, 8, 8), (1, 1, 16), (2, 2, 1), (32, 4, 8),
         (1, 1, 1)]


@pytest.mark.parametrize("type_", sorted(TYPES))
@pytest.mark.parametrize("size", SIZES)
def test_build3d_mipmaps_as_libglu(mesa_ok, size, type_):
    _compare("gluBuild3DMipmaps", *size, "GL_RGBA", type_, seed=sum(size))


NPOT = [(3, 5, 6), (6, 6, 6), (1, 7, 2), (2, 2, 3), (5, 3, 1), (7, 12, 5)]


@pytest.mark.parametrize("type_", sorted(TYPES))
@pytest.mark.parametrize("size", NPOT)
def test_npot_volumes_scaled_as_libglu(mesa_ok, size, type_):
    """Sizes not powers of two: gluScaleImage3D to the nearest powers (through GLushort,
    scaleInternal3D), then halved."""
    from phong.gl.GLU import _nearest_power

    assert not reads_past_its_image(*(_nearest_power(v) for v in size), scaled=True)
    _compare("gluBuild3DMipmaps", *size, "GL_RGBA", type_, seed=sum(size))


@settings(max_examples=40, deadline=None, suppress_health_check=list(HealthCheck))
@given(lw=st.integers(0, 5), lh=st.integers(0, 5), ld=st.integers(0, 5),
       fmt=st.sampled_from(sorted(FORMATS)), type_=st.sampled_from(sorted(TYPES)),
       seed=st.integers(0, 2 ** 32 - 1))
def test_random_volumes_as_libglu(mesa_ok, lw, lh, ld, fmt, type_, seed):
    assume(not reads_past_its_image(1 << lw, 1 << lh, 1 << ld))
    _compare("gluBuild3DMipmaps", 1 << lw, 1 << lh, 1 << ld, fmt, type_, seed)


@pytest.mark.parametrize("levels", [(0, 0, 3), (1, 1, 4), (2, 3, 3), (0, 2, 1), (1, 0, 5)])
def test_build3d_mipmap_levels_as_libglu(mesa_ok, levels):
    _compare("gluBuild3DMipmapLevels", 8, 4, 16, "GL_RGBA", "GL_UNSIGNED_BYTE", 7,
             extra=levels)


@pytest.mark.parametrize("extra", [(0, 0, 2), (2, 1, 4), (0, 3, 1)])
def test_levels_of_odd_sizes_and_bad_levels_as_libglu(mesa_ok, extra):
    """A side not a power of two is halved as it is (6 → 3 → 1); levels out of order
    return GLU_INVALID_VALUE."""
    _compare("gluBuild3DMipmapLevels", 6, 4, 4, "GL_RGBA", "GL_UNSIGNED_BYTE", 7,
             extra=extra)


@settings(max_examples=30, deadline=None, suppress_health_check=list(HealthCheck))
@given(w=st.integers(1, 12), h=st.integers(1, 12), d=st.integers(1, 12),
       fmt=st.sampled_from(sorted(FORMATS)), type_=st.sampled_from(sorted(TYPES)),
       seed=st.integers(0, 2 ** 32 - 1))
def test_random_sizes_as_libglu(mesa_ok, w, h, d, fmt, type_, seed):
    from phong.gl.GLU import _nearest_power

    p2 = tuple(_nearest_power(v) for v in (w, h, d))
    assume(not reads_past_its_image(*p2, scaled=p2 != (w, h, d)))
    _compare("gluBuild3DMipmaps", w, h, d, fmt, type_, seed)
