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


def _slivers(seed: int, n: int = 200):
    """n perspective triangles whose third vertex lies within a fraction of a pixel of the
    line through the other two (window-space widths of about 0.06 to 0.6 pixels)."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        a = np.r_[rng.uniform(-1.5, 1.5, 2), -rng.uniform(2, 6)]
        b = np.r_[rng.uniform(-1.5, 1.5, 2), -rng.uniform(2, 6)]
        m = (a + b) / 2
        d = b - a
        perp = np.array([-d[1], d[0], 0.0])
        perp /= np.linalg.norm(perp) + 1e-9
        c = m + perp * rng.uniform(0.002, 0.02) * -m[2]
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
    """Every pixel of 3 × 200 sliver triangles (905 px) shows the level Mesa chose
    (before: 2 of them a level off, the λ of the snapped positions)."""
    drawn = 0
    for seed in range(3):
        ours, theirs = both(_draw(_slivers(seed), min_filter, wrap), W, W)
        np.testing.assert_array_equal(ours, theirs, err_msg=f"seed {seed}")
        drawn += int(theirs.any(-1).sum())
    assert drawn > 800


def _encoded(op, level=0):
    """A texture level whose texels say where they are: (7·i, 7·j, 40·level, 255)."""
    w, h = op["size"]
    w, h = max(1, w >> level), max(1, h >> level)
    yy, xx = np.indices((h, w))
    return np.stack([xx * 7 % 256, yy * 7 % 256, np.full_like(xx, level * 40),
                     np.full_like(xx, 255)], -1).astype(np.uint8)


@pytest.mark.parametrize("index,keep,triangle,pixel", [
    (673, [5, 64, 72, 73, 74, 75, 76, 77], 25, (18, 18)),   # LINEAR_MIPMAP_NEAREST, float
    (832, [5, 42, 43, 44, 45, 46, 47, 48], None, (55, 58)),  # NEAREST_MIPMAP_NEAREST, 8.8
], ids=["s3-0673", "s3-0832"])
def test_corpus_slivers_take_mesas_level(monkeypatch, index, keep, triangle, pixel):
    """The two corpus misses, reduced to the look-at, the texture and the object (s3-0673:
    its one sliver triangle), the texture's texels replaced by their own coordinates and
    level under GL_REPLACE: the image equals Mesa's (before: the pixel named, level 0
    for Mesa's 1 and 3 for Mesa's 4)."""
    import phong.conformance.scenes as S
    from phong.conformance.runner import SceneCase

    monkeypatch.setattr(S, "_texture_image", _encoded)
    s = S.generate(3, index)
    if triangle is not None:
        obj = s.ops[keep[-2]]
        obj["runs"] = [obj["runs"][0][3 * triangle:3 * triangle + 3]]
    s.ops = [op for i, op in enumerate(s.ops) if i in keep]
    for op in s.ops:
        if op["op"] == "texture":
            op.update(format="rgba", env="GL_REPLACE", float=False)
            op.pop("combine", None)
    case = SceneCase(s, 128, 128)
    theirs, ours = case.render_mesa()[0], case.render_phong()[0]
    assert theirs[pixel].any()
    np.testing.assert_array_equal(ours, theirs)
