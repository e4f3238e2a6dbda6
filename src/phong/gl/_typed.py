"""PyOpenGL's typed conveniences (``OpenGL/GL/images.py``, ``GL_1_2_images.py``,
``pointers.py``, ``exceptional.py``), behaving as PyOpenGL 4.0 defines them:

- ``glTexImage{1,2,3}D<t>(target, level, internalformat, border, format, pixels)``,
  ``glTexSubImage{1,2,3}D<t>(target, level, offsets..., format, pixels)`` and
  ``glDrawPixels<t>(format, pixels)`` for t in b f i s ub ui us: the pixels are converted
  to the suffix's type (numpy ``astype``, as PyOpenGL's ``asArray``), the type argument is
  that type and width, height, depth are the array's ``shape[0]``, ``shape[1]``,
  ``shape[2]`` (PyOpenGL's ``dimensions``: a (rows, columns, n) image gives width = rows).
  First PyOpenGL sets GL_PACK_SWAP_BYTES and GL_PACK_LSB_FIRST to 0 and the pack state of
  the image's rank (``RANK_PACKINGS``: rank = dimensions + 1).
- ``glGetTexImage<t>(target, level, format, type=<t's type>, array=None, outputType=bytes)``
  for t in b d f i s ub ui us (GL_DOUBLE is no glGetTexImage type: GL_INVALID_ENUM).
- ``glTexParameter(target, pname, parameter)``: glTexParameterf for a float, i for an int,
  fv for anything else (exceptional.py).
- ``glVertexPointerb`` / ``glTexCoordPointerb``: signed bytes widened to GL_INT (the
  arrays take no GL_BYTE), size from the array's last dimension.
"""

from __future__ import annotations

import numpy as np

from phong.gl import _constants as C

SUFFIXES = (("b", C.GL_BYTE), ("f", C.GL_FLOAT), ("i", C.GL_INT), ("s", C.GL_SHORT),
            ("ub", C.GL_UNSIGNED_BYTE), ("ui", C.GL_UNSIGNED_INT),
            ("us", C.GL_UNSIGNED_SHORT))
GET_SUFFIXES = (("b", C.GL_BYTE), ("d", C.GL_DOUBLE), ("f", C.GL_FLOAT), ("i", C.GL_INT),
                ("s", C.GL_SHORT), ("ub", C.GL_UNSIGNED_BYTE), ("ui", C.GL_UNSIGNED_INT),
                ("us", C.GL_UNSIGNED_SHORT))
DTYPES = {C.GL_BYTE: np.int8, C.GL_UNSIGNED_BYTE: np.uint8, C.GL_SHORT: np.int16,
          C.GL_UNSIGNED_SHORT: np.uint16, C.GL_INT: np.int32, C.GL_UNSIGNED_INT: np.uint32,
          C.GL_FLOAT: np.float32, C.GL_DOUBLE: np.float64}

# PyOpenGL's images.RANK_PACKINGS (OpenGL/GL/images.py), keyed as there: the glPixelStorei
# calls made before an image call of rank = its number of dimensions + 1.
RANK_PACKINGS = {
    1: ((C.GL_PACK_SKIP_PIXELS, 0), (C.GL_PACK_ALIGNMENT, 1)),
    2: ((C.GL_PACK_ROW_LENGTH, 0), (C.GL_PACK_SKIP_ROWS, 0), (C.GL_PACK_ALIGNMENT, 1)),
    3: ((C.GL_PACK_SKIP_IMAGES, 0), (C.GL_PACK_IMAGE_HEIGHT, 0), (C.GL_PACK_ALIGNMENT, 1)),
    4: ((C.GL_PACK_ALIGNMENT, 1),),
}


def _as_array(pixels, gltype: int) -> np.ndarray:
    """PyOpenGL's ``arrayType.asArray``: the pixels as an array of the suffix's type."""
    if isinstance(pixels, (bytes, bytearray, memoryview)):
        return np.frombuffer(pixels, DTYPES[gltype])
    a = np.ctypeslib.as_array(pixels) if hasattr(pixels, "_type_") else np.asarray(pixels)
    return a if a.dtype == DTYPES[gltype] else a.astype(DTYPES[gltype])


def _image(ns: dict, base: str, gltype: int, dims: int):
    """The typed form of ``base`` (``glTexImage2D`` ...): ``dims`` sizes from the array."""
    inner = ns[base]
    rank = dims + 1

    def store(pname, value):   # PyOpenGL ignores a GLError of these calls
        try:
            ns["glPixelStorei"](pname, value)
        except ns["GLError"]:
            pass

    def api(*args):
        *head, fmt, pixels = args
        a = _as_array(pixels, gltype)
        store(C.GL_PACK_SWAP_BYTES, 0)     # images.setupDefaultTransferMode
        store(C.GL_PACK_LSB_FIRST, 0)
        for pname, value in RANK_PACKINGS[rank]:   # images.rankPacking(rank)
            store(pname, value)
        sizes = [int(a.shape[i]) for i in range(dims)]
        if base.startswith("glTexImage"):   # (target, level, internalformat, border)
            target, level, internal, border = head
            return inner(target, level, internal, *sizes, border, fmt, gltype, a)
        return inner(*head, *sizes, fmt, gltype, a)

    return api


def _get_image(ns: dict, gltype: int):
    inner = ns["glGetTexImage"]

    def api(target, level, format, type=gltype, array=None, outputType=bytes):
        if array is None:
            return inner(target, level, format, type, outputType)
        data = inner(target, level, format, type, None)
        out = array if isinstance(array, np.ndarray) else np.asarray(array)
        flat = np.asarray(data).reshape(-1)
        out.reshape(-1)[:flat.size] = flat.astype(out.dtype)
        return array

    return api


def install(ns: dict) -> None:
    """Add the typed conveniences to GL.py's namespace ``ns`` (after the base functions)."""
    made = {}
    for s, t in SUFFIXES:
        made[f"glTexImage1D{s}"] = _image(ns, "glTexImage1D", t, 1)
        made[f"glTexImage2D{s}"] = _image(ns, "glTexImage2D", t, 2)
        made[f"glTexImage3D{s}"] = _image(ns, "glTexImage3D", t, 3)
        made[f"glTexSubImage1D{s}"] = _image(ns, "glTexSubImage1D", t, 1)
        made[f"glTexSubImage2D{s}"] = _image(ns, "glTexSubImage2D", t, 2)
        made[f"glTexSubImage3D{s}"] = _image(ns, "glTexSubImage3D", t, 3)
        made[f"glDrawPixels{s}"] = _image(ns, "glDrawPixels", t, 2)
    for s, t in GET_SUFFIXES:
        made[f"glGetTexImage{s}"] = _get_image(ns, t)
    for name, api in made.items():
        api.__name__ = api.__qualname__ = name
        api.__doc__ = f"PyOpenGL's typed {name} (phong.gl._typed)."
        ns[name] = api

    tex_f, tex_i, tex_fv = ns["glTexParameterf"], ns["glTexParameteri"], ns["glTexParameterfv"]

    def glTexParameter(target, pname, parameter):
        """glTexParameterf for a float, glTexParameteri for an int, else glTexParameterfv
        (PyOpenGL's exceptional.glTexParameter)."""
        if isinstance(parameter, float):
            return tex_f(target, pname, parameter)
        if isinstance(parameter, int):
            return tex_i(target, pname, parameter)
        return tex_fv(target, pname, np.asarray(parameter, np.float32))

    ns["glTexParameter"] = glTexParameter

    from phong.gl import _arrays

    ns["glVertexPointerb"] = ns["_typed_pointer"]("glVertexPointerb", C.GL_VERTEX_ARRAY,
                                                  C.GL_INT, 3)
    ns["glTexCoordPointerb"] = ns["_command"](begin_ok=True, compiled=False)(
        _arrays._typed_pointer("glTexCoordPointerb", C.GL_TEXTURE_COORD_ARRAY, C.GL_INT, 2))


# glGet* of the pixel storage modes (GL 2.1 Table 6.33) glPixelStore sets: the booleans
# as "bool", the rest as integers; GL's initial values.
_STORE_BOOL = (C.GL_PACK_SWAP_BYTES, C.GL_PACK_LSB_FIRST, C.GL_UNPACK_SWAP_BYTES,
               C.GL_UNPACK_LSB_FIRST)
_STORE_INT = {C.GL_PACK_ALIGNMENT: 4, C.GL_UNPACK_ALIGNMENT: 4, C.GL_PACK_ROW_LENGTH: 0,
              C.GL_PACK_SKIP_ROWS: 0, C.GL_PACK_SKIP_PIXELS: 0, C.GL_PACK_SKIP_IMAGES: 0,
              C.GL_PACK_IMAGE_HEIGHT: 0, C.GL_UNPACK_ROW_LENGTH: 0, C.GL_UNPACK_SKIP_ROWS: 0,
              C.GL_UNPACK_SKIP_PIXELS: 0, C.GL_UNPACK_SKIP_IMAGES: 0,
              C.GL_UNPACK_IMAGE_HEIGHT: 0}


def state_value(ctx, pname: int):
    """(values, kind) of a pixel storage mode, or None."""
    if pname in _STORE_BOOL:
        return [int(bool(ctx.misc.get(("pixelstore", pname), 0)))], "bool"
    if pname in _STORE_INT:
        return [int(ctx.misc.get(("pixelstore", pname), _STORE_INT[pname]))], "int"
    return None
