"""Batch rendering on Dask distributed: turntables, parameter sweeps, folders of meshes.

Each frame is one task: a scene (its dict form) and an output path. A worker process
loads each mesh once (:func:`phong.scene.load_object_parts` caches per process), keeps its
compiled kernels and a Renderer per size, writes the PNG atomically (a temporary file,
then a rename: a killed worker leaves no half frame) and returns the frame's record.
The client appends each record to ``DIR/manifest.jsonl`` as it arrives, then rewrites
the manifest in job order. A rerun skips every frame whose record is ``ok`` with the same
job key (the scene, the frame's parameters and the SHA-256 of each mesh file) and whose
file still has the recorded SHA-256. A failing frame (a corrupt mesh) is recorded with
its error while the rest complete. When a worker dies, Dask reschedules its tasks on
the others.

Records: ``output`` (relative to DIR), ``params``, ``status`` ("ok" | "error"),
``error`` (one line or null), ``sha256`` (of the PNG), ``seconds`` (render + write on
the worker), ``key``.
"""

from __future__ import annotations

import copy
import glob as _glob
import hashlib
import json
import math
import os
import sys
import time
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from phong.scene import PRIMITIVES, Scene, set_path

__all__ = ["Job", "BatchResult", "run", "turntable", "sweep", "meshes", "contact_sheet",
           "write_video", "local_client"]


@dataclass(frozen=True)
class Job:
    """One frame: where it goes (relative to the batch folder), what varies, the scene."""

    output: str
    params: dict
    scene: dict
    key: str = ""


@dataclass
class BatchResult:
    """What a batch did: every frame's record (job order), and how many were rendered now."""

    out: Path
    records: list[dict]
    rendered: int
    skipped: int
    failures: list[dict] = field(default_factory=list)
    seconds: float = 0.0

    @property
    def ok(self) -> bool:
        return not self.failures


# ---------------------------------------------------------------------------
# Jobs.


def _file_sha256(path: str, _cache: dict = {}) -> str:  # noqa: B006 - per-process memo
    p = Path(path)
    st = p.stat()
    k = (str(p.resolve()), st.st_mtime_ns, st.st_size)
    if k not in _cache:
        h = hashlib.sha256()
        with open(p, "rb") as fh:
            for chunk in iter(lambda: fh.read(1 << 20), b""):
                h.update(chunk)
        _cache[k] = h.hexdigest()
    return _cache[k]


def _absolute(scene: Scene) -> dict:
    """The scene's dict with every mesh and texture path absolute (workers may run elsewhere)."""
    d = scene.to_dict()
    for obj in d["objects"]:
        if obj["mesh"] not in PRIMITIVES:
            obj["mesh"] = str(Path(scene.resolve(obj["mesh"])).resolve())
        if isinstance(obj.get("texture"), str):
            obj["texture"] = str(Path(scene.resolve(obj["texture"])).resolve())
    return d


def _job(output: str, params: dict, scene_dict: dict) -> Job:
    from phong.scene import validate

    validate(scene_dict, output)
    inputs = {}
    for obj in scene_dict["objects"]:
        files = [obj["mesh"]] if obj["mesh"] not in PRIMITIVES else []
        if isinstance(obj.get("texture"), str):
            files.append(obj["texture"])  # a changed image renders the frame again
        for m in files:
            try:
                inputs[m] = _file_sha256(m)
            except OSError:
                inputs[m] = "missing"
    blob = json.dumps({"scene": scene_dict, "params": params, "inputs": inputs}, sort_keys=True)
    return Job(output, params, scene_dict, hashlib.sha256(blob.encode()).hexdigest()[:32])


def turntable_jobs(scene: Scene, frames: int) -> list[Job]:
    """``frames`` views around the scene's up axis, 360/frames degrees apart (camera orbit)."""
    if isinstance(frames, bool) or not isinstance(frames, int) or frames < 1:
        raise ValueError(f"frames must be an integer >= 1; got {frames!r}")
    base = _absolute(scene)
    cam = scene.camera
    width = len(str(frames - 1))
    jobs = []
    for i in range(frames):
        angle = 360.0 * i / frames
        d = copy.deepcopy(base)
        if cam.eye is not None:  # rotate the eye about the up axis through the target
            target = np.asarray(cam.target if cam.target is not None
                                else scene.bounds().mean(axis=0))
            u = np.asarray(cam.up, float) / np.linalg.norm(cam.up)
            e = np.asarray(cam.eye, float) - target
            a = math.radians(angle)
            e = (e * math.cos(a) + np.cross(u, e) * math.sin(a)
                 + u * np.dot(u, e) * (1 - math.cos(a)))
            d["camera"]["eye"] = [float(x) for x in e + target]
            d["camera"]["target"] = [float(x) for x in target]
        else:
            d["camera"]["azimuth"] = float(cam.azimuth + angle)
        jobs.append(_job(f"frames/frame_{i:0{max(4, width)}d}.png", {"frame": i, "angle": angle}, d))
    return jobs


def sweep_jobs(scene: Scene, sets: Mapping[str, Sequence[Any]]) -> list[Job]:
    """One frame per combination of the ``sets`` values (their product, the first key
    slowest), each a dotted key of the scene's dict form (``objects.0.material.shininess``)."""
    import itertools

    if not sets:
        raise ValueError("sets must give at least one KEY=V1,V2,... to sweep")
    base = _absolute(scene)
    keys = list(sets)
    combos = list(itertools.product(*(sets[k] for k in keys)))
    width = max(4, len(str(len(combos) - 1)))
    jobs = []
    for i, values in enumerate(combos):
        d = copy.deepcopy(base)
        params = dict(zip(keys, values, strict=True))
        for k, v in params.items():
            set_path(d, k, v)
        Scene.from_dict(d, f"--set {', '.join(f'{k}={v}' for k, v in params.items())}")
        jobs.append(_job(f"frames/{i:0{width}d}.png", params, d))
    return jobs


def mesh_jobs(files: Iterable[str], template: Scene) -> list[Job]:
    """One frame per mesh file (globs expanded, sorted): the template's first object's mesh
    replaced by the file (the template's other objects, lights and camera kept)."""
    paths: list[str] = []
    for f in files:
        hits = sorted(_glob.glob(f)) if any(c in f for c in "*?[") else [f]
        if not hits:
            raise ValueError(f"no file matches {f!r}")
        paths += hits
    if not paths:
        raise ValueError("files must name at least one mesh file")
    base = _absolute(template)
    jobs, used = [], set()
    for p in paths:
        d = copy.deepcopy(base)
        d["objects"][0]["mesh"] = str(Path(p).resolve())
        stem = Path(p).stem
        name, n = stem, 1
        while name in used:
            n += 1
            name = f"{stem}_{n}"
        used.add(name)
        jobs.append(_job(f"frames/{name}.png", {"mesh": p}, d))
    return jobs


# ---------------------------------------------------------------------------
# The task a worker runs.

_RENDERERS: dict[tuple[int, int], Any] = {}


def _one_line(e: BaseException) -> str:
    text = " ".join(str(e).split())
    return f"{type(e).__name__}: {text}" if not isinstance(e, ValueError) else text


def render_job(job: Job, out_dir: str) -> dict:
    """Render one job to ``out_dir/job.output`` atomically; its manifest record (never raises
    for a bad scene or mesh: the error is recorded)."""
    from phong.output import encode, write_bytes_atomic
    from phong.pipeline import Renderer

    os.environ.setdefault("PHONG_THREADS", "1")  # one frame per worker thread
    t0 = time.perf_counter()
    rec = {"output": job.output, "params": job.params, "status": "ok", "error": None,
           "sha256": None, "seconds": None, "key": job.key}
    try:
        scene = Scene.from_dict(job.scene, job.output, check=False)  # validated by the client
        size = (scene.width * scene.antialias, scene.height * scene.antialias)
        if size not in _RENDERERS:
            if len(_RENDERERS) > 4:
                _RENDERERS.clear()
            _RENDERERS[size] = Renderer(*size)
        frame = scene.render(renderer=_RENDERERS[size] if scene.antialias == 1 else None)
        data = encode(scene.image(frame), "PNG", compress_level=1)
        path = Path(out_dir) / job.output
        path.parent.mkdir(parents=True, exist_ok=True)
        write_bytes_atomic(path, data)
        rec["sha256"] = hashlib.sha256(data).hexdigest()
    except Exception as e:  # recorded; the batch goes on
        rec["status"], rec["error"] = "error", _one_line(e)
    rec["seconds"] = round(time.perf_counter() - t0, 6)
    return rec


def render_jobs(jobs: Sequence[Job], out_dir: str) -> list[dict]:
    """:func:`render_job` for a few jobs in one task (less scheduling per frame)."""
    return [render_job(j, out_dir) for j in jobs]


# ---------------------------------------------------------------------------
# The client side.


def local_client(workers: int | None = None):
    """A Client on a new LocalCluster of worker processes (one per core, one thread each)."""
    from dask.distributed import Client, LocalCluster

    n = workers or max(1, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity")
                       else os.cpu_count() or 1)
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                           dashboard_address=None, env={"PHONG_THREADS": "1"})
    return Client(cluster)


def _read_manifest(path: Path) -> dict[str, dict]:
    recs: dict[str, dict] = {}
    if path.exists():
        for line in path.read_text().splitlines():
            try:
                r = json.loads(line)
                recs[r["output"]] = r
            except (ValueError, KeyError, TypeError):
                continue  # a torn last line of an interrupted run
    return recs


def _done(rec: dict | None, job: Job, out: Path) -> bool:
    if not rec or rec.get("status") != "ok" or rec.get("key") != job.key:
        return False
    p = out / job.output
    if not p.is_file():
        return False
    return hashlib.sha256(p.read_bytes()).hexdigest() == rec.get("sha256")


def run(jobs: Sequence[Job], out: str | Path, *, scheduler: str | None = None, client=None,
        workers: int | None = None, progress: bool = True, sheet: bool = True) -> BatchResult:
    """Render ``jobs`` into ``out`` on Dask: an existing ``client``, a ``scheduler`` address
    (``tcp://HOST:PORT``), or a new local cluster of ``workers`` processes (default: one
    per core). Frames already done (same key, same checksum) are skipped."""
    from dask.distributed import as_completed

    t0 = time.perf_counter()
    out = Path(out)
    (out / "frames").mkdir(parents=True, exist_ok=True)
    manifest = out / "manifest.jsonl"
    old = _read_manifest(manifest)
    todo = [j for j in jobs if not _done(old.get(j.output), j, out)]
    pending = {j.output for j in todo}
    records = {j.output: old[j.output] for j in jobs if j.output not in pending}
    own = None
    if todo:
        if client is None:
            if scheduler is not None:
                from dask.distributed import Client

                try:
                    client = own = Client(scheduler, timeout="15s")
                except (OSError, TimeoutError, ValueError) as e:
                    raise ValueError(f"--scheduler {scheduler}: cannot connect to a Dask scheduler "
                                     f"there: {' '.join(str(e).split())}") from None
            else:
                client = own = local_client(workers)
        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(total=len(jobs), initial=len(jobs) - len(todo), unit="frame",
                       file=sys.stderr, desc="phong batch")
        try:
            # a few frames per task when there are many per worker: Dask's per-task cost
            # (scheduling, messages) is then shared; a lost task is rescheduled whole
            nworkers = max(1, len(client.scheduler_info().get("workers", {})))
            k = max(1, min(16, len(todo) // (8 * nworkers)))
            chunks = [todo[i:i + k] for i in range(0, len(todo), k)]
            futures = client.map(render_jobs, chunks, out_dir=str(out.resolve()), pure=False)
            index = {f.key: c for f, c in zip(futures, chunks, strict=True)}
            with open(manifest, "a") as log:
                for fut in as_completed(futures):
                    chunk = index[fut.key]
                    try:
                        recs = fut.result()
                    except Exception as e:  # e.g. KilledWorker after repeated deaths
                        recs = [{"output": job.output, "params": job.params, "status": "error",
                                 "error": _one_line(e), "sha256": None, "seconds": None,
                                 "key": job.key} for job in chunk]
                    for rec in recs:
                        records[rec["output"]] = rec
                        log.write(json.dumps(rec) + "\n")
                    log.flush()
                    if bar is not None:
                        bar.update(len(recs))
        finally:
            if bar is not None:
                bar.close()
            if own is not None:
                cluster = own.cluster
                own.close()
                if cluster is not None:
                    cluster.close()
    ordered = [records[j.output] for j in jobs if j.output in records]
    from phong.output import write_bytes_atomic

    # a worker killed while writing leaves its temporary file (never a frame): remove them
    # (one directory listing per folder: a glob per frame made this O(frames²))
    names: dict[Path, set[str]] = {}
    for j in jobs:
        p = out / j.output
        names.setdefault(p.parent, set()).add(p.name)
    for folder, own in names.items():
        for tmp in folder.glob(".*.tmp"):
            if tmp.name[1:].rsplit(".", 2)[0] in own:
                tmp.unlink(missing_ok=True)
    write_bytes_atomic(manifest, "".join(json.dumps(r) + "\n" for r in ordered).encode())
    if sheet and ordered:
        contact_sheet(out, ordered)
    failures = [r for r in ordered if r["status"] != "ok"]
    return BatchResult(out, ordered, len(todo), len(jobs) - len(todo), failures,
                       time.perf_counter() - t0)


def contact_sheet(out: Path, records: Sequence[dict], thumb: int = 128) -> Path:
    """``out/sheet.png``: every frame as a thumbnail (at most ``thumb`` px), in a grid;
    failed frames are grey."""
    from PIL import Image

    from phong.output import encode, write_bytes_atomic

    n = len(records)
    cols = math.ceil(math.sqrt(n))
    rows = math.ceil(n / cols)
    sheet = Image.new("RGBA", (cols * thumb, rows * thumb), (24, 24, 24, 255))
    for i, r in enumerate(records):
        x, y = (i % cols) * thumb, (i // cols) * thumb
        if r["status"] == "ok" and (out / r["output"]).is_file():
            im = Image.open(out / r["output"]).convert("RGBA")
            im.thumbnail((thumb, thumb))
            sheet.paste(im, (x + (thumb - im.width) // 2, y + (thumb - im.height) // 2))
        else:
            sheet.paste(Image.new("RGBA", (thumb - 8, thumb - 8), (90, 90, 90, 255)), (x + 4, y + 4))
    return write_bytes_atomic(out / "sheet.png", encode(np.asarray(sheet), "PNG"))


def write_video(out: Path, records: Sequence[dict], path: str | Path, fps: float = 24.0) -> Path:
    """The frames as a video (``.mp4``: H.264 through imageio-ffmpeg; ``.gif``: looping GIF
    through Pillow), written to a temporary name, then renamed."""
    import imageio.v2 as iio
    from PIL import Image

    p = Path(path)
    suffix = p.suffix.lower()
    if suffix not in (".mp4", ".gif"):
        raise ValueError(f"--video must end in .mp4 or .gif; got {str(p)!r}")
    frames = [np.asarray(Image.open(out / r["output"]).convert("RGB")) for r in records
              if r["status"] == "ok"]
    if not frames:
        raise ValueError("no frame rendered: no video to write")
    tmp = p.with_name(f".{p.stem}.tmp{suffix}")
    if suffix == ".mp4":
        iio.mimwrite(tmp, frames, fps=fps, codec="libx264", macro_block_size=2,
                     ffmpeg_log_level="error", format="FFMPEG")
    else:
        iio.mimwrite(tmp, frames, duration=1000.0 / fps, loop=0, format="GIF")
    os.replace(tmp, p)
    return p


# ---------------------------------------------------------------------------
# The Python API (phong batch ... from Python).


def _scene(obj) -> Scene:
    if isinstance(obj, Scene):
        return obj
    s = str(obj)
    if s.lower().endswith((".toml", ".json")):
        return Scene.load(s)
    from phong.scene import Object

    return Scene(objects=[Object(mesh=s)])


def turntable(scene, frames: int, out, *, video: Sequence[str | Path] = (), fps: float = 24.0,
              **kw) -> BatchResult:
    """A turntable of ``scene`` (a Scene, a scene file, a mesh file or a primitive)."""
    sc = _scene(scene)
    result = run(turntable_jobs(sc, frames), out, **kw)
    for v in video:
        write_video(Path(out), result.records, v, fps)
    return result


def sweep(scene, sets: Mapping[str, Sequence[Any]], out, **kw) -> BatchResult:
    """Every combination of ``sets`` (dotted scene keys → values) rendered."""
    return run(sweep_jobs(_scene(scene), sets), out, **kw)


def meshes(files: Iterable[str], out, template=None, **kw) -> BatchResult:
    """Each mesh file (globs allowed) rendered in ``template`` (default: a plain scene)."""
    tpl = _scene(template) if template is not None else Scene(objects=[_placeholder()])
    return run(mesh_jobs(files, tpl), out, **kw)


def _placeholder():
    from phong.scene import Object

    return Object(mesh="sphere")
