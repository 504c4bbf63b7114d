r"""Receding-horizon (MPC) PTO control as one compiled QP per control step.

The fast MPC of :mod:`gimbalsym.pto` (the reference, one IPOPT solve of the nonlinear
collocation per step, is :func:`gimbalsym.pto.mpc.receding_horizon_nlp`).

**Prediction model.**  The model linearised at rest (``x = 0``; CasADi Jacobians of the
controlled model, its Coulomb friction off: the smooth sign's slope at rest is not a
damping), discretised exactly for a torque held over each control step ``h``
(zero-order hold, ``expm``):

    x[k+1] = Ad x[k] + Bd tau[k] + Re(sum_j D_j exp(i w_j (t0 + k h))),

the wave prediction ``D_j`` the exact step response to each excitation phasor (the
realisation's components), so a whole horizon's prediction is a fixed matrix times
``[x0, cos(w t0), sin(w t0)]``.  Over ``n`` steps the energy the PTO takes,
``-sum tau[k] (q[k+1] - q[k])`` (exact for a held torque), is quadratic in the torques:
the plan maximises a concave lower bound of the net energy ``a E - b |E|`` (``a, b =
(1/eta +- eta)/2``; ``|E| <= (h tau^2/c0 + c0 dq^2/h)/2``) minus the copper loss
``h R_j sum tau^2`` (the plant accounts the gear split exactly) - a strictly convex QP
(the linear plant is passive) with the torque limit as bounds and the angle and speed
limits as soft state bounds (exact L1 penalty plus a small quadratic one: always
feasible).

**One compiled call.**  One control step - the plan (the unconstrained optimum, a
matrix product, when it meets every bound; else the QP, ``casadi.conic``, warm-started
from the previous plan shifted by one step), the first torque applied to the *nonlinear*
plant over the step (classical RK4, ``substeps`` per step, with the energy quadratures:
net electrical with the exact gear split, mechanical, returned) - is one CasADi
function; ``mapaccum`` chains ``chunk`` steps into one call, and Python loops over the
chunks only.
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from typing import Any

import casadi as ca
import numpy as np
from scipy.linalg import expm

from ..errors import InputError
from ..excitation import InputMap
from ..excitation.harmonic import HarmonicExcitation
from ..excitation.irregular import IrregularExcitation
from ..roles import model_roles
from ..validation import check_choice, check_integer, check_number
from .control import IDEAL_GENERATOR, ControlLimits, Generator, controlled_point
from .mpc import MPCResult, _setup

__all__ = ["QP_SOLVERS", "linear_prediction", "receding_horizon"]

QP_SOLVERS = ("daqp", "qpoases", "osqp", "qrqp")
"""``casadi.conic`` (qpsol) plugins the MPC can use (``daqp``, the default - a dense
active-set solver, silent - and ``qrqp``, CasADi's own, ship with CasADi; qpOASES
prints its banner on stdout)."""

_PENALTY = 10.0
"""Soft-bound L1 weight per unit of the largest (torque bound, K q_max) [-]."""


def _phasors(exc: IrregularExcitation, select: np.ndarray) -> np.ndarray:
    """Complex input amplitude of each component: ``u(t) = Re(sum_j U_j e^{i w_j t})``
    ``(n_u, n_components)`` (each component alone, read at ``t = 0`` and a quarter
    period later)."""
    cols = []
    for w, a, ph in zip(exc.omega, exc.acceleration_amplitude, exc.phase, strict=True):
        one = IrregularExcitation(omega=[w], acceleration_amplitude=[a], phase=[ph],
                                  heading_deg=exc.heading_deg)
        v = one.values(np.array([0.0, 0.5 * np.pi / w]))
        cols.append(select @ (v[0] - 1j * v[1]))
    return np.array(cols).T


def linear_prediction(model: Any, pfix: np.ndarray, axes: Sequence[str], *,
                      coulomb: Sequence[str] = ()) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(A, B_u, B_tau)`` of the controlled model at rest, the parameters ``coulomb``
    (Coulomb friction torques) set to 0."""
    m = model
    p = np.array(pfix, dtype=float)
    for name in coulomb:
        p[list(m.parameters).index(name)] = 0.0
    x, u, tq = ca.SX.sym("x", m.n_x), ca.SX.sym("u", m.n_u), ca.SX.sym("tq", len(axes))
    xd, _ = controlled_point(m, axes)(x, u, ca.DM(p), tq)
    f = ca.Function("lin", [x, u, tq], [xd, ca.jacobian(xd, x), ca.jacobian(xd, u),
                                        ca.jacobian(xd, tq)])
    xd0, A, Bu, Bt = (np.asarray(v) for v in f(np.zeros(m.n_x), np.zeros(m.n_u),
                                               np.zeros(len(axes))))
    if np.max(np.abs(xd0)) > 1e-9:
        raise InputError(f"model {m.name!r} is not at rest at x = 0 without excitation "
                         f"(|xdot| = {np.max(np.abs(xd0)):.3g}): the MPC's prediction "
                         "model is its linearisation at rest")
    return A, Bu, Bt


class _Plan:
    """The condensed QP of one horizon: ``z = [tau (n na), slacks (n nb)]``,
    minimise ``z' H z / 2 + g' z``, ``g = Gx x0 + Gc cos(w t0) + Gs sin(w t0)``; soft
    bounds ``lba <= Ac z - (Cx x0 + Cc cos + Cs sin) <= uba``."""

    def __init__(self, model: Any, exc: IrregularExcitation, *, n: int, h: float,
                 limits: ControlLimits, generator: Generator, axes: tuple[str, ...],
                 pfix: np.ndarray, loss_damping: float) -> None:
        m, na, nx = model, len(axes), model.n_x
        roles = model_roles(m)
        rows = [m.coordinates.index(a) for a in axes]
        coulomb = [p for fe in roles.friction if fe.kind == "coulomb" for p in fe.parameters]
        A, Bu, Bt = linear_prediction(m, pfix, axes, coulomb=coulomb)

        big = np.zeros((nx + na, nx + na))
        big[:nx, :nx], big[:nx, nx:] = A, Bt
        E = expm(big * h)
        Ad, Bd = E[:nx, :nx], E[:nx, nx:]
        imap = InputMap.for_model(m, HarmonicExcitation.channels, {})
        Uph = _phasors(exc, np.asarray(imap.selection()))
        self.U = Uph
        w = np.asarray(exc.omega)
        eye = np.eye(nx)
        # exact response over one step to each phasor from x = 0
        D = np.stack([np.linalg.solve(1j * wj * eye - A, (np.exp(1j * wj * h) * eye - Ad)
                                      @ (Bu @ Uph[:, j])) for j, wj in enumerate(w)], axis=1)
        # x[k] = Px[k] x0 + Pt[k] tau + Re(Pw[k] e^{i w t0}), k = 0..n
        Px = np.zeros((n + 1, nx, nx))
        Pt = np.zeros((n + 1, nx, n * na))
        Pw = np.zeros((n + 1, nx, w.size), dtype=complex)
        Px[0] = eye
        for k in range(n):
            Px[k + 1] = Ad @ Px[k]
            Pt[k + 1] = Ad @ Pt[k]
            Pt[k + 1][:, k * na:(k + 1) * na] += Bd
            Pw[k + 1] = Ad @ Pw[k] + D * np.exp(1j * w * k * h)
        # dq[k] = q[k+1] - q[k] of the PTO axes, stacked (n na)
        Sx = np.concatenate([Px[k + 1][rows] - Px[k][rows] for k in range(n)])
        St = np.concatenate([Pt[k + 1][rows] - Pt[k][rows] for k in range(n)])
        Sw = np.concatenate([Pw[k + 1][rows] - Pw[k][rows] for k in range(n)])
        eta, rj, nt = generator.efficiency, generator.joint_resistance, n * na
        Lq = np.hstack([Sx, Sw.real, -Sw.imag])  # dq = St tau + Lq feat
        # net = a E - b |E| - copper exactly (E = -tau dq, a, b the gear's mean and half
        # difference); |E| <= (h tau^2 / c0 + c0 dq^2 / h) / 2: the plan maximises this
        # convex lower bound of the net energy (tight for a damper c0)
        ga, gb = (eta + 1 / eta) / 2, (1 / eta - eta) / 2
        c0 = np.tile(np.full(na, loss_damping), n)
        Htt = (ga * (St + St.T) + np.diag(gb * h / c0 + 2 * h * rj)
               + St.T @ np.diag(gb * c0 / h) @ St)
        Gt = ga * Lq + St.T @ np.diag(gb * c0 / h) @ Lq
        Htt += 1e-9 * np.trace(Htt) / nt * np.eye(nt)  # the ideal generator
        if np.linalg.eigvalsh(0.5 * (Htt + Htt.T)).min() <= 0:
            raise InputError(f"the MPC plan of model {m.name!r} is not convex (its "
                             "linearisation at rest is not passive): it cannot take the "
                             "MPC")
        bounded = []  # (state index, bound): the soft state bounds
        if limits.max_angle is not None:
            bounded += [(i, limits.max_angle) for i in range(m.n_q)]
        if limits.max_speed is not None:
            bounded += [(m.n_q + r, limits.max_speed) for r in rows]
        nb = len(bounded)
        tb = limits.torque_bound(generator)
        # the axes' gravity stiffness [N m/rad] (the penalty's scale only)
        K = max(abs(A[m.n_q + r, r] / Bt[m.n_q + r, a]) for a, r in enumerate(rows))
        nz = nt + nb  # one slack per bounded state: its largest excess over the horizon
        H = np.zeros((nz, nz))
        H[:nt, :nt] = Htt
        G = np.zeros((nz, nx + 2 * w.size))
        G[:nt] = Gt
        g0 = np.zeros(nz)
        Ac = np.zeros((2 * n * nb, nz))
        C = np.zeros((2 * n * nb, nx + 2 * w.size))
        lba, uba = np.full(2 * n * nb, -np.inf), np.zeros(2 * n * nb)
        if nb:
            rho1 = _PENALTY * max(tb or 0.0, K * max(b for _, b in bounded), 1e-12)
            for b_i, (i, b) in enumerate(bounded):
                H[nt + b_i, nt + b_i] = rho1 / b
                g0[nt + b_i] = rho1
                Lx = np.hstack([Px[1:, i], Pw[1:, i].real, -Pw[1:, i].imag])  # (n, feat)
                for sign, r0 in ((1.0, 0), (-1.0, n)):
                    # sign x_i[k+1] - s_i <= b, x_i[k+1] = Pt tau + Lx feat
                    r = 2 * n * b_i + r0 + np.arange(n)
                    Ac[r, :nt] = sign * Pt[1:, i]
                    Ac[r, nt + b_i] = -1.0
                    C[r] = sign * Lx
                    uba[r] = b
        lbx, ubx = np.full(nz, -np.inf), np.full(nz, np.inf)
        if tb is not None:
            lbx[:n * na], ubx[:n * na] = -tb, tb
        lbx[nt:] = 0.0
        self.n, self.na, self.nb, self.nz, self.h, self.w = n, na, nb, nz, h, w
        self.H, self.g0, self.Ac = H, g0, Ac
        self.G, self.C = G, C  # g = g0 + G feat, soft rows' offsets C feat,
        # feat = [x0, cos(w t0), sin(w t0)]
        # the unconstrained optimum tau = K [...] and its soft rows R [...] (slacks 0)
        self.K = -np.linalg.solve(Htt, G[:nt])
        self.R = Ac[:, :nt] @ self.K - self.C
        self.lba, self.uba, self.lbx, self.ubx = lba, uba, lbx, ubx
        self.rows = rows

    def shift(self, z: Any) -> Any:
        """The plan one step later (drop the first step, repeat the last)."""
        n, na = self.n, self.na
        return ca.vertcat(z[na:n * na], z[(n - 1) * na:n * na], z[n * na:])


def _step_function(model: Any, exc: IrregularExcitation, plan: _Plan, axes: tuple[str, ...],
                   generator: Generator, pfix: np.ndarray, *, solver: str,
                   substeps: int) -> ca.Function:
    """``([x; z], t) -> ([x+; shifted z], [E_net, E_mech, E_back, tau0, QP used])``
    for one step."""
    m, na, nx, h = model, plan.na, model.n_x, plan.h
    opts: dict[str, Any] = {"error_on_fail": False}
    if solver == "qrqp":
        opts |= {"print_iter": False, "print_header": False, "print_info": False}
    elif solver == "qpoases":
        opts |= {"printLevel": "none"}
    elif solver == "osqp":
        opts |= {"osqp": {"verbose": False, "eps_abs": 1e-9, "eps_rel": 1e-9,
                          "polish": True}, "warm_start_primal": True}
    qp = ca.conic("mpc_qp", solver, {"h": ca.Sparsity.dense(plan.nz, plan.nz),
                                     "a": ca.Sparsity.dense(*plan.Ac.shape)}, opts)
    acc = ca.MX.sym("acc", nx + plan.nz)
    t = ca.MX.sym("t")
    x, z0 = acc[:nx], acc[nx:]
    w = ca.DM(plan.w)
    feat = ca.vertcat(x, ca.cos(w * t), ca.sin(w * t))  # the plan's data are affine in it
    g = ca.DM(plan.g0) + ca.mtimes(ca.DM(plan.G), feat)
    off = ca.mtimes(ca.DM(plan.C), feat)
    sol = qp(h=ca.DM(plan.H), g=g, a=ca.DM(plan.Ac), lba=ca.DM(plan.lba) - off,
             uba=ca.DM(plan.uba) - off, lbx=ca.DM(plan.lbx), ubx=ca.DM(plan.ubx), x0=z0)
    full = ca.Function("mpc_qp_step", [acc, t], [sol["x"]])
    # no bound active: the QP's optimum is the unconstrained one, z = [K feat, 0] (its
    # slacks at their bound 0, where the penalty's gradient is > 0) - a matrix product
    tau_u = ca.mtimes(ca.DM(plan.K), feat)
    viol = ca.vertcat(ca.mtimes(ca.DM(plan.R), feat) - ca.DM(plan.uba),
                      tau_u - ca.DM(plan.ubx[:plan.n * na]),
                      ca.DM(plan.lbx[:plan.n * na]) - tau_u)
    free = ca.Function("mpc_free_step", [acc, t],
                       [ca.vertcat(tau_u, ca.DM.zeros(plan.nz - plan.n * na))])
    pick = ca.Function.conditional("mpc_plan", [full], free)
    use_qp = ca.mmax(viol) > 0
    z = pick(ca.if_else(use_qp, 0, 1), acc, t)
    tau0 = z[:na]
    # the nonlinear plant over the step, RK4 on [x, E_net, E_mech, E_back]; its input at
    # the RK4 stage times t + s_m from the phasors: u = Re(U e^{i w s_m}) cos - Im(..) sin
    xs, us, tqs = ca.SX.sym("x", nx), ca.SX.sym("u", m.n_u), ca.SX.sym("tq", na)
    xd, _ = controlled_point(m, axes)(xs, us, ca.DM(pfix), tqs)
    pm = ca.vertcat(*[-tqs[a] * xs[m.n_q + r] for a, r in enumerate(plan.rows)])
    eta = generator.efficiency
    net = ca.sum1(eta * ca.fmax(pm, 0) + ca.fmin(pm, 0) / eta) \
        - generator.joint_resistance * ca.sumsqr(tqs)
    rhs = ca.Function("rhs", [xs, us, tqs],
                      [ca.vertcat(xd, net, ca.sum1(pm), ca.sum1(ca.fmax(-pm, 0)))])
    dt = h / substeps
    s_m = np.arange(2 * substeps + 1) * dt / 2
    rot = np.exp(1j * plan.w[None, None, :] * s_m[:, None, None]) * plan.U[None, :, :]
    rot = rot.reshape((-1, plan.w.size))  # ((2 substeps + 1) n_u, n_components)
    y0, U = ca.SX.sym("y0", nx + 3), ca.SX.sym("U", m.n_u, 2 * substeps + 1)
    y = y0
    for i in range(substeps):  # fixed RK4 (the graph is one call, no step control)
        u0, u1, u2 = U[:, 2 * i], U[:, 2 * i + 1], U[:, 2 * i + 2]
        k1 = rhs(y[:nx], u0, tqs)
        k2 = rhs(y[:nx] + dt / 2 * k1[:nx], u1, tqs)
        k3 = rhs(y[:nx] + dt / 2 * k2[:nx], u1, tqs)
        k4 = rhs(y[:nx] + dt * k3[:nx], u2, tqs)
        y = y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    plant = ca.Function("mpc_plant_rk4", [y0, U, tqs], [y])
    u_st = ca.mtimes(ca.DM(rot.real), feat[nx:nx + plan.w.size]) \
        - ca.mtimes(ca.DM(rot.imag), feat[nx + plan.w.size:])
    y1 = plant(ca.vertcat(x, ca.DM.zeros(3)), ca.reshape(u_st, m.n_u, 2 * substeps + 1),
               tau0)
    return ca.Function("mpc_step", [acc, t],
                       [ca.vertcat(y1[:nx], plan.shift(z)), ca.vertcat(y1[nx:], tau0, use_qp)])


def receding_horizon(model: Any, excitation: IrregularExcitation, *, horizon_s: float,
                     step_s: float, duration_s: float, x0: Any = None,
                     limits: ControlLimits | None = None,
                     generator: Generator = IDEAL_GENERATOR,
                     axes: Sequence[str] | None = None,
                     parameters: Mapping[str, float] | None = None,
                     friction_width: float = 0.05, substeps: int = 4,
                     solver: str = "daqp", chunk: int = 2000,
                     loss_damping: float = 0.1,
                     progress: Any = None) -> MPCResult:
    """Run the receding-horizon controller (module docstring) on the nonlinear plant.

    Parameters
    ----------
    model
        A model with PTO joints driven at the pivot, at rest at ``x = 0``.
    excitation
        The realisation (its components are the wave prediction over each horizon).
    horizon_s, step_s, duration_s
        Prediction horizon [s] (``step_s`` to ``duration_s``), control step [s] (the
        torque is held over it) and run length [s].
    x0
        Initial state (default rest).
    limits
        Torque (or current), angle and speed limits; reactive power flow only (the
        passive constraint is not convex in the plan).
    generator, axes, parameters, friction_width
        As :class:`~gimbalsym.pto.control_nlp.ControlProblem`.
    substeps
        RK4 steps of the plant per control step (1-100).
    solver
        A :data:`QP_SOLVERS` plugin.
    chunk
        Control steps per compiled call (1-100000).
    progress
        Called with the fraction done after each chunk (or ``None``).
    loss_damping
        ``c0`` [N m s/rad] (> 0) of the plan's gear-loss bound (module docstring): the
        bound is exact for a damper ``c0``; 0.1 was the best of 0.003-0.1 on
        driven_pendulum's prototype (docs/control.md).
    """
    h = check_number("step_s", step_s, "s", lower=0.0, lower_inclusive=False)
    dur = check_number("duration_s", duration_s, "s", lower=h)
    H = check_number("horizon_s", horizon_s, "s", lower=h, upper=dur)
    check_integer("substeps", substeps, lower=1, upper=100)
    check_integer("chunk", chunk, lower=1, upper=100000)
    check_choice("solver", solver, QP_SOLVERS)
    axes, pfix, limits, generator = _setup(model, excitation, limits, generator, axes,
                                           parameters, friction_width)
    if limits.power_flow == "passive":
        raise InputError("power_flow 'passive' is out of range for the MPC; valid: "
                         "'reactive' (P_m >= 0 is not a convex constraint of its plan)")
    n_h, steps = int(round(H / h)), int(round(dur / h))
    t_start = time.perf_counter()
    c0 = check_number("loss_damping", loss_damping, "N m s/rad", lower=0.0,
                      lower_inclusive=False)
    plan = _Plan(model, excitation, n=n_h, h=h, limits=limits, generator=generator,
                 axes=axes, pfix=pfix, loss_damping=c0)
    step = _step_function(model, excitation, plan, axes, generator, pfix, solver=solver,
                          substeps=substeps)
    x = np.zeros(model.n_x) if x0 is None else np.asarray(x0, dtype=float).ravel().copy()
    if x.shape != (model.n_x,) or not np.all(np.isfinite(x)):
        raise InputError(f"x0 must be {model.n_x} finite values (the states "
                         f"{model.states}), got {np.asarray(x0).shape}")
    acc = np.concatenate([x, np.zeros(plan.nz)])
    xs, outs = [x.copy()], []
    runs: dict[int, ca.Function] = {}
    k = 0
    while k < steps:
        c = min(chunk, steps - k)
        if c not in runs:
            runs[c] = step.mapaccum("mpc_run", c)
        A, O = runs[c](acc, (k + np.arange(c)) * h)
        A, O = np.asarray(A), np.asarray(O)
        xs += list(A[:model.n_x].T)
        outs.append(O)
        acc = A[:, -1]
        k += c
        if not np.all(np.isfinite(acc)):
            raise RuntimeError(f"the MPC run diverged before t = {k * h:g} s (non-finite "
                               "state): shorten step_s or raise substeps")
        if progress is not None:
            progress(k / steps)
    O = np.concatenate(outs, axis=1)
    E = O[:3].T
    dur = steps * h
    q = E.sum(axis=0) / dur
    na = len(axes)
    return MPCResult(H, h, dur, float(q[0]), float(q[1]), float(q[2]), int(O[-1].sum()), 0,
                     time.perf_counter() - t_start, np.arange(steps) * h,
                     O[3:3 + na].T[:, :, None], np.array(xs), E)
