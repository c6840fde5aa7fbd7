"""The admissible-pick ceiling (motion.cycle_pick_ceiling): it never exceeds a cycle the planner
builds on the garden's bricks at its own station, pallet and mount, and its pieces behave."""
from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from motion import cycle_ceiling as cc
from motion import cycle_feasibility as cf
from motion import cycle_pick_ceiling as pc
from motion import cycle_stop_ceiling as sc
from motion.pickplace import CycleParams, brick_cycle
from motion.robot import load_robot

ROOT = Path(__file__).resolve().parents[2]
ROBOT = load_robot()
ARM, PL, APP = ROBOT.arm, ROBOT.platform, ROBOT.mortar_applicator
TOL_TIME = 2e-3  # [s] two servo periods
CLEAR = pc.PalletClearance(pallet_inset=0.07, vehicle_gap=0.09, body_gap_pallet=0.0, wall_margin=0.10)


def _geo(wall, b, bt_height):
    from kbts.collision_shapes import CLEARANCE
    from kbts.site_world import WALL_MARGIN

    ux, uy = wall.direction
    along = (b.x - wall.start[0]) * ux + (b.y - wall.start[1]) * uy
    geo = cc.CeilingGeometry((float((along - b.along / 2).min()), float((along + b.along / 2).max())),
                             wall.thickness, float((b.z + b.height / 2).max() - wall.base_z), WALL_MARGIN, PL.width,
                             (PL.arm_base[0], PL.arm_base[1]), PL.arm_base[2] - wall.base_z, APP.body, APP.body_gap,
                             bt_height, CLEARANCE, PL.length)
    return geo, along


@pytest.fixture(scope="module")
def garden(garden_for_robot):
    """(plan, catalog, PlanOutput): the output is the session's
    garden_for_robot (tests/conftest.py: run_plan for the default robot, once per test process),
    the same as ``plan_program``."""
    from kbts.catalog import Catalog
    from kbts.spec import parse_plan

    plan = parse_plan(json.loads((ROOT / "data" / "walls" / "garden-wall.json").read_text()))
    return plan, Catalog.from_seed(), garden_for_robot


def _first_stop_cycles(garden, count: int = 3):
    """The garden's first stop as the program lays it: (station (side, heading [rad], gap [m],
    arm base along the wall [m]), geometry, and per brick 1..count (its pick in the arm base
    frame (x, y, z, yaw), its mount {name: station}, its cycle parameters, the cycle time the
    simulator builds for it from the band top over the brick before [s], [[along, z]] [m]))."""
    from kbts.applicator import to_arm_frame
    from kbts.program import MortarPass, Pick, Place
    from motion.cycle_estimate import band_top_joints

    plan, catalog, out = garden
    prog, b = out.program, out.layout.bricks
    (wall,) = plan.walls
    st = out.site.stations[0]
    pose = (st.x, st.y, st.yaw)
    tasks = [t for t in prog.tasks if getattr(t, "station", None) == st.id]
    picks = {t.brick: t for t in tasks if isinstance(t, Pick)}
    morts = {t.brick: t for t in tasks if isinstance(t, MortarPass)}
    places = [t for t in tasks if isinstance(t, Place)]
    geo, along = _geo(wall, b, catalog.brick(str(b.brick[0])).height)
    index = {str(bid): i for i, bid in enumerate(b.id)}
    heading = math.remainder(st.yaw - wall.yaw, 2 * math.pi)
    ux, uy = wall.direction
    across = -(st.x - wall.start[0]) * uy + (st.y - wall.start[1]) * ux
    gap = abs(across) - geo.thickness / 2 - geo.margin - geo.width / 2
    ax, ay = PL.arm_base[0], PL.arm_base[1]
    base_s = (st.x + math.cos(st.yaw) * ax - math.sin(st.yaw) * ay - wall.start[0]) * ux + \
        (st.y + math.sin(st.yaw) * ax + math.cos(st.yaw) * ay - wall.start[1]) * uy
    bricks = []
    for pc_task in places[1:count + 1]:
        pk, mo = picks[pc_task.brick], morts[pc_task.brick]
        params = replace(pc_task.parameters.cycle, mortar_station=tuple(mo.applicator.station))
        a = to_arm_frame(PL, pose, np.array([pk.pose]))[0]
        p = to_arm_frame(PL, pose, np.array([pc_task.pose]))[0]
        q = to_arm_frame(PL, pose, np.array([places[places.index(pc_task) - 1].pose]))[0]
        q0 = band_top_joints(ARM, ARM.brick_tool_pose(*q), params)
        cyc = brick_cycle(ARM, ARM.brick_tool_pose(*a), ARM.brick_tool_pose(*p), params, start_q=q0)
        i = index[pc_task.brick]
        bricks.append((pc_task.brick, a, {mo.applicator.name: mo.applicator.station}, params,
                       sum(cyc.breakdown().values()), [[along[i], b.z[i] - PL.arm_base[2]]]))
    return (math.copysign(1.0, across), heading, gap, base_s), geo, bricks


def test_the_ceiling_is_below_the_planners_cycles_on_garden_bricks(garden) -> None:
    """Three bricks of the garden's first stop, each cycle built as the simulator builds it (the
    program's pick, mount and place, from the band top over the brick before): the bound of
    that brick over the stop's heading, gaps up to 0.1 m and the stop's mount is at most the
    cycle (a bound over fewer stations and mounts is only larger)."""
    (side, heading, _, base_s), geo, bricks = _first_stop_cycles(garden)
    for name, a, mount, params, sim, brick in bricks:
        layers = [a[2]]  # the layer it is picked from (a bound over more layers is only smaller)
        f = pc.wall_pick_ceiling(ARM, mount, cf.work_of(params), geo, CLEAR, brick, layers, step=0.05, gap_step=0.03,
                                 pick_step=0.1, max_gap=0.1, headings=(heading,))
        assert f.cycle_s <= sim + TOL_TIME, (name, f.cycle_s, sim)
        assert f.cycle_s > f.fixed_s + 0.5  # the three transfers take time
        # at the stop itself, with its pallet's slot: larger, and still at most the cycle
        g = pc.wall_pick_ceiling(ARM, mount, cf.work_of(params), geo, CLEAR, brick, layers, gap_step=0.03, max_gap=0.1,
                                 headings=(heading,), station_s=base_s, picks=[a[:2]], sides=(side,))
        assert f.cycle_s - 1e-9 <= g.cycle_s <= sim + TOL_TIME, (name, f.cycle_s, g.cycle_s, sim)
    assert len(bricks) == 3


def test_fewer_pallet_spots_or_headings_never_lower_the_bound() -> None:
    """Pallets kept on the vehicle's side of the wall, or fewer headings, can only raise the bound;
    the fixed work is the slew ceiling's."""
    geo = cc.CeilingGeometry((0.0, 4.49), 0.1025, 0.9, 0.10, PL.width, (PL.arm_base[0], PL.arm_base[1]), PL.arm_base[2],
                             APP.body, APP.body_gap, 0.065, 0.002, PL.length)
    work = cf.work_of(replace(CycleParams(), transfer_method="blend", clearance_band=0.08, grip_overlap=0.005,
                              mortar_pass_length=0.215))
    mounts = {n: APP.in_arm_frame(n, PL.arm_base) for n in ("right", "front_right")}
    bricks = [[2.0, -0.25], [2.5, 0.05]]
    kw = dict(step=0.1, gap_step=0.1, pick_step=0.12, max_gap=0.3)
    anyside = pc.wall_pick_ceiling(ARM, mounts, work, geo, CLEAR, bricks, [0.15], headings=(0.0, math.pi), **kw)
    same = pc.wall_pick_ceiling(ARM, mounts, work, geo, replace(CLEAR, same_side=True), bricks, [0.15],
                                headings=(0.0, math.pi), **kw)
    fewer = pc.wall_pick_ceiling(ARM, mounts, work, geo, CLEAR, bricks, [0.15], headings=(0.0,), **kw)
    assert same.cycle_s >= anyside.cycle_s - 1e-9
    assert fewer.cycle_s >= anyside.cycle_s - 1e-9
    old = cc.wall_ceiling(ARM, mounts, work, geo, bricks, [0.15], step=0.1, gap_step=0.1, max_gap=0.3,
                          headings=(0.0, math.pi))
    assert anyside.fixed_s == pytest.approx(old.fixed_s)


def test_threshold_min_takes_the_least_over_the_admitted() -> None:
    rng = np.random.default_rng(3)
    A, lim, xs = rng.random((4, 9)), rng.random((4, 9)) * 2, np.linspace(-0.5, 2.5, 13)
    for below in (True, False):
        got = pc._threshold_min(A, lim, xs, below)
        for k in range(4):
            for i, x in enumerate(xs):
                ok = (x <= lim[k]) if below else (x >= lim[k])
                want = A[k][ok].min() if ok.any() else np.inf
                assert got[i, k] == pytest.approx(want)


def test_body_separation_matches_the_polygon_test() -> None:
    """The body's separating-axis test linear in s is the quadrilateral test at each s."""
    work = cf.CycleWork(0.08, 0.1, 0.2, 0.5, 0.01, 0.02, 0.1, 0.215, 0.4, 0.3, 0.005, (0.8, 1.0, 0.512))
    geo = cc.CeilingGeometry((0.0, 4.49), 0.1025, 0.9, 0.10, PL.width, (0.3, 0.0), 0.55, APP.body, APP.body_gap,
                             0.065, 0.002, PL.length)
    rect = (0.0, 4.49, -0.05, 0.05)
    wall = np.array([[0, -0.05], [4.49, -0.05], [4.49, 0.05], [0, 0.05]])
    s = np.linspace(-1.5, 6.0, 61)
    for name in APP.mounts:
        m = APP.in_arm_frame(name, PL.arm_base)
        for h in (0.0, math.pi / 4):
            base0 = (0.2, -0.85)
            got = pc._body_sep(s, base0, h, m, work, geo, rect)
            want = cc._body_clear(np.c_[s + base0[0], np.full(len(s), base0[1])], h, m, work, geo, wall)
            assert np.array_equal(got, want), (name, h)


def test_the_station_and_pick_tables_are_below_the_planners_cycles(garden) -> None:
    """At the garden's first stop, exactly where it stands, with the program's pick (its slot and
    layer) and mount: the per-station bound (any pick) and the pick table's are at most the cycle
    the simulator builds for three bricks."""
    from motion import cycle_station_bound as sb

    station, geo, bricks = _first_stop_cycles(garden)
    _, heading, gap, base_s = station
    for name, a, mount, params, sim, brick in bricks:
        w = cf.work_of(params)
        tab = sc.station_bounds(ARM, mount, w, geo, CLEAR, brick, [a[2]], [base_s], [gap], headings=(heading,),
                                sides=(station[0],))
        t = sb.pick_table(ARM, mount, w, geo, brick, [a[:2]], [a[2]], station)
        assert tab.fixed_s + tab.transfers[0, 0, 0, 0, 0] <= sim + TOL_TIME, (name, sim)
        assert tab.fixed_s + t[0, 0, 0] <= sim + TOL_TIME, (name, t[0, 0, 0], sim)
        assert t[0, 0, 0] >= tab.transfers[0, 0, 0, 0, 0] - 0.05  # the exact pick is not far below any pick's cell
