"""The build-order MILP of the stations (issue 17 §1, :mod:`kbts.station_order`): a lower bound
that counts the build order (never above a plan that keeps it), and on small sites the plan."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as hst
from scipy.sparse import csr_matrix

from kbts.catalog import Catalog
from kbts.layout import layout_plan
from kbts.site_types import SiteError
from kbts.spec import check_plan, parse_plan
from kbts.station_order import check_sequence, order_search
from kbts.station_search import _Levels, optimise_stations
from kbts.stations import _plan_stations, cover_lower_bound
from motion.site_map import Footprint, SiteMap

CAT = Catalog.from_seed()
WORLD = SiteMap([], Footprint(1.6, 1.0), boundary=[(-5, -5), (15, -5), (15, 5), (-5, 5)])
REF = np.array([5.0, -4.0, 0.0])


def _wall(length_mm: float, height_mm: float):
    plan = parse_plan({"schema": "wallbuilder/plan@1", "units": "mm", "name": "w",
                       "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
                       "walls": [{"id": "A", "start": [0, 0], "end": [length_mm, 0], "height": height_mm}]})
    check_plan(plan, CAT)
    return layout_plan(plan, CAT)


def _world_at(laid, extra=()):
    return WORLD


def _valid(layout, reach, order, sets):
    """Every brick from a stop of the plan that reaches it, after everything it rests on."""
    b = layout.bricks
    n = len(b)
    stop = np.full(n, -1)
    for k, (c, s) in enumerate(zip(order, sets)):
        assert reach[c].toarray()[0][s].all()
        stop[s] = k
    assert (stop >= 0).all()
    for i in range(n):
        for s in b.supports_of(i):
            if s < n:
                assert stop[s] <= stop[i]
    return True


def _poses(k: int) -> np.ndarray:
    return np.c_[np.linspace(1.0, 9.0, k), np.full(k, -1.5), np.zeros(k)]


def test_the_order_bound_counts_what_the_set_cover_cannot():
    """A 2 m wall, four courses; A reaches x < 1 m, B x > 1 m: A and B cover it, but a brick
    over the joint at 1 m rests on bricks of both halves, so neither A then B nor B then A lays
    it all: the set cover says 2, the build order needs 3 (A, B, A), and the model finds both
    the bound and a plan with that many stops."""
    layout = _wall(2000, 4 * 75)
    x = layout.bricks.x
    reach = csr_matrix(np.array([x < 1.0, x > 1.0]))
    poses = _poses(2)
    cover, _ = cover_lower_bound(reach)
    assert cover == 2
    lb, how, plan = order_search(layout, reach, poses, REF, _world_at, None, slots=8)
    assert lb >= 3 and "build-order" in how
    assert plan is not None and len(plan[0]) == lb
    assert _valid(layout, reach, plan[0], plan[1])
    # no plan beats it: every sequence of two stops fails the exact check
    lv = _Levels(layout)
    for seq in ([0, 1], [1, 0], [0, 0], [1, 1]):
        assert check_sequence(lv, reach, poses, REF, _world_at, None, seq)[0] is None


def test_the_check_names_the_bricks_it_cannot_place():
    layout = _wall(2000, 4 * 75)
    x = layout.bricks.x
    reach = csr_matrix(np.array([x < 1.0, x > 1.0]))
    got, failed, bad = check_sequence(_Levels(layout), reach, _poses(2), REF, _world_at, None, [0, 1])
    assert got is None and len(failed) > 0 and bad == -1
    assert (x[failed] > 1.0 - 0.25).all()  # only bricks near the joint (A's side racks back)


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(hst.lists(hst.tuples(hst.floats(0.0, 3.0), hst.floats(0.8, 3.0), hst.floats(0.2, 0.5)),
                 min_size=2, max_size=5),
       hst.one_of(hst.none(), hst.floats(0.1, 0.4)))
def test_the_order_bound_is_never_above_a_plan(stops, lift_at):
    """Random stops on a 3 m wall (each reaching a stretch, up to a height), in one lift or in
    two (the courses whose top is above ``lift_at`` [m] lift 2, as a lower lift rule would set
    them): whenever the planner finds a plan, it lays lift by lift and the build-order bound and
    the lift-by-lift cover bound are no larger; a plan the model returns is valid and no larger
    than the planner's."""
    from dataclasses import replace

    from kbts.station_bounds import lift_cover_bound
    from kbts.stations import lift_order_ok

    layout = _wall(3000, 6 * 75)
    if lift_at is not None:
        b = layout.bricks
        layout = replace(layout, bricks=replace(b, lift=np.where(b.z + b.height / 2 > lift_at, 2, 1)))
    b = layout.bricks
    rows = [(b.x >= a) & (b.x <= a + w) & (b.z <= h) for a, w, h in stops]
    rows.append(b.z > 0.2)  # a stop for the upper courses
    reach = csr_matrix(np.array(rows))
    if reach.getnnz(axis=0).min() == 0:
        return  # a brick no stop reaches: no plan at all
    poses = _poses(len(rows))
    try:
        greedy = _plan_stations(layout, reach, poses, REF, _world_at)
    except SiteError:
        return
    best, _ = optimise_stations(layout, reach, poses, REF, _world_at, None, greedy, time_budget=60.0)
    assert _valid(layout, reach, best[0], best[1])
    stop = np.full(len(b), -1)
    for k, s_ in enumerate(best[1]):
        stop[s_] = k
    assert lift_order_ok(b, stop)
    assert lift_cover_bound(layout, reach)[0] <= len(best[0])
    lb, how, plan = order_search(layout, reach, poses, REF, _world_at, None, slots=len(best[0]))
    assert lb <= len(best[0])
    assert lb >= cover_lower_bound(reach)[0] or "dual" in how
    if plan is not None:
        assert _valid(layout, reach, plan[0], plan[1]) and lb <= len(plan[0]) <= len(best[0])
        stop[:] = -1
        for k, s_ in enumerate(plan[1]):
            stop[s_] = k
        assert lift_order_ok(b, stop)


def test_bad_slots_are_refused():
    layout = _wall(2000, 150)
    reach = csr_matrix(np.ones((1, len(layout.bricks)), bool))
    with pytest.raises(ValueError, match="slots"):
        order_search(layout, reach, _poses(1), REF, _world_at, None, slots=0)


def test_the_search_on_a_small_site_reports_the_order_bound_and_meets_it():
    """The search over the greedy (kbts.station_search) runs the model on a small site: on the
    wall of the first test its plan has as many stops as the build-order bound, which it
    reports above the set cover."""
    layout = _wall(2000, 4 * 75)
    x = layout.bricks.x
    reach = csr_matrix(np.array([x < 1.0, x > 1.0]))
    poses = _poses(2)
    greedy = _plan_stations(layout, reach, poses, REF, _world_at)
    info: dict = {}
    best, _ = optimise_stations(layout, reach, poses, REF, _world_at, None, greedy, time_budget=60.0,
                                lower=2, info=info)
    assert info["order_bound"] >= 3 and "build-order" in info["order_bound_by"]
    assert len(best[0]) == info["order_bound"] and _valid(layout, reach, best[0], best[1])
