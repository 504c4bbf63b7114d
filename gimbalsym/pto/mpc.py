"""The non-causal optimum of an irregular realisation, and the reference (nonlinear) MPC.

At every control step ``h`` the controller solves the free-torque problem over the
prediction horizon ``H`` (the wave known over it: the excitation of the realisation):
direct collocation (Legendre, ``degree`` points per step) from the measured state,
maximising the net electrical energy over the horizon under the torque and swing
limits (:mod:`gimbalsym.pto.control`'s generator and limits), applies the first step's
torque polynomial to the plant (CVODES) and moves on.  The **non-causal optimum** of
the same realisation is the same transcription over its whole repeat period with
``x(T) = x(0)``: the best any controller can do on it, knowing the whole record.

No terminal cost: the horizon's end gives its stored energy away ("end effect"), which
a longer horizon pushes further from the step applied; the horizon study shows how long
it must be.
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from ..errors import InputError
from ..excitation import InputMap
from ..excitation.harmonic import HarmonicExcitation
from ..excitation.irregular import IrregularExcitation
from ..roles import model_roles
from ..validation import check_number
from .control import IDEAL_GENERATOR, ControlLimits, Generator, controlled_point
from .control_sim import _lagrange
from .limits import search_domain
from .transcription import collocation_coefficients

__all__ = ["MPCResult", "noncausal_optimum", "receding_horizon_nlp"]


@dataclass(frozen=True)
class MPCResult:
    """A receding-horizon run (or the non-causal optimum, ``horizon_s = None``).

    Attributes
    ----------
    horizon_s, step_s, duration_s
        Prediction horizon, control step and simulated duration [s].
    net_power, mechanical_power, power_back
        Mean net electrical, mechanical PTO and returned power [W] over the run.
    solves, iterations
        NLP solves and IPOPT iterations.
    wall_s
        Wall time [s]; ``real_time_factor = duration_s / wall_s``.
    t, torque, x
        Step start times [s], the torque at each step's collocation points
        ``(steps, n_axes, degree)`` [N m], states at the step starts ``(steps + 1, n_x)``.
    step_energy
        Per step: net electrical, mechanical and returned energy [J] ``(steps, 3)``
        (the plant's CVODES quadratures; empty for the non-causal optimum).
    """

    horizon_s: float | None
    step_s: float
    duration_s: float
    net_power: float
    mechanical_power: float
    power_back: float
    solves: int
    iterations: int
    wall_s: float
    t: np.ndarray
    torque: np.ndarray
    x: np.ndarray
    step_energy: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))

    def mean_after(self, t_from: float) -> tuple[float, float, float]:
        """Mean net, mechanical and returned power [W] over the steps starting at or
        after ``t_from`` [s] (the steady state after the start's transient)."""
        keep = self.t >= t_from - 1e-9 * self.step_s
        if not keep.any():
            raise InputError(f"t_from = {t_from:g} s is out of range; valid range "
                             f"[0, {self.t[-1]:g}] s")
        e = self.step_energy[keep].sum(axis=0) / (keep.sum() * self.step_s)
        return float(e[0]), float(e[1]), float(e[2])

    @property
    def real_time_factor(self) -> float:
        """Simulated seconds per wall second [-]."""
        return self.duration_s / max(self.wall_s, 1e-12)


class _Horizon:
    """Collocation over ``n`` steps of ``h`` from ``x0`` (or periodic), free torque."""

    def __init__(self, model: Any, exc: IrregularExcitation, *, n: int, h: float,
                 periodic: bool, limits: ControlLimits, generator: Generator,
                 axes: tuple[str, ...], pfix: np.ndarray, degree: int) -> None:
        m, d, na = model, degree, len(axes)
        self.model, self.axes, self.n, self.h, self.d = m, axes, n, h, d
        tau, Cm, Dm, Bm = collocation_coefficients(d)
        self.tau = tau
        n_pts, n_col = n * (d + 1), n * d
        Cb, Eb = np.zeros((n_pts, n_col)), np.zeros((n_pts, n))
        for k in range(n):
            for j in range(1, d + 1):
                Cb[k * (d + 1):(k + 1) * (d + 1), k * d + j - 1] = Cm[:, j]
            if periodic or k < n - 1:
                Eb[k * (d + 1):(k + 1) * (d + 1), k] = -Dm
                Eb[((k + 1) % n) * (d + 1), k] += 1.0
        cols = [k for k in range(n) if periodic or k < n - 1]
        Eb = Eb[:, cols]
        col = [k * (d + 1) + j for k in range(n) for j in range(1, d + 1)]
        s_col = np.array([(k + tau[j]) for k in range(n) for j in range(1, d + 1)]) * h
        X, U = ca.SX.sym("X", m.n_x, n_pts), ca.SX.sym("U", na, n_col)
        x0, t0, jscale = ca.SX.sym("x0", m.n_x), ca.SX.sym("t0"), ca.SX.sym("jscale")
        imap = InputMap.for_model(m, HarmonicExcitation.channels, {})
        theta = ca.DM(exc.theta)
        # (CasADi does not broadcast: one column per collocation time)
        u = ca.mtimes(ca.DM(imap.selection()),
                      ca.horzcat(*[exc.expression(t0 + tk, theta) for tk in s_col]))
        Xc = X[:, col]
        XD, _ = controlled_point(m, axes).map(n_col)(Xc, u, ca.DM(pfix), U)
        rows = [m.coordinates.index(a) for a in axes]
        PM = -U * ca.vertcat(*[Xc[m.n_q + r, :] for r in rows])
        g = [ca.vec(ca.mtimes(X, ca.DM(Cb)) - h * XD), ca.vec(ca.mtimes(X, ca.DM(Eb)))]
        if not periodic:
            g.append(X[:, 0] - x0)
        wq = ca.DM(np.tile(Bm[1:], n) / n)  # mean over the horizon
        parts = [ca.vec(X), ca.vec(U)]
        if generator.ideal:
            J = ca.sum1(ca.mtimes(PM, wq))
            PN = ca.fmax(-PM, 0)
            nsplit = 0
        else:
            PP, PN = ca.SX.sym("Pp", na, n_col), ca.SX.sym("Pn", na, n_col)
            parts += [ca.vec(PP), ca.vec(PN)]
            g.append(ca.vec(PP - PN - PM))
            eta = generator.efficiency
            J = ca.sum1(eta * ca.mtimes(PP, wq) - ca.mtimes(PN, wq) / eta
                        - generator.joint_resistance * ca.mtimes(U**2, wq))
            nsplit = 2 * na * n_col
        w = ca.vertcat(*parts)
        self.lbg = self.ubg = np.zeros(int(ca.vertcat(*g).shape[0]))  # all equalities
        nlp = {"x": w, "p": ca.vertcat(x0, t0, jscale), "f": -J / jscale,
               "g": ca.vertcat(*g)}
        opts = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes",
                "ipopt.tol": 1e-9, "ipopt.max_iter": 500, "ipopt.mu_strategy": "adaptive"}
        self.solver = ca.nlpsol("mpc_horizon", "ipopt", nlp, opts)
        self.post = ca.Function("mpc_post", [w, ca.vertcat(x0, t0, jscale)],
                                [J, ca.sum1(ca.mtimes(PM, wq)), ca.sum1(ca.mtimes(PN, wq))])
        lb, ub = np.full(w.shape[0], -np.inf), np.full(w.shape[0], np.inf)
        joints = m.coordinates  # pivot-driven models: every coordinate is a joint
        dom = search_domain(m, joints, m.parameter_dict(pfix))
        if limits.max_angle is not None:
            dom |= dict.fromkeys(joints, limits.max_angle)
        for name, b in dom.items():
            idx = m.states.index(name) + m.n_x * np.arange(n_pts)
            lb[idx], ub[idx] = -b, b
        off = m.n_x * n_pts
        tb = limits.torque_bound(generator)
        if tb is not None:
            lb[off:off + na * n_col], ub[off:off + na * n_col] = -tb, tb
        if nsplit:
            lb[off + na * n_col:] = 0.0
        self.lbw, self.ubw = lb, ub
        self.n_pts, self.n_col, self.na, self.nx = n_pts, n_col, na, m.n_x

    def solve(self, w0: np.ndarray, x0: np.ndarray, t0: float, jscale: float
              ) -> tuple[np.ndarray, int, bool]:
        p = np.concatenate([x0, [t0, jscale]])
        sol = self.solver(x0=np.clip(w0, self.lbw, self.ubw), p=p, lbx=self.lbw,
                          ubx=self.ubw, lbg=self.lbg, ubg=self.ubg)
        st = self.solver.stats()
        return np.asarray(sol["x"]).ravel(), int(st["iter_count"]), bool(st["success"])

    def split(self, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """States ``(n_x, n_pts)`` and torques ``(n_axes, n_col)`` of ``w``."""
        nX = self.nx * self.n_pts
        return (w[:nX].reshape((self.nx, -1), order="F"),
                w[nX:nX + self.na * self.n_col].reshape((self.na, -1), order="F"))


def _setup(model, excitation, limits, generator, axes, parameters, friction_width):
    if not isinstance(excitation, IrregularExcitation):
        raise InputError("MPC needs an IrregularExcitation (e.g. "
                         "pto.spectral.random_phase_realisation(...).excitation())")
    roles = model_roles(model)
    axes = tuple(roles.pto_axes if axes is None else axes)
    if not axes or any(roles.pto_joint(a) is None for a in axes):
        raise InputError(f"model {model.name!r} cannot take a PTO controller on axes {axes}: "
                         f"its PTO joints are {roles.pto_axes}")
    fixed = dict(parameters or {}) | dict.fromkeys(roles.friction_widths, friction_width)
    for a in axes:
        j = roles.pto_joint(a)
        for name in (j.damping, j.generators):
            if name is not None:
                fixed[name] = 0.0
    limits = ControlLimits() if limits is None else limits
    return axes, model.parameter_vector(fixed), limits, generator


def noncausal_optimum(model: Any, excitation: IrregularExcitation, *, step_s: float,
                      limits: ControlLimits | None = None,
                      generator: Generator = IDEAL_GENERATOR, axes: Sequence[str] | None = None,
                      parameters: Mapping[str, float] | None = None,
                      friction_width: float = 0.05, degree: int = 3) -> MPCResult:
    """The periodic free-torque optimum over the realisation's repeat period (the whole
    record known): the bound of every controller on it."""
    axes, pfix, limits, generator = _setup(model, excitation, limits, generator, axes,
                                           parameters, friction_width)
    T = excitation.period_s
    if T is None:
        raise InputError("the excitation has no repeat period (period_s): the non-causal "
                         "optimum is the periodic one over it")
    n = max(int(round(T / check_number("step_s", step_s, "s", lower=0.0,
                                       lower_inclusive=False))), 4)
    t0 = time.perf_counter()
    hz = _Horizon(model, excitation, n=n, h=T / n, periodic=True, limits=limits,
                  generator=generator, axes=axes, pfix=pfix, degree=degree)
    w0 = np.zeros(hz.lbw.shape[0])
    w, iters, ok = hz.solve(w0, np.zeros(model.n_x), 0.0, 1.0)
    scale = max(abs(float(hz.post(w, np.r_[np.zeros(model.n_x), 0.0, 1.0])[0])), 1e-9)
    w, it2, ok = hz.solve(w, np.zeros(model.n_x), 0.0, scale)
    if not ok:
        raise RuntimeError("the non-causal optimum did not converge")
    J, pm, pn = (float(v) for v in hz.post(w, np.r_[np.zeros(model.n_x), 0.0, scale]))
    X, U = hz.split(w)
    d = degree
    return MPCResult(None, T / n, T, J, pm, pn, 2, iters + it2, time.perf_counter() - t0,
                     np.arange(n) * T / n, U.reshape((len(axes), n, d)).transpose(1, 0, 2),
                     X[:, ::d + 1].T)


def receding_horizon_nlp(model: Any, excitation: IrregularExcitation, *, horizon_s: float,
                     step_s: float, duration_s: float, x0: Any = None,
                     limits: ControlLimits | None = None,
                     generator: Generator = IDEAL_GENERATOR,
                     axes: Sequence[str] | None = None,
                     parameters: Mapping[str, float] | None = None,
                     friction_width: float = 0.05, degree: int = 3) -> MPCResult:
    """The reference MPC: one IPOPT solve of the nonlinear collocation per step.

    (The fast MPC is :func:`gimbalsym.pto.mpc_qp.receding_horizon`.)

    Parameters
    ----------
    model
        A model with PTO joints driven at the pivot.
    excitation
        The realisation (its wave is the prediction over each horizon).
    horizon_s, step_s, duration_s
        Prediction horizon (>= ``step_s``; at most ``duration_s``), control step and
        run length [s].
    x0
        Initial state (default rest).
    limits, generator, axes, parameters, friction_width, degree
        As :class:`~gimbalsym.pto.control_nlp.ControlProblem`.
    """
    h = check_number("step_s", step_s, "s", lower=0.0, lower_inclusive=False)
    dur = check_number("duration_s", duration_s, "s", lower=h)
    H = check_number("horizon_s", horizon_s, "s", lower=h, upper=dur)
    axes, pfix, limits, generator = _setup(model, excitation, limits, generator, axes,
                                           parameters, friction_width)
    n_h, steps, d = int(round(H / h)), int(round(dur / h)), degree
    t_start = time.perf_counter()
    hz = _Horizon(model, excitation, n=n_h, h=h, periodic=False, limits=limits,
                  generator=generator, axes=axes, pfix=pfix, degree=degree)
    plant = _plant(model, excitation, axes, generator, pfix, hz.tau, d, h)
    x = np.zeros(model.n_x) if x0 is None else np.asarray(x0, dtype=float).copy()
    w = np.concatenate([np.tile(x, hz.n_pts), np.zeros(hz.lbw.shape[0] - model.n_x * hz.n_pts)])
    scale, iters = 1e-3, 0
    xs, torques, energy = [x.copy()], [], []
    for k in range(steps):
        w, it, _ = hz.solve(w, x, k * h, scale)
        iters += it
        scale = max(abs(float(hz.post(w, np.r_[x, k * h, 1.0])[0])), 1e-9)
        _, U = hz.split(w)
        uk = U[:, :d]
        res = plant(x0=x, p=np.concatenate([uk.ravel(order="F"), [k * h]]))
        x = np.asarray(res["xf"]).ravel()
        energy.append(np.asarray(res["qf"]).ravel())
        xs.append(x.copy())
        torques.append(uk.copy())
        w = _shift(w, hz)  # warm start of the next step
    dur = steps * h
    E = np.array(energy)
    q = E.sum(axis=0) / dur
    return MPCResult(H, h, dur, float(q[0]), float(q[1]), float(q[2]), steps, iters,
                     time.perf_counter() - t_start, np.arange(steps) * h, np.array(torques),
                     np.array(xs), E)


def _shift(w: np.ndarray, hz: _Horizon) -> np.ndarray:
    """The solution one step later: drop the first step, repeat the last."""
    nx, d, na = hz.nx, hz.d, hz.na
    X, U = hz.split(w)
    X = np.concatenate([X[:, d + 1:], X[:, -(d + 1):]], axis=1)
    U = np.concatenate([U[:, d:], U[:, -d:]], axis=1)
    out = [X.ravel(order="F"), U.ravel(order="F")]
    rest = w[nx * hz.n_pts + na * hz.n_col:]
    for block in np.split(rest, 2) if rest.size else ():  # P+ and P-, (na, n_col) each
        B = block.reshape((na, -1), order="F")
        out.append(np.concatenate([B[:, d:], B[:, -d:]], axis=1).ravel(order="F"))
    return np.concatenate(out)


def _plant(model: Any, exc: IrregularExcitation, axes: tuple[str, ...], gen: Generator,
           pfix: np.ndarray, tau: np.ndarray, d: int, h: float) -> Any:
    """CVODES over one step of the plant under the step's torque polynomial (the
    Lagrange interpolant through its collocation points); quadratures: the energies
    [J] net electrical (exact gear split), mechanical and returned."""
    m, na = model, len(axes)
    x, s = ca.SX.sym("x", m.n_x), ca.SX.sym("s")
    uk, t0 = ca.SX.sym("uk", na, d), ca.SX.sym("t0")
    imap = InputMap.for_model(m, HarmonicExcitation.channels, {})
    u = ca.mtimes(ca.DM(imap.selection()), exc.expression(t0 + h * s, ca.DM(exc.theta)))
    basis = _lagrange(tau, s)
    tq = ca.vertcat(*[sum(uk[a_i, j] * basis[j] for j in range(d)) for a_i in range(na)])
    xd, _ = controlled_point(m, axes)(x, u, ca.DM(pfix), tq)
    rows = [m.coordinates.index(a) for a in axes]
    pm = ca.vertcat(*[-tq[a_i] * x[m.n_q + r] for a_i, r in enumerate(rows)])
    eta = gen.efficiency
    net = ca.sum1(eta * ca.fmax(pm, 0) + ca.fmin(pm, 0) / eta) \
        - gen.joint_resistance * ca.sumsqr(tq)
    quad = ca.vertcat(net, ca.sum1(pm), ca.sum1(ca.fmax(-pm, 0)))
    return ca.integrator("mpc_plant", "cvodes",
                         {"x": x, "t": s, "p": ca.vertcat(ca.vec(uk), t0), "ode": h * xd,
                          "quad": h * quad}, 0.0, 1.0,
                         {"abstol": 1e-10, "reltol": 1e-10, "max_num_steps": 20000})
