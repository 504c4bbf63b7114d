"""A sum of components that repeats, sampled on a uniform grid by one inverse FFT.

The equal-spacing seas (every ``w_k`` a whole multiple of ``2 pi / period``) of the
irregular-sea forces (:class:`~.irregular_waves.PhasorSum`) and of the wave elevation
(:meth:`~.irregular_waves.SeaComponents.elevation_on_grid`) are sampled this way: the
direct sum is O(components x samples) -- hours for a 3-hour run's elevation.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

__all__ = ["periodic_sum_on_grid"]


def periodic_sum_on_grid(coef: NDArray, phase: NDArray, omega: NDArray,
                         period_s: float | None, t0: float, step: float, n: int
                         ) -> NDArray | None:
    """``Re sum_k coef_ck e^{i (w_k t + p_k)}`` at ``t = t0 + j step``, ``j < n``, by
    inverse FFT.

    Parameters
    ----------
    coef
        Complex amplitudes ``(channels, components)``.
    phase
        Phases ``p_k`` [rad].
    omega
        Component frequencies [rad/s], each a whole multiple of ``2 pi / period_s``.
    period_s, t0, step, n
        Repeat period [s] (a whole number ``N`` of steps), first time [s], step [s] and
        number of samples.

    Returns
    -------
    numpy.ndarray or None
        ``(n, channels)``; ``None`` when the sum does not repeat on this grid (the caller
        sums directly).  The FFT is ``N * m`` long with the smallest whole ``m`` that puts
        every component below its Nyquist bin; every ``m``-th sample is kept (exact: the
        components above ``pi / step`` are not aliased), and a grid longer than the period
        repeats it exactly.
    """
    if period_s is None or omega.size == 0:
        return None
    N = int(round(period_s / step))
    ratio = omega * (period_s / (2.0 * math.pi))
    j = np.round(ratio).astype(np.int64)
    if (N < 1 or abs(N * step - period_s) > 1e-9 * period_s
            or not np.allclose(ratio, j, rtol=0.0, atol=1e-6) or np.any(j < 0)):
        return None
    top = int(np.max(j))
    m = max(1, (2 * top) // N)
    while top >= (N * m) // 2:  # strictly below the Nyquist bin (weighed once by irfft)
        m += 1
    M = N * m
    c = np.asarray(coef, dtype=complex) * np.exp(1j * (phase + omega * t0))[None, :]
    # Re sum_j c_j exp(2 pi i j k / M) as one real inverse FFT of all channels (half the
    # work of a complex one): irfft weighs the bins j >= 1 twice
    spec = np.zeros((c.shape[0], M // 2 + 1), dtype=complex)
    for r in range(c.shape[0]):
        np.add.at(spec[r], j, c[r])
    spec[:, 1:] *= 0.5
    grid = np.fft.irfft(spec * M, n=M, axis=1)[:, ::m]
    idx = slice(0, n) if n <= N else np.arange(n) % N
    return np.ascontiguousarray(grid[:, idx].T)
