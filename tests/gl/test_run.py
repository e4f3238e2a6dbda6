"""`phong run` and phong.gl._run.run_program on the classic programs in tests/gl/classic.

Each program is run unchanged (``from OpenGL.GL import *`` ...) and its frame
checked for concrete properties: the clear colour at the corners, lit colours
at known pixels against values computed here from the lighting equation
(docs/GL-SEMANTICS.md §1), symmetries, and what shading / culling / normalisation must
change. The conformance suite compares the same programs with Mesa pixel by pixel.
"""

import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from phong.gl._run import run_program

CLASSIC = Path(__file__).parent / "classic"
REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(autouse=True)
def ctx():  # the GL conftest's per-test context is not wanted: programs make their own
    yield


_CACHE: dict = {}


def frame(name, *argv, frames=1, size=None):
    key = (name, argv, frames, size)
    if key not in _CACHE:
        _CACHE[key] = run_program(CLASSIC / f"{name}.py", argv=argv, frames=frames, size=size)
    out = _CACHE[key]
    return out if frames > 1 else out[0]


def rgb8(c):
    return [int(v) for v in np.rint(np.clip(np.asarray(c, np.float64), 0, 1) * 255)]


def unit(v):
    v = np.asarray(v, np.float64)
    return v / np.linalg.norm(v)


def directional(n, light_dir, diffuse, specular=(0, 0, 0), shininess=0.0, ambient=0.2 * 0.2,
                emission=0.0):
    """GL's equation for one directional white light, infinite viewer (docs/GL-SEMANTICS.md §1)."""
    n, L = unit(n), unit(light_dir)
    h = unit(L + np.array([0, 0, 1.0]))
    ndl = max(float(n @ L), 0.0)
    spec = max(float(n @ h), 0.0) ** shininess if ndl > 0 else 0.0
    return (np.asarray(emission) + ambient + ndl * np.asarray(diffuse, float)
            + spec * np.asarray(specular, float))


def corners(img):
    h, w = img.shape[:2]
    return [img[0, 0].tolist(), img[0, w - 1].tolist(), img[h - 1, 0].tolist(),
            img[h - 1, w - 1].tolist()]


def close(actual, expected, tol):
    return np.abs(np.asarray(actual[:3], int) - np.asarray(expected, int)).max() <= tol


# --- the programs ----------------------------------------------------------------------


def test_light_sphere():
    img = frame("light")
    assert img.shape == (256, 256, 4)
    assert corners(img) == [[0, 0, 0, 255]] * 4
    # the pole (0, 0, 1) faces the viewer at the centre: docs/GL-SEMANTICS.md §5's worked value
    c = directional((0, 0, 1), (1, 1, 1), [0.8] * 3, [1.0] * 3, 50)
    assert rgb8(c) == [129] * 3
    assert close(img[128, 128], rgb8(c), 2)
    # the highlight where n = h = normalize(L + v): saturated white
    h = unit(unit((1, 1, 1)) + np.array([0, 0, 1]))
    col, row = 128 + h[0] / 1.5 * 128, 128 - h[1] / 1.5 * 128
    assert img[int(row), int(col), :3].min() >= 250
    # light from (1,1,1): the upper right is brighter than the lower left
    assert img[60:100, 156:196, 0].mean() > img[156:196, 60:100, 0].mean() + 50
    # grey everywhere: the light and the material are white / grey
    assert np.all(img[..., 0] == img[..., 1]) and np.all(img[..., 1] == img[..., 2])


def test_material_grid():
    img = frame("material")
    assert img.shape == (384, 512, 4)
    assert corners(img) == [[0, 26, 26, 255]] * 4  # glClearColor(0, 0.1, 0.1)
    light = (0, 3, 2)
    no, grey, yellow = [0, 0, 0], [0.7] * 3, [0.8, 0.8, 0.2]
    diffuse = [0.1, 0.5, 0.8]
    for y, amb in ((3.0, no), (0.0, grey), (-3.0, yellow)):
        for x, spec, shine, emission in ((-3.75, 0, 0, 0), (-1.25, 1, 5, 0), (1.25, 1, 100, 0),
                                         (3.75, 0, 0, [0.3, 0.2, 0.2])):
            # the sphere's pole faces the viewer at its centre
            want = directional((0, 0, 1), light, diffuse, [spec] * 3, shine,
                               ambient=0.4 * np.array(amb), emission=emission)
            col, row = int((x + 6) / 12 * 512), int((4.5 - y) / 9 * 384)
            # the pixel centre is 0.7 px from the pole: a little of the first ring's colour
            # (a broad shininess-5 highlight changes fast there)
            tol = 8 if shine == 5 else 4
            assert close(img[row, col], rgb8(want), tol), (x, y, img[row, col], rgb8(want))
    # shininess 100 gives a far smaller highlight than 5 (red is nearly all specular)
    low, high = img[22:107, 160:245, 0].astype(int), img[22:107, 267:352, 0].astype(int)
    assert (low > 100).sum() > 5 * (high > 100).sum() > 0


def test_movelight_follows_the_modelview():
    frames = frame("movelight", frames=4)  # spin 0, 30, 60, 90 (a timer step per frame)
    assert len(frames) == 4
    f0, f3 = (f[..., :3].astype(int) for f in (frames[0], frames[3]))
    # the light marker: an unlit cyan cube in front of the torus's hole, spin 0
    assert frames[0][128, 128].tolist() == [0, 255, 255, 255]
    # spin 0: the light is on the axis -- top and bottom of the torus lit alike
    top, bottom = f0[40:100].mean(), f0[156:216].mean()
    assert abs(top - bottom) < 0.01 * max(top, bottom)
    # the marker (drawn under the same rotation) moves down the screen as spin grows
    rows = [np.nonzero(np.all(f[..., :3] == [0, 255, 255], axis=-1))[0] for f in frames]
    assert rows[0].mean() == 127.5 and all(r.size and r.min() > 190 for r in rows[1:])
    # spin 90: the light is in the torus's plane below it; what faces it is the inner
    # side of the upper arc -- the upper half is the lit one
    assert f3[40:100].mean() > 2 * f3[156:216].mean()
    assert not np.array_equal(frames[1], frames[2])


def test_scene_flat_and_smooth():
    img = frame("scene")
    assert img.shape == (256, 512, 4)
    assert corners(img) == [[0, 0, 0, 255]] * 4
    flat, smooth = img[:, :256, :3], img[:, 256:, :3]
    # the same geometry in both viewports
    np.testing.assert_array_equal(flat.any(-1), smooth.any(-1))
    # flat: one colour per facet -- most neighbouring pixels inside a shape are equal
    def equal_neighbours(a):
        a = a.astype(int)
        left, right = a[:, :-1], a[:, 1:]
        inside = (left.sum(-1) > 0) & (right.sum(-1) > 0)
        return (np.all(left == right, axis=-1) & inside).sum() / inside.sum()
    assert equal_neighbours(flat) > 0.7 and equal_neighbours(smooth) < 0.4


def test_spotlight_disc():
    img = frame("spotlight")
    ambient = rgb8([0.2 * 0.2] * 3)
    assert ambient == [10] * 3
    assert [c[:3] for c in corners(img)] == [ambient] * 4  # outside the cone
    centre = rgb8([0.04 + 0.8] * 3)  # straight below: n.L = 1, spot = 1
    assert close(img[128, 128], centre, 1)
    # inside the cone at 0.4 from the axis: d = |(0.4, 0, -2)|, spot = cos^2
    p = np.array([0.4, 0, 0])
    L = unit(np.array([0, 0, 2.0]) - p)
    want = 0.04 + 0.8 * L[2] * L[2] ** 2
    col = int(128 + 0.4 / 4 * 256)
    assert close(img[128, col], rgb8([want] * 3), 2)
    # the disc of radius 2 tan 30 = 1.155 (74 px): lit well inside, dark well outside
    assert img[128, 128 + 60, 0] > 100 and img[128, 128 + 90, 0] == 10
    # inside the disc: symmetric left-right and up-down, up to the interpolation across
    # the quads' diagonals (the edge, cut per vertex, is jagged and not symmetric)
    g = img[..., 0].astype(int)
    yy, xx = np.mgrid[:256, :256]
    disc = (yy - 127.5) ** 2 + (xx - 127.5) ** 2 < 60 ** 2
    assert np.abs(g - g[:, ::-1])[disc].max() <= 3 and np.abs(g - g[::-1, :])[disc].max() <= 3


def test_two_sided_lighting():
    img = frame("twoside")
    assert corners(img)[0] == [0, 0, 0, 255]
    # front quad: front material, n . L = 1; back quad: back material with -n
    assert img[64, 64].tolist() == rgb8(0.04 + np.array([0.2, 0.4, 1.0])) + [255]
    assert img[64, 192].tolist() == rgb8(0.04 + np.array([1.0, 0.8, 0.2])) + [255]
    assert rgb8(0.04 + np.array([1.0, 0.8, 0.2])) == [255, 214, 61]
    # the tube shows both its outside (blue) and, through the open end, its inside (gold)
    tube = img[150:256, 60:196, :3].astype(int).reshape(-1, 3)
    lit = tube[tube.sum(1) > 60]
    assert (lit[:, 2] > lit[:, 0] + 40).sum() > 200   # front faces
    assert (lit[:, 0] > lit[:, 2] + 40).sum() > 200   # back faces


def test_eight_lights():
    img = frame("lights8")
    colours = [(1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 1, 1), (0, 0, 1), (1, 0, 1), (1, 1, 1),
               (1, 0.5, 0)]
    lights = [(1.5 * math.cos(math.radians(45 * i)), 1.5 * math.sin(math.radians(45 * i)), 0.5)
              for i in range(8)]

    def lit(x, y):
        c = np.full(3, 0.04)
        for pos, col in zip(lights, colours, strict=True):
            L = unit(np.array(pos) - (x, y, 0))
            c += 0.8 * 0.25 * np.array(col) * max(L[2], 0)
        return c

    for x, y in ((0.0, 0.0), (1.5, 0.0), (0.0, -1.5), (-1.0, 1.0)):
        col, row = int((x + 2) / 4 * 256), int((2 - y) / 4 * 256)
        px, py = (col + 0.5) / 256 * 4 - 2, 2 - (row + 0.5) / 256 * 4  # the pixel centre
        assert close(img[row, col], rgb8(lit(px, py)), 2), (x, y)
    # under the red light red dominates, under the blue one blue
    assert img[128, 224, 0] > img[128, 224, 2] + 30
    assert img[128, 32, 2] > img[128, 32, 0] + 30


def test_color_material_tracks_diffuse():
    img = frame("colormat")
    want = directional((0, 0, 1), (1, 1, 1), [0.8, 0.2, 0.2], [1.0] * 3, 25)
    assert close(img[128, 128], rgb8(want), 2)
    assert img[128, 128, 0] > 2 * img[128, 128, 1]  # the tracked colour is red


def test_scaled_normals():
    img = frame("scalednormals")
    assert img.shape == (256, 384, 4)
    assert corners(img)[0] == [26, 26, 26, 255]
    # glScalef(0.5): the eye-space normal is (0, 0, 2) -- diffuse 0.4 doubles to 0.8
    assert img[64, 64].tolist() == rgb8([0.8] * 3) + [255]
    assert img[64, 192].tolist() == rgb8([0.4] * 3) + [255]  # GL_NORMALIZE
    assert img[64, 320].tolist() == rgb8([0.4] * 3) + [255]  # GL_RESCALE_NORMAL
    # the spheres: unnormalised brighter; normalize and rescale agree
    left, mid, right = (img[150:230, c - 40:c + 40, 0].astype(int) for c in (64, 192, 320))
    assert left.mean() > 1.5 * mid.mean()
    assert np.abs(mid - right).max() <= 1


def test_display_list_cubes_with_culling():
    frames = frame("cubes", frames=3)
    first = frames[0]
    assert corners(first) == [[0, 0, 0, 255]] * 4
    # the unrotated cube's front face: culling kept the back face (drawn later, no depth
    # test, ambient only) from covering it
    want = rgb8(0.04 + np.array([0.9, 0.6, 0.2]))
    assert want == [240, 163, 61]
    assert first[60, 60, :3].tolist() == want
    assert first[60, 60].tolist() == frames[2][60, 60].tolist()
    # the idle callback turns the other three between frames
    assert not np.array_equal(frames[0][128:, 128:], frames[2][128:, 128:])


def test_teapot_culled_clockwise():
    img = frame("teapot")
    assert corners(img) == [[51, 51, 64, 255]] * 4
    mask = np.any(img[..., :3] != [51, 51, 64], axis=-1)
    rows, cols = np.nonzero(mask)
    # spout toward +x reaches farther from the centre than the handle; lid up
    assert cols.max() - 128 > 128 - cols.min()
    assert mask[rows.min(), 120:136].any()
    # glFrontFace(GL_CW) + back-face culling removes nothing visible: the same image
    nocull = frame("teapot", "nocull")
    assert np.count_nonzero(np.any(img != nocull, axis=-1)) <= 20
    # gold, lit from above: the body is warm and bright
    body = img[mask]
    assert body[:, 0].mean() > body[:, 2].mean() + 40


# --- the runner --------------------------------------------------------------------------


def test_size_override_and_argv(tmp_path):
    img = frame("light", size=(96, 64))
    assert img.shape == (64, 96, 4)
    prog = tmp_path / "args.py"
    prog.write_text("import sys\nfrom OpenGL.GL import *\nimport OpenGL\n"
                    "OUT = (sys.argv, __name__, OpenGL.__version__)\n"
                    "open(sys.argv[1], 'w').write(repr(OUT))\n")
    out = tmp_path / "out.txt"
    run_program(prog, argv=[str(out), "x"])
    argv, name, version = eval(out.read_text())
    assert argv == [str(prog), str(out), "x"] and name == "__main__" and version == "3.1.10"


def test_program_without_glut_gives_its_context(tmp_path):
    prog = tmp_path / "bare.py"
    prog.write_text("from OpenGL.GL import *\nglClearColor(0, 1, 0, 1)\n"
                    "glClear(GL_COLOR_BUFFER_BIT)\nglFlush()\n")
    (img,) = run_program(prog)
    assert img[0, 0].tolist() == [0, 255, 0, 255]


def test_imports_are_served_for_the_run_only(tmp_path):
    import OpenGL  # the real PyOpenGL package, if the test environment has it

    prog = tmp_path / "imp.py"
    prog.write_text("import OpenGL.GL as G, OpenGL.GLUT, OpenGL.GLU, OpenGL.error\n"
                    "import phong.gl.GL\nassert G is phong.gl.GL\n"
                    "from OpenGL.GL import glClear\n"
                    "try:\n    import OpenGL.raw.GL\nexcept ImportError as e:\n"
                    "    assert 'phong run serves' in str(e)\nelse:\n    raise AssertionError\n"
                    "from OpenGL.GLUT import *\nglutInit()\nglutCreateWindow(b'x')\n"
                    "glutDisplayFunc(lambda: None)\nglutMainLoop()\n")
    run_program(prog)
    assert sys.modules["OpenGL"] is OpenGL


def test_error_checking_flag_forwarded_and_restored(tmp_path):
    import phong.gl

    prog = tmp_path / "flag.py"
    prog.write_text("import OpenGL\nOpenGL.ERROR_CHECKING = False\n"
                    "from OpenGL.GL import *\nglEnd()\nassert glGetError() == GL_INVALID_OPERATION\n")
    before = phong.gl.ERROR_CHECKING
    run_program(prog)
    assert phong.gl.ERROR_CHECKING == before


def test_program_exceptions_propagate(tmp_path):
    prog = tmp_path / "crash.py"
    prog.write_text("def f():\n    raise KeyError('boom')\nf()\n")
    with pytest.raises(KeyError):
        run_program(prog)
    with pytest.raises(FileNotFoundError):
        run_program(tmp_path / "missing.py")


# --- the command line --------------------------------------------------------------------


def phong(*args, cwd=None):
    env = dict(os.environ, PYTHONPATH=str(REPO / "src"))
    return subprocess.run([sys.executable, "-m", "phong", "run", *map(str, args)],
                          capture_output=True, text=True, cwd=cwd, env=env, timeout=300)


def test_cli_writes_the_same_frame(tmp_path):
    r = phong(CLASSIC / "light.py", "-o", tmp_path / "lit.png")
    assert r.returncode == 0, r.stderr
    png = np.asarray(Image.open(tmp_path / "lit.png"))
    np.testing.assert_array_equal(png, frame("light"))


def test_cli_numbered_frames(tmp_path):
    r = phong(CLASSIC / "cubes.py", "--frames", "3", "--size", "64x48", "-o", tmp_path / "c.png")
    assert r.returncode == 0, r.stderr
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == ["c_0000.png", "c_0001.png", "c_0002.png"]
    assert Image.open(tmp_path / "c_0002.png").size == (64, 48)


def test_cli_default_output_name(tmp_path):
    r = phong(CLASSIC / "spotlight.py", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "spotlight.png").is_file()


@pytest.mark.parametrize("args", [["--size", "12"], ["--size", "0x10"], ["--frames", "0"],
                                  ["--frames", "x"]])
def test_cli_bad_options_exit_2_one_line(tmp_path, args):
    r = phong(CLASSIC / "light.py", *args, "-o", tmp_path / "x.png")
    assert r.returncode == 2
    assert len(r.stderr.strip().splitlines()) == 1, r.stderr


def test_cli_missing_program_exit_2(tmp_path):
    r = phong(tmp_path / "nope.py")
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1


def test_cli_crash_prints_the_program_traceback_exit_1(tmp_path):
    prog = tmp_path / "crash.py"
    prog.write_text("from OpenGL.GL import *\n\ndef draw():\n    glLightf(GL_LIGHT0, "
                    "GL_SPOT_CUTOFF, 95.0)\n\ndraw()\n")
    r = phong(prog, "-o", tmp_path / "x.png")
    assert r.returncode == 1
    assert "Traceback" in r.stderr and "crash.py\", line 4, in draw" in r.stderr
    assert "GLError" in r.stderr and "runpy" not in r.stderr
    assert not (tmp_path / "x.png").exists()


def test_package_level_run_program():
    import phong.gl

    (img,) = phong.gl.run_program(CLASSIC / "light.py")
    np.testing.assert_array_equal(img, frame("light"))


def test_program_driving_its_own_loop_stops_after_n_frames(tmp_path):
    prog = tmp_path / "loop.py"
    prog.write_text(
        "from OpenGL.GL import *\nfrom OpenGL.GLUT import *\n"
        "glutInit()\nglutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)\n"
        "glutInitWindowSize(8, 8)\nglutCreateWindow(b'loop')\nshade = [0.0]\n"
        "def display():\n    glClearColor(shade[0], 0, 0, 1)\n    glClear(GL_COLOR_BUFFER_BIT)\n"
        "    glutSwapBuffers()\n    shade[0] += 0.25\n"
        "glutDisplayFunc(display)\nwhile True:\n    glutMainLoopEvent()\n")
    frames = run_program(prog, frames=3)
    assert [f[0, 0, 0] for f in frames] == [0, 64, 128]


def test_glu_quadrics():
    img = frame("quadrics")
    assert corners(img) == [[0, 0, 0, 255]] * 4
    # a disk faces +z: global ambient 0.5*0.5 + diffuse 0.6 (n.L) + specular (n.h)^50
    want = rgb8([0.25 + float(directional((0, 0, 1), (1, 1, 1), 0.6, 1.0, 50, ambient=0))] * 3)
    assert want == [153] * 3

    def px(x, y):  # glOrtho(-2, 2, -2, 2) on 256x256
        return img[int((2 - y) / 4 * 256), int((x + 2) / 4 * 256)]

    assert px(-1.0 + 0.5, -1.0)[:3].tolist() == want  # the disk's ring
    assert px(-1.0, -1.0)[:3].tolist() == [0, 0, 0]  # its hole (inner radius 0.25)
    # gluPartialDisk(start 10, sweep 270): GLU's angles run from +y toward +x
    a_in, a_out = math.radians(145), math.radians(325)
    assert px(1.0 + 0.5 * math.sin(a_in), -1.0 + 0.5 * math.cos(a_in))[:3].tolist() == want
    assert px(1.0 + 0.5 * math.sin(a_out), -1.0 + 0.5 * math.cos(a_out))[:3].tolist() == [0] * 3
    # the sphere's pole (GLU: +z) faces the viewer: about the disk's colour at its centre
    assert close(px(-1.0, 1.0), want, 3)
    # GLU_FLAT + GL_FLAT cylinder: facets of one colour
    cyl = img[20:110, 150:235, 0].astype(int)
    inside = (cyl[:, :-1] > 0) & (cyl[:, 1:] > 0)
    assert ((cyl[:, :-1] == cyl[:, 1:]) & inside).sum() > 0.8 * inside.sum()


def test_vbo_program_buffers_and_sub_data():
    """vbo.py: buffer-drawn sphere and ring; glBufferSubData recolours the ring's upper half."""
    first, second = frame("vbo", frames=2)
    assert first.shape == (192, 320, 4)
    assert corners(first) == [rgb8((0.1, 0.1, 0.15)) + [255]] * 4
    sphere, ring = first[:, :160], first[:, 160:]
    lit = sphere[..., :3].astype(int).sum(-1)
    y, x = np.unravel_index(np.argmax(lit), lit.shape)
    cy, cx = np.argwhere(lit > lit.min()).mean(0)
    assert x > cx and y < cy                        # highlight toward the light: upper right
    assert (ring[..., :3] != first[0, 0, :3]).any(-1).sum() > 2000   # the ring is drawn
    np.testing.assert_array_equal(first[:, :160], second[:, :160])   # the static sphere
    changed = (first[:, 160:] != second[:, 160:]).any(-1)
    rows = np.nonzero(changed.any(1))[0]
    assert rows.size and rows.max() < 110            # only the refreshed (upper) half moved


def test_bezmesh_evaluated_surface():
    """bezmesh.py: glEvalMesh2 of a lit bicubic patch with GL_AUTO_NORMAL."""
    img = frame("bezmesh")
    assert corners(img) == [[0, 0, 0, 255]] * 4
    lit = img[..., :3].astype(int).sum(-1)
    assert (lit > 0).sum() > 10000                  # the patch covers the middle
    assert lit[128, 128] > 0
    assert img[..., 0].max() == 255                 # white specular highlight
    # ambient: global 0.2·a_cm + light 0.2·a_cm with a_cm = 0.2 (the default) = 0.08
    floor = rgb8([0.2 * 0.2 + 0.2 * 0.2] * 3)[0]
    assert img[..., 0][lit > 0].min() >= floor - 1
    assert (img[..., 0][lit > 0] > floor + 40).mean() > 0.5   # mostly lit by diffuse too


# --- fragment operations (issue 18) -------------------------------------------------------


def test_alpha_transparent_spheres():
    img = frame("alpha").astype(int)
    assert corners(img) == [[38, 38, 51, 255]] * 4       # glClearColor(0.15, 0.15, 0.2)
    # the transparent spheres let the background through: darker than the opaque one,
    # and their blue / red tint shows over it
    left, right = img[150, 90] - [38, 38, 51, 255], img[150, 170] - [38, 38, 51, 255]
    assert left[0] > left[2] > 0 and right[2] > right[0] > 0
    # over the opaque yellow sphere the red sphere mixes red into yellow: red stays high,
    # and blue (none in either diffuse colour) stays low
    mix = img[128, 128]
    assert mix[0] > mix[1] > mix[2]
    # the highlights stay white (separate specular) on the opaque sphere
    assert img[90, 128, :3].min() >= 140 and img[90, 128, :2].min() == 255


def test_fog_row_fades_into_the_fog_colour():
    img = frame("fog").astype(int)
    assert corners(img) == [[128, 128, 128, 255]] * 4
    band = 384 // 3
    for b in range(3):   # bottom EXP2, middle EXP, top LINEAR (image rows run down)
        contrast = []
        for k in range(5):
            col = int((-2.0 + k + 2.5) / 5 * 384)
            row = 383 - (b * band + int((0.8 + 0.1 * -k) / 1.6 * band))
            r, g, _b, _a = img[row, col]
            contrast.append(r - g)                        # the red material against grey
        assert contrast[0] > 50 and contrast == sorted(contrast, reverse=True), (b, contrast)
        assert contrast[-1] < contrast[0] / 2


def test_stencil_masked_scene_with_scissored_clear():
    img = frame("stencil").astype(int)
    # the scissored clear: the lower left 96×80 pixels dark red, the rest black
    assert img[255, 0].tolist() == [102, 0, 0, 255] and img[176, 5].tolist() == [102, 0, 0, 255]
    assert img[175, 0].tolist() == [0, 0, 0, 255] and img[255, 96].tolist() == [0, 0, 0, 255]
    # inside the diamond the yellow sphere, outside it the blue torus, never the reverse
    centre = img[128, 128]
    assert centre[0] > 100 and centre[1] > 100 and centre[2] < 30
    for col in (90, 166):                                 # in the diamond, off the sphere:
        assert img[128, col].tolist() == [0, 0, 0, 255]   # the torus is masked out there
    blue = (img[..., 2] > img[..., 0] + 40).sum()
    assert blue > 2000                                    # the torus outside the diamond


def test_textured_lit_checkerboard():
    img = frame("texlit").astype(int)
    assert corners(img) == [[0, 0, 0, 255]] * 4
    left = img[60:180, 40:150, :3]
    # MODULATE: the dark squares (40, 40, 90) keep their blue tint under the lit colour,
    # the light ones are grey-white; both kinds cover a good share of the quad
    dark = (left[..., 2] > left[..., 0] + 15) & (left.sum(-1) > 0)
    light = (np.abs(left[..., 2] - left[..., 0]) < 15) & (left[..., 0] > 100)
    assert dark.sum() > 2000 and light.sum() > 2000
    # separate specular: the highlight (the secondary colour, added after texturing)
    # saturates to white
    assert (img[..., :3].min(-1) == 255).sum() > 20
    # GL_LINEAR on the right quad blends the squares' colours: more distinct values
    right = img[60:180, 190:300, :3]
    assert len(np.unique(right.reshape(-1, 3), axis=0)) > len(np.unique(left.reshape(-1, 3),
                                                                        axis=0))


def test_light_mapped_room():
    """lightmap.py: base texture × light map (units 0 and 1) × a combiner tint (unit 2)."""
    img = frame("lightmap").astype(int)
    clear = rgb8([0.05, 0.05, 0.08])
    assert [c[:3] for c in corners(img)[:2]] == [clear] * 2
    floor = img[140:240, 40:280, :3]
    # the light map's spots: far brighter than its 0.25 floor level, and warm (unit 2's
    # tint by the map's alpha); the dim parts keep the bricks' own red
    bright = floor.sum(-1) > 450
    dim = (floor.sum(-1) < 120) & (floor.sum(-1) > 0)
    assert bright.sum() > 1500 and dim.sum() > 3000
    assert (floor[bright][:, 0] - floor[bright][:, 2] > 60).mean() > 0.9
    # the wall (vertex arrays, one texture-coordinate array per unit): mortar lines
    # (grey) between red bricks
    wall = img[20:70, 80:240, :3]
    grey = (np.abs(wall[..., 0] - wall[..., 2]) < 15) & (wall[..., 0] > 40)
    red = wall[..., 0] > wall[..., 2] + 20
    assert grey.sum() > 300 and red.sum() > 1500


def test_tessellated_polygons_with_holes():
    """tess.py: GLU-tessellated rectangle with a hole, a combined star, a GLU 1.1 ring."""
    img = frame("tess")
    h = img.shape[0]
    clear = rgb8([0.1, 0.1, 0.2])
    assert [c[:3] for c in corners(img)] == [clear] * 4

    def at(x, y):   # GL window coordinates (gluOrtho2D over the window)
        return img[h - 1 - y, x, :3].tolist()

    red = rgb8(directional((0, 0, 1), (0.3, 0.4, 1), [0.8, 0.2, 0.2], [0.5] * 3, 20))
    assert close(at(60, 60), red, 1) and close(at(190, 190), red, 1)
    assert at(125, 100) == clear                  # inside the triangular hole
    green = rgb8(directional((0, 0, 1), (0.3, 0.4, 1), [0.2, 0.7, 0.3], [0.5] * 3, 20))
    assert close(at(204, 214), green, 1)
    assert at(220, 230) == clear                  # the square hole (gluNextContour)
    assert at(325, 100) != clear and at(325, 170) != clear   # the star, its centre included
    assert at(250, 100) == clear                  # between the star's left points


def test_nurbs_surfaces():
    """nurbs.py: two lit NURBS surfaces through gluNurbsSurface (GLU_DOMAIN_DISTANCE)."""
    img = frame("nurbs")
    assert corners(img) == [[0, 0, 0, 255]] * 4
    lit = img[..., :3].astype(int).sum(-1)
    w = img.shape[1]
    assert (lit[:, : w // 2] > 0).sum() > 5000 and (lit[:, w // 2:] > 0).sum() > 5000
    assert img[..., 0].max() >= 250                 # a specular highlight


def test_red_book_nurbs_surface():
    """surface.py: Red Book surface.c, default GLU_PATH_LENGTH sampling, lit."""
    img = frame("surface")
    assert corners(img) == [[0, 0, 0, 255]] * 4
    lit = img[..., :3].astype(int).sum(-1)
    assert (lit > 0).sum() > 15000 and lit[160, 160] > 0
    assert img[..., 0].max() >= 250                 # the specular highlight


def test_nurbs_outline_program():
    """nurbsoutline.py: GLU_OUTLINE_POLYGON / GLU_OUTLINE_PATCH surfaces and a NURBS curve."""
    img = frame("nurbsoutline")
    assert img.shape == (256, 384, 4)
    r, g, b = (img[..., k].astype(int) for k in range(3))
    green = (g > 200) & (r < 120)
    yellow = (r > 240) & (g > 180) & (b < 80)
    magenta = (r > 200) & (b > 200) & (g < 120)
    w = img.shape[1]
    assert green[:, : w // 2].sum() > 1500 and green[:, w // 2:].sum() == 0
    assert yellow[:, w // 2:].sum() > 200 and yellow[:, : w // 3].sum() == 0
    assert magenta.sum() > 300


def test_stroke_text_program():
    img = frame("stroketext")
    assert img.shape == (200, 400, 4)
    assert corners(img) == [rgb8([0.1, 0.1, 0.12]) + [255]] * 4
    yellow = (img[..., 0] > 200) & (img[..., 1] > 170) & (img[..., 2] < 120)
    cyan = (img[..., 0] < 140) & (img[..., 1] > 200) & (img[..., 2] > 220)
    ys, xs = np.nonzero(yellow)
    # the Roman title: baseline 160 px up (row 40 from the top), cap height 0.2 * 100 font units
    assert ys.min() >= 200 - 160 - 0.2 * 119.048 - 1 and ys.max() <= 200 - 160 + 0.2 * 33.34 + 1
    assert xs.min() >= 12
    ys, xs = np.nonzero(cyan)
    # two monospaced lines centred with glutStrokeLength: the widest line's 13 advances
    assert abs((xs.min() + xs.max()) / 2 - 200) < 6
    assert xs.max() - xs.min() < 0.15 * 13 * 104.762
    assert ys.max() - ys.min() > 0.15 * 152.381 * 0.9     # the newline went one height down


def test_glu_line_styles_program():
    img = frame("quadlines")
    h, w = img.shape[:2]
    drawn = (img[..., :3] != img[0, 0, :3]).any(-1)
    quads = [drawn[:h // 2, :w // 2], drawn[:h // 2, w // 2:], drawn[h // 2:, :w // 2],
             drawn[h // 2:, w // 2:]]
    assert all(q.sum() > 100 for q in quads)
    # the GLU_LINE disk has no normals: every line is lit with the current normal
    # (0, 0.6, 0.8) and one white directional light from (1, 1, 1): one colour
    disk = img[h // 2:, :w // 2][quads[2]]
    assert len(np.unique(disk[:, :3], axis=0)) == 1


def test_wire_shapes_program():
    img = frame("wireshapes")
    h, w = img.shape[:2]
    assert corners(img) == [rgb8([0.05, 0.05, 0.08]) + [255]] * 4
    drawn = (img[..., :3] != img[0, 0, :3]).any(-1)
    for row in range(3):
        for col in range(4):
            cell = drawn[row * h // 3:(row + 1) * h // 3, col * w // 4:(col + 1) * w // 4]
            assert 30 < cell.sum() < 0.5 * cell.size, (row, col)  # lines, not faces
    # the solid sphere inside the wire one fills its centre, lit from (1, 2, 3)
    cx, cy = round(w / 8), round(h / 6)
    assert drawn[cy - 3:cy + 4, cx - 3:cx + 4].all()


def test_hud_bitmap_text_program():
    """hud.py: bitmap text drawn (it drew nothing before glBitmap existed)."""
    img = frame("hud")
    assert img.shape == (300, 400, 4)
    yellow = (img[..., 0] == 255) & (img[..., 1] == rgb8([0.9])[0]) & (img[..., 2] == rgb8([0.3])[0])
    ys, xs = np.nonzero(yellow)
    # the Times Roman 24 title at (10, H - 30): its glyphs within the font's 29-row cell,
    # rows 263..291 from the bottom (yorig 7) = 8..37 from the top
    assert len(ys) > 150 and xs.min() >= 10 and 8 <= ys.min() and ys.max() <= 37
    red = (img[..., 0] == 255) & (img[..., 1] == rgb8([0.3])[0])
    assert red.sum() == 28   # the 8×8 glWindowPos frame


def test_pick_program(capsys):
    """pick.py: the selection pass finds sphere 2 (lower right) and it is drawn red."""
    _CACHE.pop(("pick", (), 1, None), None)
    img = frame("pick")
    assert "hit: names [2] near 0.94" in capsys.readouterr().out
    red = (img[..., 0] > 150) & (img[..., 1] < 80)
    ys, xs = np.nonzero(red)
    assert red.sum() > 200 and xs.min() > 128 and ys.min() > 128   # right half, bottom half


def test_mipmapped_floor():
    img = frame("mipfloor").astype(int)
    left = img[120:240, 0:150, :3]
    # the levels' own colours appear in bands toward the horizon: yellow near, then
    # magenta, red, green (each level chosen by the level of detail)
    yellow = (left[..., 0] > 120) & (left[..., 1] > 120) & (left[..., 2] < 60)
    magenta = (left[..., 0] > 120) & (left[..., 1] < 60) & (left[..., 2] > 120)
    red = (left[..., 0] > 120) & (left[..., 1] < 60) & (left[..., 2] < 60)
    assert yellow.sum() > 300 and magenta.sum() > 100 and red.sum() > 50
    rows = np.nonzero(yellow.any(1))[0], np.nonzero(red.any(1))[0]
    assert rows[0].mean() > rows[1].mean()   # yellow (level 0) nearer (lower) than red


def test_sphere_mapped_teapot():
    img = frame("spheremap").astype(int)
    assert corners(img) == [[0, 0, 0, 255]] * 4
    teapot = img[60:180, 40:170, :3]
    # the sky (blue) and the ground (brown) of the environment both show on the teapot
    sky = (teapot[..., 2] > teapot[..., 0] + 30) & (teapot[..., 2] > 120)
    ground = (teapot[..., 0] > teapot[..., 2] + 15) & (teapot.sum(-1) > 40)
    assert sky.sum() > 300 and ground.sum() > 100


def test_accanti_program_antialiases():
    """accanti.py: `phong run` gives a GLUT_ACCUM window; the 8 jittered frames average to
    partly covered edge pixels (docs/GL-SEMANTICS.md §16: in linear light, as Mesa)."""
    img = frame("accanti").astype(int)
    assert img.shape == (250, 250, 4)
    assert corners(img) == [[0, 0, 0, 255]] * 4
    # flat shading alone gives one colour per visible face; the edges add many more
    assert len(np.unique(img.reshape(-1, 4), axis=0)) > 600
    # silhouettes: pixels next to the black background that are neither black nor the
    # colour of an inner neighbour (8-sample partial coverage)
    core = img[1:-1, 1:-1, :3]
    black = (img[..., :3] == 0).all(-1)
    touches_bg = black[:-2, 1:-1] | black[2:, 1:-1] | black[1:-1, :-2] | black[1:-1, 2:]
    partial = touches_bg & ~black[1:-1, 1:-1] & (core.sum(-1) < 120)
    assert partial.sum() > 150


def test_dof_program_blurs_all_but_the_focal_plane():
    img = frame("dof").astype(int)
    assert img.shape == (400, 400, 4)
    assert len(np.unique(img.reshape(-1, 4), axis=0)) > 2000


def test_feedback_program(capsys):
    """feedback.py: the records Mesa 22.3 writes (docs/GL-SEMANTICS.md §17): the strip's
    two segments as GL_LINE_TOKENs, the pass-throughs, no record for the outside point."""
    _CACHE.pop(("feedback", (), 1, None), None)
    img = frame("feedback")
    out = capsys.readouterr().out.split()
    tokens = [w for w in out if w.startswith("GL_")]
    assert tokens == ["GL_LINE_TOKEN", "GL_LINE_TOKEN", "GL_PASS_THROUGH_TOKEN",
                      "GL_PASS_THROUGH_TOKEN", "GL_POINT_TOKEN"]
    assert "30.00 30.00 0.00 0.84 0.84 0.84 1.00" in " ".join(out)
    # a dot (grey lit colour + blue) at each returned vertex: (30, 30) from the bottom
    assert img[100 - 1 - 30, 30, 2] == 255 and img[100 - 1 - 30, 30, 0] == 214
