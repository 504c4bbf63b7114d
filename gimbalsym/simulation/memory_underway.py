r"""The radiation memory of a ship under way (Cummins with the STF speed terms).

With the Salvesen-Tuck-Faltinsen speed terms (:func:`gimbalsym.ship.stf.stf_coefficients`)
the radiation impedance at speed ``U`` is the zero-speed one plus exact transforms of
zero-speed kernels.  With ``H(ω) = B(ω) + iω(A(ω) - A∞)`` (the Fourier transform of the
kernel, :meth:`RadiationMemory.frequency_response`) and ``Z = -ω² A + iω B`` the radiation
impedance, heave-pitch::

    ΔZ35 = +U H⁰33(ω) + iω U A33∞,         ΔZ53 = -U H⁰33(ω) - iω U A33∞,
    ΔZ55 = -U² H⁰33(ω) / (iω) - U² A33∞;

sway-roll-yaw (six-DOF data; the sign of the linear terms opposite, STF)::

    ΔZ26 = -U (H⁰22 + iω A22∞),   ΔZ62 = +U (H⁰22 + iω A22∞),
    ΔZ46 = -U (H⁰42 + iω A42∞),   ΔZ64 = +U (H⁰24 + iω A24∞),
    ΔZ66 = -U² H⁰22(ω) / (iω) - U² A22∞.

In general, for a source DOF ``s`` and its angle ``p`` with sign ``σ`` (heave-pitch +1,
sway-yaw -1) and the DOFs ``m`` coupled through the source's strips (``s`` itself; roll
for sway): ``ΔZ_mp = σ U (H⁰_ms + iω A∞_ms)``, ``ΔZ_pm = -σ U (H⁰_sm + iω A∞_sm)``,
``ΔZ_pp = -U² (H⁰_ss / (iω) + A∞_ss)``.  So in the time domain, besides the zero-speed
memory (fitted and made passive as at rest by
:func:`~gimbalsym.hydro.memory.radiation_memory`):

* an instantaneous antisymmetric damping ``B_mp∞ = σ U A∞_ms``, ``B_pm∞ = -σ U A∞_sm``
  (gyroscopic: no work);
* a restoring ``ΔC_pp = -U² A∞_ss``;
* the zero-speed kernel ``H⁰_ms`` driven by the **angle** ``q_p`` (force ``σ U`` on ``m``)
  and ``H⁰_sm`` driven by the **displacement** ``q_m`` (force ``-σ U`` on ``p``):
  a kernel applied to a displacement is ``iω H / (iω)``, the same realisation with its
  input changed, no fit;
* ``-U² H⁰_ss/(iω)`` on ``p``: with the realisation ``H = c (iω - a)⁻¹ b``,
  ``H/(iω) = c a⁻¹ (iω - a)⁻¹ b + H(0)/(iω)``: the states driven by the angle with the
  output ``c a⁻¹``; the integrator term ``H(0)/(iω)`` is dropped (the data's
  ``B_ss(0) = 0``; the realised ``|H(0)|`` relative to its peak is reported as
  :attr:`UnderwayMemory.dropped_integrator`).

A zero-speed pair the memory neglects (no damping, e.g. the analytic source's ``b24 = 0``)
drives nothing; its ``A∞`` terms stay.  Surge has no STF terms.

The zero-speed data are recovered from the data under way by inverting the STF terms
(:func:`~gimbalsym.ship.stf.stf_increments`: they read only entries the speed leaves
alone), and the data are refused unless the recovered couplings the speed touches are
symmetric, as zero-speed coefficients are (``|X_jk - X_kj| <= 1e-3 sqrt(X_jj X_kk)`` for
35, 26, 46): Capytaine's forward-speed coefficients break that structure (Timman-Newman
residual 0.76-0.96 in heave-pitch, docs/under_way.md) and get no memory.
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
from ..hydro.dof_sets import _numbers
from ..hydro.memory import RadiationMemory, radiation_memory
from ..hydro.modal_form import modal_matrices, modal_realisation
from ..hydro.radiation import KernelRealisation
from ..ship.stf import stf_increments

__all__ = ["SpeedChannel", "UnderwayMemory", "underway_memory", "zero_speed_data"]

#: Largest |X_jk - X_kj| of the recovered zero-speed data relative to sqrt(X_jj X_kk) [-].
_STRUCTURE_TOL = 1e-3
#: (source, angle, sign, DOFs coupled through the source's strips besides itself) of STF.
_SPEED_BLOCKS = (("heave", "pitch", 1.0, ()), ("sway", "yaw", -1.0, ("roll",)))
_SYMBOL = {"surge": "x", "sway": "y", "heave": "z", "roll": "phi", "pitch": "theta",
           "yaw": "psi"}


def zero_speed_data(hydro: ShipHydrodynamics) -> ShipHydrodynamics:
    """The zero-speed coefficients behind STF data under way (module docstring), on the
    same grid (as zero-speed frequencies); ``InputError`` when the data are not STF's."""
    dofs = tuple(hydro.dofs)
    A, B = np.array(hydro.added_mass), np.array(hydro.damping)
    dA, dB = stf_increments(A, B, omega_e=hydro.omega, speed=float(hydro.speed), dofs=dofs)
    A, B = A - dA, B - dB
    # at rest A and B are symmetric (reciprocity); STF's speed terms are what breaks it
    err = 0.0
    for s, p, _, extra in _SPEED_BLOCKS:
        if p not in dofs:
            continue
        j = dofs.index(p)
        for m in (s, *extra):
            if m not in dofs:
                continue
            i = dofs.index(m)
            for M in (A, B):
                scale = math.sqrt(float(np.max(np.abs(M[:, i, i])) * np.max(np.abs(M[:, j, j]))))
                err = max(err, float(np.max(np.abs(M[:, i, j] - M[:, j, i])))
                          / max(scale, 1e-300))
    if err > _STRUCTURE_TOL:
        raise InputError(f"source = {hydro.source!r} has no Salvesen-Tuck-Faltinsen speed "
                         f"structure (mismatch {err:.2g}); the radiation memory under way "
                         "needs STF data (from_capytaine or from_analytic with "
                         "speed_terms='stf')")
    return replace(hydro, added_mass=A, damping=B, speed=0.0, source=f"{hydro.source}@U=0")


@dataclass(frozen=True)
class SpeedChannel:
    """One copy of a zero-speed realisation in the speed memory (module docstring).

    Attributes
    ----------
    realisation
        The zero-speed kernel ``H⁰`` of ``pair`` (``a, b, c``).
    pair
        Its ``(row, column)`` in the data's DOFs.
    drive
        The DOF whose displacement drives the copy (matrix index).
    outputs
        ``(row, gain, integrated)``: the force on ``row`` is ``gain c z``
        (``integrated``: ``gain c a⁻¹ z``, the ``H/(iω)`` part).
    """

    realisation: KernelRealisation
    pair: tuple[int, int]
    drive: int
    outputs: tuple[tuple[int, float, bool], ...]

    @property
    def order(self) -> int:
        return self.realisation.order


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
        ``max |H⁰_ss(0)| / max |H⁰_ss|`` of the realisations the ``H/(iω)`` terms use [-]
        (the neglected ``H(0)/(iω)``).
    channels
        The speed copies of zero-speed realisations, in state order.
    """

    memory: RadiationMemory
    hydrodynamics: ShipHydrodynamics
    speed: float
    dropped_integrator: float
    channels: tuple[SpeedChannel, ...] = ()

    @property
    def dofs(self) -> tuple[str, ...]:
        return tuple(self.hydrodynamics.dofs)

    @property
    def n_dof(self) -> int:
        return len(self.dofs)

    @property
    def heave(self) -> Any:
        """The zero-speed heave realisation (``a, b, c``)."""
        h = self.dofs.index("heave")
        return next(p.realisation for p in self.memory.pairs if p.pair == (h, h))

    @property
    def added_mass_inf(self) -> NDArray[np.float64]:
        return self.memory.added_mass_inf

    def _blocks(self):
        """``(i_s, i_p, sign, [i_m ...])`` of the STF blocks present in the data."""
        d = self.dofs
        for s, p, sign, extra in _SPEED_BLOCKS:
            if s in d and p in d:
                yield d.index(s), d.index(p), sign, [d.index(m) for m in (s, *extra) if m in d]

    @property
    def instantaneous_damping(self) -> NDArray[np.float64]:
        """``B_v + B∞(U)`` (k×k) [kg/s ...]: the viscous damping and ``±U A∞``."""
        b = np.array(self.memory.viscous_damping)
        a = self.added_mass_inf
        for i, j, sign, ms in self._blocks():
            for m in ms:
                b[m, j] += sign * self.speed * float(a[m, i])
                b[j, m] -= sign * self.speed * float(a[i, m])
        return b

    @property
    def restoring_increment(self) -> NDArray[np.float64]:
        """``ΔC(U)`` (k×k): ``ΔC_pp = -U² A∞_ss`` (``C55``; ``C66`` in six DOFs)
        [N*m/rad], applied with the memory forces (so a caller's ``c55`` stays the
        hydrostatic one)."""
        c = np.zeros((self.n_dof, self.n_dof))
        for i, j, _, _ in self._blocks():
            c[j, j] = -self.speed**2 * float(self.added_mass_inf[i, i])
        return c

    @property
    def order(self) -> int:
        return self.memory.order + sum(ch.order for ch in self.channels)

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
        names, numbers = [], _numbers(self.dofs)
        for ch in self.channels:
            tag = numbers[ch.pair[0]] + numbers[ch.pair[1]]
            names += [f"mu{tag}_{_SYMBOL[self.dofs[ch.drive]]}_{k}" for k in range(ch.order)]
        return self.memory.state_names + tuple(names)

    def matrices(self) -> tuple[NDArray, NDArray, NDArray]:
        """``(A_r, B_r, C_r)``: ``ż = A_r z + B_r [q̇; q]``, ``μ = C_r z`` (``(n, 2k)``
        input over the ship velocities then displacements, the data's DOFs)."""

        a0, b0, c0 = modal_matrices(self.memory)
        k = self.n_dof
        n0 = a0.shape[0]
        n = n0 + sum(ch.order for ch in self.channels)
        A, B, C = np.zeros((n, n)), np.zeros((n, 2 * k)), np.zeros((k, n))
        A[:n0, :n0], B[:n0, :k], C[:, :n0] = a0, b0, c0
        s = n0
        for ch in self.channels:
            h, sl = ch.realisation, slice(s, s + ch.order)
            # modal form as the zero-speed part (a similarity: c a^-1 -> gamma Lambda^-1)
            a, b, c, _ = modal_realisation(h.a, h.b, h.c, self.hydrodynamics.omega)
            A[sl, sl] = a
            B[sl, k + ch.drive] = b  # driven by a displacement
            for row, gain, integrated in ch.outputs:
                C[row, sl] += gain * (np.linalg.solve(a.T, c) if integrated else c)
            s += ch.order
        return A, B, C

    def impedance(self, omega: ArrayLike) -> NDArray[np.complex128]:
        """``-ω²(M + A∞) + iω B_inst + C + ΔC + (memory forces per displacement)`` of the
        realised model, ``(n_ω, k, k)``, at frequencies ``omega`` [rad/s]."""
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        A, B, C = self.matrices()
        k = self.n_dof
        eye = np.eye(A.shape[0])
        out = np.empty((w.size, k, k), dtype=complex)
        h = self.hydrodynamics
        for n, x in enumerate(w):  # a handful of check frequencies, not time steps
            g = C @ np.linalg.solve(1j * x * eye - A, B)  # force per [velocity; displacement]
            mem = 1j * x * g[:, :k] + g[:, k:]
            out[n] = (-(x * x) * (h.inertia + self.added_mass_inf)
                      + 1j * x * self.instantaneous_damping + h.restoring
                      + self.restoring_increment + mem)
        return out


def _channels(mem: RadiationMemory, dofs: tuple[str, ...], u: float
              ) -> tuple[tuple[SpeedChannel, ...], list[KernelRealisation]]:
    """The speed copies (module docstring) and the realisations used with ``1/(iω)``."""
    real = {p.pair: p.realisation for p in mem.pairs}
    out, integrated = [], []
    for s, p, sign, extra in _SPEED_BLOCKS:
        if s not in dofs or p not in dofs:
            continue
        i, j = dofs.index(s), dofs.index(p)
        if (i, i) not in real:
            raise InputError(f"the zero-speed data have no {s} radiation damping; the memory "
                             f"under way needs the {s} kernel")
        ms = [dofs.index(m) for m in (s, *extra) if m in dofs]
        # driven by the angle: force sigma U on m (and -U^2 c a^-1 on p from H_ss)
        for m in ms:
            if (m, i) in real:
                outs = [(m, sign * u, False)] + ([(j, -u * u, True)] if m == i else [])
                out.append(SpeedChannel(real[(m, i)], (m, i), j, tuple(outs)))
        # driven by the displacement of m: force -sigma U on p
        for m in ms:
            if (i, m) in real:
                out.append(SpeedChannel(real[(i, m)], (i, m), m, ((j, -sign * u, False),)))
        integrated.append(real[(i, i)])
    return tuple(out), integrated


def underway_memory(hydro: ShipHydrodynamics, **options: Any) -> UnderwayMemory:
    """The :class:`UnderwayMemory` of STF data under way, in the data's DOFs (heave-roll-
    pitch or any set up to all six); ``options`` go to
    :func:`~gimbalsym.hydro.memory.radiation_memory` (viscous damping, tolerances ...)."""
    if not isinstance(hydro, ShipHydrodynamics):
        raise InputError(f"hydro must be a ShipHydrodynamics, got {type(hydro).__name__}")
    if hydro.speed == 0.0:
        raise InputError("speed = 0 m/s is out of range for underway_memory; valid range "
                         "(0, inf) m/s (at rest use radiation_memory)")
    zero = zero_speed_data(hydro)
    mem = radiation_memory(zero, **options)
    channels, integrated = _channels(mem, tuple(hydro.dofs), float(hydro.speed))
    dropped = 0.0
    for h in integrated:
        peak = float(np.max(np.abs(h.frequency_response(zero.omega))))
        dropped = max(dropped, abs(complex(h.frequency_response([0.0])[0])) / max(peak, 1e-300))
    return UnderwayMemory(memory=mem, hydrodynamics=hydro, speed=float(hydro.speed),
                          dropped_integrator=dropped, channels=channels)
