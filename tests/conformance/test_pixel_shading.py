"""Texturing and fog of glBitmap / glDrawPixels / glCopyPixels fragments against Mesa
(GL 2.1 §3.6–3.8, §3.10; docs/GL-SEMANTICS.md §18): llvmpipe gives every fragment of a
rectangle the current texture coordinates (unit 0; the other units theirs for a bitmap,
(0, 0) for a pixel image), one texel per unit at λ = −∞, and the fog coordinate 0;
GL_DEPTH_COMPONENT images are neither textured nor fogged. Images, depths and errors
must be equal."""

import numpy as np
import pytest

from phong.conformance.runner import phong_modules
from phong.reference import mesa

RNG = np.random.default_rng(18)
IMG = RNG.integers(0, 256, 4 * 16 * 16, dtype=np.uint8)
TEX = RNG.integers(0, 256, (4, 4, 4), dtype=np.uint8)
TEX8 = RNG.integers(0, 256, (8, 8, 4), dtype=np.uint8)
BITS = bytes(RNG.integers(0, 256, 64, dtype=np.uint8))
DEPTH = RNG.random(16).astype(np.float32)

_ORTHO = [("glMatrixMode", "GL_PROJECTION"), ("glLoadIdentity",),
          ("glOrtho", 0.0, 64.0, 0.0, 48.0, -1.0, 1.0), ("glMatrixMode", "GL_MODELVIEW"),
          ("glClearColor", 0.1, 0.2, 0.3, 1.0), ("glClear", "GL_COLOR_BUFFER_BIT"),
          ("glColor4f", 0.9, 0.8, 0.7, 0.6)]


def _tex(filt="GL_NEAREST", env="GL_MODULATE", image=TEX, fmt="GL_RGBA", target="GL_TEXTURE_2D"):
    h, w = image.shape[:2]
    up = (("glTexImage1D", target, 0, fmt, w, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", image[0])
          if target == "GL_TEXTURE_1D" else
          ("glTexImage2D", target, 0, fmt, w, h, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", image))
    return [("glBindTexture", target, 0), up,
            ("glTexParameteri", target, "GL_TEXTURE_MIN_FILTER", filt),
            ("glTexParameteri", target, "GL_TEXTURE_MAG_FILTER", filt),
            ("glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", env),
            ("glEnable", target)]


def _fog(mode="GL_LINEAR", start=-1.0, end=0.5, density=1.0):
    return [("glEnable", "GL_FOG"), ("glFogi", "GL_FOG_MODE", mode),
            ("glFogf", "GL_FOG_START", start), ("glFogf", "GL_FOG_END", end),
            ("glFogf", "GL_FOG_DENSITY", density), ("glFogfv", "GL_FOG_COLOR", (1.0, 0.2, 0.0, 1.0))]


def _draws(post=(), bitmap=True):
    """A colour image, a bitmap, a copy of the image and a depth image."""
    post = list(post)
    bm = [("glBitmap", 16, 16, 0.0, 0.0, 0.0, 0.0, BITS)] if bitmap else []
    return ([("glRasterPos3f", 2.0, 2.0, -0.3)] + post
            + [("glDrawPixels", 16, 16, "GL_RGBA", "GL_UNSIGNED_BYTE", IMG),
               ("glRasterPos2f", 30.0, 2.0)] + post
            + bm + [("glRasterPos2f", 40.0, 24.0)] + post
            + [("glCopyPixels", 2, 2, 12, 12, "GL_COLOR"), ("glRasterPos2f", 5.0, 30.0)] + post
            + [("glDrawPixels", 4, 4, "GL_DEPTH_COMPONENT", "GL_FLOAT", DEPTH)])


_TC = [("glTexCoord2f", 0.6, 0.3)]
CASES = {
    "fog_linear": _ORTHO + _fog() + _draws(),
    "fog_linear_far": _ORTHO + _fog(start=-2.0, end=0.25) + _draws(),
    "fog_exp": _ORTHO + _fog("GL_EXP", 0.0, 1.0, 2.0) + _draws(),
    "fog_exp2": _ORTHO + _fog("GL_EXP2") + _draws(),
    "fog_coord": _ORTHO + _fog() + [("glFogi", "GL_FOG_COORD_SRC", "GL_FOG_COORD"),
                                    ("glFogCoordf", 0.4)] + _draws(),
    "fog_depth_test": _ORTHO + _fog() + [("glClear", "GL_DEPTH_BUFFER_BIT"),
                                         ("glEnable", "GL_DEPTH_TEST")] + _draws(),
    "tex_modulate": _ORTHO + _tex() + _TC + _draws(),
    "tex_replace_linear": _ORTHO + _tex("GL_LINEAR", "GL_REPLACE") + _TC + _draws(),
    "tex_decal": _ORTHO + _tex(env="GL_DECAL") + _TC + _draws(),
    "tex_blend": _ORTHO + _tex(env="GL_BLEND") + [
        ("glTexEnvfv", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_COLOR", (0.2, 0.5, 0.9, 0.3))] + _TC + _draws(),
    "tex_add_luminance": _ORTHO + _tex(env="GL_ADD", fmt="GL_LUMINANCE_ALPHA") + _TC + _draws(),
    "tex_alpha_intensity": _ORTHO + _tex("GL_LINEAR", fmt="GL_INTENSITY") + _TC + _draws(),
    # the current coordinates at the draw, not the raster position's, divided by q
    "tex_current_coords": _ORTHO + _tex() + [("glTexCoord2f", 0.1, 0.4)] + _draws(
        [("glTexCoord4f", 1.7, 0.7, 0.0, 2.0)]),
    # ... and for a pixel image not through the texture matrix (a bitmap under a texture
    # matrix takes other coordinates: not modelled, it warns)
    "tex_matrix_pixels": _ORTHO + _tex() + [
        ("glMatrixMode", "GL_TEXTURE"), ("glTranslatef", 0.5, 0.5, 0.0),
        ("glMatrixMode", "GL_MODELVIEW"), ("glTexCoord2f", 0.1, 0.4)] + _draws(
            [("glTexCoord4f", 1.7, 0.7, 0.0, 2.0)], bitmap=False),
    # glCopyPixels with a fragment operation is drawn as a textured quad, textured
    "tex_copy_depth_test": _ORTHO + _tex() + [("glEnable", "GL_DEPTH_TEST"),
                                              ("glDepthFunc", "GL_ALWAYS")] + _TC + _draws(),
    "tex_linear_edges": _ORTHO + _tex("GL_LINEAR") + [
        ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_WRAP_S", "GL_CLAMP_TO_EDGE"),
        ("glTexCoord2f", 0.97, -0.2)] + _draws(),
    "tex_mipmap": _ORTHO + _tex("GL_NEAREST", image=TEX8) + [
        ("glTexParameteri", "GL_TEXTURE_2D", "GL_GENERATE_MIPMAP", 1),
        ("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 8, 8, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", TEX8),
        ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", "GL_LINEAR_MIPMAP_LINEAR"),
        ("glTexCoord2f", 0.3, 0.55)] + _draws(),
    "tex_min_lod": _ORTHO + _tex("GL_NEAREST", image=TEX8) + [
        ("glTexParameteri", "GL_TEXTURE_2D", "GL_GENERATE_MIPMAP", 1),
        ("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 8, 8, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", TEX8),
        ("glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", "GL_NEAREST_MIPMAP_NEAREST"),
        ("glTexParameterf", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_LOD", 1.0),
        ("glTexCoord2f", 0.3, 0.55)] + _draws(),
    "tex_1d": _ORTHO + _tex("GL_LINEAR", target="GL_TEXTURE_1D") + _TC + _draws(),
    "tex_unit1": _ORTHO + [("glActiveTexture", "GL_TEXTURE1")] + _tex("GL_LINEAR", "GL_REPLACE") + [
        ("glActiveTexture", "GL_TEXTURE0"), ("glMultiTexCoord2f", "GL_TEXTURE1", 0.6, 0.3)] + _draws(),
    "tex_two_units": _ORTHO + _tex() + [("glActiveTexture", "GL_TEXTURE1")] + _tex("GL_LINEAR", "GL_ADD", TEX8) + [
        ("glActiveTexture", "GL_TEXTURE0"), ("glMultiTexCoord2f", "GL_TEXTURE1", 0.2, 0.8)] + _TC + _draws(),
    "tex_unit1_copy_quad": _ORTHO + [("glActiveTexture", "GL_TEXTURE1")] + _tex("GL_LINEAR", "GL_MODULATE") + [
        ("glActiveTexture", "GL_TEXTURE0"), ("glMultiTexCoord2f", "GL_TEXTURE1", 0.6, 0.3),
        ("glEnable", "GL_DEPTH_TEST"), ("glDepthFunc", "GL_ALWAYS")] + _draws(),
    # a bitmap under unit 0's texture matrix samples at the bitmap texture's own (s, t):
    # the 512×32 cache's for small bitmaps, the bitmap's for big ones (measured)
    "tex_matrix_bitmap": _ORTHO + _tex() + _TC + [
        ("glMatrixMode", "GL_TEXTURE"), ("glTranslatef", 0.25, 0.5, 0.0), ("glScalef", 2.0, 3.0, 1.0),
        ("glMatrixMode", "GL_MODELVIEW"), ("glRasterPos2f", 3.0, 4.0),
        ("glBitmap", 16, 12, 0.0, 0.0, 17.0, 1.0, BITS), ("glBitmap", 16, 12, 0.0, 0.0, 0.0, 0.0, BITS),
        ("glRasterPos2f", 2.0, 20.0), ("glBitmap", 32, 24, 0.0, 0.0, 0.0, 0.0, BITS * 2),
        ("glRasterPos2f", 40.0, 2.0), ("glBitmap", 20, 36, 0.0, 0.0, 0.0, 0.0, BITS * 3),
        ("glRasterPos2f", 2.0, 20.0),
        ("glDrawPixels", 4, 4, "GL_RGB", "GL_UNSIGNED_BYTE", BITS[:48])],
    "tex_fog_alpha_test": _ORTHO + _tex() + _fog() + [("glEnable", "GL_ALPHA_TEST"),
                                                        ("glAlphaFunc", "GL_GREATER", 0.3)] + _TC + _draws(),
    "tex_blend_func": _ORTHO + _tex(env="GL_REPLACE") + [
        ("glEnable", "GL_BLEND"), ("glBlendFunc", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA")] + _TC + _draws(),
    "tex_combine": _ORTHO + _tex() + [
        ("glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_COMBINE"),
        ("glTexEnvi", "GL_TEXTURE_ENV", "GL_COMBINE_RGB", "GL_INTERPOLATE"),
        ("glTexEnvi", "GL_TEXTURE_ENV", "GL_SOURCE2_RGB", "GL_CONSTANT"),
        ("glTexEnvfv", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_COLOR", (0.2, 0.5, 0.9, 0.3)),
        ("glTexEnvi", "GL_TEXTURE_ENV", "GL_COMBINE_ALPHA", "GL_ADD")] + _TC + _draws(),
    "tex_scissor_mask": _ORTHO + _tex("GL_LINEAR") + [
        ("glEnable", "GL_SCISSOR_TEST"), ("glScissor", 3, 1, 50, 40), ("glColorMask", 1, 0, 1, 1),
        ] + _TC + _draws(),
    "tex_zoom": _ORTHO + _tex("GL_LINEAR") + [("glPixelZoom", 2.0, 3.0)] + _TC + _draws(),
}


def _resolve(GL, arg):
    if isinstance(arg, str):
        return int(getattr(GL, arg))
    return arg


def _run(GL, calls):
    out = []
    names = {}
    for name, *args in calls:
        if name == "glBindTexture":   # a texture name per target, made once
            t = args[0]
            if t not in names:
                names[t] = int(np.ravel(GL.glGenTextures(1))[0])
            args = [t, names[t]]
        try:
            getattr(GL, name)(*[_resolve(GL, a) for a in args])
            err = 0
        except Exception as e:
            err = int(getattr(e, "err", -1))
        out.append((name, err))
    return out


@pytest.mark.parametrize("case", list(CASES))
def test_pixel_shading_matches_mesa(mesa_ok, case):
    calls = CASES[case]
    gl_m, _glu, _glut = mesa.modules()
    with mesa.MesaSession(64, 48) as s:
        ref = _run(gl_m, calls)
        ref_img, ref_depth = s.read()
    from phong.gl import _context

    gl_p, _glu, _glut = phong_modules()
    ctx = _context.make_context(64, 48, False)
    try:
        got = _run(gl_p, calls)
        img = ctx.read_rgba()[::-1]
        depth = ctx.read_depth()[::-1]
    finally:
        _context.set_current(None)
    assert got == ref, "errors differ"
    diff = np.abs(img.astype(int) - ref_img.astype(int)).max(-1)
    assert diff.max() == 0, f"{int((diff > 0).sum())} px differ (max {diff.max()})"
    assert np.array_equal(depth, ref_depth), f"{int((depth != ref_depth).sum())} depths differ"


def test_no_warning_but_for_a_bitmap_under_another_units_texture_matrix():
    """Fog and texturing of rectangles are applied (no NoEffectWarning), a bitmap under
    unit 0's texture matrix too (its own coordinates, measured); under another unit's
    texture matrix it still warns (llvmpipe's coordinates there are not modelled)."""
    import warnings

    from phong.gl import _context, _missing

    gl_p, _glu, _glut = phong_modules()
    _context.make_context(64, 48, False)
    try:
        _missing._warned.clear()
        with warnings.catch_warnings():
            warnings.simplefilter("error", _missing.NoEffectWarning)
            _run(gl_p, CASES["tex_fog_alpha_test"])
            _run(gl_p, [("glMatrixMode", "GL_TEXTURE"), ("glTranslatef", 0.5, 0.0, 0.0),
                        ("glRasterPos2f", 3.0, 3.0), ("glBitmap", 8, 8, 0.0, 0.0, 0.0, 0.0, BITS),
                        ("glFlush",)])
        _run(gl_p, [("glActiveTexture", "GL_TEXTURE1")] + _tex("GL_LINEAR", "GL_ADD", TEX8)
             + [("glMatrixMode", "GL_TEXTURE"), ("glScalef", 2.0, 2.0, 1.0),
                ("glActiveTexture", "GL_TEXTURE0")])
        with pytest.warns(_missing.NoEffectWarning, match="texture matrix"):
            _run(gl_p, [("glRasterPos2f", 3.0, 3.0), ("glBitmap", 8, 8, 0.0, 0.0, 0.0, 0.0, BITS)])
    finally:
        _context.set_current(None)
