"""Property tests of the layout over random valid plans (hypothesis, seeded and bounded).

Each random plan is laid out and checked with the independent rules of
``test_layout_invariants``: no overlapping bricks (joints respected), nothing in an opening,
every brick above course 1 resting on most of its bed, everything inside its wall's envelope,
perpends of consecutive courses at least a quarter brick apart, no cut below the minimum.
"""
from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, seed, settings
from hypothesis import strategies as st

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import check_all, lay  # noqa: E402

SETTINGS = dict(max_examples=25, deadline=None, derandomize=True,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
MARGIN = 650.0  # openings keep this far from wall ends [mm]
MODULE_UK = 0.225 * 0.075  # one UK brick with its joints [m^2]

BRICKS = {  # id: (length, width, height) [mm]
    "uk-215x102.5x65": (215, 102.5, 65),
    "de-nf-240x115x71": (240, 115, 71),
    "us-modular-194x92x57": (193.7, 92.1, 57.2),
    "block-440x215x100": (440, 100, 215),
}


def _plan(walls, brick="uk-215x102.5x65", bond="stretcher", thickness=None):
    L, W, H = BRICKS[brick]
    t = thickness if thickness is not None else (L if bond in ("english", "flemish", "header") else W)
    return {"schema": "wallbuilder/plan@1", "name": "random", "units": "mm",
            "defaults": {"brick": brick, "mortar": "m4", "bond": bond, "thickness": t,
                         "bed_joint": 10, "head_joint": 10, "head_joint_tolerance": 2},
            "walls": walls}


@st.composite
def openings(draw, length, height, prefix, margin=600.0):
    """0-2 openings along a wall ``length`` mm long, ``margin`` mm from its ends and apart."""
    out = []
    pos = margin
    for i in range(draw(st.integers(0, 2))):
        width = draw(st.floats(400, 1400)).__round__(1)
        gap = draw(st.floats(0, 1500)).__round__(1)
        if pos + gap + width > length - margin:
            break
        off = pos + gap
        door = draw(st.booleans())
        sill = 0.0 if door else draw(st.floats(150, 900)).__round__(1)
        head_max = height - 350
        if head_max < sill + 300:
            break
        head = draw(st.floats(sill + 300, head_max)).__round__(1)
        out.append({"id": f"{prefix}O{i}", "kind": "door" if door else "window", "offset": off, "width": width,
                    "sill": sill, "head": head})
        pos = off + width + 900
    return out


@st.composite
def straight_walls(draw):
    bond = draw(st.sampled_from(["stretcher", "english", "flemish", "header", "stack"]))
    brick = draw(st.sampled_from(["uk-215x102.5x65", "de-nf-240x115x71", "us-modular-194x92x57"]
                                 + (["block-440x215x100"] if bond in ("stretcher", "stack") else [])))
    L, W, H = BRICKS[brick]
    height = round(draw(st.floats(400, 2600)), 1)
    if brick == "block-440x215x100":
        height = max(height, 1300.0)
    if bond in ("stretcher", "stack"):
        # any length, any openings: head joints adjust or cuts fill in
        length = round(draw(st.floats(1200, 7000)), 1)
        ops = draw(openings(length, height, "W"))
    else:
        # quarter-lap bonds are rigid (a joint may move only ~2.5 mm and keep its quarter-brick
        # lap), so they are checked on their module: n whole bricks (Flemish: n stretcher+header
        # pairs) long, no openings
        if brick == "us-modular-194x92x57":
            brick = "uk-215x102.5x65"
            L, W, H = BRICKS[brick]
        n = draw(st.integers(3, 20))
        length = n * (L + W + 20) - 10 if bond == "flemish" else n * (L + 10) - 10
        ops = []
    yaw = draw(st.sampled_from([0.0, 0.5, 1.0, 1.5])) * math.pi
    x0, y0 = round(draw(st.floats(-2000, 2000)), 1), round(draw(st.floats(-2000, 2000)), 1)
    end = [round(x0 + length * math.cos(yaw), 3), round(y0 + length * math.sin(yaw), 3)]
    return _plan([{"id": "W", "start": [x0, y0], "end": end, "height": height, "openings": ops}], brick, bond)


@st.composite
def rooms(draw):
    """Four stretcher-bond walls with bonded corners, of any (not only modular) size."""
    brick = draw(st.sampled_from(["uk-215x102.5x65", "de-nf-240x115x71"]))
    X = round(draw(st.floats(1400, 5000)), 1)
    Y = round(draw(st.floats(1400, 5000)), 1)
    H = round(draw(st.floats(500, 2600)), 1)
    pts = [(0, 0), (X, 0), (X, Y), (0, Y)]
    walls = []
    for i in range(4):
        a, b = pts[i], pts[(i + 1) % 4]
        length = X if i % 2 == 0 else Y
        ops = draw(openings(length, H, f"R{i}", margin=MARGIN)) if draw(st.booleans()) else []
        walls.append({"id": f"R{i}", "start": list(a), "end": list(b), "height": H, "openings": ops})
    return _plan(walls, brick)


@st.composite
def english_rooms(draw):
    """Four one-brick walls in English bond, outside dimensions on the brick module (n * 225 - 10
    mm): queen closers at every quoin, no cuts."""
    nx, ny = draw(st.integers(5, 20)), draw(st.integers(5, 20))
    X, Y = nx * 225 - 10 - 215, ny * 225 - 10 - 215  # centre lines
    H = round(draw(st.floats(500, 2000)), 1)
    pts = [(0, 0), (X, 0), (X, Y), (0, Y)]
    walls = [{"id": f"E{i}", "start": list(pts[i]), "end": list(pts[(i + 1) % 4]), "height": H} for i in range(4)]
    return _plan(walls, bond="english")


@st.composite
def tees(draw):
    """A straight wall with a stem (a T-junction) or two (a crossing), plus a corner."""
    L = round(draw(st.floats(2500, 7000)), 1)
    H = round(draw(st.floats(500, 2400)), 1)
    s = round(draw(st.floats(800, L - 800)), 1)
    stem = round(draw(st.floats(1000, 3000)), 1)
    walls = [{"id": "A", "start": [0, 0], "end": [L, 0], "height": H},
             {"id": "B", "start": [s, 0], "end": [s, stem], "height": H}]
    kind = draw(st.sampled_from(["tee", "cross", "corner+tee", "split-tee"]))
    if kind == "cross":
        walls.append({"id": "C", "start": [s, 0], "end": [s, -stem], "height": H})
    elif kind == "corner+tee":
        walls.append({"id": "C", "start": [L, 0], "end": [L, stem], "height": H})
    elif kind == "split-tee":  # the through wall drawn as two walls meeting at the T
        walls[0] = {"id": "A", "start": [0, 0], "end": [s, 0], "height": H}
        walls.append({"id": "A2", "start": [s, 0], "end": [L, 0], "height": H})
    return _plan(walls)


@settings(**SETTINGS)
@given(straight_walls())
# a block wall just over the rule's 6 m spacing: its one movement joint is a 10 mm straight joint
# through every course (rule movement-joints-block), not a perpend to lap
@example(_plan([{"id": "W", "start": [0.0, 0.0], "end": [6001.0, 0.0], "height": 1300.0, "openings": []}],
               "block-440x215x100"))
def test_straight_walls_obey_the_rules(doc):
    plan, layout = lay(doc)
    check_all(plan, layout)


@settings(**SETTINGS)
@given(rooms())
def test_rooms_with_bonded_corners_obey_the_rules(doc):
    plan, layout = lay(doc)
    check_all(plan, layout)


def _room_plan(brick, X, Y, H, wall, opening):
    """A bonded-corner room (as ``rooms`` draws) with one opening in wall ``wall``."""
    pts = [(0, 0), (X, 0), (X, Y), (0, Y)]
    walls = [{"id": f"R{i}", "start": list(pts[i]), "end": list(pts[(i + 1) % 4]), "height": H,
              "openings": [opening] if i == wall else []} for i in range(4)]
    return _plan(walls, brick)


@pytest.mark.parametrize("X, Y, H, wall, opening, into", [
    # no bed joint of 8-12 mm meets these 71 mm courses: the course under the window ends 4 mm
    # above its sill (found in a long run, the pool of drawn constants then depending on order)
    (1400.0, 1700.0, 1041.0, 3, {"id": "R3O0", "kind": "window", "offset": 650.0, "width": 400.0,
                                 "sill": 391.0, "head": 691.0}, ("sill", 4.0)),
    # ... and the lintel starts 1 mm below the head (found once the pool was pinned)
    (1700.0, 1400.0, 1027.0, 0, {"id": "R0O0", "kind": "window", "offset": 650.0, "width": 400.0,
                                 "sill": 150.0, "head": 677.0}, ("head", -1.0)),
])
def test_openings_off_the_gauge_are_built_within_its_tolerance_and_reported(X, Y, H, wall, opening, into):
    """The masonry-gauge rule may end a course up to 5 mm into an opening where no joint in its
    range meets the drawn sill or head; the layout reports the opening as built and nothing
    enters it as built (these plans once failed the property test's drawn-opening check)."""
    plan, layout = lay(_room_plan("de-nf-240x115x71", X, Y, H, wall, opening))
    check_all(plan, layout)
    o = next(m for m in layout.masonry["openings"] if m["opening"] == opening["id"])
    name, d = into
    assert (o["built_" + name] - o[name]) * 1e3 == pytest.approx(d, abs=0.5)
    assert any(f"opening {opening['id']!r} of wall 'R{wall}' is built" in m for m in layout.warnings)


@settings(**(SETTINGS | {"max_examples": 10}))
@given(english_rooms())
def test_english_bond_rooms_obey_the_rules(doc):
    plan, layout = lay(doc)
    check_all(plan, layout)
    kinds = set(layout.bricks.kind_name)
    assert kinds <= {"full", "header", "quarter"}  # whole bricks and queen closers only


@settings(**SETTINGS)
@given(tees())
def test_t_junctions_and_crossings_obey_the_rules(doc):
    plan, layout = lay(doc)
    check_all(plan, layout)


@settings(max_examples=15, deadline=None, derandomize=True)
@given(st.floats(6000, 20000), st.floats(1500, 3000), st.sampled_from([0.0, 0.3, 1.2]))
@example(6799.0, 1500.0, 0.0)  # 4.2 % more pieces than 59.3 / m^2 (the closers of a short wall)
def test_plain_wall_uses_59_3_bricks_per_square_metre(length, height, yaw):
    """1 / (0.225 m x 0.075 m) = 59.26 bricks per m^2 of a plain 215x102.5x65 wall with 10 mm
    joints. Counted as full-brick equivalents (a half counts 0.5: (l+j)/2 of length) over the
    built area; a course's count of pieces may exceed its equivalents by two (the halves at an
    even course's ends, or an odd course's closer too short to cut laid as two pieces: 6.799 m
    is 29 full bricks, a 158 and a 106 mm piece), plus two at each movement joint's stop ends."""
    length, height = round(length, 1), round(height, 1)
    end = [round(length * math.cos(yaw), 3), round(length * math.sin(yaw), 3)]
    plan, layout = lay(_plan([{"id": "W", "start": [0, 0], "end": end, "height": height}]))
    t = layout.bricks
    area = (length / 1000) * layout.built_height["W"]
    equivalents = np.sum(t.along + 0.010) / 0.225
    per_m2 = equivalents / area
    assert per_m2 == pytest.approx(1 / MODULE_UK, rel=0.01)  # edge effect: (L + j) / L < 0.2 %
    assert 1 / MODULE_UK * 0.98 < len(t) / area
    # every course fills the wall end to end: pieces plus joints = the length; past 12 m the
    # movement joints (rule movement-joints-clay) are 16 mm gaps through every course
    mj = [a for m in layout.masonry["movement_joints"] for a in m["at"]]
    assert len(mj) == max(0, math.ceil(length / 12000) - 1)
    for k in np.unique(t.course):
        sel = t.course == k
        n = int(sel.sum())
        s1, s0 = np.sort(t.s1[sel])[:-1], np.sort(t.s0[sel])[1:]
        gaps = s0 - s1
        assert np.sum(t.along[sel]) + np.sum(gaps) == pytest.approx(length / 1000, abs=1e-6)
        at_mj = np.array([any(a - 1e-6 <= x <= b + 1e-6 for x in mj) for a, b in zip(s1, s0)], dtype=bool)
        assert np.all(np.abs(gaps[~at_mj] - 0.010) <= 0.002 + 1e-9)  # head joints within tolerance
        assert np.allclose(gaps[at_mj], 0.016) and int(at_mj.sum()) == len(mj)
        assert n >= 1
        assert n <= np.sum(t.along[sel] + 0.010) / 0.225 + 2 + 2 * len(mj) + 1e-9


@seed(7)
@settings(max_examples=10, deadline=None, derandomize=True)
@given(st.integers(2, 40), st.floats(-0.002, 0.002))
def test_head_joints_absorb_lengths_within_tolerance(n, dj):
    """A length n*l + (n-1)*(j+dj) with |dj| <= tolerance gets no cuts: the joints adjust."""
    dj = round(dj, 5)
    length = round(n * 215 + (n - 1) * (10 + dj * 1000), 3)
    plan, layout = lay(_plan([{"id": "W", "start": [0, 0], "end": [length, 0], "height": 600}]))
    t = layout.bricks
    assert not np.any(t.kind_name == "cut")
    odd = t.course % 2 == 1
    assert np.all(t.kind_name[odd] == "full")
    assert np.sum(odd & (t.course == 1)) == n
    assert np.sum(t.course == 2) == n + 1  # n - 1 full and two halves
