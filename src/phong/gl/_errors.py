"""GL errors as PyOpenGL reports them.

GL records one error flag (Mesa keeps the first until glGetError reads it);
PyOpenGL, with ``OpenGL.ERROR_CHECKING`` on, calls glGetError after every call
(except between glBegin and glEnd, where glGetError is itself illegal) and
raises :class:`GLError` for a non-zero flag. phong.gl does the same, switched by
``phong.gl.ERROR_CHECKING``.
"""

from __future__ import annotations

from typing import Any

GL_NO_ERROR = 0
GL_INVALID_ENUM = 0x0500
GL_INVALID_VALUE = 0x0501
GL_INVALID_OPERATION = 0x0502
GL_STACK_OVERFLOW = 0x0503
GL_STACK_UNDERFLOW = 0x0504
GL_OUT_OF_MEMORY = 0x0505

# The strings gluErrorString gives (what PyOpenGL fills ``description`` with).
DESCRIPTIONS: dict[int, bytes] = {
    GL_NO_ERROR: b"no error",
    GL_INVALID_ENUM: b"invalid enumerant",
    GL_INVALID_VALUE: b"invalid value",
    GL_INVALID_OPERATION: b"invalid operation",
    GL_STACK_OVERFLOW: b"stack overflow",
    GL_STACK_UNDERFLOW: b"stack underflow",
    GL_OUT_OF_MEMORY: b"out of memory",
}


class Error(Exception):
    """Base class of phong.gl's exceptions (as ``OpenGL.error.Error``)."""


class NullFunctionError(Error):
    """A GL entry point phong.gl does not implement (as PyOpenGL's for a missing function)."""


class GLUError(Error):
    """A GLU wrapper's argument error (as ``OpenGL.error.GLUError``)."""


class GLError(Error):
    """A GL error flag raised after a call, with the attributes of ``OpenGL.error.GLError``.

    ``err``: the error code (e.g. 1280 = GL_INVALID_ENUM); ``baseOperation``:
    the function called; ``pyArgs`` / ``cArgs`` / ``cArguments``: its
    arguments; ``result``: its return value; ``description``: the
    gluErrorString text (bytes, as PyOpenGL gives it).
    """

    DISPLAY_ORDER = ("err", "description", "baseOperation", "pyArgs", "cArgs",
                     "cArguments", "result")

    def __init__(self, err: int | None = None, result: Any = None, cArguments: Any = None,
                 baseOperation: Any = None, pyArgs: Any = None, cArgs: Any = None,
                 description: bytes | None = None) -> None:
        super().__init__(err)
        self.err = err
        self.result = result
        self.cArguments = cArguments
        self.baseOperation = baseOperation
        self.pyArgs = pyArgs
        self.cArgs = cArgs
        if description is None and err is not None:
            description = DESCRIPTIONS.get(int(err))
        self.description = description

    def _op_name(self) -> str:
        return getattr(self.baseOperation, "__name__", repr(self.baseOperation))

    def __str__(self) -> str:
        parts = []
        for name in self.DISPLAY_ORDER:
            value = getattr(self, name, None)
            if value is None:
                continue
            parts.append(f"{name} = {self._op_name() if name == 'baseOperation' else repr(value)}")
        return "{}(\n\t{}\n)".format(type(self).__name__, ",\n\t".join(parts))

    def __repr__(self) -> str:
        bits = [f"err={self.err}"]
        if self.description is not None:
            bits.append(f"description = {self.description!r}")
        if self.baseOperation is not None:
            bits.append(f"baseOperation = {self._op_name()}")
        return "{}( {} )".format(type(self).__name__, ", ".join(bits))


GLerror = GLError


class Fail(Exception):
    """Internal: a command fails with GL error ``code``; raised before any state changes."""

    def __init__(self, code: int) -> None:
        super().__init__(code)
        self.code = code


def enum_arg(value, allowed, error: int = GL_INVALID_ENUM) -> int:
    """``value`` as one of the ints ``allowed``; a non-integer fails with GL_INVALID_ENUM,
    an integer not allowed with ``error`` (GL_INVALID_ENUM unless the command says else)."""
    try:
        v = int(value)
    except (TypeError, ValueError):
        raise Fail(GL_INVALID_ENUM) from None
    if v not in allowed:
        raise Fail(error)
    return v
