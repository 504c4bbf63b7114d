"""A tabulated (user or measured) wave spectrum (see :mod:`gimbalsym.waves.spectra`)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import integrate

from ._spectrum import WaveSpectrum, _check_omega
from ._validate import depth_value, frequency_array, positive_scalar
from .dispersion import RHO, G, group_velocity


@dataclass(frozen=True, eq=False)
class TabulatedSpectrum(WaveSpectrum):
    """A user-supplied or measured spectrum, linearly interpolated; zero outside the table.

    Moments are integrated with the trapezoidal rule on the table's own nodes (the exact
    integral of the piecewise-linear ``omega^n S``).

    Parameters
    ----------
    omega : array_like
        Strictly increasing angular frequencies [rad/s], >= 0, at least 2 values.
    density : array_like
        Elevation variance density S(omega) [m^2 s/rad], finite and >= 0, same length.
    """

    omega: NDArray[np.float64]
    density_values: NDArray[np.float64]

    _max_moment_order: ClassVar[float] = np.inf

    def __init__(self, omega: ArrayLike, density: ArrayLike) -> None:
        w = np.array(omega, dtype=float)
        s = np.array(density, dtype=float)
        if w.ndim != 1 or s.ndim != 1 or w.size != s.size or w.size < 2:
            raise ValueError(
                "omega and density must be 1-D arrays of equal length >= 2, got shapes "
                f"{w.shape} and {s.shape}"
            )
        frequency_array("omega", w)
        if np.any(np.diff(w) <= 0.0):
            raise ValueError("omega must be strictly increasing (rad/s)")
        if np.any(~np.isfinite(s) | (s < 0.0)):
            raise ValueError("density must be finite and >= 0 m^2 s/rad")
        if not np.any(s > 0.0):
            raise ValueError("density must not be identically zero")
        w.setflags(write=False)
        s.setflags(write=False)
        object.__setattr__(self, "omega", w)
        object.__setattr__(self, "density_values", s)

    @classmethod
    def from_hz(cls, frequency: ArrayLike, density_hz: ArrayLike) -> TabulatedSpectrum:
        """Build from a spectrum in Hz: S(omega) = S_f(f) / (2 pi), omega = 2 pi f.

        Parameters
        ----------
        frequency : array_like
            Frequencies f [Hz].
        density_hz : array_like
            Variance density S_f [m^2/Hz].
        """
        f = np.asarray(frequency, dtype=float)
        return cls(2.0 * np.pi * f, np.asarray(density_hz, dtype=float) / (2.0 * np.pi))

    @classmethod
    def from_spectrum(cls, spectrum: WaveSpectrum, omega: ArrayLike) -> TabulatedSpectrum:
        """Tabulate another spectrum on the grid ``omega`` [rad/s]."""
        w = np.asarray(omega, dtype=float)
        return cls(w, spectrum.density(w))

    def __repr__(self) -> str:
        return (
            f"TabulatedSpectrum(n={self.omega.size}, omega=[{self.omega[0]:g}, "
            f"{self.omega[-1]:g}] rad/s, hm0={self.hm0:.4g} m)"
        )

    def density(self, omega: ArrayLike) -> NDArray[np.float64]:
        """Linearly interpolated S(omega) [m^2 s/rad]; 0 outside the tabulated range."""
        w = _check_omega(omega)
        return np.interp(w, self.omega, self.density_values, left=0.0, right=0.0)

    def moment(self, n: float) -> float:
        """Trapezoidal m_n on the table nodes [m^2 (rad/s)^n]; n < 0 needs omega[0] > 0."""
        n = float(n)
        w, s = self.omega, self.density_values
        if n < 0 and w[0] == 0.0:
            w, s = w[1:], s[1:]
        return float(integrate.trapezoid(w**n * s, w))

    def cumulative(self, omega: ArrayLike) -> NDArray[np.float64]:
        """Exact cumulative integral of the piecewise-linear density [m^2]."""
        w = _check_omega(omega)
        cum = integrate.cumulative_trapezoid(self.density_values, self.omega, initial=0.0)
        # inside a segment the integral of a linear function is quadratic: integrate exactly
        idx = np.clip(np.searchsorted(self.omega, w, side="right") - 1, 0, self.omega.size - 2)
        w0 = self.omega[idx]
        w1 = self.omega[idx + 1]
        s0 = self.density_values[idx]
        s1 = self.density_values[idx + 1]
        dx = np.clip(w, w0, w1) - w0
        slope = (s1 - s0) / (w1 - w0)
        inside = cum[idx] + s0 * dx + 0.5 * slope * dx**2
        out = np.where(w <= self.omega[0], 0.0, inside)
        return np.where(w >= self.omega[-1], cum[-1], out)

    @property
    def peak_frequency(self) -> float:
        """Tabulated frequency of the largest density [rad/s]."""
        return float(self.omega[int(np.argmax(self.density_values))])

    def power_per_crest(
        self, depth: float = np.inf, *, rho: float = RHO, g: float = G
    ) -> float:
        """Wave power per metre of crest [W/m], trapezoidal on the table nodes, eq. (3.24)."""
        h = float(depth_value(depth))
        rho = positive_scalar("rho", rho, "kg/m^3")
        g = positive_scalar("g", g, "m/s^2")
        w, s = self.omega, self.density_values
        if w[0] == 0.0 and math.isinf(h):
            w, s = w[1:], s[1:]
        return rho * g * float(integrate.trapezoid(group_velocity(w, h, g=g) * s, w))
