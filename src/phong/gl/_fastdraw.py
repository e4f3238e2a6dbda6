"""glDrawArrays / glDrawElements of filled triangles without per-index copies (GL 2.1 §2.8).

The general path (GL.py ``_draw_index``) gathers every enabled array at every index, so
an indexed draw transforms and lights each vertex once per use (six times on a closed
triangle mesh) and converts the arrays again at every call. This path, for filled
triangle primitives (GL_TRIANGLES, _STRIP, _FAN, GL_POLYGON) drawn outside selection,
clip planes, polygon offset and texgen:

- converts each array once to the float64 rows ``Context.submit`` takes and keeps them
  while its source cannot have changed: a buffer object until its data store is written
  (``BufferObject.version``), a client array when it and every array it views are
  read-only (NumPy's ``writeable`` flag, as freeglut's shapes are here);
- submits the rows [min index, max index] once, with the primitive's triangles
  assembled onto them (``submit(assembled=)``), when they are no more than about twice
  the indices (all the rows of kept arrays when there are not many more, see
  :func:`_full`); a sparse draw gathers its rows as the general path does;
- appends the triangles of the next draw from the same kept arrays (a writable client
  array is read again at every draw, never merged) to the queued batch when no
  state changed between the two calls (``Context.draw_epoch`` moved by the draw call
  alone, and the same current colour, normal, texture coordinates, fog coordinate and
  materials): the strips of one glutSolidSphere become one batch, transformed and lit
  once. When the next draw reaches rows outside the batch, the batch is submitted again
  over the union (grown to at least twice its rows, so a run of n draws resubmits
  O(log n) times).

The batch reaching the rasterizer holds the same triangles in the same order with the
same vertex values as the general path's (every per-vertex stage, transform, lighting,
fog, texture coordinates, is a function of the vertex alone), so images are
bit-identical; tests/gl/test_fastdraw.py compares the framebuffers of both paths.
"""

from __future__ import annotations

import numpy as np

from phong.gl import _arrays, _buffers, _fragment, _lines, _texgen
from phong.gl import _constants as C
from phong.gl import _convert as cv

MODES = frozenset((C.GL_TRIANGLES, C.GL_TRIANGLE_STRIP, C.GL_TRIANGLE_FAN, C.GL_POLYGON))
_V, _N, _COL, _T, _F = (C.GL_VERTEX_ARRAY, C.GL_NORMAL_ARRAY, C.GL_COLOR_ARRAY,
                        C.GL_TEXTURE_COORD_ARRAY, C.GL_FOG_COORD_ARRAY)
_CACHE_MAX = 64
_PLANES = tuple(C.GL_CLIP_PLANE0 + i for i in range(8))
_EYE4 = np.eye(4)


def frozen(a) -> bool:
    """No one can write ``a``'s elements: it and every ndarray it views are read-only
    (down to an owning array or ``bytes``)."""
    while isinstance(a, np.ndarray):
        if a.flags.writeable:
            return False
        if a.base is None:
            return True
        a = a.base
    return isinstance(a, bytes)


def _raw_rows(data: np.ndarray, size: int, type_: int, stride: int) -> np.ndarray:
    """(R, size) rows of a resolved array source, of its own type; a strided source gives a
    uint8 (R, size · item) view (:func:`_typed` makes it typed), as GL.py's ``_fetch``."""
    item = np.dtype(cv.DTYPES[type_]).itemsize
    flat = np.ascontiguousarray(data).reshape(-1)
    if stride in (0, size * item):
        return flat[: (flat.size // size) * size].reshape(-1, size)
    raw = flat.view(np.uint8)
    n = (raw.size - size * item) // stride + 1
    return np.lib.stride_tricks.as_strided(raw, shape=(max(n, 0), size * item),
                                           strides=(stride, 1))


def _typed(rows: np.ndarray, size: int, type_: int) -> np.ndarray:
    dt = np.dtype(cv.DTYPES[type_])
    if rows.dtype == np.uint8 and dt != np.uint8 or rows.shape[1] != size:
        return np.ascontiguousarray(rows).view(dt).reshape(-1, size)
    return rows


def _convert(kind: int, rows: np.ndarray) -> np.ndarray:
    """Typed rows as ``submit`` takes them (what GL.py's ``_gather`` / ``_draw_index`` make
    of the fetched elements): positions (R, 4) with w = 1 where absent, normals (R, 3) and
    colours (R, 4) normalized (alpha 1 for 3 components), texture coordinates (R, 4)
    (t, r = 0 and q = 1 where absent), fog coordinates (R,)."""
    if kind == _V:
        out = np.zeros((rows.shape[0], 4))
        out[:, 3] = 1.0
        out[:, : rows.shape[1]] = rows
        return out
    if kind == _N:
        return cv.normalize_int_array(rows)
    if kind == _COL:
        c = cv.normalize_int_array(rows)
        if c.shape[1] == 3:
            c = np.concatenate([c, np.ones((c.shape[0], 1))], axis=1)
        return c
    if kind == _T:
        tc = rows.astype(np.float64)
        if tc.shape[1] < 4:
            tc = np.concatenate([tc, np.tile([0.0, 0.0, 1.0][tc.shape[1] - 1:],
                                              (tc.shape[0], 1))], axis=1)
        return tc
    return rows[:, 0].astype(np.float64)


class _Source:
    """One enabled array at draw time: its rows (typed, unconverted), and the converted
    rows when they can be kept (``cached``)."""

    __slots__ = ("kind", "rows", "converted", "ident")

    def __init__(self, kind, rows, converted, ident) -> None:
        self.kind, self.rows, self.converted, self.ident = kind, rows, converted, ident

    def take(self, lo: int, hi: int, index: np.ndarray | None) -> np.ndarray:
        """Converted rows [lo, hi], or at ``index`` when given."""
        if self.converted is not None:
            if index is None and lo == 0 and hi + 1 == self.converted.shape[0]:
                return self.converted   # (all the rows: the same object at every draw)
            return self.converted[lo:hi + 1] if index is None else self.converted[index]
        raw = self.rows[lo:hi + 1] if index is None else self.rows[index]
        size, type_ = self.ident[1], self.ident[2]
        return _convert(self.kind, _typed(raw, size, type_))


def _source(ctx, kind: int) -> _Source | None:
    size, type_, stride, data = ctx.arrays[kind]
    ident: tuple = (kind, size, type_, stride)
    holder = None
    if isinstance(data, _buffers.BufferRef):
        obj = data.obj
        if obj.deleted:
            return None
        if not obj.mapped:
            holder = obj
            ident = (*ident, id(obj), data.offset, obj.version)
    elif isinstance(data, np.ndarray) and frozen(data):
        holder = data
        ident = (*ident, id(data))
    cache = ctx.__dict__.setdefault("_fastdraw_cache", {})
    if holder is not None:
        got = cache.get(ident)
        if got is not None and got[0] is holder:
            return _Source(kind, None, got[1], ident)
    rows = _raw_rows(_buffers.resolve(data, _arrays.POINTER_NAMES[kind]), size, type_, stride)
    if holder is None:
        return _Source(kind, rows, None, (kind, size, type_, stride, id(data)))
    conv = _convert(kind, _typed(rows, size, type_))
    conv.flags.writeable = False
    if len(cache) >= _CACHE_MAX:
        cache.clear()
    cache[ident] = (holder, conv)
    return _Source(kind, None, conv, ident)


class _Run:
    """The queued batch the last fast draw made, and what a following draw must match.

    Appended draws' triangles and provoking vertices wait in ``pieces`` (a list append per
    draw); :meth:`seal` puts them into ``batch.tris`` / ``batch.prov``, in draw order,
    before anything reads the batch (``Context.flush``, a resubmission over more rows).
    ``cn`` / ``cc`` / ``mv``: the current normal and colour objects and material version
    ``state`` was taken with, so that :func:`append_elements` can see they are unchanged
    without building ``_current``'s tuple."""

    __slots__ = ("batch", "sources", "kinds", "state", "lo", "hi", "rows", "epoch",
                 "pieces", "cn", "cc", "mv")

    def __init__(self, batch, sources, kinds, state, lo, hi, rows, epoch, ctx) -> None:
        self.batch, self.sources, self.kinds, self.state = batch, sources, kinds, state
        self.lo, self.hi, self.rows, self.epoch = lo, hi, rows, epoch
        self.pieces: list = []
        self.cn, self.cc, self.mv = ctx.current_normal, ctx.current_color, ctx.material_version

    def append(self, tris: np.ndarray, prov: np.ndarray) -> None:
        """Add triangles (rows counted from ``lo``) to the batch."""
        self.pieces.append((tris, prov))

    def seal(self, ctx) -> None:
        """The appended triangles into the batch. A draw loop appends the same kept strip
        arrays to the same first ones frame after frame (a glutSolidSphere's 15 strips):
        their concatenation is kept per sequence of arrays (read-only, shared)."""
        if not self.pieces:
            return
        b = self.batch
        key = (id(b.tris), id(b.prov), *(id(t) for t, _ in self.pieces))
        cache = ctx.__dict__.setdefault("_fastdraw_sealed", {})
        got = cache.get(key)
        if (got is None or got[0] is not b.tris or got[1] is not b.prov
                or any(x[0] is not y[0] or x[1] is not y[1]
                       for x, y in zip(got[2], self.pieces, strict=True))):
            tris = np.concatenate([b.tris, *(t for t, _ in self.pieces)])
            prov = np.concatenate([b.prov, *(p for _, p in self.pieces)])
            got = (b.tris, b.prov, tuple(self.pieces), tris, prov)
            if not (b.tris.flags.writeable or b.prov.flags.writeable
                    or any(t.flags.writeable or p.flags.writeable for t, p in self.pieces)):
                tris.flags.writeable = prov.flags.writeable = False
                if len(cache) >= _CACHE_MAX:
                    cache.clear()
                cache[key] = got
        b.tris, b.prov = got[3], got[4]
        self.pieces = []


def seal(ctx) -> None:
    """Complete the queued fast-draw batch (``Context.flush`` calls this first)."""
    run = ctx.__dict__.get("_fastdraw_run")
    if run is not None and run.pieces:
        run.seal(ctx)


class _Strip:
    """An index array's bounds and its triangles assembled onto rows counted from a base
    (per (base, mode)): kept for the read-only arrays GL.py's ``_elements_index`` keeps (a
    draw loop passes the same strips every frame), worked out anew for writable ones."""

    __slots__ = ("index", "lo", "hi", "local")

    def __init__(self, index: np.ndarray) -> None:
        self.index = index
        self.lo, self.hi = int(index.min()), int(index.max())
        self.local: dict = {}


def _strip(ctx, index: np.ndarray) -> _Strip:
    if index.flags.writeable:
        return _Strip(index)
    cache = ctx.__dict__.setdefault("_fastdraw_strips", {})
    got = cache.get(id(index))
    if got is None or got.index is not index:
        if len(cache) >= 4 * _CACHE_MAX:
            cache.clear()
        got = cache[id(index)] = _Strip(index)
    return got


def _local(strip: _Strip, base: int, mode: int, triangulate) -> tuple:
    """The triangles and provoking vertices of ``mode`` over the strip's indices, as row
    numbers counted from ``base``: (T, 3), (T,)."""
    got = strip.local.get((base, mode))
    if got is None:
        tris, prov = triangulate(mode, strip.index.shape[0])
        local = strip.index - base
        got = local[tris], local[prov]
        if not strip.index.flags.writeable:
            for a in got:
                a.flags.writeable = False   # shared by every batch that uses them
            strip.local[(base, mode)] = got
    return got


def applicable(ctx, mode: int) -> bool:
    """This path draws ``mode`` under the context's current state."""
    return (mode in MODES and ctx.render_mode == C.GL_RENDER and ctx.list_compiling is None
            and not _lines.unfilled(ctx)
            and not any(map(ctx.caps.get, _PLANES))
            and not ctx.caps[C.GL_POLYGON_OFFSET_FILL]
            and not (ctx.client_caps[C.GL_EDGE_FLAG_ARRAY] and C.GL_EDGE_FLAG_ARRAY in ctx.arrays)
            and not (ctx.caps[C.GL_TEXTURE_2D] and (
                _texgen.enabled(ctx)
                or not np.array_equal(ctx.stacks[C.GL_TEXTURE][-1], _EYE4))))


def _current(ctx, kinds: tuple) -> tuple:
    """The state a draw takes from calls that do not move ``draw_epoch`` (glColor,
    glNormal, glTexCoord, glFogCoord, glMaterial): what two merged draws must share."""
    st = _arrays.state(ctx)
    return (None if _N in kinds else tuple(ctx.current_normal),
            None if _COL in kinds else tuple(ctx.current_color),
            st.texcoord.tobytes() if ctx.caps[C.GL_TEXTURE_2D] and _T not in kinds else None,
            float(st.fog_coord) if _fragment.per_vertex_fog(ctx) and _F not in kinds else None,
            ctx.material_version)


def _full(rows: int, used: int) -> bool:
    """Submit all the rows of kept arrays when they are not many more than a draw uses (a
    freeglut shape's strips: one batch from the first strip on, never resubmitted)."""
    return rows <= 4 * used + 512


def draw(ctx, mode: int, index: np.ndarray, triangulate) -> bool:
    """Draw the array elements ``index`` as primitive ``mode``; False (nothing done) when
    the general path must: not :func:`applicable`, no vertex array, an index out of an
    array's range (the general path raises), no triangle."""
    n = index.shape[0]
    run = ctx.__dict__.get("_fastdraw_run")
    if (run is not None and mode in MODES and n >= 3 and 0 <= ctx.draw_epoch - run.epoch <= 1
            and ctx._pending and ctx._pending[-1] is run.batch
            and run.state == _current(ctx, run.kinds)):
        # no call but this one (and glGet*, or the unchanged current values) since the
        # run's last draw: the same arrays, state and applicability
        return _extend(ctx, run, mode, index, triangulate)
    if run is not None:
        run.seal(ctx)   # its batch may stay queued: its triangles complete
    if not applicable(ctx, mode):
        return False
    caps = ctx.client_caps
    if n < 3 or not caps[_V] or _V not in ctx.arrays:
        return False
    kinds = [_V]
    if caps[_N] and _N in ctx.arrays:
        kinds.append(_N)
    if caps[_COL] and _COL in ctx.arrays:
        kinds.append(_COL)
    if ctx.caps[C.GL_TEXTURE_2D] and caps[_T] and _T in ctx.arrays:
        kinds.append(_T)
    if _fragment.per_vertex_fog(ctx) and caps[_F] and _F in ctx.arrays:
        kinds.append(_F)
    kinds = tuple(kinds)
    sources = []
    for kind in kinds:
        s = _source(ctx, kind)
        if s is None:
            return False
        sources.append(s)
    strip = _strip(ctx, index)
    lo, hi = strip.lo, strip.hi
    rows = min(s.converted.shape[0] if s.converted is not None else s.rows.shape[0]
               for s in sources)
    if lo < 0 or hi >= rows:
        return False
    tris, prov = triangulate(mode, n)
    if tris.shape[0] == 0:
        return False
    kept = all(s.converted is not None for s in sources)
    ctx._fastdraw_run = None
    full = kept and _full(rows, n)
    if full:
        lo, hi = 0, rows - 1
    if full or hi - lo + 1 <= 2 * n + 256:   # dense: the rows [lo, hi] once
        batch = _submit(ctx, sources, kinds, lo, hi, None,
                        _local(strip, lo, mode, triangulate))
        if kept and batch is not None:   # a writable client array: read at every draw
            ctx._fastdraw_run = _Run(batch, sources, kinds, _current(ctx, kinds), lo, hi,
                                     rows, ctx.draw_epoch, ctx)
    else:                            # sparse: the rows at the indices, as the general path
        _submit(ctx, sources, kinds, 0, 0, index, (tris, prov))
    return True


def _extend(ctx, run: _Run, mode: int, index: np.ndarray, triangulate) -> bool:
    """Add a draw of the run's arrays to its queued batch (submitted again over more rows
    when it reaches beyond them)."""
    strip = _strip(ctx, index)
    lo, hi = strip.lo, strip.hi
    if lo < 0 or hi >= run.rows:
        return False
    if run.lo <= lo and hi <= run.hi:   # the batch holds these rows: add the triangles
        ltris, lprov = _local(strip, run.lo, mode, triangulate)
        if ltris.shape[0] == 0:
            return False
        run.epoch = ctx.draw_epoch
        run.append(ltris, lprov)
        return True
    tris, prov = triangulate(mode, index.shape[0])
    if tris.shape[0] == 0:
        return False
    run.epoch = ctx.draw_epoch
    run.seal(ctx)
    b = run.batch
    # submit the batch again over the union of the rows, grown to twice its rows
    nlo, nhi = min(lo, run.lo), max(hi, run.hi)
    if _full(run.rows, nhi - nlo + 1):
        nlo, nhi = 0, run.rows - 1
    want = 2 * (run.hi - run.lo + 1)
    if nhi - nlo + 1 < want:
        nhi = min(run.rows - 1, nlo + want - 1)
        nlo = max(0, min(nlo, nhi - want + 1))
    ctx._pending.pop()
    shift = run.lo - nlo
    local = index - nlo
    assembled = (np.concatenate([b.tris + shift, local[tris]]),
                 np.concatenate([b.prov + shift, local[prov]]))
    ctx._fastdraw_run = None
    batch = _submit(ctx, run.sources, run.kinds, nlo, nhi, None, assembled)
    if batch is not None:
        run.batch, run.lo, run.hi, run.epoch = batch, nlo, nhi, ctx.draw_epoch
        ctx._fastdraw_run = run
    return True


def _submit(ctx, sources, kinds, lo, hi, index, assembled):
    """Submit rows [lo, hi] (or at ``index``) with triangles ``assembled`` onto them; the
    queued batch, or None when submit queued none."""
    got = {s.kind: s.take(lo, hi, index) for s in sources}
    obj = got[_V]
    m = obj.shape[0]
    nrm = got.get(_N)
    if nrm is None:
        nrm = np.tile(np.array(ctx.current_normal), (m, 1))
    col = got.get(_COL)
    if col is None:   # the current colour at every row (read-only, as GL.py's _gather)
        cache = ctx.__dict__.setdefault("_fastdraw_colours", {})
        key = (tuple(ctx.current_color), m)
        col = cache.get(key)
        if col is None:
            if len(cache) >= _CACHE_MAX:
                cache.clear()
            col = cache[key] = np.broadcast_to(np.array(key[0], np.float64), (m, 4))
    last = ctx._pending[-1] if ctx._pending else None
    # assembled triangles: any triangle mode but the quads' takes submit's triangle path;
    # rows of kept arrays (never written) may be transformed at flush
    ctx.submit(C.GL_TRIANGLES, obj, nrm, col, immediate=False, indexed=True,
               texcoords=got.get(_T), fogcoords=got.get(_F),
               per_vertex_colors=_COL in kinds, assembled=assembled,
               defer=index is None and all(s.converted is not None for s in sources))
    if ctx._pending and ctx._pending[-1] is not last:
        return ctx._pending[-1]
    return None


def append_elements(ctx, mode, count, type_, indices, triangulate) -> bool:
    """glDrawElements of read-only client indices that the general entry point would add to
    the queued run's batch (``draw`` → ``_extend``'s first case): add them, True; anything
    else, False, with nothing changed (GL.py's ``glDrawElements`` then takes the general
    path). The same checks in the same order of outcome: no error pending, not compiling
    a list or inside glBegin / glEnd, the index array (and what it views) read-only with
    its conversion kept for these (count, type, mode) (``GL._elements_index``), no element
    buffer bound, no GL call since the run's last draw but glGet* or calls that left the
    current values as they were, a triangle mode, rows inside the batch's."""
    run = ctx.__dict__.get("_fastdraw_run")
    if (run is None or ctx.error or ctx.list_compiling is not None
            or ctx.begin_mode is not None or type(indices) is not np.ndarray):
        return False
    epoch = ctx.draw_epoch + 1   # the call's own flush (GL._run)
    if not (0 <= epoch - run.epoch <= 1 and ctx._pending and ctx._pending[-1] is run.batch):
        return False
    if not (ctx.current_normal is run.cn and ctx.current_color is run.cc
            and ctx.material_version == run.mv and run.state[2] is None
            and run.state[3] is None) and run.state != _current(ctx, run.kinds):
        return False
    memos = ctx.__dict__.setdefault("_fastdraw_memo", {})
    memo = memos.get(id(indices))   # this index array appended before (rows lo..hi)
    if (memo is not None and memo[0] is indices and memo[1] == type_ and memo[2] == count
            and memo[3] == mode and memo[4] == run.lo and memo[5] == run.hi):
        if not frozen(indices) or _buffers.state(ctx).bindings[C.GL_ELEMENT_ARRAY_BUFFER]:
            return False
        ctx.draw_epoch = run.epoch = epoch
        run.pieces.append(memo[6])
        return True
    got = ctx.__dict__.get("_index_cache")
    got = got.get((id(indices), type_, count, mode)) if got is not None else None
    if got is None or got[0] is not indices or not frozen(indices):
        return False
    if _buffers.state(ctx).bindings[C.GL_ELEMENT_ARRAY_BUFFER]:
        return False
    index, mode_ = got[1], got[2]
    if mode_ not in MODES or index.shape[0] < 3:
        return False
    strip = _strip(ctx, index)
    if not (run.lo <= strip.lo and strip.hi <= run.hi):
        return False
    got = _local(strip, run.lo, mode_, triangulate)
    if got[0].shape[0] == 0:
        return False
    if not index.flags.writeable:   # (kept: the same strip, the next spheres and frames)
        if len(memos) >= 4 * _CACHE_MAX:
            memos.clear()
        memos[id(indices)] = (indices, type_, count, mode, run.lo, run.hi, got)
    ctx.draw_epoch = run.epoch = epoch
    run.pieces.append(got)
    return True
