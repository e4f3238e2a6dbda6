"""phong.gl.shapes: freeglut 3.4's geometry, bit for bit.

The fingerprints below were captured from libglut 3.4.0 (Debian 12's libglut3.12)
drawing into Mesa: an LD_PRELOAD shim recorded every glDrawElements /
glDrawArrays call with the vertex and normal arrays it read. Each fingerprint
is the sha256 of, per draw call in order: the mode (int32), the vertex indices
(int32) and the (K, 6) float32 positions + normals they select. The other tests
re-derive freeglut's construction (docs/GL-SEMANTICS.md §7) from first principles.
"""

import hashlib
import math

import numpy as np
import pytest

from phong.gl import shapes as S

GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP = 1, 2, 3
GL_TRIANGLES, GL_TRIANGLE_STRIP = 4, 5

FREEGLUT = [
    ("glutSolidSphere", (1.0, 16, 12), "c4ee01c955ce07b6"),
    ("glutWireSphere", (0.7, 8, 5), "8dac34ef82282cf7"),
    ("glutSolidCone", (1.0, 2.0, 8, 3), "e6d8807709d36b18"),
    ("glutWireCone", (0.5, 1.3, 17, 1), "894148c1e46e1dfc"),
    ("glutSolidTorus", (0.25, 1.0, 8, 12), "40c4a9cf5fc6ec77"),
    ("glutWireTorus", (0.3, 0.7, 20, 30), "976c91e7753a7ec4"),
    ("glutSolidCube", (2.5,), "5b7b42b37da59c8a"),
    ("glutWireCube", (1.0,), "e1a92f593bcfb2dd"),
    ("glutSolidCylinder", (1.2, 0.7, 30, 10), "8ae5db0ad101d1cb"),
    ("glutSolidTeapot", (1.0,), "99882197b510ffd8"),
    ("glutSolidTeapot", (0.5,), "5bc905560f05c8ca"),
    ("glutWireTeapot", (1.7,), "64122318cb6ce0fd"),
    ("glutSolidDodecahedron", (), "64943e453bab1063"),
    ("glutSolidIcosahedron", (), "7ec24c3c0c2c69dd"),
    ("glutSolidOctahedron", (), "7b21311a24a35565"),
    ("glutSolidTetrahedron", (), "207807593954601d"),
    ("glutSolidRhombicDodecahedron", (), "b7f15e182a9b48e2"),
]

MAKERS = {
    "Sphere": S.sphere, "Cone": S.cone, "Torus": S.torus, "Cube": S.cube,
    "Cylinder": S.cylinder, "Teapot": S.teapot, "Dodecahedron": S.dodecahedron,
    "Icosahedron": S.icosahedron, "Octahedron": S.octahedron,
    "Tetrahedron": S.tetrahedron, "RhombicDodecahedron": S.rhombic_dodecahedron,
}


def make(name: str, args: tuple) -> S.Shape:
    wire = name.startswith("glutWire")
    return MAKERS[name.removeprefix("glutWire").removeprefix("glutSolid")](*args, wire=wire)


def fingerprint(shape: S.Shape) -> str:
    m = hashlib.sha256()
    for d in shape.draws:
        ids = d.vertex_ids()
        m.update(np.int32(d.mode).tobytes())
        m.update(ids.astype(np.int32).tobytes())
        m.update(np.concatenate([shape.vertices[ids], shape.normals[ids]], axis=1)
                 .astype(np.float32).tobytes())
    return m.hexdigest()[:16]


@pytest.mark.parametrize("name,args,expected", FREEGLUT,
                         ids=[f"{n}{a}" for n, a, _ in FREEGLUT])
def test_bit_identical_to_libglut(name, args, expected):
    assert fingerprint(make(name, args)) == expected


# --- counts -----------------------------------------------------------------------------

@pytest.mark.parametrize("slices,stacks", [(20, 16), (3, 2), (7, 9)])
def test_sphere_counts(slices, stacks):
    s = S.sphere(1.0, slices, stacks)
    assert s.vertices.shape == (slices * (stacks - 1) + 2, 3)
    assert len(s.draws) == stacks  # one strip per stack
    assert all(d.mode == GL_TRIANGLE_STRIP and len(d.indices) == 2 * (slices + 1)
               for d in s.draws)
    w = S.sphere(1.0, slices, stacks, wire=True)
    assert [d.mode for d in w.draws] == [GL_LINE_STRIP] * slices + [GL_LINE_LOOP] * (stacks - 1)


def test_cone_torus_cube_teapot_counts():
    c = S.cone(1.0, 2.0, 15, 4)
    assert len(c.vertices) == 15 * (4 + 2) + 1 and len(c.draws) == 4 + 1
    t = S.torus(0.25, 1.0, 8, 12)
    assert len(t.vertices) == 8 * 12 and len(t.draws) == 8
    assert all(len(d.indices) == 2 * (12 + 1) for d in t.draws)
    cube = S.cube(1.0)
    assert cube.vertices.shape == (24, 3)
    assert len(cube.draws) == 1 and cube.draws[0].mode == GL_TRIANGLES
    assert list(cube.draws[0].indices[:12]) == [0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7]
    tp = S.teapot(1.0)
    assert tp.vertices.shape == (32 * 8 * 8, 3)  # 10 input patches -> 32, 8x8 samples
    assert len(tp.draws[0].indices) == 32 * 7 * 7 * 2 * 3
    assert tp.texcoords.shape == (2048, 2)
    tw = S.teapot(1.0, wire=True)
    assert tw.vertices.shape == (32 * 10 * 10, 3)
    assert len(tw.draws) == 32 * 10 * 2 and all(d.mode == GL_LINE_STRIP for d in tw.draws)


def test_degenerate_arguments_draw_nothing():
    assert S.sphere(1.0, 0, 5).empty and S.sphere(1.0, 8, 1).empty
    assert S.cone(1.0, 1.0, 8, 0).empty
    assert S.torus(0.2, 1.0, 1, 8).empty
    # negative counts: libglut 3.4 ends the process (fghSphere's allocation fails and
    # fgError exits); phong draws nothing
    for shape in (S.sphere(1.0, -3, 5), S.sphere(1.0, 5, -2), S.cone(1.0, 1.0, -4, 2),
                  S.cylinder(1.0, 1.0, 6, -1), S.torus(0.2, 1.0, 6, -8),
                  S.sphere(1.0, -3, 5, wire=True), S.torus(0.2, 1.0, -6, 8, wire=True)):
        assert shape.empty


# --- construction (docs/GL-SEMANTICS.md §7) ------------------------------------------------------

def test_sphere_construction():
    r = 1.5
    s = S.sphere(r, 4, 2)
    # pole, one ring (at the equator), pole; slices go clockwise seen from +z
    assert s.vertices[0].tolist() == [0, 0, r] and s.vertices[-1].tolist() == [0, 0, -r]
    ring = s.vertices[1:5]
    np.testing.assert_allclose(ring[:, :2], [[r, 0], [0, -r], [-r, 0], [0, r]], atol=1e-6)
    # normal = position / radius, exactly as freeglut builds them (x*radius in float)
    s = S.sphere(r, 12, 9)
    np.testing.assert_array_equal(s.vertices, s.normals * np.float32(r))
    np.testing.assert_allclose(np.linalg.norm(s.normals, axis=1), 1.0, atol=1e-6)
    # stacks run from +z to -z
    z = s.vertices[1::12, 2]
    assert np.all(np.diff(z) < 0)
    np.testing.assert_allclose(s.vertices[1, 2], r * math.cos(math.pi / 9), rtol=1e-6)


def test_cone_construction():
    base, height = 0.8, 2.0
    c = S.cone(base, height, 10, 3)
    bottom = c.normals[:11]
    assert np.all(bottom == [0, 0, -1]) and np.all(c.vertices[:11, 2] == 0)
    side_n = c.normals[11:]
    np.testing.assert_allclose(np.linalg.norm(side_n, axis=1), 1.0, atol=1e-6)
    np.testing.assert_allclose(side_n[:, 2], base / math.hypot(base, height), rtol=1e-6)
    # apex ring at z = height with (nearly) zero radius
    top = c.vertices[-10:]
    np.testing.assert_allclose(top[:, 2], height, rtol=1e-6)
    assert np.abs(top[:, :2]).max() < 1e-6


def test_torus_construction():
    inner, outer = 0.3, 1.0
    t = S.torus(inner, outer, 12, 16)
    rho = np.hypot(t.vertices[:, 0], t.vertices[:, 1])
    assert rho.min() >= outer - inner - 1e-6 and rho.max() <= outer + inner + 1e-6
    assert np.abs(t.vertices[:, 2]).max() <= inner + 1e-6
    # the normal points from the tube's centre line to the vertex
    centre = t.vertices.copy()
    centre[:, :2] *= (outer / rho)[:, None]
    centre[:, 2] = 0
    np.testing.assert_allclose((t.vertices - centre) / inner, t.normals, atol=1e-5)


def test_cube_size_and_normals():
    c = S.cube(2.0)
    assert np.abs(c.vertices).max() == 1.0
    for f in range(6):
        n = c.normals[4 * f]
        assert np.all(c.normals[4 * f: 4 * f + 4] == n)
        # the face's four vertices lie on the plane n . v = 1
        np.testing.assert_allclose(c.vertices[4 * f: 4 * f + 4] @ n, 1.0)


def _face_normals(shape, tris):
    v = shape.vertices.astype(np.float64)
    return np.cross(v[tris[:, 1]] - v[tris[:, 0]], v[tris[:, 2]] - v[tris[:, 0]])


@pytest.mark.parametrize("shape", [
    S.sphere(1.0, 20, 16), S.sphere(2.0, 5, 3), S.cone(1.0, 2.0, 12, 4),
    S.torus(0.275, 0.85, 15, 15), S.cube(1.0), S.cylinder(1.0, 2.0, 9, 2),
    S.dodecahedron(), S.icosahedron(), S.octahedron(), S.tetrahedron(),
    S.rhombic_dodecahedron(),
], ids=["sphere", "sphere-coarse", "cone", "torus", "cube", "cylinder", "dodeca", "icosa",
        "octa", "tetra", "rhombic"])
def test_counter_clockwise_from_outside(shape):
    tris = S.triangles(shape, drop_degenerate=True)
    fn = _face_normals(shape, tris)
    big = np.linalg.norm(fn, axis=1) > 1e-9
    vn = shape.normals[tris].sum(axis=1)
    assert np.all(np.einsum("ij,ij->i", fn[big], vn[big]) > 0)


def test_teapot_orientation_winding_and_normals():
    t = S.teapot(1.0)
    v, n = t.vertices, t.normals
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-5)
    # centred on z = 1.575 before the rotation, scaled by size/2: y in [-0.7875, 0.7875]
    np.testing.assert_allclose([v[:, 1].min(), v[:, 1].max()], [-0.7875, 0.7875], atol=1e-6)
    # spout toward +x reaches farther than the handle toward -x; the lid knob on +y
    assert v[:, 0].max() > 1.7 and -1.55 < v[:, 0].min() < -1.45
    top = v[np.argmax(v[:, 1])]
    assert abs(top[0]) < 1e-3 and abs(top[2]) < 1e-3
    # triangles wind clockwise seen from outside (freeglut does not call glFrontFace)
    tris = S.triangles(t, drop_degenerate=True)
    fn = _face_normals(t, tris)
    big = np.linalg.norm(fn, axis=1) > 1e-7
    agree = np.einsum("ij,ij->i", fn[big], n[tris[big]].sum(axis=1))
    assert (agree < 0).mean() > 0.99
    # normals point outward: 64-vertex patches in freeglut's order -- rim 0-3, body 4-11,
    # lid 12-19, bottom 20-23, handle 24-27, spout 28-31
    body = slice(4 * 64, 12 * 64)
    radial = v[body] * np.array([1, 0, 1])
    assert np.all(np.einsum("ij,ij->i", radial, n[body]) > 0)
    assert (n[16 * 64: 20 * 64, 1] > 0).mean() > 0.85  # the lid's dome: up
    assert np.all(n[20 * 64: 24 * 64, 1] <= 0)  # bottom: down


def test_teapot_normals_come_from_the_first_size():
    """freeglut caches the teapot's normals from its first call (checked against libglut)."""
    a, b = S.teapot(1.0), S.teapot(1.3)
    assert (a.normals != b.normals).any()  # float rounding differs with the scale
    c = S.teapot(1.3, normal_size=1.0)
    np.testing.assert_array_equal(c.normals, a.normals)
    np.testing.assert_array_equal(c.vertices, b.vertices)


def test_triangles_follow_strip_winding():
    shape = S.Shape(np.zeros((5, 3), np.float32), np.zeros((5, 3), np.float32),
                    (S.Draw(GL_TRIANGLE_STRIP, np.arange(5, dtype=np.uint16)),))
    assert S.triangles(shape).tolist() == [[0, 1, 2], [2, 1, 3], [2, 3, 4]]
    wire = S.cube(1.0, wire=True)
    assert len(S.lines(wire)) == 24  # 6 faces x 4 edges, as line loops


@pytest.mark.parametrize("args,expected", [
    ((2, (0.3, -0.1, 0.7), 1.3, False), "9fb6b1b91f0200a5"),
    ((3, (0.1, 0.2, 0.3), 0.9, False), "70caadca4bb8586b"),
    ((1, (0.0, 0.0, 0.0), 1.0, True), "31f0c8f59fc663eb"),
])
def test_sierpinski_sponge_bit_identical_to_libglut(args, expected):
    shape = S.sierpinski_sponge(*args)
    assert fingerprint(shape) == expected
    levels = args[0]
    assert len(shape.vertices) == 4 ** levels * 12
    # level 0 is glutSolidTetrahedron
    assert fingerprint(S.sierpinski_sponge(0)) == fingerprint(S.tetrahedron())
