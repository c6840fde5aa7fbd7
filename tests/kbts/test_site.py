"""Site planning: every brick from exactly one station and pallet slot, in a valid order and
within the arm's reach; station count vs the lower bound; pallets placed legally; routes
between consecutive stops; clear errors for bad pallets and unreachable bricks."""
from __future__ import annotations

import copy
import json
import math

import numpy as np
import pytest
import shapely

from kbts.catalog import Catalog
from kbts.layout import layout_plan
from kbts.site import SiteError, arm_base_pose, plan_site_work, wall_footprint
from kbts.spec import check_plan, parse_plan
from motion.robot import load_robot

CAT = Catalog.from_seed()
ROBOT = load_robot()


def _plan(doc):
    p = parse_plan(doc)
    check_plan(p, CAT)
    return p


@pytest.fixture(scope="module")
def garden_doc(data_dir):
    return json.loads((data_dir / "walls" / "garden-wall.json").read_text())


@pytest.fixture(scope="module")
def garden(garden_doc, garden_for_robot):
    """The garden's plan, layout and site plan: the session's (tests/conftest.py, run_plan's
    plan_site_work with the default options, planned once per worker). Read them, do not change them."""
    return _plan(garden_doc), garden_for_robot.layout, garden_for_robot.site


def _l_walls_doc():
    """Two walls meeting at a corner (4 m and 2.5 m), 1.2 m high, with a start pose and an
    obstacle: 488 bricks from 2 stops and 3 pallets, ~2.5 s of CPU to plan (the 6 m + 4 m corner
    took 4 stops and 11-17 s; what these tests check does not need its size)."""
    return {"schema": "wallbuilder/plan@1", "units": "mm", "name": "corner",
            "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
            "site": {"boundary": [[-5000, -5000], [12000, -5000], [12000, 10000], [-5000, 10000]],
                     "reflectors": [[-4000, -4000, 500], [11000, -4000, 500], [4000, 9000, 500]],
                     "start": [8000.0, 7000.0, 0.0],
                     "obstacles": [{"id": "SKIP", "polygon": [[6000, 3000], [7500, 3000], [7500, 4500], [6000, 4500]],
                                    "height": 1500}]},
            "walls": [{"id": "A", "start": [0, 0], "end": [4000, 0], "height": 1200},
                      {"id": "B", "start": [0, 0], "end": [0, 2500], "height": 1200}]}


@pytest.fixture(scope="module")
def corner():
    plan = _plan(_l_walls_doc())
    layout = layout_plan(plan, CAT)
    return plan, layout, plan_site_work(plan, layout, CAT, ROBOT)


@pytest.mark.parametrize("case", ["garden", "corner"])
def test_every_brick_from_one_station_and_one_slot(case, request):
    plan, layout, sp = request.getfixturevalue(case)
    b = layout.bricks
    ids = [bid for s in sp.stations for bid in s.bricks]
    assert sorted(ids) == sorted(map(str, b.id))  # each brick exactly once
    assert len(sp.picks) == len(b)
    slots = [(p.pallet, p.slot) for p in sp.picks]
    assert len(set(slots)) == len(slots)  # each slot once
    by_pallet = {p.id: p for p in sp.pallets}
    for pk in sp.picks:
        assert by_pallet[pk.pallet].brick == str(b.brick[pk.brick_index])
        assert 0 <= pk.slot < by_pallet[pk.pallet].capacity
    # a pallet's bricks list is what was picked from it
    for pid, bricks in sp.pallet_bricks.items():
        assert bricks == [pk.brick for pk in sp.picks if pk.pallet == pid]


@pytest.mark.parametrize("case", ["garden", "corner"])
def test_build_order_kept_across_stations(case, request):
    plan, layout, sp = request.getfixturevalue(case)
    b = layout.bricks
    n = len(b)
    pos = {}
    k = 0
    for s in sp.stations:
        for bid in s.bricks:
            pos[bid] = k
            k += 1
    order = np.array([pos[str(i)] for i in b.id])
    lintel_at = {lt.id: lt for lt in layout.lintels}
    for i in range(n):
        for s in b.supports_of(i):
            if s < n:
                assert order[s] < order[i], f"{b.id[i]} laid before its support {b.id[s]}"
    assert set(sp.lintel_station) == set(lintel_at)


def _solve(arm, base, pose) -> None:
    """The scalar closed-form IK of a brick pose (x, y, z, yaw; site frame) from the arm base
    (x, y, z, yaw); raises UnreachableError if it is out of reach."""
    dx, dy = pose[0] - base[0], pose[1] - base[1]
    c, sn = math.cos(base[3]), math.sin(base[3])
    lx, ly, lz = c * dx + sn * dy, -sn * dx + c * dy, pose[2] - base[2]
    yaw = arm.brick_yaw_for(lx, ly, pose[3] - base[3])
    arm.inverse(arm.brick_tool_pose(lx, ly, lz, yaw))


@pytest.mark.parametrize("case", ["garden", "corner"])
def test_bricks_and_slots_reachable_by_the_arm_from_their_station(case, request):
    """Independent check with the scalar closed-form IK (Arm.inverse), one pose at a time."""
    plan, layout, sp = request.getfixturevalue(case)
    b = layout.bricks
    arm = ROBOT.arm
    st = {s.id: s for s in sp.stations}
    rng = np.random.default_rng(0)
    for pk in rng.choice(sp.picks, size=min(150, len(sp.picks)), replace=False):
        s = st[pk.station]
        base = arm_base_pose(ROBOT.platform, np.array([[s.x, s.y, s.yaw]]))[0]
        i = pk.brick_index
        for pose in ((b.x[i], b.y[i], b.z[i], b.yaw[i]), pk.pick_pose):
            _solve(arm, base, pose)


@pytest.mark.parametrize("case", ["garden", "corner"])
def test_station_count_against_lower_bound(case, request):
    plan, layout, sp = request.getfixturevalue(case)
    total = sum(w.length for w in plan.walls)
    # the old estimate (wall length / longest stretch) is kept for reference; the bound is the
    # set cover of the bricks by the candidates' reach (a stop at a corner covers two walls)
    assert sp.search["wall_over_stretch"] == math.ceil(total / sp.stretch - 1e-9)
    assert sp.lower_bound <= len({(s.x, s.y, s.yaw) for s in sp.stations})
    assert len(sp.stations) <= 3 * sp.lower_bound
    if case == "garden":  # one straight wall: the bound is met by the fewest stops (before a split for time)
        added = len(sp.search.get("station_time", {}).get("splits", []))
        assert len(sp.stations) - added == sp.lower_bound == 2


@pytest.mark.parametrize("case", ["garden", "corner"])
def test_pallets_off_walls_inside_the_site(case, request):
    plan, layout, sp = request.getfixturevalue(case)
    boundary = shapely.Polygon(plan.site.boundary)
    walls = [shapely.Polygon(wall_footprint(w, 0.0).polygon) for w in plan.walls]
    obst = [shapely.Polygon(o.polygon) for o in plan.site.obstacles]
    order = {s.id: k for k, s in enumerate(sp.stations)}
    spans = {}
    for p in sp.pallets:
        poly = shapely.Polygon(p.footprint())
        assert boundary.contains(poly)
        assert not any(poly.intersects(w) for w in walls + obst), p.id
        a, z = sp.pallet_life[p.id]
        spans[p.id] = (order[a], order[z], poly)
    for p in sp.pallets:  # pallets on site at the same time do not overlap (unless swapped on a spot)
        for q in sp.pallets:
            if p.id < q.id and sp.pallet_replaces.get(q.id) != p.id and sp.pallet_replaces.get(p.id) != q.id:
                a0, a1, pa = spans[p.id]
                b0, b1, pb = spans[q.id]
                if a0 <= b1 and b0 <= a1 and (p.x, p.y) != (q.x, q.y):
                    assert pa.intersection(pb).area < 1e-9, (p.id, q.id)


def test_routes_join_consecutive_stops(corner):
    plan, layout, sp = corner
    stops = [("start", tuple(plan.site.start))] + [(s.id, (s.x, s.y, s.yaw)) for s in sp.stations]
    moves = [(a, b) for a, b in zip(stops[:-1], stops[1:]) if not np.allclose(a[1], b[1])]
    assert [(r.from_id, r.to_id) for r in sp.routes] == [(a[0], b[0]) for a, b in moves]
    for r, (a, b) in zip(sp.routes, moves):
        assert np.allclose(r.start, a[1]) and np.allclose(r.goal, b[1])
        assert r.length >= math.hypot(b[1][0] - a[1][0], b[1][1] - a[1][1]) - 1e-9
    js = sp.to_json()
    assert js["routes"][0]["from"] == "start" and js["stations"][0]["id"] == "S1"


def _with_pallets(doc, pallets):
    d = copy.deepcopy(doc)
    d["pallets"] = pallets
    return d


@pytest.mark.parametrize("pallet,code,path", [
    ({"id": "PX", "position": [2000, 0], "yaw": 0, "type": "euro-1200x800", "brick": "uk-215x102.5x65"},
     "pallet_overlap", "pallets[0].position"),
    ({"id": "PX", "position": [7900, 0], "yaw": 0, "type": "euro-1200x800", "brick": "uk-215x102.5x65"},
     "pallet_outside", "pallets[0].position"),
])
def test_bad_pallet_placements_are_clear_errors(garden_doc, pallet, code, path):
    plan = _plan(_with_pallets(garden_doc, [pallet]))
    layout = layout_plan(plan, CAT)
    with pytest.raises(SiteError) as exc:
        plan_site_work(plan, layout, CAT, ROBOT)
    assert exc.value.code == code and exc.value.path == path and "PX" in exc.value.message


@pytest.mark.parametrize("pallet,path", [
    ({"id": "PX", "position": [2000, 2000], "yaw": 0, "type": "euro-1200x800-nf", "brick": "uk-215x102.5x65"},
     "pallets[0].brick"),  # the type is stacked with another brick
    ({"id": "PX", "position": [2000, 2000], "yaw": 0, "type": "euro-1200x800-nf", "brick": "de-nf-240x115x71"},
     "pallets[0].brick"),  # a brick no wall uses
    ({"id": "PX", "position": [2000, 2000], "yaw": 0, "type": "euro-1200x8OO", "brick": "uk-215x102.5x65"},
     "pallets[0].type"),
])
def test_wrong_brick_or_type_is_refused(garden_doc, pallet, path):
    """Caught by the catalogue check (kbts.spec.check_plan) and, if bypassed, by the site planner."""
    from kbts.errors import PlanError

    doc = _with_pallets(garden_doc, [pallet])
    with pytest.raises(PlanError) as exc:
        _plan(doc)
    assert exc.value.path == path
    plan = parse_plan(doc)  # skip check_plan: the site planner refuses it too
    with pytest.raises(SiteError) as exc2:
        plan_site_work(plan, layout_plan(plan, CAT), CAT, ROBOT)
    assert exc2.value.path == path and "PX" in exc2.value.message


def test_overlapping_given_pallets(garden_doc):
    a = {"id": "PA", "position": [2000, 2000], "yaw": 0, "type": "euro-1200x800", "brick": "uk-215x102.5x65"}
    b = dict(a, id="PB", position=[2500, 2200])
    plan = _plan(_with_pallets(garden_doc, [a, b]))
    with pytest.raises(SiteError) as exc:
        plan_site_work(plan, layout_plan(plan, CAT), CAT, ROBOT)
    assert exc.value.code == "pallet_overlap" and "PB" in exc.value.message and "PA" in exc.value.message


def test_given_pallets_are_used(garden_doc):
    pals = [{"id": "G1", "position": [1200, 1900], "yaw": 0, "type": "euro-1200x800", "brick": "uk-215x102.5x65"},
            {"id": "G2", "position": [3300, 1900], "yaw": 0, "type": "euro-1200x800", "brick": "uk-215x102.5x65"}]
    plan = _plan(_with_pallets(garden_doc, pals))
    layout = layout_plan(plan, CAT)
    sp = plan_site_work(plan, layout, CAT, ROBOT)
    assert {p.id for p in sp.pallets} == {"G1", "G2"}
    assert {pk.pallet for pk in sp.picks} <= {"G1", "G2"} and len(sp.picks) == len(layout.bricks)


def test_unreachable_bricks_are_listed(garden_doc):
    doc = copy.deepcopy(garden_doc)
    doc["walls"][0]["height"] = 3900  # the arm reaches about 3.3 m above the floor
    plan = _plan(doc)
    layout = layout_plan(plan, CAT)
    with pytest.raises(SiteError) as exc:
        plan_site_work(plan, layout, CAT, ROBOT)
    assert exc.value.code == "unreachable_bricks"
    import re

    msg = exc.value.message
    count = int(msg.split(" brick(s) cannot be reached")[0])
    b = layout.bricks
    z = dict(zip(map(str, b.id), b.z))
    named = re.findall(r"(W1-c\d+-\d+):", msg)
    assert named and 0 < count < len(b)
    assert all(z[i] > 2.5 for i in named)  # only the top courses, each with why
    assert "joint_limit" in msg or "outside_reach" in msg


@pytest.mark.parametrize("case", ["garden", "corner"])
def test_every_brick_reachable_from_anywhere_within_the_stop_tolerance(case, request):
    """The vehicle never stops exactly on its pose: every brick (and its pick slot) stays
    reachable with the real joint limits from station poses offset by up to the platform's
    stop tolerance in position and yaw (corners of the tolerance box, seeded)."""
    plan, layout, sp = request.getfixturevalue(case)
    b = layout.bricks
    arm, pf = ROBOT.arm, ROBOT.platform
    st = {s.id: s for s in sp.stations}
    rng = np.random.default_rng(1)
    e, ey = pf.stop_tolerance, pf.stop_yaw_tolerance
    for pk in rng.choice(sp.picks, size=min(120, len(sp.picks)), replace=False):
        s = st[pk.station]
        i = pk.brick_index
        for sx, sy, syaw in ((e, 0, ey), (-e, 0, -ey), (0, e, -ey), (0, -e, ey),
                             tuple(rng.uniform(-1, 1, 3) * (e / math.sqrt(2), e / math.sqrt(2), ey))):
            base = arm_base_pose(pf, np.array([[s.x + sx, s.y + sy, s.yaw + syaw]]))[0]
            for pose in ((b.x[i], b.y[i], b.z[i], b.yaw[i]), pk.pick_pose):
                _solve(arm, base, pose)


def test_reach_margins_follow_the_stop_tolerance():
    from dataclasses import replace

    from kbts.site import reach_margins

    pf = ROBOT.platform
    m = reach_margins(ROBOT.arm, pf)
    assert m.shape == (5,) and np.all(m > 0)
    m2 = reach_margins(ROBOT.arm, replace(pf, stop_tolerance=2 * pf.stop_tolerance))
    assert m2[2] > m[2] and m2[0] > m[0]       # radial stroke and slew grow with the tolerance
    assert m2[2] == pytest.approx((2 * pf.stop_tolerance + 0.003) / ROBOT.arm.k)
