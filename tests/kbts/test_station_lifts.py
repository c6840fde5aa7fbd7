"""The lift gates' scopes (:mod:`kbts.station_lifts`): site-wide, wall by wall, the fallback
chain, the order check, racked-back ends, and the schedule's cone rule (:mod:`kbts.site_schedule`)."""
from __future__ import annotations

from dataclasses import replace
from types import SimpleNamespace

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy.sparse import csr_matrix

from kbts.catalog import Catalog
from kbts.layout import layout_plan
from kbts.site_schedule import _timeline
from kbts.site_types import SiteError
from kbts.spec import check_plan, parse_plan
from kbts.station_lifts import (_lift_gates, lift_order_ok, lift_scope, plan_by_lifts, with_lift_scope,
                                without_lifts)
from kbts.stations import _plan_stations, _support_matrix
from motion.site_map import Footprint, SiteMap

CAT = Catalog.from_seed()
WORLD = SiteMap([], Footprint(1.6, 1.0), boundary=[(-5, -5), (15, -5), (15, 8), (-5, 8)])
REF = np.array([5.0, -4.0, 0.0])
LIFT_Z = 0.3  # [m] courses whose top is above it are lift 2 (a 0.3 m lift rule on eight courses)


def _world_at(laid, extra=()):
    return WORLD


def _layout(walls):
    plan = parse_plan({"schema": "wallbuilder/plan@1", "units": "mm", "name": "w",
                       "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
                       "walls": walls})
    check_plan(plan, CAT)
    layout = layout_plan(plan, CAT)
    b = layout.bricks
    lift = np.where(b.z + b.height / 2 > LIFT_Z + 1e-6, 2, 1)
    return replace(layout, bricks=replace(b, lift=lift))


def _two_walls():
    """Two free-standing walls 2 m long, eight courses, 3 m apart: A (y = 0) and B (y = 3 m)."""
    return _layout([{"id": "A", "start": [0, 0], "end": [2000, 0], "height": 600},
                    {"id": "B", "start": [0, 3000], "end": [2000, 3000], "height": 600}])


def _stops(sets, n):
    stop = np.full(n, -1)
    for k, s_ in enumerate(sets):
        stop[s_] = k
    return stop


def test_gates_per_scope():
    layout = _two_walls()
    n_items = len(layout.bricks) + len(layout.lintels)
    assert lift_scope(layout) == "site" and _lift_gates(layout)[2] == 1
    wall = with_lift_scope(layout, "wall")
    assert lift_scope(wall) == "wall" and _lift_gates(wall)[2] == 2
    assert _support_matrix(wall)[0].shape[0] == n_items + 2
    assert _lift_gates(without_lifts(layout))[2] == 0
    with pytest.raises(ValueError, match="lift scope"):
        with_lift_scope(layout, "course")


def test_lift_order_ok_per_wall():
    """Wall A all at stop 0, then B all at stop 1: each wall goes lift by lift (wall scope) but
    B's lift 1 comes after A's lift 2 (not site-wide)."""
    layout = _two_walls()
    b = layout.bricks
    stop = np.where(b.wall == "A", 0, 1)
    assert not lift_order_ok(layout, stop) and not lift_order_ok(b, stop)
    assert lift_order_ok(with_lift_scope(layout, "wall"), stop)
    bad = np.where(b.lift == 2, 0, 1)  # every lift 2 before lift 1
    assert not lift_order_ok(with_lift_scope(layout, "wall"), bad)


def _closing_case():
    """As the house: stop 1 (inside a room) lays wall B's upper lift and can only be got to
    while the first lift of wall A's left end (x < 0.3 m: the room's gap) is not built; stop 0
    (outside) lays everything else."""
    layout = _two_walls()
    b = layout.bricks
    inner = (b.wall == "B") & (b.lift == 2)
    reach = csr_matrix(np.array([~inner, inner]))
    poses = np.array([[0.5, -1.5, 0.0], [1.0, 1.5, 0.0]])
    closing = (b.wall == "A") & (b.x < 0.3) & (b.lift == 1)

    def admissible(world, present, sel):
        return ~((sel == 1) & bool(np.any(present & closing)))
    return layout, reach, poses, admissible


def test_site_lifts_fail_and_wall_lifts_plan_the_closing_room():
    layout, reach, poses, admissible = _closing_case()
    b = layout.bricks
    with pytest.raises(SiteError, match="of lift 2"):
        _plan_stations(layout, reach, poses, REF, _world_at, admissible=admissible)

    def plan_fn(lay):
        return _plan_stations(lay, reach, poses, REF, _world_at, admissible=admissible)
    lay, (order, sets, _), note = plan_by_lifts(layout, plan_fn)
    assert "wall by wall" in note and "not site-wide" in note
    assert lift_scope(lay) == "wall" and lay.bricks.lift is not None
    stop = _stops(sets, len(b))
    assert (stop >= 0).all() and lift_order_ok(lay, stop) and not lift_order_ok(layout, stop)
    for i in range(len(b)):  # every brick after what it rests on
        assert all(stop[s_] <= stop[i] for s_ in b.supports_of(i) if s_ < len(b))
    # B's upper lift is laid before A's closing gap
    assert stop[(b.wall == "B") & (b.lift == 2)].max() < stop[(b.wall == "A") & (b.x < 0.3)].min()


def test_the_cone_scope_when_not_even_wall_by_wall():
    """Stop 1 lays B's upper lift only while B's own first lift is not complete at its left
    end: no gate between the stops keeps it; the cone scope plans with the supports alone,
    keeps the lifts for the schedule and says so naming the rule."""
    layout = _two_walls()
    b = layout.bricks
    inner = (b.wall == "B") & (b.lift == 2) & (b.x > 1.0)
    reach = csr_matrix(np.array([~inner, inner]))
    poses = np.array([[0.5, -1.5, 0.0], [1.0, 1.5, 0.0]])
    closing = (b.wall == "B") & (b.x < 0.3) & (b.lift == 1)

    def admissible(world, present, sel):
        return ~((sel == 1) & bool(np.any(present & closing)))

    lay, (order, sets, _), note = plan_by_lifts(
        layout, lambda l: _plan_stations(l, reach, poses, REF, _world_at, admissible=admissible))
    assert lift_scope(lay) == "cone" and lay.bricks.lift is not None and _lift_gates(lay)[2] == 0
    assert "masonry-lift" in note and "wall by wall" in note and "support cone" in note
    stop = _stops(sets, len(b))
    assert (stop >= 0).all() and lift_order_ok(lay, stop) and not lift_order_ok(with_lift_scope(layout, "wall"), stop)


def test_a_days_work_ends_racked_back():
    """One wall laid from two stops (left x < 1.6 m, right x > 0.4 m), wall by wall: where the
    work up to a stop ends part way along the wall, each course ends at least half a brick
    (less the joint tolerance) short of the one below (racked back), never past it (toothed)."""
    layout = _layout([{"id": "A", "start": [0, 0], "end": [2000, 0], "height": 600}])
    b = layout.bricks
    reach = csr_matrix(np.array([b.x < 1.6, b.x > 0.4]))
    poses = np.array([[0.5, -1.5, 0.0], [1.5, -1.5, 0.0]])
    lay = with_lift_scope(layout, "wall")
    order, sets, _ = _plan_stations(lay, reach, poses, REF, _world_at)
    stop = _stops(sets, len(b))
    assert lift_order_ok(lay, stop)
    half = 0.215 / 2
    steps = 0
    for k in range(len(order) - 1):
        laid = stop <= k
        ends = {}
        for c in np.unique(b.course):
            m = b.course == c
            if laid[m].any() and not laid[m].all():
                toward = 1.0 if b.x[m & ~laid].mean() > b.x[m & laid].mean() else -1.0
                ends[int(c)] = (toward, float(np.max(toward * b.x[m & laid] + b.along[m & laid] / 2)))
        for c, (t0, e0) in ends.items():
            if c + 1 in ends and ends[c + 1][0] == t0:
                assert ends[c + 1][1] <= e0 - half + 0.02, (k, c)
                steps += 1
    assert steps >= 3


def test_the_cone_rule_waits_only_for_todays_mortar():
    """Day 1.5 h. S1 lays wall B's lift 1 (1 h), S2 wall A's lift 1 (1 h, into day 2), S3 B's
    lift 2: B's lift 1 was laid on day 1, so S3 goes on at once on day 2 (a site-wide gate
    would wait for day 3); S4 then lays A's lift 2 on A's lift 1 of today (day 2): it waits for
    day 3."""
    layout = _two_walls()
    b = layout.bricks
    groups = [(b.wall == "B") & (b.lift == 1), (b.wall == "A") & (b.lift == 1),
              (b.wall == "B") & (b.lift == 2), (b.wall == "A") & (b.lift == 2)]
    stations = [SimpleNamespace(id=f"S{k + 1}", bricks=[str(x) for x in b.id[g]]) for k, g in enumerate(groups)]
    per = [np.full(int(g.sum()), 3600.0 / int(g.sum())) for g in groups]
    day = 1.5 * 3600.0
    end, starts, lift_start = _timeline(layout, SimpleNamespace(stations=stations), per, np.zeros(4), day)
    assert abs(starts[2] - 2 * 3600.0) < 1.0  # S3: no wait
    assert lift_start[2] < 2 * day
    assert abs(starts[3] - 2 * day) < 1.0  # S4: the next day
    assert abs(end - (2 * day + 3600.0)) < 1.0


_LAYOUT = _layout([{"id": "A", "start": [0, 0], "end": [2000, 0], "height": 600,
                     "openings": [{"id": "O", "offset": 600, "width": 600, "sill": 75, "head": 300}]},
                    {"id": "B", "start": [0, 3000], "end": [2000, 3000], "height": 600}])


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(cuts=st.lists(st.integers(1, 10_000), min_size=0, max_size=6),
       per=st.floats(5.0, 400.0), day_h=st.floats(0.2, 3.0), sort_lifts=st.booleans())
def test_the_cone_rule_holds_for_any_stops(cuts, per, day_h, sort_lifts):
    """Any stops laying the build order in chunks, any cycle time and day length: no brick or
    lintel is laid on the work day of a lower-lift item it rests on (or before it), and a stop
    only waits to a day's start."""
    from kbts.site_schedule import _cross_lift_supports

    layout = _LAYOUT
    b = layout.bricks
    n = len(b)
    assert layout.lintels and any(len(c) for c in _cross_lift_supports(layout))
    bounds = sorted({0, n, *[c % n for c in cuts]})
    chunks = [np.arange(a, z) for a, z in zip(bounds, bounds[1:]) if z > a]
    if sort_lifts:
        chunks = [c[np.argsort(b.lift[c], kind="stable")] for c in chunks]
    stations = [SimpleNamespace(id=f"S{k}", bricks=[str(x) for x in b.id[c]]) for k, c in enumerate(chunks)]
    days = np.zeros(n + len(layout.lintels), np.int64)
    day = day_h * 3600.0
    end, starts, _ = _timeline(layout, SimpleNamespace(stations=stations), [np.full(len(c), per) for c in chunks],
                               np.full(len(chunks), 30.0), day, orders=chunks, item_days=days)
    assert (days[:n] >= 0).all()
    for i, c in enumerate(_cross_lift_supports(layout)):
        if len(c) and days[i] >= 0:
            assert (days[c] < days[i]).all(), i
    assert all(a <= z for a, z in zip(starts, starts[1:])) and end >= starts[-1]


def test_the_lift_order_bound_counts_each_lifts_build_order():
    """A wall of two lifts of four courses, A reaching x < 1 m and B x > 1 m: the bricks over the
    joint rest on both halves course by course (the odd courses' joint brick, at 1 m, on one side,
    the even courses' pair beside it on both), so each lift needs four alternating stops (A B A B)
    and with the lifts site-wide at least 4 + 4 - 1 = 7 in all, where the lifts' set covers say
    2 + 2 - 1 = 3; the planner's stops are never fewer."""
    from kbts.station_bounds import lift_cover_bound
    from kbts.station_order import lift_order_bound

    layout = _layout([{"id": "A", "start": [0, 0], "end": [2000, 0], "height": 600}])
    b = layout.bricks
    reach = csr_matrix(np.array([b.x < 1.0, b.x > 1.0]))
    poses = np.array([[0.5, -1.5, 0.0], [1.5, -1.5, 0.0]])
    assert lift_cover_bound(layout, reach)[0] == 3
    lb, how = lift_order_bound(layout, reach, poses, REF, _world_at, None, slots=10)
    assert lb == 7 and "build order" in how and "4 + 4 - 1" in how
    order, sets, _ = _plan_stations(layout, reach, poses, REF, _world_at)
    assert len(order) >= lb
    assert lift_order_ok(layout, _stops(sets, len(b)))
