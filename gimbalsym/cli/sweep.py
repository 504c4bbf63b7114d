"""``gimbalsym sweep``: run a Table 5.2 case over frequency x heading and plot it.

Examples::

    gimbalsym sweep --case B3 --model full_gimbal --out results
    gimbalsym sweep --case A1 --model driven_pendulum --duration 40 --no-plots
    gimbalsym sweep --case A3 --model gimbal_2dof --freq 0.8 0.9 --heading 0 45
    gimbalsym sweep --case B1 --model full_gimbal --pto-mode thesis   # as the thesis did
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register the ``sweep`` sub-command on an argparse sub-parsers object."""
    parser = subparsers.add_parser(
        "sweep",
        help="run a Table 5.2 case (A1-B3) over frequency x heading, write netCDF + plots",
        description=(
            "Simulate one case of the thesis's experiment matrix (Table 5.2) on one model "
            "over the excitation frequencies and heading angles, write the steady-state "
            "measures (RMS and mean power of the last 30 s) and the time histories to "
            "<out>/<case>_<model>.nc and plot them like Figures 5.17/5.25 (RMS), 5.43-5.45 "
            "(mean power) and a time history. An interrupted sweep leaves no partial files "
            "and resumes from the finished frequencies. --pto-mode thesis runs the B cases "
            "as the thesis did (with-PTO Coulomb friction only, generator torque not fed "
            "back, power (k_e N qd)^2/R_t computed afterwards, eqs 5.18-5.19) and writes "
            "<out>/<case>_<model>_thesis.nc."
        ),
    )
    parser.add_argument("--case", required=True, metavar="CASE", help="A1, A2, A3, B1, B2 or B3")
    parser.add_argument("--model", required=True, metavar="MODEL",
                        help="gimbal_2dof, full_gimbal or driven_pendulum (locked cases)")
    parser.add_argument("--out", type=Path, default=Path("results"), metavar="DIR",
                        help="output directory (default: results)")
    parser.add_argument("--duration", type=float, default=60.0, metavar="S",
                        help="simulated time per run [s] (default 60; >= 30 s window)")
    parser.add_argument("--dt", type=float, default=None, metavar="S",
                        help="output step [s] (default 0.01, the thesis's step)")
    parser.add_argument("--substeps", type=int, default=None, metavar="N",
                        help="RK4 steps per output step (default: converged, 10; 1 = thesis)")
    parser.add_argument("--amplitude", type=float, default=0.01, metavar="M",
                        help="base amplitude X_o [m] (default 0.01)")
    parser.add_argument("--freq", type=float, nargs="+", default=None, metavar="HZ",
                        help="frequencies [Hz] (default: Table 5.2)")
    parser.add_argument("--heading", type=float, nargs="+", default=None, metavar="DEG",
                        help="headings [deg] (default: Table 5.2)")
    parser.add_argument("--history", type=float, nargs=2, default=(0.9, 45.0),
                        metavar=("HZ", "DEG"),
                        help="(frequency, heading) of the time-history plot (default 0.9 45)")
    parser.add_argument("--pto-mode", choices=("connected", "thesis"), default="connected",
                        help="B cases: 'connected' = generators shorted through R_t act back "
                             "on the pendulum (default, energy-consistent); 'thesis' = "
                             "Coulomb friction only, post-hoc power P = V^2/R_t")
    parser.add_argument("--threads", type=int, default=2, help="threads (default 2)")
    parser.add_argument("--no-plots", action="store_true", help="do not write PNG plots")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--json", action="store_true", help="print a JSON summary")
    from .power_matrix import add_executor_options, run_guarded

    add_executor_options(parser)
    parser.set_defaults(handler=lambda a: run_guarded(run, a))
    return parser


def _print_grid(ds, var: str, title: str, scale) -> None:
    """A frequency x heading table of one steady-state measure."""
    import numpy as np

    headings = [float(h) for h in ds["heading"].values]
    print(f"\n  {title}")
    print("  f [Hz]" + "".join(f"{f'mu={h:g}':>10}" for h in headings))
    values = scale(ds[var].values)
    values = np.where(np.abs(values) > 1e-9 * np.abs(values).max(), values, 0.0)  # round-off
    for i, f in enumerate(ds["frequency"].values):
        print(f"  {float(f):6.3g}" + "".join(f"{v:10.4g}" for v in values[i]))
    print()


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from ..simulation import campaign as cp
    from ..simulation import plots

    case = cp.get_case(args.case)
    model = cp.check_model_name(args.model)
    kw: dict[str, Any] = {"amplitude": args.amplitude, "duration": args.duration,
                          "n_threads": args.threads, "pto_mode": args.pto_mode}
    if args.dt is not None:
        kw["dt"] = args.dt
    if args.substeps is not None:
        kw["substeps"] = args.substeps
    if args.freq:
        kw["frequencies_hz"] = tuple(args.freq)
    if args.heading:
        kw["headings_deg"] = tuple(args.heading)
    settings = cp.CampaignSettings(**kw)
    # validate the case/model pair before any work
    cp.case_system(case, model, pto_mode=args.pto_mode)
    from .power_matrix import executor_from_args

    ds = cp.run_campaign(case, model, settings=settings, out_dir=args.out,
                         progress=not args.no_progress, executor=executor_from_args(args))
    path = cp.result_path(args.out, case.name, model, args.pto_mode)
    power = "thesis" if args.pto_mode == "thesis" else "elec"
    files = [str(path)]
    if not args.no_plots:
        stem = path.with_suffix("")
        files.append(str(plots.plot_rms(ds, f"{stem}_rms.png")))
        if case.pto:
            files.append(str(plots.plot_power(ds, f"{stem}_power.png", kind=power)))
        files.append(str(plots.plot_history(ds, f"{stem}_history.png",
                                            frequency_hz=args.history[0],
                                            heading_deg=args.history[1])))
    worst = float(ds["energy_closure"].max())
    summary = {"case": case.name, "model": model, "runs": int(ds.sizes["frequency"]
                                                              * ds.sizes["heading"]),
               "pto_mode": args.pto_mode, "files": files, "max_energy_closure": worst}
    for c in ds.attrs["free"].split(","):
        r = ds[f"rms_{c}"]
        idx = np.unravel_index(int(np.argmax(r.values)), r.shape)
        summary[f"max_rms_{c}_deg"] = float(np.degrees(r.max()))
        summary[f"max_rms_{c}_at"] = {"frequency_hz": float(ds["frequency"][idx[0]]),
                                      "heading_deg": float(ds["heading"][idx[1]])}
        if case.pto:
            pw = ds[f"mean_P_{power}_{c}"]
            idx = np.unravel_index(int(np.argmax(pw.values)), pw.shape)
            summary[f"max_mean_P_{power}_{c}_W"] = float(pw.max())
            summary[f"max_mean_P_{power}_{c}_at"] = {
                "frequency_hz": float(ds["frequency"][idx[0]]),
                "heading_deg": float(ds["heading"][idx[1]])}
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        mode = f", PTO mode {args.pto_mode}" if case.pto else ""
        print(f"{case.description} on {model}{mode}: {summary['runs']} runs")
        for c in ds.attrs["free"].split(","):
            _print_grid(ds, f"rms_{c}", f"RMS {c} [deg] (last 30 s)", np.degrees)
        if case.pto:
            _print_grid(ds, f"mean_P_{power}", f"mean P_{power}, all joints [mW]",
                        lambda v: 1e3 * v)
        for c in ds.attrs["free"].split(","):
            at = summary[f"max_rms_{c}_at"]
            print(f"  max RMS {c}: {summary[f'max_rms_{c}_deg']:.3f} deg at "
                  f"{at['frequency_hz']:g} Hz, mu = {at['heading_deg']:g} deg")
            if case.pto:
                at = summary[f"max_mean_P_{power}_{c}_at"]
                print(f"  max mean P_{power} {c}: "
                      f"{1e3 * summary[f'max_mean_P_{power}_{c}_W']:.4g} mW at "
                      f"{at['frequency_hz']:g} Hz, mu = {at['heading_deg']:g} deg")
        print(f"  energy audit: max relative residual {worst:.2e}"
              + ("" if model != "gimbal_2dof" else " (gimbal_2dof has no energy theorem)"))
        for f in files:
            print(f"  wrote {f}")
    return 0
