"""The leaves of an imported cavity wall tied to each other: the plan's ``ties`` field.

A CAD wall whose build-up holds two masonry layers with a cavity between them (brick on block)
becomes two leaves (:mod:`kbts.importers.ifc_wall_leaves`), each one or more plan walls (a gable
leaf is cut into strips: :mod:`kbts.importers.plan_walls`). :func:`tie_leaves` gives each plan
wall of a leaf ``ties: {"kind": "cavity", "to": [...]}`` naming the plan walls of the next leaf
(outside in) that face it along part of its length and height, so the layout places the ties
(:mod:`kbts.wall_ties`). Leaves that touch, are not parallel, or stand as far apart as the
catalogue's longest tie or farther are not tied (said in a warning). Lengths [m].
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from kbts.wall_tie_pairs import PARALLEL_DEG, TOL, pair_geometry


@dataclass(frozen=True)
class _W:
    """The geometry of a plan wall dict that :func:`kbts.wall_ties.pair_geometry` reads."""

    start: tuple[float, float]
    end: tuple[float, float]
    thickness: float
    base_z: float
    height: float

    @property
    def length(self) -> float:
        return math.hypot(self.end[0] - self.start[0], self.end[1] - self.start[1])

    @property
    def direction(self) -> tuple[float, float]:
        n = self.length or 1.0
        return ((self.end[0] - self.start[0]) / n, (self.end[1] - self.start[1]) / n)


def _geom(w: dict) -> _W:
    return _W(tuple(w["start"]), tuple(w["end"]), float(w["thickness"]), float(w.get("base_z", 0.0)), float(w["height"]))


def tie_leaves(leaves: list[tuple[str, int, list[dict]]], longest_tie, warnings: list[str]) -> int:
    """Set ``ties`` on the plan walls (dicts, in place) of each element's leaves:
    ``leaves`` = (element id, leaf index, its plan walls); ``longest_tie(wall dict)`` the
    catalogue's longest tie for that wall's brick [m] (None: no tie rule). Returns the number of
    walls tied."""
    by_el: dict[str, dict[int, list[dict]]] = {}
    for guid, k, ws in leaves:
        by_el.setdefault(guid, {}).setdefault(k, []).extend(ws)
    n = 0
    for guid, ks in by_el.items():
        order = sorted(ks)
        for k0, k1 in zip(order[:-1], order[1:]):
            for a in ks[k0]:
                ga = _geom(a)
                to = []
                for b in ks[k1]:
                    g = pair_geometry(ga, _geom(b))
                    if g.angle > PARALLEL_DEG or g.a1 - g.a0 <= TOL or g.z1 - g.z0 <= TOL or g.gap <= TOL:
                        continue
                    lim = longest_tie(a)
                    if lim is None:
                        continue
                    if g.gap >= lim - TOL:
                        warnings.append(f"{guid}: leaves {a['id']!r} and {b['id']!r} stand {g.gap * 1e3:.0f} mm apart, "
                                        f"as far as the catalogue's longest tie ({lim * 1e3:.0f} mm) or farther: not tied")
                        continue
                    to.append(b["id"])
                if to:
                    a["ties"] = {"kind": "cavity", "to": to}
                    n += 1
    return n


__all__ = ["tie_leaves"]
