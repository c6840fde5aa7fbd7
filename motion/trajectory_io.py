"""Per-cycle joint trajectories out: a plain CSV and JSON shaped like ROS 2
``trajectory_msgs/msg/JointTrajectory`` (to replay in RViz or feed another controller).

A *cycle* is one brick's arm motion: :class:`Cycle` holds its samples ``t`` (k,) [s] from the
cycle's start, positions ``q``, velocities ``qd`` and accelerations ``qdd`` (k, n) in joint
units (rad or m, per s, per s^2) for the joints ``names`` (by default the arm's five,
``theta1, d2, d3, theta4, theta5``, the URDF export's actuated joint names), and the absolute
start time ``t0`` [s] (in the program or the simulation). ``with_passive`` adds the URDF's
passive linkage joints (:func:`motion.export_urdf.urdf_joint_positions`) so that
robot_state_publisher can pose every link.

The JSON document (``wallbuilder/joint-trajectories@1``)::

    {"schema": ..., "source": "program" | "simulation", "joint_names": [...],
     "cycles": [{"brick": id, "station": id, "start_s": t0,
                 "trajectory": {"header": {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": "arm_base"},
                                "joint_names": [...],
                                "points": [{"positions": [...], "velocities": [...],
                                            "accelerations": [...], "effort": [],
                                            "time_from_start": {"sec": s, "nanosec": ns}}, ...]}}]}

Each ``trajectory`` is exactly a JointTrajectory message as ``rosidl`` / ``ros2 topic pub``
YAML-JSON takes it. The CSV has one row per sample: ``cycle, brick, station, t`` (absolute
[s]), ``time_from_start`` [s], then ``<joint>`` position, ``<joint>_vel``, ``<joint>_acc``.
"""
from __future__ import annotations

import csv
import io
import math
from dataclasses import dataclass

import numpy as np

from motion.arm import JOINT_NAMES
from motion.errors import MotionError

SCHEMA = "wallbuilder/joint-trajectories@1"
DEFAULT_RATE_HZ = 100.0  # [Hz] export rate (servo-rate samples decimated; controllers interpolate)


@dataclass(frozen=True, eq=False)
class Cycle:
    """One brick's joint trajectory (see the module docstring)."""

    brick: str
    station: str | None
    t0: float  # [s] absolute start
    t: np.ndarray  # (k,) [s] from the cycle's start
    q: np.ndarray  # (k, n)
    qd: np.ndarray  # (k, n)
    qdd: np.ndarray  # (k, n)
    names: tuple[str, ...] = JOINT_NAMES


def decimate(cycle: Cycle, rate_hz: float = DEFAULT_RATE_HZ) -> Cycle:
    """``cycle`` at about ``rate_hz`` [Hz] (every m-th sample; the last sample is kept)."""
    if not (math.isfinite(rate_hz) and rate_hz > 0):
        raise MotionError(f"rate_hz must be > 0, got {rate_hz}", code="invalid_argument", path="rate_hz")
    if len(cycle.t) < 3:
        return cycle
    dt = float(np.median(np.diff(cycle.t)))
    step = max(1, int(round(1.0 / (rate_hz * dt)))) if dt > 0 else 1
    idx = np.arange(0, len(cycle.t), step)
    if idx[-1] != len(cycle.t) - 1:
        idx = np.append(idx, len(cycle.t) - 1)
    return Cycle(cycle.brick, cycle.station, cycle.t0, cycle.t[idx], cycle.q[idx], cycle.qd[idx], cycle.qdd[idx],
                 cycle.names)


def with_passive(cycle: Cycle, arm) -> Cycle:
    """``cycle`` (the five arm joints) with the URDF export's passive linkage joints added, in
    :data:`motion.export_urdf.URDF_JOINTS` order; their rates by finite differences."""
    from motion.export_urdf import URDF_JOINTS, urdf_joint_positions

    if tuple(cycle.names) != JOINT_NAMES:
        raise MotionError("with_passive needs the five arm joints", code="invalid_argument")
    q = urdf_joint_positions(arm, cycle.q)
    if len(cycle.t) >= 2:
        qd = np.gradient(q, cycle.t, axis=0)
        qdd = np.gradient(qd, cycle.t, axis=0)
    else:
        qd = qdd = np.zeros_like(q)
    active = [URDF_JOINTS.index(n) for n in JOINT_NAMES]  # keep the exact rates of the axes
    qd[:, active], qdd[:, active] = cycle.qd, cycle.qdd
    return Cycle(cycle.brick, cycle.station, cycle.t0, cycle.t, q, qd, qdd, URDF_JOINTS)


def _duration(t: float) -> dict:
    """builtin_interfaces/Duration {sec, nanosec} of ``t`` >= 0 [s]."""
    ns = int(round(float(t) * 1e9))
    return {"sec": ns // 1_000_000_000, "nanosec": ns % 1_000_000_000}


def joint_trajectory_msg(cycle: Cycle, frame_id: str = "arm_base", digits: int = 7) -> dict:
    """``cycle`` as a ROS 2 ``trajectory_msgs/JointTrajectory`` (a dict of plain lists)."""
    r = lambda a: np.round(a, digits).tolist()  # noqa: E731
    q, qd, qdd = r(cycle.q), r(cycle.qd), r(cycle.qdd)
    points = [{"positions": q[i], "velocities": qd[i], "accelerations": qdd[i], "effort": [],
               "time_from_start": _duration(cycle.t[i])} for i in range(len(cycle.t))]
    return {"header": {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": frame_id},
            "joint_names": list(cycle.names), "points": points}


def trajectories_json(cycles: list[Cycle], source: str, frame_id: str = "arm_base") -> dict:
    """The ``wallbuilder/joint-trajectories@1`` document of ``cycles``."""
    names = list(cycles[0].names) if cycles else list(JOINT_NAMES)
    return {"schema": SCHEMA, "source": source, "units": "SI (rad, m; per s, per s^2)", "joint_names": names,
            "cycles": [{"brick": c.brick, "station": c.station, "start_s": round(float(c.t0), 6),
                        "trajectory": joint_trajectory_msg(c, frame_id)} for c in cycles]}


def trajectories_csv(cycles: list[Cycle], digits: int = 7) -> str:
    """``cycles`` as CSV text (see the module docstring)."""
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    names = list(cycles[0].names) if cycles else list(JOINT_NAMES)
    w.writerow(["cycle", "brick", "station", "t", "time_from_start"] + names + [f"{n}_vel" for n in names]
               + [f"{n}_acc" for n in names])
    fmt = f"{{:.{digits}g}}".format
    for k, c in enumerate(cycles):
        data = np.column_stack([c.t0 + c.t, c.t, c.q, c.qd, c.qdd])
        for row in data:
            w.writerow([k, c.brick, c.station or ""] + [fmt(v) for v in row])
    return out.getvalue()


def cycles_from_series(series: dict, ends: list[tuple[str, str | None, float]], axes=JOINT_NAMES,
                       signal: str = "reference") -> list[Cycle]:
    """Split a simulation's control series into cycles.

    ``series``: the control-core trace (``t`` (k,), ``q``/``qd`` measured and ``q_ref``/``qd_ref``
    commanded (k, N), ``axes`` the N axis names); ``ends``: (brick, station, t_place [s]) of
    every placed brick in build order. Cycle i runs from the previous brick's placement (the
    series' start for the first) to its own, so a station's first cycle also holds the drive
    and levelling before it (the arm standing still). ``signal``: ``reference`` (what the
    controller commanded: q_ref, qd_ref) or ``measured`` (encoders: q, qd); accelerations are
    finite differences of the velocities.
    """
    if signal not in ("reference", "measured"):
        raise MotionError(f"signal must be reference or measured, got {signal!r}", code="invalid_argument",
                          path="signal")
    t = np.asarray(series["t"], dtype=float)
    cols = list(series.get("axes") or [])
    try:
        idx = [cols.index(a) for a in axes]
    except ValueError:
        raise MotionError(f"the series has axes {cols}, not all of {list(axes)}", code="invalid_argument") from None
    q = np.asarray(series["q_ref" if signal == "reference" else "q"], dtype=float)[:, idx]
    qd = np.asarray(series["qd_ref" if signal == "reference" else "qd"], dtype=float)[:, idx]
    out = []
    start = 0
    for brick, station, t_end in ends:
        stop = int(np.searchsorted(t, t_end, side="right"))
        if stop - start >= 2:
            ts = t[start:stop]
            qdd = np.gradient(qd[start:stop], ts, axis=0)
            out.append(Cycle(brick, station, float(ts[0]), ts - ts[0], q[start:stop], qd[start:stop], qdd,
                             tuple(axes)))
        start = max(stop - 1, 0)  # the boundary sample ends one cycle and starts the next
    return out
