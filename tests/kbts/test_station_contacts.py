"""A stop's laying order against its own place moves (issue 17 §3, kbts.station_contacts and
kbts.program_order): the house's T-junction contact built small (the vehicle beside a through
wall reaches over it to lay the butting wall's top courses; laid course by course, the
pantograph's lower bar dips into the through wall's top courses near the junction) collides in
the old order and is clear in the new one, which keeps every brick after its supports; the
cull before FCL never hides a pair FCL finds."""
from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as hst

from kbts.arm_collision import SAMPLES, _Prober, check_place_moves
from kbts.catalog import Catalog
from kbts.layout import layout_plan
from kbts.program import ParameterSets
from kbts.site_types import Pick, Station
from kbts.spec import check_plan, parse_plan
from kbts.station_work import plan_station_work
from motion.robot import load_robot

CAT = Catalog.from_seed()
ROBOT = load_robot()
POSE = (0.80, 0.03, -math.pi / 2)  # as the house's S30 beside C1 (x = 4.106 m) at C5's line


@pytest.fixture(scope="module")
def tee():
    """Through wall T along y at x = 0, wall B butting into it from -x, both 2.7 m (36
    courses); the vehicle 0.8 m on T's other side facing -y. S2 lays every brick the arm
    reaches from there (pallet ahead on the right), S1 the rest afterwards."""
    doc = {"schema": "wallbuilder/plan@1", "units": "mm", "name": "tee",
           "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
           "walls": [{"id": "T", "start": [0, -700], "end": [0, 700], "height": 2700},
                     {"id": "B", "start": [0, 0], "end": [-2500, 0], "height": 2700}]}
    plan = parse_plan(doc)
    check_plan(plan, CAT)
    layout = layout_plan(plan, CAT)
    b = layout.bricks
    pr = _Prober(plan, layout, ROBOT)
    pr.solve(POSE, range(len(b)))
    near = [i for i in range(len(b)) if pr.geometry(POSE, i)[2] == len(SAMPLES)]
    far = sorted(set(range(len(b))) - set(near))
    c, s = math.cos(POSE[2]), math.sin(POSE[2])
    pick = (POSE[0] + c * 0.9 + s * 0.75, POSE[1] + s * 0.9 - c * 0.75, 0.7, POSE[2])
    picks = [Pick(i, str(b.brick[i]), "S2", "P1", k, pick) for k, i in enumerate(near)]
    ids = lambda ix: tuple(str(b.id[i]) for i in ix)  # noqa: E731
    stations = [Station("S2", *POSE, bricks=ids(near), pallets=()), Station("S1", *POSE, bricks=ids(far), pallets=())]
    params = ParameterSets(CAT, plan, layout)
    stop = SimpleNamespace(stations=stations[:1], picks=picks)
    site = SimpleNamespace(stations=stations, pallets=[], pallet_life={}, picks=picks)
    return plan, layout, site, pr, plan_station_work(ROBOT, stop, layout, params), \
        plan_station_work(ROBOT, stop, layout, params, pr)


def test_the_tee_collides_in_course_order_and_is_clear_when_the_far_side_goes_first(tee):
    plan, layout, site, pr, old, new = tee
    site.station_work = old
    col, checked = check_place_moves(plan, layout, site, ROBOT, CAT, prober=pr)
    hits = [c for c in col if c.station == "S2"]
    assert checked > 0 and len(hits) >= 3
    # B's top courses beyond T, the lower bar touching T's courses near the junction
    assert all(c.brick.startswith("B-") and "link C-F touches brick T-" in c.with_ for c in hits)
    site.station_work = new
    col2, checked2 = check_place_moves(plan, layout, site, ROBOT, CAT, prober=pr)
    assert checked2 == checked
    assert [c for c in col2 if c.station == "S2"] == []
    so = new["S2"].order
    assert so.place_contacts[0] >= len(hits) and so.place_contacts[1] == 0
    assert so.to_json()["place_contacts"] == {"avoided": so.place_contacts[0], "left": 0}
    assert "place_contacts" not in old["S2"].order.to_json()


def test_the_new_order_keeps_the_supports_and_the_picks(tee):
    _, layout, site, _, old, new = tee
    b = layout.bricks
    n = len(b)
    so = new["S2"].order
    assert sorted(so.bricks) == sorted(old["S2"].order.bricks)
    at = {i: k for k, i in enumerate(so.bricks)}
    for i in so.bricks:
        for j in b.supports_of(i):
            if int(j) < n and int(j) in at:
                assert at[int(j)] < at[i], (b.id[i], b.id[j])
    assert sorted(p.slot for p in so.picks) == sorted(p.slot for p in site.picks)


def test_a_pair_that_would_undo_a_support_is_left_not_taken():
    """_contact_edges: a before b is taken; a pair whose a rests on its b (b needed first) is
    left; one whose b rests on a is dropped (any order keeps it); lifts are not crossed."""
    from kbts.program_order import _contact_edges, _contact_levels

    need = [set(), {0}, {1}, set()]  # 0 <- 1 <- 2 (2 rests on 1 rests on 0); 3 alone
    lift = np.array([0, 0, 0, 0])
    taken, left = _contact_edges(need, [(2, 3), (1, 0), (0, 2), (3, 2), (3, 3)], lift)
    # (2, 3): 3 after 2; (3, 2) would close a cycle with it; (1, 0): 1 needs 0: left; (0, 2): implied
    assert taken == [(2, 3)] and sorted(left) == [(1, 0), (3, 2)]
    assert _contact_edges(need, [(3, 0)], np.array([0, 0, 0, 1]))[1] == [(3, 0)]  # 3 of a later lift
    lv = _contact_levels(np.array([0, 1, 2, 0]), taken)
    assert list(lv) == [0, 1, 0, 0]  # 2 is laid in the round of 3's level


_coord = hst.floats(-0.4, 0.4)
_size = hst.floats(0.02, 0.3)
_yaw = hst.floats(-4.0, 4.0)


@settings(max_examples=80, deadline=None)
@given(boxes=hst.lists(hst.tuples(_size, _size, _size, _coord, _coord, _coord, _yaw), min_size=2, max_size=8),
       caps=hst.lists(hst.lists(hst.tuples(_coord, _coord, _coord, _coord, _coord, _coord, hst.floats(0.005, 0.08)),
                                max_size=4), min_size=2, max_size=8),
       centres=hst.lists(hst.lists(hst.tuples(_coord, _coord, _coord), max_size=3), min_size=2, max_size=8))
def test_the_stop_wide_cull_never_hides_a_pair_fcl_finds(boxes, caps, centres):
    """candidate_pairs (all the stop's probes against all its bricks at once) keeps every
    (move, brick) pair where FCL finds a contact between one of the move's probes (capsules,
    its held brick: the move's own brick's size and yaw) and the brick."""
    import fcl

    from kbts.arm_collision import _box, _Boxes, _capsule, _half, _ProbeShapes
    from kbts.station_contacts import candidate_pairs

    m = min(len(boxes), len(caps), len(centres))
    boxes = boxes[:m]
    shapes, objs = [], []
    for k in range(m):
        cs = [(np.array(c[:3]), np.array(c[3:6]), c[6]) for c in caps[k]]
        shapes.append(_ProbeShapes(cs, [np.array(c) for c in centres[k]], boxes[k][:3], boxes[k][6]))
        objs.append([_capsule(*c)[0] for c in cs] + [_box(boxes[k][:3], c, boxes[k][6])[0] for c in centres[k]])
    bx = _Boxes.of([x[3:6] for x in boxes], [_half(x[:3]) for x in boxes], [x[6] for x in boxes])
    got = set(candidate_pairs(shapes, bx, np.zeros(m), np.ones(m, bool)))
    for a in range(m):
        for q in range(m):
            if a == q:
                continue
            w = _box(boxes[q][:3], boxes[q][3:6], boxes[q][6])[0]
            if any(fcl.collide(p, w, fcl.CollisionRequest(), fcl.CollisionResult()) > 0 for p in objs[a]):
                assert (a, q) in got
