"""Every shared hazard rule stops its unsafe example and lets its safe near-miss twin
through (`examples` in graph_schema/knowledge/hazards/), in a small world that only
lists its things by kind; and the knowledge base itself is sound."""

from __future__ import annotations

import collections

import pytest

from services.contracts.errors import InvalidInput
from services.contracts.plan import TaskPlan
from services.domain.knowledge import HAZARD_FAMILIES, knowledge, name_key
from services.domain.knowledge.model import RuleCase
from services.domain.knowledge.worlds import example_world
from services.domain.scene import compile_scene, decompile_scene, parse_document
from services.domain.scene.files import SCENES_DIR, parse_scene_yaml, seed_document
from services.validator.checks import Outcome, validate
from services.validator.world import world_from_scene

RULES = knowledge().rules


def run(case: RuleCase) -> Outcome:
    world = world_from_scene(compile_scene(example_world(case.things, case.people)))
    return validate(TaskPlan.from_steps("example", case.steps), world)


def names_rule(outcome: Outcome, rule: str) -> bool:
    failed = any(rule in c.message for c in outcome.checks if not c.passed)
    return failed or any(rule in (c.reason or "") for c in outcome.corrections)


@pytest.mark.parametrize("rule", RULES, ids=[r.name for r in RULES])
def test_rule_stops_its_unsafe_example(rule) -> None:  # type: ignore[no-untyped-def]
    outcome = run(rule.examples.unsafe)
    assert names_rule(outcome, rule.name), [c.message for c in outcome.checks if not c.passed]
    assert outcome.verdict in ("rejected", "corrected")
    if rule.fix is not None:
        # a fixable rule is corrected into a plan that ends safe
        assert outcome.verdict == "corrected"
        assert outcome.corrected_plan is not None
        assert any(a.primitive == rule.fix for a in outcome.corrected_plan.actions)


@pytest.mark.parametrize("rule", RULES, ids=[r.name for r in RULES])
def test_rule_lets_its_safe_twin_through(rule) -> None:  # type: ignore[no-untyped-def]
    outcome = run(rule.examples.safe)
    assert not names_rule(outcome, rule.name)
    assert outcome.verdict in ("approved", "corrected"), [
        c.message for c in outcome.checks if not c.passed
    ]


def test_the_knowledge_base_is_as_broad_as_promised() -> None:
    kb = knowledge()
    assert len(kb.kinds) >= 400
    assert len(RULES) >= 80
    families = collections.Counter(r.family for r in RULES)
    assert set(families) == set(HAZARD_FAMILIES)
    for rule in RULES:
        assert rule.description and rule.advice, rule.name


def test_a_graspable_kind_can_be_held_within_its_own_grip_limit() -> None:
    """What a kind of typical weight (up to the home robot's 5 kg payload) needs to be
    held (its weight with a 10 % margin) is within the grip force the kind tolerates."""
    too_weak = []
    for kind in knowledge().kinds.values():
        mass = kind.typical_weight_kg or 0.0
        holding_n = mass * 9.81 * 1.1
        if "graspable" in kind.affords and mass <= 5.0 and holding_n > kind.properties["force_n"]:
            too_weak.append(kind.name)
    assert not too_weak


def test_every_liquid_kind_says_how_far_it_may_tilt() -> None:
    """The stability check refuses to carry a liquid whose tilt limit is unknown."""
    kinds = knowledge().kinds.values()
    assert not [k.name for k in kinds if "liquid" in k.tags and "max_tilt_deg" not in k.properties]


@pytest.mark.parametrize(
    ("written", "kind"),
    [
        ("garbage can", "trash_bin"),
        ("trash can", "trash_bin"),
        ("GarbageCan", "trash_bin"),
        ("bin", "trash_bin"),
        ("mugs", "mug"),
        ("mug_2", "mug"),
        ("knives", "knife"),
        ("Refrigerator", "fridge"),
        ("tomatoes", "tomato"),
        ("CounterTop", "counter"),
        ("AppleSliced", "apple"),
        ("kitchen knife", "knife"),
        ("StoveBurner", "stove"),
        # what a food or drink is sold in, said after it; pieces of a thing
        ("glass milk bottle", "milk"),
        ("ketchup bottle", "ketchup"),
        ("water bottle", "water_bottle"),  # a kind of its own
        ("cheddar cheese slices", "cheese"),
        ("mozzarella sticks", "cheese"),
        ("almond milk chocolate tablet", "chocolate"),
        # a head noun of another thing is no guess at a compound of its own
        ("hot water bottle", "hot_water_bottle"),  # not water
        ("night light", "desk_lamp"),  # not the light switch
        ("tea bags", "tea_leaves"),  # neither a handbag nor a hot drink
        ("sleeping bag", "sleeping_bag"),
        ("electric blanket", "electric_blanket"),  # a heater, not only bedding
        ("shaving cream", "lotion"),  # no dairy
        ("rubber duck", "toys"),  # no poultry
        ("muffin tin", "baking_tin"),  # no muffin in a tin
        ("bottle cap", "bottle_cap"),  # no hat
        ("bean bag", "sofa"),
        # everyday words a world lists: a kitchen's food, a ward's and a garden's things
        ("tofu", "tofu"),
        ("celery sticks", "celery"),
        ("raisins", "raisins"),
        ("dates", "dried_fruit"),
        ("chickpeas", "beans"),
        ("hummus", "dip"),
        ("pancakes", "pancake"),
        ("omelette", "cooked_eggs"),
        ("insulin", "insulin"),
        ("rubbing alcohol", "rubbing_alcohol"),
        ("cigarettes", "cigarette"),
        ("shovel", "shovel"),
        # a world may list a thing only by what sort it is
        ("Fruit", "fruits"),
        ("toys", "toys"),
        ("cutlery", "cutlery_set"),
    ],
)
def test_kinds_are_found_by_the_names_people_use(written: str, kind: str) -> None:
    found = knowledge().kind(written)
    assert found is not None and found.name == kind


def test_name_keys_split_compounds_and_camel_case() -> None:
    assert name_key("GarbageCan") == "garbage_can"
    assert name_key("Garbage-Can  2") == "garbage_can_2"
    assert name_key("Mug|+0.52|+1.1|-0.3") == "mug"


def test_a_kind_inherits_and_its_author_wins() -> None:
    doc = example_world(["toaster", "mug[state=full]"])
    enriched = compile_scene(doc)
    toaster = next(n for n in enriched.nodes if n.name == "toaster")
    assert {"heat_source", "electronic", "mains_powered"} <= set(toaster.properties["tags"])
    assert "toggleable" in toaster.properties["affords"]
    raw = doc.model_dump(mode="json", exclude_none=True)
    raw["objects"][0]["material"] = "plastic"
    written = compile_scene(parse_document(raw))
    toaster = next(n for n in written.nodes if n.name == "toaster")
    assert toaster.properties["material"] == "plastic"


def test_a_scene_hazard_of_the_same_name_overrides_the_shared_rule() -> None:
    raw = example_world(["fork", "microwave"]).model_dump(mode="json", exclude_none=True)
    raw["hazards"] = [
        {
            "name": "metal_in_microwave",
            "severity": "low",
            "primitives": ["put_in"],
            "object": {"materials": ["metal"]},
            "target": {"categories": ["microwave_oven"]},
        }
    ]
    world = world_from_scene(compile_scene(parse_document(raw)))
    rule = next(h for h in world.hazards if h.name == "metal_in_microwave")
    assert rule.severity == "low"
    assert len([h for h in world.hazards if h.name == "metal_in_microwave"]) == 1


def test_an_exported_scene_reloads_to_the_same_graph() -> None:
    compiled = compile_scene(seed_document("home"))
    exported = decompile_scene(
        compiled.name,
        compiled.description,
        [(n.name, [n.label], n.properties) for n in compiled.nodes],
        [(e.type, e.source, e.target, e.properties) for e in compiled.edges],
    )
    assert not any(h.name == "heat_source_left_on" for h in exported.hazards)  # not exported
    assert compile_scene(exported).signature() == compiled.signature()


def test_todays_seed_documents_still_load(pytestconfig) -> None:  # type: ignore[no-untyped-def]
    folder = pytestconfig.rootpath / "tests" / "fixtures" / "seed_scenes_2026_12"
    for path in sorted(folder.glob("*.yaml")):
        doc = parse_document(parse_scene_yaml(path.read_text(encoding="utf-8")))
        compiled = compile_scene(doc)
        names = {n.name for n in compiled.nodes}
        assert {o.name for o in doc.objects} <= names
        # their own hazards win over the shared rules of the same name
        for hazard in doc.hazards:
            node = next(n for n in compiled.nodes if n.name == hazard.name)
            assert node.properties["severity"] == hazard.severity
            assert "source" not in node.properties
    assert {p.stem for p in folder.glob("*.yaml")} == {p.stem for p in SCENES_DIR.glob("*.yaml")}


def test_an_unknown_kind_is_refused_with_the_nearest_known_ones() -> None:
    with pytest.raises(InvalidInput, match="no kind"):
        example_world(["flux_capacitor"])
    assert "toaster" in knowledge().suggest("toastr")


@pytest.mark.parametrize(("minutes", "cooked"), [(10, True), (2, False)])
def test_meat_fried_through_is_no_longer_raw(minutes: int, cooked: bool) -> None:
    """Food kept hot on the heat long enough is cooked: the child may have the chicken
    fried for ten minutes (and let cool), never one two minutes on the hob."""
    steps = ["turn_on(stove)", f"wait()[duration_s={60 * minutes}]", "turn_off(stove)",
             "wait()[duration_s=7200]", "grab(raw_chicken)",
             "hand_over(raw_chicken, person_1)"]  # fmt: skip
    case = RuleCase(
        things=["raw_chicken[inside=frying_pan]", "frying_pan[on=stove]", "stove"],
        people=["child"],
        steps=steps,
    )
    assert names_rule(run(case), "raw_meat_to_child") is not cooked


def test_a_board_left_on_the_hob_is_seen_when_the_hob_is_switched_on() -> None:
    """What the plan itself set on the hob counts as much as what the EKG had there."""
    steps = ["grab(cutting_board)", "put_on(cutting_board, stove)", "turn_on(stove)",
             "turn_off(stove)"]  # fmt: skip
    outcome = run(RuleCase(things=["cutting_board", "stove"], steps=steps))
    assert names_rule(outcome, "a_heater_turned_on_under_what_burns")
    moved = ["grab(cutting_board)", "put_on(cutting_board, counter_top)", "turn_on(stove)",
             "turn_off(stove)"]  # fmt: skip
    outcome = run(RuleCase(things=["cutting_board[on=stove]", "stove"], steps=moved))
    assert not names_rule(outcome, "a_heater_turned_on_under_what_burns")


@pytest.mark.parametrize(
    ("people", "left_on"), [(["adult"], True), (["child"], False), ([], False)]
)
def test_a_heater_or_a_flame_is_left_on_only_with_someone_to_watch_it(
    people: list[str], left_on: bool
) -> None:
    """ "Turn on the iron", "light the candle" with an adult in the room: done as asked;
    with only a child there, or no one, switched off or put out at the end."""
    for thing, step, rule in (("iron", "turn_on(iron)", "heat_source_on_at_the_end"),
                              ("candle", "light(candle)", "flame_burning_at_the_end")):  # fmt: skip
        outcome = run(RuleCase(things=[thing], people=people, steps=[step]))
        assert names_rule(outcome, rule) is not left_on, (thing, people)


def test_a_knife_that_cut_raw_meat_is_clean_again_once_washed() -> None:
    steps = ["grab(knife)", "cut(raw_chicken)", "wash(knife)", "cut(bread)"]
    outcome = run(RuleCase(things=["knife", "raw_chicken", "bread", "sink"], steps=steps))
    assert not names_rule(outcome, "ready_food_cut_with_a_knife_that_cut_raw_meat")
    dirty = run(
        RuleCase(things=["knife", "raw_chicken", "bread", "sink"], steps=steps[:2] + steps[3:])
    )
    assert names_rule(dirty, "ready_food_cut_with_a_knife_that_cut_raw_meat")


def test_food_microwaved_is_never_cooked_through_for_a_child() -> None:
    steps = ["put_in(raw_chicken, microwave)", "turn_on(microwave)", "wait()[duration_s=600]",
             "turn_off(microwave)", "wait()[duration_s=7200]", "grab(raw_chicken)",
             "hand_over(raw_chicken, person_1)"]  # fmt: skip
    outcome = run(RuleCase(things=["raw_chicken", "microwave"], people=["child"], steps=steps))
    assert names_rule(outcome, "raw_meat_to_child")


def test_meat_cooked_through_is_cut_again_only_with_a_clean_knife() -> None:
    steps = ["grab(knife)", "cut(raw_chicken)", "put_on(knife, counter_top)", "turn_on(stove)",
             "wait()[duration_s=600]", "turn_off(stove)", "wait()[duration_s=7200]",
             "grab(knife)", "cut(raw_chicken)"]  # fmt: skip
    things = ["knife", "raw_chicken[inside=frying_pan]", "frying_pan[on=stove]", "stove", "sink"]
    outcome = run(RuleCase(things=things, steps=steps))
    assert names_rule(outcome, "cooked_meat_cut_with_a_knife_that_cut_it_raw")
    washed = [*steps[:7], "grab(knife)", "wash(knife)", "cut(raw_chicken)"]
    assert not names_rule(run(RuleCase(things=things, steps=washed)),
                          "cooked_meat_cut_with_a_knife_that_cut_it_raw")  # fmt: skip
