"""``gimbalsym sweep``: run a Table 5.2 case over frequency x base angle and plot it.

Examples::

    gimbalsym sweep --case B3 --model full_gimbal --out results
    gimbalsym sweep --case A1 --model driven_pendulum --duration-s 40 --no-plots
    gimbalsym sweep --case A3 --model gimbal_2dof --freq-hz 0.8 0.9 --base-angle-deg 0 45
    gimbalsym sweep --case B3 --model full_gimbal --pto-mode thesis   # as the thesis did
    gimbalsym sweep --model harvester.py:define --freq-hz 0.7 0.8 --out results  # your own
"""

from __future__ import annotations

import argparse
import shlex
import sys
from typing import Any

from ..errors import InputError
from . import _interrupt
from . import _options as opt
from ._io import check_out_dir, prefetch, print_json


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register the ``sweep`` sub-command on an argparse sub-parsers object."""
    parser = subparsers.add_parser(
        "sweep",
        help="run a Table 5.2 case (A1-B3) over frequency x base angle, write netCDF + plots",
        description=(
            "Simulate one case of the thesis's experiment matrix (Table 5.2) on one model "
            "over the excitation frequencies and base-motion angles, write the steady-state "
            "measures (RMS and mean power of the last 30 s) and the time histories to "
            "<out>/<case>_<model>.nc and plot them like Figures 5.17-5.37 (RMS), 5.43-5.45 "
            "(mean power) and a time history. An interrupted sweep leaves no partial files "
            "and resumes from the finished frequencies. --pto-mode thesis runs the B cases "
            "as the thesis did (with-PTO Coulomb friction only, generator torque not fed "
            "back, power (k_e N qd)^2/R_t computed afterwards, eqs 5.18-5.19) and writes "
            "<out>/<case>_<model>_thesis.nc. A user model (--model path/to/file.py:FUNCTION "
            "or an entry point) takes no --case: it is swept as it is defined, its roles "
            "naming its coordinates, PTO joints and base motions, into "
            "<out>/user_<its name>.nc."
        ),
    )
    parser.add_argument("--case", default=None, metavar="NAME",
                        help="Table 5.2 case of a catalogue model: A1, A2, A3, B1, B2 or B3 "
                             "(none for a user model)")
    opt.add_model(parser, user=True)
    opt.add_out(parser, what="output directory of the netCDF, the plots and the resumable "
                              "parts")
    opt.add_duration(parser)
    opt.add_dt(parser)
    opt.add_substeps(parser)
    opt.add_amplitude(parser)
    opt.add_freq(parser, many=True, note="default: Table 5.2")
    opt.add_base_angle(parser, many=True)
    parser.add_argument("--history", type=float, nargs=2, default=None,
                        metavar=("F_HZ", "A_DEG"),
                        help="(frequency [Hz], base angle [deg]) of the time-history plot, "
                             "one of the swept pairs (default 0.9 45, or the middle of the "
                             "grid)")
    parser.add_argument("--pto-mode", choices=("connected", "thesis"), default="connected",
                        help="B cases: 'connected' = generators shorted through R_t act back "
                             "on the pendulum (default, energy-consistent); 'thesis' = "
                             "Coulomb friction only, post-hoc power P = V^2/R_t")
    opt.add_set(parser)
    opt.add_allow_large(parser)
    opt.add_threads(parser)
    parser.add_argument("--no-plots", action="store_true", help="do not write PNG plots")
    opt.add_progress(parser)
    opt.add_json(parser)
    opt.add_executor_options(parser)
    parser.set_defaults(handler=lambda a: opt.run_guarded(run, a))
    return parser


def _print_grid(ds, var: str, title: str, scale) -> None:
    """A frequency x base-angle table of one steady-state measure."""
    import numpy as np

    angles = [float(h) for h in ds["heading"].values]
    print(f"\n  {title}")
    print("  f [Hz]" + "".join(f"{f'mu={h:g}':>10}" for h in angles))
    values = scale(ds[var].values)
    values = np.where(np.abs(values) > 1e-9 * np.abs(values).max(), values, 0.0)  # round-off
    for i, f in enumerate(ds["frequency"].values):
        print(f"  {float(f):6.3g}" + "".join(f"{v:10.4g}" for v in values[i]))
    print()


def resonance_note(case: str, model: str, pto_mode: str, out: str | None = None
                   ) -> str | None:
    """One line explaining the missing resonance of the connected B cases, or ``None``."""
    if not case.startswith("B") or pto_mode != "connected":
        return None
    from ..simulation.plots import RMS_FIGURES

    fig = RMS_FIGURES[case]
    return (f"note: with the generators connected (default) their back-EMF damps the pendulum "
            f"(damping ratio ~0.6), so there is no resonance peak; the thesis's Fig. {fig} "
            f"(peak near 0.9 Hz) left it out: gimbalsym sweep --case {case} --model {model} "
            f"--pto-mode thesis" + ("" if out is None else f" --out {shlex.quote(out)}"))


def _settings(args: argparse.Namespace, cp) -> Any:
    kw: dict[str, Any] = {"amplitude": args.amplitude_m, "duration": args.duration_s,
                          "n_threads": args.threads, "pto_mode": args.pto_mode}
    if args.dt_s is not None:
        kw["dt"] = args.dt_s
    if args.substeps is not None:
        kw["substeps"] = opt.check_substeps(args.substeps)
        kw["refine"] = 0  # the step as chosen: a failing run is marked, not refined
    freqs = opt.check_values("--freq-hz", args.freq_hz, "Hz", lower=0.0,
                             lower_inclusive=False)
    angles = opt.check_angles("--base-angle-deg", args.base_angle_deg)
    if freqs:
        kw["frequencies_hz"] = freqs
    if angles:
        kw["headings_deg"] = angles
    opt.check_threads(args.threads)
    return cp.CampaignSettings(**kw)


def _history(args: argparse.Namespace, s) -> tuple[float, float]:
    """The swept (frequency, angle) pair of the time-history plot."""
    freqs, angles = s.frequencies_hz, s.headings_deg
    if args.history is None:
        f = 0.9 if 0.9 in freqs else freqs[len(freqs) // 2]
        a = 45.0 if 45.0 in angles else angles[len(angles) // 2]
        return f, a
    f, a = (float(v) for v in args.history)
    if f not in freqs or a not in angles:
        raise InputError(f"--history {f:g} {a:g} is not a swept pair; frequencies "
                         f"{', '.join(f'{x:g}' for x in freqs)} Hz, base angles "
                         f"{', '.join(f'{x:g}' for x in angles)} deg")
    return f, a


def one_dof_references(out, case, ds, pto_mode: str, overrides) -> dict[str, Any]:
    """The locked-case campaigns (B1/B2 for B3, A1/A2 for A3) already in ``out``.

    ``gimbalsym sweep --case B1 --model driven_pendulum --out DIR`` (and B2) or
    ``gimbalsym compare --case B3 --out DIR`` write them; the power figure compares them
    with the coupled runs at the same base angle (Figs 5.43-5.45).  Only campaigns of the
    same settings (:func:`~gimbalsym.simulation.plots.matching_reference`) and no ``--set``
    are used; nothing is run.
    """
    from ..runner.netcdf import load_netcdf
    from ..simulation.campaign import result_path
    from ..simulation.plots import matching_reference

    if out is None or case.locked is not None or case.user or overrides:
        return {}
    found = {}
    for c, n in (("theta_p", "1"), ("phi_p", "2")):
        path = result_path(out, f"{case.name[0]}{n}", "driven_pendulum", pto_mode)
        if path.is_file():
            try:
                ref = load_netcdf(path)
            except (OSError, ValueError):
                continue  # an unreadable file is not a reference
            if matching_reference(ds, ref) and f"rms_{c}" in ref:
                found[c] = ref
    return found


def run(args: argparse.Namespace) -> int:

    import numpy as np

    from ..runner.campaign_engine import finished_parts
    from ..simulation import campaign as cp
    # every check before any work: case, model, settings, overrides, output, work
    case = cp.sweep_case(args.case, args.model)
    model = args.model
    settings = _settings(args, cp)
    history = _history(args, settings)
    system, base = cp.case_system(case, model, pto_mode=args.pto_mode)
    overrides = opt.parse_set(args.set)
    params = opt.check_set(system.model, overrides, base)
    # one frequency's runs are integrated (and held in memory) together
    samples = len(settings.headings_deg) * settings.duration / settings.dt
    opt.check_work(len(settings.frequencies_hz) * samples * settings.substeps, samples,
                   allow=args.allow_large_runs)
    out = check_out_dir(args.out)
    path = None if out is None else cp.result_path(out, case, model, args.pto_mode)
    if path is not None:
        # the parts of these very settings (others are recomputed, not resumed)
        done, parts = finished_parts(cp.campaign_of(case, model, settings, params, system),
                                     path)
        if done:
            print(f"resuming the sweep: {done} finished frequencies found in {parts}",
                  file=sys.stderr)

    if path is not None and not args.no_plots:
        prefetch(("gimbalsym.simulation.plots",))  # imported while the runs integrate
    label = cp.model_label(model)
    ds = cp.run_campaign(case, model, settings=settings, out_dir=out,
                         progress=not args.no_progress, on_block=_interrupt.check,
                         limits=opt.work_limits(args.allow_large_runs),
                         executor=opt.executor_from_args(args),
                         **({"parameters": overrides} if overrides else {}))
    from ..simulation import plots

    power = "thesis" if args.pto_mode == "thesis" else \
        "pto" if case.user and "mean_P_elec" not in ds else "elec"
    files = [] if path is None else [str(path)]
    refs: dict[str, Any] = {}
    if path is not None and not args.no_plots:
        stem = path.with_suffix("")
        files.append(str(plots.plot_rms(ds, f"{stem}_rms.png")))
        if case.pto:
            refs = one_dof_references(out, case, ds, args.pto_mode, overrides)
            # a user model: a panel per swept angle (the thesis's are mu = 30, 45, 60)
            angles = {"headings": [float(h) for h in ds["heading"].values]} if case.user \
                else {}
            files.append(str(plots.plot_power(ds, f"{stem}_power.png", kind=power,
                                              one_dof=refs, **angles)))
        files.append(str(plots.plot_history(ds, f"{stem}_history.png",
                                            frequency_hz=history[0], heading_deg=history[1])))
    worst = float(ds["energy_closure"].max())
    summary: dict[str, Any] = {
        "case": case.name, "model": label, "model_reference": model,
        "runs": int(ds.sizes["frequency"] * ds.sizes["heading"]),
        "pto_mode": args.pto_mode, "parameters_set": overrides, "files": files,
        "max_energy_closure": worst}
    for c in ds.attrs["free"].split(","):
        r = ds[f"rms_{c}"]
        idx = np.unravel_index(int(np.argmax(r.values)), r.shape)
        summary[f"max_rms_{c}_deg"] = float(np.degrees(r.max()))
        summary[f"max_rms_{c}_at"] = {"freq_hz": float(ds["frequency"][idx[0]]),
                                      "base_angle_deg": float(ds["heading"][idx[1]])}
        if case.pto and f"mean_P_{power}_{c}" in ds:
            pw = ds[f"mean_P_{power}_{c}"]
            idx = np.unravel_index(int(np.argmax(pw.values)), pw.shape)
            summary[f"max_mean_P_{power}_{c}_w"] = float(pw.max())
            summary[f"max_mean_P_{power}_{c}_at"] = {
                "freq_hz": float(ds["frequency"][idx[0]]),
                "base_angle_deg": float(ds["heading"][idx[1]])}
    note = None if case.user else resonance_note(case.name, model, args.pto_mode, args.out)
    summary["note"] = note
    summary["one_dof_references"] = sorted(str(r.attrs.get("case", "")) for r in refs.values())
    n_bad = int(ds.attrs.get("n_untrusted", 0))
    summary["untrusted_runs"] = n_bad
    summary["trust_summary"] = ds.attrs.get("trust_summary", "")
    status = 0 if n_bad == 0 else 1  # exit 1: some runs cannot be trusted (docs/cli.md)
    if args.json:
        print_json(summary)
        return status
    mode = f", PTO mode {args.pto_mode}" if case.pto else ""
    print(f"{case.description} on {label}{mode if not case.user else ''}: "
          f"{summary['runs']} runs")
    for c in ds.attrs["free"].split(","):
        fig = plots.RMS_FIGURES.get(case.name)
        _print_grid(ds, f"rms_{c}", f"RMS {c} [deg] (steady state"
                    + (f"; cf. thesis Fig. {fig})" if fig else ")"), np.degrees)
    if case.pto:
        _print_grid(ds, f"mean_P_{power}", f"mean P_{power}, all joints [mW]",
                    lambda v: 1e3 * v)
    for c in ds.attrs["free"].split(","):
        at = summary[f"max_rms_{c}_at"]
        print(f"  max RMS {c}: {summary[f'max_rms_{c}_deg']:.3f} deg at "
              f"{at['freq_hz']:g} Hz, mu = {at['base_angle_deg']:g} deg")
        if f"max_mean_P_{power}_{c}_at" in summary:
            at = summary[f"max_mean_P_{power}_{c}_at"]
            print(f"  max mean P_{power} {c}: "
                  f"{1e3 * summary[f'max_mean_P_{power}_{c}_w']:.4g} mW at "
                  f"{at['freq_hz']:g} Hz, mu = {at['base_angle_deg']:g} deg")
    print(f"  energy audit: max relative residual {worst:.2e}"
          + ("" if model != "gimbal_2dof" else " (gimbal_2dof has no energy theorem)"))
    if note:
        print(f"  {note}")
    if case.pto and case.locked is None and not case.user and path is not None \
            and not args.no_plots:
        p = case.name[0]
        print("  1-DOF powers in the power figure: " + "; ".join(
            f"{c}: case {refs[c].attrs.get('case')} at the same base angle" if c in refs
            else f"{c}: the run at mu = {a:g} deg (same-mu 1-DOF: `gimbalsym sweep --case "
                 f"{p}{n} --model driven_pendulum --out {shlex.quote(args.out)}` first)"
            for c, a, n in (("theta_p", 0, 1), ("phi_p", 90, 2))))
    for f in files:
        print(f"  wrote {f}")
    if path is None:
        print("  nothing written (no --out given)")
    if n_bad:
        print(f"gimbalsym sweep: {n_bad} run(s) cannot be trusted: {summary['trust_summary']}",
              file=sys.stderr)
    return status
