"""phong batch on a real dask.distributed LocalCluster of 2 worker processes: turntables,
sweeps, folders of meshes, resume by manifest + checksum, a corrupt mesh, a killed worker."""

from __future__ import annotations

import hashlib
import json
import os
import signal
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from phong import batch
from phong.cli import main
from phong.scene import Object, Scene


@pytest.fixture(scope="module")
def client():
    from dask.distributed import Client, LocalCluster

    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                           dashboard_address=None, env={"PHONG_THREADS": "1"})
    c = Client(cluster)
    yield c
    c.close()
    cluster.close()


def _manifest(out: Path) -> list[dict]:
    return [json.loads(line) for line in (out / "manifest.jsonl").read_text().splitlines()]


def _check_frames(out: Path, records):
    for r in records:
        assert r["status"] == "ok" and r["error"] is None and r["seconds"] > 0
        data = (out / r["output"]).read_bytes()
        assert hashlib.sha256(data).hexdigest() == r["sha256"]
        Image.open(out / r["output"]).verify()  # a whole PNG
    assert not list((out / "frames").glob(".*"))  # no temporary files left


SMALL = Scene(objects=[Object("torus", detail=12)], width=32, height=32)


def test_turntable_frames_manifest_sheet_and_videos(client, tmp_path):
    out = tmp_path / "spin"
    r = batch.turntable(SMALL, 6, out, client=client, progress=False,
                        video=[tmp_path / "spin.gif", tmp_path / "spin.mp4"], fps=6)
    assert r.ok and r.rendered == 6 and r.skipped == 0
    recs = _manifest(out)
    assert [x["output"] for x in recs] == [f"frames/frame_{i:04d}.png" for i in range(6)]
    assert [x["params"]["angle"] for x in recs] == [0, 60, 120, 180, 240, 300]
    _check_frames(out, recs)
    frames = [np.asarray(Image.open(out / x["output"])) for x in recs]
    assert all(not np.array_equal(frames[0], f) for f in frames[1:])  # it turns
    # frame i is the scene at azimuth 60·i, rendered here, pixel for pixel
    third = Scene(**{**SMALL.__dict__, "camera": SMALL.camera.__class__(azimuth=120.0)})
    np.testing.assert_array_equal(frames[2], third.image())
    sheet = Image.open(out / "sheet.png")
    assert sheet.size == (3 * 128, 2 * 128)
    import imageio.v3 as iio

    assert iio.imread(tmp_path / "spin.gif", index=None).shape[:3] == (6, 32, 32)
    import imageio.v2 as iio2

    reader = iio2.get_reader(tmp_path / "spin.mp4", format="FFMPEG")
    assert reader.count_frames() == 6 and reader.get_meta_data()["size"] == (32, 32)


def test_rerun_renders_only_what_is_missing_or_changed(client, tmp_path):
    out = tmp_path / "s"
    (tmp_path / "tri.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    scene = Scene(objects=[Object(str(tmp_path / "tri.obj"))], width=24, height=24)
    sets = {"objects.0.material.shininess": [1, 16, 64], "shading": ["flat", "phong"]}
    first = batch.sweep(scene, sets, out, client=client, progress=False)
    assert first.rendered == 6 and first.ok
    assert [x["params"] for x in _manifest(out)][:2] == [
        {"objects.0.material.shininess": 1, "shading": "flat"},
        {"objects.0.material.shininess": 1, "shading": "phong"}]
    again = batch.sweep(scene, sets, out, client=client, progress=False)
    assert (again.rendered, again.skipped) == (0, 6)
    (out / "frames/0001.png").unlink()  # missing
    (out / "frames/0004.png").write_bytes(b"garbage")  # corrupted: checksum differs
    third = batch.sweep(scene, sets, out, client=client, progress=False)
    assert (third.rendered, third.skipped) == (2, 4)
    _check_frames(out, _manifest(out))
    # the mesh file changed: every frame depends on it
    (tmp_path / "tri.obj").write_text("v 0 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\n")
    assert batch.sweep(scene, sets, out, client=client, progress=False).rendered == 6
    assert len(_manifest(out)) == 6


def test_a_corrupt_mesh_is_recorded_and_the_rest_complete(client, tmp_path, capsys):
    good = []
    for i in range(3):
        p = tmp_path / f"m{i}.obj"
        p.write_text(f"v 0 0 0\nv 1 0 0\nv 0 1 {i}\nf 1 2 3\n")
        good.append(p)
    (tmp_path / "bad.obj").write_text("v 0 0 0\nv 1 0\nf 1 2 3\n")
    template = tmp_path / "t.toml"
    Scene(objects=[Object("cube")], width=24, height=24).save(template)
    out = tmp_path / "out"
    addr = client.scheduler.address
    code = main(["batch", "meshes", str(tmp_path / "*.obj"), "--scene", str(template), "--out",
                 str(out), "--scheduler", addr, "--no-progress"])
    assert code == 1
    err = capsys.readouterr().err
    assert "1 frame(s) failed" in err and f"frames/bad.png: {tmp_path / 'bad.obj'}:2:" in err
    recs = {r["output"]: r for r in _manifest(out)}
    assert recs["frames/bad.png"]["status"] == "error"
    assert "'v' needs at least 3 numbers" in recs["frames/bad.png"]["error"]
    assert recs["frames/bad.png"]["sha256"] is None and not (out / "frames/bad.png").exists()
    _check_frames(out, [recs[f"frames/m{i}.png"] for i in range(3)])


def test_a_killed_worker_loses_no_frame(client, tmp_path):
    out = tmp_path / "k"
    scene = Scene(objects=[Object("sphere", detail=96)], width=96, height=96, antialias=2)
    jobs = batch.turntable_jobs(scene, 24)
    pids = client.run(os.getpid)
    result: dict = {}

    def go():
        result["r"] = batch.run(jobs, out, client=client, progress=False)

    t = threading.Thread(target=go)
    t.start()
    manifest = out / "manifest.jsonl"
    deadline = time.time() + 120
    while time.time() < deadline and not (manifest.exists() and manifest.read_text().count("\n") >= 2):
        time.sleep(0.02)
    done_at_kill = manifest.read_text().count("\n")
    victim = sorted(pids.values())[0]
    os.kill(victim, signal.SIGKILL)
    t.join(300)
    assert not t.is_alive()
    r = result["r"]
    assert done_at_kill < 24  # the kill came mid-batch
    assert r.ok and r.rendered == 24 and len(r.records) == 24
    _check_frames(out, _manifest(out))
    assert victim not in client.run(os.getpid).values()  # that process is gone (the nanny restarts one)


def test_python_api_and_cli_turntable_agree(client, tmp_path, capsys):
    out = tmp_path / "cli"
    code = main(["batch", "turntable", "cube", "--frames", "3", "--size", "24x24", "--out", str(out),
                 "--scheduler", client.scheduler.address, "--no-progress", "--video",
                 str(tmp_path / "c.gif")])
    assert code == 0 and (tmp_path / "c.gif").exists()
    assert "3 of 3 frames ok" in capsys.readouterr().out
    api = batch.turntable(Scene(objects=[Object("cube")], width=24, height=24), 3, tmp_path / "api",
                          client=client, progress=False)
    for a, b in zip(_manifest(out), api.records, strict=True):
        assert a["sha256"] == b["sha256"]


def test_bad_batch_usage_is_exit_2(tmp_path, capsys):
    assert main(["batch", "sweep", str(tmp_path / "none.toml"), "--out", str(tmp_path)]) == 2
    s = tmp_path / "s.toml"
    SMALL.save(s)
    assert main(["batch", "sweep", str(s), "--set", "shading=toon", "--out", str(tmp_path / "o")]) == 2
    assert "shading: 'toon' is not one of" in capsys.readouterr().err
    assert main(["batch", "turntable", "cube", "--frames", "0", "--out", str(tmp_path / "o")]) == 2


def test_turntable_with_an_eye_orbits_it_about_up_through_the_target():
    from phong.scene import CameraSpec

    scene = Scene(objects=[Object("cube")], camera=CameraSpec(eye=(0, 1, 4), target=(0, 1, 0)))
    jobs = batch.turntable_jobs(scene, 4)
    eyes = [j.scene["camera"]["eye"] for j in jobs]
    np.testing.assert_allclose(eyes, [(0, 1, 4), (4, 1, 0), (0, 1, -4), (-4, 1, 0)], atol=1e-12)
    assert all(j.scene["camera"]["target"] == [0, 1, 0] for j in jobs)


def test_progress_bar_counts_frames(client, tmp_path, capsys):
    batch.turntable(SMALL, 3, tmp_path / "p", client=client, progress=True)
    err = capsys.readouterr().err
    assert "phong batch" in err and "3/3" in err


def test_textured_sweep_renders_the_texture_and_tracks_the_image(client, tmp_path):
    """A scene object's texture image goes to the workers (absolute path) and into the
    frames' checksums of inputs: textures on and off differ, each frame = the scene's own
    image, and a changed image renders again."""
    img = tmp_path / "t.png"
    Image.fromarray(np.kron(np.eye(2, dtype=np.uint8) * 255, np.ones((2, 2), np.uint8))).save(img)
    scene = Scene(objects=[Object("plane", detail=2, texture="t.png")], width=24, height=24,
                  base_dir=tmp_path)
    out = tmp_path / "tex"
    sets = {"textures": [True, False]}
    r = batch.sweep(scene, sets, out, client=client, progress=False)
    assert r.ok and r.rendered == 2
    on, off = (np.asarray(Image.open(out / x["output"])) for x in _manifest(out))
    assert not np.array_equal(on, off)
    np.testing.assert_array_equal(on, scene.image())
    assert batch.sweep(scene, sets, out, client=client, progress=False).rendered == 0
    Image.fromarray(np.full((4, 4), 99, np.uint8)).save(img)
    assert batch.sweep(scene, sets, out, client=client, progress=False).rendered == 2
