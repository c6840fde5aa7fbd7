"""The floor an imported storey's walls stand on, for the plan's ``site.floor`` (:mod:`kbts.site_floor`).

When the walls imported all belong to one storey that stands off the ground (their lowest base at
least :data:`kbts.site_floor.AUTO_RISE` from z = 0, a storey imported on its own: ``storeys``
option, ``wallbuilder plan --storey``), the vehicle is set on that storey's slab to build them:

- ``z``: the walls' lowest base [m] (what the masonry, and the vehicle beside it, stand on; a
  storey's ``Elevation`` is often the finished floor, above the raw slab);
- ``outline``: the ``IfcSlab`` bodies whose top lies within ``SLAB_TOL`` of that level and
  within ``NEAR`` of the walls (any storey holds them: the slab under an upper storey is often
  the ceiling of the one below), projected to plan and joined with the walls' own footprints
  (walls may stand on the walls below or a shelf, past the slab's edge), gaps up to twice
  ``NEAR`` closed; the piece under most of the walls. Its holes
  (a stairwell) become ``site.obstacles`` (``slab-opening-N``, ``HOLE_HEIGHT`` tall: the vehicle
  must not drive into them; too low to hide a reflector). No slab found: no outline (the site
  planner takes the walls' outer hull).

Lengths [m], the plan's frame (the local origin shift already applied to the walls is applied
here too).
"""
from __future__ import annotations

import logging

import numpy as np
import shapely

from kbts.site_floor import AUTO_RISE

log = logging.getLogger(__name__)

SLAB_TOL = 0.35  # [m] a slab whose top lies this near the floor level carries it (screed, insulation)
NEAR = 0.5  # [m] a slab this near the walls carries them (a veneer stands off the slab's edge on a shelf);
# gaps narrower than twice this between slab and walls are closed (the inner leaf stands there)
HOLE_HEIGHT = 0.05  # [m] a slab opening as an obstacle
MIN_HOLE = 0.05  # [m^2] smaller holes (a pipe's sleeve) are ignored


def _footprint(mesh) -> shapely.Geometry | None:
    """The plan projection of a triangulated body (union of its non-degenerate triangles)."""
    v = np.asarray(mesh.verts, float)
    f = np.asarray(mesh.faces, int)
    if len(f) == 0:
        return None
    tri = v[f][:, :, :2]
    a = 0.5 * np.abs((tri[:, 1, 0] - tri[:, 0, 0]) * (tri[:, 2, 1] - tri[:, 0, 1])
                     - (tri[:, 2, 0] - tri[:, 0, 0]) * (tri[:, 1, 1] - tri[:, 0, 1]))
    tri = tri[a > 1e-8]
    if len(tri) == 0:
        return None
    return shapely.union_all(shapely.polygons(np.concatenate([tri, tri[:, :1]], axis=1))).buffer(1e-4).buffer(-1e-4)


def _wall_feet(walls: list[dict]) -> list:
    out = []
    for w in walls:
        a, b, t = np.asarray(w["start"], float), np.asarray(w["end"], float), float(w["thickness"])
        d = b - a
        n = float(np.hypot(*d))
        u = d / n if n > 0 else np.array([1.0, 0.0])
        out.append(shapely.LineString([a - u * t / 2, b + u * t / 2]).buffer(t / 2, cap_style="flat",
                                                                               join_style="mitre"))
    return out


def storey_floor(model, walls: list[dict], scale: float, shift, warnings: list[str]) -> dict | None:
    """The plan's ``site.floor`` (and the slab's holes as obstacles, key ``obstacles``) for the
    imported ``walls`` (plan dicts [m]), or None when they stand on the ground or on several
    storeys (module docstring)."""
    if not walls or len({w.get("storey") for w in walls}) != 1:
        return None
    z = min(float(w.get("base_z", 0.0)) for w in walls)
    if abs(z) < AUTO_RISE:
        return None
    out: dict = {"z": round(z, 6)}
    try:
        slabs = list(model.by_type("IfcSlab"))
    except (RuntimeError, AttributeError):
        slabs = []
    feet = shapely.union_all(_wall_feet(walls))
    parts = []
    if slabs:
        from kbts.importers.ifc_geometry import kernel_meshes

        sx, sy = (float(shift[0]), float(shift[1])) if shift else (0.0, 0.0)
        for m in kernel_meshes(model, slabs, scale=scale, subtract_openings=True).values():
            top = float(np.max(m.verts[:, 2])) if len(m.verts) else -1e9
            if abs(top - z) > SLAB_TOL:
                continue
            g = _footprint(m)
            if g is None or g.is_empty:
                continue
            g = shapely.affinity.translate(g, -sx, -sy)
            if g.distance(feet) <= NEAR:
                parts.append(g)
    if not parts:
        warnings.append(f"storey {walls[0].get('storey')!r}: no IfcSlab found at the walls' base ({z:.3f} m): "
                        "the vehicle's floor is taken as the walls' outer hull")
        return out
    region = shapely.union_all(parts + [feet.buffer(1e-3)]).buffer(NEAR, join_style="mitre").buffer(
        -NEAR, join_style="mitre")
    pieces = sorted(getattr(region, "geoms", [region]), key=lambda p: -p.intersection(feet).area)
    poly = shapely.simplify(pieces[0], 1e-3)
    if not isinstance(poly, shapely.Polygon) or poly.area <= 0:
        return out
    out["outline"] = [[round(x, 6), round(y, 6)] for x, y in list(poly.exterior.coords)[:-1]]
    holes = [shapely.Polygon(r) for r in poly.interiors]
    holes = [h for h in holes if h.area >= MIN_HOLE]
    if holes:
        out["obstacles"] = [{"id": f"slab-opening-{k + 1}",
                             "polygon": [[round(x, 6), round(y, 6)] for x, y in list(h.exterior.coords)[:-1]],
                             "height": HOLE_HEIGHT} for k, h in enumerate(holes)]
    log.info("storey floor at %.3f m: slab outline of %d points, %d opening(s)", z, len(out["outline"]), len(holes))
    return out


__all__ = ["storey_floor"]
