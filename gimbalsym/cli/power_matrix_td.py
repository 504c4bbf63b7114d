"""``gimbalsym power-matrix --time-domain``: the nonlinear Cummins matrix beside the linear.

Each (H_s, period) cell runs ``--seeds N`` seeded irregular seas through the ship-coupled
model with its radiation memory (:func:`gimbalsym.harvest.nonlinear_matrix.time_domain_matrix`),
as resumable parts here or on Dask (``--workers`` / ``--scheduler``); the result holds the
mean over seeds with its 95 % confidence interval, the linear matrix and their difference.
"""

from __future__ import annotations

import argparse
import json
import math
import warnings
from pathlib import Path
from typing import Any

from ..errors import SpectrumRangeWarning
from ..harvest.nonlinear_matrix import time_domain_matrix
from ..harvest.plots import plot_time_domain_matrix
from ..harvest.transfer import model_attrs
from ._io import write_resumable
from ._notice import note, one_line
from ._options import time_domain_settings

__all__ = ["run_time_domain"]


def _rows(a: Any) -> list[list[float | None]]:
    return [[float(v) if math.isfinite(v) else None for v in row] for row in a]


def run_time_domain(args: argparse.Namespace, h: float, kind: str, periods: Any, *,
                    model: str, parameters: dict[str, float], hydrodynamics: Any,
                    executor: Any) -> int:
    """The ``--time-domain`` branch of ``power-matrix`` (exit code).

    ``model``, ``parameters`` (the ``--set`` overrides), ``hydrodynamics`` (the data and
    the transfer-function grid of ``hydro_from_args``) and ``executor`` (the Dask
    settings) come from the caller's option helpers.
    """

    settings = time_domain_settings(args)
    names = model_attrs(args.model)
    final = (None if args.out is None
             else Path(args.out) / f"power_matrix_time_domain_{names['model']}.nc")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", SpectrumRangeWarning)
        ds, run = write_resumable(final, lambda result: time_domain_matrix(
            model, hydrodynamics[0], hs_m=args.hs_m, period_s=periods, heading_deg=h,
            settings=settings, period_kind=kind, spectrum=args.spectrum,
            parameters=parameters, result=result, executor=executor,
            progress=not args.no_progress, omega=hydrodynamics[1]))
    notes = [one_line(w.message) for w in caught]  # every notice, not only the spectrum's
    trusted = bool(ds.attrs["trusted"])
    if not trusted:
        notes.append(ds.attrs["trust_reason"])
    for n in notes:
        note("gimbalsym power-matrix", n)
    files = [] if final is None else [str(final)]
    if final is not None and not args.no_plots:
        png = final.with_suffix(".png")
        plot_time_domain_matrix(ds, path=str(png))
        files.append(str(png))
    td, ci = ds["power_time_domain"].values, ds["power_ci_half_width"].values
    real = ds["power_linear_realised"].values
    if args.json:
        print(json.dumps({
            **names, "wave_heading_deg": h, "speed_m_s": float(ds.attrs["speed_m_s"]),
            "period_kind": kind,
            "method": "time domain (Cummins)", "hydro_source": ds.attrs["hydro_source"],
            "hs_m": [float(x) for x in ds["hs"].values],
            f"{kind}_s": [float(x) for x in ds["period"].values],
            "seeds": [int(s) for s in ds["seed"].values], "dt_s": settings.dt_s,
            "substeps": settings.substeps,
            "power_w": _rows(td), "ci_half_width_w": _rows(ci),
            "power_linear_w": _rows(ds["power_linear"].values),
            "power_linear_realised_w": _rows(real),
            "ratio": _rows(ds["ratio"].values),
            "ratio_realised": _rows(ds["ratio_realised"].values), "trusted": trusted,
            "memory_max_fit_error": float(ds.attrs["memory_max_fit_error"]),
            "trust_reason": ds.attrs["trust_reason"], "computed_parts": len(run.computed),
            "parts": len(run.blocks), "notes": notes, "files": files}, indent=2))
    else:
        print(f"power matrix of {names['model']} at heading {h:g} deg, speed "
              f"{float(ds.attrs['speed_m_s']):g} m/s ({ds.attrs['hydro_source']} "
              f"hydrodynamics), time domain (Cummins, "
              f"{ds.sizes['seed']} seeds, {100 * settings.level:g} % interval) / its linear "
              "limit (realised Cummins model, same seas) [W]")
        print(f"  Hs [m] \\ {kind} [s]" + "".join(f"{t:>26g}" for t in ds["period"].values))
        for i, hs in enumerate(ds["hs"].values):
            print(f"  {hs:>14g}" + "".join(f"{td[i, j]:>11.4g} ±{ci[i, j]:<8.2g}/{real[i, j]:<6.3g}"
                                          for j in range(td.shape[1])))
        for f in files:
            print(f"  wrote {f}")
    return 0 if trusted else 1  # the contract: 1 = ran, but cannot be trusted
