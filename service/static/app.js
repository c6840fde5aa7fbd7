// Wallbuilder operator console: a small single-page app over the public /v1 API only.
// Modules: api.js (API, connection, event streams), ui.js (DOM helpers), plans.js, jobs.js (job
// page), drawings.js (site plan, elevations), program.js (program, downloads), replay.js (3D).
import { KEY, api, apiKey, connection, onConnection, refreshHealth } from "./api.js";
import { h, setPage, errorBox } from "./ui.js";
import { renderPlans } from "./plans.js";
import { renderJobs, renderJob } from "./jobs.js";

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
        route(); // the page that was asked for: a deep link survives signing in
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

// ---------------------------------------------------------------------------- connection

const banner = document.getElementById("banner");
const who = document.getElementById("who");
onConnection((c) => {
  banner.hidden = c.up;
  if (!c.up) banner.textContent = `The service cannot be reached. Retrying${c.retryIn ? ` every ${Math.round(c.retryIn)} s` : ""}…`;
  who.textContent = c.up ? (c.health ? `service ${c.health.version} · ${c.health.status}` : "") : "service · unreachable";
  who.dataset.health = c.up ? (c.health?.status || "") : "down";
});
refreshHealth();
setInterval(refreshHealth, 30000);

// ---------------------------------------------------------------------------- router

function go(hash) {
  if (location.hash === hash) route();
  else location.hash = hash;
}

async function route() {
  const hash = location.hash || "#/plans";
  document.querySelectorAll("[data-nav]").forEach((a) => {
    if (hash.startsWith(`#/${a.dataset.nav}`)) a.setAttribute("aria-current", "page"); else a.removeAttribute("aria-current");
  });
  const signout = document.getElementById("signout");
  if (!apiKey()) { signout.hidden = true; renderLogin(); return; }
  signout.hidden = false;
  try {
    if (hash.startsWith("#/jobs/")) await renderJob(decodeURIComponent(hash.slice(7)));
    else if (hash.startsWith("#/jobs")) await renderJobs(new URLSearchParams(hash.split("?")[1] || "").get("plan"));
    else await renderPlans();
  } catch (err) {
    if (err.status === 401) renderLogin("Your API key was refused; sign in again.");
    else setPage("Error", errorBox(err));
  }
}

document.getElementById("signout").addEventListener("click", () => { sessionStorage.removeItem(KEY); go("#/plans"); });
window.addEventListener("hashchange", route);
route();
