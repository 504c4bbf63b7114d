r"""The radiation memory of a ship under way (Cummins with the STF speed terms).

With the Salvesen-Tuck-Faltinsen speed terms (:func:`gimbalsym.ship.stf.stf_coefficients`)
the heave-pitch radiation impedance at speed ``U`` is the zero-speed one plus exact
transforms of the zero-speed heave kernel.  With ``H(ω) = B(ω) + iω(A(ω) - A∞)`` (the
Fourier transform of the kernel, :meth:`RadiationMemory.frequency_response`) and
``Z = -ω² A + iω B`` the radiation impedance::

    ΔZ35 = +U H⁰33(ω) + iω U A33∞,         ΔZ53 = -U H⁰33(ω) - iω U A33∞,
    ΔZ55 = -U² H⁰33(ω) / (iω) - U² A33∞.

So in the time domain, besides the zero-speed memory (fitted and made passive as at rest
by :func:`~gimbalsym.hydro.memory.radiation_memory`):

* an instantaneous antisymmetric damping ``B35∞ = -B53∞ = U A33∞`` (gyroscopic: no work);
* a restoring ``ΔC55 = -U² A33∞``;
* the heave kernel driven by the pitch **angle** (force ``+U`` on heave) and by the heave
  **displacement** (force ``-U`` on pitch): ``H⁰33`` applied to a displacement is
  ``iω H⁰33 / (iω)``, the same realisation with its input changed, no fit;
* ``-U² H⁰33/(iω)`` on pitch: with the realisation ``H = c (iω - a)⁻¹ b``,
  ``H/(iω) = c a⁻¹ (iω - a)⁻¹ b + H(0)/(iω)``: the states driven by the pitch angle
  with the output ``c a⁻¹``; the integrator term ``H(0)/(iω)`` is dropped (the data's
  ``B33(0) = 0``; the realised ``|H(0)|`` relative to its peak is reported as
  :attr:`UnderwayMemory.dropped_integrator`).

The zero-speed data are recovered from the data under way by inverting the STF terms,
and the data are refused unless the recovered heave-pitch couplings are symmetric, as
zero-speed coefficients are (``|X35 - X53| <= 1e-3 sqrt(X33 X55)``): Capytaine's
forward-speed coefficients break that structure (Timman-Newman residual 0.76-0.96,
docs/under_way.md) and get no memory.
The speed terms are not passive (the steady flow is an energy reservoir); their work is
the ``speed`` part of the energy audit (:mod:`.speed_audit`), not a fitting error.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InputError
from ..hydro.coefficients import ShipHydrodynamics
from ..hydro.memory import RadiationMemory, radiation_memory
from ..hydro.modal_form import modal_matrices

__all__ = ["UnderwayMemory", "underway_memory", "zero_speed_data"]

_H, _P = 0, 2  # heave, pitch (matrix order heave, roll, pitch)
#: Largest |X35 - X53| of the recovered zero-speed data relative to sqrt(X33 X55) [-].
_STRUCTURE_TOL = 1e-3


def zero_speed_data(hydro: ShipHydrodynamics) -> ShipHydrodynamics:
    """The zero-speed coefficients behind STF data under way (module docstring), on the
    same grid (as zero-speed frequencies); ``InputError`` when the data are not STF's."""
    u, w = float(hydro.speed), np.asarray(hydro.omega, dtype=float)
    A, B = np.array(hydro.added_mass), np.array(hydro.damping)
    a33, b33 = A[:, _H, _H], B[:, _H, _H]
    r = u / w**2
    A[:, _H, _P] += r * b33
    A[:, _P, _H] -= r * b33
    B[:, _H, _P] -= u * a33
    B[:, _P, _H] += u * a33
    A[:, _P, _P] -= u * r * a33
    B[:, _P, _P] -= u * r * b33
    # at rest A and B are symmetric (reciprocity); STF's speed terms are what breaks it
    err = 0.0
    for M in (A, B):
        scale = math.sqrt(float(np.max(np.abs(M[:, _H, _H])) * np.max(np.abs(M[:, _P, _P]))))
        err = max(err, float(np.max(np.abs(M[:, _H, _P] - M[:, _P, _H]))) / max(scale, 1e-300))
    if err > _STRUCTURE_TOL:
        raise InputError(f"source = {hydro.source!r} has no Salvesen-Tuck-Faltinsen speed "
                         f"structure (mismatch {err:.2g}); the radiation memory under way "
                         "needs STF data (from_capytaine or from_analytic with "
                         "speed_terms='stf')")
    return replace(hydro, added_mass=A, damping=B, speed=0.0, source=f"{hydro.source}@U=0")


@dataclass(frozen=True)
class UnderwayMemory:
    """Radiation memory at speed ``U`` (module docstring).

    Attributes
    ----------
    memory
        The zero-speed :class:`~gimbalsym.hydro.memory.RadiationMemory` (passive).
    hydrodynamics
        The data under way it stands for.
    speed
        ``U`` [m/s].
    dropped_integrator
        ``|H⁰33(0)| / max |H⁰33|`` of the realisation [-] (the neglected ``H(0)/(iω)``).
    """

    memory: RadiationMemory
    hydrodynamics: ShipHydrodynamics
    speed: float
    dropped_integrator: float

    @property
    def heave(self) -> Any:
        """The zero-speed heave realisation (``a, b, c``)."""
        return next(p.realisation for p in self.memory.pairs if p.pair == (_H, _H))

    @property
    def added_mass_inf(self) -> NDArray[np.float64]:
        return self.memory.added_mass_inf

    @property
    def instantaneous_damping(self) -> NDArray[np.float64]:
        """``B_v + B∞(U)`` (3×3) [kg/s ...]: the viscous damping and ``±U A33∞``."""
        b = np.array(self.memory.viscous_damping)
        a33 = float(self.added_mass_inf[_H, _H])
        b[_H, _P] += self.speed * a33
        b[_P, _H] -= self.speed * a33
        return b

    @property
    def restoring_increment(self) -> NDArray[np.float64]:
        """``ΔC(U)`` (3×3): ``ΔC55 = -U² A33∞`` [N*m/rad], applied with the memory
        forces (so a caller's ``c55`` stays the hydrostatic one)."""
        c = np.zeros((3, 3))
        c[_P, _P] = -self.speed**2 * float(self.added_mass_inf[_H, _H])
        return c

    @property
    def order(self) -> int:
        return self.memory.order + 2 * self.heave.order

    @property
    def pairs(self) -> Any:
        """The zero-speed memory's fitted pairs: the speed parts are exact transforms of
        them (no fit of their own), so their fit errors are the memory's."""
        return self.memory.pairs

    def response_error(self) -> float:
        """The zero-speed realisation's response error against the zero-speed data
        (:meth:`~gimbalsym.hydro.memory.RadiationMemory.response_error`), or the dropped
        integrator ``H(0)/(iω)`` of the speed parts if larger [-]: what the harvest's trust
        rule reads (``harvest.nonlinear_matrix.memory_trust``)."""
        return max(self.memory.response_error(), self.dropped_integrator)

    @property
    def state_names(self) -> tuple[str, ...]:
        n = self.heave.order
        return (self.memory.state_names + tuple(f"mu33_theta_{k}" for k in range(n))
                + tuple(f"mu33_z_{k}" for k in range(n)))

    def matrices(self) -> tuple[NDArray, NDArray, NDArray]:
        """``(A_r, B_r, C_r)``: ``ż = A_r z + B_r [q̇; q]``, ``μ = C_r z`` (``(n, 6)``
        input over the ship velocities then displacements, heave-roll-pitch)."""

        a0, b0, c0 = modal_matrices(self.memory)
        h = self.heave
        n0, n = a0.shape[0], h.order
        A = np.zeros((n0 + 2 * n, n0 + 2 * n))
        B = np.zeros((n0 + 2 * n, 6))
        C = np.zeros((3, n0 + 2 * n))
        A[:n0, :n0], B[:n0, :3], C[:, :n0] = a0, b0, c0
        th, zz = slice(n0, n0 + n), slice(n0 + n, n0 + 2 * n)
        A[th, th] = A[zz, zz] = h.a
        B[th, 3 + _P] = h.b  # driven by the pitch angle
        B[zz, 3 + _H] = h.b  # driven by the heave displacement
        U = self.speed
        C[_H, th] = U * h.c
        C[_P, th] = -U * U * np.linalg.solve(h.a.T, h.c)  # c a^-1 as a row
        C[_P, zz] = -U * h.c
        return A, B, C

    def impedance(self, omega: ArrayLike) -> NDArray[np.complex128]:
        """``-ω²(M + A∞) + iω B_inst + C + ΔC + (memory forces per displacement)`` of the
        realised model, ``(n_ω, 3, 3)``, at frequencies ``omega`` [rad/s]."""
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        A, B, C = self.matrices()
        eye = np.eye(A.shape[0])
        out = np.empty((w.size, 3, 3), dtype=complex)
        h = self.hydrodynamics
        for k, x in enumerate(w):  # a handful of check frequencies, not time steps
            g = C @ np.linalg.solve(1j * x * eye - A, B)  # force per [velocity; displacement]
            mem = 1j * x * g[:, :3] + g[:, 3:]
            out[k] = (-(x * x) * (h.inertia + self.added_mass_inf)
                      + 1j * x * self.instantaneous_damping + h.restoring
                      + self.restoring_increment + mem)
        return out


def underway_memory(hydro: ShipHydrodynamics, **options: Any) -> UnderwayMemory:
    """The :class:`UnderwayMemory` of STF data under way; ``options`` go to
    :func:`~gimbalsym.hydro.memory.radiation_memory` (viscous damping, tolerances ...)."""
    if not isinstance(hydro, ShipHydrodynamics):
        raise InputError(f"hydro must be a ShipHydrodynamics, got {type(hydro).__name__}")
    if hydro.speed == 0.0:
        raise InputError("speed = 0 m/s is out of range for underway_memory; valid range "
                         "(0, inf) m/s (at rest use radiation_memory)")
    zero = zero_speed_data(hydro)
    mem = radiation_memory(zero, **options)
    if not any(p.pair == (_H, _H) for p in mem.pairs):
        raise InputError("the zero-speed data have no heave radiation damping; the memory "
                         "under way needs the heave kernel")
    h = next(p.realisation for p in mem.pairs if p.pair == (_H, _H))
    peak = float(np.max(np.abs(h.frequency_response(zero.omega))))
    h0 = abs(complex(h.frequency_response([0.0])[0]))
    return UnderwayMemory(memory=mem, hydrodynamics=hydro, speed=float(hydro.speed),
                          dropped_integrator=h0 / max(peak, 1e-300))
