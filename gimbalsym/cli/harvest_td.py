"""``gimbalsym harvest --time-domain``: the nonlinear sea-area / route harvest beside the linear.

The cells the areas need (each area's Froude-scaled mean sea state x the headings) run
``--seeds N`` seeded irregular seas each through the ship-coupled model with its radiation
memory (:func:`gimbalsym.harvest.nonlinear_area.time_domain_area_harvest`), as resumable
parts here or on Dask (``--workers`` / ``--scheduler``); the result holds per area and for
the route the expected mean harvest with its confidence interval, the linear estimate and
their difference.
"""

from __future__ import annotations

import argparse
import json
import warnings
from pathlib import Path
from typing import Any

from ..errors import SpectrumRangeWarning
from ..harvest.matrix import route_weights
from ..harvest.nonlinear_area import time_domain_area_harvest
from ..harvest.plots import plot_area_harvest
from ._io import write_resumable
from ._notice import note, one_line
from ._options import time_domain_settings
from ._ship_options import speed_from_args
from .power_matrix import finite, hydro_from_args, model_and_set, model_fields

__all__ = ["run_time_domain_harvest"]


def run_time_domain_harvest(args: argparse.Namespace, headings: Any, *, executor: Any) -> int:
    """The ``--time-domain`` branch of ``harvest`` (exit code).

    ``headings`` (the checked heading distribution) and ``executor`` (the Dask settings)
    come from the caller.
    """

    model, parameters = model_and_set(args)  # bad input fails before any work
    settings = time_domain_settings(args)
    route_weights(len(args.sea_area), args.area_weight)
    names = model_fields(args)
    final = (None if args.out is None
             else Path(args.out) / f"harvest_time_domain_{names['model']}.nc")
    # the model's speed: the full-size ship's, Froude-scaled (U / sqrt(R))
    speed = speed_from_args(args) / float(args.length_ratio) ** 0.5
    hydro, omega = hydro_from_args(args, headings.heading_deg, executor, speed=speed)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", SpectrumRangeWarning)
        ds, run = write_resumable(final, lambda result: time_domain_area_harvest(
            model, hydro, args.sea_area, headings=headings,
            settings=settings, spectrum=args.spectrum, length_ratio=args.length_ratio,
            area_weight=args.area_weight, parameters=parameters, result=result,
            executor=executor, progress=not args.no_progress, omega=omega))
    notes = [one_line(w.message) for w in caught]  # every notice, not only the spectrum's
    trusted = bool(ds.attrs["trusted"])
    if not trusted:
        notes.append(ds.attrs["trust_reason"])
    for n in notes:
        note("gimbalsym harvest", n)
    files = [] if final is None else [str(final)]
    if final is not None and not args.no_plots:
        png = final.with_suffix(".png")
        plot_area_harvest(ds, variable="ratio", path=str(png))
        files.append(str(png))
    areas = [int(a) for a in ds["area"].values]

    def col(name: str) -> list[float | None]:
        return [finite(v) for v in ds[name].values]

    if args.json:
        print(json.dumps({
            **names, "method": "time domain (Cummins)",
            "speed_m_s": float(ds.attrs["speed_m_s"]),  # the model's (U / sqrt(R))
            "hydro_source": ds.attrs["hydro_source"], "sea_area": areas,
            "power_w": col("power_time_domain"), "ci_half_width_w": col("power_ci_half_width"),
            "power_linear_w": col("power_linear"),
            "power_linear_realised_w": col("power_linear_realised"),
            "difference_w": col("difference"), "ratio": col("ratio"),
            "ratio_realised": col("ratio_realised"), "trusted": trusted,
            "memory_max_fit_error": float(ds.attrs["memory_max_fit_error"]),
            "trust_reason": ds.attrs["trust_reason"],
            "route_power_w": finite(float(ds["route_power_time_domain"])),
            "route_ci_half_width_w": finite(float(ds["route_power_ci_half_width"])),
            "route_power_linear_w": finite(float(ds["route_power_linear"])),
            "route_difference_w": finite(float(ds["route_difference"])),
            "wave_heading_deg": list(headings.heading_deg),
            "heading_weight": list(headings.weights),
            "length_ratio": float(ds.attrs["length_ratio"]),
            "seeds": [int(s) for s in ds["seed"].values], "dt_s": settings.dt_s,
            "substeps": settings.substeps, "variance_outside": col("variance_outside"),
            "computed_parts": len(run.computed), "parts": len(run.blocks),
            "notes": notes, "files": files}, indent=2))
    else:
        print(f"expected mean harvest of {names['model']}: time domain (Cummins, "
              f"{ds.sizes['seed']} seeds, {100 * settings.level:g} % interval) / its linear "
              "limit (realised Cummins model, same seas) [W]")
        for k, a in enumerate(areas):
            print(f"  area {a:3d} (Hs {float(ds['hs'][k]):g} m, Tz {float(ds['tz'][k]):g} s): "
                  f"{float(ds['power_time_domain'][k]):.4g} ± "
                  f"{float(ds['power_ci_half_width'][k]):.2g} / "
                  f"{float(ds['power_linear_realised'][k]):.4g}")
        print(f"  route (occurrence-weighted mean): {float(ds['route_power_time_domain']):.4g}"
              f" ± {float(ds['route_power_ci_half_width']):.2g} / "
              f"{float(ds['route_power_linear_realised']):.4g}")
        for f in files:
            print(f"  wrote {f}")
    return 0 if trusted else 1  # the contract: 1 = ran, but cannot be trusted
