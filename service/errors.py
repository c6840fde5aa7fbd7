"""The service layer's errors (below :class:`motion.errors.WallbuilderError`).

These are domain errors raised by ``crud`` and the job machinery; they carry no HTTP. The API
edge (``service.app``) maps each class to a status code with :data:`HTTP_STATUS`.
"""
from __future__ import annotations

from motion.errors import WallbuilderError


class ServiceError(WallbuilderError):
    code = "service_error"


class NotFound(ServiceError):
    """An unknown id, or one that belongs to another tenant (never told apart)."""

    code = "not_found"


class Conflict(ServiceError):
    """The resource is in a state that forbids the request (a running job, no result yet)."""

    code = "conflict"


class InvalidRequest(ServiceError):
    """A well-formed request whose content is wrong (reused idempotency key, bad options)."""

    code = "invalid_request"


class Unauthorized(ServiceError):
    code = "unauthorized"


class Forbidden(ServiceError):
    code = "forbidden"


class PayloadTooLarge(ServiceError):
    code = "payload_too_large"


class UnsupportedMediaType(ServiceError):
    code = "unsupported_media_type"


class RateLimited(ServiceError):
    code = "rate_limited"

    def __init__(self, message: str, *, retry_after: float = 1.0, code: str | None = None) -> None:
        super().__init__(message, code=code)
        self.retry_after = retry_after


class NotAvailable(ServiceError):
    """A pipeline stage whose package is not installed / not built yet."""

    code = "not_available"


class SandboxError(ServiceError):
    """A CAD file could not be parsed within the sandbox's time or memory limits."""

    code = "parse_failed"


HTTP_STATUS: list[tuple[type[BaseException], int]] = [
    (NotFound, 404),
    (Conflict, 409),
    (Unauthorized, 401),
    (Forbidden, 403),
    (PayloadTooLarge, 413),
    (UnsupportedMediaType, 415),
    (RateLimited, 429),
    (SandboxError, 422),
    (NotAvailable, 503),
    (InvalidRequest, 422),
    (WallbuilderError, 422),  # plan / catalogue errors: the input is wrong
]


def http_status(exc: BaseException) -> int:
    """The HTTP status for a domain error (422 for any other WallbuilderError)."""
    for cls, status in HTTP_STATUS:
        if isinstance(exc, cls):
            return status
    return 500
