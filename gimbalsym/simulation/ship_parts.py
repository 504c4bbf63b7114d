"""The stored layout of one Chapter 6 part: a few stacked variables, not one per measure.

A block of :func:`~.ship_runs.run_block` has ~45 measures on ``(frequency, heading)`` and,
with histories, one float32 variable per state on ``(frequency, heading, time)``.  Written
as they are, a part is ~60 netCDF variables, and the HDF5 library's per-variable cost
(creating, attributing and looking up each one) is most of a sweep's time.  A part is
therefore stored stacked (:func:`stack`):

* ``measures`` on ``(frequency, heading, measure)`` [float64], the names on the
  coordinate ``measure`` and their units in ``measure_units``;
* ``histories`` on ``(frequency, heading, state, time)`` [float32], names on ``state``,
  units in ``state_units`` (only with histories);

the result file ``ch6_<model>_<config>.nc`` is the same layout over every frequency
(:func:`concat`; in xarray ``ds.measures.to_dataset("measure")`` gives a variable per
measure), and :func:`unstack` / :func:`merge` turn it into the in-memory result, one
variable per measure and per state, exactly (the block's values, dtypes, units and
variable order).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import xarray as xr

__all__ = ["concat", "merge", "stack", "unstack"]


def stack(block: Any) -> Any:
    """The stored (stacked) form of a block dataset of :func:`~.ship_runs.run_block`."""
    # the variables themselves: ``block[k]`` builds a DataArray per access (~0.1 ms each,
    # ~150 per part)
    var = {k: block.variables[k] for k in block.data_vars}
    meas = [k for k, v in var.items() if v.dims == ("frequency", "heading")]
    states = [k for k, v in var.items() if v.dims == ("frequency", "heading", "time")]
    data: dict[str, Any] = {
        "measures": (("frequency", "heading", "measure"),
                     np.stack([var[k].values for k in meas], axis=-1)),
        "measure_units": (("measure",), np.array([var[k].attrs.get("units", "")
                                                  for k in meas], dtype=str))}
    coords: dict[str, Any] = {"frequency": block["frequency"], "heading": block["heading"],
                              "measure": ("measure", np.array(meas, dtype=str))}
    if states:
        data["histories"] = (("frequency", "heading", "state", "time"),
                             np.stack([var[k].values for k in states], axis=2))
        data["state_units"] = (("state",), np.array([var[k].attrs["units"] for k in states],
                                                    dtype=str))
        coords |= {"state": ("state", np.array(states, dtype=str)), "time": block["time"]}
    return xr.Dataset(data, coords=coords)


def concat(parts: Sequence[Any]) -> Any:
    """Stacked ``parts`` joined along ``frequency`` (still stacked: the result file's
    layout).  A measure missing in a part (a frequency whose runs all diverged) is NaN
    there."""
    names = list(dict.fromkeys(str(m) for p in parts for m in p["measure"].values))
    units = {str(m): str(u) for p in parts
             for m, u in zip(p["measure"].values, p["measure_units"].values, strict=True)}
    blocks = []
    for p in parts:
        have = {str(m): i for i, m in enumerate(p["measure"].values)}
        v = p["measures"].values
        blocks.append(np.stack([v[..., have[n]] if n in have
                                else np.full(v.shape[:2], np.nan) for n in names], axis=-1))
    first = parts[0]
    data: dict[str, Any] = {
        "measures": (("frequency", "heading", "measure"), np.concatenate(blocks, axis=0)),
        "measure_units": (("measure",), np.array([units[n] for n in names], dtype=str))}
    coords: dict[str, Any] = {
        "frequency": ("frequency", np.concatenate([p["frequency"].values for p in parts]),
                      {"units": "Hz"}),
        "heading": ("heading", first["heading"].values, {"units": "deg"}),
        "measure": ("measure", np.array(names, dtype=str))}
    if "histories" in first:
        data["histories"] = (("frequency", "heading", "state", "time"),
                             np.concatenate([p["histories"].values for p in parts], axis=0))
        data["state_units"] = (("state",), first["state_units"].values)
        coords |= {"state": ("state", first["state"].values),
                   "time": ("time", first["time"].values, {"units": "s"})}
    return xr.Dataset(data, coords=coords)


def unstack(stacked: Any) -> Any:
    """The one-variable-per-measure dataset of a stacked one (attributes kept)."""
    values = stacked["measures"].values
    data: dict[str, Any] = {
        str(n): (("frequency", "heading"), values[..., i], {"units": str(u)})
        for i, (n, u) in enumerate(zip(stacked["measure"].values,
                                       stacked["measure_units"].values, strict=True))}
    coords: dict[str, Any] = {
        "frequency": ("frequency", stacked["frequency"].values, {"units": "Hz"}),
        "heading": ("heading", stacked["heading"].values, {"units": "deg"})}
    if "histories" in stacked:
        hist = stacked["histories"].values
        for i, (n, u) in enumerate(zip(stacked["state"].values,
                                       stacked["state_units"].values, strict=True)):
            data[str(n)] = (("frequency", "heading", "time"), hist[:, :, i], {"units": str(u)})
        coords["time"] = ("time", stacked["time"].values, {"units": "s"})
    return xr.Dataset(data, coords=coords, attrs=dict(stacked.attrs))


def merge(parts: Sequence[Any]) -> Any:
    """One dataset of stacked ``parts`` (along ``frequency``), a variable per measure."""
    return unstack(concat(parts))
