"""How a run's courses meet the runs it joins: the course types of English and Flemish corners
of one-brick walls and their outer leaves (:func:`english_corners`), the Flemish quoin cut onto the
outer leaf (:func:`quoin_split`), and the courses in which a stem passes through the wall it butts
at a T-junction (:func:`choose_tee_parity`). Frames as in :mod:`kbts.run_context`: a run's ``s``
along its axis [m]; course k (1 = lowest)."""
from __future__ import annotations

import numpy as np

from kbts import bond as bondmod
from kbts import bond_bands
from kbts.junctions import Junctions
from kbts.run_context import EPS, TOL_LEN, RunCtx


def english_corners(plan, junc: Junctions, bricks: list | None = None) -> tuple[dict[int, int], dict[tuple[int, int], int]]:
    """English-bond corners of one-brick walls: the two walls must show stretchers and headers
    in opposite courses, so each run gets a course-type shift (0 or 1, two-colouring the corner
    graph) and passes through in the courses it shows stretchers; and, per corner end, the
    index of its outer leaf (the one away from the other wall).

    Flemish-bond corners of one-brick walls (``bricks``: each wall's brick type, to tell a
    one-brick wall) are set out the same way, each wall in the courses it passes through: its
    outer leaf runs on to the other wall's outer face with a whole stretcher, the quoin (its end
    is the quoin header on the other face), and its inner leaf stops at the other wall's inner
    face; the other wall starts after the quoin with a queen closer (header, then closer), so no
    perpend runs straight up the face beside the arris (:func:`quoin_split`)."""
    def english(r: int) -> bool:
        i = junc.runs[r].walls[0].index
        w = plan.walls[i]
        # (a wall one and a half bricks thick turns its corners its own way: kbts.bond_bands)
        return w.bond == "english" and not (bricks is not None and bond_bands.wall_is_one_and_half(w, bricks[i]))

    shifts: dict[int, int] = {}
    outer: dict[tuple[int, int], int] = {}
    for r, run in enumerate(junc.runs):
        if not english(r):
            continue
        for e, end in enumerate(run.ends):
            if end.kind != "corner" or not english(end.partner):
                continue
            if r not in shifts:
                shifts[r] = 1 - shifts[end.partner] if end.partner in shifts else 0
            if end.partner not in shifts:
                shifts[end.partner] = 1 - shifts[r]
            p = junc.runs[end.partner]
            here = run.origin if e == 0 else run.origin + run.u * run.length
            into = p.u if np.linalg.norm(p.origin - here) < 1e-3 else -p.u
            outer[(r, e)] = 0 if float(into @ run.n) > 0 else 1
    for (r, e), _ in outer.items():
        end = junc.runs[r].ends[e]
        end.through_odd = shifts[r] == 0  # odd courses show stretchers when not shifted
    # T-junctions of one-brick English walls: the stem shows headers where the through wall
    # shows stretchers; its header course runs on to the through wall's far leaf, whose near
    # leaf leaves a gap for it; its stretcher course stops at the through wall's face
    for q, run in enumerate(junc.runs):
        if not english(q):
            continue
        for t in run.tees:
            if t.crossing or not english(t.stem):
                continue
            shifts.setdefault(q, 0)
            shifts.setdefault(t.stem, 1 - shifts[q])
            srun = junc.runs[t.stem]
            e = next(i for i, en in enumerate(srun.ends) if en.kind == "stem" and en.partner == q)
            outer[(t.stem, e)] = -1  # marks an English stem end
            here = run.origin + run.u * t.s
            into = srun.u if np.linalg.norm(srun.origin - here) < 1e-3 else -srun.u
            t.english_leaf = 1 if float(into @ run.n) > 0 else 0  # the through wall's near leaf
    if bricks is not None:
        for r, run in enumerate(junc.runs):
            if not _one_brick_flemish(plan, junc, bricks, r):
                continue
            for e, end in enumerate(run.ends):
                if end.kind != "corner" or not _one_brick_flemish(plan, junc, bricks, end.partner):
                    continue
                p = junc.runs[end.partner]
                here = run.origin if e == 0 else run.origin + run.u * run.length
                into = p.u if np.linalg.norm(p.origin - here) < 1e-3 else -p.u
                outer[(r, e)] = 0 if float(into @ run.n) > 0 else 1
    return shifts, outer


def _one_brick_flemish(plan, junc: Junctions, bricks: list, r: int) -> bool:
    """Run r is a Flemish-bond wall one brick thick (two leaves, thickness a brick's length)."""
    i = junc.runs[r].walls[0].index
    w, b = plan.walls[i], bricks[i]
    return w.bond == "flemish" and abs(w.thickness - b.length) <= 2e-3 and \
        len(bondmod.leaves(w.thickness, b.width, w.head_joint)[0]) == 2


def quoin_split(ctx: RunCtx, k: int, segs: list) -> list:
    """Course k's segments (a, b, fa, fb, leaf) with the quoin of each Flemish corner end the run
    passes through in course k cut off onto the outer leaf: a whole stretcher from the other
    wall's outer face to its inner face [m along the run], the rest of the course starting a
    joint beyond it (see :func:`english_corners`)."""
    if ctx.bond != "flemish":
        return segs
    for e, end in enumerate(ctx.run.ends):
        outer = ctx.english_ends[e]
        if outer is None or outer < 0 or k > ctx.end_courses[e] or (k % 2 == 1) != end.through_odd:
            continue
        pt = end.partner_thickness
        edge = -pt / 2 if e == 0 else ctx.run.length + pt / 2
        out = []
        for a, b, fa, fb, leaf in segs:
            if leaf is None and e == 0 and abs(a - edge) < TOL_LEN and b - a > pt + ctx.j + EPS:
                out += [(a, a + pt, fa, True, outer), (a + pt + ctx.j, b, True, fb, None)]
            elif leaf is None and e == 1 and abs(b - edge) < TOL_LEN and b - a > pt + ctx.j + EPS:
                out += [(a, b - pt - ctx.j, fa, True, None), (b - pt, b, True, fb, outer)]
            else:
                out.append((a, b, fa, fb, leaf))
        segs = out
    return segs


def choose_tee_parity(junc: Junctions, ctxs: list[RunCtx]) -> bool:
    """Let each stem pass through the other wall in the courses whose bond grid has a head
    joint nearest the stem's centre line, so the bricks beside the gap are three-quarter bats
    rather than short cuts. Returns whether anything changed."""
    changed = False
    for q, ctx in enumerate(ctxs):
        for t in ctx.run.tees:
            if getattr(t, "english_leaf", None) is not None:
                continue  # set by the English bond's course types
            if not t.crossing and any(e.pinned for e in junc.runs[t.stem].ends if e.kind == "stem" and e.partner == q):
                continue  # a short stem passes through at one end while it stops at the other
            dist = []
            for k in (1, 2):
                g, _ = bondmod.grid_joints(ctx.pattern(k), ctx.g0, t.s - 1.0, t.s + 1.0)
                dist.append(float(np.min(np.abs(g - t.s))) if len(g) else np.inf)
            if ctx.bands and not t.crossing:
                # two bands: the gap's faces are perpends of the courses above and below it, so
                # the stem passes in the courses whose gap faces lie farthest from the joints of
                # the courses next to them (a quarter brick on the module)
                faces = np.array([t.s - t.stem_thickness / 2 - ctx.j / 2, t.s + t.stem_thickness / 2 + ctx.j / 2])
                dist = []
                for k in (1, 2):
                    g, _ = bondmod.grid_joints(ctx.pattern(k + 1), ctx.g0, t.s - 1.0, t.s + 1.0)
                    dist.append(-float(np.min(np.abs(g[:, None] - faces[None, :]))) if len(g) else -np.inf)
            if t.crossing:
                if t.stem < q:
                    continue  # the crossing's parity is chosen with the lower-numbered run
                # both runs leave gaps, in opposite courses: suit both grids as well as can be
                other = ctxs[t.stem]
                t2 = next(x for x in other.run.tees if x.crossing and x.stem == q)
                d2 = []
                for k in (1, 2):
                    g, _ = bondmod.grid_joints(other.pattern(k), other.g0, t2.s - 1.0, t2.s + 1.0)
                    d2.append(float(np.min(np.abs(g - t2.s))) if len(g) else np.inf)
                dist = [dist[0] + d2[1], dist[1] + d2[0]]
            odd = dist[0] <= dist[1] + 1e-9
            if odd != t.stem_through_odd:
                changed = True
                t.stem_through_odd = odd
                if t.crossing:
                    for t2 in junc.runs[t.stem].tees:
                        if t2.crossing and t2.stem == q:
                            t2.stem_through_odd = not odd
                    continue
                for e in junc.runs[t.stem].ends:
                    if e.kind == "stem" and e.partner == q:
                        e.through_odd = odd
    return changed
