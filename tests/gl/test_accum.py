"""The accumulation buffer (phong.gl._accum): hand-computed values of Mesa's arithmetic,
GL errors and state, and phong against Mesa llvmpipe on a GLX pbuffer with a 16-bit
accumulation buffer (phong.reference.glx: a GLX window on a private Xvfb that the
reference starts; a missing Xvfb fails the test, never skips it)."""

import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

import phong.gl
from phong.gl import GLUT, Context, _accum
from phong.gl.GL import *

W, H = 24, 16


@pytest.fixture
def mesa_accum():
    """``run(draw, w, h)``: draw(GL)'s results on phong (GLUT_ACCUM) and on llvmpipe (GLX)."""
    from phong.reference import glx, mesa

    ok, why = mesa.available()
    if not ok:
        pytest.fail(f"Mesa llvmpipe reference unavailable: {why}", pytrace=False)
    ok, why = glx.available()
    if not ok:
        pytest.fail(f"Xvfb + GLX reference unavailable: {why}", pytrace=False)

    def run(draw, w=W, h=H):
        from phong.gl import GL as PG

        Context(w, h, accum=True)
        ours = draw(PG)
        got = {}
        mesa.MesaReference(w, h, accum=True).render(lambda GL, GLU, GLUT:
                                                    got.update(out=draw(GL)))
        return ours, got["out"]

    return run


def accum_ctx(w=4, h=2):
    return Context(w, h, accum=True)


def stored(ctx):
    return ctx.accum.copy()


# -- hand-computed arithmetic (docs/GL-SEMANTICS.md §16) ---------------------------------


@pytest.mark.parametrize("c, want", [(0.5, 16383), (1.0, 32767), (-1.0, -32768), (0.0, 0),
                                     (2.0, 32767), (-3.0, -32768), (1e-5, 0), (0.25, 8191)])
def test_clear_value_is_float_to_short(c, want):
    # ((int)(65535·c) − 1) / 2 with C division: 0.5 → (32767 − 1) / 2; −1 → −65536 / 2
    ctx = accum_ctx()
    glClearAccum(c, c, c, c)
    glClear(GL_ACCUM_BUFFER_BIT)
    assert (stored(ctx) == want).all()
    assert np.allclose(glGetFloatv(GL_ACCUM_CLEAR_VALUE), np.clip(c, -1, 1))


def test_add_and_mult_truncate_and_wrap():
    ctx = accum_ctx()
    glAccum(GL_ADD, 0.5)                # (short)(16383.5) = 16383
    assert (stored(ctx) == 16383).all()
    glAccum(GL_ADD, -0.25)              # (short)(−8191.75) = −8191 (toward zero)
    assert (stored(ctx) == 8192).all()
    glAccum(GL_MULT, 4.5)               # 36864 keeps its low 16 bits: −28672
    assert (stored(ctx) == 36864 - 65536).all()
    glAccum(GL_ADD, 0.5)                # −28672 + 16383, no saturation
    assert (stored(ctx) == -12289).all()
    glAccum(GL_MULT, -0.1)              # (short)(1228.9) = 1228
    assert (stored(ctx) == 1228).all()
    glAccum(GL_ADD, 1.0)                # 1228 + 32767 wraps
    assert (stored(ctx) == 1228 + 32767 - 65536).all()


def test_load_decodes_srgb_and_return_encodes():
    ctx = accum_ctx(2, 1)
    glClearColor(128 / 255, 1.0, 0.0, 128 / 255)
    glClear(GL_COLOR_BUFFER_BIT)
    glAccum(GL_LOAD, 1.0)
    lin = ((128 / 255 + 0.055) / 1.055) ** 2.4   # sRGB 128 → 0.2158605...
    want = [int(np.float32(lin) * np.float32(32767)), 32767, 0,
            int(np.float32(128 * np.float32(1 / 255)) * np.float32(32767))]
    assert want == [7073, 32767, 0, 16447]
    assert (stored(ctx) == want).all()
    glAccum(GL_RETURN, 1.0)     # back through sRGB: the same bytes
    assert ctx.read_rgba()[0, 0].tolist() == [128, 255, 0, 128]
    glAccum(GL_RETURN, 0.5)     # half the linear light: sRGB 92.37 → 92, 187.52 → 188
    assert ctx.read_rgba()[0, 0].tolist() == [92, 188, 0, 64]


@pytest.mark.parametrize("v", [1.0, 0.8120541572570801, 0.5, 0.337, 0.9999])
def test_load_of_every_byte_matches_mesa(mesa_accum, v):
    """GL_LOAD of all 256 bytes in R, G and B (and alpha), the stored shorts read whole
    through GL_MULT 256 as in the sequence test: Mesa's decode table to the last bit."""
    b = np.arange(256, dtype=np.uint8).reshape(16, 16)
    img = np.ascontiguousarray(np.stack([b, b[::-1], b.T, b], -1))

    def draw(GL):
        GL.glWindowPos2i(0, 0)
        GL.glDrawPixels(16, 16, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
        GL.glAccum(GL.GL_LOAD, v)
        out = []
        for op, k in (("GL_RETURN", 1.0), ("GL_MULT", 256.0), ("GL_RETURN", 1.0),
                      ("GL_RETURN", -1.0)):
            GL.glAccum(getattr(GL, op), k)
            if op == "GL_RETURN":
                out.append(_read(GL, 16, 16))
        return np.stack(out)

    ours, theirs = mesa_accum(draw, 16, 16)
    bad = (ours != theirs).any(-1)
    assert not bad.any(), f"{int(bad.sum())} px differ; first at {np.argwhere(bad)[0]}"


def test_srgb_tables():
    b = np.arange(256)
    assert (_accum.srgb_encode(_accum.srgb_decode(b)) == b).all()   # round trip
    assert _accum.srgb_encode(np.float32([0, -1, np.nan, 1, 2, 2.0 ** -14])).tolist() == \
        [0, 0, 0, 255, 255, 0]
    x = np.linspace(0, 1, 10001, dtype=np.float32)
    ideal = np.where(x < 0.0031308, 12.92 * x, 1.055 * x.astype(np.float64) ** (1 / 2.4) - 0.055)
    assert np.abs(_accum.srgb_encode(x) - ideal * 255).max() < 0.54
    assert (np.diff(_accum.srgb_encode(x).astype(int)) >= 0).all()


def test_accum_adds_and_return_respects_mask_and_scissor():
    ctx = accum_ctx(4, 2)
    glClearColor(1.0, 1.0, 1.0, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glAccum(GL_ACCUM, 0.25)
    glAccum(GL_ACCUM, 0.25)
    assert (stored(ctx) == 2 * 8191).all()
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_SCISSOR_TEST)
    glScissor(1, 0, 2, 1)
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE)
    glAccum(GL_RETURN, 2.0)
    img = ctx.read_rgba()[::-1]
    assert img[0, 1].tolist() == [255, 0, 255, 255] == img[0, 2].tolist()
    assert (img[0, [0, 3]] == 0).all() and (img[1] == 0).all()
    glClearAccum(0.5, 0.5, 0.5, 0.5)
    glClear(GL_ACCUM_BUFFER_BIT)        # the scissor box only
    assert (stored(ctx)[0, 1:3] == 16383).all() and (stored(ctx)[0, 0] == 16382).all()


# -- errors and state ----------------------------------------------------------------------


def _error(fn, *args):
    try:
        fn(*args)
    except phong.gl.GLError as e:
        return e.err
    return glGetError()


def test_errors():
    Context(4, 4)                    # no GLUT_ACCUM: no accumulation buffer
    assert _error(glAccum, GL_LOAD, 1.0) == GL_INVALID_OPERATION
    assert _error(glAccum, GL_ACCUM_BUFFER_BIT, 1.0) == GL_INVALID_ENUM   # enum checked first
    assert _error(glClear, GL_ACCUM_BUFFER_BIT) == GL_NO_ERROR             # not an error
    assert glGetIntegerv(GL_ACCUM_RED_BITS) == 0
    accum_ctx()
    assert _error(glAccum, GL_TEXTURE_2D, 1.0) == GL_INVALID_ENUM
    for fn, args in ((glAccum, (GL_ACCUM, 1.0)), (glClearAccum, (0, 0, 0, 0))):
        glBegin(GL_TRIANGLES)
        fn(*args)                    # recorded; reported after glEnd, as PyOpenGL does
        assert _error(glEnd) == GL_INVALID_OPERATION
    for q in (GL_ACCUM_RED_BITS, GL_ACCUM_GREEN_BITS, GL_ACCUM_BLUE_BITS, GL_ACCUM_ALPHA_BITS):
        assert glGetIntegerv(q) == 16


def test_push_attrib_display_list_and_select_mode():
    ctx = accum_ctx()
    glClearAccum(0.25, 0.5, 0.75, 1.0)
    glPushAttrib(GL_ACCUM_BUFFER_BIT)
    glClearAccum(0, 0, 0, 0)
    glPopAttrib()
    assert np.allclose(glGetFloatv(GL_ACCUM_CLEAR_VALUE), [0.25, 0.5, 0.75, 1.0])
    lst = glGenLists(1)
    glNewList(lst, GL_COMPILE)
    glAccum(GL_ADD, 0.5)
    glEndList()
    assert (stored(ctx) == 0).all()
    glCallList(lst)
    glCallList(lst)
    assert (stored(ctx) == 2 * 16383).all()
    glSelectBuffer(16)
    glRenderMode(GL_SELECT)
    glAccum(GL_ADD, 0.5)             # Mesa accumulates in GL_RENDER mode only
    glRenderMode(GL_RENDER)
    assert (stored(ctx) == 2 * 16383).all()


def test_glut_accum_window():
    GLUT.glutInit()
    GLUT.glutInitDisplayMode(GLUT.GLUT_RGB | GLUT.GLUT_ACCUM)
    GLUT.glutInitWindowSize(8, 8)
    GLUT.glutCreateWindow(b"accum")
    assert glGetIntegerv(GL_ACCUM_BLUE_BITS) == 16
    assert GLUT.glutGet(GLUT.GLUT_WINDOW_ACCUM_RED_SIZE) == 16
    glAccum(GL_LOAD, 1.0)
    GLUT.glutInitDisplayMode(GLUT.GLUT_RGB)
    GLUT.glutCreateWindow(b"plain")
    assert GLUT.glutGet(GLUT.GLUT_WINDOW_ACCUM_RED_SIZE) == 0
    assert _error(glAccum, GL_LOAD, 1.0) == GL_INVALID_OPERATION


# -- against Mesa llvmpipe (GLX window, 16-bit accumulation buffer) -------------------------


def _read(GL, w, h):
    px = GL.glReadPixels(0, 0, w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)   # bytes, as PyOpenGL
    return np.frombuffer(px, np.uint8).reshape(h, w, 4).copy()


def _set_accum(GL, base, n):
    """acc = base + x + n·y in every channel: scissored GL_ADDs of exact shorts."""
    GL.glClearAccum(0, 0, 0, 0)
    GL.glClear(GL.GL_ACCUM_BUFFER_BIT)
    GL.glEnable(GL.GL_SCISSOR_TEST)

    def add(k, x, y, w, h):
        GL.glScissor(x, y, w, h)
        GL.glAccum(GL.GL_ADD, (k + 0.5) / 32767)

    add(base, 0, 0, n, n)
    bit = 1
    while bit < n:
        for x0 in range(bit, n, 2 * bit):
            add(bit, x0, 0, bit, n)
            add(n * bit, 0, x0, n, bit)
        bit *= 2
    GL.glDisable(GL.GL_SCISSOR_TEST)


def test_srgb_encode_is_mesas(mesa_accum):
    """GL_RETURN of 4096 accumulated values at 15 scales: every float32 class (b >> 12)
    of [2^-14, 1] Mesa's sRGB encoding distinguishes, equal to llvmpipe's bytes."""
    n = 64

    def draw(GL):
        out = []
        for e in range(-14, 1):
            _set_accum(GL, 4096, n)
            GL.glAccum(GL.GL_RETURN, float(np.float32(2.0 ** e / 4096 * 32767)))
            out.append(_read(GL, n, n))
        return np.stack(out)

    ours, theirs = mesa_accum(draw, n, n)
    assert ours.shape == (15, n, n, 4)
    assert (ours == theirs).all(), f"{int((ours != theirs).any(-1).sum())} px differ"


_OPS = st.one_of(
    st.tuples(st.sampled_from(["clear"]), st.floats(-1.5, 1.5, width=32)),
    st.tuples(st.sampled_from(["add", "mult", "load", "accum", "return"]),
              st.one_of(st.floats(-1, 1, width=32), st.floats(-4, 4, width=32),
                        st.sampled_from([0.0, 0.5, 1.0, 0.125, 1 / 3, 2.0, -1.0, 1 / 8]))),
    st.tuples(st.sampled_from(["mask"]), st.tuples(*[st.booleans()] * 4)),
    st.tuples(st.sampled_from(["scissor"]),
              st.tuples(st.integers(-2, W), st.integers(-2, H), st.integers(0, W + 2),
                        st.integers(0, H + 2))),
    st.tuples(st.sampled_from(["quad"]), st.tuples(*[st.floats(0, 1, width=32)] * 3)),
)
_NAMES = {"add": "GL_ADD", "mult": "GL_MULT", "load": "GL_LOAD", "accum": "GL_ACCUM",
          "return": "GL_RETURN"}


def _program(seed, ops):
    rng = np.random.default_rng(seed)
    img = rng.integers(0, 256, (H, W, 4), dtype=np.uint8)

    def draw(GL):
        GL.glWindowPos2i(0, 0)
        GL.glDrawPixels(W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, np.ascontiguousarray(img))
        out = []
        for name, v in ops:
            if name == "clear":
                GL.glClearAccum(v, v * 0.5, -v, v)
                GL.glClear(GL.GL_ACCUM_BUFFER_BIT)
            elif name == "mask":
                GL.glColorMask(*v)
            elif name == "scissor":
                GL.glEnable(GL.GL_SCISSOR_TEST)
                GL.glScissor(*v)
            elif name == "quad":   # two flat colours, the left and right halves: GL_FLAT
                GL.glShadeModel(GL.GL_FLAT)   # (smooth shading of a constant colour is only
                GL.glBegin(GL.GL_QUADS)       # within ±1 of llvmpipe's: 0.5 gave 127 vs 128)
                for x0, c in ((-1, v), (0, v[::-1])):
                    GL.glColor3f(*c)
                    for x, y in ((x0, -1), (x0 + 1, -1), (x0 + 1, 1), (x0, 1)):
                        GL.glVertex2f(x, y)
                GL.glEnd()
            else:
                GL.glAccum(getattr(GL, _NAMES[name]), v)
                if name == "return":
                    out.append(_read(GL, W, H))
        # probes: the whole 16 bits of each stored value, through GL_RETURN
        GL.glDisable(GL.GL_SCISSOR_TEST)
        GL.glColorMask(GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE)
        for op, v in (("GL_RETURN", 1.0), ("GL_RETURN", -1.0), ("GL_RETURN", 32.0),
                      ("GL_MULT", 256.0), ("GL_RETURN", 1.0), ("GL_RETURN", -1.0)):
            GL.glAccum(getattr(GL, op), v)
            if op == "GL_RETURN":
                out.append(_read(GL, W, H))
        return np.stack(out)

    return draw


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(seed=st.integers(0, 2 ** 16), ops=st.lists(_OPS, min_size=1, max_size=10))
@example(seed=0, ops=[("load", 0.8120541572570801)])  # 10 px off with the rounded sRGB table
def test_accum_sequences_match_mesa(mesa_accum, seed, ops):
    ours, theirs = mesa_accum(_program(seed, ops))
    bad = (ours != theirs).any(-1)
    assert not bad.any(), f"{int(bad.sum())} px differ; first at {np.argwhere(bad)[0]}"
