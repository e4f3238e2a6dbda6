"""The real freeglut (libglut.so.3, Debian's libglut3.12) without a window system.

freeglut's shape and stroke-font functions need no window: they check only
``fgState.Initialised`` (which glutInit sets after opening an X display) and,
finding no current freeglut window, take their GL 1.1 path — client vertex
arrays and glDrawElements / glDrawArrays for the shapes, glBegin / glVertex2f /
glEnd / glTranslatef for the stroke fonts — into whatever GL context is current.
libglut's GL calls go through libglvnd's dispatch, so with a
:class:`phong.reference.mesa.MesaSession` current they reach Mesa. This module
sets ``fgState.Initialised`` (its offset follows from the first fields of
``SFG_State`` in freeglut 3.4's fg_internal.h) and gives the functions typed
ctypes signatures; :func:`stroke_font` reads freeglut's compiled stroke font
tables (``fgStrokeRoman``, ``fgStrokeMonoRoman``, from fg_stroke_roman.c and
fg_stroke_mono_roman.c).

Nothing in phong's core imports this module; the tests and the reference do.
"""

from __future__ import annotations

import ctypes
import ctypes.util
from typing import Any

__all__ = ["FreeglutUnavailable", "load", "stroke_font", "font_handle", "bitmap_font", "SHAPES",
           "BITMAP_FONTS"]


class FreeglutUnavailable(RuntimeError):
    """libglut.so.3 cannot be loaded here (the message says how to install it)."""


# glutWire* / glutSolid* and their argument types (freeglut_std.h, freeglut_ext.h)
_D, _I = ctypes.c_double, ctypes.c_int
SHAPES: dict[str, tuple] = {
    "Sphere": (_D, _I, _I), "Cone": (_D, _D, _I, _I), "Cylinder": (_D, _D, _I, _I),
    "Torus": (_D, _D, _I, _I), "Cube": (_D,), "Teapot": (_D,), "Teacup": (_D,),
    "Teaspoon": (_D,), "Dodecahedron": (), "Icosahedron": (), "Octahedron": (),
    "Tetrahedron": (), "RhombicDodecahedron": (),
    "SierpinskiSponge": (_I, ctypes.POINTER(ctypes.c_double), _D),
}


class _XYUse(ctypes.Structure):
    _fields_ = [("X", ctypes.c_int), ("Y", ctypes.c_int), ("Use", ctypes.c_ubyte)]


class _StateHead(ctypes.Structure):
    """The first fields of fg_internal.h's SFG_State (freeglut 3.x)."""

    _fields_ = [("Position", _XYUse), ("Size", _XYUse), ("DisplayMode", ctypes.c_uint),
                ("Initialised", ctypes.c_ubyte)]


class _StrokeVertex(ctypes.Structure):
    _fields_ = [("X", ctypes.c_float), ("Y", ctypes.c_float)]


class _StrokeStrip(ctypes.Structure):
    _fields_ = [("Number", ctypes.c_int), ("Vertices", ctypes.POINTER(_StrokeVertex))]


class _StrokeChar(ctypes.Structure):
    _fields_ = [("Right", ctypes.c_float), ("Number", ctypes.c_int),
                ("Strips", ctypes.POINTER(_StrokeStrip))]


class _StrokeFont(ctypes.Structure):
    _fields_ = [("Name", ctypes.c_char_p), ("Quantity", ctypes.c_int),
                ("Height", ctypes.c_float),
                ("Characters", ctypes.POINTER(ctypes.POINTER(_StrokeChar)))]


class _BitmapFont(ctypes.Structure):
    """fg_internal.h's SFG_Font (bitmap fonts)."""

    _fields_ = [("Name", ctypes.c_char_p), ("Quantity", ctypes.c_int), ("Height", ctypes.c_int),
                ("Characters", ctypes.POINTER(ctypes.POINTER(ctypes.c_ubyte))),
                ("xorig", ctypes.c_float), ("yorig", ctypes.c_float)]


#: GLUT's bitmap font names -> (the exported handle, freeglut's SFG_Font table).
BITMAP_FONTS = {
    "GLUT_BITMAP_8_BY_13": ("glutBitmap8By13", "fgFontFixed8x13"),
    "GLUT_BITMAP_9_BY_15": ("glutBitmap9By15", "fgFontFixed9x15"),
    "GLUT_BITMAP_TIMES_ROMAN_10": ("glutBitmapTimesRoman10", "fgFontTimesRoman10"),
    "GLUT_BITMAP_TIMES_ROMAN_24": ("glutBitmapTimesRoman24", "fgFontTimesRoman24"),
    "GLUT_BITMAP_HELVETICA_10": ("glutBitmapHelvetica10", "fgFontHelvetica10"),
    "GLUT_BITMAP_HELVETICA_12": ("glutBitmapHelvetica12", "fgFontHelvetica12"),
    "GLUT_BITMAP_HELVETICA_18": ("glutBitmapHelvetica18", "fgFontHelvetica18"),
}

_lib: dict[str, Any] = {}


def load() -> ctypes.CDLL:
    """libglut.so.3 with fgState.Initialised set and typed signatures; cached."""
    if "lib" in _lib:
        return _lib["lib"]
    names = ["libglut.so.3", ctypes.util.find_library("glut")]
    errors = []
    for name in names:
        if not name:
            continue
        try:
            lib = ctypes.CDLL(name)
            break
        except OSError as e:
            errors.append(str(e))
    else:
        raise FreeglutUnavailable(
            "libglut.so.3 (freeglut 3.4) is not installed: apt-get install libglut3.12 "
            f"({'; '.join(errors) or 'not found'})")
    _StateHead.in_dll(lib, "fgState").Initialised = 1
    for shape, args in SHAPES.items():
        for kind in ("Wire", "Solid"):
            fn = getattr(lib, f"glut{kind}{shape}")
            fn.argtypes, fn.restype = list(args), None
    vp = ctypes.c_void_p
    lib.glutStrokeCharacter.argtypes, lib.glutStrokeCharacter.restype = [vp, ctypes.c_int], None
    lib.glutStrokeString.argtypes, lib.glutStrokeString.restype = [vp, ctypes.c_char_p], None
    lib.glutStrokeWidth.argtypes, lib.glutStrokeWidth.restype = [vp, ctypes.c_int], ctypes.c_int
    lib.glutStrokeWidthf.argtypes = [vp, ctypes.c_int]
    lib.glutStrokeWidthf.restype = ctypes.c_float
    lib.glutStrokeLength.argtypes = [vp, ctypes.c_char_p]
    lib.glutStrokeLength.restype = ctypes.c_int
    lib.glutStrokeLengthf.argtypes = [vp, ctypes.c_char_p]
    lib.glutStrokeLengthf.restype = ctypes.c_float
    lib.glutStrokeHeight.argtypes, lib.glutStrokeHeight.restype = [vp], ctypes.c_float
    lib.glutBitmapCharacter.argtypes, lib.glutBitmapCharacter.restype = [vp, ctypes.c_int], None
    lib.glutBitmapString.argtypes, lib.glutBitmapString.restype = [vp, ctypes.c_char_p], None
    lib.glutBitmapWidth.argtypes, lib.glutBitmapWidth.restype = [vp, ctypes.c_int], ctypes.c_int
    lib.glutBitmapLength.argtypes = [vp, ctypes.c_char_p]
    lib.glutBitmapLength.restype = ctypes.c_int
    lib.glutBitmapHeight.argtypes, lib.glutBitmapHeight.restype = [vp], ctypes.c_int
    lib.glutSetOption.argtypes, lib.glutSetOption.restype = [ctypes.c_int, ctypes.c_int], None
    _lib["lib"] = lib
    return lib


def font_handle(which: str) -> ctypes.c_void_p:
    """GLUT_STROKE_ROMAN / GLUT_STROKE_MONO_ROMAN as freeglut_std.h defines them on X11:
    the address of the exported glutStrokeRoman / glutStrokeMonoRoman."""
    symbol = {"GLUT_STROKE_ROMAN": "glutStrokeRoman",
              "GLUT_STROKE_MONO_ROMAN": "glutStrokeMonoRoman",
              **{k: v[0] for k, v in BITMAP_FONTS.items()}}[which]
    return ctypes.c_void_p(ctypes.addressof(ctypes.c_void_p.in_dll(load(), symbol)))


def stroke_font(which: str) -> dict[str, Any]:
    """freeglut's compiled stroke font: {"name", "height", "quantity", "chars": {code:
    (right, [[x0, y0, x1, y1, ...], ...])}} with the float32 values as Python floats;
    characters freeglut leaves NULL are absent."""
    symbol = {"GLUT_STROKE_ROMAN": "fgStrokeRoman",
              "GLUT_STROKE_MONO_ROMAN": "fgStrokeMonoRoman"}[which]
    font = _StrokeFont.in_dll(load(), symbol)
    chars = {}
    for code in range(font.Quantity):
        ptr = font.Characters[code]
        if not ptr:
            continue
        ch = ptr.contents
        strips = []
        for i in range(ch.Number):
            st = ch.Strips[i]
            strips.append([c for j in range(st.Number)
                           for c in (st.Vertices[j].X, st.Vertices[j].Y)])
        chars[code] = (ch.Right, strips)
    return {"name": font.Name.decode(), "height": font.Height, "quantity": font.Quantity,
            "chars": chars}


def bitmap_font(which: str) -> dict[str, Any]:
    """freeglut's compiled bitmap font (fg_font_data.c): {"name", "quantity", "height",
    "xorig", "yorig", "chars": {code: (width, bytes)}} where bytes are the glBitmap rows
    (bottom row first, ceil(width / 8) bytes a row, MSB first) after the width byte."""
    font = _BitmapFont.in_dll(load(), BITMAP_FONTS[which][1])
    chars = {}
    for code in range(font.Quantity):
        ptr = font.Characters[code]
        if not ptr:
            continue
        width = ptr[0]
        n = (width + 7) // 8 * font.Height
        chars[code] = (width, bytes(ptr[1:1 + n]))
    return {"name": font.Name.decode(), "quantity": font.Quantity, "height": font.Height,
            "xorig": font.xorig, "yorig": font.yorig, "chars": chars}
