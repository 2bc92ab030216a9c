"""The benchmark's synthetic buildings are valid scenes with a bounded fan-out."""

from __future__ import annotations

from collections import Counter

from bench.ekg import synthetic_document
from bench.report import percentile
from services.domain.scene import compile_scene, parse_document


def test_synthetic_document_is_a_valid_scene_of_the_asked_size() -> None:
    for nodes in (300, 3000):
        # the size of the document itself (the knowledge base adds its rules to any scene)
        compiled = compile_scene(parse_document(synthetic_document(nodes)), knowledge=False)
        assert abs(len(compiled.nodes) - nodes) <= nodes * 0.05
        in_degree = Counter(e.target for e in compiled.edges if e.type in ("IS_A", "ON_TOP_OF"))
        assert max(in_degree.values()) < 60  # no hub grows with the graph


def test_percentile_interpolates() -> None:
    assert percentile([1.0, 2.0, 3.0, 4.0], 0.5) == 2.5
    assert percentile([5.0], 0.95) == 5.0
