"""Periodic steady states under harmonic base excitation and their Floquet multipliers.

The one-period flow map ``x(T) = Phi(x(0))`` is a CASADI CVODES integrator with the
time-dependent harmonic pivot motion of thesis eqs. 5.28-5.31,

    X_p = X_o sin(W t) cos(mu),   Y_p = X_o sin(W t) sin(mu),   Z_p = Z_o sin(W t),

and the model's outputs as quadratures (their period means are the steady-state mean
powers).  A periodic orbit solves ``Phi(x0) - x0 = 0`` by Newton's method with the
monodromy matrix ``dPhi/dx0`` from CVODES forward sensitivities; the eigenvalues of the
monodromy matrix are the Floquet multipliers.  All multipliers inside the unit circle:
asymptotically stable; any outside: unstable (a small disturbance grows every period).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import casadi as ca
import numpy as np

from ..errors import PeriodicOrbitError
from ..numeric.model import NumericModel

_AXES = ("X", "Y", "Z")


def harmonic_inputs(
    model: NumericModel,
    t: Any,
    *,
    amplitude: Any,
    omega: Any,
    heading: Any = 0.0,
    vertical_amplitude: Any = 0.0,
) -> Any:
    """Input vector of ``model`` for harmonic base motion at time ``t`` (eqs. 5.28-5.31).

    Works with floats, numpy arrays and CasADi symbols alike.

    Parameters
    ----------
    model
        The model whose input order is produced (missing axes are ignored).
    t
        Time [s].
    amplitude
        Horizontal base displacement amplitude ``X_o`` [m].
    omega
        Excitation angular frequency ``W`` [rad/s].
    heading
        Heading ``mu`` [rad] of the base motion from the ``x_p`` axis.
    vertical_amplitude
        Vertical amplitude ``Z_o`` [m].

    Returns
    -------
    casadi.SX/MX or numpy.ndarray
        Inputs in the order of ``model.inputs``.
    """
    sym = isinstance(t, (ca.SX, ca.MX)) or any(
        isinstance(v, (ca.SX, ca.MX)) for v in (amplitude, omega, heading, vertical_amplitude))
    sin, cos = (ca.sin, ca.cos) if sym else (np.sin, np.cos)
    s, c = sin(omega * t), cos(omega * t)
    amp = {"X": amplitude * cos(heading), "Y": amplitude * sin(heading),
           "Z": vertical_amplitude}
    values = []
    for name in model.inputs:
        axis, _, deriv = name.partition("_p")
        if axis not in _AXES:
            raise ValueError(f"model {model.name!r} has a non-pivot input {name!r}")
        a = amp[axis]
        if deriv == "":
            values.append(a * s)
        elif deriv == "_dot":
            values.append(a * omega * c)
        elif deriv == "_ddot":
            values.append(-a * omega * omega * s)
        else:
            raise ValueError(f"model {model.name!r} has an unexpected input {name!r}")
    if sym:
        return ca.vertcat(*values) if values else ca.SX(0, 1)
    return np.array(values, dtype=float)


@lru_cache(maxsize=64)
def _flow(model: NumericModel, omega: float, amplitude: float, heading: float,
          vertical_amplitude: float, rtol: float, atol: float, n_grid: int) -> ca.Function:
    """``(x0, p) -> (xf, monodromy, mean outputs)`` and sampled trajectory, cached."""
    x, p, t = ca.SX.sym("x", model.n_x), ca.SX.sym("p", model.n_p), ca.SX.sym("t")
    u = harmonic_inputs(model, t, amplitude=amplitude, omega=omega, heading=heading,
                        vertical_amplitude=vertical_amplitude)
    T = 2 * math.pi / omega
    dae = {"x": x, "p": p, "t": t, "ode": model.ode(x, u, p), "quad": model.output(x, u, p)}
    opts = {"abstol": atol, "reltol": rtol, "max_num_steps": 200000}
    F = ca.integrator("period", "cvodes", dae, 0.0, T, opts)
    grid = np.linspace(0.0, T, n_grid + 1)[1:]
    G = ca.integrator("grid", "cvodes", {k: v for k, v in dae.items() if k != "quad"},
                      0.0, grid, opts)
    x0, pm = ca.MX.sym("x0", model.n_x), ca.MX.sym("p", model.n_p)
    r = F(x0=x0, p=pm)
    mono = ca.Function("mono", [x0, pm], [r["xf"], ca.jacobian(r["xf"], x0), r["qf"] / T])
    step = ca.Function("step", [x0, pm], [r["xf"], r["qf"] / T])
    traj = ca.Function("traj", [x0, pm], [G(x0=x0, p=pm)["xf"]])
    return mono, step, traj


@dataclass(frozen=True)
class PeriodicOrbit:
    """A periodic steady state and its Floquet stability.

    Attributes
    ----------
    model_name
        Model name.
    frequency_hz, amplitude, heading_deg, vertical_amplitude
        Excitation (Hz, m, deg, m).
    x0
        State at ``t = 0`` (phase of ``sin(W t)``) on the orbit.
    monodromy
        ``dx(T)/dx(0)`` [-].
    multipliers
        Floquet multipliers (eigenvalues of the monodromy matrix), by decreasing modulus.
    mean_outputs
        Period mean of every model output (e.g. ``P_pto`` [W]).
    t, x
        One period sampled: times [s] (``t[0] = 0``) and states, shape ``(n_t, n_x)``.
    converged
        Newton converged to ``residual < tol``.
    residual
        ``max |x(T) - x(0)|`` at the returned point.
    newton_iterations
        Newton steps taken after the transient.
    parameters
        Parameter vector.
    """

    model_name: str
    frequency_hz: float
    amplitude: float
    heading_deg: float
    vertical_amplitude: float
    x0: np.ndarray
    monodromy: np.ndarray
    multipliers: np.ndarray
    mean_outputs: Mapping[str, float]
    t: np.ndarray
    x: np.ndarray
    converged: bool
    residual: float
    newton_iterations: int
    parameters: np.ndarray

    @property
    def spectral_radius(self) -> float:
        """Largest Floquet multiplier modulus [-]."""
        return float(np.abs(self.multipliers).max())

    @property
    def stability(self) -> str:
        """``"stable"``, ``"unstable"`` or ``"marginal"`` (``|mu| = 1`` within 1e-6)."""
        r = self.spectral_radius
        if r < 1 - 1e-6:
            return "stable"
        if r > 1 + 1e-6:
            return "unstable"
        return "marginal"

    @property
    def stable(self) -> bool:
        """True for an asymptotically stable orbit."""
        return self.stability == "stable"

    def amplitudes(self, n_q: int | None = None) -> np.ndarray:
        """Half peak-to-peak of each coordinate over the period [rad]."""
        n = self.x.shape[1] // 2 if n_q is None else n_q
        q = self.x[:, :n]
        return 0.5 * (q.max(axis=0) - q.min(axis=0))

    def peak_rates(self) -> np.ndarray:
        """Maximum ``|qd|`` of each coordinate over the period [rad/s]."""
        n = self.x.shape[1] // 2
        return np.abs(self.x[:, n:]).max(axis=0)


def periodic_orbit(
    model: NumericModel,
    parameters: Mapping[str, float] | np.ndarray | None = None,
    *,
    frequency_hz: float,
    amplitude: float,
    heading_deg: float = 0.0,
    vertical_amplitude: float = 0.0,
    x_guess: np.ndarray | None = None,
    transient_periods: int = 10,
    tol: float = 1e-9,
    max_newton: int = 30,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    n_grid: int = 200,
    raise_on_failure: bool = True,
) -> PeriodicOrbit:
    """Periodic steady state by shooting, with its monodromy matrix and Floquet multipliers.

    Parameters
    ----------
    model
        A model with pivot inputs.
    parameters
        Parameter overrides or a full vector.
    frequency_hz
        Excitation frequency [Hz] (> 0).
    amplitude
        Horizontal base amplitude ``X_o`` [m] (>= 0).
    heading_deg
        Heading ``mu`` [deg].
    vertical_amplitude
        Vertical base amplitude ``Z_o`` [m] (>= 0).
    x_guess
        Initial state; default rest.  Transient periods are integrated from it first
        (use ``transient_periods=0`` to converge onto an unstable orbit).
    transient_periods
        Periods simulated before Newton (>= 0).
    tol
        Periodicity tolerance on ``max |x(T) - x(0)|``.
    max_newton
        Newton iterations allowed.
    rtol, atol
        CVODES tolerances.
    n_grid
        Samples of the returned period.
    raise_on_failure
        Raise :class:`PeriodicOrbitError` if Newton does not converge (else return the
        unconverged orbit with ``converged=False``).
    """
    if not (math.isfinite(frequency_hz) and frequency_hz > 0):
        raise ValueError(f"frequency_hz must be finite and > 0 Hz, got {frequency_hz}")
    if not (math.isfinite(amplitude) and amplitude >= 0):
        raise ValueError(f"amplitude must be finite and >= 0 m, got {amplitude}")
    if not (math.isfinite(vertical_amplitude) and vertical_amplitude >= 0):
        raise ValueError(f"vertical_amplitude must be >= 0 m, got {vertical_amplitude}")
    if transient_periods < 0:
        raise ValueError(f"transient_periods must be >= 0, got {transient_periods}")
    if isinstance(parameters, np.ndarray):
        p = np.array(parameters, dtype=float).ravel()
        if p.size != model.n_p:
            raise ValueError(f"parameter vector must have {model.n_p} entries, got {p.size}")
    else:
        p = model.parameter_vector(dict(parameters or {}))
    omega = 2 * math.pi * frequency_hz
    mono, step, traj = _flow(model, float(omega), float(amplitude),
                             float(math.radians(heading_deg)), float(vertical_amplitude),
                             float(rtol), float(atol), int(n_grid))
    x = np.zeros(model.n_x) if x_guess is None else np.asarray(x_guess, dtype=float).ravel()
    if x.size != model.n_x:
        raise ValueError(f"x_guess must have {model.n_x} entries, got {x.size}")
    for _ in range(transient_periods):
        x = np.asarray(step(x, p)[0]).ravel()
    res = np.inf
    it = 0
    eye = np.eye(model.n_x)
    for it in range(1, max_newton + 1):  # noqa: B007
        xf, J, _ = (np.asarray(v) for v in mono(x, p))
        r = xf.ravel() - x
        res = float(np.abs(r).max())
        if res < tol:
            it -= 1
            break
        dx = np.linalg.solve(J - eye, -r)
        # Damp very large steps (far from the orbit).
        scale = min(1.0, 1.0 / max(np.abs(dx[: model.n_q]).max(), 1e-300))
        x = x + scale * dx
    xf, J, qmean = (np.asarray(v) for v in mono(x, p))
    res = float(np.abs(xf.ravel() - x).max())
    converged = res < max(tol, 10 * tol)
    if not converged and raise_on_failure:
        raise PeriodicOrbitError(
            f"model {model.name!r}: no periodic orbit found at {frequency_hz} Hz, X_o="
            f"{amplitude} m (periodicity residual {res:.3g} after {max_newton} Newton steps)"
        )
    mult = np.linalg.eigvals(J)
    mult = mult[np.argsort(-np.abs(mult))]
    xs = np.asarray(traj(x, p)).T
    T = 1.0 / frequency_hz
    t = np.concatenate([[0.0], np.linspace(0.0, T, n_grid + 1)[1:]])
    xs = np.vstack([x, xs])
    for a in (x, J, mult, xs, p, t):
        a.setflags(write=False)
    from types import MappingProxyType

    return PeriodicOrbit(
        model_name=model.name, frequency_hz=float(frequency_hz), amplitude=float(amplitude),
        heading_deg=float(heading_deg), vertical_amplitude=float(vertical_amplitude),
        x0=x, monodromy=J, multipliers=mult,
        mean_outputs=MappingProxyType(dict(zip(model.outputs, qmean.ravel().tolist()))),
        t=t, x=xs, converged=bool(converged), residual=res, newton_iterations=int(it),
        parameters=p,
    )
