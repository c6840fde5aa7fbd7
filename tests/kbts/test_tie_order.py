"""A tied cavity wall's leaves rise together (kbts.tie_order): no brick over a tie, in either
leaf, is laid before the bricks under it in the other leaf, in the stations' precedence and so
at the stops the site plan lays them from. Before, the stops could raise one leaf far ahead of
the other (xbim SampleHouse: the block leaf's first courses after the brick leaf stood 0.7 m
high) and the arm laying the low leaf reached over the high one."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from trade_plans import plan_doc  # noqa: E402

from kbts.catalog import Catalog
from kbts.layout import layout_plan
from kbts.spec import check_plan, parse_plan
from kbts.stations import _dependent_levels, _support_matrix
from kbts.tie_order import tie_order_pairs

CAT = Catalog.from_seed()


@pytest.fixture(scope="module")
def cavity():
    """Two leaves 3.0 x 1.2 m, 177.5 mm apart (75 mm cavity), tied: A's field names B."""
    doc = plan_doc([{"id": "A", "start": [0, 0], "end": [3000, 0], "height": 1200, "ties": {"to": "B"}},
                    {"id": "B", "start": [0, 177.5], "end": [3000, 177.5], "height": 1200}])
    plan = parse_plan(doc)
    check_plan(plan, CAT)
    return plan, layout_plan(plan, CAT)


def test_bricks_over_a_tie_wait_for_the_other_leaf_under_it(cavity):
    _, layout = cavity
    b = layout.bricks
    index = {str(i): k for k, i in enumerate(b.id)}
    sup, _ = _support_matrix(layout)
    assert len(layout.ties) > 0
    for t in layout.ties:
        (ua, ub), (oa, ob) = t.under, t.over
        for over, under in ((oa, ub), (ob, ua)):  # old code: no such precedence (leaves independent)
            for o in over:
                for u in under:
                    assert sup[index[o], index[u]] == 1, (t.id, o, u)
    rows, cols = tie_order_pairs(layout)
    assert len(rows) and np.all(np.asarray(b.z)[rows] > np.asarray(b.z)[cols])  # upward only: no cycle
    assert (_dependent_levels(sup) >= 0).all()


def test_a_veneer_or_an_untied_plan_adds_no_pairs():
    doc = plan_doc([{"id": "A", "start": [0, 0], "end": [2000, 0], "height": 600}])
    plan = parse_plan(doc)
    check_plan(plan, CAT)
    rows, cols = tie_order_pairs(layout_plan(plan, CAT))
    assert len(rows) == 0 and len(cols) == 0
