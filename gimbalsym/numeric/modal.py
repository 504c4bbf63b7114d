"""Small-angle natural frequencies from the generated Jacobians, and the one rule that
names a mode.

Labelling (:func:`mode_labels`, used by ``gimbalsym show``, :meth:`LinearModel.modes
<gimbalsym.linear.linearise.LinearModel.modes>` and :func:`~gimbalsym.linear.ship_modes.
ship_modes`): a mode is named after the coordinate carrying the largest share of its
kinetic energy, ``|Re(conj(v_i) (M_s v)_i)|`` with ``M_s`` the symmetric part of the mass
matrix at the operating point (:func:`energy_fractions`).  Unlike the largest mode-shape
entry it does not compare metres with radians, and it names the ship's roll mode of
``ship_full_gimbal`` "phi_s" although its pendulum entry is larger (the pendulum hangs
nearly still in space while the ship rolls under it: ``phi_p ~ -1.1 phi_s``).  Without a
mass matrix (a bare system matrix) ``M = I`` - the largest entry.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from ..roles import model_roles
from .model import NumericModel


def energy_fractions(mass_matrix: np.ndarray | None, shapes: np.ndarray) -> np.ndarray:
    """Kinetic-energy share of each coordinate (rows) in each mode (columns) [-].

    ``|Re(conj(v_i) (M_s v)_i)|`` normalised per column, ``M_s = (M + M^T) / 2``
    (``None``: the identity).
    """
    V = np.asarray(shapes)
    M = np.eye(V.shape[0]) if mass_matrix is None else np.asarray(mass_matrix, dtype=float)
    M = 0.5 * (M + M.T)
    e = np.abs(np.real(np.conj(V) * (M @ V)))
    return e / np.maximum(e.sum(axis=0, keepdims=True), 1e-300)


def mode_labels(shapes: np.ndarray, coordinates: tuple[str, ...] | list[str],
                mass_matrix: np.ndarray | None = None) -> tuple[str, ...]:
    """Per mode (column of ``shapes``), the coordinate with the largest kinetic-energy
    share (module docstring): the one labelling rule of every modal result."""
    e = energy_fractions(mass_matrix, shapes)
    return tuple(coordinates[int(np.argmax(e[:, k]))] for k in range(e.shape[1]))


@dataclass(frozen=True)
class NaturalFrequencies:
    """Undamped natural frequencies about an equilibrium: ``sqrt(eig(M^-1 K)) / (2 pi)``
    with every damping and friction term switched off.

    Attributes
    ----------
    coordinates
        Label of each mode (:func:`mode_labels`: largest kinetic-energy share); two
        modes can carry the same label.
    frequencies_hz
        Natural frequencies [Hz], ascending.
    mode_shapes
        Columns: mode shapes in coordinates ``q`` (unit max-norm).
    """

    coordinates: tuple[str, ...]
    frequencies_hz: np.ndarray
    mode_shapes: np.ndarray


def natural_frequencies(
    model: NumericModel,
    *,
    q0: np.ndarray | None = None,
    parameters: Mapping[str, float] | None = None,
) -> NaturalFrequencies:
    """Natural frequencies of the undamped, linearised model at ``q0`` (default 0).

    The mass-normalised stiffness ``M^-1 K = -d qdd/dq`` comes from ``jac_x`` (CasADi AD)
    at rest with zero inputs; frequencies are ``sqrt(eig(M^-1 K)) / (2 pi)``, one per
    coordinate, each labelled by :func:`mode_labels`.  Damping and friction are
    switched off (viscous, Coulomb and PTO coefficients set to zero) so that the
    Coulomb friction's sign function does not enter.
    """
    pv = dict(parameters or {})
    roles = model_roles(model)
    off = [n for f in roles.friction for n in f.parameters]
    off += [n for j in roles.pto for n in (j.damping, j.generators) if n is not None]
    for name in off:
        pv.setdefault(name, 0.0)
    p = model.parameter_vector(pv)
    n = model.n_q
    x0 = np.zeros(model.n_x)
    if q0 is not None:
        x0[:n] = np.asarray(q0, dtype=float).ravel()
    u0 = np.zeros(model.n_u)
    model.check_state(x0, u0, p)
    A = np.asarray(model.jac_x(x0, u0, p))
    K = -A[n:, :n]
    w2, vec = np.linalg.eig(K)
    if np.any(np.abs(w2.imag) > 1e-9 * np.abs(w2).max()) or np.any(w2.real <= 0):
        raise ValueError(f"the equilibrium q0={x0[:n]} is not stable (eigenvalues {w2})")
    order = np.argsort(w2.real)
    w2, vec = w2.real[order], vec.real[:, order]
    vec = vec / np.abs(vec).max(axis=0)
    M = np.asarray(model.mass_matrix(x0, u0, p), dtype=float)
    names = mode_labels(vec, model.coordinates, M)
    return NaturalFrequencies(names, np.sqrt(w2) / (2 * np.pi), vec)
