"""Points and lines (GL 2.1 §3.4-§3.5) against Mesa llvmpipe and hand-worked pixels.

docs/GL-SEMANTICS.md §13 has the rules measured here: llvmpipe's diamond-exit line
ends, whole-pixel widths and point sizes (halves of a size rounded down), attributes
interpolated along the major axis, clipping by Mesa's draw module.
"""

import numpy as np
import pytest

import phong.gl
from phong.gl import GL as PG

W = 64


def _ortho(GL, w=W, h=W):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0, w, 0, h, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()


def _random_prims(mode, n, size, seed, grid=None, flat=False, w=W):
    """n vertices in [-4, w + 4]² (rounded to 1/grid when given), a colour each."""
    rng = np.random.default_rng(seed)
    P = rng.uniform(-4, w + 4, (n, 2))
    if grid:
        P = np.round(P * grid) / grid
    C = rng.uniform(0.2, 1, (n, 3))

    def draw(GL):
        _ortho(GL, w, w)
        GL.glShadeModel(GL.GL_FLAT if flat else GL.GL_SMOOTH)
        GL.glLineWidth(size)
        GL.glPointSize(size)
        GL.glBegin(mode)
        for p, c in zip(P, C, strict=True):
            GL.glColor3f(*c)
            GL.glVertex2f(*p)
        GL.glEnd()
    return draw


def _compare(ours, theirs, min_drawn=20):
    drawn = theirs[..., :3].any(-1)
    assert drawn.sum() >= min_drawn
    np.testing.assert_array_equal(ours[..., :3].any(-1), drawn)   # coverage: exact
    assert np.abs(ours.astype(int) - theirs.astype(int)).max() <= 1


@pytest.mark.parametrize("mode", [PG.GL_LINES, PG.GL_LINE_STRIP, PG.GL_LINE_LOOP])
@pytest.mark.parametrize("width", [1, 2, 3, 2.5, 6])
@pytest.mark.parametrize("grid", [None, 2, 4])
def test_lines_match_mesa(both, mode, width, grid):
    """Random segments, off-grid and on half / quarter pixels (the diamond-exit ties)."""
    _compare(*both(_random_prims(mode, 24, width, 7, grid), W, W))


@pytest.mark.parametrize("size", [1, 1.5, 2, 2.5, 3, 4, 7])
@pytest.mark.parametrize("grid", [None, 2])
def test_points_match_mesa(both, size, grid):
    _compare(*both(_random_prims(PG.GL_POINTS, 60, size, 3, grid), W, W))


@pytest.mark.parametrize("mode", [PG.GL_LINE_STRIP, PG.GL_POINTS])
def test_flat_lines_and_points_match_mesa(both, mode):
    """GL_FLAT: a segment takes its second vertex's colour (Table 2.2)."""
    _compare(*both(_random_prims(mode, 30, 2, 11, flat=True), W, W))


def _lit_scene(mode, flat=False, width=1.0):
    """Lit segments in perspective, crossing the near plane and the viewport's edges, over
    a lit quad they cross in depth."""
    rng = np.random.default_rng(5)
    P = rng.uniform(-1.6, 1.6, (40, 3))
    P[:, 2] = rng.uniform(-4.5, 0.5, 40)       # some beyond the near plane (z_e > -1)
    N = rng.normal(size=(40, 3))

    def draw(GL):
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        GL.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 8.0)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1, 2, 2, 0))
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, (1, 1, 1, 1))
        GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 20)
        GL.glShadeModel(GL.GL_FLAT if flat else GL.GL_SMOOTH)
        GL.glBegin(GL.GL_QUADS)
        GL.glNormal3f(0, 0.3, 1)
        for x, y in ((-2, -2), (2, -2), (2, 2), (-2, 2)):
            GL.glVertex3f(x, y, -3 - 0.4 * x)
        GL.glEnd()
        GL.glLineWidth(width)
        GL.glPointSize(width)
        GL.glBegin(mode)
        for p, n in zip(P, N, strict=True):
            GL.glNormal3f(*n)
            GL.glVertex3f(*p)
        GL.glEnd()
    return draw


@pytest.mark.parametrize("mode,flat,width", [
    (PG.GL_LINES, False, 1), (PG.GL_LINE_STRIP, False, 3), (PG.GL_LINE_LOOP, True, 1),
    (PG.GL_POINTS, False, 3)])
def test_lit_clipped_depth_tested_match_mesa(both, mode, flat, width):
    """Lit with their normals, perspective-correct colours, clipped by the near plane and
    the viewport, depth-tested against a lit quad."""
    _compare(*both(_lit_scene(mode, flat, width), W, W), min_drawn=200)


# ---------------------------------------------------------------------------
# Hand-worked pixels (docs/GL-SEMANTICS.md §13).


def _covered(draw, w=16):
    ctx = phong.gl.Context(w, w)
    draw(PG)
    return ctx.read_rgba()[::-1][..., :3].any(-1)   # row 0 = bottom


def test_diamond_exit_ends():
    """A horizontal segment from pixel centre (1.5, 1.5) to (14.5, 1.5): the start's diamond
    holds the vertex (drawn), the end's too (not drawn): columns 1..13."""
    def draw(GL):
        _ortho(GL, 16, 16)
        GL.glBegin(GL.GL_LINES)
        GL.glVertex2f(1.5, 1.5)
        GL.glVertex2f(14.5, 1.5)
        GL.glEnd()
    cov = _covered(draw)
    assert np.flatnonzero(cov[1]).tolist() == list(range(1, 14))
    assert cov.sum() == 13


def test_wide_line_and_point_sizes():
    """Width 3 covers 3 rows centred on the line; size 2.5 draws as 2 (halves down), an even
    size centred on the nearest pixel corner."""
    def draw(GL):
        _ortho(GL, 16, 16)
        GL.glLineWidth(3)
        GL.glBegin(GL.GL_LINES)
        GL.glVertex2f(2.5, 8.5)
        GL.glVertex2f(12.5, 8.5)
        GL.glEnd()
        GL.glPointSize(2.5)
        GL.glBegin(GL.GL_POINTS)
        GL.glVertex2f(4.2, 2.9)
        GL.glEnd()
    cov = _covered(draw)
    assert [np.flatnonzero(cov[y]).tolist() for y in (7, 8, 9)] == [list(range(2, 12))] * 3
    assert np.argwhere(cov[:6]).tolist() == [[2, 3], [2, 4], [3, 3], [3, 4]]


def test_width_and_size_state():
    """glGet returns the value set, unclamped; ≤ 0 is GL_INVALID_VALUE (Mesa's rules)."""
    phong.gl.Context(8, 8)
    PG.glLineWidth(300.0)
    PG.glPointSize(0.25)
    assert PG.glGetFloatv(PG.GL_LINE_WIDTH) == 300.0
    assert PG.glGetFloatv(PG.GL_POINT_SIZE) == 0.25
    for fn in (PG.glLineWidth, PG.glPointSize):
        with pytest.raises(PG.GLError) as e:
            fn(0.0)
        assert e.value.err == PG.GL_INVALID_VALUE
    assert PG.glGetFloatv(PG.GL_LINE_WIDTH) == 300.0
    assert list(PG.glGetFloatv(PG.GL_ALIASED_LINE_WIDTH_RANGE)) == [1.0, 255.0]
    PG.glPushAttrib(PG.GL_LINE_BIT | PG.GL_POINT_BIT)
    PG.glLineWidth(2.0)
    PG.glPointSize(3.0)
    PG.glPopAttrib()
    assert PG.glGetFloatv(PG.GL_LINE_WIDTH) == 300.0
    assert PG.glGetFloatv(PG.GL_POINT_SIZE) == 0.25


# ---------------------------------------------------------------------------
# Polygon modes (§3.6.4) and user clip planes (§2.12) against Mesa.


def _lit_mesh(GL, mode=None):
    """A lit, perspective sphere-ish patch of quads with two-sided lighting (back faces
    visible at the rim), the kind a wireframe overlay draws."""
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0, 0, -3)
    GL.glRotatef(35, 1, 0.4, 0)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, 1)
    GL.glMaterialfv(GL.GL_BACK, GL.GL_DIFFUSE, (0.9, 0.2, 0.1, 1))
    n = 7
    u = np.linspace(-1.1, 1.1, n)
    for i in range(n - 1):
        GL.glBegin(mode if mode is not None else GL.GL_QUAD_STRIP)
        for j in range(n):
            for x in (u[i], u[i + 1]):
                y = u[j]
                z = 0.5 * (x * x - y * y)
                GL.glNormal3f(-x, y, 1)
                GL.glVertex3f(x, y, z)
        GL.glEnd()


@pytest.mark.parametrize("front,back", [
    (PG.GL_LINE, PG.GL_LINE), (PG.GL_POINT, PG.GL_POINT), (PG.GL_LINE, PG.GL_FILL)])
@pytest.mark.parametrize("flat", [False, True])
def test_polygon_mode_matches_mesa(both, front, back, flat):
    def draw(GL):
        GL.glPolygonMode(GL.GL_FRONT, front)
        GL.glPolygonMode(GL.GL_BACK, back)
        GL.glShadeModel(GL.GL_FLAT if flat else GL.GL_SMOOTH)
        GL.glPointSize(2)
        _lit_mesh(GL)
    _compare(*both(draw, W, W), min_drawn=150)


@pytest.mark.parametrize("mode", [PG.GL_TRIANGLES, PG.GL_TRIANGLE_FAN, PG.GL_POLYGON, PG.GL_QUADS])
def test_polygon_mode_decompositions_match_mesa(both, mode):
    """Which edges each primitive draws, and in which direction (the diamond-exit ends)."""
    rng = np.random.default_rng(int(mode) + 1)
    pts = rng.uniform(6, W - 6, (12, 2))
    if mode in (PG.GL_TRIANGLE_FAN, PG.GL_POLYGON):   # convex, counter-clockwise
        a = np.sort(rng.uniform(0, 2 * np.pi, 12))
        pts = W / 2 + np.stack([np.cos(a), np.sin(a)], 1) * rng.uniform(18, 28, (12, 1))

    def draw(GL):
        _ortho(GL)
        GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE)
        GL.glBegin(mode)
        for k, p in enumerate(pts):
            GL.glColor3f(0.3 + 0.05 * k, 1 - 0.05 * k, 0.5)
            GL.glVertex2f(*p)
        GL.glEnd()
    _compare(*both(draw, W, W))


def test_edge_flags_match_mesa(both):
    def draw(GL):
        _ortho(GL)
        GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE)
        GL.glBegin(GL.GL_TRIANGLES)
        for k, (x, y) in enumerate(((4, 4), (40, 6), (20, 44), (30, 30), (60, 34), (44, 60))):
            GL.glEdgeFlag(k % 2 == 0)
            GL.glVertex2f(x + 0.3, y + 0.6)
        GL.glEnd()
        GL.glEdgeFlag(GL.GL_TRUE)
    _compare(*both(draw, W, W))


@pytest.mark.parametrize("what", ["fill", "lines", "points", "line mode", "point mode"])
def test_clip_plane_matches_mesa(both, what):
    """Planes set under one modelview (eye space at the call) clip lit triangles, lines
    and points drawn under another."""
    def draw(GL):
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        GL.glRotatef(30, 0, 0, 1)
        GL.glClipPlane(GL.GL_CLIP_PLANE0, (1.0, 0.2, 0.0, 0.1))
        GL.glEnable(GL.GL_CLIP_PLANE0)
        GL.glClipPlane(GL.GL_CLIP_PLANE1, (0.0, -1.0, 0.3, 0.5))
        GL.glEnable(GL.GL_CLIP_PLANE1)
        if what == "fill":
            _lit_mesh(GL)
        elif what.endswith("mode"):   # the edges along the planes are drawn too
            GL.glPointSize(3)
            GL.glPolygonMode(GL.GL_FRONT_AND_BACK,
                             GL.GL_LINE if what == "line mode" else GL.GL_POINT)
            _lit_mesh(GL)
        else:
            GL.glPointSize(3)
            GL.glLineWidth(2)
            _lit_mesh(GL, GL.GL_LINE_STRIP if what == "lines" else GL.GL_POINTS)
    _compare(*both(draw, W, W), min_drawn=60)


def test_clip_plane_state_matches_mesa():
    from phong.reference import mesa

    def state(GL):
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        GL.glTranslatef(1, 2, 3)
        GL.glRotatef(90, 0, 1, 0)
        GL.glClipPlane(GL.GL_CLIP_PLANE2, (1.0, 0.0, 0.0, -1.0))
        GL.glLoadIdentity()
        return [np.asarray(GL.glGetClipPlane(GL.GL_CLIP_PLANE2 + k)).tolist() for k in (0, -2)]

    phong.gl.Context(8, 8)
    ours = state(PG)
    out = {}
    mesa.MesaReference(8, 8).render(lambda GL, GLU, GLUT: out.update(v=state(GL)))
    np.testing.assert_allclose(ours, out["v"], rtol=1e-6, atol=1e-6)
    assert ours[0] == pytest.approx([0, 0, -1, 2])   # (1, 0, 0, -1)·M⁻¹ for M = T·R_y(90°)


# ---------------------------------------------------------------------------
# Polygon offset (§3.6.5) at a 24-bit depth buffer, against Mesa.


def _offset_quads(GL, factor, units, mode=None):
    """Two overlapping quads at equal depth, the first tilted; the second is offset."""
    _ortho(GL, 16, 16)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_ALWAYS)
    if mode is not None:
        GL.glPolygonMode(GL.GL_FRONT_AND_BACK, mode)
    cap = {None: GL.GL_POLYGON_OFFSET_FILL, GL.GL_LINE: GL.GL_POLYGON_OFFSET_LINE,
           GL.GL_POINT: GL.GL_POLYGON_OFFSET_POINT}[mode]
    GL.glEnable(cap)
    GL.glPolygonOffset(factor, units)
    GL.glBegin(GL.GL_QUADS)
    for x, y in ((1, 1), (15, 1), (15, 15), (1, 15)):
        GL.glVertex3f(x + 0.25, y + 0.25, -0.2 + 0.01 * x + 0.003 * y)
    GL.glEnd()


def _depth(GL, w=16):
    return np.asarray(GL.glReadPixels(0, 0, w, w, GL.GL_DEPTH_COMPONENT, GL.GL_FLOAT),
                      np.float64).reshape(w, w)


@pytest.mark.parametrize("mode", [None, PG.GL_LINE, PG.GL_POINT])
@pytest.mark.parametrize("factor,units", [(0, 1), (0, 4), (1, 0), (2, 3), (-1, -2)])
def test_polygon_offset_depth_matches_mesa_24_bit(mode, factor, units):
    """The offset depth of filled, outlined and point-mode polygons: within one step of
    Mesa's 24-bit buffer (phong's buffer is float32, Mesa's rounds to 2⁻²⁴ steps)."""
    from phong.reference import mesa

    phong.gl.Context(16, 16)
    _offset_quads(PG, factor, units, mode)
    ours = _depth(PG)
    out = {}
    mesa.MesaReference(16, 16, depth_format="24").render(
        lambda GL, GLU, GLUT: (_offset_quads(GL, factor, units, mode), out.update(d=_depth(GL))))
    theirs = out["d"]
    drawn = theirs < 1
    np.testing.assert_array_equal(ours < 1, drawn)
    assert drawn.sum() >= (4 if mode == PG.GL_POINT else 20)
    assert np.abs(ours - theirs)[drawn].max() <= 1.5 / (1 << 24)
    assert PG.glGetFloatv(PG.GL_POLYGON_OFFSET_FACTOR) == factor
    assert PG.glGetFloatv(PG.GL_POLYGON_OFFSET_UNITS) == units


def test_offset_wire_overlay_matches_mesa_24_bit():
    """The hidden-line idiom: a lit mesh filled with glPolygonOffset(1, 1), its wireframe
    over it; compared with Mesa on a 24-bit depth buffer (a GLUT_DEPTH window)."""
    from phong.reference import mesa

    def draw(GL):
        GL.glEnable(GL.GL_POLYGON_OFFSET_FILL)
        GL.glPolygonOffset(1.0, 1.0)
        _lit_mesh(GL)
        GL.glDisable(GL.GL_POLYGON_OFFSET_FILL)
        GL.glDisable(GL.GL_LIGHTING)
        GL.glColor3f(0.1, 0.1, 0.1)
        GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE)
        n = 7
        u = np.linspace(-1.1, 1.1, n)
        for i in range(n - 1):
            GL.glBegin(GL.GL_QUAD_STRIP)
            for j in range(n):
                for x in (u[i], u[i + 1]):
                    GL.glVertex3f(x, u[j], 0.5 * (x * x - u[j] * u[j]))
            GL.glEnd()

    ctx = phong.gl.Context(W, W)
    draw(PG)
    ours = ctx.read_rgba()[::-1]
    theirs, _ = mesa.MesaReference(W, W, depth_format="24").render(
        lambda GL, GLU, GLUT: draw(GL))
    _compare(ours, theirs, min_drawn=500)
    assert (np.abs(theirs[..., :3].astype(int) - 25) <= 1).all(-1).sum() > 100   # the wire


@pytest.mark.parametrize("mode,smooth", [(PG.GL_LINES, False), (PG.GL_LINE_STRIP, False),
                                         (PG.GL_LINES, True), (PG.GL_LINE_STRIP, True)])
@pytest.mark.parametrize("factor,pattern", [(1, 0x0F0F), (3, 0xAAAA), (2, 0x1C47)])
def test_stipple_matches_mesa(both, mode, factor, pattern, smooth):
    """Stippled lines; smooth ones are measured by their euclidean length (smooth strips:
    their segments' sub-pixel last pieces, docs/GL-SEMANTICS.md §20.2)."""
    def draw(GL):
        if smooth:
            GL.glEnable(GL.GL_LINE_SMOOTH)
        GL.glEnable(GL.GL_LINE_STIPPLE)
        GL.glLineStipple(factor, pattern)
        _random_prims(mode, 16, 1, 21)(GL)
    _compare(*both(draw, W, W))


@pytest.mark.parametrize("size", [1, 2, 3, 5.5, 9])
def test_smooth_points_match_mesa(both, size):
    """GL_POINT_SMOOTH without blending: round points, the coverage in the alpha."""
    def draw(GL):
        GL.glEnable(GL.GL_POINT_SMOOTH)
        _random_prims(PG.GL_POINTS, 30, size, 4)(GL)
    _compare(*both(draw, W, W), min_drawn=30)


@pytest.mark.parametrize("mode,width", [(PG.GL_LINES, 1), (PG.GL_LINE_STRIP, 1),
                                        (PG.GL_LINES, 3), (PG.GL_LINES, 0.5)])
def test_smooth_lines_match_mesa(both, mode, width):
    """GL_LINE_SMOOTH without blending: the aaline stage's widened rectangle."""
    def draw(GL):
        GL.glEnable(GL.GL_LINE_SMOOTH)
        _random_prims(mode, 16, width, 9)(GL)
    _compare(*both(draw, W, W))


@pytest.mark.parametrize("prim,width", [(PG.GL_LINES, 1), (PG.GL_LINE_STRIP, 2.5),
                                        (PG.GL_LINES, 5), (PG.GL_POINTS, 4)])
@pytest.mark.parametrize("func", ["GL_ONE_MINUS_SRC_ALPHA", "GL_ONE"])
def test_smooth_lines_and_points_blend_like_mesa(both, prim, width, func):
    """GL_LINE_SMOOTH / GL_POINT_SMOOTH with blending (their usual use): the coverage
    multiplies the fragment's alpha before the blend (the ordered path), over a
    background drawn first. Source alphas within 1 of Mesa's, so the blended colours
    within 2 (an alpha one level off moves a channel by up to (src − dst)/255 + 1)."""
    def draw(GL):
        GL.glClearColor(0.2, 0.3, 0.5, 1.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        GL.glEnable(GL.GL_POINT_SMOOTH if prim == PG.GL_POINTS else GL.GL_LINE_SMOOTH)
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(GL.GL_SRC_ALPHA, getattr(GL, func))
        _random_prims(prim, 20, width, 13)(GL)
    ours, theirs = both(draw, W, W)
    assert (~np.all(theirs == (51, 76, 128, 255), axis=-1)).sum() >= 100
    # (a fragment whose coverage rounds its alpha to 0 on one side and 1/255 on the other
    # leaves the background there, or moves it by one level: within the bound)
    assert np.abs(ours.astype(int) - theirs.astype(int)).max() <= 2


@pytest.mark.parametrize("in_list", [False, True])
def test_edge_flag_array_matches_mesa(both, in_list):
    """glEdgeFlagPointer with glDrawArrays(GL_TRIANGLES), direct and in a display list; the
    current edge flag (false) for the glDrawElements(GL_QUADS) after it."""
    pos = np.array([(4, 4), (40, 6), (20, 44), (30, 30), (60, 34), (44, 60)], np.float32) + 0.3
    flags = np.array([1, 0, 1, 1, 1, 0], np.uint8)
    quad = np.array([(8, 50), (20, 50), (20, 60), (8, 60)], np.float32) + 0.4

    def draw(GL):
        _ortho(GL)
        GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glEnableClientState(GL.GL_EDGE_FLAG_ARRAY)
        GL.glVertexPointer(2, GL.GL_FLOAT, 0, pos)
        GL.glEdgeFlagPointer(0, flags)
        if in_list:
            GL.glNewList(1, GL.GL_COMPILE)
        GL.glDrawArrays(GL.GL_TRIANGLES, 0, 6)
        if in_list:
            GL.glEndList()
            GL.glCallList(1)
        GL.glDisableClientState(GL.GL_EDGE_FLAG_ARRAY)
        GL.glEdgeFlag(GL.GL_FALSE)
        GL.glVertexPointer(2, GL.GL_FLOAT, 0, quad)
        GL.glDrawElements(GL.GL_QUADS, 4, GL.GL_UNSIGNED_INT, np.arange(4, dtype=np.uint32))
        GL.glEdgeFlag(GL.GL_TRUE)
        GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    ours, theirs = both(draw, W, W)
    _compare(ours, theirs)
    assert not theirs[50:61, 8:21, :3].any()       # every edge flag false: no edge


def _state_and_errors(GL):
    """Error codes and queries of the point / line / polygon state calls."""
    def err(f):
        try:
            f()
        except Exception as e:
            return int(e.err)
        return int(GL.glGetError())

    out = [err(lambda: GL.glLineWidth(-1.0)), err(lambda: GL.glPointSize(0.0)),
           err(lambda: GL.glPolygonMode(GL.GL_FRONT, GL.GL_TRIANGLES)),
           err(lambda: GL.glPolygonMode(GL.GL_FRONT_LEFT, GL.GL_LINE)),
           err(lambda: GL.glClipPlane(GL.GL_CLIP_PLANE0 + 8, (1.0, 0.0, 0.0, 0.0))),
           err(lambda: GL.glGetClipPlane(GL.GL_LIGHT0))]
    GL.glPolygonMode(GL.GL_BACK, GL.GL_POINT)
    GL.glLineStipple(300, 0x12345)
    GL.glPolygonOffset(1.5, -2.0)
    GL.glLineWidth(2.5)
    GL.glPointSize(400.0)
    for q in (GL.GL_POLYGON_MODE, GL.GL_LINE_STIPPLE_REPEAT, GL.GL_LINE_STIPPLE_PATTERN,
              GL.GL_POLYGON_OFFSET_FACTOR, GL.GL_POLYGON_OFFSET_UNITS, GL.GL_LINE_WIDTH,
              GL.GL_POINT_SIZE, GL.GL_ALIASED_LINE_WIDTH_RANGE, GL.GL_ALIASED_POINT_SIZE_RANGE,
              GL.GL_MAX_CLIP_PLANES):
        out.append(np.asarray(GL.glGetFloatv(q)).tolist())
    GL.glBegin(GL.GL_LINES)
    GL.glLineWidth(3.0)
    out.append(err(GL.glEnd))
    out.append(np.asarray(GL.glGetFloatv(GL.GL_LINE_WIDTH)).tolist())
    return out


def test_state_and_errors_match_mesa():
    from phong.reference import mesa

    phong.gl.Context(8, 8)
    ours = _state_and_errors(PG)
    got = {}
    mesa.MesaReference(8, 8).render(lambda GL, GLU, GLUT: got.update(v=_state_and_errors(GL)))
    assert ours == got["v"]


def test_wide_primitives_drawn_beyond_a_sub_viewport(both):
    """llvmpipe draws a wide line or point whose centre is inside the view volume whole,
    beyond a sub-viewport's edges (to the framebuffer's)."""
    def draw(GL):
        GL.glViewport(16, 16, 32, 32)
        _ortho(GL, 32, 32)
        GL.glLineWidth(5)
        GL.glPointSize(7)
        GL.glBegin(GL.GL_LINES)
        GL.glColor3f(1, 1, 1)
        GL.glVertex2f(2.3, 1.2)
        GL.glVertex2f(28.7, 1.6)
        GL.glColor3f(0, 1, 0)
        GL.glVertex2f(-3, 10.5)
        GL.glVertex2f(10, 12.5)
        GL.glEnd()
        GL.glBegin(GL.GL_POINTS)
        GL.glColor3f(1, 0, 0)
        GL.glVertex2f(30.5, 30.2)
        GL.glEnd()
    ours, theirs = both(draw, W, W)
    _compare(ours, theirs)
    assert theirs[15, 20, :3].any() and theirs[49, 49, 0] > 0      # outside the viewport


@pytest.mark.parametrize("mode", [PG.GL_QUADS, PG.GL_QUAD_STRIP, PG.GL_TRIANGLE_STRIP])
@pytest.mark.parametrize("depth,cull", [(False, False), (True, False), (False, True)])
def test_mixed_fill_and_outline_order_matches_mesa(both, mode, depth, cull):
    """Front faces filled, back faces outlined: drawn triangle by triangle, as Mesa does
    (the later one shows where they meet), over self-intersecting quads; with the back
    faces culled, Mesa draws the front faces' mode alone (plain filled quads)."""
    rng = np.random.default_rng(5)
    n = 16
    P = np.stack([np.repeat(np.linspace(-0.8, 0.8, n // 2), 2), np.tile([-0.5, 0.5], n // 2)],
                 1) + rng.uniform(-0.05, 0.05, (n, 2))
    N = rng.normal(size=(n, 3)) + [0, 0, 2]

    def draw(GL):
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        if depth:
            GL.glEnable(GL.GL_DEPTH_TEST)
            GL.glDepthFunc(GL.GL_LEQUAL)
        if cull:   # the strips' triangles all face away: cull their other side
            GL.glEnable(GL.GL_CULL_FACE)
            GL.glCullFace(GL.GL_BACK if mode == GL.GL_QUADS else GL.GL_FRONT)
        GL.glPolygonMode(GL.GL_FRONT, GL.GL_FILL)
        GL.glPolygonMode(GL.GL_BACK, GL.GL_LINE)
        GL.glLineWidth(2)
        GL.glBegin(mode)
        for p, nrm in zip(P, N, strict=True):
            GL.glNormal3f(*nrm)
            GL.glVertex2f(*p)
        GL.glEnd()
    _compare(*both(draw, W, W))
