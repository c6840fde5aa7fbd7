"""KPIs of a site result, the cross-site summary (JSON, CSV) and the sweep plot.

One function, :func:`site_kpis`, defines every KPI; the report, the summary files and the
printed table all read it, so they always agree with ``result.json``.
"""
from __future__ import annotations

import csv
import io
import json
from pathlib import Path
from typing import Any, Iterable

KPI_COLUMNS = [
    ("bricks_planned", "bricks planned", ""),
    ("bricks_placed", "bricks placed", ""),
    ("stations", "stations", ""),
    ("route_length_m", "route length", "m"),
    ("sim_time_s", "total time (simulated)", "s"),
    ("bricks_per_hour", "bricks per hour", "1/h"),
    ("cycle_time_mean_s", "cycle time mean", "s"),
    ("cycle_time_p95_s", "cycle time p95", "s"),
    ("placement_error_max_mm", "placement error max", "mm"),
    ("placement_error_p95_mm", "placement error p95", "mm"),
    ("arm_positioning_error_max_mm", "arm positioning error max", "mm"),
    ("path_error_max_mm", "path error max", "mm"),
    ("faults", "faults", ""),
    ("wall_time_s", "wall time", "s"),
    ("peak_rss_mb", "worker peak RSS", "MiB"),
]


def _get(d: dict | None, *keys, default=None):
    for k in keys:
        if not isinstance(d, dict) or k not in d:
            return default
        d = d[k]
    return d


def _sum(values: Iterable[float | None]) -> float | None:
    vals = [v for v in values if v is not None]
    return float(sum(vals)) if vals else None


def _max(values: Iterable[float | None]) -> float | None:
    vals = [v for v in values if v is not None]
    return float(max(vals)) if vals else None


def site_kpis(result: dict[str, Any]) -> dict[str, Any]:
    """The KPIs of one site result (all its plans together). Missing figures are ``None``."""
    plans = result.get("plans", [])
    outs = [p.get("plan_output") or {} for p in plans]
    sims = [p.get("simulation") for p in plans if p.get("simulation")]
    planned = _sum(len(o.get("bricks", [])) for o in outs)
    kpis: dict[str, Any] = {
        "bricks_planned": int(planned) if planned is not None else 0,
        "stations": int(sum(len(o.get("stations", []) or []) for o in outs)),
        "route_length_m": _sum(sum(r.get("length", 0.0) for r in (o.get("routes") or [])) for o in outs),
        "bricks_placed": None, "sim_time_s": None, "bricks_per_hour": None,
        "cycle_time_mean_s": None, "cycle_time_p95_s": None,
        "placement_error_max_mm": None, "placement_error_p95_mm": None,
        "arm_positioning_error_max_mm": None, "path_error_max_mm": None, "faults": 0,
    }
    if sims:
        placed = _sum(s.get("bricks_placed") for s in sims)
        sim_time = _sum(s.get("sim_time_s") for s in sims)
        kpis.update(
            bricks_placed=int(placed or 0),
            sim_time_s=sim_time,
            bricks_per_hour=(placed / sim_time * 3600.0) if placed and sim_time else 0.0,
            cycle_time_mean_s=_weighted_mean(sims),
            cycle_time_p95_s=_max(_get(s, "cycle_time_s", "p95") for s in sims),
            placement_error_max_mm=_max(_get(s, "placement_error_mm", "max") for s in sims),
            placement_error_p95_mm=_max(_get(s, "placement_error_mm", "p95") for s in sims),
            arm_positioning_error_max_mm=_max(_get(s, "arm_positioning_error_mm", "max") for s in sims),
            path_error_max_mm=_max(_get(s, "path_error_mm", "max") for s in sims),
            faults=int(sum(len(s.get("faults") or []) for s in sims)),
        )
    kpis["wall_time_s"] = result.get("wall_time_s")
    kpis["peak_rss_mb"] = _get(result, "worker", "peak_rss_mb")
    return kpis


def _weighted_mean(sims: list[dict]) -> float | None:
    num = den = 0.0
    for s in sims:
        m, n = _get(s, "cycle_time_s", "mean"), s.get("bricks_placed") or 0
        if m is not None and n:
            num += m * n
            den += n
    return num / den if den else None


def summary_row(result: dict[str, Any]) -> dict[str, Any]:
    """One row of summary.json / summary.csv for a finished site point."""
    return {"site": result["site"], "key": result["key"], "status": "succeeded",
            **{f"sweep.{k}": v for k, v in (result.get("sweep") or {}).items()},
            **site_kpis(result)}


def write_summary(rows: list[dict[str, Any]], out_dir: Path) -> tuple[Path, Path]:
    """Write summary.json and summary.csv (one row per site and sweep point)."""
    out_dir = Path(out_dir)
    jpath, cpath = out_dir / "summary.json", out_dir / "summary.csv"
    rows = sorted(rows, key=lambda r: r["key"])
    jpath.write_text(json.dumps({"schema": "wallbuilder/batch-summary@1", "sites": rows}, indent=1), encoding="utf-8")
    columns: list[str] = []
    for r in rows:
        columns.extend(k for k in r if k not in columns and k != "error")
    if any("error" in r for r in rows):
        columns.append("error")
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=columns, extrasaction="ignore")
    writer.writeheader()
    for r in rows:
        writer.writerow({k: ("" if r.get(k) is None else r.get(k)) for k in columns})
    cpath.write_text(buf.getvalue(), encoding="utf-8")
    return jpath, cpath


def write_sweep_plot(rows: list[dict[str, Any]], out_dir: Path) -> Path | None:
    """Throughput (bricks per hour) against accuracy (placement error p95) over the sweep."""
    pts = [r for r in rows if r.get("status") == "succeeded" and r.get("bricks_per_hour") is not None
           and r.get("placement_error_p95_mm") is not None]
    if not pts:
        return None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for r in pts:
        ax.scatter(r["placement_error_p95_mm"], r["bricks_per_hour"], color="tab:blue")
        label = ", ".join(f"{k.split('.', 1)[1]}={v}" for k, v in r.items() if k.startswith("sweep.")) or r["site"]
        ax.annotate(f"{r['site']}: {label}", (r["placement_error_p95_mm"], r["bricks_per_hour"]),
                    fontsize=7, xytext=(3, 3), textcoords="offset points")
    ax.set_xlabel("placement error p95 [mm]")
    ax.set_ylabel("bricks per hour [1/h]")
    ax.set_title("Throughput against accuracy over the sweep")
    ax.grid(alpha=0.3)
    path = Path(out_dir) / "sweep.png"
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
