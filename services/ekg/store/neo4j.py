"""Neo4j adapter, through the official `neo4j` driver (docker compose, production).

Kept thin on purpose: the query files and the shared contract tests carry the logic.
A write batch and a scene replacement are each one explicit transaction, rolled back
whole on any error.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from neo4j import READ_ACCESS, WRITE_ACCESS, AsyncGraphDatabase, unit_of_work
from neo4j.exceptions import AuthError, Neo4jError, ServiceUnavailable, SessionExpired

from services.contracts.errors import SafeplanError, Unavailable
from services.ekg.store.base import GraphStore, Row, Statement
from services.ekg.store.catalog import QueryCatalog, schema_statements


class Neo4jStore(GraphStore):
    """The EKG in a Neo4j 5 database."""

    backend = "neo4j"

    def __init__(
        self,
        catalog: QueryCatalog,
        *,
        uri: str,
        user: str,
        password: str,
        database: str | None,
        timeout_s: float,
    ) -> None:
        super().__init__(catalog)
        self.uri = uri
        self._database = database
        self._timeout_s = timeout_s
        self._driver = AsyncGraphDatabase.driver(
            uri, auth=(user, password), connection_timeout=timeout_s
        )

    async def _in_transaction(
        self, statements: Sequence[Statement], *, read: bool
    ) -> list[list[Row]]:
        texts = [(self._query(st.query, st.params).text, dict(st.params)) for st in statements]

        @unit_of_work(timeout=self._timeout_s)
        async def work(tx: Any) -> list[list[Row]]:
            out: list[list[Row]] = []
            for text, params in texts:
                result = await tx.run(text, params)
                out.append([record.data() async for record in result])
            return out

        access = READ_ACCESS if read else WRITE_ACCESS
        try:
            async with self._driver.session(
                database=self._database, default_access_mode=access
            ) as session:
                if read:
                    return await session.execute_read(work)
                return await session.execute_write(work)
        except (ServiceUnavailable, SessionExpired, AuthError, OSError) as exc:
            raise Unavailable(f"Neo4j at {self.uri} did not answer: {exc}") from exc
        except Neo4jError as exc:
            names = ", ".join(st.query for st in statements)
            raise SafeplanError(f"query {names} failed in Neo4j: {exc.message}") from exc

    async def run(self, name: str, params: Mapping[str, Any] | None = None) -> list[Row]:
        statement = Statement(name, params or {})
        read = self.catalog.get(name).mode == "read"
        return (await self._in_transaction([statement], read=read))[0]

    async def write(self, statements: Sequence[Statement]) -> list[list[Row]]:
        if not statements:
            return []
        return await self._in_transaction(statements, read=False)

    async def replace(self, statements: Sequence[Statement]) -> None:
        await self._in_transaction([Statement("scene_clear"), *statements], read=False)

    async def ensure_schema(self) -> None:
        try:
            async with self._driver.session(database=self._database) as session:
                for statement in schema_statements(self.backend):
                    await session.run(statement)
        except (ServiceUnavailable, SessionExpired, AuthError, OSError) as exc:
            raise Unavailable(f"Neo4j at {self.uri} did not answer: {exc}") from exc

    async def ping(self) -> None:
        try:
            await self._driver.verify_connectivity()
        except (Neo4jError, ServiceUnavailable, OSError) as exc:
            raise Unavailable(f"Neo4j at {self.uri} did not answer: {exc}") from exc

    async def close(self) -> None:
        await self._driver.close()
