"""The stop elimination of the station search (:mod:`kbts.station_search`, issue 17 §1): for a
fixed sequence of stops, drop stops (or replace two or three by fewer new ones) while every item
can still be laid from the others, decided exactly per try by the latest fit
(:mod:`kbts.station_levels`) and the access and localisation checks of the stops whose walls
grew (the search's module docstring, **Stop elimination**, says why that is exact; **Cost**,
what it costs). Frames: site frame [m, rad]; counts, no units."""
from __future__ import annotations

import itertools
import logging
import time

import numpy as np

from kbts.site_world import connected_to
from kbts.station_levels import EditedRows, _Levels
from kbts.stations import _csc_of
from motion.progress import check_cancel

log = logging.getLogger(__name__)

PAIR_SPAN = 1  # stops k, k + 1..k + PAIR_SPAN are tried as a pair replaced by one candidate (room, house: spans 2-3 found nothing more, at 2-3x the tries)
MERGE_CANDIDATES = 3  # candidates tried for a pair (reaching the most of both stops' bricks)
PAIR_SHIFT = 0  # the merged stop also tried up to this many stops before / after the pair's positions (house, span 2, shift 3: 1331 tries, none passes)
WINDOW = 3  # consecutive stops replaced by one fewer new ones (two candidates, in either order)
WINDOW_CANDIDATES = 10  # candidates reaching the most of the window's bricks
WINDOW_PAIRS = 12  # ordered pairs of them tried per window (those covering what only the window reaches)
FAR_PAIRS = 60  # two stops anywhere replaced by one new candidate: tries per sweep (far_pairs)
FAR_SHIFT = 0  # the new stop also tried up to this many stops earlier
FAR_FAIL_MAX = 400  # a single drop failing on more bricks than this is no partner
COUNT_MEMO = 1500  # reach counts of brick sets kept by eliminate_stops' memo ((M,) float32 each: 36 kB on the house)
COUNT_MEMO_FLOATS = 16_000_000  # and at most this many counts in all (64 MB: a long wall's M is larger)


def _reach_count(reach, bricks: np.ndarray) -> np.ndarray:
    """(M,) float32: how many of ``bricks`` (indices, with repeats) each candidate reaches, the
    value of ``reach @ indicator`` (float32, exact counts) from the reach's column form: the work
    of the bricks' columns, not of all 8 M entries of a house's reach (a matvec ~30 ms)."""
    csc = _csc_of(reach)
    bricks = np.asarray(bricks, np.int64)
    starts, ends = csc.indptr[bricks], csc.indptr[bricks + 1]
    lens = ends - starts
    if lens.sum() == 0:
        return np.zeros(reach.shape[0], np.float32)
    offs = np.cumsum(lens) - lens
    at = np.arange(int(lens.sum())) - np.repeat(offs - starts, lens)
    w = np.asarray(csc.data[at], np.float64)
    return np.bincount(csc.indices[at], weights=w, minlength=reach.shape[0]).astype(np.float32)


REACH_ALL_SHRINK = 8  # bricks whose candidates _reaching_all intersects before it counts (rarest first)
REACH_ALL_SMALL = 16  # candidates left that _reaching_all checks row by row


def _reaching_all(reach, bricks: np.ndarray, count_of=None) -> np.ndarray:
    """(C,) ascending: the candidates whose reach holds every one of ``bricks`` (distinct brick
    indices), the value of ``np.flatnonzero(_reach_count(reach, bricks) >= len(bricks) - 0.5)``
    without counting over every column: the rarest brick's candidates, intersected with the next
    rarest ones' (``REACH_ALL_SHRINK`` at most) while more than ``REACH_ALL_SMALL`` are left, the
    few left checked on their rows; else the count (``count_of(bricks)``, memoised, when given)."""
    bricks = np.asarray(bricks, np.int64)
    m_n, n = reach.shape
    if len(bricks) == 0:
        return np.arange(m_n)
    csc = _csc_of(reach)
    lens = csc.indptr[bricks + 1] - csc.indptr[bricks]
    rare = bricks[np.argsort(lens, kind="stable")]
    b0 = rare[0]
    cand = np.unique(csc.indices[csc.indptr[b0]:csc.indptr[b0 + 1]])
    for b in rare[1:1 + REACH_ALL_SHRINK]:
        if len(cand) <= REACH_ALL_SMALL:
            break
        cand = cand[np.isin(cand, csc.indices[csc.indptr[b]:csc.indptr[b + 1]])]
    if len(cand) > REACH_ALL_SMALL:
        got = count_of(bricks) if count_of is not None else _reach_count(reach, bricks)
        return np.flatnonzero(got >= len(bricks) - 0.5)
    keep = []
    for c in cand.tolist():
        row = np.zeros(n, bool)
        row[reach.indices[reach.indptr[c]:reach.indptr[c + 1]]] = True
        if row[bricks].all():
            keep.append(c)
    return np.asarray(keep, np.int64)


def _row_hits(reach, cands: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """(len(cands),) float32: how many bricks of ``mask`` ((n,) bool) each candidate reaches, the
    value of ``reach[cands] @ mask.astype(np.float32)`` from the candidates' rows alone."""
    return np.array([np.count_nonzero(mask[reach.indices[reach.indptr[c]:reach.indptr[c + 1]]])
                     for c in np.asarray(cands, np.int64).tolist()], np.float32)


FIT_BATCH = (4, 64)  # moves fitted at once (EditedRows.fit_many): the first batch of a sweep, doubled up to the second
# (a sweep ends at its first move that passes: a batch fits at most its size - 1 moves that are never tried)
FIT_BATCH_ITEMS = 800_000  # and at most this many items x moves a batch (its arrays: ~8 bytes each, three of them)


def _fitted(moves, rows: EditedRows, batch: tuple[int, int] = FIT_BATCH):
    """(old_of, edit, seq, (fit, failed)) of each move of ``moves`` in their order, the fits
    done a batch at a time (:meth:`kbts.station_levels.EditedRows.fit_many`); ``batch`` (1, 1):
    one by one (:meth:`~kbts.station_levels.EditedRows.fit`). The moves are made ahead of
    their tries, which changes nothing: making them reads the sweep's base and fills caches."""
    size, most = batch
    most = max(1, min(most, FIT_BATCH_ITEMS // max(rows.lv.items, 1)))  # (a long wall's many items: smaller batches)
    size = min(size, most)
    while True:
        got = list(itertools.islice(moves, size))
        if not got:
            return
        fits = rows.fit_many([e for _, e, _ in got]) if size > 1 else [rows.fit(*got[0][1])]
        for (old_of, edit, seq), f in zip(got, fits):
            yield old_of, edit, seq, f
        size = min(2 * size, most)


FAIL_FIRST = True  # a move's stop checks: known answers, then new stops, then the latest first (module docstring)


def eliminate_stops(layout, reach, poses: np.ndarray, ref: np.ndarray, world_at, admissible, order: list[int],
                    sets: list[np.ndarray], lints: dict[int, list[int]], lower: int = 0, cancel=None,
                    max_tries: int = 10_000, t_end: float | None = None, info: dict | None = None,
                    memo: dict | None = None):
    """Drop stops of the sequence (``order``: candidate per stop, ``sets``: bricks per stop,
    ``lints``: stop -> lintel indices) while every item can still be laid from the others
    (module docstring). ``memo`` (a dict, or None): what the calls on the same site (same
    ``layout``, ``reach``, ``poses``, ``world_at`` and ``admissible``) can share, filled here:
    the dependency levels, each stop check (candidate, items laid) and each reach count of a
    failure set; all functions of their keys, so sharing it changes no result, only repeats
    no work (the house's search: 13 eliminations, the same checks again and again).
    Returns (order, sets, lintels dict, tries)."""
    memo = memo if memo is not None else {}
    if memo.get("levels_of") is not layout:
        memo.clear()
        memo["levels_of"], memo["levels"] = layout, _Levels(layout)
    lv = memo["levels"]
    n = lv.n
    order = [int(c) for c in order]
    cur = np.full(lv.items, -1, np.int64)
    for k, s_ in enumerate(sets):
        cur[np.asarray(s_, np.int64)] = k
        cur[n + np.asarray(lints.get(k, []), np.int64)] = k
    tries = 0
    checked: dict[tuple[int, bytes], bool] = memo.setdefault("checked", {})
    counts: dict[bytes, np.ndarray] = memo.setdefault("counts", {})

    def count_of(bricks: np.ndarray) -> np.ndarray:
        key = np.asarray(bricks, np.int64).tobytes()
        if key not in counts:
            if len(counts) >= min(COUNT_MEMO, max(1, COUNT_MEMO_FLOATS // max(reach.shape[0], 1))):
                del counts[next(iter(counts))]
            counts[key] = _reach_count(reach, bricks)
        return counts[key]

    def stop_counts(k: int) -> np.ndarray:
        """count_of the bricks stop k lays now (memoised by them: a stop the moves left alone
        keeps its counts from sweep to sweep); disjoint stops' counts add up exactly (float32
        of integers below 2**24), as counting their union would."""
        return count_of(np.flatnonzero(cur[:n] == k))

    def stop_key(c: int, laid: np.ndarray):
        return c, np.packbits(laid).tobytes()

    def stop_ok(c: int, laid: np.ndarray, key=None) -> bool:
        key = stop_key(c, laid) if key is None else key
        if key not in checked:
            world = world_at(laid)
            ok = not world.collides(*poses[c]) and bool(connected_to(world, ref, poses[c][None])[0])
            if ok and admissible is not None:
                ok = bool(admissible(world, laid, np.array([c]))[0])
            checked[key] = ok
        return checked[key]

    def moves(k_stops, allowed, sizes):
        """(the old stop of each new one, -1 for a new candidate; the new sequence's allowed
        rows as an edit of ``allowed``: (stops deleted, (position, row) inserted), for
        :class:`kbts.station_levels.EditedRows`; the new sequence) to try: each stop dropped (fewest bricks first), then pairs
        of nearby stops replaced by one candidate, then ``WINDOW`` consecutive stops by
        ``WINDOW`` - 1 new ones."""
        idx = list(range(k_stops))
        for k in sorted(range(k_stops), key=lambda k: (sizes[k], k)):
            yield idx[:k] + idx[k + 1:], ([k], []), [c for j, c in enumerate(order) if j != k]
        for span in range(1, PAIR_SPAN + 1):
            for k in range(k_stops - span):
                j = k + span
                both = (cur[:n] == k) | (cur[:n] == j)
                others = (per_brick - allowed[k, :n] - allowed[j, :n]) > 0  # (another stop reaches it)
                need = both & ~others  # only k or j reach these now: the new stop must
                if need.any():
                    cands = _reaching_all(reach, np.flatnonzero(need), count_of)
                else:
                    cands = np.argsort(-(stop_counts(k) + stop_counts(j)), kind="stable")[:MERGE_CANDIDATES]
                if len(cands) == 0:
                    continue
                cands = cands[np.argsort(-_row_hits(reach, cands, both), kind="stable")][:MERGE_CANDIDATES]
                seq = [c for i_, c in enumerate(order) if i_ not in (k, j)]
                old = [i_ for i_ in idx if i_ not in (k, j)]
                for c in cands:
                    row = np.ones(lv.items, bool)
                    row[:n] = reach_row_dense(int(c))
                    for pos in sorted({k, j - 1} | set(range(max(0, k - PAIR_SHIFT), min(len(seq), j - 1 + PAIR_SHIFT) + 1))):
                        yield old[:pos] + [-1] + old[pos:], ([k, j], [(pos, row)]), seq[:pos] + [int(c)] + seq[pos:]
        yield from far_pairs(k_stops, allowed)
        if WINDOW < 3:
            return
        for k in range(k_stops - WINDOW + 1):
            win = list(range(k, k + WINDOW))
            inwin = np.isin(cur[:n], win)
            rest = (per_brick - allowed[win, :n].sum(axis=0)) > 0
            need = inwin & ~rest  # only the window's stops reach these now
            got = count_of(np.flatnonzero(need)) if need.any() else sum(stop_counts(w) for w in win)
            top = np.argsort(-got, kind="stable")[:WINDOW_CANDIDATES]
            top = top[got[top] > 0.5]
            if len(top) < 2:
                continue
            rows_top = np.array([reach_row_dense(int(c)) for c in top])
            w_cov = rows_top[:, inwin].sum(axis=1)
            nd = rows_top[:, need]
            pairs = [(a, b) for a in range(len(top)) for b in range(len(top))
                     if a != b and (nd[a] | nd[b]).all()]
            pairs.sort(key=lambda p: (-(w_cov[p[0]] + w_cov[p[1]]), p))
            old = idx[:k] + [-1] * (WINDOW - 1) + idx[k + WINDOW:]
            for a, b in pairs[:WINDOW_PAIRS]:
                new_rows = np.ones((WINDOW - 1, lv.items), bool)
                new_rows[0, :n], new_rows[1, :n] = rows_top[a], rows_top[b]
                yield (old, (win, [(k, new_rows[0]), (k + 1, new_rows[1])]),
                       order[:k] + [int(top[a]), int(top[b])] + order[k + WINDOW:])

    def far_pairs(k_stops, allowed):
        """Two stops anywhere in the sequence dropped and one new candidate put where their
        bricks are needed: the failures of dropping each alone (the bricks the latest fit could
        not place, and the stop each was needed by) say what the new stop must reach and by
        when; only candidates reaching both failure sets are tried, just before the earliest
        stop that needs them (``FAR_PAIRS`` tries at most per sweep)."""
        if FAR_PAIRS <= 0 or k_stops < 3:
            return
        fails = []
        step = max(1, FIT_BATCH_ITEMS // max(lv.items, 1))
        singles = [([k], []) for k in range(k_stops)]
        for k, (out, failed) in enumerate(f for i in range(0, k_stops, step)
                                          for f in rows.fit_many(singles[i:i + step], go_on=True)):
            failed = failed[failed < n]
            if len(failed) == 0 or len(failed) > FAR_FAIL_MAX:
                fails.append(None)
                continue
            need_by = out[failed]  # index in the sequence without k
            need_by = np.where(need_by >= k, need_by + 1, need_by)  # the original stop
            fails.append((failed, int(need_by.min()), set(_reaching_all(reach, failed, count_of).tolist())))
        pairs = []
        for k in range(k_stops):
            for j in range(k + 1, k_stops):
                if fails[k] is None or fails[j] is None:
                    continue
                both = fails[k][2] & fails[j][2]
                if both:
                    pairs.append((len(fails[k][0]) + len(fails[j][0]), k, j, both))
        pairs.sort(key=lambda p: (p[0], p[1], p[2]))
        idx = list(range(k_stops))
        done = 0
        for _, k, j, both in pairs:
            by = min(fails[k][1], fails[j][1])  # the new stop goes before this original stop
            old = [i_ for i_ in idx if i_ not in (k, j)]
            seq = [c for i_, c in enumerate(order) if i_ not in (k, j)]
            pos = sum(1 for i_ in old if i_ < by)
            cands = sorted(both, key=lambda c: (-reach.indptr[c + 1] + reach.indptr[c], c))[:MERGE_CANDIDATES]
            for c in cands:
                row = np.ones(lv.items, bool)
                row[:n] = reach_row_dense(int(c))
                for p_ in range(pos, max(pos - FAR_SHIFT, 0) - 1, -1):
                    if done >= FAR_PAIRS:
                        return
                    done += 1
                    yield old[:p_] + [-1] + old[p_:], ([k, j], [(p_, row)]), seq[:p_] + [int(c)] + seq[p_:]

    def reach_row_dense(c: int) -> np.ndarray:
        r = np.zeros(n, bool)
        r[reach.indices[reach.indptr[c]:reach.indptr[c + 1]]] = True
        return r

    improved = True
    while improved and len(order) > max(lower, 1) and tries < max_tries:
        improved = False
        k_stops = len(order)
        allowed = np.ones((k_stops, lv.items), bool)
        allowed[:, :n] = reach[order].toarray() > 0
        sizes = np.bincount(cur[:n], minlength=k_stops)
        per_brick = allowed[:, :n].sum(axis=0, dtype=np.int64)  # stops reaching each brick
        rows = EditedRows(lv, allowed)  # the moves' rows as edits of these (no (K, items) copy a try)
        for old_of, (dels, ins), seq, (fit, failed) in _fitted(moves(k_stops, allowed, sizes), rows):
            if tries >= max_tries or (t_end is not None and time.monotonic() >= t_end):
                if info is not None and tries < max_tries:
                    info["time_capped"] = True
                break
            check_cancel(cancel, "station optimisation")
            tries += 1
            if len(failed):
                continue
            # a stop is checked again when it is new, or when the walls it leaves may be higher
            # than before: some item laid by it in the new fit was laid after its old stop
            old_arr = np.asarray(old_of, np.int64)
            last = np.full(len(seq), -1, np.int64)
            np.maximum.at(last, fit, cur)
            grew = (old_arr < 0) | (np.maximum.accumulate(last) > old_arr)
            ok = True
            grown = np.flatnonzero(grew).tolist()
            keys = {jj: stop_key(seq[jj], fit[:n] <= jj) for jj in grown}
            if FAIL_FIRST:  # (the move passes when all pass: the order only saves checks)
                grown.sort(key=lambda jj: (keys[jj] not in checked, old_arr[jj] >= 0, -jj))
            for jj in grown:
                if not stop_ok(seq[jj], fit[:n] <= jj, keys[jj]):
                    ok = False
                    break
            if not ok:
                continue
            log.debug("elimination: %s, %d stops left", old_of, len(seq))
            order = seq
            cur = fit
            # consecutive stops at the same candidate are one stop
            merged = [0]
            for j in range(1, len(order)):
                merged.append(merged[-1] + (order[j] != order[j - 1]))
            merged = np.asarray(merged)
            cur = merged[cur]
            order = [order[j] for j in range(len(order)) if j == 0 or order[j] != order[j - 1]]
            improved = True
            break
    new_sets = [np.flatnonzero(cur[:n] == k) for k in range(len(order))]
    n_lint = len(layout.lintels)  # (items after the lintels are the lift gates)
    new_lints = {k: sorted((np.flatnonzero(cur[n:n + n_lint] == k)).tolist()) for k in range(len(order))}
    new_lints = {k: v for k, v in new_lints.items() if v}
    return order, new_sets, new_lints, tries
