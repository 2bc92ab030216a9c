"""Graph stores: the port and its FalkorDB and Neo4j adapters."""

from __future__ import annotations

from services.ekg.store.base import GraphStore, Row, Statement
from services.ekg.store.catalog import QueryCatalog
from services.settings import EKGSettings

__all__ = ["GraphStore", "Row", "Statement", "QueryCatalog", "open_store"]


def open_store(settings: EKGSettings) -> GraphStore:
    """The adapter `SAFEPLAN_GRAPH_BACKEND` names, connected lazily."""
    catalog = QueryCatalog(settings.graph_backend)
    if settings.graph_backend == "neo4j":
        from services.ekg.store.neo4j import Neo4jStore

        if not settings.neo4j_uri:
            from services.contracts.errors import InvalidInput

            raise InvalidInput("SAFEPLAN_GRAPH_BACKEND=neo4j needs SAFEPLAN_NEO4J_URI")
        return Neo4jStore(
            catalog,
            uri=settings.neo4j_uri,
            user=settings.neo4j_user,
            password=settings.neo4j_password.get_secret_value(),
            database=settings.neo4j_database,
            timeout_s=settings.query_timeout_s,
        )
    from services.ekg.store.falkordb import FalkorDBStore

    return FalkorDBStore(
        catalog,
        url=settings.falkordb_url,
        graph=settings.graph_name,
        timeout_s=settings.query_timeout_s,
        max_connections=settings.db_max_connections,
    )
