"""FalkorDB adapter: the embedded default, spoken to with its native commands.

Queries run as `GRAPH.QUERY`/`GRAPH.RO_QUERY ... --compact` over redis-py; parameters
travel in the `CYPHER k=v` header that the falkordb client encodes. Named queries
return plain values only (scalars, lists, maps), so the compact reply is decoded here
without the client's schema round trips.

Atomicity: a write batch runs inside `MULTI`/`EXEC`, so no reader sees half of it and
the append-only file records it as one transaction; a query that fails *at run time*
inside the batch does not undo the ones before it (Redis has no rollback), which is
why write queries are fixed, tested files. A scene replacement is built in a staging
graph and swapped in with one `RENAME`: readers see the old graph or the new one.
"""

from __future__ import annotations

import math
import uuid
from collections.abc import Mapping, Sequence
from typing import Any

import redis.asyncio as aioredis
import structlog
from redis.exceptions import ConnectionError as RedisConnectionError
from redis.exceptions import RedisError, ResponseError
from redis.exceptions import TimeoutError as RedisTimeoutError

from services.contracts.errors import InvalidInput, SafeplanError, Unavailable
from services.ekg.store.base import GraphStore, Row, Statement
from services.ekg.store.catalog import NamedQuery, QueryCatalog, schema_statements

log = structlog.get_logger(__name__)

_NULL, _STRING, _INTEGER, _BOOLEAN, _DOUBLE, _ARRAY = 1, 2, 3, 4, 5, 6
_MAP, _POINT = 10, 11
_AS_IS = frozenset((_STRING, _INTEGER))


def cypher_literal(value: Any) -> str:
    """A parameter value as FalkorDB's `CYPHER` header spells it.

    The same text as the falkordb client's `stringify_param_value` (a property test
    holds them equal), dispatched on the exact type: a 1,000-row batch is encoded
    about three times faster, which is most of the cost of large writes.
    """
    kind = type(value)
    if kind is str:
        if "\x00" in value:
            # FalkorDB's CYPHER header is a C string: a NUL would cut the query short
            raise InvalidInput("text cannot contain NUL characters (\\x00)")
        text: str = value
        return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if kind is float:
        if not math.isfinite(value):
            raise InvalidInput(f"{value!r} cannot be a query parameter: numbers must be finite")
        return repr(value)
    if kind is bool:
        return "true" if value else "false"
    if kind is int:
        return str(value)
    if value is None:
        return "null"
    if kind is list or kind is tuple:
        return "[" + ",".join([cypher_literal(item) for item in value]) + "]"
    if kind is dict:
        parts = []
        for key, item in value.items():
            if not key or "`" in key or "\x00" in key:
                raise InvalidInput(f"map key {key!r} cannot be a Cypher identifier")
            parts.append(f"`{key}`:{cypher_literal(item)}")
        return "{" + ",".join(parts) + "}"
    raise InvalidInput(f"a {kind.__name__} cannot be a query parameter")


def params_header(params: Mapping[str, Any]) -> str:
    """`CYPHER a=1 b="x" ` for FalkorDB; names were checked against the query file."""
    if not params:
        return ""
    return "CYPHER " + " ".join(f"{k}={cypher_literal(v)}" for k, v in params.items()) + " "


def _decode(cell: list[Any]) -> Any:
    """One compact-format value `[type, value]`; the most frequent types first (hot path)."""
    kind, value = cell
    if kind in _AS_IS:  # redis already decoded strings and integers
        return value
    if kind == _DOUBLE:
        return float(value)
    if kind == _MAP:
        return _decode_map(value)
    if kind == _ARRAY:
        return [_decode(item) for item in value]
    if kind == _NULL:
        return None
    if kind == _BOOLEAN:
        return value == "true" or value is True
    if kind == _POINT:
        return {"latitude": float(value[0]), "longitude": float(value[1])}
    raise SafeplanError(
        f"a named query returned a graph entity (FalkorDB type {kind}); "
        "queries must return plain values"
    )


def _decode_map(flat: list[Any]) -> dict[str, Any]:
    # Property maps are most of a reply and their values mostly scalars: decoding the
    # scalars inline, without a call each, makes whole replies about a third faster.
    out: dict[str, Any] = {}
    pairs = iter(flat)
    for key, (kind, value) in zip(pairs, pairs, strict=True):
        if kind in _AS_IS:
            out[key] = value
        elif kind == _DOUBLE:
            out[key] = float(value)
        else:
            out[key] = _decode([kind, value])
    return out


def decode_reply(reply: Any, query: str) -> list[Row]:
    """Rows of a compact `GRAPH.QUERY` reply; raise on an error inside it."""
    if isinstance(reply, ResponseError):
        raise _query_error(reply, query)
    if not isinstance(reply, list):
        raise SafeplanError(f"unexpected reply to query {query!r}: {reply!r}")
    for part in reply:
        if isinstance(part, ResponseError):
            raise _query_error(part, query)
    if len(reply) < 3:
        return []
    names = [column[1] for column in reply[0]]
    return [
        {name: _decode(cell) for name, cell in zip(names, row, strict=True)} for row in reply[1]
    ]


def _query_error(exc: Exception, query: str) -> SafeplanError:
    text = str(exc)
    if "timed out" in text.lower():
        return Unavailable(f"query {query!r} timed out in FalkorDB: {text}")
    return SafeplanError(f"query {query!r} failed in FalkorDB: {text}")


class FalkorDBStore(GraphStore):
    """The EKG in one FalkorDB graph key."""

    backend = "falkordb"

    def __init__(
        self,
        catalog: QueryCatalog,
        *,
        url: str,
        graph: str,
        timeout_s: float,
        max_connections: int = 64,
    ) -> None:
        super().__init__(catalog)
        self.url = url
        self.graph = graph
        self._timeout_ms = max(1, int(timeout_s * 1000))
        # a burst waits for a free connection rather than fail with "Too many
        # connections" (FalkorDB runs reads on as many threads as cores); at most 2 s, so
        # a wait and the query together stay within what the EKG's callers wait for
        pool = aioredis.BlockingConnectionPool.from_url(
            url,
            max_connections=max_connections,
            timeout=min(timeout_s, 2.0),
            decode_responses=True,
            socket_timeout=timeout_s + 1.0,
            socket_connect_timeout=min(timeout_s, 2.0),
            health_check_interval=30,
        )
        self._redis: aioredis.Redis = aioredis.Redis.from_pool(pool)  # closes it with itself

    def _command(self, query: NamedQuery, params: Mapping[str, Any], graph: str) -> list[Any]:
        text = params_header(params) + query.text
        if query.mode == "read":
            return ["GRAPH.RO_QUERY", graph, text, "--compact", "TIMEOUT", self._timeout_ms]
        return ["GRAPH.QUERY", graph, text, "--compact"]

    async def _execute(self, *command: Any) -> Any:
        try:
            return await self._redis.execute_command(*command)  # type: ignore[no-untyped-call]
        except (RedisConnectionError, RedisTimeoutError, OSError) as exc:
            raise Unavailable(f"FalkorDB at {self.url} did not answer: {exc}") from exc

    async def run(self, name: str, params: Mapping[str, Any] | None = None) -> list[Row]:
        params = params or {}
        query = self._query(name, params)
        try:
            reply = await self._execute(*self._command(query, params, self.graph))
        except ResponseError as exc:
            if "empty key" in str(exc).lower():
                return []  # the graph does not exist yet: nothing to read
            raise _query_error(exc, name) from exc
        return decode_reply(reply, name)

    async def write(self, statements: Sequence[Statement]) -> list[list[Row]]:
        return await self._transaction(statements, self.graph)

    async def _transaction(self, statements: Sequence[Statement], graph: str) -> list[list[Row]]:
        if not statements:
            return []
        commands = [
            (st.query, self._command(self._query(st.query, st.params), st.params, graph))
            for st in statements
        ]
        try:
            async with self._redis.pipeline(transaction=True) as pipe:
                for _name, command in commands:
                    pipe.execute_command(*command)
                replies = await pipe.execute(raise_on_error=False)
        except (RedisConnectionError, RedisTimeoutError, OSError) as exc:
            raise Unavailable(f"FalkorDB at {self.url} did not answer: {exc}") from exc
        return [
            decode_reply(reply, name) for (name, _), reply in zip(commands, replies, strict=True)
        ]

    async def replace(self, statements: Sequence[Statement]) -> None:
        staging = f"{self.graph}:staging:{uuid.uuid4().hex}"
        try:
            await self._apply_schema(staging)
            for st in statements:
                query = self._query(st.query, st.params)
                try:
                    reply = await self._execute(*self._command(query, st.params, staging))
                except ResponseError as exc:
                    raise _query_error(exc, st.query) from exc
                decode_reply(reply, st.query)
            async with self._redis.pipeline(transaction=True) as pipe:
                pipe.rename(staging, self.graph)
                await pipe.execute()
        except BaseException:
            try:
                await self._redis.delete(staging)
            except RedisError:
                log.warning("staging_graph_left", key=staging)
            raise
        await self.compact()

    async def compact(self) -> None:
        """Rewrite the append-only file so a restart loads a snapshot, not every query."""
        try:
            await self._redis.bgrewriteaof()
        except ResponseError as exc:  # already running, or AOF disabled: nothing to do
            log.info("aof_rewrite_skipped", reason=str(exc))

    async def _apply_schema(self, graph: str) -> None:
        for statement in schema_statements(self.backend):
            try:
                await self._execute("GRAPH.QUERY", graph, statement)
            except ResponseError as exc:
                if "already indexed" not in str(exc):
                    raise SafeplanError(f"schema statement failed: {statement}: {exc}") from exc

    async def ensure_schema(self) -> None:
        await self._apply_schema(self.graph)

    async def ping(self) -> None:
        try:
            await self._redis.ping()
        except (RedisError, OSError) as exc:
            raise Unavailable(f"FalkorDB at {self.url} did not answer: {exc}") from exc

    async def close(self) -> None:
        await self._redis.aclose()
