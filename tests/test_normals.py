"""Face and vertex normals: hand-computed cases, docs/GL-SEMANTICS.md §5's cube corner, properties."""

import math

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from phong.normals import corner_angles, face_areas, face_normals, vertex_normals

WEIGHTS = ("uniform", "area", "angle")


# ---------------------------------------------------------------------------
# Face normals and areas by hand.


def test_ccw_triangle_faces_plus_z():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], dtype=float)
    np.testing.assert_array_equal(face_normals(v, [[0, 1, 2]]), [[0, 0, 1]])
    # Seen from +z the order 0, 2, 1 is clockwise: the normal flips.
    np.testing.assert_array_equal(face_normals(v, [[0, 2, 1]]), [[0, 0, -1]])


def test_unnormalized_face_normal_is_twice_the_area():
    # Right triangle with legs 3 and 4 in the plane x = 1: area 6, (v1-v0)×(v2-v0) = (12, 0, 0).
    v = np.array([[1, 0, 0], [1, 3, 0], [1, 0, 4]], dtype=float)
    np.testing.assert_allclose(face_normals(v, [[0, 1, 2]], normalize=False), [[12, 0, 0]])
    np.testing.assert_allclose(face_areas(v, [[0, 1, 2]]), [6.0])


def test_corner_angles_of_a_right_isosceles_triangle():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], dtype=float)
    np.testing.assert_allclose(corner_angles(v, [[0, 1, 2]]), [[math.pi / 2, math.pi / 4,
                                                               math.pi / 4]])


@pytest.mark.parametrize("tri", [
    [[0, 0, 0], [1, 1, 1], [2, 2, 2]],            # collinear
    [[1, 2, 3], [1, 2, 3], [1, 2, 3]],            # one point
    [[0, 0, 0], [0, 0, 0], [1, 0, 0]],            # two coincident corners
    [[0, 0, 0], [1e8, 0, 0], [2e8, 1e-9, 0]],     # rounding-noise area at a large scale
    [[0, 0, 0], [1e-200, 0, 0], [0, 1e-200, 0]],  # underflowing cross product
])
def test_degenerate_triangle_has_zero_normal_never_nan(tri):
    v = np.array(tri, dtype=float)
    n = face_normals(v, [[0, 1, 2]])
    np.testing.assert_array_equal(n, [[0, 0, 0]])
    assert np.all(np.isfinite(vertex_normals(v, [[0, 1, 2]], "angle")))


def test_thin_but_real_sliver_keeps_its_normal():
    v = np.array([[0, 0, 0], [1, 0, 0], [0.5, 1e-6, 0]])
    np.testing.assert_allclose(face_normals(v, [[0, 1, 2]]), [[0, 0, 1]])


def test_empty_triangle_list():
    v = np.zeros((4, 3))
    assert face_normals(v, np.zeros((0, 3), int)).shape == (0, 3)
    np.testing.assert_array_equal(vertex_normals(v, np.zeros((0, 3), int)), np.zeros((4, 3)))


# ---------------------------------------------------------------------------
# Vertex normals.

# Unit cube [0, 1]³, vertex i at (i & 1, i >> 1 & 1, i >> 2 & 1); each face a CCW-outward quad.
CUBE_V = np.array([[i & 1, i >> 1 & 1, i >> 2 & 1] for i in range(8)], dtype=float)
CUBE_QUADS = {
    (-1, 0, 0): (0, 4, 6, 2), (1, 0, 0): (1, 3, 7, 5),
    (0, -1, 0): (0, 1, 5, 4), (0, 1, 0): (2, 6, 7, 3),
    (0, 0, -1): (0, 2, 3, 1), (0, 0, 1): (4, 5, 7, 6),
}


def triangulated_cube(diagonals):
    """The cube with each quad split along diagonal a–c (False) or b–d (True)."""
    tris = []
    for (a, b, c, d), other in zip(CUBE_QUADS.values(), diagonals, strict=True):
        tris += [(b, c, d), (b, d, a)] if other else [(a, b, c), (a, c, d)]
    return np.array(tris)


@pytest.mark.parametrize("diagonals", [
    (False,) * 6, (True,) * 6, (False, True, False, True, True, False),
    (True, False, True, False, False, True), (False, False, True, True, False, True),
])
def test_cube_corner_angle_weights_ignore_the_triangulation(diagonals):
    """docs/GL-SEMANTICS.md §5: at a cube corner angle weights give (1,1,1)/√3 for any split."""
    t = triangulated_cube(diagonals)
    # The quads really are CCW outward: every face normal is its quad's axis.
    for tri, n in zip(t, face_normals(CUBE_V, t), strict=True):
        center = CUBE_V[tri].mean(axis=0) - 0.5
        np.testing.assert_allclose(n, np.round(2 * center) * (np.abs(2 * center) > 0.9))
    # Each of the 3 faces meeting at a corner subtends 90° there, split or not.
    expected = np.sign(CUBE_V - 0.5) / math.sqrt(3)
    np.testing.assert_allclose(vertex_normals(CUBE_V, t, "angle"), expected, atol=1e-12)


def test_cube_corner_uniform_and_area_depend_on_the_triangulation():
    # Corner 7 = (1, 1, 1): +x split through 7 (two triangles there), +y and +z not (one).
    diagonals = [False, False, False, True, False, True]
    t = triangulated_cube(diagonals)
    counts = {axis: sum(7 in tri for tri in t if np.allclose(
        face_normals(CUBE_V, [tri])[0], axis)) for axis in [(1, 0, 0), (0, 1, 0), (0, 0, 1)]}
    assert list(counts.values()) == [2, 1, 1]
    # Uniform: the mean of 2·x̂ + ŷ + ẑ. Area: every triangle has area ½, so the same.
    expected = np.array([2.0, 1.0, 1.0]) / math.sqrt(6)
    for weights in ("uniform", "area"):
        n7 = vertex_normals(CUBE_V, t, weights)[7]
        np.testing.assert_allclose(n7, expected, atol=1e-12)
        assert not np.allclose(n7, np.ones(3) / math.sqrt(3))
    np.testing.assert_allclose(vertex_normals(CUBE_V, t, "angle")[7], np.ones(3) / math.sqrt(3))


def test_area_weights_by_hand():
    # Vertex 0 shared by a unit right triangle in z = 0 (area ½, normal +z) and a 2×2 one in
    # x = 0 (area 2, normal +x): n = normalize(½ ẑ + 2 x̂).
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 2, 0], [0, 0, 2]], dtype=float)
    t = [[0, 1, 2], [0, 3, 4]]
    np.testing.assert_allclose(vertex_normals(v, t, "area")[0],
                               np.array([2.0, 0, 0.5]) / math.hypot(2.0, 0.5))
    np.testing.assert_allclose(vertex_normals(v, t, "uniform")[0],
                               np.array([1.0, 0, 1.0]) / math.sqrt(2))


def test_unused_and_cancelling_vertices_get_zero():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [5, 5, 5]], dtype=float)
    t = [[0, 1, 2], [0, 2, 1]]  # the same triangle, both windings: the normals cancel
    for weights in WEIGHTS:
        np.testing.assert_array_equal(vertex_normals(v, t, weights), np.zeros((4, 3)))


def test_flat_grid_normals_are_the_plane_normal():
    g = np.linspace(0.0, 1.0, 5)
    x, y = np.meshgrid(g, g, indexing="ij")
    v = np.stack([x.ravel(), y.ravel(), np.zeros(25)], axis=1)
    idx = np.arange(25).reshape(5, 5)
    a, b, c, d = idx[:-1, :-1], idx[1:, :-1], idx[1:, 1:], idx[:-1, 1:]
    t = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3),
                        np.stack([a, c, d], -1).reshape(-1, 3)])
    for weights in WEIGHTS:
        np.testing.assert_allclose(vertex_normals(v, t, weights), np.tile([0, 0, 1.0], (25, 1)))


def test_float32_input_gives_float64_output():
    v = CUBE_V.astype(np.float32)
    out = vertex_normals(v, triangulated_cube([False] * 6), "angle")
    assert out.dtype == np.float64


@pytest.mark.parametrize("kwargs, match", [
    (dict(weights="mean"), "weights"),
    (dict(triangles=[[0, 1, 8]]), "triangles"),
    (dict(triangles=[[0, 1, -1]]), "triangles"),
    (dict(triangles=[[0, 1]]), "triangles"),
    (dict(triangles=[[0.0, 1.0, 2.0]]), "triangles"),
    (dict(vertices=np.zeros((8, 2))), "vertices"),
])
def test_bad_input_raises_value_error_naming_the_parameter(kwargs, match):
    args = dict(vertices=CUBE_V, triangles=[[0, 1, 2]], weights="uniform") | kwargs
    with pytest.raises(ValueError, match=match):
        vertex_normals(**args)


# ---------------------------------------------------------------------------
# Properties.

coords = st.floats(-10, 10, allow_nan=False, width=64)


@st.composite
def meshes(draw, max_vertices=12, max_triangles=20):
    n = draw(st.integers(1, max_vertices))
    v = draw(arrays(np.float64, (n, 3), elements=coords))
    T = draw(st.integers(0, max_triangles))
    t = draw(arrays(np.int64, (T, 3), elements=st.integers(0, n - 1)))
    return v, t


@settings(max_examples=200, deadline=None)
@given(meshes(), st.sampled_from(WEIGHTS))
def test_vertex_normals_are_unit_or_zero_never_nan(mesh, weights):
    v, t = mesh
    n = vertex_normals(v, t, weights)
    assert n.shape == v.shape and np.all(np.isfinite(n))
    length = np.linalg.norm(n, axis=1)
    assert np.all((np.abs(length - 1.0) < 1e-9) | (length == 0.0))


@settings(max_examples=200, deadline=None)
@given(arrays(np.float64, (3, 3), elements=coords))
@example(np.array([[1.0, 3.0, 0.0], [6.25848227e-09, 0.0, 1.0], [0.0, 0.0, 1.0]]))
def test_face_normal_is_perpendicular_to_the_edges(tri):
    n = face_normals(tri, [[0, 1, 2]])[0]
    assert np.all(np.isfinite(n))
    if np.any(n):
        assert abs(np.linalg.norm(n) - 1.0) < 1e-12
        # (v1 − v0) × (v2 − v0) in floating point: its direction is off by up to a few
        # ulps times |a||b| / |a × b| (1 / sin of the corner's angle), large for a sliver
        a, b = tri[1] - tri[0], tri[2] - tri[0]
        cond = np.linalg.norm(a) * np.linalg.norm(b) / np.linalg.norm(np.cross(a, b))
        for e in (a, b, tri[2] - tri[1]):
            bound = (1e-9 + 64 * np.finfo(float).eps * cond) * max(1.0, np.linalg.norm(e))
            assert abs(n @ e) <= bound
        # Right-handed: (v1 − v0, v2 − v0, n) has positive orientation.
        assert np.linalg.det(np.stack([tri[1] - tri[0], tri[2] - tri[0], n])) > 0


@settings(max_examples=100, deadline=None)
@given(meshes(), st.floats(1e-3, 1e3), st.sampled_from(WEIGHTS))
def test_vertex_normals_are_invariant_under_uniform_scale(mesh, s, weights):
    v, t = mesh
    a, b = vertex_normals(v, t, weights), vertex_normals(s * v, t, weights)
    both = np.any(a, axis=1) & np.any(b, axis=1)
    np.testing.assert_allclose(a[both], b[both], atol=1e-6)


def test_face_normals_are_numpys_cross_product_bit_for_bit():
    """The kernel computes (v1 − v0) × (v2 − v0) and its length in NumPy's operation order."""
    rng = np.random.default_rng(3)
    v = rng.normal(size=(200, 3)) * 10.0 ** rng.uniform(-3, 3, size=(200, 1))
    t = rng.integers(0, 200, size=(500, 3))
    t[:20, 2] = t[:20, 0]  # degenerate
    v0, v1, v2 = v[t[:, 0]], v[t[:, 1]], v[t[:, 2]]
    c = np.cross(v1 - v0, v2 - v0)
    length = np.linalg.norm(c, axis=1, keepdims=True)
    deg = length[:, 0] <= 1e-12 * np.sum((v1 - v0) ** 2 + (v2 - v0) ** 2 + (v2 - v1) ** 2, axis=1)
    expect = np.where(deg[:, None], 0.0, c / np.where(length > 0, length, 1.0))
    np.testing.assert_array_equal(face_normals(v, t), expect)
    np.testing.assert_array_equal(face_normals(v, t, normalize=False), np.where(deg[:, None], 0.0, c))
    from phong.normals import centroids_and_normals

    centroid, n = centroids_and_normals(v.astype(np.float32), t)
    p = v.astype(np.float32).astype(np.float64)[t]
    np.testing.assert_array_equal(centroid, p.mean(axis=1))
    np.testing.assert_array_equal(n, face_normals(v.astype(np.float32), t))
