"""The mortar applicator's deck mounts in the robot description (``mortar_applicator``).

The applicator (the nozzle the held brick's bed face passes over) clamps onto one of the
``mounts`` on the platform; the program names the mount each station uses (:mod:`kbts.applicator`).
A mount is the held brick's centre at mid-pass (x, y, z [m]) and the pass direction (yaw [rad])
in the platform frame (origin on the floor at the footprint centre, x forward, z up; deck at
the nominal levelling stroke). A description without the section has the one mount ``right``
of :data:`DEFAULT_MOUNT` (the brick cycle's long-standing default, beside the deck).

``body`` [m]: the applicator's nozzle block and bracket as a box under the held brick at
mid-pass (along the pass beyond the pass length, across it, height), ``body_gap`` [m] between
the held brick's bed face and the nozzle; the collision checks use them
(:mod:`kbts.applicator_body`). Without them, :data:`DEFAULT_BODY` and :data:`DEFAULT_BODY_GAP`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from motion.errors import RobotDescriptionError

# platform frame: 0.78 m right of the arm column of the platform's arm base (0.30, 0, 0.55)
DEFAULT_MOUNT = (0.10, -0.75, 0.75, 0.0)
DEFAULT_BODY = (0.10, 0.20, 0.25)  # [m] along the pass (beyond its length), across, height
DEFAULT_BODY_GAP = 0.005  # [m] held brick's bed face to the nozzle at mid-pass


@dataclass(frozen=True)
class MortarApplicatorSpec:
    """Mounts (name -> (x, y, z [m], yaw [rad]), platform frame), the ``default`` one, and the
    applicator's ``body`` box [m] and ``body_gap`` [m] (module docstring)."""

    mounts: dict
    default: str
    body: tuple[float, float, float] = DEFAULT_BODY
    body_gap: float = DEFAULT_BODY_GAP

    def in_arm_frame(self, name: str, arm_base) -> tuple[float, float, float, float]:
        """Mount ``name`` in the arm base frame given the platform's ``arm_base`` (x, y, z [m],
        yaw [rad]): what :class:`motion.pickplace.CycleParams.mortar_station` takes."""
        x, y, z, yaw = self.mounts[name]
        ax, ay, az, ayaw = (float(v) for v in arm_base)
        c, s = math.cos(ayaw), math.sin(ayaw)
        dx, dy = x - ax, y - ay
        return (c * dx + s * dy, -s * dx + c * dy, z - az, math.remainder(yaw - ayaw, 2 * math.pi))


def parse_mortar_applicator(doc: dict) -> MortarApplicatorSpec:
    """The ``mortar_applicator`` section (optional); errors name the field."""
    sec = doc.get("mortar_applicator")
    if sec is None:
        return MortarApplicatorSpec({"right": DEFAULT_MOUNT}, "right")
    p0 = "mortar_applicator"
    if not isinstance(sec, dict):
        raise RobotDescriptionError("must be a mapping {mounts: {name: [x, y, z, yaw]}, default: name}", path=p0)
    mounts = sec.get("mounts")
    if not isinstance(mounts, dict) or not mounts:
        raise RobotDescriptionError("must name at least one mount: {name: [x, y, z, yaw]}", path=f"{p0}.mounts")
    out = {}
    for name, v in mounts.items():
        p = f"{p0}.mounts.{name}"
        if not isinstance(v, (list, tuple)) or len(v) != 4:
            raise RobotDescriptionError(f"must be 4 numbers [x, y, z (m), yaw (rad)], got {v!r}", path=p)
        for i, x in enumerate(v):
            if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(float(x)):
                raise RobotDescriptionError(f"must be a finite number, got {x!r}", path=f"{p}[{i}]")
        out[str(name)] = tuple(float(x) for x in v)
    default = sec.get("default", next(iter(out)))
    if not isinstance(default, str) or default not in out:
        raise RobotDescriptionError(f"must be one of the mounts ({', '.join(out)}), got {default!r}",
                                    path=f"{p0}.default")
    body = sec.get("body", list(DEFAULT_BODY))
    if not isinstance(body, (list, tuple)) or len(body) != 3:
        raise RobotDescriptionError(f"must be 3 numbers [along, across, height (m)], got {body!r}", path=f"{p0}.body")
    for i, x in enumerate(body):
        if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(float(x)) or float(x) <= 0:
            raise RobotDescriptionError(f"must be a positive number [m], got {x!r}", path=f"{p0}.body[{i}]")
    gap = sec.get("body_gap", DEFAULT_BODY_GAP)
    if isinstance(gap, bool) or not isinstance(gap, (int, float)) or not math.isfinite(float(gap)) or float(gap) < 0:
        raise RobotDescriptionError(f"must be a number >= 0 [m], got {gap!r}", path=f"{p0}.body_gap")
    return MortarApplicatorSpec(out, str(default), tuple(float(x) for x in body), float(gap))
