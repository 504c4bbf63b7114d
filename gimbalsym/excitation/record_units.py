"""The one unit parser of measured records: CSV ``name [unit]`` headers and netCDF
``units`` attributes, converted to SI.

Lengths m, cm, mm, ft, in; times s, ms, min.  A record without a unit is taken as SI
(m, s), as documented; an unknown unit is refused in one line naming it and the
accepted ones.
"""

from __future__ import annotations

from ..errors import InputError

__all__ = ["LENGTH_UNITS", "TIME_UNITS", "split_header", "to_si"]

LENGTH_UNITS: dict[str, float] = {"m": 1.0, "cm": 0.01, "mm": 0.001, "ft": 0.3048,
                                  "in": 0.0254}
"""Length units of a record and their factor to metres."""

TIME_UNITS: dict[str, float] = {"s": 1.0, "ms": 0.001, "min": 60.0}
"""Time units of a record and their factor to seconds."""

_ALIASES = {"meter": "m", "meters": "m", "metre": "m", "metres": "m", "sec": "s",
            "second": "s", "seconds": "s", "inch": "in", "inches": "in", "foot": "ft",
            "feet": "ft"}


def split_header(text: str) -> tuple[str, str | None]:
    """``"eta [cm]"`` -> ``("eta", "cm")``; ``"eta"`` -> ``("eta", None)``."""
    text = text.strip()
    if text.endswith("]") and "[" in text:
        name, _, unit = text[:-1].rpartition("[")
        return name.strip(), unit.strip()
    return text, None


def to_si(unit: str | None, *, kind: str, what: str) -> float:
    """Factor from ``unit`` to SI for a ``kind`` (``"length"`` or ``"time"``) quantity;
    ``None`` or empty: SI.  ``what`` names the column in the refusal."""
    table = LENGTH_UNITS if kind == "length" else TIME_UNITS
    if unit is None or not unit.strip():
        return 1.0
    key = unit.strip()
    key = _ALIASES.get(key.lower(), key)
    if key not in table:
        raise InputError(f"{what}: unit {unit!r} is not a {kind} unit of a record; "
                         f"accepted: {', '.join(table)}")
    return table[key]
