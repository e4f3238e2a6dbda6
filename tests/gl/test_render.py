"""Rendered pixels against the lighting equation computed by hand in each test.

Expected colours are derived here from docs/GL-SEMANTICS.md §1 (scalar formulas,
no call into phong.lighting) and stored as round(255·c) (§4).
"""

import math

import pytest

import phong.gl
from phong.gl.GL import *

W = 32


@pytest.fixture(autouse=True)
def ortho(ctx):
    """Object x, y in [0, W] map 1:1 to window pixels; z in [-1, 1]."""
    ctx.resize(W, W)
    glViewport(0, 0, W, W)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, W, 0, W, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def rgb8(c):
    return tuple(int(round(255 * min(max(x, 0.0), 1.0))) for x in c[:3])


def px(x, y):
    img = phong.gl.current().read_rgba()
    return tuple(int(v) for v in img[W - 1 - y, x, :3])


def full_quad(normal=(0, 0, 1), z=0.0):
    glBegin(GL_QUADS)
    glNormal3f(*normal)
    for x, y in ((0, 0), (W, 0), (W, W), (0, W)):
        glVertex3f(x, y, z)
    glEnd()


def unit(v):
    n = math.sqrt(sum(x * x for x in v))
    return tuple(x / n for x in v)


def dot(a, b):
    return sum(x * y for x, y in zip(a, b, strict=True))


def test_worked_value_directional_specular():
    """docs/GL-SEMANTICS.md §5: n=(0,0,1), light (1,1,1,0), shininess 50 → 0.5045 grey."""
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 1, 1, 0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 50)
    full_quad()
    L = unit((1, 1, 1))
    h = unit((L[0], L[1], L[2] + 1))
    c = 0.2 * 0.2 + 0.8 * dot((0, 0, 1), L) + dot((0, 0, 1), h) ** 50
    assert abs(c - 0.5045) < 1e-4
    img = phong.gl.current().read_rgba()
    assert (img[..., :3] == rgb8((c, c, c))[0]).all()  # every pixel
    assert (img[..., 3] == 255).all()


def test_lit_triangle_colours_and_material():
    """Coloured light and material, point light with attenuation, constant normal."""
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT1)
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (1.0, 0.5, 0.25, 1))
    glLightfv(GL_LIGHT1, GL_AMBIENT, (0.1, 0.1, 0.1, 1))
    glLightfv(GL_LIGHT1, GL_POSITION, (16, 16, 10, 1))  # object = eye space here
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.5)
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.05)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.6, 0.7, 0.8, 1))
    glMaterialfv(GL_FRONT, GL_AMBIENT, (0.3, 0.3, 0.3, 1))
    glMaterialfv(GL_FRONT, GL_EMISSION, (0.05, 0.0, 0.1, 1))
    # One big triangle, all three vertices at distance sqrt(16²+16²+10²)... no: use a
    # triangle whose vertices are equidistant from the light so Gouraud is exact.
    glBegin(GL_TRIANGLES)
    glNormal3f(0, 0, 1)
    for a in (0, 120, 240):
        r = 30
        glVertex3f(16 + r * math.cos(math.radians(a)), 16 + r * math.sin(math.radians(a)), 0)
    glEnd()
    d = math.sqrt(30**2 + 10**2)
    att = 1 / (0.5 + 0.05 * d)
    ndotl = 10 / d
    expect = []
    for dm, ld, em in zip((0.6, 0.7, 0.8), (1.0, 0.5, 0.25), (0.05, 0.0, 0.1), strict=True):
        expect.append(em + 0.3 * 0.2 + att * (0.3 * 0.1 + ndotl * dm * ld))
    assert px(16, 16) == rgb8(expect)
    assert px(20, 12) == rgb8(expect)


def test_unlit_uses_current_colour_and_integer_mapping():
    glColor3ub(255, 128, 0)
    full_quad()
    assert px(5, 5) == (255, 128, 0)
    glColor3f(2.0, -1.0, 0.5)  # clamped per vertex
    full_quad()
    assert px(5, 5) == (255, 0, 128)


def test_clamp_before_interpolation():
    """docs/GL-SEMANTICS.md §4: a vertex at 2.0 and one at 0 → mid-span 0.5, not 1.0."""
    glBegin(GL_TRIANGLE_STRIP)
    for x, c in ((0, 2.0), (W, 0.0)):
        glColor3f(c, c, c)
        glVertex2f(x, 0)
        glVertex2f(x, W)
    glEnd()
    t = 15.5 / W  # pixel 15's centre
    assert px(15, 10)[0] == round(255 * (1.0 * (1 - t) + 0.0 * t))  # clamp, then lerp
    assert round(255 * min(2.0 * (1 - t), 1.0)) == 255  # lerp-then-clamp would saturate


def test_flat_vs_smooth_lit():
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    normals = [(0, 0, 1), (0.8, 0, 0.6), (0, 0.6, 0.8)]
    verts = [(0, 0), (64, 0), (0, 64)]

    def tri():
        glBegin(GL_TRIANGLES)
        for n, v in zip(normals, verts, strict=True):
            glNormal3f(*n)
            glVertex2f(*v)
        glEnd()

    def colour(n):  # light (0,0,1,0), default materials: 0.04 + 0.8 n_z
        return 0.04 + 0.8 * max(n[2], 0.0)

    glShadeModel(GL_FLAT)
    tri()
    last = colour(normals[2])  # provoking = last vertex
    assert px(2, 2) == rgb8((last,) * 3) and px(20, 5) == rgb8((last,) * 3)
    glShadeModel(GL_SMOOTH)
    tri()
    # pixel (2, 2): centre (2.5, 2.5); barycentric weights in the 64-unit triangle
    b1, b2 = 2.5 / 64, 2.5 / 64
    c = (1 - b1 - b2) * colour(normals[0]) + b1 * colour(normals[1]) + b2 * colour(normals[2])
    assert px(2, 2) == rgb8((c,) * 3)


def test_two_sided_back_material_and_flipped_normal():
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0, 1, 0, 1))
    glMaterialfv(GL_BACK, GL_DIFFUSE, (1, 0, 0, 1))
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, (0, 0, 0, 1))

    def cw_quad(normal):
        glBegin(GL_QUADS)
        glNormal3f(*normal)
        for x, y in ((0, 0), (0, W), (W, W), (W, 0)):  # clockwise in window space
            glVertex2f(x, y)
        glEnd()

    cw_quad((0, 0, -1))  # one-sided: front material, n unchanged → n·L < 0 → black
    assert px(10, 10) == (0, 0, 0)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    cw_quad((0, 0, -1))  # back face: back material and −n = (0,0,1) → red 1.0
    assert px(10, 10) == (255, 0, 0)
    glFrontFace(GL_CW)  # now the same winding is a front face
    cw_quad((0, 0, 0.6))
    assert px(10, 10) == rgb8((0, 0.6, 0))


def test_separate_specular_sums_per_fragment():
    """Primary saturates at one vertex; separate specular keeps the highlight (§1)."""
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (1, 1, 1, 1))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 0)  # specular = 1 wherever n·L > 0
    # left edge: n = (0,0,1) → diffuse 1, spec 1; right edge: n·L = 0.2 → diffuse 0.2, spec 1
    nr = (math.sqrt(1 - 0.2**2), 0, 0.2)

    def strip():
        glBegin(GL_QUAD_STRIP)
        for x, n in ((0, (0, 0, 1)), (W, nr)):
            glNormal3f(*n)
            glVertex2f(x, 0)
            glVertex2f(x, W)
        glEnd()

    t = 15.5 / 32
    strip()
    single = (1 - t) * 1.0 + t * 1.0  # both vertices clamp to 1.0
    assert px(15, 10) == rgb8((single,) * 3)
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
    glDisable(GL_LIGHT0)
    glEnable(GL_LIGHT0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.5, 0.5, 0.5, 1))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.3, 0.3, 0.3, 1))
    strip()
    primary = (1 - t) * 0.5 + t * 0.5 * 0.2
    secondary = 0.3
    assert px(15, 10) == rgb8((primary + secondary,) * 3)


def test_normals_not_renormalized_unless_asked():
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (1, 1, 1, 1))
    full_quad(normal=(0, 0, 0.4))
    assert px(3, 3) == rgb8((0.4,) * 3)  # §3: n·L = 0.4
    glEnable(GL_NORMALIZE)
    full_quad(normal=(0, 0, 0.4))
    assert px(3, 3) == (255, 255, 255)


def test_rescale_normal_worked_value():
    """§5: light diffuse (0.01, 1, 0), glScalef(100), GL_RESCALE_NORMAL → (0.01, 1, 0)."""
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (0.01, 1, 0, 1))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (1, 1, 1, 1))
    glMaterialfv(GL_FRONT, GL_AMBIENT, (0, 0, 0, 1))
    glScalef(100, 100, 100)
    glEnable(GL_RESCALE_NORMAL)
    full_quad_scaled = [(0, 0), (0.32, 0), (0.32, 0.32), (0, 0.32)]
    glBegin(GL_QUADS)
    glNormal3f(0, 0, 1)
    for v in full_quad_scaled:
        glVertex2f(*v)
    glEnd()
    assert px(10, 10) == rgb8((0.01, 1, 0))
    glDisable(GL_RESCALE_NORMAL)
    glBegin(GL_QUADS)
    glNormal3f(0, 0, 1)
    for v in full_quad_scaled:
        glVertex2f(*v)
    glEnd()
    assert px(10, 10) == rgb8((0.0001, 0.01, 0))  # the normal is 100× too short


def test_light_moved_by_modelview():
    """The light position is fixed at glLight time; moving the modelview after does not move it."""
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    glPushMatrix()
    glRotatef(90, 0, 1, 0)  # (0,0,1,0) → (1,0,0,0) in eye space
    glLightfv(GL_LIGHT0, GL_POSITION, (0, 0, 1, 0))
    glPopMatrix()
    full_quad(normal=(0, 0, 1))
    assert px(5, 5) == (0, 0, 0)  # light along +x, n = +z
    full_quad(normal=(0.6, 0, 0.8))
    assert px(5, 5) == rgb8((0.8 * 0.6,) * 3)


def test_spot_cone_and_ambient_inside_att_spot():
    """§5 worked value: directional light with cutoff 89 → colour (0.5, 0, 0)."""
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    glLightfv(GL_LIGHT0, GL_POSITION, (0, 0, -1, 0))
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, (0.866025, 0, 0.5))
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 89)
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 1)
    glLightfv(GL_LIGHT0, GL_AMBIENT, (1, 0, 0, 1))
    glMaterialfv(GL_FRONT, GL_AMBIENT, (1, 1, 1, 1))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0, 0, 0, 1))
    full_quad()
    assert px(8, 8) == rgb8((0.5, 0, 0))


def test_color_material_per_vertex():
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glColorMaterial(GL_FRONT, GL_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)
    glMaterialfv(GL_FRONT, GL_AMBIENT, (0, 0, 0, 1))
    glShadeModel(GL_FLAT)
    glBegin(GL_TRIANGLES)
    glNormal3f(0, 0, 1)
    glColor3f(1, 0, 0)
    glVertex2f(0, 0)
    glColor3f(0, 1, 0)
    glVertex2f(64, 0)
    glColor3f(0.2, 0.4, 0.6)
    glVertex2f(0, 64)
    glEnd()
    assert px(4, 4) == rgb8((0.2, 0.4, 0.6))


def test_material_between_begin_and_end_applies_to_following_vertices():
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    glShadeModel(GL_FLAT)
    glBegin(GL_TRIANGLES)
    glNormal3f(0, 0, 1)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (1, 0, 0, 1))
    glVertex2f(0, 0)
    glVertex2f(32, 0)
    glVertex2f(0, 32)      # provoking: red
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0, 0, 1, 1))
    glVertex2f(32, 0)
    glVertex2f(32, 32)
    glVertex2f(0, 32)      # provoking: blue
    glEnd()
    assert px(3, 3) == (255, 0, 0)
    assert px(28, 28) == (0, 0, 255)


def test_depth_test_and_culling():
    glEnable(GL_DEPTH_TEST)
    glColor3f(1, 0, 0)
    full_quad(z=0.5)   # glOrtho: z_ndc = −z_eye, so z = 0.5 is nearer (window z 0.25)
    glColor3f(0, 1, 0)
    full_quad(z=-0.5)  # window z 0.75: fails GL_LESS
    assert px(5, 5) == (255, 0, 0)
    glDepthFunc(GL_ALWAYS)
    full_quad(z=-0.5)
    assert px(5, 5) == (0, 255, 0)
    glEnable(GL_CULL_FACE)
    glColor3f(0, 0, 1)
    glBegin(GL_TRIANGLES)  # clockwise: culled as a back face
    glVertex2f(0, 0)
    glVertex2f(0, 32)
    glVertex2f(32, 0)
    glEnd()
    assert px(3, 3) == (0, 255, 0)
    glCullFace(GL_FRONT)
    glBegin(GL_TRIANGLES)
    glVertex2f(0, 0)
    glVertex2f(0, 32)
    glVertex2f(32, 0)
    glEnd()
    assert px(3, 3) == (0, 0, 255)


def test_clear_and_color_mask():
    glClearColor(0.2, 0.4, 0.6, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    assert px(0, 0) == rgb8((0.2, 0.4, 0.6))
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE)
    glColor3f(1, 1, 1)
    full_quad()
    assert px(0, 0) == (255, rgb8((0, 0.4, 0))[1], 255)


def test_phong_win_shades_per_pixel():
    """GL_PHONG_WIN: the interpolated normal, renormalized, lit per pixel (§1 at the pixel)."""
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0, 0, 0, 1))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 40)
    glShadeModel(GL_PHONG_WIN)
    a = 0.5
    glBegin(GL_QUAD_STRIP)
    for x, n in ((0, (-a, 0, 1)), (W, (a, 0, 1))):
        glNormal3f(*n)
        glVertex2f(x, 0)
        glVertex2f(x, W)
    glEnd()
    h = unit((0, 0, 2))  # light (0,0,1,0), infinite viewer
    for x in (3, 15, 16, 28):
        t = (x + 0.5) / W
        n = unit(((1 - t) * -a + t * a, 0, 1))
        s = max(dot(n, h), 0) ** 40
        assert px(x, 7) == rgb8((s, s, s)), x
    # Gouraud would give the same colour at every x (both vertices have the same n·h).
    glShadeModel(GL_SMOOTH)
    glBegin(GL_QUAD_STRIP)
    for x, n in ((0, (-a, 0, 1)), (W, (a, 0, 1))):
        glNormal3f(*n)
        glVertex2f(x, 0)
        glVertex2f(x, W)
    glEnd()
    assert px(3, 7) == px(16, 7)


@pytest.mark.parametrize("back_shininess,expected", [(0.0, 255), (91.0, 0)])
def test_zero_shininess_as_mesa(back_shininess, expected):
    """Mesa 22.3.6 (measured): front shininess 0 gives a specular factor of 1 wherever
    n·L > 0 only while no active shininess is non-zero (here the back one, with two-sided
    lighting); otherwise it evaluates max(n·h, 0)^0, which is 0 where n·h ≤ 0."""
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT1)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    glLightfv(GL_LIGHT1, GL_SPECULAR, (1, 1, 1, 1))
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (0, 0, 0, 1))
    glLightfv(GL_LIGHT1, GL_POSITION, (0.1, 0, -1, 0))  # n·L > 0 but n·h < 0 for n = −z
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 0)
    glMaterialf(GL_BACK, GL_SHININESS, back_shininess)
    full_quad(normal=(0, 0, -1))  # front facing (counter-clockwise), normal away from the eye
    assert px(8, 8) == (expected,) * 3
