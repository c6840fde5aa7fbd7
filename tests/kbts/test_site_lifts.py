"""The day's lift in the site program (issue 15 "beyond the defects", issue 17 item 4): the stops
lay lift by lift (rule ``masonry-lift``), the stop bound counts the lifts, and the schedule puts
each lift on a day of its own."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy.sparse import csr_matrix

from kbts.catalog import Catalog
from kbts.layout import layout_plan
from kbts.pipeline import run_plan
from kbts.program import Place, SetLintel
from kbts.spec import check_plan, parse_plan
from kbts.station_bounds import lift_cover_bound
from kbts.stations import _plan_stations, _support_matrix, cover_lower_bound, lift_order_ok
from motion.robot import load_robot
from motion.site_map import Footprint, SiteMap

CAT = Catalog.from_seed()
WORLD = SiteMap([], Footprint(1.6, 1.0), boundary=[(-5, -5), (15, -5), (15, 5), (-5, 5)])
REF = np.array([5.0, -4.0, 0.0])


def _plan(length_mm: float, height_mm: float, openings=()):
    plan = parse_plan({"schema": "wallbuilder/plan@1", "units": "mm", "name": "w",
                       "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
                       "walls": [{"id": "A", "start": [0, 0], "end": [length_mm, 0], "height": height_mm,
                                  "openings": list(openings)}]})
    check_plan(plan, CAT)
    return plan


def _world_at(laid, extra=()):
    return WORLD


def test_a_two_lift_wall_from_one_stop_lays_lift_one_first_and_each_lift_on_its_day():
    """A 1.2 m wall 2.25 m high (two lifts under the 1.5 m rule) with a window: one stop lays
    it all; the program completes lift 1 (bricks and lintels) before any lift-2 task, every task
    comes after its supports, and the schedule starts lift 2 on a later day than lift 1."""
    plan = _plan(1200, 2250, [{"id": "O", "offset": 300, "width": 600, "sill": 600, "head": 1650}])
    out = run_plan(plan, CAT, robot=load_robot())
    b, layout = out.layout.bricks, out.layout
    assert set(b.lift.tolist()) == {1, 2} and layout.masonry["lift"]["rule"] == "masonry-lift"
    lift_of = {str(i): int(d) for i, d in zip(b.id, b.lift)} | {lt.id: lt.lift for lt in layout.lintels}
    at = {}
    for k, t in enumerate(out.program.tasks):
        if isinstance(t, Place):
            at[t.brick] = k
        elif isinstance(t, SetLintel):
            at[t.lintel] = k
    assert len(at) == len(b) + len(layout.lintels)
    last_1 = max(k for i, k in at.items() if lift_of[i] == 1)
    first_2 = min(k for i, k in at.items() if lift_of[i] == 2)
    assert last_1 < first_2
    item_id = [str(x) for x in b.id] + [lt.id for lt in layout.lintels]
    for i in range(len(b)):
        assert all(at[item_id[s_]] < at[item_id[i]] for s_ in b.supports_of(i))
    sched = out.site.schedule
    assert sched["lift_day"]["1"] == 1 and sched["lift_day"]["2"] >= 2
    assert sched["build_days"] >= 2


def _two_lift_wall():
    """A 2 m wall, eight courses, with the lifts a 0.3 m lift rule would set (the courses whose
    top is above 0.3 m are lift 2)."""
    layout = layout_plan(_plan(2000, 8 * 75), CAT)
    b = layout.bricks
    lift = np.where(b.z + b.height / 2 > 0.3 + 1e-6, 2, 1)
    return replace(layout, bricks=replace(b, lift=lift))


def test_stops_lay_lift_by_lift_and_the_bound_counts_the_lifts():
    """Stops A (x < 1.1 m) and B (x > 0.9 m), every height: with two lifts every lift-1 brick
    comes before any lift-2 brick, so each lift needs both stops and only one stop can end
    lift 1 and begin lift 2: three stops at least, which the lift bound says (2 + 2 - 1) where
    the set cover says 2; the planner's stops keep the lift order and are no fewer."""
    layout = _two_lift_wall()
    b = layout.bricks
    reach = csr_matrix(np.array([b.x < 1.1, b.x > 0.9]))
    poses = np.array([[0.5, -1.5, 0.0], [1.5, -1.5, 0.0]])
    order, sets, _ = _plan_stations(layout, reach, poses, REF, _world_at)
    stop = np.full(len(b), -1)
    for k, s_ in enumerate(sets):
        stop[s_] = k
    assert (stop >= 0).all() and lift_order_ok(b, stop)
    assert max(stop[b.lift == 1]) <= min(stop[b.lift == 2])
    assert len(order) >= 3
    assert cover_lower_bound(reach)[0] == 2
    lb, how = lift_cover_bound(layout, reach)
    assert lb == 3 and "lift by lift" in how
    assert lb <= len(order)
    # the gates are in the build order between stops: lift-2 items after a gate after lift 1
    sup, _ = _support_matrix(layout)
    assert sup.shape[0] == len(b) + len(layout.lintels) + 1


def test_without_lifts_no_gates():
    layout = layout_plan(_plan(2000, 8 * 75), CAT)
    assert set(layout.bricks.lift.tolist()) == {1}
    sup, _ = _support_matrix(layout)
    assert sup.shape[0] == len(layout.bricks) + len(layout.lintels)


def test_the_timeline_starts_each_lift_on_a_new_work_day():
    """Two stops, 1 h of cycles each; the second ends lift 1 and begins lift 2: lift 2 waits for
    the next 8 h work day even though the robot has time left on day 1."""
    from types import SimpleNamespace

    from kbts.site_schedule import _timeline

    layout = _two_lift_wall()
    b = layout.bricks
    one, two = np.flatnonzero(b.lift == 1), np.flatnonzero(b.lift == 2)
    s1 = SimpleNamespace(id="S1", bricks=[str(x) for x in b.id[one[:len(one) // 2]]])
    s2 = SimpleNamespace(id="S2", bricks=[str(x) for x in b.id[np.r_[one[len(one) // 2:], two]]])
    plan = SimpleNamespace(stations=[s1, s2])
    per = [np.full(len(s1.bricks), 3600.0 / len(s1.bricks)), np.full(len(s2.bricks), 3600.0 / len(s2.bricks))]
    day = 8 * 3600.0
    end, starts, lift_start = _timeline(layout, plan, per, np.array([60.0, 60.0]), day)
    assert lift_start[1] < day and day - 1e-6 <= lift_start[2] < 2 * day
    n2 = len(two) / len(s2.bricks)
    assert end > day and abs(end - (day + 3600.0 * n2)) < 1.0
    assert starts[0] == 0.0 and starts[1] < day


def test_a_lift_order_no_stop_can_keep_names_the_upper_lift():
    """As in the house (inner walls' upper lift laid from inside rooms that the outer walls'
    first lift closes off): stop 1 lays the right half's upper lift and is admissible only once
    the left end's lower lift (x < 0.15 m) is not built yet (in the unbuilding: gone); stop 0
    lays the rest. Without lifts the plan exists (0, 1, 0); lift by lift it cannot, and the
    error names lift 2's bricks (what the lower lift waits for), not the first course."""
    import pytest

    from kbts.site_types import SiteError
    from kbts.stations import without_lifts

    layout = _two_lift_wall()
    b = layout.bricks
    up_right = (b.x > 1.4) & (b.lift == 2)
    reach = csr_matrix(np.array([~up_right, up_right]))
    poses = np.array([[0.5, -1.5, 0.0], [1.5, -1.5, 0.0]])
    closing = (b.x < 0.15) & (b.lift == 1)

    def admissible(world, present, sel):
        return ~((sel == 1) & bool(np.any(present & closing)))

    flat = _plan_stations(without_lifts(layout), reach, poses, REF, _world_at, admissible=admissible)
    assert len(flat[0]) >= 3
    with pytest.raises(SiteError, match="of lift 2") as exc:
        _plan_stations(layout, reach, poses, REF, _world_at, admissible=admissible)
    named = str(exc.value).split(": ")[-1].split(", ")
    lift_of = dict(zip(map(str, b.id), b.lift.tolist()))
    assert named and all(lift_of[x] == 2 for x in named)
