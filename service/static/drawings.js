// The job page's drawings: the site plan and the wall elevations (SVG, metres; SVG y = -site y).
import { h, s, fmt } from "./ui.js";

function unitsScale(doc) { return doc.units === "mm" ? 1e-3 : 1.0; }

/** Walls (with openings), boundary, reflectors and obstacles of the stored plan document, in metres. */
export function planGeometry(doc) {
  const k = unitsScale(doc);
  const walls = (doc.walls || []).map((w) => ({
    id: w.id, start: w.start.map((v) => v * k), end: w.end.map((v) => v * k),
    thickness: (w.thickness ?? doc.defaults?.thickness ?? 100) * k, height: w.height * k, base_z: (w.base_z || 0) * k,
    openings: (w.openings || []).map((o) => ({ id: o.id, kind: o.kind, offset: o.offset * k, width: o.width * k,
      sill: (o.sill || 0) * k, head: o.head * k })),
  }));
  const site = doc.site || {};
  return {
    walls,
    boundary: (site.boundary || []).map((p) => p.map((v) => v * k)),
    reflectors: (Array.isArray(site.reflectors) ? site.reflectors : []).map((p) => p.map((v) => v * k)),
    obstacles: (site.obstacles || []).map((o) => ({ id: o.id, polygon: o.polygon.map((p) => p.map((v) => v * k)) })),
  };
}

// A "nice" scale-bar length [m] near a fifth of the span.
function niceLength(span) {
  const raw = span / 5, p = 10 ** Math.floor(Math.log10(raw));
  return [1, 2, 5, 10].map((m) => m * p).find((v) => v >= raw) || raw;
}

export function sitePlan(geo, out) {
  const pts = [...geo.walls.flatMap((w) => [w.start, w.end]), ...geo.boundary, ...geo.reflectors.map((r) => r.slice(0, 2)),
    ...(out.stations || []).map((st) => [st.x, st.y]), ...(out.pallets || []).map((p) => [p.x, p.y])];
  if (!pts.length) return h("p", { class: "muted" }, "No geometry.");
  const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
  const x0 = Math.min(...xs) - 1.5, x1 = Math.max(...xs) + 1.5, y0 = Math.min(...ys) - 1.5, y1 = Math.max(...ys) + 1.5;
  const home = [x0, -y1, x1 - x0, y1 - y0];
  let vb = [...home];
  const span = Math.max(x1 - x0, y1 - y0), fs = Math.max(0.18, span / 60);
  const svg = s("svg", { class: "svgbox", viewBox: vb.join(" "), role: "img", "aria-label": "site plan: walls, pallets, stations, routes and reflectors", preserveAspectRatio: "xMidYMid meet" });
  // a 1 m grid with metre labels on two edges
  const grid = s("g", { class: "grid", stroke: "#e3e6eb", "stroke-width": span / 900 });
  const step = span > 40 ? 5 : 1;
  for (let x = Math.ceil(x0 / step) * step; x <= x1; x += step) {
    grid.append(s("line", { x1: x, y1: -y1, x2: x, y2: -y0 }));
    grid.append(s("text", { x: x + fs * 0.15, y: -y0 - fs * 0.3, "font-size": fs * 0.8, fill: "#6d7789", stroke: "none" }, `${x} m`));
  }
  for (let y = Math.ceil(y0 / step) * step; y <= y1; y += step) {
    grid.append(s("line", { x1: x0, y1: -y, x2: x1, y2: -y }));
    grid.append(s("text", { x: x0 + fs * 0.2, y: -y - fs * 0.15, "font-size": fs * 0.8, fill: "#6d7789", stroke: "none" }, `${y} m`));
  }
  svg.append(grid);
  if (geo.boundary.length) svg.append(s("polygon", { points: geo.boundary.map((p) => `${p[0]},${-p[1]}`).join(" "), fill: "none", stroke: "#9aa6b8", "stroke-width": 0.05, "stroke-dasharray": "0.3 0.2" }));
  for (const o of geo.obstacles) svg.append(s("polygon", { points: o.polygon.map((p) => `${p[0]},${-p[1]}`).join(" "), fill: "#c9ced8", stroke: "#6d7789", "stroke-width": 0.03 }, s("title", {}, `obstacle ${o.id}`)));
  for (const st of out.stations || []) if (st.reach) svg.append(s("circle", { cx: st.x, cy: -st.y, r: st.reach, fill: "#2a9d4b", "fill-opacity": 0.08, stroke: "#2a9d4b", "stroke-opacity": 0.6, "stroke-width": 0.03, "stroke-dasharray": "0.15 0.1", "data-reach": st.id }));
  for (const w of geo.walls) svg.append(s("line", { x1: w.start[0], y1: -w.start[1], x2: w.end[0], y2: -w.end[1], stroke: "#8a3b1c", "stroke-width": w.thickness, "stroke-linecap": "square" }, s("title", {}, `wall ${w.id}`)));
  for (const r of out.routes || []) {
    const segs = r.segments || [];
    if (segs.length) svg.append(s("polyline", { points: [segs[0].start, ...segs.map((g) => g.end)].map((p) => `${p[0]},${-p[1]}`).join(" "), fill: "none", stroke: "#1f6fd1", "stroke-width": 0.05, "stroke-dasharray": "0.25 0.12", "data-route": `${r.from}-${r.to}` }, s("title", {}, `route ${r.from} → ${r.to}: ${fmt(r.length)} m`)));
  }
  const labels = []; // placed label boxes [x, y, w, h] (SVG units): later labels move down to avoid them
  const label = (x, y, text, attrs = {}) => {
    const w = text.length * fs * 0.55, hgt = fs * 1.05;
    let yy = y;
    for (let n = 0; n < 12 && labels.some((b) => x < b[0] + b[2] && x + w > b[0] && yy - hgt < b[1] && yy > b[1] - b[3]); n++) yy += hgt;
    labels.push([x, yy, w, hgt]);
    return s("text", { x, y: yy, "font-size": fs, ...attrs }, text);
  };
  for (const p of out.pallets || []) {
    const m = /(\d+)x(\d+)/.exec(p.type || "");
    const L = m ? Number(m[1]) / 1000 : 1.2, W = m ? Number(m[2]) / 1000 : 0.8;
    svg.append(s("g", { "data-pallet": p.id },
      s("rect", { x: p.x - L / 2, y: -p.y - W / 2, width: L, height: W, fill: "#e0b060", stroke: "#7a5a10", "stroke-width": 0.03, transform: `rotate(${-(p.yaw || 0) * 180 / Math.PI} ${p.x} ${-p.y})` },
        s("title", {}, `pallet ${p.id} (${p.type || "pallet"}, ${p.brick}): ${(p.bricks || []).length} bricks`)),
      label(p.x - L / 2, -p.y + W / 2 + fs * 1.1, `${p.id} ${p.brick || ""}`, { fill: "#5b4310" })));
  }
  for (const st of out.stations || []) {
    const yaw = st.yaw || 0;
    svg.append(s("g", { "data-station": st.id },
      s("circle", { cx: st.x, cy: -st.y, r: 0.18, fill: "#2a9d4b" }, s("title", {}, `station ${st.id}: ${(st.bricks || []).length} bricks`)),
      s("line", { x1: st.x, y1: -st.y, x2: st.x + 0.45 * Math.cos(yaw), y2: -st.y - 0.45 * Math.sin(yaw), stroke: "#2a9d4b", "stroke-width": 0.06 }),
      label(st.x + 0.25, -st.y - 0.25, st.id, { fill: "#1c6b33", "font-weight": 600 })));
  }
  geo.reflectors.forEach((r, i) => svg.append(s("path", { d: `M${r[0]},${-r[1] - 0.25} l0.22,0.4 h-0.44 z`, fill: "#c0392b" }, s("title", {}, `reflector ${i + 1}`))));
  // scale bar and site frame marker (x east, y north) in the lower left corner
  const bar = niceLength(x1 - x0), bx = x0 + 0.6, by = -y0 - 0.6;
  svg.append(s("g", { class: "scalebar", "data-scale-m": bar },
    s("rect", { x: bx, y: by - 0.08, width: bar, height: 0.16, fill: "#1d2330" }),
    s("text", { x: bx, y: by - 0.25, "font-size": fs }, `${bar} m`)));
  const fx = x1 - 1.2, fy = -y0 - 0.6;
  svg.append(s("g", { class: "frame-marker" },
    s("line", { x1: fx, y1: fy, x2: fx + 0.8, y2: fy, stroke: "#a40000", "stroke-width": 0.06 }),
    s("line", { x1: fx, y1: fy, x2: fx, y2: fy - 0.8, stroke: "#1f7a3a", "stroke-width": 0.06 }),
    s("text", { x: fx + 0.85, y: fy + fs * 0.3, "font-size": fs }, "x"),
    s("text", { x: fx - fs * 0.2, y: fy - 0.9, "font-size": fs }, "y (site north)")));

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
  const legend = h("ul", { class: "legend", "aria-label": "site plan legend" },
    h("li", {}, h("i", { style: "background:#8a3b1c" }), "wall"), h("li", {}, h("i", { style: "background:#e0b060" }), "pallet (id, brick)"),
    h("li", {}, h("i", { style: "background:#2a9d4b;border-radius:50%" }), "station and heading"),
    h("li", {}, h("i", { style: "border:2px dashed #2a9d4b" }), "station reach"),
    h("li", {}, h("i", { style: "border-top:3px dashed #1f6fd1;height:0" }), "route"), h("li", {}, h("i", { style: "background:#c0392b" }), "reflector"));
  return h("div", {}, tools, svg, legend);
}

const KIND_COLOURS = { full: "#b5523b", half: "#d08a4a", cut: "#7d9a3a", closer: "#4f7fb0", header: "#8d5fa8" };
const kindColour = (k) => KIND_COLOURS[k] || "#8a8f99";

/**
 * Wall elevations: one wall at a time at the same scale for every wall of the plan, the bricks up
 * to a build step, openings outlined, dimensions (length, sill, head, top), a key of brick kinds.
 * placed (a Set of brick ids, optional): what a simulation placed; the others are drawn as outlines.
 */
export function elevations(geo, out, placed = null) {
  const bricks = out.bricks || [];
  const maxSeq = bricks.reduce((m, b) => Math.max(m, b.seq ?? 0), 0);
  const nSteps = bricks.length ? maxSeq + 1 : 0; // step k shows the bricks with seq < k: step 0 is nothing built
  const done = placed ? bricks.filter((b) => placed.has(b.id)) : bricks;
  const lastDone = placed ? done.reduce((m, b) => Math.max(m, (b.seq ?? 0) + 1), 0) : nSteps;
  const wallSel = h("select", { id: "elev-wall" }, geo.walls.map((w) => h("option", { value: w.id }, `wall ${w.id}`)));
  const slider = h("input", { id: "elev-seq", type: "range", min: "0", max: String(nSteps), value: String(lastDone), step: "1" });
  const label = h("output", { for: "elev-seq", id: "elev-label" });
  const box = h("div", {});
  // one scale for all walls: the longest wall and the tallest wall set the viewBox
  const lengths = geo.walls.map((w) => Math.hypot(w.end[0] - w.start[0], w.end[1] - w.start[1]));
  const Lmax = Math.max(1, ...lengths), Hmax = Math.max(0.5, ...geo.walls.map((w) => w.height));
  const kinds = [...new Set(bricks.map((b) => b.kind || "full"))];
  const draw = () => {
    const wi = geo.walls.findIndex((x) => x.id === wallSel.value);
    const w = geo.walls[wi];
    if (!w) { box.replaceChildren(h("p", { class: "muted" }, "No walls.")); return; }
    const upto = Number(slider.value);
    const L = lengths[wi] || 1;
    const ux = (w.end[0] - w.start[0]) / L, uy = (w.end[1] - w.start[1]) / L;
    const mine = bricks.filter((b) => b.wall === w.id);
    const fs = Math.max(0.09, Lmax / 70);
    const svg = s("svg", { class: "svgbox elev", style: "height:auto;cursor:default", viewBox: `-0.6 ${-Hmax - 0.5} ${Lmax + 1.4} ${Hmax + 1.1}`, role: "img", "aria-label": `elevation of wall ${w.id} up to build step ${upto}` });
    svg.append(s("line", { x1: -0.3, y1: 0, x2: L + 0.3, y2: 0, stroke: "#6d7789", "stroke-width": 0.01 }));
    let shown = 0, left = 0;
    for (const b of mine) {
      const along = (b.x - w.start[0]) * ux + (b.y - w.start[1]) * uy;
      const endOn = Math.abs(Math.cos((b.yaw || 0) - Math.atan2(uy, ux))) < 0.5;
      const bl = endOn ? (b.width || w.thickness) : b.length;
      const bh = b.height || 0.065;
      const isPlaced = !placed || placed.has(b.id);
      const built = (b.seq ?? 0) < upto && isPlaced;
      const geom = { x: along - bl / 2 + 0.002, y: -(b.z - w.base_z) - bh / 2, width: Math.max(bl - 0.004, 0.002), height: bh };
      if (built) {
        shown++;
        svg.append(s("rect", { ...geom, fill: kindColour(b.kind), "data-seq": b.seq, "data-brick": b.id }, s("title", {}, `${b.id} (${b.kind}) step ${b.seq}`)));
      } else if (!isPlaced) {
        left++;
        svg.append(s("rect", { ...geom, fill: "none", stroke: "#9aa6b8", "stroke-width": 0.004, "data-unplaced": b.id }, s("title", {}, `${b.id}: not placed by the simulation`)));
      }
    }
    for (const li of out.lintels || []) {
      if (li.wall !== w.id || (li.seq ?? 0) >= upto) continue;
      const along = (li.x - w.start[0]) * ux + (li.y - w.start[1]) * uy;
      const lh = li.height || 0.065;
      svg.append(s("rect", { x: along - li.length / 2, y: -(li.z - w.base_z) - lh / 2, width: li.length, height: lh, fill: "#555" }, s("title", {}, `lintel ${li.id}`)));
    }
    const dim = (x1, y1, x2, y2, text, tx, ty, anchor = "middle") => s("g", { class: "dim" },
      s("line", { x1, y1, x2, y2, stroke: "#1d2330", "stroke-width": 0.008 }),
      s("text", { x: tx, y: ty, "font-size": fs, "text-anchor": anchor }, text));
    for (const o of w.openings) {
      svg.append(s("rect", { x: o.offset, y: -o.head, width: o.width, height: o.head - o.sill, fill: "none", stroke: "#1f5fbf", "stroke-width": 0.012, "stroke-dasharray": "0.04 0.025", "data-opening": o.id }, s("title", {}, `${o.kind} ${o.id}`)));
      svg.append(s("text", { x: o.offset + 0.03, y: -o.head + fs * 1.1, "font-size": fs * 0.9, fill: "#1f5fbf" }, `${o.id}: sill ${fmt(o.sill, 3)} m, head ${fmt(o.head, 3)} m`));
    }
    svg.append(dim(0, 0.18, L, 0.18, `${fmt(L, 3)} m`, L / 2, 0.18 + fs * 1.2));
    svg.append(dim(L + 0.2, 0, L + 0.2, -w.height, `top ${fmt(w.height, 3)} m`, L + 0.25, -w.height / 2, "start"));
    label.textContent = ` build step ${upto} of ${nSteps}: ${shown} of ${mine.length} bricks of this wall built` +
      (placed ? `; the simulation placed ${done.length} of ${bricks.length} bricks, ${bricks.length - done.length} left (outlined)` : "");
    label.dataset.shown = String(shown);
    box.replaceChildren(svg);
  };
  wallSel.addEventListener("change", draw);
  slider.addEventListener("input", draw);
  draw();
  const key = h("ul", { class: "legend", "aria-label": "brick kinds" }, kinds.map((k) => h("li", {}, h("i", { style: `background:${kindColour(k)}` }), k)),
    h("li", {}, h("i", { style: "border:2px dashed #1f5fbf" }), "opening"),
    placed ? h("li", {}, h("i", { style: "border:1px solid #9aa6b8" }), "not placed by the simulation") : null);
  return h("div", {}, h("div", { class: "tools" }, h("label", { for: "elev-wall" }, "Wall", wallSel),
    h("label", { for: "elev-seq" }, "Build order", slider), label), box, key);
}
