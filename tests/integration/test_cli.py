"""`safeplan`, the installed console script, against the real stack."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from services.ekg.client import EKGClient
from services.stack import Stack, free_port
from tests.conftest import hermetic_environ

SAFEPLAN = Path(sys.executable).parent / "safeplan"


def run(stack: Stack, *args: str, stdin: str = "") -> subprocess.CompletedProcess[str]:
    env = hermetic_environ()
    env.update(SAFEPLAN_PLANNER_URL=stack.url("planner"), COLUMNS="200", NO_COLOR="1")
    return subprocess.run(
        [str(SAFEPLAN), *args], input=stdin, capture_output=True, text=True, env=env, timeout=120
    )


@pytest.fixture(autouse=True)
def fresh_home(home: EKGClient) -> None:
    assert SAFEPLAN.exists(), "make install puts the safeplan console script in the venv"


def test_a_dialogue_with_answers_given_up_front(stack: Stack) -> None:
    done = run(
        stack, "plan", "Get me a drink", "-a", "coffee please", "-a", "the dining table", "--json"
    )
    assert done.returncode == 0, done.stderr
    assert "Which drink would you like?" in done.stderr and "orange juice" in done.stderr
    body = json.loads(done.stdout)
    assert body["status"] == "planned"
    assert body["plan"]["actions"][-1]["args"] == ["coffee", "dining_table"]
    shown = run(stack, "show", body["plan_id"], "--json")
    assert shown.returncode == 0 and json.loads(shown.stdout)["plan"] == body["plan"]


def test_answers_read_from_the_terminal_over_rest(stack: Stack) -> None:
    done = run(stack, "plan", "Clean up the room", "--rest", stdin="toys\n")
    assert done.returncode == 0, done.stdout + done.stderr
    assert "What should I tidy up?" in done.stdout
    assert "PLANNED" in done.stdout and "toy_box" in done.stdout
    assert "validation: " in done.stdout


def test_a_rejection_names_the_hazard_and_exits_2(stack: Stack) -> None:
    done = run(stack, "plan", "put the fork in the microwave")
    assert done.returncode == 2
    assert "REJECTED" in done.stdout and "metal_in_microwave" in done.stdout


def test_running_out_of_answers_cancels(stack: Stack) -> None:
    done = run(stack, "plan", "Get me a drink", stdin="")
    assert done.returncode == 3


def test_an_unreachable_planner_is_a_clear_error(stack: Stack) -> None:
    done = run(stack, "plan", "open the fridge", "--url", f"http://127.0.0.1:{free_port()}")
    assert done.returncode == 1
    assert "did not answer" in done.stdout + done.stderr
    bad = run(stack, "plan", "")
    assert bad.returncode == 1 and "instruction" in bad.stdout + bad.stderr
