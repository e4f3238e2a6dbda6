"""The accumulation buffer (GL 2.1 §4.2.4): glAccum, glClearAccum, GLUT_ACCUM.

A window with GLUT_ACCUM (``Context(accum=True)``) has a 16-bit signed accumulation
buffer per channel, as Mesa 22.3's GLX visuals (GL_RGBA16_SNORM, Mesa's
src/mesa/main/accum.c on llvmpipe). Its arithmetic, measured bit for bit against
llvmpipe through a GLX window (phong.reference.glx; docs/GL-SEMANTICS.md §16):

- glClearAccum clamps to [−1, 1]; glClear(GL_ACCUM_BUFFER_BIT) stores
  ((int)(65535·c) − 1) / 2 (C integer division), inside the scissor box;
- GL_ADD: a += (short)(32767·v);  GL_MULT: a = (short)(a·v), float32, truncated;
- GL_LOAD / GL_ACCUM: a = / += (short)(c·(32767·v)), c the colour buffer's value;
- GL_RETURN: the colour buffer gets a·(v/32767), under the colour mask;
- every (short) conversion truncates toward zero and keeps the low 16 bits
  (x86's cvttss2si), every sum wraps: nothing saturates;
- Mesa's window colour buffers are sRGB formats (B8G8R8A8_SRGB) and
  accum.c reads and writes them with their format: GL_LOAD / GL_ACCUM decode the red,
  green and blue bytes from sRGB to linear (Mesa's 256-entry float table), GL_RETURN
  encodes them to sRGB (Mesa's table-driven linear-to-sRGB conversion). Alpha is
  linear (byte/255 in, round(255·x) out).

All of it is whole-buffer NumPy over the scissor box; nothing runs when no glAccum
is called.
"""

from __future__ import annotations

import numpy as np

from phong.gl import _constants as C
from phong.gl import _fragment
from phong.gl._errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, Fail

__all__ = ["ACCUM_BITS", "accum", "clear", "srgb_decode", "srgb_encode"]

_F32 = np.float32
ACCUM_BITS = 16
OPS = (C.GL_ACCUM, C.GL_LOAD, C.GL_RETURN, C.GL_MULT, C.GL_ADD)

#: glPushAttrib(GL_ACCUM_BUFFER_BIT) saves the clear value (GL 2.1 Table 6.21).
ATTRIB_GROUPS = {C.GL_ACCUM_BUFFER_BIT: ("accum_clear",)}


def _srgb_to_linear_table() -> np.ndarray:
    """Mesa's util_format_srgb_8unorm_to_linear_float_table: the sRGB curve in double,
    stored as float32."""
    x = np.arange(256, dtype=np.float64) / 255.0
    return np.where(x <= 0.04045, x / 12.92, ((x + 0.055) / 1.055) ** 2.4).astype(_F32)


_SRGB_TO_LINEAR = _srgb_to_linear_table()

# Linear float -> sRGB byte as Mesa's util_format_linear_float_to_srgb_8unorm does it: x
# clamped to [2^-13, 1 − 2^-24], its float32 bits b, bucket (b − bits(2^-13)) >> 20 (104
# buckets, 8 per octave), t = (b >> 12) & 255, byte = (512·bias + scale·t) >> 16. The
# output depends on b >> 12 only; all 26624 of those outputs were measured on llvmpipe
# (tests/gl/test_accum.py::test_srgb_encode_is_mesas re-measures them) and each bucket's
# (bias, scale) below is the pair of smallest scale that gives its 256 measured bytes.
_ENCODE_BUCKETS = (
    (0, 0), (122, 13), (128, 0), (128, 0), (128, 0), (128, 0), (128, 0), (128, 0), (128, 0),
    (128, 0), (128, 0), (128, 0), (128, 0), (128, 0), (250, 13), (256, 0), (256, 0), (256, 0),
    (256, 0), (256, 0), (376, 37), (384, 0), (384, 0), (384, 0), (504, 23), (512, 0), (512, 0),
    (637, 31), (640, 0), (750, 53), (768, 0), (768, 0), (895, 26), (1019, 31), (1141, 39),
    (1261, 47), (1280, 0), (1407, 40), (1533, 16), (1656, 21), (1781, 36), (1915, 26),
    (2046, 21), (2171, 288), (2409, 54), (2548, 29), (2683, 12), (2797, 43), (2928, 65),
    (3060, 430), (3275, 405), (3579, 18), (3670, 366), (3946, 67), (4083, 64), (4195, 323),
    (4360, 608), (4664, 573), (4952, 538), (5223, 509), (5478, 487), (5722, 467), (5956, 448),
    (6269, 14), (6398, 817), (6807, 764), (7191, 715), (7550, 685), (7892, 653), (8219, 621),
    (8530, 598), (8829, 575), (9120, 1088), (9664, 1020), (10176, 960), (10657, 914),
    (11114, 870), (11551, 826), (11966, 797), (12366, 765), (12754, 1452), (13480, 1360),
    (14162, 1287), (14805, 1220), (15415, 1162), (15997, 1108), (16552, 1065), (17086, 1020),
    (17602, 1943), (18574, 1822), (19485, 1713), (20342, 1627), (21157, 1552), (21932, 1484),
    (22675, 1420), (23385, 1369), (24076, 2595), (25372, 2432), (26588, 2290), (27733, 2174),
    (28822, 2065), (29859, 1968), (30846, 1896), (31796, 1824),
)
_ENC_MIN = (127 - 13) << 23          # float32 bits of 2^-13
_ENC_MAX = 0x3F7FFFFF                # the largest float32 below 1


def _encode_table() -> np.ndarray:
    """The byte for each b >> 12 class above 2^-13 (104 × 256 of them)."""
    pairs = np.asarray(_ENCODE_BUCKETS, np.int64)
    t = np.arange(256, dtype=np.int64)
    return ((pairs[:, :1] * 512 + pairs[:, 1:] * t) >> 16).astype(np.uint8).reshape(-1)


_ENCODE = _encode_table()


def srgb_decode(b: np.ndarray) -> np.ndarray:
    """sRGB bytes -> linear float32 (Mesa's table)."""
    return _SRGB_TO_LINEAR[np.asarray(b, np.uint8)]


def srgb_encode(x: np.ndarray) -> np.ndarray:
    """Linear float32 -> sRGB bytes, as Mesa (NaN and x ≤ 2^-13 give 0, x ≥ 1 gives 255)."""
    bits = np.asarray(x, _F32).view(np.uint32).astype(np.int64)
    x = np.asarray(x, _F32)
    bits = np.where(x > _F32(2.0 ** -13), bits, _ENC_MIN)    # NaN fails the test: 2^-13
    bits = np.minimum(bits, _ENC_MAX)
    return _ENCODE[(bits - _ENC_MIN) >> 12]


def _to_short(x: np.ndarray) -> np.ndarray:
    """C's (GLshort)(float) on x86-64: truncate to int32 (out of range: INT_MIN), keep the
    low 16 bits."""
    x = np.asarray(x, _F32)
    inside = np.abs(x) < _F32(2.0 ** 31)
    i = np.where(inside, np.trunc(np.where(inside, x, 0)), -(2.0 ** 31)).astype(np.int64)
    return (i & 0xFFFF).astype(np.uint16).view(np.int16)


def _wrap_add(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return (a.astype(np.int32) + b).astype(np.int16)


def alloc(ctx) -> np.ndarray | None:
    """A zeroed (H, W, 4) int16 accumulation buffer (row 0 = bottom), or None without one."""
    if not getattr(ctx, "accum_bits", 0):
        return None
    return np.zeros((ctx.height, ctx.width, 4), np.int16)


def init_state(ctx) -> None:
    ctx.accum_clear = np.zeros(4, _F32)


def clear_value(ctx, red, green, blue, alpha) -> None:
    """glClearAccum: the clear value, clamped to [−1, 1]."""
    ctx.accum_clear = np.clip(np.array([red, green, blue, alpha], _F32), _F32(-1), _F32(1))


def clear(ctx, x0: int, y0: int, x1: int, y1: int) -> None:
    """glClear(GL_ACCUM_BUFFER_BIT) inside [x0, x1) × [y0, y1): FLOAT_TO_SHORT of the
    clear value (no accumulation buffer: nothing, not an error)."""
    if ctx.accum is None:
        return
    s = np.trunc(_F32(65535) * ctx.accum_clear).astype(np.int64) - 1
    ctx.accum[y0:y1, x0:x1] = (np.sign(s) * (np.abs(s) // 2)).astype(np.int16)


def _colour_bytes(ctx, region) -> np.ndarray:
    """The colour buffer's stored bytes in the region (phong keeps float32 colours and
    stores round(255·c) on read, as llvmpipe's RGBA8)."""
    c = ctx.color.reshape(ctx.height, ctx.width, 4)[region]
    c = np.nan_to_num(c, nan=0.0)
    return np.rint(np.clip(c, 0.0, 1.0).astype(_F32) * _F32(255.0)).astype(np.uint8)


def _unpack(b: np.ndarray) -> np.ndarray:
    out = np.empty(b.shape, _F32)
    out[..., :3] = _SRGB_TO_LINEAR[b[..., :3]]
    out[..., 3] = b[..., 3].astype(_F32) * _F32(1.0 / 255.0)
    return out


def _pack(f: np.ndarray) -> np.ndarray:
    out = np.empty(f.shape, np.uint8)
    out[..., :3] = srgb_encode(f[..., :3])
    out[..., 3] = np.rint(np.clip(np.nan_to_num(f[..., 3], nan=0.0), 0, 1) * _F32(255.0))
    return out


def accum(ctx, op: int, value) -> None:
    """glAccum(op, value) (GL 2.1 §4.2.4) with Mesa's arithmetic, inside the scissor box."""
    op = int(op)
    if op not in OPS:
        raise Fail(GL_INVALID_ENUM)
    if ctx.accum is None:
        raise Fail(GL_INVALID_OPERATION)
    if ctx.render_mode != C.GL_RENDER:   # Mesa accumulates in GL_RENDER mode only
        return
    ctx.flush()
    v = _F32(value)
    x0, y0, x1, y1 = _fragment.scissor_rect(ctx)
    if x0 >= x1 or y0 >= y1:
        return
    region = (slice(y0, y1), slice(x0, x1))
    a = ctx.accum[region]
    if op == C.GL_ADD:
        ctx.accum[region] = _wrap_add(a, _to_short(v * _F32(32767)))
    elif op == C.GL_MULT:
        ctx.accum[region] = _to_short(a.astype(_F32) * v)
    elif op in (C.GL_LOAD, C.GL_ACCUM):
        scale = _F32(v * _F32(32767))
        t = _to_short(_unpack(_colour_bytes(ctx, region)) * scale)
        ctx.accum[region] = t if op == C.GL_LOAD else _wrap_add(a, t)
    else:   # GL_RETURN
        b = _pack(a.astype(_F32) * _F32(v / _F32(32767))).astype(_F32) / _F32(255.0)
        img = ctx.color.reshape(ctx.height, ctx.width, 4)
        for i, m in enumerate(ctx.color_mask):
            if m:
                img[y0:y1, x0:x1, i] = b[..., i]


def glAccum(ctx, op, value):
    accum(ctx, op, value)


def glClearAccum(ctx, red, green, blue, alpha):
    clear_value(ctx, red, green, blue, alpha)


COMMANDS = (glAccum, glClearAccum)


def install(ns: dict) -> None:
    """Wrap the entry points with GL.py's ``_command`` and add them to ``ns``."""
    command = ns["_command"]
    for impl in COMMANDS:
        ns[impl.__name__] = command()(impl)


def state_value(ctx, pname: int):
    """(values, kind) for the accumulation-buffer queries, or None."""
    bits = [getattr(ctx, "accum_bits", 0)]
    table = {
        C.GL_ACCUM_RED_BITS: lambda: (bits, "int"),
        C.GL_ACCUM_GREEN_BITS: lambda: (bits, "int"),
        C.GL_ACCUM_BLUE_BITS: lambda: (bits, "int"),
        C.GL_ACCUM_ALPHA_BITS: lambda: (bits, "int"),
        C.GL_ACCUM_CLEAR_VALUE: lambda: (ctx.accum_clear, "color"),
    }
    getter = table.get(pname)
    return None if getter is None else getter()
