"""`phong render` / `phong demo`: outputs, and one clear line with exit code 2 for bad input."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from phong.cli import main


def run(argv, capsys):
    """main() in-process: (exit code, stdout, stderr); argparse's own errors exit via SystemExit."""
    try:
        code = main(argv)
    except SystemExit as e:
        code = e.code
    out, err = capsys.readouterr()
    return code, out, err


def test_render_primitive_writes_png(tmp_path, capsys):
    out = tmp_path / "s.png"
    code, stdout, _ = run(["render", "sphere", "--size", "64x48", "--shading", "gouraud",
                           "--light", "point:pos=2,2,2:att=1,0.1,0.01:color=1,0.9,0.8",
                           "--light", "spot:pos=0,3,0:dir=0,-1,0:cutoff=25:exponent=4",
                           "-o", str(out)], capsys)
    assert code == 0 and str(out) in stdout
    img = np.asarray(Image.open(out))
    assert img.shape == (48, 64, 4)
    assert img[24, 32, :3].max() > img[0, 0, :3].max()  # the sphere is lit, the corner is background


def test_render_terms_written_beside(tmp_path, capsys):
    out = tmp_path / "t.png"
    code, _, _ = run(["render", "torus", "--size", "32x32", "--terms", "-o", str(out)], capsys)
    assert code == 0
    for term in ("ambient", "diffuse", "specular", "emission"):
        assert (tmp_path / f"t_{term}.png").exists()


@pytest.mark.parametrize(
    "argv, needle",
    [
        (["render", "sphere", "--shading", "toon"], "invalid choice: 'toon'"),
        (["render", "sphere", "--size", "0x10"], "--size must have width and height in [1, 16384]"),
        (["render", "sphere", "--size", "big"], "--size must be WxH"),
        (["render", "sphere", "--light", "laser:pos=1,2,3"], "--light kind must be one of"),
        (["render", "sphere", "--light", "spot:pos=0,1,0:cutoff=120"],
         "spot_cutoff must be in [0, 90] or exactly 180"),
        (["render", "sphere", "--light", "point:pos=1,2"], "--light pos needs 3 numbers"),
        (["render", "sphere", "--light", "point:wat=1"], "--light point field must be one of"),
        (["render", "sphere", "--shininess", "300"], "shininess must be in [0, 128]"),
        (["render", "sphere", "--color", "red"], "--color must be comma-separated numbers"),
        (["render", "no/such/mesh.obj"], "existing mesh file"),
        (["render", "sphere", "--fov", "0"], "--fov must be in [1, 170]"),
        (["render"], "the following arguments are required: mesh"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(argv, needle, capsys, tmp_path):
    if argv != ["render"]:
        argv = argv + ["-o", str(tmp_path / "x.png")]
    code, _, err = run(argv, capsys)
    assert code == 2
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert needle in lines[-1]
    assert "Traceback" not in err


def test_unreadable_mesh_file_is_one_line(tmp_path, capsys):
    bad = tmp_path / "bad.stl"
    bad.write_bytes(b"\x00\x01garbage")
    code, _, err = run(["render", str(bad), "-o", str(tmp_path / "o.png")], capsys)
    assert code == 2 and "bad.stl" in err and "Traceback" not in err


def test_help_documents_options_with_an_example():
    r = subprocess.run([sys.executable, "-m", "phong", "render", "--help"], capture_output=True,
                       text=True, check=True)
    for opt in ("--shading", "--light", "--shininess", "--terms", "--size", "--eye", "examples:"):
        assert opt in r.stdout


def test_entry_point_runs_the_demo(tmp_path):
    out = tmp_path / "demo.png"
    r = subprocess.run([sys.executable, "-m", "phong", "demo", "-o", str(out)], capture_output=True,
                       text=True)
    assert r.returncode == 0, r.stderr
    img = np.asarray(Image.open(out))
    assert img.shape[0] > 300 and img.shape[1] >= 1200


def test_demo_compile_examples_renders_what_the_examples_use(tmp_path):
    """`make demo` runs `phong demo --compile-examples`: the README's and the tutorial's
    kernels are compiled by tiny renders of each (whose own values other tests check)."""
    out = tmp_path / "demo.png"
    r = subprocess.run([sys.executable, "-m", "phong", "demo", "-o", str(out),
                        "--compile-examples"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "compiled the kernels" in r.stdout and out.is_file()
