"""Plots of a campaign dataset like thesis Figures 5.17/5.25, 5.43-5.45 and the time histories.

matplotlib is imported inside the functions (the backend is the caller's choice); every
figure is written atomically.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ..files import atomic_write


def _pyplot():
    import matplotlib.pyplot as plt

    return plt


def _save(fig, path: str | Path) -> Path:
    plt = _pyplot()
    try:
        return atomic_write(path, lambda p: fig.savefig(p, format="png", dpi=110))
    finally:
        plt.close(fig)


def _free(ds: Any) -> list[str]:
    return [c for c in ds.attrs.get("free", "theta_p,phi_p").split(",") if c]


def _title(ds: Any) -> str:
    return f"{ds.attrs.get('case_description', '')} - {ds.attrs.get('model', '')}"


def plot_rms(ds: Any, path: str | Path) -> Path:
    """RMS of the last 30 s vs frequency, one line per heading, one panel per free axis."""
    plt = _pyplot()
    free = _free(ds)
    fig, axes = plt.subplots(1, len(free), figsize=(5.5 * len(free), 4), squeeze=False)
    f = ds["frequency"].values
    for ax, c in zip(axes[0], free):
        for mu in ds["heading"].values:
            ax.plot(f, np.degrees(ds[f"rms_{c}"].sel(heading=mu).values), "o-",
                    label=f"mu = {mu:g} deg")
        ax.set_xlabel("excitation frequency [Hz]")
        ax.set_ylabel(f"RMS {c} [deg]")
        ax.grid(True, alpha=0.3)
    axes[0][-1].legend(fontsize=8)
    fig.suptitle(_title(ds) + " (cf. Figs 5.17, 5.25)", fontsize=10)
    fig.tight_layout()
    return _save(fig, path)


def plot_power(ds: Any, path: str | Path, *, headings: Sequence[float] = (30.0, 45.0, 60.0),
               kind: str = "elec") -> Path:
    """Mean generated power of the last 30 s vs frequency per axis and total (Figs 5.43-5.45)."""
    plt = _pyplot()
    avail = [h for h in headings if np.any(np.isclose(ds["heading"].values, h))]
    if not avail:
        avail = [float(ds["heading"].values[len(ds["heading"]) // 2])]
    fig, axes = plt.subplots(1, len(avail), figsize=(5 * len(avail), 4), squeeze=False)
    f = ds["frequency"].values
    for ax, mu in zip(axes[0], avail):
        sel = ds.sel(heading=mu, method="nearest")
        for c in _free(ds):
            ax.plot(f, 1e3 * sel[f"mean_P_{kind}_{c}"].values, "o-", label=c)
        ax.plot(f, 1e3 * sel[f"mean_P_{kind}"].values, "k--", label="total")
        ax.set_title(f"mu = {mu:g} deg", fontsize=9)
        ax.set_xlabel("excitation frequency [Hz]")
        label = {"elec": "electrical", "pto": "mechanical PTO",
                 "thesis": "thesis eq 5.18-5.19 (V^2/R_t)"}.get(kind, kind)
        ax.set_ylabel(f"mean {label} power [mW]")
        ax.grid(True, alpha=0.3)
    axes[0][-1].legend(fontsize=8)
    fig.suptitle(_title(ds) + " (cf. Figs 5.43-5.45)", fontsize=10)
    fig.tight_layout()
    return _save(fig, path)


def plot_history(ds: Any, path: str | Path, *, frequency_hz: float, heading_deg: float
                 ) -> Path:
    """Time history of the free coordinates at the nearest (frequency, heading)."""
    plt = _pyplot()
    sel = ds.sel(frequency=frequency_hz, heading=heading_deg, method="nearest")
    fig, ax = plt.subplots(figsize=(9, 3.5))
    t = ds["time"].values
    for c in _free(ds):
        ax.plot(t, np.degrees(sel[c].values.astype(float)), lw=0.8, label=c)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("angle [deg]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"{_title(ds)}: {float(sel['frequency']):g} Hz, "
                 f"mu = {float(sel['heading']):g} deg", fontsize=10)
    fig.tight_layout()
    return _save(fig, path)
