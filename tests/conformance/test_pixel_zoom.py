"""glDrawPixels under glPixelZoom against Mesa (GL 2.1 §3.6.4, docs/GL-SEMANTICS.md §15).

Each image pixel encodes its own column and row (R = i + 1, G = j + 1), so the window
image says which source pixel every covered window pixel took. llvmpipe draws a zoomed
image as a textured quad whose top edge is (int)(y + h·z_y); phong follows its float32
corner arithmetic, st_draw_quad's fan as (m0, m1, m2), (m0, m2, m3), the draw clipper's
new vertices for a quad the window cuts, llvmpipe's setup and interpolation: every image
equals Mesa's, pixel for pixel, window-clipped quads and boundary centres included
(docs/GL-SEMANTICS.md §24)."""

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from phong.conformance.runner import phong_modules
from phong.reference import mesa

F = np.float32
ZOOMS = [1.5, 0.75, 1 / 3, 2.5, 0.6, 2 / 3, 1.25, 1.0, 2.0, 3.0, -1.5, -0.75, -2.5, -1.0,
         -1 / 3, 0.5]


def _image(w: int, h: int) -> bytes:
    a = np.zeros((h, w, 3), np.uint8)
    a[..., 0] = np.arange(w)[None, :] + 1
    a[..., 1] = np.arange(h)[:, None] + 1
    a[..., 2] = 200
    return a.tobytes()


def _calls(GL, x, y, zx, zy, w, h):
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glPixelZoom(zx, zy)
    GL.glWindowPos2f(x, y)
    GL.glDrawPixels(w, h, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, _image(w, h))
    GL.glFlush()


def _both(W, H, *args):
    gl_m, _glu, _glut = mesa.modules()
    with mesa.MesaSession(W, H) as s:
        _calls(gl_m, *args)
        ref, _ = s.read()
    from phong.gl import _context

    gl_p, _glu, _glut = phong_modules()
    ctx = _context.make_context(W, H, False)
    try:
        _calls(gl_p, *args)
        img = ctx.read_rgba()[::-1]
    finally:
        _context.set_current(None)
    return ref, img


# hand-picked: the brief's row boundaries (rows 42, 45, 48 … take the upper source row),
# pixfrag's columns at raster x = 2, fractional and negative zooms, all exact
EXACT = [(128, 128, 2.0, 40.73, 1.0, 1.5, 13, 18), (128, 128, 2.0, 40.73, 1.5, 1.5, 13, 18),
         (128, 128, 2.0, 3.0, 0.75, 1.0, 13, 18), (128, 128, 2.0, 3.0, 1.5, 0.75, 13, 18),
         (64, 64, 4.0, 10.0, 1.0, 0.6, 4, 19), (64, 48, 4.0, 10.0, 1.0, 1 / 3, 4, 19),
         (64, 48, 4.0, 10.0, 1.0, 2 / 3, 4, 19), (64, 48, 4.0, 10.0, 1.0, 1.5, 4, 19),
         (64, 64, 40.0, 40.0, -1.5, -0.6, 13, 18), (64, 48, 30.0, 4.0, -2.5, 2.5, 9, 12),
         # window-clipped fractional quads: the draw clipper's new vertices (§24)
         (128, 128, 63.87026596069336, 70.5, -2.5, 3.0, 10, 20),
         (64, 48, 12.0, 17.215469360351562, -1.5, 2.0, 20, 16),
         (128, 128, 79.0, 117.15946197509766, -2.5, 1.5, 14, 11),
         (50, 70, 25.438644409179688, 32.9361572265625, 2.5, 2.5, 14, 18),
         (50, 70, 25.5, 20.75, 2.5, 0.75, 11, 13), (64, 48, 4.75, 29.551490783691406, 0.75, 2.5, 19, 14)]


def test_hand_picked_zooms_are_exact(mesa_ok):
    for case in EXACT:
        W, H, x, y, zx, zy, w, h = case
        ref, img = _both(W, H, x, y, float(F(zx)), float(F(zy)), w, h)
        assert np.array_equal(ref, img), (case, int((ref != img).any(-1).sum()))


coords = st.integers(0, 4 * 128).map(lambda v: v / 4) | st.floats(0, 128, width=32)


@settings(max_examples=150, deadline=None, suppress_health_check=list(HealthCheck))
@given(size=st.sampled_from([(64, 48), (128, 128), (50, 70)]), x=coords, y=coords,
       zx=st.sampled_from(ZOOMS), zy=st.sampled_from(ZOOMS), w=st.integers(1, 20),
       h=st.integers(1, 20))
def test_zoomed_images_match_mesa(mesa_ok, size, x, y, zx, zy, w, h):
    W, H = size
    x, y = x % W, y % H
    zx, zy = float(F(zx)), float(F(zy))
    ref, img = _both(W, H, x, y, zx, zy, w, h)
    assert np.array_equal(ref, img), int((ref != img).any(-1).sum())
