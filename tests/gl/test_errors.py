"""GL errors: the right code, raised as PyOpenGL raises it, and no state change.

The error behaviour here (including when PyOpenGL raises — after the call, and
for errors between glBegin and glEnd, at glEnd) was measured with PyOpenGL
3.1.10 on Mesa 22.3.6.
"""

import numpy as np
import pytest

import phong.gl
from phong.gl.GL import *


def snapshot():
    """All lighting-related state as plain values."""
    out = {}
    for i in range(8):
        for p in (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION,
                  GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION,
                  GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION):
            out[("light", i, p)] = np.array(glGetLightfv(GL_LIGHT0 + i, p)).tolist()
    for f in (GL_FRONT, GL_BACK):
        for p in (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS,
                  GL_COLOR_INDEXES):
            out[("mat", f, p)] = np.array(glGetMaterialfv(f, p)).tolist()
    for p in (GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_TWO_SIDE,
              GL_LIGHT_MODEL_COLOR_CONTROL, GL_SHADE_MODEL, GL_FRONT_FACE, GL_CULL_FACE_MODE,
              GL_COLOR_MATERIAL_FACE, GL_COLOR_MATERIAL_PARAMETER, GL_DEPTH_FUNC, GL_VIEWPORT,
              GL_MATRIX_MODE, GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX,
              GL_MODELVIEW_STACK_DEPTH, GL_PROJECTION_STACK_DEPTH, GL_LIGHTING, GL_LIGHT0):
        out[("get", p)] = np.array(glGetFloatv(p)).tolist()
    return out


def assert_error(code, fn, *args):
    """fn(*args) raises GLError(code) naming fn, changes nothing, and clears the flag."""
    before = snapshot()
    with pytest.raises(GLError) as info:
        fn(*args)
    assert info.value.err == code
    assert info.value.baseOperation.__name__ == fn.__name__
    assert info.value.description is not None
    assert glGetError() == GL_NO_ERROR  # PyOpenGL consumed the flag
    assert snapshot() == before


@pytest.mark.parametrize("fn,args", [
    (glLightfv, (GL_LIGHT0 + 8, GL_DIFFUSE, (1, 1, 1, 1))),
    (glLightf, (GL_LIGHT0 + 8, GL_SPOT_CUTOFF, 45)),
    (glLightiv, (GL_LIGHT0 - 1, GL_AMBIENT, (1, 1, 1, 1))),
    (glLightfv, (GL_LIGHT0, GL_SHININESS, (1, 1, 1, 1))),
    (glLightf, (GL_LIGHT0, GL_EMISSION, 1)),
    (glGetLightfv, (GL_LIGHT0 + 8, GL_DIFFUSE)),
    (glGetLightfv, (GL_LIGHT0, GL_SHININESS)),
    (glMaterialfv, (0x1234, GL_AMBIENT, (1, 1, 1, 1))),
    (glMaterialfv, (GL_FRONT, GL_POSITION, (1, 1, 1, 1))),
    (glMaterialf, (GL_FRONT, GL_AMBIENT, 0.5)),  # vector pname through the scalar form
    (glGetMaterialfv, (GL_FRONT_AND_BACK, GL_AMBIENT)),  # measured: one face only
    (glGetMaterialfv, (GL_FRONT, GL_AMBIENT_AND_DIFFUSE)),
    (glLightModelfv, (GL_POSITION, (1, 1, 1, 1))),
    (glLightModeli, (GL_LIGHT_MODEL_COLOR_CONTROL, 5)),
    (glColorMaterial, (GL_FRONT, GL_SHININESS)),
    (glColorMaterial, (GL_LIGHT0, GL_DIFFUSE)),
    (glShadeModel, (GL_LIGHTING,)),
    (glFrontFace, (GL_FRONT,)),
    (glCullFace, (GL_CW,)),
    (glEnable, (0x1234,)),
    (glDisable, (GL_SMOOTH,)),
    (glIsEnabled, (0x1234,)),
    (glMatrixMode, (GL_LIGHTING,)),
    (glDepthFunc, (GL_LIGHTING,)),
    (glGetIntegerv, (0x1234,)),
    (glGetString, (GL_LIGHTING,)),
    (glEnableClientState, (GL_LIGHTING,)),
    (glReadPixels, (0, 0, 1, 1, GL_LIGHTING, GL_FLOAT)),
    (glNewList, (1, GL_LIGHTING)),
])
def test_invalid_enum(fn, args):
    assert_error(GL_INVALID_ENUM, fn, *args)


@pytest.mark.parametrize("fn,args", [
    (glMaterialf, (GL_FRONT, GL_SHININESS, 128.5)),
    (glMaterialf, (GL_BACK, GL_SHININESS, -1)),
    (glMaterialfv, (GL_FRONT_AND_BACK, GL_SHININESS, [200])),
    (glMateriali, (GL_FRONT, GL_SHININESS, 129)),
    (glLightf, (GL_LIGHT0, GL_SPOT_EXPONENT, 128.5)),
    (glLightf, (GL_LIGHT1, GL_SPOT_EXPONENT, -0.5)),
    (glLightf, (GL_LIGHT0, GL_SPOT_CUTOFF, 91)),
    (glLightf, (GL_LIGHT0, GL_SPOT_CUTOFF, -1)),
    (glLightf, (GL_LIGHT0, GL_SPOT_CUTOFF, 179.9)),
    (glLighti, (GL_LIGHT2, GL_SPOT_CUTOFF, 100)),
    (glLightf, (GL_LIGHT0, GL_CONSTANT_ATTENUATION, -1)),
    (glLightfv, (GL_LIGHT0, GL_LINEAR_ATTENUATION, [-0.1])),
    (glLightf, (GL_LIGHT7, GL_QUADRATIC_ATTENUATION, -2)),
    (glViewport, (0, 0, -1, 1)),
    (glViewport, (0, 0, 1, -1)),
    (glClear, (0x1,)),
    (glOrtho, (0, 0, 0, 1, 0, 1)),
    (glFrustum, (-1, 1, -1, 1, 0, 1)),
    (glFrustum, (-1, 1, -1, 1, 1, 1)),
    (glGenLists, (-1,)),
    (glNewList, (0, GL_COMPILE)),
    (glDrawArrays, (GL_TRIANGLES, 0, -1)),
])
def test_invalid_value(fn, args):
    assert_error(GL_INVALID_VALUE, fn, *args)


def test_end_without_begin():
    assert_error(GL_INVALID_OPERATION, glEnd)


def test_end_list_without_new_list():
    assert_error(GL_INVALID_OPERATION, glEndList)


@pytest.mark.parametrize("fn,args", [
    (glLightfv, (GL_LIGHT0, GL_DIFFUSE, (0, 0, 0, 1))),
    (glLightModeli, (GL_LIGHT_MODEL_TWO_SIDE, 1)),
    (glShadeModel, (GL_FLAT,)),
    (glEnable, (GL_LIGHTING,)),
    (glDisable, (GL_LIGHT0,)),
    (glMatrixMode, (GL_PROJECTION,)),
    (glLoadIdentity, ()),
    (glTranslatef, (1, 2, 3)),
    (glRotatef, (30, 0, 0, 1)),
    (glScalef, (2, 2, 2)),
    (glPushMatrix, ()),
    (glPopMatrix, ()),
    (glMultMatrixf, (np.eye(4),)),
    (glOrtho, (-1, 1, -1, 1, -1, 1)),
    (glViewport, (0, 0, 4, 4)),
    (glColorMaterial, (GL_FRONT, GL_DIFFUSE)),
    (glFrontFace, (GL_CW,)),
    (glBegin, (GL_TRIANGLES,)),   # nested glBegin
    (glGetLightfv, (GL_LIGHT0, GL_DIFFUSE)),
    (glGetError, ()),
    (glClear, (GL_COLOR_BUFFER_BIT,)),
])
def test_not_allowed_between_begin_and_end(fn, args):
    """Measured with PyOpenGL on Mesa: nothing raises until glEnd, which raises
    GL_INVALID_OPERATION (PyOpenGL suspends glGetError inside glBegin/glEnd)."""
    glMatrixMode(GL_MODELVIEW)
    glPushMatrix()
    glTranslatef(0.5, 0, 0)
    before = snapshot()
    glBegin(GL_TRIANGLES)
    fn(*args)  # no exception here
    with pytest.raises(GLError) as info:
        glEnd()
    assert info.value.err == GL_INVALID_OPERATION
    assert info.value.baseOperation.__name__ == "glEnd"
    assert glGetError() == GL_NO_ERROR
    assert snapshot() == before


def test_material_and_vertex_calls_legal_between_begin_and_end():
    glBegin(GL_TRIANGLES)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (1, 0, 0, 1))
    glNormal3f(0, 0, 1)
    glColor3f(1, 1, 1)
    glVertex3f(0, 0, 0)
    glEnd()
    assert glGetError() == GL_NO_ERROR
    np.testing.assert_array_equal(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), (1, 0, 0, 1))


def test_bad_begin_mode_raises_at_end_as_pyopengl():
    glBegin(0x20)
    with pytest.raises(GLError) as info:
        glEnd()
    assert info.value.err == GL_INVALID_ENUM  # the first error recorded wins (Mesa)


@pytest.mark.parametrize("mode,depth", [(GL_MODELVIEW, 32), (GL_PROJECTION, 32),
                                        (GL_TEXTURE, 10)])
def test_stack_overflow_and_underflow(mode, depth):
    glMatrixMode(mode)
    assert_error(GL_STACK_UNDERFLOW, glPopMatrix)
    for _ in range(depth - 1):
        glPushMatrix()
    glTranslatef(1, 2, 3)
    assert_error(GL_STACK_OVERFLOW, glPushMatrix)
    for _ in range(depth - 1):
        glPopMatrix()
    assert_error(GL_STACK_UNDERFLOW, glPopMatrix)


def test_error_checking_off_records_for_glGetError(no_raise):
    before = snapshot()
    glLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, (1, 1, 1, 1))  # no exception
    glMaterialf(GL_FRONT, GL_SHININESS, 500)  # second error: first one is kept
    assert glGetError() == GL_INVALID_ENUM
    assert glGetError() == GL_NO_ERROR
    glPopMatrix()
    assert glGetError() == GL_STACK_UNDERFLOW
    assert snapshot() == before


def test_error_checking_flag_is_read_per_call():
    phong.gl.ERROR_CHECKING = False
    glEnable(0x1234)
    phong.gl.ERROR_CHECKING = True
    with pytest.raises(GLError):
        glFlush()  # the pending flag is raised by the next checked call, as PyOpenGL


def test_glerror_repr_like_pyopengl():
    try:
        glEnable(0x1234)
    except GLError as e:
        assert repr(e) == ("GLError( err=1280, description = b'invalid enumerant', "
                           "baseOperation = glEnable )")
        assert "baseOperation = glEnable" in str(e)
        assert e.pyArgs == (0x1234,)
