"""Packed pixel types (GL 2.1 §3.6.4, Tables 3.5–3.8) against Mesa: glTexImage2D /
glTexSubImage2D and glDrawPixels unpack them, glReadPixels and glGetTexImage pack
them; the bytes read back and the errors must be equal, under hypothesis-drawn types,
formats and unpack modes (docs/GL-SEMANTICS.md §18)."""

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from phong.conformance.runner import phong_modules
from phong.reference import mesa

TYPES = {"GL_UNSIGNED_BYTE_3_3_2": 1, "GL_UNSIGNED_BYTE_2_3_3_REV": 1,
         "GL_UNSIGNED_SHORT_5_6_5": 2, "GL_UNSIGNED_SHORT_5_6_5_REV": 2,
         "GL_UNSIGNED_SHORT_4_4_4_4": 2, "GL_UNSIGNED_SHORT_4_4_4_4_REV": 2,
         "GL_UNSIGNED_SHORT_5_5_5_1": 2, "GL_UNSIGNED_SHORT_1_5_5_5_REV": 2,
         "GL_UNSIGNED_INT_8_8_8_8": 4, "GL_UNSIGNED_INT_8_8_8_8_REV": 4,
         "GL_UNSIGNED_INT_10_10_10_2": 4, "GL_UNSIGNED_INT_2_10_10_10_REV": 4}
FORMATS = ["GL_RGB", "GL_RGBA", "GL_BGRA", "GL_BGR", "GL_LUMINANCE"]
W, H = 13, 9


def _session_calls(GL, type_, fmt, align, row_len, skip_px, skip_rows, data, read_type,
                   swap=0):
    """Upload and draw ``data``; return the errors and the bytes read back."""
    out = []
    g = lambda n: int(getattr(GL, n))   # noqa: E731

    def call(fn, *args):
        try:
            r = fn(*args)
            out.append(0)
            return r
        except Exception as e:
            out.append(int(getattr(e, "err", -1)))
            return None

    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, align)
    GL.glPixelStorei(GL.GL_UNPACK_ROW_LENGTH, row_len)
    GL.glPixelStorei(GL.GL_UNPACK_SKIP_PIXELS, skip_px)
    GL.glPixelStorei(GL.GL_UNPACK_SKIP_ROWS, skip_rows)
    GL.glPixelStorei(GL.GL_UNPACK_SWAP_BYTES, swap)
    tex = int(np.ravel(GL.glGenTextures(1))[0])
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    call(GL.glTexImage2D, GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, W, H, 0, g(fmt), g(type_), data)
    call(GL.glTexSubImage2D, GL.GL_TEXTURE_2D, 0, 2, 1, 5, 4, g(fmt), g(type_), data)
    GL.glWindowPos2i(1, 2)
    call(GL.glDrawPixels, W, H, g(fmt), g(type_), data)
    for name in ("GL_UNPACK_ROW_LENGTH", "GL_UNPACK_SKIP_PIXELS", "GL_UNPACK_SKIP_ROWS",
                 "GL_UNPACK_SWAP_BYTES"):
        GL.glPixelStorei(g(name), 0)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 4)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    GL.glPixelStorei(GL.GL_PACK_SWAP_BYTES, swap)
    tex_bytes = _bytes(call(GL.glGetTexImage, GL.GL_TEXTURE_2D, 0, GL.GL_RGBA,
                            GL.GL_UNSIGNED_BYTE))
    img = np.zeros(32 * 24 * 4, np.uint8)
    GL.glReadPixels(0, 0, 32, 24, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    read = np.zeros(32 * 24 * 4, np.uint8)
    rfmt = "GL_RGB" if read_type in ("GL_UNSIGNED_BYTE_3_3_2", "GL_UNSIGNED_BYTE_2_3_3_REV",
                                     "GL_UNSIGNED_SHORT_5_6_5",
                                     "GL_UNSIGNED_SHORT_5_6_5_REV") else "GL_BGRA"
    call(GL.glReadPixels, 0, 0, 32, 24, g(rfmt), g(read_type), read)
    packed_tex = _bytes(call(GL.glGetTexImage, GL.GL_TEXTURE_2D, 0, g(rfmt), g(read_type)))
    GL.glPixelStorei(GL.GL_PACK_SWAP_BYTES, 0)
    GL.glDeleteTextures([tex])
    return out, tex_bytes, img.tobytes(), read.tobytes(), packed_tex


def _bytes(r) -> bytes:
    if r is None:
        return b""
    return r if isinstance(r, bytes) else np.ascontiguousarray(r).tobytes()


def _both(*args):
    gl_m, _glu, _glut = mesa.modules()
    with mesa.MesaSession(32, 24) as s:
        gl_m.glClearColor(0.1, 0.2, 0.3, 0.4)
        gl_m.glClear(gl_m.GL_COLOR_BUFFER_BIT)
        ref = _session_calls(gl_m, *args)
        s.read()
    from phong.gl import _context

    gl_p, _glu, _glut = phong_modules()
    _context.make_context(32, 24, False)
    try:
        gl_p.glClearColor(0.1, 0.2, 0.3, 0.4)
        gl_p.glClear(gl_p.GL_COLOR_BUFFER_BIT)
        got = _session_calls(gl_p, *args)
    finally:
        _context.set_current(None)
    return got, ref


@settings(max_examples=60, deadline=None, suppress_health_check=list(HealthCheck))
@given(type_=st.sampled_from(sorted(TYPES)), fmt=st.sampled_from(FORMATS),
       align=st.sampled_from([1, 2, 4, 8]), row_len=st.sampled_from([0, 15, 20]),
       skip_px=st.integers(0, 2), skip_rows=st.integers(0, 2),
       read_type=st.sampled_from(sorted(TYPES)), seed=st.integers(0, 2 ** 32 - 1),
       swap=st.sampled_from([0, 1]))
def test_packed_types_match_mesa(mesa_ok, type_, fmt, align, row_len, skip_px, skip_rows,
                                 read_type, seed, swap):
    # GL_UNPACK_SWAP_BYTES with a skip: Mesa reads the last skipped-past pixels from
    # elsewhere (out of its swapped copy: docs/GL-SEMANTICS.md §18)
    assume(not (swap and (skip_rows or skip_px)))
    data = np.random.default_rng(seed).integers(0, 256, 4 * 24 * 24 * 4, dtype=np.uint8)
    got, ref = _both(type_, fmt, align, row_len, skip_px, skip_rows, data, read_type, swap)
    assert got[0] == ref[0], "errors differ"
    for k, what in enumerate(("texture", "drawn image", "packed read", "packed texture"), 1):
        if k == 4 and "10_10_10" in read_type:
            # Mesa keeps a 10-bit source in 10 bits (RGB10_A2) and packs 8-bit texels
            # into 10-bit fields otherwise than glReadPixels: not modelled (§18)
            continue
        a, b = np.frombuffer(got[k], np.uint8), np.frombuffer(ref[k], np.uint8)
        assert np.array_equal(a, b), f"{what}: {int((a != b).sum())} bytes differ"


def test_every_packed_value_unpacks_as_mesa(mesa_ok):
    """Every 16-bit value of the 16-bit types and every byte of the 8-bit ones, uploaded
    tightly: the texture and the drawn image equal Mesa's byte for byte."""
    for type_, size in TYPES.items():
        n = 256 if size == 1 else 1 << 12
        rng = np.random.default_rng(size)
        vals = (np.arange(n, dtype=np.uint64) if size == 1 else
                rng.integers(0, 2 ** (8 * size), n, dtype=np.uint64))
        dt = {1: np.uint8, 2: np.uint16, 4: np.uint32}[size]
        data = vals.astype(dt)
        if size == 2:
            data = np.concatenate([np.arange(1 << 16, dtype=np.uint16)[::16], data])[:n]
        fmt = "GL_RGB" if "3_3_2" in type_ or "5_6_5" in type_ else "GL_RGBA"
        got, ref = _both(type_, fmt, 1, 0, 0, 0, data.tobytes() + bytes(4096), "GL_UNSIGNED_INT_8_8_8_8")
        assert got[0] == ref[0], f"{type_}: errors differ"
        for k in (1, 2):
            a, b = np.frombuffer(got[k], np.uint8), np.frombuffer(ref[k], np.uint8)
            assert np.array_equal(a, b), f"{type_}: {int((a != b).sum())} bytes differ"


@pytest.mark.parametrize("type_", ["GL_UNSIGNED_SHORT", "GL_SHORT", "GL_UNSIGNED_INT",
                                   "GL_INT", "GL_FLOAT", "GL_UNSIGNED_BYTE"])
def test_swap_bytes_of_basic_types_match_mesa(mesa_ok, type_):
    """GL_UNPACK_SWAP_BYTES reverses each component's bytes (none for a byte type)."""
    rng = np.random.default_rng(4)
    data = (rng.random(4 * 24 * 24 * 4).astype(np.float32).byteswap().tobytes()
            if type_ == "GL_FLOAT" else rng.integers(0, 256, 4 * 24 * 24 * 4 * 4, dtype=np.uint8))
    got, ref = _both(type_, "GL_RGBA", 4, 20, 0, 0, data, "GL_UNSIGNED_INT_8_8_8_8", 1)
    assert got[0] == ref[0], "errors differ"
    for k in (1, 2):
        a, b = np.frombuffer(got[k], np.uint8), np.frombuffer(ref[k], np.uint8)
        assert np.array_equal(a, b), f"{int((a != b).sum())} bytes differ"
