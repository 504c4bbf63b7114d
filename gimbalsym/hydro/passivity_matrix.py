r"""Passivity of the whole radiation matrix: check and joint least-squares enforcement.

A multi-DOF body's radiation memory is passive when its damping *matrix*
``B(ω) = sym Re K̂(ω)`` (``sym X = (X + Xᵀ)/2``) is positive semidefinite at every
frequency: then ``∫ q̇ᵀ μ dt >= 0`` for every velocity history.  ``B_ii(ω) >= 0`` for each
diagonal pair (:mod:`gimbalsym.hydro.passivity`) is necessary, not sufficient: a strong
heave-pitch coupling ``B_35`` can make ``B_33 B_55 - B_35² < 0`` and the memory inject
energy along the eigenvector of the negative eigenvalue.

With the poles of every pair fixed, ``K̂_ij(ω) = g_ij(ω) · c_ij`` is linear in the pair's
residues ``c_ij``; so for a frequency ``ω_k`` where ``λ_min(B(ω_k)) < 0`` with unit
eigenvector ``v``, the cut ``vᵀ B(ω_k) v = Σ_ij v_i v_j Re g_ij(ω_k) · c_ij >= 0`` is a linear
inequality in the stacked unknowns of all pairs of that block of coupled DOFs (and the
``ω → ∞`` asymptote ``B(ω) ≈ -sym(c a b)/ω²`` gives one more cut).
:func:`enforce_matrix_passivity` solves the joint least-squares fit of all pairs of the
block (each pair's own normalised system, stacked) subject to the diagonal constraints of
:func:`~gimbalsym.hydro.passivity.diagonal_rows` and these cuts (Lawson & Hanson's LSI via
NNLS, :func:`~gimbalsym.hydro.passivity.lsi`), checks ``λ_min`` on the dense grid of
:func:`~gimbalsym.hydro.passivity.check_grid` (4× denser, every pair's pole frequencies),
adds cuts where it is still negative and solves again (cutting-plane rounds, at most
:data:`MAX_ROUNDS`).  The poles, hence stability, are unchanged; a block that is already
passive is returned as given (the same arrays).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import block_diag

from .passivity import check_grid, diagonal_rows, floor, lsi, response_basis
from .radiation import KernelRealisation

__all__ = ["MAX_ROUNDS", "ROUND_OFF", "MatrixPassivityResult", "PairFit", "blocks",
           "enforce_matrix_passivity"]

#: Cutting-plane rounds of the joint problem.
MAX_ROUNDS = 10
#: An asymptote margin above ``-ROUND_OFF`` is zero within the LSI's round-off: residues
#: fitted to a kernel with ``K'(0) = 0`` make ``c a b`` a cancellation of terms ~1e8
#: times larger (its sign is then round-off; the dense grid to 1e3 ω_N decides).
ROUND_OFF = 1e-8
_POINTS = 8000


@dataclass(frozen=True)
class PairFit:
    """One DOF pair's least-squares problem with its poles fixed.

    Attributes
    ----------
    pair
        ``(row, column)``: force DOF, motion DOF.
    realisation
        Poles ``(a, b)``; its ``c`` is not used (``x[:order]`` is).
    lhs, rhs
        The pair's real, normalised least-squares system ``min |lhs x - rhs|``.
    x
        The pair's current solution (``c`` first, then e.g. a fitted ``A∞``).
    """

    pair: tuple[int, int]
    realisation: KernelRealisation
    lhs: NDArray[np.float64]
    rhs: NDArray[np.float64]
    x: NDArray[np.float64]


@dataclass(frozen=True)
class MatrixPassivityResult:
    """Outcome of :func:`enforce_matrix_passivity` for one block of coupled DOFs.

    Attributes
    ----------
    dofs
        The block's DOFs (0 heave, 1 roll, 2 pitch).
    x
        Solutions, one per :class:`PairFit` given, in their order.
    corrected
        Whether a correction was needed.
    margin_before, margin_after
        ``min_ω λ_min(B(ω)) / max_ω max_i B_ii(ω)`` on the dense grid [-].
    asymptote_before, asymptote_after
        ``λ_min`` of ``-sym(c a b)`` (the ``ω → ∞`` asymptote) relative to the largest
        ``Σ_k |c_k| |(a b)_k|`` of the block's pairs (the size of its terms: round-off is
        ~1e-16; ``>= -`` :data:`ROUND_OFF` counts as PSD) [-].
    worst_omega
        Frequency of the most negative eigenvalue before [rad/s].
    relative_change
        ``|c - c0| / |c0|`` of the block's stacked residues [-].
    residual_before, residual_after
        The joint fit's residual ``|L x - r| / |r|`` [-].
    fit_change
        The relative change of the fitted response over the data, ``|L (x - x0)| / |r|``
        (``L``, ``r`` each pair's system normalised by its max ``|K̂|``) [-].
    rounds
        Cutting-plane rounds solved (0: unchanged).
    """

    dofs: tuple[int, ...]
    x: tuple[NDArray[np.float64], ...]
    corrected: bool
    margin_before: float
    margin_after: float
    asymptote_before: float
    asymptote_after: float
    worst_omega: float
    relative_change: float
    residual_before: float
    residual_after: float
    fit_change: float
    rounds: int


def blocks(pairs: Sequence[tuple[int, int]]) -> list[tuple[int, ...]]:
    """DOFs connected through coupling pairs (sorted blocks, sorted DOFs)."""
    groups: list[set[int]] = []
    for i, j in pairs:
        hit = [g for g in groups if i in g or j in g]
        merged = {i, j}.union(*hit)
        groups = [g for g in groups if g not in hit] + [merged]
    return sorted(tuple(sorted(g)) for g in groups)


class _Block:
    """The block's matrix ``B(ω)`` on a grid as a function of the stacked unknowns."""

    def __init__(self, fits: Sequence[PairFit], dofs: tuple[int, ...], omega: NDArray):
        self.fits, self.omega = fits, omega
        self.index = {d: k for k, d in enumerate(dofs)}
        sizes = [f.x.size for f in fits]
        self.start = np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(int)
        self.size = int(sum(sizes))
        self.basis = [response_basis(f.realisation, omega).real for f in fits]
        self.asym = [-(f.realisation.a @ f.realisation.b) for f in fits]

    def split(self, x: NDArray) -> list[NDArray]:
        return [x[s:s + f.x.size] for s, f in zip(self.start, self.fits)]

    def matrices(self, xs: Sequence[NDArray]) -> tuple[NDArray, NDArray]:
        """``sym Re K̂`` on the grid ``(n_ω, d, d)`` and ``-sym(c a b)`` ``(d, d)``."""
        d = len(self.index)
        out, asym = np.zeros((self.omega.size, d, d)), np.zeros((d, d))
        for f, g, h, x in zip(self.fits, self.basis, self.asym, xs):
            i, j = self.index[f.pair[0]], self.index[f.pair[1]]
            c = x[:f.realisation.order]
            out[:, i, j] += g @ c
            asym[i, j] += h @ c
        return (0.5 * (out + np.swapaxes(out, 1, 2)), 0.5 * (asym + asym.T))

    def cut_rows(self, vectors: NDArray, basis: Sequence[NDArray]) -> NDArray:
        """Rows ``R`` with ``R x = vᵀ B(ω_k) v``: ``vectors`` ``(m, d)``, ``basis`` each
        pair's ``Re g`` rows ``(m, n)`` at those frequencies (or the asymptote's)."""
        rows = np.zeros((vectors.shape[0], self.size))
        for f, g, s in zip(self.fits, basis, self.start):
            w = vectors[:, self.index[f.pair[0]]] * vectors[:, self.index[f.pair[1]]]
            rows[:, s:s + f.realisation.order] += w[:, None] * np.atleast_2d(g)
        return rows


def _margins(block: _Block, xs: Sequence[NDArray]
             ) -> tuple[NDArray, NDArray, NDArray, NDArray, float]:
    """Eigen-decomposition on the grid and of the asymptote (eigenvalues relative to
    the size of its terms), and the peak diagonal."""
    mats, asym = block.matrices(xs)
    lam, vec = np.linalg.eigh(mats)
    alam, avec = np.linalg.eigh(asym)
    size = max(max(float(np.abs(h) @ np.abs(x[:f.realisation.order]))
                   for f, h, x in zip(block.fits, block.asym, xs)), 1e-300)
    peak = max(float(np.max(np.diagonal(mats, axis1=1, axis2=2))), 1e-300)
    return lam[:, 0], vec[:, :, 0], alam / size, avec, peak


def enforce_matrix_passivity(fits: Sequence[PairFit], *, dofs: tuple[int, ...],
                             omega_max: float) -> MatrixPassivityResult:
    """Smallest-fit-loss joint change of the block's residues making ``B(ω)`` PSD.

    Parameters
    ----------
    fits
        Every pair of the block (its diagonal pairs and couplings).
    dofs
        The block's DOFs.
    omega_max
        Highest data frequency [rad/s] (the grids scale with it).
    """
    grids = [check_grid(omega_max, f.realisation, points=_POINTS) for f in fits]
    dense = _Block(fits, dofs, np.unique(np.concatenate(grids)))
    x0 = [f.x for f in fits]
    lam, vec, alam, avec, peak = _margins(dense, x0)
    before, abefore = float(np.min(lam)) / peak, float(alam[0])
    worst = float(dense.omega[int(np.argmin(lam))])
    lhs = block_diag(*[f.lhs for f in fits])
    rhs = np.concatenate([f.rhs for f in fits])
    stacked0 = np.concatenate(x0)
    res0 = float(np.linalg.norm(lhs @ stacked0 - rhs) / max(np.linalg.norm(rhs), 1e-300))
    if before >= 0.0 and abefore >= -ROUND_OFF:
        return MatrixPassivityResult(dofs, tuple(x0), False, before, before, abefore, abefore,
                                     worst, 0.0, res0, res0, 0.0, 0)
    # the diagonal pairs' own constraints (B_ii >= MARGIN peak on the grid, asymptote >= 0)
    rows, low = [], []
    for f, s in zip(fits, dense.start):
        if f.pair[0] == f.pair[1]:
            diag = diagonal_rows(f.realisation, omega_max)
            r = np.zeros((diag.shape[0], dense.size))
            r[:, s:s + f.realisation.order] = diag
            rows.append(r)
            low.append(np.r_[floor(check_grid(omega_max, f.realisation), omega_max) * peak,
                             0.0])
    x, rounds = stacked0, 0
    while rounds < MAX_ROUNDS:
        rounds += 1
        bad = lam < 0.0
        if np.any(bad):
            rows.append(dense.cut_rows(vec[bad], [g[bad] for g in dense.basis]))
            low.append(floor(dense.omega[bad], omega_max) * peak)
        if alam[0] < -ROUND_OFF:
            rows.append(dense.cut_rows(avec[:, :1].T, dense.asym))
            low.append(np.zeros(1))
        x = lsi(lhs, rhs, np.vstack(rows), np.concatenate(low))
        lam, vec, alam, avec, _ = _margins(dense, dense.split(x))
        if float(np.min(lam)) >= 0.0 and alam[0] >= -ROUND_OFF:
            break
    xs = dense.split(x)
    c0 = np.concatenate([v[:f.realisation.order] for v, f in zip(x0, fits)])
    c1 = np.concatenate([v[:f.realisation.order] for v, f in zip(xs, fits)])
    rnorm = max(float(np.linalg.norm(rhs)), 1e-300)
    return MatrixPassivityResult(
        dofs, tuple(xs), True, before, float(np.min(lam)) / peak, abefore,
        float(alam[0]), worst,
        float(np.linalg.norm(c1 - c0) / max(np.linalg.norm(c0), 1e-300)), res0,
        float(np.linalg.norm(lhs @ x - rhs)) / rnorm,
        float(np.linalg.norm(lhs @ (x - stacked0))) / rnorm, rounds)


def enforce_blocks(fits: Sequence[PairFit], *, omega_max: float
                   ) -> tuple[dict[tuple[int, int], NDArray[np.float64]],
                              tuple[MatrixPassivityResult, ...]]:
    """:func:`enforce_matrix_passivity` on every block of coupled DOFs of ``fits``.

    Returns
    -------
    tuple
        ``{pair: x}`` (the arrays given where a block was already passive) and the
        results, one per block.
    """
    by_pair = {f.pair: f for f in fits}
    xs = {f.pair: f.x for f in fits}
    results = []
    for dofs in blocks(list(by_pair)):
        members = [f for f in fits if f.pair[0] in dofs]
        out = enforce_matrix_passivity(members, dofs=dofs, omega_max=omega_max)
        xs.update({f.pair: x for f, x in zip(members, out.x)})
        results.append(out)
    return xs, tuple(results)
