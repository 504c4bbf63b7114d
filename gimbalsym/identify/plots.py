"""Residual plots of a fit: the residuals in time, their autocorrelation and spectrum.

One row per (record, measured channel):

- residual ``model - measured`` against time [channel unit], with ``+-2 sigma`` of the
  noise level the fit used;
- its autocorrelation up to the Ljung-Box lags, with the 95 % band ``+-1.96 / sqrt(n)``
  of white noise (the test the trust verdict uses; its p-value in the title);
- its one-sided power spectral density (Welch, Hann windows of 256 samples, half
  overlap) [unit^2/Hz] against the flat level ``2 sigma^2 dt`` of white noise of the
  same variance: a peak is a mode or an excitation the model does not reproduce.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ..files import atomic_savefig
from .data import MeasuredRecord
from .result import FitResult

__all__ = ["RESIDUAL_PLOT", "plot_residuals"]

RESIDUAL_PLOT = "residuals.png"


def _welch(e: np.ndarray, dt: float, nperseg: int = 256) -> tuple[np.ndarray, np.ndarray]:
    """One-sided PSD [unit^2/Hz] by Welch's method: Hann windows of ``nperseg`` samples,
    half overlap, each segment's mean removed (``scipy.signal.welch``'s defaults; written
    out because importing scipy.signal costs more than the whole figure)."""
    n = min(nperseg, e.size)
    win = np.hanning(n + 1)[:-1]  # periodic Hann, as scipy's "hann"
    starts = range(0, e.size - n + 1, max(1, n // 2))
    segs = np.array([e[k:k + n] - e[k:k + n].mean() for k in starts]) * win
    psd = np.mean(np.abs(np.fft.rfft(segs, axis=1)) ** 2, axis=0) * (2.0 * dt / (win @ win))
    return np.fft.rfftfreq(n, dt), psd


def _acf(e: np.ndarray, lags: int) -> np.ndarray:
    e = e - e.mean()
    den = float(e @ e) or 1.0
    return np.array([float(e[k:] @ e[:e.size - k]) / den for k in range(1, lags + 1)])


def plot_residuals(result: FitResult, records: Sequence[MeasuredRecord],
                   path: str | Path) -> Path:
    """Write the residual figure of ``result`` (fitted to ``records``) to ``path`` (PNG,
    atomically) and return the path."""
    rows: list[tuple[MeasuredRecord, str, np.ndarray, float, Any]] = []
    tests = {(w.record, w.channel): w for w in result.whiteness}
    for rec, res, noise in zip(records, result.residuals, result.noise):
        for i, c in enumerate(rec.measured):
            rows.append((rec, c, res[i], noise[c], tests.get((rec.source, c))))
    fig = Figure(figsize=(12.0, 2.6 * len(rows) + 0.6))
    FigureCanvasAgg(fig)
    axes = np.atleast_2d(fig.subplots(len(rows), 3, squeeze=False))
    verdict = "trusted" if result.trusted else "NOT TRUSTED"
    fig.suptitle(f"{result.model}: residuals of the fit ({verdict})", fontsize=11)
    for (rec, c, e, sigma, test), (ax_t, ax_a, ax_f) in zip(rows, axes):
        unit = rec.units[c]
        ax_t.plot(rec.time, e, lw=0.6, color="C0", label="model - measured")
        ax_t.axhline(2 * sigma, color="k", lw=0.8, ls="--", label="+-2 sigma")
        ax_t.axhline(-2 * sigma, color="k", lw=0.8, ls="--")
        ax_t.set(xlabel="time [s]", ylabel=f"{c} residual [{unit}]")
        ax_t.set_title(f"{rec.source}: {c}", fontsize=9)
        lags = test.lags if test is not None else max(1, min(20, e.size // 10))
        k = np.arange(1, lags + 1)
        ax_a.bar(k, _acf(e, lags), width=0.6, color="C1", label="residual")
        band = 1.96 / np.sqrt(e.size)
        ax_a.axhspan(-band, band, color="0.85", zorder=0, label="95 % band, white")
        ax_a.axhline(0.0, color="k", lw=0.6)
        ax_a.set(xlabel="lag [samples]", ylabel="autocorrelation [-]")
        if test is not None:
            state = "white" if test.white else "NOT white"
            ax_a.set_title(f"Ljung-Box p = {test.p_value:.2g} ({state})", fontsize=9)
        f, psd = _welch(e, rec.dt)
        # DC and Nyquist bins left out: one-sided, they hold half the density
        ax_f.semilogy(f[1:-1], psd[1:-1], lw=0.8, color="C2", label="residual (Welch)")
        ax_f.axhline(2 * sigma**2 * rec.dt, color="k", lw=0.8, ls="--",
                     label="white noise of sigma")
        ax_f.set(xlabel="frequency [Hz]", ylabel=f"PSD [{unit}^2/Hz]")
        ax_f.set_title("spectrum", fontsize=9)
        for ax in (ax_t, ax_a, ax_f):
            ax.grid(True, lw=0.3)
            ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    return atomic_savefig(fig, Path(path), dpi=110)
