"""Load and validate the robot description (``data/robots/construction-robot.yaml``).

``load_robot(path=None) -> Robot``; every problem raises
:class:`motion.errors.RobotDescriptionError` whose ``path`` names the field
(``arm.joints[2].v_max``). All values are SI (m, rad, s, kg, N) as the YAML states.
The types returned are in :mod:`motion.robot_types` (re-exported here); ``Robot.raw`` keeps the
whole document.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from motion.arm import JOINT_NAMES, Arm
from motion.errors import RobotDescriptionError
from motion.robot_applicator import parse_mortar_applicator
from motion.robot_types import (  # noqa: F401 (re-exported: motion.robot.Robot, ...)
    EncoderSpec,
    AxisSpec,
    LinkSpec,
    WheelSpec,
    PlatformSpec,
    InclinometerSpec,
    LevelingSpec,
    GripperSpec,
    DriveSpec,
    LaserSpec,
    SensorsSpec,
    ControlGroup,
    ControlSpec,
    Robot,
    DRIVE_CONTROLS,
)

DEFAULT_PATH = Path(__file__).resolve().parents[1] / "data" / "robots" / "construction-robot.yaml"
_YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml when present: 0.043 -> 0.006 s a load




# ---------------------------------------------------------------------------- validation
def _fail(path: str, msg: str) -> None:
    raise RobotDescriptionError(msg, path=path)


def _section(d: Any, key: str, path: str) -> dict:
    p = f"{path}.{key}" if path else key
    if not isinstance(d, dict) or key not in d:
        _fail(p, "missing section")
    v = d[key]
    if not isinstance(v, dict):
        _fail(p, "must be a mapping")
    return v


def _num(d: dict, key: str, path: str, *, positive: bool = False, nonneg: bool = False,
         default: Any = ...) -> float:
    p = f"{path}.{key}" if path else key
    if key not in d:
        if default is not ...:
            return default
        _fail(p, "missing field")
    v = d[key]
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(float(v)):
        _fail(p, f"must be a finite number, got {v!r}")
    v = float(v)
    if positive and v <= 0:
        _fail(p, f"must be > 0, got {v}")
    if nonneg and v < 0:
        _fail(p, f"must be >= 0, got {v}")
    return v


def _vec(d: dict, key: str, path: str, n: int | None = None, *, positive: bool = False,
         nonneg: bool = False) -> tuple[float, ...]:
    p = f"{path}.{key}" if path else key
    if key not in d:
        _fail(p, "missing field")
    v = d[key]
    if not isinstance(v, (list, tuple)):
        _fail(p, f"must be a list of numbers, got {v!r}")
    if n is not None and len(v) != n:
        _fail(p, f"must have {n} values, got {len(v)}")
    out = []
    for i, x in enumerate(v):
        if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(float(x)):
            _fail(f"{p}[{i}]", f"must be a finite number, got {x!r}")
        if positive and x <= 0:
            _fail(f"{p}[{i}]", f"must be > 0, got {x}")
        if nonneg and x < 0:
            _fail(f"{p}[{i}]", f"must be >= 0, got {x}")
        out.append(float(x))
    return tuple(out)


def _str(d: dict, key: str, path: str, default: Any = ...) -> str:
    p = f"{path}.{key}" if path else key
    if key not in d:
        if default is not ...:
            return default
        _fail(p, "missing field")
    if not isinstance(d[key], str) or not d[key]:
        _fail(p, f"must be a non-empty string, got {d[key]!r}")
    return d[key]


def _encoder(d: dict, path: str) -> EncoderSpec:
    e = _section(d, "encoder", path)
    p = f"{path}.encoder"
    cpr = _num(e, "counts_per_rev", p, positive=True)
    if cpr != int(cpr):
        _fail(f"{p}.counts_per_rev", "must be an integer")
    gear = _num(e, "gear_ratio", p, positive=True, default=None)
    lead = _num(e, "lead", p, positive=True, default=None)
    if (gear is None) == (lead is None):
        _fail(p, "give exactly one of gear_ratio (revolute) or lead (ball screw)")
    return EncoderSpec(int(cpr), gear, lead)


def _axis(d: dict, path: str, *, name: str | None = None, kind: str = "revolute",
          drives: dict | None = None, limits: tuple[str, str, str] = ("v_max", "a_max", "j_max")) -> AxisSpec:
    nm = name or _str(d, "name", path)
    kind = _str(d, "type", path, default=kind)
    if kind not in ("revolute", "prismatic"):
        _fail(f"{path}.type", f"must be revolute or prismatic, got {kind!r}")
    lo, hi = _num(d, "min", path), _num(d, "max", path)
    if lo >= hi:
        _fail(f"{path}.max", f"must be > min ({lo}), got {hi}")
    v, a, j = (_num(d, k, path, positive=True) for k in limits)
    enc = _encoder(d, path)
    drive = _str(d, "drive", path)
    if drives is not None and drive not in drives:
        _fail(f"{path}.drive", f"unknown drive preset {drive!r} (have {sorted(drives)})")
    home = _num(d, "home", path, default=0.5 * (lo + hi) if not (lo <= 0.0 <= hi) else 0.0)
    if not lo <= home <= hi:
        _fail(f"{path}.home", f"must lie in [{lo}, {hi}], got {home}")
    return AxisSpec(nm, kind, lo, hi, v, a, j, enc, drive, home)


def _drives(doc: dict) -> dict[str, DriveSpec]:
    """The drive presets: ``keb`` and ``ls600`` are required (the paper's two converters), any
    others are optional; each validated field by field."""
    sec = _section(doc, "drives", "")
    out = {}
    for key in ("keb", "ls600", *(k for k in sec if k not in ("keb", "ls600"))):
        p = f"drives.{key}"
        d = _section(sec, key, "drives")
        control = _str(d, "control", p)
        if control not in DRIVE_CONTROLS:
            _fail(f"{p}.control", f"must be one of {list(DRIVE_CONTROLS)}, got {control!r}")
        slip = _num(d, "rated_slip", p, positive=True)
        if slip >= 0.5:
            _fail(f"{p}.rated_slip", f"must be < 0.5 (a fraction of the synchronous speed), got {slip}")
        bits = _num(d, "reference_bits", p, positive=True)
        if bits != int(bits) or not 4 <= bits <= 24:
            _fail(f"{p}.reference_bits", f"must be a whole number of bits in 4..24, got {bits}")
        out[key] = DriveSpec(
            key, _str(d, "name", p, default=key), control,
            _num(d, "torque_limit", p, positive=True), _num(d, "current_limit", p, positive=True),
            _num(d, "rated_speed", p, positive=True), slip,
            _num(d, "speed_loop_bandwidth", p, positive=True), _num(d, "delay", p, nonneg=True),
            int(bits), _num(d, "reference_period", p, positive=True),
        )
    return out


def _arm(doc: dict, drives: dict) -> tuple[Arm, tuple[AxisSpec, ...], tuple[LinkSpec, ...], float]:
    arm = _section(doc, "arm", "")
    lk = _section(arm, "linkage", "arm")
    l = _num(lk, "l", "arm.linkage", positive=True)
    L = _num(lk, "L", "arm.linkage", positive=True)
    pr = _num(lk, "pivot_r", "arm.linkage")
    pz = _num(lk, "pivot_z", "arm.linkage")
    wd = _num(_section(arm, "wrist", "arm"), "d", "arm.wrist", nonneg=True)
    off = _vec(_section(arm, "tool", "arm"), "offset", "arm.tool", 3)
    joints = arm.get("joints")
    if not isinstance(joints, list) or len(joints) != 5:
        _fail("arm.joints", "must be a list of the 5 joints theta1, d2, d3, theta4, theta5")
    axes = []
    for i, (j, expect) in enumerate(zip(joints, JOINT_NAMES)):
        p = f"arm.joints[{i}]"
        if not isinstance(j, dict):
            _fail(p, "must be a mapping")
        ax = _axis(j, p, drives=drives)
        if ax.name != expect:
            _fail(f"{p}.name", f"must be {expect!r} (joint order theta1, d2, d3, theta4, theta5), got {ax.name!r}")
        want = "prismatic" if expect in ("d2", "d3") else "revolute"
        if ax.kind != want:
            _fail(f"{p}.type", f"{expect} must be {want}")
        axes.append(ax)
    th4 = axes[3]
    if th4.max - th4.min >= 2 * math.pi:
        _fail("arm.joints[3].max", "theta4 range must be narrower than 2 pi (the inverse is unique)")
    for i in (0, 4):
        if axes[i].min <= -math.pi or axes[i].max > math.pi:
            _fail(f"arm.joints[{i}].min", f"{axes[i].name} range must lie in (-pi, pi]")
    # the linkage must stay clear of its singularities over the whole d2, d3 range
    d2s, d3s = (axes[1].min, axes[1].max), (axes[2].min, axes[2].max)
    cmax = max(math.hypot(a, b) for a in d2s for b in d3s)
    if cmax >= 2 * l:
        _fail("arm.joints[1].max", f"d2/d3 corners reach |OC| = {cmax:.4g} m >= 2 l = {2 * l:.4g} m (linkage stretched)")
    cmin = min(abs(x) for x in d3s) if d3s[0] * d3s[1] > 0 else 0.0
    if cmin <= 0.0:
        _fail("arm.joints[2].min", "d3 range must not include 0 (linkage folds at C = O)")
    k = (L + l) / l
    if pr + k * d3s[0] <= 0:
        _fail("arm.joints[2].min", "wrist point G would cross the theta1 axis")
    links = []
    for i, ld in enumerate(arm.get("links") or []):
        p = f"arm.links[{i}]"
        if not isinstance(ld, dict):
            _fail(p, "must be a mapping")
        links.append(LinkSpec(_str(ld, "name", p), _num(ld, "mass", p, positive=True),
                              _num(ld, "length", p, positive=True), _num(ld, "com", p, nonneg=True),
                              _vec(ld, "inertia", p, 3, nonneg=True)))
    if not links:
        _fail("arm.links", "missing field")
    payload = _num(arm, "payload_max", "arm", positive=True)
    a = Arm(
        l=l, L=L, pivot_r=pr, pivot_z=pz, wrist_d=wd, tool_offset=off,
        joint_limits=np.array([[ax.min, ax.max] for ax in axes]),
        v_max=np.array([ax.v_max for ax in axes]), a_max=np.array([ax.a_max for ax in axes]),
        j_max=np.array([ax.j_max for ax in axes]), resolution=np.array([ax.resolution for ax in axes]),
        home=np.array([ax.home for ax in axes]), links=tuple(links),
    )
    return a, tuple(axes), tuple(links), payload


def _xy(d: dict, key: str, path: str) -> tuple[float, float]:
    return _vec(d, key, path, 2)  # type: ignore[return-value]


def _platform(doc: dict, drives: dict) -> PlatformSpec:
    p0 = "platform"
    pl = _section(doc, "platform", "")
    wh = _section(pl, "wheels", p0)
    pw = f"{p0}.wheels"
    pos = _section(wh, "positions", pw)
    driven = wh.get("driven")
    loose = wh.get("loose", [])
    if not isinstance(driven, list) or len(driven) != 2:
        _fail(f"{pw}.driven", "must name the two diagonal driven wheels")
    if not isinstance(loose, list):
        _fail(f"{pw}.loose", "must be a list of wheel names")
    for key, names in (("driven", driven), ("loose", loose)):
        for i, nm in enumerate(names):
            if not isinstance(nm, str):
                _fail(f"{pw}.{key}[{i}]", f"must be a wheel name (got {nm!r})")
            if nm not in pos:
                _fail(f"{pw}.{key}[{i}]", f"unknown wheel {nm!r} (have {sorted(pos)})")
    (x1, y1), (x2, y2) = (_xy(pos, driven[0], f"{pw}.positions"), _xy(pos, driven[1], f"{pw}.positions"))
    if not (x1 * x2 < 0 and y1 * y2 < 0):
        _fail(f"{pw}.driven", "the driven wheels must be diagonal")
    enc = _str(wh, "encoder_wheel", pw)
    if enc not in loose:
        _fail(f"{pw}.encoder_wheel", f"must be one of the loose wheels {loose}")
    wheels = tuple(WheelSpec(nm, _xy(pos, nm, f"{pw}.positions"), nm in driven, nm == enc) for nm in pos)
    wd = {"min": -1e9, "max": 1e9, "v_max": wh.get("drive_v_max"), "a_max": wh.get("drive_a_max"),
          "j_max": wh.get("drive_j_max"), "encoder": wh.get("drive_encoder"), "drive": wh.get("drive")}
    for k_yaml, k in (("drive_v_max", "v_max"), ("drive_a_max", "a_max"), ("drive_j_max", "j_max"),
                      ("drive_encoder", "encoder"), ("drive", "drive")):
        if wd[k] is None:
            _fail(f"{pw}.{k_yaml}", "missing field")
    drive_axes = tuple(_axis(wd, pw, name=f"drive_{nm}", drives=drives) for nm in driven)
    steer = _axis(_section(pl, "steering", p0), f"{p0}.steering", name="steering", drives=drives)
    length = _num(pl, "length", p0, positive=True)
    width = _num(pl, "width", p0, positive=True)
    return PlatformSpec(
        length, width, _num(pl, "height", p0, positive=True), _num(pl, "mass", p0, positive=True),
        _vec(pl, "inertia", p0, 3, positive=True), _vec(pl, "com", p0, 3),
        _vec(pl, "arm_base", p0, 4), _num(wh, "radius", pw, positive=True),
        _num(wh, "width", pw, positive=True), wheels, drive_axes, steer,
        _num(pl, "v_max", p0, positive=True), _num(pl, "omega_max", p0, positive=True),
        *_stop_tolerance(pl, p0),
    )


def _stop_tolerance(pl: dict, p0: str) -> tuple[float, float]:
    """``platform.stop_tolerance: {position: [m], yaw: [rad]}`` (optional: 10 mm, 4 mrad)."""
    st = pl.get("stop_tolerance")
    if st is None:
        return 0.010, 0.004
    if not isinstance(st, dict):
        _fail(f"{p0}.stop_tolerance", "must be a mapping {position: m, yaw: rad}")
    pos = _num(st, "position", f"{p0}.stop_tolerance", positive=True)
    yaw = _num(st, "yaw", f"{p0}.stop_tolerance", positive=True)
    return pos, yaw


def _leveling(doc: dict, drives: dict) -> LevelingSpec:
    p0 = "leveling"
    lv = _section(doc, "leveling", "")
    acts = _section(lv, "actuators", p0)
    if len(acts) != 4:
        _fail(f"{p0}.actuators", f"must list 4 actuators, got {len(acts)}")
    names = tuple(acts)
    positions = np.array([_xy(acts, nm, f"{p0}.actuators") for nm in names])
    smin, smax = _num(lv, "stroke_min", p0), _num(lv, "stroke_max", p0)
    if smax <= smin:
        _fail(f"{p0}.stroke_max", f"must be > stroke_min ({smin})")
    snom = _num(lv, "stroke_nominal", p0)
    if not smin <= snom <= smax:
        _fail(f"{p0}.stroke_nominal", f"must lie in [{smin}, {smax}]")
    drive = _str(lv, "drive", p0)
    if drive not in drives:
        _fail(f"{p0}.drive", f"unknown drive preset {drive!r}")
    incl = lv.get("inclinometers")
    if not isinstance(incl, list) or len(incl) != 2:
        _fail(f"{p0}.inclinometers", "must list the two inclinometers")
    incs = []
    for i, d in enumerate(incl):
        p = f"{p0}.inclinometers[{i}]"
        ax = _str(d, "axis", p)
        if ax not in ("x", "y"):
            _fail(f"{p}.axis", f"must be x or y, got {ax!r}")
        incs.append(InclinometerSpec(_str(d, "name", p), ax, _vec(d, "position", p, 3)))
    if {i.axis for i in incs} != {"x", "y"}:
        _fail(f"{p0}.inclinometers", "need one inclinometer per axis (x and y)")
    return LevelingSpec(
        names, positions, smin, smax, snom, _num(lv, "speed", p0, positive=True),
        _num(lv, "a_max", p0, positive=True), _num(lv, "j_max", p0, positive=True),
        _encoder(lv, p0), drive, tuple(incs), _num(lv, "tolerance", p0, positive=True),
        _flag(lv, "arm_moves_while_levelling", p0),
    )


def _flag(d: dict, key: str, path: str) -> bool:
    v = d.get(key, False)
    if not isinstance(v, bool):
        _fail(f"{path}.{key}", f"must be true or false, got {v!r}")
    return v


def _gripper(doc: dict) -> GripperSpec:
    p0 = "gripper"
    g = _section(doc, "gripper", "")
    omin, omax = _num(g, "opening_min", p0, nonneg=True), _num(g, "opening_max", p0, positive=True)
    if omax <= omin:
        _fail(f"{p0}.opening_max", f"must be > opening_min ({omin})")
    return GripperSpec(omin, omax, _num(g, "force", p0, positive=True), _num(g, "mass", p0, positive=True),
                       _num(g, "finger_length", p0, positive=True), _num(g, "speed", p0, positive=True),
                       _num(g, "close_time", p0, nonneg=True), _num(g, "open_time", p0, nonneg=True))


def _sensors(doc: dict) -> SensorsSpec:
    s = _section(doc, "sensors", "")
    la = _section(s, "laser", "sensors")
    pl = "sensors.laser"
    laser = LaserSpec(_num(la, "range_noise_std", pl, nonneg=True), _num(la, "bearing_noise_std", pl, nonneg=True),
                      _num(la, "max_range", pl, positive=True), _vec(la, "mount", pl, 3),
                      _num(la, "scan_rate", pl, positive=True))
    en = _section(s, "encoders", "sensors")
    inc = _section(s, "inclinometer", "sensors")
    ls = _section(s, "limit_switches", "sensors")
    return SensorsSpec(
        laser, int(_num(en, "counts_per_rev", "sensors.encoders", positive=True)),
        int(_num(en, "odometry_counts_per_rev", "sensors.encoders", positive=True)),
        _num(en, "odometry_wheel_radius", "sensors.encoders", positive=True),
        _num(inc, "noise_std", "sensors.inclinometer", nonneg=True),
        _num(inc, "range", "sensors.inclinometer", positive=True),
        _num(inc, "bandwidth", "sensors.inclinometer", positive=True),
        _num(ls, "repeatability", "sensors.limit_switches", nonneg=True),
    )


GROUP_SIZES = {"arm": 5, "vehicle": 3, "leveling": 4}


def _control(doc: dict) -> ControlSpec:
    c = _section(doc, "control", "")
    period = _num(c, "servo_period", "control", positive=True)
    if period > 0.01:
        _fail("control.servo_period", f"must be <= 0.01 s, got {period}")
    groups_d = _section(c, "groups", "control")
    groups = {}
    for name, n in GROUP_SIZES.items():
        p = f"control.groups.{name}"
        gd = _section(groups_d, name, "control.groups")
        axes = gd.get("axes")
        if not isinstance(axes, list) or len(axes) != n or not all(isinstance(a, str) for a in axes):
            _fail(f"{p}.axes", f"must list {n} axis names")
        arrs = {k: np.array(_vec(gd, k, p, n, nonneg=True)) for k in ("kp", "ki", "kd", "kvff", "kaff")}
        fe = np.array(_vec(gd, "following_error_limit", p, n, positive=True))
        ip = np.array(_vec(gd, "in_position", p, n, positive=True))
        groups[name] = ControlGroup(name, tuple(axes), following_error_limit=fe, in_position=ip, **arrs)
    return ControlSpec(period, groups)


def parse_robot(doc: Any, source: Path | None = None) -> Robot:
    """Validate a robot description document (already parsed YAML) into a :class:`Robot`."""
    if not isinstance(doc, dict):
        _fail("", "robot description must be a mapping")
    name = _str(doc, "name", "", default="robot") if "name" in doc else "robot"
    drives = _drives(doc)
    arm, axes, links, payload = _arm(doc, drives)
    robot = Robot(
        name=name, arm=arm, arm_axes=axes, arm_links=links, payload_max=payload,
        platform=_platform(doc, drives), leveling=_leveling(doc, drives), gripper=_gripper(doc),
        drives=drives, sensors=_sensors(doc), control=_control(doc), raw=doc, source=source,
        mortar_applicator=parse_mortar_applicator(doc),
    )
    if tuple(robot.control.groups["arm"].axes) != JOINT_NAMES:
        _fail("control.groups.arm.axes", f"must be {list(JOINT_NAMES)}")
    return robot


def load_robot(path: str | Path | None = None) -> Robot:
    """Load and validate a robot description YAML (default: the repo's construction robot)."""
    p = Path(path) if path is not None else DEFAULT_PATH
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as exc:
        raise RobotDescriptionError(f"cannot read robot description {p}: {exc.strerror or exc}",
                                    code="robot_file_unreadable") from exc
    except UnicodeDecodeError as exc:
        raise RobotDescriptionError(f"{p}: not UTF-8 text (byte {exc.start})", code="robot_file_unreadable") from None
    try:
        doc = yaml.load(text, Loader=_YAML_LOADER)
    except yaml.YAMLError as exc:
        # one line: the problem and where (the full text repeats the source with a caret)
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        raise RobotDescriptionError(f"{p}: not valid YAML: {getattr(exc, 'problem', None) or exc}{where}") from None
    return parse_robot(doc, source=p)
