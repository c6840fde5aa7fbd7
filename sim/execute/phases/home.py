"""Homing: breakpoint moves of every group to its limit switches, then the nominal levelling
strokes and the arm's home pose; the first time, the arm's zero calibration
(:mod:`.calibrate`).

Where the robot description lets the arm move while the jacks run
(``leveling.arm_moves_while_levelling``, as at a stop's levelling: :mod:`.station`), the arm
goes to its home pose and runs its zero calibration as soon as its own homing is done, while the
jacks still home (at a quarter of their 10 mm/s) and then move to their nominal strokes (issue
18, item 2: overlap what can overlap): the calibration's tracker reads the tool point in the arm
base frame, which the deck's slow rise and fall on its jacks does not move (its accelerations
are a fiftieth of a g at most). The calibration starts from where the arm homed (its first
pose is about as far as the home pose) and ends at the home pose. Otherwise the jacks finish
first, as before. On the garden (the arm homes in 23.1 s, the jacks in 28.5 s, their nominal
move 5.8 s, the calibration 19.3 s from the home pose): homing to calibrated 53.9 -> 48.4 s; the
arm is now the critical path (its homing, 6 s to its first pose, the calibration).
``ex.report.homing`` records when each part ended [s from the start of homing]."""
from __future__ import annotations

from motion.progress import report
from sim.execute.clock import Wait
from sim.execute.phases.calibrate import calibrate

HOMING_TIMEOUT = 180.0  # [s] per group
HOME_POSE_TIMEOUT = 120.0  # [s]


def _wait(ex, group: str, timeout: float, homing: bool) -> bool:
    r = ex.clock.wait(group, timeout)
    if r is not Wait.DONE:
        msg = f"homing the {group} group ended: {r.value}" if homing else f"moving {group} to its home pose failed"
        ex.fault("homing", msg, None, control=True)
        return False
    return True


def home(ex) -> bool:
    """Home every group; False (fault recorded) if one does not get there."""
    report(ex.progress, "simulate: homing", 0, 1)
    mc, plant = ex.rig.mc, ex.rig.plant
    t0 = plant.time
    rec: dict = {}
    for g in ("leveling", "arm", "vehicle"):
        mc.home(g)
    overlap = bool(ex.robot.leveling.arm_may_move)
    first = ("arm", "vehicle") if overlap else ("leveling", "arm", "vehicle")
    for g in first:
        if not _wait(ex, g, HOMING_TIMEOUT, True):
            return False
        rec[f"{g}_homed_s"] = round(plant.time - t0, 3)
    if overlap:  # the arm calibrates (else goes to its home pose) while the jacks still home
        jacks = {"started": False}

        def nominal() -> None:  # the jacks to their nominal strokes as soon as their homing is done
            if jacks["started"] or mc.group("leveling").busy:
                return
            jacks["started"] = True
            if ex.clock.wait("leveling", 0.0) is Wait.DONE:
                rec["leveling_homed_s"] = round(plant.time - t0, 3)
                mc.load_move("leveling", [ex.robot.leveling.stroke_nominal] * 4)
                mc.start("leveling")

        if ex.opt.calibrate and ex.report.calibration is None:  # commissioning: once; ends at home
            if not calibrate(ex, between=nominal):
                return False
            rec["arm_calibrated_s"] = round(plant.time - t0, 3)
        else:
            mc.load_move("arm", ex.robot.arm.home)
            mc.start("arm")
            if not _wait(ex, "arm", HOME_POSE_TIMEOUT, False):
                return False
        if not jacks["started"] and not _wait(ex, "leveling", HOMING_TIMEOUT, True):
            return False
        nominal()
        if "leveling_homed_s" not in rec:  # its homing ended in a fault
            return _wait(ex, "leveling", 0.0, True)
        if not _wait(ex, "leveling", HOME_POSE_TIMEOUT, False):
            return False
    else:
        mc.load_move("leveling", [ex.robot.leveling.stroke_nominal] * 4)
        mc.load_move("arm", ex.robot.arm.home)
        mc.start("leveling", "arm")
        for g in ("leveling", "arm"):
            if not _wait(ex, g, HOME_POSE_TIMEOUT, False):
                return False
    rec["home_pose_s"] = round(plant.time - t0, 3)
    ex.report.homing = rec
    if not overlap and ex.opt.calibrate and ex.report.calibration is None:  # commissioning: once
        if not calibrate(ex):
            return False
        rec["arm_calibrated_s"] = round(plant.time - t0, 3)
    return True
