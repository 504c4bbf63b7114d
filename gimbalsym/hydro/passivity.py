r"""Passivity of a radiation-kernel realisation: check and least-squares enforcement.

A radiation kernel is passive when its damping ``B(ω) = Re K̂(ω) >= 0`` at every frequency
(the memory can only take energy out of the body).  The Hankel-SVD fit and its residue
refinement (:mod:`gimbalsym.hydro.memory`) only look at the data range and do not guarantee
it: realisations of BEM data come out with ``B(ω)`` slightly negative (0.1-3 % of the peak
damping) near ``ω = 0`` or above the data.  With the poles ``λ_k`` of the realisation fixed,
``K̂(ω) = c · g(ω)``, ``g(ω) = (iω I - a)^{-1} b``, is *linear* in the output vector ``c``,
so passivity on a frequency grid is a set of linear inequalities ``Re g(ω_j) · c >= 0`` and
the asymptote ``B(ω) ≈ -c a b / ω²`` (``ω → ∞``) one more, ``-(a b) · c >= 0``.

:func:`enforce_passivity` solves the fit's least-squares problem ``min |L x - r|`` (``x``
= ``c`` and any further unknowns, e.g. a fitted ``A∞``) subject to these inequalities
(Lawson & Hanson's LSI -> LDP -> NNLS reduction, exact for the constraints given), on a
grid from 0 to :data:`GRID_SPAN` times the data's highest frequency (linear), from
:data:`LOG_LOW` to :data:`TAIL_SPAN` times it (geometric), plus points across every
pole's resonance.  The result is checked
on a 4× denser grid; frequencies where it still dips below zero are added and the problem
solved again (at most :data:`MAX_ROUNDS` rounds).  The poles, hence stability, are
unchanged.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import nnls

from ..errors import InputError
from .radiation import KernelRealisation

__all__ = ["GRID_SPAN", "LOG_LOW", "MARGIN", "MAX_ROUNDS", "PassivityResult", "check_grid",
           "diagonal_rows", "enforce_passivity", "floor", "lsi", "response_basis"]

#: Linear constraint grid up to this multiple of the data's highest frequency.
GRID_SPAN = 10.0
#: Geometric grid from ``LOG_LOW`` to ``TAIL_SPAN`` times the data's highest frequency
#: (the asymptote covers the rest).
LOG_LOW = 1e-3
TAIL_SPAN = 1e3
MAX_ROUNDS = 6
_POINTS = 2000
#: Margin ``B >= MARGIN * max B`` required at the constraint frequencies, so that the
#: realised damping between them stays non-negative (checked on the denser grid).
MARGIN = 1e-6
#: Singular values of the fit's design below this fraction of the largest are dropped by
#: :func:`lsi`.
RANK_CUT = 1e-10


def response_basis(real: KernelRealisation, omega: NDArray[np.float64]
                   ) -> NDArray[np.complex128]:
    """``G`` with ``K̂(ω_j) = G[j] @ c`` for the realisation's ``(a, b)`` (``(n_ω, n)``)."""
    lam, vec = np.linalg.eig(real.a)
    right = np.linalg.solve(vec, real.b)
    modal = right[None, :] / (1j * np.asarray(omega, dtype=float)[:, None] - lam[None, :])
    return np.einsum("ik,wk->wi", vec, modal)


def check_grid(omega_max: float, real: KernelRealisation, *, points: int = _POINTS
               ) -> NDArray[np.float64]:
    """Frequencies [rad/s] on which passivity is imposed / checked (module docstring): linear
    0 … :data:`GRID_SPAN` ``ω_max``, geometric :data:`LOG_LOW` … :data:`TAIL_SPAN` ``ω_max``
    (below the data too), and around every pole ``σ ± iω_p`` the points
    ``ω_p + k |σ| / 2``, ``|k| <= 8`` (a lightly damped pole's resonance is narrower than
    any fixed grid)."""
    lin = np.linspace(0.0, GRID_SPAN * omega_max, points + 1)
    logs = np.geomspace(LOG_LOW * omega_max, TAIL_SPAN * omega_max, points // 2)
    lam = np.linalg.eigvals(real.a)
    lam = lam[lam.imag >= 0.0]
    near = (lam.imag[:, None] + 0.5 * np.abs(lam.real)[:, None] * np.arange(-8, 9)[None, :])
    return np.unique(np.concatenate([lin, logs, near[near >= 0.0]]))


def floor(omega: NDArray, omega_max: float) -> NDArray[np.float64]:
    """Required ``B(ω) / max B`` at the constraint frequencies: :data:`MARGIN` up to the
    data's highest frequency, 0 above (where the damping itself decays to 0)."""
    return np.where(np.asarray(omega) <= omega_max, MARGIN, 0.0)


def diagonal_rows(real: KernelRealisation, omega_max: float) -> NDArray[np.float64]:
    """Rows ``R`` of the constraints ``R c >= 0`` of ``B(ω) = Re K̂(ω) >= 0``: one per
    frequency of :func:`check_grid`, the last one the ``ω → ∞`` asymptote ``-(a b) · c``."""
    grid = check_grid(omega_max, real)
    return np.vstack([response_basis(real, grid).real, -(real.a @ real.b)[None, :]])


@dataclass(frozen=True)
class PassivityResult:
    """Outcome of :func:`enforce_passivity`.

    Attributes
    ----------
    x
        Solution (``c`` first, then the further unknowns).
    corrected
        Whether a correction was needed.
    margin_before, margin_after
        ``min B(ω) / max B(ω)`` on the dense check grid before and after [-].
    worst_omega
        Frequency of the most negative damping before the correction [rad/s].
    relative_change
        ``|c - c0| / |c0|`` [-].
    """

    x: NDArray[np.float64]
    corrected: bool
    margin_before: float
    margin_after: float
    worst_omega: float
    relative_change: float


def lsi(lhs: NDArray, rhs: NDArray, con: NDArray, low: NDArray) -> NDArray:
    """``min |lhs x - rhs|`` subject to ``con x >= low`` (Lawson & Hanson LSI via NNLS).

    In the coordinates ``z = S Vᵀ x`` of the (column-scaled) SVD ``lhs = U S Vᵀ`` the
    problem is the least-distance problem ``min |z - Uᵀ rhs|``; directions with
    ``S < RANK_CUT max S`` do not change the fit and are left out (their inverse would
    amplify round-off: kernel bases of close poles are nearly collinear)."""
    scale = np.linalg.norm(lhs, axis=0)
    scale[scale == 0.0] = 1.0
    u, sv, vt = np.linalg.svd(lhs / scale, full_matrices=False)
    keep = sv > RANK_CUT * sv[0]
    u, sv, vt = u[:, keep], sv[keep], vt[keep]
    f = u.T @ rhs
    rinv = vt.T / sv[None, :]
    e = (con / scale) @ rinv
    g = low - e @ f
    norm = np.linalg.norm(e, axis=1)
    norm[norm == 0.0] = 1.0
    m = np.vstack([(e / norm[:, None]).T, (g / norm)[None, :]])
    target = np.zeros(m.shape[0])
    target[-1] = 1.0
    w, _ = nnls(m, target, maxiter=50 * m.shape[1])
    res = m @ w - target
    if abs(res[-1]) < 1e-12:
        raise InputError("the passivity constraints cannot be met with the realisation's "
                         "poles; raise max_order or pass passive=False")
    z = -res[:-1] / res[-1]
    return (rinv @ (z + f)) / scale


def enforce_passivity(real: KernelRealisation, lhs: NDArray[np.float64],
                      rhs: NDArray[np.float64], x0: NDArray[np.float64], *,
                      omega_max: float) -> PassivityResult:
    """Smallest-fit-loss change of ``c`` making ``real`` passive (module docstring).

    Parameters
    ----------
    real
        Realisation whose ``a``, ``b`` (poles) are kept.
    lhs, rhs
        The fit's real least-squares system in ``x = [c, extra...]``.
    x0
        Unconstrained solution (``x0[:order]`` is ``c``).
    omega_max
        Highest data frequency [rad/s] (the grids scale with it).
    """
    n = real.order
    dense = check_grid(omega_max, real, points=4 * _POINTS)
    g_dense = response_basis(real, dense).real
    asym = -(real.a @ real.b)

    def margins(c: NDArray) -> NDArray:
        return g_dense @ c

    b0 = margins(x0[:n])
    peak = max(float(np.max(b0)), 1e-300)
    before = float(np.min(b0)) / peak
    worst = float(dense[int(np.argmin(b0))])
    if before >= 0.0 and float(asym @ x0[:n]) >= 0.0:
        return PassivityResult(x0, False, before, before, worst, 0.0)
    rows = diagonal_rows(real, omega_max)
    low = np.r_[floor(check_grid(omega_max, real), omega_max), 0.0] * peak
    x = x0
    for _ in range(MAX_ROUNDS):
        con = np.zeros((rows.shape[0], x0.size))
        con[:, :n] = rows
        x = lsi(lhs, rhs, con, low)
        b = margins(x[:n])
        bad = dense[b < 0.0]
        if bad.size == 0:
            break
        rows = np.vstack([response_basis(real, bad).real, rows])
        low = np.r_[floor(bad, omega_max) * peak, low]
    after = float(np.min(margins(x[:n]))) / peak
    change = float(np.linalg.norm(x[:n] - x0[:n]) / max(np.linalg.norm(x0[:n]), 1e-300))
    return PassivityResult(x, True, before, after, worst, change)
