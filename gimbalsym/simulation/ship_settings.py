"""Settings of the Chapter 6 grid and the hydrodynamics it runs on (thesis Section 6.2.4).

Defaults: ``zeta_a = 0.035 m``, 0.5-1.2 Hz in 0.1 Hz steps, headings 180/165/150 deg,
ship stationary, 60 s runs, the last 30 s as steady state, the HMS Queen Mary model.
"""

from __future__ import annotations

import importlib.util
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import InputError
from ..excitation.ship import THESIS_PIVOT
from ..hydro.dof_sets import ALL_DOFS, DOFS
from ..ship.catalogue import get_ship, ship_names
from ..ship.hydrodynamics import from_analytic, from_capytaine
from ..validation import check_choice, collect
from ..waves.encounter import encounter_frequency
from .integrators import DEFAULT_REFINE, check_step
from .results import STEADY_WINDOW
from .ship_dofs import RESTORINGS, check_dof_set

__all__ = ["FREQUENCIES_HZ", "HEADINGS_DEG", "HYDRO_SOURCES", "RESTORINGS", "WAVE_AMPLITUDE",
           "SHIP_PANEL_SIZE", "ShipCampaignSettings", "check_pivot", "encounter_omegas",
           "hydrodynamics", "resolve_hydro_source"]

FREQUENCIES_HZ: tuple[float, ...] = (0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2)
"""Section 6.2.4 wave frequencies [Hz]."""

HEADINGS_DEG: tuple[float, ...] = (180.0, 165.0, 150.0)
"""Section 6.2.4 headings [deg] (180 = head seas)."""

WAVE_AMPLITUDE = 0.035
"""Section 6.2.4 wave amplitude ``zeta_a`` [m]."""

HYDRO_SOURCES: tuple[str, ...] = ("auto", "capytaine", "analytic")

SHIP_PANEL_SIZE = 0.12
"""Capytaine panel size of the ship-coupled runs [m] (88 panels on the Queen Mary model)."""

#: Converged RK4 for the ship grid: 0.01 s output, 4 substeps (2.5 ms internal step;
#: halving it changes pendulum RMS, transfer functions and P_thesis by < 2e-4 relative,
#: measured on the full model at 0.8-0.9 Hz; over the whole grid the full model's
#: measures by <= 5e-5 (audit 7e-7), the thesis model's free runs by up to 5e-4;
#: docs/ship_coupled.md).
SHIP_SUBSTEPS = 4


@dataclass(frozen=True)
class ShipCampaignSettings:
    """Settings of a Chapter 6 run (keyword-only, SI units).

    Attributes
    ----------
    frequencies_hz
        Wave frequencies [Hz] (inside the hydrodynamic data).
    headings_deg
        Ship headings relative to the waves [deg] (inside the hydrodynamic data).
    wave_amplitude
        Wave amplitude ``zeta_a`` [m] (>= 0).
    duration, window
        Simulated time and steady-state window [s] (``duration >= window``).
    dt, substeps
        Output step [s] and RK4 steps per output step.
    ship
        Ship catalogue name (``gimbalsym.ship.catalogue``).
    pivot
        Pivot ``(x_pp, y_pp, z_pp)`` [m] from the ship's CG (Table 6.1 default).
    hydro_source
        ``"auto"`` (Capytaine, cached, when importable; analytic otherwise),
        ``"capytaine"`` or ``"analytic"``.
    panel_size
        Capytaine panel size [m].
    n_threads
        Threads of the batched evaluation (does not change the numbers).
    compiled
        Compile the batched RK4 to C (default; ``False`` runs on the CasADi VM: no
        compilation, slower steps - short test runs).  Does not change the numbers.
    refine
        Models without an energy audit (``ship_gimbal_2dof``, the one-way runs): doublings
        of ``substeps`` allowed in a block whose sampled estimate fails (the step
        adapts, :func:`~.integrators.simulate_batch`); ``0`` keeps the step as given.
        The command line passes 0 for a step other than its default.
    vectorised
        Integrate the runs of a block in SIMD groups (:mod:`gimbalsym.numeric.simd`,
        default, with ``compiled``); ``False`` runs the scalar compiled path.  Does not
        change the numbers (tested to 1e-12 relative; bit-identical as measured).
    speed
        Ship speed ``U`` [m/s] (>= 0; default 0, at rest as the thesis).  Under way the
        frequencies are *wave* frequencies, met at the encounter frequency
        ``|omega - k U cos mu|`` (docs/under_way.md).
    dofs
        The ship's rigid-body DOF set (:data:`~gimbalsym.hydro.dof_sets.ALL_DOFS` names,
        matrix order; default heave, roll, pitch: the thesis's tow post holds the rest).
    restoring
        Horizontal restoring of the DOFs surge, sway, yaw (:data:`RESTORINGS`; default
        ``"tow-post"``, the thesis's).
    """

    frequencies_hz: tuple[float, ...] = field(default=FREQUENCIES_HZ, kw_only=True)
    headings_deg: tuple[float, ...] = field(default=HEADINGS_DEG, kw_only=True)
    wave_amplitude: float = field(default=WAVE_AMPLITUDE, kw_only=True)
    duration: float = field(default=60.0, kw_only=True)
    window: float = field(default=STEADY_WINDOW, kw_only=True)
    dt: float = field(default=0.01, kw_only=True)
    substeps: int = field(default=SHIP_SUBSTEPS, kw_only=True)
    ship: str = field(default="hms_queen_mary_model", kw_only=True)
    pivot: tuple[float, float, float] = field(default=THESIS_PIVOT, kw_only=True)
    hydro_source: str = field(default="auto", kw_only=True)
    panel_size: float = field(default=SHIP_PANEL_SIZE, kw_only=True)
    n_threads: int = field(default=2, kw_only=True)
    refine: int = field(default=DEFAULT_REFINE, kw_only=True)
    compiled: bool = field(default=True, kw_only=True)
    vectorised: bool = field(default=True, kw_only=True)
    speed: float = field(default=0.0, kw_only=True)
    dofs: tuple[str, ...] = field(default=DOFS, kw_only=True)
    restoring: str = field(default="tow-post", kw_only=True)

    def __post_init__(self) -> None:
        with collect() as v:
            freqs = tuple(v.number("freq_hz", f, "Hz", lower=0.0, lower_inclusive=False)
                          for f in self.frequencies_hz)
            heads = tuple(v.number("wave_heading_deg", h, "deg", lower=0.0, upper=360.0,
                                   upper_inclusive=False) for h in self.headings_deg)
            amp = v.number("wave_amplitude_m", self.wave_amplitude, "m", lower=0.0)
            win = v.number("window_s", self.window, "s", lower=0.0, lower_inclusive=False)
            dur = v.number("duration_s", self.duration, "s",
                           lower=win if win is not None else 0.0)
            dt = v.number("dt_s", self.dt, "s", lower=0.0, lower_inclusive=False)
            sub = v.integer("substeps", self.substeps, lower=1)
            v.choice("ship", self.ship, ship_names())
            v.choice("hydro_source", self.hydro_source, HYDRO_SOURCES)
            panel = v.number("panel_size_m", self.panel_size, "m", lower=0.0,
                             lower_inclusive=False)
            thr = v.integer("threads", self.n_threads, lower=1)
            v.integer("refine", self.refine, lower=0, upper=10)
            speed = v.number("speed_m_s", self.speed, "m/s", lower=0.0)
            v.choice("restoring", self.restoring, RESTORINGS)
            if not freqs or not heads:
                v.fail("freq_hz and wave_heading_deg need at least one value each")
        pivot = tuple(float(x) for x in self.pivot)
        if len(pivot) != 3:
            raise InputError(f"pivot must be (x_pp, y_pp, z_pp) [m], got {self.pivot!r}")
        check_pivot(self.ship, pivot)
        dofs = check_dof_set(self.dofs, self.restoring)
        # the step resolves the forcing the ship meets: the encounter frequency under way
        met = freqs if not speed else tuple(
            float(w) / (2 * math.pi) for w in encounter_omegas(
                self, frequencies_hz=freqs, headings_deg=heads))
        check_step(dt, [_Periodic(f) for f in met])
        for name, val in (("speed", speed), ("dofs", dofs), ("frequencies_hz", freqs),
                          ("headings_deg", heads),
                          ("wave_amplitude", amp), ("window", win), ("duration", dur),
                          ("dt", dt), ("substeps", sub), ("panel_size", panel),
                          ("n_threads", thr), ("pivot", pivot),
                          ("compiled", bool(self.compiled)),
                          ("vectorised", bool(self.vectorised))):
            object.__setattr__(self, name, val)

    def as_dict(self) -> dict[str, Any]:
        return {k: getattr(self, k) for k in self.__dataclass_fields__}

    def record(self) -> dict[str, Any]:
        """What determines the numbers (without ``n_threads``).

        The ship at rest on the thesis's tow post in heave, roll and pitch records no
        speed, DOF set or restoring (its resume keys are those of before they existed);
        any other value is part of the record, so results never mix.
        """
        rec = self.as_dict()
        rec.pop("n_threads")
        rec.pop("compiled")
        rec.pop("vectorised")
        if (self.speed, self.dofs, self.restoring) == (0.0, DOFS, "tow-post"):
            for k in ("speed", "dofs", "restoring"):
                rec.pop(k)
        return rec


class _Periodic:
    """Just enough of an excitation for :func:`check_step` (its highest frequency)."""

    def __init__(self, f_hz: float) -> None:
        self.max_frequency_hz = f_hz


def pivot_bounds(ship_name: str) -> tuple[tuple[float, float], ...]:
    """Box [m] from the ship's CG that a pivot must lie in: ``(x, y, z)`` ranges.

    x within the overall length about midships, y within the overall beam, z from the
    keel up to half a waterline length above it (the harvester's frame stands above the
    deck: Table 6.1's pivot is 0.41 m above the CG, 0.30 m above the 0.19 m deep hull).
    """

    s = get_ship(ship_name)
    half_l = 0.5 * (s.length_overall or s.length_wl)
    half_b = 0.5 * (s.beam_overall or s.beam)
    x_mid = -s.lcg  # midships seen from the CG
    return ((x_mid - half_l, x_mid + half_l), (-half_b, half_b),
            (-s.vcg, -s.vcg + 0.5 * s.length_wl))


def check_pivot(ship_name: str, pivot: tuple[float, float, float]) -> None:
    """``InputError`` when the pivot is outside :func:`pivot_bounds` (all axes at once)."""
    bounds = pivot_bounds(ship_name)
    with collect() as v:
        for name, value, (lo, hi) in zip(("x_pp", "y_pp", "z_pp"), pivot, bounds,
                                         strict=True):
            if not (math.isfinite(value) and lo <= value <= hi):
                v.fail(f"{name} = {value:g} m is outside the hull's bounding box of "
                       f"{ship_name}; valid range [{lo:.4g}, {hi:.4g}] m")


def hydrodynamics(settings: ShipCampaignSettings, *, frequencies_hz: Any = None,
                  headings_deg: Any = None, executor: Any = None) -> Any:
    """The :class:`~gimbalsym.hydro.coefficients.ShipHydrodynamics` of a run.

    Computed on the Section 6.2.4 grid (0.5-1.2 Hz, 150-180 deg) joined with the
    requested frequencies/headings; runs outside it are refused by :func:`check_inside`.
    Capytaine results are cached (``$GIMBALSYM_CACHE_DIR/hydro``); a BEM solve runs its
    wave frequencies where ``executor``
    (:class:`~gimbalsym.runner.executor.ExecutorSettings`) says (default: here).
    """

    ship = get_ship(settings.ship)
    f = np.union1d(FREQUENCIES_HZ, frequencies_hz if frequencies_hz is not None
                   else settings.frequencies_hz)
    h = np.union1d(HEADINGS_DEG, headings_deg if headings_deg is not None
                   else settings.headings_deg)
    f = f[(f >= FREQUENCIES_HZ[0] - 1e-12) & (f <= FREQUENCIES_HZ[-1] + 1e-12)]
    w = 2 * np.pi * f
    if settings.speed != 0.0:
        # under way the radiation data are read at the encounter frequencies: the grid
        # holds them too (exact there, no interpolation), the excitation at the waves'
        ship = ship.replace(speed=settings.speed)
        w = np.union1d(w, encounter_omegas(settings, frequencies_hz=f, headings_deg=h))
    # the six-DOF models take six-DOF data (their DOFs outside the set are locked)
    kw: dict[str, Any] = {} if settings.dofs == DOFS else {"dofs": ALL_DOFS}
    if resolve_hydro_source(settings.hydro_source) == "capytaine":
        return from_capytaine(ship, omega=w, heading_deg=h, panel_size=settings.panel_size,
                              executor=executor, **kw)
    return from_analytic(ship, omega=w, heading_deg=h, **kw)


def encounter_omegas(settings: ShipCampaignSettings, *, frequencies_hz: Any = None,
                     headings_deg: Any = None) -> np.ndarray:
    """Encounter frequencies ``|omega - k U cos mu|`` [rad/s] of every (frequency,
    heading) of the settings (or of the given ones), sorted, distinct; the wave
    frequencies at rest."""
    f = np.asarray(settings.frequencies_hz if frequencies_hz is None else frequencies_hz,
                   dtype=float)
    h = settings.headings_deg if headings_deg is None else headings_deg
    return np.unique(np.concatenate([
        np.atleast_1d(encounter_frequency(2 * np.pi * f, speed=settings.speed,
                                          heading_deg=float(mu) % 360.0)) for mu in h]))


def check_inside(hydro: Any, settings: ShipCampaignSettings) -> None:
    """One-line ``InputError`` for frequencies/headings outside the hydrodynamic data."""
    f_lo, f_hi = (float(x) / (2 * math.pi) for x in (hydro.omega[0], hydro.omega[-1]))
    h_lo, h_hi = float(hydro.heading_deg[0]), float(hydro.heading_deg[-1])
    with collect() as v:
        for f in settings.frequencies_hz:
            if not f_lo - 1e-9 <= f <= f_hi + 1e-9:
                v.fail(f"freq_hz = {f:g} Hz is outside the hydrodynamic data ({hydro.source}); "
                       f"valid range [{f_lo:.4g}, {f_hi:.4g}] Hz")
        for h in settings.headings_deg:
            if not h_lo - 1e-9 <= h <= h_hi + 1e-9:
                v.fail(f"wave_heading_deg = {h:g} deg is not covered by the hydrodynamic data "
                       f"({hydro.source}); valid range [{h_lo:g}, {h_hi:g}] deg")


def resolve_hydro_source(name: str) -> str:
    """``"capytaine"`` or ``"analytic"``: ``"auto"`` is Capytaine when it is importable."""
    source = check_source(name)
    if source == "auto":
        # found, not imported: the import is ~0.5 s a cached BEM read does not need
        return "capytaine" if importlib.util.find_spec("capytaine") is not None else "analytic"
    return source


def check_source(name: str) -> str:
    return check_choice("hydro_source", name, HYDRO_SOURCES)
