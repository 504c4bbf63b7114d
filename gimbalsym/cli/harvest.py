"""``gimbalsym harvest``: expected mean harvest in Appendix A sea areas and on a route.

Examples::

    gimbalsym harvest --sea-area 16 --length-ratio 40
    gimbalsym harvest --sea-area 9 16 25 --area-weight 0.5 0.3 0.2 \\
        --wave-heading-deg 90 135 180 --heading-weight 1 2 1 --length-ratio 40 --out results
    gimbalsym harvest --sea-area 16 --workers 2 --json
    gimbalsym harvest --sea-area 9 16 --length-ratio 40 --time-domain --seeds 3 \
        --wave-heading-deg 90 135 --out results

Each area's mean sea state (``H_s``, ``T_z``; Froude-scaled to the model by
``--length-ratio``) through the linear power transfer function; the route's harvest is
the occurrence-weighted mean of its areas'.  ``--time-domain`` adds the nonlinear
Cummins harvest with its confidence interval (:mod:`.harvest_td`).
"""

from __future__ import annotations

import argparse
import json
import warnings
from pathlib import Path
from typing import Any

from ..errors import InputError
from ._encounter_step import check_irregular_step
from ._io import write_resumable
from ._options import (
    add_length_ratio,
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
)
from .power_matrix import (
    add_common,
    check_speeds,
    finite,
    hydro_from_args,
    model_and_set,
    model_fields,
    profile_transfers,
    transfer_from_args,
)


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register ``harvest``."""
    parser = subparsers.add_parser(
        "harvest",
        help="expected mean harvest per Appendix A sea area and for a route (linear spectral)",
        description="Expected mean harvested power of a ship-coupled harvester in sea areas "
                    "of Appendix A (their mean Hs and Tz), with a fixed heading or a heading "
                    "distribution; a list of areas with weights is a route.")
    add_common(parser)
    parser.add_argument("--sea-area", type=int, nargs="+", required=True, metavar="N",
                        help="sea-area numbers 1-104 (several: a route)")
    parser.add_argument("--area-weight", type=float, nargs="+", default=None, metavar="W",
                        help="occurrence weights of the areas on the route (default equal)")
    parser.add_argument("--wave-heading-deg", type=float, nargs="+", default=[180.0],
                        metavar="H", help="ship heading(s) relative to the waves [deg] "
                                          "(180 = head seas; default 180)")
    parser.add_argument("--heading-weight", type=float, nargs="+", default=None, metavar="W",
                        help="probabilities of the headings (default equal)")
    add_length_ratio(parser)
    add_speed(parser)
    add_time_domain_harvest(parser)
    parser.set_defaults(handler=lambda a: run_guarded(_run, a), check=check)
    return parser


def check(args: argparse.Namespace) -> None:
    """``harvest``'s cross-option rules, before any work (:func:`._options.check_args` has
    checked every option's range): the model's ``--set``, the hydrodynamic grid, the
    route's and headings' weights, the areas' seas (steepness) and the time-domain
    settings with their work estimate."""
    import numpy as np

    from ..harvest import HeadingDistribution
    from ..harvest.matrix import route_weights, sea_state_density
    from ..waves.sea_areas import sea_area
    from ..waves.steepness import check_sea_state
    from ._sea_checks import check_irregular_work, check_omega_grid

    refuse_time_domain_profile(args)
    model, _ = model_and_set(args)
    check_omega_grid(args)
    try:
        route_weights(len(args.sea_area), args.area_weight)
    except InputError as exc:
        raise InputError(f"--{str(exc).replace('_', '-', 1)}") from None
    try:
        HeadingDistribution(tuple(args.wave_heading_deg), tuple(args.heading_weight or ()))
    except InputError as exc:
        raise InputError(f"--{str(exc).replace('_', '-', 1)}") from None
    check_speeds(args, profile_from_args(args, args.wave_heading_deg).model_speeds(
        args.length_ratio).values())
    for a in args.sea_area:
        area = sea_area(a)
        r = args.length_ratio
        spec = sea_state_density(np.ones(1), area.hs / r, area.tz / r**0.5,
                                 spectrum=args.spectrum)[1]
        check_sea_state(spec, what=f"--sea-area {a}")
    time_domain_settings(args)  # its options are checked with or without --time-domain
    if args.time_domain:
        check_irregular_work(args, model, runs=1)
        for h in args.wave_heading_deg:  # the model's speed (Froude-scaled)
            check_irregular_step(args, speed=speed_from_args(args) / args.length_ratio**0.5,
                                 heading_deg=h)


def _run(args: argparse.Namespace) -> int:
    from ..harvest import (
        HeadingDistribution,
        SpectrumRangeWarning,
        area_harvest,
        plot_area_harvest,
        route_harvest,
    )
    from ..harvest.matrix import route_weights
    from ..waves.sea_areas import sea_area
    from ._notice import note, one_line

    for a in args.sea_area:
        sea_area(a)  # a sea area that does not exist fails before any work
    dist = HeadingDistribution(tuple(args.wave_heading_deg), tuple(args.heading_weight or ()))
    if args.time_domain:
        from .harvest_td import run_time_domain_harvest

        return run_time_domain_harvest(args, dist, executor=executor_from_args(args))
    model_and_set(args)  # bad input fails before any work (a BEM solve)
    names = model_fields(args)
    final = None if args.out is None else Path(args.out) / f"harvest_{names['model']}.nc"
    under_way = bool(args.profile) or speed_from_args(args) != 0.0
    profile = profile_from_args(args, dist.heading_deg) if under_way else None
    hydro = (None if under_way
             else hydro_from_args(args, dist.heading_deg, executor_from_args(args)))
    source = [None if hydro is None else hydro[0].source]

    def compute(result: Path | None) -> tuple[Any, Any]:
        if profile is not None:
            from ..harvest.profile import profile_area_harvest

            pts, run, source[0] = profile_transfers(args, profile, result)
            ds = profile_area_harvest(pts, args.sea_area, profile=profile,
                                      spectrum=args.spectrum, length_ratio=args.length_ratio)
        else:
            pt, run = transfer_from_args(args, dist.heading_deg, result, hydro)
            ds = area_harvest(pt, args.sea_area, headings=dist, spectrum=args.spectrum,
                              length_ratio=args.length_ratio)
        ds["route_power"] = ((), route_harvest(ds, args.area_weight),
                             {"units": "W", "long_name": "occurrence-weighted mean over "
                              "the areas"})
        ds.attrs["hydro_source"] = source[0]
        ds["area_weight"] = (("area",), route_weights(ds.sizes["area"], args.area_weight),
                             {"units": "-", "long_name": "occurrence weight on the route "
                              "(normalised)"})
        return ds, run

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", SpectrumRangeWarning)
        ds, _ = write_resumable(final, compute)
    route = float(ds["route_power"])
    notes = [one_line(w.message) for w in caught]
    for n in notes:
        note("gimbalsym harvest", n)
    files = [] if final is None else [str(final)]
    if final is not None and not args.no_plots:
        png = final.with_suffix(".png")
        plot_area_harvest(ds, path=str(png))
        files.append(str(png))
    areas = [int(a) for a in ds["area"].values]
    power = [finite(v) for v in ds["power"].values]
    if args.json:
        print(json.dumps({**names, "hydro_source": ds.attrs["hydro_source"],
                          "sea_area": areas, "power_w": power,
                          "route_power_w": finite(route),
                          "wave_heading_deg": list(dist.heading_deg if profile is None
                                                   else profile.heading_deg),
                          "heading_weight": list(dist.weights if profile is None
                                                 else profile.weights),
                          "speed_m_s": (speed_from_args(args) if profile is None
                                        else list(profile.speed_m_s)),
                          "length_ratio": float(args.length_ratio),
                          "variance_outside": [finite(v) for v in
                                               ds["variance_outside"].values],
                          "notes": notes, "files": files}, indent=2))
    else:
        at = ("at rest" if profile is None else
              f"under way, {len(profile.weights)} speed-heading cells")
        print(f"expected mean harvest of {names['model']} (linear spectral, "
              f"{ds.attrs['hydro_source']} hydrodynamics, {at})")
        for a, p, hs, tz in zip(areas, power, ds["hs"].values, ds["tz"].values, strict=True):
            print(f"  area {a:3d} (Hs {hs:g} m, Tz {tz:g} s): {p:.4g} W")
        print(f"  route (occurrence-weighted mean): {route:.4g} W")
        for f in files:
            print(f"  wrote {f}")
    return 0
