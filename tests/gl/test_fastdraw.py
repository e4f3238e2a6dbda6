"""phong.gl._fastdraw (converted arrays kept, indexed rows submitted once, consecutive
draws merged into one batch) draws what the general path draws, bit for bit.

Each scene is drawn twice into fresh contexts: as is, and with ``_fastdraw.draw``
refusing every draw (the general path of GL.py's ``_draw_index``, the one the
conformance tests check against Mesa). Colour and depth buffers must be equal.
"""

from __future__ import annotations

import ctypes

import numpy as np
import pytest

from phong.gl import GL, GLU, GLUT, _fastdraw
from phong.gl import _constants as C
from phong.gl._context import Context

W = H = 48


def _setup(*, lit=True, flat=False, two_side=False, color_material=False, fog=False,
           blend=False):
    GL.glEnable(C.GL_DEPTH_TEST)
    GL.glMatrixMode(C.GL_PROJECTION)
    GLU.gluPerspective(40.0, 1.0, 1.0, 20.0)
    GL.glMatrixMode(C.GL_MODELVIEW)
    GL.glTranslatef(0.1, -0.2, -5.0)
    GL.glRotatef(35.0, 1.0, 0.4, 0.2)
    if flat:
        GL.glShadeModel(C.GL_FLAT)
    if lit:
        GL.glEnable(C.GL_LIGHTING)
        GL.glEnable(C.GL_LIGHT0)
        GL.glLightfv(C.GL_LIGHT0, C.GL_POSITION, (1.0, 2.0, 3.0, 1.0))
        GL.glMaterialfv(C.GL_FRONT_AND_BACK, C.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
        GL.glMaterialf(C.GL_FRONT_AND_BACK, C.GL_SHININESS, 20.0)
        if two_side:
            GL.glLightModeli(C.GL_LIGHT_MODEL_TWO_SIDE, 1)
    if color_material:
        GL.glEnable(C.GL_COLOR_MATERIAL)
    if fog:
        GL.glEnable(C.GL_FOG)
        GL.glFogi(C.GL_FOG_MODE, C.GL_LINEAR)
        GL.glFogf(C.GL_FOG_START, 3.0)
        GL.glFogf(C.GL_FOG_END, 7.0)
    if blend:
        GL.glEnable(C.GL_BLEND)
        GL.glBlendFunc(C.GL_SRC_ALPHA, C.GL_ONE_MINUS_SRC_ALPHA)
        GL.glDepthMask(C.GL_FALSE)


def _render(draw, monkeypatch, fast: bool):
    with monkeypatch.context() as m:
        calls = []
        real = _fastdraw.draw

        def spy(*args):
            done = real(*args) if fast else False
            calls.append(done)
            return done

        m.setattr(_fastdraw, "draw", spy)
        ctx = Context(W, H)
        draw()
        return ctx.read_rgba(), ctx.read_depth(), calls


def _same(draw, monkeypatch, expect_fast=True):
    a, da, calls = _render(draw, monkeypatch, True)
    b, db, _ = _render(draw, monkeypatch, False)
    assert calls, "the scene made no array draw"
    if expect_fast:
        assert any(calls), "the fast path drew nothing"
    assert (a[..., :3].any(-1)).sum() > 20, "the scene drew (almost) nothing"
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(da, db)


def _grid(n=7, seed=0):
    """A bumpy (n × n) grid: positions (n², 3), normals, colours (n², 4), texcoords,
    and the triangle-strip index rows."""
    rng = np.random.default_rng(seed)
    u, v = np.meshgrid(np.linspace(-1.2, 1.2, n), np.linspace(-1.2, 1.2, n))
    z = 0.3 * np.sin(2 * u) * np.cos(2 * v) + rng.normal(0, 0.02, u.shape)
    pos = np.stack([u, v, z], -1).reshape(-1, 3).astype(np.float32)
    nrm = np.stack([-0.6 * np.cos(2 * u) * np.cos(2 * v), 0.6 * np.sin(2 * u) * np.sin(2 * v),
                    np.ones_like(u)], -1).reshape(-1, 3).astype(np.float32)
    col = rng.uniform(0.2, 1.0, (n * n, 4)).astype(np.float32)
    col[:, 3] = rng.uniform(0.3, 0.9, n * n)
    tex = np.stack([u, v], -1).reshape(-1, 2).astype(np.float32)
    strips = [np.stack([np.arange(n) + r * n, np.arange(n) + (r + 1) * n], 1).reshape(-1)
              .astype(np.uint16) for r in range(n - 1)]
    return pos, nrm, col, tex, strips


@pytest.mark.parametrize("style", ["plain", "flat", "two_side", "color_material", "fog",
                                   "blend", "unlit"])
def test_glut_spheres(style, monkeypatch):
    """glutSolidSphere's strips (one draw each, merged into one batch per sphere), with a
    translate and a material between spheres."""
    def draw():
        _setup(lit=style != "unlit", flat=style == "flat", two_side=style == "two_side",
               color_material=style == "color_material", fog=style == "fog",
               blend=style == "blend")
        for i in range(6):
            GL.glPushMatrix()
            GL.glTranslatef((i % 3) * 0.9 - 0.9, (i // 3) * 0.9 - 0.45, 0.0)
            GL.glMaterialfv(C.GL_FRONT, C.GL_DIFFUSE, (0.2 + i / 10, 0.5, 0.8, 0.6))
            GL.glColor4f(0.9, 0.2 + i / 10, 0.3, 0.7)
            GLUT.glutSolidSphere(0.5, 12 + i, 8 + i)
            GL.glPopMatrix()
    _same(draw, monkeypatch)


@pytest.mark.parametrize("mode", ["strips", "triangles", "fan", "polygon", "arrays"])
@pytest.mark.parametrize("colors", [None, "float", "ubyte3"])
def test_client_arrays(mode, colors, monkeypatch):
    pos, nrm, col, _tex, strips = _grid()

    def draw():
        _setup(color_material=colors is not None)
        GL.glEnableClientState(C.GL_VERTEX_ARRAY)
        GL.glEnableClientState(C.GL_NORMAL_ARRAY)
        GL.glVertexPointer(3, C.GL_FLOAT, 0, pos)
        GL.glNormalPointer(C.GL_FLOAT, 0, nrm)
        if colors is not None:
            GL.glEnableClientState(C.GL_COLOR_ARRAY)
            if colors == "float":
                GL.glColorPointer(4, C.GL_FLOAT, 0, col)
            else:
                GL.glColorPointer(3, C.GL_UNSIGNED_BYTE, 0,
                                  np.ascontiguousarray((col[:, :3] * 255).astype(np.uint8)))
        if mode == "strips":
            for s in strips:
                GL.glDrawElements(C.GL_TRIANGLE_STRIP, s.size, C.GL_UNSIGNED_SHORT, s)
        elif mode == "triangles":
            tris = np.concatenate([np.stack([s[:-2], s[1:-1], s[2:]], 1) for s in strips])
            GL.glDrawElements(C.GL_TRIANGLES, tris.size, C.GL_UNSIGNED_INT,
                              tris.astype(np.uint32))
        elif mode == "fan":
            GL.glDrawElements(C.GL_TRIANGLE_FAN, 5, C.GL_UNSIGNED_BYTE,
                              np.array([24, 16, 17, 18, 25], np.uint8))
            GL.glDrawElements(C.GL_TRIANGLE_FAN, 5, C.GL_UNSIGNED_BYTE,
                              np.array([24, 31, 32, 33, 25], np.uint8))
        elif mode == "polygon":
            GL.glDrawElements(C.GL_POLYGON, 4, C.GL_UNSIGNED_BYTE,
                              np.array([0, 6, 48, 42], np.uint8))
        else:
            GL.glDrawArrays(C.GL_TRIANGLE_STRIP, 3, 30)
            GL.glDrawArrays(C.GL_TRIANGLES, 0, 27)
    _same(draw, monkeypatch)


def test_read_only_arrays_and_state_between_draws(monkeypatch):
    """Read-only client arrays (converted once) with a glColor / glNormal / glMaterial
    between draws of the same arrays, and no normal array (the current normal)."""
    pos, _nrm, _col, _tex, strips = _grid(9, seed=3)
    pos.flags.writeable = False

    def draw():
        _setup(color_material=True)
        GL.glEnableClientState(C.GL_VERTEX_ARRAY)
        GL.glVertexPointer(3, C.GL_FLOAT, 0, pos)
        for k, s in enumerate(strips):
            if k % 3 == 1:
                GL.glColor3f(0.2, 0.9, 0.1 * k)
            if k % 3 == 2:
                GL.glNormal3f(0.3, 0.1 * k, 1.0)
            if k == 5:
                GL.glMaterialf(C.GL_FRONT, C.GL_SHININESS, 60.0)
            GL.glDrawElements(C.GL_TRIANGLE_STRIP, s.size, C.GL_UNSIGNED_SHORT, s)
    _same(draw, monkeypatch)


def test_writable_array_changed_between_draws(monkeypatch):
    """A writable client array is read at each draw: a change between draws is seen."""
    pos, nrm, _col, _tex, strips = _grid(7, seed=4)

    def draw():
        p = pos.copy()
        _setup()
        GL.glEnableClientState(C.GL_VERTEX_ARRAY)
        GL.glEnableClientState(C.GL_NORMAL_ARRAY)
        GL.glVertexPointer(3, C.GL_FLOAT, 0, p)
        GL.glNormalPointer(C.GL_FLOAT, 0, nrm)
        for s in strips:
            GL.glDrawElements(C.GL_TRIANGLE_STRIP, s.size, C.GL_UNSIGNED_SHORT, s)
            p[:, 2] += 0.05
    _same(draw, monkeypatch)


@pytest.mark.parametrize("textured", [False, True])
def test_buffer_objects_interleaved_and_updated(textured, monkeypatch):
    """Interleaved position / normal / texcoord in a buffer object, indices in an element
    buffer; glBufferSubData between draws must be seen (the converted rows are dropped)."""
    pos, nrm, _col, tex, strips = _grid(8, seed=5)
    inter = np.ascontiguousarray(np.hstack([pos, nrm, tex]), np.float32)
    idx = np.concatenate(strips).astype(np.uint32)

    def draw():
        _setup(fog=True)
        if textured:
            img = (np.indices((8, 8)).sum(0) % 2 * 255).astype(np.uint8)
            rgba = np.stack([img, 255 - img, img, np.full_like(img, 255)], -1)
            GL.glTexImage2D(C.GL_TEXTURE_2D, 0, C.GL_RGBA, 8, 8, 0, C.GL_RGBA,
                            C.GL_UNSIGNED_BYTE, rgba)
            GL.glTexParameteri(C.GL_TEXTURE_2D, C.GL_TEXTURE_MIN_FILTER, C.GL_NEAREST)
            GL.glEnable(C.GL_TEXTURE_2D)
            GL.glEnableClientState(C.GL_TEXTURE_COORD_ARRAY)
        buf, ebo = GL.glGenBuffers(2)
        GL.glBindBuffer(C.GL_ARRAY_BUFFER, buf)
        GL.glBufferData(C.GL_ARRAY_BUFFER, inter.nbytes, inter, C.GL_STATIC_DRAW)
        GL.glBindBuffer(C.GL_ELEMENT_ARRAY_BUFFER, ebo)
        GL.glBufferData(C.GL_ELEMENT_ARRAY_BUFFER, idx.nbytes, idx, C.GL_STATIC_DRAW)
        GL.glEnableClientState(C.GL_VERTEX_ARRAY)
        GL.glEnableClientState(C.GL_NORMAL_ARRAY)
        GL.glVertexPointer(3, C.GL_FLOAT, 32, ctypes.c_void_p(0))
        GL.glNormalPointer(C.GL_FLOAT, 32, ctypes.c_void_p(12))
        if textured:
            GL.glTexCoordPointer(2, C.GL_FLOAT, 32, ctypes.c_void_p(24))
        n = strips[0].size
        for k in range(len(strips)):
            GL.glDrawElements(C.GL_TRIANGLE_STRIP, n, C.GL_UNSIGNED_INT,
                              ctypes.c_void_p(4 * n * k))
            if k == 3:
                moved = inter.copy()
                moved[:, 2] -= 0.2
                GL.glBufferSubData(C.GL_ARRAY_BUFFER, 0, moved.nbytes, moved)
    _same(draw, monkeypatch)


def test_sparse_indices_and_bad_vertices(monkeypatch):
    """Indices spread over a large array (gathered as the general path does), and a vertex
    that is not finite (its triangles dropped on both paths)."""
    rng = np.random.default_rng(7)
    pos = rng.uniform(-1, 1, (5000, 3)).astype(np.float32)
    pos[17] = np.nan
    nrm = np.tile(np.float32([0, 0, 1]), (5000, 1))
    idx = rng.choice(5000, 60, replace=False).astype(np.uint32)
    idx[4] = 17

    def draw():
        _setup()
        GL.glEnableClientState(C.GL_VERTEX_ARRAY)
        GL.glEnableClientState(C.GL_NORMAL_ARRAY)
        GL.glVertexPointer(3, C.GL_FLOAT, 0, pos)
        GL.glNormalPointer(C.GL_FLOAT, 0, nrm)
        GL.glDrawElements(C.GL_TRIANGLES, idx.size, C.GL_UNSIGNED_INT, idx)
        GL.glDrawElements(C.GL_TRIANGLE_STRIP, 30, C.GL_UNSIGNED_INT, idx[30:])
    _same(draw, monkeypatch)


def test_growing_runs(monkeypatch):
    """Strips walking down a tall grid and back up (the batch is submitted again over a
    grown range, rows on both sides)."""
    pos, nrm, col, _tex, strips = _grid(40, seed=8)   # 1600 rows: more than _full takes

    def draw():
        _setup(blend=True)
        GL.glEnableClientState(C.GL_VERTEX_ARRAY)
        GL.glEnableClientState(C.GL_NORMAL_ARRAY)
        GL.glEnableClientState(C.GL_COLOR_ARRAY)
        GL.glVertexPointer(3, C.GL_FLOAT, 0, pos)
        GL.glNormalPointer(C.GL_FLOAT, 0, nrm)
        GL.glColorPointer(4, C.GL_FLOAT, 0, col)
        GL.glEnable(C.GL_COLOR_MATERIAL)
        order = [20, 21, 19, 22, 18, 30, 5, 38, 0, 12, 25]
        for k in order:
            s = strips[k]
            GL.glDrawElements(C.GL_TRIANGLE_STRIP, s.size, C.GL_UNSIGNED_SHORT, s)
    _same(draw, monkeypatch)


def _freeze(a: np.ndarray) -> np.ndarray:
    b = a
    while isinstance(b, np.ndarray):
        b.flags.writeable = False
        b = b.base
    return a


def test_frozen_indices_kept_across_draws_and_frames(monkeypatch):
    """Read-only index arrays (converted, bounded and assembled once, as freeglut's strips
    are) drawn many times, merged into runs and in two frames, in varying modes."""
    pos, nrm, _col, _tex, strips = _grid(10, seed=9)
    _freeze(pos), _freeze(nrm)
    frozen = [_freeze(np.array(s)) for s in strips]

    def draw():
        _setup(blend=True)
        GL.glEnableClientState(C.GL_VERTEX_ARRAY)
        GL.glEnableClientState(C.GL_NORMAL_ARRAY)
        GL.glVertexPointer(3, C.GL_FLOAT, 0, pos)
        GL.glNormalPointer(C.GL_FLOAT, 0, nrm)
        for frame in range(2):
            for k, s in enumerate(frozen + frozen[::-1]):
                mode = C.GL_TRIANGLE_STRIP if (k + frame) % 4 else C.GL_TRIANGLE_FAN
                GL.glDrawElements(mode, s.size - (k % 2), C.GL_UNSIGNED_SHORT, s)
            GL.glTranslatef(0.05, 0.0, 0.0)
    _same(draw, monkeypatch)


def test_read_only_view_of_a_writable_index_array_is_read_again(monkeypatch):
    """A read-only view whose base is writable is not kept: a change through the base
    between draws is seen, as GL reads client indices at each draw."""
    pos, nrm, _col, _tex, strips = _grid(8, seed=10)
    _freeze(pos), _freeze(nrm)

    def draw():
        base = np.concatenate(strips).astype(np.uint16)
        n = strips[0].size
        view = base[:n]
        view.flags.writeable = False
        _setup()
        GL.glEnableClientState(C.GL_VERTEX_ARRAY)
        GL.glEnableClientState(C.GL_NORMAL_ARRAY)
        GL.glVertexPointer(3, C.GL_FLOAT, 0, pos)
        GL.glNormalPointer(C.GL_FLOAT, 0, nrm)
        for s in strips[1:]:
            GL.glDrawElements(C.GL_TRIANGLE_STRIP, n, C.GL_UNSIGNED_SHORT, view)
            base[:n] = s[:n]
    _same(draw, monkeypatch)

    seen = []

    def draw_and_read():
        base = np.arange(6, dtype=np.uint16)
        view = base[:3]
        view.flags.writeable = False
        ctx = _context_now()
        GL.glEnableClientState(C.GL_VERTEX_ARRAY)
        GL.glVertexPointer(2, C.GL_FLOAT, 0,
                           _freeze(np.array([[-1, -1], [1, -1], [1, 1], [-1, 1], [0, 0], [0, 0]],
                                            np.float32)))
        GL.glDrawElements(C.GL_TRIANGLES, 3, C.GL_UNSIGNED_SHORT, view)
        seen.append(int(ctx.read_rgba()[..., 0].astype(bool).sum()))
        GL.glClear(C.GL_COLOR_BUFFER_BIT)
        base[:3] = (0, 4, 5)                   # a degenerate triangle: nothing drawn
        GL.glDrawElements(C.GL_TRIANGLES, 3, C.GL_UNSIGNED_SHORT, view)
        seen.append(int(ctx.read_rgba()[..., 0].astype(bool).sum()))

    draw_and_read()
    assert seen[0] > 100 and seen[1] == 0, seen


def _context_now():
    return Context(W, H)
