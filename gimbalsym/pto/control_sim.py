"""Time-domain check of an optimised PTO controller: CVODES shooting of the closed loop.

The controlled model is integrated interval by interval over one period (the
collocation mesh's intervals, CVODES, tolerances 1e-10): a causal controller's torque
is its law of the simulated state, the free (``optimal``) torque its collocation
polynomial (the degree ``d - 1`` Lagrange interpolant through the collocation points)
as a feed-forward.  Newton shooting from the NLP's state at ``t = 0`` finds the periodic
orbit; its monodromy matrix gives the Floquet multipliers.  Quadratures give the
period means of the energy audit: the power the excitation delivers, the friction,
the model's own PTO elements, the controlled PTO's mechanical power and, with the
exact ``max``/``min`` split of the gear losses, the net electrical power.
"""

from __future__ import annotations

from dataclasses import replace
from types import MappingProxyType
from typing import Any

import casadi as ca
import numpy as np

from .control import brake_torque, controller_torque
from .control_result import VERIFY_RTOL, ControlResult

__all__ = ["shooting_function", "verify_control"]

_OPTS = {"abstol": 1e-10, "reltol": 1e-10, "max_num_steps": 20000}


def _lagrange(tau: np.ndarray, s: Any) -> list[Any]:
    """Lagrange basis through the collocation points ``tau[1:]`` at ``s``."""
    pts = tau[1:]
    out = []
    for j, pj in enumerate(pts):
        b = 1
        for r, pr in enumerate(pts):
            if r != j:
                b = b * (s - pr) / (pj - pr)
        out.append(b)
    return out


def shooting_function(problem: Any) -> ca.Function:
    """``(x0, P) -> (x(T), quadratures, d x(T) / d x0)`` over one period,
    ``P = [p_fixed, theta, W, controller parameters, vec(U)]``.

    Quadratures (time integrals over the period): per axis ``P_m``, the shaft power
    ``eta max(P_m, 0) + min(P_m, 0) / eta``, ``max(-P_m, 0)``; then the copper loss,
    the model's ``P_base``, ``P_friction``, ``P_pto`` and the latching brake's power.
    """
    pr, m, gen = problem, problem.model, problem.generator
    na, d, N, nq = len(pr.axes), pr.degree, pr.n_intervals, m.n_q
    x, s = ca.SX.sym("x", m.n_x), ca.SX.sym("s")
    pfix, theta = ca.SX.sym("pfix", m.n_p), ca.SX.sym("theta", pr.n_theta)
    omega, cpar = ca.SX.sym("omega"), ca.SX.sym("c", pr.n_c)
    uk, t0, h = ca.SX.sym("uk", na, d), ca.SX.sym("t0"), ca.SX.sym("h")
    t = t0 + h * s
    u = ca.mtimes(pr._select, pr._expression(t, theta))
    rows = [m.coordinates.index(a) for a in pr.axes]
    npa = pr.n_c // na
    if pr.controller == "optimal":
        basis = _lagrange(pr.tau, s)
        tq = ca.vertcat(*[sum(uk[a_i, j] * basis[j] for j in range(d)) for a_i in range(na)])
    else:
        tq = ca.vertcat(*[controller_torque(pr.controller, cpar[a_i * npa:(a_i + 1) * npa],
                                            x[qi], x[nq + qi], t, omega,
                                            torque_bound=pr.torque_bound)
                          for a_i, qi in enumerate(rows)])
    br = ca.vertcat(*[brake_torque(pr.controller, cpar[a_i * npa:(a_i + 1) * npa], x[nq + qi],
                                   t, omega, brake=float(pr.brake[a_i]))
                      for a_i, qi in enumerate(rows)])
    xd, out = pr.point_function()(x, u, pfix, tq + br)
    pm = ca.vertcat(*[-tq[a_i] * x[nq + qi] for a_i, qi in enumerate(rows)])
    brake = -ca.dot(br, ca.vertcat(*[x[nq + qi] for qi in rows]))  # lost in the brake
    eta = gen.efficiency
    shaft = eta * ca.fmax(pm, 0) + ca.fmin(pm, 0) / eta
    copper = gen.joint_resistance * ca.sumsqr(tq)
    quad = ca.vertcat(pm, shaft, ca.fmax(-pm, 0), copper, out, brake)
    par = ca.vertcat(pfix, theta, omega, cpar, ca.vec(uk), t0, h)
    F = ca.integrator("control_interval", "cvodes",
                      {"x": x, "t": s, "p": par, "ode": h * xd, "quad": h * quad}, 0.0, 1.0,
                      _OPTS)
    X0 = ca.MX.sym("x0", m.n_x)
    P = ca.MX.sym("P", m.n_p + pr.n_theta + 1 + pr.n_c + na * N * d)
    T = 2 * ca.pi / P[m.n_p + pr.n_theta]
    U = ca.reshape(P[m.n_p + pr.n_theta + 1 + pr.n_c:], na, N * d)
    xk, q = X0, 0
    for k in range(N):
        res = F(x0=xk, p=ca.vertcat(P[:m.n_p + pr.n_theta + 1 + pr.n_c],
                                    ca.vec(U[:, k * d:(k + 1) * d]), k * T / N, T / N))
        xk, q = res["xf"], q + res["qf"]
    # one call gives the end state, the quadratures and the monodromy matrix (one
    # integration with its forward sensitivities, not one without and one with)
    return ca.Function("control_shoot", [X0, P], [xk, q, ca.jacobian(xk, X0)])


def verify_control(problem: Any, result: ControlResult, *, max_iter: int = 12
                   ) -> ControlResult:
    """Newton shooting of the controlled periodic orbit, Floquet stability, energy audit.

    Untrusted when shooting does not converge, when the time-domain net power differs
    from the NLP's by more than :data:`~.control_result.VERIFY_RTOL`, or when a causal
    controller's orbit is unstable (not a steady state the device can run in).
    """
    pr, m = problem, problem.model
    shoot = pr.shooting()
    sc = result.scenario
    P = np.concatenate([result.parameter_vector, sc.theta, [sc.omega],
                        list(result.parameters.values()),
                        result.torque.ravel(order="F") if pr.controller == "optimal"
                        else np.zeros(len(pr.axes) * pr.n_col)])
    x = np.array(result.x[0], dtype=float)
    converged = False
    for _ in range(max_iter):
        try:
            xT, q, M = (np.asarray(v) for v in shoot(x, P))
        except RuntimeError:
            break
        r = xT.ravel() - x
        if np.max(np.abs(r)) < 1e-10 * max(1.0, float(np.max(np.abs(x)))):
            converged = True  # q and M are those of the orbit through x
            break
        try:
            x = x - np.linalg.solve(M - np.eye(m.n_x), r)
        except np.linalg.LinAlgError:
            break
    if not converged:
        return replace(result, untrusted_reason="the time-domain (CVODES shooting) periodic "
                       "orbit of the optimised controller was not found")
    q = q.ravel() / sc.period
    na = len(pr.axes)
    mech, shaft, back = q[:na].sum(), q[na:2 * na].sum(), q[2 * na:3 * na].sum()
    copper, base, friction, pto_model, brake = q[3 * na:3 * na + 5]
    net = float(shaft - copper)
    mu = np.linalg.eigvals(M)
    rho = float(np.abs(mu).max())
    stability = "stable" if rho < 1 - 1e-6 else "unstable" if rho > 1 + 1e-6 else "marginal"
    audit = MappingProxyType({
        "base": float(base), "friction": float(friction), "model_pto": float(pto_model),
        "mechanical": float(mech), "net": net, "copper": float(copper),
        "gear": float(mech - shaft), "back": float(back), "brake": float(brake),
        "residual": float(base - friction - pto_model - mech - brake)})
    why = None
    scale = max(abs(result.net_power), 1e-12)
    if abs(net - result.net_power) > VERIFY_RTOL * scale:
        why = (f"the time domain gives {net:.6g} W against the NLP's "
               f"{result.net_power:.6g} W (more than {VERIFY_RTOL:.0%} apart)")
    elif pr.controller != "optimal" and stability == "unstable":
        why = (f"the controlled periodic orbit is UNSTABLE (Floquet |mu| {rho:.4g} > 1): "
               "not a steady state the device can run in")
    return replace(result, verified_power=net, stability=stability, spectral_radius=rho,
                   audit=audit, untrusted_reason=why)
