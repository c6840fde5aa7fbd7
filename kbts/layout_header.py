"""Header bond (one header across the wall, every course headers) set out around openings
(issue 15 item 6, EN 1996-1-1 8.1.4: perpends lap by max(0.4 x unit height, 40 mm)).

Headers are 102.5 mm on the face with a 112.5 mm pitch, so a course's joints must fall in a
window only 32.5 mm wide of each gap of the course below (40 mm from both of its joints), and
every inner piece must be at least 2 x lap - j long for the course above to have such a window
at all. The fill (:func:`kbts.courses.fill_run`) lays each course from the bottom up against
the course below; where faces fix a course from above (the reveals of the first course over a
sill, a lintel's ends), the courses under them can run out of places two or three courses down.
Here: :func:`predict_down` sets out those stacks of courses from the faces down,
:func:`relay_header` re-lays a course segment whole (:func:`kbts.fill.relay`) where the fill's
windowed repair left a lap short. Positions along the run [m] (:mod:`kbts.run_context`).
"""
from __future__ import annotations

import numpy as np

from kbts import bond as bondmod
from kbts import stop_ends
from kbts.fill import _clear, relay
from kbts.run_context import EPS, RunCtx, course_extent, subtract


def lap_of(ctx: RunCtx) -> float:
    """The EN 1996-1-1 8.1.4 lap of the run [m]: its rule's, or max(0.4 x unit height, 40 mm)."""
    return ctx.lap_min if ctx.lap_min > 0 else max(0.4 * ctx.h, 0.040)


SLACK = 3e-3  # an inner header piece this much over 2 x lap - j, so the course above has a place on the 1 mm lattice [m]


def _piece_mins(ctx: RunCtx, k: int, j: float) -> tuple[float, float]:
    """(inner, end) shortest pieces [m] of a header-bond course k re-laid whole: an end piece
    no shorter than the minimum cut (a closer); an inner one long enough that the course above
    can put a joint between its two joints at the EN lap from both (2 x lap - j, and SLACK),
    except in the top course."""
    lap = lap_of(ctx)
    pend = min(ctx.w, max(ctx.min_cut_length, bondmod.min_piece("H", ctx.l, ctx.w, ctx.j_nominal, ctx.min_cut)))
    pin = min(ctx.w, max(2 * lap - j + SLACK, pend))
    return (pend if k >= ctx.n_courses else pin), pend


def lapped(ctx: RunCtx, st, en, forb, reach, j: float, k: int) -> bool:
    """Every joint of the pieces (st, en) at least the EN lap from each ``forb`` position
    (within its ``reach``), and no inner piece the course above cannot lap."""
    lap = lap_of(ctx)
    y = (en[:-1] + st[1:]) / 2
    if len(y) and len(forb) and np.any(_clear(y, forb, np.minimum(reach, lap)) < -EPS):
        return False
    pin = _piece_mins(ctx, k, j)[0] - SLACK
    return not np.any((en - st)[1:-1] < pin - EPS)


def stop_bans(ctx: RunCtx, ends: tuple[float, float], pend: float) -> tuple:
    """Per end of a segment whose shortest end pieces are ``ends`` [m]: at a stop end (``pend``,
    a closer), the band of end-piece lengths (w - lap, pend + lap) [m] that leaves the next
    course no end piece, from a closer to a whole header, whose joint laps it (a 66 mm end piece
    of the 3470 mm wall's sill course left the course under it none); None elsewhere."""
    lap = lap_of(ctx)
    lo, hi = ctx.w - lap, pend + lap
    if lo >= hi:
        return (None, None)
    return tuple((lo, hi) if e <= pend + EPS else None for e in ends)


def _end_passed(ctx: RunCtx, k: int, x: float) -> bool:
    """Whether the course above or the course below course k runs on past its segment end at
    ``x`` [m]: then the end piece is an inner one for the lap (beside a lintel's end the course
    above passes over; at the reveal of the first course over a sill the sill course passes
    under, and a closer there leaves its joint 51 mm from the reveal face, the sill course no
    place 40 mm from both)."""
    return _passed_over(ctx, k + 1, x) or _passed_over(ctx, k - 1, x)


def _passed_over(ctx: RunCtx, k: int, x: float) -> bool:
    """Whether course k's units pass over position ``x`` [m] clear of their segment ends (by two
    joints): a joint of the course below at x must then be lapped from both sides."""
    if not 1 <= k <= ctx.n_courses:
        return False
    return any(sg[0] + 2 * ctx.j < x < sg[1] - 2 * ctx.j for sg in ctx.courses[k - 1])


def relay_header(ctx: RunCtx, k: int, a: float, b: float, st, en, el, bad, msgs, forb, reach, j: float,
                 std, wall_at):
    """A header-bond course segment whose fill (grid or stop-end chains, repaired in windows)
    leaves a joint under the EN 1996-1-1 lap of the perpends below and around it (``forb``,
    each within its ``reach``), a place unresolved (``bad``) or an inner piece the course above
    cannot lap (shorter than 2 x lap - j: its two joints need the lap either side of the one
    joint the course above puts between them), re-laid whole (:func:`kbts.fill.relay`): the
    chains from a reveal and a wall end, or from a lintel's end, meet out of phase and a window
    of a few pieces cannot take up the difference, the whole segment can (several make-up cuts
    spread along it, each piece at least the minimum cut and, inside, 2 x lap - j). The end
    pieces may be closers where the course above stops there too (a reveal, a wall end); beside
    a lintel's end, which the course above passes over, they are inner pieces. Kept only where
    it meets the lap everywhere; returns (st, en, el, bad, msgs); ``wall_at(s)``: the id of the wall at s."""
    lap = lap_of(ctx)
    pmax = ctx.w
    pin, pend = _piece_mins(ctx, k, j)
    rch = np.minimum(reach, lap) if len(forb) else reach
    if not bad and lapped(ctx, st, en, forb, reach, j, k):
        return st, en, el, bad, msgs
    ends = tuple(pin if _end_passed(ctx, k, x) else pend for x in (a - j / 2, b + j / 2))
    got = relay(a, b, pin, ends, pmax, j, forb, lap, std, rch, bans=stop_bans(ctx, ends, pend))
    if got is None:
        return st, en, el, bad, msgs
    st2, en2 = got
    y = (en2[:-1] + st2[1:]) / 2
    q = ctx.l / 4
    near = y[_clear(y, forb, np.minimum(reach, q)) < -EPS] if len(y) and len(forb) else y[:0]
    out = []
    if len(near):
        wid = wall_at(float(near[0]))
        out.append(f"wall {wid!r} course {k}: perpends less than a quarter brick apart near {near[0]:.3f} m along "
                   "the run (the course re-laid between its ends: kept the minimum cut and the EN 1996-1-1 lap)")
    return st2, en2, np.zeros(len(st2), dtype=el.dtype), [], out


def predict_down(ctx: RunCtx) -> tuple[dict[int, np.ndarray], dict[tuple, tuple]]:
    """Header bond: where a course's segment runs under faces of the course above (the reveals of
    the first course over a sill, a lintel's ends), the joints of that course and of the courses
    below it with the same segment, set out from the top down [course -> joint centres, m].

    Laid from the bottom up, the sill course could not lap the reveals over it: its joints
    alternate with the course under it, whose joints fell anywhere against the reveal line
    (header 4210 mm: a reveal 12 mm off mid-gap of course 5, where course 6 has no place 40 mm
    from both). Set out from the faces down (each course lapping the one above it by the EN lap,
    as :func:`kbts.fill.relay` splits it), every course of the stack has a place; the fill then
    lays each course against the one below it and the prediction above it (``faces``), so the
    stack follows the set-out where the course under it allows. Returns the joints per course
    and the pieces (starts, ends) per (course, a, b) of each segment set out."""
    lap = lap_of(ctx)
    j = ctx.j
    pin, pend = _piece_mins(ctx, 1, j)
    std = np.array([ctx.w, (ctx.w - j) / 2])
    pred: dict[int, list] = {}
    pieces: dict[tuple, tuple] = {}
    planned: dict[tuple, tuple] = {}  # (course, a, b) -> pieces of a pier's stack set out at its top (_pier_stack)
    for k in range(ctx.n_courses - 1, 0, -1):
        mine = [sg for sg in ctx.courses[k - 1]]
        above = list(pred.get(k + 1, []))
        faces = faces_over(ctx.courses[k], mine, j, ctx.reveals.get(k + 1, ()))
        out = []
        for sg in mine:
            a, b = sg[0], sg[1]
            top = [f for f in faces if a + 2 * j < f < b - 2 * j]
            # the stack goes on down while the course above has this very segment, set out
            if not top and not any(abs(a0 - a) < 1e-6 and abs(b0 - b) < 1e-6 for a0, b0 in pred.get(-(k + 1), [])):
                continue
            forb = np.unique(np.round(np.concatenate((np.array(top), [y for y in above if a < y < b])), 9))
            ends = tuple(pin if _end_passed(ctx, k, x) else pend for x in (a - j / 2, b + j / 2))
            got = planned.pop((k, round(a, 9), round(b, 9)), None)
            if got is not None and not _laps(got, forb, lap):
                got = None
            if got is None and not (sg[2] or sg[3] or any(_end_passed(ctx, k, x) for x in (a - j / 2, b + j / 2))):
                # a pier between two stop ends: a pier pair (kbts.stop_ends.pier_pair) laps itself
                # course after course, so the courses under it always have their place (a pier
                # re-laid course by course from a lintel's end down had none two courses down)
                jm = stop_ends.module_joint(b - a, ctx.w, j, ctx.head_range, pend)
                if jm is not None:
                    # on the header module: whole headers, or a closer, headers and a closer, as
                    # the fill lays such a pier (kbts.stop_ends.fill_with_stop_ends)
                    st, en, _ = stop_ends.fill_with_stop_ends(a, b, True, True, ctx.pattern(k), ctx.g0, j, ctx.w, forb,
                                                              stops=(True, True), head_range=ctx.head_range, pmin=pend)
                    y = (en[:-1] + st[1:]) / 2
                    if not len(forb) or not len(y) or np.min(np.abs(y[:, None] - forb[None, :])) >= lap - 1e-6:
                        got = (st, en)
                for st, en in ([] if got is not None else stop_ends.pier_courses(a, b, ctx.w, j, lap + SLACK / 2, pend) or []):
                    y = (en[:-1] + st[1:]) / 2
                    if len(y) and (not len(forb) or np.min(np.abs(y[:, None] - forb[None, :])) >= lap - 1e-6):
                        got = (st, en)
                        break
                if got is not None and jm is None:
                    got = _pier_stack(ctx, k, a, b, forb, got, pin, pend, planned)
            if got is None:
                got = relay(a, b, pin if k > 1 else pend, ends, ctx.w, j, forb, lap, std, np.full(len(forb), lap),
                            bans=_stack_bans(ctx, k, a, b, stop_bans(ctx, ends, pend), pend))
            if got is None:
                continue
            st, en = got
            out.extend(((en[:-1] + st[1:]) / 2).tolist())
            pred.setdefault(-k, []).append((a, b))
            pieces[(k, round(a, 9), round(b, 9))] = (st, en)
        if out:
            pred[k] = out
    return {k: np.sort(np.array(v)) for k, v in pred.items() if k > 0}, pieces


def _laps(pieces, forb: np.ndarray, lap: float) -> bool:
    """Every joint of ``pieces`` (starts, ends) at least ``lap`` [m] from each ``forb`` position."""
    st, en = pieces
    y = (en[:-1] + st[1:]) / 2
    return bool(len(y)) and (not len(forb) or float(np.min(np.abs(y[:, None] - forb[None, :]))) >= lap - 1e-6)


def _stack(ctx: RunCtx, k: int, a: float, b: float) -> list[int]:
    """Courses k, k - 1, ... down to the last one in turn that has the very segment [a, b] [m]
    (a pier's courses between a lintel or a sill course above and a sill course below)."""
    out = []
    for kk in range(k, 0, -1):
        if not any(abs(sg[0] - a) < 1e-6 and abs(sg[1] - b) < 1e-6 for sg in ctx.courses[kk - 1]):
            break
        out.append(kk)
    return out


def _ends_hold(ctx: RunCtx, kk: int, a: float, b: float, st, en, pin: float, j: float) -> bool:
    """Course kk's pieces (st, en) on [a, b] have an inner piece (at least ``pin`` [m]) at each
    end the course below or above passes (:func:`_end_passed`)."""
    return all(not _end_passed(ctx, kk, x) or p >= pin - 1e-6
               for x, p in ((a - j / 2, en[0] - st[0]), (b + j / 2, en[-1] - st[-1])))


def _stack_bans(ctx: RunCtx, k: int, a: float, b: float, bans: tuple, pend: float) -> tuple:
    """``bans`` (per end of course k's segment [a, b], :func:`stop_bans`) with the end pieces
    the pier's stack asks for: at a stop end the end pieces of two courses in turn differ by the
    EN lap (their joints lap), so between a closer (at most w - lap) and a header-like piece (at
    least pend + lap) they alternate course by course; where the stack's bottom course must
    have an inner piece at an end (the course under it passes, :func:`_end_passed`), the
    courses above have a header-like piece there at an even count of courses above it and a
    closer at an odd one. Header 3470 mm: the top course of the pier between the door and the
    window, set out against both lintel ends, ended with a header-like piece at the window's
    reveal, so the pier's course over the sill course had a closer there (no set-out)."""
    stack = _stack(ctx, k, a, b)
    if len(stack) < 2:
        return bans
    bottom = stack[-1]
    d = k - bottom
    lap = lap_of(ctx)
    j = ctx.j
    out = list(bans)
    for i, x in enumerate((a - j / 2, b + j / 2)):
        if not _end_passed(ctx, bottom, x) or _end_passed(ctx, k, x):
            continue
        # (H at an even count above the bottom: no piece under pend + lap; C at an odd one: none over w - lap)
        out[i] = (0.0, pend + lap) if d % 2 == 0 else (ctx.w - lap, 2 * ctx.w)
    return tuple(out)


def _pier_stack(ctx: RunCtx, k: int, a: float, b: float, forb: np.ndarray, got, pin: float, pend: float,
                planned: dict) -> tuple:
    """The top course of a header-bond pier between two stop ends, set out as a pier pair
    (:func:`kbts.stop_ends.pier_pair`) that laps the faces over it (``got``), checked down the
    pier's whole stack (:func:`_stack`): the pair alternates course by course, so the course at
    the stack's bottom is fixed by the top one and the stack's height. Where that bottom course
    has a closer at an end the course under it passes (a reveal over a sill course, whose joint
    51 mm from the face leaves the sill course no place 40 mm from both), the pier's change is
    planned: the other family of pairs (gap count of the other parity: a closer at both ends
    against a header at both, instead of closer-header against header-closer) in the phase
    whose top course laps the faces and whose bottom course has a header at that end; the
    stack's lower courses are kept in ``planned`` [(course, a, b) -> (starts, ends)]. Header
    3470 mm: the pier between the window's reveal and the wall end, eight courses from the sill
    course to the lintel, had course 14 0.6 mm over course 13. Returns the top course's pieces
    (``got`` where the natural pair holds down the stack, or no other does)."""
    lap = lap_of(ctx)
    j = ctx.j
    stack = _stack(ctx, k, a, b)
    if len(stack) < 2:
        return got
    natural = stop_ends.pier_courses(a, b, ctx.w, j, lap + SLACK / 2, pend)
    options = []
    for parity in (0, 1):
        pair = stop_ends.pier_courses(a, b, ctx.w, j, lap + SLACK / 2, pend, parity=parity)
        if pair is not None:
            options.extend((pair, ph) for ph in (0, 1))
    # the natural pair in the phase found first, then the rest
    if natural is not None:
        ph0 = next(i for i, c in enumerate(natural) if np.array_equal(c[0], got[0]) and np.array_equal(c[1], got[1]))
        options = [(natural, ph0), (natural, 1 - ph0)] + [o for o in options if not (len(o[0][0][0]) == len(natural[0][0])
                                                                 and np.allclose(o[0][0][0], natural[0][0]))]
    for pair, ph in options:
        seq = [pair[(ph + i) % 2] for i in range(len(stack))]
        if not _laps(seq[0], forb, lap):
            continue
        if all(_ends_hold(ctx, kk, a, b, st, en, pin, j) for kk, (st, en) in zip(stack, seq)):
            if pair is natural and ph == ph0:
                return got
            for kk, pc in zip(stack[1:], seq[1:]):
                planned[(kk, round(a, 9), round(b, 9))] = pc
            return seq[0]
    return got
def faces_over(other: list, mine: list, j: float, reveals=()) -> np.ndarray:
    """Free segment ends of another course (reveals, lintel ends [m]) that lie inside one of
    this course's segments, clear of its ends: this course passes over them, so its joints
    must lap them as they lap perpends."""
    # a segment end is a brick face; the perpend it makes (beside a lintel) is half a joint
    # out, at a reveal (``reveals``: its positions in the other course) the face itself
    def at(x, out):
        return x if any(abs(x - r) < 1e-6 for r in reveals) else out
    x = np.array([at(sg[0], sg[0] - j / 2) for sg in other if not sg[2]] +
                 [at(sg[1], sg[1] + j / 2) for sg in other if not sg[3]])
    if not len(x) or not mine:
        return np.empty(0)
    a = np.array([sg[0] for sg in mine])
    b = np.array([sg[1] for sg in mine])
    inside = np.any((x[:, None] > a[None, :] + 2 * j) & (x[:, None] < b[None, :] - 2 * j), axis=1)
    return x[inside]


def bearing_settable(ctx: RunCtx, kl: int, blocked: list | None, prev_end: float | None):
    """A test for :func:`kbts.openings.place_lintel` (``accept``): whether the segment of
    course kl - 1 under each end of a lintel at (s0, s1) [m] can be set out (:func:`kbts.fill.relay`,
    closers allowed at its ends, outside :func:`stop_bans`) with every joint at the EN lap from the lintel's end perpend
    and from the previous lintel's (its end at ``prev_end``) where that bears on the same segment.
    Header 3470 mm: the door lintel's end 117.5 mm onto the 600 mm pier left no set-out of the
    pier's top course lapping both lintel ends there (a header is at most 102.5 mm, so the
    pier's first joint falls 51-107 mm from the reveal)."""
    lap = lap_of(ctx)
    j = ctx.j
    pin, pend = _piece_mins(ctx, kl - 1, j)
    std = np.array([ctx.w, (ctx.w - j) / 2])
    segs = [sg for a, b, fa, fb in course_extent(ctx, kl - 1)
            for sg in subtract(a, b, fa, fb, blocked[kl - 1] if blocked is not None else [])]
    prev = [] if prev_end is None else [prev_end + j / 2]

    def ok(s0: float, s1: float) -> bool:
        for y in (s0 - j / 2, s1 + j / 2):
            for a, b, _, _ in segs:
                if not a + 2 * j < y < b - 2 * j:
                    continue
                forb = np.array(sorted([y] + [p for p in prev if a + 2 * j < p < b - 2 * j]))
                if relay(a, b, pin, (pend, pend), ctx.w, j, forb, lap, std, np.full(len(forb), lap),
                         bans=stop_bans(ctx, (pend, pend), pend)) is None:
                    return False
        return True
    return ok
