r"""Irregular seas on a ship: wave elevation, excitation forces and ship-driven pivot motion.

A sea state (a :class:`~gimbalsym.waves.spectra.WaveSpectrum`: Bretschneider/ITTC,
JONSWAP, tabulated; :func:`~gimbalsym.waves.sea_areas.sea_area` and
:func:`~gimbalsym.waves.sea_areas.global_sea_states` give Appendix A's) is discretised
into components (:func:`discretise_sea`)::

    zeta(t) = sum_k a_k cos(w_k t + p_k),        a_k = sqrt(2 S(w_k) D(th_m) dw dth),

with phases ``p_k ~ U[0, 2 pi)`` from ``numpy.random.default_rng(seed)`` (an integer).

* ``spacing="equal_spacing"``: ``w_k = k dw`` (the grid and phase draw of
  :func:`gimbalsym.waves.timeseries.realisation`, which gives the same elevation); the
  record repeats after ``2 pi / dw``, which must be at least the run (refused otherwise);
  default ``dw = pi / duration`` (repeat period twice the run);
* ``spacing="equal_energy"``: ``n_components`` bins of equal variance, each component at
  its bin's centroid frequency with the bin's variance (no repeat period).
* ``spreading_s``: cos-2s directional spreading ``D(th) ~ cos^{2s}(th / 2)`` on
  ``n_directions`` directions about the mean wave direction; every (frequency, direction)
  pair is a component with its own phase.

:class:`PhasorSum` is the one sum-of-components excitation: channel ``c`` is
``sum_k Re(S_ck e^{i(w_k t + p_k)})``.  :func:`irregular_wave_forces` gives channels
``F3, F4, F5`` from the BEM excitation per metre ``X_j(w, heading)`` of a
:class:`~gimbalsym.hydro.coefficients.ShipHydrodynamics` (``S_jk = a_k X_j(w_k, h_k)``);
:func:`irregular_ship_motion` the nine pivot channels of the bare hull's RAO motion, per
component exactly as :class:`~gimbalsym.excitation.ship.ShipMotionExcitation` (one-way
coupling, the cheap screening option).  Headings follow the CLI contract (180 = head seas);
a component's heading outside the data is used through its port-starboard mirror image
(``F4`` and roll change sign), else refused.

Components outside the hydrodynamic data's frequency range cannot be given forces: they
are left out of the forces (not of the elevation) with a warning that names the fraction
of the variance outside; with no variance inside, an :class:`~gimbalsym.errors.InputError`.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from ..errors import InputError
from ..hydro.coefficients import _TOL, _weights
from ..hydro.dof_sets import _numbers
from ..validation import check_array, check_choice, check_integer, check_number
from ..waves.encounter import encounter_frequency
from ..waves.timeseries import component_frequencies
from .base import as_times
from .channels import PIVOT_CHANNELS
from .encounter_phasors import encountered
from .periodic_grid import periodic_sum_on_grid
from .phasor_sum import PhasorSum
from .ship import THESIS_PIVOT, ShipMotionExcitation

if TYPE_CHECKING:  # pragma: no cover
    from ..hydro.coefficients import ShipHydrodynamics
    from ..waves.spectra import WaveSpectrum

__all__ = ["SPACINGS", "PhasorSum", "SeaComponents", "discretise_sea", "excitation_per_metre",
           "excitation_table", "periodic_sum_on_grid",
           "encountered", "irregular_ship_motion", "irregular_wave_forces",
           "variance_outside"]

SPACINGS: tuple[str, str] = ("equal_spacing", "equal_energy")
WAVE_FORCE_CHANNELS: tuple[str, str, str] = ("F3", "F4", "F5")
#: Warn when more than this fraction of the variance is outside the hydrodynamic data.
OUTSIDE_WARNING = 0.01


@dataclass(frozen=True)
class SeaComponents:
    """A discretised sea: one row per component.

    Attributes
    ----------
    omega
        Component frequencies [rad/s].
    amplitude
        Elevation amplitudes ``a_k`` [m].
    phase
        Phases ``p_k`` [rad].
    direction_deg
        Component direction relative to the mean wave direction [deg] (0 without
        spreading); the component heading is the ship heading minus it.
    period_s
        Repeat period [s] (equal spacing) or ``None``.
    spacing, seed
        How it was made.
    """

    omega: NDArray[np.float64]
    amplitude: NDArray[np.float64]
    phase: NDArray[np.float64]
    direction_deg: NDArray[np.float64]
    period_s: float | None
    spacing: str
    seed: int

    @property
    def variance(self) -> float:
        """Variance of the elevation ``sum a_k^2 / 2`` [m^2]."""
        return float(np.sum(self.amplitude**2) / 2.0)

    def elevation(self, t: Any) -> NDArray[np.float64]:
        """Wave elevation at the ship's origin [m] at times ``t`` [s]."""
        tt = as_times(t)
        out = np.empty(tt.size)
        chunk = max(1, 2_000_000 // max(self.omega.size, 1))
        for s in range(0, tt.size, chunk):
            arg = np.outer(tt[s:s + chunk], self.omega) + self.phase
            out[s:s + chunk] = np.cos(arg) @ self.amplitude
        return out

    def elevation_on_grid(self, t0: float, step: float, n: int) -> NDArray[np.float64]:
        """:meth:`elevation` at ``t0 + j step``, ``j = 0 .. n-1`` [m]: one inverse FFT
        when the sea repeats on the grid (:func:`periodic_sum_on_grid`), else the sum."""
        step = check_number("step", step, "s", lower=0.0, lower_inclusive=False)
        n = check_integer("n", n, lower=1)
        grid = periodic_sum_on_grid(self.amplitude[None, :], self.phase, self.omega,
                                    self.period_s, t0, step, n)
        return self.elevation(t0 + step * np.arange(n)) if grid is None else grid[:, 0]

    def select(self, keep: NDArray[np.bool_]) -> SeaComponents:
        """The components where ``keep`` is true."""
        return SeaComponents(self.omega[keep], self.amplitude[keep], self.phase[keep],
                             self.direction_deg[keep], self.period_s, self.spacing, self.seed)


def _check_seed(seed: Any) -> int:
    return check_integer("seed", seed, lower=0)


def _spreading(s: float, n: int) -> tuple[NDArray, NDArray]:
    """Directions [deg] (midpoints on (-180, 180)) and cos-2s weights summing to 1."""
    th = -np.pi + (np.arange(n) + 0.5) * (2.0 * np.pi / n)
    w = np.cos(th / 2.0) ** (2.0 * s)
    return np.rad2deg(th), w / w.sum()


def _equal_energy(spectrum: WaveSpectrum, n: int, lo: float, hi: float
                  ) -> tuple[NDArray, NDArray]:
    """Centroid frequencies and variances of ``n`` equal-variance bins on ``[lo, hi]``."""
    grid = np.linspace(lo, hi, 20_000)
    dens = spectrum.density(grid)
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (dens[1:] + dens[:-1]) * np.diff(grid))])
    first = np.concatenate([[0.0], np.cumsum(0.5 * (dens[1:] * grid[1:] + dens[:-1] * grid[:-1])
                                             * np.diff(grid))])
    edges_v = np.linspace(0.0, cum[-1], n + 1)
    edges = np.interp(edges_v, cum, grid)
    var = np.diff(edges_v)
    mom = np.diff(np.interp(edges, grid, first))
    return mom / var, var


def discretise_sea(spectrum: WaveSpectrum, *, seed: int, duration: float,
                   spacing: str = "equal_spacing", domega: float | None = None,
                   omega_range: tuple[float, float] | None = None, n_components: int = 200,
                   spreading_s: float | None = None, n_directions: int = 9,
                   min_components: int = 20) -> SeaComponents:
    """Random-phase components of ``spectrum`` for a run of ``duration`` [s] (module doc).

    Parameters
    ----------
    spectrum
        Elevation spectrum ``S(w)`` [m^2 s/rad].
    seed
        Integer seed of the phases (>= 0).
    duration
        Length of the run [s]; equal spacing refuses a repeat period shorter than it.
    spacing
        ``"equal_spacing"`` or ``"equal_energy"``.
    domega
        Equal spacing step [rad/s] (default ``pi / duration``).
    omega_range
        ``(lo, hi)`` [rad/s] of the components (equal energy; default the range holding
        all but 1e-6 of the variance); equal spacing uses ``k dw`` up to ``hi``.
    n_components
        Frequencies of the equal-energy discretisation.
    spreading_s, n_directions
        cos-2s spreading exponent ``s`` (> 0; ``None``: long-crested) and directions.
    min_components
        Fewest components inside the band holding 98 % of the variance: a run so short
        that ``dw = pi / duration`` resolves the spectrum more coarsely is refused.
    """

    seed = _check_seed(seed)
    spacing = check_choice("spacing", spacing, SPACINGS)
    T = check_number("duration_s", duration, "s", lower=0.0, lower_inclusive=False)
    total = spectrum.variance
    if omega_range is None:
        wmax = float(component_frequencies(spectrum, domega=spectrum.peak_frequency / 50.0)[-1])
        lo, hi = 1e-3 * spectrum.peak_frequency, wmax
    else:
        lo = check_number("omega_min", omega_range[0], "rad/s", lower=0.0, lower_inclusive=False)
        hi = check_number("omega_max", omega_range[1], "rad/s", lower=lo, lower_inclusive=False)
    rng = np.random.default_rng(seed)
    if spacing == "equal_spacing":
        dw = math.pi / T if domega is None else check_number(
            "domega", domega, "rad/s", lower=0.0, lower_inclusive=False)
        period = 2.0 * math.pi / dw
        if T > period * (1.0 + 1e-12):
            raise InputError(f"duration_s = {T:g} s is longer than the repeat period "
                             f"2 pi / domega = {period:g} s of the equal-spacing sea; valid "
                             f"range (0, {period:g}] s (smaller domega or equal_energy)")
        w = component_frequencies(spectrum, domega=dw, omega_max=hi)
        band = np.interp([0.01, 0.99], spectrum.cumulative(w) / total, w)
        inside = int(np.count_nonzero((w >= band[0]) & (w <= band[1])))
        if inside < min_components and domega is not None:
            need = (band[1] - band[0]) / min_components
            raise InputError(f"domega = {dw:.4g} rad/s is too coarse for this spectrum: it "
                             f"puts {inside} components in its 98 % band [{band[0]:.3g}, "
                             f"{band[1]:.3g}] rad/s; valid range domega <= {need:.4g} rad/s "
                             f"(a repeat period 2 pi / domega >= {2 * math.pi / need:.3g} s)")
        if inside < min_components:
            need = math.pi * min_components / (band[1] - band[0])
            raise InputError(f"duration_s = {T:g} s is too short for this spectrum: "
                             f"domega = {dw:.4g} rad/s puts {inside} components in its "
                             f"98 % band [{band[0]:.3g}, {band[1]:.3g}] rad/s; valid range "
                             f"duration_s >= {need:.3g} s ({min_components} components)")
        var = spectrum.density(w) * dw
    else:
        n = check_integer("n_components", n_components, lower=1, upper=100_000)
        w, var = _equal_energy(spectrum, n, lo, hi)
        period = None
    if spreading_s is None:
        dirs, wd = np.zeros(1), np.ones(1)
    else:
        s = check_number("spreading_s", spreading_s, "-", lower=0.0, lower_inclusive=False)
        m = check_integer("n_directions", n_directions, lower=1, upper=360)
        dirs, wd = _spreading(s, m)
    om = np.repeat(w, dirs.size)
    amp = np.sqrt(2.0 * np.outer(var, wd).ravel())
    direction = np.tile(dirs, w.size)
    phase = rng.uniform(0.0, 2.0 * math.pi, size=om.size)
    return SeaComponents(om, amp, phase, direction, period, spacing, seed)


def _inside(sea: SeaComponents, hydro: ShipHydrodynamics) -> NDArray[np.bool_]:
    lo, hi = float(hydro.omega[0]), float(hydro.omega[-1])
    return (sea.omega >= lo * (1 - 1e-12)) & (sea.omega <= hi * (1 + 1e-12))


def variance_outside(sea: SeaComponents, hydro: ShipHydrodynamics) -> float:
    """Fraction [-] of the variance of ``sea`` on components outside the data's range."""
    var = sea.amplitude**2
    return float(var[~_inside(sea, hydro)].sum() / max(var.sum(), 1e-300))


def _in_range(sea: SeaComponents, hydro: ShipHydrodynamics) -> SeaComponents:
    lo, hi = float(hydro.omega[0]), float(hydro.omega[-1])
    keep = _inside(sea, hydro)
    outside = variance_outside(sea, hydro)
    if not np.any(keep & (sea.amplitude > 0.0)):
        raise InputError(f"the spectrum has no energy inside the hydrodynamic data range "
                         f"[{lo:g}, {hi:g}] rad/s ({outside:.1%} of its variance outside)")
    if outside > OUTSIDE_WARNING:
        warnings.warn(f"{outside:.1%} of the variance of the sea lies outside the "
                      f"hydrodynamic data range [{lo:g}, {hi:g}] rad/s and drives no forces",
                      stacklevel=3)
    return sea.select(keep)


def _mirrored(hydro: ShipHydrodynamics, heading: float) -> tuple[float, bool]:
    """The data heading [deg] of ``heading`` and whether it is the port-starboard mirror
    image; InputError when neither is inside the data."""
    h = heading % 360.0
    lo, hi = float(hydro.heading_deg[0]), float(hydro.heading_deg[-1])
    if lo - 1e-9 <= h <= hi + 1e-9:
        return h, False
    if lo - 1e-9 <= 360.0 - h <= hi + 1e-9:
        return 360.0 - h, True
    raise InputError(f"wave_heading_deg = {heading:g} deg is out of range; valid range "
                     f"[{lo:g}, {hi:g}] deg or its mirror image (the hydrodynamic data)")


def _mirror_sign(dofs: tuple[str, ...]) -> NDArray:
    """Port-starboard mirror image: sway, roll and yaw change sign."""
    return np.array([-1.0 if d in ("sway", "roll", "yaw") else 1.0 for d in dofs])


def excitation_per_metre(hydro: ShipHydrodynamics, omega: float, heading: float) -> NDArray:
    """Excitation per metre at one frequency and heading, using the mirror image."""
    h, mirror = _mirrored(hydro, heading)
    x = np.array(hydro.at(omega, h).excitation)
    if mirror:
        x = x * _mirror_sign(tuple(hydro.dofs))
    return x


def excitation_table(hydro: ShipHydrodynamics, omega: Any, heading: float) -> NDArray:
    """:func:`excitation_per_metre` at every ``omega`` [rad/s] (one heading [deg]),
    ``(n, k)`` complex (``k`` DOFs of the data): the same interpolation arithmetic as
    :meth:`~gimbalsym.hydro.coefficients.ShipHydrodynamics.at`, vectorised (equal bit
    for bit), for the thousands of components of a long equal-spacing sea."""

    h, mirror = _mirrored(hydro, heading)
    grid = hydro.omega
    span = max(abs(float(grid[-1])), 1.0) * _TOL
    v = check_array("omega", omega, "rad/s", lower=float(grid[0]) - span,
                    upper=float(grid[-1]) + span, allow_empty=True)
    j0, j1, wj = _weights("heading_deg", hydro.heading_deg, h, "deg")
    F = hydro.excitation
    if grid.size == 1:
        i0 = i1 = np.zeros(v.size, dtype=int)
        wi = np.zeros(v.size)
    else:
        i0 = np.clip(np.searchsorted(grid, v) - 1, 0, grid.size - 2)
        i1 = i0 + 1
        wi = np.clip((v - grid[i0]) / (grid[i1] - grid[i0]), 0.0, 1.0)
    wi = wi[:, None]
    x = ((1 - wi) * ((1 - wj) * F[i0, j0] + wj * F[i0, j1])
         + wi * ((1 - wj) * F[i1, j0] + wj * F[i1, j1])).astype(complex)
    if mirror:
        x = x * _mirror_sign(tuple(hydro.dofs))[None, :]
    return x


def irregular_wave_forces(hydro: ShipHydrodynamics, sea: SeaComponents, *,
                          heading_deg: float) -> PhasorSum:
    """Channels ``F3`` [N], ``F4``, ``F5`` [N*m] of ``sea`` on the ship at ``heading_deg``
    (six-DOF data: ``F1 ... F6`` of the data's DOFs)."""
    h = check_number("wave_heading_deg", heading_deg, "deg")
    part = _in_range(sea, hydro)
    rel = h - np.asarray(part.direction_deg, dtype=float)
    dofs = tuple(hydro.dofs)
    X = np.empty((part.omega.size, len(dofs)), dtype=complex)
    for r in np.unique(rel):  # one heading per spreading direction
        at = rel == r
        X[at] = excitation_table(hydro, part.omega[at], float(r))
    S = (part.amplitude[:, None] * X).T
    w, ph, period = part.omega, part.phase, sea.period_s
    if hydro.speed != 0.0:
        S, w, ph = encountered(S, part.omega, part.phase, part.direction_deg,
                               heading_deg=h, speed=hydro.speed)
        period = None  # the encounter frequencies are no longer on one grid
    channels = tuple(f"F{n}" for n in _numbers(dofs))
    return PhasorSum(channels=channels, phasors=S, omega=w, phase=ph, period_s=period,
                     units={c: "N" if c in ("F1", "F2", "F3") else "N*m" for c in channels})


def irregular_ship_motion(hydro: ShipHydrodynamics, sea: SeaComponents, *,
                          heading_deg: float, pivot: tuple[float, float, float] = THESIS_PIVOT,
                          tilt_gravity: bool = True) -> PhasorSum:
    """Nine pivot channels of the bare hull's RAO motion in ``sea`` (one-way coupling)."""
    h = check_number("wave_heading_deg", heading_deg, "deg")
    part = _in_range(sea, hydro)
    if hydro.speed != 0.0:
        return _ship_motion_under_way(hydro, part, h, pivot, tilt_gravity)
    cols = []
    for w, d, a in zip(part.omega, part.direction_deg, part.amplitude, strict=True):
        Z = hydro.impedance(float(w))
        motion = a * np.linalg.solve(Z, excitation_per_metre(hydro, float(w), h - d))
        cols.append(ShipMotionExcitation(frequency_hz=w / (2 * math.pi), motion=tuple(motion),
                                         pivot=pivot, tilt_gravity=tilt_gravity).phasor_vector())
    return PhasorSum(channels=PIVOT_CHANNELS, phasors=np.array(cols).T, omega=part.omega,
                     phase=part.phase, period_s=sea.period_s)


def _ship_motion_under_way(hydro: ShipHydrodynamics, part: SeaComponents, h: float,
                           pivot: tuple[float, float, float], tilt_gravity: bool) -> PhasorSum:
    """:func:`irregular_ship_motion` at ``hydro.speed``: each component's RAO at its
    encounter frequency, the pivot kinematics at that frequency (:func:`encountered`)."""
    motion = np.empty((3, part.omega.size), dtype=complex)
    for k, (w, d, a) in enumerate(zip(part.omega, part.direction_deg, part.amplitude,
                                      strict=True)):
        hh, mirror = _mirrored(hydro, h - d)
        p = hydro.at(float(w), hh)  # at |w_e|; its excitation conjugated when overtaken
        x = np.array(p.excitation)
        if mirror:
            x[1] = -x[1]
        xi = a * np.linalg.solve(hydro._impedance(p), x)
        # back to the wave-frequency phasor that `encountered` maps (and conjugates)
        motion[:, k] = np.conj(xi) if _overtaken(float(w), h - d, hydro.speed) else xi
    S, we, ph = encountered(motion, part.omega, part.phase, part.direction_deg,
                            heading_deg=h, speed=hydro.speed)
    cols = [ShipMotionExcitation(frequency_hz=w / (2 * math.pi), motion=tuple(S[:, k]),
                                 pivot=pivot, tilt_gravity=tilt_gravity).phasor_vector()
            for k, w in enumerate(we)]
    return PhasorSum(channels=PIVOT_CHANNELS, phasors=np.array(cols).T, omega=we, phase=ph)


def _overtaken(w: float, heading: float, speed: float) -> bool:

    return float(encounter_frequency(w, speed=speed, heading_deg=heading % 360.0,
                                     signed=True)) < 0.0

