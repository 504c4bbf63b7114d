"""Labelled time histories, steady-state measures and CSV time-history files.

A run becomes an :class:`xarray.Dataset` on dimension ``time`` with the coordinates
[rad], velocities [rad/s], inputs, per-axis PTO torque and powers, friction power,
base power, energies and the running energy integrals; units are ``attrs["units"]``.
:func:`steady_state` reduces a run to the Section 5.5 measures over the last
``window`` seconds (30 s in the thesis; by default the whole excitation periods covering
30 s, :func:`steady_window`): RMS of each coordinate, mean mechanical and
electrical PTO power per axis and in total, peak and average peak.

netCDF result files are :mod:`gimbalsym.runner.netcdf`.  xarray is imported inside the
functions (``import gimbalsym`` stays light).
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path
from typing import Any

import numpy as np

from ..excitation import excitation_record
from ..files import atomic_write

STEADY_WINDOW = 30.0
"""Averaging window of the thesis's steady-state measures (last 30 s) [s]; the default
window of :func:`steady_state` is the whole excitation periods covering it
(:func:`steady_window`)."""

_UNITS = {"tau_pto": "N*m", "P_": "W", "cg_": "m", "kinetic": "J", "potential": "J", "W_": "J"}


def _unit(name: str, model) -> str:
    for spec in (*model.metadata.outputs, *model.metadata.inputs):
        if spec.name == name:
            return spec.unit
    for prefix, unit in _UNITS.items():
        if name.startswith(prefix):
            return unit
    return ""


def to_dataset(sim) -> Any:
    """:class:`xarray.Dataset` of a :class:`~.integrators.Simulation`."""
    import xarray as xr

    m = sim.system.model
    sig = sim.signals()
    data: dict[str, Any] = {}
    for i, name in enumerate(m.states):
        unit = "rad/s" if name.endswith("_dot") else "rad"
        data[name] = ("time", sim.x[:, i], {"units": unit})
    for name, val in sig.items():
        data[name] = ("time", np.asarray(val).ravel(), {"units": _unit(name, m)})
    for name, val in sim.work.items():
        data[name] = ("time", val, {"units": "J", "long_name": f"running integral {name}"})
    attrs = {
        "model": m.name,
        "system": sim.system.name,
        "locked": ",".join(sim.system.locked),
        "coordinates": ",".join(m.coordinates),
        "method": sim.method,
        "settings": json.dumps(dict(sim.settings)),
        "excitation": json.dumps(excitation_record(sim.excitation)),
        "parameters": json.dumps(m.parameter_dict(sim.p)),
        "status": sim.status,
        "trusted": int(sim.trusted),
        "reasons": "; ".join(sim.reasons),
    }
    if sim.error_estimate is not None:
        attrs["error_estimate"] = float(sim.error_estimate)
    return xr.Dataset(data, coords={"time": ("time", sim.t, {"units": "s"})}, attrs=attrs)


# -- steady-state measures -------------------------------------------------------------
def steady_window(sim) -> float:
    """Default averaging window of :func:`steady_state` [s]: whole excitation periods.

    The fewest whole periods ``T`` of a periodic excitation lasting at least
    :data:`STEADY_WINDOW` (30 s), or, in a shorter run, the most whole periods that fit
    in it.  A fixed 30 s window cuts a period (21.04 periods at 0.70 Hz) and biases the
    mean power of a steady oscillation by the cut part's share (1.4e-3 at 0.70 Hz).
    Without a period (irregular, transient or no excitation), or with one longer than
    30 s (the repeat length of an irregular record), the window is 30 s.
    """
    period = getattr(sim.excitation, "period_s", None)
    if period is None or not 0 < period <= STEADY_WINDOW:
        return STEADY_WINDOW
    span = float(sim.t[-1] - sim.t[0])
    n = math.ceil(STEADY_WINDOW / period - 1e-9)
    if n * period > span * (1 + 1e-12):
        n = math.floor(span / period * (1 + 1e-12))
    if n < 1:
        raise ValueError(f"the run lasts {span:g} s, shorter than one excitation period "
                         f"({period:g} s); valid durations >= {period:g} s")
    return n * period


def _window(t: np.ndarray, window: float) -> np.ndarray:
    t = np.asarray(t, dtype=float)
    span = t[-1] - t[0]
    if not window > 0:
        raise ValueError(f"window = {window!r} s is out of range; valid range (0, inf) s")
    if window > span * (1 + 1e-12):
        raise ValueError(f"the run lasts {span:g} s, shorter than the {window:g} s averaging "
                         f"window; valid durations >= {window:g} s")
    return t >= t[-1] - window - 1e-9 * max(1.0, t[-1])


def rms(values: np.ndarray) -> float:
    """Root mean square of samples."""
    v = np.asarray(values, dtype=float)
    return float(np.sqrt(np.mean(v * v)))


def average_peak(values: np.ndarray) -> float:
    """Mean of the local maxima of ``|values|`` between zero crossings (0 if none)."""
    v = np.asarray(values, dtype=float)
    s = np.signbit(v)
    cuts = np.flatnonzero(s[1:] != s[:-1]) + 1
    if cuts.size < 2:
        return 0.0
    # max |v| of every segment between consecutive crossings, in one reduction
    peaks = np.maximum.reduceat(np.abs(v[:cuts[-1]]), cuts[:-1])
    return float(np.mean(peaks))


def _mean(t: np.ndarray, v: np.ndarray) -> float:
    return float(np.trapezoid(v, t) / (t[-1] - t[0])) if t.size > 1 else float(v[0])


def _from(t: np.ndarray, v: np.ndarray, t0: float) -> tuple[np.ndarray, np.ndarray]:
    """Samples ``(t, v)`` from ``t0`` on, starting exactly at ``t0`` (linear interpolation
    between the two samples around it), so a mean covers exactly ``[t0, t[-1]]``."""
    k = int(np.searchsorted(t, t0))
    if k == 0 or t[k] - t0 <= 1e-9 * max(1.0, abs(t0)):
        return t[k:], v[k:]
    v0 = v[k - 1] + (v[k] - v[k - 1]) * (t0 - t[k - 1]) / (t[k] - t[k - 1])
    return np.concatenate([[t0], t[k:]]), np.concatenate([[v0], v[k:]])


def _work_at(t: np.ndarray, W: np.ndarray, P: np.ndarray | None, t0: float) -> float:
    """A running work integral ``W`` at ``t0``: cubic Hermite interpolation with its rate
    ``P`` (error ``O(dt^4)``; linear without ``P``)."""
    k = int(np.searchsorted(t, t0))
    if k == 0 or t[k] - t0 <= 1e-9 * max(1.0, abs(t0)):
        return float(W[k])
    h = t[k] - t[k - 1]
    s = (t0 - t[k - 1]) / h
    if P is None:
        return float(W[k - 1] + s * (W[k] - W[k - 1]))
    return float((2 * s**3 - 3 * s**2 + 1) * W[k - 1] + (s**3 - 2 * s**2 + s) * h * P[k - 1]
                 + (3 * s**2 - 2 * s**3) * W[k] + (s**3 - s**2) * h * P[k])


def steady_state(sim, *, window: float | None = None) -> dict[str, float]:
    """Steady-state measures of a run over its last ``window`` seconds.

    ``window=None`` (default): the whole excitation periods of :func:`steady_window`
    (at least 30 s).  The mean powers cover exactly the window (the work integrals and
    the per-axis powers are interpolated at its start).

    Returns
    -------
    dict
        ``rms_<q>`` [rad], ``peak_<q>`` [rad] (max ``|q|``), ``avg_peak_<q>`` [rad],
        ``rms_<q>_dot`` [rad/s], ``mean_P_pto_<q>`` / ``mean_P_elec_<q>`` [W] per axis and
        ``mean_P_pto`` / ``mean_P_elec`` / ``mean_P_friction`` / ``mean_P_base`` [W] totals
        (totals from the energy integrals, exact to the integration accuracy).  Powers
        the model has no output for are left out.
    """
    if window is None:
        window = steady_window(sim)
    sel = _window(sim.t, window)
    t0 = float(sim.t[-1]) - float(window)
    m = sim.system.model
    out: dict[str, float] = {}
    X = sim.x[sel]  # (time, state): RMS and peaks of every state in one reduction each
    rms_all = np.sqrt(np.mean(X * X, axis=0))
    peaks = np.max(np.abs(X[:, :m.n_q]), axis=0)
    for i, c in enumerate(m.coordinates):
        out[f"rms_{c}"] = float(rms_all[i])
        out[f"peak_{c}"] = float(peaks[i])
        out[f"avg_peak_{c}"] = average_peak(X[:, i])
        out[f"rms_{c}_dot"] = float(rms_all[m.n_q + i])
    sig = sim.signals()
    for c in m.coordinates:  # per-axis powers the model has
        for name in (f"P_pto_{c}", f"P_elec_{c}"):
            if name in sig:
                out[f"mean_{name}"] = _mean(*_from(sim.t, np.asarray(sig[name]).ravel(), t0))
    present = set(sim.system.power_outputs)
    for key, w, pname in (("base", "W_base", "P_base"), ("friction", "W_friction", "P_friction"),
                          ("pto", "W_pto", "P_pto"), ("elec", "W_elec", "P_elec")):
        if pname in present:
            W = sim.work[w]
            rate = np.asarray(sig[pname]).ravel() if pname in sig else None
            start = max(t0, float(sim.t[0]))
            out[f"mean_P_{key}"] = float((W[-1] - _work_at(sim.t, W, rate, start))
                                         / (sim.t[-1] - start))
    return out


def save_csv(ds: Any, path: str | os.PathLike) -> Path:
    """Save a time-history dataset as CSV (header ``name [unit]``), atomically."""
    names = list(ds.data_vars)
    dim = list(ds.sizes)[0] if len(ds.sizes) == 1 else None
    if dim is None:
        raise ValueError(f"CSV export needs a one-dimensional dataset, got dims {dict(ds.sizes)}")
    cols = [np.asarray(ds[dim].values, dtype=float)] + [np.asarray(ds[n].values, dtype=float)
                                                       for n in names]
    header = ",".join([f"{dim} [{ds[dim].attrs.get('units', '')}]"]
                      + [f"{n} [{ds[n].attrs.get('units', '')}]" for n in names])
    arr = np.column_stack(cols)
    return atomic_write(path, lambda p: np.savetxt(p, arr, delimiter=",", header=header,
                                                   comments="", fmt="%.10g"))


def load_csv(path: str | os.PathLike) -> Any:
    """Load a CSV written by :func:`save_csv` back into a dataset (attrs are not kept)."""
    import xarray as xr

    with open(path, encoding="utf-8") as fh:
        header = fh.readline().strip().split(",")
    arr = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    names = [h.rsplit(" [", 1)[0] for h in header]
    units = [h.rsplit(" [", 1)[1].rstrip("]") if " [" in h else "" for h in header]
    dim = names[0]
    data = {n: (dim, arr[:, i + 1], {"units": u})
            for i, (n, u) in enumerate(zip(names[1:], units[1:]))}
    return xr.Dataset(data, coords={dim: (dim, arr[:, 0], {"units": units[0]})})
