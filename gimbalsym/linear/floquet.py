"""Periodic steady states under a periodic excitation and their Floquet multipliers.

The one-period flow map ``x(T) = Phi(x(0))`` is a CASADI CVODES integrator driven by a
periodic :class:`~gimbalsym.excitation.Excitation` - typically the harmonic base motion
of thesis eqs. 5.28-5.31 (:class:`~gimbalsym.excitation.HarmonicExcitation`) - with the
model's outputs as quadratures (their period means are the steady-state mean powers).
A periodic orbit solves ``Phi(x0) - x0 = 0`` by Newton's method with the monodromy
matrix ``dPhi/dx0`` from CVODES forward sensitivities; the eigenvalues of the monodromy
matrix are the Floquet multipliers.  All multipliers inside the unit circle:
asymptotically stable; any outside: unstable (a small disturbance grows every period).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from functools import lru_cache
from types import MappingProxyType
from typing import Any

import casadi as ca
import numpy as np

from ..errors import InputError, PeriodicOrbitError
from ..excitation import Excitation, HarmonicExcitation, InputMap
from ..numeric.model import NumericModel
from ..validation import check_integer


def harmonic_inputs(
    model: NumericModel,
    t: Any,
    excitation: Excitation,
    *,
    theta: Any = None,
    channel_map: Mapping[str, str] | None = None,
) -> Any:
    """Input vector of ``model`` driven by ``excitation`` at time ``t``.

    Numeric times give a numpy array (``(n_u,)`` for a scalar time, ``(n_t, n_u)`` for a
    vector); a CasADi time or ``theta`` gives a CasADi column.

    Parameters
    ----------
    model
        The model whose input order is produced.
    t
        Time [s]: float, 1-D array or CasADi symbol.
    excitation
        The excitation (e.g. :class:`~gimbalsym.excitation.HarmonicExcitation`).
    theta
        Family parameter vector (possibly symbolic) replacing ``excitation.theta``.
    channel_map
        Model input -> excitation channel for inputs not named as a channel.

    Raises
    ------
    InputError
        A model input that no channel of the excitation drives.
    """
    imap = InputMap.for_model(model, excitation.channels, channel_map)
    imap.require_driven(f"model {model.name!r}")
    if isinstance(t, (ca.SX, ca.MX)) or isinstance(theta, (ca.SX, ca.MX)):
        th = excitation.theta if theta is None else theta
        return imap.apply(excitation.expression(t, th))
    if theta is not None:
        f = excitation.function()
        tt = np.atleast_1d(np.asarray(t, dtype=float))
        vals = np.column_stack([np.asarray(f(ti, theta)).ravel() for ti in tt]).T
    else:
        vals = excitation.values(t)
    u = imap.apply(vals)
    return u[0] if np.ndim(t) == 0 else u


def _periodic(excitation: Any) -> float:
    if not isinstance(excitation, Excitation):
        raise InputError(f"excitation must be a gimbalsym.excitation.Excitation, got "
                         f"{type(excitation).__name__}")
    T = excitation.period_s
    if T is None:
        raise InputError(f"{type(excitation).__name__} is not periodic (period_s is None); a "
                         "periodic orbit needs a periodic excitation")
    return float(T)


@lru_cache(maxsize=64)
def _flow(model: NumericModel, excitation: Excitation, channel_map: tuple, rtol: float,
          atol: float, n_grid: int) -> tuple[ca.Function, ca.Function, ca.Function]:
    """``(x0, p) -> (xf, monodromy, mean outputs)`` and sampled trajectory, cached."""
    x, p, t = ca.SX.sym("x", model.n_x), ca.SX.sym("p", model.n_p), ca.SX.sym("t")
    u = harmonic_inputs(model, t, excitation, channel_map=dict(channel_map))
    T = _periodic(excitation)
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


def shooting_functions(model: NumericModel, excitation: Excitation, *,
                       channel_map: Mapping[str, str] | None = None, rtol: float = 1e-10,
                       atol: float = 1e-12, n_grid: int = 200
                       ) -> tuple[ca.Function, ca.Function, ca.Function]:
    """The CVODES functions :func:`periodic_orbit` shoots with (the same arguments):
    ``(x0, p) -> (x(T), monodromy, period-mean outputs)``, ``(x0, p) -> (x(T), period-mean
    outputs)`` and ``(x0, p) ->`` the period sampled; built once per (model, excitation,
    tolerances, grid) in a process.  Building them makes new CasADi expressions: a caller
    that shoots on a worker thread builds them first, on its own thread."""
    cmap = tuple(sorted(dict(channel_map or {}).items()))
    return _flow(model, excitation, cmap, float(rtol), float(atol), int(n_grid))


@dataclass(frozen=True)
class PeriodicOrbit:
    """A periodic steady state and its Floquet stability.

    Attributes
    ----------
    model_name
        Model name.
    excitation
        The periodic excitation (its period is the orbit's).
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
    excitation: Excitation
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
    def frequency_hz(self) -> float:
        """Excitation frequency ``1 / period`` [Hz]."""
        return 1.0 / float(self.excitation.period_s)

    @property
    def amplitude(self) -> float | None:
        """Horizontal base amplitude ``X_o`` [m] of a harmonic excitation (else ``None``)."""
        return getattr(self.excitation, "amplitude", None)

    @property
    def heading_deg(self) -> float | None:
        """Base-motion direction ``mu`` [deg] of a harmonic excitation (else ``None``)."""
        return getattr(self.excitation, "heading_deg", None)

    @property
    def vertical_amplitude(self) -> float | None:
        """Vertical amplitude ``Z_o`` [m] of a harmonic excitation (else ``None``)."""
        return getattr(self.excitation, "vertical_amplitude", None)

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
    excitation: Excitation | None = None,
    frequency_hz: float | None = None,
    amplitude: float | None = None,
    heading_deg: float = 0.0,
    vertical_amplitude: float = 0.0,
    channel_map: Mapping[str, str] | None = None,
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
        A model whose inputs the excitation drives.
    parameters
        Parameter overrides or a full vector.
    excitation
        The periodic excitation, e.g.
        ``HarmonicExcitation(amplitude=0.01, frequency_hz=0.9, heading_deg=45)``.
    frequency_hz, amplitude, heading_deg, vertical_amplitude
        Shorthand for ``excitation=HarmonicExcitation(...)`` with these keywords
        [Hz, m, deg, m] (not together with ``excitation``).
    channel_map
        Model input -> excitation channel for inputs not named as a channel.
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
    if excitation is None:
        if frequency_hz is None or amplitude is None:
            raise InputError("periodic_orbit needs excitation=... (or frequency_hz and "
                             "amplitude for a harmonic base motion)")
        excitation = HarmonicExcitation(frequency_hz=frequency_hz, amplitude=amplitude,
                                        heading_deg=heading_deg,
                                        vertical_amplitude=vertical_amplitude)
    elif frequency_hz is not None or amplitude is not None:
        raise InputError("give either excitation or frequency_hz/amplitude, not both")
    period = _periodic(excitation)
    transient_periods = check_integer("transient_periods", transient_periods, lower=0)
    if isinstance(parameters, np.ndarray):
        p = np.array(parameters, dtype=float).ravel()
        if p.size != model.n_p:
            raise InputError(f"parameter vector must have {model.n_p} entries, got {p.size}")
    else:
        p = model.parameter_vector(dict(parameters or {}))
    mono, step, traj = shooting_functions(model, excitation, channel_map=channel_map,
                                          rtol=rtol, atol=atol, n_grid=n_grid)
    x = np.zeros(model.n_x) if x_guess is None else np.asarray(x_guess, dtype=float).ravel()
    if x.size != model.n_x:
        raise ValueError(f"x_guess must have {model.n_x} entries, got {x.size}")
    for _ in range(transient_periods):
        x = np.asarray(step(x, p)[0]).ravel()
    res = np.inf
    it = 0
    eye = np.eye(model.n_x)
    last = None  # mono at the current x (reused when Newton stops there)
    for it in range(1, max_newton + 1):  # noqa: B007
        last = tuple(np.asarray(v) for v in mono(x, p))
        xf, J, _ = last
        r = xf.ravel() - x
        res = float(np.abs(r).max())
        if res < tol:
            it -= 1
            break
        dx = np.linalg.solve(J - eye, -r)
        # Damp very large steps (far from the orbit).
        scale = min(1.0, 1.0 / max(np.abs(dx[: model.n_q]).max(), 1e-300))
        x = x + scale * dx
        last = None
    xf, J, qmean = last if last is not None else (np.asarray(v) for v in mono(x, p))
    res = float(np.abs(xf.ravel() - x).max())
    converged = res < max(tol, 10 * tol)
    if not converged and raise_on_failure:
        raise PeriodicOrbitError(
            f"model {model.name!r}: no periodic orbit found under {excitation} (periodicity "
            f"residual {res:.3g} after {max_newton} Newton steps)"
        )
    mult = np.linalg.eigvals(J)
    mult = mult[np.argsort(-np.abs(mult))]
    xs = np.asarray(traj(x, p)).T
    t = np.concatenate([[0.0], np.linspace(0.0, period, n_grid + 1)[1:]])
    xs = np.vstack([x, xs])
    for a in (x, J, mult, xs, p, t):
        a.setflags(write=False)
    return PeriodicOrbit(
        model_name=model.name, excitation=excitation, x0=x, monodromy=J, multipliers=mult,
        mean_outputs=MappingProxyType(dict(zip(model.outputs, qmean.ravel().tolist()))),
        t=t, x=xs, converged=bool(converged), residual=res, newton_iterations=int(it),
        parameters=p,
    )


def settled_trajectory(model: NumericModel, parameters: np.ndarray, *,
                       excitation: Excitation, periods: int, rtol: float = 1e-7,
                       atol: float = 1e-9, n_grid: int = 200,
                       x_start: np.ndarray | None = None
                       ) -> tuple[np.ndarray, np.ndarray]:
    """One period of the motion after ``periods`` periods from rest (or from
    ``x_start``), without Newton.

    The state a real harvester settles on (approximately, when ``periods`` exceeds the
    decay time): a cheap start for a Newton solve elsewhere, e.g. on the collocation
    equations, where :func:`periodic_orbit`'s shooting Newton (one sensitivity period
    per iteration) would cost several times more.

    Parameters
    ----------
    model
        A model whose inputs the excitation drives.
    parameters
        Full parameter vector.
    excitation
        The periodic excitation.
    periods
        Periods integrated from rest first (>= 0).
    rtol, atol, n_grid
        CVODES tolerances and samples of the returned period.
    x_start
        State at ``t = 0`` (default rest), e.g. an unstable orbit kicked along its
        unstable Floquet direction: the motion the device falls into from there.

    Returns
    -------
    t, x
        Times [s] of the ``n_grid + 1`` samples from 0 to the period and the states
        there, shape ``(n_grid + 1, n_x)``.
    """
    periods = check_integer("periods", periods, lower=0)
    p = np.asarray(parameters, dtype=float).ravel()
    _, step, traj = _flow(model, excitation, (), float(rtol), float(atol), int(n_grid))
    x = np.zeros(model.n_x) if x_start is None else np.array(x_start, dtype=float).ravel()
    if x.size != model.n_x:
        raise ValueError(f"x_start must have {model.n_x} entries, got {x.size}")
    for _ in range(periods):
        x = np.asarray(step(x, p)[0]).ravel()
    t = np.linspace(0.0, _periodic(excitation), n_grid + 1)
    return t, np.vstack([x, np.asarray(traj(x, p)).T])
