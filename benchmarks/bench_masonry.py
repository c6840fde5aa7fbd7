"""Masonry figures of the example plans (issue 15): cuts, the smallest perpend lap and warnings.

For each plan in ``data/walls/`` (garden-wall, room, house), the issue's three plans and a set of
walls whose reveals fall off the bond (English, Flemish, header, stretcher and one-and-a-half-brick
English walls with doors and windows: issue 15 item 6) prints the number of cut pieces, the
smallest lap between the perpends of consecutive courses [mm] (EN 1996-1-1 8.1.4 asks for
max(0.4 x unit height, 40 mm)), how many perpends lap by less than that, the number of pieces under
the brick's minimum cut, the number of layout warnings and the layout's CPU time [s]. ``--save FILE`` writes the figures as
JSON; ``--before FILE`` prints each figure as ``before -> after`` against such a file. The lap is measured here from the brick table alone, independently
of the layout's own lap check: in each run, leaf and course, the joint centres between
neighbouring units (bricks and lintels) and the unit faces at stop ends and reveals; for each of
them, the distance to the nearest joint centre of the course below, counted only where the course
below is solid there: in the band of the course below under the unit's centre (columns "min lap",
"laps<EN", as the earlier figures were measured) and in every band of it the unit lies over ("*":
the layout's own reading of EN 1996-1-1 8.1.4 for walls one and a half bricks thick, kbts.laps). Run: ``.venv/bin/python benchmarks/bench_masonry.py``.
"""
from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from kbts.catalog import Catalog  # noqa: E402
from kbts.errors import WallbuilderError  # noqa: E402
try:  # a pair of bats side by side at a header-bond stop end: one unit
    from kbts.laps import bat_pairs  # noqa: E402
except ImportError:  # (older trees, for --save before figures: no bat pairs laid)
    def bat_pairs(rows, header):
        return rows
from kbts.layout import layout_plan  # noqa: E402
from kbts.spec import check_plan, parse_plan  # noqa: E402

PLANS = ("garden-wall", "room", "house")
UK = "uk-215x102.5x65"
NF = "de-nf-240x115x71"
DOOR_WINDOW = [{"id": "D", "kind": "door", "offset": 800, "width": 900, "sill": 0, "head": 2000},
               {"id": "W1", "kind": "window", "offset": 3000, "width": 1200, "sill": 900, "head": 2100}]


def _one(length, height, bond, thickness, openings, brick=UK, bed=10):
    return {"units": "mm", "defaults": {"brick": brick, "mortar": "m4", "bond": bond, "thickness": thickness,
                                        "bed_joint": bed, "head_joint": 10, "head_joint_tolerance": 2},
            "walls": [{"id": "W", "start": [0, 0], "end": [length, 0], "height": height, "openings": openings}]}


def _header(length, door, window):
    return _one(length, 1500, "header", 215, [
        {"id": "D1", "kind": "door", "offset": door[0], "width": door[1], "head": 1050},
        {"id": "N1", "offset": window[0], "width": window[1], "sill": 450, "head": 1050}])


# the issue's three plans, verbatim
ISSUE = {
    "issue-lintels": '{"units":"mm","defaults":{"brick":"block-440x215x100","mortar":"m4","thickness":100},"walls":[{"id":"W1","start":[0,0],"end":[4490,0],"height":2250,"openings":[{"id":"O1","offset":890,"width":910,"sill":900,"head":2025},{"id":"O2","offset":2050,"width":910,"sill":900,"head":2025}]}]}',  # noqa: E501
    "issue-crossing": '{"units":"mm","defaults":{"brick":"uk-215x102.5x65","mortar":"m4","thickness":102.5},"walls":[{"id":"W1","start":[0,0],"end":[3000,0],"height":450},{"id":"W2","start":[1000,-1000],"end":[2250,1165.064],"height":450}]}',  # noqa: E501
    "issue-slivers": '{"units":"mm","defaults":{"brick":"uk-215x102.5x65","mortar":"m4","thickness":215,"bond":"english"},"walls":[{"id":"W1","start":[0,0],"end":[3000,0],"height":1200,"openings":[{"id":"D1","kind":"door","offset":1050,"width":900,"head":900}]}]}',  # noqa: E501
}
# walls whose reveals fall off the bond's module (issue 15 item 6)
OFF_BOND = {
    "english-7013": _one(7013, 2600, "english", 215, DOOR_WINDOW),
    "english-9370": _one(9370, 2600, "english", 215, DOOR_WINDOW),
    "flemish-9370": _one(9370, 2600, "flemish", 215, DOOR_WINDOW),
    "stretcher-9370": _one(9370, 2600, "stretcher", 102.5, DOOR_WINDOW),
    "header-3000": _header(3000, (450, 900), (1900, 600)),
    "header-3470": _header(3470, (600, 900), (2100, 900)),
    "header-4210": _header(4210, (1000, 840), (2600, 1000)),
    "header-2800": _header(2800, (300, 760), (1700, 700)),
    "1.5brick-3000": _one(3000, 1200, "english", 327.5, [{"id": "D1", "kind": "door", "offset": 1050, "width": 900,
                                                           "head": 975}]),
    "1.5brick-7013": _one(7013, 2600, "english", 327.5, DOOR_WINDOW),
    "1.5brick-nf-3740": _one(3740, 1500, "english", 365, [{"id": "F1", "offset": 1245, "width": 1010, "sill": 415,
                                                            "head": 1162}], brick=NF, bed=12),
    # an 800 mm pier between a stop end and a door's reveal (kbts.layout_band_pier)
    "1.5brick-pier-2600": _one(2600, 1500, "english", 327.5, [{"id": "D", "kind": "door", "offset": 800, "width": 900,
                                                                "sill": 0, "head": 1400}]),
    # Flemish courses re-laid in their order of headers and stretchers (kbts.fill.relay_sequence)
    "flemish-3470": _one(3470, 1500, "flemish", 215, [{"id": "D1", "kind": "door", "offset": 600, "width": 900, "head": 1050},
                                                      {"id": "N1", "offset": 2100, "width": 900, "sill": 450, "head": 1050}]),
}


def _header_l(a, b, height, openings=()):
    """Two header-bond walls meeting at an L corner, each with a free end (issue 15 item 5)."""
    return {"units": "mm", "defaults": {"brick": UK, "mortar": "m4", "bond": "header", "thickness": 215},
            "walls": [{"id": "A", "start": [0, 0], "end": [a, 0], "height": height, "openings": list(openings)},
                      {"id": "B", "start": [0, 0], "end": [0, b], "height": height}]}


# header-bond quoins and stop ends (issue 15 item 5)
QUOINS = {
    "header-L-2000": _header_l(2000, 1500, 450),
    "header-L-2240": _header_l(2240, 1340, 900),
    "header-L-door": _header_l(3000, 1800, 1500, [{"id": "D1", "kind": "door", "offset": 900, "width": 900,
                                                   "head": 1050}]),
}
QUOINS["header-room-3000"] = {"units": "mm", "defaults": {"brick": UK, "mortar": "m4", "bond": "header", "thickness": 215},
                              "walls": [{"id": "A", "start": [0, 0], "end": [3000, 0], "height": 900},
                                        {"id": "C", "start": [3000, 0], "end": [3000, 2000], "height": 900},
                                        {"id": "D", "start": [3000, 2000], "end": [0, 2000], "height": 900},
                                        {"id": "B", "start": [0, 2000], "end": [0, 0], "height": 900}]}
QUOINS["header-tee-3000"] = {"units": "mm", "defaults": {"brick": UK, "mortar": "m4", "bond": "header", "thickness": 215},
                             "walls": [{"id": "A", "start": [0, 0], "end": [3000, 0], "height": 900},
                                       {"id": "S", "start": [1500, 0], "end": [1500, 1500], "height": 900}]}
# the header-bond property's refused wall (a 500 mm window 250 mm from the wall end)
QUOINS["header-2444"] = _one(2444, 1300, "header", 215, [{"id": "N1", "offset": 250, "width": 500, "sill": 450,
                                                          "head": 1050}])
OFF_BOND.update(QUOINS)
TOL = 1e-6  # [m]


def _units(layout):
    """(run, course, s0, s1, o0, o1) rows of every brick and every course slot of a lintel."""
    t = layout.bricks
    rows = [bat_pairs(np.column_stack((t.run, t.course, t.s0, t.s1, t.o0, t.o1)).astype(float), t.header)]
    for lt in layout.lintels:
        for k in range(lt.course, lt.course + lt.courses):
            rows.append(np.array([[lt.run, k, lt.s0, lt.s1, -lt.width / 2, lt.width / 2]]))
    return np.concatenate(rows)


def min_lap(layout, joint: float = 0.010, bands: str = "centre") -> float:
    """Smallest perpend lap of the layout [m] (see the module docstring); inf if none."""
    laps = all_laps(layout, joint, bands)
    return float(min(laps)) if laps else float("inf")


def all_laps(layout, joint: float = 0.010, bands: str = "centre") -> list[float]:
    """Every perpend lap of the layout [m] (see the module docstring). ``bands``: "centre", the
    course below's band under the unit's centre only; "all", every band of the course below the
    unit lies over (a one-and-a-half-brick wall's header over a stretcher band and part of a
    header band: the joints of both count, as EN 1996-1-1 8.1.4 is read in kbts.laps)."""
    u = _units(layout)
    gaps: dict[int, list] = {}
    for m in layout.masonry.get("movement_joints", []):
        if m.get("laid"):
            gaps.setdefault(m["run"], []).extend((a, m["width"]) for a in m["at"])
    out: list[float] = []
    for r in np.unique(u[:, 0]):
        ur = u[u[:, 0] == r]
        for k in np.unique(ur[:, 1]):
            if k <= 1:
                continue
            cur = ur[ur[:, 1] == k]
            below = ur[ur[:, 1] == k - 1]
            for oc in np.unique(np.round((cur[:, 4] + cur[:, 5]) / 2, 4)):
                band = cur[np.abs((cur[:, 4] + cur[:, 5]) / 2 - oc) < 1e-3]
                if bands == "all":
                    lo, hi = band[:, 4].min(), band[:, 5].max()
                    bb = below[(below[:, 4] < hi - 1e-3) & (below[:, 5] > lo + 1e-3)]
                else:
                    bb = below[(below[:, 4] < oc - TOL) & (below[:, 5] > oc + TOL)]
                if not len(bb) or not len(band):
                    continue
                srt = band[np.argsort(band[:, 2])]
                s0, s1 = srt[:, 2], srt[:, 3]
                gap = s0[1:] - s1[:-1]
                pts = list((s1[:-1] + s0[1:])[gap < 3 * joint] / 2)
                pts += list(s1[:-1][gap >= 3 * joint]) + list(s0[1:][gap >= 3 * joint]) + [s0[0], s1[-1]]
                b0, b1, bjs, bfs = [], [], [], []
                for boc in np.unique(np.round((bb[:, 4] + bb[:, 5]) / 2, 4)):  # band by band below
                    bs = bb[np.abs((bb[:, 4] + bb[:, 5]) / 2 - boc) < 1e-3]
                    bs = bs[np.argsort(bs[:, 2])]
                    c0, c1 = bs[:, 2], bs[:, 3]
                    bgap = c0[1:] - c1[:-1]
                    b0.append(c0)
                    b1.append(c1)
                    bjs.append((c1[:-1] + c0[1:])[bgap < 3 * joint] / 2)
                    bfs.append(np.concatenate((c1[:-1][bgap >= 3 * joint], c0[1:][bgap >= 3 * joint], [c0[0], c1[-1]])))
                b0, b1, bj, bfaces = (np.concatenate(x) for x in (b0, b1, bjs, bfs))
                for p in pts:
                    if any(abs(p - a) < w / 2 + joint for a, w in gaps.get(int(r), [])):
                        continue  # a movement joint: a straight joint by design
                    solid = np.any((b0 < p - joint) & (b1 > p + joint)) or np.any(np.abs(bj - p) < 2 * joint)
                    if not solid:
                        continue
                    if np.any(np.abs(bfaces - p) < joint):
                        continue  # a stop end over a stop end
                    if len(bj):
                        out.append(float(np.min(np.abs(bj - p))))
    return out


def _doc(name: str):
    if name in ISSUE:
        return json.loads(ISSUE[name])
    if name in OFF_BOND:
        return OFF_BOND[name]
    return json.loads((ROOT / "data" / "walls" / f"{name}.json").read_text())


def measure(name: str, catalog) -> dict:
    plan = parse_plan(_doc(name))
    check_plan(plan, catalog)
    t0 = time.process_time()
    try:
        lay = layout_plan(plan, catalog)
        cpu = time.process_time() - t0
    except WallbuilderError as exc:
        return {"plan": name, "refused": exc.code}
    t = lay.bricks
    need = max(0.4 * catalog.brick(plan.walls[0].brick).height, 0.040)  # EN 1996-1-1 8.1.4 [m]
    laps = np.array(all_laps(lay, max(w.head_joint for w in plan.walls)))
    laps_all = np.array(all_laps(lay, max(w.head_joint for w in plan.walls), "all"))
    # a stretcher piece at least the brick's minimum cut; a header piece at least that or a queen
    # closer for the widest head joint the wall may take ((w - j - tolerance) / 2)
    under = 0
    for w in plan.walls:
        b = catalog.brick(w.brick)
        sel = t.wall == w.id
        mc = b.min_cut_fraction * b.length
        closer = (b.width - w.head_joint - w.head_joint_tolerance) / 2
        under += int(np.sum(sel & ~t.header & (t.along < mc - 1e-6)))
        under += int(np.sum(sel & t.header & (t.along < min(mc, closer) - 1e-6)))
    return {"plan": name, "bricks": len(t), "cuts": lay.quantities["cuts"]["count"],
            "min_lap_mm": round(1e3 * float(laps.min()), 1) if len(laps) else None,
            "laps_under_en": int(np.sum(laps < need - 1e-6)), "en_lap_mm": round(1e3 * need, 1),
            "min_lap_all_mm": round(1e3 * float(laps_all.min()), 1) if len(laps_all) else None,
            "laps_under_en_all": int(np.sum(laps_all < need - 1e-6)), "layout_s": round(cpu, 2),
            "under_min_cut": under, "warnings": len(lay.warnings)}


FIELDS = ("bricks", "cuts", "min_lap_mm", "laps_under_en", "min_lap_all_mm", "laps_under_en_all", "under_min_cut",
          "warnings", "layout_s")
HEAD = ("bricks", "cuts", "min lap", "laps<EN", "min lap*", "laps<EN*", "<min cut", "warnings", "CPU s")


def main(argv: list[str] | None = None) -> int:
    import argparse

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--save", help="write the figures to this JSON file")
    ap.add_argument("--before", help="print before -> after against figures saved with --save")
    ap.add_argument("--only", nargs="*", help="plan names to run (default: all)")
    args = ap.parse_args(argv)
    catalog = Catalog.from_seed()
    before = json.loads(Path(args.before).read_text()) if args.before else {}
    names = list(PLANS) + list(ISSUE) + list(OFF_BOND)
    if args.only:
        names = [n for n in names if n in args.only]
    width = 22 if before else 9
    print(f"{'plan':<17}" + "".join(f"{h:>{width}}" for h in HEAD) + "   (min lap in mm; laps<EN: under max(0.4 h, 40 mm); "
          "*: every band of the course below a unit lies over, not only the one under its centre; CPU s: the layout)")
    out = {}
    for name in names:
        m = out[name] = measure(name, catalog)
        if "refused" in m:
            print(f"{name:<17} refused: {m['refused']}")
            continue
        b = before.get(name, {})
        cells = []
        for f in FIELDS:
            cells.append(f"{b[f]} -> {m[f]}" if f in b else f"{m[f]}")
        print(f"{name:<17}" + "".join(f"{c:>{width}}" for c in cells))
    if args.save:
        Path(args.save).write_text(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
