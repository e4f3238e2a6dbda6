"""glDrawBuffers (phong.gl._drawbuffers): the errors that do not depend on the kind of
framebuffer against Mesa llvmpipe (whose reference contexts draw into framebuffer objects),
and the window-system rules (GL 2.1 §4.2.1, Mesa's draw_buffers_error_check) by hand."""

import pytest

from phong.gl import _missing
from phong.gl.GL import *


def _err(GL, n, bufs):
    try:
        GL.glDrawBuffers(n, bufs)
        return int(GL.glGetError())
    except Exception as e:
        GL.glGetError()
        return int(getattr(e, "err", -1))


def framebuffer_independent(GL):
    cases = [(9, [GL.GL_NONE] * 9), (-1, [GL.GL_NONE]), (0, []), (1, [GL.GL_NONE]),
             (1, [GL.GL_BACK]), (1, [GL.GL_FRONT]), (1, [GL.GL_LEFT]), (1, [GL.GL_RIGHT]),
             (1, [GL.GL_FRONT_AND_BACK]), (1, [GL.GL_TEXTURE_2D]), (2, [GL.GL_NONE, GL.GL_NONE])]
    return [_err(GL, n, b) for n, b in cases] + [int(GL.glGetIntegerv(GL.GL_MAX_DRAW_BUFFERS))]


def test_framebuffer_independent_errors_as_mesa(on_both):
    with pytest.warns(_missing.NoEffectWarning):
        ours, theirs = on_both(framebuffer_independent)
    assert ours == theirs


@pytest.mark.parametrize("double", [False, True])
def test_window_rules(ctx, no_raise, double):
    ctx.double_buffered = double
    assert glGetIntegerv(GL_DRAW_BUFFER) == (GL_BACK if double else GL_FRONT)
    assert glGetIntegerv(GL_DRAW_BUFFER0) == glGetIntegerv(GL_DRAW_BUFFER)
    assert glGetIntegerv(GL_DRAW_BUFFER1) == GL_NONE
    glDrawBuffers(1, [GL_FRONT_LEFT])
    assert glGetError() == GL_NO_ERROR
    assert glGetIntegerv(GL_DRAW_BUFFER) == GL_FRONT_LEFT
    glDrawBuffers(1, [GL_BACK_LEFT])
    assert glGetError() == (GL_NO_ERROR if double else GL_INVALID_OPERATION)
    for absent in (GL_FRONT_RIGHT, GL_BACK_RIGHT, GL_AUX0, 0x8CE0):   # (COLOR_ATTACHMENT0)
        glDrawBuffers(1, [absent])
        assert glGetError() == GL_INVALID_OPERATION
    glDrawBuffers(2, [GL_FRONT_LEFT, GL_FRONT_LEFT])
    assert glGetError() == GL_INVALID_OPERATION
    glDrawBuffers(2, [GL_FRONT_LEFT, GL_NONE])
    assert glGetError() == GL_NO_ERROR
    assert glGetIntegerv(GL_DRAW_BUFFER1) == GL_NONE
    glDrawBuffer(GL_FRONT)   # glDrawBuffer resets the list
    assert glGetIntegerv(GL_DRAW_BUFFER0) == GL_FRONT
