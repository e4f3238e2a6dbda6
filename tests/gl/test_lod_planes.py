"""The level of detail of thin triangles (docs/GL-SEMANTICS.md §29): llvmpipe fits the
texture coordinates' planes, whose quad differences give ρ, to the vertices' float
window positions, not to the 1/256-pixel positions its coverage snaps them to. On a
triangle a pixel or two wide the two give λ's across a level boundary (corpus scenes
s3-0673 and s3-0832 of `phong conformance --count 1000 --seed 3`, one pixel each).
Every level of the texture here is one colour, so each pixel shows the level chosen."""

import numpy as np
import pytest

W = 64
LEVEL_COLOURS = np.array([[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255],
                          [255, 255, 0, 255], [0, 255, 255, 255], [255, 0, 255, 255]],
                         np.uint8)


def _slivers(seed: int, n: int = 40):
    """n perspective triangles whose third vertex lies within a pixel or so of the line
    through the other two (window-space widths of 0.2 to 2 pixels)."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        a = np.r_[rng.uniform(-1.5, 1.5, 2), -rng.uniform(2, 6)]
        b = np.r_[rng.uniform(-1.5, 1.5, 2), -rng.uniform(2, 6)]
        m = (a + b) / 2
        d = b - a
        perp = np.array([-d[1], d[0], 0.0])
        perp /= np.linalg.norm(perp) + 1e-9
        c = m + perp * rng.uniform(0.005, 0.06) * -m[2]
        st = rng.uniform(-0.5, 1.5, (3, 2)) * rng.choice([1.0, 3.0, 8.0])
        out.append((np.array([a, b, c]), st))
    return out


def _draw(tris, min_filter, wrap):
    def draw(GL):
        GL.glClearColor(0, 0, 0, 0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        GL.glFrustum(-1, 1, -1, 1, 1, 10)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        tex = GL.glGenTextures(1)
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        for level in range(6):
            n = 32 >> level
            img = np.ascontiguousarray(np.broadcast_to(LEVEL_COLOURS[level], (n, n, 4)))
            GL.glTexImage2D(GL.GL_TEXTURE_2D, level, GL.GL_RGBA, n, n, 0, GL.GL_RGBA,
                            GL.GL_UNSIGNED_BYTE, img)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, min_filter(GL))
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, wrap(GL))
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, wrap(GL))
        GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
        GL.glEnable(GL.GL_TEXTURE_2D)
        GL.glBegin(GL.GL_TRIANGLES)
        for p, st in tris:
            for k in range(3):
                GL.glTexCoord2f(*st[k])
                GL.glVertex3f(*p[k])
        GL.glEnd()
    return draw


@pytest.mark.parametrize("min_filter,wrap", [
    (lambda GL: GL.GL_NEAREST_MIPMAP_NEAREST, lambda GL: GL.GL_REPEAT),        # 8.8 sampler
    (lambda GL: GL.GL_LINEAR_MIPMAP_NEAREST, lambda GL: GL.GL_MIRRORED_REPEAT),  # float one
], ids=["nearest_repeat", "linear_mirrored"])
def test_thin_triangles_take_mesas_levels(both, min_filter, wrap):
    """Every pixel of 3 × 40 sliver triangles shows the level Mesa chose (before: 3-10
    pixels of each draw a level off, the λ of the snapped positions)."""
    drawn = 0
    for seed in range(3):
        ours, theirs = both(_draw(_slivers(seed), min_filter, wrap), W, W)
        np.testing.assert_array_equal(ours, theirs, err_msg=f"seed {seed}")
        drawn += int(theirs.any(-1).sum())
    assert drawn > 300
