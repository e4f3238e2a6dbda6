"""llvmpipe's float (SoA) texture sampler (docs/GL-SEMANTICS.md §14): which wraps take it,
and its values computed by hand — float32 wraps and weights, the border colour
unquantized, the mip levels lerped by the float λ fraction."""

from __future__ import annotations

import numpy as np
import pytest

from phong.pipeline import texturing as tx
from phong.pipeline.fragment import T_DIM, T_FILTER, T_MINF, T_MIP, Texture2D, _aos

K = np.float32(1 / 255)


def _rows(stage, st, lv0=0, lv1=0, fpart=0.0, filt=1):
    tex, tlev, tops, tenv = tx.packed(stage)
    out = np.zeros((len(st), 4), np.float32)
    tx.texel_rows_f(tex, tlev, tops, tenv, np.asarray(st, np.float32), lv0, lv1, fpart, filt,
                    out)
    return out


def _img(values, w):
    """A (1, w, 4) image: channel 0 the values, the others 0 / 255."""
    img = np.zeros((1, w, 4), np.uint8)
    img[0, :, 0] = values
    img[0, :, 3] = 255
    return img


@pytest.mark.parametrize(("ws", "wt", "fixed"), [
    ("repeat", "repeat", True), ("clamp_to_edge", "repeat", True),
    ("repeat", "clamp_to_edge", True), ("clamp", "repeat", False),
    ("repeat", "clamp_to_border", False), ("mirrored_repeat", "clamp_to_edge", False)])
def test_which_wraps_take_the_8_8_path(ws, wt, fixed):
    """lp_build_sample_soa_code's use_aos: 8.8 fixed point only when every wrap is simple."""
    _, _, tops, _ = tx.packed(Texture2D(_img([0, 9], 2), wrap_s=ws, wrap_t=wt))
    assert bool(_aos(tops)) is fixed


def test_1d_ignores_wrap_t_and_cube_maps_clamp_to_edge():
    _, _, tops, _ = tx.packed(Texture2D(_img([0, 9], 2), dim=1, wrap_t="clamp"))
    assert _aos(tops)
    t = tops.copy()
    t[T_DIM] = 6   # a cube map: faces clamp to edge whatever the wraps ...
    t[T_MIP], t[T_MINF], t[T_FILTER] = 1, 1, 1
    assert _aos(t)
    t[T_FILTER] = 0   # ... but a min ≠ mag filter with mipmaps: λ per pixel, float path
    assert not _aos(t)


def test_clamp_linear_reaches_the_unquantized_border():
    """GL_CLAMP LINEAR at s = 0: x·w clamped to 0, − ½ → texels −1 (the border) and 0 at
    weight ½: 0.2 + ½·(200/255 − 0.2), not the 8.8 path's (51 + 200)/2 → 126/255."""
    stage = Texture2D(_img([200, 40], 2), wrap_s="clamp", wrap_t="clamp",
                      border=(0.2, 0.0, 0.0, 1.0))
    v = _rows(stage, [(0.0, 0.5), (-3.0, 0.5), (0.25, 0.5), (1.0, 0.5)])[:, 0]
    b, t0, t1 = np.float32(0.2), np.float32(200) * K, np.float32(40) * K
    half = np.float32(0.5)
    np.testing.assert_array_equal(v, [b + half * (t0 - b), b + half * (t0 - b), t0,
                                      t1 + half * (b - t1)])


def test_clamp_to_border_linear():
    stage = Texture2D(_img([0, 100, 200, 50], 4), wrap_s="clamp_to_border", wrap_t="repeat",
                      border=(1.0, 0.0, 0.0, 1.0))
    # s·w − ½ = 3.5 at s = 1: texel 3 and the border at ½; s = 1.5: border only
    v = _rows(stage, [(1.0, 0.5), (1.5, 0.5), (0.5, 0.5)])[:, 0]
    t3, t1, t2 = np.float32(50) * K, np.float32(100) * K, np.float32(200) * K
    np.testing.assert_array_equal(v, [t3 + np.float32(0.5) * (np.float32(1) - t3), 1.0,
                                      t1 + np.float32(0.5) * (t2 - t1)])


def test_mirrored_repeat_nearest_and_linear():
    """lp_build_coord_mirror: |2·(x/2 − round(x/2))|: 1.3 → 0.7, −0.2 → 0.2, 2.6 → 0.6."""
    vals = np.arange(8) * 30
    stage = Texture2D(_img(vals, 8), wrap_s="mirrored_repeat", wrap_t="clamp_to_edge")
    v = _rows(stage, [(1.3, 0.5), (-0.2, 0.5), (2.6, 0.5)], filt=0)[:, 0]
    np.testing.assert_array_equal(v, np.float32(vals[[5, 1, 4]]) * K)
    # LINEAR at 1.0625 → 0.9375·8 − ½ = 7: texel 7 (the second index clamped to 7)
    lin = _rows(stage, [(1.0625, 0.5), (0.125, 0.5)])[:, 0]
    np.testing.assert_array_equal(lin, [np.float32(210) * K,
                                        np.float32(0) * K + np.float32(0.5)
                                        * (np.float32(30) * K - np.float32(0) * K)])


def test_mip_levels_lerp_by_the_float_fraction():
    lv0 = np.full((2, 2, 4), 0, np.uint8)
    lv1 = np.full((1, 1, 4), 255, np.uint8)
    stage = Texture2D(lv0, wrap_s="clamp", wrap_t="clamp", levels=(lv1,),
                      min_filter="nearest_mipmap_linear")
    v = _rows(stage, [(0.3, 0.6)], lv0=0, lv1=1, fpart=0.3, filt=0)[0, 0]
    assert v == np.float32(np.float64(np.float32(0.3)) * 1.0)   # 0 + 0.3·(1 − 0)
