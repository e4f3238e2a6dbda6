"""glReadPixels: every format/type pair GL 2.1 allows, compared with Mesa llvmpipe value for
value (type, dtype and shape as PyOpenGL returns them), and every other pair's error code."""

import itertools

import numpy as np
import pytest

import phong.gl
from phong.gl import _pixels
from phong.gl.GL import *

N = 32
FORMAT_NAMES = ["GL_RED", "GL_GREEN", "GL_BLUE", "GL_ALPHA", "GL_RGB", "GL_RGBA", "GL_BGR",
                "GL_BGRA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_DEPTH_COMPONENT",
                "GL_STENCIL_INDEX", "GL_COLOR_INDEX"]
TYPE_NAMES = ["GL_UNSIGNED_BYTE", "GL_BYTE", "GL_UNSIGNED_SHORT", "GL_SHORT",
              "GL_UNSIGNED_INT", "GL_INT", "GL_FLOAT", "GL_BITMAP", "GL_UNSIGNED_BYTE_3_3_2",
              "GL_UNSIGNED_BYTE_2_3_3_REV", "GL_UNSIGNED_SHORT_5_6_5",
              "GL_UNSIGNED_SHORT_5_6_5_REV", "GL_UNSIGNED_SHORT_4_4_4_4",
              "GL_UNSIGNED_SHORT_4_4_4_4_REV", "GL_UNSIGNED_SHORT_5_5_5_1",
              "GL_UNSIGNED_SHORT_1_5_5_5_REV", "GL_UNSIGNED_INT_8_8_8_8",
              "GL_UNSIGNED_INT_8_8_8_8_REV", "GL_UNSIGNED_INT_10_10_10_2",
              "GL_UNSIGNED_INT_2_10_10_10_REV"]
PAIRS = list(itertools.product(FORMAT_NAMES, TYPE_NAMES))


def scene(GL):
    """N×N one-pixel quads: red 0..255 in turn, random green/blue/alpha, random depth."""
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0, N, 0, N, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    rng = np.random.default_rng(5)
    cols = rng.integers(0, 256, (N * N, 4))
    cols[:, 0] = np.arange(N * N) % 256
    cols[::7, :3] = rng.integers(200, 256, (len(cols[::7]), 3))   # luminance saturates
    z = rng.uniform(-0.999, 0.999, N * N)
    GL.glBegin(GL.GL_QUADS)
    for i in range(N * N):
        x, y = i % N, i // N
        GL.glColor4ub(*(int(c) for c in cols[i]))
        for vx, vy in ((x, y), (x + 1, y), (x + 1, y + 1), (x, y + 1)):
            GL.glVertex3f(vx, vy, float(z[i]))
    GL.glEnd()


def read_all(GL):
    """{(format, type): (result or None, error code)} for every pair, via glGetError."""
    out = {}
    for f, t in PAIRS:
        fmt, typ = getattr(GL, f), getattr(GL, t)
        try:
            r = GL.glReadPixels(0, 0, N, N, fmt, typ)
            err = int(GL.glGetError())
        except Exception as e:   # phong (and PyOpenGL for some pairs) raise GLError
            r, err = None, int(getattr(e, "err", -1))
            GL.glGetError()
        out[(f, t)] = (r if err == 0 else None, err)
    return out


@pytest.fixture(scope="module")
def results():
    from phong.reference import mesa

    ok, why = mesa.available()
    if not ok:
        pytest.fail(f"Mesa llvmpipe reference unavailable: {why}", pytrace=False)
    with mesa.MesaSession(N, N):
        gl, _, _ = mesa.modules()
        scene(gl)
        theirs = read_all(gl)
    ctx = phong.gl.Context(N, N)
    scene(phong.gl.GL)
    ours = read_all(phong.gl.GL)
    phong.gl.set_current(None)
    del ctx
    return ours, theirs


def test_allowed_pairs_are_gl21s():
    allowed = {(repr(f), repr(t)) for f, t in _pixels.allowed_pairs()}
    assert len(allowed) == 11 * 7 + 4 + 8 * 2 == 97


@pytest.mark.parametrize("pair", PAIRS, ids=[f"{f[3:]}-{t[3:]}" for f, t in PAIRS])
def test_read_pixels_as_mesa(results, pair):
    ours, theirs = results
    (r_ours, e_ours), (r_theirs, e_theirs) = ours[pair], theirs[pair]
    allowed = {(repr(f), repr(t)) for f, t in _pixels.allowed_pairs()}
    assert (e_ours == 0) == (pair in allowed)
    assert e_ours == e_theirs, f"{pair}: error {e_ours:#x}, Mesa {e_theirs:#x}"
    if e_ours:
        return
    assert type(r_ours) is type(r_theirs)
    if isinstance(r_ours, bytes):
        a, b = np.frombuffer(r_ours, np.uint8), np.frombuffer(r_theirs, np.uint8)
    else:
        assert r_ours.dtype == r_theirs.dtype and r_ours.shape == r_theirs.shape
        a, b = r_ours.reshape(-1), r_theirs.reshape(-1)
    if pair[0] == "GL_DEPTH_COMPONENT":
        # compare the conversion where both sides stored the same float depth
        d_ours = ours[("GL_DEPTH_COMPONENT", "GL_FLOAT")][0].reshape(-1)
        d_theirs = theirs[("GL_DEPTH_COMPONENT", "GL_FLOAT")][0].reshape(-1)
        same = d_ours == d_theirs
        assert same.mean() > 0.9
        a, b = a[same], b[same]
    if pair[0].startswith("GL_LUMINANCE") and pair[1] in ("GL_UNSIGNED_INT", "GL_INT"):
        # The one documented deviation: a component of exactly 1.0 overflows Mesa's
        # float32 product to 0 / INT_MIN; phong gives GL's largest value.
        top = np.iinfo(a.dtype).max
        one = a == top
        assert one.any() and (b[one] == (0 if pair[1] == "GL_UNSIGNED_INT"
                                         else np.iinfo(b.dtype).min)).all()
        a, b = a[~one], b[~one]
    assert a.size and (b != 0).any()
    np.testing.assert_array_equal(a, b)


def test_read_into_an_array_and_a_pack_buffer():
    ctx = phong.gl.Context(N, N)
    scene(phong.gl.GL)
    want = glReadPixels(0, 0, N, N, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV)
    out = np.zeros(N * N, np.uint32)
    assert glReadPixels(0, 0, N, N, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, out) is out
    np.testing.assert_array_equal(out, want.reshape(-1))
    # BGRA / 8_8_8_8_REV on a little-endian machine: the bytes of RGBA as B, G, R, A
    rgba = np.frombuffer(glReadPixels(0, 0, N, N, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8)
    np.testing.assert_array_equal(out.view(np.uint8).reshape(-1, 4),
                                  rgba.reshape(-1, 4)[:, [2, 1, 0, 3]])
    pb = glGenBuffers(1)
    glBindBuffer(GL_PIXEL_PACK_BUFFER, pb)
    glBufferData(GL_PIXEL_PACK_BUFFER, 16 + out.nbytes, None, GL_STREAM_READ)
    assert glReadPixels(0, 0, N, N, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, 16) is None
    got = glGetBufferSubData(GL_PIXEL_PACK_BUFFER, 16, out.nbytes).view(np.uint32)
    np.testing.assert_array_equal(got, out)
    del ctx


def test_hand_computed_conversions():
    """One pixel of (255, 128, 0, 51): the packed and signed values worked out by hand."""
    ctx = phong.gl.Context(2, 2)
    glClearColor(1.0, 128 / 255, 0.0, 0.2)
    glClear(GL_COLOR_BUFFER_BIT)
    px = lambda f, t: np.asarray(glReadPixels(0, 0, 1, 1, f, t)).reshape(-1)  # noqa: E731
    assert px(GL_RGB, GL_UNSIGNED_SHORT_5_6_5)[0] == (31 << 11) | (32 << 5) | 0
    assert px(GL_RGBA, GL_UNSIGNED_INT_8_8_8_8)[0] == 0xFF800033
    assert px(GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV)[0] == 0x330080FF
    assert px(GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4)[0] == 0xF803   # 128·15/255 = 7.53 → 8, 51·15/255 = 3
    assert px(GL_RGBA, GL_UNSIGNED_INT_10_10_10_2)[0] == (1023 << 22) | (514 << 12) | 0 | 1
    assert px(GL_RGBA, GL_BYTE).tolist() == [127, 64, 0, 25]     # rint(c/255 · 127)
    assert px(GL_RGBA, GL_UNSIGNED_SHORT).tolist() == [65535, 128 * 257, 0, 51 * 257]
    assert px(GL_LUMINANCE, GL_FLOAT).tolist() == [1.0]          # 1 + 0.502 clamped
    assert glReadPixels(0, 0, 1, 1, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE) == bytes([255, 51])
    del ctx
