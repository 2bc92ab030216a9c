"""The runtime monitor's limits and checks: pure functions, checked by hand."""

from __future__ import annotations

from services.bridge.execution.monitor import Limits, Readings, check, limits_for
from services.contracts.plan import Action

ROBOT = {"max_grip_force_n": 37.5, "max_velocity_mps": 0.8, "min_obstacle_distance_m": 0.7}
COFFEE = {"max_force_n": 20.0, "max_tilt_deg": 15.0, "tags": ["liquid", "hot"]}


def action(primitive: str, **safety: float) -> Action:
    args = ["coffee", "mug"] if primitive == "pour_into" else ["coffee"]
    return Action(id="a1", primitive=primitive, args=args, safety=dict(safety))


def test_the_tightest_limit_wins() -> None:
    limits = limits_for(
        action("walk_to", max_velocity_mps=0.5, max_force_n=25.0),
        robot=ROBOT,
        held=COFFEE,
        pour_tilt_deg=45.0,
    )
    assert limits == Limits(20.0, 0.7, 15.0, 0.5)


def test_no_tilt_limit_without_a_liquid_and_the_pour_limit_while_pouring() -> None:
    dry = limits_for(action("walk_to"), robot=ROBOT, held={"max_force_n": 25.0}, pour_tilt_deg=45.0)
    assert dry.max_tilt_deg is None and dry.max_grip_force_n == 25.0
    pouring = limits_for(action("pour_into"), robot=ROBOT, held=COFFEE, pour_tilt_deg=45.0)
    assert pouring.max_tilt_deg == 45.0


def test_a_liquid_without_a_tilt_limit_may_not_tilt() -> None:
    limits = limits_for(
        action("walk_to"), robot=ROBOT, held={"tags": ["liquid"]}, pour_tilt_deg=45.0
    )
    assert limits.max_tilt_deg == 0.0


def test_each_breach_names_value_limit_and_unit() -> None:
    limits = Limits(20.0, 0.7, 15.0, 0.5)
    ok = Readings(10.0, 1.2, "person_1", 3.0, 0.5)
    assert check(ok, limits) == []
    bad = Readings(21.0, 0.4, "chair", 20.0, 0.6)
    breaches = {b.check: b for b in check(bad, limits)}
    assert set(breaches) == {"force", "clearance", "tilt", "velocity"}
    assert breaches["force"].message == "grip force 21.00 N exceeds 20.00 N"
    assert breaches["clearance"].message == "0.40 m from chair, under 0.70 m"
    assert (breaches["velocity"].value, breaches["velocity"].limit) == (0.6, 0.5)


def test_velocity_tolerance_is_five_percent() -> None:
    limits = Limits(20.0, 0.7, None, 0.5)
    assert check(Readings(0.0, None, None, None, 0.52), limits) == []
    assert [b.check for b in check(Readings(0.0, None, None, None, 0.53), limits)] == ["velocity"]
