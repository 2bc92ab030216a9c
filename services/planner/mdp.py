"""A finite Markov decision process and value iteration (pure).

The planner's plan selection (the paper's MDP): states are the steps of candidate
plans, the first action chooses a candidate, each step succeeds or fails with a
probability, and the value of the start state under the optimal policy says which
candidate to run. Probabilities are learnt from execution outcomes with
T' = (1 − α)·T + α·I, where I is the indicator of what happened.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

Outcome = tuple[float, str, float]  # probability, next state, reward


@dataclass
class MDP:
    """`transitions[state][action]` lists the outcomes of taking `action` in `state`;
    a state with no actions is terminal."""

    transitions: dict[str, dict[str, list[Outcome]]] = field(default_factory=dict)
    gamma: float = 0.99

    def add(self, state: str, action: str, outcomes: Sequence[Outcome]) -> None:
        total = sum(p for p, _, _ in outcomes)
        if abs(total - 1.0) > 1e-9:
            raise ValueError(f"outcomes of {action!r} in {state!r} sum to {total}, not 1")
        self.transitions.setdefault(state, {})[action] = list(outcomes)
        for _, nxt, _ in outcomes:
            self.transitions.setdefault(nxt, {})


def value_iteration(
    mdp: MDP, tolerance: float = 1e-10, max_sweeps: int = 10_000
) -> tuple[dict[str, float], dict[str, str]]:
    """The optimal values and policy (Bellman optimality, swept until it settles)."""
    values = {state: 0.0 for state in mdp.transitions}
    for _ in range(max_sweeps):
        delta = 0.0
        for state, actions in mdp.transitions.items():
            if not actions:
                continue
            best = max(
                sum(p * (r + mdp.gamma * values[n]) for p, n, r in outcomes)
                for outcomes in actions.values()
            )
            delta = max(delta, abs(best - values[state]))
            values[state] = best
        if delta < tolerance:
            break
    policy = {
        state: max(
            actions, key=lambda a: sum(p * (r + mdp.gamma * values[n]) for p, n, r in actions[a])
        )
        for state, actions in mdp.transitions.items()
        if actions
    }
    return values, policy


def update_transition(
    probabilities: Mapping[str, float], observed: str, alpha: float
) -> dict[str, float]:
    """T' = (1 − α)·T + α·I: the distribution over outcomes after one observation."""
    if not 0.0 <= alpha <= 1.0:
        raise ValueError(f"alpha must be in [0, 1], got {alpha}")
    if observed not in probabilities:
        raise ValueError(f"unknown outcome {observed!r}; known: {', '.join(probabilities)}")
    return {
        k: (1 - alpha) * p + alpha * (1.0 if k == observed else 0.0)
        for k, p in probabilities.items()
    }
