"""Vertex input beyond glVertex/glNormal/glColor (GL 2.1 §2.7–§2.8).

- Current values kept as state for the stages that will use them (texturing, fog,
  colour sum, polygon modes): glTexCoord*, glSecondaryColor3*, glFogCoord*,
  glEdgeFlag*, queried as Mesa answers (GL_CURRENT_TEXTURE_COORDS, …).
- Their arrays (glTexCoordPointer, glSecondaryColorPointer, glFogCoordPointer,
  glEdgeFlagPointer), glInterleavedArrays (the 14 formats of Table 2.5),
  glGetPointerv, glArrayElement for every array, glDrawRangeElements,
  glMultiDrawArrays / glMultiDrawElements, glPushClientAttrib / glPopClientAttrib,
  glRect*v.

The entry points are ``impl(ctx, ...)`` functions that :func:`install` wraps with
GL.py's dispatcher (errors, begin/end, display lists) and adds to its namespace, so
this module imports nothing of GL.py. Array pointers are resolved by
:mod:`phong.gl._buffers` (buffer offsets) before drawing.

Measured on Mesa 22.3.6 (PyOpenGL, glGetError after each call): the current
secondary colour starts (0, 0, 0, 1) and glSecondaryColor3* sets alpha 1; integer
queries round texture coordinates and the fog coordinate half away from zero;
glSecondaryColorPointer takes size 3 or 4; glFogCoordPointer GL_FLOAT or GL_DOUBLE;
glPushClientAttrib is not compiled into display lists; the client attribute stack
is 16 deep; GL_MAX_ELEMENTS_VERTICES / _INDICES are 3000.
"""

from __future__ import annotations

import ctypes

import numpy as np

from phong.gl import _buffers
from phong.gl import _constants as C
from phong.gl import _convert as cv
from phong.gl._errors import (
    GL_INVALID_ENUM,
    GL_INVALID_VALUE,
    GL_STACK_OVERFLOW,
    GL_STACK_UNDERFLOW,
    Fail,
    enum_arg,
)

_F32 = np.float32

POINTER_NAMES = {C.GL_VERTEX_ARRAY: "glVertexPointer", C.GL_NORMAL_ARRAY: "glNormalPointer",
                 C.GL_COLOR_ARRAY: "glColorPointer", C.GL_INDEX_ARRAY: "glIndexPointer",
                 C.GL_TEXTURE_COORD_ARRAY: "glTexCoordPointer",
                 C.GL_EDGE_FLAG_ARRAY: "glEdgeFlagPointer",
                 C.GL_SECONDARY_COLOR_ARRAY: "glSecondaryColorPointer",
                 C.GL_FOG_COORD_ARRAY: "glFogCoordPointer"}

# Types and sizes of the arrays GL.py's _pointer does not cover (GL 2.1 Table 2.4, Mesa).
_TYPES = {
    C.GL_TEXTURE_COORD_ARRAY: (C.GL_SHORT, C.GL_INT, C.GL_FLOAT, C.GL_DOUBLE),
    C.GL_SECONDARY_COLOR_ARRAY: (C.GL_BYTE, C.GL_UNSIGNED_BYTE, C.GL_SHORT,
                                 C.GL_UNSIGNED_SHORT, C.GL_INT, C.GL_UNSIGNED_INT,
                                 C.GL_FLOAT, C.GL_DOUBLE),
    C.GL_FOG_COORD_ARRAY: (C.GL_FLOAT, C.GL_DOUBLE),
    C.GL_EDGE_FLAG_ARRAY: (C.GL_UNSIGNED_BYTE,),
}
_SIZES = {C.GL_TEXTURE_COORD_ARRAY: (1, 2, 3, 4), C.GL_SECONDARY_COLOR_ARRAY: (3, 4),
          C.GL_FOG_COORD_ARRAY: (1,), C.GL_EDGE_FLAG_ARRAY: (1,)}
# Initial (size, type) of every array, for the GL_*_ARRAY_SIZE / _TYPE queries.
_DEFAULTS = {C.GL_VERTEX_ARRAY: (4, C.GL_FLOAT), C.GL_NORMAL_ARRAY: (3, C.GL_FLOAT),
             C.GL_COLOR_ARRAY: (4, C.GL_FLOAT), C.GL_TEXTURE_COORD_ARRAY: (4, C.GL_FLOAT),
             C.GL_SECONDARY_COLOR_ARRAY: (3, C.GL_FLOAT), C.GL_FOG_COORD_ARRAY: (1, C.GL_FLOAT),
             C.GL_EDGE_FLAG_ARRAY: (1, C.GL_UNSIGNED_BYTE), C.GL_INDEX_ARRAY: (1, C.GL_FLOAT)}

MAX_CLIENT_ATTRIB_STACK_DEPTH = 16
MAX_ELEMENTS = 3000   # GL_MAX_ELEMENTS_VERTICES / _INDICES on llvmpipe (a hint only)


class VertexInput:
    """Current values GL keeps per vertex beyond colour and normal (GL 2.1 Table 6.5)."""

    def __init__(self) -> None:
        self.texcoord = np.array([0, 0, 0, 1], dtype=_F32)   # unit 0's (glTexCoord)
        # units 1..7's (glMultiTexCoord): a tuple replaced, never changed in place, so
        # that glBegin/glEnd can keep a reference per vertex
        self.multi = (np.array([0, 0, 0, 1], dtype=_F32),) * 7
        self.secondary = np.array([0, 0, 0, 1], dtype=_F32)
        self.fog_coord = _F32(0)
        self.edge_flag = True
        self.client_stack: list[dict] = []
        # Mesa's ctx->Current texture coordinates as glBitmap / glDrawPixels read them
        # (unit 0, units 1..7): a glTexCoord reaches them at once only while no state
        # change happened since the last glRasterPos / glWindowPos / glGet (vbo's
        # FLUSH_CURRENT), else at the next of those (docs/GL-SEMANTICS.md §24)
        self.pixel = (self.texcoord, self.multi)
        self.direct_epoch = 0


    def set_texcoord(self, u: int, v) -> None:
        """Unit u's current texture coordinates from 1 to 4 values (missing t, r 0, q 1)."""
        tc = np.array([0, 0, 0, 1], dtype=np.float64)
        tc[:len(v)] = v
        tc = tc.astype(_F32)
        if u == 0:
            self.texcoord = tc
        else:
            m = list(self.multi)
            m[u - 1] = tc
            self.multi = tuple(m)

    def unit_texcoord(self, u: int) -> np.ndarray:
        return self.texcoord if u == 0 else self.multi[u - 1]

    def pixel_texcoord(self, u: int) -> np.ndarray:
        """Unit u's coordinates as a pixel rectangle takes them (``pixel``)."""
        return self.pixel[0] if u == 0 else self.pixel[1][u - 1]


def flush_current(ctx) -> None:
    """Mesa's FLUSH_CURRENT (glRasterPos, glWindowPos, glGet): the pending texture
    coordinates become current, and later ones go straight there (§24)."""
    st = state(ctx)
    st.pixel = (st.texcoord, st.multi)
    st.direct_epoch = ctx.draw_epoch


def flush_vertices(ctx) -> None:
    """Before a state-changing call moves ``draw_epoch`` (Mesa's FLUSH_VERTICES): while
    no state change has happened since the last FLUSH_CURRENT, the coordinates set are
    current; after it, glTexCoord only buffers them (§24)."""
    st = getattr(ctx, "_vertex_input", None)
    if st is not None and ctx.draw_epoch == st.direct_epoch:
        st.pixel = (st.texcoord, st.multi)


def state(ctx) -> VertexInput:
    st = getattr(ctx, "_vertex_input", None)
    if st is None:
        st = ctx._vertex_input = VertexInput()
    return st


def pointer_result(pointer):
    """What PyOpenGL's gl*Pointer returns: the pointer, an int offset as c_void_p."""
    if isinstance(pointer, (int, np.integer)) and not isinstance(pointer, bool):
        return ctypes.c_void_p(int(pointer))
    return pointer


_enum = enum_arg  # phong.gl._errors


def texcoord_values(args, vector: bool, n: int, name: str) -> np.ndarray:
    return _values(args, vector, n, name)


def _values(args, vector: bool, n: int, name: str) -> np.ndarray:
    a = cv.as_array(args[0], np.float64) if vector else np.array(args, dtype=np.float64)
    if a.size < n:
        raise ValueError(f"{name} needs {n} values; got {a.size}")
    return a[:n]


# Integer components: colours normalized (Table 2.9), texture/fog coordinates as is.
_COLOR_MAPS = {
    "b": lambda a: cv.signed_to_float(a, 8), "s": lambda a: cv.signed_to_float(a, 16),
    "i": lambda a: cv.signed_to_float(a, 32), "ub": lambda a: cv.unsigned_to_float(a, 8),
    "us": lambda a: cv.unsigned_to_float(a, 16), "ui": lambda a: cv.unsigned_to_float(a, 32),
    "f": lambda a: a, "d": lambda a: a,
}


def _texcoord_impl(name: str, n: int, vector: bool):
    def impl(ctx, *args):
        v = _values(args, vector, n, name)
        tc = np.array([0, 0, 0, 1], dtype=np.float64)
        tc[:n] = v
        state(ctx).texcoord = tc.astype(_F32)
    impl.__name__ = name
    impl.__doc__ = f"{name}: the current texture coordinates (s, t, r, q), missing ones 0, q 1."
    return impl


def _multi_texcoord_impl(name: str, n: int, vector: bool):
    def impl(ctx, target, *args):
        from phong.gl import _multitex

        try:
            u = int(target) & 7   # Mesa: (target & 0x7) + VERT_ATTRIB_TEX0, no error
        except (TypeError, ValueError):
            raise Fail(GL_INVALID_ENUM) from None
        state(ctx).set_texcoord(u, _values(args, vector, n, name))
        if u:
            _multitex.state(ctx).any_beyond_0 = True
    impl.__name__ = name
    impl.__doc__ = f"{name}(target, ...): unit (target − GL_TEXTURE0)'s current (s, t, r, q)."
    return impl


def _secondary_impl(name: str, t: str, vector: bool):
    conv = _COLOR_MAPS[t]

    def impl(ctx, *args):
        v = conv(_values(args, vector, 3, name))
        state(ctx).secondary = np.array([*v, 1.0], dtype=_F32)   # alpha 1 (measured)
    impl.__name__ = name
    impl.__doc__ = f"{name}: the current secondary colour (state for the colour sum)."
    return impl


def _fog_impl(name: str, vector: bool):
    def impl(ctx, *args):
        state(ctx).fog_coord = _F32(_values(args, vector, 1, name)[0])
    impl.__name__ = name
    impl.__doc__ = f"{name}: the current fog coordinate (state for fog)."
    return impl


def _set_edge_flag(ctx, flag: bool) -> None:
    state(ctx).edge_flag = flag
    if ctx.begin_mode is not None:   # the vertices that follow carry it (glEnd: edge_flags)
        ctx._edge_events.append((len(ctx._v), flag))


def glEdgeFlag(ctx, flag):
    """The current edge flag: whether the edges that start at the following vertices are
    boundary edges (GL 2.1 §2.6.2, drawn by polygon modes GL_LINE / GL_POINT)."""
    _set_edge_flag(ctx, bool(flag))


def glEdgeFlagv(ctx, flag):
    _set_edge_flag(ctx, bool(cv.as_array(flag, np.float64)[0]))


def edge_flags(n: int, at_begin: bool, events) -> np.ndarray | None:
    """Per-vertex edge flags (n,) of a glBegin/glEnd block from the flag current at glBegin
    and the (vertex count, flag) changes inside it; None when every flag is set."""
    if at_begin and not events:
        return None
    out = np.full(n, bool(at_begin))
    for i, flag in events:
        out[i:] = flag
    return None if out.all() else out


# ---------------------------------------------------------------------------
# Arrays.


_INDEX_DTYPES = {C.GL_UNSIGNED_BYTE: np.uint8, C.GL_UNSIGNED_SHORT: np.uint16,
                 C.GL_UNSIGNED_INT: np.uint32}


def _index_sources(ctx, indices, counts, type_) -> list:
    """glMultiDrawElements' ``indices``: one index source per draw.

    As PyOpenGL passes it, an array of pointers (a ctypes ``c_void_p`` array or a
    NumPy integer array): offsets into GL_ELEMENT_ARRAY_BUFFER when one is bound,
    else the addresses of client index arrays (read as GL reads them). A list of
    index arrays (or offsets) is accepted too.
    """
    if isinstance(indices, ctypes.Array):
        ptrs = [int(p or 0) for p in indices]
    elif isinstance(indices, np.ndarray) and indices.dtype.kind in "iu":
        ptrs = [int(p) for p in indices.reshape(-1)]
    else:
        return list(indices)
    if _buffers.state(ctx).bound(C.GL_ELEMENT_ARRAY_BUFFER) is not None:
        return [ctypes.c_void_p(p) for p in ptrs]
    dtype = _INDEX_DTYPES.get(int(type_), np.uint32)
    ctype = np.ctypeslib.as_ctypes_type(dtype)
    out = []
    for p, c in zip(ptrs, counts, strict=False):
        if p == 0 and c > 0:
            raise ValueError("glMultiDrawElements: a NULL index pointer with no "
                             "GL_ELEMENT_ARRAY_BUFFER bound")
        out.append(np.ctypeslib.as_array((ctype * int(c)).from_address(p)).copy()
                   if c > 0 else np.zeros(0, dtype))
    return out


def _set_pointer(ctx, kind: int, size, type_, stride, pointer):
    if int(size) not in _SIZES[kind]:
        raise Fail(GL_INVALID_VALUE)
    type_ = _enum(type_, _TYPES[kind])
    if int(stride) < 0:
        raise Fail(GL_INVALID_VALUE)
    dtype = cv.DTYPES[type_]
    data = _buffers.pointer_source(ctx, pointer, dtype, POINTER_NAMES[kind])
    if data is None:
        data = cv.raw_array(pointer, dtype)
    ctx.arrays[kind] = (int(size), type_, int(stride), data)
    return pointer_result(pointer)


def glTexCoordPointer(ctx, size, type, stride, pointer):
    return _set_pointer(ctx, C.GL_TEXTURE_COORD_ARRAY, size, type, stride, pointer)


def glSecondaryColorPointer(ctx, size, type, stride, pointer):
    return _set_pointer(ctx, C.GL_SECONDARY_COLOR_ARRAY, size, type, stride, pointer)


def glFogCoordPointer(ctx, type, stride, pointer):
    return _set_pointer(ctx, C.GL_FOG_COORD_ARRAY, 1, type, stride, pointer)


def glEdgeFlagPointer(ctx, stride, pointer):
    return _set_pointer(ctx, C.GL_EDGE_FLAG_ARRAY, 1, C.GL_UNSIGNED_BYTE, stride, pointer)


def _typed_pointer(name: str, kind: int, gltype: int, default_size: int):
    def impl(ctx, array):
        a = cv.raw_array(array, cv.DTYPES[gltype])
        size = a.shape[-1] if a.ndim > 1 and kind == C.GL_TEXTURE_COORD_ARRAY else default_size
        return _set_pointer(ctx, kind, size, gltype, 0,
                            array if _buffers.offset_of(array) is not None else a)
    impl.__name__ = name
    return impl


# GL 2.1 Table 2.5: format -> (texcoord size, colour (size, type) or None, normal,
# vertex size). Offsets and stride follow from them (c = 4 bytes for C4UB, f = 4).
INTERLEAVED = {
    C.GL_V2F: (0, None, False, 2),
    C.GL_V3F: (0, None, False, 3),
    C.GL_C4UB_V2F: (0, (4, C.GL_UNSIGNED_BYTE), False, 2),
    C.GL_C4UB_V3F: (0, (4, C.GL_UNSIGNED_BYTE), False, 3),
    C.GL_C3F_V3F: (0, (3, C.GL_FLOAT), False, 3),
    C.GL_N3F_V3F: (0, None, True, 3),
    C.GL_C4F_N3F_V3F: (0, (4, C.GL_FLOAT), True, 3),
    C.GL_T2F_V3F: (2, None, False, 3),
    C.GL_T4F_V4F: (4, None, False, 4),
    C.GL_T2F_C4UB_V3F: (2, (4, C.GL_UNSIGNED_BYTE), False, 3),
    C.GL_T2F_C3F_V3F: (2, (3, C.GL_FLOAT), False, 3),
    C.GL_T2F_N3F_V3F: (2, None, True, 3),
    C.GL_T2F_C4F_N3F_V3F: (2, (4, C.GL_FLOAT), True, 3),
    C.GL_T4F_C4F_N3F_V4F: (4, (4, C.GL_FLOAT), True, 4),
}


def interleaved_layout(fmt: int) -> tuple[dict[int, tuple[int, int, int]], int]:
    """{array: (size, type, byte offset)} and the stride s of an interleaved format."""
    st, color, normal, sv = INTERLEAVED[fmt]
    f = 4
    layout: dict[int, tuple[int, int, int]] = {}
    off = 0
    if st:
        layout[C.GL_TEXTURE_COORD_ARRAY] = (st, C.GL_FLOAT, off)
        off += st * f
    if color is not None:
        layout[C.GL_COLOR_ARRAY] = (color[0], color[1], off)
        off += 4 if color[1] == C.GL_UNSIGNED_BYTE else color[0] * f
    if normal:
        layout[C.GL_NORMAL_ARRAY] = (3, C.GL_FLOAT, off)
        off += 3 * f
    layout[C.GL_VERTEX_ARRAY] = (sv, C.GL_FLOAT, off)
    return layout, off + sv * f


# The client states glInterleavedArrays sets: Mesa 22.3.6 disables the edge flag and
# index arrays but leaves the fog coordinate and secondary colour arrays as they were
# (GL 2.1's pseudo-code disables those too; measured, phong follows Mesa).
_INTERLEAVED_CLIENT = (C.GL_TEXTURE_COORD_ARRAY, C.GL_COLOR_ARRAY, C.GL_NORMAL_ARRAY,
                       C.GL_VERTEX_ARRAY, C.GL_EDGE_FLAG_ARRAY, C.GL_INDEX_ARRAY)


def glInterleavedArrays(ctx, format, stride, pointer):
    """Set and enable the arrays of one of the 14 formats (GL 2.1 §2.8, Table 2.5).

    The arrays the format lacks, and the edge flag and index arrays, are disabled
    (as Mesa does; see _INTERLEAVED_CLIENT). ``stride`` 0 means the format's own stride.
    """
    fmt = _enum(format, INTERLEAVED)
    stride = int(stride)
    if stride < 0:
        raise Fail(GL_INVALID_VALUE)
    layout, s = interleaved_layout(fmt)
    stride = stride or s
    bound = _buffers.state(ctx).bound(C.GL_ARRAY_BUFFER) is not None
    base = _buffers.offset_of(pointer)
    raw = None if base is not None else _buffers.as_bytes(pointer, "glInterleavedArrays")
    if bound and base is None:
        _buffers.pointer_source(ctx, pointer, np.uint8, "glInterleavedArrays")  # raises
    sources = {}
    for kind, (_size, type_, off) in layout.items():
        dtype = np.dtype(cv.DTYPES[type_])
        if raw is not None:   # client memory: a view from the component's first byte
            part = raw[off:]
            sources[kind] = part[: (part.size // dtype.itemsize) * dtype.itemsize].view(dtype)
        else:                 # a buffer offset (or a client address, refused at draw time)
            sources[kind] = _buffers.pointer_source(
                ctx, ctypes.c_void_p(base + off) if bound else pointer, dtype,
                "glInterleavedArrays")
    for kind in _INTERLEAVED_CLIENT:
        ctx.client_caps[kind] = kind in layout
    for kind, (size, type_, _off) in layout.items():
        ctx.arrays[kind] = (size, type_, stride, sources[kind])


def glGetPointerv(ctx, pname):
    """The array pointer (a buffer offset, or the client array's address) as np.uint64."""
    kinds = {C.GL_VERTEX_ARRAY_POINTER: C.GL_VERTEX_ARRAY,
             C.GL_NORMAL_ARRAY_POINTER: C.GL_NORMAL_ARRAY,
             C.GL_COLOR_ARRAY_POINTER: C.GL_COLOR_ARRAY,
             C.GL_INDEX_ARRAY_POINTER: C.GL_INDEX_ARRAY,
             C.GL_TEXTURE_COORD_ARRAY_POINTER: C.GL_TEXTURE_COORD_ARRAY,
             C.GL_EDGE_FLAG_ARRAY_POINTER: C.GL_EDGE_FLAG_ARRAY,
             C.GL_SECONDARY_COLOR_ARRAY_POINTER: C.GL_SECONDARY_COLOR_ARRAY,
             C.GL_FOG_COORD_ARRAY_POINTER: C.GL_FOG_COORD_ARRAY}
    kind = kinds[_enum(pname, kinds)]
    entry = ctx.arrays.get(kind)
    return np.uint64(0 if entry is None else _buffers.pointer_value(entry[3]))


# ---------------------------------------------------------------------------
# Client attribute stack (GL 2.1 §6.1.20): vertex-array and pixel-store groups.


def glPushClientAttrib(ctx, mask):
    st = state(ctx)
    if len(st.client_stack) >= MAX_CLIENT_ATTRIB_STACK_DEPTH:
        raise Fail(GL_STACK_OVERFLOW)
    mask = int(mask)
    bst = _buffers.state(ctx)
    saved: dict = {}
    if mask & C.GL_CLIENT_VERTEX_ARRAY_BIT:
        saved["client_caps"] = dict(ctx.client_caps)
        saved["arrays"] = dict(ctx.arrays)
        saved["bindings"] = {t: bst.bindings[t] for t in (C.GL_ARRAY_BUFFER,
                                                          C.GL_ELEMENT_ARRAY_BUFFER)}
        from phong.gl import _multitex

        saved["texture_units"] = _multitex.save_client(ctx)
    if mask & C.GL_CLIENT_PIXEL_STORE_BIT:
        saved["pixelstore"] = {k: v for k, v in ctx.misc.items()
                               if isinstance(k, tuple) and k and k[0] == "pixelstore"}
        saved["pixel_bindings"] = {t: bst.bindings[t] for t in (C.GL_PIXEL_PACK_BUFFER,
                                                                C.GL_PIXEL_UNPACK_BUFFER)}
    st.client_stack.append(saved)


def glPopClientAttrib(ctx):
    st = state(ctx)
    if not st.client_stack:
        raise Fail(GL_STACK_UNDERFLOW)
    saved = st.client_stack.pop()
    bst = _buffers.state(ctx)
    if "client_caps" in saved:
        ctx.client_caps.clear()
        ctx.client_caps.update(saved["client_caps"])
        ctx.arrays.clear()
        ctx.arrays.update(saved["arrays"])
        from phong.gl import _multitex

        _multitex.restore_client(ctx, saved["texture_units"])
    if "pixelstore" in saved:
        for k in [k for k in ctx.misc if isinstance(k, tuple) and k and k[0] == "pixelstore"]:
            del ctx.misc[k]
        ctx.misc.update(saved["pixelstore"])
    for key in ("bindings", "pixel_bindings"):
        for t, name in saved.get(key, {}).items():
            # a buffer deleted meanwhile is not brought back
            bst.bindings[t] = name if name in bst.objects else 0


# ---------------------------------------------------------------------------
# Queries (GL.py's glGet* table falls back here).


def _array_query(ctx, kind: int, field: int):
    entry = ctx.arrays.get(kind)
    if field == 2:
        return [0 if entry is None else entry[2]], "int"
    if field == 3:
        return [0 if entry is None else _buffers.array_binding(entry[3])], "int"
    d = _DEFAULTS[kind]
    value = d[field] if entry is None else entry[field]
    return [value], ("int" if field == 0 else "enum")


_ARRAY_QUERIES = {
    C.GL_TEXTURE_COORD_ARRAY_SIZE: (C.GL_TEXTURE_COORD_ARRAY, 0),
    C.GL_TEXTURE_COORD_ARRAY_TYPE: (C.GL_TEXTURE_COORD_ARRAY, 1),
    C.GL_TEXTURE_COORD_ARRAY_STRIDE: (C.GL_TEXTURE_COORD_ARRAY, 2),
    C.GL_SECONDARY_COLOR_ARRAY_SIZE: (C.GL_SECONDARY_COLOR_ARRAY, 0),
    C.GL_SECONDARY_COLOR_ARRAY_TYPE: (C.GL_SECONDARY_COLOR_ARRAY, 1),
    C.GL_SECONDARY_COLOR_ARRAY_STRIDE: (C.GL_SECONDARY_COLOR_ARRAY, 2),
    C.GL_FOG_COORD_ARRAY_TYPE: (C.GL_FOG_COORD_ARRAY, 1),
    C.GL_FOG_COORD_ARRAY_STRIDE: (C.GL_FOG_COORD_ARRAY, 2),
    C.GL_EDGE_FLAG_ARRAY_STRIDE: (C.GL_EDGE_FLAG_ARRAY, 2),
    C.GL_VERTEX_ARRAY_BUFFER_BINDING: (C.GL_VERTEX_ARRAY, 3),
    C.GL_NORMAL_ARRAY_BUFFER_BINDING: (C.GL_NORMAL_ARRAY, 3),
    C.GL_COLOR_ARRAY_BUFFER_BINDING: (C.GL_COLOR_ARRAY, 3),
    C.GL_INDEX_ARRAY_BUFFER_BINDING: (C.GL_INDEX_ARRAY, 3),
    C.GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING: (C.GL_TEXTURE_COORD_ARRAY, 3),
    C.GL_EDGE_FLAG_ARRAY_BUFFER_BINDING: (C.GL_EDGE_FLAG_ARRAY, 3),
    C.GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING: (C.GL_SECONDARY_COLOR_ARRAY, 3),
    C.GL_FOG_COORD_ARRAY_BUFFER_BINDING: (C.GL_FOG_COORD_ARRAY, 3),
}


def state_value(ctx, pname: int):
    """(values, kind) for the vertex-input state phong.gl's glGet* table lacks, or None."""
    st = state(ctx)
    if pname == C.GL_CURRENT_TEXTURE_COORDS:
        from phong.gl import _multitex

        return st.unit_texcoord(_multitex.active(ctx)).copy(), "float"
    if pname == C.GL_CURRENT_SECONDARY_COLOR:
        return st.secondary.copy(), "color"
    if pname == C.GL_CURRENT_FOG_COORD:
        return np.array([st.fog_coord], dtype=_F32), "float"
    if pname == C.GL_EDGE_FLAG:
        return [st.edge_flag], "bool"
    if pname == C.GL_CLIENT_ATTRIB_STACK_DEPTH:
        return [len(st.client_stack)], "int"
    if pname == C.GL_MAX_CLIENT_ATTRIB_STACK_DEPTH:
        return [MAX_CLIENT_ATTRIB_STACK_DEPTH], "int"
    if pname in (C.GL_MAX_ELEMENTS_VERTICES, C.GL_MAX_ELEMENTS_INDICES):
        return [MAX_ELEMENTS], "int"
    q = _ARRAY_QUERIES.get(pname)
    if q is not None:
        return _array_query(ctx, *q)
    return None


# ---------------------------------------------------------------------------
# Installation into GL.py's namespace.


def install(ns: dict) -> None:
    """Wrap this module's entry points with GL.py's ``_command`` and add them to ``ns``.

    Uses GL.py's draw helpers (``_gather``, ``_draw_index``, ``_elements_index``,
    ``_draw_arrays_index``, ``_draw_gathered``, ``_rect``).
    """
    command = ns["_command"]

    def add(impl, begin_ok=False, compiled=True, record=None, name=None):
        if name is not None:
            impl.__name__ = name
        ns[impl.__name__] = command(begin_ok=begin_ok, compiled=compiled, record=record)(impl)

    # Current values: legal between glBegin and glEnd, compiled into lists.
    for n in (1, 2, 3, 4):
        for t in ("d", "f", "i", "s"):
            for v in ("", "v"):
                add(_texcoord_impl(f"glTexCoord{n}{t}{v}", n, v == "v"), begin_ok=True)
                add(_multi_texcoord_impl(f"glMultiTexCoord{n}{t}{v}", n, v == "v"),
                    begin_ok=True)
    for t in _COLOR_MAPS:
        for v in ("", "v"):
            add(_secondary_impl(f"glSecondaryColor3{t}{v}", t, v == "v"), begin_ok=True)
    for t in ("d", "f"):
        for v in ("", "v"):
            add(_fog_impl(f"glFogCoord{t}{v}", v == "v"), begin_ok=True)
    add(glEdgeFlag, begin_ok=True)
    add(glEdgeFlagv, begin_ok=True)

    def glTexCoord(*args):
        """PyOpenGL's dispatcher on the number of values (1 to 4), as doubles."""
        if len(args) == 1 and not isinstance(args[0], (int, float, np.number)):
            args = tuple(cv.as_array(args[0], np.float64))
        return ns[f"glTexCoord{len(args)}d"](*args)

    ns["glTexCoord"] = glTexCoord

    # Array pointers: client state (not compiled), legal between glBegin and glEnd.
    for impl in (glTexCoordPointer, glSecondaryColorPointer, glFogCoordPointer,
                 glEdgeFlagPointer, glInterleavedArrays):
        add(impl, begin_ok=impl is not glInterleavedArrays, compiled=False)
    for t, gt in (("b", C.GL_BYTE), ("d", C.GL_DOUBLE), ("f", C.GL_FLOAT), ("i", C.GL_INT),
                  ("s", C.GL_SHORT)):
        if gt != C.GL_BYTE:
            add(_typed_pointer(f"glTexCoordPointer{t}", C.GL_TEXTURE_COORD_ARRAY, gt, 2),
                begin_ok=True, compiled=False)
    add(_typed_pointer("glEdgeFlagPointerb", C.GL_EDGE_FLAG_ARRAY, C.GL_UNSIGNED_BYTE, 1),
        begin_ok=True, compiled=False)
    add(glGetPointerv, compiled=False)
    add(glPushClientAttrib, compiled=False)
    add(glPopClientAttrib, compiled=False)

    # Drawing: glDrawRangeElements, glMultiDrawArrays, glMultiDrawElements.
    elements_index = ns["_elements_index"]
    arrays_index = ns["_draw_arrays_index"]
    draw_index, gather, draw_gathered = ns["_draw_index"], ns["_gather"], ns["_draw_gathered"]
    edge_flags = ns["_edge_flags"]

    def _range_index(ctx, mode, start, end, count, type, indices):
        if int(end) < int(start):
            raise Fail(GL_INVALID_VALUE)
        return elements_index(ctx, mode, count, type, indices)

    def glDrawRangeElements(ctx, mode, start, end, count, type, indices):
        """glDrawElements with the promise start <= index <= end (a hint; GL 2.1 §2.8)."""
        draw_index(ctx, *_range_index(ctx, mode, start, end, count, type, indices),
                   indexed=True)

    def _record_one(index_fn, indexed):
        def record(ctx, *args):
            mode, index = index_fn(ctx, *args)
            g = gather(ctx, index)
            return None if g is None else (draw_gathered, False,
                                           (mode, *g, indexed, False,
                                            edge_flags(ctx, index)))
        return record

    add(glDrawRangeElements, record=_record_one(_range_index, True))

    def _multi_arrays(ctx, mode, first, count, drawcount):
        n = int(drawcount)
        if n < 0:
            raise Fail(GL_INVALID_VALUE)
        firsts = cv.as_array(first, np.float64).astype(np.int64)[:n]
        counts = cv.as_array(count, np.float64).astype(np.int64)[:n]
        if counts.size < n or firsts.size < n:
            raise ValueError(f"glMultiDrawArrays: drawcount {n} needs {n} firsts and counts; "
                             f"got {firsts.size} and {counts.size}")
        if (counts < 0).any():
            raise Fail(GL_INVALID_VALUE)
        return [arrays_index(ctx, mode, f, c) for f, c in zip(firsts, counts, strict=True)]

    def _multi_elements(ctx, mode, count, type, indices, drawcount):
        n = int(drawcount)
        if n < 0:
            raise Fail(GL_INVALID_VALUE)
        counts = cv.as_array(count, np.float64).astype(np.int64)[:n]
        if (counts < 0).any():
            raise Fail(GL_INVALID_VALUE)
        if counts.size < n:
            raise ValueError(f"glMultiDrawElements: drawcount {n} needs {n} counts; "
                             f"got {counts.size}")
        sources = _index_sources(ctx, indices, counts[:n], type)
        if len(sources) < n:
            raise ValueError(f"glMultiDrawElements: drawcount {n} needs {n} index "
                             f"pointers; got {len(sources)}")
        return [elements_index(ctx, mode, c, type, src)
                for c, src in zip(counts, sources[:n], strict=True)]

    def _draw_many(ctx, draws, indexed):
        for mode, index in draws:
            draw_index(ctx, mode, index, indexed=indexed)

    def glMultiDrawArrays(ctx, mode, first, count, drawcount):
        """Equivalent to drawcount glDrawArrays calls (GL 2.1 §2.8)."""
        _draw_many(ctx, _multi_arrays(ctx, mode, first, count, drawcount), False)

    def glMultiDrawElements(ctx, mode, count, type, indices, drawcount):
        """Equivalent to drawcount glDrawElements calls; ``indices``: one source per draw."""
        _draw_many(ctx, _multi_elements(ctx, mode, count, type, indices, drawcount), True)

    def _replay(ctx, gathered):
        for args in gathered:
            draw_gathered(ctx, *args)

    def _record_many(index_fn, indexed):
        def record(ctx, *args):
            gathered = []
            for mode, index in index_fn(ctx, *args):
                g = gather(ctx, index)
                if g is not None:
                    gathered.append((mode, *g, indexed))
            return (_replay, False, (gathered,)) if gathered else None
        return record

    add(glMultiDrawArrays, record=_record_many(_multi_arrays, False))
    add(glMultiDrawElements, record=_record_many(_multi_elements, True))

    # glRect*v(v1, v2).
    rect = ns["_rect"]

    def rect_v(name):
        def impl(ctx, v1, v2):
            a, b = cv.as_array(v1, np.float64), cv.as_array(v2, np.float64)
            if a.size < 2 or b.size < 2:
                raise ValueError(f"{name} needs two points of 2 values; got {a.size}, {b.size}")
            rect(ctx, a[0], a[1], b[0], b[1])
        impl.__name__ = name
        impl.__doc__ = f"{name}(v1, v2): glRect from two 2-value points."
        return impl

    for t in ("d", "f", "i", "s"):
        add(rect_v(f"glRect{t}v"))
