"""Plots of a campaign dataset like the thesis's Chapter 5 figures.

RMS vs frequency: Figs 5.17 (A1), 5.21 (A2), 5.25 (A3), 5.29 (B1), 5.33 (B2), 5.37 (B3);
mean generated power at mu = 30/45/60 deg: Figs 5.43-5.45 (B3); time histories: Figs
5.18-5.20 (A1), 5.22-5.24 (A2), 5.26-5.28 (A3), 5.30-5.32 (B1), 5.34-5.36 (B2), 5.38-5.40
(B3).

matplotlib is imported inside the functions (the backend is the caller's choice); every
figure is written atomically.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ..files import atomic_savefig

RMS_FIGURES = {"A1": "5.17", "A2": "5.21", "A3": "5.25", "B1": "5.29", "B2": "5.33",
               "B3": "5.37"}
"""Thesis figure of each Table 5.2 case's RMS-vs-frequency plot."""

HISTORY_FIGURES = {"A1": "5.18-5.20", "A2": "5.22-5.24", "A3": "5.26-5.28",
                   "B1": "5.30-5.32", "B2": "5.34-5.36", "B3": "5.38-5.40"}
"""Thesis figures of each case's time histories."""

_SYMBOL = {"theta_p": r"\theta_p", "phi_p": r"\phi_p"}


def _sym(c: str) -> str:
    return _SYMBOL.get(c, c.replace("_", r"\_"))


def _cf(ds: Any, table: dict[str, str], prefix: str = "Fig.") -> str:
    fig = table.get(str(ds.attrs.get("case", "")))
    return f" (cf. thesis {prefix} {fig})" if fig else ""


def _pyplot():
    import matplotlib.pyplot as plt

    return plt


def _save(fig, path: str | Path) -> Path:
    plt = _pyplot()
    try:
        return atomic_savefig(fig, path, format="png", dpi=110)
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
                    label=rf"$\mu$ = {mu:g}$^\circ$")
        ax.set_xlabel(r"excitation frequency $\Omega$ [Hz]")
        ax.set_ylabel(rf"RMS ${_sym(c)}$ [deg]")
        ax.grid(True, alpha=0.3)
    axes[0][-1].legend(fontsize=8)
    fig.suptitle(_title(ds) + _cf(ds, RMS_FIGURES), fontsize=10)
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
            ax.plot(f, 1e3 * sel[f"mean_P_{kind}_{c}"].values, "o-", label=rf"${_sym(c)}$")
        ax.plot(f, 1e3 * sel[f"mean_P_{kind}"].values, "k--", label="total")
        ax.set_title(rf"$\mu$ = {mu:g}$^\circ$", fontsize=9)
        ax.set_xlabel(r"excitation frequency $\Omega$ [Hz]")
        label = {"elec": "electrical", "pto": "mechanical PTO",
                 "thesis": r"thesis eqs 5.18-5.19 ($V^2/R_t$)"}.get(kind, kind)
        ax.set_ylabel(f"mean {label} power [mW]")
        ax.grid(True, alpha=0.3)
    axes[0][-1].legend(fontsize=8)
    power_figs = {"B3": "5.43-5.45"} if kind in ("elec", "thesis") else {}
    fig.suptitle(_title(ds) + _cf(ds, power_figs, "Figs"), fontsize=10)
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
        ax.plot(t, np.degrees(sel[c].values.astype(float)), lw=0.8, label=rf"${_sym(c)}$")
    ax.set_xlabel("time $t$ [s]")
    ax.set_ylabel("angle [deg]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"{_title(ds)}: {float(sel['frequency']):g} Hz, "
                 rf"$\mu$ = {float(sel['heading']):g}$^\circ$"
                 + _cf(ds, HISTORY_FIGURES, "Figs"), fontsize=10)
    fig.tight_layout()
    return _save(fig, path)
