"""The plant interface of the control core, and a pure-numpy reference plant.

The control core never imports a simulator: it talks to a :class:`Plant` - the MuJoCo model in
``sim/`` or real hardware - through these calls, once per servo period:

    raw = plant.read_encoders("arm")        # (5,) encoder positions [rad | m], before homing offsets
    sw  = plant.read_limit_switches("arm")  # (5, 2) bool: [lower switch active, upper switch active]
    plant.write_commands("arm", u)          # (5,) drive commands (speed reference or torque)
    plant.step()                            # advance physical time by one servo period

The plant owns physical time (``plant.time`` [s]); on hardware ``step()`` waits for the next
servo interrupt. ``read_inclinometers()`` -> (2,) [rad] (slopes along the platform x and y axes)
and ``read_laser()`` -> (k, 2) [m, rad] (range and bearing to each visible reflector) are for
the programs above the core (levelling, localisation).

Optional fast path (the controller uses it when present; per-group calls otherwise):
``axis_layout`` -> tuple of (group, n_axes) in the controller's order, ``read_all_encoders()``
-> (N,), ``read_all_limit_switches()`` -> (N, 2) bool (C-contiguous), ``write_all_commands(u
(N,))``. A plant may also expose ``period`` [s]; the controller then checks it equals its own.
The controller passes the same ``u`` array every tick: a plant that keeps it must copy it.

:class:`SimplePlant` is the reference plant the core is tested against: per axis an inertia
``J`` [kg m^2 | kg], viscous friction ``b`` [N m s/rad | N s/m], a constant load (e.g. gravity)
[N m | N], and a drive that either follows a speed command through a proportional speed loop
(``tau = ks (u - qd)``, the frequency converter in speed mode; ks set from a bandwidth [Hz]) or
applies a torque command; the drive torque saturates at ``torque_limit`` and lags the command by
``delay_ticks`` servo periods. Integration: semi-implicit Euler with ``substeps`` per period.
Encoders quantise to their resolution and read ``q + encoder_offset`` (an incremental encoder
that starts at an unknown zero: what homing corrects). Limit switches trip at fixed true
positions (optionally jittered per read by ``switch_noise``: a chattering switch). An axis can be
jammed (it stops dead from then on) to exercise the monitor.
"""
from __future__ import annotations

import math
from typing import Mapping, Protocol, Sequence, runtime_checkable

import numpy as np

from motion.angles import wrap_angle
from motion.control.config import ControlSpec
from motion.control.errors import ControlConfigError


@runtime_checkable
class Plant(Protocol):
    """What the control core needs from the machine (simulated or real). Units: SI, joint units."""

    @property
    def time(self) -> float:
        """Physical time [s]."""
        ...

    def read_encoders(self, group: str) -> np.ndarray:
        """(n,) encoder positions of the group's axes [rad | m] (raw: before homing offsets)."""
        ...

    def read_limit_switches(self, group: str) -> np.ndarray:
        """(n, 2) bool: column 0 lower switch active, column 1 upper switch active."""
        ...

    def read_inclinometers(self) -> np.ndarray:
        """(2,) platform slopes [rad] along its x and y axes."""
        ...

    def read_laser(self) -> np.ndarray:
        """(k, 2) range [m] and bearing [rad] to each reflector seen (platform frame)."""
        ...

    def write_commands(self, group: str, u: np.ndarray) -> None:
        """Set the group's drive commands (n,) [speed reference or torque, per the group's command]."""
        ...

    def step(self) -> None:
        """Advance physical time by one servo period."""
        ...


def _col(value, groups: Sequence[tuple[str, int]], default: float, what: str) -> np.ndarray:
    """A per-axis (N,) array from a scalar, an (N,) sequence or a {group: scalar | (n,)} mapping."""
    n_total = sum(n for _, n in groups)
    if value is None:
        return np.full(n_total, float(default))
    if isinstance(value, Mapping):
        parts = []
        for g, n in groups:
            v = value.get(g, default)
            a = np.broadcast_to(np.asarray(v, dtype=float), (n,)).copy()
            parts.append(a)
        return np.concatenate(parts)
    a = np.asarray(value, dtype=float)
    if a.ndim == 0:
        return np.full(n_total, float(a))
    if a.shape != (n_total,):
        raise ControlConfigError(f"{what}: expected {n_total} values, got shape {a.shape}", path=what)
    return a.copy()


class SimplePlant:
    """Pure-numpy plant for testing the control core (see the module docstring).

    ``groups``: sequence of (name, n_axes) in controller order. Per-axis parameters accept a
    scalar, an (N,) array or a {group: value | (n,)} mapping. ``command``: {group: "velocity" |
    "torque"} (default velocity). ``speed_bandwidth`` [Hz] sets the speed-loop gain
    ``ks = 2 pi f J``. ``q0`` true initial positions [rad | m]. ``switch_lower/upper`` true
    trip positions (default -inf/+inf: no switch). ``hard_stop_lower/upper`` mechanical stops.
    """

    def __init__(self, groups: Sequence[tuple[str, int]], period: float = 0.001, *,
                 inertia=1.0, friction=1.0, load=0.0, command: Mapping[str, str] | str = "velocity",
                 speed_bandwidth=60.0, torque_limit=math.inf, delay_ticks: int = 1,
                 resolution=1e-6, encoder_offset=0.0, q0=0.0,
                 switch_lower=-math.inf, switch_upper=math.inf,
                 hard_stop_lower=-math.inf, hard_stop_upper=math.inf,
                 substeps: int = 4, inclinometer_axes: str = "leveling",
                 leveling_xy: np.ndarray | None = None, base_slope=(0.0, 0.0),
                 reflectors: np.ndarray | None = None, pose=(0.0, 0.0, 0.0),
                 range_noise: float = 0.0, bearing_noise: float = 0.0, switch_noise: float = 0.0,
                 seed: int = 0) -> None:
        self.axis_layout = tuple((str(g), int(n)) for g, n in groups)
        self.period = float(period)
        self.N = sum(n for _, n in self.axis_layout)
        self._slices: dict[str, slice] = {}
        i = 0
        for g, n in self.axis_layout:
            self._slices[g] = slice(i, i + n)
            i += n
        L = self.axis_layout
        self.J = _col(inertia, L, 1.0, "inertia")
        self.b = _col(friction, L, 1.0, "friction")
        self.load = _col(load, L, 0.0, "load")
        if np.any(self.J <= 0):
            raise ControlConfigError("inertia must be > 0", path="inertia")
        cmd = {g: (command if isinstance(command, str) else command.get(g, "velocity")) for g, _ in L}
        is_vel = np.concatenate([np.full(n, cmd[g] == "velocity") for g, n in L])
        ks = 2.0 * math.pi * _col(speed_bandwidth, L, 60.0, "speed_bandwidth") * self.J
        self._kc = np.where(is_vel, ks, 1.0)       # torque per unit command
        self._kfb = np.where(is_vel, ks, 0.0)      # speed-loop feedback [N m s/rad]
        self.tau_max = _col(torque_limit, L, math.inf, "torque_limit")
        self.res = _col(resolution, L, 1e-6, "resolution")
        self.enc_off = _col(encoder_offset, L, 0.0, "encoder_offset")
        self.sw_lo = _col(switch_lower, L, -math.inf, "switch_lower")
        self.sw_hi = _col(switch_upper, L, math.inf, "switch_upper")
        self.stop_lo = _col(hard_stop_lower, L, -math.inf, "hard_stop_lower")
        self.stop_hi = _col(hard_stop_upper, L, math.inf, "hard_stop_upper")
        self.q = _col(q0, L, 0.0, "q0")
        self.qd = np.zeros(self.N)
        self.tau = np.zeros(self.N)
        self.substeps = max(1, int(substeps))
        self.delay = max(0, int(delay_ticks))
        self._cmd = np.zeros((self.delay + 1, self.N))  # ring of commands, slot k % (d+1)
        self._k = 0
        self._jam = np.zeros(self.N, dtype=bool)
        self._jam_q = np.zeros(self.N)
        self._jammed = False
        self._jam_at: list[tuple[float, int]] = []
        self._enc_buf = np.empty(self.N)
        self._sw_buf = np.zeros((self.N, 2), dtype=bool)
        self._sw_stale = True
        self._h = self.period / self.substeps
        self._tmp = np.zeros(self.N)
        self._hJ = self._h / self.J
        self._b_hJ = self.b * self._hJ
        self._load_hJ = self.load * self._hJ
        self._tau_lo = -self.tau_max
        self._has_stops = bool(np.isfinite(self.stop_lo).any() or np.isfinite(self.stop_hi).any())
        self._incl_group = inclinometer_axes
        self._lev_xy = None if leveling_xy is None else np.asarray(leveling_xy, dtype=float)
        self._base_slope = np.asarray(base_slope, dtype=float)
        self._reflectors = None if reflectors is None else np.asarray(reflectors, dtype=float)
        self.pose = np.asarray(pose, dtype=float)
        # the switch chatter and the laser noise each draw from their own child of the seed: a
        # homing loop that reads the switches one tick more or fewer leaves the laser's draws
        self._switch_rng, self._laser_rng = (np.random.default_rng(c) for c in np.random.SeedSequence(seed).spawn(2))
        self._range_noise = float(range_noise)
        self._switch_noise = float(switch_noise)   # [rad | m] trip point jitter per read (chatter)
        self._bearing_noise = float(bearing_noise)

    @classmethod
    def for_spec(cls, spec: ControlSpec, **kw) -> "SimplePlant":
        """A plant laid out like ``spec``: encoder resolution and limit-switch positions (each
        axis' homing switch plus the opposite hard switch, ``switch_margin`` beyond the soft
        limits) from the spec unless given; initial positions default to 0 clipped into the
        soft limits."""
        groups = [(g.name, g.n) for g in spec.groups]
        axes = [a for g in spec.groups for a in g.axes]
        kw.setdefault("period", spec.period)
        kw.setdefault("resolution", np.array([a.resolution for a in axes]))
        kw.setdefault("switch_lower", np.array([a.soft_min - a.switch_margin for a in axes]))
        kw.setdefault("switch_upper", np.array([a.soft_max + a.switch_margin for a in axes]))
        kw.setdefault("command", {g.name: g.command for g in spec.groups})
        lo = np.array([a.soft_min for a in axes])
        hi = np.array([a.soft_max for a in axes])
        kw.setdefault("q0", np.clip(0.0, lo, hi))
        return cls(groups, **kw)

    # ------------------------------------------------------------------ Plant protocol
    @property
    def time(self) -> float:
        return self._k * self.period

    def read_encoders(self, group: str) -> np.ndarray:
        return self.read_all_encoders()[self._slices[group]].copy()

    def read_all_encoders(self) -> np.ndarray:
        out = self._enc_buf
        np.add(self.q, self.enc_off, out=out)
        np.divide(out, self.res, out=out)
        np.rint(out, out=out)
        np.multiply(out, self.res, out=out)
        return out

    def read_limit_switches(self, group: str) -> np.ndarray:
        return self.read_all_limit_switches()[self._slices[group]].copy()

    def read_all_limit_switches(self) -> np.ndarray:
        if self._sw_stale:
            if self._switch_noise > 0:
                jit = self._switch_rng.normal(0.0, self._switch_noise, (2, self.N))
                np.less_equal(self.q, self.sw_lo + jit[0], out=self._sw_buf[:, 0])
                np.greater_equal(self.q, self.sw_hi + jit[1], out=self._sw_buf[:, 1])
            else:
                np.less_equal(self.q, self.sw_lo, out=self._sw_buf[:, 0])
                np.greater_equal(self.q, self.sw_hi, out=self._sw_buf[:, 1])
            self._sw_stale = False
        return self._sw_buf

    def write_commands(self, group: str, u: np.ndarray) -> None:
        self._cmd[self._k % (self.delay + 1), self._slices[group]] = u

    def write_all_commands(self, u: np.ndarray) -> None:
        self._cmd[self._k % (self.delay + 1)] = u

    def read_inclinometers(self) -> np.ndarray:
        """Slopes [rad] of the plane through the levelling actuators' strokes, plus the ground slope."""
        sl = self._slices.get(self._incl_group)
        if sl is None or self._lev_xy is None:
            return np.arctan(self._base_slope).copy()
        z = self.q[sl]
        A = np.column_stack([np.ones(len(z)), self._lev_xy[:, 0], self._lev_xy[:, 1]])
        coef, *_ = np.linalg.lstsq(A, z, rcond=None)
        return np.arctan(coef[1:] + self._base_slope)

    def read_laser(self) -> np.ndarray:
        """Range [m] and bearing [rad, platform frame] to each reflector from the (static) ``pose``."""
        if self._reflectors is None or len(self._reflectors) == 0:
            return np.zeros((0, 2))
        x, y, yaw = self.pose
        d = self._reflectors[:, :2] - np.array([x, y])
        r = np.hypot(d[:, 0], d[:, 1]) + self._laser_rng.normal(0.0, self._range_noise, len(d)) * (self._range_noise > 0)
        b = np.arctan2(d[:, 1], d[:, 0]) - yaw + self._laser_rng.normal(0.0, self._bearing_noise, len(d)) * (self._bearing_noise > 0)
        b = wrap_angle(b)
        return np.column_stack([r, b])

    def step(self) -> None:
        k = self._k
        u = self._cmd[(k - self.delay) % (self.delay + 1)] if k >= self.delay else self._cmd[-1] * 0.0
        q, qd, h, tau, tmp = self.q, self.qd, self._h, self.tau, self._tmp
        for _ in range(self.substeps):
            # tau = sat(kc u - kfb qd); qd += (tau - b qd - load) h / J; q += qd h
            np.multiply(self._kc, u, out=tau)
            np.multiply(self._kfb, qd, out=tmp)
            np.subtract(tau, tmp, out=tau)
            np.minimum(tau, self.tau_max, out=tau)
            np.maximum(tau, self._tau_lo, out=tau)
            np.multiply(self._b_hJ, qd, out=tmp)
            np.subtract(qd, tmp, out=qd)
            np.multiply(tau, self._hJ, out=tmp)
            np.add(qd, tmp, out=qd)
            np.subtract(qd, self._load_hJ, out=qd)
            np.multiply(qd, h, out=tmp)
            np.add(q, tmp, out=q)
        if self._jam_at:
            t_next = (k + 1) * self.period
            for t_j, i in list(self._jam_at):
                if t_next >= t_j - 1e-12:
                    self._jam[i] = True
                    self._jam_q[i] = q[i]
                    self._jammed = True
                    self._jam_at.remove((t_j, i))
        if self._jammed:
            q[self._jam] = self._jam_q[self._jam]
            qd[self._jam] = 0.0
        if self._has_stops:
            hit = (q < self.stop_lo) | (q > self.stop_hi)
            if hit.any():
                np.clip(q, self.stop_lo, self.stop_hi, out=q)
                qd[hit] = 0.0
        self._cmd[(k + 1) % (self.delay + 1)] = self._cmd[k % (self.delay + 1)]  # hold if not rewritten
        self._sw_stale = True
        self._k = k + 1

    # ------------------------------------------------------------------ test hooks
    def jam(self, group: str, axis: int, at_time: float | None = None) -> None:
        """Jam ``axis`` of ``group`` (it stops dead) now or when ``time`` reaches ``at_time`` [s]."""
        i = self._slices[group].start + int(axis)
        if at_time is None or at_time <= self.time:
            self._jam[i] = True
            self._jam_q[i] = self.q[i]
            self._jammed = True
        else:
            self._jam_at.append((float(at_time), i))

    def set_load(self, group: str, axis: int, value: float) -> None:
        """Set the constant load [N m | N] on one axis (e.g. a payload picked up)."""
        i = self._slices[group].start + int(axis)
        self.load[i] = float(value)
        self._load_hJ[i] = self.load[i] * self._hJ[i]

    def true_positions(self, group: str) -> np.ndarray:
        """(n,) true joint positions [rad | m] (not quantised, no encoder offset)."""
        return self.q[self._slices[group]].copy()

    def true_velocities(self, group: str) -> np.ndarray:
        return self.qd[self._slices[group]].copy()
