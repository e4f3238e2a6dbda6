"""Real assets: multi-material parts, vertex colours (GL colour material), malformed files,
non-UTF-8 text, welding and crease normals."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from phong.assets import load, load_parts
from phong.cli import main
from phong.compose import Part, render_parts
from phong.lighting import Light, LightModel, Material
from phong.mesh import Mesh, MeshFileError, uv_sphere, weld
from phong.pipeline import Camera, Renderer

fit = Camera.fit

MTL = "newmtl red\nKd 1 0 0\nnewmtl green\nKd 0 1 0\nnewmtl blue\nKd 0 0 1\n"
# three unit squares side by side in x, one material each
OBJ = """mtllib three.mtl
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 2 0 0
v 2 1 0
v 3 0 0
v 3 1 0
usemtl red
f 1 2 3
f 1 3 4
usemtl green
f 2 5 6
f 2 6 3
usemtl blue
f 5 7 8
f 5 8 6
"""

NO_AMBIENT = LightModel(ambient=(0.0, 0.0, 0.0))
HEAD_ON = [Light.directional((0.0, 0.0, 1.0))]


@pytest.fixture
def three(tmp_path):
    (tmp_path / "three.mtl").write_text(MTL)
    p = tmp_path / "three.obj"
    p.write_text(OBJ)
    return p


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_every_usemtl_group_keeps_its_material(three, shading):
    parts = load_parts(three)
    assert sorted(tuple(p.material.diffuse[:3]) for p in parts) == [(0, 0, 1), (0, 1, 0), (1, 0, 0)]
    cam = fit(((0, 0, 0), (3, 1, 0)), width=96, height=32, elevation=0, ortho=True)
    frame = render_parts([Part(p) for p in parts], HEAD_ON, camera=cam, width=96, height=32,
                         shading=shading, light_model=NO_AMBIENT)
    row = frame.rgba8[16]
    xs = np.flatnonzero(frame.mask[16])
    third = (xs[-1] - xs[0] + 1) / 3
    # the left, middle and right thirds: pure red, green and blue (N·L = 1, no ambient)
    for k, rgb in enumerate(((255, 0, 0), (0, 255, 0), (0, 0, 255))):
        x0 = int(xs[0] + k * third + 2)
        np.testing.assert_array_equal(row[x0:x0 + int(third) - 4, :3],
                                      np.tile(rgb, (int(third) - 4, 1)), err_msg=shading)


def test_the_cli_renders_every_part_in_its_colour(three, tmp_path, capsys):
    out = tmp_path / "o.png"
    assert main(["render", str(three), "--size", "96x32", "--elevation", "0", "--ortho",
                 "--light", "directional:dir=0,0,1", "--global-ambient", "0,0,0", "-o", str(out)]) == 0
    from PIL import Image

    img = np.asarray(Image.open(out))
    colours = {tuple(c) for c in img[16, :, :3]}
    assert {(255, 0, 0), (0, 255, 0), (0, 0, 255)} <= colours


def test_options_override_only_the_fields_they_name(three, tmp_path):
    """Precedence: --shininess replaces that field of every part; Kd stays the file's."""
    from phong.cli import build_parser
    from phong.commands.render import build_scene

    args = build_parser().parse_args(["render", str(three), "--shininess", "7", "--specular", "1,1,1"])
    parts = build_scene(args).parts()
    assert {p.material.shininess for p in parts} == {7.0}
    assert all(tuple(p.material.specular[:3]) == (1, 1, 1) for p in parts)
    assert sorted(tuple(p.material.diffuse[:3]) for p in parts) == [(0, 0, 1), (0, 1, 0), (1, 0, 0)]
    args = build_parser().parse_args(["render", str(three), "--color", "1,1,0"])
    assert {tuple(p.material.diffuse[:3]) for p in build_scene(args).parts()} == {(1, 1, 0)}


def test_nearer_part_wins_and_a_tie_goes_to_the_earlier_part():
    sq = Mesh.from_arrays([(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)], [(0, 1, 2), (0, 2, 3)],
                          normals=[(0, 0, 1)] * 4)
    near = sq.transformed(np.diag([0.5, 0.5, 1, 1]) @ np.eye(4) + np.array(
        [[0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0.5], [0, 0, 0, 0]]))
    red = Material(diffuse=(1, 0, 0, 1), ambient=(0, 0, 0, 1))
    green = Material(diffuse=(0, 1, 0, 1), ambient=(0, 0, 0, 1))
    cam = fit(((-1, -1, 0), (1, 1, 0.5)), width=32, height=32, elevation=0, ortho=True)
    kw = dict(camera=cam, width=32, height=32, light_model=NO_AMBIENT)
    f = render_parts([Part(near, green), Part(sq, red)], HEAD_ON, **kw)
    edge = int(np.flatnonzero(f.mask[16])[0]) + 1  # inside the big square, outside the small one
    assert tuple(f.rgba8[16, 16, :3]) == (0, 255, 0) and tuple(f.rgba8[16, edge, :3]) == (255, 0, 0)
    f = render_parts([Part(sq, red), Part(near, green)], HEAD_ON, **kw)  # order does not matter
    assert tuple(f.rgba8[16, 16, :3]) == (0, 255, 0)
    f = render_parts([Part(sq, red), Part(sq, green)], HEAD_ON, **kw)  # equal depth: GL_LESS
    assert tuple(f.rgba8[16, 16, :3]) == (255, 0, 0)
    # the merged frame's fragments index the parts' triangles one after the other
    assert set(np.unique(f.triangle)) <= {-1, 0, 1} and f.mask.sum() > 0


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_constant_vertex_colours_equal_that_material(shading):
    """GL colour material (AMBIENT_AND_DIFFUSE): colour c everywhere ≡ ambient = diffuse = c."""
    base = uv_sphere(slices=24, stacks=12)
    c = (0.3, 0.6, 0.9, 1.0)
    coloured = Mesh(base.vertices, base.triangles, base.normals, None, "", np.tile(c, (len(base.vertices), 1)))
    mat = Material(specular=(0.5, 0.5, 0.5), shininess=20)
    cam = fit(base, width=48, height=48)
    lights = [Light.point((2, 2, 2)), Light.directional((-1, 0.5, 1), color=(0.3, 0.3, 0.5))]
    kw = dict(camera=cam, width=48, height=48, shading=shading)
    got = render_parts([Part(coloured, mat)], lights, **kw).rgba8.astype(int)
    want = Renderer(48, 48).render(base, lights, Material(ambient=c, diffuse=c, specular=(0.5, 0.5, 0.5),
                                                          shininess=20), camera=cam, shading=shading)
    assert np.abs(got - want.rgba8.astype(int)).max() <= 1


def test_vertex_colours_vary_over_the_mesh_and_interpolate(tmp_path):
    """A PLY triangle with red, green, blue corners: Gouraud near a corner is that colour;
    the centroid is the mean (N·L = 1, no ambient: colour = vertex colour)."""
    ply = tmp_path / "c.ply"
    ply.write_text("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                   "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
                   "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                   "0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 0 0 255\n3 0 1 2\n")
    (part,) = load_parts(ply)
    np.testing.assert_array_equal(part.colors[:, :3], np.eye(3))
    cam = fit(part, width=64, height=64, elevation=0, ortho=True)
    for shading in ("gouraud", "phong"):
        f = render_parts([part], HEAD_ON, camera=cam, width=64, height=64, shading=shading,
                         light_model=NO_AMBIENT)
        ys, xs = np.nonzero(f.mask)
        bottom_left = f.rgba8[ys.max(), xs.min(), :3]
        assert bottom_left[0] > 200 and bottom_left[1] < 40, shading
    f = render_parts([part], HEAD_ON, camera=cam, width=64, height=64, shading="flat",
                     light_model=NO_AMBIENT)
    assert set(map(tuple, f.rgba8[f.mask][:, :3])) == {(85, 85, 85)}  # mean colour (1/3 each)


def test_non_utf8_comment_loads(tmp_path):
    p = tmp_path / "latin1.obj"
    p.write_bytes(b"# caf\xe9 cr\xe8me\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    assert len(load(p).triangles) == 1


@pytest.mark.parametrize("content, line, words", [
    ("v 0 0 0\nv 0 1\nf 1 2 3\n", 2, "needs at least 3 numbers"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", 4, "vertex 9, but only 3 vertices"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", 4, "vertex 0"),
    ("v 0 0 0\nv 1 x 0\n", 2, "finite numbers"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\n\n# c\nf 1 2\n", 6, "at least 3 vertices"),
])
def test_malformed_obj_is_one_line_with_the_1_based_line(tmp_path, capsys, content, line, words):
    p = tmp_path / "bad.obj"
    p.write_text(content)
    with pytest.raises(MeshFileError, match=f"{p}:{line}: .*{words}"):
        load(p)
    assert main(["render", str(p), "-o", str(tmp_path / "o.png")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"bad.obj:{line}:" in err and "Traceback" not in err


def test_weld_merges_an_stl_and_crease_keeps_edges_sharp(tmp_path):
    trimesh.creation.box().export(tmp_path / "box.stl")
    trimesh.creation.icosphere(2).export(tmp_path / "ball.stl")
    box = load(tmp_path / "box.stl")
    assert len(box.vertices) == 36
    assert len(weld(box).vertices) == 8
    sharp = weld(box, crease=30)
    assert len(sharp.vertices) == 24 and len(sharp.triangles) == 12
    # each corner copy has its face's axis normal
    np.testing.assert_allclose(np.abs(sharp.normals).max(axis=1), 1.0)
    ball = load(tmp_path / "ball.stl")
    smooth = weld(ball, crease=40)
    assert len(smooth.vertices) == 162  # an icosphere's vertices: nothing split
    radial = smooth.vertices / np.linalg.norm(smooth.vertices, axis=1, keepdims=True)
    assert np.einsum("ij,ij->i", radial, smooth.normals).min() > 0.99
    # the CLI: --crease implies --weld
    assert load_parts(tmp_path / "ball.stl", crease=40)[0].vertices.shape == (162, 3)


def test_weld_is_smooth_under_phong_shading(tmp_path):
    trimesh.creation.icosphere(3).export(tmp_path / "ball.stl")
    faceted, smooth = load(tmp_path / "ball.stl"), load(tmp_path / "ball.stl", weld=True)
    cam = fit(faceted, width=64, height=64)

    def roughness(m):
        img = Renderer(64, 64).render(m, HEAD_ON, Material(), camera=cam).color[..., 0]
        inner = img[20:44, 20:44]
        return np.abs(np.diff(inner, 2, axis=1)).max()  # second differences: kinks at edges

    assert roughness(smooth) < 0.5 * roughness(faceted)


PLY_HEAD = ("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n")


@pytest.mark.parametrize("body, where", [
    ("0 0 0\n1 0\n0 1 0\n3 0 1 2\n", ":11: vertex 1 has 2 values"),
    ("0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", ":13: face 0 refers to vertex 7, but the file has 3 vertices"),
    ("0 0 0\n1 0 0\n0 one 0\n3 0 1 2\n", ":12: vertex 2: values must be numbers"),
    ("0 0 0\n1 0 0\n", ": the file ends before vertex 2"),
])
def test_malformed_ascii_ply_names_line_and_element(tmp_path, body, where):
    p = tmp_path / "bad.ply"
    p.write_text(PLY_HEAD + body)
    with pytest.raises(MeshFileError, match=f"{p}{where}"):
        load(p)


def test_truncated_binary_stl_names_the_triangle(tmp_path):
    trimesh.creation.box().export(tmp_path / "box.stl")
    data = (tmp_path / "box.stl").read_bytes()
    (tmp_path / "cut.stl").write_bytes(data[:84 + 50 * 5 + 20])
    with pytest.raises(MeshFileError, match="declares 12 triangles .*truncated at triangle 5"):
        load(tmp_path / "cut.stl")


def test_an_explicit_colour_replaces_vertex_colours(tmp_path):
    from phong.scene import MaterialSpec, Object, Scene

    ply = tmp_path / "c.ply"
    ply.write_text(PLY_HEAD.replace("property float z\n", "property float z\nproperty uchar red\n"
                                    "property uchar green\nproperty uchar blue\n")
                   + "0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 0 0 255\n3 0 1 2\n")
    assert Scene(objects=[Object(str(ply))]).parts()[0].mesh.colors is not None
    (part,) = Scene(objects=[Object(str(ply), material=MaterialSpec(color=(1, 1, 0)))]).parts()
    assert part.mesh.colors is None and tuple(part.material.diffuse[:3]) == (1, 1, 0)


def test_the_core_renderer_says_it_does_not_apply_vertex_colours():
    m = uv_sphere(slices=8, stacks=4)
    coloured = Mesh(m.vertices, m.triangles, m.normals, None, "", np.ones((len(m.vertices), 4)))
    with pytest.warns(UserWarning, match="vertex colours"):
        Renderer(8, 8).render(coloured)
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        render_parts([coloured], HEAD_ON, camera=fit(m), width=8, height=8)
