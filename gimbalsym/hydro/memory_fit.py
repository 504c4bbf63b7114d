"""Per-pair fitting steps of the radiation memory (:mod:`gimbalsym.hydro.memory`).

The data's kernel grid (``B(0) = 0`` and the high-frequency tail), the residue (and
``A∞``) least squares with the poles fixed and its passivity constraints
(:mod:`gimbalsym.hydro.passivity`, :mod:`gimbalsym.hydro.passivity_matrix`), the fit
errors and the Kramers-Kronig check of the data.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import block_diag

from .passivity import PassivityResult, enforce_passivity, response_basis
from .passivity_matrix import MatrixPassivityResult, PairFit, enforce_blocks
from .radiation import KernelRealisation, impulse_response

__all__ = ["TAIL_POLES", "TAIL_POWER", "TAIL_SPAN", "Refined", "errors", "kernel_grid",
           "kramers_kronig", "matrix_passive", "refine"]

#: Beyond the data, ``B(ω) = B(ω_N) (ω_N / ω)^TAIL_POWER`` up to ``TAIL_SPAN ω_N``: the
#: kernel of a damping cut off at ω_N rings at ω_N for a long time (its Hankel matrix then
#: has no low-order structure); 3D radiation damping decays fast at high frequency.
TAIL_POWER = 4.0
TAIL_SPAN = 10.0
#: Real poles ``-k ω_N`` added to the realisation of a pair with a solved or given ``A∞``
#: (multiples ``k`` of the data's highest frequency ``ω_N``).
TAIL_POLES: tuple[float, ...] = (1.5, 3.0, 6.0)


def kernel_grid(omega: NDArray, b: NDArray) -> tuple[NDArray, NDArray]:
    """Data with ``B(0) = 0`` prepended (radiation damping vanishes at zero frequency)
    and the high-frequency tail appended."""
    w, bb = omega, b
    if w[0] > 0.0:
        w, bb = np.concatenate([[0.0], w]), np.concatenate([[0.0], bb])
    step = float(np.min(np.diff(w)))
    tail = np.arange(w[-1] + step, TAIL_SPAN * w[-1], step)
    return (np.concatenate([w, tail]),
            np.concatenate([bb, bb[-1] * (w[-1] / tail) ** TAIL_POWER]))


def kramers_kronig(omega: NDArray, a: NDArray, b: NDArray, a_inf: float, t: NDArray
                    ) -> float:
    w, bb = kernel_grid(omega, b)
    k = impulse_response(w, bb, t)
    a_kk = a_inf - np.trapezoid(k[None, :] * np.sin(np.outer(omega, t)), t, axis=1) / omega
    return float(np.max(np.abs(a - a_kk)) / max(np.max(np.abs(a - a_inf)), 1e-300))


@dataclass(frozen=True)
class Refined:
    realisation: KernelRealisation
    added_mass_inf: float
    passivity: PassivityResult | None
    unconstrained: KernelRealisation
    unconstrained_added_mass_inf: float
    lhs: NDArray[np.float64]
    rhs: NDArray[np.float64]
    x: NDArray[np.float64]


def refine(real: KernelRealisation, omega: NDArray, a: NDArray, b: NDArray,
            a_inf: float | None, *, passive: bool) -> Refined:
    """Residues (and ``A∞``) by least squares on ``B + iω A`` with the poles fixed; with
    ``passive`` subject to ``B(ω) >= 0`` (:func:`~gimbalsym.hydro.passivity.enforce_passivity`)."""
    if a_inf is not None and passive and TAIL_POLES:
        # a solved/given A∞: the damping beyond the data (unknown) still shifts A(ω) - A∞
        # over the data; real poles above the data carry it (their residues are fitted,
        # and only with the passivity constraints: free, they make B < 0 above the data)
        p = float(omega[-1]) * np.asarray(TAIL_POLES)
        real = replace(real, a=block_diag(real.a, np.diag(-p)),
                       b=np.concatenate([real.b, np.ones(p.size)]),
                       c=np.concatenate([real.c, np.zeros(p.size)]))
    # K̂(ω) = c · g(ω), g(ω) = V diag(1/(iω - λ)) V^{-1} b: linear in the real vector c
    resp = response_basis(real, omega)
    target = b + 1j * omega * a
    cols = [resp]
    if a_inf is None:
        cols.append(1j * omega[:, None])
    else:
        target = target - 1j * omega * a_inf
    design = np.concatenate(cols, axis=1)
    scale = np.max(np.abs(target))
    lhs = np.concatenate([design.real, design.imag]) / scale
    rhs = np.concatenate([target.real, target.imag]) / scale
    sol = np.linalg.lstsq(lhs, rhs, rcond=None)[0]
    free = replace(real, c=np.real(sol[:real.order]))
    free_ainf = float(sol[-1]) if a_inf is None else float(a_inf)
    check = None
    if passive:
        check = enforce_passivity(free, lhs, rhs, sol, omega_max=float(omega[-1]))
        sol = check.x
    ainf = float(sol[-1]) if a_inf is None else float(a_inf)
    return Refined(replace(real, c=np.real(sol[:real.order])), ainf, check, free, free_ainf,
                    lhs, rhs, sol)


def matrix_passive(refs: dict[tuple[int, int], Refined], omega_max: float
                    ) -> tuple[dict[tuple[int, int], Refined], tuple[MatrixPassivityResult, ...]]:
    """Refits of the pairs of every non-passive block (:mod:`.passivity_matrix`)."""
    xs, results = enforce_blocks(
        [PairFit(pair, r.realisation, r.lhs, r.rhs, r.x) for pair, r in refs.items()],
        omega_max=omega_max)
    out = {}
    for pair, r in refs.items():
        x = xs[pair]
        n = r.realisation.order
        if x is not r.x:
            r = replace(r, realisation=replace(r.realisation, c=np.array(x[:n])), x=x,
                        added_mass_inf=float(x[-1]) if x.size > n else r.added_mass_inf)
        out[pair] = r
    return out, results


def errors(real: KernelRealisation, omega: NDArray, a: NDArray, b: NDArray, ainf: float
            ) -> tuple[float, float]:
    resp = real.frequency_response(omega)
    data = b + 1j * omega * (a - ainf)
    norm = float(np.max(np.abs(data)))
    return (float(np.max(np.abs(resp.real - b)) / norm),
            float(np.max(np.abs(resp.imag - data.imag)) / norm))
