"""Every freeglut 3.4 shape, wire and solid, against the real libglut drawing into Mesa.

libglut.so.3 (phong.reference.freeglut) draws each shape into a Mesa context whose
transform feedback records every assembled line or triangle: object position,
normal and texture coordinate of each vertex, float32 as freeglut computed them
(phong.reference.capture). phong.gl.shapes' arrays and draw calls, assembled the
same way, must be equal bit for bit — same vertices, same order, same primitive
kind. NaN normals (a degenerate patch corner of the teacup) compare as NaN.
"""

import ctypes

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from phong.gl import shapes as S
from phong.reference import capture as cap
from phong.reference import freeglut, mesa

# Load Mesa now, at collection: PyOpenGL fixes its platform at its first import, and a
# test that imports OpenGL first (test_run.py) would leave no EGL reference for these.
MESA = mesa.available()

NORMAL0 = (0.5, -0.25, 0.125)      # current normal and texcoord before each draw: the
TEX0 = (0.75, 0.625, 0.0, 1.0)     # shapes must not depend on them (arrays override)

CASES = [
    ("Wire", "Sphere", (0.7, 8, 5)), ("Wire", "Sphere", (1.3, 17, 9)),
    ("Wire", "Sphere", (1.0, 3, 2)),
    ("Wire", "Cone", (0.5, 1.3, 17, 1)), ("Wire", "Cone", (1.0, 2.0, 8, 3)),
    ("Wire", "Cylinder", (1.2, 0.7, 30, 10)), ("Wire", "Cylinder", (0.5, 2.0, 5, 1)),
    ("Wire", "Torus", (0.3, 0.7, 20, 30)), ("Wire", "Torus", (0.25, 1.0, 3, 4)),
    ("Wire", "Cube", (1.0,)), ("Wire", "Cube", (2.5,)),
    ("Wire", "Teapot", (1.7,)), ("Wire", "Teapot", (0.5,)),
    ("Wire", "Teacup", (1.0,)), ("Wire", "Teacup", (2.2,)),
    ("Wire", "Teaspoon", (1.0,)), ("Wire", "Teaspoon", (0.4,)),
    ("Wire", "Dodecahedron", ()), ("Wire", "Icosahedron", ()), ("Wire", "Octahedron", ()),
    ("Wire", "Tetrahedron", ()), ("Wire", "RhombicDodecahedron", ()),
    ("Wire", "SierpinskiSponge", (2, (0.3, -0.1, 0.7), 1.3)),
    ("Wire", "SierpinskiSponge", (0, (0.0, 0.0, 0.0), 1.0)),
    ("Solid", "Sphere", (1.0, 16, 12)), ("Solid", "Cone", (1.0, 2.0, 8, 3)),
    ("Solid", "Cylinder", (1.2, 0.7, 30, 10)), ("Solid", "Torus", (0.25, 1.0, 8, 12)),
    ("Solid", "Cube", (2.5,)), ("Solid", "Teapot", (1.0,)), ("Solid", "Teapot", (0.5,)),
    ("Solid", "Teacup", (1.0,)), ("Solid", "Teacup", (0.8,)),
    ("Solid", "Teaspoon", (1.0,)), ("Solid", "Teaspoon", (1.9,)),
    ("Solid", "Dodecahedron", ()), ("Solid", "Icosahedron", ()),
    ("Solid", "Octahedron", ()), ("Solid", "Tetrahedron", ()),
    ("Solid", "RhombicDodecahedron", ()),
    ("Solid", "SierpinskiSponge", (3, (0.1, 0.2, 0.3), 0.9)),
]

MAKERS = {
    "Sphere": S.sphere, "Cone": S.cone, "Cylinder": S.cylinder, "Torus": S.torus,
    "Cube": S.cube, "Teapot": S.teapot, "Teacup": S.teacup, "Teaspoon": S.teaspoon,
    "Dodecahedron": S.dodecahedron, "Icosahedron": S.icosahedron,
    "Octahedron": S.octahedron, "Tetrahedron": S.tetrahedron,
    "RhombicDodecahedron": S.rhombic_dodecahedron, "SierpinskiSponge": S.sierpinski_sponge,
}
TEASET = ("Teapot", "Teacup", "Teaspoon")
_first_size: dict = {}   # freeglut keeps the normals of a teaset shape's first call


def libglut_draw(kind: str, name: str, args: tuple) -> None:
    lib = freeglut.load()
    fn = getattr(lib, f"glut{kind}{name}")
    if name == "SierpinskiSponge":
        fn(args[0], (ctypes.c_double * 3)(*args[1]), args[2])
    else:
        fn(*args)


def phong_shape(kind: str, name: str, args: tuple) -> S.Shape:
    wire = kind == "Wire"
    if name in TEASET:
        first = _first_size.setdefault((name, wire), args[0])
        return MAKERS[name](args[0], wire=wire, normal_size=first)
    return MAKERS[name](*args, wire=wire)


def shape_calls(shape: S.Shape) -> list[tuple]:
    """The immediate-mode equivalent of freeglut's array draws (positions w = 1)."""
    calls = []
    for d in shape.draws:
        calls.append(("begin", d.mode))
        for i in d.vertex_ids():
            calls.append(("normal", *shape.normals[i]))
            if shape.texcoords is not None:
                calls.append(("tex", *shape.texcoords[i]))
            calls.append(("vertex", *shape.vertices[i]))
        calls.append(("end",))
    return calls


def same(a: np.ndarray, b: np.ndarray) -> bool:
    a, b = np.asarray(a, np.float32), np.asarray(b, np.float32)
    if a.shape != b.shape:
        return False
    na, nb = np.isnan(a), np.isnan(b)
    return bool((na == nb).all() and (a[~na].view(np.uint32) == b[~nb].view(np.uint32)).all())


@pytest.fixture(scope="module")
def session():
    from phong.reference import mesa

    ok, why = mesa.available()
    if not ok:
        pytest.fail(f"Mesa llvmpipe reference unavailable: {why}", pytrace=False)
    try:
        freeglut.load()
    except freeglut.FreeglutUnavailable as e:
        pytest.fail(str(e), pytrace=False)
    with mesa.MesaSession(8, 8) as s:
        yield s


def captured(kind: str, name: str, args: tuple) -> cap.Captured:
    from OpenGL import GL

    def draw():
        GL.glNormal3f(*NORMAL0)
        GL.glTexCoord4f(*TEX0)
        libglut_draw(kind, name, args)

    return cap.capture(draw, cap.LINES if kind == "Wire" else cap.TRIANGLES)


@pytest.mark.parametrize("kind,name,args", CASES, ids=[f"{k}{n}{a}" for k, n, a in CASES])
def test_equal_to_libglut(session, kind, name, args):
    theirs = captured(kind, name, args)
    shape = phong_shape(kind, name, args)
    ours = cap.primitives(shape_calls(shape), cap.LINES if kind == "Wire" else cap.TRIANGLES,
                          normal=NORMAL0, tex=TEX0)
    assert len(theirs) > 0
    assert len(ours) == len(theirs)
    assert same(ours.obj, theirs.obj), "positions"
    assert same(ours.normal, theirs.normal), "normals"
    assert same(ours.tex, theirs.tex), "texture coordinates"


def test_teaset_normals_come_from_the_first_call(session):
    """freeglut evaluates a teaset shape's normals once; a later size keeps them."""
    for name in TEASET:
        first = _first_size.setdefault((name, False), 1.0)
        later = first * 1.37
        theirs = captured("Solid", name, (later,))
        kept = MAKERS[name](later, normal_size=first)
        fresh = MAKERS[name](later)
        ours = cap.primitives(shape_calls(kept), cap.TRIANGLES, normal=NORMAL0, tex=TEX0)
        assert same(ours.normal, theirs.normal), name
        assert same(ours.obj, theirs.obj), name
        assert not same(fresh.normals, kept.normals), name  # the cache is visible


def test_teacup_and_teaspoon_layout():
    cup, spoon = S.teacup(1.0), S.teaspoon(1.0)
    assert cup.vertices.shape == (26 * 64, 3) and spoon.vertices.shape == (16 * 64, 3)
    assert len(cup.draws[0].indices) == 26 * 49 * 6 and cup.texcoords.shape == (26 * 64, 2)
    wire = S.teacup(1.0, wire=True)
    assert len(wire.draws) == 26 * 10 * 2 and all(d.mode == 3 for d in wire.draws)
    # scale size / 2.5, then the control points' / 2: inside their hull, times size / 5
    for size in (1.0, 2.5):
        v = S.teacup(size).vertices
        assert 0.9 * 3.525 * size / 5 < np.abs(v[:, 0]).max() <= 3.525 * size / 5 * (1 + 1e-6)


_size = st.floats(0.0625, 3.0, width=32)


@settings(max_examples=80, deadline=None)
@given(kind=st.sampled_from(["Wire", "Solid"]), name=st.sampled_from(
    ["Sphere", "Cone", "Cylinder", "Torus"]), a=_size, b=_size,
    n=st.integers(0, 40), m=st.integers(0, 24))
def test_random_parameters_equal_libglut(session, kind, name, a, b, n, m):
    """(Negative counts end libglut's process: fghSphere's allocation fails and fgError
    exits. phong draws nothing for them, test_shapes.py checks.)"""
    args = (a, n, m) if name == "Sphere" else (a, b, n, m)
    theirs = captured(kind, name, args)
    ours = cap.primitives(shape_calls(phong_shape(kind, name, args)),
                          cap.LINES if kind == "Wire" else cap.TRIANGLES, normal=NORMAL0, tex=TEX0)
    assert len(ours) == len(theirs)
    assert same(ours.obj, theirs.obj) and same(ours.normal, theirs.normal)


# --- images: phong.gl.GLUT against Mesa drawing with the real libglut ------------------------

# the teaspoon at sizes where it covers more than a few pixels (below, sub-pixel
# triangles of its handle tip decide single pixels differently: a raster matter)
IMAGE_CASES = [c for c in CASES if c[1] != "Teaspoon"] + [
    ("Wire", "Teaspoon", (3.0,)), ("Solid", "Teaspoon", (3.0,))]


def _scene(GL, draw_shape):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, [1.0, 2.0, 3.0, 0.0])
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, [0.8, 0.8, 0.8, 1.0])
    GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 20.0)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glEnable(GL.GL_NORMALIZE)
    GL.glTranslatef(0.0, 0.0, -4.0)
    GL.glRotatef(25.0, 1.0, 0.0, 0.0)
    GL.glRotatef(-35.0, 0.0, 1.0, 0.0)
    draw_shape()


@pytest.mark.parametrize("kind,name,args", IMAGE_CASES,
                         ids=[f"{k}{n}{a}" for k, n, a in IMAGE_CASES])
def test_image_equals_mesa_with_libglut(kind, name, args):
    """Lit, no depth test (lines drawn twice, once per face, then meet in submission order
    on both sides), 96×96: wire shapes with the same pixels, colours within 1 (their
    interpolation is not llvmpipe's to the bit: docs/GL-SEMANTICS.md §13); solid ones within the
    conformance targets (|Δ| ≤ 1 on ≥ 99.9 % of the drawn pixels, max ≤ 3)."""
    from phong.gl import GL as PG
    from phong.gl import GLUT, Context

    if not MESA[0]:
        pytest.fail(f"Mesa llvmpipe reference unavailable: {MESA[1]}", pytrace=False)
    GLUT._reset()
    if name in TEASET:  # phong's normal cache as libglut's (its first call in this process)
        first = _first_size.setdefault((name, kind == "Wire"), args[0])
        GLUT._S.teapot_normal_size[(name.lower(), kind == "Wire")] = float(np.float32(first))
    ctx = Context(96, 96)
    fn = getattr(GLUT, f"glut{kind}{name}")
    _scene(PG, lambda: fn(*args))
    ours = ctx.read_rgba()[::-1]
    theirs, _ = mesa.MesaReference(96, 96).render(
        lambda GL, GLU, GLUT_: _scene(GL, lambda: libglut_draw(kind, name, args)))
    diff = np.abs(ours.astype(int) - theirs.astype(int))[..., :3].max(-1)
    drawn = int((theirs[..., :3].max(-1) > 0).sum())
    assert drawn > 30
    if kind == "Wire":   # coverage exact, colours within 1 (as tests/gl/test_lines.py)
        np.testing.assert_array_equal(ours[..., :3].any(-1), theirs[..., :3].any(-1))
        assert diff.max() <= 1, f"{int((diff > 1).sum())} px differ by > 1, max {diff.max()}"
    else:
        assert diff.max() <= 3 and (diff > 1).sum() <= 0.001 * drawn, \
            f"{int((diff > 1).sum())} of {drawn} px differ by more than 1, max {diff.max()}"
