"""Mipmapped texturing against Mesa (GL 2.1 §3.8.8, docs/GL-SEMANTICS.md §14): a floor in
perspective under the four mipmap filters, with the level of detail's bias, clamps and
base / max level; levels of distinct colours show which level llvmpipe picks where."""

import numpy as np
import pytest

from phong.conformance.metrics import TARGETS, compare, unstable_mask
from phong.conformance.runner import JITTERS, phong_render
from phong.reference import mesa

W = H = 96

_RNG = np.random.default_rng(11)
SIZE = 64


def _levels():
    """Level k: a random pattern tinted by a colour of its own."""
    out, n, k = [], SIZE, 0
    tints = np.array([[255, 80, 80], [80, 255, 80], [80, 80, 255], [255, 255, 80],
                      [80, 255, 255], [255, 80, 255], [200, 200, 200]])
    while True:
        img = _RNG.integers(0, 256, (n, n, 4), dtype=np.uint16)
        img[..., :3] = (img[..., :3] + tints[k]) // 2
        out.append(img.astype(np.uint8))
        if n == 1:
            return out
        n, k = n // 2, k + 1


LEVELS = _levels()


def _floor(GL, GLU, GLUT, minf="GL_LINEAR_MIPMAP_LINEAR", mag="GL_LINEAR", params=(),
           bias=None, lit=True, reps=8.0, build=False, image=True):
    GL.glClearColor(0.1, 0.1, 0.15, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(60, 1, 0.2, 40)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(0, 0.6, 2.0, 0, 0, -4, 0, 1, 0)
    GL.glEnable(GL.GL_DEPTH_TEST)
    if lit:
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.5, 2, 1.5, 1))
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (1, 1, 1, 1))
        GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 20)
        GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    if not image:   # keep the bound texture
        pass
    elif build:
        GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
        GLU.gluBuild2DMipmaps(GL.GL_TEXTURE_2D, GL.GL_RGBA, SIZE, SIZE, GL.GL_RGBA,
                              GL.GL_UNSIGNED_BYTE, np.ascontiguousarray(LEVELS[0]))
    else:
        GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
        for k, img in enumerate(LEVELS):
            GL.glTexImage2D(GL.GL_TEXTURE_2D, k, GL.GL_RGBA, img.shape[1], img.shape[0], 0,
                            GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, np.ascontiguousarray(img))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, getattr(GL, minf))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, getattr(GL, mag))
    for name, value in params:
        GL.glTexParameterf(GL.GL_TEXTURE_2D, getattr(GL, name), value)
    if bias is not None:
        GL.glTexEnvf(GL.GL_TEXTURE_FILTER_CONTROL, GL.GL_TEXTURE_LOD_BIAS, bias)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glBegin(GL.GL_QUADS)
    for (x, z), (s, t) in zip(((-3, 1.5), (3, 1.5), (3, -30), (-3, -30)),
                              ((0, 0), (reps, 0), (reps, reps * 5), (0, reps * 5)),
                              strict=True):
        GL.glNormal3f(0, 1, 0)
        GL.glTexCoord2f(s, t)
        GL.glVertex3f(x, -0.4, z)
    GL.glEnd()


def _match(draw):
    """Targets on the pixels Mesa decides stably (as test_texture_draw: a texel or level
    boundary that a 1/256-pixel shift of the viewport moves in Mesa is left out)."""
    clear = np.array([26, 26, 38, 255], np.uint8)
    ref, ref_d = mesa.MesaReference(W, H).render(draw)
    shifted = [mesa.MesaReference(W, H).render(draw, jitter=j) for j in JITTERS]
    unstable = unstable_mask((ref, ref_d), shifted, clear_rgba=clear)
    got, got_d = phong_render(draw, W, H)
    c = compare(ref, ref_d, got, got_d, clear_rgba=clear, ignore=unstable)
    differ = int((ref != got).sum())
    print(f"max |Δ| {c.max_abs}, |Δ|>1 {c.count_gt1} px, coverage {c.coverage_mismatch} px, "
          f"channels differing {differ}; ignored {c.ignored} unstable px "
          f"(raw max |Δ| {c.raw_max_abs}, raw |Δ|>1 {c.raw_count_gt1} px)")
    assert c.failures(TARGETS) == [], c
    assert c.both > 2000
    return c


@pytest.mark.parametrize("minf", ["GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_NEAREST",
                                  "GL_NEAREST_MIPMAP_LINEAR", "GL_LINEAR_MIPMAP_LINEAR"])
@pytest.mark.parametrize("mag", ["GL_NEAREST", "GL_LINEAR"])
def test_mipmap_filters(mesa_ok, minf, mag):
    _match(lambda GL, GLU, GLUT: _floor(GL, GLU, GLUT, minf=minf, mag=mag))


@pytest.mark.parametrize("minf", ["GL_NEAREST", "GL_LINEAR"])
def test_minification_without_mipmaps(mesa_ok, minf):
    """min ≠ mag without mipmaps: the level of detail only chooses the filter."""
    mag = "GL_NEAREST" if minf == "GL_LINEAR" else "GL_LINEAR"
    _match(lambda GL, GLU, GLUT: _floor(GL, GLU, GLUT, minf=minf, mag=mag, reps=1.0))


@pytest.mark.parametrize("minf", ["GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_LINEAR"])
@pytest.mark.parametrize("case", ["bias+1.5", "bias-0.7", "min_lod", "max_lod", "equal",
                                  "base", "max_level"])
def test_lod_controls(mesa_ok, minf, case):
    params, bias = {
        "bias+1.5": ((), 1.5), "bias-0.7": ((), -0.7),
        "min_lod": ((("GL_TEXTURE_MIN_LOD", 1.3),), None),
        "max_lod": ((("GL_TEXTURE_MAX_LOD", 2.4),), None),
        "equal": ((("GL_TEXTURE_MIN_LOD", 1.6), ("GL_TEXTURE_MAX_LOD", 1.6)), None),
        "base": ((("GL_TEXTURE_BASE_LEVEL", 1),), None),
        "max_level": ((("GL_TEXTURE_MAX_LEVEL", 2),), None)}[case]
    _match(lambda GL, GLU, GLUT: _floor(GL, GLU, GLUT, minf=minf, params=params, bias=bias))


def test_glu_built_mipmaps(mesa_ok):
    _match(lambda GL, GLU, GLUT: _floor(GL, GLU, GLUT, build=True, lit=False))


def _generated(GL, GLU, GLUT, minf, sub):
    """GL_GENERATE_MIPMAP on, then the base level given (and partly replaced)."""
    GL.glClearColor(0.1, 0.1, 0.15, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_GENERATE_MIPMAP, GL.GL_TRUE)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    img = LEVELS[0]
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, SIZE, SIZE, 0, GL.GL_RGBA,
                    GL.GL_UNSIGNED_BYTE, np.ascontiguousarray(img))
    if sub:
        GL.glTexSubImage2D(GL.GL_TEXTURE_2D, 0, 5, 7, 16, 8, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                           np.ascontiguousarray(LEVELS[2][:8]))
    _floor(GL, GLU, GLUT, minf=minf, image=False, lit=False)


@pytest.mark.parametrize("minf", ["GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_LINEAR"])
@pytest.mark.parametrize("sub", [False, True])
def test_generate_mipmap(mesa_ok, minf, sub):
    _match(lambda GL, GLU, GLUT: _generated(GL, GLU, GLUT, minf, sub))
