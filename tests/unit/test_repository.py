"""The repository itself: what `make` runs and what git tracks."""

from __future__ import annotations

import re
import subprocess

from services.settings import REPO_ROOT

CACHE_DIRS = (".schemathesis", ".hypothesis", ".pytest_cache", ".mypy_cache", ".ruff_cache")


def tracked_files() -> list[str]:
    return subprocess.run(
        ["git", "ls-files"], cwd=REPO_ROOT, capture_output=True, text=True, check=True
    ).stdout.splitlines()


def test_no_test_cache_is_tracked() -> None:
    """`make test` must not rewrite a tracked file: test caches live outside git."""
    tracked = [f for f in tracked_files() if f.split("/", 1)[0] in CACHE_DIRS]
    assert tracked == []
    ignored = (REPO_ROOT / ".gitignore").read_text().splitlines()
    for cache in CACHE_DIRS:
        assert f"{cache}/" in ignored, cache


def test_make_bench_runs_every_benchmark() -> None:
    makefile = (REPO_ROOT / "Makefile").read_text()
    recipe = makefile.split("\nbench:", 1)[1].split("\n\n", 1)[0]
    run = set(re.findall(r"bench/(\w+)\.py", recipe))
    scripts = {p.stem for p in (REPO_ROOT / "bench").glob("*.py")} - {"__init__", "report"}
    assert scripts and run == scripts
