"""The application program: what the robot does, task by task (issue 4 §7; the paper's KBTS).

:func:`build_program` returns a typed, frozen :class:`Program`. For every station in order:
:class:`Drive` (the route to it, when it moves), :class:`Localize` (the laser reflectors it
will see, the expected geometry and the number of sweeps to average), :class:`Level` (the
levelling target); then for every brick laid from it, in the station's laying order
(:mod:`kbts.program_order`: every brick after what it rests on, the swings clear of the courses
built; ``brick_order`` in the output names the rule): :class:`Pick` (pallet,
slot, pick pose), :class:`MortarPass` and :class:`Place` (the brick's pose), each carrying the
:class:`ParameterSet` resolved from the technology rules. A lintel is set (:class:`SetLintel`,
by the crew: the gripper is sized for bricks) right after the last of the bricks it rests on,
so that every task comes after everything it rests on (issue 15, defect 1). A wall tie of a
cavity wall or veneer (:class:`SetTie`, by the crew) is set right after the bricks under it in
the first of its leaves to reach it, so it lies in that bed joint before the next course.

Each :class:`ParameterSet` holds the rules' :class:`kbts.catalog.rules.TechnologyParameters` and the
:class:`motion.pickplace.CycleParams` they give (:func:`cycle_params`): the simulator runs the
brick cycle from these, so editing a rule changes the robot, and never reads the rules
itself. ``Program.to_json()`` gives the plan output's ``program`` and ``parameter_sets``:
every motion parameter carries the id of the rule that set it (``{"value", "unit", "rule",
"via"}``), so a site engineer sees why the robot moves as it does and changes a rule, not the
code. The program also carries what the executor needs of the site (:class:`SiteScene`,
:class:`PalletLoad`): the simulator needs neither the plan, the layout nor the catalogue.

Localisation: the laser sweeps a horizontal plane at its mount height; reflectors are taken to
reach that plane (posts), and a wall or pallet taller than the plane blocks the beam. The robot
stands still for ``LOCALIZE_TIME`` [s] and stacks every sweep into one fit.

The rules are resolved by :func:`kbts.catalog.rules.resolve_rules`, cached per brick type and
mortar. Units: SI (m, m/s, m/s^2, N, s, rad); poses (x, y, z, yaw) in the site frame.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from typing import Sequence, Union

import numpy as np

from kbts.program_params import (CYCLE_OPTIONAL, CYCLE_RULE_PARAMS, CYCLE_TRAJECTORIES, MORTAR_PARAMS,  # noqa: F401
                                 PICK_PARAMS, PLACE_PARAMS, TRANSFER_METHOD, ParameterSet, ParameterSets,
                                 cycle_params, cycle_params_of, task_parameters)  # (re-exported)
from kbts.station_work import station_mount, station_work, work_of  # noqa: F401 (station_*: re-exported)
from motion.localization import Occluder, gdop, laser_position, visible_reflectors
from motion.route import Route

LOCALIZE_TIME = 2.0  # [s] standing still at a stop for the auto-locating procedure

# ----------------------------------------------------------------------------- tasks
@dataclass(frozen=True)
class Drive:
    """Drive the ``route`` (:class:`motion.route.Route`: steer to each segment's heading, then
    drive; turn on the spot) to station ``station`` at ``goal`` (x, y, yaw) [m, rad]."""

    station: str
    route: Route
    goal: tuple[float, float, float]
    task = "drive"

    def to_json(self) -> dict:
        r = self.route
        return {"station": self.station, "task": "drive", "from": r.from_id, "length": r.length,
                "segments": len(r.segments), "turns": len(r.rotations),
                "mode": "steer wheels to each segment's heading, then drive; turn on the spot"}


@dataclass(frozen=True)
class Localize:
    """Locate the platform at station ``station`` (planned stop ``pose`` (x, y, yaw) [m, rad])
    from the laser ranges to ``reflectors`` (indices into the site's), averaging ``sweeps``
    sweeps; ``gdop`` and ``expected_position_std_m`` [m] the expected geometry and accuracy;
    ``ok`` False (``why``) when it cannot localise there."""

    station: str
    pose: tuple[float, float, float]
    reflectors: tuple[int, ...]
    sweeps: int
    ok: bool
    gdop: float | None = None
    expected_position_std_m: float | None = None
    why: str | None = None
    task = "localize"

    def to_json(self) -> dict:
        d = {"station": self.station, "task": "localize", "reflectors": list(self.reflectors), "gdop": self.gdop,
             "ok": self.ok}
        if len(self.reflectors) >= 3:
            d["sweeps"] = self.sweeps
            d["expected_position_std_m"] = self.expected_position_std_m
        if self.why is not None:
            d["why"] = self.why
        return d


@dataclass(frozen=True)
class Level:
    """Level the platform to ``tolerance_rad`` within strokes [``stroke_min_m``, ``stroke_max_m``]."""

    station: str
    tolerance_rad: float
    stroke_min_m: float
    stroke_max_m: float
    task = "level"

    def to_json(self) -> dict:
        return {"station": self.station, "task": "level", "tolerance_rad": self.tolerance_rad,
                "stroke_min_m": self.stroke_min_m, "stroke_max_m": self.stroke_max_m}


@dataclass(frozen=True)
class Pick:
    """Pick brick ``brick`` from slot ``slot`` of pallet ``pallet`` at ``pose`` (the brick's
    centre, site frame)."""

    station: str
    brick: str
    pallet: str
    slot: int
    pose: Pose
    parameters: ParameterSet
    task = "pick"

    def to_json(self) -> dict:
        return {"station": self.station, "task": "pick", "brick": self.brick, "pallet": self.pallet,
                "slot": self.slot, "pose": list(self.pose), "parameters": f"{self.parameters.key}#pick"}


@dataclass(frozen=True)
class MortarPass:
    """Pass the held brick's bed face over the mortar applicator, clamped on the deck mount
    ``applicator`` names (:class:`kbts.applicator.MountChoice`: the mount, its pose in the arm
    base frame and the rule that chose it; None: the cycle parameters' ``mortar_station``)."""

    station: str
    brick: str
    mortar: str
    parameters: ParameterSet
    applicator: object = None  # kbts.applicator.MountChoice | None
    task = "mortar"

    def to_json(self) -> dict:
        d = {"station": self.station, "task": "mortar", "brick": self.brick, "mortar": self.mortar,
             "parameters": f"{self.parameters.key}#mortar_pass"}
        if self.applicator is not None:
            d["applicator"] = {"mount": self.applicator.name, "rule": self.applicator.rule}
        return d


@dataclass(frozen=True)
class Place:
    """Place brick ``brick`` (catalogue type ``brick_type``; the piece's ``size`` (length,
    width, height) [m] and ``mass`` [kg] as cut, :func:`piece`: what the simulator grips and
    lays) at ``pose`` (its centre, site frame)."""

    station: str
    brick: str
    brick_type: str
    pose: Pose
    size: tuple[float, float, float]
    mass: float
    parameters: ParameterSet
    task = "place"

    def to_json(self) -> dict:
        return {"station": self.station, "task": "place", "brick": self.brick, "pose": list(self.pose),
                "parameters": f"{self.parameters.key}#place"}


@dataclass(frozen=True)
class SetLintel:
    """The crew sets lintel ``lintel`` (``size`` (length, width, height) [m], ``mass`` [kg]) at
    ``pose``; it rests on the bricks ``supports`` (ids), all placed before this task."""

    station: str
    lintel: str
    pose: Pose
    size: tuple[float, float, float]
    mass: float
    supports: tuple[str, ...]
    by: str = "crew"
    task = "set_lintel"

    def to_json(self) -> dict:
        return {"station": self.station, "task": "set_lintel", "lintel": self.lintel, "by": self.by,
                "pose": list(self.pose), "mass": self.mass}


@dataclass(frozen=True)
class SetTie:
    """The crew sets wall tie ``tie`` (:mod:`kbts.wall_ties`) at ``pose`` (its middle, yaw across
    the cavity) in the bed joint on ``course`` of ``walls`` (per leaf), right after the bricks
    under it in the first leaf to reach it (``supports``, ids) and before any brick over it."""

    station: str
    tie: str
    pose: Pose
    walls: tuple[str, ...]
    courses: tuple[int, ...]
    supports: tuple[str, ...]
    length: float | None
    by: str = "crew"
    task = "set_tie"

    def to_json(self) -> dict:
        return {"station": self.station, "task": "set_tie", "tie": self.tie, "by": self.by, "pose": list(self.pose),
                "walls": list(self.walls), "courses": list(self.courses), "length": self.length}


Task = Union[Drive, Localize, Level, Pick, MortarPass, Place, SetLintel, SetTie]


# ----------------------------------------------------------------------------- the site
@dataclass(frozen=True, eq=False)
class PalletLoad:
    """A pallet as delivered: deck ``deck`` (length, width, height) [m] at (x, y, yaw); its
    ``slots`` (capacity, 4) brick centre poses (x, y, z, yaw) in the site frame, slot 0 taken
    first; bricks of type ``brick`` of ``brick_size`` (length, width, height) [m]."""

    id: str
    x: float
    y: float
    yaw: float
    deck: tuple[float, float, float]
    brick: str
    brick_size: tuple[float, float, float]
    slots: np.ndarray


@dataclass(frozen=True, eq=False)
class SiteScene:
    """What the robot's world holds besides the walls: laser ``reflectors`` (N, 3) [m],
    ``obstacles`` ((polygon (K, 2), height) [m]), the site ``boundary`` (K, 2) or None, and the
    vehicle's ``start`` (x, y, yaw) or None (it starts at the first station), and ``floor_z`` [m]
    the level of the floor it stands on (obstacles stand on it, their height above it)."""

    reflectors: np.ndarray
    obstacles: tuple[tuple[tuple[tuple[float, float], ...], float], ...] = ()
    boundary: np.ndarray | None = None
    start: tuple[float, float, float] | None = None
    floor_z: float = 0.0  # [m] level of the floor the vehicle stands on (kbts.site_floor; 0: the ground)


@dataclass(frozen=True, eq=False)
class Program:
    """The robot's application program: ``tasks`` in execution order, the ``pallets``
    delivered, the ``site`` scene, the ``parameter_sets`` the tasks share (key -> set; not to be
    mutated) and the ``warnings`` of generating it."""

    tasks: tuple[Task, ...]
    pallets: tuple[PalletLoad, ...]
    site: SiteScene
    parameter_sets: dict = field(default_factory=dict)
    warnings: tuple[str, ...] = ()
    applicators: tuple[dict, ...] = ()  # per station: the mortar applicator mount and the rule that chose it
    orders: tuple[dict, ...] = ()  # per station: the rule that ordered its bricks (kbts.program_order)


    @cached_property
    def _by_station(self) -> dict[str, tuple[Task, ...]]:
        out: dict[str, list[Task]] = {}
        for t in self.tasks:
            out.setdefault(t.station, []).append(t)
        return {k: tuple(v) for k, v in out.items()}

    @property
    def stations(self) -> list[str]:
        """Station ids in program order."""
        return list(self._by_station)

    @property
    def bricks(self) -> list[str]:
        """Brick ids in placing order."""
        return [t.brick for t in self.tasks if isinstance(t, Place)]

    def of_station(self, station: str) -> tuple[Task, ...]:
        """The tasks of station ``station``, in order."""
        return self._by_station.get(station, ())

    def to_json(self) -> dict:
        """The plan output's ``program`` (task list) and ``parameter_sets``."""
        return {"program": [t.to_json() for t in self.tasks],
                "parameter_sets": {k: s.to_json() for k, s in self.parameter_sets.items()},
                **({"mortar_applicator": list(self.applicators)} if self.applicators else {}),
                **({"brick_order": list(self.orders)} if self.orders else {})}


# ----------------------------------------------------------------------------- generation
def localization_check(reflectors: np.ndarray, pose: Sequence[float], laser, occluders: Sequence[Occluder],
                       floor_z: float = 0.0) -> dict:
    """Which reflectors the laser will see from a station pose, and the geometry (GDOP); the
    vehicle on the floor at ``floor_z`` [m] (its laser's mount raised by it)."""
    refl = np.asarray(reflectors, float).reshape(-1, 3) if len(reflectors) else np.zeros((0, 3))
    mount = (float(laser.mount[0]), float(laser.mount[1]), float(laser.mount[2]) + float(floor_z))
    sweeps = max(1, int(round(LOCALIZE_TIME * laser.scan_rate)))
    if len(refl) == 0:
        return {"reflectors": [], "gdop": None, "ok": False, "why": "the plan gives no reflectors", "sweeps": sweeps}
    sweep = np.c_[refl[:, :2], np.full(len(refl), mount[2])]  # the beam plane
    vis = visible_reflectors(pose, sweep, mount, occluders, laser.max_range)
    idx = np.flatnonzero(vis).tolist()
    out = {"reflectors": idx, "gdop": None, "ok": len(idx) >= 3, "sweeps": sweeps}
    if len(idx) >= 3:
        g = gdop(laser_position(pose, mount), refl[idx])
        out["gdop"] = g if math.isfinite(g) else None
        out["expected_position_std_m"] = (laser.range_noise_std * g / math.sqrt(sweeps)
                                          if math.isfinite(g) else None)
        out["ok"] = math.isfinite(g)
    else:
        out["why"] = f"only {len(idx)} reflector(s) visible"
    return out


def _occluders_at(plan, layout, site_plan, laid: np.ndarray, k: int, order: dict,
                  brick_h: dict | None = None) -> list[Occluder]:
    """What can block the laser at stop k (on arrival): the walls as built so far (their built
    height) and the pallets on site then (deck plus full stack height of their brick,
    ``brick_h``: type -> height [m], as the pallets were placed by, kbts.site_pallets; 65 mm
    for a type not given)."""
    from kbts.site_world import built_walls
    from kbts.stack import full_stack_height

    out = [Occluder(o.id, o.polygon, o.height) for o in built_walls(plan, layout, laid, margin=0.0)]
    for p in site_plan.pallets:
        first, last = site_plan.pallet_life.get(p.id, (None, None))
        if first is None or not (order[first] <= k <= order[last]):
            continue
        out.append(Occluder(p.id, p.footprint(), p.z + full_stack_height(p.type, (brick_h or {}).get(p.brick, 0.065))))
    return out


def _pallets(site_plan, catalog) -> tuple[PalletLoad, ...]:
    from kbts.stack import slot_poses

    out = []
    for p in site_plan.pallets:
        bt = catalog.brick(p.brick)
        pt = p.type
        out.append(PalletLoad(p.id, float(p.x), float(p.y), float(p.yaw), (pt.length, pt.width, pt.height), p.brick,
                              (bt.length, bt.width, bt.height), slot_poses(p, bt.height, np.arange(p.capacity))))
    return tuple(out)


def _scene(plan, site_plan) -> SiteScene:
    """The site as the robot meets it. Reflectors: those the site plan checked its stops
    against (the plan's, then the posts it proposed for the crew to set up:
    ``SitePlan.reflectors``), so the program's and the simulator's localisation see what the
    planner validated; the plan's own when the site plan did not check localisation."""
    s = plan.site
    checked = getattr(site_plan, "reflectors", None)
    if checked is not None:
        refl = np.asarray(checked, float).reshape(-1, 3)
    else:
        refl = np.asarray(s.reflector_points, float).reshape(-1, 3) if s.reflector_points else np.zeros((0, 3))
    obstacles = tuple((tuple((float(x), float(y)) for x, y in o.polygon), float(o.height)) for o in (s.obstacles or []))
    boundary = np.asarray(s.boundary, float) if s.boundary else None
    start = tuple(float(v) for v in site_plan.start) if site_plan.start is not None else None
    from kbts.site_floor import floor_level

    return SiteScene(refl, obstacles, boundary, start, floor_level(plan))


def lintel_positions(station_bricks: Sequence[str], lintels: Sequence, brick_ids: np.ndarray) -> dict[int, list]:
    """Where each of a station's lintels goes among its bricks: position p (set after the p-th
    brick of ``station_bricks``, 0 = before the first) -> lintels, in the order given. A lintel
    goes right after the last of its supports laid here (at 0 when all were laid before)."""
    pos = {bid: k for k, bid in enumerate(station_bricks)}
    out: dict[int, list] = {}
    for lt in lintels:
        at = max((pos[str(brick_ids[i])] + 1 for i in lt.supports if str(brick_ids[i]) in pos), default=0)
        out.setdefault(at, []).append(lt)
    return out


def _ties_by_brick(layout) -> dict:
    """Brick id -> [(tie, leaf, count left)] of the wall ties (:mod:`kbts.wall_ties`) whose
    bricks under them include it, with a shared countdown per tie and leaf."""
    out: dict[str, list] = {}
    for t in getattr(layout, "ties", ()):
        state = {"set": False, "left": [len(u) for u in t.under]}
        for k, under in enumerate(t.under):
            for bid in under:
                out.setdefault(bid, []).append((t, k, state))
    return out


def _set_ties(tasks: list, station: str, tie_at: dict, bid: str) -> None:
    """After brick ``bid``: each tie whose bricks under it in one leaf are now all laid is set
    (once), before the next course covers it."""
    for t, k, state in tie_at.get(bid, ()):
        state["left"][k] -= 1
        if state["left"][k] == 0 and not state["set"]:
            state["set"] = True
            tasks.append(SetTie(station, t.id, (t.x, t.y, t.z, t.yaw), t.walls, t.courses, t.under[k], t.length))


def build_program(plan, layout, site_plan, catalog, robot) -> Program:
    """The :class:`Program` for a planned site (:class:`kbts.site.SitePlan`).

    Raises :class:`kbts.errors.RuleError` when the rules give no parameters for a brick type
    and mortar, or ask for a trajectory type the brick cycle does not run."""
    from kbts.site_floor import floor_level, plan_on_floor

    floor = getattr(site_plan, "floor", None)
    plan = plan_on_floor(plan, floor)  # the vehicle's floor (kbts.site_floor), as the site was planned on
    robot = robot.on_floor(floor_level(plan)) if floor_level(plan) else robot
    b = layout.bricks
    walls = {w.id: w for w in plan.walls}
    params_of = ParameterSets(catalog, plan, layout)
    picks = {p.brick_index: p for p in site_plan.picks}
    routes = {r.to_id: r for r in site_plan.routes}
    scene = _scene(plan, site_plan)
    laser = robot.sensors.laser
    order = {st.id: k for k, st in enumerate(site_plan.stations)}
    laid = np.zeros(len(b), bool)
    floor_z = float(robot.platform.floor_z)  # the vehicle's floor: its laser and the obstacles stand on it
    obstacles = [Occluder(o.id, np.asarray(o.polygon, float), floor_z + o.height) for o in plan.site.obstacles]
    index_of = {str(bid): i for i, bid in enumerate(b.id)}
    tasks: list[Task] = []
    warnings: list[str] = []
    lintels = {lt.id: lt for lt in layout.lintels}
    tie_at = _ties_by_brick(layout)
    brick_h = {p.brick: catalog.brick(p.brick).height for p in site_plan.pallets}  # the stacks' heights
    applicators: list[dict] = []
    orders: list[dict] = []
    for k, st in enumerate(site_plan.stations):
        pose = (st.x, st.y, st.yaw)
        occluders = obstacles + _occluders_at(plan, layout, site_plan, laid, k, order, brick_h)
        if st.id in routes:
            tasks.append(Drive(st.id, routes[st.id], pose))
        loc = localization_check(scene.reflectors, pose, laser, occluders, floor_z)
        if not loc["ok"]:
            warnings.append(f"station {st.id}: localisation not possible ({loc.get('why', 'poor geometry')})")
        tasks.append(Localize(st.id, pose, tuple(loc["reflectors"]), loc["sweeps"], loc["ok"], loc["gdop"],
                              loc.get("expected_position_std_m"), loc.get("why")))
        tasks.append(Level(st.id, robot.leveling.tolerance, robot.leveling.stroke_min, robot.leveling.stroke_max))
        work = work_of(site_plan, st, robot, layout, picks, params_of, index_of)
        mount, so = work.mount, work.order
        laying = [str(b.id[i]) for i in so.bricks]
        lintel_at = lintel_positions(laying, [lintels[lid] for lid in st.lintels], b.id)

        def set_lintels(at: int) -> None:
            for lt in lintel_at.get(at, []):
                tasks.append(SetLintel(st.id, lt.id, (lt.x, lt.y, lt.z, lt.yaw), (lt.length, lt.width, lt.height),
                                       lt.mass, tuple(str(b.id[i]) for i in lt.supports)))

        set_lintels(0)
        if mount is not None:
            applicators.append({"station": st.id, **mount.to_json()})
        if st.bricks:
            orders.append({"station": st.id, **so.to_json()})
        for n, (bid, pk) in enumerate(zip(laying, so.picks), start=1):
            i = index_of[bid]
            wall = walls[str(b.wall[i])]
            brick = str(b.brick[i])
            ps = params_of(i)
            size, mass = piece(b, i, catalog.brick(brick))
            tasks.append(Pick(st.id, bid, pk.pallet, int(pk.slot), tuple(float(v) for v in pk.pick_pose), ps))
            tasks.append(MortarPass(st.id, bid, wall.mortar, ps, mount))
            tasks.append(Place(st.id, bid, brick, (float(b.x[i]), float(b.y[i]), float(b.z[i]), float(b.yaw[i])),
                               size, mass, ps))
            laid[i] = True
            set_lintels(n)
            _set_ties(tasks, st.id, tie_at, bid)
    return Program(tuple(tasks), _pallets(site_plan, catalog), scene, params_of.sets, tuple(warnings),
                   tuple(applicators), tuple(orders))


SAME_SIZE = 1e-9  # [m] a piece's side within this of the catalogue unit's is the unit's (not cut)


def piece(bricks, i: int, unit) -> tuple[tuple[float, float, float], float]:
    """(size (length, width, height) [m], mass [kg]) of the piece laid as row ``i`` of the
    layout's ``bricks`` (:class:`kbts.layout_model.BrickTable`) from catalogue unit ``unit``: its
    own length, its width (its extent across that length: ``along + across - length``) and its
    height as the layout cut it (a half, a closer, a unit cut to height in a levelling course),
    its mass the unit's scaled by the volume kept. A whole unit is the catalogue's, exactly."""
    length = float(bricks.length[i])
    width = float(bricks.along[i]) + float(bricks.across[i]) - length
    height = float(bricks.height[i])
    size = tuple(c if abs(v - c) <= SAME_SIZE else v
                 for v, c in ((length, unit.length), (width, unit.width), (height, unit.height)))
    if size == (unit.length, unit.width, unit.height):
        return size, float(unit.mass)
    return size, float(unit.mass) * (size[0] * size[1] * size[2]) / (unit.length * unit.width * unit.height)
