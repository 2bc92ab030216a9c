"""The one exception tree of safeplan.

Every service maps these to HTTP statuses in exactly one place
(`services.http.errors`), and every client maps statuses back to them, so a caller
never needs to know whether it talked to a function or to a service.
"""

from __future__ import annotations

from typing import Any


class SafeplanError(Exception):
    """Root of every error safeplan raises on purpose."""

    code = "error"
    status = 500

    def __init__(
        self,
        message: str,
        *,
        errors: list[dict[str, Any]] | None = None,
        detail: dict[str, Any] | None = None,
    ) -> None:
        super().__init__(message)
        self.message = message
        self.errors = errors or []
        self.detail = detail  # structured context for the error body (a report, ...)


class InvalidInput(SafeplanError):
    """The request is malformed or names something that breaks a rule; nothing was changed."""

    code = "invalid_input"
    status = 422


class NotFound(SafeplanError):
    """A named entity, scene, query, path or session does not exist."""

    code = "not_found"
    status = 404


class Conflict(SafeplanError):
    """The request is well formed but the current state forbids it."""

    code = "conflict"
    status = 409


class Unauthorized(SafeplanError):
    """A bearer token is required and was missing or wrong."""

    code = "unauthorized"
    status = 401


class Unavailable(SafeplanError):
    """A dependency (graph store, Redis, another service) did not answer: fail closed."""

    code = "unavailable"
    status = 503


class Unsafe(SafeplanError):
    """An action or plan would break a safety constraint."""

    code = "unsafe"
    status = 409


ERRORS_BY_CODE: dict[str, type[SafeplanError]] = {
    cls.code: cls
    for cls in (SafeplanError, InvalidInput, NotFound, Conflict, Unauthorized, Unavailable, Unsafe)
}
