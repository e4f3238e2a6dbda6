"""Vertex input: glInterleavedArrays, glArrayElement, range and multi draws, edge flags,
glPushClientAttrib, glRect*v, and the current texture coordinates / secondary colour /
fog coordinate / edge flag as state, compared with Mesa and with equivalent calls."""

import ctypes

import numpy as np
import pytest

import phong.gl
from phong.gl.GL import *

W = 40


def _mesa(fn):
    """fn(GL) in a fresh Mesa context; its result."""
    from phong.reference import mesa

    ok, why = mesa.available()
    if not ok:
        pytest.fail(f"Mesa llvmpipe reference unavailable: {why}", pytrace=False)
    with mesa.MesaSession(8, 8):
        gl, _, _ = mesa.modules()
        try:
            return fn(gl)
        finally:
            gl.glGetError()


def _same(a, b):
    """Equal in value, NumPy type and shape (PyOpenGL's return conventions)."""
    assert type(a) is type(b), (a, b)
    if isinstance(a, np.ndarray):
        assert a.dtype == b.dtype and a.shape == b.shape, (a, b)
        np.testing.assert_array_equal(a, b)
    else:
        assert a == b, (a, b)


# ---------------------------------------------------------------------------
# Current values as state.


def _current_values(GL):
    out = []
    q = (GL.GL_CURRENT_TEXTURE_COORDS, GL.GL_CURRENT_SECONDARY_COLOR, GL.GL_CURRENT_FOG_COORD,
         GL.GL_EDGE_FLAG)

    def dump():
        for p in q:
            out.extend([GL.glGetFloatv(p), GL.glGetIntegerv(p), GL.glGetBooleanv(p),
                        GL.glGetDoublev(p)])

    dump()
    GL.glTexCoord2f(0.5, 0.25)
    GL.glSecondaryColor3f(0.5, 0.25, 1.0)
    GL.glFogCoordf(2.5)
    GL.glEdgeFlag(GL.GL_FALSE)
    dump()
    GL.glTexCoord3d(0.6, -0.6, 1.5)
    GL.glSecondaryColor3ub(255, 0, 128)
    GL.glFogCoordd(-1.5)
    GL.glEdgeFlagv([1])
    dump()
    GL.glTexCoord4s(1, 2, 3, 4)
    GL.glSecondaryColor3s(-32768, 0, 32767)
    GL.glFogCoordfv([0.75])
    GL.glBegin(GL.GL_TRIANGLES)   # legal between glBegin and glEnd
    GL.glTexCoord1i(3)
    GL.glSecondaryColor3bv([127, -128, 0])
    GL.glEdgeFlag(0)
    GL.glEnd()
    dump()
    return out


def test_current_values_are_queried_as_mesa_answers():
    ours = _current_values(phong.gl.GL)
    theirs = _mesa(_current_values)
    assert len(ours) == len(theirs) == 64
    for a, b in zip(ours, theirs, strict=True):
        _same(a, b)


def test_current_values_are_compiled_into_lists():
    glNewList(1, GL_COMPILE)
    glTexCoord2f(0.5, 0.5)
    glFogCoordf(3.0)
    glEndList()
    assert glGetFloatv(GL_CURRENT_TEXTURE_COORDS).tolist() == [0, 0, 0, 1]
    glCallList(1)
    assert glGetFloatv(GL_CURRENT_TEXTURE_COORDS).tolist() == [0.5, 0.5, 0, 1]
    assert glGetFloatv(GL_CURRENT_FOG_COORD) == 3.0


# ---------------------------------------------------------------------------
# Array state and its queries.


def _array_state(GL):
    a = np.zeros(64, np.float32)
    out = []
    qs = [GL.GL_TEXTURE_COORD_ARRAY_SIZE, GL.GL_TEXTURE_COORD_ARRAY_TYPE,
          GL.GL_TEXTURE_COORD_ARRAY_STRIDE, GL.GL_SECONDARY_COLOR_ARRAY_SIZE,
          GL.GL_SECONDARY_COLOR_ARRAY_TYPE, GL.GL_SECONDARY_COLOR_ARRAY_STRIDE,
          GL.GL_FOG_COORD_ARRAY_TYPE, GL.GL_FOG_COORD_ARRAY_STRIDE,
          GL.GL_EDGE_FLAG_ARRAY_STRIDE, GL.GL_CLIENT_ATTRIB_STACK_DEPTH,
          GL.GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, GL.GL_MAX_ELEMENTS_VERTICES,
          GL.GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, GL.GL_EDGE_FLAG_ARRAY_BUFFER_BINDING]

    def dump():
        out.extend(GL.glGetIntegerv(q) for q in qs)

    def err(f):
        try:
            f()
        except Exception as e:
            return int(e.err)
        return int(GL.glGetError())

    dump()
    GL.glTexCoordPointer(3, GL.GL_SHORT, 8, a)
    GL.glSecondaryColorPointer(4, GL.GL_UNSIGNED_BYTE, 12, a)
    GL.glFogCoordPointer(GL.GL_DOUBLE, 16, a)
    GL.glEdgeFlagPointer(5, a)
    GL.glPushClientAttrib(GL.GL_CLIENT_VERTEX_ARRAY_BIT)
    dump()
    b = GL.glGenBuffers(1)
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, b)
    GL.glBufferData(GL.GL_ARRAY_BUFFER, 64, None, GL.GL_STATIC_DRAW)
    GL.glTexCoordPointer(1, GL.GL_FLOAT, 0, None)
    GL.glEdgeFlagPointer(0, ctypes.c_void_p(4))
    GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
    dump()
    out.append(GL.glGetPointerv(GL.GL_EDGE_FLAG_ARRAY_POINTER))
    GL.glPopClientAttrib()
    dump()
    out.append(GL.glIsEnabled(GL.GL_TEXTURE_COORD_ARRAY))
    out.append(GL.glGetIntegerv(GL.GL_ARRAY_BUFFER_BINDING))   # restored: 0
    out += [err(lambda: GL.glTexCoordPointer(5, GL.GL_FLOAT, 0, a)),
            err(lambda: GL.glTexCoordPointer(2, GL.GL_UNSIGNED_BYTE, 0, a)),
            err(lambda: GL.glSecondaryColorPointer(2, GL.GL_FLOAT, 0, a)),
            err(lambda: GL.glFogCoordPointer(GL.GL_INT, 0, a)),
            err(lambda: GL.glEdgeFlagPointer(-1, a)),
            err(lambda: GL.glPopClientAttrib()),
            err(lambda: [GL.glPushClientAttrib(GL.GL_CLIENT_ALL_ATTRIB_BITS)
                         for _ in range(17)])]
    return out


def test_array_state_and_client_attrib_stack_as_mesa():
    ours = _array_state(phong.gl.GL)
    theirs = _mesa(_array_state)
    assert len(ours) == len(theirs)
    for a, b in zip(ours, theirs, strict=True):
        _same(a, b)
    assert ours[-7:] == [GL_INVALID_VALUE, GL_INVALID_ENUM, GL_INVALID_VALUE, GL_INVALID_ENUM,
                         GL_INVALID_VALUE, GL_STACK_UNDERFLOW, GL_STACK_OVERFLOW]


def test_client_attrib_stack_restores_pointers_and_caps():
    a, b = np.zeros(9, np.float32), np.ones(9, np.float32)
    glVertexPointer(3, GL_FLOAT, 0, a)
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT)
    glEnableClientState(GL_VERTEX_ARRAY)
    glVertexPointer(2, GL_FLOAT, 8, b)
    glPopClientAttrib()
    assert glIsEnabled(GL_VERTEX_ARRAY) == 0
    assert glGetIntegerv(GL_VERTEX_ARRAY_SIZE) == 3
    assert glGetPointerv(GL_VERTEX_ARRAY_POINTER) == a.ctypes.data
    glPixelStorei(GL_PACK_ALIGNMENT, 1)
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT)
    glPixelStorei(GL_PACK_ALIGNMENT, 8)
    glPopClientAttrib()
    assert phong.gl.current().misc[("pixelstore", GL_PACK_ALIGNMENT)] == 1


# ---------------------------------------------------------------------------
# glInterleavedArrays: the 14 formats of GL 2.1 Table 2.5, written out by hand here.

FORMATS = {
    "GL_V2F": ("v2",), "GL_V3F": ("v3",), "GL_C4UB_V2F": ("c4ub", "v2"),
    "GL_C4UB_V3F": ("c4ub", "v3"), "GL_C3F_V3F": ("c3", "v3"), "GL_N3F_V3F": ("n", "v3"),
    "GL_C4F_N3F_V3F": ("c4", "n", "v3"), "GL_T2F_V3F": ("t2", "v3"),
    "GL_T4F_V4F": ("t4", "v4"), "GL_T2F_C4UB_V3F": ("t2", "c4ub", "v3"),
    "GL_T2F_C3F_V3F": ("t2", "c3", "v3"), "GL_T2F_N3F_V3F": ("t2", "n", "v3"),
    "GL_T2F_C4F_N3F_V3F": ("t2", "c4", "n", "v3"),
    "GL_T4F_C4F_N3F_V4F": ("t4", "c4", "n", "v4"),
}


def _interleaved_bytes(parts, n, seed, pad=0):
    """n vertices of triangles in [-0.9, 0.9]², as bytes per the format's parts; stride."""
    rng = np.random.default_rng(seed)
    recs = []
    for _ in range(n):
        rec = b""
        for p in parts:
            if p == "c4ub":
                rec += bytes(rng.integers(40, 256, 4).astype(np.uint8))
            elif p[0] == "c":
                rec += rng.uniform(0.15, 1, int(p[1])).astype(np.float32).tobytes()
            elif p == "n":
                nv = rng.normal(size=3)
                nv[2] = abs(nv[2]) + 0.5
                rec += nv.astype(np.float32).tobytes()
            elif p[0] == "t":
                rec += rng.uniform(0, 1, int(p[1])).astype(np.float32).tobytes()
            else:
                v = [*rng.uniform(-0.9, 0.9, 2), rng.uniform(-0.5, 0.5), 1.0][: int(p[1])]
                if p == "v4":
                    v[3] = rng.uniform(0.8, 1.2)
                rec += np.array(v, np.float32).tobytes()
        recs.append(rec + bytes(pad))
    return np.frombuffer(b"".join(recs), np.uint8).copy(), len(recs[0])


def _draw_interleaved(GL, name, data, stride, vbo=False):
    parts = FORMATS[name]
    GL.glClearColor(0.1, 0.1, 0.1, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    if "n" in parts:
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glEnable(GL.GL_COLOR_MATERIAL)
        GL.glEnable(GL.GL_NORMALIZE)
    GL.glColor3f(0.9, 0.5, 0.2)
    if vbo:
        b = GL.glGenBuffers(1)
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, b)
        GL.glBufferData(GL.GL_ARRAY_BUFFER, np.concatenate([np.zeros(16, np.uint8), data]),
                        GL.GL_STATIC_DRAW)
        GL.glInterleavedArrays(getattr(GL, name), stride, ctypes.c_void_p(16))
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, 0)
    else:
        GL.glInterleavedArrays(getattr(GL, name), stride, data)
    GL.glDrawArrays(GL.GL_TRIANGLES, 0, data.size // (stride or _stride(parts)))


def _stride(parts):
    size = {"c4ub": 4, "c3": 12, "c4": 16, "n": 12, "t2": 8, "t4": 16, "v2": 8, "v3": 12,
            "v4": 16}
    return sum(size[p] for p in parts)


@pytest.mark.parametrize("name", list(FORMATS))
def test_interleaved_format_matches_mesa(name, both):
    data, stride = _interleaved_bytes(FORMATS[name], 30, seed=len(name))
    assert stride == _stride(FORMATS[name])
    ours, theirs = both(lambda GL: _draw_interleaved(GL, name, data, 0), W, W)
    drawn = (theirs[..., :3] != 26).any(-1)
    assert drawn.sum() > 200
    assert np.abs(ours.astype(int) - theirs.astype(int)).max() <= 1
    assert ((ours[..., :3] != 26).any(-1) == drawn).all()


@pytest.mark.parametrize("name", ["GL_C4UB_V3F", "GL_T2F_C4F_N3F_V3F", "GL_T4F_C4F_N3F_V4F"])
def test_interleaved_from_a_buffer_with_padding_equals_client_memory(name):
    data, stride = _interleaved_bytes(FORMATS[name], 30, seed=7, pad=8)
    images = []
    for vbo in (False, True):
        ctx = phong.gl.Context(W, W)
        _draw_interleaved(phong.gl.GL, name, data, stride, vbo=vbo)
        images.append(ctx.read_rgba())
    np.testing.assert_array_equal(images[0], images[1])


def _interleaved_state(GL):
    out = []
    data = np.zeros(600, np.float32)
    for name in FORMATS:
        GL.glEnableClientState(GL.GL_EDGE_FLAG_ARRAY)
        GL.glEnableClientState(GL.GL_FOG_COORD_ARRAY)
        GL.glInterleavedArrays(getattr(GL, name), 0, data)
        for cap in (GL.GL_TEXTURE_COORD_ARRAY, GL.GL_COLOR_ARRAY, GL.GL_NORMAL_ARRAY,
                    GL.GL_VERTEX_ARRAY, GL.GL_EDGE_FLAG_ARRAY, GL.GL_FOG_COORD_ARRAY):
            out.append(GL.glIsEnabled(cap))
        for q in (GL.GL_VERTEX_ARRAY_SIZE, GL.GL_VERTEX_ARRAY_STRIDE, GL.GL_COLOR_ARRAY_SIZE,
                  GL.GL_COLOR_ARRAY_TYPE, GL.GL_TEXTURE_COORD_ARRAY_SIZE):
            out.append(GL.glGetIntegerv(q))
        base = int(data.ctypes.data)
        out += [int(GL.glGetPointerv(p)) - base for p in (
            GL.GL_VERTEX_ARRAY_POINTER, GL.GL_COLOR_ARRAY_POINTER, GL.GL_NORMAL_ARRAY_POINTER,
            GL.GL_TEXTURE_COORD_ARRAY_POINTER)
            if GL.glIsEnabled({GL.GL_VERTEX_ARRAY_POINTER: GL.GL_VERTEX_ARRAY,
                               GL.GL_COLOR_ARRAY_POINTER: GL.GL_COLOR_ARRAY,
                               GL.GL_NORMAL_ARRAY_POINTER: GL.GL_NORMAL_ARRAY,
                               GL.GL_TEXTURE_COORD_ARRAY_POINTER:
                                   GL.GL_TEXTURE_COORD_ARRAY}[p])]
    return out


def test_interleaved_state_as_mesa():
    ours = _interleaved_state(phong.gl.GL)
    theirs = _mesa(_interleaved_state)
    assert len(ours) == len(theirs)
    for a, b in zip(ours, theirs, strict=True):
        _same(a, b)


# ---------------------------------------------------------------------------
# glArrayElement, range and multi draws, glRect*v.


def _grid(GL):
    """A lit 4×4 quad grid as client arrays; (triangle indices (96,) uint32)."""
    xs, ys = np.meshgrid(np.linspace(-0.9, 0.9, 5), np.linspace(-0.9, 0.9, 5))
    pos = np.stack([xs.ravel(), ys.ravel(), 0.2 * xs.ravel()], 1).astype(np.float32)
    col = np.stack([np.linspace(0.2, 1, 25), np.linspace(1, 0.2, 25),
                    np.full(25, 0.5)], 1).astype(np.float32)
    nrm = np.tile(np.float32([0.3, 0.2, 1]), (25, 1))
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glEnable(GL.GL_COLOR_MATERIAL)
    for cap in (GL.GL_VERTEX_ARRAY, GL.GL_NORMAL_ARRAY, GL.GL_COLOR_ARRAY):
        GL.glEnableClientState(cap)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glNormalPointer(GL.GL_FLOAT, 0, nrm)
    GL.glColorPointer(3, GL.GL_FLOAT, 0, col)
    quads = [(r * 5 + c, r * 5 + c + 1, r * 5 + c + 6, r * 5 + c + 5)
             for r in range(4) for c in range(4)]
    return np.array([[q[0], q[1], q[2], q[0], q[2], q[3]] for q in quads], np.uint32).ravel()


def _by_elements(GL):
    idx = _grid(GL)
    GL.glDrawElements(GL.GL_TRIANGLES, idx.size, GL.GL_UNSIGNED_INT, idx)


def _by_range(GL):
    idx = _grid(GL)
    GL.glDrawRangeElements(GL.GL_TRIANGLES, 0, 24, idx.size, GL.GL_UNSIGNED_INT, idx)


def _by_array_element(GL):
    idx = _grid(GL)
    GL.glBegin(GL.GL_TRIANGLES)
    for i in idx:
        GL.glArrayElement(int(i))
    GL.glEnd()


def _by_multi_elements(GL):
    idx = _grid(GL)
    parts = [idx[:30].copy(), idx[30:66].copy(), idx[66:].copy()]
    ptrs = (ctypes.c_void_p * 3)(*[p.ctypes.data for p in parts])
    GL.glMultiDrawElements(GL.GL_TRIANGLES, np.array([p.size for p in parts], np.int32),
                           GL.GL_UNSIGNED_INT, ptrs, 3)


def _by_multi_elements_buffer(GL):
    idx = _grid(GL)
    ib = GL.glGenBuffers(1)
    GL.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, ib)
    GL.glBufferData(GL.GL_ELEMENT_ARRAY_BUFFER, idx, GL.GL_STATIC_DRAW)
    GL.glMultiDrawElements(GL.GL_TRIANGLES, np.array([48, 48], np.int32), GL.GL_UNSIGNED_INT,
                           (ctypes.c_void_p * 2)(0, 48 * 4), 2)
    GL.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, 0)


def _by_multi_arrays(GL):
    idx = _grid(GL)
    pos = np.zeros((idx.size, 3), np.float32)
    xs, ys = np.meshgrid(np.linspace(-0.9, 0.9, 5), np.linspace(-0.9, 0.9, 5))
    grid = np.stack([xs.ravel(), ys.ravel(), 0.2 * xs.ravel()], 1)
    pos[:] = grid[idx]
    col = np.stack([np.linspace(0.2, 1, 25), np.linspace(1, 0.2, 25), np.full(25, 0.5)], 1)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glColorPointer(3, GL.GL_FLOAT, 0, col[idx].astype(np.float32))
    GL.glNormalPointer(GL.GL_FLOAT, 0, np.tile(np.float32([0.3, 0.2, 1]), (idx.size, 1)))
    GL.glMultiDrawArrays(GL.GL_TRIANGLES, np.array([0, 18, 60], np.int32),
                         np.array([18, 42, 36], np.int32), 3)


@pytest.mark.parametrize("draw", [_by_range, _by_array_element, _by_multi_elements,
                                  _by_multi_elements_buffer, _by_multi_arrays],
                         ids=lambda f: f.__name__[4:])
def test_draw_paths_equal_draw_elements_and_mesa(draw, both):
    ctx = phong.gl.Context(W, W)
    _by_elements(phong.gl.GL)
    expected = ctx.read_rgba()[::-1]
    ours, theirs = both(draw, W, W)
    assert (expected[..., :3] != 0).any(-1).sum() > 900
    np.testing.assert_array_equal(ours, expected)
    assert np.abs(ours.astype(int) - theirs.astype(int)).max() <= 1   # lit: the targets
    assert ((ours[..., :3] != 0).any(-1) == (theirs[..., :3] != 0).any(-1)).all()


def _array_element_state(GL):
    tc = np.arange(8, dtype=np.float32).reshape(4, 2) / 8
    sc = np.array([[255, 0, 0], [0, 255, 0], [0, 0, 255], [10, 20, 30]], np.uint8)
    fc = np.array([0.5, 1.5, 2.5, 3.5], np.float32)
    ef = np.array([1, 0, 1, 0], np.uint8)
    pos = np.zeros((4, 3), np.float32)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, tc)
    GL.glSecondaryColorPointer(3, GL.GL_UNSIGNED_BYTE, 0, sc)
    GL.glFogCoordPointer(GL.GL_FLOAT, 0, fc)
    GL.glEdgeFlagPointer(0, ef)
    for cap in (GL.GL_VERTEX_ARRAY, GL.GL_TEXTURE_COORD_ARRAY, GL.GL_SECONDARY_COLOR_ARRAY,
                GL.GL_FOG_COORD_ARRAY, GL.GL_EDGE_FLAG_ARRAY):
        GL.glEnableClientState(cap)
    out = []
    for i in (1, 3):
        GL.glBegin(GL.GL_POINTS)
        GL.glArrayElement(i)
        GL.glEnd()
        out += [GL.glGetFloatv(GL.GL_CURRENT_TEXTURE_COORDS),
                GL.glGetFloatv(GL.GL_CURRENT_SECONDARY_COLOR),
                GL.glGetFloatv(GL.GL_CURRENT_FOG_COORD), GL.glGetBooleanv(GL.GL_EDGE_FLAG)]
    return out


def test_array_element_sets_every_current_value_as_mesa():
    ours = _array_element_state(phong.gl.GL)
    theirs = _mesa(_array_element_state)
    for a, b in zip(ours, theirs, strict=True):
        _same(a, b)
    assert ours[0].tolist() == [0.25, 0.375, 0, 1]


def test_range_and_multi_draw_errors(no_raise):
    idx = np.zeros(3, np.uint32)
    glDrawRangeElements(GL_TRIANGLES, 5, 2, 3, GL_UNSIGNED_INT, idx)
    assert glGetError() == GL_INVALID_VALUE
    glMultiDrawArrays(GL_TRIANGLES, [0, 3], [3, 3], -1)
    assert glGetError() == GL_INVALID_VALUE
    glMultiDrawArrays(GL_TRIANGLES, [0, 3], [3, -3], 2)
    assert glGetError() == GL_INVALID_VALUE
    glMultiDrawElements(GL_TRIANGLES, [3], GL_FLOAT, [idx], 1)
    assert glGetError() == GL_INVALID_ENUM


def test_rect_vector_forms_equal_rect():
    images = []
    for call in (lambda: glRectf(-0.5, -0.25, 0.75, 0.5),
                 lambda: glRectfv([-0.5, -0.25], [0.75, 0.5]),
                 lambda: glRectdv(np.array([-0.5, -0.25]), (0.75, 0.5))):
        ctx = phong.gl.Context(W, W)
        glColor3f(0.2, 0.6, 1.0)
        call()
        images.append(ctx.read_rgba())
    assert (images[0][..., 2] == 255).sum() == 25 * 15   # 0.625·40 × 0.375·40 pixels
    for img in images[1:]:
        np.testing.assert_array_equal(img, images[0])
    glRectiv([0, 0], [1, 1])
    glRectsv([0, 0], [1, 1])


def test_texcoord_dispatcher():
    glTexCoord(0.5, 0.25)
    assert glGetFloatv(GL_CURRENT_TEXTURE_COORDS).tolist() == [0.5, 0.25, 0, 1]
    glTexCoord(0.5, 0.25, 0.125, 2.0)
    assert glGetFloatv(GL_CURRENT_TEXTURE_COORDS).tolist() == [0.5, 0.25, 0.125, 2.0]
