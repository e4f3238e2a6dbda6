"""The corpus's GL geometry layer (phong.conformance.geometry_ops) and two calls it found
wrong, against Mesa llvmpipe: glRect (drawn as Mesa draws it, a GL_QUADS) and
glArrayElement (every enabled array; read at compile time in a display list; current
values set outside glBegin / glEnd)."""

from __future__ import annotations

import collections
import functools

import numpy as np
import pytest

from phong.conformance import geometry_ops, scenes
from phong.conformance.runner import SceneCase, phong_render, run_case
from phong.reference.mesa import MesaReference

W = H = 48


def _both(draw):
    return MesaReference(W, H).render(draw), phong_render(draw, W, H)


def _setup(GL, GLU, shade, two_side):
    GL.glShadeModel(shade)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.9, 0.9, 0.5, 1.0))   # positional
    if two_side:
        GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, 1)
    GL.glMaterialfv(GL.GL_BACK, GL.GL_DIFFUSE, (0.9, 0.2, 0.1, 1.0))
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GLU.gluPerspective(50.0, 1.0, 0.5, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glTranslatef(0.0, 0.0, -2.5)
    GL.glRotatef(50.0, 1.0, 0.3, 0.0)


@pytest.mark.parametrize("shade", ["GL_FLAT", "GL_SMOOTH"])
@pytest.mark.parametrize("two_side", [False, True])
def test_rect_is_drawn_as_mesas_quad(phong_ok, shade, two_side):
    """glRect{f,d,i,s}: under GL_FLAT the colour is the quad's last vertex's (a GL_POLYGON
    would take the first): both faces (one rectangle clockwise), a positional light."""
    def draw(GL, GLU, GLUT):
        _setup(GL, GLU, getattr(GL, shade), two_side)
        GL.glNormal3f(0.1, 0.2, 1.0)
        GL.glRectf(-0.8, -0.7, 0.9, 0.6)
        GL.glTranslatef(0.0, 0.0, 0.3)
        GL.glRectd(0.9, -0.2, -0.3, 0.5)       # clockwise: the back face
        GL.glTranslatef(0.0, 0.0, 0.3)
        GL.glRecti(-1, -1, 0, 0)
        GL.glTranslatef(0.0, 0.0, 0.2)
        GL.glRects(0, 0, 1, -1)
    (m, _), (p, _) = _both(draw)
    assert m[..., :3].any(-1).sum() > 400
    d = np.abs(m.astype(int) - p.astype(int)).max(-1)
    assert d.max() <= 1, (d.max(), int((d > 1).sum()))
    assert (m[..., :3].any(-1) == p[..., :3].any(-1)).all()


def _arrays(GL):
    pos = np.array([[-0.8, -0.8, 0.0], [0.8, -0.7, 0.1], [0.0, 0.8, -0.1]], np.float32)
    nrm = np.array([[0.0, 0.0, 1.0], [0.3, 0.0, 1.0], [0.0, -0.4, 1.0]], np.float32)
    col = np.array([[1.0, 0.2, 0.2, 1.0], [0.2, 1.0, 0.2, 1.0], [0.2, 0.2, 1.0, 1.0]],
                   np.float32)
    for cap in (GL.GL_VERTEX_ARRAY, GL.GL_NORMAL_ARRAY, GL.GL_COLOR_ARRAY):
        GL.glEnableClientState(cap)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glNormalPointer(GL.GL_FLOAT, 0, nrm)
    GL.glColorPointer(4, GL.GL_FLOAT, 0, col)
    return pos, nrm, col


def test_array_element_in_a_display_list_reads_the_arrays_at_compile_time(phong_ok):
    """GL 2.1 §5.4: the list holds the elements' values; arrays changed or disabled before
    glCallList change nothing."""
    def draw(GL, GLU, GLUT):
        _setup(GL, GLU, GL.GL_SMOOTH, False)
        GL.glEnable(GL.GL_COLOR_MATERIAL)
        pos, nrm, col = _arrays(GL)
        n = GL.glGenLists(1)
        GL.glNewList(n, GL.GL_COMPILE)
        GL.glBegin(GL.GL_TRIANGLES)
        for i in range(3):
            GL.glArrayElement(i)
        GL.glEnd()
        GL.glEndList()
        pos[:] = 0.0                      # after compiling: not seen by the list
        col[:, :3] = 0.0
        GL.glDisableClientState(GL.GL_NORMAL_ARRAY)
        GL.glCallList(n)
        GL.glDeleteLists(n, 1)
    (m, _), (p, _) = _both(draw)
    assert m[..., :3].any(-1).sum() > 300
    np.testing.assert_array_equal(m[..., :3].any(-1), p[..., :3].any(-1))
    assert np.abs(m.astype(int) - p.astype(int)).max() <= 1


def test_array_element_outside_begin_end_sets_the_current_values(phong_ok):
    """Mesa sends each enabled array's element as the current value and drops the vertex."""
    got = {}

    def draw(GL, GLU, GLUT):
        _arrays(GL)
        tex = np.array([[0.5, 0.25], [0.0, 0.0], [0.0, 0.0]], np.float32)
        GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, tex)
        GL.glArrayElement(0)
        got[GL.__name__] = [np.asarray(GL.glGetFloatv(q), float).ravel().round(6).tolist()
                            for q in (GL.GL_CURRENT_NORMAL, GL.GL_CURRENT_COLOR,
                                      GL.GL_CURRENT_TEXTURE_COORDS)]
    _both(draw)
    mesa_values, phong_values = got.values()
    assert mesa_values == phong_values
    assert mesa_values[2] == [0.5, 0.25, 0.0, 1.0]


def _label(op) -> str:
    if op["op"] == "glut":
        return op["fn"]
    return op["kind"] if op["kind"] != "list" else "list:" + _label(op["inner"])


def test_the_geometry_layer_emits_every_kind():
    """Over 800 scenes the layer draws every kind and every solid freeglut shape."""
    seen = collections.Counter()
    for i in range(800):
        for op in scenes.generate(0, i).ops:
            if op["op"] == "geo" or (op["op"] == "glut" and "Solid" in op["fn"]):
                seen[_label(op)] += 1
                if op["op"] == "geo" and op["kind"] == "list":
                    seen["list"] += 1
                    seen[op["inner"]["kind"]] += 1
    missing = (set(geometry_ops.KINDS) | set(geometry_ops.SOLID_SHAPES)) - set(seen)
    assert not missing, missing


def test_the_layer_leaves_the_rest_of_a_scene_unchanged():
    """The layer draws from its own stream, after the scene's own ops and before the
    fragment layer: its ops are one run, exactly what its stream makes."""
    for i in range(40):
        sc = scenes.generate(0, i)
        geo = [k for k, op in enumerate(sc.ops) if op.get("layer") == "geo"]
        rng = np.random.default_rng([0, i, 0x6E0])
        assert [sc.ops[k] for k in geo] == geometry_ops.ops(rng, sc.shade_model)
        if geo:
            assert geo == list(range(geo[0], geo[-1] + 1))
            assert all(op.get("layer") == "frag" for op in sc.ops[geo[-1] + 1:])


@functools.cache
def _with_layer() -> list[int]:
    return [i for i in range(400) if any(op["op"] == "geo" for op in scenes.generate(3, i).ops)]


@pytest.mark.parametrize("index", range(12))
def test_scenes_with_the_geometry_layer_match_mesa(phong_ok, index):
    """Scenes of the seed-3 corpus that use the layer, each against Mesa at the corpus's
    targets (the whole corpus runs in test_conformance.py)."""
    sc = scenes.generate(3, _with_layer()[index * 3])
    r = run_case(SceneCase(sc, 128, 128))
    assert r.error is None, r.error
    assert r.passes, r.failures
