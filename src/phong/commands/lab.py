"""`phong lab`: the lighting lab, a live page where every quantity of the lecture is a control."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from phong.cli import UsageError

EXAMPLES = """\
examples:
  phong lab                      # a sphere; opens the browser
  phong lab torus --no-browser   # prints the address only
  phong lab bunny.obj --port 8765
  phong lab scene.toml           # a scene file (docs/SCENE.md), e.g. saved from the lab
  phong lab saved_state.json     # a state saved from the lab's "Save state (JSON)"

The server binds to 127.0.0.1 and needs the token it prints in the address: every
page, request and websocket is refused without it. --host with anything but a loopback
address serves your machine's network (a warning is printed). Ctrl-C stops it.
"""


def add_parser(sub) -> None:
    p = sub.add_parser("lab", help="the lighting lab: a live page with every quantity as a control",
                       description=__doc__.splitlines()[0].replace("`", ""), epilog=EXAMPLES,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("mesh", nargs="?", default="sphere",
                   help="a primitive (sphere, icosphere, cube, torus, plane, cylinder), a mesh file, "
                        "a scene file (.toml, or .json with objects) or a saved lab state (.json)")
    p.add_argument("--port", type=int, default=0, help="port (default: a free one)")
    p.add_argument("--host", default="127.0.0.1", help="address to bind (default 127.0.0.1)")
    p.add_argument("--no-browser", action="store_true", help="do not open a browser")
    p.add_argument("--max-upload", type=int, default=None, metavar="BYTES",
                   help="largest mesh upload accepted (default 32 MiB)")
    p.set_defaults(func=run)


def initial_state(arg: str, meshes) -> tuple:
    """The lab's first state for the MESH|SCENE argument and the warnings of a scene file
    about what the lab cannot show (meshes: the server's MeshStore)."""
    from phong.lab.state import PRIMITIVES, LabMesh, LabState

    if arg in PRIMITIVES:
        return LabState(mesh=LabMesh(arg)), []
    path = Path(arg)
    if not path.is_file():
        raise UsageError(f"mesh must be one of {', '.join(PRIMITIVES)}, a mesh file, a scene file "
                         f"(.toml, .json) or a saved lab state (.json); got {arg!r}")
    data = None
    if path.suffix.lower() == ".json":
        try:
            data = json.loads(path.read_text())
        except (OSError, ValueError) as e:
            raise UsageError(f"cannot read a lab state or scene from {arg!r}: {e}") from None
    if path.suffix.lower() == ".toml" or isinstance(data, dict) and "objects" in data:
        from phong.lab.scenefile import load_scene_file
        from phong.scene import SceneError

        def add(p: Path):
            f = meshes.add_file(p)
            return f.id, meshes.get(LabMesh("file", None, f.id))

        try:
            return load_scene_file(path, add)
        except (SceneError, ValueError, OSError) as e:
            raise UsageError(str(e)) from None
    if data is not None:
        state = LabState.from_dict(data)
        if state.mesh.source == "file":
            raise UsageError(f"{arg}: the state names an uploaded mesh; start the lab with that "
                             "mesh file and load the state in the page")
        return state, []
    f = meshes.add_file(path)
    return LabState(mesh=LabMesh("file", None, f.id)), []


def run(args) -> int:
    from phong.lab.server import DEFAULT_MAX_UPLOAD, is_loopback, make_app, serve
    from phong.lab.session import MeshStore

    if not 0 <= args.port <= 65535:
        raise UsageError(f"--port must be in [0, 65535]; got {args.port}")
    max_upload = DEFAULT_MAX_UPLOAD if args.max_upload is None else args.max_upload
    if max_upload < 1:
        raise UsageError(f"--max-upload must be a positive number of bytes; got {args.max_upload}")
    meshes = MeshStore()
    state, warnings = initial_state(args.mesh, meshes)
    for w in warnings:
        print(f"phong lab: warning: {w}", file=sys.stderr)
    app, token = make_app(meshes=meshes, initial=state, max_upload=max_upload, warnings=warnings)
    if not is_loopback(args.host):
        print(f"phong lab: warning: --host {args.host} is not a loopback address: anyone who can "
              "reach it and has the token can use this lab", file=sys.stderr)

    def ready(port: int) -> None:
        shown = args.host if ":" not in args.host else f"[{args.host}]"
        url = f"http://{shown}:{port}/?token={token}"
        print(f"phong lab: {url}", flush=True)
        if not args.no_browser:
            import webbrowser

            webbrowser.open(url)

    try:
        serve(app, args.host, args.port, on_ready=ready)
    except OSError as e:
        raise UsageError(f"cannot listen on {args.host}:{args.port}: {e.strerror or e}") from None
    except KeyboardInterrupt:
        pass
    print("phong lab: stopped", file=sys.stderr)
    return 0
