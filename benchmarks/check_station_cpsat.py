"""The CP-SAT decision of the build order's relaxation (issue 17 §1, ``benchmarks/station_cpsat.py``, the
proof tool of ``benchmarks/bench_site_search.py`` section 13) against every sequence tried
(:func:`tests.kbts.test_station_exact._brute`) and the exact search. Skipped where OR-Tools is not
installed (it is not a dependency of the project). Kept beside the benchmark, not in tests/, so that
the suite holds no test that always skips: run it where OR-Tools is installed, e.g.
``PYTHONPATH=$PWD:/tmp/ortools_site .venv/bin/python -m pytest -p no:cacheprovider benchmarks/check_station_cpsat.py``."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.sparse import csr_matrix

pytest.importorskip("ortools.sat.python.cp_model")

from benchmarks.station_cpsat import cp_sat_fewest, cp_sat_stops  # noqa: E402
from kbts.station_exact import fewest_stops  # noqa: E402
from tests.kbts.test_station_exact import _brute, _earliest, _instance  # noqa: E402


def test_cp_sat_proves_no_fewer_stops_than_every_sequence_tried_needs():
    """On 60 random instances (up to 9 bricks, 4 candidates): one stop fewer than the fewest of any
    sequence is infeasible, and as many is feasible with a sequence whose earliest fit lays every
    brick (the model is a relaxation of the plans, and its solutions are sequences)."""
    rng = np.random.default_rng(11)
    ordered = 0
    for _ in range(60):
        s_n, c_n = int(rng.integers(2, 10)), int(rng.integers(2, 5))
        lays, pred, before, after = _instance(rng, s_n, c_n)
        want = _brute(lays, pred, 5)
        rt = csr_matrix(lays.T)
        if want > 1:
            verdict, _, _ = cp_sat_stops(rt, before, after, want - 1, work=30.0)
            assert verdict == "infeasible"
        if want <= 5:
            verdict, seq, _ = cp_sat_stops(rt, before, after, want, work=30.0)
            assert verdict == "feasible" and len(seq) == want and _earliest(lays, pred, seq).all()
        ordered += want > 2
    assert ordered >= 5  # (instances where the order, not the cover, sets the stops)


def test_cp_sat_agrees_with_the_exact_search_on_a_racked_wall():
    """A wall of 4 courses x 8 bricks in running bond (each brick on the two under it), candidates
    reaching 3-brick windows of each course pair: the exact search's fewest stops and CP-SAT's agree."""
    courses, per = 4, 8
    idx = lambda c, j: c * per + j  # noqa: E731
    before, after = [], []
    for c in range(1, courses):
        for j in range(per):
            for d in (0, 1 if c % 2 else -1):
                if 0 <= j + d < per:
                    before.append(idx(c - 1, j + d))
                    after.append(idx(c, j))
    cols = []
    for lo in range(0, courses, 2):
        for j0 in range(0, per - 2):
            col = np.zeros(courses * per, bool)
            for c in range(lo, min(lo + 2, courses)):
                col[[idx(c, j) for j in range(j0, j0 + 3)]] = True
            cols.append(col)
    rt = csr_matrix(np.array(cols).T)
    before, after = np.array(before), np.array(after)
    got, seq, _ = fewest_stops(rt, before, after, k_max=20)
    assert seq is not None
    bound, optimal, _ = cp_sat_fewest(rt, before, after, 1, 20, work=30.0)
    assert optimal and bound == got
