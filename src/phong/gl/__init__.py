"""phong.gl — OpenGL 2.1 fixed-function lighting with PyOpenGL's names, headless.

``from phong.gl.GL import *`` replaces ``from OpenGL.GL import *`` in classic
lighting programs: the same function names, constant values and argument forms
(tuples, lists, NumPy and ctypes arrays), the same return types, and the same
errors (:class:`phong.gl.GLError`, raised after a failing call as PyOpenGL does).
Lighting is :func:`phong.lighting.shade`, evaluated per vertex at submission
time; rasterization is :func:`phong.raster.rasterize` with
:func:`phong.pipeline.resolve_colors`. Semantics: ``docs/GL-SEMANTICS.md``.

Rendering from Python without GLUT::

    from phong.gl import Context
    from phong.gl.GL import *

    ctx = Context(256, 256)          # a framebuffer (RGBA8 + depth), made current
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0)
    glBegin(GL_TRIANGLES); ...; glEnd()
    rgba = ctx.read_rgba()           # (H, W, 4) uint8, top row first
    depth = ctx.read_depth()         # (H, W) float32 window z, top row first

Flags (read at every call, like PyOpenGL's read at import):

- ``phong.gl.ERROR_CHECKING`` (default True): raise :class:`GLError` after a
  call that set the error flag. When False, errors are only recorded for
  glGetError.

Nothing silent: every GL 1.0–2.1, GLU and GLUT name PyOpenGL exports exists; one
phong does not implement is falsy and raises :class:`NullFunctionError` when
called (``phong.gl._missing.unimplemented()`` lists them), and a call accepted
without effect on the image (glEnable(GL_FOG), drawing lines, ...) warns once per
program with :class:`NoEffectWarning`.

Internal API for GLU / GLUT (``phong.gl.GLU``, ``phong.gl.GLUT``) and the runner:

- ``phong.gl._context.current() -> Context``: the current context; one of
  300×300 (GLUT's default window) is created on first use.
- ``phong.gl._context.make_context(width, height) -> Context``: a new context,
  made current.
- ``phong.gl._context.set_current(ctx | None)``.
- ``Context.width``, ``.height``, ``.resize(width, height)`` (keeps state,
  reallocates and clears the buffers, like a window reshape; the viewport is
  not changed), ``.read_rgba()``, ``.read_depth()``, ``.finish()`` (rasterize
  anything pending), ``.in_begin_end`` (bool), ``.modelview`` /
  ``.projection`` (current 4×4 float64 matrices, math convention),
  ``.double_buffered`` (bool, reported by glGetBooleanv(GL_DOUBLEBUFFER); GLUT
  sets it for GLUT_DOUBLE).
- ``phong.gl.run_program`` (lazy re-export of ``phong.gl._run.run_program``).
- ``phong.gl.GL._mult_matrix(m4x4)``: multiply the current matrix by a 4×4
  math-convention matrix (what gluPerspective / gluLookAt need), with GL's
  checks (GL_INVALID_OPERATION inside glBegin/glEnd, display-list compilation).
"""

from __future__ import annotations

ERROR_CHECKING: bool = True

from phong.gl._context import Context, current, make_context, set_current  # noqa: E402
from phong.gl._errors import Error, GLError, NullFunctionError  # noqa: E402
from phong.gl._missing import NoEffectWarning  # noqa: E402

__all__ = ["Context", "current", "make_context", "set_current", "GLError", "Error",
           "NullFunctionError", "NoEffectWarning", "ERROR_CHECKING", "run_program"]


def __getattr__(name: str):
    if name == "run_program":  # phong.gl._run (GLUT side), imported on first use; an
        import importlib  # alias, not a dependency of the package on its runner

        return importlib.import_module("phong.gl._run").run_program
    raise AttributeError(f"module 'phong.gl' has no attribute {name!r}")
