"""``OpenGL.arrays.vbo`` on phong.gl: PyOpenGL's VBO helper class, served by ``phong run``.

The API of PyOpenGL 3.1's ``OpenGL/arrays/vbo.py`` that programs use: ``VBO(data,
usage="GL_DYNAMIC_DRAW", target="GL_ARRAY_BUFFER", size=None)``; ``bind()`` creates
the buffer on first use and uploads the data (glBufferData, or glBufferSubData for
the slices assigned since, ``vbo[a:b] = values``); ``unbind()``; ``with vbo:``;
``vbo + offset`` (a :class:`VBOOffset`); ``len(vbo)`` (of the data; ``vbo.size``: bytes); ``int(vbo)`` (the
name); ``delete()``; ``set_array(data, size=None)``; attributes of the data array
pass through (``vbo.shape``, ``vbo.dtype``). A VBO or VBOOffset passed to a
gl*Pointer or glDrawElements stands for its byte offset (0 or the offset) into the
bound buffer, as PyOpenGL's VBO array handler passes it.
"""

from __future__ import annotations

import numpy as np

__all__ = ["VBO", "VBOOffset"]


def _gl():
    from phong.gl import GL

    return GL


def _constant(value):
    if isinstance(value, str):
        return getattr(_gl(), value)
    return int(value)


class VBO:
    """A buffer object holding ``data`` (a NumPy array or anything np.asarray takes)."""

    _ATTRS = ("data", "usage", "target", "buffers", "copied", "size", "_copy_segments")

    def __init__(self, data, usage="GL_DYNAMIC_DRAW", target="GL_ARRAY_BUFFER",
                 size=None) -> None:
        self.usage = _constant(usage)
        self.target = _constant(target)
        self.buffers: list[int] = []
        self._copy_segments: list[tuple[int, np.ndarray]] = []
        self.set_array(data, size)

    def set_array(self, data, size=None) -> None:
        """New data for the whole buffer (uploaded at the next bind)."""
        self.data = np.ascontiguousarray(data)
        self.copied = False
        self._copy_segments = []
        self.size = int(size) if size is not None else self.data.nbytes

    def __setitem__(self, index, value) -> None:
        """Update a slice of the data; uploaded with glBufferSubData at the next bind."""
        if not isinstance(index, slice) or index.step not in (None, 1):
            raise TypeError("VBO: only contiguous slices can be assigned (vbo[a:b] = data)")
        self.data[index] = value
        start, stop, _ = index.indices(len(self.data))
        if self.copied:
            seg = np.ascontiguousarray(self.data[start:stop])
            item = self.data[:1].nbytes if len(self.data) else 0
            self._copy_segments.append((start * item, seg))

    def __getattr__(self, key):
        if key in VBO._ATTRS or key.startswith("__"):
            raise AttributeError(key)
        return getattr(self.data, key)

    def __array__(self, dtype=None, copy=None):
        return self.data if dtype is None else self.data.astype(dtype)

    def __len__(self) -> int:
        return len(self.data)   # as PyOpenGL: the data's length (``size`` is in bytes)

    def __int__(self) -> int:
        if not self.buffers:
            self.create_buffers()
        return int(self.buffers[0])

    @property
    def __phong_offset__(self) -> int:
        return 0

    def create_buffers(self) -> list[int]:
        if not self.buffers:
            self.buffers = [int(_gl().glGenBuffers(1))]
        return self.buffers

    def copy_data(self) -> None:
        """Upload what changed: the whole array the first time, then the assigned slices."""
        GL = _gl()
        if not self.copied:
            GL.glBufferData(self.target, self.size, self.data, self.usage)
            self.copied = True
            self._copy_segments = []
        else:
            for offset, seg in self._copy_segments:
                GL.glBufferSubData(self.target, offset, seg.nbytes, seg)
            self._copy_segments = []

    def bind(self) -> None:
        self.create_buffers()
        _gl().glBindBuffer(self.target, self.buffers[0])
        self.copy_data()

    def unbind(self) -> None:
        _gl().glBindBuffer(self.target, 0)

    def delete(self) -> None:
        if self.buffers:
            _gl().glDeleteBuffers(len(self.buffers), self.buffers)
            self.buffers = []
            self.copied = False

    def __enter__(self):
        self.bind()
        return self

    def __exit__(self, *exc) -> bool:
        self.unbind()
        return False

    def __add__(self, other) -> VBOOffset:
        return VBOOffset(self, int(other))

    def __repr__(self) -> str:
        return f"<VBO buffer={self.buffers[0] if self.buffers else None} size={self.size}>"


class VBOOffset:
    """``vbo + offset``: the VBO at a byte offset (for gl*Pointer / glDrawElements)."""

    def __init__(self, vbo: VBO, offset: int) -> None:
        self.vbo, self.offset = vbo, int(offset)

    def __getattr__(self, key):
        if key in ("vbo", "offset") or key.startswith("__"):
            raise AttributeError(key)
        return getattr(self.vbo, key)

    def __array__(self, dtype=None, copy=None):
        return self.vbo.__array__(dtype)

    @property
    def __phong_offset__(self) -> int:
        return self.offset

    def __add__(self, other) -> VBOOffset:
        return VBOOffset(self.vbo, self.offset + int(other))
