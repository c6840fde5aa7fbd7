// The public /v1 API, the connection to the service and the jobs' event streams.
// The API key lives in sessionStorage (this browser tab's session), never in a cookie.

export const KEY = "wallbuilder.apiKey";

export class ApiError extends Error {
  constructor(status, body) {
    const e = (body && body.error) || {};
    super(e.message || `HTTP ${status}`);
    this.status = status;
    this.code = e.code || `http_${status}`;
    this.path = e.path || null;
  }
}

export function apiKey() { return sessionStorage.getItem(KEY); }

// --- connection state: a banner while the service cannot be reached -----------------------

const listeners = new Set();
export const connection = { up: true, health: null, retryIn: 0 };
let probe = null;

export function onConnection(fn) { listeners.add(fn); return () => listeners.delete(fn); }
function emit() { for (const fn of listeners) { try { fn(connection); } catch { /* a listener's own problem */ } } }

function markDown() {
  if (!connection.up) return;
  connection.up = false;
  emit();
  let delay = 1000;
  const again = async () => {
    try {
      const res = await fetch("/v1/health", { cache: "no-store" });
      if (res.ok) { connection.health = await res.json(); connection.up = true; probe = null; emit(); return; }
    } catch { /* still down */ }
    delay = Math.min(delay * 2, 10000);
    connection.retryIn = delay / 1000;
    emit();
    probe = setTimeout(again, delay);
  };
  connection.retryIn = 1;
  probe = setTimeout(again, delay);
}

/** Refresh the health indicator (on start, every 30 s, and when the service comes back). */
export async function refreshHealth() {
  try {
    const res = await fetch("/v1/health", { cache: "no-store" });
    connection.health = res.ok ? await res.json() : { status: `HTTP ${res.status}` };
    if (!connection.up && res.ok) connection.up = true;
    emit();
  } catch { markDown(); }
}

const UNREACHABLE = new Set([502, 503, 504]);

export async function api(path, { method = "GET", body, form, raw = false, signal } = {}) {
  const headers = { Authorization: `Bearer ${apiKey() || ""}` };
  let payload;
  if (form) payload = form;
  else if (body !== undefined) { headers["Content-Type"] = "application/json"; payload = JSON.stringify(body); }
  let res;
  try {
    res = await fetch(path, { method, headers, body: payload, signal });
  } catch (err) {
    if (err.name !== "AbortError") markDown();
    throw err.name === "AbortError" ? err : Object.assign(new Error("the service cannot be reached"), { code: "unreachable", status: 0 });
  }
  if (UNREACHABLE.has(res.status) && res.status !== 503) markDown();
  if (res.status === 401 && !path.endsWith("/v1/health")) sessionStorage.removeItem(KEY);
  if (!res.ok) {
    let data = null;
    try { data = await res.json(); } catch { /* not JSON */ }
    throw new ApiError(res.status, data);
  }
  if (raw) return res;
  if (res.status === 204) return null;
  return res.json();
}

/**
 * Server-sent events over fetch (EventSource cannot send the Authorization header), reconnecting
 * with backoff (0.5 s doubling to 10 s) when the stream breaks before its `end` event; the server
 * sends the job's current state first, so a reconnect resumes where it is.
 * onEvent(event, data) gets "job", "end", and "lost" / "resumed" for the connection.
 * Returns a function that closes the stream.
 */
export function streamEvents(path, onEvent) {
  const ctrl = new AbortController();
  let delay = 500, lost = false;
  (async () => {
    for (;;) {
      let ended = false;
      try {
        const res = await api(path, { raw: true, signal: ctrl.signal });
        if (lost) { lost = false; onEvent("resumed", {}); }
        delay = 500;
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
            if (event === "end") ended = true;
            if (data) { try { onEvent(event, JSON.parse(data)); } catch { /* ignore a bad frame */ } }
          }
        }
      } catch (err) {
        if (err.name === "AbortError") return;
        if (err instanceof ApiError && err.status >= 400 && err.status < 500) { onEvent("error", { message: err.message }); return; }
      }
      if (ended || ctrl.signal.aborted) return;
      if (!lost) { lost = true; onEvent("lost", {}); }
      await new Promise((r) => setTimeout(r, delay));
      delay = Math.min(delay * 2, 10000);
      if (ctrl.signal.aborted) return;
    }
  })();
  return () => ctrl.abort();
}
