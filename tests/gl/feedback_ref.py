"""Feedback records on phong.gl and on Mesa llvmpipe, read the same way (test helpers)."""

import numpy as np
import pytest

from phong.gl import GL as PG
from phong.gl import Context


def records(GL) -> list:
    """glRenderMode(GL_RENDER)'s feedback: per record its token and an (n, 12) float32
    array of its vertices' position, colour and texture coordinates."""
    return [(int(rec[0]), np.array([np.r_[v.vertex, v.color, v.texture] for v in rec[1:]],
                                   np.float32))
            for rec in GL.glRenderMode(GL.GL_RENDER)]


def mesa_module():
    """phong.reference.mesa, its environment set; a missing Mesa fails the test."""
    from phong.reference import mesa

    ok, why = mesa.available()
    if not ok:
        pytest.fail(f"Mesa llvmpipe reference unavailable: {why}", pytrace=False)
    mesa.configure_environment()
    return mesa


def run_on_both(draw, w: int) -> tuple:
    """draw(GL)'s result on a fresh w×w phong.gl context and on Mesa: (ours, theirs)."""
    theirs: list = []
    mesa_module().MesaReference(w, w).render(lambda GL, GLU, GLUT: theirs.extend(draw(GL)))
    Context(w, w)
    return draw(PG), theirs
