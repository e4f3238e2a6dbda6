"""The plain specialization of the lighting kernels (phong.pipeline.light.lanes.plain).

shade_lanes, _shade_kernel, lit_tiles and lit_bands take ``general``: None for a frame
with no spot cone, only integral shininess and (per-pixel Phong) no clipped triangle,
for which Numba's branch pruning compiles them without that code (a cold first image
compiles less: docs/PERFORMANCE.md, cold7); True for any other frame. The plain
specialization must give the general one's bits wherever it is chosen, the rule must
choose it for exactly those frames, and a plain frame must compile only it.

Likewise lit_tiles, lit_bands and shade_lanes take ``flags`` None for GL's default light
model (lanes.model), whose specialization has no code for the other models: it must give
the bits of the (4,) flags one, which every other model takes.
"""

from __future__ import annotations

import contextlib
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
from hypothesis import example, given, settings
from hypothesis import strategies as st

from phong.lighting import Light, LightModel, Material, shade
from phong.mesh import Mesh, uv_sphere_with_triangles
from phong.pipeline import Camera, Renderer
from phong.pipeline import renderer as _renderer
from phong.pipeline.light import lanes
from phong.pipeline.light.lanes import _CONE, _LIGHT_COLS, _M, _MAT_COLS, light_table, plain
from phong.pipeline.raster.core import CULL_MODES
from phong.pipeline.resolve import image
from phong.runtime.threads import ro

REPO = Path(__file__).resolve().parents[1]

_SPHERE = uv_sphere_with_triangles(800)
_LIGHTS = {
    "point": Light.point((1, 2, 3), attenuation=(1.0, 0.1, 0.02)),
    "infinite": Light(position=(-1.0, 0.5, 1.0, 0.0), diffuse=(0.4, 0.9, 0.3, 1.0)),
    "spot": Light.spot((0.5, 1.0, 2.0), (-0.2, -0.4, -1.0), cutoff=30.0),
    "spot_pow": Light.spot((0.3, 0.8, 2.5), (-0.1, -0.3, -1.0), cutoff=40.0, exponent=2.5),
}


def test_plain_is_none_only_without_cones_and_with_integral_shininess():
    mat = np.zeros(_MAT_COLS)
    mat[_M] = 7.0
    odd = mat.copy()
    odd[_M] = 7.25
    pt, inf, spot = (light_table([_LIGHTS[k]]) for k in ("point", "infinite", "spot"))
    assert plain(pt, mat, mat) is None
    assert plain(np.vstack([pt, inf]), mat) is None
    assert plain(np.zeros((0, _LIGHT_COLS)), mat) is None
    assert spot[0, _CONE] != 0.0 and plain(spot, mat, mat) is True
    assert plain(np.vstack([pt, spot]), mat) is True
    assert plain(pt, mat, odd) is True  # the back material's shininess counts too
    per_point = np.tile(mat, (5, 1))
    assert plain(pt, per_point) is None
    per_point[3, _M] = 0.5
    assert plain(pt, per_point) is True


@contextlib.contextmanager
def _general_always():
    """Every frame takes the general specialization (the rule's plain() answering True)."""
    old = image.plain, lanes.plain
    image.plain = lanes.plain = lambda *a: True
    try:
        yield
    finally:
        image.plain, lanes.plain = old


@contextlib.contextmanager
def _flags_always():
    """Every frame's per-pixel kernels take the light model's flags, never None."""
    old = image.model, lanes.model, lanes._model
    image.model = lanes.model = lanes._model = lambda flags: ro(np.asarray(flags, dtype=np.bool_))
    try:
        yield
    finally:
        image.model, lanes.model, lanes._model = old


def test_model_is_none_only_for_the_default_light_model():
    flags = lanes.model_flags
    assert lanes.model(flags(LightModel())) is None
    assert lanes.model(flags(LightModel(ambient=(0.5, 0.1, 0.1)))) is None
    for other in (LightModel(local_viewer=True), LightModel(two_side=True),
                  LightModel(separate_specular=True), LightModel(specular_model="phong")):
        got = lanes.model(flags(other))
        np.testing.assert_array_equal(got, flags(other))
        assert got.dtype == np.bool_ and not got.flags.writeable


@contextlib.contextmanager
def _bands(on: bool | None):
    old = _renderer._BANDS
    _renderer._BANDS = on
    try:
        yield
    finally:
        _renderer._BANDS = old


def _soup(seed: int, clipped: bool) -> Mesh:
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 50))
    verts = rng.uniform(-1.5, 1.0, (3 * n, 3))
    if clipped:
        verts[0, 2] = 1.8  # in front of the near plane
    return Mesh(verts, np.arange(3 * n).reshape(n, 3), normals=rng.normal(size=(3 * n, 3)))


frames = st.fixed_dictionaries({
    "mesh": st.sampled_from(["sphere", "soup", "clipped"]),
    "seed": st.integers(0, 2**32 - 1),
    "eye": st.tuples(st.floats(-1.5, 1.5), st.floats(-1.5, 1.5), st.floats(2.6, 5.0)),
    "shading": st.sampled_from(["phong", "phong", "gouraud", "flat"]),
    "cull": st.sampled_from(sorted(CULL_MODES)),
    "lights": st.lists(st.sampled_from(sorted(_LIGHTS)), min_size=1, max_size=3),
    "shininess": st.sampled_from([0.0, 7.0, 60.0, 7.5, 0.25]),
    "back_shininess": st.sampled_from([None, 12.0, 3.5]),
    "two_side": st.booleans(),
    "local_viewer": st.booleans(),
    "specular_model": st.sampled_from(["blinn", "phong"]),
    "separate": st.booleans(),
    "banded": st.sampled_from([None, False]),
    "read": st.sampled_from(["rgba8", "color"]),
})


def _render(f: dict):
    if f["mesh"] == "sphere":
        mesh, cam = _SPHERE, Camera.look_at(eye=f["eye"])
    else:
        mesh = _soup(f["seed"], f["mesh"] == "clipped")
        cam = Camera.look_at((0, 0, 2.2), (0, 0, 0), fovy=60, near=0.9, far=6)
    back = None if f["back_shininess"] is None else Material(
        diffuse=(0.2, 0.3, 0.9, 1.0), specular=(0.9, 0.8, 0.7, 1.0),
        shininess=f["back_shininess"])
    with _bands(f["banded"]):
        frame = Renderer(47, 39).render(
            mesh, [_LIGHTS[k] for k in f["lights"]], Material(
                specular=(1.0, 1.0, 1.0, 1.0), shininess=f["shininess"]),
            back_material=back, camera=cam, shading=f["shading"], cull=f["cull"],
            light_model=LightModel(two_side=f["two_side"], local_viewer=f["local_viewer"],
                                   specular_model=f["specular_model"],
                                   separate_specular=f.get("separate", False)))
        first = np.array(getattr(frame, f["read"]))
        return first, np.array(frame.rgba8), np.array(frame.depth)


_EXAMPLE = dict(mesh="sphere", seed=0, eye=(0.3, 0.2, 3.0), shading="phong", cull="back",
                lights=["point"], shininess=7.0, back_shininess=None, two_side=False,
                local_viewer=False, specular_model="blinn", separate=False, banded=None,
                read="rgba8")


@settings(max_examples=60, deadline=None)
@given(f=frames)
@example(f=dict(_EXAMPLE, lights=["spot"]))
@example(f=dict(_EXAMPLE, lights=["infinite", "spot_pow"], banded=False))
@example(f=dict(_EXAMPLE, shininess=7.5))
@example(f=dict(_EXAMPLE, back_shininess=3.5, two_side=True, cull="none", read="color"))
@example(f=dict(_EXAMPLE, mesh="clipped", seed=5, cull="none"))
@example(f=dict(_EXAMPLE, mesh="clipped", seed=5, cull="none", banded=False))
@example(f=dict(_EXAMPLE, shading="gouraud", lights=["spot"], shininess=0.25))
@example(f=dict(_EXAMPLE, mesh="clipped", seed=3, cull="none", two_side=True,
                back_shininess=12.0, banded=False))
@example(f=dict(_EXAMPLE, local_viewer=True, specular_model="phong", separate=True))
@example(f=dict(_EXAMPLE, shading="gouraud"))
@example(f=dict(_EXAMPLE, shading="flat", read="color", cull="none"))
def test_every_frame_gives_the_general_specializations_bits(f):
    """Frames of every mode (spot cones, pow exponents, non-integral shininess, clipped
    triangles, light models, shadings, paths): with the rules choosing the plain and
    default-model specializations where they may, the same bits as with the general one
    and the model's flags everywhere (and as with the flags alone)."""
    got = _render(f)
    with _general_always(), _flags_always():
        want = _render(f)
    for a, b in zip(got, want, strict=True):
        np.testing.assert_array_equal(a, b)
    with _flags_always():
        want = _render(f)
    for a, b in zip(got, want, strict=True):
        np.testing.assert_array_equal(a, b)


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(1, 200),
       lights=st.lists(st.sampled_from(sorted(_LIGHTS)), min_size=0, max_size=3),
       shininess=st.sampled_from([0.0, 1.0, 7.0, 128.0, 7.5]), local_viewer=st.booleans(),
       precision=st.sampled_from([np.float32, np.float64]))
@example(seed=1, n=100, lights=["spot"], shininess=7.0, local_viewer=False, precision=np.float32)
@example(seed=1, n=100, lights=["point"], shininess=7.5, local_viewer=True, precision=np.float64)
def test_shade_gives_the_general_specializations_bits(seed, n, lights, shininess,
                                                      local_viewer, precision):
    rng = np.random.default_rng(seed)
    P = rng.uniform(-3, 3, (n, 3))
    N = rng.normal(size=(n, 3))
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    args = (P, N, [_LIGHTS[k] for k in lights], Material(specular=(1, 1, 1, 1),
                                                          shininess=shininess),
            LightModel(local_viewer=local_viewer))
    got = shade(*args, precision=precision)
    with _general_always():
        want = shade(*args, precision=precision)
    for k in ("color", "primary", "secondary", "ambient", "diffuse", "specular", "emission"):
        np.testing.assert_array_equal(getattr(got, k), getattr(want, k))


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(1, 200),
       lights=st.lists(st.sampled_from(sorted(_LIGHTS)), min_size=1, max_size=3),
       ambient=st.sampled_from([(0.2, 0.2, 0.2, 1.0), (0.5, 0.1, 0.3, 0.7)]),
       back=st.booleans(), terms=st.booleans(),
       precision=st.sampled_from([np.float32, np.float64]))
def test_shade_with_the_default_model_gives_the_flags_bits(seed, n, lights, ambient, back,
                                                            terms, precision):
    """shade() with GL's default light model (any ambient) takes _shade_kernel's
    flags=None specialization: the same bits as with the (4,) flags, back_facing and a
    back material given or not (one-sided: both ignored)."""
    rng = np.random.default_rng(seed)
    P = rng.uniform(-3, 3, (n, 3))
    N = rng.normal(size=(n, 3))
    kw = dict(back_material=Material(diffuse=(0.1, 0.9, 0.2, 1.0), shininess=3.0),
              back_facing=rng.random(n) < 0.5) if back else {}
    args = (P, N, [_LIGHTS[k] for k in lights], Material(specular=(1, 1, 1, 1), shininess=7.0),
            LightModel(ambient=ambient))
    got = shade(*args, terms=terms, precision=precision, **kw)
    with _flags_always():
        want = shade(*args, terms=terms, precision=precision, **kw)
    for k in ("color", "primary", "secondary") + (("ambient", "diffuse", "specular",
                                                   "emission") if terms else ()):
        np.testing.assert_array_equal(getattr(got, k), getattr(want, k))


_COMPILED = r"""
import inspect, sys
from phong.lighting import Light, LightModel, Material
from phong.mesh import uv_sphere_with_triangles
from phong.pipeline import Camera, Renderer
from phong.pipeline import renderer
from phong.pipeline.light import lanes
from phong.pipeline.raster import _kernels
from phong.pipeline.resolve import image

def generals(arg="general", kernels=(lanes.shade_lanes, lanes._shade_kernel, image.lit_tiles,
                                     image.lit_bands)):
    out = set()
    for k in kernels:
        i = list(inspect.signature(k.py_func).parameters).index(arg)
        out |= {str(s[i]).split("(")[0] for s in k.signatures}
    return sorted(out)

def models():
    return generals("flags", (lanes.shade_lanes, lanes._shade_kernel, image.lit_tiles,
                              image.lit_bands))

m = uv_sphere_with_triangles(2000)
kw = dict(camera=Camera.look_at(eye=(0.3, 0.2, 3.0)), cull="back")
for lights in ([Light.point((1, 2, 3))], [Light(position=(0.0, 1.0, 1.0, 0.0))]):
    for shading in ("phong", "gouraud", "flat"):
        r = Renderer(64, 64)
        r.render(m, lights, Material(shininess=7), shading=shading, **kw).rgba8
        r.render(m, lights, Material(shininess=7), shading=shading, **kw).color
    renderer._BANDS = False
    Renderer(64, 64).render(m, lights, Material(shininess=7), shading="phong", **kw).rgba8
    renderer._BANDS = None
print("plain", generals(), len(_kernels._entry_setup.signatures), models())
spot = [Light.spot((0.5, 1.0, 2.0), (-0.2, -0.4, -1.0), cutoff=30.0)]
Renderer(64, 64).render(m, spot, Material(shininess=7), shading="phong", **kw).rgba8
print("spot", generals())
Renderer(64, 64).render(m, spot, Material(shininess=7), shading="phong",
                        light_model=LightModel(local_viewer=True), **kw).rgba8
print("model", models())
"""


def test_a_plain_frame_compiles_only_the_plain_specialization():
    """Plain frames (point or infinite light, integral shininess, nothing clipped) of
    every shading and path use (and so compile) only general=None specializations and
    no clipped-entry setup; a spot frame then takes the general one."""
    env = dict(os.environ, PYTHONPATH=str(REPO / "src"), PHONG_WARMUP="0")
    out = subprocess.run([sys.executable, "-c", _COMPILED], env=env, capture_output=True,
                         text=True, check=True).stdout.split("\n")
    assert out[0] == "plain ['none'] 0 ['none']", out
    assert out[1] == "spot ['bool', 'none']", out
    assert out[2] == "model ['none', 'readonly array']", out


def test_the_helper_compiles_the_specialization_the_first_frame_takes(monkeypatch):
    """A cold first frame that is not plain tells the warm-up helper (Renderer.render:
    _general_lighting), whose examples then take general=True, and this process's share
    is lit_tiles' per-entry setup + raster_tiles as before the plain kernels."""
    from phong.pipeline.raster._kernels import _entry_setup
    from phong.runtime import warmup

    spot, point = _LIGHTS["spot"], _LIGHTS["point"]
    assert not _renderer._general_lighting([point], Material(shininess=7), None)
    assert _renderer._general_lighting([point, spot], Material(shininess=7), None)
    assert _renderer._general_lighting([point], Material(shininess=7),
                                       Material(shininess=2.5))
    assert not _renderer._general_lighting([], Material(shininess=0), Material(shininess=128))
    for general, want in ((False, None), (True, True)):
        monkeypatch.setattr(warmup, "_general", general)
        assert warmup.example_args(lanes.shade_lanes)[-1] is want
        assert warmup.example_args(lanes._shade_kernel)[9] is want
        assert warmup.example_args(image.lit_tiles)[-5] is want
        assert warmup.example_args(image.lit_bands)[-5] is want
        own = [fn for fn, _ in warmup._own_share("phong")]
        assert (_entry_setup in own) is general and own[-1] is image.raster_tiles
    monkeypatch.setattr(warmup, "_general", False)
    for other in (False, True):  # a light model not GL's default: its flags (4,) bool
        monkeypatch.setattr(warmup, "_model", other)
        for k, i in ((lanes.shade_lanes, -2), (lanes._shade_kernel, 8), (image.lit_tiles, -6),
                     (image.lit_bands, -6)):
            flags = warmup.example_args(k)[i]
            assert (flags is None) is not other
            assert flags is None or (flags.shape == (4,) and flags.dtype == np.bool_)
