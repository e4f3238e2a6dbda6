"""The matrix stacks as Mesa keeps them: float32, built by its own matrix code (m_matrix.c).

phong's matrices are float64 (GL 2.1 §2.11.2's arithmetic); Mesa's differ from their
float32 rounding in the last bits (glRotatef's sinf / cosf and float products, the float32
products of every glMultMatrix / glTranslate). Points and lines need Mesa's own bits:
which of two coincident lines wins a depth tie depends on them (docs/GL-SEMANTICS.md §13).
This module mirrors each matrix command on ``ctx.stacks32`` (same modes, same depths):
:func:`top` is what Mesa's fixed-function vertex program transforms with.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

_F = np.float32


def new_stacks(modes) -> dict:
    return {m: [np.eye(4, dtype=_F)] for m in modes}


def _stack(ctx):
    stacks = getattr(ctx, "stacks32", None)
    if stacks is None:
        stacks = ctx.stacks32 = new_stacks(ctx.stacks)
    return stacks[ctx.matrix_mode]


def top(ctx, mode) -> np.ndarray:
    """The float32 top of ``mode``'s stack (4×4, math convention)."""
    stacks = getattr(ctx, "stacks32", None)
    if stacks is None:
        stacks = ctx.stacks32 = new_stacks(ctx.stacks)
    return stacks[mode][-1]


def top_stack(ctx, mode) -> list:
    """``mode``'s whole float32 stack (phong.gl._multitex swaps texture units' stacks)."""
    top(ctx, mode)
    return ctx.stacks32[mode]


def set_stack(ctx, mode, stack: list) -> None:
    top(ctx, mode)
    ctx.stacks32[mode] = stack


def mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a·b in float32 as m_matrix.c's matmul4: each entry a left-to-right sum of products."""
    a, b = a.astype(_F), b.astype(_F)
    out = a[:, 0:1] * b[0:1, :]
    for k in range(1, 4):
        out = out + a[:, k:k + 1] * b[k:k + 1, :]
    return out.astype(_F)


def _set(ctx, m) -> None:
    _stack(ctx)[-1] = m


def load(ctx, m) -> None:
    _set(ctx, np.asarray(m, np.float64).astype(_F))


def mult(ctx, m) -> None:
    s = _stack(ctx)
    s[-1] = mul(s[-1], np.asarray(m, np.float64).astype(_F))


def push(ctx) -> None:
    s = _stack(ctx)
    s.append(s[-1].copy())


def pop(ctx) -> None:
    s = _stack(ctx)
    if len(s) > 1:
        s.pop()


@njit(cache=True, nogil=True, error_model="numpy")
def _translate32(m, x, y, z, out):
    """float32 throughout (x, y, z float32 scalars): NumPy's column expression per row."""
    for r in range(4):
        out[r, 0], out[r, 1], out[r, 2] = m[r, 0], m[r, 1], m[r, 2]
        out[r, 3] = m[r, 0] * x + m[r, 1] * y + m[r, 2] * z + m[r, 3]


@njit(cache=True, nogil=True, error_model="numpy")
def _scale32(m, x, y, z, out):
    for r in range(4):
        out[r, 0], out[r, 1], out[r, 2], out[r, 3] = m[r, 0] * x, m[r, 1] * y, m[r, 2] * z, m[r, 3]


def translate(ctx, x, y, z) -> None:
    """_math_matrix_translate: column 3 += x·col0 + y·col1 + z·col2, left to right."""
    s = _stack(ctx)
    out = np.empty((4, 4), _F)
    _translate32(np.ascontiguousarray(s[-1], _F), _F(x), _F(y), _F(z), out)
    s[-1] = out


def scale(ctx, x, y, z) -> None:
    """_math_matrix_scale: columns 0, 1, 2 times x, y, z."""
    s = _stack(ctx)
    out = np.empty((4, 4), _F)
    _scale32(np.ascontiguousarray(s[-1], _F), _F(x), _F(y), _F(z), out)
    s[-1] = out


def _sin_cos(angle: float) -> tuple:
    """sinf / cosf of (float)(angle · π / 180.0) (the product in double), correctly
    rounded."""
    a = float(_F(float(angle) * math.pi / 180.0))
    return _F(math.sin(a)), _F(math.cos(a))


def rotate(ctx, angle, x, y, z) -> None:
    """_math_matrix_rotate: the axis-aligned cases written directly, else the general
    rotation from the float32 unit axis, then matrix_multf."""
    x, y, z = _F(x), _F(y), _F(z)
    s, c = _sin_cos(_F(angle))
    m = np.eye(4, dtype=_F)
    if x == 0 and y == 0 and z != 0:          # rotate about z
        m[0, 0] = m[1, 1] = c
        m[0, 1], m[1, 0] = (s, -s) if z < 0 else (-s, s)
    elif x == 0 and z == 0 and y != 0:        # about y
        m[0, 0] = m[2, 2] = c
        m[0, 2], m[2, 0] = (-s, s) if y < 0 else (s, -s)
    elif y == 0 and z == 0 and x != 0:        # about x
        m[1, 1] = m[2, 2] = c
        m[1, 2], m[2, 1] = (s, -s) if x < 0 else (-s, s)
    else:
        mag = _F(math.sqrt(float(x * x + y * y + z * z)))
        if mag <= _F(1.0e-4):
            return
        x, y, z = x / mag, y / mag, z / mag
        xx, yy, zz = x * x, y * y, z * z
        xy, yz, zx = x * y, y * z, z * x
        xs, ys, zs = x * s, y * s, z * s
        one_c = _F(1) - c
        m[0, 0], m[0, 1], m[0, 2] = one_c * xx + c, one_c * xy - zs, one_c * zx + ys
        m[1, 0], m[1, 1], m[1, 2] = one_c * xy + zs, one_c * yy + c, one_c * yz - xs
        m[2, 0], m[2, 1], m[2, 2] = one_c * zx - ys, one_c * yz + xs, one_c * zz + c
    mult(ctx, m)


def frustum(ctx, l, r, b, t, n, f) -> None:
    """_math_matrix_frustum with float32 arguments and arithmetic."""
    l, r, b, t, n, f = (_F(v) for v in (l, r, b, t, n, f))
    two = _F(2)
    m = np.zeros((4, 4), _F)
    m[0, 0] = (two * n) / (r - l)
    m[0, 2] = (r + l) / (r - l)
    m[1, 1] = (two * n) / (t - b)
    m[1, 2] = (t + b) / (t - b)
    m[2, 2] = -(f + n) / (f - n)
    m[2, 3] = -(two * f * n) / (f - n)
    m[3, 2] = _F(-1)
    mult(ctx, m)


def ortho(ctx, l, r, b, t, n, f) -> None:
    """_math_matrix_ortho with float32 arguments and arithmetic."""
    l, r, b, t, n, f = (_F(v) for v in (l, r, b, t, n, f))
    two = _F(2)
    m = np.eye(4, dtype=_F)
    m[0, 0] = two / (r - l)
    m[0, 3] = -(r + l) / (r - l)
    m[1, 1] = two / (t - b)
    m[1, 3] = -(t + b) / (t - b)
    m[2, 2] = -two / (f - n)
    m[2, 3] = -(f + n) / (f - n)
    mult(ctx, m)
