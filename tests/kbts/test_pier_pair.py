"""Header-bond piers between two stop ends laid as a pair of courses (kbts.stop_ends.pier_pair)."""
import numpy as np
from hypothesis import given, settings, strategies as st

from kbts.stop_ends import pier_pair

W, J, LAP, PMIN = 0.1025, 0.010, 0.040, 0.046


def _check(length, pair):
    a, b = pair
    z = np.sort(np.concatenate((a, b)))
    assert np.min(np.abs(a[:, None] - b[None, :])) >= LAP - 1e-9  # every joint laps the other course
    assert abs(z[0] - W / 2) < 1e-9 and abs(z[-1] - (length - W / 2)) < 1e-9  # a closer at each end
    for g in (a, b):
        e = np.concatenate(([0.0], g + J / 2)), np.concatenate((g - J / 2, [length]))
        pieces = e[1] - e[0]
        assert np.all(pieces <= W + 1e-9) and np.all(pieces >= PMIN - 1e-9)


def test_golden_600_mm_pier():
    """Hand-checked: 600 mm = 102.5 + 9 gaps; 9 x 56.25 = 506.25, shortfall 8.75 mm taken from
    the middle gap (47.5 mm): course A closer, 2 headers, a 93.75 mm cut, header, closer;
    course B header, header, 93.75 mm cut, 2 headers (lap 47.5 mm at the cuts, 56.25 elsewhere)."""
    a, b = pier_pair(0.600, W, J, LAP, PMIN)
    assert np.allclose(a * 1e3, [51.25, 163.75, 276.25, 380.0, 492.5])
    assert np.allclose(b * 1e3, [107.5, 220.0, 323.75, 436.25, 548.75])
    _check(0.600, (a, b))


def test_least_pier_width():
    """Every pier of at least w + 2h + 3 lap = 335 mm has a pair; 330 mm (between the N = 4 and
    N = 5 bands) has none and is warned by the layout as before."""
    assert pier_pair(0.335, W, J, LAP, PMIN) is not None
    assert pier_pair(0.330, W, J, LAP, PMIN) is None
    assert pier_pair(0.250, W, J, LAP, PMIN) is None


@settings(max_examples=200, deadline=None)
@given(st.floats(0.335, 1.5))
def test_every_pier_from_the_least_width_laps(length):
    pair = pier_pair(length, W, J, LAP, PMIN)
    assert pair is not None
    _check(length, pair)
