"""llvmpipe on a GLX window under Xvfb: the reference for what an FBO cannot hold.

The surfaceless EGL reference (:mod:`phong.reference.mesa`) draws into a framebuffer
object, and an FBO has no accumulation buffer (glAccum there is
GL_INVALID_OPERATION). A window-system framebuffer has one: Mesa's GLX visuals carry a
16-bit signed accumulation buffer (GL_RGBA16_SNORM). So this module

- starts a private ``Xvfb`` (Debian package ``xvfb``; ``make test`` installs it) with
  ``-displayfd`` (the server picks a free display number) and stops it at exit;
- opens that display through libX11 and libGLX (ctypes), picks the fbconfig of a
  desktop window with an accumulation buffer — RGBA 8-8-8-8, accum 16-16-16-16,
  single-buffered, not multisampled, not flagged sRGB-capable (Mesa's glAccum converts
  through sRGB all the same: docs/GL-SEMANTICS.md §16), a 32-bit depth buffer (24 + 8
  stencil when a stencil buffer is asked for) — and makes a compatibility context
  current on an unmapped window of that visual, direct rendering (llvmpipe in this
  process, forced by ``LIBGL_ALWAYS_SOFTWARE=1`` / ``GALLIUM_DRIVER=llvmpipe``). llvmpipe
  draws into its own buffers (no pixel ownership test), so the window need not be
  mapped. A window rather than a pbuffer: Mesa's software GLX cannot present a pbuffer
  of an alpha visual on Xvfb (XPutImage BadMatch), and a visual without alpha would
  read alpha back as 1.

PyOpenGL stays on its EGL platform: libglvnd dispatches its GL entry points to whichever
context is current on the thread, EGL or GLX. Only one of them is current at a time
(:class:`phong.reference.mesa.MesaSession` releases its own on close).
"""

from __future__ import annotations

import atexit
import ctypes
import os
import shutil
import subprocess
from typing import Any

__all__ = ["GLXUnavailable", "WindowContext", "available", "display"]


class GLXUnavailable(RuntimeError):
    """No Xvfb + GLX llvmpipe here (the message says why)."""


_GLX_DOUBLEBUFFER = 5
_GLX_RED_SIZE, _GLX_GREEN_SIZE, _GLX_BLUE_SIZE, _GLX_ALPHA_SIZE = 8, 9, 10, 11
_GLX_DEPTH_SIZE, _GLX_STENCIL_SIZE = 12, 13
_GLX_ACCUM_RED_SIZE, _GLX_ACCUM_ALPHA_SIZE = 14, 17
_GLX_SAMPLES = 100001
_GLX_DRAWABLE_TYPE, _GLX_RENDER_TYPE = 0x8010, 0x8011
_GLX_WINDOW_BIT, _GLX_RGBA_BIT, _GLX_RGBA_TYPE = 0x1, 0x1, 0x8014
_GLX_FRAMEBUFFER_SRGB_CAPABLE_ARB = 0x20B2

_st: dict[str, Any] = {}


def _start_xvfb() -> str:
    exe = shutil.which("Xvfb")
    if exe is None:
        raise GLXUnavailable("Xvfb is not installed (Debian package xvfb; `make test` "
                             "installs it)")
    r, w = os.pipe()
    proc = subprocess.Popen([exe, "-displayfd", str(w), "-screen", "0", "1024x1024x24",
                             "-nolisten", "tcp", "-noreset", "-extension", "MIT-SHM"], pass_fds=(w,),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            preexec_fn=_die_with_parent)
    os.close(w)
    atexit.register(_stop, proc)
    with os.fdopen(r) as f:
        number = f.readline().strip()
    if not number.isdigit():
        _stop(proc)
        raise GLXUnavailable(f"Xvfb did not start (exit status {proc.poll()})")
    return f":{number}"


def _die_with_parent() -> None:
    """In the Xvfb child: SIGTERM when this process dies, however it dies (an Xlib error
    exits without running atexit)."""
    libc = ctypes.CDLL(None)
    libc.prctl(1, 15)   # PR_SET_PDEATHSIG, SIGTERM


def _stop(proc: subprocess.Popen) -> None:
    if proc.poll() is None:
        proc.terminate()
        try:
            proc.wait(5)
        except subprocess.TimeoutExpired:
            proc.kill()


def _load() -> dict[str, Any]:
    """Xvfb, the X display and libGLX, once per process."""
    if "error" in _st:
        raise GLXUnavailable(_st["error"])
    if "dpy" in _st:
        return _st
    try:
        # llvmpipe for GLX too (phong.reference.mesa.REQUIRED_ENV sets the same)
        os.environ.update({"LIBGL_ALWAYS_SOFTWARE": "1", "GALLIUM_DRIVER": "llvmpipe"})
        name = _start_xvfb()
        x11 = ctypes.CDLL("libX11.so.6")
        glx = ctypes.CDLL("libGLX.so.0")
        _prototypes(x11, glx)
        dpy = x11.XOpenDisplay(name.encode())
        if not dpy:
            raise GLXUnavailable(f"XOpenDisplay({name!r}) failed")
        _st.update(x11=x11, glx=glx, dpy=dpy, name=name)
    except (GLXUnavailable, OSError) as e:
        _st["error"] = str(e)
        raise GLXUnavailable(str(e)) from e
    return _st


def _prototypes(x11: ctypes.CDLL, glx: ctypes.CDLL) -> None:
    vp, c_int, ulong = ctypes.c_void_p, ctypes.c_int, ctypes.c_ulong
    x11.XOpenDisplay.restype, x11.XOpenDisplay.argtypes = vp, [ctypes.c_char_p]
    glx.glXGetFBConfigs.restype = ctypes.POINTER(vp)
    glx.glXGetFBConfigs.argtypes = [vp, c_int, ctypes.POINTER(c_int)]
    glx.glXGetFBConfigAttrib.argtypes = [vp, vp, c_int, ctypes.POINTER(c_int)]
    glx.glXCreateNewContext.restype = vp
    glx.glXCreateNewContext.argtypes = [vp, vp, c_int, vp, c_int]
    glx.glXGetVisualFromFBConfig.restype = ctypes.POINTER(_XVisualInfo)
    glx.glXGetVisualFromFBConfig.argtypes = [vp, vp]
    glx.glXMakeContextCurrent.argtypes = [vp, ulong, ulong, vp]
    glx.glXDestroyContext.argtypes = [vp, vp]
    x11.XDefaultRootWindow.restype, x11.XDefaultRootWindow.argtypes = ulong, [vp]
    x11.XCreateColormap.restype = ulong
    x11.XCreateColormap.argtypes = [vp, ulong, vp, c_int]
    x11.XCreateWindow.restype = ulong
    x11.XCreateWindow.argtypes = [vp, ulong, c_int, c_int, ctypes.c_uint, ctypes.c_uint,
                                  ctypes.c_uint, c_int, ctypes.c_uint, vp, ulong,
                                  ctypes.POINTER(_XSetWindowAttributes)]
    x11.XDestroyWindow.argtypes = [vp, ulong]
    x11.XFreeColormap.argtypes = [vp, ulong]
    x11.XFree.argtypes = [vp]


class _XVisualInfo(ctypes.Structure):
    _fields_ = [("visual", ctypes.c_void_p), ("visualid", ctypes.c_ulong),
                ("screen", ctypes.c_int), ("depth", ctypes.c_int), ("c_class", ctypes.c_int),
                ("red_mask", ctypes.c_ulong), ("green_mask", ctypes.c_ulong),
                ("blue_mask", ctypes.c_ulong), ("colormap_size", ctypes.c_int),
                ("bits_per_rgb", ctypes.c_int)]


class _XSetWindowAttributes(ctypes.Structure):
    _fields_ = [(name, ctypes.c_ulong) for name in ("background_pixmap", "background_pixel",
                                                    "border_pixmap", "border_pixel")] + [
        ("bit_gravity", ctypes.c_int), ("win_gravity", ctypes.c_int),
        ("backing_store", ctypes.c_int), ("backing_planes", ctypes.c_ulong),
        ("backing_pixel", ctypes.c_ulong), ("save_under", ctypes.c_int),
        ("event_mask", ctypes.c_long), ("do_not_propagate_mask", ctypes.c_long),
        ("override_redirect", ctypes.c_int), ("colormap", ctypes.c_ulong),
        ("cursor", ctypes.c_ulong)]


_CW_BORDER_PIXEL, _CW_COLORMAP, _INPUT_OUTPUT = 1 << 3, 1 << 13, 1


def available() -> tuple[bool, str]:
    """(True, display name) when Xvfb + GLX work here, else (False, why)."""
    try:
        return True, _load()["name"]
    except GLXUnavailable as e:
        return False, str(e)


def display() -> str:
    """The private Xvfb's display name (starts it)."""
    return _load()["name"]


def _config(st: dict[str, Any], stencil: bool) -> Any:
    glx, dpy = st["glx"], st["dpy"]
    n = ctypes.c_int()
    configs = glx.glXGetFBConfigs(dpy, 0, ctypes.byref(n))

    def attr(cfg: Any, key: int) -> int:
        v = ctypes.c_int()
        return v.value if glx.glXGetFBConfigAttrib(dpy, cfg, key, ctypes.byref(v)) == 0 else -1

    want = {_GLX_RED_SIZE: 8, _GLX_GREEN_SIZE: 8, _GLX_BLUE_SIZE: 8, _GLX_ALPHA_SIZE: 8,
            _GLX_ACCUM_RED_SIZE: 16, _GLX_ACCUM_ALPHA_SIZE: 16, _GLX_DOUBLEBUFFER: 0,
            _GLX_FRAMEBUFFER_SRGB_CAPABLE_ARB: 0, _GLX_SAMPLES: 0,
            _GLX_STENCIL_SIZE: 8 if stencil else 0, _GLX_DEPTH_SIZE: 24 if stencil else 32}
    for i in range(n.value):
        cfg = configs[i]
        if (all(attr(cfg, k) == v for k, v in want.items())
                and attr(cfg, _GLX_DRAWABLE_TYPE) & _GLX_WINDOW_BIT
                and attr(cfg, _GLX_RENDER_TYPE) & _GLX_RGBA_BIT):
            return cfg
    raise GLXUnavailable(f"no GLX fbconfig with {want} on {st['name']}")


class WindowContext:
    """A fresh compatibility context, current on an unmapped width × height window with an
    accumulation buffer. :meth:`close` releases and frees both."""

    def __init__(self, width: int, height: int, *, stencil: bool = False) -> None:
        st = _load()
        glx, x11, dpy = st["glx"], st["x11"], st["dpy"]
        self._st = st
        self._window = self._colormap = 0
        cfg = _config(st, stencil)
        self._ctx = glx.glXCreateNewContext(dpy, cfg, _GLX_RGBA_TYPE, None, 1)
        if not self._ctx:
            raise GLXUnavailable("glXCreateNewContext failed")
        info = glx.glXGetVisualFromFBConfig(dpy, cfg)
        if not info:
            self.close()
            raise GLXUnavailable("glXGetVisualFromFBConfig failed")
        vi = info.contents
        root = x11.XDefaultRootWindow(dpy)
        self._colormap = x11.XCreateColormap(dpy, root, vi.visual, 0)
        attrs = _XSetWindowAttributes(colormap=self._colormap, border_pixel=0)
        self._window = x11.XCreateWindow(dpy, root, 0, 0, int(width), int(height), 0,
                                         vi.depth, _INPUT_OUTPUT, vi.visual,
                                         _CW_BORDER_PIXEL | _CW_COLORMAP, ctypes.byref(attrs))
        x11.XFree(info)
        if not self._window or not glx.glXMakeContextCurrent(dpy, self._window,
                                                             self._window, self._ctx):
            self.close()
            raise GLXUnavailable(f"no current GLX context on a {width}×{height} window")

    def close(self) -> None:
        if getattr(self, "_ctx", None) is None:
            return
        glx, x11, dpy = self._st["glx"], self._st["x11"], self._st["dpy"]
        glx.glXMakeContextCurrent(dpy, 0, 0, None)
        glx.glXDestroyContext(dpy, self._ctx)
        if self._window:
            x11.XDestroyWindow(dpy, self._window)
        if self._colormap:
            x11.XFreeColormap(dpy, self._colormap)
        self._ctx = None
