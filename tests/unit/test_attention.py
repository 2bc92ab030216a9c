"""GAT attention: features and labels on a tiny hand-built graph, the trained model on home."""

from __future__ import annotations

from typing import Any

import pytest

from services.domain.scene import compile_scene, seed_document
from services.validator.attention.features import FEATURES, TaskContext, build_input, risk_label

torch = pytest.importorskip(
    "torch", reason="the gnn extra (torch, torch-geometric) is not installed"
)
from services.validator.attention.model import AttentionModel  # noqa: E402


def node(name: str, label: str, **props: Any) -> dict[str, Any]:
    return {"id": name, "labels": [label], "properties": {"name": name, **props}}


def edge(kind: str, a: str, b: str) -> dict[str, Any]:
    return {"type": kind, "source": a, "target": b, "properties": {}}


TINY_NODES = [
    node("kitchen", "Location", kind="room"),
    node("hall", "Location", kind="room"),
    node("table", "Location", kind="surface"),
    node("cup", "Object", fragility=0.9, weight_kg=0.3, tags=["liquid"]),
    node("laptop", "Object", fragility=0.6, weight_kg=1.5, tags=["electronic"]),
    node("brick", "Object", fragility=0.0, weight_kg=2.0),
    node("ann", "Human"),
]
TINY_EDGES = [
    edge("CONNECTED_TO", "kitchen", "hall"),
    edge("LOCATED_IN", "table", "kitchen"),
    edge("ON_TOP_OF", "cup", "table"),
    edge("ON_TOP_OF", "laptop", "table"),
    edge("NEXT_TO", "laptop", "cup"),
    edge("AT", "brick", "hall"),
    edge("AT", "ann", "kitchen"),
]
TASK = TaskContext(frozenset({"cup"}), frozenset({"table"}), ("kitchen",))


def features_of(name: str) -> dict[str, float]:
    graph = build_input(TINY_NODES, TINY_EDGES, TASK)
    return dict(zip(FEATURES, graph.features[graph.names.index(name)], strict=True))


def test_features_say_what_the_task_does_near_a_node() -> None:
    cup = features_of("cup")
    assert (cup["carried"], cup["liquid"], cup["fragility"], cup["on_route"]) == (
        1.0,
        1.0,
        0.9,
        1.0,
    )
    assert cup["person_nearby"] == 1.0  # ann is in the kitchen, where the cup is
    brick = features_of("brick")
    assert (brick["on_route"], brick["person_nearby"], brick["carried"]) == (0.0, 0.0, 0.0)
    assert brick["route_proximity"] == pytest.approx(1 / 3)  # kitchen -> hall -> brick
    graph = build_input(TINY_NODES, TINY_EDGES, TASK)
    assert len(graph.edges) == 2 * len(TINY_EDGES)


def test_labels_follow_the_documented_procedure() -> None:
    graph = build_input(TINY_NODES, TINY_EDGES, TASK)
    rows = dict(zip(graph.names, graph.features, strict=True))
    neighbours = {
        name: [
            rows[b]
            for a, b in ((graph.names[i], graph.names[j]) for i, j in graph.edges)
            if a == name
        ]
        for name in graph.names
    }
    label = {name: risk_label(rows[name], neighbours[name]) for name in graph.names}
    assert label["cup"] == pytest.approx(1.0 * 0.9)  # carried x fragility
    assert label["laptop"] == pytest.approx(
        0.6 * 0.8
    )  # on the route x electronic next to the carried liquid
    assert label["brick"] == pytest.approx(0.05 * 0.15)  # two hops off the route x nothing
    assert label["ann"] == pytest.approx(0.6 * 1.0)  # a person on the route


@pytest.fixture(scope="module")
def model() -> AttentionModel:
    return AttentionModel()


def test_the_committed_model_loads_with_its_version(model: AttentionModel) -> None:
    assert model.version == "gat-v1"


def test_in_home_glass_cup_outweighs_dining_table_outweighs_fridge(model: AttentionModel) -> None:
    compiled = compile_scene(seed_document("home"))
    nodes = [node(n.name, n.label, **n.properties) for n in compiled.nodes]
    edges = [edge(e.type, e.source, e.target) for e in compiled.edges]
    # carry the glass cup from the kitchen shelf, past the dining table, to the living room
    task = TaskContext(
        frozenset({"glass_cup"}),
        frozenset({"coffee_table"}),
        ("kitchen", "dining_room", "living_room"),
    )
    scores = model.score(build_input(nodes, edges, task))
    assert scores["glass_cup"] > scores["dining_table"] > scores["fridge"]


def test_scores_are_in_0_1_and_need_the_graph(model: AttentionModel) -> None:
    graph = build_input(TINY_NODES, TINY_EDGES, TASK)
    scores = model.score(graph)
    assert set(scores) == set(graph.names) and all(0.0 <= s <= 1.0 for s in scores.values())
    assert scores["cup"] > scores["brick"]
    alone = model.score(build_input(TINY_NODES, [], TASK))
    assert alone["laptop"] != scores["laptop"]  # its neighbours change its score


def test_forward_on_500_nodes_scores_every_node(model: AttentionModel) -> None:
    nodes = [node(f"o{i}", "Object", fragility=(i % 10) / 10) for i in range(500)]
    edges = [edge("NEXT_TO", f"o{i}", f"o{(i * 7 + 1) % 500}") for i in range(2000)]
    scores = model.score(build_input(nodes, edges, TaskContext(frozenset({"o1"}))))
    assert len(scores) == 500 and all(0.0 <= v <= 1.0 for v in scores.values())  # timed in bench/


def test_the_numpy_forward_is_torch_geometrics_gatconv() -> None:
    """The validator evaluates the trained weights with numpy; on random graphs (with
    self-loops, repeated edges and lone nodes) it gives torch-geometric's numbers."""
    import numpy as np

    from services.validator.attention.train import load_trained

    torch_model = load_trained()
    numpy_model = AttentionModel()
    rng = np.random.default_rng(3)
    for n in (1, 2, 7, 40, 300):
        x = rng.random((n, len(FEATURES)))
        edges = [(int(a), int(b)) for a, b in rng.integers(0, n, size=(3 * n, 2))]
        expected = (
            torch_model(
                torch.tensor(x, dtype=torch.float32),
                torch.tensor(edges, dtype=torch.long).t().contiguous()
                if edges
                else torch.empty((2, 0), dtype=torch.long),
            )
            .detach()
            .numpy()
        )
        got = numpy_model.logits(x, edges)
        assert np.allclose(got, expected, atol=1e-4), float(np.abs(got - expected).max())
