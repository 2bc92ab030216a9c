"""The one exception tree of safeplan, and the one table of error codes.

Each class says its code (the `error` of every error body), its HTTP status and what
it means. The server turns a raised error into its status and body
(`services.http.errors`), documents each status with the description here, and every
client turns the body's code back into the same class (`error_class`): a caller never
needs to know whether it talked to a function or to a service.
"""

from __future__ import annotations

from typing import Any


class SafeplanError(Exception):
    """Root of every error safeplan raises on purpose."""

    code = "error"
    status = 500
    description = "An error inside the service"

    def __init__(
        self,
        message: str,
        *,
        errors: list[dict[str, Any]] | None = None,
        detail: dict[str, Any] | None = None,
        retry_after_s: float | None = None,
    ) -> None:
        super().__init__(message)
        self.message = message
        self.errors = errors or []
        self.detail = detail  # structured context for the error body (a report, ...)
        self.retry_after_s = retry_after_s  # when to try again (sent as Retry-After)


class InvalidInput(SafeplanError):
    """The request is malformed or names something that breaks a rule; nothing was changed."""

    code = "invalid_input"
    status = 422
    description = "The input is invalid: each error names its field and the reason; nothing changed"


class NotFound(SafeplanError):
    """A named entity, scene, query, path or session does not exist."""

    code = "not_found"
    status = 404
    description = "A named entity, scene, query or path does not exist"


class Conflict(SafeplanError):
    """The request is well formed but the current state forbids it."""

    code = "conflict"
    status = 409
    description = "The request conflicts with the current state"


class Unsafe(SafeplanError):
    """An action or plan would break a safety constraint."""

    code = "unsafe"
    status = 409
    description = "The action or plan would break a safety constraint"


class Unauthorized(SafeplanError):
    """A bearer token is required and was missing or wrong."""

    code = "unauthorized"
    status = 401
    description = "A bearer token is required (SAFEPLAN_TOKEN is set) and was missing or wrong"


class MethodNotAllowed(SafeplanError):
    """The path exists, but not with this method (the `Allow` header lists those it has)."""

    code = "method_not_allowed"
    status = 405
    description = "The path does not take this method"


class TooLarge(SafeplanError):
    """The request body is larger than the service takes; it was not parsed."""

    code = "too_large"
    status = 413
    description = "The request body is larger than the service takes (nothing was parsed)"


class UnsupportedMediaType(SafeplanError):
    """The body is not in a format the route reads."""

    code = "unsupported_media_type"
    status = 415
    description = "The body's media type is not one the route reads"


class Overloaded(SafeplanError):
    """The service is at capacity: try again after `Retry-After` seconds (nothing done)."""

    code = "overloaded"
    status = 429
    description = "The service is at capacity: try again after Retry-After seconds"


class InternalError(SafeplanError):
    """Something the service did not expect went wrong (a bug: its log has the trace)."""

    code = "internal_error"
    status = 500
    description = "An unexpected error inside the service"


class Unavailable(SafeplanError):
    """A dependency (graph store, Redis, another service) did not answer: fail closed."""

    code = "unavailable"
    status = 503
    description = "A dependency (graph store, Redis, another service) did not answer: fail closed"


ERRORS: tuple[type[SafeplanError], ...] = (
    InvalidInput,
    NotFound,
    Conflict,
    Unsafe,
    Unauthorized,
    MethodNotAllowed,
    TooLarge,
    UnsupportedMediaType,
    Overloaded,
    InternalError,
    Unavailable,
    SafeplanError,
)
"""Every error with its own code, the first of a status being the one that status means."""

BY_CODE: dict[str, type[SafeplanError]] = {cls.code: cls for cls in ERRORS}
BY_STATUS: dict[int, type[SafeplanError]] = {}
for _cls in ERRORS:
    BY_STATUS.setdefault(_cls.status, _cls)


def error_class(code: object, status: int) -> type[SafeplanError]:
    """The class of an error answer: by its body's code, else by its status."""
    if isinstance(code, str) and code in BY_CODE:
        return BY_CODE[code]
    return BY_STATUS.get(status, SafeplanError)
