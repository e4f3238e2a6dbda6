"""Run an unmodified PyOpenGL program on phong.gl and collect its frames.

For the duration of a run, ``OpenGL``, ``OpenGL.GL``, ``OpenGL.GLU``,
``OpenGL.GLUT`` (and ``OpenGL.GLUT.freeglut``), ``OpenGL.error``, a minimal
``OpenGL.arrays`` and ``OpenGL.arrays.vbo`` (PyOpenGL's VBO class) are served by phong.gl: they are placed in ``sys.modules``
and a meta-path finder turns any other ``OpenGL.*`` import into a clear
ImportError, so the real PyOpenGL is never loaded. Everything is put back
afterwards. The program runs as if started with ``python program.py``:
``__name__ == "__main__"``, ``sys.argv = [program, *argv]``, its directory
first on ``sys.path``.
"""

from __future__ import annotations

import importlib.abc
import runpy
import sys
import traceback
import types
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

PYOPENGL_VERSION = "3.1.10"

# PyOpenGL's package-level flags; ERROR_CHECKING is forwarded to phong.gl.
_FLAGS = {
    "ERROR_LOGGING": False, "ERROR_ON_COPY": False, "ARRAY_SIZE_CHECKING": True,
    "CONTEXT_CHECKING": False, "STORE_POINTERS": True, "FULL_LOGGING": False,
    "ALLOW_NUMPY_SCALARS": False, "UNSIGNED_BYTE_IMAGES_AS_STRING": True,
    "FORWARD_COMPATIBLE_ONLY": False, "SIZE_1_ARRAY_UNPACK": True, "USE_ACCELERATE": False,
    "MODULE_ANNOTATIONS": False, "WARN_ON_FORMAT_UNAVAILABLE": False,
}  # fmt: skip


class _OpenGLPackage(types.ModuleType):
    """Stands in for the ``OpenGL`` package; ``OpenGL.ERROR_CHECKING`` is phong.gl's."""

    def __getattr__(self, name):
        if name == "ERROR_CHECKING":
            import phong.gl

            return phong.gl.ERROR_CHECKING
        raise AttributeError(f"module 'OpenGL' (served by phong.gl) has no attribute {name!r}")

    def __setattr__(self, name, value):
        if name == "ERROR_CHECKING":
            import phong.gl

            phong.gl.ERROR_CHECKING = bool(value)
            return
        super().__setattr__(name, value)


def _array_module() -> types.ModuleType:
    """A minimal ``OpenGL.arrays``: typed array helpers returning NumPy arrays."""
    mod = types.ModuleType("OpenGL.arrays", "phong.gl's minimal stand-in for OpenGL.arrays")

    def handler(name: str, dtype):
        class _Typed:
            @staticmethod
            def asArray(value, typeCode=None):
                return np.ascontiguousarray(value, dtype=dtype)

            @staticmethod
            def zeros(dims, typeCode=None):
                return np.zeros(dims, dtype=dtype)

            @staticmethod
            def arrayByteCount(value):
                return np.asarray(value, dtype=dtype).nbytes

        _Typed.__name__ = name
        return _Typed

    for name, dt in (("GLfloatArray", np.float32), ("GLdoubleArray", np.float64),
                     ("GLintArray", np.int32), ("GLuintArray", np.uint32),
                     ("GLshortArray", np.int16), ("GLushortArray", np.uint16),
                     ("GLbyteArray", np.int8), ("GLubyteArray", np.uint8)):
        setattr(mod, name, handler(name, dt))
    mod.ArrayDatatype = handler("ArrayDatatype", None)
    mod.GLvoidpArray = handler("GLvoidpArray", np.uint64)
    mod.__all__ = [n for n in vars(mod) if n.startswith(("GL", "Array"))]
    from phong.gl import _vbo

    vbo = types.ModuleType("OpenGL.arrays.vbo", _vbo.__doc__)
    vbo.VBO, vbo.VBOOffset = _vbo.VBO, _vbo.VBOOffset
    vbo.__all__ = ["VBO", "VBOOffset"]
    mod.vbo = vbo
    return mod


def _error_module() -> types.ModuleType:
    from phong.gl import _errors

    mod = types.ModuleType("OpenGL.error", "phong.gl's errors, with OpenGL.error's names")
    mod.Error = _errors.Error
    mod.GLError = _errors.GLError
    mod.NullFunctionError = _errors.NullFunctionError
    mod.GLerror = _errors.GLError
    mod.GLUError = _errors.GLUError
    mod.GLUTError = type("GLUTError", (_errors.Error,), {})
    mod.CopyError = type("CopyError", (_errors.Error,), {})
    mod.NoContext = type("NoContext", (_errors.Error,), {})
    return mod


class _Unsupported(importlib.abc.MetaPathFinder):
    """Any ``OpenGL.*`` module phong.gl does not serve: a clear ImportError."""

    def find_spec(self, fullname, path=None, target=None):
        if fullname.startswith("OpenGL.") and fullname not in sys.modules:
            raise ModuleNotFoundError(
                f"No module named {fullname!r}: phong run serves OpenGL.GL, OpenGL.GLU, "
                "OpenGL.GLUT, OpenGL.error, OpenGL.arrays and OpenGL.arrays.vbo only",
                name=fullname,
            )
        return None


def _aliases() -> dict[str, types.ModuleType]:
    from phong.gl import GL, GLU, GLUT

    pkg = _OpenGLPackage("OpenGL", "PyOpenGL's names, served by phong.gl")
    pkg.__path__ = []  # a package, so submodule imports reach the finder
    pkg.__version__ = PYOPENGL_VERSION
    for k, v in _FLAGS.items():
        setattr(pkg, k, v)
    version = types.ModuleType("OpenGL.version")
    version.__version__ = PYOPENGL_VERSION
    mods = {
        "OpenGL": pkg,
        "OpenGL.GL": GL,
        "OpenGL.GLU": GLU,
        "OpenGL.GLUT": GLUT,
        "OpenGL.GLUT.freeglut": GLUT,
        "OpenGL.error": _error_module(),
        "OpenGL.arrays": _array_module(),
        "OpenGL.version": version,
    }
    mods["OpenGL.arrays.vbo"] = mods["OpenGL.arrays"].vbo
    for full, mod in mods.items():
        if "." in full and full.count(".") == 1:
            setattr(pkg, full.split(".")[1], mod)
    return mods


class _Serving:
    """Context manager: the OpenGL.* aliases in sys.modules for the run only."""

    def __enter__(self):
        self.saved = {k: v for k, v in sys.modules.items() if k == "OpenGL" or
                      k.startswith("OpenGL.")}
        for k in self.saved:
            del sys.modules[k]
        sys.modules.update(_aliases())
        self.finder = _Unsupported()
        sys.meta_path.insert(0, self.finder)
        return self

    def __exit__(self, *exc):
        for k in [k for k in sys.modules if k == "OpenGL" or k.startswith("OpenGL.")]:
            del sys.modules[k]
        sys.modules.update(self.saved)
        if self.finder in sys.meta_path:
            sys.meta_path.remove(self.finder)
        return False


class RunTimeout(BaseException):
    """The program ran past ``timeout`` seconds (a BaseException, so that the program's
    own ``except Exception`` does not swallow it)."""

    def __init__(self, seconds: float) -> None:
        super().__init__(f"the program did not finish within {seconds:g} s")
        self.seconds = seconds


class _Deadline:
    """``timeout`` seconds of wall time for the block (SIGALRM; the main thread only)."""

    def __init__(self, seconds: float | None) -> None:
        self.seconds = seconds

    def __enter__(self):
        if self.seconds is None:
            return self
        import signal
        import threading

        if threading.current_thread() is not threading.main_thread():
            raise RuntimeError("run_program(timeout=...) must be called from the main thread")

        def expire(signum, frame):
            raise RunTimeout(self.seconds)

        self.old = signal.signal(signal.SIGALRM, expire)
        signal.setitimer(signal.ITIMER_REAL, self.seconds)
        return self

    def __exit__(self, *exc):
        if self.seconds is not None:
            import signal

            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, self.old)
        return False


def run_program(path, size: tuple[int, int] | None = None, frames: int = 1,
                argv: Sequence[str] = (), on_frame: Callable[[np.ndarray], None] | None = None,
                timeout: float | None = None, keep_frames: bool = True,
                ) -> list[np.ndarray]:
    """Run a PyOpenGL/GLUT program headless on phong.gl; its frames, oldest first.

    Each frame is an (H, W, 4) uint8 image, top row first: one per glutSwapBuffers,
    or per display callback of a single-buffered program (see :mod:`phong.gl.GLUT`).
    ``size`` (width, height) overrides the program's glutInitWindowSize; ``frames``
    is how many frames to produce (glutMainLoop drives the idle and timer callbacks
    between them). A program that ends without a frame still gives one: one that
    registered a display callback but never called glutMainLoop gets the main loop
    run for it; one that drew at top level gives its window's (or context's) image.
    ``on_frame(rgba)`` is called as each frame is produced; ``keep_frames=False``
    keeps none in memory (the result is then empty). ``timeout`` (seconds) raises
    :class:`RunTimeout` in the program when it runs longer. Exceptions from the
    program propagate (SystemExit(0) / sys.exit() ends it normally), after
    ``on_frame`` has seen the frames made before them.
    """
    import phong.gl
    from phong.gl import GLUT, _context, _missing

    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"program not found: {str(path)!r}")
    frames = int(frames)
    if frames < 1:
        raise ValueError(f"frames must be >= 1; got {frames}")
    if size is not None:
        size = (int(size[0]), int(size[1]))
        if size[0] <= 0 or size[1] <= 0:
            raise ValueError(f"size must be positive; got {size[0]}x{size[1]}")
    if timeout is not None and not float(timeout) > 0:
        raise ValueError(f"timeout must be a positive number of seconds; got {timeout!r}")

    GLUT._reset(GLUT.RunConfig(size=size, frames=frames, on_frame=on_frame, keep=keep_frames))
    _missing.reset_warnings()  # "warns once per program"
    _context.set_current(None)
    saved_argv, saved_path = sys.argv, list(sys.path)
    saved_checking = phong.gl.ERROR_CHECKING
    sys.argv = [str(path), *map(str, argv)]
    sys.path.insert(0, str(path.resolve().parent))
    try:
        with _Serving(), _Deadline(None if timeout is None else float(timeout)):
            try:
                runpy.run_path(str(path), run_name="__main__")
            except GLUT.StopProgram:
                pass
            except SystemExit as e:
                if e.code not in (None, 0):
                    raise
            if GLUT.frame_count() == 0:
                _final_frame()
        return GLUT.frames()[:frames]
    finally:
        sys.argv = saved_argv
        sys.path[:] = saved_path
        phong.gl.ERROR_CHECKING = saved_checking


def _final_frame() -> None:
    """The frame of a program that ended without one (see run_program)."""
    from phong.gl import GLUT, _context

    try:
        windows = [w for w in GLUT._S.windows.values() if "glutDisplayFunc" in w.callbacks]
        if windows:      # callbacks registered, glutMainLoop never called
            GLUT.glutMainLoop()
            return
        win = GLUT._S.current
        if win is not None:
            GLUT._emit_frame(win)
            return
        ctx = _context._current
        if ctx is not None:   # no GLUT at all: the context the program drew into
            GLUT._S.config.frames = max(GLUT._S.config.frames, 1)
            GLUT._emit_frame(GLUT._Window(0, "", ctx, GLUT.GLUT_RGBA | GLUT.GLUT_ALPHA))
    except GLUT.StopProgram:
        pass


def format_program_error(exc: BaseException, program) -> str:
    """The program's traceback, from its own first frame on (the runner's frames cut)."""
    target = str(Path(program).resolve())
    tb = exc.__traceback__
    while tb is not None and str(Path(tb.tb_frame.f_code.co_filename).resolve()) != target:
        tb = tb.tb_next
    if tb is None:
        return "".join(traceback.format_exception_only(type(exc), exc))
    return "".join(traceback.format_exception(type(exc), exc, tb))


__all__ = ["run_program", "format_program_error", "RunTimeout"]
