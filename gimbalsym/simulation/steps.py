"""Validation of integration settings: steps, durations, and the messages of failures."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from ..errors import IntegrationError
from ..excitation import Excitation
from .system import System

THESIS_STEP = 0.01
"""Time step of the thesis's RK4 (Section 5.3.1) [s]."""

DEFAULT_SUBSTEPS = 10
"""RK4 sub-steps per output step of the converged default (0.001 s)."""

DEFAULT_FIXED_STEP = THESIS_STEP / DEFAULT_SUBSTEPS
"""Internal RK4 step of the converged default [s]."""

MIN_STEPS_PER_PERIOD = 10
"""Coarsest accepted output step: this many steps per excitation period."""


# -- validation -------------------------------------------------------------------------
def _positive(name: str, value: float, unit: str) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number [{unit}], got {value!r}") from None
    if not (math.isfinite(v) and v > 0):
        raise ValueError(f"{name} = {v!r} {unit} is out of range; valid range (0, inf) {unit}")
    return v


def check_step(dt: float, excitation: Excitation | Sequence[Excitation]) -> float:
    """Validate an output step ``dt`` [s] against the excitation period(s)."""
    dt = _positive("dt", dt, "s")
    excs = [excitation] if isinstance(excitation, Excitation) else list(excitation)
    fmax = max((e.max_frequency_hz or 0.0) for e in excs) if excs else 0.0
    if fmax > 0:
        limit = 1.0 / (MIN_STEPS_PER_PERIOD * fmax)
        if dt > limit * (1 + 1e-12):
            raise ValueError(
                f"dt = {dt:g} s is too coarse for excitation frequency {fmax:g} Hz; valid range "
                f"(0, {limit:g}] s (at least {MIN_STEPS_PER_PERIOD} steps per period)")
    return dt


def _n_steps(duration: float, dt: float) -> int:
    n = round(duration / dt)
    if n < 1 or abs(n * dt - duration) > 1e-9 * max(1.0, duration):
        raise ValueError(f"duration = {duration:g} s must be a positive whole multiple of "
                         f"dt = {dt:g} s")
    return int(n)


def _state_text(system: System, x: np.ndarray) -> str:
    return "{" + ", ".join(f"{n}: {float(v):.6g}" for n, v in zip(system.model.states, x)) + "}"


def _diagnosis(system: System, excitation: Excitation, t: float, x: np.ndarray,
               p: np.ndarray) -> str:
    """The model's singularity message at a state, or a step/width hint."""
    from ..errors import ModelEvaluationError

    u = system.selection() @ excitation.values([t])[0]
    try:
        system.model.check_state(x, u, p)
    except ModelEvaluationError as exc:
        return f" ({exc})"
    return "; reduce the step or widen friction_width"


def _raise_if_nonfinite(system: System, excitation: Excitation, t: np.ndarray, z: np.ndarray,
                        p: np.ndarray, label: str) -> None:
    bad = ~np.all(np.isfinite(z), axis=1)
    if np.any(bad):
        k = int(np.argmax(bad))
        j = max(k - 1, 0)
        last = z[j, : system.n_x]
        raise IntegrationError(
            f"{label}: {system.name} became non-finite at t = {t[k]:.6g} s; last finite state "
            f"at t = {t[j]:.6g} s: {_state_text(system, last)}"
            f"{_diagnosis(system, excitation, float(t[j]), last, p)}")


