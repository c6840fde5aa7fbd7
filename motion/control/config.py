"""Configuration of the control core: per-axis gains, limits and homing data, per group.

The single source is the robot description (``data/robots/construction-robot.yaml``): its
``control`` section gives the servo period and, per group (``arm``, ``vehicle``, ``leveling``),
the axis names and the PID + feed-forward gains, following-error limits and in-position bands;
the joint / wheel / steering / levelling sections give the soft limits, v/a/j limits and encoder
resolutions. :func:`control_spec_from_robot` reads all of that from the raw description
(``Robot.raw`` or the YAML dict), so nothing is repeated here. Tests and other plants build a
:class:`ControlSpec` explicitly with :func:`group_spec`.

Control law (per axis, evaluated every servo period ``dt`` [s]):

    e = q_ref - q                                  [rad | m]
    u = kvff*qd_ref + kaff*qdd_ref + kp*e + ki*sum(e*dt) + kd*(e - e_prev)/dt

``u`` is the drive command in the group's ``command`` unit: ``"velocity"`` (a speed reference
[rad/s | m/s] to a frequency converter's speed loop, as in the robot description) or
``"torque"`` [N m | N]. Gains carry the matching units (for velocity: kp [1/s], ki [1/s^2],
kd [-], kvff [-], kaff [s]). The integrator term ``ki*sum(e dt)`` is clamped to ``+-i_limit``
(anti-windup) and ``u`` to ``+-u_max`` (output saturation).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Any, Mapping, Sequence

import numpy as np

from motion.control.errors import ControlConfigError

GROUP_ORDER = ("arm", "vehicle", "leveling")
COMMAND_KINDS = ("velocity", "torque")


@dataclass(frozen=True)
class AxisSpec:
    """One servo axis. Positions in the joint's unit ([rad] or [m]); ``inf`` limits mean none."""

    name: str
    kp: float
    ki: float = 0.0
    kd: float = 0.0
    kvff: float = 0.0
    kaff: float = 0.0
    u_max: float = math.inf          # output saturation [command unit]
    i_limit: float = math.inf        # |ki * integral| limit [command unit]
    fe_limit: float = math.inf       # following-error limit [rad | m]
    in_position: float = 1e-4        # settled band [rad | m]
    soft_min: float = -math.inf      # [rad | m]
    soft_max: float = math.inf       # [rad | m]
    v_max: float = 1.0               # [unit/s]
    a_max: float = 1.0               # [unit/s^2]
    j_max: float = 10.0              # [unit/s^3]
    decel: float | None = None       # controlled-stop deceleration [unit/s^2] (default a_max)
    estop_decel: float | None = None  # emergency-stop deceleration (default 2 a_max)
    resolution: float = 1e-6         # encoder count [rad | m]
    home_switch: str = "lower"       # "lower" | "upper" | "none" (zero set where it stands)
    home_speed: float | None = None  # breakpoint-move speed [unit/s] (default v_max / 4)
    home_switch_position: float | None = None  # position assigned at the switch (default soft
    #                                            limit -/+ switch_margin)
    switch_margin: float = 0.005     # hard switch beyond the soft limit [rad | m]
    home_backoff: float = 0.01       # move off the switch after zeroing [rad | m]
    home_max_travel: float = math.inf  # give up the search after this travel [rad | m]

    @property
    def stop_decel(self) -> float:
        return self.a_max if self.decel is None else self.decel

    @property
    def emergency_decel(self) -> float:
        return 2.0 * self.a_max if self.estop_decel is None else self.estop_decel

    @property
    def switch_position(self) -> float:
        """Position [rad | m] of the homing switch in the axis' own coordinates."""
        if self.home_switch_position is not None:
            return self.home_switch_position
        if self.home_switch == "upper":
            return self.soft_max + self.switch_margin
        if self.home_switch == "lower":
            return self.soft_min - self.switch_margin
        return 0.0


@dataclass(frozen=True)
class GroupSpec:
    """An axis group (coordinated axes of one motion controller)."""

    name: str
    axes: tuple[AxisSpec, ...]
    command: str = "velocity"
    settle_time: float = 0.5   # [s] after the reference ends, wait this long at most for in-position

    @property
    def n(self) -> int:
        return len(self.axes)

    @property
    def axis_names(self) -> tuple[str, ...]:
        return tuple(a.name for a in self.axes)

    def validate(self) -> "GroupSpec":
        """Raise :class:`ControlConfigError` naming the first bad field (``control.groups.arm.kp[1]``)."""
        if self.command not in COMMAND_KINDS:
            raise ControlConfigError(f"command must be one of {COMMAND_KINDS}", path=f"control.groups.{self.name}.command")
        for i, a in enumerate(self.axes):
            def bad(field: str, why: str) -> None:
                raise ControlConfigError(f"{a.name}: {field} {why}", path=f"control.groups.{self.name}.{field}[{i}]")
            for f in ("kp", "ki", "kd", "kvff", "kaff"):
                v = getattr(a, f)
                if not (math.isfinite(v) and v >= 0):
                    bad(f, f"must be finite and >= 0, got {v}")
            for f in ("u_max", "i_limit", "fe_limit", "in_position", "v_max", "a_max", "j_max", "resolution"):
                v = getattr(a, f)
                if not v > 0:
                    bad(f, f"must be > 0, got {v}")
            if not a.soft_min < a.soft_max:
                bad("soft_min", f"must be below soft_max ({a.soft_min} >= {a.soft_max})")
            if a.home_switch not in ("lower", "upper", "none"):
                bad("home_switch", f"must be lower, upper or none, got {a.home_switch!r}")
        return self

    def column(self, attr: str) -> np.ndarray:
        """One attribute of every axis as a float array (n,)."""
        return np.array([float(getattr(a, attr)) for a in self.axes], dtype=float)


@dataclass(frozen=True)
class ControlSpec:
    """Servo period and the groups, in controller order."""

    period: float = 0.001
    groups: tuple[GroupSpec, ...] = field(default_factory=tuple)

    def group(self, name: str) -> GroupSpec:
        for g in self.groups:
            if g.name == name:
                return g
        raise ControlConfigError(f"no axis group {name!r} (have {[g.name for g in self.groups]})",
                                 path=f"control.groups.{name}")

    def with_group(self, group: GroupSpec) -> "ControlSpec":
        """A copy with ``group`` replacing the group of the same name (or appended)."""
        names = [g.name for g in self.groups]
        if group.name in names:
            gs = tuple(group if g.name == group.name else g for g in self.groups)
        else:
            gs = self.groups + (group,)
        return replace(self, groups=gs)

    def only(self, names: Sequence[str]) -> "ControlSpec":
        return replace(self, groups=tuple(self.group(n) for n in names))


def group_spec(name: str, axis_names: Sequence[str], *, command: str = "velocity",
               settle_time: float = 0.5, **columns: Any) -> GroupSpec:
    """Build a group from per-axis columns: ``kp=[...]`` (a list, one per axis) or a scalar for all."""
    n = len(axis_names)
    axes = []
    for i, an in enumerate(axis_names):
        kw = {}
        for key, val in columns.items():
            if isinstance(val, (list, tuple, np.ndarray)):
                if len(val) != n:
                    raise ControlConfigError(f"{key} has {len(val)} values for {n} axes",
                                             path=f"control.groups.{name}.{key}")
                kw[key] = val[i] if isinstance(val[i], str) else float(val[i])
            else:
                kw[key] = val
        axes.append(AxisSpec(name=str(an), **kw))
    if command not in COMMAND_KINDS:
        raise ControlConfigError(f"command must be one of {COMMAND_KINDS}", path=f"control.groups.{name}.command")
    return GroupSpec(name=name, axes=tuple(axes), command=command, settle_time=settle_time)


# ---------------------------------------------------------------------------------------------
# from the robot description

_GAIN_KEYS = {"kp": "kp", "ki": "ki", "kd": "kd", "kvff": "kvff", "kaff": "kaff",
              "following_error_limit": "fe_limit", "in_position": "in_position",
              "u_max": "u_max", "command_limit": "u_max", "i_limit": "i_limit",
              "integrator_limit": "i_limit", "decel": "decel", "estop_decel": "estop_decel",
              "home_switch": "home_switch", "home_speed": "home_speed",
              "home_backoff": "home_backoff", "switch_margin": "switch_margin"}


def _resolution(enc: Mapping[str, Any] | None, revolute: bool) -> float:
    if not enc:
        return 1e-6
    cpr = float(enc.get("counts_per_rev", 8192))
    if "lead" in enc:
        return float(enc["lead"]) / cpr
    gear = float(enc.get("gear_ratio", 1.0))
    return 2.0 * math.pi / (cpr * gear) if revolute else 1.0 / (cpr * gear)


def _axis_limits(raw: Mapping[str, Any]) -> dict[str, dict[str, Any]]:
    """Soft limits, v/a/j limits and encoder resolution of every named axis of the description."""
    out: dict[str, dict[str, Any]] = {}
    arm = raw.get("arm", {}) or {}
    for j in arm.get("joints", []) or []:
        out[j["name"]] = dict(soft_min=float(j.get("min", -math.inf)), soft_max=float(j.get("max", math.inf)),
                              v_max=float(j.get("v_max", 1.0)), a_max=float(j.get("a_max", 1.0)),
                              j_max=float(j.get("j_max", 10.0)),
                              resolution=_resolution(j.get("encoder"), j.get("type", "revolute") == "revolute"))
    plat = raw.get("platform", {}) or {}
    wheels = plat.get("wheels", {}) or {}
    for w in wheels.get("driven", []) or []:
        out["drive_" + w] = dict(v_max=float(wheels.get("drive_v_max", 1.0)),
                                 a_max=float(wheels.get("drive_a_max", 1.0)),
                                 j_max=float(wheels.get("drive_j_max", 10.0)),
                                 resolution=_resolution(wheels.get("drive_encoder"), True),
                                 home_switch="none")
    st = plat.get("steering")
    if st:
        out["steering"] = dict(soft_min=float(st.get("min", -math.inf)), soft_max=float(st.get("max", math.inf)),
                               v_max=float(st.get("v_max", 1.0)), a_max=float(st.get("a_max", 1.0)),
                               j_max=float(st.get("j_max", 10.0)),
                               resolution=_resolution(st.get("encoder"), True))
    lev = raw.get("leveling", {}) or {}
    for name in (lev.get("actuators", {}) or {}):
        out["lev_" + name] = dict(soft_min=float(lev.get("stroke_min", -math.inf)),
                                  soft_max=float(lev.get("stroke_max", math.inf)),
                                  v_max=float(lev.get("speed", 0.01)), a_max=float(lev.get("a_max", 0.02)),
                                  j_max=float(lev.get("j_max", 0.2)),
                                  resolution=_resolution(lev.get("encoder"), False),
                                  switch_margin=0.002)
    return out


def control_spec_from_robot(robot: Any, groups: Sequence[str] | None = None) -> ControlSpec:
    """The :class:`ControlSpec` of a robot description.

    ``robot`` is a ``motion.robot.Robot`` (its ``raw`` dict is read), the raw description dict,
    or a :class:`ControlSpec` (returned as is). ``groups`` selects and orders groups (default:
    arm, vehicle, leveling as present). Defaults where the description is silent: ``u_max`` =
    2 v_max (velocity command), ``i_limit`` = 0.5 v_max, controlled-stop decel = a_max,
    emergency decel = 2 a_max, homing speed v_max/4 toward the lower switch (none for wheels).
    """
    if isinstance(robot, ControlSpec):
        return robot if groups is None else robot.only(groups)
    raw = getattr(robot, "raw", robot)
    if not isinstance(raw, Mapping):
        raise ControlConfigError("robot description must be a Robot, a dict or a ControlSpec", path="control")
    ctrl = raw.get("control")
    if not isinstance(ctrl, Mapping):
        raise ControlConfigError("the robot description has no control section", path="control")
    period = float(ctrl.get("servo_period", 0.001))
    if not (period > 0):
        raise ControlConfigError("servo_period must be > 0 [s]", path="control.servo_period")
    gdefs = ctrl.get("groups", {}) or {}
    limits = _axis_limits(raw)
    names = list(groups) if groups is not None else [g for g in GROUP_ORDER if g in gdefs] + \
        [g for g in gdefs if g not in GROUP_ORDER]
    out = []
    for gname in names:
        if gname not in gdefs:
            raise ControlConfigError(f"no group {gname!r} in the control section", path=f"control.groups.{gname}")
        gd = gdefs[gname]
        axis_names = list(gd.get("axes", []))
        if not axis_names:
            raise ControlConfigError("group lists no axes", path=f"control.groups.{gname}.axes")
        command = str(gd.get("command", ctrl.get("command", "velocity")))
        if command not in COMMAND_KINDS:
            raise ControlConfigError(f"command must be one of {COMMAND_KINDS}", path=f"control.groups.{gname}.command")
        axes = []
        for i, an in enumerate(axis_names):
            kw: dict[str, Any] = dict(limits.get(an, {}))
            for key, attr in _GAIN_KEYS.items():
                if key in gd:
                    vals = gd[key]
                    if isinstance(vals, (list, tuple)):
                        if len(vals) != len(axis_names):
                            raise ControlConfigError(f"{len(vals)} values for {len(axis_names)} axes",
                                                     path=f"control.groups.{gname}.{key}")
                        v = vals[i]
                    else:
                        v = vals
                    kw[attr] = v if isinstance(v, str) else float(v)
            if "kp" not in kw:
                raise ControlConfigError("kp missing", path=f"control.groups.{gname}.kp")
            vmax = kw.get("v_max", 1.0)
            if command == "velocity":
                kw.setdefault("u_max", 2.0 * vmax)
                kw.setdefault("i_limit", 0.5 * vmax)
            kw.setdefault("home_backoff", min(0.01, 0.25 * (kw.get("soft_max", math.inf) - kw.get("soft_min", -math.inf))))
            axes.append(AxisSpec(name=str(an), **kw))
        out.append(GroupSpec(name=gname, axes=tuple(axes), command=command,
                             settle_time=float(gd.get("settle_time", 0.5))))
    return ControlSpec(period=period, groups=tuple(out))
