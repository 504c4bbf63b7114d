"""``gimbalsym power-matrix``: mean harvested power against H_s and T_z (or T_e).

Examples::

    gimbalsym power-matrix --model ship_gimbal_2dof --wave-heading-deg 90 --out results
    gimbalsym power-matrix --model ship_full_gimbal --hs-m 0.02 0.05 --te-s 1 1.5 --json
    gimbalsym power-matrix --model ship_gimbal_2dof --workers 2 --out results
    gimbalsym power-matrix --model ship_gimbal_2dof --scheduler tcp://head:8786 --out results
    gimbalsym power-matrix --time-domain --seeds 3 --duration-s 60 --hs-m 0.01 0.03 \
        --tz-s 0.8 1.2 --workers 2 --out results

The linear frequency-domain estimate (the coupled model linearised about rest with the
hydrodynamics of each frequency, ``E[P] = int 2 S P_1 d omega``); the transfer
function is computed in resumable chunks, here or on a Dask cluster.  ``--time-domain``
adds the nonlinear Cummins matrix (:mod:`.power_matrix_td`).  This module also
holds the Dask and ``--set`` option helpers used by ``harvest`` and ``sweep``.
"""

from __future__ import annotations

import argparse
import json
import math
import warnings
from pathlib import Path
from typing import Any

from ..errors import InputError
from ._encounter_step import check_irregular_step
from ._io import write_resumable
from ._options import (
    add_executor_options,
    add_hydro_data,
    add_spectrum,
    add_time_domain_harvest,
    executor_from_args,
    run_guarded,
    time_domain_settings,
)
from ._ship_options import (
    add_speed,
    profile_from_args,
    refuse_time_domain_profile,
    speed_from_args,
    speed_option,
)

DEFAULT_HS_M = (0.01, 0.02, 0.03, 0.04, 0.05)
DEFAULT_TZ_S = (0.6, 0.8, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0)


# -- shared helpers --------------------------------------------------------------------
def add_set_option(parser: argparse.ArgumentParser) -> None:
    """``--set NAME=VALUE`` (repeatable; parsed by :func:`._options.parse_set`)."""
    parser.add_argument("--set", dest="set", action="append", default=[], metavar="NAME=VALUE",
                        help="override a harvester parameter (repeatable), e.g. "
                             "--set c_pto_theta_p=0.5")


def add_common(parser: argparse.ArgumentParser) -> None:
    """Model, hydrodynamic grid, PTO overrides, execution and output options."""
    parser.add_argument("--model", default="ship_gimbal_2dof", metavar="MODEL",
                        help="ship_gimbal_2dof, ship_full_gimbal or a user model "
                             "path/to/file.py:FUNCTION composed on the catalogue ship "
                             "(default ship_gimbal_2dof)")
    parser.set_defaults(user_models="lenient")  # the model check names the valid ones
    add_hydro_data(parser)
    parser.add_argument("--chunk", type=int, default=8, metavar="N",
                        help="frequencies per task (default 8)")
    add_spectrum(parser)
    add_set_option(parser)
    add_executor_options(parser)
    parser.add_argument("--out", default=None, metavar="DIR",
                        help="write netCDF + plot there (nothing is written without it)")
    parser.add_argument("--no-plots", action="store_true", help="do not write the PNG plot")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--json", action="store_true", help="print a JSON summary")


def hydro_from_args(args: argparse.Namespace, headings: Any, executor: Any,
                    speed: float = 0.0) -> tuple[Any, Any]:
    """The hydrodynamic data of ``--hydro-source``/``--ship`` for ``headings`` [deg] at the
    model speed ``speed`` [m/s] and the transfer-function grid of
    ``--omega-min/--omega-max/--n-omega`` [rad/s] (:mod:`gimbalsym.harvest.hydro_source`;
    a BEM solve runs where ``executor`` says)."""
    from ..harvest.hydro_source import harvest_hydrodynamics, harvest_omega
    from ..simulation.ship_settings import resolve_hydro_source

    source = resolve_hydro_source(args.hydro_source)
    omega = harvest_omega(source, omega_min=args.omega_min, omega_max=args.omega_max,
                          n_omega=args.n_omega)
    hydro = harvest_hydrodynamics(source, ship=args.ship, omega=omega, heading_deg=headings,
                                  executor=executor, speed=speed)
    return hydro, omega


def check_speeds(args: argparse.Namespace, speeds: Any) -> None:
    """Model speeds [m/s] inside the trusted Froude range of the ``--hydro-source``'s speed
    terms (Salvesen-Tuck-Faltinsen on either source); one line naming the speed."""
    from ..ship.catalogue import get_ship
    from ..ship.stf import STF_FROUDE_MAX, check_froude

    length = get_ship(args.ship).length_wl
    for u in speeds:
        try:
            check_froude(speed=float(u), length=length, limit=STF_FROUDE_MAX,
                         source="Salvesen-Tuck-Faltinsen (analytic or Capytaine)")
        except InputError as exc:
            raise InputError(f"{speed_option(args)}: model {exc}") from None


def profile_transfers(args: argparse.Namespace, profile: Any, result: Path | None
                      ) -> tuple[dict[float, Any], Any, str]:
    """``{ship speed: PowerTransfer}`` of the profile's speeds (the model at
    ``U / sqrt(--length-ratio)``), the last run and the hydrodynamic source name."""
    ratio = float(getattr(args, "length_ratio", 1.0))
    model_u = profile.model_speeds(ratio)
    out, run, source = {}, None, ""
    executor = executor_from_args(args)
    for u in profile.speeds():
        headings, _ = profile.cells(u)
        hydro = hydro_from_args(args, headings, executor, speed=model_u[u])
        source = hydro[0].source
        # resumable parts only for one speed (one part set per result file)
        out[u], run = transfer_from_args(args, headings,
                                         result if len(model_u) == 1 else None, hydro)
    return out, run, source


def model_and_set(args: argparse.Namespace) -> tuple[str, dict[str, float]]:
    """``--model`` (a ship-coupled model) and its ``--set`` overrides, checked against the
    model's parameter specs (:func:`._sea_checks.check_model_set`)."""
    from ._sea_checks import check_model_set

    return check_model_set(args)


def model_fields(args: argparse.Namespace) -> dict[str, str]:
    """``model`` (the name results are filed under) and, for a user model,
    ``model_reference`` (:func:`gimbalsym.harvest.transfer.model_attrs`)."""
    from ..harvest.transfer import model_attrs

    return model_attrs(args.model)


def periods_of(args: argparse.Namespace) -> tuple[str, list[float]]:
    """``("te", --te-s)`` or ``("tz", --tz-s or the default periods)``."""
    if args.te_s is not None:
        return "te", list(args.te_s)
    return "tz", list(args.tz_s) if args.tz_s is not None else list(DEFAULT_TZ_S)


def check(args: argparse.Namespace) -> None:
    """``power-matrix``'s cross-option rules, before any work (:func:`._options.check_args`
    has checked every option's range): the model's ``--set``, the hydrodynamic grid, the
    grid's steepness (every cell beyond breaking: refused; some: left blank by the matrix) and the
    time-domain settings with their work estimate."""
    from ._sea_checks import check_grid, check_irregular_work, check_omega_grid

    refuse_time_domain_profile(args)
    model, _ = model_and_set(args)
    check_omega_grid(args)
    check_speeds(args, profile_from_args(args, [args.wave_heading_deg]).speeds())
    kind, periods = periods_of(args)
    check_grid(list(args.hs_m), periods, kind, args.spectrum)
    time_domain_settings(args)  # its options are checked with or without --time-domain
    if args.time_domain:
        check_irregular_work(args, model, runs=1)
        check_irregular_step(args, speed=speed_from_args(args),
                             heading_deg=args.wave_heading_deg)


def transfer_from_args(args: argparse.Namespace, headings: tuple[float, ...],
                       result: Path | None, hydro: tuple[Any, Any]) -> Any:
    """The transfer function of the options on ``hydro`` = :func:`hydro_from_args`
    (parts beside ``result`` if given)."""
    from ..harvest import sweep_transfer

    model, params = model_and_set(args)
    pt, run = sweep_transfer(model, hydro[0], omega=hydro[1], heading_deg=headings,
                             parameters=params, chunk=args.chunk, result=result,
                             executor=executor_from_args(args), progress=not args.no_progress)
    return pt, run


def finite(x: float) -> float | None:
    """JSON-safe number (null for NaN/inf)."""
    return float(x) if math.isfinite(x) else None


# -- the command -----------------------------------------------------------------------
def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register ``power-matrix``."""
    parser = subparsers.add_parser(
        "power-matrix",
        help="mean harvested power against Hs and Tz/Te (linear spectral), netCDF + heat map",
        description="Power matrix in the wave-energy convention for a ship-coupled harvester "
                    "(the HMS Queen Mary model; Capytaine BEM or analytic hydrodynamics) at one "
                    "heading, by the linear frequency-domain model linearised about rest.")
    add_common(parser)
    parser.add_argument("--wave-heading-deg", type=float, default=180.0, metavar="H",
                        help="ship heading relative to the waves [deg] (180 = head seas; "
                             "default 180)")
    parser.add_argument("--hs-m", type=float, nargs="+", default=list(DEFAULT_HS_M),
                        metavar="HS", help="significant wave heights [m]")
    per = parser.add_mutually_exclusive_group()
    per.add_argument("--tz-s", type=float, nargs="+", default=None, metavar="TZ",
                     help="zero-crossing periods [s] (default 0.6 ... 2.0)")
    per.add_argument("--te-s", type=float, nargs="+", default=None, metavar="TE",
                     help="energy periods [s] instead of --tz-s")

    add_speed(parser)
    add_time_domain_harvest(parser)
    parser.set_defaults(handler=lambda a: run_guarded(_run, a), check=check)
    return parser


def _run(args: argparse.Namespace) -> int:
    from ..harvest import SpectrumRangeWarning, plot_power_matrix, power_matrix
    from ._notice import note, one_line

    h = float(args.wave_heading_deg)  # checked by check_args
    kind, periods = periods_of(args)
    if args.time_domain:
        from .power_matrix_td import run_time_domain

        model, params = model_and_set(args)  # bad input fails before any work
        executor = executor_from_args(args)
        return run_time_domain(args, h, kind, periods, model=model, parameters=params,
                               hydrodynamics=hydro_from_args(args, [h], executor,
                                                             speed=speed_from_args(args)),
                               executor=executor)

    model_and_set(args)  # bad input fails before any work (a BEM solve)
    names = model_fields(args)
    final = None if args.out is None else Path(args.out) / f"power_matrix_{names['model']}.nc"
    speed = speed_from_args(args)
    profile = profile_from_args(args, [h]) if args.profile else None
    hydro = (None if profile is not None
             else hydro_from_args(args, [h], executor_from_args(args), speed=speed))

    def compute(result: Path | None) -> tuple[Any, Any]:
        if profile is not None:
            from ..harvest.profile import profile_power_matrix

            pts, run, source = profile_transfers(args, profile, result)
            ds = profile_power_matrix(pts, profile=profile, hs_m=args.hs_m, period_s=periods,
                                      period_kind=kind, spectrum=args.spectrum)
            ds.attrs["hydro_source"] = source
            return ds, run
        pt, run = transfer_from_args(args, (h,), result, hydro)
        ds = power_matrix(pt, hs_m=args.hs_m, period_s=periods, period_kind=kind,
                          spectrum=args.spectrum)
        ds["power_transfer"] = (("omega", "heading"), pt.power, {"units": "W/m^2"})
        ds.attrs["hydro_source"] = hydro[0].source
        return ds.assign_coords(omega=("omega", pt.omega, {"units": "rad/s"})), run

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", SpectrumRangeWarning)
        ds, run = write_resumable(final, compute)
    notes = [one_line(w.message) for w in caught]
    for n in notes:
        note("gimbalsym power-matrix", n)
    files = [] if final is None else [str(final)]
    if final is not None and not args.no_plots:
        png = final.with_suffix(".png")
        plot_power_matrix(ds, heading_deg=None if profile else h, path=str(png))
        files.append(str(png))
    p = (ds["power"] if profile else ds["power"].sel(heading=h)).values
    where = (f"over the profile {args.profile} ({len(profile.weights)} speed-heading cells)"
             if profile else f"at heading {h:g} deg, speed {speed:g} m/s")
    if args.json:
        print(json.dumps({
            **names, "wave_heading_deg": None if profile else h,
            "speed_m_s": list(profile.speed_m_s) if profile else speed,
            "profile_heading_deg": list(profile.heading_deg) if profile else None,
            "profile_weight": list(profile.weights) if profile else None,
            "period_kind": kind,
            "hydro_source": ds.attrs["hydro_source"],
            "hs_m": [float(x) for x in ds["hs"].values],
            f"{kind}_s": [float(x) for x in ds["period"].values],
            "power_w": [[finite(v) for v in row] for row in p],
            "computed_parts": len(run.computed), "parts": len(run.blocks),
            "notes": notes, "files": files}, indent=2))
    else:
        print(f"power matrix of {names['model']} {where} (linear spectral, "
              f"{ds.attrs['hydro_source']} hydrodynamics), mean harvested power [W]")
        print(f"  Hs [m] \\ {kind} [s]" + "".join(f"{t:>10g}" for t in ds["period"].values))
        for i, hs in enumerate(ds["hs"].values):
            print(f"  {hs:>14g}" + "".join(f"{v:>10.4g}" for v in p[i]))
        for f in files:
            print(f"  wrote {f}")
    return 0
