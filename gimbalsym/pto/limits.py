"""Operating limits of a PTO design and the constraint groups they become in the NLP.

A :class:`Limits` value object says which limits apply (``None`` switches one off);
:func:`constraint_groups` turns it into one :class:`ConstraintGroup` per limit and
axis, carrying the limit in the reported unit (deg, rpm, N m) and in the NLP's
internal unit (rad, rad/s, N m).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..prototype import MAXON_DCX22L
from ..validation import collect

__all__ = ["DEFAULT_LIMITS", "NO_LIMITS", "ConstraintGroup", "Limits", "constraint_groups"]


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
        Upper bound of the linear PTO damping search [N m s/rad].
    max_load_resistance
        Upper bound of the load-resistance search [ohm].
    """

    max_angle_deg: float | None = 60.0
    max_motor_speed_rpm: float | None = MAXON_DCX22L.max_speed_rpm
    max_peak_torque: float | None = MAXON_DCX22L.max_intermittent_torque
    max_rms_torque: float | None = MAXON_DCX22L.max_continuous_torque
    max_damping: float = 50.0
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
                "max_damping": v.number("max_damping", self.max_damping, "N m s/rad",
                                        **positive),
                "max_load_resistance": v.number("max_load_resistance",
                                                self.max_load_resistance, "ohm", **positive),
            }
        for name, value in checked.items():  # store plain floats (numpy scalars, ints)
            object.__setattr__(self, name, value)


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
