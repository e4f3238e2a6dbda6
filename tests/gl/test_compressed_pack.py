"""phong.gl._compressed_pack, Mesa's block encoders, on blocks small enough to follow by
hand; tests/conformance/test_compressed.py compares them with Mesa itself."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from phong.gl import _compressed_formats as F
from phong.gl import _compressed_pack as P

FORMAT = {P.DXT1: F.DXT1_RGB, P.DXT1_RGBA: F.DXT1_RGBA, P.DXT3: F.DXT3, P.DXT5: F.DXT5,
          P.RGTC1: F.RGTC1, P.RGTC2: F.RGTC2, P.LATC1: F.LATC1, P.LATC2: F.LATC2}


def solid(rgba, w=4, h=4):
    return np.broadcast_to(np.array(rgba, np.uint8), (h, w, 4)).copy()


def test_a_solid_red_block_is_one_565_colour_and_index_zero():
    # both end points are the one texel colour, 255 & 0xF8 = 248 -> 0xF800; every texel is
    # 28 from it in red (error 4 * 7² ... the same for both palettes), so the 4-colour
    # encoding (written c0 >= c1, as found) is kept: indices 0
    assert P.pack(solid((255, 0, 0, 255)), P.DXT1).tolist() == [0x00, 0xF8, 0x00, 0xF8,
                                                                0, 0, 0, 0]
    assert F.decode(F.DXT1_RGB, P.pack(solid((255, 0, 0, 255)), P.DXT1), 4, 4)[0, 0].tolist() \
        == [255, 0, 0, 255]


def test_dxt5_writes_a_uniform_mid_alpha_as_code_one_of_its_ramp():
    # alpha 128 everywhere: no 0 / 255, one value, so DXT5 takes the 8-value ramp from 128
    # to 128 (the shortcut is for one extreme only); every texel falls below each cut,
    # code 1 (alpha1 = 128), error 0: bytes 128, 128 and sixteen 3-bit ones
    block = P.pack(solid((10, 20, 30, 128)), P.DXT5)
    codes = int.from_bytes(bytes(block[2:8]), "little")
    assert block[:2].tolist() == [128, 128]
    assert [(codes >> (3 * q)) & 7 for q in range(16)] == [1] * 16


def test_rgtc_writes_one_value_as_its_shortcut():
    # RGTC's extra shortcut: a single value that is neither 0 nor 255 is written as red0
    # with all codes 0
    block = P.pack(solid((77, 0, 0, 255)), P.RGTC1)
    assert block[0] == 77 and block[2:].tolist() == [0] * 6


def test_dxt1_rgba_gives_transparent_texels_code_three():
    img = solid((200, 100, 50, 255))
    img[0, 0, 3] = img[3, 3, 3] = 0          # at most ALPHACUT (127): transparent
    block = P.pack(img, P.DXT1_RGBA)
    c0, c1 = block[0] | block[1] << 8, block[2] | block[3] << 8
    bits = int.from_bytes(bytes(block[4:]), "little")
    assert c0 <= c1                           # the 3-colour palette
    assert (bits & 3) == 3 and (bits >> 30) == 3
    rgba = F.decode(F.DXT1_RGBA, block, 4, 4)
    assert rgba[0, 0, 3] == 0 and rgba[3, 3, 3] == 0 and rgba[1, 1, 3] == 255


def test_dxt3_keeps_the_high_nibble_of_each_alpha():
    img = solid((0, 0, 0, 255))
    img[0, :, 3] = [0x12, 0x34, 0x56, 0x78]
    assert P.pack(img, P.DXT3)[:2].tolist() == [0x31, 0x75]


@settings(max_examples=40, deadline=None)
@given(kind=st.sampled_from(sorted(FORMAT)), w=st.integers(1, 9), h=st.integers(1, 9),
       seed=st.integers(0, 2 ** 32 - 1))
def test_blocks_decode_close_to_a_smooth_image(kind, w, h, seed):
    """A gentle gradient survives encoding within the formats' precision (5:6:5 colours,
    8-value alpha / channel ramps): the encoder picks end points and indices that fit."""
    rng = np.random.default_rng(seed)
    base = rng.integers(40, 200, 4)
    step = rng.integers(-4, 5, 4)
    yy, xx = np.mgrid[0:h, 0:w]
    img = np.clip(base + (xx + yy)[..., None] * step, 0, 255).astype(np.uint8)
    blocks = P.pack(img, kind)
    assert blocks.size == F.image_size(FORMAT[kind], w, h)
    got = F.decode(FORMAT[kind], blocks, w, h).astype(int)
    channels = {P.DXT1: [0, 1, 2], P.DXT1_RGBA: [0, 1, 2], P.DXT3: [0, 1, 2, 3],
                P.DXT5: [0, 1, 2, 3], P.RGTC1: [0], P.RGTC2: [0, 1], P.LATC1: [0],
                P.LATC2: [0, 3]}[kind]
    shown = np.ones((h, w), bool)
    if kind == P.DXT1_RGBA:  # alpha <= 127: transparent black, else opaque
        opaque = img[..., 3] > 127
        assert np.array_equal(got[..., 3], np.where(opaque, 255, 0))
        assert not got[~opaque, :3].any()
        shown = opaque
    for c in channels:
        assert np.abs(got[..., c] - img[..., c].astype(int))[shown].max(initial=0) <= 24, c
