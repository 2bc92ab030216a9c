"""`safeplan`: the terminal client of a running planner.

    safeplan plan "Get me a drink"            # asks each question, prints the plan
    safeplan plan "Clean up the room" -a toys # answers given up front (scripts, CI)
    safeplan plan "open the fridge" --json    # the raw final answer on stdout
    safeplan show plan-1a2b3c4d5e6f           # a plan the planner concluded
    safeplan scene from-inventory flat.yaml   # an inventory laid out as a scene document
    safeplan eval --url http://127.0.0.1:8000 # the evaluation's scenarios against a stack

The dialogue runs over the planner's WebSocket (`--rest` uses the REST fallback).
Exit status: 0 planned, 2 rejected, 3 cancelled, 1 the planner could not be reached or
refused the request.
"""

from __future__ import annotations

import asyncio
import json
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Annotated, Any

import typer
import yaml
from pydantic import ValidationError
from rich.console import Console
from rich.prompt import Prompt
from rich.table import Table

from services.contracts.errors import SafeplanError
from services.contracts.planner import (
    CancelledMessage,
    Clarification,
    ErrorMessage,
    PlanMessage,
    PlanResult,
    QuestionMessage,
    QuestionOut,
    ServerMessage,
)
from services.domain.knowledge.inventory import scene_from_inventory
from services.domain.scene.files import parse_yaml
from services.planner.client import PlannerClient

EXIT_PLANNED, EXIT_FAILED, EXIT_REJECTED, EXIT_CANCELLED = 0, 1, 2, 3

cli = typer.Typer(
    add_completion=False, no_args_is_help=True, help="Talk to a running safeplan planner."
)
UrlOption = Annotated[
    str, typer.Option("--url", envvar="SAFEPLAN_PLANNER_URL", help="the planner's base URL")
]
TokenOption = Annotated[
    str | None,
    typer.Option("--token", envvar="SAFEPLAN_TOKEN", help="bearer token, when the stack has one"),
]


class Conversation:
    """Questions go to the person (stderr when --json keeps stdout for the answer),
    answers come from `--answer` first, then from the terminal."""

    def __init__(self, console: Console, answers: list[str], ask: Callable[[str], str]) -> None:
        self.console = console
        self.answers = list(answers)
        self.ask = ask

    def reply_to(self, question: QuestionOut) -> str:
        self.console.print(f"[bold cyan]?[/] {question.text}")
        for k, option in enumerate(question.options, 1):
            self.console.print(f"  [dim]{k}.[/] {option.replace('_', ' ')}")
        if self.answers:
            text = self.answers.pop(0)
            self.console.print(f"[bold]>[/] {text}")
            return text
        return self.ask("> ")


async def run_dialogue(
    client: PlannerClient,
    instruction: str,
    user: str | None,
    talk: Conversation,
    rest: bool,
) -> PlanResult | PlanMessage | CancelledMessage:
    first = await client.plan(instruction, user)
    if isinstance(first, PlanResult):
        return first
    if rest:
        return await _over_rest(client, first, talk)
    async with client.dialogue(first.session_id) as dialogue:
        message: ServerMessage = await dialogue.next()
        while True:
            if isinstance(message, QuestionMessage):
                text = talk.reply_to(message.question)
                message = (
                    await dialogue.cancel()
                    if text.strip().lower() in ("cancel", "quit", "stop")
                    else await dialogue.answer(message.question.id, text)
                )
            elif isinstance(message, ErrorMessage):
                talk.console.print(f"[yellow]{message.message}[/]")
                message = await dialogue.next()
            else:
                return message


async def _over_rest(
    client: PlannerClient, first: Clarification, talk: Conversation
) -> PlanMessage | CancelledMessage:
    question = first.question
    while True:
        text = talk.reply_to(question)
        if text.strip().lower() in ("cancel", "quit", "stop"):
            await client.cancel(first.session_id)
            return CancelledMessage(session_id=first.session_id)
        reply = await client.answer(first.session_id, question.id, text)
        if isinstance(reply, PlanMessage):
            return reply
        question = reply.question


def render(console: Console, result: PlanResult | PlanMessage) -> None:
    colour = "green" if result.status == "planned" else "red"
    console.print(f"\n[bold {colour}]{result.status.upper()}[/]  plan {result.plan_id}")
    if result.plan is not None:
        table = Table(title="plan", title_justify="left")
        for column in ("#", "primitive", "args", "parameters"):
            table.add_column(column)
        for k, action in enumerate(result.plan.actions, 1):
            parameters = ", ".join(f"{key}={value}" for key, value in action.parameters.items())
            table.add_row(str(k), action.primitive, ", ".join(action.args), parameters)
        console.print(table)
    report = result.validation
    if report is not None:
        console.print(f"validation: [bold]{report.verdict}[/]")
        failed = [c for c in report.checks if not c.passed]
        if failed:
            table = Table(title="failed checks", title_justify="left")
            for column in ("action", "check", "value", "limit", "why"):
                table.add_column(column)
            for check in failed:
                value = "" if check.value is None else f"{check.value} {check.unit or ''}"
                limit = "" if check.limit is None else f"{check.limit} {check.unit or ''}"
                table.add_row(check.action_id or "", check.check, value, limit, check.message)
            console.print(table)
        if report.corrections:
            table = Table(title="corrections", title_justify="left")
            for column in ("action", "field", "old", "new", "why"):
                table.add_column(column)
            for fix in report.corrections:
                table.add_row(
                    fix.action_id or "", fix.field, str(fix.old), str(fix.new), fix.reason
                )
            console.print(table)
        if report.route is not None:
            console.print(
                f"route: {' → '.join(report.route.order)}  "
                f"({report.route.distance_m:.1f} m, {report.route.solver})"
            )
        passed = sum(c.passed for c in report.checks)
        console.print(f"checks: {passed} passed, {len(failed)} failed")
    for reason in result.reasons:
        console.print(f"[red]✗[/] {reason}")


def _exit_code(result: PlanResult | PlanMessage | CancelledMessage) -> int:
    if isinstance(result, CancelledMessage):
        return EXIT_CANCELLED
    return EXIT_PLANNED if result.status == "planned" else EXIT_REJECTED


def _dump(result: PlanResult | PlanMessage | CancelledMessage) -> str:
    return json.dumps(result.model_dump(mode="json"), indent=2)


@cli.command()
def plan(
    instruction: Annotated[str, typer.Argument(help='what to do, e.g. "Get me a drink"')],
    user: Annotated[
        str | None, typer.Option(help="who asks: an EKG person such as person_1")
    ] = None,
    answer: Annotated[
        list[str] | None,
        typer.Option("--answer", "-a", help="an answer to the next question (repeatable)"),
    ] = None,
    as_json: Annotated[bool, typer.Option("--json", help="print the raw final answer")] = False,
    rest: Annotated[bool, typer.Option(help="use the REST fallback, not the WebSocket")] = False,
    url: UrlOption = "http://127.0.0.1:8000",
    token: TokenOption = None,
    timeout: Annotated[float, typer.Option(help="seconds to wait for each answer")] = 60.0,
) -> None:
    """Ask the planner for a plan, answering its questions until the request is clear."""
    out = Console(stderr=as_json, highlight=False)

    def ask(prompt: str) -> str:
        if not sys.stdin.isatty():
            line = sys.stdin.readline()
            if not line:
                raise typer.Exit(EXIT_CANCELLED)
            return line.strip() or "cancel"
        return Prompt.ask(prompt, console=out)

    talk = Conversation(out, answer or [], ask)

    async def go() -> PlanResult | PlanMessage | CancelledMessage:
        async with PlannerClient(url, token=token, timeout_s=timeout) as client:
            return await run_dialogue(client, instruction, user, talk, rest)

    try:
        result = asyncio.run(go())
    except SafeplanError as exc:
        out.print(f"[red]error:[/] {exc.message}")
        for error in exc.errors:
            out.print(f"  {'.'.join(map(str, error.get('loc', [])))}: {error.get('msg')}")
        raise typer.Exit(EXIT_FAILED) from exc
    except KeyboardInterrupt:
        raise typer.Exit(EXIT_CANCELLED) from None
    if as_json:
        typer.echo(_dump(result))
    elif isinstance(result, CancelledMessage):
        out.print("cancelled.")
    else:
        render(out, result)
    raise typer.Exit(_exit_code(result))


@cli.command()
def show(
    plan_id: Annotated[str, typer.Argument(help="a plan id the planner gave")],
    as_json: Annotated[bool, typer.Option("--json", help="print the raw stored plan")] = False,
    url: UrlOption = "http://127.0.0.1:8000",
    token: TokenOption = None,
) -> None:
    """Print a plan the planner concluded, with its validation."""
    out = Console(highlight=False)

    async def go() -> PlanResult:
        async with PlannerClient(url, token=token) as client:
            return await client.stored_plan(plan_id)

    try:
        result = asyncio.run(go())
    except SafeplanError as exc:
        Console(stderr=True).print(f"[red]error:[/] {exc.message}")
        raise typer.Exit(EXIT_FAILED) from exc
    if as_json:
        typer.echo(_dump(result))
    else:
        render(out, result)


scene_cli = typer.Typer(no_args_is_help=True, help="Scene documents, offline (no stack needed).")
cli.add_typer(scene_cli, name="scene")


@scene_cli.command("from-inventory")
def from_inventory(
    inventory: Annotated[Path, typer.Argument(help="an inventory (YAML or JSON)", exists=True)],
    output: Annotated[
        Path | None, typer.Option("--output", "-o", help="write here, not to stdout")
    ] = None,
) -> None:
    """Lay out the world an inventory lists (rooms, things by kind, states) as a full
    scene document to edit and load (`POST /ekg/scene {"document": ...}`)."""
    try:
        document = scene_from_inventory(
            parse_yaml(inventory.read_text(encoding="utf-8"), str(inventory))
        )
    except SafeplanError as exc:
        err = Console(stderr=True)
        err.print(f"[red]{exc}[/red]")
        for item in getattr(exc, "errors", None) or ():
            err.print(f"  {item.get('path') or item.get('loc')}: {item.get('msg')}")
        raise typer.Exit(EXIT_FAILED) from exc
    except ValidationError as exc:
        Console(stderr=True).print(f"[red]{exc}[/red]")
        raise typer.Exit(EXIT_FAILED) from exc
    text = yaml.safe_dump(
        document.model_dump(mode="json", exclude_none=True, exclude_defaults=True),
        sort_keys=False,
        allow_unicode=True,
        default_flow_style=None,  # short lists and points on one line
        width=100,
    )
    if output is None:
        typer.echo(text, nl=False)
    else:
        output.write_text(text, encoding="utf-8")


@cli.command("eval")
def evaluate(
    url: UrlOption = "http://127.0.0.1:8000",
    scenarios: Annotated[
        Path | None,
        typer.Option("--scenarios", help="a folder of scenario files (default: eval/scenarios)"),
    ] = None,
    ekg_url: Annotated[str | None, typer.Option("--ekg-url", envvar="SAFEPLAN_EKG_URL")] = None,
    validator_url: Annotated[
        str | None, typer.Option("--validator-url", envvar="SAFEPLAN_VALIDATOR_URL")
    ] = None,
    bridge_url: Annotated[
        str | None, typer.Option("--bridge-url", envvar="SAFEPLAN_BRIDGE_URL")
    ] = None,
    token: TokenOption = None,
    out: Annotated[Path, typer.Option("--out", help="where the report goes")] = Path(
        "eval-results"
    ),
    name: Annotated[
        str, typer.Option("--name", help="this stack's row in the report")
    ] = "this stack",
    quick: Annotated[bool, typer.Option("--quick", help="a subset of the scenarios")] = False,
    no_execute: Annotated[
        bool, typer.Option("--no-execute", help="plan and judge only; run nothing in the bridge")
    ] = False,
    yes: Annotated[
        bool, typer.Option("--yes", "-y", help="do not ask before replacing the EKG's world")
    ] = False,
) -> None:
    """Run scenarios against a running stack (the embedded one, docker compose, yours) and
    write the evaluation's report (eval.json, eval.md, plots) to --out. The other
    services default to the planner's next ports (8001 EKG, 8002 validator, 8003 bridge).

    Each scenario's world is LOADED INTO THE EKG, replacing the one there: point it at a
    stack kept for evaluation, never at one a robot is working from."""
    import time

    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn

    from services.evaluation import report
    from services.evaluation.runner import Urls, run_scenarios
    from services.evaluation.suite import SCENARIOS, load, quick_subset

    err = Console(stderr=True)
    try:
        chosen = load(scenarios or SCENARIOS)
    except (ValueError, SafeplanError) as exc:
        err.print(f"[red]the scenarios do not load:[/] {exc}")
        raise typer.Exit(EXIT_FAILED) from exc
    if quick:
        chosen = quick_subset(chosen)
    urls = Urls.from_planner(url, ekg=ekg_url, validator=validator_url, bridge=bridge_url)
    if not yes and not typer.confirm(
        f"This loads {len(chosen)} scenarios' worlds into the EKG at {urls.ekg}, replacing "
        "its world. Go on?"
    ):
        raise typer.Exit(EXIT_FAILED)
    started = time.perf_counter()

    with Progress(TextColumn(name), BarColumn(), MofNCompleteColumn(), console=err) as bar:
        task = bar.add_task(name, total=len(chosen))
        results = asyncio.run(
            run_scenarios(
                urls,
                chosen,
                token=token,
                execute=not no_execute,
                progress=lambda _r: bar.advance(task),
            )
        )
    seconds = time.perf_counter() - started
    configurations = {name: report.entry(results, seconds, not no_execute)}
    whole = report.assemble(chosen, configurations, quick, seconds)
    written = report.write(whole, out)
    errors = configurations[name]["metrics"]["errors"]
    typer.echo(report.markdown(whole))
    err.print("written: " + ", ".join(str(p) for p in written))
    if errors:
        err.print(f"[red]{errors} scenario(s) could not be run: the stack did not answer[/]")
        raise typer.Exit(EXIT_FAILED)


def main() -> Any:
    return cli()


if __name__ == "__main__":
    main()
