"""The mount's check of the arm's place moves against the applicator's body (kbts.station_work,
session 16: the cull of every move at once before FCL) chooses what asking FCL for every move
chooses."""
from __future__ import annotations

import numpy as np

from kbts.catalog import Catalog
from kbts.layout import layout_plan
from kbts.program import ParameterSets
from kbts.site import plan_site_work
from kbts.spec import check_plan, parse_plan
from kbts.station_work import plan_station_work
from motion.robot import load_robot
from tests.plans import turned_u

ROBOT = load_robot()


def test_the_mount_with_the_cull_is_the_mount_fcl_alone_chooses(monkeypatch):
    import kbts.arm_probes as ap
    from kbts.arm_collision import _Prober

    cat = Catalog.from_seed()
    plan = parse_plan(turned_u())
    check_plan(plan, cat)
    layout = layout_plan(plan, cat)
    sp = plan_site_work(plan, layout, cat, ROBOT, options={"collisions": "off"})
    params = ParameterSets(cat, plan, layout)
    culled = plan_station_work(ROBOT, sp, layout, params, _Prober(plan, layout, ROBOT))
    calls = []
    monkeypatch.setattr(ap, "_may_touch_each", lambda shapes, *a: calls.append(len(shapes)) or np.ones(len(shapes), bool))
    monkeypatch.setattr(ap, "_may_touch", lambda *a, **k: True)
    asked = plan_station_work(ROBOT, sp, layout, params, _Prober(plan, layout, ROBOT))
    assert calls  # the mounts' check ran (and asked FCL of every move)
    assert set(culled) == set(asked)
    for sid in culled:
        a, b = culled[sid], asked[sid]
        assert (a.mount is None) == (b.mount is None)
        if a.mount is not None:
            assert a.mount.name == b.mount.name and np.allclose(a.mount.station, b.mount.station)
        assert list(a.order.bricks) == list(b.order.bricks)
