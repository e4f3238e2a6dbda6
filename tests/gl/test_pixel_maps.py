"""GL_MAP_COLOR (phong.gl._pixelmap.map_color / map_color_read) against Mesa llvmpipe:
glDrawPixels and glCopyPixels under random colour maps, scales and biases, and
glReadPixels with the maps on, compared byte for byte (docs/GL-SEMANTICS.md §25.3 —
including Mesa 22.3's B/A lookup into the image being drawn)."""

import numpy as np
import pytest

import phong.gl
import phong.gl.GL

N = 32
MAPS = ("R_TO_R", "G_TO_G", "B_TO_B", "A_TO_A")


def program(seed):
    rng = np.random.default_rng(seed)
    img = rng.integers(0, 256, (16, 16, 4)).astype(np.uint8)
    lum = rng.integers(0, 256, (8, 12)).astype(np.uint8)
    sizes = [int(rng.choice([1, 2, 3, 4, 7, 16, 100, 256])) for _ in MAPS]
    tables = [rng.uniform(-0.2, 1.2, n).astype(np.float32) for n in sizes]
    scale = rng.uniform(0.3, 1.5, 4)
    bias = rng.uniform(-0.3, 0.3, 4)

    def run(GL):
        for name, t in zip(MAPS, tables, strict=True):
            GL.glPixelMapfv(getattr(GL, f"GL_PIXEL_MAP_{name}"), len(t), t)
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        GL.glPixelTransferi(GL.GL_MAP_COLOR, GL.GL_TRUE)
        GL.glRasterPos2f(-1, -1)
        GL.glDrawPixels(16, 16, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
        GL.glRasterPos2f(0.25, 0.5)
        GL.glDrawPixels(12, 8, GL.GL_LUMINANCE, GL.GL_UNSIGNED_BYTE, lum)
        for k, ch in enumerate("RED GREEN BLUE ALPHA".split()):
            GL.glPixelTransferf(getattr(GL, f"GL_{ch}_SCALE"), float(scale[k]))
            GL.glPixelTransferf(getattr(GL, f"GL_{ch}_BIAS"), float(bias[k]))
        GL.glRasterPos2f(0, -1)
        GL.glDrawPixels(16, 16, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
        GL.glRasterPos2f(-1, 0)
        GL.glCopyPixels(0, 0, 16, 16, GL.GL_COLOR)
        for ch in "RED GREEN BLUE ALPHA".split():   # glReadPixels scales and biases too
            GL.glPixelTransferf(getattr(GL, f"GL_{ch}_SCALE"), 1.0)
            GL.glPixelTransferf(getattr(GL, f"GL_{ch}_BIAS"), 0.0)
        mapped = np.asarray(GL.glReadPixels(0, 0, N, N, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                                            outputType=None))
        GL.glPixelTransferi(GL.GL_MAP_COLOR, GL.GL_FALSE)
        plain = np.asarray(GL.glReadPixels(0, 0, N, N, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                                           outputType=None))
        return plain, mapped

    return run


@pytest.mark.parametrize("seed", range(10))
def test_colour_maps_as_mesa(seed):
    from phong.reference import mesa

    ok, why = mesa.available()
    if not ok:
        pytest.fail(f"Mesa llvmpipe reference unavailable: {why}", pytrace=False)
    with mesa.MesaSession(N, N):
        gl, _, _ = mesa.modules()
        theirs = program(seed)(gl)
    phong.gl.Context(N, N)
    ours = program(seed)(phong.gl.GL)
    assert np.array_equal(ours[0], theirs[0])   # drawn
    assert np.array_equal(ours[1], theirs[1])   # read back through the maps


def test_map_color_is_queryable(ctx):
    from phong.gl.GL import GL_MAP_COLOR, GL_TRUE, glGetBooleanv, glPixelTransferi

    assert glGetBooleanv(GL_MAP_COLOR) == 0
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE)
    assert glGetBooleanv(GL_MAP_COLOR) == 1
