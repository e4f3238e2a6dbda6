"""The lab's web server: Starlette on uvicorn, one token, one renderer per websocket.

Why Starlette + uvicorn: the smallest well-kept ASGI pair with websockets, static files
and a test client built in; FastAPI adds request models we do not need (the lab
validates its own state, naming the field and its range), and uvicorn shuts down
cleanly on Ctrl-C.

Protocol (``/ws``): the page sends JSON messages ``{"type": "state", "seq", "state",
"terms"}``, ``{"type": "explain", "id", "state", "x", "y"}`` and ``{"type": "code", "id",
"state"}`` (and ``{"type": "scene", "id", "state"}``: the state as a scene file's text).
The server renders the *latest* state it has (a newer state replaces one not
yet rendered: stale states are dropped) with at most one render in flight per client,
and answers a render with one binary message per image: a 16-byte header (image kind,
seq, width, height as little-endian uint32) then RGBA8 rows, top row first, zlib-compressed. Explain and
code answers are JSON text. Every HTTP request and websocket needs the token (query
``token=``, header ``X-Phong-Token`` or the page's cookie).
"""

from __future__ import annotations

import asyncio
import json
import secrets
import struct
import tempfile
import zlib
from pathlib import Path

from phong.lab.session import MESH_SUFFIXES, MeshStore, Session
from phong.lab.state import LabState, StateError, defaults

STATIC = Path(__file__).with_name("static")
DEFAULT_MAX_UPLOAD = 32 * 1024 * 1024  # bytes
UPLOAD_TIMEOUT = 30.0                  # seconds to parse an upload
IMAGE_KINDS = ("color", "ambient", "diffuse", "specular", "emission")


def _error(status: int, message: str):
    from starlette.responses import JSONResponse

    return JSONResponse({"error": message}, status_code=status)


class TokenGate:
    """ASGI middleware: refuse any request or websocket without the token (403)."""

    def __init__(self, app, token: str, cookie: str) -> None:
        self.app, self.token, self.cookie = app, token, cookie

    def _given(self, scope) -> str | None:
        from urllib.parse import parse_qs

        q = parse_qs(scope.get("query_string", b"").decode("latin-1"))
        if "token" in q:
            return q["token"][0]
        headers = {k.decode("latin-1").lower(): v.decode("latin-1") for k, v in scope.get("headers", [])}
        if "x-phong-token" in headers:
            return headers["x-phong-token"]
        for part in headers.get("cookie", "").split(";"):
            k, _, v = part.strip().partition("=")
            if k == self.cookie:
                return v
        return None

    async def __call__(self, scope, receive, send) -> None:
        if scope["type"] in ("http", "websocket"):
            given = self._given(scope)
            if given is None or not secrets.compare_digest(given, self.token):
                if scope["type"] == "websocket":
                    await send({"type": "websocket.close", "code": 1008})
                    return
                await _error(403, "this lab needs its token: open the address `phong lab` "
                                  "printed (…/?token=…)")(scope, receive, send)
                return
        await self.app(scope, receive, send)


def parse_state(data) -> LabState:
    """A LabState from JSON text or a decoded object; StateError naming the field."""
    if isinstance(data, (str, bytes)):
        try:
            data = json.loads(data)
        except json.JSONDecodeError as e:
            raise StateError(f"state must be JSON: {e}") from None
    return LabState.from_dict(data)


ZLIB = 0x100  # flag in the kind word: the RGBA bytes are zlib-compressed


def encode_image(kind: str, seq: int, rgba) -> bytes:
    """One image message: header (kind | ZLIB, seq, width, height: uint32 LE) + the RGBA8 rows
    zlib-compressed at level 1 (a 512² frame: ~1 MB to ~70 kB in ~3 ms; Chromium takes a
    1 MB websocket message far slower than that, see docs/LAB.md)."""
    h, w = rgba.shape[:2]
    return (struct.pack("<4I", IMAGE_KINDS.index(kind) | ZLIB, seq & 0xFFFFFFFF, w, h)
            + zlib.compress(rgba.tobytes(), 1))


class Client:
    """One websocket: the latest pending state (stale ones replaced) and a serial worker."""

    def __init__(self, ws, session: Session) -> None:
        self.ws, self.session = ws, session
        self.pending: dict | None = None
        self.requests: list[dict] = []
        self.wake = asyncio.Event()
        self.renders = 0
        self.dropped = 0

    def offer(self, msg: dict) -> None:
        if msg.get("type") == "state":
            if self.pending is not None:
                self.dropped += 1
            self.pending = msg
        else:
            self.requests.append(msg)
        self.wake.set()

    async def send_json(self, obj) -> None:
        await self.ws.send_text(json.dumps(obj))

    async def work(self) -> None:
        try:
            await self._work()
        except Exception:  # the socket closed under a send: the endpoint ends the client
            pass

    async def _work(self) -> None:
        while True:
            await self.wake.wait()
            self.wake.clear()
            while self.pending is not None or self.requests:
                if self.pending is not None:
                    msg, self.pending = self.pending, None
                    await self._render(msg)
                else:
                    await self._request(self.requests.pop(0))

    async def _render(self, msg: dict) -> None:
        seq = int(msg.get("seq", 0)) if isinstance(msg.get("seq", 0), int) else 0
        try:
            state = parse_state(msg.get("state"))
            terms = bool(msg.get("terms", False))
            images = await asyncio.to_thread(self.session.image, state, terms)
        except (StateError, ValueError) as e:
            await self.send_json({"type": "error", "seq": seq, "error": str(e)})
            return
        self.renders += 1
        # the terms first, the clamped sum last: the page counts a state as shown (idle)
        # when its "color" image arrives, so the terms must already be on their canvases
        for kind in (*IMAGE_KINDS[1:], IMAGE_KINDS[0]):
            if kind in images:
                await self.ws.send_bytes(encode_image(kind, seq, images[kind]))

    async def _request(self, msg: dict) -> None:
        kind, rid = msg.get("type"), msg.get("id")
        try:
            state = parse_state(msg.get("state"))
            if kind == "explain":
                result = await asyncio.to_thread(self.session.explain, state, msg.get("x"), msg.get("y"))
            elif kind == "code":
                result = await asyncio.to_thread(self.session.code, state)
            elif kind == "scene":
                result = await asyncio.to_thread(self.session.scene, state)
            else:
                raise StateError(f"type must be one of state, explain, code, scene; got {kind!r}")
        except (StateError, ValueError) as e:
            await self.send_json({"type": "error", "id": rid, "request": kind, "error": str(e)})
            return
        await self.send_json({"type": kind, "id": rid, "result": result})


def make_app(token: str | None = None, meshes: MeshStore | None = None, initial: LabState | None = None,
             max_upload: int = DEFAULT_MAX_UPLOAD, upload_dir: str | Path | None = None,
             warnings: list[str] | None = None):
    """The lab's ASGI app (``app.state.token`` holds the token it requires); ``warnings``:
    what the page says at start (a scene file's keys the lab cannot show)."""
    from starlette.applications import Starlette
    from starlette.responses import HTMLResponse, JSONResponse, Response
    from starlette.routing import Mount, Route, WebSocketRoute
    from starlette.staticfiles import StaticFiles
    from starlette.websockets import WebSocketDisconnect

    token = token or secrets.token_urlsafe(18)
    meshes = meshes or MeshStore()
    initial = initial or LabState()
    upload_dir = Path(upload_dir or tempfile.mkdtemp(prefix="phong-lab-"))
    cookie = "phong_lab_" + secrets.token_hex(4)
    clients: set[Client] = set()

    async def index(request):
        html = (STATIC / "index.html").read_text()
        init = json.dumps({"state": initial.to_dict(), "meshes": mesh_list(), "defaults": defaults(),
                           "max_upload": max_upload, "warnings": list(warnings or [])}).replace("</", "<\\/")
        html = html.replace("/*PHONG_LAB_INIT*/null", init)
        resp = HTMLResponse(html, headers={"Cache-Control": "no-store"})
        resp.set_cookie(cookie, token, httponly=True, samesite="strict")
        return resp

    def mesh_list() -> list[dict]:
        with meshes._lock:
            return [{"id": f.id, "name": f.name} for f, _ in meshes._files.values()]

    async def render_png(request):
        """GET /api/render?state=JSON: the PNG of a state (for links and scripts)."""
        import io

        from PIL import Image

        try:
            state = parse_state(request.query_params.get("state", "{}"))
            img = (await asyncio.to_thread(Session(meshes).image, state))["color"]
        except (StateError, ValueError) as e:
            return _error(400, str(e))
        buf = io.BytesIO()
        Image.fromarray(img, "RGBA").save(buf, format="PNG")
        return Response(buf.getvalue(), media_type="image/png")

    async def upload(request):
        """POST /api/upload?name=FILE.obj with the file as the body: parsed off the loop."""
        from phong.assets import load

        name = Path(request.query_params.get("name", "")).name
        suffix = Path(name).suffix.lower()
        if suffix not in MESH_SUFFIXES:
            return _error(400, f"name must be a mesh file ending in {', '.join(MESH_SUFFIXES)}; "
                               f"got {name!r}")
        length = request.headers.get("content-length")
        if length is not None and length.isdigit() and int(length) > max_upload:
            return _error(413, f"upload is {int(length)} bytes; the limit is {max_upload} bytes "
                               "(phong lab --max-upload)")
        chunks, size = [], 0
        async for chunk in request.stream():
            size += len(chunk)
            if size > max_upload:
                return _error(413, f"upload is over the limit of {max_upload} bytes "
                                   "(phong lab --max-upload)")
            chunks.append(chunk)
        path = upload_dir / f"{secrets.token_hex(6)}{suffix}"
        path.write_bytes(b"".join(chunks))
        try:
            mesh = await asyncio.wait_for(asyncio.to_thread(load, path, Path(name).stem),
                                          UPLOAD_TIMEOUT)
        except asyncio.TimeoutError:
            path.unlink(missing_ok=True)
            return _error(422, f"{name}: not parsed within {UPLOAD_TIMEOUT:g} s")
        except (ValueError, OSError) as e:
            path.unlink(missing_ok=True)
            return _error(422, str(e).replace(str(path), name))
        f = meshes.add_file(path, name, mesh)
        return JSONResponse({"id": f.id, "name": f.name, "vertices": len(mesh.vertices),
                             "triangles": len(mesh.triangles)})

    async def read_body(request, limit: int, what: str):
        """The request's body, or a 413 response past ``limit`` bytes."""
        length = request.headers.get("content-length")
        if length is not None and length.isdigit() and int(length) > limit:
            return None, _error(413, f"{what} is {int(length)} bytes; the limit is {limit} bytes")
        chunks, size = [], 0
        async for chunk in request.stream():
            size += len(chunk)
            if size > limit:
                return None, _error(413, f"{what} is over the limit of {limit} bytes")
            chunks.append(chunk)
        return b"".join(chunks), None

    async def load_scene(request):
        """POST /api/scene?name=FILE.toml with the scene file as the body: parsed and mapped
        onto a lab state off the loop, with a timeout; 4xx naming the file and key."""
        from phong.lab.scenefile import MAX_SCENE_BYTES
        from phong.scene import SceneError

        name = Path(request.query_params.get("name", "")).name
        if Path(name).suffix.lower() not in (".toml", ".json"):
            return _error(400, f"name must be a scene file ending in .toml or .json; got {name!r}")
        data, refused = await read_body(request, min(max_upload, MAX_SCENE_BYTES), "the scene file")
        if refused is not None:
            return refused
        try:
            result = await asyncio.wait_for(
                asyncio.to_thread(Session(meshes).load_scene, data, name), UPLOAD_TIMEOUT)
        except asyncio.TimeoutError:
            return _error(422, f"{name}: not parsed within {UPLOAD_TIMEOUT:g} s")
        except (SceneError, StateError, ValueError, OSError) as e:
            return _error(422, str(e))
        result["meshes"] = mesh_list()
        return JSONResponse(result)

    async def mesh_file(request):
        """GET /api/mesh/ID: an uploaded or given mesh file, named as a saved scene names it."""
        from starlette.responses import FileResponse

        from phong.lab.scenefile import mesh_file_name

        try:
            f = meshes.file(request.path_params["id"])
        except StateError as e:
            return _error(404, str(e))
        if not f.path.is_file():
            return _error(404, f"mesh file {f.name!r} is no longer on disk")
        return FileResponse(f.path, filename=mesh_file_name(f.name),
                            media_type="application/octet-stream")

    async def ws_endpoint(ws):
        await ws.accept()
        client = Client(ws, Session(meshes))
        clients.add(client)
        worker = asyncio.create_task(client.work())
        try:
            while True:
                text = await ws.receive_text()
                try:
                    msg = json.loads(text)
                    if not isinstance(msg, dict):
                        raise ValueError("a message must be a JSON object")
                except ValueError as e:
                    await client.send_json({"type": "error", "error": f"message: {e}"})
                    continue
                client.offer(msg)
        except (WebSocketDisconnect, RuntimeError):
            pass
        finally:
            worker.cancel()
            clients.discard(client)

    async def favicon(request):
        return Response(status_code=204)

    routes = [Route("/", index), Route("/favicon.ico", favicon), Route("/api/render", render_png),
              Route("/api/upload", upload, methods=["POST"]),
              Route("/api/scene", load_scene, methods=["POST"]),
              Route("/api/mesh/{id}", mesh_file),
              WebSocketRoute("/ws", ws_endpoint),
              Mount("/static", StaticFiles(directory=STATIC))]
    app = Starlette(routes=routes)
    app.state.token = token
    app.state.clients = clients
    app.state.meshes = meshes
    return TokenGate(app, token, cookie), token


def is_loopback(host: str) -> bool:
    import ipaddress

    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def serve(app, host: str, port: int, on_ready=None) -> None:
    """Run the app with uvicorn until Ctrl-C (graceful: open websockets are closed)."""
    import socket

    import uvicorn

    sock = socket.socket(socket.AF_INET6 if ":" in host else socket.AF_INET)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    sock.bind((host, port))
    sock.listen(128)  # connections wait in the backlog until uvicorn serves them
    # no permessage-deflate: images are incompressible enough that zlib costs more than it saves
    config = uvicorn.Config(app, log_level="warning", ws_max_size=1 << 20, ws_per_message_deflate=True,
                            timeout_graceful_shutdown=2,
                            lifespan="off")
    server = uvicorn.Server(config)
    if on_ready is not None:
        on_ready(sock.getsockname()[1])
    server.run(sockets=[sock])
