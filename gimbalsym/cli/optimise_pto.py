"""``gimbalsym optimise-pto``: optimal PTO damping / load resistance of a harvester.

Examples::

    gimbalsym optimise-pto --model full_gimbal --freq-hz 0.9 --heading-deg 45 --amplitude 0.01
    gimbalsym optimise-pto --model full_gimbal --freq-hz 0.9 --heading-deg 45 \\
        --amplitude 0.01 --objective electrical --max-angle-deg 30 --json
    gimbalsym optimise-pto --model full_gimbal --amplitude 0.01 --map --jobs 2 --out figs/
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from ._options import add_harmonic_options


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register the ``optimise-pto`` sub-command on an argparse sub-parsers object."""
    parser = subparsers.add_parser(
        "optimise-pto",
        help="optimal PTO damping / load resistance over the nonlinear periodic response",
        description=(
            "Maximise the mean harvested power of the periodic steady state under harmonic "
            "base motion (thesis eqs. 5.28-5.31) by choosing the PTO damping of each axis "
            "(or, with --objective electrical / --pto generator, the load resistance of the "
            "Maxon DCX22L generator), subject to the swing-angle limit and the Appendix F "
            "generator-speed and gearhead-torque limits.  Writes a power-vs-damping PNG "
            "with the optimum marked; --map solves the Table 5.2 grid and writes a heat map."
        ),
    )
    parser.add_argument("--model", default="full_gimbal", help="catalogue model name")
    add_harmonic_options(parser, freq_default=0.9)
    parser.add_argument("--max-angle-deg", type=float, default=60.0, metavar="DEG",
                        help="swing-angle limit [deg] (default 60; 0 = none)")
    parser.add_argument("--no-generator-limits", action="store_true",
                        help="drop the Appendix F speed and torque limits")
    parser.add_argument("--objective", choices=("mechanical", "electrical"),
                        default="mechanical", help="mean PTO power or load power")
    parser.add_argument("--pto", choices=("linear", "generator"), default=None,
                        help="decision: linear damping or generator load resistance "
                             "(default: generator for --objective electrical, else linear)")
    parser.add_argument("--friction-width", type=float, default=0.05, metavar="RAD_S",
                        help="smooth Coulomb sign width [rad/s] (default 0.05)")
    parser.add_argument("--intervals", type=int, default=40,
                        help="collocation intervals per period (default 40)")
    parser.add_argument("--starts", type=int, default=3,
                        help="initial designs tried per point (non-convex near resonance; "
                             "default 3, --map uses 1)")
    parser.add_argument("--map", action="store_true",
                        help="optimise over the Table 5.2 grid (8 frequencies x 7 headings)")
    parser.add_argument("--jobs", type=int, default=1, help="worker processes for --map")
    parser.add_argument("--freqs", type=float, nargs="+", metavar="HZ", default=None,
                        help="--map frequencies [Hz] (default Table 5.2: 0.7 ... 1.3)")
    parser.add_argument("--headings", type=float, nargs="+", metavar="DEG", default=None,
                        help="--map headings [deg] (default Table 5.2: 0, 15, ..., 90)")
    parser.add_argument("--warm-start", action="store_true",
                        help="--map: warm-start each frequency from its neighbour (default: "
                             "cold start from the linear response, fewer iterations in total)")
    parser.add_argument("--no-verify", action="store_true",
                        help="skip the shooting re-simulation / Floquet stability check")
    parser.add_argument("--out", type=Path, default=Path("."), metavar="DIR",
                        help="directory for the PNG (default: current directory)")
    parser.add_argument("--json", action="store_true", help="print the result as JSON")
    parser.set_defaults(handler=run)
    return parser


def _limits(args: argparse.Namespace):
    from ..pto import Limits

    ang = args.max_angle_deg if args.max_angle_deg and args.max_angle_deg > 0 else None
    if args.no_generator_limits:
        return Limits(max_angle_deg=ang, max_motor_speed_rpm=None, max_peak_torque=None,
                      max_rms_torque=None)
    return Limits(max_angle_deg=ang)


def _problem_options(args: argparse.Namespace) -> dict[str, Any]:
    pto = args.pto or ("generator" if args.objective == "electrical" else "linear")
    return {"pto": pto, "objective": args.objective, "limits": _limits(args),
            "friction_width": args.friction_width, "n_intervals": args.intervals}


def _run_map(args: argparse.Namespace) -> int:
    import numpy as np

    from ..pto.maps import (
        TABLE_5_2_FREQUENCIES_HZ,
        TABLE_5_2_HEADINGS_DEG,
        optimise_map,
        plot_map,
    )

    pmap = optimise_map(args.model, amplitude=args.amplitude, n_jobs=args.jobs,
                        frequency_hz=args.freqs or TABLE_5_2_FREQUENCIES_HZ,
                        heading_deg=args.headings or TABLE_5_2_HEADINGS_DEG,
                        warm_start=args.warm_start, progress=not args.json,
                        problem_options=_problem_options(args))
    args.out.mkdir(parents=True, exist_ok=True)
    png = args.out / f"pto_map_{args.model}_{args.objective}.png"
    plot_map(pmap, path=str(png))
    if args.json:
        print(json.dumps({
            "model": pmap.model_name, "frequency_hz": pmap.frequency_hz.tolist(),
            "heading_deg": pmap.heading_deg.tolist(),
            "power": np.where(np.isfinite(pmap.power), pmap.power, None).tolist(),
            "design": {k: np.where(np.isfinite(v), v, None).tolist()
                       for k, v in pmap.design.items()},
            "feasible": pmap.feasible.tolist(), "success": pmap.success.tolist(),
            "iterations": pmap.iterations.tolist(), "total_time_s": pmap.total_time,
            "plot": str(png)}, indent=2))
    else:
        print(f"{pmap.model_name}: optimum {pmap.pto} PTO ({pmap.objective}), "
              f"X_o = {pmap.amplitude} m")
        print("f [Hz] \\ mu [deg]  " + " ".join(f"{h:>9g}" for h in pmap.heading_deg))
        for i, f in enumerate(pmap.frequency_hz):
            row = " ".join(f"{p:9.4g}" if np.isfinite(p) else "  infeas." for p in pmap.power[i])
            print(f"{f:>17g}  {row}")
        bad = int((~pmap.success).sum())
        print(f"{pmap.feasible.size - bad} of {pmap.feasible.size} points solved; "
              f"{pmap.total_time:.1f} s; median {np.median(pmap.iterations):.0f} IPOPT "
              f"iterations; plot: {png}")
    return 0


def run(args: argparse.Namespace) -> int:
    """Handler of ``gimbalsym optimise-pto``."""
    import gimbalsym

    from ..pto import PTOProblem, Scenario
    from ..pto.maps import plot_power_curves, power_curves

    if args.map:
        return _run_map(args)
    model = gimbalsym.load_model(args.model)
    if not model.inputs:
        raise ValueError(f"model {args.model!r} has no pivot inputs: nothing excites it")
    prob = PTOProblem(model, **_problem_options(args))
    res = prob.solve(Scenario(frequency_hz=args.freq_hz, amplitude=args.amplitude,
                              heading_deg=args.heading_deg),
                     verify=not args.no_verify, n_starts=args.starts)
    png = None
    if res.feasible:
        args.out.mkdir(parents=True, exist_ok=True)
        png = args.out / (f"pto_power_{args.model}_{args.freq_hz:g}Hz_"
                          f"{args.heading_deg:g}deg.png")
        plot_power_curves(power_curves(model, res, problem=prob), res, path=str(png))
    if args.json:
        d = res.to_dict()
        d["plot"] = None if png is None else str(png)
        print(json.dumps(d, indent=2, default=float))
    else:
        print(res.report())
        if png is not None:
            print(f"  plot: {png}")
    if not res.feasible and res.status == "Infeasible_Constraints":
        print("gimbalsym optimise-pto: the constraints are infeasible (see above)",
              file=sys.stderr)
        return 3
    if not res.feasible:
        print(f"gimbalsym optimise-pto: NLP failed ({res.status}) without a feasible point",
              file=sys.stderr)
        return 4
    if not res.success:
        print(f"gimbalsym optimise-pto: NLP failed ({res.status}); the best feasible point "
              "is shown", file=sys.stderr)
        return 4
    if res.stability == "unstable":
        print("gimbalsym optimise-pto: warning: the optimal periodic orbit is UNSTABLE "
              f"(largest Floquet multiplier {abs(res.multipliers).max():.4g})",
              file=sys.stderr)
    return 0
