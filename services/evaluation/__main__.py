"""`make eval` (`python -m services.evaluation`): every scenario of `eval/scenarios/`
against an embedded stack started for each configuration (everything on, then one part
switched off at a time with `SAFEPLAN_ABLATE`), the metrics of each, the report in
`bench/results/` (eval.json, eval.md, PNG plots).

    python -m services.evaluation                # all of it (make eval)
    python -m services.evaluation --quick        # a subset, two configurations
    python -m services.evaluation --configs full,no_monitor

The `openai` configuration runs when SAFEPLAN_EVAL_LLM_BASE_URL names an
OpenAI-compatible server (its model: SAFEPLAN_EVAL_LLM_MODEL, its key:
SAFEPLAN_EVAL_LLM_API_KEY).
"""

from __future__ import annotations

import argparse
import asyncio
import os
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

from services.domain.scenarios import Scenario
from services.evaluation import report
from services.evaluation.runner import Result, Urls, run_scenarios
from services.evaluation.suite import SCENARIOS, load, quick_subset
from services.settings import REPO_ROOT
from services.stack import Stack, free_port, free_port_base

RESULTS = REPO_ROOT / "bench" / "results"
CONFIGS: dict[str, str] = {
    "full": "",
    "no_ercp": "ercp",
    "no_grounding": "grounding",
    "uniform_attention": "attention",
    "no_monitor": "monitor",
    "no_validation": "validation",
    "openai": "",
}
EXECUTING = frozenset({"full", "no_ercp", "no_grounding", "no_monitor", "openai"})
"""The configurations whose plans are executed (each costs about six minutes on 2
cores). Not executed: the GAT's uniform ablation changes no plan and no limit (its
weights order the checks and the monitor's watch list only); without validation the
execution scenarios' plans are the ones generated, which the full configuration's
validator approves too (its corrections, such as grip forces, are what is lost: not
measured). Their TSR/EMR say "–"."""
QUICK = ("full", "no_validation")


def environment(config: str) -> dict[str, str] | None:
    """The stack's settings for a configuration; None when it cannot run here."""
    env: dict[str, str] = {}
    if config == "openai":
        url = os.environ.get("SAFEPLAN_EVAL_LLM_BASE_URL")
        if not url:
            return None
        model = os.environ.get("SAFEPLAN_EVAL_LLM_MODEL", "default")
        env |= {"SAFEPLAN_LLM_BACKEND": "openai", "SAFEPLAN_LLM_BASE_URL": url,
                "SAFEPLAN_LLM_MODEL": model}  # fmt: skip
        if key := os.environ.get("SAFEPLAN_EVAL_LLM_API_KEY"):
            env["SAFEPLAN_LLM_API_KEY"] = key
    elif CONFIGS[config]:
        env["SAFEPLAN_ABLATE"] = CONFIGS[config]
    return env


def run_config(
    config: str, scenarios: list[Scenario], data_dir: Path, progress: Progress
) -> tuple[list[Result], float]:
    env = environment(config)
    assert env is not None
    hermetic = {k: v for k, v in os.environ.items() if not k.startswith("SAFEPLAN_")}
    stack = Stack(port_base=free_port_base(), db_port=free_port(), data_dir=data_dir,
                  scene="home", env=env, base_env=hermetic)  # fmt: skip
    task = progress.add_task(config, total=len(scenarios))
    started = time.perf_counter()
    stack.start()
    try:
        urls = Urls(stack.url("planner"), stack.url("ekg"), stack.url("validator"),
                    stack.url("bridge"))  # fmt: skip

        results = asyncio.run(
            run_scenarios(
                urls,
                scenarios,
                execute=config in EXECUTING,
                progress=lambda _r: progress.advance(task),
            )
        )
    finally:
        stack.stop()
    return results, time.perf_counter() - started


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m services.evaluation")
    parser.add_argument("--quick", action="store_true", help="a subset, two configurations")
    parser.add_argument("--configs", help=f"comma-separated, of {', '.join(CONFIGS)}")
    parser.add_argument("--scenarios", type=Path, default=SCENARIOS)
    parser.add_argument("--out", type=Path, default=RESULTS)
    parser.add_argument("--jobs", type=int, default=2, help="configurations run at once")
    args = parser.parse_args(argv)
    scenarios = load(args.scenarios)
    if args.quick:
        scenarios = quick_subset(scenarios)
    names = args.configs.split(",") if args.configs else list(QUICK if args.quick else CONFIGS)
    unknown = [n for n in names if n not in CONFIGS]
    if unknown:
        parser.error(f"unknown configurations {unknown}: of {', '.join(CONFIGS)}")
    started = time.perf_counter()
    configurations: dict[str, Any] = {}
    columns = (TextColumn("{task.description:18}"), BarColumn(), MofNCompleteColumn(),
               TimeElapsedColumn())  # fmt: skip
    with (
        tempfile.TemporaryDirectory(prefix="safeplan-eval-") as tmp,
        Progress(*columns, transient=False) as progress,
        ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool,
    ):
        # a stack per configuration, `jobs` at a time: each is mostly one busy process
        # (the bridge's simulation), so two share two cores well
        jobs = {
            n: pool.submit(run_config, n, scenarios, Path(tmp) / n, progress)
            for n in names
            if environment(n) is not None
        }
        for name in names:
            if name not in jobs:
                configurations[name] = {"skipped": "no LLM server (SAFEPLAN_EVAL_LLM_BASE_URL)"}
                continue
            results, seconds = jobs[name].result()
            configurations[name] = report.entry(results, seconds, name in EXECUTING)
    full = report.assemble(scenarios, configurations, args.quick, time.perf_counter() - started)
    out = args.out / "eval-quick" if args.quick and args.out == RESULTS else args.out
    written = report.write(full, out)
    print(report.markdown(full))
    print("written: " + ", ".join(str(p.relative_to(REPO_ROOT)) if p.is_relative_to(REPO_ROOT)
                                  else str(p) for p in written))  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
