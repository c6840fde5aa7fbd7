"""One brick: the cycle from the program's parameters, its timeline (grip, release, injected
faults) and the path sampling on the linear phases.

The cycle (:func:`motion.pickplace.brick_cycle`: pick, mortar pass, place, release) is built
from the :class:`kbts.program.ParameterSet` the program's tasks carry (the technology rules'
heights, speeds, accelerations and tool offsets), with the tool poses taken from the measured
arm base, and loaded into the arm group the paper's way: as a contour buffer of segments
relative to each phase's start (:meth:`motion.control.MotionController.load_program`: RMRC
support points for the lines, interpolated by cubic splines in the controller, joined to the
blended or point-to-point transfers without stopping where the cycle does not stop). The phase
times, the events and the per-phase method reported are the controller's (its spans). Grasp and
release happen at the grip and release phases; the placed brick becomes static geometry.

Blended cycles are chained brick to brick (issue 18): a cycle ends at its release (the arm at
rest there anyway) and the next brick's cycle begins with this brick's place retract, blended
through the top of the band into the return to the next pick without stopping
(:func:`motion.pickplace.brick_cycle`'s ``after``); the controller runs each cycle as one
program from rest to rest, as before. ``ex.retract_from`` holds the brick whose retract is
still to run; the retract's time (as the controller runs it) and its path error are the brick's
own, counted once: in that brick's ``phases`` and ``cycle_time``, not in the next brick's. The
station's last retract runs on its own before the vehicle moves (:func:`finish_retract`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from kbts.program import MortarPass, Pick, Place
from motion.arm import Arm
from motion.blend_clear import Masonry
from motion.errors import MotionError, UnreachableError, WallbuilderError
from motion.cycle_bound import cycle_bound
from motion.pickplace import BrickCycle, brick_cycle, retract_cycle, tool_target
from sim.execute.faults import emergency_stop, go_home
from sim.execute.report import BrickRecord
from sim.execute.settle import settle_errors

MISSED_PICK = 0.01  # [m] gripper farther than this from the brick at the grip: missed
IDLE_CHUNK = 40  # [ticks] run between events off the linear phases
STOP_TIMEOUT = 30.0  # [s] for the arm to stop after a missed pick

# linear phases and the key poses they run between (what the path error is measured against;
# a chained cycle's place_retract is the previous brick's: after_place -> after_retract)
LINE_ENDS = {
    "pick_approach": ("pick_above", "pick"),
    "pick_retract": ("pick", "pick_retract"),
    "mortar_pass": ("mortar_start", "mortar_end"),
    "place_approach": ("place_above", "place_settle"),
    "placement": ("place_settle", "place"),
    "place_retract": ("place", "place_retract"),
}


def seg_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray, ab: np.ndarray | None = None,
                 L2: float | None = None) -> float:
    """Distance [m] of point p from the segment a-b (``ab = b - a`` and ``L2 = |ab|^2`` may be
    passed precomputed)."""
    if ab is None:
        ab = b - a
    if L2 is None:
        L2 = float(ab @ ab)
    t = 0.0 if L2 < 1e-18 else min(1.0, max(0.0, float((p - a) @ ab) / L2))
    return float(np.linalg.norm(p - (a + t * ab)))


def seg_offset_xyz(p: tuple, a: tuple, ab: tuple, L2: float) -> tuple[float, float, float]:
    """The vector [m] from the nearest point of the segment a-b to ``p``, in scalar arithmetic
    (``p``, ``a``, ``ab = b - a``: three floats each [m]; ``L2 = |ab|^2``)."""
    dx, dy, dz = p[0] - a[0], p[1] - a[1], p[2] - a[2]
    t = 0.0 if L2 < 1e-18 else min(1.0, max(0.0, (dx * ab[0] + dy * ab[1] + dz * ab[2]) / L2))
    return dx - t * ab[0], dy - t * ab[1], dz - t * ab[2]


def seg_distance_xyz(p: tuple, a: tuple, ab: tuple, L2: float) -> float:
    """:func:`seg_distance` in scalar arithmetic for the path sampling (``p``, ``a``, ``ab =
    b - a``: three floats each [m]; ``L2 = |ab|^2``)."""
    rx, ry, rz = seg_offset_xyz(p, a, ab, L2)
    return math.sqrt(rx * rx + ry * ry + rz * rz)


def dynamic_part(offsets: dict) -> float:
    """[m] the path error without its static offset: per line the worst distance of the
    deviation vectors (``offsets``: line -> [(rx, ry, rz)]) from their median (the offset the
    homing and the gravity sag give the whole line), the worst line's."""
    worst = 0.0
    for rs in offsets.values():
        if len(rs) > 1:
            R = np.asarray(rs)
            worst = max(worst, float(np.linalg.norm(R - np.median(R, axis=0), axis=1).max()))
    return worst


def next_step(t_now: float, t_ev: float, lines: list[tuple], sample: int, dt: float) -> tuple[int, tuple | None]:
    """How many servo ticks to run from cycle time ``t_now`` [s] (on the tick grid, period
    ``dt`` [s]) before the next look, and the linear phase (a row of :func:`_lines`: t0, t1 [s],
    ...) the tool point is sampled against after them (None: not on a line). On a line: every
    ``sample`` ticks, never past the line's end ``t1`` (a line that ends at speed runs on into a
    blend that leaves it: a sample there is not on the line); less than a tick before the end:
    one tick, not sampled. Off the lines: IDLE_CHUNK ticks, not past the next line's start. Never
    past the next event at ``t_ev`` [s] (math.inf: none); at least one tick."""
    line = next((ln for ln in lines if ln[0] <= t_now < ln[1]), None)
    n_run = sample if line else IDLE_CHUNK
    if line is not None:
        to_end = int(math.floor((line[1] - t_now) / dt + 1e-6))
        if to_end < 1:
            line, n_run = None, 1
        else:
            n_run = min(n_run, to_end)
    if t_ev < math.inf:
        n_run = min(n_run, int(round((t_ev - t_now) / dt)))
    n_run = max(1, n_run)
    if line is None:
        nxt = min((ln[0] for ln in lines if ln[0] > t_now), default=math.inf)
        if nxt < math.inf:
            n_run = max(1, min(n_run, int(math.ceil((nxt - t_now) / dt - 1e-6))))
    return n_run, line


def _lines(cyc: BrickCycle, spans: dict) -> list[tuple]:
    """(t0, t1 [s], start (3,), -, b - a (3,), |b - a|^2, name) of the cycle's linear phases,
    timed as the controller runs them (``spans``: name -> (t0, t1, method))."""
    out = []
    for ph in cyc.phases:
        if ph.kind != "linear":
            continue
        a, b = LINE_ENDS.get(ph.name, (None, None))
        if ph.name == "place_retract" and "after_place" in cyc.poses:
            a, b = "after_place", "after_retract"
        if a in cyc.poses and b in cyc.poses:
            pa, pb = cyc.poses[a][:3, 3], cyc.poses[b][:3, 3]
            ab = pb - pa
            t0, t1, _ = spans[ph.name]
            out.append((t0, t1, tuple(pa.tolist()), tuple(pb.tolist()), tuple(ab.tolist()), float(ab @ ab), ph.name))
    return out


def load_cycle(mc, cyc: BrickCycle) -> dict:
    """Load the cycle into the arm group: its contour-buffer program (the cycle's plan
    without one: its samples). Returns phase name -> (t0, t1 [s], method) as the controller
    will run it."""
    if cyc.program:
        return {sp.name: (sp.t0, sp.t1, sp.method) for sp in mc.load_program("arm", cyc.program)}
    mc.load_trajectory("arm", cyc)
    return {p.name: (p.t0, p.t1, p.method) for p in cyc.phases}


def plan_params(ex, place: Place, mortar: MortarPass | None = None):
    """The cycle parameters of the place task, the applicator where the mortar task's mount
    puts it, then the options' overrides."""
    params = place.parameters.cycle
    if mortar is not None and mortar.applicator is not None:
        params = replace(params, mortar_station=tuple(mortar.applicator.station))
    if ex.opt.params:
        params = replace(params, **ex.opt.params)
    return params


def chained(params) -> bool:
    """True when cycles with ``params`` end at the release and the next one retracts."""
    return params.transfer_method == "blend"


def plan_cycle(ex, pick: Pick, place: Place, T_base: np.ndarray, mortar: MortarPass | None = None,
               after: np.ndarray | None = None) -> BrickCycle:
    """The brick's cycle in the arm base frame ``T_base`` (4, 4), site frame, from the program's
    parameters (and the options' overrides); ``after`` (4, 4): the previous brick's place pose
    (arm base frame) whose retract the cycle begins with. Blended cycles end at the release.
    Raises UnreachableError / MotionError."""
    params = plan_params(ex, place, mortar)
    Tinv = np.linalg.inv(T_base)
    base_yaw = math.atan2(T_base[1, 0], T_base[0, 0])

    def in_arm(pose):
        x, y, z, yaw = pose
        p = Tinv @ np.array([x, y, z, 1.0])
        return Arm.brick_tool_pose(p[0], p[1], p[2], yaw - base_yaw)

    return brick_cycle(ex.robot.arm, in_arm(tool_target(pick.pose, params.pick_offset)),
                       in_arm(tool_target(place.pose, params.place_offset)), params,
                       start_q=ex.rig.mc.reference("arm").copy(), after=after if chained(params) else None,
                       retract=not chained(params), masonry=laid_masonry(ex, place, Tinv, base_yaw))


def laid_masonry(ex, place: Place, T_inv: np.ndarray, base_yaw: float) -> Masonry | None:
    """The bricks laid and the lintels set so far in the run (their planned poses and sizes) as
    the :class:`motion.blend_clear.Masonry` the cycle of ``place`` keeps its free motions above,
    in the arm base frame (``T_inv``: site -> arm base; ``base_yaw`` [rad] its yaw); None before
    the first."""
    if not ex.laid:
        return None
    P = np.array([p.pose for p in ex.laid], float)
    S = np.array([p.size for p in ex.laid], float)
    return Masonry.in_frame(T_inv, base_yaw, P[:, :3], 0.5 * S, P[:, 3], tuple(place.size))


def lay_brick(ex, pick: Pick, mortar: MortarPass | None, place: Place, T_base: np.ndarray) -> BrickRecord:
    """Run one brick's cycle and record it."""
    rig, clock = ex.rig, ex.clock
    mc, plant, sim = rig.mc, rig.plant, rig.sim
    bid, sid = place.brick, place.station
    rec = ex.report.brick(bid, sid)
    lead = ex.retract_from
    if lead is not None and lead.T_base is not T_base:
        finish_retract(ex)
        lead = None
    try:
        cyc = plan_cycle(ex, pick, place, T_base, mortar, after=None if lead is None else lead.place)
    except (UnreachableError, MotionError) as exc:
        if lead is None:
            rec.reason = f"not planned: {exc.message}"
            return rec
        finish_retract(ex)  # not through this cycle: the previous retract on its own, then try again
        lead = None
        try:
            cyc = plan_cycle(ex, pick, place, T_base, mortar)
        except (UnreachableError, MotionError) as exc2:
            rec.reason = f"not planned: {exc2.message}"
            return rec
    if "after_place" not in cyc.poses:
        lead = None
    n = ex.brick_counter
    ex.brick_counter += 1
    if rig.statics is not None:  # the controller compensates for the brick it will carry (the program's mass)
        rig.statics.payload = float(place.mass)
    try:
        spans = load_cycle(mc, cyc)
    except WallbuilderError as exc:
        rec.reason = f"trajectory refused: {exc.message}"
        return rec
    mc.start("arm")
    ex.retract_from = None  # the previous brick's retract runs in this cycle now: its own time
    if lead is not None and "place_retract" in spans:
        t0_r, t1_r, m_r = spans["place_retract"]
        _credit_retract(lead.record, t1_r - t0_r, m_r, 0.0)
    dt = clock.period
    faults = ex.faults.cycle_events(n)
    events = sorted([(spans["grip"][0], "grip", None), (spans["release"][0], "release", None)] + faults,
                    key=lambda e: (e[0], e[1]))
    lines = _lines(cyc, spans)
    pi = rig.pallet_index(pick.pallet)
    t0_tick = plant.tick
    g = mc.group("arm")
    held = False
    sample = ex.opt.path_sample_ticks
    worst_path = 0.0
    worst_lead = 0.0  # on the previous brick's retract
    lead_offsets: list = []  # ... and the tool point's deviation vectors there (that brick's too)
    offsets: dict[float, list] = {}  # line start [s] -> the tool point's deviation vectors on it
    # transfers (moving, not on a line): phase start [s] -> the transmissions' deflection seen at
    # the tool, tool point - FK(motor-side positions), every IDLE_CHUNK ticks
    moves = [(t0, t1) for t0, t1, m in spans.values() if m in ("blend", "ptp", "gear")]
    windup: dict[float, list] = {}
    fk = ex.robot.arm.forward
    jammed = any(kind == "jam" for _, kind, _ in faults)
    for t_ev, what, spec in events + [(math.inf, "end", None)]:
        # run to the event, sampling the path on linear phases
        while g.busy:
            t_now = (plant.tick - t0_tick) * dt
            if t_now >= t_ev - 1e-9:
                break
            n_run, line = next_step(t_now, t_ev, lines, sample, dt)
            clock.ticks(n_run)
            if line is None:
                mv = next((m for m in moves if m[0] <= t_now < m[1]), None)
                if mv is not None:
                    p = sim.tool_point_arm_xyz()
                    q = fk(plant.true_positions()[:5])[:3, 3]
                    windup.setdefault(mv[0], []).append((p[0] - q[0], p[1] - q[1], p[2] - q[2]))
            if line is not None:
                r = seg_offset_xyz(sim.tool_point_arm_xyz(), line[2], line[4], line[5])
                e = math.sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2])
                if lead is not None and line[6] == "place_retract":
                    lead_offsets.append(r)
                    worst_lead = max(worst_lead, e)
                else:
                    offsets.setdefault(line[0], []).append(r)
                    worst_path = max(worst_path, e)
        if not g.busy and what != "end":
            break
        if what == "grip":
            slot_pose = sim.scene.pallets[pi].slots[pick.slot]
            off = float(np.linalg.norm(sim.tool_pose_world()[:3, 3] - slot_pose[:3]))
            if off > MISSED_PICK:
                rec.reason = f"missed the pick: gripper {off * 1e3:.1f} mm off"
                mc.stop("arm")
                clock.wait("arm", STOP_TIMEOUT)
                return rec
            rec.grip_offset = off
            sim.grasp(slot_pose, np.asarray(place.size, dtype=float), place.mass)
            sim.take_from_pallet(pi, pick.slot)
            ex.hand(bid)
            held = True
        elif what == "release" and held:
            T_true = sim.tool_pose_arm()
            e_arm = float(np.linalg.norm(T_true[:3, 3] - cyc.poses["place"][:3, 3]))
            pose = sim.release()
            held = False
            ex.hand(None)
            sim.place_static(pose, np.asarray(place.size, dtype=float))
            rec.placed, rec.pose, rec.time_s = True, tuple(float(v) for v in pose), plant.time
            ex.laid.append(place)
            rec.error = float(np.linalg.norm(pose[:3] - np.asarray(place.pose[:3])))
            rec.arm_error, rec.arm_error_final, rec.arm_dynamic = settle_errors(ex, cyc, t0_tick, e_arm,
                                                                                spans["release"][1])
            if ex.clock.trace is not None:
                ex.clock.trace.placed.append({"id": bid, "t": round(plant.time, 3),
                                              "pose": [round(float(v), 5) for v in pose]})
        elif what == "jam":
            plant.jam(spec.axis)
        elif what == "estop":
            emergency_stop(ex, spec, bid, sid)
            if held:
                sim.release()
                ex.hand(None)
                held = False
            rec.reason = "aborted by the emergency stop"
            go_home(ex)
            return rec
    if held:  # the cycle did not reach its release
        sim.release()
        ex.hand(None)
    done = not g.busy and g.state == "idle"
    if lead is not None:  # the path error on the previous brick's retract is that brick's
        lead.record.path_error = max(lead.record.path_error or 0.0, worst_lead)
        lead.record.path_dynamic = max(lead.record.path_dynamic or 0.0, dynamic_part({0.0: lead_offsets}))
    if g.state == "stopped_fault" or (jammed and not done):
        ex.fault("following_error", f"arm group stopped during brick {bid}", sid, control=True, brick=bid)
        rec.reason = "arm stopped by a fault"
        ex.stopped = True
        return rec
    rec.path_error = worst_path
    rec.path_dynamic = dynamic_part(offsets)
    rec.windup = dynamic_part(windup)
    rec.phases = {name: (t1 - t0, method) for name, (t0, t1, method) in spans.items()
                  if lead is None or name != "place_retract"}
    rec.cycle_time = sum(d for d, _ in rec.phases.values())
    params = plan_params(ex, place, mortar)
    rec.cycle_bound = cycle_bound(ex.robot.arm, cyc, params)
    if chained(params) and rec.placed and done:
        ex.retract_from = PendingRetract(rec, cyc.poses["place"], T_base, params)
    return rec


@dataclass(frozen=True, eq=False)
class PendingRetract:
    """A brick released whose place retract has not run: its record, its place pose (4, 4) in
    the arm base frame ``T_base`` of its station, its cycle parameters."""

    record: BrickRecord
    place: np.ndarray
    T_base: np.ndarray
    params: object


def _credit_retract(rec: BrickRecord, duration: float, method: str, path: float) -> None:
    """The brick's place retract, run [s] (``method``) with the worst path error ``path`` [m]."""
    rec.phases["place_retract"] = (duration, method)
    rec.cycle_time = (rec.cycle_time or 0.0) + duration
    rec.path_error = max(rec.path_error or 0.0, path)


def finish_retract(ex) -> None:
    """Run the pending place retract on its own (from rest at the release to rest at the band's
    top): at a station's end, before the vehicle moves or the crew sets a lintel, or when the next
    cycle cannot take it. Its time and path error go to its brick; its time-optimal bound too."""
    lead = ex.retract_from
    ex.retract_from = None
    if lead is None or ex.stopped:
        return
    arm, mc, clock, sim = ex.robot.arm, ex.rig.mc, ex.clock, ex.rig.sim
    try:
        cyc = retract_cycle(arm, lead.place, lead.params, mc.reference("arm").copy())
        spans = load_cycle(mc, cyc)
    except WallbuilderError as exc:
        ex.report.warnings.append(f"brick {lead.record.id}: place retract not run: {exc.message}")
        return
    mc.start("arm")
    g = mc.group("arm")
    (t0, t1, a, _, ab, L2, _name), = _lines(cyc, spans)
    worst, offsets = 0.0, []
    while g.busy:
        clock.ticks(max(1, ex.opt.path_sample_ticks))
        if g.busy:
            r = seg_offset_xyz(sim.tool_point_arm_xyz(), a, ab, L2)
            offsets.append(r)
            worst = max(worst, math.sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]))
    if g.state != "idle":
        ex.fault("following_error", f"arm group stopped during the retract of brick {lead.record.id}",
                 lead.record.station, control=True, brick=lead.record.id)
        ex.stopped = True
        return
    t0, t1, m = spans["place_retract"]
    _credit_retract(lead.record, t1 - t0, m, worst)
    lead.record.path_dynamic = max(lead.record.path_dynamic or 0.0, dynamic_part({0.0: offsets}))
    if lead.record.cycle_bound is not None:
        lead.record.cycle_bound += cycle_bound(arm, cyc, lead.params)
