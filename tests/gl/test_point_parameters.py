"""glPointParameter* (phong.gl._points) against Mesa llvmpipe: state, queries and errors
of a sequence of calls, and the points drawn under GL_POINT_SIZE_MIN / MAX and a constant
distance attenuation (docs/GL-SEMANTICS.md §25.2)."""

import numpy as np
import pytest

import phong.gl
from phong.gl import _missing
from phong.gl.GL import *

PNAMES = ["GL_POINT_SIZE_MIN", "GL_POINT_SIZE_MAX", "GL_POINT_FADE_THRESHOLD_SIZE",
          "GL_POINT_DISTANCE_ATTENUATION", "GL_POINT_SPRITE_COORD_ORIGIN"]


def calls(GL):
    P = {n: getattr(GL, n) for n in PNAMES}
    return [
        ("f", P["GL_POINT_SIZE_MIN"], 2.5), ("f", P["GL_POINT_SIZE_MIN"], -1.0),
        ("i", P["GL_POINT_SIZE_MAX"], 40), ("f", P["GL_POINT_SIZE_MAX"], -0.5),
        ("f", P["GL_POINT_FADE_THRESHOLD_SIZE"], 3.25),
        ("f", P["GL_POINT_FADE_THRESHOLD_SIZE"], -2.0),
        ("fv", P["GL_POINT_DISTANCE_ATTENUATION"], [0.5, 0.0, 0.0]),
        ("iv", P["GL_POINT_DISTANCE_ATTENUATION"], [2, 0, 0]),
        ("f", P["GL_POINT_DISTANCE_ATTENUATION"], 4.0),
        ("i", P["GL_POINT_SPRITE_COORD_ORIGIN"], int(GL.GL_LOWER_LEFT)),
        ("i", P["GL_POINT_SPRITE_COORD_ORIGIN"], int(GL.GL_FLOAT)),
        ("iv", P["GL_POINT_SPRITE_COORD_ORIGIN"], [int(GL.GL_UPPER_LEFT)]),
        ("f", GL.GL_POINT_SIZE, 3.0), ("fv", GL.GL_LINE_WIDTH, [1.0]),
        ("fv", P["GL_POINT_SIZE_MAX"], [1e9]), ("f", P["GL_POINT_SIZE_MIN"], 0.0),
    ]


def program(GL):
    out = []
    for kind, pname, v in calls(GL):
        try:
            getattr(GL, "glPointParameter" + kind)(pname, v)
            err = int(GL.glGetError())
        except Exception as e:
            GL.glGetError()
            err = int(getattr(e, "err", -1))
        state = [np.asarray(GL.glGetFloatv(getattr(GL, n))).tolist() for n in PNAMES]
        state.append(int(GL.glGetIntegerv(GL.GL_POINT_SPRITE_COORD_ORIGIN)))
        out.append((kind, int(pname), v, err, state))
    return out


def test_state_and_errors_as_mesa():
    from phong.reference import mesa

    ok, why = mesa.available()
    if not ok:
        pytest.fail(f"Mesa llvmpipe reference unavailable: {why}", pytrace=False)
    with mesa.MesaSession(8, 8):
        gl, _, _ = mesa.modules()
        theirs = program(gl)
    phong.gl.Context(8, 8)
    ours = program(phong.gl.GL)
    assert ours == theirs


def points(size, setup):
    def draw(GL):
        GL.glPointSize(size)
        setup(GL)
        GL.glBegin(GL.GL_POINTS)
        for i, (x, y) in enumerate(((-0.6, -0.6), (0.3, -0.5), (-0.4, 0.45), (0.5, 0.5))):
            GL.glColor3ub(255, 60 * i, 100)   # (0.5 is a tie llvmpipe rounds per pixel)
            GL.glVertex3f(x, y, -0.5)
        GL.glEnd()
    return draw


SETUPS = {
    "max": lambda GL: GL.glPointParameterf(GL.GL_POINT_SIZE_MAX, 3.0),
    "min": lambda GL: GL.glPointParameterf(GL.GL_POINT_SIZE_MIN, 12.0),
    "min>max": lambda GL: (GL.glPointParameterf(GL.GL_POINT_SIZE_MIN, 7.0),
                           GL.glPointParameterf(GL.GL_POINT_SIZE_MAX, 2.0)),
    "att a": lambda GL: GL.glPointParameterfv(GL.GL_POINT_DISTANCE_ATTENUATION,
                                              [0.3, 0.0, 0.0]),
    "att a max": lambda GL: (GL.glPointParameterfv(GL.GL_POINT_DISTANCE_ATTENUATION,
                                                   [0.04, 0.0, 0.0]),
                             GL.glPointParameteri(GL.GL_POINT_SIZE_MAX, 20)),
    "min>max att": lambda GL: (GL.glPointParameterf(GL.GL_POINT_SIZE_MIN, 7.0),
                               GL.glPointParameterf(GL.GL_POINT_SIZE_MAX, 2.0),
                               GL.glPointParameterf(GL.GL_POINT_DISTANCE_ATTENUATION, 0.5)),
    "fade": lambda GL: GL.glPointParameterf(GL.GL_POINT_FADE_THRESHOLD_SIZE, 30.0),
    "smooth max": lambda GL: (GL.glEnable(GL.GL_POINT_SMOOTH),
                              GL.glPointParameterf(GL.GL_POINT_SIZE_MAX, 5.5)),
}


@pytest.mark.parametrize("size", [1.0, 4.0, 9.0])
@pytest.mark.parametrize("name", list(SETUPS))
def test_points_drawn_as_mesa(both, name, size):
    ours, theirs = both(points(size, SETUPS[name]), 40, 40)
    assert np.array_equal(ours, theirs)


def test_partial_effects_warn(ctx):
    with pytest.warns(_missing.NoEffectWarning, match="ATTENUATION"):
        glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, [1.0, 0.5, 0.0])
