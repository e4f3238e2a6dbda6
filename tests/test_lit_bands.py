"""Per-pixel Phong frames drawn band by band (phong.pipeline.resolve.image.lit_bands) equal
the two-pass ones bit for bit.

A Phong Renderer frame whose RGBA8 image is read first is rasterized and lit one band of
tiles at a time, the visibility buffer of a band kept in cache and never written to
memory; anything else read first runs the visibility pass and the two-pass path
(image.draw), and a banded frame asked later for its colour, fragments or terms runs the
visibility pass then. Every value must be the two-pass one: RGBA8, depth, colour,
fragments, terms, in any order of access, through a reused Renderer, for every image size
(partial tiles, one band or many, bands wider than the band buffer), cull mode, clipped
triangles (near plane, image edges) and lighting model.
"""

from __future__ import annotations

import contextlib

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from phong.lighting import Light, LightModel, Material
from phong.mesh import Mesh, uv_sphere_with_triangles
from phong.pipeline import Camera, Renderer
from phong.pipeline import renderer as _renderer
from phong.pipeline.raster.core import CULL_MODES
from phong.pipeline.resolve import image
from phong.runtime import warmup as _warmup

_SPHERE = uv_sphere_with_triangles(800)
_SATURATING = Material(ambient=(0, 0, 0, 1), diffuse=(1, 1, 0, 1), specular=(1, 1, 1, 1),
                       emission=(0.5, 0.5, 0, 1), shininess=7)
_LIGHTS = [Light.point((1, 2, 3)), Light(position=(-1.0, 0.5, 1.0, 0.0),
                                         diffuse=(0.4, 0.9, 0.3, 1.0)),
           Light.spot((0.5, 1.0, 2.0), (-0.2, -0.4, -1.0), cutoff=30.0)]


@contextlib.contextmanager
def _path(on: bool | None):
    """Allow the banded path (None: the Renderer's rule) or force the two passes (False)."""
    if on is None:  # a helper an earlier test started (cold cache) may still be compiling
        _warmup.wait_for(image.lit_bands)  # lit_bands, its last kernel: two passes until then
    old = _renderer._BANDS
    _renderer._BANDS = on
    try:
        yield
    finally:
        _renderer._BANDS = old


@contextlib.contextmanager
def _counting():
    """Counts image.draw_bands calls (the renderer calls it through the module)."""
    calls = []
    draw = image.draw_bands

    def counted(*a, **k):
        calls.append(1)
        return draw(*a, **k)

    image.draw_bands = counted
    try:
        yield calls
    finally:
        image.draw_bands = draw


def _soup(seed: int, kind: str) -> Mesh:
    """Random overlapping triangles of every size, front and back facing: some crossing the
    image edges ("soup"), all inside ("inner"), one crossing the near plane ("clipped")."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 60))
    verts = rng.uniform(-0.6, 0.6, (3 * n, 3)) if kind == "inner" else rng.uniform(
        -1.5, 1.0, (3 * n, 3))
    if kind == "clipped":
        verts[0, 2] = 1.8  # in front of the near plane (z = 1.3)
    return Mesh(verts, np.arange(3 * n).reshape(n, 3), normals=rng.normal(size=(3 * n, 3)))


def _frame(r: Renderer, f: dict):
    if f["mesh"] == "sphere":
        mesh, cam = _SPHERE, Camera.look_at(eye=f["eye"])
    else:
        mesh = _soup(f["seed"], f["mesh"])
        cam = Camera.look_at((0, 0, 2.2), (0, 0, 0), fovy=60, near=0.9, far=6)
    lights = _LIGHTS[:f["lights"]]
    return r.render(mesh, lights, _SATURATING if f["saturating"] else Material(
        shininess=f["shininess"]), camera=cam, shading="phong", cull=f["cull"],
        background=f["background"], light_model=LightModel(
            two_side=f["two_side"], separate_specular=f["separate"],
            local_viewer=f["local_viewer"], specular_model=f["specular_model"]))


frames = st.fixed_dictionaries({
    "mesh": st.sampled_from(["sphere", "sphere", "soup", "inner", "clipped"]),
    "seed": st.integers(0, 2**32 - 1),
    "eye": st.tuples(st.floats(-1.5, 1.5), st.floats(-1.5, 1.5), st.floats(2.6, 5.0)),
    "cull": st.sampled_from(sorted(CULL_MODES)),
    "lights": st.integers(1, 3),
    "saturating": st.booleans(),
    "shininess": st.sampled_from([0.0, 7.0, 60.0]),
    "two_side": st.booleans(),
    "separate": st.booleans(),
    "local_viewer": st.booleans(),
    "specular_model": st.sampled_from(["blinn", "phong"]),
    "background": st.sampled_from([(0.0, 0.0, 0.0, 1.0), (0.2, 0.4, 0.6, 0.5)]),
})


def _banded_equals_two_pass(size, f) -> tuple[np.ndarray, list]:
    """Frame f drawn two-pass, then with the banded path allowed: the RGBA8 images and
    depth buffers must be equal. Returns the image and the banded draws run."""
    with _path(False):
        two = _frame(Renderer(*size), f)
        rgba8, depth = two.rgba8.copy(), np.array(two.depth)
    with _path(None), _counting() as calls:
        r = Renderer(*size)
        # a frame before, dropped: its depth buffer is the one this frame clears (or not)
        assert _frame(r, dict(f, mesh="sphere", eye=(0.2, 0.1, 2.7), cull="none")).rgba8.size
        one = _frame(r, f)
        np.testing.assert_array_equal(one.rgba8, rgba8)
        np.testing.assert_array_equal(one.depth, depth)
    return rgba8, calls[1:]


@settings(max_examples=60, deadline=None)
@given(f=frames, size=st.one_of(st.tuples(st.integers(1, 90), st.integers(1, 90)),
                                st.sampled_from([(96, 64), (130, 97), (33, 200)])))
def test_banded_rgba8_and_depth_equal_the_two_pass_ones(f, size):
    _, calls = _banded_equals_two_pass(size, f)
    assert len(calls) == 1  # every Phong frame read RGBA8 first is drawn banded


def test_a_wide_image_is_banded_with_tile_by_tile_depth_writes():
    """Rows of tiles wider than a band buffer (raster._kernels.BAND_MAX): raster_tiles
    writes depth straight into the depth buffer, the band's visibility stays local."""
    f = dict(mesh="sphere", eye=(0.3, 0.2, 3.0), cull="back", lights=2, saturating=False,
             shininess=7.0, two_side=False, separate=False, local_viewer=False,
             specular_model="blinn", background=(0.1, 0.2, 0.3, 1.0))
    rgba8, calls = _banded_equals_two_pass((4128, 40), f)
    assert calls and rgba8[..., :3].any()


_ORDERS = [("rgba8", "depth", "color", "fragments", "terms", "mask", "bary"),
           ("terms", "fragments", "color", "depth", "rgba8"),
           ("depth", "rgba8", "color"),
           ("color", "rgba8", "depth"),
           ("fragments", "rgba8", "terms"),
           ("rgba8", "terms", "triangle", "depth"),
           ("rgba8", "fragments", "color")]


def _read(frame, name):
    v = getattr(frame, name)
    if name == "fragments":
        return tuple(np.array(a) for a in v)
    if name == "terms":
        return {k: np.array(a) for k, a in v.items()}
    return np.array(v)


def _same(a, b):
    if isinstance(a, dict):
        assert sorted(a) == sorted(b)
        for k in a:
            np.testing.assert_array_equal(a[k], b[k])
    elif isinstance(a, tuple):
        for x, y in zip(a, b, strict=True):
            np.testing.assert_array_equal(x, y)
    else:
        np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("order", _ORDERS)
def test_every_order_of_access_gives_the_two_pass_values(order):
    f = dict(mesh="sphere", eye=(0.5, -0.4, 3.0), cull="back", lights=2, saturating=False,
             shininess=7.0, two_side=True, separate=False, local_viewer=False,
             specular_model="phong", background=(0.2, 0.4, 0.6, 1.0))
    with _path(False):
        two = _frame(Renderer(70, 53), f)
        want = {name: _read(two, name) for name in order}
    with _path(None), _counting() as calls:
        one = _frame(Renderer(70, 53), f)
        got = {name: _read(one, name) for name in order}
    for name in order:
        _same(got[name], want[name])
    # banded exactly when the RGBA8 image is the first thing read
    assert len(calls) == (1 if order[0] == "rgba8" else 0)


def test_frames_of_a_reused_renderer_keep_their_own_results():
    """Frames rendered one after another through one Renderer and read later, in any
    order, give what each gives rendered alone (a banded frame's late visibility pass
    reads only its own buffers)."""
    scenes = [dict(mesh="sphere", eye=eye, cull=cull, lights=2, saturating=sat,
                   shininess=7.0, two_side=False, separate=False, local_viewer=False,
                   specular_model="blinn", background=(0.0, 0.0, 0.0, 1.0))
              for eye, cull, sat in [((0.5, 0.3, 3.0), "back", False),
                                     ((-1.0, 0.2, 2.6), "none", True),
                                     ((0.0, 1.5, 3.5), "front", True),
                                     ((0.5, 0.3, 3.0), "back", False)]]
    want = []
    for f in scenes:
        with _path(False):
            fr = _frame(Renderer(64, 48), f)
            want.append((fr.rgba8.copy(), np.array(fr.depth), np.array(fr.color),
                         np.array(fr.fragments[2])))
    r = Renderer(64, 48)
    with _path(None):
        held = [_frame(r, f) for f in scenes]  # none read yet
        for k in (2, 0, 3, 1):
            fr = held[k]
            np.testing.assert_array_equal(fr.rgba8, want[k][0])
            if k % 2:
                assert _frame(r, scenes[0]).rgba8.any()  # another frame between the reads
            np.testing.assert_array_equal(fr.color, want[k][2])
            np.testing.assert_array_equal(fr.depth, want[k][1])
            np.testing.assert_array_equal(fr.fragments[2], want[k][3])
        for k, f in enumerate(scenes):
            fr = _frame(r, f)
            np.testing.assert_array_equal(fr.rgba8, want[k][0])
            np.testing.assert_array_equal(fr.depth, want[k][1])


def test_a_cold_cache_draws_the_two_passes_until_the_helper_has_cached_lit_bands(monkeypatch):
    """While the warm-up helper still compiles lit_bands (runtime.warmup.ready: its report
    not in), a Phong RGBA8 image takes the two passes, whose kernels a cold first image
    needs anyway; once reported, the bands."""
    import os

    from phong.runtime import warmup

    r, w = os.pipe()
    reports = os.fdopen(r, "rb", buffering=0)
    monkeypatch.setattr(warmup, "_reports", reports)
    monkeypatch.setattr(warmup, "_pending", {warmup._name(image.lit_bands)})
    f = dict(mesh="sphere", eye=(0.5, -0.4, 3.0), cull="back", lights=1, saturating=False,
             shininess=7.0, two_side=False, separate=False, local_viewer=False,
             specular_model="blinn", background=(0.2, 0.4, 0.6, 1.0))
    with _path(False):
        want = _frame(Renderer(40, 30), f).rgba8.copy()
    try:
        with _counting() as calls:
            np.testing.assert_array_equal(_frame(Renderer(40, 30), f).rgba8, want)
            assert not calls and warmup._pending
            os.write(w, (warmup._name(image.lit_bands) + "\n").encode())
            np.testing.assert_array_equal(_frame(Renderer(40, 30), f).rgba8, want)
            assert len(calls) == 1 and not warmup._pending
    finally:
        os.close(w)
        reports.close()
