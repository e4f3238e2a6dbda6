"""glDrawBuffers (GL 2.0, GL 2.1 §4.2.1) for phong's window: one colour buffer, front (and
back when double-buffered), no stereo, no aux buffers, no framebuffer objects
(docs/GL-SEMANTICS.md §25.6).

Errors follow Mesa 22.3's draw_buffers_error_check for a window-system framebuffer:
n < 0 or n > GL_MAX_DRAW_BUFFERS (8) GL_INVALID_VALUE; a value that is no buffer name,
or names several buffers (GL_FRONT, GL_BACK, GL_LEFT, GL_RIGHT, GL_FRONT_AND_BACK),
GL_INVALID_ENUM; a buffer the window lacks (GL_BACK_LEFT single-buffered, the right
buffers, GL_AUXi, GL_COLOR_ATTACHMENTi) or named twice GL_INVALID_OPERATION. phong draws
into its one colour buffer whatever the draw buffers are (as for glDrawBuffer): a GL_NONE
first buffer warns.
"""

from __future__ import annotations

import numpy as np

from phong.gl import _constants as C
from phong.gl import _missing
from phong.gl._errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, Fail

MAX_DRAW_BUFFERS = 8   # llvmpipe's GL_MAX_DRAW_BUFFERS
_KEY = "draw_buffers"
_MULTIPLE = (C.GL_FRONT, C.GL_BACK, C.GL_LEFT, C.GL_RIGHT, C.GL_FRONT_AND_BACK)
_ABSENT = (C.GL_FRONT_RIGHT, C.GL_BACK_RIGHT, *range(int(C.GL_AUX0), int(C.GL_AUX0) + 4),
           *range(0x8CE0, 0x8CE0 + 16))   # GL_COLOR_ATTACHMENT0..15


def glDrawBuffers(ctx, n, bufs):
    n = int(n)
    if n < 0 or n > MAX_DRAW_BUFFERS:
        raise Fail(GL_INVALID_VALUE)
    src = np.ctypeslib.as_array(bufs) if hasattr(bufs, "_type_") else np.asarray(bufs)
    names = [int(b) for b in src.reshape(-1)[:n]]
    used = set()
    for b in names:
        if b == C.GL_NONE:
            continue
        if b in _MULTIPLE or b not in (C.GL_FRONT_LEFT, C.GL_BACK_LEFT, *_ABSENT):
            raise Fail(GL_INVALID_ENUM)
        if b in _ABSENT or (b == C.GL_BACK_LEFT and not ctx.double_buffered) or b in used:
            raise Fail(GL_INVALID_OPERATION)
        used.add(b)
    if names and names[0] == C.GL_NONE:
        _missing.warn_once("glDrawBuffers with GL_NONE", "phong draws into its colour "
                           "buffer whatever the draw buffer")
    ctx.misc[_KEY] = tuple(names) + (C.GL_NONE,) * (MAX_DRAW_BUFFERS - len(names))
    ctx.misc[C.GL_DRAW_BUFFER] = (names[0] if names else C.GL_NONE,)


def state_value(ctx, pname: int):
    """GL_DRAW_BUFFER and GL_DRAW_BUFFER0..7 (initially GL_BACK double-buffered, else
    GL_FRONT; glDrawBuffer(mode) sets buffer 0 to mode and the others to GL_NONE), and
    GL_MAX_DRAW_BUFFERS."""
    if pname == C.GL_MAX_DRAW_BUFFERS:
        return [MAX_DRAW_BUFFERS], "int"
    first = int(C.GL_DRAW_BUFFER0)
    if pname != C.GL_DRAW_BUFFER and not first <= pname < first + MAX_DRAW_BUFFERS:
        return None
    mode = ctx.misc.get(C.GL_DRAW_BUFFER)
    if mode is None:
        mode = (C.GL_BACK if ctx.double_buffered else C.GL_FRONT,)
    bufs = ctx.misc.get(_KEY)
    if bufs is None or bufs[0] != mode[0]:   # glDrawBuffer was called after glDrawBuffers
        bufs = (int(mode[0]),) + (C.GL_NONE,) * (MAX_DRAW_BUFFERS - 1)
    i = 0 if pname == C.GL_DRAW_BUFFER else pname - first
    return [int(bufs[i])], "enum"


def install(ns: dict) -> None:
    ns["glDrawBuffers"] = ns["_command"]()(glDrawBuffers)
