"""Selection (GL 2.1 §5.2): glRenderMode(GL_SELECT), glSelectBuffer, the name stack.

In GL_SELECT mode nothing is drawn: every primitive that survives culling and clipping
makes a hit, and its (clipped) vertices' window z widen the hit's [min, max]; each name
stack change (glInitNames, glPushName, glPopName, glLoadName) after a hit, and the
return to GL_RENDER, write a hit record: the name count, min z and max z as unsigned
integers, the names. As Mesa 22.3 (llvmpipe runs the draw module's select stage;
measured, docs/GL-SEMANTICS.md §15): vertices transformed in float32 (the modelview,
then the projection, as glRasterPos), window z = z_ndc·(f − n)/2 + (f + n)/2 in
float32, a depth value d stored as (GLuint)(float32(2^32)·d) — truncated, and 1.0
wraps to 0; the name stack holds 64 names; glRenderMode returns −1 (PyOpenGL raises
GL_STACK_OVERFLOW) when the records overflowed the buffer. A valid glRasterPos and a
glBitmap at a valid raster position are hits at the raster z.

glRenderMode(GL_FEEDBACK) and glPassThrough are phong.gl._feedback's.
"""

from __future__ import annotations

import numpy as np

from phong.gl import _clipplanes, _feedback
from phong.gl import _constants as C
from phong.gl._errors import (
    GL_INVALID_ENUM,
    GL_INVALID_OPERATION,
    GL_INVALID_VALUE,
    GL_STACK_OVERFLOW,
    GL_STACK_UNDERFLOW,
    Fail,
)

_F32 = np.float32
MAX_NAME_STACK_DEPTH = 64
_MODES = (C.GL_RENDER, C.GL_SELECT, C.GL_FEEDBACK)


class SelectRecord:
    """One hit record as PyOpenGL's GLSelectRecord gives it: near, far (the stored
    unsigned depths divided by 2^32 − 1) and the names."""

    __slots__ = ("near", "far", "names")
    DISTANCE_DIVISOR = float(2 ** 32 - 1)

    def __init__(self, near: int, far: int, names: list) -> None:
        self.near = int(near) / self.DISTANCE_DIVISOR
        self.far = int(far) / self.DISTANCE_DIVISOR
        self.names = names

    def __getitem__(self, key):
        if isinstance(key, int):
            return (self.near, self.far, self.names)[key]
        return getattr(self, key)

    def __len__(self) -> int:
        return 3

    def __iter__(self):
        return iter((self.near, self.far, self.names))

    def __repr__(self) -> str:
        return f"SelectRecord(near={self.near!r}, far={self.far!r}, names={self.names!r})"


class SelectState:
    def __init__(self) -> None:
        self.buffer = None            # the client's uint32 array (PyOpenGL's GLuintArray)
        self.size = 0
        self.count = 0                # words written (or that would have been)
        self.hits = 0
        self.names: list[int] = []
        self.hit = False
        self.zmin, self.zmax = 1.0, 0.0


def state(ctx) -> SelectState:
    st = getattr(ctx, "_select", None)
    if st is None:
        st = ctx._select = SelectState()
    return st


def mode(ctx) -> int:
    return getattr(ctx, "render_mode", C.GL_RENDER)


def _depth_word(d: float) -> int:
    """Mesa's (GLuint)((GLfloat)~0u · d): the float32 product truncated, 2^32 wrapping to 0."""
    v = int(_F32(4294967296.0) * _F32(d))
    return v & 0xFFFFFFFF


def _write(st: SelectState, value: int) -> None:
    if st.count < st.size:
        st.buffer[st.count] = value
    st.count += 1


def _write_hit(st: SelectState) -> None:
    _write(st, len(st.names))
    _write(st, _depth_word(st.zmin))
    _write(st, _depth_word(st.zmax))
    for n in st.names:
        _write(st, n)
    st.hits += 1
    st.hit = False
    st.zmin, st.zmax = 1.0, -1.0


def hit(ctx, z) -> None:
    """Primitives survived with window depths ``z`` (array or scalar, float32)."""
    st = state(ctx)
    z = np.asarray(z, dtype=_F32).reshape(-1)
    if z.size == 0:
        return
    st.hit = True
    st.zmin = min(st.zmin, float(z.min()))
    st.zmax = max(st.zmax, float(z.max()))


# ---------------------------------------------------------------------------
# Primitives in select mode.


def _transform(m: np.ndarray, v: np.ndarray) -> np.ndarray:
    """(N, 4) rows v through m in float32, column by column (Mesa's vertex program)."""
    m, v = m.astype(_F32), v.astype(_F32)
    r = v[:, 0:1] * m[:, 0][None]
    for k in (1, 2, 3):
        r = v[:, k:k + 1] * m[:, k][None] + r
    return r


def _window_z(ctx, clip: np.ndarray) -> np.ndarray:
    n, f = ctx.depth_range
    with np.errstate(divide="ignore", invalid="ignore"):
        z_ndc = clip[..., 2] * (_F32(1) / clip[..., 3])
    # one multiply-add (llvmpipe's viewport transform contracts to an FMA: measured)
    return (z_ndc.astype(np.float64) * float(_F32((f - n) * 0.5))
            + float(_F32((f + n) * 0.5))).astype(_F32)


def _window_xy(ctx, clip: np.ndarray) -> np.ndarray:
    vx, vy, vw, vh = ctx.viewport
    sx, sy = _F32(vw) * _F32(0.5), _F32(vh) * _F32(0.5)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = _F32(1) / clip[..., 3]
        return np.stack([clip[..., 0] * inv * sx + (_F32(vx) + sx),
                         clip[..., 1] * inv * sy + (_F32(vy) + sy)], -1)


def _planes(ctx) -> np.ndarray:
    """The view volume's six planes (x ≥ −w, x ≤ w, ...) and the enabled user planes in
    clip space, as rows p with p·v ≥ 0 inside."""
    rows = [(1, 0, 0, 1), (-1, 0, 0, 1), (0, 1, 0, 1), (0, -1, 0, 1), (0, 0, 1, 1), (0, 0, -1, 1)]
    planes = np.array(rows, dtype=_F32)
    user = _clipplanes.clip_space(ctx)
    if user is not None:
        planes = np.concatenate([planes, np.asarray(user, _F32).reshape(-1, 4)])
    return planes


def _clip_polygon(poly: np.ndarray, planes: np.ndarray) -> np.ndarray:
    """Sutherland–Hodgman in clip space (float32), one plane after the other."""
    for p in planes:
        if poly.shape[0] == 0:
            break
        d = poly @ p
        out = []
        k = poly.shape[0]
        for i in range(k):
            a, b = poly[i], poly[(i + 1) % k]
            da, db = d[i], d[(i + 1) % k]
            if da >= 0:
                out.append(a)
            if (da >= 0) != (db >= 0):
                t = _F32(da / (da - db))
                out.append((a + t * (b - a)).astype(_F32))
        poly = np.array(out, dtype=_F32).reshape(-1, 4)
    return poly


def _survivors(ctx, clip: np.ndarray, prims: np.ndarray) -> None:
    """Hits of primitives (P, k) of vertex indices: trivially inside ones by their
    vertices' z, partly outside ones clipped."""
    if prims.shape[0] == 0:
        return
    planes = _planes(ctx)
    d = clip @ planes.T                     # (V, planes)
    inside = d >= 0
    pin = inside[prims]                     # (P, k, planes)
    all_in = pin.all(axis=(1, 2))
    rejected = (~pin).all(axis=1).any(axis=1)
    zs = _window_z(ctx, clip)
    if all_in.any():
        hit(ctx, zs[prims[all_in]])
    for prim in prims[~all_in & ~rejected]:   # the few crossing a plane
        poly = _clip_polygon(clip[prim], planes)
        if poly.shape[0]:
            hit(ctx, _window_z(ctx, poly))


def _culled(ctx, clip: np.ndarray, tris: np.ndarray) -> np.ndarray:
    """(T,) bool: the triangle is culled (GL 2.1 §2.19.1, window-space area's sign)."""
    if not ctx.caps[C.GL_CULL_FACE] or tris.shape[0] == 0:
        return np.zeros(tris.shape[0], bool)
    xy = _window_xy(ctx, clip)
    a, b, c = xy[tris[:, 0]], xy[tris[:, 1]], xy[tris[:, 2]]
    area = (a[:, 0] - c[:, 0]) * (b[:, 1] - c[:, 1]) - (b[:, 0] - c[:, 0]) * (a[:, 1] - c[:, 1])
    front = (area > 0) if ctx.front_face == C.GL_CCW else (area < 0)
    m = ctx.cull_face_mode
    if m == C.GL_FRONT_AND_BACK:
        return np.ones(tris.shape[0], bool)
    return front if m == C.GL_FRONT else ~front


def submit(ctx, mode_: int, obj: np.ndarray, triangulate) -> None:
    """A primitive batch (object positions (N, 4)) in GL_SELECT / GL_FEEDBACK mode;
    ``triangulate(mode, n)``: the Context's split of polygons into triangles."""
    n = obj.shape[0]
    if n == 0:
        return
    clip = _transform(ctx.projection, _transform(ctx.modelview, np.asarray(obj, np.float64)))
    i64 = np.int64
    if mode_ == C.GL_POINTS:
        prims = np.arange(n, dtype=i64)[:, None]
    elif mode_ == C.GL_LINES:
        prims = np.arange(n // 2 * 2, dtype=i64).reshape(-1, 2)
    elif mode_ in (C.GL_LINE_STRIP, C.GL_LINE_LOOP):
        i = np.arange(max(n - 1, 0), dtype=i64)
        prims = np.stack([i, i + 1], 1)
        if mode_ == C.GL_LINE_LOOP and n > 1:
            prims = np.concatenate([prims, np.array([[n - 1, 0]], i64)])
    else:
        tris, _ = triangulate(mode_, n)
        prims = tris[~_culled(ctx, clip, tris)]
    _survivors(ctx, clip, prims)


# ---------------------------------------------------------------------------
# The entry points.


def glSelectBuffer(ctx, size, buffer=None):
    """PyOpenGL's form: the buffer (a new uint32 array of ``size`` when None) is returned
    and filled by glRenderMode(GL_RENDER)."""
    size = int(size)
    if size < 0:
        raise Fail(GL_INVALID_VALUE)
    if mode(ctx) == C.GL_SELECT:
        raise Fail(GL_INVALID_OPERATION)
    if buffer is None:
        buffer = np.zeros(size, dtype=np.uint32)
    st = state(ctx)
    st.buffer, st.size, st.count, st.hits = buffer, size, 0, 0
    return buffer


def glRenderMode(ctx, mode_):
    """Leave the current mode (GL_SELECT: write the pending hit; PyOpenGL returns the hit
    records, and raises GL_STACK_OVERFLOW when they overflowed the buffer) and enter
    ``mode_``."""
    try:
        new = int(mode_)
    except (TypeError, ValueError):
        raise Fail(GL_INVALID_ENUM) from None
    if new not in _MODES:
        raise Fail(GL_INVALID_ENUM)
    st = state(ctx)
    if new == C.GL_SELECT and st.size == 0:
        raise Fail(GL_INVALID_OPERATION)
    old = mode(ctx)
    if new == C.GL_FEEDBACK and old != C.GL_FEEDBACK:
        _feedback.enter(ctx)
    ctx.flush()
    result = 0
    records = None
    if old == C.GL_SELECT:
        if st.hit:
            _write_hit(st)
        result = -1 if st.count > st.size else st.hits
        if result >= 0:
            records = _records(st, result)
        st.count, st.hits, st.names = 0, 0, []
        st.hit = False
    if old == C.GL_FEEDBACK:
        result = _feedback.leave(ctx)
        if result >= 0:
            records = _feedback.records(ctx, result)
    if new == C.GL_SELECT:
        st.count, st.hits, st.names, st.hit = 0, 0, [], False
        st.zmin, st.zmax = 1.0, -1.0
    ctx.render_mode = new
    if old in (C.GL_SELECT, C.GL_FEEDBACK):
        if result < 0:
            from phong.gl._errors import GLError

            what = b"glSelectBuffer" if old == C.GL_SELECT else b"glFeedbackBuffer"
            raise GLError(GL_STACK_OVERFLOW,
                          description=what + b" too small to hold selection results")
        return records
    return result


def _records(st: SelectState, total: int) -> list[SelectRecord]:
    out, i, buf = [], 0, st.buffer
    for _ in range(total):
        if i + 2 >= len(buf):
            break
        count = int(buf[i])
        out.append(SelectRecord(buf[i + 1], buf[i + 2],
                                [np.uint32(v) for v in buf[i + 3:i + 3 + count]]))
        i += 3 + count
    return out


def glInitNames(ctx):
    if mode(ctx) != C.GL_SELECT:
        return
    st = state(ctx)
    if st.hit:
        _write_hit(st)
    st.names = []
    st.hit = False
    st.zmin, st.zmax = 1.0, 0.0


def glPushName(ctx, name):
    if mode(ctx) != C.GL_SELECT:
        return
    st = state(ctx)
    if st.hit:
        _write_hit(st)
    if len(st.names) >= MAX_NAME_STACK_DEPTH:
        raise Fail(GL_STACK_OVERFLOW)
    st.names.append(int(name) & 0xFFFFFFFF)


def glPopName(ctx):
    if mode(ctx) != C.GL_SELECT:
        return
    st = state(ctx)
    if st.hit:
        _write_hit(st)
    if not st.names:
        raise Fail(GL_STACK_UNDERFLOW)
    st.names.pop()


def glLoadName(ctx, name):
    if mode(ctx) != C.GL_SELECT:
        return
    st = state(ctx)
    if not st.names:
        raise Fail(GL_INVALID_OPERATION)
    if st.hit:
        _write_hit(st)
    st.names[-1] = int(name) & 0xFFFFFFFF


def glPassThrough(ctx, token):
    """Feedback only (GL 2.1 §5.3): a GL_PASS_THROUGH_TOKEN; ignored outside GL_FEEDBACK."""
    _feedback.pass_through(ctx, token)


COMMANDS = (glInitNames, glPushName, glPopName, glLoadName, glPassThrough)


def install(ns: dict) -> None:
    """Wrap the entry points with GL.py's ``_command`` and add them to ``ns``."""
    command = ns["_command"]
    for impl in COMMANDS:
        ns[impl.__name__] = command()(impl)
    ns["glSelectBuffer"] = command(compiled=False)(glSelectBuffer)
    ns["glRenderMode"] = command(compiled=False)(glRenderMode)
    ns["glFeedbackBuffer"] = command(compiled=False)(_feedback.glFeedbackBuffer)


def state_value(ctx, pname: int):
    """(values, kind) for the selection queries, or None."""
    st = state(ctx)
    table = {
        C.GL_RENDER_MODE: lambda: ([mode(ctx)], "enum"),
        C.GL_NAME_STACK_DEPTH: lambda: ([len(st.names)], "int"),
        C.GL_MAX_NAME_STACK_DEPTH: lambda: ([MAX_NAME_STACK_DEPTH], "int"),
        C.GL_SELECTION_BUFFER_SIZE: lambda: ([st.size], "int"),
    }
    getter = table.get(pname)
    return None if getter is None else getter()
