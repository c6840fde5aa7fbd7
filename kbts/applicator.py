"""Where the mortar applicator sits at a station, and what a layout costs in transfers
(issue 18, item 3; the KBTS's site rules).

A brick cycle swings the arm three times: from the pallet to the applicator, from the applicator
to the wall, and back to the pallet (:mod:`motion.cycle_estimate`). The slew theta1 is the
slowest joint over the angles these swings cover, so the cycle is shortest when pallet,
applicator and wall lie close together around the column, the applicator between the other two.

Two choices are made here, each named by the rule that makes it (in the plan output):

- :data:`RULE_MOUNT` (``applicator-mount-shortest-transfers``): the applicator clamps onto the
  deck mount (robot description ``mortar_applicator.mounts``) with the shortest estimated
  transfers for the station's picks and places (:func:`choose_mount`);
- :data:`RULE_PASS` (``mortar-pass-either-way``, a technology rule): the brick may pass over
  the applicator either way along the mount's pass line; the sense with the shorter estimated
  transfers is taken with the mount (``MountChoice.pass_reversed``; the station's ``yaw`` is then
  the mount's + pi);
- :data:`RULE_PALLET` (``pallet-spot-shortest-transfers``, :mod:`kbts.pallet_place`): a pallet
  is set down at the admissible spot (in reach, clear of the walls, obstacles, other pallets,
  the vehicle, the drives and the arm's working plane) with the shortest estimated transfers
  (:class:`StationEstimate`) for the station's bricks.

Frames: poses (x, y, z, yaw) [m, rad] in the site frame; stations (x, y, yaw) of the vehicle.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from kbts.reach import arm_base_pose
from motion.cycle_estimate import leg_times, line_top_joints, mortar_joints

RULE_MOUNT = "applicator-mount-shortest-transfers"
RULE_PASS = "mortar-pass-either-way"  # the technology rule that lets the pass run against the mount's yaw
RULE_PALLET = "pallet-spot-shortest-transfers"
RULE_PALLET_REACH = "pallet-spot-first-in-reach"  # no bricks to weigh spots by: the first admissible spot
# what the estimates assume when the technology rules are not known yet (site planning)
EST_BAND = 0.10  # [m] lines above pick and place
EST_PASS = 0.25  # [m] mortar pass length
MAX_SAMPLES = 24  # bricks of a station the estimate weighs (evenly spread)


@dataclass(frozen=True)
class MountChoice:
    """A station's applicator mount: its ``name``, ``station`` (x, y, z, yaw) in the arm base
    frame (:attr:`motion.pickplace.CycleParams.mortar_station`), the estimated transfers per
    brick [s] with it and with the description's default mount, and the rule."""

    name: str
    station: tuple[float, float, float, float]
    transfers_s: float
    default_transfers_s: float
    rule: str = RULE_MOUNT
    # the pass runs against the mount's yaw (``station``'s yaw is the mount's + pi), by rule
    # :data:`RULE_PASS`: the sense with the shorter estimated transfers
    pass_reversed: bool = False

    def to_json(self) -> dict:
        """JSON; a mount that cannot serve the station (its applicator would meet the masonry:
        an infinite estimate) is null, as the stored result would make it anyway."""
        d = {"mount": self.name, "station_arm_frame": [round(v, 4) for v in self.station],
             "estimated_transfers_s": _seconds(self.transfers_s),
             "default_mount_transfers_s": _seconds(self.default_transfers_s), "rule": self.rule}
        if self.pass_reversed:
            d["pass"] = {"sense": "against the mount's yaw", "rule": RULE_PASS}
        return d


def _seconds(t: float) -> float | None:
    """[s] rounded to the ms, or None where not finite (JSON has no infinity)."""
    return round(t, 3) if math.isfinite(t) else None


def to_arm_frame(platform, station, poses) -> np.ndarray:
    """(N, 4) site-frame poses in the arm base frame of the vehicle at ``station`` (x, y, yaw)."""
    base = arm_base_pose(platform, np.asarray(station, float)[None])[0]
    p = np.atleast_2d(np.asarray(poses, float))
    c, s = math.cos(base[3]), math.sin(base[3])
    dx, dy = p[:, 0] - base[0], p[:, 1] - base[1]
    return np.column_stack((c * dx + s * dy, -s * dx + c * dy, p[:, 2] - base[2], p[:, 3] - base[3]))


def _sample(n: int) -> np.ndarray:
    return np.unique(np.linspace(0, n - 1, min(n, MAX_SAMPLES)).round().astype(int)) if n else np.zeros(0, int)


class StationEstimate:
    """The estimated transfers of a station's cycles (:mod:`motion.cycle_estimate`) for the
    bricks ``places`` ((N, 4) site frame, up to :data:`MAX_SAMPLES` of them evenly spread) from
    the vehicle at ``station``, per applicator mount, for candidate picks: the places' and the
    mounts' joints are solved once."""

    def __init__(self, robot, station, places, pass_length: float = EST_PASS, band: float = EST_BAND,
                 scales=(1.0, 1.0, 1.0), either_way: bool = False) -> None:
        arm, platform, app = robot.arm, robot.platform, robot.mortar_applicator
        self.robot, self.station, self.band, self.scales = robot, station, band, scales
        self.index = _sample(len(places))
        self.ql, self.okl = line_top_joints(arm, to_arm_frame(platform, station, np.asarray(places, float)[self.index]),
                                            band)
        self.mounts = {name: mortar_joints(arm, app.in_arm_frame(name, platform.arm_base), pass_length)
                       for name in app.mounts}
        # rule RULE_PASS: each mount's pass also run the other way (its ends swapped, the
        # brick's half turn kept for the whole pass: mortar_joints)
        self.against = {name: mortar_joints(arm, pass_station(app, name, platform, True), pass_length)
                        for name in app.mounts} if either_way else {}
        self.senses: list[dict[str, bool]] = []  # per costs_many call's entries: mount -> reversed

    def costs(self, picks) -> dict[str, float]:
        """Mount name -> mean transfers per brick [s] (inf: not reachable) for ``picks`` (the
        pick of each sampled brick, (len(index), 4) site frame)."""
        return self.costs_many([picks])[0]

    def costs_many(self, picks_list) -> list[dict[str, float]]:
        """:meth:`costs` of each of ``picks_list`` (candidate pallets' picks), the joints and
        leg times of them all in one batch (each row is solved alone: the same numbers)."""
        arm = self.robot.arm
        if not picks_list:
            return []
        sizes = [len(np.atleast_2d(np.asarray(p, float))) for p in picks_list]
        allp = np.concatenate([np.atleast_2d(np.asarray(p, float)) for p in picks_list])
        qp_all, okp_all = line_top_joints(arm, to_arm_frame(self.robot.platform, self.station, allp), self.band)
        passes = [(n, False, m) for n, m in self.mounts.items() if m is not None]
        passes += [(n, True, m) for n, m in self.against.items() if m is not None]
        outs = [{n: math.inf for n in self.mounts} for _ in picks_list]
        self.senses = [{n: False for n in self.mounts} for _ in picks_list]
        starts = np.r_[0, np.cumsum(sizes)]
        live = [j for j in range(len(picks_list)) if passes and (okp_all[starts[j]:starts[j + 1]] & self.okl).all()]
        if not live:
            return outs
        qp = np.concatenate([qp_all[starts[j]:starts[j + 1]] for j in live])
        ql = np.concatenate([self.ql] * len(live))
        # every leg of every pass in one batch: return, then per pass transfer and transfer_place
        qa = [ql] + [x for _, _, m in passes for x in (qp, np.broadcast_to(m[1], qp.shape))]
        qb = [qp] + [x for _, _, m in passes for x in (np.broadcast_to(m[0], qp.shape), ql)]
        t = leg_times(arm, np.concatenate(qa), np.concatenate(qb), self.scales).reshape(-1, len(qp))
        n = len(self.ql)
        for c, j in enumerate(live):
            sl = slice(c * n, (c + 1) * n)
            ret = t[0, sl]
            for i, (nm, rev, _) in enumerate(passes):  # the mount's own sense first: it keeps ties
                cost = float(np.mean(ret + t[1 + 2 * i, sl] + t[2 + 2 * i, sl]))
                if cost < outs[j][nm]:
                    outs[j][nm], self.senses[j][nm] = cost, rev
        return outs

    def best_many(self, picks_list, allowed=None) -> list[tuple[float, str]]:
        """:meth:`best` of each of ``picks_list``, in one batch (:meth:`costs_many`)."""
        return [self._best_of(c, allowed) for c in self.costs_many(picks_list)]

    def best(self, picks, allowed=None) -> tuple[float, str]:
        """(the least mean transfers per brick [s], its mount; the default mount on ties).
        ``allowed``: mount name -> False where the applicator cannot be clamped at this station
        (its body would meet the masonry, :func:`kbts.applicator_body.mount_clearance`); such a
        mount costs inf, as :func:`choose_mount` will not take it."""
        return self._best_of(self.costs(picks), allowed)

    def _best_of(self, costs: dict, allowed) -> tuple[float, str]:
        if allowed is not None:
            costs = {n: (c if allowed(n) else math.inf) for n, c in costs.items()}
        default = self.robot.mortar_applicator.default
        name = min(costs, key=lambda n: (costs[n], n != default))
        return costs[name], name


def pass_station(app, name: str, platform, reversed_: bool = False) -> tuple[float, float, float, float]:
    """Mount ``name``'s pass (x, y, z, yaw) in the arm base frame; ``reversed_``: run the other
    way along the same line (yaw + pi, rule :data:`RULE_PASS`)."""
    x, y, z, yaw = app.in_arm_frame(name, platform.arm_base)
    return (x, y, z, float(math.remainder(yaw + math.pi, 2 * math.pi))) if reversed_ else (x, y, z, yaw)


def mount_costs(robot, station, picks, places, pass_length: float = EST_PASS, band: float = EST_BAND,
                scales=(1.0, 1.0, 1.0)) -> dict[str, float]:
    """Mount name -> estimated mean transfers per brick [s] (inf: not reachable) for the cycles
    ``picks[i]`` -> ``places[i]`` ((N, 4) site frame) from the vehicle at ``station``."""
    est = StationEstimate(robot, station, places, pass_length, band, scales)
    return est.costs(np.asarray(picks, float)[est.index])


def choose_mount(robot, station, picks, places, pass_length: float, band: float, scales,
                 clear=None, either_way: bool = False) -> MountChoice:
    """The applicator mount for a station's cycles (:data:`RULE_MOUNT`); the default mount
    when none is reachable or there are no bricks. ``clear``: mount name -> False where the
    applicator's body would meet the masonry there (:func:`kbts.applicator_body.applicator_hits`);
    such a mount is not chosen while another is reachable. ``either_way`` (rule
    :data:`RULE_PASS`): each mount's pass may also run against its yaw, the sense with the
    shorter estimate is taken (the applicator's body is the same either way)."""
    app, platform = robot.mortar_applicator, robot.platform
    if len(places) == 0:
        return MountChoice(app.default, app.in_arm_frame(app.default, platform.arm_base), 0.0, 0.0)
    est = StationEstimate(robot, station, places, pass_length, band, scales, either_way)
    sel = np.asarray(picks, float)[est.index]
    costs = est.costs(sel)
    senses = est.senses[0]
    default_cost = StationEstimate(robot, station, places, pass_length, band, scales).costs(sel)[app.default] \
        if either_way else costs[app.default]
    # the cheapest first: ``clear`` may be costly (FCL), so it is asked until one passes
    ranked = sorted((n for n in costs if math.isfinite(costs[n])), key=lambda n: (costs[n], n != app.default))
    name = next((n for n in ranked if clear is None or clear(n)), None) or app.default
    if clear is not None and not clear(app.default):  # a mount the applicator cannot serve from costs inf
        costs = dict(costs, **{app.default: math.inf})
        default_cost = math.inf
    rev = bool(senses.get(name, False)) and math.isfinite(costs[name])
    return MountChoice(name, pass_station(app, name, platform, rev), costs[name], default_cost, pass_reversed=rev)
