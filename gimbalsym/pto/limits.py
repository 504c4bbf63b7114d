"""Operating limits of a PTO design and the constraint groups they become in the NLP.

A :class:`Limits` value object says which limits apply (``None`` switches one off);
:func:`constraint_groups` turns it into one :class:`ConstraintGroup` per limit and
axis, carrying the limit in the reported unit (deg, rpm, N m) and in the NLP's
internal unit (rad, rad/s, N m).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..catalogue import MODELS
from ..errors import InputError
from ..prototype import MAXON_DCX22L
from ..validation import collect

__all__ = ["ANGLE_DOMAIN_DEG", "DAMPING_BOUND_FACTOR", "DEFAULT_LIMITS", "FALLBACK_MAX_DAMPING",
           "NO_LIMITS", "ConstraintGroup", "Limits", "constraint_groups", "critical_damping",
           "SPEED_DOMAIN_FACTOR", "damping_bounds", "resolve_limits", "search_domain"]

ANGLE_DOMAIN_DEG = 180.0
"""Search domain of every joint angle in the NLP, ``|q| <= 180 deg``, with or without
limits: the periodic orbits of a hanging harvester that do not pass over the top.
Without it the unlimited NLP can trade collocation infeasibility for unbounded swing
(measured on ``full_gimbal`` at 0.9 Hz, 45 deg, 10 mm with ``NO_LIMITS``: the x 0.1 start
ran 2,538 IPOPT iterations into ``Maximum_Iterations_Exceeded``; bounded, 26)."""

SPEED_DOMAIN_FACTOR = 4.0
"""Speed search domain of a joint, in natural frequencies (:func:`search_domain`).  With
the angle domain alone a x 4 start of the same point ended on a spurious collocation
orbit claiming 0.918 W at ``|qd|`` up to 294 rad/s (CVODES shooting of the design:
0.027 W), and the x 3 start took 585 iterations (27 with the speed domain)."""

DAMPING_BOUND_FACTOR = 10.0
"""Default upper bound of a joint's PTO damping, in critical dampings of the joint
linearised at ``x = 0`` (:func:`critical_damping`): the resistive optimum
``|k/W - I W|`` of a 1-DOF joint is below it for excitation frequencies down to 1/20 of
the natural frequency; far above it the joint is locked and harvests nothing."""

FALLBACK_MAX_DAMPING = 50.0
"""Damping bound [N m s/rad] of a joint without restoring stiffness at ``x = 0``."""


@dataclass(frozen=True, kw_only=True)
class Limits:
    """Operating limits of the PTO design (``None`` switches a limit off).

    Attributes
    ----------
    max_angle_deg
        Maximum swing angle of every joint [deg] (default 60), in (0, 180).
    max_motor_speed_rpm
        Maximum generator (motor-shaft) speed [rpm] (Appendix F: maximum permissible
        motor speed 7160 rpm; below the gearhead's 10000 rpm continuous input speed).
    max_peak_torque
        Gearhead output (joint) torque, peak [N m] (Appendix F: 0.9 intermittent).
    max_rms_torque
        Gearhead output torque, RMS over the period [N m] (Appendix F: 0.7 continuous).
    max_damping
        Upper bound of the linear PTO damping search [N m s/rad]; ``None`` (default):
        :data:`DAMPING_BOUND_FACTOR` critical dampings of each joint
        (:func:`damping_bounds`).
    max_load_resistance
        Upper bound of the load-resistance search [ohm].
    """

    max_angle_deg: float | None = 60.0
    max_motor_speed_rpm: float | None = MAXON_DCX22L.max_speed_rpm
    max_peak_torque: float | None = MAXON_DCX22L.max_intermittent_torque
    max_rms_torque: float | None = MAXON_DCX22L.max_continuous_torque
    max_damping: float | None = None
    max_load_resistance: float = 1.0e4

    def __post_init__(self) -> None:
        positive = {"lower": 0.0, "lower_inclusive": False}
        with collect() as v:
            checked = {
                "max_angle_deg": (v.number("max_angle_deg", self.max_angle_deg, "deg",
                                           upper=180.0, upper_inclusive=False, **positive)
                                  if self.max_angle_deg is not None else None),
                "max_motor_speed_rpm": (v.number("max_motor_speed_rpm", self.max_motor_speed_rpm,
                                                 "rpm", **positive)
                                        if self.max_motor_speed_rpm is not None else None),
                "max_peak_torque": (v.number("max_peak_torque", self.max_peak_torque, "N m",
                                             **positive)
                                    if self.max_peak_torque is not None else None),
                "max_rms_torque": (v.number("max_rms_torque", self.max_rms_torque, "N m",
                                            **positive)
                                   if self.max_rms_torque is not None else None),
                "max_damping": (v.number("max_damping", self.max_damping, "N m s/rad",
                                         **positive)
                                if self.max_damping is not None else None),
                "max_load_resistance": v.number("max_load_resistance",
                                                self.max_load_resistance, "ohm", **positive),
            }
        for name, value in checked.items():  # store plain floats (numpy scalars, ints)
            object.__setattr__(self, name, value)

    def describe(self) -> str:
        """The enabled operating limits, one line (``"none"`` if every one is off)."""
        parts = [f"{label} {value:g} {unit}" for label, value, unit in (
            ("swing", self.max_angle_deg, "deg"),
            ("motor speed", self.max_motor_speed_rpm, "rpm"),
            ("peak torque", self.max_peak_torque, "N m"),
            ("RMS torque", self.max_rms_torque, "N m")) if value is not None]
        return ", ".join(parts) or "none"


DEFAULT_LIMITS = Limits()
"""Thesis defaults: 60 deg swing, Appendix F generator speed and gearhead torque limits."""

NO_LIMITS = Limits(max_angle_deg=None, max_motor_speed_rpm=None, max_peak_torque=None,
                   max_rms_torque=None)
"""Only the design-variable search bounds."""


@dataclass(frozen=True)
class ConstraintGroup:
    """One limit on one axis, as the NLP enforces it (one slack variable per group).

    Attributes
    ----------
    name
        ``"max_angle"``, ``"max_motor_speed"``, ``"max_peak_torque"`` or
        ``"max_rms_torque"``.
    axis
        Joint name.
    limit
        Limit in ``unit``.
    unit
        Reported unit: ``"deg"``, ``"rpm"`` or ``"N m"``.
    internal_limit
        Limit in the NLP's unit: rad, rad/s (joint rate) or N m.
    to_unit
        Factor converting an internal value (or slack) into ``unit``.
    """

    name: str
    axis: str
    limit: float
    unit: str
    internal_limit: float
    to_unit: float


def constraint_groups(limits: Limits, coordinates: tuple[str, ...], axes: tuple[str, ...], *,
                      gear_ratio: float | None) -> tuple[ConstraintGroup, ...]:
    """The enabled constraint groups: angle on every joint, the rest on the PTO axes.

    Parameters
    ----------
    limits
        The limits.
    coordinates
        Every joint of the model (the swing-angle limit applies to all).
    axes
        PTO joints.
    gear_ratio
        Motor turns per joint turn [-]; ``None`` if the model has no gearhead (the
        motor-speed limit is then dropped).
    """
    out: list[ConstraintGroup] = []
    if limits.max_angle_deg is not None:
        a = limits.max_angle_deg
        out += [ConstraintGroup("max_angle", c, a, "deg", math.radians(a), 180 / math.pi)
                for c in coordinates]
    if limits.max_motor_speed_rpm is not None and gear_ratio is not None:
        rpm = limits.max_motor_speed_rpm
        per_rad_s = gear_ratio * 60 / (2 * math.pi)  # joint rad/s -> motor rpm
        out += [ConstraintGroup("max_motor_speed", a, rpm, "rpm", rpm / per_rad_s, per_rad_s)
                for a in axes]
    if limits.max_peak_torque is not None:
        t = limits.max_peak_torque
        out += [ConstraintGroup("max_peak_torque", a, t, "N m", t, 1.0) for a in axes]
    if limits.max_rms_torque is not None:
        t = limits.max_rms_torque
        out += [ConstraintGroup("max_rms_torque", a, t, "N m", t, 1.0) for a in axes]
    return tuple(out)


def _stiffness_inertia(model: Any, parameters: Mapping[str, float] | None
                       ) -> dict[str, tuple[float, float]]:
    """``(K_ii, M_ii)`` of each coordinate linearised at ``x = 0``, ``u = 0``
    (``K = -M d(qdd)/dq``)."""
    n = model.n_q
    x, u = np.zeros(model.n_x), np.zeros(model.n_u)
    p = model.parameter_vector(dict(parameters or {}))
    M = np.asarray(model.mass_matrix(x, u, p), dtype=float).reshape(n, n)
    A = np.asarray(model.jac_x(x, u, p), dtype=float)
    K = -M @ A[n:, :n]
    return {c: (float(K[i, i]), float(M[i, i])) for i, c in enumerate(model.coordinates)}


def critical_damping(model: Any, parameters: Mapping[str, float] | None = None
                     ) -> dict[str, float]:
    """Critical damping ``2 sqrt(K_ii M_ii)`` [N m s/rad] of each coordinate of ``model``
    linearised at ``x = 0``, ``u = 0`` (``K = -M d(qdd)/dq``); 0 where ``K_ii <= 0``
    (no restoring stiffness: an inverted or free joint).

    Parameters
    ----------
    model
        Numeric model.
    parameters
        Parameter overrides (name -> SI).
    """
    return {c: 2 * math.sqrt(k * m) if k > 0 and m > 0 else 0.0
            for c, (k, m) in _stiffness_inertia(model, parameters).items()}


def search_domain(model: Any, joints: Sequence[str],
                  parameters: Mapping[str, float] | None = None, *,
                  groups: Sequence[ConstraintGroup] = ()) -> dict[str, float]:
    """Bounds ``|x_i| <= b_i`` of the NLP's states, state name -> ``b_i`` [rad, rad/s].

    It closes what the limits leave open: every joint angle without a swing limit within
    :data:`ANGLE_DOMAIN_DEG`; the speed of a joint with restoring stiffness and without
    a motor-speed limit within :data:`SPEED_DOMAIN_FACTOR` natural frequencies
    ``sqrt(K_ii / M_ii)`` (twice the top speed ``2 sqrt(K_ii / M_ii)`` of a free swing
    reaching 180 deg).  A search domain, not a limit: an orbit on its edge is still an
    exact periodic orbit.

    Parameters
    ----------
    model, joints
        The model and its harvester joints.
    parameters
        Parameter overrides (name -> SI).
    groups
        The problem's constraint groups (states they bound get no domain bound).
    """
    limited = {g.axis if g.name == "max_angle" else f"{g.axis}_dot" for g in groups
               if g.name in ("max_angle", "max_motor_speed")}
    out = {}
    for c, (k, m) in _stiffness_inertia(model, parameters).items():
        if c in joints:
            out[c] = math.radians(ANGLE_DOMAIN_DEG)
            if k > 0 and m > 0:
                out[f"{c}_dot"] = SPEED_DOMAIN_FACTOR * math.sqrt(k / m)
    return {name: b for name, b in out.items() if name not in limited}


def damping_bounds(limits: Limits, model: Any, axes: Sequence[str],
                   parameters: Mapping[str, float] | None = None) -> dict[str, float]:
    """Upper bound of each PTO axis's damping search [N m s/rad]: ``limits.max_damping``
    if given, else :data:`DAMPING_BOUND_FACTOR` critical dampings
    (:data:`FALLBACK_MAX_DAMPING` without restoring stiffness)."""
    if limits.max_damping is not None:
        return dict.fromkeys(axes, float(limits.max_damping))
    crit = critical_damping(model, parameters)
    return {a: DAMPING_BOUND_FACTOR * crit[a] if crit[a] > 0 else FALLBACK_MAX_DAMPING
            for a in axes}


def resolve_limits(model: Any, limits: Limits | None) -> tuple[Limits, str]:
    """The limits of a PTO problem and the line stating them (the one rule).

    Given limits apply as given.  Without them, a catalogue model (loaded from its
    artefact, :mod:`gimbalsym.catalogue`) models the thesis prototype and gets its
    limits, :data:`DEFAULT_LIMITS`; any other model gets none, :data:`NO_LIMITS` (the
    prototype's motor and gearhead are not the user's hardware).

    Parameters
    ----------
    model
        Numeric model.
    limits
        The caller's limits, or ``None`` for the rule above.
    """
    if limits is not None:
        if not isinstance(limits, Limits):
            raise InputError(f"limits = {limits!r} is not valid; give a "
                             "gimbalsym.pto.Limits (or None for the model's default)")
        return limits, f"limits as given: {limits.describe()}"
    if model.name in MODELS and getattr(model, "artefact_hash", None) is not None:
        return DEFAULT_LIMITS, (f"limits of the thesis prototype (default for catalogue "
                                f"model {model.name!r}): {DEFAULT_LIMITS.describe()}")
    return NO_LIMITS, (f"no operating limits: model {model.name!r} is not a catalogue "
                       "model and none were given (pass limits=Limits(...) for your "
                       "hardware)")
