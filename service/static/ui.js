// DOM and formatting helpers of the console, and the page frame (one page at a time).

export const view = document.getElementById("view");
let cleanups = []; // stream readers, viewers, timers of the current page

export function onLeave(fn) { cleanups.push(fn); }

export function h(tag, attrs = {}, ...children) {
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
export function s(tag, attrs = {}, ...children) {
  const el = document.createElementNS(SVGNS, tag);
  for (const [k, v] of Object.entries(attrs)) if (v !== undefined && v !== null) el.setAttribute(k, v);
  for (const c of children.flat()) if (c) el.append(c instanceof Node ? c : document.createTextNode(String(c)));
  return el;
}

// Toasts sit in the bottom-left corner, away from the page's buttons, and can be dismissed.
export function toast(msg, bad = false) {
  const t = h("div", { class: bad ? "bad" : "" }, h("span", {}, msg),
    h("button", { type: "button", class: "close", "aria-label": "dismiss", onclick: () => t.remove() }, "×"));
  document.getElementById("toast").append(t);
  setTimeout(() => t.remove(), 6000);
}

export function fmt(v, digits = 3) {
  if (v === null || v === undefined) return "–";
  if (typeof v === "number") {
    if (!Number.isFinite(v)) return "–";
    return Math.abs(v) >= 1000 ? v.toLocaleString("en", { maximumFractionDigits: 0 }) : v.toLocaleString("en", { maximumFractionDigits: digits });
  }
  return String(v);
}

/** Seconds as h:mm:ss (or m:ss.s below a minute when `fine`). */
export function hms(sec) {
  if (sec === null || sec === undefined || !Number.isFinite(sec)) return "–";
  const t = Math.max(0, Math.round(sec));
  const hh = Math.floor(t / 3600), mm = Math.floor((t % 3600) / 60), ss = t % 60;
  return `${hh}:${String(mm).padStart(2, "0")}:${String(ss).padStart(2, "0")}`;
}

export function when(iso) { return iso ? new Date(iso).toLocaleString() : "–"; }

export function duration(job) {
  if (!job.started_at) return null;
  const end = job.finished_at ? new Date(job.finished_at) : new Date();
  return (end - new Date(job.started_at)) / 1000;
}

export function setPage(title, ...nodes) {
  for (const c of cleanups) { try { c(); } catch { /* already closed */ } }
  cleanups = [];
  view.replaceChildren(h("h1", {}, title), ...nodes);
  document.title = `${title} · Wallbuilder`;
  view.focus({ preventScroll: true });
}

export function errorBox(err) {
  return h("p", { class: "err", role: "alert" }, `${err.message}${err.path ? ` (at ${err.path})` : ""}${err.code ? ` [${err.code}]` : ""}`);
}

// A card whose content arrives later: a placeholder with the section's title until then.
export function lazySection(title, id, fill) {
  const body = h("div", { class: "placeholder", "aria-busy": "true" }, h("p", { class: "muted" }, `Loading ${title.toLowerCase()}…`));
  const sec = h("section", { class: "card", id, "aria-labelledby": `${id}-h` }, h("h2", { id: `${id}-h` }, title), body);
  Promise.resolve().then(fill).then((node) => { body.replaceWith(node); }).catch((err) => { body.replaceWith(errorBox(err)); });
  return sec;
}
