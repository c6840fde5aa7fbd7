// The plans page: upload (errors marked at their field), start a job, the stored plans (delete asks first).
import { api } from "./api.js";
import { h, fmt, when, setPage, errorBox, toast } from "./ui.js";
import { rememberPlans } from "./jobs.js";

/** "walls[1].openings[1].width" -> "wall E, opening BAD" from the document's ids (or ""). */
export function pathNames(doc, path) {
  if (!doc || !path) return "";
  const names = [];
  let node = doc;
  const re = /([A-Za-z_]+)|\[(\d+)\]/g;
  let m, key = null;
  while ((m = re.exec(path))) {
    if (m[1] !== undefined) { key = m[1]; node = node && typeof node === "object" ? node[key] : undefined; }
    else {
      node = Array.isArray(node) ? node[Number(m[2])] : undefined;
      if (node && typeof node === "object" && node.id !== undefined && key) {
        const word = { walls: "wall", openings: "opening", obstacles: "obstacle", pallets: "pallet", reflectors: "reflector" }[key] || key.replace(/s$/, "");
        names.push(`${word} ${node.id}`);
      }
    }
  }
  return names.join(", ");
}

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
  let target = -1, best = -1;
  if (badPath) lines.forEach(([p], i) => {
    if ((badPath === p || badPath.startsWith(p + ".") || badPath.startsWith(p + "[")) && p.length > best) { best = p.length; target = i; }
  });
  const pre = h("pre", { class: "doc", "aria-label": "uploaded plan", tabindex: "0" });
  let mark = null;
  const names = pathNames(doc, badPath);
  lines.forEach(([p, text], i) => {
    const line = h("span", { class: i === target ? "bad" : "", "data-path": p }, text + "\n");
    pre.append(line);
    if (i === target) { mark = line; pre.append(h("span", { class: "note", role: "alert", "data-error-path": badPath }, `  ↑ ${names ? names + ": " : ""}${badPath}: ${message}`)); }
  });
  // scroll the preview (only the preview) to the bad line once it is on the page
  if (mark) requestAnimationFrame(() => { pre.scrollTop = Math.max(0, mark.offsetTop - pre.offsetTop - pre.clientHeight / 3); });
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
    let doc = null;
    if (file.name.toLowerCase().endsWith(".json") && err.path) { try { doc = JSON.parse(await file.text()); } catch { /* not JSON */ } }
    const names = pathNames(doc, err.path);
    const nodes = [h("p", { class: "err", role: "alert" }, `${names ? names + ": " : ""}${err.path ? err.path + ": " : ""}${err.message}${err.code ? ` [${err.code}]` : ""}`)];
    if (doc) nodes.push(docPreview(doc, err.path, err.message));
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
  const simOnly = h("fieldset", { class: "sim-only" }, h("legend", {}, "Simulation"),
    h("label", { for: "job-drive" }, "Drive preset", drive), h("label", { for: "job-profile" }, "Profile type", profile),
    h("label", { for: "job-speed" }, "Speed scale (of the joint limits)", speed),
    h("label", { for: "job-max-bricks" }, "Bricks to simulate", limit),
    h("label", { for: "job-renders", class: "check" }, renders, " Render frames of the build (needs an OpenGL backend on the server)"));
  const syncKind = () => { simOnly.hidden = kind.value !== "simulate"; };
  kind.addEventListener("change", syncKind);
  syncKind();
  const form = h("form", {
    class: "card", "aria-label": "start a job", onsubmit: async (ev) => {
      ev.preventDefault();
      const options = kind.value === "simulate"
        ? { drive: drive.value, trace: true, params: { transfer_profile: profile.value, transfer_speed: Number(speed.value) } } : {};
      if (kind.value === "simulate" && limit.value) options.max_bricks = Number(limit.value);
      if (kind.value === "simulate" && renders.checked) options.render_every = 1;
      try {
        const job = await api("/v1/jobs", { method: "POST", body: { plan_id: plan.value, kind: kind.value, options } });
        location.hash = `#/jobs/${job.id}`;
      } catch (err) { out.replaceChildren(errorBox(err)); }
    },
  },
    h("h2", {}, "Start a job"),
    h("label", { for: "job-plan" }, "Plan", plan), h("label", { for: "job-kind" }, "Kind", kind), simOnly, h("div", {}, start), out);
  form.setPlans = (plans, selected) => {
    const keep = selected || plan.value;
    plan.replaceChildren(...plans.map((p) => h("option", { value: p.id }, `${p.name} (${p.id.slice(0, 8)})`)));
    if (plans.some((p) => p.id === keep)) plan.value = keep;
    start.disabled = !plans.length;
  };
  return form;
}

// Ask before deleting: say how many jobs and results the plan has, and that they are kept.
async function confirmDelete(p) {
  const [all, done] = await Promise.all([api(`/v1/jobs?plan_id=${p.id}&limit=1`), api(`/v1/jobs?plan_id=${p.id}&state=succeeded&limit=1`)]);
  const jobs = all.total, results = done.total;
  return new Promise((resolve) => {
    const dlg = h("dialog", { class: "confirm", "aria-labelledby": "confirm-title", id: "confirm-delete" });
    const close = (v) => { dlg.close(); dlg.remove(); resolve(v); };
    const what = jobs
      ? `It has ${jobs} job${jobs === 1 ? "" : "s"}, ${results} with results. They are kept: the plan is archived (hidden from this list, no new jobs) and its jobs, results and files stay readable.`
      : "It has no jobs: the plan is deleted for good.";
    dlg.append(h("h2", { id: "confirm-title" }, `${jobs ? "Archive" : "Delete"} plan “${p.name}”?`), h("p", { id: "confirm-what" }, what),
      h("div", { class: "tools" },
        h("button", { type: "button", class: "danger", id: "confirm-yes", onclick: () => close(true) }, jobs ? "Archive plan" : "Delete plan"),
        h("button", { type: "button", id: "confirm-no", onclick: () => close(false) }, "Keep it")));
    dlg.addEventListener("cancel", () => close(false));
    document.body.append(dlg);
    dlg.showModal();
    dlg.querySelector("#confirm-no").focus();
  });
}

function plansTable(plans, refresh) {
  if (!plans.length) return h("p", { class: "muted" }, "No plans yet.");
  return h("table", { "aria-label": "plans" },
    h("thead", {}, h("tr", {}, ["Name", "Format", "Summary", "Stored", "Actions"].map((t) => h("th", { scope: "col" }, t)))),
    h("tbody", {}, plans.map((p) => h("tr", { "data-plan": p.id },
      h("td", {}, h("a", { href: `#/jobs?plan=${p.id}` }, p.name)), h("td", {}, p.source_format),
      h("td", {}, Object.entries(p.summary || {}).filter(([, v]) => typeof v !== "object").map(([k, v]) => `${k.replace(/_/g, " ")}: ${fmt(v)}`).join(", ")),
      h("td", {}, when(p.created_at)),
      h("td", {}, h("button", {
        type: "button", "aria-label": `delete plan ${p.name}`, onclick: async () => {
          try {
            if (!(await confirmDelete(p))) return;
            const r = await api(`/v1/plans/${p.id}`, { method: "DELETE" });
            toast(r && r.outcome === "archived" ? `Plan ${p.name} archived; its ${r.jobs} jobs and ${r.results} results are kept` : `Plan ${p.name} deleted`);
            await refresh();
          } catch (err) { toast(err.message, true); }
        },
      }, "Delete"))))));
}

export async function renderPlans() {
  const out = h("div", { "aria-live": "polite" });
  const form = jobForm();
  const listBox = h("div", {});
  const refresh = async (selected) => {
    try {
      const plans = (await api("/v1/plans?limit=100")).items;
      rememberPlans(plans);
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
