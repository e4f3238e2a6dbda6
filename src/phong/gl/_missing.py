"""Nothing silent: every name PyOpenGL exports exists, and what has no effect says so.

- :func:`install` gives a module every GL 1.0–2.1 (or GLU, GLUT) function and
  constant that PyOpenGL's ``from OpenGL.GL import *`` exports
  (:mod:`phong.gl._pyopengl_names`). A function phong does not implement is a
  :class:`NullFunction`: falsy, as PyOpenGL's null functions are (programs test
  ``bool(glFoo)``), and calling it raises :class:`phong.gl.NullFunctionError`
  (``OpenGL.error.NullFunctionError`` under ``phong run``) naming it, in PyOpenGL's
  words. :func:`unimplemented` lists them.
- A call phong accepts but that changes nothing in its images yet — enabling a
  capability such as GL_TEXTURE_1D, drawing points or lines, a polygon
  mode other than GL_FILL, GLUT text — warns once per program
  (:class:`NoEffectWarning`, naming it). ``phong run`` starts each program with a
  clean slate (:func:`reset_warnings`).
"""

from __future__ import annotations

import importlib
import os
import sys
import warnings

from phong.gl import _constants as C
from phong.gl import _pyopengl_names as names
from phong.gl._errors import NullFunctionError


class NoEffectWarning(UserWarning):
    """A GL call phong.gl accepts that has no effect on its images (yet)."""


class NullFunction:
    """An entry point phong.gl does not implement: ``bool(f)`` is False; calling raises."""

    __slots__ = ("__name__", "__qualname__", "module")

    def __init__(self, name: str, module: str) -> None:
        self.__name__ = self.__qualname__ = name
        self.module = module

    def __bool__(self) -> bool:
        return False

    def __call__(self, *args, **kwargs):
        raise NullFunctionError(
            f"Attempt to call an undefined function {self.__name__}: phong.gl does not "
            f"implement it (yet; see phong.gl._missing.unimplemented()). "
            f"Check bool({self.__name__}) before calling.")

    def __repr__(self) -> str:
        return f"<NullFunction {self.module}.{self.__name__} (not implemented by phong.gl)>"


_TABLES = {
    "GL": (names.GL_FUNCTIONS, names.GL_CONSTANTS),
    "GLU": (names.GLU_FUNCTIONS, names.GLU_CONSTANTS),
    "GLUT": (names.GLUT_FUNCTIONS, names.GLUT_CONSTANTS),
}


_INSTALLED: dict[str, dict] = {}   # module label -> the namespace install() completed


def install(ns: dict, module: str) -> list[str]:
    """Add to ``ns`` the ``module`` ("GL", "GLU", "GLUT") names it lacks; the new names."""
    functions, constants = _TABLES[module]
    _INSTALLED[module] = ns
    added = []
    for name in functions:
        if name not in ns:
            ns[name] = NullFunction(name, module)
            added.append(name)
    for name, value in constants.items():
        if name not in ns:
            ns[name] = C.Constant(name, value)
            added.append(name)
    return added


def unimplemented(module: str | None = None) -> list[str]:
    """The entry points that raise NullFunctionError, as "GL.glFoo" (or of one module)."""
    out = []
    for label in _TABLES:
        if module is not None and label != module:
            continue
        if label not in _INSTALLED:   # loaded by name: this module sits below GL, GLU, GLUT
            importlib.import_module(f"phong.gl.{label}")
        ns = _INSTALLED[label]
        out += [f"{label}.{n}" for n in _TABLES[label][0] if isinstance(ns.get(n), NullFunction)]
    return out


# ---------------------------------------------------------------------------
# Accepted without effect: warn once per program.

_warned: set[str] = set()


def reset_warnings() -> None:
    """Forget which warnings were given (a new program starts)."""
    _warned.clear()


_PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))


def _caller_level() -> int:
    """The stacklevel of the first frame outside phong.gl (the program's call)."""
    level, f = 1, sys._getframe(1)
    while f is not None and os.path.dirname(os.path.abspath(f.f_code.co_filename)) \
            == _PACKAGE_DIR:
        f, level = f.f_back, level + 1
    return level


def warn_once(what: str, why: str) -> None:
    """Warn (NoEffectWarning) that ``what`` has no effect, once per program."""
    if what in _warned:
        return
    _warned.add(what)
    warnings.warn(f"phong.gl: {what} is accepted but has no effect on phong's images ({why})",
                  NoEffectWarning, stacklevel=_caller_level())


# Capabilities glEnable accepts that phong does not apply. GL_DITHER and the
# multisample ones are left out: on an RGBA8 window without multisample buffers they
# change nothing in GL either.
NO_EFFECT_CAPS = {
    C.GL_INDEX_LOGIC_OP: "no colour-index mode", C.GL_COLOR_SUM: "no colour sum",
    C.GL_POINT_SPRITE: "no point sprites", C.GL_POLYGON_SMOOTH: "no polygon smoothing",
    C.GL_POLYGON_STIPPLE: "no polygon stipple",
    C.GL_MAP1_INDEX: "no colour-index mode", C.GL_MAP2_INDEX: "no colour-index mode",
}


def enabled(cap: int) -> None:
    """glEnable(cap) was accepted: warn if phong does not apply it."""
    why = NO_EFFECT_CAPS.get(cap)
    if why is not None:
        warn_once(f"glEnable({_name(cap)})", why)


_NAMES = {int(getattr(C, n)): n for n in reversed(C.__all__)}


def _name(value: int) -> str:
    """The GL name of an enumerant (its number if it has none)."""
    return _NAMES.get(int(value), str(int(value)))


def wrap_warning(ns: dict, name: str, check) -> None:
    """Make ``ns[name]`` warn when ``check(*args)`` gives (what, why), then run as before."""
    inner = ns[name]

    def api(*args, **kwargs):
        found = check(*args)
        if found is not None:
            warn_once(*found)
        return inner(*args, **kwargs)

    api.__name__ = api.__qualname__ = name
    api.__doc__ = inner.__doc__
    if hasattr(inner, "__wrapped_impl__"):
        api.__wrapped_impl__ = inner.__wrapped_impl__
    ns[name] = api
