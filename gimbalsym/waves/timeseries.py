r"""Irregular (random-phase) time series of surface elevation and wave slope.

Linear superposition of regular components (thesis Section 3.2.2, eqs. 3.7-3.9):

.. math::
    \zeta(t) = \sum_{j=1}^{N} a_j \cos(\omega_j t + \varphi_j), \qquad
    a_j = \sqrt{2 S(\omega_j)\,\Delta\omega}, \qquad \omega_j = j\,\Delta\omega,

with independent phases :math:`\varphi_j \sim U[0, 2\pi)` drawn from
``numpy.random.default_rng(seed)``; the wave slope uses :math:`k_j a_j` (eq. 3.9). With
``random_amplitudes=True`` the amplitudes are additionally Rayleigh distributed
(:math:`a_j \sqrt{-\ln u_j}`, u uniform), which makes the process exactly Gaussian.

For a uniformly spaced ``t`` the sum is evaluated with one inverse real FFT; otherwise with
a chunked matrix product. Both give the same values for the same seed. The record repeats
with period :math:`2\pi/\Delta\omega`.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..validation import check_array, check_choice, check_number, check_positive
from .dispersion import G, wavenumber
from .spectra import WaveSpectrum

__all__ = ["component_frequencies", "realisation"]

_QUANTITIES = ("elevation", "slope")


def component_frequencies(
    spectrum: WaveSpectrum, *, domega: float | None = None, omega_max: float | None = None
) -> NDArray[np.float64]:
    """Component frequencies ``j * domega``, j = 1..N [rad/s], used by :func:`realisation`.

    Defaults: ``domega = omega_p / 200`` (record period 200 Tp) and ``omega_max`` such that
    the discarded high-frequency variance is below 1e-6 of the total (at least 8 omega_p).
    """
    wp = spectrum.peak_frequency
    dw = wp / 200.0 if domega is None else check_positive("domega", domega, "rad/s")
    if omega_max is None:
        wmax = 8.0 * wp
        total = spectrum.variance
        while total - float(spectrum.cumulative(wmax)) > 1e-6 * total and wmax < 1e3 * wp:
            wmax *= 1.5
    else:
        wmax = check_positive("omega_max", omega_max, "rad/s")
    n = max(int(math.ceil(wmax / dw)), 1)
    return dw * np.arange(1, n + 1)


def realisation(
    spectrum: WaveSpectrum,
    t: ArrayLike,
    *,
    seed: int | np.random.Generator | None,
    quantity: str = "elevation",
    domega: float | None = None,
    omega_max: float | None = None,
    random_amplitudes: bool = False,
    depth: float = np.inf,
    g: float = G,
) -> NDArray[np.float64]:
    """One random-phase realisation of the sea surface at a fixed point.

    Parameters
    ----------
    spectrum : WaveSpectrum
        Elevation spectrum S(omega) [m^2 s/rad].
    t : array_like
        Times [s] (any shape; uniformly spaced 1-D arrays use the FFT path).
    seed : int, numpy.random.Generator or None
        Seed or generator for the phases (``None``: fresh OS entropy, not reproducible).
    quantity : {"elevation", "slope"}, optional
        Surface elevation zeta [m] or wave slope alpha [rad] (amplitudes k a, eq. 3.9).
    domega : float, optional
        Component spacing [rad/s]; default ``omega_p / 200``. For a uniform ``t`` the FFT
        path rounds it down so that 2 pi / (domega dt) is an integer.
    omega_max : float, optional
        Highest component frequency [rad/s] (default: see :func:`component_frequencies`).
        On the FFT path it is capped at the Nyquist frequency pi/dt.
    random_amplitudes : bool, optional
        Rayleigh-distributed amplitudes instead of deterministic ones.
    depth : float, optional
        Water depth [m] for the slope wavenumbers; ``np.inf`` for deep water.
    g : float, optional
        Gravitational acceleration [m/s^2].

    Returns
    -------
    numpy.ndarray
        Time series shaped like ``t`` [m or rad].
    """
    check_choice("quantity", quantity, _QUANTITIES)
    h = check_number("depth", depth, "m", lower=0.0, upper=np.inf, lower_inclusive=False)
    tt = np.asarray(t, dtype=float)
    if tt.size == 0:
        return np.zeros(tt.shape)
    check_array("t", tt.ravel(), "s")
    rng = seed if isinstance(seed, np.random.Generator) else np.random.default_rng(seed)
    flat = tt.ravel()

    uniform = False
    dt = 0.0
    if flat.size >= 2:
        steps = np.diff(flat)
        dt = float(steps.mean())
        uniform = dt > 0 and bool(np.allclose(steps, dt, rtol=1e-9, atol=1e-12 * abs(dt)))

    wp = spectrum.peak_frequency
    dw = wp / 200.0 if domega is None else check_positive("domega", domega, "rad/s")
    if uniform:
        n_fft = int(math.ceil(2.0 * math.pi / (dw * dt) - 1e-9))
        n_fft = max(n_fft + (n_fft % 2), 2 * ((flat.size + 1) // 2))
        dw = 2.0 * math.pi / (n_fft * dt)
        omega = component_frequencies(spectrum, domega=dw, omega_max=omega_max)
        omega = omega[omega < (math.pi / dt) * (1.0 - 1e-12)]  # below Nyquist
    else:
        omega = component_frequencies(spectrum, domega=dw, omega_max=omega_max)

    amp = np.sqrt(2.0 * spectrum.density(omega) * dw)
    phase = rng.uniform(0.0, 2.0 * math.pi, size=omega.size)
    if random_amplitudes:
        amp = amp * np.sqrt(-np.log1p(-rng.uniform(0.0, 1.0, size=omega.size)))
    if quantity == "slope":
        amp = amp * wavenumber(omega, h, g=g)

    if uniform:
        t0 = float(flat[0])
        spec = np.zeros(n_fft // 2 + 1, dtype=complex)
        j = np.rint(omega / dw).astype(int)
        spec[j] = 0.5 * n_fft * amp * np.exp(1j * (phase + omega * t0))
        series = np.fft.irfft(spec, n=n_fft)[: flat.size]
    else:
        series = np.empty(flat.size)
        chunk = max(1, 2_000_000 // max(omega.size, 1))
        for start in range(0, flat.size, chunk):
            ts = flat[start : start + chunk]
            series[start : start + chunk] = np.cos(np.outer(ts, omega) + phase) @ amp
    return series.reshape(tt.shape)
