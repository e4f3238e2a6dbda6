"""The direct path of plain points and lines (phong.gl._prims, phong.pipeline.raster.prims)
against the general one (llvmpipe's quads through the triangle rasterizer, phong.gl._lines),
which tests/gl/test_lines.py and test_line_depth.py compare with Mesa: the colour and depth
buffers must be the same bit for bit, on random scenes (perspective and clipped lines,
wide lines and points, flat / smooth, lit with a separate specular colour, depth
functions and masks, viewports and depth ranges, vertices behind the eye or not finite).
"""

import numpy as np
import pytest

from phong.gl import GL, Context, _prims

MODES = (GL.GL_POINTS, GL.GL_LINES, GL.GL_LINE_STRIP, GL.GL_LINE_LOOP)
FUNCS = (GL.GL_LESS, GL.GL_LEQUAL, GL.GL_GREATER, GL.GL_ALWAYS, GL.GL_NOTEQUAL, GL.GL_EQUAL)


def _scene(seed: int, W: int, H: int):
    """A random program of several point / line draws (a list of callables on GL)."""
    rng = np.random.default_rng(seed)
    ops = []
    ortho = rng.random() < 0.3
    angle, axis = float(rng.uniform(0, 360)), rng.normal(size=3).tolist()

    def setup(GL):
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        if ortho:
            GL.glOrtho(-2, 2, -2, 2, -1, 10)
        else:
            GL.glFrustum(-1, 1, -1, 1, 1, 10)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        GL.glRotatef(angle, *axis)
        GL.glClearColor(0.1, 0.2, 0.3, 1.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
        GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 20.0)
        GL.glEnable(GL.GL_LIGHT0)

    ops.append(setup)
    for _ in range(int(rng.integers(2, 6))):
        mode = MODES[int(rng.integers(0, 4))]
        n = int(rng.integers(1, 120))
        P = rng.normal(size=(n, 3)) * [1.5, 1.5, 2.0] + ([0, 0, 0] if ortho else [0, 0, -4])
        w = np.ones((n, 1))
        if rng.random() < 0.3:    # some vertices behind the eye / with w < 0
            w[rng.random(n) < 0.1] = -0.5
        V = np.hstack([P, w])
        if rng.random() < 0.15:
            V[int(rng.integers(0, n))] = np.nan
        Nrm = rng.normal(size=(n, 3))
        Col = rng.uniform(-0.2, 1.2, size=(n, 4))
        st = dict(
            lit=rng.random() < 0.6, flat=rng.random() < 0.3, sep=rng.random() < 0.4,
            width=float(rng.choice([1.0, 1.0, 2.0, 3.5, 7.0, 0.3])),
            size=float(rng.choice([1.0, 1.0, 2.0, 2.5, 3.0, 6.0, 9.0])),
            func=FUNCS[int(rng.integers(0, len(FUNCS)))], mask=rng.random() < 0.8,
            test=rng.random() < 0.85,
            vp=((int(rng.integers(-10, W // 3)), int(rng.integers(-10, H // 3)),
                 int(rng.integers(W // 2, W + 20)), int(rng.integers(H // 2, H + 20)))
                if rng.random() < 0.3 else (0, 0, W, H)),
            dr=(float(rng.uniform(0, 0.4)), float(rng.uniform(0.6, 1))) if rng.random() < 0.3
            else (0.0, 1.0),
            immediate=rng.random() < 0.4)

        def draw(GL, mode=mode, V=V, Nrm=Nrm, Col=Col, st=st):
            (GL.glEnable if st["lit"] else GL.glDisable)(GL.GL_LIGHTING)
            GL.glShadeModel(GL.GL_FLAT if st["flat"] else GL.GL_SMOOTH)
            GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL,
                             GL.GL_SEPARATE_SPECULAR_COLOR if st["sep"] else GL.GL_SINGLE_COLOR)
            GL.glLineWidth(st["width"])
            GL.glPointSize(st["size"])
            GL.glDepthFunc(st["func"])
            GL.glDepthMask(st["mask"])
            (GL.glEnable if st["test"] else GL.glDisable)(GL.GL_DEPTH_TEST)
            GL.glViewport(*st["vp"])
            GL.glDepthRange(*st["dr"])
            if st["immediate"]:
                GL.glBegin(mode)
                for v, nv, c in zip(V, Nrm, Col, strict=True):
                    GL.glColor4f(*c.tolist())
                    GL.glNormal3f(*nv.tolist())
                    GL.glVertex4f(*v.tolist())
                GL.glEnd()
            else:
                GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
                GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
                GL.glEnableClientState(GL.GL_COLOR_ARRAY)
                GL.glVertexPointer(4, GL.GL_DOUBLE, 0, np.ascontiguousarray(V))
                GL.glNormalPointer(GL.GL_DOUBLE, 0, np.ascontiguousarray(Nrm))
                GL.glColorPointer(4, GL.GL_DOUBLE, 0, np.ascontiguousarray(Col))
                GL.glDrawArrays(mode, 0, V.shape[0])
                GL.glDisableClientState(GL.GL_COLOR_ARRAY)

        ops.append(draw)
    return ops


def _render(ops, W, H):
    ctx = Context(W, H)
    for op in ops:
        op(GL)
    return ctx.read_rgba(), ctx.read_depth(), ctx.color.copy()


@pytest.mark.parametrize("seed", range(60))
def test_direct_path_equals_quads(seed, monkeypatch):
    """Random point / line programs: the direct path's buffers = the general path's."""
    W, H = 96, 80
    ops = _scene(seed, W, H)
    calls = []
    real = _prims.draw

    def counted(*a):
        calls.append(1)
        return real(*a)

    monkeypatch.setattr(_prims, "draw", counted)
    direct = _render(ops, W, H)
    assert calls, "the direct path was not taken"
    monkeypatch.setattr(_prims, "eligible", lambda ctx, mode: False)
    general = _render(ops, W, H)
    np.testing.assert_array_equal(direct[0], general[0])
    assert direct[1].tobytes() == general[1].tobytes()     # depth, bit for bit
    assert direct[2].tobytes() == general[2].tobytes()     # float colour buffer


def test_direct_path_is_taken_only_when_plain():
    """Stipple, smoothing, user clip planes and per-fragment operations go the general way."""
    ctx = Context(8, 8)
    assert _prims.eligible(ctx, GL.GL_LINES) and _prims.eligible(ctx, GL.GL_POINTS)
    for cap in (GL.GL_LINE_STIPPLE, GL.GL_LINE_SMOOTH, GL.GL_BLEND, GL.GL_CLIP_PLANE0,
                GL.GL_FOG, GL.GL_SCISSOR_TEST):
        GL.glEnable(cap)
        assert not _prims.eligible(ctx, GL.GL_LINES), cap
        GL.glDisable(cap)
    GL.glEnable(GL.GL_POINT_SMOOTH)
    assert not _prims.eligible(ctx, GL.GL_POINTS) and _prims.eligible(ctx, GL.GL_LINES)
    GL.glDisable(GL.GL_POINT_SMOOTH)
    GL.glColorMask(True, False, True, True)
    assert not _prims.eligible(ctx, GL.GL_POINTS)


@pytest.mark.parametrize("seed", range(8))
def test_fallback_to_quads_equals_quads(seed, monkeypatch):
    """A pass the direct path gives back (a quad the rasterizer would clip: every quad,
    here) is drawn as the general path draws it."""
    W, H = 64, 48
    ops = _scene(seed, W, H)
    from phong.pipeline.raster import prims

    monkeypatch.setattr(prims, "UNSUPPORTED", prims.DRAWN)   # every drawn quad "needs clipping"
    back = _render(ops, W, H)
    monkeypatch.setattr(_prims, "eligible", lambda ctx, mode: False)
    general = _render(ops, W, H)
    np.testing.assert_array_equal(back[0], general[0])
    assert back[1].tobytes() == general[1].tobytes()
    assert back[2].tobytes() == general[2].tobytes()


@pytest.mark.parametrize("seed", range(12))
@pytest.mark.parametrize("threads", [2, 3])
def test_bands_and_shared_setup_equal_quads(seed, threads, monkeypatch):
    """Every batch set up by several threads in chunks and drawn in several bands
    (prims.run_setup_lines, run_draw: small thresholds here), as the general path draws it."""
    from phong.pipeline.raster import prims

    W, H = 96, 80
    ops = _scene(seed, W, H)
    monkeypatch.setattr(prims, "MIN_SHARE", 1)
    monkeypatch.setattr(prims, "SETUP_CHUNK", 3)
    monkeypatch.setattr(prims, "BAND_ROWS", 8)
    monkeypatch.setattr(prims, "n_threads", lambda: threads)
    bands = []
    real = prims.bin_bands

    def binned(status, qi, rows, nb):
        bands.append(nb)
        return real(status, qi, rows, nb)

    monkeypatch.setattr(prims, "bin_bands", binned)
    shared = _render(ops, W, H)
    assert max(bands) > threads
    monkeypatch.setattr(_prims, "eligible", lambda ctx, mode: False)
    general = _render(ops, W, H)
    np.testing.assert_array_equal(shared[0], general[0])
    assert shared[1].tobytes() == general[1].tobytes()
    assert shared[2].tobytes() == general[2].tobytes()
