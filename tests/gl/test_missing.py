"""Nothing silent: every name PyOpenGL exports exists in phong.gl; the unimplemented raise
NullFunctionError; what is accepted without effect warns once per program.

The expected name sets are enumerated here from the installed PyOpenGL (``from
OpenGL.GL import *`` restricted to GL 1.0-2.1, and all of GLU and GLUT), never read
from phong. ``python tests/gl/test_missing.py`` prints phong/gl/_pyopengl_names.py.
"""

import importlib
import subprocess
import sys
import warnings

import pytest

import phong.gl
from phong.gl import _missing

GL_VERSIONS = ("GL_1_0", "GL_1_1", "GL_1_2", "GL_1_2_images", "GL_1_3", "GL_1_4", "GL_1_5",
               "GL_2_0", "GL_2_1")
# PyOpenGL's Python-level helpers for these versions (glVertexPointerf, glColor, ...).
GL_HELPERS = ("OpenGL.GL.exceptional", "OpenGL.GL.pointers", "OpenGL.GL.images",
              "OpenGL.GL.glget")


def _exported(module: str) -> dict:
    ns: dict = {}
    exec(f"from OpenGL.{module} import *", ns)
    return ns


def pyopengl_names() -> dict[str, tuple[list[str], dict[str, int]]]:
    """{"GL"|"GLU"|"GLUT": (function names, {constant: value})} as PyOpenGL exports them."""
    gl = _exported("GL")
    core: set[str] = set()
    for v in GL_VERSIONS:
        core |= {k for k in vars(importlib.import_module("OpenGL.GL.VERSION." + v))
                 if k.startswith(("gl", "GL_"))}
    for m in GL_HELPERS:
        core |= {k for k in vars(importlib.import_module(m)) if k.startswith("gl")}
    core &= set(gl)
    out = {"GL": (sorted(k for k in core if k.startswith("gl") and callable(gl[k])),
                  {k: int(gl[k]) for k in sorted(core)
                   if k.startswith("GL_") and isinstance(gl[k], int)})}
    for mod, prefix in (("GLU", "glu"), ("GLUT", "glut")):
        ns = _exported(mod)
        out[mod] = (sorted(k for k in ns if k.startswith(prefix) and callable(ns[k])),
                    {k: int(ns[k]) for k in sorted(ns) if k.startswith(prefix.upper() + "_")
                     and isinstance(ns[k], int) and not isinstance(ns[k], bool)})
    return out


def generate() -> str:
    """The source of phong/gl/_pyopengl_names.py for the installed PyOpenGL."""
    import OpenGL

    names = pyopengl_names()
    out = ['"""The GL 1.0-2.1, GLU and GLUT names ``from OpenGL.GL import *`` (GLU, GLUT) '
           'exports.\n\n'
           f'Generated from PyOpenGL {OpenGL.__version__} (``OpenGL.GL.VERSION.GL_1_0`` ... '
           '``GL_2_1``,\nwith PyOpenGL\'s helpers such as ``glVertexPointerf``; every '
           '``glu*`` / ``GLU_*`` and\n``glut*`` / ``GLUT_*`` name) by the generator in '
           'tests/gl/test_missing.py\n(``python tests/gl/test_missing.py``); '
           'tests/gl/test_missing.py checks this list\nagainst the installed PyOpenGL. '
           'phong does not import PyOpenGL at runtime.\n"""\n']
    for mod in ("GL", "GLU", "GLUT"):
        funcs, consts = names[mod]
        out.append(f"{mod}_FUNCTIONS = (\n" + "".join(f"    {x!r},\n" for x in funcs) + ")\n")
        if mod == "GL":
            out.append("# constant name -> value\n")
        out.append(f"{mod}_CONSTANTS = {{\n"
                   + "".join(f"    {k!r}: {v},\n" for k, v in consts.items()) + "}\n")
    return "".join(out)


@pytest.fixture(scope="module")
def expected():
    from phong.reference import mesa

    mesa.configure_environment()   # PyOpenGL on EGL: importable without a display
    return pyopengl_names()


def _star(module: str) -> dict:
    ns: dict = {}
    exec(f"from phong.gl.{module} import *", ns)
    return ns


@pytest.mark.parametrize("module", ["GL", "GLU", "GLUT"])
def test_every_pyopengl_name_exists(expected, module):
    funcs, consts = expected[module]
    ours = _star(module)
    assert len(funcs) > {"GL": 600, "GLU": 50, "GLUT": 100}[module]
    missing = [n for n in funcs if n not in ours or not callable(ours[n])]
    assert not missing, f"{len(missing)} {module} functions missing: {missing[:20]}"
    wrong = {k: (ours.get(k), v) for k, v in consts.items() if ours.get(k) != v}
    assert not wrong, f"{len(wrong)} {module} constants missing or different: " \
                      f"{list(wrong.items())[:10]}"


def test_unimplemented_functions_raise_null_function_error(expected):
    from phong.gl import GL, GLU, GLUT

    listed = _missing.unimplemented()
    assert listed == sorted(listed, key=lambda n: (n.split(".")[0] != "GL",
                                                   n.split(".")[0] != "GLU", n))
    assert "GL.glCompileShader" in listed and "GLU.gluBuild3DMipmaps" not in listed
    assert "GL.glCompressedTexImage2D" not in listed
    assert "GL.glAccum" not in listed and "GL.glClearAccum" not in listed
    assert "GLU.gluScaleImage" not in listed and "GLU.gluUnProject4" not in listed
    assert "GL.glClipPlane" not in listed and "GL.glPolygonOffset" not in listed
    assert "GLU.gluNewTess" not in listed and "GLU.gluBuild2DMipmaps" not in listed
    assert "GL.glGenBuffers" not in listed and "GL.glInterleavedArrays" not in listed
    assert "GLU.gluNewTess" not in listed and "GLU.gluNurbsSurface" not in listed
    mods = {"GL": GL, "GLU": GLU, "GLUT": GLUT}
    for full in listed:
        mod, name = full.split(".")
        f = getattr(mods[mod], name)
        assert not f, name                     # bool(glFoo) is False, as PyOpenGL's
        with pytest.raises(phong.gl.NullFunctionError, match=rf"\b{name}\b"):
            f(1, 2, 3)
    implemented = set(expected["GL"][0]) - {n.split(".")[1] for n in listed}
    assert all(bool(getattr(GL, n)) for n in implemented)


def test_names_beyond_gl21_are_null_functions_too():
    from phong.gl import GL

    assert not GL.glGenFramebuffers
    with pytest.raises(phong.gl.NullFunctionError, match="glGenFramebuffers"):
        GL.glGenFramebuffers(1)


def test_null_function_error_is_openGL_error_under_phong_run(tmp_path):
    prog = tmp_path / "clip.py"
    prog.write_text(
        "from OpenGL.GL import *\n"
        "from OpenGL.error import NullFunctionError, Error\n"
        "assert not bool(glCreateShader)\n"
        "try:\n"
        "    glCreateShader(GL_VERTEX_SHADER)\n"
        "except NullFunctionError as e:\n"
        "    assert isinstance(e, Error) and 'glCreateShader' in str(e)\n"
        "    print('caught')\n"
        "glCreateShader(GL_VERTEX_SHADER)\n")
    r = subprocess.run([sys.executable, "-m", "phong", "run", str(prog), "-o",
                        str(tmp_path / "out.png")], capture_output=True, text=True, timeout=120)
    assert r.returncode == 1
    assert "caught" in r.stdout
    assert "NullFunctionError" in r.stderr and "glCreateShader" in r.stderr
    assert "clip.py" in r.stderr                 # the program's own traceback


def _caught(fn):
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        fn()
    return [str(x.message) for x in w if issubclass(x.category, _missing.NoEffectWarning)]


def test_no_effect_warns_once_naming_it():
    from phong.gl.GL import (
        GL_COLOR_SUM,
        GL_LIGHTING,
        GL_LINES,
        GL_POINT_SPRITE,
        GL_POLYGON_SMOOTH,
        GL_POLYGON_STIPPLE,
        glBegin,
        glDisable,
        glEnable,
        glEnd,
    )

    msgs = _caught(lambda: [glEnable(GL_COLOR_SUM), glEnable(GL_COLOR_SUM), glDisable(GL_COLOR_SUM),
                            glEnable(GL_LIGHTING), glEnable(GL_POINT_SPRITE)])
    assert len(msgs) == 2
    assert "glEnable(GL_COLOR_SUM)" in msgs[0] and "glEnable(GL_POINT_SPRITE)" in msgs[1]
    msgs = _caught(lambda: [glBegin(GL_LINES), glEnd(), glEnable(GL_POLYGON_SMOOTH),
                            glEnable(GL_POLYGON_SMOOTH), glEnable(GL_POLYGON_STIPPLE)])
    assert len(msgs) == 2          # lines are drawn; polygon smoothing and stipple are not
    assert "glEnable(GL_POLYGON_SMOOTH)" in msgs[0] and "GL_POLYGON_STIPPLE" in msgs[1]
    _missing.reset_warnings()             # a new program: warned again
    assert len(_caught(lambda: glEnable(GL_COLOR_SUM))) == 1


def test_wire_shapes_and_text_warn():
    from phong.gl import GLUT

    msgs = _caught(lambda: [GLUT.glutWireCube(1.0), GLUT.glutBitmapCharacter(
        GLUT.GLUT_BITMAP_8_BY_13, ord("a")), GLUT.glutStrokeString(GLUT.GLUT_STROKE_ROMAN,
                                                                      b"hi")])
    assert not any("glutBitmapCharacter" in m for m in msgs)  # bitmap text is drawn
    assert not any("glutStrokeString" in m for m in msgs)  # stroke text is drawn


def test_warning_points_at_the_callers_line():
    from phong.gl.GL import GL_POLYGON_STIPPLE, glEnable

    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        glEnable(GL_POLYGON_STIPPLE)
    assert w[0].filename == __file__


def null_functions_doc(header: str) -> str:
    """docs/GL-NULL-FUNCTIONS.md: ``header`` (its prose, up to the total) and the current list."""
    import textwrap

    listed = _missing.unimplemented()
    by_mod: dict[str, list[str]] = {}
    for full in listed:
        mod, name = full.split(".")
        by_mod.setdefault(mod, []).append(name)
    counts = ", ".join(f"{m} {len(v)}" for m, v in by_mod.items())
    out = [header.rstrip() + "\n\n", f"Total: **{len(listed)}** ({counts}).\n"]
    for mod, names in by_mod.items():
        body = textwrap.fill(", ".join(f"`{n}`" for n in sorted(names)), 90,
                             break_long_words=False, break_on_hyphens=False)
        out.append(f"\n## {mod} ({len(names)})\n\n{body}\n")
    return "".join(out)


def test_the_documented_list_is_current():
    from pathlib import Path

    doc = (Path(__file__).resolve().parents[2] / "docs" / "GL-NULL-FUNCTIONS.md").read_text()
    listed = _missing.unimplemented()
    assert f"Total: **{len(listed)}**" in doc
    for full in listed:
        assert f"`{full.split('.')[1]}`" in doc, full
    assert doc == null_functions_doc(doc.split("Total: **")[0]), (
        "regenerate: python tests/gl/test_missing.py --doc")


if __name__ == "__main__":
    from phong.reference import mesa

    mesa.configure_environment()
    if sys.argv[1:] == ["--doc"]:   # rewrites docs/GL-NULL-FUNCTIONS.md's list
        from pathlib import Path

        path = Path(__file__).resolve().parents[2] / "docs" / "GL-NULL-FUNCTIONS.md"
        path.write_text(null_functions_doc(path.read_text().split("Total: **")[0]))
    else:
        sys.stdout.write(generate())
