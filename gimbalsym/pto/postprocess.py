"""From an NLP solution vector to a :class:`~gimbalsym.pto.result.PTOOptimum`."""

from __future__ import annotations

import math
from types import MappingProxyType
from typing import Any

import numpy as np

from .result import ACTIVE_RTOL, FEAS_TOL, ConstraintReport, PTOOptimum
from .scenario import Scenario
from .transcription import POWER_KEYS

__all__ = ["assemble_result"]


def assemble_result(problem: Any, w: np.ndarray, pnlp: np.ndarray,
                    scenarios: tuple[Scenario, ...], *, status: str, success: bool,
                    iterations: int, elapsed: float, warm_data: Any,
                    feasible: bool = True) -> PTOOptimum:
    """Evaluate powers, swings, torques and constraint values at ``w``.

    Parameters
    ----------
    problem
        The problem ``w`` solves.
    w, pnlp
        NLP decision and parameter vectors.
    scenarios
        The operating points.
    status, success, iterations, elapsed
        IPOPT outcome, iteration count and wall time [s].
    warm_data
        ``(w, lam_x, lam_g, jscale)`` for a later warm start, or ``None``.
    feasible
        Whether ``w`` meets the constraints (``False`` after a failed feasibility phase).
    """
    tr, m = problem.transcription, problem.model
    nd, ns = tr.n_design, tr.n_slack
    lo, hi = problem.design_bounds()
    dv = np.clip(w[:nd], lo, hi)  # IPOPT may relax bounds by ~1e-8
    slacks = w[nd:nd + ns]
    pvec = tr.parameter_vector(dv, problem.fixed_for(scenarios))
    post = tr.post(w, pnlp)
    torques = [np.atleast_2d(np.asarray(t)) for t in tr.torques(w, pnlp)] \
        if tr.n_scenarios > 1 else [np.atleast_2d(np.asarray(tr.torques(w, pnlp)))]
    xs, ts, mean_p, amps = [], [], [], []
    peak_q = np.zeros(m.n_q)
    peak_qd = np.zeros(m.n_q)
    peak_tau = dict.fromkeys(problem.axes, 0.0)
    rms_tau = dict.fromkeys(problem.axes, 0.0)
    for s_i, (sc, X) in enumerate(zip(scenarios, tr.states(w))):
        xs.append(X.T.copy())
        ts.append(tr.times(sc))
        vals = np.asarray(post[1 + s_i]).ravel()
        mean_p.append(MappingProxyType({"objective": float(vals[0]), **{
            k: float(vals[1 + i]) for i, k in enumerate(POWER_KEYS)}}))
        q = X[: m.n_q]
        amps.append(MappingProxyType({c: float(0.5 * (q[i].max() - q[i].min()))
                                      for i, c in enumerate(m.coordinates)
                                      if c in problem.joints}))
        peak_q = np.maximum(peak_q, np.abs(q).max(axis=1))
        peak_qd = np.maximum(peak_qd, np.abs(X[m.n_q:]).max(axis=1))
        for a_i, a in enumerate(problem.axes):
            rms_tau[a] = max(rms_tau[a], float(vals[1 + len(POWER_KEYS) + a_i]))
            peak_tau[a] = max(peak_tau[a], float(np.abs(torques[s_i][a_i]).max()))
    design = {v.name: float(x) for v, x in zip(problem.variables, dv)}
    damping, rload = {}, {}
    for v in problem.variables:
        if v.role == "damping":
            damping[v.axis] = design[v.name]
        elif v.role == "load_resistance":
            rload[v.axis] = design[v.name]
            # Effective joint damping of the generator: minus the torque at unit rate.
            x = np.zeros(m.n_x)
            x[m.n_q + m.coordinates.index(v.axis)] = 1.0
            damping[v.axis] = float(-m.evaluate_outputs(x, None, pvec)[f"tau_pto_{v.axis}"])
    reports = []
    for g_i, grp in enumerate(tr.groups):
        i = m.coordinates.index(grp.axis)
        if grp.name == "max_angle":
            value = math.degrees(peak_q[i])
        elif grp.name == "max_motor_speed":
            value = peak_qd[i] * grp.to_unit
        elif grp.name == "max_peak_torque":
            value = peak_tau[grp.axis]
        else:
            value = rms_tau[grp.axis]
        viol = max(value - grp.limit, 0.0)
        if not feasible and status == "Infeasible_Constraints":  # slack = violation
            viol = max(viol, float(slacks[g_i]) * grp.to_unit)
        reports.append(ConstraintReport(
            grp.name, grp.axis, float(grp.limit), float(value), grp.unit,
            bool(value >= grp.limit * (1 - ACTIVE_RTOL)),
            float(viol) if viol > FEAS_TOL * grp.limit else 0.0))
    for a in (*xs, *ts, pvec):
        a.setflags(write=False)
    w_noslack = np.concatenate([w[:nd], np.zeros(ns), w[nd + ns:]])
    return PTOOptimum(
        model_name=m.name, pto=problem.pto, objective=problem.objective,
        scenarios=tuple(scenarios), design=MappingProxyType(design),
        damping=MappingProxyType(damping), load_resistance=MappingProxyType(rload),
        power=float(post[0]), mean_powers=tuple(mean_p), angle_amplitude=tuple(amps),
        constraints=tuple(reports), feasible=bool(feasible),
        success=bool(success and feasible), status=str(status), iterations=int(iterations),
        solve_time=float(elapsed), t=tuple(ts), x=tuple(xs), parameters=pvec,
        residual=tr.violation(w_noslack, pnlp),
        design_bounds=MappingProxyType({v.name: (v.lower, v.upper)
                                        for v in problem.variables}),
        variables=problem.variables, limits_note=problem.limits_note, _warm=warm_data,
    )
