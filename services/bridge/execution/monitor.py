"""The runtime safety monitor: measured values against the plan's validated limits.

Pure: the executor reads the physics every control step and calls `check`; what comes
back is what broke, with the value, the limit and the unit. Force, tilt and velocity
limits are the action's own capped by the robot's and the held object's; the
clearance is the robot's `min_obstacle_distance_m`. Tolerances cover the
controllers' overshoot, never a missing limit: an action without a limit of its own
runs under the robot's and the object's limits from the EKG.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from services.contracts.plan import Action
from services.domain.quantities import number

VELOCITY_TOLERANCE = 1.05
FORCE_TOLERANCE = 1.0


@dataclass(frozen=True)
class Limits:
    max_grip_force_n: float
    min_clearance_m: float
    max_tilt_deg: float | None
    max_velocity_mps: float


@dataclass(frozen=True)
class Readings:
    grip_force_n: float
    clearance_m: float | None
    clearance_to: str | None
    tilt_deg: float | None
    velocity_mps: float


@dataclass(frozen=True)
class Breach:
    check: str
    value: float
    limit: float
    unit: str
    message: str


def _num(d: dict[str, Any], *keys: str) -> float | None:
    return next((v for key in keys if (v := number(d.get(key))) is not None), None)


def limits_for(
    action: Action,
    *,
    robot: dict[str, float],
    held: dict[str, Any] | None,
    pour_tilt_deg: float,
) -> Limits:
    """The limits while `action` runs: the action's own, capped by the robot's and by
    the held object's (its max_force_n, its max_tilt_deg when it holds a liquid)."""
    force = [robot["max_grip_force_n"]]
    if held is not None and isinstance(held.get("max_force_n"), int | float):
        force.append(float(held["max_force_n"]))
    own = _num(action.safety, "max_force_n", "force_limit_n")
    if own is not None:
        force.append(own)
    velocity = [robot["max_velocity_mps"]]
    v = _num(action.safety, "max_velocity_mps")
    if v is not None:
        velocity.append(v)
    tilt: float | None = None
    if held is not None and "liquid" in (held.get("tags") or []):
        tilts = [
            t
            for t in (_num(held, "max_tilt_deg"), _num(action.safety, "max_tilt_deg"))
            if t is not None
        ]
        tilt = min(tilts) if tilts else 0.0
        if action.primitive in POURING:
            tilt = pour_tilt_deg
    return Limits(min(force), robot["min_obstacle_distance_m"], tilt, min(velocity))


POURING = frozenset({"pour_into", "empty"})
"""Primitives that tip a held liquid on purpose: the pour tilt limit, not the carry one."""


def check(readings: Readings, limits: Limits) -> list[Breach]:
    out: list[Breach] = []
    if readings.grip_force_n > limits.max_grip_force_n * FORCE_TOLERANCE:
        out.append(
            Breach(
                "force",
                readings.grip_force_n,
                limits.max_grip_force_n,
                "N",
                f"grip force {readings.grip_force_n:.2f} N exceeds {limits.max_grip_force_n:.2f} N",
            )
        )
    if readings.clearance_m is not None and readings.clearance_m < limits.min_clearance_m:
        out.append(
            Breach(
                "clearance",
                readings.clearance_m,
                limits.min_clearance_m,
                "m",
                f"{readings.clearance_m:.2f} m from {readings.clearance_to}, "
                f"under {limits.min_clearance_m:.2f} m",
            )
        )
    if (
        limits.max_tilt_deg is not None
        and readings.tilt_deg is not None
        and readings.tilt_deg > limits.max_tilt_deg + 1.0
    ):
        out.append(
            Breach(
                "tilt",
                readings.tilt_deg,
                limits.max_tilt_deg,
                "deg",
                f"the carried container tilts {readings.tilt_deg:.1f}°, "
                f"over {limits.max_tilt_deg:.1f}°",
            )
        )
    if readings.velocity_mps > limits.max_velocity_mps * VELOCITY_TOLERANCE:
        out.append(
            Breach(
                "velocity",
                readings.velocity_mps,
                limits.max_velocity_mps,
                "m/s",
                f"{readings.velocity_mps:.2f} m/s over {limits.max_velocity_mps:.2f} m/s",
            )
        )
    return out
