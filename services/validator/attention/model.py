"""The safety GAT: two GATConv layers over the task's subgraph, one score a node.

Loaded once at start from the committed weights (`weights/gat-v1.pt`, trained by
`make train-gat`); no training happens at start-up. torch is imported here only, so
the rest of the validator starts without it.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import torch
from torch import nn
from torch_geometric.nn import GATConv

from services.validator.attention.features import FEATURES, GraphInput

WEIGHTS = Path(__file__).parent / "weights" / "gat-v1.pt"


class SafetyGAT(nn.Module):
    """Node criticality from node features and the graph.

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


class AttentionModel:
    """The trained GAT with its version, ready to score subgraphs."""

    def __init__(self, path: Path = WEIGHTS) -> None:
        checkpoint: dict[str, Any] = torch.load(path, map_location="cpu", weights_only=True)
        if list(checkpoint["features"]) != list(FEATURES):
            raise ValueError(f"{path} was trained on other features; run `make train-gat`")
        self.version = str(checkpoint["version"])
        self.model = SafetyGAT(hidden=int(checkpoint["hidden"]), heads=int(checkpoint["heads"]))
        self.model.load_state_dict(checkpoint["state_dict"])
        self.model.eval()
        torch.set_num_threads(max(1, min(2, torch.get_num_threads())))

    @torch.no_grad()
    def score(self, graph: GraphInput) -> dict[str, float]:
        if not graph.names:
            return {}
        x = torch.tensor(graph.features, dtype=torch.float32)
        if graph.edges:
            edge_index = torch.tensor(graph.edges, dtype=torch.long).t().contiguous()
        else:
            edge_index = torch.empty((2, 0), dtype=torch.long)
        scores = torch.sigmoid(self.model(x, edge_index)).tolist()
        return {name: round(float(s), 4) for name, s in zip(graph.names, scores, strict=True)}
