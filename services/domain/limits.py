"""Physical limits and margins more than one service applies: how a two-finger grip
holds an object, how slowly a robot moves near people, how much room a person takes.
The planner writes plans with them, the validator checks against them, the bridge's
executor and monitor keep to them."""

from __future__ import annotations

import math

G = 9.81  # m/s²
FRICTION = 0.5  # rubber fingertips on ceramic/glass/plastic, conservative
GRIP_SAFETY_FACTOR = 1.5  # grip 1.5x the force that just holds the object
SLIP_MARGIN = 1.1  # never less than 10 % above the force that just holds it
MIN_GRIP_N = 2.0
GRIP_HEADROOM = 0.8  # a derived grip force stays at 80 % of the limit when it can
NEAR_PEOPLE_MPS = 0.3  # speed cap in a room with a person in it
PERSON_RADIUS_M = 0.25
"""How much room a person takes, around where the EKG places them (the simulated
people are cylinders of this radius)."""


def holding_force_n(weight_kg: float) -> float:
    """The grip that just holds an object of this weight: m·g / (2 fingers · friction)."""
    return weight_kg * G / (2 * FRICTION)


def safe_grip_n(weight_kg: float, limit_n: float) -> float | None:
    """A grip that holds an object of this weight within its force limit, or None when
    there is none. Two fingers, friction 0.5: `hold` = m·g / (2·0.5) just holds it. The
    grip is 1.5x that (at least 2 N), kept at 80 % of the limit when the limit allows;
    it is never under 1.1x `hold` (it would slip) nor over the limit (None when those
    cross). The planner generates it; the validator checks and corrects to it."""
    hold_n = holding_force_n(weight_kg)
    preferred = min(max(MIN_GRIP_N, GRIP_SAFETY_FACTOR * hold_n), GRIP_HEADROOM * limit_n)
    least = math.ceil(hold_n * SLIP_MARGIN * 100) / 100  # rounded up, never under it
    grip = round(max(preferred, least), 2)
    return grip if grip <= limit_n else None
