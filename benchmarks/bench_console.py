"""Console page weight and time to first content over a throttled link (issue 16 item 11).

For the room and the house: a plan job (with site planning and plots) on a private
``wallbuilder serve``; then headless Chromium (Debian's, through Playwright) opens the job page
over Chromium's network emulation (CDP ``Network.emulateNetworkConditions``: 10 Mbit/s down,
5 Mbit/s up, 80 ms latency, cache off) and reports

- bytes over the wire (the responses' encoded length, i.e. after compression) and the bytes
  of the largest response,
- time to first content: navigation start to the first result section with data (the key
  figures table),
- time to all content: to the 3D replay's canvas and the program table.

Run against this checkout, or another one for a before/after (the service and the console come
from ``--source``; the benchmark itself and Playwright from here):

    .venv/bin/python benchmarks/bench_console.py                       # this tree
    .venv/bin/python benchmarks/bench_console.py --source /path/to/old  # e.g. main before

Takes about two minutes (the house's plan job dominates). Figures are noisy on a shared machine.
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx

ROOT = Path(__file__).resolve().parents[1]
PLANS = {"room": ROOT / "data" / "walls" / "room.json", "house": ROOT / "data" / "walls" / "house.json"}
CHROMIUM = "/usr/bin/chromium"
LINK = {"offline": False, "latency": 80, "downloadThroughput": 10e6 / 8, "uploadThroughput": 5e6 / 8}  # [ms], [B/s]


def _free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _run(source: Path, env: dict, *args: str, **kw) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", "from service.cli import main; main()", *args], env=env, cwd=source,
                          check=True, capture_output=True, text=True, **kw)


def _serve(source: Path, tmp: Path):
    env = {**os.environ, "PYTHONPATH": str(source), "DATABASE_URL": f"sqlite:///{tmp / 'wb.db'}",
           "WALLBUILDER_VAR_DIR": str(tmp / "var"), "WALLBUILDER_RATE_LIMIT": "0", "WALLBUILDER_WORKERS": "1"}
    _run(source, env, "db", "upgrade")
    _run(source, env, "materials", "load")
    out = _run(source, env, "keys", "create", "--tenant", "bench").stdout.split()
    key = next(w for w in out if w.startswith("wb_"))
    port = _free_port()
    proc = subprocess.Popen([sys.executable, "-c", "from service.cli import main; main()", "serve", "--host", "127.0.0.1",
                             "--port", str(port), "--log-level", "warning"], env=env, cwd=source,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    base = f"http://127.0.0.1:{port}"
    for _ in range(300):
        try:
            if httpx.get(base + "/v1/health", timeout=1).status_code == 200:
                return proc, base, key
        except httpx.HTTPError:
            pass
        time.sleep(0.1)
    proc.kill()
    raise RuntimeError("the service did not come up")


def _job(base: str, key: str, plan: Path) -> str:
    with httpx.Client(base_url=base, headers={"Authorization": f"Bearer {key}"}, timeout=60) as c:
        p = c.post("/v1/plans", content=plan.read_bytes(), headers={"Content-Type": "application/json"}).json()
        j = c.post("/v1/jobs", json={"plan_id": p["id"], "kind": "plan"}).json()
        for _ in range(6000):
            j = c.get(f"/v1/jobs/{j['id']}").json()
            if j["state"] in ("succeeded", "failed", "cancelled"):
                break
            time.sleep(0.1)
        if j["state"] != "succeeded":
            raise RuntimeError(f"job {j['id']} {j['state']}: {j.get('error')}")
        return j["id"]


def _measure(browser, base: str, key: str, job_id: str) -> dict:
    ctx = browser.new_context(viewport={"width": 1440, "height": 900})
    page = ctx.new_page()
    page.set_default_timeout(180_000)
    page.goto(base + "/")
    page.evaluate(f"k => sessionStorage.setItem('wallbuilder.apiKey', k)", key)
    cdp = ctx.new_cdp_session(page)
    cdp.send("Network.enable")
    cdp.send("Network.setCacheDisabled", {"cacheDisabled": True})
    cdp.send("Network.emulateNetworkConditions", LINK)
    sizes: dict[str, float] = {}
    urls: dict[str, str] = {}
    cdp.on("Network.responseReceived", lambda e: urls.__setitem__(e["requestId"], e["response"]["url"]))
    cdp.on("Network.loadingFinished", lambda e: sizes.__setitem__(e["requestId"], e["encodedDataLength"]))
    t0 = time.perf_counter()
    page.goto(f"{base}/#/jobs/{job_id}")
    page.wait_for_selector("table.kpi")
    first = time.perf_counter() - t0
    page.wait_for_selector("canvas.view3d")
    page.wait_for_selector(".program li, .program table")
    page.wait_for_load_state("networkidle")
    done = time.perf_counter() - t0
    biggest = max(sizes, key=sizes.get) if sizes else None
    out = {"bytes": sum(sizes.values()), "requests": len(sizes), "largest": sizes.get(biggest, 0),
           "largest_url": urls.get(biggest, "?").split("/v1/")[-1][:50], "first_content_s": first, "all_content_s": done}
    ctx.close()
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--source", type=Path, default=ROOT, help="the checkout whose service and console are measured")
    ap.add_argument("--plans", nargs="*", default=list(PLANS), choices=list(PLANS))
    args = ap.parse_args()
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory() as tmp:
        proc, base, key = _serve(args.source.resolve(), Path(tmp))
        try:
            jobs = {name: _job(base, key, PLANS[name]) for name in args.plans}
            with sync_playwright() as p:
                b = p.chromium.launch(executable_path=CHROMIUM, args=["--headless=new", "--no-sandbox", "--use-angle=swiftshader",
                                                                       "--enable-unsafe-swiftshader"])
                print(f"source {args.source}; link 10 Mbit/s down, 80 ms latency, no cache")
                print(f"{'page':8s} {'MB on wire':>10s} {'requests':>8s} {'largest MB':>10s} {'first content s':>15s} {'all s':>7s}  largest")
                for name, jid in jobs.items():
                    m = _measure(b, base, key, jid)
                    print(f"{name:8s} {m['bytes'] / 1e6:10.2f} {m['requests']:8d} {m['largest'] / 1e6:10.2f} "
                          f"{m['first_content_s']:15.1f} {m['all_content_s']:7.1f}  {m['largest_url']}")
                b.close()
        finally:
            proc.terminate()
            try:
                proc.wait(10)
            except subprocess.TimeoutExpired:
                proc.kill()


if __name__ == "__main__":
    main()
