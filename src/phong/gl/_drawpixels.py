"""glDrawPixels (GL 2.1 §3.6.4), glPixelZoom, glPixelTransfer scale / bias (§3.6.3).

At a valid raster position the client's pixels (glPixelStore unpack rules) become RGBA
(missing colour components 0, alpha 1, luminance to R = G = B), pass the pixel transfer
scale and bias (c·scale + bias, then clamped), and each becomes the fragments of its
zoomed rectangle: pixel (i, j) covers window (x + z_x·i, x + z_x·(i + 1)] ×
(y + z_y·j, ...] where (x, y) is the raster position rounded to integers (Mesa's lroundf),
a fragment at each pixel centre inside (the image's edges: [x, x + z_x·w)), with the raster position's z
(GL_DEPTH_COMPONENT: the pixels' depths and the raster colour). The fragments go through
the per-fragment operations as glBitmap's do (phong.gl._bitmaps.write_fragments).
Measured details: docs/GL-SEMANTICS.md §15.
"""

from __future__ import annotations

import numpy as np

from phong.gl import _bitmaps, _raster_pos, _texture
from phong.gl import _constants as C
from phong.gl._errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, Fail

_F32 = np.float32

#: glPixelTransfer's scale / bias parameters and their initial values (Table 6.17).
TRANSFER = {C.GL_RED_SCALE: 1.0, C.GL_GREEN_SCALE: 1.0, C.GL_BLUE_SCALE: 1.0,
            C.GL_ALPHA_SCALE: 1.0, C.GL_DEPTH_SCALE: 1.0, C.GL_RED_BIAS: 0.0,
            C.GL_GREEN_BIAS: 0.0, C.GL_BLUE_BIAS: 0.0, C.GL_ALPHA_BIAS: 0.0,
            C.GL_DEPTH_BIAS: 0.0}
_COLOR_FORMATS = {C.GL_RED: "R", C.GL_GREEN: "G", C.GL_BLUE: "B", C.GL_ALPHA: "A",
                  C.GL_RGB: "RGB", C.GL_RGBA: "RGBA", C.GL_BGR: "BGR", C.GL_BGRA: "BGRA",
                  C.GL_LUMINANCE: "L", C.GL_LUMINANCE_ALPHA: "LA"}
_TYPES = {C.GL_UNSIGNED_BYTE: np.uint8, C.GL_BYTE: np.int8, C.GL_UNSIGNED_SHORT: np.uint16,
          C.GL_SHORT: np.int16, C.GL_UNSIGNED_INT: np.uint32, C.GL_INT: np.int32,
          C.GL_FLOAT: np.float32}


def _state(ctx) -> dict:
    st = getattr(ctx, "pixel_transfer", None)
    if st is None:
        st = ctx.pixel_transfer = dict(TRANSFER)
    return st


def zoom(ctx) -> tuple[float, float]:
    return getattr(ctx, "pixel_zoom", (1.0, 1.0))


def glPixelZoom(ctx, xfactor, yfactor):
    ctx.pixel_zoom = (float(_F32(xfactor)), float(_F32(yfactor)))


def glPixelTransferf(ctx, pname, param):
    try:
        p = int(pname)
    except (TypeError, ValueError):
        raise Fail(GL_INVALID_ENUM) from None
    if p in (C.GL_MAP_COLOR, C.GL_MAP_STENCIL, C.GL_INDEX_SHIFT, C.GL_INDEX_OFFSET):
        if p != C.GL_MAP_COLOR and param:   # (GL_MAP_COLOR: phong.gl._pixelmap)
            from phong.gl import _missing

            _missing.warn_once(f"glPixelTransfer({p:#x})", "stencil maps and index shifts "
                               "are state only")
        ctx.misc[("pixeltransfer", p)] = param
        return
    if p not in TRANSFER:
        raise Fail(GL_INVALID_ENUM)
    ctx.pixel_transfer = {**_state(ctx), p: float(_F32(param))}


def glPixelTransferi(ctx, pname, param):
    glPixelTransferf(ctx, pname, param)


def _components(fmt: str, comp: np.ndarray) -> np.ndarray:
    """(h, w, n) client components in [0, 1] or as floats → (h, w, 4) RGBA (§3.6.4)."""
    h, w = comp.shape[:2]
    rgba = np.zeros((h, w, 4), dtype=np.float64)
    rgba[..., 3] = 1.0
    for k, ch in enumerate(fmt):
        if ch == "L":
            rgba[..., 0:3] = comp[..., k:k + 1]
        else:
            rgba[..., "RGBA".index(ch)] = comp[..., k]
    return rgba


def _transfer(ctx, rgba: np.ndarray) -> np.ndarray:
    st = _state(ctx)
    scale = np.array([st[C.GL_RED_SCALE], st[C.GL_GREEN_SCALE], st[C.GL_BLUE_SCALE],
                      st[C.GL_ALPHA_SCALE]], _F32)
    bias = np.array([st[C.GL_RED_BIAS], st[C.GL_GREEN_BIAS], st[C.GL_BLUE_BIAS],
                     st[C.GL_ALPHA_BIAS]], _F32)
    mapped = ctx.misc.get(("pixeltransfer", C.GL_MAP_COLOR))
    if np.array_equal(scale, np.ones(4, _F32)) and not bias.any() and not mapped:
        return rgba.astype(_F32)
    # in float32 on the CPU, then stored in 8 bits: rint(c·255) (measured); GL_MAP_COLOR's
    # lookups after scale and bias (phong.gl._pixelmap)
    if mapped:   # scale and bias in the fragment shader then (an fmuladd), the maps after
        from phong.gl import _missing, _multitex, _pixelmap

        if _multitex.enabled_units(ctx):
            _missing.warn_once("GL_MAP_COLOR with texturing", "Mesa's B/A map lookup "
                               "samples texture 0; phong samples the image")
        image = rgba.astype(_F32)
        c = _pixelmap.map_color(ctx, _fma(image, scale, bias), image)
        return c
    c = rgba.astype(_F32) * scale + bias
    c = np.clip(c, 0, 1)
    return np.rint(c * _F32(255)) / _F32(255)


def _coverage(n: int, origin: float, z: float, blit: bool = False
              ) -> tuple[np.ndarray, np.ndarray]:
    """The window columns (rows) the zoomed image covers — centres in [origin, origin +
    n·z) (either order for a negative zoom) — and the image column each takes: centre c
    takes ⌈(c − origin) / z⌉ − 1, a centre on a boundary going to the lower pixel (the
    higher for a negative zoom), as llvmpipe's nearest texel lookup does; ``blit``
    (glCopyPixels, a scaled blit in Mesa): ⌊(c − origin) / z⌋ (measured)."""
    a, b = sorted((float(origin), float(origin) + n * float(z)))
    win = np.arange(int(np.ceil(a - 0.5)), int(np.ceil(b - 0.5)), dtype=np.int64)
    s = (win.astype(np.float64) + 0.5 - float(origin)) / float(z)
    # (a negative zoom flips the lookup: there a boundary centre takes the higher pixel)
    src = np.clip((np.ceil(s) - 1 if z > 0 and not blit else np.floor(s)).astype(np.int64),
                  0, n - 1)
    return win, src


def _fma(a, b, c) -> np.ndarray:
    """a·b + c rounded once to float32 (LLVM's fmuladd on an FMA CPU; the float32 product
    is exact in float64)."""
    return (np.asarray(a, np.float64) * np.asarray(b, np.float64)
            + np.asarray(c, np.float64)).astype(_F32)


#: The view volume's x and y planes in the draw clipper's order (x ≤ w, x ≥ −w, y ≤ w,
#: y ≥ −w) as (x, y, w) coefficients; the quad's z is inside.
_PLANES = ((-1, 0, 1), (1, 0, 1), (0, -1, 1), (0, 1, 1))


def _plane_distance(v: tuple, p: tuple) -> np.float32:
    """The draw clipper's dot4(clip position, plane) in float32, left to right."""
    f = _F32
    return f(f(f(f(v[0] * f(p[0])) + f(v[1] * f(p[1]))) + f(0)) + f(v[2] * f(p[2])))


def _clip_vertex(t, out: tuple, inn: tuple, W: int, H: int) -> tuple:
    """draw_pipe_clip's interp(): every component out + t·(in − out) in float32, the window
    position (x/w)·scale + translate in plain float32 (C, no fmuladd)."""
    f = _F32

    def lerp(o, i):
        return f(o + f(t * f(i - o)))

    cx, cy, cw = lerp(out[0], inn[0]), lerp(out[1], inn[1]), lerp(out[2], inn[2])
    oow = f(f(1) / cw)
    hw, hh = f(W / 2), f(H / 2)
    return (cx, cy, cw, f(f(f(cx * oow) * hw) + hw), f(f(f(cy * oow) * f(-hh)) + hh),
            lerp(out[5], inn[5]), lerp(out[6], inn[6]))


def _clip_triangle(tri: tuple, W: int, H: int) -> list:
    """A triangle of (clip x, y, w, window x, y, s, t) vertices as llvmpipe's draw clipper
    (no guard band) cuts it: Sutherland–Hodgman over the planes some vertex is outside
    of, each new vertex interpolated from the edge's end nearer the plane, the polygon
    emitted as the fan (p[i−1], p[i], p[0]). docs/GL-SEMANTICS.md §24."""
    f = _F32
    planes = [p for p in _PLANES if any(_plane_distance(v, p) < 0 for v in tri)]
    if not planes:
        return [tri]
    poly = list(tri)
    for p in planes:
        if len(poly) < 3:
            return []
        out = []
        prev, d_prev = poly[0], _plane_distance(poly[0], p)
        for i in range(1, len(poly) + 1):
            v = poly[i % len(poly)]
            d = _plane_distance(v, p)
            if d_prev >= 0:
                out.append(prev)
            if (d_prev >= 0) != (d >= 0):
                denom = f(d - d_prev)
                going_out = d < 0
                if (-d < d_prev) if going_out else not (-d_prev < d):
                    out.append(_clip_vertex(f(d / denom), v, prev, W, H))
                else:
                    out.append(_clip_vertex(f(-d_prev / denom), prev, v, W, H))
            prev, d_prev = v, d
        poly = out
    return [(poly[i - 1], poly[i], poly[0]) for i in range(2, len(poly))]


def _shade_triangles(tris: list, X: np.ndarray, Y: np.ndarray, n_x: int, n_y: int
                     ) -> tuple[np.ndarray, np.ndarray]:
    """Source column and row (−1: not covered) of the window pixels (X, Y) under llvmpipe's
    triangles ``tris`` (given to lp_setup in this order): a clockwise triangle set up as
    (v1, v0, v2); coverage on the 1/256-snapped vertices with the bottom-left rule of
    glDrawPixels' rasterizer state (bottom_edge_rule: a centre on a left or bottom edge is
    in); plane coefficients a0, dadx, dady from v0 in plain float32 and per pixel
    s = fmuladd(dady, y, fmuladd(dadx, x, a0)); the texel ⌊s·n⌋ (NEAREST)."""
    f = _F32
    px, py = X.astype(f), Y.astype(f)
    qx, qy = X.astype(np.int64) * 256 + 128, Y.astype(np.int64) * 256 + 128
    ij = [np.full(X.shape, -1, np.int64), np.full(X.shape, -1, np.int64)]
    for v0, v1, v2 in tris:
        if (float(v0[3]) - float(v2[3])) * (float(v1[4]) - float(v2[4])) - \
                (float(v0[4]) - float(v2[4])) * (float(v1[3]) - float(v2[3])) > 0:
            v0, v1 = v1, v0
        q = [(int(np.rint(np.float64(v[3]) * 256)), int(np.rint(np.float64(v[4]) * 256)))
             for v in (v0, v1, v2)]
        area = (q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[1][1] - q[0][1]) * (q[2][0] - q[0][0])
        if area == 0:
            continue
        sg = 1 if area > 0 else -1
        sel = ij[0] < 0
        for a, b in ((0, 1), (1, 2), (2, 0)):
            (ax, ay), (bx, by) = q[a], q[b]
            e = ((bx - ax) * (qy - ay) - (by - ay) * (qx - ax)) * sg
            nx, ny = -(by - ay) * sg, (bx - ax) * sg   # the edge's inward normal
            sel &= (e >= 0) if (nx > 0 or (nx == 0 and ny < 0)) else (e > 0)
        if not sel.any():
            continue
        dx01, dy01 = f(v0[3] - v1[3]), f(v0[4] - v1[4])
        dx20, dy20 = f(v2[3] - v0[3]), f(v2[4] - v0[4])
        ooa = f(f(1) / f(f(dx01 * dy20) - f(dx20 * dy01)))
        dy20o, dy01o, dx20o, dx01o = f(dy20 * ooa), f(dy01 * ooa), f(dx20 * ooa), f(dx01 * ooa)
        x0c, y0c = f(v0[3] - f(0.5)), f(v0[4] - f(0.5))
        for k, (ax, n) in enumerate(((5, n_x), (6, n_y))):
            da01, da20 = f(v0[ax] - v1[ax]), f(v2[ax] - v0[ax])
            dadx = f(f(da01 * dy20o) - f(da20 * dy01o))
            dady = f(f(da20 * dx01o) - f(da01 * dx20o))
            a0 = f(v0[ax] - f(f(dadx * x0c) + f(dady * y0c)))
            a = _fma(dady, py[sel], _fma(dadx, px[sel], a0))
            ij[k][sel] = np.floor((a * f(n)).astype(f)).astype(np.int64)
    return ij[0], ij[1]


def _quad_pixels(W: int, H: int, x: int, y: int, zx: float, zy: float, n_x: int, n_y: int
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(X, Y, I, J): the window pixels a zoomed glDrawPixels image covers and the image
    pixel each takes, as llvmpipe draws it (Mesa's st_cb_drawpixels textured quad; GL
    2.1 §3.6.4 leaves the choice open): the quad spans x … x + n_x·z_x and, in y, from
    its top edge T = (int)(y + n_y·z_y) down by n_y·z_y (Mesa's y-flip of the window
    buffer); its corners go through clip space and the viewport in float32 (fmuladd);
    st_draw_quad's triangle fan reaches lp_setup as (m0, m1, m2), (m0, m2, m3), each
    cut by the draw clipper when a corner is outside the window (_clip_triangle), then
    set up and shaded as _shade_triangles. Measured: docs/GL-SEMANTICS.md §15, §24."""
    f = _F32
    T = int(f(f(y) + f(f(n_y) * f(zy))))   # C's (int): toward zero
    xs0, xs1 = f(x), f(f(x) + f(f(n_x) * f(zx)))
    ys0 = f(H - T)
    ys1 = f(ys0 + f(f(n_y) * f(zy)))

    def clip(v, size):
        return f(f(f(v / f(size)) * f(2)) - f(1))

    hw, hh = f(W / 2), f(H / 2)
    cx0, cx1, cy0, cy1 = clip(xs0, W), clip(xs1, W), clip(ys0, H), clip(ys1, H)
    X0, X1 = _fma(cx0, hw, hw), _fma(cx1, hw, hw)
    Y0, Y1 = _fma(cy0, -hh, hh), _fma(cy1, -hh, hh)
    # the pixels the quad can cover: its corners snapped to llvmpipe's 1/256 grid (lrintf)
    xa, xb = sorted(float(np.rint(np.float64(v) * 256)) / 256 for v in (X0, X1))
    ya, yb = sorted(float(np.rint(np.float64(v) * 256)) / 256 for v in (Y0, Y1))
    cols = np.arange(max(int(np.ceil(xa - 0.5)), 0), min(int(np.ceil(xb - 0.5)), W))
    rows = np.arange(max(int(np.floor(ya - 0.5)) + 1, 0), min(int(np.floor(yb - 0.5)) + 1, H))
    if cols.size == 0 or rows.size == 0:
        e = np.zeros(0, np.int64)
        return e, e, e, e
    X, Y = (a.ravel() for a in np.meshgrid(cols, rows))
    # st_draw_quad's corners m0 … m3 (clip x, y, w, window x, y, s, t): t = 1 at the top
    # edge T, 0 at the bottom
    one = f(1)
    m = [(cx0, cy1, one, X0, Y1, f(0), f(0)), (cx1, cy1, one, X1, Y1, f(1), f(0)),
         (cx1, cy0, one, X1, Y0, f(1), f(1)), (cx0, cy0, one, X0, Y0, f(0), f(1))]
    tris = _clip_triangle((m[0], m[1], m[2]), W, H) + _clip_triangle((m[0], m[2], m[3]), W, H)
    I, J = _shade_triangles(tris, X, Y, n_x, n_y)
    keep = I >= 0
    return X[keep], Y[keep], np.clip(I[keep], 0, n_x - 1), np.clip(J[keep], 0, n_y - 1)


def glDrawPixels(ctx, width, height, format, type, pixels):
    w, h = int(width), int(height)
    try:
        f, t = int(format), int(type)
    except (TypeError, ValueError):
        raise Fail(GL_INVALID_ENUM) from None
    if w < 0 or h < 0:
        raise Fail(GL_INVALID_VALUE)
    depth_fmt = f == C.GL_DEPTH_COMPONENT
    if t == C.GL_BITMAP:
        raise Fail(GL_INVALID_OPERATION if f in (C.GL_COLOR_INDEX, C.GL_STENCIL_INDEX)
                   else GL_INVALID_ENUM)
    if t not in _TYPES and t not in _texture._PACKED:
        raise Fail(GL_INVALID_ENUM)
    if f not in _COLOR_FORMATS and not depth_fmt and f not in (C.GL_COLOR_INDEX,
                                                                C.GL_STENCIL_INDEX):
        raise Fail(GL_INVALID_ENUM)
    if f == C.GL_STENCIL_INDEX and ctx.stencil is None:
        raise Fail(GL_INVALID_OPERATION)
    if t in _texture._PACKED:
        if f not in (C.GL_RGB, C.GL_RGBA, C.GL_BGRA) or (
                (_texture._PACKED[t] == 3) != (f == C.GL_RGB)):
            raise Fail(GL_INVALID_OPERATION)
    if f in (C.GL_COLOR_INDEX, C.GL_STENCIL_INDEX):
        raise NotImplementedError("glDrawPixels: GL_COLOR_INDEX / GL_STENCIL_INDEX are not "
                                  "drawn yet")
    rp = _raster_pos.get(ctx)
    if not rp.valid or w == 0 or h == 0:
        return
    _bitmaps.flush_cache(ctx)
    ncomp = 1 if depth_fmt else len(_COLOR_FORMATS[f].replace("BGR", "RGB"))
    if t in _texture._PACKED:   # as Mesa unpacks them to 8 bits (§18)
        comp = _texture.unpack_packed(ctx, pixels, w, h, t)
    else:
        comp = _components_of(ctx, pixels, w, h, ncomp, t)
    if f in (C.GL_BGR, C.GL_BGRA):
        comp = comp[..., [2, 1, 0, 3][:ncomp]]
    _draw(ctx, rp, comp, None if depth_fmt else _COLOR_FORMATS[f].replace("BGR", "RGB"))


def _components_of(ctx, pixels, w: int, h: int, ncomp: int, t: int) -> np.ndarray:
    """The client's components of a basic type as float64 (Mesa's unpack rules)."""
    raw = _texture.unpack_raw(ctx, pixels, w, h, ncomp, _TYPES[t])
    if raw.dtype.kind == "f":
        comp = raw.astype(np.float64)
    elif raw.dtype.kind == "i":   # max(c / (2^(b−1) − 1), −1), Mesa's signed rule (measured)
        comp = np.maximum(raw / float(np.iinfo(raw.dtype).max), -1.0)
    else:   # c · float32(1 / (2^b − 1)) in float32, as Mesa's unpack (measured)
        comp = (raw.astype(_F32) * (_F32(1) / _F32(np.iinfo(raw.dtype).max))).astype(np.float64)
    return comp


def _draw(ctx, rp, comp: np.ndarray, fmt: str | None, blit: bool = False) -> None:
    """The fragments of an image (h, w, n) of components (``fmt`` their letters; None:
    depth) at the raster position ``rp``."""
    h, w = comp.shape[:2]
    if ctx.render_mode != C.GL_RENDER:   # GL_SELECT: a hit at the raster z (§5.2)
        if ctx.render_mode == C.GL_SELECT:
            from phong.gl import _select

            _select.hit(ctx, rp.position[2])
        else:   # GL_FEEDBACK: a token and the raster position (§5.3)
            from phong.gl import _feedback

            _feedback.raster(ctx, C.GL_COPY_PIXEL_TOKEN if blit else C.GL_DRAW_PIXEL_TOKEN,
                             rp)
        return
    # Mesa's origin: the raster position rounded, lroundf (halves away from zero)
    x_r, y_r = (float(np.sign(v) * np.floor(abs(_F32(v)) + _F32(0.5)))
                for v in rp.position[:2])
    zx, zy = zoom(ctx)
    if blit or (zx, zy) == (1.0, 1.0):
        col_win, col_src = _coverage(w, x_r, zx, blit)
        row_win, row_src = _coverage(h, y_r, zy, blit)
        if col_src.size == 0 or row_src.size == 0:
            return
        X, Y = np.meshgrid(col_win, row_win)
        I, J = np.meshgrid(col_src, row_src)
    else:   # zoomed: llvmpipe's textured quad
        X, Y, I, J = _quad_pixels(ctx.width, ctx.height, int(x_r), int(y_r), zx, zy, w, h)
        if X.size == 0:
            return
    if fmt is None:
        st = _state(ctx)
        d = np.clip(comp[..., 0].astype(_F32) * _F32(st[C.GL_DEPTH_SCALE])
                    + _F32(st[C.GL_DEPTH_BIAS]), 0, 1)
        _bitmaps.write_fragments(ctx, X.ravel(), Y.ravel(), np.array(rp.color, _F32),
                                 d[J.ravel(), I.ravel()], kind=_bitmaps.DEPTH)
        return
    rgba = _components(fmt, comp)
    rgba = np.clip(_transfer(ctx, rgba), 0, 1)
    _bitmaps.write_fragments(ctx, X.ravel(), Y.ravel(), rgba[J.ravel(), I.ravel()],
                             _bitmaps.bitmap_z(rp.position[2]),
                             kind=_bitmaps.COPY if blit else _bitmaps.PIXELS)


def glCopyPixels(ctx, x, y, width, height, type):
    """Copy a window rectangle to the raster position (GL 2.1 §4.3.3): as glDrawPixels of
    the pixels read (colour as stored in 8 bits, or depth), the source clipped to the
    window (the destination moved with it, as Mesa does)."""
    x, y, w, h = int(x), int(y), int(width), int(height)
    try:
        t = int(type)
    except (TypeError, ValueError):
        raise Fail(GL_INVALID_ENUM) from None
    if t not in (C.GL_COLOR, C.GL_DEPTH, C.GL_STENCIL):
        raise Fail(GL_INVALID_ENUM)
    if w < 0 or h < 0:
        raise Fail(GL_INVALID_VALUE)
    if t == C.GL_STENCIL:
        if ctx.stencil is None:
            raise Fail(GL_INVALID_OPERATION)
        raise NotImplementedError("glCopyPixels(GL_STENCIL) is not drawn yet")
    rp = _raster_pos.get(ctx)
    if not rp.valid:
        return
    _bitmaps.flush_cache(ctx)
    ctx.flush()
    x0, y0 = max(x, 0), max(y, 0)
    x1, y1 = min(x + w, ctx.width), min(y + h, ctx.height)
    if x1 <= x0 or y1 <= y0:
        return
    zx, zy = zoom(ctx)
    pos = rp.position
    rp = rp._replace(position=(pos[0] + (x0 - x) * zx, pos[1] + (y0 - y) * zy, *pos[2:]))
    if t == C.GL_DEPTH:
        _draw(ctx, rp, ctx.depth[y0:y1, x0:x1, None].astype(np.float64), None, True)
        return
    img = ctx.color.reshape(ctx.height, ctx.width, 4)[y0:y1, x0:x1]
    rgba8 = np.rint(np.clip(np.nan_to_num(img, nan=0.0), 0, 1) * _F32(255))
    _draw(ctx, rp, (rgba8.astype(_F32) * (_F32(1) / _F32(255))).astype(np.float64), "RGBA",
          True)


COMMANDS = (glPixelZoom, glPixelTransferf, glPixelTransferi, glDrawPixels, glCopyPixels)


def install(ns: dict) -> None:
    """Wrap the entry points with GL.py's ``_command`` and add them to ``ns``."""
    command = ns["_command"]
    for impl in COMMANDS:
        ns[impl.__name__] = command()(impl)


def state_value(ctx, pname: int):
    """(values, kind) for glPixelZoom / glPixelTransfer queries, or None."""
    if pname == C.GL_ZOOM_X:
        return [zoom(ctx)[0]], "float"
    if pname == C.GL_ZOOM_Y:
        return [zoom(ctx)[1]], "float"
    if pname in TRANSFER:
        return [_state(ctx)[pname]], "float"
    return None
