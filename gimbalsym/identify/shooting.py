"""Multiple-shooting residuals of one record and their exact derivatives, as CasADi graphs.

The state ``x`` is carried through a record by fixed-step RK4 (``substeps`` steps per
sample, the measured inputs between samples on the Catmull-Rom cubic through the four
nearest samples) together with its forward sensitivity
``S = dx / d(x_node, theta)`` (``n_x x (n_x + k)``): one sample's step maps
``(x, S) -> (x+, A S + [0 | B])`` with ``A = dx+/dx`` and ``B = dx+/dtheta`` differentiated
symbolically (SX) once.  The weighted residual of each sample and its Jacobian
``w * (C S + [0 | D])`` (``C``, ``D`` the observation's derivatives) come out of the same
step, so one ``mapaccum`` over an interval and one ``map`` over the intervals give the
residuals, the continuity gaps and all their first derivatives exactly, with no Python
loop over time and no AD through the long ``mapaccum`` graphs (which cost 30x more).

``theta`` are the fitted parameters over their scale; the others are constants.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import casadi as ca
import numpy as np

__all__ = ["RecordGraphs", "Steps", "build_steps", "input_stencil", "record_graphs",
           "single_shooting"]


@dataclass(frozen=True)
class Steps:
    """One sample's step of a model, plain and with sensitivities, and the observation."""

    step: ca.Function  # (x, theta, uu) -> x+
    sens: ca.Function  # (x, S, theta, uu, d1, w) -> (x+, S+, e+, Je+^T)
    obs: ca.Function  # (x, S, theta, u, d, w) -> (e, Je^T)
    n_x: int
    n_s: int


def input_stencil(U: np.ndarray) -> np.ndarray:
    """The inputs each step interpolates, ``(4 n_u) x (N - 1)``: samples ``k - 1, k,
    k + 1, k + 2`` stacked for the step from sample ``k`` (the ends extended linearly)."""
    U = np.asarray(U, dtype=float)
    if U.shape[1] < 2:
        return np.zeros((4 * U.shape[0], 0))
    Up = np.hstack([2 * U[:, :1] - U[:, 1:2], U, 2 * U[:, -1:] - U[:, -2:-1]])
    n = U.shape[1] - 1
    return np.vstack([Up[:, j:j + n] for j in range(4)])


def _catmull_rom(uu: ca.SX, nu: int, tau: float) -> ca.SX:
    """The inputs at the fraction ``tau`` of a sample step: the cubic (Catmull-Rom)
    through samples ``k - 1 .. k + 2``, error O(dt^3) where a straight line between
    ``k`` and ``k + 1`` errs by O(dt^2) - for a 0.9 Hz pivot acceleration at 100 Hz the
    chord falls 3e-4 short of the arc, enough to bias a 60 s fit by 4 standard errors."""
    a, b, c, d = (uu[j * nu:(j + 1) * nu] for j in range(4))
    t2, t3 = tau * tau, tau**3
    return 0.5 * (2 * b + (c - a) * tau + (2 * a - 5 * b + 4 * c - d) * t2
                  + (3 * b - a - 3 * c + d) * t3)


def _pfull(p0: np.ndarray, idx: Sequence[int], scale: np.ndarray, theta: ca.SX) -> ca.SX:
    p = ca.SX(ca.DM(np.asarray(p0, dtype=float)))
    for j, i in enumerate(idx):
        p[i] = theta[j] * float(scale[j])
    return p


def build_steps(model, *, dt: float, substeps: int, measured: Sequence[str], p0: np.ndarray,
                idx: Sequence[int], scale: np.ndarray) -> Steps:
    """The RK4 step over one sample ``dt`` [s] and the observation of ``measured``."""
    fn = model.traceable()
    nx, nu, k = model.n_x, model.n_u, len(idx)
    ns = nx + k
    x, theta = ca.SX.sym("x", nx), ca.SX.sym("theta", k)
    uu = ca.SX.sym("uu", 4 * nu)  # the inputs at samples k-1, k, k+1, k+2
    u1 = uu[2 * nu:3 * nu]
    p = _pfull(p0, idx, scale, theta)
    h = dt / substeps
    xk = x
    for i in range(substeps):  # unrolled substeps of one sample (symbolic, not time)
        ua = _catmull_rom(uu, nu, i / substeps)
        um = _catmull_rom(uu, nu, (i + 0.5) / substeps)
        ub = _catmull_rom(uu, nu, (i + 1) / substeps)
        k1 = fn.ode(xk, ua, p)
        k2 = fn.ode(xk + h / 2 * k1, um, p)
        k3 = fn.ode(xk + h / 2 * k2, um, p)
        k4 = fn.ode(xk + h * k3, ub, p)
        xk = xk + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    step = ca.Function("step", [x, theta, uu], [xk])

    u, d = ca.SX.sym("u", nu), ca.SX.sym("d", len(measured))
    w = ca.SX.sym("w", len(measured))
    y_all = fn.output(x, u, p)
    y = ca.vertcat(*[x[model.states.index(c)] if c in model.states
                     else y_all[model.outputs.index(c)] for c in measured])
    S = ca.SX.sym("S", nx, ns)
    e = w * (y - d)
    Je = ca.diag(w) @ (ca.jacobian(y, x) @ S + ca.horzcat(ca.SX(len(measured), nx),
                                                        ca.jacobian(y, theta)))
    obs = ca.Function("obs", [x, S, theta, u, d, w], [e, Je.T])

    AB = ca.jacobian(xk, ca.vertcat(x, theta))
    S1 = AB[:, :nx] @ S + ca.horzcat(ca.SX(nx, nx), AB[:, nx:])
    d1 = ca.SX.sym("d1", len(measured))
    e1, JeT1 = obs(xk, S1, theta, u1, d1, w)
    sens = ca.Function("sens", [x, S, theta, uu, d1, w], [xk, S1, e1, JeT1])
    return Steps(step, sens, obs, nx, ns)


@dataclass(frozen=True)
class RecordGraphs:
    """A record's multiple-shooting expressions in the decision variables.

    ``e``: weighted residuals (sample-major, channel-minor); ``J_theta``, ``J_nodes``:
    their Jacobian in ``theta`` and in ``vec(nodes)``; ``gaps``: continuity defects
    (interval ends minus the next node); ``G_theta``, ``G_nodes``: their Jacobian.
    ``e_plain`` and ``gaps_plain`` are the same values without sensitivities (cheap, for
    IPOPT's trial points)."""

    e_plain: ca.MX
    gaps_plain: ca.MX
    e: ca.MX
    J_theta: ca.MX
    J_nodes: ca.MX
    gaps: ca.MX
    G_theta: ca.MX
    G_nodes: ca.MX


def _interval(steps: Steps, n: int, n_y: int) -> tuple[ca.Function, ca.Function]:
    """Plain ``(x0, theta, UU) -> X`` and sensitivity ``(x0, theta, UU, D, w) ->
    (x_end, S_end, E, JeT)`` over ``n`` samples from a node (``S0 = [I | 0]``)."""
    nx, ns = steps.n_x, steps.n_s
    k = ns - nx
    nuu = steps.step.size1_in(2)
    x0, theta = ca.MX.sym("x0", nx), ca.MX.sym("theta", k)
    UU = ca.MX.sym("UU", nuu, n)
    D, w = ca.MX.sym("D", n_y, n), ca.MX.sym("w", n_y)
    X = steps.step.mapaccum("acc", n)(x0, ca.repmat(theta, 1, n), UU)
    plain = ca.Function(f"int{n}", [x0, theta, UU], [X])
    S0 = ca.DM.eye(nx) if k == 0 else ca.horzcat(ca.DM.eye(nx), ca.DM(nx, k))
    Xs, Ss, E, JeT = steps.sens.mapaccum("sacc", n, 2)(
        x0, S0, ca.repmat(theta, 1, n), UU, D, ca.repmat(w, 1, n))
    sens = ca.Function(f"sint{n}", [x0, theta, UU, D, w],
                       [Xs[:, -1], Ss[:, -ns:], E, JeT])
    return plain, sens


def record_graphs(steps: Steps, nodes: ca.MX, theta: ca.MX, U: np.ndarray, data: np.ndarray,
                  w: ca.MX, interval: int) -> RecordGraphs:
    """Expressions of one record (``U``: ``n_u x N`` inputs, ``data``: ``n_y x N``) with
    shooting nodes ``nodes`` (``n_x x (M + 1)``, one every ``interval`` samples)."""
    nx, ns = steps.n_x, steps.n_s
    n_y, N = data.shape
    M = (N - 1) // interval
    R = (N - 1) - M * interval
    UU = ca.DM(input_stencil(U))
    D1 = ca.DM(data[:, 1:])
    e0, JeT0 = steps.obs(nodes[:, 0], ca.horzcat(ca.DM.eye(nx), ca.DM(nx, ns - nx)), theta,
                         ca.DM(U[:, 0]), ca.DM(data[:, 0]), w)
    plain_parts, e_parts, Jt_parts, Jx_blocks = [], [e0], [JeT0[nx:, :].T], [JeT0[:nx, :].T]
    y0 = steps.obs(nodes[:, 0], ca.DM(nx, ns), theta, ca.DM(U[:, 0]), ca.DM(data[:, 0]), w)[0]
    plain_parts.append(y0)
    gaps_plain, gaps, Gt, Gx = [], [], [], []
    wmat = lambda n: ca.repmat(w, 1, n)  # noqa: E731 - weights of n samples
    if M:
        K = interval
        plain, sens = _interval(steps, K, n_y)
        cols = slice(0, M * K)
        Xp = plain.map(M)(nodes[:, :M], theta, UU[:, cols])
        obs_plain = _weighted_obs(steps, M * K)
        plain_parts.append(ca.vec(obs_plain(Xp, theta, U[:, 1:M * K + 1], D1[:, cols],
                                            wmat(M * K))))
        gaps_plain.append(ca.vec(Xp[:, K - 1::K] - nodes[:, 1:M + 1]))
        xe, Se, E, JeT = sens.map(M)(nodes[:, :M], theta, UU[:, cols], D1[:, cols], w)
        e_parts.append(ca.vec(E))
        Jt_parts.append(JeT[nx:, :].T)
        Jx_blocks += [b.T for b in ca.horzsplit(JeT[:nx, :], n_y * K)]
        gaps.append(ca.vec(xe - nodes[:, 1:M + 1]))
        blocks = ca.horzsplit(Se, ns)
        Gt.append(ca.vertcat(*[b[:, nx:] for b in blocks]))
        eye = ca.DM.eye(nx * M)
        Gx.append(ca.horzcat(ca.diagcat(*[b[:, :nx] for b in blocks]), ca.DM(nx * M, nx))
                  - ca.horzcat(ca.DM(nx * M, nx), eye))
    if R:
        plain, sens = _interval(steps, R, n_y)
        cols = slice(M * interval, N - 1)
        Xp = plain(nodes[:, M], theta, UU[:, cols])
        plain_parts.append(ca.vec(_weighted_obs(steps, R)(
            Xp, theta, U[:, M * interval + 1:], D1[:, cols], wmat(R))))
        _, _, E, JeT = sens(nodes[:, M], theta, UU[:, cols], D1[:, cols], w)
        e_parts.append(ca.vec(E))
        Jt_parts.append(JeT[nx:, :].T)
        Jx_blocks.append(JeT[:nx, :].T)
    elif M:
        Jx_blocks.append(ca.DM(0, nx))  # the last node carries no residual of its own
    # node 0 owns sample 0 and its interval's samples; interval i's belong to node i
    J_nodes = ca.diagcat(ca.vertcat(Jx_blocks[0], Jx_blocks[1]), *Jx_blocks[2:])
    empty = ca.MX(0, 1)
    return RecordGraphs(
        e_plain=ca.vertcat(*plain_parts), gaps_plain=ca.vertcat(*gaps_plain) if gaps_plain
        else empty, e=ca.vertcat(*e_parts), J_theta=ca.vertcat(*Jt_parts), J_nodes=J_nodes,
        gaps=ca.vertcat(*gaps) if gaps else empty,
        G_theta=ca.vertcat(*Gt) if Gt else ca.MX(0, ns - nx),
        G_nodes=ca.vertcat(*Gx) if Gx else ca.MX(0, nodes.numel()))


def _weighted_obs(steps: Steps, n: int) -> ca.Function:
    """``(X, theta, U, D, W) -> E`` over ``n`` samples (no sensitivities)."""
    nx, ns = steps.n_x, steps.n_s
    x, theta = ca.MX.sym("x", nx), ca.MX.sym("theta", ns - nx)
    u, d = ca.MX.sym("u", steps.obs.size1_in(3)), ca.MX.sym("d", steps.obs.size1_in(4))
    w = ca.MX.sym("w", steps.obs.size1_in(5))
    e = steps.obs(x, ca.DM(nx, ns), theta, u, d, w)[0]
    return ca.Function("wobs", [x, theta, u, d, w], [e]).map(n)


def single_shooting(steps: Steps, x0: np.ndarray, theta: np.ndarray, U: np.ndarray,
                    data: np.ndarray, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Weighted residuals of the whole record simulated from ``x0`` and their exact
    Jacobian in ``(x0, theta)`` (rows sample-major, channel-minor)."""
    nx, ns = steps.n_x, steps.n_s
    N = data.shape[1]
    S0 = np.hstack([np.eye(nx), np.zeros((nx, ns - nx))])
    e0, JeT0 = steps.obs(x0, S0, theta, U[:, 0], data[:, 0], w)
    parts_e, parts_J = [np.asarray(e0).ravel()], [np.asarray(JeT0).T]
    if N > 1:
        acc = steps.sens.mapaccum("ss", N - 1, 2)
        _, _, E, JeT = acc(x0, S0, np.repeat(theta[:, None], N - 1, axis=1),
                           input_stencil(U), data[:, 1:], np.repeat(w[:, None], N - 1, axis=1))
        parts_e.append(np.asarray(E).ravel(order="F"))
        parts_J.append(np.asarray(JeT).T)
    return np.concatenate(parts_e), np.vstack(parts_J)
