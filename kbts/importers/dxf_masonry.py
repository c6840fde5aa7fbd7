"""DXF walls as masonry (issue 14): units and bonds chosen, junctions and openings made buildable.

A DXF drawing names no materials (unless XDATA ``material=``/``brick=`` does): each wall is
assumed masonry of the catalogue's default family and its unit and bond are chosen by the
catalogue's rules for its drawn thickness (:func:`kbts.masonry_choice.choose_masonry`). Walls
no unit fits, zero-length and too-short walls are skipped with a warning naming the DXF handle.
The walls then go through the same junction rebuilding (:mod:`kbts.importers.junction_rebuild`:
butt joints between walls of different courses, oblique junctions) and opening fitting
(:mod:`kbts.importers.plan_walls`) as IFC walls. Lengths [m].
"""
from __future__ import annotations

from collections import Counter

import numpy as np

from kbts.importers.cad_common import IMPORT_DEFAULTS, CadImportError, ImportOptions
from kbts.importers.ifc_walls import LeafWall
from kbts.importers.junction_rebuild import rebuild_junctions
from kbts.importers.plan_walls import LeafNotLaid, leaf_walls, local_origin
from kbts.masonry_choice import MasonryChoice, bond_thickness, choose_masonry, classify_material, load_knowledge

MIN_LENGTH = 1e-3  # [m] a wall shorter than this is a drawing artefact
TOL_DEFAULT = 2e-3  # [m] a wall this close to the plan default brick's bond thickness keeps the defaults


class _Source:
    """Stands for the DXF entity a wall came from (junctions compare elements by identity)."""

    def __init__(self, handle: str) -> None:
        self.handle = handle


def dxf_masonry(walls: list[dict], opts: ImportOptions, warnings: list[str]) -> tuple[list[dict], dict]:
    """The plan walls and the import summary of the walls read from a drawing."""
    catalog = opts.the_catalog()
    k = load_knowledge()
    skipped: Counter = Counter()
    skipped_walls: list[dict] = []
    assumed = 0
    leaves: list[LeafWall] = []

    def skip(w: dict, reason: str, detail: str) -> None:
        src = w.get("source") or w["id"]
        if opts.strict:
            raise CadImportError(f"DXF wall {w['id']} ({src}): {detail} (strict: refusing the file)",
                                 code="element_skipped")
        skipped[reason] += 1
        skipped_walls.append({"source": src, "name": w["id"], "reason": reason, "detail": detail})
        warnings.append(f"DXF wall {w['id']} (handle {src}): {detail}; skipped")

    for w in walls:
        a, b = np.array(w["start"], float), np.array(w["end"], float)
        length = float(np.linalg.norm(b - a))
        if length < MIN_LENGTH:
            skip(w, "zero length", "it has zero length")
            continue
        t = float(w.get("thickness") or opts.thickness)
        material = w.pop("_material", None)
        d_brick = (opts.defaults or {}).get("brick") or IMPORT_DEFAULTS["brick"]
        d_bond = (opts.defaults or {}).get("bond") or IMPORT_DEFAULTS["bond"]
        fits_default = (not w.get("brick") and material is None and d_brick in catalog.bricks
                        and abs(bond_thickness(w.get("bond", d_bond), catalog.bricks[d_brick]) - t) <= TOL_DEFAULT)
        if fits_default:  # the plan's defaults lay it: the wall names no unit (as drawn before issue 14)
            choice = MasonryChoice(d_brick, w.get("bond", d_bond), "m4", 0.010, 0.010, t, "plan defaults", "masonry")
        elif w.get("brick") and w["brick"] in catalog.bricks:
            choice = MasonryChoice(w["brick"], w.get("bond", "stretcher"), w.get("mortar", "m4"),
                                   w.get("bed_joint", 0.010), w.get("head_joint", 0.010), t, "named brick", "masonry")
        else:
            cls = classify_material([material], k) if material else None
            if cls is not None and not cls.masonry:
                skip(w, f"not masonry: {cls.reason}", f"its material {material!r} is {cls.reason}")
                continue
            choice, why = choose_masonry(t, cls.family if cls else None, catalog, k)
            if choice is None:
                skip(w, "no unit fits", why)
                continue
            if cls is None:
                assumed += 1
        props = {key: w[key] for key in ("bond", "mortar", "bed_joint", "head_joint", "head_joint_tolerance") if key in w}
        ops = [(o["offset"], o["offset"] + o["width"], o["sill"], o["head"], o["kind"], o["id"]) for o in w["openings"]]
        leaves.append(LeafWall(_Source(str(w.get("source") or w["id"])), str(w.get("source") or w["id"]), w["id"],
                               a, b, float(w.get("base_z", 0.0)), float(w["height"]), choice.thickness, t, choice,
                               props, None, 0.0, openings=ops))
    if assumed:
        warnings.append(f"{assumed} walls of the drawing name no material: assumed masonry of the default "
                        f"family ({k.default_family}), units chosen by their thickness")
    if not leaves:
        raise CadImportError(f"{len(walls)} walls in the drawing, none of them can be laid: "
                             + "; ".join(f"{s['name']}: {s['detail']}" for s in skipped_walls[:5]), code="no_walls")
    junctions = rebuild_junctions(leaves, warnings) if opts.junctions else {}
    used_ids: set[str] = set()
    used_op: set[str] = set()
    out: list[dict] = []
    per_wall = []
    for lw in leaves:
        try:
            ws = leaf_walls(lw, catalog, used_ids, used_op, warnings)
        except LeafNotLaid as exc:
            skipped[exc.reason] += 1
            skipped_walls.append({"source": lw.guid, "name": lw.name, "reason": exc.reason, "detail": str(exc)})
            warnings.append(f"DXF wall {lw.name} (handle {lw.guid}): {exc}; skipped")
            continue
        for wd in ws:
            wd["source"] = lw.guid[:200]
            per_wall.append({"id": wd["id"], "source": lw.guid, "name": lw.name, "rule": lw.choice.rule,
                             "brick": lw.choice.brick, "bond": lw.choice.bond, "storey": None})
        out.extend(ws)
    if not out:
        raise CadImportError(f"{len(walls)} walls in the drawing, none of them can be laid", code="no_walls")
    shift = local_origin(out)
    summary = {"format": "dxf", "walls_in_file": len(walls), "masonry_walls": len(leaves), "leaves": len(leaves),
               "walls": len(out), "skipped": dict(skipped), "storeys": {}, "openings": sum(len(w["openings"]) for w in out),
               "junctions": junctions, "origin_shift": shift, "plan_walls": per_wall, "skipped_walls": skipped_walls}
    return out, summary


__all__ = ["dxf_masonry"]
