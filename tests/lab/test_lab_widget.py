"""The Jupyter widget: run headless in a real kernel (nbclient), and its front end (the page's
own lab.js, through anywidget's render()) in Chromium wired to the real Python widget."""

import base64
import hashlib
import json

import nbformat
import numpy as np
from nbclient import NotebookClient

from phong.lab.server import STATIC
from phong.lab.session import MeshStore, Session
from phong.lab.state import LabState
from phong.lab.widget import LabWidget

NOTEBOOK = [
    """import hashlib, json, zlib
import phong.lab
from phong import Light, Material
w = phong.lab.widget("torus", lights=[Light.point((2, 2, 2), attenuation=(1, 0.1, 0))],
                     material=Material.plastic((0.2, 0.5, 0.9), shininess=64), size=[128, 96],
                     shading="gouraud")
w""",
    """sent = []
w.send = lambda content, buffers=None: sent.append((content, buffers))  # what the front end gets
w._on_msg(w, {"type": "state", "seq": 7, "state": w.state}, [])
w._on_msg(w, {"type": "explain", "id": 1, "state": w.state, "x": 40, "y": 48}, [])
w.state = {**w.state, "shading": "phong", "camera": {"azimuth": 40}}   # set from Python
try:
    w.state = {"material": {"shininess": 500}}
except Exception as e:
    error = str(e)
print(json.dumps({"state": w.state, "error": error, "image": sent[0][0],
                  "sha": hashlib.sha256(zlib.decompress(bytes(sent[0][1][0]))).hexdigest(),
                  "explain": sent[1][0], "frame": hashlib.sha256(w.frame().rgba8.tobytes()).hexdigest()}))""",
]


def test_widget_runs_in_a_kernel_and_its_state_is_readable_and_settable():
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(c) for c in NOTEBOOK])
    NotebookClient(nb, timeout=300, kernel_name="python3").execute()
    view = nb.cells[0].outputs[0]["data"]
    assert "application/vnd.jupyter.widget-view+json" in view
    out = json.loads(nb.cells[1].outputs[0]["text"])
    session = Session(MeshStore())
    first = LabState.from_dict({"mesh": {"source": "torus"}, "size": [128, 96], "shading": "gouraud",
                                "lights": [{"kind": "point", "position": [2, 2, 2], "attenuation": [1, 0.1, 0]}],
                                "material": {"ambient": [0.2 * 0.2, 0.2 * 0.5, 0.2 * 0.9],
                                             "diffuse": [0.2, 0.5, 0.9], "specular": [0.5, 0.5, 0.5],
                                             "shininess": 64}})
    img = session.image(first)["color"]
    assert out["image"] == {"type": "image", "kind": "color", "seq": 7, "width": 128, "height": 96,
                            "zlib": True}
    assert out["sha"] == hashlib.sha256(img.tobytes()).hexdigest()
    assert out["explain"]["result"]["explanation"] == json.loads(json.dumps(session.explain(first, 40, 48)["explanation"]))
    now = LabState.from_dict(out["state"])
    assert now.shading == "phong" and now.camera.azimuth == 40 and now.material == first.material
    assert out["frame"] == hashlib.sha256(session.image(now)["color"].tobytes()).hexdigest()
    assert "material.shininess" in out["error"] and "[0, 128]" in out["error"]


def test_widget_front_end_is_the_lab_page_code_and_drives_the_python_widget(browser):
    """anywidget's render() of lab.js in Chromium, its model wired to a real LabWidget."""
    w = LabWidget.create("sphere", size=[160, 120], shading="phong")
    assert w._esm == (STATIC / "lab.js").read_text()  # the page's own front end
    page = browser.new_page()
    errors = []
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    outbox = []

    def to_front(content, buffers=None):
        outbox.append((content, [base64.b64encode(bytes(b)).decode() for b in buffers or []]))

    w.send = to_front

    def from_front(kind, payload):
        if kind == "msg":
            w._on_msg(w, payload, [])
        elif kind == "state":
            w.state = payload
        out, outbox[:] = list(outbox), []
        return out

    page.expose_function("pyWidget", from_front)
    page.set_content("<main id=root></main>")
    page.add_style_tag(content=w._css)
    esm = w._esm
    page.evaluate("""async ([esm, state, defaults]) => {
      const mod = await import(URL.createObjectURL(new Blob([esm], {type: "text/javascript"})));
      const handlers = {};
      const data = {state, meshes: [], defaults};
      const deliver = (msgs) => { for (const [c, bufs] of msgs) {
        const views = bufs.map(b => { const s = atob(b); const a = new Uint8Array(s.length);
          for (let i = 0; i < s.length; i++) a[i] = s.charCodeAt(i); return new DataView(a.buffer); });
        (handlers["msg:custom"] || []).forEach(h => h(c, views)); } };
      const model = {
        get: (k) => data[k], set: (k, v) => { data[k] = v; },
        save_changes: () => window.pyWidget("state", data.state).then(deliver),
        on: (ev, h) => { (handlers[ev] = handlers[ev] || []).push(h); },
        send: (content) => window.pyWidget("msg", content).then(deliver),
      };
      window.model = model;
      mod.default.render({model, el: document.getElementById("root")});
    }""", [esm, w.state, w.defaults])
    page.wait_for_function("document.getElementById('root').phongLab.stats.frames > 0", timeout=60_000)
    page.wait_for_function("document.getElementById('root').phongLab.idle()")
    # a control in the widget sets the Python state, and the image is the state's render
    num = page.locator('[data-path="material.shininess"] input[type=number]')
    num.fill("100")
    num.press("Enter")
    page.wait_for_function("document.getElementById('root').phongLab.idle() && "
                           "document.getElementById('root').dataset.seq === '2'")
    assert LabState.from_dict(w.state).material.shininess == 100
    url = page.evaluate("document.querySelector('#root canvas.lab-image').toDataURL('image/png')")
    import io

    from PIL import Image

    shown = np.asarray(Image.open(io.BytesIO(base64.b64decode(url.split(",", 1)[1]))).convert("RGBA"))
    assert np.array_equal(shown, np.asarray(w.frame().rgba8))
    # the explain panel, from the widget
    page.evaluate("document.getElementById('root').phongLab.explainAt(80, 60)")
    page.wait_for_function("document.querySelector('#root .lab-explain').dataset.pixel === '80,60'")
    shown = json.loads(page.locator("#root .lab-explain").get_attribute("data-json"))
    assert shown["explanation"] == json.loads(json.dumps(w.explain(80, 60)["explanation"]))
    page.close()
    assert errors == []
