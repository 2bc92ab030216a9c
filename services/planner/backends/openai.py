"""The OpenAI-compatible backend: any chat-completions server, vLLM first.

The ERCP prompts are the Jinja2 templates of `prompts/` (analysis, clarification
question, plan). Answers are constrained by the JSON Schema of the model they must
fill (`response_format: json_schema`, which vLLM turns into guided decoding); the
reply is parsed and validated, one repair round trip is made with the errors when it
does not validate, and then the planner gives up with a clear error (503: the model
is a dependency that failed, and nothing unsafe was planned).
"""

from __future__ import annotations

import asyncio
from typing import Any, TypeVar

import httpx
import jinja2
import structlog
from pydantic import BaseModel, ValidationError

from services.contracts.errors import Unavailable
from services.contracts.plan import PlanConstraint, TaskPlan
from services.contracts.planner import Analysis, QuestionOut, TaskFrame
from services.domain.primitives import catalogue
from services.http.auth import bearer
from services.planner.backends.base import PlannerBackend
from services.planner.knowledge import Knowledge
from services.planner.language import lexicon
from services.settings import REPO_ROOT, PlannerSettings

log = structlog.get_logger(__name__)
PROMPTS = REPO_ROOT / "prompts"
M = TypeVar("M", bound=BaseModel)
SYSTEM = "You are a careful robot task planner. You answer with JSON only."


class Phrasing(BaseModel):
    text: str


class OpenAIBackend(PlannerBackend):
    name = "openai"

    def __init__(
        self, settings: PlannerSettings, transport: httpx.AsyncBaseTransport | None = None
    ) -> None:
        key = settings.llm_api_key
        headers = bearer(key.get_secret_value() if key is not None else None)
        self.settings = settings
        self.base_url = settings.llm_base_url.rstrip("/")
        self._http = httpx.AsyncClient(
            base_url=self.base_url,
            headers=headers,
            timeout=settings.llm_timeout_s,
            transport=transport,
        )
        self._templates = jinja2.Environment(
            loader=jinja2.FileSystemLoader(PROMPTS),
            autoescape=False,
            undefined=jinja2.StrictUndefined,
            keep_trailing_newline=True,
        )

    async def close(self) -> None:
        await self._http.aclose()

    async def health(self) -> str:
        """The server answers `GET /models` and serves the configured model."""
        try:
            response = await self._http.get(
                "/models", timeout=min(self.settings.llm_timeout_s, 3.0)
            )
            served = {m.get("id") for m in response.json().get("data", [])}
        except (httpx.HTTPError, ValueError, AttributeError):
            return "unavailable"
        if response.status_code != 200:
            return "unavailable"
        return "ok" if self.settings.llm_model in served else "model not served"

    # --- the protocol ------------------------------------------------------------------

    async def _complete(
        self, messages: list[dict[str, str]], schema_name: str, schema: dict[str, Any]
    ) -> str:
        body = {
            "model": self.settings.llm_model,
            "messages": messages,
            "temperature": self.settings.llm_temperature,
            "response_format": {
                "type": "json_schema",
                "json_schema": {"name": schema_name, "schema": schema, "strict": False},
            },
        }
        last: Exception | None = None
        for attempt in range(self.settings.llm_retries + 1):
            try:
                response = await self._http.post("/chat/completions", json=body)
                if response.status_code >= 500 or response.status_code == 429:
                    raise httpx.HTTPStatusError(
                        f"HTTP {response.status_code}", request=response.request, response=response
                    )
                if response.status_code >= 400:  # our request is wrong: retrying will not help
                    raise Unavailable(
                        f"the language model at {self.base_url} refused the request: "
                        f"HTTP {response.status_code} {response.text[:300]}"
                    )
                content = response.json()["choices"][0]["message"]["content"]
                if not isinstance(content, str):
                    raise ValueError("the answer has no text content")
                return content
            except (httpx.TimeoutException, httpx.TransportError, httpx.HTTPStatusError) as exc:
                last = exc
                log.warning("llm_retry", attempt=attempt, error=repr(exc))
                if attempt < self.settings.llm_retries:
                    await asyncio.sleep(min(0.2 * 2**attempt, 2.0))
            except (KeyError, IndexError, TypeError, ValueError) as exc:
                raise Unavailable(
                    f"the language model at {self.base_url} answered out of protocol: {exc}"
                ) from exc
        raise Unavailable(
            f"the language model at {self.base_url} did not answer after "
            f"{self.settings.llm_retries + 1} tries: {type(last).__name__}: {last}"
        )

    async def ask(self, prompt: str, model: type[M], schema_name: str) -> M:
        """One answer of `model`'s shape; one repair round trip on invalid output."""
        schema = model.model_json_schema()
        messages = [{"role": "system", "content": SYSTEM}, {"role": "user", "content": prompt}]
        content = await self._complete(messages, schema_name, schema)
        try:
            return model.model_validate_json(content)
        except ValidationError as first:
            problems = _describe(first)
        messages += [
            {"role": "assistant", "content": content},
            {
                "role": "user",
                "content": f"That answer is not valid: {problems}. Answer again with one JSON "
                "object that matches the schema.",
            },
        ]
        content = await self._complete(messages, schema_name, schema)
        try:
            return model.model_validate_json(content)
        except ValidationError as second:
            raise Unavailable(
                f"the language model at {self.base_url} gave no valid {schema_name} after one "
                f"repair: {_describe(second)}"
            ) from second

    # --- ERCP ----------------------------------------------------------------------------

    async def analyse(self, instruction: str, knowledge: Knowledge) -> Analysis:
        """The same analysis as the rules backend's, under the same schema; the planner
        holds it to the same account of every span."""
        known = sorted(n for n, t in knowledge.things.items() if "Object" in t.labels)[:60]
        lex = lexicon()
        families: dict[str, list[str]] = {}
        for words, family in lex.verbs.phrases.items():
            families.setdefault(family, []).append(" ".join(words))
        prompt = self._templates.get_template("analysis.j2").render(
            instruction=instruction,
            known=known,
            families=families,
            primitives=sorted(catalogue().primitives),
        )
        return await self.ask(prompt, Analysis, "analysis")

    async def phrase(self, question: QuestionOut, frame: TaskFrame, instruction: str) -> str:
        prompt = self._templates.get_template("clarification.j2").render(
            instruction=instruction,
            slot=question.slot,
            question=question.text,
            options=question.options,
        )
        try:
            return (await self.ask(prompt, Phrasing, "question")).text
        except Unavailable as exc:  # wording is cosmetic: keep the planner's own
            log.warning("llm_phrasing_failed", error=exc.message)
            return question.text

    async def generate(
        self,
        steps: list[TaskFrame],
        instruction: str,
        knowledge: Knowledge,
        plan_id: str,
        constraints: list[PlanConstraint] | None = None,
    ) -> TaskPlan:
        names: set[str] = set()
        for frame in steps:
            names |= {
                v
                for v in (
                    frame.object,
                    frame.source,
                    frame.destination,
                    frame.recipient,
                    frame.instrument,
                )
                if v
            } | set(frame.items)
        things = [
            {
                "name": t.name,
                "labels": list(t.labels),
                "room": t.room,
                "placed": f"{t.placement.lower().replace('_', ' ')} {t.placed}"
                if t.placement and t.placed
                else None,
                "props": {
                    k: v for k, v in t.props.items() if not isinstance(v, list) or len(v) < 10
                },
            }
            for n in sorted(names)
            if (t := knowledge.things.get(n))
        ]
        robots = [t for t in knowledge.things.values() if "Robot" in t.labels]
        primitives = [
            {"name": p.name, "args": list(p.args), "description": p.description, "pre": list(p.pre)}
            for p in catalogue().primitives.values()
        ]
        prompt = self._templates.get_template("plan.j2").render(
            instruction=instruction,
            steps=[f.model_dump(exclude_defaults=True, exclude={"span"}) for f in steps],
            constraints=[c.model_dump(mode="json", exclude_none=True) for c in constraints or []],
            things=things,
            robot=robots[0].props if robots else {},
            primitives=primitives,
            plan_id=plan_id,
        )
        plan = await self.ask(prompt, TaskPlan, "task_plan")
        return plan.model_copy(update={"plan_id": plan_id})


def _describe(error: ValidationError) -> str:
    parts = []
    for item in error.errors(include_url=False)[:5]:
        where = ".".join(str(p) for p in item["loc"]) or "<root>"
        parts.append(f"{where}: {item['msg']}")
    return "; ".join(parts)
