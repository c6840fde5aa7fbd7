// Wallbuilder operator console: a small single-page app over the public /v1 API only.
// The API key lives in sessionStorage (this browser tab's session), never in a cookie.

const KEY = "wallbuilder.apiKey";
const TERMINAL = new Set(["succeeded", "failed", "cancelled"]);
const view = document.getElementById("view");
let cleanups = []; // stream readers and viewers of the current page

// ---------------------------------------------------------------------------- API

class ApiError extends Error {
  constructor(status, body) {
    const e = (body && body.error) || {};
    super(e.message || `HTTP ${status}`);
    this.status = status;
    this.code = e.code || `http_${status}`;
    this.path = e.path || null;
  }
}

function apiKey() { return sessionStorage.getItem(KEY); }

async function api(path, { method = "GET", body, form, raw = false, signal } = {}) {
  const headers = { Authorization: `Bearer ${apiKey() || ""}` };
  let payload;
  if (form) payload = form;
  else if (body !== undefined) { headers["Content-Type"] = "application/json"; payload = JSON.stringify(body); }
  const res = await fetch(path, { method, headers, body: payload, signal });
  if (res.status === 401 && !path.endsWith("/v1/health")) {
    sessionStorage.removeItem(KEY);
  }
  if (!res.ok) {
    let data = null;
    try { data = await res.json(); } catch { /* not JSON */ }
    throw new ApiError(res.status, data);
  }
  if (raw) return res;
  if (res.status === 204) return null;
  return res.json();
}

// Server-sent events over fetch (EventSource cannot send the Authorization header).
function streamEvents(path, onEvent) {
  const ctrl = new AbortController();
  (async () => {
    try {
      const res = await api(path, { raw: true, signal: ctrl.signal });
      const reader = res.body.getReader();
      const dec = new TextDecoder();
      let buf = "";
      for (;;) {
        const { value, done } = await reader.read();
        if (done) break;
        buf += dec.decode(value, { stream: true });
        let i;
        while ((i = buf.indexOf("\n\n")) >= 0) {
          const block = buf.slice(0, i); buf = buf.slice(i + 2);
          let event = "message", data = "";
          for (const line of block.split("\n")) {
            if (line.startsWith("event:")) event = line.slice(6).trim();
            else if (line.startsWith("data:")) data += line.slice(5).trim();
          }
          if (data) { try { onEvent(event, JSON.parse(data)); } catch { /* ignore a bad frame */ } }
        }
      }
    } catch (err) {
      if (err.name !== "AbortError") onEvent("error", { message: err.message });
    }
  })();
  return () => ctrl.abort();
}

// ---------------------------------------------------------------------------- helpers

function h(tag, attrs = {}, ...children) {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (v === undefined || v === null || v === false) continue;
    if (k.startsWith("on")) el.addEventListener(k.slice(2), v);
    else if (k === "class") el.className = v;
    else if (k === "html") el.innerHTML = v;
    else el.setAttribute(k, v === true ? "" : v);
  }
  for (const c of children.flat()) if (c !== null && c !== undefined && c !== false) el.append(c instanceof Node ? c : String(c));
  return el;
}

const SVGNS = "http://www.w3.org/2000/svg";
function s(tag, attrs = {}, ...children) {
  const el = document.createElementNS(SVGNS, tag);
  for (const [k, v] of Object.entries(attrs)) if (v !== undefined && v !== null) el.setAttribute(k, v);
  for (const c of children.flat()) if (c) el.append(c instanceof Node ? c : document.createTextNode(String(c)));
  return el;
}

function toast(msg, bad = false) {
  const t = h("div", { class: bad ? "err" : "" }, msg);
  document.getElementById("toast").append(t);
  setTimeout(() => t.remove(), 5000);
}

function fmt(v, digits = 3) {
  if (v === null || v === undefined) return "–";
  if (typeof v === "number") return Math.abs(v) >= 1000 ? v.toLocaleString("en", { maximumFractionDigits: 0 }) : v.toLocaleString("en", { maximumFractionDigits: digits });
  return String(v);
}

function when(iso) { return iso ? new Date(iso).toLocaleString() : "–"; }

function setPage(title, ...nodes) {
  for (const c of cleanups) { try { c(); } catch { /* already closed */ } }
  cleanups = [];
  view.replaceChildren(h("h1", {}, title), ...nodes);
  document.title = `${title} · Wallbuilder`;
  view.focus({ preventScroll: true });
}

function errorBox(err) {
  return h("p", { class: "err", role: "alert" }, `${err.message}${err.path ? ` (at ${err.path})` : ""}${err.code ? ` [${err.code}]` : ""}`);
}

// ---------------------------------------------------------------------------- sign in

function renderLogin(message) {
  const input = h("input", { id: "key", type: "password", autocomplete: "off", required: true, size: 48, "aria-describedby": "key-help" });
  const status = h("div", { "aria-live": "assertive" }, message ? h("p", { class: "err", role: "alert" }, message) : null);
  const form = h("form", {
    class: "card", onsubmit: async (ev) => {
      ev.preventDefault();
      sessionStorage.setItem(KEY, input.value.trim());
      try {
        await api("/v1/plans?limit=1");
        go("#/plans");
      } catch (err) {
        sessionStorage.removeItem(KEY);
        status.replaceChildren(h("p", { class: "err", role: "alert" },
          err.status === 401 ? "That API key was refused: check it and try again." : `Sign-in failed: ${err.message}`));
      }
    },
  },
    h("label", { for: "key" }, "API key", input),
    h("p", { id: "key-help", class: "muted" }, "The key is kept in this browser tab only. `make run` prints a development key; `wallbuilder keys create --tenant NAME` makes others."),
    h("button", { class: "primary", type: "submit" }, "Sign in"),
    status);
  setPage("Sign in", form);
  input.focus();
}

// ---------------------------------------------------------------------------- plans

// The plan document as indented JSON, each line tagged with its JSON path, the bad one marked.
function docPreview(doc, badPath, message) {
  const lines = [];
  const walk = (v, path, indent, key, last) => {
    const pad = "  ".repeat(indent);
    const label = key === null ? "" : `${JSON.stringify(key)}: `;
    const comma = last ? "" : ",";
    if (v && typeof v === "object") {
      const isArr = Array.isArray(v);
      const entries = isArr ? v.map((x, i) => [i, x]) : Object.entries(v);
      if (!entries.length) { lines.push([path, `${pad}${label}${isArr ? "[]" : "{}"}${comma}`]); return; }
      lines.push([path, `${pad}${label}${isArr ? "[" : "{"}`]);
      entries.forEach(([k, x], i) => {
        const p = isArr ? `${path}[${k}]` : (path ? `${path}.${k}` : k);
        walk(x, p, indent + 1, isArr ? null : k, i === entries.length - 1);
      });
      lines.push([path + "#end", `${pad}${isArr ? "]" : "}"}${comma}`]);
    } else {
      lines.push([path, `${pad}${label}${JSON.stringify(v)}${comma}`]);
    }
  };
  walk(doc, "", 0, null, true);
  // The deepest line whose path is the error's path or a prefix of it gets the note.
  let target = -1, best = -1;
  if (badPath) lines.forEach(([p], i) => {
    if ((badPath === p || badPath.startsWith(p + ".") || badPath.startsWith(p + "[")) && p.length > best) { best = p.length; target = i; }
  });
  const pre = h("pre", { class: "doc", "aria-label": "uploaded plan" });
  lines.forEach(([p, text], i) => {
    const line = h("span", { class: i === target ? "bad" : "", "data-path": p }, text + "\n");
    pre.append(line);
    if (i === target) pre.append(h("span", { class: "note", role: "alert", "data-error-path": badPath }, `  ↑ ${badPath}: ${message}`));
  });
  return pre;
}

async function uploadFile(file, out, onStored) {
  out.replaceChildren(h("p", { class: "muted" }, `Uploading ${file.name}…`));
  const form = new FormData();
  form.append("file", file, file.name);
  try {
    const plan = await api("/v1/plans", { method: "POST", form });
    toast(`Plan ${plan.name} stored`);
    await onStored(plan);
    out.replaceChildren(h("p", { class: "ok", role: "status" }, `Stored plan “${plan.name}” (${plan.id}).`),
      ...(plan.warnings || []).map((w) => h("p", { class: "err" }, `import warning: ${w}`)));
  } catch (err) {
    const nodes = [errorBox(err)];
    if (file.name.toLowerCase().endsWith(".json") && err.path) {
      try { nodes.push(docPreview(JSON.parse(await file.text()), err.path, err.message)); } catch { /* not JSON: the message says so */ }
    }
    out.replaceChildren(...nodes);
  }
}

function jobForm() {
  const plan = h("select", { id: "job-plan", required: true });
  const kind = h("select", { id: "job-kind" }, h("option", { value: "plan" }, "plan"), h("option", { value: "simulate" }, "simulate"));
  const drive = h("select", { id: "job-drive" }, h("option", { value: "keb" }, "keb (vector control: holds speed)"), h("option", { value: "ls600" }, "ls600 (V/f: slips under load)"));
  const profile = h("select", { id: "job-profile" }, h("option", { value: "scurve" }, "S-curve"), h("option", { value: "trapezoid" }, "trapezoid"));
  const speed = h("input", { id: "job-speed", type: "number", min: "0.1", max: "1", step: "0.1", value: "1.0" });
  const limit = h("input", { id: "job-max-bricks", type: "number", min: "1", step: "1", placeholder: "all" });
  const renders = h("input", { id: "job-renders", type: "checkbox" });
  const start = h("button", { class: "primary", type: "submit", disabled: true }, "Start");
  const out = h("div", { "aria-live": "polite" });
  const form = h("form", {
    class: "card", "aria-label": "start a job", onsubmit: async (ev) => {
      ev.preventDefault();
      // the simulation's options (sim.run.SimOptions): the profile type and speed scale of the joint transfers
      const options = kind.value === "simulate"
        ? { drive: drive.value, trace: true, params: { transfer_profile: profile.value, transfer_speed: Number(speed.value) } } : {};
      if (kind.value === "simulate" && limit.value) options.max_bricks = Number(limit.value);
      if (kind.value === "simulate" && renders.checked) options.render_every = 1;  // up to 12 frames over the build
      try {
        const job = await api("/v1/jobs", { method: "POST", body: { plan_id: plan.value, kind: kind.value, options } });
        location.hash = `#/jobs/${job.id}`;
      } catch (err) { out.replaceChildren(errorBox(err)); }
    },
  },
    h("h2", {}, "Start a job"),
    h("label", { for: "job-plan" }, "Plan", plan), h("label", { for: "job-kind" }, "Kind", kind),
    h("label", { for: "job-drive" }, "Drive preset", drive), h("label", { for: "job-profile" }, "Profile type", profile),
    h("label", { for: "job-speed" }, "Speed scale (of the joint limits)", speed),
    h("label", { for: "job-max-bricks" }, "Bricks to simulate", limit),
    h("label", { for: "job-renders" }, renders, " Render frames of the build (needs an OpenGL backend on the server)"), start, out);
  // Keeps the user's other choices; selects ``selected`` (a new upload) or keeps the current plan.
  form.setPlans = (plans, selected) => {
    const keep = selected || plan.value;
    plan.replaceChildren(...plans.map((p) => h("option", { value: p.id }, `${p.name} (${p.id.slice(0, 8)})`)));
    if (plans.some((p) => p.id === keep)) plan.value = keep;
    start.disabled = !plans.length;
  };
  return form;
}

function plansTable(plans, refresh) {
  if (!plans.length) return h("p", { class: "muted" }, "No plans yet.");
  return h("table", { "aria-label": "plans" },
    h("thead", {}, h("tr", {}, h("th", {}, "Name"), h("th", {}, "Format"), h("th", {}, "Summary"), h("th", {}, "Stored"), h("th", {}, ""))),
    h("tbody", {}, plans.map((p) => h("tr", { "data-plan": p.id },
      h("td", {}, p.name), h("td", {}, p.source_format),
      h("td", {}, Object.entries(p.summary || {}).filter(([, v]) => typeof v !== "object").map(([k, v]) => `${k}: ${fmt(v)}`).join(", ")),
      h("td", {}, when(p.created_at)),
      h("td", {}, h("button", {
        type: "button", "aria-label": `delete plan ${p.name}`, onclick: async () => {
          try { await api(`/v1/plans/${p.id}`, { method: "DELETE" }); await refresh(); } catch (err) { toast(err.message, true); }
        },
      }, "Delete"))))));
}

async function renderPlans() {
  const out = h("div", { "aria-live": "polite" });
  const form = jobForm();
  const listBox = h("div", {});
  const refresh = async (selected) => {
    try {
      const plans = (await api("/v1/plans?limit=100")).items;
      form.setPlans(plans, selected);
      listBox.replaceChildren(plansTable(plans, refresh));
    } catch (err) { listBox.replaceChildren(errorBox(err)); }
  };
  const onStored = (plan) => refresh(plan.id);
  const input = h("input", { id: "plan-file", type: "file", accept: ".json,.dxf,.ifc", onchange: () => input.files[0] && uploadFile(input.files[0], out, onStored) });
  const drop = h("div", { class: "drop", id: "drop" },
    h("p", {}, "Drop a plan file here (JSON, DXF or IFC), or "),
    h("label", { for: "plan-file" }, "choose a file", input));
  drop.addEventListener("dragover", (e) => { e.preventDefault(); drop.classList.add("over"); });
  drop.addEventListener("dragleave", () => drop.classList.remove("over"));
  drop.addEventListener("drop", (e) => { e.preventDefault(); drop.classList.remove("over"); if (e.dataTransfer.files[0]) uploadFile(e.dataTransfer.files[0], out, onStored); });
  await refresh();
  setPage("Plans", h("section", { class: "card" }, h("h2", {}, "Upload a plan"), drop, out),
    form, h("section", { class: "card" }, h("h2", {}, "Stored plans"), listBox));
}

// ---------------------------------------------------------------------------- jobs

function stateCell(job) { return h("span", { class: `state ${job.state}`, "data-state": job.state }, job.state); }

function cancelButton(job, after) {
  return TERMINAL.has(job.state) ? null : h("button", {
    type: "button", "aria-label": `cancel job ${job.id}`, onclick: async () => {
      try { after(await api(`/v1/jobs/${job.id}/cancel`, { method: "POST" })); } catch (err) { toast(err.message, true); }
    },
  }, "Cancel");
}

function jobRow(job) {
  const row = h("tr", { "data-job": job.id });
  const fill = (j) => row.replaceChildren(
    h("td", {}, h("a", { href: `#/jobs/${j.id}` }, j.id.slice(0, 8))), h("td", {}, j.kind), h("td", {}, stateCell(j)),
    h("td", {}, j.stage || ""), h("td", {}, h("progress", { max: "1", value: String(j.progress), "aria-label": `progress of job ${j.id}` }), ` ${Math.round(j.progress * 100)}%`),
    h("td", {}, when(j.created_at)), h("td", {}, cancelButton(j, fill) || ""));
  fill(job);
  row.update = fill;
  return row;
}

async function renderJobs() {
  let page;
  try { page = await api("/v1/jobs?limit=100"); } catch (err) { setPage("Jobs", errorBox(err)); return; }
  const rows = page.items.map(jobRow);
  setPage("Jobs", h("section", { class: "card" }, page.items.length ? h("table", { "aria-label": "jobs" },
    h("thead", {}, h("tr", {}, ["Job", "Kind", "State", "Stage", "Progress", "Created", ""].map((t) => h("th", {}, t)))),
    h("tbody", {}, rows)) : h("p", { class: "muted" }, "No jobs yet: start one from the plans page.")));
  page.items.filter((j) => !TERMINAL.has(j.state)).slice(0, 8).forEach((j, i) => {
    const row = rows[page.items.indexOf(j)];
    cleanups.push(streamEvents(`/v1/jobs/${j.id}/events`, (ev, data) => { if (ev === "job") row.update(data); }));
  });
}

// ---------------------------------------------------------------------------- job page pieces

function unitsScale(doc) { return doc.units === "mm" ? 1e-3 : 1.0; }

// Walls, boundary and reflectors of the stored plan document, in metres.
function planGeometry(doc) {
  const k = unitsScale(doc);
  const walls = (doc.walls || []).map((w) => ({
    id: w.id, start: w.start.map((v) => v * k), end: w.end.map((v) => v * k),
    thickness: (w.thickness ?? doc.defaults?.thickness ?? 100) * k, height: w.height * k, base_z: (w.base_z || 0) * k,
  }));
  const site = doc.site || {};
  return {
    walls,
    boundary: (site.boundary || []).map((p) => p.map((v) => v * k)),
    reflectors: (site.reflectors || []).map((p) => p.map((v) => v * k)),
    obstacles: (site.obstacles || []).map((o) => ({ id: o.id, polygon: o.polygon.map((p) => p.map((v) => v * k)) })),
  };
}

function sitePlan(geo, out) {
  const pts = [...geo.walls.flatMap((w) => [w.start, w.end]), ...geo.boundary, ...geo.reflectors.map((r) => r.slice(0, 2)),
    ...(out.stations || []).map((st) => [st.x, st.y]), ...(out.pallets || []).map((p) => [p.x, p.y])];
  if (!pts.length) return h("p", { class: "muted" }, "No geometry.");
  const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
  const x0 = Math.min(...xs) - 1, x1 = Math.max(...xs) + 1, y0 = Math.min(...ys) - 1, y1 = Math.max(...ys) + 1;
  const home = [x0, -y1, x1 - x0, y1 - y0];
  let vb = [...home];
  // y is flipped once: SVG y = -site y.
  const svg = s("svg", { class: "svgbox", viewBox: vb.join(" "), role: "img", "aria-label": "site plan: walls, pallets, stations, routes and reflectors", preserveAspectRatio: "xMidYMid meet" });
  if (geo.boundary.length) svg.append(s("polygon", { points: geo.boundary.map((p) => `${p[0]},${-p[1]}`).join(" "), fill: "none", stroke: "#9aa6b8", "stroke-width": 0.05, "stroke-dasharray": "0.3 0.2" }));
  for (const o of geo.obstacles) svg.append(s("polygon", { points: o.polygon.map((p) => `${p[0]},${-p[1]}`).join(" "), fill: "#c9ced8", stroke: "#6d7789", "stroke-width": 0.03 }, s("title", {}, `obstacle ${o.id}`)));
  for (const st of out.stations || []) if (st.reach) svg.append(s("circle", { cx: st.x, cy: -st.y, r: st.reach, fill: "#2a9d4b", "fill-opacity": 0.06, stroke: "#2a9d4b", "stroke-opacity": 0.3, "stroke-width": 0.02 }));
  for (const w of geo.walls) svg.append(s("line", { x1: w.start[0], y1: -w.start[1], x2: w.end[0], y2: -w.end[1], stroke: "#8a3b1c", "stroke-width": w.thickness, "stroke-linecap": "square" }, s("title", {}, `wall ${w.id}`)));
  for (const r of out.routes || []) {
    const segs = r.segments || [];
    if (segs.length) svg.append(s("polyline", { points: [segs[0].start, ...segs.map((g) => g.end)].map((p) => `${p[0]},${-p[1]}`).join(" "), fill: "none", stroke: "#1f6fd1", "stroke-width": 0.05, "stroke-dasharray": "0.25 0.12", "data-route": `${r.from}-${r.to}` }, s("title", {}, `route ${r.from} → ${r.to}: ${fmt(r.length)} m`)));
  }
  for (const p of out.pallets || []) {
    const L = p.length || 1.2, W = p.width || 0.8;
    svg.append(s("rect", { x: p.x - L / 2, y: -p.y - W / 2, width: L, height: W, fill: "#e0b060", stroke: "#7a5a10", "stroke-width": 0.03, transform: `rotate(${-(p.yaw || 0) * 180 / Math.PI} ${p.x} ${-p.y})`, "data-pallet": p.id }, s("title", {}, `pallet ${p.id} (${p.brick}): ${(p.bricks || []).length} bricks`)));
  }
  for (const st of out.stations || []) {
    const yaw = st.yaw || 0;
    svg.append(s("g", { "data-station": st.id },
      s("circle", { cx: st.x, cy: -st.y, r: 0.18, fill: "#2a9d4b" }, s("title", {}, `station ${st.id}: ${(st.bricks || []).length} bricks`)),
      s("line", { x1: st.x, y1: -st.y, x2: st.x + 0.45 * Math.cos(yaw), y2: -st.y - 0.45 * Math.sin(yaw), stroke: "#2a9d4b", "stroke-width": 0.06 }),
      s("text", { x: st.x + 0.22, y: -st.y - 0.22, "font-size": 0.35 }, st.id)));
  }
  geo.reflectors.forEach((r, i) => svg.append(s("path", { d: `M${r[0]},${-r[1] - 0.25} l0.22,0.4 h-0.44 z`, fill: "#c0392b" }, s("title", {}, `reflector ${i + 1}`))));

  const apply = () => svg.setAttribute("viewBox", vb.join(" "));
  const zoom = (f, cx = vb[0] + vb[2] / 2, cy = vb[1] + vb[3] / 2) => {
    vb = [cx - (cx - vb[0]) * f, cy - (cy - vb[1]) * f, vb[2] * f, vb[3] * f]; apply();
  };
  svg.addEventListener("wheel", (e) => {
    e.preventDefault();
    const r = svg.getBoundingClientRect();
    zoom(e.deltaY > 0 ? 1.15 : 1 / 1.15, vb[0] + (e.clientX - r.left) / r.width * vb[2], vb[1] + (e.clientY - r.top) / r.height * vb[3]);
  }, { passive: false });
  let drag = null;
  svg.addEventListener("pointerdown", (e) => { drag = [e.clientX, e.clientY, vb[0], vb[1]]; svg.setPointerCapture(e.pointerId); });
  svg.addEventListener("pointermove", (e) => {
    if (!drag) return;
    const r = svg.getBoundingClientRect();
    vb[0] = drag[2] - (e.clientX - drag[0]) / r.width * vb[2]; vb[1] = drag[3] - (e.clientY - drag[1]) / r.height * vb[3]; apply();
  });
  svg.addEventListener("pointerup", () => { drag = null; });
  const pan = (dx, dy) => { vb[0] += dx * vb[2]; vb[1] += dy * vb[3]; apply(); };
  const tools = h("div", { class: "tools", role: "toolbar", "aria-label": "site plan zoom and pan" },
    h("button", { type: "button", onclick: () => zoom(1 / 1.4), "aria-label": "zoom in" }, "+"),
    h("button", { type: "button", onclick: () => zoom(1.4), "aria-label": "zoom out" }, "−"),
    h("button", { type: "button", onclick: () => pan(-0.2, 0), "aria-label": "pan left" }, "←"),
    h("button", { type: "button", onclick: () => pan(0.2, 0), "aria-label": "pan right" }, "→"),
    h("button", { type: "button", onclick: () => pan(0, -0.2), "aria-label": "pan up" }, "↑"),
    h("button", { type: "button", onclick: () => pan(0, 0.2), "aria-label": "pan down" }, "↓"),
    h("button", { type: "button", onclick: () => { vb = [...home]; apply(); } }, "Reset view"),
    h("span", { class: "muted" }, `${geo.walls.length} walls, ${(out.pallets || []).length} pallets, ${(out.stations || []).length} stations, ${(out.routes || []).length} routes`));
  return h("div", {}, tools, svg);
}

function seqColour(seq, n) { return `hsl(${250 - 210 * (seq / Math.max(n, 1))}, 62%, ${38 + 18 * (seq / Math.max(n, 1))}%)`; }

function elevations(geo, out) {
  const bricks = out.bricks || [];
  const maxSeq = bricks.reduce((m, b) => Math.max(m, b.seq ?? 0), 0);
  const wallSel = h("select", { id: "elev-wall" }, geo.walls.map((w) => h("option", { value: w.id }, `wall ${w.id}`)));
  const slider = h("input", { id: "elev-seq", type: "range", min: "0", max: String(maxSeq), value: String(maxSeq), step: "1" });
  const label = h("output", { for: "elev-seq" });
  const box = h("div", {});
  const draw = () => {
    const w = geo.walls.find((x) => x.id === wallSel.value);
    if (!w) { box.replaceChildren(h("p", { class: "muted" }, "No walls.")); return; }
    const upto = Number(slider.value);
    const L = Math.hypot(w.end[0] - w.start[0], w.end[1] - w.start[1]) || 1;
    const ux = (w.end[0] - w.start[0]) / L, uy = (w.end[1] - w.start[1]) / L;
    const mine = bricks.filter((b) => b.wall === w.id);
    const ch = mine.length ? Math.max(0.05, ...mine.map((b) => b.height || 0)) : 0.075;
    const top = Math.max(w.height, ...mine.map((b) => b.z - w.base_z + 0.05));
    const svg = s("svg", { class: "svgbox", style: "height:auto;cursor:default", viewBox: `-0.3 ${-top - 0.2} ${L + 0.6} ${top + 0.4}`, role: "img", "aria-label": `elevation of wall ${w.id} up to build step ${upto}` });
    let shown = 0;
    for (const b of mine) {
      if ((b.seq ?? 0) > upto) continue;
      shown++;
      const along = (b.x - w.start[0]) * ux + (b.y - w.start[1]) * uy;
      const endOn = Math.abs(Math.cos((b.yaw || 0) - Math.atan2(uy, ux))) < 0.5;
      const bl = endOn ? (b.width || w.thickness) : b.length;
      const bh = b.height || 0.065;
      svg.append(s("rect", { x: along - bl / 2 + 0.002, y: -(b.z - w.base_z) - bh / 2, width: Math.max(bl - 0.004, 0.002), height: bh, fill: seqColour(b.seq ?? 0, maxSeq), "data-seq": b.seq }, s("title", {}, `${b.id} (${b.kind}) step ${b.seq}`)));
    }
    for (const li of out.lintels || []) {
      if (li.wall !== w.id || (li.seq ?? 0) > upto) continue;
      const along = (li.x - w.start[0]) * ux + (li.y - w.start[1]) * uy;
      const lh = li.height || 0.065;
      svg.append(s("rect", { x: along - li.length / 2, y: -(li.z - w.base_z) - lh / 2, width: li.length, height: lh, fill: "#555" }, s("title", {}, `lintel ${li.id}`)));
    }
    label.textContent = ` build step ${upto} of ${maxSeq}: ${shown} of ${mine.length} bricks of this wall shown`;
    box.replaceChildren(svg);
  };
  wallSel.addEventListener("change", draw);
  slider.addEventListener("input", draw);
  draw();
  return h("div", {}, h("div", { class: "tools" }, h("label", { for: "elev-wall" }, "Wall", wallSel),
    h("label", { for: "elev-seq" }, "Build order", slider), label), box);
}

const KPIS = [
  ["bricks_planned", "Bricks planned", ""], ["bricks_placed", "Bricks placed", ""],
  ["placement_error_mm.max", "Placement error max", "mm"], ["placement_error_mm.p95", "Placement error p95", "mm"],
  ["placement_error_mm.mean", "Placement error mean", "mm"], ["arm_positioning_error_mm.max", "Arm positioning error max", "mm"],
  ["path_error_mm.max", "Path error max", "mm"], ["cycle_time_s.mean", "Cycle time mean", "s"], ["cycle_time_s.p95", "Cycle time p95", "s"],
  ["bricks_per_hour", "Bricks per hour", "1/h"], ["sim_time_s", "Simulated time", "s"], ["wall_time_s", "Wall-clock time", "s"],
  ["realtime_factor", "Real-time factor", ""],
];

function dig(obj, path) { return path.split(".").reduce((o, k) => (o == null ? undefined : o[k]), obj); }

function kpiTable(result) {
  const out = result.plan || {}, sim = result.simulation;
  const q = out.quantities || {};
  const totalBricks = Object.values(q.bricks || {}).reduce((a, b) => a + (b.total || 0), 0);
  const rows = [
    ["plan.bricks", "Bricks in the layout", totalBricks, ""], ["plan.lintels", "Lintels", (out.lintels || []).length, ""],
    ["plan.mortar_m3", "Mortar", q.mortar_m3, "m³"], ["plan.mass_kg", "Mass of masonry", q.mass_kg, "kg"],
    ["plan.stations", "Stations", out.stations ? out.stations.length : null, ""], ["plan.pallets", "Pallets", out.pallets ? out.pallets.length : null, ""],
    ["plan.route_length_m", "Route length", out.routes ? out.routes.reduce((a, r) => a + (r.length || 0), 0) : null, "m"],
  ];
  if (sim) {
    for (const [k, label, unit] of KPIS) rows.push([`simulation.${k}`, label, dig(sim, k), unit]);
    rows.push(["simulation.faults", "Faults", (sim.faults || []).length, ""]);
  }
  return h("table", { "aria-label": "key figures", class: "kpi" }, h("tbody", {}, rows.map(([key, label, value, unit]) =>
    h("tr", {}, h("th", { scope: "row" }, label + (unit ? ` [${unit}]` : "")), h("td", { class: "num", "data-kpi": key, "data-value": value ?? "" }, fmt(value))))));
}

function programListing(program) {
  if (!program || !program.length) return h("p", { class: "muted" }, "This job's output has no application program.");
  const byStation = new Map();
  for (const task of program) {
    const k = task.station || "–";
    if (!byStation.has(k)) byStation.set(k, []);
    byStation.get(k).push(task);
  }
  const skip = new Set(["station", "task"]);
  const param = (k, v) => {
    if (v && typeof v === "object" && !Array.isArray(v) && "value" in v) {
      const val = Array.isArray(v.value) ? `[${v.value.map((x) => fmt(x)).join(", ")}]` : fmt(v.value);
      return `${k}=${val}${v.unit ? " " + v.unit : ""}${v.rule ? ` (rule ${v.rule})` : ""}`;
    }
    if (v && typeof v === "object" && !Array.isArray(v)) return Object.entries(v).map(([k2, v2]) => param(k2, v2)).join("  ");
    if (Array.isArray(v)) return `${k}=[${v.map((x) => (typeof x === "number" ? fmt(x) : JSON.stringify(x))).join(", ")}]`;
    return `${k}=${fmt(v)}`;
  };
  const describe = (t) => Object.entries(t).filter(([k]) => !skip.has(k)).map(([k, v]) => param(k, v)).join("  ");
  const box = h("div", { class: "program", tabindex: "0", "aria-label": "application program" });
  for (const [st, tasks] of byStation) {
    box.append(h("h3", {}, `Station ${st} (${tasks.length} tasks)`));
    const ol = h("ol", {});
    for (const t of tasks.slice(0, 400)) ol.append(h("li", { "data-task": t.task }, h("strong", {}, t.task), "  ", describe(t)));
    if (tasks.length > 400) ol.append(h("li", { class: "muted" }, `… ${tasks.length - 400} more tasks`));
    box.append(ol);
  }
  return box;
}

// The job's PNG artifacts as figures: the plots, or (``renders``) the rendered frames of the
// build, captioned with the brick each follows (result.renders.frames).
async function artifactImages(job, artifacts, renders = null) {
  const isRender = (a) => /^render_\d+\.png$/.test(a.name);
  const pngs = artifacts.filter((a) => a.media_type === "image/png" && (renders ? isRender(a) : !isRender(a)));
  if (!pngs.length) {
    if (!renders) return h("p", { class: "muted" }, "No plots for this job.");
    return h("p", { class: "muted" }, renders.reason ? `No renders: ${renders.reason}` : "No renders for this job.");
  }
  const captions = new Map(((renders && renders.frames) || []).map((f) => [f.name, f.brick ? `after brick ${f.brick}` : f.name]));
  const box = h("div", { class: "grid2" });
  for (const a of pngs) {
    try {
      const res = await api(`/v1/jobs/${job.id}/artifacts/${encodeURIComponent(a.name)}`, { raw: true });
      const url = URL.createObjectURL(await res.blob());
      cleanups.push(() => URL.revokeObjectURL(url));
      const caption = captions.get(a.name) || a.name;
      box.append(h("figure", {}, h("img", { class: "plot", src: url, alt: `${renders ? "render" : "plot"} ${a.name}` }),
        h("figcaption", { class: "muted" }, caption)));
    } catch (err) { box.append(errorBox(err)); }
  }
  return box;
}

// What the 3D replay shows: the layout's bricks with their placement times from the
// simulation trace when there is one; otherwise the build order as steps (1 step = 1 brick).
async function replayData(job, result, artifacts) {
  const out = result.plan || {};
  const art = artifacts.find((a) => a.name === "trace.json");
  let trace = null;
  if (art) {
    try { trace = await (await api(`/v1/jobs/${job.id}/artifacts/trace.json`, { raw: true })).json(); } catch { trace = null; }
  }
  const bricks = (out.bricks || []).map((b) => ({ ...b, t: b.seq ?? 0 }));
  const replay = { bricks, walls: [], t: [], platform: [], tool: [], timed: false };
  if (trace && Array.isArray(trace.frames)) {
    // wallbuilder/trace@1: frames [t, x, y, yaw, joints..., brick_in_hand], placed [{id, t, pose}]
    const col = Object.fromEntries((trace.columns || []).map((c, i) => [c, i]));
    const placed = new Map((trace.placed || []).map((p) => [p.id, p]));
    for (const b of bricks) {
      const p = placed.get(b.id);
      b.t = p ? p.t : Infinity; // never placed: never shown
      if (p && p.pose) { [b.x, b.y, b.z] = p.pose; b.yaw = p.pose[3] ?? b.yaw; }
    }
    const ix = col.x ?? 1, iy = col.y ?? 2, iyaw = col.yaw ?? 3;
    replay.t = trace.frames.map((f) => f[col.t ?? 0]);
    replay.platform = trace.frames.map((f) => [f[ix], f[iy], f[iyaw]]);
    if (col.tool_x !== undefined) replay.tool = trace.frames.map((f) => [f[col.tool_x], f[col.tool_y], f[col.tool_z]]);
    replay.timed = true;
  }
  return replay;
}

async function view3d(job, result, artifacts) {
  const canvas = h("canvas", { class: "view3d", "aria-label": "3D replay of the build", role: "img" });
  const play = h("button", { type: "button", id: "replay-play" }, "Play");
  const scrub = h("input", { id: "replay-scrub", type: "range", min: "0", max: "1000", value: "0", step: "1" });
  const label = h("output", { for: "replay-scrub", id: "replay-label" });
  const box = h("div", {}, h("div", { class: "tools", role: "toolbar", "aria-label": "replay controls" }, play,
    h("label", { for: "replay-scrub" }, "Time", scrub), label), canvas);
  let viewer;
  try {
    const data = await replayData(job, result, artifacts);
    const { createViewer } = await import("/console/vendor/viewer.js");
    viewer = createViewer(canvas, data);
    cleanups.push(() => viewer.dispose());
    const unit = data.timed ? "s" : "steps";
    const show = () => {
      const tt = viewer.duration * Number(scrub.value) / 1000;
      viewer.setTime(tt);
      label.textContent = ` ${fmt(tt, 1)} ${unit} of ${fmt(viewer.duration, 1)} ${unit}: ${viewer.placedAt(tt)} of ${viewer.brickCount} bricks placed`;
      label.dataset.placed = String(viewer.placedAt(tt));
    };
    scrub.addEventListener("input", show);
    let timer = null;
    play.addEventListener("click", () => {
      if (timer) { clearInterval(timer); timer = null; play.textContent = "Play"; return; }
      play.textContent = "Pause";
      timer = setInterval(() => {
        const v = Number(scrub.value) + 2;
        scrub.value = String(v > 1000 ? 1000 : v);
        show();
        if (v >= 1000) { clearInterval(timer); timer = null; play.textContent = "Play"; }
      }, 40);
    });
    cleanups.push(() => timer && clearInterval(timer));
    scrub.value = "1000";
    show();
  } catch (err) {
    box.replaceChildren(h("p", { class: "err" }, `3D view unavailable: ${err.message}`));
  }
  return box;
}

async function renderJob(id) {
  let job;
  try { job = await api(`/v1/jobs/${id}`); } catch (err) { setPage("Job", errorBox(err)); return; }
  const head = h("div", { class: "card", "aria-live": "polite" });
  const body = h("div", {});
  const fillHead = (j) => {
    head.replaceChildren(
      h("p", {}, "State: ", stateCell(j), `  stage: ${j.stage || "–"}  `, h("progress", { max: "1", value: String(j.progress), "aria-label": "job progress" }), ` ${Math.round(j.progress * 100)}%`),
      h("p", { class: "muted" }, `${j.kind} job of plan ${j.plan_id} on the ${j.engine} engine; created ${when(j.created_at)}, started ${when(j.started_at)}, finished ${when(j.finished_at)}`),
      j.error ? errorBox(j.error) : "",
      cancelButton(j, fillHead) || "");
  };
  fillHead(job);
  setPage(`Job ${id.slice(0, 8)}`, head, body);
  const showResult = async () => {
    let result, planDoc, artifacts;
    try {
      [result, planDoc, artifacts] = await Promise.all([api(`/v1/jobs/${id}/result`), api(`/v1/plans/${job.plan_id}`), api(`/v1/jobs/${id}/artifacts`)]);
    } catch (err) { body.replaceChildren(errorBox(err)); return; }
    const geo = planGeometry(planDoc.document);
    const out = result.plan || {};
    (out.bricks || []).forEach((b) => { b.height ??= undefined; });
    body.replaceChildren(
      h("section", { class: "card" }, h("h2", {}, "Key figures"), kpiTable(result)),
      h("section", { class: "card" }, h("h2", {}, "Site plan"), sitePlan(geo, out)),
      h("section", { class: "card" }, h("h2", {}, "Wall elevations"), elevations(geo, out)),
      h("section", { class: "card", id: "replay" }, h("h2", {}, "3D replay"), await view3d(job, result, artifacts)),
      h("section", { class: "card" }, h("h2", {}, "Plots"), await artifactImages(job, artifacts)),
      ...(result.renders && result.renders.status !== "off" ? [h("section", { class: "card" }, h("h2", {}, "Renders"), await artifactImages(job, artifacts, result.renders))] : []),
      h("section", { class: "card" }, h("h2", {}, "Application program"), programListing(out.program)));
  };
  if (job.state === "succeeded") { await showResult(); return; }
  if (TERMINAL.has(job.state)) return;
  cleanups.push(streamEvents(`/v1/jobs/${id}/events`, async (ev, data) => {
    if (ev === "job") { job = data; fillHead(data); }
    if (ev === "end") { job = await api(`/v1/jobs/${id}`); fillHead(job); if (job.state === "succeeded") showResult(); }
  }));
}

// ---------------------------------------------------------------------------- router

// Show ``hash``: a new hash renders through the hashchange event, the same one re-renders now
// (rendering twice would let the second page replace the first under the user's hands).
function go(hash) {
  if (location.hash === hash) route();
  else location.hash = hash;
}

async function route() {
  const hash = location.hash || "#/plans";
  document.querySelectorAll("[data-nav]").forEach((a) => a.toggleAttribute("aria-current", hash.startsWith(`#/${a.dataset.nav}`)));
  document.querySelectorAll("[data-nav]").forEach((a) => { if (a.hasAttribute("aria-current")) a.setAttribute("aria-current", "page"); });
  const signout = document.getElementById("signout");
  if (!apiKey()) { signout.hidden = true; document.getElementById("who").textContent = ""; renderLogin(); return; }
  signout.hidden = false;
  try {
    if (hash.startsWith("#/jobs/")) await renderJob(decodeURIComponent(hash.slice(7)));
    else if (hash.startsWith("#/jobs")) await renderJobs();
    else await renderPlans();
  } catch (err) {
    if (err.status === 401) renderLogin("Your API key was refused; sign in again.");
    else setPage("Error", errorBox(err));
  }
}

document.getElementById("signout").addEventListener("click", () => { sessionStorage.removeItem(KEY); go("#/plans"); });
window.addEventListener("hashchange", route);
api("/v1/health").then((hh) => { document.getElementById("who").textContent = `service ${hh.version} · ${hh.status}`; }).catch(() => {});
route();
