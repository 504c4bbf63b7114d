"""Input validation of :mod:`gimbalsym.waves.spectra` (its last user).

The other waves modules use :mod:`gimbalsym.validation` (one message format); this module
goes when spectra migrates too.

Every check raises :class:`ValueError` naming the parameter, the offending value and the
valid range; none uses ``assert`` (which ``python -O`` strips).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray


def _show(value: object) -> str:
    arr = np.asarray(value)
    if arr.ndim == 0:
        return repr(arr.item())
    bad = arr.ravel()
    return f"array (first offending entries {bad[:3].tolist()})"


def positive_scalar(name: str, value: float, unit: str = "") -> float:
    """Return ``value`` as a float if it is finite and > 0, else raise ValueError."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number > 0 {unit}, got {value!r}") from None
    if not math.isfinite(v) or v <= 0.0:
        raise ValueError(f"{name} must be finite and > 0 {unit}".rstrip() + f", got {v!r}")
    return v


def nonnegative_scalar(name: str, value: float, unit: str = "") -> float:
    """Return ``value`` as a float if it is finite and >= 0, else raise ValueError."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number >= 0 {unit}, got {value!r}") from None
    if not math.isfinite(v) or v < 0.0:
        raise ValueError(f"{name} must be finite and >= 0 {unit}".rstrip() + f", got {v!r}")
    return v


def depth_value(depth: ArrayLike) -> NDArray[np.float64]:
    """Water depth [m]: > 0, ``np.inf`` meaning deep water. NaN and <= 0 are rejected."""
    d = np.asarray(depth, dtype=float)
    bad = np.isnan(d) | (d <= 0.0)
    if np.any(bad):
        raise ValueError(
            f"depth must be > 0 m (np.inf for deep water), got {_show(d[bad] if d.ndim else d)}"
        )
    return d


def frequency_array(name: str, omega: ArrayLike) -> NDArray[np.float64]:
    """Angular frequency array [rad/s]: finite and >= 0."""
    w = np.asarray(omega, dtype=float)
    bad = ~np.isfinite(w) | (w < 0.0)
    if np.any(bad):
        raise ValueError(
            f"{name} must be finite and >= 0 rad/s, got {_show(w[bad] if w.ndim else w)}"
        )
    return w


def heading(heading_deg: float) -> float:
    """Heading angle [deg] in [0, 360)."""
    try:
        h = float(heading_deg)
    except (TypeError, ValueError):
        raise ValueError(
            f"heading_deg must be a number in [0, 360) deg, got {heading_deg!r}"
        ) from None
    if not (0.0 <= h < 360.0):
        raise ValueError(f"heading_deg must be in [0, 360) deg, got {h!r}")
    return h
