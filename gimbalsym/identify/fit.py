"""Fit chosen parameters (and unknown initial states) of any model to measured records by
multiple shooting with CasADi and IPOPT.

Each record is cut into shooting intervals of ``interval`` samples.  The state at the
start of every interval is a decision variable; inside an interval the model's generated
``ode`` is integrated by fixed-step RK4 (``substeps`` steps per sample, measured inputs
between samples on the cubic through the four nearest) with its forward sensitivities as
one CasADi ``mapaccum``, and the intervals are one ``map`` (:mod:`.shooting`): there is no
Python loop over time, and IPOPT gets exact first derivatives and the Gauss-Newton
Hessian (:mod:`.nlp`).  After IPOPT one Gauss-Newton step on the whole records polishes
the estimate.
Continuity between intervals is an equality constraint; the parameters are bounded by
their :class:`~gimbalsym.specs.ParameterSpec` ranges.

The objective is ``1/2 sum ((y_model - y_measured) / sigma_c)^2`` over every measured
channel ``c``.  ``sigma_c`` is the channel's noise level if given, else estimated: the
fit is solved with ``sigma_c`` read from the record's third differences (robustly) and,
when there is more than one channel, solved again (warm) with ``sigma_c`` the RMS
residual of the first solution.
The start is deterministic: the parameters from ``guess`` or the model defaults, the
shooting nodes from the measured states (velocities of measured coordinates by central
differences, unmeasured states zero).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import casadi as ca
import numpy as np

from ..errors import InputError
from ..validation import check_choice, check_integer, check_positive
from .data import MeasuredRecord, check_record
from .nlp import problem
from .result import FitResult, assemble
from .shooting import build_steps, record_graphs, single_shooting
from .uncertainty import gauss_newton_step

__all__ = ["FitResult", "fit"]


@dataclass(frozen=True)
class _Layout:
    """Where a record's quantities sit in the model's vectors."""

    inputs: np.ndarray  # n_u x N measured inputs (zeros where held at rest)
    measured: tuple[str, ...]
    data: np.ndarray  # n_y x N
    n_samples: int


def _layout(model, rec: MeasuredRecord, absent_inputs: str) -> _Layout:
    missing = [u for u in model.inputs if u not in rec.inputs]
    if missing and absent_inputs != "zero":
        raise InputError(f"record {rec.source}: model {model.name!r} inputs {missing} are not "
                         "measured; give them as input channels or pass "
                         "absent_inputs='zero' (held at rest)")
    U = np.zeros((model.n_u, rec.time.size))
    for name in rec.inputs:
        U[model.inputs.index(name)] = rec.channels[name]
    measured = rec.measured
    return _Layout(U, measured, np.vstack([rec.channels[c] for c in measured]),
                   rec.time.size)


def _node_guess(model, rec: MeasuredRecord, idx: np.ndarray) -> np.ndarray:
    X = np.zeros((model.n_x, idx.size))
    for k, s in enumerate(model.states):
        if s in rec.channels:
            X[k] = rec.channels[s][idx]
        elif k >= model.n_q and model.coordinates[k - model.n_q] in rec.channels:
            q = rec.channels[model.coordinates[k - model.n_q]]
            X[k] = np.gradient(q, rec.dt)[idx]
    return X


def _check_names(model, fit_names: Sequence[str], guess: Mapping[str, float]) -> None:
    if not fit_names:
        raise InputError("give at least one parameter to fit; parameters "
                         f"{list(model.parameters)}")
    bad = [n for n in (*fit_names, *guess) if n not in model.parameters]
    if bad:
        raise InputError(f"model {model.name!r} has no parameter(s) {bad}; parameters "
                         f"{list(model.parameters)}")
    if len(set(fit_names)) != len(fit_names):
        raise InputError(f"fit names {list(fit_names)} repeat a parameter")


def fit(model, records: MeasuredRecord | Sequence[MeasuredRecord], fit_names: Sequence[str],
        *, guess: Mapping[str, float] | None = None,
        initial_states: Sequence[Sequence[float] | None] | None = None,
        noise: Mapping[str, float] | None = None, interval: int = 20, substeps: int = 2,
        absent_inputs: str = "error", hessian: str = "gauss-newton", max_iter: int = 300
        ) -> FitResult:
    """Estimate ``fit_names`` of ``model`` (a :class:`~gimbalsym.numeric.NumericModel`)
    from ``records``.

    Parameters
    ----------
    records
        One or several :class:`~.data.MeasuredRecord` (parameters are shared; each record
        has its own initial state).
    fit_names
        Parameters to estimate; the others keep ``guess`` or the model defaults.
    guess
        Start values (and fixed values of the others) [SI]; default the model defaults.
    initial_states
        Per record a known initial state ``[q, qd]`` or ``None`` (estimated; default).
    noise
        Channel name -> noise standard deviation [channel unit]; default estimated.
    interval
        Samples per shooting interval (>= 1).
    substeps
        RK4 steps per sample (>= 1).
    absent_inputs
        ``"error"`` (default): every model input must be a record input channel;
        ``"zero"``: inputs not measured are held at zero.
    hessian
        ``"gauss-newton"`` (default: ``J^T J`` of the residuals, first derivatives only)
        or ``"exact"`` (the Lagrangian's exact Hessian; slower per iteration).
    max_iter
        IPOPT iteration limit.

    Returns
    -------
    FitResult
        Estimates, covariance, 95 % intervals, identifiability and the trust verdict.
    """

    recs = (records,) if isinstance(records, MeasuredRecord) else tuple(records)
    if not recs:
        raise InputError("give at least one record")
    check_choice("absent_inputs", absent_inputs, ("error", "zero"))
    check_choice("hessian", hessian, ("gauss-newton", "exact"))
    interval = check_integer("interval", interval, lower=1)
    substeps = check_integer("substeps", substeps, lower=1)
    max_iter = check_integer("max_iter", max_iter, lower=1)
    guess = dict(guess or {})
    _check_names(model, list(fit_names), guess)
    p0 = model.parameter_vector(guess)
    for rec in recs:
        check_record(model, rec, p0)
    x0s = list(initial_states) if initial_states is not None else [None] * len(recs)
    if len(x0s) != len(recs):
        raise InputError(f"initial_states has {len(x0s)} entries for {len(recs)} records")
    idx = [list(model.parameters).index(n) for n in fit_names]
    specs = [model.parameter_specs[n] for n in fit_names]
    scale = np.array([abs(p0[i]) if p0[i] != 0 else
                      (abs(s.upper) if s.upper not in (None, math.inf) and s.upper > 0 else 1.0)
                      for i, s in zip(idx, specs)])
    layouts = [_layout(model, r, absent_inputs) for r in recs]
    steps_cache: dict = {}

    def steps_of(rec, lay):
        key = (rec.dt, lay.measured)
        if key not in steps_cache:
            steps_cache[key] = build_steps(model, dt=rec.dt, substeps=substeps,
                                           measured=lay.measured, p0=p0, idx=idx,
                                           scale=scale)
        return steps_cache[key]

    theta = ca.MX.sym("theta", len(idx))
    nodes_guess, node_syms, weights_sym, graphs = [], [], [], []
    for r, (rec, lay) in enumerate(zip(recs, layouts)):
        node_idx = np.arange((lay.n_samples - 1) // interval + 1) * interval
        X = ca.MX.sym(f"X{r}", model.n_x, node_idx.size)
        node_syms.append(X)
        nodes_guess.append(_node_guess(model, rec, node_idx))
        wsym = ca.MX.sym(f"w{r}", len(lay.measured))
        weights_sym.append(wsym)
        graphs.append(record_graphs(steps_of(rec, lay), X, theta, lay.inputs, lay.data, wsym,
                                    interval))
    prob = problem(theta, node_syms, weights_sym, graphs, hessian=hessian, max_iter=max_iter)
    solver, res_fn = prob.solver, prob.residuals
    lbw, ubw = _bounds(specs, scale, model, nodes_guess, x0s)
    w0 = np.concatenate([p0[idx] / scale] + [g.ravel(order="F") for g in nodes_guess])
    sigma = [_initial_sigma(lay, noise) for lay in layouts]
    sol, stats = _solve(solver, w0, lbw, ubw, sigma)
    if noise is None:
        new = _residual_sigmas(res_fn, sol, layouts, sigma)
        # the channels' relative weights moved by more than 20 %: solve again, warm;
        # else the Gauss-Newton polish below takes the optimum the small way (one
        # channel: the weight does not move the optimum at all, only s^2 -> 1)
        rel = np.concatenate([n / s for n, s in zip(new, sigma)])
        sigma = new
        if rel.max() > 1.2 * rel.min():
            sol, stats = _solve(solver, sol, lbw, ubw, sigma)
    k = len(idx)
    theta_opt = sol[:k]
    x0_opt = [sol[k + sum(g.size for g in nodes_guess[:r]):][:model.n_x]
              for r in range(len(recs))]
    J, e = _single_shooting(model, recs, layouts, steps_of, theta_opt, x0_opt, x0s, sigma)
    # IPOPT's "acceptable" stop leaves up to ~0.01 standard errors (and reweighted
    # channels a little more); Gauss-Newton steps on the whole records take the estimate
    # to where round-off in IPOPT's path no longer shows (each kept only if it lowers
    # the residual; at most three)
    for _ in range(3):
        step = gauss_newton_step(J, e)
        theta_new = np.clip(theta_opt + step[:k], lbw[:k], ubw[:k])
        x0_new, col = [], k
        for x0, known in zip(x0_opt, x0s):
            x0_new.append(x0 if known is not None else x0 + step[col:col + model.n_x])
            col += model.n_x if known is None else 0
        J2, e2 = _single_shooting(model, recs, layouts, steps_of, theta_new, x0_new, x0s,
                                  sigma)
        gain = float(e @ e) - float(e2 @ e2)
        if not (np.all(np.isfinite(e2)) and gain >= 0.0):
            break
        theta_opt, x0_opt, J, e = theta_new, x0_new, J2, e2
        if gain < 1e-10 * float(e @ e):  # a step of ~1e-3 standard errors
            break
    return assemble(model=model, records=recs, measured=[lay.measured for lay in layouts],
                    fit_names=tuple(fit_names), scale=scale, p0=p0, idx=idx,
                    theta=theta_opt, x0=x0_opt, x0_known=x0s, J=J, residuals=e,
                    sigma=sigma, stats=stats)


def _single_shooting(model, recs, layouts, steps_of, theta_opt, x0_opt, x0s, sigma):
    """Weighted residuals of the whole records simulated from their initial states, and
    their exact Jacobian in ``theta`` and the estimated initial states (the reduced
    Jacobian of the multiple-shooting problem at a feasible point)."""
    es, rows = [], []
    n_free = sum(x is None for x in x0s)
    col = len(theta_opt)
    for rec, lay, x0, known, s in zip(recs, layouts, x0_opt, x0s, sigma):
        start = np.asarray(known if known is not None else x0, dtype=float)
        e, Jr = single_shooting(steps_of(rec, lay), start, theta_opt, lay.inputs, lay.data,
                                1.0 / np.asarray(s))
        block = np.zeros((e.size, len(theta_opt) + model.n_x * n_free))
        block[:, :len(theta_opt)] = Jr[:, model.n_x:]
        if known is None:
            block[:, col:col + model.n_x] = Jr[:, :model.n_x]
            col += model.n_x
        es.append(e)
        rows.append(block)
    return np.vstack(rows), np.concatenate(es)


def _residual_sigmas(res_fn, sol, layouts, sigma):
    """Per-channel RMS residuals of the solution ``sol`` [channel units]."""
    e = np.asarray(res_fn(sol, np.concatenate([1.0 / s for s in sigma]))).ravel()
    out, off = [], 0
    for lay, s in zip(layouts, sigma):
        n = len(lay.measured) * lay.n_samples
        block = e[off:off + n].reshape(len(lay.measured), lay.n_samples, order="F")
        off += n
        rms = np.sqrt(np.mean((block * s[:, None]) ** 2, axis=1))
        out.append(np.where(rms > 0, rms, s))
    return out


def _bounds(specs, scale, model, nodes_guess, x0s):
    lb = [(-math.inf if s.lower is None else s.lower) / c for s, c in zip(specs, scale)]
    ub = [(math.inf if s.upper is None else s.upper) / c for s, c in zip(specs, scale)]
    for g, x0 in zip(nodes_guess, x0s):
        lo, hi = np.full(g.shape, -math.inf), np.full(g.shape, math.inf)
        if x0 is not None:
            x0 = np.asarray(x0, dtype=float).ravel()
            if x0.size != model.n_x or not np.all(np.isfinite(x0)):
                raise InputError(f"an initial state needs {model.n_x} finite values "
                                 f"{list(model.states)}, got {x0.size}")
            lo[:, 0] = hi[:, 0] = x0
            g[:, 0] = x0
        lb += list(lo.ravel(order="F"))
        ub += list(hi.ravel(order="F"))
    return np.array(lb), np.array(ub)


def _initial_sigma(lay: _Layout, noise: Mapping[str, float] | None) -> np.ndarray:

    if noise is not None:
        missing = [c for c in lay.measured if c not in noise]
        if missing:
            raise InputError(f"noise gives no level for channel(s) {missing}")
        return np.array([check_positive(f"noise[{c}]", noise[c]) for c in lay.measured])
    # The noise read from the record itself: third differences remove a smooth signal
    # (its O(dt^3) part is far below the noise at the sampling rates of a tank or a
    # trial) and leave white noise of variance 20 sigma^2; the median absolute deviation
    # ignores the few samples a fast transient spoils.  Weighting the first solve by
    # it, not by the signal's size, keeps the objective near N / 2: IPOPT's barrier and
    # filter misbehave on an objective of order 1e-2 (they cycled, 300 iterations).
    d3 = np.diff(lay.data, n=3, axis=1)
    mad = 1.4826 * np.median(np.abs(d3 - np.median(d3, axis=1, keepdims=True)), axis=1)
    rms = np.sqrt(np.mean(lay.data**2, axis=1))
    sigma = np.maximum(mad / math.sqrt(20.0), 1e-6 * rms)
    return np.where(sigma > 0, sigma, 1.0)


def _solve(solver, w0, lbw, ubw, sigma):
    sol = solver(x0=w0, lbx=lbw, ubx=ubw, lbg=0.0, ubg=0.0,
                 p=np.concatenate([1.0 / s for s in sigma]))
    return np.asarray(sol["x"]).ravel(), dict(solver.stats())
