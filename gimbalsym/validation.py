"""One validator for every user-facing value, with one message format.

Every message names the value, what was given, its unit and the valid range::

    frequency_hz = -1 Hz is out of range; valid range (0, inf) Hz

:func:`collect` gathers every problem of one call before raising, so a user fixes all
of them at once::

    with collect() as v:
        f = v.number("frequency_hz", f, "Hz", lower=0.0, lower_inclusive=False)
        a = v.number("amplitude_m", a, "m", lower=0.0)
    # raises InputError("frequency_hz = ...; amplitude_m = ...") on leaving the block

Booleans and strings are never numbers here (``True`` and ``"0.5"`` are refused).
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from typing import Any

from .errors import InputError

__all__ = ["Collector", "collect", "check_array", "check_number", "check_positive",
           "check_choice", "check_integer", "format_range"]


def _fmt(x: float) -> str:
    return f"{x:g}"


def format_range(lower: float | None, upper: float | None, *, lower_inclusive: bool = True,
                 upper_inclusive: bool = True) -> str:
    """Interval text such as ``(0, inf)`` or ``[0, 1]``."""
    lo = "-inf" if lower is None else _fmt(lower)
    hi = "inf" if upper is None else _fmt(upper)
    left = "[" if (lower is not None and lower_inclusive) else "("
    right = "]" if (upper is not None and upper_inclusive) else ")"
    return f"{left}{lo}, {hi}{right}"


def _unit(unit: str) -> str:
    return f" {unit}" if unit and unit != "-" else ""


def check_number(name: str, value: Any, unit: str = "", *, lower: float | None = None,
                 upper: float | None = None, lower_inclusive: bool = True,
                 upper_inclusive: bool = True) -> float:
    """Return ``value`` as a finite float inside the range, else raise :class:`InputError`.

    Parameters
    ----------
    name
        The name the user knows the value by (an option, keyword or parameter name).
    value
        What was given.  Real numbers (Python, numpy 0-d) are accepted; ``bool``,
        strings, ``None`` and non-finite values are not.
    unit
        SI unit for the message (``""`` or ``"-"`` for dimensionless).
    lower, upper
        Bounds; ``None`` is unbounded on that side.
    lower_inclusive, upper_inclusive
        Whether the bound itself is valid.  An inclusive infinite bound admits that
        infinity (``upper=math.inf`` for "deep water"); otherwise infinities are refused.
    """
    rng = format_range(lower, upper, lower_inclusive=lower_inclusive,
                       upper_inclusive=upper_inclusive)
    u = _unit(unit)
    v = _real(value)
    if v is None:
        raise InputError(f"{name} must be a real number{' in' + u if u else ''}, got {value!r}; "
                         f"valid range {rng}{u}")
    bad = math.isnan(v) or (math.isinf(v) and not _infinity_allowed(v, lower, upper,
                                                                      lower_inclusive,
                                                                      upper_inclusive))
    if lower is not None:
        bad |= v < lower or (v == lower and not lower_inclusive)
    if upper is not None:
        bad |= v > upper or (v == upper and not upper_inclusive)
    if bad:
        raise InputError(f"{name} = {_fmt(v)}{u} is out of range; valid range {rng}{u}")
    return v


def check_integer(name: str, value: Any, *, lower: int | None = None,
                  upper: int | None = None) -> int:
    """Return ``value`` as an ``int`` in ``[lower, upper]``, else raise :class:`InputError`."""
    rng = format_range(lower, upper)
    ok = isinstance(value, numbers.Integral) and not isinstance(value, bool)
    if not ok:
        raise InputError(f"{name} must be an integer, got {value!r}; valid range {rng}")
    v = int(value)
    if (lower is not None and v < lower) or (upper is not None and v > upper):
        raise InputError(f"{name} = {v} is out of range; valid range {rng}")
    return v


def check_choice(name: str, value: Any, choices: Iterable[Any]) -> Any:
    """Return ``value`` if it is one of ``choices``, else raise :class:`InputError`."""
    options = tuple(choices)
    if value not in options:
        listed = ", ".join(repr(c) for c in options)
        raise InputError(f"{name} = {value!r} is not valid; choose one of {listed}")
    return value


def _infinity_allowed(v: float, lower: float | None, upper: float | None,
                      lower_inclusive: bool, upper_inclusive: bool) -> bool:
    if v > 0:
        return upper == math.inf and upper_inclusive
    return lower == -math.inf and lower_inclusive


def check_positive(name: str, value: Any, unit: str = "") -> float:
    """:func:`check_number` with the range ``(0, inf)``: a finite value > 0."""
    return check_number(name, value, unit, lower=0.0, lower_inclusive=False)


def check_array(name: str, value: Any, unit: str = "", *, lower: float | None = None,
                upper: float | None = None, lower_inclusive: bool = True,
                upper_inclusive: bool = True, allow_empty: bool = False,
                unique: bool = False, any_shape: bool = False):
    """Return ``value`` as a 1-D float array inside the range, else raise :class:`InputError`.

    A scalar becomes a one-element array.  Same message format as :func:`check_number`,
    naming the first offending entries.

    Parameters
    ----------
    name, unit, lower, upper, lower_inclusive, upper_inclusive
        As for :func:`check_number`, applied to every entry.
    allow_empty
        Accept an empty sequence.
    unique
        Refuse duplicate entries.
    any_shape
        Accept and keep any shape (scalars stay 0-d); else the result is 1-D.
    """
    import numpy as np

    rng = format_range(lower, upper, lower_inclusive=lower_inclusive,
                       upper_inclusive=upper_inclusive)
    u = _unit(unit)
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        arr = None
    if arr is not None and not any_shape:
        arr = np.atleast_1d(arr)
    if arr is None or isinstance(value, str | bytes) or (arr.ndim != 1 and not any_shape):
        what = f"a number or 1-D sequence of numbers{' in' + u if u else ''}"
        raise InputError(f"{name} must be {what}, got {value!r}; valid range {rng}{u}")
    if arr.size == 0 and not allow_empty:
        raise InputError(f"{name} must contain at least one value, got an empty sequence; "
                         f"valid range {rng}{u}")
    bad = np.isnan(arr)
    bad |= (arr == math.inf) & (not _infinity_allowed(1.0, lower, upper, lower_inclusive,
                                                       upper_inclusive))
    bad |= (arr == -math.inf) & (not _infinity_allowed(-1.0, lower, upper, lower_inclusive,
                                                        upper_inclusive))
    if lower is not None:
        bad |= (arr < lower) | ((arr == lower) & (not lower_inclusive))
    if upper is not None:
        bad |= (arr > upper) | ((arr == upper) & (not upper_inclusive))
    if np.any(bad):
        shown = ", ".join(_fmt(x) for x in np.ravel(arr[bad])[:3])
        what = _fmt(float(arr)) if arr.ndim == 0 else f"[{shown}]"
        raise InputError(f"{name} = {what}{u} is out of range; valid range {rng}{u}")
    if unique and np.unique(arr).size != arr.size:
        raise InputError(f"{name} contains duplicate values: {[_fmt(x) for x in arr]}")
    return arr


def _real(value: Any) -> float | None:
    if isinstance(value, bool) or value is None or isinstance(value, str | bytes):
        return None
    if isinstance(value, numbers.Real):
        return float(value)
    # numpy 0-d arrays and scalars that are not registered as numbers.Real
    try:
        import numpy as np

        arr = np.asarray(value)
    except Exception:  # noqa: BLE001 - anything unconvertible is "not a number"
        return None
    if arr.ndim == 0 and arr.dtype.kind in "iuf":
        return float(arr)
    return None


class Collector:
    """Collects validation errors of one call; see :func:`collect`."""

    def __init__(self) -> None:
        self.errors: list[str] = []

    def _run(self, fn, *args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except InputError as exc:
            self.errors.append(str(exc))
            return None

    def check(self, fn, *args: Any, **kwargs: Any) -> Any:
        """``fn(*args, **kwargs)``, recording an :class:`InputError` instead of raising
        (returns ``None`` then)."""
        return self._run(fn, *args, **kwargs)

    def number(self, name: str, value: Any, unit: str = "", **bounds: Any) -> float | None:
        """:func:`check_number`, recording a failure instead of raising (returns ``None``)."""
        return self._run(check_number, name, value, unit, **bounds)

    def integer(self, name: str, value: Any, **bounds: Any) -> int | None:
        """:func:`check_integer`, recording a failure instead of raising."""
        return self._run(check_integer, name, value, **bounds)

    def positive(self, name: str, value: Any, unit: str = "") -> float | None:
        """:func:`check_positive`, recording a failure instead of raising."""
        return self._run(check_positive, name, value, unit)

    def array(self, name: str, value: Any, unit: str = "", **bounds: Any) -> Any:
        """:func:`check_array`, recording a failure instead of raising (returns ``None``)."""
        return self._run(check_array, name, value, unit, **bounds)

    def choice(self, name: str, value: Any, choices: Iterable[Any]) -> Any:
        """:func:`check_choice`, recording a failure instead of raising."""
        return self._run(check_choice, name, value, choices)

    def fail(self, message: str) -> None:
        """Record a problem found by the caller's own check."""
        self.errors.append(message)

    def raise_if_any(self) -> None:
        """Raise one :class:`InputError` listing every recorded problem."""
        if self.errors:
            raise InputError("; ".join(self.errors))


@contextmanager
def collect() -> Iterator[Collector]:
    """Context manager yielding a :class:`Collector`; raises on exit if anything failed."""
    c = Collector()
    yield c
    c.raise_if_any()
