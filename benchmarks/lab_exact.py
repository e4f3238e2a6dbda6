#!/usr/bin/env python
"""How many random lab states give the lab's image under ``phong run`` of their program.

For each shading (flat, Gouraud, Phong) draws ``--count`` random states (lights of every
kind, local viewer, two-sided with a back material, separate specular, culling, the
primitives and an uploaded PLY; seeded), renders each in a lab Session, runs its generated
PyOpenGL program through ``phong.gl.run_program`` and compares the RGBA8 images. Prints
one line per differing state (pixels, max |Δ|, where) and a Markdown table of counts.

    .venv/bin/python benchmarks/lab_exact.py --count 60 --seed 3
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

MESHES = [{"source": "sphere", "detail": 24}, {"source": "icosphere", "detail": 2},
          {"source": "cube"}, {"source": "torus", "detail": 16}, {"source": "plane", "detail": 12},
          {"source": "cylinder", "detail": 12}, "capsule.ply"]


def random_state(rng: np.random.Generator, shading: str, capsule: str) -> dict:
    """A state drawn as tests/lab/test_lab_state.py's hypothesis strategies draw them."""

    def u(lo=0.0, hi=1.0, n=None):
        return [float(x) for x in rng.uniform(lo, hi, n)] if n else float(rng.uniform(lo, hi))

    def coord():
        return float(rng.uniform(0.05, 3) * rng.choice([-1.0, 1.0]))

    def light():
        return {"kind": str(rng.choice(["directional", "point", "spot"])),
                "position": [coord() for _ in range(3)], "direction": [coord() for _ in range(3)],
                "ambient": u(0, 0.3, 3), "diffuse": u(0, 1, 3), "specular": u(0, 1, 3),
                "attenuation": [u(0.2, 1), u(0, 0.3), u(0, 0.1)], "cutoff": u(5, 90),
                "exponent": u(0, 128)}

    def material():
        k = rng.integers(3)
        return {"ambient": u(0, 0.5, 3), "diffuse": u(0, 1, 3), "specular": u(0, 1, 3),
                "emission": u(0, 0.2, 3), "alpha": u(),
                "shininess": [0.0, u(0, 128), 128.0][k]}

    mesh = MESHES[rng.integers(len(MESHES))]
    m = {"source": "file", "file": capsule} if mesh == "capsule.ply" else mesh
    return {"shading": shading, "mesh": m, "lights": [light() for _ in range(rng.integers(4))],
            "material": material(), "back_material": material() if rng.integers(2) else None,
            "light_model": {"local_viewer": bool(rng.integers(2)), "two_side": bool(rng.integers(2)),
                            "separate_specular": bool(rng.integers(2)), "ambient": u(0, 0.5, 3)},
            "cull": str(rng.choice(["none", "back", "front"])),
            "normals": str(rng.choice(["uniform", "area", "angle"])),
            "camera": {"azimuth": u(-180, 180), "elevation": u(5, 89) * float(rng.choice([-1.0, 1.0])),
                       "distance": u(0.6, 3), "fov": u(15, 100)},
            "size": [int(rng.integers(64, 321)), int(rng.integers(64, 321))]}


def compare(session, state, workdir: Path) -> tuple[np.ndarray, np.ndarray]:
    """(lab image, phong run image) of ``state``."""
    from phong.gl import run_program

    prog = workdir / "lab_program.py"
    prog.write_text(session.code(state)["program"])
    ran = run_program(prog)[-1]
    return session.image(state)["color"], ran


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--count", type=int, default=60, help="states per shading (default 60)")
    p.add_argument("--seed", type=int, default=3)
    p.add_argument("--shading", nargs="*", default=["flat", "gouraud", "phong"])
    a = p.parse_args(argv)

    import trimesh

    from phong.lab.session import MeshStore, Session
    from phong.lab.state import LabState

    work = Path(tempfile.mkdtemp(prefix="lab-exact-"))
    trimesh.creation.capsule(height=1.0, radius=0.5, count=[10, 10]).export(work / "capsule.ply")
    meshes = MeshStore()
    capsule = meshes.add_file(work / "capsule.ply").id
    session = Session(meshes)
    rows = []
    for shading in a.shading:
        rng = np.random.default_rng([a.seed, ["flat", "gouraud", "phong"].index(shading)])
        differ = seen = 0
        t0 = time.perf_counter()
        for k in range(a.count):
            s = LabState.from_dict(random_state(rng, shading, capsule))
            if not session.frame(s).mask.any():
                continue
            seen += 1
            lab, ran = compare(session, s, work)
            d = np.abs(lab.astype(int) - ran.astype(int)).max(axis=-1)
            if d.any():
                differ += 1
                ys, xs = np.nonzero(d)
                print(f"{shading} #{k} ({s.mesh.source}): {ys.size} px differ, max |Δ| {d.max()}, "
                      f"at (x, y) {list(zip(xs.tolist(), ys.tolist(), strict=True))[:6]}", flush=True)
        rows.append((shading, seen, differ, time.perf_counter() - t0))
    print("\n| shading | states in view | differ | s |\n|---|---|---|---|")
    for shading, seen, differ, t in rows:
        print(f"| {shading} | {seen} | {differ} | {t:.0f} |")
    return 0 if all(r[2] == 0 for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
