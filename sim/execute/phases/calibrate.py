"""The arm's zero calibration after the first homing (:mod:`motion.calibration`): the arm visits
the calibration poses, a laser tracker (:meth:`sim.plant.MujocoPlant.read_tracker`) reads the
tool point at each, and the controller takes the solved joint zero offsets
(:meth:`motion.control.MotionController.calibrate_zero`), keeping them for every later homing.

What a robot does once at commissioning (and after a crash or a motor change); here the machine
is the seed's (its switches trip where the seed put them), so each run commissions it once, at
its start, and its time counts in the run's (``SimOptions.calibrate``; ``zero_calibration`` in
the document: the offsets found, the poses, the time)."""
from __future__ import annotations

import numpy as np

from motion.calibration import calibration_poses, solve_zero_offsets
from motion.errors import MotionError
from motion.progress import report
from sim.execute.clock import Wait

POSE_TIMEOUT = 30.0  # [s] per calibration pose
DWELL = 0.3  # [s] at each pose before reading (the structure's ringing dies down)
READS = 10  # tracker readings averaged per pose
READ_EVERY = 10  # [ticks] between readings


def calibrate(ex, between=None) -> bool:
    """Run the zero calibration of the arm (the arm at rest, homed); False (fault recorded) if
    a pose is not reached. The arm ends at its home pose. ``between()``, when given, is called
    before each move (what the other groups do meanwhile: :mod:`.home`)."""
    report(ex.progress, "simulate: zero calibration", 0, 1)
    rig, clock = ex.rig, ex.clock
    mc, plant = rig.mc, rig.plant
    t0 = plant.time
    if rig.statics is not None:
        rig.statics.payload = 0.0  # nothing in the gripper
    try:
        poses = calibration_poses(ex.robot.arm)
    except MotionError as exc:
        ex.report.warnings.append(f"zero calibration skipped: {exc.message}")
        return True
    q_cmd, p_meas = [], []
    for q in list(poses) + [ex.robot.arm.home]:
        if between is not None:
            between()
        mc.load_move("arm", q)
        mc.start("arm")
        if clock.wait("arm", POSE_TIMEOUT) is not Wait.DONE:
            ex.fault("calibration", "a zero calibration pose was not reached", None, control=True)
            return False
        if len(q_cmd) == len(poses):
            break  # back home
        clock.run_for(DWELL)
        reads = []
        for _ in range(READS):
            clock.ticks(READ_EVERY)
            reads.append(plant.read_tracker())
        q_cmd.append(mc.reference("arm"))
        p_meas.append(np.mean(reads, axis=0))
    delta = solve_zero_offsets(ex.robot.arm, np.array(q_cmd), np.array(p_meas))
    mc.calibrate_zero("arm", delta)
    ex.report.calibration = {"axes": list(mc.group("arm").spec.axis_names),
                             "offsets_um_or_urad": [round(float(v) * 1e6, 2) for v in delta],
                             "poses": len(poses), "time_s": round(plant.time - t0, 3)}
    return True
