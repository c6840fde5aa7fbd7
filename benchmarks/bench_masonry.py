"""Masonry figures of the example plans (issue 15): cuts, the smallest perpend lap and warnings.

For each plan in ``data/walls/`` (garden-wall, room, house) prints the number of cut pieces, the
smallest lap between the perpends of consecutive courses [mm] (EN 1996-1-1 8.1.4 asks for
max(0.4 x unit height, 40 mm)), the number of pieces under the brick's minimum cut, and the
number of layout warnings. The lap is measured here from the brick table alone, independently
of the layout's own lap check: in each run, leaf and course, the joint centres between
neighbouring units (bricks and lintels) and the unit faces at stop ends and reveals; for each of
them, the distance to the nearest joint centre of the course below, counted only where the course
below is solid there. Run: ``.venv/bin/python benchmarks/bench_masonry.py``.
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from kbts.catalog import Catalog  # noqa: E402
from kbts.layout import layout_plan  # noqa: E402
from kbts.spec import check_plan, parse_plan  # noqa: E402

PLANS = ("garden-wall", "room", "house")
TOL = 1e-6  # [m]


def _units(layout):
    """(run, course, s0, s1, o0, o1) rows of every brick and every course slot of a lintel."""
    t = layout.bricks
    rows = [np.column_stack((t.run, t.course, t.s0, t.s1, t.o0, t.o1))]
    for lt in layout.lintels:
        for k in range(lt.course, lt.course + lt.courses):
            rows.append(np.array([[lt.run, k, lt.s0, lt.s1, -lt.width / 2, lt.width / 2]]))
    return np.concatenate(rows)


def min_lap(layout, joint: float = 0.010) -> float:
    """Smallest perpend lap of the layout [m] (see the module docstring); inf if none."""
    u = _units(layout)
    gaps: dict[int, list] = {}
    for m in layout.masonry.get("movement_joints", []):
        if m.get("laid"):
            gaps.setdefault(m["run"], []).extend((a, m["width"]) for a in m["at"])
    best = np.inf
    for r in np.unique(u[:, 0]):
        ur = u[u[:, 0] == r]
        for k in np.unique(ur[:, 1]):
            if k <= 1:
                continue
            cur = ur[ur[:, 1] == k]
            below = ur[ur[:, 1] == k - 1]
            for oc in np.unique(np.round((cur[:, 4] + cur[:, 5]) / 2, 4)):
                band = cur[np.abs((cur[:, 4] + cur[:, 5]) / 2 - oc) < 1e-3]
                bb = below[(below[:, 4] < oc - TOL) & (below[:, 5] > oc + TOL)]
                if not len(bb) or not len(band):
                    continue
                srt = band[np.argsort(band[:, 2])]
                s0, s1 = srt[:, 2], srt[:, 3]
                gap = s0[1:] - s1[:-1]
                pts = list((s1[:-1] + s0[1:])[gap < 3 * joint] / 2)
                pts += list(s1[:-1][gap >= 3 * joint]) + list(s0[1:][gap >= 3 * joint]) + [s0[0], s1[-1]]
                bs = bb[np.argsort(bb[:, 2])]
                b0, b1 = bs[:, 2], bs[:, 3]
                bgap = b0[1:] - b1[:-1]
                bj = (b1[:-1] + b0[1:])[bgap < 3 * joint] / 2
                bfaces = np.concatenate((b1[:-1][bgap >= 3 * joint], b0[1:][bgap >= 3 * joint], [b0[0], b1[-1]]))
                for p in pts:
                    if any(abs(p - a) < w / 2 + joint for a, w in gaps.get(int(r), [])):
                        continue  # a movement joint: a straight joint by design
                    solid = np.any((b0 < p - joint) & (b1 > p + joint)) or np.any(np.abs(bj - p) < 2 * joint)
                    if not solid:
                        continue
                    if np.any(np.abs(bfaces - p) < joint):
                        continue  # a stop end over a stop end
                    if len(bj):
                        best = min(best, float(np.min(np.abs(bj - p))))
    return best


def measure(name: str, catalog) -> dict:
    plan = parse_plan(json.loads((ROOT / "data" / "walls" / f"{name}.json").read_text()))
    check_plan(plan, catalog)
    lay = layout_plan(plan, catalog)
    t = lay.bricks
    mc = np.array([catalog.brick(b).min_cut_fraction * catalog.brick(b).length for b in t.brick])
    under = int(np.sum(t.along < mc - 1e-4) - 0)
    hdr_ok = t.header & (t.along >= 0.5 * (t.across - 0.02) - 1e-4)  # queen closers are allowed
    under = int(np.sum((t.along < mc - 1e-4) & ~hdr_ok))
    return {"plan": name, "bricks": len(t), "cuts": lay.quantities["cuts"]["count"],
            "min_lap_mm": round(1e3 * min_lap(lay), 1), "under_min_cut": under, "warnings": len(lay.warnings)}


def main() -> int:
    catalog = Catalog.from_seed()
    print(f"{'plan':<12} {'bricks':>7} {'cuts':>5} {'min lap [mm]':>13} {'< min cut':>10} {'warnings':>9}")
    for name in PLANS:
        m = measure(name, catalog)
        print(f"{m['plan']:<12} {m['bricks']:>7} {m['cuts']:>5} {m['min_lap_mm']:>13} {m['under_min_cut']:>10} "
              f"{m['warnings']:>9}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
