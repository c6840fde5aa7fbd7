"""Real building models in (issue 14): import and lay out every file in ../shared/realworld/cad/.

Per file: walls in the file, masonry walls found, plan walls laid, skipped by reason, openings,
bricks, laid masonry volume (bricks and lintels with their joints) against the masonry volume from the
geometry kernel, overlapping brick pairs, time. Files with no masonry print the refusal.
All storeys are laid as one plan, bottom up, by the pipeline the CLI and the service run
(:func:`kbts.pipeline.run_plan`): walls stacked on each other are not junctions, and a wall
another stands on reaches it with a levelling course of units cut to height
(:mod:`kbts.levelling`); where it cannot (a lintel in that course), it keeps the whole courses
under it and the strip left to fill is printed as ``unlaid m3`` (in the kernel's volume and not
in the laid one).

    PYTHONPATH=. .venv/bin/python benchmarks/bench_cad.py [FILE ...]   # the real files, then 500 walls
    PYTHONPATH=. .venv/bin/python benchmarks/bench_cad.py --large      # only the 500-wall timing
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


def surface_checks(path: Path, summary: dict, plan) -> list[str]:
    """For each masonry wall whose body is a surface model or a B-rep (its kernel volume is
    summed over faces the kernel may give in any winding: made consistent first, see
    kbts.importers.ifc_geometry.consistent_winding), the kernel's volume beside an independent
    figure: the body's thickness across the wall (the mesh's extent along the wall's normal)
    times its elevation area (the faces projected on the wall plane, both sides, halved) [m^3]."""
    import ifcopenshell

    from kbts.importers.ifc_geometry import kernel_meshes

    model = ifcopenshell.open(str(path))
    walls = {w.id: w for w in plan.walls}
    normal = {}
    for pw in summary.get("plan_walls") or []:
        w = walls.get(pw["id"])
        if w is not None and w.length > 0:
            d = np.subtract(w.end, w.start) / w.length
            normal.setdefault(pw["source"], np.array([-d[1], d[0], 0.0]))
    els = []
    for g in summary.get("masonry_share", {}):
        el = model.by_guid(g)
        body = [r for r in (el.Representation.Representations if el.Representation else [])
                if r.RepresentationIdentifier == "Body"]
        if body and body[0].RepresentationType in ("SurfaceModel", "Brep", "AdvancedBrep") and g in normal:
            els.append(el)
    meshes = kernel_meshes(model, els)
    out = []
    for el in els:
        m = meshes.get(el.id())
        if m is None:
            continue
        nrm = normal[el.GlobalId]
        a, b, c = (m.verts[m.faces[:, k]] for k in range(3))
        area = 0.5 * np.abs(np.cross(b - a, c - a) @ nrm).sum() / 2
        thick = float(np.ptp(m.verts @ nrm))
        out.append(f"  {el.Name[:48]}: {el.Representation.Representations[-1].RepresentationType} body, kernel "
                   f"{m.volume:.2f} m3 (faces wound consistently), thickness {thick:.3f} m x elevation {area:.2f} m2 "
                   f"= {thick * area:.2f} m3")
    return out


def main(argv: list[str]) -> int:
    from kbts.catalog import Catalog
    from motion.errors import WallbuilderError as PlanError
    from kbts.importers import read_plan_file
    from kbts.importers.layout_check import laid_volume, lintel_volume, overlapping_pairs
    from kbts.pipeline import run_plan
    from kbts.spec import check_plan, parse_plan

    files = [Path(a) for a in argv] or sorted(p for p in REAL.glob("*") if p.suffix.lower() in (".ifc", ".dxf"))
    if not files:
        print(f"no files (looked in {REAL})")
        return 0
    catalog = Catalog.from_seed()
    print(f"{'file':40s} {'walls':>5s} {'mas.':>4s} {'laid':>4s} {'ops':>4s} {'bricks':>7s} {'laid m3':>8s} "
          f"{'kern m3':>8s} {'ratio':>6s} {'unlaid':>6s} {'overlap':>7s} {'time s':>6s}  skipped / refusal")
    for f in files:
        t0 = time.perf_counter()
        try:
            res = read_plan_file(f, catalog=catalog)
            plan = parse_plan(res.plan)
            check_plan(plan, catalog)
            out = run_plan(plan, catalog)
            lay, sub = out.layout, out.plan
            bricks = len(lay.bricks)
            vol = laid_volume(lay.bricks, sub) + lintel_volume(lay, sub)
            over = overlapping_pairs(lay.bricks)
            dt = time.perf_counter() - t0
            s = res.summary
            kern, solid, n_open = _kernel_volume(f, s) if f.suffix.lower() == ".ifc" else (float("nan"), set(), 0)
            if f.suffix.lower() == ".ifc":  # compare walls whose kernel body is a closed solid only
                vol = laid_volume(lay.bricks, sub, sources=solid) + lintel_volume(lay, sub, sources=solid)
            note = f" ({n_open} walls with an open surface body left out of the volumes)" if n_open else ""
            # the strips under walls standing on walls left to fill (kbts.storeys.cap_stacked: no levelling course)
            unlaid = sum((w0.height - w1.height) * w1.length * w1.thickness for w0, w1 in zip(plan.walls, sub.walls)
                         if w0.height > w1.height and (f.suffix.lower() != ".ifc" or w1.source in solid))
            print(f"{f.name[:40]:40s} {s.get('walls_in_file', 0):5d} {s.get('masonry_walls', 0):4d} "
                  f"{s.get('walls', len(plan.walls)):4d} {s.get('openings', 0):4d} {bricks:7d} {vol:8.2f} {kern:8.2f} "
                  f"{vol / kern if kern == kern and kern > 0 else float('nan'):6.3f} {unlaid:6.2f} {over:7d} {dt:6.2f}  "
                  f"{s.get('skipped', {})}{note}")
            if f.suffix.lower() == ".ifc":
                for line in surface_checks(f, s, plan):
                    print(line)
        except PlanError as exc:
            dt = time.perf_counter() - t0
            print(f"{f.name[:40]:40s} {'':5s} {'':4s} {'':4s} {'':4s} {'':7s} {'':8s} {'':8s} {'':6s} {'':6s} {'':7s} {dt:6.2f}  "
                  f"refused [{exc.code}] {exc.path or ''}: {exc}")
    return 0




def grid_model(n_x: int, n_y: int, room: float = 3.0, height: float = 1.0) -> bytes:
    """A synthetic IFC storey of n_x x n_y rooms of 115 mm clay walls (plain extrusions, a
    door in every other wall): (n_x + 1) n_y + (n_y + 1) n_x walls, for the import timing."""
    import math

    import ifcopenshell.api
    import ifcopenshell.api.project
    import ifcopenshell.util.element

    run = ifcopenshell.api.run
    f = ifcopenshell.api.project.create_file(version="IFC4")
    project = run("root.create_entity", f, ifc_class="IfcProject", name="grid")
    run("unit.assign_unit", f, units=[run("unit.add_si_unit", f, unit_type="LENGTHUNIT")])
    model = run("context.add_context", f, context_type="Model")
    body = run("context.add_context", f, context_type="Model", context_identifier="Body", target_view="MODEL_VIEW", parent=model)
    axis = run("context.add_context", f, context_type="Model", context_identifier="Axis", target_view="GRAPH_VIEW", parent=model)
    site = run("root.create_entity", f, ifc_class="IfcSite", name="Site")
    storey = run("root.create_entity", f, ifc_class="IfcBuildingStorey", name="EG")
    run("aggregate.assign_object", f, products=[site], relating_object=project)
    run("aggregate.assign_object", f, products=[storey], relating_object=site)
    mat = run("material.add_material", f, name="Ziegel")
    t = 0.115
    k = 0
    segs = [((i * room, j * room), ((i + 1) * room, j * room)) for j in range(n_y + 1) for i in range(n_x)]
    segs += [((i * room, j * room), (i * room, (j + 1) * room)) for i in range(n_x + 1) for j in range(n_y)]
    for a, b in segs:
        k += 1
        wall = run("root.create_entity", f, ifc_class="IfcWall", name=f"W{k}")
        run("spatial.assign_container", f, products=[wall], relating_structure=storey)
        yaw = math.atan2(b[1] - a[1], b[0] - a[0])
        m = np.eye(4)
        m[:2, :2] = [[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]]
        m[:2, 3] = a
        run("geometry.edit_object_placement", f, product=wall, matrix=m)
        run("geometry.assign_representation", f, product=wall, representation=run(
            "geometry.add_axis_representation", f, context=axis, axis=[(0.0, 0.0), (room, 0.0)]))
        run("geometry.assign_representation", f, product=wall, representation=run(
            "geometry.add_wall_representation", f, context=body, length=room, height=height, thickness=t, offset=-t / 2))
        lset = run("material.add_material_set", f, name="115", set_type="IfcMaterialLayerSet")
        layer = run("material.add_layer", f, layer_set=lset, material=mat)
        run("material.edit_layer", f, layer=layer, attributes={"LayerThickness": t})
        run("material.assign_material", f, products=[wall], type="IfcMaterialLayerSetUsage", material=lset)
        ifcopenshell.util.element.get_material(wall).OffsetFromReferenceLine = -t / 2
    return f.to_string().encode()


def bench_large(n_x: int = 12, n_y: int = 20) -> None:
    """Import and layout time of a synthetic model of about 500 walls, beside an anchor (the
    layout of the same plan read back from its JSON document)."""
    from kbts.catalog import Catalog
    from kbts.importers import read_plan_bytes
    from kbts.importers.layout_check import overlapping_pairs
    from kbts.pipeline import run_plan
    from kbts.spec import check_plan, parse_plan

    catalog = Catalog.from_seed()
    data = grid_model(n_x, n_y)
    t0 = time.perf_counter()
    res = read_plan_bytes(data, "grid.ifc", catalog=catalog)
    t1 = time.perf_counter()
    plan = parse_plan(res.plan)
    check_plan(plan, catalog)
    lay = run_plan(plan, catalog).layout
    t2 = time.perf_counter()
    n_b = len(lay.bricks)
    over = overlapping_pairs(lay.bricks)
    print(f"synthetic {res.summary['walls_in_file']} walls: import {t1 - t0:.2f} s, layout {t2 - t1:.2f} s "
          f"({n_b} bricks, {over} overlapping pairs), import/layout = {(t1 - t0) / (t2 - t1):.2f}")


if __name__ == "__main__":
    args = sys.argv[1:]
    if args[:1] == ["--large"]:
        bench_large()
        sys.exit(0)
    code = main(args)
    if not args:
        bench_large()
    sys.exit(code)
