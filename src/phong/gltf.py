"""glTF 2.0 (.gltf, .glb) through pygltflib: meshes with node transforms, vertex colours,
cameras, KHR_lights_punctual lights, and PBR materials mapped onto GL's fixed function.

pygltflib parses the document (JSON and the GLB container) into dataclasses and keeps
extensions as plain dicts; the accessors are decoded here with NumPy (a strided view
per accessor, bounds checked). A malformed file is a :class:`phong.mesh.MeshFileError`
naming the file and the element (``meshes[0].primitives[1].attributes.POSITION``).

Material mapping (docs/GLTF.md has the derivation): from glTF 2.0's metallic-roughness
BRDF (spec Appendix B: c_diff = lerp(baseColor, 0, metallic), F0 = lerp(0.04, baseColor,
metallic)) and the Phong/Beckmann correspondence (Walter et al. 2007, "Microfacet Models
for Refraction", §5.2: α_p = 2/α_b² − 2) with glTF's α = roughness²:

    d (diffuse)  = baseColor.rgb · (1 − metallic),  alpha = baseColor.a
    a (ambient)  = d
    s (specular) = F0 = lerp(dielectric F0, baseColor.rgb, metallic)
                   dielectric F0 = min(((ior−1)/(ior+1))² · specularColorFactor, 1) · specularFactor
                   (KHR_materials_specular, KHR_materials_ior; without them 0.04)
    shininess    = clamp(2/α² − 2, 0, 128),  α = roughness²
    e (emission) = emissiveFactor · emissive_strength (KHR_materials_emissive_strength)

Colours are used as stored (glTF factors are linear; GL's fixed function has no sRGB
stage). The baseColorTexture is sampled (texCoord set, sampler wrap modes and filters,
GL_MODULATE of the lit colour: the lit baseColorFactor times the texel, as
``phong.texture`` describes; t = 0 is the image's top row, glTF's convention); the
other textures are not (Asset.notes says so). A primitive without a
material gets phong's default material (the CLI's), not glTF's default (metallic
white, which the mapping would make a uniform specular white).

Lights (KHR_lights_punctual), at the node's world position, pointing along its −Z:
colour × intensity as diffuse and specular (ambient 0); point and spot lights fall off
as the inverse square, GL attenuation (k0, k1, k2) = (0, 0, 1), as glTF specifies; a
spot's cutoff is outerConeAngle and its exponent e puts half intensity midway between
the inner and outer cone angles: cos(θ_mid)^e = ½ (e = 0 when inner = outer). ``range``
(glTF's smooth window to zero at that distance) has no counterpart in GL's attenuation:
the light stays inverse-square, and :attr:`Asset.notes` says so.

Cameras: perspective (yfov → fovy) and orthographic (ymag → half-height), looking down
the node's −Z with +Y up.
"""

from __future__ import annotations

import base64
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from phong.lighting import MAX_SHININESS, Light, Material
from phong.mesh import Mesh, MeshFileError
from phong.texture import Texture

__all__ = ["Asset", "CameraInfo", "load", "load_cached", "pbr_material", "punctual_light"]

_DTYPES = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32,
           5126: np.float32}
_COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}


@dataclass(frozen=True)
class CameraInfo:
    """A glTF camera in world space."""

    eye: tuple[float, float, float]
    forward: tuple[float, float, float]
    up: tuple[float, float, float]
    projection: str  # "perspective" | "orthographic"
    fovy: float = 40.0  # degrees (perspective)
    ymag: float | None = None  # half-height (orthographic)
    name: str = ""


@dataclass(frozen=True)
class Asset:
    """What a glTF file holds for phong: parts (one Mesh per primitive, world space, each
    with its mapped material), lights and cameras in world space, and notes on what GL's
    fixed function cannot express."""

    parts: tuple[Mesh, ...]
    lights: tuple[Light, ...] = ()
    cameras: tuple[CameraInfo, ...] = ()
    notes: tuple[str, ...] = field(default=())


def pbr_material(base_color=(1.0, 1.0, 1.0, 1.0), metallic: float = 1.0, roughness: float = 1.0,
                 emissive=(0.0, 0.0, 0.0), specular_factor: float = 1.0,
                 specular_color=(1.0, 1.0, 1.0), ior: float = 1.5) -> Material:
    """The fixed-function Material of glTF metallic-roughness factors (see the module doc)."""
    b = np.asarray(base_color, dtype=np.float64)
    m = min(max(float(metallic), 0.0), 1.0)
    r = min(max(float(roughness), 0.0), 1.0)
    d = b[:3] * (1.0 - m)
    f0_dielectric = np.minimum(((ior - 1.0) / (ior + 1.0)) ** 2 * np.asarray(specular_color, float),
                               1.0) * float(specular_factor)
    s = f0_dielectric * (1.0 - m) + b[:3] * m
    alpha = r * r
    shininess = MAX_SHININESS if alpha == 0.0 else min(max(2.0 / (alpha * alpha) - 2.0, 0.0),
                                                       MAX_SHININESS)
    return Material(ambient=(*d, 1.0), diffuse=(*d, float(b[3])), specular=(*np.clip(s, 0, 1), 1.0),
                    emission=(*np.asarray(emissive, float)[:3], 1.0), shininess=shininess)


def spot_exponent(inner: float, outer: float) -> float:
    """GL spot exponent with half intensity at the middle of glTF's inner..outer cone (radians)."""
    if outer - inner <= 1e-9:
        return 0.0
    c = math.cos((inner + outer) / 2.0)
    if c <= 0.0:
        return 0.0
    return min(max(math.log(0.5) / math.log(c), 0.0), 128.0)


def punctual_light(spec: dict, world: np.ndarray) -> tuple[Light, list[str]]:
    """A KHR_lights_punctual light at a node with world matrix ``world`` (4, 4)."""
    color = np.asarray(spec.get("color", (1.0, 1.0, 1.0)), dtype=np.float64)
    intensity = float(spec.get("intensity", 1.0))
    c = tuple(color * intensity)
    kind = spec.get("type")
    notes = []
    position = world[:3, 3]
    direction = world[:3, :3] @ np.array([0.0, 0.0, -1.0])  # the light shines along −Z
    kw = dict(diffuse=(*c, 1.0), specular=(*c, 1.0), ambient=(0.0, 0.0, 0.0, 1.0))
    if kind == "directional":
        return Light(position=(*(-direction), 0.0), **kw), notes
    if "range" in spec:
        notes.append(f"range {spec['range']} is not representable in GL attenuation; "
                     "the light falls off as 1/d² without a cut-off")
    att = dict(constant_attenuation=0.0, linear_attenuation=0.0, quadratic_attenuation=1.0)
    if kind == "point":
        return Light(position=(*position, 1.0), **att, **kw), notes
    if kind == "spot":
        s = spec.get("spot", {})
        inner, outer = float(s.get("innerConeAngle", 0.0)), float(s.get("outerConeAngle", math.pi / 4))
        return Light(position=(*position, 1.0), spot_direction=tuple(direction),
                     spot_cutoff=min(math.degrees(outer), 90.0),
                     spot_exponent=spot_exponent(inner, outer), **att, **kw), notes
    raise ValueError(f"type must be directional, point or spot; got {kind!r}")


# ---------------------------------------------------------------------------
# Reading.


def _node_matrix(node) -> np.ndarray:
    if node.matrix is not None:
        return np.asarray(node.matrix, dtype=np.float64).reshape(4, 4).T  # column-major
    T = np.eye(4)
    if node.translation is not None:
        T[:3, 3] = node.translation
    R = np.eye(4)
    if node.rotation is not None:
        x, y, z, w = node.rotation
        n = math.sqrt(x * x + y * y + z * z + w * w) or 1.0
        x, y, z, w = x / n, y / n, z / n, w / n
        R[:3, :3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    S = np.eye(4)
    if node.scale is not None:
        S[0, 0], S[1, 1], S[2, 2] = node.scale
    return T @ R @ S


# glTF samplers (GL's enums): wrap modes and filters
_WRAPS = {33071: "clamp_to_edge", 33648: "mirrored_repeat", 10497: "repeat"}
_FILTERS = {9728: "nearest", 9729: "linear", 9984: "nearest_mipmap_nearest",
            9985: "linear_mipmap_nearest", 9986: "nearest_mipmap_linear",
            9987: "linear_mipmap_linear"}


class _Reader:
    def __init__(self, path: Path) -> None:
        import pygltflib

        self.path = path
        try:
            self.doc = pygltflib.GLTF2().load(str(path))
        except Exception as e:  # JSON errors, a bad GLB header, missing keys ...
            raise MeshFileError(f"{path}: not a readable glTF 2.0 file: "
                                f"{' '.join(str(e).split()) or type(e).__name__}") from None
        if self.doc is None:
            raise MeshFileError(f"{path}: not a readable glTF 2.0 file")
        self._buffers: dict[int, bytes] = {}
        self.textures = True
        self._textures: dict[int, Texture] = {}

    def fail(self, where: str, problem: str):
        raise MeshFileError(f"{self.path}: {where}: {problem}")

    def buffer(self, i: int) -> bytes:
        if i not in self._buffers:
            if not 0 <= i < len(self.doc.buffers):
                self.fail(f"buffers[{i}]", f"no such buffer (the file has {len(self.doc.buffers)})")
            b = self.doc.buffers[i]
            if b.uri is None:
                data = self.doc.binary_blob()
                if data is None:
                    self.fail(f"buffers[{i}]", "no uri and no GLB binary chunk")
            elif b.uri.startswith("data:"):
                try:
                    data = base64.b64decode(b.uri.split(",", 1)[1])
                except (ValueError, IndexError):
                    self.fail(f"buffers[{i}].uri", "not a base64 data URI")
            else:
                p = self.path.parent / b.uri
                if not p.is_file():
                    self.fail(f"buffers[{i}].uri", f"file {b.uri!r} not found beside the glTF")
                data = p.read_bytes()
            if len(data) < b.byteLength:
                self.fail(f"buffers[{i}]", f"holds {len(data)} bytes; byteLength says {b.byteLength}")
            self._buffers[i] = data
        return self._buffers[i]

    def accessor(self, i: int, where: str) -> np.ndarray:
        acc_list = self.doc.accessors
        if i is None or not 0 <= i < len(acc_list):
            self.fail(where, f"accessor {i} does not exist (the file has {len(acc_list)})")
        a = acc_list[i]
        w = f"accessors[{i}]"
        if a.sparse is not None:
            self.fail(w, "sparse accessors are not supported")
        if a.componentType not in _DTYPES or a.type not in _COMPONENTS:
            self.fail(w, f"componentType {a.componentType} / type {a.type!r} is not a glTF accessor type")
        dtype = np.dtype(_DTYPES[a.componentType]).newbyteorder("<")
        k = _COMPONENTS[a.type]
        if a.bufferView is None:
            return np.zeros((a.count, k), dtype=dtype)
        if not 0 <= a.bufferView < len(self.doc.bufferViews):
            self.fail(w, f"bufferView {a.bufferView} does not exist")
        bv = self.doc.bufferViews[a.bufferView]
        data = self.buffer(bv.buffer)
        elem = dtype.itemsize * k
        stride = bv.byteStride or elem
        start = (bv.byteOffset or 0) + (a.byteOffset or 0)
        end = start + stride * (a.count - 1) + elem if a.count else start
        view_end = (bv.byteOffset or 0) + bv.byteLength
        if end > view_end or view_end > len(data):
            self.fail(w, f"reads bytes {start}..{end} past the end of bufferViews[{a.bufferView}] "
                         f"(which ends at {min(view_end, len(data))})")
        arr = np.ndarray((a.count, k), dtype=dtype, buffer=data, offset=start,
                         strides=(stride, dtype.itemsize))
        out = np.array(arr)
        if a.normalized and dtype.kind in "iu":
            out = out.astype(np.float64) / np.iinfo(dtype).max
        return out

    def material(self, i: int | None) -> Material | None:
        if i is None:
            return None
        if not 0 <= i < len(self.doc.materials):
            self.fail(f"materials[{i}]", "does not exist")
        m = self.doc.materials[i]
        pbr = m.pbrMetallicRoughness
        ext = m.extensions or {}
        spec = ext.get("KHR_materials_specular", {})
        ior = ext.get("KHR_materials_ior", {}).get("ior", 1.5)
        strength = ext.get("KHR_materials_emissive_strength", {}).get("emissiveStrength", 1.0)
        base = (pbr.baseColorFactor if pbr and pbr.baseColorFactor is not None
                else [1.0, 1.0, 1.0, 1.0])
        metallic = pbr.metallicFactor if pbr and pbr.metallicFactor is not None else 1.0
        rough = pbr.roughnessFactor if pbr and pbr.roughnessFactor is not None else 1.0
        emissive = np.asarray(m.emissiveFactor or [0.0, 0.0, 0.0], float) * strength
        try:
            return pbr_material(base, metallic, rough, np.clip(emissive, 0, None),
                                spec.get("specularFactor", 1.0),
                                spec.get("specularColorFactor", (1.0, 1.0, 1.0)), ior)
        except ValueError as e:
            self.fail(f"materials[{i}]", str(e))

    def image_bytes(self, i: int) -> bytes:
        where = f"images[{i}]"
        if not 0 <= i < len(self.doc.images or []):
            self.fail(where, f"does not exist (the file has {len(self.doc.images or [])})")
        im = self.doc.images[i]
        if im.uri is not None:
            if im.uri.startswith("data:"):
                try:
                    return base64.b64decode(im.uri.split(",", 1)[1])
                except (ValueError, IndexError):
                    self.fail(f"{where}.uri", "not a base64 data URI")
            p = self.path.parent / im.uri
            if not p.is_file():
                self.fail(f"{where}.uri", f"texture image {im.uri!r} not found beside the glTF "
                                          f"(no file {str(p)!r}); load with textures=False "
                                          f"(phong render --no-texture) to draw without it")
            return p.read_bytes()
        if im.bufferView is None or not 0 <= im.bufferView < len(self.doc.bufferViews):
            self.fail(where, "needs a uri or an existing bufferView")
        bv = self.doc.bufferViews[im.bufferView]
        data = self.buffer(bv.buffer)
        start = bv.byteOffset or 0
        return data[start:start + bv.byteLength]

    def texture(self, ti: int, where: str) -> Texture:
        """textures[ti] as a Texture: its image (decoded by Pillow, t = 0 the top row as
        glTF's TEXCOORD has it) and its sampler's wrap modes and filters (GL's numbers)."""
        if ti in self._textures:
            return self._textures[ti]
        if not 0 <= ti < len(self.doc.textures or []):
            self.fail(where, f"texture {ti} does not exist (the file has "
                             f"{len(self.doc.textures or [])})")
        t = self.doc.textures[ti]
        if t.source is None:
            self.fail(f"textures[{ti}]", "has no source image")
        import io

        from PIL import Image

        try:
            with Image.open(io.BytesIO(self.image_bytes(t.source))) as im:
                data = np.asarray(im.convert("RGBA"), dtype=np.uint8)
        except OSError as e:
            self.fail(f"images[{t.source}]", f"not an image Pillow can read: {e}")
        kw = {}
        if t.sampler is not None:
            if not 0 <= t.sampler < len(self.doc.samplers or []):
                self.fail(f"textures[{ti}].sampler", f"sampler {t.sampler} does not exist")
            smp = self.doc.samplers[t.sampler]
            for key, value, table in (("wrap_s", smp.wrapS, _WRAPS), ("wrap_t", smp.wrapT, _WRAPS),
                                      ("mag_filter", smp.magFilter, _FILTERS),
                                      ("min_filter", smp.minFilter, _FILTERS)):
                if value is None:
                    continue
                if value not in table or (key == "mag_filter" and value > 9729):
                    self.fail(f"samplers[{t.sampler}]", f"{key} {value} is not a glTF value")
                kw[key] = table[value]
        kw.setdefault("min_filter", "linear_mipmap_linear")
        tex = Texture(data, origin="top", name=f"textures[{ti}]", **kw)
        self._textures[ti] = tex
        return tex

    def base_texture(self, mat_index: int | None, attrs, where: str):
        """(uv, Texture) of a primitive's baseColorTexture, or (None, None)."""
        if not self.textures or mat_index is None:
            return None, None
        pbr = self.doc.materials[mat_index].pbrMetallicRoughness
        info = pbr.baseColorTexture if pbr is not None else None
        if info is None:
            return None, None
        tw = f"materials[{mat_index}].pbrMetallicRoughness.baseColorTexture"
        tex = self.texture(info.index, f"{tw}.index")
        n = info.texCoord or 0
        key = f"TEXCOORD_{n}"
        acc = attrs.get(key) if isinstance(attrs, dict) else getattr(attrs, key, None)
        if acc is None:
            self.fail(f"{where}.attributes", f"{key} is required: {tw} reads texCoord {n}")
        uv = self.accessor(acc, f"{where}.attributes.{key}").astype(np.float64)
        if uv.shape[1] != 2:
            self.fail(f"{where}.attributes.{key}", f"must be VEC2; got {uv.shape[1]} components")
        return uv, tex

    def primitive(self, mi: int, pi: int, prim, world: np.ndarray) -> Mesh | None:
        where = f"meshes[{mi}].primitives[{pi}]"
        raw = prim.attributes
        attrs = {k: (raw.get(k) if isinstance(raw, dict) else getattr(raw, k, None))
                 for k in ("POSITION", "NORMAL", "COLOR_0")}
        mode = 4 if prim.mode is None else prim.mode
        if mode in (0, 1, 2, 3):
            return None  # points and lines: not drawn (noted by the caller)
        if attrs['POSITION'] is None:
            self.fail(f"{where}.attributes", "POSITION is required")
        v = self.accessor(attrs['POSITION'], f"{where}.attributes.POSITION").astype(np.float64)
        if v.shape[1] != 3:
            self.fail(f"{where}.attributes.POSITION", f"must be VEC3; got {v.shape[1]} components")
        if prim.indices is not None:
            idx = self.accessor(prim.indices, f"{where}.indices").reshape(-1).astype(np.int64)
        else:
            idx = np.arange(len(v), dtype=np.int64)
        if idx.size and (idx.min() < 0 or idx.max() >= len(v)):
            self.fail(f"{where}.indices", f"index {int(idx.max())} is out of range for "
                                          f"{len(v)} vertices (0..{len(v) - 1})")
        if mode == 4:
            if idx.size % 3:
                self.fail(f"{where}.indices", f"{idx.size} indices do not make whole triangles")
            tris = idx.reshape(-1, 3)
        elif mode == 5:  # strip: every other triangle reversed to keep the winding
            k = np.arange(max(idx.size - 2, 0))
            tris = np.stack([idx[k], idx[k + 1 + (k % 2)], idx[k + 2 - (k % 2)]], axis=1)
        else:  # 6: fan
            k = np.arange(1, max(idx.size - 1, 1))
            tris = np.stack([np.full(k.size, idx[0]), idx[k], idx[k + 1]], axis=1)
        if len(tris) == 0:
            return None
        n = None
        if attrs['NORMAL'] is not None:
            n = self.accessor(attrs['NORMAL'], f"{where}.attributes.NORMAL").astype(np.float64)
            ln = np.linalg.norm(n, axis=1, keepdims=True)
            n = np.divide(n, ln, out=np.zeros_like(n), where=ln > 0)
        colors = None
        if attrs['COLOR_0'] is not None:
            c = self.accessor(attrs['COLOR_0'], f"{where}.attributes.COLOR_0").astype(np.float64)
            colors = np.clip(c, 0.0, 1.0)
        name = (self.doc.meshes[mi].name or f"mesh{mi}") + (f".{pi}" if pi else "")
        uv, tex = self.base_texture(prim.material, raw, where)
        if uv is not None and len(uv) != len(v):
            self.fail(f"{where}.attributes", f"TEXCOORD has {len(uv)} elements; POSITION "
                                             f"has {len(v)}")
        try:
            mesh = Mesh(v, tris, n, self.material(prim.material), name, colors, uv, tex)
        except ValueError as e:
            self.fail(where, str(e))
        return mesh.transformed(world) if not np.array_equal(world, np.eye(4)) else mesh

    def read(self) -> Asset:
        doc = self.doc
        parts: list[Mesh] = []
        lights: list[Light] = []
        cameras: list[CameraInfo] = []
        notes: list[str] = []
        light_defs = ((doc.extensions or {}).get("KHR_lights_punctual") or {}).get("lights", [])
        if doc.scenes:
            s = doc.scene if doc.scene is not None else 0
            if not 0 <= s < len(doc.scenes):
                self.fail("scene", f"scene {s} does not exist")
            roots = doc.scenes[s].nodes or []
        else:  # no scenes: every node that is nobody's child
            children = {c for n in doc.nodes for c in (n.children or [])}
            roots = [i for i in range(len(doc.nodes)) if i not in children]
        stack = [(i, np.eye(4), 0) for i in reversed(roots)]  # depth first, in file order
        while stack:
            i, parent, depth = stack.pop()
            if not 0 <= i < len(doc.nodes) or depth > 256:
                self.fail(f"nodes[{i}]", "does not exist (or the node graph has a cycle)")
            node = doc.nodes[i]
            world = parent @ _node_matrix(node)
            if node.mesh is not None:
                if not 0 <= node.mesh < len(doc.meshes):
                    self.fail(f"nodes[{i}].mesh", f"mesh {node.mesh} does not exist")
                for pi, prim in enumerate(doc.meshes[node.mesh].primitives):
                    part = self.primitive(node.mesh, pi, prim, world)
                    if part is None:
                        notes.append(f"meshes[{node.mesh}].primitives[{pi}]: points or lines "
                                     "(mode < 4) are not drawn")
                    else:
                        parts.append(part)
            ext = (node.extensions or {}).get("KHR_lights_punctual")
            if ext is not None:
                li = ext.get("light")
                if not isinstance(li, int) or not 0 <= li < len(light_defs):
                    self.fail(f"nodes[{i}].extensions.KHR_lights_punctual.light",
                              f"light {li!r} does not exist (the file defines {len(light_defs)})")
                try:
                    light, ln = punctual_light(light_defs[li], world)
                except ValueError as e:
                    self.fail(f"extensions.KHR_lights_punctual.lights[{li}]", str(e))
                lights.append(light)
                notes += [f"lights[{li}]: {n}" for n in ln]
            if node.camera is not None:
                if not 0 <= node.camera < len(doc.cameras):
                    self.fail(f"nodes[{i}].camera", f"camera {node.camera} does not exist")
                cameras.append(self._camera(node.camera, world))
            stack += [(c, world, depth + 1) for c in reversed(node.children or [])]
        if not parts:
            raise MeshFileError(f"{self.path}: the scene has no triangles (no mesh with "
                                "triangle primitives)")
        if not self.textures and any(m.pbrMetallicRoughness
                                     and m.pbrMetallicRoughness.baseColorTexture
                                     for m in doc.materials):
            notes.append("textures are off: only the material factors are used")
        if any((m.pbrMetallicRoughness and m.pbrMetallicRoughness.baseColorTexture
                and (m.pbrMetallicRoughness.baseColorTexture.extensions or {}).get(
                    "KHR_texture_transform")) for m in doc.materials):
            notes.append("KHR_texture_transform is not applied")
        if any(m.normalTexture or m.emissiveTexture or m.occlusionTexture or (
                m.pbrMetallicRoughness and m.pbrMetallicRoughness.metallicRoughnessTexture)
               for m in doc.materials):
            notes.append("only baseColorTexture is sampled (normal, occlusion, emissive and "
                         "metallic-roughness textures are not)")
        return Asset(tuple(parts), tuple(lights), tuple(cameras), tuple(notes))

    def _camera(self, ci: int, world: np.ndarray) -> CameraInfo:
        cam = self.doc.cameras[ci]
        R = world[:3, :3]
        eye = tuple(float(x) for x in world[:3, 3])
        fwd = R @ np.array([0.0, 0.0, -1.0])
        up = R @ np.array([0.0, 1.0, 0.0])
        fwd, up = fwd / np.linalg.norm(fwd), up / np.linalg.norm(up)
        if cam.type == "orthographic" and cam.orthographic is not None:
            return CameraInfo(eye, tuple(fwd), tuple(up), "orthographic",
                              ymag=float(cam.orthographic.ymag), name=cam.name or "")
        p = cam.perspective
        if p is None or p.yfov is None:
            self.fail(f"cameras[{ci}]", "a perspective camera needs perspective.yfov")
        return CameraInfo(eye, tuple(fwd), tuple(up), "perspective",
                          fovy=min(max(math.degrees(p.yfov), 1.0), 170.0), name=cam.name or "")


def load(path: str | Path, *, textures: bool = True) -> Asset:
    """Read a .gltf or .glb file (see the module doc); ``textures``: read baseColorTexture
    images and their texture coordinates (else only the material factors)."""
    p = Path(path)
    if not p.is_file():
        raise FileNotFoundError(2, "glTF file not found", str(p))
    r = _Reader(p)
    r.textures = bool(textures)
    return r.read()


_CACHE: dict[tuple, Asset] = {}


def load_cached(path: str | Path, *, textures: bool = True) -> Asset:
    """:func:`load`, cached per process by path, mtime, size and ``textures``."""
    p = Path(path)
    st = p.stat()
    key = (str(p.resolve()), st.st_mtime_ns, st.st_size, bool(textures))
    if key not in _CACHE:
        _CACHE[key] = load(p, textures=textures)
    return _CACHE[key]
