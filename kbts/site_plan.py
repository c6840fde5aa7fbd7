"""What the site planner returns (:class:`SitePlan`, made by :func:`kbts.site.plan_site_work`):
the pallets, stations, picks and routes of a site plan, and its JSON form (the plan output's
``pallets``, ``stations``, ``routes``, ``site_summary``). Site frame, [m], [rad]."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from kbts.pallet_reuse import RULE_PALLET_KEPT
from kbts.site_options import SiteOptions
from kbts.site_types import Pick, Station
from kbts.stack import PlacedPallet
from motion.route import Route
from motion.site_map import SiteMap


@dataclass
class SitePlan:
    """What :func:`plan_site_work` returns."""

    pallets: list[PlacedPallet]
    pallet_bricks: dict[str, list[str]]
    stations: list[Station]
    picks: list[Pick]
    routes: list[Route]
    start: tuple[float, float, float] | None
    lower_bound: int
    stretch: float
    site_map: SiteMap
    lintel_station: dict[str, str] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)
    pallet_life: dict[str, tuple[str, str]] = field(default_factory=dict)
    pallet_replaces: dict[str, str] = field(default_factory=dict)
    pallets_at_stop: list[str] = field(default_factory=list)
    pallet_moved_from: dict[str, str] = field(default_factory=dict)
    reflectors: np.ndarray | None = None  # (R, 3) [m] the plan's reflectors, then the proposed posts
    reflector_posts: np.ndarray | None = None  # (K, 3) [m] the proposed posts (the last K of reflectors)
    localisation: list[dict] = field(default_factory=list)  # per station, on arrival (walls as then built)
    gdop_limit: float | None = None  # [-] from the error budget; None: localisation not checked
    options: SiteOptions = field(default_factory=SiteOptions)
    search: dict = field(default_factory=dict)  # greedy vs searched stations, the bound and how
    schedule: dict = field(default_factory=dict)  # robot hours and days (kbts.site_schedule)
    collisions: list = field(default_factory=list)  # kbts.arm_collision.Collision per brick that touches
    collision_checks: int = 0  # place-move samples checked with FCL (0: not checked)
    transfer_collisions: list = field(default_factory=list)  # kbts.transfer_clearance.TransferCollision per brick
    transfer_checks: int = 0  # cycles whose free motions over the wall were checked (kbts.transfer_clearance)
    transfer_bricks: int = 0  # bricks picked from pallets across the wall (rule pallet-across-wall)
    station_candidates: list = field(default_factory=list)  # candidate index of each station (internal)
    pallet_reuse: list = field(default_factory=list)  # kbts.pallet_reuse.ReuseDecision per part-used pallet
    station_work: dict = field(default_factory=dict)  # station id -> kbts.station_work.StationWork (internal)
    floor: object = None  # kbts.site_floor.SiteFloor the vehicle stood on (None: the ground)
    unreachable: list = field(default_factory=list)  # bricks left for the crew (options.site.unreachable "crew")
    layout: object = None  # the layout the robot lays when some bricks are the crew's (None: the plan's)
    free_motion_rise: dict = field(default_factory=dict)  # rule free-motion-rises-over-masonry (kbts.site_pallets_across)

    @property
    def stations_localising(self) -> int:
        """Stops where at least 3 reflectors are visible with a GDOP within the limit."""
        return sum(1 for d in self.localisation if d.get("ok"))

    def to_json(self) -> dict:
        """``pallets``, ``stations``, ``routes`` of the plan output (issue 4 §7)."""
        return {
            "pallets": [{"id": p.id, "type": p.type.id, "brick": p.brick, "x": p.x, "y": p.y, "yaw": p.yaw,
                         "bricks": self.pallet_bricks.get(p.id, []),
                         "on_site": list(self.pallet_life.get(p.id, ())),
                         **({"placed_by": {"rule": p.rule, **({"why": p.note} if p.note else {})}} if p.rule else {}),
                         **({"replaces": self.pallet_replaces[p.id]} if p.id in self.pallet_replaces else {}),
                         **({"set_down": "while the vehicle stands at its stop"} if p.id in self.pallets_at_stop
                            else {}),
                         **({"continues": self.pallet_moved_from[p.id]} if p.id in self.pallet_moved_from else {}),
                         **({"kept_for_next_stop": [d.to_json() for d in self.pallet_reuse if d.pallet == p.id]}
                            if any(d.pallet == p.id for d in self.pallet_reuse) else {})}
                        for p in self.pallets],
            "stations": [s.to_json() for s in self.stations],
            "routes": [r.to_json() for r in self.routes],
            **({"start": list(self.start)} if self.start is not None else {}),
            "site_summary": {"stations": len(self.stations), "lower_bound": self.lower_bound,
                             "stretch_per_station": self.stretch,
                             "driving_length": float(sum(r.length for r in self.routes)),
                             **({"stations_localising": self.stations_localising, "gdop_limit": self.gdop_limit}
                                if self.gdop_limit is not None else {}),
                             "reflector_posts": 0 if self.reflector_posts is None else len(self.reflector_posts),
                             **({"station_search": self.search} if self.search else {}),
                             **({"schedule": self.schedule} if self.schedule else {}),
                             **({"free_motion_rise": self.free_motion_rise} if self.free_motion_rise else {}),
                             "pallet_reuse": {"rule": RULE_PALLET_KEPT,
                                              "kept": sum(1 for d in self.pallet_reuse if d.kept),
                                              "not_kept": sum(1 for d in self.pallet_reuse if not d.kept)},
                             "arm_collision": {"samples_checked": self.collision_checks,
                                               "bricks_colliding": len(self.collisions),
                                               "bricks_picked_across": self.transfer_bricks,
                                               "transfers_checked": self.transfer_checks,
                                               "transfers_colliding": len(self.transfer_collisions)}},
            **({"arm_collisions": [c.to_json() for c in self.collisions]} if self.collisions else {}),
            **({"transfer_collisions": [c.to_json() for c in self.transfer_collisions]}
               if self.transfer_collisions else {}),
            **({"reflector_posts": [{"id": f"R{len(self.reflectors) - len(self.reflector_posts) + i + 1}",
                                     "x": float(x), "y": float(y), "z": float(z),
                                     "set_up": "a reflector post, beam height, before the build starts"}
                                    for i, (x, y, z) in enumerate(self.reflector_posts)]}
               if self.reflector_posts is not None and len(self.reflector_posts) else {}),
            "station_localisation": [{"station": s.id, **d} for s, d in zip(self.stations, self.localisation)],
            **({"floor": self.floor.to_json()} if self.floor is not None and self.floor.raised else {}),
            **({"unreachable_bricks": list(self.unreachable)} if self.unreachable else {}),
        }
