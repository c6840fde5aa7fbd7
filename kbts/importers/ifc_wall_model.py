"""The records of one IFC wall while it is read: its body, its masonry leaves, why it is skipped.

:class:`Body` is the body in the wall's own frame, :class:`LeafWall` a masonry leaf (later plan
walls), :class:`SkipWall` why a wall or leaf is not laid; used by the reader
:mod:`kbts.importers.ifc_walls` and the DXF importer's leaves."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional

import numpy as np

from kbts.importers.ifc_geometry import Mesh
from kbts.importers.ifc_parse import _BROKEN
from kbts.masonry_choice import MasonryChoice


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


__all__ = ["Body", "LeafWall", "SkipWall", "element_label"]
