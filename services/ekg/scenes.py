"""Scenes in and out of the graph store: load (atomic replace) and export."""

from __future__ import annotations

import uuid
from collections.abc import Iterator
from typing import Any

from services.domain.scene import (
    CompiledScene,
    SceneDocument,
    compile_scene,
    decompile_scene,
)
from services.ekg.store import GraphStore, Statement

ROWS_PER_STATEMENT = 5000


def _chunks(rows: list[dict[str, Any]]) -> Iterator[list[dict[str, Any]]]:
    for start in range(0, len(rows), ROWS_PER_STATEMENT):
        yield rows[start : start + ROWS_PER_STATEMENT]


def scene_statements(compiled: CompiledScene, default_min_distance_m: float) -> list[Statement]:
    """The statements that build a compiled scene in an empty graph."""
    meta = {
        "name": compiled.name,
        "description": compiled.description,
        "generation": uuid.uuid4().hex,  # dedup and queued work are scoped to this load
    }
    statements = [Statement("scene_create_meta", meta)]
    node_rows = [node.row() for node in compiled.nodes]
    edge_rows = [edge.row() for edge in compiled.edges]
    statements += [Statement("scene_create_nodes", {"rows": chunk}) for chunk in _chunks(node_rows)]
    statements += [Statement("scene_create_edges", {"rows": chunk}) for chunk in _chunks(edge_rows)]
    locations = [node.name for node in compiled.nodes if node.label == "Location"]
    derived = {"locations": locations, "default_min_distance_m": default_min_distance_m}
    statements += [
        Statement("recompute_corridors", derived),
        Statement("recompute_locations", derived),
    ]
    return statements


async def load_scene(
    store: GraphStore, doc: SceneDocument, default_min_distance_m: float
) -> CompiledScene:
    """Replace the graph by the scene, atomically; the graph is unchanged on error."""
    compiled = compile_scene(doc)
    await store.replace(scene_statements(compiled, default_min_distance_m))
    return compiled


async def export_scene(store: GraphStore) -> SceneDocument:
    """The current graph as a scene document (loading it again gives the same graph)."""
    meta = await store.run("scene_meta")
    nodes = await store.run("export_nodes")
    edges = await store.run("export_edges")
    name = str(meta[0]["name"]) if meta else "exported"
    description = meta[0].get("description") if meta else None
    return decompile_scene(
        name,
        description,
        ((r["id"], list(r["labels"]), dict(r["properties"])) for r in nodes),
        ((r["type"], r["source"], r["target"], dict(r["properties"] or {})) for r in edges),
    )
