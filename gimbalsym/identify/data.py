"""Measured records: time series with units, read from arrays, CSV or netCDF, and checked
against the model they are to identify.

A :class:`MeasuredRecord` holds a uniformly sampled time axis [s] and named channels, each
with its unit.  A channel is a model state (a coordinate such as ``theta_p`` [rad] or its
velocity ``theta_p_dot`` [rad/s]), a model output (``tau_pto_theta_p`` [N*m], ...) or a
measured model input (``X_p`` [m], ...), which is then used as the excitation.  Angles may
be given in degrees (``deg``, ``deg/s``); they are converted to SI when the record is made.

CSV layout (one header row, then one row per sample)::

    time [s],theta_p [rad],theta_p_dot [rad/s]
    0.00,0.3000,0.0000
    0.01,0.2998,-0.0410

Every column has its unit in brackets; the first column is the time.  netCDF: one time
coordinate named ``time`` (``units`` ``s``) and 1-D variables over it, each with a
``units`` attribute.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Any

import numpy as np
import xarray as xr

from ..errors import InputError
from ..excitation.record_units import split_header
from ..files import atomic_write_text
from ..validation import check_positive

__all__ = ["MAX_GAP", "MeasuredRecord", "check_record", "read_record", "resample",
           "write_csv"]

# Unit -> (SI unit, factor); the SI units themselves map to factor 1.
_CONVERSIONS = {"deg": ("rad", math.pi / 180.0), "deg/s": ("rad/s", math.pi / 180.0),
                "s": ("s", 1.0), "ms": ("s", 1e-3)}
# Relative tolerance on the sampling step (a record is uniform or it is resampled first).
_UNIFORM_RTOL = 1e-6
_MIN_SAMPLES = 8


def _channel_values(what: str, name: str, values: Any, t: np.ndarray) -> np.ndarray:
    """Channel ``name``'s samples as a float array, one per time, all finite; one-line
    ``InputError`` otherwise (``what`` names the record)."""
    v = np.array(values, dtype=float).ravel()
    if v.size != t.size:
        raise InputError(f"{what}: channel {name!r} has {v.size} values for {t.size} times")
    if not np.all(np.isfinite(v)):
        k = int(np.flatnonzero(~np.isfinite(v))[0])
        raise InputError(f"{what}: channel {name!r} is NaN or infinite at t = {t[k]:.6g} s "
                         f"(sample {k})")
    return v


def _si(name: str, unit: Any) -> tuple[str, float]:
    if not isinstance(unit, str) or not unit.strip():
        raise InputError(f"record channel {name!r} has no unit; give it as 'name [unit]' "
                         "(CSV header) or a 'units' attribute (netCDF)")
    unit = unit.strip()
    return _CONVERSIONS.get(unit, (unit, 1.0))


def _checked_time(time: Any, what: str) -> np.ndarray:
    """``time`` as floats: at least 8 samples, finite, strictly increasing."""
    t = np.array(time, dtype=float).ravel()
    if t.size < _MIN_SAMPLES:
        raise InputError(f"{what}: needs at least {_MIN_SAMPLES} samples, got {t.size}")
    if not np.all(np.isfinite(t)):
        raise InputError(f"{what}: time has NaN or infinite values at sample "
                         f"{int(np.flatnonzero(~np.isfinite(t))[0])}")
    step = np.diff(t)
    if np.any(step <= 0.0):
        k = int(np.flatnonzero(step <= 0.0)[0])
        raise InputError(f"{what}: time is not increasing at sample {k + 1} "
                         f"(t = {t[k + 1]:.6g} s after {t[k]:.6g} s)")
    return t


@dataclass(frozen=True)
class MeasuredRecord:
    """A measured time series: uniform time [s] and named channels in SI units.

    Parameters
    ----------
    time
        Sample times [s], strictly increasing and uniformly spaced.
    channels
        Channel name -> values (one per sample).
    units
        Channel name -> unit (``deg`` and ``deg/s`` are converted to ``rad``, ``rad/s``).
    inputs
        Names of the channels that are measured model inputs (used as the excitation).
    source
        Where the record came from (file name), for messages.

    Raises
    ------
    InputError
        NaN or infinite values, non-monotonic or non-uniform time (gaps), fewer than 8
        samples, channels of other lengths or without a unit.
    """

    time: np.ndarray
    channels: Mapping[str, np.ndarray]
    units: Mapping[str, str]
    inputs: tuple[str, ...] = ()
    source: str = "record"

    def __post_init__(self) -> None:
        what = f"record {self.source}"
        t = _checked_time(self.time, what)
        step = np.diff(t)
        dt = float(np.median(step))
        bad = np.flatnonzero(np.abs(step - dt) > _UNIFORM_RTOL * dt)
        if bad.size:
            k = int(bad[0])
            raise InputError(f"{what}: time is not uniformly sampled (step {step[k]:.6g} s at "
                             f"t = {t[k]:.6g} s, the record's step is {dt:.6g} s); resample "
                             "it (resample=..., CLI --resample) or give a uniform record")
        if not self.channels:
            raise InputError(f"{what}: has no channels")
        chans, units = {}, {}
        for name, values in self.channels.items():
            if name not in self.units:
                raise InputError(f"record channel {name!r} has no unit")
            unit, factor = _si(name, self.units[name])
            v = _channel_values(what, name, values, t) * factor
            v.setflags(write=False)
            chans[name], units[name] = v, unit
        missing = [n for n in self.inputs if n not in chans]
        if missing:
            raise InputError(f"{what}: input channel(s) {missing} are not in the record; "
                             f"channels {list(chans)}")
        t.setflags(write=False)
        object.__setattr__(self, "time", t)
        object.__setattr__(self, "channels", MappingProxyType(chans))
        object.__setattr__(self, "units", MappingProxyType(units))
        object.__setattr__(self, "inputs", tuple(self.inputs))

    @property
    def dt(self) -> float:
        """Sampling step [s]."""
        return float(self.time[1] - self.time[0])

    @property
    def duration(self) -> float:
        """Length of the record [s]."""
        return float(self.time[-1] - self.time[0])

    @property
    def measured(self) -> tuple[str, ...]:
        """The channels that are compared with the model (all but the inputs)."""
        return tuple(n for n in self.channels if n not in self.inputs)

    @classmethod
    def from_arrays(cls, time: Sequence[float] | np.ndarray,
                    channels: Mapping[str, tuple[Any, str]], *,
                    inputs: Sequence[str] = (), source: str = "arrays") -> MeasuredRecord:
        """A record from ``{name: (values, unit)}``."""
        return cls(time=np.asarray(time, dtype=float),
                   channels={k: v[0] for k, v in channels.items()},
                   units={k: v[1] for k, v in channels.items()}, inputs=tuple(inputs),
                   source=source)


MAX_GAP = 2.0
"""Resampling refuses a gap between samples longer than this many target steps: it would
invent the motion in between."""


def resample(time: Sequence[float] | np.ndarray, channels: Mapping[str, Any],
             units: Mapping[str, Any], *, dt: float | None = None, inputs: Sequence[str] = (),
             source: str = "arrays") -> MeasuredRecord:
    """A :class:`MeasuredRecord` on the uniform grid ``t0 + k dt`` from samples at
    increasing but non-uniform times, by **linear interpolation** of every channel
    (``numpy.interp``; no smoothing, so the noise stays white where the record was dense).

    Parameters
    ----------
    time
        Sample times [s], strictly increasing.
    channels, units
        Channel name -> values, and -> unit (as :class:`MeasuredRecord`).
    dt
        Target step [s]; default the median step of ``time``.

    Raises
    ------
    InputError
        Non-finite or non-increasing time, NaN values, a gap longer than
        :data:`MAX_GAP` steps, or fewer than 8 samples on the grid.
    """
    what = f"record {source}"
    t = _checked_time(time, what)
    step = np.diff(t)
    if dt is None:
        dt = float(np.median(step))
    else:
        dt = check_positive("resample dt", dt, "s")
    if np.any(step > MAX_GAP * dt):
        k = int(np.argmax(step))
        raise InputError(f"{what}: gap of {step[k]:.6g} s at t = {t[k]:.6g} s; resampling "
                         f"bridges at most {MAX_GAP:g} steps of {dt:.6g} s (split the record)")
    grid = t[0] + dt * np.arange(int(math.floor((t[-1] - t[0]) / dt * (1 + 1e-12))) + 1)
    out = {}
    for name, values in channels.items():
        out[name] = np.interp(grid, t, _channel_values(what, name, values, t))
    return MeasuredRecord(time=grid, channels=out, units=dict(units), inputs=tuple(inputs),
                          source=source)


def _make(t: np.ndarray, channels: Mapping[str, Any], units: Mapping[str, Any],
          inputs: Sequence[str], source: str, step: float | bool | None) -> MeasuredRecord:
    """The record as read, or resampled (``step``: ``True`` the median step, a number
    the step [s], ``None``/``False`` as read)."""
    if step is None or step is False:
        return MeasuredRecord(time=t, channels=channels, units=units, inputs=tuple(inputs),
                              source=source)
    return resample(t, channels, units, dt=None if step is True else step, inputs=inputs,
                    source=source)


def _read_csv(path: Path, inputs: Sequence[str], step: float | bool | None
              ) -> MeasuredRecord:
    with path.open(newline="", encoding="utf-8") as fh:
        rows = [r for r in csv.reader(fh) if r]
    if len(rows) < 2:
        raise InputError(f"record {path}: needs a header row and data rows")
    heads = [split_header(h) for h in rows[0]]
    try:
        data = np.array([[float(v) for v in r] for r in rows[1:]])
    except ValueError as exc:
        raise InputError(f"record {path}: {exc} (a header row 'time [s],name [unit],...' "
                         "then numbers)") from None
    if data.ndim != 2 or data.shape[1] != len(heads) or len(heads) < 2:
        raise InputError(f"record {path}: every row needs {len(heads)} values (time and "
                         "at least one channel)")
    (tname, tunit), chans = heads[0], heads[1:]
    if tunit is None:
        raise InputError(f"record {path}: time column {tname!r} has no unit; write "
                         f"'{tname} [s]'")
    unit, factor = _si(tname, tunit)
    if unit != "s":
        raise InputError(f"record {path}: time unit {tunit!r} is not s or ms")
    return _make(data[:, 0] * factor, {n: data[:, k + 1] for k, (n, _) in enumerate(chans)},
                 {n: u for n, u in chans if u is not None}, inputs, path.name, step)


def _read_netcdf(path: Path, inputs: Sequence[str], step: float | bool | None
                 ) -> MeasuredRecord:
    try:
        ds = xr.open_dataset(path)
    except (OSError, ValueError) as exc:
        raise InputError(f"record {path}: not a readable netCDF file ({exc})") from None
    with ds:
        if "time" not in ds.coords:
            raise InputError(f"record {path}: needs a 'time' coordinate [s]")
        time = ds["time"]
        if not np.issubdtype(time.dtype, np.number):
            raise InputError(f"record {path}: its time coordinate is a date; give seconds")
        unit, factor = _si("time", time.attrs.get("units"))
        if unit != "s":
            raise InputError(f"record {path}: time unit {time.attrs.get('units')!r} is not "
                             "s or ms")
        names = [v for v in ds.data_vars if ds[v].dims == ("time",)]
        return _make(np.asarray(time.values, dtype=float) * factor,
                     {n: np.asarray(ds[n].values) for n in names},
                     {n: ds[n].attrs.get("units") for n in names
                      if ds[n].attrs.get("units") is not None}, inputs, path.name, step)


def read_record(path: str | Path, *, inputs: Sequence[str] = (),
                resample: float | bool | None = None) -> MeasuredRecord:
    """Read a :class:`MeasuredRecord` from ``.csv`` or netCDF (``.nc``); see the module
    docstring for the layouts.  ``inputs`` names the channels that are measured inputs.
    ``resample``: ``True`` (the median step) or a step [s] puts a non-uniform record on a
    uniform grid by linear interpolation (:func:`resample`); default: refused."""
    p = Path(path)
    if not p.is_file():
        raise InputError(f"record {p} does not exist")
    if p.suffix.lower() == ".csv":
        return _read_csv(p, inputs, resample)
    if p.suffix.lower() in {".nc", ".nc4", ".netcdf", ".cdf", ".h5"}:
        return _read_netcdf(p, inputs, resample)
    raise InputError(f"record {p}: unknown format {p.suffix!r}; valid ['.csv', '.nc']")


def write_csv(record: MeasuredRecord, path: str | Path) -> Path:
    """Write ``record`` as CSV in the layout :func:`read_record` reads (atomically)."""

    names = list(record.channels)
    lines = [",".join(["time [s]"] + [f"{n} [{record.units[n]}]" for n in names])]
    cols = np.column_stack([record.time] + [record.channels[n] for n in names])
    lines += [",".join(repr(float(v)) for v in row) for row in cols]
    p = Path(path)
    atomic_write_text(p, "\n".join(lines) + "\n")
    return p


def _state_unit(model: Any, name: str) -> tuple[str, ...] | None:
    """Accepted units of state ``name`` of ``model`` (rad or m; velocities per second)."""
    if name in model.coordinates:
        return ("rad", "m")
    if name in model.velocities:
        return ("rad/s", "m/s")
    return None


def slowest_period(model: Any, p: np.ndarray) -> float:
    """Undamped period [s] of the slowest mode of ``model`` linearised at rest (``x = 0``,
    ``u = 0``): ``2 pi / omega`` with ``omega^2`` the smallest positive eigenvalue of
    ``-d qdd / d q`` (the damping, e.g. the smooth Coulomb sign's steep slope at rest, is
    left out: it sets no period); ``inf`` without a restoring mode."""
    A = np.asarray(model.jac_x(np.zeros(model.n_x), np.zeros(model.n_u), p), dtype=float)
    n = model.n_q
    if not np.all(np.isfinite(A)):
        return math.inf
    w2 = np.linalg.eigvals(-A[n:, :n])
    w2 = w2.real[(np.abs(w2.imag) <= 1e-9 * np.abs(w2)) & (w2.real > 0)]
    return float(2 * math.pi / math.sqrt(w2.min())) if w2.size else math.inf


def check_record(model: Any, record: MeasuredRecord, p: np.ndarray) -> None:
    """Refuse a record ``model`` cannot be fitted to: channels it does not have, units
    that are not the channel's, no measured channel, shorter than the slowest mode."""
    for name in record.channels:
        unit = record.units[name]
        specs = {s.name: s.unit for s in (*model.metadata.inputs, *model.metadata.outputs)}
        if name in record.inputs:
            if name not in model.inputs:
                raise InputError(f"record {record.source}: input channel {name!r} is not an "
                                 f"input of model {model.name!r}; inputs {list(model.inputs)}")
            accepted: tuple[str, ...] | None = (specs[name],)
        else:
            accepted = _state_unit(model, name)
            if accepted is None and name in model.outputs:
                accepted = (specs[name],)
        if accepted is None:
            raise InputError(f"record {record.source}: model {model.name!r} has no channel "
                             f"{name!r}; states {list(model.states)}, outputs "
                             f"{list(model.outputs)}")
        if unit not in accepted:
            raise InputError(f"record {record.source}: channel {name!r} has unit {unit!r}; "
                             f"model {model.name!r} needs {' or '.join(accepted)}")
    if not record.measured:
        raise InputError(f"record {record.source}: has only input channels; give at least "
                         "one measured state or output")
    period = slowest_period(model, p)
    if math.isfinite(period) and record.duration < period:
        raise InputError(f"record {record.source}: lasts {record.duration:.6g} s, shorter "
                         f"than the slowest mode of model {model.name!r} ({period:.6g} s); "
                         "valid range: at least one period")
