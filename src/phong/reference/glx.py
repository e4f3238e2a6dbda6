"""llvmpipe on a GLX pbuffer under Xvfb: the reference for what an FBO cannot hold.

The surfaceless EGL reference (:mod:`phong.reference.mesa`) draws into a framebuffer
object, and an FBO has no accumulation buffer (glAccum there is
GL_INVALID_OPERATION). A window-system framebuffer has one: Mesa's GLX visuals carry a
16-bit signed accumulation buffer (GL_RGBA16_SNORM). So this module

- starts a private ``Xvfb`` (Debian package ``xvfb``; ``make test`` installs it) with
  ``-displayfd`` (the server picks a free display number) and stops it at exit;
- opens that display through libX11 and libGLX (ctypes), picks the fbconfig of a
  plain desktop window with an accumulation buffer — RGBA 8-8-8-8, not sRGB-capable
  (docs/GL-SEMANTICS.md §16: on an sRGB-capable visual Mesa's glAccum converts through
  sRGB), accum 16-16-16-16, single-buffered, a 32-bit depth buffer (24 + 8 stencil when
  a stencil buffer is asked for) — and makes a compatibility context current on a
  pbuffer of that config, direct rendering (llvmpipe in this process, forced by
  ``LIBGL_ALWAYS_SOFTWARE=1`` / ``GALLIUM_DRIVER=llvmpipe``).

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

__all__ = ["GLXUnavailable", "PbufferContext", "available", "display"]


class GLXUnavailable(RuntimeError):
    """No Xvfb + GLX llvmpipe here (the message says why)."""


_GLX_DOUBLEBUFFER = 5
_GLX_RED_SIZE, _GLX_GREEN_SIZE, _GLX_BLUE_SIZE, _GLX_ALPHA_SIZE = 8, 9, 10, 11
_GLX_DEPTH_SIZE, _GLX_STENCIL_SIZE = 12, 13
_GLX_ACCUM_RED_SIZE, _GLX_ACCUM_ALPHA_SIZE = 14, 17
_GLX_SAMPLES = 100001
_GLX_DRAWABLE_TYPE, _GLX_RENDER_TYPE = 0x8010, 0x8011
_GLX_PBUFFER_BIT, _GLX_RGBA_BIT, _GLX_RGBA_TYPE = 0x4, 0x1, 0x8014
_GLX_PBUFFER_HEIGHT, _GLX_PBUFFER_WIDTH, _GLX_PRESERVED_CONTENTS = 0x8040, 0x8041, 0x801B
_GLX_FRAMEBUFFER_SRGB_CAPABLE_ARB = 0x20B2

_st: dict[str, Any] = {}


def _start_xvfb() -> str:
    exe = shutil.which("Xvfb")
    if exe is None:
        raise GLXUnavailable("Xvfb is not installed (Debian package xvfb; `make test` "
                             "installs it)")
    r, w = os.pipe()
    proc = subprocess.Popen([exe, "-displayfd", str(w), "-screen", "0", "64x64x24",
                             "-nolisten", "tcp", "-noreset", "-extension", "MIT-SHM"], pass_fds=(w,),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(w)
    atexit.register(_stop, proc)
    with os.fdopen(r) as f:
        number = f.readline().strip()
    if not number.isdigit():
        _stop(proc)
        raise GLXUnavailable(f"Xvfb did not start (exit status {proc.poll()})")
    return f":{number}"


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
        from phong.reference import mesa

        mesa.configure_environment()   # llvmpipe for GLX too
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
    glx.glXCreatePbuffer.restype = ulong
    glx.glXCreatePbuffer.argtypes = [vp, vp, ctypes.POINTER(c_int)]
    glx.glXMakeContextCurrent.argtypes = [vp, ulong, ulong, vp]
    glx.glXDestroyPbuffer.argtypes = [vp, ulong]
    glx.glXDestroyContext.argtypes = [vp, vp]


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

    want = {_GLX_RED_SIZE: 8, _GLX_GREEN_SIZE: 8, _GLX_BLUE_SIZE: 8, _GLX_ALPHA_SIZE: 0,
            _GLX_ACCUM_RED_SIZE: 16, _GLX_ACCUM_ALPHA_SIZE: 16, _GLX_DOUBLEBUFFER: 0,
            _GLX_FRAMEBUFFER_SRGB_CAPABLE_ARB: 0, _GLX_SAMPLES: 0,
            _GLX_STENCIL_SIZE: 8 if stencil else 0, _GLX_DEPTH_SIZE: 24 if stencil else 32}
    for i in range(n.value):
        cfg = configs[i]
        if (all(attr(cfg, k) == v for k, v in want.items())
                and attr(cfg, _GLX_DRAWABLE_TYPE) & _GLX_PBUFFER_BIT
                and attr(cfg, _GLX_RENDER_TYPE) & _GLX_RGBA_BIT):
            return cfg
    raise GLXUnavailable(f"no GLX fbconfig with {want} on {st['name']}")


class PbufferContext:
    """A fresh compatibility context, current on a width × height pbuffer with an
    accumulation buffer. :meth:`close` releases and frees both."""

    def __init__(self, width: int, height: int, *, stencil: bool = False) -> None:
        st = _load()
        glx, dpy = st["glx"], st["dpy"]
        self._st = st
        cfg = _config(st, stencil)
        self._ctx = glx.glXCreateNewContext(dpy, cfg, _GLX_RGBA_TYPE, None, 1)
        if not self._ctx:
            raise GLXUnavailable("glXCreateNewContext failed")
        attrs = (ctypes.c_int * 7)(_GLX_PBUFFER_WIDTH, int(width), _GLX_PBUFFER_HEIGHT,
                                   int(height), _GLX_PRESERVED_CONTENTS, 1, 0)
        self._pbuffer = glx.glXCreatePbuffer(dpy, cfg, attrs)
        if not self._pbuffer:
            glx.glXDestroyContext(dpy, self._ctx)
            raise GLXUnavailable(f"glXCreatePbuffer({width}×{height}) failed")
        if not glx.glXMakeContextCurrent(dpy, self._pbuffer, self._pbuffer, self._ctx):
            self.close()
            raise GLXUnavailable("glXMakeContextCurrent failed")

    def close(self) -> None:
        if getattr(self, "_ctx", None) is None:
            return
        glx, dpy = self._st["glx"], self._st["dpy"]
        glx.glXMakeContextCurrent(dpy, 0, 0, None)
        if self._pbuffer:
            glx.glXDestroyPbuffer(dpy, self._pbuffer)
        glx.glXDestroyContext(dpy, self._ctx)
        self._ctx = None
