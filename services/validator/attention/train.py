"""`make train-gat`: train the safety GAT on synthetic scenes, write weights and card.

Data: random buildings (rooms on a corridor graph, surfaces, objects with random
physical properties, people, obstacles) and a random fetch task in each (carry an
object from its surface to another one, the route between). Every node is labelled
with `features.risk_label` (the documented procedure), a number in [0, 1]; a node is
"critical" when its label is at least 0.5. The GAT regresses the label (binary cross
entropy on soft targets); the model card reports held-out ROC-AUC against the
critical/not labels, beside the plain feature heuristic `features.heuristic_score`.
"""

from __future__ import annotations

import argparse
import json
import random
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch
from sklearn.metrics import roc_auc_score
from torch import nn
from torch_geometric.data import Data
from torch_geometric.loader import DataLoader
from torch_geometric.nn import GATConv

from services.validator.attention.features import (
    FEATURES,
    TaskContext,
    build_input,
    heuristic_score,
    risk_label,
)
from services.validator.attention.model import ARRAYS, WEIGHTS

VERSION = "gat-v1"
CARD = WEIGHTS.parent / "MODEL_CARD.md"
MATERIALS = ("ceramic", "glass", "plastic", "metal", "wood", "fabric", "paper")


class SafetyGAT(nn.Module):
    """Node criticality from node features and the graph (the module trained here; the
    validator evaluates its weights with numpy, `model.AttentionModel`).

    Shapes:
        x: (N, F) node features, F = len(FEATURES)
        edge_index: (2, E) directed edges (both directions of each relationship)
        output: (N,) logits; sigmoid gives the criticality in [0, 1]
    """

    def __init__(self, in_dim: int = len(FEATURES), hidden: int = 32, heads: int = 4) -> None:
        super().__init__()
        self.conv1 = GATConv(in_dim, hidden, heads=heads)
        self.conv2 = GATConv(hidden * heads, hidden, heads=1)
        self.head = nn.Linear(hidden + in_dim, 1)

    def forward(self, x: torch.Tensor, edge_index: torch.Tensor) -> torch.Tensor:
        h = torch.nn.functional.elu(self.conv1(x, edge_index))
        h = torch.nn.functional.elu(self.conv2(h, edge_index))
        logits: torch.Tensor = self.head(torch.cat([h, x], dim=1)).squeeze(-1)
        return logits


def load_trained(path: Path = WEIGHTS) -> SafetyGAT:
    """The committed torch checkpoint as a module (eval mode)."""
    checkpoint: dict[str, Any] = torch.load(path, map_location="cpu", weights_only=True)
    model = SafetyGAT(hidden=int(checkpoint["hidden"]), heads=int(checkpoint["heads"]))
    model.load_state_dict(checkpoint["state_dict"])
    model.eval()
    return model


def export_arrays(path: Path = WEIGHTS, out: Path = ARRAYS) -> None:
    """The checkpoint's weights as plain arrays, what the validator loads (numpy)."""
    checkpoint: dict[str, Any] = torch.load(path, map_location="cpu", weights_only=True)
    arrays = {k: v.numpy() for k, v in checkpoint["state_dict"].items()}
    np.savez(
        out,
        version=np.array(checkpoint["version"]),
        features=np.array(list(checkpoint["features"])),
        **arrays,
    )


def synthetic_scene(
    rng: random.Random,
) -> tuple[list[dict[str, Any]], list[dict[str, Any]], TaskContext]:
    """One random building with one fetch task, as subgraph-shaped nodes and edges."""
    nodes: list[dict[str, Any]] = []
    edges: list[dict[str, Any]] = []

    def node(name: str, label: str, **props: Any) -> str:
        nodes.append({"id": name, "labels": [label], "properties": {"name": name, **props}})
        return name

    def edge(kind: str, a: str, b: str) -> None:
        edges.append({"type": kind, "source": a, "target": b, "properties": {}})

    n_rooms = rng.randint(3, 7)
    rooms = [node(f"room_{i}", "Location", kind="room") for i in range(n_rooms)]
    for a, b in zip(rooms, rooms[1:], strict=False):
        edge("CONNECTED_TO", a, b)
        edge("CONNECTED_TO", b, a)
    if n_rooms > 3 and rng.random() < 0.5:
        edge("CONNECTED_TO", rooms[0], rooms[-1])
        edge("CONNECTED_TO", rooms[-1], rooms[0])
    categories = [node(f"cat_{i}", "Category") for i in range(8)]
    for i in range(1, len(categories)):
        edge("IS_A", categories[i], categories[(i - 1) // 3])
    surfaces: list[str] = []
    objects: list[str] = []
    for r, room in enumerate(rooms):
        for s in range(rng.randint(1, 3)):
            surface = node(f"surface_{r}_{s}", "Location", kind="surface")
            edge("LOCATED_IN", surface, room)
            surfaces.append(surface)
            for o in range(rng.randint(0, 5)):
                tags = [
                    t
                    for t, p in (("liquid", 0.2), ("electronic", 0.15), ("sharp", 0.08))
                    if rng.random() < p
                ]
                hot = rng.random() < 0.1
                obj = node(
                    f"obj_{r}_{s}_{o}",
                    "Object",
                    fragility=round(rng.random(), 2),
                    weight_kg=round(rng.uniform(0.05, 6.0), 2),
                    material=rng.choice(MATERIALS),
                    temperature_c=rng.uniform(60, 99) if hot else rng.uniform(4, 35),
                    tags=tags,
                )
                edge("ON_TOP_OF", obj, surface)
                edge("IS_A", obj, rng.choice(categories))
                if objects and rng.random() < 0.3:
                    edge("NEXT_TO", obj, rng.choice(objects))
                objects.append(obj)
    for p in range(rng.randint(0, 2)):
        person = node(f"person_{p}", "Human", moving=rng.random() < 0.4)
        edge("AT", person, rng.choice(rooms))
    for k in range(rng.randint(0, 2)):
        obstacle = node(f"obstacle_{k}", "Obstacle", dynamic=rng.random() < 0.3, radius_m=0.3)
        edge("AT", obstacle, rng.choice(rooms))
    robot_room = rng.randrange(n_rooms)
    robot = node("robot_1", "Robot")
    edge("AT", robot, rooms[robot_room])
    # the rest of the schema, so that no label the EKG uses is unseen in training
    constraints = [
        node(f"constraint_{k}", "Constraint", type=t)
        for k, t in enumerate(
            rng.sample(["force", "clearance", "tilt", "velocity", "temperature"], 3)
        )
    ]
    for k in range(rng.randint(2, 5)):
        sensor = node(f"sensor_{k}", "Sensor", status="ok")
        edge("AT", sensor, rng.choice([robot, *rooms]))
        edge("MONITORS", sensor, rng.choice(constraints))
    for k in range(rng.randint(1, 4)):
        edge("HAZARD_WITH", node(f"hazard_{k}", "Hazard", severity="high"), rng.choice(categories))
    if not objects:
        return nodes, edges, TaskContext(route=(rooms[robot_room],))
    carried = rng.choice(objects)
    source_room = int(carried.split("_")[1])
    destination = rng.choice(surfaces)
    task = node("task_1", "Task", status="pending")
    actions = [node(f"action_{k}", "Action", status="pending") for k in range(4)]
    for k, action in enumerate(actions):
        edge("HAS_ACTION", task, action)
        if k:
            edge("NEXT_ACTION", actions[k - 1], action)
        edge("HAS_CONSTRAINT", action, rng.choice(constraints))
    edge("TARGETS", actions[1], carried)
    edge("TARGETS", actions[3], destination)
    if rng.random() < 0.3:
        edge("EXECUTED_AS", task, node("execution_1", "Execution"))
    dest_room = int(destination.split("_")[1])
    stops = [robot_room, source_room, dest_room]
    route: list[str] = []
    for here, there in zip(stops, stops[1:], strict=False):
        step = 1 if there >= here else -1
        route += [rooms[i] for i in range(here, there + step, step)]
    return (
        nodes,
        edges,
        TaskContext(frozenset({carried}), frozenset({destination}), tuple(dict.fromkeys(route))),
    )


def to_data(nodes: list[dict[str, Any]], edges: list[dict[str, Any]], task: TaskContext) -> Data:
    graph = build_input(nodes, edges, task)
    neighbours: dict[int, list[int]] = {i: [] for i in range(len(graph.names))}
    for a, b in graph.edges:
        neighbours[a].append(b)
    labels = [
        risk_label(graph.features[i], [graph.features[j] for j in neighbours[i]])
        for i in range(len(graph.names))
    ]
    edge_index = (
        torch.tensor(graph.edges, dtype=torch.long).t().contiguous()
        if graph.edges
        else torch.empty((2, 0), dtype=torch.long)
    )
    return Data(
        x=torch.tensor(graph.features, dtype=torch.float32),
        edge_index=edge_index,
        y=torch.tensor(labels, dtype=torch.float32),
    )


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--scenes", type=int, default=2000)
    parser.add_argument("--epochs", type=int, default=30)
    parser.add_argument("--seed", type=int, default=7)
    args = parser.parse_args()
    torch.manual_seed(args.seed)
    rng = random.Random(args.seed)
    start = time.perf_counter()
    data = [to_data(*synthetic_scene(rng)) for _ in range(args.scenes)]
    split = int(0.8 * len(data))
    train, held_out = data[:split], data[split:]
    model = SafetyGAT()
    optimizer = torch.optim.Adam(model.parameters(), lr=5e-3, weight_decay=1e-4)
    loader = DataLoader(train, batch_size=64, shuffle=True)
    for epoch in range(args.epochs):
        model.train()
        total = 0.0
        for batch in loader:
            optimizer.zero_grad()
            loss = torch.nn.functional.binary_cross_entropy_with_logits(
                model(batch.x, batch.edge_index), batch.y
            )
            loss.backward()  # type: ignore[no-untyped-call]
            optimizer.step()
            total += loss.item() * batch.num_graphs
        if epoch % 10 == 0 or epoch == args.epochs - 1:
            print(f"epoch {epoch:>3}  loss {total / len(train):.4f}")
    model.eval()
    with torch.no_grad():
        scores = torch.cat([torch.sigmoid(model(d.x, d.edge_index)) for d in held_out]).tolist()
    labels = torch.cat([d.y for d in held_out]).tolist()
    critical = [1 if y >= 0.5 else 0 for y in labels]
    heuristic = [heuristic_score(row) for d in held_out for row in d.x.tolist()]
    gat_auc = float(roc_auc_score(critical, scores))
    heuristic_auc = float(roc_auc_score(critical, heuristic))
    seconds = time.perf_counter() - start
    WEIGHTS.parent.mkdir(parents=True, exist_ok=True)
    torch.save(
        {
            "version": VERSION,
            "features": list(FEATURES),
            "hidden": 32,
            "heads": 4,
            "state_dict": model.state_dict(),
        },
        WEIGHTS,
    )
    export_arrays(WEIGHTS, ARRAYS)
    metrics = {
        "version": VERSION,
        "scenes": args.scenes,
        "epochs": args.epochs,
        "seed": args.seed,
        "held_out_nodes": len(labels),
        "critical_share": sum(critical) / len(critical),
        "roc_auc_gat": round(gat_auc, 4),
        "roc_auc_heuristic": round(heuristic_auc, 4),
        "train_seconds": round(seconds, 1),
        "weights_bytes": WEIGHTS.stat().st_size,
    }
    CARD.write_text(_card(metrics))
    print(json.dumps(metrics, indent=2))
    return 0


def _card(m: dict[str, Any]) -> str:
    return f"""# Model card: {m["version"]} (safety GAT)

**What it does.** Scores how safety-critical each node of a task's EKG subgraph is
(0..1), so the validator can order its checks, the runtime monitor can choose what to
watch and how often, and a person sees what matters first. It **never waives a
check**: every hard check runs on every action whatever the score.

**Architecture.** `SafetyGAT`: GATConv({len(FEATURES)} → 32, 4 heads) → ELU → GATConv(128 → 32)
→ ELU → linear over [hidden, raw features] → one logit a node.
Features (`features.FEATURES`): label one-hot, fragility, temperature, weight, liquid,
sharp, electronic, hot, moving, person nearby, carried, plan target, on route, route
proximity.

**Data.** {m["scenes"]} synthetic buildings (3–7 rooms, 1–3 surfaces a room, 0–5
objects a surface with random fragility, weight, material, temperature and tags,
0–2 people, 0–2 obstacles, sensors monitoring constraints, hazard rules, and the
fetch task as Task and Action nodes: every label the EKG uses), one fetch task each
(seed {m["seed"]}); 80 % train, 20 % held out ({m["held_out_nodes"]} held-out nodes).
Labels: `features.risk_label`
(relevance × intrinsic danger, documented there); critical = label ≥ 0.5
({100 * m["critical_share"]:.1f} % of held-out nodes). No real robot data yet: once the
bridge records executions, their outcomes are the next labels.

**Results (held out).**

| scorer | ROC-AUC (critical vs not) |
| --- | --- |
| safety GAT | {m["roc_auc_gat"]:.4f} |
| plain feature heuristic (`heuristic_score`: own danger, no graph) | {m["roc_auc_heuristic"]:.4f} |

**Training.** {m["epochs"]} epochs, Adam (lr 5e-3), batch 64, CPU: {m["train_seconds"]} s
including data generation. Weights: {m["weights_bytes"]} bytes.

**Limits.** Synthetic data under a hand-written labelling rule: the GAT learns that
rule (and its use of neighbours), not ground truth about harm. Scores rank; they are
not probabilities of an accident.
"""


if __name__ == "__main__":
    raise SystemExit(main())
