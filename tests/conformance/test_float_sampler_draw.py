"""llvmpipe's float (SoA) sampler against Mesa (docs/GL-SEMANTICS.md §14): LINEAR and the
mipmapped filters under GL_CLAMP, GL_CLAMP_TO_BORDER (a border colour) and
GL_MIRRORED_REPEAT on a perspective floor, GL_REPLACE so that the texel is the pixel; a 1D
texture and two units (the float path on one, the 8.8 one on the other).

Before phong filtered these wraps in float (as llvmpipe: lp_build_sample_soa_code takes its
8.8 fixed-point sampler only for REPEAT / CLAMP_TO_EDGE) 20–50 % of the floor's pixels
differed by one level (up to 85 % under GL_CLAMP); what remains (2–23 %) is the level of
the 8.8 path's own REPEAT scenes: texture coordinates a few float32 ulps apart from
llvmpipe's interpolation flip a rounding tie (an 8.8 coordinate's, or the float texel's
conversion to unorm8), bounded here at 25 % of the compared pixels besides the usual
targets. (On an axis-aligned orthographic GL_CLAMP_TO_EDGE quad both are 0.)"""

import numpy as np
import pytest

from phong.conformance.metrics import TARGETS, compare, unstable_mask
from phong.conformance.runner import JITTERS, phong_render
from phong.reference import mesa

W = H = 96
CLEAR = np.array([26, 26, 38, 255], np.uint8)


def _image(w, h, seed=7):
    return np.random.default_rng(seed).integers(0, 256, (h, w, 4), dtype=np.uint8)


def _floor(GL, GLU, span, units=(0,)):
    GL.glClearColor(0.1, 0.1, 0.15, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(50, 1, 0.5, 20)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(0, 1.2, 2.6, 0, 0, -0.5, 0, 1, 0)
    GL.glColor4f(0.8, 0.7, 0.9, 0.6)
    a, b = span
    GL.glBegin(GL.GL_QUADS)
    for (x, z), (s, t) in zip(((-1, 0.8), (1, 0.8), (1, -3), (-1, -3)),
                              ((a, a), (b, a), (b, b), (a, b)), strict=True):
        for u in units:
            GL.glMultiTexCoord2f(GL.GL_TEXTURE0 + u, s * (1 + u), t)
        GL.glVertex3f(x, -0.4, z)
    GL.glEnd()


def _texture(GL, GLU, wrap, minf, magf="GL_LINEAR", size=(8, 8), env="GL_REPLACE",
             target="GL_TEXTURE_2D", seed=7):
    w, h = size
    tgt = getattr(GL, target)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glBindTexture(tgt, GL.glGenTextures(1))
    img = _image(w, h, seed)
    if target == "GL_TEXTURE_1D":
        GL.glTexImage1D(tgt, 0, GL.GL_RGBA, w, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img[0])
    elif "MIPMAP" in minf:
        GLU.gluBuild2DMipmaps(tgt, GL.GL_RGBA, w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    else:
        GL.glTexImage2D(tgt, 0, GL.GL_RGBA, w, h, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glTexParameteri(tgt, GL.GL_TEXTURE_MIN_FILTER, getattr(GL, minf))
    GL.glTexParameteri(tgt, GL.GL_TEXTURE_MAG_FILTER, getattr(GL, magf))
    for p in (GL.GL_TEXTURE_WRAP_S, GL.GL_TEXTURE_WRAP_T):
        GL.glTexParameteri(tgt, p, getattr(GL, wrap))
    GL.glTexParameterfv(tgt, GL.GL_TEXTURE_BORDER_COLOR, (0.9, 0.2, 0.3, 0.5))
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, getattr(GL, env))
    GL.glEnable(tgt)


def _match(draw):
    ref, ref_d = mesa.MesaReference(W, H).render(draw)
    shifted = [mesa.MesaReference(W, H).render(draw, jitter=j) for j in JITTERS]
    unstable = unstable_mask((ref, ref_d), shifted, clear_rgba=CLEAR)
    got, got_d = phong_render(draw, W, H)
    c = compare(ref, ref_d, got, got_d, clear_rgba=CLEAR, ignore=unstable)
    d = np.abs(ref.astype(int) - got.astype(int)).max(-1)
    off1 = int(((d >= 1) & ~unstable).sum())
    print(f"max |Δ| {c.max_abs}, |Δ|>1 {c.count_gt1} px, |Δ|≥1 {off1} of {c.both} px, "
          f"coverage {c.coverage_mismatch} px; ignored {c.ignored} unstable px (raw max "
          f"|Δ| {c.raw_max_abs})")
    assert c.failures(TARGETS) == [], c
    assert c.both + c.ignored > 2500
    assert off1 <= 0.25 * c.both, (off1, c.both)
    return c


@pytest.mark.parametrize("wrap", ["GL_CLAMP", "GL_CLAMP_TO_BORDER", "GL_MIRRORED_REPEAT"])
@pytest.mark.parametrize(("minf", "size", "span"), [
    ("GL_LINEAR", (8, 8), (-0.7, 1.8)), ("GL_LINEAR", (5, 3), (-0.7, 1.8)),
    ("GL_LINEAR", (25, 8), (-2.3, 3.1)), ("GL_LINEAR_MIPMAP_LINEAR", (16, 16), (-0.7, 1.8)),
    ("GL_NEAREST_MIPMAP_LINEAR", (16, 16), (-2.3, 3.1)),
    ("GL_LINEAR_MIPMAP_NEAREST", (16, 8), (-0.7, 1.8))])
def test_float_sampler_wraps(mesa_ok, wrap, minf, size, span):
    def draw(GL, GLU, GLUT):
        _texture(GL, GLU, wrap, minf, size=size)
        _floor(GL, GLU, span)

    _match(draw)


@pytest.mark.parametrize("wrap", ["GL_CLAMP", "GL_MIRRORED_REPEAT"])
def test_float_sampler_1d_and_modulate(mesa_ok, wrap):
    def draw(GL, GLU, GLUT):
        _texture(GL, GLU, wrap, "GL_LINEAR", size=(7, 1), env="GL_MODULATE",
                 target="GL_TEXTURE_1D")
        _floor(GL, GLU, (-0.7, 1.8))

    _match(draw)


def test_float_and_fixed_point_units(mesa_ok):
    """Unit 0 under GL_CLAMP_TO_BORDER (float path), unit 1 GL_REPEAT (8.8) modulating it."""
    def draw(GL, GLU, GLUT):
        GL.glActiveTexture(GL.GL_TEXTURE0)
        _texture(GL, GLU, "GL_CLAMP_TO_BORDER", "GL_LINEAR", size=(6, 5))
        GL.glActiveTexture(GL.GL_TEXTURE1)
        _texture(GL, GLU, "GL_REPEAT", "GL_LINEAR", size=(4, 4), env="GL_MODULATE", seed=3)
        _floor(GL, GLU, (-0.7, 1.8), units=(0, 1))

    _match(draw)


@pytest.mark.parametrize("wrap", ["GL_CLAMP", "GL_CLAMP_TO_BORDER", "GL_MIRRORED_REPEAT"])
@pytest.mark.parametrize(("minf", "magf"), [("GL_NEAREST", "GL_LINEAR"),
                                            ("GL_LINEAR", "GL_NEAREST")])
def test_float_sampler_min_and_mag(mesa_ok, wrap, minf, magf):
    """A minification filter unlike the magnification one, level 0 only: one λ per quad;
    a NEAREST quad whose neighbour in llvmpipe's 8-wide vector is LINEAR takes LINEAR's
    texels with snapped weights (under GL_CLAMP the border at the clamped edge)."""
    def draw(GL, GLU, GLUT):
        _texture(GL, GLU, wrap, minf, magf, size=(32, 24))
        _floor(GL, GLU, (-0.5, 2.0))

    _match(draw)


def test_corpus_scene_with_a_nearest_quad_beside_a_linear_one(phong_ok):
    """Corpus scene s3-0024 (stage 1: MIN NEAREST / MAG LINEAR, GL_CLAMP, a 2×24 texture):
    15 px along a line of quads were the edge texel in phong where llvmpipe's NEAREST
    quads next to LINEAR ones take the border colour (up to 122 levels of alpha)."""
    from phong.conformance import scenes
    from phong.conformance.runner import SceneCase, run_case

    r = run_case(SceneCase(scenes.generate(3, 24), 128, 128))
    assert r.error is None and r.failures == [], (r.failures, r.comparison)
