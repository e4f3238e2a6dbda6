"""The tile kernels' narrow specialization (raster.core.Binned.wide = None) gives the bits
of the wide one.

bin_triangles, raster_tiles, forward_tiles and lit_bands take ``wide``: None when no
triangle was clipped and every box drawn is narrower than SMALL pixels (setup_triangles
reports the widest), whose specialization has no code for clipped pieces, band narrowing
or the span loop, all of which such a frame never takes. Forcing the wide one on any
frame must give the same RGBA8 image, depth and colour; and the warm-up helper's guess
(renderer._wide_boxes) must expect narrow only when setup finds it so.
"""

from __future__ import annotations

import contextlib

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from phong.lighting import Light, Material
from phong.mesh import Mesh, uv_sphere_with_triangles
from phong.pipeline import Camera, Renderer
from phong.pipeline import renderer as _renderer
from phong.pipeline.raster import _kernels, core

_SPHERES = {n: uv_sphere_with_triangles(n) for n in (200, 3000)}
_LIGHTS = [Light.point((1, 2, 3))]


@contextlib.contextmanager
def _recording(force_wide: bool):
    """Records each Binned's wide (the renderer calls binned through its module); with
    force_wide, every frame takes the wide specialization (SMALL 0 in binned's rule)."""
    seen: list = []
    binned, small = _renderer.binned, core.SMALL

    def recorded(*a, **k):
        b = binned(*a, **k)
        seen.append(b.wide)
        return b

    _renderer.binned = recorded
    if force_wide:
        core.SMALL = 0
    try:
        yield seen
    finally:
        _renderer.binned, core.SMALL = binned, small


def _soup(seed: int, clipped: bool) -> Mesh:
    """Random small and large triangles inside the view, one crossing the near plane
    when clipped."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 80))
    centres = rng.uniform(-0.7, 0.7, (n, 1, 3))
    sizes = rng.choice([0.01, 0.05, 0.4], (n, 1, 1))
    verts = (centres + sizes * rng.uniform(-1, 1, (n, 3, 3))).reshape(3 * n, 3)
    if clipped:
        verts[0, 2] = 1.8  # in front of the near plane (z = 1.3)
    return Mesh(verts, np.arange(3 * n).reshape(n, 3), normals=rng.normal(size=(3 * n, 3)))


def _render(f: dict, size):
    if f["mesh"] == "soup":
        mesh = _soup(f["seed"], f["clipped"])
        cam = Camera.look_at((0, 0, 2.2), (0, 0, 0), fovy=60, near=0.9, far=6)
    else:
        mesh, cam = _SPHERES[f["mesh"]], Camera.look_at(eye=f["eye"])
    frame = Renderer(*size).render(mesh, _LIGHTS, Material(shininess=7), camera=cam,
                                   shading=f["shading"], cull=f["cull"])
    # RGBA8 first (forward-shaded or banded), then the rest (the two passes)
    return frame.rgba8.copy(), np.array(frame.depth), np.array(frame.color)


frames = st.fixed_dictionaries({
    "mesh": st.sampled_from(["soup", 200, 3000]),
    "seed": st.integers(0, 2**32 - 1),
    "clipped": st.booleans(),
    "eye": st.tuples(st.floats(-1.5, 1.5), st.floats(-1.5, 1.5), st.floats(3.2, 5.0)),
    "shading": st.sampled_from(["flat", "gouraud", "phong"]),
    "cull": st.sampled_from(["none", "back"]),
})


@settings(max_examples=60, deadline=None)
@given(f=frames, size=st.one_of(st.tuples(st.integers(1, 90), st.integers(1, 90)),
                                st.sampled_from([(96, 64), (300, 260)])))
def test_the_narrow_specialization_gives_the_wide_ones_bits(f, size):
    with _recording(False) as seen:
        want = _render(f, size)
    with _recording(True) as forced:
        got = _render(f, size)
    assert forced and all(w is True for w in forced)
    for a, b in zip(got, want, strict=True):
        np.testing.assert_array_equal(a, b)
    if f["mesh"] == "soup" and f["clipped"] and f["cull"] == "none":
        assert seen == [True]  # (the triangle crossing the near plane is drawn: clipped)


def _wide_of(mesh, cam, size, shading="gouraud"):
    with _recording(False) as seen:
        frame = Renderer(*size).render(mesh, _LIGHTS, camera=cam, shading=shading, cull="back")
        assert frame.rgba8.shape == (size[1], size[0], 4)
    return seen[0]


def test_which_frames_take_the_narrow_specialization():
    """Narrow for a fine mesh (every box < SMALL px), wide for a coarse one or a clipped
    one; the helper's guess agrees on these."""
    cam = Camera.look_at(eye=(0, 0, 3.5))
    near = Camera.look_at(eye=(0, 0, 3.0), near=2.5)  # the plane cuts the sphere in view
    for mesh, c, size, want in ((_SPHERES[3000], cam, (96, 64), None),
                                (_SPHERES[200], cam, (300, 260), True),
                                (_SPHERES[3000], near, (96, 64), True)):
        assert _wide_of(mesh, c, size) is want
        view, proj = c.view, c.projection_for(*size)
        assert _renderer._wide_boxes(mesh, view, proj, *size) is (want is True)


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), size=st.tuples(st.integers(8, 200), st.integers(8, 200)),
       z=st.floats(2.4, 6.0))
def test_the_helpers_guess_expects_narrow_only_when_setup_finds_it(seed, size, z):
    """_wide_boxes False (the helper compiles the narrow kernels) only for frames whose
    Binned.wide is None: a wrong guess costs a compile, and this one must not happen on
    a frame with every vertex in view and every window x extent under SMALL px."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 200))
    centres = rng.uniform(-0.5, 0.5, (n, 1, 3))
    verts = (centres + rng.choice([0.005, 0.02, 0.08], (n, 1, 1))
             * rng.uniform(-1, 1, (n, 3, 3))).reshape(3 * n, 3)
    mesh = Mesh(verts, np.arange(3 * n).reshape(n, 3))
    cam = Camera.look_at(eye=(0, 0, z))
    guess = _renderer._wide_boxes(mesh, cam.view, cam.projection_for(*size), *size)
    if not guess:
        assert _wide_of(mesh, cam, size) is None
    assert _kernels.SMALL == core.SMALL
