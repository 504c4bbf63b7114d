"""RK4 stability of a fixed step: the linearised dynamics against RK4's stability region.

Every fixed-step path (:func:`~.integrators.simulate_batch` - the Chapter 5 campaign and
the Chapter 6 grid -, :func:`~.sampled_rk4.simulate_tabulated` and its segmented form -
the Cummins runs of ``sea-simulate``, ``power-matrix --time-domain``, ``harvest`` - with
either scheme) calls :func:`check_rk4_step` before any work.  It linearises the whole
right-hand side (:attr:`~.system.System.rhs`: the model with its PTO and viscous
damping, generators, hydrostatics and, for a Cummins model, the radiation-memory states)
at the run's initial state with the excitation at rest, and refuses a step ``h`` for
which an eigenvalue ``lambda`` of that Jacobian has ``|R(h lambda)| > 1`` with a margin,
``R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24`` (RK4's amplification; on the negative real
axis the region ends at ``h lambda = -2.785``).  Such a run grows without bound or - a
damping mode being stiff - returns numbers that are not the model's (a PTO damping of
28.5 N m s/rad at 0.01 s: 1534 W where the linear answer is 5e-5 W).

The smoothed Coulomb friction ``tau_c tanh(qd / w)`` is left out of the linearisation
(its ``tau_c_<joint>`` parameters set to zero): its slope ``tau_c / (w I)`` is the
stiffness only inside the friction band ``|qd| < w``, where the torque is bounded and
the motion cannot run away; the ``"rk4-coulomb"`` scheme steps that band with implicit
stick-stable stages, and classical RK4's chatter there is what the step-doubling
accuracy estimate (:mod:`.trust`) catches.  A step inside the region but with a barely
damped fast mode is judged by that estimate too.
"""

from __future__ import annotations

from collections.abc import Iterable

import casadi as ca
import numpy as np

from ..errors import InputError, ModelEvaluationError
from .system import System

STABILITY_MARGIN = 0.95
"""A step is accepted up to this fraction of the largest RK4-stable step of the
linearised dynamics (the Jacobian at rest moves along a run with the pendulum's swing
and the ship's motion: the slack keeps a step at the edge of the region out)."""


def rk4_amplification(z: np.ndarray) -> np.ndarray:
    """``|R(z)|``, RK4's amplification of ``y' = lambda y`` over one step, ``z = h lambda``."""
    z = np.asarray(z, dtype=complex)
    return np.abs(1.0 + z + z**2 / 2.0 + z**3 / 6.0 + z**4 / 24.0)


def stable_steps(eigenvalues: np.ndarray) -> np.ndarray:
    """Largest ``h`` [s] with ``|R(h lambda)| <= 1``, per eigenvalue [1/s] (``inf`` where
    none limits it: zero or purely growing modes, which no step makes stable).

    The region of RK4 is star-shaped from the origin along every ray into the left half
    plane that it meets, so each eigenvalue's limit is one bisection on its ray (all
    eigenvalues bisected together: 60 halvings of ``[0, 8 / |lambda|]``).
    """
    v = np.asarray(eigenvalues, dtype=complex).ravel()
    mag = np.abs(v)
    # a rigid-body or growing mode of the model itself: no step limits it
    limited = (mag > 0.0) & ~(v.real > 1e-9 * mag)
    v = np.where(limited, np.minimum(v.real, 0.0) + 1j * v.imag, -1.0)  # round-off off
    mag = np.abs(v)  # the imaginary axis, and a placeholder where nothing limits
    lo, hi = np.zeros(v.size), 8.0 / mag  # |z| = 8 is outside the region on every ray
    limited &= rk4_amplification(v * hi) > 1.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        inside = rk4_amplification(v * mid) <= 1.0
        lo, hi = np.where(inside, mid, lo), np.where(inside, hi, mid)
    return np.where(limited, lo, np.inf)


def largest_stable_step(eigenvalues: np.ndarray) -> float:
    """Largest ``h`` [s] with ``|R(h lambda)| <= 1`` for every eigenvalue [1/s] (``inf``
    when none limits it): the smallest of :func:`stable_steps`."""
    return float(np.min(stable_steps(eigenvalues), initial=np.inf))


def _coulomb_free(system: System, p: np.ndarray) -> np.ndarray:
    """``p`` with every ``tau_c_<coordinate>`` set to zero (module docstring)."""
    q = np.array(p, dtype=float)
    names = list(system.model.parameters)
    for c in system.model.coordinates:
        if f"tau_c_{c}" in names:
            q[names.index(f"tau_c_{c}")] = 0.0
    return q


def _jacobian(system: System) -> ca.Function:
    """``(z, channels, p) -> d zdot / d z`` of the system's right-hand side (cached)."""
    cache = system.__dict__.setdefault("_stability_jacobian", {})
    if "f" not in cache:
        z = ca.SX.sym("z", system.n_z)
        ch = ca.SX.sym("channels", len(system.channels))
        p = ca.SX.sym("p", system.model.n_p)
        A = ca.jacobian(system.rhs(z, ch, p), z)
        cache["f"] = ca.Function("stability_jacobian", [z, ch, p], [A])
    return cache["f"]


def linear_eigenvalues(system: System, p: np.ndarray, z0: np.ndarray | None = None
                       ) -> np.ndarray:
    """Eigenvalues [1/s] of the system's Jacobian at ``z0`` (default rest), the excitation
    at rest and the Coulomb friction left out (module docstring); empty when the
    Jacobian is not finite there or ``z0`` is a singular state (the integrators' and
    trust checks' diagnosis names that, not a step limit)."""

    z = system.initial_state(None) if z0 is None else np.asarray(z0, dtype=float)
    m = system.model
    try:
        m.check_state(z[:m.n_x], np.zeros(m.n_u), p)
    except ModelEvaluationError:
        return np.zeros(0, dtype=complex)
    A = np.asarray(_jacobian(system)(z, np.zeros(len(system.channels)),
                                     _coulomb_free(system, p)), dtype=float)
    if not np.all(np.isfinite(A)):
        return np.zeros(0, dtype=complex)
    return np.linalg.eigvals(A)


def _source(system: System, lam: complex, p: np.ndarray, z0: np.ndarray | None) -> str:
    """Which state the mode of ``lam`` lives in (its eigenvector's largest entry)."""
    z = system.initial_state(None) if z0 is None else np.asarray(z0, dtype=float)
    A = np.asarray(_jacobian(system)(z, np.zeros(len(system.channels)),
                                     _coulomb_free(system, p)), dtype=float)
    w, V = np.linalg.eig(A)
    k = int(np.argmin(np.abs(w - lam)))
    i = int(np.argmax(np.abs(V[:, k])))
    m = system.model
    if i >= m.n_x:
        return "an energy integral"
    if i >= 2 * m.n_q and getattr(m, "memory_states", ()):
        return "the radiation memory"
    return f"the {m.states[i]} mode"


def check_rk4_step(system: System, h: float, parameters: Iterable[np.ndarray] | np.ndarray,
                   z0: np.ndarray | None = None) -> float:
    """Refuse an RK4 step ``h`` [s] beyond :data:`STABILITY_MARGIN` of the largest stable
    step of the linearised dynamics (module docstring) for any of the parameter vectors.

    Parameters
    ----------
    system
        The simulated system.
    h
        Internal RK4 step ``dt / substeps`` [s].
    parameters
        One parameter vector or an ``(n_p, n_runs)`` matrix (each distinct column checked).
    z0
        The runs' initial augmented state (default rest).

    Returns
    -------
    float
        The largest accepted step [s] (``STABILITY_MARGIN`` x the stable limit; ``inf``
        when nothing limits it).

    Raises
    ------
    InputError
        ``h`` beyond it: one line naming the step, the limiting eigenvalue and where it
        lives, and the valid range.
    """
    P = np.asarray(parameters, dtype=float)
    cols = [P] if P.ndim == 1 else [P[:, j] for j in range(P.shape[1])]
    seen: set[bytes] = set()
    modes: list[tuple[complex, np.ndarray]] = []  # (eigenvalue, its parameter vector)
    for p in cols:
        key = p.tobytes()
        if key not in seen:
            seen.add(key)
            modes += [(complex(v), p) for v in linear_eigenvalues(system, p, z0)]
    steps = stable_steps(np.array([v for v, _ in modes], dtype=complex))
    limit, worst, worst_p = np.inf, 0j, None
    for (v, p), step in zip(modes, steps, strict=True):
        if step < limit:  # the first of equal limits names the mode
            limit, worst, worst_p = float(step), v, p
    accepted = STABILITY_MARGIN * limit
    if h > accepted * (1.0 + 1e-12):
        where = _source(system, worst, worst_p, z0)
        raise InputError(
            f"RK4 step dt / substeps = {h:g} s is beyond the stability limit of the "
            f"linearised dynamics (eigenvalue {worst.real:.4g}{worst.imag:+.4g}j 1/s, "
            f"|lambda| = {abs(worst):.4g} rad/s, in {where}; stable up to {limit:.4g} s); "
            f"valid range (0, {accepted:.4g}] s: raise substeps or lower dt")
    return float(accepted)
