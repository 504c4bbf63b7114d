"""Cross-option checks of the sea-state commands (``power-matrix``, ``harvest``,
``sea-simulate``), run by :func:`._options.check_args` before any work.

Per-option ranges are :data:`._options.RULES`; here are the rules that need several
options or the model: ``--set`` against the model's parameter specs, the steepness of
every sea (:mod:`gimbalsym.waves.steepness`), the hydrodynamic grid, the time-domain
settings and their work estimate (:func:`._work.work_limits`, the integrators' own).
"""

from __future__ import annotations

import argparse
import math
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


def check_irregular_step(args: argparse.Namespace, *, speed: float, heading_deg: float
                         ) -> None:
    """Under way an irregular sea's components inside the data (up to ``--omega-max``) are
    met up to a higher encounter frequency (head seas): the output step must resolve it,
    before any work (one line naming ``--dt-s`` and what to lower)."""
    import numpy as np

    from ..constants import G
    from ..simulation.steps import MIN_STEPS_PER_PERIOD
    from ..waves.encounter import encounter_frequency

    if speed == 0.0:
        return
    w = harvest_omega(resolve_hydro_source(args.hydro_source), omega_min=args.omega_min,
                      omega_max=args.omega_max, n_omega=args.n_omega)
    a = speed * math.cos(math.radians(heading_deg)) / G  # omega_e = omega - a omega^2
    grid = [w[0], w[-1]] + ([1.0 / (2.0 * a)] if a > 0 and w[0] < 1 / (2 * a) < w[-1] else [])
    we = float(np.max(encounter_frequency(np.array(grid), speed=speed,
                                          heading_deg=float(heading_deg) % 360.0)))
    dt, _ = irregular_step(args)
    limit = 2.0 * math.pi / (MIN_STEPS_PER_PERIOD * we)
    if dt > limit * (1 + 1e-12):
        raise InputError(f"--dt-s {dt:g} s is too coarse under way: the sea's components up "
                         f"to {w[-1]:g} rad/s are met up to {we:.4g} rad/s "
                         f"(speed {speed:g} m/s, heading {heading_deg:g} deg); valid range "
                         f"(0, {limit:.4g}] s ({MIN_STEPS_PER_PERIOD} steps per period), or a "
                         f"lower --omega-max")
