"""A specular power that overflows float32 (docs/GL-SEMANTICS.md §10), against Mesa.

GL does not renormalize normals unless GL_NORMALIZE is on, so a scaled normal (or one
taken through a scaled modelview, as GLUT stroke text under glScale is) gives n·h > 1,
and (n·h)^s_rm overflows llvmpipe's float32 power. Inside a spot cone the term is +inf
and the colour clamps to 1; outside it the spot factor 0 times inf is NaN, which Mesa
stores as 1 too. Found as corpus scene s0-0931. Expected values are hand-computed.
"""

from __future__ import annotations

import numpy as np
import pytest

from phong.conformance.runner import phong_render

GLOBAL_AMBIENT = 0.2 * 0.2     # GL's default light-model ambient × material ambient


def _scene(k: float, shininess: float, inside: bool, normalize: bool, mode: str):
    def draw(GL, GLU, GLUT):
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        if normalize:
            GL.glEnable(GL.GL_NORMALIZE)
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0, 0, 1, 1))
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (0, 0, 0, 1))
        # the cone points at the triangle (z = 0), or away from it
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPOT_DIRECTION, (0, 0, -1 if inside else 1))
        GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, 80.0 if inside else 10.0)
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (0.1, 0.0, 0.3, 1))
        GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, shininess)
        GL.glLineWidth(3)
        GL.glBegin(getattr(GL, mode))
        GL.glNormal3f(0, 0, k)                   # n·h ≈ k near the centre
        if mode == "GL_TRIANGLES":
            for x, y in ((-1, -1), (3, -1), (-1, 3)):
                GL.glVertex3f(x * 0.5, y * 0.5, 0)
        else:
            GL.glVertex3f(-0.5, 0.01, 0)
            GL.glVertex3f(0.5, 0.01, 0)
        GL.glEnd()
    return draw


@pytest.mark.parametrize("mode", ["GL_TRIANGLES", "GL_LINES"])
@pytest.mark.parametrize(("k", "shininess", "inside", "normalize", "expected"), [
    (3.0, 128.0, False, False, (255, 255, 255)),   # 3^128 overflows; 0 · inf = NaN -> 1
    (3.0, 128.0, True, False, (255, 255, 255)),    # +inf clamps to 1 (blue: 0.3·inf)
    (1.5, 128.0, False, False, None),              # 1.5^128 ≈ 3e22: finite, 0 · p = 0
    (3.0, 60.0, False, False, None),               # 3^60 ≈ 4e28: finite
    (3.0, 128.0, False, True, None),               # GL_NORMALIZE: n·h ≤ 1
])
def test_overflowing_specular_matches_mesa(reference, mode, k, shininess, inside, normalize,
                                           expected):
    draw = _scene(k, shininess, inside, normalize, mode)
    mesa_rgba, _ = reference.render(draw)
    phong_rgba, _ = phong_render(draw, 64, 64)
    if expected is None:   # outside the cone: the global ambient term alone
        expected = (round(GLOBAL_AMBIENT * 255),) * 3
    centre = tuple(int(c) for c in mesa_rgba[32, 32, :3])
    assert centre == expected, ("Mesa", centre, expected)
    assert tuple(int(c) for c in phong_rgba[32, 32, :3]) == expected
    drawn = mesa_rgba[..., :3].any(-1)
    assert np.array_equal(drawn, phong_rgba[..., :3].any(-1))
    diff = np.abs(mesa_rgba.astype(int) - phong_rgba.astype(int))[drawn]
    assert diff.max() <= 1, diff.max()
