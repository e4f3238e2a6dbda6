"""The fragment stage's operations against Mesa llvmpipe (issue 18): scissor (draws and
glClear), alpha test, stencil, blending, logic op and fog, each combined with lighting,
on the ordered path (docs/GL-SEMANTICS.md §14)."""

import numpy as np
import pytest

from phong.conformance.metrics import TARGETS, compare
from phong.conformance.runner import phong_render
from phong.reference import mesa

W = H = 96


def _match(draw, stencil=False, clear=(0, 0, 0, 0), min_drawn=300):
    """Render ``draw`` on both sides and check the targets; returns the comparison and
    the number of channels that differ at all (the figure docs/GL-SEMANTICS.md §14 gives)."""
    ref_rgba, ref_depth = mesa.MesaReference(W, H, stencil=stencil).render(draw)
    rgba, depth = phong_render(draw, W, H, stencil=stencil)
    c = compare(ref_rgba, ref_depth, rgba, depth,
                clear_rgba=np.array([round(v * 255) for v in clear], np.uint8))
    differ = int((ref_rgba != rgba).sum())
    print(f"max |Δ| {c.max_abs}, |Δ|>1 {c.count_gt1} px, coverage {c.coverage_mismatch} px, "
          f"channels differing {differ}")
    assert c.failures(TARGETS) == [], c
    assert c.both + c.coverage_mismatch >= min_drawn or differ == 0
    return c, differ, rgba


def _camera(GL, GLU, clear=(0.0, 0.0, 0.0, 0.0)):
    GL.glClearColor(*clear)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(40, 1, 1, 20)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(0, 0.4, 4, 0, 0, 0, 0, 1, 0)


def _lights(GL):
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (2, 3, 4, 1))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (0.6, 0.6, 0.6, 1))
    GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 30)


def _opaque_then_transparent(GL, GLU, GLUT, setup, alpha=0.45):
    """An opaque red sphere behind, a transparent blue one in front (depth mask off)."""
    _camera(GL, GLU, (0.1, 0.2, 0.3, 1.0))
    GL.glEnable(GL.GL_DEPTH_TEST)
    _lights(GL)
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.8, 0.2, 0.1, 1.0))
    GL.glPushMatrix()
    GL.glTranslatef(-0.4, 0.2, -0.8)
    GLUT.glutSolidSphere(0.8, 24, 18)
    GL.glPopMatrix()
    setup()
    GL.glDepthMask(GL.GL_FALSE)
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.2, 0.4, 0.9, alpha))
    GL.glTranslatef(0.35, -0.2, 0.3)
    GLUT.glutSolidSphere(0.7, 24, 18)
    GL.glDepthMask(GL.GL_TRUE)


_BLENDS = {
    "alpha": lambda GL: GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA),
    "additive": lambda GL: GL.glBlendFunc(GL.GL_ONE, GL.GL_ONE),
    "src_alpha_one": lambda GL: GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE),
    "modulate": lambda GL: GL.glBlendFunc(GL.GL_DST_COLOR, GL.GL_ZERO),
    "screen": lambda GL: GL.glBlendFunc(GL.GL_ONE_MINUS_DST_COLOR, GL.GL_ONE),
    "constant": lambda GL: (GL.glBlendColor(0.3, 0.55, 0.8, 0.4),
                            GL.glBlendFunc(GL.GL_CONSTANT_COLOR, GL.GL_ONE_MINUS_CONSTANT_COLOR)),
    "constant_alpha": lambda GL: (GL.glBlendColor(0.3, 0.55, 0.8, 0.4),
                                  GL.glBlendFunc(GL.GL_CONSTANT_ALPHA, GL.GL_ONE_MINUS_SRC_COLOR)),
    "saturate": lambda GL: GL.glBlendFunc(GL.GL_SRC_ALPHA_SATURATE, GL.GL_ONE),
    "dst_alpha": lambda GL: GL.glBlendFunc(GL.GL_ONE_MINUS_DST_ALPHA, GL.GL_DST_ALPHA),
    "separate": lambda GL: GL.glBlendFuncSeparate(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA,
                                                  GL.GL_ONE, GL.GL_ONE_MINUS_SRC_ALPHA),
    "subtract": lambda GL: (GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE),
                            GL.glBlendEquation(GL.GL_FUNC_SUBTRACT)),
    "reverse_subtract": lambda GL: (GL.glBlendFunc(GL.GL_ONE, GL.GL_SRC_ALPHA),
                                    GL.glBlendEquation(GL.GL_FUNC_REVERSE_SUBTRACT)),
    "min": lambda GL: GL.glBlendEquation(GL.GL_MIN),
    "max_separate": lambda GL: GL.glBlendEquationSeparate(GL.GL_MAX, GL.GL_FUNC_ADD),
}


@pytest.mark.parametrize("name", list(_BLENDS))
def test_blending_matches_mesa(mesa_ok, name):
    def draw(GL, GLU, GLUT):
        def setup():
            GL.glEnable(GL.GL_BLEND)
            _BLENDS[name](GL)
        _opaque_then_transparent(GL, GLU, GLUT, setup)

    c, _differ, _ = _match(draw, clear=(0.1, 0.2, 0.3, 1.0))
    assert c.max_abs <= 1   # the lit source's own last-level differences, never amplified


@pytest.mark.parametrize("shade", ["smooth", "flat"])
def test_transparent_sphere_under_colour_mask_and_two_sides(mesa_ok, shade):
    def draw(GL, GLU, GLUT):
        GL.glShadeModel(GL.GL_SMOOTH if shade == "smooth" else GL.GL_FLAT)

        def setup():
            GL.glEnable(GL.GL_BLEND)
            GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
            GL.glColorMask(GL.GL_TRUE, GL.GL_FALSE, GL.GL_TRUE, GL.GL_TRUE)
            GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, 1)
            GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
        _opaque_then_transparent(GL, GLU, GLUT, setup, alpha=0.6)

    c, _differ, _ = _match(draw, clear=(0.1, 0.2, 0.3, 1.0))
    assert c.max_abs <= 1   # the lit source's own last-level differences, never amplified


def _alpha_ramp(GL):
    GL.glBegin(GL.GL_QUADS)
    GL.glColor4f(0.85, 0.8, 0.12, 0.0)
    GL.glVertex3f(-1.3, -0.5, 0.5)
    GL.glColor4f(0.85, 0.8, 0.12, 1.0)
    GL.glVertex3f(1.3, -0.5, 0.5)
    GL.glVertex3f(1.3, 0.5, 0.5)
    GL.glColor4f(0.85, 0.8, 0.12, 0.0)
    GL.glVertex3f(-1.3, 0.5, 0.5)
    GL.glEnd()


@pytest.mark.parametrize("func, ref", [("GL_GREATER", 0.5), ("GL_LESS", 0.3),
                                       ("GL_GEQUAL", 0.2), ("GL_EQUAL", 1.0),
                                       ("GL_NOTEQUAL", 0.0), ("GL_NEVER", 0.0)])
def test_alpha_test_matches_mesa(mesa_ok, func, ref):
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glEnable(GL.GL_ALPHA_TEST)
        GL.glAlphaFunc(getattr(GL, func), ref)
        # an unlit quad whose alpha runs 0 → 1 left to right, then a lit sphere behind it
        _alpha_ramp(GL)
        _lights(GL)
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.3, 0.6, 0.8, 0.7))
        GLUT.glutSolidSphere(0.9, 24, 18)

    _match(draw, min_drawn=0)


@pytest.mark.parametrize("ref", [0.1, 0.37, 0.5, 0.7529412, 0.9])
def test_alpha_test_threshold_on_a_ramp(mesa_ok, ref):
    """Where exactly the test cuts a smooth alpha ramp (8-bit comparison, §14)."""
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        GL.glEnable(GL.GL_ALPHA_TEST)
        GL.glAlphaFunc(GL.GL_GREATER, ref)
        _alpha_ramp(GL)

    c, _differ, _ = _match(draw)
    # the same fragments pass (discarded ones keep the clear colour); the colours of the
    # kept ones differ from Mesa in the last level only where the plain ramp does
    assert c.coverage_mismatch == 0 and c.max_abs <= 1


def _stencil_scene(GL, GLU, GLUT, variant):
    _camera(GL, GLU, (0.2, 0.2, 0.2, 1.0))
    GL.glClearStencil(0)
    GL.glClear(GL.GL_STENCIL_BUFFER_BIT)
    GL.glEnable(GL.GL_STENCIL_TEST)
    GL.glEnable(GL.GL_DEPTH_TEST)
    # a disc-shaped mask: stencil 1 inside a torus' hole region, colour and depth untouched
    GL.glStencilFunc(GL.GL_ALWAYS, 1, 0xFF)
    GL.glStencilOp(GL.GL_KEEP, GL.GL_KEEP, GL.GL_REPLACE)
    GL.glColorMask(GL.GL_FALSE, GL.GL_FALSE, GL.GL_FALSE, GL.GL_FALSE)
    GL.glDepthMask(GL.GL_FALSE)
    GLUT.glutSolidSphere(0.9, 20, 14)
    GL.glColorMask(GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE)
    GL.glDepthMask(GL.GL_TRUE)
    _lights(GL)
    if variant == "inside":
        GL.glStencilFunc(GL.GL_EQUAL, 1, 0xFF)
        GL.glStencilOp(GL.GL_KEEP, GL.GL_KEEP, GL.GL_KEEP)
    elif variant == "outside":
        GL.glStencilFunc(GL.GL_NOTEQUAL, 1, 0xFF)
        GL.glStencilOp(GL.GL_KEEP, GL.GL_KEEP, GL.GL_KEEP)
    elif variant == "count":
        # overlaps counted: INCR where depth passes, INVERT where it fails, then show > 1
        GL.glStencilFunc(GL.GL_ALWAYS, 0, 0xFF)
        GL.glStencilOp(GL.GL_KEEP, GL.GL_INVERT, GL.GL_INCR)
    elif variant == "separate":
        GL.glStencilFuncSeparate(GL.GL_FRONT, GL.GL_EQUAL, 1, 0x01)
        GL.glStencilFuncSeparate(GL.GL_BACK, GL.GL_ALWAYS, 0, 0xFF)
        GL.glStencilOpSeparate(GL.GL_BACK, GL.GL_ZERO, GL.GL_DECR_WRAP, GL.GL_INCR_WRAP)
        GL.glStencilMaskSeparate(GL.GL_BACK, 0x0F)
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE, (0.9, 0.7, 0.2, 1.0))
    GL.glPushMatrix()
    GL.glRotatef(70, 1, 0, 0)
    GLUT.glutSolidTorus(0.25, 0.85, 20, 28)
    GL.glPopMatrix()
    GL.glTranslatef(0.5, -0.3, -0.5)
    GLUT.glutSolidCube(0.9)
    if variant in ("count", "separate"):
        GL.glStencilFunc(GL.GL_LESS, 1, 0xFF)   # shows where the count went above 1
        GL.glStencilOp(GL.GL_KEEP, GL.GL_KEEP, GL.GL_KEEP)
        GL.glDisable(GL.GL_DEPTH_TEST)
        GL.glDisable(GL.GL_LIGHTING)
        GL.glColor4f(0.1, 0.9, 0.3, 1.0)
        GL.glLoadIdentity()
        GL.glBegin(GL.GL_QUADS)
        for x, y in ((-3, -3), (3, -3), (3, 3), (-3, 3)):
            GL.glVertex3f(x, y, -5)
        GL.glEnd()


@pytest.mark.parametrize("variant", ["inside", "outside", "count", "separate"])
def test_stencil_matches_mesa(mesa_ok, variant):
    def draw(GL, GLU, GLUT):
        _stencil_scene(GL, GLU, GLUT, variant)

    _c, differ, _ = _match(draw, stencil=True, clear=(0.2, 0.2, 0.2, 1.0))


def test_stencil_without_a_stencil_buffer_passes(mesa_ok):
    """No GLUT_STENCIL: the test always passes and nothing is stored (GL 2.1 §4.1.5)."""
    def draw(GL, GLU, GLUT):
        _stencil_scene(GL, GLU, GLUT, "inside")

    _match(draw, stencil=False, clear=(0.2, 0.2, 0.2, 1.0))


def test_scissored_clear_and_draw(mesa_ok):
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU, (0.0, 0.0, 0.3, 1.0))
        GL.glEnable(GL.GL_SCISSOR_TEST)
        GL.glScissor(10, 20, 50, 40)
        GL.glClearColor(0.8, 0.4, 0.1, 1.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        GL.glColorMask(GL.GL_FALSE, GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE)
        GL.glScissor(40, -5, 80, 30)
        GL.glClearColor(0.0, 1.0, 1.0, 1.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        GL.glColorMask(GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE)
        GL.glScissor(30, 30, 45, 50)
        GL.glEnable(GL.GL_DEPTH_TEST)
        _lights(GL)
        GLUT.glutSolidSphere(1.0, 24, 18)
        GL.glDisable(GL.GL_SCISSOR_TEST)
        GL.glTranslatef(0.8, 0.8, -1)
        GLUT.glutSolidCube(0.5)

    c, _differ, _ = _match(draw, clear=(0.0, 0.0, 0.3, 1.0))
    assert c.max_abs <= 1 and c.coverage_mismatch == 0


def test_scissored_depth_and_stencil_clear(mesa_ok):
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU)
        GL.glEnable(GL.GL_DEPTH_TEST)
        _lights(GL)
        GLUT.glutSolidSphere(1.0, 24, 18)
        GL.glEnable(GL.GL_SCISSOR_TEST)
        GL.glScissor(0, 0, 48, 96)
        GL.glClearDepth(0.5)
        GL.glClearStencil(0x35)
        GL.glStencilMask(0x0F)
        GL.glClear(GL.GL_DEPTH_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)
        GL.glDisable(GL.GL_SCISSOR_TEST)
        GL.glStencilMask(0xFF)
        GL.glEnable(GL.GL_STENCIL_TEST)
        GL.glStencilFunc(GL.GL_EQUAL, 0x05, 0xFF)
        GL.glTranslatef(0, 0, 0.5)
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.1, 0.9, 0.2, 1.0))
        GLUT.glutSolidCube(1.2)

    _match(draw, stencil=True)


def _flat_quads(GL, colors, z):
    """Unlit quads in exact 8-bit colours (k/255), side by side across the window."""
    GL.glShadeModel(GL.GL_FLAT)
    GL.glBegin(GL.GL_QUADS)
    n = len(colors)
    for i, c in enumerate(colors):
        GL.glColor4ub(*c)
        x0, x1 = -2 + 4 * i / n, -2 + 4 * (i + 1) / n
        for x, y in ((x0, -2), (x1, -2), (x1, 2), (x0, 2)):
            GL.glVertex3f(x, y * (0.3 + 0.2 * z), z)
    GL.glEnd()
    GL.glShadeModel(GL.GL_SMOOTH)


@pytest.mark.parametrize("op", ["GL_CLEAR", "GL_AND", "GL_AND_REVERSE", "GL_COPY",
                                "GL_AND_INVERTED", "GL_NOOP", "GL_XOR", "GL_OR", "GL_NOR",
                                "GL_EQUIV", "GL_INVERT", "GL_OR_REVERSE", "GL_COPY_INVERTED",
                                "GL_OR_INVERTED", "GL_NAND", "GL_SET"])
def test_logic_op_matches_mesa(mesa_ok, op):
    """Every logic op on exact 8-bit colours: bit for bit."""
    def draw(GL, GLU, GLUT):
        GL.glClearColor(0.1, 0.2, 0.3, 1.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        _flat_quads(GL, [(200, 13, 77, 255), (5, 250, 128, 64), (93, 94, 95, 0)], 0.0)
        GL.glEnable(GL.GL_BLEND)            # ignored: the logic op replaces blending
        GL.glBlendFunc(GL.GL_ONE, GL.GL_ONE)
        GL.glEnable(GL.GL_COLOR_LOGIC_OP)
        GL.glLogicOp(getattr(GL, op))
        _flat_quads(GL, [(170, 85, 15, 240), (1, 2, 254, 128), (255, 0, 129, 7),
                         (33, 66, 99, 132)], 0.5)

    _c, differ, _ = _match(draw, clear=(0.1, 0.2, 0.3, 1.0), min_drawn=0)
    assert differ == 0


@pytest.mark.parametrize("op", ["GL_XOR", "GL_OR_REVERSE", "GL_EQUIV"])
def test_logic_op_on_lit_spheres(mesa_ok, op):
    """Over lit geometry a logic op differs from Mesa only where the lit colours
    themselves do (their last-level differences, which a bitwise op amplifies)."""
    # back faces culled: one source fragment per pixel, so that the plain render shows it
    def plain(GL, GLU, GLUT):
        _opaque_then_transparent(GL, GLU, GLUT, lambda: GL.glEnable(GL.GL_CULL_FACE))

    def behind(GL, GLU, GLUT):   # the destination alone: the front sphere writes nothing
        _opaque_then_transparent(GL, GLU, GLUT, lambda: GL.glColorMask(0, 0, 0, 0))

    def draw(GL, GLU, GLUT):
        def setup():
            GL.glEnable(GL.GL_CULL_FACE)
            GL.glEnable(GL.GL_COLOR_LOGIC_OP)
            GL.glLogicOp(getattr(GL, op))
        _opaque_then_transparent(GL, GLU, GLUT, setup)

    def mismatch(d):
        ref, _ = mesa.MesaReference(W, H).render(d)
        got, _ = phong_render(d, W, H)
        return (ref != got).any(axis=2)

    base, logic = mismatch(plain) | mismatch(behind), mismatch(draw)
    print(f"pixels differing: plain {base.sum()}, {op} {logic.sum()}")
    assert not (logic & ~base).any()
    assert logic.sum() <= 0.01 * W * H


def _fog_row(GL, GLU, GLUT, mode, source="depth", hint=None, separate=False):
    GL.glClearColor(0.5, 0.55, 0.6, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(45, 1, 1, 30)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(-2.5, 1.0, 3.0, 0.5, 0, -6, 0, 1, 0)
    GL.glEnable(GL.GL_DEPTH_TEST)
    _lights(GL)
    if separate:
        GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (1, 1, 1, 1))
    GL.glEnable(GL.GL_FOG)
    GL.glFogi(GL.GL_FOG_MODE, getattr(GL, mode))
    GL.glFogfv(GL.GL_FOG_COLOR, (0.5, 0.55, 0.6, 1.0))
    GL.glFogf(GL.GL_FOG_DENSITY, 0.15)
    GL.glFogf(GL.GL_FOG_START, 2.0)
    GL.glFogf(GL.GL_FOG_END, 14.0)
    if hint is not None:
        GL.glHint(GL.GL_FOG_HINT, getattr(GL, hint))
    if source == "coord":
        GL.glFogi(GL.GL_FOG_COORD_SRC, GL.GL_FOG_COORD)
    for i in range(5):
        GL.glPushMatrix()
        GL.glTranslatef(i * 0.6, 0, -i * 2.5)
        if source == "coord":
            GL.glFogCoordf(-(2.0 + 2.5 * i))    # Mesa takes |c| (§14)
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.9, 0.3 + 0.1 * i, 0.2, 1.0))
        GLUT.glutSolidSphere(0.8, 24, 18)
        GL.glPopMatrix()


@pytest.mark.parametrize("mode", ["GL_LINEAR", "GL_EXP", "GL_EXP2"])
@pytest.mark.parametrize("variant", ["depth", "coord", "nicest", "separate"])
def test_fog_matches_mesa(mesa_ok, mode, variant):
    def draw(GL, GLU, GLUT):
        _fog_row(GL, GLU, GLUT, mode, source="coord" if variant == "coord" else "depth",
                 hint="GL_NICEST" if variant == "nicest" else None,
                 separate=variant == "separate")

    _c, differ, _ = _match(draw, clear=(0.5, 0.55, 0.6, 1.0))


@pytest.mark.parametrize("variant", ["count", "separate"])
def test_stencil_values_match_mesa(mesa_ok, variant):
    """The stencil buffer itself, read back with glReadPixels(GL_STENCIL_INDEX)."""
    from phong.gl import _context

    def values(GL, GLU, GLUT):
        _stencil_scene(GL, GLU, GLUT, variant)
        return np.frombuffer(GL.glReadPixels(0, 0, W, H, GL.GL_STENCIL_INDEX,
                                             GL.GL_UNSIGNED_BYTE), np.uint8).reshape(H, W)

    with mesa.MesaSession(W, H, stencil=True):
        ref = values(*mesa.modules())
    from phong.conformance.runner import phong_modules

    _context.make_context(W, H, True)
    try:
        got = values(*phong_modules())
    finally:
        _context.set_current(None)
    print("stencil values:", np.unique(ref, return_counts=True))
    assert len(np.unique(ref)) > 2
    assert int((got != ref).sum()) <= 4, np.argwhere(got != ref)[:10]


@pytest.mark.parametrize("mode", ["GL_LINEAR", "GL_EXP2"])
@pytest.mark.parametrize("source", ["immediate", "array"])
def test_fog_coordinate_per_vertex(mesa_ok, mode, source):
    """glFogCoord per vertex (and a fog coordinate array) on a lit strip, negative ones
    included (Mesa fogs |c|)."""
    def draw(GL, GLU, GLUT):
        _camera(GL, GLU, (0.5, 0.55, 0.6, 1.0))
        _lights(GL)
        GL.glEnable(GL.GL_FOG)
        GL.glFogi(GL.GL_FOG_MODE, getattr(GL, mode))
        GL.glFogfv(GL.GL_FOG_COLOR, (0.5, 0.55, 0.6, 1.0))
        GL.glFogf(GL.GL_FOG_START, 0.0)
        GL.glFogf(GL.GL_FOG_END, 10.0)
        GL.glFogf(GL.GL_FOG_DENSITY, 0.25)
        GL.glFogi(GL.GL_FOG_COORD_SRC, GL.GL_FOG_COORD)
        xs = np.linspace(-1.4, 1.4, 8)
        verts = np.array([(x, y, 0.0) for x in xs for y in (-0.8, 0.8)], np.float32)
        coords = np.array([(-1) ** k * 1.3 * k for k in range(len(verts))], np.float32)
        GL.glNormal3f(0, 0, 1)
        if source == "immediate":
            GL.glBegin(GL.GL_TRIANGLE_STRIP)
            for v, c in zip(verts, coords, strict=True):
                GL.glFogCoordf(float(c))
                GL.glVertex3f(*map(float, v))
            GL.glEnd()
        else:
            GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
            GL.glEnableClientState(GL.GL_FOG_COORD_ARRAY)
            GL.glVertexPointer(3, GL.GL_FLOAT, 0, verts)
            GL.glFogCoordPointer(GL.GL_FLOAT, 0, coords)
            GL.glDrawArrays(GL.GL_TRIANGLE_STRIP, 0, len(verts))
            GL.glDisableClientState(GL.GL_FOG_COORD_ARRAY)
            GL.glDisableClientState(GL.GL_VERTEX_ARRAY)

    _match(draw, clear=(0.5, 0.55, 0.6, 1.0))
