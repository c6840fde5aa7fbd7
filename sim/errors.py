"""Errors of the simulation layer (``sim/``), below :class:`motion.errors.WallbuilderError`."""
from __future__ import annotations

from motion.errors import WallbuilderError


class SimError(WallbuilderError):
    """Base of expected simulation failures (bad options, a model that cannot be built)."""

    code = "sim_error"


class ModelBuildError(SimError):
    """The MuJoCo model could not be generated from the robot description."""

    code = "sim_model_error"


class SimOptionsError(SimError):
    """An invalid simulation option (unknown drive preset, bad fault spec, ...)."""

    code = "sim_options_error"
