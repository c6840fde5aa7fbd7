"""A lintel near a wall end is placed within the masonry it bears on (issue 15; the header-bond
property strategy of test_header_reveals drew a wall that was refused)."""
from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_layout_invariants import (check_cuts, check_en_laps_warned, check_no_intrusion,  # noqa: E402
                                    check_no_overlap, check_supported, lay)


def test_lintel_250_mm_from_the_wall_end_bears_within_the_wall():
    """2444 x 1300 mm header bond, a 500 mm window 250 mm from the wall end: the catalogue's
    600 mm lintel bears only 50 mm (under its 100 mm), so the 900 mm one spans it, 400 mm to
    share between its bearings. Placed against the grid alone it took 255 mm on the end's side,
    5 mm past the wall end, and the plan was refused ("lintel 'uk-pc-215x65-900' ... needs 145
    mm of bearing on each side", walls[0].openings[0].offset); a bricklayer sets it off-centre
    within the 250 mm pier: bearings of at least 100 mm, both within the wall."""
    doc = {"units": "mm", "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 215, "bond": "header"},
           "walls": [{"id": "W", "start": [0, 0], "end": [2444, 0], "height": 1300, "openings": [
               {"id": "O0", "kind": "window", "offset": 250, "width": 500, "sill": 300, "head": 900}]}]}
    plan, layout = lay(doc)
    (lt,) = layout.lintels
    assert lt.s1 - lt.s0 > 0.9 - 1e-6
    assert 0.0 - 1e-6 <= lt.s0 <= 0.250 - 0.100 + 1e-6 and lt.s1 >= 0.750 + 0.100 - 1e-6
    check_no_overlap(plan, layout)
    check_no_intrusion(plan, layout)
    check_supported(plan, layout, warned=True)
    check_cuts(plan, layout)
    check_en_laps_warned(plan, layout)
