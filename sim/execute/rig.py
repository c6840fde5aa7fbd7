"""The rig: the MuJoCo model, the plant and the control core for one program, built whole, once.

The scene holds the reflectors, obstacles and the floor of the program's site, the vehicle at
its start, and the pallets the current station picks from (:meth:`Rig.use_pallets` swaps them
between stations: a site may see hundreds of pallets delivered and taken away over the build).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kbts.program import Localize, Pick, Program
from motion.arm_statics import ArmStatics
from motion.control import MotionController, control_spec_from_robot
from motion.platform import WheelGeometry
from sim.execute.options import SimOptions
from sim.model import PalletScene, Scene, SimModel, build_model
from sim.plant import MujocoPlant

FLOOR_MARGIN = 3.0  # [m] of floor beyond the stations and the site boundary


def _pallet_scene(p) -> PalletScene:
    return PalletScene(p.id, p.x, p.y, p.yaw, p.deck, p.slots, p.brick_size)


def station_pallets(program: Program, station: str | None) -> list[str]:
    """Ids of the pallets station ``station`` picks from, in the order first used."""
    if station is None:
        return []
    return list(dict.fromkeys(t.pallet for t in program.of_station(station) if isinstance(t, Pick)))


@dataclass(eq=False)
class Rig:
    """``sim`` (:class:`sim.model.SimModel`), ``plant``, ``mc`` (the control core at the servo
    period ``spec.period``), ``wheels`` (the platform's drive geometry), ``start`` (x, y, yaw),
    ``statics``: the arm's gravity compensation the controller runs with (None: off)."""

    sim: SimModel
    spec: object
    plant: MujocoPlant
    mc: MotionController
    wheels: WheelGeometry
    start: tuple[float, float, float]
    pallets: dict[str, PalletScene]
    program: Program
    statics: ArmStatics | None = None  # the arm controller's static compensation (its payload set per brick)

    @classmethod
    def build(cls, program: Program, site_program: Program, robot, opt: SimOptions) -> "Rig":
        """For ``program`` (what runs); the floor covers every stop of ``site_program`` (the
        whole program it was selected from)."""
        site = program.site
        stops = [t.pose for t in site_program.tasks if isinstance(t, Localize)]
        pallets = {p.id: _pallet_scene(p) for p in program.pallets}
        first = program.stations[0] if program.stations else None
        pts = [np.array([[x, y] for x, y, _ in stops])] if stops else []
        if site.boundary is not None:
            pts.append(np.asarray(site.boundary, dtype=float))
        allp = np.concatenate(pts) if pts else np.zeros((1, 2))
        centre = 0.5 * (allp.min(axis=0) + allp.max(axis=0))
        half = float(0.5 * np.max(allp.max(axis=0) - allp.min(axis=0))) + FLOOR_MARGIN
        start = site.start or (stops[0] if stops else (0.0, 0.0, 0.0))
        start = tuple(float(v) for v in start)
        scene = Scene(reflectors=np.asarray(site.reflectors, dtype=float).reshape(-1, 3),
                      pallets=[pallets[i] for i in station_pallets(program, first)],
                      obstacles=[(list(poly), float(h)) for poly, h in site.obstacles],
                      floor_center=(float(centre[0]), float(centre[1])), floor_half=half, start=start,
                      floor_z=float(getattr(site, "floor_z", 0.0)))
        sim = build_model(robot, scene)
        spec = control_spec_from_robot(robot)
        plant = MujocoPlant(sim, spec, drive=opt.drive, seed=opt.seed, range_noise=opt.range_noise,
                            bearing_noise=opt.bearing_noise, encoder_offsets=opt.encoder_offsets, slip=opt.slip)
        mc = MotionController(spec, plant)
        statics = None
        if opt.compensation:  # the controller's own model from the description, never the plant's
            statics = ArmStatics(robot)
            mc.set_compensation("arm", statics)
        if opt.series:
            # a long job: the whole of it thinned, its first 50,000 rows (500 s at 10 ms) kept
            mc.enable_trace(decimate=opt.series_decimate, capacity=200_000, thin=True, head=50_000)
        return cls(sim, spec, plant, mc, WheelGeometry.from_spec(robot.platform), start, pallets, program, statics)

    def pallet_index(self, pallet: str) -> int:
        """Index of pallet ``pallet`` in the scene (it is there while its station runs)."""
        return next(i for i, p in enumerate(self.sim.scene.pallets) if p.id == pallet)

    def use_pallets(self, station: str) -> None:
        """Put the station's pallets into the scene (a recompile when they change)."""
        ids = station_pallets(self.program, station)
        if ids == [p.id for p in self.sim.scene.pallets]:
            return
        self.sim.flush()
        self.sim.scene.pallets = [self.pallets[i] for i in ids]
        self.sim.recompile()
