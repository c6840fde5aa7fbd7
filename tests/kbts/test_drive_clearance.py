"""The drive check a pallet spot must pass (kbts.site_pallets.SitePallets.drive_ok) asks for the
clearance the route planner can drive: a gap the vehicle fits to the millimetre is connected in
the exact C-space (kbts.site_world.connected_to) but no route is found through it (RRTConnect
does not sample it, the visibility path keeps motion.route_legs.VIS_PAD), so a pallet that left
only such a gap was accepted and the plan then refused (duplex Level 2: 'no collision-free route
from S23 to S24')."""
from __future__ import annotations

import math

import numpy as np
import pytest

from kbts.site_pallets import DRIVE_CLEARANCE
from kbts.site_world import drivable
from motion.route import RouteError, plan_route
from motion.route_legs import VIS_PAD
from motion.site_map import Footprint, SiteMap, obstacle_object


def _box(x0, y0, x1, y1):
    return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], float)


def _slot(gap: float) -> SiteMap:
    """A wall across the site with a slot the 1.2 m wide vehicle passes with ``gap`` [m] a side."""
    w = 1.2 + 2 * gap
    return SiteMap([obstacle_object("L", _box(-7, -0.5, 0, 0.5)), obstacle_object("R", _box(w, -0.5, 8, 0.5))],
                   Footprint(1.6, 1.2), boundary=_box(-7, -7, 8, 7))


A, C = np.array([-3.0, -4.0, math.pi / 2]), np.array([3.0, 4.0, math.pi / 2])


def test_the_drive_check_keeps_more_clearance_than_the_router_needs():
    assert DRIVE_CLEARANCE > 2 * VIS_PAD


@pytest.mark.parametrize("gap", [0.0005, 0.001])
def test_a_gap_fit_to_the_millimetre_is_no_drive(gap):
    site = _slot(gap)
    assert drivable(site, A, C)  # the exact C-space: connected (the old check)
    with pytest.raises(RouteError):
        plan_route(site, A, C)  # but no route is found through it
    assert not drivable(site, A, C, pad=DRIVE_CLEARANCE)


def test_a_gap_with_room_is_a_drive_with_the_clearance():
    site = _slot(0.02)
    assert drivable(site, A, C, pad=DRIVE_CLEARANCE)
    plan_route(site, A, C)


def test_ends_without_the_clearance_are_checked_as_before():
    # the goal itself in a slot of 1 mm a side (a stop close to a wall): no clearance asked of it
    site = _slot(0.001)
    goal = np.array([0.601, 0.0, math.pi / 2])
    assert not site.collides(*goal)
    assert drivable(site, A, goal, pad=DRIVE_CLEARANCE) == drivable(site, A, goal)
