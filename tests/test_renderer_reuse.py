"""A Renderer reused from frame to frame gives each frame the image a fresh one gives.

What a Renderer keeps between frames (docs/PERFORMANCE.md, core10k and fast10k): its
buffers (depth, visibility, RGBA8, scratch), the last eye-space lights, lighting tables and
normal matrix, each Light's and uniform Material's table row, the last light table. The
raster pass writes depth through a band buffer when it clears full-width rows (banded)
and straight into the depth buffer otherwise; both must give the same depth and winners.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from phong.lighting import Light, LightModel, Material
from phong.mesh import uv_sphere
from phong.pipeline import Camera, Renderer
from phong.pipeline.light import lanes
from phong.pipeline.raster import RasterTarget, rasterize
from phong.pipeline.raster.core import TILE, visibility, visibility_pass

_MESHES = {n: uv_sphere(n, 2 * n) for n in (6, 12, 24)}
_LIGHTS = [Light(position=(2.0, 3.0, 4.0, 1.0)), Light(position=(-1.0, 0.5, 1.0, 0.0),
                                                       diffuse=(0.4, 0.9, 0.3, 1.0)),
           Light(position=(0.0, -2.0, 3.0, 1.0), specular=(0.2, 0.2, 1.0, 1.0),
                 linear_attenuation=0.3)]
_MATERIALS = [Material(), Material(diffuse=(0.9, 0.2, 0.1, 1.0), specular=(1.0, 1.0, 1.0, 1.0),
                                   shininess=40.0),
              Material(ambient=(0.3, 0.3, 0.0, 1.0), diffuse=(0.1, 0.6, 0.9, 0.5))]

frames = st.fixed_dictionaries({
    "mesh": st.sampled_from(sorted(_MESHES)),
    "lights": st.lists(st.sampled_from(range(len(_LIGHTS))), min_size=1, max_size=3),
    "material": st.sampled_from(range(len(_MATERIALS))),
    "eye": st.tuples(st.floats(-3, 3), st.floats(-3, 3), st.floats(2.0, 5.0)),
    "shading": st.sampled_from(["flat", "gouraud", "phong"]),
    "cull": st.sampled_from(["none", "back"]),
    "two_side": st.booleans(),
    "separate": st.booleans(),
    "background": st.sampled_from([(0.0, 0.0, 0.0, 1.0), (0.2, 0.4, 0.6, 1.0)]),
})


def _render(r: Renderer, f: dict):
    frame = r.render(_MESHES[f["mesh"]], [_LIGHTS[i] for i in f["lights"]],
                     _MATERIALS[f["material"]], camera=Camera.look_at(eye=f["eye"]),
                     shading=f["shading"], cull=f["cull"], background=f["background"],
                     light_model=LightModel(two_side=f["two_side"],
                                            separate_specular=f["separate"]))
    return frame.rgba8.copy(), np.array(frame.depth), np.array(frame.color)


@pytest.mark.parametrize("size", [(96, 80), (70, 33)])
@settings(max_examples=25, deadline=None)
@given(seq=st.lists(frames, min_size=2, max_size=4))
def test_reused_renderer_equals_fresh_renders(size, seq):
    """Each frame of a sequence through one Renderer (same Light and Material objects
    frame after frame, or others) equals that frame rendered by a new Renderer: RGBA8,
    depth and float colour, bit for bit."""
    reused = Renderer(*size)
    for f in seq:
        got = _render(reused, f)
        want = _render(Renderer(*size), f)
        for a, b in zip(got, want, strict=True):
            assert a.tobytes() == b.tobytes()


def test_same_frame_twice_is_the_same_image():
    """The second render of an unchanged scene (the case the kept tables serve) is the first."""
    r = Renderer(128, 96)
    f = dict(mesh=24, lights=[0, 1], material=1, eye=(0.5, 1.0, 3.0), shading="gouraud",
             cull="back", two_side=False, separate=True, background=(0.0, 0.0, 0.0, 1.0))
    first = _render(r, f)
    second = _render(r, f)
    for a, b in zip(first, second, strict=True):
        assert a.tobytes() == b.tobytes()


def _random_clip(rng, n):
    xy = rng.uniform(-1.2, 1.2, size=(3 * n, 2))
    z = rng.uniform(-0.9, 0.9, size=(3 * n, 1))
    w = rng.uniform(0.5, 2.0, size=(3 * n, 1))
    return np.hstack([xy * w, z * w, w]), np.arange(3 * n).reshape(n, 3)


@pytest.mark.parametrize("size", [(64, 64), (100, 70), (33, 129), (1, 40)])
@pytest.mark.parametrize("seed", range(6))
def test_banded_depth_pass_equals_the_tile_by_tile_one(size, seed):
    """clear_depth=1.0 over the whole target (banded: depth through a band buffer) gives
    the depth buffer and winners of clearing first and reading it (tile by tile)."""
    rng = np.random.default_rng(seed)
    clip, tris = _random_clip(rng, 60)
    W, H = size
    banded = RasterTarget(W, H)
    vb = visibility(banded, clip, tris, clear_depth=1.0)
    plain = RasterTarget(W, H)
    plain.depth[:] = np.float32(0.25)  # (cleared below, as GL would)
    plain.clear_depth(1.0)
    vp = visibility(plain, clip, tris)
    assert banded.depth.tobytes() == plain.depth.tobytes()
    fb, fp = vb.fragments(), vp.fragments()
    order_b, order_p = np.argsort(fb.pixel), np.argsort(fp.pixel)
    for name in ("pixel", "tri", "bary", "depth"):
        assert getattr(fb, name)[order_b].tobytes() == getattr(fp, name)[order_p].tobytes()
    assert W * TILE <= (1 << 17)  # (these sizes take the banded path)


def test_banded_depth_pass_keeps_rasterize_results():
    """rasterize() after an earlier pass left other values in the buffer: a clearing pass
    overwrites every pixel (no band row left stale)."""
    rng = np.random.default_rng(7)
    clip, tris = _random_clip(rng, 40)
    t = RasterTarget(80, 72)
    t.depth[:] = np.float32(0.5)
    v = visibility(t, clip, tris, clear_depth=0.75)
    covered = np.zeros(80 * 72, bool)
    covered[v.fragments().pixel] = True
    d = t.depth.reshape(-1)
    assert np.all(d[~covered] == np.float32(0.75))
    t2 = RasterTarget(80, 72)
    t2.clear_depth(0.75)
    f2 = rasterize(t2, clip, tris)
    assert np.array_equal(np.sort(f2.pixel), np.sort(v.fragments().pixel))
    assert t2.depth.tobytes() == t.depth.tobytes()


def test_light_and_material_tables_are_kept_per_object():
    """light_table and the uniform material row are the rows built from the fields, the
    same (read-only) arrays for the same objects, new ones for other objects."""
    lights = tuple(_LIGHTS)
    t1 = lanes.light_table(lights)
    assert not t1.flags.writeable
    assert lanes.light_table(lights) is t1
    fresh = np.stack([lanes._build_light_row(lt) for lt in lights])
    assert t1.tobytes() == fresh.tobytes()
    other = tuple(Light(position=lt.position, diffuse=lt.diffuse) for lt in lights)
    t2 = lanes.light_table(other)
    assert t2 is not t1
    assert t2.tobytes() == np.stack([lanes._build_light_row(lt) for lt in other]).tobytes()
    m = _MATERIALS[1]
    row = lanes._material_table(m, 50)
    assert row.shape == (1, lanes._MAT_COLS) and not row.flags.writeable
    assert lanes._material_table(m, 7) is row


def test_per_vertex_material_table_is_not_kept_as_uniform():
    """A Material with per-point colours gets its (N, 17) table for each N asked."""
    cols = np.linspace(0.0, 1.0, 12).reshape(3, 4)
    m = Material(diffuse=cols)
    a = lanes._material_table(m, 3)
    assert a.shape == (3, lanes._MAT_COLS)
    assert np.array_equal(a[:, lanes._KD:lanes._KD + 4], cols)
    with pytest.raises(ValueError, match="N = 1 rows"):
        lanes._material_table(m, 1)


def test_background_is_kept_only_for_the_same_tuple_of_numbers():
    """The Renderer keeps the checked background of a tuple of Python numbers (immutable);
    a list or an array changed in place between frames, or a new tuple, is read again."""
    mesh, lt, mat = _MESHES[6], [_LIGHTS[0]], _MATERIALS[0]

    def corner(r, bg):  # a pixel no triangle covers
        return r.render(mesh, lt, mat, background=bg, shading="gouraud",
                        camera=Camera.look_at(eye=(0.0, 0.0, 30.0))).rgba8[0, 0].tolist()

    r = Renderer(40, 30)
    bg = (0.2, 0.4, 0.6, 1.0)
    assert corner(r, bg) == corner(r, bg) == [51, 102, 153, 255]
    assert corner(r, (1.0, 0.0, 0.0, 1.0)) == [255, 0, 0, 255]
    for mutable in ([0.2, 0.4, 0.6, 1.0], np.array([0.2, 0.4, 0.6, 1.0])):
        assert corner(r, mutable) == [51, 102, 153, 255]
        mutable[0] = 1.0
        assert corner(r, mutable) == [255, 102, 153, 255]
    zero_d = (np.array(0.0), 0.0, 0.0, 1.0)  # a tuple holding a mutable 0-d array
    assert corner(r, zero_d) == [0, 0, 0, 255]
    zero_d[0][...] = 1.0
    assert corner(r, zero_d) == [255, 0, 0, 255]
    with pytest.raises(ValueError, match="background"):
        r.render(mesh, lt, mat, background=(0.0, float("nan"), 0.0, 1.0))
    with pytest.raises(ValueError, match="background"):
        r.render(mesh, lt, mat, background=(0.0, 0.0, 1.0))


def test_raster_input_checks_on_the_fast_path():
    """float64 C-contiguous clip and int64 triangles skip the conversions, not the checks."""
    t = RasterTarget(16, 16)
    clip = np.array([[-1.0, -1.0, 0.0, 1.0], [1.0, -1.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0]])
    tris = np.array([[0, 1, 2]], np.int64)
    with pytest.raises(ValueError, match="clip must be finite; vertex 1"):
        visibility(t, np.where(np.arange(3)[:, None] == 1, np.inf, clip), tris)
    with pytest.raises(ValueError, match=r"clip must have shape \(V, 4\)"):
        visibility(t, clip[:, :3].copy(), tris)
    with pytest.raises(ValueError, match="triangles must index vertices 0..2"):
        visibility(t, clip, np.array([[0, 1, 3]], np.int64))
    with pytest.raises(ValueError, match="viewport must be 4 integers"):
        visibility(t, clip, tris, viewport=(0, 0, 16.5, 16))
    a = rasterize(t, clip, tris)
    b = rasterize(RasterTarget(16, 16), clip.astype(np.float32), tris.astype(np.int32).T.copy().T,
                  viewport=[np.int32(0), 0, 16, np.int64(16)])
    assert np.array_equal(a.pixel, b.pixel) and np.array_equal(a.depth, b.depth)


def test_ro_of_a_read_only_array_is_the_array():
    from phong.runtime.threads import ro

    a = np.arange(4.0)
    v = ro(a)
    assert v is not a and not v.flags.writeable and a.flags.writeable
    assert ro(v) is v


_SPHERE = uv_sphere(1.0, 64, 32)  # (the camera outside it; V = 1986: 64×48's visibility
# buffer fits in the clip coordinates' room)


def _phong_frame(r: Renderer, eye, terms=True):
    return r.render(_SPHERE, [_LIGHTS[0], _LIGHTS[2]], _MATERIALS[1],
                    camera=Camera.look_at(eye=eye), shading="phong", terms=terms)


def _addr(a: np.ndarray) -> int:
    return a.__array_interface__["data"][0]


def test_phong_frames_write_into_the_same_buffers_once_the_last_is_dropped(monkeypatch):
    """Per-pixel Phong's per-vertex arrays (eye positions, normals, clip coordinates) and
    the depth buffer are the Renderer's reused buffers: a frame dropped before the next
    leaves its memory to it (no second set beside it: the 1M-triangle bench row's peak
    RSS, docs/PERFORMANCE.md rss1m); the clip coordinates, dead once binned, share their
    buffer with the normals and the visibility buffer."""
    from phong.pipeline import renderer, vertex

    seen: list[tuple[int, ...]] = []
    positions, unit_normals = vertex.positions, vertex.unit_normals

    def spy_positions(*a, out=None, **k):
        assert out is not None
        seen.append((_addr(out[0]), _addr(out[1])))
        return positions(*a, out=out, **k)

    def spy_normals(n, m, out=None):
        assert out is not None
        seen[-1] += (_addr(out),)
        return unit_normals(n, m, out=out)

    def spy_visibility(*a, vis_room=None, **k):
        out = visibility_pass(*a, vis_room=vis_room, **k)
        seen[-1] += (_addr(vis_room), _addr(out.vis))
        return out

    monkeypatch.setattr(vertex, "positions", spy_positions)
    monkeypatch.setattr(vertex, "unit_normals", spy_normals)
    monkeypatch.setattr(renderer, "visibility_pass", spy_visibility)
    r = Renderer(64, 48)
    depth = []
    for eye in [(0.5, 1.0, 3.0), (-1.0, 0.2, 2.5), (0.0, -0.5, 4.0)]:
        f = _phong_frame(r, eye)
        depth.append(_addr(f.depth[::-1]))  # (read first: the two passes, with their
        assert f.rgba8.shape == (48, 64, 4)  # visibility buffer)
        del f
    assert seen[0] == seen[1] == seen[2] and len(seen[0]) == 5
    eye_p, clip, room, vis, n = seen[0]
    assert n == clip and room == vis == clip + 12 * _SPHERE.vertices.shape[0]
    assert depth[0] == depth[1] == depth[2]
    # RGBA8 read first (image.draw_bands): the same buffers, and no visibility buffer
    del seen[:]
    for eye in [(0.5, 1.0, 3.0), (-1.0, 0.2, 2.5)]:
        f = _phong_frame(r, eye)
        assert f.rgba8.shape == (48, 64, 4)
        depth.append(_addr(f.depth[::-1]))
        del f
    assert seen == [(eye_p, clip, n)] * 2 and depth[3] == depth[4] == depth[0]


def test_a_kept_phong_frame_is_not_overwritten_by_the_next():
    """A frame still held when the next is rendered keeps its own buffers: its terms and
    fragments, computed only when read (after the next frame, from its eye positions and
    normals), equal those of the same frame from a fresh Renderer."""
    r = Renderer(64, 48)
    a = _phong_frame(r, (0.5, 1.0, 3.0))
    b = _phong_frame(r, (-1.0, 0.2, 2.5))
    assert b.rgba8.shape == (48, 64, 4) and b.terms
    want = _phong_frame(Renderer(64, 48), (0.5, 1.0, 3.0))
    assert all(want.terms[k][..., :3].any() for k in ("ambient", "diffuse", "specular"))
    for name in want.terms:
        assert a.terms[name].tobytes() == want.terms[name].tobytes()
    for x, y in zip(a.fragments, want.fragments, strict=True):
        assert x.tobytes() == y.tobytes()
    assert a.rgba8.tobytes() == want.rgba8.tobytes()
    assert np.array(a.depth).tobytes() == np.array(want.depth).tobytes()
