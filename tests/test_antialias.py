"""N×N supersampling with a box filter: an edge's coverage ramp against the exact area."""

from __future__ import annotations

import numpy as np
import pytest

from phong.cli import main
from phong.compose import Part, render_parts
from phong.lighting import Light, LightModel, Material
from phong.mesh import Mesh, uv_sphere
from phong.pipeline import Camera, Renderer
from phong.transforms import ortho

W, H = 48, 24
WHITE = Material(ambient=(0, 0, 0), diffuse=(0, 0, 0), specular=(0, 0, 0), emission=(1, 1, 1))
DARK = [Light(diffuse=(0, 0, 0, 1), specular=(0, 0, 0, 1))]


def _edge_mesh(a: float, s: float) -> Mesh:
    """The half-plane left of the line x = a + s·(y + 20), in window coordinates (y up)."""
    top = a + s * (H + 40)
    v = [(-100, -20, 0), (a, -20, 0), (top, H + 20, 0), (-100, H + 20, 0)]
    return Mesh.from_arrays(v, [(0, 1, 2), (0, 2, 3)], normals=[(0, 0, 1)] * 4)


def _exact_coverage(a: float, s: float, samples: int = 4000) -> np.ndarray:
    """(H, W) area of each pixel square [px, px+1]×[py, py+1] left of the line, image rows."""
    t = (np.arange(samples) + 0.5) / samples
    px = np.arange(W)[None, None, :]
    y = np.arange(H)[:, None, None] + t[None, :, None]
    x_line = a + s * (y + 20)
    cov = np.clip(x_line - px, 0.0, 1.0).mean(axis=1)  # ∫ over y of the covered length
    return cov[::-1]  # GL row 0 = bottom → image row 0 = top


@pytest.mark.parametrize("n", [2, 3, 4, 8])
@pytest.mark.parametrize("a, s", [(20.3, 0.37), (-15.23, 1.3), (30.05, -0.21)])
def test_edge_coverage_ramp_matches_the_exact_area(n, a, s):
    camera = Camera(view=np.eye(4), projection=ortho(0, W, 0, H, -1, 1))
    frame = render_parts([Part(_edge_mesh(a, s), WHITE)], DARK, camera=camera, width=W, height=H,
                         light_model=LightModel(ambient=(0, 0, 0)),
                         background=(0, 0, 0, 1), antialias=n)
    exact = _exact_coverage(a, s)
    got = frame.rgba8[..., 0] / 255.0
    err = np.abs(got - exact)
    # box filter over n×n point samples: each of the n sample rows is off by < 1/n of a row
    assert err.max() <= 1.0 / n + 1.0 / 255, (n, err.max())
    ramp = (exact > 0) & (exact < 1)
    assert ramp.sum() >= H  # the edge crosses every row
    assert err[ramp].mean() <= 0.5 / n + 1.0 / 255
    np.testing.assert_allclose(frame.info["coverage"], got, atol=0.5 / 255)
    # away from the edge: exact
    assert np.all(got[exact == 1.0] == 1.0) and np.all(got[exact == 0.0] == 0.0)


def test_one_sample_is_the_plain_frame():
    m = uv_sphere(slices=16, stacks=8)
    cam = Camera.fit(m, width=32, height=32)
    plain = Renderer(32, 32).render(m, DARK + [Light.directional((1, 1, 1))], Material(), camera=cam)
    aa1 = render_parts([m], DARK + [Light.directional((1, 1, 1))], camera=cam, width=32, height=32,
                       light_model=LightModel(), antialias=1)
    np.testing.assert_array_equal(plain.rgba8, aa1.rgba8)


def test_cli_antialias(tmp_path, capsys):
    from PIL import Image

    out = tmp_path / "a.png"
    assert main(["render", "sphere", "--size", "40x20", "--antialias", "3", "-o", str(out)]) == 0
    img = np.asarray(Image.open(out))
    assert img.shape == (20, 40, 4) and (img[..., 3] == 255).all()
    # intermediate values along the silhouette: more distinct colours than without
    plain = tmp_path / "p.png"
    assert main(["render", "sphere", "--size", "40x20", "-o", str(plain)]) == 0
    assert len(np.unique(img.reshape(-1, 4), axis=0)) > len(
        np.unique(np.asarray(Image.open(plain)).reshape(-1, 4), axis=0))
    assert main(["render", "sphere", "--antialias", "9", "-o", str(out)]) == 2
    assert "--antialias must be an integer in [1, 8]" in capsys.readouterr().err
