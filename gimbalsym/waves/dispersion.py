"""Linear (Airy) wave theory: dispersion, celerity, group velocity, energy and power.

Thesis Section 3.2.1, eqs. (3.1)-(3.17). Conventions: angular frequency ``omega`` in rad/s,
wavenumber ``k`` in rad/m, water depth ``depth`` in m measured positive downwards from the
still-water level (the thesis counts ``h`` negative below SWL; only its magnitude enters the
formulas), ``depth=np.inf`` means deep water. Defaults ``rho = 1025 kg/m^3`` (the thesis's
Table 4.1 displacement/volume ratio, 28 028 000 kg / 27 344.078 m^3) and ``g = 9.81 m/s^2``
(the value that reproduces the thesis's 180.093 m wavelength of 0.09311 Hz, Section 4.3.1).

Every function broadcasts over array arguments and is free of Python loops.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..constants import RHO_SEAWATER, G
from ..validation import check_array, check_positive

__all__ = [
    "G",
    "RHO",
    "deep_water_wavelength",
    "group_velocity",
    "phase_velocity",
    "regular_wave_energy_density",
    "regular_wave_power",
    "wavelength",
    "wavenumber",
]

#: Sea-water density [kg/m^3]: alias of :data:`gimbalsym.constants.RHO_SEAWATER`.
RHO: float = RHO_SEAWATER

_NEWTON_ITERATIONS = 8


def _depth(depth: ArrayLike) -> NDArray[np.float64]:
    """Water depth [m] in (0, inf]; ``np.inf`` is deep water.  Any shape."""
    return check_array("depth", depth, "m", lower=0.0, upper=np.inf, lower_inclusive=False,
                       any_shape=True)


def _sech2(x: NDArray[np.float64]) -> NDArray[np.float64]:
    """sech^2(x) for x >= 0 without overflow."""
    e = np.exp(-2.0 * x)
    return 4.0 * e / (1.0 + e) ** 2


def _solve_kh(y: NDArray[np.float64]) -> NDArray[np.float64]:
    """Solve ``x tanh(x) = y`` for ``x >= 0`` (``x = k h``, ``y = omega^2 h / g``).

    Explicit initial guess of Guo (2002), ``x0 = y (1 - exp(-y^(5/4)))^(-2/5)`` (max error
    ~0.75 % for all y), refined by Newton's method; the relative residual after the fixed
    number of iterations is below 1e-15 for every y in [0, inf).
    """
    y = np.asarray(y, dtype=float)
    x = np.zeros_like(y)
    pos = y > 0.0
    yp = y[pos]
    with np.errstate(over="ignore"):
        x0 = yp * (-np.expm1(-(yp**1.25))) ** -0.4
    for _ in range(_NEWTON_ITERATIONS):
        t = np.tanh(x0)
        f = x0 * t - yp
        df = t + x0 * _sech2(x0)
        x0 = x0 - f / df
    x[pos] = x0
    return x


def wavenumber(
    omega: ArrayLike, depth: ArrayLike = np.inf, *, g: float = G
) -> NDArray[np.float64]:
    r"""Wavenumber from the linear dispersion relation, eq. (3.5)/(3.6).

    Solves :math:`\omega^2 = g k \tanh(k h)`; in deep water :math:`k = \omega^2/g`.

    Parameters
    ----------
    omega : array_like
        Angular wave frequency [rad/s], >= 0.
    depth : array_like, optional
        Water depth [m], > 0; ``np.inf`` (default) for deep water. Broadcasts with ``omega``.
    g : float, optional
        Gravitational acceleration [m/s^2].

    Returns
    -------
    numpy.ndarray
        Wavenumber k [rad/m], same broadcast shape as ``omega`` and ``depth``.

    Raises
    ------
    ValueError
        For negative/non-finite ``omega`` or non-positive/NaN ``depth``.
    """
    w = check_array("omega", omega, "rad/s", lower=0.0, any_shape=True)
    h = _depth(depth)
    g = check_positive("g", g, "m/s^2")
    w, h = np.broadcast_arrays(w, h)
    k = np.array(w**2 / g, dtype=float)
    finite = np.isfinite(h)
    if np.any(finite):
        hf = h[finite]
        k[finite] = _solve_kh(w[finite] ** 2 * hf / g) / hf
    return k


def wavelength(omega: ArrayLike, depth: ArrayLike = np.inf, *, g: float = G) -> NDArray[np.float64]:
    """Wavelength lambda = 2 pi / k [m], eq. (3.2); ``inf`` at ``omega = 0``.

    Parameters
    ----------
    omega : array_like
        Angular wave frequency [rad/s].
    depth : array_like, optional
        Water depth [m]; ``np.inf`` for deep water.
    g : float, optional
        Gravitational acceleration [m/s^2].
    """
    k = wavenumber(omega, depth, g=g)
    with np.errstate(divide="ignore"):
        return np.where(k > 0.0, 2.0 * np.pi / np.where(k > 0.0, k, 1.0), np.inf)


def deep_water_wavelength(period: ArrayLike, *, g: float = G) -> NDArray[np.float64]:
    r"""Deep-water wavelength :math:`\lambda = g T^2 / (2\pi)` [m] of a wave of period T.

    Parameters
    ----------
    period : array_like
        Wave period T [s], > 0.
    g : float, optional
        Gravitational acceleration [m/s^2].
    """
    T = check_array("period", period, "s", lower=0.0, lower_inclusive=False, any_shape=True)
    g = check_positive("g", g, "m/s^2")
    return g * T**2 / (2.0 * np.pi)


def phase_velocity(
    omega: ArrayLike, depth: ArrayLike = np.inf, *, g: float = G
) -> NDArray[np.float64]:
    """Phase celerity c = omega / k [m/s], eq. (3.4).

    At ``omega = 0`` the long-wave limit ``sqrt(g h)`` is returned (``inf`` in deep water).

    Parameters
    ----------
    omega : array_like
        Angular wave frequency [rad/s].
    depth : array_like, optional
        Water depth [m]; ``np.inf`` for deep water.
    g : float, optional
        Gravitational acceleration [m/s^2].
    """
    w = check_array("omega", omega, "rad/s", lower=0.0, any_shape=True)
    h = _depth(depth)
    w, h = np.broadcast_arrays(w, h)
    k = wavenumber(w, h, g=g)
    safe_k = np.where(k > 0.0, k, 1.0)
    return np.where(k > 0.0, w / safe_k, np.sqrt(g * h))


def group_velocity(
    omega: ArrayLike, depth: ArrayLike = np.inf, *, g: float = G
) -> NDArray[np.float64]:
    r"""Group velocity :math:`c_g = \tfrac{c}{2}\,(1 + 2kh/\sinh 2kh)` [m/s], eqs. (3.14)-(3.15).

    Deep water: :math:`c_g = g/(2\omega)`. At ``omega = 0``: ``sqrt(g h)`` (``inf`` deep).

    Parameters
    ----------
    omega : array_like
        Angular wave frequency [rad/s].
    depth : array_like, optional
        Water depth [m]; ``np.inf`` for deep water.
    g : float, optional
        Gravitational acceleration [m/s^2].
    """
    w = check_array("omega", omega, "rad/s", lower=0.0, any_shape=True)
    h = _depth(depth)
    w, h = np.broadcast_arrays(w, h)
    c = phase_velocity(w, h, g=g)
    k = wavenumber(w, h, g=g)
    x = 2.0 * k * np.where(np.isfinite(h), h, 0.0)
    # 2kh / sinh(2kh) written overflow-free; -> 1 as kh -> 0, -> 0 in deep water.
    e = np.exp(-x)
    with np.errstate(invalid="ignore", divide="ignore"):
        ratio = np.where(x > 1e-8, 2.0 * x * e / np.where(x > 1e-8, -np.expm1(-2.0 * x), 1.0), 1.0)
    ratio = np.where(np.isfinite(h), ratio, 0.0)
    return 0.5 * c * (1.0 + ratio)


def regular_wave_energy_density(
    *, height: ArrayLike, rho: float = RHO, g: float = G
) -> NDArray[np.float64]:
    r"""Mean energy per unit sea-surface area :math:`E = \rho g H^2 / 8` [J/m^2], eq. (3.11).

    Parameters
    ----------
    height : array_like
        Regular wave height H = 2 zeta_a [m], > 0.
    rho : float, optional
        Water density [kg/m^3].
    g : float, optional
        Gravitational acceleration [m/s^2].
    """
    H = check_array("height", height, "m", lower=0.0, lower_inclusive=False, any_shape=True)
    rho = check_positive("rho", rho, "kg/m^3")
    g = check_positive("g", g, "m/s^2")
    return rho * g * H**2 / 8.0


def regular_wave_power(
    *,
    height: ArrayLike,
    period: ArrayLike,
    depth: ArrayLike = np.inf,
    rho: float = RHO,
    g: float = G,
) -> NDArray[np.float64]:
    r"""Power per metre of wave crest of a regular wave, :math:`P = \rho g H^2 c_g / 8` [W/m].

    Eq. (3.13); in deep water it reduces to :math:`\rho g^2 H^2 T / (32\pi)`, eq. (3.16).

    Parameters
    ----------
    height : array_like
        Wave height H [m], > 0.
    period : array_like
        Wave period T [s], > 0.
    depth : array_like, optional
        Water depth [m]; ``np.inf`` for deep water.
    rho : float, optional
        Water density [kg/m^3].
    g : float, optional
        Gravitational acceleration [m/s^2].
    """
    T = check_array("period", period, "s", lower=0.0, lower_inclusive=False, any_shape=True)
    E = regular_wave_energy_density(height=height, rho=rho, g=g)
    return E * group_velocity(2.0 * np.pi / T, depth, g=g)
