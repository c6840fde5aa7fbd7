// The jobs list and the job page: state, stage, progress with elapsed time and ETA, attempts,
// the connection to the service, then the result in sections that load one by one.
import { api, streamEvents, connection, onConnection } from "./api.js";
import { h, fmt, hms, when, duration, setPage, errorBox, lazySection, onLeave, toast } from "./ui.js";
import { planGeometry, sitePlan, elevations } from "./drawings.js";
import { programTable, downloads } from "./program.js";

export const TERMINAL = new Set(["succeeded", "failed", "cancelled"]);

// "simulate:simulate: bricks 1/4" -> "simulate · bricks 1/4"
export function stageText(stage) {
  if (!stage) return "–";
  const parts = stage.split(":").map((p) => p.trim()).filter(Boolean);
  return parts.filter((p, i) => i === 0 || p !== parts[i - 1]).join(" · ");
}

const planNames = new Map();
export async function planName(id) {
  if (!planNames.has(id)) planNames.set(id, api(`/v1/plans/${id}`).then((p) => p.name).catch(() => id.slice(0, 8)));
  return planNames.get(id);
}
export function rememberPlans(plans) { for (const p of plans) planNames.set(p.id, Promise.resolve(p.name)); }

function stateCell(job, stale = false) {
  return h("span", { class: `state ${job.state}${stale ? " stale" : ""}`, "data-state": job.state }, job.state + (stale ? " (last known)" : ""));
}

function cancelButton(job, after, disabled = false) {
  return TERMINAL.has(job.state) ? null : h("button", {
    type: "button", "aria-label": `cancel job ${job.id}`, disabled: disabled || undefined, onclick: async () => {
      try { after(await api(`/v1/jobs/${job.id}/cancel`, { method: "POST" })); } catch (err) { toast(err.message, true); }
    },
  }, "Cancel");
}

function progressText(j) {
  const pct = `${Math.round(j.progress * 100)}%`;
  if (j.state !== "running") return pct;
  const e = duration(j);
  if (e === null) return pct;
  const eta = j.progress > 0.05 && j.progress < 1 ? e * (1 - j.progress) / j.progress : null;
  return `${pct}, ${hms(e)} elapsed${eta !== null ? `, about ${hms(eta)} left` : ""}`;
}

// A finished job's result in a few words, from its small report.json (not the whole result).
function reportSummary(r) {
  const sim = r.simulation;
  if (sim) return `${sim.bricks_placed} of ${r.bricks} bricks placed, max error ${fmt(sim.placement_error_mm?.max, 2)} mm, ${fmt(sim.bricks_per_hour, 0)} bricks/h`;
  return `${r.bricks} bricks, ${r.lintels} lintels`;
}

function jobRow(job, withSummary = false) {
  const row = h("tr", { "data-job": job.id });
  const name = h("td", { class: "plan-name" }, job.plan_id.slice(0, 8));
  planName(job.plan_id).then((n) => { name.textContent = n; });
  const result = h("td", { class: "result" }, "");
  if (withSummary && job.state === "succeeded") {
    api(`/v1/jobs/${job.id}/artifacts/report.json`).then((r) => { result.textContent = reportSummary(r); }).catch(() => {});
  }
  const fill = (j) => row.replaceChildren(
    h("td", {}, h("a", { href: `#/jobs/${j.id}` }, `${j.kind} ${j.id.slice(0, 8)}`)), name, h("td", {}, stateCell(j)),
    h("td", {}, stageText(j.stage)), h("td", {}, h("progress", { max: "1", value: String(j.progress), "aria-label": `progress of job ${j.id}` }), ` ${Math.round(j.progress * 100)}%`),
    h("td", { class: "num" }, hms(duration(j))), result, h("td", {}, when(j.created_at)), h("td", {}, cancelButton(j, fill) || ""));
  fill(job);
  row.update = fill;
  return row;
}

export async function renderJobs(planId = null) {
  let page;
  const q = planId ? `&plan_id=${encodeURIComponent(planId)}` : "";
  try { page = await api(`/v1/jobs?limit=100${q}`); } catch (err) { setPage("Jobs", errorBox(err)); return; }
  const rows = page.items.map((j, i) => jobRow(j, i < 30));
  const title = planId ? `Jobs of plan “${await planName(planId)}”` : "Jobs";
  setPage(title, h("section", { class: "card" }, page.items.length ? h("table", { "aria-label": "jobs" },
    h("thead", {}, h("tr", {}, ["Job", "Plan", "State", "Stage", "Progress", "Duration", "Result", "Created", "Actions"].map((t) => h("th", { scope: "col" }, t)))),
    h("tbody", {}, rows)) : h("p", { class: "muted" }, "No jobs yet: start one from the plans page.")));
  page.items.filter((j) => !TERMINAL.has(j.state)).slice(0, 8).forEach((j) => {
    const row = rows[page.items.indexOf(j)];
    onLeave(streamEvents(`/v1/jobs/${j.id}/events`, (ev, data) => { if (ev === "job") row.update(data); }));
  });
}

// ---------------------------------------------------------------------------- the job page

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

const CAPTIONS = {
  "layout.png": "Brick layout in plan view, by wall", "elevation.png": "Wall elevations", "site.png": "Site plan: pallets, stations and routes",
  "axes_arm.png": "Arm axis positions and speeds", "axes_arm_start.png": "Arm axis positions and speeds, the first minutes at the full rate",
  "axes_vehicle.png": "Vehicle axis positions and speeds", "axes_leveling.png": "Levelling jack positions and speeds",
  "following_error.png": "Following error of the arm axes", "placement_error.png": "Placement error of the bricks [mm]",
};
export function caption(name) { return CAPTIONS[name] || name.replace(/\.png$/, "").replace(/_/g, " "); }

// The job's PNG artifacts as figures: the plots, or (``renders``) the rendered frames of the
// build, captioned with the brick each follows. Each image loads lazily; a click opens it full size.
function artifactImages(job, artifacts, renders = null) {
  const isRender = (a) => /^render_\d+\.png$/.test(a.name);
  const pngs = artifacts.filter((a) => a.media_type === "image/png" && (renders ? isRender(a) : !isRender(a)));
  if (!pngs.length) {
    if (!renders) return h("p", { class: "muted" }, "No plots for this job.");
    return h("p", { class: "muted" }, renders.reason ? `No renders: ${renders.reason}` : "No renders for this job.");
  }
  const captions = new Map(((renders && renders.frames) || []).map((f) => [f.name, f.brick ? `after brick ${f.brick}` : f.name]));
  const box = h("div", { class: "grid2" });
  const io = new IntersectionObserver((entries) => {
    for (const e of entries) if (e.isIntersecting) { io.unobserve(e.target); e.target.load(); }
  }, { rootMargin: "300px" });
  onLeave(() => io.disconnect());
  for (const a of pngs) {
    const text = captions.get(a.name) || caption(a.name);
    const fig = h("figure", { class: "plotfig" }, h("div", { class: "placeholder img" }, h("p", { class: "muted" }, `${text}…`)),
      h("figcaption", { class: "muted" }, text));
    fig.load = async () => {
      try {
        const res = await api(`/v1/jobs/${job.id}/artifacts/${encodeURIComponent(a.name)}`, { raw: true });
        const url = URL.createObjectURL(await res.blob());
        onLeave(() => URL.revokeObjectURL(url));
        const img = h("img", { class: "plot", src: url, alt: text });
        const open = h("a", { href: url, target: "_blank", rel: "noopener", "aria-label": `${text}: open full size` }, img);
        fig.firstChild.replaceWith(open);
      } catch (err) { fig.firstChild.replaceWith(errorBox(err)); }
    };
    io.observe(fig);
    box.append(fig);
  }
  return box;
}

function resultSummary(result) {
  const sim = result.simulation;
  const total = (result.plan?.bricks || []).length;
  if (sim) return `${sim.bricks_placed} of ${total} bricks placed, max error ${fmt(sim.placement_error_mm?.max, 2)} mm, ${fmt(sim.bricks_per_hour, 0)} bricks/h, ${(sim.faults || []).length} faults`;
  return `${total} bricks, ${(result.plan?.stations || []).length} stations`;
}

export async function renderJob(id) {
  let job;
  try { job = await api(`/v1/jobs/${id}`); } catch (err) { setPage("Job", errorBox(err)); return; }
  const head = h("div", { class: "card", id: "job-head" });
  const status = h("div", { "aria-live": "polite", class: "sr-only" });
  const body = h("div", {});
  let pname = job.plan_id.slice(0, 8), lost = false, maxAttempts = connection.health?.job_max_attempts ?? 3, summaryText = "";
  const fillHead = (j) => {
    const attempt = j.attempts > 1 ? h("p", { class: "warn", id: "job-attempt" }, `attempt ${j.attempts} of ${maxAttempts}: run again after a lost worker`) : "";
    head.replaceChildren(
      h("p", {}, "State: ", stateCell(j, lost && !TERMINAL.has(j.state)), `  stage: ${stageText(j.stage)}  `,
        h("progress", { max: "1", value: String(j.progress), "aria-label": "job progress" }), ` ${progressText(j)}`),
      lost && !TERMINAL.has(j.state) ? h("p", { class: "err", id: "job-connection" }, "Connection to the service lost: this is the last known state; reconnecting…") : "",
      attempt,
      h("p", { class: "muted" }, `${j.kind} job of plan “${pname}” on the ${j.engine} engine; created ${when(j.created_at)}, started ${when(j.started_at)}, finished ${when(j.finished_at)}`,
        j.finished_at ? `; took ${hms(duration(j))}` : ""),
      summaryText ? h("p", { id: "job-summary" }, summaryText) : "",
      j.error ? errorBox(j.error) : "",
      cancelButton(j, (x) => { job = x; fillHead(x); }, lost) || "");
  };
  setPage(`${job.kind === "simulate" ? "Simulation" : "Plan job"} ${id.slice(0, 8)}`, head, status, body);
  fillHead(job);
  planName(job.plan_id).then((n) => { pname = n; document.querySelector("h1").textContent = `${n}: ${job.kind} job ${id.slice(0, 8)}`; fillHead(job); });
  const timer = setInterval(() => { if (job.state === "running") fillHead(job); }, 1000);
  onLeave(() => clearInterval(timer));
  onLeave(onConnection(() => { if (connection.health?.job_max_attempts) maxAttempts = connection.health.job_max_attempts; }));

  const showResult = async () => {
    // the small documents first, the sections after, each as soon as it has its data
    const resultP = api(`/v1/jobs/${id}/result`);
    const artifactsP = api(`/v1/jobs/${id}/artifacts`);
    const planP = api(`/v1/plans/${job.plan_id}`);
    const both = Promise.all([resultP, planP]);
    resultP.then((r) => { summaryText = resultSummary(r); fillHead(job); }).catch(() => {});
    const placedSet = resultP.then((r) => (r.simulation && Array.isArray(r.simulation.bricks)
      ? new Set(r.simulation.bricks.filter((b) => b.placed).map((b) => b.id)) : null));
    body.replaceChildren(
      lazySection("Key figures", "kpis", async () => kpiTable(await resultP)),
      lazySection("Downloads", "downloads", async () => downloads(job, await resultP, await artifactsP)),
      lazySection("Site plan", "site", async () => { const [r, p] = await both; return sitePlan(planGeometry(p.document), r.plan || {}); }),
      lazySection("Wall elevations", "elevations", async () => { const [r, p] = await both; return elevations(planGeometry(p.document), r.plan || {}, await placedSet); }),
      lazySection("3D replay", "replay", async () => {
        const { view3d } = await import("./replay.js");
        return view3d(job, await resultP, await artifactsP);
      }),
      lazySection("Plots", "plots", async () => artifactImages(job, await artifactsP)),
      lazySection("Application program", "program", async () => programTable((await resultP).plan || {})),
    );
    const r = await resultP.catch(() => null);
    if (r && r.renders && r.renders.status !== "off") {
      body.insertBefore(lazySection("Renders", "renders", async () => artifactImages(job, await artifactsP, r.renders)), document.getElementById("program"));
    }
  };
  if (job.state === "succeeded") { await showResult(); return; }
  if (TERMINAL.has(job.state)) return;
  onLeave(streamEvents(`/v1/jobs/${id}/events`, async (ev, data) => {
    if (ev === "lost") { lost = true; fillHead(job); status.textContent = "connection lost"; }
    if (ev === "resumed") { lost = false; fillHead(job); status.textContent = "connection restored"; }
    if (ev === "job") { job = data; fillHead(data); }
    if (ev === "end") { job = await api(`/v1/jobs/${id}`); fillHead(job); if (job.state === "succeeded") showResult(); }
  }));
}
