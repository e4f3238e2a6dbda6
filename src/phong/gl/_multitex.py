"""Multitexture (GL 2.1 §2.7, §3.8.16, §3.8.13): texture units, glActiveTexture,
glClientActiveTexture, glMultiTexCoord*.

Each unit has its own texture bindings and environment (phong.gl._texture's per-unit
state), enables (GL_TEXTURE_1D/2D/3D/CUBE_MAP and GL_TEXTURE_GEN_S/T/R/Q), texgen modes
and planes, texture matrix stack, current texture coordinates and texture-coordinate
array (glMultiTexCoord*: phong.gl._arrays). The rest of phong.gl reads the *active* unit's values where it always did
(``ctx.caps``, ``ctx.stacks[GL_TEXTURE]``, ``ctx._texgen``, ``ctx.arrays`` /
``ctx.client_caps[GL_TEXTURE_COORD_ARRAY]``): glActiveTexture / glClientActiveTexture swap
the selected unit's values in and the previous unit's out, so a single-unit program runs
exactly the code it ran before. :func:`unit_view` gives any unit's values for a draw.

Measured on Mesa 22.3.6 llvmpipe (docs/GL-SEMANTICS.md §14): GL_MAX_TEXTURE_UNITS and
GL_MAX_TEXTURE_COORDS 8, GL_MAX_TEXTURE_IMAGE_UNITS 32, GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS
192. glActiveTexture takes units below 192 (else GL_INVALID_ENUM); on a unit ≥ 8 only the
bindings are kept: enabling a texture target does nothing (glIsEnabled says 0), texgen
and its enables, the current texture coordinates and the texture matrix queries are
GL_INVALID_OPERATION, glTexEnv is ignored (queries read 0). glClientActiveTexture takes
units below 8. glMultiTexCoord never raises: Mesa takes the unit as ``target & 7``.
"""

from __future__ import annotations

import numpy as np

from phong.gl import _constants as C
from phong.gl import _mesa_matrix as _mm
from phong.gl._errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, Fail

MAX_TEXTURE_UNITS = 8            # fixed-function units (GL_MAX_TEXTURE_UNITS)
MAX_TEXTURE_COORDS = 8
MAX_TEXTURE_IMAGE_UNITS = 32
MAX_COMBINED_TEXTURE_IMAGE_UNITS = 192

TARGET_CAPS = (C.GL_TEXTURE_1D, C.GL_TEXTURE_2D, C.GL_TEXTURE_3D, C.GL_TEXTURE_CUBE_MAP)
GEN_CAPS = (C.GL_TEXTURE_GEN_S, C.GL_TEXTURE_GEN_T, C.GL_TEXTURE_GEN_R, C.GL_TEXTURE_GEN_Q)
UNIT_CAPS = TARGET_CAPS + GEN_CAPS
# glGet names whose value is the active unit's coordinate state (GL_INVALID_OPERATION on
# a unit beyond the coordinate units, measured)
_COORD_QUERIES = frozenset((C.GL_CURRENT_TEXTURE_COORDS, C.GL_TEXTURE_MATRIX,
                            C.GL_TEXTURE_STACK_DEPTH, C.GL_TRANSPOSE_TEXTURE_MATRIX,
                            *GEN_CAPS))


class _Unit:
    """A unit's swapped-out values (those of the active unit live in the context)."""

    def __init__(self) -> None:
        self.caps = dict.fromkeys(UNIT_CAPS, False)
        self.stack = [np.eye(4)]
        self.stack32 = [np.eye(4, dtype=np.float32)]
        self.texgen = None   # phong.gl._texgen.TexGenState, made on first use


class _ClientUnit:
    def __init__(self) -> None:
        self.enabled = False
        self.array = None    # ctx.arrays' entry for GL_TEXTURE_COORD_ARRAY


class MultiTexState:
    def __init__(self) -> None:
        self.active = 0
        self.client_active = 0
        self.units: dict[int, _Unit] = {}
        self.client: dict[int, _ClientUnit] = {}
        self.any_beyond_0 = False   # some unit > 0 has ever been made active

    def unit(self, u: int) -> _Unit:
        x = self.units.get(u)
        if x is None:
            x = self.units[u] = _Unit()
        return x

    def client_unit(self, u: int) -> _ClientUnit:
        x = self.client.get(u)
        if x is None:
            x = self.client[u] = _ClientUnit()
        return x


def state(ctx) -> MultiTexState:
    st = getattr(ctx, "_multitex", None)
    if st is None:
        st = ctx._multitex = MultiTexState()
    return st


def _unit_arg(texture, limit: int) -> int:
    try:
        u = int(texture) - C.GL_TEXTURE0
    except (TypeError, ValueError):
        raise Fail(GL_INVALID_ENUM) from None
    if not 0 <= u < limit:
        raise Fail(GL_INVALID_ENUM)
    return u


def _swap_out(ctx, st: MultiTexState) -> None:
    """Store the active unit's values from the context into its _Unit. (This module
    imports no other phong.gl state module: ``ctx._texgen`` None is a unit whose texgen
    state is still the default, made by phong.gl._texgen.state on first use.)"""
    x = st.unit(st.active)
    x.caps = {c: ctx.caps[c] for c in UNIT_CAPS}
    x.stack = ctx.stacks[C.GL_TEXTURE]
    x.stack32 = _mm.top_stack(ctx, C.GL_TEXTURE)
    x.texgen = getattr(ctx, "_texgen", None)


def _swap_in(ctx, st: MultiTexState, u: int) -> None:
    x = st.unit(u)
    ctx.caps.update(x.caps)
    ctx.stacks[C.GL_TEXTURE] = x.stack
    _mm.set_stack(ctx, C.GL_TEXTURE, x.stack32)
    ctx._texgen = x.texgen
    st.active = u
    textures = getattr(ctx, "_textures", None)   # phong.gl._texture's, when made
    if textures is not None:
        textures.active = u


def select(ctx, u: int) -> None:
    """Make unit u the active (server) unit."""
    st = state(ctx)
    if u == st.active:
        return
    _swap_out(ctx, st)
    _swap_in(ctx, st, u)
    if u:
        st.any_beyond_0 = True


def select_client(ctx, u: int) -> None:
    st = state(ctx)
    if u == st.client_active:
        return
    k = C.GL_TEXTURE_COORD_ARRAY
    old = st.client_unit(st.client_active)
    old.enabled, old.array = ctx.client_caps[k], ctx.arrays.get(k)
    new = st.client_unit(u)
    ctx.client_caps[k] = new.enabled
    if new.array is None:
        ctx.arrays.pop(k, None)
    else:
        ctx.arrays[k] = new.array
    st.client_active = u
    if u:
        st.any_beyond_0 = True


def glActiveTexture(ctx, texture):
    select(ctx, _unit_arg(texture, MAX_COMBINED_TEXTURE_IMAGE_UNITS))


def glClientActiveTexture(ctx, texture):
    select_client(ctx, _unit_arg(texture, MAX_TEXTURE_COORDS))


# ---------------------------------------------------------------------------
# Hooks for the rest of phong.gl.


def cap_allowed(ctx, cap: int) -> bool:
    """glEnable / glDisable of a per-unit cap on the active unit: False when Mesa ignores
    it (a texture target on a unit ≥ 8); GL_INVALID_OPERATION for a texgen enable there."""
    u = getattr(ctx, "_multitex", None)
    if u is None or u.active < MAX_TEXTURE_UNITS:
        return True
    if cap in GEN_CAPS:
        raise Fail(GL_INVALID_OPERATION)
    return False


def check_query(ctx, pname: int) -> None:
    st = getattr(ctx, "_multitex", None)
    if st is not None and st.active >= MAX_TEXTURE_COORDS and pname in _COORD_QUERIES:
        raise Fail(GL_INVALID_OPERATION)


def coord_unit(ctx) -> bool:
    """The active unit has coordinate state (texgen, matrix): below 8."""
    st = getattr(ctx, "_multitex", None)
    return st is None or st.active < MAX_TEXTURE_COORDS


def active(ctx) -> int:
    st = getattr(ctx, "_multitex", None)
    return 0 if st is None else st.active


class UnitView:
    """One unit's values at a draw: caps, texture matrix (float64 top), texgen state."""

    __slots__ = ("caps", "matrix", "texgen")

    def __init__(self, caps, matrix, texgen) -> None:
        self.caps, self.matrix, self.texgen = caps, matrix, texgen


def mesa_matrix(ctx, u: int) -> np.ndarray:
    """Unit u's texture matrix as Mesa keeps it (float32 bits of its own matrix code)."""
    st = getattr(ctx, "_multitex", None)
    if st is None or u == st.active:
        return _mm.top(ctx, C.GL_TEXTURE)
    x = st.units.get(u)
    return np.eye(4, dtype=np.float32) if x is None else x.stack32[-1]


def unit_view(ctx, u: int) -> UnitView:
    """Unit u's values (``texgen`` None: the default texgen state)."""
    st = getattr(ctx, "_multitex", None)
    if st is None or u == st.active:
        return UnitView(ctx.caps, ctx.stacks[C.GL_TEXTURE][-1], getattr(ctx, "_texgen", None))
    x = st.unit(u)
    return UnitView(x.caps, x.stack[-1], x.texgen)


def enabled_units(ctx) -> list[int]:
    """The units (< 8) with a texture target enabled, in order."""
    st = getattr(ctx, "_multitex", None)
    if st is None or not st.any_beyond_0:
        return [0] if any(ctx.caps[c] for c in TARGET_CAPS) else []
    out = []
    for u in range(MAX_TEXTURE_UNITS):
        caps = ctx.caps if u == st.active else (st.units[u].caps if u in st.units else None)
        if caps is not None and any(caps[c] for c in TARGET_CAPS):
            out.append(u)
    return out


def client_array(ctx, u: int):
    """(enabled, ctx.arrays entry or None) of unit u's texture-coordinate array."""
    k = C.GL_TEXTURE_COORD_ARRAY
    st = getattr(ctx, "_multitex", None)
    if st is None or u == st.client_active:
        return ctx.client_caps[k], ctx.arrays.get(k)
    x = st.client.get(u)
    return (False, None) if x is None else (x.enabled, x.array)


def array_texcoords(ctx, index: np.ndarray, fetch, every: bool = False) -> list | None:
    """Per enabled unit (up to the last one), the texture coordinates of array elements
    ``index`` from its enabled array ((n, 4), missing t, r 0 and q 1), or None (the unit's
    current coordinates); None when no unit is enabled. ``every``: all coordinate units,
    enabled or not (glArrayElement). ``fetch``: GL.py's _fetch."""
    units = list(range(MAX_TEXTURE_COORDS)) if every else enabled_units(ctx)
    if not units:
        return None
    k = C.GL_TEXTURE_COORD_ARRAY
    st = getattr(ctx, "_multitex", None)
    out: list = [None] * (units[-1] + 1)
    for u in units:
        on, entry = client_array(ctx, u)
        if not on or entry is None:
            continue
        if st is None or u == st.client_active:
            tc = fetch(ctx, k, index)
        else:   # the unit's array, read through the same code
            saved_on, saved = ctx.client_caps[k], ctx.arrays.get(k)
            ctx.client_caps[k], ctx.arrays[k] = True, entry
            try:
                tc = fetch(ctx, k, index)
            finally:
                ctx.client_caps[k] = saved_on
                if saved is None:
                    ctx.arrays.pop(k, None)
                else:
                    ctx.arrays[k] = saved
        if tc is not None and tc.shape[1] < 4:
            tc = np.concatenate([tc, np.tile([0.0, 0.0, 1.0][tc.shape[1] - 1:],
                                             (tc.shape[0], 1))], axis=1)
        out[u] = tc
    return out


def save_server(ctx):
    """glPushAttrib(GL_TEXTURE_BIT)'s share: the active unit, and every unit's enables
    and texgen state (the active unit's are saved from the context by the caller)."""
    import copy

    st = state(ctx)
    units = {u: (dict(x.caps), copy.deepcopy(x.texgen)) for u, x in st.units.items()
             if u != st.active}
    return st.active, units


def restore_server(ctx, saved) -> None:
    active_unit, units = saved
    st = state(ctx)
    for u, (caps, texgen) in units.items():
        if u == st.active:
            ctx.caps.update(caps)
            if texgen is not None:
                ctx._texgen = texgen
        else:
            x = st.unit(u)
            x.caps = dict(caps)
            x.texgen = texgen
    select(ctx, active_unit)


def save_client(ctx):
    st = state(ctx)
    return st.client_active, {u: (x.enabled, x.array) for u, x in st.client.items()
                              if u != st.client_active}


def restore_client(ctx, saved) -> None:
    client_active, units = saved
    st = state(ctx)
    k = C.GL_TEXTURE_COORD_ARRAY
    for u, (on, entry) in units.items():
        if u == st.client_active:
            ctx.client_caps[k] = on
            if entry is None:
                ctx.arrays.pop(k, None)
            else:
                ctx.arrays[k] = entry
        else:
            x = st.client_unit(u)
            x.enabled, x.array = on, entry
    select_client(ctx, client_active)


def state_value(ctx, pname: int):
    st = getattr(ctx, "_multitex", None)
    if pname == C.GL_ACTIVE_TEXTURE:
        return [C.GL_TEXTURE0 + (0 if st is None else st.active)], "enum"
    if pname == C.GL_CLIENT_ACTIVE_TEXTURE:
        return [C.GL_TEXTURE0 + (0 if st is None else st.client_active)], "enum"
    limits = {C.GL_MAX_TEXTURE_UNITS: MAX_TEXTURE_UNITS,
              C.GL_MAX_TEXTURE_COORDS: MAX_TEXTURE_COORDS,
              C.GL_MAX_TEXTURE_IMAGE_UNITS: MAX_TEXTURE_IMAGE_UNITS,
              C.GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS: MAX_COMBINED_TEXTURE_IMAGE_UNITS}
    if pname in limits:
        return [limits[pname]], "int"
    return None


def install(ns: dict) -> None:
    """Wrap the entry points with GL.py's ``_command`` and add them to ``ns``."""
    command = ns["_command"]
    ns["glActiveTexture"] = command()(glActiveTexture)
    ns["glClientActiveTexture"] = command(compiled=False, begin_ok=True)(glClientActiveTexture)
    # glMultiTexCoord*: phong.gl._arrays (the current values)
