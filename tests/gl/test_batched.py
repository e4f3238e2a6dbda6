"""Deferred fast draws (phong.gl._batched, ``Context._deferred``, ``_fastdraw.append_elements``)
draw what the general path draws, bit for bit.

- ``_batched.transform`` gives each batch's rows the values of ``vertex.homogeneous`` and of
  the eye normals ``submit`` computes (``_eyenormals.normalized`` with GL_NORMALIZE,
  ``vertex.gl_normals`` without), for any values, singular matrices included (bit for bit,
  signed zeros too; NaN as NaN);
- random programs of matrix, material, colour, normal, enable / disable, blending, shading
  and draw calls between glDrawElements / glDrawArrays of read-only arrays render the same
  colour and depth buffers with the fast path (deferred transforms, draws appended to the
  queued batch by the short glDrawElements entry) and with every draw on GL.py's general
  path.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from phong.gl import GL, GLU, _batched, _eyenormals, _fastdraw, shapes
from phong.gl import _constants as C
from phong.gl._context import Context
from phong.pipeline import vertex

_VALUES = st.one_of(st.floats(-1e3, 1e3), st.sampled_from([0.0, -0.0, 1e200, -1e200, 1e-200,
                                                          np.inf, -np.inf, np.nan]))
# matrices: finite (a non-finite one sends np.linalg.pinv's SVD into LAPACK for minutes, on
# either path), zeros and huge values included
_MATRIX = st.one_of(st.floats(-1e3, 1e3), st.sampled_from([0.0, -0.0, 1e200, -1e200, 1e-200]))


def _bits(a: np.ndarray) -> bytes:
    """The bytes of ``a`` with every NaN made one NaN (a NaN's sign and payload depend on
    the machine code's operand order, and no stage tells NaNs apart)."""
    return np.where(np.isnan(a), np.nan, a).tobytes()


def _reference(obj, nrm, mv, pr, mode):
    eye, clip = vertex.homogeneous(obj, mv, pr)
    inv = _batched.inverse3(mv)
    with np.errstate(all="ignore"):
        ne = (_eyenormals.normalized(nrm, inv) if mode == _batched.NORMALIZE
              else vertex.gl_normals(nrm, inv, False, False))
    return eye, clip, ne


def _check(parts):
    with np.errstate(all="ignore"):
        eye, clip, ne, starts = _batched.transform(parts)
    for k, (obj, nrm, mv, pr, mode) in enumerate(parts):
        a, z = starts[k], starts[k + 1]
        re, rc, rn = _reference(obj, nrm, mv, pr, mode)
        assert _bits(eye[a:z]) == _bits(vertex.eye_points(re))
        assert _bits(clip[a:z]) == _bits(rc)
        assert _bits(ne[a:z]) == _bits(rn)


def test_random_batches() -> None:
    rng = np.random.default_rng(11)
    for _ in range(20):
        parts = []
        for _ in range(int(rng.integers(1, 6))):
            n = int(rng.integers(1, 40))
            obj = np.concatenate([rng.standard_normal((n, 3)) * 3, np.ones((n, 1))], 1)
            nrm = rng.standard_normal((n, 3)) * rng.uniform(0.01, 50)
            mv = rng.standard_normal((4, 4)) * rng.uniform(0.1, 4)
            mv[3] = (0, 0, 0, 1)
            pr = rng.standard_normal((4, 4))
            parts.append((obj, nrm, mv, pr, int(rng.integers(0, 2))))
        _check(parts)


def test_batches_sharing_their_rows() -> None:
    """Batches of the very same row arrays (a draw loop over one shape) are read in place;
    one batch of other rows among them takes the concatenating path: the same values."""
    rng = np.random.default_rng(5)
    obj = np.concatenate([rng.standard_normal((25, 3)), np.ones((25, 1))], 1)
    nrm = rng.standard_normal((25, 3))
    mvs = [rng.standard_normal((4, 4)) for _ in range(6)]
    pr = rng.standard_normal((4, 4))
    shared = [(obj, nrm, mv, pr, k % 2) for k, mv in enumerate(mvs)]
    _check(shared)
    _check(shared[:3] + [(obj[:7].copy(), nrm[:7].copy(), mvs[0], pr, 1)] + shared[3:])
    a = _batched.transform(shared)
    b = _batched.transform([(o.copy(), n.copy(), *rest) for o, n, *rest in shared])
    assert all(_bits(x) == _bits(y) for x, y in zip(a, b, strict=True))


def test_singular_and_scaled_modelviews() -> None:
    rng = np.random.default_rng(3)
    obj = np.concatenate([rng.standard_normal((30, 3)), np.ones((30, 1))], 1)
    nrm = rng.standard_normal((30, 3))
    sing = np.diag([1.0, 0.0, 2.0, 1.0])          # glScalef(1, 0, 2): pinv
    scaled = np.diag([0.2, 0.2, 0.2, 1.0])
    pr = np.eye(4)
    _check([(obj, nrm, sing, pr, 1), (obj, nrm, scaled, pr, 1), (obj, nrm, scaled, pr, 0),
            (obj, nrm, sing, pr, 0)])


@settings(max_examples=150, deadline=None)
@given(arrays(np.float64, (5, 4), elements=_VALUES), arrays(np.float64, (5, 3), elements=_VALUES),
       arrays(np.float64, (4, 4), elements=_MATRIX), arrays(np.float64, (4, 4), elements=_VALUES),
       st.integers(0, 1))
def test_any_values(obj, nrm, mv, pr, mode) -> None:
    _check([(obj, nrm, np.eye(4), pr, 1 - mode), (obj, nrm, mv, pr, mode)])


# ---------------------------------------------------------------------------
# Random programs: fast (deferred, appended) against the general path.

W = H = 40
_SPHERE = shapes.sphere(0.5, 10, 6, False)
# read-only arrays that own their data (kept by the fast path, as freeglut's shapes)
_POS = np.array(_SPHERE.vertices, np.float32)
_NRM = np.array(_SPHERE.normals, np.float32)
_STRIPS = [np.array(d.indices, np.uint16) for d in _SPHERE.draws]
for _a in (_POS, _NRM, *_STRIPS):
    _a.flags.writeable = False

_CAPS = [C.GL_NORMALIZE, C.GL_RESCALE_NORMAL, C.GL_LIGHTING, C.GL_LIGHT1, C.GL_COLOR_MATERIAL,
         C.GL_BLEND, C.GL_CULL_FACE, C.GL_FOG, C.GL_DEPTH_TEST]

_OP = st.one_of(
    st.tuples(st.just("push")),
    st.tuples(st.just("pop")),
    st.tuples(st.just("translate"), st.floats(-0.6, 0.6), st.floats(-0.6, 0.6),
              st.floats(-0.5, 0.5)),
    st.tuples(st.just("scale"), st.sampled_from([0.3, 0.7, 1.0, 1.6, 0.0, -0.8])),
    st.tuples(st.just("rotate"), st.floats(-180, 180)),
    st.tuples(st.just("material"), st.sampled_from([C.GL_FRONT, C.GL_BACK, C.GL_FRONT_AND_BACK]),
              st.sampled_from([C.GL_DIFFUSE, C.GL_AMBIENT, C.GL_SPECULAR, C.GL_EMISSION,
                               C.GL_AMBIENT_AND_DIFFUSE]),
              st.floats(0.0, 1.0), st.floats(0.0, 1.0)),
    st.tuples(st.just("shininess"), st.sampled_from([0.0, 5.0, 40.0, 128.0])),
    st.tuples(st.just("color"), st.floats(0.0, 1.0), st.floats(0.0, 1.0)),
    st.tuples(st.just("normal"), st.floats(-1, 1), st.floats(-1, 1)),
    st.tuples(st.just("enable"), st.sampled_from(_CAPS), st.booleans()),
    st.tuples(st.just("blendfunc"), st.sampled_from([(C.GL_SRC_ALPHA, C.GL_ONE_MINUS_SRC_ALPHA),
                                                     (C.GL_ONE, C.GL_ONE)])),
    st.tuples(st.just("depthmask"), st.booleans()),
    st.tuples(st.just("shade"), st.sampled_from([C.GL_FLAT, C.GL_SMOOTH])),
    st.tuples(st.just("twoside"), st.booleans()),
    st.tuples(st.just("normals_array"), st.booleans()),
    st.tuples(st.just("strips"), st.integers(0, len(_STRIPS) - 1), st.integers(1, len(_STRIPS))),
    st.tuples(st.just("arrays"), st.integers(0, 20), st.integers(3, 30)),   # ≤ 50 of 52 rows
    st.tuples(st.just("clear")),
)


def _setup() -> None:
    GL.glMatrixMode(C.GL_PROJECTION)
    GLU.gluPerspective(45.0, 1.0, 0.5, 10.0)
    GL.glMatrixMode(C.GL_MODELVIEW)
    GL.glTranslatef(0.0, 0.0, -3.0)
    GL.glEnable(C.GL_LIGHTING)
    GL.glEnable(C.GL_LIGHT0)
    GL.glEnable(C.GL_DEPTH_TEST)
    GL.glLightfv(C.GL_LIGHT0, C.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    GL.glLightfv(C.GL_LIGHT1, C.GL_POSITION, (-1.0, 0.5, 1.0, 1.0))
    GL.glLightfv(C.GL_LIGHT1, C.GL_DIFFUSE, (0.3, 0.9, 0.2, 1.0))
    GL.glMaterialfv(C.GL_FRONT_AND_BACK, C.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    GL.glMaterialf(C.GL_FRONT_AND_BACK, C.GL_SHININESS, 20.0)
    GL.glEnableClientState(C.GL_VERTEX_ARRAY)
    GL.glEnableClientState(C.GL_NORMAL_ARRAY)
    GL.glVertexPointer(3, C.GL_FLOAT, 0, _POS)
    GL.glNormalPointer(C.GL_FLOAT, 0, _NRM)


def _ops(ops) -> None:
    GL.glPushMatrix()
    depth = 0
    for op in ops:
        name = op[0]
        if name == "push" and depth < 8:
            GL.glPushMatrix()
            depth += 1
        elif name == "pop" and depth > 0:
            GL.glPopMatrix()
            depth -= 1
        elif name == "translate":
            GL.glTranslatef(*op[1:])
        elif name == "scale":
            GL.glScalef(op[1], abs(op[1]) + 0.1, op[1])
        elif name == "rotate":
            GL.glRotatef(op[1], 0.3, 1.0, 0.2)
        elif name == "material":
            GL.glMaterialfv(op[1], op[2], (op[3], op[4], 0.6, 0.3 + 0.7 * op[4]))
        elif name == "shininess":
            GL.glMaterialf(C.GL_FRONT_AND_BACK, C.GL_SHININESS, op[1])
        elif name == "color":
            GL.glColor4f(op[1], 0.4, op[2], 0.5 + 0.5 * op[1])
        elif name == "normal":
            GL.glNormal3f(op[1], op[2], 0.5)
        elif name == "enable":
            (GL.glEnable if op[2] else GL.glDisable)(op[1])
        elif name == "blendfunc":
            GL.glBlendFunc(*op[1])
        elif name == "depthmask":
            GL.glDepthMask(op[1])
        elif name == "shade":
            GL.glShadeModel(op[1])
        elif name == "twoside":
            GL.glLightModeli(C.GL_LIGHT_MODEL_TWO_SIDE, int(op[1]))
        elif name == "normals_array":
            (GL.glEnableClientState if op[1] else GL.glDisableClientState)(C.GL_NORMAL_ARRAY)
        elif name == "strips":
            for s in _STRIPS[op[1]:op[1] + op[2]]:
                GL.glDrawElements(C.GL_TRIANGLE_STRIP, s.size, C.GL_UNSIGNED_SHORT, s)
        elif name == "arrays":
            GL.glDrawArrays(C.GL_TRIANGLES, op[1], op[2] - op[2] % 3)
        elif name == "clear":
            GL.glClear(C.GL_COLOR_BUFFER_BIT | C.GL_DEPTH_BUFFER_BIT)
    for _ in range(depth + 1):
        GL.glPopMatrix()


def _render(ops, fast: bool):
    real = _fastdraw.draw
    if not fast:
        _fastdraw.draw = lambda *a: False
    try:
        ctx = Context(W, H)
        deferred = []
        orig = ctx._transform_deferred

        def spy(batches):
            deferred.append(sum(b.defer is not None for b in batches))
            orig(batches)

        ctx._transform_deferred = spy
        _setup()
        _ops(ops)
        GL.glClear(C.GL_COLOR_BUFFER_BIT | C.GL_DEPTH_BUFFER_BIT)
        _ops(ops)   # again: the index arrays' conversions kept, glDrawElements' short entry
        return ctx.read_rgba(), ctx.read_depth(), sum(deferred)
    finally:
        _fastdraw.draw = real


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(_OP, min_size=4, max_size=40))
def test_programs_fast_equal_general(ops) -> None:
    a, da, _ = _render(ops, True)
    b, db, _ = _render(ops, False)
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(da, db)


def test_sphere_loop_is_deferred_and_equal() -> None:
    """The bench's loop (a matrix and a material per sphere, 16 strips each, blended or
    not) takes the deferred path and draws what the general path draws."""
    ops = [("enable", C.GL_NORMALIZE, True)]
    for i in range(12):
        ops += [("push",), ("translate", -0.5 + 0.09 * i, 0.3 - 0.05 * i, -0.1 * (i % 3)),
                ("scale", 0.7), ("material", C.GL_FRONT_AND_BACK, C.GL_DIFFUSE, i / 12, 0.5),
                ("strips", 0, len(_STRIPS)), ("pop",)]
        if i == 6:
            ops += [("enable", C.GL_BLEND, True), ("depthmask", False)]
    a, da, n = _render(ops, True)
    b, db, _ = _render(ops, False)
    assert n == 24   # one deferred batch per sphere, two frames
    assert (a[..., :3].any(-1)).sum() > 80
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(da, db)


_BETWEEN = {
    # (each case sets its state first: the program runs twice, the second time with the
    # index arrays' conversions kept, where glDrawElements takes its short entry)
    # glColor under GL_COLOR_MATERIAL: the material changes, the draw epoch does not
    "color material": [("enable", C.GL_COLOR_MATERIAL, True), ("color", 0.3, 0.3),
                       ("strips", 0, 2), ("color", 0.9, 0.1), ("strips", 2, 3),
                       ("color", 0.2, 0.8), ("strips", 5, 1)],
    # glNormal without a normal array: the current normal of every row
    "current normal": [("normals_array", False), ("normal", 0.1, 0.2), ("strips", 0, 2),
                       ("normal", 0.7, -0.3), ("strips", 2, 3), ("normal", -0.5, 0.5),
                       ("strips", 5, 1)],
    # glColor without lighting: the current colour of every row
    "current colour": [("enable", C.GL_LIGHTING, False), ("color", 0.3, 0.3), ("strips", 0, 2),
                       ("color", 0.9, 0.1), ("strips", 2, 3)],
    # a second glMaterial with no draw between (the first one flushes, the second not)
    "two materials": [("material", C.GL_FRONT, C.GL_DIFFUSE, 0.3, 0.3), ("strips", 0, 2),
                      ("material", C.GL_FRONT, C.GL_DIFFUSE, 0.9, 0.2), ("strips", 2, 1),
                      ("material", C.GL_FRONT, C.GL_DIFFUSE, 0.1, 0.9),
                      ("material", C.GL_FRONT, C.GL_DIFFUSE, 0.5, 0.5), ("strips", 3, 3)],
    # a matrix change between strips of one sphere
    "matrix": [("strips", 0, 2), ("translate", 0.2, 0.1, 0.0), ("strips", 2, 3),
               ("rotate", 40.0), ("strips", 5, 1)],
}


@pytest.mark.parametrize("name", sorted(_BETWEEN))
def test_state_between_appended_draws(name) -> None:
    ops = _BETWEEN[name]
    a, da, _ = _render(ops, True)
    b, db, _ = _render(ops, False)
    assert (a[..., :3].any(-1)).sum() > 50
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(da, db)


def _translate_ref(m, x, y, z):   # _mesa_matrix.translate before it was compiled
    m = m.copy()
    x, y, z = np.float32(x), np.float32(y), np.float32(z)
    m[:, 3] = m[:, 0] * x + m[:, 1] * y + m[:, 2] * z + m[:, 3]
    return m


def _scale_ref(m, x, y, z):
    m = m.copy()
    for c, v in enumerate((x, y, z)):
        m[:, c] = m[:, c] * np.float32(v)
    return m


@settings(max_examples=200, deadline=None)
@given(arrays(np.float32, (4, 4), elements=st.floats(width=32, allow_nan=True)),
       st.tuples(*[st.floats(width=32, allow_nan=True)] * 3))
def test_mesa_translate_and_scale(m, xyz) -> None:
    """Mesa's float32 glTranslatef / glScalef (phong.gl._mesa_matrix, compiled): the bits of
    the NumPy column expressions."""
    from phong.gl import _mesa_matrix as mm

    class Ctx:
        matrix_mode = C.GL_MODELVIEW
        stacks = {C.GL_MODELVIEW: None}

    for op, ref in ((mm.translate, _translate_ref), (mm.scale, _scale_ref)):
        ctx = Ctx()
        mm.top(ctx, C.GL_MODELVIEW)
        ctx.stacks32[C.GL_MODELVIEW][-1] = m.copy()
        with np.errstate(all="ignore"):
            op(ctx, *xyz)
            want = ref(m, *xyz)
        assert _bits(ctx.stacks32[C.GL_MODELVIEW][-1]) == _bits(want)


def test_per_point_material_is_the_repeated_fields() -> None:
    """light.per_point_material: the lighting table and the shade() colours of the runs'
    fields repeated per point (what _merge_materials built before), bit for bit."""
    from phong.pipeline.light import Light, LightModel, Material, lanes, per_point_material, shade

    rng = np.random.default_rng(5)
    runs = [Material(ambient=tuple(rng.uniform(0, 1, 4)), diffuse=tuple(rng.uniform(0, 1, 4)),
                     specular=tuple(rng.uniform(0, 1, 4)), emission=tuple(rng.uniform(0, 0.3, 4)),
                     shininess=float(rng.uniform(0, 128))) for _ in range(7)]
    runs[3] = runs[1]
    counts = [5, 0, 9, 3, 1, 12, 4]
    n = sum(counts)
    mat = per_point_material(runs, counts)
    fields = {f: np.repeat(np.array([getattr(m, f) for m in runs], np.float64), counts, axis=0)
              for f in ("ambient", "diffuse", "specular", "emission")}
    fields["shininess"] = np.repeat(np.array([m.shininess for m in runs]), counts)
    ref = object.__new__(Material)
    for k, v in fields.items():
        object.__setattr__(ref, k, v)
    assert _bits(lanes._material_table(mat, n)) == _bits(lanes._material_table(ref, n))
    P, nrm = rng.standard_normal((n, 3)), rng.standard_normal((n, 3))
    lights = (Light(position=(1.0, 2.0, 3.0, 1.0), diffuse=(0.9, 0.8, 0.7, 1.0),
                    specular=(1.0, 1.0, 1.0, 1.0)),)
    for model in (LightModel(), LightModel(two_side=True, separate_specular=True)):
        a = shade(P, nrm, lights, mat, model, back_material=mat, back_facing=True, terms=False)
        b = shade(P, nrm, lights, ref, model, back_material=ref, back_facing=True, terms=False)
        assert _bits(a.primary) == _bits(b.primary) and _bits(a.secondary) == _bits(b.secondary)
