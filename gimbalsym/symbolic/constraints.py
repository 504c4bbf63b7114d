r"""Holonomic constraints ``g(q) = 0`` by Lagrange multipliers, index-reduced and stabilised.

With constraints ``g(q, p) = 0`` (``m`` of them, Jacobian ``G = dg/dq``, m x n) the
equations of motion are ``M qdd = f + G^T lambda`` together with ``g = 0``.  Index
reduction replaces ``g = 0`` by its second time derivative, and Baumgarte's
stabilisation adds a damped restoring term so that drift from ``g = 0`` decays instead
of growing:

.. math:: \ddot g + 2\alpha\,\dot g + \beta^2 g = 0
   \;\Longleftrightarrow\;
   G\ddot q = \gamma := -\dot G\dot q - 2\alpha\,G\dot q - \beta^2 g .

``alpha`` [1/s] damps the velocity-level drift ``gd = G qd``, ``beta`` [1/s] is the
natural rate at which position drift ``g`` returns (``alpha = beta``: critically damped,
drift ~ ``(1 + beta t) exp(-beta t)``).  Choose them faster than the model's own motion
(a few times its highest natural frequency in rad/s) but not so fast that the ODE becomes
stiff for the integrator; ``alpha = beta = 0`` is pure index reduction (drift grows).

The state stays ``[q, qd]`` and the result keeps the form ``M_c qdd = f_c`` that code
generation prints: the multipliers are eliminated with the orthogonal projector
``P = I - G^T (G G^T)^-1 G`` onto the constraints' null space,

.. math:: \bigl(P M + c\,G^T G\bigr)\ddot q = P f + c\,G^T\gamma,
   \qquad c = \operatorname{tr} M / \operatorname{tr}(G G^T) > 0 .

The two parts are orthogonal (range ``P`` = null ``G``, range ``G^T`` = its complement),
so this square system is exactly ``P(M qdd - f) = 0`` (i.e. ``M qdd - f = G^T lambda``)
and ``G qdd = gamma``; it is non-singular when ``M`` is positive definite and ``G`` has
full rank, for any ``c > 0``; ``c`` only balances the two parts' units.  The multipliers
are recovered as ``lambda = (G G^T)^-1 G (M qdd - f)`` (the generalised constraint force
is ``G^T lambda``).  Only ``G G^T`` (m x m) is inverted, never ``M``.

Where the constraints can be solved symbolically, :func:`eliminate` substitutes the
solution ``{q_dep: h(q_ind)}`` instead (``derive(..., constraints={y: ...})``): the
minimal-coordinate equations, with nothing to stabilise.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import KW_ONLY, dataclass
from typing import Any

import sympy as sp

from ..errors import InputError
from ..validation import check_number
from .simplify import simplify_expression
from .tmt import RigidBodyLagrangian

__all__ = ["DEFAULT_RATE", "HolonomicConstraints", "ReducedSystem", "as_constraints",
           "eliminate", "reduce_constraints"]

DEFAULT_RATE = 10
"""Default Baumgarte rates ``alpha = beta`` [1/s] (critically damped, 0.1 s time constant)."""


def _rate(name: str, value: float | sp.Expr) -> sp.Expr:
    v = sp.sympify(value)
    if v.free_symbols:
        return v  # a parameter of the model, checked where parameter values are given
    check_number(name, float(v) if v.is_real else value, "1/s", lower=0.0)
    return v


@dataclass(frozen=True)
class HolonomicConstraints:
    """Constraints ``g_k(q, p) = 0`` with their Baumgarte stabilisation gains.

    Parameters
    ----------
    expressions
        The constraint functions ``g_k`` of the coordinates (functions of time) and
        parameters, or ``sympy.Eq`` relations ``lhs = rhs``.  Units are the user's
        (e.g. [m] or [m^2]); the residual outputs carry them.
    alpha
        Velocity-level gain ``alpha`` [1/s] (>= 0, or a parameter symbol).
    beta
        Position-level rate ``beta`` [1/s] (>= 0, or a parameter symbol).
    """

    expressions: tuple[sp.Expr, ...]
    _: KW_ONLY
    alpha: float | sp.Expr = DEFAULT_RATE
    beta: float | sp.Expr = DEFAULT_RATE

    def __post_init__(self) -> None:
        exprs = (self.expressions,) if isinstance(self.expressions, (sp.Basic, str)) \
            else tuple(self.expressions)
        out = []
        for e in exprs:
            e = sp.sympify(e)
            if isinstance(e, sp.Equality):
                e = e.lhs - e.rhs
            if not isinstance(e, sp.Expr):
                raise InputError(f"constraint {e!r} must be an expression g(q) (= 0) or "
                                 f"an equation lhs = rhs")
            out.append(e)
        if not out:
            raise InputError("constraints: give at least one g(q) = 0 (or leave them out)")
        object.__setattr__(self, "expressions", tuple(out))
        object.__setattr__(self, "alpha", _rate("alpha", self.alpha))
        object.__setattr__(self, "beta", _rate("beta", self.beta))


def as_constraints(value: HolonomicConstraints | Sequence[sp.Expr] | sp.Expr | None
                   ) -> HolonomicConstraints | None:
    """``value`` as :class:`HolonomicConstraints`; ``None`` for none (``()``, ``[]``)."""
    if value is None or isinstance(value, HolonomicConstraints):
        return value
    if isinstance(value, (sp.Basic, str)):
        return HolonomicConstraints((value,))
    value = tuple(value)
    return HolonomicConstraints(value) if value else None


def eliminate(
    solved: Mapping[sp.Expr, sp.Expr],
    lagrangian: Any,
    coordinates: Sequence[sp.Expr],
    loads: Sequence[Any],
    time: sp.Symbol,
) -> tuple[sp.Expr, tuple[sp.Expr, ...], tuple[Any, ...]]:
    """Eliminate coordinates by constraints solved for them: ``{q_dep: h(q_ind, t)}``.

    The Lagrangian (a :class:`~.tmt.RigidBodyLagrangian` is expanded first) and the loads'
    velocities and vectors get ``q_dep = h`` with its time derivatives (the chain rule),
    and the remaining coordinates are returned: the minimal-coordinate equations, exact,
    with nothing left to drift.  Raises :class:`~gimbalsym.errors.InputError` for a key
    that is not a coordinate, a solution that contains an eliminated coordinate, or no
    coordinate left.
    """
    names = [str(q) for q in coordinates]
    rep: dict[sp.Expr, sp.Expr] = {}
    for q, h in solved.items():
        if q not in coordinates:
            raise InputError(f"constraints: {q} is not one of the coordinates {names}")
        h = sp.sympify(h)
        bad = [k for k in solved if h.has(k)]
        if bad:
            raise InputError(f"constraints: the solution for {q} contains eliminated "
                             f"coordinate(s) {bad}; give each in the remaining ones")
        rep.update({q.diff(time, 2): h.diff(time, 2), q.diff(time): h.diff(time), q: h})
    kept = tuple(q for q in coordinates if q not in solved)
    if not kept:
        raise InputError(f"constraints: eliminating {names} leaves no coordinate")
    if isinstance(lagrangian, Mapping):
        raise InputError("constraints: elimination needs one Lagrangian, not one per "
                         "coordinate")
    L = lagrangian.expression() if isinstance(lagrangian, RigidBodyLagrangian) else lagrangian
    return (sp.sympify(L).xreplace(rep), kept,
            tuple(load.substituted(rep) for load in loads))


@dataclass(frozen=True)
class ReducedSystem:
    """The constrained equations in plain symbols.

    Attributes
    ----------
    mass_matrix, forcing
        ``M_c`` and ``f_c`` of ``M_c qdd = f_c`` (module docstring).
    residuals
        ``g_k(q, p)`` [user units].
    rates
        ``gd_k = G_k . qd`` [user units / s].
    multipliers
        ``lambda_k`` in terms of ``q, qd, qdd`` (force per unit of ``g_k``).
    """

    mass_matrix: sp.ImmutableMatrix
    forcing: sp.ImmutableMatrix
    residuals: tuple[sp.Expr, ...]
    rates: tuple[sp.Expr, ...]
    multipliers: tuple[sp.Expr, ...]


def reduce_constraints(
    constraints: HolonomicConstraints,
    mass_matrix: sp.MatrixBase,
    forcing: sp.MatrixBase,
    *,
    coordinates: Sequence[sp.Symbol],
    speeds: Sequence[sp.Symbol],
    accelerations: Sequence[sp.Symbol],
    to_plain: Callable[[sp.Expr], sp.Expr],
    forbidden: set[sp.Symbol],
    simplify: bool,
) -> ReducedSystem:
    """Eliminate the multipliers of ``constraints`` from ``M qdd = f`` (plain symbols).

    ``forbidden`` are the symbols a holonomic, scleronomic constraint must not contain
    (speeds, accelerations, inputs, time).  Raises
    :class:`~gimbalsym.errors.InputError` for a constraint that does not depend on the
    coordinates or depends on anything else that moves, and for as many constraints as
    coordinates (no motion left).
    """
    q, qd, qdd = list(coordinates), list(speeds), list(accelerations)
    n = len(q)
    names = [s.name for s in q]
    g = []
    for e in constraints.expressions:
        try:
            gp = to_plain(e)
        except ValueError as err:
            raise InputError(f"constraint {e} = 0: {err}") from None
        bad = gp.free_symbols & forbidden
        if bad:
            raise InputError(f"constraint {e} = 0 depends on {sorted(map(str, bad))}; only "
                             f"holonomic constraints g(q, p) = 0 are supported")
        if not gp.free_symbols & set(q):
            raise InputError(f"constraint {e} = 0 does not depend on the coordinates {names}")
        g.append(gp)
    m = len(g)
    if m >= n:
        raise InputError(f"{m} constraints on {n} coordinates {names} leave no motion; "
                         f"at most {n - 1} are allowed")
    tidy = simplify_expression if simplify else (lambda e: e)
    gv = sp.Matrix(g).applyfunc(tidy)
    G = gv.jacobian(q).applyfunc(tidy)
    gd = (G * sp.Matrix(qd)).applyfunc(tidy)
    gamma = (-gd.jacobian(q) * sp.Matrix(qd) - 2 * constraints.alpha * gd
             - constraints.beta**2 * gv).applyfunc(tidy)
    A = (G * G.T).applyfunc(tidy)
    det = tidy(A.det(method="berkowitz"))
    adj = A.adjugate(method="berkowitz").applyfunc(tidy)
    M, f = sp.Matrix(mass_matrix), sp.Matrix(forcing)
    c = M.trace() / tidy(A.trace())
    # P M = M - G^T (G G^T)^-1 (G M), assembled unexpanded: the products share factors
    # that code generation's common-subexpression pass keeps once (expanding them
    # multiplies the size of the equations).
    W = G.T * adj / det
    Mc = M - W * (G * M) + c * (G.T * G)
    fc = f - W * (G * f) + c * (G.T * gamma)
    lam = adj * G * (M * sp.Matrix(qdd) - f) / det
    return ReducedSystem(
        sp.ImmutableMatrix(Mc), sp.ImmutableMatrix(fc),
        tuple(tidy(e) for e in gv), tuple(tidy(e) for e in gd),
        tuple(lam),
    )
