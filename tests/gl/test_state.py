"""GL state: every lighting default read back with glGet*, set/get round trips,
integer conversions (GL 2.1 Table 2.9; Mesa's query conversions, measured)."""

import ctypes

import numpy as np
import pytest

from phong.gl.GL import *

BLACK = (0.0, 0.0, 0.0, 1.0)
WHITE = (1.0, 1.0, 1.0, 1.0)


def f32(*v):
    return np.array(v, dtype=np.float32)


# ---------------------------------------------------------------------------
# Defaults (docs/GL-SEMANTICS.md §2; GL 2.1 Tables 6.10-6.11).


@pytest.mark.parametrize("i", range(8))
def test_light_defaults(i):
    light = GL_LIGHT0 + i
    on = WHITE if i == 0 else BLACK
    np.testing.assert_array_equal(glGetLightfv(light, GL_AMBIENT), f32(*BLACK))
    np.testing.assert_array_equal(glGetLightfv(light, GL_DIFFUSE), f32(*on))
    np.testing.assert_array_equal(glGetLightfv(light, GL_SPECULAR), f32(*on))
    np.testing.assert_array_equal(glGetLightfv(light, GL_POSITION), f32(0, 0, 1, 0))
    np.testing.assert_array_equal(glGetLightfv(light, GL_SPOT_DIRECTION), f32(0, 0, -1))
    assert glGetLightfv(light, GL_SPOT_EXPONENT) == 0.0
    assert glGetLightfv(light, GL_SPOT_CUTOFF) == 180.0
    assert glGetLightfv(light, GL_CONSTANT_ATTENUATION) == 1.0
    assert glGetLightfv(light, GL_LINEAR_ATTENUATION) == 0.0
    assert glGetLightfv(light, GL_QUADRATIC_ATTENUATION) == 0.0
    assert glIsEnabled(light) == 0


@pytest.mark.parametrize("face", [GL_FRONT, GL_BACK])
def test_material_defaults(face):
    np.testing.assert_array_equal(glGetMaterialfv(face, GL_AMBIENT), f32(0.2, 0.2, 0.2, 1))
    np.testing.assert_array_equal(glGetMaterialfv(face, GL_DIFFUSE), f32(0.8, 0.8, 0.8, 1))
    np.testing.assert_array_equal(glGetMaterialfv(face, GL_SPECULAR), f32(*BLACK))
    np.testing.assert_array_equal(glGetMaterialfv(face, GL_EMISSION), f32(*BLACK))
    assert glGetMaterialfv(face, GL_SHININESS) == 0.0
    np.testing.assert_array_equal(glGetMaterialfv(face, GL_COLOR_INDEXES), f32(0, 1, 1))


def test_light_model_and_misc_defaults():
    np.testing.assert_array_equal(glGetFloatv(GL_LIGHT_MODEL_AMBIENT), f32(0.2, 0.2, 0.2, 1))
    assert glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER) == 0
    assert glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE) == 0
    assert glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL) == GL_SINGLE_COLOR
    assert glGetIntegerv(GL_SHADE_MODEL) == GL_SMOOTH
    assert glGetIntegerv(GL_COLOR_MATERIAL_FACE) == GL_FRONT_AND_BACK
    assert glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER) == GL_AMBIENT_AND_DIFFUSE
    assert glGetIntegerv(GL_MAX_LIGHTS) == 8
    assert glGetIntegerv(GL_FRONT_FACE) == GL_CCW
    assert glGetIntegerv(GL_CULL_FACE_MODE) == GL_BACK
    assert glGetIntegerv(GL_DEPTH_FUNC) == GL_LESS
    assert glGetBooleanv(GL_DEPTH_WRITEMASK) == 1
    assert glGetIntegerv(GL_MATRIX_MODE) == GL_MODELVIEW
    np.testing.assert_array_equal(glGetIntegerv(GL_VIEWPORT), [0, 0, 32, 32])
    np.testing.assert_array_equal(glGetFloatv(GL_CURRENT_COLOR), f32(1, 1, 1, 1))
    np.testing.assert_array_equal(glGetFloatv(GL_CURRENT_NORMAL), f32(0, 0, 1))
    for cap in (GL_LIGHTING, GL_DEPTH_TEST, GL_CULL_FACE, GL_NORMALIZE, GL_RESCALE_NORMAL,
                GL_COLOR_MATERIAL, GL_BLEND, GL_TEXTURE_2D):
        assert glIsEnabled(cap) == 0
    assert glIsEnabled(GL_DITHER) == 1
    assert glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH) == 32
    assert glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH) == 32  # Mesa 22.3.6 (measured)
    assert glGetString(GL_VENDOR) == b"phong"


def test_return_types_match_pyopengl():
    # Measured with PyOpenGL 3.1.10 on Mesa: scalars are NumPy scalars, vectors arrays.
    assert isinstance(glGetIntegerv(GL_SHADE_MODEL), np.int32)
    assert isinstance(glGetFloatv(GL_SHADE_MODEL), np.float32)
    assert isinstance(glGetBooleanv(GL_LIGHTING), np.uint8)
    assert isinstance(glGetLightiv(GL_LIGHT0, GL_SPOT_CUTOFF), np.int32)
    assert isinstance(glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF), np.float32)
    assert glGetFloatv(GL_LIGHT_MODEL_AMBIENT).dtype == np.float32
    assert glGetDoublev(GL_MODELVIEW_MATRIX).shape == (4, 4)
    assert glGetDoublev(GL_MODELVIEW_MATRIX).dtype == np.float64
    assert type(glIsEnabled(GL_LIGHTING)) is int
    assert type(glGetError()) is int


# ---------------------------------------------------------------------------
# Round trips.


@pytest.mark.parametrize("i", range(8))
@pytest.mark.parametrize("pname", [GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR])
def test_light_color_roundtrip(i, pname):
    glLightfv(GL_LIGHT0 + i, pname, (0.25, -0.5, 2.0, 0.75))  # not clamped on input
    np.testing.assert_array_equal(glGetLightfv(GL_LIGHT0 + i, pname), f32(0.25, -0.5, 2.0, 0.75))


@pytest.mark.parametrize("pname,value", [(GL_SPOT_EXPONENT, 128.0), (GL_SPOT_EXPONENT, 0.0),
                                         (GL_SPOT_CUTOFF, 90.0), (GL_SPOT_CUTOFF, 0.0),
                                         (GL_SPOT_CUTOFF, 180.0), (GL_SPOT_CUTOFF, 45.5),
                                         (GL_CONSTANT_ATTENUATION, 0.0),
                                         (GL_LINEAR_ATTENUATION, 2.5),
                                         (GL_QUADRATIC_ATTENUATION, 0.125)])
def test_light_scalar_roundtrip(pname, value):
    glLightf(GL_LIGHT3, pname, value)
    assert glGetLightfv(GL_LIGHT3, pname) == np.float32(value)
    glLightfv(GL_LIGHT4, pname, [value])
    assert glGetLightfv(GL_LIGHT4, pname) == np.float32(value)


@pytest.mark.parametrize("face", [GL_FRONT, GL_BACK, GL_FRONT_AND_BACK])
def test_material_roundtrip(face):
    glMaterialfv(face, GL_AMBIENT, (0.1, 0.2, 0.3, 0.4))
    glMaterialfv(face, GL_DIFFUSE, [0.5, 0.6, 0.7, 0.8])
    glMaterialfv(face, GL_SPECULAR, np.array([0.9, 1.0, 1.5, 1.0]))
    glMaterialfv(face, GL_EMISSION, (GLfloat * 4)(0.05, 0.0, 0.0, 1.0))
    glMaterialf(face, GL_SHININESS, 77.0)
    glMaterialfv(face, GL_COLOR_INDEXES, (3, 4, 5))
    faces = {GL_FRONT: [GL_FRONT], GL_BACK: [GL_BACK], GL_FRONT_AND_BACK: [GL_FRONT, GL_BACK]}
    for f in faces[face]:
        np.testing.assert_array_equal(glGetMaterialfv(f, GL_AMBIENT), f32(0.1, 0.2, 0.3, 0.4))
        np.testing.assert_array_equal(glGetMaterialfv(f, GL_DIFFUSE), f32(0.5, 0.6, 0.7, 0.8))
        np.testing.assert_array_equal(glGetMaterialfv(f, GL_SPECULAR), f32(0.9, 1.0, 1.5, 1.0))
        np.testing.assert_array_equal(glGetMaterialfv(f, GL_EMISSION), f32(0.05, 0, 0, 1))
        assert glGetMaterialfv(f, GL_SHININESS) == 77.0
        np.testing.assert_array_equal(glGetMaterialfv(f, GL_COLOR_INDEXES), f32(3, 4, 5))
    others = {GL_FRONT: [GL_BACK], GL_BACK: [GL_FRONT], GL_FRONT_AND_BACK: []}[face]
    for f in others:
        np.testing.assert_array_equal(glGetMaterialfv(f, GL_AMBIENT), f32(0.2, 0.2, 0.2, 1))


def test_ambient_and_diffuse_sets_both():
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.3, 0.4, 0.5, 1))
    np.testing.assert_array_equal(glGetMaterialfv(GL_FRONT, GL_AMBIENT), f32(0.3, 0.4, 0.5, 1))
    np.testing.assert_array_equal(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), f32(0.3, 0.4, 0.5, 1))
    glMaterial(GL_BACK, GL_SHININESS, 12)  # PyOpenGL's dispatcher
    glMaterial(GL_BACK, GL_DIFFUSE, (0, 1, 0, 1))
    assert glGetMaterialfv(GL_BACK, GL_SHININESS) == 12
    np.testing.assert_array_equal(glGetMaterialfv(GL_BACK, GL_DIFFUSE), f32(0, 1, 0, 1))


def test_light_model_roundtrip():
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.1, 0.2, 0.3, 1.0))
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE)
    glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 1.0)
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
    np.testing.assert_array_equal(glGetFloatv(GL_LIGHT_MODEL_AMBIENT), f32(0.1, 0.2, 0.3, 1))
    assert glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER) == 1
    assert glGetIntegerv(GL_LIGHT_MODEL_TWO_SIDE) == 1
    assert glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL) == GL_SEPARATE_SPECULAR_COLOR
    glLightModeliv(GL_LIGHT_MODEL_TWO_SIDE, [0])
    assert glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE) == 0


def test_shading_facing_and_color_material_roundtrip():
    for mode in (GL_FLAT, GL_PHONG_WIN, GL_SMOOTH):
        glShadeModel(mode)
        assert glGetIntegerv(GL_SHADE_MODEL) == mode
    glFrontFace(GL_CW)
    glCullFace(GL_FRONT_AND_BACK)
    glColorMaterial(GL_BACK, GL_SPECULAR)
    assert glGetIntegerv(GL_FRONT_FACE) == GL_CW
    assert glGetIntegerv(GL_CULL_FACE_MODE) == GL_FRONT_AND_BACK
    assert glGetIntegerv(GL_COLOR_MATERIAL_FACE) == GL_BACK
    assert glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER) == GL_SPECULAR


@pytest.mark.parametrize("cap", [GL_LIGHTING, GL_LIGHT7, GL_DEPTH_TEST, GL_CULL_FACE,
                                 GL_NORMALIZE, GL_RESCALE_NORMAL, GL_COLOR_MATERIAL,
                                 GL_AUTO_NORMAL, GL_BLEND, GL_TEXTURE_2D, GL_FOG])
def test_enable_disable(cap):
    glEnable(cap)
    assert glIsEnabled(cap) == 1 and glGetBooleanv(cap) == 1
    glDisable(cap)
    assert glIsEnabled(cap) == 0


def test_frame_state_roundtrip():
    glClearColor(0.2, 0.4, 0.6, 1.0)
    np.testing.assert_array_equal(glGetFloatv(GL_COLOR_CLEAR_VALUE), f32(0.2, 0.4, 0.6, 1))
    # Mesa maps colour-like values for integer queries (measured).
    np.testing.assert_array_equal(glGetIntegerv(GL_COLOR_CLEAR_VALUE),
                                  [429496735, 858993471, 1288490239, 2147483647])
    glClearDepth(2.0)  # clamped to [0, 1]
    assert glGetDoublev(GL_DEPTH_CLEAR_VALUE) == 1.0
    glDepthFunc(GL_LEQUAL)
    glDepthMask(GL_FALSE)
    glViewport(1, 2, 30, 20)
    glDepthRange(0.25, 0.75)
    assert glGetIntegerv(GL_DEPTH_FUNC) == GL_LEQUAL
    assert glGetBooleanv(GL_DEPTH_WRITEMASK) == 0
    np.testing.assert_array_equal(glGetIntegerv(GL_VIEWPORT), [1, 2, 30, 20])
    np.testing.assert_array_equal(glGetFloatv(GL_DEPTH_RANGE), f32(0.25, 0.75))


# ---------------------------------------------------------------------------
# Integer forms (docs/GL-SEMANTICS.md §6; GL 2.1 Table 2.9, measured on Mesa 22.3.6).

IMAX = 2**31 - 1


def test_integer_light_colours_map_to_unit_range():
    glLightiv(GL_LIGHT1, GL_DIFFUSE, (IMAX, 2**30 - 1, -(2**31), 0))
    v = glGetLightfv(GL_LIGHT1, GL_DIFFUSE)
    expected = [(2 * c + 1) / (2**32 - 1) for c in (IMAX, 2**30 - 1, -(2**31), 0)]
    np.testing.assert_allclose(v, expected, rtol=1e-6)
    assert v[0] == 1.0 and v[2] == -1.0
    np.testing.assert_allclose(v[1], 0.5, atol=1e-6)


def test_integer_position_and_scalars_are_direct():
    glLightiv(GL_LIGHT1, GL_POSITION, (1, 2, 3, 4))
    np.testing.assert_array_equal(glGetLightfv(GL_LIGHT1, GL_POSITION), f32(1, 2, 3, 4))
    glLighti(GL_LIGHT1, GL_SPOT_CUTOFF, 45)
    assert glGetLightfv(GL_LIGHT1, GL_SPOT_CUTOFF) == 45.0
    glMateriali(GL_FRONT, GL_SHININESS, 7)
    assert glGetMaterialfv(GL_FRONT, GL_SHININESS) == 7.0


def test_integer_material_and_light_model():
    glMaterialiv(GL_FRONT, GL_AMBIENT, (IMAX, 0, -(2**31), IMAX))
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_AMBIENT),
                               [1.0, 1 / (2**32 - 1), -1.0, 1.0], rtol=1e-6)
    glLightModeliv(GL_LIGHT_MODEL_AMBIENT, (IMAX, IMAX, IMAX, IMAX))
    np.testing.assert_array_equal(glGetFloatv(GL_LIGHT_MODEL_AMBIENT), f32(1, 1, 1, 1))


def test_integer_queries_as_mesa():
    # Mesa: colours -> (GLint)(2147483647.0 * f); positions/cutoff truncated;
    # shininess and colour indexes rounded (all measured).
    np.testing.assert_array_equal(glGetLightiv(GL_LIGHT0, GL_DIFFUSE), [IMAX] * 4)
    np.testing.assert_array_equal(glGetMaterialiv(GL_FRONT, GL_AMBIENT),
                                  [429496735, 429496735, 429496735, IMAX])
    glLightfv(GL_LIGHT1, GL_POSITION, (1.6, 2.5, -3.5, -0.5))
    np.testing.assert_array_equal(glGetLightiv(GL_LIGHT1, GL_POSITION), [1, 2, -3, 0])
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 45.6)
    assert glGetLightiv(GL_LIGHT1, GL_SPOT_CUTOFF) == 45
    glMaterialf(GL_BACK, GL_SHININESS, 7.6)
    assert glGetMaterialiv(GL_BACK, GL_SHININESS) == 8
    glMaterialfv(GL_BACK, GL_COLOR_INDEXES, (1.6, 2.5, 3.5))
    np.testing.assert_array_equal(glGetMaterialiv(GL_BACK, GL_COLOR_INDEXES), [2, 3, 4])
    glMaterialfv(GL_BACK, GL_DIFFUSE, (-0.5, 2.0, 0.3, 0.4))
    np.testing.assert_array_equal(glGetMaterialiv(GL_BACK, GL_DIFFUSE),
                                  [-1073741823, -(2**31), 644245119, 858993471])


@pytest.mark.parametrize("fn,args,expected", [
    (glColor3ub, (255, 128, 0), (1.0, 128 / 255, 0.0, 1.0)),
    (glColor3b, (127, -128, 64), (1.0, -1.0, 129 / 255, 1.0)),
    (glColor3s, (32767, -32768, 0), (1.0, -1.0, 1 / 65535, 1.0)),
    (glColor3i, (IMAX, -(2**31), 0), (1.0, -1.0, 1 / (2**32 - 1), 1.0)),
    (glColor4us, (65535, 32768, 0, 1), (1.0, 32768 / 65535, 0.0, 1 / 65535)),
    (glColor3ui, (2**32 - 1, 2**31, 0), (1.0, 2**31 / (2**32 - 1), 0.0, 1.0)),
    (glColor4f, (2.0, -1.0, 0.5, 0.25), (2.0, -1.0, 0.5, 0.25)),
    (glColor3d, (0.1, 0.2, 0.3), (0.1, 0.2, 0.3, 1.0)),
])
def test_color_integer_mapping(fn, args, expected):
    fn(*args)
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_COLOR), expected, rtol=1e-6, atol=1e-9)
    vector = globals()[fn.__name__ + "v"]
    glColor4f(0, 0, 0, 0)
    vector(args)
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_COLOR), expected, rtol=1e-6, atol=1e-9)


def test_color_dispatchers_and_normals():
    glColor(0.5, 0.25, 1.0)
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_COLOR), (0.5, 0.25, 1, 1))
    glColor((0.1, 0.2, 0.3, 0.4))
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_COLOR), (0.1, 0.2, 0.3, 0.4), rtol=1e-6)
    glNormal3b(127, -128, 64)
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_NORMAL), (1, -1, 129 / 255), rtol=1e-6)
    glNormal3fv(np.array([0.0, 0.4, 0.0]))
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_NORMAL), (0, 0.4, 0), rtol=1e-6)
    glNormal(1, 2, 3)
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_NORMAL), (1, 2, 3))


def test_ctypes_and_numpy_params():
    glLightfv(GL_LIGHT2, GL_SPECULAR, (ctypes.c_float * 4)(0.1, 0.2, 0.3, 0.4))
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT2, GL_SPECULAR), (0.1, 0.2, 0.3, 0.4),
                               rtol=1e-6)
    glLightfv(GL_LIGHT2, GL_AMBIENT, np.array([[0.5, 0.5], [0.5, 1.0]]))
    np.testing.assert_array_equal(glGetLightfv(GL_LIGHT2, GL_AMBIENT), f32(0.5, 0.5, 0.5, 1))
    glLight(GL_LIGHT2, GL_DIFFUSE, [0.0, 1.0, 0.0, 1.0])  # PyOpenGL alias of glLightfv
    np.testing.assert_array_equal(glGetLightfv(GL_LIGHT2, GL_DIFFUSE), f32(0, 1, 0, 1))


@pytest.mark.parametrize("call, args", [
    (glLightf, (GL_LIGHT0, GL_AMBIENT, 0.5)), (glLighti, (GL_LIGHT0, GL_POSITION, 1)),
    (glLightModelf, (GL_LIGHT_MODEL_AMBIENT, 0.5)), (glMaterialf, (GL_FRONT, GL_DIFFUSE, 0.5)),
    (glMateriali, (GL_BACK, GL_AMBIENT_AND_DIFFUSE, 1)),
])
def test_scalar_form_with_vector_pname_is_invalid_enum(call, args):
    # GL 2.1 §2.14.2: the non-vector forms take single-valued pnames only (Mesa's
    # glLightf stores (param, 0, 0, 0) and its glMaterialf reads uninitialised memory:
    # a documented deviation, docs/GL-SEMANTICS.md §9).
    before = (glGetLightfv(GL_LIGHT0, GL_AMBIENT), glGetFloatv(GL_LIGHT_MODEL_AMBIENT),
              glGetMaterialfv(GL_FRONT, GL_DIFFUSE))
    with pytest.raises(GLError) as e:
        call(*args)
    assert e.value.err == GL_INVALID_ENUM
    after = (glGetLightfv(GL_LIGHT0, GL_AMBIENT), glGetFloatv(GL_LIGHT_MODEL_AMBIENT),
             glGetMaterialfv(GL_FRONT, GL_DIFFUSE))
    for a, b in zip(before, after, strict=True):
        np.testing.assert_array_equal(a, b)


# ---------------------------------------------------------------------------
# Eye-space capture (docs/GL-SEMANTICS.md §3).


def test_light_position_and_direction_captured_in_eye_space():
    glMatrixMode(GL_MODELVIEW)
    glTranslatef(1, 2, 3)
    glRotatef(90, 0, 1, 0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 0, 0, 1))
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, (1, 0, 0))
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT0, GL_POSITION), (1, 2, 2, 1), atol=1e-6)
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT0, GL_SPOT_DIRECTION), (0, 0, -1),
                               atol=1e-6)
    glLoadIdentity()  # later modelview changes do not move the light
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT0, GL_POSITION), (1, 2, 2, 1), atol=1e-6)


def test_spot_direction_uses_upper_3x3_not_inverse_transpose():
    glScalef(2, 1, 1)
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, (1, 1, 0))
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT1, GL_SPOT_DIRECTION), (2, 1, 0))


# ---------------------------------------------------------------------------
# Colour material tracking (docs/GL-SEMANTICS.md §6, measured on Mesa).


def test_color_material_tracking():
    glColor4f(0.5, 0.6, 0.7, 1)
    glEnable(GL_COLOR_MATERIAL)  # current colour applied at once
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_AMBIENT), (0.5, 0.6, 0.7, 1))
    np.testing.assert_allclose(glGetMaterialfv(GL_BACK, GL_DIFFUSE), (0.5, 0.6, 0.7, 1))
    glColorMaterial(GL_FRONT, GL_DIFFUSE)
    glColor4f(0.9, 0.9, 0.9, 1)
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), (0.9, 0.9, 0.9, 1))
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_AMBIENT), (0.5, 0.6, 0.7, 1))
    np.testing.assert_allclose(glGetMaterialfv(GL_BACK, GL_DIFFUSE), (0.5, 0.6, 0.7, 1))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.3, 0.3, 0.3, 1))  # tracked: ignored
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), (0.9, 0.9, 0.9, 1))
    glMaterialfv(GL_FRONT, GL_AMBIENT, (0.4, 0.4, 0.4, 1))  # untracked: set
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_AMBIENT), (0.4, 0.4, 0.4, 1))
    glDisable(GL_COLOR_MATERIAL)
    glColor4f(0.1, 0.1, 0.1, 1)
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), (0.9, 0.9, 0.9, 1))
