"""Result of a PTO control optimisation: powers, losses, binding limits, time-domain check."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import numpy as np

from .scenario import Scenario

__all__ = ["BIND_RTOL", "VERIFY_RTOL", "ControlResult", "assemble"]

BIND_RTOL = 1e-3
"""A limit binds when the motion reaches it within this fraction."""
VERIFY_RTOL = 0.01
"""The time-domain net power must reproduce the NLP's within this fraction."""


@dataclass(frozen=True)
class ControlResult:
    """An optimised PTO controller at one operating point.

    Attributes
    ----------
    model_name, controller, power_flow
        Problem identity.
    generator, limits
        One-line descriptions of the generator and the limits.
    scenario
        The operating point.
    parameters
        Controller parameters ``name[axis]`` -> value (SI, ``parameter_units``).
    parameter_units
        Parameter name -> unit.
    net_power
        Mean net electrical power at the load [W] (the objective; the mechanical PTO
        power for an ideal generator).
    mechanical_power
        Axis -> mean mechanical PTO power ``-tau qd`` [W].
    power_back
        Mean power flowing back from the PTO into the joints [W] (>= 0).
    copper_loss, gear_loss
        Mean losses [W].
    peaks
        Axis -> ``{"torque" [N m], "speed" [rad/s], "current" [A]}`` peaks; joint ->
        ``{"angle" [rad]}`` for every harvester joint.
    binding
        The limits the optimum reaches (``max_torque[theta_p]``, ...).
    success, status, iterations, solve_time
        IPOPT outcome (all starts), wall time [s].
    t, x
        Knot and collocation times [s] and states ``(n_pts, n_x)``.
    t_control, torque, pto_power
        Collocation times [s], PTO torques ``(n_axes, n_col)`` [N m] and mechanical PTO
        powers ``-tau qd`` there [W].
    parameter_vector
        The model parameter vector of the NLP (to re-simulate).
    verified_power
        Time-domain mean net power [W] (``None`` if not verified).
    stability, spectral_radius
        Floquet stability of the time-domain periodic orbit.
    audit
        Time-domain period means [W]: ``base`` (power from the excitation),
        ``friction``, ``mechanical`` (into the PTO), ``net``, ``copper``, ``gear``,
        ``back`` and the residual ``base - friction - mechanical``.
    untrusted_reason
        Why the time domain does not confirm the optimum, else ``None``.
    """

    model_name: str
    controller: str
    power_flow: str
    generator: str
    limits: str
    scenario: Scenario
    parameters: Mapping[str, float]
    parameter_units: Mapping[str, str]
    net_power: float
    mechanical_power: Mapping[str, float]
    power_back: float
    copper_loss: float
    gear_loss: float
    peaks: Mapping[str, Mapping[str, float]]
    binding: tuple[str, ...]
    success: bool
    status: str
    iterations: int
    solve_time: float
    t: np.ndarray
    x: np.ndarray
    t_control: np.ndarray
    torque: np.ndarray
    pto_power: np.ndarray
    parameter_vector: np.ndarray
    verified_power: float | None = None
    stability: str | None = None
    spectral_radius: float | None = None
    audit: Mapping[str, float] = field(default_factory=lambda: MappingProxyType({}))
    untrusted_reason: str | None = None

    @property
    def trusted(self) -> bool:
        """Converged and confirmed by the time domain (when verified)."""
        return self.success and self.untrusted_reason is None

    def report(self, *, reference: ControlResult | None = None) -> str:
        """Human-readable summary (with ``reference``: the damper's power beside)."""
        lines = [f"model {self.model_name}: controller {self.controller}, "
                 f"{self.power_flow} power flow", f"  scenario {self.scenario.describe()}",
                 f"  generator: {self.generator}", f"  {self.limits}"]
        if not self.success:
            lines.append(f"NLP FAILED (IPOPT status {self.status})")
        for k, v in self.parameters.items():
            lines.append(f"  {k} = {v:.6g} {self.parameter_units[k]}")
        lines.append(f"  mean net electrical power: {self.net_power:.6g} W")
        if reference is not None and reference.net_power > 0:
            lines.append(f"    vs constant damping {reference.net_power:.6g} W "
                         f"(x {self.net_power / reference.net_power:.4g})")
        lines.append("  mean mechanical PTO power: " + ", ".join(
            f"{a} {p:.6g} W" for a, p in self.mechanical_power.items()))
        lines.append(f"  power flowing back into the joints: {self.power_back:.6g} W; "
                     f"copper loss {self.copper_loss:.6g} W, gear loss {self.gear_loss:.6g} W")
        for a, pk in self.peaks.items():
            lines.append(f"  peaks {a}: " + ", ".join(
                f"{k} {math.degrees(v):.4g} deg" if k == "angle" else
                f"{k} {v:.4g} {dict(torque='N m', speed='rad/s', current='A')[k]}"
                for k, v in pk.items()))
        lines.append("  binding limits: " + (", ".join(self.binding) or "none"))
        if self.verified_power is not None:
            lines.append(f"  time domain (CVODES shooting): {self.verified_power:.6g} W, "
                         f"orbit {self.stability} (|mu| max {self.spectral_radius:.4g}), "
                         f"energy audit residual {self.audit.get('residual', math.nan):.3g} W")
        if self.untrusted_reason is not None:
            lines.append(f"  UNTRUSTED: {self.untrusted_reason}")
        lines.append(f"  IPOPT: {self.status}, {self.iterations} iterations, "
                     f"{self.solve_time:.3f} s")
        return "\n".join(lines)

    def to_dict(self) -> dict[str, Any]:
        """JSON-serialisable summary (units in the key names)."""
        return {
            "model": self.model_name, "controller": self.controller,
            "power_flow": self.power_flow, "generator": self.generator, "limits": self.limits,
            "scenario": {"family": self.scenario.family,
                         "freq_hz": self.scenario.frequency_hz,
                         "amplitude_m": self.scenario.amplitude,
                         "heading_deg": self.scenario.heading_deg},
            "parameters": dict(self.parameters), "parameter_units": dict(self.parameter_units),
            "net_power_w": self.net_power, "mechanical_power_w": dict(self.mechanical_power),
            "power_back_w": self.power_back, "copper_loss_w": self.copper_loss,
            "gear_loss_w": self.gear_loss,
            "peaks": {a: dict(p) for a, p in self.peaks.items()},
            "binding_limits": list(self.binding), "success": self.success,
            "status": self.status, "iterations": self.iterations,
            "solve_time_s": self.solve_time, "verified_power_w": self.verified_power,
            "stability": self.stability, "spectral_radius": self.spectral_radius,
            "audit_w": dict(self.audit), "trusted": self.trusted,
            "untrusted_reason": self.untrusted_reason,
        }


def assemble(problem: Any, sc: Scenario, w: np.ndarray, *, success: bool, status: str,
             iterations: int, elapsed: float) -> ControlResult:
    """The :class:`ControlResult` of the decision vector ``w`` of ``problem``."""
    pr, m = problem, problem.model
    w = w.copy()
    w[:pr.n_c] = np.clip(w[:pr.n_c], pr.lbw[:pr.n_c], pr.ubw[:pr.n_c])  # IPOPT's ~1e-8
    p1 = pr.nlp_parameters(sc)
    net, pm, back, copper, gear, TQ, _ = (np.asarray(v) for v in pr.post(w, p1))
    net, back, copper, gear = (v.item() for v in (net, back, copper, gear))
    TQ = np.atleast_2d(TQ)
    X = w[pr.n_c:pr.n_c + m.n_x * pr.n_pts].reshape((m.n_x, -1), order="F")
    lim, gen = pr.limits, pr.generator
    peaks: dict[str, dict[str, float]] = {}
    binding = []
    for j in pr.joints:
        q = float(np.abs(X[m.coordinates.index(j)]).max())
        peaks[j] = {"angle": q}
        if lim.max_angle is not None and q >= lim.max_angle * (1 - BIND_RTOL):
            binding.append(f"max_angle[{j}]")
    for a_i, a in enumerate(pr.axes):
        tq = float(np.abs(TQ[a_i]).max())
        qd = float(np.abs(X[m.n_q + m.coordinates.index(a)]).max())
        pk = peaks.setdefault(a, {}) | {"torque": tq, "speed": qd}
        if not gen.ideal:
            pk["current"] = tq / gen.torque_per_amp
        peaks[a] = pk
        bound = pr.torque_bound
        if bound is not None and tq >= bound * (1 - BIND_RTOL):
            cur = lim.max_current is not None and (
                lim.max_torque is None or lim.max_current * gen.torque_per_amp < lim.max_torque)
            binding.append(f"{'max_current' if cur else 'max_torque'}[{a}]")
        if lim.max_speed is not None and qd >= lim.max_speed * (1 - BIND_RTOL):
            binding.append(f"max_speed[{a}]")
    qd_col = np.array([X[m.n_q + m.coordinates.index(a)][_col_index(pr)] for a in pr.axes])
    pmc = -TQ * qd_col
    if lim.power_flow == "passive" and pr.controller == "optimal":
        # the free torque idles (P_m = 0 while the joint moves) where the passive flow binds
        idle = (np.abs(pmc) <= 1e-6 * max(np.abs(pmc).max(), 1e-300)) & (
            np.abs(qd_col) > 1e-3 * np.abs(qd_col).max(axis=1, keepdims=True))
        for a_i, a in enumerate(pr.axes):
            if idle[a_i].any():
                binding.append(f"passive[{a}] ({int(idle[a_i].sum())} of {pr.n_col} points "
                               "idle)")
    names = pr.parameter_names
    period = sc.period
    N, d = pr.n_intervals, pr.degree
    t = np.array([(k + pr.tau[j]) * period / N for k in range(N) for j in range(d + 1)])
    X.setflags(write=False)
    return ControlResult(
        model_name=m.name, controller=pr.controller,
        # damping, saturated, declutching, latching (and k = 0) are passive by
        # construction
        power_flow=(lim.power_flow if pr.controller in ("optimal", "spring-damper")
                    else "passive"),
        generator=gen.describe(), limits=lim.describe(), scenario=sc,
        parameters=MappingProxyType({n: float(v) for n, v in zip(names, w[:pr.n_c])}),
        parameter_units=MappingProxyType(dict(zip(names, pr.parameter_units))),
        net_power=float(net), mechanical_power=MappingProxyType(
            {a: float(v) for a, v in zip(pr.axes, np.ravel(pm))}),
        power_back=max(float(back), 0.0), copper_loss=float(copper), gear_loss=float(gear),
        peaks=MappingProxyType({k: MappingProxyType(v) for k, v in peaks.items()}),
        binding=tuple(binding), success=bool(success), status=status,
        iterations=int(iterations), solve_time=float(elapsed), t=t, x=X.T,
        t_control=pr._s_col * period, torque=TQ, pto_power=pmc, parameter_vector=pr.fixed_for(sc))


def _col_index(pr: Any) -> list[int]:
    d = pr.degree
    return [k * (d + 1) + j for k in range(pr.n_intervals) for j in range(1, d + 1)]
