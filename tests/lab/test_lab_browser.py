"""The lab in a real browser (Debian's Chromium, Playwright) against a real `phong lab`.

Every displayed image is read back from the page's canvas and compared, bit for bit,
with what `phong render`, `phong explain` and `phong run` give for the page's state.
"""

from __future__ import annotations

import json
import math
import zlib

import numpy as np
import pytest
from labtools import MAX_UPLOAD, png

from phong.cli import main
from phong.lab.server import ZLIB
from phong.lab.session import MeshStore, Session
from phong.lab.state import LabState

STORE = MeshStore()


def lab_state(d: dict) -> LabState:
    return LabState.from_dict(d)


def render_argv(state: LabState, mesh_arg: str = "sphere") -> list[str]:
    return state.render_argv(STORE.get(state.mesh) if state.mesh.source != "file" else None, mesh_arg)


def phong_render(tmp_path, state: LabState, mesh_arg: str = "sphere", mesh=None) -> np.ndarray:
    mesh = mesh if mesh is not None else STORE.get(state.mesh)
    out = tmp_path / "render.png"
    assert main(["render", *state.render_argv(mesh, mesh_arg), "-o", str(out)]) == 0
    return png(out)


def highlight_x(img: np.ndarray) -> float:
    """Mean x of the brightest pixels (the specular highlight)."""
    lum = img[..., :3].astype(float).sum(-1)
    ys, xs = np.nonzero(lum >= lum.max() - 6)
    return float(xs.mean())


def drag_slider(page, path: str, dx: float) -> None:
    """Drag the range input of control ``path`` by dx pixels with the mouse, in small steps."""
    rng = page.page.locator(f'[data-path="{path}"] input[type=range]')
    rng.scroll_into_view_if_needed()
    box = rng.bounding_box()
    lo, hi, v = (float(rng.get_attribute("min")), float(rng.get_attribute("max")),
                 float(rng.evaluate("e => e.value")))
    thumb = 8.0  # half of Chromium's thumb
    x = box["x"] + thumb + (v - lo) / (hi - lo) * (box["width"] - 2 * thumb)
    y = box["y"] + box["height"] / 2
    m = page.page.mouse
    m.move(x, y)
    m.down()
    for i in range(1, 11):
        m.move(x + dx * i / 10, y)
        page.page.wait_for_timeout(15)
    m.up()
    page.wait_idle()


def one_light(az: float, el: float = 20.0) -> dict:
    a, e = math.radians(az), math.radians(el)
    return {"kind": "directional", "position": [math.cos(e) * math.sin(a), math.sin(e), math.cos(e) * math.cos(a)]}


def test_dragging_a_lights_azimuth_slider_moves_the_highlight_its_way(open_page):
    page = open_page()
    page.set_state({**page.state(), "size": [384, 384], "lights": [one_light(-30)],
                    "material": {"diffuse": [0.6, 0.2, 0.2], "specular": [1, 1, 1], "shininess": 64}})
    x0 = highlight_x(page.pixels())
    drag_slider(page, "lights.0.azimuth", 60)
    s1 = page.state()
    az1 = math.degrees(math.atan2(s1["lights"][0]["position"][0], s1["lights"][0]["position"][2]))
    x1 = highlight_x(page.pixels())
    assert az1 > -25, "the drag moved the slider toward +azimuth"
    assert x1 > x0 + 5, f"light moved toward +x (right): the highlight moves right ({x0:.1f} -> {x1:.1f})"
    drag_slider(page, "lights.0.azimuth", -120)
    x2 = highlight_x(page.pixels())
    assert x2 < x1 - 5, f"and back left ({x1:.1f} -> {x2:.1f})"
    assert np.array_equal(page.pixels(), Session(STORE).image(lab_state(page.state()))["color"])


def test_switching_shading_shows_phong_render_of_the_same_state(open_page, tmp_path):
    page = open_page()
    page.set_state({**page.state(), "lights": [
        {"kind": "point", "position": [2, 1.5, 2.5], "attenuation": [1, 0.05, 0.02]},
        {"kind": "spot", "position": [-1, 3, 1], "direction": [0.3, -1, -0.3], "cutoff": 20, "exponent": 4,
         "diffuse": [0.3, 0.5, 1.0]}], "mesh": {"source": "torus", "detail": 24}})
    images = {}
    for mode in ("flat", "gouraud", "phong"):
        page.page.select_option('[data-path="shading"] select', mode)
        page.wait_idle()
        state = lab_state(page.state())
        assert state.shading == mode
        images[mode] = page.pixels()
        assert np.array_equal(images[mode], phong_render(tmp_path, state, "torus")), mode
    assert not np.array_equal(images["flat"], images["gouraud"])
    assert not np.array_equal(images["gouraud"], images["phong"])


def test_clicking_a_pixel_shows_phong_explain_of_it(open_page, tmp_path, capsys):
    page = open_page()
    page.set_state({**page.state(), "shading": "gouraud", "lights": [
        {"kind": "point", "position": [1.5, 2, 2.5], "attenuation": [1, 0.1, 0]}, one_light(40)]})
    x, y = 230, 250
    page.page.mouse.click(*page.canvas_point(x, y))
    pre = page.page.locator(".lab-explain")
    page.page.wait_for_function(f"document.querySelector('.lab-explain').dataset.pixel === '{x},{y}'")
    shown = json.loads(pre.get_attribute("data-json"))
    state = lab_state(page.state())
    capsys.readouterr()
    assert main(["explain", *render_argv(state), "--pixel", f"{x},{y}", "--json"]) == 0
    assert shown["explanation"] == json.loads(capsys.readouterr().out)
    assert main(["explain", *render_argv(state), "--pixel", f"{x},{y}"]) == 0
    assert pre.inner_text().strip() == capsys.readouterr().out.strip()  # the same table, too
    assert [round(v * 255) for v in shown["explanation"]["color"]] == page.pixels()[y, x].tolist()


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_generated_program_run_by_phong_run_equals_the_displayed_frame(open_page, tmp_path, shading):
    page = open_page()
    page.set_state({**page.state(), "shading": shading, "size": [320, 256], "lights": [
        {"kind": "spot", "position": [0.5, 2.5, 2], "direction": [-0.2, -1, -0.8], "cutoff": 30,
         "exponent": 10, "attenuation": [1, 0.02, 0.01]}, one_light(-50, 10)],
        "light_model": {"local_viewer": True, "separate_specular": True}})
    page.page.get_by_role("button", name="PyOpenGL + GLUT program").click()
    page.page.wait_for_function("document.querySelector('.lab-code').dataset.kind === 'program'")
    program = page.page.locator(".lab-code").input_value()
    assert "glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION" in program and "glMaterialfv" in program
    note = page.page.locator(".lab-note").inner_text()
    path = tmp_path / "lab_program.py"
    path.write_text(program)
    out = tmp_path / "run.png"
    assert main(["run", str(path), "-o", str(out)]) == 0
    if shading != "flat":
        assert note == "`phong run` of this program gives the image above bit for bit."
        assert np.array_equal(png(out), page.pixels())
    else:  # the page says GL's arithmetic of the centroid may move a rare pixel one level
        assert note.startswith("Not bit for bit: flat:")
        diff = np.abs(png(out).astype(int) - page.pixels())
        assert diff.max() <= 1 and (diff.max(-1) > 0).mean() <= 1e-4


def test_the_page_says_when_gl_cannot_give_the_same_image(open_page):
    page = open_page()
    page.set_state({**page.state(), "light_model": {"specular_model": "phong"}})
    page.page.get_by_role("button", name="PyOpenGL + GLUT program").click()
    page.page.wait_for_function("document.querySelector('.lab-code').dataset.kind === 'program'")
    assert "Not bit for bit" in page.page.locator(".lab-note").inner_text()
    assert "R·V is not a GL specular model" in page.page.locator(".lab-note").inner_text()


def test_requests_without_the_token_are_refused(lab):
    import urllib.error
    import urllib.request

    from websockets.exceptions import InvalidStatus
    from websockets.sync.client import connect

    for path in ("/", "/static/lab.js", "/api/render", "/?token=wrong", "/static/lab.js?token=x" + lab.token):
        with pytest.raises(urllib.error.HTTPError) as e:
            urllib.request.urlopen(lab.base + path)
        assert e.value.code == 403, path
    req = urllib.request.Request(lab.base + "/api/upload?name=a.obj", data=b"v 0 0 0", method="POST")
    with pytest.raises(urllib.error.HTTPError) as e:
        urllib.request.urlopen(req)
    assert e.value.code == 403
    for q in ("", "?token=wrong"):
        with pytest.raises(InvalidStatus) as e, connect(f"ws://127.0.0.1:{lab.port}/ws{q}", open_timeout=10):
            pass
        assert e.value.response.status_code == 403
    assert urllib.request.urlopen(lab.url).status == 200
    assert urllib.request.urlopen(f"{lab.base}/static/lab.js?token={lab.token}").status == 200
    with connect(f"ws://127.0.0.1:{lab.port}/ws?token={lab.token}", open_timeout=10):
        pass


def test_malformed_parameters_get_a_4xx_naming_the_field(lab):
    import urllib.error
    import urllib.parse
    import urllib.request

    cases = [({"material": {"shininess": 200}}, ["material.shininess", "[0, 128]"]),
             ({"lights": [{"kind": "spot", "cutoff": -3}]}, ["lights[0].cutoff", "[0, 90]"]),
             ("{not json", ["state must be JSON"])]
    for state, words in cases:
        text = state if isinstance(state, str) else json.dumps(state)
        url = f"{lab.base}/api/render?token={lab.token}&state={urllib.parse.quote(text)}"
        with pytest.raises(urllib.error.HTTPError) as e:
            urllib.request.urlopen(url)
        assert e.value.code == 400
        msg = json.loads(e.value.read())["error"]
        assert all(w in msg for w in words), msg
    req = urllib.request.Request(f"{lab.base}/api/upload?name=model.exe&token={lab.token}", data=b"x",
                                 method="POST")
    with pytest.raises(urllib.error.HTTPError) as e:
        urllib.request.urlopen(req)
    assert e.value.code == 400 and ".obj" in json.loads(e.value.read())["error"]


def test_latest_state_wins_over_the_websocket(lab):
    """30 states sent at once: fewer images come back, in order, the last for the last state."""
    from websockets.sync.client import connect

    states = [LabState(size=(256, 256)).to_dict() for _ in range(30)]
    for i, s in enumerate(states):
        s["material"]["shininess"] = 2.0 + 4 * i
    with connect(f"ws://127.0.0.1:{lab.port}/ws?token={lab.token}", max_size=None) as ws:
        for i, s in enumerate(states, 1):
            ws.send(json.dumps({"type": "state", "seq": i, "state": s}))
        seqs, last = [], None
        while not seqs or seqs[-1] != 30:
            msg = ws.recv(timeout=60)
            assert isinstance(msg, bytes), msg
            kind, seq, w, h = np.frombuffer(msg[:16], "<u4")
            assert kind == ZLIB  # the colour image (kind 0), compressed
            seqs.append(int(seq))
            last = np.frombuffer(zlib.decompress(msg[16:]), np.uint8).reshape(h, w, 4)
    assert seqs == sorted(seqs) and len(seqs) < 30, seqs
    assert np.array_equal(last, Session(STORE).image(lab_state(states[-1]))["color"])


def test_oversize_or_corrupt_upload_gets_a_clear_error_and_the_page_stays_usable(open_page, tmp_path):
    import trimesh

    page = open_page(allow=("Failed to load resource",))  # Chromium logs the 413 and 422 answers
    upload = page.page.locator('input[type=file][accept^=".obj"]')
    big = tmp_path / "big.obj"
    big.write_text("".join(f"v {i} {i} {i}\n" for i in range(MAX_UPLOAD // 10)))
    assert big.stat().st_size > MAX_UPLOAD
    upload.set_input_files(str(big))
    alert = page.page.locator(".lab-alert")
    page.page.wait_for_function("document.querySelector('.lab-alert').textContent !== ''")
    assert f"the limit is {MAX_UPLOAD} bytes" in alert.inner_text()
    bad = tmp_path / "broken.ply"
    bad.write_bytes(b"ply\nformat binary_little_endian 1.0\nelement vertex 99\n\x00\x01garbage")
    page.page.evaluate("document.querySelector('.lab-alert').textContent = ''")
    upload.set_input_files(str(bad))
    page.page.wait_for_function("document.querySelector('.lab-alert').textContent !== ''")
    # phong.assets' one-line message, about the uploaded name (not the server's temp file)
    assert alert.inner_text().startswith("broken.ply: ") and "end_header" in alert.inner_text()
    # still usable: a control renders, then a good upload is drawn as phong render draws the file
    num = page.page.locator('[data-path="material.shininess"] input[type=number]')
    num.fill("90")
    num.press("Enter")
    page.wait_idle()
    assert page.state()["material"]["shininess"] == 90
    assert np.array_equal(page.pixels(), Session(STORE).image(lab_state(page.state()))["color"])
    good = tmp_path / "ico.stl"
    trimesh.creation.icosphere(subdivisions=1).export(good)
    upload.set_input_files(str(good))
    page.page.wait_for_function("window.phongLab.getState().mesh.source === 'file'")
    page.wait_idle()
    assert alert.inner_text() == ""
    code = page.page.evaluate("""async () => {
        const r = await fetch('/api/render?state=' + encodeURIComponent(JSON.stringify(window.phongLab.getState())));
        return r.status; }""")
    assert code == 200  # the page's own requests carry the token (its cookie)
    state = lab_state(page.state())
    from phong.assets import load

    out = tmp_path / "r.png"
    mesh = load(good)
    argv = state.render_argv(mesh, str(good))
    assert main(["render", *argv, "-o", str(out)]) == 0
    assert np.array_equal(page.pixels(), png(out))


def test_five_pages_do_not_cross_state(open_page):
    pages = [open_page() for _ in range(5)]
    states = []
    for i, p in enumerate(pages):
        s = {**p.state(), "size": [192, 192],
             "material": {"diffuse": [0.2 * i, 0.9 - 0.15 * i, 0.5], "shininess": 10 + 25 * i},
             "camera": {"azimuth": -60 + 30 * i}}
        states.append(s)
        p.page.evaluate("s => window.phongLab.setState(s)", s)  # all five at once, then wait
    session = Session(STORE)
    for p, s in zip(pages, states, strict=True):
        p.wait_idle()
        assert lab_state(p.state()) == lab_state(s)
        assert np.array_equal(p.pixels(), session.image(lab_state(s))["color"])
    assert len({p.pixels().tobytes() for p in pages}) == 5


def test_keyboard_orbit_and_a_link_reproduce_the_view(open_page):
    page = open_page()
    az0 = page.state()["camera"]["azimuth"]
    page.page.locator("canvas.lab-image").focus()
    page.page.keyboard.press("ArrowRight")
    page.page.keyboard.press("ArrowRight")
    page.page.keyboard.press("-")
    page.wait_idle()
    s = page.state()
    assert s["camera"]["azimuth"] == az0 - 10 and s["camera"]["distance"] > 1
    page.page.wait_for_function(
        "decodeURIComponent(location.hash).includes(JSON.stringify(window.phongLab.getState()))")
    link = page.page.url
    other = open_page(link)
    assert other.state() == s
    assert np.array_equal(other.pixels(), page.pixels())
    # labelled controls: every input and select has a label or an aria-label
    unlabelled = page.page.evaluate("""[...document.querySelectorAll('.lab-controls input, .lab-controls select')]
        .filter(e => !e.getAttribute('aria-label') && !(e.id && document.querySelector(`label[for="${e.id}"]`)))
        .map(e => e.outerHTML)""")
    assert unlabelled == []


def test_terms_side_by_side_and_many_interactions_log_no_console_error(open_page):
    page = open_page()
    pg = page.page
    pg.get_by_label("show the terms side by side").check()
    page.wait_idle()
    frame = Session(STORE).frame(lab_state(page.state()), terms=True)
    import base64
    import io

    from PIL import Image

    for term in ("ambient", "diffuse", "specular", "emission"):
        url = pg.evaluate(f"document.querySelector('canvas[aria-label=\"{term} term\"]').toDataURL('image/png')")
        img = np.asarray(Image.open(io.BytesIO(base64.b64decode(url.split(",", 1)[1]))).convert("RGBA"))
        want = frame.term_rgba8(term)
        opaque = want[..., 3] == 255
        assert np.array_equal(img[opaque], want[opaque]), term
    box = pg.locator("canvas.lab-image").bounding_box()
    cx, cy = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    pg.mouse.move(cx, cy)
    pg.mouse.down()
    pg.mouse.move(cx + 60, cy + 20, steps=8)
    pg.mouse.up()
    pg.mouse.wheel(0, 200)
    pg.get_by_role("button", name="Add a light").click()
    pg.locator('[data-path="lights.1.kind"] select').select_option("spot")
    pg.get_by_label("a back material (used with two-sided lighting)").check()
    pg.get_by_label("two-sided", exact=True).check()
    pg.get_by_role("button", name="phong snippet").click()
    pg.get_by_role("button", name="Remove light 1").click()
    page.wait_idle()
    s = lab_state(page.state())
    assert len(s.lights) == 1 and s.lights[0].kind == "spot" and s.back_material is not None
    assert np.array_equal(page.pixels(), Session(STORE).image(s)["color"])


def test_save_and_load_the_state_as_json(open_page, tmp_path):
    page = open_page()
    page.set_state({**page.state(), "shading": "phong", "material": {"shininess": 77}})
    with page.page.expect_download() as dl:
        page.page.get_by_role("button", name="Save state (JSON)").click()
    saved = json.loads(open(dl.value.path()).read())
    assert lab_state(saved) == lab_state(page.state())
    saved["shading"], saved["material"]["shininess"] = "gouraud", 5
    path = tmp_path / "state.json"
    path.write_text(json.dumps(saved))
    page.page.locator('input[type=file][accept^=".json"]').set_input_files(str(path))
    page.page.wait_for_function("window.phongLab.getState().shading === 'gouraud'")
    page.wait_idle()
    assert lab_state(page.state()) == lab_state(saved)
    assert np.array_equal(page.pixels(), Session(STORE).image(lab_state(saved))["color"])
