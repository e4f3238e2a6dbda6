"""The current raster position (GL 2.1 §2.13): glRasterPos*, glWindowPos*, its queries.

glRasterPos treats its coordinates as a vertex: transformed by the modelview and
projection, lit (or given the current colour), its texture coordinates through the
texture matrix; a position outside the view volume or a user clip plane makes the
raster position invalid (§2.13, a point clipped). Valid, it keeps the window position
(x_w, y_w, z_w), the clip w, the eye distance, the colours and texture coordinates.
glWindowPos sets window x, y directly, z = n + z·(f − n) with z clamped to [0, 1], w = 1,
the current colours unlit, and is always valid. The measured details (precision, the
distance, the colour of an invalid position) are in docs/GL-SEMANTICS.md §15.

State: one immutable :class:`RasterPos` on the Context (``ctx.raster_pos``), so that
glPushAttrib(GL_CURRENT_BIT) saves it as it is.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from phong.gl import _arrays, _clipplanes
from phong.gl import _constants as C
from phong.gl import _convert as cv
from phong.pipeline import vertex
from phong.pipeline.light import shade

_F32 = np.float32


class RasterPos(NamedTuple):
    position: tuple[float, float, float, float]   # x_w, y_w, z_w, w_c
    distance: float
    color: tuple[float, float, float, float]
    secondary: tuple[float, float, float, float]
    texcoord: tuple[float, float, float, float]
    valid: bool
    index: float = 1.0


INITIAL = RasterPos((0.0, 0.0, 0.0, 1.0), 0.0, (1.0, 1.0, 1.0, 1.0), (0.0, 0.0, 0.0, 1.0),
                    (0.0, 0.0, 0.0, 1.0), True)


def get(ctx) -> RasterPos:
    rp = getattr(ctx, "raster_pos", None)
    if rp is None:
        rp = ctx.raster_pos = INITIAL
    return rp


def _tuple4(a) -> tuple[float, float, float, float]:
    return tuple(float(x) for x in np.asarray(a, dtype=_F32)[:4])


def _colors(ctx, eye: np.ndarray, normal) -> tuple[tuple, tuple]:
    """Primary and secondary colour of the raster position: lit as a vertex when lighting
    is on (front face, clamped), else the current colours clamped (§2.13)."""
    if not ctx.caps[C.GL_LIGHTING]:
        sec = _arrays.state(ctx).secondary
        return (_tuple4(np.clip(ctx.current_color, 0.0, 1.0)),
                _tuple4(np.clip(sec, 0.0, 1.0)))
    colors = np.array([ctx.current_color], dtype=np.float64)
    front, back = ctx._vertex_materials(1, colors, (), None)
    front, back = ctx._mesa_shininess(front, back, ())
    model = ctx.light_model()
    n = ctx._eye_normals(np.array([normal], dtype=np.float64))
    f = shade(vertex.eye_points(eye), n, ctx.enabled_lights(), front, model)
    pri = np.where(np.isnan(f.primary), 1.0, f.primary)[0]
    sec = (np.zeros(4) if not model.separate_specular
           else np.where(np.isnan(f.secondary), 1.0, f.secondary)[0])
    if not model.separate_specular:
        sec = np.array([0.0, 0.0, 0.0, 1.0])   # Mesa's secondary when not separate
    return _tuple4(np.clip(pri, 0.0, 1.0)), _tuple4(np.clip(sec, 0.0, 1.0))


def _texcoord(ctx) -> tuple:
    tc = _arrays.state(ctx).texcoord.astype(np.float64)
    m = ctx.stacks[C.GL_TEXTURE][-1]
    return _tuple4(m @ tc)


def _transform(m: np.ndarray, v: np.ndarray) -> np.ndarray:
    """m·v in float32 column by column (a multiply, then three multiply-adds), as Mesa's
    fixed-function vertex program transforms a vertex (measured: docs/GL-SEMANTICS.md §15)."""
    m, v = m.astype(_F32), v.astype(_F32)
    r = m[:, 0] * v[0]
    for k in (1, 2, 3):
        r = m[:, k] * v[k] + r
    return r


def raster_pos(ctx, x: float, y: float, z: float, w: float) -> None:
    """glRasterPos4: the vertex's window position, or an invalid raster position."""
    obj = np.array([[x, y, z, w]], dtype=np.float64)
    # float32, the modelview then the projection, as Mesa's vertex program (measured)
    eye = _transform(ctx.modelview, obj[0])[None]
    clip = _transform(ctx.projection, eye[0])[None]
    c = clip[0]
    planes = _clipplanes.clip_space(ctx)
    inside = bool(np.all(np.abs(c[:3]) <= c[3])) and not bool(
        np.any(_clipplanes.outside(clip, planes)))
    old = get(ctx)
    if not inside:
        ctx.raster_pos = old._replace(valid=False)
        return
    vx, vy, vw, vh = ctx.viewport
    n, f = ctx.depth_range
    cf = c.astype(_F32)
    inv_w = _F32(1) / cf[3]
    ndc = cf[:3] * inv_w
    sx, sy, sz = _F32(vw) * _F32(0.5), _F32(vh) * _F32(0.5), _F32((f - n) * 0.5)
    xw = ndc[0] * sx + (_F32(vx) + sx)
    yw = ndc[1] * sy + (_F32(vy) + sy)
    zw = ndc[2] * sz + _F32((f + n) * 0.5)
    e = eye[0].astype(_F32)
    if ctx.caps[C.GL_FOG] and ctx.fog_coord_src == C.GL_FOG_COORD:
        dist = abs(float(_F32(_arrays.state(ctx).fog_coord)))
    else:
        dist = float(np.sqrt(np.sum(e[:3] * e[:3], dtype=_F32), dtype=_F32))
    pri, sec = _colors(ctx, eye.astype(np.float64), ctx.current_normal)
    ctx.raster_pos = RasterPos((float(xw), float(yw), float(zw), float(cf[3])), dist, pri,
                               sec, _texcoord(ctx), True)
    if ctx.render_mode == C.GL_SELECT:   # a valid raster position is a hit (§5.2)
        from phong.gl import _select

        _select.hit(ctx, zw)


def window_pos(ctx, x: float, y: float, z: float) -> None:
    """glWindowPos3 (GL 2.1 §2.13): window coordinates as given, always valid."""
    n, f = ctx.depth_range
    zc = min(max(float(z), 0.0), 1.0)
    zw = _F32(n) + _F32(zc) * (_F32(f) - _F32(n))
    if ctx.caps[C.GL_FOG] and ctx.fog_coord_src == C.GL_FOG_COORD:
        dist = float(_F32(_arrays.state(ctx).fog_coord))
    else:
        dist = 0.0
    sec = _arrays.state(ctx).secondary
    ctx.raster_pos = RasterPos((float(_F32(x)), float(_F32(y)), float(zw), 1.0), dist,
                               _tuple4(np.clip(ctx.current_color, 0.0, 1.0)),
                               _tuple4(np.clip(sec, 0.0, 1.0)), _texcoord(ctx), True)


def advance(ctx, dx: float, dy: float) -> None:
    """glBitmap's move of a valid raster position by (xmove, ymove) (§3.7)."""
    rp = get(ctx)
    if rp.valid:
        x, y, z, w = rp.position
        ctx.raster_pos = rp._replace(position=(float(_F32(x) + _F32(dx)),
                                               float(_F32(y) + _F32(dy)), z, w))


# ---------------------------------------------------------------------------
# The entry points: glRasterPos{234}{sifd}[v], glWindowPos{23}{sifd}[v].

_CONV = {"d": float, "f": lambda v: float(_F32(v)), "i": int, "s": int}


def _make(name: str, n: int, conv, vector: bool, window: bool):
    fill = (0.0, 1.0)

    def call(ctx, vals):
        vals = [conv(v) for v in vals]
        if window:
            window_pos(ctx, *(vals + [0.0] * (3 - n)))
        else:
            raster_pos(ctx, *(vals + list(fill[n - 2:]) if n < 4 else vals))

    if vector:
        def impl(ctx, v):
            a = cv.as_array(v, np.float64).reshape(-1)
            if a.size < n:
                raise ValueError(f"{name} needs {n} values; got {a.size}")
            call(ctx, list(a[:n]))
    else:
        def impl(ctx, *args):
            if len(args) != n:
                raise TypeError(f"{name}() takes {n} arguments ({len(args)} given)")
            cv.numbers(args)
            call(ctx, list(args))
    impl.__name__ = name
    return impl


COMMANDS = tuple(
    _make(f"gl{kind}{n}{t}{'v' if vec else ''}", n, conv, vec, kind == "WindowPos")
    for kind, ns in (("RasterPos", (2, 3, 4)), ("WindowPos", (2, 3)))
    for n in ns for t, conv in _CONV.items() for vec in (False, True))


def install(ns: dict) -> None:
    """Wrap the entry points with GL.py's ``_command`` and add them to ``ns``."""
    command = ns["_command"]
    for impl in COMMANDS:
        ns[impl.__name__] = command()(impl)

    def glRasterPos(*args):
        """PyOpenGL's dispatcher on the number of values, as doubles."""
        if len(args) == 1:
            args = tuple(cv.as_array(args[0], np.float64))
        return ns[f"glRasterPos{len(args)}d"](*args)

    def glWindowPos(*args):
        if len(args) == 1:
            args = tuple(cv.as_array(args[0], np.float64))
        return ns[f"glWindowPos{len(args)}d"](*args)

    ns["glRasterPos"], ns["glWindowPos"] = glRasterPos, glWindowPos


def state_value(ctx, pname: int):
    """(values, kind) for the raster position queries (GL 2.1 Table 6.9), or None."""
    rp = get(ctx)
    table = {
        C.GL_CURRENT_RASTER_POSITION: lambda: (np.array(rp.position, dtype=_F32), "float"),
        C.GL_CURRENT_RASTER_DISTANCE: lambda: (np.array([rp.distance], dtype=_F32), "float"),
        C.GL_CURRENT_RASTER_COLOR: lambda: (np.array(rp.color, dtype=_F32), "color"),
        C.GL_CURRENT_RASTER_SECONDARY_COLOR: lambda: (np.array(rp.secondary, dtype=_F32),
                                                      "color"),
        C.GL_CURRENT_RASTER_TEXTURE_COORDS: lambda: (np.array(rp.texcoord, dtype=_F32),
                                                     "float"),
        C.GL_CURRENT_RASTER_POSITION_VALID: lambda: ([rp.valid], "bool"),
        C.GL_CURRENT_RASTER_INDEX: lambda: ([rp.index], "float"),
    }
    getter = table.get(pname)
    return None if getter is None else getter()
