"""Result of a PTO optimisation: the optimum, its constraint report and text/JSON forms."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import numpy as np

from .design import DesignVariable
from .scenario import Scenario

__all__ = ["ACTIVE_RTOL", "FEAS_TOL", "UNEXCITED_ABS", "UNEXCITED_REL", "ConstraintReport",
           "PTOOptimum"]

ACTIVE_RTOL = 1e-3
"""A constraint is active within this fraction of its limit."""
FEAS_TOL = 1e-6
"""Relative tolerance of constraint satisfaction."""
UNEXCITED_ABS = 1e-6
"""A PTO axis swinging less than this [rad] is unexcited."""
UNEXCITED_REL = 1e-4
"""... or less than this fraction of the largest PTO-axis swing [-]."""


@dataclass(frozen=True)
class ConstraintReport:
    """Value of one constraint group at the solution.

    Attributes
    ----------
    name
        ``"max_angle"``, ``"max_motor_speed"``, ``"max_peak_torque"`` or
        ``"max_rms_torque"``.
    axis
        Joint name.
    limit, value
        Limit and the largest value reached (over all scenarios) in ``unit``.
    unit
        ``"deg"``, ``"rpm"`` or ``"N m"``.
    active
        ``value >= limit (1 - 1e-3)``.
    violation
        ``max(value - limit, 0)`` in ``unit``.
    """

    name: str
    axis: str
    limit: float
    value: float
    unit: str
    active: bool
    violation: float

    def describe(self) -> str:
        """One-line text."""
        txt = f"{self.name}[{self.axis}] = {self.value:.4g} {self.unit} (limit {self.limit:.4g})"
        if self.violation > 0:
            txt += f", violated by {self.violation:.4g} {self.unit}"
        return txt


@dataclass(frozen=True)
class PTOOptimum:
    """Result of a PTO optimisation.

    Attributes
    ----------
    model_name, pto, objective
        Problem identity.
    scenarios
        Operating points optimised over.
    design
        Decision parameters (model-parameter name -> value, SI units).
    damping
        Axis -> effective joint PTO damping ``c_pto`` or ``c_gen`` [N m s/rad] (empty for
        reactive control).
    load_resistance
        Axis -> load resistance [ohm] (generator only).
    power
        Optimised objective: weighted mean of the scenario mean powers [W].
    mean_powers
        Per scenario: output -> period-mean value (``P_pto``, ``P_elec``, ``P_load``,
        ``P_friction`` [W]).
    angle_amplitude
        Per scenario: axis -> half peak-to-peak swing [rad].
    constraints
        Every enabled constraint group, at the solution.
    feasible
        All constraints met (within 1e-6 of the limits).
    success
        IPOPT converged and the point is feasible.
    status
        IPOPT return status (or ``"Infeasible_Constraints"`` after the feasibility phase).
    iterations
        IPOPT iterations (all phases).
    solve_time
        Wall time of the solve(s) [s].
    t, x
        Per scenario: collocation times [s] and states, shape ``(n_pts, n_x)``.
    parameters
        Full model parameter vector at the optimum (including ``friction_width``), to
        re-simulate the design.
    stability
        Floquet stability of the periodic orbit (``"stable"``, ``"unstable"``,
        ``"marginal"``) when verified, else ``None``.
    verified_power
        Objective recomputed by shooting with CVODES when verified, else ``None``.
    multipliers
        Floquet multipliers (first scenario) when verified.
    residual
        Largest violation of the collocation/periodicity equations and path
        constraints at the returned point (slacks excluded).
    design_bounds
        Design name -> (lower, upper) search bounds.
    variables
        The decision variables (name, axis, unit, bounds, initial value).
    untrusted_reason
        Why the verified design cannot be trusted (an unstable periodic orbit is not a
        steady state the device can run in), else ``None``.
    limits_note
        Which operating limits applied and why (:func:`~.limits.resolve_limits`).
    """

    model_name: str
    pto: str
    objective: str
    scenarios: tuple[Scenario, ...]
    design: Mapping[str, float]
    damping: Mapping[str, float]
    load_resistance: Mapping[str, float]
    power: float
    mean_powers: tuple[Mapping[str, float], ...]
    angle_amplitude: tuple[Mapping[str, float], ...]
    constraints: tuple[ConstraintReport, ...]
    feasible: bool
    success: bool
    status: str
    iterations: int
    solve_time: float
    t: tuple[np.ndarray, ...]
    x: tuple[np.ndarray, ...]
    parameters: np.ndarray
    stability: str | None = None
    verified_power: float | None = None
    multipliers: np.ndarray | None = None
    residual: float = 0.0
    design_bounds: Mapping[str, tuple[float, float]] = field(
        default_factory=lambda: MappingProxyType({}))
    variables: tuple[DesignVariable, ...] = ()
    untrusted_reason: str | None = None
    limits_note: str = ""
    _warm: Any = field(default=None, repr=False, compare=False)

    @property
    def spectral_radius(self) -> float | None:
        """Largest Floquet multiplier modulus [-] of the verified orbit, else ``None``."""
        return None if self.multipliers is None else float(np.abs(self.multipliers).max())

    @property
    def stable(self) -> bool | None:
        """True for an asymptotically stable verified orbit, ``None`` if not verified."""
        return None if self.stability is None else self.stability == "stable"

    @property
    def unexcited_axes(self) -> tuple[str, ...]:
        """PTO axes that do not move in any scenario: the power does not depend on their
        design variable, so it has no optimum.

        "Does not move": a swing below ``UNEXCITED_ABS`` [rad], or below
        ``UNEXCITED_REL`` times the largest swing of the PTO axes.  The relative test
        makes it robust to round-off at large amplitude: an axis that is at rest by
        symmetry moves only by round-off of the solve, and an axis swinging 1e-4 of
        the main one harvests (power ~ c w^2 A^2) ~1e-8 of its power at comparable
        damping - below the NLP tolerance, so its design variable has no measurable
        optimum either.
        """
        axes = [v.axis for v in self.variables if v.axis is not None] or list(self.damping)
        axes = list(dict.fromkeys(axes))
        swing = {a: max(amp.get(a, 0.0) for amp in self.angle_amplitude) for a in axes}
        floor = max(UNEXCITED_ABS, UNEXCITED_REL * max(swing.values(), default=0.0))
        return tuple(a for a in axes if swing[a] < floor)

    def variable(self, name: str) -> DesignVariable | None:
        """The decision variable called ``name`` (``None`` if unknown)."""
        return next((v for v in self.variables if v.name == name), None)

    @property
    def active_constraints(self) -> tuple[str, ...]:
        """Names ``name[axis]`` of the active constraints, plus design variables at a bound."""
        out = [f"{c.name}[{c.axis}]" for c in self.constraints if c.active]
        still = set(self.unexcited_axes)
        for var in self.variables:
            if var.axis in still:  # no optimum: the bound is not a limitation
                continue
            side = var.at_bound(self.design[var.name])
            if side is not None:
                bound = var.lower if side == "lower" else var.upper
                out.append(f"{var.name} at {side} bound {bound:g}")
        return tuple(out)

    @property
    def violated(self) -> tuple[ConstraintReport, ...]:
        """Constraint groups violated by more than 1e-6 (relative)."""
        return tuple(c for c in self.constraints if c.violation > FEAS_TOL * c.limit)

    def report(self) -> str:
        """Human-readable multi-line summary."""
        lines = [f"model {self.model_name}: PTO {self.pto}, objective {self.objective}"]
        for s in self.scenarios:
            lines.append(f"  scenario {s.describe()}")
        if self.limits_note:
            lines.append(f"  {self.limits_note}")
        if not self.feasible:
            if self.status == "Infeasible_Constraints":
                lines.append("INFEASIBLE: the constraints cannot all be met; smallest "
                             "violations:")
            else:
                lines.append(f"NLP FAILED (IPOPT status {self.status}); violations at the "
                             "last iterate:")
            lines += [f"  {c.describe()}" for c in self.violated] or [
                "  (path constraints met; the dynamics/periodicity equations are violated "
                f"by up to {self.residual:.3g})"]
            return "\n".join(lines)
        if not self.success:
            lines.append(f"NLP FAILED (IPOPT status {self.status}); best feasible point:")
        still = set(self.unexcited_axes)
        idle = " - (axis not excited: the power does not depend on it; no optimum)"
        for k, v in self.damping.items():
            lines.append(f"  damping {k}:" + (idle if k in still else f" {v:.6g} N m s/rad"))
        for k, v in self.load_resistance.items():
            lines.append(f"  load resistance {k}:" + (idle if k in still else f" {v:.6g} ohm"))
        lines.append(f"  mean {self.objective} power: {self.power:.6g} W")
        for i, amp in enumerate(self.angle_amplitude):
            lines.append("  angle amplitude" + (f" (scenario {i})" if len(self.scenarios) > 1
                                                else "") + ": " + ", ".join(
                f"{k} {math.degrees(v):.3f} deg" for k, v in amp.items()))
        lines.append("  active constraints: " + (", ".join(self.active_constraints) or "none"))
        if self.stability is not None:
            msg = f"  periodic orbit: {self.stability}"
            if self.stability == "unstable":
                msg += (" - UNSTABLE periodic orbit (Floquet multiplier modulus "
                        f"{np.abs(self.multipliers).max():.4g} > 1): this steady state "
                        "would not persist")
            lines.append(msg)
        if self.untrusted_reason is not None:
            lines.append(f"  UNTRUSTED: {self.untrusted_reason}")
        if self.verified_power is not None:
            lines.append(f"  verified by shooting: {self.verified_power:.6g} W")
        lines.append(f"  IPOPT: {self.status}, {self.iterations} iterations, "
                     f"{self.solve_time:.3f} s")
        return "\n".join(lines)

    def to_dict(self) -> dict[str, Any]:
        """JSON-serialisable summary (``None`` for the design of an unexcited axis)."""
        still = set(self.unexcited_axes)
        return {
            "model": self.model_name, "pto": self.pto, "objective": self.objective,
            "scenarios": [{"family": s.family, "frequency_hz": s.frequency_hz,
                           "amplitude": s.amplitude,
                           "heading_deg": s.heading_deg,
                           "vertical_amplitude": s.vertical_amplitude, "weight": s.weight}
                          for s in self.scenarios],
            # an unexcited axis has no optimum: null, not a number that looks like one
            "design": {k: (None if (v := self.variable(k)) is not None and v.axis in still
                           else x) for k, x in self.design.items()},
            "damping": {k: (None if k in still else x) for k, x in self.damping.items()},
            "load_resistance": {k: (None if k in still else x)
                                for k, x in self.load_resistance.items()},
            "power": self.power,
            "mean_powers": [dict(m) for m in self.mean_powers],
            "angle_amplitude_deg": [{k: math.degrees(v) for k, v in a.items()}
                                    for a in self.angle_amplitude],
            "constraints": [c.__dict__ for c in self.constraints],
            "active_constraints": list(self.active_constraints),
            "feasible": self.feasible, "success": self.success, "status": self.status,
            "iterations": self.iterations, "solve_time": self.solve_time,
            "stability": self.stability, "verified_power": self.verified_power,
            "spectral_radius": self.spectral_radius, "stable": self.stable,
            "trusted": self.untrusted_reason is None,
            "untrusted_reason": self.untrusted_reason,
            "unexcited_axes": list(self.unexcited_axes),
            "limits": self.limits_note,
        }
