"""The near-linear opening-overlap check of ``kbts.spec.check_structure`` reports what the
pairwise scan it replaced reported: the first opening (plan order) overlapping an earlier one,
and the first such earlier one (issue 19 item 1)."""
from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from kbts.errors import PlanError
from kbts.spec import TOL_LENGTH, parse_plan

GRID = 0.05  # [m] coordinates on a coarse grid, so that touching and overlapping both occur


def pairwise_first(ops: list[dict]) -> tuple[int, int] | None:
    """The reference: the old O(n^2) scan."""
    for j, o in enumerate(ops):
        for k in range(j):
            p = ops[k]
            horiz = min(o["offset"] + o["width"], p["offset"] + p["width"]) - max(o["offset"], p["offset"])
            vert = min(o["head"], p["head"]) - max(o["sill"], p["sill"])
            if horiz > TOL_LENGTH and vert > TOL_LENGTH:
                return j, k
    return None


def doc(ops: list[dict], length: float = 20.0, height: float = 6.0) -> dict:
    return {"units": "m", "defaults": {"brick": "b", "mortar": "m", "bond": "stretcher", "thickness": 0.1},
            "walls": [{"id": "w", "start": [0.0, 0.0], "end": [length, 0.0], "height": height, "openings": ops}]}


@st.composite
def openings(draw):
    n = draw(st.integers(0, 14))
    out = []
    for i in range(n):
        off = draw(st.integers(0, 30)) * GRID
        width = draw(st.integers(1, 12)) * GRID
        sill = draw(st.integers(0, 20)) * GRID
        head = sill + draw(st.integers(1, 20)) * GRID
        out.append({"id": f"o{i}", "offset": off, "width": width, "sill": sill, "head": head})
    return out


@settings(max_examples=400, deadline=None)
@given(openings())
def test_overlap_check_matches_the_pairwise_scan(ops):
    expected = pairwise_first(ops)
    if expected is None:
        parse_plan(doc(ops))
        return
    with pytest.raises(PlanError) as err:
        parse_plan(doc(ops))
    j, k = expected
    assert err.value.code == "opening_overlap"
    assert err.value.path == f"walls[0].openings[{j}].offset"
    assert f"(walls[0].openings[{k}])" in err.value.message


def test_stacked_openings_sharing_their_span_are_fine_and_fast_to_check():
    """Many openings over the same span, one above the other (every pair overlaps along the
    wall): the case a sweep on one axis alone would make quadratic."""
    n = 3000
    ops = [{"id": f"o{i}", "offset": 1.0, "width": 1.0, "sill": i * 0.002, "head": i * 0.002 + 0.0015}
           for i in range(n)]
    parse_plan(doc(ops, height=n * 0.002 + 1))
    ops[-1] = {**ops[-1], "sill": ops[0]["sill"], "head": ops[0]["head"] + 0.001}
    with pytest.raises(PlanError) as err:
        parse_plan(doc(ops, height=n * 0.002 + 1))
    assert err.value.path == f"walls[0].openings[{n - 1}].offset" and "(walls[0].openings[0])" in err.value.message
