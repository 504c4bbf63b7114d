"""Radiation memory: impulse-response functions and their state-space realisation.

Cummins' equation replaces the frequency-dependent added mass and damping by the
infinite-frequency added mass ``A∞`` and a convolution with the radiation kernel::

    F_rad(t) = -A∞ ẍ(t) - ∫_0^t K(t - τ) ẋ(τ) dτ,   K(t) = (2/π) ∫_0^∞ B(ω) cos(ω t) dω

whose Fourier transform is ``K̂(ω) = B(ω) + i ω (A(ω) - A∞)``.  The convolution is replaced by
a linear system ``ż = A_r z + B_r ẋ``, ``μ = C_r z`` (one per DOF pair that needs it) so that
the memory states join the equations of motion and the same integrator, Jacobians and
compiled code serve.

Realisation: Kung's Hankel-SVD / eigensystem realisation of the sampled kernel (as WEC-Sim's
BEMIO does), with the order raised until the kernel's relative L2 fit error is below a
threshold, up to a maximum order.  The discrete system is made continuous by the impulse-
invariant map ``λ = log(μ)/Δt`` of every eigenvalue ``μ`` of ``A_d`` (exact for a kernel that
*is* a sum of exponentials; the bilinear map BEMIO uses warps frequencies), taken from the
eigen-decomposition into a real block-diagonal (modal) form in a fixed order - not through
``scipy.linalg.logm``, whose result differed between calls on the same matrix (issue 17):
the realisation is a deterministic function of the kernel samples.  It is implemented here
(numpy/scipy, ~40 lines) rather than through python-control's ``eigensys_realization`` so
that no extra dependency is needed and the order selection and continuous conversion are
explicit and tested.

Checks reported by :class:`KernelRealisation`: its frequency response against the data's
``B(ω)`` and ``A(ω) - A∞``, stability (eigenvalues of ``A_r``), passivity (``Re K̂ >= 0`` on a
grid), and :func:`kramers_kronig_added_mass` tests the *input data* for causality.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InputError
from ..validation import check_integer, check_number

__all__ = ["impulse_response", "kramers_kronig_added_mass", "KernelRealisation",
           "continuous_modal", "realisations", "realise_kernel", "fit_radiation"]


def _grid(omega: ArrayLike, values: ArrayLike, name: str) -> tuple[NDArray, NDArray]:
    w = np.asarray(omega, dtype=float)
    v = np.asarray(values, dtype=float)
    if w.ndim != 1 or w.size < 4:
        raise InputError(f"omega must be a 1-D grid of at least 4 frequencies [rad/s], "
                         f"got shape {w.shape}")
    if v.shape != w.shape:
        raise InputError(f"{name} must have one value per frequency: shape {v.shape} against "
                         f"omega {w.shape}")
    if not (np.all(np.isfinite(w)) and np.all(np.isfinite(v))):
        raise InputError(f"omega and {name} must be finite")
    if np.any(w < 0.0) or np.any(np.diff(w) <= 0.0):
        raise InputError("omega must be non-negative and strictly increasing [rad/s]")
    return w, v


def impulse_response(omega: ArrayLike, damping: ArrayLike, t: ArrayLike) -> NDArray[np.float64]:
    """Radiation kernel ``K(t) = (2/π) ∫ B(ω) cos(ω t) dω`` on the data's frequency range.

    Parameters
    ----------
    omega
        Frequencies of the data [rad/s], increasing.  ``B`` is taken as 0 outside them, so the
        grid must reach frequencies where ``B`` has decayed (the error is reported by the
        realisation's frequency-response check).
    damping
        Radiation damping ``B(ω)`` of one DOF pair [unit of force per velocity].
    t
        Times [s].

    Returns
    -------
    numpy.ndarray
        ``K(t)`` [force per velocity per second].
    """
    w, b = _grid(omega, damping, "damping")
    tt = np.atleast_1d(np.asarray(t, dtype=float))
    # trapezoid in ω, vectorised over t (no Python loop over time)
    return (2.0 / np.pi) * np.trapezoid(b[None, :] * np.cos(np.outer(tt, w)), w, axis=1)


def kramers_kronig_added_mass(omega: ArrayLike, damping: ArrayLike, added_mass_inf: float, *,
                              t_max: float, dt: float) -> NDArray[np.float64]:
    """Added mass implied by ``B(ω)`` through causality: ``A∞ - (1/ω) ∫_0^T K(t) sin(ω t) dt``.

    Comparing it with the data's ``A(ω)`` tests the data's Kramers–Kronig consistency.
    """
    w, _ = _grid(omega, damping, "damping")
    check_number("t_max", t_max, "s", lower=0.0, lower_inclusive=False)
    check_number("dt", dt, "s", lower=0.0, lower_inclusive=False, upper=t_max)
    t = np.arange(0.0, t_max + 0.5 * dt, dt)
    k = impulse_response(w, damping, t)
    with np.errstate(divide="ignore", invalid="ignore"):
        integral = np.trapezoid(k[None, :] * np.sin(np.outer(w, t)), t, axis=1)
        out = added_mass_inf - integral / w
    # at ω = 0 the limit is A∞ + ∫ t K(t) dt
    out[w == 0.0] = added_mass_inf + np.trapezoid(t * k, t)
    return out


@dataclass(frozen=True)
class KernelRealisation:
    """A continuous state-space system whose impulse response approximates ``K(t)``.

    ``ż = a z + b u``, ``y = c z``: ``u`` the velocity [m/s or rad/s], ``y`` the memory force.

    Attributes
    ----------
    a, b, c
        State matrices (``order × order``, ``order``, ``order``).
    dt
        Sampling step of the kernel used for the fit [s].
    fit_error
        Relative L2 error of the realised kernel against the sampled one [-].
    hankel_singular_values
        Normalised singular values of the Hankel matrix (the order-selection evidence).
    """

    a: NDArray[np.float64]
    b: NDArray[np.float64]
    c: NDArray[np.float64]
    dt: float
    fit_error: float
    hankel_singular_values: NDArray[np.float64]

    @property
    def order(self) -> int:
        """Number of memory states."""
        return int(self.a.shape[0])

    @property
    def poles(self) -> NDArray[np.complex128]:
        """Eigenvalues of ``a`` [1/s]."""
        return np.linalg.eigvals(self.a)

    @property
    def stable(self) -> bool:
        """All poles strictly in the left half plane."""
        return bool(np.all(self.poles.real < 0.0))

    def kernel(self, t: ArrayLike) -> NDArray[np.float64]:
        """The realised kernel ``c e^{a t} b`` at times ``t`` [s]."""
        tt = np.atleast_1d(np.asarray(t, dtype=float))
        lam, vec = np.linalg.eig(self.a)
        left = self.c @ vec
        right = np.linalg.solve(vec, self.b)
        return np.real(np.exp(np.outer(tt, lam)) @ (left * right))

    def frequency_response(self, omega: ArrayLike) -> NDArray[np.complex128]:
        """``K̂(ω) = c (iω I - a)^{-1} b`` at frequencies ``omega`` [rad/s]."""
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        eye = np.eye(self.order)
        # one batched solve over the frequencies (no Python loop)
        x = np.linalg.solve(1j * w[:, None, None] * eye - self.a, self.b[None, :, None])
        return x[:, :, 0] @ self.c

    def damping(self, omega: ArrayLike) -> NDArray[np.float64]:
        """Radiation damping the realisation implies, ``Re K̂(ω)``."""
        return self.frequency_response(omega).real

    def added_mass(self, omega: ArrayLike, added_mass_inf: float) -> NDArray[np.float64]:
        """Added mass the realisation implies, ``A∞ + Im K̂(ω) / ω`` (``ω > 0``)."""
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        return added_mass_inf + self.frequency_response(w).imag / w

    def passivity_margin(self, omega: ArrayLike) -> float:
        """``min Re K̂(ω)`` over ``omega``: ``>= 0`` means passive on that grid."""
        return float(np.min(self.damping(omega)))


def _hankel_svd(h: NDArray[np.float64], rows: int):
    """SVD of the Hankel matrix of the kernel samples (computed once for every order)."""
    return np.linalg.svd(np.array([h[i:i + rows] for i in range(rows)]))


def _era(svd, order: int):
    u, s, vt = svd
    sr = np.sqrt(s[:order])
    obs = u[:, :order] * sr
    ctr = (vt[:order, :].T * sr).T
    ad = np.linalg.lstsq(obs[:-1], obs[1:], rcond=None)[0]
    return ad, ctr[:, 0], obs[0, :], s


def continuous_modal(ad: NDArray, bd: NDArray, cd: NDArray, dt: float
                     ) -> tuple[NDArray, NDArray, NDArray] | None:
    """``(a, b, c)`` of the continuous system sampled by ``(ad, bd, cd)`` at ``dt``, in a
    real block-diagonal form: a pole pair ``σ ± iω`` the block ``[[σ, ω], [-ω, σ]]``, a real
    pole a 1 x 1 block, ``λ = log(μ)/dt`` per eigenvalue ``μ`` of ``ad``; blocks ordered by
    decreasing ``|Im λ|``, then decreasing ``Re λ`` (deterministic).  ``None`` when ``ad`` has
    an eigenvalue on the closed negative real axis (no real continuous system samples to
    it) or a defective eigenbasis."""
    mu, vec = np.linalg.eig(ad)
    if np.any((mu.imag == 0.0) & (mu.real <= 0.0)):
        return None
    lam = np.log(mu.astype(complex)) / dt
    keep = [k for k in range(mu.size) if mu[k].imag >= 0.0]  # one of each conjugate pair
    keep.sort(key=lambda k: (-abs(lam[k].imag), -lam[k].real, k))
    n = ad.shape[0]
    a = np.zeros((n, n))
    cols: list[NDArray] = []
    s = 0
    for k in keep:
        if mu[k].imag > 0.0:
            a[s:s + 2, s:s + 2] = [[lam[k].real, lam[k].imag], [-lam[k].imag, lam[k].real]]
            cols += [vec[:, k].real, vec[:, k].imag]
            s += 2
        else:
            a[s, s] = lam[k].real
            cols.append(vec[:, k].real)
            s += 1
    t = np.array(cols).T
    if t.shape != (n, n) or np.linalg.cond(t) > 1e10:
        return None
    return a, np.linalg.solve(t, bd), cd @ t


def _checked(t: ArrayLike, kernel: ArrayLike, max_order: int
             ) -> tuple[NDArray, NDArray, float, int]:
    tt = np.asarray(t, dtype=float)
    k = np.asarray(kernel, dtype=float)
    if tt.ndim != 1 or tt.shape != k.shape or tt.size < 8:
        raise InputError("t and kernel must be 1-D of equal length, at least 8 samples")
    dt = float(tt[1] - tt[0])
    if abs(tt[0]) > 1e-12 * dt or not np.allclose(np.diff(tt), dt, rtol=1e-9, atol=0.0):
        raise InputError("t must be uniform and start at 0 s")
    max_order = check_integer("max_order", max_order, lower=1, upper=200)
    if float(np.linalg.norm(k)) == 0.0:
        raise InputError("kernel is identically zero: no radiation memory to realise")
    return tt, k, dt, max_order


def realisations(t: ArrayLike, kernel: ArrayLike, *, max_order: int = 20
                 ) -> Iterator[KernelRealisation]:
    """The stable realisations of a sampled kernel (uniform ``t_k = k Δt`` from 0) of
    orders 1 … ``max_order``, lowest first (an order whose ``A_d`` has no real continuous
    counterpart or is unstable is skipped), in the real modal form of
    :func:`continuous_modal`."""
    tt, k, dt, max_order = _checked(t, kernel, max_order)
    norm = float(np.linalg.norm(k))
    rows = (k.size + 1) // 2
    svd = _hankel_svd(k, rows)
    for order in range(1, min(max_order, rows - 1) + 1):
        ad, bd, cd, s = _era(svd, order)
        modal = continuous_modal(ad, bd, cd, dt)
        if modal is None:
            continue  # a pole on the negative real axis of A_d: not a sampled ODE
        a, bd, cd = modal
        # c e^{a t} b sampled at t_k equals cd ad^k bd, which the Hankel fit made K(t_k)
        fit = KernelRealisation(a=a, b=bd, c=cd, dt=dt, fit_error=np.inf,
                                hankel_singular_values=s / s[0])
        if not fit.stable:
            continue
        err = float(np.linalg.norm(fit.kernel(tt) - k) / norm)
        yield KernelRealisation(a=a, b=bd, c=cd, dt=dt, fit_error=err,
                                hankel_singular_values=s / s[0])


def realise_kernel(t: ArrayLike, kernel: ArrayLike, *, tolerance: float = 1e-2,
                   max_order: int = 20) -> KernelRealisation:
    """Realise a sampled kernel ``K(t_k)`` (uniform ``t_k = k Δt`` from 0) as a state space.

    The order grows from 1 until the relative L2 fit error is at most ``tolerance``; if
    ``max_order`` is reached first the best realisation is returned with its ``fit_error``
    (callers decide whether to trust it).
    """
    check_number("tolerance", tolerance, "-", lower=0.0, lower_inclusive=False, upper=1.0)
    best = None
    for fit in realisations(t, kernel, max_order=max_order):
        if best is None or fit.fit_error < best.fit_error:
            best = fit
        if fit.fit_error <= tolerance:
            return fit
    if best is None:
        raise InputError("no stable realisation found up to max_order = "
                         f"{max_order}; sample the kernel finer or longer")
    return best


def fit_radiation(omega: ArrayLike, damping: ArrayLike, *, t_max: float, dt: float,
                  tolerance: float = 1e-2, max_order: int = 20) -> KernelRealisation:
    """Kernel from ``B(ω)`` (:func:`impulse_response`) realised by :func:`realise_kernel`."""
    check_number("t_max", t_max, "s", lower=0.0, lower_inclusive=False)
    check_number("dt", dt, "s", lower=0.0, lower_inclusive=False, upper=t_max)
    t = np.arange(0.0, t_max + 0.5 * dt, dt)
    return realise_kernel(t, impulse_response(omega, damping, t), tolerance=tolerance,
                          max_order=max_order)

