"""Real building models in (issue 14): import and lay out every file in ../shared/realworld/cad/.

Per file: walls in the file, masonry walls found, plan walls laid, skipped by reason, openings,
bricks, laid masonry volume (bricks and lintels with their joints) against the masonry volume from the
geometry kernel, overlapping brick pairs, time. Files with no masonry print the refusal.
Storeys are laid one after another (walls stacked on each other are not junctions).

    PYTHONPATH=. .venv/bin/python benchmarks/bench_cad.py [FILE ...]
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
REAL = ROOT.parent / "shared" / "realworld" / "cad"


def _kernel_volume(path: Path, summary: dict) -> float:
    """Masonry volume from the geometry kernel, openings subtracted: each masonry wall's solid
    times the share of its body that its masonry leaves take [m^3]; and which walls have a
    closed solid (the others' volume is undefined), and how many do not."""
    import ifcopenshell

    from kbts.importers.ifc_geometry import kernel_meshes

    model = ifcopenshell.open(str(path))
    share = summary.get("masonry_share", {})
    els = [model.by_guid(g) for g in share]
    meshes = kernel_meshes(model, els, subtract_openings=True)
    closed = [el for el in els if el.id() in meshes and meshes[el.id()].closed]
    vol = sum(meshes[el.id()].volume * share[el.GlobalId] for el in closed)
    return vol, {el.GlobalId for el in closed}, len(els) - len(closed)


def main(argv: list[str]) -> int:
    from kbts.catalog import Catalog
    from motion.errors import WallbuilderError as PlanError
    from kbts.importers import read_plan_file
    from kbts.importers.layout_check import laid_volume, layout_by_storey, lintel_volume, overlapping_pairs
    from kbts.spec import check_plan, parse_plan

    files = [Path(a) for a in argv] or sorted(p for p in REAL.glob("*") if p.suffix.lower() in (".ifc", ".dxf"))
    if not files:
        print(f"no files (looked in {REAL})")
        return 0
    catalog = Catalog.from_seed()
    print(f"{'file':40s} {'walls':>5s} {'mas.':>4s} {'laid':>4s} {'ops':>4s} {'bricks':>7s} {'laid m3':>8s} "
          f"{'kern m3':>8s} {'ratio':>6s} {'overlap':>7s} {'time s':>6s}  skipped / refusal")
    for f in files:
        t0 = time.perf_counter()
        try:
            res = read_plan_file(f, catalog=catalog)
            plan = parse_plan(res.plan)
            check_plan(plan, catalog)
            layouts = layout_by_storey(plan, catalog)
            bricks = sum(len(lay.bricks) for _, lay in layouts)
            vol = sum(laid_volume(lay.bricks, sub) + lintel_volume(lay, sub) for sub, lay in layouts)
            over = sum(overlapping_pairs(lay.bricks) for _, lay in layouts)
            dt = time.perf_counter() - t0
            s = res.summary
            kern, solid, n_open = _kernel_volume(f, s) if f.suffix.lower() == ".ifc" else (float("nan"), set(), 0)
            if f.suffix.lower() == ".ifc":  # compare walls whose kernel body is a closed solid only
                vol = sum(laid_volume(lay.bricks, sub, sources=solid) + lintel_volume(lay, sub, sources=solid)
                          for sub, lay in layouts)
            note = f" ({n_open} walls with an open surface body left out of the volumes)" if n_open else ""
            print(f"{f.name[:40]:40s} {s.get('walls_in_file', 0):5d} {s.get('masonry_walls', 0):4d} "
                  f"{s.get('walls', len(plan.walls)):4d} {s.get('openings', 0):4d} {bricks:7d} {vol:8.2f} {kern:8.2f} "
                  f"{vol / kern if kern == kern and kern > 0 else float('nan'):6.3f} {over:7d} {dt:6.2f}  "
                  f"{s.get('skipped', {})}{note}")
        except PlanError as exc:
            dt = time.perf_counter() - t0
            print(f"{f.name[:40]:40s} {'':5s} {'':4s} {'':4s} {'':4s} {'':7s} {'':8s} {'':8s} {'':6s} {'':7s} {dt:6.2f}  "
                  f"refused [{exc.code}] {exc.path or ''}: {exc}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
