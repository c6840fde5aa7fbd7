"""The build order's lower bound on the stops as a packing of slices (issue 17 §1): any sets of
bricks S_1..S_m (*slices*), each with a lower bound L_j on the stops that lay bricks of it and
C_j the candidates that can lay one of its bricks, and weights w_j >= 0 with, for every
candidate c, sum over the slices c can lay a brick of (c in C_j) of w_j <= 1. Then every plan
has K >= sum_j w_j L_j stops. Counts, no units.

**Proof.** Let a plan have stops 1..K at candidates c_1..c_K and T_j the stops that lay a brick
of S_j. Every stop of T_j stands at a candidate of C_j, and |T_j| >= L_j. So
K = sum_k 1 >= sum_k sum_{j: c_k in C_j} w_j >= sum_j w_j |T_j| >= sum_j w_j L_j (the first step
is the weights' constraint at c_k; the second counts only the stops of T_j among those whose
candidate is in C_j). K is whole, so K >= ceil(sum_j w_j L_j). The best weights are a linear
program (``scipy.optimize.linprog``, HiGHS); any feasible weights give a bound, so the LP's
answer is made feasible again in floating point (scaled down where a row exceeds 1) before it
is counted. Special cases: slices no candidate reaches two of, weight 1 each (the sum of
:func:`kbts.station_slices.slice_bound`); single bricks with L = 1 (the LP dual of the set
cover). Mixing them is what the LP adds: three walls each sharing candidates with the other two
(a triangle) give (L_1 + L_2 + L_3) / 2 where no two can be summed.

The L_j are where the build order comes in: the fewest stops that lay S_j in the build order
(:func:`kbts.station_exact.fewest_stops`, its first K not proven impossible), the precedence
between S_j's bricks being their support closure's (through bricks outside S_j), so every
plan restricted to S_j is a sequence of that relaxation (module docstring there).

**Its integer program, measured** (session 19, ``benchmarks/bench_site.py --only timeindexed``):
the LP is the dual of min sum_c m_c over whole stop counts per candidate with sum over C_j of
m_c >= L_j (valid by the same proof); on the house (55 slices, 346 caps, 3,524 candidate
patterns) it is 13, the LP's 12.14 rounded up, and the 9 slices the LP weighs all have their
L_j proved (the exact search found a sequence of that many stops): with these slices no
stronger search and no integrality raises the bound; only other slices (several walls at once,
whose exact values the search cannot prove) could.

**Joint walls, decided by CP-SAT** (session 20, ``benchmarks/bench_site_search.py`` section 13; the
model and its proof in ``benchmarks/station_cpsat.py``, OR-Tools, not a project dependency): walls
sampled together, decided far past the exact search (reach and order, the house's cone scope):
S and SPINE every 4th course and brick need 9 stops (8 infeasible; the search: 8+ in 300,000 nodes),
N and SPINE 9, S, SPINE and N 12+ (11 infeasible; their own 5 + 4 + 5 = 14), all ten walls every
6th 12+ (11 infeasible): parallel walls share almost none of their stops. But such a slice's
candidates are most of the site's (S and SPINE 6,453 of 9,072; the three 8,954; all ten 9,072), so
the LP gives them no weight (12.14 with them as without): above 13 one slice would have to be
proven at 14 itself, and CP-SAT stays undecided at 12 on the three walls (120 work units) and on
all ten (11 infeasible in 162 units, 12 unknown in 500, ~280 s CPU). The bound stays 13.
"""
from __future__ import annotations

import math

import numpy as np
from scipy.sparse import csc_matrix

PACK_EPS = 1e-6  # the LP's value is rounded up past this (K >= ceil(value - PACK_EPS)): floating point


def packing_bound(cands: list[np.ndarray], values, n_cands: int) -> tuple[int, np.ndarray, float]:
    """(lower bound on the stops, the weights per slice, their weighted sum) over slices with
    candidate sets ``cands`` (each an int array of candidate indices < ``n_cands``) and lower
    bounds ``values`` (module docstring). A slice with no candidate gets weight 0 (the plan
    fails on its bricks, not the bound)."""
    from scipy.optimize import linprog

    v = np.asarray(values, np.float64)
    m = len(cands)
    if m == 0:
        return 0, np.zeros(0), 0.0
    cols = [np.unique(np.asarray(c, np.int64)) for c in cands]
    ok = np.array([len(c) > 0 for c in cols]) & (v > 0)
    idx = np.concatenate([c for c in cols]) if m else np.zeros(0, np.int64)
    ptr = np.concatenate([[0], np.cumsum([len(c) for c in cols])])
    a = csc_matrix((np.ones(len(idx)), idx, ptr), shape=(int(n_cands), m)).tocsr()
    used = np.flatnonzero(a.getnnz(axis=1) > 0)
    a = a[used]
    w = np.zeros(m)
    sel = np.flatnonzero(ok)
    if len(sel):
        res = linprog(-v[sel], A_ub=a[:, sel], b_ub=np.ones(a.shape[0]), bounds=(0.0, 1.0), method="highs")
        if res.status == 0 and res.x is not None:
            w[sel] = np.clip(res.x, 0.0, 1.0)
    load = a @ w
    top = float(load.max()) if len(load) else 0.0
    if top > 1.0:  # (feasible again: any feasible weights give a bound)
        w = w / top
    value = float(v @ w)
    return max(int(math.ceil(value - PACK_EPS)), 0), w, value
