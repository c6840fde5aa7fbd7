"""Technology rules: from catalogue knowledge to the motion and grasping parameters of a brick.

The robot program's parameters (gripper opening and force, pick/place offsets, approach and
retract heights and speeds, the mortar pass, the mortar's open time, payload-scaled speed and
acceleration, the trajectory type of each phase) come from rules stored in the catalogue
(``data/materials/rules.yaml`` -> table ``catalog_rules``), not from constants here. Each rule
has an id, a source, what it applies to (a brick type, a mortar, both, or any) and a mapping
of parameter names to SI values.

:func:`resolve_rules` picks, for every parameter, the most specific applicable rule (brick and
mortar > brick > mortar > any; then the higher ``priority``; two different values at the same
rank are a :class:`~kbts.errors.RuleError`). Derived parameters are computed from resolved
inputs and the catalogue entries:

- ``gripper_opening = brick.width + gripper_clearance`` [m] (the jaws close across the width);
- ``gripper_force = grip_safety_factor * m * (g + a) / (2 * grip_friction_coefficient)`` [N],
  m the brick mass [kg], a the payload-scaled ``cartesian_acceleration`` [m/s^2];
- ``acceleration_scale = clamp((m_ref / m) ** acceleration_scale_exponent, min_scale, 1)``,
  ``speed_scale = clamp((m_ref / m) ** speed_scale_exponent, min_scale, 1)`` (the paper: a loaded
  arm must accelerate gently or the structure vibrates); the Cartesian speeds, the
  acceleration and ``transfer_speed_fraction`` are returned already scaled;
- ``mortar_pass_length = brick.length + mortar_pass_extra`` [m];
- ``mortar_open_time = open_time_factor * mortar.open_time_s`` [s].

A rule may also set a derived parameter directly (e.g. ``gripper_force``), which then wins.
Every returned :class:`Param` carries ``rule`` (the id of the rule that set its value) and
``via`` (further rules / catalogue entries it was computed with), so a site engineer can see
why the robot moves as it does and change the rule rather than the code.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Any

from kbts.catalog.types import Catalog, TechnologyRule
from kbts.errors import RuleError, did_you_mean

G = 9.81  # [m/s^2]
# ptp: the phase-synchronised profile from rest to rest ("joint" is its older name); gear: the
# paper's electronic gear; blend: jerk-limited motion through via points, stopping only where the
# work needs rest (joint transfers only); linear: RMRC support points into the contour spline
TRAJECTORY_TYPES = ("ptp", "gear", "blend", "linear", "joint")
PHASES = ("transfer", "mortar", "approach", "place", "retract")

# name -> (unit, check) for parameters a rule may set
_PARAM_SPECS: dict[str, tuple[str, str]] = {
    **{f"trajectory_{p}": ("", "trajectory") for p in PHASES},
    "approach_height": ("m", "positive"),
    "retract_height": ("m", "positive"),
    "approach_speed": ("m/s", "positive"),
    "place_distance": ("m", "nonneg"),
    "place_speed": ("m/s", "positive"),
    "retract_speed": ("m/s", "positive"),
    "cartesian_acceleration": ("m/s^2", "positive"),
    "cartesian_jerk": ("m/s^3", "positive"),
    "transfer_speed_fraction": ("", "fraction"),
    "pick_offset": ("m", "vec3"),
    "place_offset": ("m", "vec3"),
    "gripper_clearance": ("m", "nonneg"),
    "clearance_band": ("m", "positive"),
    "grip_overlap": ("m", "nonneg"),
    "release_overlap": ("m", "nonneg"),
    "unit_height_tolerance_factor": ("", "nonneg"),
    "place_contact_margin": ("m", "nonneg"),
    "mortar_pass_either_way": ("", "bool"),
    "place_turn_limit": ("rad", "nonneg"),
    "grip_friction_coefficient": ("", "positive"),
    "grip_safety_factor": ("", "at_least_one"),
    "payload_reference_mass": ("kg", "positive"),
    "acceleration_scale_exponent": ("", "nonneg"),
    "speed_scale_exponent": ("", "nonneg"),
    "min_scale": ("", "fraction"),
    "open_time_factor": ("", "positive"),
    "mortar_pass_extra": ("m", "finite"),
    "mortar_pump_delivery": ("m^3/s", "positive"),
    "mortar_bed_thickness": ("m", "positive"),
    # derived parameters a rule may set directly
    "gripper_opening": ("m", "positive"),
    "gripper_force": ("N", "positive"),
    "mortar_pass_length": ("m", "positive"),
    "mortar_pass_speed": ("m/s", "positive"),
    "mortar_open_time": ("s", "positive"),
    "speed_scale": ("", "fraction"),
    "acceleration_scale": ("", "fraction"),
    # masonry rules the layout applies and names (data/materials/masonry_rules.yaml)
    "min_cut_length": ("m", "nonneg"),
    "gauge_bed_joint_min": ("m", "positive"),
    "gauge_bed_joint_max": ("m", "positive"),
    "lap_height_fraction": ("", "nonneg"),
    "lap_min_length": ("m", "nonneg"),
    "lift_per_day": ("m", "positive"),
    "movement_joint_spacing": ("m", "positive"),
    "movement_joint_width": ("m", "positive"),
    "slenderness_limit": ("", "positive"),
    "free_standing_effective_height_factor": ("", "positive"),
    "levelling_course_min_height": ("m", "positive"),
    # wall ties of cavity walls and veneers (kbts.wall_ties)
    "wall_tie_horizontal_spacing": ("m", "positive"),
    "wall_tie_vertical_spacing": ("m", "positive"),
    "wall_tie_wide_cavity": ("m", "nonneg"),
    "wall_tie_wide_horizontal_spacing": ("m", "positive"),
    "wall_tie_edge_distance": ("m", "positive"),
    "wall_tie_edge_vertical_spacing": ("m", "positive"),
    "wall_tie_embedment": ("m", "positive"),
    "wall_tie_lengths": ("m", "lengths"),
    "wall_tie_level_tolerance": ("m", "nonneg"),
    "veneer_tie_horizontal_spacing": ("m", "positive"),
    "veneer_tie_vertical_spacing": ("m", "positive"),
    # the site planner's pallets across the wall (kbts.transfer_clearance)
    "pallet_across_clearance": ("m", "nonneg"),
    "pallet_across_max_wall_height": ("m", "positive"),
}
PARAMETER_NAMES: tuple[str, ...] = tuple(_PARAM_SPECS)
MASONRY_PARAMETERS: tuple[str, ...] = (
    "min_cut_length", "gauge_bed_joint_min", "gauge_bed_joint_max", "lap_height_fraction", "lap_min_length",
    "lift_per_day", "movement_joint_spacing", "movement_joint_width", "slenderness_limit", "free_standing_effective_height_factor",
    "levelling_course_min_height", "wall_tie_horizontal_spacing", "wall_tie_vertical_spacing", "wall_tie_wide_cavity",
    "wall_tie_wide_horizontal_spacing", "wall_tie_edge_distance", "wall_tie_edge_vertical_spacing", "wall_tie_embedment",
    "wall_tie_lengths", "wall_tie_level_tolerance", "veneer_tie_horizontal_spacing", "veneer_tie_vertical_spacing",
    "pallet_across_clearance", "pallet_across_max_wall_height")


@dataclass(frozen=True)
class Param:
    """A resolved parameter: ``value`` in ``unit``, set by rule ``rule``, computed ``via`` others."""

    value: Any
    rule: str
    unit: str = ""
    via: tuple[str, ...] = ()

    def to_dict(self) -> dict:
        v = list(self.value) if isinstance(self.value, tuple) else self.value
        return {"value": v, "unit": self.unit, "rule": self.rule, "via": list(self.via)}


@dataclass(frozen=True)
class TechnologyParameters:
    """Everything the program generator needs for one brick type laid in one mortar (SI).

    Speeds and accelerations are already scaled for the payload. Offsets are in the brick's
    frame (x along its length, z up) from its centre to the tool point [m].
    """

    brick: str
    mortar: str
    payload_mass: Param  # [kg]
    gripper_opening: Param  # [m]
    gripper_force: Param  # [N]
    pick_offset: Param  # (dx, dy, dz) [m]
    place_offset: Param  # (dx, dy, dz) [m]
    approach_height: Param  # [m] above the target where the linear descent starts
    retract_height: Param  # [m] above the target where the linear lift ends
    approach_speed: Param  # [m/s]
    place_distance: Param  # [m] last part of the descent, at place_speed
    place_speed: Param  # [m/s]
    retract_speed: Param  # [m/s]
    cartesian_acceleration: Param  # [m/s^2] of the linear phases
    transfer_speed_fraction: Param  # of each joint's velocity limit
    transfer_acceleration_fraction: Param  # of each joint's acceleration limit
    speed_scale: Param
    acceleration_scale: Param
    mortar_pass_length: Param  # [m]
    mortar_pass_speed: Param  # [m/s] (unless a rule sets it: the pump delivery over the brick width x bed thickness)
    mortar_open_time: Param  # [s] longest time between mortar and placement
    clearance_band: Param  # [m] straight lines above pick and place when blending (None: approach_height)
    grip_overlap: Param  # [m] the gripper starts closing this far above the pick
    release_overlap: Param  # [m] the place retract's first metres run while the jaws finish opening
    mortar_pass_either_way: Param  # the pass may run against its mount's yaw (kbts.applicator.choose_mount)
    place_turn_limit: Param  # [rad] the held brick's largest turn between grip and release (None: no limit)
    # [m/s^3] of the linear phases, payload-scaled as the acceleration; None: no rule sets it
    # (the cycle's default, motion.cartesian.CartesianLimits)
    cartesian_jerk: Param
    trajectory_transfer: Param  # "ptp" | "gear" | "blend" ("joint" = "ptp")
    trajectory_mortar: Param
    trajectory_approach: Param
    trajectory_place: Param
    trajectory_retract: Param

    def params(self) -> dict[str, Param]:
        """Name -> :class:`Param` for every parameter."""
        return {f.name: getattr(self, f.name) for f in fields(self) if f.name not in ("brick", "mortar")}

    def trajectory(self, phase: str) -> str:
        """The trajectory type (one of :data:`TRAJECTORY_TYPES`) of a phase (one of :data:`PHASES`)."""
        return getattr(self, f"trajectory_{phase}").value

    def rules_used(self) -> list[str]:
        """Ids of every rule (and catalogue entry) that contributed, sorted."""
        out: set[str] = set()
        for p in self.params().values():
            out.add(p.rule)
            out.update(p.via)
        return sorted(out)

    def to_dict(self) -> dict:
        """``{"brick", "mortar", "parameters": {name: {"value", "unit", "rule", "via"}}}``."""
        return {"brick": self.brick, "mortar": self.mortar,
                "parameters": {k: p.to_dict() for k, p in self.params().items()}}


def _check_value(rule_id: str, name: str, value: Any) -> Any:
    if name not in _PARAM_SPECS:
        import difflib

        close = difflib.get_close_matches(name, PARAMETER_NAMES, n=1)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        raise RuleError(f"rule {rule_id!r} sets unknown parameter {name!r}{hint}", code="rule_unknown_parameter",
                        path=f"rules.{rule_id}.parameters.{name}")
    unit, check = _PARAM_SPECS[name]
    path = f"rules.{rule_id}.parameters.{name}"

    def bad(what: str) -> RuleError:
        return RuleError(f"rule {rule_id!r}: {name} must be {what} (got {value!r})", code="rule_invalid_value", path=path)

    if check == "trajectory":
        if value not in TRAJECTORY_TYPES:
            raise bad(" or ".join(repr(t) for t in TRAJECTORY_TYPES))
        return value
    if check == "bool":
        if not isinstance(value, bool):
            raise bad("true or false")
        return value
    if check == "lengths":
        if not (isinstance(value, (list, tuple)) and value):
            raise bad("a non-empty list of lengths [m]")
        vals = tuple(sorted(_num(rule_id, name, v, bad) for v in value))
        if vals[0] <= 0:
            raise bad("a list of positive lengths [m]")
        return vals
    if check == "vec3":
        if not (isinstance(value, (list, tuple)) and len(value) == 3):
            raise bad("a list of 3 numbers [m]")
        vals = tuple(_num(rule_id, name, v, bad) for v in value)
        return vals
    v = _num(rule_id, name, value, bad)
    if check == "positive" and not v > 0:
        raise bad("positive")
    if check == "nonneg" and not v >= 0:
        raise bad("non-negative")
    if check == "fraction" and not 0 < v <= 1:
        raise bad("in (0, 1]")
    if check == "at_least_one" and not v >= 1:
        raise bad(">= 1")
    return v


def _num(rule_id: str, name: str, v: Any, bad) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise bad("a finite number")
    return float(v)


def validate_rules(catalog: Catalog) -> None:
    """Check every rule of the catalogue (see :func:`validate_rule`)."""
    for r in catalog.rules.values():
        validate_rule(r, catalog)


def validate_rule(r: TechnologyRule, catalog: Catalog) -> None:
    """Check one rule before it is stored: known parameter names, valid values, known brick /
    mortar ids. Raises :class:`RuleError` with ``path`` ``rules.<id>.parameters.<name>``."""
    if r.brick is not None and r.brick not in catalog.bricks:
        raise RuleError(f"rule {r.id!r} applies to unknown brick {r.brick!r}{did_you_mean(r.brick, catalog.bricks)}",
                        code="rule_unknown_target", path=f"rules.{r.id}.applies_to.brick")
    if r.mortar is not None and r.mortar not in catalog.mortars:
        raise RuleError(f"rule {r.id!r} applies to unknown mortar {r.mortar!r}{did_you_mean(r.mortar, catalog.mortars)}",
                        code="rule_unknown_target", path=f"rules.{r.id}.applies_to.mortar")
    for name, value in r.parameters.items():
        _check_value(r.id, name, value)


def _rank(rule: TechnologyRule) -> tuple[int, int]:
    return (2 * (rule.brick is not None) + (rule.mortar is not None), rule.priority)


def _select(catalog: Catalog, brick_id: str, mortar_id: str) -> dict[str, tuple[Any, str]]:
    """name -> (value, rule id) from the winning rule for each parameter."""
    applicable = [r for r in catalog.rules.values()
                  if r.brick in (None, brick_id) and r.mortar in (None, mortar_id)]
    chosen: dict[str, tuple[Any, str, tuple[int, int]]] = {}
    for r in sorted(applicable, key=lambda r: (_rank(r), r.id)):
        rank = _rank(r)
        for name, raw in r.parameters.items():
            value = _check_value(r.id, name, raw)
            prev = chosen.get(name)
            if prev is not None and prev[2] == rank and prev[0] != value:
                raise RuleError(
                    f"rules {prev[1]!r} and {r.id!r} both set {name} for brick {brick_id!r} with mortar "
                    f"{mortar_id!r} ({prev[0]!r} vs {value!r}) at the same specificity and priority; "
                    f"give one a higher priority", code="rule_conflict", path=f"rules.{r.id}.parameters.{name}")
            chosen[name] = (value, r.id, rank)
    return {k: (v, rid) for k, (v, rid, _) in chosen.items()}


def resolve_rules(catalog: Catalog, brick_id: str, mortar_id: str) -> TechnologyParameters:
    """The technology parameters for laying brick type ``brick_id`` in mortar ``mortar_id``.

    Raises :class:`kbts.errors.CatalogError` for an unknown brick or mortar and
    :class:`kbts.errors.RuleError` when no rule sets a needed parameter or two rules conflict.
    For many bricks use :class:`RuleResolver`, which caches per (brick, mortar).
    """
    brick = catalog.brick(brick_id)
    mortar = catalog.mortar(mortar_id)
    sel = _select(catalog, brick_id, mortar_id)
    brick_ref = f"brick:{brick_id}"
    mortar_ref = f"mortar:{mortar_id}"

    def need(name: str) -> tuple[Any, str]:
        if name not in sel:
            raise RuleError(f"no technology rule sets {name!r} for brick {brick_id!r} with mortar {mortar_id!r}",
                            code="rule_missing", path=None)
        return sel[name]

    def base(name: str) -> Param:
        v, rid = need(name)
        return Param(v, rid, _PARAM_SPECS[name][0])

    def optional(name: str, default: Any) -> Param:
        if name in sel:
            return base(name)
        return Param(default, "default", _PARAM_SPECS[name][0])

    m = brick.mass
    payload = Param(m, brick_ref, "kg")

    def scale(name: str, exp_name: str) -> Param:
        if name in sel:
            return base(name)
        m_ref, r1 = need("payload_reference_mass")
        exp, r2 = need(exp_name)
        lo, r3 = need("min_scale")
        s = min(1.0, max(lo, (m_ref / m) ** exp)) if m > 0 else 1.0
        via = tuple(dict.fromkeys(x for x in (r2, r3, brick_ref) if x != r1))
        return Param(s, r1, "", via)

    speed_scale = scale("speed_scale", "speed_scale_exponent")
    accel_scale = scale("acceleration_scale", "acceleration_scale_exponent")

    def scaled(name: str, by: Param) -> Param:
        p = base(name)
        return Param(p.value * by.value, p.rule, p.unit, tuple(dict.fromkeys((by.rule, *by.via))))

    cart_acc = scaled("cartesian_acceleration", accel_scale)

    if "gripper_opening" in sel:
        opening = base("gripper_opening")
    else:
        c, rid = need("gripper_clearance")
        opening = Param(brick.width + c, rid, "m", (brick_ref,))
    if "gripper_force" in sel:
        force = base("gripper_force")
    else:
        mu, r_mu = need("grip_friction_coefficient")
        sf, r_sf = need("grip_safety_factor")
        f = sf * m * (G + cart_acc.value) / (2.0 * mu)
        via = tuple(dict.fromkeys(x for x in (r_sf, brick_ref, cart_acc.rule, *cart_acc.via) if x != r_mu))
        force = Param(f, r_mu, "N", via)
    if "mortar_pass_length" in sel:
        pass_len = base("mortar_pass_length")
    else:
        extra, rid = need("mortar_pass_extra")
        pass_len = Param(brick.length + extra, rid, "m", (brick_ref,))
    if "mortar_pass_speed" in sel:
        pass_speed = base("mortar_pass_speed")
    else:  # the pump fills the bed it passes under: delivery over the bed's section
        q, rid = need("mortar_pump_delivery")
        t, r_t = need("mortar_bed_thickness")
        via = tuple(dict.fromkeys(x for x in (r_t, brick_ref) if x != rid))
        pass_speed = Param(q / (brick.width * t), rid, "m/s", via)
    if "place_distance" in sel:
        place_distance = base("place_distance")
    else:  # the slow stroke from where the fresh bed can first touch the course below
        t, r_t = need("mortar_bed_thickness")
        k, rid = need("unit_height_tolerance_factor")
        margin, r_m = need("place_contact_margin")
        joint, r_j = sel.get("gauge_bed_joint_min", (0.0, None))  # no gauge: the bed may touch at its full thickness
        dev = k * math.sqrt(brick.height * 1e3) * 1e-3  # [m] the unit's height deviation (EN 771-1 T2: k = 0.25)
        via = tuple(dict.fromkeys(x for x in (r_t, r_j, r_m, brick_ref) if x is not None and x != rid))
        place_distance = Param(max(t - joint, 0.0) + dev + margin, rid, "m", via)
    if "mortar_open_time" in sel:
        open_time = base("mortar_open_time")
    else:
        k, rid = need("open_time_factor")
        open_time = Param(k * mortar.open_time_s, rid, "s", (mortar_ref,))

    return TechnologyParameters(
        brick=brick_id,
        mortar=mortar_id,
        payload_mass=payload,
        gripper_opening=opening,
        gripper_force=force,
        pick_offset=base("pick_offset"),
        place_offset=base("place_offset"),
        approach_height=base("approach_height"),
        retract_height=base("retract_height"),
        approach_speed=scaled("approach_speed", speed_scale),
        place_distance=place_distance,
        place_speed=scaled("place_speed", speed_scale),
        retract_speed=scaled("retract_speed", speed_scale),
        cartesian_acceleration=cart_acc,
        transfer_speed_fraction=scaled("transfer_speed_fraction", speed_scale),
        transfer_acceleration_fraction=Param(accel_scale.value, accel_scale.rule, "", accel_scale.via),
        speed_scale=speed_scale,
        acceleration_scale=accel_scale,
        mortar_pass_length=pass_len,
        mortar_pass_speed=pass_speed,
        mortar_open_time=open_time,
        clearance_band=optional("clearance_band", None),
        grip_overlap=optional("grip_overlap", 0.0),
        release_overlap=optional("release_overlap", 0.0),
        mortar_pass_either_way=optional("mortar_pass_either_way", False),
        place_turn_limit=optional("place_turn_limit", None),
        cartesian_jerk=scaled("cartesian_jerk", accel_scale) if "cartesian_jerk" in sel else optional("cartesian_jerk", None),
        **{f"trajectory_{p}": base(f"trajectory_{p}") for p in PHASES},
    )


@dataclass(frozen=True)
class MasonryRules:
    """The masonry (trade) rules for one brick type in one mortar, each a :class:`Param` or
    None when no rule of the catalogue sets it (then the layout does not apply it).

    min_cut_length: no piece shorter than this is laid [m] (beside the brick type's own
    ``min_cut_fraction``); gauge_bed_joint_min / _max: the range bed joints may take to bring
    sills and heads onto course lines [m]; lap_height_fraction and lap_min_length: EN 1996-1-1
    8.1.4, units overlap by max(fraction x unit height, length) [-, m]; lift_per_day: the
    height of wall built in one day [m]; movement_joint_spacing: the longest wall without a
    movement joint [m], movement_joint_width: the gap such a joint leaves [m]; slenderness_limit: the largest effective height over thickness [-],
    with free_standing_effective_height_factor: effective height over height of a wall free at
    its top and ends [-]; levelling_course_min_height: a wall whose whole courses stop short of
    a wall or storey standing on it is finished with a levelling course of units cut to height
    (:mod:`kbts.levelling`), no unit cut lower than this [m]; wall_tie_*: the ties of a cavity
    wall's leaves (:mod:`kbts.wall_ties`): the greatest horizontal and vertical spacing [m] (the
    horizontal one ``wall_tie_wide_horizontal_spacing`` for cavities wider than
    ``wall_tie_wide_cavity``), the extra ties within ``wall_tie_edge_distance`` of reveals,
    movement joints and free ends at ``wall_tie_edge_vertical_spacing`` [m], the embedment in each
    leaf and the catalogue's tie lengths (a tuple) [m], the largest difference in level between
    the two leaves' bed joints a tie bridges [m]; veneer_tie_*: the spacings of a veneer's ties to a
    frame backing [m]; pallet_across_clearance: a pallet may stand across the wall from its stop
(the site planner's rule ``pallet-across-wall``, :mod:`kbts.transfer_clearance`) where the held
brick's bed (the open jaws' tips on the return) stays this far above the masonry built by then
along every free motion over it [m], and the masonry standing there by the end of the stop is
at most pallet_across_max_wall_height high [m]."""

    brick: str
    mortar: str
    min_cut_length: Param | None = None
    gauge_bed_joint_min: Param | None = None
    gauge_bed_joint_max: Param | None = None
    lap_height_fraction: Param | None = None
    lap_min_length: Param | None = None
    lift_per_day: Param | None = None
    movement_joint_spacing: Param | None = None
    movement_joint_width: Param | None = None
    slenderness_limit: Param | None = None
    free_standing_effective_height_factor: Param | None = None
    levelling_course_min_height: Param | None = None
    wall_tie_horizontal_spacing: Param | None = None
    wall_tie_vertical_spacing: Param | None = None
    wall_tie_wide_cavity: Param | None = None
    wall_tie_wide_horizontal_spacing: Param | None = None
    wall_tie_edge_distance: Param | None = None
    wall_tie_edge_vertical_spacing: Param | None = None
    wall_tie_embedment: Param | None = None
    wall_tie_lengths: Param | None = None
    wall_tie_level_tolerance: Param | None = None
    veneer_tie_horizontal_spacing: Param | None = None
    veneer_tie_vertical_spacing: Param | None = None
    pallet_across_clearance: Param | None = None
    pallet_across_max_wall_height: Param | None = None

    def value(self, name: str, default: float) -> float:
        p = getattr(self, name)
        return default if p is None else float(p.value)

    def lap_min(self, unit_height: float) -> tuple[float, str | None]:
        """(the least lap between perpends of consecutive courses [m], the rule's id) for units
        ``unit_height`` high [m]; (0, None) when no rule sets it."""
        f, m = self.lap_height_fraction, self.lap_min_length
        if f is None and m is None:
            return 0.0, None
        v = max(self.value("lap_height_fraction", 0.0) * unit_height, self.value("lap_min_length", 0.0))
        rid = (f or m).rule if (f is None or m is None or f.rule == m.rule) else f"{f.rule}+{m.rule}"
        return v, rid

    def rules_used(self) -> list[str]:
        return sorted({getattr(self, n).rule for n in MASONRY_PARAMETERS if getattr(self, n) is not None})


def resolve_masonry(catalog: Catalog, brick_id: str, mortar_id: str) -> MasonryRules:
    """The :class:`MasonryRules` for laying ``brick_id`` in ``mortar_id`` (most specific rule
    wins, as for :func:`resolve_rules`); unknown brick or mortar ids resolve the rules that
    apply to any."""
    sel = _select(catalog, brick_id, mortar_id)
    params = {n: Param(sel[n][0], sel[n][1], _PARAM_SPECS[n][0]) for n in MASONRY_PARAMETERS if n in sel}
    out = MasonryRules(brick_id, mortar_id, **params)
    lo, hi = out.gauge_bed_joint_min, out.gauge_bed_joint_max
    if lo is not None and hi is not None and lo.value > hi.value:
        raise RuleError(f"rules {lo.rule!r} / {hi.rule!r}: gauge_bed_joint_min {lo.value} m exceeds gauge_bed_joint_max "
                        f"{hi.value} m", code="rule_invalid_value", path=f"rules.{hi.rule}.parameters.gauge_bed_joint_max")
    return out


class RuleResolver:
    """:func:`resolve_rules` with a cache per (brick, mortar), for programs of many bricks."""

    def __init__(self, catalog: Catalog) -> None:
        self.catalog = catalog
        self._cache: dict[tuple[str, str], TechnologyParameters] = {}

    def __call__(self, brick_id: str, mortar_id: str) -> TechnologyParameters:
        key = (brick_id, mortar_id)
        hit = self._cache.get(key)
        if hit is None:
            hit = self._cache[key] = resolve_rules(self.catalog, brick_id, mortar_id)
        return hit


__all__ = ["MASONRY_PARAMETERS", "MasonryRules", "PARAMETER_NAMES", "PHASES", "Param", "resolve_masonry", "RuleResolver", "TechnologyParameters", "resolve_rules",
           "validate_rule", "validate_rules"]
