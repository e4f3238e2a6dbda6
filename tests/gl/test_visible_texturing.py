"""Texturing and fog without blending, alpha test, stencil, logic op or scissor run on the
visibility path's winners (phong.pipeline.texturing.shade_visible): the framebuffer must be
the ordered path's bit for bit (colour and depth), over random scenes of every texture
setup (filters, mipmaps, wraps, environments, base formats, q ≠ 1, several units, 1D),
fog mode, shading, two-sided lighting, depth function and mask, culling and clipping."""

import numpy as np
import pytest

from phong.gl import GL, Context, _context
from phong.pipeline import fragment

MIN_FILTERS = (GL.GL_NEAREST, GL.GL_LINEAR, GL.GL_NEAREST_MIPMAP_NEAREST,
               GL.GL_LINEAR_MIPMAP_NEAREST, GL.GL_NEAREST_MIPMAP_LINEAR,
               GL.GL_LINEAR_MIPMAP_LINEAR)
WRAPS = (GL.GL_REPEAT, GL.GL_CLAMP, GL.GL_CLAMP_TO_EDGE, GL.GL_CLAMP_TO_BORDER,
         GL.GL_MIRRORED_REPEAT)
ENVS = (GL.GL_MODULATE, GL.GL_DECAL, GL.GL_BLEND, GL.GL_REPLACE, GL.GL_ADD, GL.GL_COMBINE)
FORMATS = (GL.GL_RGBA, GL.GL_RGB, GL.GL_LUMINANCE, GL.GL_ALPHA, GL.GL_LUMINANCE_ALPHA,
           GL.GL_INTENSITY)
FUNCS = (GL.GL_NEVER, GL.GL_LESS, GL.GL_EQUAL, GL.GL_LEQUAL, GL.GL_GREATER, GL.GL_NOTEQUAL,
         GL.GL_GEQUAL, GL.GL_ALWAYS)


def _texture(rng, unit: int) -> None:
    GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
    one_d = rng.random() < 0.15
    target = GL.GL_TEXTURE_1D if one_d else GL.GL_TEXTURE_2D
    GL.glBindTexture(target, GL.glGenTextures(1))
    w = int(rng.choice([1, 2, 4, 8, 16, 32, 5]))
    h = 1 if one_d else int(rng.choice([1, 2, 4, 8, 16, 3]))
    minf = int(rng.choice(MIN_FILTERS))
    if minf not in (GL.GL_NEAREST, GL.GL_LINEAR):
        GL.glTexParameteri(target, GL.GL_GENERATE_MIPMAP, GL.GL_TRUE)
    img = rng.integers(0, 256, (h, w, 4), dtype=np.uint8)
    fmt = int(rng.choice(FORMATS))
    if one_d:
        GL.glTexImage1D(target, 0, fmt, w, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    else:
        GL.glTexImage2D(target, 0, fmt, w, h, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glTexParameteri(target, GL.GL_TEXTURE_MIN_FILTER, minf)
    GL.glTexParameteri(target, GL.GL_TEXTURE_MAG_FILTER, int(rng.choice([GL.GL_NEAREST,
                                                                         GL.GL_LINEAR])))
    GL.glTexParameteri(target, GL.GL_TEXTURE_WRAP_S, int(rng.choice(WRAPS)))
    GL.glTexParameteri(target, GL.GL_TEXTURE_WRAP_T, int(rng.choice(WRAPS)))
    GL.glTexParameterfv(target, GL.GL_TEXTURE_BORDER_COLOR, tuple(rng.random(4)))
    if rng.random() < 0.3:
        GL.glTexParameterf(target, GL.GL_TEXTURE_MIN_LOD, float(rng.uniform(-1, 2)))
        GL.glTexEnvf(GL.GL_TEXTURE_FILTER_CONTROL, GL.GL_TEXTURE_LOD_BIAS,
                     float(rng.uniform(-1, 1)))
    env = int(rng.choice(ENVS))
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, env)
    GL.glTexEnvfv(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_COLOR, tuple(rng.random(4)))
    if env == GL.GL_COMBINE:
        GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_COMBINE_RGB,
                     int(rng.choice([GL.GL_MODULATE, GL.GL_ADD_SIGNED, GL.GL_INTERPOLATE,
                                     GL.GL_DOT3_RGB])))
        GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_SOURCE1_RGB,
                     int(rng.choice([GL.GL_PREVIOUS, GL.GL_CONSTANT, GL.GL_PRIMARY_COLOR])))
    GL.glEnable(target)
    if rng.random() < 0.3:
        GL.glMatrixMode(GL.GL_TEXTURE)
        GL.glRotatef(float(rng.uniform(0, 90)), 0.0, 0.0, 1.0)
        GL.glScalef(float(rng.uniform(0.5, 3)), float(rng.uniform(0.5, 3)), 1.0)
        GL.glMatrixMode(GL.GL_MODELVIEW)


def _scene(seed: int) -> None:
    rng = np.random.default_rng(seed)
    GL.glClearColor(*rng.random(4))
    GL.glClearDepth(float(rng.choice([1.0, 0.7])))
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    if rng.random() < 0.85:
        GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(int(rng.choice(FUNCS, p=[.02, .4, .05, .25, .1, .06, .06, .06])))
    GL.glDepthMask(bool(rng.random() < 0.8))
    if rng.random() < 0.3:
        GL.glEnable(GL.GL_CULL_FACE)
        GL.glCullFace(int(rng.choice([GL.GL_BACK, GL.GL_FRONT])))
    GL.glShadeModel(GL.GL_FLAT if rng.random() < 0.25 else GL.GL_SMOOTH)
    lit = rng.random() < 0.7
    if lit:
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (*rng.uniform(-2, 2, 3), 1.0))
        GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, int(rng.random() < 0.4))
        if rng.random() < 0.5:
            GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (*rng.random(3), 1.0))
        GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, float(rng.uniform(1, 60)))
        GL.glMaterialfv(GL.GL_BACK, GL.GL_DIFFUSE, tuple(rng.random(4)))
    fog = rng.random() < 0.6
    if fog:
        GL.glEnable(GL.GL_FOG)
        GL.glFogi(GL.GL_FOG_MODE, int(rng.choice([GL.GL_LINEAR, GL.GL_EXP, GL.GL_EXP2])))
        GL.glFogf(GL.GL_FOG_DENSITY, float(rng.uniform(0.05, 0.6)))
        GL.glFogf(GL.GL_FOG_START, float(rng.uniform(0, 4)))
        GL.glFogf(GL.GL_FOG_END, float(rng.uniform(4, 12)))
        GL.glFogfv(GL.GL_FOG_COLOR, tuple(rng.random(4)))
    units = 0 if (fog and rng.random() < 0.3) else int(rng.choice([1, 1, 1, 2, 3]))
    for u in range(units):
        _texture(rng, u)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    for draw in range(int(rng.integers(1, 4))):
        if draw and rng.random() < 0.3:   # a state change between draws
            GL.glDepthFunc(int(rng.choice(FUNCS[1:])))
        GL.glBegin(GL.GL_TRIANGLES)
        for _ in range(3 * int(rng.integers(2, 9))):
            GL.glColor4f(*rng.random(4))
            GL.glNormal3f(*rng.uniform(-1, 1, 3))
            for u in range(units):
                GL.glMultiTexCoord4f(GL.GL_TEXTURE0 + u, *rng.uniform(-1.5, 2.5, 2), 0.0,
                                     float(rng.choice([1.0, 1.0, rng.uniform(0.5, 2)])))
            z = float(rng.uniform(-11, -0.6))
            GL.glVertex3f(*(rng.uniform(-0.8, 0.8, 2) * -z), z)
        GL.glEnd()
    GL.glFinish()


def _frame(seed: int, visible: bool, monkeypatch) -> tuple[bytes, bytes, int]:
    monkeypatch.setattr(_context, "VISIBLE_TEXTURING", visible)
    calls = [0]
    real = fragment.draw_ordered

    def counted(*a, **k):
        calls[0] += 1
        return real(*a, **k)

    monkeypatch.setattr(fragment, "draw_ordered", counted)
    ctx = Context(40, 40)
    _scene(seed)
    return ctx.color.tobytes(), ctx.read_depth().tobytes(), calls[0]


@pytest.mark.parametrize("seed", range(150))
def test_visible_texturing_is_the_ordered_path(seed, monkeypatch):
    c1, d1, n1 = _frame(seed, True, monkeypatch)
    c0, d0, n0 = _frame(seed, False, monkeypatch)
    assert n1 == 0   # fog / texturing alone never took the ordered path (n0: it did)
    assert c1 == c0
    assert d1 == d0


def test_alpha_test_keeps_the_ordered_path(monkeypatch):
    """The alpha test depends on the textured colour: that draw stays ordered."""
    calls = []
    monkeypatch.setattr(fragment, "draw_ordered", lambda *a, **k: calls.append(1))
    Context(8, 8)
    GL.glEnable(GL.GL_FOG)
    GL.glEnable(GL.GL_ALPHA_TEST)
    GL.glBegin(GL.GL_TRIANGLES)
    for x, y in ((-1, -1), (1, -1), (0, 1)):
        GL.glVertex2f(x, y)
    GL.glEnd()
    GL.glFinish()
    assert calls == [1]
