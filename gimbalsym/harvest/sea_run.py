"""One irregular-sea time-domain run of a ship-coupled harvester (``gimbalsym sea-simulate``).

The ship-coupled model composed with the radiation memory of its hydrodynamic data
(:func:`~.timedomain.harvest_memory`, :func:`~gimbalsym.simulation.cummins.cummins_model`)
is driven by either

* a seeded random-phase sea of a spectrum (:func:`~.timedomain.sea_of_cell`: components on
  ``k 2 pi / duration_s``, so the averaging window is exactly one repeat period, as every
  cell of the time-domain power matrix), its forces the BEM per-frequency sum
  (:func:`~gimbalsym.excitation.irregular_waves.irregular_wave_forces`); or
* a measured elevation record through the excitation impulse response
  (:func:`~gimbalsym.excitation.elevation_record.elevation_record_forces`; the forces exist
  on the record minus twice the kernel half-length),

and integrated by the tabulated RK4 of long irregular runs
(:func:`~gimbalsym.simulation.sampled_rk4.simulate_tabulated`), the PTO and electrical
energy integrated with the state.  The result is an ``xarray.Dataset`` of time histories
(with units) and the run's summary (mean powers over the window after ``transient_s``,
RMS motions, the memory's fit and whether it is trusted).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr

from ..errors import InputError
from ..excitation.elevation_record import elevation_record_forces
from ..excitation.irregular_waves import irregular_wave_forces, variance_outside
from ..numeric.loader import load_model
from ..simulation.audit import audit
from ..simulation.coulomb_rk4 import SCHEMES
from ..simulation.cummins import WAVE_INPUTS, cummins_model
from ..simulation.sampled_rk4 import simulate_tabulated
from ..simulation.ship_configs import ship_model_problem
from ..simulation.system import System
from ..user_models import is_user_model
from ..validation import check_number, collect
from ..waves.steepness import check_sea_state
from .nonlinear_matrix import memory_fit_error, memory_trust
from .timedomain import check_whole_steps, cummins_parameters, harvest_memory, sea_of_cell
from .transfer import SHIP_MODELS, harvester_defaults

__all__ = ["AUDIT_TRUST", "MOTIONS", "sea_run"]

#: Coordinates of the ship-coupled models whose RMS is reported, with units.
MOTIONS: Mapping[str, str] = {"z_s": "m", "phi_s": "rad", "theta_s": "rad",
                              "theta_p": "rad", "phi_p": "rad"}

AUDIT_TRUST = 1e-3
"""Largest relative closure of the run's energy audit that a trusted run may have (a run
at its converged step closes to ~1e-5 .. 2e-4; a step near RK4's stability limit does not)."""

_LONG = {"z_s": "ship heave", "phi_s": "ship roll", "theta_s": "ship pitch",
         "theta_p": "pendulum angle theta_p", "phi_p": "pendulum angle phi_p"}


def _record_forces(hydro: Any, record: Any, heading: float, transient: float,
                   duration: float | None, dt: float) -> tuple[Any, float, Any]:
    """Forces, averaging window [s] and elevation-at-run-time function of a record."""

    exc = elevation_record_forces(hydro, record, heading_deg=heading)
    span = float(exc.duration_s)
    if not transient < span:
        raise InputError(f"transient_s = {transient:g} s is not shorter than the record's "
                         f"force span {span:g} s (the record minus twice the kernel "
                         f"half-length {exc.half_length_s:g} s); valid range [0, {span:g}) s")
    if duration is None:
        duration = math.floor((span - transient) / dt + 1e-9) * dt
    elif transient + duration > span * (1 + 1e-12):
        raise InputError(f"duration_s = {duration:g} s is out of range: the record's forces "
                         f"last {span:g} s, {span - transient:g} s after transient_s = "
                         f"{transient:g} s; valid range (0, {span - transient:g}] s")
    if not duration > 0.0:
        raise InputError(f"the record's force span {span:g} s leaves no averaging window "
                         f"after transient_s = {transient:g} s at dt_s = {dt:g} s")
    t0 = exc.record_offset_s

    def elevation(t: np.ndarray) -> np.ndarray:
        return np.interp(t + t0, record.t, record.elevation)

    return exc, float(duration), elevation


def sea_run(model_name: str, hydrodynamics: Any, *, heading_deg: float, transient_s: float,
            dt_s: float, substeps: int, coulomb: bool, parameters: Mapping[str, float],
            duration_s: float | None = None, spectrum: Any = None, seed: int | None = None,
            record: Any = None, memory: Any = None, scheme: str = "auto") -> Any:
    """One Cummins run in an irregular sea (module docstring) as an ``xarray.Dataset``.

    Parameters
    ----------
    model_name
        ``"ship_gimbal_2dof"``, ``"ship_full_gimbal"`` or a user model composed on the
        catalogue ship (``file.py:FUNCTION``; the compose convention,
        :func:`~gimbalsym.simulation.ship_configs.ship_model_problem`): its own parameter
        values (no default PTO damping), its coordinates reported, ``P_elec`` only when
        it has a generator.
    hydrodynamics
        :class:`~gimbalsym.hydro.coefficients.ShipHydrodynamics` of the ship.
    heading_deg
        Ship heading relative to the waves [deg] (180 = head seas).
    transient_s, duration_s
        Discarded start and averaging window [s] (whole numbers of ``dt_s``).  With a
        spectrum ``duration_s`` is required (= the sea's repeat period); with a record the
        default is all of the record's force span after the transient.
    dt_s, substeps
        RK4 output step [s] and steps per output step.
    coulomb
        Keep the joints' Coulomb friction (default in the harvest: dropped).
    parameters
        Harvester overrides on top of :func:`~.transfer.harvester_defaults`.
    spectrum, seed
        A :class:`~gimbalsym.waves.spectra.WaveSpectrum` and the integer seed of its phases.
    record
        An :class:`~gimbalsym.excitation.elevation_record.ElevationRecord` instead.
    memory
        The ship's radiation memory (default :func:`~.timedomain.harvest_memory`).
    scheme
        ``"rk4"``, ``"rk4-coulomb"`` (:mod:`gimbalsym.simulation.coulomb_rk4`: the
        friction joints' stick and crossings stepped accurately) or ``"auto"`` (default:
        ``"rk4-coulomb"`` with ``coulomb``, else ``"rk4"``).

    Returns
    -------
    xarray.Dataset
        On ``time`` [s] (0 = start of the run): ``eta`` [m], the coordinates of
        :data:`MOTIONS`, the wave forces ``F3`` [N], ``F4``, ``F5`` [N m], ``P_pto`` and
        ``P_elec`` [W]; scalars ``mean_P_pto``, ``mean_P_elec`` [W] (energy over the window
        / its length) and ``rms_<coordinate>``; attributes of the run, the memory's
        ``memory_max_fit_error``, the energy audit's ``audit_closure`` (NaN for a model
        without one Lagrangian, ``ship_gimbal_2dof``), ``trusted`` (1/0: the memory fits
        and the audit closes to :data:`AUDIT_TRUST`) and ``trust_reason``.
    """


    if (spectrum is None) == (record is None):
        raise InputError("give either a spectrum (with a seed) or an elevation record")

    user = model_name not in SHIP_MODELS and is_user_model(model_name)
    with collect() as v:
        if not user:
            v.choice("model", model_name, SHIP_MODELS)
        h = v.number("wave_heading_deg", heading_deg, "deg", lower=0.0, upper=360.0)
        dt = v.number("dt_s", dt_s, "s", lower=0.0, lower_inclusive=False, upper=1.0)
        skip = v.number("transient_s", transient_s, "s", lower=0.0, upper=1e6)
        n_sub = v.integer("substeps", substeps, lower=1, upper=50)
        scheme = v.choice("scheme", scheme, ("auto", *SCHEMES))
        if duration_s is not None:
            v.number("duration_s", duration_s, "s", lower=0.0, lower_inclusive=False,
                     upper=1e6)
    check_whole_steps("transient_s", skip, dt)
    mem = harvest_memory(hydrodynamics) if memory is None else memory
    base = load_model(model_name)
    if user:

        problem = ship_model_problem(base)
        if problem is not None:
            raise InputError(f"model {base.name!r} ({model_name}) is not a ship-coupled model: "
                             f"it lacks {problem}")
    model = cummins_model(base, mem)
    system = System(model, channels=WAVE_INPUTS, energy=True)
    # a user model as its author defined it: no default PTO damping
    pv = cummins_parameters(model, parameters, bool(coulomb),
                            defaults=harvester_defaults(model_name))
    p = system.parameter_vector(pv)
    motions = MOTIONS if not user else {
        c: ("m" if c in ("x_s", "y_s", "z_s") else "rad") for c in model.coordinates}
    attrs: dict[str, Any] = {"model": base.name if user else model_name, "heading_deg": h,
                             "coupling": "two-way"}
    if user:
        attrs["model_reference"] = str(model_name)
    if record is not None:
        exc, T, elevation = _record_forces(hydrodynamics, record, h, skip, duration_s, dt)
        attrs |= {"sea": "elevation record", "record": str(record.source),
                  "record_offset_s": float(exc.record_offset_s)}
    else:
        if duration_s is None:
            raise InputError("duration_s is required with a spectrum (the repeat period "
                             "of the sea) [s]")
        T = check_number("duration_s", duration_s, "s", lower=0.0, lower_inclusive=False)
        check_sea_state(spectrum, what="the spectrum's sea")  # the one breaking rule
        sea = sea_of_cell(spectrum, T, seed=0 if seed is None else seed)
        outside = variance_outside(sea, hydrodynamics)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # reported as variance_outside below
            exc = irregular_wave_forces(hydrodynamics, sea, heading_deg=h)
        def elevation(t: np.ndarray) -> np.ndarray:
            # the run's times are j dt: one inverse FFT of all components, as the forces
            # (a direct sum is O(components x samples): hours for a 3-hour run)
            return sea.elevation_on_grid(float(t[0]), dt, t.size)

        attrs |= {"sea": "spectrum", "spectrum": type(spectrum).__name__,
                  "hs_m": float(spectrum.hs), "seed": int(sea.seed),
                  "components": int(sea.omega.size), "variance_outside": float(outside)}
    check_whole_steps("duration_s", T, dt)
    if scheme == "auto":
        scheme = "rk4-coulomb" if coulomb else "rk4"
    sim = simulate_tabulated(system, exc, duration=skip + T, dt=dt, substeps=n_sub,
                             parameters=p, scheme=scheme)[0]
    k = int(round(skip / dt))
    t = np.asarray(sim.t, dtype=float)
    sig = sim.signals()
    coords = list(model.coordinates)
    data: dict[str, Any] = {"eta": ("time", elevation(t), {"units": "m",
                                                           "long_name": "wave elevation"})}
    for name, unit in motions.items():
        what = _LONG.get(name, f"coordinate {name}")
        data[name] = ("time", sim.x[:, coords.index(name)], {"units": unit,
                                                              "long_name": what})
        data[f"rms_{name}"] = ((), float(np.sqrt(np.mean(sim.x[k:, coords.index(name)]**2))),
                               {"units": unit, "long_name": f"RMS of {what} over "
                                "the averaging window"})
    for name, unit in (("F3", "N"), ("F4", "N m"), ("F5", "N m")):
        data[name] = ("time", sig[name], {"units": unit, "long_name": "wave force"})
    for name in ("P_pto", "P_elec"):
        if name not in sig:  # a user model without a generator has no P_elec
            continue
        w = sim.work["W" + name[1:]]
        data[name] = ("time", sig[name], {"units": "W"})
        data[f"mean_{name}"] = ((), float((w[-1] - w[k]) / T),
                                {"units": "W", "long_name": f"mean {name} over the "
                                 "averaging window (energy integrated with the state)"})
    trusted, reason = memory_trust(mem)
    # the audit is an energy theorem of single-Lagrangian models only (ship_full_gimbal;
    # the thesis's ship_gimbal_2dof couples two planes without one)
    closure = (audit(sim).relative_closure if model.metadata.single_lagrangian
               else float("nan"))
    if trusted and closure > AUDIT_TRUST:  # NaN (no audit) compares False
        trusted, reason = False, (
            f"the energy audit of the run closes only to {closure:.2g} of its energy (> "
            f"{AUDIT_TRUST:g}): the step is too coarse; lower dt_s or raise substeps")
    attrs |= {"hydro_source": str(hydrodynamics.source), "duration_s": T,
              "transient_s": skip, "dt_s": dt, "substeps": n_sub, "coulomb": int(bool(coulomb)),
              "scheme": scheme,
              "refined_fraction": float(sim.settings.get("refined_fraction", 0.0)),
              "memory_order": int(mem.order),
              "memory_max_fit_error": memory_fit_error(mem), "audit_closure": closure,
              "trusted": int(trusted), "trust_reason": reason, "source": "gimbalsym.harvest"}
    return xr.Dataset(data, coords={"time": ("time", t, {"units": "s"})}, attrs=attrs)
