"""Masonry bonds: for each course, the periodic sequence of units along the wall.

A bond is described, per course, by a :class:`CoursePattern`: a repeating list of elements
(``"S"`` a stretcher, laid along the wall, ``"H"`` a header, laid across it), each with its
length along the wall [m], the pattern's period [m] and its phase [m] (how far the pattern is
shifted in this course). The head-joint centres of a course are then

    g0 + phase + k * period + c_i,    c_0 = 0,  c_{i+1} = c_i + along_i + j

for every integer k, where ``g0`` is the wall's grid anchor (a head-joint centre, see
:mod:`kbts.layout`) and j the head joint [m]. The piece between two consecutive joint centres
is element i, ``along_i`` long.

Bonds (course 1 is the lowest; "odd" courses are 1, 3, 5, ...):

- ``stretcher``: stretchers; even courses shifted half a brick, so a wall of length
  n*(l+j) - j has n full bricks in odd courses and n-1 full plus two halves in even ones.
- ``stack``: stretchers, no shift (perpends line up by design).
- ``header``: headers; even courses shifted half a header (a quarter brick).
- ``english``: odd courses stretchers, even courses headers shifted a quarter brick; a wall one
  and a half bricks thick is laid in two bands per course instead (:mod:`kbts.bond_bands`).
- ``flemish``: stretcher and header alternating in each course; even courses shifted half a
  period, so each header sits centred on the stretcher below.

Piece kinds by their length along the wall (a brick "fraction f" is f*(l+j) - j long, so two
halves and a joint make a full brick): ``full`` (l), ``three_quarter``, ``half``,
``quarter``, ``header`` (a whole brick laid across) and ``cut`` (anything else). All lengths
in metres.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

BONDS = ("stretcher", "english", "flemish", "header", "stack")
KINDS = ("full", "half", "three_quarter", "quarter", "header", "cut")
KIND_CODE = {k: i for i, k in enumerate(KINDS)}
TOL_KIND = 1.5e-3  # 1.5 mm: a piece within this of a standard length is that kind [m]


@dataclass(frozen=True)
class CoursePattern:
    """The repeating unit sequence of one course.

    elements: "S" (stretcher) or "H" (header) per element; alongs: each element's length
    along the wall [m]; offsets: the joint-centre offsets c_i within a period [m];
    period [m]; phase: this course's shift of the pattern [m]; staggered: whether consecutive
    courses must not share perpends (False only for stack bond).
    """

    elements: tuple[str, ...]
    alongs: tuple[float, ...]
    offsets: tuple[float, ...]
    period: float
    phase: float
    staggered: bool = True
    joint: float = 0.0  # the head joint between this course's units [m]

    @property
    def single(self) -> bool:
        """All elements of one orientation (every bond but Flemish)."""
        return len(set(self.elements)) == 1


def _pattern(elements: tuple[str, ...], alongs: tuple[float, ...], j: float, phase: float,
             staggered: bool = True) -> CoursePattern:
    offsets = [0.0]
    for a in alongs[:-1]:
        offsets.append(offsets[-1] + a + j)
    period = sum(alongs) + j * len(alongs)
    return CoursePattern(elements, alongs, tuple(offsets), period, phase % period, staggered, j)


def english_header_joint(length: float, width: float, joint: float) -> float:
    """The head joint of an English-bond header course that keeps two headers to one
    stretcher: ``2 (w + jh) = l + j``, i.e. ``jh = (l + j) / 2 - w`` [m]. With the nominal
    joint of a modular brick (215 = 2 x 102.5 + 10) it is the stretchers' joint; where the
    stretcher courses' joints are adjusted to fit the wall, the header courses take half the
    adjustment, so their perpends stay a quarter brick from the stretchers' all along the wall
    (one joint for both gave a queen closer every two or three headers off the module)."""
    return (length + joint) / 2 - width


def course_pattern(bond: str, course: int, length: float, width: float, joint: float,
                   header_joint: float | None = None) -> CoursePattern:
    """The pattern of ``course`` (1-based) for ``bond`` with bricks ``length`` x ``width`` [m]
    and head joint ``joint`` [m]; ``header_joint``: the head joint of English bond's header
    courses (None: ``joint``; see :func:`english_header_joint`)."""
    l, w, j = length, width, joint
    odd = course % 2 == 1
    m = l + j
    if bond == "stretcher":
        return _pattern(("S",), (l,), j, 0.0 if odd else m / 2)
    if bond == "stack":
        return _pattern(("S",), (l,), j, 0.0, staggered=False)
    if bond == "header":
        return _pattern(("H",), (w,), j, 0.0 if odd else (w + j) / 2)
    if bond == "english":
        jh = j if header_joint is None else header_joint
        return _pattern(("S",), (l,), j, 0.0) if odd else _pattern(("H",), (w,), jh, m / 4)
    if bond == "flemish":
        p = l + w + 2 * j
        return _pattern(("S", "H"), (l, w), j, 0.0 if odd else p / 2)
    raise ValueError(f"unknown bond {bond!r}")


def grid_joints(pattern: CoursePattern, g0: float, lo: float, hi: float) -> tuple[np.ndarray, np.ndarray]:
    """Joint centres of the pattern in ``[lo, hi]`` (sorted) and, for each, the element index
    of the piece that follows it [m]."""
    p = pattern.period
    base = g0 + pattern.phase
    k0 = int(np.floor((lo - base) / p)) - 1
    k1 = int(np.ceil((hi - base) / p)) + 1
    ks = np.arange(k0, k1 + 1, dtype=float)
    if len(pattern.offsets) == 1:
        g = base + pattern.offsets[0] + ks * p
        el = np.zeros(len(g), dtype=np.int64)
    else:
        offs = np.asarray(pattern.offsets)
        g = (base + ks[:, None] * p + offs[None, :]).ravel()
        el = np.tile(np.arange(len(offs)), len(ks))
    keep = (g >= lo) & (g <= hi)
    return g[keep], el[keep]


def leaves(thickness: float, width: float, collar: float) -> tuple[np.ndarray, float]:
    """Offsets across the wall of the stretcher leaves [m] (0 = centre line) and the collar
    joint between leaves [m]. A half-brick wall has one leaf; a one-brick wall two."""
    n = max(1, int(round((thickness + collar) / (width + collar))))
    if n == 1:
        return np.array([0.0]), 0.0
    gap = (thickness - n * width) / (n - 1)
    offs = -thickness / 2 + width / 2 + np.arange(n) * (width + gap)
    return offs, gap


def fraction_length(f: float, length: float, joint: float) -> float:
    """Length of a brick "fraction" f: f*(l+j) - j [m] (half = (l-j)/2)."""
    return f * (length + joint) - joint


def classify(along: np.ndarray, header: np.ndarray, length: float, width: float, joint: float) -> np.ndarray:
    """Kind codes (indices into :data:`KINDS`) for pieces ``along`` the wall [m];
    ``header`` marks pieces laid across the wall."""
    along = np.asarray(along, dtype=float)
    header = np.asarray(header, dtype=bool)
    kind = np.full(along.shape, KIND_CODE["cut"], dtype=np.int8)
    s = ~header
    for name, f in (("full", 1.0), ("three_quarter", 0.75), ("half", 0.5), ("quarter", 0.25)):
        kind[s & (np.abs(along - fraction_length(f, length, joint)) <= TOL_KIND)] = KIND_CODE[name]
    kind[header & (np.abs(along - width) <= TOL_KIND)] = KIND_CODE["header"]
    # a header-course closer cut lengthwise to a quarter brick (queen closer)
    kind[header & (np.abs(along - (width - joint) / 2) <= TOL_KIND)] = KIND_CODE["quarter"]
    return kind


def min_piece(element: str, length: float, width: float, joint: float, min_cut_fraction: float) -> float:
    """Shortest piece allowed along the wall [m]: ``min_cut_fraction`` of the brick length
    for stretchers; for headers the smaller of that and a queen closer ((w - j) / 2)."""
    m = min_cut_fraction * length
    if element == "H":
        return min(m, (width - joint) / 2)
    return m


def max_piece(element: str, length: float, width: float) -> float:
    """Longest piece along the wall [m]: a whole brick (l for stretchers, w for headers)."""
    return width if element == "H" else length
