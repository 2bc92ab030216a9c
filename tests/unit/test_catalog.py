"""The Cypher catalogue: every file declares what it uses; Python never builds Cypher."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from services.contracts.errors import InvalidInput, NotFound
from services.domain.scene import NODE_LABELS, RELATION_TYPES
from services.ekg.store.catalog import (
    QUERIES_DIR,
    QueryCatalog,
    parse_query_file,
    schema_statements,
)
from services.settings import REPO_ROOT

PAPER_QUERIES = ("action_sequences", "action_constraints", "location_path", "object_properties")


@pytest.mark.parametrize("backend", ["falkordb", "neo4j"])
def test_every_query_file_parses(backend: str) -> None:
    catalog = QueryCatalog(backend)
    assert {q.name for q in catalog.all()} >= set(PAPER_QUERIES)
    for query in catalog.all():
        assert query.description, f"{query.name} has no description"


def test_dialect_variants_are_chosen_per_backend(tmp_path: Path) -> None:
    header = "// Find one.\n// @mode read\n// @param name string  a name\n"
    (tmp_path / "find.cypher").write_text(
        header + "MATCH (n {name: $name}) RETURN n.name AS name\n"
    )
    (tmp_path / "find.falkordb.cypher").write_text(
        header + "MATCH (n:Entity {name: $name}) RETURN n.name AS name\n"
    )
    assert "n:Entity" in QueryCatalog("falkordb", tmp_path).get("find").text
    assert "n:Entity" not in QueryCatalog("neo4j", tmp_path).get("find").text


def test_a_variant_needs_its_portable_file(tmp_path: Path) -> None:
    (tmp_path / "lonely.falkordb.cypher").write_text("// x\n// @mode read\nRETURN 1 AS one\n")
    with pytest.raises(ValueError, match="portable"):
        QueryCatalog("falkordb", tmp_path)


def test_undeclared_parameter_is_a_load_error(tmp_path: Path) -> None:
    path = tmp_path / "bad.cypher"
    path.write_text("// says nothing\n// @mode read\nMATCH (n {name: $name}) RETURN n.name\n")
    with pytest.raises(ValueError, match="differ from those declared"):
        parse_query_file(path, "bad")


def test_params_are_checked_exactly() -> None:
    query = QueryCatalog("falkordb").get("object_properties")
    assert query.check_params({"name": "mug"}) == {"name": "mug"}
    for bad in ({}, {"name": "mug", "x": 1}, {"name": 3}, {"name": None}):
        with pytest.raises(InvalidInput):
            query.check_params(bad)


def test_only_read_queries_are_public() -> None:
    catalog = QueryCatalog("falkordb")
    assert catalog.public("object_properties").mode == "read"
    with pytest.raises(NotFound):
        catalog.public("scene_clear")
    assert all(q.mode == "read" for q in catalog.read_queries())


def _branches(name: str, pattern: str) -> set[str]:
    text = (QUERIES_DIR / f"{name}.cypher").read_text()
    return set(re.findall(pattern, text))


def test_label_and_type_branches_match_the_whitelists() -> None:
    assert _branches("scene_create_nodes", r"row\.label = '(\w+)'") == NODE_LABELS
    assert _branches("scene_create_nodes", r"CREATE \(n:Entity:(\w+)\)") == NODE_LABELS
    assert _branches("scene_create_edges", r"row\.type = '(\w+)'") == RELATION_TYPES


def test_schema_statements_exist_for_both_backends() -> None:
    assert any("Entity" in s for s in schema_statements("falkordb"))
    assert any("IF NOT EXISTS" in s for s in schema_statements("neo4j"))


CYPHER_IN_PYTHON = re.compile(r"""["'][^"'\n]*\b(MATCH|MERGE|CREATE|UNWIND|DETACH DELETE)\s*\(""")


def test_no_cypher_is_written_in_python() -> None:
    offenders = []
    for path in (REPO_ROOT / "services").rglob("*.py"):
        for lineno, line in enumerate(path.read_text().splitlines(), 1):
            if CYPHER_IN_PYTHON.search(line):
                offenders.append(f"{path.relative_to(REPO_ROOT)}:{lineno}: {line.strip()}")
    assert not offenders, "Cypher belongs in graph_schema/queries:\n" + "\n".join(offenders)
