"""The lighting equation: worked values (docs/GL-SEMANTICS.md §5), a scalar oracle, properties."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from phong.lighting import Light, LightModel, Material, sample_light, shade
from phong.pipeline.light.reference import lit_point
from phong.pipeline.light.reference import unit as unit_vector

ORIGIN = np.zeros((1, 3))
UP = np.array([[0.0, 0.0, 1.0]])


def one(P, n, lights, material=Material(), model=LightModel(), **kw):
    return shade(np.atleast_2d(np.asarray(P, float)), np.atleast_2d(np.asarray(n, float)),
                 lights, material, model, **kw)


# ---------------------------------------------------------------------------
# The oracle: phong.pipeline.light.reference, the slow scalar §2.14.1 in the spec's names
# (written from the spec text, apart from the SIMD kernels it checks).


def _norm(v):
    return unit_vector(v)


def oracle(P, n, lights, mat, model, back=False, back_mat=None):
    return lit_point(P, n, lights, mat, model, back=back, back_material=back_mat).c


# ---------------------------------------------------------------------------
# Worked values.


def test_lecture_white_light_on_red_object():
    red = Material(ambient=(0, 0, 0, 1), diffuse=(1, 0, 0, 1))
    r = one(ORIGIN, UP, [Light()], red, LightModel(ambient=(0, 0, 0, 1)))
    np.testing.assert_allclose(r.color[0], [1, 0, 0, 1])


def test_worked_directional_with_highlight():
    lt = Light(position=(1, 1, 1, 0))
    mat = Material(specular=(1, 1, 1, 1), shininess=50)
    n_dot_L = 1 / math.sqrt(3)
    h = _norm(_norm([1, 1, 1]) + [0, 0, 1])
    n_dot_h = h[2]
    assert n_dot_L == pytest.approx(0.57735, abs=1e-5)
    assert n_dot_h == pytest.approx(0.88807, abs=1e-5)
    expected = 0.2 * 0.2 + 0.8 * n_dot_L + n_dot_h**50
    r = one(ORIGIN, UP, [lt], mat)
    assert expected == pytest.approx(0.5045, abs=1e-4)
    np.testing.assert_allclose(r.color[0, :3], expected, rtol=1e-6)  # float32 results
    # At n = h the sum is 1.7505 and clamps to 1.
    r = one(ORIGIN, [h], [lt], mat)
    total = r.emission + r.ambient + r.diffuse + r.specular
    assert total[0, 0] == pytest.approx(1.7505, abs=1e-4)
    np.testing.assert_allclose(r.color[0], [1, 1, 1, 1])


def test_worked_spot_attenuation_and_cone():
    lt = Light(position=(-2, 2, 1, 1), constant_attenuation=1.5, linear_attenuation=0.5,
               quadratic_attenuation=0.2, spot_cutoff=45, spot_direction=(-1, -1, 0),
               spot_exponent=2)
    s = sample_light(lt, np.array([[-3.0, 1, 1], [0, 0, 0]]))
    assert s.distance[0] == pytest.approx(math.sqrt(2))
    assert s.attenuation[0] == pytest.approx(1 / (1.5 + 0.5 * math.sqrt(2) + 0.2 * 2))
    assert s.attenuation[0] == pytest.approx(0.38357, abs=1e-5)
    assert s.spot[0] == pytest.approx(1.0)
    assert s.spot[1] == 0.0


def test_worked_three_spots_scale_light_ambient():
    mat = Material(ambient=(1, 1, 1, 1), diffuse=(0, 0, 0, 1))
    point = np.array([[15.0, 0.0, 0.0]])
    red = Light(position=(15, 15, 0, 1), ambient=(1, 0, 0, 1), diffuse=(0, 0, 0, 1),
                specular=(0, 0, 0, 1), spot_direction=(0, -1, 0), spot_cutoff=10)
    green = Light(position=(15, 15, 0, 1), ambient=(0, 1, 0, 1), diffuse=(0, 0, 0, 1),
                  specular=(0, 0, 0, 1), spot_direction=(-1, 0, 0), spot_cutoff=10)
    blue = Light(position=(15, 15, 0, 1), ambient=(0, 0, 1, 1), diffuse=(0, 0, 0, 1),
                 specular=(0, 0, 0, 1), spot_direction=(0, 0, 1), spot_cutoff=10)
    r = one(point, UP, [red, green, blue], mat)
    np.testing.assert_allclose(r.color[0], [1.0, 0.2, 0.2, 1.0])


def test_worked_directional_spot_cone_applies():
    lt = Light(position=(0, 0, -1, 0), spot_cutoff=89, spot_exponent=1,
               spot_direction=(0.866025, 0, 0.5), ambient=(1, 0, 0, 1))
    mat = Material(ambient=(1, 1, 1, 1), diffuse=(0, 0, 0, 1))
    r = one(ORIGIN, UP, [lt], mat, LightModel(ambient=(0, 0, 0, 1)))
    np.testing.assert_allclose(r.color[0], [0.5, 0, 0, 1], atol=1e-6)


def test_homogeneous_position_is_divided_by_w():
    a = Light(position=(0, 0, 4, 2), linear_attenuation=1.0)
    b = Light(position=(0, 0, 2, 1), linear_attenuation=1.0)
    P = np.array([[0.0, 0.0, 0.0]])
    np.testing.assert_allclose(one(P, UP, [a]).color, one(P, UP, [b]).color)
    assert sample_light(a, P).attenuation[0] == pytest.approx(1 / 3)


def test_shininess_zero_gives_specular_one_where_lit_even_if_n_dot_h_negative():
    # 0^0 = 1: with n·L > 0 but n·h ≤ 0 the specular factor is still 1 (measured on Mesa).
    L = _norm([1.0, 0.0, -0.2])  # grazing from behind the viewer's axis: L + V points away from n?
    n = np.array([[1.0, 0.0, 0.0]])
    lt = Light(position=(*L, 0.0))
    mat = Material(ambient=(0, 0, 0, 1), diffuse=(0, 0, 0, 1), specular=(1, 1, 1, 1), shininess=0)
    r = one(ORIGIN, n, [lt], mat, LightModel(ambient=(0, 0, 0, 1)))
    np.testing.assert_allclose(r.specular[0, :3], 1.0)
    # A face turned away from the light gets no highlight (f_i = 0).
    r = one(ORIGIN, -n, [lt], mat, LightModel(ambient=(0, 0, 0, 1)))
    np.testing.assert_allclose(r.specular[0, :3], 0.0)


def test_normals_are_not_renormalized():
    # A (0,0,0.4) normal gives n·L = 0.4 (docs/GL-SEMANTICS.md §3).
    mat = Material(ambient=(0, 0, 0, 1), diffuse=(1, 1, 1, 1))
    r = one(ORIGIN, [[0, 0, 0.4]], [Light()], mat, LightModel(ambient=(0, 0, 0, 1)))
    np.testing.assert_allclose(r.color[0, :3], 0.4)


def test_rescale_worked_value_with_short_normal():
    lt = Light(diffuse=(0.01, 1, 0, 1))
    mat = Material(ambient=(0, 0, 0, 1), diffuse=(1, 1, 1, 1))
    r = one(ORIGIN, UP, [lt], mat, LightModel(ambient=(0, 0, 0, 1)))
    np.testing.assert_allclose(r.color[0, :3], [0.01, 1, 0])
    short = one(ORIGIN, UP / 100, [lt], mat, LightModel(ambient=(0, 0, 0, 1)))
    np.testing.assert_allclose(short.color[0, :3], [0.0001, 0.01, 0])


def test_alpha_is_diffuse_alpha():
    mat = Material(diffuse=(0.8, 0.8, 0.8, 0.25), ambient=(1, 1, 1, 0.9))
    r = one(ORIGIN, UP, [Light()], mat)
    assert r.color[0, 3] == pytest.approx(0.25)


def test_two_sided_uses_back_material_and_negated_normal():
    front = Material(ambient=(0, 0, 0, 1), diffuse=(1, 0, 0, 1))
    back = Material(ambient=(0, 0, 0, 1), diffuse=(0, 0, 1, 1))
    model = LightModel(ambient=(0, 0, 0, 1), two_side=True)
    # Normal away from the light: a back face lit with −n faces the light.
    r = one(ORIGIN, [[0, 0, -1]], [Light()], front, model, back_material=back, back_facing=True)
    np.testing.assert_allclose(r.color[0], [0, 0, 1, 1])
    # Without two-sided lighting the back face keeps n and the front material.
    r = one(ORIGIN, [[0, 0, -1]], [Light()], front, LightModel(ambient=(0, 0, 0, 1)),
            back_material=back, back_facing=True)
    np.testing.assert_allclose(r.color[0], [0, 0, 0, 1])


def test_separate_specular_keeps_colours_apart():
    lt = Light(position=(0, 0, 1, 0))
    mat = Material(ambient=(0, 0, 0, 1), diffuse=(1, 0, 0, 1), specular=(1, 1, 1, 1), shininess=1)
    single = one(ORIGIN, UP, [lt], mat, LightModel(ambient=(0, 0, 0, 1)))
    sep = one(ORIGIN, UP, [lt], mat, LightModel(ambient=(0, 0, 0, 1), separate_specular=True))
    np.testing.assert_allclose(single.primary[0], [1, 1, 1, 1])
    np.testing.assert_allclose(single.secondary[0], 0)
    np.testing.assert_allclose(sep.primary[0], [1, 0, 0, 1])
    np.testing.assert_allclose(sep.secondary[0], [1, 1, 1, 0])
    np.testing.assert_allclose(sep.color[0], [1, 1, 1, 1])


def test_local_viewer_changes_half_vector():
    lt = Light(position=(0, 0, 1, 0))
    mat = Material(ambient=(0, 0, 0, 1), diffuse=(0, 0, 0, 1), specular=(1, 1, 1, 1), shininess=10)
    P = np.array([[2.0, 0.0, -2.0]])
    inf = one(P, UP, [lt], mat, LightModel(ambient=(0, 0, 0, 1)))
    loc = one(P, UP, [lt], mat, LightModel(ambient=(0, 0, 0, 1), local_viewer=True))
    np.testing.assert_allclose(inf.color[0, :3], 1.0)
    V = _norm(-P[0])
    expected = _norm(np.array([0, 0, 1.0]) + V)[2] ** 10
    np.testing.assert_allclose(loc.color[0, :3], expected)


def test_textbook_phong_reflection_vector():
    lt = Light(position=(1, 0, 1, 0))
    mat = Material(ambient=(0, 0, 0, 1), diffuse=(0, 0, 0, 1), specular=(1, 1, 1, 1), shininess=4)
    model = LightModel(ambient=(0, 0, 0, 1), specular_model="phong")
    r = one(ORIGIN, UP, [lt], mat, model)
    # R = 2(n·L)n − L with L = (1,0,1)/√2 gives R = (−1,0,1)/√2; R·V = 1/√2.
    np.testing.assert_allclose(r.specular[0, :3], (1 / math.sqrt(2)) ** 4)
    blinn = one(ORIGIN, UP, [lt], mat, LightModel(ambient=(0, 0, 0, 1)))
    np.testing.assert_allclose(blinn.specular[0, :3], math.cos(math.radians(22.5)) ** 4)


def test_terms_sum_to_the_unclamped_colour():
    lt = Light(position=(1, 2, 3, 1), ambient=(0.1, 0.2, 0.3, 1), linear_attenuation=0.1)
    mat = Material(emission=(0.1, 0, 0, 1), specular=(0.5, 0.5, 0.5, 1), shininess=8)
    P = np.array([[0.1, 0.2, -1.0]])
    r = one(P, UP, [lt], mat)
    total = r.emission + r.ambient + r.diffuse + r.specular
    np.testing.assert_allclose(np.clip(total[0, :3], 0, 1), r.color[0, :3])
    np.testing.assert_allclose(r.emission[0, :3], [0.1, 0, 0])


def test_per_point_material_arrays():
    mats = Material(diffuse=np.array([[1, 0, 0, 1], [0, 1, 0, 1]], float),
                    ambient=(0, 0, 0, 1))
    r = shade(np.zeros((2, 3)), np.tile(UP, (2, 1)), [Light()], mats,
              LightModel(ambient=(0, 0, 0, 1)))
    np.testing.assert_allclose(r.color, [[1, 0, 0, 1], [0, 1, 0, 1]])


# ---------------------------------------------------------------------------
# Defaults (GL 2.1 Tables 2.10-2.11) and validation.


def test_gl_defaults():
    l0, l1 = Light.gl_default(0), Light.gl_default(1)
    np.testing.assert_array_equal(l0.diffuse, [1, 1, 1, 1])
    np.testing.assert_array_equal(l0.specular, [1, 1, 1, 1])
    for lt in (l0, l1):
        np.testing.assert_array_equal(lt.ambient, [0, 0, 0, 1])
        np.testing.assert_array_equal(lt.position, [0, 0, 1, 0])
        np.testing.assert_array_equal(lt.spot_direction, [0, 0, -1])
        assert (lt.spot_exponent, lt.spot_cutoff) == (0, 180)
        assert (lt.constant_attenuation, lt.linear_attenuation, lt.quadratic_attenuation) == (1, 0, 0)
    for i in range(1, 8):
        np.testing.assert_array_equal(Light.gl_default(i).diffuse, [0, 0, 0, 1])
        np.testing.assert_array_equal(Light.gl_default(i).specular, [0, 0, 0, 1])
    m = Material()
    np.testing.assert_array_equal(m.ambient, [0.2, 0.2, 0.2, 1])
    np.testing.assert_array_equal(m.diffuse, [0.8, 0.8, 0.8, 1])
    np.testing.assert_array_equal(m.specular, [0, 0, 0, 1])
    np.testing.assert_array_equal(m.emission, [0, 0, 0, 1])
    assert m.shininess == 0
    lm = LightModel()
    np.testing.assert_array_equal(lm.ambient, [0.2, 0.2, 0.2, 1])
    assert (lm.local_viewer, lm.two_side, lm.separate_specular) == (False, False, False)


@pytest.mark.parametrize(
    "kw, needle",
    [
        (dict(spot_exponent=129), "spot_exponent must be in [0, 128]"),
        (dict(spot_exponent=-1), "spot_exponent"),
        (dict(spot_cutoff=91), "spot_cutoff must be in [0, 90] or exactly 180"),
        (dict(spot_cutoff=-0.5), "spot_cutoff"),
        (dict(spot_cutoff=179.9), "spot_cutoff"),
        (dict(linear_attenuation=-0.1), "linear_attenuation must be in [0, inf]"),
        (dict(constant_attenuation=float("nan")), "constant_attenuation"),
        (dict(position=(0, 0, 1)), "position must have 4 components"),
        (dict(diffuse=(1, 1)), "diffuse must be an RGB or RGBA colour"),
        (dict(ambient=(float("nan"), 0, 0, 1)), "ambient must be finite"),
    ],
)
def test_light_validation(kw, needle):
    with pytest.raises(ValueError, match=re_escape(needle)):
        Light(**kw)


@pytest.mark.parametrize("s", [-1, 128.5, float("inf"), float("nan")])
def test_material_shininess_range(s):
    with pytest.raises(ValueError, match=re_escape("shininess must be in [0, 128]")):
        Material(shininess=s)


def test_light_model_validation():
    with pytest.raises(ValueError, match="specular_model must be 'blinn' or 'phong'"):
        LightModel(specular_model="cook")


def test_shade_shape_errors():
    with pytest.raises(ValueError, match=r"P and n must both be \(N, 3\)"):
        shade(np.zeros((2, 3)), np.zeros((3, 3)), [Light()])


def re_escape(s):
    import re

    return re.escape(s)


def test_transformed_light_follows_the_modelview():
    # T(1,2,3)·R_y(90°): position (1,0,0,1) → (1,2,2,1); direction (1,0,0) → (0,0,−1).
    c, s = 0.0, 1.0
    Ry = np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1]])
    T = np.eye(4)
    T[:3, 3] = (1, 2, 3)
    lt = Light(position=(1, 0, 0, 1), spot_direction=(1, 0, 0)).transformed(T @ Ry)
    np.testing.assert_allclose(lt.position, [1, 2, 2, 1], atol=1e-12)
    np.testing.assert_allclose(lt.spot_direction, [0, 0, -1], atol=1e-12)


# ---------------------------------------------------------------------------
# Properties (hypothesis).

unit = st.floats(-1, 1, allow_nan=False)
colour = st.tuples(*[st.floats(0, 1)] * 3, st.just(1.0))


@st.composite
def lights(draw):
    kind = draw(st.sampled_from(["directional", "point", "spot"]))
    d = np.array(draw(st.tuples(unit, unit, unit)))
    if not np.any(np.abs(d) > 1e-3):
        d = np.array([0.0, 0.0, 1.0])
    common = dict(ambient=draw(colour), diffuse=draw(colour), specular=draw(colour))
    if kind == "directional":
        return Light(position=(*d, 0.0), **common)
    p = draw(st.tuples(*[st.floats(-5, 5)] * 3))
    att = dict(constant_attenuation=draw(st.floats(0.1, 2)),
               linear_attenuation=draw(st.floats(0, 1)),
               quadratic_attenuation=draw(st.floats(0, 1)))
    if kind == "point":
        return Light(position=(*p, 1.0), **att, **common)
    return Light(position=(*p, 1.0), spot_direction=tuple(d), spot_cutoff=draw(st.floats(0, 90)),
                 spot_exponent=draw(st.floats(0, 128)), **att, **common)


materials = st.builds(
    Material,
    ambient=colour, diffuse=colour, specular=colour, emission=colour,
    shininess=st.floats(0, 128),
)
models = st.builds(LightModel, ambient=colour, local_viewer=st.booleans(), two_side=st.booleans(),
                   separate_specular=st.booleans(), specular_model=st.sampled_from(["blinn", "phong"]))


@settings(max_examples=150, deadline=None)
@given(st.lists(lights(), min_size=0, max_size=8), materials, models,
       st.tuples(*[st.floats(-3, 3)] * 3), st.tuples(unit, unit, unit), st.booleans())
def test_matches_scalar_oracle_in_range_never_nan(ls, mat, model, P, n, back):
    P = np.array(P)
    n = _norm(n) if np.linalg.norm(n) > 1e-3 else np.array([0.0, 0, 1])
    r = one(P, n, ls, mat, model, back_facing=back)
    assert np.all(np.isfinite(r.color))
    assert np.all((r.color >= 0) & (r.color <= 1))
    np.testing.assert_allclose(r.color[0], oracle(P, n, ls, mat, model, back), atol=1e-6)  # float32 results


@settings(max_examples=100, deadline=None)
@given(st.lists(lights(), min_size=0, max_size=4), materials, materials, models,
       st.tuples(*[st.floats(-3, 3)] * 3), st.tuples(unit, unit, unit), st.booleans())
def test_every_term_matches_the_reference(ls, mat, back_mat, model, P, n, back):
    """shade()'s colours and per-term sums are the reference's, term by term (float32
    results of float64 arithmetic: within a few float32 ulps of values up to ~10)."""
    P = np.array(P)
    n = _norm(n) if np.linalg.norm(n) > 1e-3 else np.array([0.0, 0, 1])
    r = one(P, n, ls, mat, model, back_facing=back, back_material=back_mat)
    ref = lit_point(P, n, ls, mat, model, back=back, back_material=back_mat)
    for got, want in ((r.color, ref.c), (r.primary, ref.c_pri), (r.secondary, ref.c_sec),
                      (r.emission, ref.emission), (r.ambient, ref.ambient),
                      (r.diffuse, ref.diffuse), (r.specular, ref.specular)):
        np.testing.assert_allclose(got[0], want, rtol=1e-6, atol=1e-6)


def _rotation(axis, angle):
    axis = _norm(axis)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    R = np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K
    M = np.eye(4)
    M[:3, :3] = R
    return M


@settings(max_examples=80, deadline=None)
@given(st.lists(lights(), min_size=1, max_size=4), materials,
       st.tuples(unit, unit, unit).filter(lambda a: np.linalg.norm(a) > 0.1),
       st.floats(0, 2 * math.pi))
def test_rotating_scene_and_lights_together_leaves_colour_unchanged(ls, mat, axis, angle):
    # Local viewer at the origin; rotating about the eye keeps every distance and angle.
    model = LightModel(local_viewer=True)
    rng = np.random.default_rng(1)
    P = rng.normal(size=(16, 3)) - [0, 0, 4]
    n = _norm_rows(rng.normal(size=(16, 3)))
    M = _rotation(axis, angle)
    before = shade(P, n, ls, mat, model).color
    after = shade(P @ M[:3, :3].T, n @ M[:3, :3].T, [lt.transformed(M) for lt in ls], mat,
                  model).color
    np.testing.assert_allclose(after, before, atol=1e-6)  # float32 results


def _norm_rows(v):
    return v / np.linalg.norm(v, axis=1, keepdims=True)


@settings(max_examples=80, deadline=None)
@given(st.floats(0.01, 4), st.floats(0, 4), st.floats(0, 4))
def test_attenuation_falls_monotonically_with_distance(k0, k1, k2):
    lt = Light(position=(0, 0, 0, 1), constant_attenuation=k0, linear_attenuation=k1,
               quadratic_attenuation=k2)
    P = np.stack([np.zeros(50), np.zeros(50), -np.linspace(0.01, 50, 50)], axis=1)
    att = sample_light(lt, P).attenuation
    assert np.all(np.diff(att) <= 0)
    if k1 > 1e-6 or k2 > 1e-6:  # strictly, where the fall-off is representable
        assert np.all(np.diff(att) < 0)


@settings(max_examples=80, deadline=None)
@given(st.floats(0, 90), st.floats(0, 128), st.tuples(unit, unit, unit))
def test_spot_factor_zero_outside_the_cone(cutoff, exponent, d):
    axis = _norm(d) if np.linalg.norm(d) > 1e-3 else np.array([0, 0, -1.0])
    lt = Light(position=(0, 0, 0, 1), spot_direction=tuple(axis), spot_cutoff=cutoff,
               spot_exponent=exponent)
    rng = np.random.default_rng(0)
    P = rng.normal(size=(200, 3))
    s = sample_light(lt, P)
    angle = np.degrees(np.arccos(np.clip(_norm_rows(P) @ axis, -1, 1)))
    outside = angle > cutoff + 1e-6
    assert np.all(s.spot[outside] == 0)
    assert np.all((s.spot >= 0) & (s.spot <= 1))


# ---------------------------------------------------------------------------
# The lane form (shade_lanes: a batch of points per call, the lights outer).


def test_power_k_is_repeated_squaring_bit_for_bit():
    """In float64 for float32 and float64 x alike, rounded once to x's type; a result below
    that type's smallest normal number is 0, never subnormal."""
    from numba import njit

    from phong.pipeline.light.lanes import power_k

    @njit
    def call(x, k):
        return power_k(x, k)

    rng = np.random.default_rng(3)
    xs = np.concatenate([[0.0, 1.0, 0.5, 1.0 + 2e-16, 0.05, 0.003], rng.uniform(0, 1.2, 40)])
    for x in xs:
        for k in range(256):
            r, y, e = 1.0, float(x), k  # the textbook loop, in Python floats
            while e:
                if e & 1:
                    r *= y
                y *= y
                e >>= 1
            assert call(float(x), k) == (r if r >= np.finfo(np.float64).tiny else 0.0), (x, k)
            x32 = np.float32(x)
            r, y, e = 1.0, float(x32), k
            while e:
                if e & 1:
                    r *= y
                y *= y
                e >>= 1
            got = call(x32, k)
            want = np.float32(r) if r >= np.finfo(np.float32).tiny else np.float32(0.0)
            assert np.float32(got) == want and np.float32(got) == got, (x32, k)
    assert {(str(sig.args[0]), str(sig.return_type)) for sig in call.nopython_signatures} == {
        ("float64", "float64"), ("float32", "float32")}


def test_power_of_a_non_integral_exponent_is_pow_never_subnormal():
    from numba import njit

    from phong.pipeline.light.lanes import power

    @njit
    def call(x, m):
        return power(x, m)

    for t in (np.float64, np.float32):
        tiny = np.finfo(t).tiny
        for x, m in ((0.5, 7.25), (0.05, 32.5), (0.9, 127.5), (0.0, 0.5), (1e-3, 120.5)):
            want = t(x) ** t(m)
            got = call(t(x), t(m))
            assert got == (want if want >= tiny else 0.0), (t, x, m, got, want)
        assert call(t(0.3), t(0.0)) == 1.0 and call(t(0.0), t(0.0)) == 1.0  # 0^0 = 1


@settings(max_examples=60, deadline=None)
@given(st.lists(lights(), min_size=0, max_size=8), models, st.integers(1, 150),
       st.integers(0, 2**32 - 1), st.booleans())
def test_a_point_lit_in_a_batch_equals_it_lit_alone(ls, model, N, seed, per_point):
    # Batches of LANE_MAX points share one call: no lane may see another's values, and a
    # batch whose shininess is partly non-integral (x^m by pow) must not change the others.
    rng = np.random.default_rng(seed)
    P = rng.uniform(-3, 3, (N, 3))
    n = rng.normal(size=(N, 3))
    back = rng.uniform(size=N) < 0.4
    if per_point:
        m = rng.choice([0.0, 1.0, 32.0, 128.0, 7.25], N)
        mat = Material(diffuse=rng.uniform(0, 1, (N, 4)), specular=(1, 1, 1, 1), shininess=m)
        singles = [Material(diffuse=mat.diffuse[i], specular=(1, 1, 1, 1), shininess=m[i])
                   for i in range(N)]
    else:
        mat = Material.plastic((0.8, 0.3, 0.2), shininess=17.0)
        singles = [mat] * N
    back_mat = Material(diffuse=(0.1, 0.9, 0.1, 1), specular=(1, 0, 0, 1), shininess=5.0)
    whole = shade(P, n, ls, mat, model, back_material=None if per_point else back_mat,
                  back_facing=back)
    for i in rng.choice(N, min(N, 12), replace=False):
        alone = shade(P[i:i + 1], n[i:i + 1], ls, singles[i], model,
                      back_material=None if per_point else back_mat, back_facing=back[i:i + 1])
        for name in ("color", "primary", "secondary", "ambient", "diffuse", "specular",
                     "emission"):
            np.testing.assert_array_equal(getattr(whole, name)[i], getattr(alone, name)[0])


@settings(max_examples=100, deadline=None)
@given(st.lists(lights(), min_size=0, max_size=8), materials, models, st.integers(0, 2**32 - 1))
def test_float32_lighting_is_float64_lighting_to_float32_rounding(ls, mat, model, seed):
    """PIXEL_PRECISION: Phong pixels are lit in float32 lanes. Away from the equation's
    discontinuities, every output agrees with float64 lighting to float32 rounding,
    amplified at most by a shininess of 128. The discontinuities: n·L = 0, where the
    highlight switches on; a spot's cone edge; n·H or R·V = 0 under a tiny exponent; and
    L = −V, where H has no direction (|L + V| underflows to 0 below ~1e-19 in float32,
    ~1e-154 in float64). Exponents are given as float32 (GL's floats): one below float32's
    range is 0 there, and 0^0 = 1 is not 0^1e-300 = 0."""
    def f32(m):
        return float(np.float32(m))

    mat = dataclasses.replace(mat, shininess=f32(mat.shininess))
    ls = [dataclasses.replace(lt, spot_exponent=f32(lt.spot_exponent)) for lt in ls]
    rng = np.random.default_rng(seed)
    P = rng.uniform(-3, 3, (70, 3))  # more than LANE_MAX: two batches
    n = _norm_rows(rng.normal(size=(70, 3)))
    back = rng.uniform(size=70) < 0.3
    exact = shade(P, n, ls, mat, model, back_facing=back)
    lit32 = shade(P, n, ls, mat, model, back_facing=back, precision=np.float32)
    # points within 1e-4 of a discontinuity (a few in a thousand) are left out: there the
    # two precisions may fall on either side
    n_used = np.where((back & model.two_side)[:, None], -n, n)
    V = _norm_rows(-P) if model.local_viewer else np.broadcast_to([0.0, 0.0, 1.0], P.shape)
    near = np.zeros(len(P), bool)
    for lt in ls:
        L = sample_light(lt, P).L
        n_dot_L = np.sum(n_used * L, axis=1)
        if model.specular_model == "blinn":
            h = np.linalg.norm(L + V, axis=1)
            near |= h < 1e-4
            with np.errstate(divide="ignore", invalid="ignore"):  # h = 0: masked above
                s = np.sum(n_used * (L + V), axis=1) / h
        else:
            s = np.sum((2 * n_dot_L[:, None] * n_used - L) * V, axis=1)
        near |= (np.abs(n_dot_L) < 1e-4) | (np.abs(s) < 1e-4)
        if lt.spot_cutoff != 180.0:
            c = -(L @ _norm(lt.spot_direction))
            near |= np.abs(c - math.cos(math.radians(lt.spot_cutoff))) < 1e-4
    for name in ("color", "primary", "secondary", "ambient", "diffuse", "specular", "emission"):
        np.testing.assert_allclose(getattr(lit32, name)[~near], getattr(exact, name)[~near],
                                   rtol=1e-4, atol=1e-5, err_msg=name)


def test_shade_precision_must_be_float32_or_float64():
    for bad in (np.float16, float, "float32", np.int32):
        with pytest.raises(ValueError, match="precision must be numpy.float64 or numpy.float32"):
            one(ORIGIN, UP, [Light()], precision=bad)
