r"""Wave-elevation variance spectra (one-sided, omega in rad/s), thesis Section 3.2.2.

All spectra return the one-sided elevation variance density :math:`S_\zeta(\omega)`
[m^2 s/rad] for angular frequency :math:`\omega` [rad/s], so that
:math:`m_0 = \int_0^\infty S_\zeta\,d\omega` is the elevation variance [m^2] and
:math:`H_{m0} = 4\sqrt{m_0}` [m]. Spectral moments are in the angular-frequency convention
:math:`m_n = \int_0^\infty \omega^n S_\zeta(\omega)\,d\omega` [m^2 (rad/s)^n].

Names (IEC TS 62600-2 / IEC TS 62600-101 and ocean-energy practice)
-------------------------------------------------------------------
* :class:`Bretschneider` -- the two-parameter Bretschneider / ITTC (1978) spectrum, eq. (3.18),
  also called the *modified Pierson-Moskowitz* spectrum in IEC TS 62600-101.
  :data:`PiersonMoskowitz` and :data:`ITTC` are aliases of the same class.
* :class:`Jonswap` -- the JONSWAP spectrum (Hasselmann et al. 1973) in the ITTC form of
  eqs. (3.20)-(3.22), peak-enhancement factor ``gamma`` (3.3) and width parameters
  ``sigma_a``/``sigma_b`` (0.07/0.09).
* :class:`TabulatedSpectrum` -- a user or measured spectrum given as a table.

Derived quantities follow IEC TS 62600-101: ``hm0 = 4 sqrt(m0)``, energy period
``Te = 2 pi m_-1/m0``, mean period ``T1 = T01 = 2 pi m0/m1``, zero-crossing period
``Tz = T02 = 2 pi sqrt(m0/m2)``, peak frequency ``omega_p`` (rad/s) and peak period
``Tp = 2 pi / omega_p``; the omnidirectional power per metre of crest is
``P = rho g int c_g(omega; h) S(omega) domega`` [W/m], eq. (3.24).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import special

from ._spectrum import (  # noqa: F401 - the public face of the spectra
    EXACT_T1_OVER_TZ,
    THESIS_T1_OVER_TZ,
    THESIS_TP_OVER_T1,
    WaveSpectrum,
    _check_omega,
    check_height,
    check_period,
    check_ranged,
)
from .jonswap import Jonswap
from .tabulated import TabulatedSpectrum

__all__ = [
    "EXACT_T1_OVER_TZ",
    "ITTC",
    "THESIS_T1_OVER_TZ",
    "THESIS_TP_OVER_T1",
    "Bretschneider",
    "Jonswap",
    "PiersonMoskowitz",
    "TabulatedSpectrum",
    "WaveSpectrum",
]


@dataclass(frozen=True)
class Bretschneider(WaveSpectrum):
    r"""Bretschneider / ITTC two-parameter spectrum, eq. (3.18).

    .. math::
        S(\omega) = \frac{172.75\,H_{1/3}^2}{\bar T^4}\,\omega^{-5}
                    \exp\!\left(-\frac{691}{\bar T^4}\,\omega^{-4}\right)

    with :math:`\bar T = T_1` the mean period. 172.75 = 691/16 makes
    :math:`m_0 = H_{1/3}^2/16` exactly; 691 makes the spectral T1 equal :math:`\bar T` to
    5e-5. The spectrum is parametrised by the zero-crossing period ``tz`` (Appendix A gives
    :math:`\bar T_z`) and converted with eq. (3.19), :math:`\bar T = (1.410/1.296)\,\bar T_z`,
    by default (``t1_over_tz=THESIS_T1_OVER_TZ``) -- the thesis's own value, which reproduces
    its Table 4.3. The exact ratio of this spectral shape is 1.0864 (``EXACT_T1_OVER_TZ``,
    see docs/errata/waves.md); with the thesis ratio the spectral zero-crossing period is
    0.15 % longer than ``tz``.

    Aliases: :data:`PiersonMoskowitz` (modified Pierson-Moskowitz, IEC TS 62600-101) and
    :data:`ITTC`.

    Parameters
    ----------
    hs : float
        Significant wave height H_1/3 (= Hm0 for this spectrum) [m], in
        :data:`HEIGHT_RANGE_M` (1e-6 ... 1e3 m).
    tz : float
        Mean zero-crossing period T_z [s], in :data:`PERIOD_RANGE_S` (0.01 ... 1000 s).
    t1_over_tz : float, optional
        Ratio T1/Tz used to obtain the mean period T-bar of eq. (3.18) from ``tz``
        (0.5 ... 2).
    """

    hs: float
    tz: float
    t1_over_tz: float = THESIS_T1_OVER_TZ

    A_COEFF: ClassVar[float] = 172.75
    B_COEFF: ClassVar[float] = 691.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "hs", check_height("hs", self.hs))
        object.__setattr__(self, "tz", check_period("tz", self.tz))
        object.__setattr__(self, "t1_over_tz",
                           check_ranged("t1_over_tz", self.t1_over_tz, "", 0.5, 2.0))

    @classmethod
    def from_mean_period(
        cls, hs: float, t1: float, *, t1_over_tz: float = THESIS_T1_OVER_TZ
    ) -> Bretschneider:
        """Build from the mean period T-bar = T1 [s] of eq. (3.18) directly.

        Parameters
        ----------
        hs : float
            Significant wave height [m].
        t1 : float
            Mean wave period T-bar [s].
        t1_over_tz : float, optional
            Conversion used for the stored ``tz`` (eq. 3.19).
        """
        t1 = check_period("t1", t1)
        r = check_ranged("t1_over_tz", t1_over_tz, "", 0.5, 2.0)
        return cls(hs=hs, tz=t1 / r, t1_over_tz=r)

    @classmethod
    def from_peak_period(
        cls, hs: float, tp: float, *, t1_over_tz: float = THESIS_T1_OVER_TZ
    ) -> Bretschneider:
        """Build from the peak period with eq. (3.21), T-bar = T_p / 1.296.

        Parameters
        ----------
        hs : float
            Significant wave height [m].
        tp : float
            Peak period T_p [s].
        t1_over_tz : float, optional
            Conversion used for the stored ``tz`` (eq. 3.19).
        """
        tp = check_period("tp", tp)
        return cls.from_mean_period(hs, tp / THESIS_TP_OVER_T1, t1_over_tz=t1_over_tz)

    @property
    def t1(self) -> float:
        """Mean period T-bar entering eq. (3.18) [s]."""
        return self.t1_over_tz * self.tz

    @property
    def _a(self) -> float:
        return self.A_COEFF * self.hs**2 / self.t1**4

    @property
    def _b(self) -> float:
        return self.B_COEFF / self.t1**4

    def density(self, omega: ArrayLike) -> NDArray[np.float64]:
        """Elevation variance density S(omega) [m^2 s/rad] at omega [rad/s]; 0 at omega = 0."""
        w = _check_omega(omega)
        out = np.zeros_like(w)
        pos = w > 0.0
        wp = w[pos]
        out[pos] = self._a * wp**-5 * np.exp(-self._b * wp**-4)
        return out

    def moment(self, n: float) -> float:
        r"""Closed form :math:`m_n = \tfrac{A}{4} B^{(n-4)/4}\,\Gamma(1 - n/4)`, n < 4."""
        n = float(n)
        if not n < 4.0:
            raise ValueError(
                f"moment order n must be < 4 for Bretschneider (omega^-5 tail), got {n!r}"
            )
        return self._a / 4.0 * self._b ** ((n - 4.0) / 4.0) * special.gamma(1.0 - n / 4.0)

    def cumulative(self, omega: ArrayLike) -> NDArray[np.float64]:
        r"""Closed form :math:`\Phi(\omega) = \tfrac{A}{4B}\exp(-B\omega^{-4})` [m^2]."""
        w = _check_omega(omega)
        out = np.zeros_like(w)
        pos = w > 0.0
        out[pos] = self._a / (4.0 * self._b) * np.exp(-self._b * w[pos] ** -4)
        return out

    @property
    def peak_frequency(self) -> float:
        """omega_p = (4 B / 5)^(1/4) [rad/s]."""
        return (0.8 * self._b) ** 0.25


#: Alias: the modified Pierson-Moskowitz spectrum of IEC TS 62600-101 is the Bretschneider.
PiersonMoskowitz = Bretschneider
#: Alias: ITTC (1978) two-parameter spectrum.
ITTC = Bretschneider
