"""Untextured draws on the ordered path run fragment.ordered_plain_tiles: the framebuffer
(colour, depth, stencil) must be ordered_tiles' bit for bit, over random scenes of blending
(every factor and equation), logic ops, alpha test, stencil (two-sided ops), scissor,
colour and depth masks, fog, flat / smooth shading and two-sided lighting, with points
and lines (smooth lines keep ordered_tiles) among the triangles."""

import numpy as np
import pytest

from phong.gl import GL, Context
from phong.pipeline import fragment

FACTORS = (GL.GL_ZERO, GL.GL_ONE, GL.GL_SRC_COLOR, GL.GL_ONE_MINUS_SRC_COLOR, GL.GL_DST_COLOR,
           GL.GL_ONE_MINUS_DST_COLOR, GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA,
           GL.GL_DST_ALPHA, GL.GL_ONE_MINUS_DST_ALPHA, GL.GL_CONSTANT_COLOR,
           GL.GL_ONE_MINUS_CONSTANT_COLOR, GL.GL_CONSTANT_ALPHA, GL.GL_ONE_MINUS_CONSTANT_ALPHA)
EQUATIONS = (GL.GL_FUNC_ADD, GL.GL_FUNC_SUBTRACT, GL.GL_FUNC_REVERSE_SUBTRACT, GL.GL_MIN,
             GL.GL_MAX)
FUNCS = (GL.GL_NEVER, GL.GL_LESS, GL.GL_EQUAL, GL.GL_LEQUAL, GL.GL_GREATER, GL.GL_NOTEQUAL,
         GL.GL_GEQUAL, GL.GL_ALWAYS)
STENCIL_OPS = (GL.GL_KEEP, GL.GL_ZERO, GL.GL_REPLACE, GL.GL_INCR, GL.GL_DECR, GL.GL_INVERT,
               GL.GL_INCR_WRAP, GL.GL_DECR_WRAP)


def _scene(seed: int, over: bool = False) -> None:
    """``over``: blending on with the usual transparency factors (SRC_ALPHA,
    ONE_MINUS_SRC_ALPHA, FUNC_ADD: ordered_plain_tiles' own branch for them)."""
    rng = np.random.default_rng(seed)
    pick = lambda seq: int(rng.choice(seq))  # noqa: E731
    GL.glClearColor(*rng.random(4))
    GL.glClearStencil(int(rng.integers(0, 4)))
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    if rng.random() < 0.8:
        GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(pick(FUNCS[1:]))
    GL.glDepthMask(bool(rng.random() < 0.6))
    GL.glShadeModel(GL.GL_FLAT if rng.random() < 0.25 else GL.GL_SMOOTH)
    if rng.random() < 0.6:
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (*rng.uniform(-2, 2, 3), 1.0))
        GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, int(rng.random() < 0.4))
        if rng.random() < 0.5:
            GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (*rng.random(3), 1.0))
        GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, float(rng.uniform(1, 60)))
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE, tuple(rng.random(4)))
    if rng.random() < 0.4:
        GL.glEnable(GL.GL_FOG)
        GL.glFogi(GL.GL_FOG_MODE, pick([GL.GL_LINEAR, GL.GL_EXP, GL.GL_EXP2]))
        GL.glFogf(GL.GL_FOG_DENSITY, float(rng.uniform(0.05, 0.6)))
        GL.glFogf(GL.GL_FOG_END, float(rng.uniform(4, 12)))
        GL.glFogfv(GL.GL_FOG_COLOR, tuple(rng.random(4)))
    ops = rng.random(5)
    if over:
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    elif ops[0] < 0.6:
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFuncSeparate(pick(FACTORS + (GL.GL_SRC_ALPHA_SATURATE,)), pick(FACTORS),
                               pick(FACTORS), pick(FACTORS))
        GL.glBlendEquationSeparate(pick(EQUATIONS), pick(EQUATIONS))
        GL.glBlendColor(*rng.random(4))
    elif ops[0] < 0.75:
        GL.glEnable(GL.GL_COLOR_LOGIC_OP)
        GL.glLogicOp(GL.GL_CLEAR + int(rng.integers(0, 16)))
    if ops[1] < 0.3:
        GL.glEnable(GL.GL_ALPHA_TEST)
        GL.glAlphaFunc(pick(FUNCS), float(rng.random()))
    if ops[2] < 0.3:
        GL.glEnable(GL.GL_STENCIL_TEST)
        for face in (GL.GL_FRONT, GL.GL_BACK):
            GL.glStencilFuncSeparate(face, pick(FUNCS), int(rng.integers(0, 4)), 3)
            GL.glStencilOpSeparate(face, pick(STENCIL_OPS), pick(STENCIL_OPS),
                                   pick(STENCIL_OPS))
    if ops[3] < 0.3:
        GL.glEnable(GL.GL_SCISSOR_TEST)
        GL.glScissor(*(int(v) for v in rng.integers(0, 20, 2)),
                     *(int(v) for v in rng.integers(5, 40, 2)))
    if ops[4] < 0.2:
        GL.glColorMask(*(bool(v) for v in rng.random(4) < 0.6))
    for _draw in range(int(rng.integers(1, 4))):
        mode = pick([GL.GL_TRIANGLES] * 4 + [GL.GL_LINES, GL.GL_POINTS])
        if mode == GL.GL_LINES:
            GL.glLineWidth(float(rng.choice([1.0, 2.5])))
        if mode == GL.GL_POINTS:
            GL.glPointSize(float(rng.choice([1.0, 3.0])))
        GL.glBegin(mode)
        for _ in range(6 * int(rng.integers(1, 6))):
            GL.glColor4f(*rng.random(4))
            GL.glNormal3f(*rng.uniform(-1, 1, 3))
            z = float(rng.uniform(-11, -0.6))
            GL.glVertex3f(*(rng.uniform(-0.8, 0.8, 2) * -z), z)
        GL.glEnd()
    GL.glFinish()


def _frame(seed: int, plain: bool, monkeypatch, over: bool = False
           ) -> tuple[bytes, bytes, bytes]:
    monkeypatch.setattr(fragment, "PLAIN_KERNEL", plain)
    ctx = Context(40, 40, stencil=True)
    _scene(seed, over)
    return ctx.color.tobytes(), ctx.read_depth().tobytes(), ctx.stencil.tobytes()


@pytest.mark.parametrize("seed", range(150))
def test_plain_kernel_is_ordered_tiles(seed, monkeypatch):
    assert _frame(seed, True, monkeypatch) == _frame(seed, False, monkeypatch)


@pytest.mark.parametrize("seed", range(60))
def test_plain_kernel_over_blend_is_ordered_tiles(seed, monkeypatch):
    assert (_frame(seed, True, monkeypatch, over=True)
            == _frame(seed, False, monkeypatch, over=True))


def test_untextured_draw_runs_the_plain_kernel(monkeypatch):
    calls = []
    real = fragment.ordered_plain_tiles
    monkeypatch.setattr(fragment, "ordered_plain_tiles",
                        lambda *a: calls.append(1) or real(*a))
    monkeypatch.setattr(fragment, "ordered_tiles", lambda *a: pytest.fail("ordered_tiles ran"))
    Context(8, 8)
    GL.glEnable(GL.GL_BLEND)
    GL.glBegin(GL.GL_TRIANGLES)
    for x, y in ((-1, -1), (1, -1), (0, 1)):
        GL.glVertex2f(x, y)
    GL.glEnd()
    GL.glFinish()
    assert calls


@pytest.mark.parametrize("depth_mask", [False, True])
def test_over_blend_tile_buffers_keep_unwritten_values(depth_mask, monkeypatch):
    """ordered_plain_tiles keeps each tile's destination in tile-local buffers (unorm8
    colour under the usual transparency blend, float32 depth): over several tiles, partial
    ones at the image's edge and a scissor box across tile borders, a clear colour that no
    unorm8 value gives back and a colour mask, the pixels no fragment reached keep the
    clear colour exactly, the masked channels of the ones it reached too, and every value
    is ordered_tiles'."""
    def frame(plain: bool):
        monkeypatch.setattr(fragment, "PLAIN_KERNEL", plain)
        ctx = Context(77, 45)
        GL.glClearColor(0.3, 0.61, 0.123, 0.77)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthMask(depth_mask)
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
        GL.glEnable(GL.GL_SCISSOR_TEST)
        GL.glScissor(20, 5, 50, 36)
        GL.glColorMask(True, False, True, True)
        for z, colors in ((0.2, ((1, 0, 0, 0.6), (0, 1, 0, 0.3), (0, 0, 1, 0.9))),
                          (-0.1, ((0.5, 0.5, 0.1, 0.4), (0.9, 0.2, 0.7, 0.8), (0.1, 0.9, 0.3, 0.5)))):
            GL.glBegin(GL.GL_TRIANGLES)
            for (x, y), c in zip(((-0.9, -0.8), (0.95, -0.3), (-0.2, 0.9)), colors, strict=True):
                GL.glColor4f(*c)
                GL.glVertex3f(x, y, z)
            GL.glEnd()
        GL.glFinish()
        return ctx.color.copy(), ctx.read_depth()
    (c1, d1), (c0, d0) = frame(True), frame(False)
    assert c1.tobytes() == c0.tobytes() and d1.tobytes() == d0.tobytes()
    clear = np.float32([0.3, 0.61, 0.123, 0.77])
    img = c1.reshape(45, 77, 4)
    untouched = np.all(img == clear, axis=-1)
    assert untouched.any() and not untouched.all()
    assert np.all(img[..., 1] == clear[1])                  # the masked channel
    assert np.all(untouched[:5]) and np.all(untouched[:, :20])   # outside the scissor box
    written = img[~untouched][:, [0, 2, 3]]
    k = np.rint(written * np.float32(255)).astype(np.int64)
    assert np.array_equal(written, fragment._UNORM8[k])   # k / 255 as float32


@pytest.mark.parametrize("over", [True, False])
def test_plain_kernel_threads_share_the_tiles(over, monkeypatch):
    """Frames with enough (triangle, tile) entries run ordered_plain_tiles on two threads
    taking the busy tiles from a shared counter: the framebuffer is ordered_tiles' (whose
    threads take a fixed share each), bit for bit."""
    monkeypatch.setenv("PHONG_THREADS", "2")
    calls = []
    real = fragment.run_shared
    monkeypatch.setattr(fragment, "run_shared",
                        lambda k, a, t, *r: calls.append((a[-1].shape, t)) or real(k, a, t, *r))

    def frame(plain: bool):
        monkeypatch.setattr(fragment, "PLAIN_KERNEL", plain)
        rng = np.random.default_rng(11)
        ctx = Context(150, 130)
        GL.glClearColor(0.2, 0.45, 0.7, 0.9)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glEnable(GL.GL_BLEND)
        if over:
            GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
        else:
            GL.glBlendFunc(GL.GL_ONE, GL.GL_ONE_MINUS_SRC_COLOR)
        GL.glBegin(GL.GL_TRIANGLES)
        for _ in range(300):
            c = rng.uniform(-0.9, 0.9, 2)
            for _v in range(3):
                GL.glColor4f(*rng.random(4))
                GL.glVertex3f(*(c + rng.uniform(-0.25, 0.25, 2)), float(rng.uniform(-0.9, 0.9)))
        GL.glEnd()
        GL.glFinish()
        return ctx.color.tobytes(), ctx.read_depth().tobytes()
    assert frame(True) == frame(False)
    assert calls and all(shape == (1,) and t == 2 for shape, t in calls)
