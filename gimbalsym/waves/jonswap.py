"""The JONSWAP spectrum, eqs. (3.20)-(3.22) (see :mod:`gimbalsym.waves.spectra`)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import integrate, optimize

from ..errors import InputError
from ..validation import check_choice
from ._spectrum import (
    THESIS_TP_OVER_T1,
    WaveSpectrum,
    _check_omega,
    check_height,
    check_period,
    check_ranged,
)

_JONSWAP_NORMALISATIONS = ("goda", "thesis", "exact")

GODA_GAMMA_MAX = 7.0
"""Largest gamma of the ``"goda"`` normalisation (m0 within 0.9 % of Hs^2/16)."""

EXACT_GAMMA_MAX = 50.0
"""Largest gamma of the ``"exact"`` normalisation (its quadrature resolves the peak)."""


@dataclass(frozen=True)
class Jonswap(WaveSpectrum):
    r"""JONSWAP spectrum, eqs. (3.20)-(3.22) with the misprint of (3.22) corrected.

    .. math::
        S(\omega) = C\,\frac{H_{1/3}^2}{T_p^4}\,\omega^{-5}
                    \exp\!\left(-\frac{D}{T_p^4}\,\omega^{-4}\right)\,
                    \gamma^{\exp\left(-\frac{(\omega/\omega_p - 1)^2}{2\sigma^2}\right)},
        \qquad \sigma = \begin{cases}\sigma_a & \omega \le \omega_p\\
                                     \sigma_b & \omega > \omega_p\end{cases}

    with :math:`\omega_p = 2\pi/T_p`. (Eq. 3.22 prints the width parameter as
    :math:`\gamma` and eq. 3.20 hard-codes the peak-enhancement factor 3.3 as the base; see
    docs/errata/waves.md.) ``normalisation`` selects the constants:

    * ``"goda"`` (default): :math:`C = \tfrac{5}{16}(2\pi)^4 (1 - 0.287\ln\gamma)`,
      :math:`D = \tfrac{5}{4}(2\pi)^4` (Goda 1988; DNV-RP-C205 Sec. 3.5.5).  An
      approximation, m0 = Hs^2/16 within 0.9 % for 1 <= gamma <= 7
      (:data:`GODA_GAMMA_MAX`); beyond it the error grows (H_m0 = 1.56 m for H_s = 2 m at
      gamma = 20, negative densities from gamma = 32.6), so larger gamma is rejected.
    * ``"thesis"``: eq. (3.20) verbatim, C = 320, D = 1950. These constants embed
      gamma = 3.3, so any other gamma is rejected. m0 = Hs^2/16 within 0.5 %.
    * ``"exact"``: the same shape rescaled numerically so that 4 sqrt(m0) == hs exactly,
      for 1 <= gamma <= :data:`EXACT_GAMMA_MAX` (the scale does not use Goda's factor,
      so it stays positive).

    Parameters
    ----------
    hs : float
        Significant wave height [m], in :data:`~._spectrum.HEIGHT_RANGE_M`.
    tp : float
        Peak period T_p [s], in :data:`~._spectrum.PERIOD_RANGE_S`.
    gamma : float, optional
        Peak-enhancement factor [-], >= 1 (3.3 in the thesis); at most
        :data:`GODA_GAMMA_MAX` for ``"goda"``, :data:`EXACT_GAMMA_MAX` for ``"exact"``.
    sigma_a, sigma_b : float, optional
        Spectral width parameters below/above the peak [-], in [0.01, 0.5].
    normalisation : {"goda", "thesis", "exact"}, optional
        Choice of constants (see above).
    """

    hs: float
    tp: float
    gamma: float = 3.3
    sigma_a: float = 0.07
    sigma_b: float = 0.09
    normalisation: str = "goda"
    _scale: float = field(default=1.0, init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "hs", check_height("hs", self.hs))
        object.__setattr__(self, "tp", check_period("tp", self.tp))
        norm = check_choice("normalisation", self.normalisation, _JONSWAP_NORMALISATIONS)
        gmax = {"goda": GODA_GAMMA_MAX, "exact": EXACT_GAMMA_MAX, "thesis": 3.3}[norm]
        g = check_ranged("gamma", self.gamma, "", 1.0, gmax)
        object.__setattr__(self, "gamma", g)
        for name in ("sigma_a", "sigma_b"):
            object.__setattr__(self, name, check_ranged(name, getattr(self, name), "", 0.01,
                                                        0.5))
        if norm == "thesis" and g != 3.3:
            raise InputError(
                "normalisation='thesis' uses eq. (3.20)'s constants 320 and 1950, which are "
                f"only valid for gamma = 3.3; got gamma={g!r} (use 'goda' or 'exact')"
            )
        if norm == "exact":
            raw = WaveSpectrum.moment(self, 0)
            object.__setattr__(self, "_scale", (self.hs**2 / 16.0) / raw)

    @classmethod
    def from_mean_period(cls, hs: float, t1: float, **kwargs: float | str) -> Jonswap:
        """Build from the mean period T-bar with eq. (3.21), T_p = 1.296 T-bar.

        Note: 1.296 is the ratio of the Bretschneider shape; for gamma = 3.3 the JONSWAP
        shape's own ratio Tp/T1 is about 1.20 (see docs/errata/waves.md).
        """
        t1 = check_period("t1", t1)
        return cls(hs=hs, tp=THESIS_TP_OVER_T1 * t1, **kwargs)  # type: ignore[arg-type]

    @classmethod
    def from_zero_crossing_period(cls, hs: float, tz: float, **kwargs: float | str) -> Jonswap:
        """Build with T_p chosen so that the spectral T_z = 2 pi sqrt(m0/m2) equals ``tz``.

        T_z is proportional to T_p for fixed shape parameters, so T_p = tz / (T_z/T_p)
        computed once for the shape (Tp/Tz = 1.2854 for gamma = 3.3).
        """
        tz = check_period("tz", tz)
        ratio = cls(hs=1.0, tp=1.0, **kwargs).zero_crossing_period  # type: ignore[arg-type]
        return cls(hs=hs, tp=tz / ratio, **kwargs)  # type: ignore[arg-type]

    @property
    def _constants(self) -> tuple[float, float]:
        if self.normalisation == "thesis":
            return 320.0, 1950.0
        c = 5.0 / 16.0 * (2.0 * math.pi) ** 4
        if self.normalisation == "goda":
            c *= 1.0 - 0.287 * math.log(self.gamma)
        return c, 1.25 * (2.0 * math.pi) ** 4

    @property
    def omega_p(self) -> float:
        """Nominal peak angular frequency 2 pi / T_p [rad/s] (centre of the gamma factor)."""
        return 2.0 * math.pi / self.tp

    def density(self, omega: ArrayLike) -> NDArray[np.float64]:
        """Elevation variance density S(omega) [m^2 s/rad] at omega [rad/s]; 0 at omega = 0."""
        w = _check_omega(omega)
        out = np.zeros_like(w)
        pos = w > 0.0
        x = w[pos]
        c, d = self._constants
        tp4 = self.tp**4
        wp = self.omega_p
        sigma = np.where(x <= wp, self.sigma_a, self.sigma_b)
        peak = np.exp(-((x / wp - 1.0) ** 2) / (2.0 * sigma**2))
        out[pos] = (
            self._scale * c * self.hs**2 / tp4 * x**-5 * np.exp(-d / tp4 * x**-4)
            * self.gamma**peak
        )
        return out

    @cached_property
    def peak_frequency(self) -> float:  # type: ignore[override]
        """Angular frequency of the maximum of S [rad/s] (numerical; ~2 pi / T_p)."""
        wp = 2.0 * math.pi / self.tp
        res = optimize.minimize_scalar(
            lambda w: -float(self.density(w)), bounds=(0.8 * wp, 1.2 * wp),
            method="bounded", options={"xatol": 1e-10 * wp},
        )
        return float(res.x)

    def _quad(self, f, lo: float = 0.0, hi: float = np.inf) -> float:
        wp = 2.0 * math.pi / self.tp
        pts = [wp * r for r in (0.5, 0.8, 0.9, 0.95, 1.0, 1.05, 1.1, 1.25, 2.0, 6.0)]
        edges = [lo, *[p for p in pts if lo < p < hi], hi]
        total = 0.0
        for a, b in zip(edges[:-1], edges[1:], strict=True):
            val, _ = integrate.quad(f, a, b, limit=200, epsabs=0.0, epsrel=1e-11)
            total += val
        return total


