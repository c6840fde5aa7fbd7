"""The robot description's types: what :func:`motion.robot.load_robot` returns (SI units,
frames as the YAML states; the parsing and its checks are in :mod:`motion.robot`)."""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from motion.arm import Arm
from motion.robot_applicator import DEFAULT_MOUNT, MortarApplicatorSpec


# ---------------------------------------------------------------------------- dataclasses
@dataclass(frozen=True)
class EncoderSpec:
    """An incremental encoder on an axis: ``resolution`` [rad | m per count] at the joint."""

    counts_per_rev: int
    gear_ratio: float | None = None  # [motor rev / joint rev] (revolute)
    lead: float | None = None  # [m / motor rev] (ball screw)

    @property
    def resolution(self) -> float:
        """One encoder count at the joint [m] (ball screw) or [rad] (gearbox)."""
        if self.lead is not None:
            return self.lead / self.counts_per_rev
        return 2.0 * math.pi / (self.counts_per_rev * (self.gear_ratio or 1.0))


@dataclass(frozen=True)
class AxisSpec:
    """One axis: range [rad | m], v/a/j limits [/s, /s^2, /s^3], encoder, drive preset name."""

    name: str
    kind: str  # "revolute" | "prismatic"
    min: float
    max: float
    v_max: float
    a_max: float
    j_max: float
    encoder: EncoderSpec
    drive: str
    home: float = 0.0

    @property
    def resolution(self) -> float:
        """One encoder count at the joint [rad | m]."""
        return self.encoder.resolution


@dataclass(frozen=True)
class LinkSpec:
    """A rigid arm link: mass [kg], length [m], COM along the link [m], inertia diag [kg m^2]."""

    name: str
    mass: float
    length: float
    com: float
    inertia: tuple[float, float, float]


@dataclass(frozen=True)
class WheelSpec:
    """A platform wheel: contact point [m] in the platform frame; driven or loose; the loose
    encoder wheel measures odometry."""

    name: str
    position: tuple[float, float]  # [m] contact point in the platform frame
    driven: bool
    encoder: bool  # the loose wheel whose angle is measured


@dataclass(frozen=True)
class PlatformSpec:
    """Wheeled carrier. Platform frame: footprint centre on the floor, x forward, z up."""

    length: float  # [m]
    width: float  # [m]
    height: float  # [m] deck height
    mass: float  # [kg]
    inertia: tuple[float, float, float]  # [kg m^2]
    com: tuple[float, float, float]  # [m]
    arm_base: tuple[float, float, float, float]  # (x, y, z [m], yaw [rad]) in the platform frame
    wheel_radius: float  # [m]
    wheel_width: float  # [m]
    wheels: tuple[WheelSpec, ...]
    drive_axes: tuple[AxisSpec, ...]  # the two driven wheels [rad]
    steering: AxisSpec  # common steering [rad]
    v_max: float  # [m/s]
    omega_max: float  # [rad/s]
    # how close a stop must come to its planned pose before the arm works there (the vehicle
    # localises and drives corrections until it is); the site planner keeps the arm's reach
    # this far inside its limits
    stop_tolerance: float = 0.010  # [m]
    stop_yaw_tolerance: float = 0.004  # [rad]
    # [m] site-frame level of the floor the platform stands on (the platform frame's origin is on
    # it): 0 on the site's ground; not part of the description, set per plan for an upper storey's
    # slab (:meth:`Robot.on_floor`). Every site-frame pose of the platform, its arm base and its
    # sensors is raised by it.
    floor_z: float = 0.0

    @property
    def driven_wheels(self) -> tuple[WheelSpec, ...]:
        return tuple(w for w in self.wheels if w.driven)

    @property
    def encoder_wheel(self) -> WheelSpec:
        return next(w for w in self.wheels if w.encoder)

    @property
    def arm_base_matrix(self) -> np.ndarray:
        """(4, 4) arm base frame in the platform frame."""
        x, y, z, yaw = self.arm_base
        c, s = math.cos(yaw), math.sin(yaw)
        return np.array([[c, -s, 0, x], [s, c, 0, y], [0, 0, 1, z], [0, 0, 0, 1.0]])


@dataclass(frozen=True)
class InclinometerSpec:
    """An inclinometer measuring tilt [rad] about platform ``axis``, mounted at ``position`` [m]."""

    name: str
    axis: str  # "x" | "y"
    position: tuple[float, float, float]  # [m] platform frame


@dataclass(frozen=True)
class LevelingSpec:
    """4 levelling actuators (vertical screw jacks) at ``positions`` [m] in the platform frame."""

    names: tuple[str, ...]
    positions: np.ndarray  # (4, 2) [m]
    stroke_min: float  # [m]
    stroke_max: float  # [m]
    stroke_nominal: float  # [m]
    speed: float  # [m/s]
    a_max: float  # [m/s^2]
    j_max: float  # [m/s^3]
    encoder: EncoderSpec
    drive: str
    inclinometers: tuple[InclinometerSpec, ...]
    tolerance: float  # [rad]
    arm_may_move: bool = False  # the arm may move while the jacks run (arm_moves_while_levelling)


@dataclass(frozen=True)
class GripperSpec:
    """The brick gripper: jaw opening range [m], clamp force [N], mass [kg], finger length [m],
    jaw speed [m/s], close and open times [s]."""

    opening_min: float  # [m]
    opening_max: float  # [m]
    force: float  # [N]
    mass: float  # [kg]
    finger_length: float  # [m]
    speed: float  # [m/s]
    close_time: float  # [s]
    open_time: float  # [s]


DRIVE_CONTROLS = ("vector", "v_f")


@dataclass(frozen=True)
class DriveSpec:
    """Frequency-converter model parameters (a speed drive; see :mod:`sim.drives`): ``control``
    ``"vector"`` (sensorless vector control, slip compensated by a speed loop) or ``"v_f"``
    (scalar V/f control, no speed feedback: the rotor slips under load); motor-side torque
    limit [N m] (the V/f rated torque), synchronous speed at rated frequency [rad/s] (the speed
    reference's full scale), rated slip [-], speed-loop bandwidth [Hz] (vector), dead time [s],
    speed-reference resolution [bit] over +-rated speed and its update period [s]."""

    key: str
    name: str
    control: str  # "vector" | "v_f"
    torque_limit: float  # [N m]
    current_limit: float  # [A]
    rated_speed: float  # [rad/s] motor side
    rated_slip: float  # [-]
    speed_loop_bandwidth: float  # [Hz]
    delay: float  # [s]
    reference_bits: int  # [bit]
    reference_period: float  # [s]


@dataclass(frozen=True)
class LaserSpec:
    """The laser scanner: 1-sigma range [m] and bearing [rad] noise, max range [m], mount point
    [m] in the platform frame, scan rate [Hz]."""

    range_noise_std: float  # [m]
    bearing_noise_std: float  # [rad]
    max_range: float  # [m]
    mount: tuple[float, float, float]  # [m] platform frame
    scan_rate: float  # [Hz]

    @property
    def mount_height(self) -> float:
        """Height of the scanner above the platform frame's origin [m]."""
        return self.mount[2]


@dataclass(frozen=True)
class SensorsSpec:
    """Sensor parameters: the laser, encoder and odometry resolutions, odometry wheel radius
    [m], inclinometer noise [rad], range [rad] and bandwidth [Hz], limit-switch repeatability
    [m | rad]."""

    laser: LaserSpec
    encoder_counts_per_rev: int
    odometry_counts_per_rev: int
    odometry_wheel_radius: float  # [m]
    inclinometer_noise_std: float  # [rad]
    inclinometer_range: float  # [rad]
    inclinometer_bandwidth: float  # [Hz]
    limit_switch_repeatability: float  # [m | rad]


@dataclass(frozen=True, eq=False)
class ControlGroup:
    """Per-axis gains of one axis group; arrays (n_axes,). Units in the YAML."""

    name: str
    axes: tuple[str, ...]
    kp: np.ndarray
    ki: np.ndarray
    kd: np.ndarray
    kvff: np.ndarray
    kaff: np.ndarray
    following_error_limit: np.ndarray
    in_position: np.ndarray


@dataclass(frozen=True)
class ControlSpec:
    """The servo period [s] and the gains of each axis group (arm, vehicle, leveling)."""

    servo_period: float  # [s]
    groups: dict[str, ControlGroup]

    def group(self, name: str) -> ControlGroup:
        """The gains of group ``name`` (KeyError if none)."""
        return self.groups[name]


@dataclass(frozen=True, eq=False)
class Robot:
    """The whole validated robot description (:func:`load_robot`); SI units throughout, the
    parsed YAML in ``raw``."""

    name: str
    arm: Arm
    arm_axes: tuple[AxisSpec, ...]
    arm_links: tuple[LinkSpec, ...]
    payload_max: float  # [kg]
    platform: PlatformSpec
    leveling: LevelingSpec
    gripper: GripperSpec
    drives: dict[str, DriveSpec]
    sensors: SensorsSpec
    control: ControlSpec
    raw: dict = field(repr=False)
    source: Path | None = None
    mortar_applicator: MortarApplicatorSpec = field(
        default_factory=lambda: MortarApplicatorSpec({"right": DEFAULT_MOUNT}, "right"))

    def drive(self, key: str) -> DriveSpec:
        """The drive preset ``key`` (``keb``, ``ls600``; KeyError if none)."""
        return self.drives[key]

    def on_floor(self, z: float) -> "Robot":
        """This robot standing on a floor at site-frame level ``z`` [m] (``platform.floor_z``);
        itself when it already does."""
        import dataclasses

        z = float(z)
        if not math.isfinite(z):
            raise ValueError(f"floor level must be finite, not {z!r}")
        if z == self.platform.floor_z:
            return self
        return dataclasses.replace(self, platform=dataclasses.replace(self.platform, floor_z=z))

    @property
    def laser_mount_site(self) -> tuple[float, float, float]:
        """The laser's mount (x, y [m] in the platform frame, z [m] in the site frame: its
        height above the floor plus the floor's level)."""
        x, y, z = (float(v) for v in self.sensors.laser.mount)
        return (x, y, z + float(self.platform.floor_z))
