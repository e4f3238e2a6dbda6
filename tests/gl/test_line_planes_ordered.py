"""Smooth-shaded aliased lines on the ordered path (blending, fog, texturing, alpha test,
logic op, colour mask) take llvmpipe's line planes too (docs/GL-SEMANTICS.md §20.3):
every pixel equal to Mesa's, bit for bit. Lines whose colours sit on rounding ties tell
the planes from a triangle's interpolation (that was an ulp off on about a third of those
pixels); random lines of several kinds check the rest of the path."""

import numpy as np
import pytest
from test_line_planes import W, _lines

TIES = np.array([0.3, 0.6, 0.9, 0.5, 0.1, 0.7])


def _state(GL, name: str) -> None:
    """One ordered-path state that passes the line's colour through unchanged where it can
    (so a one-ulp difference of the interpolated colour shows), or changes it."""
    if name == "alpha":
        GL.glEnable(GL.GL_ALPHA_TEST)
        GL.glAlphaFunc(GL.GL_GREATER, 0.01)
    elif name == "blend":
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    elif name == "blend_one":
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(GL.GL_ONE, GL.GL_ONE)
    elif name == "logic":
        GL.glEnable(GL.GL_COLOR_LOGIC_OP)
        GL.glLogicOp(GL.GL_COPY_INVERTED)
    elif name == "mask":
        GL.glColorMask(GL.GL_TRUE, GL.GL_TRUE, GL.GL_FALSE, GL.GL_TRUE)
    elif name == "fog":
        GL.glEnable(GL.GL_FOG)
        GL.glFogi(GL.GL_FOG_MODE, GL.GL_LINEAR)
        GL.glFogf(GL.GL_FOG_START, 1.0)
        GL.glFogf(GL.GL_FOG_END, 12.0)
        GL.glFogfv(GL.GL_FOG_COLOR, (0.2, 0.4, 0.6, 1.0))
    elif name in ("texture", "texture_mod"):
        tex = GL.glGenTextures(1)
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        img = (np.full((2, 2, 4), 255, np.uint8) if name == "texture"
               else np.array([[[255, 128, 40, 200], [10, 250, 90, 255]],
                              [[60, 30, 220, 128], [240, 200, 100, 64]]], np.uint8))
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 2, 2, 0, GL.GL_RGBA,
                        GL.GL_UNSIGNED_BYTE, img)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
        GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
        GL.glEnable(GL.GL_TEXTURE_2D)
    else:
        raise AssertionError(name)


STATES = ["alpha", "blend", "blend_one", "logic", "mask", "fog", "texture", "texture_mod"]


@pytest.mark.parametrize("stipple", [False, True])
@pytest.mark.parametrize("state", STATES)
def test_tie_colours_on_the_ordered_path_equal_mesa(both, state, stipple):
    """40 perspective lines of tie colours, per-vertex, under each ordered-path state:
    equal (before, the triangles' interpolation: 39-244 pixels of a draw a level off, 2
    under blending)."""
    def draw(GL):
        GL.glClearColor(0.1, 0.2, 0.3, 0.4)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        GL.glFrustum(-1, 1, -1, 1, 1, 10)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        _state(GL, state)
        if stipple:
            GL.glEnable(GL.GL_LINE_STIPPLE)
            GL.glLineStipple(1, 0x3F3F)
        r = np.random.default_rng(3)
        GL.glBegin(GL.GL_LINES)
        for _ in range(40):
            c = r.choice(TIES, 4)
            for _end in range(2):
                GL.glColor4f(*c)
                GL.glTexCoord2f(*r.uniform(-1, 2, 2))
                GL.glVertex3f(*r.uniform(-2, 2, 2), -r.uniform(1.5, 9))
        GL.glEnd()
    ours, theirs = both(draw, 64, 64)
    np.testing.assert_array_equal(ours, theirs, err_msg=state)


KINDS = ["persp", "wide persp", "strip stipple persp", "plane persp", "poly persp",
         "lit sep persp", "loop persp"]


@pytest.mark.parametrize("state", ["blend", "fog", "texture_mod", "logic"])
@pytest.mark.parametrize("kind", KINDS)
def test_random_lines_on_the_ordered_path_equal_mesa(both, kind, state):
    """2 × 60 random lines of each kind (perspective: window, near and far planes cut
    them) under blending, fog, a texture or a logic op: every RGBA byte equal."""
    for seed in range(2):
        lines = _lines(kind, seed)

        def draw(GL, lines=lines):
            GL.glClearColor(0.1, 0.2, 0.3, 0.4)
            GL.glClear(GL.GL_COLOR_BUFFER_BIT)
            _state(GL, state)
            GL.glTexCoord2f(0.3, 0.7)
            lines(GL)
        ours, theirs = both(draw, W, W)
        np.testing.assert_array_equal(ours, theirs, err_msg=f"{kind} {state}, seed {seed}")
