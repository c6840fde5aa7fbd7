"""Site files (schema ``wallbuilder/site@1``): which wall plans, which robot, which run options.

A site file is JSON or YAML::

    {"schema": "wallbuilder/site@1", "name": "garden",
     "plans": ["../walls/garden-wall.json"],
     "robot": "../robots/construction-robot.yaml",
     "options": {"drive": "keb", "profile": "scurve", "speed_scale": 1.0,
                 "range_noise_mm": 1.0, "seed": 1, "render_every": 1}}

Relative paths are relative to the site file. ``--sweep KEY=V1,V2`` on the CLI multiplies a
site into one *point* per combination of option values.
"""
from __future__ import annotations

import itertools
import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from motion.errors import WallbuilderError
from service.jobs.options import MAX_COUNT, MAX_SEED

SITE_SCHEMA = "wallbuilder/site@1"


class SiteError(WallbuilderError):
    """A site file or a sweep that cannot be used; ``path`` names the field."""

    code = "invalid_site"


class RunOptions(BaseModel):
    """Options of one site run. Noise levels in the units their names say."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    drive: Literal["keb", "ls600"] = "keb"
    profile: Literal["scurve", "trapezoid"] = "scurve"
    speed_scale: float = Field(1.0, gt=0.0, le=1.0, description="joint transfers at this fraction of the joint limits")
    range_noise_mm: float = Field(1.0, ge=0.0, le=100.0)
    bearing_noise_deg: float = Field(0.05, ge=0.0, le=10.0)
    seed: int = Field(0, ge=0, le=MAX_SEED)
    simulate: bool = True
    max_bricks: int | None = Field(None, ge=1, le=MAX_COUNT, description="simulate only the first N bricks of the build order")
    render_every: int = Field(1, ge=0, le=MAX_COUNT, description="renders in the report: a frame every N bricks, at most 12 "
                              "spread over the build, with an OpenGL backend (0: none)")
    site: dict[str, Any] | None = Field(None, description="the site planner's options, as a job's options.site "
                                           "(service.jobs.options.SitePlanningOptions: reflectors, work calendar, ...)")

    @field_validator("site")
    @classmethod
    def _site_options(cls, v):
        """Checked by the API's model (a site file asks only what a job may run)."""
        if v is not None:
            from service.jobs.options import check_job_options

            try:
                check_job_options("plan", {"site": v})
            except WallbuilderError as exc:
                raise ValueError(f"{exc.path}: {exc.message}") from None
        return v


class SiteFile(BaseModel):
    """The document of a site file."""

    model_config = ConfigDict(extra="forbid", populate_by_name=True)

    schema_: Literal["wallbuilder/site@1"] = Field(alias="schema")
    name: str = Field(min_length=1, max_length=120)
    description: str = ""
    plans: list[str] = Field(min_length=1)
    robot: str | None = None
    options: RunOptions = RunOptions()

    @field_validator("name")
    @classmethod
    def _slug_safe(cls, v: str) -> str:
        if not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9 _.-]*", v):
            raise ValueError("use letters, digits, spaces, '_', '.', '-' only")
        return v


@dataclass(frozen=True)
class SitePoint:
    """One run: a site with one combination of options. ``key`` names its output folder."""

    site_path: Path
    name: str
    plans: tuple[Path, ...]
    robot: Path | None
    options: RunOptions
    sweep: tuple[tuple[str, Any], ...] = field(default=())

    @property
    def key(self) -> str:
        slug = re.sub(r"[^A-Za-z0-9_.-]+", "-", self.name).strip("-").lower()
        if not self.sweep:
            return slug
        parts = [f"{k}={v}" for k, v in self.sweep]
        return slug + "__" + "__".join(re.sub(r"[^A-Za-z0-9_.=-]+", "-", p) for p in parts)


def _loc_to_path(loc: tuple) -> str:
    out = ""
    for part in loc:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out


def load_site(path: Path) -> tuple[SiteFile, list[Path], Path | None]:
    """Read and validate a site file; returns the document and its resolved plan and robot paths."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise SiteError(f"cannot read site file {path}: {exc.strerror}", code="site_not_found") from None
    try:
        raw = yaml.safe_load(text) if path.suffix.lower() in {".yaml", ".yml"} else json.loads(text)
    except (json.JSONDecodeError, yaml.YAMLError) as exc:
        raise SiteError(f"{path.name} is not valid {'YAML' if path.suffix in {'.yaml', '.yml'} else 'JSON'}: {exc}",
                        code="site_not_parsable") from None
    if not isinstance(raw, dict):
        raise SiteError(f"{path.name}: a site file is an object", code="invalid_site")
    try:
        doc = SiteFile.model_validate(raw)
    except ValidationError as exc:
        err = exc.errors()[0]
        raise SiteError(f"{path.name}: {err['msg']}", path=_loc_to_path(tuple(err["loc"]))) from None
    base = path.parent
    plans = []
    for i, p in enumerate(doc.plans):
        resolved = (base / p).resolve()
        if not resolved.is_file():
            raise SiteError(f"{path.name}: plan file {p} not found", code="plan_not_found", path=f"plans[{i}]")
        plans.append(resolved)
    robot = None
    if doc.robot:
        robot = (base / doc.robot).resolve()
        if not robot.is_file():
            raise SiteError(f"{path.name}: robot file {doc.robot} not found", code="robot_not_found", path="robot")
    return doc, plans, robot


def parse_sweep(specs: list[str]) -> list[tuple[str, list[Any]]]:
    """``["speed_scale=0.5,1.0", "drive=keb,ls600"]`` -> ``[("speed_scale", [0.5, 1.0]), ...]``.

    Values are checked against :class:`RunOptions` so a typo fails before anything runs.
    """
    axes: list[tuple[str, list[Any]]] = []
    for spec in specs:
        key, sep, values = spec.partition("=")
        key = key.strip()
        if not sep or not key or not values.strip():
            raise SiteError(f"--sweep {spec!r}: expected KEY=V1,V2,...", code="invalid_sweep", path="--sweep")
        if key not in RunOptions.model_fields:
            known = ", ".join(sorted(RunOptions.model_fields))
            raise SiteError(f"--sweep: unknown option {key!r} (known: {known})", code="invalid_sweep", path="--sweep")
        parsed = []
        for v in values.split(","):
            v = v.strip()
            try:
                value = RunOptions.model_validate({key: yaml.safe_load(v)}).__getattribute__(key)
            except ValidationError as exc:
                raise SiteError(f"--sweep {key}={v}: {exc.errors()[0]['msg']}", code="invalid_sweep",
                                path="--sweep") from None
            parsed.append(value)
        axes.append((key, parsed))
    return axes


def expand(site_paths: list[Path], sweep: list[tuple[str, list[Any]]]) -> list[SitePoint]:
    """Every site times every combination of the sweep's values, in a stable order."""
    points = []
    combos = list(itertools.product(*[vals for _, vals in sweep])) if sweep else [()]
    for sp in site_paths:
        doc, plans, robot = load_site(sp)
        for combo in combos:
            pairs = tuple(zip([k for k, _ in sweep], combo))
            options = doc.options.model_copy(update=dict(pairs))
            points.append(SitePoint(Path(sp).resolve(), doc.name, tuple(plans), robot, options, pairs))
    keys = [p.key for p in points]
    dupes = {k for k in keys if keys.count(k) > 1}
    if dupes:
        raise SiteError(f"two sites share the name {sorted(dupes)[0]!r}; names must be unique in a batch",
                        code="duplicate_site")
    return points
