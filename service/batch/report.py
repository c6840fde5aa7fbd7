"""A site's self-contained HTML report (no external assets: SVG inline, plots as data URIs).

Contents: the site plan (walls, pallets, stations, routes, reflectors), wall elevations coloured
by build order, the KPI table (from :func:`service.batch.summary.site_kpis`, the same numbers as
``result.json``), the job's plots (joint position and speed, following error, placement
error), the placement-error and cycle-time distributions of simulated runs, and the renders:
the job's PNG frames of the build (``render_NN.png``, :mod:`service.jobs.render`), or why there
are none ("no OpenGL backend: renders skipped" when the job's process had no renderer).
"""
from __future__ import annotations

import base64
import html
import io
import math
from pathlib import Path
from typing import Any

from service.batch.summary import KPI_COLUMNS, site_kpis
from service.jobs.render import is_render

_CSS = """
body{font:14px/1.45 system-ui,sans-serif;margin:24px auto;max-width:1100px;color:#1d2330;padding:0 16px}
h1{font-size:22px}h2{font-size:17px;margin-top:28px;border-bottom:1px solid #ccd;padding-bottom:4px}
table{border-collapse:collapse}td,th{padding:3px 10px;border-bottom:1px solid #e3e5ea;text-align:left}
td.num{text-align:right;font-variant-numeric:tabular-nums}svg{background:#fafbfc;border:1px solid #dde}
.err{color:#a40000}.muted{color:#667}figure{margin:8px 0}figcaption{font-size:12px;color:#556}
.renders{display:flex;flex-wrap:wrap;gap:8px}.renders figure{margin:0}
"""


def _fmt(v: Any) -> str:
    if v is None:
        return "–"
    if isinstance(v, float):
        if not math.isfinite(v):
            return str(v)
        return f"{v:,.3f}" if abs(v) < 1000 else f"{v:,.0f}"
    return html.escape(str(v))


def _png_data_uri(fig) -> str:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90)
    import matplotlib.pyplot as plt

    plt.close(fig)
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode("ascii")


def _site_svg(entry: dict[str, Any], width_px: int = 760) -> str:
    """Plan view in the site frame (x right, y up), metres scaled to pixels."""
    out = entry.get("plan_output") or {}
    walls = entry.get("walls") or []
    pts: list[tuple[float, float]] = []
    for w in walls:
        pts += [tuple(w["start"]), tuple(w["end"])]
    for key in ("pallets", "stations"):
        pts += [(p["x"], p["y"]) for p in out.get(key) or []]
    pts += [tuple(r[:2]) for r in entry.get("reflectors") or []]
    if not pts:
        return "<p class='muted'>no geometry</p>"
    xs, ys = [p[0] for p in pts], [p[1] for p in pts]
    pad = 1.0
    x0, x1, y0, y1 = min(xs) - pad, max(xs) + pad, min(ys) - pad, max(ys) + pad
    s = width_px / max(x1 - x0, 1e-6)
    h_px = max(120, int((y1 - y0) * s))

    def X(x): return (x - x0) * s
    def Y(y): return (y1 - y) * s

    parts = [f"<svg role='img' aria-label='site plan' width='{width_px}' height='{h_px}' "
             f"viewBox='0 0 {width_px} {h_px}' xmlns='http://www.w3.org/2000/svg'>"]
    for w in walls:
        parts.append(f"<line x1='{X(w['start'][0]):.1f}' y1='{Y(w['start'][1]):.1f}' x2='{X(w['end'][0]):.1f}' "
                     f"y2='{Y(w['end'][1]):.1f}' stroke='#8a3b1c' stroke-width='{max(2.0, w.get('thickness', 0.1) * s):.1f}'>"
                     f"<title>{html.escape(w['id'])}</title></line>")
    for r in out.get("routes") or []:
        for seg in r.get("segments") or []:
            parts.append(f"<line x1='{X(seg['start'][0]):.1f}' y1='{Y(seg['start'][1]):.1f}' x2='{X(seg['end'][0]):.1f}' "
                         f"y2='{Y(seg['end'][1]):.1f}' stroke='#1f6fd1' stroke-width='1.5' stroke-dasharray='5 3'/>")
    for p in out.get("pallets") or []:
        L, W = p.get("length", 1.2), p.get("width", 0.8)
        parts.append(f"<rect x='{X(p['x']) - L * s / 2:.1f}' y='{Y(p['y']) - W * s / 2:.1f}' width='{L * s:.1f}' "
                     f"height='{W * s:.1f}' fill='#e0b060' stroke='#7a5a10' "
                     f"transform='rotate({-math.degrees(p.get('yaw', 0.0)):.1f} {X(p['x']):.1f} {Y(p['y']):.1f})'>"
                     f"<title>{html.escape(str(p['id']))}</title></rect>")
    for st in out.get("stations") or []:
        cx, cy, yaw = X(st["x"]), Y(st["y"]), st.get("yaw", 0.0)
        parts.append(f"<circle cx='{cx:.1f}' cy='{cy:.1f}' r='5' fill='#2a9d4b'><title>{html.escape(st['id'])}: "
                     f"{len(st.get('bricks', []))} bricks</title></circle>"
                     f"<line x1='{cx:.1f}' y1='{cy:.1f}' x2='{cx + 12 * math.cos(yaw):.1f}' "
                     f"y2='{cy - 12 * math.sin(yaw):.1f}' stroke='#2a9d4b' stroke-width='2'/>"
                     f"<text x='{cx + 6:.1f}' y='{cy - 6:.1f}' font-size='10'>{html.escape(st['id'])}</text>")
    for i, r in enumerate(entry.get("reflectors") or []):
        parts.append(f"<path d='M{X(r[0]):.1f},{Y(r[1]) - 7:.1f} l6,11 h-12 z' fill='#c0392b'>"
                     f"<title>reflector {i + 1}</title></path>")
    parts.append("</svg>")
    return "".join(parts)


def _elevation_svgs(entry: dict[str, Any], width_px: int = 760) -> str:
    """One elevation per wall: bricks at (distance along the wall, height), coloured by build order."""
    import matplotlib

    cmap = matplotlib.colormaps["viridis"]
    out = entry.get("plan_output") or {}
    bricks = out.get("bricks") or []
    nseq = max((b.get("seq", 0) for b in bricks), default=0) or 1
    blocks = []
    for w in entry.get("walls") or []:
        sx, sy = w["start"]
        ex, ey = w["end"]
        L = math.hypot(ex - sx, ey - sy) or 1.0
        ux, uy = (ex - sx) / L, (ey - sy) / L
        mine = [b for b in bricks if b.get("wall") == w["id"]]
        if not mine:
            continue
        ch = w.get("course_height", 0.075)
        H = max(w.get("height", 1.0), max(b["z"] for b in mine) + ch)
        s = width_px / (L + 0.4)
        h_px = int(H * s) + 20
        parts = [f"<figure><svg role='img' aria-label='elevation of wall {html.escape(w['id'])}' width='{width_px}' "
                 f"height='{h_px}' viewBox='0 0 {width_px} {h_px}' xmlns='http://www.w3.org/2000/svg'>"]
        for b in mine:
            along = (b["x"] - sx) * ux + (b["y"] - sy) * uy
            bl = b.get("length", 0.2)
            if abs(math.cos(b.get("yaw", 0.0) - math.atan2(uy, ux))) < 0.5:  # a header seen end-on
                bl = w.get("thickness", bl)
            r, g, bb, _ = cmap(b.get("seq", 0) / nseq)
            parts.append(f"<rect x='{(along - bl / 2 + 0.2) * s:.1f}' y='{h_px - 10 - (b['z'] + ch / 2 - w.get('base_z', 0.0)) * s:.1f}' "
                         f"width='{max(bl * s - 0.6, 0.5):.1f}' height='{max(ch * s - 0.6, 0.5):.1f}' "
                         f"fill='rgb({int(r * 255)},{int(g * 255)},{int(bb * 255)})'><title>{html.escape(b['id'])} "
                         f"seq {b.get('seq')}</title></rect>")
        for li in out.get("lintels") or []:
            if li.get("wall") != w["id"]:
                continue
            along = (li["x"] - sx) * ux + (li["y"] - sy) * uy
            parts.append(f"<rect x='{(along - li['length'] / 2 + 0.2) * s:.1f}' "
                         f"y='{h_px - 10 - (li['z'] - w.get('base_z', 0.0) + li.get('height', 0.065) / 2) * s:.1f}' "
                         f"width='{li['length'] * s:.1f}' height='{li.get('height', 0.065) * s:.1f}' fill='#555'>"
                         f"<title>lintel {html.escape(str(li['id']))}</title></rect>")
        parts.append(f"</svg><figcaption>Wall {html.escape(w['id'])}: {len(mine)} bricks, colour = build order "
                     f"(dark first, yellow last)</figcaption></figure>")
        blocks.append("".join(parts))
    return "".join(blocks) or "<p class='muted'>no bricks</p>"


def _placement_intervals(bricks: list[dict[str, Any]]) -> list[float]:
    """Cycle times as the intervals between consecutive placements at one station [s]."""
    out, last = [], {}
    for b in sorted((b for b in bricks if b.get("placed") and b.get("time_s") is not None), key=lambda b: b["time_s"]):
        st = b.get("station")
        if st in last:
            out.append(b["time_s"] - last[st])
        last[st] = b["time_s"]
    return out


def _plots(entry: dict[str, Any], images: list[tuple[str, bytes]] | None = None) -> str:
    """The job's plots (joint position and speed over time, following error, placement-error
    histogram), then the distributions over the placed bricks."""
    sim = entry.get("simulation") or {}
    figs = [("data:image/png;base64," + base64.b64encode(data).decode("ascii"), name.removesuffix(".png").replace("_", " "))
            for name, data in (images or []) if not is_render(name)]
    errs = [b.get("error_mm") for b in sim.get("bricks") or [] if b.get("placed") and b.get("error_mm") is not None]
    cycles = _placement_intervals(sim.get("bricks") or [])
    if errs or cycles:  # pyplot only for a figure to draw (a plan-only report does without its import)
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(1, 2, figsize=(10, 3.0))
        if errs:
            axes[0].hist(errs, bins=30, color="tab:blue")
        axes[0].set_title("placement error [mm]")
        if cycles:
            axes[1].hist(cycles, bins=30, color="tab:green")
        axes[1].set_title("cycle time: interval between placements [s]")
        fig.tight_layout()
        figs.append((_png_data_uri(fig), "Distributions over the placed bricks"))
    if not figs:
        return "<p class='muted'>No simulation in this result (a plan-only run).</p>"
    return "".join(f"<figure><img alt='{html.escape(c)}' src='{u}'><figcaption>{html.escape(c)}</figcaption></figure>"
                   for u, c in figs)


def _renders(entry: dict[str, Any], images: list[tuple[str, bytes]] | None = None) -> str:
    """The job's frames of the build in the order taken, or why there are none."""
    meta = entry.get("renders")
    if not entry.get("simulation"):
        return "<p class='muted'>No simulation in this result (a plan-only run): no renders.</p>"
    if not isinstance(meta, dict):
        return "<p class='muted'>No renders in this result.</p>"
    data = {name: png for name, png in (images or []) if is_render(name)}
    if meta.get("status") == "no_backend":
        return ("<p class='err' data-renders='skipped'>no OpenGL backend: renders skipped</p>"
                f"<p class='muted'>{html.escape(str(meta.get('reason') or ''))}</p>")
    if meta.get("status") == "off":
        return "<p class='muted' data-renders='off'>Renders off (render_every 0).</p>"
    figs = []
    for f in meta.get("frames") or []:
        png = data.get(f.get("name"))
        if png is None:
            continue
        t = f.get("sim_time_s")
        when = f"t = {t:.1f} s" if isinstance(t, (int, float)) else ""
        n = f.get("bricks")
        caption = (f"end of the run ({when})" if f.get("end") else
                   f"after brick {f.get('brick')} ({n} brick{'' if n == 1 else 's'} built, {when})")
        uri = "data:image/png;base64," + base64.b64encode(png).decode("ascii")
        figs.append(f"<figure class='render'><img alt='{html.escape(caption)}' src='{uri}'>"
                    f"<figcaption>{html.escape(caption)}</figcaption></figure>")
    size = meta.get("size") or []
    head = (f"<p class='muted'>{len(figs)} frames, {html.escape(str(meta.get('backend')))}, "
            f"{'x'.join(str(v) for v in size)} px (height x width), one every "
            f"{_fmt(meta.get('interval_bricks', meta.get('every')))} brick(s) and the end of the run</p>")
    tail = f"<p class='err'>{html.escape(str(meta['reason']))}</p>" if meta.get("reason") else ""
    if not figs:
        return tail or "<p class='muted'>No frames were rendered.</p>"
    return head + "<div class='renders'>" + "".join(figs) + "</div>" + tail


def render_report(result: dict[str, Any], images: dict[str, list[tuple[str, bytes]]] | None = None) -> str:
    """The report's HTML text; ``images``: the PNG plots of each plan's job, by job id."""
    kpis = site_kpis(result)
    title = f"Wallbuilder site report: {result['site']}"
    rows = "".join(f"<tr><th scope='row'>{html.escape(label)}{' [' + unit + ']' if unit else ''}</th>"
                   f"<td class='num' data-kpi='{key}'>{_fmt(kpis.get(key))}</td></tr>"
                   for key, label, unit in KPI_COLUMNS)
    opts = "".join(f"<tr><th scope='row'>{html.escape(k)}</th><td>{_fmt(v)}</td></tr>"
                   for k, v in (result.get("options") or {}).items())
    body = [f"<h1>{html.escape(title)}</h1>",
            f"<p class='muted'>site file {html.escape(result.get('site_file', ''))}</p>",
            "<h2>Key figures</h2>", f"<table class='kpi'>{rows}</table>",
            "<h2>Run options</h2>", f"<table>{opts}</table>"]
    for entry in result.get("plans", []):
        sim = entry.get("simulation") or {}
        body.append(f"<h2>Plan {html.escape(str(entry.get('name') or entry.get('plan')))}</h2>")
        for w in entry.get("import_warnings") or []:
            body.append(f"<p class='err'>import: {html.escape(str(w))}</p>")
        for w in (entry.get("plan_output") or {}).get("warnings") or []:
            body.append(f"<p class='err'>plan: {html.escape(str(w))}</p>")
        body.append("<h3>Site plan</h3>" + _site_svg(entry))
        body.append("<h3>Wall elevations</h3>" + _elevation_svgs(entry))
        body.append("<h3>Simulation</h3>" + _plots(entry, (images or {}).get(entry.get("job"), [])))
        body.append("<h3>Renders</h3>" + _renders(entry, (images or {}).get(entry.get("job"), [])))
        faults = sim.get("faults") or []
        if faults:
            body.append("<h3>Faults</h3><ul>" + "".join(f"<li class='err'>{html.escape(str(f))}</li>" for f in faults) + "</ul>")
    return (f"<!doctype html><html lang='en'><head><meta charset='utf-8'><title>{html.escape(title)}</title>"
            f"<meta name='viewport' content='width=device-width,initial-scale=1'><style>{_CSS}</style></head>"
            f"<body>{''.join(body)}</body></html>")


def write_report(result: dict[str, Any], path: Path, images: dict[str, list[tuple[str, bytes]]] | None = None) -> Path:
    path = Path(path)
    path.write_text(render_report(result, images), encoding="utf-8")
    return path
