"""Software prefetch for compiled kernels: ``prefetch1(a, i)`` / ``prefetch2(a, i, j)`` hint
that the cache line holding a[i] / a[i, j] will be read soon (LLVM's ``llvm.prefetch``,
read, high locality). A hint only: no value changes, no bounds check is made and none is
needed (a prefetch of any address cannot fault). For loops that read rows in an order the
hardware prefetchers cannot follow (a tile's bin list: docs/PERFORMANCE.md, blend4).
"""

from __future__ import annotations

from llvmlite import ir
from numba import types
from numba.core import cgutils
from numba.extending import intrinsic

__all__ = ["prefetch1", "prefetch2"]


def _prefetch(context, builder, aryty, aryval, inds) -> None:
    ary = context.make_array(aryty)(context, builder, aryval)
    ptr = cgutils.get_item_pointer2(context, builder, data=ary.data,
                                    shape=cgutils.unpack_tuple(builder, ary.shape),
                                    strides=cgutils.unpack_tuple(builder, ary.strides),
                                    layout=aryty.layout, inds=inds, wraparound=False,
                                    boundscheck=False)
    i8p, i32 = ir.IntType(8).as_pointer(), ir.IntType(32)
    fn = cgutils.get_or_insert_function(
        builder.module, ir.FunctionType(ir.VoidType(), [i8p, i32, i32, i32]), "llvm.prefetch.p0")
    # (address, 0 = read, 3 = keep in every cache level, 1 = data cache)
    builder.call(fn, [builder.bitcast(ptr, i8p), i32(0), i32(3), i32(1)])


@intrinsic
def prefetch1(typingctx, arr, i):
    """Prefetch the cache line of a[i] (a 1-D array)."""
    def codegen(context, builder, sig, args):
        _prefetch(context, builder, sig.args[0], args[0],
                  [context.cast(builder, args[1], sig.args[1], types.intp)])
        return context.get_dummy_value()
    return types.void(arr, i), codegen


@intrinsic
def prefetch2(typingctx, arr, i, j):
    """Prefetch the cache line of a[i, j] (a 2-D array)."""
    def codegen(context, builder, sig, args):
        _prefetch(context, builder, sig.args[0], args[0],
                  [context.cast(builder, args[1], sig.args[1], types.intp),
                   context.cast(builder, args[2], sig.args[2], types.intp)])
        return context.get_dummy_value()
    return types.void(arr, i, j), codegen
