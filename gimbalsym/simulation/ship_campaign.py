"""The Chapter 6 experiment (thesis Section 6.2.4) on the coupled and one-way models.

:func:`run_ship_campaign` runs one (model, configuration) over frequencies x headings,
:data:`PART_FREQUENCIES` consecutive frequencies one part of
:func:`~runner.executor.run_parts`, one batched compiled RK4 call each (one compiled
kernel for every frequency of the configuration; each frequency's numbers its block's
alone, bit for bit) (here, or on a Dask cluster with ``executor``; the parts,
their keys and the result are the same on every scheduler), through the one campaign
engine of the experiment commands, as the Chapter 5 campaign (:mod:`.campaign`;
:func:`campaign_of` describes the pair's campaign,
:mod:`gimbalsym.runner.campaign_engine` runs it): finished parts are written atomically to
``<out>/.<stem>.parts/<key>/`` (key = everything that determines the numbers: settings,
model, configuration, parameters, hydrodynamic data, model content hash, versions;
checksummed), the result ``<out>/ch6_<model>_<config>.nc`` atomically at the end, under
an output lock.  Parts and result are stored stacked (:mod:`.ship_parts`: ``measures`` on
``(frequency, heading, measure)``, ``histories`` on ``(frequency, heading, state, time)``;
:func:`load_result` reads a result back as one variable per measure).  A result already
in ``<out>`` with the same key and an intact content checksum (:func:`~runner.store.load_result`)
is loaded instead of recomputed, so an interrupted grid
resumes at the pair and part it stopped at.
:func:`run_ship_grid` runs every (model, configuration) of the grid.
Models and configurations: :mod:`.ship_configs`; settings and hydrodynamics:
:mod:`.ship_settings`; the measures: :mod:`.ship_runs`.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Callable, Mapping, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

import casadi
import numpy as np

from ..numeric.loader import load_model
from ..provenance import __version__
from ..runner import campaign_engine as engine
from ..runner.executor import ExecutorSettings, session
from ..runner.netcdf import load_netcdf
from ..runner.store import record_key
from . import ship_parts
from .ship_configs import CONFIGURATIONS, MODELS, ONE_WAY, RunSpec, run_spec
from .ship_dofs import autopilot_spec
from .ship_runs import run_block, spec_system
from .ship_settings import ShipCampaignSettings, check_inside, hydrodynamics

__all__ = ["GRID", "campaign_of", "hydro_digest", "load_result", "result_path",
           "run_ship_campaign", "run_ship_grid"]

PART_FORMAT = 3  # 2: stacked parts (.ship_parts); 3: PART_FREQUENCIES per part

PART_FREQUENCIES = 4
"""Frequencies per stored part (consecutive in the grid; one batched call, each
frequency's numbers its block's alone, so they do not depend on it).  A part write
costs ~50 ms of HDF5 overhead whatever its size: the default grid's 8 frequencies are
2 parts per configuration, not 8, and an interrupt loses at most 3 finished
frequencies."""

GRID: tuple[tuple[str, str], ...] = tuple(
    (m, c) for m in MODELS for c in CONFIGURATIONS
    if not (m in ONE_WAY and c in ("bare", "locked")))
"""Every (model, configuration) pair of the Chapter 6 grid (one-way: free and PTO)."""


def hydro_digest(hydro: Any) -> str:
    """SHA-256 of the hydrodynamic data (part of the resume key)."""
    h = hashlib.sha256(hydro.source.encode())
    for name in ("omega", "heading_deg", "added_mass", "damping", "restoring", "inertia",
                 "excitation"):
        h.update(np.ascontiguousarray(getattr(hydro, name)).tobytes())
    return h.hexdigest()


def result_path(out_dir: str | Path, model: str, config: str) -> Path:
    """``<out_dir>/ch6_<model>_<config>.nc``."""
    return Path(out_dir) / f"ch6_{model}_{config}.nc"


def _record(spec: RunSpec, s: ShipCampaignSettings, hydro: Any, model_hash: str
            ) -> dict[str, Any]:
    return s.record() | {"model": spec.model, "config": spec.config,
                         "catalogue": spec.catalogue, "parameters": spec.parameters,
                         "hydro_sha256": hydro_digest(hydro), "model_sha256": model_hash,
                         "gimbalsym": __version__, "casadi": casadi.__version__,
                         "part_format": PART_FORMAT}


def _attrs(spec: RunSpec, s: ShipCampaignSettings, hydro: Any) -> dict[str, Any]:
    reading = {"connected": "P_elec: one generator per axis shorted through R_t "
                            "(n_gen = 1, R_load = 0), torque in the dynamics",
               "thesis": "P_thesis = (k_e N qd)^2 / R_t from the speeds (eqs 5.18-5.19), "
                         "with-PTO Coulomb torques only, not extracted (the thesis's)",
               "model": "the model's own PTO outputs (P_pto, P_elec of its generators)",
               "": "no PTO"}[spec.pto_reading]
    return {"model": spec.model, "config": spec.config, "catalogue": spec.catalogue,
            "coupling": "one-way" if spec.one_way else "two-way",
            "description": spec.description, "pto_reading": spec.pto_reading or "none",
            "pto_model": reading, "hydro_source": hydro.source,
            "settings": json.dumps(s.as_dict()), "parameters": json.dumps(spec.parameters),
            # the ship under way: frequencies are wave frequencies, met at omega_e
            "speed_m_s": s.speed, "dofs": ",".join(s.dofs), "restoring": s.restoring,
            "integrator": f"RK4, output step {s.dt:g} s, internal step {s.dt / s.substeps:g} s",
            "transfer_functions": "tf_heave = Z_a/zeta_a [m/m]; tf_roll = Phi_a/(k zeta_a), "
                                  "tf_pitch = Theta_a/(k zeta_a) [-], k = omega^2/g",
            "source": "gimbalsym.simulation.ship_campaign (thesis Section 6.2.4)"}


def run_ship_campaign(model: str, config: str, *, settings: ShipCampaignSettings | None = None,
                      hydro: Any = None, out_dir: str | Path | None = None,
                      progress: bool = True, histories: bool = True,
                      on_block: Callable[[float], None] | None = None,
                      parameters: Mapping[str, float] | None = None,
                      executor: ExecutorSettings | None = None) -> Any:
    """Run one (model, configuration) of the Chapter 6 grid.

    Parameters
    ----------
    model, config
        See :mod:`.ship_configs` (``InputError`` naming the valid ones).
    settings
        :class:`ShipCampaignSettings` (default: Section 6.2.4).
    hydro
        :class:`~gimbalsym.hydro.coefficients.ShipHydrodynamics` (default:
        :func:`~.ship_settings.hydrodynamics` of the settings).  Frequencies or headings
        outside it are refused.
    out_dir
        Write :func:`result_path` and resume from its finished frequencies; ``None``:
        in memory only.
    progress
        tqdm bar, one tick per part.
    histories
        Keep the state time histories (float32) on ``(frequency, heading, time)``.
    on_block
        Called with each finished frequency [Hz].
    parameters
        Model parameter overrides on top of the configuration's and the hydrodynamics'
        (``--set``; checked against the model's parameter specs).
    executor
        Run the frequencies on a Dask cluster (:mod:`gimbalsym.runner.executor`; default: here).

    Returns
    -------
    xarray.Dataset
        Measures on ``(frequency, heading)`` (:mod:`.ship_runs`), attributes naming the
        model, configuration, PTO reading and hydrodynamic source.
    """
    s = settings or ShipCampaignSettings()
    spec = autopilot_spec(run_spec(model, config), s.restoring)
    if parameters:
        spec = replace(spec, parameters={**spec.parameters, **dict(parameters)})
        spec_system(spec).parameter_vector(spec.parameters)  # the runs' System
    hydro = hydro if hydro is not None else hydrodynamics(s)
    check_inside(hydro, s)
    final = None if out_dir is None else result_path(out_dir, spec.model, config)
    return engine.run_campaign(campaign_of(spec, s, hydro, histories), final=final,
                               progress=progress, on_value=on_block, executor=executor)


def campaign_of(spec: RunSpec, s: ShipCampaignSettings, hydro: Any,
                histories: bool = True) -> engine.Campaign:
    """The :class:`~gimbalsym.runner.campaign_engine.Campaign` of one (model,
    configuration): :data:`PART_FREQUENCIES` frequencies a part (one batched call), every
    heading in each; stored stacked (:mod:`.ship_parts`), returned a variable per
    measure; a finished result of the same key is reused."""

    def record() -> dict[str, Any]:
        # the model's own hash: a System (CasADi functions, ~30 ms) only to read it
        # was 0.16 s of a warm five-configuration sweep
        model_hash = load_model(spec.catalogue).content_hash
        return _record(spec, s, hydro, model_hash) | {"histories": bool(histories)}

    def assemble(blocks: list[Any]) -> Any:
        stacked = ship_parts.concat(blocks)  # the file: a few stacked variables (cheap)
        stacked.attrs.update(_attrs(spec, s, hydro))
        return stacked

    return engine.Campaign(
        label=f"{spec.model} {spec.config}", axis="frequency",
        values=tuple(s.frequencies_hz), whole=(("heading", tuple(s.headings_deg)),),
        work=lambda g: (_ship_part, (spec, hydro, s, g, histories)),
        assemble=assemble, view=ship_parts.unstack, record=record,
        part_size=PART_FREQUENCIES, reuse_result=True)


RUN_KEY_ATTR = engine.RUN_KEY_ATTR


def load_result(path: str | Path) -> Any:
    """A result file ``ch6_<model>_<config>.nc`` (stacked, :mod:`.ship_parts`) as the
    dataset :func:`run_ship_campaign` returns: one variable per measure and per state."""
    return ship_parts.unstack(load_netcdf(path))


def _ship_part(spec: RunSpec, hydro: Any, s: ShipCampaignSettings,
               frequencies: tuple[float, ...], histories: bool) -> Any:
    """One part: one batched call of its frequencies, stacked (a picklable task of
    :func:`~gimbalsym.runner.executor.run_parts`).

    Each frequency's numbers are its block's alone (``run_block(separate=True)``), so
    they do not depend on the part size or on ``s.n_threads`` (the kernel's SIMD groups
    are shared by the threads); nothing is written here (the caller stores the part).
    """
    return ship_parts.stack(run_block(spec, hydro, s, frequencies, histories=histories,
                                      separate=True))


def run_ship_grid(pairs: Sequence[tuple[str, str]] = GRID, *,
                  settings: ShipCampaignSettings | None = None, hydro: Any = None,
                  out_dir: str | Path | None = None, progress: bool = True,
                  histories: bool = True, executor: ExecutorSettings | None = None
                  ) -> dict[tuple[str, str], Any]:
    """:func:`run_ship_campaign` of every ``(model, config)`` pair (one hydrodynamic data set).

    With ``executor`` every pair's frequencies run on one Dask cluster (a local one of
    ``workers`` processes is started once for the whole grid).
    """

    s = settings or ShipCampaignSettings()
    for m, c in pairs:
        run_spec(m, c)  # refuse bad pairs before any work
    hydro = hydro if hydro is not None else hydrodynamics(s)
    check_inside(hydro, s)
    with session(executor) as ex:
        return {(m, c): run_ship_campaign(m, c, settings=s, hydro=hydro, out_dir=out_dir,
                                          progress=progress, histories=histories, executor=ex)
                for m, c in pairs}


def grid_key(settings: ShipCampaignSettings, hydro: Any) -> str:
    """Short hash of a grid's settings and hydrodynamics (for file names of summaries)."""
    return record_key(settings.record() | {"hydro": hydro_digest(hydro)})[:12]
