"""Site-planning result types: the error, a vehicle stop and one brick's pick (:mod:`kbts.site`)."""
from __future__ import annotations

from dataclasses import dataclass

from kbts.errors import KbtsError


class SiteError(KbtsError):
    """Pallets, stations or routes cannot be planned; the message names what and why."""

    code = "site_error"


@dataclass(frozen=True)
class Station:
    """A vehicle stop: pose (x, y [m], yaw [rad]), the bricks laid from it (ids, in laying
    order), the pallets it picks from, ``revisit_of`` (an earlier station at the same pose)."""

    id: str
    x: float
    y: float
    yaw: float
    bricks: tuple[str, ...]
    pallets: tuple[str, ...]
    lintels: tuple[str, ...] = ()
    revisit_of: str | None = None

    def to_json(self) -> dict:
        d = {"id": self.id, "x": self.x, "y": self.y, "yaw": self.yaw, "bricks": list(self.bricks),
             "pallets": list(self.pallets)}
        if self.lintels:
            d["lintels"] = list(self.lintels)
        if self.revisit_of:
            d["revisit_of"] = self.revisit_of
        return d


@dataclass(frozen=True)
class Pick:
    """One brick's journey: index into the layout's brick table, station, pallet, slot, and the
    pick pose (x, y, z [m], yaw [rad], site frame)."""

    brick_index: int
    brick: str
    station: str
    pallet: str
    slot: int
    pick_pose: tuple[float, float, float, float]


