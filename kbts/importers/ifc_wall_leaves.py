"""An IFC wall's build-up -> its masonry leaves, each with the unit and bond that lays it.

Where each masonry layer lies across the wall, which unit and bond lays it
(:func:`kbts.masonry_choice.choose_masonry`, or the brick the file's ``Wallbuilder_Wall``
property set or the material map names), and what is assumed for a wall without thicknesses or
without a known material (said in a warning). Used by
:class:`kbts.importers.ifc_walls.WallReader`, one wall at a time."""
from __future__ import annotations

import math
from typing import Any, Callable

from kbts.importers.cad_common import ImportOptions, map_material
from kbts.importers.ifc_materials import Layer, build_up, layers_from_name
from kbts.importers.ifc_parse import _BROKEN
from kbts.importers.ifc_wall_model import Body, SkipWall
from kbts.masonry_choice import GENERIC as GENERIC_FAMILY
from kbts.masonry_choice import MasonryChoice, bond_thickness, choose_masonry, classify_material

#: Wallbuilder_Wall length properties (file length units) -> plan wall fields [m]
JOINT_PROPS = {"bed_joint": "BedJoint", "head_joint": "HeadJoint", "head_joint_tolerance": "HeadJointTolerance"}
PLAN_DEFAULTS = "plan defaults"  # rule name of a leaf laid with the plan's default brick


class LeafChooser:
    """Chooses the masonry leaves of walls with the import's options and material map, the
    catalogue and the masonry knowledge; ``warn(el, message)`` records what it assumed."""

    def __init__(self, opts: ImportOptions, catalog, knowledge, table, scale: float,
                 warn: Callable[[Any, str], None]) -> None:
        self.opts = opts
        self.catalog = catalog
        self.knowledge = knowledge
        self.table = table
        self.s = scale  # file length unit -> [m]
        self.warn = warn

    def leaves(self, el, body: Body, props: dict, parts: list) -> list[tuple[float, float, MasonryChoice, str]]:
        """(t0, t1, choice, rule text) of each masonry leaf of ``el``, t across the wall along ``n``
        [m]; ``parts`` its parts (a wall made of parts takes their materials). Raises
        :class:`SkipWall` when no leaf of it is masonry or none can be laid with a catalogue unit."""
        layers, kind = build_up(el, self.s)
        if kind == "none":
            # a wall made of parts (IfcWallElementedCase, ArchiCAD composites): the parts' materials
            for part in parts:
                p_layers, p_kind = build_up(part, self.s)
                layers += [Layer(lay.names) for lay in p_layers]
            kind = "list" if layers else "none"
        body_w = body.t1 - body.t0
        placed: list[tuple[float, float, Layer]] = []
        if kind == "layers":
            for lay in layers:
                # local y -> t (across along n) relative to the axis line
                ya, yb = (lay.y0 - body.y_axis) * body.ly, (lay.y1 - body.y_axis) * body.ly
                placed.append((min(ya, yb), max(ya, yb), lay))
        elif kind == "layers-unplaced":
            total = sum(lay.thickness for lay in layers)
            off = body.t0 + max(0.0, (body_w - total) / 2)
            for lay in layers:
                placed.append((off + lay.y0, off + lay.y1, lay))
        classes = []
        forced_brick = props.get("brick")
        if kind in ("layers", "layers-unplaced"):
            for t0, t1, lay in placed:
                mapped = map_material(lay.names, self.table) if self.opts.material_map else None
                cls = classify_material(lay.names, self.knowledge)
                classes.append((t0, t1, lay, cls, mapped))
        elif kind == "list" and named_layers(el, body_w):
            # thicknesses from a Revit-style type name; the first (exterior) layer on the left
            named = named_layers(el, body_w)
            scale = body_w / sum(t for _, t in named)
            pos = body.t1
            for mat, t in named:
                t *= scale
                lay = next((lay for lay in layers if classify_material(lay.names, self.knowledge) ==
                            classify_material([mat], self.knowledge)), None)
                names = lay.names if lay is not None else (mat,)
                lay2 = Layer(tuple(names) + (mat,), t)
                classes.append((pos - t, pos, lay2, classify_material(lay2.names, self.knowledge),
                                map_material(lay2.names, self.table) if self.opts.material_map else None))
                pos -= t
            self.warn(el, "its materials have no thicknesses: the layers of its type name "
                          + "-".join(f"{t * 1e3:g} {m}" for m, t in named) + " are used")
        else:
            # no thicknesses: the masonry material (the first one) fills the body
            cls_list = [(lay, classify_material(lay.names, self.knowledge)) for lay in layers]
            mas = [(lay, c) for lay, c in cls_list if c is not None and c.masonry]
            if mas:
                lay, c = mas[0]
                if len(mas) > 1:
                    self.warn(el, f"materials {', '.join(repr(m[0].label) for m in mas)} without thicknesses: "
                                  f"the body ({body_w * 1e3:.0f} mm) is taken as one leaf of {lay.label!r}")
                classes.append((body.t0, body.t1, lay, c, map_material(lay.names, self.table) if self.opts.material_map else None))
            elif cls_list and all(c is not None for _, c in cls_list):
                lay, c = max(cls_list, key=lambda lc: 0)
                raise SkipWall(f"not masonry: {c.reason}", f"its material {lay.label!r} is {c.reason}, not masonry")
            else:
                lay = next((lay for lay, c in cls_list if c is None), None)
                classes.append((body.t0, body.t1, lay or Layer(()), None, None))
        if forced_brick is None and not any(c is not None and c.masonry for *_, c, _m in classes) and \
                not any(m for *_, m in classes):
            known = [(t0, t1, lay, c) for t0, t1, lay, c, _ in classes if c is not None]
            unknown = [(t0, t1, lay) for t0, t1, lay, c, _ in classes if c is None]
            if known and not unknown:
                t0, t1, lay, c = max(known, key=lambda k: k[1] - k[0])
                what = ", ".join(sorted({k[3].reason for k in known}))
                raise SkipWall(f"not masonry: {c.reason}", f"its build-up is {what} ({', '.join(k[2].label for k in known)}): no masonry layer")
            # unknown materials only (or none): the plan's default brick when the user gave one,
            # else assumed masonry of the catalogue's default family
            t0, t1 = (min(u[0] for u in unknown), max(u[1] for u in unknown)) if unknown else (body.t0, body.t1)
            if known:
                t0, t1 = max(unknown, key=lambda k: k[1] - k[0])[:2]
            label = unknown[0][2].label if unknown and unknown[0][2].names else None
            default_brick = (self.opts.defaults or {}).get("brick")
            what = (f"material {label!r} is not known as masonry or otherwise" if label else "has no material")
            if default_brick:
                self.warn(el, f"{what}; the plan default brick {default_brick} is used")
                d = self.opts.defaults or {}
                return [(t0, t1, MasonryChoice(str(default_brick), str(d.get("bond", "stretcher")),
                                               str(d.get("mortar", "m4")), 0.010, 0.010, t1 - t0,
                                               PLAN_DEFAULTS, GENERIC_FAMILY), "the plan defaults")]
            self.warn(el, f"{what}; assumed masonry of the default family ({self.knowledge.default_family})")
            classes = [(t0, t1, Layer(()), None, None)]
        out = []
        merged: list[list] = []
        for t0, t1, lay, c, mapped in sorted(classes, key=lambda x: x[0]):
            is_mas = (c is None and len(classes) == 1) or (c is not None and c.masonry) or bool(mapped) or \
                (forced_brick is not None and len(classes) == 1)
            if not is_mas:
                continue
            fam = c.family if c is not None else None
            if merged and abs(merged[-1][1] - t0) < 1e-6 and merged[-1][2] == fam and not mapped:
                merged[-1][1] = t1
                continue
            merged.append([t0, t1, fam, lay, mapped])
        for t0, t1, fam, lay, mapped in merged:
            thick = t1 - t0
            user_brick = forced_brick or mapped
            brick = user_brick or (map_material(lay.names, self.table) if lay is not None and lay.names else None)
            choice, text = choose_masonry(thick, fam, self.catalog, self.knowledge, brick=brick)
            if user_brick and user_brick in self.catalog.bricks and (choice is None or choice.brick != user_brick):
                # a brick the user named (property set, material_map option) is laid as named
                b = self.catalog.bricks[user_brick]
                bond = props.get("bond") or min(("stretcher", "english"), key=lambda x: abs(bond_thickness(x, b) - thick))
                choice = MasonryChoice(user_brick, bond, props.get("mortar") or "m4", props.get("bed_joint", 0.010),
                                       props.get("head_joint", 0.010), thick, "named brick", fam or GENERIC_FAMILY)
                text = f"brick {user_brick} named by the file or the material_map option"
            if choice is None:
                if len(merged) == 1:
                    raise SkipWall("no unit fits", f"leaf {lay.label if lay else ''!r}: {text}")
                self.warn(el, f"leaf {lay.label!r} ({thick * 1e3:.0f} mm): {text}; that leaf is skipped")
                continue
            if props.get("bond"):
                choice = MasonryChoice(choice.brick, props["bond"], props.get("mortar") or choice.mortar,
                                       props.get("bed_joint", choice.bed_joint), props.get("head_joint", choice.head_joint),
                                       thick if forced_brick else choice.thickness, "Wallbuilder_Wall", choice.family)
            out.append((t0, t1, choice, text))
        if not out:
            raise SkipWall("no unit fits", "no masonry leaf of it can be laid with a catalogue unit")
        return out


def named_layers(el, body_w: float) -> list[tuple[str, float]]:
    """Layers from the wall's type name (or its own), when their total matches the body."""
    import ifcopenshell.util.element

    try:
        t = ifcopenshell.util.element.get_type(el)
    except _BROKEN:
        t = None
    for name in ((t.Name if t is not None else None), getattr(el, "Name", None)):
        named = layers_from_name(name)
        total = sum(x for _, x in named)
        if named and abs(total - body_w) <= 0.05 * body_w:
            return named
    return []


def wallbuilder_pset(el, scale: float) -> dict[str, Any]:
    """The wall's ``Wallbuilder_Wall`` property set: brick, bond, mortar, and the joints
    (:data:`JOINT_PROPS`, file length units) in [m]; {} when it has none or it cannot be read."""
    import ifcopenshell.util.element

    try:
        ps = ifcopenshell.util.element.get_psets(el, psets_only=True).get("Wallbuilder_Wall") or {}
    except _BROKEN:
        return {}
    out: dict[str, Any] = {k.lower(): str(v) for k, v in ps.items()
                           if k.lower() in ("brick", "bond", "mortar") and isinstance(v, str) and v}
    for key, name in JOINT_PROPS.items():
        v = ps.get(name)
        if isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) and v >= 0:
            out[key] = float(v) * scale
    return out


__all__ = ["JOINT_PROPS", "PLAN_DEFAULTS", "LeafChooser", "named_layers", "wallbuilder_pset"]
