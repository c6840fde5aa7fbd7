"""The technology parameters of a robot program's brick cycles (:mod:`kbts.program`): per brick
type and mortar the rules' parameters (:class:`ParameterSet`, each naming the rule that set it;
:class:`ParameterSets` resolves them once per pair), the :class:`motion.pickplace.CycleParams`
they give the simulator (:func:`cycle_params`, or :func:`cycle_params_of` from the output
document's ``parameter_sets``), and a task's parameters in that document
(:func:`task_parameters`). Units: SI (m, m/s, m/s^2, N, s, rad).
"""
from __future__ import annotations

from dataclasses import dataclass, replace

from kbts.catalog.rules import RuleResolver, TechnologyParameters
from kbts.errors import RuleError
from motion.cartesian import CartesianLimits
from motion.pickplace import CycleParams

PICK_PARAMS = ("gripper_opening", "gripper_force", "pick_offset", "approach_height", "approach_speed",
               "clearance_band", "grip_overlap",
               "retract_height", "retract_speed", "cartesian_acceleration", "cartesian_jerk", "payload_mass",
               "trajectory_transfer", "trajectory_approach", "trajectory_retract", "transfer_speed_fraction",
               "transfer_acceleration_fraction")
MORTAR_PARAMS = ("mortar_pass_length", "mortar_pass_speed", "mortar_open_time", "mortar_pass_either_way", "trajectory_mortar",
                 "cartesian_acceleration", "cartesian_jerk")
PLACE_PARAMS = ("place_offset", "approach_height", "approach_speed", "place_distance", "place_speed",
                "clearance_band", "place_turn_limit", "release_overlap",
                "retract_height", "retract_speed", "cartesian_acceleration", "cartesian_jerk", "trajectory_transfer",
                "trajectory_approach", "trajectory_place", "trajectory_retract", "transfer_speed_fraction",
                "transfer_acceleration_fraction", "gripper_opening")
# the trajectory types each phase of the brick cycle (motion.pickplace) can run, and the
# CycleParams.transfer_method of the transfer's
CYCLE_TRAJECTORIES = {"transfer": ("ptp", "gear", "blend", "joint"), "mortar": ("linear",),
                      "approach": ("linear",), "place": ("linear",), "retract": ("linear",)}
TRANSFER_METHOD = {"joint": "ptp", "ptp": "ptp", "gear": "gear", "blend": "blend"}

Pose = tuple[float, float, float, float]


# ----------------------------------------------------------------------------- parameters
# what the brick cycle takes from the rules (every one is in a parameter set's phases)
CYCLE_RULE_PARAMS = ("approach_height", "retract_height", "approach_speed", "retract_speed", "place_distance",
                     "place_speed", "cartesian_acceleration", "transfer_speed_fraction",
                     "transfer_acceleration_fraction", "mortar_pass_length", "mortar_pass_speed", "pick_offset",
                     "place_offset", *(f"trajectory_{p}" for p in CYCLE_TRAJECTORIES))
# ... and what it takes when a rule sets it (else these defaults; documents written before them)
CYCLE_OPTIONAL = {"clearance_band": None, "grip_overlap": 0.0, "place_turn_limit": None, "cartesian_jerk": None,
                  "release_overlap": 0.0}


def cycle_params(tp: TechnologyParameters, base: CycleParams = CycleParams()) -> CycleParams:
    """The brick cycle's parameters from resolved technology rules (SI): approach and retract
    heights [m] and speeds [m/s], the last part of the descent (``place_distance`` [m] at
    ``place_speed`` [m/s]), the linear phases' acceleration [m/s^2], the joint transfers'
    speed and acceleration fractions, the mortar pass's length [m] and speed [m/s], the tool
    offsets [m], the lines' jerk where a rule sets ``cartesian_jerk`` [m/s^3]. What no rule sets
    (mortar station, dwell times, the jerk otherwise) stays ``base``'s. Raises
    :class:`kbts.errors.RuleError` naming the rule when it asks for a trajectory type the
    cycle does not run."""
    return _cycle_params({k: (getattr(tp, k).value, getattr(tp, k).rule)
                          for k in (*CYCLE_RULE_PARAMS, *CYCLE_OPTIONAL)}, base)


def cycle_params_of(parameter_set: dict, base: CycleParams = CycleParams()) -> CycleParams:
    """:func:`cycle_params` from a plan output's ``parameter_sets`` entry (``{"pick": {name:
    {"value", "unit", "rule", "via"}}, "mortar_pass": ..., "place": ...}``): the cycle a program
    document's brick tasks mean, for tools that read the document rather than the
    :class:`Program`."""
    found = {}
    for phase in ("pick", "mortar_pass", "place"):
        for k, p in parameter_set.get(phase, {}).items():
            found.setdefault(k, (p["value"], p.get("rule", "?")))
    missing = [k for k in CYCLE_RULE_PARAMS if k not in found]
    if missing:
        raise RuleError(f"the parameter set has no {missing}", code="rule_missing", path="parameter_sets")
    return _cycle_params(found, base)


def _cycle_params(v: dict, base: CycleParams) -> CycleParams:
    """From ``{name: (value, rule)}`` of :data:`CYCLE_RULE_PARAMS`."""
    for phase, kinds in CYCLE_TRAJECTORIES.items():
        value, rule = v[f"trajectory_{phase}"]
        if value not in kinds:
            raise RuleError(f"rule {rule!r} sets trajectory_{phase} = {value!r}: the brick cycle runs its "
                            f"{phase} phase as {' or '.join(repr(k) for k in kinds)}", code="trajectory_unsupported",
                            path=f"rules.{rule}.trajectory_{phase}")
    x = {**CYCLE_OPTIONAL, **{k: val for k, (val, _) in v.items()}}
    lin = base.linear
    acc = float(x["cartesian_acceleration"])
    jerk = lin.j if x["cartesian_jerk"] is None else float(x["cartesian_jerk"])
    approach = CartesianLimits(v=float(x["approach_speed"]), a=acc, j=jerk, omega=lin.omega, alpha=lin.alpha,
                               zeta=lin.zeta)
    retract = CartesianLimits(v=float(x["retract_speed"]), a=acc, j=jerk, omega=lin.omega, alpha=lin.alpha,
                              zeta=lin.zeta)
    return replace(base, approach_height=float(x["approach_height"]), retract_height=float(x["retract_height"]),
                   settle_height=float(x["place_distance"]), linear=approach, retract=retract,
                   placement_speed=float(x["place_speed"]), mortar_pass_length=float(x["mortar_pass_length"]),
                   mortar_speed=float(x["mortar_pass_speed"]), transfer_speed=float(x["transfer_speed_fraction"]),
                   transfer_acceleration=float(x["transfer_acceleration_fraction"]),
                   transfer_method=TRANSFER_METHOD[x["trajectory_transfer"]],
                   clearance_band=_band(x), grip_overlap=float(x["grip_overlap"]),
                   release_overlap=float(x["release_overlap"]),
                   place_turn_limit=None if x["place_turn_limit"] is None else float(x["place_turn_limit"]),
                   pick_offset=tuple(float(c) for c in x["pick_offset"]),
                   place_offset=tuple(float(c) for c in x["place_offset"]))


def _band(x: dict) -> float | None:
    """The clearance band [m] from the parameter values ``x``: at most the approach and retract
    heights, above the settle stretch (None: the whole approach height)."""
    b = x.get("clearance_band")
    if b is None:
        return None
    b = min(float(b), float(x["approach_height"]), float(x["retract_height"]))
    return b if b > float(x["place_distance"]) else None


@dataclass(frozen=True)
class ParameterSet:
    """The parameters of laying brick type ``brick`` in mortar ``mortar``: the rules'
    ``technology`` (each parameter naming its rule) and the brick ``cycle`` they give. Shared by
    every task of that brick type and mortar (one copy, not one per task)."""

    key: str  # "<brick>/<mortar>"
    technology: TechnologyParameters
    cycle: CycleParams

    def phase(self, name: str) -> dict:
        """``{parameter: {"value", "unit", "rule", "via"}}`` of phase ``pick`` | ``mortar_pass``
        | ``place``."""
        names = {"pick": PICK_PARAMS, "mortar_pass": MORTAR_PARAMS, "place": PLACE_PARAMS}[name]
        return {k: getattr(self.technology, k).to_dict() for k in names}

    def to_json(self) -> dict:
        return {"brick": self.technology.brick, "mortar": self.technology.mortar,
                **{ph: self.phase(ph) for ph in ("pick", "mortar_pass", "place")}}



class ParameterSets:
    """Brick index -> its :class:`ParameterSet` (the rules of its brick type and its wall's
    mortar, resolved once per pair): what the program's tasks carry, and what the site
    schedule (:mod:`kbts.site_schedule`) times the cycles with. ``sets``: key -> set, in the
    order first asked for. Raises :class:`kbts.errors.RuleError` as :func:`cycle_params`."""

    def __init__(self, catalog, plan, layout) -> None:
        self.rules = RuleResolver(catalog)
        self.plan, self.layout = plan, layout
        self.b = layout.bricks
        self.mortar = {w.id: w.mortar for w in plan.walls}
        self.sets: dict[str, ParameterSet] = {}

    def __call__(self, i: int) -> ParameterSet:
        brick, mortar = str(self.b.brick[i]), self.mortar[str(self.b.wall[i])]
        key = f"{brick}/{mortar}"
        ps = self.sets.get(key)
        if ps is None:
            tp = self.rules(brick, mortar)
            ps = self.sets[key] = ParameterSet(key, tp, cycle_params(tp))
        return ps


def task_parameters(document: dict, task: dict) -> dict:
    """The parameter dict (name -> {"value", "unit", "rule", "via"}) a program task names."""
    key, phase = task["parameters"].split("#")
    return document["parameter_sets"][key][phase]
