"""The Mesa reference itself: checked against hand-computed values before phong is compared.

Expected values are computed here from the GL 2.1 equation (docs/GL-SEMANTICS.md §1, §5),
never read back from phong.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from phong.reference import mesa


def _unit(v) -> np.ndarray:
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


def _big_triangle(GL, normal=(0.0, 0.0, 1.0), z=0.0) -> None:
    """A triangle covering the whole [-1,1]² viewport (identity matrices)."""
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glNormal3f(*normal)
    GL.glVertex3f(-1, -1, z)
    GL.glVertex3f(3, -1, z)
    GL.glVertex3f(-1, 3, z)
    GL.glEnd()


def test_renderer_is_llvmpipe_compatibility(mesa_ok):
    info = mesa.info()
    assert "llvmpipe" in info["renderer"]
    assert "Compatibility Profile" in info["version"]
    print(f"reference: {mesa_ok}, EGL {info['egl']}")


def test_lit_triangle_centre_pixel_is_hand_computed(reference):
    """docs/GL-SEMANTICS.md §5: light 0 at (1,1,1,0), specular white, shininess 50, n = +z."""

    def draw(GL, GLU, GLUT):
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1, 1, 1, 0))
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (1, 1, 1, 1))
        GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 50)
        _big_triangle(GL)

    rgba, _ = reference.render(draw)
    L = _unit([1, 1, 1])
    h = _unit(L + [0, 0, 1])
    c = 0.2 * 0.2 + 0.8 * L[2] + h[2] ** 50          # = 0.5045
    assert abs(c - 0.5045) < 1e-4
    expected = round(255 * c)
    assert rgba[32, 32].tolist() == [expected, expected, expected, 255]


@pytest.mark.parametrize("shininess", [0.0, 1.0, 10.0, 50.0, 128.0])
def test_specular_power_across_range(reference, shininess):
    """Specular only, n = (0, 0.3, 1) unnormalized: c = (n·h)^s with 0^0 = 1."""
    n = np.array([0.0, 0.3, 1.0])

    def draw(GL, GLU, GLUT):
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1, 1, 1, 0))
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (0, 0, 0, 1))
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (1, 1, 1, 1))
        GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, shininess)
        _big_triangle(GL, normal=n)

    rgba, _ = reference.render(draw)
    h = _unit(_unit([1, 1, 1]) + [0, 0, 1])
    c = 1.0 if shininess == 0 else min(1.0, max(float(n @ h), 0.0) ** shininess)
    assert abs(int(rgba[32, 32, 0]) - 255 * c) <= 0.5 + 1e-9


def test_spot_scales_light_ambient(reference):
    """§5: three spots, ambient-only material; inside the red cone only -> (1.0, 0.2, 0.2)."""
    cones = [((1, 0, 0, 1), (0.0, 0.0)), ((0, 1, 0, 1), (0.9, 0.9)), ((0, 0, 1, 1), (-0.9, 0.9))]

    def draw(GL, GLU, GLUT):
        GL.glEnable(GL.GL_LIGHTING)
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT, (1, 1, 1, 1))
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0, 0, 0, 1))
        for i, (colour, (x, y)) in enumerate(cones):
            light = GL.GL_LIGHT0 + i
            GL.glEnable(light)
            GL.glLightfv(light, GL.GL_AMBIENT, colour)
            GL.glLightfv(light, GL.GL_DIFFUSE, (0, 0, 0, 1))
            GL.glLightfv(light, GL.GL_SPECULAR, (0, 0, 0, 1))
            GL.glLightfv(light, GL.GL_POSITION, (x, y, 5, 1))
            GL.glLightfv(light, GL.GL_SPOT_DIRECTION, (0, 0, -1))
            GL.glLightf(light, GL.GL_SPOT_CUTOFF, 5)
        # a small triangle around the origin: inside the red cone only
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glNormal3f(0, 0, 1)
        for x, y in ((-0.1, -0.1), (0.1, -0.1), (0.0, 0.1)):
            GL.glVertex3f(x, y, 0)
        GL.glEnd()

    rgba, _ = reference.render(draw)
    assert rgba[32, 32].tolist() == [255, 51, 51, 255]


def test_attenuation_worked_value(reference):
    """§5: point light at (-2,2,1), k = 1.5/0.5/0.2, d = √2 (e.g. (-3,1,1)): att = 0.38357."""

    # lit per vertex: all three vertices lie at distance √2 from the light (a circle
    # around it in the plane z = 1), so the colour is att everywhere inside.
    corners = [(-2 + math.sqrt(2) * math.cos(math.radians(t)),
                2 + math.sqrt(2) * math.sin(math.radians(t))) for t in (225, 345, 105)]

    def draw_flat(GL, GLU, GLUT):
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT1)
        GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
        GL.glLightfv(GL.GL_LIGHT1, GL.GL_AMBIENT, (1, 1, 1, 1))
        GL.glLightfv(GL.GL_LIGHT1, GL.GL_POSITION, (-2, 2, 1, 1))
        GL.glLightf(GL.GL_LIGHT1, GL.GL_CONSTANT_ATTENUATION, 1.5)
        GL.glLightf(GL.GL_LIGHT1, GL.GL_LINEAR_ATTENUATION, 0.5)
        GL.glLightf(GL.GL_LIGHT1, GL.GL_QUADRATIC_ATTENUATION, 0.2)
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT, (1, 1, 1, 1))
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0, 0, 0, 1))
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glOrtho(-3, -1, 1, 3, -5, 5)     # centred on the light's (x, y)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glNormal3f(0, 0, 1)
        for x, y in corners:
            GL.glVertex3f(x, y, 1)
        GL.glEnd()

    rgba, _ = reference.render(draw_flat)
    att = 1 / (1.5 + 0.5 * math.sqrt(2) + 0.2 * 2)
    assert abs(att - 0.38357) < 1e-5
    assert rgba[32, 32, :3].tolist() == [round(255 * att)] * 3


def test_rows_are_bottom_first_and_depth_is_window_z(reference):
    """A quad over the bottom half at z = 0.5 (ndc): rows 0..31 drawn, depth (0.5+1)/2."""

    def draw(GL, GLU, GLUT):
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glColor3f(1, 0, 0)
        GL.glBegin(GL.GL_QUADS)
        for x, y in ((-1, -1), (1, -1), (1, 0), (-1, 0)):
            GL.glVertex3f(x, y, 0.5)
        GL.glEnd()

    rgba, depth = reference.render(draw)
    assert rgba.shape == (64, 64, 4) and rgba.dtype == np.uint8
    assert depth.shape == (64, 64) and depth.dtype == np.float32
    assert (rgba[:32, :, 0] == 255).all() and (rgba[32:, :, 0] == 0).all()
    assert np.allclose(depth[:32], 0.75, atol=1e-7) and (depth[32:] == 1.0).all()


def test_each_render_starts_from_gl_defaults(reference):
    seen = {}

    def dirty(GL, GLU, GLUT):
        GL.glEnable(GL.GL_LIGHT3)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glTranslatef(1, 2, 3)

    def probe(GL, GLU, GLUT):
        seen["light3"] = bool(GL.glIsEnabled(GL.GL_LIGHT3))
        seen["mv"] = np.asarray(GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX)).ravel().tolist()
        seen["viewport"] = [int(v) for v in GL.glGetIntegerv(GL.GL_VIEWPORT)]

    reference.render(dirty)
    reference.render(probe)
    assert seen["light3"] is False
    assert seen["mv"] == np.eye(4).ravel().tolist()
    assert seen["viewport"] == [0, 0, 64, 64]


def test_depth_formats(mesa_ok):
    for fmt in mesa.DEPTH_FORMATS:
        ref = mesa.MesaReference(8, 8, depth_format=fmt)

        def draw(GL, GLU, GLUT):
            GL.glEnable(GL.GL_DEPTH_TEST)
            _big_triangle(GL, z=0.25)

        _, depth = ref.render(draw)
        assert abs(float(depth[4, 4]) - 0.625) < 1e-6
    with pytest.raises(ValueError, match="depth_format"):
        mesa.MesaReference(8, 8, depth_format="16")
    with pytest.raises(ValueError, match="width"):
        mesa.MesaReference(0, 8)


# ---------------------------------------------------------------------------
# The GLSL program (Mesa's side of per-pixel Phong)


def _point_light_scene(GL, shade):
    """One big flat triangle, constant normal, local point light + local viewer:
    the highlight varies per pixel while every vertex is far from it."""
    GL.glShadeModel(shade)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, GL.GL_TRUE)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.0, 0.0, -1.0, 1))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (0.5, 0.25, 0.0, 1))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (1, 1, 1, 1))
    GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 20)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glOrtho(-1, 1, -1, 1, 0.5, 10)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glNormal3f(0, 0, 1)
    GL.glVertex3f(-1, -1, -2)
    GL.glVertex3f(3, -1, -2)
    GL.glVertex3f(-1, 3, -2)
    GL.glEnd()


def _per_pixel_expected(x: float, y: float) -> np.ndarray:
    """The equation at eye point (x, y, -2), n = +z, light (0,0,-1), local viewer."""
    P = np.array([x, y, -2.0])
    n = np.array([0.0, 0.0, 1.0])
    d = np.array([0.0, 0.0, -1.0]) - P
    L = d / np.linalg.norm(d)
    v = _unit(-P)
    h = _unit(L + v)
    ndl = max(n @ L, 0.0)
    spec = max(n @ h, 0.0) ** 20 if ndl > 0 else 0.0
    c = 0.8 * ndl * np.array([0.5, 0.25, 0.0]) + spec
    return np.clip(np.append(c, 1.0), 0, 1)  # alpha: the diffuse alpha, 1


def test_phong_program_centre_and_off_centre_pixels(reference):
    rgba, _ = reference.render(lambda GL, GLU, GLUT: _point_light_scene(GL, mesa.GL_PHONG_WIN))
    for px, py in ((32, 32), (40, 20), (10, 50)):
        x, y = (px + 0.5) / 32 - 1, (py + 0.5) / 32 - 1
        expected = np.rint(_per_pixel_expected(x, y) * 255)
        assert np.abs(rgba[py, px].astype(int) - expected).max() <= 1, (px, py)


def test_phong_program_differs_from_gouraud_where_it_should(reference):
    phong, _ = reference.render(lambda GL, GLU, GLUT: _point_light_scene(GL, mesa.GL_PHONG_WIN))
    gouraud, _ = reference.render(lambda GL, GLU, GLUT: _point_light_scene(GL, GL.GL_SMOOTH))
    # per vertex the highlight is missed: the centre is much darker with Gouraud
    assert int(phong[32, 32, 2]) > int(gouraud[32, 32, 2]) + 100


@pytest.mark.parametrize("config", ["point", "spot", "two_side", "separate", "color_material",
                                    "normalize"])
def test_phong_program_converges_to_fixed_function(mesa_ok, config):
    """On a finely tessellated sphere per-vertex and per-pixel lighting nearly agree:
    checks the program reads every built-in the fixed-function path uses."""
    ref = mesa.MesaReference(96, 96)

    def draw(GL, GLU, GLUT, shade):
        GL.glShadeModel(shade)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glEnable(GL.GL_LIGHTING)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GLU.gluPerspective(40, 1, 1, 10)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GLU.gluLookAt(0, 0.5, 4, 0, 0, 0, 0, 1, 0)
        for i, pos in enumerate(((2, 2, 2, 1), (-1, 1, 0.5, 0))):
            light = GL.GL_LIGHT0 + i
            GL.glEnable(light)
            GL.glLightfv(light, GL.GL_POSITION, pos)
            GL.glLightfv(light, GL.GL_DIFFUSE, (0.6, 0.5, 0.4, 1))
            GL.glLightfv(light, GL.GL_SPECULAR, (0.5, 0.5, 0.5, 1))
            GL.glLightfv(light, GL.GL_AMBIENT, (0.1, 0.1, 0.2, 1))
            GL.glLightf(light, GL.GL_LINEAR_ATTENUATION, 0.2)
        if config == "spot":
            GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPOT_DIRECTION, (-1, -1, -1))
            GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, 90)
            GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_EXPONENT, 4)
        GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, GL.GL_TRUE)
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, (0.6, 0.6, 0.6, 1))
        GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 8)
        GL.glMaterialfv(GL.GL_BACK, GL.GL_DIFFUSE, (0.1, 0.8, 0.2, 1))
        if config == "two_side":
            GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_TRUE)
            GL.glFrontFace(GL.GL_CW)        # see the inside (back faces) of the sphere
        if config == "separate":
            GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
        if config == "color_material":
            GL.glColorMaterial(GL.GL_FRONT, GL.GL_DIFFUSE)
            GL.glEnable(GL.GL_COLOR_MATERIAL)
            GL.glColor4f(0.9, 0.3, 0.6, 0.7)
        if config == "normalize":
            GL.glEnable(GL.GL_NORMALIZE)
            GL.glScalef(1.0, 0.7, 1.3)
        GLUT.glutSolidSphere(1.0, 96, 64)

    a, da = ref.render(lambda GL, GLU, GLUT: draw(GL, GLU, GLUT, GL.GL_SMOOTH))
    b, db = ref.render(lambda GL, GLU, GLUT: draw(GL, GLU, GLUT, mesa.GL_PHONG_WIN))
    drawn = da < 1
    assert (drawn == (db < 1)).all(), "the program must cover exactly the fixed-function pixels"
    assert drawn.sum() > 1500
    diff = np.abs(a.astype(int) - b.astype(int)).max(-1)[drawn]
    assert diff.max() <= 8 and diff.mean() < 1.0, (diff.max(), diff.mean())


def test_glut_shim_replays_freeglut_arrays(reference):
    def draw(GL, GLU, GLUT):
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glOrtho(-2, 2, -2, 2, -2, 2)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glNormal3f(0.25, 0.5, 0.75)
        GLUT.glutSolidSphere(1.0, 48, 32)
        assert not GL.glIsEnabled(GL.GL_VERTEX_ARRAY)
        assert not GL.glIsEnabled(GL.GL_NORMAL_ARRAY)
        current = np.asarray(GL.glGetFloatv(GL.GL_CURRENT_NORMAL)).ravel()
        assert np.allclose(current, (0.25, 0.5, 0.75))

    _, depth = reference.render(draw)
    area = (depth < 1).sum()
    assert abs(area - math.pi * 16 ** 2) < 40        # radius 16 px


@pytest.mark.parametrize("front_s, back_s, two_side, back_face, expected", [
    (0.0, 0.0, False, False, 1.0),   # one-sided, shininess 0: 1 wherever n·L > 0
    (0.0, 5.0, False, False, 1.0),   # the back material is not in use
    (0.0, 0.0, True, False, 1.0),    # two-sided, both 0
    (0.0, 5.0, True, False, 0.0),    # two-sided, back 5: front's 0^0 is 0 where n·h <= 0
    (5.0, 0.0, True, True, 0.0),     # ... and the same for the back face
])
def test_mesa_shininess_zero_rule(reference, front_s, back_s, two_side, back_face, expected):
    """Measured Mesa behaviour (see phong.reference.glsl): n·L > 0, n·h < 0, shininess 0.

    The lit side's normal is (0, 0, -1) seen from the light (-1, 0, -1, 0): n·L = 0.707,
    n·h = -0.383. Fixed function and the per-pixel program must agree on it.
    """

    def draw(GL, GLU, GLUT, shade):
        GL.glShadeModel(shade)
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        if two_side:
            GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_TRUE)
        GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (-1, 0, -1, 0))
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (0, 0, 0, 1))
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, (1, 0.5, 0, 1))
        GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, front_s)
        GL.glMaterialf(GL.GL_BACK, GL.GL_SHININESS, back_s)
        corners = [(-1, -1), (3, -1), (-1, 3)]
        if back_face:
            corners.reverse()
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glNormal3f(0, 0, 1 if back_face else -1)   # back faces are lit with -n
        for x, y in corners:
            GL.glVertex3f(x, y, 0)
        GL.glEnd()

    fixed, _ = reference.render(lambda GL, GLU, GLUT: draw(GL, GLU, GLUT, GL.GL_SMOOTH))
    program, _ = reference.render(lambda GL, GLU, GLUT: draw(GL, GLU, GLUT, mesa.GL_PHONG_WIN))
    want = [255, 128, 0] if expected else [0, 0, 0]    # specular (1, 0.5, 0): 0.5 -> 128
    assert fixed[32, 32, :3].tolist() == want
    assert program[32, 32, :3].tolist() == want


@pytest.mark.parametrize("position, attenuation, cutoff, quirk", [
    ((0, 0, 1, 0), (2, 0, 0), 180, False),        # directional: attenuation ignored
    ((0, 0, 1000, 1), (1, 0, 0), 180, False),     # positional, default attenuation
    ((0, 0, 1, 0), (1, 0, 0), 90, True),          # a (directional) spot
    ((0, 0, 1000, 1), (1, 0, 1e-7), 180, True),   # attenuated, however slightly
    ((0, 0, 1000, 1), (2, 0, 0), 180, True),
])
def test_mesa_shininess_zero_attenuated_quirk(reference, position, attenuation, cutoff, quirk):
    """Measured: shininess 0 on every side in use, attenuated or spot light -> the specular
    factor is (n·L)^(n·L) instead of 1. n = 0.9 (0, 0.6, 0.8), L ≈ +z: n·L = 0.72; the
    light is far enough for L and the attenuation to be the same at every vertex.
    Fixed function and the per-pixel program must agree."""
    n = 0.9 * np.array([0.0, 0.6, 0.8])

    def draw(GL, GLU, GLUT, shade):
        GL.glShadeModel(shade)
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, position)
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (0, 0, 0, 1))
        for pname, k in zip(("GL_CONSTANT_ATTENUATION", "GL_LINEAR_ATTENUATION",
                             "GL_QUADRATIC_ATTENUATION"), attenuation, strict=True):
            GL.glLightf(GL.GL_LIGHT0, getattr(GL, pname), k)
        GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, cutoff)
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (0.3, 0.3, 0.3, 1))
        _big_triangle(GL, normal=n)

    dist = float(position[2])
    att = 1.0 if position[3] == 0 else \
        1 / (attenuation[0] + attenuation[1] * dist + attenuation[2] * dist ** 2)
    # per vertex n is used as given (|n| = 0.9); per pixel it is renormalized
    for shade, ndl in (("smooth", float(n[2])), ("phong", 0.8)):
        factor = ndl ** ndl if quirk else 1.0
        expected = 255 * 0.3 * att * factor
        rgba, _ = reference.render(lambda GL, GLU, GLUT, s=shade: draw(
            GL, GLU, GLUT, GL.GL_SMOOTH if s == "smooth" else mesa.GL_PHONG_WIN))
        assert abs(int(rgba[32, 32, 0]) - expected) <= 1, (shade, rgba[32, 32], expected)


@pytest.mark.parametrize("mode", ["GL_DIFFUSE", "GL_AMBIENT", "GL_SPECULAR",
                                  "GL_AMBIENT_AND_DIFFUSE"])
def test_mesa_bug_color_material_back_two_side_is_still_there(reference, mode):
    """Pins a Mesa 22.3.6 bug the corpus avoids (phong.conformance.scenes.MESA_BUGS):
    glColorMaterial(GL_BACK, mode) + two-sided lighting saturates G and B on back faces.
    If this fails, Mesa changed: re-check the bug and drop the avoidance."""

    def draw(GL, GLU, GLUT):
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_TRUE)
        GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE, (0, 0, 0, 1))
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT, (0, 0, 0, 1))
        GL.glColorMaterial(GL.GL_BACK, getattr(GL, mode))
        GL.glEnable(GL.GL_COLOR_MATERIAL)
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glNormal3f(0, 0, -1)              # back face: lit with -n = +z, toward the light
        for x, y in ((-1, 3), (3, -1), (-1, -1)):
            GL.glColor4f(0.1, 0.2, 0.3, 0.4)
            GL.glVertex3f(x, y, 0)
        GL.glEnd()

    rgba, _ = reference.render(draw)
    assert rgba[32, 32, 1:3].tolist() == [255, 255], rgba[32, 32]


def test_mesa_bug_back_material_between_begin_end_is_still_there(reference):
    """Pins the same Mesa bug for glMaterial(GL_BACK, GL_DIFFUSE) between glBegin/glEnd."""

    def draw(GL, GLU, GLUT):
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_TRUE)
        GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glNormal3f(0, 0, -1)
        GL.glMaterialfv(GL.GL_BACK, GL.GL_DIFFUSE, (0.2, 0.4, 0.6, 0.8))
        for x, y in ((-1, 3), (3, -1), (-1, -1)):
            GL.glVertex3f(x, y, 0)
        GL.glEnd()

    rgba, _ = reference.render(draw)
    # the equation gives round(255 * (0.2, 0.4, 0.6, 0.8)) = (51, 102, 153, 204)
    assert rgba[32, 32].tolist() == [51, 255, 255, 204]


_QUAD_COLOURS = [(1, 0, 0, 1), (0, 1, 0, 1), (0, 0, 1, 1), (1, 1, 1, 1)]


def _quads(GL, quads, mode="quads"):
    """Draw quads (lists of 4 corners) as GL_QUADS, or as the triangles of one split."""
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 20)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    order = {"quads": (0, 1, 2, 3), "012/023": (0, 1, 2, 0, 2, 3),
             "013/123": (0, 1, 3, 1, 2, 3)}[mode]
    GL.glBegin(GL.GL_QUADS if mode == "quads" else GL.GL_TRIANGLES)
    for quad in quads:
        for k in order:
            GL.glColor4f(*_QUAD_COLOURS[k])
            GL.glVertex3f(*quad[k])
    GL.glEnd()


@pytest.mark.parametrize("far_x, split", [
    (0.9, "012/023"),     # every vertex inside the view volume
    (1.01, "013/123"),    # one quad pokes out of the right plane (ndc x 1.01 at z = -2)
])
def test_mesa_quad_split_depends_on_clipping(mesa_ok, far_x, split):
    """Measured: Mesa splits every GL_QUADS quad of a draw (v0,v1,v2)+(v0,v2,v3) when all
    its vertices are inside the view volume, and (v0,v1,v3)+(v1,v2,v3) when any vertex
    of the draw is outside — here the inside quad changes split because another quad of
    the same glBegin/glEnd pokes out. (A GL rule-free choice: phong must follow it.)"""
    ref = mesa.MesaReference(32, 32)
    inside = [(-0.9, -0.5, -4), (-0.1, -0.5, -4), (-0.1, -0.5, -2), (-0.9, -0.5, -2)]
    other = [(0.2, -0.5, -4), (far_x, -0.5, -4), (far_x, -0.5, -2), (0.2, -0.5, -2)]
    got, _ = ref.render(lambda GL, GLU, GLUT: _quads(GL, [inside, other]))
    want, _ = ref.render(lambda GL, GLU, GLUT: _quads(GL, [inside], split))
    wrong = {"012/023": "013/123", "013/123": "012/023"}[split]
    not_want, _ = ref.render(lambda GL, GLU, GLUT: _quads(GL, [inside], wrong))
    left = slice(0, 14)                 # the columns of the inside quad only
    assert np.array_equal(got[:, left], want[:, left])
    assert not np.array_equal(got[:, left], not_want[:, left])


def test_diagnose_rewrites_quads_with_mesa_splits(mesa_ok):
    """phong.conformance.diagnose reproduces Mesa's GL_QUADS splits exactly on a corpus scene."""
    import copy

    from phong.conformance import scenes
    from phong.conformance.diagnose import quads_as_mesa_splits

    base = next(s for s in scenes.corpus(40, seed=0)
                if any(op["op"] == "object" and op["prim"] == "quads" and op.get("floor")
                       for op in s.ops))
    for submit, shade in (("immediate", "smooth"), ("elements", "smooth"), ("arrays", "smooth"),
                          ("immediate", "flat"), ("arrays", "flat")):
        s = copy.deepcopy(base)
        s.shade_model = shade
        s.ops = [op for op in s.ops if op["op"] != "shade"]
        for op in s.ops:
            if op["op"] == "object":
                op["mid_material"] = None
                if op["prim"] != "quads":
                    continue
                op["submit"] = submit
                if submit == "arrays":      # glDrawArrays needs the run's vertices in order
                    order = [i for run in op["runs"] for i in run]
                    for key in ("positions", "normals", "colors"):
                        if op.get(key) is not None:
                            op[key] = [op[key][i] for i in order]
                    op["runs"] = [list(range(len(order)))]
        variant = quads_as_mesa_splits(s, (64, 64))
        assert all(op["prim"] != "quads" for op in variant.ops if op["op"] == "object")
        ref = mesa.MesaReference(64, 64)
        a, da = ref.render(s.draw)
        b, db = ref.render(variant.draw)
        assert np.array_equal(a, b) and np.array_equal(da, db), (submit, shade)


@pytest.mark.parametrize("lit", [False, True])
@pytest.mark.parametrize("submit", ["immediate", "arrays", "elements"])
def test_mesa_flat_and_indexed_quads_split_013_123(mesa_ok, lit, submit):
    """Measured: under GL_FLAT (lit or not) and for every glDrawElements, Mesa splits a quad
    (v0,v1,v3)+(v1,v2,v3) even when it lies inside the view volume; smooth glDrawArrays /
    immediate quads inside it use (v0,v1,v2)+(v0,v2,v3). Seen in the depth of a non-planar
    quad (v0 lifted toward the viewer) with a colour per vertex."""
    quad = [(-0.8, -0.8, 0.6), (0.8, -0.8, 0.0), (0.8, 0.8, 0.0), (-0.8, 0.8, 0.0)]

    def draw(GL, GLU, GLUT, flat, order=None):
        GL.glEnable(GL.GL_DEPTH_TEST)
        if flat:
            GL.glShadeModel(GL.GL_FLAT)
        if lit:
            GL.glEnable(GL.GL_LIGHTING)
            GL.glEnable(GL.GL_LIGHT0)
        GL.glNormal3f(0, 0, 1)
        if order is None and submit != "immediate":
            v = np.array(quad, np.float32)
            c = np.array(_QUAD_COLOURS, np.float32)
            GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
            GL.glEnableClientState(GL.GL_COLOR_ARRAY)
            GL.glVertexPointer(3, GL.GL_FLOAT, 0, v)
            GL.glColorPointer(4, GL.GL_FLOAT, 0, c)
            if submit == "arrays":
                GL.glDrawArrays(GL.GL_QUADS, 0, 4)
            else:
                GL.glDrawElements(GL.GL_QUADS, 4, GL.GL_UNSIGNED_INT, np.arange(4, dtype=np.uint32))
            GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
            GL.glDisableClientState(GL.GL_COLOR_ARRAY)
            return
        GL.glBegin(GL.GL_QUADS if order is None else GL.GL_TRIANGLES)
        for k in (0, 1, 2, 3) if order is None else order:
            GL.glColor4f(*_QUAD_COLOURS[k])
            GL.glVertex3f(*quad[k])
        GL.glEnd()

    ref = mesa.MesaReference(32, 32)
    split_013 = ref.render(lambda GL, GLU, GLUT: draw(GL, GLU, GLUT, True, (0, 1, 3, 1, 2, 3)))[1]
    split_012 = ref.render(lambda GL, GLU, GLUT: draw(GL, GLU, GLUT, True, (0, 1, 2, 0, 2, 3)))[1]
    flat = ref.render(lambda GL, GLU, GLUT: draw(GL, GLU, GLUT, True))[1]
    smooth = ref.render(lambda GL, GLU, GLUT: draw(GL, GLU, GLUT, False))[1]
    assert np.array_equal(flat, split_013)
    assert np.array_equal(smooth, split_013 if submit == "elements" else split_012)


def test_pyopengl_imported_first_still_gives_the_reference():
    """A program that imported PyOpenGL before phong.reference.mesa (no PYOPENGL_PLATFORM)
    still gets the EGL reference where its platform serves EGL (PyOpenGL 4's LinuxPlatform),
    and a clear MesaUnavailable where it cannot (PyOpenGL 3.1's GLXPlatform)."""
    import os
    import subprocess
    import sys

    code = (
        "import OpenGL, OpenGL.GL as G, OpenGL.platform as P\n"
        "from phong.reference import mesa\n"
        "try:\n"
        "    s = mesa.MesaSession(4, 4)\n"
        "except mesa.MesaUnavailable as e:\n"
        "    print('unavailable', type(P.PLATFORM).__name__, e); raise SystemExit(0)\n"
        "G.glClearColor(1.0, 0.5, 0.0, 1.0); G.glClear(G.GL_COLOR_BUFFER_BIT)\n"
        "print('pixel', list(bytes(G.glReadPixels(0, 0, 1, 1, G.GL_RGBA, G.GL_UNSIGNED_BYTE))))\n"
    )
    env = {k: v for k, v in os.environ.items() if not k.startswith("PYOPENGL")}
    env.pop("DISPLAY", None)
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0, out.stderr
    import OpenGL

    if int(OpenGL.__version__.split(".")[0]) >= 4:
        assert out.stdout.strip() == "pixel [255, 128, 0, 255]", out.stdout + out.stderr
    else:
        assert out.stdout.startswith("unavailable"), out.stdout
