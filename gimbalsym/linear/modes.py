"""Modal data of a first-order linear model ``xdot = A x`` with states ``[q, qd]``."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..numeric.modal import mode_labels

__all__ = ["Modes", "modes"]


def _readonly(a: Any) -> np.ndarray:
    arr = np.array(a, dtype=float)
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True)
class Modes:
    """Modal data of a linear model ``xdot = A x``.

    Attributes
    ----------
    eigenvalues
        Eigenvalues ``lambda`` [1/s], one per oscillatory mode (``Im >= 0``) or per real
        eigenvalue, ordered by ``|lambda|``.
    natural_frequencies_hz
        ``|lambda| / (2 pi)`` of the damped system [Hz]: each mode's ``omega_n`` in
        ``lambda = -zeta omega_n +- i omega_n sqrt(1 - zeta^2)``.  It is the undamped
        natural frequency of ``K``, ``M`` without damping or with proportional damping
        (one coordinate); with non-proportional damping (a ship's radiation damping, a
        PTO on one axis) it differs from ``sqrt(eig(M^-1 K)) / (2 pi)``
        (:func:`gimbalsym.numeric.modal.natural_frequencies`, undamped) at second order
        in the damping.
    damped_frequencies_hz
        Damped frequencies ``Im(lambda) / (2 pi)`` [Hz] (0 for real eigenvalues).
    damping_ratios
        ``zeta = -Re(lambda) / |lambda|`` [-] (negative: unstable).
    mode_shapes
        Columns: complex coordinate mode shapes (unit max-norm, largest entry real).
    coordinates
        Names of the free coordinates (rows of ``mode_shapes``).
    dominant
        Label per mode: the coordinate with the largest kinetic-energy share
        (:func:`~gimbalsym.numeric.modal.mode_labels`; the largest mode-shape entry when
        no mass matrix is given).
    """

    eigenvalues: np.ndarray
    natural_frequencies_hz: np.ndarray
    damped_frequencies_hz: np.ndarray
    damping_ratios: np.ndarray
    mode_shapes: np.ndarray
    coordinates: tuple[str, ...]
    dominant: tuple[str, ...]

    @property
    def stable(self) -> bool:
        """True when every eigenvalue has a negative real part (asymptotic stability)."""
        return bool(np.all(self.eigenvalues.real < 0))


def modes(A: np.ndarray, coordinates: Sequence[str],
          mass_matrix: np.ndarray | None = None) -> Modes:
    """Modal decomposition of a first-order system matrix ``A`` with states ``[q, qd]``.

    Parameters
    ----------
    A
        ``(2n, 2n)`` system matrix [1/s blocks].
    coordinates
        ``n`` coordinate names.
    mass_matrix
        ``(n, n)`` mass matrix [SI] weighting the labels (kinetic energy); ``None``:
        the identity (largest mode-shape entry).
    """
    A = np.asarray(A, dtype=float)
    n = len(coordinates)
    if A.shape != (2 * n, 2 * n):
        raise ValueError(f"A must have shape {(2 * n, 2 * n)}, got {A.shape}")
    lam, vec = np.linalg.eig(A)
    scale = max(1.0, float(np.abs(lam).max(initial=0.0)))
    keep = lam.imag >= -1e-12 * scale
    # Drop the conjugate partner of each complex pair (keep Im > 0) but keep real ones.
    lam, vec = lam[keep], vec[:, keep]
    order = np.lexsort((lam.real, np.abs(lam)))
    lam, vec = lam[order], vec[:n, order]
    shapes = np.empty_like(vec)
    for k in range(vec.shape[1]):
        v = vec[:, k]
        i = int(np.argmax(np.abs(v)))
        shapes[:, k] = v / v[i] if abs(v[i]) > 0 else v
    dominant = mode_labels(shapes, tuple(coordinates), mass_matrix)
    wn = np.abs(lam)
    with np.errstate(invalid="ignore", divide="ignore"):
        zeta = np.where(wn > 0, -lam.real / np.where(wn > 0, wn, 1.0), 0.0)
    lam.setflags(write=False)
    shapes.setflags(write=False)
    return Modes(
        eigenvalues=lam,
        natural_frequencies_hz=_readonly(wn / (2 * np.pi)),
        damped_frequencies_hz=_readonly(np.abs(lam.imag) / (2 * np.pi)),
        damping_ratios=_readonly(zeta),
        mode_shapes=shapes,
        coordinates=tuple(coordinates),
        dominant=tuple(dominant),
    )
