"""Value iteration on MDPs whose optimal policy is known, the T' update, and plan choice."""

from __future__ import annotations

import pytest

from services.contracts.plan import TaskPlan
from services.planner.knowledge import Knowledge
from services.planner.mdp import MDP, update_transition, value_iteration
from services.planner.policy import choose, prior, step_key


def test_safe_long_way_beats_risky_short_cut() -> None:
    """The textbook choice: a sure 3-step route (reward 10, cost 1 a step) against a
    1-step jump that pays 10 with p=0.5 and costs 20 otherwise. V(safe) = 7, V(risky)
    = 0.5·9 + 0.5·(−21) = −6."""
    mdp = MDP(gamma=1.0)
    mdp.add("s", "safe", [(1.0, "a", -1.0)])
    mdp.add("a", "go", [(1.0, "b", -1.0)])
    mdp.add("b", "go", [(1.0, "goal", 9.0)])
    mdp.add("s", "risky", [(0.5, "goal", 9.0), (0.5, "pit", -21.0)])
    values, policy = value_iteration(mdp)
    assert policy["s"] == "safe"
    assert values["s"] == pytest.approx(7.0)
    assert values["goal"] == 0.0 and "goal" not in policy


def test_discounted_chain_matches_closed_form() -> None:
    """A loop paying 1 each step under γ = 0.9 is worth 1 / (1 − 0.9) = 10; leaving for a
    one-off 5 is worse, unless the one-off is larger than 10."""
    for exit_reward, best in ((5.0, "stay"), (12.0, "leave")):
        mdp = MDP(gamma=0.9)
        mdp.add("s", "stay", [(1.0, "s", 1.0)])
        mdp.add("s", "leave", [(1.0, "end", exit_reward)])
        values, policy = value_iteration(mdp)
        assert policy["s"] == best
        assert values["s"] == pytest.approx(max(10.0, exit_reward), rel=1e-6)


def test_outcomes_must_be_a_distribution() -> None:
    with pytest.raises(ValueError, match="sum to 0.9"):
        MDP().add("s", "a", [(0.5, "x", 0.0), (0.4, "y", 0.0)])


def test_transition_update_moves_towards_what_happened() -> None:
    t = {"success": 0.9, "failure": 0.1}
    after = update_transition(t, "failure", 0.2)
    assert after == pytest.approx({"success": 0.72, "failure": 0.28})
    assert sum(after.values()) == pytest.approx(1.0)
    assert update_transition(t, "success", 0.0) == t
    assert update_transition(t, "success", 1.0) == {"success": 1.0, "failure": 0.0}
    with pytest.raises(ValueError, match="alpha"):
        update_transition(t, "success", 1.5)
    with pytest.raises(ValueError, match="unknown outcome"):
        update_transition(t, "dropped", 0.1)


def _thing(name: str, fragility: float) -> dict[str, object]:
    return {
        "id": name,
        "labels": ["Object"],
        "properties": {"fragility": fragility, "weight_kg": 0.3},
        "room": "kitchen",
        "categories": ["cup"],
        "placement": "ON_TOP_OF",
        "holder": "kitchen_counter",
    }


def _fetch(plan_id: str, obj: str) -> TaskPlan:
    return TaskPlan.model_validate(
        {
            "plan_id": plan_id,
            "actions": [
                {"id": "a1", "primitive": "walk_to", "args": [obj]},
                {"id": "a2", "primitive": "grab", "args": [obj]},
                {"id": "a3", "primitive": "walk_to", "args": ["dining_table"]},
                {"id": "a4", "primitive": "put_on", "args": [obj, "dining_table"]},
            ],
        }
    )


def test_choice_prefers_the_sturdy_cup_until_it_keeps_failing() -> None:
    knowledge = Knowledge.from_rows([_thing("glass_cup", 0.9), _thing("plastic_cup", 0.1)])
    assert prior("grab", ["glass_cup"], knowledge) < prior("grab", ["plastic_cup"], knowledge)
    plans = [_fetch("p-glass", "glass_cup"), _fetch("p-plastic", "plastic_cup")]
    best, values = choose(plans, {}, knowledge)
    assert best == 1 and values["p-plastic"] > values["p-glass"]
    # outcomes say the plastic cup slips every time: the learnt probability wins
    learnt = {step_key("grab", ["plastic_cup"]): 0.3}
    best, values = choose(plans, learnt, knowledge)
    assert best == 0 and values["p-glass"] > values["p-plastic"]
