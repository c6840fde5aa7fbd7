"""The options of each job kind, one strict pydantic model per kind, with bounds.

Shared by the API (checked at ``POST /v1/jobs``, so a bad option is a 422 before a job row
exists), the job runner (the same model builds ``sim.execute.SimOptions``), the CLI's ``simulate``
and the batch site files. Strict: no string-to-number or number-to-bool coercion, no NaN or
infinity, no unknown names. Errors are :class:`service.errors.InvalidRequest` naming
``options.<field>`` (``unknown_option`` for a name the kind does not have, ``invalid_option``
for a bad value).

Units: noise and lengths [m], angles [rad], times [s], slip [-] (a fraction of wheel travel).
"""
from __future__ import annotations

from typing import Any, Literal, Optional, Union

from pydantic import BaseModel, ConfigDict, Field, StrictBool, StrictInt, ValidationError

from kbts.site_options import SiteOptions
from service.errors import InvalidRequest

MAX_SEED = 2**63 - 1  # seeds fit a signed 64-bit integer (numpy, PostgreSQL bigint)
MAX_COUNT = 10_000_000  # bricks, ticks and other counts: above any plan the service accepts
MAX_FAULTS = 32
DRIVES = ("keb", "ls600")  # the converter presets of data/robots/construction-robot.yaml

_STRICT = ConfigDict(extra="forbid", strict=True, allow_inf_nan=False, frozen=True)


class FaultOptions(BaseModel):
    """One injected fault as an object (``sim.execute.FaultSpec``); the CLI's string form
    ``"jam:axis=d3,brick=2,at=3"`` is accepted too."""

    model_config = _STRICT

    kind: Literal["jam", "lost_reflector", "estop"]
    axis: Optional[str] = Field(None, min_length=1, max_length=16)
    brick: StrictInt = Field(0, ge=0, le=MAX_COUNT)
    at: float = Field(1.0, ge=0.0, le=3600.0, description="[s] into the brick's cycle")
    reflector: StrictInt = Field(0, ge=0, le=63)
    station: Optional[str] = Field(None, min_length=1, max_length=200)
    hold: float = Field(1.0, ge=0.0, le=3600.0, description="[s]")


class CycleOverrides(BaseModel):
    """Brick-cycle overrides (``motion.pickplace.CycleParams`` fields), SI units."""

    model_config = _STRICT

    approach_height: float = Field(None, gt=0.0, le=2.0, description="[m]")
    retract_height: float = Field(None, gt=0.0, le=2.0, description="[m]")
    settle_height: float = Field(None, ge=0.0, le=0.5, description="[m]")
    placement_speed: float = Field(None, gt=0.0, le=1.0, description="[m/s]")
    mortar: StrictBool = None
    mortar_station: list[float] = Field(None, min_length=4, max_length=4,
                                        description="(x, y, z [m], yaw [rad]) in the arm base frame")
    mortar_pass_length: float = Field(None, gt=0.0, le=2.0, description="[m]")
    mortar_speed: float = Field(None, gt=0.0, le=2.0, description="[m/s]")
    transfer_speed: float = Field(None, gt=0.0, le=1.0, description="[-] fraction of the joint limits")
    transfer_profile: Literal["scurve", "trapezoid"] = None
    grip_time: float = Field(None, ge=0.0, le=60.0, description="[s]")
    release_time: float = Field(None, ge=0.0, le=60.0, description="[s]")
    symmetric_brick: StrictBool = None
    support_dt: float = Field(None, ge=1e-4, le=1.0, description="[s]")
    dt: float = Field(None, ge=1e-4, le=0.1, description="[s] servo period")


_SITE = SiteOptions()  # the site planner's defaults (kbts.site_options), not repeated here


class SitePlanningOptions(BaseModel):
    """The site planner's options (:class:`kbts.site_options.SiteOptions`, whose docstring
    explains each): reflectors, the placement error budget, the laser, the work calendar, the
    station search, the collision check and the memory limit. SI units."""

    model_config = _STRICT

    reflectors: Optional[Literal["auto", "given", "off"]] = Field(
        _SITE.reflectors, description="auto: propose reflector posts where stops cannot localise; given: the "
                                      "plan's only (refuse otherwise); off: do not check localisation; "
                                      "unset: as the plan's site.reflectors names it, else auto")
    placement_tolerance: float = Field(_SITE.placement_tolerance, gt=0.0, le=1.0,
                                       description="[m] p95 radial placement error budget")
    share_localisation: float = Field(_SITE.share_localisation, gt=0.0, le=1.0, description="[-] of the budget")
    share_levelling: float = Field(_SITE.share_levelling, ge=0.0, le=1.0, description="[-] of the budget")
    share_arm: float = Field(_SITE.share_arm, ge=0.0, le=1.0, description="[-] of the budget")
    share_grip: float = Field(_SITE.share_grip, ge=0.0, le=1.0, description="[-] of the budget")
    laser_range_noise: Optional[float] = Field(_SITE.laser_range_noise, gt=0.0, le=1.0,
                                               description="[m] std (None: the robot's)")
    localise_sweeps: StrictInt = Field(_SITE.localise_sweeps, ge=1, le=10_000, description="laser sweeps averaged a stop")
    hours_per_day: float = Field(_SITE.hours_per_day, gt=0.0, le=24.0, description="[h] of robot work a day")
    days_per_week: StrictInt = Field(_SITE.days_per_week, ge=1, le=7, description="[d] working days a week")
    lift_per_day: float = Field(_SITE.lift_per_day, gt=0.0, le=100.0, description="[m] a wall may rise in a day")
    memory_limit: StrictInt = Field(_SITE.memory_limit, ge=64 * 1024**2, le=2**50,
                                    description="[B] refuse a plan whose site planning would need more")
    optimise_seconds: float = Field(_SITE.optimise_seconds, ge=0.0, le=3600.0, description="[s] station search cap")
    optimise_repairs: StrictInt = Field(_SITE.optimise_repairs, ge=0, le=10_000, description="station repairs tried")
    collisions: Literal["warn", "error", "off"] = Field(_SITE.collisions, description="the arm's collision check")
    bound_seconds: float = Field(_SITE.bound_seconds, ge=0.0, le=3600.0, description="[s] for the lower bound")
    stops: Literal["fewest", "fastest"] = Field(
        _SITE.stops, description="fewest: the fewest stops; fastest: more stops where they save robot time "
                                 "(rule stations-shortest-robot-time)")
    unreachable: Literal["error", "crew"] = Field(
        _SITE.unreachable, description="error: refuse a plan with bricks no stop can lay, naming them; crew: plan "
                                       "the rest and list them (and what rests on them) for the crew")


class PlanJobOptions(BaseModel):
    """Options of every job kind."""

    model_config = _STRICT

    plots: StrictBool = Field(True, description="draw the PNG artifacts")
    site: Union[StrictBool, SitePlanningOptions] = Field(
        True, description="pallets, stations, routes and the robot program in the plan output (an object: "
                          "with these site planning options)")


class SimulateJobOptions(PlanJobOptions):
    """A simulate job's options: :class:`PlanJobOptions` and the ``sim.execute.SimOptions`` fields."""

    drive: Optional[Literal["keb", "ls600"]] = Field(None, description="converter preset for every axis")
    seed: StrictInt = Field(0, ge=0, le=MAX_SEED)
    range_noise: Optional[float] = Field(None, ge=0.0, le=0.5, description="[m] laser range noise std")
    bearing_noise: Optional[float] = Field(None, ge=0.0, le=0.1, description="[rad] laser bearing noise std")
    floor_tilt: float = Field(0.003, ge=0.0, le=0.1, description="[rad] largest local floor tilt at a stop")
    slip: float = Field(0.01, ge=0.0, le=0.5, description="[-] mean wheel slip")
    max_bricks: Optional[StrictInt] = Field(None, ge=0, le=MAX_COUNT)
    bricks_per_station: Optional[StrictInt] = Field(None, ge=1, le=MAX_COUNT)
    faults: list[Union[FaultOptions, str]] = Field(default_factory=list, max_length=MAX_FAULTS)
    trace: StrictBool = False
    series: Optional[StrictBool] = Field(None, description="the control series (default: as plots)")
    series_decimate: StrictInt = Field(10, ge=1, le=MAX_COUNT)
    path_sample_ticks: StrictInt = Field(10, ge=1, le=MAX_COUNT)
    encoder_offsets: StrictBool = True
    home: StrictBool = True
    params: CycleOverrides = Field(default_factory=CycleOverrides)
    render_every: StrictInt = Field(0, ge=0, le=MAX_COUNT, description="a frame every N bricks (0: none)")
    render_size: Optional[Any] = Field(None, description="[height, width] px (checked by service.jobs.render)")


MODELS: dict[str, type[PlanJobOptions]] = {"plan": PlanJobOptions, "simulate": SimulateJobOptions}


def _error(exc: ValidationError, prefix: str) -> InvalidRequest:
    errs = exc.errors()
    err = errs[0]
    if err["loc"][:1] == ("site",):  # true/false or an object: name the object's field if there is one
        site_errs = [e for e in errs if e["loc"][:1] == ("site",)]
        err = max(site_errs, key=lambda e: len(e["loc"]))
        if len(err["loc"]) <= 2 and err["type"] != "extra_forbidden":
            return InvalidRequest(f"site should be true, false or an object of site planning options "
                                  f"(got {type(err.get('input')).__name__})", code="invalid_option",
                                  path=f"{prefix}.site")
    loc = [p for p in err["loc"] if not (isinstance(p, str) and (p.startswith(("function-", "literal[")) or
                                                             p in ("FaultOptions", "str", "SitePlanningOptions", "bool")))]
    path = prefix
    for p in loc:
        path += f"[{p}]" if isinstance(p, int) else f".{p}"
    if err["type"] == "extra_forbidden":
        return InvalidRequest(f"unknown option {path.removeprefix(prefix + '.')!r}", code="unknown_option", path=path)
    value = err.get("input")
    shown = repr(value)[:80] if not isinstance(value, (dict, list)) else type(value).__name__
    name = path.rsplit(".", 1)[-1]
    msg = err["msg"].replace("Input should", f"{name} should", 1) if err["msg"].startswith("Input") \
        else f"{name}: {err['msg']}"
    return InvalidRequest(f"{msg} (got {shown})", code="invalid_option", path=path)


def check_job_options(kind: str, options: Any, *, prefix: str = "options") -> PlanJobOptions:
    """The validated options of a ``kind`` job, or ``InvalidRequest`` naming the option."""
    if not isinstance(options, dict):
        raise InvalidRequest("options is a JSON object", code="invalid_option", path=prefix)
    model = MODELS.get(kind)
    if model is None:
        raise InvalidRequest(f"unknown job kind {kind!r}", code="invalid_kind", path="kind")
    try:
        opts = model.model_validate(options)
    except ValidationError as exc:
        raise _error(exc, prefix) from None
    if isinstance(opts.site, SitePlanningOptions):
        site_options(opts, prefix)  # the checks across fields (the budget's shares sum to 1)
    if isinstance(opts, SimulateJobOptions):
        _sim_parts(opts, prefix)  # the fault strings and the render size, at once
    return opts


def site_options(opts: PlanJobOptions, prefix: str = "options") -> SiteOptions | None:
    """The :class:`kbts.site_options.SiteOptions` of validated job options (None: the
    defaults), or ``InvalidRequest`` naming the option."""
    if not isinstance(opts.site, SitePlanningOptions):
        return None
    from kbts.site_types import SiteError

    try:
        return SiteOptions(**opts.site.model_dump())
    except SiteError as exc:
        path = (exc.path or "options.site").replace("options", prefix, 1)
        raise InvalidRequest(exc.message, code="invalid_option", path=path) from None


def _sim_parts(opts: SimulateJobOptions, prefix: str) -> tuple[tuple, dict]:
    from service.jobs.render import check_options

    sim_run = _sim_run() if opts.faults else None
    faults = []
    for i, f in enumerate(opts.faults):
        try:
            spec = (sim_run.FaultSpec.parse(f) if isinstance(f, str)
                    else sim_run.FaultSpec(**f.model_dump()))
            spec.validate()
        except (ValueError, TypeError) as exc:
            raise InvalidRequest(f"{exc}", code="invalid_option",
                                 path=f"{prefix}.faults[{i}]") from None
        except InvalidRequest:
            raise
        except Exception as exc:  # SimOptionsError: a WallbuilderError with the fault's field
            raise InvalidRequest(f"{getattr(exc, 'message', exc)}", code="invalid_option",
                                 path=f"{prefix}.faults[{i}]") from None
        faults.append(spec)
    params = opts.params.model_dump(exclude_unset=True)
    if params:
        from motion.pickplace import CycleParams

        if "mortar_station" in params:
            params["mortar_station"] = tuple(params["mortar_station"])
        try:
            CycleParams(**params).validate()
        except Exception as exc:  # ProfileError names the parameter
            sub = getattr(exc, "path", None)
            raise InvalidRequest(f"{getattr(exc, 'message', exc)}", code="invalid_option",
                                 path=f"{prefix}.params" + (f".{sub}" if sub else "")) from None
    render = {"render_every": opts.render_every}
    if opts.render_size is not None:
        render["render_size"] = opts.render_size
    return tuple(faults), check_options(render)


def _sim_run():
    """The simulation's options module (``sim.execute``: ``SimOptions``, ``FaultSpec``)."""
    from sim import execute

    return execute


def to_sim_options(options: dict, *, plots: bool, prefix: str = "options"):
    """A simulate job's JSON options (without or with ``plots``/``site``) as ``sim.execute.SimOptions``."""
    opts = check_job_options("simulate", options, prefix=prefix)
    assert isinstance(opts, SimulateJobOptions)
    faults, render = _sim_parts(opts, prefix)
    fields = opts.model_dump(exclude={"plots", "site", "faults", "params", "render_every", "render_size"})
    fields["series"] = plots if opts.series is None else opts.series
    params = opts.params.model_dump(exclude_unset=True)
    if "mortar_station" in params:
        params["mortar_station"] = tuple(params["mortar_station"])
    return _sim_run().SimOptions(**fields, faults=faults, params=params, **render)
