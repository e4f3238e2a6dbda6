"""Feedback mode (phong.gl._feedback) against Mesa llvmpipe, value for value: every buffer
type, every primitive mode, lit and unlit, clipped and not, culling, two-sided lighting,
user clip planes, the raster-position tokens, glPassThrough, overflow; and the GL errors."""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import phong.gl
from phong.gl import Context
from phong.gl import _feedback as fb
from phong.gl.GL import *

W, H = 100, 80
TYPES = ["GL_2D", "GL_3D", "GL_3D_COLOR", "GL_3D_COLOR_TEXTURE", "GL_4D_COLOR_TEXTURE"]
MODES = [("GL_POINTS", 6), ("GL_LINES", 6), ("GL_LINE_STRIP", 5), ("GL_LINE_LOOP", 5),
         ("GL_TRIANGLES", 6), ("GL_TRIANGLE_STRIP", 6), ("GL_TRIANGLE_FAN", 6),
         ("GL_QUADS", 4), ("GL_QUAD_STRIP", 6), ("GL_POLYGON", 6)]
V = [(-0.8, -0.6, 0.1), (0.6, -0.7, -0.2), (0.7, 0.5, 0.3), (-0.3, 0.8, 0.0),
     (-0.9, 0.1, 0.5), (0.0, -0.9, -0.4)]


@pytest.fixture
def feedback_both():
    """``run(draw, type)``: (phong buffer, Mesa buffer, phong records, Mesa records)."""
    from phong.reference import mesa

    ok, why = mesa.available()
    if not ok:
        pytest.fail(f"Mesa llvmpipe reference unavailable: {why}", pytrace=False)

    def run(draw, typ, size=1200):
        from phong.gl import GL as PG

        Context(W, H)
        buf = PG.glFeedbackBuffer(size, getattr(PG, typ))
        PG.glRenderMode(PG.GL_FEEDBACK)
        draw(PG)
        ours_rec = PG.glRenderMode(PG.GL_RENDER)
        ours = np.array(buf, np.float32)
        gl = mesa.modules()[0]
        with mesa.MesaSession(W, H):
            b2 = gl.glFeedbackBuffer(size, getattr(gl, typ))
            gl.glRenderMode(gl.GL_FEEDBACK)
            draw(gl)
            theirs_rec = gl.glRenderMode(gl.GL_RENDER)
            theirs = np.array(b2, np.float32)
        return ours, theirs, ours_rec, theirs_rec

    return run


def scene(GL, mode, n, lit=False, scale=1.0, cull=False, two_side=False, plane=False,
          pmode=None, edge=False):
    if lit:
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, int(two_side))
        GL.glMaterialfv(GL.GL_BACK, GL.GL_DIFFUSE, [0.1, 0.9, 0.2, 1.0])
    if cull:
        GL.glEnable(GL.GL_CULL_FACE)
    if pmode is not None:   # (front, back)
        GL.glPolygonMode(GL.GL_FRONT, getattr(GL, pmode[0]))
        GL.glPolygonMode(GL.GL_BACK, getattr(GL, pmode[1]))
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-0.6, 0.6, -0.5, 0.5, 1, 10)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0, 0, -2.5)
    if plane:
        GL.glClipPlane(GL.GL_CLIP_PLANE0, [1.0, 0.3, 0.0, 0.2])
        GL.glEnable(GL.GL_CLIP_PLANE0)
    GL.glRotatef(20, 1, 1, 0)
    GL.glBegin(mode)
    for i in range(n):
        x, y, z = V[i]
        GL.glColor4f(i / 10, 0.5, 1 - i / 10, 1 - i / 20)
        GL.glNormal3f(x, y, 1)
        GL.glTexCoord2f(x, y)
        if edge:
            GL.glEdgeFlag(i % 3 != 1)
        GL.glVertex3f(x * scale, y * scale, z)
    GL.glEnd()
    GL.glPassThrough(3.5)


def _tokens(records):
    return [int(r[0]) for r in records]


def _check(ours, theirs, ours_rec, theirs_rec, exact):
    assert _tokens(ours_rec) == _tokens(theirs_rec)
    assert [len(r) for r in ours_rec] == [len(r) for r in theirs_rec]
    if exact:
        np.testing.assert_array_equal(ours, theirs)
    else:   # lit colours: float64 vs float32 lighting; clipper-made vertices: a few ulps
        np.testing.assert_allclose(ours, theirs, rtol=0, atol=1e-5)


@pytest.mark.parametrize("typ", TYPES)
@pytest.mark.parametrize("mode, n", MODES, ids=[m for m, _ in MODES])
@pytest.mark.parametrize("lit, scale", [(False, 1.0), (False, 1.8), (True, 1.0), (True, 1.8)],
                         ids=["unlit", "unlit-clipped", "lit", "lit-clipped"])
def test_primitives_match_mesa(feedback_both, typ, mode, n, lit, scale):
    out = feedback_both(lambda G: scene(G, getattr(G, mode), n, lit, scale), typ)
    _check(*out, exact=not lit and scale == 1.0)


@pytest.mark.parametrize("kw", [dict(cull=True), dict(lit=True, two_side=True),
                                dict(plane=True), dict(plane=True, lit=True, scale=1.5)],
                         ids=["cull", "two-side", "clip-plane", "clip-plane-lit"])
@pytest.mark.parametrize("mode, n", [("GL_TRIANGLE_STRIP", 6), ("GL_LINE_LOOP", 5),
                                     ("GL_POINTS", 6)])
def test_culling_two_side_and_clip_planes(feedback_both, kw, mode, n):
    out = feedback_both(lambda G: scene(G, getattr(G, mode), n, **kw), "GL_3D_COLOR")
    _check(*out, exact=not kw.get("lit") and not kw.get("plane"))


_POLY_MODES = [("GL_LINE", "GL_LINE"), ("GL_POINT", "GL_POINT"), ("GL_LINE", "GL_FILL"),
               ("GL_FILL", "GL_POINT")]


@pytest.mark.parametrize("pmode", _POLY_MODES, ids=["-".join(m) for m in _POLY_MODES])
@pytest.mark.parametrize("mode, n", [m for m in MODES if m[0] not in
                                     ("GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP")],
                         ids=lambda v: str(v))
@pytest.mark.parametrize("kw", [{}, dict(edge=True), dict(scale=1.8), dict(cull=True)],
                         ids=["plain", "edge-flags", "clipped", "cull"])
def test_polygon_modes_match_mesa(feedback_both, pmode, mode, n, kw):
    """glPolygonMode GL_LINE / GL_POINT in feedback: the unfilled stage's edges and
    points, GL_LINE_RESET_TOKEN at each polygon's first edge."""
    out = feedback_both(lambda G: scene(G, getattr(G, mode), n, pmode=pmode, **kw),
                        "GL_3D_COLOR")
    if kw.get("edge"):
        # Mesa 22.3 writes no unfilled edge or point at all once glEdgeFlag is given per
        # vertex (its feedback stage reads every edge flag as 0; docs/GL-SEMANTICS.md §17);
        # phong keeps the spec's: the edges and points whose flag is set, a subset of
        # those without flags
        ours, theirs, ours_rec, theirs_rec = out
        filled = [t for t in _tokens(ours_rec) if t == GL_POLYGON_TOKEN]
        assert [t for t in _tokens(theirs_rec) if t != GL_PASS_THROUGH_TOKEN] == filled
        plain = feedback_both(lambda G: scene(G, getattr(G, mode), n, pmode=pmode),
                              "GL_3D_COLOR")[2]
        key = [_rec_key(r) for r in plain]
        assert all(_rec_key(r) in key for r in ours_rec)
        return
    _check(*out, exact=kw.get("scale", 1.0) == 1.0)


def _rec_key(r):
    if int(r[0]) == GL_PASS_THROUGH_TOKEN:
        return (int(r[0]), float(r[1]))
    return (int(r[0]) if int(r[0]) != GL_LINE_RESET_TOKEN else int(GL_LINE_TOKEN),
            tuple(tuple(np.asarray(v.vertex).tolist()) for v in r[1:]))


def raster_tokens(GL):
    GL.glColor3f(0.25, 0.5, 0.75)
    GL.glRasterPos3f(0.1, -0.2, 0.3)
    GL.glBitmap(8, 1, 0, 0, 3, 2, bytes([0xFF]))
    GL.glDrawPixels(2, 2, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, bytes(16))
    GL.glCopyPixels(0, 0, 2, 2, GL.GL_COLOR)
    GL.glRasterPos3f(5.0, 0.0, 0.0)              # invalid: no tokens
    GL.glBitmap(8, 1, 0, 0, 3, 2, bytes([0xFF]))
    GL.glPassThrough(-2.0)
    GL.glWindowPos2f(10.5, 20.25)
    GL.glBitmap(0, 0, 0, 0, 1, 1, None)


@pytest.mark.parametrize("typ", TYPES)
def test_raster_position_tokens_match_mesa(feedback_both, typ):
    _check(*feedback_both(raster_tokens, typ), exact=True)


def test_records_as_pyopengl(feedback_both):
    ours, theirs, ours_rec, theirs_rec = feedback_both(
        lambda G: scene(G, G.GL_QUADS, 4), "GL_3D_COLOR_TEXTURE")
    assert len(ours_rec) == 3
    for a, b in zip(ours_rec, theirs_rec, strict=True):
        assert int(a[0]) == int(b[0])
        if int(a[0]) == GL_PASS_THROUGH_TOKEN:
            assert a[1] == b[1] == 3.5
            continue
        for va, vb in zip(a[1:], b[1:], strict=True):
            for name in ("vertex", "color", "texture"):
                np.testing.assert_array_equal(np.asarray(getattr(va, name)),
                                              np.asarray(getattr(vb, name)))


def test_overflow_and_errors():
    Context(8, 8)
    assert glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE) == 0
    with pytest.raises(phong.gl.GLError) as e:
        glRenderMode(GL_FEEDBACK)                   # no buffer
    assert e.value.err == GL_INVALID_OPERATION
    with pytest.raises(phong.gl.GLError) as e:
        glFeedbackBuffer(10, GL_RGBA)
    assert e.value.err == GL_INVALID_ENUM
    with pytest.raises(phong.gl.GLError) as e:
        glFeedbackBuffer(-1, GL_3D)
    assert e.value.err == GL_INVALID_VALUE
    buf = glFeedbackBuffer(5, GL_3D)
    assert glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE) == GL_3D
    glRenderMode(GL_FEEDBACK)
    with pytest.raises(phong.gl.GLError) as e:
        glFeedbackBuffer(10, GL_3D)                  # not in feedback mode
    assert e.value.err == GL_INVALID_OPERATION
    glBegin(GL_POINTS)
    glVertex2f(0, 0)
    glVertex2f(0.5, 0)
    glEnd()
    with pytest.raises(phong.gl.GLError) as e:      # 8 values, 5 fit: −1, as PyOpenGL
        glRenderMode(GL_RENDER)
    assert e.value.err == GL_STACK_OVERFLOW
    assert buf.tolist() == [GL_POINT_TOKEN, 4.0, 4.0, 0.5, GL_POINT_TOKEN]
    assert glRenderMode(GL_RENDER) == 0
    glPassThrough(1.0)                               # outside feedback: nothing
    assert fb.state(phong.gl._context.current()).count == 0


_PRIMS = st.lists(st.tuples(st.sampled_from([m for m, _ in MODES]),
                            st.lists(st.tuples(*[st.floats(-2, 2, width=32)] * 3,
                                               *[st.floats(0, 1, width=32)] * 3),
                                     min_size=1, max_size=7)),
                  min_size=1, max_size=4)


@settings(max_examples=60, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(prims=_PRIMS, typ=st.sampled_from(TYPES), cull=st.booleans())
def test_random_unlit_primitives_match_mesa(feedback_both, prims, typ, cull):
    def draw(GL):
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        GL.glOrtho(-1.5, 1.5, -1.2, 1.2, -1.5, 1.5)
        if cull:
            GL.glEnable(GL.GL_CULL_FACE)
        for mode, verts in prims:
            GL.glBegin(getattr(GL, mode))
            for x, y, z, r, g, b in verts:
                GL.glColor3f(r, g, b)
                GL.glTexCoord2f(r, g)
                # with culling, inside the view volume: llvmpipe culls a triangle that
                # needs clipping on mixed coordinates (docs/GL-SEMANTICS.md §17)
                k = 0.55 if cull else 1.0
                GL.glVertex3f(x * k, y * k, z * k)
            GL.glEnd()

    ours, theirs, ours_rec, theirs_rec = feedback_both(draw, typ, size=4000)
    assert _tokens(ours_rec) == _tokens(theirs_rec)
    np.testing.assert_allclose(ours, theirs, rtol=0, atol=1e-5)
