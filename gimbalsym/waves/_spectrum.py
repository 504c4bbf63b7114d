"""Base class of the wave spectra and the period ratios of eqs. (3.19), (3.21).

See :mod:`gimbalsym.waves.spectra` for the conventions (one-sided, rad/s).
"""

from __future__ import annotations

import math
from functools import cached_property
from typing import ClassVar

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import integrate, optimize

from ..errors import InputError
from ..validation import check_number
from ._validate import depth_value, frequency_array, positive_scalar
from .dispersion import RHO, G, group_velocity, wavenumber

#: Mean-to-zero-crossing period ratio printed in eq. (3.19): T1/Tz = 1.410/1.296 = 1.08796.
#: The thesis used this value (it reproduces Table 4.3's wavelengths to the last digit).
THESIS_T1_OVER_TZ: float = 1.410 / 1.296
#: Peak-to-mean period ratio of eq. (3.21), T_p = 1.296 T1 (exact for the ITTC shape: 1.29579).
THESIS_TP_OVER_T1: float = 1.296
#: T1/Tz implied exactly by the spectral moments of eq. (3.18) with its constant 691:
#: 691^(1/4) pi^(1/4) / (2 pi) = 1.086396. Use it for a self-consistent ``tz``.
EXACT_T1_OVER_TZ: float = (691.0 * math.pi) ** 0.25 / (2.0 * math.pi)


HEIGHT_RANGE_M: tuple[float, float] = (1e-6, 1e3)
"""Valid significant wave heights [m]: beyond them the moments under- or overflow."""

PERIOD_RANGE_S: tuple[float, float] = (1e-2, 1e3)
"""Valid wave periods (T_z, T_1, T_p) [s]: ``T^4`` and ``T^-4`` stay finite and nonzero."""


def check_ranged(name: str, value: float, unit: str, lower: float, upper: float) -> float:
    """A real number > 0 in ``[lower, upper]``; ``bool`` and strings are refused.

    Raises :class:`~gimbalsym.errors.InputError` (a ``ValueError``) naming the value.
    """
    if isinstance(value, bool | str | bytes) or value is None:
        check_number(name, value, unit, lower=lower, upper=upper)
    try:
        v = positive_scalar(name, value, unit)
    except ValueError as exc:  # the waves' own message, as the project's InputError
        raise InputError(str(exc)) from None
    return check_number(name, v, unit, lower=lower, upper=upper)


def check_height(name: str, value: float) -> float:
    """A wave height [m] in :data:`HEIGHT_RANGE_M`."""
    return check_ranged(name, value, "m", *HEIGHT_RANGE_M)


def check_period(name: str, value: float) -> float:
    """A wave period [s] in :data:`PERIOD_RANGE_S`."""
    return check_ranged(name, value, "s", *PERIOD_RANGE_S)


class WaveSpectrum:
    """Common interface and generic (numerical) implementations for wave spectra.

    Subclasses implement :meth:`density` and may override :meth:`moment` and
    :meth:`cumulative` with closed forms.
    """

    #: Moments m_n diverge for n >= this order (omega^-5 tail => n < 4).
    _max_moment_order: ClassVar[float] = 4.0

    # -- to be provided by subclasses -------------------------------------------------------
    def density(self, omega: ArrayLike) -> NDArray[np.float64]:  # pragma: no cover - abstract
        """Elevation variance density S(omega) [m^2 s/rad] at omega [rad/s]."""
        raise NotImplementedError

    # -- generic spectral quantities ---------------------------------------------------------
    def slope_density(
        self, omega: ArrayLike, depth: ArrayLike = np.inf, *, g: float = G
    ) -> NDArray[np.float64]:
        r"""Wave-slope variance density :math:`S_\alpha = k^2 S_\zeta` [rad^2 s/rad].

        In deep water :math:`k^2 = \omega^4/g^2` (thesis, text below eq. 3.22).

        Parameters
        ----------
        omega : array_like
            Angular frequency [rad/s].
        depth : array_like, optional
            Water depth [m]; ``np.inf`` for deep water.
        g : float, optional
            Gravitational acceleration [m/s^2].
        """
        k = wavenumber(omega, depth, g=g)
        return k**2 * self.density(omega)

    def power_density(
        self, omega: ArrayLike, depth: ArrayLike = np.inf, *, g: float = G
    ) -> NDArray[np.float64]:
        r"""Wave-power spectrum :math:`S_{P_w} = c_g S_\zeta` [m^3/rad] (Section 3.2.2).

        ``rho * g * power_density`` is the power per metre of crest per unit omega
        [W/m per rad/s]; it is the quantity plotted in the thesis's Figure 4.4.

        Parameters
        ----------
        omega : array_like
            Angular frequency [rad/s].
        depth : array_like, optional
            Water depth [m]; ``np.inf`` for deep water.
        g : float, optional
            Gravitational acceleration [m/s^2].
        """
        cg, s = np.broadcast_arrays(group_velocity(omega, depth, g=g), self.density(omega))
        out = np.zeros(s.shape)
        m = s > 0.0  # c_g is infinite at omega = 0 in deep water, where S = 0
        out[m] = cg[m] * s[m]
        return out

    def _quad(self, f, lo: float = 0.0, hi: float = np.inf) -> float:
        """Integrate ``f`` over [lo, hi], splitting around the spectral peak."""
        wp = self.peak_frequency
        pts = [p for p in (0.5 * wp, 0.9 * wp, wp, 1.1 * wp, 2.0 * wp, 6.0 * wp) if lo < p < hi]
        edges = [lo, *pts, hi]
        total = 0.0
        for a, b in zip(edges[:-1], edges[1:], strict=True):
            val, _ = integrate.quad(f, a, b, limit=200, epsabs=0.0, epsrel=1e-11)
            total += val
        return total

    def moment(self, n: float) -> float:
        r"""Spectral moment :math:`m_n = \int_0^\infty \omega^n S(\omega)\,d\omega`.

        Parameters
        ----------
        n : float
            Order; must be < 4 for spectra with an omega^-5 tail (the integral diverges).

        Returns
        -------
        float
            m_n [m^2 (rad/s)^n].
        """
        n = float(n)
        if not n < self._max_moment_order:
            raise ValueError(
                f"moment order n must be < {self._max_moment_order:g} for "
                f"{type(self).__name__} (the omega^-5 tail makes m_n diverge), got {n!r}"
            )
        return self._quad(lambda w: w**n * float(self.density(w)) if w > 0 else 0.0)

    def cumulative(self, omega: ArrayLike) -> NDArray[np.float64]:
        r"""Cumulative variance :math:`\Phi(\omega) = \int_0^\omega S\,d\omega'` [m^2].

        Generic implementation: cumulative Simpson integration on a dense logarithmic grid,
        with the asymptotic omega^-5 tail ``S(w) w / 4`` added beyond the grid.
        """
        w = frequency_array("omega", omega)
        grid, cum = self._cumulative_table
        # table value at the node below, plus Simpson's rule over the partial segment
        idx = np.clip(np.searchsorted(grid, w, side="right") - 1, 0, grid.size - 1)
        x0 = grid[idx]
        x1 = np.clip(w, x0, None)
        part = (x1 - x0) / 6.0 * (
            self.density(x0) + 4.0 * self.density(0.5 * (x0 + x1)) + self.density(x1)
        )
        out = cum[idx] + part
        above = w > grid[-1]
        if np.any(above):
            tail_end = float(self.density(grid[-1])) * grid[-1] / 4.0
            wa = w[above]
            out[above] = cum[-1] + tail_end - self.density(wa) * wa / 4.0
        return out

    @cached_property
    def _cumulative_table(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        wp = self.peak_frequency
        grid = np.concatenate(([0.0], np.geomspace(wp / 50.0, wp * 60.0, 20001)))
        cum = integrate.cumulative_simpson(self.density(grid), x=grid, initial=0.0)
        return grid, cum

    @property
    def variance(self) -> float:
        """Elevation variance m0 [m^2]."""
        return self.moment(0)

    @property
    def hm0(self) -> float:
        """Spectral significant wave height Hm0 = 4 sqrt(m0) [m]."""
        return 4.0 * math.sqrt(self.variance)

    @property
    def energy_period(self) -> float:
        """Energy period Te = T_-10 = 2 pi m_-1 / m0 [s]."""
        return 2.0 * math.pi * self.moment(-1) / self.variance

    @property
    def mean_period(self) -> float:
        """Spectral mean period T1 = T01 = 2 pi m0 / m1 [s]."""
        return 2.0 * math.pi * self.variance / self.moment(1)

    @property
    def zero_crossing_period(self) -> float:
        """Mean zero-crossing period Tz = T02 = 2 pi sqrt(m0 / m2) [s]."""
        return 2.0 * math.pi * math.sqrt(self.variance / self.moment(2))

    @property
    def peak_frequency(self) -> float:  # pragma: no cover - overridden
        """Angular frequency of the spectral maximum omega_p [rad/s]."""
        raise NotImplementedError

    @property
    def peak_period(self) -> float:
        """Peak period Tp = 2 pi / omega_p [s]."""
        return 2.0 * math.pi / self.peak_frequency

    def power_peak_frequency(self, depth: float = np.inf, *, g: float = G) -> float:
        """Angular frequency [rad/s] of the maximum of the wave-power spectrum c_g S.

        Section 4.3.1 reports it (in Hz) for the global mean sea state. For the
        Bretschneider spectrum in deep water it is (2 B / 3)^(1/4), below omega_p.
        """
        h = float(depth_value(depth))
        wp = self.peak_frequency
        res = optimize.minimize_scalar(
            lambda w: -float(self.power_density(w, h, g=g)), bounds=(0.3 * wp, 1.5 * wp),
            method="bounded", options={"xatol": 1e-10 * wp},
        )
        return float(res.x)

    def power_per_crest(
        self, depth: float = np.inf, *, rho: float = RHO, g: float = G
    ) -> float:
        r"""Omnidirectional wave power per metre of crest [W/m], eq. (3.24).

        :math:`P = \rho g \int_0^\infty c_g(\omega; h)\,S(\omega)\,d\omega`; in deep water
        :math:`P = \rho g^2 m_{-1}/2 = \rho g^2 H_{m0}^2 T_e / (64\pi)`.

        Parameters
        ----------
        depth : float, optional
            Water depth [m], > 0; ``np.inf`` (default) for deep water.
        rho : float, optional
            Water density [kg/m^3].
        g : float, optional
            Gravitational acceleration [m/s^2].
        """
        h = float(depth_value(depth))
        rho = positive_scalar("rho", rho, "kg/m^3")
        g = positive_scalar("g", g, "m/s^2")
        if math.isinf(h):
            return rho * g * g * self.moment(-1) / 2.0
        return rho * g * self._quad(
            lambda w: float(group_velocity(w, h, g=g) * self.density(w)) if w > 0 else 0.0
        )

    def summary(self, depth: float = np.inf) -> dict[str, float]:
        """Main integral parameters as a dict (SI units; frequencies in rad/s)."""
        return {
            "hm0_m": self.hm0,
            "variance_m2": self.variance,
            "tz_s": self.zero_crossing_period,
            "t1_s": self.mean_period,
            "te_s": self.energy_period,
            "tp_s": self.peak_period,
            "peak_frequency_rad_s": self.peak_frequency,
            "power_per_crest_W_m": self.power_per_crest(depth),
        }


def _check_omega(omega: ArrayLike) -> NDArray[np.float64]:
    return frequency_array("omega", omega)


