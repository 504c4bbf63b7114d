"""Cross-option checks of the sea-state commands (``power-matrix``, ``harvest``,
``sea-simulate``), run by :func:`._options.check_args` before any work.

Per-option ranges are :data:`._options.RULES`; here are the rules that need several
options or the model: ``--set`` against the model's parameter specs, the steepness of
every sea (:mod:`gimbalsym.waves.steepness`), the hydrodynamic grid, the time-domain
settings and their work estimate (:func:`._work.work_limits`, the integrators' own).
"""

from __future__ import annotations

import argparse
from typing import Any

from ..errors import InputError
from ..harvest.hydro_source import harvest_omega
from ..harvest.matrix import steep_grid
from ..harvest.transfer import ship_coupled
from ..numeric.loader import load_model
from ..simulation.ship_settings import resolve_hydro_source
from ._options import check_set, irregular_step, parse_set, work_limits

__all__ = ["check_grid", "check_irregular_work", "check_model_set", "check_omega_grid"]

MEMORY_STATES = 12
"""Radiation-memory states assumed by the work estimate of a Cummins run (the Queen Mary
fits have 6-12; the estimate is of the order of the real use, not a bound)."""


def check_model_set(args: argparse.Namespace) -> tuple[str, dict[str, float]]:
    """``--model`` (a ship-coupled model: a catalogue one or a user model composed on the
    catalogue ship, :func:`~gimbalsym.harvest.transfer.ship_coupled`) and its ``--set``
    overrides, checked against the model's parameter names and specs (one line naming
    the parameter, or what a user model lacks)."""

    try:
        model = ship_coupled(args.model)
    except InputError as exc:
        raise InputError(f"--{exc}" if str(exc).startswith("model = ") else str(exc)) from None
    overrides = parse_set(args.set)
    check_set(load_model(model), overrides)
    return model, overrides


def check_omega_grid(args: argparse.Namespace) -> None:
    """``--omega-min``/``--omega-max``/``--n-omega`` of the ``--hydro-source``'s data."""

    try:
        harvest_omega(resolve_hydro_source(args.hydro_source), omega_min=args.omega_min,
                      omega_max=args.omega_max, n_omega=args.n_omega)
    except InputError as exc:
        raise InputError(f"--{str(exc).replace('_', '-', 1)}") from None


def check_grid(hs_m: Any, periods: Any, kind: str, spectrum: str) -> None:
    """Refuse a grid whose every cell is beyond breaking, naming one (the others are left
    blank by the matrices: :func:`gimbalsym.harvest.matrix.steep_grid`)."""

    try:
        steep_grid(hs_m, periods, period_kind=kind, spectrum=spectrum)
    except InputError as exc:
        text = str(exc).replace("hs_m ", "--hs-m ", 1).replace(f"{kind}_s ", f"--{kind}-s ", 1)
        raise InputError(text) from None


def check_irregular_work(args: argparse.Namespace, model: str, *, runs: int,
                         allow: bool = False, duration: float | None = None) -> None:
    """The work and memory estimate of ``runs`` Cummins runs of ``--transient-s`` +
    ``--duration-s`` (or ``duration`` [s]) at ``--dt-s`` x ``--substeps`` (refused before
    any work)."""

    dt, substeps = irregular_step(args)
    if duration is None:
        duration = 60.0 if args.duration_s is None else args.duration_s
    n = (args.transient_s + duration) / dt
    try:
        work_limits(allow).check(n_steps=n, n_z=load_model(model).n_x + MEMORY_STATES,
                                 n_runs=runs, substeps=substeps)
    except InputError as exc:
        raise InputError(f"--duration-s {duration:g} s + --transient-s {args.transient_s:g} "
                         f"s at --dt-s {dt:g} s: {exc}") from None
