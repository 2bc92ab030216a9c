"""The safety GAT: two GATConv layers over the task's subgraph, one score a node.

Trained with torch and torch-geometric (`make train-gat`, `train.py`, which holds the
torch module `SafetyGAT`); the committed weights are also written as plain arrays
(`weights/gat-v1.npz`) and the validator evaluates them with numpy: the same
arithmetic as torch-geometric's `GATConv` in eval mode (a test holds the two equal),
without importing torch, which would cost the validator ~300 MB and a second at start.

Shapes (N nodes, E directed edges, F = len(FEATURES), H heads, C channels a head):
    x: (N, F) node features; edges: (E, 2) (source, target) pairs
    conv1: x (N, F) -> (N, H*C) concatenated heads, ELU
    conv2: (N, H*C) -> (N, C), one head, ELU
    head: [conv2, x] (N, C + F) -> (N,) logits; the sigmoid is the criticality in [0, 1]
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt
from scipy.sparse import csr_matrix

from services.validator.attention.features import FEATURES, GraphInput

WEIGHTS = Path(__file__).parent / "weights" / "gat-v1.pt"
ARRAYS = WEIGHTS.with_suffix(".npz")
NEGATIVE_SLOPE = 0.2  # GATConv's LeakyReLU on the attention logits

Array = npt.NDArray[np.float64]


@dataclass(frozen=True)
class GATLayer:
    """One `GATConv` (self-loops added, LeakyReLU 0.2, softmax over each node's
    incoming edges, heads concatenated, bias), for inference."""

    weight: Array  # (H*C, F_in), as torch's Linear stores it
    att_src: Array  # (H, C)
    att_dst: Array  # (H, C)
    bias: Array  # (H*C,)

    def __call__(self, x: Array, src: npt.NDArray[np.int64], starts: npt.NDArray[np.int64],
                 dst: npt.NDArray[np.int64]) -> Array:  # fmt: skip
        """Edges sorted by target, every node with at least one (its self-loop): `starts`
        are where each node's incoming edges begin, so segment reductions and a sparse
        product (CSR rows = targets) stand in for torch-geometric's scatter."""
        heads, channels = self.att_src.shape
        n = x.shape[0]
        h = (x @ self.weight.T).reshape(n, heads, channels)
        a_src = (h * self.att_src).sum(-1)  # (N, H)
        a_dst = (h * self.att_dst).sum(-1)
        logits = a_src[src] + a_dst[dst]  # (E', H): edge j -> i scores with i's view
        logits = np.where(logits > 0, logits, NEGATIVE_SLOPE * logits)
        top = np.maximum.reduceat(logits, starts, axis=0)
        weights = np.exp(logits - top[dst])
        total = np.add.reduceat(weights, starts, axis=0)
        alpha = weights / (total[dst] + 1e-16)  # torch-geometric's softmax epsilon
        # the weighted sum over each node's incoming edges: one sparse product a head
        indptr = np.append(starts, len(dst))
        out = np.empty((n, heads, channels))
        for k in range(heads):
            adjacency = csr_matrix((alpha[:, k], src, indptr), shape=(n, n))
            out[:, k, :] = adjacency @ h[:, k, :]
        return out.reshape(n, heads * channels) + self.bias


def _elu(x: Array) -> Array:
    return np.where(x > 0, x, np.expm1(np.minimum(x, 0.0)))


class AttentionModel:
    """The trained GAT with its version, ready to score subgraphs (numpy only)."""

    def __init__(self, path: Path = ARRAYS) -> None:
        with np.load(path, allow_pickle=False) as arrays:
            features = [str(f) for f in arrays["features"]]
            if features != list(FEATURES):
                raise ValueError(f"{path} was trained on other features; run `make train-gat`")
            self.version = str(arrays["version"])
            self.conv1 = _layer(arrays, "conv1")
            self.conv2 = _layer(arrays, "conv2")
            self.head_weight = arrays["head.weight"].astype(np.float64)  # (1, C + F)
            self.head_bias = arrays["head.bias"].astype(np.float64)

    def logits(self, x: Array, edges: list[tuple[int, int]]) -> Array:
        n = x.shape[0]
        pairs = [(a, b) for a, b in edges if a != b]  # GATConv drops self-loops, adds its own
        loops = np.arange(n, dtype=np.int64)
        src = np.concatenate([np.array([a for a, _ in pairs], dtype=np.int64), loops])
        dst = np.concatenate([np.array([b for _, b in pairs], dtype=np.int64), loops])
        order = np.argsort(dst, kind="stable")
        src, dst = src[order], dst[order]
        starts = np.searchsorted(dst, loops)  # every node has its self-loop: no empty segment
        h = _elu(self.conv1(x, src, starts, dst))
        h = _elu(self.conv2(h, src, starts, dst))
        out: Array = (np.concatenate([h, x], axis=1) @ self.head_weight.T + self.head_bias)[:, 0]
        return out

    def score(self, graph: GraphInput) -> dict[str, float]:
        if not graph.names:
            return {}
        x = np.asarray(graph.features, dtype=np.float64)
        scores = 1.0 / (1.0 + np.exp(-self.logits(x, list(graph.edges))))
        return {name: round(float(s), 4) for name, s in zip(graph.names, scores, strict=True)}


def _layer(arrays: np.lib.npyio.NpzFile, name: str) -> GATLayer:
    return GATLayer(
        weight=arrays[f"{name}.lin.weight"].astype(np.float64),
        att_src=arrays[f"{name}.att_src"].astype(np.float64)[0],
        att_dst=arrays[f"{name}.att_dst"].astype(np.float64)[0],
        bias=arrays[f"{name}.bias"].astype(np.float64),
    )
