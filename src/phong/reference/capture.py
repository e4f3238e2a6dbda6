"""What a library really sends to GL, captured from Mesa with transform feedback.

Inside a :class:`phong.reference.mesa.MesaSession`, :func:`capture` binds a vertex
shader that passes every vertex's attributes through unchanged (object position
gl_Vertex, eye position gl_ModelViewMatrix · gl_Vertex, gl_Normal,
gl_MultiTexCoord0) into a transform feedback buffer, with rasterization
discarded, and runs a drawing function — real libGLU's quadrics, real freeglut's
shapes and stroke text. The result is every vertex of every point, line or
triangle GL assembled, in order, as float32 exactly as the library computed them
(GL 3.0 §2.15: strips, loops and fans come out as independent primitives).

:func:`primitives` turns a call stream of phong's own (``GLU.Recorder`` calls, or
begin / vertex calls recorded from phong.gl) into the same layout, so the two can
be compared bit for bit.
"""

from __future__ import annotations

import ctypes
from collections.abc import Callable, Iterable
from typing import Any

import numpy as np

__all__ = ["Captured", "capture", "primitives", "POINTS", "LINES", "TRIANGLES"]

POINTS, LINES, TRIANGLES = 0x0000, 0x0001, 0x0004
_PER = {POINTS: 1, LINES: 2, TRIANGLES: 3}
# each vertex: object position (4), eye position (4), normal (3), texcoord (4)
_FLOATS = 15

_VS = b"""#version 130
out vec4 c_obj;
out vec4 c_eye;
out vec3 c_nrm;
out vec4 c_tex;
void main() {
    c_obj = gl_Vertex;
    c_eye = gl_ModelViewMatrix * gl_Vertex;
    c_nrm = gl_Normal;
    c_tex = gl_MultiTexCoord0;
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
"""

_GL_MODE = {0: POINTS, 1: LINES, 2: LINES, 3: LINES, 4: TRIANGLES, 5: TRIANGLES,
            6: TRIANGLES, 7: TRIANGLES, 8: TRIANGLES, 9: TRIANGLES}


class Captured:
    """Vertices of the captured primitives: obj (V,4), eye (V,4), normal (V,3), tex (V,4)
    float32; ``per`` vertices make one primitive (1 point, 2 line, 3 triangle)."""

    def __init__(self, data: np.ndarray, per: int) -> None:
        self.data = np.ascontiguousarray(data, np.float32).reshape(-1, _FLOATS)
        self.per = per

    @property
    def obj(self) -> np.ndarray:
        return self.data[:, 0:4]

    @property
    def eye(self) -> np.ndarray:
        return self.data[:, 4:8]

    @property
    def normal(self) -> np.ndarray:
        return self.data[:, 8:11]

    @property
    def tex(self) -> np.ndarray:
        return self.data[:, 11:15]

    def __len__(self) -> int:
        return len(self.data) // self.per

    def __repr__(self) -> str:
        return f"<Captured {len(self)} primitives of {self.per} vertices>"


def _program(GL: Any) -> int:
    """The pass-through program (one per Mesa session: each is a new context)."""
    sh = GL.glCreateShader(GL.GL_VERTEX_SHADER)
    GL.glShaderSource(sh, _VS)
    GL.glCompileShader(sh)
    if not GL.glGetShaderiv(sh, GL.GL_COMPILE_STATUS):
        raise RuntimeError(f"capture shader: {GL.glGetShaderInfoLog(sh)!r}")
    prog = GL.glCreateProgram()
    GL.glAttachShader(prog, sh)
    names = (ctypes.c_char_p * 4)(b"c_obj", b"c_eye", b"c_nrm", b"c_tex")
    GL.glTransformFeedbackVaryings(prog, 4, ctypes.cast(names, ctypes.POINTER(
        ctypes.POINTER(ctypes.c_char))), GL.GL_INTERLEAVED_ATTRIBS)
    GL.glLinkProgram(prog)
    if not GL.glGetProgramiv(prog, GL.GL_LINK_STATUS):
        raise RuntimeError(f"capture program: {GL.glGetProgramInfoLog(prog)!r}")
    return prog


def capture(draw: Callable[[], Any], kind: int, max_vertices: int = 1 << 16) -> Captured:
    """Run ``draw()`` in the current Mesa context with transform feedback of ``kind``
    (POINTS, LINES or TRIANGLES) and return what it assembled. RuntimeError if the
    buffer overflows or GL reports an error (a draw of another kind is one)."""
    from OpenGL import GL

    from phong.reference.mesa import MesaSession

    per = _PER[kind]
    session = MesaSession.current
    prog = getattr(session, "_capture_program", None)
    if prog is None:
        prog = _program(GL)
        if session is not None:
            session._capture_program = prog  # freed with the session's context
    buf = GL.glGenBuffers(1)
    nbytes = max_vertices * _FLOATS * 4
    GL.glBindBuffer(GL.GL_TRANSFORM_FEEDBACK_BUFFER, buf)
    GL.glBufferData(GL.GL_TRANSFORM_FEEDBACK_BUFFER, nbytes, None, GL.GL_STATIC_READ)
    GL.glBindBufferBase(GL.GL_TRANSFORM_FEEDBACK_BUFFER, 0, buf)
    q_written, q_generated = GL.glGenQueries(2)
    GL.glUseProgram(prog)
    GL.glEnable(GL.GL_RASTERIZER_DISCARD)
    GL.glBeginQuery(GL.GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, q_written)
    GL.glBeginQuery(GL.GL_PRIMITIVES_GENERATED, q_generated)
    GL.glBeginTransformFeedback(kind)
    try:
        draw()
    finally:
        GL.glEndTransformFeedback()
        GL.glEndQuery(GL.GL_PRIMITIVES_GENERATED)
        GL.glEndQuery(GL.GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN)
        GL.glDisable(GL.GL_RASTERIZER_DISCARD)
        GL.glUseProgram(0)
    err = GL.glGetError()
    written = int(GL.glGetQueryObjectuiv(q_written, GL.GL_QUERY_RESULT))
    generated = int(GL.glGetQueryObjectuiv(q_generated, GL.GL_QUERY_RESULT))
    out = np.empty(written * per * _FLOATS, np.float32)
    if written:
        from OpenGL.raw.GL.VERSION.GL_1_5 import glGetBufferSubData  # no array coercion

        glGetBufferSubData(GL.GL_TRANSFORM_FEEDBACK_BUFFER, 0, out.nbytes,
                           ctypes.c_void_p(out.ctypes.data))
    GL.glBindBuffer(GL.GL_TRANSFORM_FEEDBACK_BUFFER, 0)
    GL.glDeleteBuffers(1, [buf])
    GL.glDeleteQueries(2, [q_written, q_generated])
    if session is None:
        GL.glDeleteProgram(prog)
    if err != GL.GL_NO_ERROR:
        raise RuntimeError(f"GL error {err:#x} during the captured drawing")
    if written != generated:
        raise RuntimeError(f"capture overflow: {generated} primitives, room for {written}; "
                           "raise max_vertices")
    return Captured(out, per)


def primitives(calls: Iterable[tuple], kind: int, normal=(0.0, 0.0, 1.0),
               tex=(0.0, 0.0, 0.0, 1.0), modelview: np.ndarray | None = None) -> Captured:
    """The Captured layout of a call stream: ("begin", mode), ("normal", x, y, z),
    ("tex", s, t), ("vertex", x, y[, z[, w]]), ("translate", x, y, z), ("end",); GL's
    current normal and texture coordinate start as given. Primitives are assembled as
    GL 2.1 §2.6.1 says, split into independent primitives in the order Mesa's transform
    feedback writes them (GL 3.0 §2.15; quads and polygons measured on Mesa 22.3)."""
    cur_n = np.asarray(normal, np.float32)
    cur_t = np.asarray(tex, np.float32)
    mv = np.eye(4, dtype=np.float32) if modelview is None else np.asarray(modelview, np.float32)
    rows: list[np.ndarray] = []
    verts: list[np.ndarray] = []
    mode = None
    for c in calls:
        op = c[0]
        if op == "begin":
            mode, verts = int(c[1]), []
        elif op == "normal":
            cur_n = np.asarray(c[1:4], np.float32)
        elif op == "tex":
            st = list(c[1:])
            cur_t = np.asarray(st + [0.0, 0.0, 1.0][len(st) - 1:], np.float32)
        elif op == "translate":
            t = np.eye(4, dtype=np.float32)
            t[:3, 3] = np.asarray(c[1:4], np.float32)
            mv = (mv @ t).astype(np.float32)
        elif op == "vertex":
            xyzw = list(c[1:])
            p = np.asarray(xyzw + [0.0, 1.0][len(xyzw) - 2:], np.float32)
            eye = (mv.astype(np.float64) @ p.astype(np.float64)).astype(np.float32)
            verts.append(np.concatenate([p, eye, cur_n, cur_t]))
        elif op == "end":
            if _GL_MODE[mode] == kind:
                rows.extend(_assemble(mode, verts))
            elif verts:
                raise ValueError(f"a primitive of mode {mode:#x} in a {kind:#x} capture")
            mode = None
    data = np.asarray(rows, np.float32).reshape(-1, _FLOATS)
    return Captured(data, _PER[kind])


def _assemble(mode: int, v: list[np.ndarray]) -> list[np.ndarray]:
    n = len(v)
    if mode == 0:  # GL_POINTS
        return v
    if mode == 1:  # GL_LINES
        return v[: n // 2 * 2]
    if mode in (2, 3):  # GL_LINE_LOOP, GL_LINE_STRIP
        if n < 2:
            return []
        out = [x for i in range(n - 1) for x in (v[i], v[i + 1])]
        if mode == 2:
            out += [v[-1], v[0]]
        return out
    if mode == 4:  # GL_TRIANGLES
        return v[: n // 3 * 3]
    if mode == 5:  # GL_TRIANGLE_STRIP: odd triangles swap their first two vertices
        return [x for i in range(n - 2)
                for x in ((v[i], v[i + 1], v[i + 2]) if i % 2 == 0
                          else (v[i + 1], v[i], v[i + 2]))]
    if mode == 6:  # GL_TRIANGLE_FAN
        return [x for i in range(1, n - 1) for x in (v[0], v[i], v[i + 1])]
    # Quads and polygons as Mesa 22.3 writes them to transform feedback (measured:
    # the last vertex of each triangle is the quad's / polygon's provoking vertex)
    if mode == 7:  # GL_QUADS: (a, b, d), (b, c, d)
        return [x for k in range(0, n // 4 * 4, 4)
                for x in (v[k], v[k + 1], v[k + 3], v[k + 1], v[k + 2], v[k + 3])]
    if mode == 8:  # GL_QUAD_STRIP, quad (a, b, d, c) of a..d = 2k..2k+3: (c, a, d), (a, b, d)
        return [x for k in range(0, (n // 2 - 1) * 2, 2)
                for x in (v[k + 2], v[k], v[k + 3], v[k], v[k + 1], v[k + 3])]
    if mode == 9:  # GL_POLYGON: (i, i + 1, 0)
        return [x for i in range(1, n - 1) for x in (v[i], v[i + 1], v[0])]
    raise ValueError(f"unknown primitive mode {mode:#x}")
