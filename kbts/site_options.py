"""Options of site planning (``plan_site_work(..., options=)``): reflectors, the placement
error budget, the laser, the work calendar, the memory limit. Units: SI ([m], [h], [bytes]).

A plain frozen dataclass (no pydantic below the boundary): :meth:`SiteOptions.from_dict`
checks a dict as the service or a batch site file would give it and names the bad field
(``options.site.<name>``) in a :class:`kbts.site_types.SiteError`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace

from kbts.site_types import SiteError

DEFAULT_MEMORY_LIMIT = 2 * 1024 ** 3  # [bytes] estimated peak of site planning; larger plans are refused


@dataclass(frozen=True)
class SiteOptions:
    """``reflectors``: ``"auto"`` keeps the plan's reflectors and proposes posts
    where they cannot localise every stop (listed for the crew in the output); ``"given"``
    uses the plan's only and refuses a plan they cannot localise (the error lists the posts
    that would); ``"off"`` does not check localisation when choosing stops (as before issue 17;
    the program still reports stops that cannot localise); None (default): as the plan's
    ``site.reflectors`` says when it names a mode instead of points, else ``"auto"``
    (:meth:`for_plan`, :attr:`reflector_mode`).

    Error budget of a brick's placement (p95 radial ``placement_tolerance`` [m]) shared in
    variance by localisation, levelling, the arm and the grip (shares sum to 1):
    :mod:`kbts.site_localization` derives the GDOP limit of a stop from the localisation share,
    the laser's range noise (``laser_range_noise`` [m]; None: the robot's) and the sweeps
    averaged at a stop (``localise_sweeps``).

    Work calendar: ``hours_per_day`` [h] of robot work and ``days_per_week`` [d] (the build's
    days in the summary, :mod:`kbts.site_schedule`); ``lift_per_day`` [m] the masonry rule of how
    high a wall may rise in a day (fresh mortar; 1.5 m until the catalogue carries the rule).

    ``optimise_repairs``: the search's work budget (:mod:`kbts.station_search`): how many
    large-neighbourhood repairs it tries after the stop elimination (which runs until no stop
    can go; 0: elimination only); a count, so that the same plan gives the same stations on any
    machine (16: on the house 32 repairs, 23 s of CPU, found no fewer stops; the room's search
    ends by itself after 6). ``optimise_seconds`` [s]: a safety cap on the search's time (0: no search, the
    greedy's stations); when it bites, the plan warns (``station_search.time_capped``): the
    result then depends on the machine's speed;
    ``bound_seconds`` [s]: time for the set-cover MILPs of the lower bound (their work budget is
    :data:`kbts.station_cover.BOUND_NODES` nodes each, with at least :data:`kbts.station_cover.BOUND_TIME_CAP`
    on the clock, so that a loaded machine gives the same bound).

    ``collisions``: the FCL check of every brick's place move against what is built, the
    pallets and the vehicle (:mod:`kbts.arm_collision`): ``"warn"`` (default) lists the bricks
    in the warnings and the summary, ``"error"`` refuses the plan naming them
    (``arm_collision``), ``"off"`` skips it.

    ``stops``: ``"fastest"`` (default, session 18) the search's fewest stops (issue 17: each stop
    costs a drive, localisation and levelling), each moved nearby for its cycles (rule
    ``station-shortest-cycles``), then split in two where the schedule's robot time (cycles +
    each stop's drive and set-up) falls by at least half a percent (rule
    ``stations-shortest-robot-time``, :mod:`kbts.station_time`): more stops, shorter cycles,
    never more robot time by the estimate (with the cycle rules of session 18, placement stroke,
    release overlap and the mortar pass either way, no split pays on the example sites: garden,
    room, house and crowded yard keep their stops; before them the garden went 2 -> 3 stops,
    292 -> 301 bricks/h simulated over the whole run). Only each
    stop's best split is built as a plan, a stop whose split did not pay is not weighed again,
    and a stop is not weighed where no candidate near it can stand or split it with itself in
    build order (garden planning ~2.4x the CPU of ``"fewest"``, the house +~1 %).
    ``"fewest"``: the fewest stops only (no split weighed).

    ``unreachable``: bricks no stop can lay (beyond the arm's reach from the floor the vehicle
    stands on: a gable's top, a wall beside a stairwell): ``"error"`` (default, issue 17: a brick
    the robot cannot lay is an error naming it) refuses the plan naming them; ``"crew"`` plans
    the rest without them and what rests on them, and lists them for the crew to lay by hand
    (a warning, the output's ``unreachable_bricks``); with ``"crew"`` also the bricks no stop
    has a free pallet spot for and those whose place move still collides after the collision
    repair (:mod:`kbts.site_crew`, each with its reason).

    ``memory_limit`` [bytes]: site planning refuses, before it starts, a plan whose estimated
    peak memory exceeds it (``site_too_large``)."""

    reflectors: str | None = None
    placement_tolerance: float = 0.002
    share_localisation: float = 0.5
    share_levelling: float = 0.1
    share_arm: float = 0.2
    share_grip: float = 0.2
    laser_range_noise: float | None = None
    localise_sweeps: int = 20
    hours_per_day: float = 8.0
    days_per_week: int = 5
    lift_per_day: float = 1.5
    memory_limit: int = DEFAULT_MEMORY_LIMIT
    optimise_seconds: float = 600.0
    optimise_repairs: int = 16
    collisions: str = "warn"
    bound_seconds: float = 5.0
    stops: str = "fastest"
    unreachable: str = "error"

    def __post_init__(self) -> None:
        def bad(name: str, why: str) -> SiteError:
            return SiteError(f"site option {name}: {why}", code="bad_site_option", path=f"options.site.{name}")

        if self.collisions not in ("warn", "error", "off"):
            raise bad("collisions", f"must be 'warn', 'error' or 'off', not {self.collisions!r}")
        if self.unreachable not in ("error", "crew"):
            raise bad("unreachable", f"must be 'error' or 'crew', not {self.unreachable!r}")
        if self.stops not in ("fewest", "fastest"):
            raise bad("stops", f"must be 'fewest' or 'fastest', not {self.stops!r}")
        if self.reflectors not in (None, "auto", "given", "off"):
            raise bad("reflectors", f"must be 'auto', 'given' or 'off', not {self.reflectors!r}")
        for name in ("optimise_seconds", "bound_seconds"):
            v = getattr(self, name)
            if not isinstance(v, (int, float)) or isinstance(v, bool) or not math.isfinite(v) or not 0 <= v <= 3600:
                raise bad(name, f"must be a number of seconds in [0, 3600], not {v!r}")
        for name in ("placement_tolerance", "hours_per_day", "lift_per_day"):
            v = getattr(self, name)
            if not isinstance(v, (int, float)) or isinstance(v, bool) or not math.isfinite(v) or v <= 0:
                raise bad(name, f"must be a positive finite number, not {v!r}")
        if self.hours_per_day > 24:
            raise bad("hours_per_day", f"{self.hours_per_day} h is more than a day")
        shares = ("share_localisation", "share_levelling", "share_arm", "share_grip")
        for name in shares:
            v = getattr(self, name)
            if not isinstance(v, (int, float)) or isinstance(v, bool) or not (0 <= v <= 1):
                raise bad(name, f"must be a number in [0, 1], not {v!r}")
        total = sum(getattr(self, s) for s in shares)
        if abs(total - 1.0) > 1e-6:
            changed = [s for s in shares if getattr(self, s) != getattr(SiteOptions, s)] or ["share_localisation"]
            raise bad(changed[0], f"the error budget's shares ({', '.join(shares)}) sum to {total:.3f}, not 1")
        if self.share_localisation <= 0:
            raise bad("share_localisation", "localisation needs a share of the budget above 0")
        v = self.laser_range_noise
        if v is not None and (isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v)
                              or v <= 0 or v > 1):
            raise bad("laser_range_noise", f"must be a range noise in (0, 1] m, not {v!r}")
        for name, lo, hi in (("localise_sweeps", 1, 10_000), ("days_per_week", 1, 7), ("optimise_repairs", 0, 10_000),
                             ("memory_limit", 64 * 1024 ** 2, 2 ** 50)):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or not (lo <= v <= hi):
                raise bad(name, f"must be an integer in [{lo}, {hi}], not {v!r}")

    @classmethod
    def from_dict(cls, d: dict | None) -> "SiteOptions":
        """From a JSON object; unknown keys are an error naming them."""
        if d is None:
            return cls()
        if isinstance(d, SiteOptions):
            return d
        if not isinstance(d, dict):
            raise SiteError("site options must be an object", code="bad_site_option", path="options.site")
        known = {f.name for f in fields(cls)}
        for k in d:
            if k not in known:
                raise SiteError(f"unknown site option {k!r} (known: {', '.join(sorted(known))})",
                                code="bad_site_option", path=f"options.site.{k}")
        return cls(**d)

    @property
    def reflector_mode(self) -> str:
        """The localisation mode in force: ``reflectors``, or "auto" when it is not set."""
        return self.reflectors or "auto"

    def for_plan(self, plan) -> "SiteOptions":
        """These options with ``reflectors`` set: as given, else the mode the plan's
        ``site.reflectors`` names (:class:`kbts.spec_model.Site`), else "auto"."""
        if self.reflectors is not None:
            return self
        return replace(self, reflectors=getattr(plan.site, "reflector_mode", None) or "auto")

    def to_json(self) -> dict:
        return {f.name: getattr(self, f.name) for f in fields(self)}
