"""Build order and supports (kbts.sequence): every brick comes after all that support it."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import lay, load_example  # noqa: E402

from kbts.sequence import check_order  # noqa: E402


@pytest.fixture(scope="module")
def room():
    return lay(load_example("room.json"))


def test_seq_is_a_permutation_shared_by_bricks_and_lintels(room):
    _, layout = room
    seq = np.concatenate((layout.bricks.seq, [lt.seq for lt in layout.lintels]))
    assert sorted(seq.tolist()) == list(range(len(seq)))
    assert np.all(np.diff(layout.bricks.seq) > 0)  # the table is in build order


def test_every_item_follows_its_supports(room):
    _, layout = room
    assert check_order(layout.bricks, layout.lintels) == []
    doc = layout.to_json()
    seq = {b["id"]: b["seq"] for b in doc["bricks"]} | {lt["id"]: lt["seq"] for lt in doc["lintels"]}
    for b in doc["bricks"]:
        assert all(seq[s] < b["seq"] for s in b["supports"]), b["id"]
        assert (b["course"] == 1) == (b["supports"] == [])
    for lt in doc["lintels"]:
        assert lt["supports"] and all(seq[s] < lt["seq"] for s in lt["supports"])


def test_supports_are_the_items_directly_below(room):
    plan, layout = room
    t = layout.bricks
    n = len(t)
    for i in np.flatnonzero(t.course > 1)[::37]:
        for s in t.supports_of(i):
            if s < n:
                assert t.course[s] == t.course[i] - 1
                # one course lower: 65 mm and a bed joint the gauge rod kept within 8 to 12 mm
                assert 0.065 + 0.008 - 1e-9 <= t.z[i] - t.z[s] <= 0.065 + 0.012 + 1e-9
            else:
                lt = layout.lintels[s - n]
                assert lt.course + lt.courses == t.course[i]


def test_lintel_carries_the_course_above_and_rests_on_its_bearings(room):
    _, layout = room
    t = layout.bricks
    n = len(t)
    d1 = next(i for i, lt in enumerate(layout.lintels) if lt.opening == "D1")
    lt = layout.lintels[d1]
    carried = [i for i in range(n) if n + d1 in t.supports_of(i).tolist()]
    assert carried and all(t.course[i] == lt.course + 1 for i in carried)
    assert all(t.seq[i] > lt.seq for i in carried)
    # it rests on the bricks of course 28 beside the door, at least one each side
    below = lt.supports
    assert all(t.course[b] == lt.course - 1 for b in below)
    side = [np.sign((t.s0[b] + t.s1[b]) / 2 - (lt.s0 + lt.s1) / 2) for b in below]
    assert -1 in side and 1 in side


def test_corner_bricks_rest_on_the_other_wall():
    """At a bonded corner, the brick passing through in course 2 rests on the other wall's
    through brick of course 1."""
    plan, layout = lay(load_example("room.json"))
    t = layout.bricks
    ids = t.id.tolist()
    cross = 0
    for i in np.flatnonzero(t.course == 2):
        for s in t.supports_of(i):
            if s < len(t) and t.wall[s] != t.wall[i]:
                cross += 1
    assert cross >= 4  # one at each of the four corners
    assert len(set(ids)) == len(ids)
