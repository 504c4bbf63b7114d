r"""PTO control beyond constant damping: the value objects and the controllers' torque laws.

A controller sets the PTO torque ``tau`` [N m] of each PTO joint (the torque the PTO
exerts on the joint, so the mechanical power it takes is ``P_m = -tau qd``):

``damping``
    ``tau = -c qd`` (today's constant damping), parameter ``c`` [N m s/rad] >= 0;
``spring-damper``
    ``tau = -c qd - k q`` (reactive impedance control), ``c`` and the PTO spring
    ``k`` [N m/rad] (negative: a softening spring, below resonance);
``saturated``
    saturated velocity feedback ``tau = -tau_s sat(c qd / tau_s)`` with the smooth
    ``sat(x) = x / (1 + x^4)^(1/4)`` and ``tau_s`` the torque limit (needs one);
``declutch``
    a damper engaged for a fraction ``delta`` of each half period around the phase
    ``phi`` of ``2 W t`` (a duty-cycle parametrisation of declutching control):
    ``tau = -c qd s(t)``, ``s = (1 + tanh((cos(2 W t - phi) - cos(pi delta)) / 0.05)) / 2``;
``latch``
    latching: a brake (a damper of :data:`LATCH_BRAKE` times the joint's critical
    damping, not harvested) holds the joint for a fraction ``delta`` of each half period
    around the phase ``phi`` (the same window as ``declutch``), the PTO a damper ``c``
    (``tau = -c qd``) the rest of the time and while latched;
``optimal``
    a free periodic torque history (non-causal: the bound every controller is below).

The generator turns the joint's mechanical power into electrical power at the load
(:class:`Generator`): gear losses ``(1 - eta) P+`` and ``(1/eta - 1) P-`` on the power
flowing in (``P+``) and out (``P-``) of the joint, copper loss ``R i^2`` with the
current ``i = tau / (n N k_t)`` of each of the ``n`` generators (ideal gear ratio
``N``).  So reactive power costs something both ways: the net electrical power is
``P_net = eta P+ - P-/eta - n R i^2``.

:func:`controlled_point` is the model with the controller's torques on its PTO joints
(the NLP's, the time-domain check's and the MPC's dynamics).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import casadi as ca

from ..errors import InputError
from ..prototype import MAXON_DCX22L, GeneratorDatasheet
from ..validation import check_choice, collect

__all__ = ["CONTROLLERS", "DECLUTCH_WIDTH", "IDEAL_GENERATOR", "LATCH_BRAKE", "POWER_FLOWS",
           "ControlLimits", "Generator", "brake_torque", "check_controller",
           "controlled_point", "controller_parameter_names", "controller_torque",
           "saturation"]

CONTROLLERS = ("damping", "spring-damper", "saturated", "declutch", "latch", "optimal")
"""Controller kinds (module docstring)."""
POWER_FLOWS = ("passive", "reactive")
"""``passive``: ``P_m = -tau qd >= 0`` at every instant on every axis; ``reactive``:
power may flow back into the joint."""
DECLUTCH_WIDTH = 0.05
"""Smoothing of the declutching and latching switch (in units of ``cos``) [-]."""
LATCH_BRAKE = 10.0
"""The latching brake's damping in units of the joint's critical damping
``2 sqrt(K M)`` [-]: it holds the joint to a creep of ``K q / c_brake`` (the pendulum's
gravity torque over the brake: ~3 % of the swing over a 0.2 s latch at 0.9 Hz)."""


@dataclass(frozen=True, kw_only=True)
class Generator:
    """The electrical side of one PTO joint: ``count`` generators behind a gearhead.

    Attributes
    ----------
    torque_constant
        ``k_t`` [N m/A] (> 0).
    resistance
        Terminal (copper) resistance ``R`` of one generator [ohm] (>= 0).
    gear_ratio
        Motor turns per joint turn ``N`` [-] (> 0).
    efficiency
        Gearhead efficiency ``eta`` [-] in (0, 1], each way.
    count
        Generators on the joint ``n`` [-] (> 0).
    """

    torque_constant: float
    resistance: float
    gear_ratio: float
    efficiency: float
    count: float = 1.0

    def __post_init__(self) -> None:
        pos = {"lower": 0.0, "lower_inclusive": False}
        with collect() as v:
            vals = {"torque_constant": v.number("torque_constant", self.torque_constant,
                                                "N m/A", **pos),
                    "resistance": v.number("resistance", self.resistance, "ohm", lower=0.0),
                    "gear_ratio": v.number("gear_ratio", self.gear_ratio, "-", **pos),
                    "efficiency": v.number("efficiency", self.efficiency, "-", upper=1.0,
                                           **pos),
                    "count": v.number("count", self.count, "-", **pos)}
        for k, x in vals.items():
            object.__setattr__(self, k, x)

    @classmethod
    def from_datasheet(cls, datasheet: GeneratorDatasheet = MAXON_DCX22L, *,
                       count: float = 1.0) -> Generator:
        """The prototype's Maxon DCX22L + GPX22 44:1 (thesis Appendix F) by default."""
        return cls(torque_constant=datasheet.torque_constant,
                   resistance=datasheet.terminal_resistance,
                   gear_ratio=datasheet.gear_ratio, efficiency=datasheet.gear_efficiency,
                   count=count)

    @property
    def ideal(self) -> bool:
        """Lossless (``R = 0``, ``eta = 1``): the net power is the mechanical power."""
        return self.resistance == 0.0 and self.efficiency == 1.0

    @property
    def torque_per_amp(self) -> float:
        """Joint torque per generator current ``n N k_t`` [N m/A]."""
        return self.count * self.gear_ratio * self.torque_constant

    @property
    def joint_resistance(self) -> float:
        """Copper loss per squared joint torque ``n R / (n N k_t)^2`` [W/(N m)^2]."""
        return self.count * self.resistance / self.torque_per_amp**2

    def describe(self) -> str:
        """One line."""
        if self.ideal:
            return "ideal (lossless) generator: net power = mechanical PTO power"
        return (f"{self.count:g} x generator k_t {self.torque_constant:g} N m/A, "
                f"R {self.resistance:g} ohm, gear {self.gear_ratio:g}:1, "
                f"eta {self.efficiency:g}")


IDEAL_GENERATOR = Generator(torque_constant=1.0, resistance=0.0, gear_ratio=1.0,
                            efficiency=1.0)
"""Lossless: the objective is the mean mechanical PTO power."""


@dataclass(frozen=True, kw_only=True)
class ControlLimits:
    """Limits of a controlled PTO (``None`` switches one off) and the power flow.

    Attributes
    ----------
    max_torque
        ``|tau| <= max_torque`` on every PTO axis [N m].
    max_angle
        ``|q| <= max_angle`` on every harvester joint [rad], in (0, pi).
    max_speed
        ``|qd| <= max_speed`` on every PTO axis [rad/s] (joint side).
    max_current
        ``|i| <= max_current`` per generator [A] (needs a non-ideal :class:`Generator`).
    power_flow
        ``"passive"`` or ``"reactive"`` (:data:`POWER_FLOWS`).
    """

    max_torque: float | None = None
    max_angle: float | None = None
    max_speed: float | None = None
    max_current: float | None = None
    power_flow: str = "reactive"

    def __post_init__(self) -> None:
        pos = {"lower": 0.0, "lower_inclusive": False}
        with collect() as v:
            vals = {
                "max_torque": None if self.max_torque is None else v.number(
                    "max_torque", self.max_torque, "N m", **pos),
                "max_angle": None if self.max_angle is None else v.number(
                    "max_angle", self.max_angle, "rad", upper=math.pi, upper_inclusive=False,
                    **pos),
                "max_speed": None if self.max_speed is None else v.number(
                    "max_speed", self.max_speed, "rad/s", **pos),
                "max_current": None if self.max_current is None else v.number(
                    "max_current", self.max_current, "A", **pos),
            }
            v.choice("power_flow", self.power_flow, POWER_FLOWS)
        for k, x in vals.items():
            object.__setattr__(self, k, x)

    def torque_bound(self, generator: Generator) -> float | None:
        """The tighter of the torque and the current limit, as a joint torque [N m]."""
        bounds = [b for b in (self.max_torque, None if self.max_current is None else
                              self.max_current * generator.torque_per_amp) if b is not None]
        return min(bounds) if bounds else None

    def describe(self) -> str:
        """One line: the enabled limits and the power flow."""
        parts = [f"{lab} {val:g} {unit}" for lab, val, unit in (
            ("|tau|", self.max_torque, "N m"),
            ("|q|", None if self.max_angle is None else math.degrees(self.max_angle), "deg"),
            ("|qd|", self.max_speed, "rad/s"), ("|i|", self.max_current, "A"))
            if val is not None]
        return f"{self.power_flow} power flow; limits: " + (", ".join(parts) or "none")


def saturation(x: Any) -> Any:
    """Smooth unit saturation ``x / (1 + x^4)^(1/4)`` (odd, slope 1 at 0, -> +-1)."""
    return x / (1 + x**4) ** 0.25


def controller_torque(kind: str, params: Any, q: Any, qd: Any, t: Any, omega: Any, *,
                      torque_bound: float | None) -> Any:
    """PTO torque [N m] of one axis under controller ``kind`` (CasADi or float).

    Parameters
    ----------
    kind
        A causal controller of :data:`CONTROLLERS` (not ``optimal``).
    params
        The axis's controller parameters (:func:`controller_parameter_names` order).
    q, qd
        Joint angle [rad] and rate [rad/s].
    t, omega
        Time [s] and excitation angular frequency [rad/s] (``declutch``).
    torque_bound
        Saturation torque [N m] (``saturated``).
    """
    check_choice("controller", kind, CONTROLLERS[:-1])
    c = params[0]
    if kind == "damping":
        return -c * qd
    if kind == "spring-damper":
        return -c * qd - params[1] * q
    if kind == "saturated":
        return -torque_bound * saturation(c * qd / torque_bound)
    if kind == "latch":
        return -c * qd
    return -c * qd * _window(params[1], params[2], t, omega)


def _window(delta: Any, phi: Any, t: Any, omega: Any) -> Any:
    """1 for a fraction ``delta`` of each half period around the phase ``phi`` of
    ``2 omega t``, else 0 (smoothed by :data:`DECLUTCH_WIDTH`)."""
    return 0.5 * (1 + ca.tanh((ca.cos(2 * omega * t - phi) - ca.cos(ca.pi * delta))
                              / DECLUTCH_WIDTH))


def brake_torque(kind: str, params: Any, qd: Any, t: Any, omega: Any, *, brake: float) -> Any:
    """The latching brake's torque [N m] on one axis (0 but for ``latch``): a damper
    ``brake`` [N m s/rad] in the latch window (not harvested: its power is lost)."""
    if kind != "latch":
        return 0 * qd
    return -brake * qd * _window(params[1], params[2], t, omega)


def controller_parameter_names(kind: str) -> tuple[tuple[str, str], ...]:
    """``(name, unit)`` of one axis's controller parameters."""
    return {"damping": (("c", "N m s/rad"),),
            "spring-damper": (("c", "N m s/rad"), ("k", "N m/rad")),
            "saturated": (("c", "N m s/rad"),),
            "declutch": (("c", "N m s/rad"), ("duty", "-"), ("phase", "rad")),
            "latch": (("c", "N m s/rad"), ("duty", "-"), ("phase", "rad")),
            "optimal": ()}[kind]


def check_controller(kind: str, limits: ControlLimits, generator: Generator) -> None:
    """One-line refusal of a controller the limits or the generator cannot take."""
    check_choice("controller", kind, CONTROLLERS)
    if limits.max_current is not None and generator.ideal:
        raise InputError("max_current needs a generator (its torque constant and gear "
                         "ratio turn the current into a joint torque); the ideal "
                         "generator has none")
    if kind == "saturated" and limits.torque_bound(generator) is None:
        raise InputError("controller 'saturated' saturates at the torque limit, and none "
                         "is set: give max_torque [N m] (CLI --max-torque-nm) or "
                         "max_current [A] with a generator")


def controlled_point(model: Any, axes: Sequence[str]) -> ca.Function:
    """``(x, u, p, tau) -> (xdot, [P_base, P_friction, P_pto])``: the model with the PTO
    torques ``tau`` on ``axes`` added (``qdd += M^-1 tau``) and its power outputs at the
    controlled accelerations (the base's work rate contains ``qdd``; 0 where the model
    lacks an output)."""
    m = model
    x, u, p = ca.SX.sym("x", m.n_x), ca.SX.sym("u", m.n_u), ca.SX.sym("p", m.n_p)
    tq = ca.SX.sym("tq", len(axes))
    tau_full = ca.SX.zeros(m.n_q)
    for a_i, a in enumerate(axes):
        tau_full[m.coordinates.index(a)] = tq[a_i]
    xd = m.ode(x, u, p) + ca.vertcat(ca.SX.zeros(m.n_q),
                                     ca.solve(m.mass_matrix(x, u, p), tau_full))
    ex = m.expressions([x[i] for i in range(m.n_q)], [x[m.n_q + i] for i in range(m.n_q)],
                       [xd[m.n_q + i] for i in range(m.n_q)],
                       [u[i] for i in range(m.n_u)], [p[i] for i in range(m.n_p)])
    y, outs = ex["outputs"], list(m.outputs)
    out = ca.vertcat(*[y[outs.index(k)] if k in outs else ca.SX(0.0)
                       for k in ("P_base", "P_friction", "P_pto")])
    return ca.Function("control_point", [x, u, p, tq], [xd, out])
