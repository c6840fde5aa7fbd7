"""The data model of wall junctions (:mod:`kbts.junctions`): walls as junction finding sees
them, runs of collinear walls, how each run ends, its T-junctions, and the centre lines as
arrays for point queries. Frames: site frame, x, y on the floor [m]; a run's coordinate ``s``
runs along its axis ``u`` from ``origin`` [m], ``n`` is the left normal.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from kbts.skew import SkewEnd

TOL_NODE = 1e-3  # 1 mm: end points closer than this are one junction [m]
TOL_ANGLE = 2e-3  # |cos| below this is perpendicular, above 1 - this is collinear [-]


@dataclass(frozen=True)
class WallGeom:
    """What junction finding needs of a wall. start, end, thickness [m]; key: walls with equal
    keys may be laid as one run; course_key: walls with equal course keys may be bonded;
    z0, z1: its vertical extent [m] (walls whose extents do not overlap never meet)."""

    index: int
    id: str
    start: tuple[float, float]
    end: tuple[float, float]
    thickness: float
    key: tuple
    course_key: tuple
    z0: float = -np.inf
    z1: float = np.inf
    joint: float = 0.01  # head joint: an oblique butt stops this far off the other wall's face [m]
    min_cut: float = 0.0  # the shortest piece of its brick [m] (a short wall between two corners)


def _stacked(a: WallGeom, b: WallGeom) -> bool:
    """True when walls a and b do not overlap vertically (one stands on the other, or apart)."""
    return min(a.z1, b.z1) - max(a.z0, b.z0) <= TOL_NODE


@dataclass(frozen=True)
class RunWall:
    """A wall inside a run: plan index, its interval [s0, s1] in run coordinates [m], and
    whether it points against the run's axis."""

    index: int
    s0: float
    s1: float
    reversed: bool


@dataclass
class RunEnd:
    """How a run ends. kind: "free", "corner" (partner run's end meets it at a right angle) or
    "stem" (it ends against the partner run's side). through_odd: the run passes through the
    junction in odd courses (and stops short in even ones) when True, else the reverse.
    partner_thickness [m]. skew: a free end cut on the skew (an oblique junction), its end line
    in the run's frame (:class:`kbts.skew.SkewEnd`); skew_wall: the plan index of the wall it
    ends against."""

    kind: str = "free"
    partner: int | None = None
    partner_thickness: float = 0.0
    through_odd: bool = True
    skew: SkewEnd | None = None
    skew_wall: int | None = None
    pinned: bool = False  # its through parity is set by a short wall's two ends (kept by later choices)


@dataclass
class Tee:
    """A stem run meeting this run's side at run coordinate ``s`` [m]. The stem passes through
    this run in odd courses when ``stem_through_odd``."""

    s: float
    stem: int
    stem_thickness: float
    stem_through_odd: bool
    crossing: bool = False  # the other run crosses this one (both pass through, in turns)
    english_leaf: int | None = None  # English bond: the leaf on the stem's side, which leaves the gap


@dataclass
class Run:
    """Collinear walls laid as one: axis origin (2,), unit direction u (2,), length [m]."""

    walls: list[RunWall]
    origin: np.ndarray
    u: np.ndarray
    length: float
    thickness: float
    ends: list[RunEnd] = field(default_factory=lambda: [RunEnd(), RunEnd()])
    tees: list[Tee] = field(default_factory=list)

    @property
    def n(self) -> np.ndarray:
        return np.array([-self.u[1], self.u[0]])

    @property
    def yaw(self) -> float:
        return float(np.arctan2(self.u[1], self.u[0]))

    def partners(self) -> set[int]:
        out = {e.partner for e in self.ends if e.partner is not None}
        out.update(t.stem for t in self.tees)
        return out


@dataclass
class Junctions:
    """Runs of a plan and the run of each wall (``wall_run[i]``)."""

    runs: list[Run]
    wall_run: list[int]
    _bonded_to: dict[int, set[int]] | None = field(default=None, init=False, repr=False, compare=False)

    def partners(self, r: int) -> set[int]:
        """Runs bonded to run r (corner partners, stems, and runs it is a stem of).

        The reverse relation is built once on the first call (a scan of every run per call
        made sequencing quadratic in the number of runs); the junctions are complete by then.
        """
        if self._bonded_to is None:
            rev: dict[int, set[int]] = {}
            for q, run in enumerate(self.runs):
                for p in run.partners():
                    rev.setdefault(p, set()).add(q)
            self._bonded_to = rev
        out = set(self.runs[r].partners()) | self._bonded_to.get(r, set())
        out.discard(r)
        return out


def _unit(w: WallGeom) -> np.ndarray:
    d = np.subtract(w.end, w.start)
    return d / np.linalg.norm(d)


@dataclass(frozen=True)
class _Lines:
    """Centre lines of all walls as arrays, for point queries: start a (n, 2) [m], unit
    direction u (n, 2) [-], length (n,) [m], plan index (n,), vertical extent z0, z1 (n,) [m]."""

    a: np.ndarray
    u: np.ndarray
    length: np.ndarray
    index: np.ndarray
    z0: np.ndarray
    z1: np.ndarray

    @classmethod
    def of(cls, walls: list[WallGeom]) -> "_Lines":
        a = np.array([w.start for w in walls], dtype=float).reshape(-1, 2)
        d = np.array([w.end for w in walls], dtype=float).reshape(-1, 2) - a
        length = np.linalg.norm(d, axis=1)
        return cls(a, d / length[:, None], length, np.array([w.index for w in walls], dtype=int),
                   np.array([w.z0 for w in walls], dtype=float), np.array([w.z1 for w in walls], dtype=float))


def _cross2(u, v) -> float:
    """z of the cross product of two plane vectors [m]."""
    return float(u[0] * v[1] - u[1] * v[0])
