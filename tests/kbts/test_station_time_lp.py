"""The time-indexed model's LP relaxation (issue 17 §1, :mod:`kbts.station_order`, session 19):
whatever the build order, its optimum is the fractional set cover's, so no LP of a time-indexed
model (bricks or groups of them) bounds the stops above the set cover; only the integrality of
the slots' candidates counts the order. Checked on small constructed plans whose exact optimum
is enumerated (every sequence tried: :func:`tests.kbts.test_station_exact._brute`)."""
from __future__ import annotations

import math

import numpy as np
from scipy.optimize import linprog
from scipy.sparse import csr_matrix

from kbts.station_order import solve_order_model
from tests.kbts.test_station_exact import _brute, _instance

TOL_LP = 1e-6  # LP optima compared to this (counts of stops, no units)


def _cover_lp(lays: np.ndarray) -> float:
    """The fractional set cover's optimum: min sum u, lays.T u >= 1, 0 <= u <= 1."""
    res = linprog(np.ones(lays.shape[0]), A_ub=-lays.T.astype(float), b_ub=-np.ones(lays.shape[1]),
                  bounds=(0.0, 1.0), method="highs")
    assert res.status == 0
    return float(res.fun)


def test_the_time_indexed_lp_is_the_fractional_cover_where_the_order_needs_a_third_stop():
    """Bricks 0 (only A reaches it) and 1 (only B), brick 2 on both (A only), brick 3 on 2 (B
    only): the order needs B, A, B (3 stops, the MILP proves it), the set cover 2; the LP of the
    same model says 2, the set cover's value, at any number of slots from 2 on."""
    lays = np.array([[1, 0, 1, 0], [0, 1, 0, 1]], bool)
    before, after = np.array([0, 1, 2]), np.array([2, 2, 3])
    rt = csr_matrix(lays.T)
    lb, seq, status = solve_order_model(rt, before, after, slots=4)
    assert (lb, status) == (3, "optimal") and seq == [1, 0, 1]
    for slots in (2, 3, 6):
        lp, _, status = solve_order_model(rt, before, after, slots=slots, relax=True)
        assert status == "LP optimal"
        assert abs(lp - 2.0) < TOL_LP


def test_the_time_indexed_lp_equals_the_fractional_cover_on_random_orders():
    """Random bricks on random DAGs, reached by random candidates: the LP optimum is the
    fractional cover's (to the LP's tolerance) at every number of slots >= that value, while the
    MILP counts the order (the exact optimum, enumerated); on some instances the order needs
    more stops than any LP of the model can show."""
    rng = np.random.default_rng(19)
    ordered_above = 0
    for _ in range(25):
        s_n, c_n = int(rng.integers(4, 9)), int(rng.integers(2, 5))
        lays, pred, before, after = _instance(rng, s_n, c_n)
        rt = csr_matrix(lays.T)
        cover = _cover_lp(lays)
        want = _brute(lays, pred, 5)
        for slots in sorted({int(math.ceil(cover - TOL_LP)), s_n}):
            lp, _, status = solve_order_model(rt, before, after, slots=slots, relax=True)
            assert status == "LP optimal"
            assert abs(lp - cover) < 1e-5, (lp, cover, slots)
        if want <= 5:
            lb, _, status = solve_order_model(rt, before, after, slots=want + 1)
            assert status == "optimal" and lb == want
        ordered_above += want > math.ceil(cover - TOL_LP)
    assert ordered_above >= 3  # (the instances need the order: the LP's equality is not vacuous)
