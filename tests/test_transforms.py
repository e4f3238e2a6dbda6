"""GL matrices: the spec's formulas by hand, docs/GL-SEMANTICS.md §3/§5 values, Mesa's own matrices."""

import json
import math
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from phong.transforms import (
    frustum,
    look_at,
    normal_matrix,
    ortho,
    perspective,
    rotate,
    scale,
    transform_normals,
    transform_points,
    translate,
    viewport,
)


def ndc(M, p):
    """Clip M @ (p, 1) divided by w."""
    c = transform_points(M, np.atleast_2d(p))
    return c[:, :3] / c[:, 3:]


# ---------------------------------------------------------------------------
# Modelling transforms.


def test_translate_scale_forms():
    expected = np.eye(4)
    expected[:3, 3] = (1, 2, 3)
    np.testing.assert_array_equal(translate(1, 2, 3), expected)
    np.testing.assert_array_equal(translate((1, 2, 3)), expected)
    np.testing.assert_array_equal(scale(2), np.diag([2.0, 2, 2, 1]))
    np.testing.assert_array_equal(scale(2, 3, 4), np.diag([2.0, 3, 4, 1]))
    np.testing.assert_array_equal(scale([2, 3, 4]), np.diag([2.0, 3, 4, 1]))


def test_rotate_quarter_turns_are_counter_clockwise():
    # Right-handed: about z, x → y; about y, z → x and x → −z; about x, y → z.
    np.testing.assert_allclose(rotate(90, 0, 0, 1)[:3, :3] @ [1, 0, 0], [0, 1, 0], atol=1e-15)
    np.testing.assert_allclose(rotate(90, 0, 1, 0)[:3, :3] @ [1, 0, 0], [0, 0, -1], atol=1e-15)
    np.testing.assert_allclose(rotate(90, 0, 1, 0)[:3, :3] @ [0, 0, 1], [1, 0, 0], atol=1e-15)
    np.testing.assert_allclose(rotate(90, 1, 0, 0)[:3, :3] @ [0, 1, 0], [0, 0, 1], atol=1e-15)


def test_rotate_normalizes_its_axis():
    np.testing.assert_allclose(rotate(30, 0, 0, 5), rotate(30, (0, 0, 1)))
    c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
    np.testing.assert_allclose(rotate(30, 0, 0, 5)[:2, :2], [[c, -s], [s, c]])


def test_gl_lighting_section_3_modelview_example():
    """T(1,2,3)·R_y(90°): position (1,0,0,1) → (1,2,2,1); direction (1,0,0) → (0,0,−1)."""
    M = translate(1, 2, 3) @ rotate(90, 0, 1, 0)
    np.testing.assert_allclose(M @ [1, 0, 0, 1], [1, 2, 2, 1], atol=1e-15)
    np.testing.assert_allclose(M[:3, :3] @ [1, 0, 0], [0, 0, -1], atol=1e-15)
    np.testing.assert_allclose(transform_points(M, [[1, 0, 0]]), [[1, 2, 2, 1]], atol=1e-15)


@settings(max_examples=100, deadline=None)
@given(st.floats(-720, 720), arrays(np.float64, 3, elements=st.floats(-10, 10)))
def test_rotate_is_a_proper_rotation_fixing_its_axis(angle, axis):
    assume(np.linalg.norm(axis) > 1e-3)
    R = rotate(angle, axis)[:3, :3]
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
    assert abs(np.linalg.det(R) - 1.0) < 1e-12
    np.testing.assert_allclose(R @ axis, axis, atol=1e-9)
    np.testing.assert_allclose(rotate(-angle, axis)[:3, :3], R.T, atol=1e-12)


# ---------------------------------------------------------------------------
# Viewing and projection, against the GL reference pages' matrices written out.


def test_look_at_down_minus_x_by_hand():
    # eye (1,0,0) → origin: f = (−1,0,0), s = f × up = (0,0,−1), u = s × f = (0,1,0).
    expected = np.array([[0, 0, -1, 0], [0, 1, 0, 0], [1, 0, 0, -1], [0, 0, 0, 1]], float)
    np.testing.assert_allclose(look_at((1, 0, 0), (0, 0, 0), (0, 1, 0)), expected, atol=1e-15)


def test_look_at_default_view_is_a_translation():
    np.testing.assert_allclose(look_at((0, 0, 5), (0, 0, 0), (0, 1, 0)), translate(0, 0, -5))


@settings(max_examples=100, deadline=None)
@given(*(arrays(np.float64, 3, elements=st.floats(-10, 10)) for _ in range(3)))
def test_look_at_puts_the_eye_at_the_origin_looking_down_minus_z(eye, target, up):
    f = target - eye
    assume(np.linalg.norm(f) > 1e-3 and np.linalg.norm(up) > 1e-3)
    assume(np.linalg.norm(np.cross(f / np.linalg.norm(f), up / np.linalg.norm(up))) > 1e-3)
    V = look_at(eye, target, up)
    np.testing.assert_allclose(V @ [*eye, 1], [0, 0, 0, 1], atol=1e-9)
    t = V @ [*target, 1]
    np.testing.assert_allclose(t[:3], [0, 0, -np.linalg.norm(f)], atol=1e-9)
    u = V[:3, :3] @ up  # up lands in the upper half of the yz plane
    assert abs(u[0]) < 1e-9 and u[1] > 0
    np.testing.assert_allclose(V[:3, :3] @ V[:3, :3].T, np.eye(3), atol=1e-12)


def test_perspective_by_hand():
    # fovy 90° → cot 45° = 1; (f+n)/(n−f) = 4/−2 = −2, 2fn/(n−f) = 6/−2 = −3.
    expected = np.array([[0.5, 0, 0, 0], [0, 1, 0, 0], [0, 0, -2, -3], [0, 0, -1, 0]], float)
    np.testing.assert_allclose(perspective(90, 2, 1, 3), expected, atol=1e-15)
    np.testing.assert_allclose(frustum(-2, 2, -1, 1, 1, 3), expected, atol=1e-15)


def test_perspective_maps_the_frustum_to_the_ndc_cube():
    P = perspective(60, 1.5, 0.5, 20)
    h = math.tan(math.radians(30))
    for z in (0.5, 20):
        corners = [(sx * 1.5 * h * z, sy * h * z, -z) for sx in (-1, 1) for sy in (-1, 1)]
        zn = -1 if z == 0.5 else 1
        expected = [(sx, sy, zn) for sx in (-1, 1) for sy in (-1, 1)]
        np.testing.assert_allclose(ndc(P, corners), expected, atol=1e-12)


def test_asymmetric_frustum_corners():
    l, r, b, t, n, f = -0.7, 0.4, -0.2, 0.5, 0.5, 9.0
    F = frustum(l, r, b, t, n, f)
    near = [(x, y, -n) for x in (l, r) for y in (b, t)]
    far = [(x * f / n, y * f / n, -f) for x in (l, r) for y in (b, t)]
    sq = [(x, y) for x in (-1, 1) for y in (-1, 1)]
    np.testing.assert_allclose(ndc(F, near), [(*c, -1) for c in sq], atol=1e-12)
    np.testing.assert_allclose(ndc(F, far), [(*c, 1) for c in sq], atol=1e-12)


def test_ortho_maps_its_box_to_the_ndc_cube():
    O = ortho(-3, 2, -1, 4, -2, 7)
    box = [(x, y, -z) for x in (-3, 2) for y in (-1, 4) for z in (-2, 7)]
    cube = [(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
    np.testing.assert_allclose(ndc(O, box), cube, atol=1e-12)
    np.testing.assert_array_equal(O[3], [0, 0, 0, 1])


def test_viewport_maps_ndc_to_window():
    W = viewport(10, 20, 640, 480, 0.25, 0.75)
    pts = transform_points(W, [[-1, -1, -1], [1, 1, 1], [0, 0, 0]])
    np.testing.assert_allclose(pts, [[10, 20, 0.25, 1], [650, 500, 0.75, 1], [330, 260, 0.5, 1]])
    # Default depth range: z_w = (z_ndc + 1) / 2 (docs/GL-SEMANTICS.md §4).
    np.testing.assert_allclose(transform_points(viewport(0, 0, 4, 4), [[0, 0, 0.5]])[0, 2], 0.75)


# ---------------------------------------------------------------------------
# Normals.


def test_gl_lighting_section_5_normal_matrix():
    """M = diag(2,1,1), n = (1,1,0)/√2 → normalize(M^-T n) = (1,2,0)/√5."""
    n = np.array([[1, 1, 0]]) / math.sqrt(2)
    out = transform_normals(scale(2, 1, 1), n, normalize=True)
    np.testing.assert_allclose(out, [[1 / math.sqrt(5), 2 / math.sqrt(5), 0]])
    np.testing.assert_allclose(normal_matrix(scale(2, 1, 1)), np.diag([0.5, 1, 1]))


def test_normals_are_not_renormalized_by_default():
    # docs/GL-SEMANTICS.md §5: under glScalef(100,100,100) a unit normal comes out 100× too short.
    out = transform_normals(scale(100), [[0, 0, 1]])
    np.testing.assert_allclose(out, [[0, 0, 0.01]])


def test_normal_matrix_of_a_rigid_motion_is_its_rotation():
    M = translate(4, -1, 2) @ rotate(33, 1, -2, 0.5)
    np.testing.assert_allclose(normal_matrix(M), M[:3, :3], atol=1e-12)


@settings(max_examples=100, deadline=None)
@given(arrays(np.float64, (4, 4), elements=st.floats(-5, 5)),
       arrays(np.float64, 3, elements=st.floats(-1, 1)),
       arrays(np.float64, 3, elements=st.floats(-1, 1)))
def test_transformed_normals_stay_perpendicular_to_transformed_tangents(M, a, b):
    assume(abs(np.linalg.det(M[:3, :3])) > 1e-2)
    n = np.cross(a, b)  # ⟂ a and b
    n2 = transform_normals(M, n[None])[0]
    for tangent in (a, b):
        t2 = M[:3, :3] @ tangent
        assert abs(n2 @ t2) <= 1e-9 * (1 + np.linalg.norm(n2) * np.linalg.norm(t2))


def test_singular_modelview():
    flat = scale(1, 1, 0)
    with pytest.raises(ValueError, match="modelview"):
        normal_matrix(flat)
    with pytest.raises(ValueError, match="modelview"):
        transform_normals(flat, [[0, 0, 1]])
    np.testing.assert_array_equal(normal_matrix(flat, singular="identity"), np.eye(3))
    # Scale-relative: a tiny but regular matrix is not singular.
    np.testing.assert_allclose(normal_matrix(scale(1e-9)), np.eye(3) * 1e9)


# ---------------------------------------------------------------------------
# Validation: a ValueError naming the parameter.


@pytest.mark.parametrize("call, match", [
    (lambda: perspective(60, 1, 0, 10), "near"),
    (lambda: perspective(60, 1, -1, 10), "near"),
    (lambda: perspective(60, 1, 1, 0), "far"),
    (lambda: perspective(60, 1, 2, 2), "near and far"),
    (lambda: perspective(0, 1, 1, 10), "fovy_deg"),
    (lambda: perspective(180, 1, 1, 10), "fovy_deg"),
    (lambda: perspective(60, 0, 1, 10), "aspect"),
    (lambda: perspective(60, 1, 1, math.inf), "far"),
    (lambda: frustum(1, 1, -1, 1, 1, 10), "left and right"),
    (lambda: frustum(-1, 1, 2, 2, 1, 10), "bottom and top"),
    (lambda: frustum(-1, 1, -1, 1, 0, 10), "near"),
    (lambda: frustum(-1, 1, -1, 1, 1, -10), "far"),
    (lambda: ortho(0, 0, -1, 1, -1, 1), "left and right"),
    (lambda: ortho(-1, 1, -1, 1, 3, 3), "near and far"),
    (lambda: ortho(-1, 1, -1, 1, float("nan"), 3), "near"),
    (lambda: look_at((0, 0, 5), (0, 0, 0), (0, 0, 0)), "up"),
    (lambda: look_at((0, 0, 5), (0, 0, 0), (0, 0, 2)), "up"),
    (lambda: look_at((1, 2, 3), (1, 2, 3), (0, 1, 0)), "eye and target"),
    (lambda: look_at((0, 0), (0, 0, 0), (0, 1, 0)), "eye"),
    (lambda: rotate(30, 0, 0, 0), "axis"),
    (lambda: rotate(30, 0, 1), "axis"),
    (lambda: translate(1, 2), "translation"),
    (lambda: scale(float("nan")), "scale"),
    (lambda: viewport(0, 0, -1, 10), "width"),
    (lambda: viewport(0, 0, 10, -1), "height"),
    (lambda: viewport(0, 0, 10, 10, -0.5, 1), "near"),
    (lambda: viewport(0, 0, 10, 10, 0, 2), "far"),
    (lambda: normal_matrix(np.eye(3)), "modelview"),
    (lambda: transform_points(np.eye(4), np.zeros((3, 2))), "P"),
])
def test_invalid_arguments(call, match):
    with pytest.raises(ValueError, match=match):
        call()


# ---------------------------------------------------------------------------
# Mesa's own matrices (headless llvmpipe through EGL surfaceless), when available.

_MESA_SCRIPT = textwrap.dedent("""
    import ctypes, json, os
    os.environ["PYOPENGL_PLATFORM"] = "egl"
    from OpenGL import EGL, GL, GLU
    get = EGL.eglGetProcAddress(b"eglGetPlatformDisplayEXT")
    fn = ctypes.CFUNCTYPE(ctypes.c_void_p, ctypes.c_uint, ctypes.c_void_p, ctypes.c_void_p)
    dpy = ctypes.cast(fn(get)(0x31DD, None, None), EGL.EGLDisplay)  # PLATFORM_SURFACELESS_MESA
    assert EGL.eglInitialize(dpy, None, None)
    EGL.eglBindAPI(EGL.EGL_OPENGL_API)
    attrs = (EGL.EGLint * 3)(EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT, EGL.EGL_NONE)
    cfg, n = EGL.EGLConfig(), EGL.EGLint()
    EGL.eglChooseConfig(dpy, attrs, ctypes.pointer(cfg), 1, ctypes.pointer(n))
    ctx = EGL.eglCreateContext(dpy, cfg, EGL.EGL_NO_CONTEXT, None)
    assert EGL.eglMakeCurrent(dpy, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, ctx)
    out = {}
    GL.glMatrixMode(GL.GL_MODELVIEW)
    for name, calls in [
        ("look_at", lambda: GLU.gluLookAt(1, 2, 3, -0.5, 0.25, 0.0, 0.2, 1.0, -0.1)),
        ("perspective", lambda: GLU.gluPerspective(37.0, 1.6, 0.3, 42.0)),
        ("frustum", lambda: GL.glFrustum(-0.7, 0.4, -0.2, 0.5, 0.5, 9.0)),
        ("ortho", lambda: GL.glOrtho(-3, 2, -1, 4, -2, 7)),
        ("rotate", lambda: GL.glRotated(33.0, 1, -2, 0.5)),
        ("trs", lambda: (GL.glTranslated(1, 2, 3), GL.glRotated(90, 0, 1, 0),
                         GL.glScaled(2, 0.5, 3))),
    ]:
        GL.glLoadIdentity()
        calls()
        out[name] = GL.glGetDoublev(GL.GL_MODELVIEW_MATRIX).tolist()
    print(json.dumps(out))
""")


@pytest.fixture(scope="module")
def mesa_matrices():
    env = dict(os.environ, PYOPENGL_PLATFORM="egl")
    try:
        run = subprocess.run([sys.executable, "-c", _MESA_SCRIPT], capture_output=True,
                             text=True, timeout=60, env=env)
    except subprocess.TimeoutExpired:
        pytest.fail("Mesa EGL context timed out (60 s)", pytrace=False)
    if run.returncode != 0:
        pytest.fail(f"no headless Mesa GL here: {run.stderr.strip().splitlines()[-1:]}",
                    pytrace=False)
    # glGetDoublev returns column-major storage: reshaped, it is the transpose.
    return {k: np.array(v).T for k, v in json.loads(run.stdout).items()}


@pytest.mark.parametrize("name, ours", [
    ("look_at", lambda: look_at((1, 2, 3), (-0.5, 0.25, 0.0), (0.2, 1.0, -0.1))),
    ("perspective", lambda: perspective(37.0, 1.6, 0.3, 42.0)),
    ("frustum", lambda: frustum(-0.7, 0.4, -0.2, 0.5, 0.5, 9.0)),
    ("ortho", lambda: ortho(-3, 2, -1, 4, -2, 7)),
    ("rotate", lambda: rotate(33.0, 1, -2, 0.5)),
    ("trs", lambda: translate(1, 2, 3) @ rotate(90, 0, 1, 0) @ scale(2, 0.5, 3)),
])
def test_matches_mesa(mesa_matrices, name, ours):
    # Mesa keeps matrices in float32.
    np.testing.assert_allclose(ours(), mesa_matrices[name], rtol=1e-6, atol=1e-6)
