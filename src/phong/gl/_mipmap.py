"""libGLU 9.0.2's image resampling (mipmap.c), bit for bit.

Two box filters, both in float as libGLU computes them:

- ``scale_typed``: scale_internal_ubyte / _byte / _ushort / _short / _uint / _int /
  _float, the filter gluBuild*DMipmaps applies to the user's image when its size is not
  a power of two: boxes walked with an integer + fractional cursor (the fraction
  accumulated in float), the first / last rows and columns weighted, the interior summed,
  divided by convx·convy and truncated to the type;
- ``scale_ushort``: scale_internal, gluScaleImage's filter on the image converted to
  GLushort (fill_image), centred boxes, (Σ + 0.5) / area, converted back (empty_image).

Both are Numba kernels (a texel loop in Python would take seconds for a 512² image).
"""

from __future__ import annotations

import numpy as np
from numba import njit

_F = np.float32


@njit(cache=True)
def _scale_typed(data, comps, win, hin, wout, hout, ysize, group):  # pragma: no cover - jit
    """scale_internal_<type> (non-swapped): data is the image as float32 elements, rows
    ysize elements apart, texels group elements apart (libGLU's pointers in elements)."""
    one = np.float32(1.0)
    out = np.zeros(hout * wout * comps, np.float32)
    totals = np.zeros(4, np.float32)
    convy = np.float32(np.float32(hin) / np.float32(hout))
    convx = np.float32(np.float32(win) / np.float32(wout))
    convy_int = int(np.floor(convy))
    convy_float = np.float32(convy - np.float32(convy_int))
    convx_int = int(np.floor(convx))
    convx_float = np.float32(convx - np.float32(convx_int))
    area = np.float32(convx * convy)
    lowy_int = 0
    lowy_float = np.float32(0.0)
    highy_int = convy_int
    highy_float = convy_float
    for i in range(hout):
        if highy_int >= hin:
            highy_int = hin - 1
        lowx_int = 0
        lowx_float = np.float32(0.0)
        highx_int = convx_int
        highx_float = convx_float
        for j in range(wout):
            for k in range(4):
                totals[k] = np.float32(0.0)
            xindex = lowx_int * group
            if highy_int > lowy_int and highx_int > lowx_int:
                y_percent = np.float32(one - lowy_float)
                temp = xindex + lowy_int * ysize
                percent = np.float32(y_percent * np.float32(one - lowx_float))
                for k in range(comps):
                    totals[k] = np.float32(totals[k] + np.float32(data[temp + k] * percent))
                left = temp
                for _l in range(lowx_int + 1, highx_int):
                    temp += group
                    for k in range(comps):
                        totals[k] = np.float32(totals[k] + np.float32(data[temp + k] * y_percent))
                temp += group
                right = temp
                percent = np.float32(y_percent * highx_float)
                for k in range(comps):
                    totals[k] = np.float32(totals[k] + np.float32(data[temp + k] * percent))
                # the last row
                y_percent = highy_float
                percent = np.float32(y_percent * np.float32(one - lowx_float))
                temp = xindex + highy_int * ysize
                for k in range(comps):
                    totals[k] = np.float32(totals[k] + np.float32(data[temp + k] * percent))
                for _l in range(lowx_int + 1, highx_int):
                    temp += group
                    for k in range(comps):
                        totals[k] = np.float32(totals[k] + np.float32(data[temp + k] * y_percent))
                temp += group
                percent = np.float32(y_percent * highx_float)
                for k in range(comps):
                    totals[k] = np.float32(totals[k] + np.float32(data[temp + k] * percent))
                # the first and last columns: libGLU's left / right pointers advance by
                # one element per component and are not reset between rows
                for _m in range(lowy_int + 1, highy_int):
                    left += ysize
                    right += ysize
                    for k in range(comps):
                        a = np.float32(data[left] * np.float32(one - lowx_float))
                        b = np.float32(data[right] * highx_float)
                        totals[k] = np.float32(totals[k] + np.float32(a + b))
                        left += 1
                        right += 1
            elif highy_int > lowy_int:
                x_percent = np.float32(highx_float - lowx_float)
                percent = np.float32(np.float32(one - lowy_float) * x_percent)
                temp = xindex + lowy_int * ysize
                for k in range(comps):
                    totals[k] = np.float32(totals[k] + np.float32(data[temp + k] * percent))
                for _m in range(lowy_int + 1, highy_int):
                    temp += ysize
                    for k in range(comps):
                        totals[k] = np.float32(totals[k] + np.float32(data[temp + k] * x_percent))
                percent = np.float32(x_percent * highy_float)
                temp += ysize
                for k in range(comps):
                    totals[k] = np.float32(totals[k] + np.float32(data[temp + k] * percent))
            elif highx_int > lowx_int:
                y_percent = np.float32(highy_float - lowy_float)
                percent = np.float32(np.float32(one - lowx_float) * y_percent)
                temp = xindex + lowy_int * ysize
                for k in range(comps):
                    totals[k] = np.float32(totals[k] + np.float32(data[temp + k] * percent))
                for _l in range(lowx_int + 1, highx_int):
                    temp += group
                    for k in range(comps):
                        totals[k] = np.float32(totals[k] + np.float32(data[temp + k] * y_percent))
                temp += group
                percent = np.float32(y_percent * highx_float)
                for k in range(comps):
                    totals[k] = np.float32(totals[k] + np.float32(data[temp + k] * percent))
            else:
                percent = np.float32(np.float32(highy_float - lowy_float)
                                     * np.float32(highx_float - lowx_float))
                temp = xindex + lowy_int * ysize
                for k in range(comps):
                    totals[k] = np.float32(totals[k] + np.float32(data[temp + k] * percent))
            # the interior
            temp0 = xindex + group + (lowy_int + 1) * ysize
            for _m in range(lowy_int + 1, highy_int):
                temp = temp0
                for _l in range(lowx_int + 1, highx_int):
                    for k in range(comps):
                        totals[k] = np.float32(totals[k] + data[temp + k])
                    temp += group
                temp0 += ysize
            o = (j + i * wout) * comps
            for k in range(comps):
                out[o + k] = np.float32(totals[k] / area)
            lowx_int = highx_int
            lowx_float = highx_float
            highx_int += convx_int
            highx_float = np.float32(highx_float + convx_float)
            if highx_float > one:
                highx_float = np.float32(highx_float - one)
                highx_int += 1
        lowy_int = highy_int
        lowy_float = highy_float
        highy_int += convy_int
        highy_float = np.float32(highy_float + convy_float)
        if highy_float > one:
            highy_float = np.float32(highy_float - one)
            highy_int += 1
    return out


@njit(cache=True)
def _scale_ushort(data, comps, win, hin, wout, hout):  # pragma: no cover - jit
    """scale_internal: centred boxes over a tightly packed float32 image of GLushort
    values, wrapping indices modulo the size; (Σ + 0.5) / area in double."""
    out = np.zeros(hout * wout * comps, np.float64)
    totals = np.zeros(4, np.float32)
    convy = np.float32(np.float32(hin) / np.float32(hout))
    convx = np.float32(np.float32(win) / np.float32(wout))
    halfconvx = np.float32(convx / np.float32(2.0))
    halfconvy = np.float32(convy / np.float32(2.0))
    for i in range(hout):
        y = np.float32(convy * (i + 0.5))          # float · double, rounded to float
        if hin > hout:
            highy = np.float32(y + halfconvy)
            lowy = np.float32(y - halfconvy)
        else:
            highy = np.float32(y + 0.5)
            lowy = np.float32(y - 0.5)
        for j in range(wout):
            x = np.float32(convx * (j + 0.5))
            if win > wout:
                highx = np.float32(x + halfconvx)
                lowx = np.float32(x - halfconvx)
            else:
                highx = np.float32(x + 0.5)
                lowx = np.float32(x - 0.5)
            for k in range(4):
                totals[k] = np.float32(0.0)
            area = np.float32(0.0)
            y = lowy
            yint = int(np.floor(y))
            while y < highy:
                yindex = (yint + hin) % hin
                if highy < np.float32(yint + 1):
                    ypercent = np.float32(highy - y)
                else:
                    ypercent = np.float32(np.float32(yint + 1) - y)
                x = lowx
                xint = int(np.floor(x))
                while x < highx:
                    xindex = (xint + win) % win
                    if highx < np.float32(xint + 1):
                        xpercent = np.float32(highx - x)
                    else:
                        xpercent = np.float32(np.float32(xint + 1) - x)
                    percent = np.float32(xpercent * ypercent)
                    area = np.float32(area + percent)
                    t = (xindex + yindex * win) * comps
                    for k in range(comps):
                        totals[k] = np.float32(totals[k] + np.float32(data[t + k] * percent))
                    xint += 1
                    x = np.float32(xint)
                yint += 1
                y = np.float32(yint)
            o = (j + i * wout) * comps
            for k in range(comps):
                out[o + k] = (np.float64(totals[k]) + 0.5) / np.float64(area)   # double
    return out


def _to_type(values: np.ndarray, dtype: np.dtype) -> np.ndarray:
    """C's float → integer conversion as x86-64 does it: truncation toward zero, then the
    low bits (cvttss2si); GLuint clamped at UINT_MAX as scale_internal_uint does."""
    if dtype.kind == "f":
        return values.astype(dtype)
    if dtype == np.uint32:
        big = values >= _F(4294967295.0)
        return np.where(big, np.uint32(0xFFFFFFFF),
                        np.trunc(np.where(big, 0, values)).astype(np.int64).astype(np.uint32))
    return np.trunc(values).astype(np.int64).astype(dtype)


def scale_typed(img: np.ndarray, wout: int, hout: int) -> np.ndarray:
    """scale_internal_<type> of a (h, w, comps) image (tightly packed, as the level the
    user gave under GL_UNPACK_ALIGNMENT 1) to (hout, wout, comps) of the same type;
    an exact halving goes through halveImage_<type> (the caller's _halve)."""
    hin, win, comps = img.shape
    flat = img.reshape(-1).astype(np.float32)
    # libGLU may read one texel past a row (weight 0) and past the last row: zeros here
    flat = np.concatenate([flat, np.zeros(2 * (win + 1) * comps, np.float32)])
    vals = _scale_typed(flat, comps, win, hin, wout, hout, win * comps, comps)
    return _to_type(vals, img.dtype).reshape(hout, wout, comps)


def scale_ushort(img16: np.ndarray, wout: int, hout: int) -> np.ndarray:
    """scale_internal of a (h, w, comps) GLushort image: (hout, wout, comps) GLushort."""
    hin, win, comps = img16.shape
    vals = _scale_ushort(img16.reshape(-1).astype(np.float32), comps, win, hin, wout, hout)
    return np.trunc(vals).astype(np.int64).astype(np.uint16).reshape(hout, wout, comps)


# --- gluScaleImage: fill_image / scale_internal / empty_image --------------------------

_GROUP = {0x1900: 1, 0x1901: 1, 0x1902: 1, 0x1903: 1, 0x1904: 1, 0x1905: 1, 0x1906: 1,
          0x1909: 1, 0x190A: 2, 0x1907: 3, 0x80E0: 3, 0x1908: 4, 0x80E1: 4}
"""elements_per_group: COLOR_INDEX, STENCIL_INDEX, DEPTH_COMPONENT, RED, GREEN, BLUE,
ALPHA, LUMINANCE, LUMINANCE_ALPHA, RGB, BGR, RGBA, BGRA."""
INDEX_FORMATS = (0x1900, 0x1901)   # is_index: GL_COLOR_INDEX, GL_STENCIL_INDEX
BITMAP = 0x1A00


def fill_image(raw: np.ndarray, index: bool) -> np.ndarray:
    """fill_image's conversion of the user's elements to GLushort (mipmap.c): ubyte · 257,
    byte · 516, short · 2, uint >> 16, int >> 15, (GLushort)(65535 · float); index
    formats as they are. C's wrap-around on the narrowing kept."""
    kind, size = raw.dtype.kind, raw.dtype.itemsize
    if raw.dtype == np.float32:
        v = np.trunc(raw * _F(65535) if not index else raw)
        return v.astype(np.int64).astype(np.uint16)
    a = raw.astype(np.int64)
    if not index:
        if kind == "u" and size == 1:
            a = a * 257
        elif kind == "i" and size == 1:
            a = a * 516
        elif kind == "i" and size == 2:
            a = a * 2
        elif kind == "u" and size == 4:
            a = a >> 16
        elif kind == "i" and size == 4:
            a = a >> 15
    return a.astype(np.uint16)


def empty_image(img16: np.ndarray, dtype: np.dtype, index: bool) -> np.ndarray:
    """empty_image's conversion back: ubyte >> 8, byte >> 9, short >> 1, uint · 65537,
    int (uint · 65537) / 2, float / 65535.0f; index formats as they are."""
    dtype = np.dtype(dtype)
    a = img16.astype(np.int64)
    if dtype == np.float32:
        return (img16.astype(np.float32) / _F(65535.0)).astype(np.float32) if not index \
            else img16.astype(np.float32)
    if not index:
        kind, size = dtype.kind, dtype.itemsize
        if kind == "u" and size == 1:
            a = a >> 8
        elif kind == "i" and size == 1:
            a = a >> 9
        elif kind == "i" and size == 2:
            a = a >> 1
        elif kind == "u" and size == 4:
            a = (a * 65537) & 0xFFFFFFFF
        elif kind == "i" and size == 4:
            a = ((a * 65537) & 0xFFFFFFFF) // 2
    return a.astype(dtype)


def halve_ushort(img16: np.ndarray) -> np.ndarray:
    """halveImage (the GLushort one): (a + b + c + d + 2) / 4 over 2 × 2 blocks."""
    a = img16.astype(np.int64)
    q = a[0::2, 0::2] + a[0::2, 1::2] + a[1::2, 0::2] + a[1::2, 1::2]
    return ((q + 2) // 4).astype(np.uint16)


def scale_image16(img16: np.ndarray, wout: int, hout: int) -> np.ndarray:
    """scale_internal with its exact-halving shortcut (halveImage)."""
    hin, win = img16.shape[:2]
    if win == 2 * wout and hin == 2 * hout:
        return halve_ushort(img16)
    return scale_ushort(img16, wout, hout)


def pack_into(ctx, out, values: np.ndarray, pack: dict) -> None:
    """Write a (h, w, comps) image into the client's buffer under GL_PACK_ALIGNMENT /
    ROW_LENGTH / SKIP_ROWS / SKIP_PIXELS, as empty_image addresses it."""
    h, w, comps = values.shape
    size = values.dtype.itemsize
    group = size * comps
    row_len = pack["row_length"] or w
    rowsize = row_len * group
    if rowsize % pack["alignment"]:
        rowsize += pack["alignment"] - rowsize % pack["alignment"]
    dst = np.frombuffer(memoryview(out).cast("B"), np.uint8) if not isinstance(
        out, np.ndarray) else out.reshape(-1).view(np.uint8)
    src = np.ascontiguousarray(values).view(np.uint8).reshape(h, w * group)
    start = pack["skip_rows"] * rowsize + pack["skip_pixels"] * group
    need = start + (h - 1) * rowsize + w * group
    if dst.size < need:
        raise ValueError(f"gluScaleImage: dataOut holds {dst.size} bytes, {need} needed")
    for j in range(h):   # one row at a time (an image transfer, not a render path)
        dst[start + j * rowsize:start + j * rowsize + w * group] = src[j]


@njit(cache=True)
def _scale_3d(data, comps, win, hin, din, wout, hout, dout):  # pragma: no cover - jit
    """scaleInternal3D: centred boxes over a tightly packed GLushort volume (as float32
    values), each output (Σ + 0.5) / volume truncated; in float32 as libGLU computes it
    (C doubles where its literals are: the centres' (i + 0.5) and the final + 0.5), the
    box's integer cells wrapping around (an enlarged image's edge cells take the opposite
    edge, as libGLU's (x + n) % n)."""
    out = np.empty(dout * hout * wout * comps, np.uint16)
    convz, convy, convx = _F(din) / _F(dout), _F(hin) / _F(hout), _F(win) / _F(wout)
    hz, hy, hx = convz / _F(2), convy / _F(2), convx / _F(2)
    totals = np.zeros(4, np.float32)
    for d in range(dout):
        z = _F(np.float64(convz) * (d + 0.5))
        if din > dout:
            highz, lowz = z + hz, z - hz
        else:
            highz, lowz = _F(np.float64(z) + 0.5), _F(np.float64(z) - 0.5)
        for i in range(hout):
            y = _F(np.float64(convy) * (i + 0.5))
            if hin > hout:
                highy, lowy = y + hy, y - hy
            else:
                highy, lowy = _F(np.float64(y) + 0.5), _F(np.float64(y) - 0.5)
            for j in range(wout):
                x = _F(np.float64(convx) * (j + 0.5))
                if win > wout:
                    highx, lowx = x + hx, x - hx
                else:
                    highx, lowx = _F(np.float64(x) + 0.5), _F(np.float64(x) - 0.5)
                for k in range(4):
                    totals[k] = _F(0)
                volume = _F(0)
                z = lowz
                zint = np.int64(np.floor(np.float64(z)))
                while z < highz:
                    zi = (zint + din) % din
                    zp = highz - z if highz < _F(zint + 1) else _F(zint + 1) - z
                    y = lowy
                    yint = np.int64(np.floor(np.float64(y)))
                    while y < highy:
                        yi = (yint + hin) % hin
                        yp = highy - y if highy < _F(yint + 1) else _F(yint + 1) - y
                        x = lowx
                        xint = np.int64(np.floor(np.float64(x)))
                        while x < highx:
                            xi = (xint + win) % win
                            xp = highx - x if highx < _F(xint + 1) else _F(xint + 1) - x
                            percent = xp * yp * zp
                            volume += percent
                            base = (xi + yi * win + zi * win * hin) * comps
                            for k in range(comps):
                                totals[k] += data[base + k] * percent
                            xint += 1
                            x = _F(xint)
                        yint += 1
                        y = _F(yint)
                    zint += 1
                    z = _F(zint)
                base = (j + i * wout + d * wout * hout) * comps
                for k in range(comps):
                    out[base + k] = np.uint16(np.int64((np.float64(totals[k]) + 0.5)
                                                       / np.float64(volume)))
    return out


def scale_3d(vol16: np.ndarray, wout: int, hout: int, dout: int) -> np.ndarray:
    """scaleInternal3D of a (d, h, w, comps) GLushort volume: (dout, hout, wout, comps)."""
    din, hin, win, comps = vol16.shape
    flat = np.ascontiguousarray(vol16, np.float32).reshape(-1)
    return _scale_3d(flat, comps, win, hin, din, wout, hout, dout).reshape(dout, hout, wout,
                                                                          comps)
