"""English bond one and a half bricks thick: two bands across the wall, swapping each course.

A wall one and a half bricks thick (``l + j + w``: 215 + 10 + 102.5 = 327.5 mm for UK bricks,
240 + 10 + 115 = 365 mm for German NF) is laid, as a bricklayer lays it, in English bond with
each course made of two *bands* across the thickness, with a collar joint ``j`` between them:

- a one-brick band of headers (each brick laid across, ``l`` deep, ``w`` along the wall), and
- a half-brick band of stretchers (``w`` deep, ``l`` along the wall).

Course type A (odd courses, counting the run's course shift): stretchers on the front face
(leaf 0, the run's ``-n`` side), headers behind them. Course type B (even): headers on the front
face, stretchers on the back. The collar joint sits ``w + j/2`` from one face in A and from the
other face in B, so no collar joint runs through two courses, and both faces read as English
bond (a course of headers over a course of stretchers).

Along the wall (offsets from the grid anchor, ``m = l + j`` the bond's module):

====  ========================  =======  ============================================
type  band                      phase    at a stop end
====  ========================  =======  ============================================
A     front stretchers (S)      3m/4     a three-quarter bat
A     back headers (H)          m/4      the queen closer (see below), then headers
B     front headers (H)         0        a whole header
B     back stretchers (S)       0        a whole stretcher (its joints over the B
                                         headers' joints, across the collar joint)
====  ========================  =======  ============================================

so that in every strip across the wall a perpend of one course is a quarter brick (``m/4``)
from those of the course below: front strip S(3m/4) under H(0); middle strip (where the A
headers' inner ends and the B headers overlap) H(m/4) under H(0); back strip H(m/4) under S(0).
The front face has the three-quarter-bat stop end of English bond (no closer); the back face
the queen closer. Header first with the closer next to it (the rule for a one-brick wall) is
not possible on both faces of this two-band section: the middle strip holds the header bands
of both course types, which must differ by a quarter brick, so one of them starts its quarter
with a closer at the end; set next to a whole header it would put its joint over the other
band's first joint (a straight joint inside the wall), checked by trying every start of
standard pieces (headers, closers; whole, three-quarter and half bats). The closer therefore
stays at the arris of the back face's header courses (:func:`kbts.fill.closer_inside` leaves it
there because the swap would break the lap). Leaf 0, the "front", is the run's ``-n`` side
(on the right walking from the wall's start to its end).
Every course's joints are those of its header band (the stretcher band's joints are a subset),
so :func:`union_pattern` is the course's pattern wherever one pattern per course is asked for
(lintel ends, laps, the grid anchors).

Hand count per square metre of wall face (bricks, no waste): courses per metre ``1 / (h + bed)``
times bricks per metre of course ``1/m + 2/m = 3/m``: UK 215 x 102.5 x 65, 10 mm joints:
13.33 x 13.33 = 177.8 /m^2; German NF 240 x 115 x 71, 10 mm head and 12 mm bed joints:
12.05 x 12 = 144.6 /m^2 (the DIN table figure for a 36.5 cm NF wall is 144). Lengths in metres.
"""
from __future__ import annotations

from dataclasses import dataclass

from kbts import bond as bondmod
from kbts.errors import LayoutError

BOND = "english"  # the bond that lays walls one and a half bricks thick
TOL_THICKNESS = 2e-3  # [m] wall thickness vs l + j + w (as kbts.spec_model.TOL_THICKNESS)


def one_and_half_thickness(length: float, width: float, joint: float) -> float:
    """The thickness of a wall one and a half bricks thick: ``l + j + w`` [m]."""
    return length + joint + width


def is_one_and_half(bond: str, thickness: float, length: float, width: float, joint: float) -> bool:
    """Whether a wall of ``bond`` and ``thickness`` [m] is laid one and a half bricks thick
    (English bond, thickness ``l + j + w`` within 2 mm) with bricks ``length`` x ``width`` and
    head joint ``joint`` [m]."""
    return bond == BOND and abs(thickness - one_and_half_thickness(length, width, joint)) <= TOL_THICKNESS


@dataclass(frozen=True)
class Band:
    """One band of a course: ``element`` "S" or "H"; ``offset`` of its centre across the wall
    from the centre line [m] (towards the run's ``+n``); ``depth`` across the wall [m]."""

    element: str
    offset: float
    depth: float


def bands(course: int, thickness: float, length: float, width: float) -> tuple[Band, Band]:
    """The two bands of ``course`` (1-based, the run's course shift already added), leaf 0
    (the ``-n`` face) first. The collar joint takes what the thickness leaves."""
    t, l, w = thickness, length, width
    if course % 2 == 1:  # A: stretchers in front, headers behind
        return Band("S", -t / 2 + w / 2, w), Band("H", t / 2 - l / 2, l)
    return Band("H", -t / 2 + l / 2, l), Band("S", t / 2 - w / 2, w)


def band_pattern(course: int, leaf: int | None, length: float, width: float, joint: float,
                 header_joint: float | None = None) -> bondmod.CoursePattern:
    """The pattern of band ``leaf`` (0 front, 1 back; None: the header band, whose joints are
    all of the course's) of ``course`` (1-based, shift added); ``header_joint`` as in
    :func:`kbts.bond.course_pattern`."""
    l, w, j = length, width, joint
    jh = j if header_joint is None else header_joint
    m = l + j
    a = course % 2 == 1
    element = "H" if leaf is None else ("S" if (leaf == 0) == a else "H")
    if element == "H":
        # type B (front): the first header whole at a stop end; type A (back): a queen closer
        # (w - jh) / 2 first, half a header pitch on (the quarter-brick lap; with jh as
        # kbts.bond.english_header_joint, (w + j) / 2 = m / 4 - (jh - j) / 2)
        return bondmod._pattern(("H",), (w,), jh, (w + j) / 2 if a else (j - jh) / 2)
    return bondmod._pattern(("S",), (l,), j, 3 * m / 4 if a else 0.0)


TOL_FIT = 1.0e-3  # [m] largest change of the header joint that fits the header bands to the wall


def fitted_header_joint(length: float, width: float, header_joint: float, ends, tees) -> float:
    """The header bands' head joint [m] of a run ``length`` long [m] stopped at both ends: the
    joint that makes a whole number of headers fill it exactly (``N w + (N - 1) jh =
    length``), where that is within 1 mm of ``header_joint`` (:func:`kbts.bond.english_header_joint`
    keeps two headers to a stretcher, which leaves the header band up to ``j - jh`` off the
    wall's length and a header a fraction of a millimetre too long where the two grids meet);
    else ``header_joint``."""
    if any(e.kind != "free" for e in ends) or tees:
        return header_joint
    n = int(round((length + header_joint) / (width + header_joint)))
    if n < 2:
        return header_joint
    jh = (length - n * width) / (n - 1)
    return jh if abs(jh - header_joint) <= TOL_FIT and jh > 0 else header_joint


def union_pattern(course: int, length: float, width: float, joint: float,
                  header_joint: float | None = None) -> bondmod.CoursePattern:
    """The pattern that holds every joint of the course: its header band's."""
    return band_pattern(course, None, length, width, joint, header_joint)


def mirror_anchor(far_end: float, joint: float, phase: float) -> float:
    """The grid anchor [m] that lays a band's far stop end at ``far_end`` [m] as the grid
    anchored at ``-joint / 2`` lays its start: joints ``g0 + phase + k p`` mirrored about the
    wall's middle are ``far_end + joint/2 - phase - k p``, i.e. anchor ``far_end + joint/2 -
    2 phase`` (modulo the period)."""
    return far_end + joint / 2 - 2 * phase


def bricks_per_m2(length: float, width: float, height: float, bed: float, joint: float) -> float:
    """Bricks per square metre of wall face laid one and a half bricks thick (see the module
    docstring) [1/m^2]."""
    return 3.0 / (length + joint) / (height + bed)


def wall_is_one_and_half(wall, brick) -> bool:
    """Whether ``wall`` (a :class:`kbts.spec.Wall`) of ``brick`` is laid one and a half bricks thick."""
    return is_one_and_half(wall.bond, wall.thickness, brick.length, brick.width, wall.head_joint)


def corner_offset(through_type_a: bool, length: float, joint: float) -> float:
    """How far in from the partner's outer face [m] a corner sets out the bands' grid, as a
    stop end there would be: 0 when the run passes through the corner in its type-A courses
    (front stretchers), ``3 m / 4`` in its type-B ones (``m = l + j``).

    At a corner of two walls one and a half bricks thick (and for the stem of a T-junction)
    each wall passes through to the other's outer (far) face in alternate courses, with both bands, and stops a joint short of the
    other's inner face in the others (``l + w + 2 j = 1.5 m`` from the outer face). With the
    grid set out from the outer face plus this offset, the stop face lies a quarter brick from
    every perpend of the passing course below and above it, and both bands of the stopped
    course begin with standard units (through A: three-quarter bat and closer at the quoin,
    stopped B: header and half bat; through B: closer and three-quarter bat, stopped A: whole
    stretcher and header)."""
    return 0.0 if through_type_a else 0.75 * (length + joint)


def _bonded_ok(plan, junc, bricks, thick: set, r: int, p: int) -> bool:
    """Runs r and p are both walls one and a half bricks thick of one brick (their L corner or
    T-junction is laid, :func:`corner_offset`)."""
    a = junc.runs[r].walls[0].index
    b = junc.runs[p].walls[0].index
    return a in thick and b in thick and bricks[a].id == bricks[b].id and \
        abs(plan.walls[a].thickness - plan.walls[b].thickness) <= TOL_THICKNESS and \
        abs(plan.walls[a].head_joint - plan.walls[b].head_joint) <= 1e-6


def check_junctions(plan, junc, bricks) -> None:
    """Refuse a junction that involves a wall one and a half bricks thick other than an L
    corner or a T-junction of two such walls of one brick type (:func:`corner_offset`):
    crossings and junctions with other walls are not laid yet, and laid as if the walls were
    free they would put bricks through each other. The error names both walls, the bond and
    the point (code ``bond_junction``)."""
    thick = {i for i, w in enumerate(plan.walls) if wall_is_one_and_half(w, bricks[i])}
    if not thick:
        return

    def names(r: int) -> str:
        return ", ".join(repr(plan.walls[rw.index].id) for rw in junc.runs[r].walls)

    for r, run in enumerate(junc.runs):
        mine = [rw for rw in run.walls if rw.index in thick]
        partners = [(e.partner, e.kind, run.origin + run.u * (0.0 if ei == 0 else run.length))
                    for ei, e in enumerate(run.ends)
                    if e.kind != "free" and not (e.kind in ("corner", "stem") and _bonded_ok(plan, junc, bricks, thick, r, e.partner))]
        partners += [(t.stem, "crossing" if t.crossing else "T-junction", run.origin + run.u * t.s) for t in run.tees
                     if t.crossing or not _bonded_ok(plan, junc, bricks, thick, r, t.stem)]
        for p, kind, pt in partners:
            other = [rw for rw in junc.runs[p].walls if rw.index in thick]
            if not mine and not other:
                continue
            w = plan.walls[(mine or other)[0].index]
            kind = {"corner": "corner", "stem": "T-junction"}.get(kind, kind)
            raise LayoutError(
                f"walls {names(r)} and {names(p)} meet in a {kind} at ({pt[0]:.3f}, {pt[1]:.3f}) m, and wall {w.id!r} "
                f"is English bond one and a half bricks thick ({w.thickness * 1e3:.1f} mm): junctions of that bond "
                "are laid at L corners and T-junctions with another such wall of the same brick only; plan the walls as separate "
                "stopped walls or choose a one-brick wall", code="bond_junction", path=f"walls[{(mine or other)[0].index}].bond")


__all__ = ["check_junctions", "corner_offset", "wall_is_one_and_half", "BOND", "Band", "band_pattern", "bands", "bricks_per_m2", "is_one_and_half", "mirror_anchor",
           "one_and_half_thickness", "union_pattern"]
