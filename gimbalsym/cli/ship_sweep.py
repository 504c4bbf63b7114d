"""``gimbalsym ship-sweep``: the Chapter 6 grid (thesis Section 6.2.4) on the ship models.

Examples::

    gimbalsym ship-sweep --out results                       # the whole grid + plots
    gimbalsym ship-sweep --model ship_full_gimbal --config free pto --out results
    gimbalsym ship-sweep --freq-hz 0.9 --wave-heading-deg 165 150 --json --no-progress
    gimbalsym ship-sweep --model ship_gimbal_2dof --workers 2 --out results   # local Dask
    gimbalsym ship-sweep --scheduler tcp://head:8786 --out results            # a cluster
    gimbalsym ship-sweep --model my_ship.py:define --out results    # your own (free, locked)
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Any

from ..dofs import HULL_COORDINATES
from ..errors import InputError, IntegrationError
from . import _options as shared
from . import _ship_options as opt
from . import _ship_underway as uw
from ._io import prefetch
from ._ship_options import CONFIGURATIONS, FREQUENCIES_HZ, HEADINGS_DEG, MODELS
from .ship_simulate import _trusted

_KEYS = ("tf_heave", "tf_pitch", "tf_roll", "rms_theta_p", "rms_phi_p", "mean_P_elec",
         "mean_P_thesis", "energy_closure")


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "ship-sweep",
        help="the Chapter 6 grid: models x configurations x frequency x heading",
        description=(
            "Run the thesis's Chapter 6 experiment (Section 6.2.4: zeta_a = 0.035 m, "
            "0.5-1.2 Hz, headings 180/165/150 deg, 60 s runs, the last 30 s as steady "
            "state) for every model and configuration asked for, write one netCDF file per "
            "(model, configuration) <out>/ch6_<model>_<config>.nc and the figures "
            "ch6_transfer.png (Figs 6.8-6.16), ch6_pendulum_rms.png (6.20-6.25), "
            "ch6_power.png (6.26-6.28) and ch6_history.png (6.29-6.30). Interrupted sweeps "
            "resume from their finished frequencies, on any scheduler: --workers N / --scheduler "
            "ADDRESS run the frequencies on a Dask cluster (docs/scale_out.md). One-way "
            "models run only free/pto/pto_thesis; a user model (path/to/file.py:FUNCTION) "
            "composed on the catalogue ship runs free and locked (the figures are drawn "
            "for the catalogue's models)."),
    )
    parser.add_argument("--model", nargs="+", default=list(MODELS), metavar="NAME",
                        help=f"models (default all: {', '.join(MODELS)}), or user models "
                             "path/to/file.py:FUNCTION composed on the catalogue ship")
    parser.add_argument("--config", nargs="+", default=list(CONFIGURATIONS), metavar="NAME",
                        help=f"configurations (default all: {', '.join(CONFIGURATIONS)})")
    parser.add_argument("--freq-hz", dest="freq_hz", type=float, nargs="+",
                        default=list(FREQUENCIES_HZ), metavar="F",
                        help="wave frequencies [Hz] (default 0.5 ... 1.2 step 0.1)")
    parser.add_argument("--wave-heading-deg", dest="wave_heading_deg", type=float, nargs="+",
                        default=list(HEADINGS_DEG), metavar="H",
                        help="headings relative to the waves [deg], [0, 360) (0 following, "
                             "90 beam, 180 head; default 180 165 150; others are solved for)")
    parser.add_argument("--out", default=None, metavar="DIR",
                        help="write netCDF files and plots into DIR (nothing is written "
                             "without it)")
    parser.add_argument("--no-plots", dest="no_plots", action="store_true",
                        help="write the netCDF files only")
    opt.add_common(parser)
    uw.add_underway(parser, six_dof=True)
    shared.add_executor_options(parser)
    parser.set_defaults(handler=lambda a: shared.run_guarded(run, a), check=check,
                        user_models="lenient")
    return parser


def check(args: argparse.Namespace) -> None:
    """``ship-sweep``'s cross-option rules (:func:`._ship_options.check_runs`)."""
    for name, values in (("--model", args.model), ("--config", args.config)):
        dup = sorted({v for v in values if values.count(v) > 1})
        if dup:
            raise InputError(f"{name} lists {', '.join(dup)} more than once; give each "
                             "value once")
    under = uw.check_underway(args, models=list(args.model))
    uw.check_encounter(args, speed=under[0], frequencies_hz=args.freq_hz,
                       headings_deg=args.wave_heading_deg, window_s=args.window_s)
    opt.check_runs(args, pairs=_pairs(_models(args, under), list(args.config)),
                   frequencies=args.freq_hz, headings=args.wave_heading_deg, underway=under)


def _models(args: argparse.Namespace, under: tuple[float, tuple[str, ...], str]
            ) -> list[str]:
    """The library models of ``--model`` in the ``--dofs`` set (six-DOF forms beyond
    three)."""
    return [uw.campaign_model(m, under[1]) for m in args.model]


def _pairs(models: list[str], configs: list[str]) -> list[tuple[str, str]]:
    from ..simulation.ship_configs import (
        MODELS,
        ONE_WAY,
        SIX_DOF_MODELS,
        USER_CONFIGURATIONS,
        check_combination,
    )

    pairs = []
    for m in models:
        for c in configs:
            if m in ONE_WAY and c in ("bare", "locked"):
                continue
            if m not in (*MODELS, *SIX_DOF_MODELS) and c not in USER_CONFIGURATIONS \
                    and any(x in USER_CONFIGURATIONS for x in configs):
                continue  # a user model runs free and locked (refused if it is only these)
            check_combination(m, c)
            pairs.append((m, c))
    if not pairs:
        check_combination(models[0], configs[0])  # names the reason
    return pairs


def run(args: argparse.Namespace) -> int:
    from ..simulation.ship_campaign import result_path, run_ship_campaign
    from ..simulation.ship_settings import check_inside, hydrodynamics

    under = uw.check_underway(args, models=list(args.model))
    pairs = _pairs(_models(args, under), list(args.config))
    s = opt.settings_from(args, frequencies=args.freq_hz, headings=args.wave_heading_deg,
                          underway=under)
    out = Path(args.out) if args.out is not None else None
    if out is not None:
        try:
            out.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            return opt.environment_error("ship-sweep", exc)
    if out is not None and not args.no_plots:
        # the figures' matplotlib (~0.5 s), imported while the compiled integrations run
        # (they release the GIL) instead of after them
        prefetch(("gimbalsym.simulation.ship_plots",))
    executor = shared.executor_from_args(args)  # the cluster run_guarded reached
    hydro = hydrodynamics(s, executor=executor)  # a BEM solve runs there too
    check_inside(hydro, s)
    results: dict[tuple[str, str], Any] = {}
    try:
        for m, c in pairs:
            results[(m, c)] = run_ship_campaign(
                m, c, settings=s, hydro=hydro, out_dir=out, progress=not args.no_progress,
                parameters=opt.overrides_for(args, m), histories=out is not None,
                executor=executor)
    except IntegrationError as exc:
        print(f"gimbalsym ship-sweep: error: {' '.join(str(exc).split())}", file=sys.stderr)
        return opt.EXIT_UNTRUSTED
    except OSError as exc:
        return opt.environment_error("ship-sweep", exc)
    written = ([str(result_path(out, ds.attrs["model"], c)) for (_, c), ds in results.items()]
               if out is not None else [])
    from ..simulation.ship_configs import MODELS

    # the Chapter 6 figures compare the catalogue's three-DOF models at rest or at one
    # speed (a user model's data: its file)
    figures = {k: v for k, v in results.items() if k[0] in MODELS}
    if out is not None and not args.no_plots and figures:
        import matplotlib

        matplotlib.use("Agg")  # the CLI edge chooses the backend, never the library
        from ..simulation.ship_plots import write_plots

        try:
            written += [str(p) for p in write_plots(figures, out)]
        except OSError as exc:
            return opt.environment_error("ship-sweep", exc)
    untrusted = {f"{m} {c}": why for (m, c), ds in results.items() if (why := _trusted(ds))}
    doc = {"hydro_source": hydro.source, "freq_hz": list(s.frequencies_hz),
           "wave_heading_deg": list(s.headings_deg), "wave_amplitude_m": s.wave_amplitude,
           **uw.underway_attrs(s.speed, s.dofs, s.restoring),
           "written": written, "untrusted": untrusted, "runs": []}
    for (m, c), ds in results.items():
        entry: dict[str, Any] = {"model": ds.attrs["model"], "config": c,
                                 "coupling": ds.attrs["coupling"],
                                 "pto_reading": ds.attrs["pto_reading"]}
        if m != ds.attrs["model"]:
            entry["model_reference"] = m
        for k in (*_KEYS, *_harvester_keys(ds)):
            if k in ds:
                entry[opt.json_key(k, ds[k].attrs.get("units", ""))] = ds[k].values.tolist()
        entry["key_results"] = _key_results(ds)
        doc["runs"].append(entry)
    if args.json:
        print(opt.dumps(doc))
    else:
        print(f"{len(pairs)} (model, configuration) pairs x {len(s.frequencies_hz)} "
              f"frequencies x {len(s.headings_deg)} headings, hydrodynamics {hydro.source}, "
              f"speed {s.speed:g} m/s, DOFs {','.join(s.dofs)}, restoring {s.restoring}")
        _print_table(doc["runs"])
        for p in written:
            print(f"  wrote {p}")
    if untrusted:
        for k, why in untrusted.items():
            print(f"gimbalsym ship-sweep: {k}: {why}", file=sys.stderr)
        return opt.EXIT_UNTRUSTED
    return 0


def _peak(ds: Any, name: str, scale: float = 1.0) -> dict[str, Any] | None:
    """Largest finite value of ``name`` over the grid, with its frequency and heading."""
    import numpy as np

    if name not in ds:
        return None
    v = np.abs(np.asarray(ds[name].values, dtype=float)) * scale
    if not np.any(np.isfinite(v)):
        return None
    i, j = np.unravel_index(int(np.nanargmax(v)), v.shape)
    return {"value": float(v[i, j]), "freq_hz": float(ds["frequency"].values[i]),
            "wave_heading_deg": float(ds["heading"].values[j])}


def _harvester_keys(ds: Any) -> list[str]:
    """A user model's harvester RMS and PTO power measures (the catalogue's are
    :data:`_KEYS`)."""
    if ds.attrs.get("pto_reading") in ("connected", "thesis"):
        return []
    rms = [k for k in ds.data_vars if k.startswith("rms_") and not k.endswith("_dot")
           and k[4:] not in HULL_COORDINATES and k not in _KEYS]
    return rms + [k for k in ("mean_P_pto", "mean_P_elec") if k in ds and k not in _KEYS]


def _key_results(ds: Any) -> dict[str, Any]:
    """The grid's headline numbers: peak transfer functions, pendulum RMS [deg], mean
    power [W] and the worst energy-audit closure, each with where it occurs."""
    reading = ds.attrs.get("pto_reading")  # "connected", "thesis", "model" or "none"
    power = {"thesis": "mean_P_thesis", "model": "mean_P_pto"}.get(reading, "mean_P_elec")
    out = {"peak_tf_heave_m_per_m": _peak(ds, "tf_heave"),
           "peak_tf_pitch": _peak(ds, "tf_pitch"),
           "max_rms_theta_p_deg": _peak(ds, "rms_theta_p", math.degrees(1.0)),
           "max_rms_phi_p_deg": _peak(ds, "rms_phi_p", math.degrees(1.0)),
           f"max_{power}_w": _peak(ds, power) if reading in ("connected", "thesis", "model")
           else None,
           "max_energy_closure": _peak(ds, "energy_closure")}
    for k in _harvester_keys(ds):
        if k.startswith("rms_"):
            out[f"max_{k}_deg"] = _peak(ds, k, math.degrees(1.0))
    return {k: v for k, v in out.items() if v is not None}


def _print_table(runs: list[dict[str, Any]]) -> None:
    """One line per (model, configuration): value (frequency Hz / heading deg)."""
    cols = (("peak_tf_heave_m_per_m", "tf_heave", "{:.3g}"),
            ("peak_tf_pitch", "tf_pitch", "{:.3g}"),
            ("max_rms_theta_p_deg", "RMS th_p deg", "{:.3g}"),
            ("max_rms_phi_p_deg", "RMS ph_p deg", "{:.3g}"), ("max_mean_P", "mean P mW", "{:.3g}"),
            ("max_energy_closure", "closure", "{:.1e}"))
    w = max([18, *(len(r["model"]) + 2 for r in runs)])  # ship_full_gimbal_6dof is 21
    print(f"  {'model':<{w}}{'config':<11}" + "".join(f"{h:>22}" for _, h, _ in cols))
    for r in runs:
        kr = r["key_results"]
        cells = []
        for key, _, fmt in cols:
            hit = next((v for k, v in kr.items() if k.startswith(key)), None)
            if hit is None:
                cells.append(f"{'-':>22}")
                continue
            value = hit["value"] * (1e3 if key == "max_mean_P" else 1.0)
            where = f"{hit['freq_hz']:g}/{hit['wave_heading_deg']:g}"
            cells.append(f"{fmt.format(value) + ' (' + where + ')':>22}")
        print(f"  {r['model']:<{w}}{r['config']:<11}" + "".join(cells))
    print("  (peak over the grid; in brackets its frequency [Hz] / wave heading [deg])")
