"""Each GL test runs on a fresh current context with error checking on."""

import pytest

import phong.gl
from phong.gl import Context, _missing


@pytest.fixture(autouse=True)
def ctx():
    old = phong.gl.ERROR_CHECKING
    phong.gl.ERROR_CHECKING = True
    _missing.reset_warnings()  # each test is a program: no-effect warnings once per test
    c = Context(32, 32)
    yield c
    phong.gl.ERROR_CHECKING = old
    phong.gl.set_current(None)


@pytest.fixture
def no_raise():
    """Error checking off: errors are only recorded for glGetError."""
    phong.gl.ERROR_CHECKING = False
    yield
    phong.gl.ERROR_CHECKING = True


@pytest.fixture
def both():
    """``run(draw, w=48, h=48)``: draw(GL) on phong.gl and on Mesa llvmpipe, both images.

    Returns (phong, mesa) RGBA8 arrays, row 0 = bottom. Mesa must be installed
    (``make test`` installs it): a missing reference fails the test, never skips it.
    """
    from phong.reference import mesa

    ok, why = mesa.available()
    if not ok:
        pytest.fail(f"Mesa llvmpipe reference unavailable: {why}", pytrace=False)

    def run(draw, w: int = 48, h: int = 48):
        from phong.gl import GL as PG

        ctx = Context(w, h)
        draw(PG)
        ours = ctx.read_rgba()[::-1]
        theirs, _ = mesa.MesaReference(w, h).render(lambda GL, GLU, GLUT: draw(GL))
        return ours, theirs

    return run


@pytest.fixture
def on_both():
    """``on_both(prog, w=8, h=8)``: prog(GL)'s result on Mesa llvmpipe and on phong.gl, each
    in a fresh w×h context, as (ours, theirs). For state, query and error programs (no
    image). A missing Mesa fails the test, never skips it."""
    from phong.reference import mesa

    ok, why = mesa.available()
    if not ok:
        pytest.fail(f"Mesa llvmpipe reference unavailable: {why}", pytrace=False)

    def run(prog, w: int = 8, h: int = 8):
        with mesa.MesaSession(w, h):
            gl, _, _ = mesa.modules()
            theirs = prog(gl)
        Context(w, h)
        return prog(phong.gl.GL), theirs

    return run
