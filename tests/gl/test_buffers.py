"""Buffer objects (GL 2.1 §2.9): names, data stores, mapping, errors, and drawing from them.

Expected values are GL's rules and Mesa 22.3.6's measured answers (the error tests
run every call on Mesa too and compare the codes); images drawn from buffers are
compared with the same arrays drawn from client memory, and with Mesa.
"""

import ctypes

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import phong.gl
from phong.gl.GL import *

# ---------------------------------------------------------------------------
# Names, data stores, parameters.


def test_names_are_allocated_above_every_name_used():
    assert glGenBuffers(1) == 1 and isinstance(glGenBuffers(1), np.uint32)  # 1, then 2
    three = glGenBuffers(3)
    assert three.dtype == np.uint32 and three.tolist() == [3, 4, 5]
    glDeleteBuffers(1, [4])
    assert glGenBuffers(1) == 6          # Mesa reuses no name
    glBindBuffer(GL_ARRAY_BUFFER, 10)    # an unused name: created by the bind
    assert glIsBuffer(10) == 1
    assert glGenBuffers(2).tolist() == [11, 12]
    assert glGenBuffers(0).size == 0


def test_a_generated_name_is_a_buffer_once_bound():
    b = glGenBuffers(1)
    assert glIsBuffer(b) == 0
    glBindBuffer(GL_ARRAY_BUFFER, b)
    assert glIsBuffer(b) == 1
    assert glGetIntegerv(GL_ARRAY_BUFFER_BINDING) == b
    glDeleteBuffers(1, [b])
    assert glIsBuffer(b) == 0
    assert glGetIntegerv(GL_ARRAY_BUFFER_BINDING) == 0   # the binding reverts to 0
    assert glIsBuffer(0) == 0


def test_data_store_round_trip_and_parameters():
    b = glGenBuffers(1)
    glBindBuffer(GL_ARRAY_BUFFER, b)
    data = np.arange(12, dtype=np.float32)
    glBufferData(GL_ARRAY_BUFFER, data, GL_STATIC_DRAW)            # PyOpenGL's 3-argument form
    assert glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE) == 48
    assert isinstance(glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), np.int32)
    assert glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_USAGE) == GL_STATIC_DRAW
    assert glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS) == GL_READ_WRITE
    assert glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED) == 0
    got = glGetBufferSubData(GL_ARRAY_BUFFER, 4, 8)
    assert got.dtype == np.uint8 and got.view(np.float32).tolist() == [1.0, 2.0]
    glBufferSubData(GL_ARRAY_BUFFER, 4, np.array([7.5], np.float32))     # (offset, data)
    glBufferSubData(GL_ARRAY_BUFFER, 8, 4, np.array([9.0], np.float32))  # (offset, size, data)
    assert glGetBufferSubData(GL_ARRAY_BUFFER, 0, 16).view(np.float32).tolist() == \
        [0.0, 7.5, 9.0, 3.0]
    glBufferData(GL_ARRAY_BUFFER, 8, None, GL_DYNAMIC_DRAW)             # no data: zeros
    assert glGetBufferSubData(GL_ARRAY_BUFFER, 0, 8).tolist() == [0] * 8
    glBufferData(GL_ARRAY_BUFFER, b"abcd", GL_STREAM_DRAW)
    assert bytes(glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4)) == b"abcd"
    glBufferData(GL_ARRAY_BUFFER, (ctypes.c_float * 2)(1.5, 2.5), GL_STREAM_DRAW)
    assert glGetBufferSubData(GL_ARRAY_BUFFER, 0, 8).view(np.float32).tolist() == [1.5, 2.5]


def test_map_writes_through_the_pointer():
    b = glGenBuffers(1)
    glBindBuffer(GL_ARRAY_BUFFER, b)
    glBufferData(GL_ARRAY_BUFFER, 16, None, GL_DYNAMIC_DRAW)
    ptr = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY)
    assert isinstance(ptr, int) and ptr != 0
    assert glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED) == 1
    assert glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS) == GL_WRITE_ONLY
    assert glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER) == ptr
    src = np.array([1, 2, 3, 4], np.float32)
    ctypes.memmove(ptr, src.ctypes.data, 16)
    (ctypes.c_float * 4).from_address(ptr)[3] = 8.0
    assert glUnmapBuffer(GL_ARRAY_BUFFER) == 1
    assert glGetBufferSubData(GL_ARRAY_BUFFER, 0, 16).view(np.float32).tolist() == [1, 2, 3, 8]


def test_errors_are_recorded_without_change(no_raise):
    b = glGenBuffers(1)
    glBindBuffer(GL_ARRAY_BUFFER, b)
    glBufferData(GL_ARRAY_BUFFER, np.arange(4, dtype=np.float32), GL_STATIC_DRAW)
    glBufferData(GL_ARRAY_BUFFER, -1, None, GL_STATIC_DRAW)
    assert glGetError() == GL_INVALID_VALUE
    assert glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE) == 16
    assert glUnmapBuffer(GL_ARRAY_BUFFER) == 0
    assert glGetError() == GL_INVALID_OPERATION


# Each case: calls on a context with buffer 1 bound to GL_ARRAY_BUFFER holding 16 bytes.
# The error code of the last call is compared with Mesa's.
ERROR_CASES = {
    "bind bad target": lambda GL: GL.glBindBuffer(0x1234, 1),
    "data bad target": lambda GL: GL.glBufferData(0x1234, 4, None, GL.GL_STATIC_DRAW),
    "data negative size": lambda GL: GL.glBufferData(GL.GL_ARRAY_BUFFER, -1, None,
                                                     GL.GL_STATIC_DRAW),
    "data bad usage": lambda GL: GL.glBufferData(GL.GL_ARRAY_BUFFER, 4, None, 0x1234),
    "data buffer 0": lambda GL: (GL.glBindBuffer(GL.GL_ARRAY_BUFFER, 0),
                                 GL.glBufferData(GL.GL_ARRAY_BUFFER, 4, None,
                                                 GL.GL_STATIC_DRAW)),
    "sub past end": lambda GL: GL.glBufferSubData(GL.GL_ARRAY_BUFFER, 12,
                                                  np.zeros(2, np.float32)),
    "sub negative offset": lambda GL: GL.glBufferSubData(GL.GL_ARRAY_BUFFER, -4,
                                                         np.zeros(1, np.float32)),
    "sub while mapped": lambda GL: (GL.glMapBuffer(GL.GL_ARRAY_BUFFER, GL.GL_READ_WRITE),
                                    GL.glBufferSubData(GL.GL_ARRAY_BUFFER, 0,
                                                       np.zeros(1, np.float32))),
    "get past end": lambda GL: GL.glGetBufferSubData(GL.GL_ARRAY_BUFFER, 12, 8),
    "get while mapped": lambda GL: (GL.glMapBuffer(GL.GL_ARRAY_BUFFER, GL.GL_READ_ONLY),
                                    GL.glGetBufferSubData(GL.GL_ARRAY_BUFFER, 0, 4)),
    "map twice": lambda GL: (GL.glMapBuffer(GL.GL_ARRAY_BUFFER, GL.GL_READ_ONLY),
                             GL.glMapBuffer(GL.GL_ARRAY_BUFFER, GL.GL_READ_ONLY)),
    "map bad access": lambda GL: GL.glMapBuffer(GL.GL_ARRAY_BUFFER, 0x1234),
    "map buffer 0": lambda GL: (GL.glBindBuffer(GL.GL_ARRAY_BUFFER, 0),
                                GL.glMapBuffer(GL.GL_ARRAY_BUFFER, GL.GL_READ_ONLY)),
    "unmap not mapped": lambda GL: GL.glUnmapBuffer(GL.GL_ARRAY_BUFFER),
    "parameter bad target": lambda GL: GL.glGetBufferParameteriv(0x1234, GL.GL_BUFFER_SIZE),
    "parameter buffer 0": lambda GL: (GL.glBindBuffer(GL.GL_ARRAY_BUFFER, 0),
                                      GL.glGetBufferParameteriv(GL.GL_ARRAY_BUFFER,
                                                                GL.GL_BUFFER_SIZE)),
    "delete negative n": lambda GL: GL.glDeleteBuffers(-1, [1]),
    "bind between begin/end": lambda GL: (GL.glBegin(GL.GL_TRIANGLES),
                                          GL.glBindBuffer(GL.GL_ARRAY_BUFFER, 1),
                                          GL.glEnd()),
    "valid: delete 0 and unknown": lambda GL: GL.glDeleteBuffers(2, [0, 99]),
    "valid: pixel pack target": lambda GL: GL.glBindBuffer(GL.GL_PIXEL_PACK_BUFFER, 1),
}


def _error_of(GL, case) -> int:
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, 1)
    GL.glBufferData(GL.GL_ARRAY_BUFFER, 16, None, GL.GL_STATIC_DRAW)
    err = 0
    try:
        case(GL)
    except Exception as e:  # GLError from either side (PyOpenGL's or phong's)
        err = int(getattr(e, "err", -1))
    return err or int(GL.glGetError())


@pytest.mark.parametrize("name", list(ERROR_CASES))
def test_error_codes_match_mesa(name, both):
    from phong.reference import mesa

    case = ERROR_CASES[name]
    ours = _error_of(phong.gl.GL, case)
    with mesa.MesaSession(8, 8):
        gl, _, _ = mesa.modules()
        theirs = _error_of(gl, case)
        gl.glGetError()
    assert ours == theirs, f"{name}: phong {ours:#x}, Mesa {theirs:#x}"
    assert (ours == 0) == name.startswith("valid")


# ---------------------------------------------------------------------------
# Drawing from buffers.

W = 40


def _mesh(n: int = 24, seed: int = 3):
    """n lit triangles with per-vertex normals and colours: (pos (3n,3), nrm, col (3n,4))."""
    rng = np.random.default_rng(seed)
    pos = rng.uniform(-0.9, 0.9, (3 * n, 3)).astype(np.float32)
    pos[:, 2] = rng.uniform(-0.5, 0.5, 3 * n)
    nrm = rng.normal(size=(3 * n, 3)).astype(np.float32)
    nrm[:, 2] = np.abs(nrm[:, 2]) + 0.5
    col = rng.uniform(0.1, 1.0, (3 * n, 4)).astype(np.float32)
    return pos, nrm, col


def _lit(GL):
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glEnable(GL.GL_COLOR_MATERIAL)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_NORMALIZE)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)


def _draw_client(GL, pos, nrm, col):
    _lit(GL)
    for cap in (GL.GL_VERTEX_ARRAY, GL.GL_NORMAL_ARRAY, GL.GL_COLOR_ARRAY):
        GL.glEnableClientState(cap)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glNormalPointer(GL.GL_FLOAT, 0, nrm)
    GL.glColorPointer(4, GL.GL_FLOAT, 0, col)
    GL.glDrawArrays(GL.GL_TRIANGLES, 0, len(pos))


def _interleave(pos, nrm, col, pad: int):
    """One float32 buffer: per vertex [pad floats][pos 3][nrm 3][col 4]; (bytes, stride)."""
    n = len(pos)
    rec = np.zeros((n, pad + 10), np.float32)
    rec[:, pad:pad + 3], rec[:, pad + 3:pad + 6], rec[:, pad + 6:] = pos, nrm, col
    return rec, rec.shape[1] * 4


def _draw_vbo(GL, pos, nrm, col, pad=0, lead=0, offset=ctypes.c_void_p):
    """The same mesh from one interleaved GL_ARRAY_BUFFER (``lead`` bytes before it)."""
    _lit(GL)
    rec, stride = _interleave(pos, nrm, col, pad)
    blob = np.concatenate([np.zeros(lead, np.uint8), rec.reshape(-1).view(np.uint8)])
    vbo = GL.glGenBuffers(1)
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, vbo)
    GL.glBufferData(GL.GL_ARRAY_BUFFER, blob, GL.GL_STATIC_DRAW)
    for cap in (GL.GL_VERTEX_ARRAY, GL.GL_NORMAL_ARRAY, GL.GL_COLOR_ARRAY):
        GL.glEnableClientState(cap)
    base = lead + 4 * pad
    GL.glVertexPointer(3, GL.GL_FLOAT, stride, offset(base) if base or offset is int else None)
    GL.glNormalPointer(GL.GL_FLOAT, stride, offset(base + 12))
    GL.glColorPointer(4, GL.GL_FLOAT, stride, offset(base + 24))
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, 0)      # the pointers keep their buffer
    GL.glDrawArrays(GL.GL_TRIANGLES, 0, len(pos))
    GL.glDeleteBuffers(1, [vbo])


def _render(draw, *args, **kw):
    ctx = phong.gl.Context(W, W)
    draw(phong.gl.GL, *args, **kw)
    return ctx.read_rgba()


@settings(max_examples=15, deadline=None)
@given(pad=st.integers(0, 3), lead=st.sampled_from([0, 4, 12, 64]),
       offset=st.sampled_from([ctypes.c_void_p, int]), seed=st.integers(0, 1000))
def test_vbo_draw_equals_client_arrays(pad, lead, offset, seed):
    """Property: any layout of the same data in a buffer draws the client arrays' image."""
    mesh = _mesh(12, seed)
    expected = _render(_draw_client, *mesh)
    got = _render(_draw_vbo, *mesh, pad=pad, lead=lead, offset=offset)
    assert (expected[..., :3] != 0).any()
    np.testing.assert_array_equal(got, expected)


def test_vbo_draw_matches_mesa(both):
    mesh = _mesh(24)
    ours, theirs = both(lambda GL: _draw_vbo(GL, *mesh, pad=1, lead=8), W, W)
    drawn = (theirs[..., :3] != 0).any(-1)
    assert drawn.sum() > 300
    assert np.abs(ours.astype(int) - theirs.astype(int)).max() <= 1
    assert ((ours[..., :3] != 0).any(-1) == drawn).all()


def _draw_indexed_vbo(GL, index_offset, index_type=None):
    """A lit quad grid from a vertex buffer and an element buffer at ``index_offset``."""
    _lit(GL)
    xs, ys = np.meshgrid(np.linspace(-0.8, 0.8, 5), np.linspace(-0.8, 0.8, 5))
    pos = np.stack([xs.ravel(), ys.ravel(), 0.3 * xs.ravel() * ys.ravel()], 1).astype(np.float32)
    nrm = np.tile(np.float32([0.2, 0.3, 1.0]), (25, 1))
    quads = [(r * 5 + c, r * 5 + c + 1, r * 5 + c + 6, r * 5 + c + 5)
             for r in range(4) for c in range(4)]
    idx = np.array([[q[0], q[1], q[2], q[0], q[2], q[3]] for q in quads], np.uint16).ravel()
    vb, ib = GL.glGenBuffers(2)
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, vb)
    GL.glBufferData(GL.GL_ARRAY_BUFFER, np.concatenate([pos, nrm], 1), GL.GL_STATIC_DRAW)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 24, None)
    GL.glNormalPointer(GL.GL_FLOAT, 24, ctypes.c_void_p(12))
    GL.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, ib)
    blob = np.concatenate([np.zeros(index_offset, np.uint8), idx.view(np.uint8)])
    GL.glBufferData(GL.GL_ELEMENT_ARRAY_BUFFER, blob, GL.GL_STATIC_DRAW)
    GL.glDrawElements(GL.GL_TRIANGLES, idx.size, GL.GL_UNSIGNED_SHORT,
                      ctypes.c_void_p(index_offset) if index_offset else None)
    GL.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, 0)
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, 0)


@pytest.mark.parametrize("index_offset", [0, 6])
def test_element_buffer_matches_mesa(both, index_offset):
    ours, theirs = both(lambda GL: _draw_indexed_vbo(GL, index_offset), W, W)
    assert (theirs[..., :3] != 0).any(-1).sum() > 600
    np.testing.assert_array_equal(ours, theirs)


def test_buffer_changes_after_the_pointer_call_are_drawn():
    """The pointer names the buffer object: later glBufferSubData / glBufferData count."""
    pos, nrm, col = _mesh(8)
    expected = _render(_draw_client, pos, nrm, col)

    def draw(GL):
        _lit(GL)
        vb = GL.glGenBuffers(1)
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, vb)
        GL.glBufferData(GL.GL_ARRAY_BUFFER, 4, None, GL.GL_STATIC_DRAW)   # too small yet
        for cap, ptr in ((GL.GL_VERTEX_ARRAY, lambda: GL.glVertexPointer(3, GL.GL_FLOAT, 0,
                                                                         None)),
                         (GL.GL_NORMAL_ARRAY, lambda: GL.glNormalPointer(
                             GL.GL_FLOAT, 0, pos.nbytes)),
                         (GL.GL_COLOR_ARRAY, lambda: GL.glColorPointer(
                             4, GL.GL_FLOAT, 0, 2 * pos.nbytes))):
            GL.glEnableClientState(cap)
            ptr()
        GL.glBufferData(GL.GL_ARRAY_BUFFER, 2 * pos.nbytes + col.nbytes, None,
                        GL.GL_STATIC_DRAW)
        GL.glBufferSubData(GL.GL_ARRAY_BUFFER, 0, pos)
        GL.glBufferSubData(GL.GL_ARRAY_BUFFER, pos.nbytes, nrm)
        GL.glBufferSubData(GL.GL_ARRAY_BUFFER, 2 * pos.nbytes, col)
        GL.glDrawArrays(GL.GL_TRIANGLES, 0, len(pos))

    np.testing.assert_array_equal(_render(draw), expected)


def test_display_list_keeps_the_buffer_contents_of_compile_time():
    pos, nrm, col = _mesh(8)
    expected = _render(_draw_client, pos, nrm, col)
    ctx = phong.gl.Context(W, W)
    _lit(phong.gl.GL)
    vb = glGenBuffers(1)
    glBindBuffer(GL_ARRAY_BUFFER, vb)
    rec, stride = _interleave(pos, nrm, col, 0)
    glBufferData(GL_ARRAY_BUFFER, rec, GL_STATIC_DRAW)
    for cap in (GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY):
        glEnableClientState(cap)
    glVertexPointer(3, GL_FLOAT, stride, None)
    glNormalPointer(GL_FLOAT, stride, 12)
    glColorPointer(4, GL_FLOAT, stride, 24)
    glNewList(1, GL_COMPILE)
    glDrawArrays(GL_TRIANGLES, 0, len(pos))
    glEndList()
    glBufferData(GL_ARRAY_BUFFER, np.zeros_like(rec), GL_STATIC_DRAW)   # after compiling
    glCallList(1)
    np.testing.assert_array_equal(ctx.read_rgba(), expected)


def test_pointer_queries():
    vb = glGenBuffers(1)
    glBindBuffer(GL_ARRAY_BUFFER, vb)
    glBufferData(GL_ARRAY_BUFFER, 64, None, GL_STATIC_DRAW)
    assert isinstance(glVertexPointer(3, GL_FLOAT, 0, 12), ctypes.c_void_p)  # as PyOpenGL
    assert glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING) == vb
    assert glGetPointerv(GL_VERTEX_ARRAY_POINTER) == 12
    assert isinstance(glGetPointerv(GL_VERTEX_ARRAY_POINTER), np.uint64)
    glNormalPointer(GL_FLOAT, 0, ctypes.c_void_p(24))
    assert glGetPointerv(GL_NORMAL_ARRAY_POINTER) == 24
    glBindBuffer(GL_ARRAY_BUFFER, 0)
    assert glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING) == vb   # kept by the array
    a = np.zeros(9, np.float32)
    glColorPointer(3, GL_FLOAT, 0, a)
    assert glGetIntegerv(GL_COLOR_ARRAY_BUFFER_BINDING) == 0
    assert glGetPointerv(GL_COLOR_ARRAY_POINTER) == a.ctypes.data


def test_bad_pointers_get_clear_errors():
    vb = glGenBuffers(1)
    glBindBuffer(GL_ARRAY_BUFFER, vb)
    glBufferData(GL_ARRAY_BUFFER, 36, None, GL_STATIC_DRAW)
    with pytest.raises(ValueError, match="byte offset"):
        glVertexPointer(3, GL_FLOAT, 0, np.zeros(9, np.float32))
    glBindBuffer(GL_ARRAY_BUFFER, 0)
    glEnableClientState(GL_VERTEX_ARRAY)
    glVertexPointer(3, GL_FLOAT, 0, 16)       # an address: no buffer was bound
    with pytest.raises(ValueError, match="no GL_ARRAY_BUFFER was bound"):
        glDrawArrays(GL_TRIANGLES, 0, 3)
    glVertexPointer(3, GL_FLOAT, 0, np.zeros(9, np.float32))
    with pytest.raises(ValueError, match="no GL_ELEMENT_ARRAY_BUFFER"):
        glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, None)
    ib = glGenBuffers(1)
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ib)
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, np.zeros(2, np.uint32), GL_STATIC_DRAW)
    with pytest.raises(ValueError, match="run past"):
        glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, None)
    with pytest.raises(TypeError, match="NumPy array"):
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, [1, 2, 3], GL_STATIC_DRAW)
    with pytest.raises(ValueError, match="more than"):
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, 16, np.zeros(2, np.uint32), GL_STATIC_DRAW)


def test_buffer_calls_are_not_compiled_into_lists():
    glNewList(1, GL_COMPILE)
    glBindBuffer(GL_ARRAY_BUFFER, 9)
    glEndList()
    assert glGetIntegerv(GL_ARRAY_BUFFER_BINDING) == 9


# ---------------------------------------------------------------------------
# PyOpenGL's OpenGL.arrays.vbo.VBO (served by phong run as phong.gl._vbo).


def _draw_with_vbo_class(GL, vbo_mod):
    pos, nrm, col = _mesh(16, seed=11)
    rec, stride = _interleave(pos, nrm, col, 0)
    _lit(GL)
    buf = vbo_mod.VBO(rec)
    idx = vbo_mod.VBO(np.arange(len(pos), dtype=np.uint32)[::-1].copy(),
                      target="GL_ELEMENT_ARRAY_BUFFER")
    buf[:4] = rec[:4] * np.float32(1.0)        # a slice update before the first bind
    with buf:
        for cap in (GL.GL_VERTEX_ARRAY, GL.GL_NORMAL_ARRAY, GL.GL_COLOR_ARRAY):
            GL.glEnableClientState(cap)
        GL.glVertexPointer(3, GL.GL_FLOAT, stride, buf)
        GL.glNormalPointer(GL.GL_FLOAT, stride, buf + 12)
        GL.glColorPointer(4, GL.GL_FLOAT, stride, buf + 24)
        idx.bind()
        GL.glDrawElements(GL.GL_TRIANGLES, len(pos), GL.GL_UNSIGNED_INT, idx)
        idx.unbind()
    buf[0:3] = rec[3:6]                          # after upload: glBufferSubData at next bind
    buf.bind()
    GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3)
    buf.unbind()
    assert len(buf) == len(rec) and buf.size == rec.nbytes and buf.shape == rec.shape
    buf.delete()
    idx.delete()


def test_pyopengl_vbo_class_matches_mesa(both):
    from OpenGL.arrays import vbo as real_vbo

    from phong.gl import _vbo

    ctx = phong.gl.Context(W, W)
    _draw_with_vbo_class(phong.gl.GL, _vbo)
    ours = ctx.read_rgba()[::-1]
    _, theirs = both(lambda GL: _draw_with_vbo_class(GL, real_vbo) if GL is not phong.gl.GL
                     else None, W, W)
    assert (theirs[..., :3] != 0).any(-1).sum() > 300
    assert np.abs(ours.astype(int) - theirs.astype(int)).max() <= 1
    assert ((ours[..., :3] != 0).any(-1) == (theirs[..., :3] != 0).any(-1)).all()


def test_vbo_module_is_served_by_phong_run(tmp_path):
    from phong.gl._run import run_program

    prog = tmp_path / "v.py"
    prog.write_text(
        "import numpy as np\nfrom OpenGL.GL import *\nfrom OpenGL.arrays import vbo\n"
        "import OpenGL.arrays.vbo\n"
        "v = vbo.VBO(np.array([[-1, -1, 0], [1, -1, 0], [-1, 1, 0]], np.float32))\n"
        "glClear(GL_COLOR_BUFFER_BIT)\nglColor3f(1, 0, 0)\nv.bind()\n"
        "glEnableClientState(GL_VERTEX_ARRAY)\nglVertexPointerf(v)\n"
        "glDrawArrays(GL_TRIANGLES, 0, 3)\nv.unbind()\n")
    (img,) = run_program(prog)
    assert img[-1, 0].tolist() == [255, 0, 0, 255] and img[0, -1, :3].tolist() == [0, 0, 0]
