"""GLU quadrics drawn as arrays (GL.primitive_arrays) equal the same calls made one by one.

The per-call stream (GLU._GLOut: glBegin, glNormal3f, glTexCoord2f, glVertex3f, glEnd)
is the one checked against libGLU (test_glu_styles.py); the array path must give the
same framebuffer bit for bit and leave the same current normal and texture coordinates.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from phong.gl import GL, GLU, _arrays
from phong.gl import _constants as C
from phong.gl._context import Context


def _scene(out_cls, draw, *, lit: bool, textured: bool, fog: bool, flat: bool, listed: bool):
    ctx = Context(40, 40)
    GL.glEnable(C.GL_DEPTH_TEST)
    GL.glMatrixMode(C.GL_PROJECTION)
    GLU.gluPerspective(40.0, 1.0, 1.0, 20.0)
    GL.glMatrixMode(C.GL_MODELVIEW)
    GL.glTranslatef(0.1, -0.2, -5.0)
    GL.glRotatef(35.0, 1.0, 0.4, 0.2)
    GL.glColor4f(0.3, 0.6, 0.9, 1.0)
    if flat:
        GL.glShadeModel(C.GL_FLAT)
    if lit:
        GL.glEnable(C.GL_LIGHTING)
        GL.glEnable(C.GL_LIGHT0)
        GL.glLightfv(C.GL_LIGHT0, C.GL_POSITION, (1.0, 2.0, 3.0, 1.0))
        GL.glMaterialfv(C.GL_FRONT, C.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
        GL.glMaterialf(C.GL_FRONT, C.GL_SHININESS, 20.0)
    if textured:
        img = (np.indices((8, 8)).sum(0) % 2 * 255).astype(np.uint8)
        rgba = np.stack([img, 255 - img, img, np.full_like(img, 255)], -1)
        GL.glTexImage2D(C.GL_TEXTURE_2D, 0, C.GL_RGBA, 8, 8, 0, C.GL_RGBA,
                        C.GL_UNSIGNED_BYTE, rgba)
        GL.glTexParameteri(C.GL_TEXTURE_2D, C.GL_TEXTURE_MIN_FILTER, C.GL_NEAREST)
        GL.glTexParameteri(C.GL_TEXTURE_2D, C.GL_TEXTURE_MAG_FILTER, C.GL_NEAREST)
        GL.glEnable(C.GL_TEXTURE_2D)
    if fog:
        GL.glEnable(C.GL_FOG)
        GL.glFogi(C.GL_FOG_COORD_SRC, C.GL_FOG_COORD)
        GL.glFogCoordf(3.0)
        GL.glFogf(C.GL_FOG_END, 8.0)
    orig = GLU._ArrayOut
    GLU._ArrayOut = out_cls
    try:
        if listed:
            GL.glNewList(1, C.GL_COMPILE)
            draw()
            GL.glEndList()
            GL.glCallList(1)
        else:
            draw()
    finally:
        GLU._ArrayOut = orig
    return (ctx.read_rgba().copy(), ctx.read_depth().copy(), ctx.current_normal,
            _arrays.state(ctx).texcoord.copy())


def _quadrics(style, normals, orientation, texture):
    def draw():
        q = GLU.gluNewQuadric()
        GLU.gluQuadricDrawStyle(q, style)
        GLU.gluQuadricNormals(q, normals)
        GLU.gluQuadricOrientation(q, orientation)
        GLU.gluQuadricTexture(q, texture)
        GLU.gluSphere(q, 0.8, 11, 7)
        GL.glTranslatef(0.6, 0.0, 0.0)
        GLU.gluCylinder(q, 0.4, 0.1, 0.9, 9, 3)
        GL.glTranslatef(-1.2, 0.3, 0.0)
        GLU.gluDisk(q, 0.0, 0.5, 10, 2)
        GLU.gluDisk(q, 0.2, 0.5, 10, 2)
        GLU.gluPartialDisk(q, 0.1, 0.6, 8, 3, 30.0, 200.0)
    return draw


STYLES = (GLU.GLU_FILL, GLU.GLU_LINE, GLU.GLU_SILHOUETTE, GLU.GLU_POINT)
NORMALS = (GLU.GLU_SMOOTH, GLU.GLU_FLAT, GLU.GLU_NONE)
ORIENT = (GLU.GLU_OUTSIDE, GLU.GLU_INSIDE)


@pytest.mark.parametrize("style, normals, orientation, texture",
                         list(itertools.product(STYLES, NORMALS, ORIENT, (False, True))))
def test_quadric_arrays_equal_the_calls(style, normals, orientation, texture):
    draw = _quadrics(style, normals, orientation, texture)
    for lit, textured, fog, flat in ((True, texture, False, False), (False, True, True, True),
                                     (True, False, False, True)):
        kw = dict(lit=lit, textured=textured, fog=fog, flat=flat, listed=False)
        a = _scene(GLU._GLOut, draw, **kw)
        b = _scene(GLU._ArrayOut, draw, **kw)
        assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1]), kw
        assert a[2] == b[2] and np.array_equal(a[3], b[3]), kw
        assert (a[0] != 0).any()


def test_quadrics_in_a_display_list_go_call_by_call():
    draw = _quadrics(GLU.GLU_FILL, GLU.GLU_SMOOTH, GLU.GLU_OUTSIDE, True)
    kw = dict(lit=True, textured=True, fog=False, flat=False)
    a = _scene(GLU._GLOut, draw, listed=False, **kw)
    b = _scene(GLU._ArrayOut, draw, listed=True, **kw)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    assert a[2] == b[2] and np.array_equal(a[3], b[3])


def test_the_array_path_is_taken(monkeypatch):
    calls = []
    real = GL.primitive_arrays
    monkeypatch.setattr(GL, "primitive_arrays", lambda *a: calls.append(a[0]) or real(*a))
    _scene(GLU._ArrayOut, _quadrics(GLU.GLU_FILL, GLU.GLU_SMOOTH, GLU.GLU_OUTSIDE, False),
           lit=True, textured=False, fog=False, flat=False, listed=False)
    assert C.GL_QUAD_STRIP in calls and C.GL_TRIANGLE_FAN in calls


@pytest.mark.parametrize("checking", [True, False])
def test_quadric_inside_begin_end_fails_as_the_calls_do(checking):
    import phong.gl

    def run(out_cls):
        ctx = Context(16, 16)
        orig, GLU._ArrayOut = GLU._ArrayOut, out_cls
        phong.gl.ERROR_CHECKING = checking
        try:
            GL.glBegin(C.GL_TRIANGLES)
            try:
                GLU.gluSphere(GLU.gluNewQuadric(), 1.0, 4, 3)
                raised = None
            except GL.GLError as e:
                raised = e.err
            return raised, ctx.error, ctx.begin_mode, ctx.current_normal
        finally:
            GLU._ArrayOut = orig
            phong.gl.ERROR_CHECKING = True

    assert run(GLU._GLOut) == run(GLU._ArrayOut)


def _submits(out_cls, draw, textured: bool):
    """Every Context.submit of ``draw`` (mode and the per-vertex arrays), and the state after."""
    ctx = Context(16, 16)
    if textured:
        GL.glEnable(C.GL_TEXTURE_2D)
    GL.glNormal3f(0.25, -0.5, 0.75)
    got = []
    real = Context.submit

    def spy(self, mode, obj, normals, colors, *a, **kw):
        got.append((int(mode), obj.copy(), np.array(normals), np.array(colors),
                    None if kw.get("texcoords") is None else np.array(kw["texcoords"])))
        return real(self, mode, obj, normals, colors, *a, **kw)

    orig = GLU._ArrayOut
    GLU._ArrayOut = out_cls
    Context.submit = spy
    try:
        draw()
    finally:
        GLU._ArrayOut = orig
        Context.submit = real
    return got, ctx.current_normal, _arrays.state(ctx).texcoord.copy()


@pytest.mark.parametrize("slices, stacks", [(2, 1), (3, 2), (7, 5), (24, 16), (239, 3), (5, 300)])
@pytest.mark.parametrize("normals", NORMALS)
@pytest.mark.parametrize("orientation", ORIENT)
@pytest.mark.parametrize("texture", [False, True])
def test_the_submitted_batches_are_the_same(slices, stacks, normals, orientation, texture):
    def draw():
        q = GLU.gluNewQuadric()
        GLU.gluQuadricNormals(q, normals)
        GLU.gluQuadricOrientation(q, orientation)
        GLU.gluQuadricTexture(q, texture)
        GLU.gluSphere(q, 1.3, slices, stacks)
        GLU.gluCylinder(q, 0.7, 0.2, 1.1, slices, max(stacks // 3, 1))
        GLU.gluPartialDisk(q, 0.0, 0.9, slices, max(stacks // 4, 1), 10.0, 300.0)
        GLU.gluDisk(q, 0.3, 0.9, slices, max(stacks // 4, 1))
    a, na, ta = _submits(GLU._GLOut, draw, texture)
    b, nb, tb = _submits(GLU._ArrayOut, draw, texture)
    assert len(a) == len(b) > 0
    for x, y in zip(a, b, strict=True):
        assert x[0] == y[0]
        for p, q in zip(x[1:], y[1:], strict=True):
            assert (p is None) == (q is None)
            if p is not None:
                assert p.dtype == q.dtype and np.array_equal(p, q, equal_nan=True)
    assert na == nb and np.array_equal(ta, tb)
