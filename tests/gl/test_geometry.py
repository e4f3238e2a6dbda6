"""Primitive assembly, provoking vertex, matrices, display lists and vertex arrays."""

import math

import numpy as np
import pytest

import phong.gl
from phong.gl import Context
from phong.gl._context import triangulate
from phong.gl.GL import *

# ---------------------------------------------------------------------------
# Triangulation and provoking vertex (GL 2.1 §2.6.1, Table 2.2; splits measured on llvmpipe).


@pytest.mark.parametrize("mode,n,tris,prov", [
    (GL_TRIANGLES, 7, [(0, 1, 2), (3, 4, 5)], [2, 5]),
    (GL_TRIANGLE_STRIP, 5, [(0, 1, 2), (2, 1, 3), (2, 3, 4)], [2, 3, 4]),
    (GL_TRIANGLE_FAN, 5, [(0, 1, 2), (0, 2, 3), (0, 3, 4)], [2, 3, 4]),
    (GL_QUADS, 9, [(0, 1, 2), (0, 2, 3), (4, 5, 6), (4, 6, 7)], [3, 3, 7, 7]),
    (GL_QUAD_STRIP, 7, [(0, 1, 3), (0, 3, 2), (2, 3, 5), (2, 5, 4)], [3, 3, 5, 5]),
    (GL_POLYGON, 5, [(0, 1, 2), (0, 2, 3), (0, 3, 4)], [0, 0, 0]),
    (GL_TRIANGLES, 2, [], []),
    (GL_POINTS, 4, [], []),
    (GL_LINES, 4, [], []),
    (GL_LINE_STRIP, 4, [], []),
    (GL_LINE_LOOP, 4, [], []),
])
def test_triangulate(mode, n, tris, prov):
    t, p = triangulate(mode, n)
    assert [tuple(x) for x in t.tolist()] == tris
    assert p.tolist() == prov


def test_strip_keeps_winding():
    # Every strip triangle has the same orientation as the first (GL's odd-triangle swap).
    x = np.array([0, 0, 1, 1, 2, 2, 3], dtype=float)
    y = np.array([0, 1, 0, 1, 0, 1, 0], dtype=float)
    t, _ = triangulate(GL_TRIANGLE_STRIP, 7)
    a = [(x[j] - x[i]) * (y[k] - y[i]) - (x[k] - x[i]) * (y[j] - y[i]) for i, j, k in t]
    assert len(set(np.sign(a))) == 1


W = 40


def setup_ortho():
    """A W×W framebuffer with window coordinates as object coordinates."""
    c = phong.gl.current()
    if (c.width, c.height) != (W, W):
        c.resize(W, W)
    glViewport(0, 0, W, W)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, W, 0, W, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def vertex_colour(k):
    """A distinct, exactly representable colour per vertex index (k/10 steps of 1/255·25)."""
    return ((25 * (k + 1)) % 256 / 255, (50 * k + 10) % 256 / 255, (200 - 20 * k) / 255)


def draw(mode, points):
    glBegin(mode)
    for k, (x, y) in enumerate(points):
        glColor3f(*vertex_colour(k))
        glVertex2f(x, y)
    glEnd()


def pixel(img, x, y):
    """RGB at window pixel (x, y) (y up) of a top-row-first image."""
    return tuple(int(c) for c in img[img.shape[0] - 1 - y, x, :3])


def rgb8(k):
    return tuple(int(round(255 * c)) for c in vertex_colour(k))


@pytest.mark.parametrize("mode,points,samples", [
    # (primitive, vertices in window coords, [(pixel, provoking vertex)])
    (GL_TRIANGLES, [(0, 0), (40, 0), (0, 40), (40, 0), (40, 40), (0, 40)],
     [((5, 5), 2), ((34, 34), 5)]),
    (GL_TRIANGLE_STRIP, [(0, 0), (0, 40), (20, 0), (20, 40), (40, 0), (40, 40)],
     [((3, 20), 2), ((16, 30), 3), ((23, 10), 4), ((37, 30), 5)]),
    (GL_TRIANGLE_FAN, [(20, 20), (40, 0), (40, 40), (0, 40), (0, 0)],
     [((35, 20), 2), ((20, 35), 3), ((5, 20), 4)]),
    (GL_QUADS, [(0, 0), (20, 0), (20, 40), (0, 40), (20, 0), (40, 0), (40, 40), (20, 40)],
     [((3, 30), 3), ((17, 5), 3), ((23, 30), 7), ((37, 5), 7)]),
    (GL_QUAD_STRIP, [(0, 0), (0, 40), (20, 0), (20, 40), (40, 0), (40, 40)],
     [((3, 30), 3), ((17, 5), 3), ((23, 30), 5), ((37, 5), 5)]),
    (GL_POLYGON, [(0, 0), (40, 0), (40, 40), (20, 40), (0, 40)],
     [((35, 5), 0), ((30, 35), 0), ((5, 30), 0)]),
])
def test_flat_uses_provoking_vertex(ctx, mode, points, samples):
    setup_ortho()
    glShadeModel(GL_FLAT)
    draw(mode, points)
    img = ctx.read_rgba()
    for (x, y), k in samples:
        assert pixel(img, x, y) == rgb8(k), (mode, (x, y), k)


def test_quad_split_along_0_2_when_smooth(ctx):
    """A quad (0,1,2,3) is drawn as (0,1,2), (0,2,3): near vertex 1 there is no vertex-3 colour."""
    setup_ortho()
    glBegin(GL_QUADS)
    for c, v in zip([(1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1)],
                    [(0, 0), (40, 0), (40, 40), (0, 40)], strict=True):
        glColor4f(*c)
        glVertex2f(*v)
    glEnd()
    img = ctx.read_rgba()
    near1 = img[W - 1 - 2, 37]
    near3 = img[W - 1 - 37, 2]
    assert near1[3] == 0 and near1[2] > 0   # triangle (0,1,2)
    assert near3[1] == 0 and near3[3] > 0   # triangle (0,2,3)


def test_points_and_lines_are_drawn(ctx):
    """A point covers its pixel; a diagonal segment from centre (1.5, 1.5) to (30.5, 30.5)
    covers the diagonal pixels 1..29 (the last pixel's diamond holds the end: not drawn);
    tests/gl/test_lines.py compares them with Mesa."""
    setup_ortho()
    for mode in (GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP):
        ctx.clear(True, True)
        glBegin(mode)
        glVertex2f(1.5, 1.5)
        glVertex2f(30.5, 30.5)
        glEnd()
        assert glGetError() == GL_NO_ERROR
        cov = ctx.read_rgba()[::-1][..., :3].any(-1)
        if mode == GL_POINTS:
            assert np.argwhere(cov).tolist() == [[1, 1], [30, 30]]
        else:
            diag = np.argwhere(cov)
            assert (diag[:, 0] == diag[:, 1]).all()
            assert diag[:, 0].tolist() == list(range(1, 30 if mode != GL_LINE_LOOP else 31))


# ---------------------------------------------------------------------------
# Matrices, against hand-computed ones (GL 2.1 §2.11.2).


def current(pname=GL_MODELVIEW_MATRIX):
    """The current matrix in math convention (glGet returns column-major memory)."""
    return glGetDoublev(pname).T


def test_translate_rotate_scale():
    glTranslatef(1, 2, 3)
    T = np.eye(4)
    T[:3, 3] = (1, 2, 3)
    np.testing.assert_allclose(current(), T)
    glRotatef(90, 0, 0, 1)
    R = np.array([[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    np.testing.assert_allclose(current(), T @ R, atol=1e-7)
    glScaled(2, 3, 4)
    np.testing.assert_allclose(current(), T @ R @ np.diag([2, 3, 4, 1]), atol=1e-7)
    # glGet returns GL's column-major layout: the translation is the last row of the array.
    np.testing.assert_allclose(glGetFloatv(GL_MODELVIEW_MATRIX)[3], (1, 2, 3, 1))


def test_rotate_about_arbitrary_axis():
    glRotated(120, 1, 1, 1)  # cycles the axes: x -> y -> z -> x
    np.testing.assert_allclose(current()[:3, :3], [[0, 0, 1], [1, 0, 0], [0, 1, 0]], atol=1e-12)


def test_load_and_mult_matrix_column_major():
    m = np.arange(16, dtype=float).reshape(4, 4) + np.eye(4) * 20  # math matrix
    glLoadMatrixd(m.T.reshape(-1))  # column-major 16 values
    np.testing.assert_allclose(current(), m)
    glLoadMatrixf(m.T)  # a 4x4 array of column-major memory, as PyOpenGL accepts
    np.testing.assert_allclose(current(), m)
    glMultMatrixf(np.diag([1, 2, 3, 1]).T)
    np.testing.assert_allclose(current(), m @ np.diag([1, 2, 3, 1]))
    glLoadTransposeMatrixd(m)
    np.testing.assert_allclose(current(), m)


def test_ortho_and_frustum():
    glMatrixMode(GL_PROJECTION)
    glOrtho(-1, 3, -2, 2, 1, 5)
    np.testing.assert_allclose(current(GL_PROJECTION_MATRIX),
                               [[0.5, 0, 0, -0.5], [0, 0.5, 0, 0], [0, 0, -0.5, -1.5],
                                [0, 0, 0, 1]])
    glLoadIdentity()
    glFrustum(-1, 1, -1, 1, 1, 3)
    np.testing.assert_allclose(current(GL_PROJECTION_MATRIX),
                               [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -2, -3], [0, 0, -1, 0]])


def test_push_pop_per_mode():
    glTranslatef(1, 0, 0)
    glPushMatrix()
    assert glGetIntegerv(GL_MODELVIEW_STACK_DEPTH) == 2
    glScalef(5, 5, 5)
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glOrtho(-1, 1, -1, 1, -1, 1)
    glPopMatrix()
    np.testing.assert_allclose(current(GL_PROJECTION_MATRIX), np.eye(4))
    glMatrixMode(GL_MODELVIEW)
    glPopMatrix()
    T = np.eye(4)
    T[0, 3] = 1
    np.testing.assert_allclose(current(), T)
    assert glGetIntegerv(GL_MODELVIEW_STACK_DEPTH) == 1


def test_rotate_zero_axis_is_noop():
    glRotatef(30, 0, 0, 0)
    np.testing.assert_allclose(current(), np.eye(4))


# ---------------------------------------------------------------------------
# Display lists (GL 2.1 §5.4) and vertex arrays.


def quad_image(ctx, build):
    setup_ortho()
    glClear(GL_COLOR_BUFFER_BIT)
    build()
    return ctx.read_rgba()


def red_quad():
    glColor3f(1, 0, 0)
    glBegin(GL_QUADS)
    for v in ((4, 4), (20, 4), (20, 20), (4, 20)):
        glVertex2f(*v)
    glEnd()


def test_display_list_compile_then_call(ctx):
    setup_ortho()
    base = glGenLists(2)
    assert base >= 1 and glIsList(base) and glIsList(base + 1)
    glNewList(base, GL_COMPILE)
    red_quad()
    glEndList()
    assert not ctx.read_rgba()[..., :3].any()  # GL_COMPILE does not draw
    assert glGetFloatv(GL_CURRENT_COLOR)[1] == 1.0  # nor change the current colour
    glCallList(base)
    img = ctx.read_rgba()
    assert pixel(img, 10, 10) == (255, 0, 0)
    glDeleteLists(base, 2)
    assert not glIsList(base)


def test_compile_and_execute_and_call_lists(ctx):
    base = glGenLists(3)
    glNewList(base + 2, GL_COMPILE_AND_EXECUTE)
    glTranslatef(10, 0, 0)
    glEndList()
    np.testing.assert_allclose(current()[0, 3], 10)
    glLoadIdentity()
    glNewList(base, GL_COMPILE)
    red_quad()
    glEndList()
    setup_ortho()
    glListBase(base)
    glCallLists([2, 0])  # translate, then the quad
    img = ctx.read_rgba()
    assert pixel(img, 25, 10) == (255, 0, 0) and pixel(img, 6, 10) == (0, 0, 0)
    glLoadIdentity()
    glCallLists(1, GL_UNSIGNED_BYTE, bytes([0]))
    assert glGetError() == GL_NO_ERROR


def test_nested_new_list_is_invalid_operation(ctx, no_raise):
    glNewList(1, GL_COMPILE)
    glNewList(2, GL_COMPILE)
    assert glGetError() == GL_INVALID_OPERATION
    glEndList()
    assert glIsList(1) and not glIsList(2)


def test_list_errors_happen_at_execution(no_raise):
    glNewList(5, GL_COMPILE)
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 95)  # recorded, not executed
    glEndList()
    assert glGetError() == GL_NO_ERROR
    glCallList(5)
    assert glGetError() == GL_INVALID_VALUE


def test_vertex_arrays_match_immediate_mode(ctx):
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 1, 2, 0))
    verts = np.array([[4, 4, 0], [30, 6, 0], [28, 30, 0], [6, 26, 0]], dtype=np.float32)
    norms = np.array([[0, 0, 1], [0.5, 0, 1], [0.5, 0.5, 1], [0, 0.5, 1]], dtype=np.float32)

    def immediate():
        glBegin(GL_TRIANGLE_FAN)
        for n, v in zip(norms, verts, strict=True):
            glNormal3fv(n)
            glVertex3fv(v)
        glEnd()

    def arrays():
        glEnableClientState(GL_VERTEX_ARRAY)
        glEnableClientState(GL_NORMAL_ARRAY)
        glVertexPointer(3, GL_FLOAT, 0, verts)
        glNormalPointer(GL_FLOAT, 0, norms)
        glDrawArrays(GL_TRIANGLE_FAN, 0, 4)

    def elements():
        glVertexPointerf(verts)
        glNormalPointerf(norms)
        glDrawElementsui(GL_TRIANGLES, [0, 1, 2, 0, 2, 3])

    a = quad_image(ctx, immediate)
    b = quad_image(ctx, arrays)
    c = quad_image(ctx, elements)
    assert a[..., :3].any()
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(a, c)


def test_interleaved_stride_and_integer_colour_array(ctx):
    data = np.zeros(4, dtype=[("pos", np.float32, 2), ("pad", np.float32, 1)])
    data["pos"] = [(4, 4), (20, 4), (20, 20), (4, 20)]
    colours = np.array([[255, 0, 0]] * 4, dtype=np.uint8)

    def build():
        glEnableClientState(GL_VERTEX_ARRAY)
        glEnableClientState(GL_COLOR_ARRAY)
        glVertexPointer(2, GL_FLOAT, 12, data.view(np.float32))
        glColorPointer(3, GL_UNSIGNED_BYTE, 0, colours)
        glDrawArrays(GL_QUADS, 0, 4)

    img = quad_image(ctx, build)
    assert pixel(img, 10, 10) == (255, 0, 0)


def test_many_small_blocks_equal_one_block(ctx):
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    tris = []
    for i in range(8):
        for j in range(8):
            x, y = 4 * i, 4 * j
            tris.append([(x, y), (x + 4, y), (x, y + 4)])

    def per_block():
        glNormal3f(0.3, 0.2, 1)
        for t in tris:
            glBegin(GL_TRIANGLES)
            for v in t:
                glVertex2f(*v)
            glEnd()

    def one_block():
        glNormal3f(0.3, 0.2, 1)
        glBegin(GL_TRIANGLES)
        for t in tris:
            for v in t:
                glVertex2f(*v)
        glEnd()

    np.testing.assert_array_equal(quad_image(ctx, per_block), quad_image(ctx, one_block))


def test_read_pixels_like_pyopengl(ctx):
    ctx.resize(8, 4)
    glViewport(0, 0, 8, 4)
    glClearColor(0.2, 0.4, 0.6, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    rgb = glReadPixels(0, 0, 8, 4, GL_RGB, GL_UNSIGNED_BYTE)
    assert isinstance(rgb, bytes) and len(rgb) == 8 * 4 * 3
    assert rgb[:3] == bytes([51, 102, 153])
    f = glReadPixels(0, 0, 8, 4, GL_RGBA, GL_FLOAT)
    assert f.shape == (8, 4, 4) and f.dtype == np.float32  # PyOpenGL: (width, height, comps)
    np.testing.assert_allclose(f[0, 0], (0.2, 0.4, 0.6, 1.0), atol=1e-7)
    a = glReadPixels(0, 0, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE, outputType=None)
    assert a.shape == (3, 2, 4) and a.dtype == np.uint8
    d = glReadPixels(0, 0, 8, 4, GL_DEPTH_COMPONENT, GL_FLOAT)
    assert d.shape == (8, 4) and float(d[0, 0]) == 1.0


def test_read_pixels_bottom_row_first(ctx):
    setup_ortho()
    glColor3f(1, 0, 0)
    glBegin(GL_QUADS)
    for v in ((0, 0), (W, 0), (W, 1), (0, 1)):  # one row at the bottom
        glVertex2f(*v)
    glEnd()
    data = np.frombuffer(glReadPixels(0, 0, W, W, GL_RGB, GL_UNSIGNED_BYTE), np.uint8)
    rows = data.reshape(W, W, 3)
    assert tuple(rows[0, 0]) == (255, 0, 0) and tuple(rows[1, 0]) == (0, 0, 0)
    assert tuple(ctx.read_rgba()[-1, 0, :3]) == (255, 0, 0)  # read_rgba: top row first


def test_context_api():
    c = Context(16, 8)
    import phong.gl as pg
    assert pg.current() is c
    assert c.read_rgba().shape == (8, 16, 4)
    assert c.read_depth().shape == (8, 16)
    np.testing.assert_array_equal(glGetIntegerv(GL_VIEWPORT), [0, 0, 16, 8])
    assert math.isclose(float(c.read_depth()[0, 0]), 1.0)


def _four_colour_quad(extra_far_quad: bool, flush_between: bool = False):
    glBegin(GL_QUADS)
    for c, v in zip([(1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1)],
                    [(0, 0), (40, 0), (40, 40), (0, 40)], strict=True):
        glColor4f(*c)
        glVertex2f(*v)
    if not extra_far_quad:
        glEnd()
        if flush_between:
            glLightf(GL_LIGHT3, GL_SPOT_EXPONENT, 1)  # any state change ends Mesa's primitive
        glBegin(GL_QUADS)
    for v in ((1, 1), (2, 1), (2, 2), (1, 2)):
        glVertex3f(v[0], v[1], 5.0)  # beyond the far plane: this primitive needs clipping
    glEnd()


@pytest.mark.parametrize("same_block", [True, False])
def test_quads_split_along_1_3_when_their_primitive_needs_clipping(ctx, same_block):
    """llvmpipe (measured): if any vertex of a (merged) GL_QUADS primitive is outside the
    view volume, every quad of it is drawn as (0,1,3), (1,2,3); consecutive glBegin/glEnd
    blocks without a state change in between are one primitive."""
    setup_ortho()
    _four_colour_quad(extra_far_quad=same_block)
    img = ctx.read_rgba()
    near0 = img[W - 1 - 2, 2]
    near2 = img[W - 1 - 37, 37]
    assert near0[2] == 0 and near0[3] > 0   # triangle (0,1,3): no vertex-2 colour
    assert near2[0] == 0 and near2[1] > 0   # triangle (1,2,3): no vertex-0 colour


def test_quads_keep_0_2_split_after_a_state_change(ctx):
    setup_ortho()
    _four_colour_quad(extra_far_quad=False, flush_between=True)
    img = ctx.read_rgba()
    near1 = img[W - 1 - 2, 37]
    assert near1[3] == 0 and near1[2] > 0   # triangle (0,1,2)


CONCAVE = np.array([(0, 0), (40, 0), (10, 10), (0, 40)], dtype=np.float32)  # reflex at vertex 2


def _concave_quad(kind):
    glColor3f(1, 1, 1)
    if kind == "immediate":
        glBegin(GL_QUADS)
        for v in CONCAVE:
            glVertex2f(*v)
        glEnd()
        return
    glEnableClientState(GL_VERTEX_ARRAY)
    glVertexPointer(2, GL_FLOAT, 0, CONCAVE)
    if kind == "arrays":
        glDrawArrays(GL_QUADS, 0, 4)
    elif kind == "elements":
        glDrawElements(GL_QUADS, 4, GL_UNSIGNED_INT, np.arange(4, dtype=np.uint32))
    else:  # a display list of immediate-mode quads
        glNewList(7, GL_COMPILE)
        glBegin(GL_QUADS)
        for v in CONCAVE:
            glVertex2f(*v)
        glEnd()
        glEndList()
        glCallList(7)
    glDisableClientState(GL_VERTEX_ARRAY)


@pytest.mark.parametrize("kind,flat_lit,split", [
    ("immediate", False, "0-2"), ("arrays", False, "0-2"), ("elements", False, "1-3"),
    ("list", False, "1-3"), ("immediate", True, "1-3"),
])
def test_quad_diagonal_per_draw_path(ctx, kind, flat_lit, split):
    """Which diagonal llvmpipe uses (measured with a quad concave at vertex 2: the 0-2 split
    covers the true quad, the 1-3 split the whole triangle (0,1,3))."""
    setup_ortho()
    if flat_lit:
        glShadeModel(GL_FLAT)
        glEnable(GL_LIGHTING)
    _concave_quad(kind)
    covered = int((ctx.read_rgba()[..., 3] > 0).sum())
    quad_area, triangle_area = 40 * 10, 40 * 40 / 2  # shoelace areas in pixels
    expected = quad_area if split == "0-2" else triangle_area
    assert abs(covered - expected) < 40, (covered, expected)


@pytest.mark.parametrize("material_at,expected", [
    (None, ["1-3"] * 4),          # one draw, vertex 0 outside: all quads take the 1-3 split
    (7, ["1-3", "0-2", "0-2", "0-2"]),  # Mesa flushes quad 0 alone; quads 1.. are a new draw
    (8, ["1-3", "1-3", "0-2", "0-2"]),
    (0, ["1-3"] * 4),             # before any vertex: no split
])
def test_mid_primitive_material_splits_the_mesa_draw(ctx, material_at, expected):
    setup_ortho()
    glBegin(GL_QUADS)
    for k in range(16):
        if k == material_at:
            glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.9, 0.1, 0.2, 1))
        q, corner = divmod(k, 4)
        x = [0, 10, 10, 0][corner] + 10 * q
        y = [0, 0, 40, 40][corner]
        glVertex2f(-20 if k == 0 else x, y)  # vertex 0 is outside the view volume
    glEnd()
    batch = ctx._pending[-1]
    ctx._split_quads([batch])
    got = ["1-3" if tuple(batch.tris[2 * q]) == (4 * q, 4 * q + 1, 4 * q + 3) else "0-2"
           for q in range(4)]
    assert got == expected
