"""Occlusion queries (GL 1.5, GL 2.1 §4.1.7, §6.1.12): glGenQueries ... glGetQueryObjectuiv
with GL_SAMPLES_PASSED, as Mesa 22.3 manages them (docs/GL-SEMANTICS.md §25.5).

The count is that of the fragments passing the scissor, alpha, stencil and depth tests,
in draw order. phong's fast paths resolve visibility without that order, so while a
query is active every flush of queued draws is rendered a second time first, on copies
of the colour and depth buffers and a scratch 8-bit stencil buffer, through the ordered
fragment path with the stencil test set to count: func GL_ALWAYS, zpass GL_INCR_WRAP
(fail and zfail GL_KEEP). The stencil buffer's sum is the count; then the flush is drawn
for real. Only while a query is active does this cost anything.

Not exact (warned): a query over draws that use the stencil test themselves (the scratch
pass replaces it: the count is then of the fragments passing the other tests), more than
255 passing fragments at one pixel within one flush (the 8-bit counter wraps), and the
fragments of glBitmap / glDrawPixels / glCopyPixels (not counted).
"""

from __future__ import annotations

import copy

import numpy as np

from phong.gl import _constants as C
from phong.gl import _missing, _prims
from phong.gl._errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, Fail

ACTIVE = "query_active"        # ctx.misc key: the active GL_SAMPLES_PASSED query's name
_KEY = "queries"               # name -> [result, begun]
_MAX = "queries_max_name"
COUNTER_BITS = 64              # llvmpipe's GL_QUERY_COUNTER_BITS
_COUNTING = (((C.GL_ALWAYS, 0, 0xFF),) * 2, ((C.GL_KEEP, C.GL_KEEP, C.GL_INCR_WRAP),) * 2,
             (0xFF, 0xFF))


def _table(ctx) -> dict:
    return ctx.misc.setdefault(_KEY, {})


def _target(target) -> None:
    try:
        ok = int(target) == C.GL_SAMPLES_PASSED
    except (TypeError, ValueError):
        ok = False
    if not ok:
        raise Fail(GL_INVALID_ENUM)


def _names(n, ids) -> list[int]:
    if int(n) < 0:
        raise Fail(GL_INVALID_VALUE)
    a = np.asarray(ids if not hasattr(ids, "_type_") else np.ctypeslib.as_array(ids))
    return [int(x) for x in a.reshape(-1)[:int(n)]]


def glGenQueries(ctx, n, ids=None):
    """n new names (a uint32 array, as PyOpenGL returns them), after the largest name ever
    used (Mesa's name allocation)."""
    n = int(n)
    if n < 0:
        raise Fail(GL_INVALID_VALUE)
    first = ctx.misc.get(_MAX, 0) + 1
    names = np.arange(first, first + n, dtype=np.uint32)
    table = _table(ctx)
    for q in names:
        table[int(q)] = [0, False]
    if n:
        ctx.misc[_MAX] = first + n - 1
    return names


def glDeleteQueries(ctx, n, ids):
    table = _table(ctx)
    for q in _names(n, ids):
        if q and q in table:
            if ctx.misc.get(ACTIVE) == q:   # deleting the active query ends it (Mesa)
                ctx.flush()
                ctx.misc.pop(ACTIVE, None)
            del table[q]


def glIsQuery(ctx, id):   # noqa: A002 - GL's name
    q = _table(ctx).get(int(id))
    return 1 if q is not None and q[1] else 0


def glBeginQuery(ctx, target, id):   # noqa: A002
    _target(target)
    q = int(id)
    if q == 0 or ctx.misc.get(ACTIVE) is not None:
        raise Fail(GL_INVALID_OPERATION)
    ctx.flush()   # what was drawn before is not counted
    table = _table(ctx)
    table[q] = [0, True]   # a name glGenQueries did not give is created (compatibility GL)
    ctx.misc[_MAX] = max(ctx.misc.get(_MAX, 0), q)
    ctx.misc[ACTIVE] = q


def glEndQuery(ctx, target):
    _target(target)
    if ctx.misc.get(ACTIVE) is None:
        raise Fail(GL_INVALID_OPERATION)
    ctx.flush()   # counts the draws queued since glBeginQuery
    ctx.misc.pop(ACTIVE, None)


def glGetQueryiv(ctx, target, pname, params=None):
    _target(target)
    p = int(pname)
    if p == C.GL_CURRENT_QUERY:
        return np.int32(ctx.misc.get(ACTIVE) or 0)
    if p == C.GL_QUERY_COUNTER_BITS:
        return np.int32(COUNTER_BITS)
    raise Fail(GL_INVALID_ENUM)


def _object(ctx, id, pname, dtype):   # noqa: A002
    p = int(pname)
    if p not in (C.GL_QUERY_RESULT, C.GL_QUERY_RESULT_AVAILABLE):
        raise Fail(GL_INVALID_ENUM)
    q = _table(ctx).get(int(id))
    if q is None or not q[1] or ctx.misc.get(ACTIVE) == int(id):
        raise Fail(GL_INVALID_OPERATION)
    if p == C.GL_QUERY_RESULT_AVAILABLE:
        return dtype(1)
    return dtype(min(q[0], 0x7FFFFFFF) if dtype is np.int32 else q[0] & 0xFFFFFFFF)


def glGetQueryObjectiv(ctx, id, pname, params=None):   # noqa: A002
    return _object(ctx, id, pname, np.int32)


def glGetQueryObjectuiv(ctx, id, pname, params=None):   # noqa: A002
    return _object(ctx, id, pname, np.uint32)


def count_flush(ctx) -> None:
    """Add to the active query the fragments of the queued draws that pass (drawn once on
    scratch buffers through the ordered path with a counting stencil; module docstring)."""
    q = ctx.misc.pop(ACTIVE)
    key = ctx._pending_key
    ops = key[-1]
    if ops[2] is not None:
        _missing.warn_once("an occlusion query over stencil-tested draws",
                           "the count ignores the stencil test")
    saved = (ctx._pending, ctx._pending_key, ctx.color, ctx._target, ctx._depth_fallback,
             ctx.stencil, ctx.stencil_bits, ctx.caps[C.GL_STENCIL_TEST], ctx.stencil_func,
             ctx.stencil_op, ctx.stencil_writemask)
    try:
        scratch = np.zeros((ctx.height, ctx.width), np.uint8)
        depth = ctx.depth.copy()
        ctx._pending = copy.deepcopy(ctx._pending)
        for b in ctx._pending:   # points and lines as quads: the direct path has no stencil
            if isinstance(b.expand, _prims.Direct):
                _prims._fallback(ctx, b)
        ctx._pending_key = (*key[:-1], (*ops[:2], _COUNTING, *ops[3:]))
        ctx.color = ctx.color.copy()
        ctx._target, ctx._depth_fallback = None, depth
        ctx.stencil, ctx.stencil_bits = scratch, 8
        # the context's own state as the key says (points and lines read it directly)
        ctx.caps[C.GL_STENCIL_TEST] = True
        ctx.stencil_func, ctx.stencil_op, ctx.stencil_writemask = _COUNTING
        ctx.flush()
        _table(ctx)[q][0] += int(scratch.sum(dtype=np.int64))
    finally:
        (ctx._pending, ctx._pending_key, ctx.color, ctx._target, ctx._depth_fallback,
         ctx.stencil, ctx.stencil_bits, ctx.caps[C.GL_STENCIL_TEST], ctx.stencil_func,
         ctx.stencil_op, ctx.stencil_writemask) = saved
        ctx.misc[ACTIVE] = q


def install(ns: dict) -> None:
    command = ns["_command"]
    for impl in (glGenQueries, glDeleteQueries, glIsQuery, glBeginQuery, glEndQuery,
                 glGetQueryiv, glGetQueryObjectiv, glGetQueryObjectuiv):
        # glBeginQuery / glEndQuery are compiled into display lists (Mesa's save_BeginQuery)
        ns[impl.__name__] = command(compiled=impl in (glBeginQuery, glEndQuery))(impl)
    ns["_SCALAR_RESULT"].add(ns["glIsQuery"].__wrapped_impl__)
