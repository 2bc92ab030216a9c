"""Plan selection: which of several valid plans to run, by value iteration.

Each step of a candidate succeeds with the probability of its (primitive, object)
pair: learnt from execution outcomes (stored in Redis, shared by every replica),
or, before any outcome, a prior from the EKG (fragile objects are likelier to slip,
a crowded route likelier to stall). Success of the whole plan is worth
`SUCCESS_REWARD`, each step costs its time, a failed step ends the run with
`FAILURE_PENALTY`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import redis.asyncio as aioredis
from redis.exceptions import RedisError

from services.contracts.errors import Unavailable
from services.contracts.plan import TaskPlan
from services.domain.primitives import catalogue
from services.planner.knowledge import Knowledge
from services.planner.mdp import MDP, value_iteration

DEFAULT_PRIOR = 0.98
# T' = (1 − α)T + αI for the success outcome of each (key, prior, indicator) in ARGV
# after α; a key with no value yet starts from its prior. Returns key, value pairs.
_OBSERVE = """
local alpha = tonumber(ARGV[1])
local seen, order = {}, {}
for i = 2, #ARGV, 3 do
  local key, start, hit = ARGV[i], tonumber(ARGV[i + 1]), tonumber(ARGV[i + 2])
  local p = seen[key] or tonumber(redis.call('HGET', KEYS[1], key)) or start
  p = (1 - alpha) * p + alpha * hit
  if seen[key] == nil then table.insert(order, key) end
  seen[key] = p
end
local out = {}
for _, key in ipairs(order) do
  local text = string.format('%.17g', seen[key])
  redis.call('HSET', KEYS[1], key, text)
  table.insert(out, key)
  table.insert(out, text)
end
return out
"""
SUCCESS_REWARD = 10.0
FAILURE_PENALTY = -5.0
DEFAULT_ALPHA = 0.2


def step_key(primitive: str, args: Sequence[str]) -> str:
    return f"{primitive}:{args[0] if args else ''}"


def prior(primitive: str, args: Sequence[str], knowledge: Knowledge) -> float:
    """Before any outcome: the EKG's view of how likely a step succeeds."""
    thing = knowledge.things.get(args[0]) if args else None
    raw = thing.props.get("fragility") if thing else None
    fragility = min(max(float(raw), 0.0), 1.0) if isinstance(raw, int | float) else 0.0
    if primitive in ("grab", "lift", "hold", "hand_over"):
        return 0.99 - 0.15 * fragility
    if primitive in ("put_on", "put_in", "pour_into"):
        return 0.99 - 0.10 * fragility
    if primitive == "find":
        return 0.97
    return DEFAULT_PRIOR


def plan_mdp(
    candidates: Sequence[TaskPlan], success: Mapping[str, float], knowledge: Knowledge
) -> MDP:
    mdp = MDP(gamma=1.0)
    for c, plan in enumerate(candidates):
        mdp.add("start", f"choose:{c}", [(1.0, f"c{c}:0", 0.0)])
        for i, action in enumerate(plan.actions):
            p = success.get(
                step_key(action.primitive, action.args),
                prior(action.primitive, action.args, knowledge),
            )
            cost = -catalogue().primitives[action.primitive].cost_s / 60.0 - 0.01
            last = i == len(plan.actions) - 1
            mdp.add(
                f"c{c}:{i}",
                "do",
                [
                    (
                        p,
                        "done" if last else f"c{c}:{i + 1}",
                        cost + (SUCCESS_REWARD if last else 0.0),
                    ),
                    (1.0 - p, "failed", cost + FAILURE_PENALTY),
                ],
            )
    return mdp


def choose(
    candidates: Sequence[TaskPlan], success: Mapping[str, float], knowledge: Knowledge
) -> tuple[int, dict[str, float]]:
    """The index of the candidate the optimal policy picks, and each candidate's value."""
    values, policy = value_iteration(plan_mdp(candidates, success, knowledge))
    best = int(policy["start"].split(":")[1])
    return best, {
        candidates[c].plan_id: round(values[f"c{c}:0"], 4) for c in range(len(candidates))
    }


class SuccessStore:
    """Per-step success probabilities, learnt from outcomes, in one Redis hash."""

    def __init__(self, redis: aioredis.Redis, key: str, alpha: float = DEFAULT_ALPHA) -> None:
        self.redis = redis
        self.key = key
        self.alpha = alpha

    async def load(self, keys: Sequence[str]) -> dict[str, float]:
        if not keys:
            return {}
        try:
            values = await self.redis.hmget(self.key, list(keys))
        except (RedisError, OSError) as exc:
            raise Unavailable(f"Redis did not answer: {exc}") from exc
        return {k: float(v) for k, v in zip(keys, values, strict=True) if v is not None}

    async def observe(
        self, plan: TaskPlan, outcomes: Sequence[tuple[str, bool]], knowledge: Knowledge | None
    ) -> dict[str, float]:
        """Apply T' = (1 − α)T + αI for each (action id, succeeded) of an executed plan,
        in order, atomically in Redis (replicas reporting at once lose nothing)."""
        by_id = {a.id: a for a in plan.actions}
        argv: list[str] = [repr(self.alpha)]
        for action_id, succeeded in outcomes:
            action = by_id.get(action_id)
            if action is None:
                continue
            start = prior(action.primitive, action.args, knowledge) if knowledge else DEFAULT_PRIOR
            hit = "1" if succeeded else "0"
            argv += [step_key(action.primitive, action.args), repr(start), hit]
        if len(argv) == 1:
            return {}
        try:
            flat = await self.redis.eval(_OBSERVE, 1, self.key, *argv)
        except (RedisError, OSError) as exc:
            raise Unavailable(f"Redis did not answer: {exc}") from exc
        return {str(flat[i]): float(flat[i + 1]) for i in range(0, len(flat), 2)}

    async def for_plans(self, plans: Sequence[TaskPlan]) -> dict[str, Any]:
        keys = sorted({step_key(a.primitive, a.args) for p in plans for a in p.actions})
        return await self.load(keys)
