"""The core renderer's diffuse textures (phong.Texture, Mesh.uv / Mesh.texture): hand-computed
texels under GL_MODULATE and the colour sum in flat, Gouraud and Phong shading, separate
specular keeping highlights white, OBJ+MTL+PNG and glTF baseColorTexture fixtures, the
scene file and the CLI, and the errors. (Images equal to Mesa's: tests/conformance/
test_core_texture.py.)"""

from __future__ import annotations

import base64
import dataclasses
import io
import json

import numpy as np
import pytest
from PIL import Image

import phong
from phong import assets
from phong.cli import main
from phong.lighting import Light, LightModel, Material
from phong.mesh import Mesh, MeshFileError
from phong.pipeline.renderer import frame_fragments, shade_fragments
from phong.texture import Texture

# A 4×2 image (row 0 = top), each texel its own colour
IMG = np.array([[[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255], [255, 255, 0, 255]],
                [[0, 255, 255, 255], [255, 0, 255, 255], [128, 64, 32, 255], [10, 20, 30, 200]]],
               np.uint8)
QUAD_V = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], float)
QUAD_T = np.array([[0, 1, 2], [0, 2, 3]])
QUAD_UV = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)
ORTHO = phong.Camera(view=np.eye(4) @ phong.transforms.translate((0, 0, -2)),
                     projection=phong.transforms.ortho(-1, 1, -1, 1, 0.5, 5))
EMIT = Material(ambient=(0, 0, 0, 1), diffuse=(0, 0, 0, 1), specular=(0, 0, 0, 1),
                emission=(0.5, 0.75, 1.0, 1.0))
N = 16  # image size: 4 pixels per texel across, 8 down


def _quad(texture=None, uv=QUAD_UV):
    return Mesh(QUAD_V, QUAD_T, np.tile([0.0, 0.0, 1.0], (4, 1)), uv=uv, texture=texture)


def _u8(x):
    """GL's RGBA8 storage of a [0, 1] float32 value (llvmpipe: rint(float32(c)·255))."""
    return np.rint(np.float32(x) * np.float32(255.0)).astype(np.int64)


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_nearest_texels_by_hand(shading):
    """An emissive quad filling the window, a NEAREST texture: each pixel is
    u8(float32(e · t/255)) for the texel under its centre (t = 0 the image's bottom row)."""
    tex = Texture(IMG, mag_filter="nearest", min_filter="nearest")
    f = phong.render(_quad(tex), [], EMIT, camera=ORTHO, shading=shading, width=N, height=N)
    got = f.rgba8.astype(np.int64)
    e = np.float32([0.5, 0.75, 1.0, 1.0])
    for y in range(N):  # image row y: t = 1 − (y + ½)/N, image rows from the top
        for x in range(N):
            texel = IMG[(y * 2) // N, (x * 4) // N].astype(np.float32) * np.float32(1 / 255)
            want = _u8(np.clip(e * texel, 0, 1))
            assert got[y, x].tolist() == want.tolist(), (x, y)


def test_linear_filter_by_hand():
    """GL_LINEAR in llvmpipe's 8.8 fixed point at one pixel centre, computed by hand."""
    tex = Texture(IMG, mag_filter="linear", min_filter="linear", wrap_s="clamp_to_edge",
                  wrap_t="clamp_to_edge")
    f = phong.render(_quad(tex), [], dataclasses.replace(EMIT, emission=(1, 1, 1, 1)),
                     camera=ORTHO, width=N, height=N)
    x, y = 5, 9  # image pixel; GL row 16 − 1 − 9 = 6
    s, t = np.float32((x + 0.5) / N), np.float32((N - 1 - y + 0.5) / N)
    u = int(np.rint(s * np.float32(4 * 256))) - 128
    v = int(np.rint(t * np.float32(2 * 256))) - 128
    i0, j0, fu, fv = u >> 8, v >> 8, u & 255, v & 255
    gl = IMG[::-1].astype(np.int64)  # row 0 = t = 0

    def at(i, j):
        return gl[min(max(j, 0), 1), min(max(i, 0), 3)]

    def lerp(w, a, b):
        return a + ((w * (b - a) + 128) >> 8)

    texel = lerp(fv, lerp(fu, at(i0, j0), at(i0 + 1, j0)), lerp(fu, at(i0, j0 + 1), at(i0 + 1, j0 + 1)))
    want = _u8(np.clip(np.float32(1.0) * (texel.astype(np.float32) * np.float32(1 / 255)), 0, 1))
    assert f.rgba8[y, x].tolist() == want.tolist()


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_modulate_then_colour_sum(shading):
    """Lit (a light with a highlight), separate specular: every pixel is
    clamp(clamp(primary · texel) + secondary) of the untextured render's own primary and
    secondary colours at that fragment (the same Shading, by the same code path)."""
    mesh = phong.mesh.plane(2.0, 6, axis="z")
    img = np.random.default_rng(3).integers(0, 256, (8, 8, 4), dtype=np.uint8)
    tex = Texture(img, mag_filter="nearest", min_filter="nearest")
    mesh = dataclasses.replace(mesh, uv=mesh.uv * 2.0, texture=tex)
    kw = dict(camera=phong.Camera.look_at(eye=(0.3, -0.4, 2.2)), shading=shading,
              light_model=LightModel(separate_specular=True), width=48, height=48,
              lights=[Light.point((0.4, 0.3, 1.2))],
              material=Material(specular=(1, 1, 1, 1), shininess=16.0))
    f = phong.render(mesh, **kw)
    got = f.rgba8
    plain = phong.render(mesh, texture=False, **kw)
    ys, xs = np.nonzero(plain.mask)
    frags = frame_fragments(plain, np.stack([xs, ys], 1))
    sh = shade_fragments(plain, frags)
    # the texel by hand: NEAREST at (s, t) = Σ b·uv (perspective-correct weights), away
    # from texel edges (where float32 rounding may pick the neighbour)
    uv = np.einsum("fk,fkc->fc", frags.bary.astype(np.float64), mesh.uv[mesh.triangles[frags.tri]])
    st = uv * 8.0
    keep = np.all(np.abs(st - np.rint(st)) > 1e-3, axis=1)
    gl = img[::-1].astype(np.float32) * np.float32(1 / 255)
    texel = gl[np.floor(st[:, 1]).astype(int) % 8, np.floor(st[:, 0]).astype(int) % 8]
    prim = sh.primary if shading != "flat" else sh.primary
    want = _u8(np.clip(np.clip(prim.astype(np.float32) * texel, 0, 1) + sh.secondary, 0, 1))
    assert keep.sum() > 1000
    np.testing.assert_array_equal(got[ys, xs][keep], want[keep])


def test_separate_specular_keeps_the_highlight_white():
    """A dark red texture: with GL_SEPARATE_SPECULAR_COLOR the highlight is white (the
    specular added after texturing); with one colour it is tinted red."""
    mesh = phong.mesh.plane(2.0, 24, axis="z")
    tex = Texture(np.full((2, 2, 3), [120, 10, 10], np.uint8))
    mesh = dataclasses.replace(mesh, texture=tex)
    kw = dict(camera=phong.Camera.look_at(eye=(0, 0, 2.5)), lights=[Light.point((0, 0, 1.5))],
              material=Material(specular=(1, 1, 1, 1), shininess=40.0), width=48, height=48)
    sep = phong.render(mesh, light_model=LightModel(separate_specular=True), **kw).rgba8
    one = phong.render(mesh, light_model=LightModel(separate_specular=False), **kw).rgba8
    assert sep[24, 24, :3].min() >= 250  # white at the centre
    assert one[24, 24, 1] < 60 and one[24, 24, 0] > one[24, 24, 1] + 40  # red there


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_untextured_paths_unchanged(shading):
    """texture=False renders a textured mesh exactly as the mesh without a texture, and a
    mesh without one draws as before (the texture stage is not run)."""
    mesh = phong.mesh.plane(2.0, 4, axis="z")
    tex = Texture(IMG)
    kw = dict(camera=phong.Camera.look_at(eye=(0.2, 0.3, 2.0)), shading=shading, width=40,
              height=40)
    a = phong.render(dataclasses.replace(mesh, texture=tex), texture=False, **kw).rgba8
    b = phong.render(mesh, **kw).rgba8
    np.testing.assert_array_equal(a, b)
    c = phong.render(mesh, texture=tex, **kw)
    assert c.info["texture"] is tex and not np.array_equal(c.rgba8, b)


def test_texture_replaces_the_mesh_one():
    mesh = _quad(Texture(IMG, mag_filter="nearest"))
    other = Texture(IMG[::-1].copy(), mag_filter="nearest")
    a = phong.render(mesh, [], EMIT, camera=ORTHO, width=N, height=N, texture=other).rgba8
    b = phong.render(dataclasses.replace(mesh, texture=other), [], EMIT, camera=ORTHO, width=N,
                     height=N).rgba8
    np.testing.assert_array_equal(a, b)


def test_clipped_triangles_are_textured():
    """A floor crossing the near plane: clipped triangles (the entry's weight map) sample
    as the unclipped ones would (the image has no holes and no untextured pixels)."""
    mesh = phong.mesh.plane(20.0, 2)
    tex = Texture(np.full((1, 1, 3), 128, np.uint8), mag_filter="nearest", min_filter="nearest")
    kw = dict(camera=phong.Camera.look_at(eye=(0, 0.5, 0), target=(0, 0, -3), near=0.5),
              width=32, height=32, material=dataclasses.replace(EMIT, emission=(1, 1, 1, 1)),
              lights=[])
    f = phong.render(dataclasses.replace(mesh, texture=tex), **kw)
    assert f.mask.sum() > 300
    assert set(map(tuple, f.rgba8[f.mask][:, :3].tolist())) == {(128, 128, 128)}


# --- errors -----------------------------------------------------------------------


def test_errors_name_the_parameter(tmp_path):
    with pytest.raises(ValueError, match="image must be an image array"):
        Texture(np.zeros((4, 4, 5), np.uint8))
    with pytest.raises(ValueError, match="image must be an image array"):
        Texture(np.zeros((0, 4, 3), np.uint8))
    with pytest.raises(ValueError, match=r"image as floats must hold finite values in \[0, 1\]"):
        Texture(np.full((2, 2, 3), 2.0))
    with pytest.raises(ValueError, match="wrap_s must be one of"):
        Texture(IMG, wrap_s="wrap")
    with pytest.raises(ValueError, match="min_filter must be one of"):
        Texture(IMG, min_filter="cubic")
    with pytest.raises(ValueError, match="uv must be given"):
        Mesh(QUAD_V, QUAD_T, texture=Texture(IMG))
    with pytest.raises(ValueError, match=r"uv must have shape \(4, 2\)"):
        Mesh(QUAD_V, QUAD_T, uv=np.zeros((3, 2)))
    with pytest.raises(ValueError, match="texture needs texture coordinates"):
        phong.render(Mesh(QUAD_V, QUAD_T), texture=Texture(IMG), width=8, height=8)
    with pytest.raises(ValueError, match="texture must be a phong.Texture"):
        phong.render(_quad(), texture=IMG, width=8, height=8)
    with pytest.raises(ValueError, match="texture path .*nope.png.* does not exist"):
        Texture.open(tmp_path / "nope.png")


# --- OBJ + MTL + PNG ----------------------------------------------------------------


def _write_obj(tmp_path, image_name="tex.png", write_image=True):
    if write_image:
        Image.fromarray(IMG).save(tmp_path / "tex.png")
    (tmp_path / "quad.mtl").write_text(
        f"newmtl skin\nKa 0 0 0\nKd 0 0 0\nKs 0 0 0\nKe 1 1 1\nmap_Kd {image_name}\n"
        "newmtl plain\nKd 0.2 0.3 0.9\n")
    (tmp_path / "quad.obj").write_text(
        "mtllib quad.mtl\n"
        "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
        "v 2 -1 0\nv 3 -1 0\nv 3 1 0\n"
        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
        "usemtl skin\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n"
        "usemtl plain\nf 5//1 6//1 7//1\n")
    return tmp_path / "quad.obj"


def test_obj_mtl_map_kd(tmp_path):
    path = _write_obj(tmp_path)
    parts = assets.load_parts(path)
    skin = next(p for p in parts if p.texture is not None)
    assert skin.uv is not None and skin.texture.origin == "bottom"
    np.testing.assert_array_equal(skin.texture.image, IMG)
    assert all(p.texture is None for p in parts if p is not skin)
    # drawn, the quad shows the PNG the right way up: the image's top-left texel at the
    # frame's top-left pixel (OBJ's vt: t = 0 at the image's bottom row)
    skin = dataclasses.replace(skin, texture=dataclasses.replace(
        skin.texture, mag_filter="nearest", min_filter="nearest"))
    f = phong.render(skin, [], camera=ORTHO, width=N, height=N)
    assert f.rgba8[0, 0].tolist() == IMG[0, 0].tolist()
    assert f.rgba8[N - 1, N - 1, :3].tolist() == IMG[1, 3, :3].tolist()
    same = phong.render(_quad(Texture(IMG, mag_filter="nearest", min_filter="nearest")), [],
                        skin.material, camera=ORTHO, width=N, height=N)
    np.testing.assert_array_equal(f.rgba8, same.rgba8)
    assert all(p.texture is None for p in assets.load_parts(path, textures=False))


def test_obj_missing_texture_is_an_error(tmp_path):
    path = _write_obj(tmp_path, image_name="missing.png", write_image=False)
    with pytest.raises(MeshFileError, match=r"quad.mtl:6: map_Kd texture 'missing.png' not found"):
        assets.load_parts(path)
    assert len(assets.load_parts(path, textures=False)) == 2


def test_cli_obj_texture_and_no_texture(tmp_path, capsys):
    path = _write_obj(tmp_path)
    outs = {}
    for name, extra in (("tex", []), ("off", ["--no-texture"])):
        out = tmp_path / f"{name}.png"
        assert main(["render", str(path), "--size", "48x48", "-o", str(out), *extra]) == 0
        outs[name] = np.asarray(Image.open(out))
    assert not np.array_equal(outs["tex"], outs["off"])
    img = tmp_path / "other.png"
    Image.fromarray(np.full((2, 2, 3), [0, 200, 0], np.uint8)).save(img)
    out = tmp_path / "plane.png"
    assert main(["render", "plane", "--texture", str(img), "--size", "32x32", "-o", str(out)]) == 0
    px = np.asarray(Image.open(out))[16, 16]
    assert px[1] > 0 and px[0] == 0 and px[2] == 0  # green-only texture: red and blue gone
    assert main(["render", "sphere", "--texture", str(img), "-o", str(tmp_path / "s.png")]) != 0
    assert "no texture coordinates" in capsys.readouterr().err
    assert main(["render", "plane", "--texture", str(tmp_path / "none.png"), "-o",
                 str(tmp_path / "s.png")]) != 0
    assert "--texture must be an image file" in capsys.readouterr().err


def test_scene_file_texture(tmp_path):
    from phong.scene import Scene, SceneError

    img = tmp_path / "g.png"
    Image.fromarray(np.full((2, 2, 3), [0, 200, 0], np.uint8)).save(img)
    path = _write_obj(tmp_path)
    (tmp_path / "s.toml").write_text(
        'size = [32, 32]\n[[objects]]\nmesh = "plane"\ntexture = "g.png"\n'
        f'[[objects]]\nmesh = "{path.name}"\ntranslate = [0, 2, 0]\n')
    scene = Scene.load(tmp_path / "s.toml")
    parts = scene.parts()
    assert parts[0].mesh.texture is not None and parts[0].mesh.texture.name == "g.png"
    assert any(p.mesh.texture is not None for p in parts[1:])
    frame = scene.render()
    scene.textures = False
    assert all(p.mesh.texture is None for p in scene.parts())
    assert not np.array_equal(frame.rgba8, scene.render().rgba8)
    again = Scene.load(scene.save(tmp_path / "copy.toml"))
    assert again.textures is False and again.objects[0].texture == "g.png"
    bad = tmp_path / "bad.toml"
    bad.write_text('[[objects]]\nmesh = "sphere"\ntexture = "g.png"\n')
    with pytest.raises(SceneError, match=r"objects\[0\].texture: mesh 'sphere' has no texture "
                                         "coordinates"):
        Scene.load(bad).parts()
    bad.write_text('[[objects]]\nmesh = "plane"\ntexture = "nope.png"\n')
    with pytest.raises(SceneError, match=r"objects\[0\].texture: texture image .* not found"):
        Scene.load(bad).parts()


# --- glTF baseColorTexture ---------------------------------------------------------


def _png_uri(img):
    buf = io.BytesIO()
    Image.fromarray(img).save(buf, format="PNG")
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode()


def _gltf(tmp_path, tex_coord=1, sampler=None, image=None, attributes=None, factor=(1, 1, 1, 1)):
    v = QUAD_V.astype(np.float32)
    idx = np.array([0, 1, 2, 0, 2, 3], np.uint16)
    uv0 = np.zeros((4, 2), np.float32)
    uv1 = np.array([[0, 1], [1, 1], [1, 0], [0, 0]], np.float32)  # glTF: v = 0 at the top
    blobs = [v.tobytes(), idx.tobytes() + b"\0\0", uv0.tobytes(), uv1.tobytes()]
    offsets = np.cumsum([0] + [len(b) for b in blobs])
    data = b"".join(blobs)
    doc = {
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": len(data), "uri": "data:application/octet-stream;base64,"
                     + base64.b64encode(data).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": int(o), "byteLength": len(b)}
                        for o, b in zip(offsets[:-1], blobs, strict=True)],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
                      {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"},
                      {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
                      {"bufferView": 3, "componentType": 5126, "count": 4, "type": "VEC2"}],
        "images": [image if image is not None else {"uri": _png_uri(IMG)}],
        "samplers": [sampler if sampler is not None else
                     {"magFilter": 9728, "minFilter": 9728, "wrapS": 33071, "wrapT": 33648}],
        "textures": [{"source": 0, "sampler": 0}],
        "materials": [{"pbrMetallicRoughness": {
            "baseColorFactor": list(factor), "metallicFactor": 0.0,
            "baseColorTexture": {"index": 0, "texCoord": tex_coord}}}],
        "meshes": [{"primitives": [{"attributes": attributes if attributes is not None else
                                    {"POSITION": 0, "TEXCOORD_0": 2, "TEXCOORD_1": 3},
                                    "indices": 1, "material": 0}]}],
        "nodes": [{"mesh": 0}],
        "scenes": [{"nodes": [0]}],
    }
    p = tmp_path / "quad.gltf"
    p.write_text(json.dumps(doc))
    return p


def test_gltf_base_color_texture(tmp_path):
    (part,) = assets.load_parts(_gltf(tmp_path))
    tex = part.texture
    assert (tex.wrap_s, tex.wrap_t, tex.mag_filter, tex.min_filter, tex.origin) == (
        "clamp_to_edge", "mirrored_repeat", "nearest", "nearest", "top")
    np.testing.assert_array_equal(part.uv, [[0, 1], [1, 1], [1, 0], [0, 0]])  # TEXCOORD_1
    np.testing.assert_array_equal(tex.image, IMG)
    # the image the right way up: glTF's v = 0 is the image's top row
    f = phong.render(part, [], EMIT, camera=ORTHO, width=N, height=N)
    e = np.float32([0.5, 0.75, 1.0, 1.0])
    for (y, x), (r, c) in {(0, 0): (0, 0), (N - 1, N - 1): (1, 3), (0, N - 1): (0, 3)}.items():
        want = _u8(np.clip(e * IMG[r, c].astype(np.float32) * np.float32(1 / 255), 0, 1))
        assert f.rgba8[y, x].tolist() == want.tolist()
    # baseColorFactor is the material's diffuse (lit, then modulated by the texel)
    (part2,) = assets.load_parts(_gltf(tmp_path, factor=(0.5, 0.25, 1.0, 1.0)))
    assert tuple(part2.material.diffuse[:3]) == (0.5, 0.25, 1.0)
    assert assets.load_parts(_gltf(tmp_path), textures=False)[0].texture is None


def test_gltf_texture_defaults_and_errors(tmp_path):
    (part,) = assets.load_parts(_gltf(tmp_path, tex_coord=0, sampler={}))
    assert (part.texture.wrap_s, part.texture.min_filter) == ("repeat", "linear_mipmap_linear")
    np.testing.assert_array_equal(part.uv, np.zeros((4, 2)))
    with pytest.raises(MeshFileError, match="TEXCOORD_1 is required: materials.0..pbrMetallic"
                                            "Roughness.baseColorTexture reads texCoord 1"):
        assets.load_parts(_gltf(tmp_path, attributes={"POSITION": 0}))
    with pytest.raises(MeshFileError, match=r"images\[0\].uri: texture image 'gone.png' not found"):
        assets.load_parts(_gltf(tmp_path, image={"uri": "gone.png"}))
    assets.load_parts(_gltf(tmp_path, image={"uri": "gone.png"}), textures=False)
    with pytest.raises(MeshFileError, match=r"samplers\[0\]: wrap_s 1234 is not a glTF value"):
        assets.load_parts(_gltf(tmp_path, sampler={"wrapS": 1234}))
    Image.fromarray(IMG).save(tmp_path / "side.png")
    (part,) = assets.load_parts(_gltf(tmp_path, image={"uri": "side.png"}))
    np.testing.assert_array_equal(part.texture.image, IMG)


def test_weld_keeps_texture_seams():
    """Two quads sharing an edge's positions with different uv: welding keeps them apart."""
    v = np.concatenate([QUAD_V, QUAD_V + [2, 0, 0]])
    t = np.concatenate([QUAD_T, QUAD_T + 4])
    uv = np.concatenate([QUAD_UV, QUAD_UV])
    m = phong.mesh.weld(Mesh(v, t, uv=uv))
    assert len(m.vertices) == 8 and m.uv is not None  # (1,±1) and (-1+2, ±1) differ in uv
    m2 = phong.mesh.weld(Mesh(v, t))
    assert len(m2.vertices) == 6


@pytest.mark.parametrize("wrap_s", ["repeat", "clamp", "clamp_to_border", "mirrored_repeat",
                                    "clamp_to_edge"])
@pytest.mark.parametrize("wrap_t", ["repeat", "clamp", "clamp_to_border", "mirrored_repeat",
                                    "clamp_to_edge"])
def test_four_channel_sampler_is_the_fragment_stages(wrap_s, wrap_t):
    """pipeline.texturing samples four channels at once (coordinates and wraps computed once):
    equal, channel for channel, to the ordered path's fragment._texel, for every wrap pair,
    NEAREST and LINEAR, on a level and between two levels, at random coordinates and at
    texel edges and centres (s·w on quarter-texel steps), inside and far outside [0, 1]."""
    from phong.pipeline import texturing as tx
    from phong.pipeline.fragment import Texture2D

    rng = np.random.default_rng(5)
    img = rng.integers(0, 256, (6, 10, 4), dtype=np.uint8)
    levels = tx.mipmaps(img)
    stage = Texture2D(img, wrap_s=wrap_s, wrap_t=wrap_t, border=(0.1, 0.7, 0.3, 0.9),
                      levels=levels, min_filter="linear_mipmap_linear")
    tex, tlev, tops, tenv = tx.packed(stage)
    st = np.concatenate([rng.uniform(-3, 4, (4000, 2)),
                         np.stack(np.meshgrid(np.arange(-48, 88) / 40, np.arange(-28, 52) / 24),
                                  -1).reshape(-1, 2)]).astype(np.float32)
    for filt in (0, 1):
        for lv0, lv1, wmip in ((0, 0, 0), (1, 1, 0), (0, 1, 77), (2, 3, 200), (3, 3, 0)):
            a = np.zeros((len(st), 4), np.int64)
            b = np.zeros((len(st), 4), np.int64)
            tx.texel_rows(tex, tlev, tops, tenv, st, lv0, lv1, wmip, filt, a)
            tx.texel_rows_by_channel(tex, tlev, tops, tenv, st, lv0, lv1, wmip, filt, b)
            np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
@pytest.mark.parametrize("separate", [True, False])
def test_explain_a_textured_pixel(shading, separate):
    """phong.explain follows texturing: its texel and colour are the pixel written."""
    from phong.explain import explain

    mesh = phong.mesh.plane(2.0, 4, axis="z").with_texture(
        np.random.default_rng(2).integers(0, 256, (8, 8, 3), dtype=np.uint8))
    f = phong.render(mesh, [Light.point((0.3, 0.2, 1.0))],
                     Material(specular=(1, 1, 1, 1), shininess=10.0), shading=shading,
                     light_model=LightModel(separate_specular=separate),
                     camera=phong.Camera.look_at(eye=(0.2, -0.3, 2.4)), width=40, height=40)
    ys, xs = np.nonzero(f.mask)
    for k in np.random.default_rng(0).choice(len(xs), 25, replace=False):
        e = explain(f, int(xs[k]), int(ys[k]))
        assert e.texel is not None and e.matches, (xs[k], ys[k], e.color, e.pixel)
    assert "texel (GL_MODULATE)" in e.table()


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_vertex_colours_and_a_texture(shading):
    """Colour material (compose) and a texture together: the texture modulates the lit
    colour; a white texture leaves the colour-material image as it was (Phong, flat: the
    same per-point sums), any texture changes it."""
    from phong.compose import render_parts

    base = phong.mesh.plane(2.0, 6, axis="z")
    colors = np.random.default_rng(4).uniform(0.2, 1.0, (len(base.vertices), 3))
    mesh = dataclasses.replace(base, colors=colors)
    kw = dict(camera=phong.Camera.look_at(eye=(0.2, -0.3, 2.4)), width=40, height=40,
              shading=shading, light_model=LightModel(separate_specular=True))
    lights = [Light.point((0.3, 0.2, 1.0))]
    plain = render_parts([mesh], lights, **kw).rgba8
    white = render_parts([mesh.with_texture(np.full((2, 2, 3), 255, np.uint8))], lights, **kw)
    textured = render_parts([mesh.with_texture(IMG)], lights, **kw).rgba8
    assert white.info["colors"] and not np.array_equal(plain, textured)
    if shading != "gouraud":  # Gouraud: primary and secondary interpolated apart (±1)
        np.testing.assert_array_equal(white.rgba8, plain)
    else:
        assert np.abs(white.rgba8.astype(int) - plain.astype(int)).max() <= 1
