"""A pallet across the wall (:mod:`kbts.site_pallets_across`) at a stop it was not set for: why a
pick from it is refused names what happened (a pose out of the arm's reach is not the lift's
range), and a part-used pallet across set for the stop before that the stop may not pick its brick
from is listed as a decision of rule ``pallet-kept-if-valid-at-next-stop`` with the failed check
(:class:`kbts.pallet_reuse.ReuseDecision`). The garden wall's default stops (S1 yaw pi, S2 yaw 0)
and a pallet put by hand across the wall facing S2's arm (tests/kbts/test_transfer_clearance)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from kbts.catalog import Catalog
from kbts.site_context import site_context, site_world
from kbts.site_options import SiteOptions
from kbts.site_pallets import SitePallets
from kbts.site_stops import choose_stops, stop_bound
from kbts.stack import PlacedPallet
from kbts.transfer_clearance import RULE_ACROSS
from motion.robot import load_robot
from tests.kbts.test_station_cycles import _garden

CAT = Catalog.from_seed()
ROBOT = load_robot()
BRICK = "uk-215x102.5x65"


@pytest.fixture(scope="module")
def garden():
    plan, layout = _garden()
    ctx = site_world(plan, layout, CAT, ROBOT, SiteOptions())
    site_context(ctx)
    return ctx, choose_stops(ctx, stop_bound(ctx))


def _pallets(ctx, choice):
    return SitePallets(ctx, choice.seq, choice.sets, choice.lintel_at)


def _across(ctx, choice, k, beyond):
    """A euro pallet straight across the wall from stop k's arm base, its deck ``beyond`` [m]
    past the wall's margin (y = 0 the wall's line), set by the planner's rule (across)."""
    st = ctx.cands.poses[choice.seq[k]]
    ax = st[0] + math.cos(st[2]) * ROBOT.platform.arm_base[0]
    return PlacedPallet("PX", CAT.pallet("euro-1200x800"), BRICK, float(ax), -(0.05125 + 0.11 + beyond + 0.40), 0.0,
                        rule=RULE_ACROSS)


def _top(ctx, choice, k, ax):
    b = ctx.layout.bricks
    own = np.asarray(choice.sets[k])
    row = own[np.abs(b.z[own] - b.z[own].max()) < 1e-3]
    return int(row[np.argmin(np.abs(b.x[row] - ax))])


def test_a_slot_out_of_reach_is_not_called_beyond_the_lift(garden):
    ctx, choice = garden
    k = int(np.argmax([len(s) for s in choice.sets]))
    spp = _pallets(ctx, choice)
    far = _across(ctx, choice, k, 1.2)  # its deck 1.2 m further out: no slot within the arm's reach
    i = _top(ctx, choice, k, far.x)
    assert not spp.reachable_slots(k, far).any()
    assert spp.crossing_why(k, far, i, 0) is not None  # the top course: a rise would be weighed
    why = spp.across_clear(k, far, i, 0, saving=math.inf)
    assert why is not None and "out of the arm's reach" in why and "lift" not in why, why
    assert math.isnan(spp.rise_extra(k, far, i, 0, None))  # (inf: the lift's range)


def test_a_kept_pallet_across_refused_for_the_brick_is_a_listed_decision(garden):
    ctx, choice = garden
    k = int(np.argmax([len(s) for s in choice.sets]))
    assert k >= 1  # (a stop before it)
    spp = _pallets(ctx, choice)
    p = _across(ctx, choice, k, 0.2)  # (0.11 m: in the arm's way, the keep rule's check 3)
    i = _top(ctx, choice, k, p.x)
    # set for the stop before, part used, saving nothing: its top course's rise cannot pay
    spp.pallets.append(p)
    spp.life[p.id] = [k - 1, k - 1]
    spp.stock.pallets[p.id] = p
    spp.pallet_bricks[p.id] = []
    spp.stock.take(p.id)
    spp.across_saving[p.id], spp.across_mount[p.id] = 0.0, None
    assert spp.crossing_why(k, p, i, spp.stock.peek(p.id)) is not None
    got = spp.pallet_for(k, BRICK, i)
    assert got.id != p.id
    mine = [d for d in spp.reuse if d.pallet == p.id and d.station == f"S{k + 1}"]
    assert len(mine) == 1, spp.reuse
    assert not mine[0].kept and mine[0].why.startswith("across the wall: "), mine[0]
    assert "does not pay" in mine[0].why
    # once per stop: the next brick asks the same decision
    spp.pallet_for(k, BRICK, i)
    assert len([d for d in spp.reuse if d.pallet == p.id]) == 1
