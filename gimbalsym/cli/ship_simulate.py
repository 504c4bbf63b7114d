"""``gimbalsym ship-simulate``: one Chapter 6 case (ship + pendulum in one regular wave).

Examples::

    gimbalsym ship-simulate --model ship_full_gimbal --config pto --freq-hz 0.9 \
        --wave-heading-deg 165 --json
    gimbalsym ship-simulate --model ship_gimbal_2dof --config pto_thesis --freq-hz 0.9 \
        --wave-heading-deg 150 --out results
    gimbalsym ship-simulate --model gimbal_2dof --config free --freq-hz 0.6   # one-way
    gimbalsym ship-simulate --model my_ship.py:define --config free --freq-hz 0.8  # your own
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Any

from ..dofs import HULL_COORDINATES
from ..errors import IntegrationError
from . import _ship_options as opt
from . import _ship_underway as uw
from ._ship_options import CONFIGURATIONS, MODELS


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "ship-simulate",
        help="one ship-coupled case (Chapter 6): model, configuration, wave",
        description=(
            "Simulate a ship with its gimballed pendulum in one regular wave (thesis "
            "Section 6.2.4 settings by default: zeta_a = 0.035 m, 60 s, the last 30 s as "
            "steady state) and report the ship's transfer functions, the pendulum RMS, the "
            "mean generated power (P_elec of the connected generator, or the thesis's "
            "eq 5.18-5.19 reading P_thesis) and the energy audit. Models: "
            f"{', '.join(MODELS)} (the last two one-way, driven by the bare hull's RAO). "
            f"Configurations: {', '.join(CONFIGURATIONS)}. A user model "
            "(path/to/file.py:FUNCTION) composed on the catalogue ship (docs/composition.md) "
            "runs two-way in the configurations free and locked. Exit 1 when a run diverged "
            "or an energy-consistent model's audit does not close."),
    )
    parser.add_argument("--model", required=True, metavar="MODEL",
                        help=f"one of {', '.join(MODELS)}, or a user model "
                             "path/to/file.py:FUNCTION composed on the catalogue ship")
    parser.add_argument("--config", required=True, metavar="NAME",
                        help=f"one of {', '.join(CONFIGURATIONS)}")
    parser.add_argument("--freq-hz", dest="freq_hz", type=float, required=True, metavar="F",
                        help="wave frequency [Hz] (inside the hydrodynamic data, 0.5-1.2 Hz)")
    parser.add_argument("--wave-heading-deg", dest="wave_heading_deg", type=float,
                        default=180.0, metavar="H",
                        help="ship heading relative to the waves [deg], [0, 360) (180 = head "
                             "seas, 0 following; default 180; headings outside the thesis's "
                             "150-180 are solved for)")
    parser.add_argument("--out", default=None, metavar="DIR",
                        help="write the run (measures + time histories, netCDF) into DIR "
                             "(nothing is written without it)")
    opt.add_common(parser)
    uw.add_underway(parser, six_dof=True)
    parser.set_defaults(handler=run, check=check,
                        user_models="lenient")
    return parser


def check(args: argparse.Namespace) -> None:
    """``ship-simulate``'s cross-option rules (:func:`._ship_options.check_runs`)."""
    from ..simulation.ship_configs import check_combination

    under = uw.check_underway(args, models=[args.model])
    model = uw.campaign_model(args.model, under[1])
    check_combination(model, args.config)
    uw.check_encounter(args, speed=under[0], frequencies_hz=[args.freq_hz],
                       headings_deg=[args.wave_heading_deg], window_s=args.window_s)
    opt.check_runs(args, pairs=[(model, args.config)], frequencies=[args.freq_hz],
                   headings=[args.wave_heading_deg], underway=under)


def summary(ds: Any) -> dict[str, Any]:
    """Unit-suffixed JSON document of a one-point Chapter 6 dataset."""
    point = ds.isel(frequency=0, heading=0)
    doc: dict[str, Any] = {
        "model": ds.attrs["model"], "config": ds.attrs["config"],
        "coupling": ds.attrs["coupling"], "pto_reading": ds.attrs["pto_reading"],
        "hydro_source": ds.attrs["hydro_source"], "freq_hz": float(point["frequency"]),
        "wave_heading_deg": float(point["heading"]), "integrator": ds.attrs["integrator"],
        "speed_m_s": float(ds.attrs.get("speed_m_s", 0.0)),
        "dofs": ds.attrs.get("dofs", "heave,roll,pitch"),
        "restoring": ds.attrs.get("restoring", "tow-post")}
    if doc["speed_m_s"]:  # the wave is met at the encounter frequency
        doc["omega_e_rad_s"] = float(ds.attrs["omega_e_rad_s"])
    measures = {}
    for name, var in point.data_vars.items():
        if var.ndim:
            continue
        measures[opt.json_key(name, var.attrs.get("units", ""))] = float(var)
        if name.startswith("rms_") and var.attrs.get("units") == "rad":
            measures[f"{name[4:]}_rms_deg"] = math.degrees(float(var))
    doc["measures"] = measures
    return doc


def _trusted(ds: Any) -> str:
    from ..numeric.loader import load_model

    if "diverged" in ds and float(ds["diverged"].max()) > 0:
        bad = ds["diverged"].where(ds["diverged"] > 0, drop=True)
        where = ", ".join(f"{float(f):g} Hz/{float(h):g} deg" for f in bad["frequency"]
                          for h in bad["heading"] if float(ds["diverged"].sel(
                              frequency=f, heading=h)) > 0)
        return f"diverged at {where} (non-finite state; see the dataset's 'diverged')"
    from ..simulation.trust import ACCURACY_TOLERANCE

    if "accuracy_estimate" in ds:  # sampled runs of a model without an energy audit
        est = float(ds["accuracy_estimate"].fillna(0.0).max())
        if not est <= ACCURACY_TOLERANCE:
            return (f"estimated RK4 error {est:.3g} > {ACCURACY_TOLERANCE:g} (step doubling "
                    "of the RMS and mean powers; no energy audit for this model): use more "
                    "--substeps or a smaller --dt-s")
    closure = float(ds["energy_closure"].max()) if "energy_closure" in ds else 0.0
    if (ds.attrs.get("coupling") != "two-way"
            or not load_model(ds.attrs["catalogue"]).metadata.single_lagrangian):
        # no energy theorem (thesis-type equations, or one-way pivot channels with the
        # tilted gravity of eqs 6.8/6.11): the residual is physics, not integration error
        return ""
    if not closure <= opt.TRUST_CLOSURE:
        return (f"energy audit does not close: relative residual {closure:.3g} > "
                f"{opt.TRUST_CLOSURE:g} (use more --substeps)")
    return ""


def run(args: argparse.Namespace) -> int:
    from ..runner.netcdf import save_netcdf
    from ..simulation.ship_campaign import run_ship_campaign
    from ..simulation.ship_configs import run_spec

    under = uw.check_underway(args, models=[args.model])
    model = uw.campaign_model(args.model, under[1])
    spec = run_spec(model, args.config)
    s = opt.settings_from(args, frequencies=[args.freq_hz], headings=[args.wave_heading_deg],
                          underway=under)
    overrides = opt.overrides_for(args, model)
    out = None
    if args.out is not None:
        out = Path(args.out)
        try:
            out.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            return opt.environment_error("ship-simulate", exc)
    from ._progress import Status

    status = Status("ship-simulate", enabled=not args.no_progress)
    # the first run of a model also builds (or loads) its compiled functions
    status(f"simulating {args.duration_s:g} s of {spec.model} {args.config} at "
           f"{args.freq_hz:g} Hz, wave heading {args.wave_heading_deg:g} deg, speed "
           f"{s.speed:g} m/s")
    try:
        ds = run_ship_campaign(model, args.config, settings=s, progress=False,
                               parameters=overrides, histories=out is not None)
    except IntegrationError as exc:
        print(f"gimbalsym ship-simulate: error: {' '.join(str(exc).split())}", file=sys.stderr)
        return opt.EXIT_UNTRUSTED
    status.done("simulated")
    ds.attrs.update(uw.underway_attrs(*under))
    if s.speed:
        from ..simulation.ship_settings import encounter_omegas

        ds.attrs["omega_e_rad_s"] = float(encounter_omegas(s)[0])
    doc = summary(ds)
    if out is not None:
        at = "" if s.speed == 0.0 else f"_{s.speed:g}m_s"
        name = (f"ship_simulate_{spec.model}_{args.config}_{args.freq_hz:g}Hz_"
                f"{args.wave_heading_deg:g}deg{at}.nc")
        try:
            doc["written"] = [str(save_netcdf(ds, out / name))]
        except OSError as exc:
            return opt.environment_error("ship-simulate", exc)
    problem = _trusted(ds)
    doc["trusted"] = not problem
    if args.json:
        print(opt.dumps(doc))
    else:
        _print_text(doc, s.wave_amplitude)
    if problem:
        print(f"gimbalsym ship-simulate: {problem}", file=sys.stderr)
        return opt.EXIT_UNTRUSTED
    return 0


def _print_text(doc: dict[str, Any], zeta: float) -> None:
    m = doc["measures"]
    print(f"{doc['model']} {doc['config']} ({doc['coupling']}, {doc['hydro_source']}): "
          f"{doc['freq_hz']:g} Hz, wave heading {doc['wave_heading_deg']:g} deg, "
          f"zeta_a = {zeta:g} m")
    met = (f", met at omega_e = {doc['omega_e_rad_s']:.4g} rad/s" if doc["speed_m_s"]
           else "")
    print(f"  speed {doc['speed_m_s']:g} m/s{met}; DOFs {doc['dofs']}, restoring "
          f"{doc['restoring']}")
    if "tf_heave_m_per_m" not in m:
        print("  diverged: no measures")
        return
    print(f"  transfer functions: heave {m['tf_heave_m_per_m']:.4f} m/m, pitch "
          f"{m['tf_pitch']:.4f}, roll {m['tf_roll']:.4f}")
    for key in m:  # the harvesters' coordinates (the thesis's theta_p, phi_p; a user's own)
        if key.endswith("_rms_deg") and key[:-8] not in HULL_COORDINATES:
            print(f"  {key[:-8]} RMS {m[key]:.3f} deg")
    reading = doc["pto_reading"]
    powers = ("mean_P_pto_w", "mean_P_elec_w") if reading == "model" else \
        ("mean_P_elec_w", "mean_P_thesis_w")
    for k in powers:
        if k in m and reading != "none":
            print(f"  {k[:-2]} {m[k]:.6g} W")
    print(f"  energy audit: wave work {m['wave_work_j']:.6g} J, residual "
          f"{m['energy_residual_j']:.3g} J (relative {m['energy_closure']:.3g})")
