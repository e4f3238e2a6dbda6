"""The block formats of compressed textures that llvmpipe (Mesa 22.3) decodes and phong
models: S3TC DXT1 (RGB, RGBA), DXT3, DXT5, RGTC1 / RGTC2 and LATC1 / LATC2 (unsigned),
their sizes and Mesa's util unpackers (u_format_s3tc.c, u_format_rgtc.c /
u_format_latc.c) to 8-bit texels (docs/GL-SEMANTICS.md §27). No GL state: phong.gl._texture
(sizes, the listed formats) and phong.gl._compressed (the entry points) both use it.
"""

from __future__ import annotations

import numpy as np

from phong.gl import _constants as C

DXT1_RGB, DXT1_RGBA, DXT3, DXT5 = 0x83F0, 0x83F1, 0x83F2, 0x83F3
RGTC1, RGTC1_SIGNED, RGTC2, RGTC2_SIGNED = 0x8DBB, 0x8DBC, 0x8DBD, 0x8DBE
LATC1, LATC1_SIGNED, LATC2, LATC2_SIGNED = 0x8C70, 0x8C71, 0x8C72, 0x8C73

# format -> (bytes per 4×4 block, base internal format phong stores, the
# glGetTexLevelParameter sizes R, G, B, A, L, I Mesa reports)
FORMATS = {
    DXT1_RGB: (8, C.GL_RGB, (4, 4, 4, 0, 0, 0)),
    DXT1_RGBA: (8, C.GL_RGBA, (4, 4, 4, 4, 0, 0)),
    DXT3: (16, C.GL_RGBA, (4, 4, 4, 4, 0, 0)),
    DXT5: (16, C.GL_RGBA, (4, 4, 4, 4, 0, 0)),
    RGTC1: (8, C.GL_RGB, (8, 0, 0, 0, 0, 0)),
    RGTC2: (16, C.GL_RGB, (8, 8, 0, 0, 0, 0)),
    LATC1: (8, C.GL_LUMINANCE, (0, 0, 0, 0, 8, 0)),
    LATC2: (16, C.GL_LUMINANCE_ALPHA, (0, 0, 0, 8, 8, 0)),
}
# what glGet(GL_COMPRESSED_TEXTURE_FORMATS) lists: Mesa's list (FXT1, S3TC, ETC2 / EAC)
# less the formats phong does not decode (§27)
LISTED = (DXT1_RGB, DXT3, DXT5)


def image_size(fmt: int, width: int, height: int, depth: int = 1) -> int:
    """The bytes of a width × height (× depth) image: one block per 4 × 4 texels."""
    return ((width + 3) // 4) * ((height + 3) // 4) * depth * FORMATS[fmt][0]


def _blocks(data: np.ndarray, fmt: int, width: int, height: int) -> np.ndarray:
    """The image's blocks as (rows of blocks, blocks per row, block bytes) uint8."""
    n = FORMATS[fmt][0]
    return data[:image_size(fmt, width, height)].reshape((height + 3) // 4, (width + 3) // 4, n)


def _u16(b: np.ndarray, k: int) -> np.ndarray:
    return b[..., k].astype(np.int64) | (b[..., k + 1].astype(np.int64) << 8)


def _colour_blocks(b: np.ndarray, four: bool) -> tuple[np.ndarray, np.ndarray]:
    """DXT colour blocks (…, 8) -> ((…, 4, 4, 3) RGB, (…, 4, 4) transparent), as llvmpipe's
    sampler decodes them (lp_bld_format_s3tc.c, which its glGetTexImage blit also runs):
    the 5:6:5 end points expand by replicating their top bits; the middle colours
    c0 + ⌊85·(c1 − c0) / 256⌋ and c0 + ⌊85·(c1 − c0) / 128⌋ (lp_build_lerp23) — always for
    DXT3 / DXT5 (``four``), for DXT1 when c0 > c1; otherwise (c0 + c1 + 1) / 2 (pavgb) and
    black, transparent in DXT1 RGBA."""
    c0, c1 = _u16(b, 0), _u16(b, 2)
    bits = _u16(b, 4) | (_u16(b, 6) << 16)

    def expand(c):
        r = ((c >> 8) & 0xF8) | ((c >> 13) & 0x7)
        g = ((c >> 3) & 0xFC) | ((c >> 9) & 0x3)
        bl = ((c << 3) & 0xF8) | ((c >> 2) & 0x7)
        return np.stack([r, g, bl], -1)

    e0, e1 = expand(c0), expand(c1)
    opaque = (four | (c0 > c1))[..., None]
    delta = 85 * (e1 - e0)
    p2 = np.where(opaque, e0 + (delta >> 8), (e0 + e1 + 1) >> 1)
    p3 = np.where(opaque, e0 + (delta >> 7), 0)
    pal = np.stack([e0, e1, p2, p3], -2)   # (…, 4 codes, 3)
    shifts = 2 * np.arange(16)
    code = (bits[..., None] >> shifts) & 3   # (…, 16), texel j·4 + i
    rgb = np.take_along_axis(pal, code[..., None], axis=-2)
    clear = (code == 3) & ~opaque
    return rgb.reshape(*rgb.shape[:-2], 4, 4, 3), clear.reshape(*clear.shape[:-1], 4, 4)


def _alpha_codes(b: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """An 8-byte interpolated block's end points a0, a1 (…, 1) and its sixteen 3-bit codes
    (…, 16), texel j·4 + i, as int64."""
    a0, a1 = b[..., 0].astype(np.int64), b[..., 1].astype(np.int64)
    bits = np.zeros(b.shape[:-1], np.int64)
    for k in range(6):
        bits |= b[..., 2 + k].astype(np.int64) << (8 * k)
    code = (bits[..., None] >> (3 * np.arange(16))) & 7
    return a0[..., None], a1[..., None], code


def _alpha_blocks(b: np.ndarray) -> np.ndarray:
    """An 8-byte interpolated alpha block (DXT5 alpha, RGTC, LATC) -> (…, 4, 4) values as
    llvmpipe decodes them (lp_build_lerpdxta): a0, a1, else
    a0 + ⌊(a1 − a0)·w / 256⌋ with w = (W·(code − 1)) >> 6, W = ⌊255·64/7⌋ when a0 > a1,
    else ⌊255·64/5⌋ for codes below 6, then 0 and 255."""
    a0_, a1_, code = _alpha_codes(b)
    seven = a0_ > a1_
    w = (np.where(seven, 255 * 64 // 7, 255 * 64 // 5) * (code - 1)) >> 6
    interp = a0_ + (((a1_ - a0_) * w) >> 8)
    v = np.where(code == 0, a0_, np.where(code == 1, a1_, interp))
    v = np.where(~seven & (code == 6), 0, np.where(~seven & (code == 7), 255, v))
    return v.reshape(*v.shape[:-1], 4, 4)


def _alpha_blocks_util(b: np.ndarray) -> np.ndarray:
    """An 8-byte interpolated block as Mesa's C unpacker decodes it (u_format_latc.c,
    texcompress_rgtc_tmp.h): (a0·(8 − c) + a1·(c − 1)) / 7 when a0 > a1, else
    (a0·(6 − c) + a1·(c − 1)) / 5 for codes below 6, then 0 and 255 (truncated)."""
    a0_, a1_, code = _alpha_codes(b)
    seven = (a0_ * (8 - code) + a1_ * (code - 1)) // 7
    five = np.where(code < 6, (a0_ * (6 - code) + a1_ * (code - 1)) // 5,
                    np.where(code == 6, 0, 255))
    v = np.where(code == 0, a0_, np.where(code == 1, a1_, np.where(a0_ > a1_, seven, five)))
    return v.reshape(*v.shape[:-1], 4, 4)


def decode(fmt: int, data: np.ndarray, width: int, height: int,
           util: bool = False) -> np.ndarray:
    """(height, width, 4) uint8 RGBA texels of a compressed image as llvmpipe samples
    them, rows top of the data first as GL stores them (row 0 = t = 0); ``util``: as
    glGetTexImage reads them back (the same but for LATC2, which Mesa reads back through
    its C unpacker, u_format_latc.c: measured)."""
    blk = _blocks(data, fmt, width, height)
    by, bx = blk.shape[:2]
    out = np.zeros((by, bx, 4, 4, 4), np.int64)   # block row, block col, j, i, channel
    out[..., 3] = 255
    if fmt in (DXT1_RGB, DXT1_RGBA, DXT3, DXT5):
        colour = blk[..., -8:]
        rgb, clear = _colour_blocks(colour, fmt in (DXT3, DXT5))
        out[..., :3] = rgb
        if fmt == DXT1_RGBA:
            out[..., 3] = np.where(clear, 0, 255)
        elif fmt == DXT3:
            nib = np.stack([(blk[..., k // 2].astype(np.int64) >> (4 * (k & 1))) & 0xF
                            for k in range(16)], -1)
            out[..., 3] = (nib * 17).reshape(by, bx, 4, 4)
        elif fmt == DXT5:
            out[..., 3] = _alpha_blocks(blk[..., :8])
    elif fmt in (RGTC1, RGTC2):
        out[..., 0] = _alpha_blocks(blk[..., :8])
        if fmt == RGTC2:
            out[..., 1] = _alpha_blocks(blk[..., 8:16])
    elif fmt == LATC1:
        out[..., :3] = _alpha_blocks(blk[..., :8])[..., None]
    elif fmt == LATC2:
        alpha = _alpha_blocks_util if util else _alpha_blocks
        out[..., :3] = alpha(blk[..., :8])[..., None]
        out[..., 3] = alpha(blk[..., 8:16])
    img = out.transpose(0, 2, 1, 3, 4).reshape(by * 4, bx * 4, 4)
    return img[:height, :width].astype(np.uint8)


# what Mesa's glTexImage2D makes of a generic compressed format (measured: Mesa 22.3
# reports these as GL_TEXTURE_INTERNAL_FORMAT); GL_COMPRESSED_ALPHA / INTENSITY / SRGB*
# are not in this list (stored uncompressed, docs/GL-SEMANTICS.md §27)
GENERIC = {int(C.GL_COMPRESSED_RGB): DXT1_RGB, int(C.GL_COMPRESSED_RGBA): DXT5,
           int(C.GL_COMPRESSED_LUMINANCE): LATC1, int(C.GL_COMPRESSED_LUMINANCE_ALPHA): LATC2}
