r"""Wave forces on a ship from a *measured* wave-elevation record (not a spectrum).

For a record ``eta(t)`` of the elevation at the ship's origin (midships, centre line; a wave
probe or a reconstruction) the linear excitation force is the convolution

.. math::

    F_j(t) = \int K_j(\tau)\, \eta(t - \tau)\, d\tau, \qquad
    K_j(\tau) = \frac{1}{2\pi}\int_{-\infty}^{\infty} X_j(\omega)\, e^{i\omega\tau}\, d\omega
             = \frac{1}{\pi}\int_0^{\infty} \mathrm{Re}\big(X_j(\omega)\, e^{i\omega\tau}\big)\,
               d\omega,

with ``X_j(omega, heading)`` the excitation per metre of a
:class:`~gimbalsym.hydro.coefficients.ShipHydrodynamics` (thesis convention: a wave
``eta = Re(e^{i omega t})`` gives ``F_j = Re(X_j e^{i omega t})``, so ``X_j`` is the Fourier
transform of ``K_j``; ``X(-omega) = conj X(omega)`` makes ``K_j`` real).

Approximations (all reported by :class:`ElevationRecordForces`):

* **non-causal kernel**: the force at ``t`` depends on the elevation up to ``T`` later (the
  wave reaches the bow before the origin).  ``K_j`` is truncated symmetrically to
  ``|tau| <= T`` (``half_length_s``, default 60 s), so the force exists only on
  ``[t_0 + T, t_end - T]`` of the record; the excitation's time ``t = 0`` is record time
  ``t_0 + T`` (:attr:`ElevationRecordForces.record_offset_s`) and it lasts
  ``t_end - t_0 - 2T``;
* **band**: ``X_j`` is known on the data's frequencies only; between them it is a cubic
  spline of its real and imaginary parts, zero outside the data (the components
  :func:`~gimbalsym.excitation.irregular_waves.irregular_wave_forces` leaves out), and
  tapered to zero by raised-cosine ramps of width ``ramp`` (default ``8 pi / T``) *inside*
  the two ends of the data range, so that the kernel decays within ``T``; elevation
  content within ``ramp`` of the ends drives reduced forces.  (Linear interpolation, as
  :meth:`~gimbalsym.hydro.coefficients.ShipHydrodynamics.at` does, has a kink at every
  data frequency; its kernel decays only as ``1/tau^2`` and the truncation then lowers the
  force at 10 rad/s by 1 % with ``T = 60`` s on the coarse Queen Mary data, against
  0.03 % with the spline.  Between data frequencies the two interpolations differ: in a
  Bretschneider sea the forces differ from the linear-interpolation phasor sum by about
  1 % RMS);
* the record must be uniformly sampled with ``dt < pi / omega_max`` (no aliasing of the
  data's highest frequency).

The convolution is one FFT convolution per channel (no loop over time); the forces are
cubic-spline channels ``F3`` [N], ``F4``, ``F5`` [N*m] (the spline machinery of
:class:`~gimbalsym.excitation.sampled.SampledExcitation`), zero outside their interval.
:func:`load_elevation_record` reads a record from CSV (a time column and an elevation
column, optional ``name [unit]`` headers) or netCDF (a 1-D variable over a time coordinate).
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np
from numpy.typing import NDArray
from scipy.interpolate import CubicSpline
from scipy.signal import fftconvolve

from ..errors import InputError
from ..hydro.coefficients import ShipHydrodynamics
from ..ship.netcdf_io import NC_SUFFIXES, open_netcdf
from ..validation import check_number
from ..waves.steepness import check_hs_tp, record_sea_state
from .base import as_times
from .irregular_waves import excitation_per_metre
from .record_underway import FRAMES, record_forces_under_way
from .record_units import split_header, to_si
from .sampled import SampledExcitation

__all__ = ["ElevationRecord", "ElevationRecordForces", "elevation_record_forces",
           "excitation_kernel", "load_elevation_record", "ramp_width"]

_CHANNELS: tuple[str, str, str] = ("F3", "F4", "F5")
_UNITS = {"F3": "N", "F4": "N*m", "F5": "N*m"}
#: Default kernel half-length [s].
HALF_LENGTH = 60.0


@dataclass(frozen=True)
class ElevationRecord:
    """A uniformly sampled wave-elevation record at the ship's origin.

    Parameters
    ----------
    t
        Sample times [s], uniform, at least 8.
    elevation
        Wave elevation ``eta`` [m], one value per time.
    source
        Where it came from (file name).
    frame
        Where it was measured: ``"fixed"`` (default: a fixed point, the sea in absolute
        wave frequency) or ``"ship"`` (on the moving ship: already encountered).  At rest
        the two are the same; under way see :mod:`.record_underway`.
    """

    t: NDArray[np.float64]
    elevation: NDArray[np.float64]
    source: str = ""
    frame: str = "fixed"

    def __post_init__(self) -> None:
        if self.frame not in FRAMES:
            raise InputError(f"frame = {self.frame!r} is not valid; valid {list(FRAMES)} "
                             "(where the record was measured)")
        t = as_times(self.t)
        eta = np.asarray(self.elevation, dtype=float).ravel()
        if t.size < 8:
            raise InputError(f"an elevation record needs at least 8 samples, got {t.size}")
        if eta.shape != t.shape or not np.all(np.isfinite(eta)):
            raise InputError(f"elevation must be {t.size} finite values [m] (one per time), "
                             f"got {eta.size}")
        step = np.diff(t)
        if np.any(step <= 0.0) or np.ptp(step) > 1e-6 * float(np.mean(step)):
            raise InputError("the elevation record's times must be uniformly spaced and "
                             "increasing [s] (resample it first)")
        for name, arr in (("t", t), ("elevation", eta)):
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    @property
    def dt(self) -> float:
        """Sampling step [s]."""
        return float(self.t[1] - self.t[0])


def _csv_record(path: Path, column: str | None) -> ElevationRecord:
    with path.open(newline="", encoding="utf-8") as fh:
        rows = [r for r in csv.reader(fh) if r]
    if len(rows) < 2:
        raise InputError(f"elevation record {path} has no data rows")
    try:
        float(rows[0][0])
        header, units, body = [], [None] * len(rows[0]), rows
    except ValueError:
        header, units = (list(x) for x in zip(*(split_header(h) for h in rows[0]),
                                              strict=True))
        body = rows[1:]
    try:
        data = np.array([[float(v) for v in r] for r in body])
    except ValueError as exc:
        raise InputError(f"elevation record {path}: {exc}") from None
    if data.ndim != 2 or data.shape[1] < 2:
        raise InputError(f"elevation record {path} needs a time and an elevation column")
    k = 1
    if column is not None:
        if column not in header:
            raise InputError(f"elevation record {path} has no column {column!r}; columns "
                             f"{header}")
        k = header.index(column)
        if k == 0:
            raise InputError(f"--record-column {column!r} is the time column of {path}; "
                             f"give an elevation column of {header[1:]}")
    t_si = to_si(units[0], kind="time", what=f"elevation record {path.name} column "
                                               f"{header[0] if header else 1}")
    eta_si = to_si(units[k], kind="length", what=f"elevation record {path.name} column "
                                                  f"{header[k] if header else k + 1}")
    return ElevationRecord(t=data[:, 0] * t_si, elevation=data[:, k] * eta_si,
                           source=path.name)


def _netcdf_record(path: Path, column: str | None) -> ElevationRecord:
    try:
        ds = open_netcdf(path)
    except ValueError as exc:
        raise InputError(str(exc)) from None
    names = [v for v in ds.data_vars if ds[v].ndim == 1]
    name = column if column is not None else (names[0] if names else None)
    if name is None or name not in ds.data_vars or ds[name].ndim != 1:
        raise InputError(f"elevation record {path} has no 1-D variable {column!r}; "
                         f"1-D variables {names}")
    da = ds[name]
    time = da[da.dims[0]]
    if np.issubdtype(time.dtype, np.datetime64) or np.issubdtype(time.dtype, np.timedelta64):
        raise InputError(f"elevation record {path}: its time coordinate {da.dims[0]!r} is "
                         "a date; give seconds (a numeric coordinate with units s, ms or min)")
    t_si = to_si(time.attrs.get("units"), kind="time",
                 what=f"elevation record {path.name} coordinate {da.dims[0]!r}")
    eta_si = to_si(da.attrs.get("units"), kind="length",
                   what=f"elevation record {path.name} variable {name!r}")
    return ElevationRecord(t=np.asarray(time.values, dtype=float) * t_si,
                           elevation=np.asarray(da.values, dtype=float) * eta_si,
                           source=path.name)


def _checked(record: ElevationRecord) -> ElevationRecord:
    """``record`` if its sea is not beyond breaking (:mod:`gimbalsym.waves.steepness`)."""

    hs, tp = record_sea_state(record.t, record.elevation)
    check_hs_tp(hs, tp, what=f"elevation record {record.source}")
    return record


def load_elevation_record(path: str | Path, *, column: str | None = None,
                          frame: str = "fixed") -> ElevationRecord:
    """Read an elevation record [m] over time [s] from ``.csv`` or netCDF (``.nc``).

    CSV: first column time, elevation the column named ``column`` (header names without
    ``[unit]``) or else the second; netCDF: the 1-D variable ``column`` (default the first
    1-D variable) over its time coordinate.  Units (CSV ``name [unit]`` headers, netCDF
    ``units`` attributes) are converted to SI by :mod:`.record_units` (none given: m and
    s); an unknown unit is refused.  A record beyond breaking
    (:func:`gimbalsym.waves.steepness.check_hs_tp`) is refused.  ``frame``: where it was
    measured (:attr:`ElevationRecord.frame`).
    """
    if frame not in FRAMES:
        raise InputError(f"frame = {frame!r} is not valid; valid {list(FRAMES)}")
    p = Path(path)
    if not p.is_file():
        raise InputError(f"elevation record {p} does not exist")
    if p.suffix.lower() == ".csv":
        return _checked(replace(_csv_record(p, column), frame=frame))
    if p.suffix.lower() in NC_SUFFIXES:
        return _checked(replace(_netcdf_record(p, column), frame=frame))
    raise InputError(f"elevation record {p}: unknown format {p.suffix!r}; valid "
                     f"['.csv', {', '.join(sorted(NC_SUFFIXES))}]")


def _ramp(w: NDArray, lo: float, hi: float, width: float) -> NDArray:
    """Raised-cosine taper: 0 at ``lo`` and ``hi``, 1 from ``lo + width`` to ``hi - width``."""
    x = np.clip(np.minimum(w - lo, hi - w) / width, 0.0, 1.0)
    return 0.5 - 0.5 * np.cos(np.pi * x)


def ramp_width(half_length_s: float, ramp: float | None, lo: float, hi: float) -> float:
    """Band-edge taper width [rad/s]: ``ramp`` or ``8 pi / T``, at most half the data range."""
    if ramp is not None:
        return check_number("ramp", ramp, "rad/s", lower=0.0, lower_inclusive=False,
                            upper=0.5 * (hi - lo))
    width = 8.0 * math.pi / half_length_s
    if width > 0.5 * (hi - lo):
        raise InputError(f"half_length_s = {half_length_s:g} s is too short for the data range "
                         f"[{lo:g}, {hi:g}] rad/s; valid range half_length_s >= "
                         f"{16.0 * math.pi / (hi - lo):.3g} s")
    return width


def excitation_kernel(hydro: ShipHydrodynamics, *, heading_deg: float, dt: float,
                      half_length_s: float = HALF_LENGTH, ramp: float | None = None
                      ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Excitation impulse response ``K_j(tau)`` (module docstring), ``|tau| <= T``.

    Parameters
    ----------
    hydro
        Hydrodynamic data (its excitation per metre, thesis convention).
    heading_deg
        Ship heading [deg] (180 = head seas; the mirror image is used as by
        :func:`~gimbalsym.excitation.irregular_waves.irregular_wave_forces`).
    dt
        Sampling step [s], below ``pi / omega_max``.
    half_length_s
        Truncation ``T`` [s] (the kernel is non-causal: ``tau`` from ``-T`` to ``T``).
    ramp
        Width of the band-edge tapers [rad/s] (default ``8 pi / T``).

    Returns
    -------
    (tau, kernel)
        ``tau = m dt``, ``m = -M .. M`` [s], and ``K`` ``(2M + 1, 3)`` [N/m/s, N*m/m/s].
    """


    w_data = np.asarray(hydro.omega, dtype=float)
    lo, hi = float(w_data[0]), float(w_data[-1])
    step = check_number("dt", dt, "s", lower=0.0, lower_inclusive=False,
                        upper=math.pi / hi, upper_inclusive=False)
    T = check_number("half_length_s", half_length_s, "s", lower=20.0 * step)
    width = ramp_width(T, ramp, lo, hi)
    X = np.array([excitation_per_metre(hydro, float(w), heading_deg) for w in w_data])
    m = int(round(T / step))
    # K(m dt) = (1/pi) Re sum_k X(w_k) e^{i w_k m dt} dw on w_k = k dw, dw = 2 pi / (N dt):
    # one inverse FFT (the sum's period N dt >= 8 T keeps its images away from |tau| <= T)
    n = 1 << int(math.ceil(math.log2(max(8 * m, 16))))
    dw = 2.0 * math.pi / (n * step)
    w = dw * np.arange(n // 2 + 1)
    inside = (w >= lo) & (w <= hi)
    Xf = np.zeros((w.size, 3), dtype=complex)
    Xf[inside] = CubicSpline(w_data, X, axis=0)(w[inside])
    Xf *= _ramp(w, lo, hi, width)[:, None]
    full = np.zeros((n, 3), dtype=complex)
    full[:w.size] = Xf
    series = np.fft.ifft(full, axis=0).real * n * dw / math.pi  # index m mod n
    tau = step * np.arange(-m, m + 1)
    kernel = series[np.arange(-m, m + 1) % n]
    return tau, kernel


class ElevationRecordForces(SampledExcitation):
    """Channels ``F3`` [N], ``F4``, ``F5`` [N*m] from an elevation record (module docstring).

    Build with :func:`elevation_record_forces`.  Time ``t = 0`` is record time
    :attr:`record_offset_s`; the forces are zero outside ``[0, duration_s]``.
    """

    channels = _CHANNELS
    _POSITIONS = [0, 3, 6]

    def __init__(self, knots: NDArray, coefficients: NDArray, *, record_offset_s: float,
                 half_length_s: float, band: tuple[float, float], ramp: float,
                 max_frequency_hz: float) -> None:
        super().__init__(knots, coefficients, max_frequency_hz=max_frequency_hz)
        self.record_offset_s = float(record_offset_s)
        self.half_length_s = float(half_length_s)
        self.band = band
        self.ramp = float(ramp)

    @property
    def channel_units(self) -> dict[str, str]:
        return dict(_UNITS)

    @property
    def duration_s(self) -> float:
        """Length of the force record [s]."""
        return float(self.knots[-1] - self.knots[0])

    @property
    def family(self) -> Any:
        return ("elevation_record_forces", id(self))

    def values(self, t: Any) -> np.ndarray:
        tt = as_times(t)
        inside = (tt >= self.knots[0]) & (tt <= self.knots[-1])
        return np.where(inside[:, None], super().values(tt)[:, self._POSITIONS], 0.0)

    def expression(self, t: Any, theta: Any) -> Any:
        full = super().expression(t, theta)
        inside = (t >= self.knots[0]) * (t <= self.knots[-1])
        return ca.vertcat(*[inside * full[k] for k in self._POSITIONS])

    def record(self) -> dict[str, Any]:
        return {"kind": "elevation_record_forces", "record_offset_s": self.record_offset_s,
                "half_length_s": self.half_length_s, "band_rad_s": list(self.band),
                "ramp_rad_s": self.ramp, "rebuildable": False}


def elevation_record_forces(hydro: ShipHydrodynamics, record: ElevationRecord, *,
                            heading_deg: float, half_length_s: float = HALF_LENGTH,
                            ramp: float | None = None) -> Any:
    """Wave forces of ``record`` on the ship at ``heading_deg`` [deg] (module docstring).

    Under way (``hydro.speed > 0``) the record is met by the moving ship as its
    :attr:`~ElevationRecord.frame` says (:func:`.record_underway.record_forces_under_way`:
    a sum of encountered components, no kernel; ``half_length_s`` and ``ramp`` unused).

    Raises
    ------
    InputError
        A record shorter than ``2 half_length_s`` plus 4 samples, or sampled too coarsely.
    """


    if not isinstance(hydro, ShipHydrodynamics):
        raise InputError(f"hydro must be a ShipHydrodynamics, got {type(hydro).__name__}")
    if not isinstance(record, ElevationRecord):
        raise InputError(f"record must be an ElevationRecord, got {type(record).__name__}")
    if hydro.speed != 0.0:  # the kernel maps wave frequencies; under way: encountered
        return record_forces_under_way(hydro, record, heading_deg=heading_deg,
                                       frame=record.frame)
    h = check_number("wave_heading_deg", heading_deg, "deg")
    tau, kernel = excitation_kernel(hydro, heading_deg=h, dt=record.dt,
                                    half_length_s=half_length_s, ramp=ramp)
    m = (tau.size - 1) // 2
    span = float(record.t[-1] - record.t[0])
    if record.t.size < 2 * m + 4:
        raise InputError(f"the elevation record ({span:g} s) is too short for the kernel "
                         f"half-length {half_length_s:g} s; valid range half_length_s <= "
                         f"{max(span / 2.0 - 2.0 * record.dt, 0.0):.4g} s")
    forces = np.stack([fftconvolve(record.elevation, kernel[:, j], mode="valid") * record.dt
                       for j in range(3)], axis=1)
    t_force = record.t[m:record.t.size - m]
    knots = t_force - t_force[0]
    spl = CubicSpline(knots, forces, axis=0, bc_type="not-a-knot")
    lo, hi = float(hydro.omega[0]), float(hydro.omega[-1])
    width = ramp_width(float(half_length_s), ramp, lo, hi)
    return ElevationRecordForces(knots, spl.c, record_offset_s=float(t_force[0]),
                                 half_length_s=float(tau[-1]), band=(lo, hi), ramp=width,
                                 max_frequency_hz=hi / (2.0 * math.pi))
