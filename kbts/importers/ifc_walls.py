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
   unless a ``Wallbuilder_Wall`` property set or the material map names the brick (steps 2-3:
   :mod:`kbts.importers.ifc_wall_leaves`; the records: :mod:`kbts.importers.ifc_wall_model`).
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
from collections import Counter
from typing import Optional

import numpy as np

from kbts.importers.cad_common import CadImportError, ImportOptions, material_table
from kbts.importers.ifc_geometry import Mesh, extents, kernel_meshes, top_profile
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
from kbts.importers.ifc_wall_leaves import JOINT_PROPS, PLAN_DEFAULTS, LeafChooser, wallbuilder_pset
from kbts.importers.ifc_wall_model import Body, LeafWall, SkipWall, element_label
from kbts.masonry_choice import load_knowledge

log = logging.getLogger(__name__)

MIN_OPENING = 0.05  # [m] an opening cut narrower than this by the wall's end is dropped
LEVEL_TOP = 0.02  # [m] a top varying less than this is level
SAMPLE = 0.01  # [m] spacing of top-profile samples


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
        self.chooser = LeafChooser(opts, catalog, self.knowledge, self.table, scale, self.warn)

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
        props = wallbuilder_pset(el, self.s)
        leaves = self.chooser.leaves(el, body, props, self.parts(el))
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


# the wall records and the leaf rules, importable from here as before the split
__all__ = ["JOINT_PROPS", "PLAN_DEFAULTS", "Body", "LeafWall", "SkipWall", "WallReader", "element_label"]
