"""The corpus's fragment layer (issue 18): old scenes unchanged, every feature emitted,
a sample of layered scenes against Mesa; and the two Mesa findings it led to (the border
colour of non-RGBA textures, which phong now follows, and the lit raster position that
Mesa lights at its object coordinates, which the corpus steers around)."""

from __future__ import annotations

import hashlib
import json

import numpy as np
import pytest

from phong.conformance import scenes
from phong.conformance.runner import SceneCase, phong_render, run_case
from phong.reference import mesa

#: sha256 over scenes 0..59 of each seed, their ops without the fragment layer, as main
#: 4c32ffa's generator (before the layer existed) made them.
OLD_DIGESTS = {
    0: "7ad16d0dae41c1a5378d7eef0287511a833ac470dd25236ceb5cb0ad69ce601b",
    3: "cae4881848c5fb2ca29b2ad9733c29817cd41f5efa856dda810ff16d49552dd9",
    11: "e467d6f009ce62c7401392eec0370f2e86ddd44499d150789e3fbe95e3d91e16",
}


def _digest(seed: int, n: int = 60) -> str:
    h = hashlib.sha256()
    for i in range(n):
        d = scenes.generate(seed, i).to_dict()
        d["ops"] = [op for op in d["ops"] if op.get("layer") not in ("frag", "geo")]
        h.update(json.dumps(d, sort_keys=True, separators=(",", ":")).encode())
    return h.hexdigest()


@pytest.mark.parametrize("seed", sorted(OLD_DIGESTS))
def test_scenes_without_the_layer_are_as_before(seed):
    assert _digest(seed) == OLD_DIGESTS[seed]


def test_the_layer_comes_last_and_only_outside_phong_win():
    layered = 0
    for i in range(120):
        s = scenes.generate(5, i)
        flags = [op.get("layer") == "frag" for op in s.ops]
        if any(flags):
            layered += 1
            first = flags.index(True)
            assert all(flags[first:]), s.name   # one block, at the end
            assert s.shade_model != "phong"
        assert s.stencil == any(op.get("stencil_buffer") for op in s.ops)
    assert 30 <= layered <= 80


def test_generator_emits_every_fragment_feature():
    seen: set[str] = set()
    for i in range(700):
        seen |= set(scenes.generate(0, i).features())
    missing = sorted(set(scenes.FRAG_TAGS) - seen)
    assert not missing, missing


def test_layer_ops_are_plain_data():
    s = scenes.generate(0, 2)
    again = scenes.Scene.from_dict(json.loads(s.to_json()))
    assert again.to_dict() == s.to_dict()


# ---------------------------------------------------------------------------
# Against Mesa


def _layered(seed: int, count: int) -> list[scenes.Scene]:
    out = []
    i = 0
    while len(out) < count:
        s = scenes.generate(seed, i)
        if s.fragment_layer:
            out.append(s)
        i += 1
    return out


@pytest.mark.parametrize("scene", _layered(21, 4), ids=lambda s: s.name)
def test_layered_scene_meets_targets(phong_ok, scene):
    r = run_case(SceneCase(scene, 96, 96))
    assert r.error is None, r.error
    c = r.comparison
    print(f"{scene.name}: max |Δ| {c.max_abs}, |Δ|>1 {c.count_gt1} px, coverage "
          f"{c.coverage_mismatch} px, ignored {c.ignored} (raw max {c.raw_max_abs})")
    assert r.passes, r.failures


_FORMATS = {"rgba": ("GL_RGBA", "GL_RGBA", 4), "rgb": ("GL_RGB", "GL_RGB", 3),
            "luminance": ("GL_LUMINANCE", "GL_LUMINANCE", 1),
            "luminance_alpha": ("GL_LUMINANCE_ALPHA", "GL_LUMINANCE_ALPHA", 2),
            "intensity": ("GL_INTENSITY", "GL_LUMINANCE", 1), "alpha": ("GL_ALPHA", "GL_ALPHA", 1)}
#: the border texel llvmpipe samples for border colour (0.8, 0.4, 0.2, 0.6), in 8 bits
BORDER_TEXEL = {"rgba": (204, 102, 51, 153), "rgb": (204, 102, 51, 255),
                "luminance": (204, 204, 204, 255), "luminance_alpha": (204, 204, 204, 153),
                "intensity": (204, 204, 204, 204), "alpha": (0, 0, 0, 153)}


def _border_quad(fmt: str, env: str, filt: str):
    def draw(GL, GLU, GLUT):
        internal, src, n = _FORMATS[fmt]
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, getattr(GL, internal), 2, 2, 0, getattr(GL, src),
                        GL.GL_UNSIGNED_BYTE, np.full((2, 2, n), 100, np.uint8))
        for p in (GL.GL_TEXTURE_MIN_FILTER, GL.GL_TEXTURE_MAG_FILTER):
            GL.glTexParameteri(GL.GL_TEXTURE_2D, p, getattr(GL, filt))
        for p in (GL.GL_TEXTURE_WRAP_S, GL.GL_TEXTURE_WRAP_T):
            GL.glTexParameteri(GL.GL_TEXTURE_2D, p, GL.GL_CLAMP_TO_BORDER)
        GL.glTexParameterfv(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_BORDER_COLOR, (0.8, 0.4, 0.2, 0.6))
        E = GL.GL_TEXTURE_ENV
        GL.glTexEnvi(E, GL.GL_TEXTURE_ENV_MODE, getattr(GL, env))
        if env == "GL_COMBINE":   # the texel itself, alpha included
            for pname in (GL.GL_COMBINE_RGB, GL.GL_COMBINE_ALPHA):
                GL.glTexEnvi(E, pname, GL.GL_REPLACE)
            GL.glTexEnvi(E, GL.GL_SOURCE0_RGB, GL.GL_TEXTURE)
            GL.glTexEnvi(E, GL.GL_SOURCE0_ALPHA, GL.GL_TEXTURE)
        GL.glEnable(GL.GL_TEXTURE_2D)
        GL.glColor4f(0.5, 0.5, 0.5, 0.5)
        GL.glBegin(GL.GL_QUADS)
        for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            GL.glTexCoord2f(3 * x, 3 * y)
            GL.glVertex2f(x, y)
        GL.glEnd()
    return draw


@pytest.mark.parametrize("fmt", list(_FORMATS))
@pytest.mark.parametrize("env", ["GL_REPLACE", "GL_MODULATE", "GL_BLEND", "GL_COMBINE"])
def test_border_colour_is_a_texel_of_the_base_format(phong_ok, fmt, env):
    filt = "GL_LINEAR" if env == "GL_BLEND" else "GL_NEAREST"
    ref = mesa.MesaReference(12, 12).render(_border_quad(fmt, env, filt))[0]
    got = phong_render(_border_quad(fmt, env, filt), 12, 12)[0]
    if env == "GL_COMBINE":
        assert tuple(int(v) for v in ref[0, 0]) == BORDER_TEXEL[fmt]
    assert np.abs(ref.astype(int) - got.astype(int)).max() <= 1


def _raster_colour(translate: float):
    out = {}

    def draw(GL, GLU, GLUT):
        GL.glMatrixMode(GL.GL_PROJECTION)
        GLU.gluPerspective(50, 1, 0.5, 20)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glTranslatef(0, 0, translate)
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT6)
        GL.glLightfv(GL.GL_LIGHT6, GL.GL_DIFFUSE, (0.5, 0.5, 0.5, 1))
        GL.glLightfv(GL.GL_LIGHT6, GL.GL_POSITION, (3.2, -2.2, 2.4 - translate, 1))
        GL.glNormal3f(0.4, -0.8, 0.44)
        z = -0.33 - 3 - translate
        GL.glRasterPos3f(-0.35, -0.26, z)
        out["raster"] = np.rint(np.asarray(GL.glGetFloatv(GL.GL_CURRENT_RASTER_COLOR),
                                           np.float64).ravel() * 255)
        GL.glBegin(GL.GL_POINTS)
        GL.glVertex3f(-0.35, -0.26, z)
        GL.glEnd()
        rp = GL.glGetFloatv(GL.GL_CURRENT_RASTER_POSITION)
        px = GL.glReadPixels(int(rp[0]), int(rp[1]), 1, 1, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        raw = px if isinstance(px, bytes) else np.asarray(px, np.uint8).tobytes()
        out["vertex"] = np.frombuffer(raw, np.uint8)[:4].astype(np.float64)
    return draw, out


def test_mesa_lights_a_raster_position_at_its_object_coordinates(phong_ok):
    """MESA_BUGS["raster_pos_object_space"]: the same eye-space point and light, under an
    identity modelview the raster colour is the vertex colour on both sides; under a
    translation Mesa's differs from its own vertex colour, phong's does not."""
    for translate, mesa_agrees in ((0.0, True), (-3.0, False)):
        draw, out = _raster_colour(translate)
        mesa.MesaReference(64, 64).render(draw)
        m = dict(out)
        phong_render(draw, 64, 64)
        p = dict(out)
        assert np.abs(p["raster"][:3] - p["vertex"][:3]).max() <= 1
        assert (np.abs(m["raster"][:3] - m["vertex"][:3]).max() <= 1) == mesa_agrees
    assert "raster_pos_object_space" in scenes.MESA_BUGS


def _dot3_rgba(rgb_scale: float, alpha_scale: float):
    def draw(GL, GLU, GLUT):
        GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 1, 1, 0, GL.GL_RGBA,
                        GL.GL_UNSIGNED_BYTE, np.full((1, 1, 4), 100, np.uint8))
        for p in (GL.GL_TEXTURE_MIN_FILTER, GL.GL_TEXTURE_MAG_FILTER):
            GL.glTexParameteri(GL.GL_TEXTURE_2D, p, GL.GL_NEAREST)
        E = GL.GL_TEXTURE_ENV
        GL.glTexEnvi(E, GL.GL_TEXTURE_ENV_MODE, GL.GL_COMBINE)
        GL.glTexEnvfv(E, GL.GL_TEXTURE_ENV_COLOR, (0.7, 0.5, 0.5, 0.3))
        GL.glTexEnvi(E, GL.GL_COMBINE_RGB, GL.GL_DOT3_RGBA)
        GL.glTexEnvi(E, GL.GL_COMBINE_ALPHA, GL.GL_ADD)   # ignored under DOT3_RGBA
        GL.glTexEnvf(E, GL.GL_RGB_SCALE, rgb_scale)
        GL.glTexEnvf(E, GL.GL_ALPHA_SCALE, alpha_scale)
        GL.glTexEnvi(E, GL.GL_SOURCE0_RGB, GL.GL_CONSTANT)
        GL.glTexEnvi(E, GL.GL_SOURCE1_RGB, GL.GL_CONSTANT)
        GL.glEnable(GL.GL_TEXTURE_2D)
        GL.glBegin(GL.GL_QUADS)
        for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            GL.glTexCoord2f(x, y)
            GL.glVertex2f(x, y)
        GL.glEnd()
    return draw


@pytest.mark.parametrize("rgb_scale,alpha_scale", [(1.0, 1.0), (1.0, 2.0), (2.0, 1.0),
                                                   (4.0, 2.0)])
def test_dot3_rgba_alpha_takes_the_alpha_scale(phong_ok, rgb_scale, alpha_scale):
    """DOT3_RGBA puts 4·Σ(a − ½)(b − ½) = 0.16 (constant (0.7, 0.5, 0.5)) in all four
    channels, RGB times GL_RGB_SCALE and alpha times GL_ALPHA_SCALE (GL 2.1 §3.8.13)."""
    ref = mesa.MesaReference(8, 8).render(_dot3_rgba(rgb_scale, alpha_scale))[0][4, 4]
    got = phong_render(_dot3_rgba(rgb_scale, alpha_scale), 8, 8)[0][4, 4]
    d = 4 * (0.2 * 0.2)
    want = [round(min(d * rgb_scale, 1) * 255)] * 3 + [round(min(d * alpha_scale, 1) * 255)]
    assert np.abs(ref.astype(int) - want).max() <= 1
    assert np.abs(got.astype(int) - ref.astype(int)).max() <= 1
