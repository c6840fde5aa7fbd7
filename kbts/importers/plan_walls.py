"""Imported masonry leaves -> plan-document walls; gables as stepped strips; a local origin.

:func:`leaf_walls` writes one leaf as plan walls (metres, site frame). A leaf whose top is
level is one wall; one with a gable or sloped top becomes collinear strips, each at least one
unit long, not cut inside an opening, as high as the solid's mean top over the strip rounded
to whole courses: the layout lays collinear walls of one kind as one bonded run, so each
course ends where the solid ends. :func:`local_origin` moves far-away models (survey
coordinates) near the origin and returns the shift back to the model's coordinates.
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from kbts.importers.cad_common import r, unique_id

FAR = 10_000.0  # [m] a model farther than this from the origin is moved to a local origin
LEVEL = 0.02  # [m]
LINTEL_MARGIN = 0.015  # [m] kept beyond a lintel's end: the layout may shift it by a joint
MIN_SILL = 0.0


# bonds whose walls are one brick length thick (a stub of them can be laid in headers)
THROUGH_BONDS = ("english", "flemish")

def _courses(h: float, pitch: float) -> int:
    return int(math.floor(h / pitch + 0.5 + 1e-9))


def _strips(leaf, brick, pitch: float) -> list[tuple[float, float, float]]:
    """(s0, s1, height) strips along the leaf [m]."""
    length = float(np.linalg.norm(leaf.end - leaf.start))
    if leaf.top is None:
        return [(0.0, length, leaf.height)]
    s, top = leaf.top
    ok = np.isfinite(top)
    if not np.any(ok):
        return [(0.0, length, leaf.height)]
    grid = np.arange(0.005, length, 0.01)
    prof = np.interp(grid, s[ok], top[ok])  # extended ends take the nearest top
    if prof.max() - prof.min() < LEVEL or len(grid) < 2:
        return [(0.0, length, float(prof.max()))]
    n_at = np.array([_courses(h, pitch) for h in prof])
    unit = brick.length + 0.02
    # forbidden cut positions: inside openings (with a unit's margin so strips stay whole)
    def blocked(x: float) -> bool:
        return any(o[0] - 1e-6 < x < o[1] + 1e-6 for o in leaf.openings)
    cuts = [0.0]
    for k in range(1, len(grid)):
        if n_at[k] != n_at[k - 1]:
            x = float(grid[k] - 0.005)
            if x - cuts[-1] >= unit and length - x >= unit and not blocked(x):
                cuts.append(x)
    cuts.append(length)
    out = []
    for a, b in zip(cuts[:-1], cuts[1:]):
        m = (grid >= a) & (grid <= b)
        h = float(prof[m].mean()) if np.any(m) else leaf.height
        out.append((a, b, max(pitch, _courses(h, pitch) * pitch)))
    # openings must stay below their strip's top
    merged: list[list[float]] = []
    for a, b, h in out:
        if merged and abs(merged[-1][2] - h) < 1e-9:
            merged[-1][1] = b
        else:
            merged.append([a, b, h])
    return [tuple(m) for m in merged]


class LeafNotLaid(Exception):
    """A leaf that cannot be laid: ``reason`` is the import table's category."""

    def __init__(self, reason: str, message: str) -> None:
        super().__init__(message)
        self.reason = reason


class NoLintel(LeafNotLaid):
    """An opening no catalogue lintel spans: the leaf cannot be laid."""

    def __init__(self, message: str) -> None:
        super().__init__("no lintel spans an opening", message)


def _overhang(catalog, width: float, thickness: float, brick, bed: float, worst: bool = False) -> float:
    """How far the lintel the layout will choose for a clear ``width`` reaches past a side [m]:
    centred, or (``worst``) shifted as far as the layout may shift it to the bond's joints
    (its spare length less one minimum bearing)."""
    from kbts.openings import choose_lintel

    lt = choose_lintel(catalog, width, thickness, brick.height, bed)
    spare = lt.length - width
    ext = spare - lt.min_bearing if worst else spare / 2
    return max(lt.min_bearing, ext) + LINTEL_MARGIN


def fit_openings(leaf, length: float, catalog, brick, warnings: list[str]) -> list:
    """The leaf's openings made buildable: each with its lintel clear of the junctions on the
    leaf, of the wall's ends (a pier at least one bearing long) and of the next opening's
    lintel (two openings whose lintels would share a pier too short for both become one)."""
    c = leaf.choice
    ops = sorted(leaf.openings)
    zones = [(s - (t / 2 + c.head_joint), s + (t / 2 + c.head_joint)) for s, t in leaf.junctions]
    zones += [(-1e9, 0.0), (length, 1e9)]
    from kbts.errors import CatalogError

    out = []
    for o in ops:
        s0, s1 = o[0], o[1]
        try:
            _overhang(catalog, s1 - s0, c.thickness, brick, c.bed_joint)
        except CatalogError as exc:
            raise NoLintel(f"opening {o[5]!r}: {exc.message}") from None
        for _ in range(4):
            ext = _overhang(catalog, s1 - s0, c.thickness, brick, c.bed_joint, worst=True)
            moved = False
            for z0, z1 in zones:
                if s0 - ext < z1 and s1 + ext > z0:
                    if (s0 + s1) / 2 > (z0 + z1) / 2:
                        s0, moved = max(s0, z1 + ext), True
                    else:
                        s1, moved = min(s1, z0 - ext), True
            if not moved:
                break
        if s1 - s0 < 0.2:
            warnings.append(f"opening {o[5]!r} of {leaf.guid}: no room for it and its lintel beside the wall's "
                            "end or junction; left out (laid as masonry)")
            continue
        if abs(s0 - o[0]) > 1e-6 or abs(s1 - o[1]) > 1e-6:
            warnings.append(f"opening {o[5]!r} of {leaf.guid}: cut to {s1 - s0:.3f} m (from {o[1] - o[0]:.3f} m) so "
                            "its lintel bears on masonry clear of the wall's end and junctions")
        out.append([s0, s1, *o[2:]])
    merged: list = []
    for o in out:
        if merged:
            p = merged[-1]
            need = _overhang(catalog, p[1] - p[0], c.thickness, brick, c.bed_joint) + \
                _overhang(catalog, o[1] - o[0], c.thickness, brick, c.bed_joint) + c.head_joint
            if o[0] - p[1] < need:
                warnings.append(f"openings {p[5]!r} and {o[5]!r} of {leaf.guid} are {max(0.0, o[0] - p[1]):.3f} m "
                                "apart, too little for both lintels' bearings: laid as one opening")
                merged[-1] = [p[0], max(p[1], o[1]), min(p[2], o[2]), max(p[3], o[3]), p[4], p[5]]
                continue
        merged.append(o)
    return [tuple(o) for o in merged]


def leaf_walls(leaf, catalog, used_ids: set[str], used_op_ids: set[str], warnings: list[str]) -> list[dict]:
    """The plan walls of one leaf (see the module docstring)."""
    c = leaf.choice
    brick = catalog.bricks[c.brick]
    pitch = brick.height + c.bed_joint
    u = (leaf.end - leaf.start)
    length = float(np.linalg.norm(u))
    bond = c.bond
    unit = brick.width if bond == "header" else brick.length
    if length < unit and bond in THROUGH_BONDS and length >= brick.width:
        # a one-brick wall shorter than a stretcher (a stub between walls it butts into): laid
        # in headers, each through the wall, and cut headers, as a bricklayer lays a short pier
        warnings.append(f"{leaf.guid}: {length:.3f} m long after its junctions, shorter than one {c.brick} "
                        f"stretcher ({unit:.3f} m): laid in header bond instead of {bond} (headers through the wall and cut "
                        "headers, as a short pier)")
        bond, unit = "header", brick.width
    if length < unit:
        raise LeafNotLaid("shorter than one unit", f"{length:.3f} m long after its junctions, shorter than one "
                          f"{c.brick} ({unit:.3f} m)")
    u = u / length
    leaf.openings = [o for o in leaf.openings if o[1] - o[0] >= 0.05 and o[3] > 0.05]
    for _ in range(4):  # a merged opening has a longer lintel: fit again until nothing changes
        before = list(leaf.openings)
        if not before:
            break
        leaf.openings = fit_openings(leaf, length, catalog, brick, warnings)
        if leaf.openings == before:
            break
    strips = _strips(leaf, brick, pitch)
    base = leaf.name if leaf.leaf_index == 0 else f"{leaf.name} leaf {leaf.leaf_index + 1}"
    out = []
    for k, (s0, s1, h) in enumerate(strips):
        wid = unique_id(base if len(strips) == 1 else f"{base} #{k + 1}", used_ids)
        a, b = leaf.start + u * s0, leaf.start + u * s1
        ops = []
        for o0, o1, z0, z1, kind, name in leaf.openings:
            lo, hi = max(o0, s0), min(o1, s1)
            if hi - lo < 0.05 or z1 <= 0.05:
                continue
            sill = max(MIN_SILL, z0)
            head = min(z1, h)
            if head - sill < 0.05:
                continue
            if z1 > h + 1e-4:
                warnings.append(f"opening {name!r} of {leaf.guid}: head {z1:.3f} m is above the wall height "
                                f"{h:.3f} m; cut to it")
            ops.append({"id": unique_id(name, used_op_ids), "kind": kind if sill > 0 or kind != "window" else kind,
                        "offset": r(lo - s0), "width": r(hi - lo), "sill": r(sill), "head": r(head)})
        ops.sort(key=lambda o: o["offset"])
        # openings that overlap along the wall (several leaves, cut windows) merge into one
        merged: list[dict] = []
        for o in ops:
            if merged and o["offset"] < merged[-1]["offset"] + merged[-1]["width"] - 1e-6:
                m = merged[-1]
                end = max(m["offset"] + m["width"], o["offset"] + o["width"])
                m["width"] = r(end - m["offset"])
                m["sill"], m["head"] = min(m["sill"], o["sill"]), max(m["head"], o["head"])
                continue
            merged.append(o)
        w: dict[str, Any] = {
            "id": wid, "start": [r(a[0]), r(a[1])], "end": [r(b[0]), r(b[1])], "base_z": r(leaf.base_z),
            "height": r(h), "thickness": r(c.thickness), "brick": c.brick, "bond": bond, "mortar": c.mortar,
            "bed_joint": r(c.bed_joint), "head_joint": r(c.head_joint), "openings": merged,
            "source": leaf.guid,
        }
        if c.rule == "plan defaults":  # the plan's defaults apply: the wall names only what the file gave
            for key in ("brick", "bond", "mortar", "bed_joint", "head_joint"):
                if key not in leaf.props and not (key == "bond" and bond != c.bond):
                    w.pop(key)
        elif c.rule in ("named brick", "Wallbuilder_Wall"):
            # the file's own values: joints only where it gave them (else the plan defaults)
            for key in ("bed_joint", "head_joint"):
                if key not in leaf.props:
                    w.pop(key)
            if "mortar" not in leaf.props:
                w.pop("mortar")
            if "bond" not in leaf.props and c.rule == "named brick" and bond == "stretcher":
                w.pop("bond")
        for key in ("head_joint_tolerance",):
            if key in leaf.props:
                w[key] = r(leaf.props[key])
        if leaf.storey is not None:
            w["storey"] = str(leaf.storey)[:200]
        out.append(w)
    return out


def local_origin(walls: list[dict]) -> list[float] | None:
    """The shift [x, y, 0] (m, whole metres) that brings walls farther than :data:`FAR` from the
    origin near it, subtracted in place; None when they are near already. The model's
    coordinates are the plan's plus the shift."""
    if not walls:
        return None
    pts = np.array([p for w in walls for p in (w["start"], w["end"])], float)
    if np.max(np.abs(pts)) <= FAR:
        return None
    shift = np.floor(pts.min(axis=0))
    for w in walls:
        for key in ("start", "end"):
            w[key] = [r(w[key][0] - shift[0]), r(w[key][1] - shift[1])]
    return [float(shift[0]), float(shift[1]), 0.0]


__all__ = ["FAR", "LeafNotLaid", "NoLintel", "fit_openings", "leaf_walls", "local_origin"]
