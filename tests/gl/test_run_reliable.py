"""`phong run` you can rely on: frames without glutMainLoop, --timeout, frames written as
they come (flat memory), frames kept before a crash, Ctrl-C, -o DIR/, bad extensions."""

import os
import signal
import subprocess
import sys
import time
import tracemalloc
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from phong.gl._run import RunTimeout, run_program

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(autouse=True)
def ctx():  # programs make their own contexts
    yield


def phong(*args, cwd=None, timeout=300):
    env = dict(os.environ, PYTHONPATH=str(REPO / "src"))
    return subprocess.run([sys.executable, "-m", "phong", "run", *map(str, args)],
                          capture_output=True, text=True, cwd=cwd, env=env, timeout=timeout)


HEAD = ("from OpenGL.GL import *\nfrom OpenGL.GLUT import *\nimport sys, time\n"
        "glutInit(sys.argv)\nglutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)\n"
        "glutInitWindowSize(16, 12)\nglutCreateWindow(b'w')\n")

# Each frame k clears to red = k/8 (exact in 8 bits: 32k).
COUNTING = HEAD + (
    "k = [0]\n"
    "def display():\n"
    "    glClearColor(k[0] / 8, 0.5, 0, 1)\n    glClear(GL_COLOR_BUFFER_BIT)\n"
    "    CRASH\n"
    "    glutSwapBuffers()\n    k[0] += 1\n"
    "def idle():\n    IDLE\n    glutPostRedisplay()\n"
    "glutDisplayFunc(display)\nglutIdleFunc(idle)\nglutMainLoop()\n")


def counting(tmp_path, crash="pass", idle="pass", name="count.py"):
    prog = tmp_path / name
    prog.write_text(COUNTING.replace("CRASH", crash).replace("IDLE", idle))
    return prog


def test_top_level_drawing_without_main_loop_gives_its_frame(tmp_path):
    prog = tmp_path / "top.py"
    prog.write_text(HEAD + "glClearColor(0, 0, 1, 1)\nglClear(GL_COLOR_BUFFER_BIT)\n"
                    "glColor3f(1, 1, 0)\nglRectf(-1, -1, 0, 0)\nglFlush()\n")
    (img,) = run_program(prog)
    assert img.shape == (12, 16, 4)
    assert img[0, 15].tolist() == [0, 0, 255, 255]       # top right: clear colour
    assert img[11, 0].tolist() == [255, 255, 0, 255]     # bottom left: the rectangle
    r = phong(prog, "-o", tmp_path / "top.png")
    assert r.returncode == 0, r.stderr
    np.testing.assert_array_equal(np.asarray(Image.open(tmp_path / "top.png")), img)


def test_callbacks_without_main_loop_give_the_display_frame(tmp_path):
    prog = tmp_path / "cb.py"
    prog.write_text(HEAD + "def display():\n    glClearColor(0, 1, 0, 1)\n"
                    "    glClear(GL_COLOR_BUFFER_BIT)\n    glutSwapBuffers()\n"
                    "glutDisplayFunc(display)\n")
    (img,) = run_program(prog)
    assert img[0, 0].tolist() == [0, 255, 0, 255]
    frames = run_program(prog, frames=3)
    assert len(frames) == 3


def test_timeout_ends_a_stuck_program(tmp_path):
    prog = tmp_path / "stuck.py"
    prog.write_text("while True:\n    pass\n")
    t0 = time.monotonic()
    with pytest.raises(RunTimeout):
        run_program(prog, timeout=0.5)
    assert time.monotonic() - t0 < 10
    r = phong(prog, "--timeout", "1", "-o", tmp_path / "s.png")
    assert r.returncode == 124
    assert "--timeout 1 s" in r.stderr and "no frame written" in r.stderr


def test_timeout_keeps_the_frames_made_before(tmp_path):
    prog = counting(tmp_path, crash="if k[0] == 2:\n        while True: pass")
    r = phong(prog, "--frames", "5", "--timeout", "3", "-o", tmp_path / "f.png")
    assert r.returncode == 124, r.stderr
    assert sorted(p.name for p in tmp_path.glob("f_*")) == ["f_0000.png", "f_0001.png"]


def test_frames_before_a_crash_are_kept_and_the_status_says_so(tmp_path):
    prog = counting(tmp_path, crash="if k[0] == 2:\n        raise RuntimeError('frame 3')")
    r = phong(prog, "--frames", "5", "-o", tmp_path / "f.png")
    assert r.returncode == 1
    assert "RuntimeError: frame 3" in r.stderr and "count.py" in r.stderr
    assert "wrote 2 frames" in r.stderr
    names = sorted(p.name for p in tmp_path.iterdir() if p.suffix != ".py")
    assert names == ["f_0000.png", "f_0001.png"]
    reds = [int(np.asarray(Image.open(tmp_path / n))[0, 0, 0]) for n in names]
    assert reds == [0, 32]


def test_frames_are_written_as_they_come(tmp_path):
    """While the program runs, the frames it has produced are already on disk."""
    prog = counting(tmp_path, idle="import os\n    time.sleep(0.01)\n"
                                   "    print(sorted(os.listdir(OUT)), flush=True)")
    prog.write_text(prog.read_text().replace("OUT", repr(str(tmp_path / "out"))))
    r = phong(prog, "--frames", "4", "-o", tmp_path / "out" / "f.png")
    assert r.returncode == 0, r.stderr
    listings = [eval(line) for line in r.stdout.splitlines() if line.startswith("[")]
    assert listings[0] == ["f_0000.png"]
    assert listings[2] == ["f_0000.png", "f_0001.png", "f_0002.png"]


def test_memory_does_not_grow_with_the_frame_count(tmp_path):
    prog = tmp_path / "big.py"
    prog.write_text(COUNTING.replace("CRASH", "pass").replace("IDLE", "pass")
                    .replace("glutInitWindowSize(16, 12)", "glutInitWindowSize(256, 256)"))
    seen = []
    run_program(prog, frames=2, on_frame=lambda f: None, keep_frames=False)   # warm up

    def peak(n):
        tracemalloc.start()
        try:
            out = run_program(prog, frames=n, on_frame=lambda f: seen.append(int(f[0, 0, 0])),
                              keep_frames=False)
            return tracemalloc.get_traced_memory()[1], out
        finally:
            tracemalloc.stop()

    p5, out5 = peak(5)
    p40, out40 = peak(40)
    assert out5 == [] and out40 == []
    assert len(seen) == 45
    frame_bytes = 256 * 256 * 4
    assert p40 - p5 < 4 * frame_bytes, (p5, p40)   # kept frames would add 35 × 256 KiB


def _terminal_sigint() -> None:
    """In the child before exec: SIGINT at its default, as under a terminal's Ctrl-C. A test
    runner started as a background job of a non-interactive shell has SIGINT ignored, and
    an ignored signal stays ignored across exec (Python then installs no KeyboardInterrupt
    handler: ``phong run`` rightly keeps running)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def test_ctrl_c_stops_cleanly_with_the_frames_so_far(tmp_path):
    prog = counting(tmp_path, idle="time.sleep(0.05)")
    env = dict(os.environ, PYTHONPATH=str(REPO / "src"))
    proc = subprocess.Popen([sys.executable, "-m", "phong", "run", str(prog), "--frames",
                             "100000", "-o", str(tmp_path / "f.png")], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=_terminal_sigint)
    try:
        deadline = time.monotonic() + 120
        while not (tmp_path / "f_0002.png").exists():
            assert time.monotonic() < deadline and proc.poll() is None
            time.sleep(0.05)
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 130, err
    assert "interrupted" in err and "Traceback" not in err
    written = sorted(tmp_path.glob("f_*.png"))
    assert len(written) >= 3 and not list(tmp_path.glob("*.part"))
    for p in written:
        Image.open(p).verify()   # every file whole


def test_output_directory(tmp_path):
    prog = counting(tmp_path, name="spin.py")
    r = phong(prog, "-o", str(tmp_path / "out") + "/")
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "out" / "spin.png").is_file()
    r = phong(prog, "--frames", "2", "-o", tmp_path / "out")    # an existing directory
    assert r.returncode == 0, r.stderr
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == \
        ["spin.png", "spin_0000.png", "spin_0001.png"]


@pytest.mark.parametrize("name", ["x.jpg", "x.PNGX", "frames.tif"])
def test_unknown_extension_is_refused_before_the_program_runs(tmp_path, name):
    prog = tmp_path / "mark.py"
    marker = tmp_path / "ran"
    prog.write_text(f"open({str(marker)!r}, 'w').close()\n")
    r = phong(prog, "-o", tmp_path / name)
    assert r.returncode == 2
    assert len(r.stderr.strip().splitlines()) == 1 and "extension" in r.stderr
    assert not marker.exists()


def test_bad_timeout_option(tmp_path):
    prog = counting(tmp_path)
    for bad in ("0", "-1", "x", "inf"):
        r = phong(prog, "--timeout", bad)
        assert r.returncode == 2 and "--timeout" in r.stderr
