"""The wall-plan models of ``wallbuilder/plan@1`` (pydantic, frozen, SI values: metres and
radians) and the format's constants; :mod:`kbts.spec` parses documents into them.

Frames: the site frame, x and y on the floor, z up; a wall runs from ``start`` to ``end`` (its
centre line), ``base_z`` is the underside of its first bed joint; opening ``offset`` is
measured along the wall from ``start`` to the opening's near side, ``sill`` and ``head`` are
heights above ``base_z``.
"""
from __future__ import annotations

import math
from typing import Any, Literal, Optional, Union

from pydantic import BaseModel, ConfigDict, Field, StrictFloat, field_validator

SCHEMA_ID = "wallbuilder/plan@1"
UNITS_SCALE = {"mm": 1e-3, "m": 1.0}  # plan unit -> metres
TOL_LENGTH = 1e-6  # 1 um: slack for mm -> m rounding in geometric comparisons [m]
TOL_THICKNESS = 2e-3  # 2 mm: wall thickness vs brick length/width for bond checks [m]
# Largest magnitude of any coordinate or dimension [m]: 1000 km keeps site coordinates (even
# projected ones) exact on the layout's 1 nm lattice (1e6 m / 1e-9 m < 2**53); beyond it a
# number is a typo or an attack, not a site.
MAX_COORD = 1e6
MAX_TEXT = 200  # characters in a name or id

Bond = Literal["stretcher", "english", "flemish", "header", "stack"]
BONDS: tuple[str, ...] = ("stretcher", "english", "flemish", "header", "stack")
OpeningKind = Literal["door", "window", "opening"]
ReflectorMode = Literal["auto", "given", "off"]
# Numbers are strict: a string such as "750" is an error, not silently a number that escaped
# unit conversion.
Num = StrictFloat
Point2 = tuple[StrictFloat, StrictFloat]  # (x, y) [m]
Point3 = tuple[StrictFloat, StrictFloat, StrictFloat]  # (x, y, z) [m]
Pose2 = tuple[StrictFloat, StrictFloat, StrictFloat]  # (x [m], y [m], yaw [rad])

_WALL_DEFAULTABLE = ("brick", "mortar", "bond", "thickness", "bed_joint", "head_joint", "head_joint_tolerance")
# Fallbacks when neither the wall nor ``defaults`` gives a value [m].
_FALLBACKS: dict[str, Any] = {"bond": "stretcher", "bed_joint": 0.010, "head_joint": 0.010, "head_joint_tolerance": 0.002}

_CONFIG = ConfigDict(frozen=True, extra="forbid", allow_inf_nan=False, populate_by_name=True)
_LEN = "[plan units; metres after loading]"


class Opening(BaseModel):
    """A door, window or plain opening in a wall. Lengths [m]."""

    model_config = _CONFIG

    id: str = Field(min_length=1, max_length=MAX_TEXT)
    kind: OpeningKind = "opening"
    offset: Num = Field(ge=0, description=f"from the wall's start to the opening's near side, along the wall {_LEN}")
    width: Num = Field(gt=0, description=f"clear width along the wall {_LEN}")
    sill: Num = Field(default=0.0, ge=0, description=f"bottom of the opening above base_z (0 for a door) {_LEN}")
    head: Num = Field(gt=0, description=f"top of the opening above base_z {_LEN}")

    @property
    def end(self) -> float:
        """Far side of the opening along the wall, ``offset + width`` [m]."""
        return self.offset + self.width


TieKind = Literal["cavity", "veneer"]


class Ties(BaseModel):
    """How a wall is tied across a cavity (:mod:`kbts.wall_ties`). ``cavity``: it is one leaf of
    a cavity wall whose other leaf is the wall(s) ``to`` of the plan (a leaf cut into collinear
    strips, a gable's, lists each strip it faces); the ties sit in both leaves' bed joints. Give
    it on either leaf (or both, naming each other). ``veneer``: it is a veneer tied to a backing
    that is not masonry of the plan (a timber or steel frame) on its ``side`` (seen from start to
    end), ``cavity`` from its back face to the frame [m]."""

    model_config = _CONFIG

    kind: TieKind = "cavity"
    to: Optional[Union[list[str], str]] = Field(
        default=None, description="cavity: the id, or list of ids, of the other leaf's wall(s) it is tied to")
    cavity: Optional[Num] = Field(default=None, ge=0, description=f"veneer: clear cavity to the frame {_LEN}")
    side: Optional[Literal["left", "right"]] = Field(
        default=None, description="veneer: the side of the backing, seen from start to end")

    @field_validator("to")
    @classmethod
    def _as_list(cls, v):
        """One partner's id is a list of one."""
        return [v] if isinstance(v, str) else v


class Wall(BaseModel):
    """One straight wall, its centre line from ``start`` to ``end``. Lengths [m], angles [rad]."""

    model_config = _CONFIG

    id: str = Field(min_length=1, max_length=MAX_TEXT)
    start: Point2 = Field(description=f"centre line start (x, y) {_LEN}")
    end: Point2 = Field(description=f"centre line end (x, y) {_LEN}")
    base_z: Num = Field(default=0.0, description=f"underside of the first bed joint {_LEN}")
    height: Num = Field(gt=0, description=f"target wall height above base_z {_LEN}")
    thickness: Num = Field(gt=0, description=f"wall thickness {_LEN}")
    bond: Bond
    brick: str = Field(min_length=1, max_length=MAX_TEXT, description="brick type id from the catalogue")
    mortar: str = Field(min_length=1, max_length=MAX_TEXT, description="mortar type id from the catalogue")
    bed_joint: Num = Field(ge=0, description=f"bed joint thickness {_LEN}")
    head_joint: Num = Field(ge=0, description=f"nominal head (perpend) joint {_LEN}")
    head_joint_tolerance: Num = Field(ge=0, description=f"allowed head-joint adjustment either way {_LEN}")
    openings: list[Opening] = Field(default_factory=list)
    ties: Optional[Ties] = Field(default=None, description="wall ties: a cavity wall's leaf or a veneer (kbts.wall_ties)")
    storey: Optional[str] = Field(default=None, max_length=MAX_TEXT, description="building storey (from a CAD import)")
    source: Optional[str] = Field(default=None, max_length=MAX_TEXT,
                                  description="the element it came from (IFC GlobalId, DXF handle)")

    @property
    def length(self) -> float:
        """Length of the centre line, end to end of masonry [m]."""
        return math.hypot(self.end[0] - self.start[0], self.end[1] - self.start[1])

    @property
    def direction(self) -> tuple[float, float]:
        """Unit vector from start to end (site frame); (1, 0) for a zero-length wall."""
        n = self.length
        if n == 0.0:
            return (1.0, 0.0)
        return ((self.end[0] - self.start[0]) / n, (self.end[1] - self.start[1]) / n)

    @property
    def yaw(self) -> float:
        """Heading of the wall about z, ``atan2(dy, dx)`` [rad]."""
        return math.atan2(self.end[1] - self.start[1], self.end[0] - self.start[0])


class Defaults(BaseModel):
    """Values every wall inherits unless it gives its own. Lengths [m]."""

    model_config = _CONFIG

    brick: Optional[str] = Field(default=None, max_length=MAX_TEXT)
    mortar: Optional[str] = Field(default=None, max_length=MAX_TEXT)
    bond: Bond = "stretcher"
    thickness: Optional[Num] = Field(default=None, gt=0, description=_LEN)
    # The defaults are SI (10 mm, 10 mm, 2 mm) whatever the plan's units: given values are in
    # the plan's units, a missing one is 0.010 / 0.010 / 0.002 m.
    bed_joint: Num = Field(default=0.010, ge=0, description=f"{_LEN}; default 10 mm in any units")
    head_joint: Num = Field(default=0.010, ge=0, description=f"{_LEN}; default 10 mm in any units")
    head_joint_tolerance: Num = Field(default=0.002, ge=0, description=f"{_LEN}; default 2 mm in any units")


class Obstacle(BaseModel):
    """Something on site the vehicle must drive around (container, skip, scaffold). [m]"""

    model_config = _CONFIG

    id: str = Field(min_length=1, max_length=MAX_TEXT)
    polygon: list[Point2] = Field(min_length=3, description=f"footprint corners (x, y) {_LEN}")
    height: Num = Field(gt=0, description=_LEN)


class Floor(BaseModel):
    """The floor the vehicle stands on while it builds these walls (an upper storey's slab), in
    the site frame [m]: ``z`` its level (the platform's wheels stand there; the site's ground is
    z = 0), ``outline`` the polygon the vehicle must stay inside on it (the slab's edge; None:
    the outer hull of the walls, :mod:`kbts.site_floor`). Obstacles and reflectors stand on it."""

    model_config = _CONFIG

    z: Num = Field(description=f"level of the floor the vehicle stands on {_LEN}")
    outline: Optional[list[Point2]] = Field(default=None, min_length=3,
                                            description=f"the floor's edge (x, y), the vehicle stays inside {_LEN}")


class Site(BaseModel):
    """The site around the walls: boundary, laser reflectors, vehicle start, obstacles, and the
    floor the vehicle stands on (None: the site's ground, z = 0). [m, rad]"""

    model_config = _CONFIG

    boundary: Optional[list[Point2]] = Field(default=None, min_length=3, description=f"site polygon (x, y) {_LEN}")
    reflectors: list[Point3] | ReflectorMode = Field(
        default_factory=list,
        description=f"laser reflectors (x, y, z) {_LEN}; or, with none set up yet, how the site planner treats "
                    "localisation: 'auto' (propose reflector posts so that every stop localises), 'given' or 'off' "
                    "(as the site option reflectors, which overrides it when a job or the CLI gives it)")
    start: Optional[Pose2] = Field(default=None, description=f"vehicle start (x, y {_LEN}, yaw [rad])")
    obstacles: list[Obstacle] = Field(default_factory=list)
    floor: Optional[Floor] = Field(default=None, description="the floor the vehicle stands on (none: the ground, z = 0)")

    @property
    def reflector_points(self) -> list:
        """The reflectors set up on the site, (x, y, z) [m] (none when ``reflectors`` names a mode)."""
        return [] if isinstance(self.reflectors, str) else self.reflectors

    @property
    def reflector_mode(self) -> str | None:
        """The localisation mode the plan names in ``reflectors`` ("auto", "given", "off"), or None."""
        return self.reflectors if isinstance(self.reflectors, str) else None


class PalletSpec(BaseModel):
    """A brick pallet placed by the engineer. position [m], yaw [rad]."""

    model_config = _CONFIG

    id: str = Field(min_length=1, max_length=MAX_TEXT)
    position: Point2 = Field(description=f"pallet centre (x, y) {_LEN}")
    yaw: Num = Field(default=0.0, description="[rad]")
    type: str = Field(min_length=1, max_length=MAX_TEXT, description="pallet type id from the catalogue")
    brick: str = Field(min_length=1, max_length=MAX_TEXT, description="brick type id on this pallet")


class WallPlan(BaseModel):
    """A validated wall plan in SI units. ``units`` records the document's original unit."""

    model_config = _CONFIG

    schema_: Literal["wallbuilder/plan@1"] = Field(default=SCHEMA_ID, alias="schema")
    name: str = Field(default="", max_length=MAX_TEXT)
    units: Literal["mm", "m"]
    defaults: Defaults = Field(default_factory=Defaults)
    site: Site = Field(default_factory=Site)
    walls: list[Wall] = Field(min_length=1)
    pallets: Literal["auto"] | list[PalletSpec] = "auto"

    def wall(self, wall_id: str) -> Wall:
        """The wall with this id (``KeyError`` if none)."""
        for w in self.walls:
            if w.id == wall_id:
                return w
        raise KeyError(wall_id)

