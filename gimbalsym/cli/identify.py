"""``gimbalsym identify``: fit model parameters to measured records, with uncertainty.

Examples::

    gimbalsym identify --model simple_pendulum --data decay.csv --fit c_visc_theta_p l_p
    gimbalsym identify --model full_gimbal --data tank.nc --inputs X_p X_p_dot X_p_ddot \\
        --absent-inputs zero --fit tau_c_theta_p tau_c_phi_p --out results --json
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from ..errors import InputError
from . import _options as opt
from ._io import dumps, make_dir, print_json


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register the ``identify`` sub-command."""
    parser = subparsers.add_parser(
        "identify",
        help="fit model parameters to measured time series (confidence intervals, "
             "identifiability)",
        description=(
            "Estimate the --fit parameters (and the initial states) of a model from one or "
            "several measured records (CSV with 'name [unit]' headers, or netCDF) by "
            "multiple shooting with IPOPT; print the estimates, their 95 %% confidence "
            "intervals, the Fisher information's rank and condition and the parameter "
            "combinations the data cannot separate. Exit 1 when the fit did not converge, "
            "is not identifiable or its residuals are not white. See "
            "docs/identification.md."),
    )
    opt.add_model(parser, user=True)
    parser.add_argument("--data", nargs="+", required=True, metavar="FILE",
                        help="measured record(s): .csv or .nc (time [s] and channels named "
                             "as the model's states, outputs or inputs, with units)")
    parser.add_argument("--fit", nargs="+", required=True, metavar="NAME",
                        help="parameters to estimate (the others keep --set or defaults)")
    parser.add_argument("--inputs", nargs="+", default=[], metavar="NAME",
                        help="record channels that are measured model inputs (the "
                             "excitation)")
    parser.add_argument("--resample", default=None, metavar="DT|median",
                        help="put records with non-uniform time on a uniform grid (step "
                             "DT [s] in (0, 10], or 'median': the record's median step) by "
                             "linear interpolation; without it a non-uniform record is "
                             "refused (exit 2)")
    parser.add_argument("--absent-inputs", dest="absent_inputs", choices=("error", "zero"),
                        default="error",
                        help="model inputs not in the record: refuse (default) or hold at "
                             "zero")
    parser.add_argument("--shooting-interval", dest="shooting_interval", type=int, default=20,
                        metavar="K", help="samples per shooting interval (default 20)")
    opt.add_substeps(parser, default=2)
    opt.add_set(parser)
    opt.add_out(parser, what="directory for identify.json, the residual CSV files and "
                             "residuals.png (residuals, autocorrelation, spectra)")
    opt.add_json(parser)
    parser.set_defaults(handler=run)
    return parser


def _summary(result: Any, model: Any) -> dict[str, Any]:
    d = result.to_dict()
    for name, entry in d["parameters"].items():
        entry["unit"] = model.parameter_specs[name].unit
    return d


def _text(result: Any, model: Any) -> str:
    lines = [f"model {result.model}: {'trusted' if result.trusted else 'NOT TRUSTED'} "
             f"({result.status}, {result.iterations} iterations)"]
    for n in result.fitted:
        lo, hi = result.intervals[n]
        unit = model.parameter_specs[n].unit
        lines.append(f"  {n} = {result.estimates[n]:.6g} {unit}  95% CI [{lo:.6g}, {hi:.6g}]")
    ident = result.identifiability
    lines.append(f"  Fisher information: rank {ident.rank} of {ident.size}, condition "
                 f"{ident.condition:.3g}")
    lines += [f"  - {r}" for r in result.reasons]
    return "\n".join(lines)


#: The largest resampling step [s]: beyond it no pendulum or ship motion is resolved.
MAX_RESAMPLE_STEP_S = 10.0


def _resample_step(text: str | None) -> float | bool | None:
    """``--resample``: None (off), True (the median step) or the step [s]."""
    if text is None:
        return None
    if text.strip().lower() == "median":
        return True
    try:
        dt = float(text)
    except ValueError:
        dt = float("nan")
    if not 0.0 < dt <= MAX_RESAMPLE_STEP_S:  # NaN and inf fail here too
        raise InputError(f"--resample = {text} is out of range; valid: a step in "
                         f"(0, {MAX_RESAMPLE_STEP_S:g}] s or 'median'")
    return dt


def run(args: argparse.Namespace) -> int:

    import numpy as np

    from ..files import atomic_write_text
    from ..identify import fit, read_record
    from ..identify.plots import RESIDUAL_PLOT, plot_residuals
    from ..numeric.loader import load_model

    resample = _resample_step(args.resample)
    model = load_model(args.model)
    guess = opt.check_set(model, opt.parse_set(args.set))
    records = [read_record(p, inputs=args.inputs, resample=resample) for p in args.data]
    result = fit(model, records, args.fit, guess=guess, interval=args.shooting_interval,
                 substeps=args.substeps, absent_inputs=args.absent_inputs)
    summary = _summary(result, model)
    if args.out is not None:
        out = make_dir(Path(args.out))
        atomic_write_text(out / "identify.json", dumps(summary) + "\n")
        for k, (rec, e) in enumerate(zip(records, result.residuals)):
            cols = np.column_stack([rec.time, *e])
            head = ",".join(["time [s]"] + [f"{c} [{rec.units[c]}]" for c in rec.measured])
            body = "\n".join(",".join(f"{v:.10g}" for v in row) for row in cols)
            atomic_write_text(out / f"residuals_{k}.csv", head + "\n" + body + "\n")
        plot_residuals(result, records, out / RESIDUAL_PLOT)
    if args.json:
        print_json(summary)
    else:
        print(_text(result, model))
    return 0 if result.trusted else 1  # docs/cli.md: 1 = ran, the result is not trusted
