"""Texturing against Mesa (GL 2.1 §3.8, docs/GL-SEMANTICS.md §14): a lit textured quad in
perspective under each filter, wrap mode, environment mode and base format, with separate
specular (the colour sum after texturing)."""

import numpy as np
import pytest

from phong.conformance.metrics import TARGETS, compare, unstable_mask
from phong.conformance.runner import JITTERS, phong_render
from phong.reference import mesa

W = H = 96
_RNG = np.random.default_rng(7)
TEX = _RNG.integers(0, 256, (6, 5, 4), dtype=np.uint8)
CHECKER = np.kron((np.indices((4, 4)).sum(0) % 2)[..., None] * np.array([200, 180, 40, 255])
                  + (1 - np.indices((4, 4)).sum(0) % 2)[..., None] * np.array([30, 60, 160, 128]),
                  np.ones((1, 1, 1))).astype(np.uint8)

_FORMATS = {"rgba": ("GL_RGBA", "GL_RGBA", 4), "rgb": ("GL_RGB", "GL_RGB", 3),
            "luminance": ("GL_LUMINANCE", "GL_LUMINANCE", 1),
            "luminance_alpha": ("GL_LUMINANCE_ALPHA", "GL_LUMINANCE_ALPHA", 2),
            "intensity": ("GL_INTENSITY", "GL_LUMINANCE", 1), "alpha": ("GL_ALPHA", "GL_ALPHA", 1)}


def _scene(GL, GLU, GLUT, filt="GL_LINEAR", wrap="GL_REPEAT", env="GL_MODULATE",
           fmt="rgba", image=TEX, separate=True, lit=True, span=(-0.6, 1.8), matrix=False):
    GL.glClearColor(0.1, 0.1, 0.15, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(50, 1, 0.5, 20)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(0, 1.2, 2.6, 0, 0, -0.5, 0, 1, 0)
    GL.glEnable(GL.GL_DEPTH_TEST)
    if lit:
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.5, 2, 1.5, 1))
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.9, 0.85, 0.8, 0.7))
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (1, 1, 1, 1))
        GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 20)
        if separate:
            GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
    else:
        GL.glColor4f(0.8, 0.7, 0.9, 0.6)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    if image is not None:   # (None: keep the bound texture)
        internal, src, n = _FORMATS[fmt]
        data = np.ascontiguousarray(image[..., :n] if n > 1 or fmt != "alpha"
                                    else image[..., 3:])
        tex = GL.glGenTextures(1)
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, getattr(GL, internal), image.shape[1],
                        image.shape[0], 0, getattr(GL, src), GL.GL_UNSIGNED_BYTE, data)
    for p in (GL.GL_TEXTURE_MIN_FILTER, GL.GL_TEXTURE_MAG_FILTER):
        GL.glTexParameteri(GL.GL_TEXTURE_2D, p, getattr(GL, filt))
    for p in (GL.GL_TEXTURE_WRAP_S, GL.GL_TEXTURE_WRAP_T):
        GL.glTexParameteri(GL.GL_TEXTURE_2D, p, getattr(GL, wrap))
    GL.glTexParameterfv(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_BORDER_COLOR, (0.9, 0.2, 0.3, 0.5))
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, getattr(GL, env))
    GL.glTexEnvfv(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_COLOR, (0.2, 0.8, 0.4, 0.3))
    if matrix:
        GL.glMatrixMode(GL.GL_TEXTURE)
        GL.glRotatef(30, 0, 0, 1)
        GL.glScalef(1.5, 0.8, 1)
        GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glEnable(GL.GL_TEXTURE_2D)
    a, b = span
    GL.glBegin(GL.GL_QUADS)
    for (x, z), (s, t) in zip(((-1, 0.8), (1, 0.8), (1, -1.8), (-1, -1.8)),
                              ((a, a), (b, a), (b, b), (a, b)), strict=True):
        GL.glNormal3f(0, 1, 0)
        GL.glTexCoord2f(s, t)
        GL.glVertex3f(x, -0.4, z)
    GL.glEnd()


def _match(draw):
    """Targets on the pixels Mesa itself decides stably: a texel boundary that a 1/256
    pixel shift of the viewport moves is left out, as the conformance corpus does
    (a nearest texel chosen by a hair differs by a whole texel)."""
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


@pytest.mark.parametrize("filt", ["GL_NEAREST", "GL_LINEAR"])
@pytest.mark.parametrize("wrap", ["GL_REPEAT", "GL_CLAMP_TO_EDGE", "GL_MIRRORED_REPEAT",
                                  "GL_CLAMP", "GL_CLAMP_TO_BORDER"])
def test_filters_and_wraps(mesa_ok, filt, wrap):
    _match(lambda GL, GLU, GLUT: _scene(GL, GLU, GLUT, filt=filt, wrap=wrap))


@pytest.mark.parametrize("env", ["GL_MODULATE", "GL_DECAL", "GL_REPLACE", "GL_BLEND", "GL_ADD"])
@pytest.mark.parametrize("fmt", list(_FORMATS))
def test_environment_and_formats(mesa_ok, env, fmt):
    _match(lambda GL, GLU, GLUT: _scene(GL, GLU, GLUT, env=env, fmt=fmt, filt="GL_NEAREST"))


@pytest.mark.parametrize("separate", [True, False])
def test_checker_lit_with_texture_matrix(mesa_ok, separate):
    _match(lambda GL, GLU, GLUT: _scene(GL, GLU, GLUT, image=CHECKER, separate=separate,
                                        matrix=True))


def test_unlit_linear(mesa_ok):
    _match(lambda GL, GLU, GLUT: _scene(GL, GLU, GLUT, lit=False))


def test_copy_framebuffer_into_a_texture(mesa_ok):
    """glCopyTexImage2D of a lit sphere, then drawn as the texture of a quad."""
    def draw(GL, GLU, GLUT):
        GL.glClearColor(0.3, 0.1, 0.2, 1.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GLUT.glutSolidSphere(0.7, 24, 18)
        tex = GL.glGenTextures(1)
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        GL.glCopyTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 16, 16, 64, 64, 0)
        GL.glCopyTexSubImage2D(GL.GL_TEXTURE_2D, 0, 0, 0, 40, 40, 16, 8)
        for p in (GL.GL_TEXTURE_MIN_FILTER, GL.GL_TEXTURE_MAG_FILTER):
            GL.glTexParameteri(GL.GL_TEXTURE_2D, p, GL.GL_NEAREST)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        _scene(GL, GLU, GLUT, filt="GL_NEAREST", image=None)

    _match(draw)


_COMBINES = {
    "replace": ("GL_REPLACE", "GL_REPLACE", {}),
    "modulate_x2": ("GL_MODULATE", "GL_MODULATE", {"GL_RGB_SCALE": 2.0}),
    "add": ("GL_ADD", "GL_ADD", {"GL_SOURCE1_RGB": "GL_CONSTANT"}),
    "add_signed_x4": ("GL_ADD_SIGNED", "GL_ADD_SIGNED", {"GL_RGB_SCALE": 4.0,
                                                        "GL_ALPHA_SCALE": 2.0}),
    "interpolate": ("GL_INTERPOLATE", "GL_INTERPOLATE",
                    {"GL_SOURCE2_RGB": "GL_PRIMARY_COLOR",
                     "GL_OPERAND2_RGB": "GL_ONE_MINUS_SRC_ALPHA"}),
    "subtract": ("GL_SUBTRACT", "GL_SUBTRACT", {"GL_OPERAND0_RGB": "GL_ONE_MINUS_SRC_COLOR",
                                                "GL_SOURCE1_RGB": "GL_CONSTANT"}),
    "dot3_rgb": ("GL_DOT3_RGB", "GL_MODULATE", {}),
    "dot3_rgba": ("GL_DOT3_RGBA", "GL_MODULATE", {"GL_SOURCE1_RGB": "GL_CONSTANT"}),
    "operands": ("GL_MODULATE", "GL_INTERPOLATE",
                 {"GL_OPERAND0_RGB": "GL_SRC_ALPHA", "GL_OPERAND1_RGB": "GL_ONE_MINUS_SRC_COLOR",
                  "GL_OPERAND0_ALPHA": "GL_ONE_MINUS_SRC_ALPHA", "GL_SOURCE2_ALPHA": "GL_ONE",
                  "GL_SOURCE1_ALPHA": "GL_ZERO"}),
}


@pytest.mark.parametrize("case", list(_COMBINES))
def test_combine(mesa_ok, case):
    """GL_COMBINE (§3.8.13): each function with a choice of sources, operands and scales,
    on a lit quad with separate specular."""
    rgb, alpha, extra = _COMBINES[case]

    def draw(GL, GLU, GLUT):
        def setup():
            GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_COMBINE_RGB, getattr(GL, rgb))
            GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_COMBINE_ALPHA, getattr(GL, alpha))
            for name, v in extra.items():
                if isinstance(v, str):
                    GL.glTexEnvi(GL.GL_TEXTURE_ENV, getattr(GL, name), getattr(GL, v))
                else:
                    GL.glTexEnvf(GL.GL_TEXTURE_ENV, getattr(GL, name), v)
        setup()
        _scene(GL, GLU, GLUT, env="GL_COMBINE", filt="GL_NEAREST")

    _match(draw)
