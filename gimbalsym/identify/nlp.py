"""The multiple-shooting least-squares problem handed to IPOPT.

Gauss-Newton (default): IPOPT asks, at each new iterate, for the objective's gradient,
the constraints' Jacobian and the Lagrangian's Hessian in three separate calls, all from
the forward sensitivities (``J`` of the residuals ``e``, ``G`` of the continuity gaps):
``grad f = J^T e``, ``jac g = G``, ``H = J^T J`` (the constraints' curvature left out;
exact first derivatives).  The gradient and the Hessian share one evaluation
(:class:`_Derivatives` holds it for the iterate it was made at), so the sensitivities
are integrated twice per iterate, not three times.  The objective and the constraints
at IPOPT's trial points come from the plain integration (no sensitivities).

Exact Hessian: CasADi's algorithmic differentiation of the plain graphs (second
derivatives through the RK4 maps; several times slower per iteration, the same optimum).
"""

from __future__ import annotations

from collections.abc import Sequence

import casadi as ca
import numpy as np

from .shooting import RecordGraphs

__all__ = ["Problem", "problem"]


class _Derivatives:
    """``(x, p) -> (f, J^T e, triu J^T J)`` evaluated once per point."""

    def __init__(self, fn: ca.Function) -> None:
        self._fn = fn
        self._key: bytes | None = None
        self._out: list[ca.DM] = []

    def at(self, x: ca.DM, p: ca.DM) -> list[ca.DM]:
        key = np.asarray(x).tobytes() + np.asarray(p).tobytes()
        if key != self._key:
            self._out = self._fn(x, p)
            self._key = key
        return self._out


class _Part(ca.Callback):
    """One of IPOPT's derivative functions, read from the shared :class:`_Derivatives`."""

    def __init__(self, name: str, shared: _Derivatives, fn: ca.Function,
                 outs: Sequence[int], names_in: Sequence[str], names_out: Sequence[str],
                 extra_in: Sequence[ca.Sparsity] = (), scale_by: int | None = None) -> None:
        ca.Callback.__init__(self)
        self._shared, self._outs, self._scale_by = shared, tuple(outs), scale_by
        self._sp_in = [fn.sparsity_in(0), fn.sparsity_in(1), *extra_in]
        self._sp_out = [fn.sparsity_out(k) for k in outs]
        self._names_in, self._names_out = list(names_in), list(names_out)
        self.construct(name, {})

    def get_n_in(self) -> int:
        return len(self._sp_in)

    def get_n_out(self) -> int:
        return len(self._sp_out)

    def get_sparsity_in(self, i: int) -> ca.Sparsity:
        return self._sp_in[i]

    def get_sparsity_out(self, i: int) -> ca.Sparsity:
        return self._sp_out[i]

    def get_name_in(self, i: int) -> str:
        return self._names_in[i]

    def get_name_out(self, i: int) -> str:
        return self._names_out[i]

    def eval(self, arg):
        out = self._shared.at(arg[0], arg[1])
        res = [out[k] for k in self._outs]
        if self._scale_by is not None:  # the Hessian times IPOPT's objective factor
            res = [r * float(arg[self._scale_by]) for r in res]
        return res


class Problem:
    """IPOPT's solver for the fit and the plain weighted residuals ``(w, p) -> e``.

    Keeps the derivative callbacks alive as long as the solver."""

    def __init__(self, solver: ca.Function, residuals: ca.Function,
                 parts: Sequence[ca.Callback]) -> None:
        self.solver, self.residuals, self._parts = solver, residuals, tuple(parts)


def problem(theta: ca.MX, node_syms: Sequence[ca.MX], weights_sym: Sequence[ca.MX],
            graphs: Sequence[RecordGraphs], *, hessian: str, max_iter: int) -> Problem:
    """The NLP over ``w = [theta; vec(nodes) per record]`` with parameters the channel
    weights (``1 / sigma``)."""
    w = ca.vertcat(theta, *[ca.vec(X) for X in node_syms])
    p = ca.vertcat(*weights_sym)
    e_plain = ca.vertcat(*[g.e_plain for g in graphs])
    nlp = {"x": w, "p": p, "f": 0.5 * ca.sumsqr(e_plain),
           "g": ca.vertcat(*[g.gaps_plain for g in graphs])}
    # Near the optimum the smooth friction signs' steep stretches, stepped over by RK4,
    # leave the gradient a ~1e-5 dither: IPOPT's tol 1e-8 is then never met and it
    # cycles.  "Acceptable" stops once the records are continuous (1e-8), the objective
    # has settled (relative change below 1e-6) and the scaled optimality error is below
    # 1e-3, for two iterations; the fit then polishes with one Gauss-Newton step and
    # its own convergence test is the step left, against the standard errors (result.py)
    opts = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes",
            "ipopt.max_iter": max_iter, "ipopt.tol": 1e-8, "ipopt.acceptable_tol": 1e-3,
            "ipopt.acceptable_iter": 2, "ipopt.acceptable_constr_viol_tol": 1e-8,
            "ipopt.acceptable_obj_change_tol": 1e-6, "ipopt.acceptable_compl_inf_tol": 1e-4}
    parts: list[ca.Callback] = []
    if hessian == "gauss-newton":
        e = ca.vertcat(*[g.e for g in graphs])
        J = ca.horzcat(ca.vertcat(*[g.J_theta for g in graphs]),
                       ca.diagcat(*[g.J_nodes for g in graphs]))
        G = ca.horzcat(ca.vertcat(*[g.G_theta for g in graphs]),
                       ca.diagcat(*[g.G_nodes for g in graphs]))
        gaps = ca.vertcat(*[g.gaps for g in graphs])
        fn = ca.Function("derivatives", [w, p],
                         [0.5 * ca.sumsqr(e), J.T @ e, ca.triu(J.T @ J)])
        shared = _Derivatives(fn)
        lam_f, lam_g = ca.Sparsity.dense(1, 1), ca.Sparsity.dense(gaps.shape[0], 1)
        parts = [
            _Part("grad_f", shared, fn, (0, 1), ["x", "p"], ["f", "grad:f:x"]),
            _Part("hess_lag", shared, fn, (2,), ["x", "p", "lam:f", "lam:g"],
                  ["triu:hess:gamma:x:x"], extra_in=(lam_f, lam_g), scale_by=2),
        ]
        # the constraint Jacobian as a plain CasADi function: handed to IPOPT as a
        # Callback (cached values, identical to 1e-15) it changed IPOPT's iterates and
        # broke convergence (CasADi 3.8.2; test_measured_pivot_motion_drives_the_fit)
        opts.update(grad_f=parts[0], hess_lag=parts[1],
                    jac_g=ca.Function("jac_g", [w, p], [gaps, G], ["x", "p"],
                                      ["g", "jac:g:x"]))
    solver = ca.nlpsol("identify", "ipopt", nlp, opts)
    return Problem(solver, ca.Function("res", [w, p], [e_plain]), parts)
