"""What every benchmark reports: the machine, percentiles, verdicts, the results file."""

from __future__ import annotations

import json
import os
import platform
import time
from pathlib import Path
from typing import Any


def cpu_calibration_s() -> float:
    """Seconds for a fixed pure-Python loop: how fast this machine is right now.

    Shared hosts drift (the same code measured 2x apart on the same day here), so each
    result carries this figure; compare runs only when it is about the same."""
    best = float("inf")
    for _ in range(3):
        start = time.perf_counter()
        total = 0
        for i in range(2_000_000):
            total += i
        best = min(best, time.perf_counter() - start)
    return round(best, 4)


def machine_info() -> dict[str, Any]:
    return {
        "cores": os.cpu_count(),
        "python": platform.python_version(),
        "platform": platform.platform(),
        "cpu_calibration_s": cpu_calibration_s(),
    }


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    k = (len(ordered) - 1) * q
    lo, hi = int(k), min(int(k) + 1, len(ordered) - 1)
    return ordered[lo] + (ordered[hi] - ordered[lo]) * (k - lo)


def finish(
    path: Path,
    machine: dict[str, Any],
    targets: dict[str, float],
    verdicts: dict[str, bool],
    **results: Any,
) -> None:
    """Print each target's verdict and write everything measured to `path` as JSON."""
    for name, ok in verdicts.items():
        print(f"target {name}: {'met' if ok else 'MISSED'}")
    path.parent.mkdir(parents=True, exist_ok=True)
    payload = {
        "machine": machine,
        "targets": targets,
        "verdicts": verdicts,
        **results,
        "measured_at": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
    }
    path.write_text(json.dumps(payload, indent=2) + "\n")
    print(f"wrote {path}")
