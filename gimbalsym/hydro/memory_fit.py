"""Per-pair fitting steps of the radiation memory (:mod:`gimbalsym.hydro.memory`).

The data-consistent kernel (the documented extension of ``B(ω)``: 0 at ``ω = 0``, linear
between the data, ``B(ω_N) (ω_N/ω)^TAIL_POWER`` above the last frequency ``ω_N``,
transformed exactly), the residues by least squares on that kernel with the poles fixed
and the passivity constraints (:mod:`gimbalsym.hydro.passivity`,
:mod:`gimbalsym.hydro.passivity_matrix`), ``A∞`` fitted to the data's added mass when not
solved, the fit errors and the Kramers-Kronig check of the data.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from .passivity import PassivityResult, enforce_passivity
from .passivity_matrix import MatrixPassivityResult, PairFit, enforce_blocks
from .radiation import KernelRealisation

__all__ = ["TAIL_POWER", "TAIL_SPAN", "Refined", "data_kernel", "errors", "extended_damping",
           "fit_added_mass_inf", "fit_residues", "kernel_basis", "kernel_error",
           "kramers_kronig", "matrix_passive"]

#: Beyond the data, ``B(ω) = B(ω_N) (ω_N / ω)^TAIL_POWER`` (3D radiation damping decays
#: fast at high frequency; a damping cut off at ω_N would make the kernel ring at ω_N).
TAIL_POWER = 4.0
#: The tail is integrated to ``TAIL_SPAN ω_N``; the rest, ``B_N ω_N / (3 TAIL_SPAN³)``,
#: is below 1e-5 of the tail's own integral.
TAIL_SPAN = 50.0
_TAIL_POINTS = 2000


def extended_damping(omega: NDArray, b: NDArray) -> tuple[NDArray, NDArray]:
    """Nodes ``(ω, B)`` of the piecewise-linear extension of the data: ``B(0) = 0``
    prepended, the ``ω^-TAIL_POWER`` tail on a geometric grid to ``TAIL_SPAN ω_N``."""
    w, bb = np.asarray(omega, dtype=float), np.asarray(b, dtype=float)
    if w[0] > 0.0:
        w, bb = np.concatenate([[0.0], w]), np.concatenate([[0.0], bb])
    tail = np.geomspace(w[-1], TAIL_SPAN * w[-1], _TAIL_POINTS + 1)[1:]
    return (np.concatenate([w, tail]),
            np.concatenate([bb, bb[-1] * (w[-1] / tail) ** TAIL_POWER]))


def data_kernel(omega: NDArray, b: NDArray, t: NDArray) -> NDArray[np.float64]:
    """``K(t) = (2/π) ∫_0^∞ B(ω) cos ωt dω`` of :func:`extended_damping`, integrated exactly
    segment by segment (no quadrature in ω, so no aliasing at ``2π/Δω``)."""
    w, bb = extended_damping(omega, b)
    tt = np.atleast_1d(np.asarray(t, dtype=float))
    h = np.diff(w)
    slope = np.diff(bb) / h
    out = np.empty(tt.size)
    zero = tt == 0.0
    out[zero] = np.sum(0.5 * (bb[1:] + bb[:-1]) * h)
    s = tt[~zero][:, None]
    # ∫ (b0 + m (ω - ω0)) cos ωt dω = [B sin ωt / t + m cos ωt / t²]; B is continuous, so
    # the first terms telescope; cos x1 - cos x0 = -2 sin((x1+x0)/2) sin((x1-x0)/2)
    ends = (bb[-1] * np.sin(w[-1] * s[:, 0]) - bb[0] * np.sin(w[0] * s[:, 0])) / s[:, 0]
    dcos = -2.0 * np.sin(0.5 * (w[1:] + w[:-1])[None, :] * s) * np.sin(0.5 * h[None, :] * s)
    # numpy's pairwise sum, not a BLAS product: the bits must not depend on BLAS threads
    out[~zero] = ends + np.sum(dcos * slope[None, :], axis=1) / s[:, 0] ** 2
    return (2.0 / np.pi) * out


def kernel_basis(real: KernelRealisation, t: NDArray) -> NDArray[np.float64]:
    """``E`` with ``c e^{a t_k} b = E[k] @ c`` (``(n_t, n)``)."""
    lam, vec = np.linalg.eig(real.a)
    right = np.linalg.solve(vec, real.b)
    modal = np.exp(np.outer(np.asarray(t, dtype=float), lam)) * right[None, :]
    return np.real(np.einsum("ik,tk->ti", vec, modal))


def kernel_error(real: KernelRealisation, t: NDArray, k: NDArray) -> float:
    """Relative L2 error of the realised kernel against ``k`` on the times ``t`` [-]."""
    return float(np.linalg.norm(real.kernel(t) - k) / max(np.linalg.norm(k), 1e-300))


@dataclass(frozen=True)
class Refined:
    realisation: KernelRealisation
    passivity: PassivityResult | None
    unconstrained: KernelRealisation
    lhs: NDArray[np.float64]
    rhs: NDArray[np.float64]
    x: NDArray[np.float64]


def fit_residues(real: KernelRealisation, t: NDArray, k: NDArray, *, passive: bool,
                 omega_max: float) -> Refined:
    """Residues ``c`` by least squares on the kernel samples ``k(t)`` with the poles fixed;
    with ``passive`` subject to ``B(ω) >= 0`` at every frequency
    (:func:`~gimbalsym.hydro.passivity.enforce_passivity`)."""
    scale = max(float(np.max(np.abs(k))), 1e-300)
    lhs = kernel_basis(real, t) / scale
    rhs = np.asarray(k, dtype=float) / scale
    sol = np.linalg.lstsq(lhs, rhs, rcond=None)[0]
    free = replace(real, c=sol)
    check = None
    if passive:
        check = enforce_passivity(free, lhs, rhs, sol, omega_max=omega_max)
        sol = check.x
    return Refined(replace(real, c=np.array(sol)), check, free, lhs, rhs, sol)


def fit_added_mass_inf(real: KernelRealisation, omega: NDArray, a: NDArray) -> float:
    """``A∞`` minimising ``Σ |ω (A(ω) - A∞) - Im K̂(ω)|²`` over the data (the realised
    ``ω (A - A∞)`` against the data's) [kg, kg*m, kg*m^2]."""
    w = np.asarray(omega, dtype=float)
    im = real.frequency_response(w).imag
    return float(np.sum(w * (w * np.asarray(a) - im)) / np.sum(w * w))


def kramers_kronig(omega: NDArray, a: NDArray, b: NDArray, a_inf: float, t: NDArray
                   ) -> float:
    """Max ``|A - A_KK|`` of the data relative to its ``max |A - A∞|``, ``A_KK = A∞ -
    (1/ω) ∫ K sin ωt dt`` with the data-consistent kernel on ``t`` [-]."""
    k = data_kernel(omega, b, t)
    a_kk = a_inf - np.trapezoid(k[None, :] * np.sin(np.outer(omega, t)), t, axis=1) / omega
    return float(np.max(np.abs(a - a_kk)) / max(np.max(np.abs(a - a_inf)), 1e-300))


def matrix_passive(refs: dict[tuple[int, int], Refined], omega_max: float
                   ) -> tuple[dict[tuple[int, int], Refined], tuple[MatrixPassivityResult, ...]]:
    """Refits of the pairs of every non-passive block (:mod:`.passivity_matrix`)."""
    xs, results = enforce_blocks(
        [PairFit(pair, r.realisation, r.lhs, r.rhs, r.x) for pair, r in refs.items()],
        omega_max=omega_max)
    out = {}
    for pair, r in refs.items():
        x = xs[pair]
        if x is not r.x:
            r = replace(r, realisation=replace(r.realisation, c=np.array(x)), x=x)
        out[pair] = r
    return out, results


def errors(real: KernelRealisation, omega: NDArray, a: NDArray, b: NDArray, ainf: float
           ) -> tuple[float, float]:
    """Max ``|B_fit - B|`` and ``|ω (A_fit - A)|`` over the data, relative to max ``|K̂|``."""
    resp = real.frequency_response(omega)
    data = b + 1j * omega * (a - ainf)
    norm = float(np.max(np.abs(data)))
    return (float(np.max(np.abs(resp.real - b)) / norm),
            float(np.max(np.abs(resp.imag - data.imag)) / norm))
