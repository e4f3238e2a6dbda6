"""Texturing under GL_PHONG_WIN (phong's per-pixel lighting; no Mesa reference exists):
textures apply as they do for GL_SMOOTH — the texture environment on the lit primary
colour, then the secondary colour (GL 2.1 §3.8.13, §3.9). Where per-vertex and per-pixel
lighting give the same colour everywhere (a directional light, an infinite viewer, one
normal: a flat-lit surface) the two shadings must give the same image, in every
environment, base format and filter, in perspective — to one level: GL_SMOOTH's
interpolation of three equal vertex colours is that colour to a float32 ulp, which can
move a product across a rounding boundary; per-pixel lighting gives it exactly —
hand-computed values check GL_PHONG_WIN exactly; and nothing warns."""

import warnings

import numpy as np
import pytest

from phong.gl import _context, _missing
from phong.gl._constants import GL_PHONG_WIN
from phong.gl.GL import (
    GL_ADD,
    GL_ALPHA,
    GL_AMBIENT,
    GL_BLEND,
    GL_DECAL,
    GL_DIFFUSE,
    GL_FRONT,
    GL_GENERATE_MIPMAP,
    GL_INTENSITY,
    GL_LIGHT0,
    GL_LIGHT_MODEL_AMBIENT,
    GL_LIGHT_MODEL_COLOR_CONTROL,
    GL_LIGHTING,
    GL_LINEAR,
    GL_LINEAR_MIPMAP_LINEAR,
    GL_LUMINANCE,
    GL_LUMINANCE_ALPHA,
    GL_MODELVIEW,
    GL_MODULATE,
    GL_NEAREST,
    GL_NEAREST_MIPMAP_NEAREST,
    GL_POSITION,
    GL_PROJECTION,
    GL_QUADS,
    GL_REPLACE,
    GL_RGB,
    GL_RGBA,
    GL_SEPARATE_SPECULAR_COLOR,
    GL_SHININESS,
    GL_SINGLE_COLOR,
    GL_SMOOTH,
    GL_SPECULAR,
    GL_TEXTURE_2D,
    GL_TEXTURE_ENV,
    GL_TEXTURE_ENV_COLOR,
    GL_TEXTURE_ENV_MODE,
    GL_TEXTURE_MAG_FILTER,
    GL_TEXTURE_MIN_FILTER,
    GL_UNSIGNED_BYTE,
    glBegin,
    glBindTexture,
    glEnable,
    glEnd,
    glFrustum,
    glGenTextures,
    glLightfv,
    glLightModelfv,
    glLightModeli,
    glLoadIdentity,
    glMaterialf,
    glMaterialfv,
    glMatrixMode,
    glNormal3f,
    glOrtho,
    glShadeModel,
    glTexCoord2f,
    glTexEnvfv,
    glTexEnvi,
    glTexImage2D,
    glTexParameteri,
    glVertex3f,
)

TEX = np.random.default_rng(21).integers(0, 256, (16, 16, 4), dtype=np.uint8)
DIFFUSE, SPEC = (0.5, 0.75, 0.25, 0.625), (0.25, 0.125, 0.5, 1.0)


def _scene(shade, env, fmt, min_filter, mag_filter, separate, perspective):
    ctx = _context.make_context(48, 40, False)
    try:
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        if perspective:
            glFrustum(-1, 1, -1, 1, 1, 30)
        else:
            glOrtho(-1, 1, -1, 1, -1, 1)
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()
        glEnable(GL_LIGHTING)
        glEnable(GL_LIGHT0)
        glLightfv(GL_LIGHT0, GL_POSITION, (0, 0, 1, 0))   # directional, infinite viewer
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL,
                      GL_SEPARATE_SPECULAR_COLOR if separate else GL_SINGLE_COLOR)
        glMaterialfv(GL_FRONT, GL_AMBIENT, (0, 0, 0, 1))
        glMaterialfv(GL_FRONT, GL_DIFFUSE, DIFFUSE)
        glMaterialfv(GL_FRONT, GL_SPECULAR, SPEC)
        glMaterialf(GL_FRONT, GL_SHININESS, 12)
        glBindTexture(GL_TEXTURE_2D, int(np.ravel(glGenTextures(1))[0]))
        if min_filter in (GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR):
            glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, 1)
        glTexImage2D(GL_TEXTURE_2D, 0, fmt, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, TEX)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min_filter)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mag_filter)
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, env)
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, (0.2, 0.6, 0.9, 0.4))
        glEnable(GL_TEXTURE_2D)
        glShadeModel(shade)
        glNormal3f(0, 0, 1)
        z0, z1 = (-1.5, -20.0) if perspective else (0.0, 0.0)
        glBegin(GL_QUADS)
        for s, t, x, y, z in ((0, 0, -1, -1, z0), (3, 0, 1, -1, z0), (3, 3, 1, 1, z1),
                              (0, 3, -1, 1, z1)):
            glTexCoord2f(s, t)
            k = abs(z) if perspective else 0.9
            glVertex3f(x * k, y * k, z)
        glEnd()
        return ctx.read_rgba()
    finally:
        _context.set_current(None)


ENVS = [GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD]
FORMATS = [GL_RGBA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_ALPHA]


@pytest.mark.parametrize("separate", [False, True])
@pytest.mark.parametrize("fmt", FORMATS)
@pytest.mark.parametrize("env", ENVS)
def test_phong_win_textures_as_smooth_flat_lit(env, fmt, separate):
    args = (env, fmt, GL_NEAREST, GL_NEAREST, separate, False)
    smooth = _scene(GL_SMOOTH, *args)
    with warnings.catch_warnings():
        warnings.simplefilter("error", _missing.NoEffectWarning)
        phong = _scene(GL_PHONG_WIN, *args)
    _close(smooth, phong)
    if env != GL_DECAL or fmt in (GL_RGB, GL_RGBA):   # (DECAL of other bases: no effect)
        assert len(np.unique(smooth.reshape(-1, 4), axis=0)) > 20   # the texture shows


def _close(smooth, phong):
    diff = np.abs(smooth.astype(int) - phong.astype(int)).max(-1)
    assert diff.max() <= 1, f"max |Δ| {diff.max()}"
    assert (diff > 0).mean() < 0.06, f"{int((diff > 0).sum())} px differ"


@pytest.mark.parametrize("filters", [(GL_LINEAR, GL_LINEAR), (GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST),
                                     (GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR)])
def test_phong_win_textures_as_smooth_in_perspective(filters):
    """Perspective-correct coordinates, the level of detail and every filter: the same."""
    args = (GL_MODULATE, GL_RGBA, *filters, True, True)
    smooth = _scene(GL_SMOOTH, *args)
    phong = _scene(GL_PHONG_WIN, *args)
    _close(smooth, phong)


def test_phong_win_texture_hand_computed():
    """MODULATE + separate specular at pixel centres: round(255·clamp(d·t + s)), d the
    diffuse colour (n·l = 1), t the nearest texel / 255, s the specular colour (n·h = 1),
    in float32; alpha d_a·t_a (the secondary alpha is 0)."""
    img = _scene(GL_PHONG_WIN, GL_MODULATE, GL_RGBA, GL_NEAREST, GL_NEAREST, True, False)
    f32 = np.float32
    d, s = np.array(DIFFUSE, f32), np.array(SPEC[:3] + (0.0,), f32)
    for px, py in ((4, 4), (20, 10), (40, 33), (24, 20)):
        # window centre → object x in [-0.9, 0.9] → s in [0, 3] (repeat)
        xo = ((px + 0.5) / 48 * 2 - 1) / 0.9
        yo = ((py + 0.5) / 40 * 2 - 1) / 0.9
        si, ti = (xo + 1) / 2 * 3, (yo + 1) / 2 * 3
        texel = TEX[int(np.floor(ti * 16)) % 16, int(np.floor(si * 16)) % 16].astype(f32) * f32(1 / 255)
        want = np.rint(np.clip(np.clip(d * texel, 0, 1) + s, 0, 1).astype(f32) * f32(255))
        assert img[img.shape[0] - 1 - py, px].tolist() == want.astype(int).tolist(), (px, py)
