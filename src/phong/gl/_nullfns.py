"""Entry points that were NullFunctions before issue 18, installed from their own modules
(GL.py calls :func:`install` once and asks :func:`state_value` for glGet* pnames):
PyOpenGL's typed conveniences (phong.gl._typed), point parameters (phong.gl._points), occlusion queries (phong.gl._queries),
pixel maps (phong.gl._pixelmap), index / sample coverage / stipple state and PyOpenGL's
version checks (phong.gl._indexstate), glDrawBuffers (phong.gl._drawbuffers)."""

from __future__ import annotations

from phong.gl import _drawbuffers, _indexstate, _pixelmap, _points, _queries, _typed

MODULES = (_typed, _points, _queries, _pixelmap, _indexstate, _drawbuffers)


def install(ns: dict) -> None:
    """Install every module's entry points into GL.py's namespace ``ns``."""
    for m in MODULES:
        m.install(ns)


def state_value(ctx, pname: int):
    """(values, kind) of a glGet* pname one of the modules owns, or None."""
    for m in MODULES:
        f = getattr(m, "state_value", None)
        found = f(ctx, pname) if f is not None else None
        if found is not None:
            return found
    return None
