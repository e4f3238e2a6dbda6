"""Buffer objects (GL 2.1 §2.9): glGenBuffers … glGetBufferParameteriv, and the offsets
that gl*Pointer and glDrawElements take while a buffer is bound.

A buffer's data store is a NumPy ``uint8`` array (so glMapBuffer can hand out its
address, as PyOpenGL returns a mapped pointer: an ``int``). A gl*Pointer call made
while GL_ARRAY_BUFFER is bound records a :class:`BufferRef` — the buffer *object*
and the byte offset — so that glBufferData / glBufferSubData after the pointer call
are seen at draw time, as GL requires; :func:`resolve` turns it into a NumPy array
of the array's type before anything reaches the context. glDrawElements reads its
indices from GL_ELEMENT_ARRAY_BUFFER the same way (:func:`element_indices`).

Offsets are given the way PyOpenGL passes them: ``None`` (0), an ``int`` or a
``ctypes.c_void_p``. Errors (measured on Mesa 22.3.6 through PyOpenGL, ERROR_CHECKING
off, glGetError after each call):

- glBindBuffer with a target other than the four of GL 2.1: GL_INVALID_ENUM; a name
  never generated is created (compatibility profile); not compiled into lists.
- glBufferData / glBufferSubData / glGetBufferSubData / glMapBuffer / glUnmapBuffer /
  glGetBufferParameteriv with buffer 0 bound: GL_INVALID_OPERATION; a bad usage,
  access or target: GL_INVALID_ENUM; negative size or offset, or a range past the
  end: GL_INVALID_VALUE; glBufferSubData, glGetBufferSubData and a second
  glMapBuffer on a mapped buffer, glUnmapBuffer of one not mapped:
  GL_INVALID_OPERATION (glUnmapBuffer then returns 0).
- glGenBuffers / glDeleteBuffers with n < 0: GL_INVALID_VALUE. Names are allocated
  above the largest name ever used (Mesa reuses none); a generated name is not a
  buffer (glIsBuffer 0) until first bound.
"""

from __future__ import annotations

import ctypes

import numpy as np

from phong.gl import _constants as C
from phong.gl._errors import GL_INVALID_OPERATION, GL_INVALID_VALUE, Fail, enum_arg

TARGETS = (C.GL_ARRAY_BUFFER, C.GL_ELEMENT_ARRAY_BUFFER, C.GL_PIXEL_PACK_BUFFER,
           C.GL_PIXEL_UNPACK_BUFFER)
BINDING_QUERIES = {C.GL_ARRAY_BUFFER_BINDING: C.GL_ARRAY_BUFFER,
                   C.GL_ELEMENT_ARRAY_BUFFER_BINDING: C.GL_ELEMENT_ARRAY_BUFFER,
                   C.GL_PIXEL_PACK_BUFFER_BINDING: C.GL_PIXEL_PACK_BUFFER,
                   C.GL_PIXEL_UNPACK_BUFFER_BINDING: C.GL_PIXEL_UNPACK_BUFFER}
USAGES = (C.GL_STREAM_DRAW, C.GL_STREAM_READ, C.GL_STREAM_COPY, C.GL_STATIC_DRAW,
          C.GL_STATIC_READ, C.GL_STATIC_COPY, C.GL_DYNAMIC_DRAW, C.GL_DYNAMIC_READ,
          C.GL_DYNAMIC_COPY)
ACCESS = (C.GL_READ_ONLY, C.GL_WRITE_ONLY, C.GL_READ_WRITE)


class BufferObject:
    """One buffer object: its data store and GL 2.1 Table 6.9 state."""

    __slots__ = ("name", "data", "usage", "access", "mapped", "deleted", "version")

    def __init__(self, name: int) -> None:
        self.name = name
        self.data = np.zeros(0, dtype=np.uint8)
        self.usage = C.GL_STATIC_DRAW
        self.access = C.GL_READ_WRITE
        self.mapped = False
        self.deleted = False
        self.version = 0   # bumped by every write to the data store (phong.gl._fastdraw)


class BufferRef:
    """A gl*Pointer (or glDrawElements) source: ``offset`` bytes into buffer ``obj``."""

    __slots__ = ("obj", "offset", "dtype")

    def __init__(self, obj: BufferObject, offset: int, dtype) -> None:
        self.obj, self.offset, self.dtype = obj, int(offset), np.dtype(dtype)

    def __repr__(self) -> str:
        return f"BufferRef(buffer={self.obj.name}, offset={self.offset}, dtype={self.dtype})"


class ClientAddress:
    """A pointer given as an address (None, int, c_void_p) with no buffer bound."""

    __slots__ = ("address",)

    def __init__(self, address: int) -> None:
        self.address = int(address)


class BufferState:
    """A context's buffer objects and bindings."""

    def __init__(self) -> None:
        self.objects: dict[int, BufferObject | None] = {}   # None: generated, never bound
        self.max_name = 0
        self.bindings: dict[int, int] = dict.fromkeys(TARGETS, 0)

    def bound(self, target: int) -> BufferObject | None:
        name = self.bindings[target]
        return self.objects.get(name) if name else None


def state(ctx) -> BufferState:
    """The context's :class:`BufferState` (made on first use)."""
    st = getattr(ctx, "_buffer_state", None)
    if st is None:
        st = ctx._buffer_state = BufferState()
    return st


_enum = enum_arg  # phong.gl._errors


def _target_buffer(ctx, target) -> BufferObject:
    """The buffer bound to ``target``: GL_INVALID_ENUM for a bad target, GL_INVALID_OPERATION for 0."""
    t = _enum(target, TARGETS)
    obj = state(ctx).bound(t)
    if obj is None:
        raise Fail(GL_INVALID_OPERATION)
    return obj


def offset_of(pointer) -> int | None:
    """The integer a pointer argument stands for as PyOpenGL passes it, or None if it is data."""
    if pointer is None:
        return 0
    if isinstance(pointer, ctypes.c_void_p):
        return int(pointer.value or 0)
    if isinstance(pointer, (int, np.integer)) and not isinstance(pointer, bool):
        return int(pointer)
    off = getattr(pointer, "__phong_offset__", None)   # OpenGL.arrays.vbo VBO / VBOOffset
    if off is not None:
        return int(off() if callable(off) else off)
    return None


def as_bytes(data, what: str) -> np.ndarray:
    """Array data as PyOpenGL's ArrayDatatype.asArray accepts it, as a flat uint8 array."""
    if isinstance(data, np.ndarray):
        return np.ascontiguousarray(data).reshape(-1).view(np.uint8)
    if isinstance(data, ctypes.Array):
        return np.frombuffer(bytes(memoryview(data).cast("B")), dtype=np.uint8)
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.frombuffer(bytes(data), dtype=np.uint8)
    if isinstance(data, (list, tuple)):
        raise TypeError(f"{what}: data must be a NumPy array, bytes or a ctypes array "
                        f"(as PyOpenGL, which infers no type for a {type(data).__name__}); "
                        f"got {type(data).__name__}")
    try:
        return np.frombuffer(memoryview(data).cast("B"), dtype=np.uint8).copy()
    except TypeError:
        raise TypeError(f"{what}: data must be a NumPy array, bytes or a ctypes array; "
                        f"got {type(data).__name__}") from None


# ---------------------------------------------------------------------------
# Resolution at draw time (what the arrays code calls).


def pointer_source(ctx, pointer, dtype, what: str):
    """What a gl*Pointer records: a BufferRef while GL_ARRAY_BUFFER is bound, else the data.

    With a buffer bound the pointer is a byte offset (None, int, c_void_p); with none
    bound, None / int / c_void_p are client addresses (:class:`ClientAddress`, refused
    at draw time) and anything else is the client array itself.
    """
    st = state(ctx)
    obj = st.bound(C.GL_ARRAY_BUFFER)
    off = offset_of(pointer)
    if obj is not None:
        if off is None:
            raise ValueError(
                f"{what}: buffer {obj.name} is bound to GL_ARRAY_BUFFER, so the pointer is a "
                f"byte offset into it (None, an int or ctypes.c_void_p); got "
                f"{type(pointer).__name__} (unbind the buffer to pass client data)")
        if off < 0:
            raise ValueError(f"{what}: the buffer offset must be >= 0; got {off}")
        return BufferRef(obj, off, dtype)
    if off is not None:
        return ClientAddress(off)
    return None


def array_binding(data) -> int:
    """The buffer name a recorded array source refers to (GL_*_ARRAY_BUFFER_BINDING)."""
    return data.obj.name if isinstance(data, BufferRef) and not data.obj.deleted else 0


def pointer_value(data) -> int:
    """glGetPointerv: the offset into a buffer, or the client array's address."""
    if isinstance(data, BufferRef):
        return data.offset
    if isinstance(data, ClientAddress):
        return data.address
    if isinstance(data, np.ndarray):
        return int(data.ctypes.data)
    return 0


def resolve(data, what: str = "array"):
    """A recorded array source as a flat NumPy array of its type (no copy for a buffer)."""
    if isinstance(data, BufferRef):
        obj = data.obj
        if obj.deleted:
            raise ValueError(f"{what}: buffer {obj.name} it points into was deleted")
        raw = obj.data[data.offset:] if data.offset <= obj.data.size else obj.data[:0]
        n = raw.size // data.dtype.itemsize
        return raw[: n * data.dtype.itemsize].view(data.dtype)
    if isinstance(data, ClientAddress):
        raise ValueError(
            f"{what}: the pointer is address {data.address} and no GL_ARRAY_BUFFER was bound "
            "when it was set (bind a buffer to use an offset, or pass a NumPy array)")
    return data


def element_indices(ctx, indices, dtype, count: int) -> np.ndarray | None:
    """glDrawElements' indices from GL_ELEMENT_ARRAY_BUFFER when one is bound, else None."""
    obj = state(ctx).bound(C.GL_ELEMENT_ARRAY_BUFFER)
    off = offset_of(indices)
    if obj is None:
        if off is not None and count > 0:
            raise ValueError(
                f"glDrawElements: indices is address {off} and no GL_ELEMENT_ARRAY_BUFFER is "
                "bound (bind one to use an offset, or pass the indices as an array)")
        return None
    if off is None:
        raise ValueError(
            f"glDrawElements: buffer {obj.name} is bound to GL_ELEMENT_ARRAY_BUFFER, so "
            "indices is a byte offset into it (None, an int or ctypes.c_void_p); got "
            f"{type(indices).__name__}")
    dt = np.dtype(dtype)
    end = off + count * dt.itemsize
    if off < 0 or end > obj.data.size:
        raise ValueError(
            f"glDrawElements: {count} indices of {dt.itemsize} bytes at offset {off} run past "
            f"the {obj.data.size} bytes of element buffer {obj.name}")
    return obj.data[off:end].view(dt)


# ---------------------------------------------------------------------------
# Entry points: impl(ctx, ...) registered by GL.py (COMMANDS).


def _on_error(value):
    """A failing call still returns what PyOpenGL returns then (0 for glUnmapBuffer, ...)."""
    def deco(impl):
        def wrapped(ctx, *args):
            try:
                return impl(ctx, *args)
            except Fail as e:
                ctx.set_error(e.code)
                return value() if callable(value) else value
        wrapped.__name__, wrapped.__doc__ = impl.__name__, impl.__doc__
        return wrapped
    return deco


def glGenBuffers(ctx, n, buffers=None):
    """``n`` unused names; one name as a NumPy uint32 scalar, several as an array (PyOpenGL)."""
    n = int(n)
    if n < 0:
        raise Fail(GL_INVALID_VALUE)
    st = state(ctx)
    names = np.arange(st.max_name + 1, st.max_name + 1 + n, dtype=np.uint32)
    for k in names:
        st.objects[int(k)] = None
    st.max_name += n
    if buffers is not None:
        np.asarray(buffers).reshape(-1)[:n] = names
    return names[0] if n == 1 else names


def glBindBuffer(ctx, target, buffer):
    t = _enum(target, TARGETS)
    name = int(buffer)
    st = state(ctx)
    if name and st.objects.get(name) is None:
        st.objects[name] = BufferObject(name)   # first bind creates it
        st.max_name = max(st.max_name, name)
    st.bindings[t] = name


def _names(n, buffers) -> list[int]:
    n = int(n)
    if n < 0:
        raise Fail(GL_INVALID_VALUE)
    if buffers is None:
        return []
    a = np.asarray(buffers if not isinstance(buffers, ctypes.Array)
                   else np.ctypeslib.as_array(buffers)).reshape(-1)
    return [int(x) for x in a[:n]]


def glDeleteBuffers(ctx, n, buffers=None):
    """Delete; a bound buffer's bindings revert to 0 (GL 2.1 §2.9), names 0 and unknown ignored."""
    st = state(ctx)
    for name in _names(n, buffers):
        if name == 0 or name not in st.objects:
            continue
        obj = st.objects.pop(name)
        if obj is not None:
            obj.deleted, obj.mapped = True, False
        for t, b in st.bindings.items():
            if b == name:
                st.bindings[t] = 0


@_on_error(0)
def glIsBuffer(ctx, buffer):
    """1 for the name of a buffer object (bound at least once), else 0."""
    return int(state(ctx).objects.get(int(buffer)) is not None)


def glBufferData(ctx, target, size, data=None, usage=None):
    """(target, size, data, usage) or PyOpenGL's (target, data, usage); data None: zeros."""
    if usage is None:
        size, data, usage = None, size, data
    obj = _target_buffer(ctx, target)
    usage = _enum(usage, USAGES)
    raw = None if data is None else as_bytes(data, "glBufferData")
    if size is None:
        size = 0 if raw is None else raw.size
    size = int(size)
    if size < 0:
        raise Fail(GL_INVALID_VALUE)
    if raw is not None and raw.size < size:
        raise ValueError(f"glBufferData: size {size} is more than the {raw.size} bytes of data")
    store = np.zeros(size, dtype=np.uint8)
    if raw is not None:
        store[:] = raw[:size]
    obj.data, obj.usage, obj.mapped, obj.access = store, usage, False, C.GL_READ_WRITE
    obj.version += 1


def _sub_args(size, data):
    """PyOpenGL's glBufferSubData argument forms: (offset, data) or (offset, size, data)."""
    if data is None:
        if size is None:
            raise TypeError("glBufferSubData needs data or size")
        if not isinstance(size, (int, np.integer)):
            return None, size
    return (None if size is None else int(size)), data


def glBufferSubData(ctx, target, offset, size=None, data=None):
    size, data = _sub_args(size, data)
    obj = _target_buffer(ctx, target)
    raw = as_bytes(data, "glBufferSubData") if data is not None else None
    if size is None:
        size = raw.size
    offset = int(offset)
    if offset < 0 or size < 0 or offset + size > obj.data.size:
        raise Fail(GL_INVALID_VALUE)
    if obj.mapped:
        raise Fail(GL_INVALID_OPERATION)
    if raw is None or raw.size < size:
        raise ValueError(f"glBufferSubData: size {size} is more than the "
                         f"{0 if raw is None else raw.size} bytes of data")
    obj.data[offset:offset + size] = raw[:size]
    obj.version += 1


def glGetBufferSubData(ctx, target, offset, size, data=None):
    """The bytes [offset, offset + size) as a uint8 array (or written into ``data``)."""
    obj = _target_buffer(ctx, target)
    offset, size = int(offset), int(size)
    if offset < 0 or size < 0 or offset + size > obj.data.size:
        raise Fail(GL_INVALID_VALUE)
    if obj.mapped:
        raise Fail(GL_INVALID_OPERATION)
    out = obj.data[offset:offset + size].copy()
    if data is not None:
        target_arr = np.asarray(data) if not isinstance(data, ctypes.Array) else \
            np.ctypeslib.as_array(data)
        target_arr.reshape(-1).view(np.uint8)[:size] = out
        return data
    return out


def glMapBuffer(ctx, target, access):
    """The data store's address (an int, as PyOpenGL returns the mapped pointer)."""
    obj = _target_buffer(ctx, target)
    access = _enum(access, ACCESS)
    if obj.mapped:
        raise Fail(GL_INVALID_OPERATION)
    obj.mapped, obj.access = True, access
    obj.version += 1
    return int(obj.data.ctypes.data)


@_on_error(0)
def glUnmapBuffer(ctx, target):
    """1 (GL_TRUE); GL_INVALID_OPERATION and 0 when the buffer is not mapped."""
    obj = _target_buffer(ctx, target)
    if not obj.mapped:
        raise Fail(GL_INVALID_OPERATION)
    obj.mapped = False
    obj.version += 1
    return 1


_BUFFER_PARAMS = (C.GL_BUFFER_SIZE, C.GL_BUFFER_USAGE, C.GL_BUFFER_ACCESS, C.GL_BUFFER_MAPPED)


@_on_error(lambda: np.int32(0))
def glGetBufferParameteriv(ctx, target, pname, params=None):
    """GL_BUFFER_SIZE, _USAGE, _ACCESS, _MAPPED as a NumPy int32 scalar (PyOpenGL)."""
    obj = _target_buffer(ctx, target)
    pname = _enum(pname, _BUFFER_PARAMS)
    value = {C.GL_BUFFER_SIZE: obj.data.size, C.GL_BUFFER_USAGE: obj.usage,
             C.GL_BUFFER_ACCESS: obj.access, C.GL_BUFFER_MAPPED: int(obj.mapped)}[pname]
    return np.int32(value)


def glGetBufferPointerv(ctx, target, pname, params=None):
    """GL_BUFFER_MAP_POINTER: the mapped address (an int), 0 when not mapped."""
    obj = _target_buffer(ctx, target)
    _enum(pname, (C.GL_BUFFER_MAP_POINTER,))
    return int(obj.data.ctypes.data) if obj.mapped else 0


def state_value(ctx, pname: int):
    """glGet* values of the buffer state, as GL.py's query table gives them, or None."""
    if pname in BINDING_QUERIES:
        return [state(ctx).bindings[BINDING_QUERIES[pname]]], "int"
    return None


# name, impl, legal between glBegin/glEnd, compiled into display lists
COMMANDS = [(f.__name__, f, False, False) for f in (
    glGenBuffers, glBindBuffer, glDeleteBuffers, glIsBuffer, glBufferData, glBufferSubData,
    glGetBufferSubData, glMapBuffer, glUnmapBuffer, glGetBufferParameteriv,
    glGetBufferPointerv)]
