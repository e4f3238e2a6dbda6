// phong lab: the page and the Jupyter widget share this module.
// createLab(root, transport, init) builds every control from the state; a transport
// (socketTransport for the page, widgetTransport for anywidget) carries states to the
// renderer and images back. The changes of one event are sent as one state, at most two
// states in flight; the renderer keeps only the newest state it has not rendered yet
// (stale ones are dropped) and renders one at a time per client, so images come back in
// order, the latest last.

const PRIMITIVES = ["sphere", "icosphere", "cube", "torus", "plane", "cylinder"];
const DETAIL = { sphere: [3, 256, 48], icosphere: [0, 6, 3], torus: [3, 256, 48],
  cylinder: [3, 256, 48], plane: [1, 256, 16], cube: [0, 0, 0] };
const KINDS = ["color", "ambient", "diffuse", "specular", "emission"];
const TERMS = ["ambient", "diffuse", "specular", "emission"];
const MAX_LIGHTS = 8;
const DEG = Math.PI / 180;

const newLight = { kind: "point", position: [2, 2, 2], direction: [-1, -1, -1] };

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "class") e.className = v;
    else if (k.startsWith("on")) e.addEventListener(k.slice(2), v);
    else if (v !== undefined && v !== null && v !== false) e.setAttribute(k, v === true ? "" : v);
  }
  for (const c of children) if (c !== null && c !== undefined) e.append(c);
  return e;
}

const clone = (x) => JSON.parse(JSON.stringify(x));
const hex = (rgb) => "#" + rgb.map((c) => Math.round(Math.min(1, Math.max(0, c)) * 255)
  .toString(16).padStart(2, "0")).join("");
const unhex = (h) => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16) / 255);
let uid = 0;
const nextId = (p) => `${p}-${++uid}`;

// ---------------------------------------------------------------------------
// Transports

// Images arrive in order; zlib-compressed ones are inflated in order too.
function deliverImage(t, kind, seq, w, h, bytes, compressed) {
  t.chain = (t.chain || Promise.resolve()).then(async () => {
    let data = bytes;
    if (compressed) {
      const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("deflate"));
      data = new Uint8Array(await new Response(stream).arrayBuffer());
    }
    t.onImage && t.onImage(kind, seq, w, h, new Uint8ClampedArray(data.buffer, data.byteOffset, data.byteLength));
  });
}

export function socketTransport(token) {
  const t = { onImage: null, onError: null, onOpen: null, pending: new Map(), ws: null, queue: [] };
  let rid = 0;
  const url = `${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/ws?token=${encodeURIComponent(token)}`;
  const connect = () => {
    const ws = new WebSocket(url);
    ws.binaryType = "arraybuffer";
    ws.onopen = () => { t.ws = ws; for (const m of t.queue.splice(0)) ws.send(m); t.onOpen && t.onOpen(); };
    ws.onmessage = (ev) => {
      if (typeof ev.data === "string") {
        const msg = JSON.parse(ev.data);
        if (msg.id !== undefined && t.pending.has(msg.id)) {
          const { resolve, reject } = t.pending.get(msg.id);
          t.pending.delete(msg.id);
          msg.type === "error" ? reject(new Error(msg.error)) : resolve(msg.result);
        } else if (msg.type === "error") t.onError && t.onError(msg);
        return;
      }
      const h = new Uint32Array(ev.data, 0, 4);
      deliverImage(t, KINDS[h[0] & 0xff], h[1], h[2], h[3], new Uint8Array(ev.data, 16), (h[0] & 0x100) !== 0);
    };
    ws.onclose = () => { t.ws = null; t.onError && t.onError({ error: "connection to the lab closed", closed: true }); };
  };
  const send = (obj) => {
    const m = JSON.stringify(obj);
    if (t.ws && t.ws.readyState === 1) t.ws.send(m); else t.queue.push(m);
  };
  t.sendState = (seq, state, terms) => send({ type: "state", seq, state, terms });
  t.request = (type, state, extra = {}) => new Promise((resolve, reject) => {
    const id = ++rid;
    t.pending.set(id, { resolve, reject });
    send({ type, id, state, ...extra });
  });
  t.upload = async (file) => {
    const r = await fetch(`/api/upload?name=${encodeURIComponent(file.name)}&token=${encodeURIComponent(token)}`,
      { method: "POST", body: file });
    const body = await r.json().catch(() => ({ error: `upload failed (HTTP ${r.status})` }));
    if (!r.ok) throw new Error(body.error || `upload failed (HTTP ${r.status})`);
    return body;
  };
  t.loadScene = async (file) => {
    const r = await fetch(`/api/scene?name=${encodeURIComponent(file.name)}&token=${encodeURIComponent(token)}`,
      { method: "POST", body: file });
    const body = await r.json().catch(() => ({ error: `scene refused (HTTP ${r.status})` }));
    if (!r.ok) throw new Error(body.error || `scene refused (HTTP ${r.status})`);
    return body;
  };
  t.meshUrl = (id) => `/api/mesh/${encodeURIComponent(id)}?token=${encodeURIComponent(token)}`;
  connect();
  return t;
}

export function widgetTransport(model) {
  const t = { onImage: null, onError: null, onOpen: null, pending: new Map(), onState: null };
  let rid = 0;
  model.on("msg:custom", (msg, buffers) => {
    if (msg.type === "image") {
      const b = buffers[0];
      deliverImage(t, msg.kind, msg.seq, msg.width, msg.height,
        new Uint8Array(b.buffer, b.byteOffset, b.byteLength), !!msg.zlib);
    } else if (msg.id !== undefined && t.pending.has(msg.id)) {
      const { resolve, reject } = t.pending.get(msg.id);
      t.pending.delete(msg.id);
      msg.type === "error" ? reject(new Error(msg.error)) : resolve(msg.result);
    } else if (msg.type === "error") t.onError && t.onError(msg);
  });
  model.on("change:state", () => t.onState && t.onState(model.get("state")));
  t.sendState = (seq, state, terms) => {
    model.set("state", state);
    model.save_changes();
    model.send({ type: "state", seq, state, terms });
  };
  t.request = (type, state, extra = {}) => new Promise((resolve, reject) => {
    const id = ++rid;
    t.pending.set(id, { resolve, reject });
    model.send({ type, id, state, ...extra });
  });
  t.upload = (file) => new Promise((resolve, reject) => {
    file.arrayBuffer().then((buf) => {
      const id = ++rid;
      t.pending.set(id, { resolve, reject });
      model.send({ type: "upload", id, name: file.name }, [buf]);
    });
  });
  t.loadScene = (file) => new Promise((resolve, reject) => {
    file.arrayBuffer().then((buf) => {
      const id = ++rid;
      t.pending.set(id, { resolve, reject });
      model.send({ type: "load_scene", id, name: file.name }, [buf]);
    });
  });
  t.meshUrl = null;  // (a notebook has no server to download the mesh file from)
  setTimeout(() => t.onOpen && t.onOpen(), 0);
  return t;
}

// ---------------------------------------------------------------------------
// The lab

// A partial state (a saved file, a link, setState) filled in with the defaults
function merge(base, over) {
  if (over === undefined) return clone(base);
  if (base === null || typeof base !== "object" || Array.isArray(base) || over === null || typeof over !== "object") return over;
  const out = clone(base);
  for (const [k, v] of Object.entries(over)) out[k] = k in base ? merge(base[k], v) : v;
  return out;
}

export function createLab(root, transport, init, options = {}) {
  const D = init.defaults;
  const normalize = (st) => {
    const s = merge(D.state, st);
    s.lights = (st && Array.isArray(st.lights) ? st.lights : D.state.lights).map((l) => merge(D.light, l));
    if (s.back_material) s.back_material = merge(D.material, st.back_material);
    delete s.version;
    return s;
  };
  let S = normalize(init.state);
  if (options.url && location.hash.startsWith("#state=")) {
    try { S = normalize(JSON.parse(decodeURIComponent(location.hash.slice(7)))); } catch (e) { /* keep init */ }
  }
  const meshes = [...(init.meshes || [])];
  let seq = 0, done = 0, scheduled = false, sentAt = new Map(), showTerms = false;
  const stats = { frames: 0, shown: [], latencies: [], errors: 0, lastSeq: 0 };
  let dragTarget = "camera";

  root.classList.add("phong-lab");
  root.innerHTML = "";
  const canvas = el("canvas", { class: "lab-image", tabindex: 0, role: "img",
    "aria-label": "the rendered image: drag or arrow keys to orbit, wheel or +/- to zoom, click or Enter to explain a pixel",
    width: S.size[0], height: S.size[1] });
  const marker = el("div", { class: "lab-marker", hidden: true });
  const status = el("div", { class: "lab-status", role: "status", "aria-live": "polite" }, "connecting…");
  const alert = el("div", { class: "lab-alert", role: "alert" });
  // what a loaded scene holds that the lab cannot show (kept until the next scene)
  const notes = el("ul", { class: "lab-warnings", "aria-label": "scene warnings" });
  const showWarnings = (ws) => {
    notes.innerHTML = "";
    for (const w of ws || []) notes.append(el("li", {}, `warning: ${w}`));
  };
  showWarnings(init.warnings);
  const termsRow = el("div", { class: "lab-terms", hidden: true });
  const termCanvas = {};
  for (const k of [...TERMS, "color"]) {
    const c = el("canvas", { width: 1, height: 1, "aria-label": `${k === "color" ? "clamped sum" : k} term` });
    termCanvas[k] = c;
    termsRow.append(el("figure", {}, c, el("figcaption", {}, k === "color" ? "clamped sum" : k)));
  }
  const explainPre = el("pre", { class: "lab-explain", tabindex: 0, "aria-label": "explanation of the clicked pixel" },
    "Click a pixel of the image to see phong explain's breakdown of it.");
  const codeBox = el("textarea", { class: "lab-code", readonly: true, rows: 14, "aria-label": "generated code" });
  const codeNote = el("p", { class: "lab-note" });
  const controls = el("div", { class: "lab-controls" });
  const view = el("div", { class: "lab-view" },
    el("div", { class: "lab-canvas-wrap" }, canvas, marker), status, alert, notes, termsRow,
    el("section", { "aria-label": "explain" }, el("h2", {}, "Explain a pixel"), explainPre),
    el("section", { "aria-label": "code" }, el("h2", {}, "The state as code"),
      el("div", { class: "lab-row" },
        el("button", { type: "button", onclick: () => showCode("program") }, "PyOpenGL + GLUT program"),
        el("button", { type: "button", onclick: () => showCode("snippet") }, "phong snippet"),
        el("button", { type: "button", onclick: () => downloadCode() }, "Download")),
      codeNote, codeBox));
  root.append(view, controls);

  // ---- rendering and display
  const ctx2d = canvas.getContext("2d");
  // At most two states in flight: the renderer works on the next while the last image
  // travels and is drawn, and a slow client never has a queue of stale images.
  const IN_FLIGHT = 2;
  let dirty = false;
  function request() {
    dirty = true;
    if (scheduled) return;
    scheduled = true;
    setTimeout(() => {  // the changes of one event, sent as one state
      scheduled = false;
      send();
    }, 0);
  }
  function send() {
    if (!dirty || seq - done >= IN_FLIGHT) return;
    dirty = false;
    ++seq;
    sentAt.set(seq, performance.now());
    transport.sendState(seq, S, showTerms);
    if (options.url) scheduleUrl();
  }
  function finished(s) {
    if (s > done) done = s;
    for (const k of sentAt.keys()) if (k < done) sentAt.delete(k);  // dropped by the renderer
    send();
  }
  let urlTimer = null;
  function scheduleUrl() {
    clearTimeout(urlTimer);
    urlTimer = setTimeout(() => history.replaceState(null, "", location.pathname + location.search +
      "#state=" + encodeURIComponent(JSON.stringify(S))), 200);
  }
  transport.onImage = (kind, s, w, h, bytes) => {
    const target = kind === "color" ? canvas : termCanvas[kind];
    if (target.width !== w) target.width = w;
    if (target.height !== h) target.height = h;
    const c = target === canvas ? ctx2d : target.getContext("2d");
    c.putImageData(new ImageData(new Uint8ClampedArray(bytes), w, h), 0, 0);
    if (kind !== "color") return;
    if (showTerms) {
      const tc = termCanvas.color;
      tc.width = w; tc.height = h;
      tc.getContext("2d").putImageData(new ImageData(new Uint8ClampedArray(bytes), w, h), 0, 0);
    }
    const now = performance.now();
    stats.frames++; stats.lastSeq = s;
    stats.shown.push(now);
    while (stats.shown.length && now - stats.shown[0] > 1000) stats.shown.shift();
    if (sentAt.has(s)) { stats.latencies.push(now - sentAt.get(s)); sentAt.delete(s); }
    if (stats.latencies.length > 200) stats.latencies.shift();
    const lat = stats.latencies.length ? ` · ${stats.latencies.at(-1).toFixed(0)} ms` : "";
    status.textContent = `${w}×${h} · ${stats.shown.length} frames/s${lat}`;
    root.dataset.seq = String(s);
    finished(s);
  };
  transport.onError = (msg) => {
    stats.errors++;
    alert.textContent = msg.error;
    if (typeof msg.seq === "number") finished(msg.seq);
    if (msg.closed) status.textContent = "disconnected";
  };
  transport.onOpen = () => request();
  transport.onState = (st) => {  // set from Python (widget)
    const n = normalize(st);
    if (JSON.stringify(n) === JSON.stringify(S)) return;
    S = n; build(); request();
  };

  // ---- generic controls
  function get(path) { return path.reduce((o, k) => o[k], S); }
  function set(path, v) { const o = path.slice(0, -1).reduce((o, k) => o[k], S); o[path.at(-1)] = v; }
  function changed() { alert.textContent = ""; request(); }

  function numberControl(label, path, min, max, step, opts = {}) {
    const id = nextId("n");
    const getv = opts.get || (() => get(path)), setv = opts.set || ((x) => set(path, x));
    const v = getv();
    const range = el("input", { type: "range", id, min, max, step, value: v, "aria-label": label });
    const num = el("input", { type: "number", min, max, step, value: v, "aria-label": `${label} (number)`, class: "lab-num" });
    const apply = (x, from) => {
      x = Number(x);
      if (!Number.isFinite(x)) return;
      x = Math.min(max, Math.max(min, x));
      if (from !== range) range.value = x;
      if (from !== num) num.value = x;
      setv(x);
      opts.onchange ? opts.onchange(x) : changed();
    };
    range.addEventListener("input", () => apply(range.value, range));
    num.addEventListener("change", () => apply(num.value, num));
    const row = el("div", { class: "lab-field" }, el("label", { for: id }, label), range, num);
    row.dataset.path = path.join(".");
    return row;
  }
  function colorControl(label, path) {
    const id = nextId("c");
    const input = el("input", { type: "color", id, value: hex(get(path)) });
    input.addEventListener("input", () => { set(path, unhex(input.value)); changed(); });
    const row = el("div", { class: "lab-field" }, el("label", { for: id }, label), input);
    row.dataset.path = path.join(".");
    return row;
  }
  function selectControl(label, path, choices, onchange) {
    const id = nextId("s");
    const sel = el("select", { id }, ...choices.map((c) => el("option", { value: c, selected: get(path) === c }, c)));
    sel.addEventListener("change", () => { set(path, sel.value); onchange ? onchange(sel.value) : changed(); });
    const row = el("div", { class: "lab-field" }, el("label", { for: id }, label), sel);
    row.dataset.path = path.join(".");
    return row;
  }
  function checkControl(label, path) {
    const id = nextId("k");
    const box = el("input", { type: "checkbox", id, checked: get(path) });
    box.addEventListener("change", () => { set(path, box.checked); changed(); });
    const row = el("div", { class: "lab-field lab-check" }, box, el("label", { for: id }, label));
    row.dataset.path = path.join(".");
    return row;
  }
  function vectorControl(label, path, min, max, step) {
    const row = el("div", { class: "lab-field lab-vector" }, el("span", { class: "lab-label" }, label));
    ["x", "y", "z"].forEach((axis, i) => {
      const id = nextId("v");
      const input = el("input", { type: "number", id, min, max, step, value: get(path)[i], class: "lab-num",
        "aria-label": `${label} ${axis}` });
      input.addEventListener("change", () => {
        const x = Number(input.value);
        if (!Number.isFinite(x)) return;
        const v = get(path).slice(); v[i] = x; set(path, v); build(); changed();
      });
      row.append(el("label", { for: id, class: "lab-axis" }, axis), input);
    });
    row.dataset.path = path.join(".");
    return row;
  }
  function group(title, ...children) {
    return el("fieldset", {}, el("legend", {}, title), ...children);
  }
  function materialGroup(title, key) {
    return group(title,
      colorControl("ambient k_a", [key, "ambient"]), colorControl("diffuse k_d", [key, "diffuse"]),
      numberControl("alpha", [key, "alpha"], 0, 1, 0.01),
      colorControl("specular k_s", [key, "specular"]), colorControl("emission e_m", [key, "emission"]),
      numberControl("shininess m", [key, "shininess"], 0, 128, 1));
  }
  const sph = (p) => {
    const r = Math.hypot(...p) || 1;
    return [Math.atan2(p[0], p[2]) / DEG, Math.asin(Math.max(-1, Math.min(1, p[1] / r))) / DEG, r];
  };
  const fromSph = (az, elv, r) => [r * Math.cos(elv * DEG) * Math.sin(az * DEG), r * Math.sin(elv * DEG),
    r * Math.cos(elv * DEG) * Math.cos(az * DEG)];
  function lightGroup(i) {
    const L = S.lights[i];
    const [az, elv] = sph(L.position);
    const angles = { az: Math.round(az * 100) / 100, el: Math.round(elv * 100) / 100 };
    const onAngle = () => {
      L.position = fromSph(angles.az, angles.el, Math.hypot(...L.position) || 1);
      const row = controls.querySelector(`[data-path="lights.${i}.position"]`);
      if (row) row.querySelectorAll("input").forEach((inp, j) => { inp.value = +L.position[j].toFixed(4); });
      changed();
    };
    const g = group(`Light ${i + 1}`,
      selectControl("type", ["lights", i, "kind"], ["directional", "point", "spot"], () => { build(); changed(); }),
      vectorControl(L.kind === "directional" ? "direction toward the light" : "position", ["lights", i, "position"], -100, 100, 0.1));
    const azRow = numberControl(`light ${i + 1} azimuth°`, ["lights", i, "azimuth"], -180, 180, 1,
      { get: () => angles.az, set: (x) => { angles.az = x; }, onchange: onAngle });
    const elRow = numberControl(`light ${i + 1} elevation°`, ["lights", i, "elevation"], -89, 89, 1,
      { get: () => angles.el, set: (x) => { angles.el = x; }, onchange: onAngle });
    azRow.dataset.path = `lights.${i}.azimuth`; elRow.dataset.path = `lights.${i}.elevation`;
    g.append(azRow, elRow);
    if (L.kind === "spot") g.append(vectorControl("spot direction", ["lights", i, "direction"], -100, 100, 0.1));
    g.append(colorControl("ambient", ["lights", i, "ambient"]), colorControl("diffuse", ["lights", i, "diffuse"]),
      colorControl("specular", ["lights", i, "specular"]));
    if (L.kind !== "directional") {
      g.append(numberControl("k0 constant", ["lights", i, "attenuation", 0], 0, 10, 0.01),
        numberControl("k1 linear", ["lights", i, "attenuation", 1], 0, 10, 0.01),
        numberControl("k2 quadratic", ["lights", i, "attenuation", 2], 0, 10, 0.01));
    }
    if (L.kind === "spot") {
      g.append(numberControl("cutoff°", ["lights", i, "cutoff"], 0, 90, 0.5),
        numberControl("exponent", ["lights", i, "exponent"], 0, 128, 1));
    }
    g.append(el("button", { type: "button", onclick: () => { S.lights.splice(i, 1); dragTarget = "camera"; build(); changed(); } },
      `Remove light ${i + 1}`));
    return g;
  }
  function build() {
    const focusPath = document.activeElement && document.activeElement.closest &&
      document.activeElement.closest("[data-path]") ? [document.activeElement.closest("[data-path]").dataset.path,
        document.activeElement.type] : null;
    controls.innerHTML = "";
    const meshSel = nextId("m");
    const meshChoices = [...PRIMITIVES.map((p) => ({ value: p, label: p })),
      ...meshes.map((m) => ({ value: "file:" + m.id, label: m.name }))];
    const current = S.mesh.source === "file" ? "file:" + S.mesh.file : S.mesh.source;
    const sel = el("select", { id: meshSel }, ...meshChoices.map((c) => el("option", { value: c.value, selected: c.value === current }, c.label)));
    sel.addEventListener("change", () => {
      const v = sel.value;
      S.mesh = v.startsWith("file:") ? { source: "file", detail: null, file: v.slice(5) } : { source: v, detail: null };
      build(); changed();
    });
    const upId = nextId("u");
    const up = el("input", { type: "file", id: upId, accept: ".obj,.ply,.stl,.glb,.gltf,.off" });
    up.addEventListener("change", async () => {
      const f = up.files[0];
      if (!f) return;
      status.textContent = `uploading ${f.name}…`;
      try {
        const m = await transport.upload(f);
        meshes.push({ id: m.id, name: m.name });
        S.mesh = { source: "file", detail: null, file: m.id };
        build(); changed();
      } catch (e) { stats.errors++; alert.textContent = e.message; status.textContent = "upload refused"; }
    });
    const meshGroup = group("Mesh", el("div", { class: "lab-field", "data-path": "mesh.source" },
      el("label", { for: meshSel }, "mesh"), sel),
    el("div", { class: "lab-field" }, el("label", { for: upId }, "upload OBJ/PLY/STL/GLB"), up));
    if (S.mesh.source !== "file" && S.mesh.source !== "cube") {
      const [lo, hi, dflt] = DETAIL[S.mesh.source];
      if (S.mesh.detail === null || S.mesh.detail === undefined) S.mesh.detail = dflt;
      meshGroup.append(numberControl("detail", ["mesh", "detail"], lo, hi, 1));
    }
    const lightsBox = el("div", { class: "lab-lights" });
    S.lights.forEach((_, i) => lightsBox.append(lightGroup(i)));
    const dragId = nextId("d");
    const dragSel = el("select", { id: dragId },
      el("option", { value: "camera", selected: dragTarget === "camera" }, "camera (orbit)"),
      ...S.lights.map((_, i) => el("option", { value: String(i), selected: dragTarget === String(i) }, `light ${i + 1}`)));
    dragSel.addEventListener("change", () => { dragTarget = dragSel.value; });
    const termsId = nextId("t");
    const termsBox = el("input", { type: "checkbox", id: termsId, checked: showTerms });
    termsBox.addEventListener("change", () => { showTerms = termsBox.checked; termsRow.hidden = !showTerms; changed(); });
    const fileId = nextId("f");
    const loadInput = el("input", { type: "file", id: fileId, accept: ".json,application/json" });
    loadInput.addEventListener("change", async () => {
      const f = loadInput.files[0];
      if (!f) return;
      try { S = normalize(JSON.parse(await f.text())); build(); changed(); } catch (e) { alert.textContent = `state file: ${e.message}`; }
    });
    const sceneId = nextId("s");
    const sceneInput = el("input", { type: "file", id: sceneId, multiple: true,
      accept: ".toml,.json,.obj,.ply,.stl,.glb,.gltf,.off" });
    sceneInput.addEventListener("change", () => loadScene([...sceneInput.files]));
    controls.append(...[
      group("View",
        selectControl("shading", ["shading"], ["flat", "gouraud", "phong"]),
        selectControl("normal weighting", ["normals"], ["uniform", "area", "angle"]),
        selectControl("culling", ["cull"], ["none", "back", "front"]),
        el("div", { class: "lab-field lab-check" }, termsBox, el("label", { for: termsId }, "show the terms side by side")),
        el("div", { class: "lab-field" }, el("label", { for: dragId }, "dragging the image moves"), dragSel),
        numberControl("camera azimuth°", ["camera", "azimuth"], -180, 180, 1),
        numberControl("camera elevation°", ["camera", "elevation"], -89, 89, 1),
        numberControl("zoom (distance)", ["camera", "distance"], 0.2, 10, 0.01),
        numberControl("field of view°", ["camera", "fov"], 1, 170, 1),
        colorControl("background", ["background"])),
      meshGroup,
      group("Light model",
        colorControl("global ambient", ["light_model", "ambient"]),
        checkControl("local viewer", ["light_model", "local_viewer"]),
        checkControl("two-sided", ["light_model", "two_side"]),
        checkControl("separate specular colour", ["light_model", "separate_specular"]),
        selectControl("specular model", ["light_model", "specular_model"], ["blinn", "phong"])),
      materialGroup("Material (front)", "material"),
      el("div", { class: "lab-field lab-check" }, (() => {
        const id = nextId("b");
        const box = el("input", { type: "checkbox", id, checked: !!S.back_material });
        box.addEventListener("change", () => { S.back_material = box.checked ? clone(D.material) : null; build(); changed(); });
        return el("span", {}, box, el("label", { for: id }, " a back material (used with two-sided lighting)"));
      })()),
      S.back_material ? materialGroup("Back material", "back_material") : null,
      el("h2", {}, `Lights (${S.lights.length} of ${MAX_LIGHTS})`),
      lightsBox,
      el("button", { type: "button", disabled: S.lights.length >= MAX_LIGHTS,
        onclick: () => { S.lights.push(merge(D.light, newLight)); build(); changed(); } }, "Add a light"),
      group("State",
        el("div", { class: "lab-row" },
          el("button", { type: "button", onclick: saveState }, "Save state (JSON)"),
          el("label", { for: fileId }, "Load state"), loadInput),
        el("div", { class: "lab-row" },
          el("button", { type: "button", onclick: saveScene }, "Save scene (TOML)"),
          el("label", { for: sceneId }, "Load scene (with its mesh file)"), sceneInput))].filter((x) => x));
    if (focusPath) {
      const row = controls.querySelector(`[data-path="${focusPath[0]}"]`);
      const inp = row && [...row.querySelectorAll("input,select")].find((x) => x.type === focusPath[1]);
      if (inp) inp.focus();
    }
  }

  function saveState() {
    const blob = new Blob([JSON.stringify({ version: 1, ...S }, null, 2)], { type: "application/json" });
    const a = el("a", { href: URL.createObjectURL(blob), download: "phong-lab-state.json" });
    document.body.append(a); a.click(); a.remove();
  }

  function download(href, name) {
    const a = el("a", { href, download: name });
    document.body.append(a); a.click(); a.remove();
  }

  // The scene file (docs/LAB.md): the .toml, and an uploaded mesh under the name it references
  async function saveScene() {
    try {
      const r = await transport.request("scene", S);
      download(URL.createObjectURL(new Blob([r.text], { type: "application/toml" })), r.filename);
      if (r.mesh && transport.meshUrl) download(transport.meshUrl(r.mesh.id), r.mesh.name);
      status.textContent = r.mesh ? `saved ${r.filename} and ${r.mesh.name} (keep them side by side)` : `saved ${r.filename}`;
      showWarnings([...(r.notes || []), ...(r.mesh && !transport.meshUrl ?
        [`save the mesh file beside the scene as ${r.mesh.name} (the notebook cannot download it)`] : [])]);
    } catch (e) { stats.errors++; alert.textContent = e.message; }
  }

  async function loadScene(files) {
    const isScene = (f) => /\.(toml|json)$/i.test(f.name);
    const scenes = files.filter(isScene);
    if (scenes.length !== 1) { alert.textContent = "Load scene: choose one .toml or .json scene file (and its mesh file, if any)"; return; }
    try {
      for (const f of files.filter((f) => !isScene(f))) {
        status.textContent = `uploading ${f.name}…`;
        const m = await transport.upload(f);
        meshes.push({ id: m.id, name: m.name });
      }
      status.textContent = `loading ${scenes[0].name}…`;
      const r = await transport.loadScene(scenes[0]);
      if (r.meshes) meshes.splice(0, meshes.length, ...r.meshes);
      S = normalize(r.state); build(); changed();
      showWarnings(r.warnings);
      status.textContent = `loaded ${scenes[0].name}`;
    } catch (e) { stats.errors++; alert.textContent = e.message; status.textContent = "scene refused"; }
  }

  // ---- explain and code
  let lastCode = null, codeKind = "program";
  async function explainAt(x, y) {
    const rect = canvas.getBoundingClientRect();
    marker.hidden = false;
    marker.style.left = `${(x + 0.5) * rect.width / canvas.width}px`;
    marker.style.top = `${(y + 0.5) * rect.height / canvas.height}px`;
    explainPre.textContent = `explaining pixel ${x},${y}…`;
    try {
      const r = await transport.request("explain", S, { x, y });
      explainPre.textContent = r.table;
      explainPre.dataset.json = JSON.stringify(r);
      explainPre.dataset.pixel = `${x},${y}`;
    } catch (e) { explainPre.textContent = e.message; stats.errors++; }
  }
  async function showCode(kind) {
    codeKind = kind;
    try {
      lastCode = await transport.request("code", S);
      codeBox.value = lastCode[kind];
      codeBox.dataset.kind = kind;
      codeNote.textContent = kind === "program" ? (lastCode.exact.exact
        ? "`phong run` of this program gives the image above bit for bit."
        : "Not bit for bit: " + lastCode.exact.reasons.join("; ")) : "The same objects the lab renders.";
    } catch (e) { codeNote.textContent = e.message; }
  }
  function downloadCode() {
    if (!lastCode) { showCode(codeKind).then(downloadCode); return; }
    const blob = new Blob([lastCode[codeKind]], { type: "text/x-python" });
    const a = el("a", { href: URL.createObjectURL(blob), download: codeKind === "program" ? "lab_program.py" : "lab_snippet.py" });
    document.body.append(a); a.click(); a.remove();
  }

  // ---- orbit, zoom, drag a light; mouse, touch and keyboard
  const pointers = new Map();
  let down = null, pinch = null;
  const pixelOf = (ev) => {
    const rect = canvas.getBoundingClientRect();
    return [Math.min(canvas.width - 1, Math.max(0, Math.floor((ev.clientX - rect.left) * canvas.width / rect.width))),
      Math.min(canvas.height - 1, Math.max(0, Math.floor((ev.clientY - rect.top) * canvas.height / rect.height)))];
  };
  function rotate(dx, dy) {
    if (dragTarget === "camera") {
      S.camera.azimuth = ((S.camera.azimuth - dx * 0.5 + 540) % 360) - 180;
      S.camera.elevation = Math.max(-89, Math.min(89, S.camera.elevation + dy * 0.5));
    } else {
      const L = S.lights[Number(dragTarget)];
      if (!L) return;
      const [az, elv, r] = sph(L.position);
      L.position = fromSph(az + dx * 0.5, Math.max(-89, Math.min(89, elv - dy * 0.5)), r);
    }
    syncControls(); changed();
  }
  function zoom(f) {
    S.camera.distance = Math.max(0.2, Math.min(10, S.camera.distance * f));
    syncControls(); changed();
  }
  let syncTimer = null;
  function syncControls() { clearTimeout(syncTimer); syncTimer = setTimeout(build, 150); }
  canvas.addEventListener("pointerdown", (ev) => {
    canvas.setPointerCapture(ev.pointerId);
    pointers.set(ev.pointerId, [ev.clientX, ev.clientY]);
    if (pointers.size === 1) down = { x: ev.clientX, y: ev.clientY, moved: 0, px: pixelOf(ev) };
    else { down = null; const [a, b] = [...pointers.values()]; pinch = Math.hypot(a[0] - b[0], a[1] - b[1]); }
  });
  canvas.addEventListener("pointermove", (ev) => {
    if (!pointers.has(ev.pointerId)) return;
    const prev = pointers.get(ev.pointerId);
    pointers.set(ev.pointerId, [ev.clientX, ev.clientY]);
    if (pointers.size === 2 && pinch) {
      const [a, b] = [...pointers.values()];
      const d = Math.hypot(a[0] - b[0], a[1] - b[1]);
      if (d > 0) zoom(pinch / d);
      pinch = d;
    } else if (down) {
      const dx = ev.clientX - prev[0], dy = ev.clientY - prev[1];
      down.moved += Math.abs(dx) + Math.abs(dy);
      if (down.moved > 3) rotate(dx, dy);
    }
  });
  const up = (ev) => {
    if (down && down.moved <= 3 && pointers.size === 1) explainAt(...down.px);
    pointers.delete(ev.pointerId);
    if (pointers.size < 2) pinch = null;
    down = null;
  };
  canvas.addEventListener("pointerup", up);
  canvas.addEventListener("pointercancel", (ev) => { pointers.delete(ev.pointerId); down = null; pinch = null; });
  canvas.addEventListener("wheel", (ev) => { ev.preventDefault(); zoom(Math.exp(ev.deltaY * 0.001)); }, { passive: false });
  canvas.addEventListener("keydown", (ev) => {
    const k = ev.key;
    if (k === "ArrowLeft") rotate(-10, 0); else if (k === "ArrowRight") rotate(10, 0);
    else if (k === "ArrowUp") rotate(0, -10); else if (k === "ArrowDown") rotate(0, 10);
    else if (k === "+" || k === "=") zoom(1 / 1.1); else if (k === "-") zoom(1.1);
    else if (k === "Enter") explainAt(canvas.width >> 1, canvas.height >> 1);
    else return;
    ev.preventDefault();
  });

  build();
  const api = {
    getState: () => clone(S),
    setState: (st) => { S = normalize(st); build(); changed(); },
    stats, explainAt, showCode,
    imageData: () => Array.from(ctx2d.getImageData(0, 0, canvas.width, canvas.height).data),
    idle: () => !scheduled && !dirty && done === seq,
  };
  root.phongLab = api;
  if (options.url) window.phongLab = api;
  return api;
}

// anywidget entry point: the widget is the same lab over the widget's comm
export default {
  render({ model, el: root }) {
    const init = { state: model.get("state"), meshes: model.get("meshes") || [], defaults: model.get("defaults") };
    createLab(root, widgetTransport(model), init, { url: false });
  },
};
