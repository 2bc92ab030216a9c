"""Base classes and field types shared by every wire model.

Wire models are contracts: strict (no silent coercion: `false` is not `0.0`, `"1"`
is not `1`), closed (unknown fields are refused) and documented; `api/` is generated
from them.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, StringConstraints

from services.contracts.errors import InvalidInput

NAME_PATTERN = r"^[A-Za-z0-9_][A-Za-z0-9_.:\-]*$"

Name = Annotated[
    str,
    StringConstraints(min_length=1, max_length=128, pattern=NAME_PATTERN),
    Field(description="a node's unique name (its id): letters, digits, `_ . : -`"),
]
"""The id of an EKG node: unique across the whole graph."""

SensorId = Annotated[
    str,
    StringConstraints(min_length=1, max_length=256, pattern=r"^[A-Za-z0-9_/][A-Za-z0-9_./:\-]*$"),
    Field(description="the sensor's name or topic, e.g. `/gripper/wrench`"),
]

Scalar = str | int | float | bool
PropertyValue = Scalar | list[str] | list[float] | list[int] | list[bool]

FREE_DEPTH = 16
"""Levels of nesting a free-form value (plan parameters, query parameters) may have."""


def _finite_tree(value: Any, path: str = "", depth: int = 0) -> None:
    if depth > FREE_DEPTH:
        raise ValueError(f"{path or 'the value'} is nested deeper than {FREE_DEPTH} levels")
    if isinstance(value, float):
        if not math.isfinite(value):
            raise ValueError(f"{path or 'the value'} is {value}: numbers must be finite")
    elif isinstance(value, str):
        if "\x00" in value:
            raise ValueError(f"{path or 'the value'}: text cannot contain NUL (\\x00)")
    elif isinstance(value, dict):
        for key, item in value.items():
            if not isinstance(key, str) or "\x00" in key:
                raise ValueError(f"{path or 'the value'}: a key cannot contain NUL (\\x00)")
            _finite_tree(item, f"{path}.{key}" if path else key, depth + 1)
    elif isinstance(value, list | tuple):
        for i, item in enumerate(value):
            _finite_tree(item, f"{path}[{i}]", depth + 1)


def _free_map(value: dict[str, Any]) -> dict[str, Any]:
    _finite_tree(value)
    return value


FreeMap = Annotated[dict[str, Any], AfterValidator(_free_map)]
"""A free-form JSON object (plan parameters, query parameters): any shape, but every
number finite, no NUL in any text, at most FREE_DEPTH levels deep."""

Text = Annotated[str, StringConstraints(pattern=r"^[^\x00]*$")]
"""Free text: anything but NUL (FalkorDB's query header is a C string)."""


def _not_blank(value: str) -> str:
    if not value.strip():
        raise ValueError("must say something: it is empty or only whitespace")
    return value


Said = Annotated[Text, AfterValidator(_not_blank)]
"""What a person says (an instruction, an answer): free text with a word in it."""


class WireModel(BaseModel):
    """A request or response body: strict, closed, documented, and finite: no float
    field takes NaN or an infinity (Python's JSON parser reads `NaN`, and NaN compares
    false with every limit)."""

    model_config = ConfigDict(strict=True, extra="forbid", frozen=False, allow_inf_nan=False)


class ResponseModel(BaseModel):
    """An answer body: closed, but built by the service itself, so not strict."""

    model_config = ConfigDict(extra="forbid")


class FieldError(ResponseModel):
    """One thing wrong with the input, located by its path."""

    loc: list[str | int] = Field(description="where: `['body', 'observations', 3, 'entity']`")
    path: str = Field(description="the same as a dotted path: `observations[3].entity`")
    msg: str = Field(description="what is wrong and why")
    type: str = Field(description="a machine-readable error kind")


class ErrorBody(ResponseModel):
    """Every error answer of every service has this shape."""

    error: str = Field(description="the error code: invalid_input, not_found, unavailable, ...")
    message: str = Field(description="what went wrong, in words")
    errors: list[FieldError] = Field(default_factory=list, description="one entry per bad field")
    detail: dict[str, Any] | None = Field(None, description="extra structured context")


def format_loc(loc: tuple[str | int, ...] | list[str | int]) -> str:
    """`('body', 'observations', 3, 'entity')` -> `observations[3].entity`."""
    parts: list[str] = []
    for i, item in enumerate(loc):
        if i == 0 and item in ("body", "query", "path", "header"):
            continue
        if isinstance(item, int):
            parts.append(f"[{item}]")
        else:
            parts.append(("." if parts else "") + str(item))
    return "".join(parts) or "<root>"


def field_errors(errors: list[Any], prefix: tuple[str | int, ...] = ()) -> list[dict[str, Any]]:
    """pydantic/FastAPI error dicts -> `FieldError` dicts, located under `prefix`."""
    out: list[dict[str, Any]] = []
    for error in errors:
        loc = [*prefix, *(error.get("loc") or ())]
        out.append(
            {
                "loc": [p if isinstance(p, int) else str(p) for p in loc],
                "path": format_loc(loc),
                "msg": str(error.get("msg", "invalid")),
                "type": str(error.get("type", "invalid")),
            }
        )
    return out


def invalid_field(message: str, *loc: str | int) -> InvalidInput:
    """An InvalidInput (422) naming one field of the request body: `invalid_field(msg, "bag")`."""
    where = ("body", *loc)
    return InvalidInput(
        message,
        errors=[
            {"loc": list(where), "path": format_loc(where), "msg": message, "type": "value_error"}
        ],
    )


class ChildState(ResponseModel):
    """One process the stack supervises, as its supervisor last saw it."""

    state: Literal["running", "restarting", "failed", "stopped"]
    pid: int | None = None
    restarts: int = Field(0, description="times the stack restarted it after it died")
    last_exit_code: int | None = Field(None, description="how it last died (-9: SIGKILL)")
    last_exit_at: float | None = Field(None, description="when it last died, epoch seconds")
    started_at: float | None = Field(None, description="when the running process started")


class Supervision(ResponseModel):
    """What `python -m services.stack up` supervises: the database and every service,
    restarted with backoff when one dies (absent when the service runs on its own)."""

    children: dict[str, ChildState]
    updated_at: float


class Readiness(ResponseModel):
    """`GET /readyz`: whether the service can do its work now (200) or not yet (503).
    Each check is "ok" or says what is missing."""

    status: Literal["ready", "not_ready"]
    checks: dict[str, str] = Field(examples=[{"store": "ok", "scene": "ok"}])
