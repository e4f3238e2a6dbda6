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


def _quad_pixels(W: int, H: int, x: int, y: int, zx: float, zy: float, n_x: int, n_y: int
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(X, Y, I, J): the window pixels a zoomed glDrawPixels image covers and the image
    pixel each takes, as llvmpipe draws it (Mesa's st_cb_drawpixels textured quad; GL
    2.1 §3.6.4 leaves the choice open): the quad spans x … x + n_x·z_x and, in y, from
    its top edge T = (int)(y + n_y·z_y) down by n_y·z_y (Mesa's y-flip of the window
    buffer); its corners go through clip space and the viewport in float32 (fmuladd),
    llvmpipe's triangle setup (a0, dadx, dady from the first vertex, plain float32) and
    per-pixel interpolation a0 + dadx·x + dady·y (two fmuladds); the texel is
    ⌊s·n⌋ (NEAREST). Covered: centres in [x_0, x_1) × (y_0, y_1] of the corners snapped
    to 1/256. Measured; not exact on every boundary centre, nor for a quad the window
    clips (llvmpipe's clipper makes other vertices): docs/GL-SEMANTICS.md §15."""
    f = _F32
    T = int(f(f(y) + f(f(n_y) * f(zy))))   # C's (int): toward zero
    xs0, xs1 = f(x), f(f(x) + f(f(n_x) * f(zx)))
    ys0 = f(H - T)
    ys1 = f(ys0 + f(f(n_y) * f(zy)))

    def clip(v, size):
        return f(f(f(v / f(size)) * f(2)) - f(1))

    hw, hh = f(W / 2), f(H / 2)
    X0, X1 = _fma(clip(xs0, W), hw, hw), _fma(clip(xs1, W), hw, hw)
    Y0, Y1 = _fma(clip(ys0, H), -hh, hh), _fma(clip(ys1, H), -hh, hh)
    # coverage on the corners snapped to llvmpipe's 1/256 subpixel grid (lrintf)
    xa, xb = sorted(float(np.rint(np.float64(v) * 256)) / 256 for v in (X0, X1))
    ya, yb = sorted(float(np.rint(np.float64(v) * 256)) / 256 for v in (Y0, Y1))
    cols = np.arange(max(int(np.ceil(xa - 0.5)), 0), min(int(np.ceil(xb - 0.5)), W))
    rows = np.arange(max(int(np.floor(ya - 0.5)) + 1, 0), min(int(np.floor(yb - 0.5)) + 1, H))
    if cols.size == 0 or rows.size == 0:
        e = np.zeros(0, np.int64)
        return e, e, e, e
    X, Y = (a.ravel() for a in np.meshgrid(cols, rows))
    # corners (x, y, s, t): t = 1 at the top edge (T), 0 at the bottom
    V = [(X0, Y0, f(0), f(1)), (X1, Y0, f(1), f(1)), (X1, Y1, f(1), f(0)), (X0, Y1, f(0), f(0))]
    px, py = X.astype(f), Y.astype(f)
    cx, cy = X + 0.5, Y + 0.5
    out = [np.zeros(X.shape, np.int64), np.zeros(X.shape, np.int64)]
    first = None
    for k, tri in enumerate(((1, 3, 0), (2, 3, 1))):
        v0, v1, v2 = (V[i] for i in tri)
        if k == 0:   # the first triangle's pixels: centre inside, edges included
            p = [(float(v[0]), float(v[1])) for v in (v0, v1, v2)]
            sg = np.sign((p[1][0] - p[0][0]) * (p[2][1] - p[0][1])
                         - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]))
            first = np.ones(X.shape, bool)
            for a, b in ((0, 1), (1, 2), (2, 0)):
                e = ((p[b][0] - p[a][0]) * (cy - p[a][1]) - (p[b][1] - p[a][1]) * (cx - p[a][0]))
                first &= e * sg >= 0
        if (float(v0[0]) - float(v2[0])) * (float(v1[1]) - float(v2[1])) - \
                (float(v0[1]) - float(v2[1])) * (float(v1[0]) - float(v2[0])) > 0:
            v0, v1 = v1, v0   # llvmpipe's clockwise triangles: setup(v1, v0, v2)
        dx01, dy01 = f(v0[0] - v1[0]), f(v0[1] - v1[1])
        dx20, dy20 = f(v2[0] - v0[0]), f(v2[1] - v0[1])
        ooa = f(f(1) / f(f(dx01 * dy20) - f(dx20 * dy01)))
        dy20o, dy01o, dx20o, dx01o = f(dy20 * ooa), f(dy01 * ooa), f(dx20 * ooa), f(dx01 * ooa)
        x0c, y0c = f(v0[0] - f(0.5)), f(v0[1] - f(0.5))
        sel = first if k == 0 else ~first
        for ax, n in ((2, n_x), (3, n_y)):
            da01, da20 = f(v0[ax] - v1[ax]), f(v2[ax] - v0[ax])
            dadx = f(f(da01 * dy20o) - f(da20 * dy01o))
            dady = f(f(da20 * dx01o) - f(da01 * dx20o))
            a0 = f(v0[ax] - f(f(dadx * x0c) + f(dady * y0c)))
            a = _fma(dady, py[sel], _fma(dadx, px[sel], a0))
            out[ax - 2][sel] = np.floor((a * f(n)).astype(f)).astype(np.int64)
    return X, Y, np.clip(out[0], 0, n_x - 1), np.clip(out[1], 0, n_y - 1)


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
