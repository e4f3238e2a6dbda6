"""Headless Mesa llvmpipe: the reference renderer phong is compared against.

Real OpenGL through PyOpenGL on an EGL *surfaceless* display
(``eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY)``),
``eglBindAPI(EGL_OPENGL_API)`` and a configless compatibility-profile context.
There is no default framebuffer, so every render draws into a framebuffer
object with two renderbuffers:

- colour ``GL_RGBA8`` — what a desktop window gives, read back as uint8;
- depth ``GL_DEPTH_COMPONENT32F`` by default. phong's depth buffer is float32,
  so a float depth buffer keeps depth-test ties (coplanar surfaces, strips
  sharing edges) decided by the same kind of arithmetic on both sides rather
  than by 24-bit quantization that phong does not model. ``depth_format="24"``
  gives the 24-bit buffer of a typical window for anyone who wants to see the
  difference.

``accum=True`` (GLUT_ACCUM on the Mesa GLUT) makes the context on a GLX window of a private
Xvfb instead (:mod:`phong.reference.glx`), whose framebuffer has Mesa's 16-bit
accumulation buffer; the drawing still goes to the same FBO, and glAccum /
glClear(GL_ACCUM_BUFFER_BIT) go to the window, its colour buffer a byte copy of the FBO's
around each call (docs/GL-SEMANTICS.md §16).

The driver is forced to llvmpipe (``LIBGL_ALWAYS_SOFTWARE=1``,
``GALLIUM_DRIVER=llvmpipe``; docs/GL-SEMANTICS.md §4: softpipe differs on silhouettes)
and GL_RENDERER is checked to name it. PyOpenGL picks its platform once per
process at its first import, so :func:`configure_environment` must run before
anything imports ``OpenGL``; this module imports it lazily, only when a
reference is asked for, and nothing in phong's core imports this module.

Each :meth:`MesaReference.render` runs in a fresh context, so every scene
starts from GL's defaults exactly as a new window would (viewport = the whole
framebuffer, colour cleared to 0, depth to 1).

The drawing function receives ``(GL, GLU, GLUT)``:

- ``GL``: PyOpenGL's ``OpenGL.GL`` plus ``GL_PHONG_WIN`` (0x80EA):
  ``glShadeModel(GL_PHONG_WIN)`` binds the GLSL program of
  :mod:`phong.reference.glsl` (per-pixel evaluation of the same equation) and
  ``glShadeModel(GL_SMOOTH | GL_FLAT)`` returns to fixed function;
- ``GLU``: PyOpenGL's ``OpenGL.GLU`` (Mesa's libGLU, the real thing);
- ``GLUT``: :mod:`phong.reference.glut` — real freeglut needs a window
  system for glutInit, so its shapes are phong's own generators sent through
  client vertex arrays (checked apart against libglut), its stroke text the real
  libglut's (see that module).
"""

from __future__ import annotations

import ctypes
import os
import sys
import types
from collections.abc import Callable
from typing import Any

import numpy as np

__all__ = [
    "GL_PHONG_WIN",
    "MesaReference",
    "MesaSession",
    "MesaUnavailable",
    "available",
    "configure_environment",
    "modules",
]

GL_PHONG_WIN = 0x80EA

_EGL_PLATFORM_SURFACELESS_MESA = 0x31DD
_EGL_CONTEXT_OPENGL_PROFILE_MASK = 0x30FD
_EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT = 0x2
_GL_CONTEXT_PROFILE_MASK = 0x9126
_GL_CONTEXT_COMPATIBILITY_PROFILE_BIT = 0x2

#: What the environment must say before PyOpenGL's first import.
REQUIRED_ENV = {
    "PYOPENGL_PLATFORM": "egl",
    "LIBGL_ALWAYS_SOFTWARE": "1",
    "GALLIUM_DRIVER": "llvmpipe",
    # PyOpenGL 4 reads errors through a GL_KHR_debug callback it installs in the first
    # context it checks; the fresh contexts made here would never report one. glGetError
    # after every call, as PyOpenGL 3 did, raises every error where a program sees it.
    "PYOPENGL_ERROR_DEBUG_OUTPUT": "0",
}

DEPTH_FORMATS = ("32f", "24")


class MesaUnavailable(RuntimeError):
    """No usable Mesa llvmpipe reference in this process (the message says why)."""


def configure_environment() -> None:
    """Force EGL + llvmpipe for this process. Call before anything imports ``OpenGL``."""
    os.environ.update(REQUIRED_ENV)


# ---------------------------------------------------------------------------
# Process-wide EGL display (initialised once) and the PyOpenGL modules.

_state: dict[str, Any] = {}


def _load() -> dict[str, Any]:
    """Import PyOpenGL on EGL and initialise the surfaceless display; cached."""
    if "error" in _state:
        raise MesaUnavailable(_state["error"])
    if "dpy" in _state:
        return _state
    try:
        _state.update(_initialise())
    except MesaUnavailable as e:
        _state["error"] = str(e)
        raise
    return _state


def _initialise() -> dict[str, Any]:
    if "OpenGL" in sys.modules:
        import OpenGL.platform

        plat = OpenGL.platform.PLATFORM
        name = type(plat).__name__
        # PyOpenGL 3.1 has an EGLPlatform; 4.0's LinuxPlatform serves EGL and GLX alike
        if name != "EGLPlatform" and not (name == "LinuxPlatform" and hasattr(plat, "EGL")):
            raise MesaUnavailable(
                f"PyOpenGL was imported before phong.reference.mesa with platform {name}; "
                "it picks its platform once per process (set PYOPENGL_PLATFORM=egl first)"
            )
    configure_environment()
    try:
        from OpenGL import EGL, GL, GLU
    except Exception as e:  # ImportError, or libEGL / libOpenGL missing
        raise MesaUnavailable(f"PyOpenGL with EGL could not be loaded: {e}") from e
    try:
        dpy = EGL.eglGetPlatformDisplay(
            _EGL_PLATFORM_SURFACELESS_MESA, EGL.EGL_DEFAULT_DISPLAY, None
        )
    except Exception as e:
        raise MesaUnavailable(f"eglGetPlatformDisplay failed: {_egl_error(e)}") from e
    if not dpy:
        raise MesaUnavailable("no EGL surfaceless display (is libegl-mesa0 installed?)")
    major, minor = EGL.EGLint(), EGL.EGLint()
    try:
        ok = EGL.eglInitialize(dpy, ctypes.pointer(major), ctypes.pointer(minor))
    except Exception as e:
        raise MesaUnavailable(f"eglInitialize failed on the surfaceless display: "
                              f"{_egl_error(e)} (is libgl1-mesa-dri installed?)") from e
    if not ok:
        raise MesaUnavailable("eglInitialize failed on the surfaceless display")
    extensions = (EGL.eglQueryString(dpy, EGL.EGL_EXTENSIONS) or b"").decode().split()
    for needed in ("EGL_KHR_surfaceless_context", "EGL_KHR_no_config_context"):
        if needed not in extensions:
            raise MesaUnavailable(f"the EGL display lacks {needed}")
    if not EGL.eglBindAPI(EGL.EGL_OPENGL_API):
        raise MesaUnavailable("eglBindAPI(EGL_OPENGL_API) failed")
    found = {"EGL": EGL, "GL": GL, "GLU": GLU, "dpy": dpy,
             "egl_version": f"{major.value}.{minor.value}"}
    # One context to identify the driver.
    session = MesaSession(16, 16, "32f", _st=found)
    try:
        renderer = GL.glGetString(GL.GL_RENDERER).decode()
        version = GL.glGetString(GL.GL_VERSION).decode()
        profile = int(GL.glGetIntegerv(_GL_CONTEXT_PROFILE_MASK))
    finally:
        session.close()
    if "llvmpipe" not in renderer:
        raise MesaUnavailable(f"GL_RENDERER is {renderer!r}, not llvmpipe")
    if "Compatibility" not in version and not profile & _GL_CONTEXT_COMPATIBILITY_PROFILE_BIT:
        raise MesaUnavailable(f"not a compatibility-profile context: {version!r}")
    found["renderer"] = renderer
    found["version"] = version
    return found


def _egl_error(e: Exception) -> str:
    """One line for a PyOpenGL EGLError (its repr spans many lines)."""
    code = getattr(e, "err", None)
    if isinstance(code, int):
        return f"EGL error {code:#x}"
    return str(e).splitlines()[0] if str(e) else type(e).__name__


def available() -> tuple[bool, str]:
    """(True, "<renderer>, <version>") when the reference works here, else (False, why)."""
    try:
        st = _load()
    except MesaUnavailable as e:
        return False, str(e)
    return True, f"{st['renderer']}, {st['version']}"


def info() -> dict[str, str]:
    """GL_RENDERER, GL_VERSION and the EGL version of the reference (loads it)."""
    st = _load()
    return {"renderer": st["renderer"], "version": st["version"], "egl": st["egl_version"]}


# ---------------------------------------------------------------------------
# One context + FBO.


class MesaSession:
    """A fresh compatibility context, current, drawing into a W×H FBO.

    Use :meth:`read` to get the pixels and :meth:`close` (or ``with``) to free it.
    """

    current: MesaSession | None = None

    def __init__(self, width: int, height: int, depth_format: str = "32f", *,
                 jitter: tuple[float, float] = (0.0, 0.0), stencil: bool = False,
                 accum: bool = False, _st: dict[str, Any] | None = None) -> None:
        _check_size(width, height)
        if depth_format not in DEPTH_FORMATS:
            raise ValueError(f"depth_format must be one of {DEPTH_FORMATS}; got {depth_format!r}")
        st = _st if _st is not None else _load()
        self._st = st
        self.width, self.height = int(width), int(height)
        self.depth_format = depth_format
        self.stencil = bool(stencil)
        self.phong_program = None
        self.phong_active = False
        self.phong_stack: list[bool] = []
        self.in_begin_end = False
        self.jitter = (float(jitter[0]), float(jitter[1]))
        self.accum = bool(accum)
        self._glx = None
        if self.accum:   # a GLX window's framebuffer has an accumulation buffer
            self._open_glx()
        else:
            self._open_egl()
        self._attach_fbo()

    def _open_egl(self) -> None:
        """A configless compatibility context, current without a surface."""
        st = self._st
        EGL = st["EGL"]
        attrs = (EGL.EGLint * 7)(
            EGL.EGL_CONTEXT_MAJOR_VERSION, 2, EGL.EGL_CONTEXT_MINOR_VERSION, 1,
            _EGL_CONTEXT_OPENGL_PROFILE_MASK, _EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
            EGL.EGL_NONE,
        )
        ctx = EGL.eglCreateContext(st["dpy"], None, EGL.EGL_NO_CONTEXT, attrs)
        if not ctx:
            raise MesaUnavailable(f"eglCreateContext failed (EGL error {EGL.eglGetError():#x})")
        self._ctx = ctx
        if not EGL.eglMakeCurrent(st["dpy"], EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, ctx):
            EGL.eglDestroyContext(st["dpy"], ctx)
            raise MesaUnavailable("eglMakeCurrent without a surface failed")

    def _attach_fbo(self) -> None:
        """Draw into an RGBA8 + depth(/stencil) FBO, cleared as a freshly mapped window."""
        GL, depth_format = self._st["GL"], self.depth_format
        self._fbo = GL.glGenFramebuffers(1)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, self._fbo)
        self._rbs = GL.glGenRenderbuffers(2)
        depth = GL.GL_DEPTH_COMPONENT32F if depth_format == "32f" else GL.GL_DEPTH_COMPONENT24
        depth_attachment = GL.GL_DEPTH_ATTACHMENT
        if self.stencil:  # a packed depth + 8-bit stencil buffer (GLUT_STENCIL)
            depth = GL.GL_DEPTH32F_STENCIL8 if depth_format == "32f" else GL.GL_DEPTH24_STENCIL8
            depth_attachment = GL.GL_DEPTH_STENCIL_ATTACHMENT
        for rb, fmt, attachment in ((self._rbs[0], GL.GL_RGBA8, GL.GL_COLOR_ATTACHMENT0),
                                    (self._rbs[1], depth, depth_attachment)):
            GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, rb)
            GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, fmt, self.width, self.height)
            GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, attachment, GL.GL_RENDERBUFFER, rb)
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, 0)
        status = GL.glCheckFramebufferStatus(GL.GL_FRAMEBUFFER)
        if status != GL.GL_FRAMEBUFFER_COMPLETE:
            self.close()
            raise MesaUnavailable(f"FBO incomplete: status {status:#x}")
        # What a freshly mapped window of this size starts with.
        self.set_viewport(0, 0, self.width, self.height)
        GL.glScissor(0, 0, self.width, self.height)
        GL.glClearColor(0.0, 0.0, 0.0, 0.0)
        GL.glClearDepth(1.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT
                   | (GL.GL_STENCIL_BUFFER_BIT if self.stencil else 0))
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        if self.accum:
            self.accum_clear(GL.GL_ACCUM_BUFFER_BIT)
        MesaSession.current = self

    def _open_glx(self) -> None:
        """A GLX window under Xvfb (:mod:`phong.reference.glx`) for the accumulation
        buffer; the drawing still goes to the FBO (see :meth:`accumulate`)."""
        from phong.reference import glx

        GL = self._st["GL"]
        try:
            self._glx = glx.WindowContext(self.width, self.height, stencil=self.stencil)
        except glx.GLXUnavailable as e:
            raise MesaUnavailable(f"no accumulation-buffer reference: {e}") from e
        self._ctx = self._glx
        renderer = GL.glGetString(GL.GL_RENDERER).decode()
        if "llvmpipe" not in renderer:
            self.close()
            raise MesaUnavailable(f"GLX GL_RENDERER is {renderer!r}, not llvmpipe")

    def _blit(self, src: int, dst: int) -> None:
        """Copy the colour buffer src -> dst byte for byte (no scissor, all channels)."""
        GL = self._st["GL"]
        scissor = GL.glIsEnabled(GL.GL_SCISSOR_TEST)
        mask = [bool(m) for m in GL.glGetBooleanv(GL.GL_COLOR_WRITEMASK)]
        GL.glDisable(GL.GL_SCISSOR_TEST)
        GL.glColorMask(True, True, True, True)
        GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, src)
        GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, dst)
        w, h = self.width, self.height
        GL.glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL.GL_COLOR_BUFFER_BIT, GL.GL_NEAREST)
        GL.glColorMask(*mask)
        if scissor:
            GL.glEnable(GL.GL_SCISSOR_TEST)

    def accumulate(self, op: int, value: float) -> None:
        """glAccum on the window's accumulation buffer, the FBO's colours in and out.

        llvmpipe rasterizes a window-system framebuffer y-flipped, which breaks edge
        ties differently from an FBO (measured: 8 of 160000 px in the dof classic), so
        the drawing stays in the FBO phong is compared with, and the window's colour
        buffer is a byte-exact copy of it around each glAccum."""
        GL = self._st["GL"]
        if self.in_begin_end:
            GL.glAccum(op, value)    # GL_INVALID_OPERATION, as in any framebuffer
            return
        self._blit(self._fbo, 0)
        try:
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
            GL.glAccum(op, value)
            if int(op) == GL.GL_RETURN:
                self._blit(0, self._fbo)
        finally:
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, self._fbo)

    def accum_clear(self, mask: int) -> None:
        """glClear with GL_ACCUM_BUFFER_BIT: the accumulation buffer is the window's."""
        GL = self._st["GL"]
        mask = int(mask)
        if self.in_begin_end or mask & ~(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT
                                         | GL.GL_STENCIL_BUFFER_BIT | GL.GL_ACCUM_BUFFER_BIT):
            GL.glClear(mask)
            return
        try:
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
            GL.glClear(GL.GL_ACCUM_BUFFER_BIT)
        finally:
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, self._fbo)
        if mask & ~GL.GL_ACCUM_BUFFER_BIT:
            GL.glClear(mask & ~GL.GL_ACCUM_BUFFER_BIT)

    def set_viewport(self, x: int, y: int, width: int, height: int) -> None:
        """glViewport, shifted by :attr:`jitter` pixels when one is set (glViewportIndexedf)."""
        GL = self._st["GL"]
        if self.jitter == (0.0, 0.0):
            GL.glViewport(x, y, width, height)
        else:
            GL.glViewportIndexedf(0, x + self.jitter[0], y + self.jitter[1], width, height)

    def read(self) -> tuple[np.ndarray, np.ndarray]:
        """(rgba (H,W,4) uint8, depth (H,W) float32), row 0 = bottom (glReadPixels order)."""
        GL = self._st["GL"]
        GL.glFinish()
        rgba = np.empty((self.height, self.width, 4), np.uint8)
        depth = np.empty((self.height, self.width), np.float32)
        GL.glReadPixels(0, 0, self.width, self.height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, rgba)
        GL.glReadPixels(0, 0, self.width, self.height, GL.GL_DEPTH_COMPONENT, GL.GL_FLOAT, depth)
        return rgba, depth

    def close(self) -> None:
        st = self._st
        EGL, GL = st["EGL"], st["GL"]
        if getattr(self, "_ctx", None) is None:
            return
        if self._glx is not None:
            try:
                if getattr(self, "_rbs", None) is not None:
                    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
                    GL.glDeleteRenderbuffers(2, self._rbs)
                    GL.glDeleteFramebuffers(1, [self._fbo])
            finally:
                self._glx.close()
                self._ctx = None
                if MesaSession.current is self:
                    MesaSession.current = None
            return
        try:
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
            GL.glDeleteRenderbuffers(2, self._rbs)
            GL.glDeleteFramebuffers(1, [self._fbo])
        finally:
            EGL.eglMakeCurrent(st["dpy"], EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE,
                               EGL.EGL_NO_CONTEXT)
            EGL.eglDestroyContext(st["dpy"], self._ctx)
            self._ctx = None
            if MesaSession.current is self:
                MesaSession.current = None

    def __enter__(self) -> MesaSession:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _check_size(width: int, height: int) -> None:
    for name, v in (("width", width), ("height", height)):
        if not isinstance(v, (int, np.integer)) or not 1 <= int(v) <= 8192:
            raise ValueError(f"{name} must be an integer in [1, 8192]; got {v!r}")


# ---------------------------------------------------------------------------
# The GL module handed to drawing functions: OpenGL.GL + GL_PHONG_WIN.

_modules: dict[str, types.ModuleType] = {}


def _session() -> MesaSession:
    s = MesaSession.current
    if s is None:
        raise RuntimeError("no current Mesa session (draw inside MesaReference.render)")
    return s


def _make_gl_module(GL: types.ModuleType) -> types.ModuleType:
    mod = types.ModuleType("phong.reference.mesa.GL",
                           "PyOpenGL's OpenGL.GL with GL_PHONG_WIN on Mesa's GLSL program")
    public = {k: v for k, v in vars(GL).items() if not k.startswith("_")}
    mod.__dict__.update(public)
    from phong.reference.glsl import PhongProgram

    def refresh() -> None:
        s = _session()
        if s.phong_active and not s.in_begin_end:
            s.phong_program.refresh()

    def glBegin(mode: int) -> None:
        GL.glBegin(mode)
        _session().in_begin_end = True

    def glEnd() -> None:
        GL.glEnd()
        s = _session()
        s.in_begin_end = False
        refresh()   # a glMaterial between glBegin and glEnd may have changed shininess

    def glShadeModel(mode: int) -> None:
        s = _session()
        if int(mode) == GL_PHONG_WIN:
            if s.phong_program is None:
                s.phong_program = PhongProgram(GL)
            GL.glUseProgram(s.phong_program.program)
            s.phong_active = True
            s.phong_program.refresh()
            return
        if s.phong_active:
            GL.glUseProgram(0)
            s.phong_active = False
        GL.glShadeModel(mode)

    def after(fn: Callable[..., Any]) -> Callable[..., Any]:
        def wrapper(*args: Any) -> Any:
            result = fn(*args)
            refresh()
            return result
        wrapper.__name__ = fn.__name__
        wrapper.__doc__ = fn.__doc__
        return wrapper

    def glPushAttrib(mask: int) -> None:
        s = _session()
        s.phong_stack.append(s.phong_active)
        GL.glPushAttrib(mask)

    def glPopAttrib() -> None:
        s = _session()
        GL.glPopAttrib()
        if s.phong_stack:
            was = s.phong_stack.pop()
            if was != s.phong_active:
                if was:
                    GL.glUseProgram(s.phong_program.program)
                else:
                    GL.glUseProgram(0)
                s.phong_active = was
        refresh()

    def glViewport(x: int, y: int, width: int, height: int) -> None:
        _session().set_viewport(x, y, width, height)

    def glAccum(op: int, value: float) -> None:
        s = _session()
        if s.accum:
            s.accumulate(op, value)
        else:
            GL.glAccum(op, value)   # an FBO has no accumulation buffer

    def glClear(mask: int) -> None:
        s = _session()
        if s.accum and int(mask) & GL.GL_ACCUM_BUFFER_BIT:
            s.accum_clear(mask)
        else:
            GL.glClear(mask)

    mod.glAccum = glAccum
    mod.glClear = glClear

    mod.glViewport = glViewport
    mod.GL_PHONG_WIN = GL_PHONG_WIN
    mod.glShadeModel = glShadeModel
    mod.glBegin = glBegin
    mod.glEnd = glEnd
    mod.glPushAttrib = glPushAttrib
    mod.glPopAttrib = glPopAttrib
    # Every call that changes what the program's uniforms mirror refreshes them.
    for name in ("glEnable", "glDisable", "glLightModelf", "glLightModeli", "glLightModelfv",
                 "glLightModeliv", "glColorMaterial", "glMaterialf", "glMateriali",
                 "glMaterialfv", "glMaterialiv", "glLightf", "glLighti", "glLightfv",
                 "glLightiv"):
        setattr(mod, name, after(getattr(GL, name)))
    return mod


def modules() -> tuple[types.ModuleType, types.ModuleType, types.ModuleType]:
    """The (GL, GLU, GLUT) modules a drawing function receives on the Mesa side."""
    st = _load()
    if "GL" not in _modules:
        from phong.reference import glut

        _modules["GL"] = _make_gl_module(st["GL"])
        _modules["GLU"] = st["GLU"]
        _modules["GLUT"] = glut.make_module(_modules["GL"], MesaSession)
    return _modules["GL"], _modules["GLU"], _modules["GLUT"]


# ---------------------------------------------------------------------------


DrawFn = Callable[[Any, Any, Any], Any]


class MesaReference:
    """Render drawing functions with Mesa llvmpipe into a W×H RGBA8 + depth FBO.

    >>> ref = MesaReference(128, 128)                      # doctest: +SKIP
    >>> rgba, depth = ref.render(lambda GL, GLU, GLUT: ...)  # doctest: +SKIP
    """

    def __init__(self, width: int, height: int, *, depth_format: str = "32f",
                 stencil: bool = False, accum: bool = False) -> None:
        _check_size(width, height)
        if depth_format not in DEPTH_FORMATS:
            raise ValueError(f"depth_format must be one of {DEPTH_FORMATS}; got {depth_format!r}")
        st = _load()
        self.width, self.height = int(width), int(height)
        self.depth_format = depth_format
        self.stencil = bool(stencil)   # an 8-bit stencil buffer (GLUT_STENCIL)
        self.accum = bool(accum)       # a GLX window with a 16-bit accum buffer (GLUT_ACCUM)
        self.renderer: str = st["renderer"]
        self.version: str = st["version"]

    def render(self, draw: DrawFn, *, jitter: tuple[float, float] = (0.0, 0.0)
               ) -> tuple[np.ndarray, np.ndarray]:
        """Call ``draw(GL, GLU, GLUT)`` in a fresh context; return its pixels.

        Returns (rgba (H,W,4) uint8, depth (H,W) float32), row 0 = bottom.
        ``jitter`` shifts every viewport by that many pixels (x, y) — e.g. one
        1/256-pixel snapping step — to find pixels whose value Mesa itself decides
        by a hair (:func:`phong.conformance.metrics.unstable_mask`).
        Raises RuntimeError naming the GL error if the drawing left one.
        """
        gl, glu, glut = modules()
        with MesaSession(self.width, self.height, self.depth_format,
                         jitter=jitter, stencil=self.stencil, accum=self.accum) as session:
            draw(gl, glu, glut)
            err = gl.glGetError()
            if err != gl.GL_NO_ERROR:
                raise RuntimeError(f"the drawing function left GL error {err:#x} on Mesa")
            return session.read()
