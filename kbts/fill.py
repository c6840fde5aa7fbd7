"""Filling one course segment with bricks, and repairing the few places where the bond breaks.

A segment is a stretch ``[a, b]`` of one course (along the run, [m]) between wall ends,
openings, lintels and junctions. It is first filled from the bond's joint grid
(:func:`kbts.bond.grid_joints`): every grid joint strictly inside becomes a head joint, so the
pieces are whole units except at the ends, which are cut to fit. Then :func:`repair` fixes what
the grid cannot guarantee:

- pieces shorter than the minimum cut (or longer than a brick) at segment ends;
- head joints closer than ``q`` (a quarter brick) to a perpend of the course below or a fixed
  joint of the course above (near junctions, lintel ends and off-module lengths).

A repair re-splits a small window of adjacent pieces into n pieces by dynamic programming on a
1 mm lattice of joint positions (Viterbi over joints: each joint must keep ``q`` from every
forbidden position, each piece must lie within its length bounds; among the feasible splits the
one with the largest clearance from forbidden positions and the longest pieces wins). No library
does this masonry-specific search, hence our own. In header bond (perpends every 112.5 mm, each
forbidding a lap either side) the grid fails often and the repair asks hundreds of thousands of
window questions per plan: they are memoised (:func:`resplit`), the trivial ones answered without
the search, the search itself restricted to the lattice points a joint may take and left as soon
as no joint of a rank has one, and the per-question bookkeeping done on plain floats (``bisect``
on lists) rather than numpy calls on arrays of a few values.
"""
from __future__ import annotations

from bisect import bisect_left

import numpy as np
from numpy.lib.stride_tricks import as_strided

from kbts.bond import CoursePattern, grid_joints

EPS = 1e-7  # [m]
RES = 1e-3  # 1 mm lattice for repairs [m]
W_LENGTH = 0.01  # preference for long pieces vs clearance in the repair score [m per full piece]
W_STANDARD = 0.03  # preference for a standard unit (whole, half, three-quarter, closer) over a cut [m]
TOL_STANDARD = 1.0e-3  # 1 mm: a piece this close to a standard length is one (the lattice is 1 mm) [m]


def zone_joints(pattern: CoursePattern, zones, lo: float, hi: float) -> tuple[np.ndarray, np.ndarray]:
    """Joint centres in ``[lo, hi]`` (sorted) and the element index following each [m] of a
    grid anchored piecewise: ``zones`` [(x_from, anchor)] sorted by ``x_from`` (the first from
    ``-inf``); zone i holds the joints of its anchor's grid from its ``x_from`` to the next's."""
    gs, els = [], []
    for i, (x0, g0) in enumerate(zones):
        x1 = zones[i + 1][0] if i + 1 < len(zones) else np.inf
        if x1 < lo - 1e-6 or x0 > hi + 1e-6:
            continue
        g, el = grid_joints(pattern, g0, max(lo, x0 - 1e-6), min(hi, x1))
        keep = (g >= x0 - 1e-6) & (g < x1 - 1e-6)
        gs.append(g[keep])
        els.append(el[keep])
    if not gs:
        return np.empty(0), np.empty(0, dtype=np.int64)
    return np.concatenate(gs), np.concatenate(els)


def fill_segment(a: float, b: float, pattern: CoursePattern, g0: float, j: float,
                 g1: float | None = None, cut_at: float = 0.0, zones=None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Pieces (starts, ends, element index) of ``[a, b]`` from the grid anchored at ``g0``
    [m]; with ``g1``, joints beyond ``cut_at`` come from the grid anchored there instead;
    with ``zones`` (:func:`zone_joints`), from that piecewise grid instead of both."""
    p = pattern.period
    if zones is not None:
        g, el = zone_joints(pattern, zones, a - p - j, b + p + j)
    else:
        g, el = grid_joints(pattern, g0, a - p - j, b + p + j)
    if zones is None and g1 is not None and cut_at < b + p:
        keep = g < cut_at - 1e-6
        g2, el2 = grid_joints(pattern, g1, a - p - j, b + p + j)
        keep2 = g2 >= cut_at - 1e-6
        g = np.concatenate((g[keep], g2[keep2]))
        el = np.concatenate((el[keep], el2[keep2]))
    inside = (g - j / 2 > a + EPS) & (g + j / 2 < b - EPS)
    gi = g[inside]
    starts = np.concatenate(([a], gi + j / 2))
    ends = np.concatenate((gi - j / 2, [b]))
    mids = (starts + ends) / 2
    return starts, ends, el.take(np.searchsorted(g, mids) - 1, mode="clip")


def _dist(x: np.ndarray, forb: np.ndarray) -> np.ndarray:
    if len(forb) == 0:
        return np.full(x.shape, np.inf)
    i = np.searchsorted(forb, x)
    left = forb.take(i - 1, mode="clip")
    right = forb.take(i, mode="clip")
    return np.minimum(np.abs(x - left), np.abs(right - x))


def _standard(length: np.ndarray, std: np.ndarray) -> np.ndarray:
    """1.0 where a piece ``length`` [m] is within TOL_STANDARD of one of ``std`` [m], else 0."""
    if len(std) == 0:
        return np.zeros(np.shape(length))
    return (np.min(np.abs(np.asarray(length)[..., None] - std), axis=-1) <= TOL_STANDARD).astype(float)


def _clear(x: np.ndarray, forb: np.ndarray, reach: np.ndarray) -> np.ndarray:
    """How far each x is beyond the reach of every forbidden position: min over f of
    |x - f| - reach_f [m] (the nearest two on each side; inf with none)."""
    if len(forb) == 0:
        return np.full(np.shape(x), np.inf)
    i = np.searchsorted(forb, x)
    out = np.full(np.shape(x), np.inf)
    for o in (-2, -1, 0, 1):
        k = i + o  # clipped to the array by take (as np.clip, without its overhead on short arrays)
        out = np.minimum(out, np.abs(x - forb.take(k, mode="clip")) - reach.take(k, mode="clip"))
    return out


def _reach(forb: np.ndarray, q: float, reach: np.ndarray | None) -> np.ndarray:
    return np.full(len(forb), q) if reach is None else np.minimum(reach, q)


_RESPLIT_CACHE: dict = {}
_RESPLIT_CACHE_MAX = 20_000  # entries (each under a kilobyte: tens of joints); cleared when full


class _Forbidden:
    """The forbidden positions of one repair or relay, prepared once for its many
    :func:`resplit` questions: ``arr`` (sorted [m]) and ``rch`` (each one's clearance, at most
    ``q`` [m]) as arrays for the search, as Python lists for the memo's key and ``bisect``
    (which finds the index ``np.searchsorted`` does, without numpy's call overhead on the
    one-value look-ups the repair makes hundreds of thousands of times), and the standard
    lengths ``std`` [m] with their key."""

    __slots__ = ("arr", "rch", "lst", "rl", "std", "stdl", "stdkey", "q")

    def __init__(self, forb, q: float, reach, std):
        self.arr = np.asarray(forb, dtype=float)
        self.rch = _reach(self.arr, q, reach)
        self.lst = self.arr.tolist()
        self.rl = self.rch.tolist()
        self.std = np.asarray(std, dtype=float)
        self.stdl = self.std.tolist()
        self.stdkey = self.std.tobytes()
        self.q = q


def _trivial(x0: float, x1: float, n: int, pmin: float, pmax: float, j: float, ends):
    """:func:`_resplit`'s answer where it needs no search (one piece, or a length n pieces
    cannot fill): the empty split, None, or False where the search must run."""
    total = x1 - x0
    pa, pb = (pmin, pmin) if ends is None else ends
    if n == 1:
        return np.empty(0) if max(pa, pb) - EPS <= total <= pmax + EPS else None
    if total < pa + pb + (n - 2) * pmin + (n - 1) * j - EPS or total > n * pmax + (n - 1) * j + EPS:
        return None
    return False


def _resplit_memo(fb: _Forbidden, x0: float, x1: float, n: int, pmin: float, pmax: float, j: float,
                  ends: tuple[float, float] | None = None, bans: tuple | None = None,
                  flat: bool = False) -> np.ndarray | None:
    """:func:`resplit` over prepared forbidden positions; the answer is the memo's own array
    (callers only read it)."""
    got = _trivial(x0, x1, n, pmin, pmax, j, ends)
    if got is not False:
        return got
    lst = fb.lst
    a = max(0, bisect_left(lst, x0) - 2)
    b = min(len(lst), bisect_left(lst, x1) + 2)
    key = (x0, x1, n, pmin, pmax, j, fb.q, tuple(lst[a:b]), tuple(fb.rl[a:b]), fb.stdkey, ends, bans, flat)
    hit = _RESPLIT_CACHE.get(key, False)
    if hit is False:
        if len(_RESPLIT_CACHE) >= _RESPLIT_CACHE_MAX:
            _RESPLIT_CACHE.clear()
        hit = _RESPLIT_CACHE[key] = _resplit(x0, x1, n, pmin, pmax, j, fb.arr[a:b], fb.q, fb.std, fb.rch[a:b],
                                             ends, bans, flat)
    return hit


def _cuts(x0: float, x1: float, ys, j: float, stdl: list[float]) -> int:
    """Pieces of the split of ``[x0, x1]`` at joint centres ``ys`` [m] that are not within
    TOL_STANDARD of a standard length ``stdl`` [m] (plain floats: as ``_standard`` counts them)."""
    if not stdl:
        return len(ys) + 1
    h = j / 2
    cuts = 0
    s = x0
    for y in ys.tolist():
        e = y - h
        ln = e - s
        if not any(abs(ln - v) <= TOL_STANDARD for v in stdl):
            cuts += 1
        s = y + h
    ln = x1 - s
    if not any(abs(ln - v) <= TOL_STANDARD for v in stdl):
        cuts += 1
    return cuts


def resplit(x0: float, x1: float, n: int, pmin: float, pmax: float, j: float,
            forb: np.ndarray, q: float, std: np.ndarray = np.empty(0),
            reach: np.ndarray | None = None, ends: tuple[float, float] | None = None,
            bans: tuple | None = None) -> np.ndarray | None:
    """:func:`_resplit`, memoised: the repair asks the same question again and again (the same
    window of the same course pattern over the same joints below, course after course and
    window size after window size), and the answer is a pure function of the question. The key
    holds the arguments exactly and only the forbidden positions the answer can depend on
    (those from two before ``x0`` to two after ``x1``: :func:`_clear` looks no further), so a
    cached answer is the very one a fresh call gives."""
    hit = _resplit_memo(_Forbidden(forb, q, reach, std), x0, x1, n, pmin, pmax, j, ends, bans)
    return None if hit is None else hit.copy()


_OFFSETS: dict = {}


def _offsets(lo_k: int, hi_k: int, j: float, pmax: float, std: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The repair lattice's piece steps ``lo_k..hi_k`` [lattice units] and each one's score bonus
    (length and standard-unit preference), memoised: a handful of (bounds, joint, std) occur."""
    std = np.asarray(std, dtype=float)
    key = (lo_k, hi_k, j, pmax, std.tobytes())
    got = _OFFSETS.get(key)
    if got is None:
        if len(_OFFSETS) >= 256:
            _OFFSETS.clear()
        offs = np.arange(lo_k, hi_k + 1)
        bonus = W_LENGTH * (offs * RES - j) / pmax + W_STANDARD * _standard(offs * RES - j, std)
        got = _OFFSETS[key] = (offs, bonus)
    return got


def _resplit(x0: float, x1: float, n: int, pmin: float, pmax: float, j: float,
             forb: np.ndarray, q: float, std: np.ndarray = np.empty(0),
             reach: np.ndarray | None = None, ends: tuple[float, float] | None = None,
             bans: tuple | None = None, flat: bool = False) -> np.ndarray | None:
    """Joint centres (n-1,) that split ``[x0, x1]`` into n pieces of length in [pmin, pmax],
    each joint at least ``q`` from every ``forb`` position (sorted) [m]; None if impossible.
    Among the feasible splits, standard pieces (lengths ``std`` [m]: whole, half and
    three-quarter bats, closers) are preferred to cuts. ``reach``: each forbidden position's
    own clearance [m] (at most ``q``; None: ``q`` for all). ``ends``: the shortest first and
    last piece [m] where they differ from ``pmin`` (a stop end's closer, where the inner
    pieces must be long enough for the course above to lap both their joints). ``bans``: per
    end, None or an open interval (lo, hi) [m] the first / last piece may not fall in. ``flat``:
    a joint clear of the forbidden positions scores the same however far (standard pieces
    first, not clearance beyond ``q``: the lap search's re-lays, :mod:`kbts.layout_lap_search`)."""
    trivial = _trivial(x0, x1, n, pmin, pmax, j, ends)
    if trivial is not False:
        return trivial
    pa, pb = (pmin, pmin) if ends is None else ends
    lo_x = x0 + pa + j / 2
    hi_x = x1 - pb - j / 2
    if hi_x < lo_x - EPS:
        return None
    m = int(np.floor((hi_x - lo_x) / RES + 1e-6)) + 1
    X = lo_x + RES * np.arange(m)
    c = _clear(X, forb, _reach(forb, q, reach))
    score = np.where(c >= -EPS, q if flat else np.minimum(c, 0.02) + q, -np.inf)
    lo_k = int(np.ceil((pmin + j) / RES - 1e-6))
    hi_k = int(np.floor((pmax + j) / RES + 1e-6))
    if hi_k < lo_k:
        return None
    # V[i][x]: best score of joints 1..i with joint i at X[x]
    first_len = X - j / 2 - x0
    ban_a, ban_b = (None, None) if bans is None else bans
    ok_first = first_len <= pmax + EPS
    if ban_a is not None:
        ok_first &= ~((first_len > ban_a[0] + EPS) & (first_len < ban_a[1] - EPS))
    V = np.where(ok_first, score + W_LENGTH * first_len / pmax + W_STANDARD * _standard(first_len, std),
                 -np.inf)
    if m and not np.isfinite(V).any():
        return None  # no first joint has a place: every later V, and the final score, stay -inf
    back = []
    offs, bonus = _offsets(lo_k, hi_k, j, pmax, std)
    width = hi_k - lo_k + 1
    # only the lattice points a joint may take (finite score, often a tenth of them) are searched:
    # elsewhere V is -inf whatever the predecessor, and no best split's back pointers pass there
    live = np.flatnonzero(np.isfinite(score))
    # and of those only the ones a joint i can take at all: reached from the first joint (at most
    # f1) in i - 1 steps of lo_k..hi_k, and reaching the last joint's places (l0..l1) in the
    # steps left; a split through any other point never ends, so no best split passes there and
    # skipping it changes no answer (the DP's values on every path that ends are the same)
    f1 = int(np.flatnonzero(ok_first)[-1]) if ok_first.any() else -1
    last_ok = (x1 - (X + j / 2) >= pb - EPS) & (x1 - (X + j / 2) <= pmax + EPS)
    l_idx = np.flatnonzero(last_ok)
    l0, l1 = (int(l_idx[0]), int(l_idx[-1])) if len(l_idx) else (m, -1)
    for step in range(n - 2):
        i = step + 2  # the joint placed now (1-based)
        lo = max((i - 1) * lo_k, l0 - (n - 1 - i) * hi_k)
        hi = min(f1 + (i - 1) * hi_k, l1 - (n - 1 - i) * lo_k)
        rows = live[(live >= lo) & (live <= hi)]
        padded = np.concatenate((np.full(hi_k, -np.inf), V))
        # candidate predecessor of x at x - off: padded index x + hi_k - off
        stride = padded.strides[0]  # win[x, t] = padded[x + t] (sliding_window_view's, without its checks)
        win = as_strided(padded, shape=(m, width), strides=(stride, stride), writeable=False)
        # t = hi_k - off  -> off = hi_k - t
        cand = win[rows, ::-1] + bonus[None, :]  # column i <-> off = lo_k + i
        best = np.argmax(cand, axis=1)
        val = np.full(m, -np.inf)
        val[rows] = cand[np.arange(len(rows)), best]
        bk = np.zeros(m, dtype=np.int64)
        bk[rows] = rows - offs[best]
        back.append(bk)
        V = score + val
        if not np.isfinite(V).any():
            return None  # as above: no joint of this rank has a place
    last_len = x1 - (X + j / 2)
    ok_last = (last_len >= pb - EPS) & (last_len <= pmax + EPS)
    if ban_b is not None:
        ok_last &= ~((last_len > ban_b[0] + EPS) & (last_len < ban_b[1] - EPS))
    final = np.where(ok_last,
                     V + W_LENGTH * last_len / pmax + W_STANDARD * _standard(last_len, std), -np.inf)
    x = int(np.argmax(final))
    if not np.isfinite(final[x]):
        return None
    return X[_backtrack(back, x)]


def _backtrack(back: list[np.ndarray], x: int) -> np.ndarray:
    """The lattice indices of a dynamic programme's best path, first joint first: ``x`` the last
    joint's index, ``back[i][x]`` the index of the joint before joint ``i + 1``'s ``x``."""
    out = [x]
    for bk in reversed(back):
        x = int(bk[x])
        out.append(x)
    return np.array(out[::-1])


def violations(starts, ends, elems, bounds, forb, q, j, reach: np.ndarray | None = None) -> list[tuple[int, int]]:
    """Windows (first piece, last piece) that break a rule: a piece out of its length bounds
    (``bounds[elem] = (pmin, pmax)``) or a joint within ``q`` of a forbidden position."""
    out = []
    lens = ends - starts
    lo, hi = _bound_arrays(bounds)
    bad = np.flatnonzero((lens < lo.take(elems) - EPS) | (lens > hi.take(elems) + EPS))
    out.extend((int(i), int(i)) for i in bad)
    if q > 0 and len(starts) > 1 and len(forb):
        y = (ends[:-1] + starts[1:]) / 2
        badj = np.flatnonzero(_clear(y, forb, _reach(forb, q, reach)) < -EPS)
        out.extend((int(i), int(i) + 1) for i in badj)
    return sorted(out) if len(out) > 1 else out


def _bound_arrays(bounds: dict) -> tuple[np.ndarray, np.ndarray]:
    n = max(bounds) + 1
    lo = np.array([bounds[i][0] if i in bounds else 0.0 for i in range(n)])
    hi = np.array([bounds[i][1] if i in bounds else np.inf for i in range(n)])
    return lo, hi


GROWTH = ((0, 0), (0, 1), (1, 0), (1, 1), (0, 2), (2, 0), (2, 2), (3, 3))


def repair(starts, ends, elems, bounds, repair_elem, forb, q, j, max_iter: int = 64, std: np.ndarray = np.empty(0),
           reach: np.ndarray | None = None):
    """Fix :func:`violations` by re-splitting windows (see the module docstring): the smallest
    window that can be fixed, split into the number of pieces that leaves the fewest cuts
    (pieces not within TOL_STANDARD of ``std`` [m]).

    Returns (starts, ends, elems, unresolved) with ``unresolved`` the positions [m] of rule
    breaks that no window could fix."""
    unresolved: list[float] = []
    pmin, pmax = bounds[repair_elem]
    fb = _Forbidden(forb, q, reach, std)
    skip_upto = -np.inf
    for _ in range(max_iter):
        viol = [v for v in violations(starts, ends, elems, bounds, forb, q, j, reach) if starts[v[0]] > skip_upto]
        if not viol:
            break
        i0, i1 = viol[0]
        npieces = len(starts)
        done = False
        tried = set()  # windows clipped at the segment's ends repeat: the same window fails the same way
        for gl, gr in GROWTH:
            w0, w1 = max(0, i0 - gl), min(npieces - 1, i1 + gr)
            if (w0, w1) in tried:
                continue
            tried.add((w0, w1))
            wcount = w1 - w0 + 1
            best = None
            for n in (wcount, wcount + 1, wcount - 1, wcount + 2):
                if n < 1:
                    continue
                x0, x1 = float(starts[w0]), float(ends[w1])
                ys = _resplit_memo(fb, x0, x1, n, pmin, pmax, j)
                if ys is None:
                    continue
                cuts = _cuts(x0, x1, ys, j, fb.stdl)
                if best is None or cuts < best[0]:
                    best = (cuts, n, ys)
                    if cuts == 0:
                        break  # none can have fewer: the rest would not be chosen
            if best is not None:
                _, n, ys = best
                ns = np.concatenate(([starts[w0]], ys + j / 2))
                ne = np.concatenate((ys - j / 2, [ends[w1]]))
                starts = np.concatenate((starts[:w0], ns, starts[w1 + 1:]))
                ends = np.concatenate((ends[:w0], ne, ends[w1 + 1:]))
                elems = np.concatenate((elems[:w0], np.full(n, repair_elem, dtype=elems.dtype), elems[w1 + 1:]))
                done = True
                break
        if not done:
            unresolved.append(float(starts[i0]))
            skip_upto = float(starts[i0])
    return starts, ends, elems, unresolved


TOL_CLOSER = 1.5e-3  # 1.5 mm: a piece this close to a queen closer or a header is one [m]


def closer_inside(starts, ends, elems, h_elem: int, w: float, j: float, forb: np.ndarray, q: float,
                  at_start: bool, at_end: bool, reach: np.ndarray | None = None):
    """At a stop end, a header course starts with a header and the queen closer next to it
    (not the closer at the arris): where the end piece is a closer ((w - j) / 2 along the
    wall) and the next one a whole header (w), swap them, if the joint that moves keeps ``q``
    from every ``forb`` position [m]. ``at_start`` / ``at_end``: which ends are stop ends."""
    closer = (w - j) / 2
    lens = ends - starts
    n = len(starts)
    if n < 2:
        return starts, ends, elems

    def is_(i, v):
        return abs(lens[i] - v) <= TOL_CLOSER

    st, en, el = starts.copy(), ends.copy(), elems.copy()
    swapped = False
    if at_start and is_(0, closer) and is_(1, w) and el[1] == h_elem:
        y = st[0] + w + j / 2  # the joint between header and closer
        if _clear(np.array([y]), forb, _reach(forb, q, reach))[0] >= -EPS:
            en[0] = st[0] + w
            st[1] = en[0] + j
            el[0], el[1] = h_elem, h_elem
            swapped = True
    # (closer, header, closer): the header can go to one end only (swapping it at both ends
    # laid a piece of negative length over its neighbours)
    if at_end and not (swapped and n - 2 <= 1) and is_(n - 1, closer) and is_(n - 2, w) and el[n - 2] == h_elem:
        y = en[n - 1] - w - j / 2
        if _clear(np.array([y]), forb, _reach(forb, q, reach))[0] >= -EPS:
            st[n - 1] = en[n - 1] - w
            en[n - 2] = st[n - 1] - j
            el[n - 1], el[n - 2] = h_elem, h_elem
    return st, en, el


RELAY_SPARE = 4  # piece counts tried beyond the fewest that fill a segment re-laid whole [count]


def relay(a: float, b: float, pmin: float, ends: tuple[float, float], pmax: float, j: float,
          forb: np.ndarray, q: float, std: np.ndarray = np.empty(0),
          reach: np.ndarray | None = None, bans: tuple | None = None,
          flat: bool = False) -> tuple[np.ndarray, np.ndarray] | None:
    """The whole segment ``[a, b]`` split afresh (:func:`resplit` over all of it, not a window
    of it): (starts, ends) of the split with the fewest cuts (pieces not within TOL_STANDARD of
    ``std``) among the fewest pieces that fill it and ``RELAY_SPARE`` more, every joint at least
    ``q`` from each ``forb`` position (at most its ``reach``), inner pieces in [pmin, pmax], the
    first and last at least ``ends`` [m] and outside ``bans`` (:func:`resplit`); None where no
    count of pieces can. Used where the
    windowed :func:`repair` left laps short of ``q``: a window of a few pieces cannot move the
    phase of a whole course between two fixed faces, the whole segment can. ``flat``: standard
    pieces before clearance beyond ``q`` (:func:`_resplit`)."""
    n0 = max(1, int(np.ceil((b - a + j) / (pmax + j) - 1e-9)))
    best = None
    fb = _Forbidden(forb, q, reach, std)
    for n in range(n0, n0 + RELAY_SPARE + 1):
        ys = _resplit_memo(fb, a, b, n, pmin, pmax, j, ends, bans, flat)
        if ys is None:
            continue
        st = np.concatenate(([a], ys + j / 2))
        en = np.concatenate((ys - j / 2, [b]))
        cuts = int(np.sum(1.0 - _standard(en - st, std)))
        if best is None or cuts < best[0]:
            best = (cuts, st, en)
    return None if best is None else (best[1], best[2])


W_MOVE = 1e-2  # a joint's cost per metre it moves from where it was laid, beside a cut's 1 [1/m]
RES_SEQ = 5e-4  # the lattice of relay_sequence, from the segment's start: whole headers (w + j) and stretchers on it [m]
MAX_SHIFT = 0.12  # the farthest relay_sequence moves a joint from where it was laid [m]


def relay_sequence(a: float, b: float, lo: np.ndarray, hi: np.ndarray, stds: list, j: float,
                   forb: np.ndarray, q: float, laid: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """The segment ``[a, b]`` re-laid as a fixed sequence of pieces (a course of two elements,
    Flemish bond: its headers and stretchers in the order laid, so the bond's alternation
    holds): piece i in ``[lo[i], hi[i]]`` [m], every joint ``j`` wide at least ``q`` from each
    ``forb`` position and at most :data:`MAX_SHIFT` from where it was laid (``laid``: the joint
    centres as laid, (n - 1,)) [m], on a :data:`RES_SEQ` lattice from ``a``; the fewest pieces not
    within TOL_STANDARD of their own standard lengths ``stds[i]`` [m], then the joints nearest
    where they were laid. (starts, ends) or None where no split keeps the bounds."""
    n = len(lo)
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    laid = np.asarray(laid, float)
    if n < 2 or len(laid) != n - 1:
        return None
    if b - a < lo.sum() + (n - 1) * j - EPS or b - a > hi.sum() + (n - 1) * j + EPS:
        return None
    m = int(np.floor((b - a) / RES_SEQ + 1e-6)) + 1
    X = a + RES_SEQ * np.arange(m)
    forb = np.sort(np.asarray(forb, float))
    free = _clear(X, forb, _reach(forb, q, None)) >= -EPS

    def cost(length, i):
        return 1.0 - _standard(length, np.asarray(stds[i], float))

    def rows(i):
        return np.flatnonzero(free & (np.abs(X - laid[i]) <= MAX_SHIFT + EPS))

    first = X - j / 2 - a
    V = np.full(m, np.inf)
    r = rows(0)
    ok = (first[r] >= lo[0] - EPS) & (first[r] <= hi[0] + EPS)
    V[r[ok]] = cost(first[r[ok]], 0) + W_MOVE * np.abs(X[r[ok]] - laid[0])
    back = []
    for i in range(1, n - 1):
        lo_k = int(np.ceil((lo[i] + j) / RES_SEQ - 1e-6))
        hi_k = int(np.floor((hi[i] + j) / RES_SEQ + 1e-6))
        if hi_k < lo_k:
            return None
        offs = np.arange(lo_k, hi_k + 1)
        c = cost(offs * RES_SEQ - j, i)
        r = rows(i)
        padded = np.concatenate((np.full(hi_k, np.inf), V))
        stride = padded.strides[0]
        win = as_strided(padded, shape=(m, hi_k - lo_k + 1), strides=(stride, stride), writeable=False)
        # win[x, t] = padded[x + t] = V[x + t - hi_k]: the joint before at x - off, off = hi_k - t
        cand = win[r, ::-1] + c[None, :]  # column u <-> off = lo_k + u
        best = np.argmin(cand, axis=1)
        bk = np.zeros(m, dtype=np.int64)
        bk[r] = r - offs[best]
        back.append(bk)
        V = np.full(m, np.inf)
        V[r] = cand[np.arange(len(r)), best] + W_MOVE * np.abs(X[r] - laid[i])
        if not np.isfinite(V).any():
            return None
    last = b - X - j / 2
    final = np.where((last >= lo[-1] - EPS) & (last <= hi[-1] + EPS), V + cost(last, n - 1), np.inf)
    x = int(np.argmin(final))
    if not np.isfinite(final[x]):
        return None
    y = X[_backtrack(back, x)]
    return np.concatenate(([a], y + j / 2)), np.concatenate((y - j / 2, [b]))
