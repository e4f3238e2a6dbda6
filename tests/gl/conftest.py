"""Each GL test runs on a fresh current context with error checking on."""

import pytest

import phong.gl
from phong.gl import Context


@pytest.fixture(autouse=True)
def ctx():
    old = phong.gl.ERROR_CHECKING
    phong.gl.ERROR_CHECKING = True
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
