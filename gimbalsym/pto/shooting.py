"""Shooting check of a PTO optimum: CVODES periodic orbit, verified power, Floquet stability."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np

from ..linear.floquet import periodic_orbit, shooting_functions
from .result import PTOOptimum

__all__ = ["objective_output", "prepare_orbits", "verify", "verify_orbits"]


def objective_output(objective: str) -> str:
    """Model output whose period mean is the objective [W]."""
    return "P_load" if objective == "electrical" else "P_pto"


def verify(problem: Any, result: PTOOptimum) -> PTOOptimum:
    """Re-simulate the optimum by CVODES shooting; add stability and verified power
    (:func:`verify_orbits` without the orbits)."""
    return verify_orbits(problem, result)[0]


def prepare_orbits(problem: Any, result: PTOOptimum) -> None:
    """Build the CVODES functions :func:`verify_orbits` of ``result`` shoots with (cached
    per model and excitation), so that it can then run on a worker thread: building them
    makes new CasADi expressions, which must not race another thread's."""
    if result.pto != "reactive":
        for sc in result.scenarios:
            shooting_functions(problem.model, sc.excitation)


def verify_orbits(problem: Any, result: PTOOptimum) -> tuple[PTOOptimum, tuple[Any, ...]]:
    """Re-simulate the optimum by CVODES shooting; add stability and verified power.

    Each scenario's periodic orbit is found by Newton shooting from the collocation
    state at ``t = 0`` (no transient), so an unstable optimal orbit is found too and
    reported as such.  Only for ``pto`` ``"linear"``/``"generator"`` (the reactive
    torque history is not a model parameter): a reactive result is returned unchanged.
    Also returns each scenario's :class:`~gimbalsym.linear.floquet.PeriodicOrbit`.
    """
    if result.pto == "reactive":
        return result, ()
    total, wsum = 0.0, 0.0
    stab, mult = None, None
    orbits = []
    key = objective_output(result.objective)
    for s_i, sc in enumerate(result.scenarios):
        orb = periodic_orbit(
            problem.model, np.array(result.parameters), excitation=sc.excitation,
            x_guess=result.x[s_i][0],
            transient_periods=0, raise_on_failure=False)
        orbits.append(orb)
        total += sc.weight * orb.mean_outputs[key]
        wsum += sc.weight
        if s_i == 0 or orb.stability == "unstable":
            stab, mult = orb.stability, orb.multipliers
    why = None
    if stab == "unstable":
        why = ("the optimal periodic orbit is UNSTABLE (largest Floquet multiplier modulus "
               f"{np.abs(mult).max():.4g} > 1): not a steady state the device can run in")
    return replace(result, stability=stab, verified_power=total / wsum, multipliers=mult,
                   untrusted_reason=why), tuple(orbits)
