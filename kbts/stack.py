"""Brick stacks on pallets: slot poses and depletion (issue 4 §2).

A pallet type (``kbts.catalog.PalletType``) stacks ``layers`` layers of ``rows`` x ``columns``
bricks; columns run along the pallet's x, rows along its y, slot centres ``slot_pitch_x`` /
``slot_pitch_y`` apart [m] and centred on the pallet; layers ``layer_height`` apart [m] (the
brick's height when not given) on the deck (``height`` [m] above the floor).
``brick_orientation`` "length_x" puts the brick's length along the pallet's x, "length_y"
along its y.

Slot numbering is the picking order: slot 0 is the first brick taken. The top layer is
emptied first; within a layer, rows from the pallet's -y side, columns from -x. The pick pose
of slot n is the brick's centre (x, y, z) [m] and yaw [rad] in the site frame.

:class:`StackState` tracks depletion along the build sequence: ``take(pallet_id)`` returns
the next slot of that pallet.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from kbts.errors import KbtsError
from motion.angles import wrap_angle


class StackError(KbtsError):
    """A pallet asked for more bricks than it holds, or an unknown pallet."""

    code = "stack_error"


@dataclass(frozen=True)
class PlacedPallet:
    """A pallet on site: id, catalogue type (PalletType), brick type id, centre (x, y) [m],
    yaw [rad]; for an auto pallet the KBTS rule that chose its spot and why
    (:mod:`kbts.pallet_place`); ``z`` [m] the level of the floor it stands on (0: the ground,
    :mod:`kbts.site_floor`)."""

    id: str
    type: object  # kbts.catalog.PalletType
    brick: str
    x: float
    y: float
    yaw: float
    rule: str | None = None  # e.g. "pallet-spot-shortest-transfers" (None: given in the plan)
    note: str | None = None
    z: float = 0.0  # [m] its floor's level

    @property
    def capacity(self) -> int:
        return int(self.type.rows * self.type.columns * self.type.layers)

    def footprint(self) -> np.ndarray:
        """(4, 2) corners [m] of the pallet deck."""
        from motion.site_map import box_corners

        return box_corners(self.x, self.y, self.type.length, self.type.width, self.yaw)


def layer_height(ptype, brick_height: float) -> float:
    """Layer spacing [m]: the type's own, else the brick's height."""
    return float(ptype.layer_height) if ptype.layer_height else float(brick_height)


def full_stack_height(ptype, brick_height: float) -> float:
    """Deck plus every layer [m]: how high a full pallet stands (what it hides from the laser)."""
    return float(ptype.height) + ptype.layers * layer_height(ptype, brick_height)


def slot_local(ptype, brick_height: float, n: np.ndarray | int) -> np.ndarray:
    """(N, 4) slot poses (x, y, z, yaw) [m, rad] in the pallet frame (origin at the deck's
    centre on the floor) for slot numbers ``n`` (0 = first taken)."""
    n = np.atleast_1d(np.asarray(n, int))
    per_layer = ptype.rows * ptype.columns
    cap = per_layer * ptype.layers
    if np.any((n < 0) | (n >= cap)):
        raise StackError(f"slot outside 0..{cap - 1} of pallet type {ptype.id}")
    layer_from_top = n // per_layer
    within = n % per_layer
    row = within // ptype.columns
    col = within % ptype.columns
    layer = ptype.layers - 1 - layer_from_top
    lh = layer_height(ptype, brick_height)
    x = (col - (ptype.columns - 1) / 2.0) * ptype.slot_pitch_x
    y = (row - (ptype.rows - 1) / 2.0) * ptype.slot_pitch_y
    z = ptype.height + (layer + 0.5) * lh
    yaw = np.full(len(n), 0.0 if ptype.brick_orientation == "length_x" else math.pi / 2)
    return np.column_stack((x, y, z, yaw))


def slot_poses(pallet: PlacedPallet, brick_height: float, n: np.ndarray | int) -> np.ndarray:
    """(N, 4) pick poses (x, y, z, yaw) [m, rad] in the site frame of slots ``n``."""
    loc = slot_local(pallet.type, brick_height, n)
    c, s = math.cos(pallet.yaw), math.sin(pallet.yaw)
    x = pallet.x + c * loc[:, 0] - s * loc[:, 1]
    y = pallet.y + s * loc[:, 0] + c * loc[:, 1]
    yaw = wrap_angle(loc[:, 3] + pallet.yaw)
    return np.column_stack((x, y, loc[:, 2] + float(pallet.z), yaw))


@dataclass
class StackState:
    """Depletion of the pallets along the build sequence."""

    pallets: dict[str, PlacedPallet]
    taken: dict[str, int] = field(default_factory=dict)

    def remaining(self, pallet_id: str) -> int:
        p = self._get(pallet_id)
        return p.capacity - self.taken.get(pallet_id, 0)

    def peek(self, pallet_id: str) -> int:
        """The next slot number of the pallet (without taking it)."""
        if self.remaining(pallet_id) <= 0:
            raise StackError(f"pallet {pallet_id} is empty")
        return self.taken.get(pallet_id, 0)

    def take(self, pallet_id: str) -> int:
        """Take the next brick: returns its slot number."""
        slot = self.peek(pallet_id)
        self.taken[pallet_id] = slot + 1
        return slot

    def transfer(self, old_id: str, new_id: str) -> None:
        """The crew moves what is left of pallet ``old_id`` to a new placement ``new_id`` (same
        type): the new placement starts at the old one's next slot; the old one is empty."""
        old, new = self._get(old_id), self._get(new_id)
        if old.type.id != new.type.id:
            raise StackError(f"cannot move pallet {old_id} ({old.type.id}) to {new_id} ({new.type.id})")
        self.taken[new_id] = self.taken.get(old_id, 0)
        self.taken[old_id] = old.capacity

    def _get(self, pallet_id: str) -> PlacedPallet:
        try:
            return self.pallets[pallet_id]
        except KeyError:
            raise StackError(f"unknown pallet {pallet_id!r}") from None
