"""Compressed textures (GL 2.1 §3.8.3): glCompressedTexImage1D/2D/3D,
glCompressedTexSubImage1D/2D/3D and glGetCompressedTexImage, with the formats llvmpipe
(Mesa 22.3) decodes and phong models — S3TC DXT1 (RGB, RGBA), DXT3, DXT5
(EXT_texture_compression_s3tc), RGTC1 / RGTC2 (ARB_texture_compression_rgtc, unsigned)
and LATC1 / LATC2 (EXT_texture_compression_latc, unsigned) — decoded as Mesa's util
unpackers (u_format_s3tc.c, u_format_rgtc.c / u_format_latc.c) decode them, to the
8-bit texels every other texture holds. The blocks are kept as given:
glGetCompressedTexImage returns them. Errors as Mesa's (measured,
docs/GL-SEMANTICS.md §27). Where Mesa compresses an image itself (a generic format given
to glTexImage2D, glTexSubImage2D into a compressed texture, generated mipmaps), its own
encoders make the blocks (phong.gl._compressed_pack).
"""

from __future__ import annotations

import numpy as np

from phong.gl import _constants as C
from phong.gl._compressed_formats import (  # noqa: F401 - the formats, for callers
    DXT1_RGB,
    DXT1_RGBA,
    DXT3,
    DXT5,
    FORMATS,
    LATC1,
    LATC1_SIGNED,
    LATC2,
    LATC2_SIGNED,
    LISTED,
    RGTC1,
    RGTC1_SIGNED,
    RGTC2,
    RGTC2_SIGNED,
    _blocks,
    decode,
    image_size,
)
from phong.gl._errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, Fail


def _bytes(data) -> np.ndarray:
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.frombuffer(bytes(data), np.uint8)
    return np.frombuffer(np.ascontiguousarray(data).tobytes(), np.uint8)


def _format(internalformat) -> int:
    try:
        fmt = int(internalformat)
    except (TypeError, ValueError):
        raise Fail(GL_INVALID_ENUM) from None
    if fmt not in FORMATS:   # an uncompressed, generic or unmodelled format
        raise Fail(GL_INVALID_ENUM)
    return fmt


def _target_2d(target) -> int:
    from phong.gl import _texture as T

    return T._enum(target, T._IMAGE_TARGETS_2D)


def _store(ctx, target: int, level: int, fmt: int, width: int, height: int,
           blocks: np.ndarray) -> None:
    """Decode and store level ``level`` of ``target``, keeping its blocks."""
    from phong.gl import _texture as T

    T.store_compressed(ctx, target, level, fmt, width, height, blocks)


def glCompressedTexImage2D(ctx, target, level, internalformat, width, height, border, data):
    target = _target_2d(target)
    fmt = _format(internalformat)
    level, width, height, border = int(level), int(width), int(height), int(border)
    from phong.gl import _texture as T

    if level < 0 or not (0 <= width <= T.MAX_TEXTURE_SIZE and 0 <= height <= T.MAX_TEXTURE_SIZE):
        raise Fail(GL_INVALID_VALUE)
    if border != 0:
        raise Fail(GL_INVALID_OPERATION)
    raw = _bytes(data)
    if raw.size != image_size(fmt, width, height):
        raise Fail(GL_INVALID_VALUE)
    _store(ctx, target, level, fmt, width, height, raw)


def glCompressedTexSubImage2D(ctx, target, level, xoffset, yoffset, width, height, format,
                              data):
    """Replaces whole blocks (GL 2.1 §3.8.3): offsets multiples of 4, the size too unless
    it reaches the image's edge; the image's own format."""
    from phong.gl import _texture as T

    target = _target_2d(target)
    fmt = _format(format)
    level, width, height = int(level), int(width), int(height)
    x, y = int(xoffset), int(yoffset)
    if level < 0:
        raise Fail(GL_INVALID_VALUE)
    tex = T.state(ctx).current(C.GL_TEXTURE_CUBE_MAP if target in T._CUBE_FACES else target)
    img = tex.images.get((target, level))
    if img is None or getattr(img, "compressed", None) is None or img.compressed[0] != fmt:
        raise Fail(GL_INVALID_OPERATION)
    if x < 0 or y < 0 or width < 0 or height < 0 or x + width > img.width \
            or y + height > img.height:
        raise Fail(GL_INVALID_VALUE)
    if x % 4 or y % 4 or (width % 4 and x + width != img.width) \
            or (height % 4 and y + height != img.height):
        raise Fail(GL_INVALID_OPERATION)
    raw = _bytes(data)
    if raw.size != image_size(fmt, width, height):
        raise Fail(GL_INVALID_VALUE)
    blocks = img.compressed[1].copy()
    grid = _blocks(blocks, fmt, img.width, img.height)
    part = _blocks(raw, fmt, width, height)
    grid[y // 4:y // 4 + part.shape[0], x // 4:x // 4 + part.shape[1]] = part
    _store(ctx, target, level, fmt, img.width, img.height, grid.reshape(-1))


def _no_1d_3d(fmt_arg) -> None:
    """1D and 3D compressed images: none of the modelled formats has them (Mesa:
    GL_INVALID_ENUM, measured)."""
    raise Fail(GL_INVALID_ENUM)


def glCompressedTexImage1D(ctx, target, level, internalformat, width, border, data):
    _no_1d_3d(internalformat)


def glCompressedTexImage3D(ctx, target, level, internalformat, width, height, depth, border,
                           data):
    _no_1d_3d(internalformat)


def glCompressedTexSubImage1D(ctx, target, level, xoffset, width, format, data):
    _no_1d_3d(format)


def glCompressedTexSubImage3D(ctx, target, level, xoffset, yoffset, zoffset, width, height,
                              depth, format, data):
    _no_1d_3d(format)


def glGetCompressedTexImage(ctx, target, level, img=None):
    """The level's blocks as given, into ``img`` (a buffer of at least
    GL_TEXTURE_COMPRESSED_IMAGE_SIZE bytes); returns None, as PyOpenGL's wrapper does."""
    from phong.gl import _texture as T

    target = T._enum(target, (C.GL_TEXTURE_1D, C.GL_TEXTURE_3D, *T._IMAGE_TARGETS_2D))
    level = int(level)
    if level < 0:
        raise Fail(GL_INVALID_VALUE)
    tex = T.state(ctx).current(C.GL_TEXTURE_CUBE_MAP if target in T._CUBE_FACES else target)
    image = tex.images.get((target, level))
    if image is None or getattr(image, "compressed", None) is None:
        raise Fail(GL_INVALID_OPERATION)
    blocks = image.compressed[1]
    if img is None:
        return None
    out = np.asarray(img)
    view = out.reshape(-1).view(np.uint8)
    view[:blocks.size] = blocks
    return None


COMMANDS = (glCompressedTexImage1D, glCompressedTexImage2D, glCompressedTexImage3D,
            glCompressedTexSubImage1D, glCompressedTexSubImage2D, glCompressedTexSubImage3D,
            glGetCompressedTexImage)


def install(ns: dict) -> None:
    command = ns["_command"]
    for impl in COMMANDS:
        ns[impl.__name__] = command(
            compiled=impl.__name__ != "glGetCompressedTexImage")(impl)
