"""Root of Wallbuilder's exception hierarchy.

Every package defines its errors below :class:`WallbuilderError`. Each error carries a
machine-readable ``code`` (snake_case, stable: the API returns it), a human ``message`` and,
where the error is about a field of an input document, ``path``: the JSON path of that field
(``walls[2].openings[0].width``).
"""
from __future__ import annotations


class WallbuilderError(Exception):
    """Base of all expected (user- or data-caused) errors. Anything else is a bug."""

    code: str = "error"

    def __init__(self, message: str, *, code: str | None = None, path: str | None = None) -> None:
        super().__init__(message)
        self.message = message
        if code is not None:
            self.code = code
        self.path = path

    def to_dict(self) -> dict:
        """The error as the API's ``{"code", "message", "path"}`` body."""
        return {"code": self.code, "message": self.message, "path": self.path}

    def __str__(self) -> str:
        return f"{self.path}: {self.message}" if self.path else self.message


class MotionError(WallbuilderError):
    """Errors of the motion layer (kinematics, trajectories, routes, control)."""

    code = "motion_error"


class UnreachableError(MotionError):
    """A pose the arm cannot reach; ``reason`` is one of outside_reach, joint_limit, singular."""

    code = "unreachable"

    def __init__(self, message: str, *, reason: str = "outside_reach", path: str | None = None) -> None:
        super().__init__(message, path=path)
        self.reason = reason


class Cancelled(WallbuilderError):
    """The caller asked a long operation to stop (a cancelled job)."""

    code = "cancelled"


class RobotDescriptionError(MotionError):
    """The robot description (data/robots/*.yaml) is invalid; ``path`` names the field."""

    code = "robot_description_invalid"
