"""Mesh container, primitives, loading through trimesh, OBJ/MTL → Material."""

import math

import numpy as np
import pytest
import trimesh
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from phong.assets import load
from phong.lighting import Material
from phong.mesh import (
    Mesh,
    cube,
    cylinder,
    icosphere,
    plane,
    torus,
    uv_sphere,
    uv_sphere_with_triangles,
)
from phong.transforms import rotate, scale, translate

TRI_V = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]


# ---------------------------------------------------------------------------
# The container.


def test_from_arrays_converts_and_freezes():
    m = Mesh.from_arrays(TRI_V, [[0, 1, 2]], name="tri")
    assert m.vertices.dtype == np.float64 and m.triangles.dtype == np.int64
    assert m.normals is None and m.material is None and m.name == "tri"
    with pytest.raises(ValueError):
        m.vertices[0, 0] = 5.0  # read-only
    with pytest.raises(AttributeError):
        m.name = "other"  # frozen


def test_bounds_and_vertex_normals():
    m = Mesh.from_arrays(TRI_V, [[0, 1, 2]])
    np.testing.assert_array_equal(m.bounds, [[0, 0, 0], [1, 1, 0]])
    np.testing.assert_allclose(m.vertex_normals("angle"), np.tile([0, 0, 1.0], (3, 1)))
    np.testing.assert_allclose(m.with_normals().normals, np.tile([0, 0, 1.0], (3, 1)))


@pytest.mark.parametrize("kwargs, match", [
    (dict(vertices=[[0, 0, np.nan], [1, 0, 0], [0, 1, 0]]), "vertices must be finite"),
    (dict(vertices=[[0, 0, np.inf], [1, 0, 0], [0, 1, 0]]), "vertices must be finite"),
    (dict(vertices=np.zeros((0, 3))), "vertices must not be empty"),
    (dict(vertices=[[0, 0], [1, 0], [0, 1]]), "vertices must have shape"),
    (dict(triangles=[[0, 1, 3]]), "triangles must index"),
    (dict(triangles=[[0, -1, 2]]), "triangles must index"),
    (dict(triangles=np.zeros((0, 3), int)), "triangles must not be empty"),
    (dict(triangles=[[0, 1, 2, 0]]), "triangles must have shape"),
    (dict(triangles=[[0.0, 1.0, 2.0]]), "triangles must hold integer"),
    (dict(normals=[[0, 0, 1]]), "normals must have shape"),
    (dict(normals=[[0, 0, np.nan]] * 3), "normals must be finite"),
    (dict(material="red"), "material"),
])
def test_malformed_input_raises_value_error_naming_the_parameter(kwargs, match):
    args = dict(vertices=TRI_V, triangles=[[0, 1, 2]]) | kwargs
    with pytest.raises(ValueError, match=match):
        Mesh.from_arrays(**args)


def test_transformed_moves_vertices_and_normals():
    m = uv_sphere(1.0, 8, 4)
    M = translate(1, 2, 3) @ rotate(90, 0, 1, 0) @ scale(2)
    t = m.transformed(M)
    np.testing.assert_allclose(t.vertices, 2 * m.vertices @ rotate(90, 0, 1, 0)[:3, :3].T
                               + [1, 2, 3], atol=1e-12)
    np.testing.assert_allclose(t.normals, m.normals @ rotate(90, 0, 1, 0)[:3, :3].T,
                               atol=1e-12)


def test_transformed_mirror_keeps_faces_outward():
    m = cube().transformed(scale(-1, 1, 1))
    centres = m.vertices[m.triangles].mean(axis=1)
    assert np.all(np.sum(m.face_normals() * centres, axis=1) > 0)
    np.testing.assert_allclose(m.face_normals(), m.normals[m.triangles[:, 0]], atol=1e-12)


def test_transformed_rejects_projective_matrices():
    M = np.eye(4)
    M[3, 2] = -1
    with pytest.raises(ValueError, match="affine"):
        cube().transformed(M)


@settings(max_examples=50, deadline=None)
@given(st.floats(-360, 360), arrays(np.float64, 3, elements=st.floats(-1, 1)),
       st.sampled_from(["uniform", "area", "angle"]))
def test_rotating_a_mesh_rotates_its_normals(angle, axis, weights):
    if np.linalg.norm(axis) < 1e-3:
        axis = np.array([0.0, 0.0, 1.0])
    m = torus(1.0, 0.4, 12, 8)
    R = rotate(angle, axis)
    rotated = m.transformed(R)
    expected = m.vertex_normals(weights) @ R[:3, :3].T
    np.testing.assert_allclose(rotated.vertex_normals(weights), expected, atol=1e-10)
    np.testing.assert_allclose(rotated.normals, m.normals @ R[:3, :3].T, atol=1e-12)


# ---------------------------------------------------------------------------
# Primitives: CCW outward, exact normals, closed where they should be.

CLOSED = {
    "uv_sphere": lambda: uv_sphere(1.5, 16, 8),
    "uv_sphere_z": lambda: uv_sphere(1.0, 5, 3, axis="z"),
    "icosphere": lambda: icosphere(2, 0.5),
    "cube": lambda: cube(2.0),
    "torus": lambda: torus(1.0, 0.3, 24, 12),
    "cylinder": lambda: cylinder(0.5, 2.0, 20, caps=True, stacks=3),
}
OPEN = {
    "plane": lambda: plane(2.0, 4),
    "plane_z": lambda: plane(1.0, 3, axis="z"),
    "tube": lambda: cylinder(1.0, 1.0, 12, caps=False),
}


@pytest.mark.parametrize("make", CLOSED.values(), ids=CLOSED.keys())
def test_closed_primitives_are_watertight_and_outward(make):
    m = make()
    tm = trimesh.Trimesh(m.vertices, m.triangles, process=True)  # merge duplicated corners
    assert tm.is_watertight and tm.is_winding_consistent
    assert tm.volume > 0  # positive signed volume: the faces wind CCW seen from outside


@pytest.mark.parametrize("make", {**CLOSED, **OPEN}.values(), ids={**CLOSED, **OPEN}.keys())
def test_winding_agrees_with_the_normals(make):
    m = make()
    assert np.all(np.isfinite(m.normals))
    np.testing.assert_allclose(np.linalg.norm(m.normals, axis=1), 1.0, atol=1e-12)
    corner_normals = m.normals[m.triangles].mean(axis=1)
    assert np.all(np.sum(m.face_normals() * corner_normals, axis=1) > 0)


@pytest.mark.parametrize("make", [CLOSED["uv_sphere"], CLOSED["uv_sphere_z"],
                                  CLOSED["icosphere"]])
def test_sphere_normals_are_exact_and_outward(make):
    m = make()
    r = np.linalg.norm(m.vertices, axis=1)
    np.testing.assert_allclose(r, r[0])
    np.testing.assert_allclose(m.normals, m.vertices / r[:, None], atol=1e-15)
    assert np.all(np.sum(m.normals * m.vertices, axis=1) > 0)
    centres = m.vertices[m.triangles].mean(axis=1)
    assert np.all(np.sum(m.face_normals() * centres, axis=1) > 0)


@pytest.mark.parametrize("m", [uv_sphere(1.0, 64, 32), icosphere(4)], ids=["uv", "ico"])
@pytest.mark.parametrize("weights", ["uniform", "area", "angle"])
def test_computed_sphere_normals_converge_to_the_exact_ones(m, weights):
    assert np.max(np.linalg.norm(m.vertex_normals(weights) - m.normals, axis=1)) < 0.02


def test_uv_sphere_counts_and_poles():
    m = uv_sphere(2.0, 10, 6)
    assert len(m.vertices) == 2 + 5 * 10 and len(m.triangles) == 2 * 10 * 5
    np.testing.assert_allclose(m.vertices[0], [0, 2, 0], atol=1e-15)  # y-up: north pole +y
    np.testing.assert_allclose(m.vertices[-1], [0, -2, 0], atol=1e-15)
    z = uv_sphere(2.0, 10, 6, axis="z")
    np.testing.assert_allclose(z.vertices[0], [0, 0, 2], atol=1e-15)  # GLUT: +z pole first


@pytest.mark.parametrize("target, stacks", [(10_000, 50), (100_000, 159), (1_000_000, 500)])
def test_uv_sphere_with_triangles(target, stacks):
    m = uv_sphere_with_triangles(target)
    assert len(m.triangles) == 4 * stacks * (stacks - 1)
    assert abs(len(m.triangles) - target) / target <= 0.02


def test_icosphere_counts_and_exact_radius():
    for k in range(4):
        m = icosphere(k, 3.0)
        assert len(m.vertices) == 10 * 4**k + 2 and len(m.triangles) == 20 * 4**k
        np.testing.assert_allclose(np.linalg.norm(m.vertices, axis=1), 3.0)


def test_cube_is_glut_cube():
    m = cube(3.0)
    assert len(m.vertices) == 24 and len(m.triangles) == 12
    np.testing.assert_allclose(m.bounds, [[-1.5] * 3, [1.5] * 3])
    np.testing.assert_allclose(m.face_normals(), m.normals[m.triangles[:, 0]])  # flat
    axes = {tuple(n) for n in m.normals.astype(int)}
    assert axes == {(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)}


def test_torus_normals_are_exact():
    m = torus(2.0, 0.5, 16, 8)  # default axis y: the ring lies in the xz plane
    radial = m.vertices * [1, 0, 1]
    centre = 2.0 * radial / np.linalg.norm(radial, axis=1, keepdims=True)
    np.testing.assert_allclose(np.linalg.norm(m.vertices - centre, axis=1), 0.5)
    np.testing.assert_allclose(m.normals, (m.vertices - centre) / 0.5, atol=1e-12)


def test_plane_faces_plus_y_by_default():
    m = plane(2.0, 3)
    assert len(m.vertices) == 16 and len(m.triangles) == 18
    np.testing.assert_allclose(m.face_normals(), np.tile([0, 1.0, 0], (18, 1)))
    np.testing.assert_allclose(m.bounds, [[-1, 0, -1], [1, 0, 1]])
    np.testing.assert_allclose(plane(axis="z").face_normals()[0], [0, 0, 1])


def test_cylinder_shape():
    m = cylinder(0.5, 3.0, 16, axis="y")
    np.testing.assert_allclose(m.bounds[:, 1], [-1.5, 1.5])
    side = np.abs(m.normals[:, 1]) < 0.5
    np.testing.assert_allclose(np.hypot(m.vertices[side, 0], m.vertices[side, 2]), 0.5)
    np.testing.assert_allclose(m.normals[side], m.vertices[side] * [2, 0, 2], atol=1e-12)


@pytest.mark.parametrize("call, match", [
    (lambda: uv_sphere(0), "radius"),
    (lambda: uv_sphere(1, 2, 4), "slices"),
    (lambda: uv_sphere(1, 8, 1), "stacks"),
    (lambda: uv_sphere(axis="w"), "axis"),
    (lambda: icosphere(-1), "subdivisions"),
    (lambda: cube(-1), "size"),
    (lambda: torus(1.0, 1.0), "minor must be < major"),
    (lambda: torus(1.0, 0.2, 2, 8), "rings"),
    (lambda: plane(1.0, 0), "divisions"),
    (lambda: cylinder(1.0, 0.0), "height"),
    (lambda: uv_sphere_with_triangles(3), "n_triangles"),
])
def test_primitive_arguments_are_validated(call, match):
    with pytest.raises(ValueError, match=match):
        call()


# ---------------------------------------------------------------------------
# Loading.

OBJ = """\
mtllib {mtl}
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
vn 0 0 1
vn 0.6 0 0.8
usemtl shiny
f 1//1 2//1 3//2
f 1//1 3//2 4//1
"""
MTL = """\
newmtl shiny
Ka 0.1 0.2 0.3
Kd 0.4 0.5 0.6
Ks 0.7 0.8 0.9
Ke 0.05 0.06 0.07
Ns {ns}
{alpha}
"""


def write_obj(tmp_path, ns="32", alpha="d 0.5"):
    (tmp_path / "m.mtl").write_text(MTL.format(ns=ns, alpha=alpha))
    path = tmp_path / "quad.obj"
    path.write_text(OBJ.format(mtl="m.mtl"))
    return path


def test_obj_mtl_round_trip(tmp_path):
    m = load(write_obj(tmp_path))
    assert m.name == "quad" and len(m.triangles) == 2
    # Positions and file normals survive (vertices split per position/normal pair, not merged).
    faces = m.vertices[m.triangles]
    np.testing.assert_allclose(faces, [[[0, 0, 0], [1, 0, 0], [1, 1, 0]],
                                       [[0, 0, 0], [1, 1, 0], [0, 1, 0]]])
    np.testing.assert_allclose(m.normals[m.triangles[0]], [[0, 0, 1], [0, 0, 1], [0.6, 0, 0.8]])
    mat = m.material
    np.testing.assert_allclose(mat.ambient, [0.1, 0.2, 0.3, 1])
    np.testing.assert_allclose(mat.diffuse, [0.4, 0.5, 0.6, 0.5])  # d → alpha
    np.testing.assert_allclose(mat.specular, [0.7, 0.8, 0.9, 1])
    np.testing.assert_allclose(mat.emission, [0.05, 0.06, 0.07, 1])
    assert mat.shininess == 32.0


@pytest.mark.parametrize("ns, alpha, shininess, a", [
    ("500", "Tr 0.25", 128.0, 0.75),   # Ns clamped to GL's 128; Tr = 1 − alpha
    ("0", "", 0.0, 1.0),
    ("96.078431", "d 1.0", 96.078431, 1.0),
])
def test_mtl_shininess_and_alpha(tmp_path, ns, alpha, shininess, a):
    mat = load(write_obj(tmp_path, ns, alpha)).material
    assert mat.shininess == pytest.approx(shininess)
    assert mat.diffuse[3] == pytest.approx(a)


def test_absent_mtl_keys_keep_gl_defaults(tmp_path):
    (tmp_path / "k.mtl").write_text("newmtl k\nKd 1 0 0\n")
    path = tmp_path / "k.obj"
    path.write_text("mtllib k.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl k\nf 1 2 3\n")
    mat = load(path).material
    default = Material()
    np.testing.assert_allclose(mat.diffuse, [1, 0, 0, 1])
    np.testing.assert_allclose(mat.ambient, default.ambient)
    np.testing.assert_allclose(mat.specular, default.specular)
    assert mat.shininess == default.shininess


def test_obj_without_normals_or_material(tmp_path):
    path = tmp_path / "bare.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    m = load(path)
    assert m.normals is None and m.material is None
    np.testing.assert_allclose(m.vertex_normals(), np.tile([0, 0, 1.0], (3, 1)))


def test_multi_material_obj_is_concatenated(tmp_path):
    (tmp_path / "two.mtl").write_text("newmtl a\nKd 1 0 0\nnewmtl b\nKd 0 0 1\n")
    path = tmp_path / "two.obj"
    path.write_text("mtllib two.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 -1\n"
                    "vn 0 -1 0\nusemtl a\nf 1//1 3//1 2//1\nusemtl b\nf 1//2 2//2 4//2\n")
    m = load(path)
    assert len(m.triangles) == 2
    # Both parts keep their file normals, which agree with their (outward) windings.
    np.testing.assert_allclose(m.normals[m.triangles[:, 0]], m.face_normals(), atol=1e-12)
    assert m.material is not None


def test_stl_and_ply_load(tmp_path):
    ico = icosphere(1)
    tm = trimesh.Trimesh(ico.vertices, ico.triangles, process=False)
    for ext in ("stl", "ply", "off"):
        path = tmp_path / f"ico.{ext}"
        tm.export(path)
        m = load(path)
        assert len(m.triangles) == 80
        tmm = trimesh.Trimesh(m.vertices, m.triangles)
        assert tmm.is_watertight and tmm.volume > 0


def test_load_from_trimesh_scene_applies_node_transforms():
    scene = trimesh.Scene()
    box = trimesh.creation.box()
    scene.add_geometry(box, transform=translate(5, 0, 0))
    scene.add_geometry(box, transform=translate(-5, 0, 0))
    m = Mesh.from_trimesh(scene)
    assert len(m.triangles) == 24
    np.testing.assert_allclose(m.bounds, [[-5.5, -0.5, -0.5], [5.5, 0.5, 0.5]])


def test_missing_file(tmp_path):
    with pytest.raises(FileNotFoundError, match="nope.obj"):
        load(tmp_path / "nope.obj")


@pytest.mark.parametrize("name, content", [
    ("garbage.obj", "this is not a mesh\n"),
    ("garbage.xyz", "x\n"),
    ("empty.stl", ""),
    ("points.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                   "property float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n"),
    ("nan.obj", "v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
    ("badindex.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"),
])
def test_unreadable_file_is_a_value_error_naming_the_path(tmp_path, name, content):
    path = tmp_path / name
    path.write_text(content)
    with pytest.raises(ValueError, match=name) as info:
        load(path)
    # No trimesh traceback: nothing chained is shown, and no frame is inside trimesh.
    err = info.value
    assert err.__cause__ is None and (err.__context__ is None or err.__suppress_context__)
    assert not any("trimesh" in str(entry.path) for entry in info.traceback)


def test_directory_is_not_a_mesh(tmp_path):
    with pytest.raises(ValueError, match="not a file"):
        load(tmp_path)


def test_uniform_scale_of_loaded_normals_is_undone(tmp_path):
    m = load(write_obj(tmp_path)).transformed(scale(3))
    np.testing.assert_allclose(np.linalg.norm(m.normals, axis=1), 1.0)
    assert math.isclose(m.bounds[1, 0], 3.0)
