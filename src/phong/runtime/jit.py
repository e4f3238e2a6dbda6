"""How the project's Numba helpers are compiled: one place for the options."""

from __future__ import annotations

import operator

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.core import cgutils
from numba.core.typing import signature
from numba.extending import intrinsic

__all__ = ["helper", "borrowing", "kernel", "always_inline", "smin", "smax", "like", "tiny", "empty",
           "fetch_add", "f32_bits", "f32_of_bits"]


def _nested_code(fn) -> bool:
    """True when fn's code makes functions (closures, comprehensions, lambdas) or names
    append, reduce or stencil (a list grown in a loop then made an array, functools.reduce,
    a stencil): what InlineClosureLikes, which the lean pipeline leaves out, acts on."""
    code = getattr(fn, "__code__", None)
    return (code is None or any(hasattr(c, "co_code") for c in code.co_consts)
            or not {"append", "reduce", "stencil"}.isdisjoint(code.co_names))


def _lean_rewrites_needed(state) -> bool:
    """True when a post-inference rewrite of Numba's could match the typed IR: an
    operator or ufunc call typed as an array (array expressions), a list built (arrays of
    constants) or a string-literal index. Otherwise that pass only rebuilds the IR's variable
    lifetimes, twice."""
    from numba.core import ir

    typemap = state.typemap
    for block in state.func_ir.blocks.values():
        for st in block.body:
            if isinstance(st, ir.SetItem) and isinstance(typemap.get(st.index.name),
                                                         types.StringLiteral):
                return True
            if not (isinstance(st, ir.Assign) and isinstance(st.value, ir.Expr)):
                continue
            e = st.value
            if e.op == "build_list":
                return True
            if isinstance(typemap.get(st.target.name), types.Array):
                if e.op in ("binop", "inplace_binop", "unary"):
                    return True
                if e.op == "call" and isinstance(
                        getattr(typemap.get(e.func.name), "typing_key", None), np.ufunc):
                    return True
            if e.op == "getitem" and isinstance(typemap.get(e.index.name), types.StringLiteral):
                return True
    return False


def _lean_pipeline():
    """Numba's nopython pipeline for functions without nested code, less two passes that
    then leave the IR as it was (PERFORMANCE.md, cold10): InlineClosureLikes (inlines
    closures: there are none) and, unless _lean_rewrites_needed, NopythonRewrites. Each
    recomputes the variable lifetimes of the whole function: compile time only."""
    from numba.core import typed_passes
    from numba.core.compiler import CompilerBase, DefaultPassBuilder
    from numba.core.compiler_machinery import FunctionPass, register_pass

    @register_pass(mutates_CFG=True, analysis_only=False)
    class _Rewrites(FunctionPass):
        _name = "phong_nopython_rewrites"

        def __init__(self):
            FunctionPass.__init__(self)

        def run_pass(self, state):
            if _lean_rewrites_needed(state):
                return typed_passes.NopythonRewrites().run_pass(state)
            return False

    class Lean(CompilerBase):
        def define_pipelines(self):
            pm = DefaultPassBuilder.define_nopython_pipeline(self.state)
            if not self.state.flags.force_pyobject:
                pm.passes = [(_Rewrites, d) if p is typed_passes.NopythonRewrites else (p, d)
                             for p, d in pm.passes if p.__name__ != "InlineClosureLikes"]
            pm.finalize()
            return [pm]

    return Lean


_LEAN = None


def lean(fn):
    """The pipeline_class for compiling fn: _lean_pipeline()'s when fn has no nested code,
    else Numba's default (None)."""
    global _LEAN
    if _nested_code(fn):
        return None
    if _LEAN is None:
        _LEAN = _lean_pipeline()
    return _LEAN


def kernel(**options):
    """njit(**options) with the lean pipeline (see lean): for kernels called from Python."""
    def wrap(fn):
        return njit(pipeline_class=lean(fn), **options)(fn)
    return wrap


def helper(fn):
    """njit for a function only other Numba functions call (never Python).

    Without the CPython and cfunc wrappers each helper compiles faster on a cold cache,
    which adds up over the dozens a first render compiles (PERFORMANCE.md, compile
    time). error_model="numpy", as every kernel: with Numba's default ("python") each
    division carries a ZeroDivisionError test, an early exit that keeps LLVM from
    vectorising a loop the helper is inlined into (pixel.unit_lerp3 in Phong's run loop).
    """
    return njit(cache=True, no_cpython_wrapper=True, no_cfunc_wrapper=True,
                error_model="numpy", pipeline_class=lean(fn))(fn)


def borrowing(fn):
    """helper compiled without Numba's reference counting (option _nrt=False), for a helper
    that takes arrays but makes, keeps and returns none: a call to a helper that takes
    arrays otherwise updates each one's count twice, an atomic operation each, unless
    LLVM inlines the call (PERFORMANCE.md, tex6)."""
    return njit(cache=True, no_cpython_wrapper=True, no_cfunc_wrapper=True,
                error_model="numpy", pipeline_class=lean(fn), _nrt=False)(fn)


@intrinsic
def always_inline(typingctx):
    """Called first in a helper's body: LLVM inlines every call of that helper (the
    function attribute alwaysinline). Unlike inline="always", which Numba types and lowers
    again at each call site, the helper compiles once (and is cached, so another process
    can compile it for a kernel that then loads it), and the kernel still gets its code in
    place: no call, no results through memory (PERFORMANCE.md, cold14)."""
    def codegen(context, builder, sig, args):
        builder.function.attributes.add("alwaysinline")
        return context.get_dummy_value()

    return signature(types.none), codegen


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
