"""phong.gl.GLUT: the headless window system and freeglut's shapes drawn through GL."""

import numpy as np
import pytest

from phong.gl import GLUT, _context
from phong.gl import shapes as S
from phong.gl.GL import *
from phong.gl.GLUT import *


@pytest.fixture(autouse=True)
def fresh_glut():
    GLUT._reset()
    yield
    GLUT._reset()


def window(w=64, h=48, mode=GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH):
    glutInit(["prog", "-display", ":0", "extra"])
    glutInitDisplayMode(mode)
    glutInitWindowSize(w, h)
    return glutCreateWindow(b"test")


def test_init_strips_glut_options_and_window_makes_context():
    assert glutInit(["prog", "-display", ":0", "-iconic", "a"]) == ["prog", "a"]
    glutInitWindowSize(80, 60)
    win = glutCreateWindow("t")
    assert win == 1 and glutGetWindow() == 1
    ctx = _context.current()
    assert (ctx.width, ctx.height) == (80, 60)
    assert glutGet(GLUT_WINDOW_WIDTH) == 80 and glutGet(GLUT_WINDOW_HEIGHT) == 60
    assert glutGet(GLUT_INIT_WINDOW_WIDTH) == 80
    assert glutGet(GLUT_WINDOW_DEPTH_SIZE) == 24 and glutGet(GLUT_WINDOW_DOUBLEBUFFER) == 0


def test_pyopengl_constant_values():
    assert (GLUT_RGB, GLUT_RGBA, GLUT_SINGLE, GLUT_DOUBLE, GLUT_DEPTH) == (0, 0, 0, 2, 16)
    assert (GLUT_WINDOW_WIDTH, GLUT_WINDOW_HEIGHT, GLUT_ELAPSED_TIME) == (102, 103, 700)
    assert (GLUT_LEFT_BUTTON, GLUT_DOWN, GLUT_KEY_UP, GLUT_KEY_F1) == (0, 0, 101, 1)


def test_main_loop_reshape_then_display_then_returns():
    window(40, 30)
    order = []
    glutReshapeFunc(lambda w, h: order.append(("reshape", w, h)))
    glutDisplayFunc(lambda: order.append(("display",)))
    glutKeyboardFunc(lambda *a: order.append("key"))
    glutIdleFunc(lambda: order.append("idle"))
    glutMainLoop()
    assert order == [("reshape", 40, 30), ("display",)]
    assert len(GLUT.frames()) == 1  # single-buffered: a frame at the end of display


def test_default_reshape_sets_the_viewport():
    window(40, 30)
    glViewport(0, 0, 1, 1)
    glutDisplayFunc(lambda: None)
    glutMainLoop()
    assert list(glGetIntegerv(GL_VIEWPORT)) == [0, 0, 40, 30]


def test_double_buffer_frames_at_swap_and_alpha():
    window(16, 16, GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)

    def display():
        glClearColor(1.0, 0.5, 0.0, 0.0)
        glClear(GL_COLOR_BUFFER_BIT)
        glutSwapBuffers()

    glutDisplayFunc(display)
    glutMainLoop()
    (frame,) = GLUT.frames()
    assert frame.shape == (16, 16, 4) and frame.dtype == np.uint8
    # no GLUT_ALPHA: the window has no alpha bits, alpha reads 255
    assert frame[0, 0].tolist() == [255, 128, 0, 255]


def test_alpha_kept_with_glut_alpha():
    window(8, 8, GLUT_DOUBLE | GLUT_RGBA | GLUT_ALPHA)

    def display():
        glClearColor(0.0, 0.0, 1.0, 0.0)
        glClear(GL_COLOR_BUFFER_BIT)
        glutSwapBuffers()

    glutDisplayFunc(display)
    glutMainLoop()
    assert GLUT.frames()[0][3, 3].tolist() == [0, 0, 255, 0]


def test_run_config_drives_timers_and_idle_on_a_virtual_clock():
    GLUT._reset(GLUT.RunConfig(size=(20, 10), frames=4))
    window(64, 64, GLUT_DOUBLE | GLUT_RGB)
    assert glutGet(GLUT_WINDOW_WIDTH) == 20  # --size overrides glutInitWindowSize
    seen = []

    def timer(v):
        seen.append(("timer", v, glutGet(GLUT_ELAPSED_TIME)))
        glutTimerFunc(100, timer, v + 1)
        glutPostRedisplay()

    glutDisplayFunc(lambda: (seen.append("display"), glutSwapBuffers()))
    glutTimerFunc(100, timer, 0)
    glutMainLoop()
    assert len(GLUT.frames()) == 4
    assert seen == ["display", ("timer", 0, 100), "display", ("timer", 1, 200), "display",
                    ("timer", 2, 300), "display"]


def test_idle_runs_between_frames_and_leave_main_loop():
    GLUT._reset(GLUT.RunConfig(frames=10))
    window(8, 8, GLUT_DOUBLE)
    count = []

    def idle():
        count.append(1)
        if len(count) == 3:
            glutLeaveMainLoop()

    glutDisplayFunc(glutSwapBuffers)
    glutIdleFunc(idle)
    glutMainLoop()
    assert len(count) == 3 and len(GLUT.frames()) == 3


def test_main_loop_without_display_callback_is_an_error():
    window()
    with pytest.raises(RuntimeError, match="display callback"):
        glutMainLoop()


def test_shape_leaves_normal_and_arrays_as_freeglut():
    window()
    glNormal3f(0.25, 0.5, 0.75)
    glutSolidSphere(1.0, 8, 6)
    glutSolidTeapot(0.5)
    glutWireTorus(0.2, 0.8, 6, 8)
    glutSolidSierpinskiSponge(2, (0.0, 0.0, 0.0), 1.0)
    glutSolidDodecahedron()
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_NORMAL), [0.25, 0.5, 0.75])
    assert not glIsEnabled(GL_VERTEX_ARRAY) and not glIsEnabled(GL_NORMAL_ARRAY)


def test_solid_cube_front_face_colour():
    """An unrotated glutSolidCube under an orthographic view: its +z face, hand-lit."""
    window(32, 32)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1, 1, -1, 1, -2, 2)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)  # default: directional along -z toward the scene, white
    glEnable(GL_DEPTH_TEST)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.5, 0.25, 1.0, 1.0])
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glutSolidCube(1.0)
    rgba = _context.current().read_rgba()
    # 0.2 * 0.2 ambient + diffuse * (n . L = 1), clamped
    expected = np.rint(np.clip(np.array([0.54, 0.29, 1.04]), 0, 1) * 255)
    assert rgba[16, 16, :3].tolist() == expected.tolist()
    assert rgba[1, 1, :3].tolist() == [0, 0, 0]  # outside the cube (edge 0.5 of 1)


def test_wire_shapes_draw_lines():
    """Wire shapes are GL_LINE_LOOPs / GL_LINE_STRIPs: drawn (their pixels against Mesa
    drawing with the real libglut: tests/gl/test_shapes_freeglut.py)."""
    window(16, 16)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glutWireCube(1.5)
    glutWireSphere(0.9, 8, 6)
    img = _context.current().read_rgba()[..., :3]
    assert 0 < (img.max(-1) > 0).sum() < 16 * 16  # lines, not filled faces


def test_teapot_normals_from_first_call(monkeypatch):
    window()
    sizes = []
    real = S.teapot
    monkeypatch.setattr(GLUT._shapes, "teapot",
                        lambda size, wire=False, normal_size=None:
                        sizes.append((size, normal_size)) or real(size, wire, normal_size))
    glutSolidTeapot(1.0)
    glutSolidTeapot(1.3)
    glutWireTeapot(2.0)
    assert sizes == [(1.0, 1.0), (1.3, 1.0), (2.0, 2.0)]


@pytest.mark.parametrize("name", ["teacup", "teaspoon"])
def test_teacup_teaspoon_normals_from_first_call(monkeypatch, name):
    window()
    sizes = []
    real = getattr(S, name)
    monkeypatch.setattr(GLUT._shapes, name,
                        lambda size, wire=False, normal_size=None:
                        sizes.append((size, wire, normal_size)) or real(size, wire, normal_size))
    solid, wire = (getattr(GLUT, f"glut{k}{name.capitalize()}") for k in ("Solid", "Wire"))
    solid(0.8)
    solid(1.5)
    wire(2.0)
    wire(0.5)
    assert sizes == [(0.8, False, np.float32(0.8)), (1.5, False, np.float32(0.8)),
                     (2.0, True, 2.0), (0.5, True, 2.0)]


def test_text_and_window_manager_calls_are_accepted():
    window()
    glutSetWindowTitle(b"x")
    glutBitmapCharacter(GLUT_BITMAP_HELVETICA_18, ord("a"))
    glutStrokeCharacter(GLUT_STROKE_ROMAN, ord("a"))
    assert glutBitmapWidth(GLUT_BITMAP_9_BY_15, ord("a")) == 9
    assert glutCreateMenu(lambda v: None) == 1
    glutAddMenuEntry(b"quit", 0)
    glutAttachMenu(GLUT_RIGHT_BUTTON)
    glutFullScreen()
    glutReshapeWindow(30, 20)
    assert glutGet(GLUT_WINDOW_WIDTH) == 30
