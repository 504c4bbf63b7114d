"""The power-transfer sweep as resumable parts, here or on a Dask cluster.

The transfer function is computed in chunks of frequencies (one task each, all
headings); finished chunks are kept in a :class:`~gimbalsym.runner.store.PartStore`
beside the result, keyed by everything that determines them (model content hash, the
hydrodynamic data's checksum, frequencies, headings, parameters, versions), so a run on
one machine resumes on a cluster and vice versa.
"""

from __future__ import annotations

import hashlib
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import casadi
import numpy as np
import xarray as xr

from ..errors import InputError
from ..numeric.loader import load_model
from ..provenance import __version__
from ..runner.executor import ExecutorSettings, PartRun, Task, run_parts
from ..runner.store import PartStore
from ..validation import check_array, check_integer
from .transfer import (
    PowerTransfer,
    check_underway_cover,
    from_dataset,
    harvester_defaults,
    transfer_block,
)

__all__ = ["PART_FORMAT", "hydro_checksum", "sweep_transfer"]

PART_FORMAT = 1
"""Layout version of the transfer parts (part of the resume key)."""


def hydro_checksum(hydrodynamics: Any) -> str:
    """SHA-256 of the hydrodynamic arrays (identifies the data in the resume key)."""
    h = hashlib.sha256()
    for name in ("omega", "heading_deg", "added_mass", "damping", "restoring", "inertia",
                 "excitation"):
        h.update(np.ascontiguousarray(getattr(hydrodynamics, name)).tobytes())
    if hydrodynamics.speed != 0.0:  # at rest the key is unchanged (old parts resume)
        h.update(repr(float(hydrodynamics.speed)).encode())
    return h.hexdigest()


def _record(model_name: str, hydro: Any, w: np.ndarray, h: np.ndarray,
            parameters: Mapping[str, float], output: str, chunk: int) -> dict[str, Any]:
    return {"kind": "power_transfer", "model": model_name,
            "model_sha256": load_model(model_name).content_hash,
            "hydro_sha256": hydro_checksum(hydro), "omega": [repr(float(x)) for x in w],
            "heading_deg": [repr(float(x)) for x in h], "parameters": dict(parameters),
            "output": output, "chunk": chunk, "gimbalsym": __version__,
            "casadi": casadi.__version__, "part_format": PART_FORMAT}


def sweep_transfer(model_name: str, hydrodynamics: Any, *, omega: Sequence[float] | None = None,
                   heading_deg: Sequence[float] = (180.0,),
                   parameters: Mapping[str, float] | None = None, output: str = "P_pto",
                   chunk: int = 8, result: str | Path | None = None,
                   executor: ExecutorSettings | None = None, progress: bool = True,
                   on_part: Callable[[str], None] | None = None
                   ) -> tuple[PowerTransfer, PartRun]:
    """:class:`PowerTransfer` computed as resumable chunks of ``chunk`` frequencies.

    Parameters
    ----------
    model_name, hydrodynamics, omega, heading_deg, parameters, output
        As :func:`~gimbalsym.harvest.transfer.power_transfer`.
    chunk
        Frequencies per task (>= 1).
    result
        The result file the parts belong to (parts in ``.<stem>.parts/`` beside it;
        the caller holds its :func:`~gimbalsym.runner.store.output_lock`).  ``None``:
        nothing is written.
    executor
        Where the chunks run (default: this process).
    progress
        Progress bar.
    on_part
        Called with each finished chunk's name.
    """

    w = hydrodynamics.omega if omega is None else omega
    w = check_array("omega", w, "rad/s", lower=0.0, lower_inclusive=False)
    if w.size < 2 or np.any(np.diff(w) <= 0):
        raise InputError("omega must be an increasing grid of at least 2 frequencies [rad/s]")
    h = check_array("wave_heading_deg", heading_deg, "deg", lower=0.0, upper=360.0,
                    unique=True)
    n = check_integer("chunk", chunk, lower=1, upper=100000)
    pv = {k: float(v) for k, v in (harvester_defaults(model_name)
                                   | dict(parameters or {})).items()}
    if hydrodynamics.speed == 0.0:
        for k in hydrodynamics.at(float(w[0]), float(h[0])).parameters:
            pv.pop(k, None)  # the ship's coefficients come from the data
        hydrodynamics.at(float(w[-1]), float(h[-1]))  # range check before any work
    else:  # the waves whose encounter frequency the data miss are reported, not refused
        for k in check_underway_cover(hydrodynamics, w, h):
            pv.pop(k, None)
    tasks = [Task(f"w_{i:05d}", transfer_block,
                  (model_name, hydrodynamics, w[i:i + n], h, pv, output))
             for i in range(0, w.size, n)]
    store = PartStore.prepared(result, _record(model_name, hydrodynamics, w, h, pv, output, n))
    run = run_parts(tasks, store=store, settings=executor, progress=progress,
                    desc=f"transfer {model_name}", on_part=on_part)
    ds = xr.concat(list(run.blocks.values()), dim="omega")
    return from_dataset(ds, model_name, output), run
