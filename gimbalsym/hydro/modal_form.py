"""The radiation memory in real modal coordinates: the same transfer function, fewer
operations per right-hand side.

Each pair's realisation ``ż = a z + b q̇_j``, ``μ_i = c z`` (dense ``a`` from the Hankel
SVD: ``k^2`` multiply-adds per evaluation) is transformed by the real similarity
``z = T y`` built from the eigenvectors of ``a``: a complex pole pair ``σ ± iω`` becomes
the 2 x 2 block ``[[σ, ω], [-ω, σ]]``, a real pole a 1 x 1 block, and each block's
state is rotated and scaled (by a matrix commuting with its block) so that its input
vector is ``(1, 0)`` (or ``1``).  ``ẏ = Λ y + e q̇_j``, ``μ_i = (c T) y``: about 5.5
operations per state instead of ``~2k + 2``.  The transfer function
``c (sI - a)^-1 b`` is unchanged up to rounding times the eigenvector condition: checked
on the data's frequencies (:data:`MODAL_TOLERANCE`, relative to the largest response);
a pair that misses it keeps its dense form.  Poles, stability and passivity are those of
``a`` (the same matrix up to the similarity).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

__all__ = ["MODAL_TOLERANCE", "modal_matrices", "modal_realisation"]

MODAL_TOLERANCE = 1e-10
"""Largest accepted difference of the modal and the dense frequency responses, relative
to the dense response's largest magnitude on the data's frequencies."""


def _response(a: NDArray, b: NDArray, c: NDArray, omega: NDArray) -> NDArray:
    eye = np.eye(a.shape[0])
    return np.array([c @ np.linalg.solve(1j * w * eye - a, b) for w in omega])


def modal_realisation(a: Any, b: Any, c: Any, omega: Any
                      ) -> tuple[NDArray, NDArray, NDArray, float]:
    """``(Λ, e, c T, error)`` of one SISO realisation ``(a (k, k), b (k,), c (k,))``, or
    the dense ``(a, b, c, error)`` when the modal form misses :data:`MODAL_TOLERANCE`
    on ``omega`` [rad/s] (``error``: the modal form's relative difference)."""
    a, b, c = (np.asarray(m, dtype=float) for m in (a, b, c))
    k = a.shape[0]
    lam, vec = np.linalg.eig(a)
    blocks, cols = [], []
    for i in np.argsort(-lam.imag, kind="stable"):  # each pair once (Im > 0), reals
        if lam[i].imag < 0:
            continue
        if lam[i].imag > 0:
            blocks.append(np.array([[lam[i].real, lam[i].imag],
                                    [-lam[i].imag, lam[i].real]]))
            cols += [vec[:, i].real, vec[:, i].imag]
        else:
            blocks.append(np.array([[lam[i].real]]))
            cols.append(vec[:, i].real)
    T = np.array(cols).T
    ok = T.shape == (k, k) and np.linalg.cond(T) < 1e8
    if ok:
        beta = np.linalg.solve(T, b)
        gamma = c @ T
        lam_m = np.zeros((k, k))
        e = np.zeros(k)
        s = 0
        for blk in blocks:
            n = blk.shape[0]
            lam_m[s:s + n, s:s + n] = blk
            if n == 1:
                gamma[s] *= beta[s]  # y = z / beta: input 1, output scaled
                e[s] = 1.0
            else:  # R = [[p, q], [-q, p]] commutes with the block; R beta = (1, 0)
                b1, b2 = beta[s], beta[s + 1]
                r2 = b1 * b1 + b2 * b2
                p, q = b1 / r2, b2 / r2
                rinv = np.array([[p, -q], [q, p]]) / (p * p + q * q)
                gamma[s:s + 2] = gamma[s:s + 2] @ rinv
                e[s] = 1.0
            s += n
        ok = bool(np.all(np.isfinite(gamma)))
    w = np.asarray(omega, dtype=float)
    ref = _response(a, b, c, w)
    if not ok:
        return a, b, c, float("inf")
    err = float(np.max(np.abs(_response(lam_m, e, gamma, w) - ref))
                / max(np.max(np.abs(ref)), 1e-300))
    if err > MODAL_TOLERANCE:
        return a, b, c, err
    return lam_m, e, gamma, err


def modal_matrices(memory: Any) -> tuple[NDArray, NDArray, NDArray]:
    """``(A_r, B_r, C_r)`` of :meth:`~gimbalsym.hydro.memory.RadiationMemory.matrices`
    with every pair in its modal form (:func:`modal_realisation`), same state layout
    (one block of states per pair, in the order of ``memory.pairs``)."""
    n, nd = memory.order, len(memory.hydrodynamics.dofs)
    if n == 0:
        return memory.matrices()
    A, B, C = np.zeros((n, n)), np.zeros((n, nd)), np.zeros((nd, n))
    k = 0
    for pm in memory.pairs:
        r = pm.realisation
        lam, e, g, _ = modal_realisation(r.a, r.b, r.c, memory.hydrodynamics.omega)
        i, j = pm.pair
        A[k:k + pm.order, k:k + pm.order] = lam
        B[k:k + pm.order, j] = e
        C[i, k:k + pm.order] = g
        k += pm.order
    return A, B, C
