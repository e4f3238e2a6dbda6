"""The core renderer's diffuse textures against Mesa (GL 2.1 §3.8, GL_MODULATE, §3.9 colour
sum): ``phong.render`` of a textured mesh equals Mesa llvmpipe drawing the same eye-space
triangles with the same texture, GL_MODULATE and GL_SEPARATE_SPECULAR_COLOR.

Two Mesa programs per scene: (a) Mesa lights the vertices itself (Gouraud: GL_SMOOTH with
GL's lighting, in float32 where the core lights in float64), (b) Mesa is fed the core's own
lit colours (primary as glColor, secondary as glSecondaryColor with GL_COLOR_SUM, lighting
off), which isolates texturing and the colour sum and serves flat shading too (the core's
flat shading lights the centroid, GL_FLAT the provoking vertex: (b) gives each triangle's
three vertices the core's triangle colour)."""

import dataclasses

import numpy as np
import pytest

import phong
from phong.conformance.metrics import TARGETS, compare, unstable_mask
from phong.lighting import Light, LightModel, Material, shade
from phong.pipeline.renderer import flat_inputs
from phong.reference import mesa
from phong.texture import Texture

W = H = 96
CLEAR = (0.1, 0.1, 0.15, 1.0)
CLEAR8 = np.array([26, 26, 38, 255], np.uint8)
_RNG = np.random.default_rng(11)
TEX = _RNG.integers(0, 256, (8, 8, 4), dtype=np.uint8)
TEX[..., 3] = _RNG.integers(128, 256, (8, 8))
NPOT = _RNG.integers(0, 256, (6, 5, 4), dtype=np.uint8)
BIG = _RNG.integers(0, 256, (64, 32, 4), dtype=np.uint8)  # minified on the far floor
LIGHT = Light.point((0.6, 1.5, 0.5), color=(1.0, 0.95, 0.9), attenuation=(1.0, 0.05, 0.0))
MATERIAL = Material(ambient=(0.25, 0.2, 0.2, 1.0), diffuse=(0.9, 0.85, 0.8, 0.8),
                    specular=(1.0, 1.0, 1.0, 1.0), shininess=24.0)
MODEL = LightModel(separate_specular=True)
VIEW = phong.transforms.look_at((0.0, 1.3, 2.4), (0.0, -0.2, -0.6), (0.0, 1.0, 0.0))
CAMERA = phong.Camera(view=VIEW, fovy=50.0, near=0.5, far=20.0)


def _floor(divisions=6, span=(-0.6, 1.8)):
    """A floor in perspective (a plane of 2·d² triangles), uv across span × span."""
    m = phong.mesh.plane(2.6, divisions)
    a, b = span
    return dataclasses.replace(m, uv=a + (b - a) * m.uv)


def _bump(n=10):
    """A curved, textured patch (a height field): highlights and varying normals."""
    g = np.linspace(-1.0, 1.0, n + 1)
    x, z = np.meshgrid(g, g, indexing="ij")
    y = 0.35 * np.exp(-2.0 * (x * x + z * z)) - 0.4
    v = np.stack([x, y, z], -1).reshape(-1, 3)
    q = np.arange(n * (n + 1)).reshape(n, n + 1)[:, :n].reshape(-1)
    tris = np.concatenate([np.stack([q, q + 1, q + n + 2], 1),
                           np.stack([q, q + n + 2, q + n + 1], 1)])
    uv = np.stack([(x + 1) * 0.9, (z + 1) * 0.7], -1).reshape(-1, 2)
    m = phong.Mesh(v, tris, uv=uv)
    return dataclasses.replace(m, normals=m.vertex_normals("angle"))


def _core(mesh, texture, shading):
    mesh = dataclasses.replace(mesh, texture=texture)
    return phong.render(mesh, [LIGHT], MATERIAL, camera=CAMERA, shading=shading,
                        light_model=MODEL, background=CLEAR, width=W, height=H,
                        lights_in_eye_space=True)


def _eye(mesh):
    P = mesh.vertices @ VIEW[:3, :3].T + VIEW[:3, 3]
    n = mesh.normals if mesh.normals is not None else mesh.vertex_normals("angle")
    N = n @ np.linalg.inv(VIEW[:3, :3])
    return P, N / np.linalg.norm(N, axis=1, keepdims=True)


_FILTERS = {"nearest": "GL_NEAREST", "linear": "GL_LINEAR",
            "nearest_mipmap_nearest": "GL_NEAREST_MIPMAP_NEAREST",
            "linear_mipmap_nearest": "GL_LINEAR_MIPMAP_NEAREST",
            "nearest_mipmap_linear": "GL_NEAREST_MIPMAP_LINEAR",
            "linear_mipmap_linear": "GL_LINEAR_MIPMAP_LINEAR"}


def _gl_texture(GL, tex: Texture):
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    name = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, name)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, getattr(GL, _FILTERS[tex.min_filter]))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, getattr(GL, _FILTERS[tex.mag_filter]))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, getattr(GL, "GL_" + tex.wrap_s.upper()))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, getattr(GL, "GL_" + tex.wrap_t.upper()))
    GL.glTexParameterfv(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_BORDER_COLOR, tex.border)
    if "mipmap" in tex.min_filter:
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_GENERATE_MIPMAP, GL.GL_TRUE)
    t = np.ascontiguousarray(tex.texels)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, t.shape[1], t.shape[0], 0, GL.GL_RGBA,
                    GL.GL_UNSIGNED_BYTE, t)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glEnable(GL.GL_TEXTURE_2D)


def _mesa_program(mesh, tex: Texture, shading: str, feed: bool):
    """draw(GL, GLU, GLUT): the mesh's eye-space triangles, identity modelview, the core's
    projection, the texture with GL_MODULATE; lit by Mesa (feed False) or coloured with the
    core's own lit colours (feed True)."""
    P, N = _eye(mesh)
    proj = CAMERA.projection_for(W, H)
    tris = mesh.triangles
    uv = mesh.uv
    if feed:
        if shading == "flat":
            c, n = flat_inputs(P.astype(np.float32), tris)
            sh = shade(c, n, [LIGHT], MATERIAL, MODEL)
            prim = np.repeat(np.clip(sh.primary, 0, 1), 3, axis=0)
            sec = np.repeat(np.clip(sh.secondary, 0, 1), 3, axis=0)
        else:
            sh = shade(P.astype(np.float32), N.astype(np.float32), [LIGHT], MATERIAL, MODEL)
            prim = np.clip(sh.primary, 0, 1)[tris.reshape(-1)]
            sec = np.clip(sh.secondary, 0, 1)[tris.reshape(-1)]

    def draw(GL, GLU, GLUT):
        GL.glClearColor(*CLEAR)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadMatrixd(np.ascontiguousarray(proj.T))
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        GL.glEnable(GL.GL_DEPTH_TEST)
        if feed:
            GL.glEnable(GL.GL_COLOR_SUM)
        else:
            GL.glEnable(GL.GL_LIGHTING)
            GL.glEnable(GL.GL_LIGHT0)
            GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, LIGHT.position)
            for pname, v in ((GL.GL_AMBIENT, LIGHT.ambient), (GL.GL_DIFFUSE, LIGHT.diffuse),
                             (GL.GL_SPECULAR, LIGHT.specular)):
                GL.glLightfv(GL.GL_LIGHT0, pname, v)
            GL.glLightf(GL.GL_LIGHT0, GL.GL_CONSTANT_ATTENUATION, LIGHT.constant_attenuation)
            GL.glLightf(GL.GL_LIGHT0, GL.GL_LINEAR_ATTENUATION, LIGHT.linear_attenuation)
            GL.glLightf(GL.GL_LIGHT0, GL.GL_QUADRATIC_ATTENUATION, LIGHT.quadratic_attenuation)
            for pname, v in ((GL.GL_AMBIENT, MATERIAL.ambient), (GL.GL_DIFFUSE, MATERIAL.diffuse),
                             (GL.GL_SPECULAR, MATERIAL.specular),
                             (GL.GL_EMISSION, MATERIAL.emission)):
                GL.glMaterialfv(GL.GL_FRONT_AND_BACK, pname, v)
            GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, float(MATERIAL.shininess))
            GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, MODEL.ambient)
            GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
        _gl_texture(GL, tex)
        GL.glBegin(GL.GL_TRIANGLES)
        for k, i in enumerate(tris.reshape(-1)):
            if feed:
                GL.glColor4f(*prim[k])
                GL.glSecondaryColor3f(*sec[k][:3])
            GL.glNormal3d(*N[i])
            GL.glTexCoord2d(*uv[i])
            GL.glVertex3d(*P[i])
        GL.glEnd()

    return draw


def _match(mesh, tex: Texture, shading: str, feed: bool, max_abs: int = 1):
    """The core's frame vs Mesa's image, on the pixels Mesa decides stably (a texel or
    edge boundary that a 1/256-pixel shift of the viewport moves is left out, as the
    conformance corpus does)."""
    from phong.conformance.runner import JITTERS

    draw = _mesa_program(mesh, tex, shading, feed)
    ref, ref_d = mesa.MesaReference(W, H).render(draw)
    shifted = [mesa.MesaReference(W, H).render(draw, jitter=j) for j in JITTERS]
    unstable = unstable_mask((ref, ref_d), shifted, clear_rgba=CLEAR8)
    f = _core(mesh, tex, shading)
    got, got_d = f.rgba8[::-1], f.depth[::-1]  # GL orientation, as Mesa's (row 0 = bottom)
    c = compare(ref, ref_d, got, got_d, clear_rgba=CLEAR8, ignore=unstable)
    print(f"{shading} feed={feed} {tex!r}: max |Δ| {c.max_abs}, |Δ|>1 {c.count_gt1} px, "
          f"coverage {c.coverage_mismatch} px; ignored {c.ignored} unstable px "
          f"(raw max |Δ| {c.raw_max_abs}, raw |Δ|>1 {c.raw_count_gt1} px)")
    assert c.failures(TARGETS) == [], c
    assert c.max_abs <= max_abs, c
    assert c.both > 2000
    # the texture is really there: untextured the image differs
    plain = _core(mesh, None, shading).rgba8[::-1]
    assert int(np.abs(plain.astype(int) - got.astype(int)).max()) > 40
    return c


_TEXTURES = {
    "nearest-repeat": Texture(TEX, mag_filter="nearest", min_filter="nearest"),
    "linear-repeat": Texture(TEX, mag_filter="linear", min_filter="linear"),
    "linear-mirrored": Texture(TEX, wrap_s="mirrored_repeat", wrap_t="mirrored_repeat"),
    "nearest-clamp-edge": Texture(NPOT, wrap_s="clamp_to_edge", wrap_t="clamp_to_edge",
                                  mag_filter="nearest", min_filter="nearest"),
    "linear-clamp-border": Texture(TEX, wrap_s="clamp_to_border", wrap_t="clamp",
                                   border=(0.9, 0.2, 0.3, 0.5)),
    "mipmap-nearest": Texture(TEX, min_filter="nearest_mipmap_nearest", mag_filter="nearest"),
    "mipmap-linear": Texture(TEX, min_filter="linear_mipmap_linear"),
    "origin-top": Texture(NPOT, origin="top", mag_filter="nearest", min_filter="nearest"),
    # llvmpipe's float sampler with a min and a mag filter (fragment._sample_f's snap)
    "min-nearest-mag-linear-clamp": Texture(BIG, wrap_s="clamp", wrap_t="clamp",
                                            min_filter="nearest", mag_filter="linear",
                                            border=(0.9, 0.2, 0.3, 0.5)),
}


@pytest.mark.parametrize("name", list(_TEXTURES))
def test_gouraud_floor_lit_by_mesa(mesa_ok, name):
    _match(_floor(), _TEXTURES[name], "gouraud", feed=False)


@pytest.mark.parametrize("name", ["nearest-repeat", "linear-repeat", "mipmap-linear",
                                  "linear-clamp-border"])
@pytest.mark.parametrize("shading", ["gouraud", "flat"])
def test_core_colours_fed_to_mesa(mesa_ok, name, shading):
    _match(_floor(), _TEXTURES[name], shading, feed=True)


@pytest.mark.parametrize("shading", ["gouraud", "flat"])
def test_curved_patch_with_highlight(mesa_ok, shading):
    """Varying normals and a specular highlight: white after texturing (separate specular)."""
    c = _match(_bump(), _TEXTURES["linear-repeat"], shading, feed=True)
    assert c.both > 3000
    if shading == "gouraud":
        _match(_bump(), _TEXTURES["mipmap-linear"], shading, feed=False)


@pytest.mark.parametrize("min_filter", ["nearest_mipmap_nearest", "linear_mipmap_nearest",
                                        "nearest_mipmap_linear", "linear_mipmap_linear"])
@pytest.mark.parametrize("feed", [False, True])
def test_minified_mipmaps(mesa_ok, min_filter, feed):
    """A 32×64 texture repeated 8 times across the floor: minified toward the horizon, so
    the level of detail (llvmpipe's, once per 2×2 quad) picks and blends the levels that
    GL_GENERATE_MIPMAP builds."""
    from phong.conformance.runner import phong_render

    tex = Texture(BIG, min_filter=min_filter, mag_filter="linear")
    floor = _floor(8, span=(-3.0, 5.0))
    # A nearest mip filter picks one level: where λ lands within float32 rounding of a
    # level boundary the level, hence a texel, differs. The GL layer's ordered path (the
    # same sampler) differs from Mesa on exactly the same pixels: the core adds none.
    c = _match(floor, tex, "gouraud", feed=feed, max_abs=3 if "mipmap_nearest" in min_filter else 1)
    if c.max_abs > 1:
        draw = _mesa_program(floor, tex, "gouraud", feed=False)
        ref = mesa.MesaReference(W, H).render(draw)[0].astype(int)
        gl = phong_render(draw, W, H)[0].astype(int)
        core = _core(floor, tex, "gouraud").rgba8[::-1].astype(int)
        bad_core = np.abs(core - ref).max(axis=2) > 1
        bad_gl = np.abs(gl - ref).max(axis=2) > 1
        assert bad_core.sum() <= 3 and not (bad_core & ~bad_gl).any()
    base_only = _core(floor, dataclasses.replace(tex, min_filter="linear"), "gouraud").rgba8
    mipmapped = _core(floor, tex, "gouraud").rgba8
    assert int((base_only != mipmapped).any(axis=2).sum()) > 500  # the levels are used
