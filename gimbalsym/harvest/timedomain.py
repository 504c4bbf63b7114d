"""Nonlinear time-domain harvest in an irregular sea, beside the linear estimate.

Until the Cummins radiation-memory model (branch ``seas``) is merged, the nonlinear
estimate uses the coupled model with the ship's added mass and damping frozen at one
reference frequency (the spectral peak, as the thesis does for regular waves).  To
isolate what the linearisation itself changes, :func:`compare_irregular` sets the same
frozen coefficients in the linear estimate (:func:`frozen_coefficients`): the two then
differ only by the model's nonlinearity (large pendulum and roll angles, the
geometric coupling) and the finite sample.

The sea is a seeded random-phase realisation on equally spaced frequencies
``omega_k`` (midpoints) with ``zeta_k = sqrt(2 S(omega_k) d omega)``; each wave-force
channel is ``F_j(t) = sum_k zeta_k Re(F_j(omega_k, mu) e^{i(omega_k t + p_k)})``.  The
run averages the PTO power over one repeat period ``2 pi / d omega`` after a transient:
over it the cross terms of a linear response vanish exactly, so for the linear model
the time mean equals the discrete spectral sum ``sum_k zeta_k^2 P_1(omega_k)``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, replace
from typing import Any

import casadi as ca
import numpy as np

from ..excitation.waves import WAVE_FORCE_CHANNELS
from ..validation import check_integer, check_number, collect
from .transfer import DEFAULT_PTO, transfer_block

__all__ = ["IrregularComparison", "compare_irregular", "frozen_coefficients",
           "simulate_irregular"]


def frozen_coefficients(hydrodynamics: Any, omega_ref: float) -> Any:
    """A copy whose added mass and damping equal those at ``omega_ref`` [rad/s] everywhere."""
    p = hydrodynamics.at(float(omega_ref), float(hydrodynamics.heading_deg[0]))
    n = hydrodynamics.omega.size
    A = np.empty((n, 3, 3))
    B = np.empty((n, 3, 3))
    idx = {"3": 0, "4": 1, "5": 2}  # heave, roll, pitch
    A0, B0 = np.zeros((3, 3)), np.zeros((3, 3))
    for key, v in p.parameters.items():
        i, j = idx[key[1]], idx[key[2]]
        if key[0] == "a":
            A0[i, j] = v
        elif key[0] == "b":
            B0[i, j] = v
    A[:] = A0
    B[:] = B0
    return replace(hydrodynamics, added_mass=A, damping=B,
                   source=f"{hydrodynamics.source}, A and B frozen at {omega_ref:g} rad/s")


def simulate_irregular(model_name: str, hydrodynamics: Any, *, omega: np.ndarray,
                       zeta: np.ndarray, phase: np.ndarray, heading_deg: float,
                       parameters: Mapping[str, float], omega_ref: float, duration: float,
                       transient: float, output: str = "P_pto", coulomb: bool = True
                       ) -> float:
    """Time-mean ``output`` [W] of the nonlinear model under the irregular wave forces.

    The ship's coefficients are those of ``hydrodynamics`` at ``omega_ref`` [rad/s]; the
    excitation of component ``k`` is ``F(omega_k, mu)`` per metre times ``zeta_k`` [m].
    CVODES (rtol 1e-8) integrates ``transient + duration`` [s]; the mean is over the last
    ``duration``.  ``coulomb=False`` sets the Coulomb torques ``tau_c_*`` to zero (the
    linear model drops them).
    """
    from ..numeric.loader import load_model

    model = load_model(model_name)
    ref = hydrodynamics.at(float(omega_ref), float(heading_deg))
    pv = dict(DEFAULT_PTO) | dict(parameters) | ref.parameters | ref.inertia_parameters
    if not coulomb:
        pv |= {k: 0.0 for k in model.parameters if k.startswith("tau_c_")}
    p = model.parameter_vector(pv)
    F = np.array([hydrodynamics.at(float(w), float(heading_deg)).excitation for w in omega])
    x, t = ca.SX.sym("x", model.n_x), ca.SX.sym("t")
    arg = ca.DM(omega) * t + ca.DM(phase)
    c, s = ca.cos(arg), ca.sin(arg)
    chan = {}
    for j, name in enumerate(WAVE_FORCE_CHANNELS):
        a = zeta * F[:, j]
        chan[name] = ca.sum1(ca.DM(a.real) * c - ca.DM(a.imag) * s)
    u = ca.vertcat(*[chan[n] for n in model.inputs])
    k = model.outputs.index(output)
    opts = {"abstol": 1e-10, "reltol": 1e-8, "max_num_steps": 10**7}
    ode = model.ode(x, u, p)
    x0 = np.zeros(model.n_x)
    if transient > 0:
        f0 = ca.integrator("tr", "cvodes", {"x": x, "t": t, "ode": ode}, 0.0, transient, opts)
        x0 = np.asarray(f0(x0=x0)["xf"]).ravel()
    f1 = ca.integrator("run", "cvodes", {"x": x, "t": t, "ode": ode,
                                         "quad": model.output(x, u, p)[k]},
                       transient, transient + duration, opts)
    return float(np.asarray(f1(x0=x0)["qf"]).ravel()[0]) / duration


@dataclass(frozen=True)
class IrregularComparison:
    """Nonlinear time-domain vs linear harvest for one realisation of one sea state.

    Attributes
    ----------
    hs, tz
        Sea state [m], [s].
    heading_deg
        Heading [deg].
    omega_ref
        Frequency of the frozen coefficients [rad/s].
    linear_sum
        ``sum_k zeta_k^2 P_1(omega_k)`` with the frozen coefficients [W] (the linear
        model's time mean for this realisation).
    linear_spectral
        The linear spectral estimate with frequency-dependent coefficients [W].
    nonlinear
        Time mean of the nonlinear model [W].
    coulomb
        Whether the nonlinear run kept the Coulomb friction.
    seed
        Seed of the random phases.
    """

    hs: float
    tz: float
    heading_deg: float
    omega_ref: float
    linear_sum: float
    linear_spectral: float
    nonlinear: float
    seed: int
    coulomb: bool = False

    @property
    def nonlinear_difference(self) -> float:
        """``nonlinear / linear_sum - 1`` [-]: what the linearisation changes."""
        return self.nonlinear / self.linear_sum - 1.0


def compare_irregular(model_name: str, hydrodynamics: Any, *, hs: float, tz: float,
                      heading_deg: float, seed: int, n_components: int = 60,
                      omega_band: tuple[float, float] | None = None,
                      parameters: Mapping[str, float] | None = None,
                      transient: float = 30.0, coulomb: bool = False
                      ) -> IrregularComparison:
    """Nonlinear and linear harvest of one seeded realisation of a Bretschneider sea.

    Parameters
    ----------
    model_name, hydrodynamics
        Ship-coupled model and its hydrodynamics.
    hs, tz
        Significant wave height [m] and zero-crossing period [s].
    heading_deg
        Heading [deg] (a heading of the data).
    seed
        Integer seed of the random phases.
    n_components
        Spectral components (the run lasts one repeat period ``2 pi / d omega``).
    omega_band
        Frequency band [rad/s] (default: the data's range).
    parameters
        Harvester overrides on top of :data:`DEFAULT_PTO`.
    transient
        Discarded start [s].
    coulomb
        Keep the joints' Coulomb friction in the nonlinear run (default: dropped, as in
        the linear model, so that the difference is the geometric nonlinearity).
    """
    from .matrix import sea_state_density

    with collect() as v:
        v.number("hs_m", hs, "m", lower=0.0, lower_inclusive=False)
        v.number("tz_s", tz, "s", lower=0.0, lower_inclusive=False)
        v.integer("seed", seed, lower=0)
        v.integer("n_components", n_components, lower=1, upper=5000)
        v.number("transient_s", transient, "s", lower=0.0)
    lo, hi = omega_band or (float(hydrodynamics.omega[0]), float(hydrodynamics.omega[-1]))
    lo = check_number("omega_min", lo, "rad/s", lower=float(hydrodynamics.omega[0]))
    hi = check_number("omega_max", hi, "rad/s", lower=lo, lower_inclusive=False,
                      upper=float(hydrodynamics.omega[-1]))
    n = check_integer("n_components", n_components, lower=1)
    dw = (hi - lo) / n
    w = lo + dw * (np.arange(n) + 0.5)
    dens, spec = sea_state_density(w, hs, tz)
    zeta = np.sqrt(2.0 * dens * dw)
    phase = np.random.default_rng(seed).uniform(0.0, 2.0 * math.pi, n)
    w_ref = float(spec.peak_frequency)
    pv = dict(DEFAULT_PTO) | dict(parameters or {})
    frozen = frozen_coefficients(hydrodynamics, w_ref)
    p1 = transfer_block(model_name, frozen, w, [heading_deg], pv)["power_transfer"].values[:, 0]
    # the linear spectral estimate with frequency-dependent coefficients, same components
    p1f = transfer_block(model_name, hydrodynamics, w, [heading_deg], pv)
    lin_f = float(np.sum(2.0 * dens * dw * p1f["power_transfer"].values[:, 0]))
    nl = simulate_irregular(model_name, hydrodynamics, omega=w, zeta=zeta, phase=phase,
                            heading_deg=heading_deg, parameters=pv, omega_ref=w_ref,
                            duration=2.0 * math.pi / dw, transient=transient,
                            coulomb=coulomb)
    return IrregularComparison(hs=float(hs), tz=float(tz), heading_deg=float(heading_deg),
                               omega_ref=w_ref, linear_sum=float(np.sum(zeta**2 * p1)),
                               linear_spectral=lin_f, nonlinear=nl, seed=int(seed),
                               coulomb=bool(coulomb))
