"""Site planning scales with the wall (issue 19 §2): reach sets are sparse (a stop reaches a
bounded number of bricks however long the wall), they equal the brute-force reach, and a plan
over the memory limit is refused before any work with an error naming the option."""
from __future__ import annotations

import numpy as np
import pytest

from kbts.catalog import Catalog
from kbts.layout import layout_plan
from kbts.reach import MAX_REACH_PREFILTER, arm_base_pose, reach_pair_count, reach_pairs, reach_sets
from kbts.site import SiteError, plan_site_work
from kbts.spec import check_plan, parse_plan
from kbts.stations import _candidates
from motion.robot import load_robot
from motion.site_map import Footprint

CAT = Catalog.from_seed()
ROBOT = load_robot()


def _wall(length_mm: float):
    doc = {"schema": "wallbuilder/plan@1", "units": "mm", "name": "straight",
           "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
           "site": {"boundary": [[-4000, -4000], [length_mm + 4000, -4000], [length_mm + 4000, 4000],
                                 [-4000, 4000]],
                    "reflectors": [[-3000, -3000, 500], [length_mm + 3000, -3000, 500], [length_mm / 2, 3500, 500]]},
           "walls": [{"id": "A", "start": [0, 0], "end": [length_mm, 0], "height": 600}]}
    plan = parse_plan(doc)
    check_plan(plan, CAT)
    return plan, layout_plan(plan, CAT)


def _reach(plan, layout):
    pf = ROBOT.platform
    cands = _candidates(plan, Footprint(pf.length, pf.width)).poses
    b = layout.bricks
    poses = np.c_[b.x, b.y, b.z, b.yaw].astype(float)
    return cands, poses, reach_sets(ROBOT.arm, pf, cands, poses)


def test_reach_sets_equal_the_brute_force_reach():
    plan, layout = _wall(4000)
    cands, poses, reach = _reach(plan, layout)
    si, pi = np.divmod(np.arange(len(cands) * len(poses)), len(poses))
    dense = reach_pairs(ROBOT.arm, ROBOT.platform, cands, poses, si, pi).reshape(len(cands), len(poses))
    base = arm_base_pose(ROBOT.platform, cands)
    far = np.hypot(poses[None, :, 0] - base[:, None, 0], poses[None, :, 1] - base[:, None, 1]) > MAX_REACH_PREFILTER
    assert not (dense & far).any()  # the pre-filter drops nothing reachable
    assert np.array_equal(reach.toarray(), dense)
    assert reach_pair_count(ROBOT.platform, cands, poses) >= reach.nnz


def test_reach_sets_are_sparse_and_grow_linearly_with_the_wall():
    rows = {}
    for length in (8000, 32000):
        plan, layout = _wall(length)
        cands, poses, reach = _reach(plan, layout)
        per_row = np.diff(reach.indptr)
        rows[length] = (len(poses), len(cands), reach.nnz, per_row.max())
    (n1, m1, z1, r1), (n2, m2, z2, r2) = rows[8000], rows[32000]
    assert z2 < 0.25 * m2 * n2  # sparse: far from candidates x bricks
    assert r2 <= r1 * 1.05 + 1  # a stop reaches as many bricks on a long wall as on a short one
    # stored pairs grow like the bricks (x ~4), not like candidates x bricks (x ~16)
    assert z2 / z1 < 1.3 * (n2 / n1)


def test_a_plan_over_the_memory_limit_is_refused_up_front():
    plan, layout = _wall(6000)
    with pytest.raises(SiteError) as exc:
        plan_site_work(plan, layout, CAT, ROBOT, options={"memory_limit": 64 * 1024 ** 2})
    assert exc.value.code == "site_too_large"
    assert exc.value.path == "options.site.memory_limit"
    assert "GB" in exc.value.message


@pytest.mark.parametrize("opt, value", [("hours_per_day", 0), ("hours_per_day", 30.0), ("days_per_week", 8),
                                        ("reflectors", "some"), ("share_grip", 0.9), ("memory_limit", -1),
                                        ("laser_range_noise", float("nan")), ("bogus", 1)])
def test_bad_site_options_name_the_field(opt, value):
    plan, layout = _wall(2000)
    with pytest.raises(SiteError) as exc:
        plan_site_work(plan, layout, CAT, ROBOT, options={opt: value})
    assert exc.value.code == "bad_site_option"
    assert exc.value.path == f"options.site.{opt}"


@pytest.mark.parametrize("side", [0.0, 0.04])
def test_the_wrist_annulus_never_drops_a_reachable_brick(side):
    """wrist_annulus (the IK cull of reach_pairs and the k-d tree's radius of reach_sets) is
    conservative: every brick pose the plain batch IK solves lies inside it, also with a tool
    offset sideways; and it is not vacuous (poses solve near both of its edges)."""
    from dataclasses import replace

    from kbts.reach import reach_arm, wrist_annulus

    arm = reach_arm(ROBOT.arm, ROBOT.platform)
    if side:
        g, _, _ = arm.tool_offset
        arm = replace(arm, tool_offset=(g, side, -side))
    rng = np.random.default_rng(7)
    n = 200_000
    r = rng.uniform(0.0, 3.0, n)
    t = rng.uniform(-np.pi, np.pi, n)
    X = np.c_[r * np.cos(t), r * np.sin(t), rng.uniform(-1.0, 2.5, n), rng.uniform(-np.pi, np.pi, n)]
    _, ok = arm.inverse_batch(arm.brick_tool_pose_batch(X))
    lo, hi = wrist_annulus(arm)
    assert ok.any()
    assert np.all((r[ok] >= lo) & (r[ok] <= hi))
    assert r[ok].min() < lo + 0.05 + 2 * side and r[ok].max() > hi - 0.05 - 2 * side
