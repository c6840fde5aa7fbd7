"""Executing the robot's application program in the simulation: the ``wallbuilder/simulation@1``
document.

:func:`run_simulation` runs exactly the :class:`kbts.program.Program` it is given (the one the
plan job wrote), once; :func:`simulate_plan` plans the site once (:func:`kbts.pipeline.run_plan`)
and hands the program on. The run (issue 5 section 4):

1. build the rig (:mod:`sim.execute.rig`): the MuJoCo model (:mod:`sim.model`) with the
   program's reflectors, obstacles and the pallets loaded with bricks, the plant
   (:mod:`sim.plant`) and the control core (:class:`motion.control.MotionController`), which
   runs at the servo period (1 kHz) throughout;
2. home every axis group (breakpoint moves to the limit switches; :mod:`.phases.home`);
3. per station of the program: drive its route (steer, then drive each segment; turn on the
   spot; :mod:`.phases.drive`), park, take the floor's local tilt, localise from the simulated
   laser ranges with the program's number of sweeps (:func:`motion.localization.localize`),
   drive corrections until the stop is within the platform's stop tolerance of the planned
   pose, level (:func:`motion.leveling.level_strokes` from the inclinometers) and localise
   again (:mod:`.phases.station`); then per brick: the tool poses from the measured pose, the
   brick cycle from the program's rule-resolved parameters (:mod:`.phases.brick`), grasp and
   release at the cycle's grip and release phases, placed bricks as static geometry; a lintel
   is set (static geometry) where the program sets it, after the bricks it rests on;
4. measure (:mod:`.report`): each released brick's pose against the program (site frame:
   includes localisation and levelling), the arm's positioning error at each placement (the
   tool's true pose in the arm base frame against the commanded place pose: what the paper's
   0.2 mm means), the worst deviation of the tool point from the ideal line on the linear
   Cartesian phases (sampled every ``path_sample_ticks`` servo ticks; the paper's 1 mm), cycle
   times. ``wall_time_s`` and ``realtime_factor`` are those of the simulation loop (homing,
   stations, bricks: the control core at 1 kHz); building the rig before it (and in
   :func:`simulate_plan` the planning) is ``planning_wall_time_s`` (``total_wall_time_s`` =
   both); ``loop_cpu_time_s`` and ``cpu_realtime_factor`` are the loop's on this thread's CPU
   time. ``servo_ticks`` counts the 1 kHz ticks, ``compiled_ticks`` those of them the compiled
   kernel ran (:mod:`motion.control.fast`).

Faults (:class:`FaultSpec`, :mod:`.faults`) are injected by options: ``jam`` (an axis seizes
at a brick: following error, the group stops, the run ends reporting what was built),
``lost_reflector`` (a reflector disappears before a station: localisation refuses, the
station's bricks are skipped and reported), ``estop`` (an emergency stop in the middle of a
brick's move: latched stop; the run checks that nothing moves until reset, then resets and
carries on with the next brick). No fault raises out of the run.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import mujoco

from kbts.program import Localize, Place, Program
from motion.errors import WallbuilderError
from motion.progress import Cancel, Progress
from motion.progress import report as report_progress
from sim.errors import SimError
from sim.execute.clock import TRACE_RATE, Clock, Trace
from sim.execute.executor import Execution
from sim.execute.faults import FaultPlan
from sim.execute.options import FAULT_KINDS, FaultSpec, SimOptions, select
from sim.execute.report import SCHEMA, Report
from sim.execute.rig import Rig

TRACE_SCHEMA = "wallbuilder/trace@1"


@dataclass
class SimResult:
    """Everything a run produced: the document, and for plots/trace/render the extras."""

    document: dict
    series: dict | None = None
    trace: dict | None = None
    frames: list = field(default_factory=list)
    sim: Any = None


def _stations(full: Program, run: Program) -> list[dict]:
    counts: dict[str, int] = {}
    for t in run.tasks:
        if isinstance(t, Place):
            counts[t.station] = counts.get(t.station, 0) + 1
    return [{"id": t.station, "x": t.pose[0], "y": t.pose[1], "yaw": t.pose[2], "bricks": counts.get(t.station, 0)}
            for t in full.tasks if isinstance(t, Localize)]


def run_simulation(program: Program, robot, options: SimOptions | None = None, progress: Progress | None = None,
                   cancel: Cancel | None = None, frame_hook=None) -> SimResult:
    """Run ``program`` (:class:`kbts.program.Program`, as planned for ``robot``) and return the
    document plus the series (``options.series``), the trace (``options.trace``) and the sim
    model (for rendering); ``frame_hook(sim_model, brick_id) -> path`` is called every
    ``options.render_every`` bricks (:class:`sim.render.FrameWriter`). Expected failures raise
    :class:`WallbuilderError` subclasses; faults never raise (they are in the document's
    ``faults``)."""
    options = options or SimOptions()
    # the robot stands on the floor the program was planned on (an upper storey's slab)
    floor_z = float(getattr(program.site, "floor_z", 0.0))
    robot = robot.on_floor(floor_z) if floor_z else robot
    options.validate(robot)
    t_wall0 = time.perf_counter()
    run, warnings = select(program, options)
    report_progress(progress, "simulate: model", 0, 1)
    rig = Rig.build(run, program, robot, options)
    ex = Execution(run, robot, options, rig, Clock(rig, Trace(rig.spec.period) if options.trace else None),
                   Report(warnings=list(program.warnings) + warnings), FaultPlan(options.faults), progress,
                   cancel, frame_hook)
    t_sim0 = rig.plant.time
    t_prep = time.perf_counter() - t_wall0
    t_loop0, c_loop0 = time.perf_counter(), time.thread_time()
    try:
        ex.run()
    except WallbuilderError:
        raise
    except mujoco.FatalError as exc:  # pragma: no cover
        raise SimError(f"MuJoCo failed: {exc}") from exc
    t_loop, c_loop = time.perf_counter() - t_loop0, time.thread_time() - c_loop0
    doc = ex.report.document(planned=len(run.bricks), stations=_stations(program, run),
                             sim_time=rig.plant.time - t_sim0, loop_wall=t_loop, loop_cpu=c_loop, prepare_wall=t_prep,
                             total_wall=time.perf_counter() - t_wall0, ticks=rig.mc.ticks,
                             compiled_ticks=rig.mc.native_ticks, drive=options.drive or "per-axis",
                             seed=options.seed, recompiles=rig.sim.recompiles)
    series = None
    if options.series:
        series = rig.mc.trace()
        series["full_rate_rows"] = rig.mc.trace_full_rate_rows
        series["axes"] = list(rig.sim.axis_names)
        series["placement_error_mm"] = ex.report.placement_errors_mm
    trace = None
    if options.trace:
        tr = ex.clock.trace
        trace = {"schema": TRACE_SCHEMA, "rate_hz": TRACE_RATE, "columns": list(Trace.COLUMNS),
                 "frames": tr.frames, "placed": tr.placed,
                 "bricks": [{"id": t.brick, "brick": t.brick_type, "length": t.size[0], "plan": list(t.pose)}
                            for t in run.tasks if isinstance(t, Place)]}
    return SimResult(doc, series, trace, ex.report.frames, rig.sim)


def plan_program(plan, catalog, robot, progress: Progress | None = None, cancel: Cancel | None = None):
    """The :class:`kbts.pipeline.PlanOutput` of planning ``plan`` for ``robot`` (layout, site,
    program): what a simulation runs."""
    from kbts.pipeline import run_plan

    return run_plan(plan, catalog, robot=robot, progress=progress, cancel=cancel)


def simulate_plan(plan, catalog, robot, options: SimOptions | None = None, progress: Progress | None = None,
                  cancel: Cancel | None = None) -> dict:
    """The ``wallbuilder/simulation@1`` document of planning ``plan`` (once) and running its
    program (see the module docstring); the planning time is in ``planning_wall_time_s``."""
    t0 = time.perf_counter()
    out = plan_program(plan, catalog, robot, progress, cancel)
    t_plan = time.perf_counter() - t0
    doc = run_simulation(out.program, robot, options, progress, cancel).document
    doc["planning_wall_time_s"] = round(doc["planning_wall_time_s"] + t_plan, 3)
    doc["total_wall_time_s"] = round(doc["total_wall_time_s"] + t_plan, 3)
    return doc


__all__ = ["FAULT_KINDS", "SCHEMA", "TRACE_SCHEMA", "TRACE_RATE", "FaultSpec", "SimOptions", "SimResult",
           "plan_program", "run_simulation", "simulate_plan"]
