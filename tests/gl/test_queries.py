"""Occlusion queries (phong.gl._queries) against Mesa llvmpipe: object management and
errors call for call, and GL_SAMPLES_PASSED over scenes of triangles, quads, points and
lines under depth test / depth mask / alpha test / scissor / blending, compared count for
count (docs/GL-SEMANTICS.md §25.5)."""

import numpy as np
import pytest

import phong.gl
from phong.gl import _missing
from phong.gl.GL import *

N = 40


def managed(GL):
    out = []

    def tr(name, *a):
        try:
            r = getattr(GL, name)(*a)
            err = int(GL.glGetError())
        except Exception as e:
            GL.glGetError()
            r, err = None, int(getattr(e, "err", -1))
        out.append((name, err, None if r is None else np.asarray(r).tolist()))

    SP = GL.GL_SAMPLES_PASSED
    tr("glGenQueries", 1), tr("glGenQueries", 3), tr("glIsQuery", 1), tr("glIsQuery", 9)
    tr("glGetQueryiv", SP, GL.GL_QUERY_COUNTER_BITS), tr("glGetQueryiv", SP, GL.GL_CURRENT_QUERY)
    tr("glBeginQuery", SP, 0), tr("glBeginQuery", SP, 1), tr("glIsQuery", 1)
    tr("glGetQueryiv", SP, GL.GL_CURRENT_QUERY), tr("glBeginQuery", SP, 2)
    tr("glGetQueryObjectiv", 1, GL.GL_QUERY_RESULT), tr("glEndQuery", SP), tr("glEndQuery", SP)
    tr("glGetQueryObjectiv", 1, GL.GL_QUERY_RESULT)
    tr("glGetQueryObjectuiv", 1, GL.GL_QUERY_RESULT_AVAILABLE)
    tr("glGetQueryObjectiv", 2, GL.GL_QUERY_RESULT), tr("glGetQueryObjectiv", 77, GL.GL_QUERY_RESULT)
    tr("glGetQueryObjectiv", 1, GL.GL_TEXTURE_2D), tr("glGetQueryiv", GL.GL_TEXTURE_2D,
                                                       GL.GL_CURRENT_QUERY)
    tr("glGetQueryiv", SP, GL.GL_TEXTURE_2D), tr("glBeginQuery", GL.GL_TEXTURE_2D, 3)
    tr("glBeginQuery", SP, 50), tr("glIsQuery", 50), tr("glEndQuery", SP)
    tr("glBeginQuery", SP, 3), tr("glDeleteQueries", 1, [3])
    tr("glGetQueryiv", SP, GL.GL_CURRENT_QUERY), tr("glEndQuery", SP), tr("glIsQuery", 3)
    tr("glDeleteQueries", 2, [1, 99]), tr("glIsQuery", 1), tr("glGenQueries", 2)
    tr("glDeleteQueries", -1, [1])
    tr("glNewList", 1, GL.GL_COMPILE), tr("glBeginQuery", SP, 2), tr("glEndList")
    tr("glGetQueryiv", SP, GL.GL_CURRENT_QUERY), tr("glCallList", 1)
    tr("glGetQueryiv", SP, GL.GL_CURRENT_QUERY), tr("glEndQuery", SP)
    tr("glGetQueryObjectiv", 2, GL.GL_QUERY_RESULT)
    return out


def test_objects_and_errors_as_mesa(on_both):
    ours, theirs = on_both(managed)
    assert ours == theirs


def _tri(GL, pts, z, col):
    GL.glColor4f(*col)
    GL.glBegin(GL.GL_TRIANGLES)
    for x, y in pts:
        GL.glVertex3f(x, y, z)
    GL.glEnd()


def scene(GL, variant):
    """Draws with queries around them; the results of every query, in order."""
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0, N, 0, N, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glEnable(GL.GL_DEPTH_TEST)
    rng = np.random.default_rng(variant)
    q = [int(x) for x in np.asarray(GL.glGenQueries(6)).reshape(-1)]
    results = []
    # 0: a big occluder, counted whole
    GL.glBeginQuery(GL.GL_SAMPLES_PASSED, q[0])
    _tri(GL, [(2, 2), (38, 3), (20, 37)], 0.2, (0.5, 0.5, 0.5, 1))
    GL.glEndQuery(GL.GL_SAMPLES_PASSED)
    # 1: random triangles behind and in front of it, some state changes inside
    GL.glBeginQuery(GL.GL_SAMPLES_PASSED, q[1])
    for i in range(12):
        p = rng.uniform(-5, N + 5, (3, 2))
        z = float(rng.uniform(-0.9, 0.9))
        if i == 4:
            GL.glDepthMask(GL.GL_FALSE)
        if i == 6:
            GL.glEnable(GL.GL_BLEND)
            GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
        if i == 8:
            GL.glDepthMask(GL.GL_TRUE)
            GL.glDepthFunc(GL.GL_LEQUAL)
        _tri(GL, p, z, (*rng.uniform(0, 1, 3), float(rng.uniform(0.2, 1))))
    GL.glEndQuery(GL.GL_SAMPLES_PASSED)
    GL.glDisable(GL.GL_BLEND)
    # 2: alpha test and scissor
    GL.glBeginQuery(GL.GL_SAMPLES_PASSED, q[2])
    GL.glEnable(GL.GL_ALPHA_TEST)
    GL.glAlphaFunc(GL.GL_GREATER, 0.5)
    GL.glBegin(GL.GL_QUADS)
    for x, y, a in ((0, 0, 0.2), (N, 0, 0.9), (N, N, 0.9), (0, N, 0.2)):
        GL.glColor4f(1, 1, 1, a)
        GL.glVertex3f(x, y, -0.95)
    GL.glEnd()
    GL.glDisable(GL.GL_ALPHA_TEST)
    GL.glEnable(GL.GL_SCISSOR_TEST)
    GL.glScissor(5, 7, 20, 13)
    _tri(GL, [(0, 0), (N, 0), (0, N)], -0.99, (1, 0, 0, 1))
    GL.glDisable(GL.GL_SCISSOR_TEST)
    GL.glEndQuery(GL.GL_SAMPLES_PASSED)
    # 3: points and lines of several sizes, depth test off for some
    GL.glBeginQuery(GL.GL_SAMPLES_PASSED, q[3])
    for size in (1.0, 3.0, 6.0):
        GL.glPointSize(size)
        GL.glLineWidth(size)
        GL.glBegin(GL.GL_POINTS)
        for x, y in rng.uniform(0, N, (5, 2)):
            GL.glVertex3f(float(x), float(y), float(rng.uniform(-1, 1)))
        GL.glEnd()
        GL.glBegin(GL.GL_LINES)
        for x, y in rng.uniform(0, N, (4, 2)):
            GL.glVertex3f(float(x), float(y), float(rng.uniform(-1, 1)))
        GL.glEnd()
        if size == 3.0:
            GL.glDisable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEndQuery(GL.GL_SAMPLES_PASSED)
    # 4: nothing drawn; 5: everything behind (GL_LESS at the same depth)
    GL.glBeginQuery(GL.GL_SAMPLES_PASSED, q[4])
    GL.glEndQuery(GL.GL_SAMPLES_PASSED)
    GL.glDepthFunc(GL.GL_LESS)
    GL.glBeginQuery(GL.GL_SAMPLES_PASSED, q[5])
    _tri(GL, [(2, 2), (38, 3), (20, 37)], 0.95, (0, 1, 0, 1))
    GL.glEndQuery(GL.GL_SAMPLES_PASSED)
    for name in q:
        results.append(int(GL.glGetQueryObjectuiv(name, GL.GL_QUERY_RESULT)))
    return results


@pytest.mark.parametrize("variant", range(6))
def test_samples_passed_as_mesa(variant):
    from phong.reference import mesa

    ok, why = mesa.available()
    if not ok:
        pytest.fail(f"Mesa llvmpipe reference unavailable: {why}", pytrace=False)
    got = {}
    ref_img, _ = mesa.MesaReference(N, N).render(
        lambda GL, GLU, GLUT: got.update(r=scene(GL, variant)))
    ctx = phong.gl.Context(N, N)
    ours = scene(phong.gl.GL, variant)
    assert ours == got["r"]
    assert np.array_equal(ctx.read_rgba()[::-1], ref_img)   # the real draws are unchanged


def test_stencil_tested_query_warns():
    phong.gl.Context(32, 32, stencil=True)
    q = int(np.asarray(glGenQueries(1)).reshape(-1)[0])
    glEnable(GL_STENCIL_TEST)
    glBeginQuery(GL_SAMPLES_PASSED, q)
    glBegin(GL_TRIANGLES)
    for v in ((-1, -1), (1, -1), (0, 1)):
        glVertex2f(*v)
    glEnd()
    with pytest.warns(_missing.NoEffectWarning, match="occlusion query"):
        glEndQuery(GL_SAMPLES_PASSED)
