"""Forward-shaded frames (phong.pipeline.resolve.forward) equal the two-pass ones bit for bit.

A Gouraud or flat Renderer frame whose RGBA8 image is read first is drawn in one pass
(rasterize, depth-test, colour; no visibility buffer); anything else read first runs the
visibility pass and the two-pass path, and a forward frame asked later for its colour,
fragments or terms runs that pass then. Every value must be the one the two-pass path
gives: RGBA8, depth, float colour, fragments, terms, in any order of access, through a
reused Renderer, for every image size, cull mode and lighting model.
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
from phong.pipeline.resolve import forward

_SPHERE = uv_sphere_with_triangles(800)  # (wound as the bench sphere: back faces inside)
_SATURATING = Material(ambient=(0, 0, 0, 1), diffuse=(1, 1, 0, 1), specular=(1, 1, 1, 1),
                       emission=(0.5, 0.5, 0, 1), shininess=7)
_LIGHTS = [Light.point((1, 2, 3)), Light(position=(-1.0, 0.5, 1.0, 0.0),
                                         diffuse=(0.4, 0.9, 0.3, 1.0))]


@contextlib.contextmanager
def _path(on: bool | None):
    """Force the forward path (True), the two-pass path (False) or the Renderer's rule."""
    old = _renderer._FORWARD
    _renderer._FORWARD = on
    try:
        yield
    finally:
        _renderer._FORWARD = old


@contextlib.contextmanager
def _counting():
    """Counts forward.draw calls (the renderer calls it through the module)."""
    calls = []
    draw = forward.draw

    def counted(*a, **k):
        calls.append(1)
        return draw(*a, **k)

    forward.draw = counted
    try:
        yield calls
    finally:
        forward.draw = draw


def _soup(seed: int, kind: str) -> Mesh:
    """Random overlapping triangles of every size, front and back facing: some crossing the
    image edges ("soup"), all inside ("inner"), one crossing the near plane ("clipped")."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 60))
    verts = rng.uniform(-0.6, 0.6, (3 * n, 3)) if kind == "inner" else rng.uniform(
        -1.5, 1.0, (3 * n, 3))
    clipped = kind == "clipped"
    if clipped:
        verts[0, 2] = 1.8  # in front of the near plane (z = 1.3)
    return Mesh(verts, np.arange(3 * n).reshape(n, 3), normals=rng.normal(size=(3 * n, 3)))


def _frame(r: Renderer, f: dict):
    if f["mesh"] == "sphere":
        mesh, cam = _SPHERE, Camera.look_at(eye=f["eye"])
    else:
        mesh = _soup(f["seed"], f["mesh"])
        cam = Camera.look_at((0, 0, 2.2), (0, 0, 0), fovy=60, near=0.9, far=6)
    return r.render(mesh, _LIGHTS[:f["lights"]], _SATURATING if f["saturating"] else Material(
        shininess=7), camera=cam, shading=f["shading"], cull=f["cull"],
        background=f["background"], light_model=LightModel(
            two_side=f["two_side"], separate_specular=f["separate"]))


frames = st.fixed_dictionaries({
    "mesh": st.sampled_from(["sphere", "soup", "inner", "inner", "clipped"]),
    "seed": st.integers(0, 2**32 - 1),
    "eye": st.tuples(st.floats(-1.5, 1.5), st.floats(-1.5, 1.5), st.floats(3.2, 5.0)),
    "shading": st.sampled_from(["flat", "gouraud"]),
    "cull": st.sampled_from(sorted(CULL_MODES)),
    "lights": st.integers(1, 2),
    "saturating": st.booleans(),
    "two_side": st.booleans(),
    "separate": st.booleans(),
    "background": st.sampled_from([(0.0, 0.0, 0.0, 1.0), (0.2, 0.4, 0.6, 0.5)]),
})


def _forward_equals_two_pass(size, f) -> tuple[np.ndarray, list]:
    """Frame f drawn two-pass, then with forward shading allowed: the RGBA8 images and
    depth buffers must be equal. Returns the image and the forward passes run."""
    with _path(False):
        two = _frame(Renderer(*size), f)
        rgba8, depth = two.rgba8.copy(), np.array(two.depth)
    with _path(True), _counting() as calls:
        one = _frame(Renderer(*size), f)
        np.testing.assert_array_equal(one.rgba8, rgba8)
        np.testing.assert_array_equal(one.depth, depth)
    return rgba8, calls


@settings(max_examples=60, deadline=None)
@given(f=frames, size=st.one_of(st.tuples(st.integers(1, 90), st.integers(1, 90)),
                                st.sampled_from([(96, 64), (130, 97)])))
def test_forward_rgba8_and_depth_equal_the_two_pass_ones(f, size):
    rgba8, calls = _forward_equals_two_pass(size, f)
    # (forward only without a clipped triangle: near plane or image edges, unless culled)
    assert len(calls) <= (0 if f["shading"] == "gouraud" and f["separate"] else 1)


def test_a_wide_image_is_drawn_tile_by_tile_not_banded():
    """Rows of tiles wider than a band buffer (raster._kernels.BAND_MAX) write depth straight
    into the depth buffer, as raster_tiles does then."""
    f = dict(mesh="sphere", eye=(0.3, 0.2, 3.0), shading="gouraud", cull="back", lights=2,
             saturating=False, two_side=False, separate=False, background=(0.1, 0.2, 0.3, 1.0))
    size = (4128, 40)
    rgba8, calls = _forward_equals_two_pass(size, f)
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
@pytest.mark.parametrize("shading", ["flat", "gouraud"])
def test_every_order_of_access_gives_the_two_pass_values(order, shading):
    f = dict(mesh="sphere", eye=(0.5, -0.4, 3.0), shading=shading, cull="back", lights=2,
             saturating=False, two_side=True, separate=False, background=(0.2, 0.4, 0.6, 1.0))
    with _path(False):
        two = _frame(Renderer(70, 53), f)
        want = {name: _read(two, name) for name in order}
    with _path(None), _counting() as calls:
        one = _frame(Renderer(70, 53), f)
        got = {name: _read(one, name) for name in order}
    for name in order:
        _same(got[name], want[name])
    # forward exactly when the RGBA8 image is the first thing read
    assert len(calls) == (1 if order[0] == "rgba8" else 0)


def test_frames_of_a_reused_renderer_keep_their_own_results():
    """Frames rendered one after another through one Renderer and read later, in any
    order, give what each gives rendered alone: a frame's deferred passes read only its
    own buffers (kept alive by it), never those of a later frame."""
    scenes = [dict(mesh="sphere", eye=eye, shading=sh, cull=cull, lights=2, saturating=sat,
                   two_side=False, separate=False, background=(0.0, 0.0, 0.0, 1.0))
              for eye, sh, cull, sat in [((0.5, 0.3, 3.0), "gouraud", "back", False),
                                         ((-1.0, 0.2, 2.6), "flat", "none", True),
                                         ((0.0, 1.5, 3.5), "gouraud", "none", True),
                                         ((0.5, 0.3, 3.0), "gouraud", "back", False)]]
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
        # the next frames reuse the buffers again and stay right
        for k, f in enumerate(scenes):
            fr = _frame(r, f)
            np.testing.assert_array_equal(fr.rgba8, want[k][0])
            np.testing.assert_array_equal(fr.depth, want[k][1])
