"""The nonlinear (Cummins, time-domain) power matrix beside the linear one.

The (H_s, period) cells are resumable parts (:func:`~.timedomain.cells_block`: all
seeds of :func:`cells_per_part` cells, so that their runs fill whole SIMD groups), run
through :func:`~gimbalsym.runner.executor.run_parts` here or on a Dask cluster; the
parts are keyed by everything that determines them (model content hash, the
hydrodynamic data's checksum, the memory's fit inputs - never a hash of fitted floats -,
the cells, the settings, parameters, versions).  The result holds, on ``hs`` [m] x ``period`` [s]:

* ``power_per_seed`` [W] (``seed`` too) and its mean ``power_time_domain`` [W] with the
  Student-t half-width ``power_ci_half_width`` [W] of the ``level`` interval over seeds;
* ``power_linear`` [W]: the linear spectral matrix of the data
  (:func:`~gimbalsym.harvest.matrix.power_matrix`, frequency-dependent ``a, b``);
* ``power_linear_realised`` [W]: the realised Cummins model's transfer function
  (:func:`~.timedomain.cummins_transfer`) summed over exactly the cell's sea components
  (``sum a_k^2 P_1(omega_k)``, :func:`realised_cell_power`): the linear limit of the
  time-domain cells on the same ship and the same discrete sea (a trapezoid on the
  data's coarser grid over-states it, by 4 % at T_z = 0.6 s on 97 points);
* ``difference`` = time domain - linear [W], ``ratio`` = time domain / linear [-] (the
  nonlinearity *and* the memory's fit error) and ``ratio_realised`` = time domain /
  realised linear [-] (the nonlinearity alone, like for like).

The attributes ``trusted`` (1/0) and ``trust_reason`` say whether the realised memory
fits the data within :data:`~gimbalsym.hydro.memory.FIT_TRUST` (:func:`memory_trust`).
"""

from __future__ import annotations

import hashlib
import math
import warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict
from pathlib import Path
from typing import Any

import casadi
import numpy as np
import xarray as xr

from ..errors import InputError, SpectrumRangeWarning
from ..excitation.irregular_waves import excitation_table
from ..hydro.memory import FIT_TRUST as MEMORY_FIT_TRUST
from ..numeric.loader import load_model
from ..numeric.simd import LANES
from ..provenance import __version__
from ..runner.executor import ExecutorSettings, PartRun, Task, run_parts
from ..runner.store import PartStore
from ..simulation.cummins import cummins_model
from ..simulation.irregular_power import confidence_interval
from ..validation import check_array, check_choice, check_number
from .matrix import (
    _OUTSIDE_WARN,
    PERIOD_KINDS,
    SPECTRUM_KINDS,
    cell_coords,
    power_matrix,
    sea_state_density,
    steep_grid,
    steep_note,
)
from .sweep import hydro_checksum
from .timedomain import (
    TimeDomainSettings,
    cells_block,
    cummins_parameters,
    cummins_transfer,
    harvest_memory,
    memory_inputs,
    sea_of_cell,
)
from .transfer import harvester_defaults, model_attrs, power_transfer, ship_coupled

__all__ = ["MIN_PARTS", "PART_FORMAT", "cells_per_part", "compare_irregular",
           "memory_checksum", "memory_fit_error", "memory_trust", "realised_cell_power",
           "time_domain_attrs", "time_domain_cells",
           "time_domain_matrix", "time_domain_variables"]

PART_FORMAT = 4
"""Layout version of the time-domain cell parts (part of the resume key)."""

MIN_PARTS = 8
"""Cells are grouped into parts only while at least this many parts remain (a small
matrix keeps one cell per part: resumable cell by cell, spread over a cluster)."""


def cells_per_part(n_cells: int, n_seeds: int) -> int:
    """Cells per part: the fewest whose runs fill whole SIMD groups of
    :data:`~gimbalsym.numeric.simd.LANES` (5 seeds: 4 cells = 20 runs = 5 full groups,
    instead of 4 + 1 runs in 2 groups per cell), or 1 when that would leave fewer than
    :data:`MIN_PARTS` parts."""

    g = LANES // math.gcd(int(n_seeds), LANES)
    return g if n_cells >= MIN_PARTS * g else 1


def memory_checksum(memory: Any) -> str:
    """SHA-256 of a radiation memory's realisation (``A_r, B_r, C_r``, ``A∞``, ``B_v``)."""
    h = hashlib.sha256()
    for m in (*memory.matrices(), memory.added_mass_inf, memory.viscous_damping):
        h.update(np.ascontiguousarray(m, dtype=float).tobytes())
    return h.hexdigest()


def _record(model_name: str, memory: Any, cells: Sequence[tuple[float, float, float]],
            settings: TimeDomainSettings, pv: Mapping[str, float], period_kind: str,
            spectrum: str) -> dict[str, Any]:
    return {"kind": "time_domain_cells", "model": model_name,
            "model_sha256": load_model(model_name).content_hash,
            "hydro_sha256": hydro_checksum(memory.hydrodynamics),
            # the memory's inputs, not a hash of its fitted floats (issue 18): the key
            # depends only on what the user gave
            # (under way with the speed: parts of other speeds never mix; at rest the key
            # is unchanged, so old parts resume)
            "memory_inputs": memory_inputs(memory),
            "cells": [[repr(float(x)) for x in c] for c in cells],
            "period_kind": period_kind, "spectrum": spectrum,
            "settings": {k: (list(v) if isinstance(v, tuple) else v)
                         for k, v in asdict(settings).items()},
            "parameters": dict(pv), "gimbalsym": __version__,
            "casadi": casadi.__version__, "part_format": PART_FORMAT}


def time_domain_cells(model_name: str, hydrodynamics: Any, *,
                      cells: Sequence[tuple[float, float, float]],
                      settings: TimeDomainSettings, period_kind: str = "tz",
                      spectrum: str = "bretschneider",
                      parameters: Mapping[str, float] | None = None, memory: Any = None,
                      result: str | Path | None = None,
                      executor: ExecutorSettings | None = None, progress: bool = True,
                      on_part: Callable[[str], None] | None = None
                      ) -> tuple[np.ndarray, np.ndarray, Any, dict[str, float], PartRun]:
    """Per-seed mean PTO power [W] of ``(H_s [m], period [s], heading [deg])`` cells.

    The one path of every time-domain harvest (:func:`time_domain_matrix`, the sea-area
    harvest of :mod:`.nonlinear_area`): all seeds of :func:`cells_per_part` cells are
    one resumable part of :func:`~gimbalsym.runner.executor.run_parts`; arguments as
    :func:`time_domain_matrix`.  Warns (:class:`SpectrumRangeWarning`) when more than 1 %
    of a cell's wave variance lies outside the data.

    Returns
    -------
    (per_seed, variance_outside, memory, parameters, PartRun)
        ``per_seed`` [W] of shape ``(cells, seeds)``, the fraction of each cell's variance
        outside the data [-], the radiation memory used, the full parameter mapping and
        which cells were computed now.
    """

    model = ship_coupled(model_name)
    kind = check_choice("period_kind", period_kind, PERIOD_KINDS)
    spec = check_choice("spectrum", spectrum, SPECTRUM_KINDS)
    if not isinstance(settings, TimeDomainSettings):
        raise InputError(f"settings must be TimeDomainSettings, got {type(settings).__name__}")
    if not cells:
        raise InputError("cells: give at least one (hs_m, period_s, heading_deg) cell")
    cells = [(check_number("hs_m", a, "m", lower=0.0, lower_inclusive=False),
              check_number(f"{kind}_s", b, "s", lower=0.0, lower_inclusive=False),
              check_number("wave_heading_deg", c, "deg", lower=0.0, upper=360.0))
             for a, b, c in cells]
    for h in sorted({c[2] for c in cells}):
        # heading inside the data (the excitation's grid: also under way)
        excitation_table(hydrodynamics, [float(hydrodynamics.omega[0])], h)
    for t in sorted({c[1] for c in cells}):  # every sea resolves its spectrum (any H_s)
        _, sp = sea_state_density(np.ones(1), 1.0, t, period_kind=kind, spectrum=spec)
        try:
            sea_of_cell(sp, settings.duration_s)
        except InputError as exc:
            raise InputError(f"duration_s = {settings.duration_s:g} s is too short for the "
                             f"sea state {kind} = {t:g} s: {exc}") from None
    mem = harvest_memory(hydrodynamics) if memory is None else memory
    if mem.hydrodynamics is not hydrodynamics and \
            hydro_checksum(mem.hydrodynamics) != hydro_checksum(hydrodynamics):
        raise InputError("memory was realised from other hydrodynamic data than "
                         "hydrodynamics; give the memory of the same data")
    pv = harvester_defaults(model) | {k: float(v) for k, v in (parameters or {}).items()}
    cummins_parameters(cummins_model(load_model(model), mem), pv, settings.coulomb,
                       defaults={})  # check
    g = cells_per_part(len(cells), len(settings.seeds))
    tasks = [Task(f"cells{k:05d}-{min(k + g, len(cells)) - 1:05d}", cells_block,
                  (model, mem, tuple(cells[k:k + g]), settings, pv, kind, spec))
             for k in range(0, len(cells), g)]
    store = PartStore.prepared(result, _record(model, mem, cells, settings, pv, kind, spec))
    run = run_parts(tasks, store=store, settings=executor, progress=progress,
                    desc=f"time-domain cells {model}", on_part=on_part)
    per = np.concatenate([run.blocks[t.name]["power_per_seed"].values for t in tasks])
    outside = np.concatenate([run.blocks[t.name]["variance_outside"].values for t in tasks])
    if outside.max() > _OUTSIDE_WARN:
        warnings.warn(f"up to {100 * outside.max():.1f} % of the wave variance lies outside "
                      f"the hydrodynamic data range {hydrodynamics.omega[0]:g}-"
                      f"{hydrodynamics.omega[-1]:g} rad/s and drives no forces",
                      SpectrumRangeWarning, stacklevel=3)
    return per, outside, mem, pv, run


def realised_cell_power(model_name: str, memory: Any, *,
                        cells: Sequence[tuple[float, float, float]],
                        settings: TimeDomainSettings, parameters: Mapping[str, float],
                        period_kind: str, spectrum: str) -> np.ndarray:
    """Linear mean power [W] of the realised Cummins model in each cell's discrete sea.

    ``sum_k a_k^2 P_1(omega_k)`` over the components of :func:`~.timedomain.sea_of_cell`
    inside the data's range (those outside drive no forces in the time domain either):
    the exact linear limit of the time-domain cell (``one_period`` averaging), with
    ``P_1`` from :func:`~.timedomain.cummins_transfer` evaluated once per heading on the
    union of the cells' components.  ``cells`` are ``(H_s [m], period [s], heading
    [deg])``.
    """
    hydro = memory.hydrodynamics
    lo, hi = float(hydro.omega[0]), float(hydro.omega[-1])
    seas = []
    for hs, period, _ in cells:
        _, sp = sea_state_density(np.ones(1), hs, period, period_kind=period_kind,
                                  spectrum=spectrum)
        sea = sea_of_cell(sp, settings.duration_s)
        w = np.asarray(sea.omega, dtype=float)
        keep = (w >= lo * (1 - 1e-12)) & (w <= hi * (1 + 1e-12))
        seas.append((w[keep], np.asarray(sea.amplitude, dtype=float)[keep]))
    grid = np.unique(np.concatenate([w for w, _ in seas] + [np.empty(0)]))
    headings = sorted({float(c[2]) for c in cells})
    out = np.zeros(len(cells))
    if not grid.size:
        return out
    p1 = cummins_transfer(model_name, memory, omega=grid, heading_deg=headings,
                          parameters=parameters).power
    for k, ((w, a), cell) in enumerate(zip(seas, cells, strict=True)):
        out[k] = float(np.sum(a**2 * p1[np.searchsorted(grid, w),
                                        headings.index(float(cell[2]))]))
    return out


def memory_fit_error(memory: Any) -> float:
    """The realisation's largest relative error [-]: any pair's damping or kernel fit
    error, or the realised model's response against the data's frequency-domain one
    (:meth:`~gimbalsym.hydro.memory.RadiationMemory.response_error`, which carries the
    added mass's difference - the data's Kramers-Kronig inconsistency - as the equations
    of motion see it)."""
    pairs = [max(p.damping_error, p.realisation.fit_error) for p in memory.pairs]
    return max([*pairs, memory.response_error()] if pairs else [0.0])


def memory_trust(memory: Any) -> tuple[bool, str]:
    """Whether time-domain results on ``memory`` can be trusted, and why (one line).

    Trusted when the realisation's largest relative error (:func:`memory_fit_error`) is
    at most :data:`~gimbalsym.hydro.memory.FIT_TRUST`.
    """

    err = memory_fit_error(memory)
    if err <= MEMORY_FIT_TRUST:
        return True, (f"the radiation memory fits the hydrodynamic data within "
                      f"{100 * err:.1f} % (<= {100 * MEMORY_FIT_TRUST:g} %)")
    return False, (f"the radiation memory fits the hydrodynamic data only within "
                   f"{100 * err:.0f} % (> {100 * MEMORY_FIT_TRUST:g} %; data not "
                   "Kramers-Kronig consistent?): the time-domain results are not "
                   "trustworthy against the data's linear model; use KK-consistent data "
                   "(Capytaine BEM with its solved A_inf)")


def time_domain_variables(dims: tuple[str, ...], per_seed: np.ndarray, linear: np.ndarray,
                          realised: np.ndarray, outside: np.ndarray, level: float
                          ) -> dict[str, Any]:
    """The data variables of a time-domain harvest on ``dims`` (module docstring).

    ``per_seed`` [W] has ``dims`` + ``("seed",)``; ``linear``, ``realised`` [W] and
    ``outside`` [-] have ``dims``.  Mean and Student-t half-width at ``level`` over seeds.
    """

    flat = per_seed.reshape(-1, per_seed.shape[-1])
    ci = np.array([confidence_interval(row, level=level) if np.isfinite(row).all()
                   else (np.nan, np.nan) for row in flat])  # NaN: a blank (steep) cell
    mean, half = (ci[:, k].reshape(per_seed.shape[:-1]) for k in (0, 1))
    return {
        "power_time_domain": (dims, mean, {"units": "W", "long_name": "mean harvested PTO "
                                           "power over seeds (nonlinear, Cummins)"}),
        "power_ci_half_width": (dims, half, {"units": "W", "long_name": f"half-width of "
                                             f"the {level:g} Student-t interval over seeds"}),
        "power_per_seed": ((*dims, "seed"), per_seed,
                           {"units": "W", "long_name": "time-mean PTO power of each seed's "
                            "run over one repeat period"}),
        "power_linear": (dims, linear, {"units": "W", "long_name": "linear spectral "
                                        "estimate of the data (frequency-dependent a, b)"}),
        "power_linear_realised": (dims, realised,
                                  {"units": "W", "long_name": "linear spectral estimate of "
                                   "the realised Cummins model (the time domain's linear "
                                   "limit)"}),
        "difference": (dims, mean - linear, {"units": "W", "long_name": "time domain - "
                                             "linear"}),
        "ratio": (dims, mean / np.where(linear > 0, linear, np.nan),
                  {"units": "-", "long_name": "time domain / linear of the data "
                   "(nonlinearity and the memory's fit error)"}),
        "ratio_realised": (dims, mean / np.where(realised > 0, realised, np.nan),
                           {"units": "-", "long_name": "time domain / realised linear "
                            "(the nonlinearity alone)"}),
        "variance_outside": (dims, outside, {"units": "-", "long_name": "fraction of wave "
                                             "variance outside the hydrodynamic data"})}


def time_domain_attrs(settings: TimeDomainSettings, memory: Any) -> dict[str, Any]:
    """The settings and realised-memory attributes of a time-domain harvest dataset
    (with ``trusted`` 1/0 and ``trust_reason`` of :func:`memory_trust`)."""
    trusted, reason = memory_trust(memory)
    return {"method": "nonlinear time domain, Cummins radiation memory",
            "duration_s": settings.duration_s, "transient_s": settings.transient_s,
            "dt_s": settings.dt_s, "substeps": settings.substeps,
            "coulomb": int(settings.coulomb), "level": settings.level,
            "memory_order": int(memory.order),
            "memory_max_fit_error": memory_fit_error(memory),
            "trusted": int(trusted), "trust_reason": reason,
            "hydro_source": str(memory.hydrodynamics.source),
            "speed_m_s": float(memory.hydrodynamics.speed), "source": "gimbalsym.harvest"}


def time_domain_matrix(model_name: str, hydrodynamics: Any, *, hs_m: Sequence[float],
                       period_s: Sequence[float], heading_deg: float,
                       settings: TimeDomainSettings, period_kind: str = "tz",
                       spectrum: str = "bretschneider",
                       parameters: Mapping[str, float] | None = None, memory: Any = None,
                       result: str | Path | None = None,
                       executor: ExecutorSettings | None = None, progress: bool = True,
                       on_part: Callable[[str], None] | None = None,
                       omega: Sequence[float] | None = None) -> tuple[Any, PartRun]:
    """Nonlinear Cummins power matrix with its confidence interval, beside the linear one.

    Parameters
    ----------
    model_name
        ``"ship_gimbal_2dof"``, ``"ship_full_gimbal"`` or a user model composed on the
        catalogue ship (:func:`~.transfer.ship_coupled`).
    hydrodynamics
        :class:`~gimbalsym.hydro.coefficients.ShipHydrodynamics` of the ship.
    hs_m, period_s, period_kind, spectrum
        Significant wave heights [m], periods [s] (``"tz"`` or ``"te"``), spectrum shape.
    heading_deg
        Heading [deg] (180 = head seas).
    settings
        Seeds, averaging window, transient, step (:class:`~.timedomain.TimeDomainSettings`).
    parameters
        Harvester overrides on top of :func:`~.transfer.harvester_defaults`.
    memory
        The ship's :class:`~gimbalsym.hydro.memory.RadiationMemory` (default
        :func:`~.timedomain.harvest_memory` of ``hydrodynamics``).
    result
        The result file the parts belong to (the caller holds its output lock); ``None``:
        nothing is written.
    executor, progress, on_part
        Where the cells run, progress bar, called with each finished cell's name.
    omega
        Grid [rad/s] of the data's linear transfer function behind ``power_linear``
        (default the data's frequencies; a BEM set is coarser than the transfer grid).

    Returns
    -------
    (xarray.Dataset, PartRun)
        The matrix (module docstring) and which cells were computed now.
    """

    kind = check_choice("period_kind", period_kind, PERIOD_KINDS)
    spec = check_choice("spectrum", spectrum, SPECTRUM_KINDS)
    hs = check_array("hs_m", hs_m, "m", lower=0.0, lower_inclusive=False, unique=True)
    tp = check_array(f"{kind}_s", period_s, "s", lower=0.0, lower_inclusive=False,
                     unique=True)
    h = check_number("wave_heading_deg", heading_deg, "deg", lower=0.0, upper=360.0)
    steep = steep_grid(hs, tp, period_kind=kind, spectrum=spec)  # refuses an all-steep grid
    keep = ~steep.ravel()
    cells = [(float(a), float(b), h) for a in hs for b in tp]
    cells = [c for c, k in zip(cells, keep, strict=True) if k]  # blank the rest, unrun
    if steep.any():
        warnings.warn(steep_note(steep), SpectrumRangeWarning, stacklevel=2)
    per_k, outside_k, mem, pv, run = time_domain_cells(
        model_name, hydrodynamics, cells=cells,
        settings=settings, period_kind=kind, spectrum=spec, parameters=parameters,
        memory=memory, result=result, executor=executor, progress=progress, on_part=on_part)
    model = model_name
    per = np.full((keep.size, per_k.shape[-1]), np.nan)
    per[keep] = per_k
    per = per.reshape(hs.size, tp.size, -1)
    outside = np.full(keep.size, np.nan)
    outside[keep] = outside_k
    outside = outside.reshape(hs.size, tp.size)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SpectrumRangeWarning)  # warned above
        lin = power_matrix(power_transfer(model, hydrodynamics, omega=omega, heading_deg=[h],
                                          parameters=pv), hs_m=hs, period_s=tp,
                           period_kind=kind, spectrum=spec)
    real = np.full(keep.size, np.nan)
    real[keep] = realised_cell_power(model, mem, cells=cells, settings=settings,
                                     parameters=pv, period_kind=kind, spectrum=spec)
    real = real.reshape(hs.size, tp.size)
    ds = xr.Dataset(
        time_domain_variables(("hs", "period"), per, lin["power"].values[..., 0],
                              real, outside, settings.level)
        | {"beyond_breaking": (("hs", "period"), steep.astype(np.int8),
                               {"units": "-", "long_name": "1 where the sea state is beyond "
                                "breaking (cell not run, left blank)"})},
        coords=cell_coords(hs, tp, kind) | {
                "seed": ("seed", np.array(settings.seeds, dtype=np.int64),
                         {"long_name": "seed of the random phases"})},
        attrs=model_attrs(model) | {"output": "P_pto", "heading_deg": h, "period_kind": kind,
               "spectrum": spec} | time_domain_attrs(settings, mem))
    return ds, run


def compare_irregular(model_name: str, hydrodynamics: Any, *, hs: float, tz: float,
                      heading_deg: float, settings: TimeDomainSettings,
                      parameters: Mapping[str, float] | None = None, memory: Any = None
                      ) -> Any:
    """One sea state (H_s [m], T_z [s]) of :func:`time_domain_matrix`, in this process.

    Returns the cell's variables as a dataset without the ``hs``/``period`` dimensions
    (``power_time_domain``, ``power_ci_half_width``, ``power_per_seed`` over ``seed``,
    ``power_linear``, ``power_linear_realised``, ``difference``, ``ratio``).
    """
    ds, _ = time_domain_matrix(model_name, hydrodynamics, hs_m=[hs], period_s=[tz],
                               heading_deg=heading_deg, settings=settings,
                               parameters=parameters, memory=memory, progress=False)
    return ds.isel(hs=0, period=0)
