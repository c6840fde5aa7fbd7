"""The application program: what the robot does, task by task (issue 4 §7; the paper's KBTS).

For every station in order: ``drive`` (the route to it, when it moves), ``localize`` (the
laser reflectors it will see and the expected geometry), ``level`` (the levelling target);
then for every brick laid from it, in build order: ``pick`` (pallet, slot, pick pose),
``mortar`` (the mortar pass) and ``place`` (the brick's pose). Lintels are set at the station
where their last support is laid (``set_lintel``, by the crew: the gripper is sized for
bricks).

Localisation: the laser sweeps a horizontal plane at its mount height; reflectors are taken to
reach that plane (posts), and a wall or pallet taller than the plane blocks the beam.

Every motion parameter comes from the technology rules of the catalogue
(:func:`kbts.catalog.rules.resolve_rules`, cached per brick type and mortar) and carries the id of the
rule that set it (``{"value", "unit", "rule", "via"}``), so a site engineer sees why the robot
moves as it does and changes a rule, not the code. Units: SI (m, m/s, m/s^2, N, s, rad).
"""
from __future__ import annotations

import math
from typing import Sequence

import numpy as np

from kbts.catalog.rules import RuleResolver
from motion.localization import Occluder, gdop, laser_position, visible_reflectors

LOCALIZE_SWEEPS = 4  # laser sweeps averaged at a stop (0.4 s at 10 Hz): noise / 2

PICK_PARAMS = ("gripper_opening", "gripper_force", "pick_offset", "approach_height", "approach_speed",
               "retract_height", "retract_speed", "cartesian_acceleration", "payload_mass",
               "trajectory_transfer", "trajectory_approach", "trajectory_retract", "transfer_speed_fraction",
               "transfer_acceleration_fraction")
MORTAR_PARAMS = ("mortar_pass_length", "mortar_pass_speed", "mortar_open_time", "trajectory_mortar",
                 "cartesian_acceleration")
PLACE_PARAMS = ("place_offset", "approach_height", "approach_speed", "place_distance", "place_speed",
                "retract_height", "retract_speed", "cartesian_acceleration", "trajectory_transfer",
                "trajectory_approach", "trajectory_place", "trajectory_retract", "transfer_speed_fraction",
                "transfer_acceleration_fraction", "gripper_opening")


def _params(tp, names: Sequence[str]) -> dict:
    return {k: getattr(tp, k).to_dict() for k in names}


def localization_check(reflectors: np.ndarray, pose: Sequence[float], laser, occluders: Sequence[Occluder]) -> dict:
    """Which reflectors the laser will see from a station pose, and the geometry (GDOP)."""
    refl = np.asarray(reflectors, float).reshape(-1, 3) if len(reflectors) else np.zeros((0, 3))
    if len(refl) == 0:
        return {"reflectors": [], "gdop": None, "ok": False, "why": "the plan gives no reflectors"}
    sweep = np.c_[refl[:, :2], np.full(len(refl), laser.mount[2])]  # the beam plane
    vis = visible_reflectors(pose, sweep, laser.mount, occluders, laser.max_range)
    idx = np.flatnonzero(vis).tolist()
    out = {"reflectors": idx, "gdop": None, "ok": len(idx) >= 3}
    if len(idx) >= 3:
        g = gdop(laser_position(pose, laser.mount), refl[idx])
        out["gdop"] = g if math.isfinite(g) else None
        out["sweeps"] = LOCALIZE_SWEEPS
        out["expected_position_std_m"] = (laser.range_noise_std * g / math.sqrt(LOCALIZE_SWEEPS)
                                          if math.isfinite(g) else None)
        out["ok"] = math.isfinite(g)
    else:
        out["why"] = f"only {len(idx)} reflector(s) visible"
    return out


def _occluders_at(plan, layout, site_plan, laid: np.ndarray, k: int, order: dict) -> list[Occluder]:
    """What can block the laser at stop k (on arrival): the walls as built so far (their built
    height) and the pallets on site then (deck plus full stack height)."""
    from kbts.site import built_walls
    from kbts.stack import layer_height

    out = [Occluder(o.id, o.polygon, o.height) for o in built_walls(plan, layout, laid, margin=0.0)]
    for p in site_plan.pallets:
        first, last = site_plan.pallet_life.get(p.id, (None, None))
        if first is None or not (order[first] <= k <= order[last]):
            continue
        h = p.type.height + p.type.layers * layer_height(p.type, 0.065)
        out.append(Occluder(p.id, p.footprint(), h))
    return out


def build_program(plan, layout, site_plan, catalog, robot) -> tuple[list[dict], list[str], dict]:
    """(program tasks, warnings, parameter sets) for a planned site (:class:`kbts.site.SitePlan`).

    A pick / mortar / place task names its parameters as ``"<brick>/<mortar>#<phase>"``: the
    entry ``parameter_sets["<brick>/<mortar>"]["<phase>"]`` holds each parameter as
    ``{"value", "unit", "rule", "via"}`` (one copy per brick type and mortar instead of one per
    task: a house has tens of thousands of tasks)."""
    rules = RuleResolver(catalog)
    b = layout.bricks
    walls = {w.id: w for w in plan.walls}
    picks = {p.brick_index: p for p in site_plan.picks}
    routes = {r.to_id: r for r in site_plan.routes}
    reflectors = np.asarray(plan.site.reflectors, float) if plan.site.reflectors else np.zeros((0, 3))
    laser = robot.sensors.laser
    order = {st.id: k for k, st in enumerate(site_plan.stations)}
    laid = np.zeros(len(b), bool)
    obstacles = [Occluder(o.id, np.asarray(o.polygon, float), o.height) for o in plan.site.obstacles]
    index_of = {str(bid): i for i, bid in enumerate(b.id)}
    tasks: list[dict] = []
    warnings: list[str] = []
    sets: dict[str, dict] = {}
    lintels = {lt.id: lt for lt in layout.lintels}
    for k, st in enumerate(site_plan.stations):
        pose = (st.x, st.y, st.yaw)
        occluders = obstacles + _occluders_at(plan, layout, site_plan, laid, k, order)
        if st.id in routes:
            r = routes[st.id]
            tasks.append({"station": st.id, "task": "drive", "from": r.from_id, "length": r.length,
                          "segments": len(r.segments), "turns": len(r.rotations),
                          "mode": "steer wheels to each segment's heading, then drive; turn on the spot"})
        loc = localization_check(reflectors, pose, laser, occluders)
        if not loc["ok"]:
            warnings.append(f"station {st.id}: localisation not possible ({loc.get('why', 'poor geometry')})")
        tasks.append({"station": st.id, "task": "localize", **loc})
        tasks.append({"station": st.id, "task": "level", "tolerance_rad": robot.leveling.tolerance,
                      "stroke_min_m": robot.leveling.stroke_min, "stroke_max_m": robot.leveling.stroke_max})
        for bid in st.bricks:
            i = index_of[bid]
            pk = picks[i]
            wall = walls[str(b.wall[i])]
            key = f"{b.brick[i]}/{wall.mortar}"
            if key not in sets:
                tp = rules(str(b.brick[i]), wall.mortar)
                sets[key] = {"brick": str(b.brick[i]), "mortar": wall.mortar,
                             "pick": _params(tp, PICK_PARAMS), "mortar_pass": _params(tp, MORTAR_PARAMS),
                             "place": _params(tp, PLACE_PARAMS)}
            tasks.append({"station": st.id, "task": "pick", "brick": bid, "pallet": pk.pallet, "slot": pk.slot,
                          "pose": list(pk.pick_pose), "parameters": f"{key}#pick"})
            tasks.append({"station": st.id, "task": "mortar", "brick": bid, "mortar": wall.mortar,
                          "parameters": f"{key}#mortar_pass"})
            tasks.append({"station": st.id, "task": "place", "brick": bid,
                          "pose": [float(b.x[i]), float(b.y[i]), float(b.z[i]), float(b.yaw[i])],
                          "parameters": f"{key}#place"})
        for bid in st.bricks:
            laid[index_of[bid]] = True
        for lid in st.lintels:
            lt = lintels[lid]
            tasks.append({"station": st.id, "task": "set_lintel", "lintel": lid, "by": "crew",
                          "pose": [lt.x, lt.y, lt.z, lt.yaw], "mass": lt.mass})
    return tasks, warnings, sets


def task_parameters(document: dict, task: dict) -> dict:
    """The parameter dict (name -> {"value", "unit", "rule", "via"}) a program task names."""
    key, phase = task["parameters"].split("#")
    return document["parameter_sets"][key][phase]
