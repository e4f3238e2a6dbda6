"""Feedback (GL 2.1 §5.3): glFeedbackBuffer, glRenderMode(GL_FEEDBACK), glPassThrough.

In GL_FEEDBACK mode nothing is drawn: each primitive that survives culling and clipping
writes a token and its vertices — window x, y (z; w), the colour, the texture
coordinates, as the buffer's type asks (GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE,
GL_4D_COLOR_TEXTURE) — into the client's float buffer. As llvmpipe (Mesa 22.3's draw
module feeds st_cb_feedback; measured, docs/GL-SEMANTICS.md §17):

- polygons come out as the draw module's triangles (zero-area ones too, unless culling
  is on) (phong.gl._lines.pipeline_triangles:
  a quad (0, 1, 3), (1, 2, 3), a polygon (i+1, i+2, 0), ...), each a GL_POLYGON_TOKEN of
  3 vertices; a triangle the clipper cut comes out as its fan (p[i−1], p[i], p[0]);
- every line segment is a GL_LINE_TOKEN (Mesa writes no GL_LINE_RESET_TOKEN for lines);
  glPolygonMode GL_LINE / GL_POINT polygons come out as the unfilled stage draws them
  (edges 2→0, 0→1, 1→2 or vertices 0, 1, 2 of each triangle, under the edge flags; the
  first edge of each GL polygon a GL_LINE_RESET_TOKEN);
- the vertices are transformed and clipped as for drawing (float32 MVP, the draw
  clipper; its new vertices' colours and texture coordinates interpolated);
- glBitmap / glDrawPixels / glCopyPixels at a valid raster position write their token
  and the raster position; glPassThrough writes GL_PASS_THROUGH_TOKEN and its value;
- the colour is the lit (clamped) primary colour, the back one for back faces under
  two-sided lighting; the texture coordinates the vertex's after the texture matrix.

glRenderMode(GL_RENDER) returns what PyOpenGL returns: the records parsed
(``[(GL_POLYGON_TOKEN, Vertex, Vertex, Vertex), (GL_PASS_THROUGH_TOKEN, value), ...]``,
Vertex with ``vertex`` / ``color`` / ``texture`` views of the buffer), or raises
GL_STACK_OVERFLOW when the records overflowed the buffer (glRenderMode returned −1).
"""

from __future__ import annotations

import numpy as np

from phong.gl import _clipplanes, _lines
from phong.gl import _constants as C
from phong.gl._errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, Fail
from phong.pipeline import vertex
from phong.pipeline.raster import lines as raster_lines

_F32 = np.float32
#: type -> (position components, colour, texture)
TYPES = {C.GL_2D: (2, False, False), C.GL_3D: (3, False, False),
         C.GL_3D_COLOR: (3, True, False), C.GL_3D_COLOR_TEXTURE: (3, True, True),
         C.GL_4D_COLOR_TEXTURE: (4, True, True)}
_TRIANGLE_MODES = (C.GL_TRIANGLES, C.GL_TRIANGLE_STRIP, C.GL_TRIANGLE_FAN, C.GL_QUADS,
                   C.GL_QUAD_STRIP, C.GL_POLYGON)


class Vertex:
    """One vertex of a feedback record, as PyOpenGL's OpenGL.GL.feedback.Vertex."""

    __slots__ = ("vertex", "color", "texture")

    def __init__(self, vertex, color=None, texture=None) -> None:
        self.vertex, self.color, self.texture = vertex, color, texture

    def __repr__(self) -> str:
        return f"Vertex(vertex={self.vertex!r}, color={self.color!r}, texture={self.texture!r})"


class FeedbackState:
    def __init__(self) -> None:
        self.buffer = None
        self.size = 0
        self.type = C.GL_2D
        self.count = 0
        self.reset = False   # the next polygon-mode edge is a GL_LINE_RESET_TOKEN


def state(ctx) -> FeedbackState:
    st = getattr(ctx, "_feedback", None)
    if st is None:
        st = ctx._feedback = FeedbackState()
    return st


def _write(st: FeedbackState, values) -> None:
    """Mesa's FEEDBACK_TOKEN: store while there is room, count always."""
    values = np.asarray(values, _F32).reshape(-1)
    room = max(min(st.size - st.count, values.shape[0]), 0)
    if room:
        st.buffer[st.count:st.count + room] = values[:room]
    st.count += values.shape[0]


def _vertex_rows(st: FeedbackState, win: np.ndarray, color: np.ndarray, tex: np.ndarray):
    """(K, per-vertex floats) for window positions (K, 4: x, y, z, w), colours, texcoords."""
    npos, has_color, has_tex = TYPES[st.type]
    cols = [win[:, :npos]]
    if has_color:
        cols.append(color)
    if has_tex:
        cols.append(tex)
    return np.concatenate(cols, axis=1).astype(_F32)


# ---------------------------------------------------------------------------
# Primitives in feedback mode.


def _window(ctx, clip: np.ndarray, made: np.ndarray | None = None) -> np.ndarray:
    """(K, 4) window x, y, z and the clip w, as the draw module computes them."""
    xw, yw, zw, inv_w = raster_lines.window_positions(clip, ctx.viewport, ctx.depth_range,
                                                      clipper=made)
    with np.errstate(divide="ignore"):
        w = (_F32(1.0) / (_F32(1.0) / clip[:, 3].astype(_F32))).astype(_F32)
    return np.stack([xw, yw, zw.astype(_F32), w], 1).astype(_F32)


def _planes(ctx) -> tuple[np.ndarray, np.ndarray]:
    user = _clipplanes.clip_space(ctx)
    planes = _lines.VIEW_PLANES
    flags = np.zeros(6, bool)
    if user is not None:
        user = np.asarray(user, _F32).reshape(-1, 4)
        planes = np.concatenate([planes, user])
        flags = np.concatenate([flags, np.ones(user.shape[0], bool)])
    return planes, flags


def submit(ctx, mode: int, obj: np.ndarray, colors: tuple, tex: np.ndarray,
           edges: np.ndarray | None = None) -> None:
    """A primitive batch in GL_FEEDBACK mode: object positions (N, 4), (front, back)
    colours (N, 4) each (back None without two-sided lighting), texcoords (N, 4), edge
    flags (N,) (None: all set)."""
    st = state(ctx)
    n = obj.shape[0]
    if n == 0:
        return
    edges = np.ones(n, bool) if edges is None else np.asarray(edges, bool)
    front_c, back_c = colors
    clip = vertex.mesa_clip(obj, *ctx.mesa_matrices())
    planes, user = _planes(ctx)
    with np.errstate(invalid="ignore", over="ignore"):
        d = _clipplanes.plane_distances(clip.astype(_F32), planes)   # (N, P)
    inside = (d >= 0).all(axis=1)
    if mode == C.GL_POINTS:
        idx = np.flatnonzero(inside)
        rows = _vertex_rows(st, _window(ctx, clip[idx]), front_c[idx], tex[idx])
        for r in rows:
            _write(st, [C.GL_POINT_TOKEN, *r])
        return
    if mode in (C.GL_LINES, C.GL_LINE_STRIP, C.GL_LINE_LOOP):
        seg, _ = _lines.segments(mode, n)
        for a, b in seg:
            _line(ctx, st, clip, d, front_c, tex, int(a), int(b))
        return
    tris, bits = _lines.pipeline_triangles(mode, n)
    if tris.shape[0] == 0:
        return
    front, drawn, _ = _lines._facing(ctx, clip, tris, zero_area=True)  # det = 0: front
    if not ctx.caps[C.GL_CULL_FACE]:   # the draw module culls (zero areas too) only then
        drawn = np.isfinite(clip[tris]).all(axis=(1, 2))
    modes = _lines.drawn_modes(ctx)
    for k in np.flatnonzero(drawn):
        t = tris[k]
        col = front_c if back_c is None or front[k] else back_c
        pmode = modes[0] if front[k] else modes[1]
        whole = bool(inside[t].all())
        # the unfilled stage resets the line stipple at a GL polygon's first triangle, and
        # at every polygon the clipper emits (emit_poly flags its first fan triangle)
        if pmode != C.GL_FILL and (not whole or _starts_polygon(mode, int(k))):
            st.reset = True
        if whole:
            rows = _vertex_rows(st, _window(ctx, clip[t]), col[t], tex[t])
            if pmode == C.GL_FILL:
                _write(st, [C.GL_POLYGON_TOKEN, 3, *rows.reshape(-1)])
                continue
            on = [bool(bits[k] & (1 << e)) and bool(edges[t[e]]) for e in range(3)]
            if pmode == C.GL_LINE:   # edges 2→0, 0→1, 1→2 (draw's unfilled stage)
                for e in (2, 0, 1):
                    if on[e]:
                        _line_token(st, rows[[e, (e + 1) % 3]])
            else:
                for e in range(3):
                    if on[e]:
                        _write(st, [C.GL_POINT_TOKEN, *rows[e]])
            continue
        # colour and texcoords mixed as draw_pipe_clip mixes them (float32, plane by plane)
        attrs = np.concatenate([col, tex], axis=1).astype(_F32)
        pc, _, vf, ef, cnt, pa, made = _lines._clip_polygons(
            clip, t[None], bits[k:k + 1], edges, planes, user, attrs=attrs)
        m = int(cnt[0])
        if m < 3:
            continue
        win = _window(ctx, pc[0, :m].astype(np.float64), made[0, :m])
        rows = _vertex_rows(st, win, pa[0, :m, :4], pa[0, :m, 4:])
        if pmode == C.GL_FILL:
            for i in range(2, m):   # emit_poly's fan, the last vertex provoking
                _write(st, [C.GL_POLYGON_TOKEN, 3, *rows[[i - 1, i, 0]].reshape(-1)])
            continue
        on = vf[0, :m] & ef[0, :m]
        if pmode == C.GL_LINE:     # the fan's outline: edges 0→1, 1→2, ...
            for i in range(m):
                if on[i]:
                    _line_token(st, rows[[i, (i + 1) % m]])
        else:                      # its points: 1, 2, 0 or 1, 0, 2, 3, ...
            for i in ([1, 2, 0] if m == 3 else [1, 0, *range(2, m)]):
                if on[i]:
                    _write(st, [C.GL_POINT_TOKEN, *rows[i]])


def _starts_polygon(mode: int, k: int) -> bool:
    """Triangle k of a decomposed primitive starts a GL polygon (draw's reset-stipple flag):
    every triangle of triangles, strips and fans, the first of each quad, a polygon's first."""
    if mode in (C.GL_QUADS, C.GL_QUAD_STRIP):
        return k % 2 == 0
    if mode == C.GL_POLYGON:
        return k == 0
    return True


def _line_token(st: FeedbackState, rows: np.ndarray) -> None:
    """A polygon-mode edge: GL_LINE_RESET_TOKEN for the first after a stipple reset."""
    token = C.GL_LINE_RESET_TOKEN if st.reset else C.GL_LINE_TOKEN
    st.reset = False
    _write(st, [token, *rows.reshape(-1)])


def _line(ctx, st, clip, d, col, tex, a: int, b: int) -> None:
    """One segment clipped as the draw clipper's do_clip_line: t0, t1 per plane."""
    d0, d1 = d[a], d[b]
    if ((d0 < 0) & (d1 < 0)).any():
        return
    t0 = t1 = _F32(0.0)
    for p in range(d.shape[1]):
        if d1[p] < 0:
            t1 = max(t1, _F32(d1[p] / (d1[p] - d0[p])))
        if d0[p] < 0:
            t0 = max(t0, _F32(d0[p] / (d0[p] - d1[p])))
        if t0 + t1 >= 1.0:
            return
    # new ends: out + t·(in − out), attribute by attribute in float32 (draw's interp)
    ends = np.stack([clip[a], clip[b]]).astype(_F32)
    ecol = np.stack([col[a], col[b]]).astype(_F32)
    etex = np.stack([tex[a], tex[b]]).astype(_F32)
    for arr in (ends, ecol, etex):
        orig = arr.copy()
        for end, t in ((0, t0), (1, t1)):
            if t > 0:
                arr[end] = orig[end] + _F32(t) * (orig[1 - end] - orig[end])
    made = np.array([t0 > 0, t1 > 0])
    rows = _vertex_rows(st, _window(ctx, ends.astype(np.float64), made), ecol, etex)
    _write(st, [C.GL_LINE_TOKEN, *rows.reshape(-1)])


def raster(ctx, token: int, rp) -> None:
    """glBitmap / glDrawPixels / glCopyPixels at the valid raster position rp (§5.3)."""
    st = state(ctx)
    win = np.array([rp.position], _F32)
    rows = _vertex_rows(st, win, np.array([rp.color], _F32), np.array([rp.texcoord], _F32))
    _write(st, [token, *rows[0]])


# ---------------------------------------------------------------------------
# Entry points and glRenderMode's part.


def glFeedbackBuffer(ctx, size, type, buffer=None):
    """PyOpenGL's form: the buffer (a new float32 array of ``size`` when None) is returned
    and filled in GL_FEEDBACK mode."""
    size, type_ = int(size), int(type)
    if type_ not in TYPES:
        raise Fail(GL_INVALID_ENUM)
    if size < 0:
        raise Fail(GL_INVALID_VALUE)
    if ctx.render_mode == C.GL_FEEDBACK:
        raise Fail(GL_INVALID_OPERATION)
    if buffer is None:
        buffer = np.zeros(size, dtype=_F32)
    st = state(ctx)
    st.buffer, st.size, st.type, st.count = buffer, size, type_, 0
    return buffer


def enter(ctx) -> None:
    """glRenderMode(GL_FEEDBACK): GL_INVALID_OPERATION without a buffer."""
    st = state(ctx)
    if st.size <= 0 or st.buffer is None:
        raise Fail(GL_INVALID_OPERATION)
    st.count = 0


def leave(ctx) -> int:
    """Leaving GL_FEEDBACK: the number of values written, or −1 when they overflowed."""
    st = state(ctx)
    result = -1 if st.count > st.size else st.count
    st.count = 0
    return result


def records(ctx, count: int) -> list:
    """The parsed records of the first ``count`` values, as PyOpenGL's parseFeedback."""
    st = state(ctx)
    buf = st.buffer
    npos, has_color, has_tex = TYPES[st.type]
    per = npos + (4 if has_color else 0) + (4 if has_tex else 0)

    def vert(i: int) -> Vertex:
        c = buf[i + npos:i + npos + 4] if has_color else None
        t = buf[i + npos + 4:i + per] if has_tex else None
        return Vertex(buf[i:i + npos], c, t)

    out, i = [], 0
    tokens = {int(t): t for t in (C.GL_POINT_TOKEN, C.GL_BITMAP_TOKEN, C.GL_DRAW_PIXEL_TOKEN,
                                  C.GL_COPY_PIXEL_TOKEN, C.GL_LINE_TOKEN,
                                  C.GL_LINE_RESET_TOKEN, C.GL_POLYGON_TOKEN,
                                  C.GL_PASS_THROUGH_TOKEN)}
    while i < count:
        tok = tokens[int(buf[i])]
        i += 1
        if tok == C.GL_PASS_THROUGH_TOKEN:
            out.append((tok, buf[i]))
            i += 1
        elif tok == C.GL_POLYGON_TOKEN:
            k = int(buf[i])
            i += 1
            out.append((tok, *(vert(i + j * per) for j in range(k))))
            i += k * per
        elif tok in (C.GL_LINE_TOKEN, C.GL_LINE_RESET_TOKEN):
            out.append((tok, vert(i), vert(i + per)))
            i += 2 * per
        else:
            out.append((tok, vert(i)))
            i += per
    return out


def pass_through(ctx, token) -> None:
    if ctx.render_mode == C.GL_FEEDBACK:
        _write(state(ctx), [C.GL_PASS_THROUGH_TOKEN, _F32(token)])


def state_value(ctx, pname: int):
    """(values, kind) for the feedback queries, or None."""
    st = state(ctx)
    table = {
        C.GL_FEEDBACK_BUFFER_SIZE: lambda: ([st.size], "int"),
        C.GL_FEEDBACK_BUFFER_TYPE: lambda: ([st.type], "enum"),
    }
    getter = table.get(pname)
    return None if getter is None else getter()
