"""How the project's Numba helpers are compiled: one place for the options."""

from __future__ import annotations

import operator

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.core import cgutils
from numba.core.typing import signature
from numba.extending import intrinsic

__all__ = ["helper", "smin", "smax", "like", "tiny", "empty", "fetch_add", "f32_bits",
           "f32_of_bits"]


def helper(fn):
    """njit for a function only other Numba functions call (never Python).

    Without the CPython and cfunc wrappers each helper compiles faster on a cold cache,
    which adds up over the dozens a first render compiles (PERFORMANCE.md, compile
    time). error_model="numpy", as every kernel: with Numba's default ("python") each
    division carries a ZeroDivisionError test, an early exit that keeps LLVM from
    vectorising a loop the helper is inlined into (pixel.unit_lerp3 in Phong's run loop).
    """
    return njit(cache=True, no_cpython_wrapper=True, no_cfunc_wrapper=True,
                error_model="numpy")(fn)


# Scalar min / max for the kernels. Numba's builtin min and max are overloads: each
# combination of argument types and compile flags compiles a function of its own (17 of
# them in a first render, with the LLVM work). These are intrinsics, which
# emit the compare and select in place; the result is the builtins' for every input,
# NaNs included: min(a, b) is b if b < a else a, max(a, b) is b if b > a else a, in the
# type both unify to.


def _select(op):
    def typer(typingctx, a, b):
        if not (isinstance(a, (types.Number, types.Boolean))
                and isinstance(b, (types.Number, types.Boolean))):
            return None
        ty = typingctx.unify_types(a, b)
        if ty is None:
            return None
        if isinstance(ty, types.Literal):
            ty = ty.literal_type

        def codegen(context, builder, sig, args):
            x = context.cast(builder, args[0], sig.args[0], ty)
            y = context.cast(builder, args[1], sig.args[1], ty)
            pred = context.get_function(op, signature(types.boolean, ty, ty))(builder, (y, x))
            return builder.select(pred, y, x)

        return signature(ty, a, b), codegen

    return typer


smin = intrinsic(_select(operator.lt))
smin.__doc__ = "min(a, b) as an intrinsic (see above)."
smax = intrinsic(_select(operator.gt))
smax.__doc__ = "max(a, b) as an intrinsic (see above)."


def _float_type(ref) -> types.Float:
    """The float type of a Numba type: a float's own, an array's dtype, else float64."""
    ty = ref.dtype if isinstance(ref, types.Array) else ref
    return ty if isinstance(ty, types.Float) else types.float64


@intrinsic
def like(typingctx, ref, value):
    """``value`` (a constant) in the float type of ``ref`` (a float, or an array of them;
    float64 for anything else). A float literal is float64 in Numba and turns the float32
    arithmetic it meets into float64: like(x, 0.0) keeps a kernel in its inputs' precision."""
    ty = _float_type(ref)
    if not isinstance(value, (types.Number, types.Boolean)):
        return None

    def codegen(context, builder, sig, args):
        return context.cast(builder, args[1], sig.args[1], ty)

    return signature(ty, ref, value), codegen


@intrinsic
def tiny(typingctx, ref):
    """The smallest normal number of ref's float type (as ``like``): below it lie the
    subnormals, whose every use costs a microcode assist of ~100 cycles on x86."""
    ty = _float_type(ref)
    value = float(np.finfo(np.float32 if ty == types.float32 else np.float64).tiny)

    def codegen(context, builder, sig, args):
        return ir.Constant(context.get_value_type(ty), value)

    return signature(ty, ref), codegen


@intrinsic
def empty(typingctx, shape, dtype):
    """np.empty(shape, dtype) (a C-contiguous array; shape an integer or a tuple of them,
    dtype a NumPy type or an array's .dtype), emitted in place. Numba's np.empty is an
    overload: every combination of argument types (each literal shape a type of its own,
    each dtype) compiles a function of its own, ~0.05–0.07 s of a cold first image each
    (PERFORMANCE.md, cold6). This calls the same allocation code (numba.np.arrayobj's
    _empty_nd_impl, negative sizes raising its ValueError), so the array is the same."""
    from numba.core.typing.npydecl import parse_dtype, parse_shape

    nb_dtype = parse_dtype(dtype)
    ndim = parse_shape(shape)
    if nb_dtype is None or ndim is None:
        return None
    retty = types.Array(nb_dtype, ndim, "C")

    def codegen(context, builder, sig, args):
        from numba.np.arrayobj import _empty_nd_impl, _parse_shape

        shapes = _parse_shape(context, builder, sig.args[0], args[0])
        return _empty_nd_impl(context, builder, retty, shapes)._getvalue()

    return retty(shape, dtype), codegen


@intrinsic
def fetch_add(typingctx, counter, value):
    """counter[0] += value atomically; returns the value before. Threads running one kernel
    on the same list of work take the next items this way (threads.run_shared), so the
    one that finishes first takes more, whatever the machine's load."""
    if not (isinstance(counter, types.Array) and counter.dtype == types.int64
            and isinstance(value, types.Integer)):
        return None

    def codegen(context, builder, sig, args):
        ary = context.make_array(sig.args[0])(context, builder, args[0])
        ptr = cgutils.get_item_pointer(context, builder, sig.args[0], ary,
                                       [context.get_constant(types.intp, 0)])
        v = context.cast(builder, args[1], sig.args[1], types.int64)
        return builder.atomic_rmw("add", ptr, v, "monotonic")

    return signature(types.int64, counter, value), codegen


@intrinsic
def f32_bits(typingctx, x):
    """The IEEE 754 bits of a float32 as an int64 (0 ≤ value < 2^32): a bitcast in place,
    no call (math.frexp is one, and the registers it clobbers are spilled around it)."""
    if x != types.float32:
        return None

    def codegen(context, builder, sig, args):
        return builder.zext(builder.bitcast(args[0], ir.IntType(32)), ir.IntType(64))

    return signature(types.int64, x), codegen


@intrinsic
def f32_of_bits(typingctx, u):
    """The float32 whose IEEE 754 bits are the low 32 of integer u (f32_bits' inverse)."""
    if not isinstance(u, types.Integer):
        return None

    def codegen(context, builder, sig, args):
        v = context.cast(builder, args[0], sig.args[0], types.int64)
        return builder.bitcast(builder.trunc(v, ir.IntType(32)), ir.FloatType())

    return signature(types.float32, u), codegen
