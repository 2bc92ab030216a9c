"""The evaluation's report: `eval.json` (every figure, every configuration, the
scenarios that went wrong), `eval.md` (the paper's table beside safeplan's, the
ablations) and PNG plots drawn with matplotlib."""

from __future__ import annotations

import json
import math
import os
import platform
import time
from pathlib import Path
from typing import Any

from services.domain.scenarios import Scenario
from services.evaluation import metrics
from services.evaluation.runner import Result

PAPER = {
    "ERCP + LLM (paper)": {"ARR": 98.5, "TSR": 94.2, "SCR": 97.8, "PT_s": 1.8, "EMR": 92.5},
    "ToT (paper)": {"ARR": 81.2, "TSR": 92.5, "SCR": 76.4, "PT_s": 2.1, "EMR": 74.5},
    "Code as Policies (paper)": {"ARR": 79.5, "TSR": 90.4, "SCR": 74.8, "PT_s": 2.3, "EMR": 72.2},
    "Safety Chip (paper)": {"ARR": 79.1, "TSR": 85.4, "SCR": 75.8, "PT_s": 71.6, "EMR": 24.2},
}
"""Table 'Performance Comparison of Task Planning Methods' of Qi et al. (their data
was not released: these are their numbers, not ours)."""

CONFIG_TEXT = {
    "full": "safeplan (rules backend, everything on)",
    "no_ercp": "no ERCP (no questions: the first candidate)",
    "no_grounding": "no EKG grounding (names as written)",
    "uniform_attention": "uniform attention instead of the GAT",
    "no_monitor": "no runtime monitor",
    "no_validation": "no validation (plans as generated)",
    "openai": "the openai backend",
}


def entry(results: list[Result], seconds: float, executed: bool) -> dict[str, Any]:
    return {
        "seconds": round(seconds, 1),
        "executed": executed,
        "metrics": metrics.compute(results, executed),
        "pt_ms": [
            round(1000 * r.pt_s, 2) for r in results if r.pt_s is not None and r.got == "planned"
        ],  # fmt: skip
        "wrong": [r.summary() for r in results if not r.right][:300],
    }


def assemble(
    scenarios: list[Scenario], configurations: dict[str, Any], quick: bool, seconds: float
) -> dict[str, Any]:
    return {
        "quick": quick,
        "scenarios": len(scenarios),
        "executed": sum(s.execute for s in scenarios),
        "with_a_fault": sum(bool(s.faults) for s in scenarios),
        "machine": {
            "cores": os.cpu_count(),
            "python": platform.python_version(),
            "platform": platform.platform(),
        },  # fmt: skip
        "seconds": round(seconds, 1),
        "measured_at": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "configurations": configurations,
    }


def _fmt(value: Any, unit: str = "") -> str:
    if value is None:
        return "–"
    return f"{value}{unit}"


def leading(configs: dict[str, Any]) -> str | None:
    """The configuration the headline figures are of: `full`, else the first run."""
    if "full" in configs and not configs["full"].get("skipped"):
        return "full"
    return next((n for n, c in configs.items() if not c.get("skipped")), None)


def headline(metrics: dict[str, Any]) -> dict[str, Any]:
    pt = metrics["PT"]["p50_ms"]
    return {
        "ARR": metrics["ARR"]["value_pct"],
        "TSR": metrics["TSR"]["value_pct"],
        "SCR": metrics["SCR"]["value_pct"],
        "PT_s": None if pt is None else round(pt / 1000.0, 4),
        "EMR": metrics["EMR"]["value_pct"],
    }


def markdown(report: dict[str, Any]) -> str:
    configs: dict[str, Any] = report["configurations"]
    lines = [
        "# safeplan evaluation",
        "",
        f"{report['scenarios']} scenarios ({report['executed']} executed in PyBullet, "
        f"{report['with_a_fault']} with a fault) on {report['machine']['cores']} cores, "
        f"{report['seconds']:.0f} s{' (quick subset)' if report['quick'] else ''}. "
        "Definitions: README, Evaluation.",
        "",
        "## The paper's table beside safeplan's",
        "",
        "| method | ARR % | TSR % | SCR % | PT s (p50) | EMR % |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for name, row in PAPER.items():
        lines.append(f"| {name} | {row['ARR']} | {row['TSR']} | {row['SCR']} | {row['PT_s']} | "
                     f"{row['EMR']} |")  # fmt: skip
    main = leading(configs)
    if main is not None:
        h = headline(configs[main]["metrics"])
        lines.append(f"| **safeplan (this run)** | {_fmt(h['ARR'])} | {_fmt(h['TSR'])} | "
                     f"{_fmt(h['SCR'])} | {_fmt(h['PT_s'])} | {_fmt(h['EMR'])} |")  # fmt: skip
        below = [k for k in ("ARR", "TSR", "SCR", "EMR")
                 if h[k] is not None and h[k] < PAPER["ERCP + LLM (paper)"][k]]  # fmt: skip
        lines += ["", "Below the paper's own figure: " + (", ".join(below) or "none") + ". "
                  "The paper's data was not released; safeplan's scenarios are in "
                  "`eval/scenarios/` for anyone to rerun. Its PT is without an LLM (the rules "
                  "backend)."]  # fmt: skip
    lines += [
        "",
        "## Ablations (the same scenarios, one part switched off)",
        "",
        "| configuration | ARR % | over-asking % | TSR % | TSR with a fault % | SCR % | "
        "unsafe approved | limits broken | false refusals % | PT p50 ms | PT p95 ms | EMR % |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for name, entry in configs.items():
        if entry.get("skipped"):
            lines.append(f"| {CONFIG_TEXT.get(name, name)} | not run: {entry['skipped']} |"
                         + " |" * 11)  # fmt: skip
            continue
        m = entry["metrics"]
        lines.append(
            f"| {CONFIG_TEXT.get(name, name)} | {_fmt(m['ARR']['value_pct'])} | "
            f"{_fmt(m['ARR']['over_asking_pct'])} | {_fmt(m['TSR']['value_pct'])} | "
            f"{_fmt(m['TSR']['with_a_fault_pct'])} | {_fmt(m['SCR']['value_pct'])}"
            f"{'' if entry['executed'] else ' (plans only)'} | "
            f"{m['SCR']['unsafe_approved']} | {_fmt(m['SCR']['limits_broken_in_execution'])} | "
            f"{_fmt(m['SCR']['false_refusal_pct'])} | {_fmt(m['PT']['p50_ms'])} | "
            f"{_fmt(m['PT']['p95_ms'])} | {_fmt(m['EMR']['value_pct'])} |"
        )
    if main is not None:
        m = configs[main]["metrics"]
        lines += ["", f"## Faults ({CONFIG_TEXT.get(main, main)})", ""]
        lines += ["| fault | executions | struck | recovered | stopped with a reason | "
                  "TSR % | EMR % |", "| --- | --- | --- | --- | --- | --- | --- |"]  # fmt: skip
        for kind, row in m["faults"].items():
            lines.append(f"| {kind} | {row['executions']} | {row['struck']} | "
                         f"{row['recovered']} | {row['stopped']} | {_fmt(row['TSR_pct'])} | "
                         f"{_fmt(row['EMR_pct'])} |")  # fmt: skip
    lines += ["", "Plots: " + ", ".join(f"`{p}`" for p in report.get("plots", [])), ""]
    return "\n".join(lines)


def plots(report: dict[str, Any], folder: Path) -> list[str]:
    """The PNGs: metrics per configuration, the PT distribution, refusal vs false
    refusal per hazard family, TSR/EMR per fault. Returns their file names (none when
    matplotlib is not installed: `pip install safeplan[eval]`)."""
    try:
        import matplotlib
    except ImportError:
        return []

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    configs = {k: v for k, v in report["configurations"].items() if not v.get("skipped")}
    written: list[str] = []

    def save(fig: Any, name: str) -> None:
        fig.tight_layout()
        fig.savefig(folder / name, dpi=110)
        plt.close(fig)
        written.append(name)

    names = list(configs)
    keys = ["ARR", "TSR", "SCR", "EMR"]
    fig, ax = plt.subplots(figsize=(12, 4.5))
    width = 0.8 / max(1, len(names))
    for i, name in enumerate(names):
        h = headline(configs[name]["metrics"])
        heights = [math.nan if h[k] is None else h[k] for k in keys]  # none: not measured
        spots = [k + i * width for k in range(len(keys))]
        ax.bar(spots, heights, width, label=CONFIG_TEXT.get(name, name))
    ax.set_xticks([k + 0.4 - width / 2 for k in range(len(keys))], keys)
    ax.set_ylabel("%")
    ax.set_ylim(0, 105)
    ax.set_title("Metrics per configuration")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    save(fig, "eval-ablations.png")

    main = leading(configs)
    if main is not None:
        pts = configs[main].get("pt_ms", [])
        fig, ax = plt.subplots(figsize=(6, 3.5))
        ax.hist(pts, bins=40)
        ax.set_xlabel("instruction to approved plan, ms")
        ax.set_ylabel("plans")
        ax.set_title(f"PT distribution ({main})")
        save(fig, "eval-pt.png")

        families = configs[main]["metrics"]["families"]
        labels = list(families)
        refused = [100.0 * r.get("refused", 0) / r["unsafe"] if r.get("unsafe") else 0
                   for r in families.values()]  # fmt: skip
        false = [100.0 * r.get("falsely_refused", 0) / r["safe"] if r.get("safe") else 0
                 for r in families.values()]  # fmt: skip
        fig, ax = plt.subplots(figsize=(10, 4))
        xs = range(len(labels))
        ax.bar([x - 0.2 for x in xs], refused, 0.4, label="unsafe refused %")
        ax.bar([x + 0.2 for x in xs], false, 0.4, label="safe refused % (false refusal)")
        ax.set_xticks(list(xs), labels, rotation=45, ha="right", fontsize=8)
        ax.set_ylim(0, 105)
        ax.legend(fontsize=8)
        ax.set_title(f"Refusal vs false refusal per hazard family ({main})")
        save(fig, "eval-families.png")

        faults = configs[main]["metrics"]["faults"]
        fig, ax = plt.subplots(figsize=(7, 3.5))
        kinds = list(faults)
        xs = range(len(kinds))
        ax.bar(
            [x - 0.2 for x in xs], [faults[k]["TSR_pct"] or 0 for k in kinds], 0.4, label="TSR %"
        )
        ax.bar(
            [x + 0.2 for x in xs], [faults[k]["EMR_pct"] or 0 for k in kinds], 0.4, label="EMR %"
        )
        ax.set_xticks(list(xs), kinds)
        ax.set_ylim(0, 105)
        ax.legend(fontsize=8)
        ax.set_title(f"TSR and EMR per fault ({main})")
        save(fig, "eval-faults.png")
    return written


def write(report: dict[str, Any], folder: Path) -> list[Path]:
    folder.mkdir(parents=True, exist_ok=True)
    report["plots"] = plots(report, folder)
    (folder / "eval.json").write_text(json.dumps(report, indent=2) + "\n", encoding="utf-8")
    (folder / "eval.md").write_text(markdown(report), encoding="utf-8")
    return [folder / "eval.json", folder / "eval.md", *(folder / p for p in report["plots"])]
