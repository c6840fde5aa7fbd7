"""The fewest stops of the build order's relaxation decided by OR-Tools CP-SAT (issue 17 §1, session 20;
``benchmarks/bench_site_search.py`` section 13). A benchmark-side proof tool, not a planner module: OR-Tools
is not a dependency of the project (``pip install ortools`` works from the registry, 9.15, but its
``cp_model`` imports pandas, and it brings protobuf, absl-py and immutabledict: none of them in
``requirements/*.lock``), so this module imports it lazily and the callers skip where it is missing.
Counts, no units.

**The model.** The relaxation of :mod:`kbts.station_exact` on bricks S (rows of ``rt``), columns C (a
column lays a row it reaches) and precedence pairs (``before`` laid before ``after``; ``pred(i)``: the
rows paired before i), with K slots: ``x[c, k]`` (slot k is a stop at column c; exactly one column per
slot), ``r[i, k]`` (slot k's column reaches i: r = OR over the columns c reaching i of x[c, k]) and
``y[i, k]`` (brick i stands after slot k; y[i, K - 1] is true: every brick is laid). The rows:

- y[i, k - 1] -> y[i, k] (a brick laid stays laid);
- y[after, k] -> y[before, k] for every pair (a brick only once what it rests on stands, at the same
  stop or before);
- *laid where reached*: y[i, k] and not y[i, k - 1] -> r[i, k];
- *earliest fit*: r[i, k] and y[p, k] for every p of pred(i) -> y[i, k] (a stop lays every brick it
  reaches whose supports stand, within the stop in build order);
- *no idle stop*: every slot k lays some brick (y[i, k] and not y[i, k - 1] for some i).

*What "infeasible" proves.* Let a sequence of the relaxation lay S (every plan the planner makes,
restricted to S, is one: :mod:`kbts.station_exact`), and take one with the fewest stops, K*. Its
earliest fit (each stop laying all it can, repeated within the stop) is a solution with K* slots:
the first four rows are the earliest fit's definition, and every stop of a shortest sequence lays a
brick (a stop that lays none leaves the same bricks standing for the stops after it: without it the
sequence still lays S, with one stop fewer). So the model is feasible with K = K* slots: infeasible
with K slots proves K* != K, and with every K from a proven bound ``k_from`` (no sequence of fewer
stops, e.g. the exact search's first K not proven impossible) up to K infeasible, K* >= K + 1: every
plan needs that many stops on S (:func:`cp_sat_fewest`). A feasible solution is a sequence of K stops
that lays S (the rows are those of the relaxation): K* <= K. CP-SAT's "infeasible" is a complete
search's (a budget spent gives "unknown", never a wrong verdict); the budget is CP-SAT's
deterministic time, not the clock.
"""
from __future__ import annotations

import numpy as np
from scipy.sparse import csr_matrix

CP_WORK = 60.0  # CP-SAT's deterministic time per K (work units, ~1 s each alone on a core; past it "unknown")
CP_SECONDS = 600.0  # [s] the clock's safety cap per K (the budget is the deterministic work above)


def cp_sat_available() -> bool:
    """Whether OR-Tools CP-SAT imports (it is not a dependency of the project)."""
    try:
        from ortools.sat.python import cp_model  # noqa: F401
    except ImportError:
        return False
    return True


def cp_sat_stops(rt: csr_matrix, before: np.ndarray, after: np.ndarray, k: int,
                 work: float = CP_WORK, seed: int = 0,
                 seconds: float = CP_SECONDS) -> tuple[str, list[int] | None, dict]:
    """Whether a sequence of exactly ``k`` stops, each laying a brick by the earliest fit, lays every row
    of ``rt`` ((S, C) bool CSR: column c lays row i) in the order of the pairs (``before`` laid before
    ``after``, local rows), by CP-SAT on the model of the module docstring (one worker, ``seed``;
    ``work``: deterministic time units, the same answer on every machine unless the clock's ``seconds``
    cap bites first). Returns
    (``"feasible"``, ``"infeasible"`` or ``"unknown"``; the column per slot when feasible; figures:
    ``branches``, ``conflicts``, ``wall_s``, ``work``)."""
    from ortools.sat.python import cp_model

    a = csr_matrix(rt, dtype=bool)
    s_n, c_n = a.shape
    k = int(k)
    if s_n == 0:  # (no brick: only the empty sequence, every stop of another would be idle)
        return ("feasible" if k == 0 else "infeasible"), ([] if k == 0 else None), \
            {"branches": 0, "conflicts": 0, "wall_s": 0.0, "work": 0.0}
    if k < 1 or c_n == 0 or (np.diff(a.indptr) == 0).any():
        return "infeasible", None, {"branches": 0, "conflicts": 0, "wall_s": 0.0, "work": 0.0}
    m = cp_model.CpModel()
    x = [[m.new_bool_var(f"x{c}_{t}") for t in range(k)] for c in range(c_n)]
    for t in range(k):
        m.add_exactly_one([x[c][t] for c in range(c_n)])
    done = m.new_constant(1)
    y = [[m.new_bool_var(f"y{i}_{t}") for t in range(k - 1)] + [done] for i in range(s_n)]
    before = np.asarray(before, np.int64).tolist()
    after = np.asarray(after, np.int64).tolist()
    pred: list[list[int]] = [[] for _ in range(s_n)]
    for p, q in zip(before, after):
        pred[q].append(p)
    for i in range(s_n):
        reach = a.indices[a.indptr[i]:a.indptr[i + 1]].tolist()
        for t in range(k):
            r = m.new_bool_var(f"r{i}_{t}")
            m.add_bool_or([x[c][t] for c in reach] + [r.Not()])
            for c in reach:
                m.add_implication(x[c][t], r)
            laid = [r] + ([y[i][t].Not()] if t < k - 1 else []) + ([y[i][t - 1]] if t > 0 else [])
            m.add_bool_or(laid)  # laid where reached
            if t < k - 1:
                m.add_bool_or([r.Not(), y[i][t]] + [y[p][t].Not() for p in pred[i]])  # earliest fit
        for t in range(1, k - 1):
            m.add_implication(y[i][t - 1], y[i][t])
    for p, q in zip(before, after):
        for t in range(k - 1):
            m.add_implication(y[q][t], y[p][t])
    for t in range(k):  # no idle stop
        new = []
        for i in range(s_n):
            v = m.new_bool_var(f"n{i}_{t}")
            m.add_implication(v, y[i][t])
            if t > 0:
                m.add_implication(v, y[i][t - 1].Not())
            new.append(v)
        m.add_bool_or(new)
    solver = cp_model.CpSolver()
    solver.parameters.max_deterministic_time = float(work)
    solver.parameters.max_time_in_seconds = float(seconds)
    solver.parameters.num_workers = 1
    solver.parameters.random_seed = int(seed)
    status = solver.solve(m)
    fig = {"branches": int(solver.num_branches), "conflicts": int(solver.num_conflicts),
           "wall_s": float(solver.wall_time), "work": float(solver.deterministic_time)}
    if status in (cp_model.OPTIMAL, cp_model.FEASIBLE):
        seq = [next(c for c in range(c_n) if solver.value(x[c][t])) for t in range(k)]
        return "feasible", seq, fig
    if status == cp_model.INFEASIBLE:
        return "infeasible", None, fig
    return "unknown", None, fig


def cp_sat_fewest(rt: csr_matrix, before: np.ndarray, after: np.ndarray, k_from: int, k_max: int,
                  work: float = CP_WORK) -> tuple[int, bool, list[tuple[int, str, dict]]]:
    """(lower bound on the relaxation's fewest stops, whether it is the optimum, per K tried (K,
    verdict, figures)): K = ``k_from``, ``k_from`` + 1, ... up to ``k_max`` by :func:`cp_sat_stops`,
    stopping at the first K not proven infeasible (``k_from`` must itself be a proven bound, e.g. the
    exact search's, or 1: the module docstring's proof needs every K below the one tried ruled out).
    The bound is that K (``k_max`` + 1 when all are infeasible); optimal when K was feasible."""
    tried = []
    for k in range(max(int(k_from), 1), int(k_max) + 1):
        verdict, _, fig = cp_sat_stops(rt, before, after, k, work)
        tried.append((k, verdict, fig))
        if verdict != "infeasible":
            return k, verdict == "feasible", tried
    return int(k_max) + 1, False, tried
