"""The classic GLUT lighting programs (tests/gl/classic/*.py) as conformance cases.

Each program is an ordinary GLUT program (``from OpenGL.GL import *`` or
``from phong.gl.GL import *``, glutInit … glutMainLoop). It is executed twice,
as ``__main__``, with its GL / GLU / GLUT imports served per side:

- **Mesa**: PyOpenGL's GL (+ GL_PHONG_WIN) and GLU, and the headless GLUT of
  :mod:`phong.reference.glut` (glutCreateWindow opens a Mesa context + FBO of
  the glutInitWindowSize size; shapes are phong.gl.shapes' freeglut arrays
  drawn through vertex arrays).
- **phong**: phong.gl's GL, GLU and GLUT, except the window-system part of
  GLUT: callback registration and glutMainLoop are served by this module so
  that both sides run the same one-frame protocol — glutMainLoop calls the
  reshape callback (or glViewport(0, 0, w, h), freeglut's default), then the
  display callback once, reads the frame and unwinds out of the program.
  glutCreateWindow / glutInitWindowSize and every shape are phong.gl.GLUT's.

"Drawn" for these programs: depth moved off 1.0 or colour differs from the
program's glClearColor (read back from the Mesa context).
"""

from __future__ import annotations

import builtins
import sys
import types
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["ClassicCase", "discover", "run_program_mesa", "run_program_phong",
           "DEFAULT_DIR"]

#: Where the GL-layer issue keeps the programs (relative to the repository root).
DEFAULT_DIR = Path("tests") / "gl" / "classic"

_MODULE_NAMES = ("GL", "GLU", "GLUT")


def discover(directory: str | Path | None = None) -> list[Path]:
    """The classic programs: ``*.py`` files in ``directory`` except ``_*`` / ``test_*``."""
    if directory is None:
        directory = _repo_root() / DEFAULT_DIR
    d = Path(directory)
    if not d.is_dir():
        return []
    return sorted(p for p in d.glob("*.py")
                  if not p.name.startswith(("_", "test_", "conftest")))


def _repo_root() -> Path:
    here = Path(__file__).resolve()
    for parent in here.parents:
        if (parent / "pyproject.toml").exists() and (parent / "tests").is_dir():
            return parent
    return Path.cwd()


def _importer(mods: dict[str, types.ModuleType]) -> Any:
    """An ``__import__`` that serves ``OpenGL.GL`` / ``phong.gl.GL`` (and GLU, GLUT) from mods."""
    real = builtins.__import__
    packages = {}
    for pkg in ("OpenGL", "phong.gl"):
        ns = types.ModuleType(pkg)
        for name in _MODULE_NAMES:
            setattr(ns, name, mods[name])
        packages[pkg] = ns

    def imp(name: str, globals: Any = None, locals: Any = None, fromlist: Any = (),
            level: int = 0) -> Any:
        if level == 0:
            for pkg, ns in packages.items():
                if name.startswith(pkg + ".") and name[len(pkg) + 1:] in _MODULE_NAMES:
                    if fromlist:
                        return mods[name[len(pkg) + 1:]]
                    top = types.ModuleType(pkg.split(".")[0])
                    if pkg == "phong.gl":
                        top.gl = ns
                    else:
                        for n in _MODULE_NAMES:
                            setattr(top, n, mods[n])
                    return top
                if name == pkg and fromlist and all(f in _MODULE_NAMES for f in fromlist):
                    return ns
        return real(name, globals, locals, fromlist, level)

    return imp


def _exec_program(path: Path, mods: dict[str, types.ModuleType], done: type) -> None:
    source = path.read_text()
    code = compile(source, str(path), "exec")
    bi = dict(vars(builtins))
    bi["__import__"] = _importer(mods)
    g = {"__name__": "__main__", "__file__": str(path), "__builtins__": bi}
    argv = sys.argv
    sys.argv = [str(path)]
    try:
        exec(code, g)
    except done:
        return
    finally:
        sys.argv = argv
    raise RuntimeError(f"{path.name} returned without reaching glutMainLoop")


def _clear_rgba(gl: Any) -> np.ndarray:
    c = np.asarray(gl.glGetFloatv(gl.GL_COLOR_CLEAR_VALUE), np.float64).ravel()[:4]
    return np.rint(np.clip(c, 0, 1) * 255).astype(np.uint8)


def run_program_mesa(path: str | Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(rgba, depth, clear_rgba) of the program's first frame on Mesa; row 0 = bottom."""
    from phong.reference import glut as mesa_glut
    from phong.reference import mesa

    gl, glu, glut = mesa.modules()
    mesa_glut.reset()
    clear: dict[str, np.ndarray] = {}
    display_wrapper = _capture_clear(glut, gl, clear)
    try:
        _exec_program(Path(path), {"GL": gl, "GLU": glu, "GLUT": display_wrapper},
                      mesa_glut.MainLoopDone)
        frame = dict(mesa_glut.LAST_FRAME)
    finally:
        mesa_glut.reset()
    return frame["rgba"], frame["depth"], clear["rgba"]


def _capture_clear(glut: types.ModuleType, gl: Any, out: dict) -> types.ModuleType:
    """GLUT module whose glutMainLoop also records glClearColor before the frame ends."""
    mod = types.ModuleType(glut.__name__)
    mod.__dict__.update({k: v for k, v in vars(glut).items() if not k.startswith("__")})
    inner = glut.glutMainLoop

    def glutMainLoop() -> None:
        try:
            inner()
        finally:
            out["rgba"] = _clear_rgba(gl)

    mod.glutMainLoop = glutMainLoop
    return mod


class _PhongDone(Exception):
    pass


def run_program_phong(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """(rgba, depth) of the program's first frame with phong.gl; row 0 = bottom."""
    from phong.conformance.runner import phong_modules
    from phong.gl import _context

    gl, glu, glut = phong_modules()
    callbacks: dict[str, Any] = {}
    frame: dict[str, np.ndarray] = {}
    mod = types.ModuleType("phong.gl.GLUT (one-frame main loop)")
    mod.__dict__.update({k: v for k, v in vars(glut).items() if not k.startswith("__")})

    def setter(key: str) -> Any:
        def register(fn: Any, *rest: Any) -> None:
            callbacks[key] = fn
        return register

    for fn_name, key in (("glutDisplayFunc", "display"), ("glutReshapeFunc", "reshape")):
        setattr(mod, fn_name, setter(key))
    for fn_name in ("glutKeyboardFunc", "glutSpecialFunc", "glutMouseFunc", "glutMotionFunc",
                    "glutPassiveMotionFunc", "glutIdleFunc", "glutTimerFunc",
                    "glutVisibilityFunc", "glutEntryFunc", "glutKeyboardUpFunc",
                    "glutSpecialUpFunc", "glutCloseFunc"):
        setattr(mod, fn_name, setter(fn_name))

    def glutMainLoop() -> None:
        ctx = _context.current()
        w, h = int(ctx.width), int(ctx.height)
        if "reshape" in callbacks:
            callbacks["reshape"](w, h)
        else:
            gl.glViewport(0, 0, w, h)
        if "display" in callbacks:
            callbacks["display"]()
        frame["rgba"] = np.ascontiguousarray(np.asarray(ctx.read_rgba(), np.uint8)[::-1])
        frame["depth"] = np.ascontiguousarray(np.asarray(ctx.read_depth(), np.float32)[::-1])
        raise _PhongDone()

    mod.glutMainLoop = glutMainLoop
    try:
        _exec_program(Path(path), {"GL": gl, "GLU": glu, "GLUT": mod}, _PhongDone)
    finally:
        _context.set_current(None)
    return frame["rgba"], frame["depth"]


@dataclass
class ClassicCase:
    """One classic program as a conformance case (rendered at its own window size)."""

    path: Path

    def __post_init__(self) -> None:
        self.path = Path(self.path)
        self.clear_rgba: np.ndarray | None = None

    @property
    def name(self) -> str:
        return f"classic-{self.path.stem}"

    def render_mesa(self) -> tuple[np.ndarray, np.ndarray]:
        rgba, depth, clear = run_program_mesa(self.path)
        self.clear_rgba = clear
        return rgba, depth

    def render_phong(self) -> tuple[np.ndarray, np.ndarray]:
        return run_program_phong(self.path)

    def features(self) -> list[str]:
        return ["classic", self.path.name]

    def describe(self) -> dict[str, Any]:
        return {"program": str(self.path)}
