"""Image tests of the core renderer with exact expectations (issue 2, "Done when")."""

from __future__ import annotations

import math

import numpy as np
import pytest

from phong import transforms
from phong.lighting import Light, LightModel, Material, shade
from phong.mesh import Mesh, uv_sphere
from phong.pipeline import Camera, Renderer, render

N = 129  # odd: the image centre is a pixel centre
DARK = LightModel(ambient=(0, 0, 0, 1))
ORTHO = Camera(view=np.eye(4) @ transforms.translate(0, 0, -3),
               projection=transforms.ortho(-1, 1, -1, 1, 1, 5))


def _unit(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


def _pixel_of(x, y, n=N):
    """Image (row, col) of the point (x, y) in [-1,1]² under ORTHO (row 0 = top)."""
    col = (x + 1) / 2 * n - 0.5
    row = (1 - (y + 1) / 2) * n - 0.5
    return row, col


@pytest.fixture(scope="module")
def sphere():
    return uv_sphere(slices=192, stacks=96, axis="z")


@pytest.mark.parametrize("toward", [(1, 1, 1), (-1, 0.5, 2), (0.3, -0.8, 1)])
def test_brightest_diffuse_pixel_is_where_n_parallel_to_l(sphere, toward):
    L = _unit(toward)
    mat = Material(ambient=(0, 0, 0, 1), diffuse=(1, 1, 1, 1))
    f = Renderer(N, N).render(sphere, [Light.directional(L)], mat, camera=ORTHO, shading="phong",
                              light_model=DARK, lights_in_eye_space=True)
    lum = f.color[..., 0]
    r, c = np.unravel_index(np.argmax(np.where(f.mask, lum, -1)), lum.shape)
    er, ec = _pixel_of(L[0], L[1])
    assert abs(r - er) <= 1 and abs(c - ec) <= 1
    # And its value is n·L at that pixel centre: the normal of the unit sphere is the position.
    x, y = (c + 0.5) / N * 2 - 1, 1 - (r + 0.5) / N * 2
    n = np.array([x, y, math.sqrt(max(0.0, 1 - x * x - y * y))])
    assert lum[r, c] == pytest.approx(n @ L, abs=2e-3)


@pytest.mark.parametrize("specular_model", ["blinn", "phong"])
@pytest.mark.parametrize("toward", [(1, 1, 1), (-0.6, 0.2, 1)])
def test_highlight_is_where_n_parallel_to_h(sphere, specular_model, toward):
    L = _unit(toward)
    V = np.array([0.0, 0.0, 1.0])
    H = _unit(L + V)  # N ∥ H (Blinn) is also where R ∥ V (Phong): N bisects L and V.
    mat = Material(ambient=(0, 0, 0, 1), diffuse=(0, 0, 0, 1), specular=(1, 1, 1, 1),
                   shininess=128)
    f = Renderer(N, N).render(sphere, [Light.directional(L)], mat, camera=ORTHO, shading="phong",
                              light_model=LightModel(ambient=(0, 0, 0, 1),
                                                     specular_model=specular_model),
                              lights_in_eye_space=True)
    spec = f.terms["specular"][..., 0]
    r, c = np.unravel_index(np.argmax(np.where(f.mask, spec, -1)), spec.shape)
    er, ec = _pixel_of(H[0], H[1])
    assert abs(r - er) <= 1 and abs(c - ec) <= 1


def test_flat_shading_gives_one_colour_per_triangle():
    mesh = uv_sphere(slices=12, stacks=6)
    f = render(mesh, [Light.directional((1, 2, 3))], Material(specular=(1, 1, 1, 1), shininess=20),
               width=96, height=96, shading="flat")
    tri = f.triangle[f.mask]
    col = f.color[f.mask]
    order = np.argsort(tri, kind="stable")
    tri, col = tri[order], col[order]
    starts = np.flatnonzero(np.r_[True, tri[1:] != tri[:-1]])
    for a, b in zip(starts, np.r_[starts[1:], len(tri)], strict=True):
        assert np.all(col[a:b] == col[a])
    assert len(starts) > 20  # many triangles visible, several distinct colours
    assert len(np.unique(col, axis=0)) > 10


def test_flat_colour_is_the_equation_at_the_centroid_with_the_face_normal():
    v = np.array([[-1, -1, 0], [1, -1, 0], [0, 1, -0.5]], float)
    mesh = Mesh(v, np.array([[0, 1, 2]]))
    lt = Light.point((0.5, 0.5, 2), attenuation=(1, 0.1, 0.0))
    mat = Material(specular=(1, 1, 1, 1), shininess=10)
    f = render(mesh, [lt], mat, camera=ORTHO, width=32, height=32, shading="flat")
    # Expected, by hand: eye space is world shifted by −3 in z.
    P = v.mean(axis=0) - [0, 0, 3]
    n = _unit(np.cross(v[1] - v[0], v[2] - v[0]))
    lt_eye = lt.transformed(ORTHO.view)
    expected = shade(P[None], n[None], [lt_eye], mat).color[0]
    np.testing.assert_allclose(f.color[f.mask], np.broadcast_to(expected, (f.mask.sum(), 4)),
                               atol=1e-6)


def _two_triangles(z_first, z_second):
    tri = np.array([[-1, -1, 0], [1, -1, 0], [0, 1, 0]], float)
    v = np.concatenate([tri + [0, 0, z_first], tri * 0.8 + [0, 0, z_second]])
    return Mesh(v, np.array([[0, 1, 2], [3, 4, 5]]))


@pytest.mark.parametrize("near_first", [True, False])
def test_a_triangle_behind_another_is_hidden(near_first):
    zs = (0.5, -0.5) if near_first else (-0.5, 0.5)
    f = render(_two_triangles(*zs), [], Material(emission=(1, 1, 1, 1)), camera=ORTHO,
               width=64, height=64, shading="flat")
    near_tri = 0 if near_first else 1
    overlap = f.mask & (f.triangle >= 0)
    # Where the small triangle lies inside the big one, the nearer one wins.
    small_inside = f.triangle == 1
    if near_first:
        assert not small_inside.any()
    else:
        assert small_inside.sum() > 100
    assert np.all(f.triangle[overlap] >= 0)
    assert (f.triangle == near_tri).sum() > 100


def test_gouraud_interpolates_clamped_vertex_colours():
    # One triangle, lit per vertex: the pixel colour is the perspective-correct blend of
    # the three clamped vertex colours, with the bary the renderer used.
    v = np.array([[-1, -1, 0], [1, -1, -1], [0, 1, 0.5]], float)
    nrm = np.array([[0, 0, 1], [0.6, 0, 0.8], [-0.6, 0, 0.8]])
    mesh = Mesh(v, np.array([[0, 1, 2]]), normals=nrm)
    lt = Light(position=(0, 0, 1, 0), diffuse=(2, 2, 2, 1))  # saturates some vertices
    cam = Camera.look_at((0, 0, 3), (0, 0, 0), fovy=60, near=1, far=10)
    f = render(mesh, [lt], Material(), camera=cam, width=48, height=48, shading="gouraud",
               lights_in_eye_space=True)
    P_eye = v @ cam.view[:3, :3].T + cam.view[:3, 3]
    n_eye = nrm @ transforms.normal_matrix(cam.view).T
    vc = shade(P_eye, n_eye / np.linalg.norm(n_eye, axis=1, keepdims=True), [lt]).color
    m = f.mask
    expected = f.bary[m] @ vc
    np.testing.assert_allclose(f.color[m], expected, atol=2e-6)
    assert m.sum() > 300


def test_mesh_crossing_the_near_plane_renders_without_artefacts():
    # A floor y = −1 running from behind the eye (z = +5) to far away (z = −60).
    v = np.array([[-40, -1, 5], [40, -1, 5], [40, -1, -60], [-40, -1, -60]], float)
    mesh = Mesh(v, np.array([[0, 1, 2], [0, 2, 3]]))
    cam = Camera.look_at((0, 0, 0), (0, 0, -1), fovy=90, near=0.5, far=100)
    f = render(mesh, [Light.directional((0, 1, 0))], Material(), camera=cam, width=64, height=64,
               shading="phong")
    assert np.all(np.isfinite(f.color))
    # The floor covers every pixel whose ray hits it before z = −60 inside |x| ≤ 40.
    rows = np.arange(64)
    y_ndc = 1 - (rows + 0.5) / 64 * 2      # tan(45°) = 1
    covered_rows = f.mask.all(axis=1)
    hits = (y_ndc < 0) & (1 / np.maximum(-y_ndc, 1e-9) < 60)
    np.testing.assert_array_equal(covered_rows[hits], True)
    assert not f.mask[y_ndc > 0].any()
    # Its normal is +y everywhere and the light is overhead: one diffuse value throughout.
    c = f.color[f.mask][:, 0]
    assert np.ptp(c) < 1e-5 and c[0] == pytest.approx(0.04 + 0.8, abs=1e-5)
    # Depth stays in [0, 1].
    assert f.depth[f.mask].min() >= 0 and f.depth[f.mask].max() <= 1


def test_terms_add_up_to_the_image():
    f = render(uv_sphere(), [Light.directional((1, 1, 1)), Light.point((2, 0, 2))],
               Material(specular=(0.5, 0.5, 0.5, 1), emission=(0.05, 0, 0, 1), shininess=30),
               width=64, height=64, shading="phong")
    total = sum(f.terms[k] for k in ("ambient", "diffuse", "specular", "emission"))
    np.testing.assert_allclose(np.clip(total[f.mask][:, :3], 0, 1), f.color[f.mask][:, :3],
                               atol=1e-6)
    assert not f.mask[0, 0] and np.all(f.color[0, 0] == [0, 0, 0, 1])


def test_two_sided_lighting_in_the_renderer():
    # A quad facing away from the camera (CW on screen): back material, lit with −n.
    v = np.array([[-1, -1, 0], [-1, 1, 0], [1, 1, 0], [1, -1, 0]], float)
    mesh = Mesh(v, np.array([[0, 1, 2], [0, 2, 3]]), normals=np.tile([0, 0, -1.0], (4, 1)))
    back = Material(ambient=(0, 0, 0, 1), diffuse=(0, 1, 0, 1))
    front = Material(ambient=(0, 0, 0, 1), diffuse=(1, 0, 0, 1))
    for shading in ("flat", "gouraud", "phong"):
        f = render(mesh, [Light(position=(0, 0, 1, 0))], front, camera=ORTHO, width=16, height=16,
                   shading=shading, light_model=LightModel(ambient=(0, 0, 0, 1), two_side=True),
                   back_material=back, lights_in_eye_space=True)
        np.testing.assert_allclose(f.color[f.mask], np.broadcast_to([0, 1, 0, 1], (256, 4)),
                                   atol=1e-6, err_msg=shading)


def test_frame_png_round_trip(tmp_path):
    from PIL import Image

    f = render(uv_sphere(), width=40, height=30)
    paths = f.save(tmp_path / "x.png", terms=True)
    assert [p.name for p in paths] == ["x.png", "x_ambient.png", "x_diffuse.png", "x_specular.png",
                                       "x_emission.png"]
    img = np.asarray(Image.open(paths[0]))
    np.testing.assert_array_equal(img, f.rgba8)
    assert img.shape == (30, 40, 4)
    assert f._repr_png_()[:8] == b"\x89PNG\r\n\x1a\n"


# ---------------------------------------------------------------------------
# Malformed input: a clear error naming the parameter.


def test_nan_vertices():
    with pytest.raises(ValueError, match="vertices"):
        render((np.array([[0, 0, 0], [1, 0, 0], [0, np.nan, 0]]), np.array([[0, 1, 2]])))


def test_out_of_range_indices():
    with pytest.raises(ValueError, match="triangles"):
        render((np.eye(3), np.array([[0, 1, 3]])))


def test_empty_mesh():
    with pytest.raises(ValueError, match="empty|at least one"):
        render((np.zeros((0, 3)), np.zeros((0, 3), int)))


@pytest.mark.parametrize("w, h", [(0, 10), (10, 0), (-1, 5), (2.5, 4)])
def test_bad_image_size(w, h):
    with pytest.raises(ValueError, match="width|height"):
        render(uv_sphere(), width=w, height=h)


def test_bad_shading_name():
    with pytest.raises(ValueError, match="shading must be one of flat, gouraud, phong"):
        render(uv_sphere(), shading="toon")


def test_bad_lights_and_material():
    with pytest.raises(ValueError, match=r"lights\[1\] must be a phong.Light"):
        render(uv_sphere(), [Light(), "sun"])
    with pytest.raises(ValueError, match="material must be a phong.Material"):
        render(uv_sphere(), [Light()], material=(1, 0, 0))


def test_unreadable_mesh_file(tmp_path):
    from phong.assets import load

    p = tmp_path / "broken.obj"
    p.write_text("this is not an obj file\n")
    with pytest.raises(ValueError, match="broken.obj"):
        load(p)
    with pytest.raises(FileNotFoundError):
        load(tmp_path / "missing.ply")


# ---------------------------------------------------------------------------
# The image stage (phong._image, straight from the visibility buffer) and the
# Fragments path (per-fragment arrays + shade()) must give the same pixels.

_IMAGE_CASES = [
    dict(shading=s, light_model=m, back_material=b, cull=c)
    for s in ("flat", "gouraud", "phong")
    for m, b, c in (
        (LightModel(), None, "back"),
        (LightModel(two_side=True), Material(diffuse=(0.1, 0.9, 0.2, 0.5)), "none"),
        (LightModel(separate_specular=True, local_viewer=True), None, "none"),
        (LightModel(specular_model="phong"), None, "front"),
    )
] + [  # non-integral exponents: the lighting batches' pow loops, not power_k's
    dict(shading=s, light_model=LightModel(two_side=True), back_material=None, cull="none",
         shininess=20.5, exponent=7.25)
    for s in ("gouraud", "phong")
]


@pytest.mark.parametrize("case", _IMAGE_CASES,
                         ids=[f"{c['shading']}-pow" if "exponent" in c else f"{c['shading']}-{i % 4}"
                              for i, c in enumerate(_IMAGE_CASES)])
def test_image_stage_equals_the_fragment_path(case):
    from phong.pipeline import frame_fragments, shade_fragments

    case = dict(case)
    shininess, exponent = case.pop("shininess", 20), case.pop("exponent", 8)
    # an open cylinder-like sphere cut by the near plane shows back faces
    mesh = uv_sphere(1.0, 24, 16)
    cam = Camera.look_at((0.3, 0.4, 2.0), (0, 0, 0), fovy=70, near=1.3, far=5)
    lights = [Light.point((1.5, 2.0, 2.5), attenuation=(1, 0.1, 0.02)),
              Light.spot((-1, 0.5, 2), (0.4, -0.2, -1), cutoff=25, exponent=exponent,
                         color=(0.3, 0.6, 1))]
    mat = Material(ambient=(0.2, 0.1, 0.1, 1), diffuse=(0.8, 0.4, 0.3, 0.8),
                   specular=(0.9, 0.9, 0.9, 1), emission=(0.05, 0, 0.1, 1), shininess=shininess)
    bg = (0.1, 0.2, 0.3, 0.5)
    frame = Renderer(61, 47).render(mesh, lights, mat, camera=cam, background=bg, **case)
    ys, xs = np.nonzero(frame.mask)
    assert 0 < len(ys) < frame.mask.size
    sh = shade_fragments(frame, frame_fragments(frame, np.c_[xs, ys]))
    np.testing.assert_array_equal(frame.color[ys, xs], sh.color)
    np.testing.assert_array_equal(frame.color[~frame.mask], np.tile(np.float32(bg), (int((~frame.mask).sum()), 1)))
    np.testing.assert_array_equal(frame.rgba8, np.rint(frame.color * np.float32(255)).astype(np.uint8))


def test_frame_reads_stay_valid_after_later_frames():
    """A Frame resolves lazily from buffers the renderer reuses only once no frame holds them."""
    r = Renderer(40, 30)
    mesh = uv_sphere(1.0, 16, 12)
    first = r.render(mesh, shading="phong")
    ref = render(mesh, shading="phong", width=40, height=30).color.copy()
    for k in range(3):  # later frames of other scenes must not overwrite the first one's inputs
        r.render(mesh, shading="gouraud", model_matrix=transforms.translate((0.3 * k, 0, 0)))
    np.testing.assert_array_equal(first.color, ref)
    assert first.terms["diffuse"].shape == (30, 40, 4)
    assert (first.triangle >= 0).sum() == first.mask.sum()


def test_eye_space_rows_equal_the_whole_arrays():
    """Gouraud at many vertices transforms only the rows it lights: same values as the
    whole, its positions M·v in double (float32 P is their rounding), as phong.gl's."""
    from phong.pipeline import vertex
    from phong.pipeline.renderer import _EyeSpace, eye_normals, lit_positions, vertex_stage

    mesh = uv_sphere(1.0, 20, 14)
    mv = Camera.look_at((0.5, 0.8, 3.0), (0, 0.2, 0)).view @ transforms.rotate(30, (1, 2, 0.5))
    P_all, _ = vertex_stage(mesh, mv, np.eye(4))
    N_all = eye_normals(mesh, mv)
    obj = np.concatenate([mesh.vertices, np.ones((len(mesh.vertices), 1))], axis=1)
    P64 = vertex.homogeneous(obj, mv, np.eye(4))[0][:, :3]  # phong.gl's M·v
    idx = np.array([5, 0, 17, len(mesh.vertices) - 1, 17])
    P, N = _EyeSpace(mesh, mv).lit(idx)
    assert P.dtype == np.float64 and N.dtype == np.float32
    np.testing.assert_array_equal(P, P64[idx])
    np.testing.assert_array_equal(P.astype(np.float32), P_all[idx])
    np.testing.assert_array_equal(N, N_all[idx])
    np.testing.assert_array_equal(lit_positions(mesh, mv, idx), P64[idx])
    eye = _EyeSpace(mesh, mv)
    np.testing.assert_array_equal(eye.P, P_all)
    np.testing.assert_array_equal(eye.lit(idx)[1], N_all[idx])
    np.testing.assert_array_equal(eye.lit(slice(3, 9))[0], P64[3:9])


@pytest.mark.parametrize("two_side, own_normals", [(False, True), (True, True), (False, False)])
def test_gouraud_lighting_only_used_vertices_gives_the_same_image(monkeypatch, two_side,
                                                                   own_normals):
    """More vertices than pixels: only vertices of visible triangles are transformed and lit;
    the image equals lighting them all (with the mesh's normals, or computed ones)."""
    from phong.pipeline import renderer as pipeline

    mesh = uv_sphere(1.0, 64, 48)
    if not own_normals:
        mesh = Mesh(mesh.vertices, mesh.triangles)
    kw = dict(shading="gouraud", light_model=LightModel(two_side=two_side), cull="none",
              lights=[Light.point((1, 2, 3), attenuation=(1, 0.05, 0.01))])
    assert 4 * len(mesh.vertices) > 24 * 20  # the rows path
    some = Renderer(24, 20).render(mesh, **kw)
    monkeypatch.setattr(pipeline, "_light_all_vertices", lambda V, covered: True)
    every = Renderer(24, 20).render(mesh, **kw)
    np.testing.assert_array_equal(some.color, every.color)
    np.testing.assert_array_equal(some.rgba8, every.rgba8)
    np.testing.assert_array_equal(some.terms["specular"], every.terms["specular"])


def test_gouraud_lights_the_vertices_of_drawn_triangles(monkeypatch):
    """Few vertices per pixel: only vertices of triangles setup did not cull are lit, a
    superset of those the image reads; the image equals lighting every vertex."""
    from phong.pipeline.resolve import image as _image

    mesh = uv_sphere(1.0, 24, 16)
    kw = dict(shading="gouraud", cull="back", lights=[Light.point((1, 2, 3))])
    calls = []
    drawn = _image.drawn

    def spy(vis, tris, V):
        used = drawn(vis, tris, V)
        assert used.sum() < 0.75 * V  # back faces culled: the selection is used
        calls.append((used, type(vis).__name__))
        return used

    monkeypatch.setattr(_image, "drawn", spy)
    some = Renderer(160, 120).render(mesh, **kw)
    assert some.rgba8.any()
    # lit from setup's status alone, before the forward-shaded pass (back faces culled:
    # resolve.forward): given the Binned of stages 1-4, not a visibility buffer
    assert [name for _, name in calls] == ["Binned"]
    won = np.unique(some.triangle[some.triangle >= 0])
    seen_used = np.zeros(mesh.vertices.shape[0], bool)
    seen_used[mesh.triangles[won].ravel()] = True
    assert seen_used.any()
    assert not (seen_used & ~calls[0][0]).any()  # every vertex the image reads is lit
    monkeypatch.setattr(_image, "drawn", lambda vis, tris, V: np.ones(V, bool))
    every = Renderer(160, 120).render(mesh, **kw)
    np.testing.assert_array_equal(some.color, every.color)
    np.testing.assert_array_equal(some.rgba8, every.rgba8)
