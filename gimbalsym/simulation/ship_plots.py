"""Plots of the Chapter 6 grid like thesis Figs 6.8-6.16, 6.20-6.25, 6.26-6.28, 6.29-6.30.

``results`` is ``{(model, config): xarray.Dataset}`` of :func:`.ship_campaign.run_ship_grid`.
matplotlib is imported inside the functions (the backend is the caller's choice); with a
``path`` the figure is drawn on an Agg canvas of its own (no pyplot: the window
machinery is not needed for a file), written atomically and dropped; without one it is a
pyplot figure, returned.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib import ticker
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ..constants import KNOT
from ..files import atomic_savefig
from ..numeric.loader import load_model
from ..ship.catalogue import get_ship
from ..ship.stf import froude_number
from ..waves.encounter import encounter_frequency
from .thesis_pto import thesis_power_factor

__all__ = ["PLOT_FILES", "plot_history", "plot_pendulum_rms", "plot_power", "plot_transfer",
           "write_plots"]

PLOT_FILES = ("ch6_transfer.png", "ch6_pendulum_rms.png", "ch6_power.png", "ch6_history.png")

#: Legend text size [pt]: readable in a thesis-width figure at the saved dpi.
LEGEND_FONTSIZE = 9.0

#: Physical y-scale of a panel that is zero by symmetry (roll in head / following seas,
#: the phi_p pendulum there): its lines are drawn on [0, this] instead of autoscaling
#: onto round-off.  Roll transfer function Phi_a/(k zeta_a) [-] and RMS [deg].
SYMMETRY_FLOOR = {"tf_roll": 0.1, "rms_phi_p": 0.1}

#: Below this fraction of its physical floor a panel's data are round-off.
_ROUND_OFF = 1e-6

#: What the thesis reading of the PTO is (a second title line).
_THESIS_READING = ("\nP_thesis = (k_e N qd)^2/R_t computed afterwards from a run without "
                   "generators in the dynamics: not energy-consistent")

_STYLE = {"ship_gimbal_2dof": "--", "ship_full_gimbal": "-", "gimbal_2dof": ":",
          "full_gimbal": "-."}
_MARK = {"bare": "s", "locked": "x", "free": "o", "pto": "^", "pto_thesis": "v"}


def _figure(path: str | Path | None, nrows: int, ncols: int, **kw: Any) -> tuple[Any, Any]:
    """``(figure, axes)``: a pyplot figure to return (``path`` None), else a bare
    :class:`~matplotlib.figure.Figure` drawn on its own Agg canvas by :func:`_finish`."""
    figsize = kw.pop("figsize")
    if path is None:
        import matplotlib.pyplot as plt

        return plt.subplots(nrows, ncols, figsize=figsize, **kw)
    fig = Figure(figsize=figsize)
    return fig, fig.subplots(nrows, ncols, **kw)


def _finish(fig: Any, path: str | Path | None) -> Any:
    if path is None:
        return fig
    FigureCanvasAgg(fig)  # a file: the Agg canvas whatever the session's backend
    # zlib level 1: a quarter of the encoding time of the default 6, lossless
    return atomic_savefig(fig, path, format="png", dpi=100, pil_kwargs={"compress_level": 1})


def zero_by_symmetry(heading_deg: float) -> bool:
    """Roll (and the athwartships pendulum angle) vanish by port-starboard symmetry in head
    (180 deg) and following (0 deg) seas: the wave forcing has no roll moment there."""
    return bool(abs(np.sin(np.radians(heading_deg))) < 1e-9)


def _symmetry_floor(ax: Any, var: str, h: float) -> None:
    """Draw a panel that is zero by symmetry on its physical scale (in the plotted unit),
    and say so."""
    floor = SYMMETRY_FLOOR.get(var)
    if floor is None or not zero_by_symmetry(h):
        return
    data = [np.abs(np.asarray(line.get_ydata(), float)) for line in ax.get_lines()]
    top = max((float(np.nanmax(d)) for d in data if d.size and np.isfinite(d).any()),
              default=0.0)
    if top > _ROUND_OFF * floor:
        return  # a real (non-symmetric) response: leave the autoscale
    ax.set_ylim(-0.05 * floor, floor)
    ax.text(0.5, 0.5, "zero by symmetry\n(head / following seas)", transform=ax.transAxes,
            ha="center", va="center", fontsize=LEGEND_FONTSIZE, color="0.35")


def _legend(fig: Any, axes: Any) -> int:
    """One readable legend for the figure, below the panels (the labels of every panel);
    returns its number of rows."""
    handles, labels = {}, []
    for ax in np.ravel(axes):
        for hnd, lab in zip(*ax.get_legend_handles_labels(), strict=True):
            if lab not in handles:
                handles[lab] = hnd
                labels.append(lab)
    if not labels:
        return 0
    ncol = min(4, len(labels))
    fig.legend([handles[lab] for lab in labels], labels, loc="lower center",
               bbox_to_anchor=(0.5, 0.005), ncol=ncol, fontsize=LEGEND_FONTSIZE)
    return -(-len(labels) // ncol)


def _layout(fig: Any, nrows: int, ncols: int, *, title_lines: int, legend_rows: int,
            right_in: float = 0.2, panel_titles: bool = True, top_axis: bool = False) -> None:
    """Fixed margins [in] around a grid of panels (tick labels, axis labels, titles, the
    legend below).  Not ``layout="constrained"``: that measures every tick label's extent
    several times per figure and was most of the time of writing these plots; these
    panels' labels are short, so fixed room is enough.  ``top_axis``: room for the
    encounter-frequency axis above the first row (:func:`_encounter_axis`)."""
    w, h = fig.get_size_inches()
    left, gap_w, gap_h = 0.8, 0.8, 0.45
    top = 0.2 + 0.25 * title_lines + (0.3 if panel_titles else 0.0) + 0.45 * top_axis
    bottom = 0.55 + (0.22 * legend_rows + 0.15 if legend_rows else 0.0)
    aw = (w - left - right_in - (ncols - 1) * gap_w) / ncols
    ah = (h - top - bottom - (nrows - 1) * gap_h) / nrows
    fig.subplots_adjust(left=left / w, right=1 - right_in / w, top=1 - top / h,
                        bottom=bottom / h, wspace=gap_w / aw, hspace=gap_h / ah)


def _speed(ds: Any) -> float:
    """The ship speed of a run [m/s] (0 at rest, and for files written before speeds)."""
    return float(ds.attrs.get("speed_m_s", 0.0))


def _under_way(ds: Any) -> str:
    """``""`` at rest; under way, a title line with the speed in kn and m/s and the
    Froude number on the ship's waterline length."""
    U = _speed(ds)
    if U == 0.0:
        return ""
    ship = get_ship(json.loads(ds.attrs.get("settings", "{}")).get("ship",
                                                                   "hms_queen_mary_model"))
    fn = froude_number(speed=U, length=ship.length_wl)
    return f"\nunder way at {U / KNOT:.3g} kn ({U:.3g} m/s), Fn = {fn:.3f}"


def _encounter_axis(ax: Any, speed: float, heading_deg: float) -> None:
    """Label the wave-frequency ticks of ``ax`` with their encounter frequencies on a top
    axis (eq. 3.27, |omega_e|).  Tick labels, not a secondary scale: in following seas
    omega_e(omega) is not monotonic, so no inverse exists."""
    lo, hi = ax.get_xlim()
    ticks = np.array([v for v in ax.get_xticks() if lo <= v <= hi and v >= 0.0])
    fe = encounter_frequency(2 * np.pi * ticks, speed=speed, heading_deg=heading_deg) / (
        2 * np.pi)
    top = ax.twiny()
    top.set_xlim(lo, hi)
    top.set_xticks(ticks, [f"{v:.2f}" for v in fe])
    top.set_xlabel("encounter frequency [Hz]")


def _under_way_axes(results: Mapping[tuple[str, str], Any], axes: Any,
                    heads: list[float]) -> tuple[float, str]:
    """Under way: the encounter-frequency axis above each column's first panel; returns
    the speed [m/s] and the title line of :func:`_under_way` (0 and ``""`` at rest,
    where nothing is drawn)."""
    ds = next(iter(results.values()))
    speed = _speed(ds)
    if speed != 0.0:
        for j, h in enumerate(heads):
            _encounter_axis(axes[0, j], speed, h)
    return speed, _under_way(ds)


def _headings(results: Mapping[tuple[str, str], Any]) -> list[float]:
    return [float(h) for h in next(iter(results.values()))["heading"].values]


def _line(ax: Any, ds: Any, var: str, h: float, label: str, scale: float = 1.0) -> None:
    ax.plot(ds["frequency"].values, scale * ds[var].sel(heading=h).values,
            _STYLE.get(ds.attrs["model"], "-"), marker=_MARK.get(ds.attrs["config"], "."),
            ms=4, label=label)


def plot_transfer(results: Mapping[tuple[str, str], Any], path: str | Path | None = None
                  ) -> Any:
    """Heave, pitch, roll transfer functions (rows) per heading (columns): Figs 6.8-6.16."""
    heads = _headings(results)
    rows = (("tf_heave", "heave Z_a/zeta_a [m/m]"), ("tf_pitch", "pitch Theta_a/(k zeta_a)"),
            ("tf_roll", "roll Phi_a/(k zeta_a)"))
    # one frequency axis per column (its labels drawn once, at the bottom)
    fig, axes = _figure(path, 3, len(heads), figsize=(4.2 * len(heads), 9.5), squeeze=False,
                        sharex="col")
    for (m, c), ds in results.items():
        if ds.attrs.get("coupling") == "one-way" and c != "free":
            continue  # one-way ship motion is the bare hull's; draw it once
        for j, h in enumerate(heads):
            for i, (var, _) in enumerate(rows):
                _line(axes[i, j], ds, var, h, f"{m} {c}")
    for j, h in enumerate(heads):
        axes[0, j].set_title(f"wave heading {h:g} deg")
        for i, (var, lab) in enumerate(rows):
            axes[i, j].set_ylabel(lab)
            axes[i, j].grid(alpha=0.3)
            _symmetry_floor(axes[i, j], var, h)
        axes[-1, j].set_xlabel("wave frequency [Hz]")
    speed, under = _under_way_axes(results, axes, heads)
    rows_legend = _legend(fig, axes)
    fig.suptitle("Ship motion transfer functions (cf. thesis Figs 6.8-6.16)" + under)
    _layout(fig, 3, len(heads), title_lines=1 + bool(under), legend_rows=rows_legend,
            top_axis=bool(speed))
    return _finish(fig, path)


def plot_pendulum_rms(results: Mapping[tuple[str, str], Any], path: str | Path | None = None
                      ) -> Any:
    """Pendulum RMS [deg] without / with PTO per heading: Figs 6.20-6.25."""
    heads = _headings(results)
    fig, axes = _figure(path, 2, len(heads), figsize=(4.2 * len(heads), 7), squeeze=False,
                        sharex="col")
    for (m, c), ds in results.items():
        if c not in ("free", "pto", "pto_thesis"):
            continue
        for j, h in enumerate(heads):
            for i, q in enumerate(("theta_p", "phi_p")):
                _line(axes[i, j], ds, f"rms_{q}", h, f"{m} {c}", np.degrees(1.0))
    for j, h in enumerate(heads):
        axes[0, j].set_title(f"wave heading {h:g} deg")
        axes[0, j].set_ylabel("theta_p RMS [deg]")
        axes[1, j].set_ylabel("phi_p RMS [deg]")
        axes[1, j].set_xlabel("wave frequency [Hz]")
        for ax in axes[:, j]:
            ax.grid(alpha=0.3)
        _symmetry_floor(axes[1, j], "rms_phi_p", h)
    speed, under = _under_way_axes(results, axes, heads)
    rows_legend = _legend(fig, axes)
    fig.suptitle("Pendulum RMS without / with PTO (cf. thesis Figs 6.20-6.25)" + under)
    _layout(fig, 2, len(heads), title_lines=1 + bool(under), legend_rows=rows_legend,
            top_axis=bool(speed))
    return _finish(fig, path)


def _plain_log_labels(ax: Any) -> None:
    """Log-axis tick labels as plain text (``0.001``, ``1``), not mathtext: parsing the
    default ``10^{-3}`` labels (pyparsing) took longer than drawing the rest of the figure.
    Minor ticks at 2 and 5 of each decade (not 2-9: each tick is a set of artists, and the
    figure's six decades made them most of its drawing time)."""
    ax.yaxis.set_major_formatter(ticker.FuncFormatter(lambda v, _: f"{v:g}"))
    ax.yaxis.set_minor_locator(ticker.LogLocator(subs=(2.0, 5.0)))
    ax.yaxis.set_minor_formatter(ticker.LogFormatter(labelOnlyBase=False))


def plot_power(results: Mapping[tuple[str, str], Any], path: str | Path | None = None) -> Any:
    """Mean generated power [W] per heading, both PTO readings: Figs 6.26-6.28."""
    heads = _headings(results)
    fig, axes = _figure(path, 1, len(heads), figsize=(4.2 * len(heads), 4.4), squeeze=False)
    for (m, c), ds in results.items():
        var = {"pto": "mean_P_elec", "pto_thesis": "mean_P_thesis"}.get(c)
        if var is None or var not in ds:
            continue
        for j, h in enumerate(heads):
            _line(axes[0, j], ds, var, h, f"{m} {var[7:]}")
    for j, h in enumerate(heads):
        axes[0, j].set_title(f"wave heading {h:g} deg")
        axes[0, j].set_xlabel("wave frequency [Hz]")
        axes[0, j].set_yscale("log")
        _plain_log_labels(axes[0, j])
        axes[0, j].grid(alpha=0.3)
    axes[0, 0].set_ylabel("mean power, last 30 s [W]")
    speed, under = _under_way_axes(results, axes, heads)
    rows_legend = _legend(fig, axes)
    fig.suptitle("Mean generated power: P_elec (connected) and P_thesis (eqs 5.18-5.19)"
                 + _THESIS_READING + under)
    _layout(fig, 1, len(heads), title_lines=2 + bool(under), legend_rows=rows_legend,
            top_axis=bool(speed))
    return _finish(fig, path)


def plot_history(ds: Any, path: str | Path | None = None, *, frequency_hz: float = 0.9,
                 heading_deg: float = 165.0) -> Any:
    """Pendulum angles and generated power vs time at one wave (Figs 6.29-6.30)."""
    sel = ds.sel(frequency=frequency_hz, heading=heading_deg, method="nearest")
    t = sel["time"].values
    fig, axes = _figure(path, 2, 1, figsize=(9, 5.5), sharex=True)
    for q in ("theta_p", "phi_p"):
        if q in sel:
            axes[0].plot(t, np.degrees(sel[q].values), lw=0.8, label=q)
    model = load_model(ds.attrs.get("catalogue", ds.attrs.get("model")))
    params = model.parameter_dict(model.parameter_vector(json.loads(ds.attrs.get("parameters",
                                                                                 "{}"))))
    factor = thesis_power_factor(params)
    for q in ("theta_p", "phi_p"):
        if f"{q}_dot" in sel:
            axes[1].plot(t, factor * sel[f"{q}_dot"].values ** 2, lw=0.8, label=f"P {q}")
    axes[0].set_ylabel("pendulum angle [deg]")
    axes[1].set_ylabel("(k_e N qd)^2/R_t [W]")
    axes[1].set_xlabel("time [s]")
    for ax in axes:
        ax.grid(alpha=0.3)
        # beside the panel: loc="best" scans every sample of the long histories
        ax.legend(fontsize=LEGEND_FONTSIZE, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    thesis = ds.attrs.get("config") == "pto_thesis"
    f, h, under = float(sel["frequency"]), float(sel["heading"]), _under_way(ds)
    if under:  # the wave met at its encounter frequency
        fe = encounter_frequency(2 * np.pi * f, speed=_speed(ds), heading_deg=h) / (2 * np.pi)
        under += f", encounter frequency {float(fe):.3g} Hz"
    fig.suptitle(f"{ds.attrs.get('model')} {ds.attrs.get('config')}: "
                 f"{f:g} Hz, wave heading {h:g} deg "
                 "(cf. thesis Figs 6.29-6.30)" + (_THESIS_READING if thesis else "") + under,
                 fontsize=10)  # the long second line fits the width
    _layout(fig, 2, 1, title_lines=(2 if thesis else 1) + bool(under), legend_rows=0,
            right_in=1.2, panel_titles=False)
    return _finish(fig, path)


def write_plots(results: Mapping[tuple[str, str], Any], out_dir: str | Path, *,
                history: tuple[str, str] = ("ship_full_gimbal", "pto_thesis"),
                frequency_hz: float = 0.9, heading_deg: float = 165.0) -> list[Path]:
    """The four figures of :data:`PLOT_FILES` into ``out_dir``."""
    out = Path(out_dir)
    paths = [plot_transfer(results, out / PLOT_FILES[0]),
             plot_pendulum_rms(results, out / PLOT_FILES[1]),
             plot_power(results, out / PLOT_FILES[2])]
    # another model's run of the same configuration, else one whose pendulum moves (a
    # locked pendulum's history is a flat zero)
    key = history if history in results else next(
        (k for c in (history[1], "pto_thesis", "pto", "free") for k in results
         if k[1] == c and "theta_p" in results[k]), None)
    if key is not None and "time" in results[key].coords:
        paths.append(plot_history(results[key], out / PLOT_FILES[3],
                                  frequency_hz=frequency_hz, heading_deg=heading_deg))
    return paths
