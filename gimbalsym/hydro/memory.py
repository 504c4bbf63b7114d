"""Radiation memory of a ship: one state-space realisation per DOF pair (Cummins).

From frequency-domain data (:class:`~gimbalsym.hydro.coefficients.ShipHydrodynamics`:
``A(ω)``, ``B(ω)`` in heave, roll, pitch) this module builds the memory term of Cummins'
equation::

    (M + A∞) q̈ + ∫_0^t K(t-τ) q̇(τ) dτ + B_v q̇ + C q = F_wave(t),
    K_ij(t) = (2/π) ∫ (B_ij(ω) - B_v,ij) cos(ω t) dω,

as ``ż = A_r z + B_r q̇``, ``μ = C_r z`` (``μ`` the vector of memory forces, one per DOF of
the data: heave-roll-pitch, or any DOF set of :mod:`~gimbalsym.hydro.dof_sets` up to all
six), so that the coupled models can carry ``z`` in their state vector
(:mod:`gimbalsym.simulation.cummins`).
``B_v`` is the viscous part of the damping (Table 6.3's roll damping), which is not
radiation and stays an instantaneous damping.

Per DOF pair ``ij`` with radiation damping (heave 33, roll 44, pitch 55 and the couplings
35, 53; in six DOFs every pair of :func:`memory_pairs`: the diagonal and the couplings of a
port-starboard symmetric hull, surge-heave-pitch and sway-roll-yaw; a pair whose damping
is below ``negligible`` of its diagonal scale is left out and reported):

1. the data-consistent kernel ``K_ij(t)`` (:func:`~gimbalsym.hydro.memory_fit.data_kernel`:
   ``B`` 0 at ω = 0, linear between the data, ``B_N (ω_N/ω)^4`` above the last frequency,
   integrated exactly);
2. Hankel-SVD (Kung / eigensystem) realisation of its samples,
   :func:`~gimbalsym.hydro.radiation.realisations` (the poles, deterministic: no ``logm``);
3. with those poles fixed, the residues by least squares on the same kernel on a 4x finer
   time grid (:func:`~gimbalsym.hydro.memory_fit.fit_residues`); the order is the lowest
   whose delivered (passive) realisation is within ``tolerance`` of the kernel.  ``A∞`` is
   the data's solved one (Capytaine ω = ∞, ``hydro.added_mass_inf``) or the given one, else
   fitted to the data's ``A(ω)`` (:func:`~gimbalsym.hydro.memory_fit.fit_added_mass_inf`);
   no poles are added above the data, so the damping there is the tail's and the realised
   ``A(ω) = A∞ + Im K̂/ω`` is the Kramers-Kronig one of the extended damping;
4. passivity (default): the residues are re-fitted subject to ``B_ii(ω) >= 0`` on a dense
   grid 1e-3 … 1e3 ω_N (and across every pole) and at ω → ∞
   (:mod:`gimbalsym.hydro.passivity`); then, for every
   block of DOFs coupled by a pair (heave-pitch through 35/53), the whole damping matrix
   ``sym Re K̂(ω)`` is made positive semidefinite by a joint re-fit of all the block's
   pairs (:mod:`gimbalsym.hydro.passivity_matrix`; a passive block is left as it is).
   One :class:`~gimbalsym.errors.PassivityCorrectionWarning` line names the corrected
   pairs / blocks and the fit errors before and after.

:class:`RadiationMemory` reports, per pair, the relative error of the realised
``B(ω)`` and ``A(ω) - A∞`` against the data (max over the data range, normalised by the
pair's max ``|K̂|``), stability (poles), passivity (the smallest eigenvalue of the
symmetric part of ``Re K̂(ω)`` over a fine grid, 3×3) and the data's Kramers–Kronig
consistency (``A(ω)`` against ``A∞ - (1/ω)∫K sin ωt dt``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.linalg import block_diag

from ..errors import InputError
from ..validation import check_integer, check_number
from .coefficients import DOFS, ShipHydrodynamics
from .dof_sets import _entry, _numbers, _pairs
from .memory_fit import (
    Refined,
    data_kernel,
    errors,
    fit_added_mass_inf,
    fit_residues,
    kernel_error,
    kramers_kronig,
    matrix_passive,
)
from .memory_report import block_name, matrix_report, notice_corrections, pair_report
from .passivity import PassivityResult, check_grid
from .passivity_matrix import MatrixPassivityResult
from .radiation import KernelRealisation, realisations

__all__ = ["FIT_FORMAT", "FIT_TRUST", "PAIRS", "PairMemory", "RadiationMemory", "memory_pairs",
           "radiation_memory"]

#: DOF pairs (row = force, column = motion; 0 heave, 1 roll, 2 pitch) that may carry memory.
PAIRS: tuple[tuple[int, int], ...] = ((0, 0), (1, 1), (2, 2), (0, 2), (2, 0))
FIT_FORMAT = 2
"""Version of the fitting method (part of :attr:`RadiationMemory.inputs`)."""
FIT_TRUST: float = 0.05
"""Largest relative fit error [-] of a realisation (any pair's damping or added mass)
for which results of the time-domain (Cummins) model are called trustworthy."""
_NUMBERS = "345"  # Journee & Massie numbers of the default DOFs (heave, roll, pitch)
#: The residues are fitted (and the kernel error reported) on ``dt / FINE``.
FINE = 4


def pair_name(i: int, j: int, numbers: str = _NUMBERS) -> str:
    """``"33"``, ``"35"`` ... (Journée & Massie numbering; ``numbers`` of the DOF set)."""
    return numbers[i] + numbers[j]


@dataclass(frozen=True)
class PairMemory:
    """The realisation of one DOF pair and its checks.

    Attributes
    ----------
    pair
        ``(row, column)``: force DOF, motion DOF (matrix indices of the data's DOFs; 0
        heave, 1 roll, 2 pitch by default).
    realisation
        State space ``(a, b, c)`` with ``c (iω - a)^{-1} b ≈ K̂(ω)``, in real modal form;
        its ``fit_error`` is the delivered kernel's relative L2 error against the
        data-consistent kernel on ``dt / FINE`` over ``0 … t_max`` [-].
    added_mass_inf
        ``A∞`` of the pair [kg, kg*m, kg*m^2].
    damping_error, added_mass_error
        Max over the data frequencies of ``|B_fit - B|`` and ``|ω (A_fit - A)|``, relative
        to the pair's max ``|K̂|`` [-].
    kramers_kronig_error
        Max ``|A - A_KK|`` of the data relative to its ``max |A - A∞|`` [-].
    added_mass_inf_fitted
        ``A∞`` the least-squares fit gives (equal to ``added_mass_inf`` when fitted; beside
        a solved or given ``A∞`` it shows the difference).
    added_mass_inf_source
        ``"solved"`` (the data's Capytaine ``omega = inf`` value), ``"given"`` or ``"fitted"``.
    passivity
        The passivity check / correction of a diagonal pair (``None`` for couplings or
        with ``passive=False``).
    unconstrained_damping_error, unconstrained_added_mass_error, unconstrained_kernel_error
        ``damping_error``, ``added_mass_error`` and the kernel error before the passivity
        correction [-].
    """

    pair: tuple[int, int]
    realisation: KernelRealisation
    added_mass_inf: float
    damping_error: float
    added_mass_error: float
    kramers_kronig_error: float
    added_mass_inf_fitted: float = math.nan
    added_mass_inf_source: str = "fitted"
    passivity: PassivityResult | None = None
    unconstrained_damping_error: float = math.nan
    unconstrained_added_mass_error: float = math.nan
    unconstrained_kernel_error: float = math.nan
    numbers: str = _NUMBERS

    @property
    def name(self) -> str:
        return pair_name(*self.pair, self.numbers)

    @property
    def order(self) -> int:
        return self.realisation.order


@dataclass(frozen=True)
class RadiationMemory:
    """Memory states of a ship (all pairs), ``ż = a z + b q̇``, ``μ = c z``.

    Attributes
    ----------
    hydrodynamics
        The data it was fitted to.
    pairs
        Realised pairs, in :data:`PAIRS` order.
    neglected
        ``{pair name: max |B_rad| relative to the diagonal scale}`` of pairs left out.
    added_mass_inf
        ``A∞`` (k×k, ``k`` DOFs of the data) [kg, kg*m, kg*m^2] (fitted or given; pairs
        without memory take the data's highest-frequency value).
    viscous_damping
        ``B_v`` (k×k), kept as instantaneous damping.
    matrix_passivity
        The matrix passivity check / correction of each block of coupled DOFs
        (empty with ``passive=False``).
    inputs
        Everything besides the data that determined the fit (the arguments of
        :func:`radiation_memory`, floats as ``repr`` strings, and :data:`FIT_FORMAT`):
        with the data's checksum it identifies the memory without hashing fitted floats
        (a resume key, issue 18).
    """

    hydrodynamics: ShipHydrodynamics = field(repr=False)
    pairs: tuple[PairMemory, ...]
    neglected: dict[str, float]
    added_mass_inf: NDArray[np.float64]
    viscous_damping: NDArray[np.float64]
    matrix_passivity: tuple[MatrixPassivityResult, ...] = ()
    inputs: dict[str, object] = field(default_factory=dict)

    @property
    def order(self) -> int:
        """Total number of memory states."""
        return sum(p.order for p in self.pairs)

    @property
    def dofs(self) -> tuple[str, ...]:
        """The DOFs of the data (the memory forces' and motions' order)."""
        return tuple(self.hydrodynamics.dofs)

    @property
    def n_dof(self) -> int:
        return len(self.hydrodynamics.dofs)

    @property
    def state_names(self) -> tuple[str, ...]:
        return tuple(f"mu{p.name}_{k}" for p in self.pairs for k in range(p.order))

    def matrices(self) -> tuple[NDArray, NDArray, NDArray]:
        """``(A_r, B_r, C_r)``: ``(n, n)``, ``(n, k)`` and ``(k, n)`` (``k`` DOFs)."""
        n, k = self.order, self.n_dof
        if n == 0:
            return np.zeros((0, 0)), np.zeros((0, k)), np.zeros((k, 0))
        a = block_diag(*[p.realisation.a for p in self.pairs])
        b, c = np.zeros((n, k)), np.zeros((k, n))
        k = 0
        for p in self.pairs:
            i, j = p.pair
            b[k:k + p.order, j] = p.realisation.b
            c[i, k:k + p.order] = p.realisation.c
            k += p.order
        return a, b, c

    def frequency_response(self, omega: ArrayLike) -> NDArray[np.complex128]:
        """Realised ``K̂(ω)`` (``(n_ω, k, k)``) = ``B_rad(ω) + iω (A(ω) - A∞)``."""
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        out = np.zeros((w.size, self.n_dof, self.n_dof), dtype=complex)
        for p in self.pairs:
            out[:, p.pair[0], p.pair[1]] = p.realisation.frequency_response(w)
        return out

    def coefficients(self, omega: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Realised added mass ``A∞ + Im K̂(ω) / ω`` [kg, kg m, kg m^2] and damping
        ``B_visc + Re K̂(ω)`` [kg/s, kg m/s, kg m^2/s], each ``(n_ω, k, k)`` (``ω > 0``)."""
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        K = self.frequency_response(w)
        return (self.added_mass_inf[None] + K.imag / w[:, None, None],
                self.viscous_damping[None] + K.real)

    @property
    def stable(self) -> bool:
        return all(p.realisation.stable for p in self.pairs)

    def passivity_margin(self, omega: ArrayLike | None = None) -> float:
        """Smallest eigenvalue of ``sym(Re K̂(ω))`` over ``omega`` (default: the union of
        every pair's dense passivity grid, :func:`~gimbalsym.hydro.passivity.check_grid`:
        0 … 10 ω_N, 1e-3 … 1e3 ω_N and across every pole), relative to the largest
        diagonal ``B``; ``>= 0`` is passive."""
        if omega is None:
            wn = float(self.hydrodynamics.omega[-1])
            omega = np.unique(np.concatenate(
                [np.linspace(0.0, 3.0 * wn, 3001)]
                + [check_grid(wn, p.realisation, points=8000) for p in self.pairs]))
        re = self.frequency_response(omega).real
        sym = 0.5 * (re + np.swapaxes(re, 1, 2))
        scale = max(float(np.max(np.abs(np.diagonal(re, axis1=1, axis2=2)))), 1e-300)
        return float(np.min(np.linalg.eigvalsh(sym))) / scale

    def response_error(self) -> float:
        """Largest difference of the realised model's steady response to the data's
        excitation, ``(-ω²(M + A∞) + iω(B_v + K̂) + C)⁻¹ F``, from the data's own
        frequency-domain response (``A(ω)``, ``B(ω)``), over the data's frequencies and
        headings, relative to each DOF's largest response [-]: the fit error *and* the
        data's Kramers-Kronig inconsistency as the equations of motion see them."""
        h = self.hydrodynamics
        w = np.asarray(h.omega, dtype=float)
        k_hat = self.frequency_response(w)
        w2, iw = (w * w)[:, None, None], (1j * w)[:, None, None]
        z_real = -w2 * (h.inertia + self.added_mass_inf) + iw * (self.viscous_damping + k_hat) \
            + h.restoring
        z_data = -w2 * (h.inertia + h.added_mass) + iw * h.damping + h.restoring
        f = np.asarray(h.excitation)  # (n_ω, headings, 3)
        x_real = np.linalg.solve(z_real[:, None], f[..., None])[..., 0]
        x_data = np.linalg.solve(z_data[:, None], f[..., None])[..., 0]
        peak = np.max(np.abs(x_data), axis=0, keepdims=True)
        live = peak > 1e-9 * max(float(np.max(peak)), 1e-300)  # e.g. roll in head seas
        diff = np.abs(x_real - x_data) / np.where(live, peak, 1.0)
        return float(np.max(np.where(live, diff, 0.0)))

    def report(self) -> dict[str, object]:
        """JSON-able summary of the checks (orders, errors, stability, passivity)."""
        return {
            "order": self.order,
            "response_error": self.response_error(),
            "stable": self.stable,
            "passivity_margin": self.passivity_margin(),
            "omega_range_rad_s": [float(self.hydrodynamics.omega[0]),
                                  float(self.hydrodynamics.omega[-1])],
            "pairs": {p.name: pair_report(p) for p in self.pairs},
            "neglected": dict(self.neglected),
            "matrix_passivity": {block_name(m.dofs, _numbers_of(self.dofs)): matrix_report(m)
                                 for m in self.matrix_passivity},
        }


def _numbers_of(dofs: tuple[str, ...]) -> str:
    return "".join(_numbers(tuple(dofs)))


def memory_pairs(dofs: tuple[str, ...]) -> tuple[tuple[int, int], ...]:
    """Entries that may carry memory in data of ``dofs``: :data:`PAIRS` (heave, roll,
    pitch), else the diagonal, then the symmetric hull's couplings."""
    if tuple(dofs) == DOFS:
        return PAIRS
    entries = [_entry(ij, dofs) for ij in _pairs(dofs)]
    return tuple(sorted(e for e in entries if e[0] == e[1])) + tuple(
        e for e in entries if e[0] != e[1])


def _better(best: tuple[float, Refined] | None, real: Any, fine: NDArray, kf: NDArray,
            w: NDArray, passive: bool, free: Refined | None) -> tuple[float, Refined]:
    """``best`` or the (passive) residue fit of ``real``, whichever fits ``kf`` closer."""
    ref = (fit_residues(real, fine, kf, passive=passive, omega_max=float(w[-1]))
           if passive or free is None else free)
    err = kernel_error(ref.realisation, fine, kf)
    return (err, ref) if best is None or err < best[0] else best


def _fit_pair(w: NDArray, b: NDArray, t: NDArray, fine: NDArray, tolerance: float,
              max_order: int, *, passive: bool) -> tuple[Refined, NDArray]:
    """The lowest order whose delivered (passive) realisation fits the data-consistent
    kernel within ``tolerance`` on ``fine``, else the best one (module docstring).

    The poles come from the kernel's samples on ``t``, the residues from the same kernel
    on the 4x finer ``fine`` (so also between the samples and at ``t -> 0``)."""
    kf = data_kernel(w, b, fine)
    best: tuple[float, Refined] | None = None
    closest: tuple[float, Any] | None = None  # best unconstrained fit, if none is close
    for real in realisations(t, data_kernel(w, b, t), max_order=max_order):
        free = fit_residues(real, fine, kf, passive=False, omega_max=float(w[-1]))
        free_err = kernel_error(free.realisation, fine, kf)
        if free_err > tolerance and (best is not None or real.order < max_order):
            if closest is None or free_err < closest[0]:
                closest = free_err, real
            continue  # not even the unconstrained residues fit: a higher order
        best = _better(best, real, fine, kf, w, passive, free)
        if best[0] <= tolerance:
            break
    if best is None and closest is not None:
        # the realisations stopped (unstable ones skipped) before max_order: deliver the
        # closest one; its reported kernel error says how far it is (trust checks read it)
        best = _better(None, closest[1], fine, kf, w, passive, None)
    if best is None:
        raise InputError(f"no stable realisation of the radiation kernel up to max_order = "
                         f"{max_order}; sample it finer (dt) or longer (t_max)")
    return best[1], kf


def radiation_memory(hydro: ShipHydrodynamics, *, viscous_damping: ArrayLike | None = None,
                     added_mass_inf: ArrayLike | None = None, dt: float | None = None,
                     t_max: float | None = None, tolerance: float = 2e-3, max_order: int = 16,
                     negligible: float = 1e-3, passive: bool = True) -> RadiationMemory:
    """Realise the radiation memory of ``hydro`` (module docstring).

    Parameters
    ----------
    hydro
        Frequency-domain data; its ``damping`` includes ``viscous_damping``.
    viscous_damping
        ``B_v`` [kg/s, kg*m/s, kg*m^2/s], k×k or the k diagonal entries (``k`` DOFs of
        the data; default zeros); e.g. ``[0, b44_visc, 0]`` for Table 6.3's roll damping.
    added_mass_inf
        ``A∞`` (k×k) [kg, kg*m, kg*m^2]; default: the data's solved ``A∞``
        (``hydro.added_mass_inf``, Capytaine at ω = ∞) if it has one, else fitted.  The
        fitted value is reported beside a solved or given one.
    dt, t_max
        Kernel sampling step and length [s]; default ``dt = π / (4 ω_max)`` and at
        ``t_max = 40 / ω_peak`` (``ω_peak`` where the largest diagonal damping peaks),
        at most 400 samples.
    tolerance, max_order
        Kernel fit threshold (relative L2) and the largest order per pair.
    negligible
        Pairs whose ``max |B_rad|`` is below this fraction of ``sqrt(max B_ii max B_jj)``
        get no memory.
    passive
        Enforce ``B_ii(ω) >= 0`` for the diagonal pairs and a positive semidefinite
        damping matrix ``sym Re K̂(ω)`` (default; one
        :class:`~gimbalsym.errors.PassivityCorrectionWarning` line when a correction was
        applied), :mod:`gimbalsym.hydro.passivity`, :mod:`gimbalsym.hydro.passivity_matrix`.
    """
    if not isinstance(hydro, ShipHydrodynamics):
        raise InputError(f"hydro must be a ShipHydrodynamics, got {type(hydro).__name__}")
    if hydro.speed != 0.0:  # B35 - B53 -> 2 U A33(inf) under way: no decaying kernel
        raise InputError(f"speed = {hydro.speed:g} m/s is out of range for the radiation "
                         "memory (under way: gimbalsym.simulation.memory_underway."
                         "underway_memory); valid range [0, 0] m/s")
    dofs = tuple(hydro.dofs)
    nd, numbers = len(dofs), _numbers_of(dofs)
    w = np.asarray(hydro.omega, dtype=float)
    if w.size < 8:
        raise InputError(f"the radiation memory needs at least 8 data frequencies, got "
                         f"{w.size}")
    bv = np.zeros((nd, nd)) if viscous_damping is None else np.asarray(viscous_damping, float)
    if bv.shape == (nd,):
        bv = np.diag(bv)
    if bv.shape != (nd, nd) or not np.all(np.isfinite(bv)):
        raise InputError(f"viscous_damping must be {nd} or {nd}x{nd} finite values (dofs "
                         f"{dofs!r}), got shape {bv.shape}")
    ainf_given, ainf_source = None, "fitted"
    if not isinstance(passive, bool):
        raise InputError(f"passive = {passive!r} is not valid; choose True or False")
    if added_mass_inf is None and hydro.added_mass_inf is not None:
        ainf_given, ainf_source = np.asarray(hydro.added_mass_inf, dtype=float), "solved"
    elif added_mass_inf is not None:
        ainf_source = "given"
        ainf_given = np.asarray(added_mass_inf, dtype=float)
        if ainf_given.shape != (nd, nd) or not np.all(np.isfinite(ainf_given)):
            raise InputError(f"added_mass_inf must be {nd}x{nd} finite values (dofs "
                             f"{dofs!r}), got shape {ainf_given.shape}")
    step = math.pi / (4.0 * w[-1]) if dt is None else check_number(
        "dt", dt, "s", lower=0.0, lower_inclusive=False)
    brad = np.asarray(hydro.damping) - bv[None]
    diag = np.array([np.max(np.abs(brad[:, i, i])) for i in range(nd)])
    if t_max is None:
        # default length: 40 / (frequency of the largest diagonal damping), <= 400 samples
        k = int(np.argmax(diag))
        w_peak = float(w[int(np.argmax(np.abs(brad[:, k, k])))])
        t_max = min(40.0 / w_peak, 400 * step)
    else:
        t_max = check_number("t_max", t_max, "s", lower=20.0 * step)
    max_order = check_integer("max_order", max_order, lower=1, upper=60)
    check_number("negligible", negligible, "-", lower=0.0, upper=1.0)
    t = np.arange(0.0, t_max + 0.5 * step, step)
    fine = np.arange(0.0, t_max + 0.5 * step / FINE, step / FINE)
    A_inf = np.array(hydro.added_mass[-1])
    refs: dict[tuple[int, int], tuple[Refined, NDArray]] = {}
    neglected: dict[str, float] = {}
    for i, j in memory_pairs(dofs):
        b = brad[:, i, j]
        size = float(np.max(np.abs(b)))
        scale = math.sqrt(max(diag[i] * diag[j], 0.0)) or 1.0
        if size <= negligible * scale:
            neglected[pair_name(i, j, numbers)] = size / scale
            if ainf_given is not None:
                A_inf[i, j] = ainf_given[i, j]
            continue
        refs[(i, j)] = _fit_pair(w, b, t, fine, tolerance, max_order,
                                 passive=passive and i == j)
    matrix: tuple[MatrixPassivityResult, ...] = ()
    if passive and refs:
        done, matrix = matrix_passive({k: v[0] for k, v in refs.items()}, float(w[-1]))
        refs = {k: (done[k], v[1]) for k, v in refs.items()}
    pairs: list[PairMemory] = []
    for (i, j), (ref, kf) in refs.items():
        b, a = brad[:, i, j], np.asarray(hydro.added_mass[:, i, j])
        fitted = fit_added_mass_inf(ref.realisation, w, a)
        ainf = fitted if ainf_given is None else float(ainf_given[i, j])
        A_inf[i, j] = ainf
        # every figure reported is of the delivered realisation (after all corrections)
        real = replace(ref.realisation, fit_error=kernel_error(ref.realisation, fine, kf))
        d_err, a_err = errors(real, w, a, b, ainf)
        free_ainf = (fit_added_mass_inf(ref.unconstrained, w, a) if ainf_given is None
                     else ainf)
        d_free, a_free = errors(ref.unconstrained, w, a, b, free_ainf)
        pairs.append(PairMemory(
            pair=(i, j), realisation=real, added_mass_inf=ainf,
            damping_error=d_err, added_mass_error=a_err,
            kramers_kronig_error=kramers_kronig(w, a, b, ainf, fine),
            added_mass_inf_fitted=fitted, added_mass_inf_source=ainf_source,
            passivity=ref.passivity, unconstrained_damping_error=d_free,
            unconstrained_added_mass_error=a_free,
            unconstrained_kernel_error=kernel_error(ref.unconstrained, fine, kf),
            numbers=numbers))
    notice_corrections(pairs, matrix)
    A_inf.setflags(write=False)
    bv.setflags(write=False)
    inputs: dict[str, object] = {
        "viscous_damping": [[repr(float(x)) for x in row] for row in bv],
        "added_mass_inf": ainf_source if ainf_given is None or ainf_source == "solved"
        else [[repr(float(x)) for x in row] for row in ainf_given],
        "dt": repr(float(step)), "t_max": repr(float(t_max)), "tolerance": repr(float(tolerance)),
        "max_order": int(max_order), "negligible": repr(float(negligible)),
        "passive": passive, "fit_format": FIT_FORMAT}
    return RadiationMemory(hydrodynamics=hydro, pairs=tuple(pairs), neglected=neglected,
                           added_mass_inf=A_inf, viscous_damping=bv, matrix_passivity=matrix,
                           inputs=inputs)
