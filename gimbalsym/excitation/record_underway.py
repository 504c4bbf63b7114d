r"""Wave forces of a measured elevation record on a ship under way (issue 19 §3).

At rest a record is the elevation at the ship's origin and its forces are the convolution
with the excitation kernel (:mod:`.elevation_record`).  Under way (speed ``U > 0``,
heading ``mu``) where the record was taken matters:

* **fixed point** (``frame="fixed"``: a wave buoy, a probe in the tank): the record is the
  sea in *absolute* wave frequency.  Its FFT over the record, ``eta(t_0 + s) = sum_k a_k
  cos(omega_k s + p_k)`` (:func:`record_components`, ``omega_k = 2 pi k / (n dt)``), is a
  sea of long-crested components travelling in the wave direction; the ship passes the
  probe at the record's start and meets each component at its own encounter frequency,
  the dispersion relation ``k = omega^2/g`` giving the phase shift ``-k U s cos mu`` along
  the track: ``eta_ship(s) = sum_k a_k cos((omega_k - k_k U cos mu) s + p_k)``.  The forces
  are those components through the excitation at their *wave* frequency
  (:func:`~.irregular_waves.irregular_wave_forces`, the same mapping as a spectrum sea:
  components the ship overtakes fold exactly, conjugated).  The record stands for the
  periodic sea it is one period of (``n dt``), the usual FFT reading;
* **on the ship** (``frame="ship"``: a probe or a radar on the moving hull): the record
  is already encountered, its FFT frequencies are encounter frequencies ``omega_e``.  Each
  is driven by the wave frequency that meets the ship at it,
  :func:`~gimbalsym.waves.encounter.wave_frequencies` - unique in head, bow and beam seas
  (``U cos mu <= 0``).  In following and quartering seas up to three wave frequencies meet
  the ship at one ``omega_e`` with different forces: a ship-frame record does not say which
  (refused in one line; record at a fixed point instead).

Both are sums of phasors (:class:`~.irregular_waves.PhasorSum`) with the attributes the
record runs read (:attr:`RecordForcesUnderWay.record_offset_s`, ``duration_s``,
``half_length_s = 0``: no kernel, the forces exist on the whole record).  Components
outside the hydrodynamic data drive no force (warned above 1 % of the variance, as a
spectrum sea).
"""

from __future__ import annotations

import math
import warnings
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..errors import InputError
from ..validation import check_choice, check_number
from ..waves.encounter import wave_frequencies
from .encounter_phasors import encountered
from .irregular_waves import (
    OUTSIDE_WARNING,
    PhasorSum,
    SeaComponents,
    excitation_table,
    irregular_wave_forces,
)

__all__ = ["FRAMES", "RecordForcesUnderWay", "check_ship_frame", "elevation_at_ship",
           "record_components", "record_forces_under_way"]

FRAMES: tuple[str, str] = ("fixed", "ship")
"""Where an elevation record was measured: at a fixed point, or on the moving ship."""

_UNITS = {"F3": "N", "F4": "N*m", "F5": "N*m"}


class RecordForcesUnderWay(PhasorSum):
    """Wave forces ``F3`` [N], ``F4``, ``F5`` [N*m] of a record met under way (module
    docstring); time ``t = 0`` is record time :attr:`record_offset_s`."""

    def __init__(self, forces: PhasorSum, *, record_offset_s: float, duration_s: float,
                 frame: str) -> None:
        n = forces.n_components
        super().__init__(channels=forces.channels, phasors=forces.phasors,
                         omega=forces.omega, phase=forces.theta[-n:], units=_UNITS,
                         period_s=forces.period_s)
        self.record_offset_s = float(record_offset_s)
        self.half_length_s = 0.0  # no kernel: the forces exist on the whole record
        self.frame = frame
        self._duration = float(duration_s)

    @property
    def duration_s(self) -> float:
        """Length of the force record [s] (the record's)."""
        return self._duration


def record_components(record: Any) -> SeaComponents:
    """The record ``eta(t_0 + s) = sum_k a_k cos(omega_k s + p_k)`` as components (its
    FFT; the mean level and the Nyquist term dropped), ``omega_k = 2 pi k / (n dt)``
    [rad/s], repeating with the record's length ``n dt`` [s]."""
    eta = np.asarray(record.elevation, dtype=float)
    n, dt = eta.size, float(record.dt)
    c = np.fft.rfft(eta)[1:(n - 1) // 2 + 1]  # k = 1 .. below Nyquist
    k = np.arange(1, c.size + 1)
    return SeaComponents(omega=2.0 * math.pi * k / (n * dt), amplitude=2.0 * np.abs(c) / n,
                         phase=np.angle(c), direction_deg=np.zeros(c.size),
                         period_s=n * dt, spacing="record", seed=0)


def check_ship_frame(*, speed: float, heading_deg: float) -> None:
    """One-line ``InputError`` for a ship-frame record the ship meets ambiguously: under
    way in following or quartering seas (``U cos mu > 0``)."""
    if speed * math.cos(math.radians(heading_deg)) > 1e-12:
        raise InputError(f"a record taken on the ship at speed {speed:g} m/s in following "
                         f"or quartering seas (wave_heading_deg = {heading_deg:g}) is met by "
                         f"up to three wave frequencies per encounter frequency, with "
                         f"different forces; valid headings for a ship-frame record "
                         f"[90, 270] deg, or a record at a fixed point (frame 'fixed')")


def _ship_frame(hydro: Any, sea: SeaComponents, heading: float) -> PhasorSum:
    """Forces of a ship-frame record's components (at encounter frequencies)."""
    U = float(hydro.speed)
    check_ship_frame(speed=U, heading_deg=heading)
    w = wave_frequencies(sea.omega, speed=U, heading_deg=heading % 360.0)[0]
    lo, hi = float(hydro.omega[0]), float(hydro.omega[-1])
    keep = (w >= lo * (1 - 1e-12)) & (w <= hi * (1 + 1e-12))
    var = sea.amplitude**2
    outside = float(var[~keep].sum() / max(var.sum(), 1e-300))
    if not np.any(keep & (sea.amplitude > 0.0)):
        raise InputError(f"the record has no energy met from wave frequencies inside the "
                         f"hydrodynamic data range [{lo:g}, {hi:g}] rad/s")
    if outside > OUTSIDE_WARNING:
        warnings.warn(f"{outside:.1%} of the variance of the record is met from wave "
                      f"frequencies outside the hydrodynamic data range [{lo:g}, {hi:g}] "
                      f"rad/s and drives no forces", stacklevel=3)
    X = excitation_table(hydro, w[keep], heading)
    S = (sea.amplitude[keep][:, None] * X).T
    return PhasorSum(channels=tuple(_UNITS), phasors=S, omega=sea.omega[keep],
                     phase=sea.phase[keep], period_s=sea.period_s, units=_UNITS)


def record_forces_under_way(hydro: Any, record: Any, *, heading_deg: float,
                            frame: str = "fixed") -> RecordForcesUnderWay:
    """Forces of ``record`` on the ship of ``hydro`` (speed > 0) at ``heading_deg`` [deg]
    (180 = head seas), the record measured in ``frame`` (:data:`FRAMES`).

    Raises
    ------
    InputError
        Data at rest (use :func:`~.elevation_record.elevation_record_forces`), an unknown
        frame, a ship-frame record in following seas, or no record energy inside the data.
    """
    f = check_choice("frame", frame, FRAMES)
    h = check_number("wave_heading_deg", heading_deg, "deg", lower=0.0, upper=360.0,
                     upper_inclusive=False)
    if float(hydro.speed) == 0.0:
        raise InputError("speed = 0 m/s: at rest a record's forces are the excitation "
                         "kernel's (elevation_record_forces); valid range (0, inf) m/s here")
    sea = record_components(record)
    forces = irregular_wave_forces(hydro, sea, heading_deg=h) if f == "fixed" \
        else _ship_frame(hydro, sea, h)
    t = np.asarray(record.t, dtype=float)
    return RecordForcesUnderWay(forces, record_offset_s=float(t[0]),
                                duration_s=float(t[-1] - t[0]), frame=f)


def elevation_at_ship(sea: SeaComponents, t: NDArray, *, heading_deg: float, speed: float
                      ) -> NDArray[np.float64]:
    """Elevation [m] met at the moving ship's origin at times ``t`` [s] of a sea given at
    the fixed point it passes at ``t = 0`` (a spectrum sea's components, or a fixed-point
    record's :func:`record_components`)."""
    S, w, p = encountered(sea.amplitude[None, :].astype(complex), sea.omega, sea.phase,
                          sea.direction_deg, heading_deg=heading_deg, speed=speed)
    out = PhasorSum(channels=("eta",), phasors=S, omega=w, phase=p)
    return out.values(np.asarray(t, dtype=float))[:, 0]
