"""The fast transfer estimate that places pallets and the applicator, and cycle_times of blended
cycles (they do not stop between grip, placement and release): both against built cycles."""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from motion.arm import Arm
from motion.cartesian import CartesianLimits
from motion.cycle_estimate import blended_cycle_times, mortar_joints, transfer_times
from motion.pickplace import CycleParams, brick_cycle, cycle_times, retract_cycle
from motion.robot import load_robot

ARM = load_robot().arm
# the technology rules' blended cycle (rules.yaml motion-default, blended-cycle)
BLEND = CycleParams(approach_height=0.10, retract_height=0.10, settle_height=0.01,
                    linear=CartesianLimits(v=0.10, a=0.5), retract=CartesianLimits(v=0.20, a=0.5),
                    placement_speed=0.02, mortar_pass_length=0.215, transfer_speed=0.8, transfer_acceleration=1.0,
                    transfer_method="blend", clearance_band=0.08, grip_overlap=0.005)
WALL = np.array([[x, 0.85, -0.45 + 0.075 * (k % 2), 0.0] for k, x in enumerate(np.linspace(0.2, 1.6, 6))])


def _poses(rows):
    return ARM.brick_tool_pose_batch(np.asarray(rows, float))


def _built_chained(picks, places, params, start_q=None):
    """Per brick the cycle time as the executor counts it (sim.execute.phases.brick): each cycle
    after the first begins with the previous brick's retract blended into its return and ends at
    its release; a brick's retract is its own time, the last one run on its own."""
    q, after, cycles = start_q, None, []
    for a, b in zip(_poses(picks), _poses(places)):
        c = brick_cycle(ARM, a, b, params, start_q=q, after=after, retract=False)
        cycles.append(c)
        after, q = c.poses["place"], c.q[-1]
    own = [c.duration - (c.phase("place_retract").duration if "after_place" in c.poses else 0.0) for c in cycles]
    retracts = [c.phase("place_retract").duration for c in cycles[1:]]
    retracts.append(retract_cycle(ARM, after, params, q).duration)
    return np.array(own) + np.array(retracts), np.array(retracts)


def test_blended_cycle_times_agree_with_chained_built_cycles_and_do_not_stop():
    picks = np.array([[1.35, 0.1 + 0.05 * k, 0.2, 0.0] for k in range(6)])
    params = replace(BLEND, mortar_station=(0.57, 0.63, 0.2, -0.733))
    ct = cycle_times(ARM, _poses(picks), _poses(WALL), params, start_q=ARM.home, chain=True)
    built, retracts = _built_chained(picks, WALL, params, ARM.home)
    assert ct.ok.all()
    # the chained retract ends at speed: shorter than the last one, which stops at the band's top
    assert retracts[-1] > retracts[0] + 0.2
    assert np.allclose(ct.phases["place_retract"], retracts, atol=0.02), (ct.phases["place_retract"], retracts)
    assert np.allclose(ct.duration, built, rtol=0.02), (ct.duration, built)
    assert abs(ct.duration.sum() - built.sum()) < 0.01 * built.sum()
    # when the next cycle at the same stop takes the last retract, it is chained like the others
    open_end = blended_cycle_times(ARM, _poses(picks), _poses(WALL), params, start_q=ARM.home, chain=True,
                                   last_alone=False)
    assert open_end.phases["place_retract"][-1] == pytest.approx(retracts[0], abs=0.02)
    stops = cycle_times(ARM, _poses(picks), _poses(WALL), replace(params, transfer_method="ptp"),
                        start_q=ARM.home, chain=True)
    assert stops.mean > ct.mean + 1.0  # stopping at every phase end costs seconds a brick


def test_transfer_estimate_ranks_layouts_as_the_built_cycles_do():
    """A pallet ahead and an applicator at the front corner beside a wall on the left against the
    pallet behind and the applicator on the far side: the estimate and the built cycles agree
    on which is faster, and the estimate stays within a quarter of the built transfers."""
    near = (np.array([[1.35, 0.1, 0.2, 0.0]] * 4), (0.57, 0.63, 0.2, -0.733))
    far = (np.array([[-0.9, -1.0, 0.2, 0.0]] * 4), (-0.2, -0.75, 0.2, 0.0))
    est, built = [], []
    for picks, station in (near, far):
        m = mortar_joints(ARM, station, BLEND.mortar_pass_length)
        est.append(float(np.mean(transfer_times(ARM, picks, WALL[:4], m, BLEND.band, BLEND.transfer_scales))))
        p = replace(BLEND, mortar_station=station)
        q, tr = None, []
        for a, b in zip(_poses(picks), _poses(WALL[:4])):
            c = brick_cycle(ARM, a, b, p, start_q=q)
            q = c.q[-1]
            tr.append(sum(c.breakdown().get(k, 0.0) for k in ("return", "transfer", "transfer_place")))
        built.append(float(np.mean(tr[1:])))  # the first has no return
    assert est[0] < est[1] and built[0] < built[1]
    assert built[1] - built[0] > 3.0  # seconds a brick
    for e, b in zip(est, built):
        assert abs(e - b) < 0.25 * b + 1.0, (est, built)


def test_unreachable_mortar_pass_is_none():
    assert mortar_joints(ARM, (0.3, 0.0, 0.2, 0.0), 0.215) is None  # inside the column's reach hole
    assert math.isinf(transfer_times(ARM, [[5.0, 0.0, 0.0, 0.0]], [[1.0, 0.8, 0.0, 0.0]], None)[0])
