// The job page's 3D replay: the robot driven by the trace's joints (or the build order along the
// stations for a plan job), with play / speed / time / camera controls.
import { api } from "./api.js";
import { h, fmt, hms, onLeave } from "./ui.js";

let robotCache = null;
async function robot() {
  if (!robotCache) robotCache = api("/v1/robot").catch((err) => { robotCache = null; throw err; });
  return robotCache;
}

/** Everything the viewer draws, from the job's result, its trace (if any) and the robot. */
export async function replayData(job, result, artifacts, V) {
  const out = result.plan || {};
  const rob = await robot().catch(() => null);
  const bricks = (out.bricks || []).map((b) => ({ ...b })).sort((a, b) => (a.seq ?? 0) - (b.seq ?? 0));
  const index = new Map(bricks.map((b, i) => [b.id, i]));
  const picks = new Map();
  const slotsById = new Map();
  for (const t of out.program || []) {
    if (t.task === "pick" && t.pose) { picks.set(t.brick, t.pose); slotsById.set(t.brick, t); }
  }
  const pallets = (out.pallets || []).map((p) => {
    const m = /(\d+)x(\d+)/.exec(p.type || "");
    const mine = (p.bricks || []).map((id) => slotsById.get(id)).filter(Boolean);
    const low = mine.length ? Math.min(...mine.map((t) => t.pose[2])) : 0.2;
    const b0 = mine.length ? bricks[index.get(mine[0].brick)] : null;
    return { id: p.id, x: p.x, y: p.y, yaw: p.yaw || 0, length: m ? Number(m[1]) / 1000 : 1.2, width: m ? Number(m[2]) / 1000 : 0.8,
      deck: Math.max(0.05, low - ((b0 && b0.height) || 0.065) / 2) };
  });
  const stations = (out.stations || []).map((st) => ({ id: st.id, x: st.x, y: st.y, yaw: st.yaw || 0 }));
  const art = artifacts.find((a) => a.name === "trace.json");
  let trace = null;
  if (art) {
    try { trace = await (await api(`/v1/jobs/${job.id}/artifacts/trace.json`, { raw: true })).json(); } catch { trace = null; }
  }
  let timeline, taken = new Map();
  if (trace && Array.isArray(trace.frames) && trace.frames.length) {
    const placed = new Map((trace.placed || []).map((p) => [p.id, p]));
    for (const b of bricks) {
      const p = placed.get(b.id);
      b.t = p ? p.t : Infinity; // never placed: a ghost all along
      if (p && p.pose) { [b.x, b.y, b.z] = p.pose; b.yaw = p.pose[3] ?? b.yaw; }
    }
    timeline = V.traceTimeline(trace, index, rob);
    timeline.hand.forEach((k, i) => { if (k >= 0 && !taken.has(bricks[k].id)) taken.set(bricks[k].id, timeline.t[i]); });
  } else {
    const stationOf = new Map();
    for (const st of stations) for (const id of (out.stations.find((x) => x.id === st.id).bricks || [])) stationOf.set(id, st);
    ({ timeline, taken } = V.planTimeline(rob, bricks, stationOf, picks));
  }
  const slots = [...slotsById.values()].map((t) => {
    const b = bricks[index.get(t.brick)] || {};
    return { x: t.pose[0], y: t.pose[1], z: t.pose[2], yaw: t.pose[3], length: b.length, width: b.width, height: b.height,
      t: taken.has(t.brick) ? taken.get(t.brick) : Infinity };
  });
  return { robot: rob, bricks, slots, pallets, stations, timeline, timed: timeline.kind === "trace" };
}

const SPEEDS = [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000];

export async function view3d(job, result, artifacts) {
  const canvas = h("canvas", { class: "view3d", tabindex: "0", role: "img", id: "replay-canvas",
    "aria-label": "3D replay of the build. Keys: arrows pan, shift and arrows rotate, + and - zoom, 1 site, 2 station, 3 arm, 0 reset" });
  const play = h("button", { type: "button", id: "replay-play" }, "Play");
  const scrub = h("input", { id: "replay-scrub", type: "range", min: "0", max: "1000", value: "0", step: "any" });
  const speed = h("select", { id: "replay-speed" });
  const label = h("output", { for: "replay-scrub", id: "replay-label" });
  const camBtns = [["site", "Site"], ["station", "Station"], ["arm", "Arm close-up"]].map(([k, t]) =>
    h("button", { type: "button", "data-view": k, "aria-pressed": k === "site" ? "true" : "false" }, t));
  const reset = h("button", { type: "button", id: "replay-reset" }, "Reset camera");
  const box = h("div", {},
    h("div", { class: "tools", role: "toolbar", "aria-label": "replay controls" }, play,
      h("label", { for: "replay-scrub" }, "Time", scrub), h("label", { for: "replay-speed" }, "Speed", speed), label),
    h("div", { class: "tools", role: "toolbar", "aria-label": "replay camera" }, h("span", { class: "muted" }, "Camera:"), ...camBtns, reset),
    canvas);
  let viewer;
  try {
    const V = await import("./vendor/viewer.js");
    const data = await replayData(job, result, artifacts, V);
    for (const v of data.timed ? SPEEDS : [1, 2, 5, 10, 20, 50]) speed.append(h("option", { value: String(v) }, data.timed ? `${v}×` : `${v} bricks/s`));
    speed.value = data.timed ? "20" : "5";
    viewer = V.createViewer(canvas, data);
    canvas.viewer = viewer; // for tests and the curious: the scene's state
    onLeave(() => viewer.dispose());
    let cur = 0; // the replay's time [s of simulated time, or build steps]
    const show = () => {
      const tt = cur;
      viewer.setTime(tt);
      const n = viewer.placedAt(tt);
      label.textContent = data.timed
        ? ` ${hms(tt)} of ${hms(viewer.duration)} simulated: ${n} of ${viewer.brickCount} bricks placed`
        : ` build step ${Math.min(Math.ceil(tt), viewer.brickCount)} of ${viewer.brickCount}: ${n} bricks placed`;
      label.dataset.placed = String(n);
      label.dataset.time = String(tt);
    };
    const seek = (tt) => { cur = Math.max(0, Math.min(tt, viewer.duration)); scrub.value = String(viewer.duration ? cur / viewer.duration * 1000 : 0); show(); };
    scrub.addEventListener("input", () => { cur = viewer.duration * Number(scrub.value) / 1000; show(); });
    let raf = null, last = 0;
    const stop = () => { if (raf) cancelAnimationFrame(raf); raf = null; play.textContent = "Play"; };
    const tick = (now) => {
      const dt = Math.min((now - last) / 1000, 0.25); last = now;
      seek(cur + dt * Number(speed.value));
      if (cur >= viewer.duration) { stop(); return; }
      raf = requestAnimationFrame(tick);
    };
    play.addEventListener("click", () => {
      if (raf) { stop(); return; }
      if (cur >= viewer.duration) seek(0); // play from the start when at the end
      play.textContent = "Pause";
      last = performance.now();
      raf = requestAnimationFrame(tick);
    });
    const setView = (k) => { viewer.view(k); camBtns.forEach((b) => b.setAttribute("aria-pressed", String(b.dataset.view === k))); };
    camBtns.forEach((b) => b.addEventListener("click", () => setView(b.dataset.view)));
    reset.addEventListener("click", () => setView("site"));
    canvas.addEventListener("keydown", (e) => {
      const k = { 1: "site", 2: "station", 3: "arm", 0: "site" }[e.key];
      if (k) { setView(k); e.preventDefault(); }
    });
    onLeave(stop);
    seek(viewer.duration);
  } catch (err) {
    box.replaceChildren(h("p", { class: "err" }, `3D view unavailable: ${err.message}`));
  }
  return box;
}
