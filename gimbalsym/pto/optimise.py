"""Optimal PTO damping over the nonlinear periodic steady state (CasADi + IPOPT).

One NLP per operating point (or one NLP over several *scenarios* sharing the design,
for a frequency band): the periodic response over one excitation period is
discretised by direct collocation (Legendre points, ``degree`` per interval,
``n_intervals`` intervals, time normalised by the period ``T = 2 pi / W``) with the
periodicity condition ``x(T) = x(0)``.  The excitation phase is fixed by the harmonic
base motion of thesis eqs. 5.28-5.31, so the periodic orbit is isolated.

Decision variables
------------------
``pto="linear"``
    the linear PTO damping ``c_pto_<q> >= 0`` [N m s/rad] of each axis;
``pto="generator"``
    the load resistance ``R_load_<q> >= 0`` [ohm] of the datasheet generator
    (``n_gen_<q>`` generators per joint, default 1; Maxon DCX22L + 44:1 gearhead);
``pto="reactive"``
    a free PTO torque history per axis (the complex-conjugate / reactive control
    upper bound of thesis Section 2.1.4);

plus optional extra model parameters (co-design: pendulum length, mass).

Objectives
----------
``"mechanical"`` the mean PTO (joint) power ``P_pto`` [W]; ``"electrical"`` the mean
power dissipated in the load resistors ``P_load`` [W] (generator only).

Constraints (each optional, see :class:`Limits`)
-------------------------------------------------
swing angle ``|q| <= max_angle``; generator speed ``N |qd| <= max_motor_speed``;
gearhead output torque ``|tau_pto| <= max_peak_torque`` (intermittent) and
``rms(tau_pto) <= max_rms_torque`` (continuous), on every PTO axis.

Coulomb friction enters in the model's smooth form ``tau_c tanh(qd / w)``; the NLP
uses ``friction_width`` ``w`` (default 0.05 rad/s, replacing the model's 1e-3 rad/s
which collocation cannot resolve).  Verification simulations must use the same
parameter vector (:attr:`PTOOptimum.parameters`).

If the constraints cannot be met, a feasibility problem minimising the constraint
violations (slack variables, scaled by each limit) is solved and the violated
constraints are reported by name and amount.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from types import MappingProxyType
from typing import Any

import casadi as ca
import numpy as np

from ..errors import GimbalsymError
from ..numeric.model import NumericModel
from ..prototype import MAXON_DCX22L

PTO_KINDS = ("linear", "generator", "reactive")
OBJECTIVES = ("mechanical", "electrical")
_ACTIVE_RTOL = 1e-3
_FEAS_TOL = 1e-6
_PENALTY = 1.0e3


class PTOOptimisationError(GimbalsymError, RuntimeError):
    """The PTO optimisation could not produce a result."""


def _check_limit(name: str, value: float | None, unit: str) -> float | None:
    if value is None:
        return None
    v = float(value)
    if not (math.isfinite(v) and v > 0):
        raise ValueError(f"{name} must be None or finite and > 0 {unit}, got {value!r}")
    return v


@dataclass(frozen=True, kw_only=True)
class Limits:
    """Operating limits of the PTO design (``None`` switches a limit off).

    Attributes
    ----------
    max_angle_deg
        Maximum swing angle of every joint [deg] (default 60).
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
        ang = _check_limit("max_angle_deg", self.max_angle_deg, "deg")
        if ang is not None and ang >= 180:
            raise ValueError(f"max_angle_deg must be < 180 deg, got {ang}")
        _check_limit("max_motor_speed_rpm", self.max_motor_speed_rpm, "rpm")
        _check_limit("max_peak_torque", self.max_peak_torque, "N m")
        _check_limit("max_rms_torque", self.max_rms_torque, "N m")
        _check_limit("max_damping", self.max_damping, "N m s/rad")
        _check_limit("max_load_resistance", self.max_load_resistance, "ohm")


DEFAULT_LIMITS = Limits()
"""Thesis defaults: 60 deg swing, Appendix F generator speed and gearhead torque limits."""

NO_LIMITS = Limits(max_angle_deg=None, max_motor_speed_rpm=None, max_peak_torque=None,
                   max_rms_torque=None)


@dataclass(frozen=True, kw_only=True)
class Scenario:
    """One harmonic operating point (thesis eqs. 5.28-5.31).

    Attributes
    ----------
    frequency_hz
        Excitation frequency [Hz] (> 0).
    amplitude
        Horizontal base displacement amplitude ``X_o`` [m] (>= 0).
    heading_deg
        Heading ``mu`` [deg].
    vertical_amplitude
        Vertical amplitude ``Z_o`` [m] (>= 0).
    weight
        Weight in the scenario-averaged objective [-] (> 0).
    """

    frequency_hz: float
    amplitude: float
    heading_deg: float = 0.0
    vertical_amplitude: float = 0.0
    weight: float = 1.0

    def __post_init__(self) -> None:
        if not (math.isfinite(self.frequency_hz) and self.frequency_hz > 0):
            raise ValueError(f"frequency_hz must be finite and > 0 Hz, got {self.frequency_hz}")
        if not (math.isfinite(self.amplitude) and self.amplitude >= 0):
            raise ValueError(f"amplitude must be finite and >= 0 m, got {self.amplitude}")
        if not math.isfinite(self.heading_deg):
            raise ValueError(f"heading_deg must be finite [deg], got {self.heading_deg}")
        if not (math.isfinite(self.vertical_amplitude) and self.vertical_amplitude >= 0):
            raise ValueError(f"vertical_amplitude must be >= 0 m, got {self.vertical_amplitude}")
        if not (math.isfinite(self.weight) and self.weight > 0):
            raise ValueError(f"weight must be finite and > 0, got {self.weight}")

    @property
    def omega(self) -> float:
        """Angular frequency [rad/s]."""
        return 2 * math.pi * self.frequency_hz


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
    _warm: Any = field(default=None, repr=False, compare=False)

    @property
    def active_constraints(self) -> tuple[str, ...]:
        """Names ``name[axis]`` of the active constraints, plus design variables at a bound."""
        out = [f"{c.name}[{c.axis}]" for c in self.constraints if c.active]
        for k, v in self.design.items():
            lo, hi = self.design_bounds.get(k, (0.0, math.inf))
            if v <= lo + 1e-7 * max(1.0, abs(lo)):
                out.append(f"{k} at lower bound {lo:g}")
            elif v >= hi - 1e-7 * max(1.0, abs(hi)):
                out.append(f"{k} at upper bound {hi:g}")
        return tuple(out)

    @property
    def violated(self) -> tuple[ConstraintReport, ...]:
        """Constraint groups violated by more than 1e-6 (relative)."""
        return tuple(c for c in self.constraints if c.violation > _FEAS_TOL * c.limit)

    def report(self) -> str:
        """Human-readable multi-line summary."""
        lines = [f"model {self.model_name}: PTO {self.pto}, objective {self.objective}"]
        for s in self.scenarios:
            lines.append(f"  scenario f={s.frequency_hz:g} Hz, X_o={s.amplitude:g} m, "
                         f"mu={s.heading_deg:g} deg")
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
        still = {k for k in self.damping
                 if max(a.get(k, 0.0) for a in self.angle_amplitude) < 1e-6}
        for k, v in self.damping.items():
            note = " (axis not excited: the power does not depend on it)" if k in still else ""
            lines.append(f"  damping {k}: {v:.6g} N m s/rad{note}")
        for k, v in self.load_resistance.items():
            lines.append(f"  load resistance {k}: {v:.6g} ohm")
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
        if self.verified_power is not None:
            lines.append(f"  verified by shooting: {self.verified_power:.6g} W")
        lines.append(f"  IPOPT: {self.status}, {self.iterations} iterations, "
                     f"{self.solve_time:.3f} s")
        return "\n".join(lines)

    def to_dict(self) -> dict[str, Any]:
        """JSON-serialisable summary."""
        return {
            "model": self.model_name, "pto": self.pto, "objective": self.objective,
            "scenarios": [s.__dict__ for s in self.scenarios],
            "design": dict(self.design), "damping": dict(self.damping),
            "load_resistance": dict(self.load_resistance), "power": self.power,
            "mean_powers": [dict(m) for m in self.mean_powers],
            "angle_amplitude_deg": [{k: math.degrees(v) for k, v in a.items()}
                                    for a in self.angle_amplitude],
            "constraints": [c.__dict__ for c in self.constraints],
            "active_constraints": list(self.active_constraints),
            "feasible": self.feasible, "success": self.success, "status": self.status,
            "iterations": self.iterations, "solve_time": self.solve_time,
            "stability": self.stability, "verified_power": self.verified_power,
        }


def _collocation(degree: int, scheme: str):
    tau = np.append(0.0, ca.collocation_points(degree, scheme))
    C = np.zeros((degree + 1, degree + 1))
    D = np.zeros(degree + 1)
    B = np.zeros(degree + 1)
    for j in range(degree + 1):
        p = np.poly1d([1.0])
        for r in range(degree + 1):
            if r != j:
                p *= np.poly1d([1.0, -tau[r]]) / (tau[j] - tau[r])
        D[j] = p(1.0)
        dp = np.polyder(p)
        for r in range(degree + 1):
            C[j, r] = dp(tau[r])
        B[j] = np.polyint(p)(1.0)
    return tau, C, D, B


def _sym_inputs(model, t, omega, amp, heading, zamp):
    from ..excitation import PIVOT_CHANNELS, HarmonicExcitation, InputMap

    theta = HarmonicExcitation.family_theta(amplitude=amp, omega=omega, heading_rad=heading,
                                            vertical_amplitude=zamp)
    return InputMap(model.inputs, PIVOT_CHANNELS).apply(
        HarmonicExcitation.family_expression(t, theta))


class PTOProblem:
    """A reusable PTO-design NLP (build once, solve for many operating points).

    Parameters
    ----------
    model
        Catalogue model with pivot inputs (``driven_pendulum``, ``gimbal_2dof``,
        ``full_gimbal``, ...) or any object with the same interface.
    parameters
        Fixed parameter overrides (e.g. viscous damping, Coulomb torques).
    pto
        ``"linear"``, ``"generator"`` or ``"reactive"`` (see module docstring).
    objective
        ``"mechanical"`` or ``"electrical"`` (generator only).
    axes
        PTO joints (default: every coordinate with a ``c_pto_<q>`` parameter).
    n_gen
        Generators per PTO joint (generator mode) [-].
    limits
        :class:`Limits`.
    n_intervals, degree
        Collocation intervals per period and Legendre degree.
    friction_width
        Smooth-sign width of the Coulomb friction [rad/s] (``None``: keep the model's).
    n_scenarios
        Operating points solved simultaneously (sharing the design).
    extra_design
        Additional model parameters as decision variables: name -> (lower, upper)
        bounds (co-design).
    derived
        Callable mapping the symbolic parameter dictionary to overrides of dependent
        parameters (e.g. ``{"I_p": m_p * l_p**2 + I_hub}``).
    ipopt_options
        Extra IPOPT options.
    """

    def __init__(
        self,
        model: NumericModel,
        *,
        parameters: Mapping[str, float] | None = None,
        pto: str = "linear",
        objective: str = "mechanical",
        axes: Sequence[str] | None = None,
        n_gen: float = 1.0,
        limits: Limits = Limits(),
        n_intervals: int = 40,
        degree: int = 3,
        friction_width: float | None = 0.05,
        n_scenarios: int = 1,
        extra_design: Mapping[str, tuple[float, float]] | None = None,
        derived: Callable[[Mapping[str, Any]], Mapping[str, Any]] | None = None,
        ipopt_options: Mapping[str, Any] | None = None,
    ) -> None:
        if pto not in PTO_KINDS:
            raise ValueError(f"pto must be one of {PTO_KINDS}, got {pto!r}")
        if objective not in OBJECTIVES:
            raise ValueError(f"objective must be one of {OBJECTIVES}, got {objective!r}")
        if objective == "electrical" and pto != "generator":
            raise ValueError("objective='electrical' needs pto='generator' (the load power of "
                             "the datasheet generator); a linear damper has no electrical side")
        if not (isinstance(n_intervals, int) and n_intervals >= 4):
            raise ValueError(f"n_intervals must be an integer >= 4, got {n_intervals!r}")
        if not (isinstance(degree, int) and 1 <= degree <= 9):
            raise ValueError(f"degree must be an integer in [1, 9], got {degree!r}")
        if not (isinstance(n_scenarios, int) and n_scenarios >= 1):
            raise ValueError(f"n_scenarios must be an integer >= 1, got {n_scenarios!r}")
        if friction_width is not None and not (friction_width >= 0):
            raise ValueError(f"friction_width must be >= 0 rad/s, got {friction_width}")
        if not (math.isfinite(n_gen) and n_gen > 0):
            raise ValueError(f"n_gen must be finite and > 0, got {n_gen}")
        self.model = model
        self.pto, self.objective, self.limits = pto, objective, limits
        self.n_intervals, self.degree, self.n_scenarios = n_intervals, degree, n_scenarios
        default_axes = tuple(c for c in model.coordinates if f"c_pto_{c}" in model.parameters)
        self.axes = default_axes if axes is None else tuple(axes)
        bad = [a for a in self.axes if a not in model.coordinates]
        if bad or not self.axes:
            raise ValueError(f"axes must be a non-empty subset of {model.coordinates}, got "
                             f"{self.axes}")
        if pto in ("linear", "generator"):
            need = [f"c_pto_{a}" if pto == "linear" else f"R_load_{a}" for a in self.axes]
            miss = [n for n in need if n not in model.parameters]
            if miss:
                raise ValueError(f"model {model.name!r} has no PTO parameter(s) {miss}")
        fixed = dict(parameters or {})
        if friction_width is not None and "friction_width" in model.parameters:
            fixed["friction_width"] = friction_width
        if pto == "generator":
            for a in self.axes:
                fixed[f"n_gen_{a}"] = n_gen
                fixed.setdefault(f"c_pto_{a}", 0.0)
        if pto == "reactive":
            for a in self.axes:
                if f"c_pto_{a}" in model.parameters:
                    fixed[f"c_pto_{a}"] = 0.0
        self.fixed_parameters = model.parameter_vector(fixed)
        self._extra = dict(extra_design or {})
        for k, (lo, hi) in self._extra.items():
            if k not in model.parameters:
                raise ValueError(f"extra_design: model {model.name!r} has no parameter {k!r}")
            if not (lo <= hi):
                raise ValueError(f"extra_design[{k!r}]: lower bound {lo} > upper bound {hi}")
        self._derived = derived
        self._ipopt = dict(ipopt_options or {})
        self._build()
        self._solvers: dict[bool, Any] = {}
        #: ``"primal"``: warm starts reuse the neighbour's states and design only (cold
        #: IPOPT barrier); ``"primal-dual"``: also its multipliers with
        #: ``warm_start_init_point`` and a small initial barrier parameter.
        self.warm_start_mode = "primal"

    # -- NLP construction ---------------------------------------------------------------
    def _design_names(self) -> list[str]:
        if self.pto == "linear":
            base = [f"c_pto_{a}" for a in self.axes]
        elif self.pto == "generator":
            base = [f"R_load_{a}" for a in self.axes]
        else:
            base = []
        return base + [k for k in self._extra if k not in base]

    def _build(self) -> None:
        m = self.model
        N, d, S = self.n_intervals, self.degree, self.n_scenarios
        nx, nq = m.n_x, m.n_q
        tau, Cm, Dm, Bm = _collocation(d, "legendre")
        self._tau, self._B = tau, Bm
        names = self._design_names()
        self.design_names = tuple(names)
        dvar = ca.SX.sym("d", len(names))
        pfix = ca.SX.sym("pfix", m.n_p)
        pnames = list(m.parameters)
        pd: dict[str, Any] = {n: pfix[i] for i, n in enumerate(pnames)}
        for i, n in enumerate(names):
            pd[n] = dvar[i]
        if self._derived is not None:
            over = dict(self._derived(MappingProxyType(dict(pd))))
            bad = [k for k in over if k not in pd]
            if bad:
                raise ValueError(f"derived: unknown parameter(s) {bad}")
            pd.update(over)
        pvec = ca.vertcat(*[pd[n] for n in pnames])
        self._pvec_fn = ca.Function("pvec", [dvar, pfix], [pvec])
        ax_idx = [m.coordinates.index(a) for a in self.axes]
        out_names = list(m.outputs)

        def out(name, y):
            return y[out_names.index(name)]

        alpha, jscale = ca.SX.sym("alpha"), ca.SX.sym("jscale")
        scen = ca.SX.sym("scen", 5, S)  # omega, X_o, mu, Z_o, weight
        lim = self.limits
        groups: list[tuple[str, str, float, str]] = []  # (name, axis, limit, unit)
        if lim.max_angle_deg is not None:
            groups += [("max_angle", c, lim.max_angle_deg, "deg") for c in m.coordinates]
        has_gear = "N_gear" in m.parameters
        if lim.max_motor_speed_rpm is not None and has_gear:
            groups += [("max_motor_speed", a, lim.max_motor_speed_rpm, "rpm") for a in self.axes]
        if lim.max_peak_torque is not None:
            groups += [("max_peak_torque", a, lim.max_peak_torque, "N m") for a in self.axes]
        if lim.max_rms_torque is not None:
            groups += [("max_rms_torque", a, lim.max_rms_torque, "N m") for a in self.axes]
        self._groups = groups
        slack = ca.SX.sym("s", len(groups))
        gidx = {(g[0], g[1]): i for i, g in enumerate(groups)}
        n_gear = float(self.fixed_parameters[pnames.index("N_gear")]) if has_gear else 1.0
        w_lim = (lim.max_motor_speed_rpm * 2 * math.pi / 60 / n_gear
                 if lim.max_motor_speed_rpm is not None else None)

        Xs, Us = [], []
        g, lbg, ubg = [], [], []
        J = 0
        wsum = 0
        mean_fns_out = []
        xcols_all = []
        for s in range(S):
            omega, amp, mu, zamp, wgt = (scen[i, s] for i in range(5))
            T = 2 * ca.pi / omega
            h = T / N
            X = ca.SX.sym(f"X{s}", nx, N * (d + 1))
            Xs.append(X)
            U = ca.SX.sym(f"U{s}", len(self.axes), N * d) if self.pto == "reactive" else None
            if U is not None:
                Us.append(U)
            acc = {"P_pto": 0, "P_elec": 0, "P_load": 0, "P_friction": 0, "P_react": 0}
            tau2 = [0] * len(self.axes)
            pts = []
            for k in range(N):
                cols = [X[:, k * (d + 1) + j] for j in range(d + 1)]
                xnext = X[:, ((k + 1) % N) * (d + 1)]
                for j in range(1, d + 1):
                    t = (k + tau[j]) * h
                    u = _sym_inputs(m, t, omega, amp, mu, zamp)
                    xd = m.ode(cols[j], u, pvec)
                    tq = None
                    if U is not None:
                        tq = U[:, k * d + j - 1]
                        Mm = m.mass_matrix(cols[j], u, pvec)
                        tau_full = ca.SX.zeros(nq)
                        for a_i, qi in enumerate(ax_idx):
                            tau_full[qi] = tq[a_i]
                        xd = xd + ca.vertcat(ca.SX.zeros(nq), ca.solve(Mm, tau_full))
                    dx = sum(Cm[r, j] * cols[r] for r in range(d + 1))
                    g.append(dx - h * xd)
                    lbg += [0.0] * nx
                    ubg += [0.0] * nx
                    y = m.output(cols[j], u, pvec)
                    wq = Bm[j] / N
                    for key in ("P_pto", "P_elec", "P_load", "P_friction"):
                        if key in out_names:
                            acc[key] = acc[key] + wq * out(key, y)
                    for a_i, a in enumerate(self.axes):
                        qd = cols[j][nq + m.coordinates.index(a)]
                        if U is not None:
                            tqa = tq[a_i]
                            acc["P_react"] = acc["P_react"] - wq * tqa * qd
                        else:
                            tqa = out(f"tau_pto_{a}", y)
                        tau2[a_i] = tau2[a_i] + wq * tqa**2
                        if ("max_peak_torque", a) in gidx:
                            si = slack[gidx[("max_peak_torque", a)]]
                            g += [tqa - si, -tqa - si]
                            lbg += [-ca.inf, -ca.inf]
                            ubg += [lim.max_peak_torque] * 2
                g.append(xnext - sum(Dm[r] * cols[r] for r in range(d + 1)))
                lbg += [0.0] * nx
                ubg += [0.0] * nx
                pts += cols
            # Path constraints at every knot and collocation point.
            Xall = ca.horzcat(*pts)
            for qi, c in enumerate(m.coordinates):
                if ("max_angle", c) in gidx:
                    si = slack[gidx[("max_angle", c)]]
                    row = Xall[qi, :].T
                    g += [row - si, -row - si]
                    lbg += [-ca.inf] * (2 * row.shape[0])
                    ubg += [math.radians(lim.max_angle_deg)] * (2 * row.shape[0])
            for a in self.axes:
                if ("max_motor_speed", a) in gidx:
                    si = slack[gidx[("max_motor_speed", a)]]
                    row = Xall[nq + m.coordinates.index(a), :].T
                    g += [row - si, -row - si]
                    lbg += [-ca.inf] * (2 * row.shape[0])
                    ubg += [w_lim] * (2 * row.shape[0])
            for a_i, a in enumerate(self.axes):
                if ("max_rms_torque", a) in gidx:
                    si = slack[gidx[("max_rms_torque", a)]]
                    g.append(tau2[a_i] - si * (2 * lim.max_rms_torque + si))
                    lbg.append(-ca.inf)
                    ubg.append(lim.max_rms_torque**2)
            if self.pto == "reactive":
                Js = acc["P_react"]
            elif self.objective == "electrical":
                Js = acc["P_load"]
            else:
                Js = acc["P_pto"]
            J = J + wgt * Js
            wsum = wsum + wgt
            mean_fns_out.append(ca.vertcat(Js, acc["P_pto"], acc["P_elec"], acc["P_load"],
                                           acc["P_friction"], *[ca.sqrt(v) for v in tau2]))
            xcols_all.append(Xall)
        J = J / wsum
        # Limits in the constraints' internal units (rad, rad/s, N m) and the factor
        # converting a slack into the reported unit (deg, rpm, N m).
        internal = {"max_angle": lambda v: math.radians(v),
                    "max_motor_speed": lambda v: w_lim,
                    "max_peak_torque": lambda v: v, "max_rms_torque": lambda v: v}
        to_unit = {"max_angle": 180 / math.pi, "max_motor_speed": n_gear * 60 / (2 * math.pi),
                   "max_peak_torque": 1.0, "max_rms_torque": 1.0}
        lim_vec = np.array([internal[gr[0]](gr[2]) for gr in groups]) if groups else np.zeros(0)
        self._slack_to_unit = np.array([to_unit[gr[0]] for gr in groups])
        feas = ca.sum1(slack / ca.DM(lim_vec)) if groups else 0
        # Tiny pull towards 0 fixes design variables the power does not depend on (an
        # unexcited axis) without moving a genuine optimum (relative shift ~1e-9).
        reg = 1e-7 * ca.sumsqr(dvar)
        # Exact l1 penalty on the (limit-normalised) constraint slacks: zero slack when
        # the constraints can be met, the smallest violation otherwise.  alpha = 0:
        # optimise the power; alpha = 1: (almost) pure feasibility.
        f = (1 - alpha * (1 - 1e-6)) * (-J / jscale) + _PENALTY * feas + reg
        wparts = [dvar, slack] + [ca.vec(X) for X in Xs] + [ca.vec(U) for U in Us]
        w = ca.vertcat(*wparts)
        pnlp = ca.vertcat(alpha, jscale, ca.vec(scen), pfix)
        self._nlp = {"x": w, "p": pnlp, "f": f, "g": ca.vertcat(*g)}
        self._lbg, self._ubg = np.array(lbg, dtype=float), np.array(ubg, dtype=float)
        self._n = {"d": len(names), "s": len(groups), "X": nx * N * (d + 1),
                   "U": (len(self.axes) * N * d) if self.pto == "reactive" else 0}
        self._post = ca.Function("post", [w, pnlp], [J, *mean_fns_out])
        self._lim_vec = lim_vec
        self._w_lim = w_lim
        self._n_gear = n_gear

    def _solver(self, warm: bool):
        if warm not in self._solvers:
            opts = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes",
                    "ipopt.tol": 1e-10, "ipopt.acceptable_tol": 1e-7,
                    "ipopt.max_iter": 500, "ipopt.mu_strategy": "adaptive"}
            if warm:
                opts |= {"ipopt.warm_start_init_point": "yes",
                         "ipopt.warm_start_bound_push": 1e-9,
                         "ipopt.warm_start_mult_bound_push": 1e-9,
                         "ipopt.mu_init": 1e-5}
            opts |= {f"ipopt.{k}" if not k.startswith("ipopt.") else k: v
                     for k, v in self._ipopt.items()}
            self._solvers[warm] = ca.nlpsol("pto", "ipopt", self._nlp, opts)
        return self._solvers[warm]

    # -- initial guess ------------------------------------------------------------------
    def _times(self, sc: Scenario) -> np.ndarray:
        N, d = self.n_intervals, self.degree
        T = 1.0 / sc.frequency_hz
        return np.array([(k + self._tau[j]) * T / N for k in range(N) for j in range(d + 1)])

    def _design_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        lo, hi = [], []
        for n in self.design_names:
            if n in self._extra:
                a, b = self._extra[n]
            elif n.startswith("c_pto_"):
                a, b = 0.0, self.limits.max_damping
            else:
                a, b = 0.0, self.limits.max_load_resistance
            lo.append(a)
            hi.append(b)
        return np.array(lo, dtype=float), np.array(hi, dtype=float)

    def _initial_design(self, initial: Mapping[str, float] | None) -> np.ndarray:
        vals = []
        init = dict(initial or {})
        lo, hi = self._design_bounds()
        pd = self.model.parameter_dict(self.fixed_parameters)
        for i, n in enumerate(self.design_names):
            if n in init:
                v = init[n]
            elif n.startswith("c_pto_"):
                v = 0.1
            elif n.startswith("R_load_"):
                v = 5.0
            else:
                v = pd[n]
            vals.append(min(max(float(v), lo[i]), hi[i]))
        return np.array(vals, dtype=float)

    def _linear_guess(self, sc: Scenario, pvec: np.ndarray, reactive_torque: bool):
        from ..excitation import HarmonicExcitation
        from ..linear.frequency_response import harmonic_input_phasor
        from ..linear.linearise import linearise

        m = self.model
        pvd = m.parameter_dict(pvec)
        if self.pto == "reactive":
            for a in self.axes:
                if f"c_pto_{a}" in pvd:
                    pvd[f"c_pto_{a}"] = 0.2
        lin = linearise(m, parameters=pvd, outputs=())
        U = harmonic_input_phasor(lin.inputs, HarmonicExcitation(
            amplitude=sc.amplitude, frequency_hz=sc.frequency_hz, heading_deg=sc.heading_deg,
            vertical_amplitude=sc.vertical_amplitude))
        Xp = np.linalg.solve(1j * sc.omega * np.eye(m.n_x) - lin.A, lin.B @ U)
        t = self._times(sc)
        X = (Xp[:, None] * np.exp(1j * sc.omega * t)[None, :]).real
        if self.limits.max_angle_deg is not None:
            qmax = np.abs(X[: m.n_q]).max()
            cap = 0.8 * math.radians(self.limits.max_angle_deg)
            if qmax > cap:
                X *= cap / qmax
        U0 = None
        if reactive_torque:
            U0 = np.zeros((len(self.axes), self.n_intervals * self.degree))
            tc = np.array([(k + self._tau[j]) / sc.frequency_hz / self.n_intervals
                           for k in range(self.n_intervals) for j in range(1, self.degree + 1)])
            for a_i, a in enumerate(self.axes):
                i = m.n_q + m.coordinates.index(a)
                U0[a_i] = -0.2 * (Xp[i] * np.exp(1j * sc.omega * tc)).real
        return X, U0

    # -- solve --------------------------------------------------------------------------
    def solve(
        self,
        scenarios: Scenario | Sequence[Scenario],
        *,
        initial: Mapping[str, float] | None = None,
        warm_start: PTOOptimum | None = None,
        verify: bool = False,
        n_starts: int = 1,
    ) -> PTOOptimum:
        """Optimise the design for the given operating point(s).

        Parameters
        ----------
        scenarios
            One :class:`Scenario` or ``n_scenarios`` of them.
        initial
            Initial design values (name -> value); default 0.1 N m s/rad / 5 ohm.
        warm_start
            A previous result of this problem (e.g. a neighbouring operating point):
            its primal-dual solution starts IPOPT.
        verify
            Recompute the objective by CVODES shooting at the optimum and classify the
            periodic orbit's Floquet stability.
        n_starts
            Number of initial designs tried (the initial design scaled by 1, 0.1, 3, 0.3,
            10, ...); the best successful optimum is returned.  Near resonance the
            nonlinear pendulum has coexisting periodic orbits and the NLP is non-convex:
            each start returns a *local* optimum.
        """
        if not (isinstance(n_starts, int) and n_starts >= 1):
            raise ValueError(f"n_starts must be an integer >= 1, got {n_starts!r}")
        if n_starts > 1:
            t_start = time.perf_counter()
            d0 = dict(zip(self.design_names, self._initial_design(initial)))
            factors = [1.0, 0.1, 3.0, 0.3, 10.0, 0.03][:n_starts]
            best, total_it = None, 0
            for k, fac in enumerate(factors):
                init = {n: v * fac if n not in self._extra else v for n, v in d0.items()}
                r = self.solve(scenarios, initial=init, warm_start=warm_start if k == 0
                               else None)
                total_it += r.iterations
                better = best is None or (r.success and (not best.success
                                                         or r.power > best.power))
                if better:
                    best = r
            best = replace(best, iterations=total_it, solve_time=time.perf_counter() - t_start)
            return self.verify(best) if verify and best.feasible else best
        scs = (scenarios,) if isinstance(scenarios, Scenario) else tuple(scenarios)
        if len(scs) != self.n_scenarios:
            raise ValueError(f"this problem was built for {self.n_scenarios} scenario(s), "
                             f"got {len(scs)}")
        t0 = time.perf_counter()
        nd, ns = self._n["d"], self._n["s"]
        lo, hi = self._design_bounds()
        lbx = np.full(self._nlp["x"].shape[0], -np.inf)
        ubx = np.full(self._nlp["x"].shape[0], np.inf)
        lbx[:nd], ubx[:nd] = lo, hi
        lbx[nd:nd + ns], ubx[nd:nd + ns] = 0.0, np.inf
        scen = np.array([[s.omega, s.amplitude, math.radians(s.heading_deg),
                          s.vertical_amplitude, s.weight] for s in scs]).T
        if warm_start is not None and warm_start._warm is not None and \
                warm_start._warm[0].shape == lbx.shape:
            w0, lam_x0, lam_g0, jscale = warm_start._warm
            warm = True
            if self.warm_start_mode == "primal":
                lam_x0 = lam_g0 = None
                solver = self._solver(False)
            else:
                solver = self._solver(True)
        else:
            d0 = self._initial_design(initial)
            pv = np.asarray(self._pvec_fn(d0, self.fixed_parameters)).ravel()
            Xg, Ug = [], []
            for s in scs:
                X, U0 = self._linear_guess(s, pv, self.pto == "reactive")
                Xg.append(X.ravel(order="F"))
                if U0 is not None:
                    Ug.append(U0.ravel(order="F"))
            w0 = np.concatenate([d0, np.zeros(ns), *Xg, *Ug])
            lam_x0 = lam_g0 = None
            solver = self._solver(False)
            warm = False
            jscale = None
        if jscale is None:
            P0 = float(self._post(w0, np.concatenate(
                [[0.0, 1.0], scen.ravel(order="F"), self.fixed_parameters]))[0])
            jscale = max(abs(P0), 1e-6)
        pnlp = np.concatenate([[0.0, jscale], scen.ravel(order="F"), self.fixed_parameters])
        args = {"x0": w0, "p": pnlp, "lbx": lbx, "ubx": ubx, "lbg": self._lbg,
                "ubg": self._ubg}
        if warm and lam_x0 is not None:
            args |= {"lam_x0": lam_x0, "lam_g0": lam_g0}
        sol = solver(**args)
        st = solver.stats()
        status, iters = st["return_status"], int(st["iter_count"])
        success = bool(st["success"])
        wopt = np.asarray(sol["x"]).ravel()
        if not success and warm:  # retry cold
            res = self.solve(scs, initial=initial, verify=verify)
            return replace(res, iterations=res.iterations + iters,
                           solve_time=time.perf_counter() - t0)
        tol_s = _FEAS_TOL * np.maximum(self._lim_vec, 1e-12)
        slacks = wopt[nd:nd + ns]
        if not success or np.any(slacks > tol_s):
            # The penalised solve left a violation (or failed): decide feasibility by
            # minimising the violations alone, from the initial guess.
            # Several starts: coexisting periodic orbits (nonlinear resonance) can trap
            # the violation minimisation at a fold of one branch.
            pf = pnlp.copy()
            pf[0] = 1.0
            fsol = self._solver(False)
            best = None
            for x_start in self._feasibility_starts(scs, initial, w0 if not warm else wopt):
                solf = fsol(x0=x_start, p=pf, lbx=lbx, ubx=ubx, lbg=self._lbg, ubg=self._ubg)
                fst = fsol.stats()
                iters += int(fst["iter_count"])
                wf = np.asarray(solf["x"]).ravel()
                # Only a converged violation minimisation proves (local) infeasibility.
                score = float(np.sum(wf[nd:nd + ns] / np.maximum(self._lim_vec, 1e-12)))
                if not fst["success"]:
                    score += 1e300 if np.isfinite(score) else np.inf
                if best is None or score < best[0]:
                    best = (score, wf, bool(fst["success"]), fst["return_status"])
                if fst["success"] and not np.any(wf[nd:nd + ns] > tol_s):
                    break
            _, wf, fconv, fstatus = best
            if not fconv:
                return self._result(wf, pnlp, scs, f"{status} (no feasible point found; "
                                    f"feasibility phase: {fstatus})", False, iters,
                                    time.perf_counter() - t0, None, feasible=False)
            if np.any(wf[nd:nd + ns] > tol_s):
                return self._result(wf, pnlp, scs, "Infeasible_Constraints", False, iters,
                                    time.perf_counter() - t0, None, feasible=False)
            # Feasible: optimise with hard constraints (slacks fixed at 0) from there.
            wf[nd:nd + ns] = 0.0
            ubx_h = ubx.copy()
            ubx_h[nd:nd + ns] = 0.0
            hsol = self._solver(False)
            sol2 = hsol(x0=wf, p=pnlp, lbx=lbx, ubx=ubx_h, lbg=self._lbg, ubg=self._ubg)
            st2 = hsol.stats()
            iters += int(st2["iter_count"])
            w2 = np.asarray(sol2["x"]).ravel()
            if st2["success"] and self._violation(w2, pnlp, lbx, ubx_h) <= 1e-6:
                wopt, status, success, sol = w2, st2["return_status"], True, sol2
            else:  # failed NLP: keep the best feasible point found
                wopt, status, success, sol = wf, st2["return_status"], False, None
        wopt[nd:nd + ns] = 0.0
        warm_data = None
        if sol is not None:
            warm_data = (wopt, np.asarray(sol["lam_x"]).ravel(),
                         np.asarray(sol["lam_g"]).ravel(), jscale)
        res = self._result(wopt, pnlp, scs, status, success, iters,
                           time.perf_counter() - t0, warm_data)
        if verify and res.feasible:
            res = self.verify(res)
        return res

    def _feasibility_starts(self, scs, initial, first):
        """Initial points for the violation minimisation: ``first``, then designs scaled
        by 0.1 and 10 with their linear-response guesses."""
        yield first
        d0 = self._initial_design(initial)
        lo, hi = self._design_bounds()
        ns = self._n["s"]
        for fac in (0.1, 0.01, 10.0):
            d = np.clip(d0 * fac, lo, hi)
            pv = np.asarray(self._pvec_fn(d, self.fixed_parameters)).ravel()
            parts = [d, np.zeros(ns)]
            us = []
            for s in scs:
                X, U0 = self._linear_guess(s, pv, self.pto == "reactive")
                parts.append(X.ravel(order="F"))
                if U0 is not None:
                    us.append(U0.ravel(order="F"))
            yield np.concatenate(parts + us)

    def _violation(self, w, pnlp, lbx, ubx) -> float:
        gfun = getattr(self, "_gfun", None)
        if gfun is None:
            gfun = self._gfun = ca.Function("g", [self._nlp["x"], self._nlp["p"]],
                                            [self._nlp["g"]])
        if not np.all(np.isfinite(w)):
            return np.inf
        gv = np.asarray(gfun(w, pnlp)).ravel()
        v = max(np.max(self._lbg - gv, initial=0.0), np.max(gv - self._ubg, initial=0.0))
        v = max(v, np.max(lbx - w, initial=0.0), np.max(w - ubx, initial=0.0))
        return float(v)

    def _result(self, w, pnlp, scs, status, success, iters, elapsed, warm_data,
                feasible: bool = True) -> PTOOptimum:
        m = self.model
        nd, ns = self._n["d"], self._n["s"]
        N, d = self.n_intervals, self.degree
        lo, hi = self._design_bounds()
        dv = np.clip(w[:nd], lo, hi)  # IPOPT may relax bounds by ~1e-8
        slacks = w[nd:nd + ns]
        pvec = np.asarray(self._pvec_fn(dv, self.fixed_parameters)).ravel()
        pvd = m.parameter_dict(pvec)
        post = self._post(w, pnlp)
        J = float(post[0])
        off = nd + ns
        xs, ts, mean_p, amps = [], [], [], []
        peak_q = np.zeros(m.n_q)
        peak_qd = np.zeros(m.n_q)
        peak_tau = {a: 0.0 for a in self.axes}
        rms_tau = {a: 0.0 for a in self.axes}
        for s_i, sc in enumerate(scs):
            X = w[off:off + self._n["X"]].reshape((m.n_x, N * (d + 1)), order="F")
            off += self._n["X"]
            xs.append(X.T.copy())
            ts.append(self._times(sc))
            vals = np.asarray(post[1 + s_i]).ravel()
            mean_p.append(MappingProxyType({"objective": float(vals[0]), "P_pto": float(vals[1]),
                                            "P_elec": float(vals[2]), "P_load": float(vals[3]),
                                            "P_friction": float(vals[4])}))
            q = X[: m.n_q]
            amps.append(MappingProxyType({c: float(0.5 * (q[i].max() - q[i].min()))
                                          for i, c in enumerate(m.coordinates)}))
            peak_q = np.maximum(peak_q, np.abs(q).max(axis=1))
            peak_qd = np.maximum(peak_qd, np.abs(X[m.n_q:]).max(axis=1))
            for a_i, a in enumerate(self.axes):
                rms_tau[a] = max(rms_tau[a], float(vals[5 + a_i]))
        damping, rload = {}, {}
        for a in self.axes:
            i = m.coordinates.index(a)
            if self.pto == "linear":
                damping[a] = float(pvd[f"c_pto_{a}"])
            elif self.pto == "generator":
                rload[a] = float(pvd[f"R_load_{a}"])
                x = np.zeros(m.n_x)
                x[m.n_q + i] = 1.0
                y = m.evaluate_outputs(x, None, pvec)
                damping[a] = float(-y[f"tau_pto_{a}"])
            if self.pto != "reactive":
                peak_tau[a] = damping[a] * peak_qd[i]
        if self.pto == "reactive":
            off_u = nd + ns + self.n_scenarios * self._n["X"]
            Uall = w[off_u:]
            for a_i, a in enumerate(self.axes):
                Ua = Uall.reshape((-1, len(self.axes))).T[a_i] if Uall.size else np.zeros(1)
                peak_tau[a] = float(np.abs(Ua).max())
        reports = []
        for g_i, (name, axis, limit, unit) in enumerate(self._groups):
            i = m.coordinates.index(axis)
            if name == "max_angle":
                value = math.degrees(peak_q[i])
            elif name == "max_motor_speed":
                value = peak_qd[i] * self._n_gear * 60 / (2 * math.pi)
            elif name == "max_peak_torque":
                value = peak_tau[axis]
            else:
                value = rms_tau[axis]
            viol = max(value - limit, 0.0)
            if not feasible and status == "Infeasible_Constraints":  # slack = violation
                viol = max(viol, float(slacks[g_i]) * float(self._slack_to_unit[g_i]))
            reports.append(ConstraintReport(name, axis, float(limit), float(value), unit,
                                            bool(value >= limit * (1 - _ACTIVE_RTOL)),
                                            float(viol) if viol > _FEAS_TOL * limit else 0.0))
        for a in (*xs, *ts, pvec):
            a.setflags(write=False)
        return PTOOptimum(
            model_name=m.name, pto=self.pto, objective=self.objective, scenarios=tuple(scs),
            design=MappingProxyType({n: float(v) for n, v in zip(self.design_names, dv)}),
            damping=MappingProxyType(damping), load_resistance=MappingProxyType(rload),
            power=J, mean_powers=tuple(mean_p), angle_amplitude=tuple(amps),
            constraints=tuple(reports), feasible=bool(feasible),
            success=bool(success and feasible), status=str(status), iterations=int(iters),
            solve_time=float(elapsed), t=tuple(ts), x=tuple(xs), parameters=pvec,
            residual=self._violation(np.concatenate([w[:nd], np.zeros(ns), w[nd + ns:]]),
                                     pnlp, np.full(w.size, -np.inf), np.full(w.size, np.inf)),
            design_bounds=MappingProxyType({n: (float(a), float(b)) for n, a, b in
                                            zip(self.design_names, lo, hi)}),
            _warm=warm_data,
        )

    def verify(self, result: PTOOptimum) -> PTOOptimum:
        """Re-simulate the optimum by CVODES shooting; add stability and verified power.

        Only for ``pto`` ``"linear"``/``"generator"`` (the reactive torque history is not
        a model parameter).
        """
        if self.pto == "reactive":
            return result
        from ..linear.floquet import periodic_orbit

        total, wsum = 0.0, 0.0
        stab, mult = None, None
        key = "P_load" if self.objective == "electrical" else "P_pto"
        for s_i, sc in enumerate(result.scenarios):
            orb = periodic_orbit(
                self.model, np.array(result.parameters), frequency_hz=sc.frequency_hz,
                amplitude=sc.amplitude, heading_deg=sc.heading_deg,
                vertical_amplitude=sc.vertical_amplitude, x_guess=result.x[s_i][0],
                transient_periods=0, raise_on_failure=False)
            total += sc.weight * orb.mean_outputs[key]
            wsum += sc.weight
            if s_i == 0 or orb.stability == "unstable":
                stab, mult = orb.stability, orb.multipliers
        return replace(result, stability=stab, verified_power=total / wsum, multipliers=mult)


def optimise_pto(
    model: NumericModel,
    *,
    frequency_hz: float,
    amplitude: float,
    heading_deg: float = 0.0,
    vertical_amplitude: float = 0.0,
    parameters: Mapping[str, float] | None = None,
    pto: str = "linear",
    objective: str = "mechanical",
    axes: Sequence[str] | None = None,
    limits: Limits = Limits(),
    n_intervals: int = 40,
    degree: int = 3,
    friction_width: float | None = 0.05,
    initial: Mapping[str, float] | None = None,
    verify: bool = True,
) -> PTOOptimum:
    """Optimal PTO for one harmonic operating point (builds a :class:`PTOProblem`).

    Parameters
    ----------
    model
        Catalogue model with pivot inputs.
    frequency_hz, amplitude, heading_deg, vertical_amplitude
        Excitation [Hz, m, deg, m] (thesis eqs. 5.28-5.31).
    parameters
        Fixed parameter overrides.
    pto, objective, axes, limits, n_intervals, degree, friction_width
        See :class:`PTOProblem`.
    initial
        Initial design values.
    verify
        Re-simulate by shooting and classify Floquet stability.
    """
    prob = PTOProblem(model, parameters=parameters, pto=pto, objective=objective, axes=axes,
                      limits=limits, n_intervals=n_intervals, degree=degree,
                      friction_width=friction_width)
    return prob.solve(Scenario(frequency_hz=frequency_hz, amplitude=amplitude,
                               heading_deg=heading_deg, vertical_amplitude=vertical_amplitude),
                      initial=initial, verify=verify)
