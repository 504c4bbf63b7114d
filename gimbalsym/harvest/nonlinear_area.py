"""The nonlinear (Cummins, time-domain) sea-area / route harvest beside the linear one.

Appendix A gives each sea area as one sea state (its mean ``H_s`` and ``T_z``), so an
area's scatter is that one cell with probability 1, Froude-scaled to the model
(``H_s / R``, ``T_z / sqrt(R)``); a heading distribution spreads it over the headings
with their weights.  The time-domain cells the areas need (distinct sea states x
headings) run once each through :func:`~.nonlinear_matrix.time_domain_cells` (resumable
parts of :func:`~gimbalsym.runner.executor.run_parts`, here or on Dask), and

    E[P]_area = sum_headings w_h P_td(cell of the area, h)          [W],
    E[P]_route = sum_areas w_a E[P]_area                            [W].

The confidence interval is propagated through the seeds: every seed runs the same random
phases in every cell, so seed ``s`` gives one realisation ``X_s`` of each weighted sum
(``power_per_seed``) and the Student-t interval over the ``X_s`` is that of the sum
(correlations between cells included; no independence is assumed).  Beside it: the
linear spectral area harvest of the data (:func:`~.matrix.area_harvest`), that of the
realised Cummins model in the cells' discrete seas
(:func:`~.nonlinear_matrix.realised_cell_power`, the time domain's linear limit) and the
difference / ratios (``ratio`` to the data's linear, ``ratio_realised`` to the realised
linear: the nonlinearity alone).
"""

from __future__ import annotations

import json
import warnings
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from ..errors import InputError, SpectrumRangeWarning
from ..runner.executor import ExecutorSettings, PartRun
from ..validation import check_choice, check_number
from .matrix import (
    SPECTRUM_KINDS,
    HeadingDistribution,
    area_harvest,
    area_states,
    route_weights,
)
from .nonlinear_matrix import (
    realised_cell_power,
    time_domain_attrs,
    time_domain_cells,
    time_domain_variables,
)
from .timedomain import TimeDomainSettings
from .transfer import model_attrs, power_transfer

__all__ = ["time_domain_area_harvest"]


def time_domain_area_harvest(model_name: str, hydrodynamics: Any, areas: Sequence[Any], *,
                             headings: HeadingDistribution, settings: TimeDomainSettings,
                             spectrum: str = "bretschneider", length_ratio: float = 1.0,
                             area_weight: Sequence[float] | None = None,
                             parameters: Mapping[str, float] | None = None,
                             memory: Any = None, result: str | Path | None = None,
                             executor: ExecutorSettings | None = None, progress: bool = True,
                             on_part: Callable[[str], None] | None = None,
                             omega: Sequence[float] | None = None) -> tuple[Any, PartRun]:
    """Nonlinear expected mean harvest [W] per sea area and on the route, beside the linear.

    Parameters
    ----------
    model_name
        ``"ship_gimbal_2dof"`` or ``"ship_full_gimbal"``.
    hydrodynamics
        :class:`~gimbalsym.hydro.coefficients.ShipHydrodynamics` of the ship (model scale).
    areas
        Appendix A sea-area numbers 1-104 (or :class:`~gimbalsym.waves.sea_areas.SeaArea`
        objects, e.g. with a scaled ``hs``); several: a route.
    headings
        Fixed heading or heading distribution [deg] (180 = head seas).
    settings
        Seeds, averaging window, transient, step (:class:`~.timedomain.TimeDomainSettings`).
    spectrum
        Spectrum shape (``"bretschneider"`` or ``"jonswap"``).
    length_ratio
        Froude scale ``R`` = full-scale / model length (>= 1); power at model scale.
    area_weight
        Occurrence weights of the areas on the route (default equal; normalised).
    parameters
        Harvester overrides on top of :func:`~.transfer.harvester_defaults`.
    memory
        The ship's radiation memory (default :func:`~.timedomain.harvest_memory`).
    result
        The result file the parts belong to (the caller holds its output lock); ``None``:
        nothing is written.
    executor, progress, on_part
        Where the cells run, progress bar, called with each finished cell's name.
    omega
        Grid [rad/s] of the data's linear transfer function behind ``power_linear``
        (default the data's frequencies).

    Returns
    -------
    (xarray.Dataset, PartRun)
        On ``area``: ``power_time_domain``, ``power_ci_half_width``, ``power_per_seed``
        (x ``seed``), ``power_linear``, ``power_linear_realised``, ``difference``,
        ``ratio`` (as the time-domain matrix), the areas' full-scale ``hs`` [m], ``tz``
        [s], corner latitudes/longitudes, ``area_weight`` [-]; the route's
        ``route_power_time_domain``, ``route_power_ci_half_width``,
        ``route_power_per_seed``, ``route_power_linear``, ``route_power_linear_realised``,
        ``route_difference`` [W]; and which cells were computed now.
    """

    if not isinstance(headings, HeadingDistribution):
        raise InputError(f"headings must be a HeadingDistribution, got "
                         f"{type(headings).__name__}")
    if not isinstance(settings, TimeDomainSettings):
        raise InputError(f"settings must be TimeDomainSettings, got {type(settings).__name__}")
    spec = check_choice("spectrum", spectrum, SPECTRUM_KINDS)
    r = check_number("length_ratio", length_ratio, "-", lower=1.0, upper=1e4)
    objs = area_states(areas)
    wa = route_weights(len(objs), area_weight)
    states = [(a.hs / r, a.tz / np.sqrt(r)) for a in objs]
    distinct = sorted(set(states))
    cells = [(hs, tz, h) for hs, tz in distinct for h in headings.heading_deg]
    per, outside, mem, pv, run = time_domain_cells(
        model_name, hydrodynamics, cells=cells, settings=settings, spectrum=spec,
        parameters=parameters, memory=memory, result=result, executor=executor,
        progress=progress, on_part=on_part)
    # area x cell probabilities: the area's one sea state, spread over the headings
    prob = np.zeros((len(objs), len(cells)))
    for k, s in enumerate(states):
        i = distinct.index(s) * len(headings.heading_deg)
        prob[k, i:i + len(headings.heading_deg)] = headings.weights
    area_per = prob @ per  # [area, seed]: one realisation of each weighted sum per seed
    area_out = prob @ outside
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SpectrumRangeWarning)  # time_domain_cells warned
        hd = list(headings.heading_deg)
        lin = area_harvest(power_transfer(model_name, hydrodynamics, omega=omega,
                                          heading_deg=hd, parameters=pv), objs,
                           headings=headings,
                           spectrum=spec, length_ratio=r)
    p_lin = lin["power"].values
    p_real = prob @ realised_cell_power(model_name, mem, cells=cells, settings=settings,
                                        parameters=pv, period_kind="tz", spectrum=spec)
    variables = time_domain_variables(("area",), area_per, p_lin, p_real, area_out,
                                      settings.level)
    route = time_domain_variables((), wa @ area_per, np.float64(wa @ p_lin),
                                  np.float64(wa @ p_real), np.float64(wa @ area_out),
                                  settings.level)
    for name in ("power_time_domain", "power_ci_half_width", "power_per_seed",
                 "power_linear", "power_linear_realised", "difference"):
        dims, value, attrs = route[name]
        variables[f"route_{name}"] = (dims, value, attrs | {
            "long_name": f"route (occurrence-weighted over the areas): {attrs['long_name']}"})
    keep = ("hs", "tz", "lat_corner", "lon_corner")
    ds = xr.Dataset(variables, coords=lin.coords).assign(
        {k: lin[k] for k in keep}
        | {"area_weight": (("area",), wa, {"units": "-", "long_name": "occurrence weight "
                                           "on the route (normalised)"})})
    ds = ds.assign_coords(seed=("seed", np.array(settings.seeds, dtype=np.int64),
                                {"long_name": "seed of the random phases"}))
    ds["hs"].attrs["long_name"] = "mean significant wave height of the area (full scale)"
    ds["tz"].attrs["long_name"] = "mean zero-crossing period of the area (full scale)"
    ds.attrs = model_attrs(model_name) | {"output": "P_pto", "spectrum": spec,
                "length_ratio": r, "headings_deg": json.dumps(hd),
                "heading_weights": json.dumps(list(headings.weights)),
                "cells": len(cells)} | time_domain_attrs(settings, mem)
    return ds, run
