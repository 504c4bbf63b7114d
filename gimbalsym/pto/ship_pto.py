r"""Optimal PTO damping of each gimbal axis on the moving ship (issue 9, section 4).

Linear optimum.  With the second-order model of :mod:`gimbalsym.linear.ship_response` at the wave
frequency, a resistive PTO ``c_j`` on joint ``j`` sees the rest of the system (ship,
water, the other joint and its PTO) as a Thevenin source: with ``V_j^0`` the joint rate
without the PTO and ``Y_jj = i omega (Z^{-1})_{jj}`` the driving-point mobility,

.. math::

    V_j = \frac{V_j^0}{1 + c_j Y_{jj}}, \qquad
    P_j(c_j) = \frac{c_j |V_j^0|^2}{2 |Y_{jj}|^2 |Z_{th} + c_j|^2}, \quad Z_{th} = 1/Y_{jj},

maximised by ``c_j = |Z_th|`` - thesis Section 2.1.4's resistive optimum
(:meth:`gimbalsym.pto.OneDOFPendulum.resistive_optimum`, ``c = sqrt(c_int^2 + X^2)``) with
the pendulum's own impedance replaced by the one it feels on the ship, which includes
the ship's reaction.  Both joints: the per-axis conditions are iterated to a fixed point
and confirmed by a direct maximisation of the total power (at rest the transverse and
longitudinal planes decouple, so the per-axis optima are the joint optimum).

The **fixed-base optimum** is the same pendulum on a base that does not respond
(:class:`gimbalsym.pto.OneDOFPendulum` from the pendulum block of ``M, D, K``).

Nonlinear check: :func:`nonlinear_power_curve` evaluates the mean PTO power of the
nonlinear periodic orbit (shooting, :func:`gimbalsym.linear.periodic_orbit`, driven by
:class:`~gimbalsym.excitation.waves.RegularWaveForces`) over a range of dampings.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import numpy as np

from ..errors import ConvergenceError, InputError, PeriodicOrbitError
from ..linear.floquet import periodic_orbit
from ..linear.ship_modes import _check_hydro, _check_ship_model
from ..linear.ship_response import SecondOrderShip, ship_second_order
from ..numeric.model import NumericModel
from ..roles import model_roles
from ..validation import check_array, check_integer, check_number
from .analytic import OneDOFPendulum

__all__ = ["NonlinearPowerCurve", "ShipPTOOptimum", "nonlinear_power_curve",
           "optimal_pto_damping"]

#: Joints whose rate below this fraction of the largest response count as unexcited
#: (head seas leave phi_p at rest).
_UNEXCITED = 1e-9


def _zero_pto(model: NumericModel, parameters: Mapping[str, float] | None) -> dict[str, float]:
    over = dict(parameters or {})
    return over | {p: 0.0 for p in _pto_names(model).values()}


def _pto_names(model: NumericModel) -> dict[str, str]:
    """Joint -> its PTO damping parameter, from the model's roles."""
    return {j.coordinate: j.damping for j in model_roles(model).pto if j.damping is not None}


@dataclass(frozen=True)
class ShipPTOOptimum:
    """Linear optimum of the PTO damping of each axis at one wave frequency and heading.

    Attributes
    ----------
    model_name
        Model name.
    frequency_hz, heading_deg, wave_amplitude
        Wave frequency [Hz], heading [deg], amplitude ``zeta_a`` [m].
    damping
        Joint -> optimal resistive damping ``c_opt`` [N m s/rad] (``None``: not excited).
    power
        Joint -> mean PTO power at the optimum [W] (at ``wave_amplitude``).
    angle_amplitude
        Joint -> swing amplitude at the optimum [rad].
    thevenin_impedance
        Joint -> impedance the PTO sees on the ship ``Z_th`` [N m s/rad] (complex).
    fixed_base_damping
        Joint -> resistive optimum of the same pendulum on a fixed base [N m s/rad].
    fixed_base_power
        Joint -> mean PTO power [W] of the pendulum at its fixed-base optimum, driven by
        the joint torque it would feel on the bare hull's motion (one-way coupling).
    direct_damping
        Joint -> optimum of a direct maximisation of the total power [N m s/rad].
    iterations
        Fixed-point sweeps over the joints.
    second_order
        The linear model used (PTO damping zero in it).
    """

    model_name: str
    frequency_hz: float
    heading_deg: float
    wave_amplitude: float
    damping: Mapping[str, float | None]
    power: Mapping[str, float]
    angle_amplitude: Mapping[str, float]
    thevenin_impedance: Mapping[str, complex]
    fixed_base_damping: Mapping[str, float]
    fixed_base_power: Mapping[str, float]
    direct_damping: Mapping[str, float | None]
    iterations: int
    second_order: SecondOrderShip
    #: Joint -> the model's PTO damping parameter (from its roles).
    pto_parameters: Mapping[str, str] = field(default_factory=dict)

    @property
    def total_power(self) -> float:
        """Sum of the axes' mean PTO power [W]."""
        return float(sum(self.power.values()))

    def parameters(self) -> dict[str, float]:
        """``c_pto_*`` overrides of the optimum (unexcited axes: 0)."""
        return {self.pto_parameters[j]: (0.0 if c is None else float(c))
                for j, c in self.damping.items()}

    def as_dict(self) -> dict[str, Any]:
        """JSON-able summary (units in the keys)."""
        return {"model": self.model_name, "freq_hz": self.frequency_hz,
                "wave_heading_deg": self.heading_deg, "wave_amplitude_m": self.wave_amplitude,
                "axes": {j: {"c_opt_n_m_s_per_rad": self.damping[j],
                             "power_w": self.power[j],
                             "angle_amplitude_deg": math.degrees(self.angle_amplitude[j]),
                             "c_fixed_base_n_m_s_per_rad": self.fixed_base_damping[j]}
                         for j in self.damping},
                "total_power_w": self.total_power}


def _thevenin(so: SecondOrderShip, F: np.ndarray, c: Mapping[str, float], j: str
              ) -> tuple[complex, complex]:
    """``(Z_th, V0)`` of joint ``j`` with the other joints' PTO ``c``."""
    others = {k: v for k, v in c.items() if k != j}
    Zinv = np.linalg.inv(so.impedance(others))
    i = so.coordinates.index(j)
    w = so.omega
    Y = 1j * w * Zinv[i, i]
    V0 = 1j * w * (Zinv @ (so.E @ F))[i]
    return 1.0 / Y, V0


def _fixed_base(so: SecondOrderShip, j: str) -> float:
    i = so.coordinates.index(j)
    pend = OneDOFPendulum(inertia=float(so.M[i, i]), stiffness=float(so.K[i, i]),
                          intrinsic_damping=float(so.D[i, i]), forcing=1.0)
    return pend.resistive_optimum(omega=so.omega, acceleration_amplitude=1.0).damping


def optimal_pto_damping(
    model: NumericModel,
    *,
    hydrodynamics: Any,
    frequency_hz: float,
    heading_deg: float,
    wave_amplitude: float = 0.035,
    parameters: Mapping[str, float] | None = None,
    tol: float = 1e-12,
    max_iterations: int = 100,
) -> ShipPTOOptimum:
    """Optimal linear PTO damping of each axis of a ship-coupled pendulum (module docstring).

    Parameters
    ----------
    model
        ``ship_gimbal_2dof`` or ``ship_full_gimbal``.
    hydrodynamics
        The ship's :class:`~gimbalsym.hydro.coefficients.ShipHydrodynamics`.
    frequency_hz
        Wave frequency [Hz] (Chapter 6: 0.9 Hz).
    heading_deg
        Heading [deg] (Chapter 6: 180, 165, 150).
    wave_amplitude
        ``zeta_a`` [m] (>= 0; the linear optimum does not depend on it, the powers scale
        with its square; Chapter 6: 0.035 m).
    parameters
        Overrides (``c_pto_*`` are the design variables and ignored; viscous joint
        damping ``c_visc_*`` and generators enter the intrinsic damping).
    tol
        Relative convergence tolerance of the per-axis fixed point [-].
    max_iterations
        Sweep limit (>= 1).

    Raises
    ------
    InputError
        Bad arguments, or a model without pendulum joints.
    gimbalsym.errors.ConvergenceError
        The per-axis fixed point did not converge.
    """
    _check_ship_model(model)
    _check_hydro(hydrodynamics)
    za = check_number("wave_amplitude_m", wave_amplitude, "m", lower=0.0)
    h = check_number("wave_heading_deg", heading_deg, "deg")
    tol = check_number("tol", tol, "-", lower=0.0, lower_inclusive=False)
    nmax = check_integer("max_iterations", max_iterations, lower=1)
    so = ship_second_order(model, hydrodynamics=hydrodynamics, frequency_hz=frequency_hz,
                           parameters=_zero_pto(model, parameters))
    joints = so.joints
    if not joints:
        raise InputError(f"model {model.name!r} has no pendulum joints to put a PTO on; "
                         "valid models: ship_gimbal_2dof, ship_full_gimbal")
    F = np.asarray(hydrodynamics.at(so.omega, h).excitation, dtype=complex)
    Q0 = so.response(F)
    scale = float(np.abs(Q0).max())
    excited = [j for j in joints if abs(Q0[so.coordinates.index(j)]) > _UNEXCITED * scale]
    c = {j: _fixed_base(so, j) for j in excited}
    zth: dict[str, complex] = {}
    it = 0
    while True:
        it += 1
        change = 0.0
        for j in excited:
            zth[j], _ = _thevenin(so, F, c, j)
            new = abs(zth[j])
            change = max(change, abs(new - c[j]) / max(new, 1e-300))
            c[j] = new
        if change < tol:
            break
        if it >= nmax:
            raise ConvergenceError(f"PTO optimum of {model.name!r} at {frequency_hz:g} Hz, "
                                   f"{h:g} deg: the per-axis fixed point did not converge in "
                                   f"max_iterations = {nmax} (last change {change:.3g})")
    Q = so.response(F, c)
    P = so.pto_power(Q, c)
    direct = _direct_optimum(so, F, c) if excited else {}
    return ShipPTOOptimum(
        model_name=model.name, frequency_hz=so.frequency_hz, heading_deg=h,
        wave_amplitude=za,
        damping=MappingProxyType({j: c.get(j) for j in joints}),
        power=MappingProxyType({j: float(za**2 * P[j]) for j in joints}),
        angle_amplitude=MappingProxyType(
            {j: float(za * abs(Q[so.coordinates.index(j)])) for j in joints}),
        thevenin_impedance=MappingProxyType(zth),
        fixed_base_damping=MappingProxyType({j: _fixed_base(so, j) for j in joints}),
        fixed_base_power=MappingProxyType(_fixed_base_power(so, F, za)),
        direct_damping=MappingProxyType({j: direct.get(j) for j in joints}),
        iterations=it, second_order=so,
        pto_parameters=MappingProxyType({j: _pto_names(model)[j] for j in joints}))


def _fixed_base_power(so: SecondOrderShip, F: np.ndarray, za: float) -> dict[str, float]:
    """Power of the fixed-base pendulum at its optimum under the ship's bare motion.

    The joint torque is the one the locked pendulum feels from the bare hull's motion
    (one-way coupling): ``-(Z_js) Q_s`` with ``Q_s`` the hull response with the joints
    held, then ``P = |T|^2 / (4 (c_int + c_opt))`` (thesis Section 2.1.4).
    """
    ship = [i for i, c in enumerate(so.coordinates) if c not in so.joints]
    Z = so.impedance()
    rhs = so.E @ F
    Qs = np.linalg.solve(Z[np.ix_(ship, ship)], rhs[ship])
    out = {}
    for j in so.joints:
        i = so.coordinates.index(j)
        T = rhs[i] - Z[i, ship] @ Qs
        c = _fixed_base(so, j)
        out[j] = float(za**2 * abs(T) ** 2 / (4.0 * (so.D[i, i] + c))) if c > 0 else 0.0
    return out


def _direct_optimum(so: SecondOrderShip, F: np.ndarray, c0: Mapping[str, float]
                    ) -> dict[str, float]:
    """Maximise the total linear PTO power over ``log c`` (check of the per-axis optimum)."""
    from scipy.optimize import minimize

    names = list(c0)

    def neg(x: np.ndarray) -> float:
        c = dict(zip(names, np.exp(x), strict=True))
        return -float(sum(so.pto_power(so.response(F, c), c).values()))

    x0 = np.log([c0[j] for j in names])
    ref = abs(neg(x0))
    r = minimize(lambda x: neg(x) / ref, x0 + 0.3, method="Nelder-Mead",
                 options={"xatol": 1e-10, "fatol": 1e-14, "maxiter": 4000})
    return dict(zip(names, np.exp(r.x).tolist(), strict=True))


@dataclass(frozen=True)
class NonlinearPowerCurve:
    """Mean PTO power of the nonlinear periodic orbit versus one axis's damping.

    Attributes
    ----------
    axis
        The joint whose damping is varied.
    damping
        Dampings [N m s/rad].
    power, linear_power
        Mean PTO power of that axis [W]: nonlinear orbit and linear model.
    amplitude
        Swing amplitude of the axis on the orbit (half peak-to-peak) [rad].
    stable
        Floquet stability of each orbit.
    best_damping
        Damping of the largest nonlinear power on the grid (refined by a parabola in
        ``log c`` through it and its neighbours) [N m s/rad].
    """

    axis: str
    damping: np.ndarray
    power: np.ndarray
    linear_power: np.ndarray
    amplitude: np.ndarray
    stable: tuple[bool, ...]
    best_damping: float


def nonlinear_power_curve(
    model: NumericModel,
    optimum: ShipPTOOptimum,
    *,
    hydrodynamics: Any,
    axis: str,
    factors: Sequence[float] = (0.25, 0.5, 0.7, 1.0, 1.4, 2.0, 4.0),
    parameters: Mapping[str, float] | None = None,
    transient_periods: int = 60,
) -> NonlinearPowerCurve:
    """Nonlinear periodic-orbit power of ``axis`` at ``factors`` x its linear optimum.

    The other axis keeps its linear optimum.  Use the Coulomb-free model (the linear
    optimum drops Coulomb friction): pass ``tau_c_* = 0`` in ``parameters`` for a like-
    for-like check, or keep them to see what friction does.

    Parameters
    ----------
    model
        The model of ``optimum``.
    optimum
        Result of :func:`optimal_pto_damping`.
    hydrodynamics
        The data of ``optimum``.
    axis
        ``"theta_p"`` or ``"phi_p"`` (an excited axis of ``optimum``).
    factors
        Multiples of ``c_opt`` [-] (> 0, increasing).
    parameters
        Overrides for the nonlinear model.
    transient_periods
        Periods integrated before Newton for the first damping (>= 0).

    Raises
    ------
    gimbalsym.errors.PeriodicOrbitError
        An orbit did not converge or the integrator failed (e.g. the thesis model's
        ``cos = 0`` singularity at swings near 90 deg).
    """
    from ..excitation.waves import RegularWaveForces

    if axis not in optimum.damping or optimum.damping[axis] is None:
        raise InputError(f"axis {axis!r} has no optimum here; excited axes: "
                         f"{[j for j, c in optimum.damping.items() if c is not None]}")
    fac = check_array("factors", factors, "-", lower=0.0, lower_inclusive=False, unique=True)
    if np.any(np.diff(fac) <= 0):
        raise InputError(f"factors must be increasing, got {fac.tolist()}")
    tp = check_integer("transient_periods", transient_periods, lower=0)
    exc = RegularWaveForces(hydrodynamics=hydrodynamics, frequency_hz=optimum.frequency_hz,
                            heading_deg=optimum.heading_deg,
                            wave_amplitude=optimum.wave_amplitude)
    base = {**exc.parameters, **dict(parameters or {}), **optimum.parameters()}
    c_opt = float(optimum.damping[axis])
    so = optimum.second_order
    F = exc.phasor_vector()
    pw, lp, amp, stab = [], [], [], []
    x = None
    k = model.coordinates.index(axis)
    for n, f in enumerate(fac):
        pars = base | {optimum.pto_parameters[axis]: c_opt * f}
        try:
            orb = periodic_orbit(model, pars, excitation=exc, x_guess=x,
                                 transient_periods=tp if n == 0 else 5)
        except RuntimeError as err:  # CVODES gave up (e.g. a swing into a singularity)
            if isinstance(err, PeriodicOrbitError):
                raise
            raise PeriodicOrbitError(
                f"{model.name!r} at {axis} damping {c_opt * f:.4g} N*m*s/rad: the integrator "
                f"failed ({str(err).splitlines()[-1].strip()[:120]})") from None
        x = orb.x0
        pw.append(orb.mean_outputs[f"P_pto_{axis}"])
        amp.append(orb.amplitudes(model.n_q)[k])
        stab.append(orb.stable)
        c = {j: float(pars[optimum.pto_parameters[j]]) for j in so.joints}
        lp.append(so.pto_power(so.response(F, c), c)[axis])
    pw_a = np.array(pw)
    i = int(np.argmax(pw_a))
    cs = c_opt * fac
    best = float(cs[i])
    if 0 < i < len(fac) - 1:
        xs, ys = np.log(cs[i - 1:i + 2]), pw_a[i - 1:i + 2]
        a, b, _ = np.polyfit(xs, ys, 2)
        if a < 0:
            best = float(np.exp(-b / (2 * a)))
    return NonlinearPowerCurve(axis=axis, damping=cs, power=pw_a, linear_power=np.array(lp),
                               amplitude=np.array(amp), stable=tuple(stab), best_damping=best)
