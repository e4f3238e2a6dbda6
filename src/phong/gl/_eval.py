"""Evaluators (GL 2.1 §5.1): glMap1*/glMap2*, glMapGrid*, glEvalCoord*, glEvalPoint*,
glEvalMesh1/2, GL_AUTO_NORMAL, glGetMap*, submitted through the ordinary draw path.

A map is Bézier: p(u) = Σ B_i^n(t) R_i with t = (u − u1)/(u2 − u1) (and the tensor
product for 2-D maps); control points are stored as float32, as Mesa stores them. Every
map is evaluated in float as Mesa's math/m_eval.c does (docs/GL-SEMANTICS.md §28): Horner
for curves, surfaces and every attribute map; de Casteljau for a 2-D vertex map under
GL_AUTO_NORMAL (point and unscaled directions, VERTEX_4's w terms, CROSS3 +
NORMALIZE_3FV). Feedback coordinates, colours and texture coordinates equal Mesa's.
What an evaluation produces follows Mesa 22.3.6 (vbo_exec_eval.c), measured:

- the vertex comes from GL_MAP*_VERTEX_4 if enabled, else _VERTEX_3; with neither
  enabled glEvalCoord / glEvalMesh draw nothing;
- the normal is GL_AUTO_NORMAL's ∂p/∂u × ∂p/∂v if enabled (2-D maps only); else an
  enabled GL_MAP*_NORMAL; else the current normal; the colour an enabled
  GL_MAP*_COLOR_4, else the current colour; unit 0's texture coordinates the largest
  enabled GL_MAP*_TEXTURE_COORD_n (missing t, r 0, q 1), else the current ones;
  GL_MAP*_INDEX feeds nothing (Mesa evaluates no index map); the current values are
  not changed by an evaluation;
- glEvalMesh2(GL_FILL) draws, per grid row j, a GL_TRIANGLE_STRIP of (u_i, v_j),
  (u_i, v_j + Δv) for i = i1 … i2, with u and v stepped by float32 additions of
  Δu = (u2 − u1)/n from u1 + i1·Δu, as Mesa does; GL_LINE and GL_POINT give line
  strips and points.

The entry points are ``impl(ctx, ...)`` functions that :func:`install` registers in GL.py.
"""

from __future__ import annotations

import numpy as np

from phong.gl import _arrays
from phong.gl import _constants as C
from phong.gl import _convert as cv
from phong.gl._errors import GL_INVALID_ENUM, GL_INVALID_VALUE, Fail, enum_arg

MAX_EVAL_ORDER = 30   # Mesa 22.3.6
_F32 = np.float32

# target -> (components, default control point)
_KINDS = {"VERTEX_3": (3, (0, 0, 0)), "VERTEX_4": (4, (0, 0, 0, 1)), "INDEX": (1, (1,)),
          "COLOR_4": (4, (1, 1, 1, 1)), "NORMAL": (3, (0, 0, 1)),
          "TEXTURE_COORD_1": (1, (0,)), "TEXTURE_COORD_2": (2, (0, 0)),
          "TEXTURE_COORD_3": (3, (0, 0, 0)), "TEXTURE_COORD_4": (4, (0, 0, 0, 1))}
MAP1 = {getattr(C, "GL_MAP1_" + k): v for k, v in _KINDS.items()}
MAP2 = {getattr(C, "GL_MAP2_" + k): v for k, v in _KINDS.items()}


class Map:
    """One map's state: domain, orders, control points (uorder, vorder, k) float32."""

    __slots__ = ("domain", "order", "points")

    def __init__(self, domain, order, points) -> None:
        self.domain = tuple(float(_F32(d)) for d in domain)
        self.order = tuple(int(o) for o in order)
        self.points = np.asarray(points, dtype=_F32)


class EvalState:
    def __init__(self) -> None:
        self.maps1 = {t: Map((0, 1), (1,), np.array([d], _F32)) for t, (_, d) in MAP1.items()}
        self.maps2 = {t: Map((0, 1, 0, 1), (1, 1), np.array([[d]], _F32))
                      for t, (_, d) in MAP2.items()}
        self.grid1 = (1, _F32(0), _F32(1))
        self.grid2 = (1, _F32(0), _F32(1), 1, _F32(0), _F32(1))


def state(ctx) -> EvalState:
    st = getattr(ctx, "_eval_state", None)
    if st is None:
        st = ctx._eval_state = EvalState()
    return st


_enum = enum_arg  # phong.gl._errors


# ---------------------------------------------------------------------------
# Mesa's float arithmetic (math/m_eval.c), vectorized over the parameters.


def _param(u, lo: float, hi: float) -> np.ndarray:
    """(u − u1)·(1/(u2 − u1)) in float32, as Mesa computes t (map->du = 1/(u2 − u1))."""
    return (np.asarray(u, dtype=_F32) - _F32(lo)) * (_F32(1) / (_F32(hi) - _F32(lo)))


def _horner_curve(cp: np.ndarray, t: np.ndarray) -> np.ndarray:
    """_math_horner_bezier_curve in float32: cp (..., order, dim), t (n,) → (n, dim).

    c(t) = ((C(n,0)·s·b0 + C(n,1)·t·b1)·s + C(n,2)·t²·b2)·s + …, s = 1 − t, the
    binomial coefficients by bincoeff·= (n − i)·(1/i) (GL-SEMANTICS §28)."""
    order = cp.shape[-2]
    if order < 2:
        return np.broadcast_to(cp[..., 0, :], (t.size, cp.shape[-1])).copy()
    t = t[:, None]
    s = _F32(1) - t
    bincoeff = _F32(order - 1)
    out = s * cp[..., 0, :] + (bincoeff * t) * cp[..., 1, :]
    powert = t * t
    for i in range(2, order):
        bincoeff = _F32(bincoeff * _F32(order - i))
        bincoeff = _F32(bincoeff * (_F32(1) / _F32(i)))
        out = s * out + (bincoeff * powert) * cp[..., i, :]
        powert = powert * t
    return out


def _horner_surf(pts: np.ndarray, tu: np.ndarray, tv: np.ndarray) -> np.ndarray:
    """_math_horner_bezier_surf in float32 (pts (uorder, vorder, dim)): the curve
    control polygon in the lower order's direction first (v when the orders are equal;
    all of its curves in one pass, element for element the same operations)."""
    uo, vo, dim = pts.shape
    n = tu.size
    if vo > uo:
        if uo < 2:
            return _horner_curve(pts[0], tv)
        cp = _horner_curve(pts.reshape(uo, vo * dim), tu).reshape(n, vo, dim)
        return _horner_curve(cp, tv)
    if vo < 2:
        return _horner_curve(pts[:, 0], tu)
    cp = _horner_curve(pts.transpose(1, 0, 2).reshape(vo, uo * dim), tv).reshape(n, uo, dim)
    return _horner_curve(cp, tu)


def _de_casteljau_surf(pts: np.ndarray, u: np.ndarray, v: np.ndarray):
    """_math_de_casteljau_surf in float32 for both orders ≥ 2: (point, ∂u, ∂v
    directions), each (n, dim); the derivative directions are not scaled (Mesa's)."""
    uo, vo = pts.shape[:2]
    u, v = u[:, None, None, None], v[:, None, None, None]
    us, vs = _F32(1) - u, _F32(1) - v
    d = np.broadcast_to(pts, (u.shape[0],) + pts.shape)
    r, c = uo, vo
    for _ in range(min(uo, vo) - 2):   # the bilinear steps: rows by u, then columns by v
        a = us * d[:, :r - 1, :c] + u * d[:, 1:r, :c]
        d = vs * a[:, :, :-1] + v * a[:, :, 1:]
        r, c = r - 1, c - 1
    u, v, us, vs = u[:, 0, 0], v[:, 0, 0], us[:, 0, 0], vs[:, 0, 0]
    if uo == vo:   # 2×2 left: the last bilinear step
        d00, d01, d10, d11 = d[:, 0, 0], d[:, 0, 1], d[:, 1, 0], d[:, 1, 1]
        du = vs * (d10 - d00) + v * (d11 - d01)
        dv = us * (d01 - d00) + u * (d11 - d10)
        out = us * (vs * d00 + v * d01) + u * (vs * d10 + v * d11)
        return out, du, dv
    if vo < uo:   # two columns left: the v derivative and the point, then u steps
        e = d[:, :, 1] - d[:, :, 0]
        q = vs[:, None] * d[:, :, 0] + v[:, None] * d[:, :, 1]
        while q.shape[1] > 2:
            e = us[:, None] * e[:, :-1] + u[:, None] * e[:, 1:]
            q = us[:, None] * q[:, :-1] + u[:, None] * q[:, 1:]
        return us * q[:, 0] + u * q[:, 1], q[:, 1] - q[:, 0], us * e[:, 0] + u * e[:, 1]
    f = d[:, 1] - d[:, 0]    # two rows left: the u derivative and the point, then v steps
    q = us[:, None] * d[:, 0] + u[:, None] * d[:, 1]
    while q.shape[1] > 2:
        f = vs[:, None] * f[:, :-1] + v[:, None] * f[:, 1:]
        q = vs[:, None] * q[:, :-1] + v[:, None] * q[:, 1:]
    return vs * q[:, 0] + v * q[:, 1], vs * f[:, 0] + v * f[:, 1], q[:, 1] - q[:, 0]


def _normalize3(n: np.ndarray) -> np.ndarray:
    """Mesa's NORMALIZE_3FV in float: n·(1/sqrtf(n·n)) unless n·n is 0."""
    len2 = (n[:, 0] * n[:, 0] + n[:, 1] * n[:, 1]) + n[:, 2] * n[:, 2]
    ok = len2 != 0
    inv = _F32(1) / np.sqrt(np.where(ok, len2, _F32(1)))
    return np.where(ok[:, None], n * inv[:, None], n)


def _cross3(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Mesa's CROSS3 in float."""
    return np.stack([a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1],
                     a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
                     a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]], axis=1)


# ---------------------------------------------------------------------------
# Evaluation (vbo_exec_eval.c).


def _vertex_map(ctx, maps: dict, prefix: str):
    for name in ("VERTEX_4", "VERTEX_3"):
        t = getattr(C, f"GL_{prefix}_{name}")
        if ctx.caps.get(t):
            return t, maps[t]
    return None, None


_TEXTURE_MAPS = ("TEXTURE_COORD_4", "TEXTURE_COORD_3", "TEXTURE_COORD_2", "TEXTURE_COORD_1")


def evaluate(ctx, u, v=None):
    """(obj (n,4), normals (n,3), colours (n,4), texcoords (n,4) or None) at parameters
    u (and v), or None without an enabled vertex map; Mesa's float arithmetic."""
    st = state(ctx)
    two = v is not None
    maps, prefix = (st.maps2, "MAP2") if two else (st.maps1, "MAP1")
    target, vmap = _vertex_map(ctx, maps, prefix)
    if vmap is None:
        return None
    u = np.atleast_1d(np.asarray(u, dtype=_F32))
    n = u.size
    if two:
        v = np.atleast_1d(np.asarray(v, dtype=_F32))

    def value(m: Map) -> np.ndarray:
        tu = _param(u, m.domain[0], m.domain[1])
        if not two:
            return _horner_curve(m.points, tu)
        return _horner_surf(m.points, tu, _param(v, m.domain[2], m.domain[3]))

    k = MAP2[target][0] if two else MAP1[target][0]
    nt = getattr(C, f"GL_{prefix}_NORMAL")
    nrm = None
    if two and ctx.caps.get(C.GL_AUTO_NORMAL) and min(vmap.order) >= 2:
        # de Casteljau's point and directions; VERTEX_4: the projected point's times w²
        p, du, dv = _de_casteljau_surf(
            vmap.points, _param(u, vmap.domain[0], vmap.domain[1]),
            _param(v, vmap.domain[2], vmap.domain[3]))
        if k == 4:
            w = p[:, 3:4]
            du = du[:, :3] * w - du[:, 3:4] * p[:, :3]
            dv = dv[:, :3] * w - dv[:, 3:4] * p[:, :3]
        nrm = _normalize3(_cross3(du, dv))
    elif two and ctx.caps.get(C.GL_AUTO_NORMAL):   # an order-1 direction: ∂ = 0
        p = value(vmap)
        nrm = np.zeros((n, 3), _F32)
    else:
        p = value(vmap)
    if nrm is None:
        nrm = (value(maps[nt]) if ctx.caps.get(nt)
               else np.tile(np.array(ctx.current_normal), (n, 1)))
    obj = np.zeros((n, 4))
    obj[:, 3] = 1.0
    obj[:, :k] = p[:, :k]
    ct = getattr(C, f"GL_{prefix}_COLOR_4")
    col = value(maps[ct]) if ctx.caps.get(ct) else np.tile(np.array(ctx.current_color), (n, 1))
    tex = None
    for name in _TEXTURE_MAPS:   # unit 0's coordinates: the largest enabled map
        tt = getattr(C, f"GL_{prefix}_{name}")
        if ctx.caps.get(tt):
            tex = np.zeros((n, 4))
            tex[:, 3] = 1.0
            tex[:, :int(name[-1])] = value(maps[tt])
            break
    f32 = lambda a: a.astype(_F32).astype(np.float64)  # noqa: E731  (Mesa's float attributes)
    return f32(obj), f32(nrm), f32(col), tex


def _emit_one(ctx, vertex_fn, u, v=None) -> None:
    """One evaluated vertex between glBegin and glEnd; the current values left as they
    were (vbo_exec_EvalCoord* saves and restores the vertex attributes)."""
    g = evaluate(ctx, [u], None if v is None else [v])
    if g is None or ctx.begin_mode is None:
        return
    obj, nrm, col, tex = g
    vin = _arrays.state(ctx)
    saved = ctx.current_normal, ctx.current_color, vin.texcoord
    ctx.current_normal = tuple(float(x) for x in nrm[0])
    ctx.current_color = tuple(float(x) for x in col[0])
    if tex is not None:
        vin.texcoord = tex[0].astype(_F32)
    try:
        vertex_fn(ctx, *(float(x) for x in obj[0]))
    finally:
        ctx.current_normal, ctx.current_color, vin.texcoord = saved


def _steps(start, step, count: int) -> np.ndarray:
    """start, start + step, ... (count values) by float32 additions, as Mesa's loops."""
    a = np.empty(count, dtype=_F32)
    if count:
        a[0] = start
        a[1:] = step
    return np.add.accumulate(a, dtype=_F32)


# ---------------------------------------------------------------------------
# Entry points (impl(ctx, ...)).


def _points_full(name, pts, k, orders, strides) -> np.ndarray:
    """Control points (orders..., k) from a flat array with the C API's strides."""
    flat = cv.as_array(pts, np.float64)
    for s in strides:
        if s < k:
            raise Fail(GL_INVALID_VALUE)
    idx = np.zeros(orders, dtype=np.int64)
    for axis, (o, s) in enumerate(zip(orders, strides, strict=True)):
        shape = [1] * len(orders)
        shape[axis] = o
        idx = idx + (np.arange(o) * s).reshape(shape)
    idx = idx[..., None] + np.arange(k)
    if idx.size and idx.max() >= flat.size:
        raise ValueError(f"{name}: the control points need {int(idx.max()) + 1} values; "
                         f"got {flat.size}")
    return flat[idx]


def _map1(name):
    def impl(ctx, target, u1, u2, *rest):
        t = _enum(target, MAP1)
        k = MAP1[t][0]
        if len(rest) == 1:   # PyOpenGL's glMap1(target, u1, u2, points[order][k])
            a = np.asarray(rest[0], dtype=np.float64)
            a = a.reshape(a.shape[0], -1) if a.ndim != 1 else a.reshape(-1, k)
            order, stride = a.shape
            pts = _points_full(name, a.reshape(-1), k, (order,), (stride,))
        elif len(rest) == 3:  # the C API: (stride, order, points)
            stride, order, pts = int(rest[0]), int(rest[1]), rest[2]
            if not 1 <= order <= MAX_EVAL_ORDER:
                raise Fail(GL_INVALID_VALUE)
            pts = _points_full(name, pts, k, (order,), (stride,))
        else:
            raise TypeError(f"{name}(target, u1, u2, points) or (target, u1, u2, stride, "
                            f"order, points); got {3 + len(rest)} arguments")
        order = pts.shape[0]
        if float(u1) == float(u2) or not 1 <= order <= MAX_EVAL_ORDER:
            raise Fail(GL_INVALID_VALUE)
        state(ctx).maps1[t] = Map((u1, u2), (order,), pts)
    impl.__name__ = name
    impl.__doc__ = f"{name}: a 1-D Bézier map (PyOpenGL's short form or the C API's)."
    return impl


def _map2(name):
    def impl(ctx, target, u1, u2, *rest):
        t = _enum(target, MAP2)
        k = MAP2[t][0]
        if len(rest) == 3:   # PyOpenGL's glMap2(target, u1, u2, v1, v2, points[u][v][k])
            v1, v2 = rest[0], rest[1]
            a = np.asarray(rest[2], dtype=np.float64)
            if a.ndim != 3:
                raise ValueError(f"{name}: points must be a (uorder, vorder, k) array; "
                                 f"got shape {a.shape}")
            uorder, vorder, vstride = a.shape
            pts = _points_full(name, a.reshape(-1), k, (uorder, vorder),
                               (vstride * vorder, vstride))
        elif len(rest) == 7:  # (ustride, uorder, v1, v2, vstride, vorder, points)
            ustride, uorder, v1, v2, vstride, vorder, p = rest
            uorder, vorder = int(uorder), int(vorder)
            if not (1 <= uorder <= MAX_EVAL_ORDER and 1 <= vorder <= MAX_EVAL_ORDER):
                raise Fail(GL_INVALID_VALUE)
            pts = _points_full(name, p, k, (uorder, vorder), (int(ustride), int(vstride)))
        else:
            raise TypeError(f"{name}(target, u1, u2, v1, v2, points) or the C API's 10 "
                            f"arguments; got {3 + len(rest)}")
        uorder, vorder = pts.shape[:2]
        if float(u1) == float(u2) or float(v1) == float(v2) or not (
                1 <= uorder <= MAX_EVAL_ORDER and 1 <= vorder <= MAX_EVAL_ORDER):
            raise Fail(GL_INVALID_VALUE)
        state(ctx).maps2[t] = Map((u1, u2, v1, v2), (uorder, vorder), pts)
    impl.__name__ = name
    impl.__doc__ = f"{name}: a 2-D Bézier map (PyOpenGL's short form or the C API's)."
    return impl


def _grid1(name):
    def impl(ctx, un, u1, u2):
        if int(un) <= 0:
            raise Fail(GL_INVALID_VALUE)
        state(ctx).grid1 = (int(un), _F32(u1), _F32(u2))
    impl.__name__ = name
    return impl


def _grid2(name):
    def impl(ctx, un, u1, u2, vn, v1, v2):
        if int(un) <= 0 or int(vn) <= 0:
            raise Fail(GL_INVALID_VALUE)
        state(ctx).grid2 = (int(un), _F32(u1), _F32(u2), int(vn), _F32(v1), _F32(v2))
    impl.__name__ = name
    return impl


_QUERIES = (C.GL_COEFF, C.GL_ORDER, C.GL_DOMAIN)


def _get_map(name, kind):
    def impl(ctx, target, query, v=None):
        t = int(target) if isinstance(target, (int, np.integer)) else -1
        st = state(ctx)
        if t in MAP1:
            m = st.maps1[t]
        elif t in MAP2:
            m = st.maps2[t]
        else:
            raise Fail(GL_INVALID_ENUM)
        q = _enum(query, _QUERIES)
        vals = {C.GL_COEFF: m.points.reshape(-1), C.GL_ORDER: np.array(m.order, _F32),
                C.GL_DOMAIN: np.array(m.domain, _F32)}[q]
        out = cv.iround(vals) if kind == "i" else vals.astype(np.float32 if kind == "f"
                                                             else np.float64)
        if v is not None:   # PyOpenGL fills the array passed and returns None
            np.asarray(v).reshape(-1)[: out.size] = out
            return None
        return out
    impl.__name__ = name
    impl.__doc__ = (f"{name}(target, query, v): GL_COEFF, GL_ORDER or GL_DOMAIN into v "
                    "(PyOpenGL); without v, returned as an array.")
    return impl


def state_value(ctx, pname: int):
    """glGet* values of the evaluator state, or None."""
    st = state(ctx)
    if pname == C.GL_MAP1_GRID_DOMAIN:
        return np.array(st.grid1[1:], _F32), "float"
    if pname == C.GL_MAP1_GRID_SEGMENTS:
        return [st.grid1[0]], "int"
    if pname == C.GL_MAP2_GRID_DOMAIN:
        g = st.grid2
        return np.array([g[1], g[2], g[4], g[5]], _F32), "float"
    if pname == C.GL_MAP2_GRID_SEGMENTS:
        return [st.grid2[0], st.grid2[3]], "int"
    if pname == C.GL_MAX_EVAL_ORDER:
        return [MAX_EVAL_ORDER], "int"
    return None


def install(ns: dict) -> None:
    """Register the evaluator entry points in GL.py's namespace ``ns``."""
    command = ns["_command"]
    vertex_fn = ns["_vertex"]
    draw_gathered = ns["_draw_gathered"]

    def add(impl, begin_ok=False, compiled=True):
        ns[impl.__name__] = command(begin_ok=begin_ok, compiled=compiled)(impl)

    for t in ("f", "d"):
        add(_map1(f"glMap1{t}"))
        add(_map2(f"glMap2{t}"))
        add(_grid1(f"glMapGrid1{t}"))
        add(_grid2(f"glMapGrid2{t}"))
    for t in ("f", "d", "i"):
        add(_get_map(f"glGetMap{t}v", t), compiled=False)

    def coord(name, n, vector):
        def impl(ctx, *args):
            vals = cv.as_array(args[0], np.float64)[:n] if vector else args
            if len(vals) < n:
                raise ValueError(f"{name} needs {n} values; got {len(vals)}")
            _emit_one(ctx, vertex_fn, *(_F32(x) for x in vals[:n]))
        impl.__name__ = name
        impl.__doc__ = f"{name}: one evaluated vertex (the enabled {n}-D maps)."
        return impl

    for n in (1, 2):
        for t in ("f", "d"):
            for vec in ("", "v"):
                add(coord(f"glEvalCoord{n}{t}{vec}", n, vec == "v"), begin_ok=True)

    def glEvalPoint1(ctx, i):
        un, u1, u2 = state(ctx).grid1
        du = (u2 - u1) / _F32(un)
        _emit_one(ctx, vertex_fn, u1 + _F32(int(i)) * du)

    def glEvalPoint2(ctx, i, j):
        un, u1, u2, vn, v1, v2 = state(ctx).grid2
        du, dv = (u2 - u1) / _F32(un), (v2 - v1) / _F32(vn)
        _emit_one(ctx, vertex_fn, u1 + _F32(int(i)) * du, v1 + _F32(int(j)) * dv)

    add(glEvalPoint1, begin_ok=True)
    add(glEvalPoint2, begin_ok=True)

    def draw(ctx, mode, g):
        if g is not None and g[0].shape[0]:
            draw_gathered(ctx, mode, *g[:3], texcoords=g[3])

    def glEvalMesh1(ctx, mode, i1, i2):
        """GL_POINT or GL_LINE over the grid of glMapGrid1 (i from i1 to i2)."""
        mode = _enum(mode, (C.GL_POINT, C.GL_LINE))
        un, u1, u2 = state(ctx).grid1
        du = (u2 - u1) / _F32(un)
        i1, i2 = int(i1), int(i2)
        if i2 < i1:
            return
        u = _steps(u1 + _F32(i1) * du, du, i2 - i1 + 1)
        draw(ctx, C.GL_POINTS if mode == C.GL_POINT else C.GL_LINE_STRIP, evaluate(ctx, u))

    def glEvalMesh2(ctx, mode, i1, i2, j1, j2):
        """GL_FILL: a triangle strip per grid row, as Mesa draws it; GL_LINE, GL_POINT."""
        mode = _enum(mode, (C.GL_POINT, C.GL_LINE, C.GL_FILL))
        un, u1, u2, vn, v1, v2 = state(ctx).grid2
        du, dv = (u2 - u1) / _F32(un), (v2 - v1) / _F32(vn)
        i1, i2, j1, j2 = int(i1), int(i2), int(j1), int(j2)
        if _vertex_map(ctx, state(ctx).maps2, "MAP2")[1] is None:
            return
        us = _steps(u1 + _F32(i1) * du, du, max(i2 - i1 + 1, 0))
        vs = _steps(v1 + _F32(j1) * dv, dv, max(j2 - j1 + 1, 0))
        if mode == C.GL_FILL:
            if i2 < i1:
                return
            for v in vs[: max(j2 - j1, 0)]:
                top = v + dv
                uu = np.repeat(us, 2)
                vv = np.tile(np.array([v, top], _F32), us.size)
                draw(ctx, C.GL_TRIANGLE_STRIP, evaluate(ctx, uu, vv))
        elif mode == C.GL_LINE:
            for v in vs:
                draw(ctx, C.GL_LINE_STRIP, evaluate(ctx, us, np.full(us.size, v, _F32)))
            for u in us:
                draw(ctx, C.GL_LINE_STRIP, evaluate(ctx, np.full(vs.size, u, _F32), vs))
        else:
            uu, vv = np.meshgrid(us, vs)
            draw(ctx, C.GL_POINTS, evaluate(ctx, uu.reshape(-1), vv.reshape(-1)))

    add(glEvalMesh1)
    add(glEvalMesh2)
