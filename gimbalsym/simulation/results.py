"""Labelled time histories, steady-state measures and CSV time-history files.

A run becomes an :class:`xarray.Dataset` on dimension ``time`` with the coordinates
[rad], velocities [rad/s], inputs, per-axis PTO torque and powers, friction power,
base power, energies and the running energy integrals; units are ``attrs["units"]``.
:func:`steady_state` reduces a run to the Section 5.5 measures over the last
``window`` seconds (30 s in the thesis): RMS of each coordinate, mean mechanical and
electrical PTO power per axis and in total, peak and average peak.

netCDF result files are :mod:`gimbalsym.runner.netcdf`.  xarray is imported inside the
functions (``import gimbalsym`` stays light).
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import numpy as np

from ..excitation import excitation_record
from ..files import atomic_write

STEADY_WINDOW = 30.0
"""Averaging window of the thesis's steady-state measures (last 30 s) [s]."""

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


def steady_state(sim, *, window: float = STEADY_WINDOW) -> dict[str, float]:
    """Steady-state measures of a run over its last ``window`` seconds.

    Returns
    -------
    dict
        ``rms_<q>`` [rad], ``peak_<q>`` [rad] (max ``|q|``), ``avg_peak_<q>`` [rad],
        ``rms_<q>_dot`` [rad/s], ``mean_P_pto_<q>`` / ``mean_P_elec_<q>`` [W] per axis and
        ``mean_P_pto`` / ``mean_P_elec`` / ``mean_P_friction`` / ``mean_P_base`` [W] totals
        (totals from the energy integrals, exact to the integration accuracy).  Powers
        the model has no output for are left out.
    """
    sel = _window(sim.t, window)
    t = sim.t[sel]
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
                out[f"mean_{name}"] = _mean(t, np.asarray(sig[name]).ravel()[sel])
    k0 = int(np.argmax(sel))
    dur = sim.t[-1] - sim.t[k0]
    present = set(sim.system.power_outputs)
    for key, w, pname in (("base", "W_base", "P_base"), ("friction", "W_friction", "P_friction"),
                          ("pto", "W_pto", "P_pto"), ("elec", "W_elec", "P_elec")):
        if pname in present:
            W = sim.work[w]
            out[f"mean_P_{key}"] = float((W[-1] - W[k0]) / dur)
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
