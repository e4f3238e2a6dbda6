"""GLUT (freeglut 3.4) headless, with PyOpenGL's names and constant values (``OpenGL.GLUT``).

A window is a :class:`phong.gl.Context` of the window's size; there is no
screen, no event queue and no input. What a classic program sees:

- glutInit / glutInitDisplayMode / glutInitWindowSize / Position store their
  arguments; glutCreateWindow makes a context of the window size (``phong run
  --size`` overrides it) and makes it current.
- Callbacks (display, reshape, keyboard, special, mouse, motion, idle, timer,
  ...) are stored. glutMainLoop runs the reshape callback (or freeglut's default
  ``glViewport(0, 0, w, h)``), then display, and returns. Under ``phong run
  --frames N`` it runs N displays, with the timer and idle callbacks between
  them on a virtual clock (GLUT_ELAPSED_TIME): a frame is 1/60 s, or the wait
  until the next timer when there is no idle callback.
- A frame is taken at each glutSwapBuffers, and at the end of a display
  callback that did not swap (single-buffered programs). A window opened
  without GLUT_ALPHA has no alpha bits, as on X11: its frames have alpha 255.
- glutSolid* / glutWire* shapes (freeglut's extensions included: cylinder,
  rhombic dodecahedron, Sierpinski sponge, teacup, teaspoon) are drawn exactly as
  freeglut 3.4 draws them (:mod:`phong.gl.shapes`): client vertex + normal arrays,
  glDrawElements / glDrawArrays, arrays disabled afterwards, the current normal
  untouched. Wire shapes are GL_LINES / GL_LINE_STRIP / GL_LINE_LOOP draws.
- Stroke text (glutStrokeCharacter, glutStrokeString, glutStrokeWidth(f),
  glutStrokeLength(f), glutStrokeHeight) is fg_font.c's: glBegin(GL_LINE_STRIP) /
  glVertex2f / glEnd per strip of freeglut's two stroke fonts
  (:mod:`phong.gl._stroke_fonts`), then glTranslatef by the character's width.
- Bitmap text: freeglut's seven bitmap fonts (:mod:`phong.gl._bitmap_fonts`) drawn
  with glBitmap at the raster position, as fg_font.c does.
- Menus, cursors, window titles and other window-manager calls are accepted and do
  nothing.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from phong.gl import shapes as _shapes
from phong.gl._constants import (
    GL_FLOAT,
    GL_LINE_STRIP,
    GL_NORMAL_ARRAY,
    GL_POINTS,
    GL_TEXTURE_COORD_ARRAY,
    GL_UNSIGNED_SHORT,
    GL_VERTEX_ARRAY,
)

# --- constants: PyOpenGL 3.1.10's OpenGL.GLUT values ---------------------------------
GLUT_3_2_CORE_PROFILE = 2048
GLUT_ACCUM = 4
GLUT_ACTION_CONTINUE_EXECUTION = 2
GLUT_ACTION_EXIT = 0
GLUT_ACTION_GLUTMAINLOOP_RETURNS = 1
GLUT_ACTION_ON_WINDOW_CLOSE = 505
GLUT_ACTIVE_ALT = 4
GLUT_ACTIVE_CTRL = 2
GLUT_ACTIVE_SHIFT = 1
GLUT_ALLOW_DIRECT_CONTEXT = 1
GLUT_ALPHA = 8
GLUT_API_VERSION = 4
GLUT_AUX = 4096
GLUT_AUX1 = 4096
GLUT_AUX2 = 8192
GLUT_AUX3 = 16384
GLUT_AUX4 = 32768
GLUT_BLUE = 2
GLUT_BORDERLESS = 2048
GLUT_CAPTIONLESS = 1024
GLUT_COMPATIBILITY_PROFILE = 2
GLUT_CORE_PROFILE = 1
GLUT_CREATE_NEW_CONTEXT = 0
GLUT_CURSOR_BOTTOM_LEFT_CORNER = 19
GLUT_CURSOR_BOTTOM_RIGHT_CORNER = 18
GLUT_CURSOR_BOTTOM_SIDE = 13
GLUT_CURSOR_CROSSHAIR = 9
GLUT_CURSOR_CYCLE = 5
GLUT_CURSOR_DESTROY = 3
GLUT_CURSOR_FULL_CROSSHAIR = 102
GLUT_CURSOR_HELP = 4
GLUT_CURSOR_INFO = 2
GLUT_CURSOR_INHERIT = 100
GLUT_CURSOR_LEFT_ARROW = 1
GLUT_CURSOR_LEFT_RIGHT = 11
GLUT_CURSOR_LEFT_SIDE = 14
GLUT_CURSOR_NONE = 101
GLUT_CURSOR_RIGHT_ARROW = 0
GLUT_CURSOR_RIGHT_SIDE = 15
GLUT_CURSOR_SPRAY = 6
GLUT_CURSOR_TEXT = 8
GLUT_CURSOR_TOP_LEFT_CORNER = 16
GLUT_CURSOR_TOP_RIGHT_CORNER = 17
GLUT_CURSOR_TOP_SIDE = 12
GLUT_CURSOR_UP_DOWN = 10
GLUT_CURSOR_WAIT = 7
GLUT_DEBUG = 1
GLUT_DEPTH = 16
GLUT_DEVICE_IGNORE_KEY_REPEAT = 610
GLUT_DEVICE_KEY_REPEAT = 611
GLUT_DIRECT_RENDERING = 1
GLUT_DISPLAY_MODE_POSSIBLE = 400
GLUT_DOUBLE = 2
GLUT_DOWN = 0
GLUT_ELAPSED_TIME = 700
GLUT_ENTERED = 1
GLUT_FORCE_DIRECT_CONTEXT = 3
GLUT_FORCE_INDIRECT_CONTEXT = 0
GLUT_FORWARD_COMPATIBLE = 2
GLUT_FULLY_COVERED = 3
GLUT_FULLY_RETAINED = 1
GLUT_FULL_SCREEN = 1
GLUT_GAME_MODE_ACTIVE = 0
GLUT_GAME_MODE_DISPLAY_CHANGED = 6
GLUT_GAME_MODE_HEIGHT = 3
GLUT_GAME_MODE_PIXEL_DEPTH = 4
GLUT_GAME_MODE_POSSIBLE = 1
GLUT_GAME_MODE_REFRESH_RATE = 5
GLUT_GAME_MODE_WIDTH = 2
GLUT_GREEN = 1
GLUT_GUARD_CALLBACKS = 0
GLUT_HAS_DIAL_AND_BUTTON_BOX = 603
GLUT_HAS_JOYSTICK = 612
GLUT_HAS_KEYBOARD = 600
GLUT_HAS_MOUSE = 601
GLUT_HAS_OVERLAY = 802
GLUT_HAS_SPACEBALL = 602
GLUT_HAS_TABLET = 604
GLUT_HIDDEN = 0
GLUT_INDEX = 1
GLUT_INIT_DISPLAY_MODE = 504
GLUT_INIT_FLAGS = 514
GLUT_INIT_MAJOR_VERSION = 512
GLUT_INIT_MINOR_VERSION = 513
GLUT_INIT_PROFILE = 515
GLUT_INIT_STATE = 124
GLUT_INIT_WINDOW_HEIGHT = 503
GLUT_INIT_WINDOW_WIDTH = 502
GLUT_INIT_WINDOW_X = 500
GLUT_INIT_WINDOW_Y = 501
GLUT_JOYSTICK_AXES = 615
GLUT_JOYSTICK_BUTTONS = 614
GLUT_JOYSTICK_BUTTON_A = 1
GLUT_JOYSTICK_BUTTON_B = 2
GLUT_JOYSTICK_BUTTON_C = 4
GLUT_JOYSTICK_BUTTON_D = 8
GLUT_JOYSTICK_POLL_RATE = 616
GLUT_KEY_BEGIN = 6
GLUT_KEY_DELETE = 6
GLUT_KEY_DOWN = 103
GLUT_KEY_END = 107
GLUT_KEY_F1 = 1
GLUT_KEY_F10 = 10
GLUT_KEY_F11 = 11
GLUT_KEY_F12 = 12
GLUT_KEY_F2 = 2
GLUT_KEY_F3 = 3
GLUT_KEY_F4 = 4
GLUT_KEY_F5 = 5
GLUT_KEY_F6 = 6
GLUT_KEY_F7 = 7
GLUT_KEY_F8 = 8
GLUT_KEY_F9 = 9
GLUT_KEY_HOME = 106
GLUT_KEY_INSERT = 108
GLUT_KEY_LEFT = 100
GLUT_KEY_NUM_LOCK = 6
GLUT_KEY_PAGE_DOWN = 105
GLUT_KEY_PAGE_UP = 104
GLUT_KEY_REPEAT_DEFAULT = 2
GLUT_KEY_REPEAT_OFF = 0
GLUT_KEY_REPEAT_ON = 1
GLUT_KEY_RIGHT = 102
GLUT_KEY_UP = 101
GLUT_LAYER_IN_USE = 801
GLUT_LEFT = 0
GLUT_LEFT_BUTTON = 0
GLUT_LUMINANCE = 512
GLUT_MENU_IN_USE = 1
GLUT_MENU_NOT_IN_USE = 0
GLUT_MENU_NUM_ITEMS = 300
GLUT_MIDDLE_BUTTON = 1
GLUT_MULTISAMPLE = 128
GLUT_NORMAL = 0
GLUT_NORMAL_DAMAGED = 804
GLUT_NOT_VISIBLE = 0
GLUT_NO_RECOVERY = 1024
GLUT_NUM_BUTTON_BOX_BUTTONS = 607
GLUT_NUM_DIALS = 608
GLUT_NUM_MOUSE_BUTTONS = 605
GLUT_NUM_SPACEBALL_BUTTONS = 606
GLUT_NUM_TABLET_BUTTONS = 609
GLUT_OVERLAY = 1
GLUT_OVERLAY_DAMAGED = 805
GLUT_OVERLAY_POSSIBLE = 800
GLUT_OWNS_JOYSTICK = 613
GLUT_PARTIALLY_RETAINED = 2
GLUT_RED = 0
GLUT_RENDERING_CONTEXT = 509
GLUT_RGB = 0
GLUT_RGBA = 0
GLUT_RIGHT_BUTTON = 2
GLUT_SCREEN_HEIGHT = 201
GLUT_SCREEN_HEIGHT_MM = 203
GLUT_SCREEN_WIDTH = 200
GLUT_SCREEN_WIDTH_MM = 202
GLUT_SINGLE = 0
GLUT_SRGB = 4096
GLUT_STENCIL = 32
GLUT_STEREO = 256
GLUT_TRANSPARENT_INDEX = 803
GLUT_TRY_DIRECT_CONTEXT = 2
GLUT_UP = 1
GLUT_USE_CURRENT_CONTEXT = 1
GLUT_VIDEO_RESIZE_HEIGHT = 909
GLUT_VIDEO_RESIZE_HEIGHT_DELTA = 905
GLUT_VIDEO_RESIZE_IN_USE = 901
GLUT_VIDEO_RESIZE_POSSIBLE = 900
GLUT_VIDEO_RESIZE_WIDTH = 908
GLUT_VIDEO_RESIZE_WIDTH_DELTA = 904
GLUT_VIDEO_RESIZE_X = 906
GLUT_VIDEO_RESIZE_X_DELTA = 902
GLUT_VIDEO_RESIZE_Y = 907
GLUT_VIDEO_RESIZE_Y_DELTA = 903
GLUT_VISIBLE = 1
GLUT_WINDOW_ACCUM_ALPHA_SIZE = 114
GLUT_WINDOW_ACCUM_BLUE_SIZE = 113
GLUT_WINDOW_ACCUM_GREEN_SIZE = 112
GLUT_WINDOW_ACCUM_RED_SIZE = 111
GLUT_WINDOW_ALPHA_SIZE = 110
GLUT_WINDOW_BLUE_SIZE = 109
GLUT_WINDOW_BORDER_WIDTH = 506
GLUT_WINDOW_BUFFER_SIZE = 104
GLUT_WINDOW_COLORMAP_SIZE = 119
GLUT_WINDOW_CURSOR = 122
GLUT_WINDOW_DEPTH_SIZE = 106
GLUT_WINDOW_DOUBLEBUFFER = 115
GLUT_WINDOW_FORMAT_ID = 123
GLUT_WINDOW_GREEN_SIZE = 108
GLUT_WINDOW_HEADER_HEIGHT = 507
GLUT_WINDOW_HEIGHT = 103
GLUT_WINDOW_NUM_CHILDREN = 118
GLUT_WINDOW_NUM_SAMPLES = 120
GLUT_WINDOW_PARENT = 117
GLUT_WINDOW_RED_SIZE = 107
GLUT_WINDOW_RGBA = 116
GLUT_WINDOW_STENCIL_SIZE = 105
GLUT_WINDOW_STEREO = 121
GLUT_WINDOW_WIDTH = 102
GLUT_WINDOW_X = 100
GLUT_WINDOW_Y = 101
GLUT_XLIB_IMPLEMENTATION = 13
GLUT_VERSION = 508


# Bitmap and stroke fonts: opaque handles, as PyOpenGL's (text is not drawn).
class _Font:
    def __init__(self, name: str, height: int, width: int) -> None:
        self.name, self.height, self.width = name, height, width

    def __repr__(self) -> str:
        return self.name


GLUT_STROKE_ROMAN = _Font("GLUT_STROKE_ROMAN", 152, 104)
GLUT_STROKE_MONO_ROMAN = _Font("GLUT_STROKE_MONO_ROMAN", 152, 104)
GLUT_BITMAP_9_BY_15 = _Font("GLUT_BITMAP_9_BY_15", 15, 9)
GLUT_BITMAP_8_BY_13 = _Font("GLUT_BITMAP_8_BY_13", 13, 8)
GLUT_BITMAP_TIMES_ROMAN_10 = _Font("GLUT_BITMAP_TIMES_ROMAN_10", 14, 5)
GLUT_BITMAP_TIMES_ROMAN_24 = _Font("GLUT_BITMAP_TIMES_ROMAN_24", 29, 12)
GLUT_BITMAP_HELVETICA_10 = _Font("GLUT_BITMAP_HELVETICA_10", 14, 6)
GLUT_BITMAP_HELVETICA_12 = _Font("GLUT_BITMAP_HELVETICA_12", 16, 7)
GLUT_BITMAP_HELVETICA_18 = _Font("GLUT_BITMAP_HELVETICA_18", 23, 10)


# --------------------------------------------------------------------------------------
# Headless window system state
# --------------------------------------------------------------------------------------

_FRAME_MS = 1000.0 / 60.0  # virtual time between frames when nothing else sets the pace


class StopProgram(BaseException):
    """Raised to end a program run once the runner has all the frames it asked for."""


@dataclass
class RunConfig:
    """How :func:`glutMainLoop` behaves under ``phong run`` (set by phong.gl._run).

    size: window size overriding glutInitWindowSize; frames: how many frames to
    produce; on_frame(rgba (H,W,4) uint8) is called for each frame; keep: whether
    frames are also kept in memory (:func:`frames`) — ``phong run`` writes each one
    as it comes and keeps none, so its memory does not grow with the frame count.
    """

    size: tuple[int, int] | None = None
    frames: int = 1
    on_frame: Callable[[np.ndarray], None] | None = None
    keep: bool = True


@dataclass
class _Window:
    id: int
    title: str
    context: object
    display_mode: int
    x: int = 0
    y: int = 0
    callbacks: dict = field(default_factory=dict)
    redisplay: bool = True
    reshaped: bool = False

    @property
    def double(self) -> bool:
        return bool(self.display_mode & GLUT_DOUBLE)


@dataclass
class _Timer:
    due: float
    seq: int
    func: Callable
    value: int


class _Glut:
    """Everything freeglut keeps per process, for one headless run."""

    def __init__(self) -> None:
        self.initialised = False
        self.init_size = (300, 300)
        self.init_pos = (-1, -1)
        self.display_mode = GLUT_RGBA | GLUT_SINGLE | GLUT_DEPTH
        self.windows: dict[int, _Window] = {}
        self.current: _Window | None = None
        self.next_id = 1
        self.idle: Callable | None = None
        self.timers: list[_Timer] = []
        self.timer_seq = 0
        self.clock_ms = 0.0
        self.leave = False
        self.in_display: _Window | None = None
        self.in_main_loop = False
        self.swapped_in_display = False
        self.frames: list[np.ndarray] = []
        self.frame_count = 0          # frames produced (kept or not)
        self.config: RunConfig | None = None
        self.options: dict[int, int] = {}
        self.menus = 0
        self.teapot_normal_size: dict[tuple, float] = {}  # freeglut caches teaset normals
        self.shape_cache: dict = {}


_S = _Glut()


def _reset(config: RunConfig | None = None) -> None:
    """Forget all windows, callbacks and caches (a fresh process), optionally for a run."""
    global _S
    _S = _Glut()
    _S.config = config


def frames() -> list[np.ndarray]:
    """The frames produced and kept so far ((H,W,4) uint8, top row first), oldest first."""
    return list(_S.frames)


def frame_count() -> int:
    """How many frames the run has produced (kept in memory or not)."""
    return _S.frame_count


def _GL():
    from phong.gl import GL

    return GL


def _window() -> _Window:
    if _S.current is None:
        raise RuntimeError("freeglut: no current window (call glutCreateWindow first)")
    return _S.current


def _emit_frame(win: _Window) -> None:
    ctx = win.context
    ctx.finish()
    rgba = ctx.read_rgba()
    if not win.display_mode & GLUT_ALPHA:
        rgba[..., 3] = 255  # a window without GLUT_ALPHA has no alpha bits: reads as 1.0
    cfg = _S.config
    if cfg is not None and _S.frame_count >= cfg.frames:
        return  # more frames than asked for: the run has what it needs
    _S.frame_count += 1
    if cfg is None or cfg.keep:
        _S.frames.append(rgba)
    if cfg is not None and cfg.on_frame is not None:
        cfg.on_frame(rgba)
    if cfg is not None and _S.frame_count >= cfg.frames and not _S.in_main_loop:
        # a program driving its own loop (glutMainLoopEvent, or swaps in a while loop)
        raise StopProgram


def _decode(s) -> str:
    return s.decode("utf-8", "replace") if isinstance(s, (bytes, bytearray)) else str(s)


# --------------------------------------------------------------------------------------
# Initialisation and windows
# --------------------------------------------------------------------------------------


def glutInit(*args):
    """Initialise GLUT; returns the argument list without GLUT's own options (as PyOpenGL)."""
    argv = list(args[0]) if len(args) == 1 and isinstance(args[0], (list, tuple)) else list(args)
    _S.initialised = True
    _S.clock_ms = 0.0
    out, i = [], 0
    with_value = {"-display", "-geometry"}
    flags = {"-direct", "-indirect", "-iconic", "-gldebug", "-sync"}
    while i < len(argv):
        a = _decode(argv[i])
        if a in with_value and i + 1 < len(argv):
            if a == "-geometry":
                _parse_geometry(_decode(argv[i + 1]))
            i += 2
            continue
        if a in flags:
            i += 1
            continue
        out.append(argv[i])
        i += 1
    return out


def _parse_geometry(spec: str) -> None:
    import re

    m = re.match(r"^(\d+)x(\d+)", spec)
    if m:
        _S.init_size = (int(m.group(1)), int(m.group(2)))


def glutInitDisplayMode(mode) -> None:
    _S.display_mode = int(mode)


def glutInitDisplayString(string) -> None:
    """Accepted; phong always has an RGBA8 + depth framebuffer."""


def glutInitWindowSize(width, height) -> None:
    _S.init_size = (int(width), int(height))


def glutInitWindowPosition(x, y) -> None:
    _S.init_pos = (int(x), int(y))


def glutInitContextVersion(major, minor) -> None:
    pass


def glutInitContextFlags(flags) -> None:
    pass


def glutInitContextProfile(profile) -> None:
    pass


def glutCreateWindow(title=b"") -> int:
    """A window = a phong GL context of the window size (``--size`` overrides), made current."""
    from phong.gl import _context

    size = _S.init_size
    if _S.config is not None and _S.config.size is not None:
        size = _S.config.size
    ctx = _context.make_context(int(size[0]), int(size[1]),
                                stencil=bool(_S.display_mode & GLUT_STENCIL),
                                accum=bool(_S.display_mode & GLUT_ACCUM))
    win = _Window(_S.next_id, _decode(title), ctx, _S.display_mode,
                  max(_S.init_pos[0], 0), max(_S.init_pos[1], 0))
    _S.next_id += 1
    _S.windows[win.id] = win
    _S.current = win
    _S.initialised = True
    return win.id


def glutCreateSubWindow(win, x, y, width, height) -> int:
    """Sub-windows get their own context (not composited into the parent's frame)."""
    from phong.gl import _context

    ctx = _context.make_context(int(width), int(height),
                                stencil=bool(_S.display_mode & GLUT_STENCIL),
                                accum=bool(_S.display_mode & GLUT_ACCUM))
    sub = _Window(_S.next_id, "", ctx, _S.display_mode, int(x), int(y))
    _S.next_id += 1
    _S.windows[sub.id] = sub
    _S.current = sub
    return sub.id


def glutDestroyWindow(win) -> None:
    from phong.gl import _context

    w = _S.windows.pop(int(win), None)
    if w is not None and _S.current is w:
        _S.current = next(iter(_S.windows.values()), None)
        _context.set_current(_S.current.context if _S.current else None)


def glutGetWindow() -> int:
    return _S.current.id if _S.current else 0


def glutSetWindow(win) -> None:
    from phong.gl import _context

    w = _S.windows.get(int(win))
    if w is not None:
        _S.current = w
        _context.set_current(w.context)


def glutReshapeWindow(width, height) -> None:
    win = _window()
    win.context.resize(int(width), int(height))
    win.reshaped = False  # reshape callback runs again before the next display
    win.redisplay = True


def glutPositionWindow(x, y) -> None:
    win = _window()
    win.x, win.y = int(x), int(y)


def glutFullScreen() -> None:
    """No screen: the window keeps its size (a deterministic frame size)."""


def glutFullScreenToggle() -> None:
    pass


def glutLeaveFullScreen() -> None:
    pass


def _noop(*args, **kwargs) -> None:
    return None


# Window-manager and input-device calls with nothing to do headless.
glutSetWindowTitle = glutSetIconTitle = glutShowWindow = glutHideWindow = _noop
glutIconifyWindow = glutPushWindow = glutPopWindow = glutSetCursor = _noop
glutWarpPointer = glutIgnoreKeyRepeat = glutSetKeyRepeat = glutReportErrors = _noop
glutEstablishOverlay = glutRemoveOverlay = glutUseLayer = glutShowOverlay = _noop
glutHideOverlay = glutPostOverlayRedisplay = glutPostWindowOverlayRedisplay = _noop
glutSetColor = glutCopyColormap = glutForceJoystickFunc = glutSetupVideoResizing = _noop
glutStopVideoResizing = glutVideoResize = glutVideoPan = glutLeaveGameMode = _noop
glutGameModeString = glutSetWindowData = glutSetMenuData = _noop


def glutGetColor(index, component) -> float:
    return -1.0


def glutLayerGet(query) -> int:
    return 0


def glutVideoResizeGet(query) -> int:
    return 0


def glutGameModeGet(query) -> int:
    return 0


def glutEnterGameMode() -> int:
    return 0


def glutGetWindowData():
    return None


def glutGetMenuData():
    return None


def glutExtensionSupported(name) -> int:
    return 0


def glutGetProcAddress(name):
    return None


def glutGetModifiers() -> int:
    return 0


def glutDeviceGet(query) -> int:
    q = int(query)
    if q in (GLUT_HAS_KEYBOARD, GLUT_HAS_MOUSE):
        return 1
    if q == GLUT_NUM_MOUSE_BUTTONS:
        return 3
    return 0


def glutGetModeValues(mode):
    return []


def glutSetOption(what, value) -> None:
    _S.options[int(what)] = int(value)


# --------------------------------------------------------------------------------------
# Callbacks
# --------------------------------------------------------------------------------------


def _window_callback(name: str):
    def register(func) -> None:
        win = _window()
        if func is None:
            win.callbacks.pop(name, None)
        else:
            win.callbacks[name] = func

    register.__name__ = name
    register.__doc__ = f"Store the window's {name[4:]} callback (None removes it)."
    return register


glutDisplayFunc = _window_callback("glutDisplayFunc")
glutReshapeFunc = _window_callback("glutReshapeFunc")
glutKeyboardFunc = _window_callback("glutKeyboardFunc")
glutKeyboardUpFunc = _window_callback("glutKeyboardUpFunc")
glutSpecialFunc = _window_callback("glutSpecialFunc")
glutSpecialUpFunc = _window_callback("glutSpecialUpFunc")
glutMouseFunc = _window_callback("glutMouseFunc")
glutMouseWheelFunc = _window_callback("glutMouseWheelFunc")
glutMotionFunc = _window_callback("glutMotionFunc")
glutPassiveMotionFunc = _window_callback("glutPassiveMotionFunc")
glutEntryFunc = _window_callback("glutEntryFunc")
glutVisibilityFunc = _window_callback("glutVisibilityFunc")
glutWindowStatusFunc = _window_callback("glutWindowStatusFunc")
glutCloseFunc = _window_callback("glutCloseFunc")
glutWMCloseFunc = _window_callback("glutWMCloseFunc")
glutOverlayDisplayFunc = _window_callback("glutOverlayDisplayFunc")
glutSpaceballMotionFunc = _window_callback("glutSpaceballMotionFunc")
glutSpaceballRotateFunc = _window_callback("glutSpaceballRotateFunc")
glutSpaceballButtonFunc = _window_callback("glutSpaceballButtonFunc")
glutButtonBoxFunc = _window_callback("glutButtonBoxFunc")
glutDialsFunc = _window_callback("glutDialsFunc")
glutTabletMotionFunc = _window_callback("glutTabletMotionFunc")
glutTabletButtonFunc = _window_callback("glutTabletButtonFunc")
glutMenuDestroyFunc = _window_callback("glutMenuDestroyFunc")


def glutJoystickFunc(func, pollInterval=0) -> None:
    _window().callbacks["glutJoystickFunc"] = func


def glutMenuStatusFunc(func) -> None:
    pass


glutMenuStateFunc = glutMenuStatusFunc


def glutIdleFunc(func) -> None:
    _S.idle = func


def glutTimerFunc(msecs, func, value) -> None:
    """Call func(value) once, msecs of (virtual) time from now."""
    _S.timer_seq += 1
    _S.timers.append(_Timer(_S.clock_ms + max(int(msecs), 0), _S.timer_seq, func, int(value)))


def glutPostRedisplay() -> None:
    if _S.current is not None:
        _S.current.redisplay = True


def glutPostWindowRedisplay(win) -> None:
    w = _S.windows.get(int(win))
    if w is not None:
        w.redisplay = True


# Menus: ids only.
def glutCreateMenu(func) -> int:
    _S.menus += 1
    return _S.menus


def glutGetMenu() -> int:
    return _S.menus


glutDestroyMenu = glutSetMenu = glutAddMenuEntry = glutAddSubMenu = _noop
glutChangeToMenuEntry = glutChangeToSubMenu = glutRemoveMenuItem = _noop
glutAttachMenu = glutDetachMenu = _noop


# --------------------------------------------------------------------------------------
# Frames and the main loop
# --------------------------------------------------------------------------------------


def glutSwapBuffers() -> None:
    """Present the window: each call is a frame."""
    win = _window()
    win.context.finish()
    if _S.in_display is win:
        _S.swapped_in_display = True
    _emit_frame(win)


def _reshape(win: _Window) -> None:
    from phong.gl import _context

    _context.set_current(win.context)
    _S.current = win
    w, h = win.context.width, win.context.height
    func = win.callbacks.get("glutReshapeFunc")
    if func is None:
        _GL().glViewport(0, 0, w, h)  # freeglut's default reshape
    else:
        func(w, h)
    win.reshaped = True


def _display(win: _Window) -> None:
    """Run the display callback; a frame at its end unless it swapped (single-buffer)."""
    from phong.gl import _context

    if not win.reshaped:
        _reshape(win)
    func = win.callbacks.get("glutDisplayFunc")
    if func is None:
        raise RuntimeError(f"freeglut: no display callback registered for window {win.id}")
    _context.set_current(win.context)
    _S.current = win
    win.redisplay = False
    _S.in_display, _S.swapped_in_display = win, False
    try:
        func()
    finally:
        _S.in_display = None
    if not _S.swapped_in_display:
        _emit_frame(win)


def _advance_time() -> None:
    """Advance the virtual clock one frame (or to the next timer), firing due timers."""
    step = _S.clock_ms + _FRAME_MS
    if _S.timers:
        first = min(t.due for t in _S.timers)
        target = min(step, first) if _S.idle is not None else max(first, _S.clock_ms)
    else:
        target = step
    _S.clock_ms = max(_S.clock_ms, target)
    while not _S.leave:
        due = [t for t in _S.timers if t.due <= _S.clock_ms]
        if not due:
            break
        t = min(due, key=lambda t: (t.due, t.seq))
        _S.timers.remove(t)
        t.func(t.value)


def _wanted() -> int:
    return _S.config.frames if _S.config is not None else 1


def glutMainLoopEvent() -> None:
    """One iteration of the loop: due timers, then the display of windows that need it
    (under ``phong run`` every window is displayed: each iteration is a frame)."""
    running = _S.config is not None
    if running and any(w.reshaped for w in _S.windows.values()):
        _advance_time()
    for win in list(_S.windows.values()):
        if "glutDisplayFunc" not in win.callbacks or win.id not in _S.windows:
            continue
        if running or win.redisplay or not win.reshaped:
            _display(win)


def glutMainLoop() -> None:
    """Headless main loop: reshape, display, then return — or, under ``phong run
    --frames N``, N displays with the idle and timer callbacks run between them
    (virtual clock: one frame = 1/60 s, or the wait for the next timer)."""
    if not _S.windows:
        raise RuntimeError("freeglut: glutMainLoop called with no windows created")
    if not any("glutDisplayFunc" in w.callbacks for w in _S.windows.values()):
        raise RuntimeError("freeglut: no display callback registered")
    _S.leave = False
    _S.in_main_loop = True
    try:
        wanted = _wanted()
        for win in list(_S.windows.values()):
            if "glutDisplayFunc" in win.callbacks:
                _display(win)
        while _S.frame_count < wanted and not _S.leave and _S.windows:
            _advance_time()
            if _S.idle is not None and not _S.leave:
                _S.idle()
            if _S.leave:
                break
            for win in list(_S.windows.values()):
                if "glutDisplayFunc" in win.callbacks:
                    _display(win)
    finally:
        _S.in_main_loop = False
        _S.leave = False


def glutLeaveMainLoop() -> None:
    _S.leave = True


def glutCheckLoop() -> None:
    glutMainLoopEvent()


# --------------------------------------------------------------------------------------
# State queries
# --------------------------------------------------------------------------------------


def glutGet(state) -> int:
    s = int(state)
    win = _S.current
    mode = win.display_mode if win else _S.display_mode
    if s == GLUT_ELAPSED_TIME:
        return int(_S.clock_ms)
    if s == GLUT_INIT_STATE:
        return int(_S.initialised)
    if s == GLUT_INIT_WINDOW_WIDTH:
        return _S.init_size[0]
    if s == GLUT_INIT_WINDOW_HEIGHT:
        return _S.init_size[1]
    if s == GLUT_INIT_WINDOW_X:
        return _S.init_pos[0]
    if s == GLUT_INIT_WINDOW_Y:
        return _S.init_pos[1]
    if s == GLUT_INIT_DISPLAY_MODE:
        return _S.display_mode
    if s == GLUT_SCREEN_WIDTH:
        return 1920
    if s == GLUT_SCREEN_HEIGHT:
        return 1080
    if s == GLUT_SCREEN_WIDTH_MM:
        return 508
    if s == GLUT_SCREEN_HEIGHT_MM:
        return 286
    if s == GLUT_DISPLAY_MODE_POSSIBLE:
        return 1
    if s == GLUT_VERSION:
        return 30400
    if s == GLUT_MENU_NUM_ITEMS:
        return 0
    if win is None:
        return 0
    if s == GLUT_WINDOW_WIDTH:
        return win.context.width
    if s == GLUT_WINDOW_HEIGHT:
        return win.context.height
    if s == GLUT_WINDOW_X:
        return win.x
    if s == GLUT_WINDOW_Y:
        return win.y
    if s in (GLUT_WINDOW_RED_SIZE, GLUT_WINDOW_GREEN_SIZE, GLUT_WINDOW_BLUE_SIZE):
        return 8
    if s == GLUT_WINDOW_ALPHA_SIZE:
        return 8 if mode & GLUT_ALPHA else 0
    if s == GLUT_WINDOW_BUFFER_SIZE:
        return 32 if mode & GLUT_ALPHA else 24
    if s == GLUT_WINDOW_DEPTH_SIZE:
        return 24 if mode & GLUT_DEPTH else 0
    if s == GLUT_WINDOW_STENCIL_SIZE:
        return 8 if mode & GLUT_STENCIL else 0
    if s in (GLUT_WINDOW_ACCUM_RED_SIZE, GLUT_WINDOW_ACCUM_GREEN_SIZE,
             GLUT_WINDOW_ACCUM_BLUE_SIZE, GLUT_WINDOW_ACCUM_ALPHA_SIZE):
        return 16 if mode & GLUT_ACCUM else 0
    if s == GLUT_WINDOW_DOUBLEBUFFER:
        return int(win.double)
    if s == GLUT_WINDOW_RGBA:
        return int(not mode & GLUT_INDEX)
    if s == GLUT_WINDOW_NUM_SAMPLES:
        return 0
    if s == GLUT_WINDOW_PARENT or s == GLUT_WINDOW_NUM_CHILDREN or s == GLUT_WINDOW_STEREO:
        return 0
    if s == GLUT_WINDOW_CURSOR:
        return GLUT_CURSOR_INHERIT
    return 0


# --------------------------------------------------------------------------------------
# Text: stroke and bitmap fonts as freeglut 3.4's fg_font.c draws them
# --------------------------------------------------------------------------------------

GLUT_STROKE_FONT_DRAW_JOIN_DOTS = 0x0206  # freeglut_ext.h: glutSetOption, also GL_POINTS


def _bitmap_font(font, caller: str):
    """freeglut's fghFontByID: the bitmap font's data, or None (with freeglut's warning)."""
    from phong.gl import _bitmap_fonts

    data = _bitmap_fonts.FONTS.get(getattr(font, "name", None))
    if data is None:
        import warnings

        warnings.warn(f"freeglut: {caller}: bitmap font {font!r} not found. Make sure "
                      "you're not passing a stroke font.", stacklevel=3)
    return data


def _bitmaps(calls) -> None:
    """glBitmap calls under fg_font.c's pixel store (tight, MSB first), the client's
    pixel store saved and restored around them (glPushClientAttrib)."""
    gl = _GL()
    gl.glPushClientAttrib(gl.GL_CLIENT_PIXEL_STORE_BIT)
    for pname, value in ((gl.GL_UNPACK_SWAP_BYTES, 0), (gl.GL_UNPACK_LSB_FIRST, 0),
                         (gl.GL_UNPACK_ROW_LENGTH, 0), (gl.GL_UNPACK_SKIP_ROWS, 0),
                         (gl.GL_UNPACK_SKIP_PIXELS, 0), (gl.GL_UNPACK_ALIGNMENT, 1)):
        gl.glPixelStorei(pname, value)
    try:
        for args in calls:
            gl.glBitmap(*args)
    finally:
        gl.glPopClientAttrib()


def glutBitmapCharacter(font, character) -> None:
    """glBitmap of the glyph at the raster position (origin xorig, yorig), advancing it
    by the glyph's width (fg_font.c); codes outside 1..255 draw nothing."""
    c = _character(character, "glutBitmapCharacter")
    data = _bitmap_font(font, "glutBitmapCharacter")
    if data is None or not 1 <= c < 256:
        return
    width, rows = data.chars[c]
    _bitmaps([(width, data.height, data.xorig, data.yorig, float(width), 0.0, rows)])


def glutBitmapString(font, string) -> None:
    """glutBitmapCharacter for each byte; a newline moves the raster position back to the
    line's start and down one font height (a glBitmap of size 0, as fg_font.c)."""
    text = _text_bytes(string, "glutBitmapString")
    data = _bitmap_font(font, "glutBitmapString")
    if data is None or not text:
        return
    calls, x = [], np.float32(0.0)
    for c in text:
        if c == 0x0A:
            calls.append((0, 0, 0.0, 0.0, float(-x), float(-data.height), None))
            x = np.float32(0.0)
        else:
            width, rows = data.chars[c]
            calls.append((width, data.height, data.xorig, data.yorig, float(width), 0.0, rows))
            x = np.float32(x + np.float32(width))
    _bitmaps(calls)


def _stroke_font(font, caller: str):
    """freeglut's fghStrokeByID: the font's data, or None (with freeglut's warning)."""
    from phong.gl import _stroke_fonts

    data = {"GLUT_STROKE_ROMAN": _stroke_fonts.ROMAN,
            "GLUT_STROKE_MONO_ROMAN": _stroke_fonts.MONO_ROMAN}.get(getattr(font, "name", None))
    if data is None:
        import warnings

        warnings.warn(f"freeglut: {caller}: stroke font {font!r} not found. Make sure "
                      "you're not passing a bitmap font.", stacklevel=3)
    return data


def _text_bytes(string, name: str) -> bytes:
    """The unsigned chars freeglut walks: bytes as given, str as UTF-8 (PyOpenGL's way),
    up to the first NUL (a C string)."""
    if string is None:
        return b""
    if isinstance(string, str):
        text = string.encode("utf-8")
    elif isinstance(string, (bytes, bytearray, memoryview)):
        text = bytes(string)
    else:
        try:
            text = bytes(int(c) & 0xFF for c in string)
        except (TypeError, ValueError):
            raise TypeError(f"{name}: string must be bytes or str; got "
                            f"{type(string).__name__}") from None
    return text.split(b"\0", 1)[0]


def _character(character, name: str) -> int:
    if isinstance(character, (str, bytes)) or not hasattr(character, "__index__"):
        raise TypeError(f"{name}: character must be an int (e.g. ord('a')); got "
                        f"{character!r}")
    return int(character)


def _draw_strips(strips, dots: bool) -> None:
    gl = _GL()
    begin, end, vertex = gl.glBegin, gl.glEnd, gl.glVertex2f
    for strip in strips:
        begin(GL_LINE_STRIP)
        for k in range(0, len(strip), 2):
            vertex(strip[k], strip[k + 1])
        end()
        if dots:
            begin(GL_POINTS)
            for k in range(0, len(strip), 2):
                vertex(strip[k], strip[k + 1])
            end()


def glutStrokeCharacter(font, character) -> None:
    """Draw one character as GL_LINE_STRIPs (glVertex2f, in font units: height
    glutStrokeHeight), then glTranslatef(its width, 0, 0) — fg_font.c's order."""
    c = _character(character, "glutStrokeCharacter")
    data = _stroke_font(font, "glutStrokeCharacter")
    if data is None or not 0 <= c < data.quantity:
        return
    glyph = data.chars.get(c)
    if glyph is None:
        return
    right, strips = glyph
    _draw_strips(strips, bool(_S.options.get(GLUT_STROKE_FONT_DRAW_JOIN_DOTS, 0)))
    _GL().glTranslatef(right, 0.0, 0.0)


def glutStrokeString(font, string) -> None:
    """glutStrokeCharacter for each byte below the font's size (no join dots, as freeglut);
    a newline moves back to the line's start and down one font height."""
    text = _text_bytes(string, "glutStrokeString")
    data = _stroke_font(font, "glutStrokeString")
    if data is None or not text:
        return
    gl = _GL()
    length = np.float32(0.0)
    for c in text:
        if c >= data.quantity:
            continue
        if c == 0x0A:
            gl.glTranslatef(float(-length), float(-data.height), 0.0)
            length = np.float32(0.0)
            continue
        glyph = data.chars.get(c)
        if glyph is None:
            continue
        right, strips = glyph
        _draw_strips(strips, False)
        length = np.float32(length + np.float32(right))
        gl.glTranslatef(right, 0.0, 0.0)


def glutBitmapWidth(font, character) -> int:
    """The glyph's width in pixels (its advance); 0 outside codes 1..255."""
    c = _character(character, "glutBitmapWidth")
    data = _bitmap_font(font, "glutBitmapWidth")
    if data is None or not 0 < c < 256:
        return 0
    return data.chars[c][0]


def glutStrokeWidthf(font, character) -> float:
    """The character's advance in font units (0.0 for a character the font lacks)."""
    c = _character(character, "glutStrokeWidth")
    data = _stroke_font(font, "glutStrokeWidth")
    if data is None or not 0 <= c < data.quantity or c not in data.chars:
        return 0.0
    return float(np.float32(data.chars[c][0]))  # a GLfloat, as PyOpenGL returns it


def glutStrokeWidth(font, character) -> int:
    """glutStrokeWidthf rounded as freeglut does: (int)(width + 0.5f)."""
    return int(np.float32(glutStrokeWidthf(font, character)) + np.float32(0.5))


def glutBitmapLength(font, string) -> int:
    """The widest line's width in pixels (fg_font.c)."""
    text = _text_bytes(string, "glutBitmapLength")
    data = _bitmap_font(font, "glutBitmapLength")
    if data is None or not text:
        return 0
    length = line = 0
    for c in text:
        if c == 0x0A:
            length, line = max(length, line), 0
        else:
            line += data.chars[c][0]
    return max(length, line)


def glutStrokeLengthf(font, string) -> float:
    """The widest line's length in font units (float sums, as freeglut)."""
    text = _text_bytes(string, "glutStrokeLength")
    data = _stroke_font(font, "glutStrokeLength")
    if data is None or not text:
        return 0.0
    length = line = np.float32(0.0)
    for c in text:
        if c >= data.quantity:
            continue
        if c == 0x0A:
            length, line = max(length, line), np.float32(0.0)
        elif c in data.chars:
            line = np.float32(line + np.float32(data.chars[c][0]))
    return float(max(length, line))


def glutStrokeLength(font, string) -> int:
    """glutStrokeLengthf rounded as freeglut does: (int)(length + 0.5f)."""
    return int(np.float32(glutStrokeLengthf(font, string)) + np.float32(0.5))


def glutBitmapHeight(font) -> int:
    """The font's line height in pixels (freeglut's table value)."""
    data = _bitmap_font(font, "glutBitmapHeight")
    return 0 if data is None else data.height


def glutStrokeHeight(font) -> float:
    """The font's height in font units (freeglut's table value, a float)."""
    data = _stroke_font(font, "glutStrokeHeight")
    return 0.0 if data is None else float(np.float32(data.height))


# --------------------------------------------------------------------------------------
# Geometry: freeglut 3.x draws with client arrays + glDrawElements / glDrawArrays
# --------------------------------------------------------------------------------------


def _draw(shape: _shapes.Shape) -> None:
    """Replay freeglut's draw: enable the vertex and normal arrays, point them at the
    shape, issue its draw calls, disable the arrays again (the current normal is untouched)."""
    if shape.empty:
        return
    gl = _GL()
    gl.glEnableClientState(GL_VERTEX_ARRAY)
    gl.glEnableClientState(GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, GL_FLOAT, 0, shape.vertices)
    gl.glNormalPointer(GL_FLOAT, 0, shape.normals)
    tex = shape.texcoords is not None and "glTexCoordPointer" in vars(gl)
    if tex:
        gl.glEnableClientState(GL_TEXTURE_COORD_ARRAY)
        gl.glTexCoordPointer(2, GL_FLOAT, 0, shape.texcoords)
    for d in shape.draws:
        if d.indices is not None:
            gl.glDrawElements(d.mode, len(d.indices), GL_UNSIGNED_SHORT, d.indices)
        else:
            gl.glDrawArrays(d.mode, d.first, d.count)
    gl.glDisableClientState(GL_VERTEX_ARRAY)
    gl.glDisableClientState(GL_NORMAL_ARRAY)
    if tex:
        gl.glDisableClientState(GL_TEXTURE_COORD_ARRAY)


def _cached(key, make):
    shape = _S.shape_cache.get(key)
    if shape is None:
        if len(_S.shape_cache) > 256:
            _S.shape_cache.clear()
        shape = _S.shape_cache[key] = make()
        # read-only: phong.gl._fastdraw keeps their converted rows and merges the draws
        for a in (shape.vertices, shape.normals, shape.texcoords,
                  *(d.indices for d in shape.draws)):
            while isinstance(a, np.ndarray):   # and the arrays they view
                a.flags.writeable = False
                a = a.base
    return shape


def _f32(x) -> float:
    return float(np.float32(x))


def _sphere(radius, slices, stacks, wire):
    key = ("sphere", _f32(radius), int(slices), int(stacks), wire)
    _draw(_cached(key, lambda: _shapes.sphere(radius, slices, stacks, wire)))


def _cone(base, height, slices, stacks, wire):
    key = ("cone", _f32(base), _f32(height), int(slices), int(stacks), wire)
    _draw(_cached(key, lambda: _shapes.cone(base, height, slices, stacks, wire)))


def _cylinder(radius, height, slices, stacks, wire):
    key = ("cylinder", _f32(radius), _f32(height), int(slices), int(stacks), wire)
    _draw(_cached(key, lambda: _shapes.cylinder(radius, height, slices, stacks, wire)))


def _torus(inner, outer, sides, rings, wire):
    key = ("torus", _f32(inner), _f32(outer), int(sides), int(rings), wire)
    _draw(_cached(key, lambda: _shapes.torus(inner, outer, sides, rings, wire)))


def _teaset(name, size, wire):
    # freeglut computes a teapot's (teacup's, teaspoon's) normals on its first call, solid
    # and wire separately, and reuses them (fg_teapot.c's inited flags).
    nsize = _S.teapot_normal_size.setdefault((name, wire), _f32(size))
    key = (name, _f32(size), nsize, wire)
    make = getattr(_shapes, name)
    _draw(_cached(key, lambda: make(size, wire, normal_size=nsize)))


def glutSolidSphere(radius, slices, stacks) -> None:
    _sphere(radius, slices, stacks, False)


def glutWireSphere(radius, slices, stacks) -> None:
    _sphere(radius, slices, stacks, True)


def glutSolidCone(base, height, slices, stacks) -> None:
    _cone(base, height, slices, stacks, False)


def glutWireCone(base, height, slices, stacks) -> None:
    _cone(base, height, slices, stacks, True)


def glutSolidCylinder(radius, height, slices, stacks) -> None:
    _cylinder(radius, height, slices, stacks, False)


def glutWireCylinder(radius, height, slices, stacks) -> None:
    _cylinder(radius, height, slices, stacks, True)


def glutSolidTorus(innerRadius, outerRadius, nsides, rings) -> None:
    _torus(innerRadius, outerRadius, nsides, rings, False)


def glutWireTorus(innerRadius, outerRadius, nsides, rings) -> None:
    _torus(innerRadius, outerRadius, nsides, rings, True)


def glutSolidCube(size) -> None:
    _draw(_cached(("cube", _f32(size), False), lambda: _shapes.cube(size)))


def glutWireCube(size) -> None:
    _draw(_cached(("cube", _f32(size), True), lambda: _shapes.cube(size, wire=True)))


def glutSolidTeapot(size) -> None:
    _teaset("teapot", size, False)


def glutWireTeapot(size) -> None:
    _teaset("teapot", size, True)


def glutSolidTeacup(size) -> None:
    _teaset("teacup", size, False)


def glutWireTeacup(size) -> None:
    _teaset("teacup", size, True)


def glutSolidTeaspoon(size) -> None:
    _teaset("teaspoon", size, False)


def glutWireTeaspoon(size) -> None:
    _teaset("teaspoon", size, True)


def _polyhedron(name: str, make, wire: bool):
    def draw() -> None:
        _draw(_cached((name, wire), lambda: make(wire=wire)))

    draw.__name__ = f"glut{'Wire' if wire else 'Solid'}{name}"
    return draw


glutSolidDodecahedron = _polyhedron("Dodecahedron", _shapes.dodecahedron, False)
glutWireDodecahedron = _polyhedron("Dodecahedron", _shapes.dodecahedron, True)
glutSolidIcosahedron = _polyhedron("Icosahedron", _shapes.icosahedron, False)
glutWireIcosahedron = _polyhedron("Icosahedron", _shapes.icosahedron, True)
glutSolidOctahedron = _polyhedron("Octahedron", _shapes.octahedron, False)
glutWireOctahedron = _polyhedron("Octahedron", _shapes.octahedron, True)
glutSolidTetrahedron = _polyhedron("Tetrahedron", _shapes.tetrahedron, False)
glutWireTetrahedron = _polyhedron("Tetrahedron", _shapes.tetrahedron, True)
glutSolidRhombicDodecahedron = _polyhedron("RhombicDodecahedron",
                                           _shapes.rhombic_dodecahedron, False)
glutWireRhombicDodecahedron = _polyhedron("RhombicDodecahedron",
                                          _shapes.rhombic_dodecahedron, True)


def _sponge(levels, offset, scale, wire):
    off = tuple(float(o) for o in np.asarray(offset, np.float64).ravel()[:3])
    key = ("sponge", int(levels), off, _f32(scale), wire)
    _draw(_cached(key, lambda: _shapes.sierpinski_sponge(levels, off, scale, wire)))


def glutSolidSierpinskiSponge(num_levels, offset, scale) -> None:
    _sponge(num_levels, offset, scale, False)


def glutWireSierpinskiSponge(num_levels, offset, scale) -> None:
    _sponge(num_levels, offset, scale, True)


# Every other GLUT name PyOpenGL exports: NullFunctions raising NullFunctionError when
# called, and constants; GLUT's text calls warn that they draw nothing yet.
from phong.gl import _missing  # noqa: E402

_missing.install(globals(), "GLUT")

__all__ = sorted(n for n in dir() if n.startswith(("glut", "GLUT_")))
