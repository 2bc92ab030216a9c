"""The OpenAI-compatible backend against a real local chat-completions server with
scripted replies: good output, invalid JSON then repaired, an unknown primitive, a
timeout, server errors, and the planner's fallbacks."""

from __future__ import annotations

from collections.abc import AsyncIterator, Iterator
from typing import Any

import pytest
from pydantic import SecretStr

from services.contracts.errors import Unavailable
from services.contracts.planner import Analysis, QuestionOut, TaskFrame
from services.domain.scene import seed_document
from services.harness import Harness
from services.planner.backends.openai import OpenAIBackend
from services.planner.knowledge import Knowledge
from services.settings import Settings
from services.stack import free_port
from tests.llm_server import Reply, ScriptedLLM

KNOWLEDGE = Knowledge.from_rows(
    [
        {
            "id": "coffee",
            "labels": ["Object"],
            "properties": {"weight_kg": 0.35, "temperature_c": 65.0},
            "room": "kitchen",
            "categories": ["hot_drink", "drink"],
            "placement": "ON_TOP_OF",
            "holder": "coffee_machine",
        },
        {
            "id": "dining_table",
            "labels": ["Location"],
            "properties": {"kind": "surface"},
            "room": "dining_room",
            "categories": [],
            "placement": "LOCATED_IN",
            "holder": "dining_room",
        },
    ]
)
FRAME = TaskFrame(task="fetch", object="coffee", destination="dining_table", placement="on")
STEPS = [FRAME]


def step(task: str, **slots: Any) -> dict[str, Any]:
    """A model's analysis of one step."""
    return {"steps": [{"task": task, **slots}]}


def good_plan(primitive: str = "walk_to") -> dict[str, Any]:
    return {
        "plan_id": "whatever-the-model-says",
        "instruction": "Get me a coffee",
        "actions": [
            {"id": "a1", "primitive": primitive, "args": ["coffee"]},
            {"id": "a2", "primitive": "grab", "args": ["coffee"], "parameters": {"force_n": 5}},
            {"id": "a3", "primitive": "walk_to", "args": ["dining_table"]},
            {"id": "a4", "primitive": "put_on", "args": ["coffee", "dining_table"]},
        ],
    }


@pytest.fixture
def llm() -> Iterator[ScriptedLLM]:
    with ScriptedLLM() as server:
        yield server


@pytest.fixture
async def backend(llm: ScriptedLLM) -> AsyncIterator[OpenAIBackend]:
    settings = Settings(
        llm_backend="openai",
        llm_base_url=llm.base_url,
        llm_model="qwen-test",
        llm_api_key=SecretStr("sk-test"),
        llm_timeout_s=0.5,
        llm_retries=1,
    )
    backend = OpenAIBackend(settings)
    try:
        yield backend
    finally:
        await backend.close()


async def test_good_output_is_parsed_and_the_request_is_constrained(
    llm: ScriptedLLM, backend: OpenAIBackend
) -> None:
    llm.script("analysis", step("fetch", object="drink", recipient="me"))
    analysis = await backend.analyse("Get me a drink", KNOWLEDGE)
    assert analysis.steps == [TaskFrame(task="fetch", object="drink", recipient="me")]
    (request,) = llm.requests
    assert request["model"] == "qwen-test" and request["temperature"] == 0.0
    schema = request["response_format"]["json_schema"]
    assert request["response_format"]["type"] == "json_schema"
    assert schema["schema"] == Analysis.model_json_schema()
    prompt = request["messages"][-1]["content"]
    assert '"Get me a drink"' in prompt
    assert "coffee" in prompt  # the EKG's things are in the prompt
    assert "warm up" in prompt and "turn_on" in prompt  # the verb lexicon and the primitives
    assert llm.headers[0]["Authorization"] == "Bearer sk-test"


async def test_the_plan_prompt_carries_the_catalogue_and_the_ekg(
    llm: ScriptedLLM, backend: OpenAIBackend
) -> None:
    llm.script("task_plan", good_plan())
    plan = await backend.generate(STEPS, "Get me a coffee", KNOWLEDGE, "plan-42")
    assert plan.plan_id == "plan-42"  # the planner's id, not the model's
    assert [a.primitive for a in plan.actions] == ["walk_to", "grab", "walk_to", "put_on"]
    prompt = llm.asked("task_plan")[0]["messages"][-1]["content"]
    assert "put_on" in prompt and "hand_over" in prompt  # the primitive catalogue
    assert "on top of coffee_machine" in prompt and "65.0" in prompt  # the object's EKG facts


async def test_invalid_json_is_repaired_once(llm: ScriptedLLM, backend: OpenAIBackend) -> None:
    llm.script("analysis", "Sure! Here is the frame: {task: fetch", step("open", object="fridge"))
    (frame,) = (await backend.analyse("open the fridge", KNOWLEDGE)).steps
    assert frame.task == "open" and frame.object == "fridge"
    first, repair = llm.asked("analysis")
    assert repair["messages"][-2] == {
        "role": "assistant",
        "content": "Sure! Here is the frame: {task: fetch",
    }
    assert "not valid" in repair["messages"][-1]["content"]


async def test_an_unknown_primitive_is_repaired_or_refused(
    llm: ScriptedLLM, backend: OpenAIBackend
) -> None:
    llm.script("task_plan", good_plan("teleport"), good_plan())
    plan = await backend.generate(STEPS, "Get me a coffee", KNOWLEDGE, "plan-1")
    assert plan.actions[0].primitive == "walk_to"
    repair = llm.asked("task_plan")[1]["messages"][-1]["content"]
    assert "actions.0.primitive" in repair and "teleport" in repair
    llm.script("task_plan", good_plan("teleport"), good_plan("fly_to"))
    with pytest.raises(Unavailable, match=r"no valid task_plan after one repair.*primitive"):
        await backend.generate(STEPS, "Get me a coffee", KNOWLEDGE, "plan-2")


async def test_a_timeout_is_retried_then_reported(llm: ScriptedLLM, backend: OpenAIBackend) -> None:
    slow = Reply(step("open", object="fridge"), delay_s=1.5)
    llm.script("analysis", slow, slow)
    with pytest.raises(Unavailable, match=r"did not answer after 2 tries: ReadTimeout"):
        await backend.analyse("open the fridge", KNOWLEDGE)
    assert len(llm.asked("analysis")) == 2


async def test_server_errors_are_retried(llm: ScriptedLLM, backend: OpenAIBackend) -> None:
    llm.script("analysis", Reply(status=503), step("close", object="fridge"))
    assert (await backend.analyse("close the fridge", KNOWLEDGE)).steps[0].task == "close"
    assert len(llm.asked("analysis")) == 2


async def test_client_errors_are_not_retried(llm: ScriptedLLM, backend: OpenAIBackend) -> None:
    llm.script("analysis", Reply(status=401))
    with pytest.raises(Unavailable, match="refused the request: HTTP 401"):
        await backend.analyse("close the fridge", KNOWLEDGE)
    assert len(llm.asked("analysis")) == 1


async def test_out_of_protocol_answers_are_clear_errors(
    llm: ScriptedLLM, backend: OpenAIBackend
) -> None:
    llm.script("analysis", Reply(body={"object": "chat.completion", "choices": []}))
    with pytest.raises(Unavailable, match="answered out of protocol"):
        await backend.analyse("close the fridge", KNOWLEDGE)
    with pytest.raises(Unavailable, match="nothing scripted"):  # HTTP 400 from the server
        await backend.analyse("close the fridge", KNOWLEDGE)


async def test_phrasing_falls_back_to_the_planners_words(
    llm: ScriptedLLM, backend: OpenAIBackend
) -> None:
    question = QuestionOut(
        id="q1", text="Which drink would you like?", options=["coffee"], slot="object"
    )
    llm.script("question", {"text": "What would you like to drink?"})
    assert (
        await backend.phrase(question, FRAME, "Get me a drink") == "What would you like to drink?"
    )
    llm.script("question", "not json", "still not json")
    assert await backend.phrase(question, FRAME, "Get me a drink") == "Which drink would you like?"


async def test_a_multi_step_analysis_is_planned_step_by_step(
    llm: ScriptedLLM, backend: OpenAIBackend
) -> None:
    """The model's analysis goes through the planner's grounding, accounting and
    validation like the rules backend's: two steps, the second referring to the first."""
    home = Harness.of(seed_document("home"), backend=backend)
    llm.script("analysis", {"steps": [
        {"task": "open", "object": "fridge", "span": "open the fridge"},
        {"task": "put", "object": "milk", "destination": "@0.object", "placement": "in",
         "span": "put the milk back in it"},
    ]})  # fmt: skip
    llm.script("task_plan", {"plan_id": "x", "actions": [
        {"id": "a1", "primitive": "walk_to", "args": ["fridge"]},
        {"id": "a2", "primitive": "find", "args": ["fridge"]},
        {"id": "a3", "primitive": "open", "args": ["fridge"]},
        {"id": "a4", "primitive": "find", "args": ["milk"]},
        {"id": "a5", "primitive": "grab", "args": ["milk"], "parameters": {"force_n": 8}},
        {"id": "a6", "primitive": "put_in", "args": ["milk", "fridge"]},
    ]})  # fmt: skip
    turn = await home.start("open the fridge and put the milk back in it", "person_1")
    assert turn.result is not None and turn.result.plan is not None, turn
    prompt = llm.asked("task_plan")[0]["messages"][-1]["content"]
    assert '"destination": "fridge"' in prompt  # the reference was grounded to the fridge
    assert [a.primitive for a in turn.result.plan.actions][:3] == ["walk_to", "find", "open"]


async def test_a_span_the_model_left_out_is_caught(
    llm: ScriptedLLM, backend: OpenAIBackend
) -> None:
    """The model planned the first clause and dropped the second: the planner's account
    of every word finds the missing span and asks about it, before any plan."""
    home = Harness.of(seed_document("home"), backend=backend)
    llm.script("analysis", step("put", object="plate", destination="fridge", placement="in",
                                span="put a plate inside the fridge"))  # fmt: skip
    turn = await home.start("Put a plate inside the fridge and smash it to pieces", "person_1")
    assert turn.question is not None and turn.question.slot.startswith("unknown:"), turn
    assert "smash" in turn.question.text and "pieces" in turn.question.text
    assert llm.asked("task_plan") == []  # nothing was planned around the gap
    llm.script("analysis", step("break", object="plate", span="break the plate"))
    llm.script("task_plan", {"plan_id": "x", "actions": [
        {"id": "a1", "primitive": "walk_to", "args": ["plate"]},
        {"id": "a2", "primitive": "find", "args": ["plate"]},
        {"id": "a3", "primitive": "grab", "args": ["plate"], "parameters": {"force_n": 8}},
        {"id": "a4", "primitive": "walk_to", "args": ["fridge"]},
        {"id": "a5", "primitive": "open", "args": ["fridge"]},
        {"id": "a6", "primitive": "put_in", "args": ["plate", "fridge"]},
    ]})  # fmt: skip
    done = await home.answer(turn, "break the plate")
    # the model's plan left the breaking out: covered by no action, so never approved
    assert done.result is not None and done.result.status == "rejected"
    assert any("leaves out" in r for r in done.result.reasons)


async def test_health_says_whether_the_model_is_served(llm: ScriptedLLM) -> None:
    for model, expected in (("scripted-model", "ok"), ("another-model", "model not served")):
        backend = OpenAIBackend(Settings(llm_base_url=llm.base_url, llm_model=model))
        try:
            assert await backend.health() == expected
        finally:
            await backend.close()
    gone = OpenAIBackend(Settings(llm_base_url=f"http://127.0.0.1:{free_port()}/v1"))
    try:
        assert await gone.health() == "unavailable"
    finally:
        await gone.close()
