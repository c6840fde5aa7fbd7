"""Executing a wall plan in the simulation: the ``wallbuilder/simulation@1`` document.

:func:`simulate_plan` (and :func:`run_simulation`, which also returns the time series for
plots, the 25 Hz trace and the rendered frames) does what issue 5 section 4 describes:

1. lay the plan out (:func:`kbts.layout.layout_plan`) and plan the site: the pipeline's output
   (``kbts.pipeline.plan_site``) when it carries stations, pallets and the program; else the
   site planner itself (:func:`kbts.site.plan_site_work`). When neither is available the run
   says so in ``warnings`` and uses the fallback of :func:`_fallback_site` (one stop per
   stretch of wall, pallets beside it; documented there);
2. build the MuJoCo model (:mod:`sim.model`) with the reflectors, obstacles and the pallets
   loaded with bricks, and the plant (:mod:`sim.plant`); the control core
   (:class:`motion.control.MotionController`) runs at the servo period (1 kHz) throughout;
3. home every axis group (breakpoint moves to the limit switches);
4. per station: drive the route (steer, then drive each segment; turn on the spot), park,
   take the floor's local tilt, localise from the simulated laser ranges
   (:func:`motion.localization.localize`), drive corrections until the stop is within the
   platform's stop tolerance of the planned pose (wheel slip and drift leave it up to ~1 % of
   the route off; the site planner keeps that much reach in hand), level
   (:func:`motion.leveling.level_strokes` from the inclinometers), then per brick: the tool
   poses from the measured pose, the brick cycle (:func:`motion.pickplace.brick_cycle`: pick,
   mortar pass, place, release) loaded into the arm group as a trajectory; grasp and release
   happen at the cycle's grip and release phases; placed bricks become static geometry
   (:meth:`sim.model.SimModel.place_static`);
5. measure: each released brick's pose against the plan (site frame: includes localisation
   and levelling), the arm's positioning error at each placement (the tool's true pose in the
   arm base frame against the commanded place pose: what the paper's 0.2 mm means), the worst
   deviation of the tool point from the ideal line on the linear Cartesian phases (sampled
   every ``path_sample_ticks`` servo ticks; the paper's 1 mm), cycle times. ``wall_time_s``
   and ``realtime_factor`` are those of the simulation loop (homing, stations, bricks: the
   control core at 1 kHz); the layout, site planning and model building before it are
   ``planning_wall_time_s`` (``total_wall_time_s`` = both); ``loop_cpu_time_s`` and
   ``cpu_realtime_factor`` are the loop's on this thread's CPU time (a shared, loaded machine
   inflates wall time, not CPU time). ``servo_ticks`` counts the 1 kHz ticks, ``compiled_ticks``
   those of them the compiled kernel ran (:mod:`motion.control.fast`; the rest, the settling at
   the end of moves, the switch events of homing and fault handling, ran in Python).

Faults (:class:`FaultSpec`, issue 5 section 5) are injected by options: ``jam`` (an axis seizes
at a brick: following error, the group stops, the run ends reporting what was built),
``lost_reflector`` (a reflector disappears before a station: localisation refuses, the
station's bricks are skipped and reported), ``estop`` (an emergency stop in the middle of a
brick's move: latched stop; the run checks that nothing moves until reset, then resets and
carries on with the next brick). No fault raises out of the run.
"""
from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field
from typing import Any, Sequence

import mujoco
import numpy as np

from motion.arm import Arm
from motion.control import MotionController, control_spec_from_robot
from motion.errors import MotionError, UnreachableError, WallbuilderError
from motion.progress import Cancel, Progress, check_cancel, report
from sim.errors import SimError, SimOptionsError
from sim.model import PalletScene, Scene, build_model
from sim.plant import MujocoPlant

log = logging.getLogger(__name__)

SCHEMA = "wallbuilder/simulation@1"
TRACE_SCHEMA = "wallbuilder/trace@1"
TRACE_RATE = 25.0  # [Hz] of simulated time
FAULT_KINDS = ("jam", "lost_reflector", "estop")
LOCALISE_TIME = 2.0  # [s] standing still for the auto-locating procedure (every laser sweep used)
FINE_POSITION_TRIES = 4  # corrections a stop may take to come within the platform's stop tolerance


# ----------------------------------------------------------------------------- options
@dataclass(frozen=True)
class FaultSpec:
    """One injected fault. ``kind``: ``jam`` (``axis``, at the start of brick number
    ``brick`` of the run, after ``at`` [s] of its cycle), ``lost_reflector`` (``reflector``
    index, before station ``station`` (id) or from the start), ``estop`` (at brick ``brick``,
    after ``at`` [s] of its cycle; ``hold`` [s] verified still before the reset)."""

    kind: str
    axis: str | None = None
    brick: int = 0
    at: float = 1.0
    reflector: int = 0
    station: str | None = None
    hold: float = 1.0

    def validate(self) -> None:
        if self.kind not in FAULT_KINDS:
            raise SimOptionsError(f"unknown fault kind {self.kind!r} (have {FAULT_KINDS})", path="faults.kind")
        if self.kind == "jam" and not self.axis:
            raise SimOptionsError("a jam fault names the axis", path="faults.axis")
        if self.at < 0 or self.hold < 0:
            raise SimOptionsError("fault times must be >= 0", path="faults.at")

    @classmethod
    def parse(cls, text: str) -> "FaultSpec":
        """From the CLI form ``kind[:key=value,...]``, e.g. ``jam:axis=d3,brick=2,at=3.5``."""
        kind, _, rest = text.partition(":")
        kw: dict[str, Any] = {}
        for item in filter(None, rest.split(",")):
            k, _, v = item.partition("=")
            k = k.strip()
            if k in ("brick", "reflector"):
                kw[k] = int(v)
            elif k in ("at", "hold"):
                kw[k] = float(v)
            elif k in ("axis", "station"):
                kw[k] = v.strip()
            else:
                raise SimOptionsError(f"unknown fault field {k!r} in {text!r}", path="faults")
        f = cls(kind.strip(), **kw)
        f.validate()
        return f


@dataclass(frozen=True)
class SimOptions:
    """Simulation options. ``drive``: ``keb`` | ``ls600`` for every axis, or None for the
    description's per-axis presets. ``range_noise`` / ``bearing_noise`` [m, rad] override the
    laser's. ``floor_tilt`` [rad]: the largest local floor tilt at a stop (seeded per station).
    ``slip`` [-]: mean wheel slip. ``max_bricks``: simulate only the first n bricks of the build
    (None: all); ``bricks_per_station``: only the first n of every station (a quick tour of the
    whole site). ``trace``: record the 25 Hz trace. ``series``: record the control series for
    plots (every ``series_decimate`` ticks, in at most 200,000 rows: a longer job is thinned to a
    coarser uniform rate after its first 50,000 rows; ``series["full_rate_rows"]`` says how many
    lead at the full rate). ``render_every``: a frame every n bricks (with a
    renderer). ``params``: :class:`motion.pickplace.CycleParams` overrides."""

    drive: str | None = None
    seed: int = 0
    range_noise: float | None = None
    bearing_noise: float | None = None
    floor_tilt: float = 0.003
    slip: float = 0.01
    max_bricks: int | None = None
    bricks_per_station: int | None = None
    faults: tuple[FaultSpec, ...] = ()
    trace: bool = False
    series: bool = False
    series_decimate: int = 10
    render_every: int = 0
    render_size: tuple[int, int] = (480, 640)
    path_sample_ticks: int = 10
    encoder_offsets: bool = True
    home: bool = True
    params: dict = field(default_factory=dict)

    def validate(self, robot) -> None:
        if self.drive is not None and self.drive not in robot.drives:
            raise SimOptionsError(f"unknown drive preset {self.drive!r} (have {sorted(robot.drives)})",
                                  path="drive")
        if self.max_bricks is not None and self.max_bricks < 0:
            raise SimOptionsError("max_bricks must be >= 0", path="max_bricks")
        if self.path_sample_ticks < 1 or self.series_decimate < 1:
            raise SimOptionsError("sampling intervals must be >= 1 tick", path="path_sample_ticks")
        for f in self.faults:
            f.validate()


@dataclass
class SimResult:
    """Everything a run produced: the document, and for plots/trace/render the extras."""

    document: dict
    series: dict | None = None
    trace: dict | None = None
    frames: list = field(default_factory=list)
    sim: Any = None


# ----------------------------------------------------------------------------- site input
@dataclass
class _SiteInput:
    stations: list[dict]  # id, x, y, yaw, bricks
    pallets: list[dict]  # id, x, y, yaw, type (PalletType), brick
    picks: dict  # brick id -> (pallet id, slot, pick pose (4,) site frame)
    routes: dict  # (from, to) -> list of steps ("segment", start, end, yaw) / ("rotation", yaw_from, yaw_to)
    start: tuple[float, float, float] | None
    warnings: list[str]


def _site_from_document(doc: dict, catalog, layout) -> _SiteInput | None:
    """Stations, pallets, program and routes of a ``wallbuilder plan`` output, if it has them."""
    if not all(k in doc for k in ("stations", "pallets", "program")):
        return None
    from kbts.stack import PlacedPallet, slot_poses

    heights = {}
    pallets = []
    for p in doc["pallets"]:
        pt = catalog.pallet(p["type"])
        pallets.append({"id": p["id"], "x": float(p["x"]), "y": float(p["y"]), "yaw": float(p["yaw"]),
                        "type": pt, "brick": p["brick"]})
        heights[p["id"]] = catalog.brick(p["brick"]).height
    byid = {p["id"]: p for p in pallets}
    picks = {}
    for task in doc["program"]:
        if task.get("task") != "pick":
            continue
        p = byid[task["pallet"]]
        pp = PlacedPallet(p["id"], p["type"], p["brick"], p["x"], p["y"], p["yaw"])
        pose = slot_poses(pp, heights[p["id"]], int(task["slot"]))[0]
        picks[task["brick"]] = (task["pallet"], int(task["slot"]), pose)
    routes = {}
    for r in doc.get("routes", []):
        steps = [("segment", tuple(s["start"]), tuple(s["end"]), float(s.get("yaw", r.get("travel_yaw", 0.0))))
                 for s in r.get("segments", [])]
        routes[(r["from"], r["to"])] = steps
    stations = [{"id": s["id"], "x": s["x"], "y": s["y"], "yaw": s["yaw"], "bricks": list(s["bricks"])}
                for s in doc["stations"]]
    start = doc.get("start")
    return _SiteInput(stations, pallets, picks, routes, tuple(start) if start else None, [])


def _site_from_planner(plan, layout, catalog, robot, progress, cancel) -> _SiteInput:
    from kbts.site import plan_site_work
    from motion.route import Rotation, Segment

    sp = plan_site_work(plan, layout, catalog, robot, progress=progress, cancel=cancel)
    pallets = [{"id": p.id, "x": p.x, "y": p.y, "yaw": p.yaw, "type": p.type, "brick": p.brick}
               for p in sp.pallets]
    picks = {pk.brick: (pk.pallet, pk.slot, np.asarray(pk.pick_pose, dtype=float)) for pk in sp.picks}
    routes = {}
    for r in sp.routes:
        steps = []
        for s in r.steps:
            if isinstance(s, Segment):
                steps.append(("segment", tuple(s.start), tuple(s.end), float(s.yaw)))
            elif isinstance(s, Rotation):
                steps.append(("rotation", float(s.yaw_from), float(s.yaw_to)))
        routes[(r.from_id, r.to_id)] = steps
    stations = [{"id": s.id, "x": s.x, "y": s.y, "yaw": s.yaw, "bricks": list(s.bricks)} for s in sp.stations]
    return _SiteInput(stations, pallets, picks, routes, sp.start, list(sp.warnings))


def _fallback_site(plan, layout, catalog, robot) -> _SiteInput:
    """Fallback when no site planner is available: for each wall, stops 1.0 m off its centre
    line on its -y side (platform parallel to the wall), every 1.6 m along it; a pallet 1.1 m
    beyond each stop; bricks to the nearest stop; no routes (the platform is placed)."""
    from kbts.stack import PlacedPallet, slot_poses

    b = layout.bricks
    stations, pallets, picks = [], [], {}
    counters: dict[str, int] = {}
    for w in plan.walls:
        d = np.asarray(w.direction, dtype=float)
        nrm = np.array([d[1], -d[0]])
        n_stops = max(1, int(math.ceil(w.length / 1.6)))
        for k in range(n_stops):
            c = np.asarray(w.start, dtype=float) + d * (w.length * (k + 0.5) / n_stops) + nrm * 1.0
            sid = f"S{len(stations) + 1}"
            stations.append({"id": sid, "x": float(c[0]), "y": float(c[1]), "yaw": float(w.yaw), "bricks": []})
            pc = c + nrm * 1.1
            pt = catalog.pallet(next(iter(catalog.pallets)))
            pallets.append({"id": f"P{len(pallets) + 1}", "x": float(pc[0]), "y": float(pc[1]),
                            "yaw": float(w.yaw), "type": pt, "brick": w.brick})
    pos = np.array([[s["x"], s["y"]] for s in stations])
    for i in range(len(b)):
        k = int(np.argmin(np.hypot(pos[:, 0] - b.x[i], pos[:, 1] - b.y[i])))
        stations[k]["bricks"].append(str(b.id[i]))
        p = pallets[k]
        slot = counters.get(p["id"], 0)
        counters[p["id"]] = slot + 1
        pp = PlacedPallet(p["id"], p["type"], p["brick"], p["x"], p["y"], p["yaw"])
        cap = pp.capacity
        picks[str(b.id[i])] = (p["id"], slot % cap, slot_poses(pp, catalog.brick(p["brick"]).height, slot % cap)[0])
    return _SiteInput(stations, pallets, picks, {}, None,
                      ["site planner unavailable: fallback stations (one per 1.6 m of wall, 1 m off it) "
                       "and pallets (1.1 m beyond each stop); no routes driven"])


# ----------------------------------------------------------------------------- helpers
def _pose_matrix(x: float, y: float, z: float, yaw: float) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s, 0, x], [s, c, 0, y], [0, 0, 1, z], [0, 0, 0, 1.0]])


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def _seg_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray, ab: np.ndarray | None = None,
                  L2: float | None = None) -> float:
    """Distance [m] of point p from the segment a-b (``ab = b - a`` and ``L2 = |ab|^2`` may be
    passed precomputed: the path sampling calls this every few ticks on the same segment)."""
    if ab is None:
        ab = b - a
    if L2 is None:
        L2 = float(ab @ ab)
    t = 0.0 if L2 < 1e-18 else min(1.0, max(0.0, float((p - a) @ ab) / L2))
    return float(np.linalg.norm(p - (a + t * ab)))


def _seg_distance_xyz(p: tuple, a: tuple, ab: tuple, L2: float) -> float:
    """:func:`_seg_distance` in scalar arithmetic for the path sampling (``p``, ``a``, ``ab =
    b - a``: three floats each [m]; ``L2 = |ab|^2``)."""
    dx, dy, dz = p[0] - a[0], p[1] - a[1], p[2] - a[2]
    t = 0.0 if L2 < 1e-18 else min(1.0, max(0.0, (dx * ab[0] + dy * ab[1] + dz * ab[2]) / L2))
    rx, ry, rz = dx - t * ab[0], dy - t * ab[1], dz - t * ab[2]
    return math.sqrt(rx * rx + ry * ry + rz * rz)


def _stats(values: Sequence[float]) -> tuple[float, float, float]:
    v = np.asarray(values, dtype=float)
    if len(v) == 0:
        return 0.0, 0.0, 0.0
    return float(v.max()), float(np.percentile(v, 95)), float(v.mean())


class _Recorder:
    """The 25 Hz trace and the control series."""

    def __init__(self, enabled: bool, period: float) -> None:
        self.enabled = enabled
        self.every = max(1, int(round(1.0 / (TRACE_RATE * period))))
        self.frames: list[list[float]] = []
        self.placed: list[dict] = []
        self.hand: str | None = None

    def sample(self, t: float, plant: MujocoPlant) -> None:
        d = plant.d
        sim = plant.sim
        base = d.qpos[sim.base_qpos]
        q = plant.true_positions()
        tool = d.site_xpos[sim.site_tool]  # the gripper's tool point in the site frame [m]
        self.frames.append([round(t, 3), round(float(base[0]), 4), round(float(base[1]), 4),
                            round(float(base[2]), 5)] + [round(float(v), 5) for v in q[:5]] +
                           [round(float(v), 5) for v in q[8:12]] + [self.hand] +
                           [round(float(v), 4) for v in tool])


# ----------------------------------------------------------------------------- the executor
class _Executor:
    def __init__(self, plan, catalog, robot, options: SimOptions, progress, cancel, frame_hook=None) -> None:
        self.plan, self.catalog, self.robot, self.opt = plan, catalog, robot, options
        self.frame_hook = frame_hook
        self.progress, self.cancel = progress, cancel
        self.arm: Arm = robot.arm
        self.warnings: list[str] = []
        self.faults: list[dict] = []
        self.bricks_out: list[dict] = []
        self.place_err: list[float] = []
        self.arm_err: list[float] = []
        self.path_err: list[float] = []
        self.cycle_times: list[float] = []
        self.rng = np.random.default_rng(options.seed + 7919)
        self.frames: list = []
        self.stopped = False
        self.brick_counter = 0
        self.loc_errors: list[float] = []
        self.stop_offsets: dict[str, dict] = {}  # per station: corrections driven, final offset

    # ------------------------------------------------------------ set-up
    def prepare(self) -> None:
        from kbts.layout import layout_plan

        report(self.progress, "simulate: layout", 0, 1)
        self.layout = layout_plan(self.plan, self.catalog)
        check_cancel(self.cancel, "simulate: layout")
        b = self.layout.bricks
        self.brick_index = {str(b.id[i]): i for i in range(len(b))}
        site = None
        try:
            from kbts.pipeline import plan_site

            doc = plan_site(self.plan, self.catalog, robot=self.robot)
            site = _site_from_document(doc, self.catalog, self.layout)
        except WallbuilderError:
            raise
        except Exception as exc:  # a pipeline that cannot run here: use the planner directly
            log.warning("plan_site unavailable (%s)", exc)
        if site is None:
            try:
                site = _site_from_planner(self.plan, self.layout, self.catalog, self.robot,
                                          self.progress, self.cancel)
            except ImportError:
                site = _fallback_site(self.plan, self.layout, self.catalog, self.robot)
        self.site = site
        self.warnings.extend(site.warnings)
        if self.opt.bricks_per_station is not None:
            n_all = sum(len(s["bricks"]) for s in site.stations)
            for s in site.stations:
                s["bricks"] = s["bricks"][: self.opt.bricks_per_station]
            self.warnings.append(f"bricks_per_station={self.opt.bricks_per_station}: "
                                 f"{sum(len(s['bricks']) for s in site.stations)} of {n_all} bricks simulated")
        order = [bid for s in site.stations for bid in s["bricks"]]
        if self.opt.max_bricks is not None:
            keep = set(order[: self.opt.max_bricks])
            for s in site.stations:
                s["bricks"] = [x for x in s["bricks"] if x in keep]
            self.warnings.append(f"max_bricks={self.opt.max_bricks}: {len(keep)} of {len(order)} bricks simulated")
            order = order[: self.opt.max_bricks]
        self.order = order
        # the scene
        # every pallet's stack; the scene holds those the current station picks from (a site
        # may see hundreds of pallets delivered and taken away over the build)
        from kbts.stack import PlacedPallet, slot_poses

        self.all_pallets: dict[str, PalletScene] = {}
        for p in site.pallets:
            bt = self.catalog.brick(p["brick"])
            pp = PlacedPallet(p["id"], p["type"], p["brick"], p["x"], p["y"], p["yaw"])
            slots = slot_poses(pp, bt.height, np.arange(pp.capacity))
            pt = p["type"]
            self.all_pallets[p["id"]] = PalletScene(p["id"], p["x"], p["y"], p["yaw"],
                                                    (pt.length, pt.width, pt.height), slots,
                                                    (bt.length, bt.width, bt.height))
        first_st = next((s for s in site.stations if s["bricks"]), None)
        pallets = self._station_pallets(first_st)
        self.pallet_index = {p.id: i for i, p in enumerate(pallets)}
        refl = np.asarray(self.plan.site.reflectors or np.zeros((0, 3)), dtype=float).reshape(-1, 3)
        obstacles = [(list(o.polygon), float(o.height)) for o in (self.plan.site.obstacles or [])]
        pts = [np.array([[s["x"], s["y"]] for s in site.stations])] if site.stations else []
        if self.plan.site.boundary:
            pts.append(np.asarray(self.plan.site.boundary, dtype=float))
        allp = np.concatenate(pts) if pts else np.zeros((1, 2))
        centre = 0.5 * (allp.min(axis=0) + allp.max(axis=0))
        half = float(0.5 * np.max(allp.max(axis=0) - allp.min(axis=0))) + 3.0
        first = site.stations[0] if site.stations else {"x": 0.0, "y": 0.0, "yaw": 0.0}
        start = site.start or (first["x"], first["y"], first["yaw"])
        self.scene = Scene(reflectors=refl, pallets=pallets, obstacles=obstacles,
                           floor_center=(float(centre[0]), float(centre[1])), floor_half=half,
                           start=tuple(float(v) for v in start))
        report(self.progress, "simulate: model", 0, 1)
        self.sim = build_model(self.robot, self.scene)
        self.spec = control_spec_from_robot(self.robot)
        self.plant = MujocoPlant(self.sim, self.spec, drive=self.opt.drive, seed=self.opt.seed,
                                 range_noise=self.opt.range_noise, bearing_noise=self.opt.bearing_noise,
                                 encoder_offsets=self.opt.encoder_offsets, slip=self.opt.slip)
        self.mc = MotionController(self.spec, self.plant)
        if self.opt.series:
            # a long job: the whole of it thinned, its first 50,000 rows (500 s at 10 ms) kept
            self.mc.enable_trace(decimate=self.opt.series_decimate, capacity=200_000, thin=True, head=50_000)
        self.rec = _Recorder(self.opt.trace, self.spec.period)
        self.belief = np.array(start, dtype=float)  # the controller's idea of the platform pose
        from motion.platform import WheelGeometry

        self.wheels = WheelGeometry.from_spec(self.robot.platform)
        from motion.pickplace import CycleParams

        self.params = CycleParams(**self.opt.params) if self.opt.params else CycleParams()
        for f in self.opt.faults:
            if f.kind == "lost_reflector" and f.station is None:
                self.plant.lose_reflector(f.reflector)
                self._fault("lost_reflector", f"reflector {f.reflector} lost from the start", None)

    def _station_pallets(self, station: dict | None) -> list[PalletScene]:
        if station is None:
            return []
        ids = []
        for bid in station["bricks"]:
            pid = self.site.picks[bid][0]
            if pid not in ids:
                ids.append(pid)
        return [self.all_pallets[i] for i in ids]

    def _use_pallets(self, station: dict) -> None:
        """Put the station's pallets into the scene (a recompile when they change)."""
        pallets = self._station_pallets(station)
        if [p.id for p in pallets] == [p.id for p in self.sim.scene.pallets]:
            return
        self.sim.flush()
        self.sim.scene.pallets = pallets
        self.pallet_index = {p.id: i for i, p in enumerate(pallets)}
        self.sim.recompile()

    # ------------------------------------------------------------ running the controller
    def _run_ticks(self, n: int) -> None:
        """Run n servo ticks, sampling the 25 Hz trace."""
        mc, rec = self.mc, self.rec
        if not rec.enabled:
            mc.run_ticks(n)
            return
        every = rec.every
        plant = self.plant
        while n > 0:  # in runs that end on the trace's sampling ticks
            m = min(n, every - plant.tick % every)
            mc.run_ticks(m)
            n -= m
            if plant.tick % every == 0:
                rec.sample(plant.time, plant)

    def _run_for(self, seconds: float) -> None:
        self._run_ticks(int(round(seconds / self.spec.period)))

    def _wait(self, group: str, timeout: float) -> str:
        """Run until the group is at rest; returns the wait reason."""
        g = self.mc.group(group)
        limit = int(round(timeout / self.spec.period))
        k = 0
        while g.busy and k < limit:
            n = min(40, limit - k)
            self._run_ticks(n)
            k += n
        if g.busy:
            return "timeout"
        if self.mc.estop_latched:
            return "estop"
        if g.state == "stopped_fault":
            return "fault"
        return "done"

    def _fault(self, kind: str, message: str, station: str | None, **extra) -> dict:
        f = {"kind": kind, "time_s": round(self.plant.time, 4) if hasattr(self, "plant") else 0.0,
             "station": station, "message": message}
        f.update(extra)
        self.faults.append(f)
        log.warning("sim fault %s: %s", kind, message)
        return f

    def _controller_faults(self) -> list[dict]:
        return [x.to_dict() for x in self.mc.faults]

    # ------------------------------------------------------------ phases
    def home(self) -> bool:
        report(self.progress, "simulate: homing", 0, 1)
        mc = self.mc
        for g in ("leveling", "arm", "vehicle"):
            mc.home(g)
        for g in ("leveling", "arm", "vehicle"):
            r = self._wait(g, 180.0)
            if r != "done":
                self._fault("homing", f"homing the {g} group ended: {r}", None,
                            control=self._controller_faults())
                return False
        # to the nominal strokes and the arm's home pose
        lev = self.robot.leveling
        mc.load_move("leveling", [lev.stroke_nominal] * 4)
        mc.load_move("arm", self.arm.home)
        mc.start("leveling", "arm")
        for g in ("leveling", "arm"):
            if self._wait(g, 120.0) != "done":
                self._fault("homing", f"moving {g} to its home pose failed", None, control=self._controller_faults())
                return False
        return True

    def drive(self, station: dict, prev_id: str | None) -> bool:
        from motion.platform import rotation, segment_moves

        steps = self.site.routes.get((prev_id or "start", station["id"]))
        if steps is None and prev_id is None:
            steps = self.site.routes.get((None, station["id"]))
        if not steps:
            # no route (the vehicle starts here, or the fallback): only turn if needed
            steps = []
            if prev_id is not None and (abs(station["x"] - self.belief[0]) > 1e-6 or abs(station["y"] - self.belief[1]) > 1e-6):
                steps.append(("segment", (self.belief[0], self.belief[1]), (station["x"], station["y"]), self.belief[2]))
        target_yaw = station["yaw"]
        moves = []
        for st in steps:
            if st[0] == "segment":
                _, a, b, yaw = st
                if abs(_wrap(yaw - self.belief[2])) > 1e-6:
                    moves.append(rotation(self.wheels, _wrap(yaw - self.belief[2])))
                    self.belief[2] = yaw
                if math.hypot(b[0] - a[0], b[1] - a[1]) > 1e-6:
                    moves.append(segment_moves(self.wheels, a, b, self.belief[2]))
                    self.belief[:2] = b
            else:
                _, y0, y1 = st
                if abs(_wrap(y1 - self.belief[2])) > 1e-6:
                    moves.append(rotation(self.wheels, _wrap(y1 - self.belief[2])))
                    self.belief[2] = y1
        if abs(_wrap(target_yaw - self.belief[2])) > 1e-6:
            moves.append(rotation(self.wheels, _wrap(target_yaw - self.belief[2])))
            self.belief[2] = target_yaw
        if not moves:
            return True
        return self._drive_moves(moves, station, "")

    def _drive_moves(self, moves: list, station: dict, what: str) -> bool:
        """Drive the vehicle moves (steer, then roll, each); False (fault recorded) if stopped."""
        mc, plant = self.mc, self.plant
        plant.start_driving()
        try:
            for mv in moves:
                q = mc.positions("vehicle").copy()
                mc.load_move("vehicle", [q[0], q[1], mv.steering])  # steer first
                mc.start("vehicle")
                if self._wait("vehicle", 60.0) != "done":
                    raise _Stop("vehicle", "steering")
                q = mc.positions("vehicle").copy()
                mc.load_move("vehicle", [q[0] + mv.driven[0], q[1] + mv.driven[1], q[2]])
                mc.start("vehicle")
                if self._wait("vehicle", 600.0) != "done":
                    raise _Stop("vehicle", "driving")
        except _Stop as s:
            plant.stop_driving()
            self._fault("vehicle", f"vehicle {s.what}{what} to {station['id']} stopped", station["id"],
                        control=self._controller_faults())
            return False
        plant.stop_driving()
        return True

    def localise_and_level(self, station: dict) -> np.ndarray | None:
        """Park, take the floor, localise and level; the estimated arm base (4, 4) or None."""
        from motion.leveling import LevelingError, LevelingGeometry, level_strokes
        from motion.localization import LaserScan, LocalizationError, localize

        sid = station["id"]
        for f in self.opt.faults:
            if f.kind == "lost_reflector" and f.station == sid:
                self.plant.lose_reflector(f.reflector)
                self._fault("lost_reflector", f"reflector {f.reflector} lost before station {sid}", sid)
        tilt = self.opt.floor_tilt
        self.plant.set_floor(*self.rng.uniform(-tilt, tilt, 2))
        self._run_for(0.2)  # settle after the floor change
        if not self._localise(sid):
            return None
        if not self._fine_position(station):
            return None
        geom = LevelingGeometry.from_spec(self.robot.leveling)
        for _ in range(2):
            incl = self.plant.read_inclinometers()
            try:
                target = level_strokes(geom, float(incl[0]), float(incl[1]), current=self.mc.positions("leveling"))
            except LevelingError as exc:
                self._fault("levelling", f"station {sid}: {exc.message}", sid)
                return None
            self.mc.load_move("leveling", target)
            self.mc.start("leveling")
            if self._wait("leveling", 60.0) != "done":
                self._fault("levelling", f"station {sid}: levelling move stopped", sid,
                            control=self._controller_faults())
                return None
        # again, level: a tilted platform moves the scanner ~1 mm per mrad (mount height 1 m)
        if not self._localise(sid):
            return None
        strokes = self.mc.positions("leveling")
        incl = self.plant.read_inclinometers()
        x, y, yaw = self.belief
        z = float(np.mean(strokes)) - self.robot.leveling.stroke_nominal
        T = _pose_matrix(x, y, z, yaw)
        # the residual tilt the inclinometers still see (small angles)
        Rx = np.array([[1, 0, 0], [0, math.cos(incl[1]), -math.sin(incl[1])], [0, math.sin(incl[1]), math.cos(incl[1])]])
        Ry = np.array([[math.cos(-incl[0]), 0, math.sin(-incl[0])], [0, 1, 0], [-math.sin(-incl[0]), 0, math.cos(-incl[0])]])
        T[:3, :3] = T[:3, :3] @ Rx @ Ry
        return T @ self.robot.platform.arm_base_matrix

    def _fine_position(self, station: dict) -> bool:
        """Where the localised pose is farther from the station than the platform's stop
        tolerance (wheel slip and drift over the route), drive a correction (a crab move at the
        current heading, then a turn on the spot) and localise again, up to
        ``FINE_POSITION_TRIES`` times; the station records the corrections and the final offset.
        False (fault recorded) if it cannot get there."""
        from motion.platform import rotation, segment_moves

        pf = self.robot.platform
        sid = station["id"]
        tries = 0
        while True:
            dx, dy = station["x"] - self.belief[0], station["y"] - self.belief[1]
            dyaw = _wrap(station["yaw"] - self.belief[2])
            off = math.hypot(dx, dy)
            if off <= pf.stop_tolerance and abs(dyaw) <= pf.stop_yaw_tolerance:
                self.stop_offsets[sid] = {"corrections": tries, "offset_mm": round(off * 1e3, 3),
                                          "yaw_offset_mrad": round(abs(dyaw) * 1e3, 3)}
                return True
            if tries >= FINE_POSITION_TRIES:
                self._fault("positioning", f"station {sid}: still {off * 1e3:.1f} mm / {abs(dyaw) * 1e3:.1f} mrad "
                            f"off after {tries} corrections (tolerance {pf.stop_tolerance * 1e3:.0f} mm / "
                            f"{pf.stop_yaw_tolerance * 1e3:.0f} mrad)", sid)
                return False
            tries += 1
            moves = []
            if off > 0.5 * pf.stop_tolerance:
                moves.append(segment_moves(self.wheels, (self.belief[0], self.belief[1]),
                                           (station["x"], station["y"]), self.belief[2]))
            if abs(dyaw) > 0.5 * pf.stop_yaw_tolerance:
                moves.append(rotation(self.wheels, dyaw))
            if not self._drive_moves(moves, station, " (fine positioning)"):
                return False
            self._run_for(0.2)
            if not self._localise(sid):
                return False

    def _localise(self, sid: str) -> bool:
        """The auto-locating procedure: every laser sweep of LOCALISE_TIME [s] standing still,
        stacked into one least-squares fit (:func:`motion.localization.localize`)."""
        from motion.localization import LaserScan, LocalizationError, localize

        lz = self.robot.sensors.laser
        n_scans = max(1, int(round(LOCALISE_TIME * lz.scan_rate)))
        ids, rng_, brg = [], [], []
        for k in range(n_scans):
            if k:
                self._run_for(1.0 / lz.scan_rate)
            meas = self.plant.read_laser()
            ids.append(np.asarray(self.plant.laser.last_ids, int))
            rng_.append(meas[:, 0])
            brg.append(meas[:, 1])
        scan = LaserScan(np.concatenate(ids), np.concatenate(rng_), np.concatenate(brg))
        try:
            seen = len(set(scan.indices.tolist()))
            if seen < 3:  # the same reflector seen n times is one reflector
                raise LocalizationError(f"only {seen} reflector(s) visible (need 3 or more to locate "
                                        "the platform)", code="too_few_reflectors")
            est = localize(scan, self.scene.reflectors, lz.mount,
                           range_std=self.plant.laser.range_noise or lz.range_noise_std,
                           bearing_std=self.plant.laser.bearing_noise or lz.bearing_noise_std,
                           initial=self.belief)
        except LocalizationError as exc:
            self._fault("localisation_refused", f"station {sid}: {exc.message}", sid, code=exc.code)
            return False
        self.belief = np.asarray(est.pose, dtype=float).copy()
        true = self.plant.d.qpos[self.sim.base_qpos]
        self.loc_errors.append(float(np.hypot(*(est.pose[:2] - true[:2]))) * 1e3)
        return True

    def brick(self, station: dict, bid: str, T_base: np.ndarray) -> None:
        """One brick: cycle, grasp, mortar, place, release, measure."""
        from motion.pickplace import brick_cycle

        sid = station["id"]
        i = self.brick_index[bid]
        b = self.layout.bricks
        bt = self.catalog.brick(str(b.brick[i]))
        size = np.array([float(b.length[i]), bt.width, bt.height])
        planned = np.array([b.x[i], b.y[i], b.z[i], b.yaw[i]], dtype=float)
        rec = {"id": bid, "placed": False, "error_mm": None, "station": sid}
        self.bricks_out.append(rec)
        pallet_id, slot, pick_pose = self.site.picks[bid]
        pi = self.pallet_index[pallet_id]
        Tinv = np.linalg.inv(T_base)

        def in_arm(pose):
            x, y, z, yaw = pose
            p = Tinv @ np.array([x, y, z, 1.0])
            yaw_a = yaw - math.atan2(T_base[1, 0], T_base[0, 0])
            return Arm.brick_tool_pose(p[0], p[1], p[2], yaw_a)

        try:
            cyc = brick_cycle(self.arm, in_arm(pick_pose), in_arm(planned), self.params,
                              start_q=self.mc.reference("arm").copy())
        except (UnreachableError, MotionError) as exc:
            rec["reason"] = f"not planned: {exc.message}"
            return
        # faults at this brick
        n = self.brick_counter
        self.brick_counter += 1
        jam = next((f for f in self.opt.faults if f.kind == "jam" and f.brick == n), None)
        est = next((f for f in self.opt.faults if f.kind == "estop" and f.brick == n), None)
        mc = self.mc
        try:
            mc.load_trajectory("arm", cyc)
        except WallbuilderError as exc:
            rec["reason"] = f"trajectory refused: {exc.message}"
            return
        mc.start("arm")
        dt = self.spec.period
        t_grip = cyc.phase("grip").t0
        t_rel = cyc.phase("release").t0
        events = [(t_grip, "grip"), (t_rel, "release")]
        if jam is not None:
            events.append((jam.at, "jam"))
        if est is not None:
            events.append((est.at, "estop"))
        lines = []
        for ph in cyc.phases:
            if ph.kind == "linear":
                a, bb = _LINE_ENDS.get(ph.name, (None, None))
                if a in cyc.poses and bb in cyc.poses:
                    pa, pb = cyc.poses[a][:3, 3], cyc.poses[bb][:3, 3]
                    ab = pb - pa
                    lines.append((ph.t0, ph.t1, tuple(pa.tolist()), tuple(pb.tolist()), tuple(ab.tolist()),
                                  float(ab @ ab)))
        events.sort()
        t0_tick = self.plant.tick
        g = mc.group("arm")
        held = False
        sample = self.opt.path_sample_ticks
        worst_path = 0.0
        for t_ev, what in events + [(math.inf, "end")]:
            # run to the event, sampling the path on linear phases
            while g.busy:
                t_now = (self.plant.tick - t0_tick) * dt
                if t_now >= t_ev - 1e-9:
                    break
                line = next((ln for ln in lines if ln[0] <= t_now < ln[1]), None)
                n_run = sample if line else 40
                if t_ev < math.inf:
                    n_run = min(n_run, int(round((t_ev - t_now) / dt)))
                n_run = max(1, n_run)
                if line is None:
                    nxt = min((ln[0] for ln in lines if ln[0] > t_now), default=math.inf)
                    if nxt < math.inf:
                        n_run = max(1, min(n_run, int(math.ceil((nxt - t_now) / dt))))
                self._run_ticks(n_run)
                if line is not None:
                    p = self.sim.tool_point_arm_xyz()
                    worst_path = max(worst_path, _seg_distance_xyz(p, line[2], line[4], line[5]))
            if not g.busy and what != "end":
                break
            if what == "grip":
                slot_pose = self.scene.pallets[pi].slots[slot]
                tool = self.sim.tool_pose_world()[:3, 3]
                if np.linalg.norm(tool - slot_pose[:3]) > 0.01:
                    rec["reason"] = f"missed the pick: gripper {np.linalg.norm(tool - slot_pose[:3]) * 1e3:.1f} mm off"
                    mc.stop("arm")
                    self._wait("arm", 30.0)
                    return
                rec["grip_offset_mm"] = round(float(np.linalg.norm(tool - slot_pose[:3])) * 1e3, 4)
                self.sim.grasp(slot_pose, size, bt.mass)
                self.sim.take_from_pallet(pi, slot)
                self.rec.hand = bid
                held = True
            elif what == "release" and held:
                T_true = self.sim.tool_pose_arm()
                e_arm = float(np.linalg.norm(T_true[:3, 3] - cyc.poses["place"][:3, 3]))
                pose = self.sim.release()
                held = False
                self.rec.hand = None
                err = float(np.linalg.norm(pose[:3] - planned[:3]))
                self.sim.place_static(pose, size)
                rec.update(placed=True, error_mm=round(err * 1e3, 4), arm_error_mm=round(e_arm * 1e3, 4),
                           time_s=round(self.plant.time, 3),
                           pose=[round(float(v), 5) for v in pose])
                self.place_err.append(err * 1e3)
                self.arm_err.append(e_arm * 1e3)
                self.rec.placed.append({"id": bid, "t": round(self.plant.time, 3),
                                        "pose": [round(float(v), 5) for v in pose]})
            elif what == "jam":
                self.plant.jam(jam.axis)
            elif what == "estop":
                mc.estop()
                self._wait("arm", 10.0)
                q_stop = self.plant.true_positions()[:5].copy()
                r_stop = mc.reference("arm").copy()
                try:  # no motion until reset: a new move is refused while latched
                    mc.load_move("arm", self.arm.home)
                    refused = False
                except WallbuilderError:
                    refused = True
                self._run_ticks(int(round(est.hold / dt)))
                moved = float(np.abs(self.plant.true_positions()[:5] - q_stop).max())
                ref_moved = float(np.abs(mc.reference("arm") - r_stop).max())
                self._fault("estop", f"emergency stop at brick {bid}, {est.at:.2f} s into its cycle; "
                            f"latched: reference moved {ref_moved:.1e}, axes settled by {moved:.1e} (rad | m) "
                            f"in {est.hold:.1f} s, new moves refused: {refused}", sid,
                            brick=bid, moved_while_latched=moved, reference_moved_while_latched=ref_moved,
                            motion_refused_while_latched=refused, latched=self.mc.estop_latched)
                mc.reset()
                if held:
                    self.sim.release()
                    self.rec.hand = None
                    held = False
                rec["reason"] = "aborted by the emergency stop"
                mc.load_move("arm", self.arm.home)
                mc.start("arm")
                self._wait("arm", 60.0)
                return
        if held:  # the cycle did not reach its release
            self.sim.release()
            self.rec.hand = None
        r = "done" if not mc.group("arm").busy and mc.group("arm").state == "idle" else mc.group("arm").state
        if g.state == "stopped_fault" or (jam is not None and r != "done"):
            self._fault("following_error", f"arm group stopped during brick {bid}", sid, brick=bid,
                        control=self._controller_faults())
            rec["reason"] = "arm stopped by a fault"
            self.stopped = True
            return
        self.path_err.append(worst_path * 1e3)
        rec["path_error_mm"] = round(worst_path * 1e3, 4)
        self.cycle_times.append(cyc.duration)
        if self.frame_hook is not None and self.opt.render_every and self.brick_counter % self.opt.render_every == 0:
            try:
                self.frames.append(self.frame_hook(self.sim, bid))
            except Exception as exc:  # rendering must never break the run
                self.warnings.append(f"rendering stopped: {exc}")
                self.frame_hook = None

    # ------------------------------------------------------------ the whole job
    def run(self) -> None:
        self.t_wall0 = time.perf_counter()
        self.prepare()
        self.t_sim0 = self.plant.time
        self.t_plan = time.perf_counter() - self.t_wall0
        self.t_loop0 = time.perf_counter()
        self.c_loop0 = time.thread_time()
        if self.opt.home and not self.home():
            self.stopped = True
        prev = None
        total = len(self.order)
        done = 0
        for st in self.site.stations:
            if self.stopped:
                break
            check_cancel(self.cancel, "simulate")
            if not st["bricks"]:
                continue
            if not self.drive(st, prev):
                self.stopped = True
                break
            prev = st["id"]
            self._use_pallets(st)
            T_base = self.localise_and_level(st)
            if T_base is None:
                for bid in st["bricks"]:
                    self.bricks_out.append({"id": bid, "placed": False, "error_mm": None, "station": st["id"],
                                            "reason": "station refused (localisation or levelling)"})
                continue
            for bid in st["bricks"]:
                if self.stopped:
                    self.bricks_out.append({"id": bid, "placed": False, "error_mm": None, "station": st["id"],
                                            "reason": "not reached: the run stopped"})
                    continue
                check_cancel(self.cancel, "simulate")
                self.brick(st, bid, T_base)
                done += 1
                report(self.progress, "simulate: bricks", done, total)
            self.sim.flush()
        seen = {r["id"] for r in self.bricks_out}
        for bid in self.order:
            if bid not in seen:
                self.bricks_out.append({"id": bid, "placed": False, "error_mm": None, "station": None,
                                        "reason": "not reached: the run stopped"})
        self.t_wall = time.perf_counter() - self.t_wall0
        self.t_loop = time.perf_counter() - getattr(self, "t_loop0", self.t_wall0)
        self.c_loop = time.thread_time() - getattr(self, "c_loop0", time.thread_time())

    def document(self) -> dict:
        pe = _stats(self.place_err)
        ae = _stats(self.arm_err)
        ct = _stats(self.cycle_times)
        sim_t = self.plant.time - self.t_sim0 if hasattr(self, "plant") else 0.0
        placed = sum(1 for r in self.bricks_out if r["placed"])
        mean_ct = ct[2]
        return {
            "schema": SCHEMA,
            "bricks_planned": len(self.order),
            "bricks_placed": placed,
            "placement_error_mm": {"max": round(pe[0], 4), "p95": round(pe[1], 4), "mean": round(pe[2], 4)},
            "arm_positioning_error_mm": {"max": round(ae[0], 4), "p95": round(ae[1], 4)},
            "path_error_mm": {"max": round(max(self.path_err, default=0.0), 4)},
            "cycle_time_s": {"mean": round(mean_ct, 3), "p95": round(ct[1], 3)},
            "bricks_per_hour": round(3600.0 / mean_ct, 1) if mean_ct > 0 else 0.0,
            "sim_time_s": round(sim_t, 3),
            "wall_time_s": round(self.t_loop, 3),
            "realtime_factor": round(sim_t / self.t_loop, 2) if self.t_loop > 0 else 0.0,
            "planning_wall_time_s": round(self.t_plan, 3),
            # CPU time of this thread in the loop: the realtime factor without the machine's load
            "loop_cpu_time_s": round(self.c_loop, 3),
            "cpu_realtime_factor": round(sim_t / self.c_loop, 2) if self.c_loop > 0 else 0.0,
            "total_wall_time_s": round(self.t_wall, 3),
            # servo ticks run, and how many of them in the compiled kernel (motion.control.fast)
            "servo_ticks": self.mc.ticks if hasattr(self, "mc") else 0,
            "compiled_ticks": self.mc.native_ticks if hasattr(self, "mc") else 0,
            "faults": self.faults,
            "bricks": self.bricks_out,
            "drive": self.opt.drive or "per-axis",
            "seed": self.opt.seed,
            "stations": [{"id": s["id"], "x": s["x"], "y": s["y"], "yaw": s["yaw"], "bricks": len(s["bricks"]),
                          **self.stop_offsets.get(s["id"], {})}
                         for s in self.site.stations] if hasattr(self, "site") else [],
            "recompiles": self.sim.recompiles if hasattr(self, "sim") else 0,
            "localisation_error_mm": {"max": round(max(self.loc_errors, default=0.0), 4),
                                      "mean": round(float(np.mean(self.loc_errors)) if self.loc_errors else 0.0, 4)},
            "warnings": self.warnings,
        }


class _Stop(Exception):
    def __init__(self, group: str, what: str) -> None:
        super().__init__(what)
        self.group, self.what = group, what


_LINE_ENDS = {
    "pick_approach": ("pick_above", "pick"),
    "pick_retract": ("pick", "pick_retract"),
    "mortar_pass": ("mortar_start", "mortar_end"),
    "place_approach": ("place_above", "place_settle"),
    "placement": ("place_settle", "place"),
    "place_retract": ("place", "place_retract"),
}


# ----------------------------------------------------------------------------- public API
def run_simulation(plan, catalog, robot, options: SimOptions | None = None, progress: Progress | None = None,
                   cancel: Cancel | None = None, frame_hook=None) -> SimResult:
    """Simulate building ``plan`` (a validated :class:`kbts.spec.WallPlan`) and return the
    document plus the series (``options.series``), the trace (``options.trace``) and the
    sim model (for rendering); ``frame_hook(sim_model, brick_id) -> path`` is called every
    ``options.render_every`` bricks (:class:`sim.render.FrameWriter`). Expected failures raise :class:`WallbuilderError` subclasses;
    faults never raise (they are in the document's ``faults``)."""
    options = options or SimOptions()
    options.validate(robot)
    ex = _Executor(plan, catalog, robot, options, progress, cancel, frame_hook)
    try:
        ex.run()
    except WallbuilderError:
        raise
    except (mujoco.FatalError if hasattr(mujoco, "FatalError") else RuntimeError) as exc:  # pragma: no cover
        raise SimError(f"MuJoCo failed: {exc}") from exc
    doc = ex.document()
    series = None
    if options.series:
        series = ex.mc.trace()
        series["full_rate_rows"] = ex.mc.trace_full_rate_rows
        series["axes"] = list(ex.sim.axis_names)
        series["placement_error_mm"] = list(ex.place_err)
    trace = None
    if options.trace:
        trace = {"schema": TRACE_SCHEMA, "rate_hz": TRACE_RATE,
                 "columns": ["t", "x", "y", "yaw", "theta1", "d2", "d3", "theta4", "theta5",
                             "lev_fl", "lev_fr", "lev_rl", "lev_rr", "brick_in_hand", "tool_x", "tool_y", "tool_z"],
                 "frames": ex.rec.frames, "placed": ex.rec.placed,
                 "bricks": [{"id": str(ex.layout.bricks.id[i]), "brick": str(ex.layout.bricks.brick[i]),
                             "length": float(ex.layout.bricks.length[i]),
                             "plan": [float(ex.layout.bricks.x[i]), float(ex.layout.bricks.y[i]),
                                      float(ex.layout.bricks.z[i]), float(ex.layout.bricks.yaw[i])]}
                            for i in (ex.brick_index[b] for b in ex.order)]}
    return SimResult(doc, series, trace, ex.frames, ex.sim)


def simulate_plan(plan, catalog, robot, options: SimOptions | None = None, progress: Progress | None = None,
                  cancel: Cancel | None = None) -> dict:
    """The ``wallbuilder/simulation@1`` document of simulating ``plan`` (see the module docstring)."""
    return run_simulation(plan, catalog, robot, options, progress, cancel).document
