"""IFC walls -> masonry leaves (plan walls), one reader pass over a model.

For every ``IfcWall`` (any subtype):

1. **Geometry.** The axis from the "Axis" representation (else the placement's x), in the
   site frame [m]. The body exactly from its extrusions when it is made only of vertical
   ``IfcExtrudedAreaSolid`` (directly or through mapped items); otherwise (clipped, boolean,
   B-rep, surface model, parts) from the geometry kernel (:mod:`kbts.importers.ifc_geometry`),
   which also gives the real top ``top(s)``.
2. **Build-up.** The material layers (:mod:`kbts.importers.ifc_materials`) classified by
   :func:`kbts.masonry_choice.classify_material`; each masonry layer is a leaf at its offset
   across the wall. Without layer positions (a single material, a list) the masonry material
   fills the body. A wall with no material at all is assumed masonry of the default family
   (said in a warning).
3. **Unit and bond** per leaf from the catalogue's rules (:func:`kbts.masonry_choice.choose_masonry`),
   unless a ``Wallbuilder_Wall`` property set or the material map names the brick.
4. **Gables and sloped tops**: a wall whose top is not level is cut into collinear strips at
   least one unit long, each as high as the solid's mean top over it rounded to whole
   courses; the layout lays collinear walls as one bonded run, so each course ends where the
   solid ends.
5. **Openings** from the ``IfcRelVoidsElement`` openings' solids, cut to the leaf (an opening
   that runs past the wall's end, a corner window, is cut to each wall it voids).

Non-masonry walls and elements that cannot be read are skipped with a warning naming the
element (GlobalId and name) and why; ``strict`` refuses on the first.
"""
from __future__ import annotations

import logging
import math
from collections import Counter
from dataclasses import dataclass, field
from typing import Any, Optional

import numpy as np

from kbts.importers.cad_common import CadImportError, ImportOptions, map_material, material_table, r, unique_id
from kbts.importers.ifc_geometry import Mesh, extents, kernel_meshes, top_profile
from kbts.importers.ifc_materials import Layer, build_up, layers_from_name
from kbts.importers.ifc_parse import (
    _BROKEN,
    TOL,
    TOL_DIR,
    _curve_points,
    _object_placement,
    _representation,
    _Skip,
    _solids,
)
from kbts.masonry_choice import GENERIC as GENERIC_FAMILY
from kbts.masonry_choice import MasonryChoice, bond_thickness, choose_masonry, classify_material, load_knowledge

log = logging.getLogger(__name__)

#: Wallbuilder_Wall length properties (file length units) -> plan wall fields [m]
JOINT_PROPS = {"bed_joint": "BedJoint", "head_joint": "HeadJoint", "head_joint_tolerance": "HeadJointTolerance"}
PLAN_DEFAULTS = "plan defaults"  # rule name of a leaf laid with the plan's default brick
MIN_OPENING = 0.05  # [m] an opening cut narrower than this by the wall's end is dropped
LEVEL_TOP = 0.02  # [m] a top varying less than this is level
SAMPLE = 0.01  # [m] spacing of top-profile samples


class SkipWall(Exception):
    """A wall (or leaf) not laid: ``reason`` is the table's category, the message the detail."""

    def __init__(self, reason: str, message: str) -> None:
        super().__init__(message)
        self.reason = reason


@dataclass
class Body:
    """A wall's body in its frame: ``a`` origin, ``u`` along, ``n`` across (left), ``length`` of
    the axis [m]; ``ext`` its extents; ``mesh`` when from the kernel; ``ly`` the sign of
    local y along ``n`` and ``y_at_a`` local y of the axis line."""

    a: np.ndarray
    u: np.ndarray
    n: np.ndarray
    length: float
    s0: float
    s1: float
    t0: float
    t1: float
    z0: float
    z1: float
    ly: float
    y_axis: float
    mesh: Optional[Mesh] = None
    exact: bool = True


@dataclass
class LeafWall:
    """One masonry leaf to become plan walls."""

    element: Any
    guid: str
    name: str
    start: np.ndarray
    end: np.ndarray
    base_z: float
    height: float
    thickness: float
    body_thickness: float
    choice: MasonryChoice
    props: dict
    storey: Optional[str]
    storey_elevation: float
    openings: list = field(default_factory=list)  # (s0, s1, z0, z1, kind, name) along this leaf [m]
    top: Optional[tuple[np.ndarray, np.ndarray]] = None  # (s samples, top z) along this leaf
    kernel_volume: float = 0.0
    junctions: list = field(default_factory=list)  # (s along the leaf, other leaf's thickness) [m]
    leaf_index: int = 0
    rule_text: str = ""


def element_label(el) -> str:
    try:
        gid = getattr(el, "GlobalId", None)
        name = getattr(el, "Name", None)
        return f"#{el.id()} {el.is_a()}" + (f" {gid}" if gid else "") + (f" '{name}'" if name else "")
    except _BROKEN:
        return "an element"


def _has_boolean(item, depth: int = 0) -> bool:
    """Whether a body item is (or maps to) a boolean result: its exact solid needs the kernel."""
    if depth > 16 or item.is_a("IfcBooleanResult"):
        return True
    if item.is_a("IfcMappedItem"):
        return any(_has_boolean(sub, depth + 1) for sub in item.MappingSource.MappedRepresentation.Items)
    return False


class WallReader:
    """Reads every wall of ``model`` into :class:`LeafWall` records, counting what it skipped."""

    def __init__(self, model, opts: ImportOptions, warnings: list[str], scale: float, catalog) -> None:
        self.model = model
        self.opts = opts
        self.warnings = warnings
        self.s = scale
        self.catalog = catalog
        self.knowledge = load_knowledge()
        self.table = material_table(opts.material_map)
        self.skipped: Counter = Counter()
        self.skipped_walls: list[dict] = []
        self.n_walls = 0
        self.meshes: dict[int, Mesh] = {}
        self._placements: dict[int, np.ndarray] = {}  # entity id -> its object placement (file units)
        self._warned_storeys: set[int] = set()

    def warn(self, el, message: str) -> None:
        text = f"{element_label(el)}: {message}"
        log.info("IFC import: %s", text)
        self.warnings.append(text)

    def skip(self, el, reason: str, message: str) -> None:
        if self.opts.strict:
            raise CadImportError(f"{element_label(el)}: {message} (strict: refusing the file)", code="element_skipped")
        self.skipped[reason] += 1
        self.skipped_walls.append({"source": getattr(el, "GlobalId", None), "name": getattr(el, "Name", None),
                                   "reason": reason, "detail": message, "label": element_label(el)})
        self.warn(el, f"{message}; skipped")

    # ------------------------------------------------------------------ all walls
    def read(self) -> list[LeafWall]:
        try:
            elements = list(self.model.by_type("IfcWall"))
        except _BROKEN:
            elements = []
        try:
            curtain = list(self.model.by_type("IfcCurtainWall"))
        except _BROKEN:
            curtain = []
        self.n_walls = len(elements) + len(curtain)
        for el in curtain:
            self.skip(el, "curtain wall", "a curtain wall is not masonry")
        if not elements:
            if curtain:
                return []
            raise CadImportError("the IFC file contains no walls (no IfcWall): no masonry to lay", code="no_walls")
        storeys = self.opts.storey_filter()
        need_kernel = []
        plans = []
        for el in elements:
            storey, elev = self.storey_of(el)
            if storeys is not None and (storey or "") not in storeys:
                continue
            try:
                exact = self.exact_body(el)
            except SkipWall as exc:
                self.skip(el, exc.reason, str(exc))
                continue
            except _BROKEN as exc:
                self.skip(el, "unreadable", f"cannot be read ({type(exc).__name__}: {exc})")
                continue
            if exact is None:
                need_kernel.append(el)
                for part in self.parts(el):
                    try:
                        if self.exact_corners(part) is None:
                            need_kernel.append(part)
                    except (SkipWall, *_BROKEN):
                        pass
            plans.append((el, exact, storey, elev))
            try:
                for rel in getattr(el, "HasOpenings", None) or []:
                    op = rel.RelatedOpeningElement
                    try:
                        if self.exact_corners(op) is None:
                            need_kernel.append(op)
                    except SkipWall:
                        pass  # read again (and warned about) with the wall's openings
            except _BROKEN:
                pass
        if storeys is not None and not plans:
            names = sorted({(self.storey_of(el)[0] or "") for el in elements})
            raise CadImportError(f"no wall on storey {', '.join(sorted(storeys))}: the storeys are "
                                 + ", ".join(repr(n) for n in names), code="invalid_options", path="storeys")
        self.meshes = kernel_meshes(self.model, need_kernel, scale=self.s) if need_kernel else {}
        out: list[LeafWall] = []
        for el, exact, storey, elev in plans:
            try:
                out.extend(self.wall(el, exact, storey, elev))
            except SkipWall as exc:
                self.skip(el, exc.reason, str(exc))
            except _Skip as exc:
                self.skip(el, "unreadable", str(exc))
            except _BROKEN as exc:
                self.skip(el, "unreadable", f"cannot be read ({type(exc).__name__}: {exc})")
        return out

    # ------------------------------------------------------------------ helpers
    def placement(self, el) -> np.ndarray:
        """:func:`_object_placement` of ``el``, once per element (each wall's is needed for its
        corners and its frame, each storey's for every wall on it)."""
        key = el.id()
        m = self._placements.get(key)
        if m is None:
            m = self._placements[key] = _object_placement(el)
        return m.copy()

    def storey_of(self, el) -> tuple[Optional[str], float]:
        import ifcopenshell.util.element

        try:
            c = ifcopenshell.util.element.get_container(el)
            while c is not None and not c.is_a("IfcBuildingStorey"):
                c = ifcopenshell.util.element.get_aggregate(c)
            if c is None:
                return None, 0.0
            z = self.placement(c)[2, 3] * self.s
            return (c.Name or c.LongName or f"#{c.id()}"), float(z if abs(z) > TOL else float(c.Elevation or 0.0) * self.s)
        except (_Skip, *_BROKEN):
            return None, 0.0

    def storey_correction(self, el) -> float:
        """A storey's Elevation when its placement does not already carry it [m] (warned once)."""
        import ifcopenshell.util.element

        try:
            c = ifcopenshell.util.element.get_container(el)
            if c is None or not c.is_a("IfcBuildingStorey") or c.Elevation is None:
                return 0.0
            z_pl = self.placement(c)[2, 3] * self.s
            elev = float(c.Elevation) * self.s
        except (_Skip, *_BROKEN):
            return 0.0
        if abs(z_pl) < TOL and abs(elev) > TOL:
            if c.id() not in self._warned_storeys:
                self._warned_storeys.add(c.id())
                self.warn(c, f"placement at z=0 but Elevation {elev:.4f} m; the Elevation is added")
            return elev
        return 0.0

    def parts(self, el) -> list:
        out = []
        for rel in getattr(el, "IsDecomposedBy", None) or []:
            out.extend(rel.RelatedObjects or [])
        return out

    def exact_corners(self, el, vertical: bool = False) -> Optional[np.ndarray]:
        """World corners [m] of a body made only of vertical extrusions, else None (the
        geometry kernel builds it). Raises SkipWall for a broken placement or body, which the
        kernel is not given (a hostile file must not reach native code)."""
        try:
            m = self.placement(el)
        except (_Skip, *_BROKEN) as exc:
            raise SkipWall("unreadable", f"its placement cannot be read ({exc})") from None
        body = _representation(el, "Body")
        if body is None:
            return None
        try:
            items = list(body.Items)
            if any(_has_boolean(it) for it in items):
                return None
            solids: list = []
            for it in items:
                _solids(it, np.eye(4), solids)
        except _Skip:
            return None  # an item type read only by the kernel (B-rep, surface model, ...)
        except _BROKEN as exc:
            raise SkipWall("unreadable", f"its body cannot be read ({type(exc).__name__}: {exc})") from None
        if not solids:
            return None
        rot = m[:3, :3]
        world = []
        for corners, d in solids:
            d_w = rot @ d
            if vertical and np.linalg.norm(d_w[:2]) > TOL_DIR * np.linalg.norm(d_w):
                raise SkipWall("unreadable", "its body is not a vertical extrusion (a leaning wall)")
            world.append((rot @ corners.T).T * self.s + m[:3, 3] * self.s)
        return np.vstack(world)

    def exact_body(self, el) -> Optional[np.ndarray]:
        """A wall's exact corners: its extrusions must be vertical (a leaning wall is skipped)."""
        return self.exact_corners(el, vertical=True)

    def body_points(self, el, exact) -> tuple[np.ndarray, Optional[Mesh]]:
        if exact is not None:
            return exact, None
        mesh = self.meshes.get(el.id())
        exact_parts = []
        for part in self.parts(el):
            pm = self.meshes.get(part.id())
            if pm is not None:
                mesh = pm if mesh is None else mesh.merged(pm)
                continue
            try:
                corners = self.exact_corners(part)
            except SkipWall:
                corners = None
            if corners is not None:
                exact_parts.append(corners)
        if mesh is None and not exact_parts:
            raise SkipWall("unreadable", "the geometry kernel gives no solid for its body")
        if mesh is None:
            return np.vstack(exact_parts), None
        pts = np.vstack([mesh.verts, *exact_parts]) if exact_parts else mesh.verts
        return pts, mesh

    def frame(self, el, pts: np.ndarray, mesh: Optional[Mesh], exact: bool) -> Body:
        m = self.placement(el)
        rot = m[:3, :3]
        if abs(rot[2, 2]) < 1 - 1e-6:
            raise SkipWall("unreadable", "its placement is tilted (local z is not vertical)")
        origin = m[:3, 3] * self.s
        axis = _representation(el, "Axis")
        if axis is not None and axis.Items:
            ap, straight = _curve_points(axis.Items[0])
            if not straight:
                raise SkipWall("curved", "its axis is curved (walls must be straight)")
            if len(ap) < 2:
                raise SkipWall("unreadable", "its axis has fewer than two points")
            pw = (rot @ ap.T).T * self.s + origin
            a, b = pw[0, :2], pw[-1, :2]
            length = float(np.hypot(*(b - a)))
            if length < TOL:
                raise SkipWall("unreadable", "its axis has zero length")
            u = (b - a) / length
            off = (pw[:, :2] - a) @ np.array([-u[1], u[0]])
            if np.max(np.abs(off)) > 1e-4:
                raise SkipWall("curved", "its axis is a polyline with bends (split it into straight walls)")
        else:
            u = rot[:2, 0] / max(np.linalg.norm(rot[:2, 0]), 1e-12)
            a, length = origin[:2], None
        n = np.array([-u[1], u[0]])
        e = extents(pts, a, u, n)
        if length is None:
            a = a + u * e.s0
            length = e.s1 - e.s0
            e = extents(pts, a, u, n)
        if e.z1 - e.z0 <= TOL:
            raise SkipWall("unreadable", "its body has no height")
        y = rot[:2, 1] / max(np.linalg.norm(rot[:2, 1]), 1e-12)
        ly = float(np.sign(y @ n)) or 1.0
        # local y of the axis line: the axis lies at local y = its offset from the placement
        y_axis = float(((a - origin[:2]) @ rot[:2, 1]) / max(np.linalg.norm(rot[:2, 1]) ** 2, 1e-12))
        return Body(a, u, n, float(length), e.s0, e.s1, e.t0, e.t1, e.z0, e.z1, ly, y_axis, mesh, exact)

    # ------------------------------------------------------------------ one wall
    def wall(self, el, exact, storey, elev) -> list[LeafWall]:
        pts, mesh = self.body_points(el, exact)
        body = self.frame(el, pts, mesh, exact is not None)
        props = self.wallbuilder_pset(el)
        leaves = self.leaves(el, body, props)
        gid = str(getattr(el, "GlobalId", None) or f"#{el.id()}")
        name = str(el.Name or gid)
        if mesh is not None:
            vol_total = mesh.volume
        else:
            vol_total = (body.s1 - body.s0) * (body.t1 - body.t0) * (body.z1 - body.z0)
        out = []
        body_w = body.t1 - body.t0
        dz = self.storey_correction(el)
        for k, (t0, t1, choice, text) in enumerate(leaves):
            tc = (t0 + t1) / 2
            # the leaf's length: the axis, or the body where the axis is shorter/longer than it
            s_lo, s_hi = 0.0, body.length
            start = body.a + body.u * s_lo + body.n * tc
            end = body.a + body.u * s_hi + body.n * tc
            height = body.z1 - body.z0
            leaf = LeafWall(el, gid, name, start, end, body.z0 + dz, height, choice.thickness, body_w, choice, props,
                            storey, elev, leaf_index=k, rule_text=text,
                            kernel_volume=vol_total * (t1 - t0) / max(body_w, 1e-9))
            if mesh is not None:
                samples = np.arange(s_lo + SAMPLE / 2, s_hi, SAMPLE)
                top = top_profile(mesh, body.a, body.u, samples)
                if np.any(np.isfinite(top)):
                    leaf.top = (samples - s_lo, top - body.z0)
                    leaf.height = float(np.nanmax(top) - body.z0)
            leaf.openings = self.openings(el, leaf, body, tc, choice.thickness)
            out.append(leaf)
        return out

    def leaves(self, el, body: Body, props: dict) -> list[tuple[float, float, MasonryChoice, str]]:
        """(t0, t1, choice, rule text) of each masonry leaf, t across the wall along ``n`` [m]."""
        layers, kind = build_up(el, self.s)
        if kind == "none":
            # a wall made of parts (IfcWallElementedCase, ArchiCAD composites): the parts' materials
            for part in self.parts(el):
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
        elif kind == "list" and self.named_layers(el, body_w):
            # thicknesses from a Revit-style type name; the first (exterior) layer on the left
            named = self.named_layers(el, body_w)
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

    def named_layers(self, el, body_w: float) -> list[tuple[str, float]]:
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

    def wallbuilder_pset(self, el) -> dict[str, Any]:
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
                out[key] = float(v) * self.s
        return out

    # ------------------------------------------------------------------ openings
    def openings(self, wall, leaf: LeafWall, body: Body, tc: float, thickness: float) -> list:
        out = []
        for rel in getattr(wall, "HasOpenings", None) or []:
            op = rel.RelatedOpeningElement
            try:
                try:
                    pts = self.exact_corners(op)
                except SkipWall as exc:
                    raise _Skip(str(exc)) from None
                if pts is None:
                    mesh = self.meshes.get(op.id())
                    if mesh is None:
                        raise _Skip("the geometry kernel gives no solid for it")
                    pts = mesh.verts
                e = extents(pts, body.a, body.u, body.n)
                if e.t1 < tc - thickness / 2 + TOL or e.t0 > tc + thickness / 2 - TOL:
                    continue  # it does not cut this leaf
                s0, s1 = max(0.0, e.s0), min(body.length, e.s1)
                if s1 - s0 < MIN_OPENING:
                    if e.s1 - e.s0 >= MIN_OPENING:
                        self.warn(op, f"lies beyond the end of {element_label(wall)}; ignored for it")
                    continue
                if e.s0 < -1e-4 or e.s1 > body.length + 1e-4:
                    self.warn(op, f"runs past the end of {element_label(wall)} "
                                  f"({e.s0:.3f}..{e.s1:.3f} m along a {body.length:.3f} m wall); cut to the wall")
                kind, filler = "opening", None
                for frel in getattr(op, "HasFillings", None) or []:
                    f_el = frel.RelatedBuildingElement
                    if f_el is not None and f_el.is_a("IfcDoor"):
                        kind, filler = "door", f_el
                    elif f_el is not None and f_el.is_a("IfcWindow"):
                        kind, filler = "window", f_el
                name = op.Name or (filler.Name if filler is not None else None) or f"O{op.id()}"
                out.append((s0, s1, e.z0 - body.z0, e.z1 - body.z0, kind, str(name)))
            except (_Skip, *_BROKEN) as exc:
                self.warn(op, f"cannot be read ({exc}); skipped")
        out.sort()
        return out


__all__ = ["LeafWall", "SkipWall", "WallReader", "element_label"]
