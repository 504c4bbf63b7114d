"""``gimbalsym sea-simulate``: one irregular-sea time-domain run of a ship-coupled harvester.

Examples::

    gimbalsym sea-simulate --hs-m 0.03 --tz-s 1 --seed 0 --duration-s 60
    gimbalsym sea-simulate --sea-area 16 --length-ratio 40 --wave-heading-deg 150 --json
    gimbalsym sea-simulate --write-example-record tank.csv      # a 300 s tank-scale record
    gimbalsym sea-simulate --elevation-record tank.csv --record-column eta --out results
    gimbalsym sea-simulate --model my_ship.py --hs-m 0.03 --tz-s 1   # your own model

The ship-coupled model with the radiation memory of its hydrodynamic data (Cummins), driven
by a seeded sea of a spectrum, the mean sea state of an Appendix A area, or a measured
elevation record (:func:`gimbalsym.harvest.sea_run.sea_run`).  A user model
(``--model file.py:FUNCTION``) runs by its roles: composed on the catalogue ship (the
compose convention: ship coordinates, wave-force inputs ``F3, F4, F5``) it runs two-way as
the catalogue's models do; driven through pivot inputs it is carried one-way by the bare
hull's motion at its pivot (:func:`gimbalsym.harvest.sea_pivot.pivot_sea_run`; a spectrum
or sea-area sea - an elevation record gives wave forces, not hull motions).
"""

from __future__ import annotations

import argparse
import io
import math
import sys
import warnings
from typing import Any

from ..errors import InputError
from . import _options as opt
from . import _ship_underway as uw
from ._io import check_out_dir, check_out_file, dumps, make_dir
from ._options import check_set, parse_set
from ._ship_options import EXIT_UNTRUSTED
from .power_matrix import add_set_option, finite, hydro_from_args, model_and_set

__all__ = ["add_parser"]


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register ``sea-simulate``."""
    parser = subparsers.add_parser(
        "sea-simulate",
        help="one irregular-sea time-domain run (Cummins): spectrum, sea area or "
             "elevation record",
        description="Simulate a ship-coupled harvester (the HMS Queen Mary model by "
                    "default) in one irregular sea with the radiation memory of its "
                    "hydrodynamics (Cummins) and report the mean PTO and electrical power, "
                    "the RMS ship motions and pendulum angles and whether the memory fits "
                    "the data. One sea: --hs-m with --tz-s or --te-s, --sea-area N, or "
                    "--elevation-record FILE. Exit 1 when the memory fit is not trusted.")
    opt.add_model(parser, default="ship_gimbal_2dof",
                  help="ship_gimbal_2dof (the thesis's Chapter 6 coupled harvester), "
                       "ship_full_gimbal, or a user model path/to/file.py:FUNCTION - "
                       "composed on the catalogue ship (two-way) or driven through pivot "
                       "inputs (one-way, the bare hull's motion at the Table 6.1 pivot)")
    sea = parser.add_argument_group("sea (give exactly one kind)")
    sea.add_argument("--hs-m", dest="hs_m", type=float, default=None, metavar="HS",
                     help="significant wave height [m] of a spectrum sea (> 0)")
    per = sea.add_mutually_exclusive_group()
    per.add_argument("--tz-s", dest="tz_s", type=float, default=None, metavar="TZ",
                     help="zero-crossing period [s] (> 0)")
    per.add_argument("--te-s", dest="te_s", type=float, default=None, metavar="TE",
                     help="energy period [s] instead of --tz-s")
    opt.add_spectrum(sea)
    sea.add_argument("--seed", type=int, default=None, metavar="N",
                     help="integer seed (>= 0) of the random phases of a spectrum or "
                          "sea-area sea (default 0)")
    sea.add_argument("--sea-area", dest="sea_area", type=int, default=None, metavar="N",
                     help="Appendix A sea area 1-104: its mean Hs and Tz (Bretschneider "
                          "unless --spectrum), Froude-scaled by --length-ratio")
    opt.add_length_ratio(sea)
    sea.add_argument("--elevation-record", dest="elevation_record", default=None,
                     metavar="FILE", help="measured wave elevation at the ship's origin: "
                     ".csv (time column, elevation column) or netCDF")
    parser.add_argument("--write-example-record", dest="write_example_record", default=None,
                        metavar="FILE.csv",
                        help="write an example elevation record (a seeded Bretschneider "
                             f"sea, Hs {EXAMPLE_RECORD['hs_m']:g} m, Tz "
                             f"{EXAMPLE_RECORD['tz_s']:g} s, {EXAMPLE_RECORD['duration_s']:g}"
                             " s; columns 'time [s]', 'eta [m]') to FILE.csv and exit")
    sea.add_argument("--record-column", dest="record_column", default=None, metavar="NAME",
                     help="elevation column / variable of the record (default: the second "
                          "CSV column, the first 1-D netCDF variable)")
    sea.add_argument("--record-frame", dest="record_frame", choices=("fixed", "ship"),
                     default="fixed",
                     help="where the record was measured: fixed (default: a buoy or tank "
                          "probe the ship passes at the record's start; under way each FFT "
                          "component is met at its encounter frequency) or ship (on the "
                          "moving hull: already encountered; head, bow, beam seas only "
                          "under way). The same at rest")
    opt.add_wave_heading(parser, default=180.0)
    uw.add_underway(parser, six_dof=False)
    opt.add_irregular_run(parser, duration_default=None,
                          duration_what="averaging window after the transient [s] (a "
                                        "spectrum sea: its repeat period, default 60; a "
                                        "record: default all of its force span)")
    parser.add_argument("--scheme", choices=("auto", "rk4", "rk4-coulomb"), default="auto",
                        help="fixed-step scheme: rk4-coulomb steps the friction joints' "
                             "stick and crossings accurately (default auto: rk4-coulomb "
                             "with --coulomb, else rk4)")
    opt.add_hydro_data(parser)
    add_set_option(parser)
    opt.add_out(parser, what="write the time histories (netCDF) and a PNG there")
    parser.add_argument("--no-plots", action="store_true", help="do not write the PNG plot")
    opt.add_json(parser)
    opt.add_progress(parser)
    opt.add_allow_large(parser)
    parser.set_defaults(handler=lambda a: opt.run_guarded(run, a), workers=None,
                        scheduler=None, check=check, user_models="lenient")
    return parser


def check(args: argparse.Namespace) -> None:
    """``sea-simulate``'s cross-option rules, before any work (:func:`._options.check_args`
    has checked every option's range): one kind of sea, the model's ``--set``, the
    hydrodynamic grid, the sea itself (a record is read and its units converted; every sea
    within the breaking limit) and the run's work and memory estimate.
    ``--write-example-record`` alone: its file name only."""
    import numpy as np

    from ._sea_checks import check_irregular_work, check_omega_grid

    if args.write_example_record is not None:
        check_out_file(args.write_example_record, "--write-example-record", (".csv",))
        return
    kind = _sea_kind(args)
    if args.record_column is not None and not args.record_column.strip():
        raise InputError("--record-column is empty; give the elevation column's name")
    model, _ = _model_and_set(args)
    args.underway = uw.check_underway(args, models=[model], six_dof=False,
                                      length_ratio=_speed_ratio(args, kind))
    if args.underway[0] and args.model_kind == "base":
        raise InputError(f"{uw.speed_option(args)}: --model {args.model} is driven through "
                         f"pivot inputs (one-way) and runs at rest only; valid: speed 0, or "
                         f"a model composed on the catalogue ship (two-way)")
    if args.record_frame != "fixed" and kind != "record":
        raise InputError("--record-frame needs --elevation-record")
    if kind == "record" and args.record_frame == "ship":
        from ..excitation.record_underway import check_ship_frame

        try:
            check_ship_frame(speed=args.underway[0], heading_deg=args.wave_heading_deg)
        except InputError as exc:
            raise InputError(f"--record-frame ship: {exc}") from None
    if kind == "record" and args.model_kind == "base":
        raise InputError(f"--elevation-record drives a ship-coupled model through its wave "
                         f"forces; --model {args.model} is driven through pivot inputs (the "
                         f"hull's motion): give a spectrum (--hs-m) or --sea-area sea")
    check_omega_grid(args)
    uw.check_irregular_step(args, speed=args.underway[0], heading_deg=args.wave_heading_deg)
    args.sea = _sea(args, kind)  # read once: the record, or the spectrum of the sea
    rec = args.sea[0].get("record")
    span = None if rec is None or args.duration_s is not None else float(np.ptp(rec.t))
    check_irregular_work(args, model, runs=1, allow=args.allow_large_runs, duration=span)


#: The example record of ``--write-example-record``: a tank-scale sea (the README's spectrum
#: example), long enough for the 2 x 60 s force-kernel margin, the transient and a window.
#: Its components span the harvest's BEM data range, 1-12 rad/s (no variance outside it).
EXAMPLE_RECORD = {"hs_m": 0.03, "tz_s": 1.0, "duration_s": 300.0, "dt_s": 0.05, "seed": 0,
                  "omega_range": (1.0, 12.0)}


def write_example_record(path: Any) -> tuple[Any, float]:
    """Write :data:`EXAMPLE_RECORD` as CSV (``time [s]``, ``eta [m]``); ``(path, Hs)``.

    The elevation is the sum of seeded random-phase components of the Bretschneider
    spectrum (:func:`~gimbalsym.excitation.irregular_waves.discretise_sea`), so the same
    file comes out on every machine; the returned ``Hs = 4 std(eta)`` [m] is its measure.
    """

    import numpy as np

    from ..excitation.irregular_waves import discretise_sea
    from ..files import atomic_write_text
    from ..harvest.matrix import sea_state_density

    e = EXAMPLE_RECORD
    _, spectrum = sea_state_density(np.ones(1), e["hs_m"], e["tz_s"])
    sea = discretise_sea(spectrum, seed=int(e["seed"]), duration=e["duration_s"],
                         omega_range=e["omega_range"])
    t = np.arange(0.0, e["duration_s"] + 0.5 * e["dt_s"], e["dt_s"])
    eta = sea.elevation(t)
    buf = io.StringIO()
    buf.write("time [s],eta [m]\n")
    for ti, yi in zip(t, eta, strict=True):
        buf.write(f"{ti:.4f},{yi:.8e}\n")
    return atomic_write_text(path, buf.getvalue()), float(4.0 * np.std(eta))


def _model_and_set(args: argparse.Namespace) -> tuple[str, dict[str, float]]:
    """``--model`` and its ``--set`` overrides; ``args.model_kind`` = ``"catalogue"``,
    ``"ship"`` (a user model composed on the catalogue ship) or ``"base"`` (a user model
    with pivot inputs).  A user model with neither is refused in one line."""
    from ..harvest.transfer import SHIP_MODELS
    from ..user_models import is_user_model

    if args.model in SHIP_MODELS or not is_user_model(args.model):
        args.model_kind = "catalogue"
        if args.model not in SHIP_MODELS:
            raise InputError(f"--model = {args.model!r} is not valid; choose one of "
                             f"{', '.join(map(repr, SHIP_MODELS))} or a user model "
                             f"path/to/file.py:FUNCTION (composed on the catalogue ship or "
                             f"driven through pivot inputs)")
        return model_and_set(args)
    from ..numeric.loader import load_model
    from ..roles import model_roles
    from ..simulation.ship_configs import ship_model_problem

    m = load_model(args.model)
    overrides = parse_set(args.set)
    check_set(m, overrides)
    problem = ship_model_problem(m)
    if problem is None:
        args.model_kind = "ship"
    elif model_roles(m).base:
        args.model_kind = "base"
    else:
        raise InputError(
            f"--model {args.model}: model {m.name!r} is neither composed on the catalogue "
            f"ship (it lacks {problem}) nor driven through pivot inputs (no base-motion "
            f"roles): the sea has nothing to drive it with")
    return args.model, overrides


def _speed_ratio(args: argparse.Namespace, kind: str) -> float:
    """Froude scale of the speed: a sea area's sea and the ship's speed are the full-size
    ship's (``--length-ratio``); a spectrum or a record is the model's own."""
    return float(args.length_ratio) if kind == "sea area" else 1.0


def _sea_kind(args: argparse.Namespace) -> str:
    """``"spectrum"``, ``"sea area"`` or ``"record"``; one-line errors otherwise."""
    given = [k for k, on in (("spectrum", args.hs_m is not None),
                             ("sea area", args.sea_area is not None),
                             ("record", args.elevation_record is not None)) if on]
    if len(given) != 1:
        raise InputError(f"give exactly one sea: --hs-m with --tz-s/--te-s, --sea-area N or "
                         f"--elevation-record FILE (got {' and '.join(given) or 'none'})")
    kind = given[0]
    period = args.tz_s is not None or args.te_s is not None
    if kind == "spectrum" and not period:
        raise InputError("--hs-m needs a period: --tz-s or --te-s")
    if kind != "spectrum" and period:
        raise InputError(f"--tz-s/--te-s belong to a spectrum sea (--hs-m), not a {kind}")
    if kind != "record" and args.record_column is not None:
        raise InputError("--record-column needs --elevation-record")
    if kind == "record" and args.seed is not None:
        raise InputError("--seed belongs to a spectrum or sea-area sea, not a record")
    return kind


def _sea(args: argparse.Namespace, kind: str) -> tuple[dict[str, Any], dict[str, Any]]:
    """Keyword arguments of :func:`sea_run` for the sea and the attributes it adds."""
    import numpy as np

    from ..excitation.elevation_record import load_elevation_record
    from ..harvest.matrix import sea_state_density
    from ..waves.sea_areas import sea_area
    from ..waves.steepness import check_sea_state

    if kind == "record":
        rec = load_elevation_record(args.elevation_record, column=args.record_column,
                                    frame=args.record_frame)
        return {"record": rec}, {"record_column": args.record_column or "",
                                 "record_frame": args.record_frame}
    seed = 0 if args.seed is None else args.seed
    if kind == "sea area":
        a = sea_area(args.sea_area)
        r = args.length_ratio
        hs, period, pk = a.hs / r, a.tz / math.sqrt(r), "tz"
        extra = {"sea_area": int(args.sea_area), "length_ratio": r}
        what = f"--sea-area {args.sea_area}"
    else:
        pk = "tz" if args.tz_s is not None else "te"
        hs, period = args.hs_m, getattr(args, f"{pk}_s")
        extra = {}
        what = f"--hs-m {hs:g} with --{pk}-s {period:g}"
    _, spec = sea_state_density(np.ones(1), hs, period, period_kind=pk,
                                spectrum=args.spectrum)
    check_sea_state(spec, what=what)
    return ({"spectrum": spec, "seed": seed},
            extra | {f"{pk}_s": float(period), "spectrum_shape": args.spectrum})


def run(args: argparse.Namespace) -> int:
    from ..files import atomic_savefig
    from ..runner.netcdf import save_netcdf
    from ._notice import note

    if args.write_example_record is not None:
        target = check_out_file(args.write_example_record, "--write-example-record", (".csv",))
        path, hs = write_example_record(target)
        e = EXAMPLE_RECORD
        print(f"wrote {path}: {e['duration_s']:g} s at {e['dt_s']:g} s of a seeded "
              f"Bretschneider sea (Hs {e['hs_m']:g} m, Tz {e['tz_s']:g} s; measured Hs "
              f"{hs:.4f} m); columns 'time [s]', 'eta [m]'")
        return 0

    kind = _sea_kind(args)
    model, params = _model_and_set(args)
    h = float(args.wave_heading_deg)  # checked by check_args
    out = check_out_dir(args.out)
    sea, extra = args.sea if hasattr(args, "sea") else _sea(args, kind)  # read by check
    duration = args.duration_s if args.duration_s is not None else (
        None if kind == "record" else 60.0)
    speed, dofs, restoring = getattr(args, "underway", None) or uw.check_underway(
        args, models=[model], six_dof=False, length_ratio=_speed_ratio(args, kind))
    hydro = hydro_from_args(args, [h], None, speed=speed)[0]
    run_kw: dict[str, Any] = {}
    if speed:  # the Cummins memory with the forward-speed terms (docs/under_way.md)
        from ..simulation.memory_underway import underway_memory

        run_kw["memory"] = underway_memory(
            hydro, viscous_damping=[0.0, float(hydro.damping[0, 1, 1]), 0.0])
    from ._progress import Status

    status = Status("sea-simulate", enabled=not args.no_progress)
    status(f"{model} in a {kind} sea, {hydro.source} hydrodynamics")
    from ..harvest.sea_pivot import pivot_sea_run
    from ..harvest.sea_run import sea_run

    dt, substeps = opt.irregular_step(args)
    runner = pivot_sea_run if args.model_kind == "base" else sea_run
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        ds = runner(model, hydro, heading_deg=h, transient_s=args.transient_s, dt_s=dt,
                    substeps=substeps, coulomb=args.coulomb, parameters=params,
                    duration_s=duration, scheme=args.scheme, **sea, **run_kw)
    status.done("simulated")
    ds.attrs.update(extra | uw.underway_attrs(speed, dofs, restoring))
    if speed and (kind != "record" or args.record_frame == "fixed"):
        _eta_at_ship(ds, sea, h, speed)
    notes = list(dict.fromkeys(" ".join(str(w.message).split()) for w in caught))
    outside = float(ds.attrs.get("variance_outside", 0.0))
    if outside > 0.01:
        notes.append(f"{100 * outside:.1f} % of the wave variance lies outside the "
                     f"hydrodynamic data range and drives no forces")
    trusted = bool(ds.attrs["trusted"])
    files: list[str] = []
    if out is not None:
        make_dir(out)
        nc = out / f"sea_simulate_{ds.attrs['model']}.nc"
        files.append(str(save_netcdf(ds, nc)))
        if not args.no_plots:
            import matplotlib

            matplotlib.use("Agg")  # the CLI edge chooses the backend, never the library
            import matplotlib.pyplot as plt

            from ..harvest.plots import plot_sea_run

            fig = plot_sea_run(ds)
            png = atomic_savefig(fig, nc.with_suffix(".png"), format="png", dpi=120)
            plt.close(fig)
            files.append(str(png))
    for n in notes:
        note("gimbalsym sea-simulate", n)
    doc = _summary(ds, notes, files)
    if args.json:
        print(dumps(doc))
    else:
        _print_text(doc)
    if not trusted:
        print(f"gimbalsym sea-simulate: {ds.attrs['trust_reason']}", file=sys.stderr)
        return EXIT_UNTRUSTED
    return 0


def _eta_at_ship(ds: Any, sea: dict[str, Any], heading: float, speed: float) -> None:
    """Under way: ``eta`` is the elevation the ship meets (the sea, or a fixed-point
    record, encountered along its track), not the one at the fixed point."""
    from ..excitation.record_underway import elevation_at_ship, record_components
    from ..harvest.timedomain import sea_of_cell

    t = ds["time"].values
    if "record" in sea:
        comps = record_components(sea["record"])
        t = t + float(ds.attrs["record_offset_s"]) - float(sea["record"].t[0])
    else:
        comps = sea_of_cell(sea["spectrum"], float(ds.attrs["duration_s"]), seed=sea["seed"])
    ds["eta"] = ("time", elevation_at_ship(comps, t, heading_deg=heading, speed=speed),
                 {"units": "m", "long_name": "wave elevation met at the moving ship's "
                                             "origin"})


def _summary(ds: Any, notes: list[str], files: list[str]) -> dict[str, Any]:
    """The unit-suffixed JSON document of a run."""
    a = ds.attrs
    doc: dict[str, Any] = {"model": a["model"], "hydro_source": a["hydro_source"],
                           "sea": a["sea"], "wave_heading_deg": float(a["heading_deg"])}
    for k in ("model_reference", "coupling"):
        if k in a:
            doc[k] = str(a[k])
    for k in ("hs_m", "tz_s", "te_s", "seed", "sea_area", "length_ratio", "record",
              "record_column", "record_frame", "components", "record_offset_s",
              "spectrum_shape", "speed_m_s", "dofs", "restoring"):
        if k in a:
            doc[k] = a[k].item() if hasattr(a[k], "item") else a[k]
    doc |= {"duration_s": float(a["duration_s"]), "transient_s": float(a["transient_s"]),
            "dt_s": float(a["dt_s"]), "substeps": int(a["substeps"]),
            "coulomb": bool(a["coulomb"]), "scheme": str(a["scheme"]),
            "refined_fraction": float(a["refined_fraction"]),
            "mean_p_pto_w": _mean(ds, "mean_P_pto"),
            "mean_p_elec_w": _mean(ds, "mean_P_elec")}
    for var in ds.data_vars:  # the ship's motions and the model's coordinates
        if not var.startswith("rms_"):
            continue
        name, unit = var[4:], ds[var].attrs["units"]
        v = float(ds[var])
        doc[f"rms_{name}_{unit}"] = finite(v)
        if unit == "rad":
            doc[f"rms_{name}_deg"] = finite(math.degrees(v))
    doc |= {"variance_outside": float(a.get("variance_outside", 0.0)),
            "memory_order": int(a["memory_order"]),
            "memory_max_fit_error": float(a["memory_max_fit_error"]),
            "audit_closure": finite(float(a["audit_closure"])),
            "trusted": bool(a["trusted"]), "trust_reason": a["trust_reason"],
            "notes": notes, "files": files}
    return doc


def _coordinates(doc: dict[str, Any]) -> list[str]:
    """The coordinates whose RMS the document reports, in order (``rms_<q>_m``/``_rad``)."""
    out = []
    for key in doc:
        if key.startswith("rms_") and (key.endswith("_m") or key.endswith("_rad")):
            out.append(key[4:].rsplit("_", 1)[0])
    return out


def _mean(ds: Any, name: str) -> float | None:
    """A mean power [W] of the run; ``None`` for one the model has not (a user model
    without a generator has no ``P_elec``)."""
    return finite(float(ds[name])) if name in ds else None


def _print_text(doc: dict[str, Any]) -> None:
    sea = doc["sea"] if "hs_m" not in doc else (
        f"{doc['sea']} Hs {doc['hs_m']:.4g} m, "
        + (f"Tz {doc['tz_s']:.4g} s" if "tz_s" in doc else f"Te {doc['te_s']:.4g} s")
        + f", seed {doc['seed']}")
    if "record" in doc:
        sea = f"elevation record {doc['record']}"
    print(f"{doc['model']} ({doc['hydro_source']}), heading {doc['wave_heading_deg']:g} deg, "
          f"{sea}: {doc['duration_s']:g} s after a {doc['transient_s']:g} s transient "
          f"({doc['scheme']} {doc['dt_s']:g} s x {doc['substeps']})")
    powers = [f"mean {k} {doc[f'mean_{k.lower()}_w']:.6g} W" for k in ("P_pto", "P_elec")
              if doc[f"mean_{k.lower()}_w"] is not None]
    print(f"  {', '.join(powers) or 'no PTO power'}")
    hull = {"z_s": "heave", "phi_s": "roll", "theta_s": "pitch"}
    rms = [f"{hull.get(q, q)} {doc[f'rms_{q}_m']:.4g} m" if f"rms_{q}_m" in doc else
           f"{hull.get(q, q)} {doc[f'rms_{q}_deg']:.4g} deg" for q in _coordinates(doc)]
    print(f"  RMS {', '.join(rms)}")
    audit = ("" if doc["audit_closure"] is None
             else f" (energy audit closes to {doc['audit_closure']:.2g})")
    print(f"  run {'trusted' if doc['trusted'] else 'NOT trusted'}: {doc['trust_reason']}"
          f"{audit}")
    for f in doc["files"]:
        print(f"  wrote {f}")
