"""GLU NURBS: properties and errors against the real libGLU, the Bézier conversion, the
GL calls of the domain-distance path, and a lit surface against Mesa.

libGLU needs no GL context for its properties and error checks, so those are compared
with libGLU.so.1 through ctypes call for call. The conversion to Bézier patches is
checked against a direct B-spline evaluation (de Boor, float64); the GL calls phong
emits for GLU_DOMAIN_DISTANCE against subdivider.cc's formulas by hand; the image of
the classic nurbs.py against Mesa + libGLU by the conformance suite
(tests/conformance) and here on a small surface.
"""

import ctypes
import textwrap

import numpy as np
import pytest

from phong.gl import GLU, _nurbs

GLU_ERR = 100103
PROPS = [GLU.GLU_AUTO_LOAD_MATRIX, GLU.GLU_CULLING, GLU.GLU_PARAMETRIC_TOLERANCE,
         GLU.GLU_SAMPLING_TOLERANCE, GLU.GLU_DISPLAY_MODE, GLU.GLU_SAMPLING_METHOD,
         GLU.GLU_U_STEP, GLU.GLU_V_STEP, GLU.GLU_NURBS_MODE, 12345]
_ERR = ctypes.CFUNCTYPE(None, ctypes.c_uint)


def _lib():
    lib = ctypes.CDLL("libGLU.so.1")
    lib.gluNewNurbsRenderer.restype = ctypes.c_void_p
    lib.gluDeleteNurbsRenderer.argtypes = [ctypes.c_void_p]
    lib.gluNurbsProperty.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_float]
    lib.gluGetNurbsProperty.argtypes = [ctypes.c_void_p, ctypes.c_uint,
                                        ctypes.POINTER(ctypes.c_float)]
    lib.gluNurbsCallback.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_void_p]
    for f in ("gluBeginSurface", "gluEndSurface", "gluBeginCurve", "gluEndCurve",
              "gluBeginTrim", "gluEndTrim"):
        getattr(lib, f).argtypes = [ctypes.c_void_p]
    fp = ctypes.POINTER(ctypes.c_float)
    lib.gluNurbsSurface.argtypes = [ctypes.c_void_p, ctypes.c_int, fp, ctypes.c_int, fp,
                                    ctypes.c_int, ctypes.c_int, fp, ctypes.c_int, ctypes.c_int,
                                    ctypes.c_uint]
    lib.gluNurbsCurve.argtypes = [ctypes.c_void_p, ctypes.c_int, fp, ctypes.c_int, fp,
                                  ctypes.c_int, ctypes.c_uint]
    lib.gluPwlCurve.argtypes = [ctypes.c_void_p, ctypes.c_int, fp, ctypes.c_int, ctypes.c_uint]
    return lib


def _floats(values):
    a = (ctypes.c_float * max(len(values), 1))(*values)
    return a


def script_libglu(ops):
    """Apply ops to a libGLU renderer: ("prop", p, v), ("get", p), ("bgn", what),
    ("end", what), ("surface", sknots, tknots, sstride, tstride, ctl, so, to, type),
    ("curve", knots, stride, ctl, order, type), ("pwl", count, data, stride, type)."""
    lib = _lib()
    ev: list = []
    cb = _ERR(lambda c: ev.append(("error", int(c))))
    n = lib.gluNewNurbsRenderer()
    lib.gluNurbsCallback(n, GLU_ERR, ctypes.cast(cb, ctypes.c_void_p))
    keep = []
    for op, *a in ops:
        if op == "prop":
            lib.gluNurbsProperty(n, a[0], a[1])
        elif op == "get":
            v = ctypes.c_float(0.0)
            lib.gluGetNurbsProperty(n, a[0], ctypes.byref(v))
            ev.append(("value", v.value))
        elif op == "bgn":
            getattr(lib, {"surface": "gluBeginSurface", "curve": "gluBeginCurve",
                          "trim": "gluBeginTrim"}[a[0]])(n)
        elif op == "end":
            getattr(lib, {"surface": "gluEndSurface", "curve": "gluEndCurve",
                          "trim": "gluEndTrim"}[a[0]])(n)
        elif op == "surface":
            sk, tk, ss, ts, ctl, so, to, ty = a
            arrs = [_floats(sk), _floats(tk), _floats(ctl)]
            keep.append(arrs)
            lib.gluNurbsSurface(n, len(sk), arrs[0], len(tk), arrs[1], ss, ts, arrs[2], so, to,
                                ty)
        elif op == "curve":
            k, st, ctl, order, ty = a
            arrs = [_floats(k), _floats(ctl)]
            keep.append(arrs)
            lib.gluNurbsCurve(n, len(k), arrs[0], st, arrs[1], order, ty)
        elif op == "pwl":
            count, data, st, ty = a
            arr = _floats(data)
            keep.append(arr)
            lib.gluPwlCurve(n, count, arr, st, ty)
    lib.gluDeleteNurbsRenderer(n)
    return ev


class _NoGL:
    """Stands in for phong.gl.GL where no drawing is expected (invalid data)."""

    def __getattr__(self, name):
        def call(*args):
            return np.eye(4) if name == "glGetFloatv" else np.array([0, 0, 1, 1])
        return call


def script_phong(ops):
    ev: list = []
    r = _nurbs.Renderer()
    r.error_callback = lambda c: ev.append(("error", int(c)))
    gl = _NoGL()
    for op, *a in ops:
        if op == "prop":
            r.set_property(a[0], a[1])
        elif op == "get":
            v = r.get_property(a[0])
            ev.append(("value", 0.0 if v is None else float(np.float32(v))))
        elif op == "bgn":
            {"surface": r.begin_surface, "curve": r.begin_curve, "trim": r.begin_trim}[a[0]](gl)
        elif op == "end":
            if a[0] == "trim":
                r.end_trim()
            else:
                {"surface": r.end_surface, "curve": r.end_curve}[a[0]](gl)
        elif op == "surface":
            sk, tk, ss, ts, ctl, so, to, ty = a
            r.surface(gl, sk, tk, ss, ts, ctl, so, to, ty)
        elif op == "curve":
            k, st, ctl, order, ty = a
            r.curve(gl, k, st, ctl, order, ty)
        elif op == "pwl":
            count, data, st, ty = a
            r.pwl_curve(gl, count, st, ty)
    if r.in_trim:
        r.nurbs_error(12)
        r.end_trim()
    return ev


def test_default_properties_and_settings_match_libglu():
    ops = [("get", p) for p in PROPS]
    for p, v in [(100203, 25.3), (100205, 100217), (100206, -5), (100207, 7.5),
                 (100204, 100240), (100204, 5), (100205, 3), (100201, 2), (100200, 0),
                 (100160, 100161), (100160, 3), (999, 1), (100202, 0.125), (100205, 100208),
                 (100204, 100241), (100205, 100215)]:
        ops.append(("prop", p, v))
        ops.extend(("get", q) for q in PROPS)
    ours, theirs = script_phong(ops), script_libglu(ops)
    assert ours == theirs
    assert ours[:9] == [("value", v) for v in (1.0, 0.0, 0.5, 50.0, 100012.0, 100215.0,
                                                100.0, 100.0, 100162.0)]


K4 = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]
CTL = [float(x) for x in range(48)]
V3, V4 = 0x0DB7, 0x0DB8

ERROR_SCRIPTS = {
    "order_too_big": [("bgn", "surface"), ("surface", K4, K4, 12, 3, CTL, 25, 4, V3),
                      ("end", "surface")],
    "too_few_knots": [("bgn", "surface"), ("surface", K4[:6], K4, 12, 3, CTL, 4, 4, V3),
                      ("end", "surface")],
    "empty_range": [("bgn", "surface"), ("surface", [0.0] * 8, K4, 12, 3, CTL, 4, 4, V3),
                    ("end", "surface")],
    "decreasing": [("bgn", "surface"), ("surface", [0, 0, 0, 0, 1, 0.5, 1, 1], K4, 12, 3, CTL,
                                        4, 4, V3), ("end", "surface")],
    "multiplicity": [("bgn", "surface"),
                     ("surface", [0, 0, 0, 0, 0, 1, 1, 1, 1], K4, 12, 3, CTL + [0] * 12, 4, 4,
                      V3), ("end", "surface")],
    "bad_type": [("bgn", "surface"), ("surface", K4, K4, 12, 3, CTL, 4, 4, 1234),
                 ("end", "surface")],
    "negative_stride": [("bgn", "surface"), ("surface", K4, K4, -12, 3, CTL, 4, 4, V3),
                        ("end", "surface")],
    "end_without_begin": [("end", "surface"), ("end", "curve"), ("end", "trim")],
    "surface_twice": [("bgn", "surface"), ("bgn", "surface"), ("end", "surface")],
    "curve_twice": [("bgn", "curve"), ("bgn", "curve"), ("end", "curve")],
    "trim_outside_surface": [("bgn", "trim"), ("end", "trim"), ("end", "surface")],
    "empty_trim": [("bgn", "surface"), ("bgn", "trim"), ("end", "trim"), ("end", "surface")],
    "open_trim_at_end": [("bgn", "surface"), ("bgn", "trim"),
                         ("pwl", 2, [0, 0, 1, 1], 2, 100210), ("end", "surface")],
    "pwl_outside_trim": [("pwl", 2, [0, 0, 1, 1], 2, 100210)],
    "pwl_bad_type": [("bgn", "surface"), ("bgn", "trim"), ("pwl", 2, [0, 0, 1, 1], 2, V3),
                     ("end", "trim"), ("end", "surface")],
    "pwl_curve_alone": [("bgn", "curve"), ("end", "curve")],
    "curve_bad_knots": [("bgn", "curve"), ("curve", [0, 0, 1], 3, CTL, 2, 0x0D97),
                        ("end", "curve")],
}


@pytest.mark.parametrize("name", sorted(ERROR_SCRIPTS))
def test_errors_match_libglu(name):
    ops = ERROR_SCRIPTS[name]
    assert script_phong(ops) == script_libglu(ops)


def test_error_numbers_are_glus():
    ev = script_phong(ERROR_SCRIPTS["decreasing"])
    assert ev == [("error", 100254)]   # GLU_NURBS_ERROR4: decreasing knot sequence
    assert GLU.gluErrorString(100254) == b"decreasing knot sequence knot"


# --- the Bézier conversion -----------------------------------------------------------------


def bspline(knots, ctl, order, t):
    """de Boor in float64."""
    k = np.asarray(knots, float)
    n = len(k) - order
    span = max(i for i in range(order - 1, n) if k[i] <= t)
    d = [np.asarray(ctl[j], float) for j in range(span - order + 1, span + 1)]
    for r in range(1, order):
        for j in range(order - 1, r - 1, -1):
            i = span - order + 1 + j
            a = (t - k[i]) / (k[i + order - r] - k[i])
            d[j] = (1 - a) * d[j - 1] + a * d[j]
    return d[order - 1]


def bezier(points, t):
    p = [np.asarray(x, float) for x in points]
    while len(p) > 1:
        p = [(1 - t) * a + t * b for a, b in zip(p[:-1], p[1:], strict=True)]
    return p[0]


@pytest.mark.parametrize("order,knots", [
    (4, [0, 0, 0, 0, 1, 1, 1, 1]),
    (4, [0, 0, 0, 0, 0.3, 0.5, 0.8, 1, 1, 1, 1]),
    (3, [0, 0, 0, 0.5, 1.5, 2, 2, 2]),
    (2, [0, 0, 1, 2, 3, 3]),
    (4, [0, 1, 2, 3, 4, 5, 6, 7, 8]),            # uniform: range [3, 5]
    (3, [0, 0, 0, 1, 1, 2, 3, 3, 3]),            # a double interior knot
])
def test_curve_conversion_reproduces_the_bspline(order, knots):
    n = len(knots) - order
    rng = np.random.default_rng(order + len(knots))
    ctl = rng.uniform(-2, 2, (n, 3)).astype(np.float32)
    q = _nurbs.make_curve(knots, 3, ctl.reshape(-1), order, V3 - 0x0DB7 + 0x0D97)
    _, _, bps = _nurbs.get_range([q], 0)
    for i in range(len(bps) - 1):
        q.select((bps[i],), (bps[i + 1],))
        ps, ((stride, o, lo, hi),) = q.segment()
        seg = [q.cpts[ps + j * stride: ps + j * stride + 3] for j in range(o)]
        for t in np.linspace(0, 1, 7):
            u = float(lo) + t * (float(hi) - float(lo))
            assert np.allclose(bezier(seg, t), bspline(knots, ctl, order, min(u, knots[n] - 1e-9)),
                               atol=2e-5), (i, t)


def test_single_bezier_patch_is_copied_unchanged():
    pts = np.arange(48, dtype=np.float32).reshape(4, 4, 3)
    q = _nurbs.make_surface(K4, K4, 12, 3, pts.reshape(-1), 4, 4, V3)
    ps, ((us, uo, *_), (vs, vo, *_)) = q.segment()
    got = np.array([[q.cpts[ps + i * us + j * vs: ps + i * us + j * vs + 3] for j in range(vo)]
                    for i in range(uo)])
    assert np.array_equal(got, pts)


# --- the GL calls of GLU_DOMAIN_DISTANCE -----------------------------------------------------


class _Recorder:
    def __init__(self):
        self.calls = []

    def __getattr__(self, name):
        def call(*args):
            self.calls.append((name,) + args)
            if name == "glGetFloatv":
                return np.eye(4, dtype=np.float32)
            if name == "glGetIntegerv":
                return np.array([0, 0, 64, 64])
            return None
        return call


def test_domain_distance_emits_libglus_calls_per_patch():
    r = _nurbs.Renderer()
    r.set_property(GLU.GLU_SAMPLING_METHOD, GLU.GLU_DOMAIN_DISTANCE)
    r.set_property(GLU.GLU_U_STEP, 14)
    r.set_property(GLU.GLU_V_STEP, 10)
    gl = _Recorder()
    r.begin_surface(gl)
    ctl = np.zeros((7, 5, 3), np.float32)
    r.surface(gl, [0, 0, 0, 0, 0.3, 0.5, 0.8, 1, 1, 1, 1], [0, 0, 0, 0.5, 1.5, 2, 2, 2],
              15, 3, ctl.reshape(-1), 4, 3, V3)
    r.end_surface(gl)
    names = [c[0] for c in gl.calls if c[0] not in ("glGetFloatv", "glGetIntegerv")]
    assert names[0] == "glPushAttrib" and names[-1] == "glPopAttrib"
    grids = [c for c in gl.calls if c[0] == "glMapGrid2d"]
    meshes = [c for c in gl.calls if c[0] == "glEvalMesh2"]
    assert len(grids) == len(meshes) == 4 * 3
    f = np.float32
    u = [f(0), f(0.3), f(0.5), f(0.8), f(1)]
    v = [f(0), f(0.5), f(1.5), f(2)]
    k = 0
    for i in range(4):
        for j in range(3):
            nu = max(int(f(f(14) * f(u[i + 1] - u[i]))), 1)
            nv = max(int(f(f(10) * f(v[j + 1] - v[j]))), 1)
            assert grids[k][1:] == (nu, float(u[i]), float(u[i + 1]), nv, float(v[j + 1]),
                                    float(v[j]))
            assert meshes[k][1:] == (0x1B02, 0, nu, 0, nv)   # GL_FILL
            k += 1
    maps = [c for c in gl.calls if c[0] == "glMap2f"]
    # the quilt's layout: u stride = 3 coords, v stride = 3 · (4 patches · order 4) = 48
    assert maps[0][1:10] == (V3, 0.0, float(u[1]), 3, 4, 0.0, 0.5, 48, 3)
    assert len(maps) == 12


def test_surface_draws_like_mesa():
    """The same program: Mesa with PyOpenGL's GLU (libGLU), phong with phong.gl.GLU."""
    from phong.gl import GL as G

    program = """
def draw(GL, GLU):
    GL.glViewport(0, 0, 64, 64)
    GL.glMatrixMode(GL.GL_PROJECTION); GL.glLoadIdentity()
    GLU.gluPerspective(45.0, 1.0, 3.0, 8.0)
    GL.glMatrixMode(GL.GL_MODELVIEW); GL.glLoadIdentity()
    GL.glTranslatef(0.0, 0.0, -5.0); GL.glRotatef(330.0, 1.0, 0.0, 0.0)
    GL.glScalef(0.5, 0.5, 0.5)
    GL.glEnable(GL.GL_LIGHTING); GL.glEnable(GL.GL_LIGHT0); GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_AUTO_NORMAL); GL.glEnable(GL.GL_NORMALIZE)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    n = GLU.gluNewNurbsRenderer()
    GLU.gluNurbsProperty(n, GLU.GLU_SAMPLING_METHOD, GLU.GLU_DOMAIN_DISTANCE)
    GLU.gluNurbsProperty(n, GLU.GLU_U_STEP, 8)
    GLU.gluNurbsProperty(n, GLU.GLU_V_STEP, 6)
    pts = [[[2.0 * (u - 1.5), 2.0 * (v - 1.5), 3.0 if (u in (1, 2) and v in (1, 2)) else -3.0]
            for v in range(4)] for u in range(4)]
    k = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]
    GLU.gluBeginSurface(n)
    GLU.gluNurbsSurface(n, k, k, pts, GL.GL_MAP2_VERTEX_3)
    GLU.gluEndSurface(n)
"""
    ns: dict = {}
    exec(program, ns)
    from phong.reference import mesa

    ok, why = mesa.available()
    assert ok, why
    from phong.gl import Context

    ctx = Context(64, 64)
    ns["draw"](G, GLU)
    ours = ctx.read_rgba()[::-1]
    theirs, _ = mesa.MesaReference(64, 64).render(lambda GL, GLU_, GLUT: ns["draw"](GL, GLU_))
    assert (ours[..., :3].sum(-1) > 0).sum() > 500
    diff = np.abs(ours.astype(int) - np.asarray(theirs).astype(int))
    assert diff.max() <= 1, f"max |Δ| {diff.max()} on {(diff > 1).sum()} px"


# --- GLU_NURBS_TESSELLATOR: the callbacks, value for value ---------------------------------

_BEGIN = ctypes.CFUNCTYPE(None, ctypes.c_uint)
_VEC = ctypes.CFUNCTYPE(None, ctypes.POINTER(ctypes.c_float))
_END = ctypes.CFUNCTYPE(None)


def callbacks_libglu(args, props, normal):
    """The GLU_NURBS_BEGIN / VERTEX (x, y, z, u, v) / NORMAL / END calls of libGLU."""
    lib = _lib()
    ev: list = []
    cbs = [_BEGIN(lambda t: ev.append(("begin", int(t)))),
           _VEC(lambda p: ev.append(("vertex",) + tuple(np.float32(p[i]) for i in range(5)))),
           _VEC(lambda p: ev.append(("normal",) + tuple(np.float32(p[i]) for i in range(3)))),
           _END(lambda: ev.append(("end",)))]
    n = lib.gluNewNurbsRenderer()
    lib.gluNurbsProperty(n, GLU.GLU_NURBS_MODE, GLU.GLU_NURBS_TESSELLATOR)
    for p, v in props:
        lib.gluNurbsProperty(n, p, v)
    for which, cb in zip((GLU.GLU_NURBS_BEGIN, GLU.GLU_NURBS_VERTEX, GLU.GLU_NURBS_NORMAL,
                          GLU.GLU_NURBS_END), cbs, strict=True):
        if which != GLU.GLU_NURBS_NORMAL or normal:
            lib.gluNurbsCallback(n, which, ctypes.cast(cb, ctypes.c_void_p))
    sk, tk, ss, ts, ctl, so, to, ty = args
    arrs = [_floats(sk), _floats(tk), _floats(ctl)]
    lib.gluBeginSurface(n)
    lib.gluNurbsSurface(n, len(sk), arrs[0], len(tk), arrs[1], ss, ts, arrs[2], so, to, ty)
    lib.gluEndSurface(n)
    lib.gluDeleteNurbsRenderer(n)
    return ev


def callbacks_phong(args, props, normal):
    ev: list = []
    r = _nurbs.Renderer()
    r.set_property(GLU.GLU_NURBS_MODE, GLU.GLU_NURBS_TESSELLATOR)
    for p, v in props:
        r.set_property(p, v)
    r.tess_callbacks = {
        "begin": lambda t: ev.append(("begin", int(t))),
        "vertex": lambda p: ev.append(("vertex",) + tuple(np.float32(x) for x in p)),
        "end": lambda: ev.append(("end",))}
    if normal:
        r.tess_callbacks["normal"] = lambda p: ev.append(("normal",)
                                                         + tuple(np.float32(x) for x in p))
    gl = _NoGL()
    sk, tk, ss, ts, ctl, so, to, ty = args
    r.begin_surface(gl)
    r.surface(gl, sk, tk, ss, ts, np.asarray(ctl, np.float32), so, to, ty)
    r.end_surface(gl)
    return ev


def _book():
    pts = [[2.0 * (u - 1.5), 2.0 * (v - 1.5), 3.0 if (u in (1, 2) and v in (1, 2)) else -3.0]
           for u in range(4) for v in range(4)]
    return [c for p in pts for c in p]


def _wave():
    out = []
    for u in range(7):
        for v in range(5):
            x, y = -3.0 + u, -2.0 + v
            out += [x, y, 1.2 * float(np.sin(0.9 * x) * np.cos(0.7 * y))]
    return out


def _rational():
    rng = np.random.default_rng(3)
    out = []
    for u in range(5):
        for v in range(4):
            w = float(rng.uniform(0.5, 2))
            out += [u * w, v * w, float(rng.uniform(-1, 1)) * w, w]
    return out


DD = (GLU.GLU_SAMPLING_METHOD, GLU.GLU_DOMAIN_DISTANCE)
TESS_CASES = {
    "book": ((K4, K4, 12, 3, _book(), 4, 4, V3), [DD, (GLU.GLU_U_STEP, 5), (GLU.GLU_V_STEP, 3)]),
    "wave_knot_insertion": (([0, 0, 0, 0, 0.3, 0.5, 0.8, 1, 1, 1, 1],
                             [0, 0, 0, 0.5, 1.5, 2, 2, 2], 15, 3, _wave(), 4, 3, V3),
                            [DD, (GLU.GLU_U_STEP, 14), (GLU.GLU_V_STEP, 10)]),
    "wave_more_v_steps": (([0, 0, 0, 0, 0.3, 0.5, 0.8, 1, 1, 1, 1],
                           [0, 0, 0, 0.5, 1.5, 2, 2, 2], 15, 3, _wave(), 4, 3, V3),
                          [DD, (GLU.GLU_U_STEP, 3), (GLU.GLU_V_STEP, 20)]),
    "rational": (([0, 0, 0, 1, 2, 2, 2], [0, 0, 1, 2, 3, 3], 16, 4, _rational(), 3, 2, V4),
                 [DD, (GLU.GLU_U_STEP, 6), (GLU.GLU_V_STEP, 4)]),
}


@pytest.mark.parametrize("normal", [True, False], ids=["auto_normal", "no_normal_callback"])
@pytest.mark.parametrize("name", sorted(TESS_CASES))
def test_tessellator_mode_callbacks_match_libglu(name, normal):
    # the vertices libGLU evaluates from its Bézier patches are equal to the last bit:
    # so are the patches (the knot insertion) and its evaluator's arithmetic
    args, props = TESS_CASES[name]
    ours = callbacks_phong(args, props, normal)
    assert ours == callbacks_libglu(args, props, normal)
    assert ours[0] == ("begin", 8) and len(ours) > 40      # GL_QUAD_STRIP


_PYOPENGL_NURBS = textwrap.dedent("""
    def program(G):
        out = []
        n = G.gluNewNurbsRenderer()
        G.gluNurbsProperty(n, G.GLU_NURBS_MODE, G.GLU_NURBS_TESSELLATOR)
        G.gluNurbsProperty(n, G.GLU_SAMPLING_METHOD, G.GLU_DOMAIN_DISTANCE)
        G.gluNurbsProperty(n, G.GLU_U_STEP, 3)
        G.gluNurbsProperty(n, G.GLU_V_STEP, 2)
        G.gluNurbsCallbackData(n, "user")
        G.gluNurbsCallback(n, G.GLU_NURBS_BEGIN_DATA, lambda t, d: out.append(["b", t, d]))
        G.gluNurbsCallback(n, G.GLU_NURBS_VERTEX, lambda v: out.append(
            ["v", type(v).__name__, str(v.dtype), [float(x) for x in v]]))
        G.gluNurbsCallback(n, G.GLU_NURBS_NORMAL_DATA, lambda v, d: out.append(
            ["n", [round(float(x), 6) for x in v], d]))
        G.gluNurbsCallback(n, G.GLU_NURBS_END, lambda: out.append(["e"]))
        G.gluNurbsCallback(n, G.GLU_NURBS_ERROR, lambda c: out.append(["error", c]))
        pts = [[[2.0 * (u - 1.5), 2.0 * (v - 1.5), 3.0 if (u in (1, 2) and v in (1, 2))
                 else -3.0] for v in range(4)] for u in range(4)]
        k = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]
        G.gluBeginSurface(n)
        G.gluNurbsSurface(n, k, k, pts, G.GL_MAP2_VERTEX_3 if hasattr(G, "GL_MAP2_VERTEX_3")
                          else 0x0DB7)
        G.gluEndSurface(n)
        G.gluEndSurface(n)          # an error: GLU_NURBS_ERROR13
        out.append(["prop", G.gluGetNurbsProperty(n, G.GLU_NURBS_MODE)])
        for bad in ([[1.0, 2.0]], 123):
            try:
                if bad == 123:
                    G.gluNurbsCallback(n, bad, lambda: None)
                else:
                    G.gluNurbsSurface(n, k, k, bad, 0x0DB7)
            except Exception as e:
                out.append(["raised", type(e).__name__])
        return out
""")


def test_glu_nurbs_layer_matches_pyopengl():
    import json
    import os
    import subprocess
    import sys

    script = _PYOPENGL_NURBS + textwrap.dedent("""
        import json
        from OpenGL import GLU
        print(json.dumps(program(GLU)))
    """)
    env = dict(os.environ, PYOPENGL_PLATFORM="egl")
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         timeout=120, env=env)
    assert run.returncode == 0, run.stderr[-2000:]
    theirs = json.loads(run.stdout)
    ns: dict = {}
    exec(_PYOPENGL_NURBS, ns)
    ours = json.loads(json.dumps(ns["program"](GLU)))
    assert ours == theirs
    assert sum(e[0] == "v" for e in ours) == 3 * 3 * 2     # nu = 3 quad strips of nv + 1 pairs
    assert ["error", 100263] in ours and ["raised", "GLUError"] in ours



# --- GLU_PATH_LENGTH (libGLU's default): the subdivider, cell by cell -----------------------

def _perspective(fovy, aspect, n, f):
    c = 1 / np.tan(np.radians(fovy) / 2)
    m = np.zeros((4, 4))
    m[0, 0], m[1, 1] = c / aspect, c
    m[2, 2], m[2, 3], m[3, 2] = -(f + n) / (f - n), -2 * f * n / (f - n), -1
    return m


def _modelview(rot, tz, scale):
    a = np.radians(rot)
    r = np.array([[1, 0, 0, 0], [0, np.cos(a), -np.sin(a), 0], [0, np.sin(a), np.cos(a), 0],
                  [0, 0, 0, 1]])
    t = np.eye(4)
    t[2, 3] = tz
    return t @ r @ np.diag([scale, scale, scale, 1])


MODEL = [float(x) for x in _modelview(330, -5, 0.5).T.reshape(-1).astype(np.float32)]
PROJ = [float(x) for x in _perspective(45, 1.5, 3, 8).T.reshape(-1).astype(np.float32)]
VIEWPORT = [0, 0, 384, 256]


def path_libglu(args, props):
    lib = _lib()
    lib.gluLoadSamplingMatrices.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_float),
                                            ctypes.POINTER(ctypes.c_float),
                                            ctypes.POINTER(ctypes.c_int)]
    ev: list = []
    cbs = [_BEGIN(lambda t: ev.append(("begin", int(t)))),
           _VEC(lambda p: ev.append(("vertex",) + tuple(np.float32(p[i]) for i in range(5)))),
           _VEC(lambda p: ev.append(("normal",) + tuple(np.float32(p[i]) for i in range(3)))),
           _END(lambda: ev.append(("end",)))]
    n = lib.gluNewNurbsRenderer()
    lib.gluNurbsProperty(n, GLU.GLU_NURBS_MODE, GLU.GLU_NURBS_TESSELLATOR)
    lib.gluNurbsProperty(n, GLU.GLU_AUTO_LOAD_MATRIX, 0)
    for p, v in props:
        lib.gluNurbsProperty(n, p, v)
    lib.gluLoadSamplingMatrices(n, (ctypes.c_float * 16)(*MODEL), (ctypes.c_float * 16)(*PROJ),
                                (ctypes.c_int * 4)(*VIEWPORT))
    for which, cb in zip((GLU.GLU_NURBS_BEGIN, GLU.GLU_NURBS_VERTEX, GLU.GLU_NURBS_NORMAL,
                          GLU.GLU_NURBS_END), cbs, strict=True):
        lib.gluNurbsCallback(n, which, ctypes.cast(cb, ctypes.c_void_p))
    sk, tk, ss, ts, ctl, so, to, ty = args
    arrs = [_floats(sk), _floats(tk), _floats(ctl)]
    lib.gluBeginSurface(n)
    lib.gluNurbsSurface(n, len(sk), arrs[0], len(tk), arrs[1], ss, ts, arrs[2], so, to, ty)
    lib.gluEndSurface(n)
    lib.gluDeleteNurbsRenderer(n)
    return ev


def path_phong(args, props):
    ev: list = []
    r = _nurbs.Renderer()
    r.set_property(GLU.GLU_NURBS_MODE, GLU.GLU_NURBS_TESSELLATOR)
    r.set_property(GLU.GLU_AUTO_LOAD_MATRIX, 0)
    for p, v in props:
        r.set_property(p, v)
    r.load_sampling_matrices(MODEL, PROJ, VIEWPORT)
    r.tess_callbacks = {
        "begin": lambda t: ev.append(("begin", int(t))),
        "vertex": lambda p: ev.append(("vertex",) + tuple(np.float32(x) for x in p)),
        "normal": lambda p: ev.append(("normal",) + tuple(np.float32(x) for x in p)),
        "end": lambda: ev.append(("end",))}
    gl = _NoGL()
    sk, tk, ss, ts, ctl, so, to, ty = args
    r.begin_surface(gl)
    r.surface(gl, sk, tk, ss, ts, np.asarray(ctl, np.float32), so, to, ty)
    r.end_surface(gl)
    return ev


TOL = GLU.GLU_SAMPLING_TOLERANCE
PATH_CASES = {
    "book_default": ((K4, K4, 12, 3, _book(), 4, 4, V3), []),
    "book_25": ((K4, K4, 12, 3, _book(), 4, 4, V3), [(TOL, 25.0)]),
    "book_10_dense": ((K4, K4, 12, 3, _book(), 4, 4, V3), [(TOL, 10.0)]),
    "book_coarse_rect": ((K4, K4, 12, 3, _book(), 4, 4, V3), [(TOL, 400.0)]),
    "wave_cells": (([0, 0, 0, 0, 0.3, 0.5, 0.8, 1, 1, 1, 1], [0, 0, 0, 0.5, 1.5, 2, 2, 2], 15, 3,
                    _wave(), 4, 3, V3), [(TOL, 20.0)]),
    "rational": (([0, 0, 0, 1, 2, 2, 2], [0, 0, 1, 2, 3, 3], 16, 4, _rational(), 3, 2, V4),
                 [(TOL, 15.0)]),
    "book_parametric_error": ((K4, K4, 12, 3, _book(), 4, 4, V3),
                              [(GLU.GLU_SAMPLING_METHOD, GLU.GLU_PARAMETRIC_ERROR),
                               (GLU.GLU_PARAMETRIC_TOLERANCE, 0.05)]),
    "rational_parametric_error": (([0, 0, 0, 1, 2, 2, 2], [0, 0, 1, 2, 3, 3], 16, 4,
                                   _rational(), 3, 2, V4),
                                  [(GLU.GLU_SAMPLING_METHOD, GLU.GLU_PARAMETRIC_ERROR),
                                   (GLU.GLU_PARAMETRIC_TOLERANCE, 0.2)]),
    # cells libGLU subdivides for sampling (step < Δ / GLU_U_STEP): the split arcs, their
    # zero-area triangles, the sub-cells' own step sizes
    "book_subdivided": ((K4, K4, 12, 3, _book(), 4, 4, V3),
                        [(TOL, 10.0), (GLU.GLU_U_STEP, 5), (GLU.GLU_V_STEP, 5)]),
    "book_subdivided_deep": ((K4, K4, 12, 3, _book(), 4, 4, V3),
                             [(TOL, 6.0), (GLU.GLU_U_STEP, 3), (GLU.GLU_V_STEP, 3)]),
    "rational_subdivided": (([0, 0, 0, 1, 2, 2, 2], [0, 0, 1, 2, 3, 3], 16, 4, _rational(),
                             3, 2, V4), [(TOL, 3.0), (GLU.GLU_U_STEP, 10)]),
}


@pytest.mark.parametrize("name", sorted(PATH_CASES))
def test_path_length_surfaces_match_libglu(name):
    # fans along the four tessellated boundaries, the evaluated interior grid, as libGLU
    args, props = PATH_CASES[name]
    ours = path_phong(args, props)
    assert ours == path_libglu(args, props)
    assert ("begin", 6) in ours                    # GL_TRIANGLE_FAN: the boundary strips



def test_subdivided_cells_after_interior_knots_match_libglu():
    # cells made by splitting at interior knots, then subdivided for sampling: the seam
    # triangles come in libGLU's order too (its bins' order after the knot splits)
    args = (([0, 0, 0, 0, 0.3, 0.5, 0.8, 1, 1, 1, 1]), [0, 0, 0, 0.5, 1.5, 2, 2, 2], 15, 3,
            _wave(), 4, 3, V3)
    props = [(TOL, 10.0), (GLU.GLU_U_STEP, 8), (GLU.GLU_V_STEP, 8)]
    assert path_phong(args, props) == path_libglu(args, props)



# --- curves: curvesub.cc's sampling, glcurveval.cc's line strips -----------------------------

def curve_libglu(knots, stride, ctl, order, ty, props):
    lib = _lib()
    lib.gluLoadSamplingMatrices.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_float),
                                            ctypes.POINTER(ctypes.c_float),
                                            ctypes.POINTER(ctypes.c_int)]
    ev: list = []
    cbs = [_BEGIN(lambda t: ev.append(("begin", int(t)))),
           _VEC(lambda p: ev.append(("vertex",) + tuple(np.float32(p[i]) for i in range(3)))),
           _END(lambda: ev.append(("end",)))]
    n = lib.gluNewNurbsRenderer()
    lib.gluNurbsProperty(n, GLU.GLU_NURBS_MODE, GLU.GLU_NURBS_TESSELLATOR)
    lib.gluNurbsProperty(n, GLU.GLU_AUTO_LOAD_MATRIX, 0)
    for p, v in props:
        lib.gluNurbsProperty(n, p, v)
    lib.gluLoadSamplingMatrices(n, (ctypes.c_float * 16)(*MODEL), (ctypes.c_float * 16)(*PROJ),
                                (ctypes.c_int * 4)(*VIEWPORT))
    for which, cb in zip((GLU.GLU_NURBS_BEGIN, GLU.GLU_NURBS_VERTEX, GLU.GLU_NURBS_END), cbs,
                         strict=True):
        lib.gluNurbsCallback(n, which, ctypes.cast(cb, ctypes.c_void_p))
    arrs = [_floats(knots), _floats(ctl)]
    lib.gluBeginCurve(n)
    lib.gluNurbsCurve(n, len(knots), arrs[0], stride, arrs[1], order, ty)
    lib.gluEndCurve(n)
    lib.gluDeleteNurbsRenderer(n)
    return ev


def curve_phong(knots, stride, ctl, order, ty, props):
    ev: list = []
    r = _nurbs.Renderer()
    r.set_property(GLU.GLU_NURBS_MODE, GLU.GLU_NURBS_TESSELLATOR)
    r.set_property(GLU.GLU_AUTO_LOAD_MATRIX, 0)
    for p, v in props:
        r.set_property(p, v)
    r.load_sampling_matrices(MODEL, PROJ, VIEWPORT)
    r.tess_callbacks = {
        "begin": lambda t: ev.append(("begin", int(t))),
        "vertex": lambda p: ev.append(("vertex",) + tuple(np.float32(x) for x in p[:3])),
        "end": lambda: ev.append(("end",))}
    gl = _NoGL()
    r.begin_curve(gl)
    r.curve(gl, knots, stride, np.asarray(ctl, np.float32), order, ty)
    r.end_curve(gl)
    return ev


CURVE_KNOTS = [0, 0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1, 1]
CURVE_CTL = [c for i in range(7) for c in (i - 3.0, (i % 3) - 1.0, 0.5 * i)]


@pytest.mark.parametrize("props", [
    [], [(TOL, 10.0)], [(TOL, 2.0)], [(TOL, 3.0), (GLU.GLU_U_STEP, 20)],
    [(GLU.GLU_SAMPLING_METHOD, GLU.GLU_DOMAIN_DISTANCE), (GLU.GLU_U_STEP, 7)],
    [(GLU.GLU_SAMPLING_METHOD, GLU.GLU_PARAMETRIC_ERROR), (GLU.GLU_PARAMETRIC_TOLERANCE, 0.05)],
], ids=["default", "tol10", "tol2", "subdivided", "domain", "parametric"])
def test_curves_match_libglu(props):
    ours = curve_phong(CURVE_KNOTS, 3, CURVE_CTL, 4, 0x0D97, props)   # GL_MAP1_VERTEX_3
    assert ours == curve_libglu(CURVE_KNOTS, 3, CURVE_CTL, 4, 0x0D97, props)
    assert ours[0] == ("begin", 3)                                    # GL_LINE_STRIP
