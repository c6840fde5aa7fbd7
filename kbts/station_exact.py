"""The fewest stops that lay a set of bricks in the build order, exactly, by a depth-first search
over stop sequences (issue 17 §1: the room's bound at its plan). Counts, no units.

**The relaxation.** Bricks S, candidates C (a candidate lays a brick it reaches, ``rt``), and
precedence pairs (s before i: the support closure, :mod:`kbts.station_order`); a sequence of
stops lays brick i at the first stop that reaches it once all its predecessors stand (within a
stop in build order). Every plan the planner makes, restricted to S, is such a sequence (the
access the planner checks only takes pairs away, and those are dropped beforehand where they are
provably impossible, :func:`kbts.station_bounds.access_restricted`), so the fewest stops of the
relaxation is a lower bound on the stops of every plan.

**Exact for a fixed sequence.** Laying every brick as early as it can go never hurts: the set of
bricks standing after a prefix only grows with what the prefix laid (the rule "reached and
every predecessor standing" is monotone), so the earliest fit decides whether a sequence lays
everything. The search tries sequences of at most K stops, depth first, each stop by the
earliest fit (one pass over the bricks in topological levels), and prunes:

- a stop that lays nothing (it can be left out);
- *independent swaps*: stop c after stop a with c < a (column index) when c lays the same
  bricks without a's: then (c, a) lays at least what (a, c) lays, and repeating such swaps
  (each removes one inversion) turns any sequence into one the search keeps;
- a *packing*: bricks whose candidate sets are pairwise disjoint need a stop each, so more of
  them among the bricks not yet laid than stops left means no completion;
- a state (bricks standing, the last stop and what it laid: all the pruning below a node
  depends on) met before with as many stops left or more.

All four keep every sequence that could succeed or one at least as good, so "no sequence of K
stops" is a proof. The search runs K = ``k_from``, ``k_from`` + 1, ... and stops at the first K
with a sequence, or when the node budget (``node_limit``, deterministic: no clock) is spent;
the bound is the first K not proven impossible; children are tried most bricks first, so a
sequence, where there is one, comes early. Measured: the room's lift 2 (700 bricks, 39 columns
after access), from its cover 4: 4 and 5 stops impossible and a 6-stop sequence in 20,233 nodes
(~1.5 s CPU), so its lift bound is 3 + 6 - 1 = 8, the room's plan; its lift 1 (1,220 bricks, 181
columns) a 3-stop sequence in 4 nodes. Each node lays every candidate's stop at once (one pass
over the levels for all columns).
"""
from __future__ import annotations

import numpy as np
from scipy.sparse import csr_matrix

EXACT_NODES = 60_000  # search nodes per set of bricks, over all K tried (room, lift 2: 20,233)


class _Sequences:
    """The earliest fit of a stop on the bricks standing, over ``rt`` ((S, C) bool CSR: column c
    lays row i) and the precedence (``before``, ``after``: local row pairs)."""

    def __init__(self, rt: csr_matrix, before: np.ndarray, after: np.ndarray):
        s_n, self.c_n = rt.shape
        self.s_n = s_n
        self.lays = rt.T.toarray() > 0  # (C, S)
        lev = np.zeros(s_n, np.int64)
        for _ in range(s_n + 1):  # longest path from a brick with no predecessor in S
            nxt = lev.copy()
            np.maximum.at(nxt, after, lev[before] + 1)
            if np.array_equal(nxt, lev):
                break
            lev = nxt
        else:
            raise ValueError("the precedence pairs have a cycle")
        self.levels = [np.flatnonzero(lev == k) for k in range(int(lev.max()) + 1 if s_n else 0)]
        pos = np.zeros(s_n, np.int64)
        for idx in self.levels:
            pos[idx] = np.arange(len(idx))
        # per level: (the predecessors of its rows, pairs x rows 0/1): a row is blocked while one stands not
        self.pred = []
        for k, idx in enumerate(self.levels):
            sel = np.flatnonzero(lev[after] == k)
            ind = np.zeros((len(sel), len(idx)), np.float32)
            ind[np.arange(len(sel)), pos[after[sel]]] = 1.0
            self.pred.append((before[sel], ind))
        # each row's candidates as a bit mask (Python int), for the packing bound
        mask = [0] * s_n
        for c in range(self.c_n):
            bit = 1 << c
            for i in np.flatnonzero(self.lays[c]):
                mask[int(i)] |= bit
        self.mask = np.array(mask, dtype=np.uint64 if self.c_n <= 64 else object)
        # the distinct masks in the packing's order (fewest candidates first, then the mask) once,
        # each row's place among them: a packing is then a walk over the unlaid rows' places
        order = sorted(set(mask), key=lambda m: (bin(m).count("1"), m))
        self.pack_masks = order
        place = {m: k for k, m in enumerate(order)}
        self.pack_rank = np.array([place[m] for m in mask], np.int64)

    def lay_all(self, laid: np.ndarray) -> np.ndarray:
        """(C, S) bool: the bricks standing after each candidate's stop lays all it can on
        ``laid`` ((S,) bool), in one pass over the levels for all candidates at once."""
        out = np.repeat(laid[None, :], self.c_n, axis=0)
        for idx, (pre, ind) in zip(self.levels, self.pred):
            m = self.lays[:, idx] & ~out[:, idx]
            if not m.any():
                continue
            if len(pre):
                m &= ((~out[:, pre]).astype(np.float32) @ ind) < 0.5
            out[:, idx] |= m
        return out

    def packing(self, unlaid: np.ndarray, above: int | None = None) -> int:
        """Bricks among ``unlaid`` (indices) with pairwise disjoint candidate sets, found greedily
        (fewest candidates first): a lower bound on the stops that lay them all. With ``above``
        the count stops as soon as it exceeds ``above`` (all the search asks: more than the
        stops left?)."""
        masks = self.pack_masks
        used, k = 0, 0
        present = np.zeros(len(masks), bool)  # the unlaid rows' places, ascending (np.unique's, without its sort)
        present[self.pack_rank[unlaid]] = True
        for r in np.flatnonzero(present).tolist():
            m = masks[r]
            if m & used == 0:
                used |= m
                k += 1
                if above is not None and k > above:
                    break
        return k


def fewest_stops(rt: csr_matrix, before: np.ndarray, after: np.ndarray, k_max: int, k_from: int = 1,
                 node_limit: int = EXACT_NODES) -> tuple[int, list[int] | None, int]:
    """The fewest stops of the relaxation (module docstring) on ``rt`` ((S, C) bool: column c lays
    row i) with the precedence pairs (``before`` laid before ``after``, local rows), trying
    K = ``k_from``..``k_max``. Returns (lower bound, the column per stop of a sequence with that
    many stops or None, nodes used): the bound is the first K the search did not prove
    impossible (K with a sequence, the budget spent, or ``k_max`` + 1 when every K up to it is
    impossible). A row no column lays makes every K impossible."""
    sq = _Sequences(rt, np.asarray(before, np.int64), np.asarray(after, np.int64))
    if sq.s_n == 0:
        return 0, [], 0
    if not sq.lays.any(axis=0).all():
        return int(k_max) + 1, None, 0
    nodes = 0
    k = max(int(k_from), 1)
    while k <= k_max:
        seen: dict = {}
        spent = False

        def dfs(laid, left, last, last_add, before_adds):
            nonlocal nodes, spent
            nodes += 1
            if nodes > node_limit:
                spent = True
                return None
            if laid.all():
                return []
            if left == 0:
                return None
            key = (laid.tobytes(), last, None if last_add is None else last_add.tobytes())
            if seen.get(key, -1) >= left:  # (before the packing: a dict look-up; either prunes the same node)
                return None
            if sq.packing(np.flatnonzero(~laid), above=left) > left:
                return None
            seen[key] = left
            news = sq.lay_all(laid)
            adds = news & ~laid[None, :]
            useful = adds.any(axis=1)
            if last is not None:
                useful[last] = False
                # what each stop lays without the last one: on the parent's bricks (laid without
                # last_add), the parent's adds (``before_adds``, not laid again)
                alone = before_adds
                # independent of the last stop (lays the same without it): tried as (c, last)
                same = (alone == adds).all(axis=1)
                useful[:last] &= ~same[:last]
            gain = adds.sum(axis=1)
            for c in np.flatnonzero(useful)[np.argsort(-gain[useful], kind="stable")]:  # the most bricks first
                c = int(c)
                got = dfs(news[c], left - 1, c, adds[c], adds)
                if got is not None:
                    return [c] + got
                if spent:
                    return None
            return None

        seq = dfs(np.zeros(sq.s_n, bool), k, None, None, None)
        if seq is not None or spent:
            return k, seq, nodes
        k += 1
    return int(k_max) + 1, None, nodes
