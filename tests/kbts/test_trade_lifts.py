"""Issue 15, beyond the defects: the lift per day (the build order lays lift by lift, each day no
more than 1.5 m on any wall, day boundaries in the layout) and the named rules a site engineer
checks (lift, movement joints, slenderness)."""
from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import lay  # noqa: E402
from trade_plans import plan_doc  # noqa: E402


def test_lift_per_day_movement_joints_and_slenderness_are_named_rules():
    doc = plan_doc([{"id": "LONG", "start": [0, 0], "end": [13000, 0], "height": 600},
                {"id": "TALL", "start": [0, 3000], "end": [2000, 3000], "height": 1800}])
    plan, layout = lay(doc)
    m = layout.masonry
    assert m["movement_joints"][0]["walls"] == ["LONG"] and m["movement_joints"][0]["rule"] == "movement-joints-clay"
    assert m["movement_joints"][0]["at"] == [pytest.approx(6.5, abs=0.25)]  # on a perpend of course 1
    assert m["movement_joints"][0]["laid"] is True
    assert [s["wall"] for s in m["slenderness"]] == ["TALL"]  # 2 x 1800 / 102.5 = 35 > 27
    assert any(w.startswith("slenderness: wall 'TALL'") and "free-standing-slenderness" in w for w in layout.warnings)
    t = layout.bricks
    top = t.z + t.height / 2
    assert m["lift"]["rule"] == "masonry-lift" and m["lift"]["lift_per_day_m"] == 1.5
    assert set(t.lift[t.wall == "LONG"].tolist()) == {1}
    assert np.all(t.lift[(t.wall == "TALL") & (top > 1.5 + 1e-6)] == 2)
    assert np.all(t.lift[(t.wall == "TALL") & (top <= 1.5)] == 1)
    assert {b["lift"] for b in layout.to_json()["bricks"]} == {1, 2}


def _check_lifts(layout, per=1.5):
    """The build order lays lift by lift (seq non-decreasing in lift, bricks and lintels), each
    item after its supports, the day boundaries in ``masonry['lift']['days']`` are the order's,
    and no day raises any wall by more than ``per`` [m]."""
    from kbts.sequence import check_order

    t = layout.bricks
    items = [(int(s), int(d)) for s, d in zip(t.seq, t.lift)] + [(lt.seq, lt.lift) for lt in layout.lintels]
    items.sort()
    lifts_in_order = [d for _, d in items]
    assert lifts_in_order == sorted(lifts_in_order)
    assert check_order(t, layout.lintels) == []
    days = layout.masonry["lift"]["days"]
    assert [d["lift"] for d in days] == sorted(set(lifts_in_order))
    assert days[0]["first_seq"] == 0 and days[-1]["last_seq"] == len(items) - 1
    for a, b in zip(days[:-1], days[1:]):
        assert b["first_seq"] == a["last_seq"] + 1
    assert sum(d["bricks"] for d in days) == len(t) and sum(d["lintels"] for d in days) == len(layout.lintels)
    top = t.z + t.height / 2
    for wall in np.unique(t.wall):
        reached = min(t.z[t.wall == wall] - t.height[t.wall == wall] / 2) - 0.010  # the wall's base (a bed below)
        for d in sorted(set(t.lift[t.wall == wall].tolist())):
            sel = (t.wall == wall) & (t.lift == d)
            assert top[sel].max() - reached <= per + 1e-6
            reached = top[sel].max()


def test_build_order_lays_lift_by_lift_with_day_boundaries():
    """Lift per day (issue 15, beyond the defects): a wall 3 m high and one standing on a
    1.6 m base (a plinth or an upper floor). The order used to sort by height only, so the
    first wall's second lift (from 1.5 m) was laid before the raised wall's first courses and
    lifts did not follow the order; lintels had no lift; a day could lay more than 1.5 m. Now
    each day ends at the highest course within 1.5 m of the last, the raised wall starts after
    the days that built what is below its base, the order lays lift by lift and the layout
    gives each day's first and last seq."""
    doc = plan_doc([{"id": "A", "start": [0, 0], "end": [2000, 0], "height": 3000,
                 "openings": [{"id": "D", "kind": "door", "offset": 500, "width": 900, "head": 2100}]},
                {"id": "B", "start": [0, 2000], "end": [2000, 2000], "height": 1200, "base_z": 1600}])
    plan, layout = lay(doc)
    _check_lifts(layout)
    t = layout.bricks
    # the course tops nearest under 1.5 m are at 1.493 m: a fixed 1.5 m band would lay 1.507 m
    # on day 2; 3.0 m takes three days
    assert set(t.lift[t.wall == "A"].tolist()) == {1, 2, 3}
    assert set(t.lift[t.wall == "B"].tolist()) == {3}  # after the days of A below 1.6 m; 1.2 m in one day
    assert layout.lintels[0].lift == 2 and layout.to_json()["lintels"][0]["lift"] == 2
    days = layout.masonry["lift"]["days"]
    assert [d["lift"] for d in days] == [1, 2, 3] and days[1]["lintels"] == 1


def test_house_build_order_keeps_the_lift_rule():
    plan, layout = lay(json.loads((Path(__file__).resolve().parents[2] / "data" / "walls" / "house.json").read_text()))
    _check_lifts(layout)
    assert [d["lift"] for d in layout.masonry["lift"]["days"]] == [1, 2]  # 2.7 m: two days
