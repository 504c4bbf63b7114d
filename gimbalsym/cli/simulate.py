"""``gimbalsym simulate``: one harmonic-excitation run and its steady-state summary.

Examples::

    gimbalsym simulate --model full_gimbal --freq-hz 0.9 --heading-deg 45 --amplitude 0.01 \\
        --duration 60 --pto
    gimbalsym simulate --model full_gimbal --freq-hz 0.9 --lock phi_p --pto --pto-mode thesis
    gimbalsym simulate --model driven_pendulum --plane phi_p --freq-hz 0.9 --json
    gimbalsym simulate --model gimbal_2dof --freq-hz 1.0 --lock phi_p --method cvodes
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from ._options import add_harmonic_options


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register the ``simulate`` sub-command on an argparse sub-parsers object."""
    parser = subparsers.add_parser(
        "simulate",
        help="simulate one harmonic base-excitation run and print its steady-state summary",
        description=(
            "Simulate a model under the thesis's harmonic base motion with heading "
            "(eqs 5.28-5.31) and print the steady-state measures of the last 30 s (RMS, "
            "peaks, mean mechanical and electrical PTO power per axis) and the energy "
            "audit. --pto uses the with-PTO Table 5.1 values and connects the generators; "
            "with --pto-mode thesis the generators are left out of the dynamics (Coulomb "
            "friction only, as the thesis) and the power (k_e N qd)^2/R_t (eqs 5.18-5.19) "
            "is computed from the speed afterwards."
        ),
    )
    parser.add_argument("--model", required=True, help="catalogue model name")
    add_harmonic_options(parser, freq_default=None)
    parser.add_argument("--duration", type=float, default=60.0, metavar="T",
                        help="simulated time [s] (default 60; >= 30 s averaging window)")
    parser.add_argument("--pto", action="store_true",
                        help="with PTO units: Table 5.1 with-PTO values, generators connected")
    parser.add_argument("--pto-mode", choices=("connected", "thesis"), default=None,
                        help="with --pto: 'connected' (default) = generators shorted through "
                             "R_t act back on the pendulum; 'thesis' = Coulomb friction only, "
                             "post-hoc power P = V^2/R_t")
    parser.add_argument("--lock", choices=("theta_p", "phi_p"), default=None,
                        help="lock one gimbal axis (1-DOF cases of Table 5.2)")
    parser.add_argument("--plane", choices=("theta_p", "phi_p"), default="theta_p",
                        help="driven_pendulum only: which Table 5.1 plane it represents")
    parser.add_argument("--method", choices=("rk4", "cvodes"), default="rk4",
                        help="integrator (default rk4, converged default step)")
    parser.add_argument("--dt", type=float, default=0.01, metavar="S",
                        help="output step [s] (default 0.01)")
    parser.add_argument("--substeps", type=int, default=None, metavar="N",
                        help="RK4 steps per output step (default 10; 1 = thesis settings)")
    parser.add_argument("--rtol", type=float, default=1e-8, help="CVODES relative tolerance")
    parser.add_argument("--atol", type=float, default=1e-10, help="CVODES absolute tolerance")
    parser.add_argument("--save", type=Path, default=None, metavar="FILE",
                        help="also write the time history (.nc or .csv)")
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")
    parser.set_defaults(handler=run)
    return parser


def pto_mode(args: argparse.Namespace) -> str:
    """The PTO mode of the arguments (``--pto-mode`` needs ``--pto``)."""
    mode = getattr(args, "pto_mode", None)
    if mode is not None and not args.pto:
        raise ValueError(f"--pto-mode {mode} applies to runs with PTO units; add --pto")
    return mode or "connected"


def build_system(args: argparse.Namespace):
    """(System, parameter overrides) for the CLI arguments."""
    import gimbalsym

    from ..simulation import campaign as cp
    from ..simulation.system import System

    known = gimbalsym.list_models()
    if args.model not in known:
        raise ValueError(f"unknown model {args.model!r}; valid models are {', '.join(known)}")
    mode = pto_mode(args)
    if args.model == "driven_pendulum":
        if args.lock is not None:
            raise ValueError("--lock does not apply to driven_pendulum (use --plane)")
        name = ("B" if args.pto else "A") + ("1" if args.plane == "theta_p" else "2")
        return cp.case_system(name, args.model, pto_mode=mode)
    if args.model in ("gimbal_2dof", "full_gimbal"):
        name = ("B" if args.pto else "A") + {None: "3", "phi_p": "1", "theta_p": "2"}[args.lock]
        return cp.case_system(name, args.model, pto_mode=mode)
    model = gimbalsym.load_model(args.model)
    if args.pto:
        raise ValueError(f"--pto is defined for {', '.join(cp.MODELS)} (Table 5.1), not for "
                         f"{args.model!r}")
    locked = () if args.lock is None else (args.lock,)
    return System(model, locked=locked), {}


def run(args: argparse.Namespace) -> int:
    from ..excitation import HarmonicExcitation
    from ..simulation import simulate
    from ..simulation.audit import audit
    from ..simulation.campaign import thesis_power, thesis_power_factor
    from ..simulation.integrators import DEFAULT_SUBSTEPS
    from ..simulation.results import STEADY_WINDOW, save_csv, save_netcdf, steady_state

    exc = HarmonicExcitation(amplitude=args.amplitude, frequency_hz=args.freq_hz,
                             heading_deg=args.heading_deg)
    if not args.duration >= STEADY_WINDOW:
        raise ValueError(f"duration = {args.duration!r} s is shorter than the "
                         f"{STEADY_WINDOW:g} s averaging window; valid range "
                         f"[{STEADY_WINDOW:g}, inf) s")
    system, params = build_system(args)
    mode = pto_mode(args)
    sim = simulate(system, exc, duration=args.duration, parameters=params, method=args.method,
                   dt=args.dt, substeps=args.substeps or DEFAULT_SUBSTEPS, rtol=args.rtol,
                   atol=args.atol, compiled=args.method == "rk4")
    summary: dict[str, Any] = {
        "model": system.model.name, "locked": list(system.locked), "pto": bool(args.pto),
        "pto_mode": mode if args.pto else None,
        "frequency_hz": exc.frequency_hz, "heading_deg": exc.heading_deg,
        "amplitude_m": exc.amplitude, "duration_s": args.duration, "method": sim.method,
        "settings": dict(sim.settings),
    }
    summary["steady_state"] = steady_state(sim)
    if args.pto and mode == "thesis":
        summary["steady_state"] |= thesis_power(sim)
    summary["energy_audit"] = audit(sim).as_dict()
    if args.save is not None:
        ds = sim.to_dataset()
        if args.pto and mode == "thesis":
            factor = thesis_power_factor(system.model.parameter_dict(sim.p))
            for c in system.model.coordinates:
                ds[f"P_thesis_{c}"] = ds[f"{c}_dot"] ** 2 * factor
                ds[f"P_thesis_{c}"].attrs = {
                    "units": "W", "long_name": f"thesis post-hoc generated power of {c}, "
                    "(k_e N qd)^2 / R_t (eqs 5.18-5.19), not in the dynamics"}
            ds.attrs["pto_mode"] = mode
        if args.save.suffix.lower() == ".csv":
            save_csv(ds, args.save)
        else:
            save_netcdf(ds, args.save)
        summary["saved"] = str(args.save)
    if args.json:
        print(json.dumps(summary, indent=2))
        return 0
    ss = summary["steady_state"]
    print(f"{system.name}: X_o = {exc.amplitude:g} m, {exc.frequency_hz:g} Hz, "
          f"mu = {exc.heading_deg:g} deg, {args.duration:g} s ({sim.method}); last "
          f"{STEADY_WINDOW:g} s:")
    import math

    for c in system.model.coordinates:
        if c in system.locked:
            continue
        print(f"  {c}: RMS {math.degrees(ss[f'rms_{c}']):.4f} deg, peak "
              f"{math.degrees(ss[f'peak_{c}']):.4f} deg, average peak "
              f"{math.degrees(ss[f'avg_peak_{c}']):.4f} deg"
              + "".join(f", mean {k} {1e3 * ss[f'mean_{k}_{c}']:.4f} mW"
                        for k in ("P_pto", "P_elec") if f"mean_{k}_{c}" in ss)
              + (f", thesis post-hoc P {1e3 * ss[f'mean_P_thesis_{c}']:.4f} mW"
                 if f"mean_P_thesis_{c}" in ss else ""))
    print("  total mean " + ", ".join(f"{k} {1e3 * ss[f'mean_{k}']:.4f} mW" for k in (
        "P_pto", "P_elec", "P_friction") if f"mean_{k}" in ss))
    a = summary["energy_audit"]
    print(f"  energy audit: base work {a['base_work']:.6g} J = dE {a['delta_energy']:.6g} J + "
          f"friction {a['friction']:.6g} J + PTO {a['pto']:.6g} J; relative residual "
          f"{a['relative_closure']:.2e}" + (f" ({a['note']})" if a["note"] else ""))
    return 0
