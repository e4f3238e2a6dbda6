"""A headless GLUT for the Mesa reference: freeglut's shapes and a one-frame main loop.

Real freeglut needs a window system (X11 or Wayland) to run glutInit, and there
is none in CI. So on the Mesa side:

- **Shapes** (glutSolidSphere, glutSolidTeapot, ...) are built by
  :mod:`phong.gl.shapes` — which reproduces freeglut 3.4's fg_geometry.c /
  fg_teapot.c arrays and draw calls — and replayed the way freeglut 3.x draws
  them: client vertex + normal arrays and glDrawElements / glDrawArrays, the
  caller's current normal untouched, the arrays disabled afterwards. What
  this checks: everything GL does with those arrays (transforms, lighting,
  rasterization). That phong's shape generators equal freeglut's is checked
  apart, against the real libglut (tests/gl/test_shapes_freeglut.py). Wire
  shapes are drawn the same way (GL_LINES / strips / loops). Using phong's
  arrays here keeps freeglut's once-per-process teapot normals out of the
  comparison (a test process draws many teapots).
- **Stroke text** (glutStrokeCharacter, glutStrokeString, the width / length /
  height queries, GLUT_STROKE_ROMAN / GLUT_STROKE_MONO_ROMAN) is the real
  libglut's (:mod:`phong.reference.freeglut`), drawing into the Mesa context; so is
  bitmap text (glutBitmapCharacter / String / Width / Length / Height, GLUT_BITMAP_*),
  whose glBitmap calls reach Mesa the same way.
- **Windows and the main loop**: glutCreateWindow opens a
  :class:`phong.reference.mesa.MesaSession` (a context + FBO of the
  glutInitWindowSize size, default 300×300 as in freeglut); glutMainLoop calls
  the reshape callback (or sets the viewport, as freeglut's default reshape
  does), then the display callback once, reads the pixels into
  :data:`LAST_FRAME` and raises :class:`MainLoopDone` to leave the program.

Input callbacks are stored and never called; glutGet answers the window size
and elapsed time 0.
"""

from __future__ import annotations

import types
from collections.abc import Callable
from typing import Any

import numpy as np

__all__ = ["MainLoopDone", "make_module", "LAST_FRAME", "reset"]


class MainLoopDone(Exception):
    """Raised by glutMainLoop after the one frame: unwinds out of the program's main()."""


#: (rgba, depth) of the last frame glutMainLoop rendered (row 0 = bottom).
LAST_FRAME: dict[str, Any] = {}

_window: dict[str, Any] = {}


def reset() -> None:
    """Forget windows, callbacks and the last frame (close any open session)."""
    session = _window.get("session")
    if session is not None:
        session.close()
    _window.clear()
    _window.update(size=(300, 300), callbacks={}, depth_format="32f", mode=0)
    LAST_FRAME.clear()


reset()

# freeglut's constant values (freeglut_std.h / freeglut_ext.h)
_CONSTANTS = {
    "GLUT_RGB": 0, "GLUT_RGBA": 0, "GLUT_INDEX": 1, "GLUT_SINGLE": 0, "GLUT_DOUBLE": 2,
    "GLUT_ACCUM": 4, "GLUT_ALPHA": 8, "GLUT_DEPTH": 16, "GLUT_STENCIL": 32,
    "GLUT_MULTISAMPLE": 128, "GLUT_STEREO": 256, "GLUT_LUMINANCE": 512,
    "GLUT_LEFT_BUTTON": 0, "GLUT_MIDDLE_BUTTON": 1, "GLUT_RIGHT_BUTTON": 2,
    "GLUT_DOWN": 0, "GLUT_UP": 1,
    "GLUT_KEY_F1": 1, "GLUT_KEY_LEFT": 100, "GLUT_KEY_UP": 101, "GLUT_KEY_RIGHT": 102,
    "GLUT_KEY_DOWN": 103, "GLUT_KEY_PAGE_UP": 104, "GLUT_KEY_PAGE_DOWN": 105,
    "GLUT_KEY_HOME": 106, "GLUT_KEY_END": 107, "GLUT_KEY_INSERT": 108,
    "GLUT_WINDOW_X": 100, "GLUT_WINDOW_Y": 101, "GLUT_WINDOW_WIDTH": 102,
    "GLUT_WINDOW_HEIGHT": 103, "GLUT_SCREEN_WIDTH": 200, "GLUT_SCREEN_HEIGHT": 201,
    "GLUT_ELAPSED_TIME": 700, "GLUT_ACTIVE_SHIFT": 1, "GLUT_ACTIVE_CTRL": 2,
    "GLUT_ACTIVE_ALT": 4,
}

_GL_VERTEX_ARRAY = 0x8074
_GL_NORMAL_ARRAY = 0x8075
_GL_FLOAT = 0x1406
_GL_UNSIGNED_SHORT = 0x1403


class _FontHandle:
    """GLUT_STROKE_ROMAN / _MONO_ROMAN / GLUT_BITMAP_* for libglut: ctypes reads ``_as_parameter_``, so
    libglut is loaded only when a stroke function is called."""

    def __init__(self, name: str) -> None:
        self.name = name

    @property
    def _as_parameter_(self) -> Any:
        from phong.reference import freeglut

        return freeglut.font_handle(self.name)

    def __repr__(self) -> str:
        return self.name


def make_module(GL: types.ModuleType, new_session: Callable[..., Any]) -> types.ModuleType:
    """A module with GLUT's names, drawing through ``GL`` (the Mesa-side GL module);
    glutCreateWindow opens ``new_session(width, height, depth_format, stencil=)`` (phong.reference.mesa's
    MesaSession, passed in: this module does not import mesa, which imports it)."""
    from phong.gl import shapes

    mod = types.ModuleType("phong.reference.glut.GLUT", __doc__)
    mod.__dict__.update(_CONSTANTS)

    def replay(shape: Any) -> None:
        if shape.empty:
            return
        vertices = np.ascontiguousarray(shape.vertices, np.float32)
        normals = np.ascontiguousarray(shape.normals, np.float32)
        GL.glEnableClientState(_GL_VERTEX_ARRAY)
        GL.glEnableClientState(_GL_NORMAL_ARRAY)
        GL.glVertexPointer(3, _GL_FLOAT, 0, vertices)
        GL.glNormalPointer(_GL_FLOAT, 0, normals)
        for d in shape.draws:
            if d.indices is not None:
                idx = np.ascontiguousarray(d.indices, np.uint16)
                GL.glDrawElements(d.mode, len(idx), _GL_UNSIGNED_SHORT, idx)
            else:
                GL.glDrawArrays(d.mode, d.first, d.count)
        GL.glDisableClientState(_GL_VERTEX_ARRAY)
        GL.glDisableClientState(_GL_NORMAL_ARRAY)

    def shape_fn(name: str, build: Callable[..., Any], wire: bool) -> Callable[..., None]:
        def draw(*args: Any) -> None:
            replay(build(*args, wire=wire))
        draw.__name__ = name
        return draw

    builders = {
        "Sphere": shapes.sphere, "Cone": shapes.cone, "Cylinder": shapes.cylinder,
        "Torus": shapes.torus, "Cube": shapes.cube, "Dodecahedron": shapes.dodecahedron,
        "Icosahedron": shapes.icosahedron, "Octahedron": shapes.octahedron,
        "Tetrahedron": shapes.tetrahedron, "RhombicDodecahedron": shapes.rhombic_dodecahedron,
        "Teapot": shapes.teapot, "Teacup": shapes.teacup, "Teaspoon": shapes.teaspoon,
        "SierpinskiSponge": shapes.sierpinski_sponge,
    }
    for shape_name, build in builders.items():
        for kind, wire in (("Solid", False), ("Wire", True)):
            name = f"glut{kind}{shape_name}"
            setattr(mod, name, shape_fn(name, build, wire))

    # -- window system -----------------------------------------------------------

    def glutInit(*args: Any) -> list[str]:
        return list(args[0]) if args and isinstance(args[0], (list, tuple)) else []

    def glutInitWindowSize(width: int, height: int) -> None:
        _window["size"] = (int(width), int(height))

    def glutCreateWindow(title: Any = b"") -> int:
        old = _window.get("session")
        if old is not None:
            old.close()
        w, h = _window["size"]
        stencil = bool(_window["mode"] & _CONSTANTS["GLUT_STENCIL"])
        accum = bool(_window["mode"] & _CONSTANTS["GLUT_ACCUM"])   # a GLX window (phong.reference.glx)
        _window["session"] = new_session(w, h, _window["depth_format"], stencil=stencil,
                                         accum=accum)
        return 1

    def glutInitDisplayMode(mode: int) -> None:
        _window["mode"] = int(mode)

    def glutMainLoop() -> None:
        session = _window.get("session")
        if session is None:
            raise RuntimeError("glutMainLoop before glutCreateWindow")
        w, h = session.width, session.height
        reshape = _window["callbacks"].get("reshape")
        if reshape is not None:
            reshape(w, h)
        else:
            GL.glViewport(0, 0, w, h)
        display = _window["callbacks"].get("display")
        if display is not None:
            display()
        rgba, depth = session.read()
        LAST_FRAME.update(rgba=rgba, depth=depth, size=(w, h))
        raise MainLoopDone()

    def glutGet(what: int) -> int:
        w, h = _window["size"]
        return {102: w, 103: h, 200: w, 201: h}.get(int(what), 0)

    def setter(key: str) -> Callable[..., None]:
        def register(fn: Any, *rest: Any) -> None:
            _window["callbacks"][key] = fn
        register.__name__ = key
        return register

    def noop(*args: Any, **kwargs: Any) -> int:
        return 0

    # -- stroke text: the real libglut's (phong.reference.freeglut) -----------------

    def stroke(name: str) -> Callable[..., Any]:
        def call(font: Any, arg: Any) -> Any:
            from phong.reference import freeglut

            if isinstance(arg, str):
                arg = arg.encode("utf-8")
            return getattr(freeglut.load(), name)(font, arg)
        call.__name__ = name
        return call

    for fn_name in ("glutStrokeCharacter", "glutStrokeString", "glutStrokeWidth",
                    "glutStrokeWidthf", "glutStrokeLength", "glutStrokeLengthf",
                    "glutBitmapCharacter", "glutBitmapString", "glutBitmapWidth",
                    "glutBitmapLength"):
        setattr(mod, fn_name, stroke(fn_name))

    def glutBitmapHeight(font: Any) -> int:
        from phong.reference import freeglut

        return freeglut.load().glutBitmapHeight(font)

    mod.glutBitmapHeight = glutBitmapHeight
    for font_name in ("GLUT_BITMAP_8_BY_13", "GLUT_BITMAP_9_BY_15", "GLUT_BITMAP_TIMES_ROMAN_10",
                      "GLUT_BITMAP_TIMES_ROMAN_24", "GLUT_BITMAP_HELVETICA_10",
                      "GLUT_BITMAP_HELVETICA_12", "GLUT_BITMAP_HELVETICA_18"):
        setattr(mod, font_name, _FontHandle(font_name))

    def glutStrokeHeight(font: Any) -> float:
        from phong.reference import freeglut

        return freeglut.load().glutStrokeHeight(font)

    def glutSetOption(what: int, value: int) -> None:
        if int(what) == 0x0206:  # GLUT_STROKE_FONT_DRAW_JOIN_DOTS: fg_font.c reads it
            from phong.reference import freeglut

            freeglut.load().glutSetOption(int(what), int(value))

    mod.glutStrokeHeight = glutStrokeHeight
    mod.GLUT_STROKE_ROMAN = _FontHandle("GLUT_STROKE_ROMAN")
    mod.GLUT_STROKE_MONO_ROMAN = _FontHandle("GLUT_STROKE_MONO_ROMAN")
    mod.GLUT_STROKE_FONT_DRAW_JOIN_DOTS = 0x0206
    mod.glutInit = glutInit
    mod.glutInitWindowSize = glutInitWindowSize
    mod.glutCreateWindow = glutCreateWindow
    mod.glutMainLoop = glutMainLoop
    mod.glutGet = glutGet
    mod.glutSetOption = glutSetOption
    for fn_name, key in (("glutDisplayFunc", "display"), ("glutReshapeFunc", "reshape"),
                         ("glutKeyboardFunc", "keyboard"), ("glutSpecialFunc", "special"),
                         ("glutMouseFunc", "mouse"), ("glutMotionFunc", "motion"),
                         ("glutPassiveMotionFunc", "passive"), ("glutIdleFunc", "idle"),
                         ("glutTimerFunc", "timer"), ("glutVisibilityFunc", "visibility"),
                         ("glutEntryFunc", "entry"), ("glutKeyboardUpFunc", "keyboard_up"),
                         ("glutSpecialUpFunc", "special_up"), ("glutCloseFunc", "close")):
        setattr(mod, fn_name, setter(key))
    mod.glutInitDisplayMode = glutInitDisplayMode
    for fn_name in ("glutInitWindowPosition", "glutSwapBuffers",
                    "glutPostRedisplay", "glutSetWindowTitle", "glutDestroyWindow",
                    "glutFullScreen", "glutReshapeWindow", "glutPositionWindow",
                    "glutSetCursor", "glutInitContextVersion", "glutInitContextProfile",
                    "glutLeaveMainLoop", "glutMainLoopEvent",
                    "glutCreateMenu", "glutAddMenuEntry", "glutAttachMenu",
                    "glutIgnoreKeyRepeat", "glutGetModifiers", "glutSetWindow",
                    "glutInitDisplayString"):
        setattr(mod, fn_name, noop)
    return mod
