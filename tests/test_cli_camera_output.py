"""The CLI a person expects: camera options, negative vectors, output formats, opacity,
--version, defaults in --help, the empty-image warning; Camera.fit in the API."""

from __future__ import annotations

import io
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from phong.cli import main
from phong.lighting import Light, Material
from phong.mesh import cube, uv_sphere
from phong.pipeline import Camera, render


def _img(path) -> np.ndarray:
    return np.asarray(Image.open(path))


def test_negative_numbers_work_in_vector_options(tmp_path, capsys):
    a, b = tmp_path / "a.png", tmp_path / "b.png"
    assert main(["render", "cube", "--size", "32x32", "--eye", "-3,2,5", "-o", str(a)]) == 0
    assert main(["render", "cube", "--size", "32x32", "--eye=-3,2,5", "-o", str(b)]) == 0
    np.testing.assert_array_equal(_img(a), _img(b))
    assert main(["render", "cube", "--size", "32x32", "--azimuth", "-30", "--up", "0,-1,0",
                 "--target", "-0.1,0,0", "-o", str(a)]) == 0


def test_top_view_works_with_the_default_up(tmp_path, capsys):
    out = tmp_path / "top.png"
    assert main(["render", "cube", "--size", "32x32", "--elevation", "90", "-o", str(out)]) == 0
    assert (_img(out)[..., :3] != _img(out)[0, 0, :3]).any(axis=-1).sum() > 100
    assert "warning" not in capsys.readouterr().err


def test_ortho_shows_a_cube_face_as_an_exact_square(tmp_path, capsys):
    out = tmp_path / "o.png"
    assert main(["render", "cube", "--size", "64x64", "--ortho", "--elevation", "0",
                 "--background", "0,0,0,1", "-o", str(out)]) == 0
    covered = _img(out)[..., :3].any(axis=-1)
    rows, cols = np.flatnonzero(covered.any(axis=1)), np.flatnonzero(covered.any(axis=0))
    # parallel projection: the front face only, as wide as high; perspective would show sides
    assert rows.size == cols.size and covered[rows[0]:rows[-1] + 1, cols[0]:cols[-1] + 1].all()
    # the half-diagonal sphere of a unit cube (√3/2 ≈ 0.866, × 1.05) fills the image height
    assert abs(rows.size - 64 / (2 * 0.866 * 1.05)) <= 1


def test_azimuth_90_looks_from_plus_x(tmp_path, capsys):
    a, b = tmp_path / "a.png", tmp_path / "b.png"
    assert main(["render", "sphere", "--size", "32x32", "--azimuth", "90", "--elevation", "0",
                 "--distance", "4", "-o", str(a)]) == 0
    assert main(["render", "sphere", "--size", "32x32", "--eye", "4,0,0", "--target", "0,0,0",
                 "-o", str(b)]) == 0
    assert np.abs(_img(a).astype(int) - _img(b).astype(int)).max() <= 1


def test_camera_fit_frames_a_mesh_far_from_the_origin():
    far = uv_sphere().transformed(np.diag([1.0, 1, 1, 1]) + np.array(
        [[0, 0, 0, 100], [0, 0, 0, 50], [0, 0, 0, 0], [0, 0, 0, 0]]))
    assert not render(far, width=32, height=32).mask.any()  # the default camera misses it
    mask = render(far, width=32, height=32, camera=Camera.fit(far, width=32, height=32)).mask
    assert mask.sum() > 0.15 * 32 * 32 and mask[16, 16] and not mask[0].any() and not mask[-1].any()


@pytest.mark.parametrize("suffix, mode", [(".png", "RGBA"), (".jpg", "RGB"), (".webp", "RGB"),
                                          (".tif", "RGBA")])
def test_output_formats(tmp_path, capsys, suffix, mode):
    out = tmp_path / f"x{suffix}"
    assert main(["render", "sphere", "--size", "24x24", "-o", str(out)]) == 0
    assert Image.open(out).mode == mode  # (WebP stores an opaque image without alpha)


def test_a_bad_format_fails_before_rendering(tmp_path, capsys):
    out = tmp_path / "x.bmpx"
    code = main(["render", "no-such-mesh.obj", "-o", str(out)])  # the format is checked first
    assert code == 2 and "--output must end in one of .png" in capsys.readouterr().err
    assert not out.exists()


def test_dash_writes_png_to_stdout(tmp_path):
    r = subprocess.run([sys.executable, "-m", "phong", "render", "cube", "--size", "16x16", "-o", "-"],
                       capture_output=True, check=True)
    assert Image.open(io.BytesIO(r.stdout)).size == (16, 16) and b"wrote" not in r.stdout


def test_images_are_opaque_unless_transparent(tmp_path, capsys):
    out = tmp_path / "a.png"
    assert main(["render", "sphere", "--size", "24x24", "--color", "1,0,0,0.5", "-o", str(out)]) == 0
    assert (_img(out)[..., 3] == 255).all()
    assert main(["render", "sphere", "--size", "24x24", "--color", "1,0,0,0.5", "--transparent",
                 "-o", str(out)]) == 0
    img = _img(out)
    assert set(np.unique(img[..., 3])) == {0, 128}  # background 0, the material's alpha 0.5


def test_version_and_defaults_in_help():
    r = subprocess.run([sys.executable, "-m", "phong", "--version"], capture_output=True, text=True,
                       check=True)
    assert r.stdout.startswith("phong 0.")
    h = subprocess.run([sys.executable, "-m", "phong", "render", "--help"], capture_output=True,
                       text=True, check=True).stdout
    for text in ("(default: 512x512)", "(default: phong)", "(default: 40)", "(default: 0,1,0)",
                 "material precedence"):
        assert text in " ".join(h.split()), text


def test_empty_image_gets_a_warning(tmp_path, capsys):
    out = tmp_path / "e.png"
    assert main(["render", "sphere", "--size", "16x16", "--eye", "0,0,5", "--target", "0,0,10",
                 "-o", str(out)]) == 0
    assert "warning: the image is empty" in capsys.readouterr().err
    assert main(["render", "sphere", "--size", "16x16", "-o", str(out)]) == 0
    assert "warning" not in capsys.readouterr().err


def test_api_renders_the_cube_with_fit():
    f = render(cube(), Light.directional((0, 0, 1)), Material(), width=16, height=16,
               camera=Camera.fit(cube(), width=16, height=16, ortho=True, elevation=0))
    assert f.mask.sum() > 0
