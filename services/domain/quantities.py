"""Quantity strings such as "15.15N", "0.7m", "0.8m/s", "78deg", "22°C" as SI numbers.

A parsed value is stored under its key with the unit as a suffix (`force` + "15.15N"
→ `force_n: 15.15`; `max_velocity` + "0.8m/s" → `max_velocity_mps: 0.8`), so every
number in a normalized plan says its unit in its name.
"""

from __future__ import annotations

import math
import re
from typing import Any

_QUANTITY = re.compile(
    r"^\s*(?P<value>[-+]?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?)\s*"
    r"(?P<unit>kN|N|km/h|m/s|mm|cm|km|m|°C|degC|C|°F|deg|°|rad|ms|min|h|s|kg|g|kWh|Wh|%)\s*$"
)

# unit -> (suffix, factor to the suffix's unit)
_UNITS: dict[str, tuple[str, float]] = {
    "N": ("n", 1.0),
    "kN": ("n", 1000.0),
    "m": ("m", 1.0),
    "cm": ("m", 0.01),
    "mm": ("m", 0.001),
    "km": ("m", 1000.0),
    "m/s": ("mps", 1.0),
    "km/h": ("mps", 1 / 3.6),
    "deg": ("deg", 1.0),
    "°": ("deg", 1.0),
    "rad": ("deg", 180.0 / math.pi),
    "s": ("s", 1.0),
    "ms": ("s", 0.001),
    "min": ("s", 60.0),
    "h": ("s", 3600.0),
    "kg": ("kg", 1.0),
    "g": ("kg", 0.001),
    "Wh": ("wh", 1.0),
    "kWh": ("wh", 1000.0),
    "°C": ("c", 1.0),
    "degC": ("c", 1.0),
    "C": ("c", 1.0),
    "%": ("pct", 1.0),
}


def parse_quantity(text: str) -> tuple[float, str] | None:
    """`"15.15N"` -> `(15.15, "n")`; `None` when the text is not a quantity."""
    match = _QUANTITY.match(text)
    if match is None:
        if text.strip().endswith("°F"):
            fahrenheit = text.strip()[:-2].strip()
            try:
                return (float(fahrenheit) - 32.0) * 5.0 / 9.0, "c"
            except ValueError:
                return None
        return None
    # "1e999N" parses to an infinity: the plan model refuses it, naming the field
    suffix, factor = _UNITS[match.group("unit")]
    return float(match.group("value")) * factor, suffix


def number(value: Any) -> float | None:
    """A plan's or a node's numeric value as a finite float; None for anything else (a
    placeholder string, a missing key, a bool, which Python counts as an int, NaN or an
    infinity, which compare false with every limit)."""
    if not isinstance(value, int | float) or isinstance(value, bool):
        return None
    try:
        as_float = float(value)
    except OverflowError:  # an integer of hundreds of digits
        return None
    return as_float if math.isfinite(as_float) else None


def keyed(key: str, suffix: str) -> str:
    """`force`, `n` -> `force_n`; a key that already ends with the suffix stays."""
    return key if key.endswith(f"_{suffix}") else f"{key}_{suffix}"
