"""The request edge: what any request body and query string may hold, before parsing.

Every service runs `RequestGuard` outside its routes, so these hold for every route
whatever its model says:

- a body is at most `limit` bytes (a path may have its own, larger limit, as scene
  documents do): more is refused with 413 before anything is parsed;
- a JSON body is strict JSON: no `NaN` or `Infinity` (Python's parser takes them, and a
  grip force of NaN newtons compares false with every limit), no number too large for
  a double, no NUL character in any string or key (FalkorDB's query header is a C
  string), at most `MAX_DEPTH` levels of nesting;
- a query string has no NUL character.

A refusal is the usual `ErrorBody` (422 names the path of the bad value) and the
connection stays usable.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any
from urllib.parse import parse_qsl

import orjson
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from services.contracts.wire import format_loc
from services.http.errors import error_body

MAX_DEPTH = 32
"""Levels of nesting a JSON body may have (the deepest wire model needs 8)."""

_NUL_ESCAPE = b"\\u0000"


def _json_media(scope: Scope) -> bool:
    for name, value in scope.get("headers", ()):
        if name == b"content-type":
            media: bytes = value.split(b";", 1)[0].strip().lower()
            return media == b"application/json" or media.endswith(b"+json")
    return False


def _too_deep(value: Any) -> list[str | int] | None:
    """Where `value` nests deeper than MAX_DEPTH, or None (containers only are visited)."""
    stack: list[tuple[Any, list[str | int]]] = [(value, [])]
    while stack:
        node, loc = stack.pop()
        if len(loc) > MAX_DEPTH:
            return loc
        items = node.items() if type(node) is dict else enumerate(node)
        for key, item in items:
            if type(item) is dict or type(item) is list:
                stack.append((item, [*loc, key]))
    return None


def _nul_at(value: Any, loc: list[str | int]) -> list[str | int] | None:
    """Where a string or key holds NUL, or None."""
    if type(value) is str:
        return loc if "\x00" in value else None
    if type(value) is dict:
        for key, item in value.items():
            if "\x00" in key:
                return [*loc, key.replace("\x00", "\\u0000")]
            if (found := _nul_at(item, [*loc, key])) is not None:
                return found
    elif type(value) is list:
        for i, item in enumerate(value):
            if (found := _nul_at(item, [*loc, i])) is not None:
                return found
    return None


def check_json(body: bytes) -> tuple[list[str | int], str, str] | None:
    """Why `body` is not acceptable JSON (location, message, type), or None."""
    try:
        parsed = orjson.loads(body)
    except orjson.JSONDecodeError as exc:
        hint = (
            " (numbers must be finite and fit a 64-bit float)"
            if "infinity" in str(exc) or b"NaN" in body or b"Infinity" in body
            else ""
        )
        return [], f"invalid JSON: {exc}{hint}", "json_invalid"
    if body.count(b"{") + body.count(b"[") > MAX_DEPTH and (deep := _too_deep(parsed)) is not None:
        return deep, f"nested deeper than {MAX_DEPTH} levels", "too_deep"
    # orjson refuses raw control characters in strings: a NUL can only come escaped
    if _NUL_ESCAPE in body and (where := _nul_at(parsed, [])) is not None:
        return where, "text cannot contain NUL (\\u0000)", "nul_character"
    return None


def check_query_string(raw: bytes) -> tuple[list[str | int], str, str] | None:
    if b"%00" not in raw.lower() and b"\x00" not in raw:
        return None
    for key, value in parse_qsl(raw.decode("latin-1"), keep_blank_values=True):
        if "\x00" in key or "\x00" in value:
            return [key], "a query parameter cannot contain NUL (%00)", "nul_character"
    return [], "the query string cannot contain NUL (%00)", "nul_character"


class RequestGuard:
    """Pure ASGI middleware: body size, strict JSON, no NUL in the query string."""

    def __init__(
        self, app: ASGIApp, *, limit_bytes: int, path_limits: Mapping[str, int] | None = None
    ) -> None:
        self.app = app
        self.limit_bytes = limit_bytes
        self.path_limits = dict(path_limits or {})

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        if problem := check_query_string(scope.get("query_string", b"")):
            await self._refuse(send, 422, problem, "query")
            return
        limit = self.path_limits.get(scope["path"], self.limit_bytes)
        declared = _content_length(scope)
        if declared is not None and declared > limit:
            await self._too_large(send, limit)
            return
        chunks: list[bytes] = []
        size = 0
        more = True
        while more:
            message = await receive()
            if message["type"] == "http.disconnect":
                return
            chunk = message.get("body", b"")
            size += len(chunk)
            if size > limit:
                await self._too_large(send, limit)
                return
            chunks.append(chunk)
            more = message.get("more_body", False)
        body = b"".join(chunks)
        if body and _json_media(scope) and (problem := check_json(body)):
            await self._refuse(send, 422, problem, "body")
            return
        replayed = False

        async def replay() -> Message:
            nonlocal replayed
            if not replayed:
                replayed = True
                return {"type": "http.request", "body": body, "more_body": False}
            return await receive()  # what follows the body: a disconnect

        await self.app(scope, replay, send)

    async def _too_large(self, send: Send, limit: int) -> None:
        setting = (
            "SAFEPLAN_MAX_BODY_BYTES"
            if limit == self.limit_bytes
            else "SAFEPLAN_MAX_BULK_BODY_BYTES"
        )
        message = f"the request body is larger than {limit} bytes ({setting})"
        await _send_json(send, 413, error_body(413, message), close=True)

    async def _refuse(
        self, send: Send, status: int, problem: tuple[list[str | int], str, str], where: str
    ) -> None:
        loc, msg, kind = problem
        full: list[str | int] = [where, *loc]
        error = {"loc": full, "path": format_loc(full), "msg": msg, "type": kind}
        text = f"1 error(s) in the request: {error['path']}: {msg}"
        await _send_json(send, status, error_body(status, text, [error]))


def _content_length(scope: Scope) -> int | None:
    for name, value in scope.get("headers", ()):
        if name == b"content-length":
            try:
                return int(value)
            except ValueError:
                return None
    return None


async def _send_json(send: Send, status: int, body: dict[str, Any], close: bool = False) -> None:
    payload = orjson.dumps(body)
    headers = [
        (b"content-type", b"application/json"),
        (b"content-length", str(len(payload)).encode()),
    ]
    if close:  # the rest of the body was not read: the connection cannot be reused
        headers.append((b"connection", b"close"))
    await send({"type": "http.response.start", "status": status, "headers": headers})
    await send({"type": "http.response.body", "body": payload})
