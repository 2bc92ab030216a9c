"""The graph-store port: run named Cypher queries, write batches atomically.

Two adapters implement it with the same query files: `FalkorDBStore` (the embedded
default) and `Neo4jStore` (docker compose and production). Callers never know which
one they hold; the shared contract tests in `tests/integration/test_store_contract.py`
run against both.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from services.aio import gather_or_cancel
from services.ekg.store.catalog import NamedQuery, QueryCatalog

Row = dict[str, Any]


@dataclass(frozen=True)
class Statement:
    """One named query with its parameters, as part of a write batch."""

    query: str
    params: Mapping[str, Any] = field(default_factory=dict)


class GraphStore(ABC):
    """A Cypher graph database reached through named queries only."""

    backend: str = ""

    def __init__(self, catalog: QueryCatalog) -> None:
        self.catalog = catalog

    def _query(self, name: str, params: Mapping[str, Any]) -> NamedQuery:
        query = self.catalog.get(name)
        declared = {p.name for p in query.params}
        if declared != params.keys():
            # internal callers pass exactly the declared parameters; a mismatch is a bug
            query.check_params(params)
        return query

    @abstractmethod
    async def run(self, name: str, params: Mapping[str, Any] | None = None) -> list[Row]:
        """Run one named query (read or write, by its `@mode`) and return its rows."""

    async def run_many(self, calls: Sequence[tuple[str, Mapping[str, Any]]]) -> list[list[Row]]:
        """Named read queries at once, their rows in order. When one fails the others
        are cancelled (the pool gets their connections back) and its error is raised."""
        return await gather_or_cancel(self.run(name, params) for name, params in calls)

    @abstractmethod
    async def write(self, statements: Sequence[Statement]) -> list[list[Row]]:
        """Run write statements as one unit: all of them or, on error, none (see adapter)."""

    @abstractmethod
    async def replace(self, statements: Sequence[Statement]) -> None:
        """Replace the whole graph by what `statements` create, atomically.

        Readers see the old graph until the new one is complete; on any error the old
        graph stays as it was.
        """

    @abstractmethod
    async def ensure_schema(self) -> None:
        """Create the indexes and constraints of `graph_schema/schema*.cypher`."""

    @abstractmethod
    async def ping(self) -> None:
        """Return when the database answers; raise `Unavailable` otherwise."""

    @abstractmethod
    async def close(self) -> None:
        """Release connections."""
