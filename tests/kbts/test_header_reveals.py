"""Header bond (walls a brick's length thick, all headers on the face) at reveals (issue 15 item 6).

A reveal is a stop end: the courses beside an opening end alternately with a whole header and
with a queen closer at the arris (the closer in header bond plays the three-quarter bat's part:
it keeps the perpends a quarter brick from those of the course below), so that no perpend
next to a reveal runs straight through two courses, and every lap meets EN 1996-1-1 8.1.4
(max(0.4 x unit height, 40 mm)) or is warned with its figure.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import (EN_LAP, check_cuts, check_en_laps_warned, check_no_overlap, check_supported,  # noqa: E402
                                    check_trade, lay)

from kbts.laps import measure_laps  # noqa: E402
from tests.slow_properties import examples  # noqa: E402


def _plan(length, door, window, height=1500.0, brick="uk-215x102.5x65", thickness=215):
    """A header-bond wall ``length`` mm long with a door (offset, width) and a window
    (offset, width) [mm]."""
    return {"units": "mm", "defaults": {"brick": brick, "mortar": "m4", "thickness": thickness, "bond": "header"},
            "walls": [{"id": "W1", "start": [0, 0], "end": [length, 0], "height": height, "openings": [
                {"id": "D1", "kind": "door", "offset": door[0], "width": door[1], "head": 1050},
                {"id": "N1", "offset": window[0], "width": window[1], "sill": 450, "head": 1050}]}]}


STRAIGHT = 1e-3  # a perpend closer than this to the one below runs straight through [m]
WALLS = [(3000, (450, 900), (1900, 600)), (3470, (600, 900), (2100, 900)),
         (4210, (1000, 840), (2600, 1000)), (2800, (300, 760), (1700, 700))]


def _reveal_laps(layout, plan):
    """Laps [m] of the perpends within two header pitches of a reveal, in the courses beside
    the openings (under the lowest lintel)."""
    t = layout.bricks
    rep = measure_laps(t, layout.lintels, 0.010)
    top = min(lt.course for lt in layout.lintels)
    rev = np.array([x for o in plan.walls[0].openings for x in (o.offset, o.offset + o.width)])
    near = (rep.course < top) & (np.min(np.abs(rep.s[:, None] - rev[None, :]), axis=1) < 0.225)
    return rep.lap[near]


@pytest.mark.parametrize("length,door,window", WALLS)
def test_header_bond_reveals_have_no_straight_joints(length, door, window):
    """Hand check, 3000 mm wall, door 450-1350: the pier 0-450 is a stop end at both ends;
    laid from the wall's grid alone both its courses 1 and 2 ended with a 60 mm cut at the
    door (a straight joint 385.6 mm along, lap 0). Laid as stop ends, courses end alternately
    with a header and a queen closer. A 450 mm pier is off the header module (4 headers and 3
    joints: 440 mm, 5 and 4: 552.5) and no split of its two courses into headers and cuts of
    at least a closer keeps 40 mm laps (the hand search runs out 4 mm short at the last
    joint): such laps are warned with their figure, but no perpend runs straight through (a
    lap under 1 mm; 0.0 mm before). Where a reveal falls a few millimetres off a perpend of the
    sill course, the course over the sill cannot lap both (6.6 mm at 2500 mm here), and says so."""
    plan, layout = lay(_plan(length, door, window))
    laps = _reveal_laps(layout, plan)
    assert laps.min() >= STRAIGHT, f"straight joint at a reveal: lap {laps.min() * 1e3:.1f} mm"
    check_no_overlap(plan, layout)
    check_supported(plan, layout)
    check_cuts(plan, layout)
    check_en_laps_warned(plan, layout)


# piers on the header module (n headers and n - 1 joints of 10 mm: 112.5 n - 10 mm)
MODULE_WALLS = [(3000, (665, 900), (2230, 555)), (3590, (440, 1010), (2115, 922.5)), (3350, (215, 900), (1780, 905))]


@pytest.mark.parametrize("length,door,window", MODULE_WALLS)
def test_header_bond_reveals_on_the_module_meet_the_en_lap(length, door, window):
    """Piers of 665 mm (6 headers) and 215 mm (2): each course beside the openings is whole
    headers, or a closer, headers and a closer, and every perpend there laps the course below
    by half a header (56 mm >= EN 1996-1-1's 40 mm), with no cut."""
    plan, layout = lay(_plan(length, door, window))
    laps = _reveal_laps(layout, plan)
    assert laps.min() >= EN_LAP - 1e-6, f"lap {laps.min() * 1e3:.1f} mm at a reveal"
    check_no_overlap(plan, layout)
    check_supported(plan, layout, warned=True)
    check_cuts(plan, layout)
    check_en_laps_warned(plan, layout)


@st.composite
def header_walls(draw):
    # n headers with joints of 9 to 10 mm (over 10 mm a closer, (w - j) / 2, is under the
    # nominal one the cut check asks for: a limit of the wall-end fill, not of the reveals)
    n = draw(st.integers(22, 48))
    length = round(n * 102.5 + (n - 1) * draw(st.floats(9.0, 10.0)), 1)
    height = draw(st.floats(1300, 2400)).__round__(1)
    pos, ops = draw(st.floats(250, 700)).__round__(1), []
    for i in range(draw(st.integers(1, 2))):
        width = draw(st.floats(500, 1200)).__round__(1)
        if pos + width > length - 250:
            break
        door = draw(st.booleans())
        sill = 0.0 if door else draw(st.floats(150, 600)).__round__(1)
        head = draw(st.floats(sill + 400, height - 300)).__round__(1)
        ops.append({"id": f"O{i}", "kind": "door" if door else "window", "offset": pos, "width": width,
                    "sill": sill, "head": head})
        pos += width + draw(st.floats(350, 1200)).__round__(1)
    return {"units": "mm", "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 215,
                                        "bond": "header"},
            "walls": [{"id": "W", "start": [0, 0], "end": [length, 0], "height": height, "openings": ops}]}


# ~5 s an example on the CI machine: 4 in the suite, the 20 in benchmarks/bench_properties.py
@settings(max_examples=examples(suite=4, full=20), deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(header_walls())
def test_header_bond_walls_with_openings_obey_the_rules(doc):
    """No overlaps, nothing in an opening, supports, no piece under the minimum cut, and every
    lap under EN 1996-1-1 8.1.4 warned with its figure."""
    plan, layout = lay(doc)
    check_trade(plan, layout)
