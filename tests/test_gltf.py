"""glTF 2.0: node transforms, vertex colours, the PBR → fixed-function mapping,
KHR_materials_specular, KHR_lights_punctual, cameras, GLB, malformed files."""

from __future__ import annotations

import base64
import json
import math

import numpy as np
import pytest
from PIL import Image

from phong.assets import load_parts
from phong.cli import main
from phong.gltf import load, pbr_material, spot_exponent
from phong.mesh import MeshFileError

QUAD_V = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], np.float32)
QUAD_I = np.array([0, 1, 2, 0, 2, 3], np.uint16)
TRI_V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32)
TRI_C = np.array([[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255]], np.uint8)


def _doc(**over) -> dict:
    blobs = [QUAD_V.tobytes(), QUAD_I.tobytes() + b"\0\0", TRI_V.tobytes(), TRI_C.tobytes()]
    offsets = np.cumsum([0] + [len(b) for b in blobs])
    data = b"".join(blobs)
    views = [{"buffer": 0, "byteOffset": int(o), "byteLength": len(b)}
             for o, b in zip(offsets[:-1], blobs, strict=True)]
    doc = {
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
        "bufferViews": views,
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
            {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"},
            {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC3"},
            {"bufferView": 3, "componentType": 5121, "count": 3, "type": "VEC4", "normalized": True},
        ],
        "materials": [
            {"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.2, 0.1, 1.0], "metallicFactor": 0.25,
                                      "roughnessFactor": 0.5}, "emissiveFactor": [0.1, 0.0, 0.0]},
            {"pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1], "metallicFactor": 0.0},
             "extensions": {"KHR_materials_specular": {"specularFactor": 0.5,
                                                       "specularColorFactor": [1.0, 0.5, 0.5]}}},
        ],
        "meshes": [
            {"name": "quad", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]},
            {"name": "tri", "primitives": [{"attributes": {"POSITION": 2, "COLOR_0": 3}, "material": 1}]},
        ],
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.6, "znear": 0.1}}],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"type": "directional", "color": [0, 0, 1], "intensity": 2.0},
            {"type": "point", "intensity": 5.0, "range": 10},
            {"type": "spot", "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.6}},
        ]}},
        "extensionsUsed": ["KHR_lights_punctual", "KHR_materials_specular"],
        "nodes": [
            {"mesh": 0, "translation": [0, 0, -1], "scale": [2, 1, 1]},
            {"children": [2], "rotation": [0, math.sin(math.pi / 4), 0, math.cos(math.pi / 4)]},
            {"mesh": 1, "translation": [0, 0, 1]},  # under a 90° turn about +y: at x = +1
            {"camera": 0, "translation": [0, 0, 6]},
            {"extensions": {"KHR_lights_punctual": {"light": 0}},
             "rotation": [-math.sin(math.pi / 8), 0, 0, math.cos(math.pi / 8)]},  # −45° about x
            {"extensions": {"KHR_lights_punctual": {"light": 1}}, "translation": [1, 2, 3]},
            {"extensions": {"KHR_lights_punctual": {"light": 2}}, "translation": [0, 4, 0],
             "rotation": [-math.sin(math.pi / 4), 0, 0, math.cos(math.pi / 4)]},  # −Z → −Y
        ],
        "scenes": [{"nodes": [0, 1, 3, 4, 5, 6]}],
        "scene": 0,
    }
    doc.update(over)
    return doc


@pytest.fixture
def gltf_file(tmp_path):
    p = tmp_path / "model.gltf"
    p.write_text(json.dumps(_doc()))
    return p


def test_node_transforms_and_vertex_colours(gltf_file):
    asset = load(gltf_file)
    quad, tri = asset.parts
    np.testing.assert_allclose(quad.bounds, [[-2, -1, -1], [2, 1, -1]], atol=1e-12)
    # the child's translation (0, 0, 1) turned 90° about +y lands at x = +1
    np.testing.assert_allclose(tri.vertices[0], [1, 0, 0], atol=1e-12)
    np.testing.assert_allclose(tri.colors, TRI_C / 255.0)
    assert load_parts(gltf_file)[1].colors is not None


def test_pbr_mapping_follows_the_documented_formulas(gltf_file):
    quad, tri = load(gltf_file).parts
    m = quad.material
    base, metal = np.array([0.8, 0.2, 0.1]), 0.25
    np.testing.assert_allclose(m.diffuse, [*(base * 0.75), 1.0])  # d = base·(1 − metallic)
    np.testing.assert_allclose(m.ambient, [*(base * 0.75), 1.0])
    np.testing.assert_allclose(m.specular[:3], 0.04 * (1 - metal) + base * metal)  # F0
    assert math.isclose(m.shininess, 2 / 0.25 ** 2 - 2)  # α = 0.5² → 30
    np.testing.assert_allclose(m.emission, [0.1, 0, 0, 1])
    # KHR_materials_specular: F0 = min(0.04·specularColor, 1)·specularFactor for a dielectric
    np.testing.assert_allclose(tri.material.specular[:3], [0.02, 0.01, 0.01])
    assert tri.material.shininess == 0.0  # roughness 1 (the default)
    assert pbr_material(roughness=0.0).shininess == 128.0  # mirror: GL's maximum
    assert pbr_material(roughness=0.3).shininess == 128.0  # 2/0.09² − 2 = 245 → clamped
    np.testing.assert_allclose(pbr_material((0.5, 0.5, 0.5, 1), metallic=1).diffuse[:3], 0)


def test_punctual_lights(gltf_file):
    asset = load(gltf_file)
    sun, bulb, spot = asset.lights
    # directional: from the node's +Z side, turned −45° about x: toward (0, 1, 1)/√2
    np.testing.assert_allclose(sun.position, [0, math.sqrt(0.5), math.sqrt(0.5), 0], atol=1e-12)
    np.testing.assert_allclose(sun.diffuse, [0, 0, 2, 1])
    np.testing.assert_allclose(bulb.position, [1, 2, 3, 1])
    assert (bulb.constant_attenuation, bulb.linear_attenuation, bulb.quadratic_attenuation) == (0, 0, 1)
    np.testing.assert_allclose(bulb.specular, [5, 5, 5, 1])
    np.testing.assert_allclose(spot.spot_direction, [0, -1, 0], atol=1e-12)
    assert math.isclose(spot.spot_cutoff, math.degrees(0.6))
    assert math.isclose(math.cos(0.4) ** spot.spot_exponent, 0.5)  # half at the cone's middle
    assert spot_exponent(0.5, 0.5) == 0.0
    assert any("range 10" in n for n in asset.notes)


def test_cli_uses_the_files_lights_and_camera(gltf_file, tmp_path, capsys):
    a, b = tmp_path / "a.png", tmp_path / "b.png"
    assert main(["render", str(gltf_file), "--size", "48x48", "-o", str(a)]) == 0
    # the same camera given explicitly: eye (0, 0, 6) looking down −z, yfov 0.6 rad
    assert main(["render", str(gltf_file), "--size", "48x48", "--eye", "0,0,6", "--target", "0,0,5",
                 "--fov", str(math.degrees(0.6)), "-o", str(b)]) == 0
    np.testing.assert_array_equal(np.asarray(Image.open(a)), np.asarray(Image.open(b)))
    assert "warning: " in capsys.readouterr().err  # the point light's range, said, not ignored
    # only the file's lights: a blue sun (plus a white bulb and spot) — with --light the quad changes
    c = tmp_path / "c.png"
    assert main(["render", str(gltf_file), "--size", "48x48", "--light", "directional:dir=0,0,1",
                 "-o", str(c)]) == 0
    assert not np.array_equal(np.asarray(Image.open(a)), np.asarray(Image.open(c)))


def test_glb_holds_the_same(gltf_file, tmp_path):
    import pygltflib

    doc = pygltflib.GLTF2().load(str(gltf_file))
    doc.convert_buffers(pygltflib.BufferFormat.BINARYBLOB)
    glb = tmp_path / "model.glb"
    doc.save_binary(str(glb))
    for x, y in zip(load(glb).parts, load(gltf_file).parts, strict=True):
        np.testing.assert_array_equal(x.vertices, y.vertices)


@pytest.mark.parametrize("edit, message", [
    (lambda d: d["accessors"][0].update(count=40), "accessors[0]: reads bytes 0..480 past the end"),
    (lambda d: d["meshes"][0]["primitives"][0].update(indices=9), "meshes[0].primitives[0].indices: "
                                                                  "accessor 9 does not exist"),
    (lambda d: d["nodes"][5]["extensions"]["KHR_lights_punctual"].update(light=7),
     "nodes[5].extensions.KHR_lights_punctual.light: light 7 does not exist"),
    (lambda d: d["meshes"][0]["primitives"][0]["attributes"].pop("POSITION"), "POSITION is required"),
])
def test_malformed_gltf_names_the_element(tmp_path, capsys, edit, message):
    d = _doc()
    edit(d)
    p = tmp_path / "bad.gltf"
    p.write_text(json.dumps(d))
    with pytest.raises(MeshFileError, match="bad.gltf: ") as info:
        load_parts(p)
    assert message in str(info.value)
    assert main(["render", str(p), "-o", str(tmp_path / "o.png")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err


def test_index_out_of_range_and_not_json(tmp_path):
    d = _doc()
    bad_idx = np.array([0, 1, 7, 0, 2, 3], np.uint16).tobytes() + b"\0\0"
    raw = bytearray(base64.b64decode(d["buffers"][0]["uri"].split(",")[1]))
    raw[48:48 + len(bad_idx)] = bad_idx
    d["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(bytes(raw)).decode()
    p = tmp_path / "idx.gltf"
    p.write_text(json.dumps(d))
    with pytest.raises(MeshFileError, match=r"meshes\[0\].primitives\[0\].indices: index 7 is out of range"):
        load(p)
    q = tmp_path / "junk.gltf"
    q.write_text("{not json")
    with pytest.raises(MeshFileError, match="junk.gltf: not a readable glTF 2.0 file"):
        load(q)
