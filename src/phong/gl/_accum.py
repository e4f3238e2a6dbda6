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

Each operation is one Numba loop over the scissor box (cache=True); nothing runs when
no glAccum is called.
"""

from __future__ import annotations

import numpy as np
from numba import njit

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
    written into Mesa's C source with 8 significant digits (``%.7e``) and read back as
    float32. 26 of the 256 entries are one float32 step from the directly rounded curve,
    enough to move (short)(lin·32767·v) by one (docs/GL-SEMANTICS.md §16)."""
    x = np.arange(256, dtype=np.float64) / 255.0
    lin = np.where(x <= 0.04045, x / 12.92, ((x + 0.055) / 1.055) ** 2.4)
    return np.array([float(f"{v:.7e}") for v in lin]).astype(_F32)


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


@njit(cache=True)
def _short(x):
    """(GLshort)(float32 x) as x86-64 compiles it, as an int: cvttss2si (out of range or
    NaN: INT_MIN), then the low 16 bits, sign-extended."""
    if abs(x) < np.float32(2147483648.0):
        i = np.int64(x)          # truncates toward zero
    else:
        i = np.int64(-2147483648)
    return ((i & 0xFFFF) ^ 0x8000) - 0x8000


@njit(cache=True)
def _wrap(i):
    return ((i & 0xFFFF) ^ 0x8000) - 0x8000


@njit(cache=True)
def _add_kernel(acc, inc):
    h, w, k = acc.shape
    for y in range(h):
        for x in range(w):
            for c in range(k):
                acc[y, x, c] = _wrap(np.int64(acc[y, x, c]) + inc)


@njit(cache=True)
def _mult_kernel(acc, v):
    h, w, k = acc.shape
    for y in range(h):
        for x in range(w):
            for c in range(k):
                acc[y, x, c] = _short(np.float32(acc[y, x, c]) * v)


@njit(cache=True)
def _stored_byte(c):
    """round(255·c) of a float32 colour in [0, 1] (NaN: 0), ties to even, as read back."""
    if not c > np.float32(0.0):
        return 0.0
    if c > np.float32(1.0):
        c = np.float32(1.0)
    return np.float32(np.rint(c * np.float32(255.0)))


@njit(cache=True)
def _load_kernel(acc, color, scale, linear, load):
    """GL_LOAD / GL_ACCUM: colour bytes decoded (sRGB for RGB, linear alpha) times scale."""
    h, w, k = acc.shape
    inv255 = np.float32(1.0 / 255.0)
    for y in range(h):
        for x in range(w):
            for c in range(k):
                b = _stored_byte(color[y, x, c])
                f = linear[np.int64(b)] if c < 3 else np.float32(b) * inv255
                t = _short(f * scale)
                acc[y, x, c] = t if load else _wrap(np.int64(acc[y, x, c]) + t)


@njit(cache=True)
def _return_kernel(acc, color, scale, mask, encode, enc_min, enc_max):
    """GL_RETURN: a·scale encoded to sRGB (RGB) or rounded (alpha), stored as byte/255."""
    h, w, k = acc.shape
    tmp = np.empty(1, np.float32)
    tmp_bits = tmp.view(np.uint32)
    for y in range(h):
        for x in range(w):
            for c in range(k):
                if not mask[c]:
                    continue
                f = np.float32(acc[y, x, c]) * scale
                if c < 3:
                    tmp[0] = f
                    bits = np.int64(tmp_bits[0])
                    if not f > np.float32(2.0 ** -13):
                        bits = enc_min
                    if bits > enc_max:
                        bits = enc_max
                    b = np.float32(encode[(bits - enc_min) >> 12])
                else:
                    b = _stored_byte(f)
                color[y, x, c] = b / np.float32(255.0)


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
    acc = ctx.accum[y0:y1, x0:x1]
    if op == C.GL_ADD:
        _add_kernel(acc, _short(v * _F32(32767)))
    elif op == C.GL_MULT:
        _mult_kernel(acc, v)
    else:
        color = ctx.color.reshape(ctx.height, ctx.width, 4)[y0:y1, x0:x1]
        if op in (C.GL_LOAD, C.GL_ACCUM):
            _load_kernel(acc, color, _F32(v * _F32(32767)), _SRGB_TO_LINEAR, op == C.GL_LOAD)
        else:   # GL_RETURN
            _return_kernel(acc, color, _F32(v / _F32(32767)), np.array(ctx.color_mask),
                           _ENCODE, _ENC_MIN, _ENC_MAX)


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
