"""What a run reports: per-brick records, faults, station offsets and warnings, and the
``wallbuilder/simulation@1`` document made from them (nothing kept twice: the statistics are
computed from the brick records)."""
from __future__ import annotations

import logging
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

log = logging.getLogger(__name__)

SCHEMA = "wallbuilder/simulation@1"


@dataclass
class BrickRecord:
    """One brick of the run: placed or why not; errors [m] (placement in the site frame, the
    arm's against the place pose: worst and final over the settle window, sim.execute.settle; the
    worst path deviation on the linear phases), the offset of the
    gripper at the pick [m], the placed pose (x, y, z, yaw), the cycle's duration [s]."""

    id: str
    station: str | None
    placed: bool = False
    reason: str | None = None
    grip_offset: float | None = None
    error: float | None = None
    arm_error: float | None = None
    arm_error_final: float | None = None
    arm_dynamic: float | None = None  # [m] the settle window's vibration: worst distance from where it ends
    time_s: float | None = None
    pose: tuple | None = None
    path_error: float | None = None
    path_dynamic: float | None = None  # [m] the path error without each line's static offset (its median)
    windup: float | None = None  # [m] the transmissions' dynamic deflection at the tool on the transfers
    cycle_time: float | None = None
    # phase name -> (duration [s], trajectory method) as run; a chained blended cycle's place_retract
    # runs at the start of the next brick's cycle (or alone at the station's end) and is counted here
    phases: dict | None = None
    cycle_bound: float | None = None  # [s] time-optimal duration of the cycle's path (motion.cycle_bound)

    def to_json(self) -> dict:
        d = {"id": self.id, "placed": self.placed, "error_mm": _mm(self.error), "station": self.station}
        if self.reason is not None:
            d["reason"] = self.reason
        if self.grip_offset is not None:
            d["grip_offset_mm"] = _mm(self.grip_offset)
        if self.placed:
            d.update(arm_error_mm=_mm(self.arm_error), arm_error_final_mm=_mm(self.arm_error_final),
                     time_s=round(self.time_s, 3),
                     pose=[round(float(v), 5) for v in self.pose])
        if self.placed and self.arm_dynamic is not None:
            d["arm_dynamic_mm"] = _mm(self.arm_dynamic)
        if self.path_error is not None:
            d["path_error_mm"] = _mm(self.path_error)
        if self.path_dynamic is not None:
            d["path_dynamic_mm"] = _mm(self.path_dynamic)
        if self.windup is not None:
            d["transfer_windup_mm"] = _mm(self.windup)
        if self.cycle_time is not None:
            d["cycle_time_s"] = round(self.cycle_time, 3)
        if self.phases:
            d["phases"] = {k: {"duration_s": round(v[0], 3), "method": v[1]} for k, v in self.phases.items()}
        if self.cycle_bound is not None:
            d["cycle_bound_s"] = round(self.cycle_bound, 3)
        return d


def _bound_stats(done: Sequence[BrickRecord], mean_ct: float) -> dict:
    """The time-optimal bound's mean [s] and the mean cycle's ratio to it."""
    b = [r.cycle_bound for r in done if r.cycle_bound]
    if not b:
        return {}
    mb = float(np.mean(b))
    return {"mean": round(mb, 3), "cycle_ratio": round(mean_ct / mb, 3) if mb > 0 else 0.0}


def _mm(v: float | None) -> float | None:
    return None if v is None else round(v * 1e3, 4)


def _stats(values: Sequence[float]) -> tuple[float, float, float]:
    """(max, p95, mean) of ``values`` (zeros for none)."""
    v = np.asarray(values, dtype=float)
    if len(v) == 0:
        return 0.0, 0.0, 0.0
    return float(v.max()), float(np.percentile(v, 95)), float(v.mean())


def phase_breakdown(records: Sequence[BrickRecord]) -> dict:
    """Mean duration [s] of each phase over the completed cycles, its share of the mean cycle
    and the trajectory method(s) that ran it, in cycle order."""
    done = [r for r in records if r.phases and r.path_error is not None]
    if not done:
        return {}
    names: list[str] = []
    for r in done:
        for k in r.phases:
            if k not in names:
                names.append(k)
    total = float(np.mean([sum(v[0] for v in r.phases.values()) for r in done]))
    out = {}
    for k in names:
        ds = [r.phases[k][0] if k in r.phases else 0.0 for r in done]
        methods = sorted({r.phases[k][1] for r in done if k in r.phases})
        mean = float(np.mean(ds))
        out[k] = {"mean_s": round(mean, 3), "share": round(mean / total, 3) if total > 0 else 0.0,
                  "method": "/".join(methods)}
    return out


@dataclass
class Report:
    """The run's record as it goes."""

    bricks: list[BrickRecord] = field(default_factory=list)
    faults: list[dict] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    loc_errors: list[float] = field(default_factory=list)  # [m] per localisation
    stop_offsets: dict[str, dict] = field(default_factory=dict)  # per station: corrections, final offset
    frames: list = field(default_factory=list)
    lintels: list[dict] = field(default_factory=list)  # per SetLintel of the run: id, set, time_s
    calibration: dict | None = None  # the arm's zero calibration (sim.execute.phases.calibrate), if run
    homing: dict | None = None  # when each part of homing ended [s] (sim.execute.phases.home)

    def brick(self, bid: str, station: str | None, reason: str | None = None) -> BrickRecord:
        r = BrickRecord(bid, station, reason=reason)
        self.bricks.append(r)
        return r

    def fault(self, kind: str, message: str, station: str | None, time_s: float, **extra) -> dict:
        f = {"kind": kind, "time_s": round(time_s, 4), "station": station, "message": message}
        f.update(extra)
        self.faults.append(f)
        log.warning("sim fault %s: %s", kind, message)
        return f

    @property
    def placement_errors_mm(self) -> list[float]:
        return [r.error * 1e3 for r in self.bricks if r.placed]

    def document(self, *, planned: int, stations: list[dict], sim_time: float, loop_wall: float, loop_cpu: float,
                 prepare_wall: float, total_wall: float, ticks: int, compiled_ticks: int, drive: str, seed: int,
                 recompiles: int) -> dict:
        """The ``wallbuilder/simulation@1`` document; ``stations`` (id, x, y, yaw, bricks) as run."""
        done = [r for r in self.bricks if r.path_error is not None]
        pe = _stats(self.placement_errors_mm)
        ae = _stats([r.arm_error * 1e3 for r in self.bricks if r.placed])
        af = _stats([r.arm_error_final * 1e3 for r in self.bricks if r.placed and r.arm_error_final is not None])
        ad = _stats([r.arm_dynamic * 1e3 for r in self.bricks if r.placed and r.arm_dynamic is not None])
        ct = _stats([r.cycle_time for r in done])
        mean_ct = ct[2]
        loc = [e * 1e3 for e in self.loc_errors]
        return {
            "schema": SCHEMA,
            "bricks_planned": planned,
            "bricks_placed": sum(1 for r in self.bricks if r.placed),
            "placement_error_mm": {"max": round(pe[0], 4), "p95": round(pe[1], 4), "mean": round(pe[2], 4)},
            # the worst over each placement's settle window, where the window ended, and its
            # dynamic part (the vibration: the worst distance from where the window ended)
            "arm_positioning_error_mm": {"max": round(ae[0], 4), "p95": round(ae[1], 4),
                                         "final_max": round(af[0], 4), "dynamic_max": round(ad[0], 4)},
            # the worst deviation from the lines, and without each line's static offset
            "path_error_mm": {"max": round(max((r.path_error * 1e3 for r in done), default=0.0), 4),
                              "dynamic_max": round(max((r.path_dynamic * 1e3 for r in done
                                                        if r.path_dynamic is not None), default=0.0), 4)},
            # the transmissions wound up by the transfers' accelerations, seen at the tool (tool
            # point against the forward kinematics of the motor sides), each transfer's median removed
            "transfer_windup_mm": {"max": round(max((r.windup * 1e3 for r in done if r.windup is not None),
                                                    default=0.0), 4)},
            "cycle_time_s": {"mean": round(mean_ct, 3), "p95": round(ct[1], 3)},
            "bricks_per_hour": round(3600.0 / mean_ct, 1) if mean_ct > 0 else 0.0,
            # the whole run's rate: placed bricks over the simulated time (drives, homing,
            # localisation and levelling included)
            "bricks_per_hour_overall": round(3600.0 * sum(1 for r in self.bricks if r.placed) / sim_time, 1)
            if sim_time > 0 else 0.0,
            "cycle_phases": phase_breakdown(self.bricks),
            "cycle_bound_s": _bound_stats(done, mean_ct),
            "sim_time_s": round(sim_time, 3),
            "wall_time_s": round(loop_wall, 3),
            "realtime_factor": round(sim_time / loop_wall, 2) if loop_wall > 0 else 0.0,
            "planning_wall_time_s": round(prepare_wall, 3),
            # CPU time of this thread in the loop: the realtime factor without the machine's load
            "loop_cpu_time_s": round(loop_cpu, 3),
            "cpu_realtime_factor": round(sim_time / loop_cpu, 2) if loop_cpu > 0 else 0.0,
            "total_wall_time_s": round(total_wall, 3),
            # servo ticks run, and how many of them in the compiled kernel (motion.control.fast)
            "servo_ticks": ticks,
            "compiled_ticks": compiled_ticks,
            "faults": self.faults,
            "bricks": [r.to_json() for r in self.bricks],
            "lintels": self.lintels,
            "drive": drive,
            "seed": seed,
            "stations": [{**s, **self.stop_offsets.get(s["id"], {})} for s in stations],
            "recompiles": recompiles,
            "localisation_error_mm": {"max": round(max(loc, default=0.0), 4),
                                      "mean": round(float(np.mean(loc)) if loc else 0.0, 4)},
            "warnings": self.warnings,
            **({"zero_calibration": self.calibration} if self.calibration is not None else {}),
            **({"homing": self.homing} if self.homing is not None else {}),
        }
