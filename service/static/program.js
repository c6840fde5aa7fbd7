// The application program as a table per station (units on every value, poses in mm and
// degrees) and the job's downloads.
import { api } from "./api.js";
import { h, fmt, toast } from "./ui.js";

const DEG = 180 / Math.PI;
const mm = (v) => fmt(v * 1000, 1);
const poseText = (p) => `x ${mm(p[0])} mm, y ${mm(p[1])} mm, z ${mm(p[2])} mm, yaw ${fmt((p[3] || 0) * DEG, 2)}°`;

// One task's values with their units (the keys' suffixes _m, _rad, _s, _mm name them).
function details(t) {
  const out = [];
  for (const [k, v] of Object.entries(t)) {
    if (["station", "task", "brick", "pose", "parameters", "lintel"].includes(k)) continue;
    if (v && typeof v === "object" && !Array.isArray(v) && "value" in v) { out.push(`${k} ${fmt(v.value)}${v.unit ? " " + v.unit : ""}`); continue; }
    if (typeof v === "number") {
      if (k.endsWith("_rad")) out.push(`${k.slice(0, -4)} ${fmt(v * DEG, 3)}°`);
      else if (k.endsWith("_m")) out.push(`${k.slice(0, -2)} ${mm(v)} mm`);
      else if (k.endsWith("_s")) out.push(`${k.slice(0, -2)} ${fmt(v, 2)} s`);
      else if (k === "length") out.push(`length ${fmt(v, 3)} m`);
      else if (k === "mass") out.push(`mass ${fmt(v, 1)} kg`);
      else out.push(`${k} ${fmt(v)}`);
    } else if (Array.isArray(v)) out.push(`${k} [${v.map((x) => fmt(x)).join(", ")}]`);
    else if (v !== null && typeof v !== "object") out.push(`${k} ${v}`);
  }
  return out.join("; ");
}

/** The program per station: a station picker and that station's tasks as a table. */
export function programTable(out) {
  const program = out.program || [];
  if (!program.length) return h("p", { class: "muted" }, "This job's output has no application program.");
  const byStation = new Map();
  for (const task of program) {
    const k = task.station || "–";
    if (!byStation.has(k)) byStation.set(k, []);
    byStation.get(k).push(task);
  }
  const pick = h("select", { id: "program-station" }, [...byStation].map(([st, tasks]) => h("option", { value: st }, `station ${st} (${tasks.length} tasks)`)));
  const box = h("div", { class: "program", tabindex: "0", role: "region", "aria-label": "application program of the station" });
  const draw = () => {
    const tasks = byStation.get(pick.value) || [];
    box.replaceChildren(h("table", { "aria-label": `program of station ${pick.value}` },
      h("thead", {}, h("tr", {}, ["#", "Task", "Brick", "Pose (site frame)", "Details"].map((t) => h("th", { scope: "col" }, t)))),
      h("tbody", {}, tasks.map((t, i) => h("tr", { "data-task": t.task },
        h("td", { class: "num" }, String(i + 1)), h("td", {}, t.task),
        h("td", {}, t.brick ? h("button", { type: "button", class: "link", "data-brick": t.brick, onclick: () => showBrick(t.brick, out) }, t.brick) : (t.lintel || "")),
        h("td", {}, t.pose ? poseText(t.pose) : ""), h("td", {}, details(t)))))));
  };
  pick.addEventListener("change", draw);
  draw();
  return h("div", {}, h("div", { class: "tools" }, h("label", { for: "program-station" }, "Station", pick)), box);
}

// Show a brick in the elevation (its wall, the build step after it) and in the replay (the time it is placed).
function showBrick(id, out) {
  const b = (out.bricks || []).find((x) => x.id === id);
  if (!b) return;
  const wall = document.getElementById("elev-wall"), seq = document.getElementById("elev-seq");
  if (wall && seq) {
    wall.value = b.wall; wall.dispatchEvent(new Event("change"));
    seq.value = String((b.seq ?? 0) + 1); seq.dispatchEvent(new Event("input"));
    const rect = document.querySelector(`[data-brick="${CSS.escape(id)}"]`);
    if (rect) rect.classList.add("hl");
  }
  const canvas = document.getElementById("replay-canvas");
  if (canvas && canvas.viewer) {
    const v = canvas.viewer, scrub = document.getElementById("replay-scrub");
    const t = v.brickTime(id);
    // just after it is placed (1 ms or a thousandth of a step: the slider rounds)
    if (scrub && t !== null) { scrub.value = String((Math.min(t + 1e-3, v.duration) / (v.duration || 1)) * 1000); scrub.dispatchEvent(new Event("input")); }
  }
  document.getElementById("elevations")?.scrollIntoView({ behavior: "smooth", block: "start" });
}

async function download(path, name) {
  try {
    const res = await api(path, { raw: true });
    const url = URL.createObjectURL(await res.blob());
    const a = h("a", { href: url, download: name });
    document.body.append(a); a.click(); a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10000);
  } catch (err) { toast(`download of ${name} failed: ${err.message}`, true); }
}

const DESCRIBE = { "report.json": "report (JSON)", "bricks.csv": "brick placements (CSV)", "trace.json": "replay trace (JSON)",
  "placement_errors.csv": "placement errors (CSV)", "trajectories.csv": "axis trajectories (CSV)" };

/** Download buttons: the result JSON, the program and every file of the job that is not a picture. */
export function downloads(job, result, artifacts) {
  const size = (n) => (n > 1e6 ? `${fmt(n / 1e6, 1)} MB` : `${fmt(n / 1e3, n < 1e4 ? 1 : 0)} kB`);
  const items = [h("li", {}, h("button", { type: "button", class: "link", "data-download": "result.json", onclick: () => download(`/v1/jobs/${job.id}/result`, `result-${job.id.slice(0, 8)}.json`) }, "result (JSON)"))];
  if ((result.plan || {}).program) {
    items.push(h("li", {}, h("button", { type: "button", class: "link", "data-download": "program.json", onclick: () => {
      const url = URL.createObjectURL(new Blob([JSON.stringify(result.plan.program, null, 1)], { type: "application/json" }));
      const a = h("a", { href: url, download: `program-${job.id.slice(0, 8)}.json` }); document.body.append(a); a.click(); a.remove();
      setTimeout(() => URL.revokeObjectURL(url), 10000);
    } }, "application program (JSON)")));
  }
  for (const a of artifacts.filter((x) => x.media_type !== "image/png")) {
    items.push(h("li", {}, h("button", { type: "button", class: "link", "data-download": a.name, onclick: () => download(`/v1/jobs/${job.id}/artifacts/${encodeURIComponent(a.name)}`, a.name) },
      DESCRIBE[a.name] || a.name), h("span", { class: "muted" }, ` ${a.name}, ${size(a.size)}`)));
  }
  return h("ul", { class: "downloads" }, items);
}
