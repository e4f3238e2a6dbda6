"""Texture objects and their state (GL 2.1 §3.8): names, bindings, images, parameters,
the texture environment, and their queries, with Mesa 22.3.6's errors.

Images are kept as float32 RGBA arrays (8-bit values), rows bottom first, converted from
the client's data under the glPixelStore unpack rules. At a draw with GL_TEXTURE_2D
enabled and a complete texture bound, :func:`draw_texture` gives the fragment stage its
``Texture2D`` (one texture unit, level 0, the NEAREST or LINEAR filter of llvmpipe:
docs/GL-SEMANTICS.md §14).

Measured on Mesa (tests/conformance/test_texture_state.py): glGenTextures(1) returns a
numpy.uint32, n > 1 an array; binding a name never generated creates the object (the
compatibility profile); binding an object to another target is GL_INVALID_OPERATION; the
border and environment colours are clamped to [0, 1]; an unspecified level reports width
0 and internal format GL_RGBA; GL_TEXTURE_INTERNAL_FORMAT returns what the program
passed (4, GL_RGB8 ...).
"""

from __future__ import annotations

import numpy as np

from phong.gl import _compressed_formats as _compressed
from phong.gl import _compressed_pack as _pack
from phong.gl import _constants as C
from phong.gl import _convert as cv
from phong.gl._errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, Fail, enum_arg
from phong.pipeline.texturing import halve_linear

MAX_TEXTURE_SIZE = 16384   # llvmpipe's GL_MAX_TEXTURE_SIZE
TARGETS = (C.GL_TEXTURE_1D, C.GL_TEXTURE_2D, C.GL_TEXTURE_3D, C.GL_TEXTURE_CUBE_MAP)
_BINDINGS = {C.GL_TEXTURE_BINDING_1D: C.GL_TEXTURE_1D, C.GL_TEXTURE_BINDING_2D: C.GL_TEXTURE_2D,
             C.GL_TEXTURE_BINDING_3D: C.GL_TEXTURE_3D,
             C.GL_TEXTURE_BINDING_CUBE_MAP: C.GL_TEXTURE_CUBE_MAP}
_CUBE_FACES = tuple(C.GL_TEXTURE_CUBE_MAP_POSITIVE_X + i for i in range(6))
_IMAGE_TARGETS_2D = (C.GL_TEXTURE_2D, *_CUBE_FACES)

# base internal format -> the RGBA channels it keeps ("L": luminance, "I": intensity)
_BASE = {C.GL_ALPHA: "A", C.GL_LUMINANCE: "L", C.GL_LUMINANCE_ALPHA: "LA",
         C.GL_INTENSITY: "I", C.GL_RGB: "RGB", C.GL_RGBA: "RGBA"}
# internal format -> (base format, bits per channel)
INTERNAL_FORMATS = {1: (C.GL_LUMINANCE, 8), 2: (C.GL_LUMINANCE_ALPHA, 8), 3: (C.GL_RGB, 8),
                    4: (C.GL_RGBA, 8)}
for _base, _sized in (
        (C.GL_ALPHA, ("GL_ALPHA", "GL_ALPHA4", "GL_ALPHA8", "GL_ALPHA12", "GL_ALPHA16")),
        (C.GL_LUMINANCE, ("GL_LUMINANCE", "GL_LUMINANCE4", "GL_LUMINANCE8", "GL_LUMINANCE12",
                          "GL_LUMINANCE16")),
        (C.GL_LUMINANCE_ALPHA, ("GL_LUMINANCE_ALPHA", "GL_LUMINANCE4_ALPHA4",
                                "GL_LUMINANCE6_ALPHA2", "GL_LUMINANCE8_ALPHA8",
                                "GL_LUMINANCE12_ALPHA4", "GL_LUMINANCE12_ALPHA12",
                                "GL_LUMINANCE16_ALPHA16")),
        (C.GL_INTENSITY, ("GL_INTENSITY", "GL_INTENSITY4", "GL_INTENSITY8", "GL_INTENSITY12",
                          "GL_INTENSITY16")),
        (C.GL_RGB, ("GL_RGB", "GL_R3_G3_B2", "GL_RGB4", "GL_RGB5", "GL_RGB8", "GL_RGB10",
                    "GL_RGB12", "GL_RGB16")),
        (C.GL_RGBA, ("GL_RGBA", "GL_RGBA2", "GL_RGBA4", "GL_RGB5_A1", "GL_RGBA8", "GL_RGB10_A2",
                     "GL_RGBA12", "GL_RGBA16"))):
    for _name in _sized:
        if hasattr(C, _name):
            INTERNAL_FORMATS[int(getattr(C, _name))] = (_base, 8)

# generic compressed formats (GL 2.1 Table 3.17) and the specific ones phong decodes
# (phong.gl._compressed: glTexImage2D / glCopyTexImage2D encode GL_COMPRESSED_RGB, RGBA,
# LUMINANCE and LUMINANCE_ALPHA as Mesa does, the others are stored uncompressed: §27)
for _name, _base in (("GL_COMPRESSED_ALPHA", C.GL_ALPHA), ("GL_COMPRESSED_LUMINANCE", C.GL_LUMINANCE),
                     ("GL_COMPRESSED_LUMINANCE_ALPHA", C.GL_LUMINANCE_ALPHA),
                     ("GL_COMPRESSED_INTENSITY", C.GL_INTENSITY), ("GL_COMPRESSED_RGB", C.GL_RGB),
                     ("GL_COMPRESSED_RGBA", C.GL_RGBA)):
    INTERNAL_FORMATS[int(getattr(C, _name))] = (_base, 8)
INTERNAL_FORMATS.update({_f: (_v[1], 8) for _f, _v in _compressed.FORMATS.items()})

# internal format -> the bits llvmpipe stores per base channel, when not 8 (Mesa 22.3's
# st_ChooseTextureFormat, measured with glGetTexLevelParameter: docs/GL-SEMANTICS.md §27);
# the channels: "RGB" formats (r, g, b[, a]), "L"/"I"/"A" one, "LA" (l, a)
_SIZED_BITS = {"GL_RGB10_A2": (10, 10, 10, 2), "GL_RGBA12": (16,) * 4, "GL_RGBA16": (16,) * 4,
               "GL_RGB16": (16,) * 3, "GL_RGB12": (16,) * 3, "GL_RGB10": (10,) * 3,
               "GL_LUMINANCE16": (16,), "GL_LUMINANCE12": (16,), "GL_ALPHA16": (16,),
               "GL_ALPHA12": (16,), "GL_INTENSITY16": (16,), "GL_INTENSITY12": (16,),
               "GL_LUMINANCE16_ALPHA16": (16, 16), "GL_LUMINANCE12_ALPHA12": (16, 16),
               "GL_LUMINANCE12_ALPHA4": (16, 16), "GL_LUMINANCE4_ALPHA4": (4, 4),
               "GL_R3_G3_B2": (3, 3, 2), "GL_RGB4": (4, 4, 4), "GL_RGB5": (5, 5, 5),
               "GL_RGBA4": (4, 4, 4, 4), "GL_RGBA2": (4, 4, 4, 4), "GL_RGB5_A1": (5, 5, 5, 1)}
_SIZED_BITS = {int(getattr(C, k)): v for k, v in _SIZED_BITS.items()}
# an unsized internal format takes the format matching the client's format and type
# exactly when llvmpipe has one (st_choose_matching_format; measured over every format ×
# type): (internal, formats, types) -> bits
_MATCHING = (
    (C.GL_RGBA, (C.GL_RGBA,), (C.GL_UNSIGNED_SHORT,), (16,) * 4),
    (C.GL_RGBA, (C.GL_RGBA, C.GL_BGRA), (C.GL_UNSIGNED_SHORT_4_4_4_4,
                                         C.GL_UNSIGNED_SHORT_4_4_4_4_REV), (4,) * 4),
    (C.GL_RGBA, (C.GL_RGBA, C.GL_BGRA), (C.GL_UNSIGNED_SHORT_5_5_5_1,
                                         C.GL_UNSIGNED_SHORT_1_5_5_5_REV), (5, 5, 5, 1)),
    (C.GL_RGBA, (C.GL_RGBA, C.GL_BGRA), (C.GL_UNSIGNED_INT_10_10_10_2,
                                         C.GL_UNSIGNED_INT_2_10_10_10_REV), (10, 10, 10, 2)),
    (C.GL_RGB, (C.GL_RGBA, C.GL_BGRA), (C.GL_UNSIGNED_SHORT_5_5_5_1,), (5, 5, 5)),
    (C.GL_RGB, (C.GL_RGBA, C.GL_BGRA), (C.GL_UNSIGNED_INT_2_10_10_10_REV,), (10, 10, 10)),
    (C.GL_RGB, (C.GL_RGB,), (C.GL_UNSIGNED_BYTE_3_3_2, C.GL_UNSIGNED_BYTE_2_3_3_REV),
     (3, 3, 2)),
    (C.GL_RGB, (C.GL_RGB,), (C.GL_UNSIGNED_SHORT_5_6_5, C.GL_UNSIGNED_SHORT_5_6_5_REV),
     (5, 6, 5)),
    (C.GL_ALPHA, (C.GL_ALPHA,), (C.GL_UNSIGNED_SHORT,), (16,)),
    (C.GL_LUMINANCE, (C.GL_LUMINANCE,), (C.GL_UNSIGNED_SHORT,), (16,)),
    (C.GL_LUMINANCE_ALPHA, (C.GL_LUMINANCE_ALPHA,), (C.GL_UNSIGNED_SHORT,), (16, 16)),
)


def storage_bits(internal: int, fmt: int | None = None, type_: int | None = None) -> tuple:
    """The bits llvmpipe keeps per RGBA texel channel (luminance spread over r, g, b,
    intensity over all four; 0: a channel the base format does not store) for this
    internal format given as ``fmt`` / ``type_`` (docs/GL-SEMANTICS.md §27)."""
    base = INTERNAL_FORMATS[internal][0]
    bits = _SIZED_BITS.get(internal)
    if bits is None and fmt is not None:
        for i, fmts, types, b in _MATCHING:
            if internal == i and fmt in fmts and type_ in types:
                bits = b
                break
    keep = _BASE[base]
    if keep in ("RGB", "RGBA"):
        bits = bits or (8,) * len(keep)
        return (*bits[:3], bits[3] if len(bits) > 3 else 0)
    bits = bits or (8,) * len(keep)
    if keep == "A":
        return (0, 0, 0, bits[0])
    if keep == "LA":
        return (bits[0],) * 3 + (bits[1],)
    return (bits[0],) * 3 + ((bits[0],) if keep == "I" else (0,))


# client formats -> the RGBA channels their components fill
_FORMATS = {C.GL_RED: "R", C.GL_GREEN: "G", C.GL_BLUE: "B", C.GL_ALPHA: "A", C.GL_RGB: "RGB",
            C.GL_RGBA: "RGBA", C.GL_BGR: "BGR", C.GL_BGRA: "BGRA", C.GL_LUMINANCE: "L",
            C.GL_LUMINANCE_ALPHA: "LA"}
_TYPES = {C.GL_UNSIGNED_BYTE: np.uint8, C.GL_BYTE: np.int8, C.GL_UNSIGNED_SHORT: np.uint16,
          C.GL_SHORT: np.int16, C.GL_UNSIGNED_INT: np.uint32, C.GL_INT: np.int32,
          C.GL_FLOAT: np.float32}
_PACKED = {C.GL_UNSIGNED_BYTE_3_3_2: 3, C.GL_UNSIGNED_BYTE_2_3_3_REV: 3,
           C.GL_UNSIGNED_SHORT_5_6_5: 3, C.GL_UNSIGNED_SHORT_5_6_5_REV: 3,
           C.GL_UNSIGNED_SHORT_4_4_4_4: 4, C.GL_UNSIGNED_SHORT_4_4_4_4_REV: 4,
           C.GL_UNSIGNED_SHORT_5_5_5_1: 4, C.GL_UNSIGNED_SHORT_1_5_5_5_REV: 4,
           C.GL_UNSIGNED_INT_8_8_8_8: 4, C.GL_UNSIGNED_INT_8_8_8_8_REV: 4,
           C.GL_UNSIGNED_INT_10_10_10_2: 4, C.GL_UNSIGNED_INT_2_10_10_10_REV: 4}

_WRAPS = (C.GL_REPEAT, C.GL_CLAMP, C.GL_CLAMP_TO_EDGE, C.GL_CLAMP_TO_BORDER,
          C.GL_MIRRORED_REPEAT)
_MAG = (C.GL_NEAREST, C.GL_LINEAR)
_MIN = (C.GL_NEAREST, C.GL_LINEAR, C.GL_NEAREST_MIPMAP_NEAREST, C.GL_LINEAR_MIPMAP_NEAREST,
        C.GL_NEAREST_MIPMAP_LINEAR, C.GL_LINEAR_MIPMAP_LINEAR)
_ENV_MODES = (C.GL_MODULATE, C.GL_DECAL, C.GL_BLEND, C.GL_REPLACE, C.GL_ADD, C.GL_COMBINE)


# GL_COMBINE's state (§3.8.13, Table 6.23) and its defaults
_COMBINE_FUNCS = {C.GL_REPLACE: "replace", C.GL_MODULATE: "modulate", C.GL_ADD: "add",
                  C.GL_ADD_SIGNED: "add_signed", C.GL_INTERPOLATE: "interpolate",
                  C.GL_SUBTRACT: "subtract", C.GL_DOT3_RGB: "dot3_rgb",
                  C.GL_DOT3_RGBA: "dot3_rgba"}
_COMBINE_SOURCES = {C.GL_TEXTURE: "texture", C.GL_CONSTANT: "constant",
                    C.GL_PRIMARY_COLOR: "primary_color", C.GL_PREVIOUS: "previous",
                    C.GL_ZERO: "zero", C.GL_ONE: "one",   # (Mesa accepts them: measured)
                    **{C.GL_TEXTURE0 + i: f"texture{i}" for i in range(8)}}   # crossbar
_COMBINE_OPERANDS = {C.GL_SRC_COLOR: "src_color", C.GL_ONE_MINUS_SRC_COLOR: "one_minus_src_color",
                     C.GL_SRC_ALPHA: "src_alpha", C.GL_ONE_MINUS_SRC_ALPHA: "one_minus_src_alpha"}
_SRC_RGB = (C.GL_SOURCE0_RGB, C.GL_SOURCE0_RGB + 1, C.GL_SOURCE0_RGB + 2)
_SRC_ALPHA = (C.GL_SOURCE0_RGB + 8, C.GL_SOURCE0_RGB + 9, C.GL_SOURCE0_RGB + 10)
_OP_RGB = (C.GL_OPERAND0_RGB, C.GL_OPERAND0_RGB + 1, C.GL_OPERAND0_RGB + 2)
_OP_ALPHA = (C.GL_OPERAND0_RGB + 8, C.GL_OPERAND0_RGB + 9, C.GL_OPERAND0_RGB + 10)
COMBINE_DEFAULTS = {C.GL_COMBINE_RGB: C.GL_MODULATE, C.GL_COMBINE_ALPHA: C.GL_MODULATE,
                    _SRC_RGB[0]: C.GL_TEXTURE, _SRC_RGB[1]: C.GL_PREVIOUS,
                    _SRC_RGB[2]: C.GL_CONSTANT, _SRC_ALPHA[0]: C.GL_TEXTURE,
                    _SRC_ALPHA[1]: C.GL_PREVIOUS, _SRC_ALPHA[2]: C.GL_CONSTANT,
                    _OP_RGB[0]: C.GL_SRC_COLOR, _OP_RGB[1]: C.GL_SRC_COLOR,
                    _OP_RGB[2]: C.GL_SRC_ALPHA, _OP_ALPHA[0]: C.GL_SRC_ALPHA,
                    _OP_ALPHA[1]: C.GL_SRC_ALPHA, _OP_ALPHA[2]: C.GL_SRC_ALPHA,
                    C.GL_RGB_SCALE: 1.0, C.GL_ALPHA_SCALE: 1.0}


def _set_combine(st, pname: int, v: float) -> None:
    """One GL_COMBINE parameter, with Mesa's errors: an unknown function, source or
    operand (DOT3 for alpha, a colour operand for alpha) is GL_INVALID_ENUM, a scale
    other than 1, 2, 4 GL_INVALID_VALUE."""
    if pname in (C.GL_RGB_SCALE, C.GL_ALPHA_SCALE):
        if float(v) not in (1.0, 2.0, 4.0):
            raise Fail(GL_INVALID_VALUE)
        st.combine[pname] = float(v)
        return
    e = int(v)
    if pname == C.GL_COMBINE_RGB:
        ok = e in _COMBINE_FUNCS
    elif pname == C.GL_COMBINE_ALPHA:
        ok = e in _COMBINE_FUNCS and e not in (C.GL_DOT3_RGB, C.GL_DOT3_RGBA)
    elif pname in _SRC_RGB or pname in _SRC_ALPHA:
        ok = e in _COMBINE_SOURCES
    elif pname in _OP_RGB:
        ok = e in _COMBINE_OPERANDS
    else:
        ok = e in (C.GL_SRC_ALPHA, C.GL_ONE_MINUS_SRC_ALPHA)
    if not ok:
        raise Fail(GL_INVALID_ENUM)
    st.combine[pname] = e


def _combine_names(st) -> tuple:
    """The Texture2D ``combine`` tuple of the current GL_COMBINE state."""
    c = st.combine
    return (_COMBINE_FUNCS[c[C.GL_COMBINE_RGB]], _COMBINE_FUNCS[c[C.GL_COMBINE_ALPHA]],
            *(_COMBINE_SOURCES[c[k]] for k in (*_SRC_RGB, *_SRC_ALPHA)),
            *(_COMBINE_OPERANDS[c[k]] for k in (*_OP_RGB, *_OP_ALPHA)),
            c[C.GL_RGB_SCALE], c[C.GL_ALPHA_SCALE])


class Texture:
    """One texture object: its target, parameters (Table 6.20) and images per level."""

    def __init__(self, target: int) -> None:
        self.target = target
        self.params = {C.GL_TEXTURE_WRAP_S: C.GL_REPEAT, C.GL_TEXTURE_WRAP_T: C.GL_REPEAT,
                       C.GL_TEXTURE_WRAP_R: C.GL_REPEAT,
                       C.GL_TEXTURE_MIN_FILTER: C.GL_NEAREST_MIPMAP_LINEAR,
                       C.GL_TEXTURE_MAG_FILTER: C.GL_LINEAR,
                       C.GL_TEXTURE_BORDER_COLOR: (0.0, 0.0, 0.0, 0.0),
                       C.GL_TEXTURE_PRIORITY: 1.0, C.GL_TEXTURE_MIN_LOD: -1000.0,
                       C.GL_TEXTURE_MAX_LOD: 1000.0, C.GL_TEXTURE_BASE_LEVEL: 0,
                       C.GL_TEXTURE_MAX_LEVEL: 1000, C.GL_GENERATE_MIPMAP: 0}
        # (face target, level) -> Image
        self.images: dict[tuple[int, int], Image] = {}
        self.version = 0   # bumped by every change (the draw's cached Texture2D)


class Image:
    """One level: internal format as given, its base format, size, border, texels."""

    def __init__(self, internal: int, width: int, height: int, border: int,
                 texels: np.ndarray, depth: int = 1, bits: tuple | None = None) -> None:
        self.internal, self.base = internal, INTERNAL_FORMATS[internal][0]
        # bits per RGBA channel as stored (storage_bits); texels hold v / (2^b − 1)
        self.bits = storage_bits(internal) if bits is None else bits
        self.width, self.height, self.border, self.depth = width, height, border, depth
        # (height, width, 4) float32, row 0 = bottom; a 3D image: its depth slices one
        # above the other, (depth·height, width, 4), slice 0 first
        self.texels = texels


class _UnitTextures:
    """One texture unit's bindings and environment (§3.8.13, Table 6.22)."""

    def __init__(self) -> None:
        self.bound = dict.fromkeys(TARGETS, 0)
        self.env_mode = C.GL_MODULATE
        self.env_color = (0.0, 0.0, 0.0, 0.0)
        self.lod_bias = 0.0
        self.combine = dict(COMBINE_DEFAULTS)


def _unit_field(name: str):
    def get(self):
        return getattr(self.unit(self.active), name)

    def put(self, value) -> None:
        setattr(self.unit(self.active), name, value)
    return property(get, put)


class TextureState:
    """The context's texture objects, and per texture unit the bindings and environment;
    ``bound``, ``env_mode``, ... are the active unit's (glActiveTexture,
    phong.gl._multitex)."""

    def __init__(self) -> None:
        self.objects: dict[int, Texture] = {}
        self.generated: set[int] = set()
        self.max_name = 0   # names are handed out above the highest ever used (Mesa)
        self.defaults = {t: Texture(t) for t in TARGETS}
        self.active = 0
        self.units: dict[int, _UnitTextures] = {0: _UnitTextures()}

    def unit(self, u: int) -> _UnitTextures:
        x = self.units.get(u)
        if x is None:
            x = self.units[u] = _UnitTextures()
        return x

    bound = _unit_field("bound")
    env_mode = _unit_field("env_mode")
    env_color = _unit_field("env_color")
    lod_bias = _unit_field("lod_bias")
    combine = _unit_field("combine")

    def current(self, target: int, u: int | None = None) -> Texture:
        name = (self.bound if u is None else self.unit(u).bound)[target]
        return self.defaults[target] if name == 0 else self.objects[name]


def state(ctx) -> TextureState:
    st = getattr(ctx, "_textures", None)
    if st is None:
        st = ctx._textures = TextureState()
        mt = getattr(ctx, "_multitex", None)   # the active unit (phong.gl._multitex)
        st.active = 0 if mt is None else mt.active
    return st


_enum = enum_arg  # phong.gl._errors


def _names(textures) -> list[int]:
    if isinstance(textures, (int, np.integer)):
        return [int(textures)]
    return [int(t) for t in np.asarray(textures).reshape(-1)]


# ---------------------------------------------------------------------------
# Objects (GL 2.1 §3.8.12).


def glGenTextures(ctx, n):
    n = int(n)
    if n < 0:
        raise ValueError("negative dimensions are not allowed")
    st = state(ctx)
    out = list(range(st.max_name + 1, st.max_name + 1 + n))
    st.max_name += n
    st.generated.update(out)
    arr = np.array(out, dtype=np.uint32)
    return arr[0] if n == 1 else arr


def glDeleteTextures(ctx, *args):
    textures = args[-1]   # (n, textures) or PyOpenGL's (textures)
    st = state(ctx)
    for name in _names(textures):
        if name == 0:
            continue
        st.objects.pop(name, None)
        st.generated.discard(name)
        for unit in st.units.values():   # unbound from every unit (§3.8.12)
            for t, b in unit.bound.items():
                if b == name:
                    unit.bound[t] = 0


def glIsTexture(ctx, texture):
    return int(int(texture) in state(ctx).objects)


def glBindTexture(ctx, target, texture):
    target = _enum(target, TARGETS)
    name = int(texture)
    st = state(ctx)
    if name != 0:
        obj = st.objects.get(name)
        if obj is None:
            st.objects[name] = Texture(target)   # a name never generated: created here
            st.max_name = max(st.max_name, name)
        elif obj.target != target:
            raise Fail(GL_INVALID_OPERATION)
    st.bound[target] = name


def glPrioritizeTextures(ctx, *args):
    textures, priorities = args[-2], args[-1]
    st = state(ctx)
    for name, p in zip(_names(textures), np.asarray(priorities, np.float64).reshape(-1),
                       strict=False):
        if name in st.objects:
            st.objects[name].params[C.GL_TEXTURE_PRIORITY] = min(max(float(p), 0.0), 1.0)


def glAreTexturesResident(ctx, *args):
    textures = args[0] if len(args) == 1 else args[1]
    names = _names(textures)
    st = state(ctx)
    if any(n == 0 or n not in st.objects for n in names):
        raise Fail(GL_INVALID_VALUE)
    return 1


# ---------------------------------------------------------------------------
# Images (GL 2.1 §3.8.1): unpack, convert, store.


def unpack_raw(ctx, pixels, width: int, height: int, ncomp: int, dtype) -> np.ndarray:
    """The client's pixels as (height, width, ncomp) of their own type, under
    GL_UNPACK_ALIGNMENT / ROW_LENGTH / SKIP_PIXELS / SKIP_ROWS and GL_UNPACK_SWAP_BYTES
    (each element of 2 or 4 bytes byte-reversed: a component, or a packed pixel's whole
    integer; GL 2.1 §3.6.4)."""
    dtype = np.dtype(dtype)
    ps = ctx.misc
    align = int(ps.get(("pixelstore", C.GL_UNPACK_ALIGNMENT), 4))
    row_len = int(ps.get(("pixelstore", C.GL_UNPACK_ROW_LENGTH), 0)) or width
    skip_px = int(ps.get(("pixelstore", C.GL_UNPACK_SKIP_PIXELS), 0))
    skip_rows = int(ps.get(("pixelstore", C.GL_UNPACK_SKIP_ROWS), 0))
    group = ncomp * dtype.itemsize
    stride = -(-row_len * group // align) * align if dtype.itemsize < align else row_len * group
    raw = (np.frombuffer(pixels, np.uint8) if isinstance(pixels, (bytes, bytearray))
           else np.frombuffer(cv.raw_array(pixels, dtype).tobytes(), np.uint8))
    need = (skip_rows + height - 1) * stride + (skip_px + width) * group if height else 0
    if raw.size < need:
        # GL would read past the client's array (a tightly packed RGB image under the
        # default 4-byte alignment): the missing bytes read as 0 here
        raw = np.concatenate([raw, np.zeros(need - raw.size, np.uint8)])
    out = np.empty((height, width, ncomp), dtype)
    for j in range(height):   # one row at a time (a texture upload, not a render path)
        start = (skip_rows + j) * stride + skip_px * group
        out[j] = raw[start:start + width * group].view(dtype).reshape(width, ncomp)
    if dtype.itemsize > 1 and ps.get(("pixelstore", C.GL_UNPACK_SWAP_BYTES), 0):
        out = out.byteswap()
    return out


def unpack_packed(ctx, pixels, width: int, height: int, type_: int,
                  exact: bool = False) -> np.ndarray:
    """The client's pixels of a packed type (GL 2.1 §3.6.4, Tables 3.5–3.7: one unsigned
    integer per pixel, the first component in the most significant field, or the least
    for the _REV types) as (height, width, components) float64, each component as the
    8-bit value Mesa unpacks it to, / 255: a 5- or 6-bit field replicates its top bits
    (x << (8 − b) | x >> (2b − 8)), the others round x·255 / (2^b − 1) in float32
    (measured over every 16-bit value: docs/GL-SEMANTICS.md §18)."""
    from phong.gl._pixels import PACKED

    dtype, fields, rev = PACKED[type_]
    v = unpack_raw(ctx, pixels, width, height, 1, dtype)[..., 0].astype(np.uint64)
    comps, xs = [], []
    shift = sum(fields)
    for b in fields:
        shift -= b
        x = (v >> np.uint64(shift)) & np.uint64((1 << b) - 1)
        if exact:   # a texture of more or fewer bits than 8 takes the field as it is
            comps.append(x.astype(np.float64) / ((1 << b) - 1))
            xs.append(x.astype(np.int64))
            continue
        if b in (5, 6):
            c8 = (x << np.uint64(8 - b)) | (x >> np.uint64(2 * b - 8))
        else:
            c = x.astype(np.float32) * (np.float32(1) / np.float32((1 << b) - 1))
            c8 = np.floor(c * np.float32(255) + np.float32(0.5))
        comps.append(c8.astype(np.float64) / 255.0)
    if rev:
        comps, xs, fields = comps[::-1], xs[::-1], fields[::-1]
    if exact:   # the fields themselves too, for _to_rgba's widening (§27)
        return _Unsigned(np.stack(comps, -1), np.stack(xs, -1), tuple(fields))
    return np.stack(comps, -1)


def _unpack(ctx, pixels, width: int, height: int, fmt: int, type_: int,
            bits: tuple = (8, 8, 8, 8)) -> np.ndarray:
    """The client's pixels as (height, width, components) float64 in [0, 1] (integers
    normalized, Table 2.9; floats as given) for a texture of ``bits``."""
    ncomp = len(_FORMATS[fmt].replace("BGR", "RGB"))
    if type_ in _PACKED:
        return unpack_packed(ctx, pixels, width, height, type_,
                             exact=any(b not in (0, 8) for b in bits))
    out = unpack_raw(ctx, pixels, width, height, ncomp, _TYPES[type_])
    if out.dtype.kind == "f":
        if any(b not in (0, 8) for b in bits):   # floats round straight to b bits (§27)
            return _Unsigned(out.astype(np.float64), None, 0)
        return out.astype(np.float64)
    if out.dtype.kind == "i":   # max(c / (2^(b−1) − 1), −1): Mesa's texstore (measured, §25)
        return np.maximum(out / float(np.iinfo(out.dtype).max), -1.0)
    norm = cv.normalize_int_array(out.reshape(-1, ncomp)).reshape(height, width, ncomp)
    if any(b > 8 for b in bits) and out.dtype.itemsize < 4:
        # unsigned integers into a wider texel replicate their bits (§27): keep them
        return _Unsigned(norm, out, 8 * out.dtype.itemsize)
    return norm


class _Unsigned(np.ndarray):
    """Normalized components that remember the unsigned integers they came from (``raw``,
    of ``src_bits`` bits), for _to_rgba's widening."""

    def __new__(cls, norm: np.ndarray, raw: np.ndarray, src_bits: int):
        obj = np.asarray(norm).view(cls)
        obj.raw, obj.src_bits = raw, src_bits
        return obj


def _to_rgba(comp: np.ndarray, fmt: int, base: int, bits: tuple = (8, 8, 8, 8)) -> np.ndarray:
    """Client components → RGBA (GL 2.1 §3.6.4: missing colour 0, missing alpha 1;
    luminance to R = G = B), then the internal format's base channels (Table 3.15),
    clamped and quantized to the texture's ``bits`` per channel as llvmpipe holds them
    (8 bits by default)."""
    h, w = comp.shape[:2]
    rgba = np.zeros((h, w, 4))
    rgba[..., 3] = 1.0
    for i, ch in enumerate(_FORMATS[fmt].replace("BGR", "ZYX")):
        idx = {"R": [0], "G": [1], "B": [2], "A": [3], "L": [0, 1, 2], "Z": [2], "Y": [1],
               "X": [0]}[ch]
        rgba[..., idx] = comp[..., i:i + 1]
    raw, src_bits = getattr(comp, "raw", None), getattr(comp, "src_bits", None)
    from_float = src_bits == 0
    packed = isinstance(src_bits, tuple)   # a packed type's fields, each its own width
    comp = np.asarray(comp)
    if raw is not None:   # the client's integers in the same layout (widening, §27)
        iv = np.zeros((h, w, 4), np.int64)
        sb = [8, 8, 8, 8]
        for i, ch in enumerate(_FORMATS[fmt].replace("BGR", "ZYX")):
            idx = {"R": [0], "G": [1], "B": [2], "A": [3], "L": [0, 1, 2], "Z": [2], "Y": [1],
                   "X": [0]}[ch]
            iv[..., idx] = raw[..., i:i + 1]
            for k in idx:
                sb[k] = src_bits[i] if packed else src_bits
        if "A" not in _FORMATS[fmt]:
            sb[3] = sb[0]
            iv[..., 3] = (1 << sb[3]) - 1
    keep = _BASE[base]
    if keep == "A":
        rgba[..., :3] = 0.0
    elif keep in ("L", "LA", "I"):
        rgba[..., 1] = rgba[..., 2] = rgba[..., 0]
        if keep == "L":
            rgba[..., 3] = 1.0
        elif keep == "I":
            rgba[..., 3] = rgba[..., 0]
    elif keep == "RGB":
        rgba[..., 3] = 1.0
    # to 8 bits as Mesa's texstore does: the product c · 255.0f in float32 (0.9 → 229.5
    # → 230), rounded to nearest, halves to even (lrintf: 152.5 → 152; measured, §27)
    c = np.clip(rgba, 0.0, 1.0)
    c8 = np.rint(c.astype(np.float32) * np.float32(255.0))
    out = (c8.astype(np.float64) / 255.0).astype(np.float32)
    for k, b in enumerate(bits):
        if b in (0, 8):
            continue
        # other widths: the nearest of 2^b levels (§27), kept as v / (2^b − 1); an
        # unsigned integer of fewer bits given as RGBA / BGRA replicates its bits
        # (EXTEND_NORMALIZED_INT; measured: other client formats go through float)
        m = float((1 << b) - 1)
        src = {"I": 0, "L": 0, "LA": 0 if k < 3 else 3}.get(keep, k)
        if raw is not None and not packed and sb[src] < b and fmt in (C.GL_RGBA, C.GL_BGRA):
            x, n = iv[..., src], sb[src]
            v = np.zeros_like(x)
            have = 0
            while have < b:   # the n-bit value repeated down from bit b − 1
                sh = b - n - have
                v |= (x << sh) if sh >= 0 else (x >> -sh)
                have += n
            out[..., k] = (v / m).astype(np.float32)
            continue
        # through the 8-bit value (measured: integers, and floats given as other than
        # RGBA / BGRA, round to 8 bits first)
        if b < 8 and (not from_float or fmt not in (C.GL_RGBA, C.GL_BGRA)):
            out[..., k] = (np.rint(c8[..., k] * (m / 255.0)) / m).astype(np.float32)
            continue
        if from_float or packed:   # util's pack: (int)(f · (2^b − 1) + 0.5f), float32
            f = c[..., k].astype(np.float32)
            if packed:   # (the field as float first: x · (1 / (2^n − 1)))
                n = sb[src] if raw is not None else 8
                f = (iv[..., src].astype(np.float32)
                     * (np.float32(1) / np.float32((1 << n) - 1))).astype(np.float32)
            v = np.floor(f * np.float32(m) + np.float32(0.5))
            out[..., k] = (v / m).astype(np.float32)
            continue
        out[..., k] = (np.rint(c[..., k] * m) / m).astype(np.float32)
    return out


def _check_image(target, level, internal, width, height, border, fmt, type_, targets):
    target = _enum(target, targets)
    try:
        type_ = int(type_)
    except (TypeError, ValueError):
        raise Fail(GL_INVALID_ENUM) from None
    if type_ not in _TYPES and type_ not in _PACKED:
        raise KeyError(type_)   # PyOpenGL's image converter refuses it before GL sees it
    fmt = _enum(fmt, _FORMATS)
    # Table 3.8: a 3-component packed type takes GL_RGB only, a 4-component one GL_RGBA
    # or GL_BGRA (GL_BGR too is GL_INVALID_OPERATION, as Mesa)
    if type_ in _PACKED and fmt not in ((C.GL_RGB,) if _PACKED[type_] == 3
                                        else (C.GL_RGBA, C.GL_BGRA)):
        raise Fail(GL_INVALID_OPERATION)
    level, width, height, border = int(level), int(width), int(height), int(border)
    if internal is not None and int(internal) not in INTERNAL_FORMATS:
        raise Fail(GL_INVALID_VALUE)
    if level < 0 or border not in (0, 1):
        raise Fail(GL_INVALID_VALUE)
    limit = MAX_TEXTURE_SIZE + 2 * border
    if not (0 <= width <= limit and 0 <= height <= limit):
        raise Fail(GL_INVALID_VALUE)
    return target, level, width, height, border, fmt, type_


# one level from the one above, as llvmpipe's mipmap blit (the core renderer's mipmaps too)
_halve_linear = halve_linear


# --- compressed images (§27): Mesa's encoders for the images it compresses itself

def _encode(fmt: int, texels: np.ndarray) -> np.ndarray:
    """The blocks of ``fmt`` (one of _pack.KIND) Mesa makes of an image's texels ((h, w, 4)
    float32 RGBA holding 8-bit values, as phong stores them)."""
    t8 = np.rint(np.asarray(texels, np.float32) * np.float32(255.0)).astype(np.uint8)
    return _pack.pack(t8, _pack.KIND[fmt])


def _store_encoded(ctx, target: int, level: int, fmt: int, width: int, height: int,
                   texels: np.ndarray) -> None:
    """Level ``level`` of ``target`` as Mesa stores an uncompressed image given a
    compressed internal format: encoded as ``fmt``, then held as those blocks decode."""
    store_compressed(ctx, target, level, fmt, width, height, _encode(fmt, texels))


def _compressed_sub_image(ctx, target: int, level: int, img, x: int, y: int, width: int,
                          height: int, part: np.ndarray) -> bool:
    """glTexSubImage2D into a compressed image as Mesa does it: the region (offsets
    multiples of 4, the size too unless it reaches the image's edge, else
    GL_INVALID_OPERATION) encoded and its blocks replaced. False for a format Mesa
    encodes and phong does not (the signed RGTC / LATC)."""
    fmt = img.compressed[0]
    if fmt not in _pack.KIND:
        return False
    if x % 4 or y % 4 or (width % 4 and x + width != img.width) \
            or (height % 4 and y + height != img.height):
        raise Fail(GL_INVALID_OPERATION)
    grid = _compressed._blocks(img.compressed[1].copy(), fmt, img.width, img.height)
    new = _compressed._blocks(_encode(fmt, part), fmt, width, height)
    grid[y // 4:y // 4 + new.shape[0], x // 4:x // 4 + new.shape[1]] = new
    store_compressed(ctx, target, level, fmt, img.width, img.height, grid.reshape(-1))
    return True


def compressed_image(fmt: int, width: int, height: int, blocks: np.ndarray):
    """A texture image holding ``blocks`` of ``fmt``: their decoded texels, the blocks
    kept for glGetCompressedTexImage."""
    n_bytes, base, sizes = _compressed.FORMATS[fmt]
    rgba8 = _compressed.decode(fmt, blocks, width, height)
    texels = (rgba8.astype(np.float64) / 255.0).astype(np.float32)
    img = Image(C.GL_RGBA, width, height, 0, texels)
    img.internal, img.base = fmt, base
    img.compressed = (fmt, blocks.copy())
    img.report_sizes = sizes
    if fmt == _compressed.LATC2:
        img.readback = _compressed.decode(fmt, blocks, width, height, util=True)
    return img


def store_compressed(ctx, target: int, level: int, fmt: int, width: int, height: int,
                     blocks: np.ndarray) -> None:
    """Level ``level`` of ``target`` as ``blocks`` of ``fmt`` (decoded, the blocks kept)."""
    tex = state(ctx).current(C.GL_TEXTURE_CUBE_MAP if target in _CUBE_FACES else target)
    tex.images[(target, level)] = compressed_image(fmt, width, height, blocks)
    _generate_mipmap(tex, target, level)
    tex.version += 1


def _box_halve(t8: np.ndarray, w: int, h: int) -> np.ndarray:
    """One level (h, w, 4) uint8 of the one above, as Mesa's software mipmap generator
    (mipmap.c, do_row: the 2×2 sum divided by 4, truncated; a side that stays the same
    pairs each texel with itself, an odd side drops its last texel)."""
    a = t8.astype(np.int64)
    sh, sw = a.shape[:2]
    rows0 = np.arange(h) * (2 if sh > h else 1)
    rows1 = rows0 + (1 if sh > h else 0)
    cols0 = np.arange(w) * (2 if sw > w else 1)
    cols1 = cols0 + (1 if sw > w else 0)
    s = (a[rows0][:, cols0] + a[rows0][:, cols1] + a[rows1][:, cols0] + a[rows1][:, cols1])
    return (s // 4).astype(np.uint8)


def _compressed_mipmaps(tex, target: int, level: int, img) -> bool:
    """GL_GENERATE_MIPMAP below a compressed image as Mesa makes the levels: the image
    decoded, halved by _box_halve level after level, each level encoded in the image's
    format. False for a format phong does not encode (the signed RGTC / LATC)."""
    fmt = img.compressed[0]
    if fmt not in _pack.KIND:
        return False
    t8 = getattr(img, "readback", None)   # (LATC2: Mesa's readback decoder, not sampling's)
    if t8 is None:   # the decoded texels compressed_image already holds
        t8 = np.rint(img.texels * 255.0).astype(np.uint8)
    w, h = img.width, img.height
    while (w > 1 or h > 1) and level < tex.params[C.GL_TEXTURE_MAX_LEVEL]:
        w, h, level = max(w // 2, 1), max(h // 2, 1), level + 1
        t8 = _box_halve(t8, w, h)
        blocks = _pack.pack(t8, _pack.KIND[fmt])
        tex.images[(target, level)] = compressed_image(fmt, w, h, blocks)
    return True


def _generate_mipmap(tex: Texture, target: int, level: int) -> None:
    """GL_GENERATE_MIPMAP (GL 2.1 §3.8.8): a change to the base level rebuilds every
    level below it down to 1×1 (or GL_TEXTURE_MAX_LEVEL)."""
    if target not in (C.GL_TEXTURE_1D, C.GL_TEXTURE_2D, C.GL_TEXTURE_3D, *_CUBE_FACES) \
            or not tex.params[C.GL_GENERATE_MIPMAP] \
            or level != tex.params[C.GL_TEXTURE_BASE_LEVEL]:
        return
    img = tex.images[(target, level)]
    if target == C.GL_TEXTURE_3D:
        _generate_mipmap_3d(tex, img, level)
        return
    if getattr(img, "compressed", None) is not None \
            and _compressed_mipmaps(tex, target, level, img):
        return   # Mesa's software path for compressed levels (§27)
    t8 = np.rint(img.texels * 255.0).astype(np.uint8)
    w, h = img.width, img.height
    while (w > 1 or h > 1) and level < tex.params[C.GL_TEXTURE_MAX_LEVEL]:
        w, h, level = max(w // 2, 1), max(h // 2, 1), level + 1
        t8 = _halve_linear(t8, w, h)
        tex.images[(target, level)] = Image(img.internal, w, h, 0,
                                            (t8.astype(np.float64) / 255.0).astype(np.float32))


def _halve_3d(t8: np.ndarray, wd: int, hd: int, dd: int) -> np.ndarray:
    """One 3D level (dd, hd, wd, 4) uint8 from the one above (d, h, w, 4), as llvmpipe's
    mipmap blit samples a 3D texture: each slice's 2D GL_LINEAR (_halve_linear), then
    the 8.8 lerp between the two slices at the destination slice's centre r (lerp_3d;
    clamped to the edge): measured, docs/GL-SEMANTICS.md §18."""
    planes = np.stack([_halve_linear(sl, wd, hd) for sl in t8]).astype(np.int64)
    ns = t8.shape[0]
    c = (np.arange(dd, dtype=np.float32) + np.float32(0.5)) / np.float32(dd)
    u = np.rint(c * np.float32(ns * 256)).astype(np.int64) - 128
    ka, kb, fr = np.clip(u >> 8, 0, ns - 1), np.clip((u >> 8) + 1, 0, ns - 1), u & 255
    a, b = planes[ka], planes[kb]
    return (a + ((fr[:, None, None, None] * (b - a) + 128) >> 8)).astype(np.uint8)


def _generate_mipmap_3d(tex: Texture, img: Image, level: int) -> None:
    t8 = np.rint(img.texels * 255.0).astype(np.uint8).reshape(img.depth, img.height,
                                                              img.width, 4)
    w, h, d = img.width, img.height, img.depth
    while (w > 1 or h > 1 or d > 1) and level < tex.params[C.GL_TEXTURE_MAX_LEVEL]:
        w, h, d, level = max(w // 2, 1), max(h // 2, 1), max(d // 2, 1), level + 1
        t8 = _halve_3d(t8, w, h, d)
        texels = (t8.reshape(d * h, w, 4).astype(np.float64) / 255.0).astype(np.float32)
        tex.images[(C.GL_TEXTURE_3D, level)] = Image(img.internal, w, h, 0, texels, depth=d)


def glTexImage2D(ctx, target, level, internalformat, width, height, border, format, type,
                 pixels=None):
    target, level, width, height, border, fmt, type_ = _check_image(
        target, level, internalformat, width, height, border, format, type,
        (*_IMAGE_TARGETS_2D, C.GL_PROXY_TEXTURE_2D))
    if target == C.GL_PROXY_TEXTURE_2D:
        return
    internal = int(internalformat)
    base = INTERNAL_FORMATS[internal][0]
    bits = storage_bits(internal, fmt, type_)
    if pixels is None:
        texels = np.zeros((height, width, 4), np.float32)
    else:
        texels = _to_rgba(_unpack(ctx, pixels, width, height, fmt, type_, bits), fmt, base,
                          bits)
    if border:   # Mesa strips a border: the image is the inner (w − 2) × (h − 2) texels
        texels = texels[1:-1, 1:-1].copy()
        width, height, border = max(width - 2, 0), max(height - 2, 0), 0
    if internal in _compressed.GENERIC:   # Mesa compresses (§27)
        _store_encoded(ctx, target, level, _compressed.GENERIC[internal], width, height,
                       texels)
        return
    tex = state(ctx).current(C.GL_TEXTURE_CUBE_MAP if target in _CUBE_FACES else target)
    tex.images[(target, level)] = Image(internal, width, height, border, texels, bits=bits)
    _generate_mipmap(tex, target, level)
    tex.version += 1


def glTexImage1D(ctx, target, level, internalformat, width, border, format, type,
                 pixels=None):
    target, level, width, _h, border, fmt, type_ = _check_image(
        target, level, internalformat, width, 1, border, format, type,
        (C.GL_TEXTURE_1D, C.GL_PROXY_TEXTURE_1D))
    if target == C.GL_PROXY_TEXTURE_1D:
        return
    internal = int(internalformat)
    base = INTERNAL_FORMATS[internal][0]
    bits = storage_bits(internal, fmt, type_)
    texels = (np.zeros((1, width, 4), np.float32) if pixels is None else
              _to_rgba(_unpack(ctx, pixels, width, 1, fmt, type_, bits), fmt, base, bits))
    if border:   # stored without the border, as 2D images (Mesa)
        texels = texels[:, 1:-1].copy()
        width, border = max(width - 2, 0), 0
    tex = state(ctx).current(C.GL_TEXTURE_1D)
    tex.images[(target, level)] = Image(internal, width, 1, border, texels, bits=bits)
    _generate_mipmap(tex, target, level)
    tex.version += 1


MAX_3D_TEXTURE_SIZE = 2048   # llvmpipe's GL_MAX_3D_TEXTURE_SIZE


def glTexImage3D(ctx, target, level, internalformat, width, height, depth, border, format,
                 type, pixels=None):
    """A 3D image (GL 2.1 §3.8.1): ``depth`` slices of width × height, unpacked as one
    image of height·depth rows (GL_UNPACK_IMAGE_HEIGHT and SKIP_IMAGES at their defaults
    0)."""
    d = int(depth)
    border_ = int(border)
    if not 0 <= d <= MAX_3D_TEXTURE_SIZE + 2 * border_ or int(width) > MAX_3D_TEXTURE_SIZE \
            + 2 * border_ or int(height) > MAX_3D_TEXTURE_SIZE + 2 * border_:
        _enum(target, (C.GL_TEXTURE_3D, C.GL_PROXY_TEXTURE_3D))
        raise Fail(GL_INVALID_VALUE)
    target, level, width, hd, border, fmt, type_ = _check_image(
        target, level, internalformat, width, int(height) * d, border, format, type,
        (C.GL_TEXTURE_3D, C.GL_PROXY_TEXTURE_3D))
    if target == C.GL_PROXY_TEXTURE_3D:
        return
    height = int(height)
    internal = int(internalformat)
    base = INTERNAL_FORMATS[internal][0]
    bits = storage_bits(internal, fmt, type_)
    texels = (np.zeros((hd, width, 4), np.float32) if pixels is None else
              _to_rgba(_unpack(ctx, pixels, width, hd, fmt, type_, bits), fmt, base, bits))
    if border:   # stored without the border (Mesa), as the other targets
        texels = texels.reshape(d, height, width, 4)[1:-1, 1:-1, 1:-1]
        width, height, d = max(width - 2, 0), max(height - 2, 0), max(d - 2, 0)
        texels = np.ascontiguousarray(texels).reshape(d * height, width, 4)
        border = 0
    tex = state(ctx).current(C.GL_TEXTURE_3D)
    tex.images[(target, level)] = Image(internal, width, height, border, texels, depth=d,
                                                bits=bits)
    _generate_mipmap(tex, target, level)
    tex.version += 1


def glTexSubImage3D(ctx, target, level, xoffset, yoffset, zoffset, width, height, depth,
                    format, type, pixels):
    d = int(depth)
    target, level, width, _hd, _b, fmt, type_ = _check_image(
        target, level, None, width, int(height) * max(d, 0), 0, format, type,
        (C.GL_TEXTURE_3D,))
    height = int(height)
    tex = state(ctx).current(C.GL_TEXTURE_3D)
    img = tex.images.get((target, level))
    if img is None:
        raise Fail(GL_INVALID_OPERATION)
    x, y, z = int(xoffset), int(yoffset), int(zoffset)
    if min(x, y, z, d, height) < 0 or x + width > img.width or y + height > img.height \
            or z + d > img.depth:
        raise Fail(GL_INVALID_VALUE)
    part = _to_rgba(_unpack(ctx, pixels, width, height * d, fmt, type_, img.bits), fmt,
                    img.base, img.bits)
    vol = img.texels.reshape(img.depth, img.height, img.width, 4)
    vol[z:z + d, y:y + height, x:x + width] = part.reshape(d, height, width, 4)
    _generate_mipmap(tex, target, level)
    tex.version += 1


def glCopyTexSubImage3D(ctx, target, level, xoffset, yoffset, zoffset, x, y, width, height):
    target, level, width, height, _b, _f, _t = _check_image(
        target, level, None, width, height, 0, C.GL_RGBA, C.GL_UNSIGNED_BYTE,
        (C.GL_TEXTURE_3D,))
    tex = state(ctx).current(C.GL_TEXTURE_3D)
    img = tex.images.get((target, level))
    if img is None:
        raise Fail(GL_INVALID_OPERATION)
    xo, yo, zo = int(xoffset), int(yoffset), int(zoffset)
    if min(xo, yo, zo) < 0 or xo + width > img.width or yo + height > img.height \
            or zo >= img.depth:
        raise Fail(GL_INVALID_VALUE)
    part = _to_rgba(_framebuffer_rgba(ctx, int(x), int(y), width, height), C.GL_RGBA, img.base,
                    img.bits)
    vol = img.texels.reshape(img.depth, img.height, img.width, 4)
    vol[zo, yo:yo + height, xo:xo + width] = part
    _generate_mipmap(tex, target, level)
    tex.version += 1


def glCopyTexImage1D(ctx, target, level, internalformat, x, y, width, border):
    _enum(target, (C.GL_TEXTURE_1D,))
    _enum(internalformat, INTERNAL_FORMATS)
    target, level, width, _h, border, _f, _t = _check_image(
        target, level, internalformat, width, 1, border, C.GL_RGBA, C.GL_UNSIGNED_BYTE,
        (C.GL_TEXTURE_1D,))
    internal = int(internalformat)
    texels = _to_rgba(_framebuffer_rgba(ctx, int(x), int(y), width, 1), C.GL_RGBA,
                      INTERNAL_FORMATS[internal][0], storage_bits(internal))
    if border:
        texels = texels[:, 1:-1].copy()
        width, border = max(width - 2, 0), 0
    tex = state(ctx).current(C.GL_TEXTURE_1D)
    tex.images[(target, level)] = Image(internal, width, 1, border, texels)
    _generate_mipmap(tex, target, level)
    tex.version += 1


def glCopyTexSubImage1D(ctx, target, level, xoffset, x, y, width):
    target, level, width, _h, _b, _f, _t = _check_image(
        target, level, None, width, 1, 0, C.GL_RGBA, C.GL_UNSIGNED_BYTE, (C.GL_TEXTURE_1D,))
    tex = state(ctx).current(C.GL_TEXTURE_1D)
    img = tex.images.get((target, level))
    if img is None:
        raise Fail(GL_INVALID_OPERATION)
    xo = int(xoffset)
    if xo < 0 or xo + width > img.width:
        raise Fail(GL_INVALID_VALUE)
    img.texels[:, xo:xo + width] = _to_rgba(_framebuffer_rgba(ctx, int(x), int(y), width, 1),
                                            C.GL_RGBA, img.base,
                    img.bits)
    _generate_mipmap(tex, target, level)
    tex.version += 1


def glTexSubImage1D(ctx, target, level, xoffset, width, format, type, pixels):
    target, level, width, _h, _b, fmt, type_ = _check_image(
        target, level, None, width, 1, 0, format, type, (C.GL_TEXTURE_1D,))
    tex = state(ctx).current(C.GL_TEXTURE_1D)
    img = tex.images.get((target, level))
    if img is None:
        raise Fail(GL_INVALID_OPERATION)
    x = int(xoffset)
    if x < 0 or x + width > img.width:
        raise Fail(GL_INVALID_VALUE)
    img.texels[:, x:x + width] = _to_rgba(_unpack(ctx, pixels, width, 1, fmt, type_, img.bits),
                                          fmt, img.base, img.bits)
    _generate_mipmap(tex, target, level)
    tex.version += 1


def glTexSubImage2D(ctx, target, level, xoffset, yoffset, width, height, format, type,
                    pixels):
    target, level, width, height, _b, fmt, type_ = _check_image(
        target, level, None, width, height, 0, format, type, _IMAGE_TARGETS_2D)
    tex = state(ctx).current(C.GL_TEXTURE_CUBE_MAP if target in _CUBE_FACES else target)
    img = tex.images.get((target, level))
    if img is None:
        raise Fail(GL_INVALID_OPERATION)
    x, y = int(xoffset), int(yoffset)
    if x < -img.border or y < -img.border or x + width > img.width - img.border \
            or y + height > img.height - img.border:
        raise Fail(GL_INVALID_VALUE)
    part = _to_rgba(_unpack(ctx, pixels, width, height, fmt, type_, img.bits), fmt, img.base,
                    img.bits)
    if getattr(img, "compressed", None) is not None:
        if _compressed_sub_image(ctx, target, level, img, x, y, width, height, part):
            return   # re-encoded as Mesa does (§27)
        from phong.gl import _missing

        _missing.warn_once("glTexSubImage2D into a signed RGTC / LATC texture",
                           "Mesa re-encodes the blocks, phong stores the texels as given and "
                           "keeps the old blocks for glGetCompressedTexImage")
    img.texels[y + img.border:y + img.border + height,
               x + img.border:x + img.border + width] = part
    _generate_mipmap(tex, target, level)
    tex.version += 1


# ---------------------------------------------------------------------------
# Parameters (GL 2.1 §3.8.4) and the environment (§3.8.13).

_PARAM_VALUES = {C.GL_TEXTURE_WRAP_S: _WRAPS, C.GL_TEXTURE_WRAP_T: _WRAPS,
                 C.GL_TEXTURE_WRAP_R: _WRAPS, C.GL_TEXTURE_MIN_FILTER: _MIN,
                 C.GL_TEXTURE_MAG_FILTER: _MAG}
_PARAM_FLOATS = (C.GL_TEXTURE_PRIORITY, C.GL_TEXTURE_MIN_LOD, C.GL_TEXTURE_MAX_LOD)
_PARAM_LEVELS = (C.GL_TEXTURE_BASE_LEVEL, C.GL_TEXTURE_MAX_LEVEL)


def _tex_parameter(ctx, target, pname, values: np.ndarray, integer: bool) -> None:
    target = _enum(target, TARGETS)
    try:
        pname = int(pname)
    except (TypeError, ValueError):
        raise Fail(GL_INVALID_ENUM) from None
    tex = state(ctx).current(target)
    tex.version += 1
    v = values[0]
    if pname in _PARAM_VALUES:
        tex.params[pname] = _enum(v, _PARAM_VALUES[pname])
    elif pname == C.GL_TEXTURE_BORDER_COLOR:
        c = cv.signed_to_float(values[:4], 32) if integer else values[:4]
        tex.params[pname] = tuple(min(max(float(x), 0.0), 1.0) for x in c)
    elif pname == C.GL_TEXTURE_PRIORITY:
        tex.params[pname] = min(max(float(v), 0.0), 1.0)
    elif pname in _PARAM_FLOATS:
        tex.params[pname] = float(np.float32(v))
    elif pname in _PARAM_LEVELS:
        if float(v) < 0:
            raise Fail(GL_INVALID_VALUE)
        tex.params[pname] = int(v)
    elif pname == C.GL_GENERATE_MIPMAP:
        tex.params[pname] = int(bool(v))
    else:
        raise Fail(GL_INVALID_ENUM)


def _values(params, vector: bool) -> np.ndarray:
    if not vector:
        return np.array([float(params), 0.0, 0.0, 0.0])
    a = cv.as_array(params, np.float64).reshape(-1)
    return a if a.size >= 4 else np.concatenate([a, np.zeros(4 - a.size)])


def glTexParameterf(ctx, target, pname, param):
    _tex_parameter(ctx, target, pname, _values(param, False), False)


def glTexParameteri(ctx, target, pname, param):
    _tex_parameter(ctx, target, pname, _values(param, False), False)


def glTexParameterfv(ctx, target, pname, params):
    _tex_parameter(ctx, target, pname, _values(params, True), False)


def glTexParameteriv(ctx, target, pname, params):
    _tex_parameter(ctx, target, pname, _values(params, True), True)


def _tex_env(ctx, target, pname, values: np.ndarray, integer: bool) -> None:
    try:
        target, pname = int(target), int(pname)
    except (TypeError, ValueError):
        raise Fail(GL_INVALID_ENUM) from None
    st = state(ctx)
    if st.active >= 8:   # no environment beyond the fixed-function units (Mesa: ignored)
        return
    if target == C.GL_TEXTURE_FILTER_CONTROL and pname == C.GL_TEXTURE_LOD_BIAS:
        st.lod_bias = float(np.float32(values[0]))
        return
    if target != C.GL_TEXTURE_ENV:
        raise Fail(GL_INVALID_ENUM)
    if pname == C.GL_TEXTURE_ENV_MODE:
        st.env_mode = _enum(values[0], _ENV_MODES)
    elif pname == C.GL_TEXTURE_ENV_COLOR:
        c = cv.signed_to_float(values[:4], 32) if integer else values[:4]
        st.env_color = tuple(min(max(float(x), 0.0), 1.0) for x in c)
    elif pname in COMBINE_DEFAULTS:
        _set_combine(st, pname, values[0])
    else:
        raise Fail(GL_INVALID_ENUM)


def glTexEnvf(ctx, target, pname, param):
    _tex_env(ctx, target, pname, _values(param, False), False)


def glTexEnvi(ctx, target, pname, param):
    _tex_env(ctx, target, pname, _values(param, False), False)


def glTexEnvfv(ctx, target, pname, params):
    _tex_env(ctx, target, pname, _values(params, True), False)


def glTexEnviv(ctx, target, pname, params):
    _tex_env(ctx, target, pname, _values(params, True), True)


# ---------------------------------------------------------------------------
# Queries.


def _result(values, as_float: bool):
    a = np.asarray(values, dtype=np.float32 if as_float else np.int32)
    return a[0] if a.size == 1 else a


def _parameter_value(ctx, target, pname):
    target = _enum(target, TARGETS)
    tex = state(ctx).current(target)
    try:
        v = tex.params[int(pname)]
    except (KeyError, TypeError, ValueError):
        raise Fail(GL_INVALID_ENUM) from None
    return v


def glGetTexParameterfv(ctx, target, pname, params=None):
    v = _parameter_value(ctx, target, pname)
    return _result(v if isinstance(v, tuple) else [v], True)


def glGetTexParameteriv(ctx, target, pname, params=None):
    v = _parameter_value(ctx, target, pname)
    if isinstance(v, tuple):   # a colour: FLOAT_TO_INT (Table 2.9 inverted)
        return _result(cv.float_to_int(np.asarray(v, np.float64)), False)
    if int(pname) == C.GL_TEXTURE_PRIORITY:   # FLOAT_TO_INT, like a colour
        return _result(cv.float_to_int(np.asarray([v], np.float64)), False)
    if int(pname) in _PARAM_FLOATS:
        return _result([cv.iround(np.asarray([v]))[0]], False)
    return _result([v], False)


def _env_value(ctx, target, pname):
    st = state(ctx)
    target, pname = int(target), int(pname)
    if st.active >= 8:   # beyond the fixed-function units: Mesa reads 0
        return (0.0, 0.0, 0.0, 0.0) if pname == C.GL_TEXTURE_ENV_COLOR else [0]
    if target == C.GL_TEXTURE_FILTER_CONTROL and pname == C.GL_TEXTURE_LOD_BIAS:
        return [st.lod_bias]
    if target != C.GL_TEXTURE_ENV:
        raise Fail(GL_INVALID_ENUM)
    if pname == C.GL_TEXTURE_ENV_MODE:
        return [st.env_mode]
    if pname == C.GL_TEXTURE_ENV_COLOR:
        return st.env_color
    if pname in COMBINE_DEFAULTS:
        return [st.combine[pname]]
    raise Fail(GL_INVALID_ENUM)


def glGetTexEnvfv(ctx, target, pname, params=None):
    return _result(_env_value(ctx, target, pname), True)


def glGetTexEnviv(ctx, target, pname, params=None):
    v = _env_value(ctx, target, pname)
    if isinstance(v, tuple):
        return _result(cv.float_to_int(np.asarray(v, np.float64)), False)
    return _result([round(x) if isinstance(x, float) else x for x in v], False)


_SIZES = {C.GL_TEXTURE_RED_SIZE: "RGB", C.GL_TEXTURE_GREEN_SIZE: "RGB",
          C.GL_TEXTURE_BLUE_SIZE: "RGB", C.GL_TEXTURE_ALPHA_SIZE: "A",
          C.GL_TEXTURE_LUMINANCE_SIZE: "L", C.GL_TEXTURE_INTENSITY_SIZE: "I"}


_SIZE_INDEX = {C.GL_TEXTURE_RED_SIZE: 0, C.GL_TEXTURE_GREEN_SIZE: 1, C.GL_TEXTURE_BLUE_SIZE: 2,
               C.GL_TEXTURE_ALPHA_SIZE: 3, C.GL_TEXTURE_LUMINANCE_SIZE: 4,
               C.GL_TEXTURE_INTENSITY_SIZE: 5}
# GL_TEXTURE_INTERNAL_FORMAT of generic compressed formats Mesa does not compress
_REPORTED = {int(C.GL_COMPRESSED_ALPHA): C.GL_ALPHA, int(C.GL_COMPRESSED_INTENSITY): C.GL_INTENSITY}


def _level_value(ctx, target, level, pname):
    target = _enum(target, (C.GL_TEXTURE_1D, *_IMAGE_TARGETS_2D, C.GL_TEXTURE_3D))
    level, pname = int(level), int(pname)
    if level < 0:
        raise Fail(GL_INVALID_VALUE)
    tex = state(ctx).current(C.GL_TEXTURE_CUBE_MAP if target in _CUBE_FACES else target)
    img = tex.images.get((target, level))
    if pname in (C.GL_TEXTURE_WIDTH, C.GL_TEXTURE_HEIGHT, C.GL_TEXTURE_BORDER,
                 C.GL_TEXTURE_DEPTH):
        if img is None:
            return 0
        return {C.GL_TEXTURE_WIDTH: img.width, C.GL_TEXTURE_HEIGHT: img.height,
                C.GL_TEXTURE_BORDER: img.border, C.GL_TEXTURE_DEPTH: img.depth}[pname]
    if pname == C.GL_TEXTURE_INTERNAL_FORMAT:
        if img is not None and img.internal in _REPORTED:   # as Mesa answers (measured)
            return _REPORTED[img.internal]
        return C.GL_RGBA if img is None else img.internal
    blocks = None if img is None else getattr(img, "compressed", None)
    if pname == C.GL_TEXTURE_COMPRESSED:
        return int(blocks is not None)
    if pname == C.GL_TEXTURE_COMPRESSED_IMAGE_SIZE:
        if blocks is None:
            raise Fail(GL_INVALID_OPERATION)
        return int(blocks[1].size)
    if pname in _SIZES:
        if img is None:
            return 0
        if img.internal in _compressed.FORMATS:   # Mesa's sizes of the block format
            return _compressed.FORMATS[img.internal][2][_SIZE_INDEX[pname]]
        base = _BASE[img.base]
        want = _SIZES[pname]
        has = (base in ("RGB", "RGBA")) if want == "RGB" else (want in base
                                                               if want != "A" else "A" in base)
        if not has:
            return 0
        k = {C.GL_TEXTURE_GREEN_SIZE: 1, C.GL_TEXTURE_BLUE_SIZE: 2,
             C.GL_TEXTURE_ALPHA_SIZE: 3}.get(pname, 0)
        return img.bits[k]   # as stored (§27): RGB5 5, RGBA16 16 ...
    raise Fail(GL_INVALID_ENUM)


def glGetTexLevelParameteriv(ctx, target, level, pname, params=None):
    return np.int32(_level_value(ctx, target, level, pname))


def glGetTexLevelParameterfv(ctx, target, level, pname, params=None):
    return np.float32(_level_value(ctx, target, level, pname))


def state_value(ctx, pname: int):
    """glGet* of the texture bindings: (values, kind) as GL.py's _state_value returns."""
    if pname in _BINDINGS:
        return [state(ctx).bound[_BINDINGS[pname]]], "int"
    if pname == C.GL_MAX_3D_TEXTURE_SIZE:
        return [MAX_3D_TEXTURE_SIZE], "int"
    if pname == C.GL_MAX_CUBE_MAP_TEXTURE_SIZE:
        return [MAX_TEXTURE_SIZE], "int"
    if pname == C.GL_NUM_COMPRESSED_TEXTURE_FORMATS:
        return [len(_compressed.LISTED)], "int"
    if pname == C.GL_COMPRESSED_TEXTURE_FORMATS:
        return list(_compressed.LISTED), "int"
    return None




# ---------------------------------------------------------------------------
# At a draw: the texture the fragment stage applies (GL 2.1 §3.8.10, §3.8.13).

_BASE_NAMES = {C.GL_ALPHA: "alpha", C.GL_LUMINANCE: "luminance",
               C.GL_LUMINANCE_ALPHA: "luminance_alpha", C.GL_INTENSITY: "intensity",
               C.GL_RGB: "rgb", C.GL_RGBA: "rgba"}


def _border_texel(base: int, border) -> tuple[float, float, float, float]:
    """The border colour as a texel of the base format (llvmpipe swizzles it like the
    texels, measured: docs/GL-SEMANTICS.md §14): RGB (R, G, B, 1), LUMINANCE (R, R, R, 1),
    LUMINANCE_ALPHA (R, R, R, A), INTENSITY (R, R, R, R), ALPHA (0, 0, 0, A)."""
    r, g, b, a = border
    return {C.GL_RGB: (r, g, b, 1.0), C.GL_LUMINANCE: (r, r, r, 1.0),
            C.GL_LUMINANCE_ALPHA: (r, r, r, a), C.GL_INTENSITY: (r, r, r, r),
            C.GL_ALPHA: (0.0, 0.0, 0.0, a)}.get(base, (r, g, b, a))


_WRAP_NAMES = {C.GL_REPEAT: "repeat", C.GL_CLAMP: "clamp", C.GL_CLAMP_TO_EDGE: "clamp_to_edge",
               C.GL_CLAMP_TO_BORDER: "clamp_to_border", C.GL_MIRRORED_REPEAT: "mirrored_repeat"}
_ENV_NAMES = {C.GL_MODULATE: "modulate", C.GL_DECAL: "decal", C.GL_BLEND: "blend",
              C.GL_REPLACE: "replace", C.GL_ADD: "add", C.GL_COMBINE: "combine"}
_MIPMAP = (C.GL_NEAREST_MIPMAP_NEAREST, C.GL_LINEAR_MIPMAP_NEAREST,
           C.GL_NEAREST_MIPMAP_LINEAR, C.GL_LINEAR_MIPMAP_LINEAR)


def _chain(tex: Texture, target: int = C.GL_TEXTURE_2D) -> list[Image] | None:
    """The levels a draw samples, or None when the texture is incomplete (§3.8.10): the
    base level (GL_TEXTURE_BASE_LEVEL) alone, or with a mipmap filter every level from
    it down to 1×1 or GL_TEXTURE_MAX_LEVEL, each half the last, in the same format."""
    p = tex.params
    base, top = p[C.GL_TEXTURE_BASE_LEVEL], p[C.GL_TEXTURE_MAX_LEVEL]
    img = tex.images.get((target, base))
    if img is None or img.width == 0 or img.height == 0 or base > top:
        return None
    if p[C.GL_TEXTURE_MIN_FILTER] not in _MIPMAP:
        return [img]
    out = [img]
    w, h, d, level = img.width, img.height, img.depth, base
    while (w > 1 or h > 1 or d > 1) and level < top:
        w, h, d, level = max(w // 2, 1), max(h // 2, 1), max(d // 2, 1), level + 1
        lv = tex.images.get((target, level))
        if lv is None or (lv.width, lv.height, lv.depth) != (w, h, d) \
                or lv.internal != img.internal:
            return None
        out.append(lv)
    return out


def _cube_faces(tex: Texture) -> list[Image] | None:
    """The six base-level faces (+X, −X, +Y, −Y, +Z, −Z) of a cube map, then with a
    mipmap filter those of each level below, or None when it is not cube complete
    (§3.8.10: every face given, square, of one size and internal format; each face's
    chain complete)."""
    p = tex.params
    base = p[C.GL_TEXTURE_BASE_LEVEL]
    faces = [tex.images.get((f, base)) for f in _CUBE_FACES]
    if any(f is None for f in faces):
        return None
    w, internal = faces[0].width, faces[0].internal
    if w == 0 or any(f.width != w or f.height != w or f.internal != internal for f in faces):
        return None
    if p[C.GL_TEXTURE_MIN_FILTER] not in _MIPMAP:
        return faces
    chains = []   # each face's mipmap chain, all the same length
    for f in _CUBE_FACES:
        chain = _chain(tex, f)
        if chain is None or (chains and len(chain) != len(chains[0])):
            return None
        chains.append(chain)
    return [img for level in zip(*chains, strict=True) for img in level]


def _complete(tex: Texture) -> bool:
    return _chain(tex) is not None


_MIN_NAMES = {C.GL_NEAREST: "nearest", C.GL_LINEAR: "linear",
              C.GL_NEAREST_MIPMAP_NEAREST: "nearest_mipmap_nearest",
              C.GL_LINEAR_MIPMAP_NEAREST: "linear_mipmap_nearest",
              C.GL_NEAREST_MIPMAP_LINEAR: "nearest_mipmap_linear",
              C.GL_LINEAR_MIPMAP_LINEAR: "linear_mipmap_linear"}


def _u8_texels(img: Image) -> np.ndarray:
    """The texels as the 8-bit sampler reads them: a channel of fewer than 8 bits
    replicates its top bits (v << (8 − b) | …), as llvmpipe expands RGB565, RGBA4, …;
    more than 8 bits rounds to 8 (llvmpipe samples those in float: §27)."""
    t8 = np.rint(img.texels * 255.0).astype(np.uint8)
    for k, b in enumerate(img.bits):
        if 0 < b < 8:
            v = np.rint(img.texels[..., k] * float((1 << b) - 1)).astype(np.uint32)
            x, have = np.zeros_like(v), 0
            while have < 8:   # the b-bit value repeated down from the top bit
                x |= (v << (8 - b)) >> have
                have += b
            t8[..., k] = (x & 255).astype(np.uint8)
    return t8


def _wide_values(img: Image, bits: tuple) -> np.ndarray:
    """A level's stored values v (h, w, 4) uint16 for Texture2D.wide: v = texel·(2^b − 1)
    per channel of ``bits`` (a channel not stored: its constant 0 or 1)."""
    m = np.array([(1 << b) - 1 if b else 1 for b in bits], np.float64)
    return np.rint(img.texels.astype(np.float64) * m).astype(np.uint16)


def _unit_texture(ctx, st: TextureState, u: int, caps):
    """Unit u's Texture2D for the next draw, or None: its highest-priority enabled target
    (§3.8.16: cube map, 2D, 1D) with a complete texture bound (none leaves the unit off,
    as measured on Mesa: the fragments keep their colour). The levels from
    GL_TEXTURE_BASE_LEVEL on, both filters and the level of detail's bias and clamps
    (§3.8.8, docs/GL-SEMANTICS.md §14)."""
    chain = None
    # the highest-priority enabled target whose texture is complete (Mesa's
    # update_single_texture: an incomplete cube map gives way to a complete 2D texture,
    # measured)
    for target in (C.GL_TEXTURE_CUBE_MAP, C.GL_TEXTURE_3D, C.GL_TEXTURE_2D, C.GL_TEXTURE_1D):
        if caps[target]:
            tex = st.current(target, u)
            chain = (_cube_faces(tex) if target == C.GL_TEXTURE_CUBE_MAP
                     else _chain(tex, target))
            if chain is not None:
                break
    if chain is None:
        return None
    p = tex.params
    unit = st.unit(u)
    env = (unit.env_mode, unit.env_color, unit.lod_bias, tuple(unit.combine.items()))
    cache = tex.__dict__.setdefault("_draws", {})
    cached = cache.get(u)
    if cached is not None and cached[0] == tex.version and cached[1] == env:
        return cached[2]
    from phong.pipeline.fragment import Texture2D

    mag = p[C.GL_TEXTURE_MAG_FILTER]
    minf = p[C.GL_TEXTURE_MIN_FILTER]
    img = chain[0]
    one_d = target == C.GL_TEXTURE_1D
    cube = target == C.GL_TEXTURE_CUBE_MAP
    three = target == C.GL_TEXTURE_3D
    # a texture of more than 8 bits is sampled in float from its stored values (§27)
    wide = img.bits if any(b > 8 for b in img.bits) else ()

    def u8(lv):
        t = _wide_values(lv, wide) if wide else _u8_texels(lv)
        return t.reshape(lv.depth, lv.height, lv.width, 4) if three else t
    if cube:
        chain, faces = [img, *chain[6:]], tuple(u8(f) for f in chain[1:6])
    # llvmpipe samples a cube map's faces clamped to the edge whatever the wrap modes
    # (measured: GL_REPEAT and GL_CLAMP draw as GL_CLAMP_TO_EDGE)
    out = Texture2D(texels=u8(img), base=_BASE_NAMES[img.base],
                    wrap_s="clamp_to_edge" if cube else _WRAP_NAMES[p[C.GL_TEXTURE_WRAP_S]],
                    wrap_t="clamp_to_edge" if one_d or cube
                    else _WRAP_NAMES[p[C.GL_TEXTURE_WRAP_T]],
                    filter="nearest" if mag == C.GL_NEAREST else "linear",
                    env=_ENV_NAMES.get(unit.env_mode, "modulate"), env_color=unit.env_color,
                    border=_border_texel(img.base, p[C.GL_TEXTURE_BORDER_COLOR]),
                    levels=tuple(u8(lv) for lv in chain[1:]),
                    min_filter=_MIN_NAMES[minf],
                    lod_bias=float(np.float32(unit.lod_bias)),
                    min_lod=float(p[C.GL_TEXTURE_MIN_LOD]),
                    max_lod=float(p[C.GL_TEXTURE_MAX_LOD]),
                    combine=_combine_names(unit) if unit.env_mode == C.GL_COMBINE else None,
                    dim=1 if one_d else (6 if cube else (3 if three else 2)),
                    faces=faces if cube else (), wrap_r=_WRAP_NAMES[p[C.GL_TEXTURE_WRAP_R]],
                    wide=wide, narrow=img.bits if any(0 < b < 8 for b in img.bits)
                    and not wide else ())
    cache[u] = (tex.version, env, out)
    return out


def draw_texture(ctx):
    """The pipeline's texture state for the next draw, or None when no unit textures:
    unit 0's Texture2D alone when only unit 0 is enabled, else a tuple of Texture2D / None
    per unit up to the last enabled one (§3.8.16, applied in order)."""
    from phong.gl import _multitex

    units = _multitex.enabled_units(ctx)
    if not units:
        return None
    st = state(ctx)
    if units == [0]:
        return _unit_texture(ctx, st, 0, ctx.caps if _multitex.active(ctx) == 0
                             else _multitex.unit_view(ctx, 0).caps)
    out = tuple(_unit_texture(ctx, st, u, _multitex.unit_view(ctx, u).caps)
                if u in units else None for u in range(units[-1] + 1))
    return None if all(t is None for t in out) else out


# ---------------------------------------------------------------------------
# Framebuffer to texture (GL 2.1 §3.8.2) and glPushAttrib(GL_TEXTURE_BIT).


def _framebuffer_rgba(ctx, x: int, y: int, w: int, h: int) -> np.ndarray:
    """(h, w, 4) float64 of the colour buffer as stored (8 bits), zeros outside it."""
    ctx.flush()
    out = np.zeros((h, w, 4))
    x0, x1 = max(x, 0), min(x + w, ctx.width)
    y0, y1 = max(y, 0), min(y + h, ctx.height)
    if x1 > x0 and y1 > y0:
        img = ctx.color.reshape(ctx.height, ctx.width, 4)[y0:y1, x0:x1]
        out[y0 - y:y1 - y, x0 - x:x1 - x] = np.rint(
            np.clip(np.nan_to_num(img, nan=0.0), 0, 1) * 255) / 255
    return out


def glCopyTexImage2D(ctx, target, level, internalformat, x, y, width, height, border):
    _enum(target, _IMAGE_TARGETS_2D)
    _enum(internalformat, INTERNAL_FORMATS)   # GL_INVALID_ENUM here (Mesa), not _VALUE
    target, level, width, height, border, _f, _t = _check_image(
        target, level, internalformat, width, height, border, C.GL_RGBA,
        C.GL_UNSIGNED_BYTE, _IMAGE_TARGETS_2D)
    internal = int(internalformat)
    base = INTERNAL_FORMATS[internal][0]
    texels = _to_rgba(_framebuffer_rgba(ctx, int(x), int(y), width, height), C.GL_RGBA, base,
                      storage_bits(internal))
    if border:
        texels = texels[1:-1, 1:-1].copy()
        width, height, border = max(width - 2, 0), max(height - 2, 0), 0
    if internal in _compressed.GENERIC:   # Mesa compresses, as in glTexImage2D
        _store_encoded(ctx, target, level, _compressed.GENERIC[internal], width, height,
                       texels)
        return
    tex = state(ctx).current(C.GL_TEXTURE_CUBE_MAP if target in _CUBE_FACES else target)
    tex.images[(target, level)] = Image(internal, width, height, border, texels)
    _generate_mipmap(tex, target, level)
    tex.version += 1


def glCopyTexSubImage2D(ctx, target, level, xoffset, yoffset, x, y, width, height):
    target, level, width, height, _b, _f, _t = _check_image(
        target, level, None, width, height, 0, C.GL_RGBA, C.GL_UNSIGNED_BYTE,
        _IMAGE_TARGETS_2D)
    tex = state(ctx).current(C.GL_TEXTURE_CUBE_MAP if target in _CUBE_FACES else target)
    img = tex.images.get((target, level))
    if img is None:
        raise Fail(GL_INVALID_OPERATION)
    xo, yo = int(xoffset), int(yoffset)
    if xo < 0 or yo < 0 or xo + width > img.width or yo + height > img.height:
        raise Fail(GL_INVALID_VALUE)
    part = _to_rgba(_framebuffer_rgba(ctx, int(x), int(y), width, height), C.GL_RGBA, img.base,
                    img.bits)
    if getattr(img, "compressed", None) is not None \
            and _compressed_sub_image(ctx, target, level, img, xo, yo, width, height, part):
        return   # re-encoded as glTexSubImage2D does (§27)
    img.texels[yo:yo + height, xo:xo + width] = part
    _generate_mipmap(tex, target, level)
    tex.version += 1


def glGetTexImage(ctx, target, level, format, type, outputType=bytes):
    """A level's texels in ``format`` / ``type`` (GL 2.1 §6.1.4): a luminance or intensity
    texture reads as (L, 0, 0, A), the missing alpha as 1, then glReadPixels' packing;
    returned as PyOpenGL does (bytes for GL_UNSIGNED_BYTE, else a (width, height[, n])
    array)."""
    from phong.gl import _pixels

    try:
        known = int(format) in _pixels.FORMATS
    except (TypeError, ValueError):
        known = False
    if not known:   # PyOpenGL sizes its output from the format before calling GL
        raise ValueError(f"Unrecognised image format: {format!r}")
    target = _enum(target, (C.GL_TEXTURE_1D, C.GL_TEXTURE_3D, *_IMAGE_TARGETS_2D))
    fmt, type_ = _pixels._check(format, type)
    if fmt == C.GL_DEPTH_COMPONENT:
        raise Fail(GL_INVALID_OPERATION)
    level = int(level)
    if level < 0:
        raise Fail(GL_INVALID_VALUE)
    tex = state(ctx).current(C.GL_TEXTURE_CUBE_MAP if target in _CUBE_FACES else target)
    img = tex.images.get((target, level))
    # the 8-bit values (a narrow channel's expansion, as Mesa unpacks RGB5_A1 …: §27)
    rgba8 = np.zeros((0, 0, 4), np.uint8) if img is None else _u8_texels(img)
    if getattr(img, "readback", None) is not None:   # (a compressed format, §27)
        rgba8 = img.readback.copy()
    if img is not None and img.base in (C.GL_LUMINANCE, C.GL_LUMINANCE_ALPHA, C.GL_INTENSITY):
        rgba8[..., 1:3] = 0
        if img.base == C.GL_INTENSITY:
            rgba8[..., 3] = 255
    if fmt in (C.GL_LUMINANCE, C.GL_LUMINANCE_ALPHA):   # L = R (§6.1.4; glReadPixels sums)
        rgba8[..., 1:3] = 0
    h, w = rgba8.shape[:2]
    # (GL_PACK_SWAP_BYTES is not applied: Mesa's glGetTexImage ignores it, measured)
    if img is not None and any(b not in (0, 8) for b in img.bits) and type_ in _WIDE_READS:
        data = _wide_texels(img, fmt, type_)
    else:
        data = np.ascontiguousarray(_pixels.convert(rgba8, np.zeros((h, w), np.float32),
                                                    fmt, type_))
    if type_ == C.GL_UNSIGNED_BYTE and outputType is bytes:
        return data.tobytes()
    ncomp = data.shape[2] if data.ndim == 3 else 1
    if target == C.GL_TEXTURE_3D and img is not None:   # (w, h, d[, n]) as PyOpenGL sizes it
        w, h = img.width, img.height
        return data.reshape((w, h, img.depth, ncomp) if ncomp > 1 else (w, h, img.depth))
    if target == C.GL_TEXTURE_1D:   # (w[, n]): PyOpenGL sizes a 1D level by its width only
        return data.reshape((w, ncomp) if ncomp > 1 else (w,))
    return data.reshape((w, h, ncomp) if ncomp > 1 else (w, h))


_WIDE_READS = (C.GL_FLOAT, C.GL_UNSIGNED_SHORT, C.GL_UNSIGNED_BYTE)


def _wide_texels(img: Image, fmt: int, type_: int) -> np.ndarray:
    """glGetTexImage of a texture stored in other than 8 bits (§27) as GL_FLOAT,
    GL_UNSIGNED_SHORT or GL_UNSIGNED_BYTE from its stored values v of b bits:
    v · float32(1 / (2^b − 1)); round(v · 65535 / (2^b − 1)); to bytes as Mesa unpacks such fields (§18:
    5 and 6 bits replicate, the others round in float32). Luminance and intensity read
    as (L, 0, 0, A), alpha 1 where not stored."""
    from phong.gl import _pixels

    t = img.texels.astype(np.float64)
    vals, one = [], []
    for k, b in enumerate(img.bits):
        m = (1 << b) - 1 if b else 1
        v = np.rint(t[..., k] * m).astype(np.int64) if b else np.full(t.shape[:2], 1 if k == 3
                                                                      else 0, np.int64)
        vals.append(v)
        one.append(m)
    if img.base in (C.GL_LUMINANCE, C.GL_LUMINANCE_ALPHA, C.GL_INTENSITY):
        vals[1] = vals[2] = np.zeros_like(vals[0])
        if img.base == C.GL_INTENSITY:
            vals[3], one[3] = np.ones_like(vals[0]), 1
    out = []
    for ch in _pixels.FORMATS[fmt]:
        k = 0 if ch == "L" else ch
        v, m, b = vals[k], one[k], img.bits[k]
        if type_ == C.GL_FLOAT:
            out.append(v.astype(np.float32) * (np.float32(1) / np.float32(m)))
        elif type_ == C.GL_UNSIGNED_SHORT:
            out.append(((v * 65535 * 2 + m) // (2 * m)).astype(np.uint16))
        elif b in (5, 6) and ch != "L":   # (luminance reads go through float: rounds)
            out.append(((v << (8 - b)) | (v >> (2 * b - 8))).astype(np.uint8))
        else:
            f = v.astype(np.float32) * (np.float32(1) / np.float32(m))
            out.append(np.floor(f * np.float32(255) + np.float32(0.5)).astype(np.uint8))
    data = np.stack(out, -1)
    return np.ascontiguousarray(data[..., 0] if data.shape[-1] == 1 else data)


def get_attrib(ctx):
    """What glPushAttrib(GL_TEXTURE_BIT) saves: the active unit, every unit's bindings,
    environment, enables and texgen state, and the parameters of the bound objects (GL
    2.1 Table 6.20-6.23)."""
    import copy

    from phong.gl import _multitex, _texgen

    st = state(ctx)
    units = {}
    for u, unit in st.units.items():
        units[u] = (dict(unit.bound), unit.env_mode, unit.env_color, unit.lod_bias,
                    dict(unit.combine),
                    {(t, n): dict(st.current(t, u).params) for t, n in unit.bound.items()})
    return (units, copy.deepcopy(_texgen.state(ctx)), _multitex.save_server(ctx))


def set_attrib(ctx, saved) -> None:
    from phong.gl import _multitex

    st = state(ctx)
    units, texgen, server = saved
    for u, (bound, mode, color, bias, combine, params) in units.items():
        unit = st.unit(u)
        unit.env_mode, unit.env_color, unit.lod_bias = mode, color, bias
        unit.combine = dict(combine)
        unit.bound = {t: (n if n == 0 or n in st.objects else 0) for t, n in bound.items()}
        for (t, n), p in params.items():
            if n == 0 or n in st.objects:
                tex = st.defaults[t] if n == 0 else st.objects[n]
                tex.params = dict(p)
                tex.version += 1
    _multitex.restore_server(ctx, server)
    ctx._texgen = texgen   # the (restored) active unit's


def mesa_matrix_product(tc: np.ndarray, m: np.ndarray) -> np.ndarray:
    """(n, 4) m·tc as llvmpipe's fixed-function vertex program computes it: the float32
    matrix, each row s·m0 + t·m1 + r·m2 + q·m3 left to right, every product and sum
    rounded to float32, not fused (measured in feedback, docs/GL-SEMANTICS.md §28.1)."""
    tc32 = np.asarray(tc, np.float32)
    m32 = np.asarray(m, np.float32)
    out = np.empty(tc32.shape, np.float32)
    for r in range(4):
        acc = tc32[:, 0] * m32[r, 0]
        for c in range(1, 4):
            acc = acc + tc32[:, c] * m32[r, c]
        out[:, r] = acc
    return out


def texcoords(ctx, given, n: int, obj=None, eye=None, normals=None, mesa: bool = False):
    """The (n, 4·U) texture coordinates of a draw's vertices, 4 per unit up to the last
    enabled one (U), after each unit's texgen (§2.11.4, when obj / eye / normals are
    given) and texture matrix, or None when no unit textures. ``given``: None (every
    unit's current coordinates), unit 0's (n, 4), or a list of (n, 4) / None per unit.
    ``mesa``: the texture matrix product in llvmpipe's float order (feedback)."""
    from phong.gl import _arrays, _multitex, _texgen

    units = _multitex.enabled_units(ctx)
    if not units:
        return None
    if given is not None and not isinstance(given, list):
        given = [given]
    vin = _arrays.state(ctx)
    out = np.zeros((n, 4 * (units[-1] + 1)), np.float32)
    for u in units:
        g = given[u] if given is not None and u < len(given) else None
        tc = (np.broadcast_to(vin.unit_texcoord(u).astype(np.float64), (n, 4))
              if g is None else np.asarray(g, np.float64).reshape(n, 4))
        view = _multitex.unit_view(ctx, u)
        if obj is not None and _texgen.enabled(ctx, view):
            tc = _texgen.generate(ctx, tc, obj, eye, normals, view)
        m = view.matrix
        if mesa:
            tc = mesa_matrix_product(tc, _multitex.mesa_matrix(ctx, u))
        elif not np.array_equal(m, np.eye(4)):
            tc = tc @ m.T
        out[:, 4 * u:4 * u + 4] = tc
    return out


COMMANDS = (glGenTextures, glDeleteTextures, glIsTexture, glBindTexture, glPrioritizeTextures,
            glAreTexturesResident, glTexImage1D, glTexImage2D, glTexSubImage2D,
            glTexSubImage1D, glTexImage3D, glTexSubImage3D, glCopyTexSubImage3D,
            glCopyTexImage1D, glCopyTexSubImage1D,
            glCopyTexImage2D, glCopyTexSubImage2D, glGetTexImage,
            glTexParameterf, glTexParameteri, glTexParameterfv, glTexParameteriv, glTexEnvf,
            glTexEnvi, glTexEnvfv, glTexEnviv, glGetTexParameterfv, glGetTexParameteriv,
            glGetTexEnvfv, glGetTexEnviv, glGetTexLevelParameteriv, glGetTexLevelParameterfv)
# not compiled into display lists (GL 2.1 §5.4): object and query commands
_NOT_COMPILED = {"glGenTextures", "glDeleteTextures", "glIsTexture", "glAreTexturesResident",
                 "glGetTexParameterfv", "glGetTexParameteriv", "glGetTexEnvfv",
                 "glGetTexEnviv", "glGetTexLevelParameteriv", "glGetTexLevelParameterfv",
                 "glGetTexImage"}


def install(ns: dict) -> None:
    """Wrap the entry points with GL.py's ``_command`` and add them to ``ns``."""
    command = ns["_command"]
    for impl in COMMANDS:
        ns[impl.__name__] = command(compiled=impl.__name__ not in _NOT_COMPILED)(impl)
    from phong.gl import _texgen

    for name, impl in _texgen.NAMES.items():
        ns[name] = command(compiled=not name.startswith("glGet"))(impl)
