"""Issue 15, defect 5: Flemish-bond quoins, a stretcher of the outer leaf or a header with a
queen closer beside it, alternating, never a straight joint up the corner."""
from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import check_no_overlap, lay  # noqa: E402
from trade_plans import footprints_overlap, plan_doc  # noqa: E402


def _face_joints(layout, k, axis, value, lo, hi):
    """Perpends [m] on the face of course k that lies on the line ``axis`` = ``value`` (0: x,
    1: y; the face of the bricks whose footprint has an edge there), between ``lo`` and ``hi``
    along it; and the units' lengths on the face in order [m]."""
    t = layout.bricks
    ext = np.where(t.header, t.across, t.along), np.where(t.header, t.along, t.across)
    c, s = np.abs(np.cos(t.yaw)), np.abs(np.sin(t.yaw))
    hx, hy = (ext[0] * c + ext[1] * s) / 2, (ext[0] * s + ext[1] * c) / 2
    ctr = (t.x, t.y)
    half = (hx, hy)
    other = 1 - axis
    on = (t.course == k) & ((np.abs(ctr[axis] - half[axis] - value) < 1e-4) | (np.abs(ctr[axis] + half[axis] - value) < 1e-4))
    a = ctr[other][on] - half[other][on]
    b = ctr[other][on] + half[other][on]
    o = np.argsort(a)
    a, b = a[o], b[o]
    joints = (b[:-1] + a[1:]) / 2
    keep = (joints > lo) & (joints < hi) & (a[1:] - b[:-1] < 0.03)
    return joints[keep], b - a


FLEMISH_L = plan_doc([{"id": "A", "start": [0, 0], "end": [2000, 0], "height": 450},
                  {"id": "B", "start": [0, 0], "end": [0, 2000], "height": 450}], thickness=215, bond="flemish")


@pytest.mark.parametrize("closed", [False, True])
def test_flemish_corner_has_a_quoin_and_a_closer_not_a_straight_joint(closed):
    # before: both leaves of the through wall ran to the arris with half bats, so a perpend
    # 107.5 mm from the arris ran up every course (2.4 mm lap); now the quoin is a stretcher of
    # the outer leaf, showing its header on the return face, with a queen closer beside it
    doc = json.loads(json.dumps(FLEMISH_L))
    if closed:  # a closed rectangle: every run bonded at both ends
        doc["walls"] = [{"id": "A", "start": [0, 0], "end": [2000, 0], "height": 450},
                        {"id": "C", "start": [2000, 0], "end": [2000, 2000], "height": 450},
                        {"id": "D", "start": [2000, 2000], "end": [0, 2000], "height": 450},
                        {"id": "B", "start": [0, 2000], "end": [0, 0], "height": 450}]
    plan, layout = lay(doc)
    check_no_overlap(plan, layout)
    assert not footprints_overlap(layout)
    from test_layout_invariants import check_supported

    check_supported(plan, layout)
    n = int(layout.bricks.course.max())
    for axis, value, arris in ((1, -0.1075, -0.1075), (0, -0.1075, -0.1075)):
        lo, hi = arris, arris + 0.6
        prev = None
        starts = set()
        for k in range(1, n + 1):
            joints, lens = _face_joints(layout, k, axis, value, lo - 0.2, hi)
            first = tuple(np.round(lens[:2] * 1e3, 1))
            starts.add(first[0])
            if first[0] == pytest.approx(102.5, abs=0.2):
                assert first[1] == pytest.approx(46.25, abs=0.2)  # the quoin header, then the queen closer
            else:
                assert first[0] == pytest.approx(215.0, abs=0.2)  # the quoin's stretcher face
            if prev is not None:
                laps = np.abs(joints[:, None] - prev[None, :]).min(axis=1)
                assert laps.min() >= 0.040, (axis, k, laps.min())
            prev = joints
        assert starts == {102.5, 215.0}  # alternating
