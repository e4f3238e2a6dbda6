"""The Phong share's pieces are the very specializations its kernels call: the pixel
helpers (renderer._pixel_helpers) lit_tiles', the helper's first share (raster_tiles'
depth plane) raster_tiles', so that neither compiles them again."""

from __future__ import annotations

from _compiles import run_child

_CHILD = """
    from phong.pipeline import renderer
    from phong.pipeline.resolve import image
    from phong.runtime import warmup

    helpers = renderer._pixel_helpers()
    for fn, sig in helpers:
        fn.compile(sig)
    listen()
    image.lit_tiles(*warmup.example_args(image.lit_tiles))
    again = sorted({fn.py_func.__name__ for fn, _ in helpers} & {f.__name__ for f in compiled})
    print("again", again)
    assert image.lit_tiles.py_func in compiled
    assert not again, again
"""


def test_pixel_helpers_are_the_ones_lit_tiles_calls(tmp_path):
    """In a fresh cache: after the share's helpers compile, lit_tiles (its example, the
    plain RGBA8 image) compiles none of them with other argument types."""
    run_child(_CHILD, tmp_path)


_FIRST = """
    from phong.pipeline import renderer  # declares the shares
    from phong.pipeline.resolve import image
    from phong.runtime import warmup

    first = warmup._first_share("phong")
    assert [fn.py_func.__name__ for fn, _ in first] == ["_zplane"], first
    for fn, sig in first:
        fn.compile(sig)
    listen()
    for fn, sig in warmup._own_share("phong"):  # this process: the edges, raster_tiles
        fn.compile(sig)
    names = [f.__name__ for f in compiled]
    assert "raster_tiles" in names, names
    assert "_zplane" not in names, names
    del compiled[:]
    image.lit_tiles(*warmup.example_args(image.lit_tiles))
    names = [f.__name__ for f in compiled]
    assert "lit_tiles" in names, names
    colour = {"to_u8", "unit_to_u8", "_pack", "clamp01", "color_channel"} & set(names)
    assert not colour, colour
"""


def test_the_helpers_first_share_is_what_raster_tiles_calls(tmp_path):
    """In a fresh cache: after the helper's first share (image.raster_first) compiles,
    this process's share (bands_share: raster_tiles) compiles none of it again; and the
    default-model RGBA8 lit_tiles compiles no colour helper of its own (its background
    and colour sums are clamped and packed in place)."""
    run_child(_FIRST, tmp_path)
