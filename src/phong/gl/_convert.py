"""Argument and result conversions, as GL and PyOpenGL do them.

GL 2.1 Table 2.9 maps an integer colour component c of b bits to float:
unsigned ``c / (2^b − 1)``, signed ``(2c + 1) / (2^b − 1)`` (so the largest
positive integer → 1.0, the most negative → −1.0; measured on Mesa 22.3.6).
Queries map back as Mesa does: colours ``(GLint)(2147483647.0 · f)``, other
floats rounded half away from zero or truncated (per query, measured).
"""

from __future__ import annotations

import ctypes
import numbers as _numbers

import numpy as np

from phong.gl import _constants as C

# GL type enum -> numpy dtype.
DTYPES = {
    C.GL_BYTE: np.int8, C.GL_UNSIGNED_BYTE: np.uint8, C.GL_SHORT: np.int16,
    C.GL_UNSIGNED_SHORT: np.uint16, C.GL_INT: np.int32, C.GL_UNSIGNED_INT: np.uint32,
    C.GL_FLOAT: np.float32, C.GL_DOUBLE: np.float64,
}


def signed_to_float(values, bits: int) -> np.ndarray:
    """(2c + 1) / (2^bits − 1), GL 2.1 Table 2.9, as Mesa computes it, in float32.

    Mesa's BYTE_TO_FLOAT / SHORT_TO_FLOAT / INT_TO_FLOAT: (2.0f·(float)c + 1.0f) ·
    (1.0f / (2^bits − 1)) — bit-identical to Mesa 22.3.6 on every GLbyte, every 7th
    GLshort and 4,000 random GLints (the float64 quotient differs in the last bit on
    about half the bytes and 2 % of the ints).
    """
    f = np.float32
    c = np.asarray(values, dtype=np.float64).astype(f)
    with np.errstate(over="ignore", invalid="ignore"):
        return ((f(2.0) * c + f(1.0)) * f(1.0 / float(2**bits - 1))).astype(np.float64)


def unsigned_to_float(values, bits: int) -> np.ndarray:
    return np.asarray(values, dtype=np.float64) / float(2**bits - 1)


def normalize_int_array(a: np.ndarray) -> np.ndarray:
    """An integer array of its own dtype as normalized floats; float arrays pass through."""
    kind = a.dtype.kind
    bits = a.dtype.itemsize * 8
    if kind == "i":
        return signed_to_float(a, bits)
    if kind == "u":
        return unsigned_to_float(a, bits)
    return a.astype(np.float64)


def number(value, position: int) -> float:
    """A scalar GLfloat / GLdouble argument; a non-number raises what ctypes raises for
    PyOpenGL (``ctypes.ArgumentError: argument N: TypeError: wrong type``) — a string
    such as 'Infinity' is not a number there."""
    if isinstance(value, _numbers.Real):
        return float(value)
    raise ctypes.ArgumentError(f"argument {position}: TypeError: wrong type")


def numbers(values: tuple) -> tuple:
    """Scalar arguments checked as :func:`number` does (positions counted from 1)."""
    for i, v in enumerate(values, 1):
        if not isinstance(v, _numbers.Real):
            raise ctypes.ArgumentError(f"argument {i}: TypeError: wrong type")
    return values


def integer(value, position: int) -> int:
    """A scalar GLint argument: ctypes takes integers only (a float is the same
    ``ctypes.ArgumentError`` as a string)."""
    if isinstance(value, _numbers.Integral):
        return int(value)
    raise ctypes.ArgumentError(f"argument {position}: TypeError: wrong type")


_PLAIN = frozenset((int, float))


def check_elements(params, integer: bool = False) -> None:
    """PyOpenGL converts sequence elements itself: a string element is a TypeError
    (``float('Infinity')`` would be infinity; PyOpenGL's converter refuses it), and so is a
    float element of a GLint array (``'float' object cannot be interpreted as an integer``)."""
    kinds = set(map(type, params))
    if kinds <= _PLAIN and not (integer and float in kinds):
        return   # Python ints and floats only (the usual tuple of values): nothing to refuse
    for x in params:
        if isinstance(x, (str, bytes)):
            raise TypeError(f"must be real number, not {type(x).__name__}")
        if integer and isinstance(x, (float, np.floating)):
            raise TypeError("'float' object cannot be interpreted as an integer")
        if isinstance(x, (list, tuple)):
            check_elements(x, integer)


def as_array(params, dtype=np.float64) -> np.ndarray:
    """A flat array from a scalar, sequence, NumPy array, ctypes array or buffer."""
    if isinstance(params, (list, tuple)):
        check_elements(params)
    if isinstance(params, np.ndarray):
        return params.ravel().astype(dtype, copy=False)
    if isinstance(params, ctypes.Array):
        return np.ctypeslib.as_array(params).ravel().astype(dtype)
    if isinstance(params, (bytes, bytearray, memoryview)):
        return np.frombuffer(params, dtype=dtype).copy()
    return np.asarray(params, dtype=dtype).ravel()


def raw_array(pointer, dtype) -> np.ndarray:
    """The data of a GL array pointer as a flat array of ``dtype`` (no copy when possible)."""
    if isinstance(pointer, np.ndarray):
        if pointer.dtype == dtype:
            return pointer
        return pointer.astype(dtype)
    if isinstance(pointer, ctypes.Array):
        a = np.ctypeslib.as_array(pointer)
        return a if a.dtype == dtype else a.astype(dtype)
    if isinstance(pointer, (bytes, bytearray, memoryview)):
        return np.frombuffer(pointer, dtype=dtype)
    return np.asarray(pointer, dtype=dtype)


def float_to_int(values) -> np.ndarray:
    """Mesa's FLOAT_TO_INT for colour-like queries: (GLint)(2147483647.0 · f), truncated.

    Values outside the int32 range give INT_MIN, as the x86 conversion does.
    """
    v = np.asarray(values, dtype=np.float32).astype(np.float64) * 2147483647.0
    out = np.trunc(v)
    bad = ~np.isfinite(out) | (out > 2147483647.0) | (out < -2147483648.0)
    out = np.where(bad, -2147483648.0, out)
    return out.astype(np.int32)


def iround(values) -> np.ndarray:
    """Mesa's IROUND: round half away from zero."""
    v = np.asarray(values, dtype=np.float32).astype(np.float64)
    return np.trunc(np.where(v >= 0, v + 0.5, v - 0.5)).astype(np.int32)


def trunc_int(values) -> np.ndarray:
    return np.trunc(np.asarray(values, dtype=np.float32).astype(np.float64)).astype(np.int32)


def result(arr: np.ndarray):
    """PyOpenGL's return convention: a 1-element result is a NumPy scalar, else an array."""
    if arr.size == 1 and arr.ndim <= 1:
        return arr.reshape(-1)[0]
    return arr
