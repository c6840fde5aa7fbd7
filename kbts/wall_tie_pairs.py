"""The tied walls of a plan: which walls are the leaves of one cavity wall (or a veneer), their
geometry side by side, and the checks of the plan's ``ties`` fields.

A plan wall with ``ties`` (:class:`kbts.spec_model.Ties`) is either one leaf of a cavity wall
whose other leaf is the wall(s) ``to`` (``kind: "cavity"``), or a veneer tied to a frame that is
not masonry of the plan (``kind: "veneer"``). :func:`pairs` lists the tied pairs, :func:`groups`
the cavity walls (the strips of a gable leaf are one leaf), :func:`pair_geometry` how two leaves
stand (their common length along the first [m], the clear cavity [m], the angle [deg]) and
:func:`check_ties` refuses what is no cavity wall at all. Where the ties go on the laid bricks:
:mod:`kbts.wall_ties`. Frames: along the first wall from its start [m], site frame for z [m].
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from kbts.errors import PlanError
from kbts.spec_errors import _fmt_len

PARALLEL_DEG = 1.0  # leaves this close to parallel are one cavity wall [deg]
TOL = 1e-6  # [m]


@dataclass(frozen=True)
class PairGeometry:
    """Two leaves side by side: ``a0``..``a1`` their common length along wall a [m], ``gap`` the
    clear cavity between their faces [m], ``offset`` of b's centre line from a's, along a's left
    normal [m], ``angle`` between them [deg], ``z0``..``z1`` their common height (site) [m]."""

    a0: float
    a1: float
    gap: float
    offset: float
    angle: float
    z0: float
    z1: float


def pair_geometry(a, b) -> PairGeometry:
    """The :class:`PairGeometry` of plan walls a and b (either order of their directions)."""
    ua, ub = np.array(a.direction), np.array(b.direction)
    cross = abs(float(ua[0] * ub[1] - ua[1] * ub[0]))
    angle = math.degrees(math.asin(min(1.0, cross)))
    na = np.array([-ua[1], ua[0]])
    p0, p1 = np.array(b.start) - np.array(a.start), np.array(b.end) - np.array(a.start)
    offset = float((p0 @ na + p1 @ na) / 2)
    s0, s1 = sorted((float(p0 @ ua), float(p1 @ ua)))
    return PairGeometry(max(0.0, s0), min(a.length, s1), abs(offset) - a.thickness / 2 - b.thickness / 2, offset,
                        angle, max(a.base_z, b.base_z), min(a.base_z + a.height, b.base_z + b.height))


def pairs(plan) -> list[tuple[int, int | None]]:
    """(wall index, partner index or None for a veneer) of every tied pair, each once."""
    ids = {w.id: i for i, w in enumerate(plan.walls)}
    out, seen = [], set()
    for i, w in enumerate(plan.walls):
        t = w.ties
        if t is None:
            continue
        if t.kind == "veneer":
            out.append((i, None))
            continue
        for pid in t.to or ():
            j = ids[pid]
            key = frozenset((i, j))
            if key not in seen:
                seen.add(key)
                out.append((i, j))
    return out


def check_ties(plan, catalog=None) -> None:
    """The plan's ``ties`` fields: partners that exist (not the wall itself), a cavity leaf's
    partner parallel (within 1 deg), facing it along part of its length and height, not
    intersecting it and, with ``catalog``, nearer than the longest tie of the rules; a veneer
    with its ``cavity`` and ``side``. Raises :class:`PlanError` naming the field."""
    u = plan.units
    ids = {w.id: i for i, w in enumerate(plan.walls)}
    for i, w in enumerate(plan.walls):
        t = w.ties
        if t is None:
            continue
        tp = f"walls[{i}].ties"
        if t.kind == "veneer":
            if t.to:
                raise PlanError("a veneer is tied to a frame that is not in the plan: give no 'to' (two masonry "
                                "leaves are kind \"cavity\")", code="invalid_value", path=f"{tp}.to")
            for name in ("cavity", "side"):
                if getattr(t, name) is None:
                    what = "the clear cavity from its back to the frame" if name == "cavity" else \
                        "the side of its frame, \"left\" or \"right\" seen from start to end"
                    raise PlanError(f"a veneer needs {name} ({what})", code="missing_field", path=f"{tp}.{name}")
            continue
        if not t.to:
            raise PlanError("a cavity wall's leaf names the wall(s) of its other leaf", code="missing_field",
                            path=f"{tp}.to")
        if t.cavity is not None or t.side is not None:
            raise PlanError("cavity and side are a veneer's: a cavity leaf's cavity is the gap to its partner",
                            code="invalid_value", path=f"{tp}.{'cavity' if t.cavity is not None else 'side'}")
        for k, pid in enumerate(t.to):
            pp = f"{tp}.to[{k}]"
            if pid not in ids:
                from kbts.errors import did_you_mean

                raise PlanError(f"tie partner {pid!r} of wall {w.id!r} is no wall of the plan"
                                f"{did_you_mean(pid, list(ids))}", code="unknown_tie_partner", path=pp)
            b = plan.walls[ids[pid]]
            if b.id == w.id:
                raise PlanError(f"wall {w.id!r} cannot be tied to itself", code="invalid_value", path=pp)
            g = pair_geometry(w, b)
            if g.angle > PARALLEL_DEG:
                raise PlanError(f"walls {w.id!r} and {pid!r} are not parallel ({g.angle:.1f} deg apart): the leaves "
                                "of a cavity wall run side by side", code="tie_not_parallel", path=pp)
            if g.a1 - g.a0 <= TOL or g.z1 - g.z0 <= TOL:
                raise PlanError(f"walls {w.id!r} and {pid!r} do not face each other (no common length or height): "
                                "they cannot be tied", code="tie_not_facing", path=pp)
            if g.gap < -TOL:
                raise PlanError(f"walls {w.id!r} and {pid!r} intersect ({_fmt_len(-g.gap, u)} into each other): the "
                                "leaves of a cavity wall stand apart", code="tie_leaves_intersect", path=pp)
            for other in t.to[:k]:  # the partners of one leaf are the strips of one other leaf
                o = plan.walls[ids[other]]
                if abs(pair_geometry(w, o).offset - g.offset) > max(o.thickness, b.thickness) / 2:
                    raise PlanError(f"walls {other!r} and {pid!r} lie on different sides of, or at different distances "
                                    f"from, wall {w.id!r}: a cavity wall has two leaves (tie a third one to its "
                                    "neighbour)", code="invalid_value", path=pp)
            if catalog is not None:
                from kbts.catalog.rules import resolve_masonry

                r = resolve_masonry(catalog, w.brick, w.mortar)
                if r.wall_tie_lengths is not None and g.gap >= max(r.wall_tie_lengths.value) - TOL:
                    longest = max(r.wall_tie_lengths.value)
                    raise PlanError(f"walls {w.id!r} and {pid!r} stand {_fmt_len(g.gap, u)} apart face to face, too far "
                                    f"for the catalogue's ties (the longest is {_fmt_len(longest, u)}, rule "
                                    f"{r.wall_tie_lengths.rule})", code="tie_cavity_too_wide", path=pp)


    for near, far in groups(plan):  # ties chained across three leaves (A to B, B to C beyond it)
        if len(far) < 2:
            continue
        a = plan.walls[near[0]]
        off = [pair_geometry(a, plan.walls[k]).offset for k in far]
        if max(off) - min(off) > max(plan.walls[k].thickness for k in far):
            i = next(k for k in near + far if plan.walls[k].ties is not None)
            raise PlanError(f"the walls tied with {a.id!r} ({', '.join(repr(plan.walls[k].id) for k in near + far)}) lie "
                            "on more than two lines: a cavity wall has two leaves", code="invalid_value",
                            path=f"walls[{i}].ties")


def groups(plan) -> list[tuple[list[int], list[int]]]:
    """The tied walls as cavity walls: (walls of one leaf, walls of the other; empty for a
    veneer), the leaf of the first wall naming a partner first. Walls linked by ``ties`` are one
    cavity wall; its walls lie on two lines (the strips of a gable leaf are collinear), told
    apart by their offset from the first wall's centre line."""
    parent = list(range(len(plan.walls)))

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    veneers = []
    for i, j in pairs(plan):
        if j is None:
            veneers.append(i)
        else:
            parent[find(i)] = find(j)
    comps: dict[int, list[int]] = {}
    for i, j in pairs(plan):
        if j is not None:
            for k in (i, j):
                comps.setdefault(find(k), [])
                if k not in comps[find(k)]:
                    comps[find(k)].append(k)
    out: list[tuple[list[int], list[int]]] = [([i], []) for i in veneers]
    for members in comps.values():
        a = plan.walls[members[0]]
        ua = np.array(a.direction)
        na = np.array([-ua[1], ua[0]])
        off = [float((np.array(plan.walls[k].start) + np.array(plan.walls[k].end)) / 2 @ na
                     - np.array(a.start) @ na) for k in members]
        near = [k for k, o in zip(members, off) if abs(o) <= a.thickness / 2]
        far = [k for k in members if k not in near]
        out.append((near, far))
    return out


__all__ = ["PARALLEL_DEG", "PairGeometry", "check_ties", "groups", "pair_geometry", "pairs"]
